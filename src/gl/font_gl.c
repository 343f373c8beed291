/* advgl_gl: strings drawn from a glyph atlas through any transform (advgl/font_gl.h). */
#include "internal.h"

#include <advgl/font_gl.h>

#include <stdlib.h>
#include <string.h>

#include "advgl_gl_shaders.h"

enum { MODE_COVERAGE = 0, MODE_SDF = 1, MODE_SOLID = 2 };

adv_result adv_font_gl_init(adv_font_gl* f, const adv_glyph_atlas* atlas)
{
    ADV_ASSERT(f && atlas && atlas->image.pixels && atlas->image.channels == 1);
    *f = (adv_font_gl){ .atlas = atlas };
    adv_result r = adv_program_init(&f->program, &(adv_program_desc){ .vs = &adv_glsl_font_vert,
                                                                      .fs = &adv_glsl_font_frag,
                                                                      .label = "adv_font_gl" });
    /* A distance field is uploaded as floats: 8-bit textures are filtered with 8-bit results
     * on llvmpipe (and most GPUs), which at 16x magnification quantises the distance to steps
     * of 1/16 texel, a screen pixel; float texels interpolate smoothly between the samples. */
    adv_image sdf = { 0 };
    if (r == ADV_OK && atlas->mode == ADV_GLYPH_SDF)
        r = adv_image_convert(&sdf, &atlas->image, 1, ADV_PIXEL_F32);
    if (r == ADV_OK)
        r = adv_texture_init(&f->texture, sdf.pixels ? &sdf : &atlas->image,
                             &(adv_texture_desc){ .nearest = atlas->mode == ADV_GLYPH_BITMAP,
                                                  .wrap = GL_CLAMP_TO_EDGE,
                                                  .label = "adv_font_gl atlas" });
    adv_image_deinit(&sdf);
    if (r != ADV_OK) {
        adv_font_gl_deinit(f);
        return r;
    }
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_VERTEX);
    glGenVertexArrays(1, &f->vao);
    glGenBuffers(1, &f->vbo);
    glBindVertexArray(f->vao);
    glBindBuffer(GL_ARRAY_BUFFER, f->vbo);
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float), (const void*)0);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float),
                          (const void*)(2 * sizeof(float)));
    adv_gl_label(GL_BUFFER, f->vbo, "adv_font_gl quads");
    adv__gl_state_restore(&saved);
    const adv_program* pr = &f->program; /* every label draws: no lookups per draw */
    f->u_transform = adv_program_uniform(pr, "u_transform");
    f->u_atlas = adv_program_uniform(pr, "u_atlas");
    f->u_atlas_size = adv_program_uniform(pr, "u_atlas_size");
    f->u_spread = adv_program_uniform(pr, "u_spread");
    f->u_edge = adv_program_uniform(pr, "u_edge");
    f->u_mode = adv_program_uniform(pr, "u_mode");
    f->u_color = adv_program_uniform(pr, "u_color");
    return ADV_OK;
}

void adv_font_gl_deinit(adv_font_gl* f)
{
    ADV_ASSERT(f);
    if (f->vbo)
        glDeleteBuffers(1, &f->vbo);
    if (f->vao)
        glDeleteVertexArrays(1, &f->vao);
    adv_texture_deinit(&f->texture);
    adv_program_deinit(&f->program);
    *f = (adv_font_gl){ 0 };
}

/* Six vertices (x, y, u, v) of a quad. */
static void put_quad(float* v, float x0, float y0, float x1, float y1, float u0, float v0,
                     float u1, float v1)
{
    const float q[24] = { x0, y0, u0, v1, x1, y0, u1, v1, x1, y1, u1, v0,
                          x0, y0, u0, v1, x1, y1, u1, v0, x0, y1, u0, v0 };
    memcpy(v, q, sizeof q);
}

static adv_font_gl_style resolved(const adv_font_gl_style* style)
{
    adv_font_gl_style st = style ? *style : (adv_font_gl_style){ 0 };
    if (st.color[0] == 0 && st.color[1] == 0 && st.color[2] == 0 && st.color[3] == 0)
        st.color[0] = st.color[1] = st.color[2] = st.color[3] = 1;
    if (!(st.sdf_edge > 0))
        st.sdf_edge = 1;
    return st;
}

static void set_color(GLint loc, const float c[4])
{
    glUniform4f(loc, c[0] * c[3], c[1] * c[3], c[2] * c[3], c[3]);
}

/* What a draw changes: of the units only 0, no framebuffer, viewport or attribute value. */
#define DRAW_GROUPS                                                                                \
    (ADV__GL_PROGRAM | ADV__GL_VERTEX | ADV__GL_TEXTURES | ADV__GL_UNITS(1) | ADV__GL_DEPTH |      \
     ADV__GL_STENCIL | ADV__GL_BLEND | ADV__GL_RASTER)

