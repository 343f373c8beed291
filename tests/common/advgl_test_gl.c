/* The GL half of the test helpers (links advgl_platform). */
#include "advgl_test.h"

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
