/*
 * advgl/font.h -- fonts through FreeType for texture-mapped text (course 5.8): open a TrueType
 * or OpenType file (found through fontconfig, or a path), and build a glyph atlas
 * (advgl/glyph_atlas.h) of it at one pixel size: FreeType's anti-aliased coverage or its signed
 * distance fields (FT_RENDER_MODE_SDF), with the font's advances and kerning (FT_Get_Kerning).
 * advgl/font_gl.h draws the atlas.
 *
 * Steps: 1. adv_font_create (fontconfig turns "DejaVu Sans" into a file; FreeType opens it at
 * pixel_size). 2. adv_font_atlas_init: each glyph rendered once (hinted, as FreeType renders it
 * for the screen), the rectangles packed into the smallest power-of-two image by the mosaic
 * packer (adv_pack_rects_fit, advgl/mosaic.h), the advances and the non-zero kerning pairs of
 * the glyphs copied into the atlas. 3. The font may be destroyed; the atlas is self-contained.
 *
 * Picking a font: desc.path names a file (anything FreeType opens: .ttf, .otf, .pfb, ...);
 * without it desc.family is a fontconfig pattern ("DejaVu Sans", "DejaVu Serif:bold",
 * "monospace"; `fc-list` shows what is installed) and the best match is used (fontconfig
 * always answers something when any font is installed; the file chosen is logged at INFO).
 *
 * Layer: advgl_io (FreeType, fontconfig; no GL).
 */
#ifndef ADVGL_FONT_H
#define ADVGL_FONT_H

#include <advgl/glyph_atlas.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct adv_font adv_font; /* opaque: a FreeType face at one size */

typedef struct adv_font_desc {
    const char* path;    /* a font file; NULL (default): fontconfig's match for family */
    const char* family;  /* fontconfig pattern, default (NULL) "DejaVu Sans" */
    uint32_t pixel_size; /* em size in pixels, default (0) 16; at most 1024 */
    uint32_t face_index; /* face of a collection (.ttc), default 0 */
} adv_font_desc;

/* ADV_ERR_IO: the file cannot be read, or fontconfig finds no font (names the path or
 * pattern); ADV_ERR_FORMAT: FreeType cannot open it as a font, or it has no scalable outlines
 * at the size; ADV_ERR_INVALID_ARGUMENT: pixel_size over 1024; ADV_ERR_OUT_OF_MEMORY. On
 * failure *out is NULL. desc may be NULL for the defaults. */
adv_result adv_font_create(adv_font** out, const adv_font_desc* desc);
void adv_font_destroy(adv_font* font); /* NULL is fine */

/* fontconfig's file for pattern (NULL: "DejaVu Sans") into dst. ADV_ERR_IO when nothing
 * matches, ADV_ERR_LIMIT when the path does not fit capacity. */
adv_result adv_font_find(char* dst, size_t capacity, const char* pattern);

const char* adv_font_path(const adv_font* font);   /* the file opened */
const char* adv_font_family(const adv_font* font); /* the face's family name ("DejaVu Sans") */
uint32_t adv_font_pixel_size(const adv_font* font);

typedef struct adv_font_atlas_desc {
    adv_glyph_mode mode;        /* ADV_GLYPH_COVERAGE (default) or ADV_GLYPH_SDF */
    const uint32_t* codepoints; /* the glyphs to hold; NULL (default): U+0020..U+007E,
                                   U+00A0..U+00FF, the Greek letters, a few symbols and U+FFFD.
                                   Codepoints the font lacks are left out. */
    size_t codepoint_count;
    uint32_t sdf_spread;        /* SDF: texels of distance each way, 2..32, default (0) 8 */
    uint32_t padding;           /* empty texels between glyphs (the packer's gutter), default 1 */
} adv_font_atlas_desc;

/* Build the atlas of font at its size. The fallback glyph is U+FFFD's when the font has it,
 * else '?', else the first. ADV_ERR_FORMAT when FreeType fails on a glyph (names it),
 * ADV_ERR_INVALID_ARGUMENT for a bad mode or spread, ADV_ERR_LIMIT when the glyphs do not fit
 * 8192 x 8192 texels, ADV_ERR_OUT_OF_MEMORY. On failure *atlas is zeroed. desc may be NULL. */
adv_result adv_font_atlas_init(adv_glyph_atlas* atlas, adv_font* font,
                               const adv_font_atlas_desc* desc);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_FONT_H */
