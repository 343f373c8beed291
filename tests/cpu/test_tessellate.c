/* Tessellation (course 3.2): quad diagonals by angle and by area, convexity, fans, subdivided
 * spheres (counts, radius, unique vertices, closed and outward, strips = triangles, area
 * ratios). */
#include "advgl_test.h"

#include <advgl/tessellate.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- helpers ------------------------------------------------------------------------------ */

static void tri_normal(double out[3], const float* a, const float* b, const float* c)
{
    double u[3], v[3];
    for (int k = 0; k < 3; k++) {
        u[k] = (double)b[k] - a[k];
        v[k] = (double)c[k] - a[k];
    }
    out[0] = u[1] * v[2] - u[2] * v[1];
    out[1] = u[2] * v[0] - u[0] * v[2];
    out[2] = u[0] * v[1] - u[1] * v[0];
}

static double norm(const double v[3]) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

static double angle_between(const double a[3], const double b[3])
{
    double d = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (norm(a) * norm(b));
    return acos(d < -1 ? -1 : d > 1 ? 1 : d);
}

/* The two triangles of each diagonal, by the header's definition. */
static const int tri_of[2][2][3] = { { { 0, 1, 2 }, { 0, 2, 3 } }, { { 1, 2, 3 }, { 1, 3, 0 } } };

/* Independent statement of the criteria, from the triangles themselves: the angle between
 * the two triangles' normals, and the difference of their areas. */
typedef struct quad {
    float p[4][3];
} quad;

static void split_measures(const quad* qd, double angle[2], double area_diff[2])
{
    const float(*q)[3] = qd->p;
    for (int d = 0; d < 2; d++) {
        double n[2][3];
        for (int t = 0; t < 2; t++)
            tri_normal(n[t], q[tri_of[d][t][0]], q[tri_of[d][t][1]], q[tri_of[d][t][2]]);
        angle[d] = angle_between(n[0], n[1]);
        area_diff[d] = fabs(norm(n[0]) - norm(n[1])) / 2;
    }
}

static adv_quad_diagonal choose(const quad* q, adv_quad_split method)
{
    return adv_quad_choose_diagonal(q->p[0], q->p[1], q->p[2], q->p[3], method);
}

/* ---- quads -------------------------------------------------------------------------------- */

/* A unit square with corner 2 lifted: splitting along 0-2 folds the triangles by 60 degrees,
 * along 1-3 by 54.7; Figure 2 takes the larger fold. Lifting corner 1 instead mirrors it. */
static void test_quad_angle(void** state)
{
    (void)state;
    const quad lift2 = { { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 1 }, { 0, 1, 0 } } };
    const quad lift1 = { { { 0, 0, 0 }, { 1, 0, 1 }, { 1, 1, 0 }, { 0, 1, 0 } } };
    double angle[2], diff[2];
    split_measures(&lift2, angle, diff);
    assert_true(fabs(angle[0] * 180 / M_PI - 60.0) < 1e-9);
    assert_true(fabs(angle[1] * 180 / M_PI - 54.7356) < 1e-3);
    assert_int_equal(choose(&lift2, ADV_QUAD_SPLIT_ANGLE), ADV_QUAD_DIAGONAL_02);
    assert_int_equal(choose(&lift2, ADV_QUAD_SPLIT_DEFAULT), ADV_QUAD_DIAGONAL_02);
    assert_int_equal(choose(&lift1, ADV_QUAD_SPLIT_ANGLE), ADV_QUAD_DIAGONAL_13);

    /* A non-planar quad where the criteria disagree: the larger fold is along 0-2 (32.0
     * against 30.5 degrees), the triangles closest in area are those of 1-3 (their areas
     * differ by 2.06 against 2.89). The measures are checked first. */
    const quad twisted = { { { 0, 0, 0 }, { 4, 0, 0 }, { 3, 2, 1 }, { 0, 1, 0 } } };
    split_measures(&twisted, angle, diff);
    assert_true(angle[0] > angle[1] + 1.4 * M_PI / 180);
    assert_true(diff[1] + 0.8 < diff[0]);
    assert_int_equal(choose(&twisted, ADV_QUAD_SPLIT_ANGLE), ADV_QUAD_DIAGONAL_02);
    assert_int_equal(choose(&twisted, ADV_QUAD_SPLIT_AREA), ADV_QUAD_DIAGONAL_13);
}

