/* The analytic CSG ray caster (tests/common/csg_raycast.h), the ground truth of the stencil CSG
 * tests: exact depths and ids at known pixels, projected areas of every shape against their
 * closed forms, the CSG operators' surfaces (difference, intersection, both torus intervals),
 * the near plane cutting a solid, the eye inside a subtracted sphere, orthographic cameras,
 * the comparison score, the id picture, errors, and the speed over 300 primitives.
 * Every rendered id image is written to test-output/csg_raycast/<test>.png. */
#include "advgl_test.h"
#include "csg_raycast.h"

#include <advgl/csg.h>
#include <advgl/png.h>

#include <cglm/cglm.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#if defined(__SANITIZE_ADDRESS__)
#define SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
#define SANITIZED 1
#endif
#endif
#ifndef SANITIZED
#define SANITIZED 0
#endif

enum { N = 129, MID = 64 }; /* odd size: pixel MID's centre is on the axis exactly */

/* ---- helpers ----------------------------------------------------------------------------- */

static void parse_in(const char* json, const char* base_dir, adv_scene* s)
{
    adv_result r = adv_scene_parse(s, json, strlen(json), "test.json", base_dir, NULL);
    assert_int_equal(r, ADV_OK);
}

static void parse(const char* json, adv_scene* s) { parse_in(json, NULL, s); }

/* A rendering and the matrices it used. */
typedef struct shot {
    adv_image ids, depth;
    float view[16], proj[16];
    int w, h;
} shot;

static void save_ids(const char* name, const adv_image* ids)
{
    char rel[256];
    snprintf(rel, sizeof rel, "csg_raycast/%s.png", name);
    assert_int_equal(csg_raycast_write_ids_png(adv_test_out_path(rel), ids), ADV_OK);
}

/* Cast expr (NULL: the scene's) with the camera cam (NULL: the scene's). */
static shot cast_camera(const char* name, const adv_scene* s, const char* expr,
                        const adv_scene_camera* cam, int w, int h)
{
    shot t = { .w = w, .h = h };
    adv_scene_camera_matrices(cam ? cam : &s->camera, (float)w / (float)h, t.view, t.proj);
    csg_raycast_desc d = { w, h, t.view, t.proj };
    assert_int_equal(csg_raycast(s, expr, &d, &t.ids, &t.depth), ADV_OK);
    assert_int_equal(t.ids.width, (uint32_t)w);
    assert_int_equal(t.depth.height, (uint32_t)h);
    save_ids(name, &t.ids);
    return t;
}

static shot cast(const char* name, const adv_scene* s, const char* expr)
{
    return cast_camera(name, s, expr, NULL, N, N);
}

static void shot_free(shot* t)
{
    adv_image_deinit(&t->ids);
    adv_image_deinit(&t->depth);
}

static long id_at(const shot* t, int x, int y)
{
    return csg_raycast_id_at(&t->ids, (uint32_t)x, (uint32_t)y);
}

static double depth_at(const shot* t, int x, int y)
{
    return adv_image_get(&t->depth, (uint32_t)x, (uint32_t)y, 0);
}

static size_t count_id(const shot* t, long id)
{
    size_t n = 0;
    for (int y = 0; y < t->h; y++)
        for (int x = 0; x < t->w; x++)
            n += id_at(t, x, y) == id;
    return n;
}

static void project(const shot* t, const double p[3], double clip[4])
{
    double e[4];
    for (int r = 0; r < 4; r++)
        e[r] = t->view[r] * p[0] + t->view[4 + r] * p[1] + t->view[8 + r] * p[2] + t->view[12 + r];
    for (int r = 0; r < 4; r++)
        clip[r] = t->proj[r] * e[0] + t->proj[4 + r] * e[1] + t->proj[8 + r] * e[2] +
                  t->proj[12 + r] * e[3];
}

/* The analytic window depth of a world point under the shot's matrices. */
static double window_depth(const shot* t, double x, double y, double z)
{
    double clip[4];
    project(t, (double[3]){ x, y, z }, clip);
    return (clip[2] / clip[3] + 1) * 0.5;
}

/* The pixel whose area contains the projection of a world point. */
static void pixel_of(const shot* t, double x, double y, double z, int* px, int* py)
{
    double clip[4];
    project(t, (double[3]){ x, y, z }, clip);
    *px = (int)floor((clip[0] / clip[3] + 1) * 0.5 * t->w);
    *py = (int)floor((1 - clip[1] / clip[3]) * 0.5 * t->h);
}

/* World area of one pixel under an orthographic projection (from the matrix itself). */
static double ortho_pixel_area(const shot* t)
{
    return (2.0 / t->proj[0] / t->w) * (2.0 / t->proj[5] / t->h);
}

static void assert_close(double actual, double expected, double tol, const char* what)
{
    if (fabs(actual - expected) > tol)
        fail_msg("%s: %.9g, expected %.9g (tolerance %g)", what, actual, expected, tol);
}

static void assert_area(size_t pixels, double expected_pixels, double rel, const char* what)
{
    if (fabs((double)pixels - expected_pixels) > rel * expected_pixels)
        fail_msg("%s: %zu pixels, expected %.1f (within %g%%)", what, pixels, expected_pixels,
                 rel * 100);
}

