/* advgl_gl: brush stamps blended into a canvas (see advgl/paint_gl.h). */
#include "internal.h"

#include <advgl/paint_gl.h>
#include <advgl/texture.h>

#include "advgl_gl_shaders.h"

#include <math.h>

enum { FOOTPRINT_SIZE = 256, CHUNK = 256, COPY_MARGIN = 2 };

adv_result adv_paint_gl_init(adv_paint_gl* p)
{
    ADV_ASSERT(p);
    *p = (adv_paint_gl){ .footprint_hardness = -1.0f };
    adv_result r =
        adv_program_init(&p->program, &(adv_program_desc){ .vs = &adv_glsl_paint_stamp_vert,
                                                           .fs = &adv_glsl_paint_stamp_frag,
                                                           .label = "adv_paint_gl stamp" });
    if (r != ADV_OK) {
        adv_paint_gl_deinit(p);
        return r;
    }
    const adv_program* pr = &p->program;
    p->u_canvas = adv_program_uniform(pr, "u_canvas");
    p->u_mode = adv_program_uniform(pr, "u_mode");
    p->u_color = adv_program_uniform(pr, "u_color");
    p->u_copy_origin = adv_program_uniform(pr, "u_copy_origin");
    p->u_copy_size = adv_program_uniform(pr, "u_copy_size");
    p->u_copy_valid = adv_program_uniform(pr, "u_copy_valid");

    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_PROGRAM | ADV__GL_VERTEX);
    glUseProgram(pr->id);
    glUniform1i(adv_program_uniform(pr, "u_footprint"), 0);
    glUniform1i(adv_program_uniform(pr, "u_copy"), 1);
    glGenVertexArrays(1, &p->vao);
    glGenBuffers(1, &p->vbo);
    glBindVertexArray(p->vao);
    glBindBuffer(GL_ARRAY_BUFFER, p->vbo);
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glVertexAttribDivisor(0, 1);
    glVertexAttribDivisor(1, 1);
    adv__gl_state_restore(&saved);
    adv_gl_label(GL_VERTEX_ARRAY, p->vao, "adv_paint_gl stamps");
    adv_gl_label(GL_BUFFER, p->vbo, "adv_paint_gl stamps");

    glGenSamplers(1, &p->sampler);
    glSamplerParameteri(p->sampler, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glSamplerParameteri(p->sampler, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(p->sampler, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(p->sampler, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    adv_gl_label(GL_SAMPLER, p->sampler, "adv_paint_gl linear");
    return ADV_OK;
}

void adv_paint_gl_deinit(adv_paint_gl* p)
{
    ADV_ASSERT(p);
    if (p->sampler)
        glDeleteSamplers(1, &p->sampler);
    if (p->copy)
        glDeleteTextures(1, &p->copy);
    if (p->footprint)
        glDeleteTextures(1, &p->footprint);
    if (p->vbo)
        glDeleteBuffers(1, &p->vbo);
    if (p->vao)
        glDeleteVertexArrays(1, &p->vao);
    adv_program_deinit(&p->program);
    *p = (adv_paint_gl){ 0 };
}

/* ---- resources made on demand ---------------------------------------------------------------- */

/* The footprint texture for `hardness`, made again when it differs from the last one's. */
static adv_result fit_footprint(adv_paint_gl* p, float hardness)
{
    if (p->footprint && p->footprint_hardness == hardness)
        return ADV_OK;
    adv_image img = { 0 };
    adv_result r = adv_paint_footprint(&img, FOOTPRINT_SIZE, hardness);
    adv_texture t = { 0 };
    if (r == ADV_OK)
        r = adv_texture_init(
            &t, &img,
            &(adv_texture_desc){ .wrap = GL_CLAMP_TO_EDGE, .label = "adv_paint_gl footprint" });
    adv_image_deinit(&img);
    if (r != ADV_OK)
        return r;
    if (p->footprint)
        glDeleteTextures(1, &p->footprint);
    p->footprint = t.id;
    p->footprint_hardness = hardness;
    return ADV_OK;
}

/* Room for n stamps in the vertex buffer (bound to GL_ARRAY_BUFFER, the VAO bound). */
static void fit_buffer(adv_paint_gl* p, size_t n)
{
    if (n <= p->vbo_capacity)
        return;
    size_t cap = p->vbo_capacity ? p->vbo_capacity : 64;
    while (cap < n)
        cap *= 2;
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(cap * sizeof(adv_paint_stamp)), NULL,
                 GL_STREAM_DRAW);
    p->vbo_capacity = cap;
}

static GLenum canvas_internal_format(const adv_target* c)
{
    return c->color == ADV_COLOR_RGBA32F   ? GL_RGBA32F
           : c->color == ADV_COLOR_RGBA16F ? GL_RGBA16F
           : c->srgb                       ? GL_SRGB8_ALPHA8
                                           : GL_RGBA8;
}

/* The smudge copy texture, at least w x h, in the canvas's own format (glCopyTexSubImage2D
 * copies between like formats); left bound on unit 1 (the active unit). */
static void fit_copy(adv_paint_gl* p, const adv_target* canvas, int w, int h)
{
    GLenum want = canvas_internal_format(canvas);
    if (p->copy && p->copy_w >= w && p->copy_h >= h && p->copy_format == want) {
        glBindTexture(GL_TEXTURE_2D, p->copy);
        return;
    }
    if (p->copy)
        glDeleteTextures(1, &p->copy);
    int cw = p->copy_w > w ? p->copy_w : w, ch = p->copy_h > h ? p->copy_h : h;
    p->copy = adv__gl_texture_2d((GLint)want, GL_RGBA, GL_FLOAT, GL_LINEAR, cw, ch);
    p->copy_w = cw, p->copy_h = ch, p->copy_format = want;
    adv_gl_label(GL_TEXTURE, p->copy, "adv_paint_gl smudge copy");
}

/* ---- drawing ------------------------------------------------------------------------------- */

#define STAMP_GROUPS                                                                               \
    (ADV__GL_FRAMEBUFFERS | ADV__GL_VIEWPORT | ADV__GL_PROGRAM | ADV__GL_VERTEX |                  \
     ADV__GL_TEXTURES | ADV__GL_UNITS(2) | ADV__GL_DEPTH | ADV__GL_STENCIL | ADV__GL_BLEND |       \
     ADV__GL_RASTER)

static void set_pass_state(const adv_paint_gl* p, const adv_target* canvas, const adv_brush* b)
{
    glBindFramebuffer(GL_FRAMEBUFFER, canvas->fbo);
    glViewport(0, 0, canvas->width, canvas->height);
    glDisable(GL_SCISSOR_TEST);
    adv__gl_pass_raster();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_COLOR_LOGIC_OP);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC1_COLOR);
    glUseProgram(p->program.id);
    glUniform2f(p->u_canvas, (float)canvas->width, (float)canvas->height);
    glUniform1i(p->u_mode, (GLint)b->mode);
    glUniform3f(p->u_color, b->color[0], b->color[1], b->color[2]);
    adv__gl_bind_texture(0, GL_TEXTURE_2D, p->footprint, p->sampler);
    glBindSampler(1, p->sampler);
    glBindVertexArray(p->vao);
    glBindBuffer(GL_ARRAY_BUFFER, p->vbo);
}

