/* advgl_platform: an OpenGL 3.3 core context in a GLFW window. */
#include "internal.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>

/* GLFW is process-wide: initialised with the first window, terminated with the last. Its
 * error callback has no user pointer, so the last error text lives here. */
static int windows;
static char last_error[512];
static pthread_mutex_t glfw_lock = PTHREAD_MUTEX_INITIALIZER;

static void on_error(int code, const char* text)
{
    snprintf(last_error, sizeof last_error, "%s (0x%X)", text ? text : "?", (unsigned)code);
    adv_logf(ADV_LOG_DEBUG, "GLFW: %s", last_error);
}

bool adv__display_available(void)
{
    const char* x11 = getenv("DISPLAY");
    const char* wayland = getenv("WAYLAND_DISPLAY");
    return (x11 && *x11) || (wayland && *wayland);
}

static void window_hints(const adv_context_desc* desc)
{
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
#ifdef __APPLE__
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE); /* macOS offers core only so */
#else
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_FALSE); /* keeps glLineWidth > 1 legal */
#endif
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, desc->no_debug ? GLFW_FALSE : GLFW_TRUE);
    glfwWindowHint(GLFW_RESIZABLE, desc->fixed_size ? GLFW_FALSE : GLFW_TRUE);
}

adv_result adv__glfw_create(adv_context* ctx, const adv_context_desc* desc, adv__reasons* why)
{
    if (!adv__display_available()) {
        adv__reason_add(why, "no display: DISPLAY and WAYLAND_DISPLAY unset");
        return ADV_ERR_NO_CONTEXT;
    }
    pthread_mutex_lock(&glfw_lock);
    adv_result r = ADV_ERR_NO_CONTEXT;
    glfwSetErrorCallback(on_error);
    if (windows == 0 && !glfwInit()) {
        adv__reason_add(why, "glfwInit: %s", last_error);
        goto done;
    }
    window_hints(desc);
    int w = desc->width > 0 ? desc->width : 800;
    int h = desc->height > 0 ? desc->height : 600;
    const char* title = desc->title ? desc->title : "advgl";
    GLFWwindow* win = NULL;
    if (desc->stereo) {
        glfwWindowHint(GLFW_STEREO, GLFW_TRUE);
        win = glfwCreateWindow(w, h, title, NULL, NULL);
        glfwWindowHint(GLFW_STEREO, GLFW_FALSE);
        if (!win)
            adv_logf(ADV_LOG_INFO, "no quad-buffered stereo visual (%s): a window without",
                     last_error);
    }
    if (!win)
        win = glfwCreateWindow(w, h, title, NULL, NULL);
    if (!win) {
        adv__reason_add(why, "glfwCreateWindow(OpenGL 3.3 core): %s", last_error);
        if (windows == 0)
            glfwTerminate();
        goto done;
    }
    windows++;
    glfwMakeContextCurrent(win);
    /* swap_interval: 0 means the default (vsync), -1 means none. */
    glfwSwapInterval(desc->swap_interval == 0  ? 1
                     : desc->swap_interval < 0 ? 0
                                               : desc->swap_interval);
    ctx->window = win;
    GLboolean stereo = GL_FALSE;
    glGetBooleanv(GL_STEREO, &stereo);
    ctx->stereo = stereo == GL_TRUE;
    r = ADV_OK;
done:
    pthread_mutex_unlock(&glfw_lock);
    return r;
}

void adv__glfw_destroy(adv_context* ctx)
{
    if (!ctx->window)
        return;
    pthread_mutex_lock(&glfw_lock);
    if (glfwGetCurrentContext() == ctx->window)
        glfwMakeContextCurrent(NULL);
    glfwDestroyWindow(ctx->window);
    ctx->window = NULL;
    if (--windows == 0)
        glfwTerminate();
    pthread_mutex_unlock(&glfw_lock);
}

void adv__glfw_make_current(adv_context* ctx) { glfwMakeContextCurrent(ctx->window); }

void adv__glfw_swap(adv_context* ctx) { glfwSwapBuffers(ctx->window); }

void adv__glfw_release_current(void)
{
    pthread_mutex_lock(&glfw_lock);
    if (windows > 0 && glfwGetCurrentContext())
        glfwMakeContextCurrent(NULL);
    pthread_mutex_unlock(&glfw_lock);
}