static adv_scene_camera ortho_camera(double ex, double ey, double ez, double ux, double uy,
                                     double uz, float height)
{
    adv_scene_camera c = { .eye = { (float)ex, (float)ey, (float)ez },
                           .up = { (float)ux, (float)uy, (float)uz },
                           .projection = ADV_SCENE_ORTHOGRAPHIC,
                           .height = height,
                           .near_z = 1,
                           .far_z = 20,
                           .fovy = 40 };
    return c;
}

#define CAMERA_Z5                                                                                  \
    "\"camera\": {\"eye\": [0, 0, 5], \"center\": [0, 0, 0], \"up\": [0, 1, 0], "                  \
    "\"fovy\": 40, \"near\": 1, \"far\": 10}, "

static void setup_log(void)
{
    adv_test_log_capture();
    adv_test_log_clear();
}

/* ---- single shapes ----------------------------------------------------------------------- */

static void test_sphere_head_on(void** state)
{
    (void)state;
    adv_scene s;
    parse("{" CAMERA_Z5 "\"primitives\": [{\"name\": \"ball\", \"shape\": \"sphere\"}]}", &s);
    shot t = cast("sphere_head_on", &s, NULL);
    assert_int_equal(id_at(&t, MID, MID), 1);
    assert_close(depth_at(&t, MID, MID), window_depth(&t, 0, 0, 1), 1e-6, "centre depth");
    assert_int_equal(id_at(&t, 0, 0), 0);
    assert_true(depth_at(&t, 0, 0) == 1.0);
    /* the silhouette cone from distance 5 has half angle asin(1/5); proj[5] = 1/tan(fovy/2) */
    double r_ndc = tan(asin(0.2)) * t.proj[5], r_px = r_ndc * N / 2.0;
    assert_area(count_id(&t, 1), M_PI * r_px * r_px, 0.01, "sphere disc");
    shot_free(&t);
    adv_scene_deinit(&s);
}

/* Orthographic projected areas of every shape against their closed forms, transforms included. */
typedef struct area_case {
    const char* name;
    const char* primitive; /* JSON object */
    double eye[3], up[3];
    double area; /* world units^2 */
} area_case;

static void test_ortho_areas(void** state)
{
    (void)state;
    const double R = 0.8, r = 0.35;
    const area_case cases[] = {
        { "area_sphere",
          "{\"name\": \"p\", \"shape\": \"sphere\"}",
          { 0, 0, 5 },
          { 0, 1, 0 },
          M_PI },
        { "area_cylinder_axis",
          "{\"name\": \"p\", \"shape\": \"cylinder\"}",
          { 0, 0, 5 },
          { 0, 1, 0 },
          M_PI },
        /* side views turned about the view axis: axis-aligned edges would count whole rows */
        { "area_cylinder_side",
          "{\"name\": \"p\", \"shape\": \"cylinder\", \"transform\": [{\"rotate\": [20, 1, 0, "
          "0]}]}",
          { 5, 0, 0 },
          { 0, 0, 1 },
          2.0 },
        { "area_cone_side",
          "{\"name\": \"p\", \"shape\": \"cone\", \"transform\": [{\"rotate\": [20, 0, 1, 0]}]}",
          { 0, -5, 0 },
          { 0, 0, 1 },
          1.0 },
        { "area_cone_below",
          "{\"name\": \"p\", \"shape\": \"cone\"}",
          { 0, 0, -5 },
          { 0, 1, 0 },
          M_PI },
        { "area_torus_above",
          "{\"name\": \"p\", \"shape\": \"torus\", \"major\": 0.8, \"minor\": 0.35}",
          { 0, 0, 5 },
          { 0, 1, 0 },
          4 * M_PI * R * r },
        { "area_torus_rotated",
          "{\"name\": \"p\", \"shape\": \"torus\", \"major\": 0.8, \"minor\": 0.35, "
          "\"transform\": [{\"rotate\": [90, 1, 0, 0]}]}",
          { 0, 5, 0 },
          { 0, 0, 1 },
          4 * M_PI * R * r },
        /* a cube of edge 1 seen along n covers |nx| + |ny| + |nz|: sqrt(3) along a diagonal */
        { "area_box_diagonal",
          "{\"name\": \"p\", \"shape\": \"box\", \"transform\": [{\"scale\": [0.5, 0.5, 0.5]}]}",
          { 3, 3, 3 },
          { 0, 1, 0 },
          sqrt(3.0) },
        { "area_box_scaled_rotated",
          "{\"name\": \"p\", \"shape\": \"box\", \"transform\": [{\"translate\": [0.2, -0.1, 0]}, "
          "{\"rotate\": [30, 0, 0, 1]}, {\"scale\": [1.2, 0.6, 0.3]}]}",
          { 0, 0, 5 },
          { 0, 1, 0 },
          2.4 * 1.2 },
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const area_case* c = &cases[i];
        char json[512];
        snprintf(json, sizeof json, "{\"primitives\": [%s]}", c->primitive);
        adv_scene s;
        parse(json, &s);
        adv_scene_camera cam =
            ortho_camera(c->eye[0], c->eye[1], c->eye[2], c->up[0], c->up[1], c->up[2], 4);
        shot t = cast_camera(c->name, &s, NULL, &cam, N, N);
        assert_area(count_id(&t, 1), c->area / ortho_pixel_area(&t), 0.01, c->name);
        assert_int_equal(count_id(&t, 1) + count_id(&t, 0), (size_t)N * N);
        shot_free(&t);
        adv_scene_deinit(&s);
    }
}

