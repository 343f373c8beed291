/* texmovie: texture subloading (course 5.5). The frames of a short animation -- a clock hand
 * going round, a ball bouncing, the frame number -- are laid out side by side in ONE image in
 * memory (right: the whole sheet, the frame being shown outlined). Each frame, the current
 * frame is cut out of the sheet with glTexSubImage2D, GL_UNPACK_ROW_LENGTH = the sheet's width
 * and GL_UNPACK_SKIP_PIXELS / SKIP_ROWS = the frame's corner, into the same single texture,
 * which is drawn large on the left. No texture is created or re-created while it plays. */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/plot.h>
#include <advgl/text.h>
#include <advgl/texture.h>
#include <advgl/texture_subload.h>

#include <math.h>
#include <stdio.h>

enum { P_FRAMES, P_FPS, P_COUNT };
enum { FRAME = 128, SHEET_COLUMNS = 8 };

static const adv_param params[P_COUNT] = {
    [P_FRAMES] = { "frames", "animation frames in the sheet", ADV_PARAM_INT, 16, 4, 32, 1, NULL },
    [P_FPS] = { "fps", "frames shown per second", ADV_PARAM_FLOAT, 8, 1, 60, 1, NULL },
};

static struct state {
    adv_classic classic;
    adv_text text;
    adv_image sheet;       /* all frames, in memory */
    adv_texture sheet_tex; /* the sheet, only to show what memory holds */
    adv_texture movie;     /* the one FRAME x FRAME texture the frames are subloaded into */
    adv_gl_mesh quad, outline;
    int frames, shown;
    adv_subload_stats stats;
} s;

/* Frame k of n: a tinted background, a clock face with its hand at k / n of a turn, a ball
 * bouncing once per loop, and the number. */
static void draw_frame(adv_image* sheet, int k, int n)
{
    int x0 = (k % SHEET_COLUMNS) * FRAME, y0 = (k / SHEET_COLUMNS) * FRAME;
    float hue = (float)k / (float)n;
    adv_plot_color bg = { (uint8_t)(150 + 90 * sinf(6.2832f * hue)),
                          (uint8_t)(150 + 90 * sinf(6.2832f * (hue + 0.33f))),
                          (uint8_t)(150 + 90 * sinf(6.2832f * (hue + 0.67f))), 255 };
    adv_plot_fill_rect(sheet, (adv_plot_rect){ x0, y0, FRAME, FRAME }, bg);
    adv_plot_fill_rect(sheet, (adv_plot_rect){ x0, y0, FRAME, 2 },
                       (adv_plot_color){ 0, 0, 0, 255 });
    adv_plot_fill_rect(sheet, (adv_plot_rect){ x0, y0, 2, FRAME },
                       (adv_plot_color){ 0, 0, 0, 255 });
    const adv_plot_color ink = { 20, 20, 30, 255 };
    double cx = x0 + 64, cy = y0 + 58, a = 6.2832 * k / n;
    double ring_x[65], ring_y[65];
    for (int i = 0; i <= 64; i++)
        ring_x[i] = cx + 40 * cos(6.2832 * i / 64), ring_y[i] = cy + 40 * sin(6.2832 * i / 64);
    adv_plot_polyline(sheet, ring_x, ring_y, 65, 3, ink, NULL);
    adv_plot_line(sheet, cx, cy, cx + 34 * sin(a), cy - 34 * cos(a), 5,
                  (adv_plot_color){ 200, 30, 30, 255 }, NULL);
    double bounce = fabs(sin(3.1416 * k / n));
    adv_plot_fill_rect(sheet, (adv_plot_rect){ x0 + 8, y0 + 112 - (int)(90 * bounce), 12, 12 },
                       (adv_plot_color){ 30, 60, 200, 255 });
    char label[16];
    snprintf(label, sizeof label, "%02d", k);
    adv_plot_text(sheet, x0 + 88, y0 + 100, label, 2, ink);
}