/* A planar quad: corner triangles 4, 3.5 (around p1, p2) and 1.5, 2 (around p3, p0). The
 * 0-2 split gives areas 4 and 1.5, the 1-3 split 3.5 and 2: closer, so 1-3. The angle
 * criterion has nothing to choose between and keeps 0-2. */
static void test_quad_area(void** state)
{
    (void)state;
    const quad q = { { { 0, 0, 0 }, { 4, 0, 0 }, { 3, 2, 0 }, { 0, 1, 0 } } };
    double angle[2], diff[2];
    split_measures(&q, angle, diff);
    assert_true(fabs(diff[0] - 2.5) < 1e-9 && fabs(diff[1] - 1.5) < 1e-9);
    assert_int_equal(choose(&q, ADV_QUAD_SPLIT_AREA), ADV_QUAD_DIAGONAL_13);
    assert_int_equal(choose(&q, ADV_QUAD_SPLIT_ANGLE), ADV_QUAD_DIAGONAL_02);

    /* Many random non-planar quads: the choice always maximises the fold / minimises the
     * area difference (ties excluded), as measured on the triangles. */
    srand(7);
    int checked = 0;
    for (int i = 0; i < 2000; i++) {
        quad r = { { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } } };
        for (int v = 0; v < 4; v++)
            for (int k = 0; k < 3; k++)
                r.p[v][k] += 0.3f * ((float)rand() / (float)RAND_MAX - 0.5f);
        split_measures(&r, angle, diff);
        bool convex = true; /* the dart rule overrides both criteria; covered below */
        for (int v = 0; v < 4; v++) {
            const float* a = r.p[(v + 3) & 3];
            const float* b = r.p[v];
            const float* c = r.p[(v + 1) & 3];
            double n[3];
            tri_normal(n, a, b, c);
            convex = convex && n[2] > 0.0;
        }
        if (!convex || fabs(angle[0] - angle[1]) < 1e-6 || fabs(diff[0] - diff[1]) < 1e-6)
            continue;
        assert_int_equal(choose(&r, ADV_QUAD_SPLIT_ANGLE), angle[1] > angle[0] ? 1 : 0);
        assert_int_equal(choose(&r, ADV_QUAD_SPLIT_AREA), diff[1] < diff[0] ? 1 : 0);
        checked++;
    }
    assert_true(checked > 1500);
}

/* A dart (reflex corner 1): only the diagonal through the reflex corner stays inside. */
static void test_quad_dart(void** state)
{
    (void)state;
    const quad dart = { { { 0, 0, 0 }, { 1, 0.5f, 0 }, { 2, 0, 0 }, { 1, 2, 0 } } };
    assert_int_equal(choose(&dart, ADV_QUAD_SPLIT_ANGLE), ADV_QUAD_DIAGONAL_13);
    assert_int_equal(choose(&dart, ADV_QUAD_SPLIT_AREA), ADV_QUAD_DIAGONAL_13);
    const quad dart3 = { { { 0, 0, 0 }, { 2, 0, 0 }, { 1, 2, 0 }, { 1, 0.5f, 0 } } };
    assert_int_equal(choose(&dart3, ADV_QUAD_SPLIT_ANGLE), ADV_QUAD_DIAGONAL_13);
    const quad dart0 = { { { 1, 0.5f, 0 }, { 2, 0, 0 }, { 1, 2, 0 }, { 0, 0, 0 } } };
    assert_int_equal(choose(&dart0, ADV_QUAD_SPLIT_AREA), ADV_QUAD_DIAGONAL_02);
}

static void test_convex(void** state)
{
    (void)state;
    const float square[] = { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 };
    const float with_mid[] = { 0, 0, 0, 0.5f, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 };
    const float ell[] = { 0, 0, 0, 2, 0, 0, 2, 1, 0, 1, 1, 0, 1, 2, 0, 0, 2, 0 };
    const float cw_square[] = { 0, 0, 0, 0, 1, 0, 1, 1, 0, 1, 0, 0 };
    assert_true(adv_polygon_is_convex(square, NULL, 4));
    assert_true(adv_polygon_is_convex(cw_square, NULL, 4)); /* convex around its own normal */
    assert_false(adv_polygon_is_convex(with_mid, NULL, 5));
    assert_false(adv_polygon_is_convex(ell, NULL, 6));
    float hexagon[18], pentagram[15];
    for (int i = 0; i < 6; i++) {
        hexagon[3 * i] = (float)cos(i * M_PI / 3);
        hexagon[3 * i + 1] = (float)sin(i * M_PI / 3);
        hexagon[3 * i + 2] = 0.1f * (float)(i & 1); /* slightly non-planar */
    }
    for (int i = 0; i < 5; i++) {
        pentagram[3 * i] = (float)cos(i * 4 * M_PI / 5);
        pentagram[3 * i + 1] = (float)sin(i * 4 * M_PI / 5);
        pentagram[3 * i + 2] = 0;
    }
    assert_true(adv_polygon_is_convex(hexagon, NULL, 6));
    assert_false(adv_polygon_is_convex(pentagram, NULL, 5)); /* turns left, twice around */
    const uint32_t order[] = { 3, 2, 1, 0 };
    assert_true(adv_polygon_is_convex(square, order, 4));
}

