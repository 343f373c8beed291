/* Distortion correction (course 4.7), the geometry: the off-axis frustum is the analytic one
 * for a centred eye and Kooima's off centre (the screen's corners land on the corners of the
 * image); the keystone homography takes the projector pixels that light the screen's corners
 * to its corners exactly; screen grids lie on the surface and the warp grid's two images
 * agree with ray casting; bad set-ups are rejected with one message each. */
#include "advgl_test.h"

#include <advgl/distortion.h>
#include <advgl/matrix_stack.h>

#include <math.h>

/* dst = m * (p, 1) in double; returns nothing, dst[3] is w. */
static void transform_point(mat4 m, const double p[3], double dst[4])
{
    for (int r = 0; r < 4; r++)
        dst[r] = (double)m[0][r] * p[0] + (double)m[1][r] * p[1] + (double)m[2][r] * p[2] +
                 (double)m[3][r];
}

static void assert_near(double actual, double expected, double tol)
{
    if (fabs(actual - expected) > tol)
        fail_msg("got %.9g, expected %.9g (tolerance %g)", actual, expected, tol);
}

/* A 0.4 x 0.3 screen in the plane z = -0.6, centred on the z axis, facing +z. */
static const adv_flat_screen centred_screen = {
    .lower_left = { -0.2, -0.15, -0.6 },
    .lower_right = { 0.2, -0.15, -0.6 },
    .upper_left = { -0.2, 0.15, -0.6 },
};

static void test_offaxis_centred_is_symmetric(void** state)
{
    (void)state;
    adv_offaxis_view v;
    adv_offaxis_desc d = { .screen = centred_screen, .znear = 0.1, .zfar = 10 };
    assert_int_equal(adv_distortion_offaxis(&v, &d), ADV_OK);
    /* advgl/stereo.h's window: -W n / (2 D) .. W n / (2 D). */
    assert_near(v.left, -0.4 * 0.1 / 1.2, 1e-12);
    assert_near(v.right, 0.4 * 0.1 / 1.2, 1e-12);
    assert_near(v.bottom, -0.3 * 0.1 / 1.2, 1e-12);
    assert_near(v.top, 0.3 * 0.1 / 1.2, 1e-12);
    assert_near(v.distance, 0.6, 1e-12);
    mat4 expected;
    adv_matrix_frustum(expected, v.left, v.right, v.bottom, v.top, 0.1, 10);
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) {
            assert_near(v.projection[c][r], expected[c][r], 1e-6);
            assert_near(v.view[c][r], c == r ? 1.0 : 0.0, 1e-7);
        }
}

/* An eye at (0.1, 0.05, 0) before the same screen: the window shifts by -offset n / D. */
static void test_offaxis_offcentre_formula(void** state)
{
    (void)state;
    adv_offaxis_view v;
    adv_offaxis_desc d = {
        .screen = centred_screen, .eye = { 0.1, 0.05, 0.0 }, .znear = 0.1, .zfar = 10
    };
    assert_int_equal(adv_distortion_offaxis(&v, &d), ADV_OK);
    double k = 0.1 / 0.6;
    assert_near(v.left, (-0.2 - 0.1) * k, 1e-12);
    assert_near(v.right, (0.2 - 0.1) * k, 1e-12);
    assert_near(v.bottom, (-0.15 - 0.05) * k, 1e-12);
    assert_near(v.top, (0.15 - 0.05) * k, 1e-12);
}

/* A tilted, turned screen and an eye off its axis (Kooima's general case): each corner of
 * the screen lands on the matching corner of NDC, whatever the orientation. */
static void test_offaxis_corners_land_on_image_corners(void** state)
{
    (void)state;
    /* A 1.6 x 0.9 screen, turned 30 degrees about y and tilted 10 about its x. */
    mat4 turn;
    adv_matrix_rotate(turn, 30, 0, 1, 0);
    mat4 tilt;
    adv_matrix_rotate(tilt, 10, 1, 0, 0);
    adv_matrix_mul(turn, turn, tilt);
    const double local[4][3] = {
        { -0.8, -0.45, -2 }, { 0.8, -0.45, -2 }, { -0.8, 0.45, -2 }, { 0.8, 0.45, -2 }
    };
    double world[4][3];
    for (int i = 0; i < 4; i++) {
        double p[4];
        transform_point(turn, local[i], p);
        for (int a = 0; a < 3; a++)
            world[i][a] = p[a] + (a == 1 ? 1.2 : 0.0);
    }
    adv_offaxis_desc d = { .eye = { 0.4, 1.0, 0.3 } };
    for (int a = 0; a < 3; a++)
        d.screen.lower_left[a] = world[0][a], d.screen.lower_right[a] = world[1][a],
        d.screen.upper_left[a] = world[2][a];
    adv_offaxis_view v;
    assert_int_equal(adv_distortion_offaxis(&v, &d), ADV_OK);
    const double ndc[4][2] = { { -1, -1 }, { 1, -1 }, { -1, 1 }, { 1, 1 } };
    for (int i = 0; i < 4; i++) {
        double c[4];
        transform_point(v.view_projection, world[i], c);
        assert_true(c[3] > 0);
        assert_near(c[0] / c[3], ndc[i][0], 1e-5);
        assert_near(c[1] / c[3], ndc[i][1], 1e-5);
    }
    assert_true(v.distance > 0);
}

