/* advgl_gl: line integral convolution by advected, blended noise lookups (course 5.17); see
 * advgl/lic_gl.h. */
#include <advgl/lic_gl.h>

#include "advgl_gl_shaders.h"
#include "internal.h"

#include <stdlib.h>

static GLuint upload(GLenum internal, GLenum format, const adv_image* img)
{
    GLuint tex = adv__gl_texture_2d(internal, format, GL_FLOAT, GL_NEAREST, (int)img->width,
                                    (int)img->height);
    adv__gl_unpack unpack;
    adv__gl_unpack_begin(&unpack, NULL);
    /* image row 0 (the top) becomes texture row 0: the shaders count rows from the top */
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, (GLsizei)img->width, (GLsizei)img->height, format,
                    GL_FLOAT, img->pixels);
    adv__gl_unpack_set(&unpack);
    return tex;
}

static adv_result make_targets(adv_lic_gl* l, const adv_image* field, const adv_image* noise)
{
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_FRAMEBUFFERS | ADV__GL_TEXTURES | ADV__GL_UNITS(1));
    l->field = upload(GL_RG32F, GL_RG, field);
    l->noise = upload(GL_R32F, GL_RED, noise);
    for (int k = 0; k < 2; k++)
        l->pos[k] =
            adv__gl_texture_2d(GL_RGBA32F, GL_RGBA, GL_FLOAT, GL_NEAREST, l->width, l->height);
    l->acc = adv__gl_texture_2d(GL_RGBA32F, GL_RGBA, GL_FLOAT, GL_NEAREST, l->width, l->height);
    glGenFramebuffers(2, l->fbo);
    adv_result r = ADV_OK;
    for (int k = 0; k < 2 && r == ADV_OK; k++) {
        glBindFramebuffer(GL_FRAMEBUFFER, l->fbo[k]);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, l->pos[k], 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, l->acc, 0);
        GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            adv_logf(ADV_LOG_ERROR, "adv_lic_gl_init: framebuffer incomplete (%s)",
                     adv_gl_enum_name(status));
            r = ADV_ERR_GL;
        }
    }
    adv__gl_state_restore(&saved);
    return r;
}

adv_result adv_lic_gl_init(adv_lic_gl* l, const adv_image* field, const adv_image* noise)
{
    ADV_ASSERT(l && field && noise && field->channels == 2 && field->type == ADV_PIXEL_F32 &&
               noise->channels == 1 && noise->type == ADV_PIXEL_F32 &&
               noise->width == field->width && noise->height == field->height);
    *l = (adv_lic_gl){ 0 };
    GLint max = adv__gl_int(GL_MAX_TEXTURE_SIZE);
    if ((GLint)field->width > max || (GLint)field->height > max) {
        adv_logf(ADV_LOG_ERROR, "adv_lic_gl_init: field %ux%u exceeds GL_MAX_TEXTURE_SIZE %d",
                 field->width, field->height, (int)max);
        return ADV_ERR_LIMIT;
    }
    l->width = (int)field->width;
    l->height = (int)field->height;
    l->max_magnitude = adv_lic_field_max(field);
    static const adv_shader_source* const trace[] = { &adv_glsl_lic_trace_glsl };
    adv_result r =
        adv_program_init(&l->step_program, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                                .fs = &adv_glsl_lic_step_frag,
                                                                .chunks = trace,
                                                                .chunk_count = 1,
                                                                .label = "adv_lic step" });
    if (r == ADV_OK)
        r = adv_program_init(&l->line_program, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                                    .fs = &adv_glsl_lic_line_frag,
                                                                    .chunks = trace,
                                                                    .chunk_count = 1,
                                                                    .label = "adv_lic line" });
    if (r == ADV_OK)
        r = adv_program_init(&l->resolve_program,
                             &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                  .fs = &adv_glsl_lic_resolve_frag,
                                                  .label = "adv_lic resolve" });
    if (r == ADV_OK)
        r = adv_fullscreen_init(&l->triangle);
    if (r == ADV_OK)
        r = make_targets(l, field, noise);
    if (r != ADV_OK) {
        adv_lic_gl_deinit(l);
        return r;
    }
    const adv_program* s = &l->step_program;
    l->u_pos = adv_program_uniform(s, "u_pos");
    l->u_field = adv_program_uniform(s, "u_field");
    l->u_noise = adv_program_uniform(s, "u_noise");
    l->u_size = adv_program_uniform(s, "u_size");
    l->u_h = adv_program_uniform(s, "u_h");
    l->u_weight = adv_program_uniform(s, "u_weight");
    l->u_seed = adv_program_uniform(s, "u_seed");
    l->u_rk4 = adv_program_uniform(s, "u_rk4");
    const adv_program* sp = &l->line_program;
    l->s_field = adv_program_uniform(sp, "u_field");
    l->s_noise = adv_program_uniform(sp, "u_noise");
    l->s_weights = adv_program_uniform(sp, "u_weights");
    l->s_size = adv_program_uniform(sp, "u_size");
    l->s_step = adv_program_uniform(sp, "u_step");
    l->s_n = adv_program_uniform(sp, "u_n");
    l->s_rk4 = adv_program_uniform(sp, "u_rk4");
    const adv_program* q = &l->resolve_program;
    l->r_acc = adv_program_uniform(q, "u_acc");
    l->r_field = adv_program_uniform(q, "u_field");
    l->r_origin = adv_program_uniform(q, "u_origin");
    l->r_viewport = adv_program_uniform(q, "u_viewport");
    l->r_size = adv_program_uniform(q, "u_size");
    l->r_raw = adv_program_uniform(q, "u_raw");
    l->r_contrast = adv_program_uniform(q, "u_contrast");
    l->r_color = adv_program_uniform(q, "u_color");
    l->r_inv_max = adv_program_uniform(q, "u_inv_max");
    return ADV_OK;
}

