/* advgl_gl: the accumulation buffer (glAccum) as full-screen passes into an RGBA32F target. */
#include "internal.h"

#include <advgl/accum.h>

#include "advgl_gl_shaders.h"

#include <math.h>

/* ---- the GL state a pass changes ----------------------------------------------------------- */

/* How a pass combines its fragment with the buffer. */
typedef enum blend_mode { BLEND_REPLACE, BLEND_ADD, BLEND_SUBTRACT, BLEND_MULTIPLY } blend_mode;

/* The state of a pass: only the scissor test (left as the caller set it) and, for RETURN,
 * the caller's colour mask and sRGB encoding survive. */
static void set_pass_state(blend_mode blend, bool all_channels)
{
    adv__gl_pass_raster();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_COLOR_LOGIC_OP);
    if (all_channels)
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    if (blend == BLEND_REPLACE) {
        glDisable(GL_BLEND);
        return;
    }
    glEnable(GL_BLEND);
    glBlendEquation(blend == BLEND_SUBTRACT ? GL_FUNC_REVERSE_SUBTRACT : GL_FUNC_ADD);
    if (blend == BLEND_ADD || blend == BLEND_SUBTRACT)
        glBlendFunc(GL_ONE, GL_ONE); /* dst + src, dst - src */
    else
        glBlendFunc(GL_ZERO, GL_SRC_COLOR); /* 0 * src + dst * src */
}

/* ---- passes ------------------------------------------------------------------------------- */

/* One pass: the full-screen triangle with `program` into draw framebuffer fbo over the
 * buffer's rectangle, `texture` (or 0) of size tex_w x tex_h on unit 0 through the NEAREST
 * sampler. */
typedef struct pass_desc {
    GLuint fbo;
    const adv_program* program;
    GLint u_value, u_uv_scale;
    float value;
    GLuint texture;
    int tex_w, tex_h;
    blend_mode blend;
    bool all_channels; /* false: the caller's colour mask applies (RETURN) */
} pass_desc;

/* What a pass changes: everything but the pixel store, the clear values, the current
 * attributes and the draw buffers; of the texture units only unit 0. */
#define PASS_GROUPS                                                                                \
    (ADV__GL_FRAMEBUFFERS | ADV__GL_VIEWPORT | ADV__GL_PROGRAM | ADV__GL_VERTEX |                  \
     ADV__GL_TEXTURES | ADV__GL_UNITS(1) | ADV__GL_DEPTH | ADV__GL_STENCIL | ADV__GL_BLEND |       \
     ADV__GL_RASTER)

/* Saves and restores the state of the contract around the draw. */
static void run_pass(const adv_accum* a, const pass_desc* p)
{
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, PASS_GROUPS);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, p->fbo);
    glViewport(0, 0, a->width, a->height);
    set_pass_state(p->blend, p->all_channels);
    glUseProgram(p->program->id);
    glUniform1f(p->u_value, p->value);
    if (p->texture) {
        glUniform2f(p->u_uv_scale, (float)a->width / (float)p->tex_w,
                    (float)a->height / (float)p->tex_h);
        adv__gl_bind_texture(0, GL_TEXTURE_2D, p->texture, a->nearest);
    }
    glBindVertexArray(a->triangle.vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    adv__gl_state_restore(&saved);
}

adv_result adv__accum_check_source(const adv_accum* a, GLuint src, const char* op, int* w, int* h)
{
    ADV_ASSERT(src != a->buffer.color_tex); /* a feedback loop: undefined in GL */
    if (!glIsTexture(src)) {
        adv_logf(ADV_LOG_ERROR, "adv_accum_%s: %u is not a texture name", op, (unsigned)src);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    GLint tw = 0, th = 0;
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_TEXTURES | ADV__GL_UNITS(1));
    glBindTexture(GL_TEXTURE_2D, src);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &tw);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &th);
    adv__gl_state_restore(&saved);
    *w = tw, *h = th;
    if (tw < a->width || th < a->height) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_accum_%s: source texture %u is %dx%d, smaller than the "
                 "%dx%d accumulation buffer",
                 op, (unsigned)src, (int)tw, (int)th, a->width, a->height);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return ADV_OK;
}

static void check_ready(const adv_accum* a)
{
    ADV_ASSERT(a && a->buffer.fbo && a->scale.id && a->constant.id && a->triangle.vao &&
               a->nearest);
}

/* ---- public ------------------------------------------------------------------------------- */

