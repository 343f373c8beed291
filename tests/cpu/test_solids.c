/* Solids: closed and outward (adv_mesh_is_closed, signed volume against the analytic one),
 * unit outward normals, triangles only; adv_mesh_transform (mirror, shear, singular); and
 * adv_mesh_is_closed rejecting a hole, a flipped face and a one-ulp crack. */
#include "advgl_test.h"

#include <advgl/solids.h>

#include <math.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static void sub3(const float* a, const float* b, double* o)
{
    for (int i = 0; i < 3; i++)
        o[i] = (double)a[i] - b[i];
}

static void cross3(const double* a, const double* b, double* o)
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

static double dot3(const double* a, const double* b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Twice the area vector of triangle t (counter-clockwise: points to the front). */
static void face_cross(const adv_mesh* m, size_t t, double n[3])
{
    const uint32_t* f = adv_mesh_face(m, t);
    double e1[3], e2[3];
    sub3(m->positions + 3 * f[1], m->positions + 3 * f[0], e1);
    sub3(m->positions + 3 * f[2], m->positions + 3 * f[0], e2);
    cross3(e1, e2, n);
}

/* The divergence theorem: sum of p0 . (p1 x p2) / 6, positive when the outside is CCW. */
static double signed_volume(const adv_mesh* m)
{
    double v = 0.0;
    for (size_t t = 0; t < m->face_count; t++) {
        const uint32_t* f = adv_mesh_face(m, t);
        double p[3][3];
        for (int k = 0; k < 3; k++)
            for (int i = 0; i < 3; i++)
                p[k][i] = m->positions[3 * f[k] + i];
        double c[3];
        cross3(p[1], p[2], c);
        v += dot3(p[0], c) / 6.0;
    }
    return v;
}

/* Triangles only, valid indices, unit normals that agree with every triangle they touch. */
static void assert_well_formed(const adv_mesh* m)
{
    assert_int_equal(adv_mesh_validate(m, "solid"), ADV_OK);
    assert_non_null(m->normals);
    assert_null(m->texcoords);
    for (size_t t = 0; t < m->face_count; t++) {
        assert_int_equal(adv_mesh_face_size(m, t), 3);
        double n[3];
        face_cross(m, t, n);
        assert_true(sqrt(dot3(n, n)) > 0.0); /* no degenerate triangle */
        const uint32_t* f = adv_mesh_face(m, t);
        for (int k = 0; k < 3; k++) {
            const float* vn = m->normals + 3 * f[k];
            double d[3] = { vn[0], vn[1], vn[2] };
            assert_float_equal(sqrt(dot3(d, d)), 1.0, 1e-5);
            assert_true(dot3(d, n) > 0.0);
        }
    }
}

static void assert_solid(const adv_mesh* m, double volume, double rel_tol)
{
    assert_well_formed(m);
    assert_true(adv_mesh_is_closed(m));
    double v = signed_volume(m);
    if (fabs(v - volume) > rel_tol * volume)
        fail_msg("volume %.9g, expected %.9g within %g", v, volume, rel_tol * volume);
}

/* A regular n-gon inscribed in the unit circle has area n/2 sin(2 pi / n). */
static double polygon_area(uint32_t n) { return 0.5 * n * sin(2.0 * M_PI / n); }

static void test_box(void** st)
{
    (void)st;
    adv_mesh m;
    assert_int_equal(adv_solid_box(&m, NULL), ADV_OK);
    assert_int_equal(m.vertex_count, 24);
    assert_int_equal(m.face_count, 12);
    assert_solid(&m, 8.0, 1e-12);
    float lo[3], hi[3];
    assert_true(adv_mesh_bounds(&m, lo, hi));
    for (int i = 0; i < 3; i++) {
        assert_true(lo[i] == -1.0f);
        assert_true(hi[i] == 1.0f);
    }
    /* Flat faces: each vertex normal is the unit face normal. */
    for (size_t t = 0; t < m.face_count; t++) {
        double n[3];
        face_cross(&m, t, n);
        double len = sqrt(dot3(n, n));
        const float* vn = m.normals + 3 * adv_mesh_face(&m, t)[0];
        for (int i = 0; i < 3; i++)
            assert_float_equal(vn[i], n[i] / len, 1e-7);
    }
    adv_mesh_deinit(&m);
}

static void test_sphere(void** st)
{
    (void)st;
    const double exact = 4.0 / 3.0 * M_PI;
    double last_error = 1e9;
    const uint32_t sizes[3][2] = { { 3, 2 }, { 16, 8 }, { 64, 32 } };
    for (int s = 0; s < 3; s++) {
        adv_mesh m;
        assert_int_equal(adv_solid_sphere(&m, sizes[s][0], sizes[s][1], NULL), ADV_OK);
        assert_well_formed(&m);
        assert_true(adv_mesh_is_closed(&m));
        /* Inscribed: a little smaller, and closer with every refinement. */
        double error = exact - signed_volume(&m);
        assert_true(error > 0.0);
        assert_true(error < last_error);
        last_error = error;
        for (size_t v = 0; v < m.vertex_count; v++) {
            const float* p = m.positions + 3 * v;
            assert_float_equal(sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), 1.0, 1e-6);
            for (int i = 0; i < 3; i++) /* radial normals */
                assert_float_equal(m.normals[3 * v + i], p[i], 1e-6);
        }
        float lo[3], hi[3];
        adv_mesh_bounds(&m, lo, hi);
        assert_true(lo[2] == -1.0f && hi[2] == 1.0f); /* poles on z */
        adv_mesh_deinit(&m);
    }
    assert_true(last_error < 0.01 * exact);
}

