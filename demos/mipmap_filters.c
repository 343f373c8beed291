/* mipmap_filters: a texture of thin lines on a ground plane seen at a grazing angle, once per
 * way of making its mipmaps (course 5.2): none (GL_LINEAR on level 0 alone: the distance
 * shimmers into moire), the CPU box, linear and cubic filters of advgl/mipmap.h, the course's
 * GPU way (each level drawn from the one before at half size) and glGenerateMipmap. The
 * mipmapped panels turn the far lines into an even grey instead. How each filter blurs shows in
 * the inset: 16 x 16 texels of one level (2 by default: lines every 2 texels) magnified, the
 * box a crisp two-texel check, the linear and cubic filters softer. With srgb on, texels are
 * sRGB-encoded, filtered in linear light, and the panels drawn into an sRGB framebuffer, so
 * the far grey has the brightness of the lines' average light. */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/mipmap_gl.h>
#include <advgl/mipmap.h>
#include <advgl/text.h>
#include <advgl/texture_lod.h>

#include <math.h>
#include <stdio.h>

enum { P_ANGLE, P_SPACING, P_SRGB, P_REPEAT, P_INSET, P_COUNT };

static const adv_param params[P_COUNT] = {
    [P_ANGLE] = { "angle", "view angle above the plane (degrees)", ADV_PARAM_FLOAT, 6, 1, 45, 1,
                  NULL },
    [P_SPACING] = { "spacing", "texels between the 1-texel lines", ADV_PARAM_INT, 8, 2, 64, 1,
                    NULL },
    [P_SRGB] = { "srgb", "sRGB texels, filtered in linear light", ADV_PARAM_BOOL, 0, 0, 1, 1,
                 NULL },
    [P_REPEAT] = { "repeat", "texture repeats per 8 units of ground (the eye is 0.5 above it)",
                   ADV_PARAM_INT, 3, 1, 8, 1, NULL },
    [P_INSET] = { "inset",
                  "level shown in each panel's corner, 16 x 16 texels magnified "
                  "(0: none)",
                  ADV_PARAM_INT, 2, 0, 6, 1, NULL },
};

enum { TEX_SIZE = 512, WAYS = 6 };

static const char* const way_names[WAYS] = {
    "no mipmaps",  "box (CPU)",         "linear (CPU)",
    "cubic (CPU)", "course: GPU draws", "glGenerateMipmap",
};

static struct state {
    adv_classic classic;
    adv_classic_state st;
    adv_gl_mesh plane, square;
    adv_text text;
    adv_gpu_mipmap gpu;
    const adv_texture* ways[WAYS]; /* the texture of each way, in way_names' order */
    adv_texture level0_only, gpu_drawn, generated; /* ways 0, 4 and 5 */
    adv_texture_loader cpu[3];                     /* ways 1-3 */
    int spacing;
    bool srgb;
    adv_target srgb_target; /* the sRGB panel framebuffer (srgb on) */
} s;

static const adv_texture_filter trilinear = { GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR };

/* ---- the texture --------------------------------------------------------------------------- */

/* White 1-texel lines every `spacing` texels both ways on a dark blue ground. */
static adv_result make_lines(adv_image* img, int spacing)
{
    adv_result r = adv_image_init(img, TEX_SIZE, TEX_SIZE, 4, ADV_PIXEL_U8, NULL);
    for (uint32_t y = 0; r == ADV_OK && y < TEX_SIZE; y++)
        for (uint32_t x = 0; x < TEX_SIZE; x++) {
            uint8_t* p = adv_image_row_u8(img, y) + 4 * x;
            bool line = x % (uint32_t)spacing == 0 || y % (uint32_t)spacing == 0;
            p[0] = line ? 255 : 20, p[1] = line ? 255 : 30, p[2] = line ? 255 : 70, p[3] = 255;
        }
    return r;
}

