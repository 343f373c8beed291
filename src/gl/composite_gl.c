/* advgl_gl: Porter-Duff operators, blend equations and transitions by GL blending (course 6.1,
 * 6.2, 6.5); see advgl/composite_gl.h. */
#include <advgl/composite_gl.h>
#include <advgl/texture.h>

#include "advgl_gl_shaders.h"
#include "internal.h"

#include <string.h>

enum { MODE_AS_STORED = 0, MODE_PREMULTIPLY = 1, MODE_UNPREMULTIPLY = 2 };

static GLenum gl_factor(adv_composite_factor f)
{
    switch (f) {
    case ADV_FACTOR_ONE: return GL_ONE;
    case ADV_FACTOR_SRC_ALPHA: return GL_SRC_ALPHA;
    case ADV_FACTOR_ONE_MINUS_SRC_ALPHA: return GL_ONE_MINUS_SRC_ALPHA;
    case ADV_FACTOR_DST_ALPHA: return GL_DST_ALPHA;
    case ADV_FACTOR_ONE_MINUS_DST_ALPHA: return GL_ONE_MINUS_DST_ALPHA;
    default: return GL_ZERO;
    }
}

adv_gl_blend adv_composite_gl_op_blend(adv_composite_op op)
{
    adv_composite_factor fa, fb;
    adv_composite_op_factors(op, &fa, &fb);
    return (adv_gl_blend){ .equation_rgb = GL_FUNC_ADD,
                           .equation_alpha = GL_FUNC_ADD,
                           .src_rgb = gl_factor(fa),
                           .dst_rgb = gl_factor(fb),
                           .src_alpha = gl_factor(fa),
                           .dst_alpha = gl_factor(fb) };
}

static adv_gl_blend blend_of(GLenum equation, GLenum src, GLenum dst)
{
    return (adv_gl_blend){ equation, equation, src, dst, src, dst, 0 };
}

adv_gl_blend adv_blend_mode_gl(adv_blend_mode m)
{
    ADV_ASSERT((unsigned)m < ADV_BLEND_MODE_COUNT);
    adv_gl_blend b = blend_of(GL_FUNC_ADD, GL_ONE, GL_ONE);
    switch (m) {
    case ADV_BLEND_ALPHA: return blend_of(GL_FUNC_ADD, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    case ADV_BLEND_MULTIPLY: return blend_of(GL_FUNC_ADD, GL_DST_COLOR, GL_ZERO);
    case ADV_BLEND_SCREEN: return blend_of(GL_FUNC_ADD, GL_ONE, GL_ONE_MINUS_SRC_COLOR);
    case ADV_BLEND_MIN: return blend_of(GL_MIN, GL_ONE, GL_ONE);
    case ADV_BLEND_MAX: return blend_of(GL_MAX, GL_ONE, GL_ONE);
    case ADV_BLEND_SUBTRACT: return blend_of(GL_FUNC_SUBTRACT, GL_ONE, GL_ONE);
    case ADV_BLEND_REVERSE_SUBTRACT: return blend_of(GL_FUNC_REVERSE_SUBTRACT, GL_ONE, GL_ONE);
    case ADV_BLEND_CONSTANT_COLOR:
        return blend_of(GL_FUNC_ADD, GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR);
    case ADV_BLEND_CONSTANT_ALPHA:
        return blend_of(GL_FUNC_ADD, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
    case ADV_BLEND_LOGIC_XOR: b.logic_op = GL_XOR; return b;
    case ADV_BLEND_LOGIC_AND: b.logic_op = GL_AND; return b;
    case ADV_BLEND_LOGIC_OR: b.logic_op = GL_OR; return b;
    default: return b; /* ADD */
    }
}

adv_result adv_composite_gl_init(adv_composite_gl* c)
{
    ADV_ASSERT(c);
    *c = (adv_composite_gl){ 0 };
    adv_result r = adv_program_init(&c->copy, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                                   .fs = &adv_glsl_composite_copy_frag,
                                                                   .label = "adv_composite copy" });
    if (r == ADV_OK)
        r = adv_program_init(&c->wipe, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                            .fs = &adv_glsl_composite_wipe_frag,
                                                            .label = "adv_composite wipe" });
    if (r == ADV_OK)
        r = adv__gl_flat_fill_init(&c->flat, "adv_composite fade colour");
    if (r == ADV_OK)
        r = adv_fullscreen_init(&c->triangle);
    if (r != ADV_OK) {
        adv_composite_gl_deinit(c);
        return r;
    }
    return ADV_OK;
}