/* Point the instance attributes at stamp `first` of the buffer. */
static void attributes_from(size_t first)
{
    size_t base = first * sizeof(adv_paint_stamp);
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(adv_paint_stamp), (const void*)base);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(adv_paint_stamp),
                          (const void*)(base + offsetof(adv_paint_stamp, from_x)));
}

static int clampi(int v, int lo, int hi) { return v < lo ? lo : v > hi ? hi : v; }

/* One smudge stamp: copy the canvas under the previous stamp, then draw stamp i with it. */
static void smudge_stamp(adv_paint_gl* p, const adv_target* canvas, const adv_paint_stamp* st,
                         size_t i)
{
    if (st->from_x == st->x && st->from_y == st->y)
        return; /* the first stamp of a stroke: nothing to drag yet */
    float half = 0.5f * st->size;
    int x0 = clampi((int)floorf(st->from_x - half) - COPY_MARGIN, 0, canvas->width);
    int x1 = clampi((int)ceilf(st->from_x + half) + COPY_MARGIN, 0, canvas->width);
    int y0 = clampi((int)floorf(st->from_y - half) - COPY_MARGIN, 0, canvas->height);
    int y1 = clampi((int)ceilf(st->from_y + half) + COPY_MARGIN, 0, canvas->height);
    if (x1 <= x0 || y1 <= y0)
        return; /* picked up off the canvas */
    glActiveTexture(GL_TEXTURE1);
    fit_copy(p, canvas, x1 - x0, y1 - y0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, canvas->fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, x0, y0, x1 - x0, y1 - y0);
    glActiveTexture(GL_TEXTURE0);
    glUniform2f(p->u_copy_origin, (float)x0, (float)y0);
    glUniform2f(p->u_copy_size, (float)p->copy_w, (float)p->copy_h);
    glUniform2f(p->u_copy_valid, (float)(x1 - x0), (float)(y1 - y0));
    attributes_from(i);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, 1);
}

