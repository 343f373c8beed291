/* Contour lines, bands and their width (advgl/contour_gl.h, course 5.11) against positions
 * computed here in double precision from the camera's parameters (not from the library's or
 * cglm's matrices): a ground plane y = 0 seen in perspective, rays through pixel centres.
 *  - Iso-lines: along each row, where s = map(v) crosses an integer, the exact column x* (by
 *    bisection on the ray's intersection); the line's darkness centroid in the picture must
 *    lie within 0.5 px of it, for lines by derivatives (a tilted plane's signed distance, and
 *    the distance from a point, per fragment) and for the course's classic texgen into the
 *    constant-width mip chain. Negative control: the distance from a point given per vertex
 *    of a coarse grid (interpolated linearly) puts rings more than 1 px off.
 *  - Tick marks (5.12): the grid of the second pass, planes x = 0 and z = 0 at a spacing of
 *    1.25, lies at x, z = 1.25 k within 0.5 px; measured against a spacing 2% off it fails.
 *  - Bands: every pixel's colour is the table colour of the band its exact value lies in
 *    (pixels within 1e-3 of a band edge skipped), drawn by derivatives' program and by classic
 *    texgen; negative control: per-vertex colours (Gouraud) leave many pixels in no band.
 *  - Width across depth: lines of constant z recede; each line's integrated darkness down the
 *    middle column is its width in pixels: the derivative lines stay within 15% of the asked
 *    width, the constant-width chain within 1.5 to 3 px (2 texels); the course's single-level
 *    stripe varies by more than 3x (negative control). */
#include "advgl_test.h"

#include <advgl/classic.h>
#include <advgl/contour_gl.h>
#include <advgl/gl.h>

#include <cglm/cglm.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 192, H = 192 };

static const double EYE[3] = { 0.0, 3.0, 6.0 }, TARGET[3] = { 0.0, 0.0, -4.0 };
static const double FOVY_DEG = 50.0;

static struct fixture {
    adv_target target;
    adv_contour_gl contour;
    adv_classic classic;
    adv_gl_mesh ground, coarse;
    mat4 view, proj;
    double f[3], r[3], u[3], tan_half;
} fx;

/* ---- the reference camera, in double ------------------------------------------------------ */

static void normalize3(double v[3])
{
    double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int k = 0; k < 3; k++)
        v[k] /= l;
}

static void camera_basis(void)
{
    for (int k = 0; k < 3; k++)
        fx.f[k] = TARGET[k] - EYE[k];
    normalize3(fx.f);
    const double up[3] = { 0, 1, 0 };
    fx.r[0] = fx.f[1] * up[2] - fx.f[2] * up[1];
    fx.r[1] = fx.f[2] * up[0] - fx.f[0] * up[2];
    fx.r[2] = fx.f[0] * up[1] - fx.f[1] * up[0];
    normalize3(fx.r);
    fx.u[0] = fx.r[1] * fx.f[2] - fx.r[2] * fx.f[1];
    fx.u[1] = fx.r[2] * fx.f[0] - fx.r[0] * fx.f[2];
    fx.u[2] = fx.r[0] * fx.f[1] - fx.r[1] * fx.f[0];
    fx.tan_half = tan(FOVY_DEG * 3.14159265358979323846 / 360.0);
}

/* The ground point seen at window position (x, y) (y up); false when the ray misses it. */
static bool ground_at(double x, double y, double p[3])
{
    double nx = 2.0 * x / W - 1.0, ny = 2.0 * y / H - 1.0;
    double d[3];
    for (int k = 0; k < 3; k++)
        d[k] = fx.f[k] + nx * fx.tan_half * (double)W / H * fx.r[k] + ny * fx.tan_half * fx.u[k];
    if (d[1] >= -1e-9)
        return false;
    double t = -EYE[1] / d[1];
    for (int k = 0; k < 3; k++)
        p[k] = EYE[k] + t * d[k];
    return fabs(p[0]) < 20 && fabs(p[2]) < 20;
}

typedef struct field {
    int kind; /* 0: plane . (p, 1); 1: distance from point */
    double plane[4], point[3];
    double origin, spacing;
} field;

