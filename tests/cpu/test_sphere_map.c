/* cpu.sphere_map: the sphere-map and cube-map mappings of advgl/sphere_map.h against numbers
 * worked out by hand from the specifications, their round trips, the face cameras, and a
 * sphere map built from six faces against the environment it was made of.
 *
 * The references here share no code with src/image/sphere_map.c: the reflection law is
 * written as u - 2 (n.u) n, the cube faces as literal numbers read off table 3.21 of the
 * OpenGL 3.3 specification, and the view rotation as angles. */
#include "advgl_test.h"

#include <advgl/sphere_map.h>

#include "cube_reference.h"

#include <math.h>
#include <string.h>

/* ---- sphere-map coordinates --------------------------------------------------------------- */

/* Directions worked out by hand: m = 2 sqrt(x^2 + y^2 + (z + 1)^2), s = x/m + 1/2. */
static void test_coord_known_directions(void** st)
{
    (void)st;
    const double k = 1.0 / (2.0 * sqrt(2.0)); /* m = 2 sqrt 2 for the directions of z = 0 */
    const struct {
        double r[3], s, t;
    } cases[] = {
        { { 0, 0, 1 }, 0.5, 0.5 },     /* straight back at the viewer: the centre */
        { { 0, 0, 7 }, 0.5, 0.5 },     /* any length */
        { { 1, 0, 0 }, 0.5 + k, 0.5 }, /* the plane z = 0: radius 1/sqrt 2 of the disc */
        { { 0, -2, 0 }, 0.5, 0.5 - k },
        { { -1, 0, 0 }, 0.5 - k, 0.5 },
        { { 3, 0, 4 }, 0.5 + 0.6 / (2.0 * sqrt(3.6)), 0.5 }, /* (0.6, 0, 0.8): m = 2 sqrt 3.6 */
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        double got[2];
        assert_true(adv_sphere_map_coord(got, cases[i].r));
        assert_float_equal(got[0], cases[i].s, 1e-15);
        assert_float_equal(got[1], cases[i].t, 1e-15);
    }
    /* -z: the whole rim; (1, 1/2) by the header's convention. */
    double rim[2];
    assert_false(adv_sphere_map_coord(rim, (const double[3]){ 0, 0, -3 }));
    assert_float_equal(rim[0], 1.0, 0);
    assert_float_equal(rim[1], 0.5, 0);
}

/* Unit vector of v. */
static void normalize3(double v[3])
{
    double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    v[0] /= n, v[1] /= n, v[2] /= n;
}

/* adv_sphere_map_direction is the view ray reflected in the mirrored ball's normal, and the
 * inverse of adv_sphere_map_coord, over the disc up to radius 0.9999. */
static void test_direction_is_the_reflection_and_roundtrips(void** st)
{
    (void)st;
    int checked = 0;
    for (int j = 0; j < 201; j++) {
        for (int i = 0; i < 201; i++) {
            double x = -1.0 + 2.0 * i / 200.0, y = -1.0 + 2.0 * j / 200.0;
            double rr = x * x + y * y;
            double s = 0.5 * x + 0.5, t = 0.5 * y + 0.5;
            double r[3];
            bool inside = adv_sphere_map_direction(r, s, t);
            if (rr > 1.0 + 1e-12) {
                assert_false(inside);
                assert_true(r[0] == 0.0 && r[1] == 0.0 && r[2] == -1.0);
                continue;
            }
            if (rr > 0.9999 * 0.9999)
                continue;
            assert_true(inside);
            /* The ball's normal and the reflection law, u - 2 (n.u) n with u = (0, 0, -1). */
            double n[3] = { x, y, sqrt(1.0 - rr) };
            double u[3] = { 0, 0, -1 };
            double nu = n[0] * u[0] + n[1] * u[1] + n[2] * u[2];
            for (int k = 0; k < 3; k++)
                assert_float_equal(r[k], u[k] - 2.0 * nu * n[k], 1e-14);
            double back[2];
            assert_true(adv_sphere_map_coord(back, r));
            assert_float_equal(back[0], s, 1e-12);
            assert_float_equal(back[1], t, 1e-12);
            checked++;
        }
    }
    assert_true(checked > 31000); /* pi / 4 of the 201 x 201 grid */
    /* And from directions: every direction 1e-3 radians or more from -z comes back. */
    for (int i = 0; i < 2000; i++) {
        double z = 1.0 - 2.0 * (i + 0.5) / 2000.0, phi = i * 2.39996322972865332;
        double r[3] = { sqrt(1.0 - z * z) * cos(phi), sqrt(1.0 - z * z) * sin(phi), z };
        if (acos(-z) < 1e-3)
            continue;
        double c[2], back[3];
        assert_true(adv_sphere_map_coord(c, r));
        assert_true(adv_sphere_map_direction(back, c[0], c[1]));
        for (int k = 0; k < 3; k++)
            assert_float_equal(back[k], r[k], 1e-9);
    }
}

