/*
 * advgl/glyph_atlas.h -- texture-mapped text (course 5.8), the GL-free half: a glyph atlas (one
 * grey texture holding every glyph of one font at one size, with each glyph's metrics and the
 * font's kerning pairs), UTF-8 decoding, and line layout into textured quads.
 *
 * The course's recipe: render each glyph once into a texture, then draw a string as one quad per
 * character, each quad's texture coordinates picking its glyph, advanced by the glyph's width.
 * Here the glyphs come from a real font through FreeType (advgl/font.h, layer advgl_io, fills an
 * atlas) or from plot.h's 5 x 7 bitmap font (adv_glyph_atlas_init_bitmap), and the quads are
 * drawn by advgl/font_gl.h with any 4 x 4 transform.
 *
 * Two kinds of atlas texel:
 *   ADV_GLYPH_COVERAGE  the anti-aliased coverage of the pixel (FreeType's own rendering):
 *                       exact at 1:1, blurry when magnified (the texel ramp is magnified too).
 *   ADV_GLYPH_SDF       a signed distance to the outline (FreeType's FT_RENDER_MODE_SDF): 128
 *                       on the edge, larger inside; one unit is sdf_spread / 128 texels. A
 *                       shader thresholds it, so edges stay one screen pixel wide at any
 *                       magnification (Green 2007, "Improved alpha-tested magnification").
 *
 * Units: positions and advances are 26.6 fixed point pixels (1/64 px), FreeType's own units,
 * so a string's width equals the font's advances plus kerning exactly. Layout coordinates: x to
 * the right, y up, the pen starting at (0, 0) on the first line's baseline; each '\n' moves the
 * pen down by line_height.
 *
 * Layer: advgl_image (core, libm; no GL).
 */
#ifndef ADVGL_GLYPH_ATLAS_H
#define ADVGL_GLYPH_ATLAS_H

#include <advgl/image.h>

#ifdef __cplusplus
extern "C" {
#endif

/* U+FFFD, what adv_utf8_decode returns for an invalid sequence. */
#define ADV_UTF8_REPLACEMENT 0xFFFDu

typedef enum adv_glyph_mode {
    ADV_GLYPH_COVERAGE = 0, /* default: anti-aliased coverage */
    ADV_GLYPH_SDF,          /* signed distance field */
    ADV_GLYPH_BITMAP        /* 0 or 1 coverage of a bitmap font: sample it nearest */
} adv_glyph_mode;

typedef struct adv_glyph {
    uint32_t codepoint;
    uint32_t x, y, w, h; /* its texels in the atlas image (w or h 0: nothing to draw, a space) */
    int32_t left, top;   /* the bitmap's top-left corner: left px right of the pen, top px above
                            the baseline (FreeType's bitmap_left / bitmap_top) */
    int32_t advance;     /* 26.6 px the pen moves after it */
} adv_glyph;

typedef struct adv_glyph_kern {
    uint32_t left, right; /* codepoints of the pair */
    int32_t x;            /* 26.6 px added to the advance between them (negative: closer) */
} adv_glyph_kern;

/* An atlas owns its image and tables; adv_glyph_atlas_deinit frees them (safe on zeroed). */
typedef struct adv_glyph_atlas {
    adv_image image;         /* 1 channel U8, the glyphs' texels, top row first */
    adv_glyph_mode mode;
    float sdf_spread;        /* SDF: texels of distance the 0..255 range spans each way */
    uint32_t pixel_size;     /* the font's nominal size (em) in pixels */
    int32_t ascender;        /* 26.6 px above the baseline */
    int32_t descender;       /* 26.6 px below the baseline (negative, as FreeType's) */
    int32_t line_height;     /* 26.6 px from one baseline to the next */
    adv_glyph* glyphs;       /* sorted by codepoint */
    size_t glyph_count;
    adv_glyph_kern* kerns;   /* sorted by (left, right); only non-zero pairs */
    size_t kern_count;
    size_t fallback;         /* index of the glyph drawn for a codepoint the atlas lacks */
} adv_glyph_atlas;

void adv_glyph_atlas_deinit(adv_glyph_atlas* atlas);

/* plot.h's 5 x 7 font (printable ASCII, '?' for the rest) as an atlas: each glyph its 6 x 9
 * cell, advance 6 px, ascender and line height 9 px, descender 0, mode ADV_GLYPH_BITMAP. Drawn
 * at integer scales with nearest sampling it equals adv_plot_text pixel for pixel.
 * ADV_ERR_OUT_OF_MEMORY; on failure *atlas is zeroed. */
adv_result adv_glyph_atlas_init_bitmap(adv_glyph_atlas* atlas);

/* The glyph of codepoint, or the fallback glyph when the atlas lacks it. */
const adv_glyph* adv_glyph_atlas_find(const adv_glyph_atlas* atlas, uint32_t codepoint);
/* Whether the atlas has codepoint's own glyph. */
bool adv_glyph_atlas_has(const adv_glyph_atlas* atlas, uint32_t codepoint);
/* The kerning between two codepoints, 26.6 px; 0 when the font has none for them. */
int32_t adv_glyph_atlas_kerning(const adv_glyph_atlas* atlas, uint32_t left, uint32_t right);

/* Decode the code point at text[*pos] (pos < length) and advance *pos past it. Never reads
 * text[length] or beyond. An invalid sequence (a stray continuation byte, a truncated or
 * overlong sequence, a surrogate, a value over U+10FFFF, bytes F5..FF) gives
 * ADV_UTF8_REPLACEMENT and advances past its longest valid prefix, at least one byte (the
 * Unicode "maximal subpart" practice), so decoding always makes progress. */
uint32_t adv_utf8_decode(const char* text, size_t length, size_t* pos);

/* One textured quad of a laid-out string: its corners in layout pixels (y up) and its texels
 * in the atlas image (u right, v down from the image's top row). */
typedef struct adv_glyph_quad {
    float x0, y0, x1, y1; /* x0 < x1, y0 (bottom) < y1 (top) */
    float u0, v0, u1, v1; /* texels: u0 < u1, v0 (top row) < v1 */
} adv_glyph_quad;

/* What a layout measured. */
typedef struct adv_text_extent {
    int32_t width;  /* 26.6: the widest line's pen advance (advances plus kerning) */
    size_t lines;   /* lines ('\n' count + 1; 0 for an empty text) */
    int32_t height; /* 26.6: lines * line_height */
    size_t quads;   /* quads the text needs (glyphs with pixels) */
} adv_text_extent;

/* Lay out length bytes of UTF-8 text (length SIZE_MAX: up to its NUL): every glyph with pixels
 * becomes a quad, written to dst while fewer than capacity are written (dst may be NULL with
 * capacity 0 to measure); pen positions add each glyph's advance and the kerning between
 * neighbours on a line ('\r' is ignored, '\n' starts a line, invalid UTF-8 draws the glyph of
 * U+FFFD or the fallback). Returns the number of quads the whole text needs; extent may be
 * NULL. Quads of whole-pixel glyphs land on whole pixels (hinted advances and kerning are
 * whole pixels), so a coverage atlas drawn at 1:1 reproduces its glyphs' texels. */
size_t adv_glyph_layout_build(adv_glyph_quad* dst, size_t capacity, const adv_glyph_atlas* atlas,
                              const char* text, size_t length, adv_text_extent* extent);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_GLYPH_ATLAS_H */
