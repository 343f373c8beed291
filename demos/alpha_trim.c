/* alpha_trim: transparency mapping and trimming with alpha (course 5.6, advgl/alpha_trim_gl.h).
 * A cut-out tree (a cylindrical billboard, advgl/billboard.h, so it turns with the orbit) in
 * six panels, the first four with a magnified inset of the crown's edge:
 *   alpha test        -- hard edges, depth-correct in any order;
 *   alpha to coverage -- 4x multisampling turns alpha into samples (as advgl/antialias_gl.h):
 *                        smooth edges, still no sort;
 *   blend, fringe     -- straight alpha with black transparent texels: a dark halo;
 *   premultiplied     -- the fix (advgl/alpha_trim.h): no halo;
 *   bitmap, close     -- a 64 x 64 alpha-tested cut-out close up: blocky texels;
 *   distance field    -- the same 64 x 64 texels holding Green's signed distance
 *                        (advgl/distance_field.h) instead: a smooth, sharp edge.
 * `zoom` is the insets' magnification, `magnify` the close-ups' region. */
#include <advgl/alpha_trim.h>
#include <advgl/alpha_trim_gl.h>
#include <advgl/billboard.h>
#include <advgl/demo.h>
#include <advgl/distance_field.h>
#include <advgl/text.h>
#include <advgl/texture.h>

#include "zoom_panel.h"

#include <cglm/cglm.h>
#include <string.h>

enum { P_ZOOM, P_MAGNIFY, P_COUNT };

static const adv_param params[P_COUNT] = {
    [P_ZOOM] = { "zoom", "magnification of the insets", ADV_PARAM_INT, 4, 2, 12, 1, NULL },
    [P_MAGNIFY] = { "magnify", "close-ups: screen pixels per texel of the 64 x 64 textures",
                    ADV_PARAM_FLOAT, 10, 2, 40, 1, NULL },
};

enum { PANELS = 6, TREE = 80, SMALL = 64, BIG = 512 };

static const float sky[4] = { 0.62f, 0.78f, 0.93f, 1 };

static struct state {
    adv_alpha_trim trim;
    adv_texture straight, dilated, premultiplied, bitmap, field;
    adv_text text;
    adv_target single, msaa;
} s;

/* Upright on the quad: advgl/texture.h puts the image's top row at t = 0, the quad's bottom. */
static adv_result upload(adv_texture* t, adv_image* img)
{
    adv_image_flip_rows(img);
    adv_result r = adv_texture_init(t, img, &(adv_texture_desc){ .wrap = GL_CLAMP_TO_EDGE });
    adv_image_flip_rows(img);
    return r;
}

/* The tree five ways: straight with black transparent texels (the fringe), premultiplied,
 * with its colour dilated into the transparent texels (alpha test, alpha to coverage), and
 * at 64 x 64 as a bitmap and as a distance field (from a 512 x 512 painting), both with
 * their colour dilated. */
static adv_result make_textures(void)
{
    adv_image tree = { 0 }, small = { 0 }, big = { 0 }, field = { 0 };
    adv_result r = adv_cutout_tree(&tree, TREE, NULL);
    if (r == ADV_OK)
        r = upload(&s.straight, &tree);
    if (r == ADV_OK)
        r = adv_alpha_premultiply(&tree);
    if (r == ADV_OK)
        r = upload(&s.premultiplied, &tree);
    adv_image_deinit(&tree);
    if (r == ADV_OK)
        r = adv_cutout_tree(&tree, TREE, NULL);
    if (r == ADV_OK)
        r = adv_alpha_dilate(&tree, NULL);
    if (r == ADV_OK)
        r = upload(&s.dilated, &tree);
    if (r == ADV_OK)
        r = adv_cutout_tree(&small, SMALL, NULL);
    if (r == ADV_OK)
        r = adv_alpha_dilate(&small, NULL);
    if (r == ADV_OK)
        r = upload(&s.bitmap, &small);
    if (r == ADV_OK)
        r = adv_cutout_tree(&big, BIG, NULL);
    if (r == ADV_OK)
        r = adv_distance_field_build(&field, &big,
                                     &(adv_distance_field_desc){ .downsample = BIG / SMALL });
    if (r == ADV_OK) { /* the bitmap's colour, the field's alpha */
        for (uint32_t y = 0; y < SMALL; y++)
            for (uint32_t x = 0; x < SMALL; x++)
                adv_image_row_u8(&small, y)[4 * x + 3] = adv_image_row_u8(&field, y)[x];
        r = upload(&s.field, &small);
    }
    adv_image_deinit(&tree), adv_image_deinit(&small), adv_image_deinit(&big);
    adv_image_deinit(&field);
    return r;
}

static adv_result init(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_result r = adv_alpha_trim_init(&s.trim);
    if (r == ADV_OK)
        r = make_textures();
    if (r == ADV_OK)
        r = adv_text_init(&s.text);
    return r;
}

