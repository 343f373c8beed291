/* advgl_image mipmaps (course 5.2): every filter, wrap mode, pixel type and shape against a
 * double-precision reference written here (a direct 2D sum over level 0 with the widened
 * kernel; the box as area overlaps, level after level), the course's weights, periodicity
 * under repeat, sRGB, the cubic's B and C, and errors. */
#include "advgl_test.h"

#include <advgl/mipmap.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* What a U8 level may miss the exact value by: half a step of rounding, plus float error. */
#define U8_TOLERANCE  (0.5 / 255.0 + 1e-5)
#define F32_TOLERANCE 1e-5

static void setup_log(void)
{
    adv_test_log_capture();
    adv_test_log_clear();
}

/* ---- test images ------------------------------------------------------------------------ */

static uint32_t next_random(uint32_t* s)
{
    *s = *s * 1664525u + 1013904223u;
    return *s >> 8;
}

/* Random values over the whole range: U8 any byte, F32 multiples of 2^-24 in [0, 1). */
static adv_image random_image(uint32_t w, uint32_t h, uint32_t channels, adv_pixel_type type,
                              uint32_t seed)
{
    adv_image img;
    assert_int_equal(adv_image_init(&img, w, h, channels, type, NULL), ADV_OK);
    for (uint32_t y = 0; y < h; y++)
        for (uint32_t x = 0; x < w; x++)
            for (uint32_t c = 0; c < channels; c++) {
                uint32_t r = next_random(&seed);
                if (type == ADV_PIXEL_U8)
                    adv_image_row_u8(&img, y)[x * channels + c] = (uint8_t)(r >> 16);
                else
                    adv_image_row_f32(&img, y)[x * channels + c] = (float)r / 16777216.0f;
            }
    return img;
}

/* ---- the reference, in double ----------------------------------------------------------- */

/* A level in doubles, channel-interleaved. */
typedef struct ref_image {
    uint32_t w, h, c;
    double* v;
} ref_image;

static ref_image ref_alloc(uint32_t w, uint32_t h, uint32_t c)
{
    ref_image r = { w, h, c, calloc((size_t)w * h * c, sizeof(double)) };
    assert_non_null(r.v);
    return r;
}

static double* ref_at(const ref_image* r, uint32_t x, uint32_t y)
{
    return r->v + ((size_t)y * r->w + x) * r->c;
}

static double decode_srgb(double v)
{
    return v <= 0.04045 ? v / 12.92 : pow((v + 0.055) / 1.055, 2.4);
}

static double encode_srgb(double l)
{
    return l <= 0.0031308 ? 12.92 * l : 1.055 * pow(l, 1 / 2.4) - 0.055;
}

static bool is_alpha(uint32_t c, uint32_t channels)
{
    return (channels == 2 && c == 1) || (channels == 4 && c == 3);
}

/* Level 0 as exact doubles, decoded from sRGB when asked (alpha stays linear). */
static ref_image ref_level0(const adv_image* img, bool srgb)
{
    ref_image r = ref_alloc(img->width, img->height, img->channels);
    for (uint32_t y = 0; y < img->height; y++)
        for (uint32_t x = 0; x < img->width; x++)
            for (uint32_t c = 0; c < img->channels; c++) {
                size_t i = (size_t)x * img->channels + c;
                double v = img->type == ADV_PIXEL_U8 ? adv_image_row_u8(img, y)[i] / 255.0
                                                     : adv_image_row_f32(img, y)[i];
                ref_at(&r, x, y)[c] = srgb && !is_alpha(c, img->channels) ? decode_srgb(v) : v;
            }
    return r;
}

/* The Mitchell-Netravali family as in their paper: k(x) = P(|x|) / 6. */
static double ref_cubic(double x, double b, double c)
{
    double a = fabs(x);
    if (a >= 2)
        return 0;
    if (a >= 1)
        return ((-b - 6 * c) * a * a * a + (6 * b + 30 * c) * a * a + (-12 * b - 48 * c) * a +
                8 * b + 24 * c) /
               6;
    return ((12 - 9 * b - 6 * c) * a * a * a + (-18 + 12 * b + 6 * c) * a * a + 6 - 2 * b) / 6;
}

static double ref_kernel(adv_mip_filter f, double x, double b, double c)
{
    return f == ADV_MIP_FILTER_LINEAR ? fmax(0.0, 1.0 - fabs(x)) : ref_cubic(x, b, c);
}

