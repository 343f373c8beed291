/* advgl_image mosaicing (course 5.9): the rectangle packer against an independent check of
 * every pair (no overlap, the gutter between them, inside the bin, aligned), its determinism,
 * its occupancy against stb_rect_pack's skyline packer on the same random sets, the
 * smallest-bin search, allocation through the hooks, and errors. */
#include "advgl_test.h"

#include <advgl/anisotropic.h>
#include <advgl/mosaic.h>
#include <advgl/mipmap.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define STB_RECT_PACK_IMPLEMENTATION
#include <stb/stb_rect_pack.h>

static void setup_log(void)
{
    adv_test_log_capture();
    adv_test_log_clear();
}

static uint32_t lcg(uint32_t* s)
{
    *s = *s * 1664525u + 1013904223u;
    return *s >> 8;
}

/* count rectangles with sides in [lo, hi], from seed. */
static adv_pack_rect* random_rects(size_t count, uint32_t lo, uint32_t hi, uint32_t seed)
{
    adv_pack_rect* r = calloc(count, sizeof *r);
    assert_non_null(r);
    for (size_t i = 0; i < count; i++) {
        r[i].w = lo + lcg(&seed) % (hi - lo + 1);
        r[i].h = lo + lcg(&seed) % (hi - lo + 1);
        r[i].x = 12345; /* must be overwritten */
        r[i].packed = true;
    }
    return r;
}

/* The independent check: every packed pair gutter apart along x or y, inside the bin,
 * aligned; sizes unchanged; unpacked ones at (0, 0). */
static void assert_valid(const adv_pack_rect* r, const adv_pack_rect* before, size_t n,
                         const adv_pack_desc* d)
{
    uint64_t g = d->gutter, align = d->align ? d->align : 1;
    for (size_t i = 0; i < n; i++) {
        assert_int_equal(r[i].w, before[i].w);
        assert_int_equal(r[i].h, before[i].h);
        if (!r[i].packed) {
            assert_int_equal(r[i].x, 0);
            assert_int_equal(r[i].y, 0);
            continue;
        }
        if (!r[i].w || !r[i].h)
            continue;
        assert_true((uint64_t)r[i].x + r[i].w <= d->width);
        assert_true((uint64_t)r[i].y + r[i].h <= d->height);
        assert_int_equal(r[i].x % align, 0);
        assert_int_equal(r[i].y % align, 0);
        for (size_t j = 0; j < i; j++) {
            if (!r[j].packed || !r[j].w || !r[j].h)
                continue;
            bool apart = (uint64_t)r[i].x + r[i].w + g <= r[j].x ||
                         (uint64_t)r[j].x + r[j].w + g <= r[i].x ||
                         (uint64_t)r[i].y + r[i].h + g <= r[j].y ||
                         (uint64_t)r[j].y + r[j].h + g <= r[i].y;
            if (!apart)
                fail_msg("rects %zu (%u,%u %ux%u) and %zu (%u,%u %ux%u) closer than gutter %u", i,
                         r[i].x, r[i].y, r[i].w, r[i].h, j, r[j].x, r[j].y, r[j].w, r[j].h,
                         d->gutter);
        }
    }
}

static size_t packed_count(const adv_pack_rect* r, size_t n)
{
    size_t c = 0;
    for (size_t i = 0; i < n; i++)
        c += r[i].packed;
    return c;
}

static void test_random_sets_are_valid(void** state)
{
    (void)state;
    const uint32_t gutters[] = { 0, 1, 3 }, aligns[] = { 0, 1, 4 };
    for (uint32_t seed = 1; seed <= 6; seed++)
        for (int gi = 0; gi < 3; gi++)
            for (int ai = 0; ai < 3; ai++) {
                size_t n = 150;
                adv_pack_rect* r = random_rects(n, 1, 40, seed * 977u);
                adv_pack_rect* before = malloc(n * sizeof *before);
                memcpy(before, r, n * sizeof *r);
                /* 150 rects of mean area ~440 = 66000 texels: 256 x 256 is about full. */
                adv_pack_desc d = { .width = 256, .height = 200 + 20 * seed,
                                    .gutter = gutters[gi], .align = aligns[ai] };
                adv_result res = adv_pack_rects(r, n, &d);
                size_t c = packed_count(r, n);
                assert_int_equal(res, c == n ? ADV_OK : ADV_ERR_LIMIT);
                assert_true(adv_pack_occupancy(r, n, d.width, d.height) > 0.5);
                assert_valid(r, before, n, &d);
                free(r);
                free(before);
            }
    assert_int_equal(adv_test_log_error_count(), 0);
}

