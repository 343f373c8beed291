/* text: texture-mapped text (course 5.8). Left: a paragraph in DejaVu Sans laid on a tilted
 * board over a checkered floor, seen in perspective, drawn from the glyph atlas (coverage or
 * SDF, a parameter) with the font's advances and kerning. Top right: the atlas itself, every
 * glyph rendered once by FreeType and packed into one texture. Bottom right: one glyph
 * magnified 16x from the coverage atlas (blurred: its texel ramp is magnified too) and from
 * the SDF atlas (an edge one screen pixel wide). The technique is advgl/font.h (atlas) and
 * advgl/font_gl.h (drawing). */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/font.h>
#include <advgl/font_gl.h>
#include <advgl/shapes_gl.h>
#include <advgl/text.h>

#include <stdio.h>
#include <string.h>

#include "props.h"

enum { P_MODE, P_SIZE, P_MAGNIFY, P_GLYPH, P_COUNT };
enum { MODE_COVERAGE, MODE_SDF };

static const char* const mode_choices[] = { "coverage", "sdf", NULL };
static const char* const glyph_choices[] = { "g", "R", "&", NULL };

static const adv_param params[P_COUNT] = {
    [P_MODE] = { "mode", "the paragraph's atlas: coverage (FreeType's anti-aliasing) or signed "
                 "distance field", ADV_PARAM_CHOICE, MODE_SDF, 0, 0, 0, mode_choices },
    [P_SIZE] = { "size", "font size of the atlases in pixels per em", ADV_PARAM_INT, 24, 8, 48,
                 1, NULL },
    [P_MAGNIFY] = { "magnify", "magnification of the glyph at the bottom right", ADV_PARAM_FLOAT,
                    12.0f, 2.0f, 32.0f, 1.0f, NULL },
    [P_GLYPH] = { "glyph", "the magnified glyph", ADV_PARAM_CHOICE, 0, 0, 0, 0, glyph_choices },
};

static const char paragraph[] =
    "Texture-mapped text: every glyph of a font is\n"
    "rendered once into an atlas, and a string becomes\n"
    "a row of quads, each picking its glyph's texels.\n"
    "Advances and kerning come from the font itself:\n"
    "AVATAR, To, Wa, Ty, r. \xe2\x80\x94 UTF-8 too: \xc3\xa9t\xc3\xa9, \xce\xbb, \xce\xa3, \xc2\xb5m.\n"
    "Distance-field glyphs stay sharp when magnified.";

static struct state {
    adv_classic classic;
    adv_classic_state st;
    demo_prop_meshes props;
    adv_gl_mesh square;
    adv_glyph_atlas atlas[2]; /* the paragraph's: coverage, SDF */
    adv_font_gl gl[2];
    adv_glyph_atlas small[2]; /* MAGNIFIED px, for the magnified glyph */
    adv_font_gl small_gl[2];
    int size;                 /* of the atlases made */
    adv_text text;
} s;

enum { MAGNIFIED = 12 }; /* px: at 12x the glyph fills its panel */

static void release_atlases(void)
{
    for (int i = 0; i < 2; i++) {
        adv_font_gl_deinit(&s.gl[i]);
        adv_glyph_atlas_deinit(&s.atlas[i]);
    }
    s.size = 0;
}

/* The code points of text (each once, up to capacity): an atlas needs only those it draws. */
static size_t codepoints_of(uint32_t* dst, size_t capacity, const char* text)
{
    size_t n = 0, length = strlen(text);
    for (size_t pos = 0; pos < length;) {
        uint32_t c = adv_utf8_decode(text, length, &pos);
        bool seen = c == '\n';
        for (size_t i = 0; i < n && !seen; i++)
            seen = dst[i] == c;
        if (!seen && n < capacity)
            dst[n++] = c;
    }
    return n;
}

/* Coverage and SDF atlases of what the demo draws (the paragraph, the glyph choices) at size
 * px: the SDF glyphs take FreeType about 1 ms each, so not the default few hundred. */
static adv_result make_pair(adv_glyph_atlas atlas[2], adv_font_gl gl[2], uint32_t size)
{
    uint32_t cps[128];
    size_t n = codepoints_of(cps, 120, paragraph);
    for (size_t i = 0; glyph_choices[i]; i++)
        n += codepoints_of(cps + n, 1, glyph_choices[i]);
    adv_font* font = NULL;
    adv_result r = adv_font_create(&font, &(adv_font_desc){ .pixel_size = size });
    for (int i = 0; i < 2 && r == ADV_OK; i++) {
        r = adv_font_atlas_init(&atlas[i], font,
                                &(adv_font_atlas_desc){ .mode = i ? ADV_GLYPH_SDF
                                                                  : ADV_GLYPH_COVERAGE,
                                                        .codepoints = cps,
                                                        .codepoint_count = n });
        if (r == ADV_OK)
            r = adv_font_gl_init(&gl[i], &atlas[i]);
    }
    adv_font_destroy(font);
    return r;
}

