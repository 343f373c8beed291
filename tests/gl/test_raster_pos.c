/* The raster position and glDrawPixels (course 4.5) and wide points and lines at the viewport
 * edge (course 4.6), advgl/raster_pos.h. Everything renders into a 96x96 target whose
 * viewport is the 64x64 square at (16, 16), so that a pixel drawn outside the viewport shows.
 *   - Images whose origin lies left of, below, and beyond the top right of the viewport:
 *     every pixel of the target is compared with a CPU model (the texel under each pixel
 *     centre inside the viewport, the clear colour elsewhere), for RGBA, grey, grey + alpha
 *     and float RGB images, fractional origins, zooms 2, 3, -1 and -2, and a scissor box.
 *   - A raster position outside the clip volume is invalid and draws nothing (GL 1.x's pop);
 *     set inside and moved outside (the glBitmap trick) the same image is drawn clipped.
 *   - Depth: the raster z is tested and written; the depth mask is honoured.
 *   - Wide points (size 9) and lines (width 7) whose centres lie 1 to 4 pixels outside each
 *     edge: no pixel without the guard band (clipped by their centre), exactly the pixels of
 *     their squares and bands inside the viewport with it, none outside.
 *   - GL state (unpack state, viewport, scissor, polygon mode) is restored; limits refused. */
#include "advgl_test.h"

#include <advgl/classic.h>
#include <advgl/matrix_stack.h>
#include <advgl/raster_pos.h>

#include <math.h>
#include <string.h>

enum { TW = 96, TH = 96, VX = 16, VY = 16, VW = 64, VH = 64, IW = 23, IH = 17 };
enum { POINT = 9, LINE = 7 };

static const uint8_t clear_rgba[4] = { 10, 20, 30, 255 };
static adv_target target;
static adv_pixels pixels;

static int setup(void** state)
{
    int r = adv_test_gl_setup(state);
    if (r != 0)
        return r;
    if (adv_target_init(&target, &(adv_target_desc){ .width = TW, .height = TH }) != ADV_OK)
        return -1;
    return adv_pixels_init(&pixels) == ADV_OK ? 0 : -1;
}

static int teardown(void** state)
{
    adv_pixels_deinit(&pixels);
    adv_target_deinit(&target);
    return adv_test_gl_teardown(state);
}

/* Bind the target, clear colour and depth (to 1), viewport at the 64x64 square. */
static void begin_frame(void)
{
    adv_target_bind(&target);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(clear_rgba[0] / 255.0f, clear_rgba[1] / 255.0f, clear_rgba[2] / 255.0f, 1);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glViewport(VX, VY, VW, VH);
}

static adv_image read_target(void)
{
    adv_image img = { 0 };
    assert_int_equal(adv_target_read(&target, &img, ADV_PIXEL_U8), ADV_OK);
    return img;
}

/* Pixel (x, y) in GL window coordinates of an image read top row first. */
static uint8_t* at(const adv_image* img, int x, int y)
{
    return adv_image_row_u8(img, (uint32_t)(img->height - 1 - (uint32_t)y)) + 4 * (size_t)x;
}

/* ---- images to draw and the CPU model of glDrawPixels ------------------------------- */

/* Texel (column c, adv_image row r) of the test pictures, all different. */
static uint8_t texel_value(uint32_t c, uint32_t r, uint32_t channel)
{
    const uint32_t v[4] = { 11 * c, 13 * r, 200 - 5 * c, 255 - 7 * r };
    return (uint8_t)v[channel];
}

static adv_image test_image(uint32_t channels, adv_pixel_type type)
{
    adv_image img = { 0 };
    assert_int_equal(adv_image_init(&img, IW, IH, channels, type, NULL), ADV_OK);
    for (uint32_t r = 0; r < IH; r++)
        for (uint32_t c = 0; c < IW; c++)
            for (uint32_t k = 0; k < channels; k++)
                adv_image_set(&img, c, r, k, texel_value(c, r, k) / 255.0f);
    return img;
}

/* What an RGBA8 framebuffer holds for texel (c, r) of img: grey as luminance, a missing alpha
 * as 1 (GL 1.x's LUMINANCE and LUMINANCE_ALPHA). */
