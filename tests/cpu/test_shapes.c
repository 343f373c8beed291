/* Shapes: counts, index range, unit normals, outward counter-clockwise winding, closedness,
 * texture coordinates and seams. */
#include "advgl_test.h"

#include <advgl/shapes.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

typedef struct shape {
    float* pos;
    float* nrm;
    float* uv;
    uint32_t* idx;
    adv_shape_counts n;
} shape;

static shape alloc_shape(adv_shape_counts b)
{
    shape s = { malloc(b.vertices * 12), malloc(b.vertices * 12), malloc(b.vertices * 8),
                malloc(b.indices * 4), b };
    assert_non_null(s.pos);
    assert_non_null(s.nrm);
    assert_non_null(s.uv);
    assert_non_null(s.idx);
    return s;
}

static adv_shape_buffers buffers(const shape* s)
{
    return (adv_shape_buffers){ s->pos, s->nrm, s->uv, s->n.vertices, s->idx, s->n.indices };
}

static shape build_torus(const adv_torus_desc* d)
{
    adv_shape_counts b = adv_shape_torus_bound(d);
    shape s = alloc_shape(b);
    adv_shape_buffers dst = buffers(&s);
    s.n = adv_shape_torus_build(&dst, d);
    assert_int_equal(s.n.vertices, b.vertices);
    assert_int_equal(s.n.indices, b.indices);
    return s;
}

static shape build_sphere(const adv_sphere_desc* d)
{
    adv_shape_counts b = adv_shape_sphere_bound(d);
    shape s = alloc_shape(b);
    adv_shape_buffers dst = buffers(&s);
    s.n = adv_shape_sphere_build(&dst, d);
    assert_int_equal(s.n.vertices, b.vertices);
    assert_int_equal(s.n.indices, b.indices);
    return s;
}

static void free_shape(shape* s) { free(s->pos), free(s->nrm), free(s->uv), free(s->idx); }

static void sub3(const float* a, const float* b, double* o)
{
    for (int i = 0; i < 3; i++)
        o[i] = (double)a[i] - b[i];
}

static void test_torus_counts_and_normals(void** st)
{
    (void)st;
    shape s = build_torus(&(adv_torus_desc){ .rings = 12, .sides = 8 });
    assert_int_equal(s.n.vertices, 13 * 9);
    assert_int_equal(s.n.indices, 12 * 8 * 6);
    for (size_t i = 0; i < s.n.indices; i++)
        assert_true(s.idx[i] < s.n.vertices);
    for (size_t v = 0; v < s.n.vertices; v++) {
        const float* n = s.nrm + 3 * v;
        assert_float_equal(sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-5);
        /* The normal points from the tube's centre circle to the vertex. */
        const float* p = s.pos + 3 * v;
        double len = sqrt((double)p[0] * p[0] + (double)p[2] * p[2]);
        double c[3] = { p[0] / len, 0, p[2] / len }; /* major radius 1 */
        double d[3] = { p[0] - c[0], p[1], p[2] - c[2] };
        assert_float_equal(d[0] * n[0] + d[1] * n[1] + d[2] * n[2], 0.4, 1e-5);
    }
    free_shape(&s);
}

static void test_torus_winding_outward(void** st)
{
    (void)st;
    shape s = build_torus(NULL);
    for (size_t t = 0; t < s.n.indices; t += 3) {
        const uint32_t* tri = s.idx + t;
        double e1[3], e2[3];
        sub3(s.pos + 3 * tri[1], s.pos + 3 * tri[0], e1);
        sub3(s.pos + 3 * tri[2], s.pos + 3 * tri[0], e2);
        double cr[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                         e1[0] * e2[1] - e1[1] * e2[0] };
        const float* n = s.nrm + 3 * tri[0];
        assert_true(cr[0] * n[0] + cr[1] * n[1] + cr[2] * n[2] > 0.0);
    }
    free_shape(&s);
}

/* Closed surface: with seam vertices merged by position, every edge is used exactly twice,
 * once in each direction. */
static void assert_closed(const shape* s)
{
    uint32_t* canon = malloc(s->n.vertices * sizeof *canon);
    assert_non_null(canon);
    for (size_t v = 0; v < s->n.vertices; v++) {
        canon[v] = (uint32_t)v;
        for (size_t w = 0; w < v; w++)
            if (memcmp(s->pos + 3 * v, s->pos + 3 * w, 12) == 0) {
                canon[v] = (uint32_t)w;
                break;
            }
    }
    size_t tris = s->n.indices / 3;
    for (size_t t = 0; t < tris; t++) {
        for (int e = 0; e < 3; e++) {
            uint32_t a = canon[s->idx[3 * t + e]], b = canon[s->idx[3 * t + (e + 1) % 3]];
            int forward = 0, backward = 0;
            for (size_t u = 0; u < tris; u++)
                for (int f = 0; f < 3; f++) {
                    uint32_t c = canon[s->idx[3 * u + f]];
                    uint32_t d = canon[s->idx[3 * u + (f + 1) % 3]];
                    forward += c == a && d == b;
                    backward += c == b && d == a;
                }
            assert_int_equal(forward, 1);
            assert_int_equal(backward, 1);
        }
    }
    free(canon);
}