/* The apex of the cone and the cap of the cylinder at exact depths (the apex ray is the
 * quadratic's double root). */
static void test_cone_apex_and_cap_depth(void** state)
{
    (void)state;
    adv_scene s;
    parse("{\"primitives\": [{\"name\": \"c\", \"shape\": \"cone\"}, {\"name\": \"k\", \"shape\": "
          "\"cylinder\"}]}",
          &s);
    adv_scene_camera cam = ortho_camera(0, 0, 5, 0, 1, 0, 4);
    shot t = cast_camera("cone_apex", &s, "c", &cam, N, N);
    assert_int_equal(id_at(&t, MID, MID), 1);
    assert_close(depth_at(&t, MID, MID), window_depth(&t, 0, 0, 0.5), 1e-6, "cone apex depth");
    shot_free(&t);
    t = cast_camera("cylinder_cap", &s, "k", &cam, N, N);
    assert_int_equal(id_at(&t, MID, MID), 2);
    assert_close(depth_at(&t, MID, MID), window_depth(&t, 0, 0, 0.5), 1e-6, "cylinder cap depth");
    shot_free(&t);
    adv_scene_deinit(&s);
}

/* ---- CSG --------------------------------------------------------------------------------- */

static void test_cube_minus_sphere(void** state)
{
    (void)state;
    adv_scene s;
    parse("{" CAMERA_Z5 "\"primitives\": [{\"name\": \"cube\", \"shape\": \"box\"}, "
          "{\"name\": \"ball\", \"shape\": \"sphere\", "
          "\"transform\": [{\"translate\": [0, 0, 1]}, {\"scale\": [0.8, 0.8, 0.8]}]}], "
          "\"csg\": \"cube - ball\"}",
          &s);
    shot t = cast("cube_minus_sphere", &s, NULL);
    /* along the axis the cube is [-1, 1] and the ball [0.2, 1.8]: the bowl's bottom at 0.2 */
    assert_int_equal(id_at(&t, MID, MID), 2);
    assert_close(depth_at(&t, MID, MID), window_depth(&t, 0, 0, 0.2), 1e-6, "bowl depth");
    assert_true(depth_at(&t, MID, MID) > window_depth(&t, 0, 0, 1));
    /* (0.9, 0, 1) is on the cube's face outside the ball */
    int px, py;
    pixel_of(&t, 0.9, 0, 1, &px, &py);
    assert_int_equal(id_at(&t, px, py), 1);
    double o[3], d[3];
    assert_true(csg_raycast_pixel_ray(t.view, t.proj, N, N, px, py, o, d));
    double tf = (1 - o[2]) / d[2];
    assert_close(depth_at(&t, px, py), window_depth(&t, o[0] + tf * d[0], o[1] + tf * d[1], 1),
                 1e-6, "face depth");
    /* the scene's csg and the same expression given explicitly agree */
    shot e = cast("cube_minus_sphere_explicit", &s, "cube - ball");
    adv_test_assert_images_close("cube_minus_sphere_explicit", &e.ids, &t.ids, 0);
    shot_free(&e);
    shot_free(&t);
    adv_scene_deinit(&s);
}

static void test_torus_from_above(void** state)
{
    (void)state;
    adv_scene s;
    parse("{" CAMERA_Z5
          "\"primitives\": [{\"name\": \"ring\", \"shape\": \"torus\", \"major\": 0.8, "
          "\"minor\": 0.35}]}",
          &s);
    shot t = cast("torus_from_above", &s, NULL);
    assert_int_equal(id_at(&t, MID, MID), 0); /* the hole */
    assert_true(depth_at(&t, MID, MID) == 1.0);
    int px, py;
    pixel_of(&t, 0.8, 0, 0.35, &px, &py); /* the top of the tube */
    assert_int_equal(id_at(&t, px, py), 1);
    assert_close(depth_at(&t, px, py), window_depth(&t, 0.8, 0, 0.35), 1e-4, "tube top depth");
    pixel_of(&t, 0, -0.8, 0.35, &px, &py);
    assert_int_equal(id_at(&t, px, py), 1);
    /* mirror symmetric in x and y */
    size_t asymmetric = 0;
    for (int y = 0; y < N; y++)
        for (int x = 0; x < N; x++)
            asymmetric += id_at(&t, x, y) != id_at(&t, N - 1 - x, y) ||
                          id_at(&t, x, y) != id_at(&t, x, N - 1 - y);
    assert_true(asymmetric <= 8);
    shot_free(&t);
    adv_scene_deinit(&s);
}

/* Edge on, the axis ray crosses both tubes: with the near half cut away it must still find
 * the far tube's inner wall, which only the second interval holds. */
