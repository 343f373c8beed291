/* lighting: the course's named materials (section 8.6) on a grid of spheres, lit by the
 * classic pipeline's chapter 20 equations: a white directional light and a movable warm
 * spotlight; per-vertex (Gouraud) or per-pixel evaluation. Coarse spheres per vertex show why
 * the course's highlight techniques exist: the highlight falls apart between vertices. */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/shapes_gl.h>

enum { P_EVAL, P_SLICES, P_SPOT, P_SPOT_X, P_SPOT_Y, P_CUTOFF, P_EXPONENT, P_COUNT };

enum { EVAL_PER_VERTEX, EVAL_PER_FRAGMENT };
static const char* const eval_names[] = { "per_vertex", "per_fragment", NULL };

static const adv_param params[P_COUNT] = {
    [P_EVAL] = { "eval", "evaluate lighting per vertex (Gouraud) or per fragment", ADV_PARAM_CHOICE,
                 0, 0, 1, 1, eval_names },
    [P_SLICES] = { "slices", "sphere tessellation (slices; stacks are half)", ADV_PARAM_INT, 16, 6,
                   64, 2, NULL },
    [P_SPOT] = { "spot", "the spotlight", ADV_PARAM_BOOL, 1, 0, 1, 1, NULL },
    [P_SPOT_X] = { "spot_x", "spotlight position, x", ADV_PARAM_FLOAT, 0.9f, -3, 3, 0.2f, NULL },
    [P_SPOT_Y] = { "spot_y", "spotlight position, y", ADV_PARAM_FLOAT, 0.4f, -2, 2, 0.2f, NULL },
    [P_CUTOFF] = { "cutoff", "spotlight cutoff angle (degrees)", ADV_PARAM_FLOAT, 22, 2, 90, 2,
                   NULL },
    [P_EXPONENT] = { "exponent", "spotlight exponent", ADV_PARAM_FLOAT, 6, 0, 128, 2, NULL },
};

enum { COLS = 5 };

static struct state {
    adv_classic classic;
    adv_classic_state st;
    adv_gl_mesh sphere;
    int slices;
} s;

static adv_result make_sphere(int slices)
{
    adv_gl_mesh_deinit(&s.sphere);
    s.slices = slices;
    return adv_gl_mesh_init_sphere(&s.sphere,
                                   &(adv_sphere_desc){ .radius = 0.42f,
                                                       .slices = (uint32_t)slices,
                                                       .stacks = (uint32_t)(slices / 2) });
}

static adv_result init(adv_demo_ctx* ctx)
{
    adv_classic_init(&s.classic);
    adv_classic_state_default(&s.st);
    s.st.lighting = true;
    s.st.light_model_ambient[0] = s.st.light_model_ambient[1] = s.st.light_model_ambient[2] = 0.25f;
    /* Light 0: GL's default white light, from the upper left. Light 1: a warm spotlight. */
    s.st.lights[0].enabled = true;
    adv_classic_light* spot = &s.st.lights[1];
    const float warm[4] = { 1.0f, 0.7f, 0.3f, 1.0f };
    for (int k = 0; k < 4; k++)
        spot->diffuse[k] = spot->specular[k] = warm[k];
    return make_sphere(adv_demo_param_int(ctx, P_SLICES));
}

static void place_lights(adv_demo_ctx* ctx)
{
    /* Positions are in world coordinates, transformed by the view now, as glLight does. */
    adv_classic_set_light_position(&s.st, 0, (float[4]){ -0.4f, 0.6f, 1.0f, 0.0f }, ctx->view);
    adv_classic_light* spot = &s.st.lights[1];
    spot->enabled = adv_demo_param_bool(ctx, P_SPOT);
    spot->spot_cutoff = adv_demo_param_float(ctx, P_CUTOFF);
    spot->spot_exponent = adv_demo_param_float(ctx, P_EXPONENT);
    float px = adv_demo_param_float(ctx, P_SPOT_X), py = adv_demo_param_float(ctx, P_SPOT_Y);
    adv_classic_set_light_position(&s.st, 1, (float[4]){ px, py, 3.0f, 1.0f }, ctx->view);
    adv_classic_set_spot_direction(&s.st, 1, (float[3]){ -px * 0.25f, -py * 0.25f, -1.0f },
                                   ctx->view);
}

static void frame(adv_demo_ctx* ctx)
{
    if (adv_demo_param_int(ctx, P_SLICES) != s.slices)
        make_sphere(adv_demo_param_int(ctx, P_SLICES));
    glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);

    s.st.eval = adv_demo_param_choice(ctx, P_EVAL) == EVAL_PER_FRAGMENT ? ADV_LIGHTING_PER_FRAGMENT
                                                                        : ADV_LIGHTING_PER_VERTEX;
    glm_mat4_copy(ctx->proj, s.st.projection);
    place_lights(ctx);

    size_t count;
    const adv_named_material* mats = adv_materials(&count);
    int rows = (int)((count + COLS - 1) / COLS);
    for (size_t i = 0; i < count; i++) {
        float x = (float)(i % COLS) - (COLS - 1) * 0.5f;
        float y = (rows - 1) * 0.5f - (float)(i / COLS);
        mat4 model;
        glm_translate_make(model, (vec3){ x, y, 0.0f });
        glm_mat4_mul(ctx->view, model, s.st.modelview);
        adv_classic_set_material(&s.st, 2, &mats[i].material);
        adv_classic_draw(&s.classic, &s.st, &s.sphere);
    }
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_gl_mesh_deinit(&s.sphere);
    adv_classic_deinit(&s.classic);
}

const adv_demo adv_demo_lighting = {
    .name = "lighting",
    .section = "8.6",
    .title = "Choosing Material Properties",
    .summary = "The course's named materials on spheres, chapter 20 lighting per vertex or per "
               "pixel, with a movable spotlight.",
    .params = params,
    .param_count = P_COUNT,
    .camera = { .fovy = 35, .orbit = { .yaw = 0, .pitch = 0, .distance = 9.0f } },
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
