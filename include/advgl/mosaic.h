/*
 * advgl/mosaic.h -- texture mosaicing (course section 5.9): many small images packed into one
 * texture, each drawn through its own texture matrix, with gutters so that filtering and
 * mipmapping do not mix neighbours. This part is the rectangle packer the mosaic (and the
 * glyph atlas of 5.8 text) is built on.
 *
 * Layer: advgl_image (core, libm; no GL).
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
 *      (the first of equals).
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

#include <advgl/core.h>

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

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_MOSAIC_H */
