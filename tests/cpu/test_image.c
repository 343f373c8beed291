/* advgl_image: allocation, access, conversion rules, flipping, comparison and the diff. */
#include "advgl_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* cmocka 1.1 has no assert_double_equal. */
#define assert_near(a, b, eps) check_near((a), (b), (eps), #a, __LINE__)
static void check_near(double a, double b, double eps, const char* what, int line)
{
    if (!(fabs(a - b) <= eps))
        fail_msg("line %d: %s = %.17g, expected %.17g (within %g)", line, what, a, b, eps);
}

/* ---- an allocator that counts, to prove who allocates what ------------------------------- */

static void setup_log(void)
{
    adv_test_log_capture();
    adv_test_log_clear();
}

/* ---- init / deinit ----------------------------------------------------------------------- */

static void test_init_shape_and_zeroed(void** state)
{
    (void)state;
    adv_image img;
    assert_int_equal(adv_image_init(&img, 5, 3, 3, ADV_PIXEL_U8, NULL), ADV_OK);
    assert_int_equal(img.width, 5);
    assert_int_equal(img.height, 3);
    assert_int_equal(img.channels, 3);
    assert_int_equal(img.stride, 15);
    for (uint32_t y = 0; y < 3; y++)
        for (uint32_t i = 0; i < 15; i++)
            assert_int_equal(adv_image_row_u8(&img, y)[i], 0);
    adv_image_deinit(&img);
    assert_null(img.pixels);
    assert_int_equal(img.width, 0);
    adv_image_deinit(&img); /* safe on a zeroed struct */

    assert_int_equal(adv_image_init(&img, 7, 2, 2, ADV_PIXEL_F32, NULL), ADV_OK);
    assert_int_equal(img.stride, 7 * 2 * 4);
    assert_true(adv_image_row_f32(&img, 1)[13] == 0.0f);
    adv_image_deinit(&img);
    assert_int_equal(adv_pixel_type_size(ADV_PIXEL_U8), 1);
    assert_int_equal(adv_pixel_type_size(ADV_PIXEL_F32), 4);
}

static void test_init_invalid_arguments(void** state)
{
    (void)state;
    setup_log();
    const uint32_t shapes[][3] = { { 0, 4, 3 }, { 4, 0, 3 }, { 4, 4, 0 }, { 4, 4, 5 } };
    for (size_t i = 0; i < sizeof shapes / sizeof shapes[0]; i++) {
        adv_image img;
        memset(&img, 0xab, sizeof img);
        adv_test_log_clear();
        assert_int_equal(
            adv_image_init(&img, shapes[i][0], shapes[i][1], shapes[i][2], ADV_PIXEL_U8, NULL),
            ADV_ERR_INVALID_ARGUMENT);
        assert_null(img.pixels);
        assert_int_equal(img.width, 0);
        assert_int_equal(adv_test_log_error_count(), 1);
    }
}

static void test_init_limits_before_allocating(void** state)
{
    (void)state;
    setup_log();
    adv_test_counting n = { 0, 0 };
    adv_allocator a = adv_test_counting_allocator(&n);
    adv_image img;
    /* 2^32 pixels: over the pixel limit. */
    assert_int_equal(adv_image_init(&img, 1u << 16, 1u << 16, 1, ADV_PIXEL_U8, &a), ADV_ERR_LIMIT);
    /* 2^31 pixels (allowed) of 16 bytes: 2^35 bytes, over the byte limit. */
    assert_int_equal(adv_image_init(&img, 1u << 16, 1u << 15, 4, ADV_PIXEL_F32, &a), ADV_ERR_LIMIT);
    assert_int_equal(adv_image_init(&img, UINT32_MAX, UINT32_MAX, 4, ADV_PIXEL_F32, &a),
                     ADV_ERR_LIMIT);
    assert_int_equal(n.allocs, 0);
    assert_null(img.pixels);
    assert_true(adv_test_log_contains("exceeds the limit"));
}

static void test_allocator_is_used_and_kept(void** state)
{
    (void)state;
    adv_test_counting n = { 0, 0 };
    adv_allocator a = adv_test_counting_allocator(&n);
    adv_image img, conv;
    assert_int_equal(adv_image_init(&img, 4, 4, 1, ADV_PIXEL_U8, &a), ADV_OK);
    assert_int_equal(n.allocs, 1);
    assert_ptr_equal(img.allocator, &a);
    assert_int_equal(adv_image_convert(&conv, &img, 4, ADV_PIXEL_F32), ADV_OK);
    assert_int_equal(n.allocs, 2);
    adv_image_deinit(&conv);
    adv_image_deinit(&img);
    assert_int_equal(n.frees, 2);
}

