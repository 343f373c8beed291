/* texture_roam: roaming over an image many times larger than the largest texture (course
 * 5.5, Figure 29). The 32768 x 32768 map (generated once into the cache, read in 256 x 256
 * tiles, never whole) is seen through one 1024 x 1024 texture used toroidally with
 * GL_REPEAT. Left: the view as it travels along a loop across the map, drawn with a texture
 * matrix translate of origin / size. Right: the texture itself, where the image sits wrapped
 * around; the red lines are the window's origin (the seam), and the strips the last moves
 * subloaded -- new columns orange, new rows cyan, fading -- are the only texels ever sent. */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/roamgen.h>
#include <advgl/texture_roam_gl.h>
#include <advgl/text.h>
#include <advgl/tiled_image.h>

#include <math.h>
#include <stdio.h>

enum { P_SPEED, P_WINDOW, P_ZOOM, P_COUNT };
enum { HISTORY = 48, MAX_QUADS = HISTORY * ADV_ROAM_MAX_PIECES_PER_UPDATE + 2 };

static const char* const window_sizes[] = { "256", "512", "1024", "2048", NULL };

static const adv_param params[P_COUNT] = {
    [P_SPEED] = { "speed", "texels per second along the path", ADV_PARAM_FLOAT, 900, 0, 4000, 100,
                  NULL },
    [P_WINDOW] = { "window", "texture (window) size in texels", ADV_PARAM_CHOICE, 2, 0, 0, 0,
                   window_sizes },
    [P_ZOOM] = { "zoom", "image texels per screen pixel in the view", ADV_PARAM_FLOAT, 1, 0.5f, 2,
                 0.25f, NULL },
};

/* A recent update, for the highlight. */
typedef struct recent {
    adv_roam_update update;
    double time;
} recent;

static struct state {
    adv_classic classic;
    adv_text text;
    adv_tiled_image* map;
    adv_roaming_texture roam;
    int window_choice;
    recent history[HISTORY];
    int history_next;
} s;

#define FADE_SECONDS       0.75
#define START_BACK_SECONDS 0.3 /* the first frame shows the move from this far back */
#define MAP_SIZE           32768

/* The path: a loop around the map's middle, at roughly `speed` texels per second. */
static void path_at(double t, double speed, uint32_t window, int64_t* x, int64_t* y)
{
    double span = MAP_SIZE - window, c = span / 2, r = span * 0.4;
    double a = t * speed / r + 1.5707963; /* starts over the coast south of the middle */
    *x = (int64_t)llround(c + r * cos(a));
    *y = (int64_t)llround(c + r * 0.8 * sin(1.5 * a));
}

static adv_result make_roam(adv_demo_ctx* ctx)
{
    adv_roaming_texture_deinit(&s.roam);
    s.window_choice = adv_demo_param_choice(ctx, P_WINDOW);
    uint32_t w = 256u << s.window_choice;
    int64_t x, y;
    /* Start a moment back along the path, so the first frame already shows a move's strips. */
    path_at(ctx->time - START_BACK_SECONDS, adv_demo_param_float(ctx, P_SPEED), w, &x, &y);
    adv_roam_source src = adv_tiled_image_roam_source(s.map);
    for (int i = 0; i < HISTORY; i++)
        s.history[i].time = -1e30;
    return adv_roaming_texture_init(
        &s.roam, &src, x, y,
        &(adv_roaming_texture_desc){ .width = w, .label = "texture_roam window" });
}

static adv_result init(adv_demo_ctx* ctx)
{
    adv_classic_init(&s.classic);
    adv_result r = adv_text_init(&s.text);
    if (r != ADV_OK)
        return r;
    char path[4096];
    bool made;
    double t0 = adv_time_seconds();
    r = adv_roamgen_cached(path, sizeof path, &(adv_roamgen_desc){ .size = MAP_SIZE }, &made);
    if (r != ADV_OK)
        return r;
    if (made)
        adv_logf(ADV_LOG_INFO, "texture_roam: generated %s in %.1f s", path,
                 adv_time_seconds() - t0);
    if ((r = adv_tiled_image_open(&s.map, path, NULL)) != ADV_OK)
        return r;
    return make_roam(ctx);
}

