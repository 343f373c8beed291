/* stereo: a stereo pair of a few lit objects around the fusion distance (one in front of the
 * screen plane, one on it, two behind it, on a checkered floor), from the rig of
 * advgl/stereo.h in physical units: the output is taken to be a monitor 0.5 m wide seen from
 * 0.6 m, the scene is in metres. Layouts: a red/cyan anaglyph (left eye red), side by side
 * (left eye left: parallel viewing) or over/under (left eye on top). The object on the screen
 * plane has no colour fringes in the anaglyph; the others are split by the parallax the
 * header derives. method=toe_in shows the course's "less correct" rotation: vertical fringes
 * in the corners as well.
 *
 * Quad-buffered stereo: the demo sets adv_demo.stereo, so in a window the driver asks for a
 * stereo visual (GLFW_STEREO) and, where the window system grants one, gives the demo a
 * second output for the right eye (ctx->fbo_right) and shows the two on GL_BACK_LEFT and
 * GL_BACK_RIGHT. layout=auto (the default) then draws each eye whole into its own output;
 * without a stereo visual -- headless, Xvfb, most desktops -- auto is the anaglyph. The log
 * says which (ADVGL_LOG=info). */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/pattern.h>
#include <advgl/shapes_gl.h>
#include <advgl/stereo_gl.h>
#include <advgl/texture.h>

#include "props.h"

enum { P_METHOD, P_LAYOUT, P_IOD, P_FUSION, P_COUNT };
enum { LAYOUT_AUTO, LAYOUT_ANAGLYPH, LAYOUT_SIDE_BY_SIDE, LAYOUT_OVER_UNDER };

static const char* const method_names[] = { "correct", "toe_in", NULL };
static const char* const layout_names[] = { "auto", "anaglyph", "side_by_side", "over_under",
                                            NULL };

static const adv_param params[P_COUNT] = {
    [P_METHOD] = { "method", "correct (off-axis frustum) or toe_in (rotated eyes)",
                   ADV_PARAM_CHOICE, 0, 0, 1, 1, method_names },
    [P_LAYOUT] = { "layout",
                   "how the two eyes share the output (auto: quad-buffered when the "
                   "window has a stereo visual, else anaglyph)",
                   ADV_PARAM_CHOICE, 0, 0, 3, 1, layout_names },
    [P_IOD] = { "iod", "interocular distance, metres", ADV_PARAM_FLOAT, 0.065f, 0.005f, 0.2f,
                0.005f, NULL },
    [P_FUSION] = { "fusion", "fusion distance (appears on the screen), metres", ADV_PARAM_FLOAT,
                   0.6f, 0.25f, 2.5f, 0.05f, NULL },
};

/* The display: metres per output pixel (a 0.5 m wide monitor) and the viewer's distance. */
static const double monitor_width = 0.5, viewer_distance = 0.6;
static const double znear = 0.05, zfar = 10;
static const float background[4] = { 0.5f, 0.5f, 0.5f, 1 };

/* The objects, in metres around the orbit target (0.6 m from the viewer): distance from the
 * viewer 0.38 (in front of the screen), 0.6 (on it), 1.0 and 1.7 (behind it). */
static const demo_prop objects[] = {
    { false, { -0.04f, -0.04f, 0.22f }, 0, { 0.85f, 0.8f, 0.55f } },
    { true, { 0.03f, 0.01f, 0.0f }, 70, { 0.7f, 0.75f, 0.85f } },
    { false, { 0.13f, 0.03f, -0.4f }, 0, { 0.6f, 0.85f, 0.65f } },
    { true, { -0.2f, 0.09f, -1.1f }, 60, { 0.9f, 0.7f, 0.75f } },
};
enum { OBJECTS = sizeof objects / sizeof objects[0] };
static const float floor_y = -0.12f;

static struct state {
    adv_classic classic;
    adv_classic_state st;
    adv_gl_mesh sphere, torus, floor;
    adv_texture checker;
} s;

static void report_quad_buffer(const adv_demo_ctx* ctx)
{
    if (ctx->fbo_right)
        adv_logf(ADV_LOG_INFO, "stereo: quad-buffered visual: layout auto draws the left eye "
                               "to GL_BACK_LEFT, the right eye to GL_BACK_RIGHT");
    else
        adv_logf(ADV_LOG_INFO,
                 "stereo: no quad-buffered stereo visual (%s): layout auto is "
                 "the anaglyph",
                 ctx->windowed ? "the window system offers none" : "headless");
}

static adv_result init(adv_demo_ctx* ctx)
{
    report_quad_buffer(ctx);
    adv_classic_init(&s.classic);
    adv_classic_state_default(&s.st);
    s.st.lights[0].enabled = true;
    adv_result r = adv_gl_mesh_init_sphere(&s.sphere, &(adv_sphere_desc){ .radius = 0.035f });
    if (r == ADV_OK)
        r = adv_gl_mesh_init_torus(
            &s.torus, &(adv_torus_desc){ .major_radius = 0.05f, .minor_radius = 0.017f });
    if (r == ADV_OK)
        r = adv_gl_mesh_init_square(&s.floor, 12.0f);
    adv_image img = { 0 };
    if (r == ADV_OK)
        r = adv_pattern_checker(&img, 64, 64, 32, (float[4]){ 0.68f, 0.68f, 0.66f, 1 },
                                (float[4]){ 0.42f, 0.42f, 0.44f, 1 });
    if (r == ADV_OK)
        r = adv_texture_init(&s.checker, &img,
                             &(adv_texture_desc){ .mipmaps = true, .label = "stereo floor" });
    adv_image_deinit(&img);
    return r;
}

