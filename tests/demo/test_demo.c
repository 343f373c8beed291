/* test_demo NAME: render one registered demo headless and check that it draws a picture
 * (not uniform, opaque) with no GL error, at its defaults and with every parameter at each end of
 * its range (each choice, for choice parameters). */
#include "advgl_test.h"

#include <advgl/demo.h>

#include <stdio.h>
#include <string.h>

static const adv_demo* demo;

static void render_and_check(const char* label, const float* params)
{
    adv_image img = { 0 };
    adv_run_stats stats = { 0 };
    adv_test_log_clear();
    adv_result r = adv_demo_run(&(adv_run_desc){ .demo = demo,
                                                 .width = 160,
                                                 .height = 120,
                                                 .frames = 2,
                                                 .time = 0.5,
                                                 .params = params,
                                                 .out_image = &img,
                                                 .stats = &stats });
    if (r != ADV_OK)
        fail_msg("%s (%s): adv_demo_run: %s", demo->name, label, adv_result_string(r));
    char name[256];
    snprintf(name, sizeof name, "demo-%s-%s", demo->name, label);
    assert_int_equal(img.width, 160);
    assert_int_equal(img.height, 120);
    assert_int_equal(stats.frames, 2);
    if (stats.gl_errors != 0 || adv_test_log_error_count() != 0) {
        adv_test_save_failure(name, &img, NULL, 0);
        fail_msg("%s (%s): %u GL errors, %d error messages", demo->name, label,
                 (unsigned)stats.gl_errors, adv_test_log_error_count());
    }
    /* The picture is opaque whatever the demo left in destination alpha (adv_run_desc). */
    assert_int_equal(img.channels, 4);
    for (uint32_t y = 0; y < img.height; y++)
        for (uint32_t x = 0; x < img.width; x++)
            if (adv_image_row_u8(&img, y)[4 * x + 3] != 255)
                fail_msg("%s (%s): alpha %u at (%u, %u), not opaque", demo->name, label,
                         adv_image_row_u8(&img, y)[4 * x + 3], x, y);
    if (adv_image_is_uniform(&img)) {
        adv_test_save_failure(name, &img, NULL, 0);
        fail_msg("%s (%s): the picture is one flat colour", demo->name, label);
    }
    adv_image_deinit(&img);
}

static void test_defaults(void** st)
{
    (void)st;
    render_and_check("defaults", NULL);
}

static void test_parameter_extremes(void** st)
{
    (void)st;
    float values[ADV_MAX_PARAMS];
    for (int i = 0; i < demo->param_count; i++) {
        const adv_param* p = &demo->params[i];
        int n_choices = 0;
        while (p->type == ADV_PARAM_CHOICE && p->choices[n_choices])
            n_choices++;
        float ends[64];
        int n = 0;
        if (p->type == ADV_PARAM_CHOICE)
            for (; n < n_choices && n < 64; n++)
                ends[n] = (float)n;
        else
            ends[n++] = p->type == ADV_PARAM_BOOL ? 0.0f : p->min,
            ends[n++] = p->type == ADV_PARAM_BOOL ? 1.0f : p->max;
        for (int k = 0; k < n; k++) {
            adv_demo_params_default(demo, values);
            values[i] = ends[k];
            char label[128];
            adv_demo_param_format(demo, i, ends[k], label, sizeof label);
            render_and_check(label, values);
        }
    }
}

int main(int argc, char** argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: test_demo NAME\n");
        return 2;
    }
    demo = adv_demo_find(argv[1]);
    if (!demo) {
        fprintf(stderr, "test_demo: no demo named '%s'\n", argv[1]);
        return 2;
    }
    adv_test_log_capture();
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults),
        cmocka_unit_test(test_parameter_extremes),
    };
    return cmocka_run_group_tests_name(demo->name, tests, NULL, NULL);
}
