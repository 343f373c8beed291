/* advgl_gl: contour lines, colour bands, tick marks and legends (course 5.11, 5.12); see
 * advgl/contour_gl.h. */
#include <advgl/contour_gl.h>

#include <cglm/cglm.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "advgl_gl_shaders.h"
#include "internal.h"

/* ---- textures ------------------------------------------------------------------------- */

/* Level `level` of the line chain as a grey image. */
static adv_result lines_image(adv_image* img, const adv_contour_lines_desc* desc, uint32_t level)
{
    *img = (adv_image){ 0 };
    uint32_t n = adv_contour_lines_side(desc, level);
    if (!n)
        return ADV_ERR_INVALID_ARGUMENT;
    uint32_t rows = desc && desc->dims == 2 ? n : 1;
    adv_result r = adv_image_init(img, n, rows, 1, ADV_PIXEL_U8, NULL);
    if (r == ADV_OK) /* tightly packed: the stride of one U8 channel is the width */
        r = adv_contour_lines_build(img->pixels, (size_t)n * rows, desc, level);
    if (r != ADV_OK)
        adv_image_deinit(img);
    return r;
}

/* Levels 1 .. levels - 1 of the constant-width chain into the bound texture t. */
static adv_result upload_chain(const adv_texture* t, const adv_contour_lines_desc* desc,
                               uint32_t levels)
{
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_TEXTURES | ADV__GL_UNITS(1));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(t->target, t->id);
    adv__gl_unpack unpack;
    adv__gl_unpack_begin(&unpack, NULL);
    adv_result r = ADV_OK;
    for (uint32_t level = 1; level < levels && r == ADV_OK; level++) {
        adv_image img;
        r = lines_image(&img, desc, level);
        if (r != ADV_OK)
            break;
        if (t->target == GL_TEXTURE_1D)
            glTexImage1D(GL_TEXTURE_1D, (GLint)level, GL_R8, (GLsizei)img.width, 0, GL_RED,
                         GL_UNSIGNED_BYTE, img.pixels);
        else
            glTexImage2D(GL_TEXTURE_2D, (GLint)level, GL_R8, (GLsizei)img.width,
                         (GLsizei)img.height, 0, GL_RED, GL_UNSIGNED_BYTE, img.pixels);
        adv_image_deinit(&img);
    }
    adv__gl_unpack_set(&unpack);
    glTexParameteri(t->target, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(t->target, GL_TEXTURE_MAX_LEVEL, (GLint)levels - 1);
    glTexParameteri(t->target, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    adv__gl_state_restore(&saved);
    return r;
}

adv_result adv_contour_lines_texture_init(adv_texture* t, const adv_contour_lines_desc* desc,
                                          adv_contour_filter filter)
{
    ADV_ASSERT(t);
    *t = (adv_texture){ 0 };
    adv_image base;
    adv_result r = lines_image(&base, desc, 0);
    if (r != ADV_OK)
        return r;
    r = adv_texture_init(
        t, &base,
        &(adv_texture_desc){ .target = base.height == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D,
                             .mipmaps = filter == ADV_CONTOUR_FILTER_BOX_MIPMAPS,
                             .wrap = GL_REPEAT,
                             .label = "adv_contour lines" });
    adv_image_deinit(&base);
    if (r == ADV_OK && filter == ADV_CONTOUR_FILTER_CONSTANT_WIDTH)
        r = upload_chain(t, desc, adv_contour_lines_levels(desc));
    if (r != ADV_OK)
        adv_texture_deinit(t);
    return r;
}

adv_result adv_contour_colormap_texture_init(adv_texture* t, adv_colormap map, uint32_t bands,
                                             uint32_t width)
{
    ADV_ASSERT(t);
    *t = (adv_texture){ 0 };
    adv_image img;
    uint32_t n = bands ? bands : (width ? width : 256);
    adv_result r = adv_image_init(&img, n, 1, 3, ADV_PIXEL_U8, NULL);
    if (r != ADV_OK)
        return r;
    adv_contour_colormap_build(img.pixels, n, map);
    r = adv_texture_init(t, &img,
                         &(adv_texture_desc){ .target = GL_TEXTURE_1D,
                                              .nearest = bands > 0,
                                              .wrap = GL_CLAMP_TO_EDGE,
                                              .label = "adv_contour colour table" });
    adv_image_deinit(&img);
    return r;
}

/* ---- the classic pipeline ------------------------------------------------------------- */

void adv_contour_classic_setup(adv_classic_state* state, const adv_texture* t,
                               const float s_plane[4], const float t_plane[4])
{
    ADV_ASSERT(state && t && s_plane);
    bool two = t->target == GL_TEXTURE_2D;
    ADV_ASSERT(two || t->target == GL_TEXTURE_1D);
    ADV_ASSERT(!two || t_plane);
    state->texture_target = two ? ADV_TEXTURE_2D : ADV_TEXTURE_1D;
    state->texture = t->id;
    state->texture_base = ADV_TEXTURE_BASE_RGBA;
    state->texenv = ADV_TEXENV_MODULATE;
    state->texgen[0] = ADV_TEXGEN_OBJECT_LINEAR;
    memcpy(state->texgen_object_plane[0], s_plane, 4 * sizeof(float));
    state->texgen[1] = two ? ADV_TEXGEN_OBJECT_LINEAR : ADV_TEXGEN_OFF;
    if (two)
        memcpy(state->texgen_object_plane[1], t_plane, 4 * sizeof(float));
}

adv_result adv_contour_ticks_pass(adv_classic* c, const adv_classic_state* state,
                                  const adv_gl_mesh* mesh, const adv_texture* t,
                                  const float s_plane[4], const float t_plane[4])
{
    ADV_ASSERT(c && state && mesh && t);
    adv_classic_state st = *state;
    st.lighting = false;
    st.color[0] = st.color[1] = st.color[2] = st.color[3] = 1.0f;
    st.fog = ADV_FOG_OFF;
    st.detail.mode = ADV_DETAIL_OFF;
    st.shadow.target = ADV_SHADOW_LOOKUP_NONE;
    adv_contour_classic_setup(&st, t, s_plane, t_plane);
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_BLEND | ADV__GL_DEPTH);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ZERO, GL_SRC_COLOR);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    adv_result r = adv_classic_draw(c, &st, mesh);
    adv__gl_state_restore(&saved);
    return r;
}

