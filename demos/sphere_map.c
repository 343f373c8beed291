/* sphere_map: a mirrored ball in the middle of a ring of coloured spheres and tori over a
 * checkered floor (course 9.3.2). Every frame the scene around the ball (all but the ball)
 * is rendered into the six faces of a cube map from the ball's centre, a sphere map is built
 * from them for the current view, and the ball is drawn with sphere-map texgen -- or, with
 * map=cube, with reflection-map texgen and the cube map itself. The ring turns, so the
 * reflections follow it; the inset shows the sphere map the ball is textured with. The
 * technique is advgl/sphere_map_gl.h. */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/shapes_gl.h>
#include <advgl/sphere_map_gl.h>
#include <advgl/text.h>

#include <stdio.h>
#include <string.h>

#include "props.h"

enum { P_MAP, P_FACE_SIZE, P_MAP_SIZE, P_ORBIT, P_INSET, P_COUNT };
enum { MAP_SPHERE, MAP_CUBE };

static const char* const map_choices[] = { "sphere", "cube", NULL };

static const adv_param params[P_COUNT] = {
    [P_MAP] = { "map", "what the ball is textured with: the sphere map (texgen) or the cube map",
                ADV_PARAM_CHOICE, MAP_SPHERE, 0, 0, 0, map_choices },
    [P_FACE_SIZE] = { "face_size", "texels per cube face edge", ADV_PARAM_INT, 256, 16, 1024, 16,
                      NULL },
    [P_MAP_SIZE] = { "map_size", "texels across the sphere map", ADV_PARAM_INT, 256, 16, 1024, 16,
                     NULL },
    [P_ORBIT] = { "orbit", "how fast the ring of objects turns (degrees per second)",
                  ADV_PARAM_FLOAT, 20.0f, -180.0f, 180.0f, 5.0f, NULL },
    [P_INSET] = { "inset", "show the sphere map in a corner", ADV_PARAM_BOOL, 1, 0, 1, 1, NULL },
};

#define FOVY  40.0f
#define ZNEAR 0.2f
#define ZFAR  60.0f

static const float background[4] = { 0.55f, 0.62f, 0.72f, 1 };
static const float centre[3] = { 0.0f, 1.0f, 0.0f }; /* the mirrored ball's */
#define BALL_RADIUS 0.9f

/* The ring around the ball (demo_mirror_ring, turned about y by the orbit angle). */
enum { RING = DEMO_MIRROR_RING };

static struct state {
    adv_classic classic;
    adv_classic_state st;
    demo_prop_meshes props;
    adv_gl_mesh ball, square;
    adv_cube_capture cube;
    adv_sphere_map_gl map;
    adv_text text;
    demo_prop turned[RING]; /* the ring, turned for this frame */
} s;

/* Capture and map at the sizes the parameters ask for (made again when they change). */
static adv_result fit_maps(const adv_demo_ctx* ctx)
{
    int face = adv_demo_param_int(ctx, P_FACE_SIZE), size = adv_demo_param_int(ctx, P_MAP_SIZE);
    adv_result r = ADV_OK;
    if (s.cube.size != face) {
        adv_cube_capture_deinit(&s.cube);
        r = adv_cube_capture_init(&s.cube,
                                  &(adv_cube_capture_desc){ .size = face, .mipmaps = true });
    }
    if (r == ADV_OK && s.map.size != size) {
        adv_sphere_map_gl_deinit(&s.map);
        r = adv_sphere_map_gl_init(&s.map,
                                   &(adv_sphere_map_gl_desc){ .size = size, .mipmaps = true });
    }
    return r;
}

static adv_result init(adv_demo_ctx* ctx)
{
    demo_mirror_state_init(&s.st);
    adv_result r = adv_classic_init(&s.classic);
    if (r == ADV_OK)
        r = demo_prop_meshes_init(&s.props, "sphere_map floor");
    if (r == ADV_OK) /* fine enough that per-vertex texgen is smooth */
        r = adv_gl_mesh_init_sphere(
            &s.ball, &(adv_sphere_desc){ .radius = BALL_RADIUS, .slices = 96, .stacks = 48 });
    if (r == ADV_OK)
        r = adv_gl_mesh_init_square(&s.square, 1.0f);
    if (r == ADV_OK)
        r = adv_text_init(&s.text);
    if (r == ADV_OK)
        r = fit_maps(ctx);
    return r;
}