static double s_at(const field* fl, double x, double y)
{
    double p[3];
    if (!ground_at(x, y, p))
        return NAN;
    double v;
    if (fl->kind == 0)
        v = fl->plane[0] * p[0] + fl->plane[1] * p[1] + fl->plane[2] * p[2] + fl->plane[3];
    else
        v = sqrt((p[0] - fl->point[0]) * (p[0] - fl->point[0]) +
                 (p[1] - fl->point[1]) * (p[1] - fl->point[1]) +
                 (p[2] - fl->point[2]) * (p[2] - fl->point[2]));
    return (v - fl->origin) / fl->spacing;
}

/* ---- GL side ----------------------------------------------------------------------------- */

/* Two triangles per cell of an n x n grid of (n + 1)^2 vertices, rows of n + 1. */
static size_t grid_indices(uint32_t* idx, int n)
{
    size_t k = 0;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            uint32_t a = (uint32_t)(j * (n + 1) + i), b = a + 1, c = a + (uint32_t)n + 1, d = c + 1;
            const uint32_t t[6] = { a, c, b, b, c, d };
            for (int q = 0; q < 6; q++)
                idx[k++] = t[q];
        }
    return k;
}

static void grid(adv_gl_mesh* m, int n, const field* per_vertex)
{
    size_t vc = (size_t)(n + 1) * (n + 1);
    float* pos = calloc(vc * 3, sizeof(float));
    float* nor = calloc(vc * 3, sizeof(float));
    float* tc = calloc(vc * 2, sizeof(float));
    uint32_t* idx = calloc((size_t)n * n * 6, sizeof(uint32_t));
    assert_true(pos && nor && tc && idx);
    for (int j = 0; j <= n; j++)
        for (int i = 0; i <= n; i++) {
            size_t v = (size_t)j * (n + 1) + i;
            pos[3 * v] = -20.0f + 40.0f * i / n;
            pos[3 * v + 2] = -20.0f + 40.0f * j / n;
            nor[3 * v + 1] = 1.0f;
            if (per_vertex) { /* the value itself (identity map), for ADV_CONTOUR_VERTEX */
                double dx = pos[3 * v] - per_vertex->point[0],
                       dz = pos[3 * v + 2] - per_vertex->point[2];
                tc[2 * v] =
                    (float)sqrt(dx * dx + dz * dz + per_vertex->point[1] * per_vertex->point[1]);
            }
        }
    size_t k = grid_indices(idx, n);
    assert_int_equal(adv_gl_mesh_init(m, &(adv_gl_mesh_desc){ .positions = pos,
                                                              .normals = nor,
                                                              .texcoords = tc,
                                                              .vertex_count = vc,
                                                              .indices = idx,
                                                              .index_count = k }),
                     ADV_OK);
    free(pos);
    free(nor);
    free(tc);
    free(idx);
}

static const field point_field = {
    .kind = 1, .point = { 0.5, 0.0, -3.0 }, .origin = 0.0, .spacing = 1.2
};

static int setup(void** state)
{
    int r = adv_test_gl_setup(state);
    if (r != 0)
        return r;
    camera_basis();
    glm_lookat((vec3){ (float)EYE[0], (float)EYE[1], (float)EYE[2] },
               (vec3){ (float)TARGET[0], (float)TARGET[1], (float)TARGET[2] }, (vec3){ 0, 1, 0 },
               fx.view);
    glm_perspective((float)(FOVY_DEG * 3.14159265358979323846 / 180.0), (float)W / H, 0.5f, 100.0f,
                    fx.proj);
    grid(&fx.ground, 1, NULL);
    grid(&fx.coarse, 4, &point_field);
    if (adv_contour_gl_init(&fx.contour) != ADV_OK || adv_classic_init(&fx.classic) != ADV_OK)
        return -1;
    return adv_target_init(&fx.target, &(adv_target_desc){ .width = W, .height = H }) == ADV_OK
               ? 0
               : -1;
}