/* A CPU-filtered chain, loaded whole through the LOD loader. */
static adv_result cpu_texture(adv_texture_loader* l, const adv_image* img, adv_mip_filter f,
                              bool srgb)
{
    adv_mip_chain chain = { 0 };
    adv_result r = adv_mip_generate(&chain, img, &(adv_mip_desc){ .filter = f, .srgb = srgb });
    if (r == ADV_OK)
        r = adv_texture_loader_init(l, &chain, &(adv_texture_loader_desc){ .srgb = srgb });
    if (r == ADV_OK)
        adv_texture_loader_finish(l);
    adv_mip_chain_deinit(&chain);
    return r;
}

static void release_textures(void)
{
    for (int i = 0; i < 3; i++)
        adv_texture_loader_deinit(&s.cpu[i]);
    adv_texture_deinit(&s.level0_only);
    adv_texture_deinit(&s.gpu_drawn);
    adv_texture_deinit(&s.generated);
    for (int i = 0; i < WAYS; i++)
        s.ways[i] = NULL;
}

/* Level 0 alone (GL_LINEAR), linear or sRGB as the CPU chains are; the GPU ways build on it. */
static adv_result level0_texture(adv_texture* t, const adv_image* img, bool srgb)
{
    return adv_texture_init(t, img, &(adv_texture_desc){ .srgb = srgb, .label = "level 0" });
}

static adv_result make_textures(int spacing, bool srgb)
{
    release_textures();
    s.spacing = spacing;
    s.srgb = srgb;
    adv_image img = { 0 };
    adv_result r = make_lines(&img, spacing);
    const adv_mip_filter filters[3] = { ADV_MIP_FILTER_BOX, ADV_MIP_FILTER_LINEAR,
                                        ADV_MIP_FILTER_CUBIC };
    for (int i = 0; i < 3 && r == ADV_OK; i++) {
        r = cpu_texture(&s.cpu[i], &img, filters[i], srgb);
        s.ways[1 + i] = &s.cpu[i].texture;
    }
    if (r == ADV_OK)
        r = level0_texture(&s.level0_only, &img, srgb);
    if (r == ADV_OK)
        r = level0_texture(&s.gpu_drawn, &img, srgb);
    if (r == ADV_OK)
        r = level0_texture(&s.generated, &img, srgb);
    if (r == ADV_OK)
        r = adv_gpu_mipmap_draw_texture(&s.gpu, &s.gpu_drawn, NULL);
    if (r == ADV_OK)
        r = adv_gl_generate_mipmap(s.generated.id);
    if (r == ADV_OK) {
        adv_texture_filter_set(&s.gpu_drawn, trilinear);
        adv_texture_filter_set(&s.generated, trilinear);
    }
    s.ways[0] = &s.level0_only, s.ways[4] = &s.gpu_drawn, s.ways[5] = &s.generated;
    adv_image_deinit(&img);
    return r;
}

/* ---- the sRGB framebuffer ------------------------------------------------------------------ */

/* An sRGB target the size of the output, so that linear results are encoded on the write as
 * a display expects (adv_target_bind turns GL_FRAMEBUFFER_SRGB on for it). */
static adv_result ensure_srgb_target(const adv_demo_ctx* ctx)
{
    if (s.srgb_target.fbo && s.srgb_target.width == ctx->width &&
        s.srgb_target.height == ctx->height)
        return ADV_OK;
    adv_target_deinit(&s.srgb_target);
    return adv_target_init(
        &s.srgb_target,
        &(adv_target_desc){ .width = ctx->width, .height = ctx->height, .srgb = true });
}

/* ---- drawing ------------------------------------------------------------------------------- */

/* The ground: 40 x 80 units in front of the eye, one texture repeat per 8 units (the texture
 * matrix multiplies that by `repeat`). */