static adv_result make_sheet(int n)
{
    adv_image_deinit(&s.sheet);
    adv_texture_deinit(&s.sheet_tex);
    s.frames = n;
    int rows = (n + SHEET_COLUMNS - 1) / SHEET_COLUMNS;
    adv_result r = adv_image_init(&s.sheet, SHEET_COLUMNS * FRAME, (uint32_t)rows * FRAME, 3,
                                  ADV_PIXEL_U8, NULL);
    if (r != ADV_OK)
        return r;
    adv_plot_fill_rect(&s.sheet, (adv_plot_rect){ 0, 0, (int)s.sheet.width, (int)s.sheet.height },
                       (adv_plot_color){ 40, 40, 44, 255 });
    for (int k = 0; k < n; k++)
        draw_frame(&s.sheet, k, n);
    s.shown = -1;
    return adv_texture_init(
        &s.sheet_tex, &s.sheet,
        &(adv_texture_desc){ .wrap = GL_CLAMP_TO_EDGE, .label = "texmovie sheet" });
}

static adv_result make_meshes(void)
{
    static const float pos[] = { -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0 };
    static const float uv[] = { 0, 1, 1, 1, 1, 0, 0, 0 }; /* v = 0 (the first row) at the top */
    static const uint32_t idx[] = { 0, 1, 2, 0, 2, 3 };
    static const uint32_t loop[] = { 0, 1, 2, 3, 0 };
    adv_result r = adv_gl_mesh_init(&s.quad, &(adv_gl_mesh_desc){ .positions = pos,
                                                                  .texcoords = uv,
                                                                  .vertex_count = 4,
                                                                  .indices = idx,
                                                                  .index_count = 6,
                                                                  .label = "texmovie quad" });
    if (r == ADV_OK)
        r = adv_gl_mesh_init(&s.outline, &(adv_gl_mesh_desc){ .positions = pos,
                                                              .vertex_count = 4,
                                                              .indices = loop,
                                                              .index_count = 5,
                                                              .primitive = ADV_PRIM_LINE_STRIP,
                                                              .label = "texmovie outline" });
    return r;
}

static adv_result init(adv_demo_ctx* ctx)
{
    adv_classic_init(&s.classic);
    adv_image blank;
    adv_result r = adv_text_init(&s.text);
    if (r == ADV_OK)
        r = adv_image_init(&blank, FRAME, FRAME, 3, ADV_PIXEL_U8, NULL);
    if (r == ADV_OK)
        r = adv_texture_init(
            &s.movie, &blank,
            &(adv_texture_desc){ .wrap = GL_CLAMP_TO_EDGE, .label = "texmovie frame" });
    adv_image_deinit(&blank);
    if (r == ADV_OK)
        r = make_meshes();
    return r == ADV_OK ? make_sheet(adv_demo_param_int(ctx, P_FRAMES)) : r;
}

/* Subload frame k out of the sheet into the one texture (only when it changes). */
static void show_frame(int k)
{
    if (k == s.shown)
        return;
    adv_texture_subload(&s.movie, 0, 0, &s.sheet, (uint32_t)(k % SHEET_COLUMNS) * FRAME,
                        (uint32_t)(k / SHEET_COLUMNS) * FRAME, FRAME, FRAME, &s.stats);
    s.shown = k;
}

static void draw_textured(GLuint tex, float sx, float sy, float ox, float oy)
{
    adv_classic_state st;
    adv_classic_state_default(&st);
    st.texture_target = ADV_TEXTURE_2D;
    st.texture = tex;
    st.texenv = ADV_TEXENV_REPLACE;
    st.texture_base = ADV_TEXTURE_BASE_RGB;
    glm_scale_make(st.modelview, (vec3){ sx, sy, 1 });
    glm_translate_make(st.projection, (vec3){ ox, oy, 0 });
    adv_classic_draw(&s.classic, &st, &s.quad);
}