/* ---- derivatives ---------------------------------------------------------------------- */

adv_result adv_contour_gl_init(adv_contour_gl* c)
{
    ADV_ASSERT(c);
    *c = (adv_contour_gl){ 0 };
    adv_result r = adv_program_init(&c->program, &(adv_program_desc){ .vs = &adv_glsl_contour_vert,
                                                                      .fs = &adv_glsl_contour_frag,
                                                                      .label = "adv_contour" });
    if (r != ADV_OK) {
        *c = (adv_contour_gl){ 0 };
        return r;
    }
    const adv_program* p = &c->program;
    c->u_modelview = adv_program_uniform(p, "u_modelview");
    c->u_projection = adv_program_uniform(p, "u_projection");
    c->u_normal_matrix = adv_program_uniform(p, "u_normal_matrix");
    c->u_source = adv_program_uniform(p, "u_source");
    c->u_plane = adv_program_uniform(p, "u_plane");
    c->u_point = adv_program_uniform(p, "u_point");
    c->u_lines = adv_program_uniform(p, "u_lines");
    c->u_width = adv_program_uniform(p, "u_width");
    c->u_line_color = adv_program_uniform(p, "u_line_color");
    c->u_banded = adv_program_uniform(p, "u_banded");
    c->u_colormap = adv_program_uniform(p, "u_colormap");
    c->u_bands = adv_program_uniform(p, "u_bands");
    c->u_color = adv_program_uniform(p, "u_color");
    c->u_lit = adv_program_uniform(p, "u_lit");
    c->u_light = adv_program_uniform(p, "u_light");
    c->u_ambient = adv_program_uniform(p, "u_ambient");
    return ADV_OK;
}

void adv_contour_gl_deinit(adv_contour_gl* c)
{
    if (!c)
        return;
    adv_program_deinit(&c->program);
    *c = (adv_contour_gl){ 0 };
}