/* ---- cube faces ---------------------------------------------------------------------------- */

/* One direction per face, its face and st worked out from table 3.21 by hand. */
static const struct {
    double r[3];
    adv_cube_face face;
    double s, t;
} face_cases[] = {
    /* +x: sc = -rz, tc = -ry, ma = rx */
    { { 2, -1, 0.5 }, ADV_CUBE_POSITIVE_X, (-0.25 + 1) / 2, (0.5 + 1) / 2 },
    /* -x: sc = +rz, tc = -ry */
    { { -2, -1, 0.5 }, ADV_CUBE_NEGATIVE_X, (0.25 + 1) / 2, (0.5 + 1) / 2 },
    /* +y: sc = +rx, tc = +rz */
    { { 0.5, 2, -1 }, ADV_CUBE_POSITIVE_Y, (0.25 + 1) / 2, (-0.5 + 1) / 2 },
    /* -y: sc = +rx, tc = -rz */
    { { 0.5, -2, -1 }, ADV_CUBE_NEGATIVE_Y, (0.25 + 1) / 2, (0.5 + 1) / 2 },
    /* +z: sc = +rx, tc = -ry */
    { { 0.5, -1, 2 }, ADV_CUBE_POSITIVE_Z, (0.25 + 1) / 2, (0.5 + 1) / 2 },
    /* -z: sc = -rx, tc = -ry */
    { { 0.5, -1, -2 }, ADV_CUBE_NEGATIVE_Z, (-0.25 + 1) / 2, (0.5 + 1) / 2 },
};

static void test_cube_face_table(void** st)
{
    (void)st;
    for (size_t i = 0; i < sizeof face_cases / sizeof face_cases[0]; i++) {
        double c[2];
        assert_int_equal(adv_cube_face_coord(c, face_cases[i].r), face_cases[i].face);
        assert_float_equal(c[0], face_cases[i].s, 1e-15);
        assert_float_equal(c[1], face_cases[i].t, 1e-15);
        /* The inverse is the point of the unit cube in that direction. */
        double p[3];
        adv_cube_face_direction(p, face_cases[i].face, c[0], c[1]);
        for (int k = 0; k < 3; k++)
            assert_float_equal(p[k], face_cases[i].r[k] / 2.0, 1e-15);
    }
    assert_string_equal(adv_cube_face_name(ADV_CUBE_NEGATIVE_Y), "-y");
    /* Ties go to x, then y. */
    double c[2];
    assert_int_equal(adv_cube_face_coord(c, (const double[3]){ 1, 1, 1 }), ADV_CUBE_POSITIVE_X);
    assert_int_equal(adv_cube_face_coord(c, (const double[3]){ 0, -1, 1 }), ADV_CUBE_NEGATIVE_Y);
}

/* (x, y) in normalised device coordinates and w of point p through proj * view. */
static void project(const float view[16], const float proj[16], const double p[3], double ndc[3])
{
    double e[4], c[4];
    for (int k = 0; k < 4; k++)
        e[k] = view[k] * p[0] + view[4 + k] * p[1] + view[8 + k] * p[2] + view[12 + k];
    for (int k = 0; k < 4; k++)
        c[k] = proj[k] * e[0] + proj[4 + k] * e[1] + proj[8 + k] * e[2] + proj[12 + k] * e[3];
    ndc[0] = c[0] / c[3], ndc[1] = c[1] / c[3], ndc[2] = c[3];
}

/* A camera rendering face f sees the point eye + r at window (s, t) of the hand-worked
 * table, for each face; the rotation is proper (no mirror) and the frustum is 90 degrees. */