/* A projector 0.8 above the viewer, tilted down at the centre of a 1.6 x 1.2 wall screen. */
static adv_keystone_desc keystone_setup(void)
{
    return (adv_keystone_desc){
        .screen = { .lower_left = { -0.8, -0.6, -3 },
                    .lower_right = { 0.8, -0.6, -3 },
                    .upper_left = { -0.8, 0.6, -3 } },
        .projector = { .position = { 0.1, 0.8, 0 },
                       .target = { 0, 0, -3 },
                       .fovy_degrees = 40,
                       .aspect = 1.333 },
    };
}

static void test_keystone_maps_corners_exactly(void** state)
{
    (void)state;
    adv_keystone_desc d = keystone_setup();
    adv_keystone k;
    assert_int_equal(adv_distortion_keystone(&k, &d), ADV_OK);
    const double st[4][2] = { { 0, 0 }, { 1, 0 }, { 0, 1 }, { 1, 1 } };
    for (int i = 0; i < 4; i++) {
        double got[2];
        adv_keystone_apply(&k, k.corners_ndc[i][0], k.corners_ndc[i][1], got);
        assert_near(got[0], st[i][0], 1e-6);
        assert_near(got[1], st[i][1], 1e-6);
        /* The texture matrix is the same map, as textureProj evaluates it. */
        double c[4];
        transform_point(k.texture_matrix,
                        (double[3]){ k.corners_ndc[i][0], k.corners_ndc[i][1], 0.7 }, c);
        assert_true(c[3] > 0);
        assert_near(c[0] / c[3], st[i][0], 1e-5);
        assert_near(c[1] / c[3], st[i][1], 1e-5);
        assert_near(c[2], 0, 0);
    }
    /* The keystone is real: the top of the screen is narrower in the projector's image than
     * the bottom is (the projector is above, nearer the top edge... and looks down). */
    double top = k.corners_ndc[3][0] - k.corners_ndc[2][0];
    double bottom = k.corners_ndc[1][0] - k.corners_ndc[0][0];
    assert_true(fabs(top - bottom) > 0.02);
}

/* An interior point of the screen, projected by the projector, maps back to its (s, t). */
static void test_keystone_interior_points(void** state)
{
    (void)state;
    adv_keystone_desc d = keystone_setup();
    adv_keystone k;
    adv_distortion_matrices m;
    assert_int_equal(adv_distortion_keystone(&k, &d), ADV_OK);
    assert_int_equal(adv_distortion_camera_matrices(&m, &d.projector), ADV_OK);
    for (int i = 0; i <= 8; i++) {
        double s = i / 8.0, t = (i * 3 % 8) / 8.0;
        double p[3] = { -0.8 + 1.6 * s, -0.6 + 1.2 * t, -3 }, c[4], got[2];
        transform_point(m.view_projection, p, c);
        adv_keystone_apply(&k, c[0] / c[3], c[1] / c[3], got);
        assert_near(got[0], s, 1e-5);
        assert_near(got[1], t, 1e-5);
    }
}

static adv_curved_screen dome(void)
{
    return (adv_curved_screen){ .shape = ADV_SCREEN_DOME,
                                .centre = { 0, 0, 0 },
                                .radius = 2,
                                .azimuth_degrees = 140,
                                .elevation_min_degrees = -25,
                                .elevation_max_degrees = 55 };
}

static adv_curved_screen cylinder(void)
{
    return (adv_curved_screen){ .shape = ADV_SCREEN_CYLINDER,
                                .centre = { 0, 0.2, 0 },
                                .radius = 2.5,
                                .up = { 0, 2, 0 },
                                .front = { 0.3, 0.2, -1 },
                                .azimuth_degrees = 120,
                                .height_min = -0.8,
                                .height_max = 1.2 };
}