static long ref_edge(long m, long size, adv_mip_wrap wrap)
{
    if (wrap == ADV_MIP_WRAP_CLAMP)
        return m < 0 ? 0 : m >= size ? size - 1 : m;
    return ((m % size) + size) % size;
}

/* LINEAR or CUBIC level (w, h) straight from level 0: for every texel, the 2D sum of
 * kernel(x) * kernel(y) * texel over all level-0 texels the kernel reaches, divided by the
 * sum of the 2D weights. */
static ref_image ref_filtered(const ref_image* l0, uint32_t w, uint32_t h, adv_mip_filter f,
                              adv_mip_wrap wrap, double b, double c)
{
    ref_image out = ref_alloc(w, h, l0->c);
    double s = (double)l0->w / w, t = (double)l0->h / h;
    double radius = f == ADV_MIP_FILTER_LINEAR ? 1 : 2;
    for (uint32_t j = 0; j < h; j++)
        for (uint32_t i = 0; i < w; i++) {
            double cx = (i + 0.5) * s, cy = (j + 0.5) * t, wsum = 0, sum[4] = { 0 };
            for (long n = (long)floor(cy - radius * t) - 1; n <= (long)ceil(cy + radius * t); n++)
                for (long m = (long)floor(cx - radius * s) - 1; m <= (long)ceil(cx + radius * s);
                     m++) {
                    double wt = ref_kernel(f, (m + 0.5 - cx) / s, b, c) *
                                ref_kernel(f, (n + 0.5 - cy) / t, b, c);
                    if (wt == 0)
                        continue;
                    const double* p = ref_at(l0, (uint32_t)ref_edge(m, l0->w, wrap),
                                             (uint32_t)ref_edge(n, l0->h, wrap));
                    for (uint32_t k = 0; k < l0->c; k++)
                        sum[k] += wt * p[k];
                    wsum += wt;
                }
            for (uint32_t k = 0; k < l0->c; k++)
                ref_at(&out, i, j)[k] = sum[k] / wsum;
        }
    return out;
}

/* How much of parent texel p, [p, p + 1), child texel i of a child of m covers, as a
 * fraction of the child's footprint [i * n / m, (i + 1) * n / m). */
static double ref_box_weight(uint32_t p, uint32_t i, uint32_t n, uint32_t m)
{
    double lo = (double)i * n / m, hi = (double)(i + 1) * n / m;
    double overlap = fmin(hi, p + 1.0) - fmax(lo, (double)p);
    return overlap > 0 ? overlap / ((double)n / m) : 0;
}

/* BOX: the next level from `parent`, every child the area average over its footprint. */
static ref_image ref_box_step(const ref_image* parent)
{
    uint32_t w = parent->w > 1 ? parent->w / 2 : 1, h = parent->h > 1 ? parent->h / 2 : 1;
    ref_image out = ref_alloc(w, h, parent->c);
    for (uint32_t j = 0; j < h; j++)
        for (uint32_t i = 0; i < w; i++)
            /* The footprint [i * n / m, (i + 1) * n / m) and a texel on either side. */
            for (uint32_t q = j * parent->h / h; q <= (j + 1) * parent->h / h && q < parent->h; q++)
                for (uint32_t p = i * parent->w / w; p <= (i + 1) * parent->w / w && p < parent->w;
                     p++) {
                    double wt =
                        ref_box_weight(p, i, parent->w, w) * ref_box_weight(q, j, parent->h, h);
                    for (uint32_t k = 0; wt > 0 && k < parent->c; k++)
                        ref_at(&out, i, j)[k] += wt * ref_at(parent, p, q)[k];
                }
    return out;
}

/* Every level's reference, in linear values; levels[0] is level 0. */
static void ref_chain(ref_image* levels, uint32_t count, const ref_image* l0, const adv_mip_desc* d)
{
    levels[0] = ref_alloc(l0->w, l0->h, l0->c);
    memcpy(levels[0].v, l0->v, (size_t)l0->w * l0->h * l0->c * sizeof(double));
    double b = d->cubic_b, c = d->cubic_c;
    if (b == 0 && c == 0)
        b = c = 1.0 / 3.0;
    for (uint32_t k = 1; k < count; k++) {
        uint32_t w = l0->w >> k ? l0->w >> k : 1, h = l0->h >> k ? l0->h >> k : 1;
        levels[k] = d->filter == ADV_MIP_FILTER_BOX
                        ? ref_box_step(&levels[k - 1])
                        : ref_filtered(l0, w, h, d->filter, d->wrap, b, c);
    }
}