static void test_deterministic(void** state)
{
    (void)state;
    size_t n = 200;
    adv_pack_rect* a = random_rects(n, 2, 30, 7);
    adv_pack_rect* b = random_rects(n, 2, 30, 7);
    adv_pack_desc d = { .width = 240, .height = 240, .gutter = 2 };
    adv_pack_rects(a, n, &d);
    adv_pack_rects(b, n, &d);
    assert_memory_equal(a, b, n * sizeof *a);
    /* Packing the result again gives the same (x, y are overwritten, not read). */
    adv_pack_rects(b, n, &d);
    assert_memory_equal(a, b, n * sizeof *a);
    free(a);
    free(b);

    /* A small case worked by hand: sorted 4x4, 4x2, 2x2, 2x2 (index order for ties) in
     * a 6x4 bin: 4x4 at (0,0) leaves free boxes (4,0 2x4); the 4x2 fits nowhere; 2x2 at
     * (4,0), the next 2x2 at (4,2). */
    adv_pack_rect s[4] = { { .w = 2, .h = 2 }, { .w = 4, .h = 2 }, { .w = 4, .h = 4 },
                           { .w = 2, .h = 2 } };
    assert_int_equal(adv_pack_rects(s, 4, &(adv_pack_desc){ .width = 6, .height = 4 }),
                     ADV_ERR_LIMIT);
    assert_true(s[2].packed && s[2].x == 0 && s[2].y == 0);
    assert_false(s[1].packed);
    assert_true(s[0].packed && s[0].x == 4 && s[0].y == 0);
    assert_true(s[3].packed && s[3].x == 4 && s[3].y == 2);
}

static void test_exact_tiling(void** state)
{
    (void)state;
    /* 16 squares of 8 tile a 32 x 32 bin exactly; with gutter 2, 10-texel pitch: 3 x 3 of
     * them fit a 28 x 28 bin (8 + 2 + 8 + 2 + 8), the others not. */
    adv_pack_rect r[16];
    for (int i = 0; i < 16; i++)
        r[i] = (adv_pack_rect){ .w = 8, .h = 8 };
    adv_pack_desc d = { .width = 32, .height = 32 };
    assert_int_equal(adv_pack_rects(r, 16, &d), ADV_OK);
    assert_valid(r, r, 16, &d);
    assert_true(adv_pack_occupancy(r, 16, 32, 32) == 1.0);
    d = (adv_pack_desc){ .width = 28, .height = 28, .gutter = 2 };
    assert_int_equal(adv_pack_rects(r, 16, &d), ADV_ERR_LIMIT);
    assert_int_equal(packed_count(r, 16), 9);
    assert_valid(r, r, 16, &d);
    d.width = 27;
    assert_int_equal(adv_pack_rects(r, 16, &d), ADV_ERR_LIMIT);
    assert_int_equal(packed_count(r, 16), 6);
}

