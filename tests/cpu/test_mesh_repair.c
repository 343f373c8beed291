/* Cracks (course 3.1): welding by a tolerance relative to the model's size, with and without
 * attributes; collapsed faces; T-junctions found and stitched shut; boundary, non-manifold,
 * misoriented and degenerate counts on designed meshes; open seams of a cylinder and a
 * sphere; components and closedness. */
#include "advgl_test.h"

#include <advgl/mesh_repair.h>
#include <advgl/shapes.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- building meshes -------------------------------------------------------------------- */

/* A mesh of nf faces of n vertices each from flat arrays (normals may be NULL). */
static adv_mesh make_mesh(const float* pos, const float* nrm, size_t nv, const uint32_t* idx,
                          size_t nf, uint32_t n)
{
    adv_mesh m;
    assert_int_equal(adv_mesh_init(&m, nv, nrm ? ADV_MESH_NORMALS : 0u, nf, nf * n, NULL), ADV_OK);
    memcpy(m.positions, pos, nv * 3 * sizeof(float));
    if (nrm)
        memcpy(m.normals, nrm, nv * 3 * sizeof(float));
    memcpy(m.indices, idx, nf * n * sizeof(uint32_t));
    adv_mesh_set_uniform_faces(&m, n);
    return m;
}

/* Corner c of the box [0,s]^3 is (c&1, c>>1&1, c>>2&1) * s. Faces counter-clockwise from
 * outside: -x +x -y +y -z +z. */
static const uint32_t cube_quads[6][4] = { { 0, 4, 6, 2 }, { 1, 3, 7, 5 }, { 0, 1, 5, 4 },
                                           { 2, 6, 7, 3 }, { 0, 2, 3, 1 }, { 4, 5, 7, 6 } };
static const float cube_normals[6][3] = { { -1, 0, 0 }, { 1, 0, 0 },  { 0, -1, 0 },
                                          { 0, 1, 0 },  { 0, 0, -1 }, { 0, 0, 1 } };

static void corner(uint32_t c, float s, float* p)
{
    p[0] = (float)(c & 1) * s, p[1] = (float)(c >> 1 & 1) * s, p[2] = (float)(c >> 2 & 1) * s;
}

/* The cube as GL wants it for flat shading: 24 vertices, each face its own 4 with its normal
 * (or one shared normal when same_normals). */
static adv_mesh cube24(float s, bool same_normals)
{
    float pos[24 * 3], nrm[24 * 3];
    uint32_t idx[24];
    for (uint32_t f = 0; f < 6; f++)
        for (uint32_t k = 0; k < 4; k++) {
            uint32_t v = 4 * f + k;
            corner(cube_quads[f][k], s, pos + 3 * v);
            memcpy(nrm + 3 * v, same_normals ? cube_normals[0] : cube_normals[f], 12);
            idx[v] = v;
        }
    return make_mesh(pos, nrm, 24, idx, 6, 4);
}

/* The 8-vertex cube. */
static adv_mesh cube8(float s, float dx)
{
    float pos[8 * 3];
    for (uint32_t c = 0; c < 8; c++) {
        corner(c, s, pos + 3 * c);
        pos[3 * c] += dx;
    }
    return make_mesh(pos, NULL, 8, &cube_quads[0][0], 6, 4);
}

static adv_mesh weld(const adv_mesh* m, bool positions_only)
{
    adv_mesh out;
    assert_int_equal(
        adv_mesh_weld(&out, m, &(adv_mesh_weld_desc){ .positions_only = positions_only }, NULL),
        ADV_OK);
    return out;
}

static adv_mesh_check_report check(const adv_mesh* m)
{
    adv_mesh_check_report r = { 0 };
    assert_int_equal(adv_mesh_check(m, NULL, &r), ADV_OK);
    return r;
}

/* Append mesh b's faces and vertices to a (a new mesh; both freed). */
static adv_mesh join(adv_mesh* a, adv_mesh* b)
{
    size_t na = a->face_offsets[a->face_count], nb = b->face_offsets[b->face_count];
    adv_mesh m;
    assert_int_equal(adv_mesh_init(&m, a->vertex_count + b->vertex_count, 0,
                                   a->face_count + b->face_count, na + nb, NULL),
                     ADV_OK);
    memcpy(m.positions, a->positions, a->vertex_count * 12);
    memcpy(m.positions + 3 * a->vertex_count, b->positions, b->vertex_count * 12);
    memcpy(m.indices, a->indices, na * 4);
    for (size_t i = 0; i < nb; i++)
        m.indices[na + i] = b->indices[i] + (uint32_t)a->vertex_count;
    memcpy(m.face_offsets, a->face_offsets, (a->face_count + 1) * 4);
    for (size_t f = 1; f <= b->face_count; f++)
        m.face_offsets[a->face_count + f] = b->face_offsets[f] + (uint32_t)na;
    adv_mesh_deinit(a);
    adv_mesh_deinit(b);
    return m;
}

static double face_area_z(const adv_mesh* m, size_t f) /* signed, projected on z */
{
    const uint32_t* idx = adv_mesh_face(m, f);
    uint32_t n = adv_mesh_face_size(m, f);
    double a = 0.0;
    for (uint32_t k = 0; k < n; k++) {
        const float* p = m->positions + 3 * idx[k];
        const float* q = m->positions + 3 * idx[(k + 1) % n];
        a += (double)p[0] * q[1] - (double)q[0] * p[1];
    }
    return 0.5 * a;
}

/* ---- weld ------------------------------------------------------------------------------- */

static void test_weld_cube_positions_only(void** st)
{
    (void)st;
    adv_mesh m = cube24(1.0f, false);
    uint32_t remap[24];
    adv_mesh_weld_report r = { .remap = remap };
    adv_mesh out;
    assert_int_equal(adv_mesh_weld(&out, &m, &(adv_mesh_weld_desc){ .positions_only = true }, &r),
                     ADV_OK);
    assert_int_equal(out.vertex_count, 8);
    assert_int_equal(r.vertices_merged, 16);
    assert_int_equal(r.faces_dropped + r.faces_shrunk + r.faces_pinched, 0);
    assert_int_equal(out.face_count, 6);
    assert_non_null(out.normals); /* kept: the first vertex's at each corner wins */
    for (size_t v = 0; v < 24; v++) {
        assert_true(remap[v] < 8);
        assert_memory_equal(out.positions + 3 * remap[v], m.positions + 3 * v, 12);
    }
    /* Face -x comes first, so corner 0's normal is -x's. */
    assert_memory_equal(out.normals + 3 * remap[0], cube_normals[0], 12);
    adv_mesh_check_report c = check(&out);
    assert_int_equal(c.boundary_edge_count, 0);
    assert_int_equal(c.nonmanifold_edge_count, 0);
    assert_int_equal(c.edge_count, 12);
    assert_int_equal(c.component_count, 1);
    assert_int_equal(c.closed_component_count, 1);
    /* Unwelded, the same cube is six open quads. */
    c = check(&m);
    assert_int_equal(c.boundary_edge_count, 24);
    assert_int_equal(c.component_count, 6);
    assert_int_equal(c.closed_component_count, 0);
    assert_int_equal(c.seam_edge_count, 24); /* every edge has a coincident partner */
    adv_mesh_deinit(&out);
    adv_mesh_deinit(&m);
}

