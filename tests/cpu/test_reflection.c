/* Planar reflections (course 9.3.1), the mathematics (advgl/reflection.h): the reflection
 * matrix against x' = x - 2 (n . x + d) n evaluated here in double for planes in many
 * directions, and its properties (R R = I, the plane's points fixed, determinant -1, the
 * normal's length irrelevant); a mirror mesh's plane and facing from its winding through a
 * model (turned, mirrored), with non-flat, mixed-winding and empty meshes refused; two facing
 * mirrors D apart: the chain of a b is the translation by -2 D n and the virtual eyes lie at
 * the corridor's intervals; the path counts m (m - 1)^(j - 1); a world plane in eye space. */
#include "advgl_test.h"

#include <advgl/reflection.h>

#include <cglm/cglm.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

/* A deterministic generator in [-1, 1). */
static double rnd(uint32_t* s)
{
    *s = *s * 1664525u + 1013904223u;
    return (double)(*s >> 8) / (double)(1u << 23) - 1.0;
}

/* dst = m * (p, 1), in double. */
static void apply(mat4 m, const double p[3], double dst[3])
{
    for (int r = 0; r < 3; r++)
        dst[r] = m[0][r] * p[0] + m[1][r] * p[1] + m[2][r] * p[2] + m[3][r];
}

/* x - 2 (n . x + d) n for the plane normalised in double. */
static void reference(const double plane[4], const double x[3], double out[3])
{
    double len = sqrt(plane[0] * plane[0] + plane[1] * plane[1] + plane[2] * plane[2]);
    double n[3] = { plane[0] / len, plane[1] / len, plane[2] / len }, d = plane[3] / len;
    double s = n[0] * x[0] + n[1] * x[1] + n[2] * x[2] + d;
    for (int i = 0; i < 3; i++)
        out[i] = x[i] - 2.0 * s * n[i];
}

static double det3x3_of(mat4 m)
{
    double a = m[0][0], b = m[1][0], c = m[2][0];
    double d = m[0][1], e = m[1][1], f = m[2][1];
    double g = m[0][2], h = m[1][2], i = m[2][2];
    return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
}

static void test_matrix_against_reference(void** state)
{
    (void)state;
    uint32_t seed = 12345;
    double worst = 0.0;
    for (int k = 0; k < 200; k++) {
        double pl[4] = { rnd(&seed), rnd(&seed), rnd(&seed), 3.0 * rnd(&seed) };
        if (k == 0)
            pl[0] = 0, pl[1] = 0, pl[2] = 2, pl[3] = -1; /* z = 0.5, normal not unit */
        float plane[4] = { (float)pl[0], (float)pl[1], (float)pl[2], (float)pl[3] };
        for (int i = 0; i < 4; i++)
            pl[i] = plane[i]; /* the reference reflects the float plane the call got */
        mat4 r;
        assert_int_equal(adv_reflection_matrix(r, plane), ADV_OK);
        /* the bottom row is (0, 0, 0, 1): an affine map */
        assert_true(r[0][3] == 0 && r[1][3] == 0 && r[2][3] == 0 && r[3][3] == 1);
        for (int j = 0; j < 10; j++) {
            double x[3] = { 4 * rnd(&seed), 4 * rnd(&seed), 4 * rnd(&seed) }, got[3], want[3];
            apply(r, x, got);
            reference(pl, x, want);
            for (int i = 0; i < 3; i++)
                worst = fmax(worst, fabs(got[i] - want[i]));
        }
    }
    print_message("largest difference from the double reference: %.3g\n", worst);
    assert_true(worst < 2e-5);
}

static void test_matrix_properties(void** state)
{
    (void)state;
    uint32_t seed = 777;
    for (int k = 0; k < 100; k++) {
        float plane[4] = { (float)rnd(&seed), (float)rnd(&seed), (float)rnd(&seed),
                           (float)(2 * rnd(&seed)) };
        mat4 r, rr, scaled;
        assert_int_equal(adv_reflection_matrix(r, plane), ADV_OK);
        /* R R = I */
        glm_mat4_mul(r, r, rr);
        for (int c = 0; c < 4; c++)
            for (int row = 0; row < 4; row++)
                assert_true(fabs(rr[c][row] - (c == row ? 1.0 : 0.0)) < 1e-5);
        /* determinant -1 (the linear part: the matrix is affine) */
        assert_true(fabs(det3x3_of(r) + 1.0) < 1e-5);
        /* points of the plane stay: x = -d n / |n|^2 + any tangent */
        double len2 =
            (double)plane[0] * plane[0] + (double)plane[1] * plane[1] + (double)plane[2] * plane[2];
        double base[3] = { -plane[3] * plane[0] / len2, -plane[3] * plane[1] / len2,
                           -plane[3] * plane[2] / len2 };
        double t[3] = { rnd(&seed), rnd(&seed), rnd(&seed) };
        double tn = (t[0] * plane[0] + t[1] * plane[1] + t[2] * plane[2]) / len2;
        double on[3], moved[3];
        for (int i = 0; i < 3; i++)
            on[i] = base[i] + 3 * (t[i] - tn * plane[i]);
        apply(r, on, moved);
        for (int i = 0; i < 3; i++)
            assert_true(fabs(moved[i] - on[i]) < 1e-5);
        /* the normal's length does not matter */
        float big[4] = { 7 * plane[0], 7 * plane[1], 7 * plane[2], 7 * plane[3] };
        assert_int_equal(adv_reflection_matrix(scaled, big), ADV_OK);
        for (int c = 0; c < 4; c++)
            for (int row = 0; row < 4; row++)
                assert_true(fabs(scaled[c][row] - r[c][row]) < 1e-5);
    }
}