/* stb_rect_pack on the same set, the gutter emulated the same way (rect and bin grown). */
static double stb_occupancy(const adv_pack_rect* in, size_t n, const adv_pack_desc* d)
{
    stbrp_rect* r = calloc(n, sizeof *r);
    stbrp_node* nodes = calloc(d->width + d->gutter, sizeof *nodes);
    assert_true(r && nodes);
    for (size_t i = 0; i < n; i++) {
        r[i].id = (int)i;
        r[i].w = (int)(in[i].w + d->gutter);
        r[i].h = (int)(in[i].h + d->gutter);
    }
    stbrp_context c;
    stbrp_init_target(&c, (int)(d->width + d->gutter), (int)(d->height + d->gutter), nodes,
                      (int)(d->width + d->gutter));
    stbrp_pack_rects(&c, r, (int)n);
    double area = 0;
    for (size_t i = 0; i < n; i++)
        if (r[i].was_packed)
            area += (double)in[i].w * in[i].h;
    free(r);
    free(nodes);
    return area / ((double)d->width * d->height);
}

static void test_occupancy_at_least_stb(void** state)
{
    (void)state;
    struct {
        uint32_t lo, hi, gutter;
        size_t n;
    } sets[] = { { 4, 64, 0, 400 }, { 8, 32, 2, 700 }, { 1, 100, 1, 300 }, { 16, 17, 0, 1100 } };
    for (size_t k = 0; k < sizeof sets / sizeof sets[0]; k++)
        for (uint32_t seed = 1; seed <= 5; seed++) {
            size_t n = sets[k].n;
            adv_pack_rect* r = random_rects(n, sets[k].lo, sets[k].hi, seed * 31u + (uint32_t)k);
            adv_pack_desc d = { .width = 512, .height = 512, .gutter = sets[k].gutter };
            adv_pack_rects(r, n, &d);
            double ours = adv_pack_occupancy(r, n, d.width, d.height);
            double stb = stb_occupancy(r, n, &d);
            print_message("sides %u..%u gutter %u seed %u: occupancy %.4f, stb_rect_pack %.4f\n",
                          sets[k].lo, sets[k].hi, sets[k].gutter, seed, ours, stb);
            assert_true(ours >= stb);
            free(r);
        }
}

static void test_fit_finds_the_smallest_bin(void** state)
{
    (void)state;
    for (uint32_t seed = 1; seed <= 4; seed++) {
        size_t n = 60;
        adv_pack_rect* r = random_rects(n, 3, 50, seed);
        adv_pack_desc d = { .gutter = 1, .align = 2 };
        uint32_t w = 0, h = 0;
        assert_int_equal(adv_pack_rects_fit(r, n, &d, 0, 0, &w, &h), ADV_OK);
        assert_int_equal(w & (w - 1), 0);
        assert_int_equal(h & (h - 1), 0);
        assert_true(w == h || w == 2 * h);
        d.width = w;
        d.height = h;
        assert_valid(r, r, n, &d);
        /* the previous bin of the sequence does not hold them */
        adv_pack_desc smaller = d;
        if (w == h)
            smaller.width = w / 2;
        else
            smaller.height = h / 2;
        assert_int_equal(adv_pack_rects(r, n, &smaller), ADV_ERR_LIMIT);
        free(r);
    }
    /* Too large for the maximum: ADV_ERR_LIMIT, the largest bin's packing left. */
    adv_pack_rect big[3] = { { .w = 60, .h = 60 }, { .w = 60, .h = 60 }, { .w = 10, .h = 10 } };
    uint32_t w = 0, h = 0;
    assert_int_equal(adv_pack_rects_fit(big, 3, &(adv_pack_desc){ 0 }, 64, 100, &w, &h),
                     ADV_ERR_LIMIT);
    assert_int_equal(w, 64);
    assert_int_equal(h, 100);
    assert_int_equal(packed_count(big, 3), 2);
    /* empty set: the 1 x 1 bin */
    assert_int_equal(adv_pack_rects_fit(NULL, 0, &(adv_pack_desc){ 0 }, 0, 0, &w, &h), ADV_OK);
    assert_true(w == 1 && h == 1);
}

