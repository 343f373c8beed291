/* texture_tiles: a texture drawn through tiles, the course's way around a texture too large
 * for GL (5.1, Figure 24; advgl/texture_tiles_gl.h). A small image of random texel colours,
 * magnified on a tilted quad with GL_LINEAR so every texel is a soft blob, four times:
 *   top left      the whole image as one texture (the reference);
 *   top right     through tiles whose one-texel borders hold their neighbours' texels: the
 *                 same picture, no seam anywhere;
 *   bottom left   the control, tiles without borders: each tile clamps at its own edge, and
 *                 the tile edges show as hard straight lines through the blur;
 *   bottom right  with borders again, the tile edges drawn over it in yellow: where the
 *                 seams would be. */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/text.h>
#include <advgl/texture_tiles_gl.h>

#include <stdio.h>

enum { P_TILE, P_TILT, P_COUNT };

static const adv_param params[P_COUNT] = {
    [P_TILE] = { "tile", "interior texels per tile", ADV_PARAM_INT, 8, 3, 32, 1, NULL },
    [P_TILT] = { "tilt", "quad tilted back (degrees)", ADV_PARAM_FLOAT, 40, 0, 70, 5, NULL },
};

enum { IMAGE_W = 32, IMAGE_H = 24 };

static struct state {
    adv_classic classic;
    adv_text text;
    adv_image image;
    adv_texture single;
    adv_tiled_texture tiles[2]; /* with borders, without */
    adv_tiled_mesh meshes[2];
    adv_gl_mesh quad, grid;
    int tile;
} s;

static const float quad_pos[12] = {
    -1.6f, -1.2f, 0, 1.6f, -1.2f, 0, 1.6f, 1.2f, 0, -1.6f, 1.2f, 0
};
static const float quad_st[8] = { 0, 0, 1, 0, 1, 1, 0, 1 };
static const uint32_t quad_idx[6] = { 0, 1, 2, 0, 2, 3 };

/* Random colours from a hash of the texel position: neighbours always differ, so a seam shows. */
static adv_result make_image(void)
{
    adv_result r = adv_image_init(&s.image, IMAGE_W, IMAGE_H, 4, ADV_PIXEL_U8, NULL);
    for (uint32_t y = 0; r == ADV_OK && y < IMAGE_H; y++)
        for (uint32_t x = 0; x < IMAGE_W; x++) {
            uint32_t h = (x * 73856093u) ^ (y * 19349663u);
            h = (h ^ (h >> 13)) * 0x5bd1e995u;
            uint8_t* px = adv_image_row_u8(&s.image, y) + 4 * x;
            px[0] = (uint8_t)(40 + (h & 0xff) * 3 / 4);
            px[1] = (uint8_t)(40 + ((h >> 8) & 0xff) * 3 / 4);
            px[2] = (uint8_t)(40 + ((h >> 16) & 0xff) * 3 / 4);
            px[3] = 255;
        }
    return r;
}

/* The quad's position at (s, t): positions are linear in the texture coordinates. */
static void quad_at(float st, float tt, float* out)
{
    out[0] = -1.6f + 3.2f * st;
    out[1] = -1.2f + 2.4f * tt;
    out[2] = 0.001f;
}

/* Lines along the tile edges inside the image, on the quad. */
static adv_result make_grid(int tile)
{
    enum { MAX_LINES = IMAGE_W + IMAGE_H };
    static float pos[MAX_LINES * 6];
    size_t n = 0;
    for (int x = tile; x < IMAGE_W; x += tile, n++) {
        quad_at((float)x / IMAGE_W, 0, pos + 6 * n);
        quad_at((float)x / IMAGE_W, 1, pos + 6 * n + 3);
    }
    for (int y = tile; y < IMAGE_H; y += tile, n++) {
        quad_at(0, (float)y / IMAGE_H, pos + 6 * n);
        quad_at(1, (float)y / IMAGE_H, pos + 6 * n + 3);
    }
    adv_gl_mesh_deinit(&s.grid);
    if (n == 0)
        return ADV_OK;
    return adv_gl_mesh_init(&s.grid, &(adv_gl_mesh_desc){ .positions = pos,
                                                          .vertex_count = 2 * n,
                                                          .primitive = ADV_PRIM_LINES,
                                                          .label = "texture_tiles grid" });
}

static void release_tiles(void)
{
    for (int i = 0; i < 2; i++) {
        adv_tiled_mesh_deinit(&s.meshes[i]);
        adv_tiled_texture_deinit(&s.tiles[i]);
    }
}

