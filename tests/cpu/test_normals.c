/* Normals (course 3.3): facet normals (Figures 4, 5, Newell), smooth normals with hard edges
 * (3.3.2, Figure 7): cube corners, spheres, the crease angle, crease ends, weighting, soups,
 * borders, errors. */
#include "advgl_test.h"

#include <advgl/normals.h>
#include <advgl/tessellate.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- helpers ------------------------------------------------------------------------------ */

static void make_mesh(adv_mesh* m, const float* pos, size_t nv, const uint32_t* idx,
                      const uint32_t* off, size_t nf)
{
    assert_int_equal(adv_mesh_init(m, nv, 0, nf, off[nf], NULL), ADV_OK);
    memcpy(m->positions, pos, nv * 3 * sizeof(float));
    memcpy(m->indices, idx, off[nf] * sizeof(uint32_t));
    memcpy(m->face_offsets, off, (nf + 1) * sizeof(uint32_t));
}

static void cross(double out[3], const double a[3], const double b[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

static void unit(double v[3])
{
    double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int k = 0; k < 3; k++)
        v[k] /= l;
}

static void assert_vec_near(const float* got, const double* want, double tol)
{
    for (int k = 0; k < 3; k++)
        if (fabs(got[k] - want[k]) > tol)
            fail_msg("(%.7f %.7f %.7f) != (%.7f %.7f %.7f)", (double)got[0], (double)got[1],
                     (double)got[2], want[0], want[1], want[2]);
}

static double angle_deg(const float* a, const float* b)
{
    double d = (double)a[0] * b[0] + (double)a[1] * b[1] + (double)a[2] * b[2];
    return acos(d > 1 ? 1 : d < -1 ? -1 : d) * 180 / M_PI;
}

/* The output vertex of src vertex v as used by face f's corner k. */
static const float* corner_normal(const adv_mesh* out, size_t f, uint32_t k)
{
    return out->normals + 3 * (size_t)adv_mesh_face(out, f)[k];
}

/* ---- facet normals ------------------------------------------------------------------------ */

static void test_facet_normals(void** state)
{
    (void)state;
    /* Figure 4: a counter-clockwise triangle faces +z; the length is twice the area. */
    const float a[3] = { 1, 1, 2 }, b[3] = { 4, 1, 2 }, c[3] = { 1, 3, 2 };
    float n[3];
    assert_float_equal(adv_normal_triangle(n, a, b, c), 6.0, 1e-6);
    assert_vec_near(n, (double[]){ 0, 0, 1 }, 0);
    assert_float_equal(adv_normal_triangle(n, a, c, b), 6.0, 1e-6);
    assert_vec_near(n, (double[]){ 0, 0, -1 }, 0);
    assert_float_equal(adv_normal_triangle(n, a, a, b), 0.0, 0);
    assert_vec_near(n, (double[]){ 0, 0, 0 }, 0);

    /* Figure 5: a non-planar quad's normal is the cross product of its diagonals, whichever
     * three vertices one would otherwise have picked. */
    const float q[4][3] = { { 0, 0, 0 }, { 2, 0, 0.4f }, { 2, 1, 0 }, { 0, 1, 0.3f } };
    double d02[3] = { 2, 1, -0.0 }, d13[3] = { -2, 1, 0.3 - 0.4 }, want[3];
    cross(want, d02, d13);
    unit(want);
    adv_normal_quad(n, q[0], q[1], q[2], q[3]);
    assert_vec_near(n, want, 1e-6);
    float newell[3];
    adv_normal_newell(newell, &q[0][0], NULL, 4); /* the same, for a quad */
    assert_vec_near(newell, want, 1e-6);
    float t012[3], t123[3];
    adv_normal_triangle(t012, q[0], q[1], q[2]);
    adv_normal_triangle(t123, q[1], q[2], q[3]);
    assert_true(angle_deg(t012, t123) > 10.0); /* three vertices disagree */
}

/* Newell on a non-planar pentagon: the sum of p_i x p_(i+1) (the area vector), independent
 * of the starting vertex and of translation; the three-vertex normals disagree with it. */
static void test_newell_pentagon(void** state)
{
    (void)state;
    float p[5][3];
    for (int i = 0; i < 5; i++) {
        p[i][0] = (float)(2 * cos(2 * M_PI * i / 5));
        p[i][1] = (float)(1.5 * sin(2 * M_PI * i / 5));
        p[i][2] = (i & 1) ? 0.5f : -0.2f * (float)i;
    }
    double area[3] = { 0, 0, 0 };
    for (int i = 0; i < 5; i++) {
        double u[3] = { p[i][0], p[i][1], p[i][2] };
        double v[3] = { p[(i + 1) % 5][0], p[(i + 1) % 5][1], p[(i + 1) % 5][2] }, c[3];
        cross(c, u, v);
        for (int k = 0; k < 3; k++)
            area[k] += c[k];
    }
    double len = sqrt(area[0] * area[0] + area[1] * area[1] + area[2] * area[2]);
    unit(area);
    float n[3];
    assert_float_equal(adv_normal_newell(n, &p[0][0], NULL, 5), len, 1e-5);
    assert_vec_near(n, area, 1e-6);
    for (uint32_t s = 1; s < 5; s++) {
        uint32_t idx[5];
        for (uint32_t i = 0; i < 5; i++)
            idx[i] = (s + i) % 5;
        float r[3];
        adv_normal_newell(r, &p[0][0], idx, 5);
        assert_vec_near(r, area, 1e-6);
    }
    float moved[5][3];
    for (int i = 0; i < 5; i++)
        for (int k = 0; k < 3; k++)
            moved[i][k] = p[i][k] + (float)(10 * k + 3);
    adv_normal_newell(n, &moved[0][0], NULL, 5);
    assert_vec_near(n, area, 1e-5);
    float t[3];
    adv_normal_triangle(t, p[0], p[1], p[2]);
    assert_true(angle_deg(t, n) > 5.0);

    /* adv_mesh_face_normal dispatches by size; adv_mesh_facet_normals does every face. */
    adv_mesh m;
    const uint32_t fidx[] = { 0, 1, 2, 3, 4, 0, 1, 2 };
    const uint32_t off[] = { 0, 5, 8 };
    make_mesh(&m, &p[0][0], 5, fidx, off, 2);
    float all[6];
    assert_int_equal(adv_mesh_facet_normals(all, 2, &m), 2);
    assert_vec_near(all, area, 1e-6);
    assert_vec_near(all + 3, (double[]){ t[0], t[1], t[2] }, 0);
    adv_mesh_deinit(&m);
}

/* ---- cubes: three hard edges at every corner ---------------------------------------------- */

static const float cube_pos[] = { -1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1,
                                  -1, -1, 1,  1, -1, 1,  1, 1, 1,  -1, 1, 1 };
static const uint32_t cube_quads[] = { 0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4,
                                       2, 3, 7, 6, 1, 2, 6, 5, 0, 4, 7, 3 };

static void check_cube(const adv_mesh* out, const adv_mesh* in)
{
    assert_int_equal(out->vertex_count, 24);
    assert_int_equal(out->face_count, in->face_count);
    assert_memory_equal(out->face_offsets, in->face_offsets,
                        (in->face_count + 1) * sizeof(uint32_t));
    for (size_t f = 0; f < out->face_count; f++) {
        float fn[3];
        adv_mesh_face_normal(fn, in, f);
        for (uint32_t k = 0; k < adv_mesh_face_size(out, f); k++) {
            const float* n = corner_normal(out, f, k);
            int axes = 0;
            for (int c = 0; c < 3; c++)
                axes += fabsf(n[c]) == 1.0f ? 1 : (n[c] == 0.0f ? 0 : 100);
            assert_int_equal(axes, 1); /* exactly axis-aligned */
            assert_vec_near(n, (double[]){ fn[0], fn[1], fn[2] }, 0);
            uint32_t v = adv_mesh_face(in, f)[k], w = adv_mesh_face(out, f)[k];
            assert_memory_equal(out->positions + 3 * w, in->positions + 3 * v, 3 * sizeof(float));
        }
    }
}

static void test_cube(void** state)
{
    (void)state;
    const uint32_t off[] = { 0, 4, 8, 12, 16, 20, 24 };
    adv_mesh quads, out;
    make_mesh(&quads, cube_pos, 8, cube_quads, off, 6);
    adv_test_counting n = { 0 };
    adv_allocator alloc = adv_test_counting_allocator(&n);
    assert_int_equal(adv_mesh_normals(&out, &quads, &(adv_normals_desc){ .allocator = &alloc }),
                     ADV_OK);
    check_cube(&out, &quads);
    /* Output order: source vertex order, corner copies by first corner. */
    for (size_t v = 1; v < out.vertex_count; v++)
        assert_true(memcmp(out.positions + 3 * v, out.positions + 3 * (v - 1), 12) == 0 ||
                    v % 3 == 0);
    adv_mesh_deinit(&out);
    assert_true(n.allocs > 0);
    assert_int_equal(n.allocs, n.frees);

    /* Pure fans give the same (every corner has three hard edges), and so does the cube
     * split into triangles: the diagonals are soft (0 degrees). */
    assert_int_equal(
        adv_mesh_normals(&out, &quads, &(adv_normals_desc){ .crease_ends_smooth = true }), ADV_OK);
    check_cube(&out, &quads);
    adv_mesh_deinit(&out);
    adv_mesh tris;
    assert_int_equal(adv_mesh_split_quads(&tris, &quads, NULL), ADV_OK);
    for (int w = ADV_NORMAL_WEIGHT_NONE; w <= ADV_NORMAL_WEIGHT_AREA; w++) {
        assert_int_equal(
            adv_mesh_normals(&out, &tris, &(adv_normals_desc){ .weight = (adv_normal_weight)w }),
            ADV_OK);
        check_cube(&out, &tris);
        adv_mesh_deinit(&out);
    }
    adv_mesh_deinit(&tris);

    /* A crease angle above 90 degrees: one smooth vertex per corner, along the diagonal. */
    assert_int_equal(adv_mesh_normals(&out, &quads, &(adv_normals_desc){ .crease_degrees = 91 }),
                     ADV_OK);
    assert_int_equal(out.vertex_count, 8);
    for (size_t v = 0; v < 8; v++) {
        double want[3] = { cube_pos[3 * v], cube_pos[3 * v + 1], cube_pos[3 * v + 2] };
        unit(want);
        assert_vec_near(out.normals + 3 * v, want, 1e-6);
    }
    adv_mesh_deinit(&out);
    adv_mesh_deinit(&quads);
}

/* ---- spheres: smooth normals are radial ---------------------------------------------------- */

/* A lat-long sphere of quads (triangles at the poles), one vertex per pole, no seam. */
static void make_quad_sphere(adv_mesh* m, uint32_t slices, uint32_t stacks, float r)
{
    size_t nv = 2 + (size_t)(stacks - 1) * slices;
    size_t nf = (size_t)slices * stacks, ni = 4 * (size_t)slices * (stacks - 2) + 6 * slices;
    assert_int_equal(adv_mesh_init(m, nv, 0, nf, ni, NULL), ADV_OK);
    float* p = m->positions;
    p[0] = 0, p[1] = -r, p[2] = 0;
    p[3 * (nv - 1)] = 0, p[3 * (nv - 1) + 1] = r, p[3 * (nv - 1) + 2] = 0;
    for (uint32_t j = 1; j < stacks; j++)
        for (uint32_t i = 0; i < slices; i++) {
            double ph = M_PI * j / stacks, u = 2 * M_PI * i / slices;
            float* q = p + 3 * (1 + (size_t)(j - 1) * slices + i);
            q[0] = (float)(r * sin(ph) * cos(u));
            q[1] = (float)(-r * cos(ph));
            q[2] = (float)(-r * sin(ph) * sin(u));
        }
#define RING(j, i) (1 + ((j)-1) * slices + ((i) % slices))
    uint32_t* x = m->indices;
    size_t f = 0;
    for (uint32_t i = 0; i < slices; i++) {
        m->face_offsets[f++] = (uint32_t)(x - m->indices);
        *x++ = 0, *x++ = RING(1, i + 1), *x++ = RING(1, i);
    }
    for (uint32_t j = 1; j + 1 < stacks; j++)
        for (uint32_t i = 0; i < slices; i++) {
            m->face_offsets[f++] = (uint32_t)(x - m->indices);
            *x++ = RING(j, i), *x++ = RING(j, i + 1), *x++ = RING(j + 1, i + 1),
            *x++ = RING(j + 1, i);
        }
    for (uint32_t i = 0; i < slices; i++) {
        m->face_offsets[f++] = (uint32_t)(x - m->indices);
        *x++ = RING(stacks - 1, i), *x++ = RING(stacks - 1, i + 1), *x++ = (uint32_t)(nv - 1);
    }
#undef RING
    m->face_offsets[f] = (uint32_t)(x - m->indices);
    assert_int_equal(f, nf);
    assert_int_equal(x - m->indices, ni);
}

/* Largest deviation of a normal from position / r. */
static double radial_error(const adv_mesh* out, float r)
{
    double e = 0.0;
    for (size_t v = 0; v < out->vertex_count; v++)
        for (int k = 0; k < 3; k++)
            e = fmax(e, fabs(out->normals[3 * v + k] - out->positions[3 * v + k] / r));
    return e;
}

static void test_sphere(void** state)
{
    (void)state;
    /* A lat-long sphere of quads: the course's plain sum of unit facet normals is radial to
     * within 1e-5 at 48 x 24 (the quads above and below a ring almost cancel each other's
     * tilt; the residue falls about 16-fold per doubling: 1.1e-4 at 24 x 12). No edge
     * reaches 45 degrees, so nothing splits and the mesh keeps its vertices and indices. */
    adv_mesh m, out;
    double coarse = 0.0;
    for (uint32_t slices = 24; slices <= 48; slices *= 2) {
        make_quad_sphere(&m, slices, slices / 2, 3.0f);
        assert_int_equal(adv_mesh_normals(&out, &m, NULL), ADV_OK);
        assert_int_equal(out.vertex_count, m.vertex_count);
        assert_memory_equal(out.positions, m.positions, m.vertex_count * 3 * sizeof(float));
        assert_memory_equal(out.indices, m.indices,
                            m.face_offsets[m.face_count] * sizeof(uint32_t));
        double e = radial_error(&out, 3.0f);
        if (slices == 24) {
            coarse = e;
            assert_true(e < 2e-4);
        } else {
            assert_true(e < 1e-5);
            assert_true(e < coarse / 8);
        }
        adv_mesh_deinit(&out);
        adv_mesh_deinit(&m);
    }

    /* The icosahedron: faces 41.8 degrees apart (soft at 45), five equal faces at each
     * vertex: radial with every weighting. Flat shading (negative angle): 60 vertices. */
    adv_sphere_subdivided_desc ico = { .frequency = 1, .radius = 2.0f };
    assert_int_equal(adv_sphere_subdivided_mesh(&m, &ico), ADV_OK);
    for (int w = ADV_NORMAL_WEIGHT_NONE; w <= ADV_NORMAL_WEIGHT_AREA; w++) {
        assert_int_equal(
            adv_mesh_normals(&out, &m, &(adv_normals_desc){ .weight = (adv_normal_weight)w }),
            ADV_OK);
        assert_int_equal(out.vertex_count, 12);
        assert_true(radial_error(&out, 2.0f) < 1e-6);
        adv_mesh_deinit(&out);
    }
    assert_int_equal(adv_mesh_normals(&out, &m, &(adv_normals_desc){ .crease_degrees = 41 }),
                     ADV_OK);
    assert_int_equal(out.vertex_count, 60);
    adv_mesh_deinit(&out);
    assert_int_equal(adv_mesh_normals(&out, &m, &(adv_normals_desc){ .crease_degrees = -1 }),
                     ADV_OK);
    assert_int_equal(out.vertex_count, 60);
    for (size_t f = 0; f < out.face_count; f++) {
        float fn[3];
        adv_mesh_face_normal(fn, &m, f);
        for (uint32_t k = 0; k < 3; k++)
            assert_vec_near(corner_normal(&out, f, k), (double[]){ fn[0], fn[1], fn[2] }, 0);
    }
    adv_mesh_deinit(&out);
    adv_mesh_deinit(&m);

    /* The icosahedron at n = 2: every vertex symmetric (five- or two-fold), radial with
     * every weighting. */
    assert_int_equal(
        adv_sphere_subdivided_mesh(&m, &(adv_sphere_subdivided_desc){ .frequency = 2 }), ADV_OK);
    for (int w = ADV_NORMAL_WEIGHT_NONE; w <= ADV_NORMAL_WEIGHT_AREA; w++) {
        assert_int_equal(
            adv_mesh_normals(&out, &m, &(adv_normals_desc){ .weight = (adv_normal_weight)w }),
            ADV_OK);
        assert_int_equal(out.vertex_count, m.vertex_count);
        assert_true(radial_error(&out, 1.0f) < 1e-6);
        adv_mesh_deinit(&out);
    }
    adv_mesh_deinit(&m);
}

/* A triangle soup (every face its own vertices) smooths like the shared mesh: faces meet
 * where positions are bit-identical. */
static void test_soup(void** state)
{
    (void)state;
    adv_mesh m, soup, a, b;
    assert_int_equal(
        adv_sphere_subdivided_mesh(&m, &(adv_sphere_subdivided_desc){ .frequency = 3 }), ADV_OK);
    size_t ni = m.face_offsets[m.face_count];
    assert_int_equal(adv_mesh_init(&soup, ni, 0, m.face_count, ni, NULL), ADV_OK);
    adv_mesh_set_uniform_faces(&soup, 3);
    for (size_t c = 0; c < ni; c++) {
        memcpy(soup.positions + 3 * c, m.positions + 3 * (size_t)m.indices[c], 12);
        soup.indices[c] = (uint32_t)c;
    }
    assert_int_equal(adv_mesh_normals(&a, &m, NULL), ADV_OK);
    assert_int_equal(adv_mesh_normals(&b, &soup, NULL), ADV_OK);
    assert_int_equal(b.vertex_count, ni);
    for (size_t c = 0; c < ni; c++)
        assert_memory_equal(b.normals + 3 * (size_t)b.indices[c],
                            a.normals + 3 * (size_t)a.indices[c], 12);
    adv_mesh_deinit(&a);
    adv_mesh_deinit(&b);
    adv_mesh_deinit(&soup);
    adv_mesh_deinit(&m);
}

/* ---- the crease angle ---------------------------------------------------------------------- */

/* A strip of three unit quads along x, folded up by 44 degrees at x = 1 and by a further 46
 * at the next edge. The fold edges run border to border. */
static void make_fold(adv_mesh* m, double first, double second)
{
    double x[4], z[4], a1 = first * M_PI / 180, a2 = (first + second) * M_PI / 180;
    x[0] = 0, z[0] = 0, x[1] = 1, z[1] = 0;
    x[2] = 1 + cos(a1), z[2] = sin(a1);
    x[3] = x[2] + cos(a2), z[3] = z[2] + sin(a2);
    float pos[24];
    for (int row = 0; row < 2; row++)
        for (int c = 0; c < 4; c++) {
            float* p = pos + 3 * (4 * row + c);
            p[0] = (float)x[c], p[1] = (float)row, p[2] = (float)z[c];
        }
    const uint32_t idx[] = { 0, 1, 5, 4, 1, 2, 6, 5, 2, 3, 7, 6 };
    const uint32_t off[] = { 0, 4, 8, 12 };
    make_mesh(m, pos, 8, idx, off, 3);
}

static void test_crease_44_46(void** state)
{
    (void)state;
    adv_mesh m, out;
    make_fold(&m, 44, 46);
    float fn[3][3];
    adv_mesh_facet_normals(&fn[0][0], 3, &m);
    assert_float_equal(angle_deg(fn[0], fn[1]), 44.0, 1e-3);
    assert_float_equal(angle_deg(fn[1], fn[2]), 46.0, 1e-3);
    for (int ends = 0; ends < 2; ends++) {
        assert_int_equal(
            adv_mesh_normals(&out, &m, &(adv_normals_desc){ .crease_ends_smooth = ends }), ADV_OK);
        /* Only the 46-degree edge's two vertices split: 8 + 2. */
        assert_int_equal(out.vertex_count, 10);
        double soft[3] = { (double)fn[0][0] + fn[1][0], (double)fn[0][1] + fn[1][1],
                           (double)fn[0][2] + fn[1][2] };
        unit(soft);
        for (int face = 0; face < 3; face++)
            for (uint32_t k = 0; k < 4; k++) {
                uint32_t v = adv_mesh_face(&m, (size_t)face)[k], col = v % 4;
                const float* n = corner_normal(&out, (size_t)face, k);
                const float* want = col == 0   ? fn[0]
                                    : col == 3 ? fn[2]
                                    : col == 2 ? fn[face]
                                               : NULL;
                if (want)
                    assert_vec_near(n, (double[]){ want[0], want[1], want[2] }, 1e-6);
                else
                    assert_vec_near(n, soft, 1e-6);
            }
        adv_mesh_deinit(&out);
    }
    /* Below 44 both edges are hard, above 46 neither. */
    assert_int_equal(adv_mesh_normals(&out, &m, &(adv_normals_desc){ .crease_degrees = 43 }),
                     ADV_OK);
    assert_int_equal(out.vertex_count, 12);
    adv_mesh_deinit(&out);
    assert_int_equal(adv_mesh_normals(&out, &m, &(adv_normals_desc){ .crease_degrees = 47 }),
                     ADV_OK);
    assert_int_equal(out.vertex_count, 8);
    adv_mesh_deinit(&out);
    adv_mesh_deinit(&m);
}

/* Figure 7: two rows of six quads, poly0k above the line v0..v6 (flat) and poly1k below it,
 * bent down by 0, 10, 55, 55, 55, 10, 0 degrees at v0..v6. The edges v2-v3 and v3-v4 are
 * hard (55 degrees); every other edge is at most 38 degrees. */
static void make_figure7(adv_mesh* m)
{
    static const double bend[7] = { 0, 10, 55, 55, 55, 10, 0 };
    float pos[21 * 3];
    for (int k = 0; k < 7; k++) {
        double b = bend[k] * M_PI / 180;
        float* t = pos + 3 * k;        /* top row t_k: 0..6 */
        float* v = pos + 3 * (7 + k);  /* the line v_k: 7..13 */
        float* w = pos + 3 * (14 + k); /* bottom row b_k: 14..20 */
        t[0] = v[0] = w[0] = (float)k;
        t[1] = 1, t[2] = 0;
        v[1] = 0, v[2] = 0;
        w[1] = (float)-cos(b), w[2] = (float)-sin(b);
    }
    uint32_t idx[48], off[13];
    for (uint32_t k = 0; k < 6; k++) {
        uint32_t* top = idx + 4 * k;      /* poly0k */
        uint32_t* bot = idx + 24 + 4 * k; /* poly1k */
        top[0] = 7 + k, top[1] = 8 + k, top[2] = 1 + k, top[3] = k;
        bot[0] = 14 + k, bot[1] = 15 + k, bot[2] = 8 + k, bot[3] = 7 + k;
    }
    for (uint32_t f = 0; f <= 12; f++)
        off[f] = 4 * f;
    make_mesh(m, pos, 21, idx, off, 12);
}

/* Copies of line vertex v_k in out: distinct output vertices at its corners. */
static int copies_of(const adv_mesh* out, const adv_mesh* in, uint32_t src)
{
    uint32_t seen[8];
    int n = 0;
    for (size_t f = 0; f < in->face_count; f++)
        for (uint32_t k = 0; k < 4; k++)
            if (adv_mesh_face(in, f)[k] == src) {
                uint32_t w = adv_mesh_face(out, f)[k];
                bool dup = false;
                for (int i = 0; i < n; i++)
                    dup = dup || seen[i] == w;
                if (!dup)
                    seen[n++] = w;
            }
    return n;
}

static void test_figure7(void** state)
{
    (void)state;
    adv_mesh m, out;
    make_figure7(&m);
    float fn[12][3];
    adv_mesh_facet_normals(&fn[0][0], 12, &m);
    for (int k = 0; k < 6; k++) {
        double across = angle_deg(fn[k], fn[6 + k]);
        assert_true(k == 2 || k == 3 ? across > 50 : across < 40);
        if (k < 5)
            assert_true(angle_deg(fn[6 + k], fn[7 + k]) < 40);
    }
    /* The course: v2, v3 and v4 split into two, v1 and v5 do not; at v2 poly01 and poly02
     * share one normal, poly11 and poly12 another. */
    assert_int_equal(adv_mesh_normals(&out, &m, NULL), ADV_OK);
    assert_int_equal(out.vertex_count, 24);
    for (uint32_t k = 0; k < 7; k++)
        assert_int_equal(copies_of(&out, &m, 7 + k), k >= 2 && k <= 4 ? 2 : 1);
    /* poly01 corner 1 and poly02 corner 0 are v2 (index 9): the flat top normal. */
    assert_int_equal(adv_mesh_face(&m, 1)[1], 9);
    assert_int_equal(adv_mesh_face(&m, 2)[0], 9);
    assert_int_equal(adv_mesh_face(&out, 1)[1], adv_mesh_face(&out, 2)[0]);
    assert_vec_near(corner_normal(&out, 1, 1), (double[]){ 0, 0, 1 }, 1e-6);
    /* poly11 corner 2 and poly12 corner 3 are v2 too: their own shared normal. */
    assert_int_equal(adv_mesh_face(&out, 7)[2], adv_mesh_face(&out, 8)[3]);
    double below[3] = { (double)fn[7][0] + fn[8][0], (double)fn[7][1] + fn[8][1],
                        (double)fn[7][2] + fn[8][2] };
    unit(below);
    assert_vec_near(corner_normal(&out, 7, 2), below, 1e-6);
    /* v1 is one vertex: the crease fades along v2-v1. */
    double v1[3] = { 0, 0, 0 };
    for (int f = 0; f < 12; f++)
        if (f == 0 || f == 1 || f == 6 || f == 7)
            for (int c = 0; c < 3; c++)
                v1[c] += fn[f][c];
    unit(v1);
    assert_vec_near(corner_normal(&out, 0, 1), v1, 1e-6);
    adv_mesh_deinit(&out);

    /* Pure fans: a crease that ends inside the surface leaves its end vertex whole. */
    assert_int_equal(adv_mesh_normals(&out, &m, &(adv_normals_desc){ .crease_ends_smooth = true }),
                     ADV_OK);
    assert_int_equal(out.vertex_count, 22);
    for (uint32_t k = 0; k < 7; k++)
        assert_int_equal(copies_of(&out, &m, 7 + k), k == 3 ? 2 : 1);
    adv_mesh_deinit(&out);
    adv_mesh_deinit(&m);
}

/* ---- weighting ------------------------------------------------------------------------------ */

/* An open fan of three triangles around the origin with different normals, angles at the
 * apex and areas: each weighting gives its own apex normal, computed here from scratch. */
static void test_weighting(void** state)
{
    (void)state;
    const float pos[] = { 0,    0,      0,     3,     0,      0,      0.94f, 0.34f,
                          0.5f, -0.68f, 1.88f, -0.3f, -0.64f, -0.77f, 0.8f };
    const uint32_t idx[] = { 0, 1, 2, 0, 2, 3, 0, 3, 4 };
    const uint32_t off[] = { 0, 3, 6, 9 };
    adv_mesh m;
    make_mesh(&m, pos, 5, idx, off, 3);
    double want[3][3] = { { 0 } }; /* none, angle, area */
    for (int f = 0; f < 3; f++) {
        const float* a = pos + 3 * idx[3 * f + 1];
        const float* b = pos + 3 * idx[3 * f + 2];
        double u[3] = { a[0], a[1], a[2] }, v[3] = { b[0], b[1], b[2] }, c[3];
        cross(c, u, v);
        double len = sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
        double lu = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        double lv = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        double angle = acos((u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / (lu * lv));
        double w[3] = { 1.0, angle, len / 2 };
        for (int k = 0; k < 3; k++)
            for (int j = 0; j < 3; j++)
                want[k][j] += w[k] * c[j] / len;
    }
    adv_mesh out[3];
    for (int k = 0; k < 3; k++) {
        unit(want[k]);
        adv_normals_desc d = { .crease_degrees = 180, .weight = (adv_normal_weight)(k + 1) };
        assert_int_equal(adv_mesh_normals(&out[k], &m, &d), ADV_OK);
        assert_int_equal(out[k].vertex_count, 5);
        assert_vec_near(out[k].normals, want[k], 1e-6);
    }
    /* The three differ clearly (apex angles 33, 94, 119 degrees; areas 0.91, 1.13, 1.13),
     * so the test tells them apart. */
    assert_true(angle_deg(out[0].normals, out[1].normals) > 10);
    assert_true(angle_deg(out[0].normals, out[2].normals) > 3);
    assert_true(angle_deg(out[1].normals, out[2].normals) > 10);
    for (int k = 0; k < 3; k++)
        adv_mesh_deinit(&out[k]);
    adv_mesh_deinit(&m);
}

/* ---- borders, non-manifold edges, attributes, errors ------------------------------------- */

static void test_attributes_and_edges(void** state)
{
    (void)state;
    /* Three triangles on one edge (a fin): the edge cuts, each face keeps its own vertices
     * there; texture coordinates and colours follow their vertices. */
    const float pos[] = { 0, 0, 0, 0, 1, 0, 1, 0, 0, -1, 0, 0.1f, 0, 0, 1 };
    const uint32_t idx[] = { 0, 2, 1, 0, 1, 3, 1, 0, 4 };
    const uint32_t off[] = { 0, 3, 6, 9 };
    adv_mesh m, out;
    assert_int_equal(
        adv_mesh_init(&m, 5, ADV_MESH_TEXCOORDS | ADV_MESH_COLORS | ADV_MESH_NORMALS, 3, 9, NULL),
        ADV_OK);
    memcpy(m.positions, pos, sizeof pos);
    memcpy(m.indices, idx, sizeof idx);
    memcpy(m.face_offsets, off, sizeof off);
    for (int v = 0; v < 5; v++) {
        m.texcoords[2 * v] = (float)v / 4;
        m.colors[4 * v + 3] = (float)v;
        m.normals[3 * v] = 7; /* ignored */
    }
    assert_int_equal(adv_mesh_normals(&out, &m, &(adv_normals_desc){ .crease_degrees = 180 }),
                     ADV_OK);
    assert_int_equal(out.vertex_count, 3 + 3 + 3);
    for (size_t f = 0; f < 3; f++) {
        float fn[3];
        adv_mesh_face_normal(fn, &m, f);
        for (uint32_t k = 0; k < 3; k++) {
            uint32_t v = m.indices[3 * f + k], w = out.indices[3 * f + k];
            assert_vec_near(out.normals + 3 * w, (double[]){ fn[0], fn[1], fn[2] }, 1e-6);
            assert_float_equal(out.texcoords[2 * w], m.texcoords[2 * v], 0);
            assert_float_equal(out.colors[4 * w + 3], m.colors[4 * v + 3], 0);
        }
    }
    adv_mesh_deinit(&out);

    /* A bad index is a format error with its message. */
    m.indices[8] = 9;
    adv_test_log_capture();
    adv_test_log_clear();
    assert_int_equal(adv_mesh_normals(&out, &m, NULL), ADV_ERR_FORMAT);
    assert_true(adv_test_log_contains("face 2 index 2 is 9"));
    assert_null(out.positions);
    adv_mesh_deinit(&m);

    /* Unused vertices are dropped. Two triangles wound against each other across an edge
     * still meet there (with a crease angle that lets them): 4 vertices. */
    const uint32_t idx2[] = { 0, 1, 2, 0, 1, 4 };
    const uint32_t off2[] = { 0, 3, 6 };
    make_mesh(&m, pos, 5, idx2, off2, 2);
    assert_int_equal(adv_mesh_normals(&out, &m, &(adv_normals_desc){ .crease_degrees = 180 }),
                     ADV_OK);
    assert_int_equal(out.vertex_count, 4);
    const uint32_t want_idx[] = { 0, 1, 2, 0, 1, 3 };
    assert_memory_equal(out.indices, want_idx, sizeof want_idx);
    assert_memory_equal(out.positions + 9, pos + 12, 3 * sizeof(float));
    adv_mesh_deinit(&out);
    adv_mesh_deinit(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_facet_normals),
        cmocka_unit_test(test_newell_pentagon),
        cmocka_unit_test(test_cube),
        cmocka_unit_test(test_sphere),
        cmocka_unit_test(test_soup),
        cmocka_unit_test(test_crease_44_46),
        cmocka_unit_test(test_figure7),
        cmocka_unit_test(test_weighting),
        cmocka_unit_test(test_attributes_and_edges),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