static void test_torus_second_interval(void** state)
{
    (void)state;
    adv_scene s;
    parse(
        "{\"camera\": {\"eye\": [5, 0, 0], \"center\": [0, 0, 0], \"up\": [0, 0, 1], \"fovy\": 40, "
        "\"near\": 1, \"far\": 10}, \"primitives\": [{\"name\": \"ring\", \"shape\": \"torus\", "
        "\"major\": 0.8, \"minor\": 0.35}, {\"name\": \"cut\", \"shape\": \"box\", "
        "\"transform\": [{\"translate\": [1.5, 0, 0]}, {\"scale\": [1.5, 1.5, 1.5]}]}]}",
        &s);
    shot t = cast("torus_whole", &s, "ring");
    assert_int_equal(id_at(&t, MID, MID), 1);
    assert_close(depth_at(&t, MID, MID), window_depth(&t, 1.15, 0, 0), 1e-6, "near tube");
    shot_free(&t);
    t = cast("torus_cut", &s, "ring - cut");
    assert_int_equal(id_at(&t, MID, MID), 1);
    assert_close(depth_at(&t, MID, MID), window_depth(&t, -0.45, 0, 0), 1e-6,
                 "far tube's inner wall");
    /* above the axis at z = 0.2 the ray meets the far tube too (z = 0.23 there) */
    int px, py;
    pixel_of(&t, 0, 0, 0.2, &px, &py);
    assert_int_equal(id_at(&t, px, py), 1);
    shot_free(&t);
    adv_scene_deinit(&s);
}

/* Two unit spheres 1 apart, seen along z orthographically: the lens covers two overlapping
 * discs, 2 acos(1/2) - sqrt(3)/2; each half shows the other sphere's surface. */
static void test_lens(void** state)
{
    (void)state;
    adv_scene s;
    parse("{\"primitives\": [{\"name\": \"a\", \"shape\": \"sphere\", \"transform\": "
          "[{\"translate\": [-0.5, 0, 0]}]},"
          " {\"name\": \"b\", \"shape\": \"sphere\", \"transform\": [{\"translate\": [0.5, 0, "
          "0]}]}]}",
          &s);
    adv_scene_camera cam = ortho_camera(0, 0, 5, 0, 1, 0, 3);
    shot t = cast_camera("lens", &s, "a & b", &cam, N, N);
    size_t n1 = count_id(&t, 1), n2 = count_id(&t, 2);
    assert_area(n1 + n2, (2 * acos(0.5) - sqrt(3.0) / 2) / ortho_pixel_area(&t), 0.01, "lens");
    for (int y = 0; y < N; y++)
        for (int x = 0; x < N; x++) {
            long id = id_at(&t, x, y);
            if (id != 0 && x != MID)
                assert_int_equal(id, x < MID ? 2 : 1);
        }
    assert_true(labs((long)n1 - (long)n2) <= N);
    assert_close(depth_at(&t, MID, MID), window_depth(&t, 0, 0, sqrt(0.75)), 1e-6, "lens front");
    /* the union is the two discs: pi + pi - lens */
    shot u = cast_camera("lens_union", &s, "a | b", &cam, N, N);
    assert_area(count_id(&u, 1) + count_id(&u, 2),
                (2 * M_PI - (2 * acos(0.5) - sqrt(3.0) / 2)) / ortho_pixel_area(&u), 0.01,
                "union of discs");
    shot_free(&u);
    shot_free(&t);
    adv_scene_deinit(&s);
}

/* ---- near plane and eye ------------------------------------------------------------------ */

/* The eye in a hollow: every ray starts inside the subtracted ball and sees its wall in front
 * (distance 1 from the eye), not the wall behind it. */
static void test_eye_inside_subtracted_sphere(void** state)
{
    (void)state;
    adv_scene s;
    parse("{\"camera\": {\"eye\": [0, 0, 0], \"center\": [0, 0, -1], \"up\": [0, 1, 0], \"fovy\": "
          "60, "
          "\"near\": 0.1, \"far\": 10}, \"primitives\": [{\"name\": \"box\", \"shape\": \"box\", "
          "\"transform\": [{\"scale\": [2, 2, 2]}]}, {\"name\": \"ball\", \"shape\": \"sphere\"}]}",
          &s);
    shot t = cast("eye_in_hollow", &s, "box - ball");
    assert_int_equal(count_id(&t, 2), (size_t)N * N);
    assert_close(depth_at(&t, MID, MID), window_depth(&t, 0, 0, -1), 1e-6, "centre wall");
    double o[3], d[3];
    assert_true(csg_raycast_pixel_ray(t.view, t.proj, N, N, 0, 0, o, d));
    double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    assert_close(depth_at(&t, 0, 0), window_depth(&t, d[0] / len, d[1] / len, d[2] / len), 1e-6,
                 "corner wall");
    shot_free(&t);
    adv_scene_deinit(&s);
}

/* A slab across the whole view, cut by the near plane, in front of a ball: the slab is not
 * shown before its exit, so the picture is exactly the ball's; with a nearer near plane the
 * slab is whole and covers everything. */
