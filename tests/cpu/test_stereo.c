/* Stereo viewing (course 4.1): points in viewer space are projected through each eye's view
 * and projection matrices to pixels of a 1024 x 768 viewport. The correct method puts the
 * fusion plane on the same pixels in both eyes, its horizontal parallax is the analytic
 * formula and it has no vertical parallax; toe-in agrees only on the axis and has vertical
 * parallax in the corners. Bad rigs are rejected with one message. */
#include "advgl_test.h"

#include <advgl/stereo.h>

#include <math.h>

enum { WIDTH = 1024, HEIGHT = 768 };

/* A 0.4 m x 0.3 m viewing area (4:3 like the viewport) seen from 0.6 m with 65 mm between
 * the eyes. fusion 0 means the viewer distance (orthostereo). */
static adv_stereo_desc rig(adv_stereo_method method, double fusion)
{
    return (adv_stereo_desc){ .screen_width = 0.4,
                              .screen_height = 0.3,
                              .viewer_distance = 0.6,
                              .iod = 0.065,
                              .fusion_distance = fusion > 0 ? fusion : 0.6,
                              .znear = 0.05,
                              .zfar = 40,
                              .method = method };
}

static adv_stereo_view eye_view(const adv_stereo_desc* d, adv_stereo_eye eye)
{
    adv_stereo_view v;
    assert_int_equal(adv_stereo_eye_compute(&v, eye, d), ADV_OK);
    return v;
}

typedef struct pixel {
    double x, y;
} pixel;

/* dst = m * src for a column-major mat4, in double. */
static void transform(mat4 m, const double src[4], double dst[4])
{
    for (int row = 0; row < 4; row++) {
        dst[row] = 0;
        for (int col = 0; col < 4; col++)
            dst[row] += (double)m[col][row] * src[col];
    }
}

/* Window coordinates (viewport 0, 0, WIDTH, HEIGHT) of viewer-space point (x, y, z). */
static pixel project(adv_stereo_view* v, double x, double y, double z)
{
    const double p[4] = { x, y, z, 1 };
    double e[4], c[4];
    transform(v->view, p, e);
    transform(v->projection, e, c);
    assert_true(c[3] > 0);
    return (pixel){ (c[0] / c[3] * 0.5 + 0.5) * WIDTH, (c[1] / c[3] * 0.5 + 0.5) * HEIGHT };
}

/* Both eyes' pixels of one point. */
typedef struct pair {
    pixel left, right;
} pair;

static pair project_pair(const adv_stereo_desc* d, double x, double y, double z)
{
    adv_stereo_view l = eye_view(d, ADV_STEREO_LEFT), r = eye_view(d, ADV_STEREO_RIGHT);
    return (pair){ project(&l, x, y, z), project(&r, x, y, z) };
}

/* Half the fusion window's width and height: the screen's, scaled by F / D. */
static double half_wf(const adv_stereo_desc* d)
{
    return d->screen_width * d->fusion_distance / (2 * d->viewer_distance);
}

static double half_hf(const adv_stereo_desc* d)
{
    return d->screen_height * d->fusion_distance / (2 * d->viewer_distance);
}

static void test_eye_setup(void** st)
{
    (void)st;
    adv_stereo_desc c = rig(ADV_STEREO_CORRECT, 0), t = rig(ADV_STEREO_TOE_IN, 0);
    adv_stereo_view cl = eye_view(&c, ADV_STEREO_LEFT), cr = eye_view(&c, ADV_STEREO_RIGHT);
    adv_stereo_view tl = eye_view(&t, ADV_STEREO_LEFT), tr = eye_view(&t, ADV_STEREO_RIGHT);
    assert_float_equal(cl.eye_x, -0.0325, 1e-15);
    assert_float_equal(cr.eye_x, 0.0325, 1e-15);
    assert_float_equal(tl.eye_x, -0.0325, 1e-15);
    /* Correct: no rotation; the eye translation sits in the view's last column. */
    assert_float_equal(cl.toe_in_degrees, 0, 0);
    assert_float_equal(cl.view[3][0], 0.0325, 1e-7);
    assert_float_equal(cr.view[3][0], -0.0325, 1e-7);
    /* Off-axis: the left eye's window is shifted right, the right eye's left, by x0 n / F. */
    double shift = 0.0325 * 0.05 / 0.6, half = 0.4 * 0.05 / 1.2;
    assert_float_equal(cl.left, -half + shift, 1e-15);
    assert_float_equal(cl.right, half + shift, 1e-15);
    assert_float_equal(cr.left, -half - shift, 1e-15);
    assert_float_equal(cl.top, 0.3 * 0.05 / 1.2, 1e-15);
    assert_float_equal(cl.bottom, -cl.top, 1e-15);
    /* Toe-in: symmetric window, both eyes turned in by atan((IOD/2) / F), the complement of
     * the course's arctan(F / (IOD/2)). */
    assert_float_equal(tl.left, -half, 1e-15);
    assert_float_equal(tr.right, half, 1e-15);
    double angle = atan(0.0325 / 0.6) * 180 / GLM_PI;
    assert_float_equal(tl.toe_in_degrees, angle, 1e-12);
    assert_float_equal(tr.toe_in_degrees, angle, 1e-12);
    assert_float_equal(90 - tl.toe_in_degrees, atan(0.6 / 0.0325) * 180 / GLM_PI, 1e-12);
    /* The left eye looks towards +x: viewer +x turns towards the eye's -z (in front of it),
     * by the sine of the angle. */
    assert_true(tl.view[0][2] < 0 && tr.view[0][2] > 0);
    assert_float_equal(tl.view[0][2], -sin(angle * GLM_PI / 180), 1e-6);
}

