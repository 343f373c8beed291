/* advgl_image: comparing images on the normalised scale, and the diff picture. */
#include <advgl/image.h>

#include <math.h>
#include <string.h>

/* Sample i of a row on the normalised scale. U8 goes through float (v / 255.0f) exactly as
 * adv_image_get and adv_image_convert do, so a U8 image and its F32 conversion compare
 * equal at tolerance 0; the statistics are then accumulated in double. */
static double sample(const adv_image* img, const void* row, size_t i)
{
    if (img->type == ADV_PIXEL_F32)
        return ((const float*)row)[i];
    return ((const uint8_t*)row)[i] / 255.0f;
}

/* |a - b|, where equal values (infinities included) and two NaNs differ by 0, and a NaN
 * against a number differs by infinity: a NaN where a value was expected must not pass. */
static double sample_diff(double a, double b)
{
    if (a == b || (isnan(a) && isnan(b)))
        return 0.0;
    double d = fabs(a - b);
    return isnan(d) ? INFINITY : d;
}

/* A difference this close to the tolerance is within it. U8 samples become floats
 * (v / 255.0f), which miss the real v / 255 by up to 2^-25, so without the slack one 8-bit
 * step would exceed a tolerance of 1.0 / 255.0. Far below any useful tolerance (a 16-bit
 * step is 2^-16). */
#define TOLERANCE_SLACK (1.0 / (1 << 20))

static bool same_shape(const adv_image* a, const adv_image* b, const char* what)
{
    if (a->width == b->width && a->height == b->height && a->channels == b->channels)
        return true;
    adv_logf(ADV_LOG_ERROR, "%s: images differ in shape: %u x %u x %u vs %u x %u x %u", what,
             a->width, a->height, a->channels, b->width, b->height, b->channels);
    return false;
}

/* Largest channel difference of pixel x. */
static double pixel_diff(const adv_image* a, const void* row_a, const adv_image* b,
                         const void* row_b, uint32_t x)
{
    double worst = 0.0;
    for (uint32_t c = 0; c < a->channels; c++) {
        size_t i = (size_t)x * a->channels + c;
        double d = sample_diff(sample(a, row_a, i), sample(b, row_b, i));
        if (d > worst)
            worst = d;
    }
    return worst;
}

adv_result adv_image_compare(adv_image_comparison* out, const adv_image* a, const adv_image* b,
                             double tolerance)
{
    ADV_ASSERT(a && b && out && a->pixels && b->pixels);
    ADV_ASSERT(tolerance >= 0.0);
    memset(out, 0, sizeof *out);
    if (!same_shape(a, b, "image comparison"))
        return ADV_ERR_INVALID_ARGUMENT;
    double sum_sq = 0.0;
    for (uint32_t y = 0; y < a->height; y++) {
        const void* row_a = adv_image_row_u8(a, y);
        const void* row_b = adv_image_row_u8(b, y);
        for (uint32_t x = 0; x < a->width; x++) {
            double worst = 0.0;
            for (uint32_t c = 0; c < a->channels; c++) {
                size_t i = (size_t)x * a->channels + c;
                double d = sample_diff(sample(a, row_a, i), sample(b, row_b, i));
                sum_sq += d * d;
                if (d > worst)
                    worst = d;
            }
            if (worst > out->max_abs_diff) {
                out->max_abs_diff = worst;
                out->max_x = x;
                out->max_y = y;
            }
            out->over_tolerance += worst > tolerance + TOLERANCE_SLACK;
        }
    }
    double samples = (double)a->width * a->height * a->channels;
    out->mse = sum_sq / samples;
    out->psnr = out->mse == 0.0 ? INFINITY : 10.0 * log10(1.0 / out->mse);
    return ADV_OK;
}

/* Grey level of pixel x of img (luma for colour, alpha ignored), clamped to [0,1]. */
static double grey_of(const adv_image* img, const void* row, uint32_t x)
{
    size_t i = (size_t)x * img->channels;
    double v = img->channels <= 2
                   ? sample(img, row, i)
                   : 0.2126 * sample(img, row, i) + 0.7152 * sample(img, row, i + 1) +
                         0.0722 * sample(img, row, i + 2);
    return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0; /* NaN -> 0 */
}

/* Red for a difference d > 0: from 128 (d = 1/255 or less) to 255 (d >= 1) on a log scale,
 * so one 8-bit step is plainly red and large errors are brighter still. */
static uint8_t red_for(double d)
{
    double t = log2(1.0 + d * 255.0) / 8.0; /* log2(256) = 8 */
    t = t > 0.125 ? (t < 1.0 ? t : 1.0) : 0.125;
    return (uint8_t)(128.0 + 127.0 * (t - 0.125) / 0.875 + 0.5);
}

adv_result adv_image_diff(adv_image* dst, const adv_image* a, const adv_image* b, double tolerance)
{
    ADV_ASSERT(dst && a && b && a->pixels && b->pixels && dst != a && dst != b);
    ADV_ASSERT(tolerance >= 0.0);
    memset(dst, 0, sizeof *dst);
    if (!same_shape(a, b, "image diff"))
        return ADV_ERR_INVALID_ARGUMENT;
    adv_result r = adv_image_init(dst, a->width, a->height, 4, ADV_PIXEL_U8, a->allocator);
    if (r != ADV_OK)
        return r;
    for (uint32_t y = 0; y < a->height; y++) {
        const void* row_a = adv_image_row_u8(a, y);
        const void* row_b = adv_image_row_u8(b, y);
        uint8_t* out = adv_image_row_u8(dst, y);
        for (uint32_t x = 0; x < a->width; x++, out += 4) {
            double d = pixel_diff(a, row_a, b, row_b, x);
            if (d > tolerance + TOLERANCE_SLACK) {
                out[0] = red_for(d);
                out[1] = out[2] = 0;
            } else {
                /* Darkened to at most 96 so that no grey is mistaken for a difference. */
                out[0] = out[1] = out[2] = (uint8_t)(grey_of(a, row_a, x) * 96.0 + 0.5);
            }
            out[3] = 255;
        }
    }
    return ADV_OK;
}
