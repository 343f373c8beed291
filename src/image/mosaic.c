/* advgl_image: texture mosaics -- images with borders packed into one atlas, level by level
 * (see advgl/mosaic.h; the packer is mosaic_pack.c). */
#include <advgl/mosaic.h>

#include <math.h>
#include <string.h>

enum { DEFAULT_MAX_SIZE = 4096 };

uint32_t adv_mosaic_safe_levels(uint32_t border, uint32_t x, uint32_t y, uint32_t w, uint32_t h)
{
    uint32_t n = 0;
    while (n < 32) {
        uint32_t step = 1u << n;
        if (step > border || x % step || y % step || w % step || h % step)
            break;
        n++;
    }
    return n;
}

/* Which texel of an axis of n the border at i (i < 0 or i >= n) reads. */
/* The largest power of two <= v (v >= 1). */
static uint32_t floor_pow2(uint32_t v)
{
    uint32_t p = 1;
    while (p <= v / 2)
        p *= 2;
    return p;
}

static uint32_t wrap_index(int64_t i, uint32_t n, adv_mip_wrap wrap)
{
    if (wrap == ADV_MIP_WRAP_CLAMP)
        return i < 0 ? 0 : i >= n ? n - 1 : (uint32_t)i;
    int64_t m = i % (int64_t)n;
    return (uint32_t)(m < 0 ? m + n : m);
}

static void copy_texel(adv_image* img, uint32_t dx, uint32_t dy, uint32_t sx, uint32_t sy,
                       size_t px)
{
    memcpy(adv_image_row_u8(img, dy) + dx * px, adv_image_row_u8(img, sy) + sx * px, px);
}

void adv_mosaic_fill_border(adv_image* img, uint32_t x, uint32_t y, uint32_t w, uint32_t h,
                            uint32_t border, adv_mip_wrap wrap)
{
    ADV_ASSERT(img && w >= 1 && h >= 1 && x >= border && y >= border);
    ADV_ASSERT((uint64_t)x + w + border <= img->width && (uint64_t)y + h + border <= img->height);
    size_t px = img->channels * adv_pixel_type_size(img->type);
    int64_t b = border;
    for (int64_t j = -b; j < (int64_t)h + b; j++) {
        bool inside_row = j >= 0 && j < (int64_t)h;
        uint32_t sy = y + wrap_index(j, h, wrap);
        for (int64_t i = -b; i < (int64_t)w + b; i++) {
            if (inside_row && i == 0) {
                i = w - 1; /* skip the image itself */
                continue;
            }
            copy_texel(img, (uint32_t)(x + i), (uint32_t)(y + j), x + wrap_index(i, w, wrap), sy,
                       px);
        }
    }
}

void adv_mosaic_texture_matrix(float matrix[16], const adv_mosaic* m, size_t index)
{
    ADV_ASSERT(matrix && m && index < m->count);
    const adv_mosaic_rect* r = &m->rects[index];
    memset(matrix, 0, 16 * sizeof *matrix);
    matrix[0] = (float)r->width / (float)m->width;
    matrix[5] = (float)r->height / (float)m->height;
    matrix[10] = 1.0f;
    matrix[12] = (float)r->x / (float)m->width;
    matrix[13] = (float)r->y / (float)m->height;
    matrix[15] = 1.0f;
}

void adv_mosaic_deinit(adv_mosaic* m)
{
    if (!m)
        return;
    adv_mip_chain_deinit(&m->chain);
    adv_free(m->allocator, m->rects);
    *m = (adv_mosaic){ 0 };
}

