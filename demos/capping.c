/* capping: capping clipped solids with the stencil buffer (course section 3.5). A torus
 * (concave), a hollow ball (a shelled solid: an outer and an inner sphere on one stencil
 * bit) and a box, in gold, cut by one clip plane that sways and
 * slides with time. Where the plane lies inside a solid the stencil's parity lets a cap
 * through: two ovals on the torus, a ring with the cavity showing through its hole on the
 * ball, a polygon on the box. Turn `caps` off to see what the cut looks like without them:
 * the dark inside walls. The technique is adv_capping (advgl/capping.h). */
#include <advgl/capping.h>
#include <advgl/demo.h>
#include <advgl/shapes_gl.h>
#include <advgl/solids.h>

#include <math.h>

enum { P_ANGLE, P_TILT, P_OFFSET, P_SPEED, P_CAP, P_CAPS, P_COUNT };

static const char* const cap_names[] = { "red",    "ruby",  "emerald", "turquoise",
                                         "chrome", "pearl", NULL };

static const adv_param params[P_COUNT] = {
    [P_ANGLE] = { "angle", "plane normal's turn about the vertical (degrees)", ADV_PARAM_FLOAT, 0,
                  -60, 60, 4, NULL },
    [P_TILT] = { "tilt", "plane normal's tilt (degrees), the middle of its rocking",
                 ADV_PARAM_FLOAT, 15, -60, 60, 5, NULL },
    [P_OFFSET] = { "offset", "plane's distance from the centre of the scene, mean of the slide",
                   ADV_PARAM_FLOAT, 0, -1, 1, 0.05f, NULL },
    [P_SPEED] = { "speed", "animation speed (0: the plane stands still)", ADV_PARAM_FLOAT, 1, 0, 4,
                  0.25f, NULL },
    [P_CAP] = { "cap", "cap material", ADV_PARAM_CHOICE, 0, 0, 5, 1, cap_names },
    [P_CAPS] = { "caps", "draw the caps (off: the open cut)", ADV_PARAM_BOOL, 1, 0, 1, 1, NULL },
};

enum { SOLIDS = 4 }; /* torus, ball (outer and inner shell), box */

static struct state {
    adv_capping capping;
    adv_classic_state lighting;
    adv_gl_mesh torus, sphere, box;
    adv_material gold, gold_inside, red;
} s;

static adv_result upload(adv_gl_mesh* m, adv_result built, adv_mesh* src)
{
    adv_result r = built == ADV_OK ? adv_gl_mesh_init_from_mesh(m, src, NULL) : built;
    adv_mesh_deinit(src);
    return r;
}

static void init_materials(void)
{
    s.gold = *adv_material_find("polished_gold");
    /* The inside walls: the same gold in shadow, so an open cut reads as hollow. */
    s.gold_inside = s.gold;
    for (int k = 0; k < 3; k++) {
        s.gold_inside.ambient[k] *= 0.35f;
        s.gold_inside.diffuse[k] *= 0.3f;
        s.gold_inside.specular[k] *= 0.2f;
    }
    s.red = (adv_material){ .ambient = { 0.35f, 0.03f, 0.03f, 1 },
                            .diffuse = { 0.85f, 0.08f, 0.06f, 1 },
                            .specular = { 0.35f, 0.3f, 0.3f, 1 },
                            .emission = { 0, 0, 0, 1 },
                            .shininess = 24 };
}

static adv_result init(adv_demo_ctx* ctx)
{
    (void)ctx;
    init_materials();
    adv_classic_state_default(&s.lighting);
    s.lighting.eval = ADV_LIGHTING_PER_FRAGMENT;
    s.lighting.lights[0].enabled = true;
    s.lighting.lights[1].enabled = true;
    for (int k = 0; k < 3; k++) /* a dim fill light from the lower right */
        s.lighting.lights[1].diffuse[k] = 0.35f, s.lighting.lights[1].specular[k] = 0.0f;
    adv_mesh m = { 0 };
    adv_result r = adv_capping_init(&s.capping);
    if (r == ADV_OK)
        r = upload(&s.torus, adv_solid_torus(&m, 1.0f, 0.42f, 96, 48, NULL), &m);
    if (r == ADV_OK)
        r = upload(&s.sphere, adv_solid_sphere(&m, 64, 32, NULL), &m);
    if (r == ADV_OK)
        r = upload(&s.box, adv_solid_box(&m, NULL), &m);
    return r;
}