void adv_composite_gl_deinit(adv_composite_gl* c)
{
    if (!c)
        return;
    adv_program_deinit(&c->copy);
    adv_program_deinit(&c->wipe);
    adv_program_deinit(&c->flat);
    adv_fullscreen_deinit(&c->triangle);
    adv_target_deinit(&c->scratch);
    adv_dissolve_gl_deinit(&c->dissolve);
    *c = (adv_composite_gl){ 0 };
}

adv_result adv_composite_gl_upload(GLuint* tex, const adv_image* img)
{
    ADV_ASSERT(tex && img && img->pixels);
    *tex = 0;
    int max = adv__gl_int(GL_MAX_TEXTURE_SIZE);
    if (img->width > (uint32_t)max || img->height > (uint32_t)max) {
        adv_logf(ADV_LOG_ERROR, "adv_composite_gl_upload: %ux%u exceeds GL_MAX_TEXTURE_SIZE %d",
                 img->width, img->height, max);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_image flipped = { 0 };
    adv_result r = adv_image_convert(&flipped, img, 4, img->type);
    if (r != ADV_OK)
        return r;
    adv_image_flip_rows(&flipped);
    adv_texture t = { 0 };
    r = adv_texture_init(&t, &flipped,
                         &(adv_texture_desc){ .nearest = true,
                                              .wrap = GL_CLAMP_TO_EDGE,
                                              .label = "adv_composite image" });
    adv_image_deinit(&flipped);
    *tex = t.id;
    return r;
}

/* ---- passes (state saved by the caller) ------------------------------------------------ */

#define PASS_GROUPS                                                                                \
    (ADV__GL_PROGRAM | ADV__GL_VERTEX | ADV__GL_TEXTURES | ADV__GL_UNITS(1) | ADV__GL_DEPTH |    \
     ADV__GL_STENCIL | ADV__GL_BLEND | ADV__GL_RASTER)

/* What every pass of this module sets: its own rasterisation, no depth or stencil test,
 * every colour channel written, no dithering or logic op, blending off. */
static void pass_state(void)
{
    adv__gl_pass_raster();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DITHER);
    glDisable(GL_COLOR_LOGIC_OP);
    glDisable(GL_BLEND);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

static void set_blend(const adv_gl_blend* b)
{
    if (b->logic_op) {
        glEnable(GL_COLOR_LOGIC_OP);
        glLogicOp(b->logic_op);
        return;
    }
    glEnable(GL_BLEND);
    glBlendEquationSeparate(b->equation_rgb, b->equation_alpha);
    glBlendFuncSeparate(b->src_rgb, b->dst_rgb, b->src_alpha, b->dst_alpha);
}

/* tex over the viewport through the copy program in `mode`, with the blend state as set. */
static void copy_pass(const adv_composite_gl* c, GLuint tex, int mode)
{
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    glUseProgram(c->copy.id);
    glUniform1i(adv_program_uniform(&c->copy, "u_image"), 0);
    glUniform1i(adv_program_uniform(&c->copy, "u_mode"), mode);
    glUniform2i(adv_program_uniform(&c->copy, "u_origin"), vp[0], vp[1]);
    adv__gl_bind_texture(0, GL_TEXTURE_2D, tex, 0);
    adv_fullscreen_draw(&c->triangle);
}

static adv_result check_op(const char* who, const adv_composite_gl_desc* desc, adv_composite_op* op)
{
    *op = desc ? desc->op : ADV_COMPOSITE_OVER;
    if ((unsigned)*op >= ADV_COMPOSITE_OP_COUNT) {
        adv_logf(ADV_LOG_ERROR, "%s: desc.op %d is out of range", who, (int)*op);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return adv__gl_check_draw_framebuffer(who, false, 0, "compositing", NULL);
}

adv_result adv_composite_gl_draw(const adv_composite_gl* c, GLuint src_tex,
                                 const adv_composite_gl_desc* desc)
{
    ADV_ASSERT(c && c->copy.id && src_tex);
    adv_composite_op op;
    adv_result r = check_op("adv_composite_gl_draw", desc, &op);
    if (r != ADV_OK)
        return r;
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, PASS_GROUPS);
    pass_state();
    adv_gl_blend b = adv_composite_gl_op_blend(op);
    set_blend(&b);
    copy_pass(c, src_tex,
              desc && desc->alpha == ADV_COMPOSITE_STRAIGHT ? MODE_PREMULTIPLY : MODE_AS_STORED);
    adv__gl_state_restore(&saved);
    return ADV_OK;
}

adv_result adv_composite_gl_straight(adv_composite_gl* c, GLuint src_tex, GLuint dst_tex,
                                     const adv_composite_gl_desc* desc)
{
    ADV_ASSERT(c && c->copy.id && src_tex && dst_tex);
    adv_composite_op op;
    adv_result r = check_op("adv_composite_gl_straight", desc, &op);
    if (r != ADV_OK)
        return r;
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    if (c->scratch.width != vp[2] || c->scratch.height != vp[3]) {
        adv_target_deinit(&c->scratch);
        r = adv_target_init(&c->scratch, &(adv_target_desc){ .width = vp[2],
                                                             .height = vp[3],
                                                             .color = ADV_COLOR_RGBA32F,
                                                             .depth = ADV_DEPTH_NONE });
        if (r != ADV_OK)
            return r;
    }
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, PASS_GROUPS | ADV__GL_FRAMEBUFFERS | ADV__GL_VIEWPORT |
                                        ADV__GL_CLEAR);
    GLint draw_fbo = adv__gl_int(GL_DRAW_FRAMEBUFFER_BINDING);
    GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);
    pass_state();
    /* 1. B, premultiplied, into the float scratch; 2. A, premultiplied, blended by the op */
    glBindFramebuffer(GL_FRAMEBUFFER, c->scratch.fbo);
    glViewport(0, 0, vp[2], vp[3]);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    copy_pass(c, dst_tex, MODE_PREMULTIPLY);
    adv_gl_blend b = adv_composite_gl_op_blend(op);
    set_blend(&b);
    copy_pass(c, src_tex, MODE_PREMULTIPLY);
    /* 3. divided by the result's alpha into the caller's framebuffer */
    glDisable(GL_BLEND);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, (GLuint)draw_fbo);
    glViewport(vp[0], vp[1], vp[2], vp[3]);
    adv__gl_set_enabled(GL_SCISSOR_TEST, scissor);
    copy_pass(c, c->scratch.color_tex, MODE_UNPREMULTIPLY);
    adv__gl_state_restore(&saved);
    return ADV_OK;
}

