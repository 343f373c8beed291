/* Distortion correction (course 4.7), the GL passes: a checkerboard (the observer's picture)
 * goes through the warp into a 256 x 256 projector image, which the test reads back and
 * "projects": for each pixel of a simulated observer camera it casts the pixel's ray at the
 * screen, takes the hit point into the projector image and samples it (bilinear). The checker
 * edges of that simulated view are found to a fraction of a pixel and followed into lines:
 *   - dome and cylinder (grid warp): every edge straight within 1 px and within 1 px of where
 *     the picture puts it; projecting the picture unwarped bends them by several pixels;
 *   - keystone (projective texture matrix): the edges within 1 px of the picture's; unwarped
 *     they are pixels off.
 * The simulated views are saved under test-output/distortion/ when a check fails. */
#include "advgl_test.h"

#include <advgl/distortion.h>
#include <advgl/distortion_gl.h>
#include <advgl/pattern.h>
#include <advgl/texture.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

enum { PROJ = 256, VIEW = 128, CELL = 16, MIN_TRACK = 24, MAX_TRACKS = 256 };

static adv_distortion_warp warp;
static adv_texture checker;
static adv_target projector;

static int setup(void** state)
{
    if (adv_test_gl_setup(state) != 0)
        return -1;
    adv_image img = { 0 };
    adv_result r = adv_pattern_checker(&img, VIEW, VIEW, CELL, (float[4]){ 1, 1, 1, 1 },
                                       (float[4]){ 0, 0, 0, 1 });
    if (r == ADV_OK)
        r = adv_texture_init(&checker, &img, &(adv_texture_desc){ .wrap = GL_CLAMP_TO_EDGE });
    adv_image_deinit(&img);
    if (r == ADV_OK)
        r = adv_distortion_warp_init(&warp);
    if (r == ADV_OK)
        r = adv_target_init(
            &projector,
            &(adv_target_desc){ .width = PROJ, .height = PROJ, .depth = ADV_DEPTH_NONE });
    return r == ADV_OK ? 0 : -1;
}

static int teardown(void** state)
{
    adv_target_deinit(&projector);
    adv_distortion_warp_deinit(&warp);
    adv_texture_deinit(&checker);
    return adv_test_gl_teardown(state);
}

/* ---- the projector image -------------------------------------------------------------------- */

/* Clear the projector image to red (light that carries no picture), draw, read it back with
 * row 0 at the bottom (GL's order, like NDC). */
typedef enum pass { PASS_GRID, PASS_KEYSTONE, PASS_PLAIN } pass;

static void render_projector(pass kind, const adv_gl_mesh* grid, mat4 texture_matrix,
                             adv_image* out)
{
    adv_target_bind(&projector);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    if (kind == PASS_GRID)
        adv_distortion_warp_draw_grid(&warp, checker.id, grid);
    else if (kind == PASS_KEYSTONE)
        adv_distortion_warp_draw_keystone(&warp, checker.id, texture_matrix);
    else /* the picture unwarped, over the whole projector image */
        adv_distortion_warp_draw_plain(&warp, checker.id);
    assert_int_equal(adv_target_read(&projector, out, ADV_PIXEL_F32), ADV_OK);
    adv_image_flip_rows(out);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "distortion render");
}

/* Bilinear green channel of the projector image at NDC (x, y); NAN outside it or where a tap
 * is red (no picture there). */
static float sample_projector(const adv_image* img, double x, double y)
{
    double px = (x + 1) * 0.5 * PROJ - 0.5, py = (y + 1) * 0.5 * PROJ - 0.5;
    int x0 = (int)floor(px), y0 = (int)floor(py);
    if (x0 < 0 || y0 < 0 || x0 + 1 >= PROJ || y0 + 1 >= PROJ)
        return NAN;
    double fx = px - x0, fy = py - y0, sum = 0;
    for (int k = 0; k < 4; k++) {
        int xi = x0 + (k & 1), yi = y0 + (k >> 1);
        float red = adv_image_get(img, (uint32_t)xi, (uint32_t)yi, 0);
        float green = adv_image_get(img, (uint32_t)xi, (uint32_t)yi, 1);
        if (red - green > 0.5f)
            return NAN;
        sum += green * ((k & 1) ? fx : 1 - fx) * ((k >> 1) ? fy : 1 - fy);
    }
    return (float)sum;
}