static void test_face_cameras(void** st)
{
    (void)st;
    const float eye[3] = { 1.5f, -2.0f, 0.25f };
    float proj[16];
    adv_cube_face_projection(proj, 0.1f, 50.0f);
    for (size_t i = 0; i < sizeof face_cases / sizeof face_cases[0]; i++) {
        float view[16];
        adv_cube_face_view(view, face_cases[i].face, eye);
        double p[3], ndc[3];
        for (int k = 0; k < 3; k++)
            p[k] = eye[k] + face_cases[i].r[k];
        project(view, proj, p, ndc);
        assert_true(ndc[2] > 0.0); /* in front of the camera */
        assert_float_equal(0.5 * ndc[0] + 0.5, face_cases[i].s, 1e-6);
        assert_float_equal(0.5 * ndc[1] + 0.5, face_cases[i].t, 1e-6);
        /* The eye is the origin of eye space. */
        double o[3] = { eye[0], eye[1], eye[2] };
        for (int k = 0; k < 3; k++)
            assert_float_equal(
                view[k] * o[0] + view[4 + k] * o[1] + view[8 + k] * o[2] + view[12 + k], 0.0, 1e-6);
        /* det of the rotation = +1 */
        const float* m = view;
        double det = m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) +
                     m[8] * (m[1] * m[6] - m[5] * m[2]);
        assert_float_equal(det, 1.0, 1e-6);
    }
    /* The frustum's corner rays are the cube's corners: 45 degrees each way. */
    float view[16];
    adv_cube_face_view(view, ADV_CUBE_POSITIVE_Z, eye);
    double ndc[3], corner[3] = { eye[0] + 1.0, eye[1] + 1.0, eye[2] + 1.0 };
    project(view, proj, corner, ndc);
    assert_float_equal(fabs(ndc[0]), 1.0, 1e-6);
    assert_float_equal(fabs(ndc[1]), 1.0, 1e-6);
}

static void test_eye_to_world_is_the_transpose(void** st)
{
    (void)st;
    float view[16] = { 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 5, 6, 7, 1 }, out[16];
    adv_sphere_map_eye_to_world(out, view);
    const float expect[16] = { 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 1 };
    assert_memory_equal(out, expect, sizeof expect);
}

/* ---- a sphere map from six faces ---------------------------------------------------------- */

/* The environment: a smooth colour per world direction. */
static void environment(const double d[3], double c[4])
{
    double v[3] = { d[0], d[1], d[2] };
    normalize3(v);
    c[0] = 0.5 + 0.45 * v[0];
    c[1] = 0.5 + 0.45 * v[1];
    c[2] = 0.5 + 0.45 * v[2];
    c[3] = 1.0;
}

/* A busier environment than the linear one (a linear colour survives any bilinear resampling
 * unchanged): waves of a few cycles around the sphere. */
static void waves(const double d[3], double c[4])
{
    double v[3] = { d[0], d[1], d[2] };
    normalize3(v);
    c[0] = 0.5 + 0.4 * sin(3.0 * v[0] + 2.0 * v[1]);
    c[1] = 0.5 + 0.4 * cos(2.0 * v[1] - 3.0 * v[2]);
    c[2] = 0.5 + 0.4 * sin(2.5 * v[2] + 1.5 * v[0]);
    c[3] = 1.0;
}

/* The six faces of environment env, F32, each texel the colour at its centre's direction. */
static void make_faces_of(adv_image faces[6], uint32_t n, void (*env)(const double d[3], double c[4]))
{
    for (int f = 0; f < 6; f++) {
        assert_int_equal(adv_image_init(&faces[f], n, n, 4, ADV_PIXEL_F32, NULL), ADV_OK);
        for (uint32_t y = 0; y < n; y++)
            for (uint32_t x = 0; x < n; x++) {
                double p[3], c[4];
                ref_face_point(p, f, 2.0 * (x + 0.5) / n - 1.0, 2.0 * (y + 0.5) / n - 1.0);
                env(p, c);
                for (uint32_t k = 0; k < 4; k++)
                    adv_image_set(&faces[f], x, y, k, (float)c[k]);
            }
    }
}

static void make_faces(adv_image faces[6], uint32_t n)
{
    make_faces_of(faces, n, environment);
}

/* Largest difference between the sphere map and the environment seen in its mirrored ball:
 * texel (x, y) against environment(world R) at its centre (outside the disc, -z). */
