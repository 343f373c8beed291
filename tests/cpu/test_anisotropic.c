/* advgl_image anisotropic filtering (course 5.4): the rip-map set against a double-precision
 * reference written here (each axis filtered on its own with the widened kernel, the box as
 * repeated halving), the packed layout and its gutters, the texture matrix, the choice of an
 * image from derivatives, the footprint of a polygon against a ray-cast, the runway scene,
 * and errors. */
#include "advgl_test.h"

#include <advgl/anisotropic.h>
#include <cglm/cglm.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define U8_TOLERANCE (1.0 / 255.0)

static void setup_log(void)
{
    adv_test_log_capture();
    adv_test_log_clear();
}

static adv_image random_image(uint32_t w, uint32_t h, uint32_t channels, uint32_t seed)
{
    adv_image img;
    assert_int_equal(adv_image_init(&img, w, h, channels, ADV_PIXEL_U8, NULL), ADV_OK);
    for (uint32_t y = 0; y < h; y++)
        for (uint32_t x = 0; x < w * channels; x++) {
            seed = seed * 1664525u + 1013904223u;
            adv_image_row_u8(&img, y)[x] = (uint8_t)(seed >> 24);
        }
    return img;
}

/* ---- the reference: one axis at a time, in double ----------------------------------------- */

static double ref_kernel(adv_mip_filter f, double u)
{
    u = fabs(u);
    if (f == ADV_MIP_FILTER_LINEAR)
        return u < 1 ? 1 - u : 0;
    const double b = 1.0 / 3.0, c = 1.0 / 3.0; /* Mitchell-Netravali's recommendation */
    if (u < 1)
        return ((12 - 9 * b - 6 * c) * u * u * u + (-18 + 12 * b + 6 * c) * u * u + (6 - 2 * b)) /
               6;
    if (u < 2)
        return ((-b - 6 * c) * u * u * u + (6 * b + 30 * c) * u * u + (-12 * b - 48 * c) * u +
                (8 * b + 24 * c)) /
               6;
    return 0;
}

static long ref_wrap(long m, long n, adv_mip_wrap wrap)
{
    if (wrap == ADV_MIP_WRAP_CLAMP)
        return m < 0 ? 0 : m >= n ? n - 1 : m;
    return ((m % n) + n) % n;
}

/* out[o * step] for o < m from in[k * step] for k < n: the widened kernel. */
static void ref_filter_axis(double* out, const double* in, long n, long m, size_t step,
                            adv_mip_filter f, adv_mip_wrap wrap)
{
    double scale = (double)n / m, radius = f == ADV_MIP_FILTER_LINEAR ? 1 : 2;
    for (long o = 0; o < m; o++) {
        double centre = (o + 0.5) * scale, sum = 0, total = 0;
        for (long k = (long)floor(centre - radius * scale) - 1;
             k <= (long)ceil(centre + radius * scale) + 1; k++) {
            double w = ref_kernel(f, (k + 0.5 - centre) / scale);
            sum += w * in[ref_wrap(k, n, wrap) * step];
            total += w;
        }
        out[o * step] = sum / total;
    }
}

/* The box halved `times` times: the area average of each parent's 2 or 3 texels. */
static void ref_box_axis(double* out, const double* in, long n, int times, size_t step)
{
    double* cur = malloc((size_t)n * sizeof *cur);
    for (long k = 0; k < n; k++)
        cur[k] = in[k * step];
    for (int t = 0; t < times; t++) {
        long m = n > 1 ? n / 2 : 1;
        for (long o = 0; o < m; o++) {
            double lo = (double)o * n / m, hi = (double)(o + 1) * n / m, sum = 0;
            for (long k = 0; k < n; k++)
                sum += fmax(0, fmin(hi, k + 1.0) - fmax(lo, (double)k)) * cur[k];
            cur[o] = sum / (hi - lo);
        }
        n = m;
    }
    for (long o = 0; o < n; o++)
        out[o * step] = cur[o];
    free(cur);
}

