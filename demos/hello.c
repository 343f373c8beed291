/* hello: a lit, rotating torus. It exists to prove the stack: context, embedded shaders,
 * mesh upload, render target, driver, PNG. */
#include <advgl/demo.h>
#include <advgl/shapes_gl.h>

#include "demo_shaders.h"

enum { P_SPEED, P_SHININESS, P_WIREFRAME, P_COUNT };

static const adv_param params[P_COUNT] = {
    [P_SPEED] = { "speed", "rotation speed in turns per minute", ADV_PARAM_FLOAT, 6, 0, 60, 1,
                  NULL },
    [P_SHININESS] = { "shininess", "specular exponent", ADV_PARAM_FLOAT, 40, 1, 128, 4, NULL },
    [P_WIREFRAME] = { "wireframe", "draw the triangle edges only", ADV_PARAM_BOOL, 0, 0, 1, 1,
                      NULL },
};

static struct state {
    adv_program program;
    adv_gl_mesh torus;
    GLint u_modelview, u_projection, u_normal_matrix, u_light_dir, u_diffuse, u_shininess;
} s;

static adv_result init(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_result r = adv_program_init(
        &s.program, &(adv_program_desc){ .vs = &adv_glsl_hello_vert, .fs = &adv_glsl_hello_frag });
    if (r != ADV_OK)
        return r;
    s.u_modelview = adv_program_uniform(&s.program, "u_modelview");
    s.u_projection = adv_program_uniform(&s.program, "u_projection");
    s.u_normal_matrix = adv_program_uniform(&s.program, "u_normal_matrix");
    s.u_light_dir = adv_program_uniform(&s.program, "u_light_dir");
    s.u_diffuse = adv_program_uniform(&s.program, "u_diffuse");
    s.u_shininess = adv_program_uniform(&s.program, "u_shininess");
    return adv_gl_mesh_init_torus(
        &s.torus,
        &(adv_torus_desc){ .major_radius = 1.0f, .minor_radius = 0.42f, .rings = 96, .sides = 48 });
}

static void frame(adv_demo_ctx* ctx)
{
    glClearColor(0.10f, 0.11f, 0.14f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glPolygonMode(GL_FRONT_AND_BACK, adv_demo_param_bool(ctx, P_WIREFRAME) ? GL_LINE : GL_FILL);

    /* Tilted so the hole shows, then turned about the vertical at `speed` turns per minute
     * (spinning about its own axis would not show: the torus is symmetric). */
    mat4 model, modelview;
    glm_mat4_identity(model);
    double turns = ctx->time * adv_demo_param_float(ctx, P_SPEED) / 60.0;
    glm_rotate_y(model, (float)(turns * 2.0 * GLM_PI), model);
    glm_rotate_x(model, glm_rad(50.0f), model);
    glm_mat4_mul(ctx->view, model, modelview);
    mat3 normal_matrix;
    glm_mat4_pick3(modelview, normal_matrix);
    glm_mat3_inv(normal_matrix, normal_matrix);
    glm_mat3_transpose(normal_matrix);
    vec3 light = { 0.45f, 0.7f, 0.55f };
    glm_vec3_normalize(light);

    glUseProgram(s.program.id);
    glUniformMatrix4fv(s.u_modelview, 1, GL_FALSE, &modelview[0][0]);
    glUniformMatrix4fv(s.u_projection, 1, GL_FALSE, &ctx->proj[0][0]);
    glUniformMatrix3fv(s.u_normal_matrix, 1, GL_FALSE, &normal_matrix[0][0]);
    glUniform3fv(s.u_light_dir, 1, light);
    glUniform3f(s.u_diffuse, 0.80f, 0.55f, 0.18f);
    glUniform1f(s.u_shininess, adv_demo_param_float(ctx, P_SHININESS));
    adv_gl_mesh_draw(&s.torus);
    glUseProgram(0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_DEPTH_TEST);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_gl_mesh_deinit(&s.torus);
    adv_program_deinit(&s.program);
}

const adv_demo adv_demo_hello = {
    .name = "hello",
    .section = "-",
    .title = "Hello, advgl",
    .summary = "A lit, rotating torus: proves context, shaders, meshes, targets and PNG output.",
    .params = params,
    .param_count = P_COUNT,
    .camera = { .fovy = 40, .orbit = { .yaw = 20, .pitch = 25, .distance = 4.2f } },
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
