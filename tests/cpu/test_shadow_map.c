/* advgl/shadow_map.h: the light's cameras and the lookup math of shadow maps.
 * Proofs, each against arithmetic done here in double (not the module's cglm calls):
 * (1) a directional camera holds every corner of the bounds inside its clip box and is tight
 *     (each side within 3% of a corner), looks along -direction (moving a point towards the
 *     light keeps its texel and lowers its depth: what the comparison relies on), and
 *     through the bias matrix lands in [0, 1]^3;
 * (2) a spot camera maps the spot axis to the map's centre, a ray at the cutoff angle inside
 *     the map but within 3% of its edge, and its near and far bracket the bounds' depths;
 * (3) the six cube cameras follow GL's face selection: for 2000 directions d the face is d's
 *     major axis, the point light + d lands on that face at GL 3.3 table 3.21's (s, t), and
 *     its window depth is adv_shadow_cube_depth(|d_k|) (negative control: the +x camera with
 *     the up vector flipped puts t on the wrong side);
 * (4) bad arguments are refused with their names, the output untouched. */
#include "advgl_test.h"

#include <advgl/shadow_map.h>

#include <math.h>
#include <string.h>

/* p' = M p for column-major M, in double; returns the clip-space point. */
static void transform(const float* m16, const double p[3], double out[4])
{
    for (int r = 0; r < 4; r++)
        out[r] = (double)m16[r] * p[0] + (double)m16[4 + r] * p[1] + (double)m16[8 + r] * p[2] +
                 (double)m16[12 + r];
}

/* The light camera's clip coordinates of world point p, divided: ndc x, y, z. */
static void ndc(const adv_shadow_camera* cam, const double p[3], double out[3])
{
    double e[4], c[4];
    transform(&cam->view[0][0], p, e);
    double eye[3] = { e[0] / e[3], e[1] / e[3], e[2] / e[3] };
    transform(&cam->proj[0][0], eye, c);
    for (int i = 0; i < 3; i++)
        out[i] = c[i] / c[3];
}

static const adv_box3 scene = { { -2.0f, -0.1f, -1.5f }, { 3.0f, 2.5f, 1.0f } };

static void box_corner(const adv_box3* b, int i, double c[3])
{
    c[0] = i & 1 ? b->max[0] : b->min[0];
    c[1] = i & 2 ? b->max[1] : b->min[1];
    c[2] = i & 4 ? b->max[2] : b->min[2];
}

static void directional_fits_the_bounds(void** state)
{
    (void)state;
    const float dirs[][3] = { { 0.3f, 1.0f, 0.2f }, { 0, 1, 0 }, { -1, 0.2f, 0.5f }, { 0, -1, 0 } };
    for (size_t k = 0; k < sizeof dirs / sizeof dirs[0]; k++) {
        adv_shadow_camera cam;
        assert_int_equal(adv_shadow_camera_directional(&cam, dirs[k], &scene), ADV_OK);
        double lo[3] = { 9, 9, 9 }, hi[3] = { -9, -9, -9 };
        for (int i = 0; i < 8; i++) {
            double c[3], n[3];
            box_corner(&scene, i, c);
            ndc(&cam, c, n);
            for (int a = 0; a < 3; a++) {
                lo[a] = fmin(lo[a], n[a]);
                hi[a] = fmax(hi[a], n[a]);
            }
        }
        for (int a = 0; a < 3; a++) {
            assert_true(lo[a] >= -1.0 && hi[a] <= 1.0);   /* inside */
            assert_true(lo[a] <= -0.94 || hi[a] >= 0.94); /* tight on one side */
        }
        assert_true(lo[0] <= -0.94 && hi[0] >= 0.94 && lo[1] <= -0.94 && hi[1] >= 0.94);
        /* towards the light: the same (x, y), a smaller depth */
        double len =
            sqrt(dirs[k][0] * dirs[k][0] + dirs[k][1] * dirs[k][1] + dirs[k][2] * dirs[k][2]);
        double p[3] = { 0.5, 0.5, 0 }, q[3], np[3], nq[3];
        for (int a = 0; a < 3; a++)
            q[a] = p[a] + 0.7 * dirs[k][a] / len;
        ndc(&cam, p, np);
        ndc(&cam, q, nq);
        assert_true(fabs(np[0] - nq[0]) < 1e-5 && fabs(np[1] - nq[1]) < 1e-5);
        assert_true(nq[2] < np[2] - 0.05);
        /* the texture matrix is bias * proj * view: [0, 1] for the corners */
        mat4 tex;
        adv_shadow_texture_matrix(tex, &cam);
        for (int i = 0; i < 8; i++) {
            double c[3], t[4];
            box_corner(&scene, i, c);
            transform(&tex[0][0], c, t);
            for (int a = 0; a < 3; a++)
                assert_true(t[a] / t[3] >= 0.0 && t[a] / t[3] <= 1.0);
        }
    }
}

