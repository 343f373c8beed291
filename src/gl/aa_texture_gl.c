/* advgl_gl: points and lines antialiased by pre-filtered textures (course 7.4), drawn from
 * adv_points and adv_lines uploads through their vertex shaders; see advgl/aa_texture_gl.h. */
#include <advgl/aa_texture.h>
#include <advgl/aa_texture_gl.h>

#include "advgl_gl_shaders.h"
#include "internal.h"

_Static_assert(ADV__LINES_UNIFORMS <= 10 && ADV__POINTS_UNIFORMS <= 7,
               "adv_aa_texture's uniform arrays");

/* One texture of the shape, R32F (a grey F32 image), mipmapped or not, clamped to a border
 * of 0. */
static adv_result upload(adv_texture* t, const adv_image* img, GLenum target, bool mipmaps,
                         const char* label)
{
    return adv_texture_init(
        t, img,
        &(adv_texture_desc){
            .target = target, .mipmaps = mipmaps, .wrap = GL_CLAMP_TO_BORDER, .label = label });
}

static adv_result make_textures(adv_aa_texture* t)
{
    adv_image disc = { 0 }, strip = { 0 };
    adv_result r = adv_aa_texture_disc(&disc, t->size);
    if (r == ADV_OK)
        r = adv_aa_texture_strip(&strip, t->size);
    if (r == ADV_OK)
        r = upload(&t->disc, &disc, GL_TEXTURE_2D, t->mipmaps, "adv_aa_texture disc");
    if (r == ADV_OK)
        r = upload(&t->strip, &strip, GL_TEXTURE_1D, t->mipmaps, "adv_aa_texture strip");
    adv_image_deinit(&disc);
    adv_image_deinit(&strip);
    return r;
}

/* A program on lines.vert or points.vert, its samplers on units 0 (strip) and 1 (disc). */
static adv_result make_program(adv_program* p, const adv_shader_source* vs,
                               const adv_shader_source* fs, const char* label)
{
    adv_result r = adv_program_init(p, &(adv_program_desc){ .vs = vs, .fs = fs, .label = label });
    if (r != ADV_OK)
        return r;
    glUseProgram(p->id);
    glUniform1i(adv_program_uniform(p, "u_strip"), 0);
    glUniform1i(adv_program_uniform(p, "u_disc"), 1);
    return ADV_OK;
}

adv_result adv_aa_texture_init(adv_aa_texture* t, const adv_aa_texture_desc* desc)
{
    ADV_ASSERT(t);
    const adv_aa_texture_desc d = desc ? *desc : (adv_aa_texture_desc){ 0 };
    *t = (adv_aa_texture){ .size = d.size ? d.size : 256, .mipmaps = !d.no_mipmaps };
    if (t->size < 16 || t->size > 4096 || (t->size & (t->size - 1)) != 0) {
        adv_logf(ADV_LOG_ERROR, "adv_aa_texture_init: size %u is not a power of two in 16 .. 4096",
                 (unsigned)t->size);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_PROGRAM);
    adv_result r = make_textures(t);
    if (r == ADV_OK)
        r = make_program(&t->lines, &adv_glsl_lines_vert, &adv_glsl_aa_texture_lines_frag,
                         "adv_aa_texture lines");
    if (r == ADV_OK)
        r = make_program(&t->points, &adv_glsl_points_vert, &adv_glsl_aa_texture_points_frag,
                         "adv_aa_texture points");
    adv__gl_state_restore(&saved);
    if (r != ADV_OK) {
        adv_aa_texture_deinit(t);
        return r;
    }
    adv__lines_uniforms(&t->lines, t->line_uniforms);
    adv__points_uniforms(&t->points, t->point_uniforms);
    return ADV_OK;
}

void adv_aa_texture_deinit(adv_aa_texture* t)
{
    if (!t)
        return;
    adv_texture_deinit(&t->disc);
    adv_texture_deinit(&t->strip);
    adv_program_deinit(&t->lines);
    adv_program_deinit(&t->points);
    *t = (adv_aa_texture){ 0 };
}

/* The state both draws change, set: the program, the textures on units 0 and 1 (no sampler
 * objects), blending, the rasterisation. */
static void begin(const adv_aa_texture* t, adv__gl_state* saved, const adv_program* p)
{
    adv__gl_state_save_only(saved, ADV__GL_PROGRAM | ADV__GL_VERTEX | ADV__GL_BLEND |
                                       ADV__GL_RASTER | ADV__GL_TEXTURES | ADV__GL_UNITS(2));
    adv__gl_pass_raster();
    glUseProgram(p->id);
    adv__gl_bind_texture(1, GL_TEXTURE_2D, t->disc.id, 0);
    adv__gl_bind_texture(0, GL_TEXTURE_1D, t->strip.id, 0);
    adv__gl_blend_coverage();
}

void adv_aa_texture_draw_lines(const adv_aa_texture* t, const adv_lines* l, const float mvp[16],
                               const adv_lines_style* style)
{
    ADV_ASSERT(t && l && mvp);
    const adv_lines_style s = style ? *style : (adv_lines_style){ 0 };
    ADV_ASSERT(s.width == 0 || (s.width >= 0.5f && s.width <= 64.0f));
    ADV_ASSERT((unsigned)s.cap <= ADV_LINE_CAP_ROUND);
    adv__gl_state saved;
    begin(t, &saved, &t->lines);
    adv__lines_draw_with(l, t->line_uniforms, mvp, &s);
    adv__gl_state_restore(&saved);
}

void adv_aa_texture_draw_points(const adv_aa_texture* t, const adv_points* p, const float mvp[16],
                                const adv_points_style* style)
{
    ADV_ASSERT(t && p && mvp);
    const adv_points_style s = style ? *style : (adv_points_style){ 0 };
    ADV_ASSERT(s.size == 0 || (s.size >= 0.5f && s.size <= 64.0f));
    ADV_ASSERT((unsigned)s.shape <= ADV_POINT_SQUARE);
    adv__gl_state saved;
    begin(t, &saved, &t->points);
    adv__points_draw_with(p, t->point_uniforms, mvp, &s);
    adv__gl_state_restore(&saved);
}