void adv_lic_gl_deinit(adv_lic_gl* l)
{
    if (!l)
        return;
    if (l->fbo[0] || l->fbo[1])
        glDeleteFramebuffers(2, l->fbo);
    GLuint tex[6] = { l->field, l->noise, l->pos[0], l->pos[1], l->acc, l->weights };
    for (int k = 0; k < 6; k++)
        if (tex[k])
            glDeleteTextures(1, &tex[k]);
    adv_fullscreen_deinit(&l->triangle);
    adv_program_deinit(&l->resolve_program);
    adv_program_deinit(&l->line_program);
    adv_program_deinit(&l->step_program);
    *l = (adv_lic_gl){ 0 };
}

/* One pass reading positions from pos[src] into fbo[1 - src]; returns the new source. */
static int pass(const adv_lic_gl* l, int src, bool seed, float h, float weight)
{
    int dst = 1 - src;
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, l->fbo[dst]);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, l->pos[src]);
    glUniform1i(l->u_seed, seed ? 1 : 0);
    glUniform1f(l->u_h, h);
    glUniform1f(l->u_weight, weight);
    adv_fullscreen_draw(&l->triangle);
    return dst;
}

/* The course's form: 2n + 2 passes, positions ping-ponged, the accumulator blended. */
static void multipass(const adv_lic_gl* l, const adv_lic_desc* d, int n, float step)
{
    static const GLenum bufs[2] = { GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1 };
    static const float zero[4] = { 0, 0, 0, 0 };
    for (int k = 0; k < 2; k++) {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, l->fbo[k]);
        glDrawBuffers(2, bufs);
    }
    glClearBufferfv(GL_COLOR, 1, zero); /* the shared accumulator */
    /* positions are replaced, the accumulator summed */
    glDisablei(GL_BLEND, 0);
    glEnablei(GL_BLEND, 1);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE);
    glUseProgram(l->step_program.id);
    glUniform1i(l->u_pos, 0);
    glUniform1i(l->u_field, 1);
    glUniform1i(l->u_noise, 2);
    glUniform2i(l->u_size, l->width, l->height);
    glUniform1i(l->u_rk4, d->integrator == ADV_LIC_RK2 ? 0 : 1);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, l->field);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, l->noise);
    for (int dir = 0; dir < 2; dir++) {
        int src = pass(l, 1, true, 0, dir ? 0 : adv_lic_weight(d, n, 0));
        for (int k = 1; k <= n; k++)
            src = pass(l, src, false, dir ? -step : step, adv_lic_weight(d, n, dir ? -k : k));
    }
}

enum { WEIGHT_ROW = 1024 }; /* as lic_line.frag */

