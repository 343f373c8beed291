/* advgl_driver: panel labels in DejaVu Sans, or plot.h's bitmap font (advgl/text.h). */
#include <advgl/font.h>
#include <advgl/font_gl.h>
#include <advgl/plot.h>
#include <advgl/text.h>

#include <stdlib.h>

enum { SCALES = 16 }; /* scales 1..16 get their own atlas; larger ones use the 16's */

typedef struct sized {
    adv_glyph_atlas atlas;
    adv_font_gl gl;
    bool failed; /* the atlas could not be made (logged once): this scale draws bitmap */
} sized;

struct adv_text_fonts {
    adv_font* font; /* NULL: none could be opened, every label is bitmap */
    adv_glyph_atlas bitmap_atlas;
    adv_font_gl bitmap;
    sized sizes[SCALES];
};

adv_result adv_text_init(adv_text* t)
{
    ADV_ASSERT(t);
    *t = (adv_text){ 0 };
    struct adv_text_fonts* f = calloc(1, sizeof *f);
    if (!f) {
        adv_logf(ADV_LOG_ERROR, "adv_text_init: out of memory");
        return ADV_ERR_OUT_OF_MEMORY;
    }
    t->fonts = f;
    adv_result r = adv_glyph_atlas_init_bitmap(&f->bitmap_atlas);
    if (r == ADV_OK)
        r = adv_font_gl_init(&f->bitmap, &f->bitmap_atlas);
    if (r != ADV_OK) {
        adv_text_deinit(t);
        return r;
    }
    /* The font is opened once; its atlases are made at the sizes labels ask for. */
    if (adv_font_create(&f->font, NULL) != ADV_OK)
        adv_logf(ADV_LOG_WARN, "adv_text: no font opened (see above); labels use the bitmap font");
    return ADV_OK;
}

void adv_text_deinit(adv_text* t)
{
    ADV_ASSERT(t);
    struct adv_text_fonts* f = t->fonts;
    if (f) {
        for (int i = 0; i < SCALES; i++) {
            adv_font_gl_deinit(&f->sizes[i].gl);
            adv_glyph_atlas_deinit(&f->sizes[i].atlas);
        }
        adv_font_gl_deinit(&f->bitmap);
        adv_glyph_atlas_deinit(&f->bitmap_atlas);
        adv_font_destroy(f->font);
        free(f);
    }
    *t = (adv_text){ 0 };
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
    if (st.background_none)
        st.background[3] = 0;
    return st;
}

static int line_count(const char* text)
{
    int n = 1;
    for (const char* p = text; *p; p++)
        n += *p == '\n';
    return n;
}

/* The real font's GL half at scale (its atlas built on first use), or NULL for none. */
static adv_font_gl* sized_font(struct adv_text_fonts* f, int scale)
{
    if (!f->font)
        return NULL;
    int i = (scale < SCALES ? scale : SCALES) - 1;
    sized* z = &f->sizes[i];
    if (z->gl.program.id)
        return &z->gl;
    if (z->failed)
        return NULL; /* not again every frame */
    adv_font* font = NULL;
    adv_font_desc d = { .path = adv_font_path(f->font), .pixel_size = (uint32_t)(9 * (i + 1) + 1) };
    adv_result r = adv_font_create(&font, &d);
    if (r == ADV_OK)
        r = adv_font_atlas_init(&z->atlas, font, NULL);
    adv_font_destroy(font);
    if (r == ADV_OK)
        r = adv_font_gl_init(&z->gl, &z->atlas);
    if (r != ADV_OK) {
        adv_glyph_atlas_deinit(&z->atlas);
        z->failed = true;
        adv_logf(ADV_LOG_WARN, "adv_text: no atlas at scale %d (see above); its labels use the "
                 "bitmap font", i + 1);
        return NULL;
    }
    return &z->gl;
}

adv_result adv_text_draw(adv_text* t, int x, int y, const char* text, const adv_text_style* style)
{
    ADV_ASSERT(t && t->fonts && text);
    adv_text_style st = resolved_style(style);
    adv_font_gl_style fs = { .color = { st.color[0], st.color[1], st.color[2], st.color[3] },
                             .background = { st.background[0], st.background[1],
                                             st.background[2], st.background[3] } };
    adv_font_gl* real = st.bitmap ? NULL : sized_font(t->fonts, st.scale);
    if (real)
        return adv_font_gl_draw_label(real, &(adv_font_gl_label){ .x = x, .y = y,
                                                                  .padding = st.scale },
                                      text, &fs);
    /* plot.h's cells magnified, in the box adv_plot_text's metrics give. */
    int w = adv_plot_text_width(text, st.scale) + 2 * st.scale;
    int h = line_count(text) * ADV_PLOT_FONT_LINE * st.scale + st.scale;
    return adv_font_gl_draw_label(&t->fonts->bitmap,
                                  &(adv_font_gl_label){ .x = x, .y = y, .scale = st.scale,
                                                        .padding = 1, .box_width = w > 1 ? w : 1,
                                                        .box_height = h },
                                  text, &fs);
}
