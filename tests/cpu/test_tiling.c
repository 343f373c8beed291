/* Image tiling (course 4.4, advgl/tiling.h): grids of sizes that do not divide, tiles that
 * partition the image; the split frustum and the NDC matrix agree with each other and with
 * the course's formulas; a point projects through a tile (with or without a margin) to the
 * same full-image pixel as through the full projection, for perspective and orthographic
 * projections; neighbouring tiles' bounds are bit-identical at their shared edge. */
#include "advgl_test.h"

#include <advgl/matrix_stack.h>
#include <advgl/tiling.h>

#include <math.h>
#include <stdlib.h>

static const adv_tile_frustum PERSP = { false, -0.7371, 0.4129, -0.3313, 0.5117, 1.3, 37.0 };
static const adv_tile_frustum ORTHO = { true, -3.17, 2.71, -1.93, 2.29, 0.5, 20.0 };

static void test_grid_sizes_that_do_not_divide(void** st)
{
    (void)st;
    adv_tile_grid g;
    adv_tile_grid_init(&g, 301, 197, 64, 48);
    assert_int_equal(g.columns, 5);
    assert_int_equal(g.rows, 5);
    assert_int_equal(adv_tile_grid_count(&g), 25);
    adv_tile_rect last = adv_tile_grid_tile(&g, 4, 4);
    assert_int_equal(last.x, 256);
    assert_int_equal(last.y, 192);
    assert_int_equal(last.width, 45);
    assert_int_equal(last.height, 5);
    adv_tile_rect mid = adv_tile_grid_tile(&g, 2, 1);
    assert_int_equal(mid.x, 128);
    assert_int_equal(mid.y, 48);
    assert_int_equal(mid.width, 64);
    assert_int_equal(mid.height, 48);
    /* A tile larger than the image is clamped: one tile. */
    adv_tile_grid_init(&g, 30, 20, 64, 64);
    assert_int_equal(adv_tile_grid_count(&g), 1);
    assert_int_equal(adv_tile_grid_tile(&g, 0, 0).width, 30);
    assert_int_equal(adv_tile_grid_tile(&g, 0, 0).height, 20);
}

/* Every pixel belongs to exactly one tile. */
static void test_tiles_partition_the_image(void** st)
{
    (void)st;
    const uint32_t w = 301, h = 197;
    unsigned char* hits = calloc((size_t)w * h, 1);
    assert_non_null(hits);
    adv_tile_grid g;
    adv_tile_grid_init(&g, w, h, 64, 48);
    for (uint32_t r = 0; r < g.rows; r++)
        for (uint32_t c = 0; c < g.columns; c++) {
            adv_tile_rect t = adv_tile_grid_tile(&g, c, r);
            for (uint32_t y = 0; y < t.height; y++)
                for (uint32_t x = 0; x < t.width; x++)
                    hits[(size_t)(t.y + y) * w + (size_t)(t.x + x)]++;
        }
    for (size_t i = 0; i < (size_t)w * h; i++)
        assert_int_equal(hits[i], 1);
    free(hits);
}

/* The split bounds of neighbouring tiles are the same double at the shared edge, and the
 * outer tiles reach exactly the full frustum's bounds. Tiles of 7 in 1000: 1000/7 and the
 * bounds are not representable, so a running sum would drift. */
static void test_tiles_abut_exactly(void** st)
{
    (void)st;
    adv_tile_grid g;
    adv_tile_grid_init(&g, 1000, 999, 7, 11);
    adv_tile_frustum prev = { 0 }, cur;
    for (uint32_t c = 0; c < g.columns; c++) {
        adv_tile_frustum_split(&cur, &PERSP, 1000, 999, adv_tile_grid_tile(&g, c, 0));
        if (c == 0)
            assert_true(cur.left == PERSP.left);
        else
            assert_true(cur.left == prev.right);
        prev = cur;
    }
    assert_true(prev.right == PERSP.right);
    for (uint32_t r = 0; r < g.rows; r++) {
        adv_tile_frustum_split(&cur, &ORTHO, 1000, 999, adv_tile_grid_tile(&g, 3, r));
        if (r == 0)
            assert_true(cur.bottom == ORTHO.bottom);
        else
            assert_true(cur.bottom == prev.top);
        prev = cur;
    }
    assert_true(prev.top == ORTHO.top);
    assert_true(prev.orthographic && prev.znear == ORTHO.znear && prev.zfar == ORTHO.zfar);
}

