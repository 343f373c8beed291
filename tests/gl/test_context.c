/* Context creation: platform order and failure reasons, 3.3 core, KHR_debug routing and
 * GL error counting. */
#include "advgl_test.h"

#include <advgl/gl.h>
#include <epoxy/egl.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Environment variables saved and cleared for one test, then put back. */
typedef struct saved_env {
    char* display;
    char* wayland;
} saved_env;

static char* dup_env(const char* name)
{
    const char* v = getenv(name);
    return v ? strdup(v) : NULL;
}

static saved_env clear_display(void)
{
    saved_env s = { dup_env("DISPLAY"), dup_env("WAYLAND_DISPLAY") };
    unsetenv("DISPLAY");
    unsetenv("WAYLAND_DISPLAY");
    return s;
}

static void restore_display(saved_env* s)
{
    if (s->display)
        setenv("DISPLAY", s->display, 1);
    if (s->wayland)
        setenv("WAYLAND_DISPLAY", s->wayland, 1);
    free(s->display);
    free(s->wayland);
}

static bool client_extension(const char* name)
{
    const char* exts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    return exts && strstr(exts, name);
}

static void test_headless_context_is_33_core(void** state)
{
    (void)state;
    adv_context* ctx = adv_test_context();
    adv_platform p = adv_context_platform(ctx);
    assert_true(p == ADV_PLATFORM_EGL_SURFACELESS || p == ADV_PLATFORM_EGL_DEVICE ||
                p == ADV_PLATFORM_EGL_DEFAULT);
    /* Mesa (this machine): surfaceless is tried first and works. */
    if (client_extension("EGL_MESA_platform_surfaceless"))
        assert_int_equal(p, ADV_PLATFORM_EGL_SURFACELESS);
    assert_null(adv_context_window(ctx));
    assert_false(adv_context_stereo(ctx));
    adv_context_swap(ctx); /* no-op headless */

    GLint major = 0, minor = 0, profile = 0, flags = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
    assert_true(major * 10 + minor >= 33);
    assert_true(profile & GL_CONTEXT_CORE_PROFILE_BIT);
    assert_true(flags & GL_CONTEXT_FLAG_DEBUG_BIT);
    assert_false(flags & GL_CONTEXT_FLAG_FORWARD_COMPATIBLE_BIT);

    /* Not forward-compatible: the course's wide lines are legal. */
    glLineWidth(3.0f);
    GLfloat width = 0;
    glGetFloatv(GL_LINE_WIDTH, &width);
    assert_float_equal(width, 3.0f, 0.0f);
    glLineWidth(1.0f);

    for (int i = 0; i < 4; i++)
        assert_true(strlen(adv_context_gl_string(ctx, i)) > 0);
    assert_string_equal(adv_context_gl_string(ctx, 2), (const char*)glGetString(GL_VERSION));
    print_message("platform %s, renderer %s, version %s\n", adv_platform_name(p),
                  adv_context_gl_string(ctx, 1), adv_context_gl_string(ctx, 2));
    adv_test_assert_no_gl_errors(ctx, "headless context");
    adv_context_destroy(ctx);
}

static void test_no_debug_context(void** state)
{
    (void)state;
    adv_context* ctx = NULL;
    assert_int_equal(adv_context_create(&ctx, &(adv_context_desc){ .no_debug = true }), ADV_OK);
    GLint flags = 0;
    glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
    assert_false(flags & GL_CONTEXT_FLAG_DEBUG_BIT);
    /* Without the callback, errors still arrive through glGetError. */
    glEnable(0xFFFF);
    assert_int_equal(adv_context_check_errors(ctx, "no-debug glEnable(0xFFFF)"), ADV_ERR_GL);
    assert_int_equal(adv_context_error_count(ctx), 1);
    assert_int_equal(adv_context_check_errors(ctx, "after draining"), ADV_OK);
    adv_context_destroy(ctx);
}

static void test_platform_names(void** state)
{
    (void)state;
    for (int i = 0; i < ADV_PLATFORM_COUNT; i++) {
        adv_platform p = ADV_PLATFORM_COUNT;
        assert_true(adv_platform_parse(&p, adv_platform_name((adv_platform)i)));
        assert_int_equal(p, i);
    }
    assert_string_equal(adv_platform_name(ADV_PLATFORM_EGL_SURFACELESS), "egl-surfaceless");
    adv_platform p = ADV_PLATFORM_AUTO;
    assert_false(adv_platform_parse(&p, "osmesa"));
    assert_false(adv_platform_parse(&p, ""));
}

static void test_glfw_without_display_fails_with_reason(void** state)
{
    (void)state;
    saved_env env = clear_display();
    adv_test_log_capture();
    adv_test_log_clear();
    adv_context* ctx = (adv_context*)&env; /* must be reset to NULL */
    adv_result r = adv_context_create(
        &ctx, &(adv_context_desc){ .platform = ADV_PLATFORM_GLFW, .window = true });
    assert_int_equal(r, ADV_ERR_NO_CONTEXT);
    assert_null(ctx);
    assert_int_equal(adv_test_log_error_count(), 1); /* one message listing every platform */
    assert_true(adv_test_log_contains("glfw: no display: DISPLAY and WAYLAND_DISPLAY unset"));
    adv_test_log_clear();
    restore_display(&env);
}