/* One pass: every fragment traces its streamline in a loop and writes its sums once. */
static void single_pass(adv_lic_gl* l, const adv_lic_desc* d, int n, float step)
{
    int count = 2 * n + 1, rows = (count + WEIGHT_ROW - 1) / WEIGHT_ROW;
    float* w = calloc((size_t)rows * WEIGHT_ROW, sizeof *w);
    ADV_ASSERT(w);
    for (int k = -n; k <= n; k++)
        w[k + n] = adv_lic_weight(d, n, k);
    glActiveTexture(GL_TEXTURE3);
    if (!l->weights)
        l->weights = adv__gl_texture_2d(GL_R32F, GL_RED, GL_FLOAT, GL_NEAREST, WEIGHT_ROW, rows);
    glBindTexture(GL_TEXTURE_2D, l->weights);
    adv__gl_unpack unpack;
    adv__gl_unpack_begin(&unpack, NULL);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, WEIGHT_ROW, rows, 0, GL_RED, GL_FLOAT, w);
    adv__gl_unpack_set(&unpack);
    free(w);
    static const GLenum bufs[2] = { GL_NONE, GL_COLOR_ATTACHMENT1 };
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, l->fbo[0]);
    glDrawBuffers(2, bufs);
    glDisable(GL_BLEND);
    glUseProgram(l->line_program.id);
    glUniform1i(l->s_field, 1);
    glUniform1i(l->s_noise, 2);
    glUniform1i(l->s_weights, 3);
    glUniform2i(l->s_size, l->width, l->height);
    glUniform1f(l->s_step, step);
    glUniform1i(l->s_n, n);
    glUniform1i(l->s_rk4, d->integrator == ADV_LIC_RK2 ? 0 : 1);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, l->field);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, l->noise);
    adv_fullscreen_draw(&l->triangle);
}

adv_result adv_lic_gl_compute(adv_lic_gl* l, const adv_lic_desc* desc)
{
    ADV_ASSERT(l && l->step_program.id && l->line_program.id);
    adv_lic_desc d = desc ? *desc : (adv_lic_desc){ 0 };
    adv_result r = adv_lic_desc_check(&d, "adv_lic_gl_compute");
    if (r != ADV_OK)
        return r;
    float step = d.step > 0 ? d.step : 0.5f;
    int n = adv_lic_steps(&d);
    adv__gl_state saved;
    adv__gl_state_save(&saved);
    adv__gl_pass_raster();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DITHER);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glViewport(0, 0, l->width, l->height);
    for (int unit = 0; unit < 4; unit++)
        glBindSampler((GLuint)unit, 0); /* the textures' own NEAREST, whatever the caller bound */
    if (l->form == ADV_LIC_GL_MULTIPASS)
        multipass(l, &d, n, step);
    else
        single_pass(l, &d, n, step);
    adv__gl_state_restore(&saved);
    l->computed = true;
    return ADV_OK;
}

adv_result adv_lic_gl_draw(const adv_lic_gl* l, const adv_lic_gl_draw_desc* desc)
{
    ADV_ASSERT(l && l->resolve_program.id);
    if (!l->computed) {
        adv_logf(ADV_LOG_ERROR, "adv_lic_gl_draw: nothing computed yet (call adv_lic_gl_compute)");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_lic_gl_draw_desc d = desc ? *desc : (adv_lic_gl_draw_desc){ 0 };
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_PROGRAM | ADV__GL_VERTEX | ADV__GL_TEXTURES |
                                        ADV__GL_UNITS(2) | ADV__GL_BLEND | ADV__GL_DEPTH |
                                        ADV__GL_STENCIL | ADV__GL_RASTER);
    adv__gl_pass_raster();
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    glUseProgram(l->resolve_program.id);
    glUniform1i(l->r_acc, 0);
    glUniform1i(l->r_field, 1);
    glUniform2i(l->r_origin, vp[0], vp[1]);
    glUniform2i(l->r_viewport, vp[2], vp[3]);
    glUniform2i(l->r_size, l->width, l->height);
    glUniform1i(l->r_raw, d.raw ? 1 : 0);
    glUniform1f(l->r_contrast, d.contrast > 0 ? d.contrast : 4.0f);
    glUniform1i(l->r_color, d.color ? 1 : 0);
    glUniform1f(l->r_inv_max, l->max_magnitude > 0 ? 1.0f / l->max_magnitude : 0.0f);
    adv__gl_bind_texture(1, GL_TEXTURE_2D, l->field, 0);
    adv__gl_bind_texture(0, GL_TEXTURE_2D, l->acc, 0);
    adv_fullscreen_draw(&l->triangle);
    adv__gl_state_restore(&saved);
    return ADV_OK;
}