static void test_cylinder(void** st)
{
    (void)st;
    const uint32_t slices[] = { 3, 7, 32, 256 };
    for (int s = 0; s < 4; s++) {
        adv_mesh m;
        assert_int_equal(adv_solid_cylinder(&m, slices[s], NULL), ADV_OK);
        assert_int_equal(m.face_count, 4 * slices[s]);
        assert_solid(&m, polygon_area(slices[s]), 1e-6);
        float lo[3], hi[3];
        adv_mesh_bounds(&m, lo, hi);
        assert_true(lo[2] == -0.5f && hi[2] == 0.5f && hi[0] == 1.0f);
        adv_mesh_deinit(&m);
    }
    adv_mesh m;
    assert_int_equal(adv_solid_cylinder(&m, 256, NULL), ADV_OK);
    assert_float_equal(signed_volume(&m), M_PI, 1e-3);
    adv_mesh_deinit(&m);
}

static void test_cone(void** st)
{
    (void)st;
    const uint32_t slices[] = { 3, 5, 32, 256 };
    for (int s = 0; s < 4; s++) {
        adv_mesh m;
        assert_int_equal(adv_solid_cone(&m, slices[s], NULL), ADV_OK);
        assert_int_equal(m.face_count, 2 * slices[s]);
        assert_solid(&m, polygon_area(slices[s]) / 3.0, 1e-6);
        /* Side normals lean 45 degrees up; the apex is on the axis at z = 0.5. */
        for (size_t v = 0; v < m.vertex_count; v++) {
            const float* p = m.positions + 3 * v;
            const float* n = m.normals + 3 * v;
            if (p[2] == 0.5f)
                assert_true(p[0] == 0.0f && p[1] == 0.0f);
            if (n[2] > 0.0f)
                assert_float_equal(n[2], sqrt(0.5), 1e-6);
        }
        adv_mesh_deinit(&m);
    }
    adv_mesh m;
    assert_int_equal(adv_solid_cone(&m, 256, NULL), ADV_OK);
    assert_float_equal(signed_volume(&m), M_PI / 3.0, 1e-3);
    adv_mesh_deinit(&m);
}

static void test_torus(void** st)
{
    (void)st;
    const float major = 1.0f, minor = 0.35f;
    double exact = 2.0 * M_PI * M_PI * major * minor * minor;
    /* The polygonal torus: a polygon of `sides` swept through a polygon of `slices`; Pappus
     * with the inscribed polygons gives the volume of the tessellation itself. */
    const uint32_t sizes[3][2] = { { 3, 3 }, { 12, 8 }, { 96, 48 } };
    for (int s = 0; s < 3; s++) {
        adv_mesh m;
        assert_int_equal(adv_solid_torus(&m, major, minor, sizes[s][0], sizes[s][1], NULL), ADV_OK);
        assert_well_formed(&m);
        assert_true(adv_mesh_is_closed(&m));
        double v = signed_volume(&m);
        assert_true(v > 0.0 && v < exact);
        if (s == 2)
            assert_float_equal(v, exact, 0.005 * exact);
        for (size_t i = 0; i < m.vertex_count; i++) {
            const float* p = m.positions + 3 * i;
            const float* n = m.normals + 3 * i;
            /* The normal points from the tube's centre circle (in z = 0) to the vertex. */
            double len = sqrt((double)p[0] * p[0] + (double)p[1] * p[1]);
            double d[3] = { p[0] - major * p[0] / len, p[1] - major * p[1] / len, p[2] };
            double nd[3] = { n[0], n[1], n[2] };
            assert_float_equal(dot3(d, nd), minor, 1e-5);
        }
        adv_mesh_deinit(&m);
    }
}

