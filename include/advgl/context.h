/*
 * advgl/context.h -- an OpenGL 3.3 core context, headless or in a window.
 *
 * Layer: advgl_platform (core, libepoxy, GLFW).
 *
 * adv_context_create tries platforms in order until one gives a 3.3 core context:
 *   1. a GLFW window, when desc->window is set and a display exists ($DISPLAY or
 *      $WAYLAND_DISPLAY);
 *   2. EGL, Mesa's surfaceless platform (EGL_MESA_platform_surfaceless: llvmpipe or a Mesa
 *      GPU driver, no display needed);
 *   3. EGL, the device platform (EGL_EXT_platform_device: NVIDIA GPUs, headless);
 *   4. EGL, the default display (eglGetDisplay(EGL_DEFAULT_DISPLAY)).
 * desc->platform forces one of them (ADV_PLATFORM_GLFW opens a window whether or not
 * desc->window is set). When none works, ADV_ERR_NO_CONTEXT is returned and the log gets one
 * error message listing every platform tried and why each failed, e.g.
 * "glfw: no display: DISPLAY and WAYLAND_DISPLAY unset; egl-default: eglInitialize:
 * EGL_NOT_INITIALIZED". The EGL device platform tries every device (up to 16) in turn.
 *
 * The context is OpenGL 3.3 or later, core profile, with the debug flag unless
 * desc->no_debug, and NOT forward-compatible, so glLineWidth above 1 stays legal.
 *
 * Headless contexts have no default framebuffer: render into an adv_target (advgl/gl.h).
 *
 * Errors: the context installs a KHR_debug callback (synchronous) that routes driver
 * messages to the log as "GL <SOURCE> <TYPE> (<severity>, id N): text" (type ERROR as
 * ADV_LOG_ERROR, the rest as ADV_LOG_DEBUG) and counts GL errors; adv_context_check_errors
 * also drains glGetError. Tests assert the count stays zero. GLSL compile errors, which Mesa
 * also sends as SHADER_COMPILER ERROR messages, are logged at debug level and not counted:
 * adv_program_init reports them (advgl/gl.h) as ADV_ERR_SHADER.
 *
 * EGL displays are shared: the display is terminated when its last advgl context is
 * destroyed (and eglReleaseThread called when the last EGL one is). Mesa's driver library
 * is kept loaded from then on, so its process-lifetime allocations stay attributable to it.
 *
 * The context is made current on the calling thread by create; contexts are not shared.
 *
 * GL state contract (the form: advgl/gl.h):
 *   adv_context_create: the new context becomes current, with GL's initial state except
 *     GL_DEBUG_OUTPUT and GL_DEBUG_OUTPUT_SYNCHRONOUS on and the debug callback installed (with
 *     KHR_debug). The context current before is current no longer; its state is untouched.
 *   adv_context_destroy: the context and its state are gone (a current one is released).
 *   adv_context_make_current: which context is current, nothing else.
 *   adv_context_check_errors: drains glGetError (GL's error flags), nothing else.
 *   adv_context_swap: presents a window's back buffer (no state change).
 *   The rest make no GL call.
 */
#ifndef ADVGL_CONTEXT_H
#define ADVGL_CONTEXT_H

#include <advgl/core.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum adv_platform {
    ADV_PLATFORM_AUTO = 0, /* the order above */
    ADV_PLATFORM_GLFW,     /* a window */
    ADV_PLATFORM_EGL_SURFACELESS,
    ADV_PLATFORM_EGL_DEVICE,
    ADV_PLATFORM_EGL_DEFAULT,
    ADV_PLATFORM_COUNT
} adv_platform;

/* "glfw", "egl-surfaceless", "egl-device", "egl-default", "auto". */
const char* adv_platform_name(adv_platform p);
/* Parse one of those names; false when unknown. */
bool adv_platform_parse(adv_platform* out, const char* name);

typedef struct adv_context_desc {
    adv_platform platform; /* default AUTO */
    bool window;           /* ask for a window (AUTO tries GLFW first when a display exists) */
    int width, height;     /* window size in screen coordinates, default 800 x 600 */
    const char* title;     /* window title, default "advgl" */
    bool fixed_size;       /* default false: the window is resizable */
    int swap_interval;     /* default 0 -> 1 (vsync); -1 for 0 */
    bool no_debug;         /* default false: request a debug context and install KHR_debug */
    bool stereo;           /* window: ask for a quad-buffered stereo visual (GL_BACK_LEFT and
                               GL_BACK_RIGHT); where the window system offers none the window is
                               made without it, logged at INFO (adv_context_stereo tells) */
} adv_context_desc;

typedef struct adv_context adv_context; /* opaque */

adv_result adv_context_create(adv_context** out, const adv_context_desc* desc);
void adv_context_destroy(adv_context* ctx); /* NULL allowed */

adv_platform adv_context_platform(const adv_context* ctx);
void adv_context_make_current(adv_context* ctx);

/* The GLFWwindow* of a window context (cast it), NULL when headless. */
void* adv_context_window(const adv_context* ctx);
/* Whether the default framebuffer is quad-buffered stereo (GL_STEREO): only a window made
 * with adv_context_desc.stereo where the window system offered it; false headless. */
bool adv_context_stereo(const adv_context* ctx);
/* Present a window context's back buffer; no-op headless. */
void adv_context_swap(adv_context* ctx);

/* GL errors seen so far: KHR_debug error messages plus glGetError codes drained by
 * adv_context_check_errors (a code drained after a KHR_debug error message since the
 * previous check is that same error, and is not counted twice). */
uint32_t adv_context_error_count(const adv_context* ctx);

/* Requires: ctx current. Drain glGetError; log each error with `where` and count it. ADV_ERR_GL if any was found,
 * or if the KHR_debug count rose since the previous call. */
adv_result adv_context_check_errors(adv_context* ctx, const char* where);

/* A human summary: GL_VENDOR, GL_RENDERER, GL_VERSION, GL_SHADING_LANGUAGE_VERSION of ctx,
 * captured when it was created (so ctx need not be current). */
const char* adv_context_gl_string(const adv_context* ctx,
                                  int which /* 0 vendor 1 renderer 2 version 3 glsl */);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_CONTEXT_H */