/* ---- get / set --------------------------------------------------------------------------- */

static void test_get_set_u8_rounds_and_clamps(void** state)
{
    (void)state;
    adv_image img;
    assert_int_equal(adv_image_init(&img, 2, 2, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    const struct {
        float in;
        uint8_t out;
    } cases[] = {
        { 0.5f, 128 },     { 1.0f / 255.0f, 1 }, { 0.49f / 255.0f, 0 },    { 0.51f / 255.0f, 1 },
        { -1.0f, 0 },      { 2.0f, 255 },        { 254.6f / 255.0f, 255 }, { NAN, 0 },
        { INFINITY, 255 }, { -INFINITY, 0 }
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        adv_image_set(&img, 1, 1, 2, cases[i].in);
        assert_int_equal(adv_image_row_u8(&img, 1)[1 * 4 + 2], cases[i].out);
        assert_true(adv_image_get(&img, 1, 1, 2) == cases[i].out / 255.0f);
    }
    /* Every other sample is untouched. */
    assert_int_equal(adv_image_row_u8(&img, 1)[1 * 4 + 1], 0);
    assert_int_equal(adv_image_row_u8(&img, 1)[1 * 4 + 3], 0);
    adv_image_deinit(&img);
}

static void test_get_set_f32_unbounded(void** state)
{
    (void)state;
    adv_image img;
    assert_int_equal(adv_image_init(&img, 3, 1, 1, ADV_PIXEL_F32, NULL), ADV_OK);
    adv_image_set(&img, 2, 0, 0, 2.5f);
    adv_image_set(&img, 1, 0, 0, -0.25f);
    assert_true(adv_image_get(&img, 2, 0, 0) == 2.5f);
    assert_true(adv_image_get(&img, 1, 0, 0) == -0.25f);
    assert_true(adv_image_row_f32(&img, 0)[2] == 2.5f);
    adv_image_deinit(&img);
}

/* ---- convert ----------------------------------------------------------------------------- */

static void fill_u8(adv_image* img, const uint8_t* values)
{
    memcpy(img->pixels, values, img->stride * img->height);
}

static void test_convert_grey_to_rgb_replicates_and_adds_alpha(void** state)
{
    (void)state;
    adv_image grey, rgb, rgba;
    assert_int_equal(adv_image_init(&grey, 3, 1, 1, ADV_PIXEL_U8, NULL), ADV_OK);
    fill_u8(&grey, (const uint8_t[]){ 0, 77, 255 });
    assert_int_equal(adv_image_convert(&rgb, &grey, 3, ADV_PIXEL_U8), ADV_OK);
    assert_int_equal(adv_image_convert(&rgba, &grey, 4, ADV_PIXEL_U8), ADV_OK);
    const uint8_t want_rgb[] = { 0, 0, 0, 77, 77, 77, 255, 255, 255 };
    const uint8_t want_rgba[] = { 0, 0, 0, 255, 77, 77, 77, 255, 255, 255, 255, 255 };
    assert_memory_equal(rgb.pixels, want_rgb, sizeof want_rgb);
    assert_memory_equal(rgba.pixels, want_rgba, sizeof want_rgba);
    adv_image_deinit(&grey);
    adv_image_deinit(&rgb);
    adv_image_deinit(&rgba);
}

static void test_convert_rgb_to_grey_uses_rec709(void** state)
{
    (void)state;
    adv_image rgba, grey, ga;
    assert_int_equal(adv_image_init(&rgba, 4, 1, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    fill_u8(&rgba,
            (const uint8_t[]){ 255, 0, 0, 10, 0, 255, 0, 20, 0, 0, 255, 30, 200, 100, 50, 40 });
    assert_int_equal(adv_image_convert(&grey, &rgba, 1, ADV_PIXEL_U8), ADV_OK);
    assert_int_equal(adv_image_convert(&ga, &rgba, 2, ADV_PIXEL_U8), ADV_OK);
    /* round(255 * 0.2126) = 54, round(255 * 0.7152) = 182, round(255 * 0.0722) = 18,
     * round(0.2126 * 200 + 0.7152 * 100 + 0.0722 * 50) = round(117.63) = 118. */
    const uint8_t want_grey[] = { 54, 182, 18, 118 };
    const uint8_t want_ga[] = { 54, 10, 182, 20, 18, 30, 118, 40 };
    assert_memory_equal(grey.pixels, want_grey, sizeof want_grey);
    assert_memory_equal(ga.pixels, want_ga, sizeof want_ga);
    adv_image_deinit(&rgba);
    adv_image_deinit(&grey);
    adv_image_deinit(&ga);
}

static void test_convert_alpha_kept_dropped_or_added(void** state)
{
    (void)state;
    adv_image ga, rgba, rgb, rgb2;
    assert_int_equal(adv_image_init(&ga, 2, 1, 2, ADV_PIXEL_U8, NULL), ADV_OK);
    fill_u8(&ga, (const uint8_t[]){ 9, 100, 250, 0 });
    assert_int_equal(adv_image_convert(&rgba, &ga, 4, ADV_PIXEL_U8), ADV_OK);
    assert_memory_equal(rgba.pixels, ((const uint8_t[]){ 9, 9, 9, 100, 250, 250, 250, 0 }), 8);
    assert_int_equal(adv_image_convert(&rgb, &rgba, 3, ADV_PIXEL_U8), ADV_OK);
    assert_memory_equal(rgb.pixels, ((const uint8_t[]){ 9, 9, 9, 250, 250, 250 }), 6);
    assert_int_equal(adv_image_convert(&rgb2, &rgb, 4, ADV_PIXEL_F32), ADV_OK);
    assert_true(adv_image_get(&rgb2, 1, 0, 3) == 1.0f);
    assert_true(adv_image_get(&rgb2, 1, 0, 0) == 250 / 255.0f);
    adv_image_deinit(&ga);
    adv_image_deinit(&rgba);
    adv_image_deinit(&rgb);
    adv_image_deinit(&rgb2);
}

static void test_convert_u8_f32_round_trip_exact(void** state)
{
    (void)state;
    adv_image u8, f32, back;
    assert_int_equal(adv_image_init(&u8, 256, 1, 1, ADV_PIXEL_U8, NULL), ADV_OK);
    for (int i = 0; i < 256; i++)
        adv_image_row_u8(&u8, 0)[i] = (uint8_t)i;
    assert_int_equal(adv_image_convert(&f32, &u8, 1, ADV_PIXEL_F32), ADV_OK);
    for (int i = 0; i < 256; i++)
        assert_true(adv_image_row_f32(&f32, 0)[i] == i / 255.0f);
    assert_int_equal(adv_image_convert(&back, &f32, 1, ADV_PIXEL_U8), ADV_OK);
    assert_memory_equal(back.pixels, u8.pixels, 256);
    adv_image_deinit(&u8);
    adv_image_deinit(&f32);
    adv_image_deinit(&back);
}

static void test_convert_f32_to_u8_clamps_and_rounds(void** state)
{
    (void)state;
    adv_image f, u;
    assert_int_equal(adv_image_init(&f, 6, 1, 1, ADV_PIXEL_F32, NULL), ADV_OK);
    const float in[6] = { -0.2f, 0.5f, 1.5f, 0.002f, 0.998f, NAN };
    memcpy(f.pixels, in, sizeof in);
    assert_int_equal(adv_image_convert(&u, &f, 1, ADV_PIXEL_U8), ADV_OK);
    /* 0.002 * 255 = 0.51 -> 1; 0.998 * 255 = 254.49 -> 254. */
    assert_memory_equal(u.pixels, ((const uint8_t[]){ 0, 128, 255, 1, 254, 0 }), 6);
    adv_image_deinit(&f);
    adv_image_deinit(&u);
}

static void test_convert_f32_same_layout_is_exact_copy(void** state)
{
    (void)state;
    adv_image f, g;
    assert_int_equal(adv_image_init(&f, 3, 2, 3, ADV_PIXEL_F32, NULL), ADV_OK);
    for (uint32_t i = 0; i < 18; i++)
        ((float*)f.pixels)[i] = (float)i * 0.37f - 2.0f; /* out of [0,1]: not clamped */
    assert_int_equal(adv_image_convert(&g, &f, 3, ADV_PIXEL_F32), ADV_OK);
    assert_memory_equal(g.pixels, f.pixels, 18 * sizeof(float));
    adv_image_deinit(&f);
    adv_image_deinit(&g);
}

/* ---- flip / uniform ---------------------------------------------------------------------- */

static void test_flip_rows_wide_and_odd(void** state)
{
    (void)state;
    /* 100 x 4 = 400-byte rows (longer than the swap buffer), odd height. */
    adv_image img;
    assert_int_equal(adv_image_init(&img, 100, 5, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    for (uint32_t y = 0; y < 5; y++)
        for (size_t i = 0; i < img.stride; i++)
            adv_image_row_u8(&img, y)[i] = (uint8_t)(y * 40 + i % 37);
    adv_image_flip_rows(&img);
    for (uint32_t y = 0; y < 5; y++)
        for (size_t i = 0; i < img.stride; i++)
            assert_int_equal(adv_image_row_u8(&img, y)[i], (uint8_t)((4 - y) * 40 + i % 37));
    adv_image_deinit(&img);

    adv_image one;
    assert_int_equal(adv_image_init(&one, 3, 1, 1, ADV_PIXEL_F32, NULL), ADV_OK);
    adv_image_set(&one, 1, 0, 0, 0.75f);
    adv_image_flip_rows(&one);
    assert_true(adv_image_get(&one, 1, 0, 0) == 0.75f);
    adv_image_deinit(&one);
}

static void test_is_uniform(void** state)
{
    (void)state;
    adv_image img;
    assert_int_equal(adv_image_init(&img, 8, 8, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    assert_true(adv_image_is_uniform(&img));
    adv_image_set(&img, 7, 7, 3, 1.0f / 255.0f); /* the very last sample */
    assert_false(adv_image_is_uniform(&img));
    adv_image_deinit(&img);

    assert_int_equal(adv_image_init(&img, 4, 3, 2, ADV_PIXEL_F32, NULL), ADV_OK);
    for (uint32_t y = 0; y < 3; y++)
        for (uint32_t x = 0; x < 4; x++) {
            adv_image_set(&img, x, y, 0, 0.25f);
            adv_image_set(&img, x, y, 1, 2.0f);
        }
    assert_true(adv_image_is_uniform(&img));
    adv_image_set(&img, 2, 1, 0, 0.2500001f);
    assert_false(adv_image_is_uniform(&img));
    adv_image_deinit(&img);

    assert_int_equal(adv_image_init(&img, 1, 1, 1, ADV_PIXEL_U8, NULL), ADV_OK);
    assert_true(adv_image_is_uniform(&img));
    adv_image_deinit(&img);
}

/* ---- compare ----------------------------------------------------------------------------- */

static void test_compare_identical(void** state)
{
    (void)state;
    adv_image a, b;
    assert_int_equal(adv_image_init(&a, 6, 4, 3, ADV_PIXEL_U8, NULL), ADV_OK);
    for (size_t i = 0; i < a.stride * a.height; i++)
        ((uint8_t*)a.pixels)[i] = (uint8_t)(i * 7);
    assert_int_equal(adv_image_convert(&b, &a, 3, ADV_PIXEL_F32), ADV_OK);
    adv_image_comparison c;
    /* U8 against its F32 conversion: the same values on the normalised scale. */
    assert_int_equal(adv_image_compare(&c, &a, &b, 0.0), ADV_OK);
    assert_true(c.max_abs_diff < 1e-7);
    assert_int_equal(c.over_tolerance, 0);
    assert_int_equal(adv_image_compare(&c, &a, &a, 0.0), ADV_OK);
    assert_true(c.max_abs_diff == 0.0);
    assert_true(c.mse == 0.0);
    assert_true(isinf(c.psnr) && c.psnr > 0);
    assert_int_equal(c.over_tolerance, 0);
    adv_image_deinit(&a);
    adv_image_deinit(&b);
}

static void test_compare_one_step(void** state)
{
    (void)state;
    adv_image a, b;
    assert_int_equal(adv_image_init(&a, 8, 5, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    assert_int_equal(adv_image_init(&b, 8, 5, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    adv_image_row_u8(&b, 2)[3 * 4 + 1] = 1; /* pixel (3, 2), green, one step */
    adv_image_comparison c;
    assert_int_equal(adv_image_compare(&c, &a, &b, 0.0), ADV_OK);
    assert_near(c.max_abs_diff, 1.0 / 255.0, 1e-7);
    assert_int_equal(c.max_x, 3);
    assert_int_equal(c.max_y, 2);
    double mse = (1.0 / 255.0) * (1.0 / 255.0) / (8 * 5 * 4);
    assert_near(c.mse / mse, 1.0, 1e-6);
    assert_near(c.psnr, 10.0 * log10(1.0 / mse), 1e-5);
    assert_int_equal(c.over_tolerance, 1);
    /* A tolerance of 1/255 forgives one 8-bit step... */
    assert_int_equal(adv_image_compare(&c, &a, &b, 1.0 / 255.0), ADV_OK);
    assert_int_equal(c.over_tolerance, 0);
    /* ... whatever the types compared, */
    adv_image bf;
    assert_int_equal(adv_image_convert(&bf, &b, 4, ADV_PIXEL_F32), ADV_OK);
    assert_int_equal(adv_image_compare(&c, &a, &bf, 1.0 / 255.0), ADV_OK);
    assert_int_equal(c.over_tolerance, 0);
    assert_int_equal(adv_image_compare(&c, &bf, &a, 1.0 / 255.0), ADV_OK);
    assert_int_equal(c.over_tolerance, 0);
    /* but not two steps, nor a step and a little more. */
    adv_image_row_f32(&bf, 2)[3 * 4 + 1] = 1.0f / 255.0f + 1e-5f;
    assert_int_equal(adv_image_compare(&c, &a, &bf, 1.0 / 255.0), ADV_OK);
    assert_int_equal(c.over_tolerance, 1);
    adv_image_row_u8(&b, 2)[3 * 4 + 1] = 2;
    assert_int_equal(adv_image_compare(&c, &a, &b, 1.0 / 255.0), ADV_OK);
    assert_int_equal(c.over_tolerance, 1);
    adv_image_deinit(&bf);
    adv_image_deinit(&a);
    adv_image_deinit(&b);
}

static void test_compare_first_max_and_counts(void** state)
{
    (void)state;
    adv_image a, b;
    assert_int_equal(adv_image_init(&a, 4, 4, 1, ADV_PIXEL_F32, NULL), ADV_OK);
    assert_int_equal(adv_image_init(&b, 4, 4, 1, ADV_PIXEL_U8, NULL), ADV_OK);
    adv_image_set(&a, 2, 1, 0, 0.5f);  /* max, first in row order */
    adv_image_set(&a, 0, 3, 0, -0.5f); /* same |diff|, later */
    adv_image_set(&a, 3, 0, 0, 0.1f);
    adv_image_comparison c;
    assert_int_equal(adv_image_compare(&c, &a, &b, 0.2), ADV_OK);
    assert_near(c.max_abs_diff, 0.5, 1e-12);
    assert_int_equal(c.max_x, 2);
    assert_int_equal(c.max_y, 1);
    assert_int_equal(c.over_tolerance, 2);
    assert_int_equal(adv_image_compare(&c, &a, &b, 0.0), ADV_OK);
    assert_int_equal(c.over_tolerance, 3);
    assert_near(c.mse, (0.25 + 0.25 + 0.1f * 0.1f) / 16.0, 1e-9);
    adv_image_deinit(&a);
    adv_image_deinit(&b);
}

static void test_compare_nan_is_a_difference(void** state)
{
    (void)state;
    adv_image a, b;
    assert_int_equal(adv_image_init(&a, 2, 1, 1, ADV_PIXEL_F32, NULL), ADV_OK);
    assert_int_equal(adv_image_init(&b, 2, 1, 1, ADV_PIXEL_F32, NULL), ADV_OK);
    adv_image_set(&a, 1, 0, 0, NAN);
    adv_image_comparison c;
    assert_int_equal(adv_image_compare(&c, &a, &b, 0.5), ADV_OK);
    assert_int_equal(c.over_tolerance, 1);
    assert_true(isinf(c.max_abs_diff));
    assert_int_equal(c.max_x, 1);
    adv_image_set(&b, 1, 0, 0, NAN);
    assert_int_equal(adv_image_compare(&c, &a, &b, 0.0), ADV_OK);
    assert_int_equal(c.over_tolerance, 0);
    adv_image_deinit(&a);
    adv_image_deinit(&b);
}

static void test_compare_shape_mismatch(void** state)
{
    (void)state;
    setup_log();
    adv_image a, b, d;
    assert_int_equal(adv_image_init(&a, 4, 4, 3, ADV_PIXEL_U8, NULL), ADV_OK);
    assert_int_equal(adv_image_init(&b, 4, 5, 3, ADV_PIXEL_U8, NULL), ADV_OK);
    adv_image_comparison c;
    assert_int_equal(adv_image_compare(&c, &a, &b, 0.0), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("4 x 4 x 3 vs 4 x 5 x 3"));
    assert_int_equal(adv_image_diff(&d, &a, &b, 0.0), ADV_ERR_INVALID_ARGUMENT);
    assert_null(d.pixels);
    adv_image_deinit(&b);
    assert_int_equal(adv_image_init(&b, 4, 4, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    assert_int_equal(adv_image_compare(&c, &a, &b, 0.0), ADV_ERR_INVALID_ARGUMENT);
    adv_image_deinit(&a);
    adv_image_deinit(&b);
}

/* ---- diff -------------------------------------------------------------------------------- */

static void test_diff_picture(void** state)
{
    (void)state;
    adv_image a, b, d;
    assert_int_equal(adv_image_init(&a, 16, 2, 3, ADV_PIXEL_U8, NULL), ADV_OK);
    for (uint32_t x = 0; x < 16; x++)
        for (uint32_t c = 0; c < 3; c++) {
            adv_image_set(&a, x, 0, c, 1.0f); /* white: the brightest grey */
            adv_image_set(&a, x, 1, c, 0.5f);
        }
    assert_int_equal(adv_image_convert(&b, &a, 3, ADV_PIXEL_F32), ADV_OK);
    /* Row 1: differences growing from one 8-bit step to 0.5 along x (pixels 1..15). */
    for (uint32_t x = 1; x < 16; x++) {
        float step = x == 1 ? 1.0f / 255.0f : (float)x / 30.0f;
        adv_image_set(&b, x, 1, 1, 128.0f / 255.0f + step);
    }
    assert_int_equal(adv_image_diff(&d, &a, &b, 0.0), ADV_OK);
    assert_int_equal(d.width, 16);
    assert_int_equal(d.height, 2);
    assert_int_equal(d.channels, 4);
    assert_int_equal(d.type, ADV_PIXEL_U8);
    const uint8_t* row0 = adv_image_row_u8(&d, 0);
    const uint8_t* row1 = adv_image_row_u8(&d, 1);
    /* Equal pixels: a darkened grey, never as bright as the dimmest red. */
    assert_int_equal(row0[0], row0[1]);
    assert_int_equal(row0[0], row0[2]);
    assert_true(row0[0] > 0 && row0[0] < 128);
    assert_int_equal(row0[3], 255);
    assert_int_equal(row1[0], row1[1]); /* pixel (0, 1) is equal too */
    assert_true(row1[0] < row0[0]);     /* and darker, as a is */
    int last_red = 0;
    for (uint32_t x = 1; x < 16; x++) {
        const uint8_t* p = row1 + 4 * x;
        assert_true(p[0] >= 128); /* one step is plainly red */
        assert_int_equal(p[1], 0);
        assert_int_equal(p[2], 0);
        assert_int_equal(p[3], 255);
        assert_true(p[0] > last_red); /* brighter as the difference grows */
        last_red = p[0];
    }
    /* Within tolerance: grey again. */
    adv_image_deinit(&d);
    assert_int_equal(adv_image_diff(&d, &a, &b, 1.0), ADV_OK);
    for (uint32_t x = 0; x < 16; x++)
        assert_int_equal(adv_image_row_u8(&d, 1)[4 * x + 1], adv_image_row_u8(&d, 1)[4 * x]);
    adv_image_deinit(&d);
    adv_image_deinit(&a);
    adv_image_deinit(&b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_init_shape_and_zeroed),
        cmocka_unit_test(test_init_invalid_arguments),
        cmocka_unit_test(test_init_limits_before_allocating),
        cmocka_unit_test(test_allocator_is_used_and_kept),
        cmocka_unit_test(test_get_set_u8_rounds_and_clamps),
        cmocka_unit_test(test_get_set_f32_unbounded),
        cmocka_unit_test(test_convert_grey_to_rgb_replicates_and_adds_alpha),
        cmocka_unit_test(test_convert_rgb_to_grey_uses_rec709),
        cmocka_unit_test(test_convert_alpha_kept_dropped_or_added),
        cmocka_unit_test(test_convert_u8_f32_round_trip_exact),
        cmocka_unit_test(test_convert_f32_to_u8_clamps_and_rounds),
        cmocka_unit_test(test_convert_f32_same_layout_is_exact_copy),
        cmocka_unit_test(test_flip_rows_wide_and_odd),
        cmocka_unit_test(test_is_uniform),
        cmocka_unit_test(test_compare_identical),
        cmocka_unit_test(test_compare_one_step),
        cmocka_unit_test(test_compare_first_max_and_counts),
        cmocka_unit_test(test_compare_nan_is_a_difference),
        cmocka_unit_test(test_compare_shape_mismatch),
        cmocka_unit_test(test_diff_picture),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