static void ref_axis(double* out, const double* in, long n, int level, size_t step,
                     adv_mip_filter f, adv_mip_wrap wrap)
{
    long m = n >> level ? n >> level : 1;
    /* Level 0 is the input itself (a Mitchell cubic at scale 1 would blur it). */
    if (f == ADV_MIP_FILTER_BOX || level == 0)
        ref_box_axis(out, in, n, level, step);
    else
        ref_filter_axis(out, in, n, m, step, f, wrap);
}

static double decode_srgb(double v)
{
    return v <= 0.04045 ? v / 12.92 : pow((v + 0.055) / 1.055, 2.4);
}

static double encode_srgb(double l)
{
    return l <= 0.0031308 ? l * 12.92 : 1.055 * pow(l, 1.0 / 2.4) - 0.055;
}

/* The most image (i, j) of the atlas differs from the reference: rows filtered along s, then
 * columns along t, every channel, in double. */
static double ref_error(const adv_ripmap* rm, const adv_image* src, uint32_t i, uint32_t j,
                        const adv_mip_desc* d)
{
    long w = src->width, h = src->height, C = src->channels;
    long wi = w >> i ? w >> i : 1, hj = h >> j ? h >> j : 1;
    double* in = malloc(sizeof(double) * (size_t)(w * h));
    double* rows = malloc(sizeof(double) * (size_t)(wi * h));
    double* out = malloc(sizeof(double) * (size_t)(wi * hj));
    adv_image img;
    assert_int_equal(adv_ripmap_image(&img, rm, i, j), ADV_OK);
    assert_int_equal(img.width, (uint32_t)wi);
    assert_int_equal(img.height, (uint32_t)hj);
    double worst = 0;
    for (long c = 0; c < C; c++) {
        bool colour = d->srgb && !((C == 2 && c == 1) || (C == 4 && c == 3));
        for (long y = 0; y < h; y++)
            for (long x = 0; x < w; x++) {
                double v = adv_image_get(src, (uint32_t)x, (uint32_t)y, (uint32_t)c);
                in[y * w + x] = colour ? decode_srgb(v) : v;
            }
        for (long y = 0; y < h; y++)
            ref_axis(rows + y * wi, in + y * w, w, (int)i, 1, d->filter, d->wrap);
        for (long x = 0; x < wi; x++)
            ref_axis(out + x, rows + x, h, (int)j, (size_t)wi, d->filter, d->wrap);
        for (long y = 0; y < hj; y++)
            for (long x = 0; x < wi; x++) {
                double ref = fmin(1, fmax(0, out[y * wi + x]));
                ref = colour ? encode_srgb(ref) : ref;
                worst = fmax(
                    worst, fabs(adv_image_get(&img, (uint32_t)x, (uint32_t)y, (uint32_t)c) - ref));
            }
    }
    adv_image_deinit(&img);
    free(in);
    free(rows);
    free(out);
    return worst;
}

static void check_set(uint32_t w, uint32_t h, uint32_t channels, const adv_mip_desc* d)
{
    adv_image src = random_image(w, h, channels, w * 31 + h);
    adv_ripmap rm;
    assert_int_equal(adv_ripmap_generate(&rm, &src, d), ADV_OK);
    assert_int_equal(rm.count_s, adv_mip_level_count(w, 1));
    assert_int_equal(rm.count_t, adv_mip_level_count(h, 1));
    double worst = 0;
    for (uint32_t i = 0; i < rm.count_s; i++)
        for (uint32_t j = 0; j < rm.count_t; j++)
            worst = fmax(worst, ref_error(&rm, &src, i, j, d));
    print_message("%ux%ux%u filter %d wrap %d: worst %.3f/255\n", w, h, channels, (int)d->filter,
                  (int)d->wrap, worst * 255);
    assert_true(worst <= 0.5 / 255.0 + 1e-5); /* rounded once */
    adv_ripmap_deinit(&rm);
    adv_image_deinit(&src);
}

