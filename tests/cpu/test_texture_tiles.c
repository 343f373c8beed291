/* Texture tiling (course 5.1, advgl/texture_tiles.h): grids of sizes that do not divide; each
 * tile's border equals its neighbours' texels (clamp or repeat at the image's edges); the tile
 * matrix maps the interior onto [1/(w+2), (w+1)/(w+2)], so that a CPU GL_LINEAR through the
 * tile equals one through the whole image (and, without borders, does not at the seams);
 * clipping keeps area, interpolates every attribute, and the pieces of a triangle cover it
 * exactly once, with bit-identical vertices on the edges that tiles share. */
#include "advgl_test.h"

#include <advgl/texture_tiles.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* A deterministic image with distinct neighbouring texels. */
static void make_image(adv_image* img, uint32_t w, uint32_t h, uint32_t channels,
                       adv_pixel_type type)
{
    assert_int_equal(adv_image_init(img, w, h, channels, type, NULL), ADV_OK);
    for (uint32_t y = 0; y < h; y++)
        for (uint32_t x = 0; x < w; x++)
            for (uint32_t c = 0; c < channels; c++)
                adv_image_set(img, x, y, c, (float)((x * 37 + y * 91 + c * 53) % 251) / 255.0f);
}

static adv_texture_tile_grid grid_of(uint32_t w, uint32_t h, uint32_t tile, bool no_border,
                                     adv_tile_edge edge)
{
    adv_texture_tile_grid g;
    assert_int_equal(
        adv_texture_tile_grid_init(
            &g, w, h,
            &(adv_texture_tiles_desc){ .tile_width = tile, .no_border = no_border, .edge = edge }),
        ADV_OK);
    return g;
}

static void test_grid_sizes_that_do_not_divide(void** st)
{
    (void)st;
    adv_texture_tile_grid g = grid_of(300, 200, 64, false, ADV_TILE_EDGE_CLAMP);
    assert_int_equal(g.columns, 5);
    assert_int_equal(g.rows, 4);
    assert_int_equal(adv_texture_tile_count(&g), 20);
    adv_texture_tile_span last = adv_texture_tile_span_of(&g, 4, 3);
    assert_int_equal(last.x0, 256);
    assert_int_equal(last.x1, 300);
    assert_int_equal(last.y0, 192);
    assert_int_equal(last.y1, 200);
    adv_st_rect r = adv_texture_tile_region(&g, 1, 1);
    assert_true(r.s0 == 64.0f / 300.0f && r.s1 == 128.0f / 300.0f);
    assert_true(r.t0 == 64.0f / 200.0f && r.t1 == 128.0f / 200.0f);
    r = adv_texture_tile_region(&g, 0, 3);
    assert_true(isinf(r.s0) && r.s0 < 0 && isinf(r.t1) && r.t1 > 0);
    adv_texture_tile_grid one = grid_of(30, 20, 64, false, ADV_TILE_EDGE_CLAMP);
    assert_int_equal(adv_texture_tile_count(&one), 1);
}

