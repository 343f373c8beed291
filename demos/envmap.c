/* envmap: environment mapping (course 5.14). A mirror (a ball or a torus) among coloured
 * spheres and tori over a checkered floor; the environment is captured into a cube map from
 * the mirror's centre (once: nothing in it moves) and converted into sphere maps each frame, and the mirror is drawn with a
 * reflection vector per pixel, in four panels:
 *   top left      the cube map: right from every side;
 *   top right     a sphere map made for this view: the same picture (the inset shows the
 *                 map: the whole environment in a disc, its rim the direction behind the
 *                 mirror);
 *   bottom left   a sphere map made for a view `moved` degrees around the mirror, read as
 *                 GL's sphere-map texgen reads it (in the current eye space): the
 *                 reflections are the old view's, stuck to the eye;
 *   bottom right  the same map with the reflection vector taken into its own view: the
 *                 directions are right, but the map's rim (the old view's "behind") comes
 *                 into sight on the mirror as a smeared ring.
 * The techniques are advgl/sphere_map_gl.h (capture, conversion, the per-pixel mirror); the
 * demo places the scene and the panels. */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/shapes_gl.h>
#include <advgl/sphere_map_gl.h>
#include <advgl/text.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "props.h"

enum { P_OBJECT, P_MOVED, P_FACE_SIZE, P_MAP_SIZE, P_COUNT };
enum { OBJECT_BALL, OBJECT_TORUS };

static const char* const object_choices[] = { "ball", "torus", NULL };

static const adv_param params[P_COUNT] = {
    [P_OBJECT] = { "object", "the mirror: a ball or a torus", ADV_PARAM_CHOICE, OBJECT_BALL, 0,
                   0, 0, object_choices },
    [P_MOVED] = { "moved", "how far (degrees, around the mirror) the eye has moved since the "
                           "bottom panels' sphere map was made",
                  ADV_PARAM_FLOAT, 110.0f, -180.0f, 180.0f, 5.0f, NULL },
    [P_FACE_SIZE] = { "face_size", "texels per cube face edge", ADV_PARAM_INT, 256, 16, 512, 16,
                      NULL },
    [P_MAP_SIZE] = { "map_size", "texels across the sphere maps", ADV_PARAM_INT, 256, 16, 512,
                     16, NULL },
};

#define FOVY  40.0f
#define ZNEAR 0.2f
#define ZFAR  60.0f

static const float background[4] = { 0.55f, 0.62f, 0.72f, 1 };
static const float centre[3] = { 0.0f, 1.0f, 0.0f }; /* the mirror's */

static struct state {
    adv_classic classic;
    adv_classic_state st;
    demo_prop_meshes props;
    adv_gl_mesh ball, torus, square;
    adv_cube_capture cube;
    adv_sphere_map_gl now, old; /* made for this view; for the view `moved` away */
    adv_envmap_gl mirror;
    adv_text text;
    bool captured; /* the cube holds the environment (it does not move: captured once) */
} s;

static adv_result fit_maps(const adv_demo_ctx* ctx)
{
    int face = adv_demo_param_int(ctx, P_FACE_SIZE), size = adv_demo_param_int(ctx, P_MAP_SIZE);
    adv_result r = ADV_OK;
    if (s.cube.size != face) {
        adv_cube_capture_deinit(&s.cube);
        s.captured = false;
        r = adv_cube_capture_init(&s.cube,
                                  &(adv_cube_capture_desc){ .size = face, .mipmaps = true });
    }
    for (int k = 0; k < 2 && r == ADV_OK; k++) {
        adv_sphere_map_gl* m = k ? &s.old : &s.now;
        if (m->size != size) {
            adv_sphere_map_gl_deinit(m);
            r = adv_sphere_map_gl_init(m, &(adv_sphere_map_gl_desc){ .size = size,
                                                                      .mipmaps = true });
        }
    }
    return r;
}

