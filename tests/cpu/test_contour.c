/* Contouring's CPU half (advgl/contour.h, course 5.11-5.12) against independent definitions:
 * the maps and texgen planes against the signed distance computed in double; the fields on
 * solids whose values are known analytically (a sphere's distance from its centre, its
 * thickness 2r and curvature 1/r, a torus's thickness twice its tube radius; an open square
 * has no thickness: the negative control); the line chain's texels (a line of the same texel
 * count on every level, centred on s = 0); the colour tables against the map's key colours. */
#include "advgl_test.h"

#include <advgl/contour.h>
#include <advgl/solids.h>

#include <math.h>
#include <stdlib.h>

static void test_maps(void** state)
{
    (void)state;
    adv_contour_map iso = adv_contour_map_iso(0.25f, 0.5f);
    assert_true(fabsf(adv_contour_map_value(iso, 0.25f)) < 1e-7f);
    assert_true(fabsf(adv_contour_map_value(iso, 1.75f) - 3.0f) < 1e-6f);
    adv_contour_map range = adv_contour_map_range(-2.0f, 6.0f);
    assert_true(fabsf(adv_contour_map_value(range, -2.0f)) < 1e-7f);
    assert_true(fabsf(adv_contour_map_value(range, 6.0f) - 1.0f) < 1e-6f);

    /* The plane through iso: s = (signed distance - 0.25) / 0.5, the distance in double. */
    const float n[3] = { 1.0f, -2.0f, 2.0f }; /* |n| = 3 */
    const float d = 1.5f;
    float plane[4];
    adv_contour_map_plane(plane, iso, n, d);
    srand(7);
    for (int i = 0; i < 1000; i++) {
        double p[3];
        for (int k = 0; k < 3; k++)
            p[k] = 10.0 * rand() / RAND_MAX - 5.0;
        double dist = (p[0] - 2.0 * p[1] + 2.0 * p[2] + 1.5) / 3.0;
        double want = (dist - 0.25) / 0.5;
        double got = plane[0] * p[0] + plane[1] * p[1] + plane[2] * p[2] + plane[3];
        assert_true(fabs(got - want) < 1e-5);
    }

    /* Bands: floor(s * bands), clamped at both ends. */
    assert_int_equal(adv_contour_band(range, 4, -2.0f), 0);
    assert_int_equal(adv_contour_band(range, 4, -0.01f), 0);
    assert_int_equal(adv_contour_band(range, 4, 0.01f), 1);
    assert_int_equal(adv_contour_band(range, 4, 3.99f), 2);
    assert_int_equal(adv_contour_band(range, 4, 4.01f), 3);
    assert_int_equal(adv_contour_band(range, 4, 60.0f), 3);
    assert_int_equal(adv_contour_band(range, 4, -60.0f), 0);
    assert_int_equal(adv_contour_band(range, 4, NAN), 0);

    float field[3] = { 1.0f, -3.0f, 0.5f }, tc[6], lo, hi;
    adv_contour_field_range(field, 3, &lo, &hi);
    assert_true(lo == -3.0f && hi == 1.0f);
    adv_contour_field_texcoords(tc, field, 3, range);
    assert_true(fabsf(tc[0] - 0.375f) < 1e-6f && tc[1] == 0.0f && fabsf(tc[2] + 0.125f) < 1e-6f);
}