static void test_near_plane_cuts_box(void** state)
{
    (void)state;
    const char* json =
        "{\"camera\": {\"eye\": [0, 0, 5], \"center\": [0, 0, 0], \"up\": [0, 1, 0], "
        "\"fovy\": 40, \"near\": %s, \"far\": 10}, \"primitives\": [{\"name\": \"slab\", "
        "\"shape\": \"box\", \"transform\": [{\"translate\": [0, 0, 4]}, {\"scale\": [3, 3, "
        "0.5]}]}, "
        "{\"name\": \"ball\", \"shape\": \"sphere\"}], \"csg\": \"slab | ball\"}";
    char buf[1024];
    snprintf(buf, sizeof buf, json, "1");
    adv_scene s;
    parse(buf, &s);
    shot t = cast("near_cuts_slab", &s, NULL);
    shot ball = cast("near_cuts_ball_only", &s, "ball");
    assert_int_equal(id_at(&t, MID, MID), 2);
    assert_close(depth_at(&t, MID, MID), window_depth(&t, 0, 0, 1), 1e-6,
                 "ball behind the cut slab");
    assert_int_equal(id_at(&t, 0, 0), 0);
    adv_test_assert_images_close("near_cuts_slab", &t.ids, &ball.ids, 0);
    shot_free(&ball);
    shot_free(&t);
    adv_scene_deinit(&s);

    snprintf(buf, sizeof buf, json, "0.4");
    parse(buf, &s);
    t = cast("near_before_slab", &s, NULL);
    assert_int_equal(count_id(&t, 1), (size_t)N * N);
    assert_close(depth_at(&t, MID, MID), window_depth(&t, 0, 0, 4.5), 1e-6, "whole slab");
    shot_free(&t);
    adv_scene_deinit(&s);
}

/* ---- defaults ---------------------------------------------------------------------------- */

/* No expression anywhere: the union of all primitives; NULL matrices: the scene camera's. */
static void test_defaults(void** state)
{
    (void)state;
    adv_scene s;
    parse("{" CAMERA_Z5 "\"primitives\": [{\"name\": \"a\", \"shape\": \"sphere\", \"transform\": "
          "[{\"translate\": [-1.2, 0, 0]}, {\"scale\": [0.5, 0.5, 0.5]}]}, {\"name\": \"b\", "
          "\"shape\": \"box\", "
          "\"transform\": [{\"translate\": [1.2, 0, 0]}, {\"scale\": [0.5, 0.5, 0.5]}]}]}",
          &s);
    adv_image ids, depth;
    csg_raycast_desc d = { N, N, NULL, NULL };
    assert_int_equal(csg_raycast(&s, NULL, &d, &ids, &depth), ADV_OK);
    save_ids("defaults", &ids);
    shot u = cast("defaults_union", &s, "a | b");
    assert_true(count_id(&u, 1) > 100 && count_id(&u, 2) > 100);
    adv_test_assert_images_close("defaults_ids", &ids, &u.ids, 0);
    adv_test_assert_images_close("defaults_depth", &depth, &u.depth, 0);
    shot only = cast("defaults_b", &s, "b");
    assert_int_equal(count_id(&only, 1), 0);
    assert_int_equal(count_id(&only, 2), count_id(&u, 2));
    shot_free(&only);
    shot_free(&u);
    adv_image_deinit(&ids);
    adv_image_deinit(&depth);
    adv_scene_deinit(&s);
}

/* ---- errors ------------------------------------------------------------------------------ */

static void test_errors(void** state)
{
    (void)state;
    setup_log();
    adv_scene s;
    parse_in("{\"primitives\": [{\"name\": \"ball\", \"shape\": \"sphere\"}, {\"name\": \"part\", "
             "\"mesh\": \"cube.obj\"}]}",
             adv_test_data("mesh"), &s);
    csg_raycast_desc d = { 16, 16, NULL, NULL };
    adv_image ids, depth;
    assert_int_equal(csg_raycast(&s, "ball &", &d, &ids, &depth), ADV_ERR_FORMAT);
    assert_null(ids.pixels);
    assert_null(depth.pixels);
    assert_int_equal(adv_test_log_error_count(), 1);

    adv_test_log_clear();
    assert_int_equal(csg_raycast(&s, "ball - part", &d, &ids, &depth), ADV_ERR_UNSUPPORTED);
    assert_true(adv_test_log_contains("'part' is a mesh"));
    assert_int_equal(adv_test_log_error_count(), 1);
    assert_null(ids.pixels);
    adv_test_log_clear();
    assert_int_equal(csg_raycast(&s, NULL, &d, &ids, NULL), ADV_ERR_UNSUPPORTED);
    /* a mesh the expression does not use is no obstacle */
    assert_int_equal(csg_raycast(&s, "ball", &d, &ids, NULL), ADV_OK);
    adv_image_deinit(&ids);
    adv_scene_deinit(&s);
    adv_test_log_clear();
}

/* ---- compare and pictures ---------------------------------------------------------------- */

static shot sphere_shot(const char* name, adv_scene* s)
{
    parse("{" CAMERA_Z5
          "\"primitives\": [{\"name\": \"x\", \"shape\": \"box\", \"transform\": [{\"translate\": "
          "[0, 0, -3]}, {\"scale\": [2, 2, 0.2]}]}, {\"name\": \"ball\", \"shape\": \"sphere\"}]}",
          s);
    return cast(name, s, NULL);
}

/* A copy of the ids image shifted right by dx pixels (the left columns repeat). */
static void shifted_copy(const adv_image* src, int dx, adv_image* dst)
{
    assert_int_equal(adv_image_init(dst, src->width, src->height, 1, ADV_PIXEL_F32, NULL), ADV_OK);
    for (uint32_t y = 0; y < src->height; y++)
        for (uint32_t x = 0; x < src->width; x++) {
            long sx = (long)x - dx < 0 ? 0 : (long)x - dx;
            adv_image_row_f32(dst, y)[x] = adv_image_row_f32(src, y)[sx];
        }
}