static double max_error(const adv_image* map, double yaw, double pitch)
{
    double worst = 0.0;
    uint32_t n = map->width;
    for (uint32_t y = 0; y < n; y++)
        for (uint32_t x = 0; x < n; x++) {
            double px = 2.0 * (x + 0.5) / n - 1.0, py = 1.0 - 2.0 * (y + 0.5) / n;
            double rr = px * px + py * py, e[3] = { 0, 0, -1 }, w[3], c[4];
            if (rr <= 1.0) {
                double nz = sqrt(1.0 - rr); /* reflect (0,0,-1) in (px, py, nz) */
                e[0] = 2.0 * nz * px, e[1] = 2.0 * nz * py, e[2] = 2.0 * nz * nz - 1.0;
            }
            ref_eye_to_world(w, yaw, pitch, e);
            environment(w, c);
            for (uint32_t k = 0; k < 4; k++)
                worst = fmax(worst, fabs(adv_image_get(map, x, y, k) - c[k]));
        }
    return worst;
}

static void test_sphere_map_from_cube_shows_the_environment(void** st)
{
    (void)st;
    adv_image faces[6], map = { 0 };
    make_faces(faces, 64);
    const double yaw = 0.6, pitch = -0.35;
    float view[16];
    ref_view(view, yaw, pitch);
    assert_int_equal(
        adv_sphere_map_from_cube(&map, faces, &(adv_sphere_map_desc){ .size = 96, .view = view }),
        ADV_OK);
    assert_int_equal(map.width, 96);
    assert_int_equal(map.channels, 4);
    assert_int_equal(map.type, ADV_PIXEL_F32);
    /* Bilinear over 64-texel faces of a smooth environment: within 4e-3 everywhere, rim and
     * outside of the disc included (each texel is sampled at its own centre). The bound is
     * the last half texel at a face's edge, clamped as GL_CLAMP_TO_EDGE does: the
     * environment's slope (0.45 per unit of sc at most) times half a texel (1/64). */
    double err = max_error(&map, yaw, pitch);
    print_message("sphere map vs environment: max error %.2e\n", err);
    assert_true(err < 4e-3);
    adv_image_deinit(&map);

    /* Negative controls: the map made for the inverse rotation, and a cube with +y and -y
     * swapped, are far off. */
    float wrong[16];
    ref_view(wrong, -yaw, -pitch);
    assert_int_equal(
        adv_sphere_map_from_cube(&map, faces, &(adv_sphere_map_desc){ .size = 96, .view = wrong }),
        ADV_OK);
    double err_view = max_error(&map, yaw, pitch);
    adv_image_deinit(&map);
    adv_image swapped[6];
    memcpy(swapped, faces, sizeof swapped);
    swapped[2] = faces[3], swapped[3] = faces[2];
    assert_int_equal(
        adv_sphere_map_from_cube(&map, swapped, &(adv_sphere_map_desc){ .size = 96, .view = view }),
        ADV_OK);
    double err_faces = max_error(&map, yaw, pitch);
    adv_image_deinit(&map);
    print_message("negative controls: inverse rotation %.3f, +y/-y swapped %.3f\n", err_view,
                  err_faces);
    assert_true(err_view > 0.3);
    assert_true(err_faces > 0.3);

    /* Default view: eye space is the cube's; U8 faces give a U8 map, rounded. */
    adv_image u8[6];
    for (int f = 0; f < 6; f++)
        assert_int_equal(adv_image_convert(&u8[f], &faces[f], 4, ADV_PIXEL_U8), ADV_OK);
    assert_int_equal(adv_sphere_map_from_cube(&map, u8, &(adv_sphere_map_desc){ .size = 64 }),
                     ADV_OK);
    assert_int_equal(map.type, ADV_PIXEL_U8);
    err = max_error(&map, 0.0, 0.0);
    print_message("U8, default view: max error %.2e\n", err);
    assert_true(err < 1.0 / 255.0 + 4e-3); /* the faces rounded, then the map */
    adv_image_deinit(&map);
    for (int f = 0; f < 6; f++) {
        adv_image_deinit(&u8[f]);
        adv_image_deinit(&faces[f]);
    }
}

static void test_sphere_map_from_cube_refuses_mismatched_faces(void** st)
{
    (void)st;
    adv_test_log_capture();
    adv_image faces[6], map = { .width = 7 };
    for (int f = 0; f < 6; f++)
        assert_int_equal(adv_image_init(&faces[f], 8, f == 3 ? 4 : 8, 4, ADV_PIXEL_U8, NULL),
                         ADV_OK);
    adv_test_log_clear();
    assert_int_equal(adv_sphere_map_from_cube(&map, faces, NULL), ADV_ERR_INVALID_ARGUMENT);
    assert_null(map.pixels);
    assert_int_equal(map.width, 0);
    assert_true(adv_test_log_contains("faces[3] (-y) is 8x4"));
    adv_image_deinit(&faces[3]);
    assert_int_equal(adv_image_init(&faces[3], 8, 8, 3, ADV_PIXEL_U8, NULL), ADV_OK);
    assert_int_equal(adv_sphere_map_from_cube(&map, faces, NULL), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("3 channel(s)"));
    for (int f = 0; f < 6; f++)
        adv_image_deinit(&faces[f]);
}

