/*
 * advgl/mosaic.h -- texture mosaicing (course section 5.9): many small images packed into one
 * texture, each drawn through its own texture matrix, with gutters so that filtering and
 * mipmapping do not mix neighbours. The rectangle packer below is what the mosaic (and the
 * glyph atlas of 5.8 text) is built on. The GL half is advgl/mosaic_gl.h.
 *
 * Layer: advgl_image (core, libm; no GL).
 *
 * ---- the mosaic (adv_mosaic_build) ---------------------------------------------------------
 * The technique (course notes, section 5.9 "Texture Mosaicing"): changing textures between
 * small objects costs a bind each time, and small textures waste memory to alignment; put
 * many images in one texture and let each object's texture matrix select its image. Two
 * things then go wrong at the images' edges, and the mosaic prevents both:
 *   - GL_LINEAR reads one texel beyond an image's edge, which is now its neighbour's.
 *   - A mipmap level k texel averages a 2^k x 2^k block of level 0, which straddles two
 *     images unless the images' positions and sizes are multiples of 2^k; and bilinear
 *     lookups at level k read a level-k texel beyond the edge, 2^k texels of level 0.
 * So with L levels kept apart (levels 0 .. L - 1):
 *   1. Each image gets a border of b >= 2^(L-1) texels on every side, holding what its
 *      wrap mode reads there (CLAMP: its edge texels repeated; REPEAT: the opposite edge,
 *      modulo its size; corners from both axes), adv_mosaic_fill_border.
 *   2. The cells (w + 2b) x (h + 2b) are packed (no gutter: the borders are the gutter) with
 *      x and y aligned to 2^(L-1), into the smallest power-of-two atlas (adv_pack_rects_fit),
 *      whose height and then width are then bisected down to the least multiples of
 *      2^(L-1) found to hold them (unless desc->power_of_two): level k < L of such an atlas
 *      is exactly width / 2^k texels wide.
 *   3. Level k of the atlas (k < L) is made image by image: the image's own level k
 *      (adv_mip_generate with desc's filter and the image's wrap mode) at (x >> k, y >> k),
 *      framed by b >> k texels of its border, so level k of the atlas holds, around each
 *      image, exactly what level k of that image alone with its wrap mode holds and reads.
 *      Texels outside every cell are 0.
 *   4. Draw with GL_TEXTURE_MAX_LEVEL = L - 1 (advgl/mosaic_gl.h), so GL never reads a level
 *      that was not made this way.
 * Level k is exact for an image only when 2^k divides its width and height too (so its
 * level k has w / 2^k texels and the texture matrix maps it exactly): adv_mosaic_safe_levels
 * is the number of levels exact for one placement; the mosaic keeps the least over its
 * images (m->chain.level_count, logged at INFO when below desc->levels). Then any draw
 * through the atlas samples what the image alone samples, for texture coordinates in [0, 1]
 * (what gl.mosaic checks; by the same reasoning a lookup at level k may reach (b >> k) - 1/2
 * texels of that level beyond the edge before it leaves the border).
 * One level more, made by filtering the atlas itself (glGenerateMipmap's way), averages the
 * border with what lies beyond it and bleeds (gl.mosaic shows both).
 * Cost: one mipmap chain per image and a copy per level; the atlas's levels 0 .. L - 1
 * (at most 4/3 of level 0). The border costs area: a w x w image takes (w + 2b)^2.
 *
 * ---- the rectangle packer (adv_pack_rects) ------------------------------------------------
 * Rectangles of given sizes are placed without rotation into one bin of desc->width x
 * desc->height texels, so that no two overlap and any two packed rectangles are at least
 * desc->gutter texels apart along x or along y (the gutter is between rectangles: a
 * rectangle may touch the bin's edge). Each packed rectangle's x and y are multiples of
 * desc->align.
 *
 * The algorithm is MaxRects (J. Jylanki, "A Thousand Ways to Pack the Bin", 2010), offline,
 * tried with several orders and placement rules:
 *   1. Every rectangle is grown by the gutter on its right and top (w + gutter, h + gutter),
 *      and the bin likewise (width + gutter, height + gutter); grown rectangles that do not
 *      overlap are then gutter texels apart, and one that fits the grown bin fits the bin.
 *   2. The rectangles are taken in one order: largest first by the longer side (then the
 *      shorter), by area, by height, by width or by perimeter; ties by the input index.
 *   3. The free space is kept as a list of maximal free rectangles (they may overlap). A
 *      rectangle goes at the lower left corner (rounded up to align) of the free rectangle
 *      that scores best by one rule: the smallest shorter leftover side (best short side
 *      fit), the smallest longer leftover side, the smallest leftover area, or the lowest top
 *      edge (bottom left); ties by the other leftover side, then the lower y, the lower x.
 *   4. Every free rectangle the placed one overlaps is replaced by its up to four maximal
 *      parts outside it; free rectangles contained in another are dropped.
 *   5. The passes (5 orders x 4 rules, in that fixed list) stop at the first that packs
 *      every rectangle; if none does, the result is the pass that packed the most area
 *      (the first of equals; a pass stops early once it has missed so much area that it
 *      cannot pack more than the best before it).
 * The result is deterministic: the same on every platform for the same input. A rectangle
 * that fits no free rectangle stays unpacked and the rest go on, so a set too large for the
 * bin packs as much as it can. Zero-area rectangles are packed at (0, 0) and occupy nothing.
 * Cost: a pass is O(n F) to place n rectangles among F free rectangles (F grows about
 * linearly with n) plus the pruning of the free list; a set that fits usually stops after
 * the first pass, one that does not costs all 20. Scratch memory for the free list, the
 * order and two copies of the rectangles, through desc->allocator, freed before return.
 *
 * Occupancy: for a set that does not all fit, the packed area over the bin's area
 * (adv_pack_occupancy); for one that fits, the smallest bin it fits (adv_pack_rects_fit).
 * bench/bench_mosaic.c compares both with stb_rect_pack's skyline packer.
 */
