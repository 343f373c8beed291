/* advgl_platform: headless OpenGL 3.3 core contexts through EGL (Mesa surfaceless, EGL
 * devices for NVIDIA GPUs, the default display). */
#include "internal.h"

#include <pthread.h>
#include <stdio.h>
#include <string.h>

enum { MAX_DISPLAYS = 16, MAX_DEVICES = 16 };

/* eglInitialize is not reference counted: one eglTerminate ends every context on that
 * display, and eglGetPlatformDisplayEXT hands every caller the same handle. So advgl counts
 * its contexts per display and terminates a display when its last context goes; when the
 * last EGL context of the process goes it also calls eglReleaseThread, which would otherwise
 * drop other live contexts' current bindings. */
static struct {
    EGLDisplay dpy;
    int refs;
} displays[MAX_DISPLAYS];
static int live_contexts;
static pthread_mutex_t displays_lock = PTHREAD_MUTEX_INITIALIZER;

const char* adv__egl_error_name(EGLint e)
{
    switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    default: return "unknown EGL error";
    }
}

/* Whole-token search in a space-separated extension list (NULL list: false). */
static bool has_ext(const char* list, const char* name)
{
    size_t n = strlen(name);
    for (const char* p = list; p && (p = strstr(p, name)) != NULL; p += n) {
        bool starts = p == list || p[-1] == ' ';
        bool ends = p[n] == ' ' || p[n] == '\0';
        if (starts && ends)
            return true;
    }
    return false;
}

/* eglInitialize dpy unless advgl already holds it; count one more context on it. */
static EGLBoolean display_acquire(EGLDisplay dpy)
{
    EGLBoolean ok = EGL_FALSE;
    pthread_mutex_lock(&displays_lock);
    int free_slot = -1;
    for (int i = 0; i < MAX_DISPLAYS; i++) {
        if (displays[i].refs > 0 && displays[i].dpy == dpy) {
            displays[i].refs++;
            live_contexts++;
            ok = EGL_TRUE;
            goto done;
        }
        if (displays[i].refs == 0 && free_slot < 0)
            free_slot = i;
    }
    if (free_slot < 0) {
        adv_logf(ADV_LOG_WARN, "EGL: more than %d displays in use", MAX_DISPLAYS);
        goto done;
    }
    EGLint major = 0, minor = 0;
    ok = eglInitialize(dpy, &major, &minor);
    if (ok) {
        displays[free_slot].dpy = dpy;
        displays[free_slot].refs = 1;
        live_contexts++;
        adv_logf(ADV_LOG_DEBUG, "EGL %d.%d initialised: %s", (int)major, (int)minor,
                 eglQueryString(dpy, EGL_VENDOR));
    }
done:
    pthread_mutex_unlock(&displays_lock);
    return ok;
}

static void display_release(EGLDisplay dpy)
{
    pthread_mutex_lock(&displays_lock);
    for (int i = 0; i < MAX_DISPLAYS; i++) {
        if (displays[i].refs > 0 && displays[i].dpy == dpy) {
            if (--displays[i].refs == 0) {
                eglTerminate(dpy);
                displays[i].dpy = EGL_NO_DISPLAY;
            }
            break;
        }
    }
    if (--live_contexts == 0)
        eglReleaseThread();
    pthread_mutex_unlock(&displays_lock);
}