static void test_weld_cube_attributes(void** st)
{
    (void)st;
    adv_mesh m = cube24(1.0f, false);
    adv_mesh_weld_report r = { 0 };
    adv_mesh out;
    assert_int_equal(adv_mesh_weld(&out, &m, NULL, &r), ADV_OK);
    assert_int_equal(out.vertex_count, 24); /* three normals at each corner: a hard edge */
    assert_int_equal(r.vertices_merged, 0);
    adv_mesh_deinit(&out);
    adv_mesh_deinit(&m);
    /* The same cube with one normal everywhere welds to 8 even comparing attributes. */
    m = cube24(1.0f, true);
    assert_int_equal(adv_mesh_weld(&out, &m, NULL, &r), ADV_OK);
    assert_int_equal(out.vertex_count, 8);
    adv_mesh_deinit(&out);
    /* A normal differing by less than the attribute tolerance still merges; more does not. */
    m.normals[3 * 5] += 0.5e-5f;
    assert_int_equal(adv_mesh_weld(&out, &m, NULL, &r), ADV_OK);
    assert_int_equal(out.vertex_count, 8);
    adv_mesh_deinit(&out);
    m.normals[3 * 5] += 1e-3f;
    assert_int_equal(adv_mesh_weld(&out, &m, NULL, &r), ADV_OK);
    assert_int_equal(out.vertex_count, 9);
    adv_mesh_deinit(&out);
    adv_mesh_deinit(&m);
}

/* Jitter every vertex by `jitter` of the model's size along a fixed pseudo-random direction. */
static void jitter(adv_mesh* m, double amount)
{
    double size = adv_mesh_size(m);
    uint32_t s = 12345u;
    for (size_t i = 0; i < 3 * m->vertex_count; i++) {
        s = s * 1664525u + 1013904223u;
        double u = (double)(s >> 8) / 16777216.0 * 2.0 - 1.0; /* [-1, 1) */
        m->positions[i] = (float)(m->positions[i] + u * amount * size / sqrt(3.0));
    }
}

static void test_weld_relative_tolerance(void** st)
{
    (void)st;
    const float scales[] = { 1.0f, 1e6f, 1e-4f };
    for (int i = 0; i < 3; i++) {
        adv_mesh m = cube24(scales[i], false);
        adv_mesh out = weld(&m, true);
        assert_int_equal(out.vertex_count, 8);
        adv_mesh_deinit(&out);
        /* Jitter of 1e-7 of the size (below the default 1e-6, also after float rounding at
         * 1e6) still welds to 8; 1e-4 does not weld at all. */
        adv_mesh_deinit(&m);
        m = cube24(scales[i], false);
        jitter(&m, 1e-7);
        out = weld(&m, true);
        assert_int_equal(out.vertex_count, 8);
        adv_mesh_deinit(&out);
        adv_mesh_deinit(&m);
        m = cube24(scales[i], false);
        jitter(&m, 1e-4);
        out = weld(&m, true);
        assert_int_equal(out.vertex_count, 24);
        adv_mesh_deinit(&out);
        /* A larger relative tolerance welds it again. */
        assert_int_equal(
            adv_mesh_weld(&out, &m,
                          &(adv_mesh_weld_desc){ .positions_only = true, .tolerance = 1e-3f },
                          NULL),
            ADV_OK);
        assert_int_equal(out.vertex_count, 8);
        adv_mesh_deinit(&out);
        adv_mesh_deinit(&m);
    }
}

static void test_weld_exact(void** st)
{
    (void)st;
    adv_mesh m = cube24(1.0f, false);
    m.positions[3 * 7 + 1] = nextafterf(m.positions[3 * 7 + 1], 2.0f); /* one ulp off */
    adv_mesh out;
    assert_int_equal(adv_mesh_weld(&out, &m,
                                   &(adv_mesh_weld_desc){ .positions_only = true, .tolerance = -1 },
                                   NULL),
                     ADV_OK);
    assert_int_equal(out.vertex_count, 9);
    adv_mesh_deinit(&out);
    out = weld(&m, true); /* the default tolerance absorbs it */
    assert_int_equal(out.vertex_count, 8);
    adv_mesh_deinit(&out);
    adv_mesh_deinit(&m);
}

/* Faces whose vertices merge: a quad with one edge collapsed becomes a triangle, a triangle
 * with two corners together is dropped, a hexagon folded at one vertex is pinched. */
static void test_weld_collapsing_faces(void** st)
{
    (void)st;
    const float pos[] = {
        0, 0, 0, 1, 0, 0, 1,     1, 0, 1, 1, 1e-9f, /* quad: 2 and 3 coincide */
        0, 0, 5, 1, 0, 5, 1e-9f, 0, 5,              /* triangle: 4 and 6 coincide */
        5, 0, 0, 6, 0, 0, 7,     1, 0, 6, 2, 0,     5.5f, 1, 0, 6, 0, 1e-9f /* hexagon: 8 ~ 12 */
    };
    const uint32_t idx[] = { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12 };
    adv_mesh m;
    assert_int_equal(adv_mesh_init(&m, 13, 0, 3, 13, NULL), ADV_OK);
    memcpy(m.positions, pos, sizeof pos);
    memcpy(m.indices, idx, sizeof idx);
    m.face_offsets[1] = 4, m.face_offsets[2] = 7, m.face_offsets[3] = 13;
    uint32_t dropped[4] = { 99, 99, 99, 99 };
    adv_mesh_weld_report r = { .dropped_faces = dropped, .dropped_faces_capacity = 4 };
    adv_mesh out;
    assert_int_equal(adv_mesh_weld(&out, &m, &(adv_mesh_weld_desc){ .positions_only = true }, &r),
                     ADV_OK);
    assert_int_equal(r.vertices_merged, 3);
    assert_int_equal(r.faces_dropped, 1);
    assert_int_equal(dropped[0], 1);
    assert_int_equal(dropped[1], 99);
    assert_int_equal(r.faces_shrunk, 1);
    assert_int_equal(r.faces_pinched, 1);
    assert_int_equal(out.face_count, 2);
    assert_int_equal(adv_mesh_face_size(&out, 0), 3);
    assert_int_equal(adv_mesh_face_size(&out, 1), 6);
    adv_mesh_check_report c = check(&out);
    assert_int_equal(c.degenerate_face_count, 1); /* the pinched hexagon */
    adv_mesh_deinit(&out);
    adv_mesh_deinit(&m);
}

