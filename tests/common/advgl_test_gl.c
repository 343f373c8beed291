/* The GL half of the test helpers (links advgl_platform). */
#include "advgl_test.h"
#include "test_canvas.h"

adv_context* adv_test_context(void)
{
    adv_context* ctx = NULL;
    adv_result r = adv_context_create(&ctx, &(adv_context_desc){ 0 });
    if (r != ADV_OK)
        fail_msg("no headless GL context: %s", adv_result_string(r));
    return ctx;
}

void adv_test_assert_no_gl_errors(adv_context* ctx, const char* where)
{
    adv_result r = adv_context_check_errors(ctx, where);
    uint32_t n = adv_context_error_count(ctx);
    if (r != ADV_OK || n != 0)
        fail_msg("%u GL error(s) at %s", (unsigned)n, where);
}

static adv_context* group_ctx;

int adv_test_gl_setup(void** state)
{
    (void)state;
    adv_test_log_capture();
    group_ctx = adv_test_context();
    return 0;
}

int adv_test_gl_teardown(void** state)
{
    (void)state;
    adv_test_log_clear();
    adv_context_destroy(group_ctx);
    group_ctx = NULL;
    return 0;
}

adv_context* adv_test_ctx(void) { return group_ctx; }

int adv_test_canvas_setup(void** state, adv_classic* classic, adv_target* target, int width,
                          int height)
{
    if (adv_test_gl_setup(state) != 0)
        return -1;
    assert_int_equal(adv_classic_init(classic), ADV_OK);
    assert_int_equal(
        adv_target_init(target, &(adv_target_desc){ .width = width, .height = height }), ADV_OK);
    return 0;
}

int adv_test_canvas_teardown(void** state, adv_classic* classic, adv_target* target)
{
    adv_target_deinit(target);
    adv_classic_deinit(classic);
    return adv_test_gl_teardown(state);
}

void adv_test_canvas_clear(const adv_target* target, const float rgba[4])
{
    adv_target_bind(target);
    glClearColor(rgba[0], rgba[1], rgba[2], rgba[3]);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}
