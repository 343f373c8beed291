/* advgl_gl: the passes of distortion correction (course 4.7; see advgl/distortion_gl.h):
 * the grid warp, the keystone quad with a projective texture matrix, and the simulated view
 * of the lit screen. */
#include "internal.h"

#include <advgl/distortion_gl.h>
#include <advgl/shapes_gl.h>

#include "advgl_gl_shaders.h"

static adv_result program(adv_program* p, const adv_shader_source* vs, const char* label)
{
    return adv_program_init(
        p, &(adv_program_desc){ .vs = vs, .fs = &adv_glsl_distortion_warp_frag, .label = label });
}

adv_result adv_distortion_warp_init(adv_distortion_warp* w)
{
    ADV_ASSERT(w);
    *w = (adv_distortion_warp){ 0 };
    adv_result r = program(&w->grid, &adv_glsl_distortion_grid_vert, "distortion grid");
    if (r == ADV_OK)
        r = program(&w->keystone, &adv_glsl_distortion_keystone_vert, "distortion keystone");
    if (r == ADV_OK)
        r = program(&w->surface, &adv_glsl_distortion_surface_vert, "distortion surface");
    if (r == ADV_OK)
        r = adv_fullscreen_init(&w->triangle);
    if (r != ADV_OK)
        adv_distortion_warp_deinit(w);
    return r;
}

void adv_distortion_warp_deinit(adv_distortion_warp* w)
{
    ADV_ASSERT(w);
    adv_program_deinit(&w->grid);
    adv_program_deinit(&w->keystone);
    adv_program_deinit(&w->surface);
    adv_fullscreen_deinit(&w->triangle);
}

adv_result adv_distortion_grid_upload(adv_gl_mesh* dst, const adv_mesh* grid)
{
    ADV_ASSERT(dst && grid);
    if (!grid->texcoords) {
        adv_logf(ADV_LOG_ERROR, "adv_distortion_grid_upload: the mesh has no texcoords");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return adv_gl_mesh_init_from_mesh(dst, grid, NULL);
}

/* What a pass changes: program, unit 0, per-fragment tests, blending and rasterisation. */
#define PASS_GROUPS                                                                                \
    (ADV__GL_PROGRAM | ADV__GL_TEXTURES | ADV__GL_UNITS(1) | ADV__GL_DEPTH | ADV__GL_STENCIL |     \
     ADV__GL_BLEND | ADV__GL_RASTER)

void adv__textured_pass_begin(adv__gl_state* saved, const adv_program* p, GLuint texture,
                              const float outside[4], bool keep_depth)
{
    adv__gl_state_save_only(saved, PASS_GROUPS); /* leaves unit 0 active */
    adv__gl_pass_raster();
    if (!keep_depth)
        glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_COLOR_LOGIC_OP);
    glDisable(GL_STENCIL_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glUseProgram(p->id);
    adv__gl_bind_texture(0, GL_TEXTURE_2D, texture, 0);
    glUniform1i(adv_program_uniform(p, "image"), 0);
    glUniform4fv(adv_program_uniform(p, "outside"), 1, outside);
}

/* Discard outside the picture: the projector's pixels there keep the clear colour. */
static const float discard_outside[4] = { 0, 0, 0, -1 };

void adv_distortion_warp_draw_grid(const adv_distortion_warp* w, GLuint observer_texture,
                                   const adv_gl_mesh* grid)
{
    ADV_ASSERT(w && grid);
    adv__gl_state saved;
    adv__textured_pass_begin(&saved, &w->grid, observer_texture, discard_outside, false);
    adv_gl_mesh_draw(grid);
    adv__gl_state_restore(&saved);
}

void adv_distortion_warp_draw_keystone(const adv_distortion_warp* w, GLuint observer_texture,
                                       mat4 texture_matrix)
{
    ADV_ASSERT(w);
    adv__gl_state saved;
    adv__textured_pass_begin(&saved, &w->keystone, observer_texture, discard_outside, false);
    glUniformMatrix4fv(adv_program_uniform(&w->keystone, "texture_matrix"), 1, GL_FALSE,
                       &texture_matrix[0][0]);
    adv_fullscreen_draw(&w->triangle);
    adv__gl_state_restore(&saved);
}

void adv_distortion_warp_draw_plain(const adv_distortion_warp* w, GLuint texture)
{
    mat4 plain = { { 0.5f, 0, 0, 0 }, { 0, 0.5f, 0, 0 }, { 0, 0, 0, 0 }, { 0.5f, 0.5f, 0, 1 } };
    adv_distortion_warp_draw_keystone(w, texture, plain);
}

void adv_distortion_warp_draw_projected(const adv_distortion_warp* w, GLuint projector_texture,
                                        mat4 projector_view_projection, mat4 view_projection,
                                        const adv_gl_mesh* surface, const float unlit[4])
{
    ADV_ASSERT(w && surface && unlit);
    /* NDC -1..1 to texture 0..1: the projector's image as a projective texture. */
    mat4 bias = {
        { 0.5f, 0, 0, 0 }, { 0, 0.5f, 0, 0 }, { 0, 0, 0.5f, 0 }, { 0.5f, 0.5f, 0.5f, 1 }
    };
    mat4 projector_matrix;
    glm_mat4_mul(bias, projector_view_projection, projector_matrix);
    float outside[4] = { unlit[0], unlit[1], unlit[2], unlit[3] < 0 ? 0 : unlit[3] };
    adv__gl_state saved;
    adv__textured_pass_begin(&saved, &w->surface, projector_texture, outside, true);
    glUniformMatrix4fv(adv_program_uniform(&w->surface, "view_projection"), 1, GL_FALSE,
                       &view_projection[0][0]);
    glUniformMatrix4fv(adv_program_uniform(&w->surface, "projector_matrix"), 1, GL_FALSE,
                       &projector_matrix[0][0]);
    adv_gl_mesh_draw(surface);
    adv__gl_state_restore(&saved);
}