static void remember(double time)
{
    s.history[s.history_next] = (recent){ .update = s.roam.last, .time = time };
    s.history_next = (s.history_next + 1) % HISTORY;
}

/* Quads in the inset's clip space: texel rectangle -> [-1, 1], t = 0 at the top. */
typedef struct quads {
    float pos[MAX_QUADS * 12], col[MAX_QUADS * 16];
    uint32_t idx[MAX_QUADS * 6];
    size_t n;
} quads;

static void add_quad(quads* q, const adv_roam_window* w, float x0, float y0, float x1, float y1,
                     const float rgba[4])
{
    if (q->n >= MAX_QUADS)
        return;
    float X0 = -1 + 2 * x0 / (float)w->width, X1 = -1 + 2 * x1 / (float)w->width;
    float Y0 = 1 - 2 * y0 / (float)w->height, Y1 = 1 - 2 * y1 / (float)w->height;
    const float p[12] = { X0, Y1, 0, X1, Y1, 0, X1, Y0, 0, X0, Y0, 0 };
    for (int k = 0; k < 12; k++)
        q->pos[q->n * 12 + (size_t)k] = p[k];
    for (int k = 0; k < 16; k++)
        q->col[q->n * 16 + (size_t)k] = rgba[k % 4];
    const uint32_t b = (uint32_t)q->n * 4, i[6] = { b, b + 1, b + 2, b, b + 2, b + 3 };
    for (int k = 0; k < 6; k++)
        q->idx[q->n * 6 + (size_t)k] = i[k];
    q->n++;
}

/* The strips of recent moves, fading with age, and the seam lines at the origin. */
static void build_overlay(quads* q, double now, float line)
{
    const adv_roam_window* w = &s.roam.window;
    q->n = 0;
    for (int i = 0; i < HISTORY; i++) {
        double age = now - s.history[i].time;
        if (age < 0 || age > FADE_SECONDS)
            continue;
        float alpha = (float)(0.5 * (1 - age / FADE_SECONDS));
        const adv_roam_update* u = &s.history[i].update;
        for (uint32_t k = 0; k < u->strip_count; k++) {
            bool column = u->strips[k].kind != ADV_ROAM_STRIP_ROWS;
            const float rgba[4] = { column ? 1.0f : 0.1f, column ? 0.55f : 0.9f,
                                    column ? 0.0f : 1.0f, alpha };
            for (uint32_t p = 0; p < u->strips[k].piece_count; p++) {
                const adv_roam_piece* pc = &u->strips[k].pieces[p];
                add_quad(q, w, (float)pc->tex_x, (float)pc->tex_y, (float)(pc->tex_x + pc->width),
                         (float)(pc->tex_y + pc->height), rgba);
            }
        }
    }
    uint32_t tx, ty;
    adv_roam_texel_of(w, w->x, w->y, &tx, &ty);
    const float red[4] = { 0.9f, 0.05f, 0.05f, 1 };
    add_quad(q, w, (float)tx - line, 0, (float)tx + line, (float)w->height, red);
    add_quad(q, w, 0, (float)ty - line, (float)w->width, (float)ty + line, red);
}

static void draw_overlay(const quads* q)
{
    adv_gl_mesh m;
    if (adv_gl_mesh_init(&m, &(adv_gl_mesh_desc){ .positions = q->pos,
                                                  .colors = q->col,
                                                  .vertex_count = q->n * 4,
                                                  .indices = q->idx,
                                                  .index_count = q->n * 6 }) != ADV_OK)
        return;
    adv_classic_state st;
    adv_classic_state_default(&st);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    adv_classic_draw(&s.classic, &st, &m);
    glDisable(GL_BLEND);
    adv_gl_mesh_deinit(&m);
}

