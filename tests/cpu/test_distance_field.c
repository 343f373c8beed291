/* advgl/distance_field.h: the Felzenszwalb-Huttenlocher transform against a brute-force
 * reference (every pixel against every set pixel, in double) on small random masks, with its
 * nearest pixels; a city-block transform (the negative control) fails the same check; the
 * signed distance field of a disc against the analytic distance to its circle. */
#include "advgl_test.h"

#include <advgl/distance_field.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

static uint32_t lcg(uint32_t* s) { return *s = *s * 1664525u + 1013904223u; }

/* The exact squared distance of every pixel to the nearest set one (INFINITY when none). */
static void brute_force(double* ref, const uint8_t* mask, uint32_t w, uint32_t h)
{
    for (uint32_t y = 0; y < h; y++)
        for (uint32_t x = 0; x < w; x++) {
            double best = INFINITY;
            for (uint32_t v = 0; v < h; v++)
                for (uint32_t u = 0; u < w; u++)
                    if (mask[v * w + u]) {
                        double dx = (double)u - x, dy = (double)v - y;
                        best = fmin(best, dx * dx + dy * dy);
                    }
            ref[y * w + x] = best;
        }
}

/* The negative control: the city-block distance by two chamfer sweeps, squared. */
static void city_block(float* dst, const uint8_t* mask, uint32_t w, uint32_t h)
{
    float big = 1e9f;
    for (uint32_t i = 0; i < w * h; i++)
        dst[i] = mask[i] ? 0.0f : big;
    for (uint32_t y = 0; y < h; y++)
        for (uint32_t x = 0; x < w; x++) {
            float* p = &dst[y * w + x];
            if (x > 0) *p = fminf(*p, p[-1] + 1);
            if (y > 0) *p = fminf(*p, p[-(int)w] + 1);
        }
    for (uint32_t y = h; y-- > 0;)
        for (uint32_t x = w; x-- > 0;) {
            float* p = &dst[y * w + x];
            if (x + 1 < w) *p = fminf(*p, p[1] + 1);
            if (y + 1 < h) *p = fminf(*p, p[w] + 1);
        }
    for (uint32_t i = 0; i < w * h; i++)
        dst[i] = dst[i] >= big ? INFINITY : dst[i] * dst[i];
}

/* The largest |dst - ref| (0 where both are infinite, infinite where one is). */
static double max_error(const float* dst, const double* ref, size_t n)
{
    double e = 0;
    for (size_t i = 0; i < n; i++) {
        if (isinf(ref[i]) && isinf(dst[i]))
            continue;
        e = fmax(e, fabs((double)dst[i] - ref[i]));
    }
    return e;
}

static void test_exact_against_brute_force(void** st)
{
    (void)st;
    static const uint32_t sizes[][2] = { { 1, 1 }, { 1, 17 }, { 19, 1 }, { 13, 7 },
                                         { 32, 32 }, { 40, 23 }, { 5, 48 } };
    /* set-pixel densities from sparse (long distances, many envelope pops) to dense */
    static const uint32_t density[] = { 0, 3, 40, 500, 4000, 30000 };
    uint32_t seed = 17;
    int cases = 0;
    double worst_control = 0;
    for (size_t si = 0; si < sizeof sizes / sizeof *sizes; si++)
        for (size_t di = 0; di < sizeof density / sizeof *density; di++) {
            uint32_t w = sizes[si][0], h = sizes[si][1], n = w * h;
            uint8_t* mask = malloc(n);
            float* dst = malloc(n * sizeof *dst);
            float* control = malloc(n * sizeof *control);
            uint32_t* nearest = malloc(n * sizeof *nearest);
            double* ref = malloc(n * sizeof *ref);
            assert_non_null(mask && dst && control && nearest && ref);
            for (uint32_t i = 0; i < n; i++)
                mask[i] = (lcg(&seed) >> 16) % 65536 < density[di];
            brute_force(ref, mask, w, h);
            assert_int_equal(adv_distance_transform(dst, nearest, mask, w, h, NULL), ADV_OK);
            assert_true(max_error(dst, ref, n) == 0.0);
            for (uint32_t i = 0; i < n; i++) {
                if (isinf(ref[i])) {
                    assert_int_equal(nearest[i], UINT32_MAX);
                    continue;
                }
                /* nearest is a set pixel at exactly that distance */
                assert_true(nearest[i] < n && mask[nearest[i]]);
                double dx = (double)(nearest[i] % w) - i % w, dy = (double)(nearest[i] / w) - i / w;
                assert_true(dx * dx + dy * dy == ref[i]);
            }
            /* the same check rejects a transform that is not Euclidean (where a set pixel
             * lies off both axes of some pixel: every dense enough mask) */
            city_block(control, mask, w, h);
            if (w > 4 && h > 4 && density[di] >= 40)
                worst_control = fmax(worst_control, max_error(control, ref, n));
            cases++;
            free(mask), free(dst), free(control), free(nearest), free(ref);
        }
    assert_int_equal(cases, 42);
    assert_true(worst_control >= 2.0);
}