/* The panels, left to right and top to bottom. */
typedef struct panel_kind {
    const char* label;
    adv_trim_mode mode;
    int texture;  /* 0 dilated, 1 straight, 2 premultiplied, 3 bitmap, 4 field */
    bool close;   /* the orthographic close-up of the 64 x 64 textures */
    int samples;  /* of the panel's target */
} panel_kind;

static const panel_kind panels[PANELS] = {
    { "alpha test", ADV_TRIM_ALPHA_TEST, 0, false, 0 },
    { "alpha to coverage 4x", ADV_TRIM_ALPHA_TO_COVERAGE, 0, false, 4 },
    { "blend: dark fringe", ADV_TRIM_BLEND, 1, false, 0 },
    { "premultiplied: fixed", ADV_TRIM_PREMULTIPLIED, 2, false, 0 },
    { "bitmap close-up", ADV_TRIM_ALPHA_TEST, 3, true, 0 },
    { "distance field", ADV_TRIM_ALPHA_TEST, 4, true, 0 },
};

static void frame(adv_demo_ctx* ctx)
{
    glClearColor(0.3f, 0.3f, 0.33f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    adv_panel p0 = adv_demo_panel(ctx, 0, 0, 2, 3, 2);
    adv_result r = zoom_panel_fit(&s.single, &p0, 0);
    if (r == ADV_OK)
        r = zoom_panel_fit(&s.msaa, &p0, 4);
    if (r != ADV_OK) {
        adv_logf(ADV_LOG_ERROR, "alpha_trim: %s", adv_result_string(r));
        adv_demo_panels_end(ctx);
        return;
    }
    /* the tree: 2.2 high, its foot at (-0.85, -1.15, 0) (left of the inset), turning about +y
     * towards the eye */
    float model[16];
    adv_billboard_matrix(model, (const float*)ctx->view, (const float[3]){ -0.85f, -1.15f, 0 },
                         &(adv_billboard_desc){ .kind = ADV_BILLBOARD_CYLINDRICAL,
                                                .width = 2.2f, .height = 2.2f,
                                                .pivot = ADV_BILLBOARD_PIVOT_BOTTOM });
    mat4 proj, view_proj;
    glm_perspective(glm_rad(ctx->demo->camera.fovy), p0.aspect, 0.5f, 30.0f, proj);
    glm_mat4_mul(proj, ctx->view, view_proj);
    /* the close-ups: an orthographic window onto part of the crown's edge, magnify screen
     * pixels per texel of the 64 x 64 textures */
    float k = adv_demo_param_float(ctx, P_MAGNIFY) * SMALL;
    float hw = (float)p0.width / k, hh = (float)p0.height / k;
    mat4 close;
    glm_ortho(0.22f - hw / 2, 0.22f + hw / 2, 0.72f - hh / 2, 0.72f + hh / 2, -1, 1, close);
    int zoom = adv_demo_param_int(ctx, P_ZOOM), size = p0.height / (2 * zoom);
    const GLuint textures[5] = { s.dilated.id, s.straight.id, s.premultiplied.id, s.bitmap.id,
                                 s.field.id };
    for (int i = 0; i < PANELS; i++) {
        const panel_kind* pk = &panels[i];
        adv_panel p = adv_demo_panel(ctx, i % 2, i / 2, 2, 3, 2);
        p.width = p0.width, p.height = p0.height;
        const adv_target* t = pk->samples ? &s.msaa : &s.single;
        zoom_panel_clear(t, sky);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        adv_alpha_trim_draw(&s.trim,
                            &(adv_alpha_trim_desc){ .view_proj = pk->close ? &close[0][0] : &view_proj[0][0],
                                                    .models = pk->close ? NULL : model,
                                                    .count = 1,
                                                    .texture = textures[pk->texture],
                                                    .mode = pk->mode,
                                                    .distance_field = pk->texture == 4 });
        glDisable(GL_DEPTH_TEST);
        adv_target_resolve(t);
        /* the close-ups need no inset: a square too large to fit skips it */
        zoom_panel_show(ctx->fbo, &p, t, 0.19f, 0.78f, pk->close ? p.width : size, zoom, &s.text,
                        pk->label);
    }
    adv_demo_panels_end(ctx);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_target_deinit(&s.single);
    adv_target_deinit(&s.msaa);
    adv_text_deinit(&s.text);
    adv_texture_deinit(&s.straight);
    adv_texture_deinit(&s.dilated);
    adv_texture_deinit(&s.premultiplied);
    adv_texture_deinit(&s.bitmap);
    adv_texture_deinit(&s.field);
    adv_alpha_trim_deinit(&s.trim);
    memset(&s, 0, sizeof s);
}

const adv_demo adv_demo_alpha_trim = {
    .name = "alpha_trim",
    .section = "5.6",
    .title = "Transparency Mapping and Trimming with Alpha",
    .summary = "A cut-out tree by alpha test, by blending (dark fringe) and premultiplied "
               "(fixed), close up as a bitmap and as a distance field, and by alpha to coverage.",
    .params = params,
    .param_count = P_COUNT,
    .camera = { .fovy = 40, .orbit = { .yaw = 15, .pitch = 8, .distance = 3.6f } },
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
