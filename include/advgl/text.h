/*
 * advgl/text.h -- labels drawn over a GL picture: advgl/plot.h's 5 x 7 bitmap font rendered
 * into a small image on the CPU, uploaded, and blended over the current framebuffer. For demo
 * panels ("box filter", "level 3 of 11"), not for typesetting.
 *
 * Layer: advgl_gl. Requires a current GL context.
 */
#ifndef ADVGL_TEXT_H
#define ADVGL_TEXT_H

#include <advgl/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct adv_text {
    adv_program program;
    adv_fullscreen triangle;
    GLuint texture;
} adv_text;

/* ADV_ERR_SHADER as adv_program_init. On failure *t is zeroed. Changes, and restores: the VAO
 * binding. Leaves: nothing. */
adv_result adv_text_init(adv_text* t);
/* Safe on a zeroed struct; leaves it zeroed. */
void adv_text_deinit(adv_text* t);

typedef struct adv_text_style {
    int scale;           /* integer pixel scale of the font, default (0) 2 */
    float color[4];      /* default (all 0) opaque white */
    float background[4]; /* a box behind the text, padded by `scale` pixels; alpha 0: none
                             (default: translucent black, set background_none for none) */
    bool background_none;
} adv_text_style;

/* Draw text ('\n' starts a line) with its top-left corner x, y pixels right of and below the
 * top-left corner of the current viewport, blended over what is there (premultiplied over),
 * without depth test. The current scissor test and box apply (a panel clips its labels).
 * style may be NULL for the defaults (white on translucent black, scale 2); the box is
 * adv_plot_text_width(text, scale) + 2 * scale pixels wide. ADV_ERR_OUT_OF_MEMORY for the CPU
 * image.
 * Requires: nothing (the colour mask and GL_FRAMEBUFFER_SRGB apply as the caller set them).
 * Changes, and restores: the viewport, program, VAO, texture unit 0's binding and sampler and
 * the active unit, the pixel-unpack state, the depth and stencil tests (off), blending
 * (premultiplied over), the logic op (off), the rasterisation (polygons filled, no culling,
 * clip distance, rasterizer discard or polygon offset).
 * Leaves: only the label's pixels. */
adv_result adv_text_draw(adv_text* t, int x, int y, const char* text, const adv_text_style* style);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_TEXT_H */