/* Through the hooks given, everything freed. */
static void test_allocator_and_errors(void** st)
{
    (void)st;
    adv_test_counting counting = { 0 };
    adv_allocator a = adv_test_counting_allocator(&counting);
    uint8_t mask[6] = { 0, 0, 1, 0, 0, 0 };
    float dst[6];
    assert_int_equal(adv_distance_transform(dst, NULL, mask, 3, 2, &a), ADV_OK);
    assert_true(counting.allocs >= 1 && counting.allocs == counting.frees);
    assert_true(dst[0] == 4.0f && dst[2] == 0.0f && dst[3] == 5.0f && dst[5] == 1.0f);
    adv_test_log_capture();
    adv_test_expect_invalid(adv_distance_transform(dst, NULL, mask, 0, 2, NULL), "size 0x2");
    /* one side of 2^31 would overflow the passes' int length: refused before any access */
    adv_test_expect_invalid(adv_distance_transform(dst, NULL, mask, 1u << 31, 1, NULL),
                            "size 2147483648x1");
    adv_image img = { 0 };
    assert_int_equal(adv_image_init(&img, 4, 4, 2, ADV_PIXEL_U8, NULL), ADV_OK);
    adv_image out;
    adv_test_expect_invalid(adv_distance_field_build(&out, &img, &(adv_distance_field_desc){
                                                                     .channel = 3 }),
                            "desc.channel 3");
    assert_null(out.pixels);
    adv_test_expect_invalid(adv_distance_field_build(&out, &img, &(adv_distance_field_desc){
                                                                     .spread = -1 }),
                            "desc.spread");
    /* empty and full shapes: 0 and 1 everywhere */
    assert_int_equal(adv_distance_field_build(&out, &img, NULL), ADV_OK);
    assert_true(adv_image_is_uniform(&out) && adv_image_get(&out, 0, 0, 0) == 0.0f);
    adv_image_deinit(&out);
    memset(img.pixels, 255, img.stride * img.height);
    assert_int_equal(adv_distance_field_build(&out, &img, NULL), ADV_OK);
    assert_true(adv_image_is_uniform(&out) && adv_image_get(&out, 0, 0, 0) == 1.0f);
    adv_image_deinit(&out);
    adv_image_deinit(&img);
}

/* A disc of radius 90 px on a 256 x 256 bitmap, to a 32 x 32 field (downsample 8): the
 * decoded distance at every texel centre within spread of the edge equals the analytic
 * distance to the circle within 0.1 texel (the bitmap's own sampling is 1/2 px = 1/16
 * texel); U8 adds at most half a step of 2 spread / 255. */
static void test_disc_field(void** st)
{
    (void)st;
    const uint32_t n = 256, f = 8;
    const double cx = 128.3, cy = 121.7, radius = 90.0, spread = 4.0;
    adv_image disc;
    assert_int_equal(adv_image_init(&disc, n, n, 1, ADV_PIXEL_U8, NULL), ADV_OK);
    for (uint32_t y = 0; y < n; y++)
        for (uint32_t x = 0; x < n; x++)
            adv_image_set(&disc, x, y, 0, hypot(x + 0.5 - cx, y + 0.5 - cy) <= radius);
    for (int type = 0; type < 2; type++) {
        adv_image df;
        assert_int_equal(adv_distance_field_build(&df, &disc, &(adv_distance_field_desc){
                                                      .downsample = f, .type = (adv_pixel_type)type }),
                         ADV_OK);
        assert_int_equal(df.width, n / f);
        double worst = 0;
        int near_edge = 0;
        for (uint32_t y = 0; y < df.height; y++)
            for (uint32_t x = 0; x < df.width; x++) {
                double exact = (hypot((x + 0.5) * f - cx, (y + 0.5) * f - cy) - radius) / f;
                if (fabs(exact) > spread - 0.5)
                    continue;
                double decoded = (0.5 - adv_image_get(&df, x, y, 0)) * 2 * spread;
                worst = fmax(worst, fabs(decoded - exact));
                near_edge++;
            }
        print_message("disc field (%s): %d texels near the edge, worst error %.4f texel\n",
                      type ? "F32" : "U8", near_edge, worst);
        assert_true(near_edge > 100);
        assert_true(worst < (type ? 0.1 : 0.1 + spread / 255));
        adv_image_deinit(&df);
    }
    adv_image_deinit(&disc);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_exact_against_brute_force),
        cmocka_unit_test(test_allocator_and_errors),
        cmocka_unit_test(test_disc_field),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