static adv_result init_program(adv_program* p, const adv_shader_source* fs, const char* label,
                               GLint* u_value, GLint* u_uv_scale)
{
    adv_result r = adv_program_init(
        p, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert, .fs = fs, .label = label });
    if (r != ADV_OK)
        return r;
    *u_value = adv_program_uniform(p, "u_value");
    *u_uv_scale = adv_program_uniform(p, "u_uv_scale");
    GLint u_src = adv_program_uniform(p, "u_src");
    if (u_src >= 0) {
        adv__gl_state saved;
        adv__gl_state_save_only(&saved, ADV__GL_PROGRAM);
        glUseProgram(p->id);
        glUniform1i(u_src, 0);
        adv__gl_state_restore(&saved);
    }
    return ADV_OK;
}

static adv_result build(adv_accum* a)
{
    adv_result r = adv_target_init(&a->buffer, &(adv_target_desc){ .width = a->width,
                                                                   .height = a->height,
                                                                   .color = ADV_COLOR_RGBA32F,
                                                                   .depth = ADV_DEPTH_NONE });
    if (r == ADV_OK)
        r = init_program(&a->scale, &adv_glsl_accum_scale_frag, "adv_accum scale", &a->scale_value,
                         &a->scale_uv_scale);
    GLint unused = -1;
    if (r == ADV_OK)
        r = init_program(&a->constant, &adv_glsl_accum_const_frag, "adv_accum constant",
                         &a->constant_value, &unused);
    if (r == ADV_OK)
        r = adv_fullscreen_init(&a->triangle);
    if (r == ADV_OK) {
        glGenSamplers(1, &a->nearest);
        glSamplerParameteri(a->nearest, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glSamplerParameteri(a->nearest, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        adv_gl_label(GL_SAMPLER, a->nearest, "adv_accum nearest");
    }
    return r;
}

adv_result adv_accum_init(adv_accum* a, const adv_accum_desc* desc)
{
    ADV_ASSERT(a && desc);
    *a = (adv_accum){ .width = desc->width, .height = desc->height };
    adv_result r = build(a);
    if (r != ADV_OK)
        adv_accum_deinit(a);
    else
        adv_gl_label(GL_TEXTURE, a->buffer.color_tex, "adv_accum buffer");
    return r;
}

void adv_accum_deinit(adv_accum* a)
{
    ADV_ASSERT(a);
    if (a->nearest)
        glDeleteSamplers(1, &a->nearest);
    adv_fullscreen_deinit(&a->triangle);
    adv_program_deinit(&a->constant);
    adv_program_deinit(&a->scale);
    adv_target_deinit(&a->buffer);
    *a = (adv_accum){ 0 };
}

adv_result adv_accum_fit(adv_accum* a, adv_target* scene, int width, int height)
{
    ADV_ASSERT(a && scene);
    if (a->width == width && a->height == height && scene->fbo && scene->width == width &&
        scene->height == height)
        return ADV_OK;
    adv_accum_deinit(a);
    adv_target_deinit(scene);
    adv_result r = adv_target_init(scene, &(adv_target_desc){ .width = width, .height = height });
    if (r == ADV_OK)
        r = adv_accum_init(a, &(adv_accum_desc){ .width = width, .height = height });
    if (r != ADV_OK)
        adv_target_deinit(scene);
    return r;
}

void adv_accum_clear(adv_accum* a, const float value[4])
{
    check_ready(a);
    ADV_ASSERT(value);
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_FRAMEBUFFERS | ADV__GL_BLEND | ADV__GL_RASTER);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, a->buffer.fbo);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_RASTERIZER_DISCARD);    /* which would drop the clear */
    glClearBufferfv(GL_COLOR, 0, value); /* honours the scissor box, as glClear does */
    adv__gl_state_restore(&saved);
}

/* LOAD and ACCUM: value * src, replacing or added. */
static adv_result scale_pass(adv_accum* a, GLuint src, float value, blend_mode blend,
                             const char* op)
{
    check_ready(a);
    int w = 0, h = 0;
    adv_result r = adv__accum_check_source(a, src, op, &w, &h);
    if (r == ADV_OK)
        run_pass(a, &(pass_desc){ .fbo = a->buffer.fbo,
                                  .program = &a->scale,
                                  .u_value = a->scale_value,
                                  .u_uv_scale = a->scale_uv_scale,
                                  .value = value,
                                  .texture = src,
                                  .tex_w = w,
                                  .tex_h = h,
                                  .blend = blend,
                                  .all_channels = true });
    return r;
}