static adv_result make_tiles(int tile)
{
    release_tiles();
    s.tile = tile;
    const adv_tiled_mesh_desc mesh = { .positions = quad_pos,
                                       .texcoords = quad_st,
                                       .vertex_count = 4,
                                       .indices = quad_idx,
                                       .index_count = 6 };
    adv_result r = ADV_OK;
    for (int i = 0; i < 2 && r == ADV_OK; i++) {
        r = adv_tiled_texture_init(&s.tiles[i], &s.image,
                                   &(adv_tiled_texture_desc){ .tile_width = (uint32_t)tile,
                                                              .no_border = i == 1,
                                                              .label = "texture_tiles" });
        if (r == ADV_OK)
            r = adv_tiled_mesh_init(&s.meshes[i], &s.tiles[i], &mesh);
    }
    return r == ADV_OK ? make_grid(tile) : r;
}

static adv_result init(adv_demo_ctx* ctx)
{
    adv_classic_init(&s.classic);
    adv_result r = adv_text_init(&s.text);
    if (r == ADV_OK)
        r = make_image();
    if (r == ADV_OK)
        r = adv_texture_init(
            &s.single, &s.image,
            &(adv_texture_desc){ .wrap = GL_CLAMP_TO_EDGE, .label = "texture_tiles single" });
    if (r == ADV_OK)
        r = adv_gl_mesh_init(&s.quad, &(adv_gl_mesh_desc){ .positions = quad_pos,
                                                           .texcoords = quad_st,
                                                           .vertex_count = 4,
                                                           .indices = quad_idx,
                                                           .index_count = 6,
                                                           .label = "texture_tiles quad" });
    return r == ADV_OK ? make_tiles(adv_demo_param_int(ctx, P_TILE)) : r;
}

static void view_state(adv_demo_ctx* ctx, float aspect, adv_classic_state* st)
{
    adv_classic_state_default(st);
    glm_perspective(glm_rad(40.0f), aspect, 0.1f, 20.0f, st->projection);
    glm_mat4_identity(st->modelview);
    glm_translate(st->modelview, (vec3){ 0, 0.05f, -5.3f });
    glm_rotate(st->modelview, glm_rad(-adv_demo_param_float(ctx, P_TILT)), (vec3){ 1, 0, 0 });
    glm_rotate(st->modelview, glm_rad(12.0f), (vec3){ 0, 0, 1 });
    st->texenv = ADV_TEXENV_REPLACE;
    st->texture_target = ADV_TEXTURE_2D;
}

static void draw_panel(adv_demo_ctx* ctx, int panel)
{
    static const char* const labels[4] = { "one texture", "tiles, borders", "no borders: seams",
                                           "tile edges" };
    float aspect = adv_demo_panel(ctx, panel % 2, panel / 2, 2, 2, 4).aspect;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    adv_classic_state st;
    view_state(ctx, aspect, &st);
    if (panel == 0) {
        st.texture = s.single.id;
        adv_classic_draw(&s.classic, &st, &s.quad);
    } else {
        int i = panel == 2;
        adv_tiled_texture_draw(&s.tiles[i], &s.meshes[i], &s.classic, &st);
    }
    if (panel == 3 && s.grid.vao) {
        st.texture_target = ADV_TEXTURE_NONE;
        const float yellow[4] = { 1, 0.9f, 0.1f, 1 };
        for (int k = 0; k < 4; k++)
            st.color[k] = yellow[k];
        glDisable(GL_DEPTH_TEST); /* on the quad: drawn over it */
        adv_classic_draw(&s.classic, &st, &s.grid);
        glEnable(GL_DEPTH_TEST);
    }
    char line[64];
    if (panel == 1)
        snprintf(line, sizeof line, "%ux%u %s", s.tiles[0].grid.columns, s.tiles[0].grid.rows,
                 labels[1]);
    adv_text_draw(&s.text, 6, 6, panel == 1 ? line : labels[panel], NULL);
}

static void frame(adv_demo_ctx* ctx)
{
    if (adv_demo_param_int(ctx, P_TILE) != s.tile)
        make_tiles(adv_demo_param_int(ctx, P_TILE));
    glClearColor(0.13f, 0.13f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    for (int panel = 0; panel < 4; panel++)
        draw_panel(ctx, panel);
    glDisable(GL_DEPTH_TEST);
    adv_demo_panels_end(ctx);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    release_tiles();
    adv_gl_mesh_deinit(&s.grid);
    adv_gl_mesh_deinit(&s.quad);
    adv_texture_deinit(&s.single);
    adv_image_deinit(&s.image);
    adv_text_deinit(&s.text);
    adv_classic_deinit(&s.classic);
    s = (struct state){ 0 };
}

const adv_demo adv_demo_texture_tiles = {
    .name = "texture_tiles",
    .section = "5.1.1",
    .title = "Filtering",
    .summary = "A texture through tiles: with borders seamless like one texture, without "
               "borders the tile edges show.",
    .params = params,
    .param_count = P_COUNT,
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