/* ---- round trips: cube -> sphere -> cube and sphere -> cube -> sphere ---------------------- */

/* The reference sphere-map radius (0 at the centre, 1 at the rim) of eye direction e: the
 * ball's normal is the half vector of e and +z, its xy length the radius. */
static double disc_radius(const double e[3])
{
    double h[3] = { e[0], e[1], e[2] + 1.0 };
    double l = sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    return l > 0.0 ? sqrt(h[0] * h[0] + h[1] * h[1]) / l : 1.0;
}

/* e = world direction w in eye space of ref_view(yaw, pitch): Rx(pitch) Ry(yaw) w. */
static void ref_world_to_eye(double e[3], double yaw, double pitch, const double w[3])
{
    double cp = cos(pitch), sp = sin(pitch), cy = cos(yaw), sy = sin(yaw);
    double a[3] = { cy * w[0] + sy * w[2], w[1], -sy * w[0] + cy * w[2] };
    e[0] = a[0];
    e[1] = cp * a[1] - sp * a[2];
    e[2] = sp * a[1] + cp * a[2];
}

enum { BANDS = 5 };
static const double band_edge[BANDS] = { 0.5, 0.8, 0.9, 0.96, 1.01 };

static void band_add(double worst[BANDS], double radius, double err)
{
    for (int b = 0; b < BANDS; b++)
        if (radius <= band_edge[b]) {
            worst[b] = fmax(worst[b], err);
            return;
        }
}

static void band_print(const char* what, const double worst[BANDS])
{
    print_message("%s: max error by disc radius <=0.5 %.4f, <=0.8 %.4f, <=0.9 %.4f, "
                  "<=0.96 %.4f, rim %.4f\n",
                  what, worst[0], worst[1], worst[2], worst[3], worst[4]);
}

/* cube (64 per face) -> sphere (256) -> cube (64): each face texel against the environment
 * at its centre, banded by where its direction falls in the sphere map. The Proof's bound:
 * within 2/255 wherever the direction lies at disc radius <= 0.9 (more than 52 degrees from
 * the map's -z); the errors grow towards the rim (printed). Negative control: faces made
 * back for the wrong view. */
static void test_cube_sphere_cube_round_trip(void** st)
{
    (void)st;
    enum { N = 64, MAP = 256 };
    adv_image faces[6], map, back[6];
    make_faces_of(faces, N, waves);
    const double yaw = 0.6, pitch = -0.35;
    float view[16], wrong[16];
    ref_view(view, yaw, pitch);
    ref_view(wrong, -yaw, pitch);
    assert_int_equal(
        adv_sphere_map_from_cube(&map, faces, &(adv_sphere_map_desc){ .size = MAP, .view = view }),
        ADV_OK);
    for (int pass = 0; pass < 2; pass++) {
        const float* v = pass == 0 ? view : wrong;
        assert_int_equal(adv_cube_from_sphere_map(back, &map, &(adv_cube_from_sphere_desc){
                                                                  .size = N, .view = v }),
                         ADV_OK);
        assert_int_equal(back[0].width, N);
        assert_int_equal(back[0].type, ADV_PIXEL_F32);
        double worst[BANDS] = { 0 };
        for (int f = 0; f < 6; f++)
            for (uint32_t y = 0; y < N; y++)
                for (uint32_t x = 0; x < N; x++) {
                    double p[3], c[4], e[3];
                    ref_face_point(p, f, 2.0 * (x + 0.5) / N - 1.0, 2.0 * (y + 0.5) / N - 1.0);
                    normalize3(p);
                    waves(p, c);
                    ref_world_to_eye(e, yaw, pitch, p);
                    double err = 0.0;
                    for (uint32_t k = 0; k < 4; k++)
                        err = fmax(err, fabs(adv_image_get(&back[f], x, y, k) - c[k]));
                    band_add(worst, disc_radius(e), err);
                }
        band_print(pass == 0 ? "cube -> sphere -> cube" : "  back for the wrong view", worst);
        double inside = fmax(worst[0], fmax(worst[1], worst[2]));
        if (pass == 0)
            assert_true(inside < 2.0 / 255.0);
        else
            assert_true(inside > 0.2);
        for (int f = 0; f < 6; f++)
            adv_image_deinit(&back[f]);
    }
    adv_image_deinit(&map);
    for (int f = 0; f < 6; f++)
        adv_image_deinit(&faces[f]);
}

