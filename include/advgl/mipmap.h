/*
 * advgl/mipmap.h -- mipmap chains made with better filters than the box (course 5.2).
 *
 * Layer: advgl_image (core, libm; no GL).
 *
 * The technique (course section 5.2, "Mipmap Generation"):
 *   1. The box filter (the 2x2 average GLU uses) may be applied level after level: each
 *      level is made from the one before it, without error.
 *   2. Any other filter -- the linear one (weights 1/8, 3/8, 3/8, 1/8) or a cubic
 *      (Mitchell-Netravali, eight weights, with negative lobes that keep it sharp) -- must
 *      make every level from level 0, the filter widened two-fold per level.
 *   3. A filter wider than two texels reads outside the image; what it finds there depends
 *      on the wrap mode the texture will be used with: repeat wraps around to the opposite
 *      edge, clamp uses the edge texel.
 * Sources: the course notes, pages 41-42; D. Mitchell, A. Netravali, "Reconstruction
 * filters in computer graphics", SIGGRAPH 1988.
 *
 * Level sizes (GL's rule): level k is w_k x h_k with w_k = max(1, floor(w_0 / 2^k)) and
 * h_k = max(1, floor(h_0 / 2^k)); the chain has floor(log2(max(w_0, h_0))) + 1 levels and
 * ends at 1x1. Sizes need not be powers of two.
 *
 * What level k's texel (i, j), channel c, is. Texel m of an axis covers [m, m + 1) in that
 * level's texel units; values are on image.h's normalised scale, made linear first when
 * desc.srgb is set (see below).
 *
 *   LINEAR and CUBIC, from level 0, separably. On the x axis the scale is s = w_0 / w_k and
 *   the footprint centre of texel i in level-0 coordinates is x_i = (i + 0.5) * s; level-0
 *   texel m (any integer) gets the weight
 *       u_i(m) = K((m + 0.5 - x_i) / s) / sum over all m' of K((m' + 0.5 - x_i) / s),
 *   the base kernel K widened by the factor s. The y axis likewise with t = h_0 / h_k and
 *   v_j(n). Then
 *       L_k(i, j, c) = sum over m, n of u_i(m) * v_j(n) * L_0(e(m, w_0), e(n, h_0), c),
 *   where e maps an index outside the image back into it: REPEAT e(m, w) = m mod w (into
 *   0..w-1, so negative m wrap too, as many times as the kernel is wide); CLAMP
 *   e(m, w) = min(max(m, 0), w - 1).
 *     LINEAR: K(u) = max(0, 1 - |u|), radius 1. At s = 2 this is the course's
 *             [1/8, 3/8, 3/8, 1/8]; at s = 2^k, 4 * 2^k taps.
 *     CUBIC:  Mitchell-Netravali with parameters B and C, radius 2:
 *             |u| < 1:      ((12 - 9B - 6C)|u|^3 + (-18 + 12B + 6C)|u|^2 + (6 - 2B)) / 6
 *             1 <= |u| < 2: ((-B - 6C)|u|^3 + (6B + 30C)|u|^2 + (-12B - 48C)|u|
 *                            + (8B + 24C)) / 6
 *             otherwise 0. At s = 2 the course's eight weights; at s = 2^k, 8 * 2^k taps.
 *             It rings: values may leave [0, 1] (U8 results are clamped).
 *   For non-power-of-two sizes s is not an integer (37 -> 18: s = 2.0556) and the formula
 *   stays the same; when an axis reaches 1 while the other does not, s is that axis' whole
 *   level-0 size (and with w_0 = 1 the axis is a copy).
 *
 *   BOX, "repeated": level k from level k - 1, each axis independently and the 2D weight the
 *   product. For a parent axis of n texels and a child of m = max(1, floor(n / 2)):
 *       n = 1:            child 0 = parent 0;
 *       n even:           child i = (parent 2i + parent 2i+1) / 2;
 *       n = 2m + 1 odd:   child i = ((m - i) * parent 2i + m * parent 2i+1
 *                                    + (i + 1) * parent 2i+2) / n,
 *   which is the exact area average of the parent over the child's footprint
 *   [i * n / m, (i + 1) * n / m) (the GL-style 3-tap filter for odd sizes). The footprint
 *   never leaves the parent, so the wrap mode has no effect. For power-of-two sizes level
 *   k is the plain average of each 2^k x 2^k block of level 0; for other sizes it is the
 *   box of the parent's footprint applied level after level, which differs slightly from the
 *   area average over level 0. The levels are carried in double from one to the next, so each
 *   stored level is this exact value rounded once (to float or to 8 bits).
 *
 * Channels are filtered independently (colour is not weighted by alpha; premultiply first if
 * that is wanted).
 *
 * sRGB (desc.srgb): colour channels are sRGB-encoded. They are decoded with the exact sRGB
 * curve (v <= 0.04045: v / 12.92, else ((v + 0.055) / 1.055)^2.4; U8 through a 256-entry
 * table), filtered as above, and encoded with the exact inverse (U8: the code whose value is
 * nearest, found among exact thresholds). Alpha (channel 1 of grey+alpha, 3 of RGBA) stays
 * linear. F32 images follow the same curves (the linear segment also covers negative values).
 *
 * Precision: LINEAR and CUBIC compute their weights in double and store them as float; the
 * sums are float, in blocks of at most 32 terms that are added in double, so a wide kernel
 * (16,384 taps on a 4096-wide 1x1 level) stays within 1e-6 of the double-precision result for
 * values in [0, 1]. BOX works in double throughout. U8 levels are that result rounded to the
 * nearest step (clamped to 0..255): within 0.5/255 (plus float error) of the exact value.
 *
 * Cost: LINEAR and CUBIC make each level from level 0 (a vertical pass over level-0 rows
 * into one row, then a horizontal pass over that row), about 2 * radius multiply-adds per
 * level-0 sample and level; BOX makes all levels in one pass over level 0, row by row, each
 * level from the last three rows of its parent. Weight tables are built once per level and
 * axis. Scratch: a few rows, the weight tables and, for srgb, a linear float copy of level 0
 * (4 bytes per sample). Single-threaded. An axis whose weights would pass 2^32 taps (a strip
 * of more than about 2^29 texels) is ADV_ERR_LIMIT.
 */
