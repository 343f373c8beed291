/* distortion: correcting a projected picture for where the viewer and the projector are and
 * for the shape of the screen (course 4.7, advgl/distortion.h and advgl/distortion_gl.h).
 * The picture is a small lit scene in front of a checkered wall and floor, rendered for the
 * observer into a texture. Screens:
 *   - flat_offcentre: a monitor seen from off its axis; the picture uses the asymmetric
 *     frustum through the screen's corners (warp off: the centred viewer's symmetric one);
 *   - keystone: a wall screen lit by a projector above the viewer, tilted down; the projector
 *     draws the picture through the projective texture matrix (warp off: plain, keystoned);
 *   - dome, cylinder: a curved screen; the projector draws the grid warp (warp off: plain).
 * view: side_by_side shows what the projector emits (left) and what the observer sees
 * (right: the screen surface textured by the projector's image as a projective texture, drawn
 * from the observer's eye); projector or observer shows one of them. With the warp on the
 * observer's view is the undistorted picture: straight checker lines. */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/distortion.h>
#include <advgl/distortion_gl.h>
#include <advgl/matrix_stack.h>
#include <advgl/pattern.h>
#include <advgl/shapes_gl.h>
#include <advgl/text.h>
#include <advgl/texture.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "props.h"

enum { P_SCREEN, P_VIEWER, P_PROJ_Y, P_TILT, P_WARP, P_VIEW, P_COUNT };
enum { SCREEN_FLAT, SCREEN_KEYSTONE, SCREEN_DOME, SCREEN_CYLINDER };
enum { VIEW_SIDE_BY_SIDE, VIEW_PROJECTOR, VIEW_OBSERVER };
enum { PICTURE = 512, EMITTED = 512 };

static const char* const screen_names[] = { "flat_offcentre", "keystone", "dome", "cylinder",
                                            NULL };
static const char* const view_names[] = { "side_by_side", "projector", "observer", NULL };

static const adv_param params[P_COUNT] = {
    [P_SCREEN] = { "screen", "flat_offcentre, keystone (projector above), dome or cylinder",
                   ADV_PARAM_CHOICE, 2, 0, 3, 1, screen_names },
    [P_VIEWER] = { "viewer", "the observer's offset to the right, metres", ADV_PARAM_FLOAT, 0.3f,
                   -0.6f, 0.6f, 0.05f, NULL },
    [P_PROJ_Y] = { "projector_y", "the projector's height above the observer, metres",
                   ADV_PARAM_FLOAT, 0.8f, 0.0f, 1.2f, 0.1f, NULL },
    [P_TILT] = { "tilt", "the projector's downward tilt, degrees", ADV_PARAM_FLOAT, 12, 0, 25, 1,
                 NULL },
    [P_WARP] = { "warp", "correct the distortion (off: the uncorrected result)", ADV_PARAM_BOOL, 1,
                 0, 1, 1, NULL },
    [P_VIEW] = { "view", "side_by_side (projector | observer), projector or observer",
                 ADV_PARAM_CHOICE, 0, 0, 2, 1, view_names },
};

/* The flat screens: 1.6 m x 1.2 m, 3 m in front of the viewer's start, facing it. */
static const adv_flat_screen wall = { .lower_left = { -0.8, -0.6, -3 },
                                      .lower_right = { 0.8, -0.6, -3 },
                                      .upper_left = { -0.8, 0.6, -3 } };
static const float unlit[4] = { 0.12f, 0.12f, 0.14f, 1 };

static struct state {
    adv_classic classic;
    adv_classic_state st;
    adv_gl_mesh sphere, torus, square, grid, surface, wall_quad;
    adv_texture checker;
    adv_target picture, emitted;
    adv_distortion_warp warp;
    adv_text text;
    float grid_key[4]; /* screen, viewer, projector_y, tilt the meshes were built for */
    bool grid_built;
} s;