static void test_set_against_reference(void** state)
{
    (void)state;
    static const uint32_t shapes[][3] = { { 32, 16, 4 }, { 23, 12, 3 }, { 1, 9, 1 }, { 8, 1, 2 } };
    for (size_t k = 0; k < sizeof shapes / sizeof shapes[0]; k++)
        for (int f = ADV_MIP_FILTER_BOX; f <= ADV_MIP_FILTER_CUBIC; f++)
            for (int wr = ADV_MIP_WRAP_REPEAT; wr <= ADV_MIP_WRAP_CLAMP; wr++)
                check_set(shapes[k][0], shapes[k][1], shapes[k][2],
                          &(adv_mip_desc){ .filter = (adv_mip_filter)f, .wrap = (adv_mip_wrap)wr });
}

/* sRGB: filtered in linear light, each axis decoded and encoded again in float, stored once. */
static void test_srgb_set_against_reference(void** state)
{
    (void)state;
    for (int f = ADV_MIP_FILTER_BOX; f <= ADV_MIP_FILTER_CUBIC; f++) {
        check_set(16, 8, 4, &(adv_mip_desc){ .filter = (adv_mip_filter)f, .srgb = true });
        check_set(12, 6, 2, &(adv_mip_desc){ .filter = (adv_mip_filter)f, .srgb = true });
    }
}

/* A diagonal image (k, k) of a power-of-two set is mipmap level k. */
static void test_diagonal_is_the_mipmap(void** state)
{
    (void)state;
    adv_image src = random_image(16, 16, 4, 7);
    adv_ripmap rm;
    adv_mip_chain chain;
    adv_mip_desc d = { .filter = ADV_MIP_FILTER_BOX };
    assert_int_equal(adv_ripmap_generate(&rm, &src, &d), ADV_OK);
    assert_int_equal(adv_mip_generate(&chain, &src, &d), ADV_OK);
    for (uint32_t k = 0; k < chain.level_count; k++) {
        adv_image img;
        assert_int_equal(adv_ripmap_image(&img, &rm, k, k), ADV_OK);
        adv_test_assert_images_close("aniso_diagonal", &img, &chain.levels[k], U8_TOLERANCE);
        adv_image_deinit(&img);
    }
    adv_mip_chain_deinit(&chain);
    adv_ripmap_deinit(&rm);
    adv_image_deinit(&src);
}

/* ---- layout --------------------------------------------------------------------------------- */

static void test_layout(void** state)
{
    (void)state;
    uint32_t aw, ah;
    adv_ripmap_atlas_size(8, 4, &aw, &ah);
    assert_int_equal(aw, (8 + 2) + (4 + 2) + (2 + 2) + (1 + 2));
    assert_int_equal(ah, (4 + 2) + (2 + 2) + (1 + 2));
    adv_ripmap_rect r = adv_ripmap_rect_of(8, 4, 2, 1);
    assert_int_equal(r.x, 10 + 6 + 1);
    assert_int_equal(r.y, 6 + 1);
    assert_int_equal(r.width, 2);
    assert_int_equal(r.height, 2);
    adv_ripmap_atlas_size(256, 256, &aw, &ah);
    assert_int_equal(aw, 511 + 18);
    /* No two rectangles (with gutters) overlap, and all lie inside the atlas. */
    adv_ripmap_atlas_size(23, 12, &aw, &ah);
    for (uint32_t i = 0; i < 5; i++)
        for (uint32_t j = 0; j < 4; j++) {
            adv_ripmap_rect a = adv_ripmap_rect_of(23, 12, i, j);
            assert_true(a.x >= 1 && a.x + a.width + 1 <= aw && a.y >= 1 &&
                        a.y + a.height + 1 <= ah);
            if (i > 0) {
                adv_ripmap_rect left = adv_ripmap_rect_of(23, 12, i - 1, j);
                assert_int_equal(left.x + left.width + 2, a.x);
            }
        }
}

