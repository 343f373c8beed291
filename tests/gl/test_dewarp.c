/* Image dewarping (course 5.15), against OpenCV:
 *   - the lens model: advgl's forward distortion equals cv::projectPoints and its Newton
 *     inverse equals cv::undistortPoints run to convergence (1e-6 px);
 *   - straight lines: a checkerboard photographed through a barrel lens is made with
 *     OpenCV's inverse (not advgl's), dewarped by the grid and by the per-pixel path; its
 *     edges come out straight and where the ideal camera puts them, within 0.5 px (the
 *     distorted input, the negative control, is off by many pixels);
 *   - the picture: both paths equal cv::undistort of the same image within 2/255 at every
 *     pixel whose source lies at least 2 px inside the source image (at the border OpenCV
 *     blends with its constant border colour, advgl discards);
 *   - producing distortion: the grid's PRODUCE warp of the ideal checkerboard equals the
 *     OpenCV-made distorted one;
 *   - a fisheye (OpenCV's model) dewarped to a perspective view equals
 *     cv::fisheye::undistortImage within 2/255 away from the border. */
#include "advgl_test.h"
#include "dewarp_opencv.h"

#include <advgl/dewarp.h>
#include <advgl/dewarp_gl.h>
#include <advgl/texture.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 320, H = 240, SQUARE = 24 };

static const adv_lens barrel = { .model = ADV_LENS_PINHOLE,
                                 .k = { 260, 260, 159.5, 119.5 },
                                 .k1 = -0.28,
                                 .k2 = 0.07,
                                 .p1 = 0.001,
                                 .p2 = -0.0015 };

static void cv_coeffs(const adv_lens* L, double K[4], double D[8])
{
    K[0] = L->k.fx, K[1] = L->k.fy, K[2] = L->k.cx, K[3] = L->k.cy;
    const double d[8] = { L->k1, L->k2, L->p1, L->p2, L->k3, L->k4, L->k5, L->k6 };
    memcpy(D, d, sizeof d);
}

static adv_dewarp_gl dw;
static adv_target out;

static int setup(void** state)
{
    if (adv_test_gl_setup(state) != 0)
        return -1;
    adv_result r = adv_dewarp_gl_init(&dw);
    if (r == ADV_OK)
        r = adv_target_init(&out,
                            &(adv_target_desc){ .width = W, .height = H, .depth = ADV_DEPTH_NONE });
    return r == ADV_OK ? 0 : -1;
}

static int teardown(void** state)
{
    adv_target_deinit(&out);
    adv_dewarp_gl_deinit(&dw);
    return adv_test_gl_teardown(state);
}

/* ---- the checkerboard ------------------------------------------------------------------------- */

/* A smooth square wave: 0 on the edges u = n SQUARE, +-1 inside the squares (edges about
 * 2.5 px wide). */
static double wave(double u) { return tanh(3.0 * sin(3.14159265358979323846 * u / SQUARE)); }

/* The ideal checkerboard at pixel (u, v) of the ideal camera: edges through the principal
 * point and every SQUARE pixels from it. */
static double board(double u, double v)
{
    return 0.5 + 0.5 * wave(u - barrel.k.cx) * wave(v - barrel.k.cy);
}

static uint8_t to_u8(double x) { return (uint8_t)lround(fmin(fmax(x, 0), 1) * 255); }

/* The ideal board as an image, and the board seen through `barrel`, made with OpenCV's
 * inverse: each distorted pixel shows the board where cv::undistortPoints puts it. */
static void make_boards(uint8_t* ideal, uint8_t* distorted, double* ideal_of_distorted)
{
    double K[4], D[8];
    cv_coeffs(&barrel, K, D);
    double* px = malloc(sizeof(double) * 2 * W * H);
    double* id = malloc(sizeof(double) * 2 * W * H);
    assert_non_null(px);
    assert_non_null(id);
    for (int v = 0; v < H; v++)
        for (int u = 0; u < W; u++)
            px[2 * (v * W + u)] = u, px[2 * (v * W + u) + 1] = v;
    assert_int_equal(cv_undistort_points(id, px, (size_t)W * H, K, D, 200), 0);
    for (int i = 0; i < W * H; i++) {
        distorted[i] = to_u8(board(id[2 * i], id[2 * i + 1]));
        ideal[i] = to_u8(board(i % W, i / W));
    }
    if (ideal_of_distorted)
        memcpy(ideal_of_distorted, id, sizeof(double) * 2 * W * H);
    free(px);
    free(id);
}