static void project(mat4 vp, const double p[3], double ndc[2], double* w)
{
    double c[4];
    for (int r = 0; r < 4; r++)
        c[r] = (double)vp[0][r] * p[0] + (double)vp[1][r] * p[1] + (double)vp[2][r] * p[2] +
               (double)vp[3][r];
    *w = c[3];
    ndc[0] = c[0] / c[3], ndc[1] = c[1] / c[3];
}

/* ---- edges and lines ------------------------------------------------------------------------- */

typedef struct track {
    int count, last_row;
    double last;
    double sa, sb, saa, sab, sbb; /* sums for the line fit x = a row + b */
    double points[VIEW][2];
} track;

typedef struct line_stats {
    int tracks;          /* followed edges with >= MIN_TRACK points */
    double straightness; /* largest distance of a point from its track's fitted line, px */
    double position;     /* largest distance of a point from the picture's edge, px */
} line_stats;

/* Sub-pixel crossings of 0.5 along one row (or column) of the view, in pixel-centre units. */
static int crossings(const float* v, int stride, double* out)
{
    int n = 0;
    for (int i = 0; i + 1 < VIEW; i++) {
        float a = v[i * stride], b = v[(i + 1) * stride];
        if (isnan(a) || isnan(b) || (a - 0.5f) * (b - 0.5f) >= 0)
            continue;
        out[n++] = i + (0.5 - a) / (b - a);
    }
    return n;
}

static void track_add(track* t, int row, double x)
{
    t->points[t->count][0] = row, t->points[t->count][1] = x;
    t->count++, t->last_row = row, t->last = x;
}

/* Attach x (found on `row`) to the track it continues, or start a new one. */
static void follow(track* tracks, int* count, int row, double x)
{
    for (int k = 0; k < *count; k++)
        if (tracks[k].last_row == row - 1 && fabs(tracks[k].last - x) < 1.5) {
            track_add(&tracks[k], row, x);
            return;
        }
    if (*count < MAX_TRACKS) {
        tracks[*count] = (track){ .count = 0 };
        track_add(&tracks[(*count)++], row, x);
    }
}

/* Least squares x = a row + b; the largest |residual|. */
static double fit_residual(const track* t)
{
    double sr = 0, sx = 0, srr = 0, srx = 0, n = t->count;
    for (int i = 0; i < t->count; i++) {
        double r = t->points[i][0], x = t->points[i][1];
        sr += r, sx += x, srr += r * r, srx += r * x;
    }
    double den = n * srr - sr * sr, a = den != 0 ? (n * srx - sr * sx) / den : 0;
    double b = (sx - a * sr) / n, worst = 0;
    for (int i = 0; i < t->count; i++)
        worst = fmax(worst, fabs(t->points[i][1] - (a * t->points[i][0] + b)));
    return worst;
}

/* Edges across the rows (transpose: across the columns) of the view, followed and fitted. */
static void measure_edges(const float* view, bool transpose, line_stats* s)
{
    track* tracks = calloc(MAX_TRACKS, sizeof *tracks);
    assert_non_null(tracks);
    int count = 0;
    for (int row = 0; row < VIEW; row++) {
        double xs[VIEW];
        const float* start = transpose ? view + row : view + row * VIEW;
        int n = crossings(start, transpose ? VIEW : 1, xs);
        for (int i = 0; i < n; i++) {
            follow(tracks, &count, row, xs[i]);
            /* The picture's edges lie between pixels k CELL - 1 and k CELL. */
            double expected = round((xs[i] + 0.5) / CELL) * CELL - 0.5;
            s->position = fmax(s->position, fabs(xs[i] - expected));
        }
    }
    for (int k = 0; k < count; k++)
        if (tracks[k].count >= MIN_TRACK) {
            s->tracks++;
            s->straightness = fmax(s->straightness, fit_residual(&tracks[k]));
        }
    free(tracks);
}

static line_stats measure(const float* view)
{
    line_stats s = { 0 };
    measure_edges(view, false, &s);
    measure_edges(view, true, &s);
    return s;
}