static void test_bad_arguments_are_reported(void** st)
{
    (void)st;
    adv_test_log_capture();
    adv_test_log_clear();
    adv_texture_tile_grid g;
    assert_int_equal(adv_texture_tile_grid_init(&g, 300, 200, &(adv_texture_tiles_desc){ 0 }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("tiles of 0x0"));
    assert_int_equal(g.columns, 0);
    assert_int_equal(adv_texture_tile_grid_init(
                         &g, 300, 200, &(adv_texture_tiles_desc){ .tile_width = 8, .edge = 7 }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("edge mode 7"));
    g = grid_of(300, 200, 64, false, ADV_TILE_EDGE_CLAMP);
    adv_image small = { 0 }, tile = { 0 };
    make_image(&small, 10, 10, 1, ADV_PIXEL_U8);
    assert_int_equal(adv_texture_tile_extract(&tile, &small, &g, 0, 0, NULL),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("grid was made for 300x200"));
    assert_null(tile.pixels);
    adv_image_deinit(&small);
}

/* Texel (x, y) of tile (c, r)'s image, as a position of the whole image (may be outside). */
static float tile_texel(const adv_image* tile, int64_t x, int64_t y, uint32_t ch)
{
    return adv_image_get(tile, (uint32_t)x, (uint32_t)y, ch);
}

/* Each border texel equals the texel of the neighbouring tile's interior that it copies, or,
 * at the image's edge, the edge texel (clamp) or the opposite edge's (repeat). */
static void check_borders(adv_tile_edge edge, adv_pixel_type type)
{
    adv_image img = { 0 };
    make_image(&img, 300, 200, 3, type);
    adv_texture_tile_grid g = grid_of(300, 200, 64, false, edge);
    adv_image tiles[20] = { { 0 } };
    for (uint32_t i = 0; i < 20; i++)
        assert_int_equal(adv_texture_tile_extract(&tiles[i], &img, &g, i % 5, i / 5, NULL), ADV_OK);
    for (uint32_t r = 0; r < g.rows; r++)
        for (uint32_t c = 0; c < g.columns; c++) {
            const adv_image* t = &tiles[r * 5 + c];
            adv_texture_tile_span sp = adv_texture_tile_span_of(&g, c, r);
            uint32_t w = sp.x1 - sp.x0, h = sp.y1 - sp.y0;
            assert_int_equal(t->width, w + 2);
            assert_int_equal(t->height, h + 2);
            for (uint32_t y = 1; y <= h; y++)
                for (uint32_t ch = 0; ch < 3; ch++) {
                    /* Left border: the left neighbour's last interior column. */
                    float left = c > 0 ? tile_texel(&tiles[r * 5 + c - 1],
                                                    tiles[r * 5 + c - 1].width - 2, y, ch)
                                 : edge == ADV_TILE_EDGE_CLAMP
                                     ? adv_image_get(&img, 0, sp.y0 + y - 1, ch)
                                     : adv_image_get(&img, 299, sp.y0 + y - 1, ch);
                    assert_true(tile_texel(t, 0, y, ch) == left);
                    float right = c + 1 < g.columns ? tile_texel(&tiles[r * 5 + c + 1], 1, y, ch)
                                  : edge == ADV_TILE_EDGE_CLAMP
                                      ? adv_image_get(&img, 299, sp.y0 + y - 1, ch)
                                      : adv_image_get(&img, 0, sp.y0 + y - 1, ch);
                    assert_true(tile_texel(t, w + 1, y, ch) == right);
                }
            for (uint32_t x = 0; x < w + 2; x++)
                for (uint32_t ch = 0; ch < 3; ch++) {
                    /* Top border (row 0): the row above's last interior row, same columns. */
                    if (r > 0) {
                        const adv_image* up = &tiles[(r - 1) * 5 + c];
                        assert_true(tile_texel(t, x, 0, ch) ==
                                    tile_texel(up, x, up->height - 2, ch));
                    }
                    if (r + 1 < g.rows)
                        assert_true(tile_texel(t, x, h + 1, ch) ==
                                    tile_texel(&tiles[(r + 1) * 5 + c], x, 1, ch));
                }
        }
    /* A corner: the top left tile's corner is the image's corner (clamp) or the opposite one. */
    float corner = edge == ADV_TILE_EDGE_CLAMP ? adv_image_get(&img, 0, 0, 1)
                                               : adv_image_get(&img, 299, 199, 1);
    assert_true(tile_texel(&tiles[0], 0, 0, 1) == corner);
    for (int i = 0; i < 20; i++)
        adv_image_deinit(&tiles[i]);
    adv_image_deinit(&img);
}

static void test_borders_copy_the_neighbours_clamp(void** st)
{
    (void)st;
    check_borders(ADV_TILE_EDGE_CLAMP, ADV_PIXEL_U8);
    check_borders(ADV_TILE_EDGE_CLAMP, ADV_PIXEL_F32);
}

static void test_borders_copy_the_neighbours_repeat(void** st)
{
    (void)st;
    check_borders(ADV_TILE_EDGE_REPEAT, ADV_PIXEL_U8);
}

static void apply(const float m[16], float s, float t, float* so, float* to)
{
    *so = m[0] * s + m[4] * t + m[12];
    *to = m[1] * s + m[5] * t + m[13];
}

static void test_matrix_maps_the_interior(void** st)
{
    (void)st;
    adv_texture_tile_grid g = grid_of(300, 200, 64, false, ADV_TILE_EDGE_CLAMP);
    float m[16], s, t;
    adv_texture_tile_matrix(&g, 4, 1, m); /* interior 44 x 64: texture 46 x 66 */
    apply(m, 256.0f / 300.0f, 64.0f / 200.0f, &s, &t);
    assert_float_equal(s, 1.0f / 46.0f, 1e-6);
    assert_float_equal(t, 1.0f / 66.0f, 1e-6);
    apply(m, 1.0f, 128.0f / 200.0f, &s, &t);
    assert_float_equal(s, 45.0f / 46.0f, 1e-6);
    assert_float_equal(t, 65.0f / 66.0f, 1e-6);
    assert_true(m[10] == 1.0f && m[15] == 1.0f && m[2] == 0.0f && m[14] == 0.0f);
    adv_texture_tile_grid nb = grid_of(300, 200, 64, true, ADV_TILE_EDGE_CLAMP);
    adv_texture_tile_matrix(&nb, 1, 0, m);
    apply(m, 64.0f / 300.0f, 0.0f, &s, &t);
    assert_float_equal(s, 0.0f, 1e-6);
    assert_float_equal(t, 0.0f, 1e-6);
    apply(m, 128.0f / 300.0f, 64.0f / 200.0f, &s, &t);
    assert_float_equal(s, 1.0f, 1e-6);
    assert_float_equal(t, 1.0f, 1e-6);
}

/* GL_LINEAR with GL_CLAMP_TO_EDGE (GL 3.3 section 3.8.11), channel 0, on the CPU. */
static double bilinear(const adv_image* img, double s, double t)
{
    double u = s * img->width - 0.5, v = t * img->height - 0.5;
    double fu = floor(u), fv = floor(v), a = u - fu, b = v - fv;
    double sum = 0.0;
    for (int j = 0; j < 2; j++)
        for (int i = 0; i < 2; i++) {
            int64_t x = (int64_t)fu + i, y = (int64_t)fv + j;
            x = x < 0 ? 0 : x >= img->width ? img->width - 1 : x;
            y = y < 0 ? 0 : y >= img->height ? img->height - 1 : y;
            double wgt = (i ? a : 1 - a) * (j ? b : 1 - b);
            sum += wgt * adv_image_get(img, (uint32_t)x, (uint32_t)y, 0);
        }
    return sum;
}

/* Largest difference between sampling the whole image and sampling through the tiles, over
 * a fine lattice of (s, t), each point through the tile whose region holds it. */
static double worst_tile_sampling_error(bool no_border)
{
    adv_image img = { 0 };
    make_image(&img, 300, 200, 1, ADV_PIXEL_F32);
    adv_texture_tile_grid g = grid_of(300, 200, 64, no_border, ADV_TILE_EDGE_CLAMP);
    double worst = 0.0;
    for (uint32_t r = 0; r < g.rows; r++)
        for (uint32_t c = 0; c < g.columns; c++) {
            adv_image tile = { 0 };
            assert_int_equal(adv_texture_tile_extract(&tile, &img, &g, c, r, NULL), ADV_OK);
            float m[16];
            adv_texture_tile_matrix(&g, c, r, m);
            adv_texture_tile_span sp = adv_texture_tile_span_of(&g, c, r);
            for (double x = sp.x0; x <= sp.x1; x += 0.37)
                for (double y = sp.y0; y <= sp.y1; y += 0.41) {
                    float s = (float)(x / 300.0), t = (float)(y / 200.0), ts, tt;
                    apply(m, s, t, &ts, &tt);
                    double d = fabs(bilinear(&img, s, t) - bilinear(&tile, ts, tt));
                    worst = d > worst ? d : worst;
                }
            adv_image_deinit(&tile);
        }
    adv_image_deinit(&img);
    return worst;
}

static void test_linear_sampling_is_seamless_only_with_borders(void** st)
{
    (void)st;
    assert_true(worst_tile_sampling_error(false) < 1e-4);
    /* The control: without borders a tile clamps at its own edge, half a texel from the seam. */
    assert_true(worst_tile_sampling_error(true) > 0.1);
}

/* ---- clipping ---------------------------------------------------------------------------- */

/* Signed area of a polygon of interleaved vertices, from floats (ox, oy). */
static double poly_area(const float* v, size_t count, size_t n, size_t ox)
{
    double a = 0.0;
    for (size_t i = 0; i < count; i++) {
        const float* p = v + i * n;
        const float* q = v + ((i + 1) % count) * n;
        a += (double)p[ox] * q[ox + 1] - (double)q[ox] * p[ox + 1];
    }
    return a / 2;
}

/* An attribute that is an affine function of (s, t): what interpolation must keep. */
static void affine_attrs(float* v)
{
    v[2] = 3.0f * v[0] - 2.0f * v[1] + 0.5f;
    v[3] = -v[0] + 4.0f * v[1];
    v[4] = 0.25f * v[0] + v[1] - 1.0f;
}

static void test_clip_polygon_keeps_area_and_attributes(void** st)
{
    (void)st;
    /* A triangle in (s, t) = floats 0, 1 and three affine attributes. */
    float tri[3 * 5] = { 0.1f, 0.1f, 0, 0, 0, 0.1f, 0.7f, 0, 0, 0, 0.8f, 0.8f, 0, 0, 0 };
    for (int k = 0; k < 3; k++)
        affine_attrs(tri + 5 * k);
    double total = poly_area(tri, 3, 5, 0), sum = 0.0;
    const float cuts[] = { -INFINITY, 0.5f, INFINITY };
    for (int j = 0; j < 2; j++)
        for (int i = 0; i < 2; i++) { /* Figure 24: four tiles split at 0.5 */
            adv_st_rect r = { cuts[i], cuts[j], cuts[i + 1], cuts[j + 1] };
            float out[ADV_ST_CLIP_BOUND(3) * 5];
            size_t n = adv_st_clip_polygon(out, ADV_ST_CLIP_BOUND(3), tri, 3, 5, 0, &r);
            if (n == 0)
                continue;
            assert_true(n >= 3 && n <= 7);
            for (size_t k = 0; k < n; k++) {
                float* v = out + 5 * k;
                assert_true(v[0] >= r.s0 && v[0] <= r.s1 && v[1] >= r.t0 && v[1] <= r.t1);
                float want[5] = { v[0], v[1], 0, 0, 0 };
                affine_attrs(want);
                for (int a = 2; a < 5; a++)
                    assert_float_equal(v[a], want[a], 1e-5);
            }
            double area = poly_area(out, n, 5, 0);
            assert_true(area * total >= 0); /* winding kept (the course's triangle is clockwise;
                                               tile (1, 0) touches it at one point) */
            sum += area;
        }
    assert_float_equal(sum, total, 1e-6);
    /* Entirely outside: nothing. */
    adv_st_rect far = { 2, 2, 3, 3 };
    float out[ADV_ST_CLIP_BOUND(3) * 5];
    assert_int_equal(adv_st_clip_polygon(out, ADV_ST_CLIP_BOUND(3), tri, 3, 5, 0, &far), 0);
}

/* A quad over the image as two triangles, with positions an affine function of (s, t). */
static const float QUAD_ST[] = { -0.05f, 0.02f, 1.1f, -0.07f, 0.97f, 1.2f, 0.03f, 0.93f };
static const uint32_t QUAD_IDX[] = { 0, 1, 2, 0, 2, 3 };

static void quad_positions(float pos[12])
{
    for (int v = 0; v < 4; v++) {
        float s = QUAD_ST[2 * v], t = QUAD_ST[2 * v + 1];
        pos[3 * v] = 2.0f * s - 1.0f + 0.3f * t;
        pos[3 * v + 1] = 1.5f * t - 0.7f;
        pos[3 * v + 2] = 0.2f * s - 0.1f * t;
    }
}

/* Point-in-triangle by edge signs (counter-clockwise), strictly inside by margin eps. */
static bool in_triangle(const float* a, const float* b, const float* c, double s, double t,
                        double eps)
{
    const float* p[3] = { a, b, c };
    for (int k = 0; k < 3; k++) {
        const float* u = p[k];
        const float* v = p[(k + 1) % 3];
        double ex = v[0] - u[0], ey = v[1] - u[1];
        double cross = ex * (t - u[1]) - ey * (s - u[0]);
        if (cross < eps * sqrt(ex * ex + ey * ey))
            return false;
    }
    return true;
}

static void test_mesh_pieces_cover_each_point_once(void** st)
{
    (void)st;
    adv_texture_tile_grid g = grid_of(300, 200, 64, false, ADV_TILE_EDGE_CLAMP);
    float pos[12];
    quad_positions(pos);
    size_t cap = ADV_TILE_CLIP_MESH_BOUND(2);
    float* ppos = malloc(cap * 3 * sizeof(float) * 20);
    float* pst = malloc(cap * 2 * sizeof(float) * 20);
    assert_non_null(ppos);
    assert_non_null(pst);
    size_t counts[20], total = 0;
    double area = 0.0;
    for (uint32_t i = 0; i < 20; i++) {
        counts[i] = adv_texture_tile_clip_mesh(ppos + 3 * total, pst + 2 * total, cap, pos, QUAD_ST,
                                               4, QUAD_IDX, 6, &g, i % 5, i / 5);
        assert_int_equal(counts[i] % 3, 0);
        adv_st_rect r = adv_texture_tile_region(&g, i % 5, i / 5);
        for (size_t k = total; k < total + counts[i]; k++) {
            const float* v = pst + 2 * k;
            assert_true(v[0] >= r.s0 && v[0] <= r.s1 && v[1] >= r.t0 && v[1] <= r.t1);
            /* Positions interpolated: still the affine function of (s, t). */
            assert_float_equal(ppos[3 * k + 1], 1.5f * v[1] - 0.7f, 1e-5);
            assert_float_equal(ppos[3 * k], 2.0f * v[0] - 1.0f + 0.3f * v[1], 1e-5);
        }
        for (size_t k = total; k < total + counts[i]; k += 3)
            area += poly_area(pst + 2 * k, 3, 2, 0);
        total += counts[i];
    }
    assert_true(counts[0] > 0 && counts[19] > 0); /* the outside corners go to the edge tiles */
    double quad = poly_area(QUAD_ST, 4, 2, 0);
    assert_float_equal(area, quad, 1e-6);
    /* Points of a lattice inside the quad lie in exactly one piece (the points on the quad's
     * diagonal or a tile edge, within 1e-6, are skipped: they lie on two). */
    int tested = 0;
    for (double s = -0.04; s < 1.1; s += 0.0137)
        for (double t = -0.06; t < 1.2; t += 0.0113) {
            int inside_quad = in_triangle(QUAD_ST, QUAD_ST + 2, QUAD_ST + 4, s, t, 1e-6) +
                              in_triangle(QUAD_ST, QUAD_ST + 4, QUAD_ST + 6, s, t, 1e-6);
            int hits = 0, near_edge = 0;
            for (size_t k = 0; k < total; k += 3) {
                hits += in_triangle(pst + 2 * k, pst + 2 * k + 2, pst + 2 * k + 4, s, t, 1e-6);
                near_edge +=
                    in_triangle(pst + 2 * k, pst + 2 * k + 2, pst + 2 * k + 4, s, t, -1e-6);
            }
            if (hits != near_edge)
                continue; /* on a piece's edge */
            assert_int_equal(hits, inside_quad);
            tested += inside_quad;
        }
    assert_true(tested > 5000);
    free(ppos);
    free(pst);
}

/* The vertices of tile (0, 1)'s pieces on its right edge are those of tile (1, 1)'s on its
 * left edge, bit for bit (the same segments cut from either side). */
static void test_shared_edge_vertices_are_identical(void** st)
{
    (void)st;
    adv_texture_tile_grid g = grid_of(300, 200, 64, false, ADV_TILE_EDGE_CLAMP);
    float pos[12];
    quad_positions(pos);
    size_t cap = ADV_TILE_CLIP_MESH_BOUND(2);
    float lp[ADV_TILE_CLIP_MESH_BOUND(2) * 3], ls[ADV_TILE_CLIP_MESH_BOUND(2) * 2];
    float rp[ADV_TILE_CLIP_MESH_BOUND(2) * 3], rs[ADV_TILE_CLIP_MESH_BOUND(2) * 2];
    size_t nl = adv_texture_tile_clip_mesh(lp, ls, cap, pos, QUAD_ST, 4, QUAD_IDX, 6, &g, 0, 1);
    size_t nr = adv_texture_tile_clip_mesh(rp, rs, cap, pos, QUAD_ST, 4, QUAD_IDX, 6, &g, 1, 1);
    float edge = adv_texture_tile_region(&g, 0, 1).s1;
    int matched = 0;
    for (size_t i = 0; i < nl; i++) {
        if (ls[2 * i] != edge)
            continue;
        bool found = false;
        for (size_t j = 0; j < nr && !found; j++)
            found = rs[2 * j] == edge && rs[2 * j + 1] == ls[2 * i + 1] &&
                    memcmp(rp + 3 * j, lp + 3 * i, 3 * sizeof(float)) == 0;
        assert_true(found);
        matched++;
    }
    assert_true(matched >= 2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_grid_sizes_that_do_not_divide),
        cmocka_unit_test(test_bad_arguments_are_reported),
        cmocka_unit_test(test_borders_copy_the_neighbours_clamp),
        cmocka_unit_test(test_borders_copy_the_neighbours_repeat),
        cmocka_unit_test(test_matrix_maps_the_interior),
        cmocka_unit_test(test_linear_sampling_is_seamless_only_with_borders),
        cmocka_unit_test(test_clip_polygon_keeps_area_and_attributes),
        cmocka_unit_test(test_mesh_pieces_cover_each_point_once),
        cmocka_unit_test(test_shared_edge_vertices_are_identical),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