static void test_weld_allocator(void** st)
{
    (void)st;
    adv_test_counting n = { 0 };
    adv_allocator a = adv_test_counting_allocator(&n);
    adv_mesh m = cube24(1.0f, false);
    adv_mesh out;
    assert_int_equal(adv_mesh_weld(&out, &m,
                                   &(adv_mesh_weld_desc){ .positions_only = true, .allocator = &a },
                                   NULL),
                     ADV_OK);
    assert_true(out.allocator == &a);
    adv_mesh_check_report r = { 0 };
    assert_int_equal(adv_mesh_check(&out, &(adv_mesh_check_desc){ .allocator = &a }, &r), ADV_OK);
    adv_mesh fixed;
    assert_int_equal(
        adv_mesh_fix_tjunctions(&fixed, &out, &(adv_mesh_tjunction_desc){ .allocator = &a }, NULL),
        ADV_OK);
    adv_mesh_deinit(&fixed);
    adv_mesh_deinit(&out);
    assert_true(n.allocs > 10);
    assert_int_equal(n.allocs, n.frees);
    adv_mesh_deinit(&m);
}

/* ---- T-junctions ------------------------------------------------------------------------ */

/* A big quad [0,2]x[0,1] under two small quads [0,1]x[1,2] and [1,2]x[1,2] (figure 1): the
 * small quads' shared corner (1,1) lies inside the big quad's top edge. */
static adv_mesh big_and_two_small(float s)
{
    const float pos[] = { 0, 0, 0, 2, 0, 0, 2, 1, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0, 1, 2, 0, 2, 2, 0 };
    const uint32_t idx[] = { 0, 1, 2, 3, 3, 4, 6, 5, 4, 2, 7, 6 };
    adv_mesh m = make_mesh(pos, NULL, 8, idx, 3, 4);
    for (size_t i = 0; i < 24; i++)
        m.positions[i] *= s;
    return m;
}

static void test_tjunction_detect(void** st)
{
    (void)st;
    const float scales[] = { 1.0f, 1e6f, 3e-5f };
    for (int i = 0; i < 3; i++) {
        adv_mesh m = big_and_two_small(scales[i]);
        adv_mesh_tjunction tj[4];
        adv_mesh_component_info comp[4];
        adv_mesh_check_report r = {
            .tjunctions = tj, .tjunctions_capacity = 4, .components = comp, .components_capacity = 4
        };
        assert_int_equal(adv_mesh_check(&m, NULL, &r), ADV_OK);
        assert_int_equal(r.tjunction_count, 1);
        assert_int_equal(tj[0].vertex, 4);
        assert_int_equal(tj[0].v0, 2);
        assert_int_equal(tj[0].v1, 3);
        assert_int_equal(tj[0].face, 0);
        assert_float_equal(tj[0].t, 0.5, 1e-6);
        assert_int_equal(r.boundary_edge_count, 10);
        assert_int_equal(r.nonmanifold_edge_count, 0);
        assert_int_equal(r.component_count, 2); /* the crack separates them */
        assert_int_equal(comp[0].face_count, 1);
        assert_int_equal(comp[1].face_count, 2);
        assert_int_equal(comp[1].first_face, 1);
        assert_false(comp[0].closed || comp[1].closed);

        adv_mesh fixed;
        adv_mesh_tjunction_report fr;
        assert_int_equal(adv_mesh_fix_tjunctions(&fixed, &m, NULL, &fr), ADV_OK);
        assert_int_equal(fr.tjunctions_fixed, 1);
        assert_int_equal(fr.edges_split, 1);
        assert_int_equal(fr.faces_extended, 1); /* the big quad is now a pentagon */
        assert_int_equal(fr.faces_split + fr.vertices_added, 0);
        assert_int_equal(fixed.vertex_count, 8);
        const uint32_t pentagon[] = { 0, 1, 2, 4, 3 };
        assert_int_equal(adv_mesh_face_size(&fixed, 0), 5);
        assert_memory_equal(adv_mesh_face(&fixed, 0), pentagon, sizeof pentagon);
        assert_true(face_area_z(&fixed, 0) > 0.0); /* winding kept */
        r = check(&fixed);
        assert_int_equal(r.tjunction_count, 0);
        assert_int_equal(r.boundary_edge_count, 7);
        assert_int_equal(r.component_count, 1);
        adv_mesh_deinit(&fixed);
        adv_mesh_deinit(&m);
    }
}

/* A vertex off the edge by more than the tolerance, or at an end, is no T-junction. */
static void test_tjunction_tolerance(void** st)
{
    (void)st;
    adv_mesh m = big_and_two_small(1.0f);
    float size = adv_mesh_size(&m);
    m.positions[3 * 4 + 1] = 1.0f + 0.5e-6f * size; /* within 1e-6 of the size */
    assert_int_equal(check(&m).tjunction_count, 1);
    m.positions[3 * 4 + 1] = 1.0f + 1e-5f * size;
    assert_int_equal(check(&m).tjunction_count, 0);
    adv_mesh_check_report r = { 0 };
    assert_int_equal(adv_mesh_check(&m, &(adv_mesh_check_desc){ .tolerance = 1e-4f }, &r), ADV_OK);
    assert_int_equal(r.tjunction_count, 1);
    adv_mesh_deinit(&m);
}

/* The box [0,2]^3, faces as separate quads (24 + 4 vertices, per-face normals), with its top
 * split into two quads at x = 1: their corners (1,0,2) and (1,2,2) are T-vertices on the -y
 * and +y faces' top edges. Closed but for those two cracks. triangles: each quad split. */
static adv_mesh cracked_box(bool triangles)
{
    float pos[28 * 3], nrm[28 * 3];
    uint32_t quads[7][4];
    uint32_t nv = 0;
    for (uint32_t f = 0; f < 6; f++) {
        if (f == 5)
            continue;
        for (uint32_t k = 0; k < 4; k++) {
            corner(cube_quads[f][k], 2.0f, pos + 3 * nv);
            memcpy(nrm + 3 * nv, cube_normals[f], 12);
            quads[f < 5 ? f : 0][k] = nv++;
        }
    }
    const float top[2][4][3] = { { { 0, 0, 2 }, { 1, 0, 2 }, { 1, 2, 2 }, { 0, 2, 2 } },
                                 { { 1, 0, 2 }, { 2, 0, 2 }, { 2, 2, 2 }, { 1, 2, 2 } } };
    for (uint32_t q = 0; q < 2; q++)
        for (uint32_t k = 0; k < 4; k++) {
            memcpy(pos + 3 * nv, top[q][k], 12);
            memcpy(nrm + 3 * nv, cube_normals[5], 12);
            quads[5 + q][k] = nv++;
        }
    if (!triangles)
        return make_mesh(pos, nrm, nv, &quads[0][0], 7, 4);
    uint32_t tris[14][3];
    for (int q = 0; q < 7; q++) {
        const uint32_t* v = quads[q];
        tris[2 * q][0] = v[0], tris[2 * q][1] = v[1], tris[2 * q][2] = v[2];
        tris[2 * q + 1][0] = v[0], tris[2 * q + 1][1] = v[2], tris[2 * q + 1][2] = v[3];
    }
    return make_mesh(pos, nrm, nv, &tris[0][0], 14, 3);
}