static void test_compare(void** state)
{
    (void)state;
    adv_scene s;
    shot t = sphere_shot("compare", &s);
    csg_raycast_score sc;
    csg_raycast_compare(&t.ids, &t.depth, &t.ids, &t.depth, 0, 0, &sc);
    assert_int_equal(sc.considered, (size_t)N * N);
    assert_true(sc.id_fraction == 1.0 && sc.depth_fraction == 1.0);
    assert_int_equal(sc.mismatch_count, 0);

    /* the margin leaves out pixels near the reference's id boundaries */
    csg_raycast_compare(&t.ids, &t.depth, &t.ids, &t.depth, 2, 0, &sc);
    assert_true(sc.considered < (size_t)N * N && sc.considered > (size_t)N * N / 2);
    assert_true(sc.id_fraction == 1.0);

    /* shifted by one pixel: wrong at the silhouette with margin 0, right with margin 1 */
    adv_image moved;
    shifted_copy(&t.ids, 1, &moved);
    csg_raycast_compare(&t.ids, NULL, &moved, NULL, 0, 0, &sc);
    assert_true(sc.id_fraction < 1.0);
    assert_true(sc.mismatch_count > 0);
    const csg_raycast_mismatch* m = &sc.mismatches[0];
    assert_int_equal(m->ref_id, csg_raycast_id_at(&t.ids, m->x, m->y));
    assert_int_equal(m->id, csg_raycast_id_at(&moved, m->x, m->y));
    assert_true(m->id != m->ref_id);
    csg_raycast_compare(&t.ids, NULL, &moved, NULL, 1, 0, &sc);
    assert_true(sc.id_fraction == 1.0 && sc.depth_fraction == 1.0);
    adv_image_deinit(&moved);

    /* shifted by 4: worse than by 1 even with margin 1 */
    shifted_copy(&t.ids, 4, &moved);
    csg_raycast_compare(&t.ids, NULL, &moved, NULL, 1, 0, &sc);
    assert_true(sc.id_fraction < 1.0);
    adv_image_deinit(&moved);

    /* one depth off: the id matches, the depth does not, and the pixel is reported */
    adv_image z;
    assert_int_equal(adv_image_convert(&z, &t.depth, 1, ADV_PIXEL_F32), ADV_OK);
    adv_image_row_f32(&z, MID)[MID] += 0.01f;
    csg_raycast_compare(&t.ids, &t.depth, &t.ids, &z, 1, 1e-4f, &sc);
    assert_true(sc.id_fraction == 1.0);
    assert_int_equal(sc.depth_match, sc.id_match - 1);
    assert_true(sc.depth_fraction < 1.0);
    assert_int_equal(sc.mismatch_count, 1);
    assert_int_equal(sc.mismatches[0].x, MID);
    assert_int_equal(sc.mismatches[0].y, MID);
    csg_raycast_compare(&t.ids, &t.depth, &t.ids, &z, 1, 0.02f, &sc);
    assert_true(sc.depth_fraction == 1.0);
    adv_image_deinit(&z);
    shot_free(&t);
    adv_scene_deinit(&s);
}

static void test_ids_png(void** state)
{
    (void)state;
    adv_scene s;
    shot t = sphere_shot("ids_png", &s);
    const char* path = adv_test_out_path("csg_raycast/ids_png_roundtrip.png");
    assert_int_equal(csg_raycast_write_ids_png(path, &t.ids), ADV_OK);
    adv_image back;
    assert_int_equal(adv_png_read(&back, path, NULL), ADV_OK);
    assert_int_equal(back.channels, 3);
    int bx, by; /* a pixel of the backdrop box beside the ball */
    pixel_of(&t, 1.8, 1.8, -2.8, &bx, &by);
    assert_int_equal(csg_raycast_id_at(&t.ids, (uint32_t)bx, (uint32_t)by), 1);
    assert_int_equal(csg_raycast_id_at(&t.ids, MID, MID), 2);
    const uint8_t* ball = adv_image_row_u8(&back, MID) + 3 * MID;
    const uint8_t* box = adv_image_row_u8(&back, (uint32_t)by) + 3 * bx;
    const uint8_t* none = adv_image_row_u8(&back, 0);
    assert_true(none[0] == 0 && none[1] == 0 && none[2] == 0);
    assert_true(ball[0] + ball[1] + ball[2] > 150 && box[0] + box[1] + box[2] > 150);
    assert_true(memcmp(ball, box, 3) != 0);
    adv_image_deinit(&back);
    shot_free(&t);
    adv_scene_deinit(&s);
}

/* ---- against point classification ---------------------------------------------------------- */

/* Whether the world point p is inside primitive sp's exact shape (implicit form), inv being
 * the inverse of its transform. */
static bool inside_primitive(const adv_scene_primitive* sp, mat4 inv, const double p[3])
{
    double q[3];
    for (int r = 0; r < 3; r++)
        q[r] = inv[0][r] * p[0] + inv[1][r] * p[1] + inv[2][r] * p[2] + inv[3][r];
    double xy = q[0] * q[0] + q[1] * q[1], R = sp->major, rr = sp->minor;
    switch (sp->shape) {
    case ADV_SCENE_BOX: return fabs(q[0]) <= 1 && fabs(q[1]) <= 1 && fabs(q[2]) <= 1;
    case ADV_SCENE_SPHERE: return xy + q[2] * q[2] <= 1;
    case ADV_SCENE_CYLINDER: return xy <= 1 && fabs(q[2]) <= 0.5;
    case ADV_SCENE_CONE: return fabs(q[2]) <= 0.5 && xy <= (0.5 - q[2]) * (0.5 - q[2]);
    case ADV_SCENE_TORUS: {
        double k = xy + q[2] * q[2] + R * R - rr * rr;
        return k * k <= 4 * R * R * xy;
    }
    default: return false;
    }
}