static void test_edge_cases(void** state)
{
    (void)state;
    adv_pack_rect r[4] = { { .w = 0, .h = 5 }, { .w = 9, .h = 3 }, { .w = 3, .h = 0 },
                           { .w = 8, .h = 8 } };
    adv_pack_desc d = { .width = 8, .height = 8 };
    /* the 9-wide one cannot fit; zero-area ones pack at the origin */
    assert_int_equal(adv_pack_rects(r, 4, &d), ADV_ERR_LIMIT);
    assert_true(r[0].packed && r[2].packed && r[3].packed && !r[1].packed);
    assert_true(r[0].x == 0 && r[0].y == 0 && r[3].x == 0 && r[3].y == 0);
    assert_int_equal(adv_pack_rects(NULL, 0, &d), ADV_OK);
    assert_true(adv_pack_occupancy(r, 4, 8, 8) == 1.0);
    assert_true(adv_pack_occupancy(r, 4, 0, 8) == 0.0);
}

static void test_errors(void** state)
{
    (void)state;
    setup_log();
    adv_pack_rect r[2] = { { .w = 3, .h = 3, .packed = true }, { .w = 2, .h = 2 } };
    adv_test_expect_invalid(adv_pack_rects(r, 2, &(adv_pack_desc){ .height = 4 }), "desc.width");
    adv_test_expect_invalid(adv_pack_rects(r, 2, &(adv_pack_desc){ .width = 4 }), "desc.height");
    adv_test_expect_invalid(
        adv_pack_rects(r, 2, &(adv_pack_desc){ .width = 4, .height = 4, .align = 3 }),
        "desc.align");
    adv_test_expect_invalid(adv_pack_rects(r, 2,
                                           &(adv_pack_desc){ .width = 4, .height = 4,
                                                             .gutter = ADV_PACK_MAX_SIZE + 1 }),
                            "desc.gutter");
    r[1].w = ADV_PACK_MAX_SIZE + 1;
    adv_test_expect_invalid(adv_pack_rects(r, 2, &(adv_pack_desc){ .width = 4, .height = 4 }),
                            "rects[1]");
    uint32_t w, h;
    adv_test_expect_invalid(
        adv_pack_rects_fit(r, 2, &(adv_pack_desc){ 0 }, 0, 0, &w, &h), "rects[1]");
    assert_true(r[0].packed); /* a refused call touches nothing */
}

static void test_allocation(void** state)
{
    (void)state;
    setup_log();
    size_t n = 300;
    adv_pack_rect* r = random_rects(n, 2, 20, 3);
    adv_test_counting cnt = { 0 };
    adv_allocator ca = adv_test_counting_allocator(&cnt);
    adv_pack_desc d = { .width = 200, .height = 200, .allocator = &ca };
    adv_pack_rects(r, n, &d);
    assert_true(cnt.allocs > 0);
    assert_int_equal(cnt.allocs, cnt.frees);
    /* Every allocation failing in turn: ADV_ERR_OUT_OF_MEMORY, nothing packed, nothing
     * leaked; enough budget: the same packing as malloc's. */
    adv_pack_rect* ref = random_rects(n, 2, 20, 3);
    adv_pack_rects(ref, n, &(adv_pack_desc){ .width = 200, .height = 200 });
    for (int budget = 0;; budget++) {
        adv_test_failing f = { .budget = budget };
        adv_allocator fa = adv_test_failing_allocator(&f);
        d.allocator = &fa;
        adv_result res = adv_pack_rects(r, n, &d);
        assert_int_equal(f.live, 0);
        if (res != ADV_ERR_OUT_OF_MEMORY) {
            assert_memory_equal(r, ref, n * sizeof *r);
            break;
        }
        assert_int_equal(packed_count(r, n), 0);
        assert_true(adv_test_log_contains("out of memory"));
        adv_test_log_clear();
        assert_true(budget < 40);
    }
    free(r);
    free(ref);
}

/* ---- the mosaic ------------------------------------------------------------------------ */

static adv_image random_image(uint32_t w, uint32_t h, uint32_t channels, uint32_t seed)
{
    adv_image img;
    assert_int_equal(adv_image_init(&img, w, h, channels, ADV_PIXEL_U8, NULL), ADV_OK);
    for (uint32_t y = 0; y < h; y++)
        for (uint32_t x = 0; x < w * channels; x++)
            adv_image_row_u8(&img, y)[x] = (uint8_t)(lcg(&seed) >> 16);
    return img;
}

