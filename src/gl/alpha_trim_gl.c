/* Cut-out quads by alpha test, blending, premultiplied blending and alpha to coverage, one or
 * many per draw (advgl/alpha_trim_gl.h). */
#include <advgl/alpha_trim_gl.h>

#include "advgl_gl_shaders.h"
#include "internal.h"

enum { U_VIEW_PROJ, U_TEXTURE, U_MODE, U_THRESHOLD, U_DISTANCE_FIELD };

adv_result adv_alpha_trim_init(adv_alpha_trim* t)
{
    ADV_ASSERT(t);
    *t = (adv_alpha_trim){ 0 };
    adv_result r = adv_program_init(&t->program, &(adv_program_desc){ .vs = &adv_glsl_alpha_trim_vert,
                                                                      .fs = &adv_glsl_alpha_trim_frag,
                                                                      .label = "adv_alpha_trim" });
    if (r != ADV_OK)
        return r;
    static const char* const names[] = { "u_view_proj", "u_texture", "u_mode", "u_threshold",
                                         "u_distance_field" };
    for (int i = 0; i < 5; i++)
        t->uniforms[i] = adv_program_uniform(&t->program, names[i]);
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_VERTEX);
    glGenVertexArrays(1, &t->vao);
    glGenBuffers(1, &t->instances);
    glBindVertexArray(t->vao);
    glBindBuffer(GL_ARRAY_BUFFER, t->instances);
    /* the model matrix: four columns, one matrix per instance */
    for (GLuint i = 0; i < 4; i++) {
        glEnableVertexAttribArray(i);
        glVertexAttribPointer(i, 4, GL_FLOAT, GL_FALSE, 16 * sizeof(float),
                              (const void*)(uintptr_t)(4 * i * sizeof(float)));
        glVertexAttribDivisor(i, 1);
    }
    adv__gl_state_restore(&saved);
    return ADV_OK;
}

void adv_alpha_trim_deinit(adv_alpha_trim* t)
{
    if (!t)
        return;
    if (t->instances)
        glDeleteBuffers(1, &t->instances);
    if (t->vao)
        glDeleteVertexArrays(1, &t->vao);
    adv_program_deinit(&t->program);
    *t = (adv_alpha_trim){ 0 };
}

adv_result adv_alpha_trim_draw(adv_alpha_trim* t, const adv_alpha_trim_desc* d)
{
    ADV_ASSERT(t && d && d->view_proj && d->texture && t->program.id);
    if ((unsigned)d->mode >= ADV_TRIM_MODE_COUNT || !(d->threshold >= 0.0f)) {
        adv_logf(ADV_LOG_ERROR, "adv_alpha_trim_draw: desc.%s out of range",
                 (unsigned)d->mode >= ADV_TRIM_MODE_COUNT ? "mode" : "threshold");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    static const float identity[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    const float* models = d->models ? d->models : identity;
    size_t count = d->models ? (d->count ? d->count : 1) : 1;
    size_t bytes;
    if (!adv_size_mul(&bytes, count, 16 * sizeof(float)) || bytes > (size_t)INT32_MAX ||
        count > (size_t)INT32_MAX) {
        adv_logf(ADV_LOG_ERROR, "adv_alpha_trim_draw: %zu quads do not fit a buffer", count);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_PROGRAM | ADV__GL_VERTEX | ADV__GL_TEXTURES |
                                        ADV__GL_UNITS(1) | ADV__GL_BLEND | ADV__GL_RASTER);
    /* the instances' matrices, the buffer grown (orphaned) when too small */
    glBindBuffer(GL_ARRAY_BUFFER, t->instances);
    if (count > t->capacity) {
        glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)bytes, models, GL_STREAM_DRAW);
        t->capacity = count;
    } else {
        glBufferSubData(GL_ARRAY_BUFFER, 0, (GLsizeiptr)bytes, models);
    }
    adv__gl_pass_raster();
    adv__gl_bind_texture(0, GL_TEXTURE_2D, d->texture, 0);
    glUseProgram(t->program.id);
    glUniformMatrix4fv(t->uniforms[U_VIEW_PROJ], 1, GL_FALSE, d->view_proj);
    glUniform1i(t->uniforms[U_TEXTURE], 0);
    glUniform1i(t->uniforms[U_MODE], (GLint)d->mode);
    glUniform1f(t->uniforms[U_THRESHOLD], d->threshold > 0.0f ? d->threshold : 0.5f);
    glUniform1i(t->uniforms[U_DISTANCE_FIELD], d->distance_field);
    glDisable(GL_COLOR_LOGIC_OP);
    glEnable(GL_MULTISAMPLE);
    adv__gl_set_enabled(GL_SAMPLE_ALPHA_TO_COVERAGE, d->mode == ADV_TRIM_ALPHA_TO_COVERAGE);
    if (d->mode == ADV_TRIM_BLEND || d->mode == ADV_TRIM_PREMULTIPLIED) {
        glEnable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
        glBlendFuncSeparate(d->mode == ADV_TRIM_BLEND ? GL_SRC_ALPHA : GL_ONE,
                            GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    } else {
        glDisable(GL_BLEND);
    }
    glBindVertexArray(t->vao);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, (GLsizei)count);
    adv__gl_state_restore(&saved);
    return ADV_OK;
}