/* 40 primitives of every shape scattered around the eye (the near plane cuts some), in a
 * tree using all three operators on groups of them. */
static char* scatter_scene_json(void)
{
    static const char* const shapes[] = { "box", "sphere", "cylinder", "cone", "torus" };
    size_t cap = 1 << 15, len = 0;
    char* json = malloc(cap);
    assert_non_null(json);
    len += (size_t)snprintf(json + len, cap - len,
                            "{\"camera\": {\"eye\": [0.3, 0.2, 0.8], \"center\": [0, 0, -1], "
                            "\"up\": [0, 1, 0], \"fovy\": 70, \"near\": 0.3, \"far\": 12}, "
                            "\"primitives\": [");
    uint32_t seed = 777;
    for (int i = 0; i < 40; i++) {
        double v[7];
        for (int k = 0; k < 7; k++) {
            seed = seed * 1664525u + 1013904223u;
            v[k] = (seed >> 8) / 16777216.0;
        }
        len += (size_t)snprintf(json + len, cap - len,
                                "%s{\"name\": \"p%d\", \"shape\": \"%s\", %s"
                                "\"transform\": [{\"translate\": [%.3f, %.3f, %.3f]}, {\"rotate\": "
                                "[%.1f, 1, %.3f, 0.3]}, "
                                "{\"scale\": [%.3f, %.3f, 0.7]}]}",
                                i ? ", " : "", i, shapes[i % 5],
                                i % 5 == 4 ? "\"major\": 0.8, \"minor\": 0.3, " : "",
                                (v[0] - 0.5) * 6, (v[1] - 0.5) * 5, (v[2] - 0.7) * 6, v[3] * 360,
                                v[4], 0.4 + v[5], 0.4 + v[6]);
    }
    /* (p0 | .. | p23) - (p24 | .. | p31) | (p32 | .. | p35) & (p36 | .. | p39) */
    static const int groups[][2] = { { 0, 24 }, { 24, 32 }, { 32, 36 }, { 36, 40 } };
    static const char* const ops[] = { "", " - ", " | ", " & " };
    len += (size_t)snprintf(json + len, cap - len, "], \"csg\": \"");
    for (int g = 0; g < 4; g++) {
        len += (size_t)snprintf(json + len, cap - len, "%s(", ops[g]);
        for (int i = groups[g][0]; i < groups[g][1]; i++)
            len +=
                (size_t)snprintf(json + len, cap - len, "%sp%d", i > groups[g][0] ? " | " : "", i);
        len += (size_t)snprintf(json + len, cap - len, ")");
    }
    len += (size_t)snprintf(json + len, cap - len, "\"}");
    assert_true(len < cap);
    return json;
}

/* Along sampled pixels' rays, march from the near plane classifying points with
 * adv_csg_classify and the shapes' implicit forms: the first inside sample must bracket the
 * cast depth, and the primitive whose membership changed there must be the cast id. Rays
 * whose marching is ambiguous (two memberships change in one step) are skipped. A gap or a
 * sliver thinner than a step (two such rays here, checked by hand) escapes the marcher, so
 * 2% disagreements are allowed; breaking the difference, the near-plane rule or the ids of
 * the ends makes a quarter of the rays or more disagree. */
static void test_agrees_with_point_classification(void** state)
{
    (void)state;
    char* json = scatter_scene_json();
    adv_scene s;
    parse(json, &s);
    free(json);
    adv_csg_tree tree;
    assert_int_equal(adv_csg_parse(&tree, s.csg, adv_scene_names(&s), s.primitive_count, "t", NULL),
                     ADV_OK);
    const int w = 128, h = 96, steps = 6000;
    shot t = cast_camera("scatter", &s, NULL, NULL, w, h);
    bool in[40], was[40];
    mat4 inv[40];
    for (size_t i = 0; i < 40; i++) {
        mat4 m;
        memcpy(m, s.primitives[i].transform, sizeof m);
        glm_mat4_inv(m, inv[i]);
    }
    size_t checked = 0, hits = 0, disagree = 0, cut = 0;
    for (int y = 2; y < h; y += 6)
        for (int x = 3; x < w; x += 6) {
            double o[3], d[3];
            assert_true(csg_raycast_pixel_ray(t.view, t.proj, w, h, x, y, o, d));
            long id = 0;
            int k_hit = 0;
            bool ambiguous = false, was_inside = false;
            for (int k = 0; k <= steps && !id && !ambiguous; k++) {
                double tk = (double)k / steps,
                       p[3] = { o[0] + tk * d[0], o[1] + tk * d[1], o[2] + tk * d[2] };
                int changed = 0;
                long last = 0;
                for (size_t i = 0; i < 40; i++) {
                    in[i] = inside_primitive(&s.primitives[i], inv[i], p);
                    cut += k == 0 && in[i];
                    if (k > 0 && in[i] != was[i])
                        changed++, last = (long)i + 1;
                }
                memcpy(was, in, sizeof was);
                bool inside = adv_csg_classify(&tree, in), entered = k > 0 && inside && !was_inside;
                was_inside = inside; /* inside at the near plane itself is not shown */
                if (!entered)
                    continue;
                ambiguous = changed != 1;
                id = last;
                k_hit = k;
            }
            if (ambiguous)
                continue;
            checked++;
            hits += id != 0;
            bool ok = id_at(&t, x, y) == id;
            if (ok && id) {
                double t0 = (double)(k_hit - 1) / steps, t1 = (double)k_hit / steps;
                double z0 = window_depth(&t, o[0] + t0 * d[0], o[1] + t0 * d[1], o[2] + t0 * d[2]);
                double z1 = window_depth(&t, o[0] + t1 * d[0], o[1] + t1 * d[1], o[2] + t1 * d[2]);
                double z = depth_at(&t, x, y);
                ok = z >= z0 - 1e-6 && z <= z1 + 1e-6;
            }
            if (!ok)
                fprintf(stderr, "pixel %d,%d: cast id %ld depth %.6f, marched id %ld at step %d\n",
                        x, y, id_at(&t, x, y), depth_at(&t, x, y), id, k_hit);
            disagree += !ok;
        }
    fprintf(stderr,
            "point classification: %zu rays checked, %zu hits, %zu start inside a primitive, %zu "
            "disagree\n",
            checked, hits, cut, disagree);
    assert_true(checked > 250 && hits > checked / 4 && cut > checked / 10);
    assert_true(disagree <= checked / 50);
    adv_csg_tree_deinit(&tree);
    shot_free(&t);
    adv_scene_deinit(&s);
}

