/* texgen: texture coordinate generation (course 5.10-5.11). Three turning tori, left to
 * right: object-linear contour stripes (they stay on the surface as it turns), eye-linear
 * stripes (the surface slides through them: they stay put in the view), and a sphere map
 * (GL_SPHERE_MAP) of a synthetic sky-and-ground environment reflected in the surface. */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/pattern.h>
#include <advgl/shapes_gl.h>
#include <advgl/texture.h>

enum { P_SPEED, P_STRIPES, P_COUNT };

static const adv_param params[P_COUNT] = {
    [P_SPEED] = { "speed", "turns per minute", ADV_PARAM_FLOAT, 5, 0, 60, 1, NULL },
    [P_STRIPES] = { "stripes", "stripes per unit length", ADV_PARAM_FLOAT, 3, 0.5f, 12, 0.5f,
                    NULL },
};

static struct state {
    adv_classic classic;
    adv_classic_state st;
    adv_gl_mesh torus;
    adv_texture stripes, sphere_map;
} s;

static adv_result make_textures(void)
{
    adv_image img = { 0 };
    adv_result r = adv_pattern_stripes(&img, 64, 1, 0.3f, (float[4]){ 0.95f, 0.3f, 0.1f, 1 },
                                       (float[4]){ 1, 1, 1, 1 });
    if (r == ADV_OK)
        r = adv_texture_init(&s.stripes, &img,
                             &(adv_texture_desc){ .target = GL_TEXTURE_1D,
                                                  .mipmaps = true,
                                                  .label = "texgen stripes" });
    adv_image_deinit(&img);
    if (r == ADV_OK)
        r = adv_pattern_sphere_map(&img, 256);
    if (r == ADV_OK) /* a picture (top row first) -> GL's t, which grows upwards */
        adv_image_flip_rows(&img);
    if (r == ADV_OK)
        r = adv_texture_init(&s.sphere_map, &img,
                             &(adv_texture_desc){ .mipmaps = true,
                                                  .wrap = GL_CLAMP_TO_EDGE,
                                                  .label = "texgen sphere map" });
    adv_image_deinit(&img);
    return r;
}

static adv_result init(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_classic_init(&s.classic);
    adv_classic_state_default(&s.st);
    s.st.lights[0].enabled = true;
    adv_result r = adv_gl_mesh_init_torus(
        &s.torus, &(adv_torus_desc){
                      .major_radius = 0.62f, .minor_radius = 0.28f, .rings = 64, .sides = 32 });
    return r == ADV_OK ? make_textures() : r;
}

/* The model matrix of torus i at time t: tilted, turning about the vertical. */
static void model_of(int i, double t, float speed, mat4 out)
{
    glm_translate_make(out, (vec3){ (float)(i - 1) * 1.8f, 0, 0 });
    glm_rotate_y(out, (float)(t * speed / 60.0 * 2.0 * GLM_PI), out);
    glm_rotate_x(out, glm_rad(60.0f), out);
}

static void set_stripes(adv_texgen_mode mode, float per_unit, mat4 view)
{
    s.st.texture_target = ADV_TEXTURE_1D;
    s.st.texture = s.stripes.id;
    s.st.texenv = ADV_TEXENV_MODULATE;
    s.st.lighting = true;
    s.st.texgen[0] = mode;
    const float plane[4] = { per_unit * 0.7f, per_unit * 0.7f, 0, 0 };
    for (int k = 0; k < 4; k++)
        s.st.texgen_object_plane[0][k] = plane[k];
    /* Eye planes are transformed by the modelview current when they are set: with the view
     * alone, the stripes are fixed in the world, not on the object. */
    adv_classic_set_eye_plane(&s.st, 0, plane, view);
}

static void frame(adv_demo_ctx* ctx)
{
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glm_mat4_copy(ctx->proj, s.st.projection);
    adv_classic_set_light_position(&s.st, 0, (float[4]){ 0.3f, 0.8f, 1.0f, 0 }, ctx->view);

    for (int i = 0; i < 3; i++) {
        mat4 model;
        model_of(i, ctx->time, adv_demo_param_float(ctx, P_SPEED), model);
        glm_mat4_mul(ctx->view, model, s.st.modelview);
        if (i < 2) {
            set_stripes(i == 0 ? ADV_TEXGEN_OBJECT_LINEAR : ADV_TEXGEN_EYE_LINEAR,
                        adv_demo_param_float(ctx, P_STRIPES), ctx->view);
        } else {
            s.st.texture_target = ADV_TEXTURE_2D;
            s.st.texture = s.sphere_map.id;
            s.st.texenv = ADV_TEXENV_REPLACE;
            s.st.lighting = false;
            s.st.texgen[0] = s.st.texgen[1] = ADV_TEXGEN_SPHERE_MAP;
        }
        adv_classic_draw(&s.classic, &s.st, &s.torus);
        s.st.texgen[0] = s.st.texgen[1] = ADV_TEXGEN_OFF;
    }
    glDisable(GL_DEPTH_TEST);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_texture_deinit(&s.stripes);
    adv_texture_deinit(&s.sphere_map);
    adv_gl_mesh_deinit(&s.torus);
    adv_classic_deinit(&s.classic);
}

const adv_demo adv_demo_texgen = {
    .name = "texgen",
    .section = "5.10",
    .title = "Texture Coordinate Generation",
    .summary = "Left to right: object-linear stripes ride on the turning torus, eye-linear "
               "stripes stay in the view, a sphere map reflects a sky.",
    .params = params,
    .param_count = P_COUNT,
    .camera = { .fovy = 30, .orbit = { .yaw = 0, .pitch = 10, .distance = 11.5f } },
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