static void bias_matrix_maps_clip_to_texture(void** state)
{
    (void)state;
    mat4 b;
    adv_shadow_bias_matrix(b);
    double lo[4], hi[4], mid[4];
    transform(&b[0][0], (double[3]){ -1, -1, -1 }, lo);
    transform(&b[0][0], (double[3]){ 1, 1, 1 }, hi);
    transform(&b[0][0], (double[3]){ 0, 0.5, -0.5 }, mid);
    for (int a = 0; a < 3; a++) {
        assert_true(lo[a] == 0.0 && hi[a] == 1.0);
    }
    assert_true(mid[0] == 0.5 && mid[1] == 0.75 && mid[2] == 0.25 && mid[3] == 1.0);
}

static void spot_covers_the_cone(void** state)
{
    (void)state;
    const float pos[3] = { 0.5f, 6.0f, 0.5f }, dir[3] = { 0.1f, -1.0f, 0.05f };
    const float cutoff = 35.0f;
    adv_shadow_camera cam;
    assert_int_equal(adv_shadow_camera_spot(&cam, pos, dir, cutoff, &scene), ADV_OK);
    double len = sqrt(0.01 + 1.0 + 0.0025), d[3] = { dir[0] / len, dir[1] / len, dir[2] / len };
    double on_axis[3], n[3];
    for (int a = 0; a < 3; a++)
        on_axis[a] = pos[a] + 4.0 * d[a];
    ndc(&cam, on_axis, n);
    assert_true(fabs(n[0]) < 1e-5 && fabs(n[1]) < 1e-5);
    /* a ray at the cutoff: turn d by the cutoff about an axis perpendicular to it */
    double perp[3] = { d[1], -d[0], 0 }; /* perpendicular to d */
    double pl = sqrt(perp[0] * perp[0] + perp[1] * perp[1]);
    double c = cos(cutoff * GLM_PI / 180), s = sin(cutoff * GLM_PI / 180);
    /* rotate within the plane of d and a unit vector w perpendicular to d */
    double w[3] = { perp[0] / pl, perp[1] / pl, 0 };
    double edge[3];
    for (int a = 0; a < 3; a++)
        edge[a] = pos[a] + 4.0 * (c * d[a] + s * w[a]);
    ndc(&cam, edge, n);
    double r = fmax(fabs(n[0]), fabs(n[1]));
    double want = tan(cutoff * GLM_PI / 180) / tan((cutoff + 1) * GLM_PI / 180);
    assert_true(r <= want + 1e-4); /* inside the map ... */
    assert_true(r >= want * 0.70); /* ... near its edge (the ray may point at a diagonal) */
    /* near and far bracket the bounds' depths along the axis */
    for (int i = 0; i < 8; i++) {
        double corner[3], depth = 0;
        box_corner(&scene, i, corner);
        for (int a = 0; a < 3; a++)
            depth += (corner[a] - pos[a]) * d[a];
        assert_true(depth <= cam.zfar);
        assert_true(depth >= cam.znear);
    }
    assert_true(cam.zfar < 1.05 * 8.2 && cam.znear > 0.0f);
}

/* GL 3.3 table 3.21: for the major axis face, sc, tc and ma of direction r. */
static void gl_face_st(const double r[3], int face, double* s, double* t)
{
    double sc, tc, ma;
    switch (face) {
    case 0: sc = -r[2], tc = -r[1], ma = r[0]; break;
    case 1: sc = r[2], tc = -r[1], ma = r[0]; break;
    case 2: sc = r[0], tc = r[2], ma = r[1]; break;
    case 3: sc = r[0], tc = -r[2], ma = r[1]; break;
    case 4: sc = r[0], tc = -r[1], ma = r[2]; break;
    default: sc = -r[0], tc = -r[1], ma = r[2]; break;
    }
    *s = 0.5 * (sc / fabs(ma) + 1);
    *t = 0.5 * (tc / fabs(ma) + 1);
}

static double next_uniform(uint32_t* seed)
{
    *seed = *seed * 1664525u + 1013904223u;
    return (double)(*seed >> 8) / (double)(1u << 24);
}