static int teardown(void** state)
{
    adv_gl_mesh_deinit(&fx.ground);
    adv_gl_mesh_deinit(&fx.coarse);
    adv_contour_gl_deinit(&fx.contour);
    adv_classic_deinit(&fx.classic);
    adv_target_deinit(&fx.target);
    return adv_test_gl_teardown(state);
}

static void begin(void)
{
    adv_target_bind(&fx.target);
    glViewport(0, 0, W, H);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
}

static void end(adv_image* img, const char* name)
{
    glDisable(GL_DEPTH_TEST);
    assert_int_equal(adv_target_read(&fx.target, img, ADV_PIXEL_U8), ADV_OK);
    adv_test_assert_no_gl_errors(adv_test_ctx(), name);
}

/* Darkness (1 - red / 255) of window pixel (i, j), j up. */
static double dark(const adv_image* img, int i, int j)
{
    return 1.0 - adv_image_row_u8(img, (uint32_t)(H - 1 - j))[4 * i] / 255.0;
}

static void draw_lines(adv_image* img, adv_contour_source source, const field* fl,
                       const adv_gl_mesh* mesh, const char* name)
{
    begin();
    adv_contour_draw_desc d = {
        .modelview = &fx.view[0][0],
        .projection = &fx.proj[0][0],
        .source = source,
        .lines = adv_contour_map_iso((float)fl->origin, (float)fl->spacing),
        .line_width = 1.5f,
        .unlit = true,
    };
    for (int k = 0; k < 4; k++)
        d.plane[k] = (float)fl->plane[k];
    for (int k = 0; k < 3; k++)
        d.point[k] = (float)fl->point[k];
    assert_int_equal(adv_contour_gl_draw(&fx.contour, mesh, &d), ADV_OK);
    end(img, name);
}

/* The classic pipeline's texgen (object-linear plane of a plane field) into a line texture. */
static void draw_classic_lines(adv_image* img, const field* fl, const adv_texture* tex,
                               const char* name)
{
    begin();
    adv_classic_state st;
    adv_classic_state_default(&st);
    memcpy(st.modelview, fx.view, sizeof st.modelview);
    memcpy(st.projection, fx.proj, sizeof st.projection);
    const float n[3] = { (float)fl->plane[0], (float)fl->plane[1], (float)fl->plane[2] };
    float plane[4];
    adv_contour_map_plane(plane, adv_contour_map_iso((float)fl->origin, (float)fl->spacing), n,
                          (float)fl->plane[3]);
    adv_contour_classic_setup(&st, tex, plane, NULL);
    assert_int_equal(adv_classic_draw(&fx.classic, &st, &fx.ground), ADV_OK);
    end(img, name);
}

/* s at position t along scan line `line`: a row (axis 0, t = x) or a column (axis 1, t = y). */
static double s_scan(const field* fl, int axis, double t, double line)
{
    return axis == 0 ? s_at(fl, t, line) : s_at(fl, line, t);
}

/* Whether no line of fl lies within m px of (t, line) on the scan line's grid: s's integer
 * part is the same at the window's four corners. */
static bool clear_of(const field* fl, int axis, double t, double line, double m)
{
    double s0 = floor(s_scan(fl, axis, t - m, line - m));
    return s0 == floor(s_scan(fl, axis, t + m, line - m)) &&
           s0 == floor(s_scan(fl, axis, t - m, line + m)) &&
           s0 == floor(s_scan(fl, axis, t + m, line + m));
}

/* The largest distance between a line's darkness centroid and its exact position, over the
 * crossings of integer s along rows and columns that the measurement can resolve (the line
 * crossing the scan line steeply, apart from its neighbours and from the lines of `other`, a
 * second field drawn too, when not NULL); *count: how many. */