static double mesh_area(const adv_mesh* m)
{
    adv_area_stats s = adv_mesh_triangle_area_stats(m);
    return s.mean * (double)s.triangles;
}

/* A mesh from literal arrays (offsets: face_count + 1 entries). */
static void make_mesh(adv_mesh* m, const float* pos, size_t nv, const uint32_t* idx,
                      const uint32_t* off, size_t nf, uint32_t attribs)
{
    assert_int_equal(adv_mesh_init(m, nv, attribs, nf, off[nf], NULL), ADV_OK);
    memcpy(m->positions, pos, nv * 3 * sizeof(float));
    memcpy(m->indices, idx, off[nf] * sizeof(uint32_t));
    memcpy(m->face_offsets, off, (nf + 1) * sizeof(uint32_t));
}

static void test_split_mesh(void** state)
{
    (void)state;
    /* A triangle, the lifted quad, a convex hexagon (a fan), sharing vertex 1. */
    const float pos[] = { 0,      0,    0,    1,       0, 0,    1,       1,    1,      0, 1,
                          0,      0.5f, -1,   0,       3, 0,    0,       2.5f, 0.866f, 0, 1.5f,
                          0.866f, 0,    1.5f, -0.866f, 0, 2.5f, -0.866f, 0,    9,      9, 9 };
    const uint32_t idx[] = { 0, 4, 1, 0, 1, 2, 3, 5, 6, 7, 1, 8, 9 };
    const uint32_t off[] = { 0, 3, 7, 13 };
    adv_mesh m;
    make_mesh(&m, pos, 11, idx, off, 3, ADV_MESH_TEXCOORDS);
    for (size_t v = 0; v < 11; v++) {
        m.texcoords[2 * v] = (float)v;
        m.texcoords[2 * v + 1] = -(float)v;
    }

    adv_mesh t;
    adv_test_counting n = { 0 };
    adv_allocator alloc = adv_test_counting_allocator(&n);
    assert_int_equal(adv_mesh_split_quads(&t, &m, &(adv_triangulate_desc){ .allocator = &alloc }),
                     ADV_OK);
    assert_int_equal(t.face_count, 1 + 2 + 4);
    assert_int_equal(t.vertex_count, 11); /* vertices kept as they are, unused one included */
    assert_non_null(t.texcoords);
    assert_memory_equal(t.texcoords, m.texcoords, 11 * 2 * sizeof(float));
    for (size_t f = 0; f < t.face_count; f++)
        assert_int_equal(adv_mesh_face_size(&t, f), 3);
    const uint32_t expect[] = { 0, 4, 1, 0, 1, 2, 0, 2, 3, 5, 6, 7, 5, 7, 1, 5, 1, 8, 5, 8, 9 };
    assert_memory_equal(t.indices, expect, sizeof expect);
    /* 0.5 (triangle) + 2 x sqrt(2)/2 (quad's 0-2 triangles) + 6 x 0.433 (unit hexagon). */
    assert_true(fabs(mesh_area(&t) - (0.5 + sqrt(2.0) + 6 * 0.25 * sqrt(3.0))) < 1e-3);
    adv_mesh_deinit(&t);
    assert_true(n.allocs > 0);
    assert_int_equal(n.allocs, n.frees);
    adv_mesh_deinit(&m);

    /* A concave pentagon is not for this function; GLU's adv_mesh_triangulate takes it. */
    const float house[] = { 0, 0, 0, 2, 0, 0, 2, 2, 0, 1, 0.5f, 0, 0, 2, 0 };
    const uint32_t hidx[] = { 0, 1, 2, 3, 4 };
    const uint32_t hoff[] = { 0, 5 };
    make_mesh(&m, house, 5, hidx, hoff, 1, 0);
    adv_test_log_capture();
    adv_test_log_clear();
    assert_int_equal(adv_mesh_split_quads(&t, &m, NULL), ADV_ERR_UNSUPPORTED);
    assert_true(adv_test_log_contains("face 0 (5 vertices) is not convex"));
    assert_null(t.indices);
    adv_mesh_deinit(&t);
    adv_mesh_deinit(&m);
}

