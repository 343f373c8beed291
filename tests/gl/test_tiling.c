/* Tiled rendering (course 4.4 with 4.6's margins, advgl/tiling_gl.h): a 301x197 image in
 * 64x48 tiles (sizes that do not divide) equals one render of the same scene at the full size
 * within 1/255 on every channel, by both methods (NDC matrix, split frustum), for perspective
 * and orthographic projections, with 7-pixel points and 5-pixel lines placed across tile
 * edges; without the margin those primitives lose pixels at the edges (the failure the
 * margin prevents). The bands come top first with the right heights; streamed into the PNG
 * writer they give a file equal to the single render. Errors stop the render. */
#include "advgl_test.h"

#include <advgl/matrix_stack.h>
#include <advgl/png.h>
#include <advgl/tiling_gl.h>

#include <cglm/cglm.h>
#include <stdlib.h>
#include <string.h>

enum { W = 301, H = 197, TW = 64, TH = 48, POINT = 7, LINE = 5, MARGIN = POINT - 1 };

static const adv_shader_source color_vert = { "tile_test.vert",
                                              "#version 330 core\n"
                                              "layout(location = 0) in vec3 position;\n"
                                              "layout(location = 3) in vec4 color;\n"
                                              "uniform mat4 proj;\n"
                                              "uniform float point_size;\n"
                                              "out vec4 c;\n"
                                              "void main() { gl_Position = proj * vec4(position, "
                                              "1.0); gl_PointSize = point_size; c = color; }\n" };

static const adv_shader_source color_frag = { "tile_test.frag", "#version 330 core\n"
                                                                "in vec4 c;\n"
                                                                "out vec4 frag;\n"
                                                                "void main() { frag = c; }\n" };

static adv_program prog;

/* The scene: eye-space geometry made by unprojecting window positions of the full image, so
 * the same pixel layout serves both projections. */
typedef struct scene {
    mat4 proj;
    adv_tile_frustum frustum;
    adv_gl_mesh tris, lines, points;
} scene;

static const adv_tile_frustum PERSP = { false, -0.55, 0.62, -0.4, 0.37, 1.0, 20.0 };
static const adv_tile_frustum ORTHO = { true, -3.1, 2.9, -2.0, 1.9, 1.0, 20.0 };

/* Eye-space point at full-image window position (px, py) and NDC depth z. */
static void unproject(mat4 inv, float px, float py, float z, float* out)
{
    vec4 ndc = { 2.0f * px / W - 1.0f, 2.0f * py / H - 1.0f, z, 1.0f }, e;
    glm_mat4_mulv(inv, ndc, e);
    for (int k = 0; k < 3; k++)
        out[k] = e[k] / e[3];
}

typedef struct vert_list {
    float pos[64 * 3], col[64 * 4];
    size_t n;
} vert_list;

static void add(vert_list* l, mat4 inv, float px, float py, float z, float r, float g, float b)
{
    unproject(inv, px, py, z, l->pos + 3 * l->n);
    float* c = l->col + 4 * l->n;
    c[0] = r, c[1] = g, c[2] = b, c[3] = 1.0f;
    l->n++;
}

static void upload(adv_gl_mesh* m, const vert_list* l, adv_primitive prim)
{
    assert_int_equal(adv_gl_mesh_init(m, &(adv_gl_mesh_desc){ .positions = l->pos,
                                                              .colors = l->col,
                                                              .vertex_count = l->n,
                                                              .primitive = prim }),
                     ADV_OK);
}

/* Two overlapping triangles at different depths; lines and points centred just outside,
 * on and just inside tile edges (x = 64, 128, 192, 256; y = 48, 96, 144, 192). */