/* The reference's wrap: what GL_REPEAT / GL_CLAMP_TO_EDGE read at index i of n. */
static uint32_t ref_wrap(long i, uint32_t n, adv_mip_wrap wrap)
{
    if (wrap == ADV_MIP_WRAP_CLAMP)
        return i < 0 ? 0 : i >= (long)n ? n - 1 : (uint32_t)i;
    return (uint32_t)(((i % (long)n) + n) % n);
}

static void test_safe_levels(void** state)
{
    (void)state;
    assert_int_equal(adv_mosaic_safe_levels(0, 0, 0, 16, 16), 0);
    assert_int_equal(adv_mosaic_safe_levels(1, 0, 0, 16, 16), 1);
    assert_int_equal(adv_mosaic_safe_levels(8, 8, 8, 16, 16), 4);
    assert_int_equal(adv_mosaic_safe_levels(15, 8, 8, 16, 16), 4); /* 16 > 15 */
    assert_int_equal(adv_mosaic_safe_levels(16, 16, 16, 16, 16), 5);
    assert_int_equal(adv_mosaic_safe_levels(8, 8, 8, 16, 12), 3);  /* 12 = 4 * 3 */
    assert_int_equal(adv_mosaic_safe_levels(8, 4, 8, 16, 16), 3);  /* x = 4 */
    assert_int_equal(adv_mosaic_safe_levels(8, 8, 8, 17, 16), 1);  /* odd width */
}

/* Build a mosaic of images of assorted sizes and wraps; check the layout, every kept level
 * around every image against the image's own level extended by the reference's wrap, the
 * texture matrices, and that texels outside all cells are 0. */