static void test_allocator_used_and_freed(void** st)
{
    (void)st;
    adv_test_counting n = { 0, 0 };
    adv_allocator a = adv_test_counting_allocator(&n);
    adv_mesh m[5];
    assert_int_equal(adv_solid_box(&m[0], &a), ADV_OK);
    assert_int_equal(adv_solid_sphere(&m[1], 8, 4, &a), ADV_OK);
    assert_int_equal(adv_solid_cylinder(&m[2], 8, &a), ADV_OK);
    assert_int_equal(adv_solid_cone(&m[3], 8, &a), ADV_OK);
    assert_int_equal(adv_solid_torus(&m[4], 2.0f, 0.5f, 8, 6, &a), ADV_OK);
    for (int i = 0; i < 5; i++) {
        assert_ptr_equal(m[i].allocator, &a);
        assert_true(adv_mesh_is_closed(&m[i]));
        adv_mesh_deinit(&m[i]);
    }
    assert_true(n.allocs >= 5 * 4);
    assert_int_equal(n.allocs, n.frees);
}

static const float identity[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };

static void test_mirror_stays_closed_and_outward(void** st)
{
    (void)st;
    /* Mirror x, scale y by 2, translate: det = -2. */
    float mirror[16];
    memcpy(mirror, identity, sizeof mirror);
    mirror[0] = -1.0f;
    mirror[5] = 2.0f;
    mirror[12] = 3.0f;
    mirror[13] = -1.0f;
    adv_mesh m;
    assert_int_equal(adv_solid_cone(&m, 24, NULL), ADV_OK);
    double before = signed_volume(&m);
    assert_int_equal(adv_mesh_transform(&m, mirror), ADV_OK);
    assert_true(adv_mesh_is_closed(&m));
    assert_float_equal(signed_volume(&m), 2.0 * before, 1e-5);
    assert_well_formed(&m); /* normals still unit and outward */
    adv_mesh_deinit(&m);

    assert_int_equal(adv_solid_torus(&m, 1.0f, 0.3f, 16, 8, NULL), ADV_OK);
    before = signed_volume(&m);
    assert_int_equal(adv_mesh_transform(&m, mirror), ADV_OK);
    assert_true(adv_mesh_is_closed(&m));
    assert_float_equal(signed_volume(&m), 2.0 * before, 1e-4);
    assert_well_formed(&m);
    adv_mesh_deinit(&m);
}

/* Normals go by the inverse transpose: under a shear and a non-uniform scale the box's
 * vertex normals stay the unit normals of its (flat) faces. */
static void test_shear_normals(void** st)
{
    (void)st;
    const float shear[16] = { 2, 0, 0, 0, 0.7f, 1, 0, 0, 0, -0.4f, 0.5f, 0, 1, 2, 3, 1 };
    adv_mesh m;
    assert_int_equal(adv_solid_box(&m, NULL), ADV_OK);
    assert_int_equal(adv_mesh_transform(&m, shear), ADV_OK);
    assert_true(adv_mesh_is_closed(&m));
    assert_float_equal(signed_volume(&m), 8.0 * 2.0 * 1.0 * 0.5, 1e-5);
    for (size_t t = 0; t < m.face_count; t++) {
        double n[3];
        face_cross(&m, t, n);
        double len = sqrt(dot3(n, n));
        for (int k = 0; k < 3; k++) {
            const float* vn = m.normals + 3 * adv_mesh_face(&m, t)[k];
            for (int i = 0; i < 3; i++)
                assert_float_equal(vn[i], n[i] / len, 1e-6);
        }
    }
    adv_mesh_deinit(&m);
}

static void test_transform_rejects_and_leaves_mesh(void** st)
{
    (void)st;
    adv_test_log_capture();
    adv_mesh m, ref;
    assert_int_equal(adv_solid_box(&m, NULL), ADV_OK);
    assert_int_equal(adv_mesh_copy(&ref, &m, NULL), ADV_OK);
    float singular[16];
    memcpy(singular, identity, sizeof singular);
    singular[10] = 0.0f;
    adv_test_log_clear();
    assert_int_equal(adv_mesh_transform(&m, singular), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("mesh transform: the matrix is singular"));
    float huge[16];
    memcpy(huge, identity, sizeof huge);
    huge[0] = 1e38f;
    huge[12] = 3e38f; /* 1e38 + 3e38 overflows a float */
    adv_test_log_clear();
    assert_int_equal(adv_mesh_transform(&m, huge), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("not a finite float"));
    float projective[16];
    memcpy(projective, identity, sizeof projective);
    projective[11] = -1.0f;
    assert_int_equal(adv_mesh_transform(&m, projective), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("not affine"));
    assert_memory_equal(m.positions, ref.positions, 24 * 3 * sizeof(float));
    assert_memory_equal(m.normals, ref.normals, 24 * 3 * sizeof(float));
    assert_memory_equal(m.indices, ref.indices, 36 * sizeof(uint32_t));
    adv_mesh_deinit(&m);
    adv_mesh_deinit(&ref);
}