static void scene_init(scene* s, const adv_tile_frustum* f)
{
    s->frustum = *f;
    adv_tile_frustum_matrix(s->proj, f);
    mat4 inv;
    glm_mat4_inv(s->proj, inv);
    vert_list t = { .n = 0 }, l = { .n = 0 }, p = { .n = 0 };
    add(&t, inv, 10.3f, 7.9f, 0.2f, 0.9f, 0.2f, 0.1f);
    add(&t, inv, 290.7f, 40.2f, 0.6f, 0.1f, 0.8f, 0.3f);
    add(&t, inv, 150.2f, 188.6f, -0.4f, 0.2f, 0.3f, 0.9f);
    add(&t, inv, 40.1f, 170.3f, 0.1f, 0.8f, 0.8f, 0.2f);
    add(&t, inv, 200.5f, 20.4f, -0.2f, 0.7f, 0.3f, 0.8f);
    add(&t, inv, 280.9f, 150.1f, 0.5f, 0.3f, 0.9f, 0.9f);
    const float xs[] = { 64, 128, 192, 256 }, ys[] = { 48, 96, 144, 192 },
                off[] = { -2.3f, 0.5f, 2.6f };
    for (int i = 0; i < 4; i++)
        for (int k = 0; k < 3; k++) {
            add(&p, inv, xs[i] + off[k], 24.3f + 40.0f * k + 9.0f * i, -0.6f, 1, 1, 1);
            add(&p, inv, 30.3f + 80.0f * k + 7.0f * i, ys[i] + off[k], -0.6f, 1, 0.5f, 0);
        }
    /* Lines crossing tile edges steeply and at shallow angles. A wide line's edges must not
     * pass within the rasteriser's subpixel step (llvmpipe: 1/256 pixel) of a pixel centre,
     * where the last bit of rounding of a tile's vertices (a clipped end point) decides
     * either way: these end points (on a 1/16 grid, with slopes like 1/4) keep every edge at
     * least 0.06 pixels from every pixel centre, checked when they were chosen. */
    add(&l, inv, 40.125f, 2.25f, -0.7f, 0, 1, 1), add(&l, inv, 87.125f, 190.25f, -0.7f, 0, 1, 1);
    add(&l, inv, 4.0625f, 96.375f, -0.7f, 1, 0, 1),
        add(&l, inv, 296.9375f, 96.625f, -0.7f, 1, 0, 1);
    add(&l, inv, 19.25f, 19.1875f, -0.7f, 1, 1, 0),
        add(&l, inv, 256.75f, 188.8125f, -0.7f, 1, 1, 0);
    add(&l, inv, 124.75f, 48.75f, -0.7f, 0.5f, 1, 0.5f),
        add(&l, inv, 193.1875f, 48.125f, -0.7f, 0.5f, 1, 0.5f);
    upload(&s->tris, &t, ADV_PRIM_TRIANGLES);
    upload(&s->lines, &l, ADV_PRIM_LINES);
    upload(&s->points, &p, ADV_PRIM_POINTS);
}

static void scene_deinit(scene* s)
{
    adv_gl_mesh_deinit(&s->tris);
    adv_gl_mesh_deinit(&s->lines);
    adv_gl_mesh_deinit(&s->points);
}

/* Draw with projection proj into the bound framebuffer at its viewport. */
static void scene_draw(const scene* s, const float* proj)
{
    glUseProgram(prog.id);
    glUniformMatrix4fv(adv_program_uniform(&prog, "proj"), 1, GL_FALSE, proj);
    glUniform1f(adv_program_uniform(&prog, "point_size"), (float)POINT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_PROGRAM_POINT_SIZE);
    adv_gl_mesh_draw(&s->tris);
    glLineWidth((float)LINE);
    adv_gl_mesh_draw(&s->lines);
    glLineWidth(1.0f);
    adv_gl_mesh_draw(&s->points);
    glDisable(GL_PROGRAM_POINT_SIZE);
    glDisable(GL_DEPTH_TEST);
    glUseProgram(0);
}