/* The largest difference between a level and its reference (encoded to sRGB, and clamped
 * for U8, as the level is stored). */
static double level_error(const adv_image* level, const ref_image* ref, bool srgb)
{
    assert_int_equal(level->width, ref->w);
    assert_int_equal(level->height, ref->h);
    double worst = 0;
    for (uint32_t y = 0; y < ref->h; y++)
        for (uint32_t x = 0; x < ref->w; x++)
            for (uint32_t c = 0; c < ref->c; c++) {
                double e = ref_at(ref, x, y)[c];
                if (srgb && !is_alpha(c, ref->c))
                    e = encode_srgb(e);
                if (level->type == ADV_PIXEL_U8)
                    e = fmin(fmax(e, 0.0), 1.0);
                double got = level->type == ADV_PIXEL_U8
                                 ? adv_image_row_u8(level, y)[x * ref->c + c] / 255.0
                                 : adv_image_row_f32(level, y)[x * ref->c + c];
                double d = fabs(got - e);
                worst = d > worst || isnan(d) ? d : worst;
            }
    return worst;
}

static const char* filter_name(adv_mip_filter f)
{
    return f == ADV_MIP_FILTER_BOX ? "box" : f == ADV_MIP_FILTER_LINEAR ? "linear" : "cubic";
}

/* Generate img's chain with d and check every level against the reference. */
static void check_chain_within(const adv_image* img, const adv_mip_desc* d, const char* what,
                               double tolerance)
{
    adv_mip_chain chain;
    assert_int_equal(adv_mip_generate(&chain, img, d), ADV_OK);
    uint32_t count = adv_mip_level_count(img->width, img->height);
    assert_int_equal(chain.level_count, count);
    ref_image l0 = ref_level0(img, d->srgb), levels[ADV_MIP_MAX_LEVELS];
    ref_chain(levels, count, &l0, d);
    for (uint32_t k = 0; k < count; k++) {
        const adv_image* level = &chain.levels[k];
        assert_int_equal(level->channels, img->channels);
        assert_int_equal(level->type, img->type);
        double e = level_error(level, &levels[k], d->srgb);
        if (!(e <= tolerance))
            fail_msg(
                "%s: %s wrap %s %s %ux%ux%u%s level %u (%ux%u): off by %g (tolerance %g)", what,
                filter_name(d->filter), d->wrap == ADV_MIP_WRAP_CLAMP ? "clamp" : "repeat",
                img->type == ADV_PIXEL_U8 ? "U8" : "F32", img->width, img->height, img->channels,
                d->srgb ? " srgb" : "", k, level->width, level->height, e, tolerance);
        free(levels[k].v);
    }
    free(l0.v);
    adv_mip_chain_deinit(&chain);
}

static void check_chain(const adv_image* img, const adv_mip_desc* d, const char* what)
{
    check_chain_within(img, d, what, img->type == ADV_PIXEL_U8 ? U8_TOLERANCE : F32_TOLERANCE);
}

/* ---- sizes ------------------------------------------------------------------------------ */

static void test_level_count_and_sizes(void** state)
{
    (void)state;
    assert_int_equal(adv_mip_level_count(1, 1), 1);
    assert_int_equal(adv_mip_level_count(64, 32), 7);
    assert_int_equal(adv_mip_level_count(37, 23), 6);
    assert_int_equal(adv_mip_level_count(1, 19), 5);
    assert_int_equal(adv_mip_level_count(0xFFFFFFFFu, 1), 32);
    const uint32_t want[6][2] = { { 37, 23 }, { 18, 11 }, { 9, 5 }, { 4, 2 }, { 2, 1 }, { 1, 1 } };
    for (uint32_t k = 0; k < 6; k++) {
        uint32_t w, h;
        adv_mip_level_size(37, 23, k, &w, &h);
        assert_int_equal(w, want[k][0]);
        assert_int_equal(h, want[k][1]);
    }
    uint32_t w, h;
    adv_mip_level_size(1, 19, 4, &w, &h);
    assert_true(w == 1 && h == 1);
    adv_mip_level_size(1u << 31, 4, 40, &w, &h);
    assert_true(w == 1 && h == 1);
}

/* ---- every filter, wrap, type and shape against the reference --------------------------- */