/* The course's formulas for n equal tiles: xScale = W / tileWidth, xOffset = -2 left / W +
 * (1 - 1 / n), applied as glScalef(xScale); glTranslatef(xOffset): x' = xScale (x + xOffset). */
static void test_ndc_matrix_is_the_course_formula(void** st)
{
    (void)st;
    const uint32_t w = 400, h = 300, n = 4, m = 3;
    for (uint32_t i = 0; i < n; i++)
        for (uint32_t j = 0; j < m; j++) {
            adv_tile_rect t = { .x = i * 100, .y = j * 100, .width = 100, .height = 100 };
            mat4 ndc;
            adv_tile_ndc_matrix(ndc, w, h, t);
            double xs = (double)w / 100.0, ys = (double)h / 100.0;
            double xo = -2.0 * (double)t.x / w + (1.0 - 1.0 / n);
            double yo = -2.0 * (double)t.y / h + (1.0 - 1.0 / m);
            assert_float_equal(ndc[0][0], xs, 1e-6);
            assert_float_equal(ndc[1][1], ys, 1e-6);
            assert_float_equal(ndc[3][0], xs * xo, 1e-6);
            assert_float_equal(ndc[3][1], ys * yo, 1e-6);
            assert_float_equal(ndc[2][2], 1.0, 0.0);
            assert_float_equal(ndc[3][3], 1.0, 0.0);
            assert_float_equal(ndc[3][2], 0.0, 0.0);
        }
}

static void assert_matrices_close(mat4 a, mat4 b, double rel)
{
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) {
            double tol = rel * fmax(1.0, fabs((double)b[c][r]));
            if (fabs((double)a[c][r] - (double)b[c][r]) > tol)
                fail_msg("element [%d][%d]: %.9g vs %.9g", c, r, (double)a[c][r], (double)b[c][r]);
        }
}

/* Split frustum == NDC matrix * full projection, and adv_tile_projection == the product of
 * adv_tile_ndc_matrix and the projection; for tiles and margin windows. */
static void test_both_methods_agree(void** st)
{
    (void)st;
    const adv_tile_frustum* cases[2] = { &PERSP, &ORTHO };
    adv_tile_grid g;
    adv_tile_grid_init(&g, 301, 197, 64, 48);
    for (int k = 0; k < 2; k++) {
        mat4 full;
        adv_tile_frustum_matrix(full, cases[k]);
        for (uint32_t r = 0; r < g.rows; r++)
            for (uint32_t c = 0; c < g.columns; c++)
                for (uint32_t margin = 0; margin <= 6; margin += 6) {
                    adv_tile_rect win = adv_tile_expand(adv_tile_grid_tile(&g, c, r), margin);
                    adv_tile_frustum f;
                    adv_tile_frustum_split(&f, cases[k], 301, 197, win);
                    mat4 split, ndc_method, ndc, product;
                    adv_tile_frustum_matrix(split, &f);
                    adv_tile_projection(ndc_method, full, 301, 197, win);
                    assert_matrices_close(split, ndc_method, 2e-6);
                    adv_tile_ndc_matrix(ndc, 301, 197, win);
                    adv_matrix_mul(product, ndc, full);
                    assert_matrices_close(product, ndc_method, 2e-6);
                }
    }
}

/* Window coordinates (pixels, of a viewport w x h at origin) of point p through m, double. */
static void project(mat4 m, const double p[3], uint32_t w, uint32_t h, double out[2])
{
    double clip[4];
    for (int r = 0; r < 4; r++)
        clip[r] = m[0][r] * p[0] + m[1][r] * p[1] + m[2][r] * p[2] + m[3][r];
    out[0] = (clip[0] / clip[3] + 1.0) * 0.5 * w;
    out[1] = (clip[1] / clip[3] + 1.0) * 0.5 * h;
}

/* Points spread through the view volume: each lands, through the tile it falls in (and
 * through that tile's margin window), at the same full-image pixel position. */
