/* adv_mesh_triangulate through GLU's tessellator (course 3.2): concave L and star, collinear
 * and repeated vertices, a self-intersecting bow-tie (combine: new vertex, interpolated
 * attributes; or rejected), a pentagram under both winding rules. Each result is checked
 * for area, winding against the polygon's Newell normal, and triangles inside the polygon.
 * GLU needs no GL context, so none is made. */
#include "advgl_test.h"

#include <advgl/normals.h>
#include <advgl/tessellate_gl.h>

#include <math.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* A plane in space for 2D test polygons: p = origin + x * u + y * v (u, v orthonormal). */
static const double origin[3] = { 0.5, -1.0, 2.0 };
static const double axis_u[3] = { 0.6, 0.0, 0.8 };
static const double axis_v[3] = { 0.0, 1.0, 0.0 };
/* u x v: the plane's normal. */
static const double axis_n[3] = { -0.8, 0.0, 0.6 };

/* One polygon face (in the tilted plane) with texcoords = its 2D coordinates, colours
 * (x, y, 0, 1) and normals axis_n, so interpolated attributes can be checked. */
static void make_polygon(adv_mesh* m, const double* xy, uint32_t n)
{
    assert_int_equal(
        adv_mesh_init(m, n, ADV_MESH_NORMALS | ADV_MESH_TEXCOORDS | ADV_MESH_COLORS, 1, n, NULL),
        ADV_OK);
    for (uint32_t i = 0; i < n; i++) {
        for (int k = 0; k < 3; k++) {
            m->positions[3 * i + k] =
                (float)(origin[k] + xy[2 * i] * axis_u[k] + xy[2 * i + 1] * axis_v[k]);
            m->normals[3 * i + k] = (float)axis_n[k];
        }
        m->texcoords[2 * i] = (float)xy[2 * i];
        m->texcoords[2 * i + 1] = (float)xy[2 * i + 1];
        float c[4] = { (float)xy[2 * i], (float)xy[2 * i + 1], 0, 1 };
        memcpy(m->colors + 4 * i, c, sizeof c);
        m->indices[i] = i;
    }
    m->face_offsets[0] = 0;
    m->face_offsets[1] = n;
}

/* 2D coordinates of a vertex of the output (back from the plane). */
static void to_2d(const adv_mesh* m, uint32_t v, double out[2])
{
    double d[3];
    for (int k = 0; k < 3; k++)
        d[k] = m->positions[3 * (size_t)v + k] - origin[k];
    out[0] = d[0] * axis_u[0] + d[1] * axis_u[1] + d[2] * axis_u[2];
    out[1] = d[0] * axis_v[0] + d[1] * axis_v[1] + d[2] * axis_v[2];
}

/* Even-odd point in polygon. */
static bool inside(const double* xy, uint32_t n, const double p[2])
{
    bool in = false;
    for (uint32_t i = 0, j = n - 1; i < n; j = i++) {
        double xi = xy[2 * i], yi = xy[2 * i + 1], xj = xy[2 * j], yj = xy[2 * j + 1];
        if ((yi > p[1]) != (yj > p[1]) && p[0] < (xj - xi) * (p[1] - yi) / (yj - yi) + xi)
            in = !in;
    }
    return in;
}

typedef struct result {
    double area; /* sum of triangle areas */
    size_t triangles;
    size_t outside;    /* triangles whose centroid is not inside (even-odd) */
    size_t wrong_way;  /* triangles facing against `facing` */
    size_t degenerate; /* triangles of (near) zero area */
} result;