static void upload(adv_texture* t, const uint8_t* pixels, int w, int h)
{
    adv_image img = { 0 };
    assert_int_equal(adv_image_init(&img, (uint32_t)w, (uint32_t)h, 1, ADV_PIXEL_U8, NULL), ADV_OK);
    for (int y = 0; y < h; y++)
        memcpy(adv_image_row_u8(&img, (uint32_t)y), pixels + (size_t)y * w, (size_t)w);
    assert_int_equal(adv_texture_init(t, &img, &(adv_texture_desc){ .wrap = GL_CLAMP_TO_EDGE }),
                     ADV_OK);
    adv_image_deinit(&img);
}

typedef enum path { GRID, PIXELS } path;

/* Draw the warp `d` of `source` by `p` into out (cleared to 0) and read it as 8-bit grey. */
static void warp(uint8_t* dst, GLuint source, const adv_dewarp_desc* d, path p)
{
    adv_gl_mesh grid = { 0 };
    if (p == GRID) {
        adv_mesh m = { 0 };
        assert_int_equal(adv_dewarp_grid_build(&m, d, NULL), ADV_OK);
        assert_int_equal(adv_distortion_grid_upload(&grid, &m), ADV_OK);
        adv_mesh_deinit(&m);
    }
    adv_target_bind(&out);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    if (p == GRID)
        adv_dewarp_draw_grid(&dw, source, &grid);
    else
        adv_dewarp_draw_pixels(&dw, source, d);
    adv_image img = { 0 };
    assert_int_equal(adv_target_read(&out, &img, ADV_PIXEL_U8), ADV_OK);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            dst[y * W + x] = adv_image_row_u8(&img, (uint32_t)y)[4 * x];
    adv_image_deinit(&img);
    adv_gl_mesh_deinit(&grid);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "dewarp");
}

/* ---- the lens model against OpenCV's -------------------------------------------------------- */

static void test_model_matches_opencv(void** state)
{
    (void)state;
    double K[4], D[8];
    adv_lens L = barrel;
    L.k3 = 0.01, L.k4 = 0.02, L.k5 = -0.01, L.k6 = 0.005; /* the rational model too */
    cv_coeffs(&L, K, D);
    enum { N = 13 * 11 };
    double xy[2 * N], cvpx[2 * N], back[2 * N];
    for (int i = 0; i < N; i++)
        xy[2 * i] = -0.6 + 1.2 * (i % 13) / 12.0, xy[2 * i + 1] = -0.45 + 0.9 * (i / 13) / 10.0;
    assert_int_equal(cv_project(cvpx, xy, N, K, D), 0);
    assert_int_equal(cv_undistort_points(back, cvpx, N, K, D, 200), 0);
    double worst_fwd = 0, worst_inv = 0;
    for (int i = 0; i < N; i++) {
        const double ideal[2] = { K[0] * xy[2 * i] + K[2], K[1] * xy[2 * i + 1] + K[3] };
        double px[2], inv[2];
        assert_true(adv_lens_distort_point(&L, NULL, ideal, px));
        worst_fwd = fmax(worst_fwd, hypot(px[0] - cvpx[2 * i], px[1] - cvpx[2 * i + 1]));
        assert_true(adv_lens_undistort_point(&L, NULL, &cvpx[2 * i], inv));
        worst_inv = fmax(worst_inv, hypot(inv[0] - back[2 * i], inv[1] - back[2 * i + 1]));
    }
    printf("pinhole model vs OpenCV: projectPoints %.2g px, undistortPoints %.2g px\n", worst_fwd,
           worst_inv);
    assert_true(worst_fwd < 1e-6);
    assert_true(worst_inv < 1e-6);
}

/* ---- straight lines ----------------------------------------------------------------------- */

typedef struct line_stats {
    int points;
    double straightness; /* largest residual from its edge's fitted line, px */
    double position;     /* largest distance from where the ideal camera puts the edge, px */
} line_stats;