static void test_broken_meshes_are_not_closed(void** st)
{
    (void)st;
    adv_mesh m;
    assert_int_equal(adv_solid_sphere(&m, 12, 6, NULL), ADV_OK);
    assert_true(adv_mesh_is_closed(&m));

    /* One face removed: drop the last triangle. */
    m.face_count--;
    assert_false(adv_mesh_is_closed(&m));
    m.face_count++;
    assert_true(adv_mesh_is_closed(&m));

    /* One face flipped. */
    uint32_t* f = m.indices + 3 * 40;
    uint32_t t = f[1];
    f[1] = f[2];
    f[2] = t;
    assert_false(adv_mesh_is_closed(&m));
    f[2] = f[1];
    f[1] = t;
    assert_true(adv_mesh_is_closed(&m));

    /* A crack of one ulp: a seam copy (vertex 24 = 12 slices at each pole, then the first
     * ring's 13th vertex, the twin of vertex 12) or a pole copy no longer matches. */
    const size_t copies[2] = { 24, 3 };
    for (int c = 0; c < 2; c++) {
        float* p = m.positions + 3 * copies[c];
        float keep = p[0];
        p[0] = nextafterf(p[0], 10.0f);
        assert_false(adv_mesh_is_closed(&m));
        p[0] = keep;
        assert_true(adv_mesh_is_closed(&m));
    }

    /* A face used twice (a duplicated triangle) is not a closed surface either. */
    m.indices[3 * 41 + 0] = m.indices[3 * 40 + 0];
    m.indices[3 * 41 + 1] = m.indices[3 * 40 + 1];
    m.indices[3 * 41 + 2] = m.indices[3 * 40 + 2];
    assert_false(adv_mesh_is_closed(&m));
    adv_mesh_deinit(&m);

    adv_mesh empty = { 0 };
    assert_false(adv_mesh_is_closed(&empty));
}

/* -0 and +0 are one position (they rasterise alike). */
static void test_signed_zero_is_one_position(void** st)
{
    (void)st;
    adv_mesh m;
    assert_int_equal(adv_solid_cylinder(&m, 4, NULL), ADV_OK);
    for (size_t v = 0; v < m.vertex_count; v++)
        if (m.positions[3 * v + 1] == 0.0f && v % 2 == 0)
            m.positions[3 * v + 1] = -0.0f;
    assert_true(adv_mesh_is_closed(&m));
    adv_mesh_deinit(&m);
}

/* The box [-1, 1]^3 cut by planes: closed, outward, with the analytic volume of what is kept;
 * a plane with a zero normal or keeping nothing is refused with a message. */
static void test_halfspace(void** state)
{
    (void)state;
    const adv_box3 box = { { -1, -1, -1 }, { 1, 1, 1 } };
    const struct {
        float plane[4];
        double volume;
    } cases[] = {
        { { 1, 0, 0, -0.3f }, 0.7 * 4.0 }, /* x >= 0.3 */
        { { 1, 1, 1, 0 }, 4.0 },           /* through the centre: half, by symmetry */
        { { 1, 2, 3, 0 }, 4.0 },
        { { 1, 1, 1, -2 }, 1.0 / 6.0 }, /* the corner tetrahedron at (1, 1, 1) */
        { { 0, 0, 1, 5 }, 8.0 },        /* keeps all: the box itself */
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        adv_mesh m;
        assert_int_equal(adv_solid_halfspace(&m, &box, cases[i].plane, NULL), ADV_OK);
        assert_true(adv_mesh_is_closed(&m));
        assert_float_equal(signed_volume(&m), cases[i].volume, 1e-5);
        adv_mesh_deinit(&m);
    }
    adv_test_log_capture();
    adv_mesh m;
    adv_test_log_clear();
    assert_int_equal(adv_solid_halfspace(&m, &box, (float[4]){ 0, 0, 0, 1 }, NULL),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("must be finite and non-zero"));
    adv_test_log_clear();
    assert_int_equal(adv_solid_halfspace(&m, &box, (float[4]){ 0, 0, 1, -5 }, NULL),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("keeps nothing"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_box),
        cmocka_unit_test(test_sphere),
        cmocka_unit_test(test_cylinder),
        cmocka_unit_test(test_cone),
        cmocka_unit_test(test_torus),
        cmocka_unit_test(test_allocator_used_and_freed),
        cmocka_unit_test(test_mirror_stays_closed_and_outward),
        cmocka_unit_test(test_shear_normals),
        cmocka_unit_test(test_transform_rejects_and_leaves_mesh),
        cmocka_unit_test(test_broken_meshes_are_not_closed),
        cmocka_unit_test(test_signed_zero_is_one_position),
        cmocka_unit_test(test_halfspace),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
