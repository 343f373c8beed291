/* Depth of field (course 4.2, 9.2): world points are projected through every lens sample's
 * view and projection to pixels of a 320 x 240 viewport. Points on the focal plane land on the
 * same pixel for every sample; a point at another depth moves by the circle of confusion
 * times the lens offset, so its spread over a dense disc is the formula's diameter. The disc
 * pattern is centred and reaches radius 1. Bad cameras are rejected with one message. */
#include "advgl_test.h"

#include <advgl/depth_of_field.h>

#include <math.h>

enum { WIDTH = 320, HEIGHT = 240, MAX_SAMPLES = 512 };

typedef struct pixel {
    double x, y;
} pixel;

static adv_dof_desc perspective_camera(void)
{
    return (adv_dof_desc){ .projection = ADV_DOF_PERSPECTIVE,
                           .fovy_degrees = 35,
                           .aspect = (double)WIDTH / HEIGHT,
                           .znear = 0.3,
                           .zfar = 60,
                           .focus = 5,
                           .aperture = 0.12,
                           .width = WIDTH,
                           .height = HEIGHT };
}

/* An off-axis window, 4:3 like the viewport. */
static adv_dof_desc frustum_camera(void)
{
    return (adv_dof_desc){ .projection = ADV_DOF_FRUSTUM,
                           .left = -0.1,
                           .right = 0.3,
                           .bottom = -0.12,
                           .top = 0.18,
                           .znear = 0.5,
                           .zfar = 80,
                           .focus = 3,
                           .aperture = 0.05,
                           .width = WIDTH,
                           .height = HEIGHT };
}

/* A view that is neither axis-aligned nor at the origin. */
static void base_view(mat4 view)
{
    glm_lookat((vec3){ 1.5f, 2.0f, 6.0f }, (vec3){ -0.5f, 0.3f, 0.0f }, (vec3){ 0, 1, 0 }, view);
}

/* dst = m * src for a column-major mat4, in double. */
static void transform(mat4 m, const double src[4], double dst[4])
{
    for (int row = 0; row < 4; row++) {
        dst[row] = 0;
        for (int col = 0; col < 4; col++)
            dst[row] += (double)m[col][row] * src[col];
    }
}

/* The world point at view-space (x, y, -distance) of the base view. */
static void world_point(mat4 view, double x, double y, double distance, double world[4])
{
    mat4 inv;
    glm_mat4_inv(view, inv);
    transform(inv, (const double[4]){ x, y, -distance, 1 }, world);
}

static pixel project(const adv_dof_sample* s, const double world[4])
{
    double e[4], c[4];
    transform((vec4*)s->view, world, e);
    transform((vec4*)s->projection, e, c);
    assert_true(c[3] > 0);
    return (pixel){ (c[0] / c[3] * 0.5 + 0.5) * WIDTH, (c[1] / c[3] * 0.5 + 0.5) * HEIGHT };
}

static adv_dof_sample sample(const adv_dof_desc* d, mat4 view, adv_dof_offset o)
{
    adv_dof_sample s;
    assert_int_equal(adv_dof_sample_compute(&s, view, o, d), ADV_OK);
    return s;
}

/* The pixel of a world point seen through the sample at lens point o. */
static pixel project_through(const adv_dof_desc* d, mat4 view, adv_dof_offset o,
                             const double world[4])
{
    adv_dof_sample s = sample(d, view, o);
    return project(&s, world);
}

static size_t disc(adv_dof_offset* dst, size_t n)
{
    assert_true(n <= MAX_SAMPLES);
    assert_int_equal(adv_dof_disc_compute(dst, MAX_SAMPLES, n), n);
    return n;
}

