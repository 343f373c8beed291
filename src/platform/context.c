/* advgl_platform: adv_context_create's platform order, which backend's context is current,
 * keeping the GL driver loaded, the KHR_debug callback, GL error counting. The backends
 * themselves are in egl.c and glfw.c; they never call each other: this file releases one
 * backend's context before the other makes its own current. */
#define _GNU_SOURCE /* dl_iterate_phdr */
#include "internal.h"

#include <dlfcn.h>
#include <link.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char* const platform_names[ADV_PLATFORM_COUNT] = {
    [ADV_PLATFORM_AUTO] = "auto",
    [ADV_PLATFORM_GLFW] = "glfw",
    [ADV_PLATFORM_EGL_SURFACELESS] = "egl-surfaceless",
    [ADV_PLATFORM_EGL_DEVICE] = "egl-device",
    [ADV_PLATFORM_EGL_DEFAULT] = "egl-default",
};

const char* adv_platform_name(adv_platform p)
{
    return (unsigned)p < ADV_PLATFORM_COUNT ? platform_names[p] : "unknown";
}

bool adv_platform_parse(adv_platform* out, const char* name)
{
    ADV_ASSERT(name && out);
    for (int i = 0; i < ADV_PLATFORM_COUNT; i++) {
        if (strcmp(name, platform_names[i]) == 0) {
            *out = (adv_platform)i;
            return true;
        }
    }
    return false;
}

void adv__reason_add(adv__reasons* r, const char* fmt, ...)
{
    if (r->len + 1 >= sizeof r->text)
        return;
    if (r->len > 0) {
        int n = snprintf(r->text + r->len, sizeof r->text - r->len, "; ");
        r->len += (size_t)(n > 0 ? n : 0);
        if (r->len >= sizeof r->text)
            r->len = sizeof r->text - 1;
    }
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(r->text + r->len, sizeof r->text - r->len, fmt, ap);
    va_end(ap);
    r->len += (size_t)(n > 0 ? n : 0);
    if (r->len >= sizeof r->text)
        r->len = sizeof r->text - 1;
}

/* ---- KHR_debug ------------------------------------------------------------------------- */

static const char* debug_source_name(GLenum s)
{
    switch (s) {
    case GL_DEBUG_SOURCE_API: return "API";
    case GL_DEBUG_SOURCE_WINDOW_SYSTEM: return "WINDOW_SYSTEM";
    case GL_DEBUG_SOURCE_SHADER_COMPILER: return "SHADER_COMPILER";
    case GL_DEBUG_SOURCE_THIRD_PARTY: return "THIRD_PARTY";
    case GL_DEBUG_SOURCE_APPLICATION: return "APPLICATION";
    default: return "OTHER";
    }
}

static const char* debug_type_name(GLenum t)
{
    switch (t) {
    case GL_DEBUG_TYPE_ERROR: return "ERROR";
    case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR: return "DEPRECATED_BEHAVIOR";
    case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR: return "UNDEFINED_BEHAVIOR";
    case GL_DEBUG_TYPE_PORTABILITY: return "PORTABILITY";
    case GL_DEBUG_TYPE_PERFORMANCE: return "PERFORMANCE";
    case GL_DEBUG_TYPE_MARKER: return "MARKER";
    case GL_DEBUG_TYPE_PUSH_GROUP: return "PUSH_GROUP";
    case GL_DEBUG_TYPE_POP_GROUP: return "POP_GROUP";
    default: return "OTHER";
    }
}

static const char* debug_severity_name(GLenum s)
{
    switch (s) {
    case GL_DEBUG_SEVERITY_HIGH: return "high";
    case GL_DEBUG_SEVERITY_MEDIUM: return "medium";
    case GL_DEBUG_SEVERITY_LOW: return "low";
    default: return "notification";
    }
}

static void APIENTRY on_debug_message(GLenum source, GLenum type, GLuint id, GLenum severity,
                                      GLsizei length, const GLchar* message, const void* user)
{
    (void)length;
    adv_context* ctx = (adv_context*)(uintptr_t)user;
    /* A failed GLSL compile also arrives here as a SHADER_COMPILER error (Mesa). It is not a
     * GL error: adv_program_init reports it, with file names and lines, as ADV_ERR_SHADER. */
    bool error = type == GL_DEBUG_TYPE_ERROR && source != GL_DEBUG_SOURCE_SHADER_COMPILER;
    if (error) {
        ctx->debug_errors++;
        ctx->error_count++;
    }
    adv_logf(error ? ADV_LOG_ERROR : ADV_LOG_DEBUG, "GL %s %s (%s, id %u): %s",
             debug_source_name(source), debug_type_name(type), debug_severity_name(severity),
             (unsigned)id, message);
}