/* The rig for a viewport of width x height pixels: its physical size is its pixels times the
 * monitor's pixel pitch, so each panel of a side-by-side pair is a viewing area of its own. */
static adv_stereo_desc rig_for(const adv_demo_ctx* ctx, int width, int height)
{
    double pitch = monitor_width / ctx->width;
    return (adv_stereo_desc){ .screen_width = width * pitch,
                              .screen_height = height * pitch,
                              .viewer_distance = viewer_distance,
                              .iod = adv_demo_param_float(ctx, P_IOD),
                              .fusion_distance = adv_demo_param_float(ctx, P_FUSION),
                              .znear = znear,
                              .zfar = zfar,
                              .method = (adv_stereo_method)adv_demo_param_choice(ctx, P_METHOD) };
}

/* One eye's image into the current viewport: modelview = eye view * viewing * modeling. */
static void draw_view(void* user, adv_stereo_eye eye, const adv_stereo_view* v)
{
    (void)eye;
    adv_demo_ctx* ctx = user;
    adv_stereo_view eye_view = *v; /* cglm takes no const matrices */
    glm_mat4_copy(eye_view.projection, s.st.projection);
    mat4 world_view;
    glm_mat4_mul(eye_view.view, ctx->view, world_view);
    adv_classic_set_light_position(&s.st, 0, (float[4]){ 0.4f, 1.0f, 0.8f, 0 }, world_view);
    demo_draw_props(&s.classic, &s.st, objects, OBJECTS, &s.sphere, &s.torus, world_view,
                    (demo_prop_look){ .specular = 0.4f, .shininess = 30 });
    /* a 3 m x 3 m floor below the objects */
    demo_draw_floor(&s.classic, &s.st, &s.floor, s.checker.id, world_view,
                    (const float[3]){ 0, floor_y, -1.2f }, 1.5f);
}

/* One eye alone into the current viewport, width x height pixels. */
static void draw_eye(adv_demo_ctx* ctx, adv_stereo_eye eye, int width, int height)
{
    adv_stereo_desc rig = rig_for(ctx, width, height);
    adv_stereo_view v;
    if (adv_stereo_eye_compute(&v, eye, &rig) == ADV_OK) /* else logged; the parameter ranges
                                                            keep the rig valid */
        draw_view(ctx, eye, &v);
}

/* Left eye in the first panel (left or top), right eye in the second. */
static void draw_panels(adv_demo_ctx* ctx, bool side_by_side)
{
    for (int eye = 0; eye < 2; eye++) {
        adv_panel p = side_by_side ? adv_demo_panel(ctx, eye, 0, 2, 1, 4)
                                   : adv_demo_panel(ctx, 0, eye, 1, 2, 4);
        glClearColor(background[0], background[1], background[2], 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        draw_eye(ctx, (adv_stereo_eye)eye, p.width, p.height);
    }
    adv_demo_panels_end(ctx);
}

/* Each eye whole into its own output: the driver shows them on the two back buffers. */
static void draw_quad_buffered(adv_demo_ctx* ctx)
{
    const GLuint outputs[2] = { ctx->fbo, ctx->fbo_right };
    for (int eye = 0; eye < 2; eye++) {
        glBindFramebuffer(GL_FRAMEBUFFER, outputs[eye]);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        draw_eye(ctx, (adv_stereo_eye)eye, ctx->width, ctx->height);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, ctx->fbo);
}

static void frame(adv_demo_ctx* ctx)
{
    int layout = adv_demo_param_choice(ctx, P_LAYOUT);
    if (layout == LAYOUT_AUTO && ctx->fbo_right) {
        glClearColor(background[0], background[1], background[2], 1);
        glEnable(GL_DEPTH_TEST);
        draw_quad_buffered(ctx);
        glDisable(GL_DEPTH_TEST);
        return;
    }
    bool anaglyph = layout == LAYOUT_ANAGLYPH || layout == LAYOUT_AUTO;
    float shade = anaglyph ? 1.0f : 0.15f; /* the gap between panels is dark */
    glClearColor(background[0] * shade, background[1] * shade, background[2] * shade, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    if (anaglyph) {
        adv_stereo_desc rig = rig_for(ctx, ctx->width, ctx->height);
        adv_stereo_anaglyph_draw(&rig, &(adv_anaglyph_desc){ .draw = draw_view, .user = ctx });
    } else {
        draw_panels(ctx, layout == LAYOUT_SIDE_BY_SIDE);
    }
    glDisable(GL_DEPTH_TEST);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_texture_deinit(&s.checker);
    adv_gl_mesh_deinit(&s.sphere);
    adv_gl_mesh_deinit(&s.torus);
    adv_gl_mesh_deinit(&s.floor);
    adv_classic_deinit(&s.classic);
}

const adv_demo adv_demo_stereo = {
    .name = "stereo",
    .section = "4.1",
    .title = "Stereo Viewing",
    .summary = "A stereo pair in physical units (0.5 m monitor at 0.6 m): objects in front of, "
               "on and behind the screen plane; quad-buffered where the window has a stereo "
               "visual, else anaglyph, side by side or over/under; correct or toe-in.",
    .params = params,
    .param_count = P_COUNT,
    .stereo = true,
    .camera = { .near_plane = 0.05f,
                .far_plane = 10.0f,
                .orbit = { .yaw = 0, .pitch = 4, .distance = 0.6f, .target = { 0, 0, 0 } } },
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
