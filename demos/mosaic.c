/* mosaic: texture mosaicing (course 5.9). Twenty small images (checkers, stripes, rings,
 * bricks, noise) packed into one texture; a floor of tiles and a few boxes, every face an
 * image of the mosaic drawn through its own texture matrix, so the whole scene binds one
 * texture. Top left: the mosaic (each image framed by a border of its own edge or wrap, the
 * levels kept apart, GL_TEXTURE_MAX_LEVEL clamped to them): the distant tiles stay their own
 * colours. Top right: the same images packed with a 1-texel gutter and mipmapped by
 * glGenerateMipmap: far away each tile's edges take on its neighbours in the atlas. Bottom:
 * the atlas itself, and level `show_level` of both atlases magnified. */
#include <advgl/demo.h>
#include <advgl/mosaic_gl.h>
#include <advgl/noise.h>
#include <advgl/pattern.h>
#include <advgl/shapes_gl.h>
#include <advgl/text.h>

#include "zoom_panel.h"

#include <math.h>
#include <stdio.h>

enum { P_LEVELS, P_HEIGHT, P_SHOW_LEVEL, P_COUNT };

static const adv_param params[P_COUNT] = {
    [P_LEVELS] = { "levels", "mip levels the mosaic keeps apart (border 2^(levels-1) texels)",
                   ADV_PARAM_INT, 4, 1, 6, 1, NULL },
    [P_HEIGHT] = { "height", "eye height above the floor", ADV_PARAM_FLOAT, 1.1f, 0.3f, 4.0f,
                   0.1f, NULL },
    [P_SHOW_LEVEL] = { "show_level", "the atlas level shown magnified in the last panel",
                       ADV_PARAM_INT, 3, 0, 5, 1, NULL },
};

enum { IMAGES = 20, COLS = 7, ROWS = 16, BOXES = 5 };

static struct state {
    adv_classic classic;
    adv_text text;
    adv_gl_mesh square;
    adv_image images[IMAGES];
    adv_mosaic mosaic, naive;   /* the mosaic; the same images with a 1-texel gutter */
    adv_mosaic_gl gl;           /* the mosaic's levels, MAX_LEVEL clamped */
    adv_mosaic_gl naive_gl;     /* level 0 of naive, glGenerateMipmap, every level */
    adv_texture level_view[2];  /* level show_level of each atlas, for the last panel */
    adv_target view[2];         /* the two scenes, drawn at their panel's size */
    int levels, show_level;
} s;

/* ---- the images (any pictures would do) --------------------------------------------------- */

static void put(adv_image* img, uint32_t x, uint32_t y, const float c[3])
{
    for (uint32_t k = 0; k < 3; k++)
        adv_image_set(img, x, y, k, c[k]);
    adv_image_set(img, x, y, 3, 1.0f);
}

static void mix3(float out[3], const float a[3], const float b[3], float t)
{
    for (int k = 0; k < 3; k++)
        out[k] = a[k] + (b[k] - a[k]) * t;
}

static adv_result make_image(adv_image* img, int i)
{
    static const float pal[][3] = { { 0.9f, 0.3f, 0.2f }, { 0.2f, 0.6f, 0.9f }, { 0.95f, 0.8f, 0.2f },
                                    { 0.3f, 0.8f, 0.4f }, { 0.7f, 0.3f, 0.8f }, { 0.95f, 0.55f, 0.2f },
                                    { 0.15f, 0.2f, 0.45f }, { 0.9f, 0.9f, 0.85f } };
    const float* a = pal[i % 8];
    const float* b = pal[(i * 3 + 5) % 8];
    uint32_t w = i % 4 == 1 ? 64 : 32, h = i % 4 == 3 ? 64 : 32;
    int kind = i % 5;
    if (kind == 0)
        return adv_pattern_checker(img, w, h, 4u << (i % 3), (const float[4]){ a[0], a[1], a[2], 1 },
                                   (const float[4]){ b[0], b[1], b[2], 1 });
    adv_image noise = { 0 };
    adv_result r = ADV_OK;
    if (kind == 4)
        r = adv_noise_image(&noise, w > h ? w : h,
                            &(adv_noise_image_desc){ .cells = 4, .octaves = 4, .seed = (uint32_t)i });
    if (r == ADV_OK)
        r = adv_image_init(img, w, h, 4, ADV_PIXEL_U8, NULL);
    for (uint32_t y = 0; r == ADV_OK && y < h; y++)
        for (uint32_t x = 0; x < w; x++) {
            float u = ((float)x + 0.5f) / (float)w, v = ((float)y + 0.5f) / (float)h, t = 0, c[3];
            if (kind == 1) /* stripes */
                t = fmodf(u * (float)(2 + i % 4) + v * (float)(i % 3), 1.0f) < 0.5f;
            else if (kind == 2) /* rings */
                t = fmodf(hypotf(u - 0.5f, v - 0.5f) * (float)(4 + i % 3), 1.0f) < 0.5f;
            else if (kind == 3) { /* bricks, mortar light */
                uint32_t row = y / 8, bx = (x + (row % 2) * 8) % 16;
                t = (y % 8 == 0 || bx == 0) ? 1.0f : 0.1f * (float)((x / 16 + row) % 3);
            } else /* noise between the two colours */
                t = 0.5f + 0.9f * adv_image_get(&noise, x, y, 0);
            mix3(c, a, b, t < 0 ? 0 : t > 1 ? 1 : t);
            put(img, x, y, c);
        }
    adv_image_deinit(&noise);
    return r;
}