static adv_result make_plane(void)
{
    const float pos[] = { -20, 0, 0, 20, 0, 0, 20, 0, -80, -20, 0, -80 };
    const float uv[] = { 0, 0, 5, 0, 5, 10, 0, 10 };
    const uint32_t idx[] = { 0, 1, 2, 0, 2, 3 };
    const float square[] = { -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0 };
    const float square_uv[] = { 0, 0, 1, 0, 1, 1, 0, 1 };
    adv_result r =
        adv_gl_mesh_init(&s.plane, &(adv_gl_mesh_desc){ .positions = pos,
                                                        .texcoords = uv,
                                                        .vertex_count = 4,
                                                        .indices = idx,
                                                        .index_count = 6,
                                                        .label = "mipmap_filters plane" });
    if (r == ADV_OK)
        r = adv_gl_mesh_init(&s.square, &(adv_gl_mesh_desc){ .positions = square,
                                                             .texcoords = square_uv,
                                                             .vertex_count = 4,
                                                             .indices = idx,
                                                             .index_count = 6,
                                                             .label = "mipmap_filters square" });
    return r;
}

/* The eye 0.5 above the plane, looking down by `angle` degrees. */
static void set_view(adv_demo_ctx* ctx, float aspect)
{
    float angle = adv_demo_param_float(ctx, P_ANGLE);
    float repeat = (float)adv_demo_param_int(ctx, P_REPEAT);
    glm_perspective(glm_rad(40.0f), aspect, 0.05f, 200.0f, s.st.projection);
    glm_mat4_identity(s.st.modelview);
    glm_rotate_x(s.st.modelview, glm_rad(angle), s.st.modelview);
    glm_translate(s.st.modelview, (vec3){ 0.0f, -0.5f, -0.5f });
    glm_scale_make(s.st.texture_matrix, (vec3){ repeat, repeat, 1.0f });
}

/* Level `level` of way i alone (BASE_LEVEL = MAX_LEVEL = level, nearest filters), its
 * corner of 16 x 16 texels filling a square; the texture's own settings are put back. */
static void draw_level(int i, int level, float aspect)
{
    const adv_texture* tex = s.ways[i];
    adv_texture_lod saved, only;
    adv_texture_lod_get(&saved, GL_TEXTURE_2D, tex->id);
    only = saved;
    only.base_level = only.max_level = level;
    adv_texture_lod_set(GL_TEXTURE_2D, tex->id, &only);
    adv_texture_filter filter = adv_texture_filter_get(tex);
    adv_texture_filter_set(tex, (adv_texture_filter){ GL_NEAREST, GL_NEAREST });
    float size = (float)(TEX_SIZE >> level), window = size < 16 ? 1.0f : 16.0f / size;
    float hx = aspect > 1 ? aspect : 1, hy = aspect > 1 ? 1 : 1 / aspect;
    glm_ortho(-hx, hx, -hy, hy, -1, 1, s.st.projection);
    glm_mat4_identity(s.st.modelview);
    glm_scale_make(s.st.texture_matrix, (vec3){ window, window, 1.0f });
    s.st.texture = tex->id;
    adv_classic_draw(&s.classic, &s.st, &s.square);
    adv_texture_filter_set(tex, filter);
    adv_texture_lod_set(GL_TEXTURE_2D, tex->id, &saved);
}

/* Level `level` of way i in a framed square at the top right of panel p. */
static void draw_inset(const adv_panel* p, int i, int level)
{
    int side = (int)fminf(0.45f * (float)p->width, 0.4f * (float)p->height);
    if (side < 1)
        return;
    int x = p->x + p->width - side - 4, y = p->y + p->height - side - 4;
    adv_demo_panel_set(&(adv_panel){ x - 1, y - 1, side + 2, side + 2, 1.0f });
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    adv_demo_panel_set(&(adv_panel){ x, y, side, side, 1.0f });
    draw_level(i, level, 1.0f);
    adv_demo_panel_set(p);
}

/* A display colour as the framebuffer wants it: decoded to linear when it encodes (srgb). */
static float shade(float c) { return s.srgb ? powf((c + 0.055f) / 1.055f, 2.4f) : c; }