static void assert_outward_box(const adv_mesh* m)
{
    /* Every face's normal points away from the box centre (1,1,1), and the faces' areas add
     * up to the box's surface. */
    double area = 0.0;
    for (size_t f = 0; f < m->face_count; f++) {
        const uint32_t* idx = adv_mesh_face(m, f);
        uint32_t n = adv_mesh_face_size(m, f);
        double nr[3] = { 0, 0, 0 }, c[3] = { 0, 0, 0 };
        for (uint32_t k = 0; k < n; k++) {
            const float* p = m->positions + 3 * idx[k];
            const float* q = m->positions + 3 * idx[(k + 1) % n];
            nr[0] += ((double)p[1] - q[1]) * ((double)p[2] + q[2]);
            nr[1] += ((double)p[2] - q[2]) * ((double)p[0] + q[0]);
            nr[2] += ((double)p[0] - q[0]) * ((double)p[1] + q[1]);
            for (int i = 0; i < 3; i++)
                c[i] += p[i] / n;
        }
        double len = sqrt(nr[0] * nr[0] + nr[1] * nr[1] + nr[2] * nr[2]);
        assert_true(len > 1e-6);
        assert_true(nr[0] * (c[0] - 1) + nr[1] * (c[1] - 1) + nr[2] * (c[2] - 1) > 0.0);
        area += 0.5 * len;
    }
    assert_float_equal(area, 24.0, 1e-5);
}

static void test_tjunction_repair_closes_box(void** st)
{
    (void)st;
    for (int tri = 0; tri < 2; tri++) {
        adv_mesh m = cracked_box(tri);
        adv_mesh w = weld(&m, true);
        assert_int_equal(w.vertex_count, 10);
        adv_mesh_tjunction tj[4];
        adv_mesh_check_report r = { .tjunctions = tj, .tjunctions_capacity = 4 };
        assert_int_equal(adv_mesh_check(&w, NULL, &r), ADV_OK);
        assert_int_equal(r.tjunction_count, 2);
        assert_int_equal(r.boundary_edge_count, 6); /* each crack: the long edge, two short */
        assert_int_equal(r.closed_component_count, 0);
        assert_int_equal(r.seam_edge_count, 0); /* no coincident pair: a T, not a seam */
        for (int i = 0; i < 2; i++)
            assert_float_equal(tj[i].t, 0.5, 1e-6);

        adv_mesh fixed;
        adv_mesh_tjunction_report fr;
        assert_int_equal(adv_mesh_fix_tjunctions(&fixed, &w, NULL, &fr), ADV_OK);
        assert_int_equal(fr.tjunctions_fixed, 2);
        assert_int_equal(fr.vertices_added, 0); /* SHARE: the T-vertex itself */
        if (tri) {
            assert_int_equal(fr.faces_split, 2);
            assert_int_equal(fixed.face_count, 16);
            for (size_t f = 0; f < fixed.face_count; f++)
                assert_int_equal(adv_mesh_face_size(&fixed, f), 3);
        } else {
            assert_int_equal(fr.faces_extended, 2);
            assert_int_equal(fixed.face_count, 7);
        }
        r = check(&fixed);
        assert_int_equal(r.tjunction_count, 0);
        assert_int_equal(r.boundary_edge_count, 0);
        assert_int_equal(r.nonmanifold_edge_count, 0);
        assert_int_equal(r.degenerate_face_count, 0);
        assert_int_equal(r.component_count, 1);
        assert_int_equal(r.closed_component_count, 1);
        assert_outward_box(&fixed);
        adv_mesh_deinit(&fixed);
        adv_mesh_deinit(&w);
        adv_mesh_deinit(&m);
    }
}

/* Where the T-vertex's attributes differ from the big face's (a hard edge), MATCH inserts a
 * new vertex at its exact position with the big face's interpolated normal; SHARE (the
 * default) inserts the T-vertex itself. */
static void test_tjunction_attributes(void** st)
{
    (void)st;
    adv_mesh m = cracked_box(false);
    adv_mesh w = weld(&m, false); /* by attributes: 4 vertices per face stay apart */
    assert_int_equal(check(&w).tjunction_count, 2);
    adv_mesh fixed;
    adv_mesh_tjunction_report fr;
    assert_int_equal(
        adv_mesh_fix_tjunctions(&fixed, &w,
                                &(adv_mesh_tjunction_desc){ .vertex = ADV_TJUNCTION_MATCH }, &fr),
        ADV_OK);
    assert_int_equal(fr.tjunctions_fixed, 2);
    assert_int_equal(fr.vertices_added, 2);
    assert_int_equal(fixed.vertex_count, w.vertex_count + 2);
    for (uint32_t v = (uint32_t)w.vertex_count; v < fixed.vertex_count; v++) {
        const float* p = fixed.positions + 3 * v;
        assert_true(p[0] == 1.0f && p[2] == 2.0f && (p[1] == 0.0f || p[1] == 2.0f));
        const float* n = fixed.normals + 3 * v; /* the side face's normal, not the top's */
        assert_float_equal(n[1], p[1] == 0.0f ? -1.0 : 1.0, 1e-6);
        assert_float_equal(n[2], 0.0, 1e-6);
    }
    /* Welded by position afterwards, the box is closed. */
    adv_mesh closed = weld(&fixed, true);
    adv_mesh_check_report r = check(&closed);
    assert_int_equal(r.boundary_edge_count, 0);
    assert_int_equal(r.closed_component_count, 1);
    adv_mesh_deinit(&closed);
    adv_mesh_deinit(&fixed);
    assert_int_equal(adv_mesh_fix_tjunctions(&fixed, &w, NULL, &fr), ADV_OK); /* SHARE */
    assert_int_equal(fr.vertices_added, 0);
    assert_int_equal(fixed.vertex_count, w.vertex_count);
    adv_mesh_deinit(&fixed);
    adv_mesh_deinit(&w);
    adv_mesh_deinit(&m);
}

/* T-vertices on two edges of one triangle: a fan around a new centroid vertex. */
static void test_tjunction_centroid_fan(void** st)
{
    (void)st;
    const float pos[] = { 0, 0,  0, 4, 0, 0, 0,  4, 0, 2,  0, 0, 3, -1, 0,
                          1, -1, 0, 0, 2, 0, -1, 1, 0, -1, 3, 0, 1, 0,  0 };
    /* Big triangle; one below its bottom edge with a corner at (2,0); one left of its left
     * edge with a corner at (0,2); a second T at (1,0) on the bottom edge. */
    const uint32_t idx[] = { 0, 1, 2, 3, 5, 4, 6, 8, 7, 9, 5, 3 };
    adv_mesh m = make_mesh(pos, NULL, 10, idx, 4, 3);
    adv_mesh_check_report r = check(&m);
    assert_int_equal(r.tjunction_count, 3);
    adv_mesh fixed;
    adv_mesh_tjunction_report fr;
    assert_int_equal(adv_mesh_fix_tjunctions(&fixed, &m, NULL, &fr), ADV_OK);
    assert_int_equal(fr.tjunctions_fixed, 3);
    assert_int_equal(fr.edges_split, 2);
    assert_int_equal(fr.faces_split, 1);
    assert_int_equal(fr.vertices_added, 1);
    assert_int_equal(fixed.face_count, 3 + 6); /* the polygon had 3 + 3 vertices */
    const float* c = fixed.positions + 3 * 10;
    assert_float_equal(c[0], 4.0 / 3.0, 1e-6);
    assert_float_equal(c[1], 4.0 / 3.0, 1e-6);
    double area = 0.0;
    for (size_t f = 0; f < 6; f++) {
        double a = face_area_z(&fixed, f);
        assert_true(a > 0.0); /* counter-clockwise like the original */
        area += a;
    }
    assert_float_equal(area, 8.0, 1e-5);
    assert_int_equal(check(&fixed).tjunction_count, 0);
    adv_mesh_deinit(&fixed);
    adv_mesh_deinit(&m);
}

