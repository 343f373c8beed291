/* cpu.projector: the projector's matrix chain (advgl/projector.h) against a pinhole model
 * written here in double: an orthonormal basis (right, up, forward) built from the pose with
 * cross products, and the slide point of x as
 *     s = 1/2 + 1/2 (x - c).right / ((x - c).forward tan(fovx / 2)),  t likewise with up,
 * no matrices, none of the library's code. Then: the eye-space chain T = B P V V_cam^-1 equals
 * the world chain after V_cam, back projection is flagged, rays through the slide land where
 * they started, the cone holds the frustum, the spot pattern is the cone it describes, and
 * bad descriptions are refused. */
#include "advgl_test.h"

#include <advgl/projector.h>

#include "pinhole_ref.h"

#include <math.h>
#include <string.h>

static uint32_t rng = 12345u;
static double uniform(double lo, double hi)
{
    rng = rng * 1664525u + 1013904223u;
    return lo + (hi - lo) * (double)(rng >> 8) / (double)(1u << 24);
}

/* The reference of a projector made from float pose values. */
static pinhole make_pinhole(const float pos[3], const float target[3], const float up[3],
                            double fovy, double aspect)
{
    double e[3], t[3], u[3];
    for (int k = 0; k < 3; k++)
        e[k] = pos[k], t[k] = target[k], u[k] = up[k];
    return pinhole_make(e, t, u, fovy, aspect);
}

static const float P[3] = { 1.5f, 3.0f, 4.0f }, TARGET[3] = { -0.5f, 0.2f, -1.0f },
                   UP[3] = { 0.1f, 1.0f, 0.0f };

static adv_projector make(double fovy, double aspect)
{
    adv_projector p;
    adv_projector_desc d = { .fovy = (float)fovy, .aspect = (float)aspect, .znear = 0.2f,
                             .zfar = 30.0f };
    memcpy(d.position, P, sizeof P);
    memcpy(d.target, TARGET, sizeof TARGET);
    memcpy(d.up, UP, sizeof UP);
    assert_int_equal(adv_projector_init(&p, &d), ADV_OK);
    return p;
}

/* 1000 random points in front: the chain's (s/q, t/q) is the pinhole's within 2e-5; q is the
 * depth along the axis. */
static void test_matches_the_pinhole(void** st)
{
    (void)st;
    adv_projector p = make(50.0, 1.6);
    pinhole h = make_pinhole(P, TARGET, UP, 50.0, 1.6);
    double worst = 0.0;
    for (int i = 0; i < 1000; i++) {
        double s0 = uniform(-0.2, 1.2), t0 = uniform(-0.2, 1.2), depth = uniform(0.5, 20.0);
        double x[3];
        for (int k = 0; k < 3; k++)
            x[k] = h.c[k] + depth * (h.fwd[k] + (2 * s0 - 1) * h.tx * h.right[k] +
                                     (2 * t0 - 1) * h.ty * h.up[k]);
        double s, t, q;
        pinhole_project(&h, x, &s, &t, &q);
        assert_true(fabs(s - s0) < 1e-9 && fabs(t - t0) < 1e-9);
        float xf[3] = { (float)x[0], (float)x[1], (float)x[2] }, stq[3];
        bool on = adv_projector_project(&p, xf, stq);
        assert_true(on == (s0 >= 0 && s0 <= 1 && t0 >= 0 && t0 <= 1));
        assert_true(adv_projector_in_front(&p, xf));
        worst = fmax(worst, fmax(fabs(stq[0] - s), fabs(stq[1] - t)));
        assert_true(fabs(stq[2] - q) < 1e-4 * q);
    }
    print_message("worst slide error %.3g\n", worst);
    assert_true(worst < 2e-5);
}