/* Every point of the fusion plane, for the correct method, lands on one pixel in both eyes,
 * and the fusion window fills the viewport; for fusion distances at and away from the
 * viewer distance. Toe-in agrees only at the fusion point on the axis. */
static void test_fusion_plane_same_pixel(void** st)
{
    (void)st;
    const double fusions[] = { 0.6, 0.35, 2.5 };
    for (size_t f = 0; f < 3; f++) {
        adv_stereo_desc d = rig(ADV_STEREO_CORRECT, fusions[f]);
        double hw = half_wf(&d), hh = half_hf(&d), z = -d.fusion_distance;
        for (int i = -4; i <= 4; i++)
            for (int j = -4; j <= 4; j++) {
                pair p = project_pair(&d, hw * i / 4, hh * j / 4, z);
                assert_true(fabs(p.left.x - p.right.x) < 1e-3);
                assert_true(fabs(p.left.y - p.right.y) < 1e-3);
                assert_float_equal(p.left.x, WIDTH * (i + 4) / 8.0, 1e-3);
                assert_float_equal(p.left.y, HEIGHT * (j + 4) / 8.0, 1e-3);
            }
        adv_stereo_desc t = rig(ADV_STEREO_TOE_IN, fusions[f]);
        pair axis = project_pair(&t, 0, 0, -t.fusion_distance);
        assert_true(fabs(axis.left.x - axis.right.x) < 1e-3);
        assert_true(fabs(axis.left.y - axis.right.y) < 1e-3);
        assert_float_equal(axis.left.x, WIDTH / 2.0, 1e-3);
        pair corner = project_pair(&t, hw, hh, -t.fusion_distance);
        assert_true(fabs(corner.left.x - corner.right.x) > 0.5);
    }
}

/* The measured horizontal parallax (right minus left, in pixels) of points in front of and
 * behind the fusion plane is the header's p(d) * WIDTH / screen_width. */
static void test_parallax_matches_formula(void** st)
{
    (void)st;
    const double fusions[] = { 0.6, 0.35, 2.5 };
    const double depth_factors[] = { 0.4, 0.7, 0.9, 1.1, 1.5, 3, 10, 40 };
    double worst = 0;
    for (size_t f = 0; f < 3; f++) {
        adv_stereo_desc d = rig(ADV_STEREO_CORRECT, fusions[f]);
        for (size_t k = 0; k < sizeof depth_factors / sizeof depth_factors[0]; k++) {
            double dist = fmin(d.fusion_distance * depth_factors[k], d.zfar * 0.99);
            double p = NAN;
            assert_int_equal(adv_stereo_parallax(&d, dist, &p), ADV_OK);
            double expect = p * WIDTH / d.screen_width;
            /* Points across the view at that depth: the parallax does not depend on x, y. */
            double hw = dist * d.screen_width / (2 * d.viewer_distance) * 0.8;
            double hh = dist * d.screen_height / (2 * d.viewer_distance) * 0.8;
            for (int i = -2; i <= 2; i++) {
                pair q = project_pair(&d, hw * i / 2, hh * i / 2, -dist);
                double measured = q.right.x - q.left.x;
                assert_true(fabs(measured - expect) < 0.5);
                worst = fmax(worst, fabs(measured - expect));
                /* Crossed (negative) in front of the fusion plane, uncrossed behind it. */
                assert_true(dist < d.fusion_distance ? measured < -1 : measured > 1);
            }
        }
    }
    print_message("worst parallax error against the formula: %.2e px\n", worst);
    /* The formula's own values: 0 at the fusion distance, IOD D / F at infinity. */
    adv_stereo_desc d = rig(ADV_STEREO_CORRECT, 0);
    double p = NAN;
    assert_int_equal(adv_stereo_parallax(&d, 0.6, &p), ADV_OK);
    assert_float_equal(p, 0, 1e-15);
    assert_int_equal(adv_stereo_parallax(&d, 1e12, &p), ADV_OK);
    assert_float_equal(p, 0.065, 1e-12);
    assert_int_equal(adv_stereo_parallax(&d, 0.3, &p), ADV_OK);
    assert_float_equal(p, -0.065, 1e-15); /* at half the distance: -IOD */
}

/* Largest |vertical parallax| in pixels over a grid of points at distance dist covering
 * `frac` of the view's half extents (the grid includes the corners). */