static void expected_texel(const adv_image* img, uint32_t c, uint32_t r, uint8_t out[4])
{
    uint8_t v[4];
    for (uint32_t k = 0; k < 4; k++)
        v[k] = k < img->channels ? (uint8_t)lroundf(adv_image_get(img, c, r, k) * 255) : 255;
    bool grey = img->channels <= 2;
    out[0] = v[0];
    out[1] = grey ? v[0] : v[1];
    out[2] = grey ? v[0] : v[2];
    out[3] = img->channels == 2 ? v[1] : img->channels == 4 ? v[3] : 255;
}

typedef struct draw_case {
    float x, y, zoom_x, zoom_y;
    int clip[4]; /* viewport, cut by the scissor box when one is set */
} draw_case;

/* The model: each target pixel inside the clip rectangle whose centre falls into the zoomed
 * rectangle of texel (i, GL row j) gets that texel (upright: GL row j is image row H-1-j);
 * every other pixel keeps the clear colour. Written per pixel, independently of the
 * library's footprint arithmetic. */
static adv_image model(const adv_image* img, const draw_case* d)
{
    adv_image out = { 0 };
    assert_int_equal(adv_image_init(&out, TW, TH, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    for (int y = 0; y < TH; y++)
        for (int x = 0; x < TW; x++) {
            uint8_t* p = at(&out, x, y);
            memcpy(p, clear_rgba, 4);
            bool in_clip = x >= d->clip[0] && x < d->clip[0] + d->clip[2] && y >= d->clip[1] &&
                           y < d->clip[1] + d->clip[3];
            double i = floor((x + 0.5 - d->x) / d->zoom_x);
            double j = floor((y + 0.5 - d->y) / d->zoom_y);
            if (in_clip && i >= 0 && i < img->width && j >= 0 && j < img->height)
                expected_texel(img, (uint32_t)i, img->height - 1 - (uint32_t)j, p);
        }
    return out;
}

static size_t count_not_clear(const adv_image* img)
{
    size_t n = 0;
    for (int y = 0; y < TH; y++)
        for (int x = 0; x < TW; x++)
            n += memcmp(at(img, x, y), clear_rgba, 4) != 0;
    return n;
}

/* Draw img with its origin at window position (d->x, d->y) and compare every pixel of the
 * target with the model. Returns how many pixels the image covered. */
static size_t check_draw(const char* name, const adv_image* img, const draw_case* d)
{
    begin_frame();
    adv_raster r;
    adv_raster_window_pos(&r, d->x, d->y, 0.5f);
    adv_draw_pixels_desc desc = { .zoom_x = d->zoom_x, .zoom_y = d->zoom_y };
    assert_int_equal(adv_draw_pixels(&pixels, &r, img, &desc), ADV_OK);
    adv_image got = read_target(), want = model(img, d);
    adv_test_assert_images_close(name, &got, &want, 0);
    size_t covered = count_not_clear(&want);
    adv_image_deinit(&got);
    adv_image_deinit(&want);
    adv_test_assert_no_gl_errors(adv_test_ctx(), name);
    return covered;
}

#define VIEWPORT                                                                                   \
    {                                                                                              \
        VX, VY, VW, VH                                                                             \
    }

static void test_origin_outside_each_side(void** state)
{
    (void)state;
    adv_image img = test_image(4, ADV_PIXEL_U8);
    /* Left of and below the viewport (whole and fractional), across its top right corner,
     * and beyond it drawn back with negative zoom. */
    const draw_case cases[] = {
        { VX - 5, VY - 7, 1, 1, VIEWPORT },
        { VX - 9.3f, VY + 30.6f, 1, 1, VIEWPORT },
        { VX + 20.2f, VY - 11.5f, 1, 1, VIEWPORT },
        { VX + VW - 10, VY + VH - 8, 1, 1, VIEWPORT },
        { VX + VW + 6, VY + VH + 4, -1, -1, VIEWPORT },
    };
    const size_t expect_covered[] = { 18 * 10, 14 * 17, 23 * 5, 10 * 8, 17 * 13 };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++)
        assert_int_equal(check_draw("raster_origin_outside", &img, &cases[k]), expect_covered[k]);
    /* Wholly outside: nothing drawn, nothing uploaded. */
    const draw_case away = { VX + VW + 1, VY, 1, 1, VIEWPORT };
    assert_int_equal(check_draw("raster_origin_away", &img, &away), 0);
    adv_image_deinit(&img);
}

static void test_formats(void** state)
{
    (void)state;
    const draw_case d = { VX - 4, VY - 3, 1, 1, VIEWPORT };
    const struct {
        uint32_t channels;
        adv_pixel_type type;
    } formats[] = {
        { 1, ADV_PIXEL_U8 },
        { 2, ADV_PIXEL_U8 },
        { 3, ADV_PIXEL_F32 },
        { 4, ADV_PIXEL_F32 },
    };
    for (size_t k = 0; k < sizeof formats / sizeof formats[0]; k++) {
        adv_image img = test_image(formats[k].channels, formats[k].type);
        assert_int_equal(check_draw("raster_formats", &img, &d), 19 * 14);
        adv_image_deinit(&img);
    }
}

static void test_zoom(void** state)
{
    (void)state;
    adv_image img = test_image(4, ADV_PIXEL_U8);
    const draw_case cases[] = {
        { VX - 7, VY + 3, 2, 2, VIEWPORT },    /* 46 x 34, 7 columns cut off */
        { VX + 30, VY + 10, 1, -1, VIEWPORT }, /* flipped, hanging 7 rows below the bottom */
        { VX + 10, VY + 40, -1, 1, VIEWPORT }, /* mirrored, 13 columns cut off on the left */
        { VX + 50.5f, VY + 20, 3, -2, VIEWPORT },
    };
    const size_t expect_covered[] = { 39 * 34, 23 * 10, 10 * 17, 14 * 20 };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++)
        assert_int_equal(check_draw("raster_zoom", &img, &cases[k]), expect_covered[k]);
    adv_image_deinit(&img);
}

