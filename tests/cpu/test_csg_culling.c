/* advgl_geom: the geometry stencil CSG culls with (advgl/csg.h, "culling"), each checked
 * against an independent brute-force reference:
 *   - adv_csg_convex_planes: the planes' inside (all n.p <= d) against point-in-mesh by ray
 *     parity at thousands of sampled points; non-convex and dented meshes refused;
 *   - adv_csg_box_inside: against all eight corners and a grid of points in the box tested
 *     against every plane;
 *   - adv_csg_box_rect: every sampled point of the box that projects in front of the eye
 *     lands in the rectangle, which is no larger than the corners' projection plus the pad;
 *   - the rectangle helpers against pixel sets. */
#include "advgl_test.h"

#include <advgl/csg.h>
#include <advgl/solids.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

static uint64_t rng_state = 12345;

static double rnd01(void)
{
    uint64_t z = (rng_state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return (double)((z ^ (z >> 31)) >> 11) / 9007199254740992.0;
}

static float rnd_range(float lo, float hi) { return lo + (hi - lo) * (float)rnd01(); }

/* A box with its centre in [-c, c]^3 and half sizes in [h0, h1]. */
static adv_box3 random_box(float c, float h0, float h1)
{
    adv_box3 b;
    for (int k = 0; k < 3; k++) {
        float centre = rnd_range(-c, c), half = rnd_range(h0, h1);
        b.min[k] = centre - half;
        b.max[k] = centre + half;
    }
    return b;
}

/* ---- reference: point in a closed triangle mesh by ray parity ------------------------------ */

/* Whether the ray from o along d crosses triangle (a, b, c) at t > 0 (Moller-Trumbore, double). */
static bool ray_hits(const double o[3], const double d[3], const float* a, const float* b,
                     const float* c)
{
    double e1[3], e2[3], p[3], s[3], q[3];
    for (int k = 0; k < 3; k++) {
        e1[k] = (double)b[k] - a[k];
        e2[k] = (double)c[k] - a[k];
        s[k] = o[k] - a[k];
    }
    p[0] = d[1] * e2[2] - d[2] * e2[1];
    p[1] = d[2] * e2[0] - d[0] * e2[2];
    p[2] = d[0] * e2[1] - d[1] * e2[0];
    double det = e1[0] * p[0] + e1[1] * p[1] + e1[2] * p[2];
    if (fabs(det) < 1e-15)
        return false;
    double u = (s[0] * p[0] + s[1] * p[1] + s[2] * p[2]) / det;
    if (u < 0 || u > 1)
        return false;
    q[0] = s[1] * e1[2] - s[2] * e1[1];
    q[1] = s[2] * e1[0] - s[0] * e1[2];
    q[2] = s[0] * e1[1] - s[1] * e1[0];
    double v = (d[0] * q[0] + d[1] * q[1] + d[2] * q[2]) / det;
    if (v < 0 || u + v > 1)
        return false;
    return (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]) / det > 0;
}

static bool inside_mesh(const adv_mesh* m, const float pt[3])
{
    const double o[3] = { pt[0], pt[1], pt[2] };
    const double d[3] = { 0.5773502691896258, 0.6009252125773315, 0.5527708409912241 };
    int crossings = 0;
    for (size_t f = 0; f < m->face_count; f++) {
        const uint32_t* idx = adv_mesh_face(m, f);
        crossings += ray_hits(o, d, m->positions + 3 * idx[0], m->positions + 3 * idx[1],
                              m->positions + 3 * idx[2]);
    }
    return crossings & 1;
}

static double plane_distance(const adv_csg_plane* p, const float pt[3])
{
    return (double)p->normal[0] * pt[0] + (double)p->normal[1] * pt[1] +
           (double)p->normal[2] * pt[2] - p->offset;
}

/* ---- adv_csg_convex_planes ----------------------------------------------------------------- */

/* The planes of a convex mesh describe its solid: points well inside (by ray parity) are
 * behind every plane, points well outside in front of one. */