static void draw_panel(adv_demo_ctx* ctx, int i, int cols, int rows)
{
    adv_panel p = adv_demo_panel(ctx, i % cols, i / cols, cols, rows, 4);
    glClearColor(shade(0.45f), shade(0.55f), shade(0.7f), 1.0f); /* sky */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    set_view(ctx, p.aspect);
    s.st.texture = s.ways[i]->id;
    adv_classic_draw(&s.classic, &s.st, &s.plane);
    int inset = adv_demo_param_int(ctx, P_INSET);
    if (inset > 0 && i > 0) /* "no mipmaps" has level 0 only */
        draw_inset(&p, i, inset);
}

static void draw_labels(adv_demo_ctx* ctx, int cols, int rows)
{
    for (int i = 0; i < WAYS; i++) {
        adv_demo_panel(ctx, i % cols, i / cols, cols, rows, 4);
        adv_text_draw(&s.text, 4, 4, way_names[i], &(adv_text_style){ .scale = 1 });
    }
    /* The set-up, in the sky of the first panel: the only one without an inset. */
    char buf[128];
    int level = adv_demo_param_int(ctx, P_INSET);
    int n = snprintf(buf, sizeof buf, "1-texel lines every %d\n%s", s.spacing,
                     s.srgb ? "sRGB (linear light)" : "linear values");
    if (level > 0)
        snprintf(buf + n, sizeof buf - (size_t)n, "\ninsets: level %d, 16x16", level);
    adv_demo_panel(ctx, 0, 0, cols, rows, 4);
    adv_text_draw(&s.text, 4, 18, buf, &(adv_text_style){ .scale = 1 });
    adv_demo_panels_end(ctx);
}

static void frame(adv_demo_ctx* ctx)
{
    int spacing = adv_demo_param_int(ctx, P_SPACING);
    bool srgb = adv_demo_param_bool(ctx, P_SRGB);
    if (spacing != s.spacing || srgb != s.srgb)
        make_textures(spacing, srgb);
    int cols = ctx->width >= ctx->height ? 3 : 2, rows = WAYS / cols;
    bool encode = srgb && ensure_srgb_target(ctx) == ADV_OK;
    if (encode)
        adv_target_bind(&s.srgb_target);
    glClearColor(shade(0.1f), shade(0.1f), shade(0.11f), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int i = 0; i < WAYS; i++)
        draw_panel(ctx, i, cols, rows);
    adv_demo_panels_end(ctx);
    if (encode) /* the encoded bytes as they are, into the output; it stays bound */
        adv_target_blit(ctx->fbo, &s.srgb_target);
    draw_labels(ctx, cols, rows);
}

static adv_result init(adv_demo_ctx* ctx)
{
    adv_classic_init(&s.classic);
    adv_classic_state_default(&s.st);
    s.st.texture_target = ADV_TEXTURE_2D;
    s.st.texenv = ADV_TEXENV_REPLACE;
    s.spacing = 0;
    adv_result r = make_plane();
    if (r == ADV_OK)
        r = adv_text_init(&s.text);
    if (r == ADV_OK)
        r = adv_gpu_mipmap_init(&s.gpu);
    if (r == ADV_OK)
        r = make_textures(adv_demo_param_int(ctx, P_SPACING), adv_demo_param_bool(ctx, P_SRGB));
    return r;
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    release_textures();
    adv_target_deinit(&s.srgb_target);
    adv_gpu_mipmap_deinit(&s.gpu);
    adv_text_deinit(&s.text);
    adv_gl_mesh_deinit(&s.plane);
    adv_gl_mesh_deinit(&s.square);
    adv_classic_deinit(&s.classic);
    s = (struct state){ 0 };
}

const adv_demo adv_demo_mipmap_filters = {
    .name = "mipmap_filters",
    .section = "5.2",
    .title = "Mipmap Generation",
    .summary = "Thin lines on a plane at a grazing angle: no mipmaps (moire), the CPU box, "
               "linear and cubic filters, the course's GPU draws, glGenerateMipmap.",
    .params = params,
    .param_count = P_COUNT,
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