/* ---- spheres ------------------------------------------------------------------------------ */

static const adv_sphere_base bases[3] = { ADV_SPHERE_ICOSAHEDRON, ADV_SPHERE_OCTAHEDRON,
                                          ADV_SPHERE_LATLONG };

static size_t expected_vertices(adv_sphere_base b, size_t n)
{
    return b == ADV_SPHERE_ICOSAHEDRON  ? 10 * n * n + 2
           : b == ADV_SPHERE_OCTAHEDRON ? 4 * n * n + 2
                                        : 8 * n * n - 4 * n + 2;
}

static size_t expected_triangles(adv_sphere_base b, size_t n)
{
    return b == ADV_SPHERE_ICOSAHEDRON  ? 20 * n * n
           : b == ADV_SPHERE_OCTAHEDRON ? 8 * n * n
                                        : 16 * n * n - 8 * n;
}

static size_t expected_strips(adv_sphere_base b, size_t n)
{
    return b == ADV_SPHERE_ICOSAHEDRON ? 20 * n : b == ADV_SPHERE_OCTAHEDRON ? 8 * n : 2 * n;
}

/* A triangle rotated so its smallest index comes first (winding kept). */
typedef struct tri {
    uint32_t v[3];
} tri;

static tri canonical(uint32_t a, uint32_t b, uint32_t c)
{
    if (b < a && b < c)
        return (tri){ { b, c, a } };
    if (c < a && c < b)
        return (tri){ { c, a, b } };
    return (tri){ { a, b, c } };
}

static int tri_cmp(const void* x, const void* y)
{
    const tri* a = x;
    const tri* b = y;
    for (int k = 0; k < 3; k++)
        if (a->v[k] != b->v[k])
            return a->v[k] < b->v[k] ? -1 : 1;
    return 0;
}

static int u64_cmp(const void* x, const void* y)
{
    uint64_t a = *(const uint64_t*)x, b = *(const uint64_t*)y;
    return a < b ? -1 : a > b;
}

/* GL's strip rule: triangle k is (k, k+1, k+2), odd ones as (k+1, k, k+2); a restart starts
 * over; triangles repeating an index draw nothing and are skipped. */
static size_t decode_strips(tri* out, const uint32_t* s, size_t count, size_t* strips)
{
    size_t n = 0, start = 0;
    *strips = 0;
    for (size_t i = 0; i <= count; i++) {
        if (i < count && s[i] != ADV_PRIMITIVE_RESTART)
            continue;
        (*strips)++;
        for (size_t k = start; k + 2 < i; k++) {
            uint32_t a = s[k], b = s[k + 1], c = s[k + 2];
            if (a == b || b == c || a == c)
                continue;
            out[n++] = (k - start) & 1 ? canonical(b, a, c) : canonical(a, b, c);
        }
        start = i + 1;
    }
    return n;
}