/* ---- the two atlases ----------------------------------------------------------------------- */

static adv_result level_view(adv_texture* t, const adv_image* level)
{
    adv_texture_deinit(t);
    return adv_texture_init(t, level,
                            &(adv_texture_desc){ .nearest = true, .wrap = GL_CLAMP_TO_EDGE,
                                                 .label = "mosaic level view" });
}

static adv_result make_mosaics(int levels, int show_level)
{
    adv_mosaic_gl_deinit(&s.gl);
    adv_mosaic_deinit(&s.mosaic);
    s.levels = levels;
    s.show_level = show_level;
    adv_mosaic_image in[IMAGES];
    for (int i = 0; i < IMAGES; i++)
        in[i] = (adv_mosaic_image){ &s.images[i],
                                    i % 5 == 3 ? ADV_MIP_WRAP_REPEAT : ADV_MIP_WRAP_CLAMP };
    adv_result r = adv_mosaic_build(&s.mosaic, in, IMAGES,
                                    &(adv_mosaic_desc){ .levels = (uint32_t)levels });
    if (r == ADV_OK)
        r = adv_mosaic_gl_init(&s.gl, &s.mosaic, &(adv_mosaic_gl_desc){ .label = "mosaic" });
    if (r == ADV_OK && !s.naive.count) {
        r = adv_mosaic_build(&s.naive, in, IMAGES, NULL); /* border 1, level 0 only */
        if (r == ADV_OK) /* GL's mipmaps of it, every level: what a 1-texel gutter gives */
            r = adv_texture_init(&s.naive_gl.texture, &s.naive.chain.levels[0],
                                 &(adv_texture_desc){ .mipmaps = true,
                                                      .wrap = GL_CLAMP_TO_EDGE,
                                                      .label = "mosaic without borders" });
        s.naive_gl.max_level = 1000;
    }
    /* the shown level: the mosaic's own (its last if show_level is beyond it), and the
     * naive atlas's level filtered from its level 0 as glGenerateMipmap does (a box) */
    uint32_t k = (uint32_t)show_level < s.mosaic.chain.level_count
                     ? (uint32_t)show_level
                     : s.mosaic.chain.level_count - 1;
    if (r == ADV_OK)
        r = level_view(&s.level_view[0], &s.mosaic.chain.levels[k]);
    adv_image lv = { 0 };
    if (r == ADV_OK)
        r = adv_mip_level(&lv, &s.naive.chain.levels[0], (uint32_t)show_level,
                          &(adv_mip_desc){ .wrap = ADV_MIP_WRAP_CLAMP });
    if (r == ADV_OK)
        r = level_view(&s.level_view[1], &lv);
    adv_image_deinit(&lv);
    return r;
}

static adv_result init(adv_demo_ctx* ctx)
{
    adv_classic_init(&s.classic);
    adv_result r = adv_text_init(&s.text);
    if (r == ADV_OK)
        r = adv_gl_mesh_init_square(&s.square, 1.0f);
    for (int i = 0; r == ADV_OK && i < IMAGES; i++)
        r = make_image(&s.images[i], i);
    if (r == ADV_OK)
        r = make_mosaics(adv_demo_param_int(ctx, P_LEVELS), adv_demo_param_int(ctx, P_SHOW_LEVEL));
    return r;
}