static double max_vertical_parallax(const adv_stereo_desc* d, double dist, double frac)
{
    double hw = dist * d->screen_width / (2 * d->viewer_distance) * frac;
    double hh = dist * d->screen_height / (2 * d->viewer_distance) * frac;
    double worst = 0;
    for (int i = -4; i <= 4; i++)
        for (int j = -4; j <= 4; j++) {
            pair q = project_pair(d, hw * i / 4, hh * j / 4, -dist);
            worst = fmax(worst, fabs(q.right.y - q.left.y));
        }
    return worst;
}

static void test_vertical_parallax(void** st)
{
    (void)st;
    const double depths[] = { 0.3, 0.6, 1.2, 5 };
    for (size_t k = 0; k < 4; k++) {
        adv_stereo_desc c = rig(ADV_STEREO_CORRECT, 0), t = rig(ADV_STEREO_TOE_IN, 0);
        double correct = max_vertical_parallax(&c, depths[k], 1.0);
        assert_true(correct < 1e-3);
        /* Toe-in: none along the axes (symmetry), more than half a pixel in the corners. */
        double hw = depths[k] * 0.4 / 1.2, hh = depths[k] * 0.3 / 1.2;
        pair on_x = project_pair(&t, hw, 0, -depths[k]), on_y = project_pair(&t, 0, hh, -depths[k]);
        assert_true(fabs(on_x.right.y - on_x.left.y) < 1e-3);
        assert_true(fabs(on_y.right.y - on_y.left.y) < 1e-3);
        pair corner = project_pair(&t, hw * 0.9, hh * 0.9, -depths[k]);
        double dy = fabs(corner.right.y - corner.left.y);
        assert_true(dy > 0.5);
        assert_true(max_vertical_parallax(&t, depths[k], 1.0) >= dy);
        print_message("depth %.1f m: vertical parallax correct %.1e px, toe-in corner %.2f px\n",
                      depths[k], correct, dy);
    }
}

/* Set one double field of a good rig to v and expect both functions to refuse it by name. */
static void expect_bad_length(size_t offset, const char* name, double v)
{
    adv_stereo_desc d = rig(ADV_STEREO_CORRECT, 0);
    *(double*)((char*)&d + offset) = v;
    adv_stereo_view out = { .eye_x = 42 };
    double p = 42;
    adv_test_expect_invalid(adv_stereo_eye_compute(&out, ADV_STEREO_LEFT, &d), name);
    adv_test_expect_invalid(adv_stereo_parallax(&d, 1, &p), name);
    assert_float_equal(out.eye_x, 42, 0); /* outputs untouched */
    assert_float_equal(p, 42, 0);
}

static void test_bad_parameters(void** st)
{
    (void)st;
    adv_test_log_capture();
    adv_test_log_clear();
    const struct {
        size_t offset;
        const char* name;
    } fields[] = {
        { offsetof(adv_stereo_desc, screen_width), "screen_width" },
        { offsetof(adv_stereo_desc, screen_height), "screen_height" },
        { offsetof(adv_stereo_desc, viewer_distance), "viewer_distance" },
        { offsetof(adv_stereo_desc, iod), "iod" },
        { offsetof(adv_stereo_desc, fusion_distance), "fusion_distance" },
        { offsetof(adv_stereo_desc, znear), "znear" },
        { offsetof(adv_stereo_desc, zfar), "zfar" },
    };
    const double bad[] = { 0, -1, NAN, INFINITY };
    for (size_t f = 0; f < sizeof fields / sizeof fields[0]; f++)
        for (size_t b = 0; b < 4; b++)
            expect_bad_length(fields[f].offset, fields[f].name, bad[b]);
    adv_stereo_view out;
    double p;
    adv_stereo_desc d = rig(ADV_STEREO_CORRECT, 0);
    d.znear = 2, d.zfar = 2;
    adv_test_expect_invalid(adv_stereo_eye_compute(&out, ADV_STEREO_RIGHT, &d),
                            "need znear < zfar");
    d.znear = 3;
    adv_test_expect_invalid(adv_stereo_parallax(&d, 1, &p), "znear 3, zfar 2");
    d = rig((adv_stereo_method)7, 0);
    adv_test_expect_invalid(adv_stereo_eye_compute(&out, ADV_STEREO_LEFT, &d), "method 7");
    d = rig(ADV_STEREO_TOE_IN, 0);
    adv_test_expect_invalid(adv_stereo_eye_compute(&out, (adv_stereo_eye)2, &d), "eye 2");
    adv_test_expect_invalid(adv_stereo_parallax(&d, 0, &p), "distance 0");
    adv_test_expect_invalid(adv_stereo_parallax(&d, -2, &p), "distance -2");
    adv_test_expect_invalid(adv_stereo_parallax(&d, NAN, &p), "distance");
    /* A zeroed desc has no rig: refused rather than dividing by zero. */
    adv_test_expect_invalid(adv_stereo_eye_compute(&out, ADV_STEREO_LEFT, &(adv_stereo_desc){ 0 }),
                            "screen_width 0");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_eye_setup),
        cmocka_unit_test(test_fusion_plane_same_pixel),
        cmocka_unit_test(test_parallax_matches_formula),
        cmocka_unit_test(test_vertical_parallax),
        cmocka_unit_test(test_bad_parameters),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
