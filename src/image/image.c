/* advgl_image: images in memory (allocation, access, conversion, row flipping).
 * Comparison lives in image_compare.c. */
#include <advgl/image.h>

#include <math.h>
#include <string.h>

/* Largest byte size adv_image_init accepts (see ADV_IMAGE_MAX_PIXELS in image.h). */
#define MAX_BYTES ((uint64_t)1 << 34)

static const char* type_name(adv_pixel_type type)
{
    return type == ADV_PIXEL_F32 ? "F32" : type == ADV_PIXEL_U8 ? "U8" : "invalid type";
}

size_t adv_pixel_type_size(adv_pixel_type type)
{
    ADV_ASSERT(type == ADV_PIXEL_U8 || type == ADV_PIXEL_F32);
    return type == ADV_PIXEL_F32 ? 4 : 1;
}

adv_result adv_image_init(adv_image* img, uint32_t width, uint32_t height, uint32_t channels,
                          adv_pixel_type type, const adv_allocator* allocator)
{
    ADV_ASSERT(img);
    memset(img, 0, sizeof *img);
    if (width == 0 || height == 0 || channels < 1 || channels > 4 ||
        (type != ADV_PIXEL_U8 && type != ADV_PIXEL_F32)) {
        adv_logf(ADV_LOG_ERROR, "image: invalid shape %u x %u, %u channels, %s", width, height,
                 channels, type_name(type));
        return ADV_ERR_INVALID_ARGUMENT;
    }
    /* 64-bit arithmetic cannot overflow here: each factor is below 2^32 and the pixel
     * count is checked before it is multiplied further. */
    uint64_t pixels = (uint64_t)width * height;
    uint64_t row_bytes = (uint64_t)width * channels * adv_pixel_type_size(type);
    if (pixels > ADV_IMAGE_MAX_PIXELS || row_bytes * height > MAX_BYTES) {
        adv_logf(ADV_LOG_ERROR,
                 "image: %u x %u x %u %s exceeds the limit of %llu pixels and %llu bytes", width,
                 height, channels, type_name(type), (unsigned long long)ADV_IMAGE_MAX_PIXELS,
                 (unsigned long long)MAX_BYTES);
        return ADV_ERR_LIMIT;
    }
    size_t stride = (size_t)row_bytes;
    if ((uint64_t)stride != row_bytes || (size_t)height > SIZE_MAX / stride) {
        adv_logf(ADV_LOG_ERROR, "image: %u x %u x %u %s does not fit in memory", width, height,
                 channels, type_name(type));
        return ADV_ERR_LIMIT;
    }
    void* pixels_mem = adv_calloc(allocator, height, stride);
    if (!pixels_mem) {
        adv_logf(ADV_LOG_ERROR, "image: out of memory allocating %u x %u x %u %s (%llu bytes)",
                 width, height, channels, type_name(type),
                 (unsigned long long)(row_bytes * height));
        return ADV_ERR_OUT_OF_MEMORY;
    }
    *img = (adv_image){ .width = width,
                        .height = height,
                        .channels = channels,
                        .type = type,
                        .stride = stride,
                        .pixels = pixels_mem,
                        .allocator = allocator };
    return ADV_OK;
}

void adv_image_deinit(adv_image* img)
{
    ADV_ASSERT(img);
    adv_free(img->allocator, img->pixels);
    memset(img, 0, sizeof *img);
}

/* ---- pixel access ------------------------------------------------------------------------ */

static uint8_t to_u8(float v)
{
    /* Written so that NaN fails both tests and becomes 0. */
    if (!(v > 0.0f))
        return 0;
    if (!(v < 1.0f))
        return 255;
    return (uint8_t)(v * 255.0f + 0.5f);
}

float adv_image_get(const adv_image* img, uint32_t x, uint32_t y, uint32_t c)
{
    ADV_ASSERT(img && img->pixels);
    ADV_ASSERT(x < img->width && y < img->height && c < img->channels);
    size_t i = (size_t)x * img->channels + c;
    if (img->type == ADV_PIXEL_F32)
        return adv_image_row_f32(img, y)[i];
    return adv_image_row_u8(img, y)[i] / 255.0f;
}

void adv_image_set(adv_image* img, uint32_t x, uint32_t y, uint32_t c, float value)
{
    ADV_ASSERT(img && img->pixels);
    ADV_ASSERT(x < img->width && y < img->height && c < img->channels);
    size_t i = (size_t)x * img->channels + c;
    if (img->type == ADV_PIXEL_F32)
        adv_image_row_f32(img, y)[i] = value;
    else
        adv_image_row_u8(img, y)[i] = to_u8(value);
}

