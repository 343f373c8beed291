/*
 * advgl/text.h -- labels drawn over a GL picture, for demo panels ("box filter", "level 3 of
 * 11"), not for typesetting: UTF-8 text in DejaVu Sans (found through fontconfig; advgl/font.h)
 * from a coverage glyph atlas per size (advgl/font_gl.h), pixel-aligned, so each glyph is
 * FreeType's own anti-aliased rendering. style.bitmap picks plot.h's 5 x 7 bitmap font instead
 * (pixel-exact against adv_plot_text: what tests that read label pixels use). When no font can
 * be opened, adv_text_init warns and every label uses the bitmap font.
 *
 * Layer: advgl_driver (it opens the font through advgl_io and draws through advgl_gl).
 * Requires a current GL context.
 */
#ifndef ADVGL_TEXT_H
#define ADVGL_TEXT_H

#include <advgl/gl.h>
#include <stdbool.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct adv_text {
    struct adv_text_fonts* fonts; /* the font and its atlases, one per scale, made when needed */
} adv_text;

/* Open the default font and make the bitmap font's atlas. ADV_ERR_SHADER as adv_program_init,
 * ADV_ERR_OUT_OF_MEMORY. On failure *t is zeroed. Changes, and restores: texture unit 0's 2D
 * binding and the active unit, the pixel-unpack state, the VAO and array buffer bindings.
 * Leaves: nothing. */
adv_result adv_text_init(adv_text* t);
/* Safe on a zeroed struct; leaves it zeroed. */
void adv_text_deinit(adv_text* t);

typedef struct adv_text_style {
    int scale;           /* size: the line height of plot.h's font times scale (9 * scale
                            pixels; DejaVu Sans at 9 * scale + 1 pixels per em, up to
                            scale 16), default (0) 2 */
    float color[4];      /* default (all 0) opaque white */
    float background[4]; /* a box behind the text, padded by `scale` pixels; alpha 0: none
                             (default: translucent black, set background_none for none) */
    bool background_none;
    bool bitmap;         /* plot.h's 5 x 7 font magnified scale times, pixel-exact; default off */
} adv_text_style;

/* Draw UTF-8 text ('\n' starts a line) with its box's top-left corner x, y pixels right of and
 * below the top-left corner of the current viewport, blended over what is there (premultiplied
 * over), without depth test. The current scissor test and box apply (a panel clips its
 * labels). style may be NULL for the defaults (white on translucent black, scale 2). The box
 * is the text's advance width by its lines' height, padded by `scale` pixels; with bitmap,
 * adv_plot_text_width(text, scale) + 2 * scale pixels wide and lines * 9 * scale + scale tall,
 * the glyphs at (x + scale, y + scale) exactly as adv_plot_text draws them. The first draw at a
 * new scale builds that size's atlas (a few milliseconds). ADV_ERR_OUT_OF_MEMORY.
 * Requires: nothing (the colour mask and GL_FRAMEBUFFER_SRGB apply as the caller set them).
 * Changes, and restores: the viewport, program, VAO and array buffer, texture unit 0's binding and sampler and
 * the active unit, the pixel-unpack state, the depth and stencil tests (off), blending
 * (premultiplied over), the logic op (off), the rasterisation (polygons filled, no culling,
 * clip distance, rasterizer discard or polygon offset).
 * Leaves: only the label's pixels. */
adv_result adv_text_draw(adv_text* t, int x, int y, const char* text, const adv_text_style* style);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_TEXT_H */
