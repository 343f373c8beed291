/* anisotropic: anisotropic texture filtering (course 5.4). A runway seen at a grazing angle in
 * four panels: the texture without mipmaps (the transverse bars and grooves shimmer into
 * moire), isotropic trilinear mipmaps (the lengthwise grooves and edge lines blur away in the
 * distance), the course's method (a rip-map image chosen per polygon through the texture
 * matrix: sharp across, filtered along), and the GL_EXT_texture_filter_anisotropic extension.
 * With show_choices on, the course's panel is tinted by the image each polygon chose: hue by
 * the s:t reduction ratio, brightness by the reduction along s. */
#include <advgl/anisotropic_gl.h>
#include <advgl/demo.h>
#include <advgl/text.h>

#include <stdio.h>
#include <string.h>

enum { P_HEIGHT, P_MAX_ANISO, P_PER_REPEAT, P_RATIO, P_FILTER, P_CHOICES, P_COUNT };

static const char* const filters[] = { "box", "linear", "cubic", NULL };

static const adv_param params[P_COUNT] = {
    [P_HEIGHT] = { "height", "eye height above the runway (lower: a more grazing angle)",
                   ADV_PARAM_FLOAT, 0.35f, 0.05f, 2.0f, 0.05f, NULL },
    [P_MAX_ANISO] = { "max_anisotropy", "GL_TEXTURE_MAX_ANISOTROPY of the extension's panel",
                      ADV_PARAM_INT, 16, 1, 16, 1, NULL },
    [P_PER_REPEAT] = { "polygons",
                       "polygons per texture repeat along the runway (the course "
                       "chooses one image per polygon)",
                       ADV_PARAM_INT, 4, 1, 8, 1, NULL },
    [P_RATIO] = { "max_ratio",
                  "largest s:t reduction ratio of the course's choice, as log2 "
                  "(0: no limit)",
                  ADV_PARAM_INT, 0, 0, 7, 1, NULL },
    [P_FILTER] = { "filter", "filter of the rip-map images", ADV_PARAM_CHOICE, 0, 0, 2, 1,
                   filters },
    [P_CHOICES] = { "show_choices", "tint the course's panel by the image each polygon chose",
                    ADV_PARAM_BOOL, 0, 0, 1, 1, NULL },
};

enum { TEX = 128, REPEATS = 40 };

static struct state {
    adv_classic classic;
    adv_text text;
    adv_texture plain, mipmapped, extension;
    adv_aniso_gl set;
    adv_aniso_mesh runway;
    adv_gl_mesh tint; /* show_choices: the runway coloured by choice, rebuilt per frame */
    int per_repeat, filter, max_aniso;
    float ext_max;
} s;

static adv_result make_set(int filter)
{
    adv_aniso_gl_deinit(&s.set);
    s.filter = filter;
    adv_image img;
    adv_ripmap rm = { 0 };
    adv_result r = adv_aniso_runway_texture(&img, TEX);
    if (r == ADV_OK)
        r = adv_ripmap_generate(&rm, &img, &(adv_mip_desc){ .filter = (adv_mip_filter)filter });
    if (r == ADV_OK)
        r = adv_aniso_gl_init(&s.set, &rm);
    adv_ripmap_deinit(&rm);
    adv_image_deinit(&img);
    return r;
}

static adv_result make_runway(int per_repeat)
{
    adv_aniso_mesh_deinit(&s.runway);
    s.per_repeat = per_repeat;
    uint32_t n = (uint32_t)(REPEATS * per_repeat);
    static float pos[REPEATS * 8 * 12], st[REPEATS * 8 * 8];
    adv_aniso_runway_quads(pos, st, n, 1.0f, 2.0f / (float)per_repeat, (uint32_t)per_repeat);
    return adv_aniso_mesh_init(&s.runway, pos, st, n, 4);
}

