/* advgl_gl: gradual cutaway views (course 5.19); see advgl/cutaway_gl.h. */
#include <advgl/cutaway_gl.h>

#include <cglm/cglm.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "advgl_gl_shaders.h"
#include "internal.h"

enum { MODE_OVER = 0, MODE_ALPHA = 1, MODE_COLOR = 2, MODE_ONE = 3 };

static adv_result upload_ramp(adv_cutaway_gl* c, const adv_cutaway_gl_desc* d)
{
    int n = d->ramp_size ? d->ramp_size : 256;
    if (n < 2 || n > 4096) {
        adv_logf(ADV_LOG_ERROR, "adv_cutaway_gl_init: ramp_size %d outside 2 .. 4096", n);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    float* f = malloc((size_t)n * sizeof *f);
    unsigned char* b = malloc((size_t)n);
    if (!f || !b) {
        free(f);
        free(b);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    adv_cutaway_ramp_build(f, (size_t)n, d->shape);
    for (int i = 0; i < n; i++)
        b[i] = (unsigned char)lrintf(f[i] * 255.0f);
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_TEXTURES | ADV__GL_UNITS(1));
    glGenTextures(1, &c->ramp);
    glBindTexture(GL_TEXTURE_1D, c->ramp);
    adv__gl_unpack unpack;
    adv__gl_unpack_begin(&unpack, NULL);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_R8, n, 0, GL_RED, GL_UNSIGNED_BYTE, b);
    adv__gl_unpack_set(&unpack);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    adv__gl_state_restore(&saved);
    free(f);
    free(b);
    c->ramp_size = n;
    return ADV_OK;
}

adv_result adv_cutaway_gl_init(adv_cutaway_gl* c, const adv_cutaway_gl_desc* desc)
{
    ADV_ASSERT(c);
    *c = (adv_cutaway_gl){ 0 };
    adv_cutaway_gl_desc d = desc ? *desc : (adv_cutaway_gl_desc){ 0 };
    adv_result r = adv_program_init(&c->program,
                                    &(adv_program_desc){ .vs = &adv_glsl_cutaway_vert,
                                                         .fs = &adv_glsl_cutaway_frag,
                                                         .label = "adv_cutaway shell" });
    if (r == ADV_OK)
        r = adv_program_init(&c->copy_program,
                             &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                  .fs = &adv_glsl_texture_copy_frag,
                                                  .label = "adv_cutaway sum" });
    if (r == ADV_OK)
        r = adv_fullscreen_init(&c->triangle);
    if (r == ADV_OK)
        r = upload_ramp(c, &d);
    if (r != ADV_OK) {
        adv_cutaway_gl_deinit(c);
        return r;
    }
    const adv_program* p = &c->program;
    c->u_modelview = adv_program_uniform(p, "u_modelview");
    c->u_projection = adv_program_uniform(p, "u_projection");
    c->u_normal_matrix = adv_program_uniform(p, "u_normal_matrix");
    c->u_ramp = adv_program_uniform(p, "u_ramp");
    c->u_surface = adv_program_uniform(p, "u_surface");
    c->u_cut = adv_program_uniform(p, "u_cut");
    c->u_cut_scale = adv_program_uniform(p, "u_cut_scale");
    c->u_ramp_size = adv_program_uniform(p, "u_ramp_size");
    c->u_center = adv_program_uniform(p, "u_center");
    c->u_start = adv_program_uniform(p, "u_start");
    c->u_softness = adv_program_uniform(p, "u_softness");
    c->u_radius = adv_program_uniform(p, "u_radius");
    c->u_shift = adv_program_uniform(p, "u_shift");
    c->u_color = adv_program_uniform(p, "u_color");
    c->u_back_shade = adv_program_uniform(p, "u_back_shade");
    c->u_lit = adv_program_uniform(p, "u_lit");
    c->u_textured = adv_program_uniform(p, "u_textured");
    c->u_mode = adv_program_uniform(p, "u_mode");
    c->u_image = adv_program_uniform(&c->copy_program, "u_image");
    return ADV_OK;
}

void adv_cutaway_gl_deinit(adv_cutaway_gl* c)
{
    if (!c)
        return;
    adv_program_deinit(&c->program);
    adv_program_deinit(&c->copy_program);
    adv_fullscreen_deinit(&c->triangle);
    if (c->ramp)
        glDeleteTextures(1, &c->ramp);
    adv_target_deinit(&c->scratch);
    *c = (adv_cutaway_gl){ 0 };
}