static void check_convex(const char* name, const adv_mesh* m)
{
    adv_csg_plane planes[4096];
    assert_true(m->face_count <= 4096);
    size_t count = 99;
    assert_true(adv_csg_convex_planes(planes, &count, m));
    assert_true(count >= 4 && count <= m->face_count);
    for (size_t i = 0; i < count; i++) {
        const float* n = planes[i].normal;
        assert_float_equal(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0f, 1e-5f);
    }
    float lo[3], hi[3];
    assert_true(adv_mesh_bounds(m, lo, hi));
    int inside = 0, outside = 0;
    for (int s = 0; s < 3000; s++) {
        float p[3];
        for (int k = 0; k < 3; k++)
            p[k] = rnd_range(lo[k] - 0.3f, hi[k] + 0.3f);
        double worst = -INFINITY; /* the largest signed distance: > 0 outside */
        for (size_t i = 0; i < count; i++)
            worst = fmax(worst, plane_distance(&planes[i], p));
        if (fabs(worst) < 1e-3)
            continue; /* too near the surface for either test to be sure */
        bool ref = inside_mesh(m, p);
        if (ref != (worst < 0))
            fail_msg("%s: point %g %g %g: planes say %s, ray parity %s", name, p[0], p[1], p[2],
                     worst < 0 ? "inside" : "outside", ref ? "inside" : "outside");
        inside += ref;
        outside += !ref;
    }
    printf("# %-10s %zu planes; %d sampled points inside, %d outside agree\n", name, count, inside,
           outside);
    assert_true(inside > 200 && outside > 200); /* both sides tested */
}

static void test_convex_planes_describe_the_solid(void** state)
{
    (void)state;
    adv_mesh box, sphere, cylinder, cone;
    assert_int_equal(adv_solid_box(&box, NULL), ADV_OK);
    assert_int_equal(adv_solid_sphere(&sphere, 24, 12, NULL), ADV_OK);
    assert_int_equal(adv_solid_cylinder(&cylinder, 20, NULL), ADV_OK);
    assert_int_equal(adv_solid_cone(&cone, 16, NULL), ADV_OK);
    const float tilt[16] = { 0.8f, 0.6f, 0,    0, -0.6f, 0.8f,  0,    0,
                             0,    0,    2.0f, 0, 0.5f,  -1.0f, 3.0f, 1 };
    assert_int_equal(adv_mesh_transform(&cylinder, tilt), ADV_OK); /* rotated, stretched, moved */
    check_convex("box", &box);
    check_convex("sphere", &sphere);
    check_convex("cylinder", &cylinder);
    check_convex("cone", &cone);
    /* The cube's six faces give twelve planes, two per face, equal in pairs. */
    adv_csg_plane planes[12];
    size_t count = 0;
    assert_true(adv_csg_convex_planes(planes, &count, &box));
    assert_int_equal(count, 12);
    for (size_t i = 0; i < count; i++)
        assert_float_equal(planes[i].offset, 1.0f, 1e-6f);
    adv_mesh_deinit(&box);
    adv_mesh_deinit(&sphere);
    adv_mesh_deinit(&cylinder);
    adv_mesh_deinit(&cone);
}

/* Non-convex meshes are refused (negative control): a torus, and a cube with one corner
 * pushed in by 5% of its size -- far beyond the 1e-5 tolerance -- but not one pushed out by
 * 1e-6 (within it). A degenerate triangle is skipped, not a reason to refuse. */