/* ---- edges, faces, components ----------------------------------------------------------- */

static void test_check_counts(void** st)
{
    (void)st;
    /* One quad: four boundary edges, one open component. */
    const float quad[] = { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 };
    const uint32_t q[] = { 0, 1, 2, 3 };
    adv_mesh m = make_mesh(quad, NULL, 4, q, 1, 4);
    adv_mesh_edge_info be[8];
    adv_mesh_check_report r = { .boundary_edges = be, .boundary_edges_capacity = 2 };
    assert_int_equal(adv_mesh_check(&m, NULL, &r), ADV_OK);
    assert_int_equal(r.edge_count, 4);
    assert_int_equal(r.boundary_edge_count, 4); /* the total, though only 2 were listed */
    assert_int_equal(be[0].v0, 0);
    assert_int_equal(be[0].v1, 1);
    assert_int_equal(be[0].use_count, 1);
    assert_int_equal(be[0].forward_count, 1);
    assert_int_equal(be[1].v0, 0);
    assert_int_equal(be[1].v1, 3);
    assert_int_equal(be[1].forward_count, 0); /* used 3 -> 0 */
    assert_int_equal(r.component_count, 1);
    assert_int_equal(r.closed_component_count, 0);
    adv_mesh_deinit(&m);

    /* A fin: three quads on the edge 0-1. */
    const float fin[] = {
        0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 1, -1, 0, 0, -1, 0, 1, 0, 1, 0, 0, 1
    };
    const uint32_t f3[] = { 0, 1, 2, 3, 1, 0, 5, 4, 0, 1, 6, 7 };
    m = make_mesh(fin, NULL, 8, f3, 3, 4);
    adv_mesh_edge_info nm[2];
    r = (adv_mesh_check_report){ .nonmanifold_edges = nm, .nonmanifold_edges_capacity = 2 };
    assert_int_equal(adv_mesh_check(&m, NULL, &r), ADV_OK);
    assert_int_equal(r.nonmanifold_edge_count, 1);
    assert_int_equal(r.misoriented_edge_count, 0);
    assert_int_equal(nm[0].v0, 0);
    assert_int_equal(nm[0].v1, 1);
    assert_int_equal(nm[0].use_count, 3);
    assert_int_equal(nm[0].forward_count, 2);
    assert_int_equal(r.boundary_edge_count, 9);
    assert_int_equal(r.component_count, 3); /* a non-manifold edge connects nothing */
    adv_mesh_deinit(&m);

    /* Two triangles on edge 0-1 in the same direction: misoriented (non-manifold for an
     * oriented surface), still one component. */
    const float two[] = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0 };
    const uint32_t t2[] = { 0, 1, 2, 0, 1, 3 };
    m = make_mesh(two, NULL, 4, t2, 2, 3);
    adv_mesh_component_info comp[2];
    r = (adv_mesh_check_report){ .components = comp, .components_capacity = 2 };
    assert_int_equal(adv_mesh_check(&m, NULL, &r), ADV_OK);
    assert_int_equal(r.nonmanifold_edge_count, 1);
    assert_int_equal(r.misoriented_edge_count, 1);
    assert_int_equal(r.boundary_edge_count, 4);
    assert_int_equal(r.component_count, 1);
    assert_int_equal(comp[0].misoriented_edges, 1);
    assert_int_equal(comp[0].face_count, 2);
    adv_mesh_deinit(&m);
}

static void test_check_degenerate(void** st)
{
    (void)st;
    const float pos[] = { 0, 0, 0, 1, 0, 0, 2,    0,     0, /* collinear */
                          0, 0, 1, 1, 0, 1, 0.5f, 1e-9f, 1, /* sliver: height 1e-9 */
                          0, 0, 2, 1, 0, 2, 0.5f, 1e-3f, 2, /* thin but real */
                          0, 0, 3, 1, 0, 3, 0,    1,     3 };
    const uint32_t idx[] = { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 10, 9, 10, 11 };
    adv_mesh m = make_mesh(pos, NULL, 12, idx, 5, 3);
    uint32_t bad[8];
    adv_mesh_check_report r = { .degenerate_faces = bad, .degenerate_faces_capacity = 8 };
    assert_int_equal(
        adv_mesh_check(&m, &(adv_mesh_check_desc){ .checks = ADV_CHECK_DEGENERATE }, &r), ADV_OK);
    assert_int_equal(r.degenerate_face_count, 3);
    assert_int_equal(bad[0], 0);
    assert_int_equal(bad[1], 1);
    assert_int_equal(bad[2], 3);       /* repeated index */
    assert_int_equal(r.edge_count, 0); /* only what was asked for */
    adv_mesh_deinit(&m);
}

static void test_check_components(void** st)
{
    (void)st;
    /* Two cubes apart, and a fin on the first cube's edge 0-1: the cubes stay closed. */
    adv_mesh a = cube8(1.0f, 0.0f), b = cube8(1.0f, 3.0f);
    adv_mesh m = join(&a, &b);
    const float fin[] = { 0, 0, 0, 1, 0, 0, 1, -1, -1, 0, -1, -1 };
    const uint32_t fq[] = { 0, 1, 2, 3 };
    adv_mesh f = make_mesh(fin, NULL, 4, fq, 1, 4);
    adv_mesh with_fin = join(&m, &f);
    adv_mesh w = weld(&with_fin, true);
    uint32_t fc[13];
    adv_mesh_component_info comp[3];
    adv_mesh_check_report r = { .components = comp,
                                .components_capacity = 3,
                                .face_components = fc };
    assert_int_equal(adv_mesh_check(&w, NULL, &r), ADV_OK);
    assert_int_equal(w.face_count, 13);
    assert_int_equal(r.component_count, 3);
    assert_int_equal(r.closed_component_count, 2);
    assert_int_equal(r.nonmanifold_edge_count, 1);
    assert_true(comp[0].closed && comp[1].closed && !comp[2].closed);
    assert_int_equal(comp[0].nonmanifold_edges, 1);
    assert_int_equal(comp[1].nonmanifold_edges, 0);
    assert_int_equal(comp[2].nonmanifold_edges, 1);
    assert_int_equal(comp[2].boundary_edges, 3);
    assert_int_equal(comp[2].first_face, 12);
    for (size_t i = 0; i < 13; i++)
        assert_int_equal(fc[i], i < 6 ? 0 : i < 12 ? 1 : 2);
    adv_mesh_deinit(&w);
    adv_mesh_deinit(&with_fin);
}