/* True when the bound draw framebuffer's first draw buffer is a floating-point attachment,
 * which GL's logic ops leave alone (the default framebuffer is fixed-point). */
static bool draw_buffer_is_float(void)
{
    if (adv__gl_int(GL_DRAW_FRAMEBUFFER_BINDING) == 0)
        return false;
    GLenum buffer = (GLenum)adv__gl_int(GL_DRAW_BUFFER0);
    if (buffer == GL_NONE)
        return false;
    GLint kind = GL_NONE, type = GL_NONE;
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, buffer,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &kind);
    if (kind == GL_NONE)
        return false;
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, buffer,
                                          GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &type);
    return type == GL_FLOAT;
}

adv_result adv_blend_gl_draw(const adv_composite_gl* c, GLuint src_tex, const adv_blend_desc* desc)
{
    ADV_ASSERT(c && c->copy.id && src_tex);
    adv_blend_desc d = desc ? *desc : (adv_blend_desc){ 0 };
    if ((unsigned)d.mode >= ADV_BLEND_MODE_COUNT) {
        adv_logf(ADV_LOG_ERROR, "adv_blend_gl_draw: desc.mode %d is out of range", (int)d.mode);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_result r = adv__gl_check_draw_framebuffer("adv_blend_gl_draw", false, 0, "blending", NULL);
    if (r != ADV_OK)
        return r;
    if (adv_blend_mode_is_logic(d.mode) && draw_buffer_is_float()) {
        adv_logf(ADV_LOG_ERROR, "adv_blend_gl_draw: the logic mode '%s' needs a fixed-point colour "
                                "buffer; GL ignores logic ops on this floating-point one",
                 adv_blend_mode_name(d.mode));
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, PASS_GROUPS);
    pass_state();
    adv_gl_blend b = adv_blend_mode_gl(d.mode);
    set_blend(&b);
    glBlendColor(d.constant[0], d.constant[1], d.constant[2], d.constant[3]);
    copy_pass(c, src_tex, MODE_AS_STORED);
    adv__gl_state_restore(&saved);
    return ADV_OK;
}

/* The stencil kind: advgl/dissolve_gl.h's dissolve of the two textures, its thresholds made
 * for this pattern at the viewport's size when they changed. */
static adv_result stencil_transition(adv_composite_gl* c, GLuint a_tex, GLuint b_tex, float t,
                                     const adv_dissolve_desc* pattern)
{
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    adv_result r = adv__gl_check_draw_framebuffer("adv_transition_gl_draw", true, 1,
                                                  "the stencil transition", NULL);
    if (r != ADV_OK)
        return r;
    if (!c->dissolve.mask_program.id || c->dissolve_width != vp[2] ||
        c->dissolve_height != vp[3] || memcmp(&c->dissolve_desc, pattern, sizeof *pattern) != 0) {
        adv_image thresholds = { 0 };
        r = adv_dissolve_thresholds(&thresholds, (uint32_t)vp[2], (uint32_t)vp[3], pattern);
        if (r == ADV_OK)
            r = c->dissolve.mask_program.id
                    ? adv_dissolve_gl_set_thresholds(&c->dissolve, &thresholds)
                    : adv_dissolve_gl_init(&c->dissolve, &thresholds);
        adv_image_deinit(&thresholds);
        if (r != ADV_OK)
            return r;
        c->dissolve_desc = *pattern;
        c->dissolve_width = vp[2];
        c->dissolve_height = vp[3];
    }
    return adv_dissolve_gl_draw(&c->dissolve, &(adv_dissolve_draw_desc){ .t = t,
                                                                          .texture_a = a_tex,
                                                                          .texture_b = b_tex });
}

adv_result adv_transition_gl_draw(adv_composite_gl* c, GLuint a_tex, GLuint b_tex, float t,
                                  const adv_transition_desc* desc)
{
    ADV_ASSERT(c && c->copy.id && a_tex && b_tex);
    adv_transition_desc d = desc ? *desc : (adv_transition_desc){ 0 };
    adv_result r = adv_transition_check("adv_transition_gl_draw", t, &d);
    if (r != ADV_OK)
        return r;
    if (d.kind == ADV_TRANSITION_STENCIL) {
        adv_dissolve_desc pattern = d.stencil;
        return stencil_transition(c, a_tex, b_tex, t, &pattern);
    }
    r = adv__gl_check_draw_framebuffer("adv_transition_gl_draw", false, 0, "the transition", NULL);
    if (r != ADV_OK)
        return r;
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, PASS_GROUPS);
    pass_state();
    const adv_gl_blend by_constant =
        blend_of(GL_FUNC_ADD, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
    if (d.kind == ADV_TRANSITION_FADE) {
        /* first half: A, then the colour at 2t; second half: the colour, then B at 2t - 1 */
        bool first = t < 0.5f;
        if (first)
            copy_pass(c, a_tex, MODE_AS_STORED);
        else
            adv__gl_flat_fill(&c->flat, &c->triangle, d.color);
        set_blend(&by_constant);
        glBlendColor(0, 0, 0, first ? 2.0f * t : 2.0f * t - 1.0f);
        if (first)
            adv__gl_flat_fill(&c->flat, &c->triangle, d.color);
        else
            copy_pass(c, b_tex, MODE_AS_STORED);
    } else if (d.kind == ADV_TRANSITION_WIPE) {
        copy_pass(c, a_tex, MODE_AS_STORED);
        /* dual-source blending allows one draw buffer (GL_MAX_DUAL_SOURCE_DRAW_BUFFERS): B
           goes to the first one only */
        adv__gl_state buffers;
        adv__gl_state_save_only(&buffers, ADV__GL_DRAW_BUFFERS);
        GLenum first = (GLenum)adv__gl_int(GL_DRAW_BUFFER0);
        glDrawBuffers(1, &first);
        const adv_gl_blend by_weight =
            blend_of(GL_FUNC_ADD, GL_SRC1_ALPHA, GL_ONE_MINUS_SRC1_ALPHA);
        set_blend(&by_weight);
        GLint vp[4];
        glGetIntegerv(GL_VIEWPORT, vp);
        float line[3];
        adv_transition_wipe_line(line, d.angle, (uint32_t)vp[2], (uint32_t)vp[3]);
        glUseProgram(c->wipe.id);
        glUniform1i(adv_program_uniform(&c->wipe, "u_image"), 0);
        glUniform2i(adv_program_uniform(&c->wipe, "u_origin"), vp[0], vp[1]);
        glUniform1i(adv_program_uniform(&c->wipe, "u_height"), vp[3]);
        glUniform3fv(adv_program_uniform(&c->wipe, "u_line"), 1, line);
        glUniform1f(adv_program_uniform(&c->wipe, "u_t"), t);
        glUniform1f(adv_program_uniform(&c->wipe, "u_soft"), d.softness);
        adv__gl_bind_texture(0, GL_TEXTURE_2D, b_tex, 0);
        adv_fullscreen_draw(&c->triangle);
        adv__gl_state_restore(&buffers);
    } else {
        /* the dissolve: B over A with the constant alpha t */
        copy_pass(c, a_tex, MODE_AS_STORED);
        set_blend(&by_constant);
        glBlendColor(0, 0, 0, t);
        copy_pass(c, b_tex, MODE_AS_STORED);
    }
    adv__gl_state_restore(&saved);
    return ADV_OK;
}