static void check_sphere_mesh(const adv_mesh* m, float radius)
{
    assert_int_equal(adv_mesh_validate(m, "sphere"), ADV_OK);
    for (size_t v = 0; v < m->vertex_count; v++) {
        const float* p = m->positions + 3 * v;
        const float* q = m->normals + 3 * v;
        double r = sqrt((double)p[0] * p[0] + (double)p[1] * p[1] + (double)p[2] * p[2]);
        assert_true(fabs(r - radius) < 1e-6 * radius);
        for (int k = 0; k < 3; k++)
            assert_true(fabs(q[k] - p[k] / radius) < 1e-6);
        for (size_t w = 0; w < v; w++) /* unique positions: no seams, no duplicates */
            assert_false(memcmp(p, m->positions + 3 * w, 3 * sizeof(float)) == 0);
    }
    /* Closed and consistently wound: every directed edge once and its reverse once, so the
     * sorted directed edges equal the sorted reversed ones; every triangle faces outward. */
    size_t e = 3 * m->face_count;
    uint64_t* fwd = malloc(e * sizeof *fwd);
    uint64_t* rev = malloc(e * sizeof *rev);
    assert_non_null(fwd);
    assert_non_null(rev);
    for (size_t f = 0; f < m->face_count; f++) {
        const uint32_t* t = adv_mesh_face(m, f);
        double nn[3], c[3];
        tri_normal(nn, m->positions + 3 * t[0], m->positions + 3 * t[1], m->positions + 3 * t[2]);
        for (int k = 0; k < 3; k++) {
            c[k] = (double)m->positions[3 * t[0] + k] + m->positions[3 * t[1] + k] +
                   m->positions[3 * t[2] + k];
            uint32_t a = t[k], b = t[(k + 1) % 3];
            fwd[3 * f + k] = (uint64_t)a << 32 | b;
            rev[3 * f + k] = (uint64_t)b << 32 | a;
        }
        assert_true(nn[0] * c[0] + nn[1] * c[1] + nn[2] * c[2] > 0.0);
    }
    qsort(fwd, e, sizeof *fwd, u64_cmp);
    qsort(rev, e, sizeof *rev, u64_cmp);
    for (size_t i = 1; i < e; i++)
        assert_true(fwd[i] != fwd[i - 1]);
    assert_memory_equal(fwd, rev, e * sizeof *fwd);
    free(fwd);
    free(rev);
    /* Euler: V - E + F = 2. */
    assert_int_equal((long)m->vertex_count - (long)(e / 2) + (long)m->face_count, 2);
}

static void test_sphere_meshes(void** state)
{
    (void)state;
    for (int b = 0; b < 3; b++)
        for (uint32_t n = 1; n <= 6; n++) {
            adv_sphere_subdivided_desc d = { .base = bases[b], .frequency = n, .radius = 2.5f };
            adv_mesh m;
            assert_int_equal(adv_sphere_subdivided_mesh(&m, &d), ADV_OK);
            assert_int_equal(m.vertex_count, expected_vertices(bases[b], n));
            assert_int_equal(m.face_count, expected_triangles(bases[b], n));
            check_sphere_mesh(&m, 2.5f);
            adv_mesh_deinit(&m);
        }
    adv_mesh m; /* defaults: icosahedron, n = 4, radius 1 */
    assert_int_equal(adv_sphere_subdivided_mesh(&m, NULL), ADV_OK);
    assert_int_equal(m.vertex_count, 162);
    assert_int_equal(m.face_count, 320);
    check_sphere_mesh(&m, 1.0f);
    adv_mesh_deinit(&m);
}

static void test_sphere_strips(void** state)
{
    (void)state;
    for (int b = 0; b < 3; b++)
        for (uint32_t n = 1; n <= 6; n++) {
            adv_sphere_subdivided_desc d = { .base = bases[b], .frequency = n };
            adv_shape_counts bound = adv_sphere_subdivided_strips_bound(&d);
            float* pos = malloc(bound.vertices * 3 * sizeof(float));
            uint32_t* idx = malloc(bound.indices * sizeof(uint32_t));
            tri* strip_tris = malloc(bound.indices * sizeof(tri));
            assert_non_null(pos);
            assert_non_null(idx);
            assert_non_null(strip_tris);
            adv_shape_buffers dst = { .positions = pos,
                                      .vertex_capacity = bound.vertices,
                                      .indices = idx,
                                      .index_capacity = bound.indices };
            adv_shape_counts got = adv_sphere_subdivided_strips_build(&dst, &d);
            assert_int_equal(got.vertices, bound.vertices);
            assert_int_equal(got.indices, bound.indices);

            adv_mesh m;
            assert_int_equal(adv_sphere_subdivided_mesh(&m, &d), ADV_OK);
            assert_memory_equal(pos, m.positions, m.vertex_count * 3 * sizeof(float));
            size_t strips;
            size_t count = decode_strips(strip_tris, idx, got.indices, &strips);
            assert_int_equal(strips, expected_strips(bases[b], n));
            assert_int_equal(count, m.face_count);
            tri* mesh_tris = malloc(m.face_count * sizeof(tri));
            assert_non_null(mesh_tris);
            for (size_t f = 0; f < m.face_count; f++) {
                const uint32_t* t = adv_mesh_face(&m, f);
                mesh_tris[f] = canonical(t[0], t[1], t[2]);
            }
            /* The same triangles with the same winding (a strip with the wrong parity would
             * reverse every other one). */
            qsort(strip_tris, count, sizeof(tri), tri_cmp);
            qsort(mesh_tris, count, sizeof(tri), tri_cmp);
            assert_memory_equal(strip_tris, mesh_tris, count * sizeof(tri));
            if (bases[b] != ADV_SPHERE_LATLONG) /* no degenerate triangles in the strips */
                assert_int_equal(got.indices - (strips - 1) - 2 * strips, count);
            free(mesh_tris);
            free(pos);
            free(idx);
            free(strip_tris);
            adv_mesh_deinit(&m);
        }
}