adv_result adv_accum_load(adv_accum* a, GLuint src, float value)
{
    return scale_pass(a, src, value, BLEND_REPLACE, "load");
}

adv_result adv_accum_accum(adv_accum* a, GLuint src, float value)
{
    return scale_pass(a, src, value, BLEND_ADD, "accum");
}

adv_result adv_accum_add(adv_accum* a, float value)
{
    check_ready(a);
    run_pass(a, &(pass_desc){ .fbo = a->buffer.fbo,
                              .program = &a->constant,
                              .u_value = a->constant_value,
                              .value = value,
                              .blend = BLEND_ADD,
                              .all_channels = true });
    return ADV_OK;
}

adv_result adv_accum_mult(adv_accum* a, float value)
{
    check_ready(a);
    run_pass(a, &(pass_desc){ .fbo = a->buffer.fbo,
                              .program = &a->constant,
                              .u_value = a->constant_value,
                              .value = value,
                              .blend = BLEND_MULTIPLY,
                              .all_channels = true });
    return ADV_OK;
}

static adv_result check_destination(GLuint fbo)
{
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_FRAMEBUFFERS);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    GLenum status = glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
    adv__gl_state_restore(&saved);
    if (status == GL_FRAMEBUFFER_COMPLETE)
        return ADV_OK;
    adv_logf(ADV_LOG_ERROR, "adv_accum_return: framebuffer %u: %s", (unsigned)fbo,
             adv_gl_enum_name(status));
    return ADV_ERR_GL;
}

adv_result adv_accum_return(const adv_accum* a, GLuint fbo, float value)
{
    check_ready(a);
    ADV_ASSERT(fbo != a->buffer.fbo); /* a feedback loop */
    adv_result r = check_destination(fbo);
    if (r == ADV_OK)
        run_pass(a, &(pass_desc){ .fbo = fbo,
                                  .program = &a->scale,
                                  .u_value = a->scale_value,
                                  .u_uv_scale = a->scale_uv_scale,
                                  .value = value,
                                  .texture = a->buffer.color_tex,
                                  .tex_w = a->width,
                                  .tex_h = a->height,
                                  .blend = BLEND_REPLACE });
    return r;
}

/* ---- weighted sums ---------------------------------------------------------------------------- */

static float sum_weight(const adv_accum_sum_desc* d, size_t i, size_t count)
{
    return d && d->weights ? d->weights[i] : 1.0f / (float)count;
}

adv_result adv_accum_weighted_sum(adv_accum* a, const GLuint* textures, size_t count,
                                  const adv_accum_sum_desc* desc)
{
    ADV_ASSERT(textures && count >= 1);
    adv_result r = ADV_OK;
    for (size_t i = 0; i < count && r == ADV_OK; i++) {
        float w = sum_weight(desc, i, count);
        r = i == 0 ? adv_accum_load(a, textures[i], w) : adv_accum_accum(a, textures[i], w);
    }
    if (r == ADV_OK && desc && desc->bias != 0.0f)
        r = adv_accum_add(a, desc->bias);
    return r;
}

adv_result adv_accum_blend_chain(const adv_accum* a, GLuint fbo, const GLuint* textures,
                                 size_t count, const adv_accum_sum_desc* desc)
{
    check_ready(a);
    ADV_ASSERT(textures && count >= 1 && fbo != a->buffer.fbo);
    adv_result r = check_destination(fbo);
    for (size_t i = 0; i < count && r == ADV_OK; i++) {
        int w = 0, h = 0;
        r = adv__accum_check_source(a, textures[i], "blend_chain", &w, &h);
        float weight = sum_weight(desc, i, count);
        /* the first replaces (clamped by the store); later ones add or subtract |w| * image */
        blend_mode blend = i == 0 ? BLEND_REPLACE : weight < 0 ? BLEND_SUBTRACT : BLEND_ADD;
        if (r == ADV_OK)
            run_pass(a, &(pass_desc){ .fbo = fbo,
                                      .program = &a->scale,
                                      .u_value = a->scale_value,
                                      .u_uv_scale = a->scale_uv_scale,
                                      .value = i == 0 ? weight : fabsf(weight),
                                      .texture = textures[i],
                                      .tex_w = w,
                                      .tex_h = h,
                                      .blend = blend });
    }
    float bias = desc ? desc->bias : 0.0f;
    if (r == ADV_OK && bias != 0.0f)
        run_pass(a, &(pass_desc){ .fbo = fbo,
                                  .program = &a->constant,
                                  .u_value = a->constant_value,
                                  .value = fabsf(bias),
                                  .blend = bias < 0 ? BLEND_SUBTRACT : BLEND_ADD });
    return r;
}