/* The world plane at time t: its normal turned `angle` about the vertical and `tilt` up or
 * down from -z (so the cut faces the default camera), rocking about the horizontal and
 * sliding along itself, so that it keeps cutting all three solids. */
static void clip_plane(const adv_demo_ctx* ctx, float plane[4])
{
    float t = (float)ctx->time * adv_demo_param_float(ctx, P_SPEED);
    float yaw = glm_rad(adv_demo_param_float(ctx, P_ANGLE));
    float pitch = glm_rad(adv_demo_param_float(ctx, P_TILT) + 25.0f * sinf(0.7f * t));
    plane[0] = -sinf(yaw) * cosf(pitch);
    plane[1] = sinf(pitch);
    plane[2] = -cosf(yaw) * cosf(pitch);
    plane[3] = adv_demo_param_float(ctx, P_OFFSET) + 0.3f * sinf(1.1f * t);
}

static adv_capping_solid solid(const adv_gl_mesh* mesh, vec3 at, float scale, bool joins)
{
    adv_capping_solid c = {
        .mesh = mesh, .material = &s.gold, .inner = &s.gold_inside, .joins_previous = joins
    };
    glm_translate_make(c.model, at);
    glm_scale_uni(c.model, scale);
    return c;
}

static const adv_material* cap_material(const adv_demo_ctx* ctx)
{
    int i = adv_demo_param_choice(ctx, P_CAP);
    return i == 0 ? &s.red : adv_material_find(cap_names[i]);
}

static void frame(adv_demo_ctx* ctx)
{
    glClearColor(0.1f, 0.11f, 0.14f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    adv_classic_set_light_position(&s.lighting, 0, (float[4]){ -0.5f, 0.8f, 1.0f, 0 }, ctx->view);
    adv_classic_set_light_position(&s.lighting, 1, (float[4]){ 0.6f, -0.4f, 0.5f, 0 }, ctx->view);

    adv_capping_solid solids[SOLIDS] = {
        solid(&s.torus, (vec3){ -1.75f, -1.0f, 0 }, 0.8f, false),
        solid(&s.sphere, (vec3){ 0, 1.1f, 0 }, 1.0f, false),
        /* The ball's inner shell, on the same stencil bit: its back faces are the cavity. */
        solid(&s.sphere, (vec3){ 0, 1.1f, 0 }, 0.62f, true),
        solid(&s.box, (vec3){ 1.85f, -1.0f, 0 }, 0.75f, false),
    };
    solids[2].inner = &s.gold;
    glm_rotate_x(solids[0].model, glm_rad(-55.0f), solids[0].model);
    glm_rotate_y(solids[3].model, glm_rad(35.0f), solids[3].model);
    glm_rotate_x(solids[3].model, glm_rad(25.0f), solids[3].model);

    adv_capping_desc desc = { .solids = solids,
                              .solid_count = SOLIDS,
                              .cap = cap_material(ctx),
                              .lighting = &s.lighting,
                              .no_caps = !adv_demo_param_bool(ctx, P_CAPS) };
    glm_mat4_copy(ctx->view, desc.view);
    glm_mat4_copy(ctx->proj, desc.proj);
    clip_plane(ctx, desc.plane);
    adv_capping_draw(&s.capping, &desc); /* failures are logged; the frame stays as it is */
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_gl_mesh_deinit(&s.torus);
    adv_gl_mesh_deinit(&s.sphere);
    adv_gl_mesh_deinit(&s.box);
    adv_capping_deinit(&s.capping);
}

const adv_demo adv_demo_capping = {
    .name = "capping",
    .section = "3.5",
    .title = "Capping Clipped Solids with the Stencil Buffer",
    .summary = "A torus, a hollow ball and a box cut by a moving clip plane; stencil parity "
               "trims a cap to each cross-section (off: the open, hollow cut).",
    .params = params,
    .param_count = P_COUNT,
    .camera = { .fovy = 35, .orbit = { .yaw = 0, .pitch = 12, .distance = 10.0f } },
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