static void check_points_map_to_the_same_pixel(const adv_tile_frustum* fr, bool split_method)
{
    const uint32_t w = 301, h = 197;
    mat4 full;
    adv_tile_frustum_matrix(full, fr);
    adv_tile_grid g;
    adv_tile_grid_init(&g, w, h, 64, 48);
    unsigned seed = 12345;
    int checked = 0;
    for (int i = 0; i < 2000; i++) {
        seed = seed * 1103515245u + 12345u;
        double u = (seed >> 8 & 0xffff) / 65535.0, v = (seed >> 2 & 0xffff) / 65535.0;
        double d = fr->znear + (fr->zfar - fr->znear) * ((seed >> 20 & 0xff) / 255.0);
        double s = fr->orthographic ? 1.0 : d / fr->znear;
        double p[3] = { (fr->left + (fr->right - fr->left) * u) * s,
                        (fr->bottom + (fr->top - fr->bottom) * v) * s, -d };
        double want[2];
        project(full, p, w, h, want);
        uint32_t c = (uint32_t)fmin(want[0] / 64.0, g.columns - 1);
        uint32_t r = (uint32_t)fmin(want[1] / 48.0, g.rows - 1);
        for (uint32_t margin = 0; margin <= 6; margin += 3) {
            adv_tile_rect win = adv_tile_expand(adv_tile_grid_tile(&g, c, r), margin);
            mat4 tile;
            if (split_method) {
                adv_tile_frustum f;
                adv_tile_frustum_split(&f, fr, w, h, win);
                adv_tile_frustum_matrix(tile, &f);
            } else {
                adv_tile_projection(tile, full, w, h, win);
            }
            double got[2];
            project(tile, p, win.width, win.height, got);
            assert_float_equal(got[0] + (double)win.x, want[0], 2e-3);
            assert_float_equal(got[1] + (double)win.y, want[1], 2e-3);
            checked++;
        }
    }
    assert_int_equal(checked, 6000);
}

static void test_points_through_tiles_perspective(void** st)
{
    (void)st;
    check_points_map_to_the_same_pixel(&PERSP, true);
    check_points_map_to_the_same_pixel(&PERSP, false);
}

static void test_points_through_tiles_orthographic(void** st)
{
    (void)st;
    check_points_map_to_the_same_pixel(&ORTHO, true);
    check_points_map_to_the_same_pixel(&ORTHO, false);
}

/* The NDC method in front of a projection that is no frustum at all (a perspective with a
 * rotation and shear baked in) still restricts it: a point's pixel is the same. */
static void test_ndc_method_with_any_projection(void** st)
{
    (void)st;
    mat4 p, rot, any;
    adv_matrix_perspective(p, 50.0, 1.5, 0.5, 50.0);
    adv_matrix_rotate(rot, 17.0f, 0.3f, 1.0f, 0.2f);
    adv_matrix_mul(any, p, rot);
    const uint32_t w = 640, h = 427;
    adv_tile_rect win = { .x = 200 - 5, .y = 300 - 5, .width = 128 + 10, .height = 127 + 10 };
    mat4 tile;
    adv_tile_projection(tile, any, w, h, win);
    const double pts[3][3] = { { 0.1, 0.2, -3 }, { -1, 0.5, -8 }, { 2, -1, -20 } };
    for (int i = 0; i < 3; i++) {
        double want[2], got[2];
        project(any, pts[i], w, h, want);
        project(tile, pts[i], win.width, win.height, got);
        assert_float_equal(got[0] + (double)win.x, want[0], 2e-3);
        assert_float_equal(got[1] + (double)win.y, want[1], 2e-3);
    }
    /* z and w rows unchanged: depth is the full image's. */
    for (int c = 0; c < 4; c++) {
        assert_true(tile[c][2] == any[c][2]);
        assert_true(tile[c][3] == any[c][3]);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_grid_sizes_that_do_not_divide),
        cmocka_unit_test(test_tiles_partition_the_image),
        cmocka_unit_test(test_tiles_abut_exactly),
        cmocka_unit_test(test_ndc_matrix_is_the_course_formula),
        cmocka_unit_test(test_both_methods_agree),
        cmocka_unit_test(test_points_through_tiles_perspective),
        cmocka_unit_test(test_points_through_tiles_orthographic),
        cmocka_unit_test(test_ndc_method_with_any_projection),
    };
    return cmocka_run_group_tests_name("tiling", tests, NULL, NULL);
}
