/*
 * advgl/font_gl.h -- texture-mapped text (course 5.8), the GL half: a glyph atlas
 * (advgl/glyph_atlas.h; advgl/font.h makes one from a font file) uploaded once, and strings
 * drawn from it as one textured quad per glyph, through any 4 x 4 transform (rotated, scaled,
 * in perspective in a 3D scene), in the atlas's mode: coverage (exact at 1:1, blurred when
 * magnified), SDF (an edge one screen pixel wide at any magnification) or bitmap (nearest).
 *
 * Layer: advgl_gl. Requires a current GL context.
 */
#ifndef ADVGL_FONT_GL_H
#define ADVGL_FONT_GL_H

#include <advgl/glyph_atlas.h>
#include <advgl/texture.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct adv_font_gl {
    adv_program program;
    adv_texture texture; /* the atlas image, GL_R8 swizzled to luminance */
    GLuint vao, vbo;
    const adv_glyph_atlas* atlas; /* the caller's: it must outlive the adv_font_gl */
    GLint u_transform, u_atlas, u_atlas_size, u_spread, u_edge, u_mode, u_color; /* looked up
                                                                                 once */
} adv_font_gl;

/* Upload atlas (linear filtering; nearest for ADV_GLYPH_BITMAP; clamped). ADV_ERR_SHADER as
 * adv_program_init, ADV_ERR_GL. On failure *f is zeroed. Changes, and restores: texture unit
 * 0's 2D binding and the active unit, the pixel-unpack state, the VAO and array buffer
 * bindings. Leaves: nothing. */
adv_result adv_font_gl_init(adv_font_gl* f, const adv_glyph_atlas* atlas);
/* Safe on a zeroed struct; leaves it zeroed. */
void adv_font_gl_deinit(adv_font_gl* f);

typedef struct adv_font_gl_style {
    float color[4];      /* straight alpha; default (all 0) opaque white */
    float background[4]; /* a box behind the text, straight alpha; alpha 0 (default): none */
    float box[4];        /* the box x0, y0, x1, y1 in layout pixels (y up); all 0 (default):
                            the text's extent (width by its lines' ascender to descender) */
    bool depth_test;     /* default false: drawn over everything; true: GL_LEQUAL against the
                            bound depth buffer, which it does not write */
    float sdf_edge;      /* SDF: edge width in screen pixels, default (0) 1 */
} adv_font_gl_style;

/* Draw UTF-8 text (adv_glyph_layout_build's layout: pen at (0, 0) on the first baseline, y up)
 * through transform (column-major, as GL and cglm: layout pixels to clip space) into the
 * current framebuffer, viewport and scissor, premultiplied over what is there (the box first,
 * then the glyphs). style may be NULL for the defaults. ADV_ERR_OUT_OF_MEMORY for the quads.
 * Requires: nothing (the viewport, scissor, colour mask and GL_FRAMEBUFFER_SRGB apply as the
 * caller set them).
 * Changes, and restores: the program, VAO, array buffer, texture unit 0's binding and sampler
 * and the active unit, the depth test (off, or GL_LEQUAL without writes), the stencil test
 * (off), blending (premultiplied over), the logic op (off), the rasterisation (polygons
 * filled, no culling, clip distance, rasterizer discard or polygon offset).
 * Leaves: only the text's pixels. */
adv_result adv_font_gl_draw(adv_font_gl* f, const float transform[16], const char* text,
                            const adv_font_gl_style* style);

/* Where a label goes: pixel-aligned, integer scale, like a panel's caption. */
typedef struct adv_font_gl_label {
    int x, y;     /* the box's top-left corner, pixels right of and below the top-left corner of
                     the current viewport */
    int scale;    /* integer magnification of the atlas's pixels, default (0) 1 */
    int padding;  /* layout pixels between the box's edge and the text, default 0 */
    int box_width, box_height; /* the box in screen pixels; 0: the text's extent (its pen
                                  width by its lines) plus padding, times scale */
} adv_font_gl_label;

/* Draw text as a label at whole pixels (the first baseline padding + ascender layout pixels
 * below the box's top): a coverage atlas at scale 1 puts its texels on the screen as they are,
 * a bitmap atlas at any scale its pixels magnified. Not clipped by the viewport: only the
 * scissor (a panel's) clips it. style's box is ignored (label describes it); style may be NULL.
 * ADV_ERR_OUT_OF_MEMORY for the quads.
 * Requires: nothing (as adv_font_gl_draw).
 * Changes, and restores: the viewport and all adv_font_gl_draw changes.
 * Leaves: only the label's pixels. */
adv_result adv_font_gl_draw_label(adv_font_gl* f, const adv_font_gl_label* label,
                                  const char* text, const adv_font_gl_style* style);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_FONT_GL_H */