/* Sub-pixel crossings of 0.5 near each ideal edge u = cx + n SQUARE, along the rows in the
 * middle half of each square (where the crossing edge is the vertical one), for pixels the
 * warp filled (non-zero neighbours); transposed for the horizontal edges. */
static void measure_edges(const uint8_t* img, bool vertical, line_stats* s)
{
    const double c0 = vertical ? barrel.k.cx : barrel.k.cy;
    const int along = vertical ? H : W, across = vertical ? W : H;
    for (int n = -8; n <= 8; n++) {
        const double edge = c0 + n * SQUARE;
        if (edge < 4 || edge > across - 5)
            continue;
        double sa = 0, sb = 0, saa = 0, sab = 0, pts[W][2];
        int count = 0;
        for (int a = 0; a < along; a++) {
            const double other = fabs(wave(a - (vertical ? barrel.k.cy : barrel.k.cx)));
            if (other < 0.9)
                continue;
            for (int b = (int)floor(edge) - 3; b <= (int)floor(edge) + 3; b++) {
                const int i0 = vertical ? a * W + b : b * W + a;
                const int i1 = vertical ? i0 + 1 : i0 + W;
                const double f0 = img[i0] / 255.0, f1 = img[i1] / 255.0;
                if (img[i0] == 0 || img[i1] == 0 || (f0 - 0.5) * (f1 - 0.5) >= 0)
                    continue;
                const double x = b + (0.5 - f0) / (f1 - f0);
                pts[count][0] = a, pts[count][1] = x, count++;
                sa += a, sb += x, saa += (double)a * a, sab += a * x;
                s->position = fmax(s->position, fabs(x - edge));
                break;
            }
        }
        if (count < 20)
            continue;
        const double slope = (count * sab - sa * sb) / (count * saa - sa * sa);
        const double icept = (sb - slope * sa) / count;
        for (int i = 0; i < count; i++)
            s->straightness = fmax(s->straightness,
                                   fabs(pts[i][1] - (slope * pts[i][0] + icept)) /
                                       sqrt(1 + slope * slope));
        s->points += count;
    }
}

static line_stats lines_of(const uint8_t* img)
{
    line_stats s = { 0 };
    measure_edges(img, true, &s);
    measure_edges(img, false, &s);
    return s;
}

static adv_dewarp_desc undo_desc(uint32_t cells_x, uint32_t cells_y)
{
    return (adv_dewarp_desc){ .lens = barrel, .width = W, .height = H, .columns = cells_x,
                              .rows = cells_y };
}

static void test_lines_come_out_straight(void** state)
{
    (void)state;
    uint8_t* ideal = malloc(W * H);
    uint8_t* distorted = malloc(W * H);
    uint8_t* result = malloc(W * H);
    assert_non_null(ideal), assert_non_null(distorted), assert_non_null(result);
    make_boards(ideal, distorted, NULL);
    adv_texture src = { 0 };
    upload(&src, distorted, W, H);

    line_stats before = lines_of(distorted);
    printf("distorted input: %d edge points, straightness %.2f px, position %.2f px\n",
           before.points, before.straightness, before.position);
    assert_true(before.straightness > 3 && before.position > 3); /* the negative control */

    const adv_dewarp_desc d = undo_desc(0, 0);
    for (int p = GRID; p <= PIXELS; p++) {
        warp(result, src.id, &d, (path)p);
        line_stats after = lines_of(result);
        printf("dewarped (%s): %d edge points, straightness %.3f px, position %.3f px\n",
               p == GRID ? "grid 32x24" : "per pixel", after.points, after.straightness,
               after.position);
        assert_true(after.points > 1500);
        assert_true(after.straightness < 0.5);
        assert_true(after.position < 0.5);
    }
    adv_texture_deinit(&src);
    free(ideal), free(distorted), free(result);
}

/* ---- the picture against cv::undistort ----------------------------------------------------- */

/* Largest difference (in 1/255) over pixels whose exact source is >= 2 px inside the source;
 * *count gets their number. */