static adv_result make_textures(void)
{
    adv_image img;
    adv_result r = adv_aniso_runway_texture(&img, TEX);
    if (r == ADV_OK)
        r = adv_texture_init(&s.plain, &img, &(adv_texture_desc){ .label = "runway plain" });
    if (r == ADV_OK)
        r = adv_texture_init(&s.mipmapped, &img,
                             &(adv_texture_desc){ .mipmaps = true, .label = "runway mipmapped" });
    if (r == ADV_OK)
        r = adv_texture_init(&s.extension, &img,
                             &(adv_texture_desc){ .mipmaps = true, .label = "runway anisotropic" });
    adv_image_deinit(&img);
    return r;
}

static void set_max_anisotropy(int value)
{
    s.max_aniso = value;
    if (s.ext_max > 0)
        adv_aniso_ext_apply(&s.extension, (float)value);
}

static adv_result init(adv_demo_ctx* ctx)
{
    adv_classic_init(&s.classic);
    s.ext_max = adv_aniso_ext_max();
    adv_result r = adv_text_init(&s.text);
    if (r == ADV_OK)
        r = make_textures();
    if (r == ADV_OK)
        r = make_set(adv_demo_param_choice(ctx, P_FILTER));
    if (r == ADV_OK)
        r = make_runway(adv_demo_param_int(ctx, P_PER_REPEAT));
    if (r == ADV_OK)
        set_max_anisotropy(adv_demo_param_int(ctx, P_MAX_ANISO));
    return r;
}

/* ---- the false-colour view --------------------------------------------------------------- */

/* Hue by j - i (0: grey-blue ... 7: red), brightness by i. */
static void choice_colour(adv_aniso_choice c, float rgb[3])
{
    static const float hues[8][3] = { { 0.4f, 0.5f, 0.9f }, { 0.2f, 0.8f, 0.9f },
                                      { 0.2f, 0.9f, 0.3f }, { 0.8f, 0.9f, 0.2f },
                                      { 1.0f, 0.6f, 0.1f }, { 1.0f, 0.3f, 0.1f },
                                      { 0.9f, 0.1f, 0.4f }, { 0.8f, 0.1f, 0.9f } };
    uint32_t ratio = c.j > c.i ? c.j - c.i : 0;
    float bright = 1.0f - 0.12f * (float)(c.i < 5 ? c.i : 5);
    for (int k = 0; k < 3; k++)
        rgb[k] = hues[ratio < 8 ? ratio : 7][k] * bright;
}

enum { MAX_QUADS = REPEATS * 8 };

/* The runway's quads as two triangles each, coloured by their polygon's choice. */
static void draw_tint(const adv_classic_state* base)
{
    static float pos[MAX_QUADS * 6 * 3], col[MAX_QUADS * 6 * 4];
    static const int corner[6] = { 0, 1, 2, 0, 2, 3 };
    size_t quads = s.runway.polygon_count;
    for (size_t q = 0; q < quads; q++) {
        float rgb[3];
        choice_colour(s.runway.choices[q], rgb);
        for (int k = 0; k < 6; k++) {
            size_t v = 6 * q + (size_t)k;
            memcpy(pos + 3 * v, s.runway.positions + 3 * (4 * q + (size_t)corner[k]),
                   3 * sizeof(float));
            memcpy(col + 4 * v, rgb, sizeof rgb);
            col[4 * v + 3] = 0.55f;
        }
    }
    adv_gl_mesh_deinit(&s.tint);
    if (adv_gl_mesh_init(&s.tint, &(adv_gl_mesh_desc){ .positions = pos,
                                                       .colors = col,
                                                       .vertex_count = 6 * quads,
                                                       .label = "anisotropic tint" }) != ADV_OK)
        return;
    adv_classic_state st = *base;
    st.texture_target = ADV_TEXTURE_NONE;
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthFunc(GL_LEQUAL); /* over the runway just drawn */
    adv_classic_draw(&s.classic, &st, &s.tint);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
}

/* ---- frame ------------------------------------------------------------------------------- */

enum { NONE, ISOTROPIC, COURSE, EXTENSION, PANELS };