/* One pass over one layer of the shell: the program's mode and the blend as given. */
static void pass(const adv_cutaway_gl* c, const adv_gl_mesh* shell, int mode, float shift)
{
    glUseProgram(c->program.id);
    glUniform1i(c->u_mode, mode);
    glUniform1f(c->u_shift, shift);
    adv_gl_mesh_draw(shell);
}

static void blend(GLenum src, GLenum dst)
{
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(src, dst);
}

/* The second buffer of 5.19.5 for one layer: the textured shell scaled by its alpha, depth
 * tested against a copy of the internals' depth, then added to the caller's buffer. */
static adv_result two_buffers_layer(adv_cutaway_gl* c, const adv_gl_mesh* shell, GLint fbo,
                                    const GLint vp[4], bool scissor)
{
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, c->scratch.fbo);
    glViewport(0, 0, vp[2], vp[3]);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_BLEND);
    pass(c, shell, MODE_COLOR, 0.0f);
    blend(GL_ZERO, GL_SRC_ALPHA);
    pass(c, shell, MODE_ALPHA, 0.0f);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, (GLuint)fbo);
    glViewport(vp[0], vp[1], vp[2], vp[3]);
    if (scissor) /* the caller's scissor box limits the sum as it limited the scaling */
        glEnable(GL_SCISSOR_TEST);
    blend(GL_ONE, GL_ONE);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glUseProgram(c->copy_program.id);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, c->scratch.color_tex);
    glUniform1i(c->u_image, 0);
    adv_fullscreen_draw(&c->triangle);
    glBindTexture(GL_TEXTURE_1D, c->ramp);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    return ADV_OK;
}

static adv_result prepare_scratch(adv_cutaway_gl* c, GLint fbo, const GLint vp[4])
{
    GLint type = 0;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, (GLuint)fbo);
    glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER,
                                          fbo ? GL_DEPTH_ATTACHMENT : GL_DEPTH,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    GLint bits = 0, sbits = 0;
    if (type != GL_NONE) {
        glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER,
                                              fbo ? GL_DEPTH_ATTACHMENT : GL_DEPTH,
                                              GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &bits);
        glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER,
                                              fbo ? GL_DEPTH_ATTACHMENT : GL_DEPTH,
                                              GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &sbits);
    }
    if (type == GL_NONE || bits != 24 || sbits != 8) {
        adv_logf(ADV_LOG_ERROR, "adv_cutaway_gl_draw: method TWO_BUFFERS needs a DEPTH24_STENCIL8 "
                                "depth buffer (this one: %d depth bits, %d stencil bits)",
                 (int)bits, (int)sbits);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (c->scratch.width != vp[2] || c->scratch.height != vp[3]) {
        adv_target_deinit(&c->scratch);
        adv_result r = adv_target_init(&c->scratch, &(adv_target_desc){ .width = vp[2],
                                                                         .height = vp[3] });
        if (r != ADV_OK)
            return r;
    }
    /* the internals' depth, so the second buffer's shell is hidden where they are in front */
    glBindFramebuffer(GL_READ_FRAMEBUFFER, (GLuint)fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, c->scratch.fbo);
    glDisable(GL_SCISSOR_TEST);
    glBlitFramebuffer(vp[0], vp[1], vp[0] + vp[2], vp[1] + vp[3], 0, 0, vp[2], vp[3],
                      GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, (GLuint)fbo);
    return ADV_OK;
}

static void set_uniforms(const adv_cutaway_gl* c, const adv_cutaway_draw_desc* d,
                         const float center_eye[3])
{
    mat4 model = GLM_MAT4_IDENTITY_INIT, view, mv, inv;
    if (d->model)
        memcpy(model, d->model, sizeof model);
    memcpy(view, d->view, sizeof view);
    glm_mat4_mul(view, model, mv);
    glm_mat4_inv(mv, inv);
    glm_mat4_transpose(inv);
    mat3 nm;
    glm_mat4_pick3(inv, nm);
    glUseProgram(c->program.id);
    glUniformMatrix4fv(c->u_modelview, 1, GL_FALSE, (const float*)mv);
    glUniformMatrix4fv(c->u_projection, 1, GL_FALSE, d->projection);
    glUniformMatrix3fv(c->u_normal_matrix, 1, GL_FALSE, (const float*)nm);
    glUniform1i(c->u_ramp, 0);
    glUniform1i(c->u_surface, 1);
    glUniform1i(c->u_cut, 2);
    glUniform1f(c->u_cut_scale, d->cut_texture ? d->cut_scale : 0.0f);
    glUniform1f(c->u_ramp_size, (float)c->ramp_size);
    glUniform3fv(c->u_center, 1, center_eye);
    glUniform1f(c->u_start, -center_eye[2] + d->offset);
    glUniform1f(c->u_softness, d->softness > 0.0f ? d->softness : 1.0f);
    glUniform1f(c->u_radius, d->radius);
    bool zero = !d->color[0] && !d->color[1] && !d->color[2] && !d->color[3];
    float color[4] = { 0.8f, 0.8f, 0.8f, 1.0f };
    if (!zero)
        memcpy(color, d->color, sizeof color);
    glUniform4fv(c->u_color, 1, color);
    glUniform1f(c->u_back_shade, d->back_shade > 0.0f ? d->back_shade : 0.5f);
    glUniform1i(c->u_lit, d->unlit ? 0 : 1);
    glUniform1i(c->u_textured, d->texture ? 1 : 0);
}