static void test_window_request_falls_back_to_egl(void** state)
{
    (void)state;
    saved_env env = clear_display();
    adv_context* ctx = NULL;
    assert_int_equal(adv_context_create(&ctx, &(adv_context_desc){ .window = true }), ADV_OK);
    assert_int_not_equal(adv_context_platform(ctx), ADV_PLATFORM_GLFW);
    assert_null(adv_context_window(ctx));
    adv_test_assert_no_gl_errors(ctx, "fallback");
    adv_context_destroy(ctx);
    restore_display(&env);
}

/* Each EGL platform forced: it works, or fails with a reason that names it. */
static void test_forced_egl_platforms(void** state)
{
    (void)state;
    const adv_platform platforms[] = { ADV_PLATFORM_EGL_SURFACELESS, ADV_PLATFORM_EGL_DEVICE,
                                       ADV_PLATFORM_EGL_DEFAULT };
    adv_test_log_capture();
    int worked = 0;
    for (size_t i = 0; i < sizeof platforms / sizeof platforms[0]; i++) {
        adv_test_log_clear();
        adv_context* ctx = NULL;
        adv_result r = adv_context_create(&ctx, &(adv_context_desc){ .platform = platforms[i] });
        if (r == ADV_OK) {
            worked++;
            assert_int_equal(adv_context_platform(ctx), platforms[i]);
            GLint profile = 0;
            glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
            assert_true(profile & GL_CONTEXT_CORE_PROFILE_BIT);
            adv_test_assert_no_gl_errors(ctx, adv_platform_name(platforms[i]));
            adv_context_destroy(ctx);
        } else {
            assert_int_equal(r, ADV_ERR_NO_CONTEXT);
            assert_null(ctx);
            char needle[64];
            snprintf(needle, sizeof needle, "%s: ", adv_platform_name(platforms[i]));
            assert_true(adv_test_log_contains(needle));
            print_message("%s unavailable (expected without a display)\n",
                          adv_platform_name(platforms[i]));
        }
    }
    assert_true(worked >= 1);
    /* Mesa's software device is enumerable: the device platform must work here too. */
    if (client_extension("EGL_MESA_platform_surfaceless"))
        assert_true(worked >= 2);
    adv_test_log_clear();
}

static void test_gl_error_is_counted(void** state)
{
    (void)state;
    adv_test_log_capture();
    adv_test_log_clear();
    adv_context* ctx = adv_test_context();
    assert_int_equal(adv_context_error_count(ctx), 0);
    assert_int_equal(adv_context_check_errors(ctx, "fresh"), ADV_OK);

    glEnable(0xFFFF); /* GL_INVALID_ENUM */
    /* The KHR_debug callback counted it synchronously, inside glEnable. */
    assert_int_equal(adv_context_error_count(ctx), 1);
    assert_true(adv_test_log_contains("API ERROR"));
    assert_int_equal(adv_context_check_errors(ctx, "deliberate glEnable(0xFFFF)"), ADV_ERR_GL);
    assert_true(adv_test_log_contains("GL_INVALID_ENUM at deliberate glEnable(0xFFFF)"));
    /* The drained code is the same error, not a second one. */
    assert_int_equal(adv_context_error_count(ctx), 1);
    /* Reported once: the next check is clean, but the count stays. */
    assert_int_equal(adv_context_check_errors(ctx, "again"), ADV_OK);
    assert_int_equal(adv_context_error_count(ctx), 1);
    adv_test_log_clear();
    adv_context_destroy(ctx);
}

static void test_debug_messages_are_routed(void** state)
{
    (void)state;
    adv_test_log_capture();
    adv_test_log_clear();
    adv_log_level level = adv_log_get_level();
    adv_log_set_level(ADV_LOG_DEBUG);
    adv_context* ctx = adv_test_context();

    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 7,
                         GL_DEBUG_SEVERITY_HIGH, -1, "advgl test note");
    assert_true(adv_test_log_contains("GL APPLICATION OTHER (high, id 7): advgl test note"));
    assert_int_equal(adv_test_log_error_count(), 0);
    assert_int_equal(adv_context_error_count(ctx), 0);

    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_ERROR, 8,
                         GL_DEBUG_SEVERITY_HIGH, -1, "advgl test error");
    assert_true(adv_test_log_contains("GL APPLICATION ERROR (high, id 8): advgl test error"));
    assert_int_equal(adv_test_log_error_count(), 1);
    assert_int_equal(adv_context_error_count(ctx), 1);
    assert_int_equal(adv_context_check_errors(ctx, "inserted error"), ADV_ERR_GL);

    adv_log_set_level(level);
    adv_test_log_clear();
    adv_context_destroy(ctx);
}