static void check_gutters(adv_mip_wrap wrap)
{
    adv_image src = random_image(8, 8, 1, 3);
    adv_ripmap rm;
    assert_int_equal(adv_ripmap_generate(&rm, &src, &(adv_mip_desc){ .wrap = wrap }), ADV_OK);
    const adv_image* a = &rm.atlas;
    for (uint32_t i = 0; i < rm.count_s; i++)
        for (uint32_t j = 0; j < rm.count_t; j++) {
            adv_ripmap_rect r = adv_ripmap_rect_of(8, 8, i, j);
            bool rep = wrap == ADV_MIP_WRAP_REPEAT;
            for (uint32_t y = 0; y < r.height; y++) {
                uint32_t left = rep ? r.width - 1 : 0, right = rep ? 0 : r.width - 1;
                assert_float_equal(adv_image_get(a, r.x - 1, r.y + y, 0),
                                   adv_image_get(a, r.x + left, r.y + y, 0), 0);
                assert_float_equal(adv_image_get(a, r.x + r.width, r.y + y, 0),
                                   adv_image_get(a, r.x + right, r.y + y, 0), 0);
            }
            uint32_t below = rep ? r.height - 1 : 0;
            /* The corner too: diagonal neighbour through both wraps. */
            uint32_t corner_x = rep ? r.width - 1 : 0;
            assert_float_equal(adv_image_get(a, r.x - 1, r.y - 1, 0),
                               adv_image_get(a, r.x + corner_x, r.y + below, 0), 0);
        }
    adv_ripmap_deinit(&rm);
    adv_image_deinit(&src);
}

static void test_gutters_follow_the_wrap_mode(void** state)
{
    (void)state;
    check_gutters(ADV_MIP_WRAP_REPEAT);
    check_gutters(ADV_MIP_WRAP_CLAMP);
}

static void test_texture_matrix(void** state)
{
    (void)state;
    float m[16];
    uint32_t aw, ah;
    adv_ripmap_atlas_size(64, 32, &aw, &ah);
    adv_ripmap_rect r = adv_ripmap_rect_of(64, 32, 1, 3);
    adv_ripmap_texture_matrix(m, 64, 32, 1, 3, 2.0f, 5.0f);
    /* (s0, t0) -> the rectangle's corner, (s0 + 1, t0 + 1) -> the opposite corner. */
    const float corners[2][2] = { { 2, 5 }, { 3, 6 } };
    for (int k = 0; k < 2; k++) {
        float s = m[0] * corners[k][0] + m[4] * corners[k][1] + m[12];
        float t = m[1] * corners[k][0] + m[5] * corners[k][1] + m[13];
        assert_float_equal(s, (r.x + k * r.width) / (float)aw, 1e-6);
        assert_float_equal(t, (r.y + k * r.height) / (float)ah, 1e-6);
    }
    assert_float_equal(m[15], 1, 0);
    assert_float_equal(m[10], 1, 0);
}

/* ---- the choice ---------------------------------------------------------------------------- */

static void test_choose(void** state)
{
    (void)state;
    /* 256 x 256: 1 texel per pixel across, 16 along: image (0, 4). */
    adv_aniso_choice c =
        adv_aniso_choose((double[4]){ 1.0 / 256, 0, 0, -16.0 / 256 }, 256, 256, NULL);
    assert_int_equal(c.i, 0);
    assert_int_equal(c.j, 4);
    assert_float_equal(c.rho_t, 16, 1e-4);
    /* Rounding of log2 at the half: 2^1.49 -> 1, 2^1.51 -> 2; dx and dy both count. */
    c = adv_aniso_choose((double[4]){ 0, pow(2, 1.49) / 64, pow(2, 1.51) / 64, 0 }, 64, 64, NULL);
    assert_int_equal(c.i, 1);
    assert_int_equal(c.j, 2);
    /* Magnification -> 0; beyond the smallest image -> the last one. */
    c = adv_aniso_choose((double[4]){ 0.001, 0, 0, 100 }, 64, 32, NULL);
    assert_int_equal(c.i, 0);
    assert_int_equal(c.j, 5);
    /* The ratio limit raises the smaller reduction. */
    c = adv_aniso_choose((double[4]){ 1.0 / 256, 0, 0, 64.0 / 256 }, 256, 256,
                         &(adv_aniso_desc){ .max_ratio_log2 = 2 });
    assert_int_equal(c.i, 4);
    assert_int_equal(c.j, 6);
    c = adv_aniso_choose((double[4]){ NAN, 0, 0, 0 }, 16, 16, NULL);
    assert_int_equal(c.i, 4);
    assert_int_equal(c.j, 0);
}

