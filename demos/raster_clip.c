/* raster_clip: two panels, GL 1.x's behaviour on the left, the course's fixes on the right
 * (advgl/raster_pos.h). A labelled picture sits with its lower-left corner `offset` pixels
 * from the panel's corner (outside it for negative offsets) and drifts across the edge with
 * time in a window; a column of wide points straddles the right edge, their centres from 7
 * pixels inside to 7 outside, and four wide horizontal lines run just above the top edge.
 *   left:  glRasterPos at the corner: outside the panel the position is invalid and the
 *          picture vanishes whole; points and lines are clipped by their centres, so every
 *          one whose centre is outside is gone and the rest end in a hard cut.
 *   right: a valid position at the panel's centre moved to the corner (glBitmap's offset),
 *          so the picture is drawn clipped; a viewport enlarged by n - 1 pixels and scissored
 *          back (adv_wide_guard) lets the points shrink smoothly into the edge and the lines
 *          show the rows that reach inside. */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/matrix_stack.h>
#include <advgl/pattern.h>
#include <advgl/plot.h>
#include <advgl/raster_pos.h>

#include <math.h>

enum { P_OFFSET, P_POINT, P_LINE, P_GUARD, P_COUNT };

static const adv_param params[P_COUNT] = {
    [P_OFFSET] = { "offset", "picture origin from the panel corner, pixels (negative: outside)",
                   ADV_PARAM_FLOAT, -48, -200, 200, 8, NULL },
    [P_POINT] = { "point_size", "size of the points on the right edge, pixels", ADV_PARAM_INT, 15,
                  1, 63, 1, NULL },
    [P_LINE] = { "line_width", "width of the lines above the top edge, pixels", ADV_PARAM_INT, 15,
                 1, 31, 1, NULL },
    [P_GUARD] = { "fix", "right panel: moved raster position and guard band", ADV_PARAM_BOOL, 1, 0,
                  1, 1, NULL },
};

enum {
    POINTS = 15,
    LINES = 4,
    PIC_W = 176,
    PIC_H = 112,
    LABEL_W = 170,
    LABEL_H = 40,
    PANEL_BORDER = 24
};
static const float backdrop[4] = { 0.82f, 0.84f, 0.86f, 1 };
static const float panel_colour[4] = { 0.1f, 0.12f, 0.18f, 1 };
static const float point_colour[4] = { 1.0f, 0.8f, 0.2f, 1 };
static const float line_colour[4] = { 0.3f, 0.85f, 1.0f, 1 };

static struct state {
    adv_classic classic;
    adv_classic_state st;
    adv_pixels pixels;
    adv_image picture, labels[2];
    float max_point, max_line; /* the driver's limits */
} s;

static adv_result make_picture(void)
{
    const float a[4] = { 0.85f, 0.25f, 0.2f, 1 }, b[4] = { 0.95f, 0.9f, 0.8f, 1 };
    adv_result r = adv_pattern_checker(&s.picture, PIC_W, PIC_H, 16, a, b);
    if (r != ADV_OK)
        return r;
    const adv_plot_color ink = { 20, 30, 60, 255 }, paper = { 255, 255, 255, 230 };
    adv_plot_fill_rect(&s.picture, (adv_plot_rect){ 8, 30, PIC_W - 16, 52 }, paper);
    adv_plot_text(&s.picture, 16, 36, "glDrawPixels", 2, ink);
    adv_plot_text(&s.picture, 16, 62, "its origin: lower left corner", 1, ink);
    return ADV_OK;
}

static adv_result make_label(adv_image* img, const char* line1, const char* line2)
{
    adv_result r = adv_image_init(img, LABEL_W, LABEL_H, 4, ADV_PIXEL_U8, NULL);
    if (r != ADV_OK)
        return r;
    adv_plot_fill_rect(img, (adv_plot_rect){ 0, 0, LABEL_W, LABEL_H },
                       (adv_plot_color){ 0, 0, 0, 255 });
    adv_plot_text(img, 6, 4, line1, 2, (adv_plot_color){ 255, 255, 255, 255 });
    adv_plot_text(img, 6, 22, line2, 1, (adv_plot_color){ 190, 200, 210, 255 });
    return ADV_OK;
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_image_deinit(&s.labels[0]);
    adv_image_deinit(&s.labels[1]);
    adv_image_deinit(&s.picture);
    adv_pixels_deinit(&s.pixels);
    adv_classic_deinit(&s.classic);
}

static adv_result init(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_classic_init(&s.classic);
    adv_classic_state_default(&s.st);
    adv_gl_limits lim;
    adv_gl_limits_query(&lim);
    s.max_point = lim.point_size[1], s.max_line = lim.line_width[1];
    adv_result r = adv_pixels_init(&s.pixels);
    if (r == ADV_OK)
        r = make_picture();
    if (r == ADV_OK)
        r = make_label(&s.labels[0], "GL 1.x", "glRasterPos, no guard band");
    if (r == ADV_OK)
        r = make_label(&s.labels[1], "fixed", "moved raster pos, guard n-1");
    if (r != ADV_OK)
        cleanup(ctx);
    return r;
}

/* The picture at `offset` from the panel's corner. Naive: glRasterPos there (invalid as soon
 * as it is outside). Fixed: a valid position at the centre, moved there. */