static adv_result check(const adv_mosaic_image* images, size_t count, const adv_mosaic_desc* d)
{
    const char* bad = NULL;
    if (d->levels > ADV_MOSAIC_MAX_LEVELS)
        bad = "levels";
    else if ((unsigned)d->filter > ADV_MIP_FILTER_CUBIC)
        bad = "filter";
    else if (d->max_width > ADV_PACK_MAX_SIZE)
        bad = "max_width";
    else if (d->max_height > ADV_PACK_MAX_SIZE)
        bad = "max_height";
    else if (d->border > ADV_PACK_MAX_SIZE / 4)
        bad = "border";
    if (bad) {
        adv_logf(ADV_LOG_ERROR, "adv_mosaic_build: desc.%s is out of range", bad);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (count == 0) {
        adv_logf(ADV_LOG_ERROR, "adv_mosaic_build: no images");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    for (size_t i = 0; i < count; i++) {
        const adv_image* im = images[i].image;
        ADV_ASSERT(im && im->pixels);
        if ((unsigned)images[i].wrap > ADV_MIP_WRAP_CLAMP) {
            adv_logf(ADV_LOG_ERROR, "adv_mosaic_build: images[%zu].wrap is out of range", i);
            return ADV_ERR_INVALID_ARGUMENT;
        }
        if (im->channels != images[0].image->channels || im->type != images[0].image->type) {
            adv_logf(ADV_LOG_ERROR,
                     "adv_mosaic_build: images[%zu] has %u channels of %s, images[0] %u of %s",
                     i, im->channels, im->type == ADV_PIXEL_U8 ? "U8" : "F32",
                     images[0].image->channels,
                     images[0].image->type == ADV_PIXEL_U8 ? "U8" : "F32");
            return ADV_ERR_INVALID_ARGUMENT;
        }
        if (im->width > ADV_PACK_MAX_SIZE / 2 || im->height > ADV_PACK_MAX_SIZE / 2) {
            adv_logf(ADV_LOG_ERROR, "adv_mosaic_build: images[%zu] is too large (%u x %u)", i,
                     im->width, im->height);
            return ADV_ERR_LIMIT;
        }
    }
    return ADV_OK;
}

/* The least multiple of align in [lo, hi] for which fits(v) holds, hi known to fit (a
 * bisection: the packer's success is nearly monotonic in the bin's size, and the result is
 * one that was seen to fit). */
static adv_result least_size(adv_pack_rect* cells, size_t count, adv_pack_desc* pd, bool width,
                             uint32_t lo, uint32_t hi, uint32_t* out)
{
    uint32_t al = pd->align;
    lo = (lo + al - 1) / al, hi /= al; /* in units of align */
    while (lo < hi) {
        uint32_t mid = lo + (hi - lo) / 2;
        if (width)
            pd->width = mid * al;
        else
            pd->height = mid * al;
        adv_result r = adv_pack_rects(cells, count, pd);
        if (r == ADV_OK)
            hi = mid;
        else if (r == ADV_ERR_LIMIT)
            lo = mid + 1;
        else
            return r;
    }
    *out = hi * al;
    return ADV_OK;
}

/* Shrink the power-of-two bin w x h to multiples of align that still hold every cell: the
 * height first, then the width; the cells packed into the result. */
static adv_result shrink(adv_pack_rect* cells, size_t count, const adv_pack_desc* base,
                         uint32_t* w, uint32_t* h)
{
    double area = 0;
    uint32_t wide = 1, tall = 1;
    for (size_t i = 0; i < count; i++) {
        area += (double)cells[i].w * cells[i].h;
        wide = cells[i].w > wide ? cells[i].w : wide;
        tall = cells[i].h > tall ? cells[i].h : tall;
    }
    adv_pack_desc pd = *base;
    pd.width = *w;
    uint32_t lo = (uint32_t)ceil(area / *w);
    adv_result r = least_size(cells, count, &pd, false, lo > tall ? lo : tall, *h, h);
    if (r != ADV_OK)
        return r;
    pd.height = *h;
    lo = (uint32_t)ceil(area / *h);
    r = least_size(cells, count, &pd, true, lo > wide ? lo : wide, *w, w);
    if (r != ADV_OK)
        return r;
    pd.width = *w;
    return adv_pack_rects(cells, count, &pd);
}

/* Steps 1 and 2: the cells packed into the smallest atlas; m->rects, width, height. */
static adv_result layout(adv_mosaic* m, const adv_mosaic_image* images, size_t count,
                         uint32_t levels, const adv_mosaic_desc* d)
{
    const adv_allocator* a = d->allocator;
    adv_pack_rect* cells = adv_calloc(a, count, sizeof *cells);
    m->rects = adv_calloc(a, count, sizeof *m->rects);
    if (!cells || !m->rects) {
        adv_free(a, cells);
        adv_logf(ADV_LOG_ERROR, "adv_mosaic_build: out of memory for %zu images", count);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    uint32_t b = m->border;
    for (size_t i = 0; i < count; i++)
        cells[i] = (adv_pack_rect){ .w = images[i].image->width + 2 * b,
                                    .h = images[i].image->height + 2 * b };
    uint32_t max_w = d->max_width ? d->max_width : DEFAULT_MAX_SIZE;
    uint32_t max_h = d->max_height ? d->max_height : DEFAULT_MAX_SIZE;
    adv_pack_desc pd = { .align = 1u << (levels - 1), .allocator = a };
    /* The bin grows by doubling up to the maximum, and stops there: a maximum that is no
     * power of two (or no multiple of the alignment) would give an atlas of that odd size,
     * whose coarse levels no longer halve it exactly. */
    max_w = d->power_of_two ? floor_pow2(max_w) : max_w / pd.align * pd.align;
    max_h = d->power_of_two ? floor_pow2(max_h) : max_h / pd.align * pd.align;
    adv_result r = adv_pack_rects_fit(cells, count, &pd, max_w, max_h, &m->width, &m->height);
    if (r == ADV_OK && !d->power_of_two)
        r = shrink(cells, count, &pd, &m->width, &m->height);
    if (r == ADV_ERR_LIMIT)
        adv_logf(ADV_LOG_ERROR, "adv_mosaic_build: %zu images with borders of %u do not fit "
                 "desc.max_width x max_height = %u x %u", count, b, max_w, max_h);
    for (size_t i = 0; r == ADV_OK && i < count; i++)
        m->rects[i] = (adv_mosaic_rect){ .x = cells[i].x + b,
                                         .y = cells[i].y + b,
                                         .width = images[i].image->width,
                                         .height = images[i].image->height,
                                         .wrap = images[i].wrap };
    adv_free(a, cells);
    return r;
}

/* Copy a w x h block of src at (0, 0) to dst at (x, y). */
static void blit(adv_image* dst, uint32_t x, uint32_t y, const adv_image* src)
{
    size_t px = dst->channels * adv_pixel_type_size(dst->type);
    for (uint32_t j = 0; j < src->height; j++)
        memcpy(adv_image_row_u8(dst, y + j) + x * px, adv_image_row_u8(src, j),
               src->width * px);
}

/* Step 3: level k of every image, framed, into the atlas's levels. */
static adv_result fill_levels(adv_mosaic* m, const adv_mosaic_image* images, size_t count,
                              const adv_mosaic_desc* d)
{
    const adv_allocator* a = d->allocator;
    const adv_image* first = images[0].image;
    for (uint32_t k = 0; k < m->chain.level_count; k++) {
        adv_result r = adv_image_init(&m->chain.levels[k], m->width >> k, m->height >> k,
                                      first->channels, first->type, a);
        if (r != ADV_OK)
            return r;
    }
    for (size_t i = 0; i < count; i++) {
        const adv_mosaic_rect* rc = &m->rects[i];
        adv_mip_chain own = { 0 };
        if (m->chain.level_count > 1) {
            adv_mip_desc md = { .filter = d->filter,
                                .wrap = rc->wrap,
                                .srgb = d->srgb,
                                .cubic_b = d->cubic_b,
                                .cubic_c = d->cubic_c,
                                .allocator = a };
            adv_result r = adv_mip_generate(&own, images[i].image, &md);
            if (r != ADV_OK)
                return r;
        }
        for (uint32_t k = 0; k < m->chain.level_count; k++) {
            const adv_image* src = k == 0 ? images[i].image : &own.levels[k];
            adv_image* dst = &m->chain.levels[k];
            uint32_t x = rc->x >> k, y = rc->y >> k;
            ADV_ASSERT(src->width == rc->width >> k && src->height == rc->height >> k);
            blit(dst, x, y, src);
            adv_mosaic_fill_border(dst, x, y, src->width, src->height, m->border >> k, rc->wrap);
        }
        adv_mip_chain_deinit(&own);
    }
    return ADV_OK;
}

adv_result adv_mosaic_build(adv_mosaic* m, const adv_mosaic_image* images, size_t count,
                            const adv_mosaic_desc* desc)
{
    ADV_ASSERT(m && (images || count == 0));
    adv_mosaic_desc d = desc ? *desc : (adv_mosaic_desc){ 0 };
    *m = (adv_mosaic){ .allocator = d.allocator };
    adv_result r = check(images, count, &d);
    if (r != ADV_OK)
        return r;
    uint32_t levels = d.levels ? d.levels : 1;
    m->border = d.border ? d.border : 1u << (levels - 1);
    /* Fewer levels when the border or an image's size does not allow them: an image sits
     * at its cell's corner (aligned to 2^(levels - 1) by the packer) plus the border. */
    uint32_t b = m->border;
    uint32_t keep = adv_mosaic_safe_levels(b, b, b, 1u << (levels - 1), 1u << (levels - 1));
    for (size_t i = 0; i < count; i++) {
        uint32_t n = adv_mosaic_safe_levels(b, b, b, images[i].image->width,
                                            images[i].image->height);
        if (n < keep) {
            adv_logf(ADV_LOG_INFO, "adv_mosaic_build: images[%zu] (%u x %u) keeps %u levels "
                     "apart, not %u", i, images[i].image->width, images[i].image->height, n,
                     keep);
            keep = n;
        }
    }
    if (keep < levels)
        adv_logf(ADV_LOG_INFO, "adv_mosaic_build: %u of desc.levels = %u levels kept apart "
                 "(border %u)", keep, levels, m->border);
    m->chain.level_count = keep ? keep : 1;
    m->srgb = d.srgb;
    m->count = count;
    r = layout(m, images, count, m->chain.level_count, &d);
    if (r == ADV_OK)
        r = fill_levels(m, images, count, &d);
    if (r != ADV_OK)
        adv_mosaic_deinit(m);
    return r;
}