static void test_scissor(void** state)
{
    (void)state;
    adv_image img = test_image(4, ADV_PIXEL_U8);
    begin_frame();
    glScissor(30, 25, 20, 13);
    glEnable(GL_SCISSOR_TEST);
    adv_raster r;
    adv_raster_window_pos(&r, 20, 20, 0);
    assert_int_equal(adv_draw_pixels(&pixels, &r, &img, &(adv_draw_pixels_desc){ 2, 2 }), ADV_OK);
    glDisable(GL_SCISSOR_TEST);
    adv_image got = read_target();
    const draw_case d = { 20, 20, 2, 2, { 30, 25, 20, 13 } };
    adv_image want = model(&img, &d);
    adv_test_assert_images_close("raster_scissor", &got, &want, 0);
    assert_int_equal(count_not_clear(&got), 20 * 13);
    adv_image_deinit(&got);
    adv_image_deinit(&want);
    adv_image_deinit(&img);
}

/* ---- the raster position itself ------------------------------------------------------ */

static void viewport_ortho(mat4 proj) { adv_matrix_ortho(proj, 0, VW, 0, VH, -1, 1); }

static void test_raster_pos_math(void** state)
{
    (void)state;
    mat4 mv, proj;
    glm_mat4_identity(mv);
    viewport_ortho(proj);
    const int vp[4] = VIEWPORT;
    adv_raster r;
    adv_raster_pos(&r, 10, 20, 0.5f, 1, mv, proj, vp);
    assert_true(r.valid);
    assert_float_equal(r.x, VX + 10, 1e-4);
    assert_float_equal(r.y, VY + 20, 1e-4);
    assert_float_equal(r.z, 0.25, 1e-6);           /* glOrtho maps eye z 0.5 to NDC -0.5 */
    adv_raster_pos(&r, VW, 0, 0, 1, mv, proj, vp); /* on the clip volume's edge: inside */
    assert_true(r.valid);
    adv_raster_pos(&r, VW + 0.01f, 10, 0, 1, mv, proj, vp);
    assert_false(r.valid);
    adv_raster_pos(&r, -0.01f, 10, 0, 1, mv, proj, vp);
    assert_false(r.valid);
    adv_raster_pos(&r, 10, 10, 1.5f, 1, mv, proj, vp); /* beyond the far plane */
    assert_false(r.valid);
    mat4 persp;
    adv_matrix_frustum(persp, -1, 1, -1, 1, 1, 10);
    adv_raster_pos(&r, 0, 0, 2, 1, mv, persp, vp); /* behind the eye */
    assert_false(r.valid);
    adv_raster_pos(&r, 0, 0, -2, 1, mv, persp, vp);
    assert_true(r.valid);
    assert_float_equal(r.x, VX + VW / 2, 1e-4);
    assert_float_equal(r.w, 2, 1e-6);
    /* The move trick: anywhere from a valid position; an invalid one stays invalid. */
    adv_raster_move(&r, -1000, 5000);
    assert_true(r.valid);
    assert_float_equal(r.x, VX + VW / 2 - 1000, 1e-3);
    adv_raster bad = { 0 };
    adv_raster_move(&bad, 10, 10);
    assert_false(bad.valid);
    adv_raster_window_pos(&r, -50, -60, 2);
    assert_true(r.valid);
    assert_float_equal(r.z, 1, 0);
    /* Footprints far outside are empty, whatever the magnitude. */
    adv_pixel_footprint f;
    r.x = 3e9f;
    assert_false(adv_pixel_footprint_compute(&f, &r, IW, IH, NULL, vp));
    assert_int_equal(f.window[2], 0);
    r.x = VX - 5, r.y = VY - 7;
    assert_true(adv_pixel_footprint_compute(&f, &r, IW, IH, NULL, vp));
    const int want_window[4] = { VX, VY, IW - 5, IH - 7 };
    const uint32_t want_texels[4] = { 5, 7, IW - 5, IH - 7 };
    assert_memory_equal(f.window, want_window, sizeof want_window);
    assert_memory_equal(f.texels, want_texels, sizeof want_texels);
}