/* sphere (256, each texel the environment at its centre's R) -> cube (128 per face) ->
 * sphere (256): within 2/255 of the first at disc radius <= 0.9, texel by texel; U8 maps
 * round once more (within 3/255 there). */
static void test_sphere_cube_sphere_round_trip(void** st)
{
    (void)st;
    enum { MAP = 256, N = 128 };
    for (int type = 0; type < 2; type++) {
        adv_image map, back, faces[6];
        adv_pixel_type t = type == 0 ? ADV_PIXEL_F32 : ADV_PIXEL_U8;
        assert_int_equal(adv_image_init(&map, MAP, MAP, 4, t, NULL), ADV_OK);
        for (uint32_t y = 0; y < MAP; y++)
            for (uint32_t x = 0; x < MAP; x++) {
                double px = 2.0 * (x + 0.5) / MAP - 1.0, py = 1.0 - 2.0 * (y + 0.5) / MAP;
                double rr = px * px + py * py, e[3] = { 0, 0, -1 }, c[4];
                if (rr <= 1.0) {
                    double nz = sqrt(1.0 - rr);
                    e[0] = 2.0 * nz * px, e[1] = 2.0 * nz * py, e[2] = 2.0 * nz * nz - 1.0;
                }
                waves(e, c);
                for (uint32_t k = 0; k < 4; k++)
                    adv_image_set(&map, x, y, k, (float)c[k]);
            }
        assert_int_equal(adv_cube_from_sphere_map(faces, &map,
                                                  &(adv_cube_from_sphere_desc){ .size = N }),
                         ADV_OK);
        assert_int_equal(adv_sphere_map_from_cube(&back, faces,
                                                  &(adv_sphere_map_desc){ .size = MAP }),
                         ADV_OK);
        double worst[BANDS] = { 0 };
        for (uint32_t y = 0; y < MAP; y++)
            for (uint32_t x = 0; x < MAP; x++) {
                double px = 2.0 * (x + 0.5) / MAP - 1.0, py = 1.0 - 2.0 * (y + 0.5) / MAP;
                double r = sqrt(px * px + py * py);
                if (r > 1.0)
                    continue;
                double err = 0.0;
                for (uint32_t k = 0; k < 4; k++)
                    err = fmax(err, fabs(adv_image_get(&back, x, y, k) -
                                         adv_image_get(&map, x, y, k)));
                band_add(worst, r, err);
            }
        band_print(type == 0 ? "sphere -> cube -> sphere (f32)" : "sphere -> cube -> sphere (u8)",
                   worst);
        double inside = fmax(worst[0], fmax(worst[1], worst[2]));
        assert_true(inside < (type == 0 ? 2.0 : 3.0) / 255.0);
        adv_image_deinit(&map);
        adv_image_deinit(&back);
        for (int f = 0; f < 6; f++)
            adv_image_deinit(&faces[f]);
    }
}

static void test_cube_from_sphere_refuses_non_square(void** st)
{
    (void)st;
    adv_test_log_capture();
    adv_image map, faces[6];
    assert_int_equal(adv_image_init(&map, 8, 6, 3, ADV_PIXEL_U8, NULL), ADV_OK);
    adv_test_log_clear();
    adv_test_expect_invalid(adv_cube_from_sphere_map(faces, &map, NULL), "8x6");
    for (int f = 0; f < 6; f++)
        assert_null(faces[f].pixels);
    adv_image_deinit(&map);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_coord_known_directions),
        cmocka_unit_test(test_direction_is_the_reflection_and_roundtrips),
        cmocka_unit_test(test_cube_face_table),
        cmocka_unit_test(test_face_cameras),
        cmocka_unit_test(test_eye_to_world_is_the_transpose),
        cmocka_unit_test(test_sphere_map_from_cube_shows_the_environment),
        cmocka_unit_test(test_sphere_map_from_cube_refuses_mismatched_faces),
        cmocka_unit_test(test_cube_sphere_cube_round_trip),
        cmocka_unit_test(test_sphere_cube_sphere_round_trip),
        cmocka_unit_test(test_cube_from_sphere_refuses_non_square),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