/* Distance from the sphere's centre or the cylinder's axis (y through centre). */
static double radial_distance(const adv_curved_screen* s, const float* p)
{
    double d[3] = { p[0] - s->centre[0], p[1] - s->centre[1], p[2] - s->centre[2] };
    if (s->shape == ADV_SCREEN_CYLINDER)
        d[1] = 0; /* the test cylinders' axes are along y */
    return sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

static void check_screen_mesh_on_surface(adv_curved_screen s)
{
    adv_mesh m;
    assert_int_equal(adv_curved_screen_mesh(&m, &s, 16, 12, NULL), ADV_OK);
    assert_int_equal(m.vertex_count, 17 * 13);
    assert_int_equal(m.face_count, 2 * 16 * 12);
    for (size_t k = 0; k < m.vertex_count; k++)
        assert_near(radial_distance(&s, m.positions + 3 * k), s.radius, 1e-5 * s.radius);
    /* Rays from inside through the grid points hit the surface there, at (u, v). */
    const double inside[3] = { 0.3, 0.4, 0.1 };
    for (size_t k = 0; k < m.vertex_count; k += 7) {
        const float* p = m.positions + 3 * k;
        double dir[3] = { p[0] - inside[0], p[1] - inside[1], p[2] - inside[2] }, hit[3], uv[2];
        assert_true(adv_curved_screen_intersect(&s, inside, dir, hit, uv));
        for (int a = 0; a < 3; a++)
            assert_near(hit[a], p[a], 1e-5);
        assert_near(uv[0], m.texcoords[2 * k], 1e-5);
        assert_near(uv[1], m.texcoords[2 * k + 1], 1e-5);
    }
    /* Outside the angular extent: behind the viewer, the ray misses. */
    double hit[3];
    assert_false(adv_curved_screen_intersect(&s, inside, (double[3]){ 0, 0, 1 }, hit, NULL));
    adv_mesh_deinit(&m);
}

static void test_screen_grids_lie_on_surface(void** state)
{
    (void)state;
    check_screen_mesh_on_surface(dome());
    check_screen_mesh_on_surface(cylinder());
}

static adv_warp_grid_desc grid_setup(const adv_curved_screen* s)
{
    return (adv_warp_grid_desc){
        .screen = s,
        .projector = { .position = { 0, 1.0, 1.2 },
                       .target = { 0, 0.4, -2 },
                       .fovy_degrees = 70,
                       .aspect = 1.25 },
        .observer = { .position = { 0.2, 0, 0.3 }, .target = { 0, 0.3, -2 }, .fovy_degrees = 75 },
        .columns = 24,
        .rows = 18,
    };
}

/* Each warp grid vertex: the projector ray through its NDC hits the screen at a point the
 * observer sees at its texcoord. */
static void check_warp_grid(adv_curved_screen s)
{
    adv_warp_grid_desc d = grid_setup(&s);
    adv_test_counting n = { 0 };
    adv_allocator counting = adv_test_counting_allocator(&n);
    adv_mesh m;
    assert_int_equal(adv_warp_grid_build(&m, &d, &counting), ADV_OK);
    assert_true(m.face_count > 0 && m.face_count <= 2 * 24 * 18);
    adv_distortion_matrices pm, om;
    assert_int_equal(adv_distortion_camera_matrices(&pm, &d.projector), ADV_OK);
    assert_int_equal(adv_distortion_camera_matrices(&om, &d.observer), ADV_OK);
    mat4 inv;
    glm_mat4_inv(pm.view_projection, inv);
    /* Rays through rim vertices, rounded to float, may leave the extent by a hair: cast them
     * at the whole sphere or cylinder (from inside, the one forward hit). */
    adv_curved_screen whole = s;
    whole.azimuth_degrees = 360, whole.elevation_min_degrees = -90;
    whole.elevation_max_degrees = 90, whole.height_min = -100, whole.height_max = 100;
    for (size_t k = 0; k < m.vertex_count; k++) {
        const float* p = m.positions + 3 * k;
        assert_near(p[2], 0, 0);
        double far_pt[4];
        transform_point(inv, (double[3]){ p[0], p[1], 0.5 }, far_pt);
        double dir[3], hit[3], c[4];
        for (int a = 0; a < 3; a++)
            dir[a] = far_pt[a] / far_pt[3] - d.projector.position[a];
        assert_true(adv_curved_screen_intersect(&whole, d.projector.position, dir, hit, NULL));
        transform_point(om.view_projection, hit, c);
        assert_near(0.5 * c[0] / c[3] + 0.5, m.texcoords[2 * k], 2e-4);
        assert_near(0.5 * c[1] / c[3] + 0.5, m.texcoords[2 * k + 1], 2e-4);
    }
    adv_mesh_deinit(&m);
    assert_true(n.allocs > 0);
    assert_int_equal(n.allocs, n.frees);
}

static void test_warp_grid_matches_ray_casting(void** state)
{
    (void)state;
    check_warp_grid(dome());
    check_warp_grid(cylinder());
}

/* Cameras and screens that cannot work: one error message each, naming the problem. */
static void expect_error(adv_result r, const char* needle)
{
    assert_int_equal(r, ADV_ERR_INVALID_ARGUMENT);
    assert_int_equal(adv_test_log_error_count(), 1);
    if (!adv_test_log_contains(needle))
        fail_msg("no logged message contains \"%s\"", needle);
    adv_test_log_clear();
}

static void test_bad_offaxis_and_keystone(void** state)
{
    (void)state;
    adv_test_log_capture();
    adv_test_log_clear();
    adv_offaxis_view v;
    adv_offaxis_desc d = { .screen = centred_screen, .eye = { 0, 0, -1 } };
    expect_error(adv_distortion_offaxis(&v, &d), "behind the screen plane");
    d.eye[2] = 0, d.screen.lower_right[0] = -0.2; /* lower_right on lower_left */
    expect_error(adv_distortion_offaxis(&v, &d), "degenerate");
    d.screen = centred_screen, d.screen.upper_left[0] = 0.1; /* a parallelogram */
    expect_error(adv_distortion_offaxis(&v, &d), "not a rectangle");
    d.screen = centred_screen, d.znear = 2, d.zfar = 1;
    expect_error(adv_distortion_offaxis(&v, &d), "znear");

    adv_keystone k;
    adv_keystone_desc kd = keystone_setup();
    kd.projector.position[2] = -4; /* behind the wall */
    expect_error(adv_distortion_keystone(&k, &kd), "behind the screen plane");
    kd = keystone_setup(), kd.projector.target[2] = 5; /* in front, looking away */
    expect_error(adv_distortion_keystone(&k, &kd), "behind the projector");
    kd = keystone_setup(), kd.projector.fovy_degrees = 180;
    expect_error(adv_distortion_keystone(&k, &kd), "fovy_degrees 180");
    kd = keystone_setup(), kd.projector.up[1] = 0, kd.projector.up[2] = -1;
    kd.projector.target[0] = 0.1, kd.projector.target[1] = 0.8;
    expect_error(adv_distortion_keystone(&k, &kd), "parallel");
}

static void test_bad_screens_and_grids(void** state)
{
    (void)state;
    adv_test_log_capture();
    adv_test_log_clear();
    adv_curved_screen s = dome();
    adv_warp_grid_desc d = grid_setup(&s);
    adv_mesh m = { 0 };
    s.radius = 0;
    expect_error(adv_warp_grid_build(&m, &d, NULL), "radius 0");
    s = dome(), s.elevation_max_degrees = -30;
    expect_error(adv_warp_grid_build(&m, &d, NULL), "elevation");
    s = dome(), s.front[1] = 1, s.front[2] = 0; /* along up */
    expect_error(adv_warp_grid_build(&m, &d, NULL), "parallel to up");
    s = dome(), s.azimuth_degrees = 400;
    expect_error(adv_warp_grid_build(&m, &d, NULL), "azimuth_degrees 400");
    s = cylinder(), s.height_min = 1, s.height_max = 1;
    expect_error(adv_warp_grid_build(&m, &d, NULL), "height");
    s = dome(), s.shape = (adv_screen_shape)7;
    expect_error(adv_warp_grid_build(&m, &d, NULL), "shape 7");
    /* A projector inside the dome pointing away from it (at the open back). */
    s = dome();
    d.projector.target[2] = 5, d.projector.target[1] = 1.0;
    expect_error(adv_warp_grid_build(&m, &d, NULL), "no cell");
    d = grid_setup(&s), d.observer.position[0] = d.observer.target[0] = 0;
    d.observer.position[2] = d.observer.target[2] = 0, d.observer.target[1] = 3;
    expect_error(adv_warp_grid_build(&m, &d, NULL), "parallel");
    assert_null(m.positions); /* untouched on failure */
    d = grid_setup(&s), d.columns = 5000;
    assert_int_equal(adv_warp_grid_build(&m, &d, NULL), ADV_ERR_LIMIT);
    adv_test_log_clear();
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_offaxis_centred_is_symmetric),
        cmocka_unit_test(test_offaxis_offcentre_formula),
        cmocka_unit_test(test_offaxis_corners_land_on_image_corners),
        cmocka_unit_test(test_keystone_maps_corners_exactly),
        cmocka_unit_test(test_keystone_interior_points),
        cmocka_unit_test(test_screen_grids_lie_on_surface),
        cmocka_unit_test(test_warp_grid_matches_ray_casting),
        cmocka_unit_test(test_bad_offaxis_and_keystone),
        cmocka_unit_test(test_bad_screens_and_grids),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
