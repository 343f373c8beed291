/* fog: the three GL fog modes (columns: linear, exp, exp2) computed from the eye-space
 * distance (top row) and from window z (bottom row), over a row of spheres receding on a
 * checkered floor. Window z is not linear in distance (course 4.3): the bottom row's fog
 * crowds against the near plane and barely changes farther out, and moving the near plane
 * (parameter `near`) changes it, while the top row does not care. */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/pattern.h>
#include <advgl/shapes_gl.h>
#include <advgl/texture.h>

enum { P_NEAR, P_DENSITY, P_COUNT };

static const adv_param params[P_COUNT] = {
    [P_NEAR] = { "near", "near plane distance", ADV_PARAM_FLOAT, 0.5f, 0.05f, 3, 0.05f, NULL },
    [P_DENSITY] = { "density", "exp and exp2 density per unit of eye distance", ADV_PARAM_FLOAT,
                    0.09f, 0.01f, 0.5f, 0.01f, NULL },
};

enum { SPHERES = 9 };
static const float fog_colour[4] = { 0.72f, 0.76f, 0.8f, 1.0f };
static const float far_plane = 40.0f;

static struct state {
    adv_classic classic;
    adv_classic_state st;
    adv_gl_mesh sphere, floor;
    adv_texture checker;
} s;

static adv_result init(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_classic_init(&s.classic);
    adv_classic_state_default(&s.st);
    s.st.lights[0].enabled = true;
    for (int k = 0; k < 4; k++)
        s.st.fog_color[k] = fog_colour[k];
    adv_result r = adv_gl_mesh_init_sphere(&s.sphere, &(adv_sphere_desc){ .radius = 0.8f });
    if (r == ADV_OK)
        r = adv_gl_mesh_init_square(&s.floor, 24.0f);
    adv_image img = { 0 };
    if (r == ADV_OK)
        r = adv_pattern_checker(&img, 64, 64, 32, (float[4]){ 0.85f, 0.85f, 0.8f, 1 },
                                (float[4]){ 0.3f, 0.3f, 0.32f, 1 });
    if (r == ADV_OK)
        r = adv_texture_init(&s.checker, &img,
                             &(adv_texture_desc){ .mipmaps = true, .label = "fog floor" });
    adv_image_deinit(&img);
    return r;
}

/* Fog parameters for panel (mode, coord). Window z runs 0..1 over near..far, so its start,
 * end and density are in those units: the same numbers mean very different fog. */
static void set_fog(adv_fog_mode mode, adv_fog_coord coord, float density)
{
    s.st.fog = mode;
    s.st.fog_coord = coord;
    bool window = coord == ADV_FOG_COORD_WINDOW_Z;
    s.st.fog_start = window ? 0.0f : 1.0f;
    s.st.fog_end = window ? 1.0f : far_plane * 0.75f;
    s.st.fog_density = window ? density * far_plane * 0.5f : density;
}

static void draw_scene(adv_demo_ctx* ctx)
{
    s.st.lighting = true;
    s.st.texture_target = ADV_TEXTURE_NONE;
    adv_classic_set_light_position(&s.st, 0, (float[4]){ 0.3f, 1.0f, 0.6f, 0 }, ctx->view);
    for (int i = 0; i < SPHERES; i++) {
        mat4 model;
        glm_translate_make(model, (vec3){ (i % 2 ? 1.3f : -1.3f), 0.8f, -2.0f - 3.5f * i });
        glm_mat4_mul(ctx->view, model, s.st.modelview);
        float hue = (float)i / SPHERES;
        adv_material m = adv_material_default();
        m.diffuse[0] = 0.9f - 0.6f * hue, m.diffuse[1] = 0.35f + 0.4f * hue, m.diffuse[2] = 0.25f;
        m.specular[0] = m.specular[1] = m.specular[2] = 0.5f, m.shininess = 40;
        adv_classic_set_material(&s.st, 2, &m);
        adv_classic_draw(&s.classic, &s.st, &s.sphere);
    }
    /* The floor: a 48 x 48 square lying in y = 0, checkered, unlit. */
    s.st.lighting = false;
    s.st.texture_target = ADV_TEXTURE_2D;
    s.st.texture = s.checker.id;
    mat4 model;
    glm_translate_make(model, (vec3){ 0, 0, -20 });
    glm_rotate_x(model, glm_rad(-90.0f), model);
    glm_scale(model, (vec3){ 24, 24, 1 });
    glm_mat4_mul(ctx->view, model, s.st.modelview);
    adv_classic_draw(&s.classic, &s.st, &s.floor);
}

static void frame(adv_demo_ctx* ctx)
{
    glClearColor(fog_colour[0], fog_colour[1], fog_colour[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    static const adv_fog_mode modes[3] = { ADV_FOG_LINEAR, ADV_FOG_EXP, ADV_FOG_EXP2 };
    for (int row = 0; row < 2; row++) {
        for (int col = 0; col < 3; col++) {
            float aspect = adv_demo_panel(ctx, col, row, 3, 2, 4).aspect;
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            glm_perspective(glm_rad(45.0f), aspect, adv_demo_param_float(ctx, P_NEAR), far_plane,
                            s.st.projection);
            set_fog(modes[col], row == 0 ? ADV_FOG_COORD_EYE_Z : ADV_FOG_COORD_WINDOW_Z,
                    adv_demo_param_float(ctx, P_DENSITY));
            draw_scene(ctx);
        }
    }
    adv_demo_panels_end(ctx);
    glDisable(GL_DEPTH_TEST);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_texture_deinit(&s.checker);
    adv_gl_mesh_deinit(&s.sphere);
    adv_gl_mesh_deinit(&s.floor);
    adv_classic_deinit(&s.classic);
}

const adv_demo adv_demo_fog = {
    .name = "fog",
    .section = "4.3",
    .title = "The Z Coordinate and Perspective Projection: fog",
    .summary = "Fog modes linear, exp, exp2 (columns) from eye distance (top) and from window "
               "z (bottom): window z crowds the fog near the eye.",
    .params = params,
    .param_count = P_COUNT,
    .camera = { .orbit = { .yaw = 0, .pitch = 6, .distance = 6.0f, .target = { 0, 1.4f, -4 } } },
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