/* Power of two, non-power-of-two, strips both ways, a tiny image whose kernels wrap around
 * it several times, and rows longer than the vertical pass's 2048-float chunks (and no
 * multiple of 16); channel counts vary so every layout is exercised. */
static const uint32_t shapes[][3] = { { 64, 32, 4 }, { 37, 23, 3 }, { 1, 19, 1 }, { 19, 1, 2 },
                                      { 5, 3, 4 },   { 1, 1, 3 },   { 523, 6, 4 } };

static void test_against_reference(void** state)
{
    (void)state;
    const adv_mip_filter filters[] = { ADV_MIP_FILTER_BOX, ADV_MIP_FILTER_LINEAR,
                                       ADV_MIP_FILTER_CUBIC };
    const adv_mip_wrap wraps[] = { ADV_MIP_WRAP_REPEAT, ADV_MIP_WRAP_CLAMP };
    const adv_pixel_type types[] = { ADV_PIXEL_U8, ADV_PIXEL_F32 };
    for (size_t s = 0; s < sizeof shapes / sizeof shapes[0]; s++)
        for (size_t t = 0; t < 2; t++) {
            adv_image img = random_image(shapes[s][0], shapes[s][1], shapes[s][2], types[t],
                                         (uint32_t)(17 * s + t + 1));
            for (size_t f = 0; f < 3; f++)
                for (size_t w = 0; w < 2; w++)
                    check_chain(&img, &(adv_mip_desc){ .filter = filters[f], .wrap = wraps[w] },
                                "reference");
            adv_image_deinit(&img);
        }
}

/* Values beyond [0, 1] (F32 is unbounded) and a cubic that rings on a hard edge. */
static void test_unbounded_f32_and_u8_clamp(void** state)
{
    (void)state;
    adv_image img;
    assert_int_equal(adv_image_init(&img, 16, 16, 1, ADV_PIXEL_F32, NULL), ADV_OK);
    for (uint32_t y = 0; y < 16; y++)
        for (uint32_t x = 0; x < 16; x++)
            adv_image_row_f32(&img, y)[x] = x < 8 ? -2.0f : 3.0f;
    check_chain(&img, &(adv_mip_desc){ .filter = ADV_MIP_FILTER_CUBIC, .wrap = ADV_MIP_WRAP_CLAMP },
                "unbounded");
    adv_mip_chain chain;
    assert_int_equal(adv_mip_generate(&chain, &img,
                                      &(adv_mip_desc){ .filter = ADV_MIP_FILTER_CUBIC,
                                                       .wrap = ADV_MIP_WRAP_CLAMP }),
                     ADV_OK);
    /* The negative lobes overshoot near the edge: below -2 on the dark side (texel 2 reads
     * level-0 texels 1 to 8, of which 8 is bright, weight -17/2304), above 3 on the other. */
    assert_true(adv_image_row_f32(&chain.levels[1], 0)[2] < -2.0f);
    assert_true(adv_image_row_f32(&chain.levels[1], 0)[5] > 3.0f);
    adv_mip_chain_deinit(&chain);
    adv_image_deinit(&img);

    /* The same edge in U8 (0 and 255): overshoot is clamped, never wrapped around. */
    assert_int_equal(adv_image_init(&img, 16, 16, 1, ADV_PIXEL_U8, NULL), ADV_OK);
    for (uint32_t y = 0; y < 16; y++)
        for (uint32_t x = 0; x < 16; x++)
            adv_image_row_u8(&img, y)[x] = x < 8 ? 0 : 255;
    assert_int_equal(adv_mip_generate(&chain, &img,
                                      &(adv_mip_desc){ .filter = ADV_MIP_FILTER_CUBIC,
                                                       .wrap = ADV_MIP_WRAP_CLAMP }),
                     ADV_OK);
    assert_int_equal(adv_image_row_u8(&chain.levels[1], 0)[2], 0);
    assert_int_equal(adv_image_row_u8(&chain.levels[1], 0)[5], 255);
    adv_mip_chain_deinit(&chain);
    adv_image_deinit(&img);
}

/* ---- the course's weights --------------------------------------------------------------- */

/* Level 1's texel 3 of a 16x1 image as a function of where a single 1 sits in level 0:
 * its 1D weights. */