static bool all_zero(const float* v, int n)
{
    for (int i = 0; i < n; i++)
        if (v[i] != 0.0f)
            return false;
    return true;
}

adv_result adv_contour_gl_draw(adv_contour_gl* c, const adv_gl_mesh* mesh,
                               const adv_contour_draw_desc* desc)
{
    ADV_ASSERT(c && mesh && desc);
    const char* who = "adv_contour_gl_draw";
    adv_contour_draw_desc d = *desc;
    if (!d.modelview || !d.projection) {
        adv_logf(ADV_LOG_ERROR, "%s: desc.%s is NULL", who,
                 d.modelview ? "projection" : "modelview");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    const struct {
        const char* name;
        const float* v;
        int n;
    } fields[] = {
        { "desc.modelview", d.modelview, 16 },
        { "desc.projection", d.projection, 16 },
        { "desc.plane", d.plane, 4 },
        { "desc.point", d.point, 3 },
        { "desc.lines", &d.lines.scale, 1 },
        { "desc.lines.offset", &d.lines.offset, 1 },
        { "desc.line_width", &d.line_width, 1 },
        { "desc.bands", &d.bands.scale, 1 },
        { "desc.bands.offset", &d.bands.offset, 1 },
        { "desc.light", d.light, 3 },
        { "desc.ambient", &d.ambient, 1 },
    };
    for (size_t i = 0; i < sizeof fields / sizeof fields[0]; i++) {
        adv_result r = adv__check_finite(who, fields[i].name, fields[i].v, 1, fields[i].n, "value");
        if (r != ADV_OK)
            return r;
    }
    if (d.line_width < 0.0f) {
        adv_logf(ADV_LOG_ERROR, "%s: desc.line_width %g is negative", who, (double)d.line_width);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (all_zero(d.plane, 4))
        d.plane[1] = 1.0f;
    if (d.line_width == 0.0f)
        d.line_width = 1.5f;
    if (all_zero(d.line_color, 4))
        d.line_color[3] = 1.0f;
    if (all_zero(d.color, 4))
        d.color[0] = d.color[1] = d.color[2] = d.color[3] = 1.0f;
    if (all_zero(d.light, 3))
        d.light[2] = 1.0f;
    if (d.ambient == 0.0f)
        d.ambient = 0.3f;
    vec3 light = { d.light[0], d.light[1], d.light[2] };
    glm_vec3_normalize(light);
    mat4 mv;
    memcpy(mv, d.modelview, sizeof mv);
    mat3 normal;
    glm_mat4_pick3(mv, normal);
    glm_mat3_inv(normal, normal);
    glm_mat3_transpose(normal);

    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_PROGRAM | ADV__GL_VERTEX | ADV__GL_ATTRIBS |
                                        ADV__GL_TEXTURES | ADV__GL_UNITS(1));
    glUseProgram(c->program.id);
    glUniformMatrix4fv(c->u_modelview, 1, GL_FALSE, d.modelview);
    glUniformMatrix4fv(c->u_projection, 1, GL_FALSE, d.projection);
    glUniformMatrix3fv(c->u_normal_matrix, 1, GL_FALSE, &normal[0][0]);
    glUniform1i(c->u_source, (GLint)d.source);
    glUniform4fv(c->u_plane, 1, d.plane);
    glUniform3fv(c->u_point, 1, d.point);
    glUniform2f(c->u_lines, d.lines.scale, d.lines.offset);
    glUniform1f(c->u_width, d.line_width);
    glUniform4fv(c->u_line_color, 1, d.line_color);
    glUniform1i(c->u_banded, d.colormap != 0);
    glUniform1i(c->u_colormap, 0);
    glUniform2f(c->u_bands, d.bands.scale, d.bands.offset);
    glUniform4fv(c->u_color, 1, d.color);
    glUniform1i(c->u_lit, !d.unlit);
    glUniform3fv(c->u_light, 1, light);
    glUniform1f(c->u_ambient, d.ambient);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_1D, d.colormap);
    glVertexAttrib3f(1, 0.0f, 0.0f, 1.0f); /* what a mesh without normals or values reads */
    glVertexAttrib4f(2, 0.0f, 0.0f, 0.0f, 1.0f);
    adv_gl_mesh_draw(mesh);
    adv__gl_state_restore(&saved);
    return ADV_OK;
}