/* ---- seams ------------------------------------------------------------------------------ */

/* A cylinder of `slices` x `stacks` quads whose seam column is duplicated (the course's
 * "subdividing [0, 2 pi]" with the vertex at 2 pi separate from the one at 0), optionally
 * capped with fans whose last triangle uses the duplicate too. */
static adv_mesh seamed_cylinder(uint32_t slices, uint32_t stacks, bool caps)
{
    uint32_t ring = slices + 1, nv = ring * (stacks + 1) + (caps ? 2 : 0);
    uint32_t nf = slices * stacks * 2 + (caps ? 2 * slices : 0);
    float* pos = malloc(nv * 12);
    uint32_t* idx = malloc(nf * 3 * 4);
    assert_non_null(pos);
    assert_non_null(idx);
    for (uint32_t i = 0; i <= stacks; i++)
        for (uint32_t j = 0; j <= slices; j++) {
            double a = j == slices ? 2.0 * M_PI : 2.0 * M_PI * j / slices; /* cos(2pi) != 1 */
            float* p = pos + 3 * (i * ring + j);
            p[0] = (float)cos(a), p[1] = (float)i / (float)stacks, p[2] = (float)-sin(a);
        }
    size_t t = 0;
    for (uint32_t i = 0; i < stacks; i++)
        for (uint32_t j = 0; j < slices; j++) {
            uint32_t a = i * ring + j, b = a + 1, c = a + ring + 1, d = a + ring;
            uint32_t tri[6] = { a, b, c, a, c, d };
            memcpy(idx + t, tri, sizeof tri);
            t += 6;
        }
    if (caps) {
        uint32_t bottom = nv - 2, top = nv - 1;
        pos[3 * bottom] = 0, pos[3 * bottom + 1] = 0, pos[3 * bottom + 2] = 0;
        pos[3 * top] = 0, pos[3 * top + 1] = 1, pos[3 * top + 2] = 0;
        for (uint32_t j = 0; j < slices; j++) {
            uint32_t tb[3] = { bottom, j + 1, j },
                     tt[3] = { top, stacks * ring + j, stacks * ring + j + 1 };
            memcpy(idx + t, tb, 12);
            memcpy(idx + t + 3, tt, 12);
            t += 6;
        }
    }
    adv_mesh m = make_mesh(pos, NULL, nv, idx, nf, 3);
    free(pos);
    free(idx);
    return m;
}

static void test_seams_cylinder(void** st)
{
    (void)st;
    const uint32_t slices = 12, stacks = 3;
    adv_mesh m = seamed_cylinder(slices, stacks, false);
    adv_mesh_seam seams[16];
    adv_mesh_check_report r = { .seams = seams, .seams_capacity = 16 };
    assert_int_equal(adv_mesh_check(&m, NULL, &r), ADV_OK);
    assert_int_equal(r.seam_edge_count, 2 * stacks);
    assert_int_equal(r.boundary_edge_count, 2 * slices + 2 * stacks);
    assert_int_equal(r.tjunction_count, 0);
    for (size_t i = 0; i < r.seam_edge_count; i++) { /* partners: same positions, nearly */
        for (int k = 0; k < 3; k++) {
            assert_float_equal(m.positions[3 * seams[i].v0 + k], m.positions[3 * seams[i].w0 + k],
                               1e-6);
            assert_float_equal(m.positions[3 * seams[i].v1 + k], m.positions[3 * seams[i].w1 + k],
                               1e-6);
        }
        assert_true(seams[i].v0 != seams[i].w0);
        assert_true(seams[i].w0 % (slices + 1) == 0 || seams[i].w0 % (slices + 1) == slices);
    }
    adv_mesh w = weld(&m, true);
    r = check(&w);
    assert_int_equal(r.seam_edge_count, 0);
    assert_int_equal(r.boundary_edge_count, 2 * slices); /* the rims: an open tube */
    adv_mesh_deinit(&w);
    adv_mesh_deinit(&m);

    /* Capped, the cylinder is meant to be closed: open only along its seam. */
    m = seamed_cylinder(slices, stacks, true);
    r = check(&m);
    assert_int_equal(r.seam_edge_count, 2 * stacks + 4);
    assert_int_equal(r.boundary_edge_count, r.seam_edge_count);
    assert_int_equal(r.closed_component_count, 0);
    w = weld(&m, true);
    r = check(&w);
    assert_int_equal(r.seam_edge_count + r.boundary_edge_count + r.nonmanifold_edge_count, 0);
    assert_int_equal(r.closed_component_count, 1);
    adv_mesh_deinit(&w);
    adv_mesh_deinit(&m);
}

/* shapes.h's sphere and torus duplicate their seams on purpose (texture coordinates wrap):
 * open seams before welding, closed after, with no T-junction or degenerate face. */
static adv_mesh shape_mesh(bool torus)
{
    adv_sphere_desc sd = { .slices = 24, .stacks = 12 };
    adv_torus_desc td = { .rings = 24, .sides = 12 };
    adv_shape_counts b = torus ? adv_shape_torus_bound(&td) : adv_shape_sphere_bound(&sd);
    adv_mesh m;
    assert_int_equal(adv_mesh_init(&m, b.vertices, ADV_MESH_NORMALS | ADV_MESH_TEXCOORDS,
                                   b.indices / 3, b.indices, NULL),
                     ADV_OK);
    adv_shape_buffers buf = {
        m.positions, m.normals, m.texcoords, b.vertices, m.indices, b.indices
    };
    if (torus)
        adv_shape_torus_build(&buf, &td);
    else
        adv_shape_sphere_build(&buf, &sd);
    adv_mesh_set_uniform_faces(&m, 3);
    return m;
}

static void test_seams_shapes(void** st)
{
    (void)st;
    for (int torus = 0; torus < 2; torus++) {
        adv_mesh m = shape_mesh(torus);
        adv_mesh_check_report r = check(&m);
        assert_true(r.seam_edge_count > 0);
        assert_int_equal(r.seam_edge_count, r.boundary_edge_count);
        assert_int_equal(r.closed_component_count, 0);
        assert_int_equal(r.tjunction_count, 0);
        assert_int_equal(r.degenerate_face_count, 0);
        adv_mesh w = weld(&m, false); /* by attributes: the texture seam stays */
        assert_true(check(&w).seam_edge_count > 0);
        adv_mesh_deinit(&w);
        w = weld(&m, true);
        r = check(&w);
        assert_int_equal(r.seam_edge_count + r.boundary_edge_count + r.nonmanifold_edge_count, 0);
        assert_int_equal(r.tjunction_count + r.degenerate_face_count, 0);
        assert_int_equal(r.component_count, 1);
        assert_int_equal(r.closed_component_count, 1);
        assert_int_equal(r.edge_count, 3 * w.face_count / 2);
        adv_mesh_deinit(&w);
        adv_mesh_deinit(&m);
    }
}

/* ---- against brute force ---------------------------------------------------------------- */

static uint32_t lcg(uint32_t* s)
{
    *s = *s * 1664525u + 1013904223u;
    return *s >> 8;
}