static void test_disc_is_centred_and_fills_the_unit_disc(void** st)
{
    (void)st;
    adv_dof_offset o[MAX_SAMPLES];
    assert_int_equal(adv_dof_disc_compute(NULL, 0, 64), 64);
    assert_int_equal(adv_dof_disc_compute(o, 63, 64), 64); /* too small: count only */
    disc(o, 1);
    assert_true(o[0].x == 0.0f && o[0].y == 0.0f); /* one sample is a pinhole */
    static const size_t counts[] = { 2, 5, 16, 64, 500 };
    for (size_t k = 0; k < sizeof counts / sizeof counts[0]; k++) {
        size_t n = disc(o, counts[k]);
        double mx = 0, my = 0, max_r = 0, in_half = 0;
        for (size_t i = 0; i < n; i++) {
            double r = hypot(o[i].x, o[i].y);
            mx += o[i].x, my += o[i].y;
            max_r = fmax(max_r, r);
            in_half += r <= sqrt(0.5) ? 1 : 0; /* half the disc's area */
        }
        assert_true(fabs(mx / n) < 1e-6 && fabs(my / n) < 1e-6);
        assert_true(fabs(max_r - 1.0) < 1e-6);
        if (n >= 64) /* uniform over the area: half the points in half the area */
            assert_true(fabs(in_half / n - 0.5) < 0.05);
    }
    /* Deterministic. */
    adv_dof_offset again[16];
    assert_int_equal(adv_dof_disc_compute(again, 16, 16), 16);
    disc(o, 16);
    assert_memory_equal(again, o, sizeof again);
}

/* Every sample's eye is at aperture * offset, and a zero offset is the pinhole camera. */
static void test_sample_eye_and_pinhole(void** st)
{
    (void)st;
    adv_dof_desc d = perspective_camera();
    mat4 view, proj;
    base_view(view);
    adv_dof_sample s = sample(&d, view, (adv_dof_offset){ 0.5f, -0.25f });
    assert_true(fabs(s.eye_x - 0.06) < 1e-7 && fabs(s.eye_y + 0.03) < 1e-7);
    s = sample(&d, view, (adv_dof_offset){ 0, 0 });
    glm_perspective(glm_rad(35.0f), (float)WIDTH / HEIGHT, 0.3f, 60.0f, proj);
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) {
            assert_true(fabsf(s.view[c][r] - view[c][r]) < 1e-6f);
            assert_true(fabsf(s.projection[c][r] - proj[c][r]) <
                        1e-5f * fmaxf(1, fabsf(proj[c][r])));
        }
}

/* Points anywhere on the focal plane project to one pixel for all samples. */
static void check_focal_plane(const adv_dof_desc* d)
{
    mat4 view;
    base_view(view);
    adv_dof_offset o[MAX_SAMPLES];
    size_t n = disc(o, 64);
    double worst = 0;
    for (int p = 0; p < 9; p++) {
        /* A 3 x 3 grid over most of the focal window. */
        double half_w = d->focus * 0.25, half_h = d->focus * 0.18;
        double world[4];
        world_point(view, (p % 3 - 1) * half_w, (p / 3 - 1) * half_h, d->focus, world);
        pixel ref = project_through(d, view, (adv_dof_offset){ 0, 0 }, world);
        for (size_t i = 0; i < n; i++) {
            pixel q = project_through(d, view, o[i], world);
            worst = fmax(worst, hypot(q.x - ref.x, q.y - ref.y));
        }
    }
    print_message("focal plane: worst spread %.2e px over 64 samples\n", worst);
    assert_true(worst < 1e-3);
}

static void test_focal_plane_projects_identically(void** st)
{
    (void)st;
    adv_dof_desc d = perspective_camera();
    check_focal_plane(&d);
    d = frustum_camera();
    check_focal_plane(&d);
}

/* A point at distance `distance` moves from its pinhole pixel by sign(d - F) * c / 2 *
 * offset for each sample, and spreads over c across a dense disc. */
static void check_spread(const adv_dof_desc* d, double distance)
{
    mat4 view;
    base_view(view);
    double c;
    assert_int_equal(adv_dof_coc_pixels(d, distance, &c), ADV_OK);
    double world[4];
    world_point(view, 0.1 * distance, -0.05 * distance, distance, world);
    pixel ref = project_through(d, view, (adv_dof_offset){ 0, 0 }, world);
    double k = (distance > d->focus ? 0.5 : -0.5) * c;
    adv_dof_offset o[MAX_SAMPLES];
    size_t n = disc(o, MAX_SAMPLES);
    pixel p[MAX_SAMPLES];
    double worst = 0, spread = 0;
    for (size_t i = 0; i < n; i++) {
        p[i] = project_through(d, view, o[i], world);
        worst = fmax(worst, hypot(p[i].x - ref.x - k * o[i].x, p[i].y - ref.y - k * o[i].y));
        for (size_t j = 0; j < i; j++)
            spread = fmax(spread, hypot(p[i].x - p[j].x, p[i].y - p[j].y));
    }
    print_message("distance %5.2f: c %.3f px, spread %.3f px (%.2f %%), worst offset error "
                  "%.2e px\n",
                  distance, c, spread, 100 * (spread / c - 1), worst);
    assert_true(c > 1.0);
    assert_true(worst < 1e-3 * fmax(1, c));
    assert_true(fabs(spread / c - 1) < 0.02);
}