static void test_pop_and_move(void** state)
{
    (void)state;
    adv_image img = test_image(4, ADV_PIXEL_U8);
    mat4 mv, proj;
    glm_mat4_identity(mv);
    viewport_ortho(proj);
    const int vp[4] = VIEWPORT;
    /* GL 1.x: the origin left of and below the viewport makes the position invalid. */
    begin_frame();
    adv_raster r;
    adv_raster_pos(&r, -5, -7, 0, 1, mv, proj, vp);
    assert_false(r.valid);
    assert_int_equal(adv_draw_pixels(&pixels, &r, &img, NULL), ADV_OK);
    adv_image got = read_target();
    assert_int_equal(count_not_clear(&got), 0);
    adv_image_deinit(&got);
    /* The course's fix: a valid position inside, moved out by glBitmap's offset. */
    begin_frame();
    adv_raster_pos(&r, 10, 10, 0, 1, mv, proj, vp);
    adv_raster_move(&r, -15, -17);
    assert_int_equal(adv_draw_pixels(&pixels, &r, &img, NULL), ADV_OK);
    got = read_target();
    const draw_case d = { VX - 5, VY - 7, 1, 1, VIEWPORT };
    adv_image want = model(&img, &d);
    adv_test_assert_images_close("raster_pop_and_move", &got, &want, 0);
    assert_int_equal(count_not_clear(&got), 18 * 10);
    adv_image_deinit(&got);
    adv_image_deinit(&want);
    adv_image_deinit(&img);
}

/* ---- depth --------------------------------------------------------------------------- */

/* Draw img at depth z, return the pixels that differ from the clear colour afterwards. */
static size_t draw_at_depth(const adv_image* img, float z)
{
    adv_raster r;
    adv_raster_window_pos(&r, VX + 2, VY + 2, z);
    assert_int_equal(adv_draw_pixels(&pixels, &r, img, NULL), ADV_OK);
    adv_image got = read_target();
    size_t n = count_not_clear(&got);
    adv_image_deinit(&got);
    return n;
}

static void test_depth(void** state)
{
    (void)state;
    adv_image img = test_image(4, ADV_PIXEL_U8);
    begin_frame();
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    assert_int_equal(draw_at_depth(&img, 0.7f), 0);       /* behind the cleared 0.5 */
    assert_int_equal(draw_at_depth(&img, 0.3f), IW * IH); /* in front: drawn, depth 0.3 */
    glClearColor(clear_rgba[0] / 255.0f, clear_rgba[1] / 255.0f, clear_rgba[2] / 255.0f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    assert_int_equal(draw_at_depth(&img, 0.4f), 0); /* behind the 0.3 just written */
    glDepthMask(GL_FALSE);
    assert_int_equal(draw_at_depth(&img, 0.2f), IW * IH); /* passes, writes no depth */
    glClear(GL_COLOR_BUFFER_BIT);
    assert_int_equal(draw_at_depth(&img, 0.25f), IW * IH); /* so 0.25 passes too */
    glDepthMask(GL_TRUE);
    glDisable(GL_DEPTH_TEST);
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "raster_depth");
}