static void single_render(const scene* s, adv_image* out)
{
    adv_target t = { 0 };
    assert_int_equal(adv_target_init(&t, &(adv_target_desc){ .width = W, .height = H }), ADV_OK);
    adv_target_bind(&t);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    scene_draw(s, (const float*)s->proj);
    assert_int_equal(adv_target_read(&t, out, ADV_PIXEL_U8), ADV_OK);
    adv_target_deinit(&t);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

static adv_result draw_cb(void* user, const adv_tile_view* v)
{
    scene_draw(user, v->proj);
    return ADV_OK;
}

/* Collects the bands into one image, checking their order and heights. */
typedef struct collector {
    adv_image img;
    uint32_t rows, calls, first_height;
} collector;

static adv_result band_cb(void* user, const adv_image* band)
{
    collector* c = user;
    assert_int_equal(band->width, W);
    assert_int_equal(band->channels, 4);
    assert_true(c->rows + band->height <= H);
    if (c->calls++ == 0)
        c->first_height = band->height;
    for (uint32_t k = 0; k < band->height; k++)
        memcpy(adv_image_row_u8(&c->img, c->rows + k),
               (const uint8_t*)band->pixels + k * band->stride, (size_t)W * 4);
    c->rows += band->height;
    return ADV_OK;
}

static adv_tile_render_desc tiled_desc(scene* s, adv_tile_method method, uint32_t margin)
{
    return (adv_tile_render_desc){ .width = W,
                                   .height = H,
                                   .tile_width = TW,
                                   .tile_height = TH,
                                   .margin = margin,
                                   .method = method,
                                   .projection = (const float*)s->proj,
                                   .frustum = &s->frustum,
                                   .clear_color = { 0, 0, 0, 1 },
                                   .draw = draw_cb,
                                   .draw_user = s };
}

static void tiled_render(scene* s, adv_tile_method method, uint32_t margin, collector* c)
{
    assert_int_equal(adv_image_init(&c->img, W, H, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    adv_tile_render_desc d = tiled_desc(s, method, margin);
    d.band = band_cb;
    d.band_user = c;
    assert_int_equal(adv_tile_render(&d), ADV_OK);
    assert_int_equal(c->rows, H);
    assert_int_equal(c->calls, (H + TH - 1) / TH);
    assert_int_equal(c->first_height, H % TH); /* the top row of tiles, the short one, first */
}

static const double TOL = 1.0 / 255.0 + 1e-6;

static void check_tiled_equals_single(const adv_tile_frustum* f, adv_tile_method method,
                                      const char* name)
{
    scene s;
    scene_init(&s, f);
    adv_image single;
    single_render(&s, &single);
    collector c = { 0 };
    tiled_render(&s, method, MARGIN, &c);
    adv_test_assert_images_close(name, &c.img, &single, TOL);
    /* Without the margin the wide primitives centred beyond a tile edge are clipped away. */
    collector bare = { 0 };
    tiled_render(&s, method, 0, &bare);
    adv_image_comparison cmp;
    assert_int_equal(adv_image_compare(&cmp, &bare.img, &single, TOL), ADV_OK);
    assert_true(cmp.over_tolerance > 20);
    adv_image_deinit(&bare.img);
    adv_image_deinit(&c.img);
    adv_image_deinit(&single);
    scene_deinit(&s);
    adv_test_assert_no_gl_errors(adv_test_ctx(), name);
}

static void test_perspective_ndc(void** st)
{
    (void)st;
    check_tiled_equals_single(&PERSP, ADV_TILE_NDC, "tile_persp_ndc");
}

static void test_perspective_frustum(void** st)
{
    (void)st;
    check_tiled_equals_single(&PERSP, ADV_TILE_FRUSTUM, "tile_persp_frustum");
}

static void test_orthographic_ndc(void** st)
{
    (void)st;
    check_tiled_equals_single(&ORTHO, ADV_TILE_NDC, "tile_ortho_ndc");
}

static void test_orthographic_frustum(void** st)
{
    (void)st;
    check_tiled_equals_single(&ORTHO, ADV_TILE_FRUSTUM, "tile_ortho_frustum");
}

static adv_result png_band(void* user, const adv_image* band)
{
    return adv_png_writer_write_rows(user, band);
}

/* Streamed into the PNG writer band by band, the file equals the single render. */
static void test_streamed_png_equals_single(void** st)
{
    (void)st;
    scene s;
    scene_init(&s, &PERSP);
    adv_image single, file;
    single_render(&s, &single);
    char* dir = adv_test_fresh_dir("tile_render", "png");
    char path[1024];
    snprintf(path, sizeof path, "%s/tiled.png", dir);
    adv_png_writer* w = NULL;
    assert_int_equal(adv_png_writer_open(&w, path, W, H, 4, NULL), ADV_OK);
    adv_tile_render_desc d = tiled_desc(&s, ADV_TILE_NDC, MARGIN);
    d.band = png_band;
    d.band_user = w;
    assert_int_equal(adv_tile_render(&d), ADV_OK);
    assert_int_equal(adv_png_writer_close(w), ADV_OK);
    assert_int_equal(adv_png_read(&file, path, NULL), ADV_OK);
    adv_test_assert_images_close("tile_png", &file, &single, TOL);
    adv_image_deinit(&file);
    adv_image_deinit(&single);
    free(dir);
    scene_deinit(&s);
}

static adv_result failing_draw(void* user, const adv_tile_view* v)
{
    int* calls = user;
    ++*calls;
    return v->index == 8 ? ADV_ERR_GL : ADV_OK;
}

static adv_result count_band(void* user, const adv_image* band)
{
    (void)band;
    ++*(int*)user;
    return ADV_OK;
}

/* A draw error stops the render at once and is returned; state is restored; a tile with
 * margins beyond the largest target and a missing projection are refused. */
static void test_errors_and_state(void** st)
{
    (void)st;
    int draws = 0, bands = 0;
    float proj[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    adv_tile_render_desc d = { .width = W,
                               .height = H,
                               .tile_width = 50,
                               .tile_height = 150,
                               .projection = proj,
                               .draw = failing_draw,
                               .draw_user = &draws,
                               .band = count_band,
                               .band_user = &bands };
    glViewport(3, 4, 50, 60);
    assert_int_equal(adv_tile_render(&d), ADV_ERR_GL);
    assert_int_equal(draws, 9); /* 7 columns: the top row, then two tiles of the next */
    assert_int_equal(bands, 1);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    assert_int_equal(vp[0], 3);
    assert_int_equal(vp[3], 60);
    assert_false(glIsEnabled(GL_SCISSOR_TEST));

    adv_test_log_clear();
    d.margin = 1u << 20;
    assert_int_equal(adv_tile_render(&d), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("render target"));

    d = (adv_tile_render_desc){ .width = W,
                                .height = H,
                                .method = ADV_TILE_FRUSTUM,
                                .projection = proj,
                                .draw = failing_draw,
                                .draw_user = &draws,
                                .band = count_band,
                                .band_user = &bands };
    assert_int_equal(adv_tile_render(&d), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("frustum"));
    adv_test_assert_no_gl_errors(adv_test_ctx(), "tile errors");
}

/* The default tile: the whole image when it fits; at most 1024 wide and 1 Mpixel; bands held
 * to max_band_bytes. */
static void test_default_size(void** st)
{
    (void)st;
    uint32_t w = 0, h = 0;
    adv_tile_render_desc d = { .width = W, .height = H };
    assert_int_equal(adv_tile_default_size(&d, &w, &h), ADV_OK);
    assert_int_equal(w, W);
    assert_int_equal(h, H);
    d = (adv_tile_render_desc){ .width = 100000,
                                .height = 100000,
                                .max_band_bytes = 100000 * 4 * 10 };
    assert_int_equal(adv_tile_default_size(&d, &w, &h), ADV_OK);
    assert_int_equal(w, 1024);
    assert_int_equal(h, 10);
    d.max_band_bytes = 0; /* 64 MiB: 167 rows of 100000, fewer than 1 Mpixel / 1024 */
    assert_int_equal(adv_tile_default_size(&d, &w, &h), ADV_OK);
    assert_int_equal(h, (64u << 20) / 400000u);
    d = (adv_tile_render_desc){ .width = 5000, .height = 5000 };
    assert_int_equal(adv_tile_default_size(&d, &w, &h), ADV_OK);
    assert_int_equal(w, 1024);
    assert_int_equal(h, 1024);
}

static int setup(void** state)
{
    if (adv_test_gl_setup(state) != 0)
        return -1;
    return adv_program_init(&prog, &(adv_program_desc){ .vs = &color_vert, .fs = &color_frag }) ==
                   ADV_OK
               ? 0
               : -1;
}

static int teardown(void** state)
{
    adv_program_deinit(&prog);
    return adv_test_gl_teardown(state);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_perspective_ndc),
        cmocka_unit_test(test_perspective_frustum),
        cmocka_unit_test(test_orthographic_ndc),
        cmocka_unit_test(test_orthographic_frustum),
        cmocka_unit_test(test_streamed_png_equals_single),
        cmocka_unit_test(test_errors_and_state),
        cmocka_unit_test(test_default_size),
    };
    return cmocka_run_group_tests_name("tile_render", tests, setup, teardown);
}