static void install_debug_callback(adv_context* ctx)
{
    if (epoxy_gl_version() < 43 && !epoxy_has_gl_extension("GL_KHR_debug")) {
        adv_logf(ADV_LOG_DEBUG, "GL_KHR_debug missing: GL errors only through glGetError");
        return;
    }
    glEnable(GL_DEBUG_OUTPUT); /* on by default only in debug contexts */
    /* Synchronous: the message arrives inside the offending call, so a debugger breakpoint
     * in the callback shows the caller. */
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(on_debug_message, ctx);
}

/* ---- creation ------------------------------------------------------------------------- */

/* Mesa unloads its driver (swrast_dri.so with LLVM; libgallium in newer Mesa) at the last
 * eglTerminate (and, under GLFW, at glfwTerminate through GLX). The driver's process-lifetime allocations (shader compiler state) then look
 * like leaks from an "<unknown module>" that no LeakSanitizer suppression can name, and the
 * next context reloads tens of megabytes. So keep loaded Mesa drivers resident, as in a
 * process that never terminates its display: RTLD_NOLOAD takes a reference without loading
 * anything, RTLD_NODELETE keeps it for the life of the process. */
static int pin_if_mesa_driver(struct dl_phdr_info* info, size_t size, void* data)
{
    (void)size;
    (void)data;
    const char* name = info->dlpi_name;
    if (!name)
        return 0;
    size_t n = strlen(name);
    bool driver = (n > 7 && strcmp(name + n - 7, "_dri.so") == 0) || strstr(name, "libgallium");
    if (driver)
        (void)dlopen(name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE); /* never closed: pinned */
    return 0;
}

static void pin_gl_driver(void) { dl_iterate_phdr(pin_if_mesa_driver, NULL); }

/* One context current per thread: EGL and GLX (GLFW) contexts do not mix on a thread. Before
 * the EGL backend makes a context current, any GLFW context of this thread is released, and
 * the other way round (notes/headless-gl.md: a GLX context current makes eglMakeCurrent fail
 * with EGL_BAD_ACCESS). */
static void release_other_backend(adv_platform p)
{
    if (p == ADV_PLATFORM_GLFW)
        adv__egl_release_current();
    else
        adv__glfw_release_current();
}

static void copy_string(char* dst, size_t cap, GLenum name)
{
    const char* s = (const char*)glGetString(name);
    snprintf(dst, cap, "%s", s ? s : "");
}

static void platform_destroy(adv_context* ctx)
{
    if (ctx->platform == ADV_PLATFORM_GLFW)
        adv__glfw_destroy(ctx);
    else
        adv__egl_destroy(ctx);
}

/* The context is current: check it is 3.3+ core, then set up debug output and strings. */
static adv_result finish(adv_context* ctx, const adv_context_desc* desc, adv__reasons* why)
{
    int version = epoxy_gl_version();
    GLint profile = 0;
    if (epoxy_is_desktop_gl() && version >= 32)
        glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    if (!epoxy_is_desktop_gl() || version < 33 || !(profile & GL_CONTEXT_CORE_PROFILE_BIT)) {
        const char* got = (const char*)glGetString(GL_VERSION);
        adv__reason_add(why, "got OpenGL \"%s\" (%s profile), need 3.3 core", got ? got : "?",
                        (profile & GL_CONTEXT_CORE_PROFILE_BIT) ? "core" : "not core");
        return ADV_ERR_NO_CONTEXT;
    }
    copy_string(ctx->strings[0], sizeof ctx->strings[0], GL_VENDOR);
    copy_string(ctx->strings[1], sizeof ctx->strings[1], GL_RENDERER);
    copy_string(ctx->strings[2], sizeof ctx->strings[2], GL_VERSION);
    copy_string(ctx->strings[3], sizeof ctx->strings[3], GL_SHADING_LANGUAGE_VERSION);
    if (!desc->no_debug)
        install_debug_callback(ctx);
    return ADV_OK;
}

static adv_result try_platform(adv_context* ctx, adv_platform p, const adv_context_desc* desc,
                               adv__reasons* why)
{
    ctx->platform = p;
    release_other_backend(p);
    adv_result r = p == ADV_PLATFORM_GLFW ? adv__glfw_create(ctx, desc, why)
                                          : adv__egl_create(ctx, p, desc, why);
    /* Whatever the result: a display that initialised and then failed loaded the driver too. */
    pin_gl_driver();
    if (r != ADV_OK)
        return r;
    r = finish(ctx, desc, why);
    if (r != ADV_OK)
        platform_destroy(ctx);
    return r;
}

