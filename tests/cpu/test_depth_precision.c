/* Depth precision (course 4.3): window z and its inverse against the closed forms, against the
 * projection matrices of chapter 20 (a point multiplied through them), the resolution of a
 * quantised depth buffer against a brute-force measurement of its steps and against the
 * closed form, monotonicity, the course's claims, and bad inputs. */
#include "advgl_test.h"

#include <advgl/depth_precision.h>
#include <advgl/matrix_stack.h>

#include <math.h>

static adv_depth_desc persp(double n, double f, uint32_t bits)
{
    return (adv_depth_desc){ .znear = n, .zfar = f, .bits = bits };
}

static double wz(const adv_depth_desc* d, double distance)
{
    double z = NAN;
    assert_int_equal(adv_depth_window_z(&z, distance, d), ADV_OK);
    return z;
}

static double resolution(const adv_depth_desc* d, double distance)
{
    double r = NAN;
    assert_int_equal(adv_depth_resolution(d, distance, &r), ADV_OK);
    return r;
}

static double closed_form(const adv_depth_desc* d, double distance)
{
    double r = NAN;
    assert_int_equal(adv_depth_resolution_closed_form(d, distance, &r), ADV_OK);
    return r;
}

static uint32_t stored(const adv_depth_desc* d, double distance)
{
    uint32_t k = 0;
    assert_int_equal(adv_depth_stored_value(d, distance, &k), ADV_OK);
    return k;
}

static void test_window_z_values(void** st)
{
    (void)st;
    adv_depth_desc d = persp(1, 100, 24);
    assert_float_equal(wz(&d, 1), 0.0, 1e-15);
    assert_float_equal(wz(&d, 100), 1.0, 1e-15);
    assert_float_equal(wz(&d, 2), 100.0 / 99.0 * 0.5, 1e-15);
    assert_float_equal(wz(&d, 10), 100.0 / 99.0 * 0.9, 1e-15);
    assert_true(wz(&d, 0.5) < 0.0 && wz(&d, 200) > 1.0); /* unclamped outside the frustum */
    /* The course: at least half of the range lies within one near-distance of the near plane,
     * and with far / near = 10^6 window z there is about 0.5. */
    for (double f = 2; f <= 1e7; f *= 10) {
        adv_depth_desc g = persp(1, f, 24);
        assert_true(wz(&g, 2) >= 0.5);
    }
    adv_depth_desc million = persp(1, 1e6, 24);
    assert_float_equal(wz(&million, 2), 0.5, 1e-6);
    /* Orthographic: linear. */
    adv_depth_desc o = { .projection = ADV_DEPTH_ORTHOGRAPHIC, .znear = 2, .zfar = 12 };
    assert_float_equal(wz(&o, 2), 0.0, 1e-15);
    assert_float_equal(wz(&o, 7), 0.5, 1e-15);
    assert_float_equal(wz(&o, 9.5), 0.75, 1e-15);
}

static void test_inverse_round_trip(void** st)
{
    (void)st;
    const adv_depth_desc cases[] = {
        persp(1, 100, 24),
        persp(0.01, 1e5, 24),
        { .projection = ADV_DEPTH_ORTHOGRAPHIC, .znear = 3, .zfar = 40 }
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++)
        for (int i = 0; i <= 64; i++) {
            double z = i / 64.0, dist = NAN;
            assert_int_equal(adv_depth_eye_distance(&cases[c], z, &dist), ADV_OK);
            assert_true(dist >= cases[c].znear * (1 - 1e-12));
            assert_true(dist <= cases[c].zfar * (1 + 1e-12));
            assert_float_equal(wz(&cases[c], dist), z, 1e-12);
        }
}

/* Window z of eye distance d through a projection matrix, as GL computes it: clip = P p,
 * z_ndc = clip.z / clip.w, window z = (z_ndc + 1) / 2 for glDepthRange(0, 1). */
static double window_z_through(mat4 p, double x, double y, double d)
{
    vec4 eye = { (float)x, (float)y, (float)-d, 1.0f }, clip;
    glm_mat4_mulv(p, eye, clip);
    return (clip[2] / (double)clip[3] + 1.0) * 0.5;
}