/* ---- conversion -------------------------------------------------------------------------- */

/* Pixel x of a row as normalised RGBA (grey replicated, missing alpha 1). */
static void load_rgba(const adv_image* img, const void* row, uint32_t x, float rgba[4])
{
    float v[4] = { 0, 0, 0, 1 };
    size_t i = (size_t)x * img->channels;
    for (uint32_t c = 0; c < img->channels; c++)
        v[c] = img->type == ADV_PIXEL_F32 ? ((const float*)row)[i + c]
                                          : ((const uint8_t*)row)[i + c] / 255.0f;
    if (img->channels <= 2) {
        rgba[0] = rgba[1] = rgba[2] = v[0];
        rgba[3] = img->channels == 2 ? v[1] : 1.0f;
    } else {
        memcpy(rgba, v, sizeof v);
    }
}

/* Rec. 709 luma of linear RGB. */
static float luma(const float rgba[4])
{
    return 0.2126f * rgba[0] + 0.7152f * rgba[1] + 0.0722f * rgba[2];
}

static void store(adv_image* img, void* row, uint32_t x, const float* v)
{
    size_t i = (size_t)x * img->channels;
    for (uint32_t c = 0; c < img->channels; c++) {
        if (img->type == ADV_PIXEL_F32)
            ((float*)row)[i + c] = v[c];
        else
            ((uint8_t*)row)[i + c] = to_u8(v[c]);
    }
}

/* One pixel through the channel rules of image.h. */
static void convert_pixel(adv_image* dst, void* dst_row, const adv_image* src, const void* src_row,
                          uint32_t x)
{
    float rgba[4];
    load_rgba(src, src_row, x, rgba);
    float out[4];
    switch (dst->channels) {
    case 1:
    case 2:
        /* Grey sources keep their value exactly; only colour is reduced to luma. */
        out[0] = src->channels <= 2 ? rgba[0] : luma(rgba);
        out[1] = rgba[3];
        break;
    default: memcpy(out, rgba, sizeof rgba); break;
    }
    store(dst, dst_row, x, out);
}

adv_result adv_image_convert(adv_image* dst, const adv_image* src, uint32_t channels,
                             adv_pixel_type type)
{
    ADV_ASSERT(dst && src && src->pixels && dst != src);
    adv_result r = adv_image_init(dst, src->width, src->height, channels, type, src->allocator);
    if (r != ADV_OK)
        return r;
    for (uint32_t y = 0; y < src->height; y++) {
        const void* src_row = adv_image_row_u8(src, y);
        void* dst_row = adv_image_row_u8(dst, y);
        if (channels == src->channels && type == src->type) {
            memcpy(dst_row, src_row, dst->stride);
            continue;
        }
        for (uint32_t x = 0; x < src->width; x++)
            convert_pixel(dst, dst_row, src, src_row, x);
    }
    return ADV_OK;
}

/* ---- whole-image operations -------------------------------------------------------------- */

void adv_image_flip_rows(adv_image* img)
{
    ADV_ASSERT(img && (img->pixels || img->height == 0));
    /* Swap through a small stack buffer so that flipping allocates nothing. */
    uint8_t tmp[256];
    size_t row_bytes = img->stride;
    for (uint32_t y = 0; y < img->height / 2; y++) {
        uint8_t* a = adv_image_row_u8(img, y);
        uint8_t* b = adv_image_row_u8(img, img->height - 1 - y);
        for (size_t off = 0; off < row_bytes; off += sizeof tmp) {
            size_t n = row_bytes - off < sizeof tmp ? row_bytes - off : sizeof tmp;
            memcpy(tmp, a + off, n);
            memcpy(a + off, b + off, n);
            memcpy(b + off, tmp, n);
        }
    }
}

bool adv_image_is_uniform(const adv_image* img)
{
    ADV_ASSERT(img && img->pixels);
    /* Exact means bit-exact: bytes are compared, so a NaN image can be uniform too. */
    size_t pixel_bytes = (size_t)img->channels * adv_pixel_type_size(img->type);
    const uint8_t* first = img->pixels;
    for (uint32_t y = 0; y < img->height; y++) {
        const uint8_t* row = adv_image_row_u8(img, y);
        for (uint32_t x = 0; x < img->width; x++)
            if (memcmp(row + (size_t)x * pixel_bytes, first, pixel_bytes) != 0)
                return false;
    }
    return true;
}