static int max_diff_inside(const uint8_t* a, const uint8_t* b, const adv_dewarp_desc* d,
                           int* count)
{
    int worst = 0;
    *count = 0;
    for (int v = 0; v < H; v++)
        for (int u = 0; u < W; u++) {
            double src[2];
            if (!adv_dewarp_map(d, (double[2]){ u, v }, src) || src[0] < 2 || src[1] < 2 ||
                src[0] > W - 3 || src[1] > H - 3)
                continue;
            (*count)++;
            int e = abs((int)a[v * W + u] - (int)b[v * W + u]);
            worst = e > worst ? e : worst;
        }
    return worst;
}

static void test_matches_cv_undistort(void** state)
{
    (void)state;
    uint8_t* ideal = malloc(W * H);
    uint8_t* distorted = malloc(W * H);
    uint8_t* ref = malloc(W * H);
    uint8_t* result = malloc(W * H);
    assert_non_null(ideal), assert_non_null(distorted), assert_non_null(ref);
    assert_non_null(result);
    make_boards(ideal, distorted, NULL);
    double K[4], D[8];
    cv_coeffs(&barrel, K, D);
    assert_int_equal(cv_undistort(ref, distorted, W, H, K, D), 0);
    adv_texture src = { 0 };
    upload(&src, distorted, W, H);
    const struct {
        path p;
        uint32_t cols, rows;
        const char* name;
    } runs[] = { { PIXELS, 0, 0, "per pixel" }, { GRID, 64, 48, "grid 64x48" } };
    for (size_t i = 0; i < sizeof runs / sizeof runs[0]; i++) {
        const adv_dewarp_desc d = undo_desc(runs[i].cols, runs[i].rows);
        warp(result, src.id, &d, runs[i].p);
        int n;
        int worst = max_diff_inside(result, ref, &d, &n);
        printf("%s vs cv::undistort: max %d/255 over %d pixels\n", runs[i].name, worst, n);
        assert_true(n > W * H * 9 / 10);
        assert_true(worst <= 2);
    }
    /* Negative control: the distorted input itself is far from cv::undistort's result. */
    int n;
    const adv_dewarp_desc d0 = undo_desc(0, 0);
    assert_true(max_diff_inside(distorted, ref, &d0, &n) > 100);
    adv_texture_deinit(&src);
    free(ideal), free(distorted), free(ref), free(result);
}

/* A source whose rows run bottom-up (a render target) read with source_bottom_up gives the
 * same output as the top-down upload. */
static void test_bottom_up_source(void** state)
{
    (void)state;
    uint8_t* ideal = malloc(W * H);
    uint8_t* distorted = malloc(W * H);
    uint8_t* flipped = malloc(W * H);
    uint8_t* a = malloc(W * H);
    uint8_t* b = malloc(W * H);
    assert_non_null(ideal), assert_non_null(distorted), assert_non_null(flipped);
    assert_non_null(a), assert_non_null(b);
    make_boards(ideal, distorted, NULL);
    for (int y = 0; y < H; y++)
        memcpy(flipped + (size_t)y * W, distorted + (size_t)(H - 1 - y) * W, W);
    adv_texture down = { 0 }, up = { 0 };
    upload(&down, distorted, W, H);
    upload(&up, flipped, W, H);
    adv_dewarp_desc d = undo_desc(0, 0);
    for (int p = GRID; p <= PIXELS; p++) {
        d.source_bottom_up = false;
        warp(a, down.id, &d, (path)p);
        d.source_bottom_up = true;
        warp(b, up.id, &d, (path)p);
        int n;
        assert_true(max_diff_inside(a, b, &d, &n) <= 1);
        /* compared over most of the picture, and a checkerboard came out (not two blanks) */
        size_t dark = 0, light = 0;
        for (size_t i = 0; i < (size_t)W * H; i++)
            dark += a[i] < 64, light += a[i] > 192;
        assert_true(n > W * H / 2);
        assert_true(dark > (size_t)W * H / 8 && light > (size_t)W * H / 8);
    }
    adv_texture_deinit(&down), adv_texture_deinit(&up);
    free(ideal), free(distorted), free(flipped), free(a), free(b);
}

/* ---- producing the distortion ------------------------------------------------------------- */