static void test_fields_sphere(void** state)
{
    (void)state;
    adv_mesh m;
    assert_int_equal(adv_solid_sphere(&m, 32, 16, NULL), ADV_OK);
    float* f = malloc(m.vertex_count * sizeof *f);
    assert_non_null(f);

    adv_contour_field_point(f, &m, (float[3]){ 0, 0, 0 });
    for (size_t i = 0; i < m.vertex_count; i++)
        assert_true(fabsf(f[i] - 1.0f) < 1e-6f);
    adv_contour_field_plane(f, &m, (float[3]){ 0, 0, 2 }, -1.0f); /* z = 0.5 */
    for (size_t i = 0; i < m.vertex_count; i++)
        assert_true(fabsf(f[i] - (m.positions[3 * i + 2] - 0.5f)) < 1e-6f);

    /* Every vertex has its antipode (even slices and stacks): the chord through the centre. */
    assert_int_equal(adv_contour_field_thickness(f, &m, NULL), ADV_OK);
    for (size_t i = 0; i < m.vertex_count; i++)
        assert_true(fabsf(f[i] - 2.0f) < 1e-4f);

    assert_int_equal(adv_contour_field_curvature(f, &m), ADV_OK);
    for (size_t i = 0; i < m.vertex_count; i++)
        assert_true(fabsf(f[i] - 1.0f) < 1e-4f);
    /* Radius 2: curvature 1/2, thickness 4. */
    const float scale2[16] = { 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1 };
    assert_int_equal(adv_mesh_transform(&m, scale2), ADV_OK);
    assert_int_equal(adv_contour_field_curvature(f, &m), ADV_OK);
    for (size_t i = 0; i < m.vertex_count; i++)
        assert_true(fabsf(f[i] - 0.5f) < 1e-4f);
    assert_int_equal(adv_contour_field_thickness(f, &m, NULL), ADV_OK);
    for (size_t i = 0; i < m.vertex_count; i++)
        assert_true(fabsf(f[i] - 4.0f) < 2e-4f);
    /* Normals turned inwards: the curvature changes sign; the inward ray now points outwards
     * and leaves the closed sphere without a hit (the miss value). */
    for (size_t i = 0; i < 3 * m.vertex_count; i++)
        m.normals[i] = -m.normals[i];
    assert_int_equal(adv_contour_field_curvature(f, &m), ADV_OK);
    for (size_t i = 0; i < m.vertex_count; i++)
        assert_true(fabsf(f[i] + 0.5f) < 1e-4f);
    assert_int_equal(
        adv_contour_field_thickness(f, &m, &(adv_contour_thickness_desc){ .miss = -1 }), ADV_OK);
    for (size_t i = 0; i < m.vertex_count; i++)
        assert_true(f[i] == -1.0f);

    /* No normals: an error naming the field. */
    float* normals = m.normals;
    m.normals = NULL;
    adv_test_log_capture();
    adv_test_expect_invalid(adv_contour_field_thickness(f, &m, NULL), "no normals");
    adv_test_expect_invalid(adv_contour_field_curvature(f, &m), "no normals");
    m.normals = normals;
    free(f);
    adv_mesh_deinit(&m);
}

static void test_fields_torus(void** state)
{
    (void)state;
    adv_mesh m;
    assert_int_equal(adv_solid_torus(&m, 1.0f, 0.4f, 48, 24, NULL), ADV_OK);
    float* f = malloc(m.vertex_count * sizeof *f);
    assert_non_null(f);
    assert_int_equal(adv_contour_field_thickness(f, &m, NULL), ADV_OK);
    for (size_t i = 0; i < m.vertex_count; i++)
        assert_true(fabsf(f[i] - 0.8f) < 1e-4f);
    /* Mean curvature (1/r + cos(v) / (R + r cos v)) / 2: 1.61 on the outer equator, 0.42 on
     * the inner one (R = 1, r = 0.4). The estimate (a mean over the edges' directions, not
     * over all directions) lies within 0.25 of it, a tenth of the tube's 1/r, and orders the
     * two equators. */
    double outer = 0, inner = 10;
    assert_int_equal(adv_contour_field_curvature(f, &m), ADV_OK);
    for (size_t i = 0; i < m.vertex_count; i++) {
        const float* p = m.positions + 3 * i;
        double rho = sqrt((double)p[0] * p[0] + (double)p[1] * p[1]);
        double c = (rho - 1.0) / 0.4; /* cos v */
        double h = 0.5 * (1.0 / 0.4 + c / rho);
        assert_true(fabs(f[i] - h) < 0.25);
        if (rho > 1.39)
            outer = f[i];
        if (rho < 0.61)
            inner = f[i];
    }
    assert_true(outer > 1.2 && inner < 0.8);
    free(f);
    adv_mesh_deinit(&m);

    /* The negative control: one open square has no opposite wall. */
    adv_mesh sq;
    assert_int_equal(adv_mesh_init(&sq, 4, ADV_MESH_NORMALS, 1, 4, NULL), ADV_OK);
    adv_mesh_set_uniform_faces(&sq, 4);
    const float pos[12] = { -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0 };
    for (int i = 0; i < 12; i++)
        sq.positions[i] = pos[i];
    for (uint32_t i = 0; i < 4; i++) {
        sq.indices[i] = i;
        sq.normals[3 * i + 2] = 1.0f;
    }
    float g[4];
    assert_int_equal(
        adv_contour_field_thickness(g, &sq, &(adv_contour_thickness_desc){ .miss = 9 }), ADV_OK);
    assert_int_equal(adv_contour_field_curvature(g + 0, &sq), ADV_OK);
    for (int i = 0; i < 4; i++)
        assert_true(g[i] == 0.0f);
    adv_contour_field_thickness(g, &sq, &(adv_contour_thickness_desc){ .miss = 9 });
    for (int i = 0; i < 4; i++)
        assert_true(g[i] == 9.0f);
    adv_mesh_deinit(&sq);
}