static adv_result init(adv_demo_ctx* ctx)
{
    demo_mirror_state_init(&s.st);
    adv_result r = adv_classic_init(&s.classic);
    if (r == ADV_OK)
        r = demo_prop_meshes_init(&s.props, "envmap floor");
    if (r == ADV_OK)
        r = adv_gl_mesh_init_sphere(
            &s.ball, &(adv_sphere_desc){ .radius = 0.9f, .slices = 64, .stacks = 32 });
    if (r == ADV_OK)
        r = adv_gl_mesh_init_torus(&s.torus, &(adv_torus_desc){ .major_radius = 0.7f,
                                                                 .minor_radius = 0.3f,
                                                                 .rings = 64,
                                                                 .sides = 32 });
    if (r == ADV_OK)
        r = adv_gl_mesh_init_square(&s.square, 1.0f);
    if (r == ADV_OK)
        r = adv_envmap_gl_init(&s.mirror);
    if (r == ADV_OK)
        r = adv_text_init(&s.text);
    if (r == ADV_OK)
        r = fit_maps(ctx);
    return r;
}

/* Everything but the mirror (the ring of demos/common/props.h), seen with view and proj
 * into the bound framebuffer (a cube face, or a panel, already cleared). */
static void draw_scene(mat4 view, mat4 proj)
{
    demo_draw_mirror_scene(&s.classic, &s.st, &s.props, demo_mirror_ring, DEMO_MIRROR_RING, view,
                           proj);
}