static double max_line_error(const adv_image* img, const field* fl, const field* other, int* count)
{
    enum { R = 5 };
    double worst = 0.0;
    *count = 0;
    for (int axis = 0; axis < 2; axis++)
        for (int j = 4; j < H - 4; j += 3) {
            double y = j + 0.5;
            double xs[W];
            int n = 0;
            for (int i = 0; i + 1 < W; i++) {
                double a = s_scan(fl, axis, i + 0.5, y), b = s_scan(fl, axis, i + 1.5, y);
                if (!isfinite(a) || !isfinite(b) || floor(a) == floor(b))
                    continue;
                double k = floor(a) > floor(b) ? floor(a) : floor(b);
                double lo = i + 0.5, hi = i + 1.5;
                bool up = a < b;
                for (int it = 0; it < 60; it++) {
                    double mid = 0.5 * (lo + hi);
                    if ((s_scan(fl, axis, mid, y) < k) == up)
                        lo = mid;
                    else
                        hi = mid;
                }
                if (n < W)
                    xs[n++] = 0.5 * (lo + hi);
            }
            for (int c = 0; c < n; c++) {
                double x = xs[c];
                if (x < R + 2 || x > W - R - 2)
                    continue;
                if ((c > 0 && x - xs[c - 1] < 2 * R + 2) ||
                    (c + 1 < n && xs[c + 1] - x < 2 * R + 2))
                    continue;
                double ga = s_scan(fl, axis, x + 0.5, y) - s_scan(fl, axis, x - 0.5, y);
                double gb = s_scan(fl, axis, x, y + 0.5) - s_scan(fl, axis, x, y - 0.5);
                if (!(fabs(ga) > 0.7 * sqrt(ga * ga + gb * gb)))
                    continue;
                if (other && !clear_of(other, axis, x, y, R + 4))
                    continue;
                double sum = 0.0, moment = 0.0;
                for (int i = (int)floor(x) - R; i <= (int)floor(x) + R; i++) {
                    double dd = axis == 0 ? dark(img, i, j) : dark(img, j, i);
                    sum += dd;
                    moment += dd * (i + 0.5);
                }
                double err = sum > 0.2 ? fabs(moment / sum - x) : R + 1.0; /* none within R px */
                worst = err > worst ? err : worst;
                (*count)++;
            }
        }
    return worst;
}

static void test_lines_at_iso_values(void** state)
{
    (void)state;
    const field tilted = {
        .kind = 0, .plane = { 0.6, 0.0, 0.8, 0.3 }, .origin = 0.1, .spacing = 1.5
    };
    adv_image img;
    int count;

    draw_lines(&img, ADV_CONTOUR_PLANE, &tilted, &fx.ground, "derivative plane");
    double e_plane = max_line_error(&img, &tilted, NULL, &count);
    print_message("derivative lines, tilted plane: %d crossings, max error %.3f px\n", count,
                  e_plane);
    assert_true(count > 100);
    assert_true(e_plane < 0.5);
    adv_image_deinit(&img);

    draw_lines(&img, ADV_CONTOUR_POINT, &point_field, &fx.ground, "derivative point");
    double e_point = max_line_error(&img, &point_field, NULL, &count);
    print_message("derivative lines, distance from a point: %d crossings, max error %.3f px\n",
                  count, e_point);
    assert_true(count > 100);
    assert_true(e_point < 0.5);
    adv_image_deinit(&img);

    adv_texture chain;
    assert_int_equal(adv_contour_lines_texture_init(&chain, &(adv_contour_lines_desc){ 0 },
                                                    ADV_CONTOUR_FILTER_CONSTANT_WIDTH),
                     ADV_OK);
    draw_classic_lines(&img, &tilted, &chain, "classic chain");
    double e_chain = max_line_error(&img, &tilted, NULL, &count);
    print_message("classic texgen, constant-width chain: %d crossings, max error %.3f px\n", count,
                  e_chain);
    assert_true(count > 100);
    assert_true(e_chain < 0.5);
    adv_image_deinit(&img);
    adv_texture_deinit(&chain);

    /* Negative control: the distance per vertex of a 4 x 4 grid, interpolated. */
    field vertex = point_field;
    draw_lines(&img, ADV_CONTOUR_VERTEX, &vertex, &fx.coarse, "per-vertex distance");
    double e_vertex = max_line_error(&img, &point_field, NULL, &count);
    print_message(
        "negative control, per-vertex distance: max error %.3f px (6: no line within 5 px)\n",
        e_vertex);
    assert_true(e_vertex > 1.0);
    adv_image_deinit(&img);
}