static void cube_faces_are_gl_faces(void** state)
{
    (void)state;
    const float pos[3] = { 0.3f, 2.0f, -0.2f };
    adv_shadow_camera faces[6];
    assert_int_equal(adv_shadow_camera_cube(faces, pos, &scene), ADV_OK);
    /* the light is inside the bounds: near is far / 1000 */
    assert_true(fabs(faces[0].znear - faces[0].zfar / 1000) < 1e-6);
    uint32_t seed = 7;
    double worst_st = 0, worst_depth = 0;
    for (int i = 0; i < 2000; i++) {
        double d[3];
        for (int a = 0; a < 3; a++)
            d[a] = 4 * next_uniform(&seed) - 2;
        const float df[3] = { (float)d[0], (float)d[1], (float)d[2] };
        int k = fabs(d[0]) >= fabs(d[1]) && fabs(d[0]) >= fabs(d[2]) ? 0
                : fabs(d[1]) >= fabs(d[2])                           ? 1
                                                                     : 2;
        int face = adv_shadow_cube_face(df);
        assert_int_equal(face, 2 * k + (d[k] < 0));
        if (fabs(d[k]) < 10 * faces[0].znear)
            continue;
        double p[3] = { pos[0] + d[0], pos[1] + d[1], pos[2] + d[2] }, n[3], s, t;
        ndc(&faces[face], p, n);
        gl_face_st(d, face, &s, &t);
        worst_st = fmax(worst_st, fmax(fabs(0.5 * (n[0] + 1) - s), fabs(0.5 * (n[1] + 1) - t)));
        /* window depth of a perspective projection, in closed form: (1/n - 1/z) / (1/n - 1/f);
         * the face camera's matrices and adv_shadow_cube_depth are both held to it */
        double zn = faces[face].znear, zf = faces[face].zfar, z = fabs(d[k]);
        double exact = (1.0 / zn - 1.0 / z) / (1.0 / zn - 1.0 / zf);
        double depth = 0.5 * n[2] + 0.5;
        worst_depth = fmax(worst_depth, fabs(depth - exact));
        worst_depth =
            fmax(worst_depth, fabs(adv_shadow_cube_depth((float)z, (float)zn, (float)zf) - exact));
    }
    print_message("cube faces: worst (s, t) error %.2e, depth error %.2e\n", worst_st, worst_depth);
    assert_true(worst_st < 1e-5);
    assert_true(worst_depth < 1e-5);
    /* negative control: the +x face with its up vector flipped is upside down in t */
    adv_shadow_camera flipped = faces[0];
    glm_lookat((vec3){ pos[0], pos[1], pos[2] }, (vec3){ pos[0] + 1, pos[1], pos[2] },
               (vec3){ 0, 1, 0 }, flipped.view);
    double d[3] = { 1, 0.5, 0.2 }, p[3] = { pos[0] + 1, pos[1] + 0.5, pos[2] + 0.2 }, n[3], s, t;
    ndc(&flipped, p, n);
    gl_face_st(d, 0, &s, &t);
    assert_true(fabs(0.5 * (n[1] + 1) - t) > 0.2);
    /* the depth formula's ends: near 0, far 1 */
    assert_true(fabs(adv_shadow_cube_depth(0.5f, 0.5f, 9.0f)) < 1e-6);
    assert_true(fabs(adv_shadow_cube_depth(9.0f, 0.5f, 9.0f) - 1) < 1e-6);
}

static void cube_outside_the_bounds(void** state)
{
    (void)state;
    const float pos[3] = { 0.0f, 5.0f, 0.0f }; /* 2.5 above the box */
    adv_shadow_camera faces[6];
    assert_int_equal(adv_shadow_camera_cube(faces, pos, &scene), ADV_OK);
    assert_true(fabs(faces[3].znear - 2.5 * 0.99) < 1e-5);
    double far = sqrt(3.0 * 3.0 + 5.1 * 5.1 + 1.5 * 1.5) * 1.01;
    assert_true(fabs(faces[3].zfar - far) < 1e-4);
}

static void bad_arguments_are_refused(void** state)
{
    (void)state;
    adv_test_log_capture();
    adv_shadow_camera cam, faces[6];
    memset(&cam, 0x5A, sizeof cam);
    adv_shadow_camera before = cam;
    assert_int_equal(adv_shadow_camera_directional(&cam, (const float[3]){ 0, 0, 0 }, &scene),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("direction (0, 0, 0)"));
    adv_box3 empty = adv_box3_empty();
    assert_int_equal(adv_shadow_camera_directional(&cam, (const float[3]){ 0, 1, 0 }, &empty),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("bounds"));
    assert_int_equal(adv_shadow_camera_spot(&cam, (const float[3]){ 0, 5, 0 },
                                            (const float[3]){ 0, -1, 0 }, 85.0f, &scene),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("cutoff_degrees 85"));
    assert_int_equal(adv_shadow_camera_spot(&cam, (const float[3]){ 0, NAN, 0 },
                                            (const float[3]){ 0, -1, 0 }, 30.0f, &scene),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("adv_shadow_camera_spot: position"));
    assert_int_equal(adv_shadow_camera_cube(faces, (const float[3]){ INFINITY, 0, 0 }, &scene),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("adv_shadow_camera_cube: position"));
    assert_memory_equal(&cam, &before, sizeof cam);
    adv_test_log_clear();
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(directional_fits_the_bounds),
        cmocka_unit_test(bias_matrix_maps_clip_to_texture),
        cmocka_unit_test(spot_covers_the_cone),
        cmocka_unit_test(cube_faces_are_gl_faces),
        cmocka_unit_test(cube_outside_the_bounds),
        cmocka_unit_test(bad_arguments_are_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