/* A quad filling an identity-projected viewport: s and t grow one texture per viewport. */
static void test_footprint_of_a_facing_quad(void** state)
{
    (void)state;
    const float pos[] = { -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0 };
    const float st[] = { 0, 0, 1, 0, 1, 1, 0, 1 };
    mat4 id = GLM_MAT4_IDENTITY_INIT;
    double d[4];
    assert_true(
        adv_aniso_polygon_derivatives(d, pos, st, 4, (float*)id, (float[4]){ 10, 20, 100, 50 }));
    assert_float_equal(d[0], 1.0 / 100, 1e-12);
    assert_float_equal(d[1], 0, 1e-12);
    assert_float_equal(d[2], 0, 1e-12);
    assert_float_equal(d[3], 1.0 / 50, 1e-12);
}

/* The runway in perspective: dt/dy at the quad's centre against the ray-cast t(y) of the
 * plane y = -h seen by a pinhole looking down -z (t = distance / segment length). */
static void test_footprint_in_perspective(void** state)
{
    (void)state;
    enum { SEGMENTS = 8 };
    float pos[SEGMENTS * 12], st[SEGMENTS * 8];
    const float len = 2.0f, height = 0.5f, H = 200;
    adv_aniso_runway_quads(pos, st, SEGMENTS, 1.0f, len, 1);
    mat4 proj, view, mvp;
    glm_perspective(glm_rad(40.0f), 1.0f, 0.1f, 100.0f, proj);
    glm_translate_make(view, (vec3){ 0, -height, -1.0f });
    glm_mat4_mul(proj, view, mvp);
    const float vp[4] = { 0, 0, H, H };
    double f = H / 2 / tan(glm_rad(20.0)); /* focal length in pixels */
    for (int k = 1; k < SEGMENTS; k++) {
        double d[4];
        assert_true(adv_aniso_polygon_derivatives(d, pos + 12 * k, st + 8 * k, 4, (float*)mvp, vp));
        /* The mean window y of the quad's corners. */
        double y = 0;
        for (int c = 0; c < 4; c++) {
            double z = pos[12 * k + 3 * c + 2] - 1.0;
            y += (H / 2 + f * -height / -z) / 4;
        }
        /* Row y (below the centre: dy < 0) sees the plane at distance D = f * height / -dy
         * from the eye; t = (D - 1) / len, so dt/dy = f * height / (dy^2 * len). */
        double dy = y - H / 2, want = f * height / (dy * dy * len);
        assert_float_equal(d[3], want, fabs(want) * 1e-4);
        assert_float_equal(d[1], 0, 1e-9);
        /* Across: s spans the width 2 at distance D. */
        double D = f * height / -dy, want_s = D / (2.0 * f);
        assert_float_equal(d[0], want_s, want_s * 1e-4);
    }
    /* A vertex behind the eye: no footprint. */
    glm_translate_make(view, (vec3){ 0, -height, 4.0f });
    glm_mat4_mul(proj, view, mvp);
    double d[4];
    assert_false(adv_aniso_polygon_derivatives(d, pos, st, 4, (float*)mvp, vp));
    assert_true(d[0] == 0 && d[3] == 0);
    adv_aniso_choice ch[SEGMENTS];
    size_t measured =
        adv_aniso_choose_polygons(ch, pos, st, SEGMENTS, 4, (float*)mvp, vp, 64, 64, NULL);
    assert_true(measured > 0 && measured < SEGMENTS);
    assert_int_equal(ch[0].i, 0);
    assert_int_equal(ch[0].j, 0);
    /* Further segments are more reduced along t, never less. */
    for (size_t k = SEGMENTS - measured + 1; k < SEGMENTS; k++)
        assert_true(ch[k].j >= ch[k - 1].j && ch[k].j >= ch[k].i);
}

/* ---- the runway -------------------------------------------------------------------------- */