/* ---- speed ------------------------------------------------------------------------------- */

/* 300 primitives of every shape, rotated, in 100 groups "a & b - c" on a 10 x 10 grid: a and b
 * overlap, c (smaller) bites into them. */
static char* grid_scene_json(void)
{
    static const char* const shapes[] = { "box", "sphere", "cylinder", "cone", "torus" };
    size_t cap = 1 << 17, len = 0;
    char* json = malloc(cap);
    assert_non_null(json);
    len += (size_t)snprintf(json + len, cap - len,
                            "{\"camera\": {\"eye\": [0, 0, 30], \"center\": [0, 0, 0], "
                            "\"up\": [0, 1, 0], \"fovy\": 40, \"near\": 20, \"far\": 40}, "
                            "\"primitives\": [");
    uint32_t seed = 12345;
    for (int i = 0; i < 300; i++) {
        seed = seed * 1664525u + 1013904223u;
        int g = i / 3, k = i % 3;
        double gx = 1.8 * (g % 10 - 4.5) + (k == 1 ? 0.3 : 0),
               gy = 1.8 * (g / 10 - 4.5) + (k == 2 ? 0.35 : 0);
        double angle = (seed >> 8) % 360, s = k == 2 ? 0.35 : 0.6;
        len += (size_t)snprintf(json + len, cap - len,
                                "%s{\"name\": \"p%d\", \"shape\": \"%s\", \"transform\": "
                                "[{\"translate\": [%g, %g, 0]}, "
                                "{\"rotate\": [%g, 1, 1, 0]}, {\"scale\": [%g, %g, %g]}]}",
                                i ? ", " : "", i, shapes[i % 5], gx, gy, angle, s, s, s);
    }
    len += (size_t)snprintf(json + len, cap - len, "], \"csg\": \"");
    for (int g = 0; g < 100; g++)
        len += (size_t)snprintf(json + len, cap - len, "%s(p%d & p%d - p%d)", g ? " | " : "", 3 * g,
                                3 * g + 1, 3 * g + 2);
    len += (size_t)snprintf(json + len, cap - len, "\"}");
    assert_true(len < cap);
    return json;
}

static void test_speed_300(void** state)
{
    (void)state;
    char* json = grid_scene_json();
    adv_scene s;
    parse(json, &s);
    free(json);
    assert_int_equal(s.primitive_count, 300);
    double t0 = adv_time_seconds();
    shot t = cast_camera("speed_300", &s, NULL, NULL, 256, 256);
    double secs = adv_time_seconds() - t0;
    fprintf(stderr, "csg_raycast: 256x256, 300 primitives: %.3f s\n", secs);
    bool seen[301] = { false };
    size_t distinct = 0;
    for (int y = 0; y < 256; y++)
        for (int x = 0; x < 256; x++) {
            long id = id_at(&t, x, y);
            assert_true(id >= 0 && id <= 300);
            distinct += !seen[id];
            seen[id] = true;
        }
    assert_true(distinct > 100);
    assert_true(secs < (SANITIZED ? 10.0 : 2.0));
    shot_free(&t);
    adv_scene_deinit(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sphere_head_on),
        cmocka_unit_test(test_ortho_areas),
        cmocka_unit_test(test_cone_apex_and_cap_depth),
        cmocka_unit_test(test_cube_minus_sphere),
        cmocka_unit_test(test_torus_from_above),
        cmocka_unit_test(test_torus_second_interval),
        cmocka_unit_test(test_lens),
        cmocka_unit_test(test_eye_inside_subtracted_sphere),
        cmocka_unit_test(test_near_plane_cuts_box),
        cmocka_unit_test(test_defaults),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_compare),
        cmocka_unit_test(test_ids_png),
        cmocka_unit_test(test_agrees_with_point_classification),
        cmocka_unit_test(test_speed_300),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
