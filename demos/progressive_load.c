/* progressive_load: a 2048 x 2048 map (coloured squares, big labels, smaller ones, grid lines
 * down to one texel) on a tilted plane, loaded level by level, coarsest first, with texture LOD
 * control (course 5.2): BASE_LEVEL stays at the finest level loaded, so the plane is drawn
 * from the first frame, blurred, and sharpens as levels arrive. The top panel is the loading
 * texture, the bottom one the same texture fully loaded. Headless, `loaded` levels are loaded
 * (default 8 of 12: down to level 4, 128 x 128); with `animate` on, time loads `rate`
 * kilotexels a frame and MIN_LOD eases each new level in by `ramp` levels a frame, then it
 * starts again from 1 x 1. */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/mipmap.h>
#include <advgl/plot.h>
#include <advgl/text.h>
#include <advgl/texture_lod.h>

#include <stdio.h>

enum { P_LOADED, P_ANIMATE, P_RATE, P_RAMP, P_TILT, P_COUNT };

enum { SIZE = 2048, LEVELS = 12, CELL = 256 };

static const adv_param params[P_COUNT] = {
    [P_LOADED] = { "loaded", "levels loaded, coarsest first (12: all, down to 2048 x 2048)",
                   ADV_PARAM_INT, 8, 1, LEVELS, 1, NULL },
    [P_ANIMATE] = { "animate", "load by time instead: rate kilotexels a frame, over and over",
                    ADV_PARAM_BOOL, 0, 0, 1, 1, NULL },
    [P_RATE] = { "rate", "animate: kilotexels uploaded a frame", ADV_PARAM_INT, 32, 1, 4096, 16,
                 NULL },
    [P_RAMP] = { "ramp", "animate: levels a frame MIN_LOD eases a new level in (0: at once)",
                 ADV_PARAM_FLOAT, 0.1f, 0, 1, 0.05f, NULL },
    [P_TILT] = { "tilt", "plane tilted back (degrees)", ADV_PARAM_FLOAT, 62, 0, 80, 2, NULL },
};

static struct state {
    adv_classic classic;
    adv_classic_state st;
    adv_gl_mesh plane;
    adv_text text;
    adv_mip_chain chain;
    adv_texture_loader loading, full;
    bool animated; /* how `loading` was made */
    float rate, ramp;
    uint64_t steps_done;
} s;

/* ---- the map ------------------------------------------------------------------------------- */

static const adv_plot_color ink = { 30, 30, 40, 255 }, grid = { 90, 90, 110, 255 },
                            fine = { 150, 150, 165, 255 };

/* Paper whose hue changes from square to square, so even the coarsest levels have colour. */
static void fill_squares(adv_image* img)
{
    for (uint32_t y = 0; y < SIZE; y++) {
        uint8_t* row = adv_image_row_u8(img, y);
        for (uint32_t x = 0; x < SIZE; x++) {
            uint32_t cx = x / CELL, cy = y / CELL;
            bool odd = (cx + cy) % 2;
            row[4 * x + 0] = (uint8_t)(200 + 6 * cx - (odd ? 40 : 0));
            row[4 * x + 1] = (uint8_t)(235 - 8 * cy);
            row[4 * x + 2] = (uint8_t)(170 + 9 * cy - (odd ? 0 : 50));
            row[4 * x + 3] = 255;
        }
    }
}

/* 1-texel lines every 8 texels, 2-texel lines every 64, 4-texel lines every 256. */
static void draw_grid(adv_image* img)
{
    for (int p = 0; p < SIZE; p += 8) {
        int w = p % CELL == 0 ? 4 : p % 64 == 0 ? 2 : 1;
        adv_plot_color c = w == 4 ? ink : w == 2 ? grid : fine;
        adv_plot_fill_rect(img, (adv_plot_rect){ p, 0, w, SIZE }, c);
        adv_plot_fill_rect(img, (adv_plot_rect){ 0, p, SIZE, w }, c);
    }
}

/* "C5" in each square at scale 12 (readable from level 3 or so), its 64-texel blocks
 * numbered at scale 2 (level 1), and a line of scale-1 text (level 0 only). */