static result measure(const adv_mesh* t, const double* xy, uint32_t n, double facing)
{
    result r = { 0 };
    for (size_t f = 0; f < t->face_count; f++) {
        assert_int_equal(adv_mesh_face_size(t, f), 3);
        const uint32_t* q = adv_mesh_face(t, f);
        double a[2], b[2], c[2];
        to_2d(t, q[0], a);
        to_2d(t, q[1], b);
        to_2d(t, q[2], c);
        /* Signed area in the plane, positive counter-clockwise around axis_n. */
        double s = 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
        double centroid[2] = { (a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3 };
        r.area += fabs(s);
        r.triangles++;
        r.outside += !inside(xy, n, centroid);
        r.wrong_way += s * facing <= 0.0;
        r.degenerate += fabs(s) < 1e-6;
    }
    return r;
}

static double shoelace(const double* xy, uint32_t n)
{
    double s = 0;
    for (uint32_t i = 0; i < n; i++)
        s += xy[2 * i] * xy[2 * ((i + 1) % n) + 1] - xy[2 * ((i + 1) % n)] * xy[2 * i + 1];
    return s / 2;
}

/* Triangulate one polygon, check the result, return it (caller frees). */
static result run(adv_mesh* t, const double* xy, uint32_t n, const adv_triangulate_desc* d)
{
    adv_mesh m;
    make_polygon(&m, xy, n);
    assert_int_equal(adv_mesh_triangulate(t, &m, d), ADV_OK);
    /* The source's vertices come first, unchanged, attributes included. */
    assert_true(t->vertex_count >= n);
    assert_memory_equal(t->positions, m.positions, n * 3 * sizeof(float));
    assert_memory_equal(t->texcoords, m.texcoords, n * 2 * sizeof(float));
    assert_memory_equal(t->colors, m.colors, n * 4 * sizeof(float));
    assert_int_equal(adv_mesh_validate(t, "triangulated"), ADV_OK);
    /* The polygon faces the way its Newell normal does. */
    float newell[3];
    adv_normal_newell(newell, m.positions, NULL, n);
    double facing = newell[0] * axis_n[0] + newell[1] * axis_n[1] + newell[2] * axis_n[2];
    assert_true(fabs(facing) > 0.99);
    adv_mesh_deinit(&m);
    return measure(t, xy, n, facing);
}

static void free_result(adv_mesh* t) { adv_mesh_deinit(t); }

/* ---- concave polygons --------------------------------------------------------------------- */

static void test_l_shape(void** state)
{
    (void)state;
    const double ell[6][2] = { { 0, 0 }, { 2, 0 }, { 2, 1 }, { 1, 1 }, { 1, 2 }, { 0, 2 } };
    adv_mesh t;
    result r = run(&t, &ell[0][0], 6, NULL);
    assert_int_equal(r.triangles, 4);
    assert_true(fabs(r.area - 3.0) < 1e-5);
    assert_int_equal(r.outside, 0);
    assert_int_equal(r.wrong_way, 0);
    assert_int_equal(r.degenerate, 0);
    assert_int_equal(t.vertex_count, 6); /* nothing new */
    free_result(&t);

    /* Wound the other way round: the triangles follow. */
    double rev[6][2];
    for (int i = 0; i < 6; i++)
        memcpy(rev[i], ell[5 - i], sizeof rev[i]);
    r = run(&t, &rev[0][0], 6, NULL);
    assert_true(shoelace(&rev[0][0], 6) < 0);
    assert_int_equal(r.triangles, 4);
    assert_true(fabs(r.area - 3.0) < 1e-5);
    assert_int_equal(r.outside, 0);
    assert_int_equal(r.wrong_way, 0);
    /* GLU's sweep gives this one a zero-area triangle (the reflex corner lies on the
     * diagonal it draws); it is flipped away. */
    assert_int_equal(r.degenerate, 0);
    free_result(&t);
}

static void test_star(void** state)
{
    (void)state;
    double star[10][2];
    const double outer = 2.0, inner = 0.8;
    for (int i = 0; i < 10; i++) {
        double a = M_PI / 2 + i * M_PI / 5, rad = (i & 1) ? inner : outer;
        star[i][0] = rad * cos(a);
        star[i][1] = rad * sin(a);
    }
    adv_mesh t;
    result r = run(&t, &star[0][0], 10, NULL);
    assert_int_equal(r.triangles, 8);
    assert_true(fabs(r.area - 10 * 0.5 * outer * inner * sin(M_PI / 5)) < 1e-5);
    assert_true(fabs(r.area - shoelace(&star[0][0], 10)) < 1e-5);
    assert_int_equal(r.outside, 0);
    assert_int_equal(r.wrong_way, 0);
    assert_int_equal(r.degenerate, 0);
    free_result(&t);
}

/* ---- collinear and repeated vertices ------------------------------------------------------ */

/* Count the polygon's boundary edges (i, i+1) that are edges of exactly one triangle. */
static uint32_t boundary_edges_kept(const adv_mesh* t, uint32_t n)
{
    uint32_t kept = 0;
    for (uint32_t i = 0; i < n; i++) {
        uint32_t a = i, b = (i + 1) % n, uses = 0;
        for (size_t f = 0; f < t->face_count; f++) {
            const uint32_t* q = adv_mesh_face(t, f);
            for (int k = 0; k < 3; k++)
                uses += (q[k] == a && q[(k + 1) % 3] == b) || (q[k] == b && q[(k + 1) % 3] == a);
        }
        kept += uses == 1;
    }
    return kept;
}

static void test_collinear(void** state)
{
    (void)state;
    /* A 2 x 2 square with a vertex in the middle of each side, and two on the top side: every
     * vertex is used (no T-junction with neighbours), no triangle is degenerate. */
    const double sq[9][2] = { { 0, 0 },   { 1, 0 },   { 2, 0 }, { 2, 1 }, { 2, 2 },
                              { 1.5, 2 }, { 0.5, 2 }, { 0, 2 }, { 0, 1 } };
    adv_mesh t;
    result r = run(&t, &sq[0][0], 9, NULL);
    assert_int_equal(r.triangles, 7);
    assert_true(fabs(r.area - 4.0) < 1e-5);
    assert_int_equal(r.outside, 0);
    assert_int_equal(r.wrong_way, 0);
    assert_int_equal(r.degenerate, 0);
    assert_int_equal(boundary_edges_kept(&t, 9), 9);
    assert_int_equal(t.vertex_count, 9);
    free_result(&t);

    /* A quad with one vertex on the line of its neighbours is a triangle: one comes out. */
    const double flat[4][2] = { { 0, 0 }, { 1, 0 }, { 2, 0 }, { 1, 1 } };
    r = run(&t, &flat[0][0], 4, NULL);
    assert_true(fabs(r.area - 1.0) < 1e-5);
    assert_int_equal(r.wrong_way, 0);
    assert_int_equal(r.degenerate, 0);
    free_result(&t);

    /* A repeated vertex is merged onto the existing one: no new vertex. */
    const double dup[6][2] = { { 0, 0 }, { 2, 0 }, { 2, 0 }, { 2, 2 }, { 1, 1 }, { 0, 2 } };
    r = run(&t, &dup[0][0], 6, NULL);
    assert_true(fabs(r.area - 3.0) < 1e-5);
    assert_int_equal(r.outside, 0);
    assert_int_equal(r.wrong_way, 0);
    assert_int_equal(t.vertex_count, 6);
    free_result(&t);
}

/* ---- self-intersection -------------------------------------------------------------------- */

/* Edges 0-1 and 2-3 cross at (0.75, 0.75): a small lobe (0.375, counter-clockwise) and a big
 * one (3.375, clockwise); the Newell normal follows the big lobe. */
static const double bowtie[4][2] = { { 0, 0 }, { 3, 3 }, { 3, 0 }, { 0, 1 } };

static void test_bowtie(void** state)
{
    (void)state;
    assert_true(fabs(shoelace(&bowtie[0][0], 4) + 3.0) < 1e-12);
    adv_test_log_capture();
    adv_log_set_level(ADV_LOG_DEBUG);
    adv_test_log_clear();
    adv_mesh t;
    result r = run(&t, &bowtie[0][0], 4, NULL);
    adv_log_set_level(ADV_LOG_WARN);
    assert_true(adv_test_log_contains("face 0 intersects itself"));
    /* Both lobes are inside (winding -1 and +1, odd), all facing the big lobe's way. */
    assert_true(fabs(r.area - 3.75) < 1e-5);
    assert_int_equal(r.triangles, 2);
    assert_int_equal(r.wrong_way, 0);
    assert_int_equal(r.outside, 0);
    /* The new vertex: at the crossing, attributes interpolated. */
    assert_int_equal(t.vertex_count, 5);
    double x[2];
    to_2d(&t, 4, x);
    assert_true(fabs(x[0] - 0.75) < 1e-5 && fabs(x[1] - 0.75) < 1e-5);
    assert_float_equal(t.texcoords[8], 0.75, 1e-5);
    assert_float_equal(t.texcoords[9], 0.75, 1e-5);
    assert_float_equal(t.colors[16], 0.75, 1e-5);
    assert_float_equal(t.colors[17], 0.75, 1e-5);
    assert_float_equal(t.colors[19], 1.0, 1e-6);
    for (int k = 0; k < 3; k++)
        assert_float_equal(t.normals[12 + k], axis_n[k], 1e-6);
    free_result(&t);

    /* NONZERO fills the same (winding numbers -1 and +1). */
    r = run(&t, &bowtie[0][0], 4, &(adv_triangulate_desc){ .winding = ADV_WINDING_NONZERO });
    assert_true(fabs(r.area - 3.75) < 1e-5);
    free_result(&t);

    /* Or reported. */
    adv_mesh m;
    make_polygon(&m, &bowtie[0][0], 4);
    adv_test_log_clear();
    assert_int_equal(
        adv_mesh_triangulate(&t, &m, &(adv_triangulate_desc){ .reject_self_intersections = true }),
        ADV_ERR_FORMAT);
    assert_true(adv_test_log_contains("face 0 (4 vertices) intersects itself"));
    assert_null(t.positions);
    adv_mesh_deinit(&m);
}

/* A pentagram {5/2}: its centre pentagon has winding number 2. Odd leaves it empty, nonzero
 * fills it. */
static void test_pentagram(void** state)
{
    (void)state;
    double p[5][2];
    const double big = 2.0;
    for (int i = 0; i < 5; i++) {
        double a = M_PI / 2 + i * 4 * M_PI / 5;
        p[i][0] = big * cos(a);
        p[i][1] = big * sin(a);
    }
    /* The centre pentagon's circumradius, and the areas. */
    double small = big * cos(2 * M_PI / 5) / cos(M_PI / 5);
    double centre = 2.5 * small * small * sin(2 * M_PI / 5);
    double star = 10 * 0.5 * big * small * sin(M_PI / 5);
    adv_mesh t;
    result odd = run(&t, &p[0][0], 5, NULL);
    assert_true(fabs(odd.area - (star - centre)) < 1e-4);
    assert_int_equal(odd.wrong_way, 0);
    assert_int_equal(t.vertex_count, 10); /* five crossings */
    free_result(&t);
    adv_triangulate_desc nz = { .winding = ADV_WINDING_NONZERO };
    result nonzero = run(&t, &p[0][0], 5, &nz);
    assert_true(fabs(nonzero.area - star) < 1e-4);
    assert_int_equal(nonzero.wrong_way, 0);
    free_result(&t);
}

/* ---- a whole mesh ------------------------------------------------------------------------- */

static void test_mesh(void** state)
{
    (void)state;
    /* A triangle, a convex quad (split by the chosen criterion), the L (GLU) and a convex
     * hexagon (a fan), sharing vertices: faces keep their order. */
    float pos[15 * 3] = { 0, 0, 0, 2, 0, 0, 2, 1, 0, 1, 1, 0,    1, 2,
                          0, 0, 2, 0, 3, 0, 0, 3, 1, 0, 4, 0.5f, 0 };
    for (int i = 0; i < 6; i++) {
        pos[3 * (9 + i)] = (float)(8 + cos(i * M_PI / 3));
        pos[3 * (9 + i) + 1] = (float)(1 + sin(i * M_PI / 3));
    }
    const uint32_t idx[] = { 6, 8, 7, 1, 6, 7, 2, 0, 1, 2, 3, 4, 5, 9, 10, 11, 12, 13, 14 };
    const uint32_t off[] = { 0, 3, 7, 13, 19 };
    adv_mesh m, t, u;
    assert_int_equal(adv_mesh_init(&m, 15, 0, 4, 19, NULL), ADV_OK);
    memcpy(m.positions, pos, sizeof pos);
    memcpy(m.indices, idx, sizeof idx);
    memcpy(m.face_offsets, off, sizeof off);
    adv_test_counting counts = { 0 };
    adv_allocator alloc = adv_test_counting_allocator(&counts);
    assert_int_equal(adv_mesh_triangulate(&t, &m, &(adv_triangulate_desc){ .allocator = &alloc }),
                     ADV_OK);
    assert_int_equal(t.face_count, 1 + 2 + 4 + 4);
    assert_int_equal(t.vertex_count, 15);
    const uint32_t head[] = { 6, 8, 7, 1, 6, 7, 1, 7, 2 }; /* the quad: planar, 0-2 */
    assert_memory_equal(t.indices, head, sizeof head);
    const uint32_t tail[] = { 9, 10, 11, 9, 11, 12, 9, 12, 13, 9, 13, 14 };
    assert_memory_equal(t.indices + 21, tail, sizeof tail);
    double area = 0, expect = 0;
    for (size_t f = 0; f < t.face_count; f++) {
        float n[3];
        area += 0.5 * adv_mesh_face_normal(n, &t, f);
        assert_true(n[2] > 0.999f); /* counter-clockwise from +z, like the faces */
    }
    for (size_t f = 0; f < m.face_count; f++) {
        float n[3];
        expect += 0.5 * adv_normal_newell(n, m.positions, adv_mesh_face(&m, f),
                                          adv_mesh_face_size(&m, f));
    }
    assert_true(fabs(area - expect) < 1e-4);
    adv_mesh_deinit(&t);
    assert_true(counts.allocs > 0);
    assert_int_equal(counts.allocs, counts.frees);
    /* adv_mesh_split_quads (no GLU) stops at the L. */
    assert_int_equal(adv_mesh_split_quads(&u, &m, NULL), ADV_ERR_UNSUPPORTED);
    adv_mesh_deinit(&m);
}

int main(void)
{
    adv_test_log_capture();
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_l_shape),   cmocka_unit_test(test_star),
        cmocka_unit_test(test_collinear), cmocka_unit_test(test_bowtie),
        cmocka_unit_test(test_pentagram), cmocka_unit_test(test_mesh),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