/* ---- state and limits ---------------------------------------------------------------- */

static void test_state_restored(void** state)
{
    (void)state;
    adv_image img = test_image(3, ADV_PIXEL_U8);
    /* Caller state that would spoil a naive upload or draw. */
    begin_frame();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 3);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT_AND_BACK);
    adv_raster r;
    adv_raster_window_pos(&r, VX - 3, VY + 40, 0);
    assert_int_equal(adv_draw_pixels(&pixels, &r, &img, NULL), ADV_OK);
    GLint v[4], align, row, skip_pixels, skip_rows, mode[2];
    glGetIntegerv(GL_VIEWPORT, v);
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &align);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &row);
    glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &skip_pixels);
    glGetIntegerv(GL_UNPACK_SKIP_ROWS, &skip_rows);
    glGetIntegerv(GL_POLYGON_MODE, mode);
    assert_int_equal(v[0], VX);
    assert_int_equal(v[2], VW);
    assert_int_equal(align, 8);
    assert_int_equal(row, 3);
    assert_int_equal(skip_pixels, 2);
    assert_int_equal(skip_rows, 1);
    assert_int_equal(mode[0], GL_LINE);
    assert_true(glIsEnabled(GL_CULL_FACE));
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    /* ... and the picture was still right. */
    adv_image got = read_target();
    const draw_case d = { VX - 3, VY + 40, 1, 1, VIEWPORT };
    adv_image want = model(&img, &d);
    adv_test_assert_images_close("raster_state", &got, &want, 0);
    adv_image_deinit(&got);
    adv_image_deinit(&want);
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "raster_state");
}

static void test_limits(void** state)
{
    (void)state;
    GLint max = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
    adv_image wide = { 0 };
    assert_int_equal(adv_image_init(&wide, 2 * (uint32_t)max, 1, 1, ADV_PIXEL_U8, NULL), ADV_OK);
    begin_frame();
    adv_raster r;
    adv_raster_window_pos(&r, VX, VY, 0);
    adv_test_log_clear();
    /* All of it in 32 pixels: their centres span 31/32 of it, more than a texture holds. */
    float zoom = 32.0f / (float)wide.width;
    adv_result res = adv_draw_pixels(&pixels, &r, &wide, &(adv_draw_pixels_desc){ zoom, 1 });
    assert_int_equal(res, ADV_ERR_LIMIT);
    assert_true(adv_test_log_contains("GL_MAX_TEXTURE_SIZE"));
    adv_image_deinit(&wide);
    /* A guard band wider than the largest viewport is refused, nothing changed. */
    adv_wide_guard g;
    mat4 proj, guarded;
    viewport_ortho(proj);
    adv_test_log_clear();
    assert_int_equal(adv_wide_guard_begin(&g, 1e6f, proj, guarded), ADV_ERR_LIMIT);
    assert_true(adv_test_log_contains("GL_MAX_VIEWPORT_DIMS"));
    GLint v[4];
    glGetIntegerv(GL_VIEWPORT, v);
    assert_int_equal(v[2], VW);
    assert_memory_equal(proj, guarded, sizeof proj);
    adv_test_log_clear();
}

/* ---- wide points and lines ----------------------------------------------------------- */

/* A window-space rectangle [x0, x1) x [y0, y1) of pixels a primitive covers. */
typedef struct box {
    int x0, y0, x1, y1;
} box;

enum { MAX_PRIMS = 32 };

typedef struct prims {
    float pos[MAX_PRIMS * 2 * 3]; /* viewport-relative pixel coordinates, z 0 */
    size_t vertices;
    box boxes[MAX_PRIMS];
    size_t box_count;
} prims;

static void add_vertex(prims* p, float x, float y)
{
    ADV_ASSERT(p->vertices < MAX_PRIMS * 2);
    p->pos[3 * p->vertices] = x - VX;
    p->pos[3 * p->vertices + 1] = y - VY;
    p->pos[3 * p->vertices + 2] = 0;
    p->vertices++;
}