static void draw_labels(adv_image* img)
{
    char buf[48];
    for (int cy = 0; cy < SIZE / CELL; cy++)
        for (int cx = 0; cx < SIZE / CELL; cx++) {
            int x0 = cx * CELL, y0 = cy * CELL;
            snprintf(buf, sizeof buf, "%c%d", 'A' + cx, cy + 1);
            adv_plot_text(img, x0 + 72, y0 + 80, buf, 12, ink);
            for (int b = 0; b < 16; b++)
                if (b != 5 && b != 6 && b != 9 && b != 10) { /* leave the big label clear */
                    snprintf(buf, sizeof buf, "%d", b + 1);
                    adv_plot_text(img, x0 + (b % 4) * 64 + 8, y0 + (b / 4) * 64 + 8, buf, 2, ink);
                }
            snprintf(buf, sizeof buf, "square %c%d, texel %d,%d", 'A' + cx, cy + 1, x0, y0);
            adv_plot_text(img, x0 + 10, y0 + 224, buf, 1, ink);
        }
}

static adv_result make_map(void)
{
    adv_image img = { 0 };
    adv_result r = adv_image_init(&img, SIZE, SIZE, 4, ADV_PIXEL_U8, NULL);
    if (r == ADV_OK) {
        fill_squares(&img);
        draw_grid(&img);
        draw_labels(&img);
        r = adv_mip_generate(&s.chain, &img, NULL);
    }
    adv_image_deinit(&img);
    return r;
}

/* ---- loading ------------------------------------------------------------------------------- */

static adv_result restart(bool animated, float rate, float ramp)
{
    adv_texture_loader_deinit(&s.loading);
    s.animated = animated, s.rate = rate, s.ramp = ramp, s.steps_done = 0;
    adv_texture_loader_desc d = { .label = "progressive_load loading" };
    if (animated)
        d.texels_per_step = (size_t)rate * 1024, d.lod_ramp = ramp;
    return adv_texture_loader_init(&s.loading, &s.chain, &d);
}

/* Steps one run of the animation takes, and a second's pause after it. */
static uint64_t cycle_steps(void)
{
    size_t budget = s.loading.texels_per_step;
    uint64_t upload = (s.loading.texels_total + budget - 1) / budget;
    uint64_t ramp = s.ramp > 0 ? (uint64_t)(LEVELS / s.ramp) + 1 : 0;
    return upload + ramp + 60;
}

/* Bring the loader to what the parameters and the time ask for: frame k of an animation has
 * made floor(time * 60) steps (modulo a cycle), otherwise `loaded` levels are there. False
 * when the loader could not be made (logged). */
static bool sync_loader(const adv_demo_ctx* ctx)
{
    bool animated = adv_demo_param_bool(ctx, P_ANIMATE);
    float rate = (float)adv_demo_param_int(ctx, P_RATE), ramp = adv_demo_param_float(ctx, P_RAMP);
    bool changed = animated != s.animated || (animated && (rate != s.rate || ramp != s.ramp));
    if ((changed || !s.loading.texture.id) && restart(animated, rate, ramp) != ADV_OK)
        return false;
    if (animated) {
        uint64_t want = (uint64_t)(ctx->time * 60.0) % cycle_steps();
        if (want < s.steps_done && restart(animated, rate, ramp) != ADV_OK)
            return false;
        for (; s.steps_done < want; s.steps_done++)
            adv_texture_loader_step(&s.loading);
        return true;
    }
    uint32_t want = (uint32_t)adv_demo_param_int(ctx, P_LOADED);
    if (s.loading.levels_loaded > want && restart(false, rate, ramp) != ADV_OK)
        return false;
    while (s.loading.levels_loaded < want)
        adv_texture_loader_step(&s.loading);
    return true;
}

/* ---- drawing ------------------------------------------------------------------------------- */