static double unit(uint32_t* s) { return (double)lcg(s) / 16777216.0; }

static double dist2(const float* p, const float* q)
{
    double d0 = (double)p[0] - q[0], d1 = (double)p[1] - q[1], d2 = (double)p[2] - q[2];
    return d0 * d0 + d1 * d1 + d2 * d2;
}

/* Clusters of near-duplicates (some within the tolerance, some just outside) weld exactly as
 * the rule says: each vertex joins the lowest earlier representative within eps. */
static void test_weld_matches_brute_force(void** st)
{
    (void)st;
    enum { N = 900 };
    float pos[N * 3];
    uint32_t s = 2024u, idx[3] = { 0, 1, 2 };
    for (int i = 0; i < N; i++) {
        int base = i % 300;
        uint32_t b = 7u * (uint32_t)base + 1u;
        for (int k = 0; k < 3; k++)
            pos[3 * i + k] = (float)(unit(&b) * 10.0 + (i < 300 ? 0.0 : (unit(&s) - 0.5) * 4e-5));
    }
    adv_mesh m = make_mesh(pos, NULL, N, idx, 1, 3);
    double eps = 1e-6 * adv_mesh_size(&m);
    uint32_t rep[N], remap[N];
    size_t reps = 0;
    for (int v = 0; v < N; v++) {
        rep[v] = (uint32_t)v;
        for (int r = 0; r < v; r++)
            if (rep[r] == (uint32_t)r && dist2(pos + 3 * v, pos + 3 * r) <= eps * eps) {
                rep[v] = (uint32_t)r;
                break;
            }
        reps += rep[v] == (uint32_t)v;
    }
    assert_true(reps > 300 && reps < N); /* both outcomes occur */
    adv_mesh_weld_report r = { .remap = remap };
    adv_mesh out;
    assert_int_equal(adv_mesh_weld(&out, &m, &(adv_mesh_weld_desc){ .positions_only = true }, &r),
                     ADV_OK);
    assert_int_equal(out.vertex_count, reps);
    for (int v = 0; v < N; v++)
        assert_int_equal(remap[v], remap[rep[v]]);
    adv_mesh_deinit(&out);
    adv_mesh_deinit(&m);
}

/* The exact mode's rule written out: the same bits, except that -0.0 and +0.0 are one. */
static bool same_component(float a, float b)
{
    uint32_t x, y;
    memcpy(&x, &a, sizeof x);
    memcpy(&y, &b, sizeof y);
    return x == y || (a == 0.0f && b == 0.0f);
}

/* Vertex a of m and vertex b of n agree in every component of every array m has. */
static bool same_vertex(const adv_mesh* m, size_t a, const adv_mesh* n, size_t b)
{
    const float* x[] = { m->positions, m->normals, m->texcoords, m->colors };
    const float* y[] = { n->positions, n->normals, n->texcoords, n->colors };
    const size_t widths[] = { 3, 3, 2, 4 };
    for (int k = 0; k < 4; k++)
        for (size_t i = 0; x[k] && i < widths[k]; i++)
            if (!same_component(x[k][widths[k] * a + i], y[k][widths[k] * b + i]))
                return false;
    return true;
}

static float nan_with(uint32_t payload)
{
    uint32_t bits = 0x7FC00000u | payload;
    float f;
    memcpy(&f, &bits, sizeof f);
    return f;
}

/* 600 vertices with every attribute, drawn from 150 originals with one component in three
 * changed to a value of a small pool (+0, -0, 1 and the float after it, two NaNs); random
 * triangles and quads, some repeating a vertex. Against a brute-force join of every pair:
 * the same classes, the first vertex of each kept in source order with its bits, faces kept
 * as they are (renumbered), and every corner drawn as before. */
static void test_weld_exact_mode_matches_brute_force(void** st)
{
    (void)st;
    enum { N = 600, BASE = 150, F = 400 };
    const float pool[] = { 0.0f,  -0.0f,       1.0f,       nextafterf(1.0f, 2.0f),
                           0.25f, nan_with(1), nan_with(2) };
    const int np = (int)(sizeof pool / sizeof pool[0]);
    uint32_t sizes[F], total = 0;
    for (int f = 0; f < F; f++)
        total += sizes[f] = 3 + (uint32_t)(f % 2);
    adv_mesh src;
    assert_int_equal(adv_mesh_init(&src, N, ADV_MESH_NORMALS | ADV_MESH_TEXCOORDS | ADV_MESH_COLORS,
                                   F, total, NULL),
                     ADV_OK);
    float* dst[] = { src.positions, src.normals, src.texcoords, src.colors };
    const size_t widths[] = { 3, 3, 2, 4 };
    uint32_t s = 99u;
    for (size_t v = 0; v < N; v++) {
        for (int k = 0; k < 4; k++)
            for (size_t i = 0; i < widths[k]; i++)
                dst[k][widths[k] * v + i] =
                    v < BASE ? pool[lcg(&s) % (uint32_t)np] : dst[k][widths[k] * (v % BASE) + i];
        if (v >= BASE && lcg(&s) % 3 == 0) {
            int k = (int)(lcg(&s) % 4);
            dst[k][widths[k] * v + lcg(&s) % widths[k]] = pool[lcg(&s) % (uint32_t)np];
        }
    }
    /* Faces: triangles and quads; every fifth repeats its first vertex. */
    src.face_offsets[0] = 0;
    for (uint32_t f = 0, c = 0; f < F; f++) {
        for (uint32_t k = 0; k < sizes[f]; k++, c++)
            src.indices[c] = k > 0 && f % 5 == 0 ? src.indices[c - k] : lcg(&s) % N;
        src.face_offsets[f + 1] = c;
    }

    /* Brute force: each vertex joins the first vertex identical to it. */
    static uint32_t rep[N], out_index[N];
    size_t reps = 0, zero_joins = 0, nan_joins = 0;
    for (size_t v = 0; v < N; v++) {
        size_t u = 0;
        while (!same_vertex(&src, u, &src, v))
            u++;
        rep[v] = (uint32_t)u;
        if (u == v)
            out_index[v] = (uint32_t)reps++;
        else
            for (int k = 0; k < 4; k++)
                for (size_t i = 0; i < widths[k]; i++) {
                    float a = dst[k][widths[k] * u + i], b = dst[k][widths[k] * v + i];
                    zero_joins += a == 0.0f && signbit(a) != signbit(b);
                    nan_joins += isnan(a);
                }
    }
    /* The data exercises the rule: -0 joins +0, NaN joins the same NaN, both outcomes occur. */
    assert_true(reps > BASE / 2 && reps < N - 100);
    assert_true(zero_joins > 0 && nan_joins > 0);
    size_t pinched = 0;
    for (uint32_t f = 0; f < F; f++) {
        bool repeats = false;
        for (uint32_t a = src.face_offsets[f]; a < src.face_offsets[f + 1]; a++)
            for (uint32_t b = a + 1; b < src.face_offsets[f + 1]; b++)
                repeats |= rep[src.indices[a]] == rep[src.indices[b]];
        pinched += repeats;
    }
    assert_true(pinched >= F / 5);

    static uint32_t remap[N];
    adv_mesh_weld_report r = { .remap = remap };
    adv_mesh out;
    assert_int_equal(adv_mesh_weld(&out, &src, &(adv_mesh_weld_desc){ .mode = ADV_WELD_EXACT }, &r),
                     ADV_OK);
    assert_int_equal(out.vertex_count, reps);
    assert_int_equal(r.vertices_merged, N - reps);
    assert_int_equal(r.faces_dropped + r.faces_shrunk, 0);
    assert_int_equal(r.faces_pinched, pinched);
    assert_int_equal(adv_mesh_attribs_of(&out), adv_mesh_attribs_of(&src));
    float* got[] = { out.positions, out.normals, out.texcoords, out.colors };
    for (size_t v = 0; v < N; v++) {
        assert_int_equal(remap[v], out_index[rep[v]]);
        if (rep[v] == v) /* the first vertex's own bits, -0 and NaN payloads included */
            for (int k = 0; k < 4; k++)
                assert_memory_equal(got[k] + widths[k] * remap[v], dst[k] + widths[k] * v,
                                    widths[k] * sizeof(float));
    }
    assert_int_equal(out.face_count, F);
    assert_memory_equal(out.face_offsets, src.face_offsets, (F + 1) * sizeof(uint32_t));
    for (uint32_t c = 0; c < total; c++) {
        assert_int_equal(out.indices[c], remap[src.indices[c]]);
        assert_true(same_vertex(&out, out.indices[c], &src, src.indices[c])); /* lossless */
    }
    adv_mesh_deinit(&out);
    adv_mesh_deinit(&src);
}