static void test_convex_planes_refuse_concave(void** state)
{
    (void)state;
    adv_csg_plane planes[4096];
    size_t count = 7;
    adv_mesh torus, box;
    assert_int_equal(adv_solid_torus(&torus, 1.0f, 0.3f, 24, 12, NULL), ADV_OK);
    assert_false(adv_csg_convex_planes(planes, &count, &torus));
    assert_int_equal(count, 0);
    assert_int_equal(adv_solid_box(&box, NULL), ADV_OK);
    const float corner[3] = { 1, 1, 1 };
    for (size_t v = 0; v < box.vertex_count; v++)
        if (memcmp(box.positions + 3 * v, corner, sizeof corner) == 0)
            for (int k = 0; k < 3; k++)
                box.positions[3 * v + k] = 0.9f;
    assert_false(adv_csg_convex_planes(planes, &count, &box));
    for (size_t v = 0; v < box.vertex_count; v++)
        if (box.positions[3 * v] == 0.9f)
            for (int k = 0; k < 3; k++)
                box.positions[3 * v + k] = 1.000001f;
    assert_true(adv_csg_convex_planes(planes, &count, &box));
    assert_int_equal(count, 12);
    for (size_t v = 0; v < box.vertex_count; v++)
        if (box.positions[3 * v] == 1.000001f)
            for (int k = 0; k < 3; k++)
                box.positions[3 * v + k] = 1.0f;
    /* Collapse one triangle onto a line: its plane goes, the rest stay. */
    adv_mesh degenerate;
    assert_int_equal(adv_mesh_copy(&degenerate, &box, NULL), ADV_OK);
    degenerate.indices[1] = degenerate.indices[0];
    assert_true(adv_csg_convex_planes(planes, &count, &degenerate));
    assert_int_equal(count, 11);
    adv_mesh_deinit(&degenerate);
    adv_mesh_deinit(&torus);
    adv_mesh_deinit(&box);
}

/* ---- adv_csg_box_inside -------------------------------------------------------------------- */

/* The reference: every one of the eight corners within tol of every plane. For a convex
 * solid that is the same as the whole box; a grid of points in the box confirms it. */
static bool corners_inside(const adv_box3* b, const adv_csg_plane* planes, size_t count, float tol)
{
    for (int c = 0; c < 8; c++) {
        float p[3] = { (c & 1) ? b->max[0] : b->min[0], (c & 2) ? b->max[1] : b->min[1],
                       (c & 4) ? b->max[2] : b->min[2] };
        for (size_t i = 0; i < count; i++)
            if (plane_distance(&planes[i], p) > tol + 1e-6)
                return false;
    }
    return true;
}

static bool grid_inside(const adv_box3* b, const adv_csg_plane* planes, size_t count, float tol)
{
    for (int i = 0; i <= 4; i++)
        for (int j = 0; j <= 4; j++)
            for (int k = 0; k <= 4; k++) {
                const int g[3] = { i, j, k };
                float p[3];
                for (int a = 0; a < 3; a++)
                    p[a] = b->min[a] + (b->max[a] - b->min[a]) * (float)g[a] / 4.0f;
                for (size_t n = 0; n < count; n++)
                    if (plane_distance(&planes[n], p) > tol + 1e-5)
                        return false;
            }
    return true;
}

static void test_box_inside_matches_corners(void** state)
{
    (void)state;
    adv_mesh sphere;
    assert_int_equal(adv_solid_sphere(&sphere, 16, 8, NULL), ADV_OK);
    adv_csg_plane planes[512];
    size_t count = 0;
    assert_true(adv_csg_convex_planes(planes, &count, &sphere));
    int yes = 0, no = 0;
    for (int s = 0; s < 4000; s++) {
        adv_box3 b = random_box(0.8f, 0.0f, 0.6f);
        float tol = (s % 3 == 0) ? -0.05f : (s % 3 == 1) ? 0.0f : 0.05f;
        bool got = adv_csg_box_inside(&b, planes, count, tol);
        bool ref = corners_inside(&b, planes, count, tol);
        /* Corners within 1e-6 of the tolerance may go either way in float. */
        bool near = corners_inside(&b, planes, count, tol - 2e-6f) !=
                    corners_inside(&b, planes, count, tol + 2e-6f);
        if (!near)
            assert_int_equal(got, ref);
        if (got)
            assert_true(grid_inside(&b, planes, count, tol));
        yes += got;
        no += !got;
    }
    printf("# box_inside: %d boxes inside, %d not\n", yes, no);
    assert_true(yes > 300 && no > 300);
    /* No planes: the whole space. An empty box: vacuously inside. */
    adv_box3 any = { { -5, -5, -5 }, { 5, 5, 5 } };
    assert_true(adv_csg_box_inside(&any, NULL, 0, 0.0f));
    assert_false(adv_csg_box_inside(&any, planes, count, 0.0f));
    adv_box3 empty = adv_box3_empty();
    assert_true(adv_csg_box_inside(&empty, planes, count, 0.0f));
    adv_mesh_deinit(&sphere);
}