/* Both atlases at the size asked for (made again when it changes). */
static adv_result fit_atlases(const adv_demo_ctx* ctx)
{
    int size = adv_demo_param_int(ctx, P_SIZE);
    if (size == s.size)
        return ADV_OK;
    release_atlases();
    adv_result r = make_pair(s.atlas, s.gl, (uint32_t)size);
    if (r != ADV_OK)
        release_atlases();
    else
        s.size = size;
    return r;
}

static adv_result init(adv_demo_ctx* ctx)
{
    adv_classic_state_default(&s.st);
    s.st.lights[0].enabled = true;
    adv_result r = adv_classic_init(&s.classic);
    if (r == ADV_OK)
        r = demo_prop_meshes_init(&s.props, "text floor");
    if (r == ADV_OK)
        r = adv_gl_mesh_init_square(&s.square, 1.0f);
    if (r == ADV_OK)
        r = adv_text_init(&s.text);
    if (r == ADV_OK)
        r = make_pair(s.small, s.small_gl, MAGNIFIED);
    if (r == ADV_OK)
        r = fit_atlases(ctx);
    return r;
}

/* The paragraph on a board standing tilted back on the floor, in the left panel. */
static void draw_scene(const adv_demo_ctx* ctx, const adv_panel* p, int mode)
{
    glClearColor(0.55f, 0.62f, 0.72f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    mat4 proj;
    glm_perspective(glm_rad(ctx->demo->camera.fovy), p->aspect, ctx->demo->camera.near_plane,
                    ctx->demo->camera.far_plane, proj);
    glEnable(GL_DEPTH_TEST);
    glm_mat4_copy(proj, s.st.projection);
    glm_mat4_identity(s.st.texture_matrix);
    adv_classic_set_light_position(&s.st, 0, (float[4]){ 0.4f, 1.0f, 0.7f, 0 }, (vec4*)ctx->view);
    demo_draw_floor(&s.classic, &s.st, &s.props.floor, s.props.checker.id, (vec4*)ctx->view,
                    (const float[3]){ 0, 0, 0 }, 10);
    /* Layout pixels to world: the paragraph's box centred, 4 world units wide, standing on the
     * floor and leaning back 35 degrees. */
    const adv_glyph_atlas* a = &s.atlas[mode];
    adv_text_extent e;
    adv_glyph_layout_build(NULL, 0, a, paragraph, SIZE_MAX, &e);
    float w = (float)e.width / 64.0f, h = (float)e.height / 64.0f, k = 4.6f / w;
    mat4 model, mvp;
    glm_mat4_identity(model);
    glm_translate(model, (vec3){ 0, 0.05f, 0.6f });
    glm_rotate_x(model, glm_rad(-35.0f), model);
    glm_scale(model, (vec3){ k, k, k });
    glm_translate(model, (vec3){ -0.5f * w, h - (float)a->ascender / 64.0f + 4.0f, 0 });
    glm_mat4_mul((vec4*)ctx->view, model, mvp);
    glm_mat4_mul(proj, mvp, mvp);
    adv_font_gl_draw(&s.gl[mode], (const float*)mvp, paragraph,
                     &(adv_font_gl_style){ .color = { 0.05f, 0.05f, 0.12f, 1 },
                                           .background = { 1, 0.97f, 0.88f, 0.92f },
                                           .box = { -12, -h + (float)a->ascender / 64.0f - 12,
                                                    w + 12, (float)a->ascender / 64.0f + 12 },
                                           .depth_test = true });
    glDisable(GL_DEPTH_TEST);
}

/* The coverage atlas image, its aspect kept, in panel p. */
static void draw_atlas(const adv_panel* p)
{
    glClearColor(0.08f, 0.08f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    const adv_image* img = &s.atlas[MODE_COVERAGE].image;
    float ia = (float)img->width / (float)img->height;
    adv_classic_state st;
    adv_classic_state_default(&st);
    st.texture_target = ADV_TEXTURE_2D;
    st.texture = s.gl[MODE_COVERAGE].texture.id;
    st.texenv = ADV_TEXENV_REPLACE;
    /* The square spans clip -1..1; scale it to the image's aspect inside the panel, 80%, and
     * flip t (the image's top row is t = 0). */
    float sx = 0.8f, sy = 0.8f;
    if (ia > p->aspect)
        sy *= p->aspect / ia;
    else
        sx *= ia / p->aspect;
    glm_scale_make(st.projection, (vec3){ sx, -sy, 1 });
    st.projection[3][1] = -0.12f; /* below the label */
    adv_classic_draw(&s.classic, &st, &s.square);
}

/* One glyph of the MAGNIFIED px atlas `mode` magnified mag times, centred in panel p. */
static void draw_magnified(const adv_panel* p, int mode, const char* glyph, float mag)
{
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    const adv_glyph_atlas* a = &s.small[mode];
    const adv_glyph* g = adv_glyph_atlas_find(a, (unsigned char)glyph[0]);
    /* The glyph's bitmap centred (an SDF's has the spread's margin all round, so the centre
     * is the same). */
    float cx = (float)g->left + 0.5f * (float)g->w, cy = (float)g->top - 0.5f * (float)g->h;
    float sx = 2.0f * mag / (float)p->width, sy = 2.0f * mag / (float)p->height;
    const float m[16] = { sx, 0, 0, 0, 0, sy, 0, 0, 0, 0, 1, 0, -cx * sx, -cy * sy, 0, 1 };
    adv_font_gl_draw(&s.small_gl[mode], m, glyph, &(adv_font_gl_style){ .color = { 0, 0, 0, 1 } });
}

/* The small panels' labels: scale 1, white on translucent black. */
#define SMALL_LABEL (&(adv_text_style){ .scale = 1, .background = { 0, 0, 0, 0.6f } })

static void frame(adv_demo_ctx* ctx)
{
    adv_result r = fit_atlases(ctx);
    if (r != ADV_OK) {
        adv_logf(ADV_LOG_ERROR, "text: %s", adv_result_string(r));
        return;
    }
    int mode = adv_demo_param_choice(ctx, P_MODE);
    float mag = adv_demo_param_float(ctx, P_MAGNIFY);
    const char* glyph = glyph_choices[adv_demo_param_choice(ctx, P_GLYPH)];
    glBindFramebuffer(GL_FRAMEBUFFER, ctx->fbo);
    /* A 3 x 3 grid: the scene over the top two rows; the atlas and the two magnified glyphs
     * in the bottom row. */
    adv_panel top_left = adv_demo_panel(ctx, 0, 0, 3, 3, 2);
    adv_panel mid_right = adv_demo_panel(ctx, 2, 1, 3, 3, 2);
    adv_panel scene = { top_left.x, mid_right.y, mid_right.x + mid_right.width - top_left.x,
                        top_left.y + top_left.height - mid_right.y, 0 };
    scene.aspect = (float)scene.width / (float)scene.height;
    adv_demo_panel_set(&scene);
    draw_scene(ctx, &scene, mode);
    char label[96];
    snprintf(label, sizeof label, "DejaVu Sans %d px from the %s atlas", s.size,
             mode == MODE_SDF ? "SDF" : "coverage");
    adv_text_draw(&s.text, 6, 6, label, NULL);

    adv_panel atlas = adv_demo_panel(ctx, 0, 2, 3, 3, 2);
    draw_atlas(&atlas);
    snprintf(label, sizeof label, "atlas %ux%u\n%zu glyphs", s.atlas[0].image.width,
             s.atlas[0].image.height, s.atlas[0].glyph_count);
    adv_text_draw(&s.text, 4, 4, label, SMALL_LABEL);
    for (int i = 0; i < 2; i++) {
        adv_panel p = adv_demo_panel(ctx, 1 + i, 2, 3, 3, 2);
        draw_magnified(&p, i, glyph, mag);
        snprintf(label, sizeof label, "%s %d px, %gx", i ? "SDF" : "coverage", MAGNIFIED,
                 (double)mag);
        adv_text_draw(&s.text, 4, 4, label, SMALL_LABEL);
    }
    adv_demo_panels_end(ctx);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_text_deinit(&s.text);
    release_atlases();
    for (int i = 0; i < 2; i++) {
        adv_font_gl_deinit(&s.small_gl[i]);
        adv_glyph_atlas_deinit(&s.small[i]);
    }
    adv_gl_mesh_deinit(&s.square);
    demo_prop_meshes_deinit(&s.props);
    adv_classic_deinit(&s.classic);
}

const adv_demo adv_demo_text = {
    .name = "text",
    .section = "5.8",
    .title = "Texture-Mapped Text",
    .summary = "A paragraph in DejaVu Sans (FreeType, with its advances and kerning) on a board "
               "in perspective, drawn from a glyph atlas; the atlas; a glyph at 16x from the "
               "coverage atlas (blurred) and the signed-distance-field atlas (sharp).",
    .params = params,
    .param_count = P_COUNT,
    .camera = { .fovy = 40.0f,
                .near_plane = 0.2f,
                .far_plane = 60.0f,
                .orbit = { .yaw = 18.0f,
                           .pitch = 22.0f,
                           .distance = 6.5f,
                           .target = { 0.0f, 0.9f, 0.0f } } },
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
