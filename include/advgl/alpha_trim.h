/*
 * advgl/alpha_trim.h -- the CPU half of transparency mapping and trimming with alpha (course
 * section 5.6): cut-out textures, and the fix for their fringes. The GL half, drawing cut-outs
 * by alpha test, blending, distance-field alpha and alpha to coverage, is
 * advgl/alpha_trim_gl.h; the distance field itself advgl/distance_field.h.
 *
 * Layer: advgl_image (core, libm; no GL).
 *
 * The fringe problem: a cut-out painted with straight (unassociated) alpha has texels of alpha
 * 0 whose colour means nothing -- often black, the paint program's background. Bilinear
 * filtering (and mipmapping) averages colour and alpha separately, so along the edge the
 * colour is pulled towards that meaningless colour while alpha falls: blended, the edge shows
 * a dark halo (and an alpha test at 1/2 keeps a half-dark rim). Two fixes:
 *   - adv_alpha_premultiply: store colour times alpha (associated alpha, Porter and Duff
 *     1984) and blend with ONE, ONE_MINUS_SRC_ALPHA. Filtering premultiplied texels weights
 *     each colour by its coverage, so a transparent texel contributes nothing at all: this is
 *     the correct fix, for blending and mipmaps alike.
 *   - adv_alpha_dilate: keep straight alpha but give every transparent texel the colour of
 *     the nearest opaque one (the exact distance transform's nearest pixel,
 *     advgl/distance_field.h), so whatever the filter mixes in is the edge's own colour;
 *     works with the alpha test and straight blending, and for a distance-field texture whose
 *     alpha is not a coverage at all.
 * adv_cutout_tree paints the cut-out used by the demos: a trunk with branches and a crown of
 * leaf clusters with gaps the background shows through, transparent texels black (so the
 * fringe shows until it is fixed); adv_cutout_fence the other classic cut-out, a picket fence
 * that tiles along its length.
 *
 * Sources: the course, section 5.6; T. Porter and T. Duff, "Compositing Digital Images",
 * SIGGRAPH 1984; J. Blinn, "Compositing, Part 1: Theory", IEEE CG&A 1994.
 */
#ifndef ADVGL_ALPHA_TRIM_H
#define ADVGL_ALPHA_TRIM_H

#include <advgl/image.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Colour channels multiplied by alpha in place, for an image with alpha (2 or 4 channels;
 * ADV_ERR_INVALID_ARGUMENT, logged, otherwise). U8 rounds to nearest. */
adv_result adv_alpha_premultiply(adv_image* img);

typedef struct adv_alpha_dilate_desc {
    float threshold;                /* texels whose alpha (0..1) is at or below it take the
                                       colour of the nearest texel above it; default (0) 0:
                                       the fully transparent ones */
    const adv_allocator* allocator; /* scratch; NULL: malloc */
} adv_alpha_dilate_desc;

/* Colour dilated into transparent texels in place (alpha unchanged), for an image with alpha
 * (2 or 4 channels). An image with no texel above the threshold is left as it is. desc may be
 * NULL. ADV_ERR_INVALID_ARGUMENT (logged) without alpha; ADV_ERR_OUT_OF_MEMORY. */
adv_result adv_alpha_dilate(adv_image* img, const adv_alpha_dilate_desc* desc);

typedef struct adv_cutout_tree_desc {
    uint32_t seed;                  /* another tree for another seed; 0 is a seed like any */
    const adv_allocator* allocator; /* dst; NULL: malloc */
} adv_cutout_tree_desc;

/* dst (initialised here) = a size x size RGBA U8 tree with straight alpha, upright (its foot
 * at the bottom middle, row size - 1): a tapering trunk with branches, a crown of leaf
 * clusters lit from the upper left with holes between and within them; alpha 1 on the tree,
 * 0 (and colour black) elsewhere. size 16 or more (ADV_ERR_INVALID_ARGUMENT, logged);
 * desc may be NULL. What adv_image_init returns. */
adv_result adv_cutout_tree(adv_image* dst, uint32_t size, const adv_cutout_tree_desc* desc);

typedef struct adv_cutout_fence_desc {
    uint32_t pickets;               /* boards across the image, default (0) 5, at most width / 4 */
    uint32_t seed;                  /* the boards' grain and shade; 0 is a seed like any */
    const adv_allocator* allocator; /* dst; NULL: malloc */
} adv_cutout_fence_desc;

/* dst (initialised here) = a width x height RGBA U8 picket fence with straight alpha, upright
 * (row 0 at the top), made to tile along its width: `pickets` boards, board i centred at
 * u = (i + 1/2) / pickets and 0.64 / pickets wide, from the foot (v = 0) to v = 0.86 at their
 * sides and a point at v = 0.98 on their centre line; two rails behind them across the whole
 * width, v in [0.18, 0.28] and [0.62, 0.72]. Alpha 1 on wood, 0 (colour black) in the gaps:
 * between the boards away from the rails, above the boards, at both side edges between the
 * rails (so panels side by side show a gap, not a double board). width and height 16 or more
 * and pickets <= width / 4 (ADV_ERR_INVALID_ARGUMENT, logged); desc may be NULL. What
 * adv_image_init returns. */
adv_result adv_cutout_fence(adv_image* dst, uint32_t width, uint32_t height,
                            const adv_cutout_fence_desc* desc);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_ALPHA_TRIM_H */
