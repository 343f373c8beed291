/* advgl/alpha_trim.h: premultiplication exact per texel (U8 rounded, F32); colour dilation
 * gives every transparent texel the colour of an opaque texel at the brute-force nearest
 * distance and touches nothing else; the tree is a cut-out (alpha 0 or 1, black where
 * transparent), upright (its trunk at the bottom middle), with holes in its crown,
 * deterministic per seed. */
#include "advgl_test.h"

#include <advgl/alpha_trim.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

static uint32_t lcg(uint32_t* s) { return *s = *s * 1664525u + 1013904223u; }

static void test_premultiply(void** st)
{
    (void)st;
    adv_image u8, f32, rgb;
    assert_int_equal(adv_image_init(&u8, 3, 1, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    const uint8_t px[12] = { 255, 128, 3, 0, 200, 100, 50, 128, 255, 255, 255, 255 };
    memcpy(u8.pixels, px, sizeof px);
    assert_int_equal(adv_image_convert(&f32, &u8, 4, ADV_PIXEL_F32), ADV_OK);
    assert_int_equal(adv_alpha_premultiply(&u8), ADV_OK);
    assert_int_equal(adv_alpha_premultiply(&f32), ADV_OK);
    const uint8_t* p = u8.pixels;
    for (int i = 0; i < 12; i++) {
        int k = i % 4, a = px[i - k + 3];
        long expect = k == 3 ? px[i] : lround(px[i] * (a / 255.0));
        assert_int_equal(p[i], expect);
        float e = k == 3 ? px[i] / 255.0f : (px[i] / 255.0f) * (a / 255.0f);
        assert_true(fabsf(((float*)f32.pixels)[i] - e) < 1e-6f);
    }
    assert_int_equal(p[0] + p[1] + p[2], 0); /* alpha 0: black */
    adv_test_log_capture();
    assert_int_equal(adv_image_init(&rgb, 2, 2, 3, ADV_PIXEL_U8, NULL), ADV_OK);
    adv_test_expect_invalid(adv_alpha_premultiply(&rgb), "3 channels");
    adv_test_expect_invalid(adv_alpha_dilate(&rgb, NULL), "3 channels");
    adv_image_deinit(&u8), adv_image_deinit(&f32), adv_image_deinit(&rgb);
}

static void test_dilate_nearest(void** st)
{
    (void)st;
    enum { W = 37, H = 23 };
    adv_image img, before;
    assert_int_equal(adv_image_init(&img, W, H, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    uint32_t seed = 4;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            uint8_t* p = adv_image_row_u8(&img, (uint32_t)y) + 4 * x;
            uint32_t r = lcg(&seed) >> 8;
            bool solid = r % 23 == 0;
            p[0] = (uint8_t)(r >> 3), p[1] = (uint8_t)(r >> 7), p[2] = (uint8_t)(r >> 11);
            p[3] = solid ? (uint8_t)(1 + r % 255) : 0;
            if (!solid)
                p[0] = p[1] = p[2] = 0;
        }
    assert_int_equal(adv_image_convert(&before, &img, 4, ADV_PIXEL_U8), ADV_OK);
    adv_test_counting counting = { 0 };
    adv_allocator a = adv_test_counting_allocator(&counting);
    assert_int_equal(adv_alpha_dilate(&img, &(adv_alpha_dilate_desc){ .allocator = &a }), ADV_OK);
    assert_true(counting.allocs > 0 && counting.allocs == counting.frees);
    int filled = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const uint8_t* p = adv_image_row_u8(&img, (uint32_t)y) + 4 * x;
            const uint8_t* q = adv_image_row_u8(&before, (uint32_t)y) + 4 * x;
            assert_int_equal(p[3], q[3]);
            if (q[3]) {
                assert_memory_equal(p, q, 4);
                continue;
            }
            /* the nearest opaque texels' distance, brute force; the colour is one of theirs */
            long best = -1;
            for (int v = 0; v < H; v++)
                for (int u = 0; u < W; u++)
                    if (adv_image_row_u8(&before, (uint32_t)v)[4 * u + 3]) {
                        long d = (long)(u - x) * (u - x) + (long)(v - y) * (v - y);
                        best = best < 0 || d < best ? d : best;
                    }
            bool match = false;
            for (int v = 0; v < H && !match; v++)
                for (int u = 0; u < W && !match; u++) {
                    const uint8_t* o = adv_image_row_u8(&before, (uint32_t)v) + 4 * u;
                    match = o[3] && (long)(u - x) * (u - x) + (long)(v - y) * (v - y) == best &&
                            memcmp(o, p, 3) == 0;
                }
            assert_true(match);
            filled += p[0] || p[1] || p[2];
        }
    assert_true(filled > W * H / 2); /* the transparent texels were black before */
    adv_image_deinit(&img), adv_image_deinit(&before);
}

static void test_tree(void** st)
{
    (void)st;
    enum { S = 128 };
    adv_image t, again, other;
    assert_int_equal(adv_cutout_tree(&t, S, NULL), ADV_OK);
    assert_int_equal(adv_cutout_tree(&again, S, NULL), ADV_OK);
    assert_int_equal(adv_cutout_tree(&other, S, &(adv_cutout_tree_desc){ .seed = 1 }), ADV_OK);
    assert_memory_equal(t.pixels, again.pixels, t.stride * S);
    assert_true(memcmp(t.pixels, other.pixels, t.stride * S) != 0);
    size_t opaque = 0;
    int top = S, left = S, right = -1;
    for (int y = 0; y < S; y++)
        for (int x = 0; x < S; x++) {
            const uint8_t* p = adv_image_row_u8(&t, (uint32_t)y) + 4 * x;
            assert_true(p[3] == 0 || p[3] == 255);
            if (!p[3]) {
                assert_true(p[0] == 0 && p[1] == 0 && p[2] == 0);
                continue;
            }
            opaque++;
            top = y < top ? y : top, left = x < left ? x : left, right = x > right ? x : right;
        }
    /* the trunk stands at the bottom middle and is brown (red over blue), nothing beside it */
    const uint8_t* foot = adv_image_row_u8(&t, S - 1) + 4 * (S / 2);
    assert_true(foot[3] == 255 && foot[0] > foot[2] && foot[0] > foot[1] / 2);
    assert_int_equal(adv_image_row_u8(&t, S - 1)[4 * 4 + 3], 0);
    /* a crown near the top, green, with holes: transparent texels inside its box */
    assert_true(top < S / 8 && left > 0 && right < S - 1);
    size_t holes = 0, green = 0, crown = 0;
    for (int y = top; y < S / 2; y++)
        for (int x = left; x <= right; x++) {
            const uint8_t* p = adv_image_row_u8(&t, (uint32_t)y) + 4 * x;
            crown++;
            holes += p[3] == 0;
            green += p[3] && p[1] > p[0] && p[1] > p[2];
        }
    print_message("tree: %zu of %d texels opaque; crown box %zu texels, %zu transparent, %zu green\n",
                  opaque, S * S, crown, holes, green);
    assert_true(opaque > S * S / 5 && opaque < S * S * 3 / 4);
    assert_true(holes > crown / 10 && green > crown / 2);
    adv_test_log_capture();
    adv_image bad;
    adv_test_expect_invalid(adv_cutout_tree(&bad, 8, NULL), "size 8");
    adv_image_deinit(&t), adv_image_deinit(&again), adv_image_deinit(&other);
}

/* Opaque runs along row y (top row 0) of a cut-out, and whether both ends are transparent. */
static int opaque_runs(const adv_image* img, uint32_t y, bool* ends_clear)
{
    const uint8_t* row = adv_image_row_u8(img, y);
    int runs = 0;
    for (uint32_t x = 0; x < img->width; x++)
        runs += row[4 * x + 3] && (x == 0 || !row[4 * (x - 1) + 3]);
    *ends_clear = !row[3] && !row[4 * (img->width - 1) + 3];
    return runs;
}

/* The fence as its header draws it, checked at heights in the header's units (v = 0 at the
 * foot): between the rails one board per picket and a gap at both edges, so panels tile; a
 * rail is solid across; above the points nothing. */
static void test_fence(void** st)
{
    (void)st;
    enum { W = 200, H = 100 };
    adv_image f;
    assert_int_equal(adv_cutout_fence(&f, W, H, &(adv_cutout_fence_desc){ .pickets = 7 }), ADV_OK);
#define ROW_AT(v) ((uint32_t)((1.0 - (v)) * H))
    bool ends_clear = false;
    assert_int_equal(opaque_runs(&f, ROW_AT(0.45), &ends_clear), 7); /* between the rails */
    assert_true(ends_clear);
    assert_int_equal(opaque_runs(&f, ROW_AT(0.08), &ends_clear), 7); /* below the low rail */
    assert_int_equal(opaque_runs(&f, ROW_AT(0.23), &ends_clear), 1); /* a rail: one run */
    assert_false(ends_clear);
    assert_int_equal(opaque_runs(&f, ROW_AT(0.67), &ends_clear), 1);
    assert_int_equal(opaque_runs(&f, ROW_AT(0.995), &ends_clear), 0); /* above the points */
    /* the points: at v = 0.92 each board is narrower than at its sides' top */
    int wide = 0, narrow = 0;
    for (uint32_t x = 0; x < W; x++) {
        wide += adv_image_row_u8(&f, ROW_AT(0.80))[4 * x + 3] != 0;
        narrow += adv_image_row_u8(&f, ROW_AT(0.94))[4 * x + 3] != 0;
    }
    print_message("fence: %d opaque texels across at v 0.80, %d at v 0.94\n", wide, narrow);
    assert_true(narrow > 0 && narrow < wide / 2);
    /* gaps are transparent black; wood is light (painted) */
    for (uint32_t y = 0; y < H; y++)
        for (uint32_t x = 0; x < W; x++) {
            const uint8_t* p = adv_image_row_u8(&f, y) + 4 * x;
            assert_true(p[3] == 0 || p[3] == 255);
            assert_true(p[3] ? p[0] > 100 : (p[0] | p[1] | p[2]) == 0);
        }
#undef ROW_AT
    adv_test_log_capture();
    adv_image bad;
    adv_test_expect_invalid(adv_cutout_fence(&bad, 16, 16, &(adv_cutout_fence_desc){ .pickets = 5 }),
                            "5 pickets");
    adv_test_expect_invalid(adv_cutout_fence(&bad, 8, 64, NULL), "8 x 64");
    adv_image_deinit(&f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_premultiply),
        cmocka_unit_test(test_dilate_nearest),
        cmocka_unit_test(test_tree),
        cmocka_unit_test(test_fence),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