static adv_result init_meshes(void)
{
    adv_result r = adv_gl_mesh_init_sphere(&s.sphere, &(adv_sphere_desc){ .radius = 0.35f });
    if (r == ADV_OK)
        r = adv_gl_mesh_init_torus(
            &s.torus, &(adv_torus_desc){ .major_radius = 0.4f, .minor_radius = 0.14f });
    if (r == ADV_OK)
        r = adv_gl_mesh_init_square(&s.square, 3.0f);
    /* The wall screen with a dark 4 cm frame around the picture. */
    const float m = 0.04f;
    const float quad[4][3] = { { -0.8f - m, -0.6f - m, -3 },
                               { 0.8f + m, -0.6f - m, -3 },
                               { 0.8f + m, 0.6f + m, -3 },
                               { -0.8f - m, 0.6f + m, -3 } };
    const uint32_t idx[6] = { 0, 1, 2, 0, 2, 3 };
    if (r == ADV_OK)
        r = adv_gl_mesh_init(&s.wall_quad, &(adv_gl_mesh_desc){ .positions = &quad[0][0],
                                                                .vertex_count = 4,
                                                                .indices = idx,
                                                                .index_count = 6 });
    return r;
}

static adv_result init(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_result r = adv_classic_init(&s.classic);
    adv_classic_state_default(&s.st);
    s.st.lights[0].enabled = true;
    if (r == ADV_OK)
        r = init_meshes();
    adv_image img = { 0 };
    if (r == ADV_OK)
        r = adv_pattern_checker(&img, 64, 64, 16, (float[4]){ 0.92f, 0.92f, 0.9f, 1 },
                                (float[4]){ 0.1f, 0.12f, 0.2f, 1 });
    if (r == ADV_OK)
        r = adv_texture_init(&s.checker, &img,
                             &(adv_texture_desc){ .mipmaps = true, .label = "distortion checker" });
    adv_image_deinit(&img);
    if (r == ADV_OK)
        r = adv_target_init(&s.picture, &(adv_target_desc){ .width = PICTURE, .height = PICTURE });
    if (r == ADV_OK)
        r = adv_target_init(
            &s.emitted,
            &(adv_target_desc){ .width = EMITTED, .height = EMITTED, .depth = ADV_DEPTH_NONE });
    if (r == ADV_OK)
        r = adv_distortion_warp_init(&s.warp);
    if (r == ADV_OK)
        r = adv_text_init(&s.text);
    return r;
}

/* ---- the picture: a scene for the observer -------------------------------------------------- */

/* A unit square scaled and placed by `model`, unlit and checkered. */
static void draw_checkered(mat4 view, mat4 model)
{
    glm_mat4_mul(view, model, s.st.modelview);
    adv_classic_draw(&s.classic, &s.st, &s.square);
}

static const demo_prop props[] = {
    { true, { -0.55f, -0.1f, -4.3f }, 65, { 0.9f, 0.45f, 0.3f } },
    { false, { 0.6f, -0.25f, -4.6f }, 0, { 0.35f, 0.7f, 0.4f } },
};

/* A checkered wall at z = -6 and floor at y = -0.9, a torus and a sphere in front. */
static void draw_scene(mat4 view, mat4 projection)
{
    glm_mat4_copy(projection, s.st.projection);
    adv_classic_set_light_position(&s.st, 0, (float[4]){ 0.3f, 0.8f, 0.6f, 0 }, view);
    mat4 model;
    s.st.lighting = false, s.st.texture_target = ADV_TEXTURE_2D, s.st.texture = s.checker.id;
    glm_translate_make(model, (vec3){ 0, 1.5f, -6 });
    glm_scale(model, (vec3){ 6, 3, 1 });
    draw_checkered(view, model);
    glm_translate_make(model, (vec3){ 0, -0.9f, -3 });
    glm_rotate_x(model, glm_rad(-90.0f), model);
    glm_scale(model, (vec3){ 6, 3, 1 });
    draw_checkered(view, model);
    demo_draw_props(&s.classic, &s.st, props, sizeof props / sizeof props[0], &s.sphere, &s.torus,
                    view, (demo_prop_look){ .specular = 0.5f, .shininess = 40 });
}