static void test_matrices_agree(void** st)
{
    (void)st;
    const double ratios[] = { 10, 100, 1000 };
    for (size_t i = 0; i < 3; i++) {
        double n = 0.5, f = n * ratios[i];
        adv_depth_desc d = persp(n, f, 24);
        mat4 fr, pe;
        adv_matrix_frustum(fr, -0.7, 0.3, -0.2, 0.4, n, f);
        adv_matrix_perspective(pe, 60.0, 1.5, n, f);
        /* The rows the derivation uses: z_c = -(f+n)/(f-n) z_e - 2fn/(f-n) w_e, w_c = -z_e. */
        assert_float_equal(fr[2][2], (float)(-(f + n) / (f - n)), 0);
        assert_float_equal(fr[3][2], (float)(-2 * f * n / (f - n)), 0);
        assert_float_equal(fr[2][3], -1.0f, 0);
        assert_float_equal(fr[3][3], 0.0f, 0);
        assert_float_equal(fr[0][2], 0.0f, 0);
        assert_float_equal(fr[1][2], 0.0f, 0);
        for (int k = 0; k <= 20; k++) {
            double dist = n * pow(ratios[i], k / 20.0), z = wz(&d, dist);
            assert_float_equal(window_z_through(fr, 0.1, -0.05, dist), z, 2e-5);
            assert_float_equal(window_z_through(pe, -0.3, 0.2, dist), z, 2e-5);
        }
    }
    adv_depth_desc o = { .projection = ADV_DEPTH_ORTHOGRAPHIC, .znear = 1, .zfar = 9 };
    mat4 m;
    adv_matrix_ortho(m, -2, 2, -1, 1, 1, 9);
    for (double dist = 1; dist <= 9; dist += 0.5)
        assert_float_equal(window_z_through(m, 0.5, 0.5, dist), wz(&o, dist), 1e-6);
}

/* Measure the steps directly: sample [n, f] densely, and for every stored value find the
 * extent of the distances that store it. resolution() of each sample must equal its step's
 * measured extent to within the sample spacing. */
static void test_resolution_is_the_measured_step(void** st)
{
    (void)st;
    const adv_depth_desc cases[] = {
        persp(1, 10, 8),
        persp(0.5, 50, 6),
        { .projection = ADV_DEPTH_ORTHOGRAPHIC, .znear = 1, .zfar = 5, .bits = 5 }
    };
    enum { samples = 200001 };
    static double lo[256], hi[256];
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        const adv_depth_desc* d = &cases[c];
        double n = d->znear, f = d->zfar, h = (f - n) / (samples - 1);
        uint32_t steps = (1u << d->bits) - 1;
        for (uint32_t k = 0; k <= steps; k++)
            lo[k] = INFINITY, hi[k] = -INFINITY;
        uint32_t prev = 0;
        for (int i = 0; i < samples; i++) {
            double dist = i == samples - 1 ? f : n + i * h;
            uint32_t k = stored(d, dist);
            assert_true(k >= prev); /* stored values never decrease with distance */
            assert_true(k <= steps);
            prev = k;
            lo[k] = fmin(lo[k], dist), hi[k] = fmax(hi[k], dist);
        }
        assert_int_equal(stored(d, n), 0);
        assert_int_equal(stored(d, f), steps);
        for (int i = 0; i < samples; i += 97) {
            double dist = n + i * h;
            uint32_t k = stored(d, dist);
            assert_float_equal(resolution(d, dist), hi[k] - lo[k], 2 * h);
        }
    }
}

static void test_resolution_matches_closed_form(void** st)
{
    (void)st;
    const adv_depth_desc cases[] = { persp(1, 100, 24), persp(1, 100, 16), persp(0.1, 1000, 24),
                                     persp(1, 1e4, 32), persp(2, 3, 20) };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        const adv_depth_desc* d = &cases[c];
        double n = d->znear, f = d->zfar;
        for (int i = 1; i < 40; i++) { /* inside, away from the half steps at n and f */
            double dist = n * pow(f / n, i / 40.0);
            double exact = resolution(d, dist), approx = closed_form(d, dist);
            double rel = fabs(exact - approx) / approx;
            /* The linearisation's error is at most about one step's share of d. */
            assert_true(rel <= 1.05 * approx / dist + 1e-9);
            assert_true(rel < 1e-3);
        }
        /* The end steps are half steps: the frustum stops halfway through them. */
        assert_float_equal(resolution(d, n) / closed_form(d, n), 0.5, 0.01);
        assert_float_equal(resolution(d, f) / closed_form(d, f), 0.5, 0.01);
    }
    /* A known value: n = 1, f = 100, 24 bits, d = 10: 100 * 99 / (100 * (2^24 - 1)). */
    adv_depth_desc k = persp(1, 100, 24);
    assert_float_equal(closed_form(&k, 10), 99.0 / 16777215.0, 1e-20);
    /* Orthographic: the same everywhere inside, (f - n) / N, exactly. */
    adv_depth_desc o = {
        .projection = ADV_DEPTH_ORTHOGRAPHIC, .znear = 1, .zfar = 101, .bits = 16
    };
    for (double dist = 2; dist < 100; dist += 7.3) {
        assert_float_equal(resolution(&o, dist), 100.0 / 65535.0, 1e-15);
        assert_float_equal(closed_form(&o, dist), 100.0 / 65535.0, 1e-15);
    }
}