/* Tick marks (5.12): the lit ground, then the grid of the 2D chain multiplied in by the second
 * pass, planes x = 0 and z = 0 scaled to a spacing of 1.25: the x lines where x / 1.25 is an
 * integer, the z lines likewise, within 0.5 px (each family measured away from the other's). */
static void test_ticks_at_known_spacing(void** state)
{
    (void)state;
    const field xs = { .kind = 0, .plane = { 1, 0, 0, 0 }, .spacing = 1.25 };
    const field zs = { .kind = 0, .plane = { 0, 0, 1, 0 }, .spacing = 1.25 };
    adv_texture ticks;
    assert_int_equal(adv_contour_lines_texture_init(&ticks, &(adv_contour_lines_desc){ .dims = 2 },
                                                    ADV_CONTOUR_FILTER_CONSTANT_WIDTH),
                     ADV_OK);
    begin();
    adv_classic_state st;
    adv_classic_state_default(&st);
    memcpy(st.modelview, fx.view, sizeof st.modelview);
    memcpy(st.projection, fx.proj, sizeof st.projection);
    assert_int_equal(adv_classic_draw(&fx.classic, &st, &fx.ground), ADV_OK);
    adv_contour_map map = adv_contour_map_iso(0.0f, 1.25f);
    float sp[4], tp[4];
    adv_contour_map_plane(sp, map, (float[3]){ 1, 0, 0 }, 0.0f);
    adv_contour_map_plane(tp, map, (float[3]){ 0, 0, 1 }, 0.0f);
    assert_int_equal(adv_contour_ticks_pass(&fx.classic, &st, &fx.ground, &ticks, sp, tp), ADV_OK);
    adv_image img;
    end(&img, "ticks");
    int nx, nz;
    double ex = max_line_error(&img, &xs, &zs, &nx), ez = max_line_error(&img, &zs, &xs, &nz);
    print_message("tick marks: x lines %d crossings, max error %.3f px; z lines %d, %.3f px\n", nx,
                  ex, nz, ez);
    assert_true(nx >= 15 && nz >= 30);
    assert_true(ex < 0.5 && ez < 0.5);
    /* negative control: measured against a spacing 2% off, the far lines miss */
    const field wrong = { .kind = 0, .plane = { 1, 0, 0, 0 }, .spacing = 1.25 * 1.02 };
    assert_true(max_line_error(&img, &wrong, &zs, &nx) > 0.5);
    adv_image_deinit(&img);
    adv_texture_deinit(&ticks);
}

/* ---- bands ----------------------------------------------------------------------------- */

enum { BANDS = 6 };

/* Pixels whose colour is not their band's (skipping those within 1e-3 of a band edge), and
 * those whose colour is no band's at all. */
static void band_check(const adv_image* img, const adv_image* table, const field* fl, int* wrong,
                       int* foreign, int* checked)
{
    *wrong = *foreign = *checked = 0;
    for (int j = 0; j < H; j++)
        for (int i = 0; i < W; i++) {
            double s = s_at(fl, i + 0.5, j + 0.5);
            if (!isfinite(s))
                continue;
            double b = s * BANDS;
            if (fabs(b - floor(b + 0.5)) < 1e-3)
                continue;
            int band = (int)floor(b);
            band = band < 0 ? 0 : band >= BANDS ? BANDS - 1 : band;
            const uint8_t* px = adv_image_row_u8(img, (uint32_t)(H - 1 - j)) + 4 * i;
            const uint8_t* want = adv_image_row_u8(table, 0) + 3 * band;
            (*checked)++;
            bool same = true;
            for (int c = 0; c < 3; c++)
                same = same && abs(px[c] - want[c]) <= 1;
            *wrong += !same;
            bool any = false;
            for (int k = 0; k < BANDS && !any; k++) {
                const uint8_t* t = adv_image_row_u8(table, 0) + 3 * k;
                any = abs(px[0] - t[0]) <= 1 && abs(px[1] - t[1]) <= 1 && abs(px[2] - t[2]) <= 1;
            }
            *foreign += !any;
        }
}