static void save_view(const char* name, const float* view)
{
    adv_image img;
    assert_int_equal(adv_image_init(&img, VIEW, VIEW, 4, ADV_PIXEL_F32, NULL), ADV_OK);
    for (uint32_t y = 0; y < VIEW; y++)
        for (uint32_t x = 0; x < VIEW; x++) {
            float v = view[(VIEW - 1 - y) * VIEW + x];
            adv_image_set(&img, x, y, 0, isnan(v) ? 1 : v);
            adv_image_set(&img, x, y, 1, isnan(v) ? 0 : v);
            adv_image_set(&img, x, y, 2, isnan(v) ? 0 : v);
            adv_image_set(&img, x, y, 3, 1);
        }
    adv_test_save_failure(name, &img, NULL, 0);
    adv_image_deinit(&img);
}

/* ---- curved screens ---------------------------------------------------------------------------- */

static adv_warp_grid_desc curved_setup(const adv_curved_screen* screen)
{
    return (adv_warp_grid_desc){
        .screen = screen,
        .projector = { .position = { 0, 1.0, 1.0 }, .target = { 0, 0.4, -2 }, .fovy_degrees = 80 },
        .observer = { .position = { 0.15, 0.1, 0.3 },
                      .target = { 0, 0.3, -2 },
                      .fovy_degrees = 60 },
        .columns = 64,
        .rows = 64,
    };
}

/* The simulated observer: each pixel's ray, cast at the screen, lands in the projector
 * image. */
static void simulate_curved(const adv_warp_grid_desc* d, const adv_image* proj, float* view)
{
    adv_distortion_matrices om, pm;
    assert_int_equal(adv_distortion_camera_matrices(&om, &d->observer), ADV_OK);
    assert_int_equal(adv_distortion_camera_matrices(&pm, &d->projector), ADV_OK);
    mat4 inv;
    glm_mat4_inv(om.view_projection, inv);
    for (int j = 0; j < VIEW; j++)
        for (int i = 0; i < VIEW; i++) {
            vec4 ndc = { 2.0f * (i + 0.5f) / VIEW - 1, 2.0f * (j + 0.5f) / VIEW - 1, 0.5f, 1 }, e;
            glm_mat4_mulv(inv, ndc, e);
            double dir[3], hit[3], pn[2], w;
            for (int a = 0; a < 3; a++)
                dir[a] = e[a] / e[3] - d->observer.position[a];
            view[j * VIEW + i] = NAN;
            if (!adv_curved_screen_intersect(d->screen, d->observer.position, dir, hit, NULL))
                continue;
            project(pm.view_projection, hit, pn, &w);
            if (w > 0)
                view[j * VIEW + i] = sample_projector(proj, pn[0], pn[1]);
        }
}

static void check_curved(adv_curved_screen screen, const char* name)
{
    adv_warp_grid_desc d = curved_setup(&screen);
    adv_mesh grid;
    adv_gl_mesh gl_grid = { 0 };
    assert_int_equal(adv_warp_grid_build(&grid, &d, NULL), ADV_OK);
    assert_int_equal(adv_distortion_grid_upload(&gl_grid, &grid), ADV_OK);
    adv_mesh_deinit(&grid);
    float* view = malloc(sizeof(float) * VIEW * VIEW);
    assert_non_null(view);
    adv_image img;
    char label[64];

    render_projector(PASS_GRID, &gl_grid, NULL, &img);
    simulate_curved(&d, &img, view);
    adv_image_deinit(&img);
    line_stats warped = measure(view);
    print_message("%s warped: %d edges, straight within %.3f px, placed within %.3f px\n", name,
                  warped.tracks, warped.straightness, warped.position);
    if (warped.straightness > 1 || warped.position > 1 || warped.tracks < 10)
        snprintf(label, sizeof label, "distortion/%s-warped", name), save_view(label, view);

    render_projector(PASS_PLAIN, NULL, NULL, &img);
    simulate_curved(&d, &img, view);
    adv_image_deinit(&img);
    line_stats unwarped = measure(view);
    print_message("%s unwarped: %d edges, straight within %.3f px\n", name, unwarped.tracks,
                  unwarped.straightness);
    if (unwarped.straightness < 4)
        snprintf(label, sizeof label, "distortion/%s-unwarped", name), save_view(label, view);
    free(view);
    adv_gl_mesh_deinit(&gl_grid);

    assert_true(warped.tracks >= 10);
    assert_true(warped.straightness <= 1.0);
    assert_true(warped.position <= 1.0);
    assert_true(unwarped.tracks >= 4);
    assert_true(unwarped.straightness >= 4.0);
}