/* The sheet, letterboxed in its panel, with frame k outlined. */
static void draw_sheet(float aspect, int k)
{
    float sheet_aspect = (float)s.sheet.width / (float)s.sheet.height;
    float sx = sheet_aspect / aspect < 1 ? sheet_aspect / aspect * 0.95f : 0.95f;
    float sy = sx * aspect / sheet_aspect;
    draw_textured(s.sheet_tex.id, sx, sy, 0, 0);
    int cols = SHEET_COLUMNS, rows = (int)s.sheet.height / FRAME;
    float cw = 2 * sx / (float)cols, ch = 2 * sy / (float)rows;
    adv_classic_state st;
    adv_classic_state_default(&st);
    st.color[0] = 1, st.color[1] = 0.9f, st.color[2] = 0.1f;
    /* Three nested 1-pixel loops: a bold outline without wide lines (core GL has none). */
    for (int i = 0; i < 3; i++) {
        float grow = 1.0f + 0.03f * (float)i;
        glm_translate_make(st.modelview, (vec3){ -sx + cw * ((float)(k % cols) + 0.5f),
                                                 sy - ch * ((float)(k / cols) + 0.5f), 0 });
        glm_scale(st.modelview, (vec3){ cw / 2 * grow, ch / 2 * grow, 1 });
        adv_classic_draw(&s.classic, &st, &s.outline);
    }
}

static void frame(adv_demo_ctx* ctx)
{
    int frames = adv_demo_param_int(ctx, P_FRAMES);
    if (frames != s.frames && make_sheet(frames) != ADV_OK)
        return;
    int k = (int)fmod(floor(ctx->time * adv_demo_param_float(ctx, P_FPS)), (double)s.frames);
    show_frame(k < 0 ? k + s.frames : k);
    glClearColor(0.1f, 0.1f, 0.11f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    bool wide = ctx->width >= 2 * ctx->height; /* else the movie above the sheet */
    float a = adv_demo_panel(ctx, 0, 0, wide ? 2 : 1, wide ? 1 : 2, 8).aspect;
    draw_textured(s.movie.id, a > 1 ? 0.9f / a : 0.9f, a > 1 ? 0.9f : 0.9f * a, 0, 0);
    char line[160];
    snprintf(line, sizeof line, "one %dx%d texture: frame %d of %d", FRAME, FRAME, s.shown,
             s.frames);
    adv_text_draw(&s.text, 4, 4, line, &(adv_text_style){ .scale = 1 });
    a = adv_demo_panel(ctx, wide ? 1 : 0, wide ? 0 : 1, wide ? 2 : 1, wide ? 1 : 2, 8).aspect;
    draw_sheet(a, s.shown);
    snprintf(line, sizeof line,
             "the sheet in memory, %ux%u: glTexSubImage2D with\n"
             "ROW_LENGTH %u, SKIP_PIXELS %d, SKIP_ROWS %d",
             s.sheet.width, s.sheet.height, s.sheet.width, (s.shown % SHEET_COLUMNS) * FRAME,
             (s.shown / SHEET_COLUMNS) * FRAME);
    adv_text_draw(&s.text, 4, 4, line, &(adv_text_style){ .scale = 1 });
    adv_demo_panels_end(ctx);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_texture_deinit(&s.movie);
    adv_texture_deinit(&s.sheet_tex);
    adv_image_deinit(&s.sheet);
    adv_gl_mesh_deinit(&s.quad);
    adv_gl_mesh_deinit(&s.outline);
    adv_text_deinit(&s.text);
    adv_classic_deinit(&s.classic);
}

const adv_demo adv_demo_texmovie = {
    .name = "texmovie",
    .section = "5.5.1",
    .title = "Texture Subloading",
    .summary = "Frames of an animation laid out in one image in memory (below, current frame "
               "outlined), each subloaded with row length and skips into one texture (above).",
    .params = params,
    .param_count = P_COUNT,
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