static void test_mosaic_levels(void** state)
{
    (void)state;
    setup_log();
    enum { N = 13 };
    const uint32_t sizes[N][2] = { { 32, 32 }, { 16, 16 }, { 64, 16 }, { 8, 8 },  { 24, 40 },
                                   { 16, 48 }, { 32, 8 },  { 8, 64 },  { 40, 40 }, { 16, 24 },
                                   { 8, 16 },  { 56, 8 },  { 48, 32 } };
    adv_image imgs[N];
    adv_mosaic_image in[N];
    for (int i = 0; i < N; i++) {
        imgs[i] = random_image(sizes[i][0], sizes[i][1], 4, 100u + (uint32_t)i);
        in[i] = (adv_mosaic_image){ &imgs[i], i % 3 ? ADV_MIP_WRAP_CLAMP : ADV_MIP_WRAP_REPEAT };
    }
    adv_mosaic m;
    assert_int_equal(adv_mosaic_build(&m, in, N, &(adv_mosaic_desc){ .levels = 4 }), ADV_OK);
    assert_int_equal(m.chain.level_count, 4);
    assert_int_equal(m.border, 8);
    assert_int_equal(m.width % 8, 0);
    assert_int_equal(m.height % 8, 0);
    adv_mosaic p2;
    assert_int_equal(
        adv_mosaic_build(&p2, in, N, &(adv_mosaic_desc){ .levels = 4, .power_of_two = true }),
        ADV_OK);
    assert_int_equal(p2.width & (p2.width - 1), 0);
    assert_int_equal(p2.height & (p2.height - 1), 0);
    assert_true((uint64_t)m.width * m.height <= (uint64_t)p2.width * p2.height);
    print_message("mosaic of %d images: %u x %u atlas (power of two: %u x %u), border %u\n", N,
                  m.width, m.height, p2.width, p2.height, m.border);
    adv_mosaic_deinit(&p2);
    /* A maximum that is no power of two nor a multiple of 8 bounds the atlas, never sets its
     * size: 300 x 100 with power_of_two gives powers of two (or does not fit), without it
     * multiples of 8. */
    adv_mosaic odd;
    adv_result r = adv_mosaic_build(&odd, in, N, &(adv_mosaic_desc){ .levels = 4,
                                                                     .power_of_two = true,
                                                                     .max_width = 300,
                                                                     .max_height = 100 });
    /* 256 x 64 is too small for the 13 (the old code grew to 300 x 100 and said yes) */
    assert_int_equal(r, ADV_ERR_LIMIT);
    assert_true(adv_test_log_contains("max_width x max_height = 256 x 64"));
    adv_test_log_clear();
    assert_int_equal(adv_mosaic_build(&odd, in, N, &(adv_mosaic_desc){ .levels = 4,
                                                                       .max_width = 300,
                                                                       .max_height = 100 }),
                     ADV_OK);
    print_message("under 300 x 100: %u x %u\n", odd.width, odd.height);
    assert_true(odd.width % 8 == 0 && odd.height % 8 == 0 && odd.width <= 300 &&
                odd.height <= 100);
    adv_mosaic_deinit(&odd);
    /* the cells (image + border) apart, aligned, inside */
    for (int i = 0; i < N; i++) {
        const adv_mosaic_rect* a = &m.rects[i];
        assert_int_equal(a->width, sizes[i][0]);
        assert_int_equal(a->height, sizes[i][1]);
        assert_int_equal(adv_mosaic_safe_levels(m.border, a->x, a->y, a->width, a->height), 4);
        assert_true(a->x >= m.border && a->x + a->width + m.border <= m.width);
        assert_true(a->y >= m.border && a->y + a->height + m.border <= m.height);
        for (int j = 0; j < i; j++) {
            const adv_mosaic_rect* b = &m.rects[j];
            bool apart = a->x + a->width + 2 * m.border <= b->x ||
                         b->x + b->width + 2 * m.border <= a->x ||
                         a->y + a->height + 2 * m.border <= b->y ||
                         b->y + b->height + 2 * m.border <= a->y;
            assert_true(apart);
        }
    }
    for (uint32_t k = 0; k < 4; k++) {
        const adv_image* lv = &m.chain.levels[k];
        assert_int_equal(lv->width, m.width >> k);
        /* covered[] marks every texel inside some cell */
        uint8_t* covered = calloc((size_t)lv->width * lv->height, 1);
        for (int i = 0; i < N; i++) {
            const adv_mosaic_rect* a = &m.rects[i];
            adv_image own;
            assert_int_equal(adv_mip_level(&own, &imgs[i], k,
                                           &(adv_mip_desc){ .wrap = a->wrap }),
                             ADV_OK);
            long b = m.border >> k, x0 = a->x >> k, y0 = a->y >> k;
            for (long j = -b; j < (long)own.height + b; j++)
                for (long q = -b; q < (long)own.width + b; q++) {
                    const uint8_t* got = adv_image_row_u8(lv, (uint32_t)(y0 + j)) + 4 * (x0 + q);
                    const uint8_t* want =
                        adv_image_row_u8(&own, ref_wrap(j, own.height, a->wrap)) +
                        4 * ref_wrap(q, own.width, a->wrap);
                    if (memcmp(got, want, 4))
                        fail_msg("level %u image %d texel (%ld, %ld) differs", k, i, q, j);
                    covered[(size_t)(y0 + j) * lv->width + (size_t)(x0 + q)] = 1;
                }
            adv_image_deinit(&own);
        }
        for (uint32_t y = 0; y < lv->height; y++)
            for (uint32_t x = 0; x < lv->width; x++)
                if (!covered[(size_t)y * lv->width + x])
                    assert_int_equal(adv_image_row_u8(lv, y)[4 * x + 3], 0);
        free(covered);
    }
    /* texture matrices: (0, 0) and (1, 1) to the rectangle's corners */
    for (int i = 0; i < N; i++) {
        float t[16];
        adv_mosaic_texture_matrix(t, &m, (size_t)i);
        const adv_mosaic_rect* a = &m.rects[i];
        assert_float_equal(t[12], (double)a->x / m.width, 1e-7);
        assert_float_equal(t[13], (double)a->y / m.height, 1e-7);
        assert_float_equal(t[0] + t[12], (double)(a->x + a->width) / m.width, 1e-7);
        assert_float_equal(t[5] + t[13], (double)(a->y + a->height) / m.height, 1e-7);
        assert_true(t[1] == 0 && t[4] == 0 && t[10] == 1 && t[15] == 1);
    }
    adv_mosaic_deinit(&m);
    adv_mosaic_deinit(&m); /* safe twice */
    for (int i = 0; i < N; i++)
        adv_image_deinit(&imgs[i]);
    assert_int_equal(adv_test_log_error_count(), 0);
}