/* Viewport and scissor on a rectangle of the output (y up). */
static void area(int x, int y, int w, int h)
{
    glViewport(x, y, w, h);
    glScissor(x, y, w, h);
    glEnable(GL_SCISSOR_TEST);
}

/* The view: the panel's pixels times zoom in texels, centred in the window and kept half a
 * texel inside it (GL_LINEAR must not reach across the seam). */
static void draw_view(adv_demo_ctx* ctx, int w, int h)
{
    const adv_roam_window* win = &s.roam.window;
    double tw = w * adv_demo_param_float(ctx, P_ZOOM), th = h * adv_demo_param_float(ctx, P_ZOOM);
    double fit = fmin(1.0, fmin((win->width - 1.0) / tw, (win->height - 1.0) / th));
    tw *= fit, th *= fit;
    adv_roaming_texture_draw(&s.roam, &s.classic, (double)win->x + (win->width - tw) / 2,
                             (double)win->y + (win->height - th) / 2, tw, th);
}

/* What each panel is, and what the last move cost. */
static void label_view(void)
{
    char line[160];
    const adv_roam_window* w = &s.roam.window;
    snprintf(line, sizeof line,
             "view at (%lld, %lld) of %d^2\nthis move sent %llu texels\n"
             "(a full reload: %u)",
             (long long)w->x, (long long)w->y, MAP_SIZE, (unsigned long long)s.roam.last.texels,
             w->width * w->height);
    adv_text_draw(&s.text, 6, 6, line, &(adv_text_style){ .scale = 1 });
}

static void label_texture(void)
{
    char line[96];
    snprintf(line, sizeof line, "the %u^2 texture (GL_REPEAT)", s.roam.window.width);
    adv_text_draw(&s.text, 0, 0, line, &(adv_text_style){ .scale = 1 });
}

static void legend(int x, int y, int w, int h)
{
    area(x, y, w, h);
    adv_text_draw(&s.text, 0, 4, "red: the origin (seam)\norange: new columns\ncyan: new rows",
                  &(adv_text_style){ .scale = 1 });
}

static void frame(adv_demo_ctx* ctx)
{
    if (adv_demo_param_choice(ctx, P_WINDOW) != s.window_choice && make_roam(ctx) != ADV_OK)
        return;
    int64_t x, y;
    path_at(ctx->time, adv_demo_param_float(ctx, P_SPEED), s.roam.window.width, &x, &y);
    if (adv_roaming_texture_move(&s.roam, x, y) == ADV_OK && s.roam.last.strip_count)
        remember(ctx->time);
    glClearColor(0.08f, 0.08f, 0.09f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    /* Left 55 %: the view. Right: the texture as a square, vertically centred. */
    int gap = 6, vw = ctx->width * 11 / 20 - gap / 2;
    area(0, 0, vw, ctx->height);
    draw_view(ctx, vw, ctx->height);
    label_view();
    int side = ctx->width - vw - gap < ctx->height ? ctx->width - vw - gap : ctx->height;
    side = side > 1 ? side : 1;
    area(vw + gap, (ctx->height - side) / 2, side, side);
    adv_roaming_texture_draw(&s.roam, &s.classic, 0, 0, s.roam.window.width, s.roam.window.height);
    static quads q; /* large; one demo instance at a time */
    build_overlay(&q, ctx->time, 1.5f * (float)s.roam.window.width / (float)side);
    draw_overlay(&q);
    label_texture();
    legend(vw + gap, 0, side, (ctx->height - side) / 2);
    adv_demo_panels_end(ctx);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_roaming_texture_deinit(&s.roam);
    adv_tiled_image_close(s.map);
    s.map = NULL;
    adv_text_deinit(&s.text);
    adv_classic_deinit(&s.classic);
}

const adv_demo adv_demo_texture_roam = {
    .name = "texture_roam",
    .section = "5.5.2",
    .title = "Paging Images in System Memory",
    .summary = "A 32768^2 map read in tiles through one toroidal 1024^2 GL_REPEAT texture: the "
               "view (left), the texture with the strips each move subloaded (right).",
    .params = params,
    .param_count = P_COUNT,
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