static void test_torus_closed(void** st)
{
    (void)st;
    shape s = build_torus(&(adv_torus_desc){ .rings = 10, .sides = 7 });
    assert_closed(&s);
    free_shape(&s);
}

static void test_sphere_counts_and_normals(void** st)
{
    (void)st;
    const float r = 2.5f;
    shape s = build_sphere(&(adv_sphere_desc){ .radius = r, .slices = 12, .stacks = 7 });
    /* 12 vertices at each pole, 6 rings of 13. */
    assert_int_equal(s.n.vertices, 2 * 12 + 6 * 13);
    /* A cap triangle per slice at each pole, two per quad in the 5 bands between. */
    assert_int_equal(s.n.indices, 3 * (2 * 12 + 2 * 12 * 5));
    for (size_t i = 0; i < s.n.indices; i++)
        assert_true(s.idx[i] < s.n.vertices);
    for (size_t v = 0; v < s.n.vertices; v++) {
        const float* n = s.nrm + 3 * v;
        const float* p = s.pos + 3 * v;
        assert_float_equal(sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-6);
        assert_float_equal(sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), r, 1e-5);
        for (int k = 0; k < 3; k++) /* radial */
            assert_float_equal(n[k], p[k] / r, 1e-6);
    }
    free_shape(&s);
}

/* Every triangle winds counter-clockwise seen from outside, and none is degenerate. */
static void test_sphere_winding_outward(void** st)
{
    (void)st;
    shape s = build_sphere(NULL);
    assert_int_equal(s.n.indices, 6 * 32 * 15); /* defaults: 32 slices, 16 stacks */
    for (size_t t = 0; t < s.n.indices; t += 3) {
        const uint32_t* tri = s.idx + t;
        double e1[3], e2[3], centroid[3] = { 0, 0, 0 };
        sub3(s.pos + 3 * tri[1], s.pos + 3 * tri[0], e1);
        sub3(s.pos + 3 * tri[2], s.pos + 3 * tri[0], e2);
        double cr[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                         e1[0] * e2[1] - e1[1] * e2[0] };
        for (int k = 0; k < 3; k++)
            for (int c = 0; c < 3; c++)
                centroid[c] += s.pos[3 * tri[k] + c] / 3.0;
        double area2 = sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
        assert_true(area2 > 1e-6);
        assert_true(cr[0] * centroid[0] + cr[1] * centroid[1] + cr[2] * centroid[2] > 0.0);
    }
    free_shape(&s);
}

static void test_sphere_closed(void** st)
{
    (void)st;
    shape s = build_sphere(&(adv_sphere_desc){ .slices = 9, .stacks = 6 });
    assert_closed(&s);
    free_shape(&s);
    /* The smallest sphere: a triangular bipyramid. */
    s = build_sphere(&(adv_sphere_desc){ .slices = 3, .stacks = 2 });
    assert_int_equal(s.n.vertices, 2 * 3 + 4);
    assert_int_equal(s.n.indices, 6 * 3);
    assert_closed(&s);
    free_shape(&s);
}

/* s around from +x counter-clockwise seen from +y, t from the south pole (0) to the north
 * pole (1); the seam and the poles duplicate vertices with bit-identical positions. */
static void test_sphere_texcoords_and_seams(void** st)
{
    (void)st;
    const uint32_t slices = 10, stacks = 5;
    shape s = build_sphere(&(adv_sphere_desc){ .slices = slices, .stacks = stacks });
    for (size_t v = 0; v < s.n.vertices; v++) {
        const float* p = s.pos + 3 * v;
        float u = s.uv[2 * v], t = s.uv[2 * v + 1];
        assert_true(u >= 0.0f && u <= 1.0f);
        assert_float_equal(t, acos(-p[1]) / M_PI, 1e-6);
        if (t > 0.0f && t < 1.0f && u > 0.0f && u < 1.0f) {
            double a = atan2(-p[2], p[0]);
            assert_float_equal(u, (a < 0 ? a + 2 * M_PI : a) / (2 * M_PI), 1e-6);
        }
    }
    for (uint32_t i = 0; i < slices; i++) {
        size_t south = i, north = s.n.vertices - slices + i;
        assert_true(s.uv[2 * south + 1] == 0.0f && s.uv[2 * north + 1] == 1.0f);
        assert_memory_equal(s.pos + 3 * south, s.pos, 12);
        assert_memory_equal(s.pos + 3 * north, s.pos + 3 * (s.n.vertices - slices), 12);
    }
    for (uint32_t j = 0; j + 1 < stacks; j++) {
        size_t first = slices + (size_t)j * (slices + 1), last = first + slices;
        assert_memory_equal(s.pos + 3 * first, s.pos + 3 * last, 12);
        assert_memory_equal(s.nrm + 3 * first, s.nrm + 3 * last, 12);
        assert_true(s.uv[2 * first] == 0.0f && s.uv[2 * last] == 1.0f);
    }
    free_shape(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_torus_counts_and_normals),
        cmocka_unit_test(test_torus_winding_outward),
        cmocka_unit_test(test_torus_closed),
        cmocka_unit_test(test_sphere_counts_and_normals),
        cmocka_unit_test(test_sphere_winding_outward),
        cmocka_unit_test(test_sphere_closed),
        cmocka_unit_test(test_sphere_texcoords_and_seams),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