/* T = B P V V_cam^-1 on eye-space points equals B P V on the world points. */
static void test_eye_chain(void** st)
{
    (void)st;
    adv_projector p = make(40.0, 1.0);
    mat4 cam, world, eye;
    glm_lookat((vec3){ -3, 2, 5 }, (vec3){ 0, 0, 0 }, (vec3){ 0, 1, 0 }, cam);
    adv_projector_texture_matrix(world, &p);
    adv_projector_eye_matrix(eye, &p, cam);
    for (int i = 0; i < 100; i++) {
        vec4 x = { (float)uniform(-3, 3), (float)uniform(-3, 3), (float)uniform(-3, 3), 1 };
        vec4 e, a, b;
        glm_mat4_mulv(cam, x, e);
        glm_mat4_mulv(eye, e, a);
        glm_mat4_mulv(world, x, b);
        for (int k = 0; k < 4; k++)
            assert_true(fabsf(a[k] - b[k]) < 1e-4f * (1.0f + fabsf(b[k])));
    }
    /* the bias: the axis lands on the slide's centre, q = distance along the axis */
    float on_axis[3];
    for (int k = 0; k < 3; k++)
        on_axis[k] = p.position[k] + 5.0f * p.axis[k];
    float stq[3];
    assert_true(adv_projector_project(&p, on_axis, stq));
    assert_true(fabsf(stq[0] - 0.5f) < 1e-5f && fabsf(stq[1] - 0.5f) < 1e-5f);
    assert_true(fabsf(stq[2] - 5.0f) < 1e-4f);
}

/* Points behind the projector: q < 0, not in front, not on the slide, although their (s/q,
 * t/q) is on it (the back projection, mirrored through the centre). Negative control: the
 * same points mirrored to the front are on it. */
static void test_back_projection(void** st)
{
    (void)st;
    adv_projector p = make(60.0, 1.0);
    int behind_on_slide = 0;
    for (int i = 0; i < 200; i++) {
        double s0 = uniform(0.1, 0.9), t0 = uniform(0.1, 0.9), depth = uniform(0.5, 10.0);
        float dir[3], x[3], mirrored[3], stq[3];
        adv_projector_ray(&p, (float)s0, (float)t0, dir);
        for (int k = 0; k < 3; k++) {
            x[k] = p.position[k] - (float)depth * dir[k];
            mirrored[k] = p.position[k] + (float)depth * dir[k];
        }
        assert_false(adv_projector_in_front(&p, x));
        assert_false(adv_projector_project(&p, x, stq));
        assert_true(stq[2] < 0.0f);
        /* the back projection lands on the same slide point */
        if (fabsf(stq[0] - (float)s0) < 1e-4f && fabsf(stq[1] - (float)t0) < 1e-4f)
            behind_on_slide++;
        assert_true(adv_projector_in_front(&p, mirrored));
        assert_true(adv_projector_project(&p, mirrored, stq));
        assert_true(fabsf(stq[0] - (float)s0) < 1e-4f && fabsf(stq[1] - (float)t0) < 1e-4f);
    }
    assert_int_equal(behind_on_slide, 200);
}

/* The cone: every corner ray within its half angle (one on it), for a symmetric frustum the
 * analytic atan(sqrt(tx^2 + ty^2)) around the axis; an off-axis window too. */
static void test_cone(void** st)
{
    (void)st;
    adv_projector p = make(50.0, 1.6);
    float axis[3];
    float half = adv_projector_cone(&p, axis);
    double ty = tan(25.0 * M_PI / 180.0), tx = ty * 1.6;
    assert_true(fabs(half - atan(sqrt(tx * tx + ty * ty)) * 180.0 / M_PI) < 1e-3);
    for (int k = 0; k < 3; k++)
        assert_true(fabsf(axis[k] - p.axis[k]) < 1e-5f);

    adv_projector o;
    adv_projector_desc d = { .off_axis = true, .window = { 0.05f, 0.3f, -0.1f, 0.2f },
                             .znear = 0.5f, .zfar = 10.0f };
    memcpy(d.position, P, sizeof P);
    memcpy(d.target, TARGET, sizeof TARGET);
    assert_int_equal(adv_projector_init(&o, &d), ADV_OK);
    half = adv_projector_cone(&o, axis);
    for (int i = 0; i < 400; i++) { /* points all over the slide: inside the cone */
        float dir[3];
        adv_projector_ray(&o, (float)uniform(0, 1), (float)uniform(0, 1), dir);
        double c = dir[0] * axis[0] + dir[1] * axis[1] + dir[2] * axis[2];
        assert_true(acos(fmin(c, 1.0)) * 180.0 / M_PI <= half + 1e-3);
    }
    /* the ray through slide point (s, t) projects back to it */
    float dir[3], x[3], stq[3];
    adv_projector_ray(&o, 0.25f, 0.75f, dir);
    for (int k = 0; k < 3; k++)
        x[k] = o.position[k] + 3.0f * dir[k];
    assert_true(adv_projector_project(&o, x, stq));
    assert_true(fabsf(stq[0] - 0.25f) < 1e-5f && fabsf(stq[1] - 0.75f) < 1e-5f);
}