/* Two contexts share one EGL display: destroying one must not end the other. */
static void test_two_contexts(void** state)
{
    (void)state;
    adv_context* a = adv_test_context();
    adv_context* b = adv_test_context();
    assert_true(a != b);
    adv_context_destroy(a);
    adv_context_make_current(b);
    adv_target t = { 0 };
    assert_int_equal(adv_target_init(&t, &(adv_target_desc){ .width = 4, .height = 4 }), ADV_OK);
    adv_target_bind(&t);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    adv_image img = { 0 };
    assert_int_equal(adv_target_read(&t, &img, ADV_PIXEL_U8), ADV_OK);
    assert_int_equal(adv_image_row_u8(&img, 0)[0], 255);
    adv_image_deinit(&img);
    adv_target_deinit(&t);
    adv_test_assert_no_gl_errors(b, "second context");
    adv_context_destroy(b);

    /* And a context created after all were destroyed works again (display re-initialised). */
    adv_context* c = adv_test_context();
    assert_true(strlen(adv_context_gl_string(c, 1)) > 0);
    adv_test_assert_no_gl_errors(c, "third context");
    adv_context_destroy(c);
    adv_context_destroy(NULL);
}

/* `gl_test_context window`, run by CTest under xvfb-run (test gl.context_window): a GLFW
 * window context, and switching between it and a headless one on the same thread (EGL after
 * GLX needs the GLX one released). Without a display it fails: it is never skipped. */
static void test_window_context(void** state)
{
    (void)state;
    const char* display = getenv("DISPLAY");
    const char* wayland = getenv("WAYLAND_DISPLAY");
    if (!(display && *display) && !(wayland && *wayland))
        fail_msg("the window case needs a display (run it under xvfb-run)");
    adv_context* win = NULL;
    assert_int_equal(adv_context_create(&win, &(adv_context_desc){ .window = true,
                                                                   .width = 64,
                                                                   .height = 48,
                                                                   .fixed_size = true,
                                                                   .swap_interval = -1 }),
                     ADV_OK);
    assert_int_equal(adv_context_platform(win), ADV_PLATFORM_GLFW);
    assert_non_null(adv_context_window(win));
    GLint profile = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    assert_true(profile & GL_CONTEXT_CORE_PROFILE_BIT);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    adv_image img = { 0 };
    assert_int_equal(adv_gl_read_pixels(&img, 0, 0, 0, 4, 4, ADV_PIXEL_U8), ADV_OK);
    assert_int_equal(adv_image_row_u8(&img, 0)[1], 255);
    adv_image_deinit(&img);
    adv_context_swap(win);

    adv_context* headless = adv_test_context(); /* releases the window's context first */
    assert_int_not_equal(adv_context_platform(headless), ADV_PLATFORM_GLFW);
    adv_test_assert_no_gl_errors(headless, "headless beside a window");
    adv_context_make_current(win);
    adv_test_assert_no_gl_errors(win, "window again");
    adv_context_make_current(headless);
    adv_test_assert_no_gl_errors(headless, "headless again");
    adv_context_destroy(win);
    adv_context_destroy(headless);
}

/* A stereo visual asked for where the window system has none (Xvfb): the window is made
 * without it, and says so; its default framebuffer is not quad-buffered. */
static void test_window_stereo_falls_back(void** state)
{
    (void)state;
    adv_test_log_capture();
    adv_test_log_clear();
    adv_log_level level = adv_log_get_level();
    adv_log_set_level(ADV_LOG_INFO);
    adv_context* win = NULL;
    assert_int_equal(adv_context_create(&win, &(adv_context_desc){ .window = true,
                                                                   .width = 64,
                                                                   .height = 48,
                                                                   .stereo = true,
                                                                   .swap_interval = -1 }),
                     ADV_OK);
    assert_int_equal(adv_context_platform(win), ADV_PLATFORM_GLFW);
    GLboolean stereo = GL_TRUE;
    glGetBooleanv(GL_STEREO, &stereo);
    assert_int_equal(adv_context_stereo(win), stereo == GL_TRUE);
    if (!adv_context_stereo(win))
        assert_true(adv_test_log_contains("no quad-buffered stereo visual"));
    adv_log_set_level(level);
    adv_test_assert_no_gl_errors(win, "stereo window");
    adv_context_destroy(win);
}

int main(int argc, char** argv)
{
    if (argc == 2 && strcmp(argv[1], "window") == 0) {
        const struct CMUnitTest window_tests[] = {
            cmocka_unit_test(test_window_context), cmocka_unit_test(test_window_stereo_falls_back)
        };
        return cmocka_run_group_tests_name("window", window_tests, NULL, NULL);
    }
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_headless_context_is_33_core),
        cmocka_unit_test(test_no_debug_context),
        cmocka_unit_test(test_platform_names),
        cmocka_unit_test(test_glfw_without_display_fails_with_reason),
        cmocka_unit_test(test_window_request_falls_back_to_egl),
        cmocka_unit_test(test_forced_egl_platforms),
        cmocka_unit_test(test_gl_error_is_counted),
        cmocka_unit_test(test_debug_messages_are_routed),
        cmocka_unit_test(test_two_contexts),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