/* ---- adv_csg_box_rect ---------------------------------------------------------------------- */

/* A column-major perspective view_proj looking down -z from `eye_z` (fovy 60, aspect w / h,
 * near 0.5, far 20), in double for the reference and float for the call. */
static void make_view_proj(float out[16], double ref[16], float eye_z, int w, int h)
{
    double f = 1.0 / tan(30.0 * 3.14159265358979 / 180.0), aspect = (double)w / h, n = 0.5,
           fa = 20.0;
    double m[16] = { 0 };
    m[0] = f / aspect;
    m[5] = f;
    m[10] = (fa + n) / (n - fa);
    m[11] = -1.0;
    /* the view's translation by -eye_z along z folded in: column 3 is P * (0, 0, -eye_z, 1) */
    m[14] = (fa + n) / (n - fa) * (-(double)eye_z) + 2.0 * fa * n / (n - fa);
    m[15] = (double)eye_z;
    for (int i = 0; i < 16; i++) {
        ref[i] = m[i];
        out[i] = (float)m[i];
    }
}

static void project(const double m[16], const double p[3], double q[4])
{
    for (int r = 0; r < 4; r++)
        q[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r];
}

/* Every sampled point of the box in front of the eye and inside the viewport lands in the
 * rectangle; the rectangle is within the corners' projection grown by 1 pixel and rounding. */
static void check_rect(const adv_box3* b, int w, int h, bool expect_points)
{
    float vp[16];
    double ref[16];
    make_view_proj(vp, ref, 5.0f, w, h);
    adv_csg_rect r = adv_csg_box_rect(b, vp, w, h, false);
    assert_true(r.x0 >= 0 && r.y0 >= 0 && r.x1 <= w && r.y1 <= h);
    double lo[2] = { INFINITY, INFINITY }, hi[2] = { -INFINITY, -INFINITY };
    int landed = 0;
    for (int s = 0; s < 2000; s++) {
        double p[3], q[4];
        for (int k = 0; k < 3; k++) {
            double t = s < 8 ? ((s >> k) & 1) : rnd01();
            p[k] = b->min[k] + (b->max[k] - b->min[k]) * t;
        }
        project(ref, p, q);
        assert_true(q[3] > 0); /* the boxes here are in front of the eye */
        double px = (q[0] / q[3] * 0.5 + 0.5) * w, py = (q[1] / q[3] * 0.5 + 0.5) * h;
        if (s < 8) {
            lo[0] = fmin(lo[0], px), hi[0] = fmax(hi[0], px);
            lo[1] = fmin(lo[1], py), hi[1] = fmax(hi[1], py);
        }
        if (px < 0 || py < 0 || px >= w || py >= h)
            continue;
        landed++;
        if (!(px >= r.x0 && px <= r.x1 && py >= r.y0 && py <= r.y1))
            fail_msg("point at pixel %.2f,%.2f outside the rectangle %d,%d..%d,%d", px, py, r.x0,
                     r.y0, r.x1, r.y1);
    }
    if (expect_points) {
        assert_true(landed > 0);
        assert_true(r.x0 >= (int)floor(lo[0]) - 2 && r.x1 <= (int)ceil(hi[0]) + 2);
        assert_true(r.y0 >= (int)floor(lo[1]) - 2 && r.y1 <= (int)ceil(hi[1]) + 2);
    }
}

