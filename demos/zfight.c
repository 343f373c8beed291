/* zfight: a floor of coloured bands lying `gap` above a dark blue floor, both receding to the
 * horizon, drawn with the same far plane and two near planes: 1 (top panel, the course's
 * advice: move the near plane out as far as the scene allows) and the parameter `near`
 * (bottom panel). The depth buffer's resolution grows with d^2 / near (course 4.3,
 * advgl/depth_precision.h); where it passes the two surfaces' separation along the line of
 * sight, both store the same depth, the blue floor drawn first wins the GL_LESS test and
 * shows through the bands in stippled z-fighting. The log says at which distance that
 * begins for each panel. */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/depth_precision.h>

#include <math.h>

enum { P_NEAR, P_GAP, P_COUNT };

static const adv_param params[P_COUNT] = {
    [P_NEAR] = { "near", "near plane distance of the bottom panel", ADV_PARAM_FLOAT, 0.01f, 0.001f,
                 2, 0.01f, NULL },
    [P_GAP] = { "gap", "height of the bands above the floor (world units)", ADV_PARAM_FLOAT,
                0.00004f, 0.00001f, 0.002f, 0.00002f, NULL },
};

enum { BANDS = 40, DEPTH_BITS = 24 };
static const float far_plane = 1000.0f;
static const float reference_near = 1.0f;
static const float floor_half_width = 500.0f;
static const float sky[4] = { 0.78f, 0.84f, 0.9f, 1 };
static const float floor_colour[4] = { 0.1f, 0.12f, 0.45f, 1 };
static const float band_colours[4][4] = {
    { 0.9f, 0.2f, 0.15f, 1 },
    { 0.95f, 0.8f, 0.2f, 1 },
    { 0.25f, 0.75f, 0.3f, 1 },
    { 0.95f, 0.95f, 0.92f, 1 },
};

static struct state {
    adv_classic classic;
    adv_classic_state st;
    adv_gl_mesh floor, bands;
} s;

/* Near edge of band k: lengths grow geometrically so that they look alike in perspective. */
static float band_start(int k) { return 0.8f * powf(1.15f, (float)k) - 0.8f; }

/* A quad in the plane y = 0 from z = -z0 to z = -z1, counter-clockwise seen from above. */
static void floor_quad(float* pos, float z0, float z1)
{
    const float w = floor_half_width;
    const float q[18] = { -w, 0, -z0, w, 0, -z0, w, 0, -z1, -w, 0, -z0, w, 0, -z1, -w, 0, -z1 };
    for (int i = 0; i < 18; i++)
        pos[i] = q[i];
}

static adv_result init_bands(void)
{
    static float pos[BANDS * 18], col[BANDS * 24];
    for (int k = 0; k < BANDS; k++) {
        floor_quad(pos + 18 * k, band_start(k), band_start(k + 1));
        for (int v = 0; v < 6; v++)
            for (int c = 0; c < 4; c++)
                col[24 * k + 4 * v + c] = band_colours[k % 4][c];
    }
    return adv_gl_mesh_init(&s.bands, &(adv_gl_mesh_desc){ .positions = pos,
                                                           .colors = col,
                                                           .vertex_count = BANDS * 6,
                                                           .label = "zfight bands" });
}

/* The eye height h over the floor: a ray that meets the floor at distance d meets the bands
 * gap * d / h earlier, so z-fighting starts where the depth resolution reaches that. */
static float eye_height(const adv_demo_ctx* ctx)
{
    const adv_orbit* o = &ctx->orbit;
    return o->target[1] + o->distance * sinf(glm_rad(o->pitch));
}

/* The first distance (in steps of 1%) where adv_depth_resolution exceeds the separation
 * along the line of sight, or 0 when none before the far plane. */
