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
    [P_REPEAT] = { "repeat", "texture repeats per 8 units of ground (the eye is 0.5 above it)", ADV_PARAM_INT, 3, 1, 8,
                   1, NULL },
    [P_INSET] = { "inset", "level shown in each panel's corner, 16 x 16 texels magnified "
                  "(0: none)", ADV_PARAM_INT, 2, 0, 6, 1, NULL },
};

enum { TEX_SIZE = 512, WAYS = 6 };

static const char* const way_names[WAYS] = {
    "no mipmaps", "box (CPU)", "linear (CPU)", "cubic (CPU)", "course: GPU draws",
    "glGenerateMipmap",
};

static struct state {
    adv_classic classic;
    adv_classic_state st;
    adv_gl_mesh plane, square;
    adv_text text;
    adv_gpu_mipmap gpu;
    GLuint textures[WAYS];
    adv_texture_loader cpu[3];
    int spacing;
    bool srgb;
    GLuint srgb_fbo, srgb_color, srgb_depth; /* the sRGB panel framebuffer (srgb on) */
    int srgb_width, srgb_height;
} s;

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

/* Level 0 alone, in the linear or sRGB format the GPU ways then build on. */
static GLuint level0_texture(const adv_image* img, bool srgb)
{
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, TEX_SIZE, TEX_SIZE, 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, img->pixels);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, 0);
    return tex;
}

static void use_all_levels(GLuint tex)
{
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1000);
    glBindTexture(GL_TEXTURE_2D, 0);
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
    glDeleteTextures(1, &s.textures[0]);
    glDeleteTextures(1, &s.textures[4]);
    glDeleteTextures(1, &s.textures[5]);
    for (int i = 0; i < WAYS; i++)
        s.textures[i] = 0;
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
        s.textures[1 + i] = s.cpu[i].texture.id;
    }
    if (r == ADV_OK) {
        s.textures[0] = level0_texture(&img, srgb);
        s.textures[4] = level0_texture(&img, srgb);
        s.textures[5] = level0_texture(&img, srgb);
        r = adv_gpu_mipmap_draw(&s.gpu, s.textures[4], NULL);
    }
    if (r == ADV_OK)
        r = adv_gl_generate_mipmap(s.textures[5]);
    use_all_levels(s.textures[4]);
    use_all_levels(s.textures[5]);
    adv_image_deinit(&img);
    return r;
}

/* ---- the sRGB framebuffer ------------------------------------------------------------------ */

static void release_srgb_target(void)
{
    if (s.srgb_fbo)
        glDeleteFramebuffers(1, &s.srgb_fbo);
    if (s.srgb_color)
        glDeleteTextures(1, &s.srgb_color);
    if (s.srgb_depth)
        glDeleteRenderbuffers(1, &s.srgb_depth);
    s.srgb_fbo = s.srgb_color = s.srgb_depth = 0;
}

/* An SRGB8_ALPHA8 colour buffer the size of the output, so that linear results are encoded
 * on the write (GL_FRAMEBUFFER_SRGB) as a display expects. */