static void first_level_weights(adv_mip_filter f, double* weights /* 16 */)
{
    for (uint32_t m = 0; m < 16; m++) {
        adv_image img;
        assert_int_equal(adv_image_init(&img, 16, 1, 1, ADV_PIXEL_F32, NULL), ADV_OK);
        adv_image_row_f32(&img, 0)[m] = 1.0f;
        adv_image out;
        assert_int_equal(adv_mip_level(&out, &img, 1, &(adv_mip_desc){ .filter = f }), ADV_OK);
        assert_int_equal(out.width, 8);
        weights[m] = adv_image_row_f32(&out, 0)[3];
        adv_image_deinit(&out);
        adv_image_deinit(&img);
    }
}

static void test_course_weights(void** state)
{
    (void)state;
    double w[16];
    /* Output texel 3 is centred on level-0 texels 6 and 7. */
    first_level_weights(ADV_MIP_FILTER_LINEAR, w);
    const double linear[16] = { [5] = 1 / 8.0, [6] = 3 / 8.0, [7] = 3 / 8.0, [8] = 1 / 8.0 };
    for (int m = 0; m < 16; m++)
        if (fabs(w[m] - linear[m]) > 1e-7)
            fail_msg("linear weight of texel %d: %.9f, expected %.9f", m, w[m], linear[m]);
    /* Mitchell-Netravali (1/3, 1/3) at x = +-1/4, 3/4, 5/4, 7/4, normalised; worked by hand:
     * 901, 295, -27, -17 (over 2304). */
    first_level_weights(ADV_MIP_FILTER_CUBIC, w);
    const double cubic[16] = {
        [3] = -17, [4] = -27, [5] = 295, [6] = 901, [7] = 901, [8] = 295, [9] = -27, [10] = -17
    };
    for (int m = 0; m < 16; m++)
        if (fabs(w[m] - cubic[m] / 2304) > 1e-7)
            fail_msg("cubic weight of texel %d: %.9f, expected %.9f", m, w[m], cubic[m] / 2304);
    first_level_weights(ADV_MIP_FILTER_BOX, w);
    const double box[16] = { [6] = 0.5, [7] = 0.5 };
    for (int m = 0; m < 16; m++)
        assert_true(w[m] == box[m]);
}

/* ---- repeat: periodic in, periodic out -------------------------------------------------- */

/* Level k of img shifted by (dx, dy) texels, with wrap-around. */
static adv_image shifted(const adv_image* img, uint32_t dx, uint32_t dy)
{
    adv_image out;
    assert_int_equal(adv_image_init(&out, img->width, img->height, img->channels, img->type, NULL),
                     ADV_OK);
    size_t px = (size_t)img->channels * adv_pixel_type_size(img->type);
    for (uint32_t y = 0; y < img->height; y++)
        for (uint32_t x = 0; x < img->width; x++)
            memcpy(adv_image_row_u8(&out, (y + dy) % img->height) +
                       (size_t)((x + dx) % img->width) * px,
                   adv_image_row_u8(img, y) + x * px, px);
    return out;
}

/* Shifting level 0 by (3, 1) * 2^k texels shifts level k by (3, 1) texels, at every level k:
 * the largest difference over the levels that can show it. */
static double shift_mismatch(const adv_image* img, const adv_mip_desc* d)
{
    adv_mip_chain base;
    assert_int_equal(adv_mip_generate(&base, img, d), ADV_OK);
    double worst = 0;
    for (uint32_t k = 1; k < base.level_count; k++) {
        adv_image moved = shifted(img, 3u << k, 1u << k), level;
        assert_int_equal(adv_mip_level(&level, &moved, k, d), ADV_OK);
        adv_image expect = shifted(&base.levels[k], 3, 1);
        adv_image_comparison cmp;
        assert_int_equal(adv_image_compare(&cmp, &level, &expect, 0), ADV_OK);
        worst = fmax(worst, cmp.max_abs_diff);
        adv_image_deinit(&expect);
        adv_image_deinit(&level);
        adv_image_deinit(&moved);
    }
    adv_mip_chain_deinit(&base);
    return worst;
}

