/* texenv: the five texture environments side by side (course 5.1.2). Read like text: the
 * fragment colour alone, then modulate, decal, blend, replace and add. Each square has smoothly varying vertex colours (the
 * fragment colour Cf) and the same RGBA checker texture (opaque cream and 40%-alpha teal
 * cells); blend uses a green environment colour; the results are alpha-blended over a grey
 * backdrop so the alpha each mode produces shows too. */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/pattern.h>
#include <advgl/texture.h>

enum { P_CELLS, P_TILT, P_COUNT };

static const adv_param params[P_COUNT] = {
    [P_CELLS] = { "cells", "checker cells across the texture", ADV_PARAM_INT, 4, 1, 16, 1, NULL },
    [P_TILT] = { "tilt", "squares turned about the vertical (degrees)", ADV_PARAM_FLOAT, 0, -60, 60,
                 5, NULL },
};

static const adv_texenv_mode modes[5] = { ADV_TEXENV_MODULATE, ADV_TEXENV_DECAL, ADV_TEXENV_BLEND,
                                          ADV_TEXENV_REPLACE, ADV_TEXENV_ADD };

static struct state {
    adv_classic classic;
    adv_classic_state st;
    adv_gl_mesh square, backdrop;
    adv_texture checker;
    int cells;
} s;

static adv_result make_texture(int cells)
{
    adv_texture_deinit(&s.checker);
    s.cells = cells;
    adv_image img = { 0 };
    uint32_t cell = (uint32_t)(64 / cells) > 0 ? (uint32_t)(64 / cells) : 1;
    adv_result r = adv_pattern_checker(&img, 64, 64, cell, (float[4]){ 1.0f, 0.93f, 0.75f, 1.0f },
                                       (float[4]){ 0.1f, 0.55f, 0.6f, 0.4f });
    if (r == ADV_OK)
        r = adv_texture_init(&s.checker, &img,
                             &(adv_texture_desc){ .nearest = true, .label = "texenv checker" });
    adv_image_deinit(&img);
    return r;
}

/* A square with red, yellow, blue and magenta corners: the fragment colour Cf. */
static adv_result make_meshes(void)
{
    const float pos[] = { -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0 };
    const float uv[] = { 0, 0, 1, 0, 1, 1, 0, 1 };
    const float col[] = { 0.9f,  0.15f, 0.1f,  1, 0.95f, 0.85f, 0.1f, 1,
                          0.15f, 0.3f,  0.95f, 1, 0.8f,  0.2f,  0.8f, 1 };
    const float grey[] = { 0.35f, 0.35f, 0.37f, 1, 0.35f, 0.35f, 0.37f, 1,
                           0.5f,  0.5f,  0.52f, 1, 0.5f,  0.5f,  0.52f, 1 };
    const uint32_t idx[] = { 0, 1, 2, 0, 2, 3 };
    adv_result r = adv_gl_mesh_init(&s.square, &(adv_gl_mesh_desc){ .positions = pos,
                                                                    .texcoords = uv,
                                                                    .colors = col,
                                                                    .vertex_count = 4,
                                                                    .indices = idx,
                                                                    .index_count = 6,
                                                                    .label = "texenv square" });
    if (r == ADV_OK)
        r = adv_gl_mesh_init(&s.backdrop, &(adv_gl_mesh_desc){ .positions = pos,
                                                               .colors = grey,
                                                               .vertex_count = 4,
                                                               .indices = idx,
                                                               .index_count = 6,
                                                               .label = "texenv backdrop" });
    return r;
}

static adv_result init(adv_demo_ctx* ctx)
{
    adv_classic_init(&s.classic);
    adv_classic_state_default(&s.st);
    const float green[4] = { 0.2f, 0.9f, 0.3f, 1.0f };
    for (int k = 0; k < 4; k++)
        s.st.texenv_color[k] = green[k];
    adv_result r = make_meshes();
    return r == ADV_OK ? make_texture(adv_demo_param_int(ctx, P_CELLS)) : r;
}

/* Panel 0 shows the fragment colour alone; panels 1-5 the five environments. Six in a row on
 * wide outputs, else three by two. */
static void draw_panel(adv_demo_ctx* ctx, int i, int cols)
{
    float aspect = adv_demo_panel(ctx, i % cols, i / cols, cols, 6 / cols, 6).aspect;
    float hx = aspect >= 1 ? 1.25f * aspect : 1.25f, hy = aspect >= 1 ? 1.25f : 1.25f / aspect;
    glm_ortho(-hx, hx, -hy, hy, -10, 10, s.st.projection);
    glClear(GL_COLOR_BUFFER_BIT);

    /* A grey backdrop a little larger than the square, so the alpha each mode gives shows. */
    s.st.texture_target = ADV_TEXTURE_NONE;
    glm_scale_make(s.st.modelview, (vec3){ 1.15f, 1.15f, 1 });
    adv_classic_draw(&s.classic, &s.st, &s.backdrop);

    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glm_mat4_identity(s.st.modelview);
    glm_rotate_y(s.st.modelview, glm_rad(adv_demo_param_float(ctx, P_TILT)), s.st.modelview);
    s.st.texture_target = i == 0 ? ADV_TEXTURE_NONE : ADV_TEXTURE_2D;
    s.st.texture = s.checker.id;
    s.st.texenv = modes[i > 0 ? i - 1 : 0];
    adv_classic_draw(&s.classic, &s.st, &s.square);
    glDisable(GL_BLEND);
}

static void frame(adv_demo_ctx* ctx)
{
    if (adv_demo_param_int(ctx, P_CELLS) != s.cells)
        make_texture(adv_demo_param_int(ctx, P_CELLS));
    glClearColor(0.12f, 0.12f, 0.13f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    int cols = ctx->width >= 2.5 * ctx->height ? 6 : 3;
    for (int i = 0; i < 6; i++)
        draw_panel(ctx, i, cols);
    adv_demo_panels_end(ctx);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_texture_deinit(&s.checker);
    adv_gl_mesh_deinit(&s.square);
    adv_gl_mesh_deinit(&s.backdrop);
    adv_classic_deinit(&s.classic);
}

const adv_demo adv_demo_texenv = {
    .name = "texenv",
    .section = "5.1.2",
    .title = "Texture Environment",
    .summary = "Vertex colours alone, then the five texture environments: modulate, decal, "
               "blend (green env colour), replace, add.",
    .params = params,
    .param_count = P_COUNT,
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