#ifndef ADVGL_MIPMAP_H
#define ADVGL_MIPMAP_H

#include <advgl/image.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum adv_mip_filter {
    ADV_MIP_FILTER_BOX = 0, /* default: the 2x2 average, level after level */
    ADV_MIP_FILTER_LINEAR,  /* tent, radius 1: [1/8, 3/8, 3/8, 1/8] at the first level */
    ADV_MIP_FILTER_CUBIC    /* Mitchell-Netravali (B, C), radius 2 */
} adv_mip_filter;

typedef enum adv_mip_wrap {
    ADV_MIP_WRAP_REPEAT = 0, /* default (GL_REPEAT): outside indices wrap to the other edge */
    ADV_MIP_WRAP_CLAMP       /* GL_CLAMP_TO_EDGE: outside indices read the edge texel */
} adv_mip_wrap;

typedef struct adv_mip_desc {
    adv_mip_filter filter; /* default BOX */
    adv_mip_wrap wrap;     /* default REPEAT */
    bool srgb;             /* default false: values are linear */
    /* CUBIC's B and C, each in [0, 1]. Both 0 (a zeroed desc) means B = C = 1/3, Mitchell
     * and Netravali's recommendation, so the pair (0, 0) itself cannot be chosen. Examples:
     * (0, 0.5) Catmull-Rom, (1, 0) the cubic B-spline. Ignored by the other filters. */
    float cubic_b, cubic_c;
    const adv_allocator* allocator; /* levels and scratch; NULL: malloc */
} adv_mip_desc;

/* Enough for any 32-bit size: floor(log2(2^32 - 1)) + 1. */
#define ADV_MIP_MAX_LEVELS 32

/* A mipmap chain in caller storage: levels[0] is a copy of the input, levels[k] level k, all
 * of the input's channel count and pixel type. adv_mip_chain_deinit frees it (safe on a
 * zeroed chain). */
typedef struct adv_mip_chain {
    uint32_t level_count;
    adv_image levels[ADV_MIP_MAX_LEVELS];
} adv_mip_chain;

/* floor(log2(max(width, height))) + 1: the levels down to 1x1. width, height >= 1. */
uint32_t adv_mip_level_count(uint32_t width, uint32_t height);

/* Size of level `level` of a width x height level 0 (GL's rule above). */
void adv_mip_level_size(uint32_t width, uint32_t height, uint32_t level, uint32_t* level_width,
                        uint32_t* level_height);

/* Make every level of level0's chain into *chain (initialised here). desc may be NULL (box,
 * repeat, linear values). Errors (logged): ADV_ERR_INVALID_ARGUMENT for a filter or wrap out
 * of range, or a CUBIC cubic_b / cubic_c that is not a number in [0, 1];
 * ADV_ERR_OUT_OF_MEMORY; ADV_ERR_LIMIT (see Cost). On failure *chain is zeroed. level0 must
 * be a valid image (ADV_ASSERT). */
adv_result adv_mip_generate(adv_mip_chain* chain, const adv_image* level0,
                            const adv_mip_desc* desc);

/* Make level `level` alone into *dst (initialised here): the same pixels as
 * adv_mip_generate's levels[level]. BOX computes the levels before it in scratch. A level
 * beyond the chain is ADV_ERR_INVALID_ARGUMENT; other errors as adv_mip_generate. On failure
 * *dst is zeroed. */
adv_result adv_mip_level(adv_image* dst, const adv_image* level0, uint32_t level,
                         const adv_mip_desc* desc);

void adv_mip_chain_deinit(adv_mip_chain* chain);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_MIPMAP_H */