static void test_repeat_keeps_periodicity(void** state)
{
    (void)state;
    adv_image img = random_image(64, 32, 4, ADV_PIXEL_F32, 99);
    for (adv_mip_filter f = ADV_MIP_FILTER_BOX; f <= ADV_MIP_FILTER_CUBIC; f++) {
        double e = shift_mismatch(&img, &(adv_mip_desc){ .filter = f });
        if (!(e <= 1e-6))
            fail_msg("%s, repeat: shifted input gives levels off by %g", filter_name(f), e);
    }
    /* Clamp is not periodic: the same check must see the edges (so it can fail). */
    for (adv_mip_filter f = ADV_MIP_FILTER_LINEAR; f <= ADV_MIP_FILTER_CUBIC; f++) {
        double e = shift_mismatch(&img, &(adv_mip_desc){ .filter = f, .wrap = ADV_MIP_WRAP_CLAMP });
        if (!(e > 1e-3))
            fail_msg("%s, clamp: expected the edges to break the shift, max diff %g",
                     filter_name(f), e);
    }
    adv_image_deinit(&img);

    /* A 64x64 image tiled from one 16x16 tile: under repeat, level k repeats every
     * 16 / 2^k texels. */
    adv_image tile = random_image(16, 16, 3, ADV_PIXEL_U8, 5), tiled;
    assert_int_equal(adv_image_init(&tiled, 64, 64, 3, ADV_PIXEL_U8, NULL), ADV_OK);
    for (uint32_t y = 0; y < 64; y++)
        for (uint32_t x = 0; x < 64; x++)
            memcpy(adv_image_row_u8(&tiled, y) + 3 * x,
                   adv_image_row_u8(&tile, y % 16) + 3 * (x % 16), 3);
    for (adv_mip_filter f = ADV_MIP_FILTER_BOX; f <= ADV_MIP_FILTER_CUBIC; f++) {
        adv_mip_chain chain;
        assert_int_equal(adv_mip_generate(&chain, &tiled, &(adv_mip_desc){ .filter = f }), ADV_OK);
        for (uint32_t k = 1; k <= 4; k++) {
            const adv_image* l = &chain.levels[k];
            uint32_t period = 16u >> k;
            for (uint32_t y = 0; y < l->height; y++)
                for (uint32_t x = 0; x < 3 * l->width; x++)
                    if (adv_image_row_u8(l, y)[x] !=
                        adv_image_row_u8(l, y % period)[x % (3 * period)])
                        fail_msg("%s level %u: sample %u,%u breaks the period %u", filter_name(f),
                                 k, x, y, period);
        }
        adv_mip_chain_deinit(&chain);
    }
    adv_image_deinit(&tiled);
    adv_image_deinit(&tile);
}

/* ---- sRGB ------------------------------------------------------------------------------- */