static void test_box_rect_covers_the_projection(void** state)
{
    (void)state;
    for (int s = 0; s < 200; s++) {
        adv_box3 b = random_box(2.0f, 0.01f, 1.0f);
        check_rect(&b, 160, 120, false);
    }
    /* A box in the middle: tight, and inside the viewport. */
    adv_box3 centre = { { -0.5f, -0.5f, -0.5f }, { 0.5f, 0.5f, 0.5f } };
    check_rect(&centre, 160, 120, true);
    float vp[16];
    double ref[16];
    make_view_proj(vp, ref, 5.0f, 160, 120);
    adv_csg_rect r = adv_csg_box_rect(&centre, vp, 160, 120, true);
    assert_false(adv_csg_rect_is_empty(r));
    assert_true(r.x0 > 0 && r.x1 < 160 && r.y0 > 0 && r.y1 < 120);
    /* Around the eye (a corner behind it): the whole viewport, conservatively. */
    adv_box3 around = { { -1, -1, 4 }, { 1, 1, 6 } };
    r = adv_csg_box_rect(&around, vp, 160, 120, true);
    assert_true(r.x0 == 0 && r.y0 == 0 && r.x1 == 160 && r.y1 == 120);
    /* Beyond the far plane (20 from the eye): culled with cull_far only. */
    adv_box3 far = { { -0.5f, -0.5f, -30 }, { 0.5f, 0.5f, -25 } };
    assert_true(adv_csg_rect_is_empty(adv_csg_box_rect(&far, vp, 160, 120, true)));
    assert_false(adv_csg_rect_is_empty(adv_csg_box_rect(&far, vp, 160, 120, false)));
    /* Off to the side: nothing of the viewport. An empty box: nothing. */
    adv_box3 side = { { 40, -0.5f, -0.5f }, { 41, 0.5f, 0.5f } };
    assert_true(adv_csg_rect_is_empty(adv_csg_box_rect(&side, vp, 160, 120, false)));
    adv_box3 empty = adv_box3_empty();
    assert_true(adv_csg_rect_is_empty(adv_csg_box_rect(&empty, vp, 160, 120, false)));
}

/* ---- rectangles ---------------------------------------------------------------------------- */

static bool has_pixel(adv_csg_rect r, int x, int y)
{
    return x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1;
}

static adv_csg_rect random_rect(void)
{
    adv_csg_rect r = { (int)(rnd01() * 10) - 2, (int)(rnd01() * 10) - 2, 0, 0 };
    r.x1 = r.x0 + (int)(rnd01() * 7) - 1;
    r.y1 = r.y0 + (int)(rnd01() * 7) - 1;
    return r;
}

/* Against the pixel sets of a 20 x 20 window holding every rectangle: intersection is the common pixels, overlap
 * whether there is one, union the smallest rectangle holding both. */
static void test_rect_helpers_match_pixel_sets(void** state)
{
    (void)state;
    for (int s = 0; s < 5000; s++) {
        adv_csg_rect a = random_rect(), b = random_rect();
        adv_csg_rect i = adv_csg_rect_intersect(a, b), u = adv_csg_rect_union(a, b);
        bool common = false;
        int ux0 = 99, uy0 = 99, ux1 = -99, uy1 = -99;
        for (int y = -4; y < 16; y++)
            for (int x = -4; x < 16; x++) {
                bool in_a = has_pixel(a, x, y), in_b = has_pixel(b, x, y);
                assert_int_equal(has_pixel(i, x, y), in_a && in_b);
                common = common || (in_a && in_b);
                if (in_a || in_b) {
                    assert_true(has_pixel(u, x, y));
                    ux0 = x < ux0 ? x : ux0, uy0 = y < uy0 ? y : uy0;
                    ux1 = x + 1 > ux1 ? x + 1 : ux1, uy1 = y + 1 > uy1 ? y + 1 : uy1;
                }
            }
        assert_int_equal(adv_csg_rect_overlap(a, b), common);
        assert_int_equal(adv_csg_rect_is_empty(i), !common);
        if (ux1 > ux0) /* something in either: the union is exactly their bounding rectangle */
            assert_true(u.x0 == ux0 && u.y0 == uy0 && u.x1 == ux1 && u.y1 == uy1);
        else
            assert_true(adv_csg_rect_is_empty(u));
    }
}

int main(void)
{
    adv_test_log_capture();
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_convex_planes_describe_the_solid),
        cmocka_unit_test(test_convex_planes_refuse_concave),
        cmocka_unit_test(test_box_inside_matches_corners),
        cmocka_unit_test(test_box_rect_covers_the_projection),
        cmocka_unit_test(test_rect_helpers_match_pixel_sets),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