static void test_runway(void** state)
{
    (void)state;
    float pos[3 * 12], st[3 * 8];
    adv_aniso_runway_quads(pos, st, 3, 1.5f, 2.0f, 2);
    for (int k = 0; k < 3; k++)
        for (int c = 0; c < 4; c++) {
            assert_float_equal(pos[12 * k + 3 * c + 1], 0, 0);
            assert_true(fabsf(pos[12 * k + 3 * c]) == 1.5f);
            float t = st[8 * k + 2 * c + 1];
            assert_true(t >= k / 2.0f && t <= (k + 1) / 2.0f);
        }
    assert_float_equal(pos[12 * 2 + 3 * 2 + 2], -6.0f, 0);
    assert_float_equal(st[8 * 2 + 2 * 2 + 1], 1.5f, 0); /* quad 2's far corners: t = 1.5 */
    assert_float_equal(st[8 * 1 + 2 * 2 + 1], 1.0f, 0);
    adv_image img;
    assert_int_equal(adv_aniso_runway_texture(&img, 64), ADV_OK);
    /* Paint (bright) and asphalt with grooves (several dark levels) are both there. */
    int paint = 0, levels[256] = { 0 };
    for (uint32_t y = 0; y < 64; y++)
        for (uint32_t x = 0; x < 64; x++) {
            uint8_t v = adv_image_row_u8(&img, y)[4 * x + 2];
            paint += v > 200;
            levels[v]++;
        }
    int dark = 0;
    for (int v = 0; v < 128; v++)
        dark += levels[v] > 0;
    assert_true(paint > 64 * 64 / 10 && paint < 64 * 64 / 2);
    assert_true(dark >= 3);
    adv_image_deinit(&img);
}

/* ---- errors and memory ------------------------------------------------------------------- */

static void test_errors(void** state)
{
    (void)state;
    setup_log();
    adv_image src = random_image(8, 8, 1, 1);
    adv_ripmap rm;
    assert_int_equal(adv_ripmap_generate(&rm, &src, &(adv_mip_desc){ .wrap = 7 }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("wrap 7"));
    assert_null(rm.atlas.pixels);
    adv_test_log_clear();
    assert_int_equal(
        adv_ripmap_generate(&rm, &src,
                            &(adv_mip_desc){ .filter = ADV_MIP_FILTER_CUBIC, .cubic_b = 2 }),
        ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("cubic_b"));
    assert_null(rm.atlas.pixels);
    adv_ripmap_deinit(&rm);
    adv_image_deinit(&src);
}

static void test_allocator_and_out_of_memory(void** state)
{
    (void)state;
    setup_log();
    adv_image src = random_image(8, 4, 2, 5);
    adv_test_counting n = { 0 };
    adv_allocator counting = adv_test_counting_allocator(&n);
    adv_ripmap rm;
    assert_int_equal(
        adv_ripmap_generate(
            &rm, &src, &(adv_mip_desc){ .filter = ADV_MIP_FILTER_LINEAR, .allocator = &counting }),
        ADV_OK);
    assert_true(n.allocs > 1);
    adv_ripmap_deinit(&rm);
    assert_int_equal(n.allocs, n.frees);
    int failures = 0;
    for (int budget = 0; budget < n.allocs; budget++) {
        adv_test_failing f = { .budget = budget };
        adv_allocator failing = adv_test_failing_allocator(&f);
        adv_result r = adv_ripmap_generate(
            &rm, &src, &(adv_mip_desc){ .filter = ADV_MIP_FILTER_LINEAR, .allocator = &failing });
        assert_int_equal(r, ADV_ERR_OUT_OF_MEMORY);
        assert_null(rm.atlas.pixels);
        assert_int_equal(f.live, 0);
        failures++;
    }
    assert_int_equal(failures, n.allocs);
    adv_image_deinit(&src);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_set_against_reference),
        cmocka_unit_test(test_srgb_set_against_reference),
        cmocka_unit_test(test_diagonal_is_the_mipmap),
        cmocka_unit_test(test_layout),
        cmocka_unit_test(test_gutters_follow_the_wrap_mode),
        cmocka_unit_test(test_texture_matrix),
        cmocka_unit_test(test_choose),
        cmocka_unit_test(test_footprint_of_a_facing_quad),
        cmocka_unit_test(test_footprint_in_perspective),
        cmocka_unit_test(test_runway),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_allocator_and_out_of_memory),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