/* The draw itself, state saved by the caller. box: x0 y0 x1 y1 or NULL for none. */
static adv_result draw(adv_font_gl* f, const float transform[16], const char* text,
                       const adv_font_gl_style* st, const float* box)
{
    const adv_glyph_atlas* a = f->atlas;
    /* one layout: a quad per codepoint at most, so strlen quads always hold it */
    size_t cap = strlen(text);
    adv_glyph_quad* q = malloc((cap ? cap : 1) * sizeof *q);
    size_t n = q ? adv_glyph_layout_build(q, cap, a, text, SIZE_MAX, NULL) : 0;
    ADV_ASSERT(n <= cap);
    bool has_box = box && st->background[3] > 0;
    size_t quads = n + has_box;
    float* v = q && quads ? malloc(quads * 24 * sizeof *v) : NULL;
    if (!q || (quads && !v)) {
        free(q);
        free(v);
        adv_logf(ADV_LOG_ERROR, "adv_font_gl_draw: out of memory for %zu quads", cap + 1);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    if (quads == 0) {
        free(q);
        return ADV_OK;
    }
    float* p = v;
    if (has_box) {
        put_quad(p, box[0], box[1], box[2], box[3], 0, 0, 0, 0);
        p += 24;
    }
    for (size_t i = 0; i < n; i++, p += 24)
        put_quad(p, q[i].x0, q[i].y0, q[i].x1, q[i].y1, q[i].u0, q[i].v0, q[i].u1, q[i].v1);
    free(q);

    adv__gl_pass_raster();
    if (st->depth_test) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LEQUAL);
    } else {
        glDisable(GL_DEPTH_TEST);
    }
    glDepthMask(GL_FALSE);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_COLOR_LOGIC_OP);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glBlendEquation(GL_FUNC_ADD);
    adv__gl_bind_texture(0, GL_TEXTURE_2D, f->texture.id, 0);
    glBindVertexArray(f->vao);
    glBindBuffer(GL_ARRAY_BUFFER, f->vbo);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(quads * 24 * sizeof *v), v, GL_STREAM_DRAW);
    free(v);
    glUseProgram(f->program.id);
    glUniformMatrix4fv(f->u_transform, 1, GL_FALSE, transform);
    glUniform1i(f->u_atlas, 0);
    glUniform2f(f->u_atlas_size, (float)a->image.width, (float)a->image.height);
    glUniform1f(f->u_spread, a->sdf_spread);
    glUniform1f(f->u_edge, st->sdf_edge);
    GLint mode = f->u_mode, color = f->u_color;
    if (has_box) {
        glUniform1i(mode, MODE_SOLID);
        set_color(color, st->background);
        glDrawArrays(GL_TRIANGLES, 0, 6);
    }
    glUniform1i(mode, a->mode == ADV_GLYPH_SDF ? MODE_SDF : MODE_COVERAGE);
    set_color(color, st->color);
    glDrawArrays(GL_TRIANGLES, has_box ? 6 : 0, (GLsizei)(n * 6));
    return ADV_OK;
}

adv_result adv_font_gl_draw(adv_font_gl* f, const float transform[16], const char* text,
                            const adv_font_gl_style* style)
{
    ADV_ASSERT(f && f->program.id && transform && text);
    adv_font_gl_style st = resolved(style);
    float box[4];
    memcpy(box, st.box, sizeof box);
    if (box[0] == 0 && box[1] == 0 && box[2] == 0 && box[3] == 0) {
        adv_text_extent e;
        adv_glyph_layout_build(NULL, 0, f->atlas, text, SIZE_MAX, &e);
        float line = (float)f->atlas->line_height / 64.0f;
        box[0] = 0;
        box[2] = (float)e.width / 64.0f;
        box[3] = (float)f->atlas->ascender / 64.0f;
        box[1] = (float)f->atlas->descender / 64.0f - (float)(e.lines ? e.lines - 1 : 0) * line;
    }
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, DRAW_GROUPS); /* unit 0 active */
    adv_result r = draw(f, transform, text, &st, box);
    adv__gl_state_restore(&saved);
    return r;
}

adv_result adv_font_gl_draw_label(adv_font_gl* f, const adv_font_gl_label* label,
                                  const char* text, const adv_font_gl_style* style)
{
    ADV_ASSERT(f && f->program.id && label && text);
    adv_font_gl_style st = resolved(style);
    const adv_glyph_atlas* a = f->atlas;
    int s = label->scale > 0 ? label->scale : 1, pad = label->padding;
    adv_text_extent e;
    adv_glyph_layout_build(NULL, 0, a, text, SIZE_MAX, &e);
    int lines = e.lines ? (int)e.lines : 1;
    int w = label->box_width > 0 ? label->box_width : ((e.width + 63) / 64 + 2 * pad) * s;
    int h = label->box_height > 0 ? label->box_height
                                  : (lines * ((a->line_height + 63) / 64) + 2 * pad) * s;
    /* The viewport is the box; layout (y up, first baseline at 0) to its pixels: x from the
     * box's left + pad, y from pad + ascender below its top. */
    int asc = (a->ascender + 63) / 64;
    float ox = (float)(pad * s), oy = (float)(h - (pad + asc) * s);
    float sx = 2.0f * (float)s / (float)w, sy = 2.0f * (float)s / (float)h;
    const float m[16] = { sx, 0, 0, 0, 0, sy, 0, 0, 0, 0, 1, 0,
                          2.0f * ox / (float)w - 1.0f, 2.0f * oy / (float)h - 1.0f, 0, 1 };
    float box[4] = { -ox / (float)s, -oy / (float)s, ((float)w - ox) / (float)s,
                     ((float)h - oy) / (float)s };
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, DRAW_GROUPS | ADV__GL_VIEWPORT);
    const int* vp = saved.viewport;
    glViewport(vp[0] + label->x, vp[1] + vp[3] - label->y - h, (GLsizei)w, (GLsizei)h);
    st.depth_test = false;
    adv_result r = draw(f, m, text, &st, box);
    adv__gl_state_restore(&saved);
    return r;
}