/* The course's point: lat-long triangles vary widely in size, subdivided icosahedra hardly.
 * At n = 1 the icosahedron and the octahedron (= lat-long 4 x 2) are regular. With n the
 * lat-long ratio grows about linearly, the octahedron's approaches about 5.2, the
 * icosahedron's about 2: it is the most uniform from n = 2 on. */
static void test_sphere_area_ratio(void** state)
{
    (void)state;
    double prev_latlong = 0.0;
    for (uint32_t n = 1; n <= 8; n++) {
        double ratio[3];
        for (int b = 0; b < 3; b++) {
            adv_mesh m;
            assert_int_equal(
                adv_sphere_subdivided_mesh(
                    &m, &(adv_sphere_subdivided_desc){ .base = bases[b], .frequency = n }),
                ADV_OK);
            adv_area_stats s = adv_mesh_triangle_area_stats(&m);
            assert_int_equal(s.triangles, m.face_count);
            ratio[b] = s.ratio;
            /* The total area approaches the sphere's from below. */
            assert_true(s.mean * (double)s.triangles < 4 * M_PI);
            adv_mesh_deinit(&m);
        }
        double ico = ratio[0], oct = ratio[1], ll = ratio[2];
        if (n == 1) {
            assert_true(fabs(ico - 1.0) < 1e-5 && fabs(oct - 1.0) < 1e-5 && fabs(ll - 1.0) < 1e-5);
        } else {
            assert_true(ico < oct && ico < ll);
            assert_true(ico < 2.0);
            assert_true(ll > prev_latlong);
        }
        prev_latlong = ll;
        if (n == 8)
            assert_true(ll > 5.0 && oct < 4.5);
    }
    /* Larger n: the icosahedron stays below 2, lat-long keeps growing. */
    adv_mesh m;
    assert_int_equal(
        adv_sphere_subdivided_mesh(&m, &(adv_sphere_subdivided_desc){ .frequency = 48 }), ADV_OK);
    assert_true(adv_mesh_triangle_area_stats(&m).ratio < 2.0);
    adv_mesh_deinit(&m);
    assert_int_equal(
        adv_sphere_subdivided_mesh(
            &m, &(adv_sphere_subdivided_desc){ .base = ADV_SPHERE_LATLONG, .frequency = 48 }),
        ADV_OK);
    assert_true(adv_mesh_triangle_area_stats(&m).ratio > 25.0);
    adv_mesh_deinit(&m);
}

static void test_area_stats(void** state)
{
    (void)state;
    /* A 2 x 1 rectangle as one quad face: its fan is two triangles of area 1. */
    const float pos[] = { 0, 0, 0, 2, 0, 0, 2, 1, 0, 0, 1, 0, 0, 0, 0 };
    const uint32_t idx[] = { 0, 1, 2, 3, 0, 1, 4 };
    const uint32_t off[] = { 0, 4, 7 };
    adv_mesh m;
    make_mesh(&m, pos, 5, idx, off, 2, 0);
    m.face_count = 1;
    adv_area_stats s = adv_mesh_triangle_area_stats(&m);
    assert_int_equal(s.triangles, 2);
    assert_true(s.min == 1.0 && s.max == 1.0 && s.mean == 1.0 && s.ratio == 1.0);
    m.face_count = 2; /* plus a degenerate triangle */
    s = adv_mesh_triangle_area_stats(&m);
    assert_int_equal(s.triangles, 3);
    assert_true(s.min == 0.0 && isinf(s.ratio));
    adv_mesh_deinit(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_quad_angle),    cmocka_unit_test(test_quad_area),
        cmocka_unit_test(test_quad_dart),     cmocka_unit_test(test_convex),
        cmocka_unit_test(test_split_mesh),    cmocka_unit_test(test_sphere_meshes),
        cmocka_unit_test(test_sphere_strips), cmocka_unit_test(test_sphere_area_ratio),
        cmocka_unit_test(test_area_stats),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