/* Undo whatever try_display set up; leaves the EGL fields cleared. */
static void teardown(adv_context* ctx)
{
    if (ctx->egl_display == EGL_NO_DISPLAY)
        return;
    if (eglGetCurrentContext() == ctx->egl_context && ctx->egl_context != EGL_NO_CONTEXT)
        eglMakeCurrent(ctx->egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (ctx->egl_context != EGL_NO_CONTEXT)
        eglDestroyContext(ctx->egl_display, ctx->egl_context);
    if (ctx->egl_surface != EGL_NO_SURFACE)
        eglDestroySurface(ctx->egl_display, ctx->egl_surface);
    display_release(ctx->egl_display);
    ctx->egl_display = EGL_NO_DISPLAY;
    ctx->egl_context = EGL_NO_CONTEXT;
    ctx->egl_surface = EGL_NO_SURFACE;
}

/* A config for OpenGL rendering into a pbuffer (or no surface at all). */
static bool choose_config(EGLDisplay dpy, bool pbuffer, EGLConfig* out, adv__reasons* why,
                          const char* who)
{
    const EGLint attribs[] = { EGL_RENDERABLE_TYPE,
                               EGL_OPENGL_BIT,
                               EGL_SURFACE_TYPE,
                               pbuffer ? EGL_PBUFFER_BIT : 0,
                               EGL_RED_SIZE,
                               8,
                               EGL_GREEN_SIZE,
                               8,
                               EGL_BLUE_SIZE,
                               8,
                               EGL_ALPHA_SIZE,
                               8,
                               EGL_NONE };
    EGLint n = 0;
    if (!eglChooseConfig(dpy, attribs, out, 1, &n)) {
        adv__reason_add(why, "%seglChooseConfig: %s", who, adv__egl_error_name(eglGetError()));
        return false;
    }
    if (n < 1) {
        adv__reason_add(why, "%sno EGL config renders OpenGL%s", who,
                        pbuffer ? " into a pbuffer" : "");
        return false;
    }
    return true;
}

static EGLContext create_gl_context(EGLDisplay dpy, EGLConfig config, bool debug)
{
    /* 3.3 core, not forward-compatible: forward-compatible contexts reject glLineWidth > 1,
     * and the course draws wide lines. */
    EGLint attribs[] = { EGL_CONTEXT_MAJOR_VERSION_KHR,
                         3,
                         EGL_CONTEXT_MINOR_VERSION_KHR,
                         3,
                         EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR,
                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR,
                         EGL_CONTEXT_FLAGS_KHR,
                         EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR,
                         EGL_NONE };
    if (!debug)
        attribs[6] = EGL_NONE; /* no flags at all: the plainest request */
    return eglCreateContext(dpy, config, EGL_NO_CONTEXT, attribs);
}

/* Initialise dpy and create a current 3.3 core context on it. who prefixes reasons
 * ("device 0: "), may be "". */
static adv_result try_display(adv_context* ctx, EGLDisplay dpy, const adv_context_desc* desc,
                              adv__reasons* why, const char* who)
{
    if (dpy == EGL_NO_DISPLAY) {
        adv__reason_add(why, "%sno display: %s", who, adv__egl_error_name(eglGetError()));
        return ADV_ERR_NO_CONTEXT;
    }
    if (!display_acquire(dpy)) {
        adv__reason_add(why, "%seglInitialize: %s", who, adv__egl_error_name(eglGetError()));
        return ADV_ERR_NO_CONTEXT;
    }
    ctx->egl_display = dpy;
    const char* exts = eglQueryString(dpy, EGL_EXTENSIONS);
    const char* version = eglQueryString(dpy, EGL_VERSION);
    bool egl15 = version && (version[0] > '1' || (version[0] == '1' && version[2] >= '5'));
    if (!egl15 && !has_ext(exts, "EGL_KHR_create_context")) {
        adv__reason_add(why, "%sEGL_KHR_create_context missing (EGL %s)", who,
                        version ? version : "?");
        goto fail;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        adv__reason_add(why, "%seglBindAPI(EGL_OPENGL_API): %s", who,
                        adv__egl_error_name(eglGetError()));
        goto fail;
    }
    bool surfaceless = has_ext(exts, "EGL_KHR_surfaceless_context");
    bool no_config =
        has_ext(exts, "EGL_KHR_no_config_context") || has_ext(exts, "EGL_MESA_configless_context");
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if ((!no_config || !surfaceless) && !choose_config(dpy, !surfaceless, &config, why, who))
        goto fail;
    ctx->egl_context = create_gl_context(dpy, config, !desc->no_debug);
    if (ctx->egl_context == EGL_NO_CONTEXT && !desc->no_debug) {
        /* Some drivers refuse the debug flag; KHR_debug still works without it on most. */
        adv_logf(ADV_LOG_DEBUG, "EGL: debug context refused (%s); trying without",
                 adv__egl_error_name(eglGetError()));
        ctx->egl_context = create_gl_context(dpy, config, false);
    }
    if (ctx->egl_context == EGL_NO_CONTEXT) {
        adv__reason_add(why, "%seglCreateContext(OpenGL 3.3 core): %s", who,
                        adv__egl_error_name(eglGetError()));
        goto fail;
    }
    if (!surfaceless) {
        const EGLint pb[] = { EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE };
        ctx->egl_surface = eglCreatePbufferSurface(dpy, config, pb);
        if (ctx->egl_surface == EGL_NO_SURFACE) {
            adv__reason_add(why, "%seglCreatePbufferSurface: %s", who,
                            adv__egl_error_name(eglGetError()));
            goto fail;
        }
    }
    /* context.c has released any GLFW context of this thread first: a GLX context current
     * here makes eglMakeCurrent fail with EGL_BAD_ACCESS. */
    if (!eglMakeCurrent(dpy, ctx->egl_surface, ctx->egl_surface, ctx->egl_context)) {
        adv__reason_add(why, "%seglMakeCurrent: %s", who, adv__egl_error_name(eglGetError()));
        goto fail;
    }
    return ADV_OK;
fail:
    teardown(ctx);
    return ADV_ERR_NO_CONTEXT;
}

/* A readable name for device i: its DRM node, "software", or "device i". */
static void device_name(EGLDeviceEXT dev, int i, bool can_query, char* buf, size_t cap)
{
    const char* exts = can_query ? eglQueryDeviceStringEXT(dev, EGL_EXTENSIONS) : NULL;
    const char* file = has_ext(exts, "EGL_EXT_device_drm")
                           ? eglQueryDeviceStringEXT(dev, EGL_DRM_DEVICE_FILE_EXT)
                           : NULL;
    if (file)
        snprintf(buf, cap, "device %d (%s): ", i, file);
    else if (has_ext(exts, "EGL_MESA_device_software"))
        snprintf(buf, cap, "device %d (software): ", i);
    else
        snprintf(buf, cap, "device %d: ", i);
}

static adv_result try_devices(adv_context* ctx, const char* client, const adv_context_desc* desc,
                              adv__reasons* why)
{
    if (!has_ext(client, "EGL_EXT_device_enumeration") && !has_ext(client, "EGL_EXT_device_base")) {
        adv__reason_add(why, "EGL_EXT_device_enumeration missing");
        return ADV_ERR_NO_CONTEXT;
    }
    if (!has_ext(client, "EGL_EXT_platform_device")) {
        adv__reason_add(why, "EGL_EXT_platform_device missing");
        return ADV_ERR_NO_CONTEXT;
    }
    EGLDeviceEXT devices[MAX_DEVICES];
    EGLint count = 0;
    if (!eglQueryDevicesEXT(MAX_DEVICES, devices, &count)) {
        adv__reason_add(why, "eglQueryDevicesEXT: %s", adv__egl_error_name(eglGetError()));
        return ADV_ERR_NO_CONTEXT;
    }
    if (count == 0) {
        adv__reason_add(why, "no EGL devices");
        return ADV_ERR_NO_CONTEXT;
    }
    bool can_query =
        has_ext(client, "EGL_EXT_device_query") || has_ext(client, "EGL_EXT_device_base");
    for (EGLint i = 0; i < count; i++) {
        char who[128];
        device_name(devices[i], (int)i, can_query, who, sizeof who);
        EGLDisplay dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], NULL);
        if (try_display(ctx, dpy, desc, why, who) == ADV_OK)
            return ADV_OK;
    }
    return ADV_ERR_NO_CONTEXT;
}