static void test_bad_planes(void** state)
{
    (void)state;
    adv_test_log_capture();
    mat4 r = { { 42 } };
    adv_test_expect_invalid(adv_reflection_matrix(r, (const float[4]){ 0, 0, 0, 1 }), "zero");
    adv_test_expect_invalid(adv_reflection_matrix(r, (const float[4]){ 0, NAN, 1, 1 }),
                            "non-finite");
    adv_test_expect_invalid(adv_reflection_matrix(r, (const float[4]){ 0, 1, 0, INFINITY }),
                            "non-finite");
    assert_true(r[0][0] == 42); /* untouched */
}

/* The quad -1..1 in z = 0, counter-clockwise from +z, as two triangles (or with one vertex
 * moved out of the plane, or one triangle turned over). */
static void make_quad(adv_mesh* m, float lift, bool flip_second)
{
    static const float p[] = { -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0 };
    uint32_t idx[] = { 0, 1, 2, 0, 2, 3 };
    if (flip_second)
        idx[4] = 3, idx[5] = 2;
    assert_int_equal(adv_mesh_init(m, 4, 0, 2, 6, NULL), ADV_OK);
    memcpy(m->positions, p, sizeof p);
    m->positions[11] = lift;
    memcpy(m->indices, idx, sizeof idx);
    adv_mesh_set_uniform_faces(m, 3);
}

static void expect_plane(const float got[4], const double want[4])
{
    for (int i = 0; i < 4; i++)
        if (fabs(got[i] - want[i]) > 1e-5)
            fail_msg("plane (%g %g %g %g), want (%g %g %g %g)", got[0], got[1], got[2], got[3],
                     want[0], want[1], want[2], want[3]);
}

static void test_mirror_plane(void** state)
{
    (void)state;
    adv_test_log_capture();
    adv_mesh quad;
    make_quad(&quad, 0, false);
    float plane[4];
    /* no model: z = 0 facing +z */
    assert_int_equal(adv_reflection_mirror_plane(plane, &quad, NULL, "m"), ADV_OK);
    expect_plane(plane, (const double[4]){ 0, 0, 1, 0 });
    /* turned 90 degrees about y (+z goes to +x), scaled 2, moved to x = 1: the plane x = 1 */
    mat4 model;
    glm_translate_make(model, (vec3){ 1, 2, 3 });
    glm_rotate_y(model, glm_rad(90.0f), model);
    glm_scale_uni(model, 2.0f);
    assert_int_equal(adv_reflection_mirror_plane(plane, &quad, &model[0][0], "m"), ADV_OK);
    expect_plane(plane, (const double[4]){ 1, 0, 0, -1 });
    /* a mirroring model (x -> -x) turns the world winding over: the front is now -z */
    glm_scale_make(model, (vec3){ -1, 1, 1 });
    glm_translate(model, (vec3){ 0, 0, 0.5f }); /* z = 0.5 */
    assert_int_equal(adv_reflection_mirror_plane(plane, &quad, &model[0][0], "m"), ADV_OK);
    expect_plane(plane, (const double[4]){ 0, 0, -1, 0.5 });
    adv_mesh_deinit(&quad);

    /* refused, naming the field and the reason */
    make_quad(&quad, 0.01f, false);
    adv_test_expect_invalid(adv_reflection_mirror_plane(plane, &quad, NULL, "mirrors[1].mesh"),
                            "mirrors[1].mesh is not flat: vertex");
    adv_mesh_deinit(&quad);
    make_quad(&quad, 0, true);
    adv_test_expect_invalid(adv_reflection_mirror_plane(plane, &quad, NULL, "m"),
                            "face 1 winds the other way");
    for (int i = 0; i < 12; i++)
        quad.positions[i] = i % 3 == 0 ? (float)(i / 3) : 0.0f; /* all on the x axis */
    adv_test_expect_invalid(adv_reflection_mirror_plane(plane, &quad, NULL, "m"), "no area");
    adv_mesh_deinit(&quad);
    make_quad(&quad, 0, false);
    mat4 flat = GLM_MAT4_IDENTITY_INIT;
    flat[2][2] = 0; /* singular */
    adv_test_expect_invalid(adv_reflection_mirror_plane(plane, &quad, &flat[0][0], "m"),
                            "invertible");
    adv_test_expect_invalid(adv_reflection_mirror_plane(plane, NULL, NULL, "mirrors[0].mesh"),
                            "mirrors[0].mesh is NULL");
    adv_mesh_deinit(&quad);
}