/* A POINT-pixel point centred on pixel (cx, cy): its square covers cx +- 4, cy +- 4. */
static void add_point(prims* p, int cx, int cy)
{
    add_vertex(p, cx + 0.5f, cy + 0.5f);
    p->boxes[p->box_count++] =
        (box){ cx - POINT / 2, cy - POINT / 2, cx + POINT / 2 + 1, cy + POINT / 2 + 1 };
}

/* Points whose centres lie d = 1..4 pixels outside each of the four edges. */
static prims edge_points(void)
{
    prims p = { 0 };
    for (int d = 1; d <= 4; d++) {
        int along = 8 + 14 * (d - 1);
        add_point(&p, VX - d, VY + along);              /* left */
        add_point(&p, VX + VW - 1 + d, VY + along);     /* right */
        add_point(&p, VX + along, VY - d);              /* bottom */
        add_point(&p, VX + along + 6, VY + VH - 1 + d); /* top */
    }
    return p;
}

/* Lines of width LINE, one along each edge, centred on the pixel column or row d pixels
 * outside it (left 1, right 2, bottom 3, top 4), running past both ends of the viewport (so
 * their end caps never show): a vertical line covers the LINE columns around its centre
 * column, a horizontal one the LINE rows around its centre row. */
static prims edge_lines(void)
{
    prims p = { 0 };
    const int h = LINE / 2, far = 20;
    const int left = VX - 1, right = VX + VW - 1 + 2, bottom = VY - 3, top = VY + VH - 1 + 4;
    const int columns[2] = { left, right }, rows[2] = { bottom, top };
    for (int s = 0; s < 2; s++) {
        add_vertex(&p, columns[s] + 0.5f, VY - far);
        add_vertex(&p, columns[s] + 0.5f, VY + VH + far);
        p.boxes[p.box_count++] =
            (box){ columns[s] - h, VY - far, columns[s] + h + 1, VY + VH + far };
        add_vertex(&p, VX - far, rows[s] + 0.5f);
        add_vertex(&p, VX + VW + far, rows[s] + 0.5f);
        p.boxes[p.box_count++] = (box){ VX - far, rows[s] - h, VX + VW + far, rows[s] + h + 1 };
    }
    return p;
}

static bool in_box(const box* b, int x, int y)
{
    return x >= b->x0 && x < b->x1 && y >= b->y0 && y < b->y1;
}

/* The pixels the primitives should light: inside the viewport and inside some box. */
static size_t expected_lit(const prims* p, bool lit[TH][TW])
{
    size_t n = 0;
    for (int y = 0; y < TH; y++)
        for (int x = 0; x < TW; x++) {
            bool inside = x >= VX && x < VX + VW && y >= VY && y < VY + VH, any = false;
            for (size_t k = 0; k < p->box_count && inside; k++)
                any = any || in_box(&p->boxes[k], x, y);
            lit[y][x] = inside && any;
            n += lit[y][x];
        }
    return n;
}

/* Draw the primitives white with the classic pipeline, with or without the guard band;
 * return the target read back. */
static adv_image draw_prims(const prims* p, adv_primitive prim, bool guard)
{
    adv_classic classic;
    adv_classic_init(&classic);
    adv_classic_state st;
    adv_classic_state_default(&st);
    viewport_ortho(st.projection);
    adv_gl_mesh mesh;
    assert_int_equal(adv_gl_mesh_init(&mesh, &(adv_gl_mesh_desc){ .positions = p->pos,
                                                                  .vertex_count = p->vertices,
                                                                  .primitive = prim }),
                     ADV_OK);
    begin_frame();
    glPointSize((float)POINT);
    glLineWidth((float)LINE);
    adv_wide_guard g;
    if (guard)
        assert_int_equal(adv_wide_guard_begin(&g, (float)(prim == ADV_PRIM_POINTS ? POINT : LINE),
                                              st.projection, st.projection),
                         ADV_OK);
    assert_int_equal(adv_classic_draw(&classic, &st, &mesh), ADV_OK);
    if (guard)
        adv_wide_guard_end(&g);
    glPointSize(1);
    glLineWidth(1);
    adv_gl_mesh_deinit(&mesh);
    adv_classic_deinit(&classic);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "raster_wide");
    return read_target();
}