static void test_srgb_against_reference(void** state)
{
    (void)state;
    adv_image rgba = random_image(37, 23, 4, ADV_PIXEL_U8, 7);
    adv_image grey_alpha = random_image(19, 8, 2, ADV_PIXEL_U8, 8);
    adv_image rgb_f32 = random_image(20, 13, 3, ADV_PIXEL_F32, 9);
    const adv_image* imgs[] = { &rgba, &grey_alpha, &rgb_f32 };
    for (size_t i = 0; i < 3; i++)
        for (adv_mip_filter f = ADV_MIP_FILTER_BOX; f <= ADV_MIP_FILTER_CUBIC; f++)
            check_chain(imgs[i],
                        &(adv_mip_desc){ .filter = f, .srgb = true, .wrap = ADV_MIP_WRAP_CLAMP },
                        "srgb");
    adv_image_deinit(&rgba);
    adv_image_deinit(&grey_alpha);
    adv_image_deinit(&rgb_f32);

    /* A black and white checkerboard averages to half the light: code 188 in sRGB, where
     * averaging the codes gives 128. Its alpha (0 and 255 alternating too) stays linear. */
    adv_image check;
    assert_int_equal(adv_image_init(&check, 8, 8, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    for (uint32_t y = 0; y < 8; y++)
        for (uint32_t x = 0; x < 8; x++)
            memset(adv_image_row_u8(&check, y) + 4 * x, (x + y) % 2 ? 255 : 0, 4);
    adv_image plain, srgb;
    assert_int_equal(adv_mip_level(&plain, &check, 1, NULL), ADV_OK);
    assert_int_equal(adv_mip_level(&srgb, &check, 1, &(adv_mip_desc){ .srgb = true }), ADV_OK);
    const uint8_t* p = adv_image_row_u8(&plain, 2);
    const uint8_t* s = adv_image_row_u8(&srgb, 2);
    assert_int_equal(p[0], 128);
    assert_int_equal(s[0], 188);
    assert_int_equal(s[2], 188);
    assert_int_equal(s[3], 128);
    adv_image_deinit(&plain);
    adv_image_deinit(&srgb);
    adv_image_deinit(&check);
}

/* ---- the cubic's parameters ------------------------------------------------------------- */

static double chain_difference(const adv_image* img, const adv_mip_desc* a, const adv_mip_desc* b)
{
    adv_mip_chain ca, cb;
    assert_int_equal(adv_mip_generate(&ca, img, a), ADV_OK);
    assert_int_equal(adv_mip_generate(&cb, img, b), ADV_OK);
    double worst = 0;
    for (uint32_t k = 0; k < ca.level_count; k++) {
        adv_image_comparison cmp;
        assert_int_equal(adv_image_compare(&cmp, &ca.levels[k], &cb.levels[k], 0), ADV_OK);
        worst = fmax(worst, cmp.max_abs_diff);
    }
    adv_mip_chain_deinit(&ca);
    adv_mip_chain_deinit(&cb);
    return worst;
}

static void test_cubic_parameters(void** state)
{
    (void)state;
    adv_image img = random_image(37, 23, 4, ADV_PIXEL_F32, 11);
    adv_mip_desc mitchell = { .filter = ADV_MIP_FILTER_CUBIC };
    adv_mip_desc third = { .filter = ADV_MIP_FILTER_CUBIC,
                           .cubic_b = 1.0f / 3,
                           .cubic_c = 1.0f / 3 };
    adv_mip_desc catmull = { .filter = ADV_MIP_FILTER_CUBIC, .cubic_c = 0.5f };
    adv_mip_desc bspline = { .filter = ADV_MIP_FILTER_CUBIC, .cubic_b = 1.0f };
    assert_true(chain_difference(&img, &mitchell, &third) == 0);
    double d1 = chain_difference(&img, &mitchell, &catmull);
    double d2 = chain_difference(&img, &mitchell, &bspline);
    if (!(d1 > 1e-3 && d2 > 1e-3))
        fail_msg("B and C change nothing: %g, %g", d1, d2);
    check_chain(&img, &catmull, "catmull-rom");
    check_chain(&img, &bspline, "b-spline");
    adv_image_deinit(&img);
}

/* ---- one level alone -------------------------------------------------------------------- */

static void test_one_level_equals_chain(void** state)
{
    (void)state;
    adv_image imgs[] = { random_image(37, 23, 4, ADV_PIXEL_U8, 21),
                         random_image(33, 10, 3, ADV_PIXEL_F32, 22) };
    for (size_t i = 0; i < 2; i++)
        for (adv_mip_filter f = ADV_MIP_FILTER_BOX; f <= ADV_MIP_FILTER_CUBIC; f++)
            for (int srgb = 0; srgb < 2; srgb++) {
                adv_mip_desc d = { .filter = f, .srgb = srgb, .wrap = ADV_MIP_WRAP_CLAMP };
                adv_mip_chain chain;
                assert_int_equal(adv_mip_generate(&chain, &imgs[i], &d), ADV_OK);
                for (uint32_t k = 0; k < chain.level_count; k++) {
                    adv_image one;
                    assert_int_equal(adv_mip_level(&one, &imgs[i], k, &d), ADV_OK);
                    adv_test_assert_images_close("one_level", &one, &chain.levels[k], 0);
                    adv_image_deinit(&one);
                }
                adv_mip_chain_deinit(&chain);
            }
    adv_image_deinit(&imgs[0]);
    adv_image_deinit(&imgs[1]);
}

/* A 16384-wide strip: the last levels' kernels span the whole row several times over (65,536
 * taps for the cubic at 1x1), where plain float sums drift by a few 1e-6; the blocked sums
 * stay within the header's 1e-6. */
static void test_wide_kernels_stay_precise(void** state)
{
    (void)state;
    adv_image img = random_image(16384, 2, 1, ADV_PIXEL_F32, 31);
    for (adv_mip_filter f = ADV_MIP_FILTER_LINEAR; f <= ADV_MIP_FILTER_CUBIC; f++)
        for (adv_mip_wrap w = ADV_MIP_WRAP_REPEAT; w <= ADV_MIP_WRAP_CLAMP; w++)
            check_chain_within(&img, &(adv_mip_desc){ .filter = f, .wrap = w }, "wide", 5e-7);
    adv_image_deinit(&img);
}

/* The box carries its levels in double, so every F32 level is its exact value rounded once:
 * within half a float step (2^-25 for values below 1). Carried in float it would drift to
 * one or two steps. */
static void test_box_rounds_once(void** state)
{
    (void)state;
    adv_image imgs[] = { random_image(256, 128, 4, ADV_PIXEL_F32, 41),
                         random_image(75, 41, 3, ADV_PIXEL_F32, 42) };
    for (size_t i = 0; i < 2; i++) {
        check_chain_within(&imgs[i], &(adv_mip_desc){ .filter = ADV_MIP_FILTER_BOX },
                           "box rounding", 0x1p-25 + 1e-12);
        adv_image_deinit(&imgs[i]);
    }
}

/* ---- errors and memory ------------------------------------------------------------------ */

static void test_invalid_desc(void** state)
{
    (void)state;
    setup_log();
    adv_image img = random_image(8, 8, 4, ADV_PIXEL_U8, 3);
    const adv_mip_desc bad[] = {
        { .filter = (adv_mip_filter)7 },
        { .wrap = (adv_mip_wrap)9 },
        { .filter = ADV_MIP_FILTER_CUBIC, .cubic_b = NAN },
        { .filter = ADV_MIP_FILTER_CUBIC, .cubic_c = 1.5f },
        { .filter = ADV_MIP_FILTER_CUBIC, .cubic_b = -0.25f, .cubic_c = 0.5f },
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        adv_mip_chain chain;
        memset(&chain, 0xab, sizeof chain);
        adv_test_log_clear();
        assert_int_equal(adv_mip_generate(&chain, &img, &bad[i]), ADV_ERR_INVALID_ARGUMENT);
        assert_int_equal(chain.level_count, 0);
        assert_null(chain.levels[0].pixels);
        assert_int_equal(adv_test_log_error_count(), 1);
        assert_true(adv_test_log_contains("mipmap"));
        adv_image one;
        assert_int_equal(adv_mip_level(&one, &img, 1, &bad[i]), ADV_ERR_INVALID_ARGUMENT);
        assert_null(one.pixels);
    }
    /* The box ignores the cubic's parameters. */
    adv_mip_chain chain;
    assert_int_equal(adv_mip_generate(&chain, &img, &(adv_mip_desc){ .cubic_b = 5 }), ADV_OK);
    adv_mip_chain_deinit(&chain);
    adv_test_log_clear();
    adv_image one;
    assert_int_equal(adv_mip_level(&one, &img, 4, NULL), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("levels 0 to 3"));
    assert_null(one.pixels);
    adv_image_deinit(&img);
}

static void test_allocator_and_out_of_memory(void** state)
{
    (void)state;
    setup_log();
    adv_image img = random_image(37, 23, 4, ADV_PIXEL_U8, 4);
    for (adv_mip_filter f = ADV_MIP_FILTER_BOX; f <= ADV_MIP_FILTER_CUBIC; f++) {
        bool succeeded = false;
        for (int budget = 0; !succeeded; budget++) {
            adv_test_failing n = { .budget = budget };
            adv_allocator a = adv_test_failing_allocator(&n);
            adv_mip_chain chain;
            adv_test_log_clear();
            adv_result r = adv_mip_generate(
                &chain, &img, &(adv_mip_desc){ .filter = f, .srgb = true, .allocator = &a });
            succeeded = r == ADV_OK;
            if (succeeded) {
                assert_int_equal(chain.level_count, 6);
                assert_true(chain.levels[5].allocator == &a);
            } else {
                assert_int_equal(r, ADV_ERR_OUT_OF_MEMORY);
                assert_int_equal(chain.level_count, 0);
                assert_int_equal(adv_test_log_error_count(), 1);
            }
            adv_mip_chain_deinit(&chain);
            assert_int_equal(n.allocs, n.frees);
            assert_true(budget < 100);
        }
    }
    adv_image_deinit(&img);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_level_count_and_sizes),
        cmocka_unit_test(test_against_reference),
        cmocka_unit_test(test_unbounded_f32_and_u8_clamp),
        cmocka_unit_test(test_course_weights),
        cmocka_unit_test(test_repeat_keeps_periodicity),
        cmocka_unit_test(test_srgb_against_reference),
        cmocka_unit_test(test_cubic_parameters),
        cmocka_unit_test(test_one_level_equals_chain),
        cmocka_unit_test(test_wide_kernels_stay_precise),
        cmocka_unit_test(test_box_rounds_once),
        cmocka_unit_test(test_invalid_desc),
        cmocka_unit_test(test_allocator_and_out_of_memory),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