static void draw_picture(const int vp[4], float offset, bool fixed)
{
    mat4 mv, proj;
    glm_mat4_identity(mv);
    adv_matrix_ortho(proj, 0, vp[2], 0, vp[3], -1, 1);
    adv_raster r;
    if (fixed) {
        float cx = 0.5f * (float)vp[2], cy = 0.5f * (float)vp[3];
        adv_raster_pos(&r, cx, cy, 0, 1, mv, proj, vp);
        adv_raster_move(&r, offset - cx, offset - cy);
    } else {
        adv_raster_pos(&r, offset, offset, 0, 1, mv, proj, vp);
    }
    adv_draw_pixels(&s.pixels, &r, &s.picture, NULL);
}

/* Points up the right edge with centres from 7 pixels inside to 7 outside; lines above the
 * top edge, 1 to 4 pixels outside, side by side. Panel pixel coordinates. */
static void build_primitives(const int vp[4], float* points, float* lines)
{
    float w = (float)vp[2], h = (float)vp[3];
    for (int k = 0; k < POINTS; k++) {
        points[3 * k] = w - 0.5f + (float)(k - POINTS / 2);
        points[3 * k + 1] = h * 0.35f + (float)k * h * 0.04f;
        points[3 * k + 2] = 0;
    }
    for (int k = 0; k < LINES; k++) {
        float x0 = w * (0.08f + 0.23f * (float)k), y = h - 0.5f + (float)(k + 1);
        const float seg[6] = { x0, y, 0, x0 + w * 0.19f, y, 0 };
        for (int c = 0; c < 6; c++)
            lines[6 * k + c] = seg[c];
    }
}

static void draw_mesh(const float* pos, size_t count, adv_primitive prim, const float colour[4])
{
    adv_gl_mesh m;
    if (adv_gl_mesh_init(&m, &(adv_gl_mesh_desc){ .positions = pos,
                                                  .vertex_count = count,
                                                  .primitive = prim }) != ADV_OK)
        return;
    for (int c = 0; c < 4; c++)
        s.st.color[c] = colour[c];
    adv_classic_draw(&s.classic, &s.st, &m);
    adv_gl_mesh_deinit(&m);
}

static void draw_primitives(const adv_demo_ctx* ctx, const int vp[4], bool fixed)
{
    float size = fminf((float)adv_demo_param_int(ctx, P_POINT), s.max_point);
    float width = fminf((float)adv_demo_param_int(ctx, P_LINE), s.max_line);
    float points[3 * POINTS], lines[6 * LINES];
    build_primitives(vp, points, lines);
    adv_matrix_ortho(s.st.projection, 0, vp[2], 0, vp[3], -1, 1);
    adv_wide_guard g;
    bool guarded = fixed && adv_wide_guard_begin(&g, fmaxf(size, width), s.st.projection,
                                                 s.st.projection) == ADV_OK;
    glPointSize(size);
    glLineWidth(width);
    draw_mesh(points, POINTS, ADV_PRIM_POINTS, point_colour);
    draw_mesh(lines, 2 * LINES, ADV_PRIM_LINES, line_colour);
    glPointSize(1);
    glLineWidth(1);
    if (guarded)
        adv_wide_guard_end(&g);
}

static void draw_panel(const adv_demo_ctx* ctx, int col)
{
    /* The panel inset by a border of backdrop, so that its edges show all round. */
    adv_panel p = adv_demo_panel(ctx, col, 0, 2, 1, 0);
    p.x += PANEL_BORDER, p.y += PANEL_BORDER;
    p.width = p.width > 4 * PANEL_BORDER ? p.width - 2 * PANEL_BORDER : p.width;
    p.height = p.height > 4 * PANEL_BORDER ? p.height - 2 * PANEL_BORDER : p.height;
    adv_demo_panel_set(&p);
    const int vp[4] = { p.x, p.y, p.width, p.height };
    glClearColor(panel_colour[0], panel_colour[1], panel_colour[2], panel_colour[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    bool fixed = col == 1 && adv_demo_param_bool(ctx, P_GUARD);
    /* In a window the picture drifts across the corner; headless frame 0 is at `offset`. */
    float offset = adv_demo_param_float(ctx, P_OFFSET) + 60.0f * sinf(0.5f * (float)ctx->time);
    draw_picture(vp, offset, fixed);
    draw_primitives(ctx, vp, fixed);
    adv_raster label;
    adv_raster_window_pos(&label, (float)vp[0] + 12.0f, (float)vp[1] + 0.62f * (float)vp[3], 0);
    adv_draw_pixels(&s.pixels, &label, &s.labels[fixed], NULL);
}

static void frame(adv_demo_ctx* ctx)
{
    glClearColor(backdrop[0], backdrop[1], backdrop[2], backdrop[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    for (int col = 0; col < 2; col++)
        draw_panel(ctx, col);
    adv_demo_panels_end(ctx);
}

const adv_demo adv_demo_raster_clip = {
    .name = "raster_clip",
    .section = "4.5",
    .title = "Moving the Current Raster Position; Preventing Clipping of Wide Lines and Points",
    .summary = "Left, GL 1.x: a picture whose origin is outside vanishes, wide points and "
               "lines whose centres are outside are gone. Right: the raster position moved "
               "out with glBitmap's offset draws it clipped; a guard band (viewport + n-1, "
               "scissored) keeps the points and lines.",
    .params = params,
    .param_count = P_COUNT,
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