static void test_monotonic_and_course_claims(void** st)
{
    (void)st;
    adv_depth_desc d = persp(1, 1000, 16);
    double prev_z = -INFINITY, prev_r = 0;
    for (int i = 0; i <= 500; i++) {
        double dist = pow(1000.0, i / 500.0), z = wz(&d, dist);
        assert_true(z > prev_z);
        prev_z = z;
        if (stored(&d, dist) == 0 || stored(&d, dist) == 65535)
            continue; /* the half steps at the ends */
        double r = resolution(&d, dist);
        assert_true(r >= prev_r);
        prev_r = r;
    }
    /* Moving the near plane out helps much more than pulling the far plane in (4.3). */
    adv_depth_desc base = persp(1, 1000, 24), near2 = persp(2, 1000, 24),
                   far500 = persp(1, 500, 24);
    double r0 = closed_form(&base, 10);
    assert_float_equal(closed_form(&near2, 10) / r0, 0.5, 0.001);
    assert_true(closed_form(&far500, 10) / r0 > 0.99);
    /* More bits, finer steps: each bit halves the step (up to 2^B - 1 against 2^B). */
    adv_depth_desc b16 = persp(1, 100, 16), b24 = persp(1, 100, 24);
    assert_float_equal(resolution(&b16, 30) / resolution(&b24, 30), 256.0, 0.5);
}

static void test_bad_inputs(void** st)
{
    (void)st;
    adv_test_log_capture();
    adv_test_log_clear();
    double out = 42;
    uint32_t k = 7;
    const adv_depth_desc bad_planes[] = { persp(0, 10, 24),   persp(-1, 10, 24),
                                          persp(5, 5, 24),    persp(5, 4, 24),
                                          persp(NAN, 10, 24), persp(1, INFINITY, 24) };
    for (size_t i = 0; i < sizeof bad_planes / sizeof bad_planes[0]; i++) {
        adv_test_expect_invalid(adv_depth_window_z(&out, 2, &bad_planes[i]), "znear");
        adv_test_expect_invalid(adv_depth_eye_distance(&bad_planes[i], 0.5, &out), "znear");
        adv_test_expect_invalid(adv_depth_resolution(&bad_planes[i], 2, &out), "znear");
    }
    adv_depth_desc d = persp(1, 100, 24);
    adv_test_expect_invalid(adv_depth_window_z(&out, 0, &d), "distance 0");
    adv_test_expect_invalid(adv_depth_window_z(&out, -3, &d), "distance -3");
    adv_test_expect_invalid(adv_depth_window_z(&out, NAN, &d), "distance");
    adv_test_expect_invalid(adv_depth_eye_distance(&d, 1.5, &out), "window z 1.5");
    adv_test_expect_invalid(adv_depth_eye_distance(&d, -0.1, &out), "window z -0.1");
    adv_test_expect_invalid(adv_depth_resolution(&d, 0.5, &out), "outside [znear 1, zfar 100]");
    adv_test_expect_invalid(adv_depth_resolution_closed_form(&d, 101, &out), "outside");
    adv_test_expect_invalid(adv_depth_stored_value(&d, NAN, &k), "outside");
    const uint32_t bad_bits[] = { 0, 33, 64 };
    for (size_t i = 0; i < 3; i++) {
        adv_depth_desc b = persp(1, 100, bad_bits[i]);
        adv_test_expect_invalid(adv_depth_resolution(&b, 2, &out), "bits");
        adv_test_expect_invalid(adv_depth_stored_value(&b, 2, &k), "bits");
    }
    assert_float_equal(out, 42, 0); /* outputs untouched on failure */
    assert_int_equal(k, 7);
    /* The limits themselves are fine. */
    adv_depth_desc b1 = persp(1, 100, 1), b32 = persp(1, 100, 32);
    assert_int_equal(stored(&b1, 100), 1);
    assert_int_equal(stored(&b32, 100), UINT32_MAX);
    assert_true(resolution(&b32, 50) > 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_window_z_values),
        cmocka_unit_test(test_inverse_round_trip),
        cmocka_unit_test(test_matrices_agree),
        cmocka_unit_test(test_resolution_is_the_measured_step),
        cmocka_unit_test(test_resolution_matches_closed_form),
        cmocka_unit_test(test_monotonic_and_course_claims),
        cmocka_unit_test(test_bad_inputs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