adv_result adv__egl_create(adv_context* ctx, adv_platform platform, const adv_context_desc* desc,
                           adv__reasons* why)
{
    ctx->egl_display = EGL_NO_DISPLAY;
    ctx->egl_context = EGL_NO_CONTEXT;
    ctx->egl_surface = EGL_NO_SURFACE;
    if (platform == ADV_PLATFORM_EGL_DEFAULT)
        return try_display(ctx, eglGetDisplay(EGL_DEFAULT_DISPLAY), desc, why, "");

    /* Client extensions: NULL (EGL_BAD_DISPLAY) when EGL_EXT_client_extensions is absent. */
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!client) {
        adv__reason_add(why, "no EGL client extensions");
        return ADV_ERR_NO_CONTEXT;
    }
    if (!has_ext(client, "EGL_EXT_platform_base")) {
        adv__reason_add(why, "EGL_EXT_platform_base missing");
        return ADV_ERR_NO_CONTEXT;
    }
    if (platform == ADV_PLATFORM_EGL_DEVICE)
        return try_devices(ctx, client, desc, why);
    ADV_ASSERT(platform == ADV_PLATFORM_EGL_SURFACELESS);
    if (!has_ext(client, "EGL_MESA_platform_surfaceless")) {
        adv__reason_add(why, "EGL_MESA_platform_surfaceless missing");
        return ADV_ERR_NO_CONTEXT;
    }
    EGLDisplay dpy =
        eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    return try_display(ctx, dpy, desc, why, "");
}

void adv__egl_destroy(adv_context* ctx) { teardown(ctx); }

void adv__egl_make_current(adv_context* ctx)
{
    if (!eglMakeCurrent(ctx->egl_display, ctx->egl_surface, ctx->egl_surface, ctx->egl_context))
        adv_logf(ADV_LOG_ERROR, "eglMakeCurrent: %s", adv__egl_error_name(eglGetError()));
}

void adv__egl_release_current(void)
{
    pthread_mutex_lock(&displays_lock);
    bool any = live_contexts > 0;
    pthread_mutex_unlock(&displays_lock);
    if (any && eglGetCurrentContext() != EGL_NO_CONTEXT)
        eglMakeCurrent(eglGetCurrentDisplay(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}