static void draw_panel(adv_demo_ctx* ctx, int panel, int cols, int rows)
{
    float aspect = adv_demo_panel(ctx, panel % cols, panel / cols, cols, rows, 4).aspect;
    glClearColor(0.55f, 0.68f, 0.85f, 1.0f); /* sky */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    adv_classic_state st;
    adv_classic_state_default(&st);
    st.texenv = ADV_TEXENV_REPLACE;
    st.texture_target = ADV_TEXTURE_2D;
    glm_perspective(glm_rad(40.0f), aspect, 0.05f, 200.0f, st.projection);
    float h = adv_demo_param_float(ctx, P_HEIGHT);
    glm_lookat((vec3){ 0, h, 1.0f }, (vec3){ 0, 0, -6.0f }, (vec3){ 0, 1, 0 }, st.modelview);
    bool ext = panel == EXTENSION && s.ext_max > 0;
    st.texture = panel == ISOTROPIC || (panel == EXTENSION && !ext) ? s.mipmapped.id
                 : ext                                              ? s.extension.id
                                                                    : s.plain.id;
    if (panel == COURSE) {
        uint32_t ratio = (uint32_t)adv_demo_param_int(ctx, P_RATIO);
        adv_aniso_draw(&s.set, &s.classic, &st, &s.runway,
                       &(adv_aniso_desc){ .max_ratio_log2 = ratio });
        if (adv_demo_param_bool(ctx, P_CHOICES))
            draw_tint(&st);
    } else {
        adv_classic_draw(&s.classic, &st, &s.runway.gl);
    }
    char label[96];
    if (panel == NONE)
        snprintf(label, sizeof label, "none: GL_LINEAR, no mipmaps");
    else if (panel == ISOTROPIC)
        snprintf(label, sizeof label, "isotropic: trilinear mipmaps");
    else if (panel == COURSE)
        snprintf(label, sizeof label, "course: rip-map image per polygon%s",
                 adv_demo_param_bool(ctx, P_CHOICES) ? "\n(hue: t:s ratio, dark: more along s)"
                                                     : "");
    else if (ext)
        snprintf(label, sizeof label, "extension: max anisotropy %d", s.max_aniso);
    else
        snprintf(label, sizeof label, "extension absent (isotropic)");
    adv_text_draw(&s.text, 4, 4, label, &(adv_text_style){ .scale = ctx->width >= 700 ? 2 : 1 });
}

static void frame(adv_demo_ctx* ctx)
{
    if (adv_demo_param_choice(ctx, P_FILTER) != s.filter)
        make_set(adv_demo_param_choice(ctx, P_FILTER));
    if (adv_demo_param_int(ctx, P_PER_REPEAT) != s.per_repeat)
        make_runway(adv_demo_param_int(ctx, P_PER_REPEAT));
    if (adv_demo_param_int(ctx, P_MAX_ANISO) != s.max_aniso)
        set_max_anisotropy(adv_demo_param_int(ctx, P_MAX_ANISO));
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    int cols = ctx->width >= 3 * ctx->height ? 4 : 2, rows = PANELS / cols;
    for (int p = 0; p < PANELS; p++)
        draw_panel(ctx, p, cols, rows);
    glDisable(GL_DEPTH_TEST);
    adv_demo_panels_end(ctx);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_gl_mesh_deinit(&s.tint);
    adv_aniso_mesh_deinit(&s.runway);
    adv_aniso_gl_deinit(&s.set);
    adv_texture_deinit(&s.plain);
    adv_texture_deinit(&s.mipmapped);
    adv_texture_deinit(&s.extension);
    adv_text_deinit(&s.text);
    adv_classic_deinit(&s.classic);
}

const adv_demo adv_demo_anisotropic = {
    .name = "anisotropic",
    .section = "5.4",
    .title = "Anisotropic Texture Filtering",
    .summary = "A runway at a grazing angle: no mipmaps (aliases), isotropic mipmaps (blur), "
               "the course's pre-filtered image per polygon, the anisotropy extension.",
    .params = params,
    .param_count = P_COUNT,
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