static adv_result check_canvas(const adv_target* c)
{
    if (!c->fbo || !c->color_tex || c->samples > 1) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_paint_gl: the canvas must be a single-sampled target with colour "
                 "(samples %d, colour texture %u)",
                 c->samples, (unsigned)c->color_tex);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return ADV_OK;
}

adv_result adv_paint_gl_stamps(adv_paint_gl* p, const adv_target* canvas,
                               const adv_paint_stamp* stamps, size_t count, const adv_brush* brush)
{
    ADV_ASSERT(p && p->program.id && canvas && brush && (stamps || count == 0));
    adv_result r = check_canvas(canvas);
    if (r != ADV_OK || count == 0)
        return r;
    adv_brush b = adv_brush_resolved(brush);
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, STAMP_GROUPS | ADV__GL_PIXEL_STORE);
    r = fit_footprint(p, b.hardness);
    if (r == ADV_OK) {
        set_pass_state(p, canvas, &b);
        fit_buffer(p, count);
        glBufferSubData(GL_ARRAY_BUFFER, 0, (GLsizeiptr)(count * sizeof *stamps), stamps);
        if (b.mode == ADV_BRUSH_SMUDGE) {
            for (size_t i = 0; i < count; i++)
                smudge_stamp(p, canvas, &stamps[i], i);
        } else {
            attributes_from(0);
            glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, (GLsizei)count);
        }
    }
    adv__gl_state_restore(&saved);
    return r;
}

adv_result adv_paint_gl_stroke(adv_paint_gl* p, const adv_target* canvas,
                               const adv_paint_point* points, size_t count, const adv_brush* brush)
{
    ADV_ASSERT(p && canvas && brush && (points || count == 0));
    adv_paint_spacer s;
    adv_paint_spacer_init(&s, brush);
    adv_paint_stamp chunk[CHUNK];
    adv_result r = check_canvas(canvas);
    for (size_t i = 0; i < count && r == ADV_OK; i++) {
        adv_paint_spacer_add(&s, points[i]);
        size_t n;
        while (r == ADV_OK && (n = adv_paint_spacer_take(&s, chunk, CHUNK)) > 0)
            r = adv_paint_gl_stamps(p, canvas, chunk, n, brush);
    }
    return r;
}

adv_result adv_paint_gl_strokes(adv_paint_gl* p, const adv_target* canvas,
                                const adv_paint_stroke* strokes, size_t count)
{
    ADV_ASSERT(strokes || count == 0);
    adv_result r = ADV_OK;
    for (size_t i = 0; i < count && r == ADV_OK; i++)
        r = adv_paint_gl_stroke(p, canvas, strokes[i].points, strokes[i].count, &strokes[i].brush);
    return r;
}