static void check_prims(const char* name, const prims* p, adv_primitive prim, size_t want_count)
{
    static bool lit[TH][TW];
    assert_int_equal(expected_lit(p, lit), want_count);
    /* Without the guard: clipped by their centres, every one of them vanishes. */
    adv_image naive = draw_prims(p, prim, false);
    assert_int_equal(count_not_clear(&naive), 0);
    adv_image_deinit(&naive);
    /* With it: exactly the covered pixels inside the viewport, white, and nothing else. */
    adv_image got = draw_prims(p, prim, true);
    size_t wrong = 0, white = 0;
    for (int y = 0; y < TH; y++)
        for (int x = 0; x < TW; x++) {
            const uint8_t* px = at(&got, x, y);
            bool is_white = px[0] == 255 && px[1] == 255 && px[2] == 255;
            bool is_clear = memcmp(px, clear_rgba, 4) == 0;
            white += is_white;
            wrong += lit[y][x] ? !is_white : !is_clear;
        }
    if (wrong)
        adv_test_save_failure(name, &got, NULL, 0);
    adv_image_deinit(&got);
    assert_int_equal(wrong, 0);
    assert_int_equal(white, want_count);
}

static void test_wide_points(void** state)
{
    (void)state;
    prims p = edge_points();
    /* Each edge: 9 rows (or columns) of 4 + 3 + 2 + 1 pixels; corners never overlap. */
    check_prims("raster_wide_points", &p, ADV_PRIM_POINTS, 4 * POINT * (4 + 3 + 2 + 1));
}

static void test_wide_lines(void** state)
{
    (void)state;
    prims p = edge_lines();
    /* Visible: 3 columns on the left, 2 on the right, each VH tall; 1 row at the bottom, 0 at
     * the top, VW wide; the bottom row meets the 3 + 2 columns in 5 pixels. */
    check_prims("raster_wide_lines", &p, ADV_PRIM_LINES, (3 + 2) * VH + 1 * VW - 5);
}

static void test_guard_state(void** state)
{
    (void)state;
    begin_frame();
    glScissor(20, 0, 30, 200);
    glEnable(GL_SCISSOR_TEST);
    mat4 proj, guarded;
    viewport_ortho(proj);
    adv_wide_guard g;
    assert_int_equal(adv_wide_guard_begin(&g, 9, proj, guarded), ADV_OK);
    assert_int_equal(g.margin, 8);
    GLint v[4], s[4];
    glGetIntegerv(GL_VIEWPORT, v);
    glGetIntegerv(GL_SCISSOR_BOX, s);
    const GLint want_v[4] = { VX - 8, VY - 8, VW + 16, VH + 16 };
    const GLint want_s[4] = { 20, VY, 30, VH }; /* viewport and caller's scissor */
    assert_memory_equal(v, want_v, sizeof v);
    assert_memory_equal(s, want_s, sizeof s);
    /* Every point keeps its pixel: the corners of the old viewport map to the same window
     * positions through the new one. */
    vec4 corner = { VW, VH, 0, 1 }, c;
    glm_mat4_mulv(guarded, corner, c);
    assert_float_equal(v[0] + (c[0] / c[3] + 1) * 0.5 * v[2], VX + VW, 1e-3);
    assert_float_equal(v[1] + (c[1] / c[3] + 1) * 0.5 * v[3], VY + VH, 1e-3);
    adv_wide_guard_end(&g);
    glGetIntegerv(GL_VIEWPORT, v);
    glGetIntegerv(GL_SCISSOR_BOX, s);
    const GLint old_v[4] = VIEWPORT, old_s[4] = { 20, 0, 30, 200 };
    assert_memory_equal(v, old_v, sizeof v);
    assert_memory_equal(s, old_s, sizeof s);
    assert_true(glIsEnabled(GL_SCISSOR_TEST));
    glDisable(GL_SCISSOR_TEST);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_origin_outside_each_side),
        cmocka_unit_test(test_formats),
        cmocka_unit_test(test_zoom),
        cmocka_unit_test(test_scissor),
        cmocka_unit_test(test_raster_pos_math),
        cmocka_unit_test(test_pop_and_move),
        cmocka_unit_test(test_depth),
        cmocka_unit_test(test_state_restored),
        cmocka_unit_test(test_limits),
        cmocka_unit_test(test_wide_points),
        cmocka_unit_test(test_wide_lines),
        cmocka_unit_test(test_guard_state),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