/* ---- the legend ----------------------------------------------------------------------- */

/* Clear the rectangle (x, y, w, h) in window pixels, cut by clip, to rgb. */
static void fill(int x, int y, int w, int h, const GLint clip[4], const float rgb[3])
{
    int x0 = x > clip[0] ? x : clip[0], y0 = y > clip[1] ? y : clip[1];
    int x1 = x + w < clip[0] + clip[2] ? x + w : clip[0] + clip[2];
    int y1 = y + h < clip[1] + clip[3] ? y + h : clip[1] + clip[3];
    if (x1 <= x0 || y1 <= y0)
        return;
    glScissor(x0, y0, x1 - x0, y1 - y0);
    glClearColor(rgb[0], rgb[1], rgb[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

adv_result adv_contour_legend_draw(adv_text* text, const adv_contour_legend_desc* desc)
{
    ADV_ASSERT(text && desc);
    adv_contour_legend_desc d = *desc;
    ADV_ASSERT((int)d.colormap >= 0 && d.colormap < ADV_COLORMAP_COUNT);
    if (!d.width)
        d.width = 20;
    if (!d.height)
        d.height = 200;
    if (!d.labels)
        d.labels = d.bands && d.bands < 64 ? d.bands + 1 : 5; /* every band edge, or 5 */
    if (!d.format)
        d.format = "%.3g";
    if (!d.text_scale)
        d.text_scale = 2;
    if (!(d.lo != d.hi) || !isfinite(d.lo) || !isfinite(d.hi) || d.labels > 64 || d.width < 0 ||
        d.height < 0) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_contour_legend_draw: bad legend (lo %g, hi %g, %u labels, %d x %d)",
                 (double)d.lo, (double)d.hi, d.labels, d.width, d.height);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    GLint clip[4], vp[4];
    adv__gl_clip_box(clip);
    glGetIntegerv(GL_VIEWPORT, vp);
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_VIEWPORT | ADV__GL_CLEAR);
    glEnable(GL_SCISSOR_TEST);
    int left = vp[0] + d.x, top = vp[1] + vp[3] - d.y; /* window y of the bar's top edge */
    const float frame[3] = { 0.05f, 0.05f, 0.05f };
    fill(left - 1, top - d.height - 1, d.width + 2, d.height + 2, clip, frame);
    /* Band by band (or row by row), bottom (lo) to top (hi). */
    uint32_t rows = d.bands ? d.bands : (uint32_t)d.height;
    for (uint32_t i = 0; i < rows; i++) {
        int y0 = (int)lround((double)d.height * i / rows);
        int y1 = (int)lround((double)d.height * (i + 1) / rows);
        float rgb[3];
        adv_contour_colormap_eval(rgb, d.colormap, ((float)i + 0.5f) / (float)rows);
        fill(left, top - d.height + y0, d.width, y1 - y0, clip, rgb);
    }
    const float white[3] = { 1, 1, 1 };
    adv_result r = ADV_OK;
    for (uint32_t k = 0; k < d.labels && r == ADV_OK; k++) {
        double f = d.labels > 1 ? (double)k / (d.labels - 1) : 0.0;
        /* the bar covers window rows top - height .. top - 1: f = 1 ticks its top row */
        int y = (int)lround((d.height - 1) * (1.0 - f)); /* rows below the bar's top row */
        fill(left + d.width, top - 1 - y, 4, 1, clip, white);
        char label[64];
        snprintf(label, sizeof label, d.format, d.lo + f * (d.hi - d.lo));
        adv__gl_state_restore(&saved); /* the labels see the caller's scissor */
        r = adv_text_draw(text, d.x + d.width + 6, d.y + y - 4 * d.text_scale, label,
                          &(adv_text_style){ .scale = d.text_scale });
        glEnable(GL_SCISSOR_TEST);
    }
    adv__gl_state_restore(&saved);
    if (r == ADV_OK && d.title)
        r = adv_text_draw(text, d.x, d.y - 12 * d.text_scale, d.title,
                          &(adv_text_style){ .scale = d.text_scale });
    return r;
}