static adv_result draw_face(void* user, const float view[16], const float proj[16])
{
    (void)user;
    mat4 v, p;
    memcpy(v, view, sizeof v);
    memcpy(p, proj, sizeof p);
    glClearColor(background[0], background[1], background[2], background[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_scene(v, p);
    return ADV_OK;
}

/* The orbit camera's view from `yaw_offset` degrees further round. */
static void orbit_view(mat4 out, const adv_demo_ctx* ctx, float yaw_offset)
{
    const adv_orbit* o = &ctx->orbit;
    float yaw = glm_rad(o->yaw + yaw_offset), pitch = glm_rad(o->pitch);
    vec3 t = { o->target[0], o->target[1], o->target[2] };
    vec3 eye = { t[0] + o->distance * cosf(pitch) * sinf(yaw), t[1] + o->distance * sinf(pitch),
                 t[2] + o->distance * cosf(pitch) * cosf(yaw) };
    glm_lookat(eye, t, (vec3){ 0, 1, 0 }, out);
}

/* The sphere map m in the panel's bottom-right corner, a third of its height. */
static void draw_inset(const adv_panel* p, const adv_sphere_map_gl* m)
{
    int side = p->height / 3, pad = 4;
    adv_panel inset = { p->x + p->width - side - pad, p->y + pad, side, side, 1.0f };
    adv_demo_panel_set(&inset);
    glClearColor(0.1f, 0.1f, 0.12f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    adv_classic_state st;
    adv_classic_state_default(&st);
    st.texture_target = ADV_TEXTURE_2D;
    st.texture = m->target.color_tex;
    st.texenv = ADV_TEXENV_REPLACE;
    adv_classic_draw(&s.classic, &st, &s.square);
    adv_demo_panel_set(p);
}

enum { CUBE, SPHERE_NOW, STALE_TEXGEN, STALE_OWN_VIEW };

static const char* const labels[] = {
    [CUBE] = "cube map",
    [SPHERE_NOW] = "sphere map\nfor this view",
    [STALE_TEXGEN] = "made %.0f deg away,\nread by texgen",
    [STALE_OWN_VIEW] = "same map, R into\nits view: the rim",
};

static adv_result draw_panel(adv_demo_ctx* ctx, int kind, mat4 old_view)
{
    adv_panel p = adv_demo_panel(ctx, kind % 2, kind / 2, 2, 2, 4);
    glClearColor(background[0], background[1], background[2], background[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    mat4 proj;
    glm_perspective(glm_rad(FOVY), p.aspect, ZNEAR, ZFAR, proj);
    draw_scene(ctx->view, proj);
    mat4 model;
    glm_translate_make(model, (vec3){ centre[0], centre[1], centre[2] });
    bool torus = adv_demo_param_choice(ctx, P_OBJECT) == OBJECT_TORUS;
    if (torus)
        glm_rotate_x(model, glm_rad(60.0f), model);
    adv_envmap_draw_desc d = { .kind = kind == CUBE ? ADV_ENVMAP_CUBE : ADV_ENVMAP_SPHERE,
                               .tint = { 0.95f, 0.95f, 0.95f, 1 } };
    const adv_sphere_map_gl* m = kind == SPHERE_NOW ? &s.now : &s.old;
    d.texture = kind == CUBE ? s.cube.color_tex : m->target.color_tex;
    if (kind == STALE_OWN_VIEW)
        d.map_view = (const float*)old_view;
    glEnable(GL_DEPTH_TEST);
    adv_result r = adv_envmap_gl_draw(&s.mirror, torus ? &s.torus : &s.ball, (const float*)model,
                                      (const float*)ctx->view, (const float*)proj, &d);
    glDisable(GL_DEPTH_TEST);
    if (kind != CUBE)
        draw_inset(&p, m);
    char label[128];
    snprintf(label, sizeof label, labels[kind], (double)adv_demo_param_float(ctx, P_MOVED));
    if (r == ADV_OK)
        r = adv_text_draw(&s.text, 4, 4, label, NULL);
    return r;
}

static void frame(adv_demo_ctx* ctx)
{
    adv_result r = fit_maps(ctx);
    mat4 old_view;
    orbit_view(old_view, ctx, -adv_demo_param_float(ctx, P_MOVED));
    /* the environment from the mirror's centre (once: it stands still), and the two sphere
     * maps made from it for the views */
    if (r == ADV_OK && !s.captured) {
        r = adv_cube_capture_render(
            &s.cube, centre,
            &(adv_cube_render_desc){ .draw = draw_face, .znear = 0.05f, .zfar = ZFAR });
        s.captured = r == ADV_OK;
    }
    if (r == ADV_OK)
        r = adv_sphere_map_gl_build(&s.now, s.cube.color_tex, (const float*)ctx->view);
    if (r == ADV_OK)
        r = adv_sphere_map_gl_build(&s.old, s.cube.color_tex, (const float*)old_view);
    glBindFramebuffer(GL_FRAMEBUFFER, ctx->fbo);
    for (int k = 0; k < 4 && r == ADV_OK; k++)
        r = draw_panel(ctx, k, old_view);
    adv_demo_panels_end(ctx);
    if (r != ADV_OK)
        adv_logf(ADV_LOG_ERROR, "envmap: %s", adv_result_string(r));
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_text_deinit(&s.text);
    adv_envmap_gl_deinit(&s.mirror);
    adv_sphere_map_gl_deinit(&s.old);
    adv_sphere_map_gl_deinit(&s.now);
    adv_cube_capture_deinit(&s.cube);
    adv_gl_mesh_deinit(&s.square);
    adv_gl_mesh_deinit(&s.torus);
    adv_gl_mesh_deinit(&s.ball);
    demo_prop_meshes_deinit(&s.props);
    adv_classic_deinit(&s.classic);
    s = (struct state){ 0 };
}

const adv_demo adv_demo_envmap = {
    .name = "envmap",
    .section = "5.14",
    .title = "Environment Mapping",
    .summary = "A mirror among spheres and tori, reflection vectors per pixel: a cube map and "
               "a sphere map made for the view agree; a sphere map made for a view the eye has "
               "moved away from gives the old view's reflections, or shows its rim.",
    .params = params,
    .param_count = P_COUNT,
    .camera = { .fovy = FOVY,
                .near_plane = ZNEAR,
                .far_plane = ZFAR,
                .orbit = { .yaw = 25.0f,
                           .pitch = 16.0f,
                           .distance = 6.0f,
                           .target = { 0.0f, 0.9f, 0.0f } } },
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