static void test_mosaic_keeps_fewer_levels(void** state)
{
    (void)state;
    setup_log();
    adv_image a = random_image(16, 16, 3, 1), b = random_image(16, 12, 3, 2);
    adv_mosaic_image in[2] = { { &a, ADV_MIP_WRAP_CLAMP }, { &b, ADV_MIP_WRAP_REPEAT } };
    adv_mosaic m;
    /* 12 = 4 * 3: levels 0..2 only (said at INFO) */
    adv_log_level was = adv_log_get_level();
    adv_log_set_level(ADV_LOG_INFO);
    assert_int_equal(adv_mosaic_build(&m, in, 2, &(adv_mosaic_desc){ .levels = 5 }), ADV_OK);
    assert_int_equal(m.chain.level_count, 3);
    assert_true(adv_test_log_contains("images[1] (16 x 12) keeps 3 levels"));
    adv_log_set_level(was);
    adv_mosaic_deinit(&m);
    /* border 2 keeps two levels; default levels (1): border 1 */
    assert_int_equal(
        adv_mosaic_build(&m, in, 2, &(adv_mosaic_desc){ .levels = 4, .border = 2 }), ADV_OK);
    assert_int_equal(m.chain.level_count, 2);
    adv_mosaic_deinit(&m);
    assert_int_equal(adv_mosaic_build(&m, in, 2, NULL), ADV_OK);
    assert_int_equal(m.chain.level_count, 1);
    assert_int_equal(m.border, 1);
    assert_int_equal(m.width * m.height >= 18 * 18 + 18 * 14, 1);
    adv_mosaic_deinit(&m);
    adv_image_deinit(&a);
    adv_image_deinit(&b);
}

static void test_mosaic_errors(void** state)
{
    (void)state;
    setup_log();
    adv_image a = random_image(8, 8, 4, 1), b = random_image(8, 8, 3, 2);
    adv_mosaic_image in[2] = { { &a, 0 }, { &b, 0 } };
    adv_mosaic m;
    adv_test_expect_invalid(adv_mosaic_build(&m, in, 2, NULL), "images[1] has 3 channels");
    assert_null(m.rects);
    adv_test_expect_invalid(adv_mosaic_build(&m, in, 1, &(adv_mosaic_desc){ .levels = 17 }),
                            "desc.levels");
    adv_test_expect_invalid(
        adv_mosaic_build(&m, in, 1, &(adv_mosaic_desc){ .filter = (adv_mip_filter)9 }),
        "desc.filter");
    in[0].wrap = (adv_mip_wrap)7;
    adv_test_expect_invalid(adv_mosaic_build(&m, in, 1, NULL), "images[0].wrap");
    in[0].wrap = ADV_MIP_WRAP_CLAMP;
    adv_test_expect_invalid(adv_mosaic_build(&m, in, 0, NULL), "no images");
    /* too large for the maximum atlas */
    assert_int_equal(adv_mosaic_build(&m, in, 1,
                                      &(adv_mosaic_desc){ .max_width = 8, .max_height = 8 }),
                     ADV_ERR_LIMIT);
    assert_true(adv_test_log_contains("do not fit"));
    assert_null(m.rects);
    /* every allocation failing in turn */
    for (int budget = 0;; budget++) {
        adv_test_failing f = { .budget = budget };
        adv_allocator fa = adv_test_failing_allocator(&f);
        adv_result r = adv_mosaic_build(&m, in, 1,
                                        &(adv_mosaic_desc){ .levels = 3, .allocator = &fa });
        if (r == ADV_OK) {
            adv_mosaic_deinit(&m);
            assert_int_equal(f.live, 0);
            break;
        }
        assert_int_equal(r, ADV_ERR_OUT_OF_MEMORY);
        assert_int_equal(f.live, 0);
        assert_null(m.rects);
        assert_true(budget < 60);
    }
    adv_image_deinit(&a);
    adv_image_deinit(&b);
}