static double zfight_onset(double znear, double gap, double height)
{
    adv_depth_desc d = { .znear = znear, .zfar = far_plane, .bits = DEPTH_BITS };
    for (double dist = 2 * znear; dist < far_plane; dist *= 1.01) {
        double res = 0;
        if (adv_depth_resolution(&d, dist, &res) != ADV_OK)
            return 0;
        if (res > gap * dist / height)
            return dist;
    }
    return 0;
}

static void log_onsets(const adv_demo_ctx* ctx)
{
    double h = eye_height(ctx), gap = adv_demo_param_float(ctx, P_GAP);
    const float nears[2] = { reference_near, adv_demo_param_float(ctx, P_NEAR) };
    for (int i = 0; i < 2; i++) {
        double onset = zfight_onset(nears[i], gap, h);
        if (onset > 0)
            adv_logf(ADV_LOG_INFO, "zfight: near %g, gap %g: z-fighting from distance %.1f",
                     nears[i], gap, onset);
        else
            adv_logf(ADV_LOG_INFO,
                     "zfight: near %g, gap %g: no z-fighting before the far "
                     "plane (%g)",
                     nears[i], gap, far_plane);
    }
}

static adv_result init(adv_demo_ctx* ctx)
{
    adv_classic_init(&s.classic);
    adv_classic_state_default(&s.st);
    float pos[18];
    floor_quad(pos, 0, far_plane);
    adv_result r = adv_gl_mesh_init(
        &s.floor,
        &(adv_gl_mesh_desc){ .positions = pos, .vertex_count = 6, .label = "zfight floor" });
    if (r == ADV_OK)
        r = init_bands();
    if (r == ADV_OK)
        log_onsets(ctx);
    return r;
}

/* The floor first, then the bands gap above it: both GL_LESS, so where they store the same
 * depth the floor stays. */
static void draw_scene(adv_demo_ctx* ctx, float aspect, float znear)
{
    glm_perspective(glm_rad(40.0f), aspect, znear, far_plane, s.st.projection);
    glm_mat4_copy(ctx->view, s.st.modelview);
    for (int c = 0; c < 4; c++)
        s.st.color[c] = floor_colour[c];
    adv_classic_draw(&s.classic, &s.st, &s.floor);
    mat4 lift;
    glm_translate_make(lift, (vec3){ 0, adv_demo_param_float(ctx, P_GAP), 0 });
    glm_mat4_mul(ctx->view, lift, s.st.modelview);
    adv_classic_draw(&s.classic, &s.st, &s.bands);
}

static void frame(adv_demo_ctx* ctx)
{
    glClearColor(sky[0], sky[1], sky[2], sky[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    const float nears[2] = { reference_near, adv_demo_param_float(ctx, P_NEAR) };
    for (int row = 0; row < 2; row++) {
        float aspect = adv_demo_panel(ctx, 0, row, 1, 2, 4).aspect;
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        draw_scene(ctx, aspect, nears[row]);
    }
    adv_demo_panels_end(ctx);
    glDisable(GL_DEPTH_TEST);
}

static bool event(adv_demo_ctx* ctx, const adv_event* ev)
{
    if (ev->type != ADV_EVENT_PARAM_CHANGED)
        return false;
    log_onsets(ctx);
    return true;
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_gl_mesh_deinit(&s.floor);
    adv_gl_mesh_deinit(&s.bands);
    adv_classic_deinit(&s.classic);
}

const adv_demo adv_demo_zfight = {
    .name = "zfight",
    .section = "4.3",
    .title = "The Z Coordinate and Perspective Projection: z-fighting",
    .summary = "Coloured bands just above a blue floor, near plane 1 (top) and `near` "
               "(bottom): with a near plane close to the eye the floor stipples through.",
    .params = params,
    .param_count = P_COUNT,
    .camera = { .orbit = { .yaw = 30, .pitch = 12, .distance = 6.0f, .target = { 0, 0.3f, -4 } } },
    .init = init,
    .frame = frame,
    .event = event,
    .cleanup = cleanup,
};