adv_result adv_cutaway_gl_draw(adv_cutaway_gl* c, const adv_gl_mesh* shell,
                               const adv_cutaway_draw_desc* d)
{
    ADV_ASSERT(c && c->program.id && shell && d && d->view && d->projection);
    const float* v = d->view;
    float ce[3];
    for (int i = 0; i < 3; i++)
        ce[i] = v[i] * d->center[0] + v[4 + i] * d->center[1] + v[8 + i] * d->center[2] +
                v[12 + i];
    if (!(ce[2] < 0.0f) || !(d->softness >= 0.0f) || !(d->radius >= 0.0f)) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_cutaway_gl_draw: %s", !(ce[2] < 0.0f) ? "center is not in front of the eye"
                 : !(d->softness >= 0.0f)                   ? "softness is negative"
                                                            : "radius is negative");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv__gl_state saved;
    adv__gl_state_save(&saved);
    GLint fbo = adv__gl_int(GL_DRAW_FRAMEBUFFER_BINDING);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    bool scissor = glIsEnabled(GL_SCISSOR_TEST) == GL_TRUE;
    adv_result r = ADV_OK;
    if (d->method == ADV_CUTAWAY_TWO_BUFFERS)
        r = prepare_scratch(c, fbo, vp);
    if (r != ADV_OK) {
        adv__gl_state_restore(&saved);
        return r;
    }
    if (scissor)
        glEnable(GL_SCISSOR_TEST);
    adv__gl_pass_raster();
    set_uniforms(c, d, ce);
    adv__gl_bind_texture(2, GL_TEXTURE_2D, d->cut_texture, 0);
    adv__gl_bind_texture(1, GL_TEXTURE_2D, d->texture, 0);
    adv__gl_bind_texture(0, GL_TEXTURE_1D, c->ramp, 0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glDisable(GL_STENCIL_TEST);
    glEnable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    /* step 5: the far layer (back faces) first, then the near one */
    const GLenum culled[2] = { GL_FRONT, GL_BACK };
    for (int layer = 0; layer < 2; layer++) {
        glCullFace(culled[layer]);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        switch (d->method) {
        case ADV_CUTAWAY_DEST_ALPHA:
            glDisable(GL_BLEND);
            glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
            pass(c, shell, MODE_ONE, 0.0f);
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
            blend(GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
            pass(c, shell, MODE_ALPHA, 0.0f);
            blend(GL_ONE_MINUS_DST_ALPHA, GL_ONE);
            pass(c, shell, MODE_COLOR, 0.0f);
            break;
        case ADV_CUTAWAY_TWO_BUFFERS:
            blend(GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
            pass(c, shell, MODE_ALPHA, 0.0f);
            r = two_buffers_layer(c, shell, fbo, vp, scissor);
            break;
        default:
            blend(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            pass(c, shell, MODE_OVER, 0.0f);
            break;
        }
    }
    if (d->edges) {
        /* steps 6-7: the edges as lines, pulled forward, with their own ramp position */
        glUseProgram(c->program.id);
        float ec[4] = { d->edge_color[0], d->edge_color[1], d->edge_color[2], 1.0f };
        glUniform4fv(c->u_color, 1, ec);
        glUniform1i(c->u_lit, 0);
        glUniform1i(c->u_textured, 0);
        glUniform1f(c->u_back_shade, 1.0f);
        glDisable(GL_CULL_FACE);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glEnable(GL_POLYGON_OFFSET_LINE);
        glPolygonOffset(-1.0f, -1.0f);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        blend(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        pass(c, d->edge_mesh ? d->edge_mesh : shell, MODE_OVER, d->edge_shift);
    }
    adv__gl_state_restore(&saved);
    return r;
}