/* Everything but the ball, seen with view and proj: into a cube face or the output. */
static void draw_scene(mat4 view, mat4 proj)
{
    glClearColor(background[0], background[1], background[2], background[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    demo_draw_mirror_scene(&s.classic, &s.st, &s.props, s.turned, RING, view, proj);
}

static adv_result draw_face(void* user, const float view[16], const float proj[16])
{
    (void)user;
    mat4 v, p;
    memcpy(v, view, sizeof v);
    memcpy(p, proj, sizeof p);
    draw_scene(v, p);
    return ADV_OK;
}

/* The mirrored ball: texgen into the sphere map, or reflection vectors into the cube. */
static void draw_ball(const adv_demo_ctx* ctx, int map)
{
    mat4 model;
    glm_translate_make(model, (vec3){ centre[0], centre[1], centre[2] });
    glm_mat4_mul((vec4*)ctx->view, model, s.st.modelview);
    s.st.lighting = false;
    s.st.texenv = ADV_TEXENV_REPLACE;
    if (map == MAP_SPHERE) {
        s.st.texture_target = ADV_TEXTURE_2D;
        s.st.texture = s.map.target.color_tex;
        s.st.texgen[0] = s.st.texgen[1] = ADV_TEXGEN_SPHERE_MAP;
    } else {
        s.st.texture_target = ADV_TEXTURE_CUBE;
        s.st.texture = s.cube.color_tex;
        s.st.texgen[0] = s.st.texgen[1] = s.st.texgen[2] = ADV_TEXGEN_REFLECTION_MAP;
        adv_sphere_map_eye_to_world((float*)s.st.texture_matrix, (const float*)ctx->view);
        glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    }
    glEnable(GL_DEPTH_TEST);
    adv_classic_draw(&s.classic, &s.st, &s.ball);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    s.st.texgen[0] = s.st.texgen[1] = s.st.texgen[2] = ADV_TEXGEN_OFF;
    s.st.texenv = ADV_TEXENV_MODULATE;
    glm_mat4_identity(s.st.texture_matrix);
}

/* The sphere map in the top-right corner, a quarter of the output's height. */
static void draw_inset(const adv_demo_ctx* ctx)
{
    int side = ctx->height / 4, pad = 6;
    adv_panel inset = { ctx->width - side - pad, ctx->height - side - pad, side, side, 1.0f };
    adv_demo_panel_set(&inset);
    glClearColor(0.1f, 0.1f, 0.12f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    adv_classic_state st;
    adv_classic_state_default(&st);
    st.texture_target = ADV_TEXTURE_2D;
    st.texture = s.map.target.color_tex;
    st.texenv = ADV_TEXENV_REPLACE;
    adv_classic_draw(&s.classic, &st, &s.square);
    adv_text_draw(&s.text, 2, 2, "sphere map", &(adv_text_style){ .scale = 1 });
    adv_demo_panels_end(ctx);
}

static void frame(adv_demo_ctx* ctx)
{
    adv_result r = fit_maps(ctx);
    /* The ring turned about the ball for this frame. */
    float angle = glm_rad(adv_demo_param_float(ctx, P_ORBIT) * (float)ctx->time);
    for (int i = 0; i < RING; i++) {
        s.turned[i] = demo_mirror_ring[i];
        float x = demo_mirror_ring[i].position[0], z = demo_mirror_ring[i].position[2];
        s.turned[i].position[0] = x * cosf(angle) + z * sinf(angle);
        s.turned[i].position[2] = -x * sinf(angle) + z * cosf(angle);
    }
    int map = adv_demo_param_choice(ctx, P_MAP);
    bool inset = adv_demo_param_bool(ctx, P_INSET);
    /* 1. the six faces from the ball's centre; 2. the sphere map for this view */
    if (r == ADV_OK)
        r = adv_cube_capture_render(
            &s.cube, centre,
            &(adv_cube_render_desc){ .draw = draw_face, .znear = 0.05f, .zfar = ZFAR });
    if (r == ADV_OK && (map == MAP_SPHERE || inset))
        r = adv_sphere_map_gl_build(&s.map, s.cube.color_tex, (const float*)ctx->view);
    /* 3. the scene, and the ball reflecting it */
    glBindFramebuffer(GL_FRAMEBUFFER, ctx->fbo);
    glViewport(0, 0, ctx->width, ctx->height);
    draw_scene(ctx->view, ctx->proj);
    if (r == ADV_OK)
        draw_ball(ctx, map);
    if (r == ADV_OK && inset)
        draw_inset(ctx);
    char label[96];
    snprintf(label, sizeof label, "%s map, faces %d^2", map == MAP_SPHERE ? "sphere" : "cube",
             s.cube.size);
    adv_text_draw(&s.text, 6, 6, label, NULL);
    if (r != ADV_OK)
        adv_logf(ADV_LOG_ERROR, "sphere_map: %s", adv_result_string(r));
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_text_deinit(&s.text);
    adv_sphere_map_gl_deinit(&s.map);
    adv_cube_capture_deinit(&s.cube);
    adv_gl_mesh_deinit(&s.square);
    adv_gl_mesh_deinit(&s.ball);
    demo_prop_meshes_deinit(&s.props);
    adv_classic_deinit(&s.classic);
}

const adv_demo adv_demo_sphere_map = {
    .name = "sphere_map",
    .section = "9.3.2",
    .title = "Sphere Mapping",
    .summary = "A mirrored ball among spheres and tori: each frame the scene is rendered into "
               "a cube map from the ball's centre and a sphere map is built from it for the "
               "view (inset); the ball reflects the ring and the floor around it.",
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