static void test_bands_classification(void** state)
{
    (void)state;
    /* value: the signed distance from the plane 0.6 x + 0.8 z + 0.3 = 0, over [-8, 4] */
    const field fl = {
        .kind = 0, .plane = { 0.6, 0.0, 0.8, 0.3 }, .origin = -8.0, .spacing = 12.0
    };
    adv_contour_map map = adv_contour_map_range(-8.0f, 4.0f);
    adv_texture table_tex;
    assert_int_equal(adv_contour_colormap_texture_init(&table_tex, ADV_COLORMAP_VIRIDIS, BANDS, 0),
                     ADV_OK);
    adv_image table;
    assert_int_equal(adv_image_init(&table, BANDS, 1, 3, ADV_PIXEL_U8, NULL), ADV_OK);
    adv_contour_colormap_build(table.pixels, BANDS, ADV_COLORMAP_VIRIDIS);
    int wrong, foreign, checked;
    adv_image img;

    begin();
    assert_int_equal(
        adv_contour_gl_draw(&fx.contour, &fx.ground,
                            &(adv_contour_draw_desc){ .modelview = &fx.view[0][0],
                                                      .projection = &fx.proj[0][0],
                                                      .plane = { 0.6f, 0.0f, 0.8f, 0.3f },
                                                      .colormap = table_tex.id,
                                                      .bands = map,
                                                      .unlit = true }),
        ADV_OK);
    end(&img, "bands derivative program");
    band_check(&img, &table, &fl, &wrong, &foreign, &checked);
    print_message("bands (contour program): %d of %d pixels in the wrong band\n", wrong, checked);
    assert_true(checked > W * H / 3);
    assert_int_equal(wrong, 0);
    adv_image_deinit(&img);

    /* The course's way: classic object-linear texgen into the same table, REPLACE. */
    begin();
    adv_classic_state st;
    adv_classic_state_default(&st);
    memcpy(st.modelview, fx.view, sizeof st.modelview);
    memcpy(st.projection, fx.proj, sizeof st.projection);
    float plane[4];
    adv_contour_map_plane(plane, map, (float[3]){ 0.6f, 0.0f, 0.8f }, 0.3f);
    adv_contour_classic_setup(&st, &table_tex, plane, NULL);
    st.texenv = ADV_TEXENV_REPLACE;
    assert_int_equal(adv_classic_draw(&fx.classic, &st, &fx.ground), ADV_OK);
    end(&img, "bands classic");
    band_check(&img, &table, &fl, &wrong, &foreign, &checked);
    print_message("bands (classic texgen): %d of %d pixels in the wrong band\n", wrong, checked);
    assert_int_equal(wrong, 0);
    adv_image_deinit(&img);

    /* Negative control: Gouraud colours (each vertex of an 8 x 8 grid its band's colour). */
    enum { N = 8 };
    size_t vc = (N + 1) * (N + 1);
    float pos[(N + 1) * (N + 1) * 3], col[(N + 1) * (N + 1) * 4];
    uint32_t idx[N * N * 6];
    for (int j = 0; j <= N; j++)
        for (int i = 0; i <= N; i++) {
            size_t v = (size_t)j * (N + 1) + i;
            pos[3 * v] = -20.0f + 40.0f * i / N, pos[3 * v + 1] = 0,
                    pos[3 * v + 2] = -20.0f + 40.0f * j / N;
            float val = 0.6f * pos[3 * v] + 0.8f * pos[3 * v + 2] + 0.3f;
            uint32_t b = adv_contour_band(map, BANDS, val);
            for (int c = 0; c < 3; c++)
                col[4 * v + c] = adv_image_row_u8(&table, 0)[3 * b + c] / 255.0f;
            col[4 * v + 3] = 1.0f;
        }
    size_t k = grid_indices(idx, N);
    adv_gl_mesh gouraud;
    assert_int_equal(adv_gl_mesh_init(&gouraud, &(adv_gl_mesh_desc){ .positions = pos,
                                                                     .colors = col,
                                                                     .vertex_count = vc,
                                                                     .indices = idx,
                                                                     .index_count = k }),
                     ADV_OK);
    begin();
    adv_classic_state_default(&st);
    memcpy(st.modelview, fx.view, sizeof st.modelview);
    memcpy(st.projection, fx.proj, sizeof st.projection);
    assert_int_equal(adv_classic_draw(&fx.classic, &st, &gouraud), ADV_OK);
    end(&img, "bands gouraud");
    band_check(&img, &table, &fl, &wrong, &foreign, &checked);
    print_message("negative control (Gouraud colours): %d wrong, %d in no band, of %d\n", wrong,
                  foreign, checked);
    assert_true(foreign > checked / 5);
    adv_image_deinit(&img);
    adv_gl_mesh_deinit(&gouraud);
    adv_image_deinit(&table);
    adv_texture_deinit(&table_tex);
}