static void ensure_srgb_target(const adv_demo_ctx* ctx)
{
    if (s.srgb_fbo && s.srgb_width == ctx->width && s.srgb_height == ctx->height)
        return;
    release_srgb_target();
    s.srgb_width = ctx->width, s.srgb_height = ctx->height;
    glGenTextures(1, &s.srgb_color);
    glBindTexture(GL_TEXTURE_2D, s.srgb_color);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, ctx->width, ctx->height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenRenderbuffers(1, &s.srgb_depth);
    glBindRenderbuffer(GL_RENDERBUFFER, s.srgb_depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, ctx->width, ctx->height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glGenFramebuffers(1, &s.srgb_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, s.srgb_fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, s.srgb_color, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              s.srgb_depth);
    glBindFramebuffer(GL_FRAMEBUFFER, ctx->fbo);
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
    adv_result r = adv_gl_mesh_init(&s.plane, &(adv_gl_mesh_desc){
        .positions = pos, .texcoords = uv, .vertex_count = 4, .indices = idx, .index_count = 6,
        .label = "mipmap_filters plane" });
    if (r == ADV_OK)
        r = adv_gl_mesh_init(&s.square, &(adv_gl_mesh_desc){
            .positions = square, .texcoords = square_uv, .vertex_count = 4, .indices = idx,
            .index_count = 6, .label = "mipmap_filters square" });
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

/* Level `level` of texture i alone (BASE_LEVEL = MAX_LEVEL = level, nearest filters), its
 * corner of 16 x 16 texels filling a square; the texture's own settings are put back. */
static void draw_level(int i, int level, float aspect)
{
    GLuint tex = s.textures[i];
    adv_texture_lod saved, only;
    adv_texture_lod_get(GL_TEXTURE_2D, tex, &saved);
    only = saved;
    only.base_level = only.max_level = level;
    adv_texture_lod_set(GL_TEXTURE_2D, tex, &only);
    GLint min = 0, mag = 0;
    glBindTexture(GL_TEXTURE_2D, tex);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &min);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &mag);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    float size = (float)(TEX_SIZE >> level), window = size < 16 ? 1.0f : 16.0f / size;
    float hx = aspect > 1 ? aspect : 1, hy = aspect > 1 ? 1 : 1 / aspect;
    glm_ortho(-hx, hx, -hy, hy, -1, 1, s.st.projection);
    glm_mat4_identity(s.st.modelview);
    glm_scale_make(s.st.texture_matrix, (vec3){ window, window, 1.0f });
    s.st.texture = tex;
    adv_classic_draw(&s.classic, &s.st, &s.square);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mag);
    glBindTexture(GL_TEXTURE_2D, 0);
    adv_texture_lod_set(GL_TEXTURE_2D, tex, &saved);
}

/* Level `level` of way i in a framed square at the top right of the current panel. */
static void draw_inset(int i, int level)
{
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    int side = (int)fminf(0.45f * (float)vp[2], 0.4f * (float)vp[3]);
    int x = vp[0] + vp[2] - side - 4, y = vp[1] + vp[3] - side - 4;
    glViewport(x - 1, y - 1, side + 2, side + 2);
    glScissor(x - 1, y - 1, side + 2, side + 2);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glViewport(x, y, side, side);
    glScissor(x, y, side, side);
    draw_level(i, level, 1.0f);
    glViewport(vp[0], vp[1], vp[2], vp[3]);
    glScissor(vp[0], vp[1], vp[2], vp[3]);
}

/* A display colour as the framebuffer wants it: decoded to linear when it encodes (srgb). */
static float shade(float c)
{
    return s.srgb ? powf((c + 0.055f) / 1.055f, 2.4f) : c;
}

static void draw_panel(adv_demo_ctx* ctx, int i, int cols, int rows)
{
    float aspect = adv_demo_panel(ctx, i % cols, i / cols, cols, rows, 4).aspect;
    glClearColor(shade(0.45f), shade(0.55f), shade(0.7f), 1.0f); /* sky */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    set_view(ctx, aspect);
    s.st.texture = s.textures[i];
    adv_classic_draw(&s.classic, &s.st, &s.plane);
    int inset = adv_demo_param_int(ctx, P_INSET);
    if (inset > 0 && i > 0) /* "no mipmaps" has level 0 only */
        draw_inset(i, inset);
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
    if (srgb) {
        ensure_srgb_target(ctx);
        glBindFramebuffer(GL_FRAMEBUFFER, s.srgb_fbo);
        glEnable(GL_FRAMEBUFFER_SRGB);
    }
    glClearColor(shade(0.1f), shade(0.1f), shade(0.11f), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int i = 0; i < WAYS; i++)
        draw_panel(ctx, i, cols, rows);
    adv_demo_panels_end(ctx);
    if (srgb) {
        /* Copy the encoded bytes as they are (no conversion with GL_FRAMEBUFFER_SRGB off). */
        glDisable(GL_FRAMEBUFFER_SRGB);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, s.srgb_fbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ctx->fbo);
        glBlitFramebuffer(0, 0, ctx->width, ctx->height, 0, 0, ctx->width, ctx->height,
                          GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, ctx->fbo);
    }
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
    release_srgb_target();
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
