/* dewarp: image warping and dewarping (course 5.15, advgl/dewarp.h and advgl/dewarp_gl.h).
 * A checkered room with a sphere and a torus is rendered by an ideal (pinhole) camera, then
 * photographed through two lenses by the warp grid producing their distortion:
 *   - top left: a barrel lens with OpenCV's radial and tangential model (k1, k2, p1, p2): the
 *     room's straight edges bow outwards;
 *   - top right: that photograph dewarped by the grid (or per pixel): straight again;
 *   - bottom left: an equidistant fisheye (OpenCV's fisheye model) seeing 140 degrees;
 *   - bottom right: the fisheye image dewarped to a perspective view turned by `yaw`.
 * Every step is a texture lookup through the inverse mapping: each output pixel fetches the
 * source position the lens model gives for it. */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/dewarp.h>
#include <advgl/dewarp_gl.h>
#include <advgl/text.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "props.h"

enum { P_K1, P_PATH, P_CELLS, P_YAW, P_COUNT };
enum { PATH_GRID, PATH_PIXELS };
/* the ideal scene (wider than the lens sees), the photographs and their dewarped views */
enum { SCENE_W = 480, SCENE_H = 360, IMG_W = 400, IMG_H = 300, WIDE = 512, FISH = 400 };

static const char* const path_names[] = { "grid", "per_pixel", NULL };

static const adv_param params[P_COUNT] = {
    [P_K1] = { "k1", "the barrel lens's first radial coefficient (negative: barrel)",
               ADV_PARAM_FLOAT, -0.30f, -0.45f, 0.2f, 0.05f, NULL },
    [P_PATH] = { "path", "grid (the course's textured mesh) or per_pixel (a fragment shader)",
                 ADV_PARAM_CHOICE, 0, 0, 1, 1, path_names },
    [P_CELLS] = { "cells", "grid cells across (rows: 3/4 of it)", ADV_PARAM_INT, 32, 8, 96, 4,
                  NULL },
    [P_YAW] = { "yaw", "the perspective view's turn within the fisheye image, degrees",
                ADV_PARAM_FLOAT, 25, -60, 60, 5, NULL },
};

static struct state {
    adv_classic classic;
    adv_classic_state st;
    demo_prop_meshes meshes;
    adv_target scene, wide, lens, undone, fisheye, perspective;
    adv_dewarp_gl dewarp;
    adv_text text;
} s;

/* The six render targets: size, and whether it needs depth (the two rendered views). */
static adv_target* const targets[] = { &s.scene, &s.wide, &s.lens, &s.undone, &s.fisheye,
                                       &s.perspective };
static const int target_size[6][3] = { { SCENE_W, SCENE_H, 1 }, { WIDE, WIDE, 1 },
                                       { IMG_W, IMG_H, 0 },     { IMG_W, IMG_H, 0 },
                                       { FISH, FISH, 0 },       { IMG_W, IMG_H, 0 } };

static adv_result init(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_result r = adv_classic_init(&s.classic);
    adv_classic_state_default(&s.st);
    s.st.lights[0].enabled = true;
    if (r == ADV_OK)
        r = demo_prop_meshes_init(&s.meshes, "dewarp checker");
    for (int i = 0; i < 6 && r == ADV_OK; i++)
        r = adv_target_init(targets[i],
                            &(adv_target_desc){ .width = target_size[i][0],
                                                .height = target_size[i][1],
                                                .depth = target_size[i][2] ? ADV_DEPTH_24_STENCIL_8
                                                                           : ADV_DEPTH_NONE });
    if (r == ADV_OK)
        r = adv_dewarp_gl_init(&s.dewarp);
    if (r == ADV_OK)
        r = adv_text_init(&s.text);
    return r;
}

/* ---- the room ------------------------------------------------------------------------------ */

static const demo_prop props[] = {
    { true, { -0.7f, -0.45f, -4.2f }, 60, { 0.9f, 0.45f, 0.3f } },
    { false, { 0.8f, -0.5f, -4.8f }, 0, { 0.35f, 0.7f, 0.4f } },
};

/* A checkered wall: the unit square scaled and placed by `model`. */
static void wall(mat4 view, mat4 model)
{
    s.st.lighting = false;
    s.st.texture_target = ADV_TEXTURE_2D;
    s.st.texture = s.meshes.checker.id;
    glm_mat4_mul(view, model, s.st.modelview);
    adv_classic_draw(&s.classic, &s.st, &s.meshes.floor);
}

