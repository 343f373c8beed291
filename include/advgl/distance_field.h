/*
 * advgl/distance_field.h -- exact Euclidean distance transforms and signed distance fields
 * for cut-out alpha (course section 5.6, "Transparency Mapping and Trimming with Alpha"; beyond
 * the course: C. Green, "Improved Alpha-Tested Magnification for Vector Textures and Special
 * Effects", SIGGRAPH 2007 course notes).
 *
 * Layer: advgl_image (core, libm; no GL).
 *
 * A bitmap cut-out magnified shows its texels: bilinear filtering of a 0/1 alpha and a test at
 * 1/2 gives blocky, wobbly edges. Green stores instead, per texel of a small texture, the
 * signed distance to the shape's edge, measured on a large bitmap of it. The distance is
 * nearly linear between texels, so bilinear filtering reconstructs it well and the 1/2
 * iso-line lies close to the true edge at any magnification:
 *   1. adv_distance_transform: for every pixel centre of a w x h mask, the squared distance to
 *      the nearest set pixel centre, exactly (Felzenszwalb and Huttenlocher, "Distance
 *      Transforms of Sampled Functions", Theory of Computing 8, 2012: the lower envelope of
 *      parabolas, one pass down every column, then one along every row; O(w h)), and
 *      optionally which pixel that is (used to dilate colour into transparent texels,
 *      advgl/alpha_trim.h);
 *   2. adv_distance_field_build: the shape (a channel of an image at or above a threshold),
 *      the transform of the inside and of the outside, the signed distance of each pixel
 *      centre to the edge (the edge between an inside and an outside pixel lies half-way:
 *      sd = sqrt(d_in) - 1/2 outside, -(sqrt(d_out) - 1/2) inside, in source pixels), box-
 *      averaged over downsample x downsample blocks (the average of a linear function is its
 *      value at the block's centre, which is the output texel's centre) and encoded as
 *      alpha = 1/2 - sd / (2 spread), sd in output texels: 1/2 on the edge, 1 inside and 0
 *      outside beyond spread texels (clamped in U8 output).
 * Drawn with the alpha test at 1/2 (advgl/antialias_gl.h's cut-out, or advgl/alpha_trim_gl.h)
 * the edge is the reconstructed zero crossing; with desc.sharpen the 1/2 crossing becomes an
 * antialiased ramp one screen pixel wide (fwidth).
 *
 * Sources: Felzenszwalb and Huttenlocher 2012; Green 2007.
 */
#ifndef ADVGL_DISTANCE_FIELD_H
#define ADVGL_DISTANCE_FIELD_H

#include <advgl/image.h>

#ifdef __cplusplus
extern "C" {
#endif

/* dst[y w + x] = the squared Euclidean distance from pixel (x, y)'s centre to the nearest
 * pixel whose mask byte is non-zero (0 on such a pixel; INFINITY everywhere when no byte is
 * set), in pixels squared; exact (an integer, exactly representable below 2^24). nearest may
 * be NULL; else nearest[y w + x] = the index y' w + x' of such a nearest pixel (ties: one of
 * them), UINT32_MAX when none is set. Scratch through allocator (NULL: malloc), freed before
 * return. ADV_ERR_INVALID_ARGUMENT (logged) for a zero size or width * height of 2^31 or more;
 * ADV_ERR_OUT_OF_MEMORY. */
adv_result adv_distance_transform(float* dst, uint32_t* nearest, const uint8_t* mask,
                                  uint32_t width, uint32_t height,
                                  const adv_allocator* allocator);

typedef struct adv_distance_field_desc {
    uint32_t channel;    /* the shape's channel: 0 (default) the last one (alpha of grey +
                            alpha or RGBA, grey of a grey image); k >= 1 channel k - 1 */
    float threshold;     /* inside where the channel's value (0..1) >= threshold; default (0)
                            1/2 */
    uint32_t downsample; /* source pixels per output texel along x and y; default (0) 1; the
                            output is ceil(w / downsample) x ceil(h / downsample) (partial
                            blocks at the right and bottom average what they hold) */
    float spread;        /* output texels from the edge to alpha 0 (outside) or 1 (inside);
                            default (0) 4 */
    adv_pixel_type type; /* of the output: U8 (default; alpha clamped to 0..1) or F32 (the
                            same encoding, unclamped) */
    const adv_allocator* allocator; /* dst and scratch; NULL: malloc */
} adv_distance_field_desc;

/* dst (initialised here, one channel) = src's shape as a signed distance field (see above).
 * desc may be NULL. An empty shape gives 0 everywhere, a full one 1 (U8; F32 gives values far
 * below 0 or above 1: the distance to an edge that is not there). ADV_ERR_INVALID_ARGUMENT
 * (logged, naming the field) for a channel beyond src's, a negative spread or threshold
 * outside 0..1; what adv_image_init and adv_distance_transform return. *dst is zeroed on
 * failure. */
adv_result adv_distance_field_build(adv_image* dst, const adv_image* src,
                                    const adv_distance_field_desc* desc);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_DISTANCE_FIELD_H */