/* ---- the scene: a floor of tiles and boxes, one image per face ------------------------------ */

static void face(const adv_mosaic_gl* g, const adv_mosaic* m, adv_classic_state* st,
                 mat4 view, mat4 model, int image)
{
    glm_mat4_mul(view, model, st->modelview);
    adv_mosaic_draw(g, m, (size_t)image % m->count, &s.classic, st, &s.square);
}

static void draw_scene(const adv_mosaic_gl* g, const adv_mosaic* m, float aspect, float height)
{
    adv_classic_state st;
    adv_classic_state_default(&st);
    st.texenv = ADV_TEXENV_MODULATE;
    st.lighting = true;
    st.lights[0].enabled = true;
    st.lights[0].ambient[0] = st.lights[0].ambient[1] = st.lights[0].ambient[2] = 0.35f;
    glm_perspective(glm_rad(45.0f), aspect, 0.1f, 100.0f, st.projection);
    mat4 view, model;
    glm_lookat((vec3){ 0.3f, height, 2.0f }, (vec3){ 0, 0, -8.0f }, (vec3){ 0, 1, 0 }, view);
    /* the light in eye space, as glLightfv with the view loaded */
    vec4 light = { 0.3f, 1.0f, 0.5f, 0.0f };
    glm_mat4_mulv(view, light, light);
    for (int k = 0; k < 4; k++)
        st.lights[0].position[k] = light[k];
    /* floor tiles: the unit square (-1..1) scaled to 1 x 1, lying in y = 0 */
    for (int r = 0; r < ROWS; r++)
        for (int c = 0; c < COLS; c++) {
            glm_translate_make(model, (vec3){ (float)c - (COLS - 1) * 0.5f, 0, -(float)r });
            glm_rotate_x(model, -GLM_PI_2f, model);
            glm_scale(model, (vec3){ 0.5f, 0.5f, 1 });
            face(g, m, &st, view, model, r * 3 + c * 7);
        }
    /* boxes: five faces each (the bottom is on the floor) */
    static const float at[BOXES][3] = { { -2.0f, 0, -2.5f }, { 1.9f, 0, -4.0f }, { -2.7f, 0, -6.5f },
                                        { 2.6f, 0, -9.0f },  { -2.4f, 0, -12.0f } };
    for (int b = 0; b < BOXES; b++)
        for (int f = 0; f < 5; f++) {
            glm_translate_make(model, (vec3){ at[b][0], 0.4f, at[b][2] });
            glm_rotate_y(model, 0.5f * (float)b, model);
            if (f < 4)
                glm_rotate_y(model, GLM_PI_2f * (float)f, model);
            else
                glm_rotate_x(model, -GLM_PI_2f, model);
            glm_translate(model, (vec3){ 0, 0, 0.4f });
            glm_scale(model, (vec3){ 0.4f, 0.4f, 1 });
            face(g, m, &st, view, model, 11 + b * 5 + f);
        }
}

/* A texture drawn flat as the rectangle centred at (cx, cy), half sizes hw, hh, in a panel
 * whose height spans -1..1, blended over the panel so the atlas's empty texels (alpha 0)
 * show the background. */
static void draw_flat(GLuint texture, float cx, float cy, float hw, float hh, float aspect)
{
    adv_classic_state st;
    adv_classic_state_default(&st);
    st.texenv = ADV_TEXENV_REPLACE;
    st.texture_target = ADV_TEXTURE_2D;
    st.texture = texture;
    glm_ortho(-aspect, aspect, -1, 1, -1, 1, st.projection);
    glm_translate_make(st.modelview, (vec3){ cx, cy, 0 });
    glm_scale(st.modelview, (vec3){ hw, hh, 1 });
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    adv_classic_draw(&s.classic, &st, &s.square);
    glDisable(GL_BLEND);
}