#ifndef ADVGL_MOSAIC_H
#define ADVGL_MOSAIC_H

#include <advgl/mipmap.h>

#ifdef __cplusplus
extern "C" {
#endif

/* One rectangle: w, h set by the caller; x, y (its lower left texel in the bin) and packed
 * set by adv_pack_rects. An unpacked rectangle keeps packed false and x = y = 0. */
typedef struct adv_pack_rect {
    uint32_t w, h;
    uint32_t x, y;
    bool packed;
} adv_pack_rect;

typedef struct adv_pack_desc {
    uint32_t width, height; /* the bin, texels; both >= 1 and <= ADV_PACK_MAX_SIZE */
    uint32_t gutter;        /* texels between rects, default 0; <= ADV_PACK_MAX_SIZE */
    uint32_t align;         /* x and y are multiples of it: a power of two; 0 (default): 1 */
    const adv_allocator* allocator; /* scratch; NULL: malloc/free */
} adv_pack_desc;

#define ADV_PACK_MAX_SIZE (1u << 24)

/* Pack rects[0 .. count) in place into the bin of desc (the rule above). Returns ADV_OK when
 * all were packed; ADV_ERR_LIMIT when some did not fit (those keep packed false; the others
 * are packed and valid; logged at INFO only, since trying a larger bin is a normal use);
 * ADV_ERR_INVALID_ARGUMENT (logged, naming the field) for a bad desc or a rectangle side
 * over ADV_PACK_MAX_SIZE, ADV_ERR_OUT_OF_MEMORY for scratch: then no rect is packed.
 * rects may be NULL when count is 0; desc must not be NULL (ADV_ASSERT). */
adv_result adv_pack_rects(adv_pack_rect* rects, size_t count, const adv_pack_desc* desc);

/* Pack all rects into the smallest bin of power-of-two sides that holds them, trying
 * square-ish bins in order of area (w x h with w = h or w = 2h) from the smallest that could
 * hold their area up to max_width x max_height (0: ADV_PACK_MAX_SIZE). desc->width and
 * height are ignored; gutter, align and allocator apply. On ADV_OK *width, *height hold the
 * bin; otherwise the errors of adv_pack_rects (ADV_ERR_LIMIT: not all fit the largest bin,
 * which is then the packing left in rects). */
adv_result adv_pack_rects_fit(adv_pack_rect* rects, size_t count, const adv_pack_desc* desc,
                              uint32_t max_width, uint32_t max_height, uint32_t* width,
                              uint32_t* height);

/* The packed rectangles' area over the area of a bin_width x bin_height bin (0..1). */
double adv_pack_occupancy(const adv_pack_rect* rects, size_t count, uint32_t bin_width,
                          uint32_t bin_height);

/* ---- the mosaic ------------------------------------------------------------------------- */

typedef struct adv_mosaic_image {
    const adv_image* image; /* >= 1 x 1; every image of one channel count and pixel type */
    adv_mip_wrap wrap;      /* what its border holds: REPEAT (default) or CLAMP */
} adv_mosaic_image;

typedef struct adv_mosaic_desc {
    uint32_t levels;   /* mip levels kept apart, level 0 .. levels - 1; 0 (default): 1, no
                          mipmaps (GL_LINEAR); at most ADV_MOSAIC_MAX_LEVELS */
    uint32_t border;   /* texels around each image; 0 (default): 2^(levels - 1), the least
                          that keeps them apart; fewer keeps fewer levels apart */
    uint32_t max_width, max_height; /* the largest atlas; 0 (default): 4096 each; rounded down
                                       to a power of two (power_of_two) or a multiple of
                                       2^(levels - 1) */
    bool power_of_two;              /* default off: the atlas's sides are the least multiples
                                       of 2^(levels - 1) found to hold the cells; on: the
                                       least powers of two (adv_pack_rects_fit) */
    adv_mip_filter filter;          /* of the images' levels; default BOX */
    bool srgb;                      /* filter in linear light (adv_mip_desc.srgb); default off */
    float cubic_b, cubic_c;         /* CUBIC's B and C as adv_mip_desc's */
    const adv_allocator* allocator; /* the atlas, the rects and scratch; NULL: malloc */
} adv_mosaic_desc;

#define ADV_MOSAIC_MAX_LEVELS 16u

/* Where one image is: its texels in level 0 of the atlas (border excluded). */
typedef struct adv_mosaic_rect {
    uint32_t x, y, width, height;
    adv_mip_wrap wrap;
} adv_mosaic_rect;

/* A built mosaic. adv_mosaic_deinit frees it (safe on a zeroed struct). */
typedef struct adv_mosaic {
    adv_mip_chain chain;     /* levels[k] = atlas level k, k < chain.level_count (the levels
                                kept apart, >= 1); the images' channels and type */
    uint32_t width, height;  /* level 0: multiples of 2^(level_count - 1) (powers of two with
                                desc.power_of_two) */
    uint32_t border;         /* texels around each image in level 0 */
    bool srgb;               /* desc.srgb: the texels are sRGB-encoded */
    size_t count;
    adv_mosaic_rect* rects;  /* count, in the order of the images given */
    const adv_allocator* allocator;
} adv_mosaic;

/* Build the mosaic of images[0 .. count) (count >= 1) into *m (initialised here). Errors
 * (logged, naming images[i] or the desc field): ADV_ERR_INVALID_ARGUMENT for images that
 * differ in channels or type, a wrap or filter out of range, levels over
 * ADV_MOSAIC_MAX_LEVELS; ADV_ERR_LIMIT when the cells do not fit max_width x max_height;
 * ADV_ERR_OUT_OF_MEMORY; those of adv_mip_generate. On failure *m is zeroed. */
adv_result adv_mosaic_build(adv_mosaic* m, const adv_mosaic_image* images, size_t count,
                            const adv_mosaic_desc* desc);
void adv_mosaic_deinit(adv_mosaic* m);

/* How many levels (0, 1, ...) an image placed at (x, y) with w x h texels and a border of
 * border texels keeps apart: the levels k with 2^k <= border and 2^k dividing x, y, w and
 * h. 0 for border 0 (even GL_LINEAR at level 0 reads the neighbour). */
uint32_t adv_mosaic_safe_levels(uint32_t border, uint32_t x, uint32_t y, uint32_t w, uint32_t h);

/* The texture matrix (column-major, as glLoadMatrixf) mapping texture coordinates (u, v) in
 * [0, 1]^2 of image index to its rectangle of the atlas: s = (x + u w) / width, t = (y + v h)
 * / height: a scale and a bias. index < m->count (ADV_ASSERT). */
void adv_mosaic_texture_matrix(float matrix[16], const adv_mosaic* m, size_t index);

/* Fill the frame of `border` texels around the w x h rectangle at (x, y) of img with what
 * wrap reads outside it (step 1). The frame must lie inside img (ADV_ASSERT). */
void adv_mosaic_fill_border(adv_image* img, uint32_t x, uint32_t y, uint32_t w, uint32_t h,
                            uint32_t border, adv_mip_wrap wrap);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_MOSAIC_H */