/* A soup of random triangles with vertices placed on other triangles' edges (and some just
 * off them): the grid walk finds exactly the pairs a test of every vertex against every edge
 * finds. */
static void test_tjunction_matches_brute_force(void** st)
{
    (void)st;
    enum { T = 150, EXTRA = 60, NV = 3 * T + EXTRA };
    float pos[NV * 3];
    uint32_t idx[3 * T + 3 * EXTRA / 3];
    uint32_t s = 77u;
    for (int i = 0; i < 3 * T; i++) {
        uint32_t t = (uint32_t)i / 3;
        for (int k = 0; k < 3; k++) /* small triangles scattered in a box */
            pos[3 * i + k] = (float)((t * 37 % 11) + unit(&s) * (k == 2 ? 0.3 : 3.0));
        idx[i] = (uint32_t)i;
    }
    for (int i = 0; i < EXTRA; i++) { /* on an edge (t in (0.1, 0.9)), two in three exactly */
        uint32_t tri = lcg(&s) % T, e = lcg(&s) % 3;
        const float* a = pos + 3 * (3 * tri + e);
        const float* b = pos + 3 * (3 * tri + (e + 1) % 3);
        double t = 0.1 + 0.8 * unit(&s), off = i % 3 == 0 ? 1e-3 : 0.0;
        for (int k = 0; k < 3; k++)
            pos[3 * (3 * T + i) + k] = (float)(a[k] + t * (b[k] - a[k]) + (k == 2 ? off : 0.0));
    }
    for (int i = 0; i < EXTRA / 3; i++) /* the extra vertices form triangles of their own */
        for (int k = 0; k < 3; k++)
            idx[3 * T + 3 * i + k] = (uint32_t)(3 * T + 3 * i + k);
    adv_mesh m = make_mesh(pos, NULL, NV, idx, T + EXTRA / 3, 3);
    double eps = 1e-6 * adv_mesh_size(&m);
    size_t expected = 0;
    for (size_t f = 0; f < m.face_count; f++) /* edges are unique: no face shares one */
        for (int e = 0; e < 3; e++) {
            uint32_t a = m.indices[3 * f + e], b = m.indices[3 * f + (e + 1) % 3];
            const float* p = pos + 3 * a;
            const float* q = pos + 3 * b;
            double d[3] = { (double)q[0] - p[0], (double)q[1] - p[1], (double)q[2] - p[2] };
            double l2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
            for (uint32_t v = 0; v < NV; v++) {
                if (v == a || v == b)
                    continue;
                const float* x = pos + 3 * v;
                double w[3] = { (double)x[0] - p[0], (double)x[1] - p[1], (double)x[2] - p[2] };
                double t = (w[0] * d[0] + w[1] * d[1] + w[2] * d[2]) / l2, o2 = 0.0;
                for (int k = 0; k < 3; k++)
                    o2 += (w[k] - t * d[k]) * (w[k] - t * d[k]);
                expected += t > 0 && t < 1 && o2 <= eps * eps && dist2(x, p) > eps * eps &&
                            dist2(x, q) > eps * eps;
            }
        }
    assert_true(expected >= 30);
    assert_int_equal(check(&m).tjunction_count, expected);
    adv_mesh_deinit(&m);
}

/* Empty meshes go through everything. */
static void test_empty_mesh(void** st)
{
    (void)st;
    adv_mesh m, out;
    assert_int_equal(adv_mesh_init(&m, 0, 0, 0, 0, NULL), ADV_OK);
    assert_int_equal(adv_mesh_weld(&out, &m, NULL, NULL), ADV_OK);
    assert_int_equal(out.vertex_count + out.face_count, 0);
    adv_mesh_deinit(&out);
    assert_int_equal(adv_mesh_weld(&out, &m, &(adv_mesh_weld_desc){ .mode = ADV_WELD_EXACT }, NULL),
                     ADV_OK);
    assert_int_equal(out.vertex_count + out.face_count, 0);
    adv_mesh_deinit(&out);
    adv_mesh_check_report r = check(&m);
    assert_int_equal(r.edge_count + r.component_count, 0);
    assert_int_equal(adv_mesh_fix_tjunctions(&out, &m, NULL, NULL), ADV_OK);
    assert_int_equal(out.face_count, 0);
    adv_mesh_deinit(&out);
    adv_mesh_deinit(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_weld_cube_positions_only),
        cmocka_unit_test(test_weld_cube_attributes),
        cmocka_unit_test(test_weld_relative_tolerance),
        cmocka_unit_test(test_weld_exact),
        cmocka_unit_test(test_weld_collapsing_faces),
        cmocka_unit_test(test_weld_allocator),
        cmocka_unit_test(test_weld_exact_mode_matches_brute_force),
        cmocka_unit_test(test_tjunction_detect),
        cmocka_unit_test(test_tjunction_tolerance),
        cmocka_unit_test(test_tjunction_repair_closes_box),
        cmocka_unit_test(test_tjunction_attributes),
        cmocka_unit_test(test_tjunction_centroid_fan),
        cmocka_unit_test(test_check_counts),
        cmocka_unit_test(test_check_degenerate),
        cmocka_unit_test(test_check_components),
        cmocka_unit_test(test_seams_cylinder),
        cmocka_unit_test(test_seams_shapes),
        cmocka_unit_test(test_weld_matches_brute_force),
        cmocka_unit_test(test_tjunction_matches_brute_force),
        cmocka_unit_test(test_empty_mesh),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