static void frame(adv_demo_ctx* ctx)
{
    if (adv_demo_param_int(ctx, P_LEVELS) != s.levels ||
        adv_demo_param_int(ctx, P_SHOW_LEVEL) != s.show_level)
        make_mosaics(adv_demo_param_int(ctx, P_LEVELS), adv_demo_param_int(ctx, P_SHOW_LEVEL));
    glBindFramebuffer(GL_FRAMEBUFFER, ctx->fbo);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    bool wide = ctx->width >= 3 * ctx->height;
    int cols = wide ? 4 : 2, rows = wide ? 1 : 2;
    int scale = ctx->width >= 700 ? 2 : 1;
    adv_text_style style = { .scale = scale };
    char label[160];
    static const float sky[4] = { 0.55f, 0.68f, 0.85f, 1.0f };
    for (int p = 0; p < 4; p++) {
        adv_panel panel = adv_demo_panel(ctx, p % cols, p / cols, cols, rows, 4);
        if (p < 2) {
            /* the scene offscreen at the panel's size, shown with a magnified inset of the
             * distant tiles */
            adv_target* t = &s.view[p];
            if (zoom_panel_fit(t, &panel, 0) != ADV_OK)
                continue;
            zoom_panel_clear(t, sky);
            glEnable(GL_DEPTH_TEST);
            glEnable(GL_CULL_FACE);
            draw_scene(p == 0 ? &s.gl : &s.naive_gl, p == 0 ? &s.mosaic : &s.naive, panel.aspect,
                       adv_demo_param_float(ctx, P_HEIGHT));
            glDisable(GL_CULL_FACE);
            glDisable(GL_DEPTH_TEST);
            if (p == 0)
                snprintf(label, sizeof label, "mosaic, border %u\nlevels 0-%u", s.mosaic.border,
                         s.mosaic.chain.level_count - 1);
            else
                snprintf(label, sizeof label, "1-texel gutter,\nGL mipmaps: bleeds");
            int size = panel.width >= 400 ? 40 : 24;
            zoom_panel_show(ctx->fbo, &panel, t, 0.5f, 0.53f, size, 4, &s.text, label);
            continue;
        }
        glClearColor(0.16f, 0.16f, 0.18f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        float a = panel.aspect;
        if (p == 2) {
            double used = 0;
            for (size_t i = 0; i < s.mosaic.count; i++)
                used += (double)s.mosaic.rects[i].width * s.mosaic.rects[i].height;
            float w = (float)s.mosaic.width, h = (float)s.mosaic.height;
            float unit = fminf(1.88f * a / w, 1.6f / h);
            draw_flat(s.gl.texture.id, 0, -0.12f, 0.5f * w * unit, 0.5f * h * unit, a);
            snprintf(label, sizeof label, "one atlas, %u x %u:\n%d images, %.0f%% of it",
                     s.mosaic.width, s.mosaic.height, IMAGES,
                     100.0 * used / ((double)s.mosaic.width * s.mosaic.height));
        } else {
            /* both atlases at one scale (level-0 texels), the mosaic above */
            float wm = (float)s.mosaic.width, hm = (float)s.mosaic.height;
            float wn = (float)s.naive.width, hn = (float)s.naive.height;
            float unit = fminf(1.88f * a / fmaxf(wm, wn), 0.8f / fmaxf(hm, hn));
            draw_flat(s.level_view[0].id, 0, 0.36f, 0.5f * wm * unit, 0.5f * hm * unit, a);
            draw_flat(s.level_view[1].id, 0, -0.54f, 0.5f * wn * unit, 0.5f * hn * unit, a);
            snprintf(label, sizeof label, "level %d: mosaic (top),\n1-texel gutter (below)",
                     s.show_level < (int)s.mosaic.chain.level_count
                         ? s.show_level
                         : (int)s.mosaic.chain.level_count - 1);
        }
        adv_text_draw(&s.text, 4, 4, label, &style);
    }
    adv_demo_panels_end(ctx);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    for (int k = 0; k < 2; k++) {
        adv_texture_deinit(&s.level_view[k]);
        adv_target_deinit(&s.view[k]);
    }
    adv_texture_deinit(&s.naive_gl.texture);
    adv_mosaic_deinit(&s.naive);
    adv_mosaic_gl_deinit(&s.gl);
    adv_mosaic_deinit(&s.mosaic);
    for (int i = 0; i < IMAGES; i++)
        adv_image_deinit(&s.images[i]);
    adv_gl_mesh_deinit(&s.square);
    adv_text_deinit(&s.text);
    adv_classic_deinit(&s.classic);
    s = (struct state){ 0 };
}

const adv_demo adv_demo_mosaic = {
    .name = "mosaic",
    .section = "5.9",
    .title = "Texture Mosaicing",
    .summary = "Twenty images in one texture, each face drawn through its own texture matrix; "
               "borders and clamped mip levels against a 1-texel gutter that bleeds.",
    .params = params,
    .param_count = P_COUNT,
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
