/* Procedural images: checker cells, stripe duty cycle, the sphere map's disc and centre. */
#include "advgl_test.h"

#include <advgl/pattern.h>

#include <math.h>

static const float white[4] = { 1, 1, 1, 1 }, black[4] = { 0, 0, 0, 1 };

static void test_checker_cells(void** st)
{
    (void)st;
    adv_image img = { 0 };
    assert_int_equal(adv_pattern_checker(&img, 40, 24, 8, white, black), ADV_OK);
    for (uint32_t y = 0; y < 24; y++)
        for (uint32_t x = 0; x < 40; x++)
            assert_float_equal(adv_image_get(&img, x, y, 0), ((x / 8 + y / 8) % 2) ? 0.0 : 1.0, 0);
    adv_image_deinit(&img);
}

static void test_stripes_duty(void** st)
{
    (void)st;
    adv_image img = { 0 };
    assert_int_equal(adv_pattern_stripes(&img, 256, 4, 0.25f, white, black), ADV_OK);
    int on = 0;
    for (uint32_t x = 0; x < 256; x++)
        on += adv_image_get(&img, x, 0, 0) > 0.5f;
    assert_int_equal(on, 64);                         /* 4 stripes of 16 texels */
    assert_true(adv_image_get(&img, 0, 0, 0) > 0.5f); /* each period starts with its stripe */
    assert_true(adv_image_get(&img, 16, 0, 0) < 0.5f);
    assert_true(adv_image_get(&img, 64, 0, 0) > 0.5f);
    adv_image_deinit(&img);
}

static void test_sphere_map_disc(void** st)
{
    (void)st;
    adv_image img = { 0 };
    assert_int_equal(adv_pattern_sphere_map(&img, 64), ADV_OK);
    /* Outside the unit disc: black; just inside: not black. */
    assert_float_equal(adv_image_get(&img, 0, 0, 0), 0.0, 0);
    assert_float_equal(adv_image_get(&img, 63, 63, 2), 0.0, 0);
    assert_true(adv_image_get(&img, 32, 32, 2) > 0.3f);
    /* Top of the disc reflects the sky (blue dominant), bottom the ground (red >= blue). */
    assert_true(adv_image_get(&img, 32, 6, 2) > adv_image_get(&img, 32, 6, 0));
    assert_true(adv_image_get(&img, 32, 58, 0) >= adv_image_get(&img, 32, 58, 2));
    adv_image_deinit(&img);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_checker_cells),
        cmocka_unit_test(test_stripes_duty),
        cmocka_unit_test(test_sphere_map_disc),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