/* Two facing mirrors: a at z = -1.5 facing +z, b at z = +1.5 facing -z (D = 3). */
static void test_facing_mirrors(void** state)
{
    (void)state;
    const double D = 3.0;
    mat4 r[2];
    assert_int_equal(adv_reflection_matrix(r[0], (const float[4]){ 0, 0, 1, 1.5f }), ADV_OK);
    assert_int_equal(adv_reflection_matrix(r[1], (const float[4]){ 0, 0, -1, 1.5f }), ADV_OK);
    const uint32_t path[] = { 0, 1, 0, 1, 0, 1, 0, 1 };
    mat4 c;
    adv_reflection_chain(c, &r[0][0][0], path, 0);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            assert_true(c[i][j] == (i == j ? 1.0f : 0.0f));
    const double eye[3] = { 0.3, 0.5, 0.7 };
    for (size_t k = 1; k <= 8; k++) {
        adv_reflection_chain(c, &r[0][0][0], path, k);
        uint32_t j = (uint32_t)(k / 2);
        double x[3] = { 0.2, -0.4, 0.9 }, got[3], want[3] = { x[0], x[1], x[2] };
        apply(c, x, got);
        if (k % 2) /* (a b)^j a: z -> -3 - z, then the translation */
            want[2] = -3.0 - want[2];
        want[2] -= 2.0 * D * j; /* (a b)^j: z - 2 j D */
        for (int i = 0; i < 3; i++)
            assert_true(fabs(got[i] - want[i]) < 1e-4);
        /* the virtual eye C^-1 eye (the reversed path): the corridor's images of the eye */
        mat4 ci;
        glm_mat4_inv(c, ci);
        double v[3];
        apply(ci, eye, v);
        /* even: the eye 2 j D farther from a (behind b); odd: that point reflected in a */
        double want_z = k % 2 ? -3.0 - (eye[2] + 2.0 * D * j) : eye[2] + 2.0 * D * j;
        assert_true(fabs(v[2] - want_z) < 1e-4 && fabs(v[0] - eye[0]) < 1e-5);
    }
}

static void test_path_count(void** state)
{
    (void)state;
    for (int k = 1; k <= 10; k++)
        assert_int_equal(adv_reflection_path_count(2, k), (size_t)(2 * k));
    assert_int_equal(adv_reflection_path_count(1, 5), 1);
    assert_int_equal(adv_reflection_path_count(3, 3), 3 + 6 + 12);
    assert_int_equal(adv_reflection_path_count(4, 2), 4 + 12);
    assert_int_equal(adv_reflection_path_count(0, 3), 0);
    assert_int_equal(adv_reflection_path_count(5, 0), 0);
    assert_true(adv_reflection_path_count(1000, 100) == SIZE_MAX);
}

static void test_eye_plane(void** state)
{
    (void)state;
    uint32_t seed = 99;
    mat4 view, r, vr;
    glm_lookat((vec3){ 1, 2, 5 }, (vec3){ 0, 0.5f, 0 }, (vec3){ 0, 1, 0 }, view);
    assert_int_equal(adv_reflection_matrix(r, (const float[4]){ 0, 0, 1, 2 }), ADV_OK);
    glm_mat4_mul(view, r, vr);
    const float plane[4] = { 0.3f, -0.8f, 0.5f, 0.25f };
    float eye[4];
    adv_reflection_eye_plane(eye, plane, vr);
    for (int k = 0; k < 50; k++) {
        double x[3] = { 3 * rnd(&seed), 3 * rnd(&seed), 3 * rnd(&seed) }, e[3];
        apply(vr, x, e);
        double in_world = plane[0] * x[0] + plane[1] * x[1] + plane[2] * x[2] + plane[3];
        double in_eye = eye[0] * e[0] + eye[1] * e[1] + eye[2] * e[2] + eye[3];
        assert_true(fabs(in_world - in_eye) < 1e-4);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_matrix_against_reference),
        cmocka_unit_test(test_matrix_properties),
        cmocka_unit_test(test_bad_planes),
        cmocka_unit_test(test_mirror_plane),
        cmocka_unit_test(test_facing_mirrors),
        cmocka_unit_test(test_path_count),
        cmocka_unit_test(test_eye_plane),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
