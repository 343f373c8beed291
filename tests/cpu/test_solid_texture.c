/* 3D textures (course 5.16), the CPU half: the slices are the material sampled at texel
 * centres; wood has the asked-for number of growth rings along a radius (dark latewood bands
 * counted on a line from the pith) and marble dark veins over a small part of its volume;
 * function tables sample both ends of the domain, their texgen planes put the ends on texel
 * centres, and the interpolation bound is exact for a quadratic (h^2 / 4 at the midpoints of
 * f = x^2); bad descriptions are refused naming the field. */
#include "advgl_test.h"

#include <advgl/solid_texture.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

static void test_slices_sample_the_material(void** state)
{
    (void)state;
    enum { N = 12 };
    const adv_solid_desc d = { .material = ADV_SOLID_MARBLE, .size = N, .seed = 3 };
    adv_image s[N];
    memset(s, 0, sizeof s);
    assert_int_equal(adv_solid_slices_build(s, &d), ADV_OK);
    for (int k = 0; k < N; k += 5)
        for (int j = 0; j < N; j += 3)
            for (int i = 0; i < N; i += 2) {
                float c[3];
                adv_solid_color(&d, (i + 0.5) / N, (j + 0.5) / N, (k + 0.5) / N, c);
                for (int ch = 0; ch < 3; ch++)
                    assert_true(fabs(adv_image_get(&s[k], (uint32_t)i, (uint32_t)j,
                                                   (uint32_t)ch) - c[ch]) <= 0.5 / 255 + 1e-6);
            }
    adv_image_slices_deinit(s, N);
}

static double luma(const float c[3]) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

static void test_wood_rings_and_marble_veins(void** state)
{
    (void)state;
    const adv_solid_desc wood = { .rings = 8, .pith_x = 0.5, .pith_y = 0.5 };
    /* Dark latewood bands on a radius of length 0.5 from the pith: 8 rings per unit. */
    int bands = 0;
    bool dark = false;
    for (int i = 0; i <= 2000; i++) {
        float c[3];
        adv_solid_color(&wood, 0.5 + 0.5 * i / 2000.0, 0.5, 0.37, c);
        bool now = luma(c) < 0.4;
        bands += now && !dark;
        dark = now;
    }
    printf("wood: %d latewood bands along a radius of 0.5 at 8 rings per unit\n", bands);
    assert_true(bands >= 3 && bands <= 5);
    /* Marble: mostly white, with dark veins over a few percent of a slice. */
    const adv_solid_desc marble = { .material = ADV_SOLID_MARBLE };
    int veins = 0, white = 0;
    for (int j = 0; j < 100; j++)
        for (int i = 0; i < 100; i++) {
            float c[3];
            adv_solid_color(&marble, i / 100.0, j / 100.0, 0.5, c);
            veins += luma(c) < 0.5;
            white += luma(c) > 0.8;
        }
    printf("marble: %d%% veins, %d%% white\n", veins / 100, white / 100);
    assert_true(veins > 200 && veins < 2500);
    assert_true(white > 6000);
}

static double square_x(double x, double y, double z, void* user)
{
    (void)y, (void)z, (void)user;
    return x * x;
}

static void test_tables(void** state)
{
    (void)state;
    const adv_table3_desc d = { .size = { 5, 3, 2 }, .min = { -1, 0, 2 }, .max = { 1, 4, 3 } };
    adv_image s[2];
    memset(s, 0, sizeof s);
    assert_int_equal(adv_table3_build(s, square_x, NULL, &d), ADV_OK);
    assert_int_equal(s[0].width, 5);
    assert_int_equal(s[0].height, 3);
    assert_true(adv_image_get(&s[1], 0, 2, 0) == 1.0f);  /* x = -1 */
    assert_true(adv_image_get(&s[0], 2, 0, 0) == 0.0f);  /* x = 0 */
    assert_true(adv_image_get(&s[0], 3, 1, 0) == 0.25f); /* x = 0.5 */
    adv_image_slices_deinit(s, 2);
    float planes[3][4];
    adv_table3_texgen_planes(&d, planes);
    const double lo[3] = { -1, 0, 2 }, hi[3] = { 1, 4, 3 };
    const uint32_t n[3] = { 5, 3, 2 };
    for (int a = 0; a < 3; a++) {
        assert_true(fabs(planes[a][a] * lo[a] + planes[a][3] - 0.5 / n[a]) < 1e-6);
        assert_true(fabs(planes[a][a] * hi[a] + planes[a][3] - (1 - 0.5 / n[a])) < 1e-6);
    }
    /* x^2 sampled every h = 0.5: linear interpolation misses by h^2 / 4 at the midpoints */
    const double bound = adv_table3_error_bound(square_x, NULL, &d);
    assert_true(fabs(bound - 0.25 * 0.25) < 1e-6);
}

static void test_bad_input(void** state)
{
    (void)state;
    adv_test_log_capture();
    adv_image s[4];
    memset(s, 0, sizeof s);
    adv_test_expect_invalid(adv_solid_slices_build(s, &(adv_solid_desc){ .size = 2000 }), "size");
    adv_test_expect_invalid(adv_solid_slices_build(s, &(adv_solid_desc){ .rings = -1 }),
                            "rings");
    adv_test_expect_invalid(
        adv_solid_slices_build(s, &(adv_solid_desc){ .light = { 2, 0, 0 } }), "light");
    adv_test_expect_invalid(
        adv_table3_build(s, square_x, NULL, &(adv_table3_desc){ .size = { 1, 4, 4 } }),
        "size[0]");
    adv_test_expect_invalid(adv_table3_build(s, square_x, NULL,
                                             &(adv_table3_desc){ .size = { 4, 4, 4 },
                                                                 .min = { 0, 1, 0 },
                                                                 .max = { 1, 1, 1 } }),
                            "domain");
    assert_null(s[0].pixels);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_slices_sample_the_material),
        cmocka_unit_test(test_wood_rings_and_marble_veins),
        cmocka_unit_test(test_tables),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