adv_result adv_context_create(adv_context** out, const adv_context_desc* desc)
{
    ADV_ASSERT(out);
    *out = NULL;
    const adv_context_desc defaults = { 0 };
    if (!desc)
        desc = &defaults;
    ADV_ASSERT((unsigned)desc->platform < ADV_PLATFORM_COUNT);

    adv_platform order[ADV_PLATFORM_COUNT];
    int n = 0;
    if (desc->platform != ADV_PLATFORM_AUTO) {
        order[n++] = desc->platform;
    } else {
        if (desc->window)
            order[n++] = ADV_PLATFORM_GLFW;
        order[n++] = ADV_PLATFORM_EGL_SURFACELESS;
        order[n++] = ADV_PLATFORM_EGL_DEVICE;
        order[n++] = ADV_PLATFORM_EGL_DEFAULT;
    }

    adv_context* ctx = calloc(1, sizeof *ctx);
    if (!ctx)
        return ADV_ERR_OUT_OF_MEMORY;
    adv__reasons* tried = calloc(1, sizeof *tried);
    adv__reasons* one = calloc(1, sizeof *one);
    if (!tried || !one) {
        free(tried);
        free(one);
        free(ctx);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    adv_result r = ADV_ERR_NO_CONTEXT;
    for (int i = 0; i < n && r != ADV_OK; i++) {
        one->len = 0;
        one->text[0] = '\0';
        r = try_platform(ctx, order[i], desc, one);
        if (r != ADV_OK)
            adv__reason_add(tried, "%s: %s", adv_platform_name(order[i]), one->text);
    }
    if (r == ADV_OK) {
        if (tried->len > 0)
            adv_logf(ADV_LOG_INFO, "%s context; not available: %s",
                     adv_platform_name(ctx->platform), tried->text);
        adv_logf(ADV_LOG_INFO, "OpenGL %s, %s, %s (%s)", ctx->strings[2], ctx->strings[1],
                 ctx->strings[0], adv_platform_name(ctx->platform));
        *out = ctx;
    } else {
        adv_logf(ADV_LOG_ERROR, "no OpenGL 3.3 core context; tried %s", tried->text);
        free(ctx);
    }
    free(tried);
    free(one);
    return r;
}

void adv_context_destroy(adv_context* ctx)
{
    if (!ctx)
        return;
    platform_destroy(ctx);
    free(ctx);
}

adv_platform adv_context_platform(const adv_context* ctx)
{
    ADV_ASSERT(ctx);
    return ctx->platform;
}

void adv_context_make_current(adv_context* ctx)
{
    ADV_ASSERT(ctx);
    release_other_backend(ctx->platform);
    if (ctx->platform == ADV_PLATFORM_GLFW)
        adv__glfw_make_current(ctx);
    else
        adv__egl_make_current(ctx);
}

void* adv_context_window(const adv_context* ctx)
{
    ADV_ASSERT(ctx);
    return ctx->window;
}

bool adv_context_stereo(const adv_context* ctx)
{
    ADV_ASSERT(ctx);
    return ctx->stereo;
}

void adv_context_swap(adv_context* ctx)
{
    ADV_ASSERT(ctx);
    if (ctx->window)
        adv__glfw_swap(ctx);
}

uint32_t adv_context_error_count(const adv_context* ctx)
{
    ADV_ASSERT(ctx);
    return ctx->error_count;
}

adv_result adv_context_check_errors(adv_context* ctx, const char* where)
{
    ADV_ASSERT(ctx);
    bool debug_rose = ctx->debug_errors != ctx->debug_errors_checked;
    ctx->debug_errors_checked = ctx->debug_errors;
    int codes = 0;
    /* Bounded: a lost context may report GL_CONTEXT_LOST forever. */
    for (GLenum e; codes < 64 && (e = glGetError()) != GL_NO_ERROR; codes++) {
        adv_logf(ADV_LOG_ERROR, "%s at %s", adv_gl_enum_name(e), where ? where : "?");
        /* A code whose KHR_debug message was already counted is the same error. */
        if (!debug_rose)
            ctx->error_count++;
    }
    return codes > 0 || debug_rose ? ADV_ERR_GL : ADV_OK;
}

const char* adv_context_gl_string(const adv_context* ctx, int which)
{
    ADV_ASSERT(ctx && which >= 0 && which < 4);
    return ctx->strings[which];
}