/* A square, texture row 0 (the map's top) at its far edge. */
static adv_result make_plane(void)
{
    const float pos[] = { -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0 };
    const float uv[] = { 0, 1, 1, 1, 1, 0, 0, 0 };
    const uint32_t idx[] = { 0, 1, 2, 0, 2, 3 };
    return adv_gl_mesh_init(&s.plane, &(adv_gl_mesh_desc){ .positions = pos,
                                                           .texcoords = uv,
                                                           .vertex_count = 4,
                                                           .indices = idx,
                                                           .index_count = 6,
                                                           .label = "progressive_load plane" });
}

static void draw_panel(const adv_demo_ctx* ctx, int row, GLuint texture)
{
    float aspect = adv_demo_panel(ctx, 0, row, 1, 2, 4).aspect;
    glClearColor(0.16f, 0.17f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glm_perspective(glm_rad(35.0f), aspect, 0.1f, 20.0f, s.st.projection);
    glm_translate_make(s.st.modelview, (vec3){ 0.0f, 0.0f, -2.5f });
    glm_rotate_x(s.st.modelview, glm_rad(-adv_demo_param_float(ctx, P_TILT)), s.st.modelview);
    glm_scale(s.st.modelview, (vec3){ 1.6f, 1.6f, 1.0f });
    s.st.texture = texture;
    adv_classic_draw(&s.classic, &s.st, &s.plane);
}

static void label_panels(const adv_demo_ctx* ctx)
{
    const adv_texture_loader* l = &s.loading;
    uint32_t f = adv_texture_loader_finest_level(l), side = SIZE >> f;
    char buf[160];
    snprintf(buf, sizeof buf,
             "loading: finest level %u (%ux%u), %u of %u levels\n"
             "%zu of %zu texels, MIN_LOD %.2f",
             (unsigned)f, (unsigned)side, (unsigned)side, (unsigned)l->levels_loaded,
             (unsigned)l->level_count, l->texels_uploaded, l->texels_total,
             (double)(l->shown_level - (float)f));
    adv_demo_panel(ctx, 0, 0, 1, 2, 4);
    adv_text_draw(&s.text, 4, 4, buf, &(adv_text_style){ .scale = 1 });
    adv_demo_panel(ctx, 0, 1, 1, 2, 4);
    adv_text_draw(&s.text, 4, 4, "fully loaded: level 0 (2048x2048)",
                  &(adv_text_style){ .scale = 1 });
    adv_demo_panels_end(ctx);
}

static void frame(adv_demo_ctx* ctx)
{
    if (!sync_loader(ctx))
        return;
    glClearColor(0.1f, 0.1f, 0.11f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_panel(ctx, 0, s.loading.texture.id);
    draw_panel(ctx, 1, s.full.texture.id);
    adv_demo_panels_end(ctx);
    label_panels(ctx);
}

static adv_result init(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_classic_init(&s.classic);
    adv_classic_state_default(&s.st);
    s.st.texture_target = ADV_TEXTURE_2D;
    s.st.texenv = ADV_TEXENV_REPLACE;
    adv_result r = make_plane();
    if (r == ADV_OK)
        r = adv_text_init(&s.text);
    if (r == ADV_OK)
        r = make_map();
    if (r == ADV_OK)
        r = adv_texture_loader_init(&s.full, &s.chain,
                                    &(adv_texture_loader_desc){ .label = "progressive_load full" });
    if (r == ADV_OK)
        adv_texture_loader_finish(&s.full);
    return r;
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_texture_loader_deinit(&s.loading);
    adv_texture_loader_deinit(&s.full);
    adv_mip_chain_deinit(&s.chain);
    adv_text_deinit(&s.text);
    adv_gl_mesh_deinit(&s.plane);
    adv_classic_deinit(&s.classic);
    s = (struct state){ 0 };
}

const adv_demo adv_demo_progressive_load = {
    .name = "progressive_load",
    .section = "5.2",
    .title = "Texture LOD: progressive loading",
    .summary = "A 2048x2048 map drawn while its levels load coarsest first (BASE_LEVEL at the "
               "finest loaded), above the fully loaded texture.",
    .params = params,
    .param_count = P_COUNT,
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