/* The room from the origin looking down -z, through a pinhole of vertical field `fovy` into
 * target t (rows bottom-up, as GL renders: the warps read it with source_bottom_up). */
static void render_room(adv_target* t, float fovy_degrees)
{
    adv_target_bind(t);
    glClearColor(0.55f, 0.62f, 0.75f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    mat4 view = GLM_MAT4_IDENTITY_INIT, model;
    glm_perspective(glm_rad(fovy_degrees), (float)t->width / (float)t->height, 0.1f, 50.0f,
                    s.st.projection);
    adv_classic_set_light_position(&s.st, 0, (float[4]){ 0.3f, 0.8f, 0.6f, 0 }, view);
    glm_translate_make(model, (vec3){ 0, 0.8f, -7 }); /* back wall */
    glm_scale(model, (vec3){ 4.5f, 2.5f, 1 });
    wall(view, model);
    glm_translate_make(model, (vec3){ -4.5f, 0.8f, -3 }); /* left wall */
    glm_rotate_y(model, glm_rad(90.0f), model);
    glm_scale(model, (vec3){ 4, 2.5f, 1 });
    wall(view, model);
    glm_translate_make(model, (vec3){ 4.5f, 0.8f, -3 }); /* right wall */
    glm_rotate_y(model, glm_rad(-90.0f), model);
    glm_scale(model, (vec3){ 4, 2.5f, 1 });
    wall(view, model);
    demo_draw_floor(&s.classic, &s.st, &s.meshes.floor, s.meshes.checker.id, view,
                    (float[3]){ 0, -1.0f, -3 }, 4.5f);
    demo_draw_props(&s.classic, &s.st, props, sizeof props / sizeof props[0], &s.meshes.sphere,
                    &s.meshes.torus, view, (demo_prop_look){ .specular = 0.5f, .shininess = 40 });
    glDisable(GL_DEPTH_TEST);
}

/* ---- the warps ------------------------------------------------------------------------------ */

/* Warp `source` into t by desc, by the grid or per pixel. */
static void warp(const adv_demo_ctx* ctx, adv_target* t, GLuint source, const adv_dewarp_desc* d)
{
    adv_target_bind(t);
    glClearColor(0.06f, 0.06f, 0.07f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    adv_dewarp_desc g = *d;
    g.source_bottom_up = true; /* every source here is a render target */
    if (adv_demo_param_choice(ctx, P_PATH) == PATH_PIXELS) {
        adv_dewarp_draw_pixels(&s.dewarp, source, &g);
        return;
    }
    g.columns = (uint32_t)adv_demo_param_int(ctx, P_CELLS);
    g.rows = g.columns * 3 / 4;
    adv_mesh m = { 0 };
    adv_gl_mesh grid = { 0 };
    if (adv_dewarp_grid_build(&m, &g, NULL) == ADV_OK &&
        adv_distortion_grid_upload(&grid, &m) == ADV_OK)
        adv_dewarp_draw_grid(&s.dewarp, source, &grid);
    adv_gl_mesh_deinit(&grid);
    adv_mesh_deinit(&m);
}

/* The lenses: a barrel lens on a 400 x 300 sensor, focal length 250 px; an equidistant
 * fisheye on 400 x 400 reaching 90 degrees at the image's edge. */
static adv_lens barrel(const adv_demo_ctx* ctx)
{
    return (adv_lens){ .k = { 250, 250, IMG_W / 2.0 - 0.5, IMG_H / 2.0 - 0.5 },
                       .k1 = adv_demo_param_float(ctx, P_K1),
                       .k2 = 0.08,
                       .p1 = 0.002,
                       .p2 = -0.003 };
}

static const adv_lens fisheye = { .model = ADV_LENS_FISHEYE,
                                  .k = { 127.3, 127.3, FISH / 2.0 - 0.5, FISH / 2.0 - 0.5 },
                                  .k1 = -0.01 };

static void make_pictures(const adv_demo_ctx* ctx)
{
    /* the ideal pictures: 480 x 360 with focal length 200 (wider than the lens's 250 on 400,
     * so the barrel's corners have something to show), and a 140-degree square one */
    const float fovy = (float)(2 * atan((SCENE_H / 2.0) / 200.0) * 180 / GLM_PI);
    render_room(&s.scene, fovy);
    render_room(&s.wide, 140.0f);
    const adv_lens lens = barrel(ctx);
    warp(ctx, &s.lens, s.scene.color_tex,
         &(adv_dewarp_desc){ .lens = lens,
                             .direction = ADV_DEWARP_PRODUCE,
                             .width = IMG_W,
                             .height = IMG_H,
                             .source_width = SCENE_W,
                             .source_height = SCENE_H,
                             .view = { 200, 200, SCENE_W / 2.0 - 0.5, SCENE_H / 2.0 - 0.5 } });
    warp(ctx, &s.undone, s.lens.color_tex,
         &(adv_dewarp_desc){ .lens = lens, .width = IMG_W, .height = IMG_H });
    const double f_wide = (WIDE / 2.0) / tan(70 * GLM_PI / 180);
    warp(ctx, &s.fisheye, s.wide.color_tex,
         &(adv_dewarp_desc){ .lens = fisheye,
                             .direction = ADV_DEWARP_PRODUCE,
                             .width = FISH,
                             .height = FISH,
                             .source_width = WIDE,
                             .source_height = WIDE,
                             .view = { f_wide, f_wide, WIDE / 2.0 - 0.5, WIDE / 2.0 - 0.5 } });
    warp(ctx, &s.perspective, s.fisheye.color_tex,
         &(adv_dewarp_desc){ .lens = fisheye,
                             .width = IMG_W,
                             .height = IMG_H,
                             .source_width = FISH,
                             .source_height = FISH,
                             .view = { 200, 200, IMG_W / 2.0 - 0.5, IMG_H / 2.0 - 0.5 },
                             .yaw_degrees = adv_demo_param_float(ctx, P_YAW) });
}

/* ---- output -------------------------------------------------------------------------------- */

/* Cell (col, row) of 2 x 2, narrowed to the picture's aspect, showing t, labelled. */
static void show(const adv_demo_ctx* ctx, int col, int row, const adv_target* t,
                 const char* label)
{
    adv_panel cell = adv_demo_panel(ctx, col, row, 2, 2, 4);
    const int label_h = 26;
    const double aspect = (double)t->width / t->height;
    int w = cell.width, h = (int)(w / aspect);
    if (h > cell.height - label_h)
        h = cell.height - label_h, w = (int)(h * aspect);
    adv_demo_panel_set(&(adv_panel){ cell.x + (cell.width - w) / 2, cell.y, w, h, 1 });
    adv_distortion_warp_draw_plain(&s.dewarp.warp, t->color_tex);
    adv_demo_panel(ctx, col, row, 2, 2, 4);
    adv_text_draw(&s.text, 6, 4, label, NULL);
}

static void frame(adv_demo_ctx* ctx)
{
    make_pictures(ctx);
    glBindFramebuffer(GL_FRAMEBUFFER, ctx->fbo);
    glViewport(0, 0, ctx->width, ctx->height);
    glClearColor(0.15f, 0.15f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    char a[64], b[64], d[64];
    const int cells = adv_demo_param_int(ctx, P_CELLS);
    snprintf(a, sizeof a, "barrel lens\nk1 %.2f k2 0.08", adv_demo_param_float(ctx, P_K1));
    if (adv_demo_param_choice(ctx, P_PATH) == PATH_GRID)
        snprintf(b, sizeof b, "dewarped by\ngrid %dx%d", cells, cells * 3 / 4);
    else
        snprintf(b, sizeof b, "dewarped\nper pixel");
    snprintf(d, sizeof d, "to perspective\nyaw %.0f deg", adv_demo_param_float(ctx, P_YAW));
    show(ctx, 0, 0, &s.lens, a);
    show(ctx, 1, 0, &s.undone, b);
    show(ctx, 0, 1, &s.fisheye, "fisheye lens\n140 deg seen");
    show(ctx, 1, 1, &s.perspective, d);
    adv_demo_panels_end(ctx);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_text_deinit(&s.text);
    adv_dewarp_gl_deinit(&s.dewarp);
    for (int i = 0; i < 6; i++)
        adv_target_deinit(targets[i]);
    demo_prop_meshes_deinit(&s.meshes);
    adv_classic_deinit(&s.classic);
}

const adv_demo adv_demo_dewarp = {
    .name = "dewarp",
    .section = "5.15",
    .title = "Image Warping and Dewarping",
    .summary = "a barrel lens's photo, dewarped by a texture-mapped grid; a fisheye to a "
               "perspective view",
    .params = params,
    .param_count = P_COUNT,
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
