/* advgl_gl: labels in plot.h's bitmap font, drawn over the framebuffer (advgl/text.h). */
#include "internal.h"

#include <advgl/plot.h>
#include <advgl/text.h>

#include "advgl_gl_shaders.h"

adv_result adv_text_init(adv_text* t)
{
    ADV_ASSERT(t);
    *t = (adv_text){ 0 };
    adv_result r =
        adv_program_init(&t->program, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                           .fs = &adv_glsl_text_frag,
                                                           .label = "adv_text" });
    if (r == ADV_OK)
        r = adv_fullscreen_init(&t->triangle);
    if (r != ADV_OK)
        adv_text_deinit(t);
    return r;
}

void adv_text_deinit(adv_text* t)
{
    ADV_ASSERT(t);
    if (t->texture)
        glDeleteTextures(1, &t->texture);
    adv_fullscreen_deinit(&t->triangle);
    adv_program_deinit(&t->program);
    *t = (adv_text){ 0 };
}

static adv_plot_color to_u8(const float c[4])
{
    uint8_t v[4];
    for (int k = 0; k < 4; k++) {
        float f = c[k] < 0 ? 0 : c[k] > 1 ? 1 : c[k];
        v[k] = (uint8_t)(f * 255.0f + 0.5f);
    }
    return (adv_plot_color){ v[0], v[1], v[2], v[3] };
}

static int line_count(const char* text)
{
    int n = 1;
    for (const char* p = text; *p; p++)
        n += *p == '\n';
    return n;
}

/* The label as a premultiplied RGBA image: background box, then the glyphs over it. */
static adv_result render_label(adv_image* img, const char* text, const adv_text_style* st)
{
    int pad = st->scale;
    int w = adv_plot_text_width(text, st->scale) + 2 * pad;
    int h = line_count(text) * ADV_PLOT_FONT_LINE * st->scale + 2 * pad - st->scale;
    adv_result r =
        adv_image_init(img, (uint32_t)(w > 1 ? w : 1), (uint32_t)h, 4, ADV_PIXEL_U8, NULL);
    if (r != ADV_OK)
        return r;
    if (!st->background_none && st->background[3] > 0)
        adv_plot_fill_rect(img, (adv_plot_rect){ 0, 0, w, h }, to_u8(st->background));
    adv_plot_text(img, pad, pad, text, st->scale, to_u8(st->color));
    return ADV_OK;
}

static adv_text_style resolved_style(const adv_text_style* style)
{
    adv_text_style st = style ? *style : (adv_text_style){ 0 };
    if (st.scale < 1)
        st.scale = 2;
    if (st.color[0] == 0 && st.color[1] == 0 && st.color[2] == 0 && st.color[3] == 0)
        st.color[0] = st.color[1] = st.color[2] = st.color[3] = 1;
    if (!style) {
        const float shade[4] = { 0, 0, 0, 0.6f };
        for (int k = 0; k < 4; k++)
            st.background[k] = shade[k];
    }
    return st;
}

static void upload(adv_text* t, const adv_image* img)
{
    if (!t->texture) {
        glGenTextures(1, &t->texture);
        glBindTexture(GL_TEXTURE_2D, t->texture);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        adv_gl_label(GL_TEXTURE, t->texture, "adv_text label");
    }
    glBindTexture(GL_TEXTURE_2D, t->texture);
    adv__gl_unpack_set(NULL);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, (GLsizei)img->width, (GLsizei)img->height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, img->pixels);
}

/* What a label changes: no framebuffer, clear value, attribute, and of the units only 0. */
#define LABEL_GROUPS                                                                               \
    (ADV__GL_VIEWPORT | ADV__GL_PROGRAM | ADV__GL_VERTEX | ADV__GL_TEXTURES | ADV__GL_UNITS(1) |   \
     ADV__GL_DEPTH | ADV__GL_STENCIL | ADV__GL_BLEND | ADV__GL_RASTER | ADV__GL_PIXEL_STORE)

adv_result adv_text_draw(adv_text* t, int x, int y, const char* text, const adv_text_style* style)
{
    ADV_ASSERT(t && t->program.id && text);
    adv_text_style st = resolved_style(style);
    adv_image img = { 0 };
    adv_result r = render_label(&img, text, &st);
    if (r != ADV_OK)
        return r;
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, LABEL_GROUPS); /* unit 0 active */
    upload(t, &img);
    /* The label's pixels: viewport y counts up from the bottom, the label's rows down from the
     * top of the caller's viewport. */
    const int* vp = saved.viewport;
    int h = (int)img.height;
    glViewport(vp[0] + x, vp[1] + vp[3] - y - h, (GLsizei)img.width, (GLsizei)h);
    adv__gl_pass_raster();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_COLOR_LOGIC_OP);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glBlendEquation(GL_FUNC_ADD);
    glBindSampler(0, 0);
    glUseProgram(t->program.id);
    glUniform1i(adv_program_uniform(&t->program, "u_label"), 0);
    adv_fullscreen_draw(&t->triangle);
    adv__gl_state_restore(&saved);
    adv_image_deinit(&img);
    return ADV_OK;
}
