/* advgl_gl: texture subloading with row length and skips (see advgl/texture_subload.h). */
#include <advgl/texture_subload.h>

#include "internal.h"

/* True when [x, x + w) fits in [0, size). */
static bool span_inside(uint32_t x, uint32_t w, uint32_t size)
{
    return x <= size && w <= size - x;
}

/* A side of mipmap level `level` of a side of `size` texels. */
static uint32_t level_side(uint32_t size, uint32_t level)
{
    return level < 32 && (size >> level) > 0 ? size >> level : 1;
}

static adv_result check_rects(const adv_texture* t, uint32_t level, uint32_t dst_x, uint32_t dst_y,
                              const adv_image* src, uint32_t src_x, uint32_t src_y, uint32_t w,
                              uint32_t h)
{
    uint32_t tw = level_side(t->width, level), th = level_side(t->height, level);
    size_t pixel = (size_t)src->channels * adv_pixel_type_size(src->type);
    if (!span_inside(src_x, w, src->width) || !span_inside(src_y, h, src->height)) {
        adv_logf(ADV_LOG_ERROR,
                 "texture subload: source rectangle %u x %u at (%u, %u) leaves "
                 "the %u x %u image",
                 w, h, src_x, src_y, src->width, src->height);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (!span_inside(dst_x, w, tw) || !span_inside(dst_y, h, th)) {
        adv_logf(ADV_LOG_ERROR,
                 "texture subload: destination rectangle %u x %u at (%u, %u) "
                 "leaves level %u of the texture, %u x %u",
                 w, h, dst_x, dst_y, level, tw, th);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (src->stride % pixel != 0 || src->stride / pixel > INT32_MAX) {
        adv_logf(ADV_LOG_ERROR,
                 "texture subload: image stride %zu is not a whole number of "
                 "%zu-byte pixels",
                 src->stride, pixel);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return ADV_OK;
}

adv_result adv_texture_subload(const adv_texture* t, uint32_t dst_x, uint32_t dst_y,
                               const adv_image* src, uint32_t src_x, uint32_t src_y, uint32_t width,
                               uint32_t height, adv_subload_stats* stats)
{
    return adv_texture_subload_level(t, 0, dst_x, dst_y, src, src_x, src_y, width, height, stats);
}

adv_result adv_texture_subload_level(const adv_texture* t, uint32_t level, uint32_t dst_x,
                                     uint32_t dst_y, const adv_image* src, uint32_t src_x,
                                     uint32_t src_y, uint32_t width, uint32_t height,
                                     adv_subload_stats* stats)
{
    ADV_ASSERT(t && t->id && t->target == GL_TEXTURE_2D && src && src->pixels);
    adv_result r = check_rects(t, level, dst_x, dst_y, src, src_x, src_y, width, height);
    if (r != ADV_OK || width == 0 || height == 0)
        return r;
    size_t pixel = (size_t)src->channels * adv_pixel_type_size(src->type);
    adv__gl_upload_format f = adv__gl_image_format(src);
    /* Rows are stride bytes apart: the row length in pixels, with byte alignment. */
    adv__gl_state saved; /* leaves unit 0 active */
    adv__gl_state_save_only(&saved, ADV__GL_TEXTURES | ADV__GL_UNITS(1) | ADV__GL_PIXEL_STORE);
    adv__gl_unpack_set(&(adv__gl_unpack){ .alignment = 1,
                                          .row_length = (GLint)(src->stride / pixel),
                                          .skip_pixels = (GLint)src_x,
                                          .skip_rows = (GLint)src_y });
    glBindTexture(GL_TEXTURE_2D, t->id);
    glTexSubImage2D(GL_TEXTURE_2D, (GLint)level, (GLint)dst_x, (GLint)dst_y, (GLsizei)width,
                    (GLsizei)height, f.format, f.type, src->pixels);
    adv__gl_state_restore(&saved);
    if (stats) {
        stats->calls++;
        stats->texels += (uint64_t)width * height;
    }
    return ADV_OK;
}