static void render_picture(mat4 view, mat4 projection)
{
    adv_target_bind(&s.picture);
    glClearColor(0.55f, 0.62f, 0.75f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    draw_scene(view, projection);
    glDisable(GL_DEPTH_TEST);
}

/* ---- the set-ups ------------------------------------------------------------------------------ */

static double viewer_x(const adv_demo_ctx* ctx) { return adv_demo_param_float(ctx, P_VIEWER); }

/* A projector at projector_y above the viewer's start, tilted down by `tilt` from the
 * horizontal, at distance `back` behind it. */
static adv_distortion_camera projector_camera(const adv_demo_ctx* ctx, double back, double fovy)
{
    double y = adv_demo_param_float(ctx, P_PROJ_Y);
    double tilt = adv_demo_param_float(ctx, P_TILT) * GLM_PI / 180.0;
    return (adv_distortion_camera){ .position = { 0, y, back },
                                    .target = { 0, y - tan(tilt) * 3, back - 3 },
                                    .fovy_degrees = fovy };
}

static adv_curved_screen curved_screen(const adv_demo_ctx* ctx)
{
    if (adv_demo_param_choice(ctx, P_SCREEN) == SCREEN_DOME)
        return (adv_curved_screen){ .shape = ADV_SCREEN_DOME,
                                    .radius = 2.5,
                                    .azimuth_degrees = 180,
                                    .elevation_min_degrees = -40,
                                    .elevation_max_degrees = 75 };
    return (adv_curved_screen){ .shape = ADV_SCREEN_CYLINDER,
                                .radius = 2.5,
                                .azimuth_degrees = 180,
                                .height_min = -1.5,
                                .height_max = 2.0 };
}

/* What the observer sees: the view-projection for the simulated view (wider than the
 * picture's, so the screen's edge shows) and the projector's, whose image lights the screen. */
typedef struct frame_setup {
    mat4 observer_vp, projector_vp;
    const adv_gl_mesh* surface;
} frame_setup;

static void emit(bool warp_on, const adv_gl_mesh* grid, mat4 keystone)
{
    adv_target_bind(&s.emitted);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    if (!warp_on)
        adv_distortion_warp_draw_plain(&s.warp, s.picture.color_tex);
    else if (grid)
        adv_distortion_warp_draw_grid(&s.warp, s.picture.color_tex, grid);
    else
        adv_distortion_warp_draw_keystone(&s.warp, s.picture.color_tex, keystone);
}

/* The observer's eye at `eye`, looking at `target` with a field of view of `fovy`. */
static void observer_vp(const double eye[3], const double target[3], double fovy, mat4 out)
{
    adv_distortion_matrices m;
    adv_distortion_camera c = { .position = { eye[0], eye[1], eye[2] },
                                .target = { target[0], target[1], target[2] },
                                .fovy_degrees = fovy };
    if (adv_distortion_camera_matrices(&m, &c) == ADV_OK)
        glm_mat4_copy(m.view_projection, out);
}

/* A monitor seen off-axis: the picture is the asymmetric frustum through its corners; the
 * monitor shows it as it is (it emits at its surface: the "projector" is the picture's own
 * view-projection). Warp off: the frustum of a viewer in front of the centre. */
static bool setup_flat(const adv_demo_ctx* ctx, frame_setup* f)
{
    double eye[3] = { viewer_x(ctx), 0.1, 0 };
    bool warp_on = adv_demo_param_bool(ctx, P_WARP);
    adv_offaxis_view v;
    adv_offaxis_desc d = { .screen = wall, .eye = { eye[0], eye[1], eye[2] } };
    if (!warp_on)
        d.eye[0] = d.eye[1] = 0;
    if (adv_distortion_offaxis(&v, &d) != ADV_OK)
        return false;
    mat4 view;
    glm_mat4_copy(v.view, view);
    if (!warp_on) /* the centred frustum, drawn from where the viewer really is */
        glm_translate(view, (vec3){ (float)-eye[0], (float)-eye[1], 0 });
    render_picture(view, v.projection);
    adv_target_bind(&s.emitted);
    adv_distortion_warp_draw_plain(&s.warp, s.picture.color_tex);
    glm_mat4_copy(v.view_projection, f->projector_vp);
    if (!warp_on)
        adv_matrix_mul(f->projector_vp, v.projection, view);
    observer_vp(eye, (double[3]){ 0, 0, -3 }, 42, f->observer_vp);
    f->surface = &s.wall_quad;
    return true;
}

/* A wall screen and a projector above the viewer: the keystone homography. */
static bool setup_keystone(const adv_demo_ctx* ctx, frame_setup* f)
{
    double eye[3] = { viewer_x(ctx), 0, 0 };
    adv_offaxis_view v;
    adv_keystone k;
    adv_keystone_desc kd = { .screen = wall, .projector = projector_camera(ctx, 0, 34) };
    adv_distortion_matrices pm;
    if (adv_distortion_offaxis(
            &v, &(adv_offaxis_desc){ .screen = wall, .eye = { eye[0], eye[1], eye[2] } }) !=
            ADV_OK ||
        adv_distortion_keystone(&k, &kd) != ADV_OK ||
        adv_distortion_camera_matrices(&pm, &kd.projector) != ADV_OK)
        return false;
    render_picture(v.view, v.projection);
    emit(adv_demo_param_bool(ctx, P_WARP), NULL, k.texture_matrix);
    glm_mat4_copy(pm.view_projection, f->projector_vp);
    observer_vp(eye, (double[3]){ 0, 0, -3 }, 42, f->observer_vp);
    f->surface = &s.wall_quad;
    return true;
}

/* The warp grid and the screen surface as meshes, built again only when a parameter they
 * depend on changed (not every frame). */
static adv_result build_curved_meshes(const adv_demo_ctx* ctx, const adv_warp_grid_desc* d)
{
    const float key[4] = { (float)adv_demo_param_choice(ctx, P_SCREEN),
                           adv_demo_param_float(ctx, P_VIEWER), adv_demo_param_float(ctx, P_PROJ_Y),
                           adv_demo_param_float(ctx, P_TILT) };
    if (s.grid_built && memcmp(key, s.grid_key, sizeof key) == 0)
        return ADV_OK;
    s.grid_built = false;
    adv_mesh grid = { 0 }, surface = { 0 };
    adv_result r = adv_warp_grid_build(&grid, d, NULL);
    if (r == ADV_OK)
        r = adv_curved_screen_mesh(&surface, d->screen, 64, 48, NULL);
    adv_gl_mesh_deinit(&s.grid);
    adv_gl_mesh_deinit(&s.surface);
    if (r == ADV_OK)
        r = adv_distortion_grid_upload(&s.grid, &grid);
    if (r == ADV_OK)
        r = adv_distortion_grid_upload(&s.surface, &surface);
    adv_mesh_deinit(&grid);
    adv_mesh_deinit(&surface);
    if (r == ADV_OK) {
        memcpy(s.grid_key, key, sizeof key);
        s.grid_built = true;
    }
    return r;
}

/* A dome or a cylinder: the grid warp. */
static bool setup_curved(const adv_demo_ctx* ctx, frame_setup* f)
{
    adv_curved_screen screen = curved_screen(ctx);
    adv_warp_grid_desc d = {
        .screen = &screen,
        .projector = projector_camera(ctx, 1.0, 80),
        .observer = { .position = { viewer_x(ctx), 0, 0.4 },
                      .target = { 0, 0.25, -2 },
                      .fovy_degrees = 62 },
    };
    adv_distortion_matrices om, pm;
    if (adv_distortion_camera_matrices(&om, &d.observer) != ADV_OK ||
        adv_distortion_camera_matrices(&pm, &d.projector) != ADV_OK ||
        build_curved_meshes(ctx, &d) != ADV_OK)
        return false;
    render_picture(om.view, om.projection);
    emit(adv_demo_param_bool(ctx, P_WARP), &s.grid, NULL);
    glm_mat4_copy(pm.view_projection, f->projector_vp);
    observer_vp(d.observer.position, d.observer.target, 75, f->observer_vp);
    f->surface = &s.surface;
    return true;
}

/* ---- output ------------------------------------------------------------------------------------ */

static void show_emitted(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    adv_distortion_warp_draw_plain(&s.warp, s.emitted.color_tex);
}

static void show_observed(const frame_setup* f)
{
    glClearColor(0.05f, 0.05f, 0.06f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    adv_distortion_warp_draw_projected(&s.warp, s.emitted.color_tex, (vec4*)f->projector_vp,
                                       (vec4*)f->observer_vp, f->surface, unlit);
    glDisable(GL_DEPTH_TEST);
}

/* Cell `col` of two side by side, narrowed to a centred square (both images are square). */
static void square_panel(const adv_demo_ctx* ctx, int col)
{
    adv_panel cell = adv_demo_panel(ctx, col, 0, 2, 1, 6);
    int side = cell.width < cell.height ? cell.width : cell.height;
    adv_demo_panel_set(&(adv_panel){ cell.x + (cell.width - side) / 2,
                                     cell.y + (cell.height - side) / 2, side, side, 1.0f });
}

/* Above the two squares: what each shows, and the set-up. */
static void label_panels(const adv_demo_ctx* ctx)
{
    static const char* const screens[] = { "flat screen, viewer off centre", "keystone", "dome",
                                           "cylinder" };
    bool warp = adv_demo_param_bool(ctx, P_WARP);
    char left[64];
    snprintf(left, sizeof left, "projector: %s\n%s", warp ? "corrected" : "not corrected",
             screens[adv_demo_param_choice(ctx, P_SCREEN)]);
    adv_demo_panel(ctx, 0, 0, 2, 1, 6);
    adv_text_draw(&s.text, 6, 6, left, NULL);
    adv_demo_panel(ctx, 1, 0, 2, 1, 6);
    adv_text_draw(&s.text, 6, 6, "observer sees", NULL);
}

static void frame(adv_demo_ctx* ctx)
{
    frame_setup f;
    int screen = adv_demo_param_choice(ctx, P_SCREEN);
    bool ok = screen == SCREEN_FLAT       ? setup_flat(ctx, &f)
              : screen == SCREEN_KEYSTONE ? setup_keystone(ctx, &f)
                                          : setup_curved(ctx, &f);
    glBindFramebuffer(GL_FRAMEBUFFER, ctx->fbo);
    glViewport(0, 0, ctx->width, ctx->height);
    glClearColor(0.15f, 0.15f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!ok)
        return; /* logged; the parameter ranges keep the set-ups valid */
    int view = adv_demo_param_choice(ctx, P_VIEW);
    if (view == VIEW_SIDE_BY_SIDE) {
        /* Two square cells in the middle of the output: emitted left, observed right. */
        square_panel(ctx, 0);
        show_emitted();
        square_panel(ctx, 1);
        show_observed(&f);
        label_panels(ctx);
        adv_demo_panels_end(ctx);
    } else if (view == VIEW_PROJECTOR) {
        show_emitted();
    } else {
        show_observed(&f);
    }
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_distortion_warp_deinit(&s.warp);
    adv_text_deinit(&s.text);
    adv_target_deinit(&s.picture);
    adv_target_deinit(&s.emitted);
    adv_texture_deinit(&s.checker);
    adv_gl_mesh_deinit(&s.sphere);
    adv_gl_mesh_deinit(&s.torus);
    adv_gl_mesh_deinit(&s.square);
    adv_gl_mesh_deinit(&s.grid);
    adv_gl_mesh_deinit(&s.surface);
    adv_gl_mesh_deinit(&s.wall_quad);
    adv_classic_deinit(&s.classic);
    s = (struct state){ 0 }; /* the next run starts afresh (the grid cache included) */
}

const adv_demo adv_demo_distortion = {
    .name = "distortion",
    .section = "4.7",
    .title = "Distortion Correction",
    .summary = "A picture pre-distorted for its screen (off-axis monitor, keystone, dome, "
               "cylinder): what the projector emits, what the observer sees.",
    .params = params,
    .param_count = P_COUNT,
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