static void test_dome_lines_straight(void** state)
{
    (void)state;
    check_curved((adv_curved_screen){ .shape = ADV_SCREEN_DOME,
                                      .radius = 2,
                                      .azimuth_degrees = 180,
                                      .elevation_min_degrees = -45,
                                      .elevation_max_degrees = 75 },
                 "dome");
}

static void test_cylinder_lines_straight(void** state)
{
    (void)state;
    check_curved((adv_curved_screen){ .shape = ADV_SCREEN_CYLINDER,
                                      .radius = 2,
                                      .azimuth_degrees = 180,
                                      .height_min = -1.8,
                                      .height_max = 2.2 },
                 "cylinder");
}

/* ---- keystone ---------------------------------------------------------------------------------- */

/* The viewer sees the screen square-on: view pixel (i, j) is screen point (s, t). */
static void simulate_flat(const adv_keystone_desc* d, const adv_image* proj, float* view)
{
    adv_distortion_matrices pm;
    assert_int_equal(adv_distortion_camera_matrices(&pm, &d->projector), ADV_OK);
    const adv_flat_screen* s = &d->screen;
    for (int j = 0; j < VIEW; j++)
        for (int i = 0; i < VIEW; i++) {
            double u = (i + 0.5) / VIEW, v = (j + 0.5) / VIEW, p[3], pn[2], w;
            for (int a = 0; a < 3; a++)
                p[a] = s->lower_left[a] + u * (s->lower_right[a] - s->lower_left[a]) +
                       v * (s->upper_left[a] - s->lower_left[a]);
            project(pm.view_projection, p, pn, &w);
            view[j * VIEW + i] = w > 0 ? sample_projector(proj, pn[0], pn[1]) : NAN;
        }
}

static void test_keystone_edges_in_place(void** state)
{
    (void)state;
    adv_keystone_desc d = {
        .screen = { .lower_left = { -0.8, -0.6, -3 },
                    .lower_right = { 0.8, -0.6, -3 },
                    .upper_left = { -0.8, 0.6, -3 } },
        .projector = { .position = { 0.15, 0.9, 0 },
                       .target = { 0, 0, -3 },
                       .fovy_degrees = 42,
                       .aspect = 1.2 },
    };
    adv_keystone k;
    assert_int_equal(adv_distortion_keystone(&k, &d), ADV_OK);
    float* view = malloc(sizeof(float) * VIEW * VIEW);
    assert_non_null(view);
    adv_image img;
    render_projector(PASS_KEYSTONE, NULL, k.texture_matrix, &img);
    simulate_flat(&d, &img, view);
    adv_image_deinit(&img);
    int lit = 0;
    for (int p = 0; p < VIEW * VIEW; p++)
        lit += !isnan(view[p]);
    line_stats warped = measure(view);
    print_message("keystone warped: %d of %d pixels lit, %d edges, placed within %.3f px, "
                  "straight within %.3f px\n",
                  lit, VIEW * VIEW, warped.tracks, warped.position, warped.straightness);
    if (warped.position > 1)
        save_view("distortion/keystone-warped", view);

    render_projector(PASS_PLAIN, NULL, NULL, &img);
    simulate_flat(&d, &img, view);
    adv_image_deinit(&img);
    line_stats unwarped = measure(view);
    print_message("keystone unwarped: %d edges, placed within %.3f px\n", unwarped.tracks,
                  unwarped.position);
    free(view);
    /* The whole screen is lit (every corner inside the projector image; only its rim, within
     * a projector pixel of the picture's edge, meets the unlit clear colour in a bilinear
     * tap) and every edge of the picture (7 + 7 interior ones, each found along its length)
     * is where it belongs. */
    for (int c = 0; c < 4; c++)
        assert_true(fabs(k.corners_ndc[c][0]) < 1 && fabs(k.corners_ndc[c][1]) < 1);
    assert_true(lit >= VIEW * VIEW * 97 / 100);
    assert_int_equal(warped.tracks, 14);
    assert_true(warped.position <= 1.0);
    assert_true(warped.straightness <= 1.0);
    assert_true(unwarped.position >= 3.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_dome_lines_straight),
        cmocka_unit_test(test_cylinder_lines_straight),
        cmocka_unit_test(test_keystone_edges_in_place),
    };
    return cmocka_run_group_tests_name("distortion", tests, setup, teardown);
}