static void test_lines_chain(void** state)
{
    (void)state;
    for (uint32_t w = 1; w <= 3; w++) {
        adv_contour_lines_desc d = { .size = 64, .line_texels = w };
        uint32_t levels = adv_contour_lines_levels(&d);
        uint32_t want_levels = 0;
        while ((64u >> want_levels) >= 2 * w)
            want_levels++;
        assert_int_equal(levels, want_levels);
        for (uint32_t k = 0; k < levels; k++) {
            uint8_t row[64];
            uint32_t n = 64u >> k;
            assert_int_equal(adv_contour_lines_side(&d, k), n);
            assert_int_equal(adv_contour_lines_build(row, sizeof row, &d, k), ADV_OK);
            /* The line's texels: w of them, symmetric about the texel edge s = 0 (texel
             * centres at (i + 0.5) / n, i = 0 .. n - 1, distance from 0 taken cyclically). */
            uint32_t dark = 0;
            double centre = 0.0;
            for (uint32_t i = 0; i < n; i++) {
                double c = (i + 0.5) / n;
                double dist = c < 0.5 ? c : c - 1.0;
                if (row[i] == 0) {
                    dark++;
                    centre += dist;
                } else {
                    assert_int_equal(row[i], 255);
                }
            }
            assert_int_equal(dark, w);
            /* centred on 0 for even widths; half a texel towards +s for odd ones */
            double want = (w % 2) ? 0.5 / n : 0.0;
            assert_true(fabs(centre / dark - want) < 1e-12);
        }
        adv_test_log_capture();
        uint8_t row[64];
        adv_test_expect_invalid(adv_contour_lines_build(row, sizeof row, &d, levels), "level");
        adv_test_expect_invalid(adv_contour_lines_build(row, 8, &d, 0), "capacity");
    }
    /* 2D: a grid; rows 0 and n - 1 and columns 0 and n - 1 are lines (w = 2). */
    uint8_t g[64];
    const adv_contour_lines_desc grid = { .size = 16, .dims = 2 };
    assert_int_equal(adv_contour_lines_side(&grid, 1), 8);
    assert_int_equal(adv_contour_lines_build(g, sizeof g, &grid, 1), ADV_OK);
    for (uint32_t y = 0; y < 8; y++)
        for (uint32_t x = 0; x < 8; x++) {
            bool line = x == 0 || x == 7 || y == 0 || y == 7;
            assert_int_equal(g[8 * y + x], line ? 0 : 255);
        }
    adv_test_log_capture();
    uint8_t bad[256];
    adv_test_expect_invalid(
        adv_contour_lines_build(bad, sizeof bad, &(adv_contour_lines_desc){ .size = 48 }, 0),
        "power of two");
    adv_test_expect_invalid(
        adv_contour_lines_build(bad, sizeof bad,
                                &(adv_contour_lines_desc){ .size = 8, .line_texels = 5 }, 0),
        "line_texels");
}

static void test_colormaps(void** state)
{
    (void)state;
    /* The ends are the first and last key colours; viridis's luminance rises. */
    float a[3], b[3];
    adv_contour_colormap_eval(a, ADV_COLORMAP_VIRIDIS, -1.0f);
    assert_true(fabsf(a[0] - 0.267f) < 1e-6f && fabsf(a[2] - 0.329f) < 1e-6f);
    adv_contour_colormap_eval(b, ADV_COLORMAP_VIRIDIS, 2.0f);
    assert_true(fabsf(b[0] - 0.993f) < 1e-6f && fabsf(b[1] - 0.906f) < 1e-6f);
    double last = -1.0;
    for (int i = 0; i <= 100; i++) {
        adv_contour_colormap_eval(a, ADV_COLORMAP_VIRIDIS, i / 100.0f);
        double y = 0.2126 * a[0] + 0.7152 * a[1] + 0.0722 * a[2];
        assert_true(y > last);
        last = y;
    }
    for (int map = 0; map < ADV_COLORMAP_COUNT; map++) {
        uint8_t t[3 * 7];
        adv_contour_colormap_build(t, 7, (adv_colormap)map);
        for (uint32_t i = 0; i < 7; i++) {
            adv_contour_colormap_eval(a, (adv_colormap)map, (i + 0.5f) / 7.0f);
            for (int c = 0; c < 3; c++)
                assert_int_equal(t[3 * i + c], (int)lrintf(a[c] * 255));
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_maps),         cmocka_unit_test(test_fields_sphere),
        cmocka_unit_test(test_fields_torus), cmocka_unit_test(test_lines_chain),
        cmocka_unit_test(test_colormaps),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