static void test_blur_matches_circle_of_confusion(void** st)
{
    (void)st;
    adv_dof_desc d = perspective_camera();
    static const double distances[] = { 1.5, 3, 4, 7, 12, 40 };
    for (size_t i = 0; i < sizeof distances / sizeof distances[0]; i++)
        check_spread(&d, distances[i]);
    d = frustum_camera();
    check_spread(&d, 1.2);
    check_spread(&d, 9);
    /* The closed form: 2 A |d - F| / d * width n / ((r - l) F). */
    double c;
    assert_int_equal(adv_dof_coc_pixels(&d, 6, &c), ADV_OK);
    assert_true(fabs(c - 2 * 0.05 * 0.5 * WIDTH * 0.5 / (0.4 * 3)) < 1e-9);
    assert_int_equal(adv_dof_coc_pixels(&d, 3, &c), ADV_OK);
    assert_true(c == 0.0);
    /* A pinhole does not blur. */
    d.aperture = 0;
    assert_int_equal(adv_dof_coc_pixels(&d, 10, &c), ADV_OK);
    assert_true(c == 0.0);
}

static void test_bad_parameters(void** st)
{
    (void)st;
    adv_test_log_capture();
    adv_test_log_clear();
    mat4 view;
    base_view(view);
    adv_dof_sample out = { .eye_x = 7 };
    double c = 7;
    const adv_dof_offset o = { 0.5f, 0 };
    adv_dof_desc d = perspective_camera();
    d.focus = 0;
    adv_test_expect_invalid(adv_dof_sample_compute(&out, view, o, &d), "focus 0");
    d.focus = NAN;
    adv_test_expect_invalid(adv_dof_coc_pixels(&d, 2, &c), "focus");
    d = perspective_camera(), d.aperture = -0.1;
    adv_test_expect_invalid(adv_dof_sample_compute(&out, view, o, &d), "aperture -0.1");
    d = perspective_camera(), d.fovy_degrees = 180;
    adv_test_expect_invalid(adv_dof_sample_compute(&out, view, o, &d), "fovy_degrees 180");
    d = perspective_camera(), d.aspect = 0;
    adv_test_expect_invalid(adv_dof_sample_compute(&out, view, o, &d), "aspect 0");
    d = perspective_camera(), d.znear = 2, d.zfar = 2;
    adv_test_expect_invalid(adv_dof_sample_compute(&out, view, o, &d), "zfar 2");
    d = perspective_camera(), d.znear = -1;
    adv_test_expect_invalid(adv_dof_sample_compute(&out, view, o, &d), "znear -1");
    d = frustum_camera(), d.right = d.left;
    adv_test_expect_invalid(adv_dof_sample_compute(&out, view, o, &d), "need right > left");
    d = frustum_camera(), d.top = INFINITY;
    adv_test_expect_invalid(adv_dof_sample_compute(&out, view, o, &d), "top inf");
    d = perspective_camera(), d.projection = (adv_dof_projection)5;
    adv_test_expect_invalid(adv_dof_sample_compute(&out, view, o, &d), "projection 5");
    d = perspective_camera();
    adv_test_expect_invalid(adv_dof_sample_compute(&out, view, (adv_dof_offset){ NAN, 0 }, &d),
                            "offset");
    adv_test_expect_invalid(adv_dof_coc_pixels(&d, 0, &c), "distance 0");
    adv_test_expect_invalid(adv_dof_coc_pixels(&d, -3, &c), "distance -3");
    d.width = 0;
    adv_test_expect_invalid(adv_dof_coc_pixels(&d, 2, &c), "width 0");
    /* A zeroed desc is no camera: refused rather than dividing by zero. */
    adv_test_expect_invalid(adv_dof_sample_compute(&out, view, o, &(adv_dof_desc){ 0 }),
                            "fovy_degrees 0");
    /* Outputs untouched. */
    assert_true(out.eye_x == 7 && c == 7);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_disc_is_centred_and_fills_the_unit_disc),
        cmocka_unit_test(test_sample_eye_and_pinhole),
        cmocka_unit_test(test_focal_plane_projects_identically),
        cmocka_unit_test(test_blur_matches_circle_of_confusion),
        cmocka_unit_test(test_bad_parameters),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
