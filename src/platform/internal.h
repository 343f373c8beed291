/* advgl_platform internals shared by context.c, egl.c and glfw.c. Never installed.
 * context.c calls both backends; egl.c and glfw.c never call each other. */
#ifndef ADVGL_PLATFORM_INTERNAL_H
#define ADVGL_PLATFORM_INTERNAL_H

#include <advgl/context.h>
#include <advgl/gl.h>

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <stdarg.h>

struct adv_context {
    adv_platform platform; /* the platform that worked */
    /* EGL platforms */
    EGLDisplay egl_display;
    EGLContext egl_context;
    EGLSurface egl_surface; /* a 1x1 pbuffer only without EGL_KHR_surfaceless_context */
    /* GLFW */
    void* window; /* GLFWwindow* */
    bool stereo;  /* the window's visual is quad-buffered stereo */
    /* errors */
    uint32_t error_count;          /* KHR_debug errors + drained glGetError codes */
    uint32_t debug_errors;         /* KHR_debug errors only */
    uint32_t debug_errors_checked; /* debug_errors at the previous adv_context_check_errors */
    char strings[4][256];          /* GL_VENDOR, GL_RENDERER, GL_VERSION, GLSL version */
};

/* Why each platform failed, collected for the one error message of adv_context_create. */
typedef struct adv__reasons {
    char text[4096];
    size_t len;
} adv__reasons;

/* Append "; " (unless first) and the formatted text; silently truncates when full. */
void adv__reason_add(adv__reasons* r, const char* fmt, ...) ADV_PRINTF(2, 3);

/* Create a context on one EGL platform (SURFACELESS, DEVICE or DEFAULT) and make it current
 * (the caller has released any GLFW context of this thread).
 * On failure ctx's EGL fields are cleared, ADV_ERR_NO_CONTEXT is returned and why gets the
 * reason (without the platform name). */
adv_result adv__egl_create(adv_context* ctx, adv_platform platform, const adv_context_desc* desc,
                           adv__reasons* why);
void adv__egl_destroy(adv_context* ctx);
void adv__egl_make_current(adv_context* ctx);
/* Release whatever EGL context is current on this thread (no-op if EGL was never used). */
void adv__egl_release_current(void);

/* A GLFW window context, made current (the caller has released any EGL context of this
 * thread). Fails when no display exists or GLFW does. */
adv_result adv__glfw_create(adv_context* ctx, const adv_context_desc* desc, adv__reasons* why);
void adv__glfw_destroy(adv_context* ctx);
void adv__glfw_make_current(adv_context* ctx);
void adv__glfw_swap(adv_context* ctx);
/* Release the GLFW context current on this thread (no-op while GLFW is not initialised). */
void adv__glfw_release_current(void);
/* True when $DISPLAY or $WAYLAND_DISPLAY is set and not empty. */
bool adv__display_available(void);

/* "EGL_BAD_MATCH" etc.; never NULL. */
const char* adv__egl_error_name(EGLint e);

#endif /* ADVGL_PLATFORM_INTERNAL_H */