/* The border fill against the reference wrap, borders wider than the image included. */
static void test_fill_border(void** state)
{
    (void)state;
    for (int wrap = 0; wrap < 2; wrap++) {
        adv_image img = random_image(20, 17, 2, 9);
        uint32_t x = 7, y = 7, w = 5, h = 3, b = 6;
        adv_image orig = random_image(20, 17, 2, 9);
        adv_mosaic_fill_border(&img, x, y, w, h, b, (adv_mip_wrap)wrap);
        for (long j = -(long)b - 1; j < (long)(h + b + 1); j++)
            for (long i = -(long)b - 1; i < (long)(w + b + 1); i++) {
                bool frame = j >= -(long)b && j < (long)(h + b) && i >= -(long)b &&
                             i < (long)(w + b);
                uint32_t sx = frame ? x + ref_wrap(i, w, (adv_mip_wrap)wrap) : (uint32_t)(x + i);
                uint32_t sy = frame ? y + ref_wrap(j, h, (adv_mip_wrap)wrap) : (uint32_t)(y + j);
                const uint8_t* got = adv_image_row_u8(&img, (uint32_t)(y + j)) + 2 * (x + i);
                const uint8_t* want = adv_image_row_u8(&orig, sy) + 2 * sx;
                assert_memory_equal(got, want, 2);
            }
        adv_image_deinit(&img);
        adv_image_deinit(&orig);
    }
}

/* The 5.4 rip-map atlas keeps its grid: its cells tile the atlas exactly (their areas sum
 * to its area), so no packing can be smaller; the packer, given the grid's size, fits them
 * too (the same area, a different layout). */
static void test_ripmap_grid_is_already_tight(void** state)
{
    (void)state;
    const uint32_t sizes[] = { 64, 256 };
    for (int q = 0; q < 2; q++) {
        uint32_t s = sizes[q], aw, ah, n = 0;
        adv_ripmap_atlas_size(s, s, &aw, &ah);
        adv_pack_rect r[100];
        uint64_t area = 0;
        for (uint32_t i = 0; (s >> i) > 0; i++)
            for (uint32_t j = 0; (s >> j) > 0; j++) {
                adv_ripmap_rect c = adv_ripmap_rect_of(s, s, i, j);
                r[n] = (adv_pack_rect){ .w = c.width + 2, .h = c.height + 2 };
                area += (uint64_t)r[n].w * r[n].h;
                n++;
            }
        assert_true(area == (uint64_t)aw * ah);
        assert_int_equal(adv_pack_rects(r, n, &(adv_pack_desc){ .width = aw, .height = ah }),
                         ADV_OK);
        assert_true(adv_pack_occupancy(r, n, aw, ah) == 1.0);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_random_sets_are_valid),
        cmocka_unit_test(test_deterministic),
        cmocka_unit_test(test_exact_tiling),
        cmocka_unit_test(test_occupancy_at_least_stb),
        cmocka_unit_test(test_fit_finds_the_smallest_bin),
        cmocka_unit_test(test_edge_cases),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_allocation),
        cmocka_unit_test(test_safe_levels),
        cmocka_unit_test(test_mosaic_levels),
        cmocka_unit_test(test_mosaic_keeps_fewer_levels),
        cmocka_unit_test(test_mosaic_errors),
        cmocka_unit_test(test_fill_border),
        cmocka_unit_test(test_ripmap_grid_is_already_tight),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
