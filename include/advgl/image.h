/*
 * advgl/image.h -- images in memory, and comparing them.
 *
 * Layer: advgl_image (core, libm; no GL).
 *
 * An adv_image is a plain struct in caller storage that owns its pixel memory:
 * adv_image_init allocates it (zeroed), adv_image_deinit frees it and zeroes the struct
 * (safe on a zeroed struct). Rows are stored top row first, as in PNG files; GL readback
 * (advgl/gl.h) flips into this order.
 *
 * Pixel values: U8 channels are 0..255 and mean value/255; F32 channels are linear floats,
 * 1.0 meaning full intensity, unbounded. Every comparison works on that normalised scale,
 * so a tolerance of 1/255 forgives one step of an 8-bit image whatever the types compared.
 * (U8 samples are compared as the floats v / 255.0f that adv_image_convert produces, so a U8
 * image equals its F32 conversion exactly; a difference within 2^-20 of the tolerance counts
 * as within it, absorbing that float rounding.) A NaN against a number differs by infinity;
 * two NaNs are equal.
 */
#ifndef ADVGL_IMAGE_H
#define ADVGL_IMAGE_H

#include <advgl/core.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum adv_pixel_type {
    ADV_PIXEL_U8 = 0, /* default */
    ADV_PIXEL_F32
} adv_pixel_type;

typedef struct adv_image {
    uint32_t width, height;
    uint32_t channels; /* 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA */
    adv_pixel_type type;
    size_t stride;                  /* bytes from one row to the next (width * channels * size) */
    void* pixels;                   /* top row first */
    const adv_allocator* allocator; /* what pixels came from; NULL: malloc */
} adv_image;

/* Largest image adv_image_init accepts: 2^31 pixels and 2^34 bytes. Beyond: ADV_ERR_LIMIT. */
#define ADV_IMAGE_MAX_PIXELS ((uint64_t)1 << 31)

/* Allocate a zeroed width x height image. width and height must be >= 1 and channels 1..4
 * (ADV_ERR_INVALID_ARGUMENT otherwise, logged); ADV_ERR_LIMIT or ADV_ERR_OUT_OF_MEMORY when
 * too large. On failure *img is zeroed. allocator may be NULL. */
adv_result adv_image_init(adv_image* img, uint32_t width, uint32_t height, uint32_t channels,
                          adv_pixel_type type, const adv_allocator* allocator);
void adv_image_deinit(adv_image* img);

size_t adv_pixel_type_size(adv_pixel_type type); /* 1 or 4 */

static inline uint8_t* adv_image_row_u8(const adv_image* img, uint32_t y)
{
    return (uint8_t*)img->pixels + (size_t)y * img->stride;
}
static inline float* adv_image_row_f32(const adv_image* img, uint32_t y)
{
    return (float*)(void*)((uint8_t*)img->pixels + (size_t)y * img->stride);
}

/* Channel c of pixel (x, y) on the normalised scale (U8 value / 255). */
float adv_image_get(const adv_image* img, uint32_t x, uint32_t y, uint32_t c);
/* Set it; for U8 the value is clamped to [0,1] and rounded to the nearest step. */
void adv_image_set(adv_image* img, uint32_t x, uint32_t y, uint32_t c, float value);

/* dst = src converted to type and channels (dst is initialised here; deinit it).
 * Channel mapping: grey -> RGB replicates; RGB -> grey takes Rec. 709 luma; a missing alpha
 * becomes 1; a dropped alpha is discarded. F32 -> U8 clamps and rounds. */
adv_result adv_image_convert(adv_image* dst, const adv_image* src, uint32_t channels,
                             adv_pixel_type type);

/* Reverse the row order in place (GL's bottom-up rows <-> top-down). */
void adv_image_flip_rows(adv_image* img);

/* True when every pixel equals the first one, all channels compared exactly. */
bool adv_image_is_uniform(const adv_image* img);

/* ---- comparison ------------------------------------------------------------------------- */

typedef struct adv_image_comparison {
    double max_abs_diff;   /* largest |a - b| over all pixels and channels */
    uint32_t max_x, max_y; /* where it occurs (the first such pixel in row order) */
    double mse;            /* mean squared difference over all samples */
    double psnr;           /* 10 log10(1 / mse) in dB; INFINITY when identical */
    size_t over_tolerance; /* pixels with any channel differing by more than tolerance */
} adv_image_comparison;

/* Compare two images of the same width, height and channel count (any pixel types).
 * ADV_ERR_INVALID_ARGUMENT (logged, naming both shapes) when they differ. tolerance >= 0. */
adv_result adv_image_compare(adv_image_comparison* out, const adv_image* a, const adv_image* b,
                             double tolerance);

/* A picture of where a and b differ, for a human: an RGBA8 image the size of a, showing a
 * darkened grey copy of a, with pixels over tolerance in red whose brightness grows with the
 * difference (a difference of 1/255 is still clearly visible). dst is initialised here. */
adv_result adv_image_diff(adv_image* dst, const adv_image* a, const adv_image* b, double tolerance);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_IMAGE_H */