/* The spot pattern: 1 at the axis, 0 beyond the cutoff, the penumbra's midpoint at 1/2
 * (smoothstep), cos^e inside; a disc: equal angles give equal values wherever they are. */
static void test_spot_pattern(void** st)
{
    (void)st;
    enum { N = 65 };
    static float img[N * N];
    adv_projector p = make(60.0, 1.0);
    adv_spot_pattern_desc d = { .cutoff = 25.0f, .penumbra = 10.0f, .exponent = 2.0f };
    assert_int_equal(adv_projector_spot_pattern(img, N, &p, &d), ADV_OK);
    pinhole h = make_pinhole(P, TARGET, UP, 60.0, 1.0);
    for (int j = 0; j < N; j++) {
        for (int i = 0; i < N; i++) {
            double s = (i + 0.5) / N, t = (j + 0.5) / N;
            double dir[3];
            for (int k = 0; k < 3; k++)
                dir[k] = h.fwd[k] + (2 * s - 1) * h.tx * h.right[k] + (2 * t - 1) * h.ty * h.up[k];
            ref_unit(dir);
            double a = acos(fmin(1.0, ref_dot(dir, h.fwd))) * 180.0 / M_PI;
            double u = fmin(1.0, fmax(0.0, (a - 25.0) / (15.0 - 25.0)));
            double want = pow(ref_dot(dir, h.fwd), 2.0) * u * u * (3 - 2 * u);
            assert_true(fabs(img[j * N + i] - want) < 1e-4);
        }
    }
    assert_true(fabsf(img[(N / 2) * N + N / 2] - 1.0f) < 1e-6f); /* the centre texel is on axis */
    assert_true(img[0] == 0.0f);                                  /* a corner: beyond */
    /* the default: the disc inscribed in the slide, a quarter of it soft */
    assert_int_equal(adv_projector_spot_pattern(img, N, &p, NULL), ADV_OK);
    assert_true(img[(N / 2) * N] < 0.01f && img[(N / 2) * N + N / 2] == 1.0f);
    assert_true(img[(N / 2) * N + N / 4] > 0.99f);
}

static void test_errors(void** st)
{
    (void)st;
    adv_test_log_capture();
    adv_projector p;
    adv_projector_desc d = { .position = { 1, 2, 3 }, .target = { 1, 2, 3 } };
    adv_test_expect_invalid(adv_projector_init(&p, &d), "target");
    d = (adv_projector_desc){ .position = { 0, 5, 0 }, .up = { 0, 2, 0 } };
    adv_test_expect_invalid(adv_projector_init(&p, &d), "up");
    d = (adv_projector_desc){ .position = { 0, 0, 5 }, .fovy = 180.0f };
    adv_test_expect_invalid(adv_projector_init(&p, &d), "fovy");
    d = (adv_projector_desc){ .position = { 0, 0, 5 }, .znear = 2.0f, .zfar = 1.0f };
    adv_test_expect_invalid(adv_projector_init(&p, &d), "znear");
    d = (adv_projector_desc){ .position = { 0, 0, 5 }, .off_axis = true,
                              .window = { 1, -1, -1, 1 } };
    adv_test_expect_invalid(adv_projector_init(&p, &d), "window");
    d = (adv_projector_desc){ .position = { 0, 0, 5 }, .off_axis = true,
                              .window = { 0.1f, 0.2f, -1, 1 } };
    assert_int_equal(adv_projector_init(&p, &d), ADV_OK); /* the axis is outside the window: */
    float img[4] = { 7, 7, 7, 7 };
    adv_test_expect_invalid(adv_projector_spot_pattern(img, 2, &p, NULL), "cutoff");
    assert_true(img[0] == 7.0f); /* nothing written */
    /* up along y is chosen for an axis along y; the default target is the origin */
    d = (adv_projector_desc){ .position = { 0, 5, 0 } };
    assert_int_equal(adv_projector_init(&p, &d), ADV_OK);
    assert_true(fabsf(p.axis[1] + 1.0f) < 1e-6f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_matches_the_pinhole), cmocka_unit_test(test_eye_chain),
        cmocka_unit_test(test_back_projection),     cmocka_unit_test(test_cone),
        cmocka_unit_test(test_spot_pattern),        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