/* ---- width across depth ----------------------------------------------------------------- */

/* Integrated darkness of each line of constant z down the middle column, for lines at least
 * 6 px from their neighbours; widths[] from near (bottom) to far. Returns how many. */
static int line_widths(const adv_image* img, const field* fl, double* widths, int capacity)
{
    double ys[H];
    int n = 0;
    double x = W / 2.0;
    for (int j = 0; j + 1 < H; j++) {
        double a = s_at(fl, x, j + 0.5), b = s_at(fl, x, j + 1.5);
        if (isfinite(a) && isfinite(b) && floor(a) != floor(b) && n < H)
            ys[n++] = j + 1.0; /* within a pixel is enough to cut the column into windows */
    }
    int count = 0;
    for (int c = 1; c + 1 < n && count < capacity; c++) {
        if (ys[c] - ys[c - 1] < 6 || ys[c + 1] - ys[c] < 6)
            continue;
        int lo = (int)(0.5 * (ys[c - 1] + ys[c])), hi = (int)(0.5 * (ys[c] + ys[c + 1]));
        double sum = 0.0;
        for (int j = lo; j < hi; j++)
            sum += dark(img, W / 2, j);
        widths[count++] = sum;
    }
    return count;
}

static void width_range(const double* w, int n, double* lo, double* hi)
{
    *lo = 1e9, *hi = 0;
    for (int i = 0; i < n; i++) {
        *lo = w[i] < *lo ? w[i] : *lo;
        *hi = w[i] > *hi ? w[i] : *hi;
    }
}

static void test_width_across_depth(void** state)
{
    (void)state;
    const field zlines = { .kind = 0, .plane = { 0, 0, 1, 0 }, .origin = 0.0, .spacing = 1.0 };
    double w[64], lo, hi;
    adv_image img;

    draw_lines(&img, ADV_CONTOUR_PLANE, &zlines, &fx.ground, "width derivative");
    int n = line_widths(&img, &zlines, w, 64);
    width_range(w, n, &lo, &hi);
    print_message("derivative, 1.5 px asked: %d lines, widths %.2f .. %.2f px\n", n, lo, hi);
    assert_true(n >= 4);
    assert_true(lo > 1.5 * 0.85 && hi < 1.5 * 1.15);
    adv_image_deinit(&img);

    adv_texture chain, single;
    assert_int_equal(
        adv_contour_lines_texture_init(&chain, NULL, ADV_CONTOUR_FILTER_CONSTANT_WIDTH), ADV_OK);
    assert_int_equal(adv_contour_lines_texture_init(&single,
                                                    &(adv_contour_lines_desc){ .size = 64 },
                                                    ADV_CONTOUR_FILTER_LINEAR),
                     ADV_OK);
    draw_classic_lines(&img, &zlines, &chain, "width chain");
    n = line_widths(&img, &zlines, w, 64);
    width_range(w, n, &lo, &hi);
    print_message("constant-width chain (2 texels): %d lines, widths %.2f .. %.2f px\n", n, lo, hi);
    assert_true(n >= 4);
    assert_true(lo > 1.5 && hi < 3.0);
    adv_image_deinit(&img);

    draw_classic_lines(&img, &zlines, &single, "width single level");
    n = line_widths(&img, &zlines, w, 64);
    width_range(w, n, &lo, &hi);
    print_message("negative control, one level (the course's stripe): widths %.2f .. %.2f px\n", lo,
                  hi);
    assert_true(n >= 4);
    assert_true(hi > 3.0 * lo);
    adv_image_deinit(&img);
    adv_texture_deinit(&chain);
    adv_texture_deinit(&single);
}