static void test_produces_distortion(void** state)
{
    (void)state;
    uint8_t* ideal = malloc(W * H);
    uint8_t* distorted = malloc(W * H);
    uint8_t* ref = malloc(W * H);
    uint8_t* result = malloc(W * H);
    double* map = malloc(sizeof(double) * 2 * W * H);
    assert_non_null(ideal), assert_non_null(distorted), assert_non_null(ref);
    assert_non_null(result), assert_non_null(map);
    make_boards(ideal, distorted, map);
    /* The reference: the ideal image resampled by OpenCV at OpenCV's inverse. */
    assert_int_equal(cv_remap(ref, ideal, W, H, map), 0);
    adv_texture src = { 0 };
    upload(&src, ideal, W, H);
    adv_dewarp_desc d = undo_desc(128, 96); /* the inverse bends more at the border */
    d.direction = ADV_DEWARP_PRODUCE;
    for (int p = PIXELS; p >= GRID; p--) {
        warp(result, src.id, &d, (path)p);
        int n;
        int worst = max_diff_inside(result, ref, &d, &n);
        printf("produce (%s) vs cv::remap at cv::undistortPoints: max %d/255 over %d pixels\n",
               p == GRID ? "grid 128x96" : "per pixel", worst, n);
        assert_true(n > W * H / 2);
        assert_true(worst <= 2);
        line_stats s = lines_of(result);
        assert_true(s.straightness > 3); /* the lines are bent now */
    }
    adv_texture_deinit(&src);
    free(ideal), free(distorted), free(ref), free(result), free(map);
}

/* ---- a fisheye to a perspective view --------------------------------------------------------- */

static void test_fisheye_matches_opencv(void** state)
{
    (void)state;
    const adv_lens fish = { .model = ADV_LENS_FISHEYE,
                            .k = { 95, 95, 159.5, 119.5 },
                            .k1 = 0.02,
                            .k2 = -0.01,
                            .k3 = 0.003,
                            .k4 = -0.0005 };
    /* The fisheye picture: a board (squares 0.4 wide) on the plane z = 1, made point by
     * point: each fisheye pixel's ray (adv_lens_unproject) meets the plane. The warp under
     * test uses the forward model only, and the reference is OpenCV's. */
    uint8_t* fisheye = malloc(W * H);
    uint8_t* ref = malloc(W * H);
    uint8_t* result = malloc(W * H);
    assert_non_null(fisheye), assert_non_null(ref), assert_non_null(result);
    for (int v = 0; v < H; v++)
        for (int u = 0; u < W; u++) {
            double dir[3];
            double val = 0.25;
            if (adv_lens_unproject(&fish, (double[2]){ u, v }, dir, NULL) && dir[2] > 0.05)
                val = 0.5 + 0.5 * wave(60 * dir[0] / dir[2]) * wave(60 * dir[1] / dir[2]);
            fisheye[v * W + u] = to_u8(val);
        }
    const adv_pinhole view = { 110, 110, 159.5, 119.5 };
    double K[4] = { fish.k.fx, fish.k.fy, fish.k.cx, fish.k.cy };
    double D[4] = { fish.k1, fish.k2, fish.k3, fish.k4 };
    double Knew[4] = { view.fx, view.fy, view.cx, view.cy };
    assert_int_equal(cv_fisheye_undistort(ref, fisheye, W, H, K, D, Knew), 0);
    adv_texture src = { 0 };
    upload(&src, fisheye, W, H);
    const adv_dewarp_desc d = { .lens = fish, .width = W, .height = H, .view = view,
                                .columns = 128, .rows = 96 };
    for (int p = PIXELS; p >= GRID; p--) {
        warp(result, src.id, &d, (path)p);
        int n;
        int worst = max_diff_inside(result, ref, &d, &n);
        printf("fisheye (%s) vs cv::fisheye::undistortImage: max %d/255 over %d pixels\n",
               p == GRID ? "grid 128x96" : "per pixel", worst, n);
        assert_true(n > W * H * 9 / 10);
        assert_true(worst <= 2);
    }
    adv_texture_deinit(&src);
    free(fisheye), free(ref), free(result);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_model_matches_opencv),
        cmocka_unit_test(test_lines_come_out_straight),
        cmocka_unit_test(test_matches_cv_undistort),
        cmocka_unit_test(test_bottom_up_source),
        cmocka_unit_test(test_produces_distortion),
        cmocka_unit_test(test_fisheye_matches_opencv),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