/* ---- jittered passes ------------------------------------------------------------------------ */

/* The desc's projection shifted by pass->offset pixels of a w x h viewport. */
static void jittered_projection(const adv_accum_jitter_desc* d, int w, int h, adv_accum_pass* p)
{
    adv_jitter_desc j = { .width = w, .height = h, .pixdx = p->offset.x, .pixdy = p->offset.y };
    switch (d->projection) {
    case ADV_ACCUM_FRUSTUM:
        adv_jitter_frustum(p->proj, NULL, d->left, d->right, d->bottom, d->top, d->znear, d->zfar,
                           &j);
        break;
    case ADV_ACCUM_ORTHO:
        adv_jitter_ortho(p->proj, d->left, d->right, d->bottom, d->top, d->znear, d->zfar, &j);
        break;
    default:
        adv_jitter_perspective(p->proj, NULL, d->fovy_degrees, d->aspect, d->znear, d->zfar, &j);
        break;
    }
}

/* The viewport of the passes (the whole buffer by default), or false when it leaves the
 * buffer. */
static bool jitter_viewport(const adv_accum* a, const adv_accum_jitter_desc* d, int vp[4])
{
    if (d->viewport[2] == 0) {
        vp[0] = vp[1] = 0, vp[2] = a->width, vp[3] = a->height;
        return true;
    }
    for (int i = 0; i < 4; i++)
        vp[i] = d->viewport[i];
    return vp[0] >= 0 && vp[1] >= 0 && vp[2] > 0 && vp[3] > 0 && vp[0] + vp[2] <= a->width &&
           vp[1] + vp[3] <= a->height;
}

adv_result adv_accum_add_pass(adv_accum* a, GLuint texture, int index, int count)
{
    ADV_ASSERT(count >= 1 && index >= 0 && index < count);
    float weight = 1.0f / (float)count;
    return index == 0 ? adv_accum_load(a, texture, weight) : adv_accum_accum(a, texture, weight);
}

/* Pass i of n: draw it into the frame, then load or accumulate the frame with weight 1/n. */
static adv_result jitter_pass(adv_accum* a, const adv_accum_jitter_desc* d, const int vp[4],
                              adv_accum_pass* pass)
{
    jittered_projection(d, vp[2], vp[3], pass);
    glBindFramebuffer(GL_FRAMEBUFFER, adv_target_draw_fbo(d->frame));
    glViewport(vp[0], vp[1], vp[2], vp[3]);
    glEnable(GL_SCISSOR_TEST);
    glScissor(vp[0], vp[1], vp[2], vp[3]);
    d->draw(pass, d->user);
    adv_target_resolve(d->frame);
    return adv_accum_add_pass(a, d->frame->color_tex, pass->index, pass->count);
}

adv_result adv_accum_jitter(adv_accum* a, const adv_accum_jitter_desc* desc)
{
    check_ready(a);
    ADV_ASSERT(desc && desc->frame && desc->frame->fbo && desc->draw);
    ADV_ASSERT(desc->frame->fbo != a->buffer.fbo);
    int n = desc->samples <= 1 ? 1 : desc->samples;
    size_t count = 0;
    const adv_jitter* table = n == 1 ? NULL : adv_jitter_table(n, &count);
    if (n > 1 && !table) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_accum_jitter: no jitter table for %d samples "
                 "(2, 3, 4, 5, 6, 8, 9, 12 or 16)",
                 n);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    int vp[4];
    if (!jitter_viewport(a, desc, vp)) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_accum_jitter: viewport %d,%d %dx%d outside the %dx%d "
                 "buffer",
                 vp[0], vp[1], vp[2], vp[3], a->width, a->height);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv__gl_state saved;
    adv__gl_state_save(&saved);
    adv_result r = ADV_OK;
    for (int i = 0; i < n && r == ADV_OK; i++) {
        adv_accum_pass pass = { .index = i, .count = n };
        if (table)
            pass.offset = table[i];
        r = jitter_pass(a, desc, vp, &pass);
    }
    adv__gl_state_restore(&saved);
    return r;
}