/* The legend: each band in its rows from the bottom (lo) up, the top and bottom labels' ticks
 * on the bar's own top and bottom rows (not the frame's), and a default of more than 63 bands
 * drawn (5 labels). Window rows from the top: the bar at x 10..29, rows 10..109. */
static void test_legend(void** state)
{
    (void)state;
    adv_text text;
    assert_int_equal(adv_text_init(&text), ADV_OK);
    adv_target_bind(&fx.target);
    glViewport(0, 0, W, H);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    const adv_contour_legend_desc d = { .x = 10, .y = 10, .width = 20, .height = 100,
                                        .bands = 4, .lo = 0, .hi = 1,
                                        .colormap = ADV_COLORMAP_TERRAIN };
    assert_int_equal(adv_contour_legend_draw(&text, &d), ADV_OK);
    adv_image img;
    end(&img, "legend");
    for (int i = 0; i < 4; i++) { /* band i: rows 109 - 25 i - 24 .. 109 - 25 i */
        float rgb[3];
        adv_contour_colormap_eval(rgb, ADV_COLORMAP_TERRAIN, (i + 0.5f) / 4);
        const uint8_t* px = adv_image_row_u8(&img, (uint32_t)(109 - 25 * i - 12)) + 4 * 20;
        for (int c = 0; c < 3; c++)
            assert_true(abs(px[c] - (int)lroundf(rgb[c] * 255)) <= 1);
    }
    const uint8_t* top = adv_image_row_u8(&img, 10) + 4 * 32;
    const uint8_t* bottom = adv_image_row_u8(&img, 109) + 4 * 32;
    const uint8_t* above = adv_image_row_u8(&img, 9) + 4 * 32;
    const uint8_t* below = adv_image_row_u8(&img, 110) + 4 * 32;
    print_message("legend ticks: top row %u, bottom row %u, above %u, below %u\n", top[0],
                  bottom[0], above[0], below[0]);
    assert_true(top[0] == 255 && bottom[0] == 255);
    assert_true(above[0] < 128 && below[0] < 128);
    adv_contour_legend_desc many = d;
    many.bands = 100;
    assert_int_equal(adv_contour_legend_draw(&text, &many), ADV_OK);
    adv_image_deinit(&img);
    adv_text_deinit(&text);
}

/* Bad input: a clear message naming the field, nothing drawn. */
static void test_errors(void** state)
{
    (void)state;
    adv_test_log_capture();
    adv_contour_draw_desc d = { .projection = &fx.proj[0][0] };
    adv_test_expect_invalid(adv_contour_gl_draw(&fx.contour, &fx.ground, &d), "desc.modelview");
    d.modelview = &fx.view[0][0];
    d.line_width = -1.0f;
    adv_test_expect_invalid(adv_contour_gl_draw(&fx.contour, &fx.ground, &d), "line_width");
    d.line_width = 1.0f;
    d.point[1] = NAN;
    adv_test_expect_invalid(adv_contour_gl_draw(&fx.contour, &fx.ground, &d), "desc.point");
    adv_text text;
    assert_int_equal(adv_text_init(&text), ADV_OK);
    adv_test_expect_invalid(
        adv_contour_legend_draw(&text, &(adv_contour_legend_desc){ .lo = 1, .hi = 1 }),
        "lo 1, hi 1");
    adv_text_deinit(&text);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "errors");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_lines_at_iso_values),
        cmocka_unit_test(test_ticks_at_known_spacing),
        cmocka_unit_test(test_bands_classification),
        cmocka_unit_test(test_width_across_depth),
        cmocka_unit_test(test_legend),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
