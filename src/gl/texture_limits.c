/* advgl_gl: proxy-texture queries (see advgl/texture_limits.h). */
#include "internal.h"

#include <advgl/texture_limits.h>

#include <advgl/mipmap.h>

/* The first COMMON_COUNT entries are adv_tex_common_formats, in advgl info's order. */
static const adv_tex_format formats[] = {
    { "RGBA8", GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, false },
    { "RGB8", GL_RGB8, GL_RGB, GL_UNSIGNED_BYTE, false },
    { "R8", GL_R8, GL_RED, GL_UNSIGNED_BYTE, false },
    { "SRGB8_ALPHA8", GL_SRGB8_ALPHA8, GL_RGBA, GL_UNSIGNED_BYTE, false },
    { "RGBA16F", GL_RGBA16F, GL_RGBA, GL_FLOAT, false },
    { "RGBA32F", GL_RGBA32F, GL_RGBA, GL_FLOAT, false },
    { "R32F", GL_R32F, GL_RED, GL_FLOAT, false },
    { "DEPTH_COMPONENT24", GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, true },
    { "DEPTH24_STENCIL8", GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, true },
    { "DEPTH_COMPONENT32F", GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT, true },
    /* known, not in the table advgl info prints */
    { "RG8", GL_RG8, GL_RG, GL_UNSIGNED_BYTE, false },
    { "RGBA16", GL_RGBA16, GL_RGBA, GL_UNSIGNED_SHORT, false },
    { "R16F", GL_R16F, GL_RED, GL_FLOAT, false },
    { "RG16F", GL_RG16F, GL_RG, GL_FLOAT, false },
    { "RGB16F", GL_RGB16F, GL_RGB, GL_FLOAT, false },
    { "RG32F", GL_RG32F, GL_RG, GL_FLOAT, false },
    { "RGB32F", GL_RGB32F, GL_RGB, GL_FLOAT, false },
    { "RGB10_A2", GL_RGB10_A2, GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, false },
    { "SRGB8", GL_SRGB8, GL_RGB, GL_UNSIGNED_BYTE, false },
    { "DEPTH_COMPONENT16", GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, true },
};
enum { COMMON_COUNT = 10 };

const adv_tex_format* adv_tex_common_formats(size_t* count)
{
    ADV_ASSERT(count);
    *count = COMMON_COUNT;
    return formats;
}

const adv_tex_format* adv_tex_format_find(GLenum internal_format)
{
    for (size_t i = 0; i < sizeof formats / sizeof formats[0]; i++)
        if (formats[i].internal_format == internal_format)
            return &formats[i];
    return NULL;
}

/* ---- one proxy level ---------------------------------------------------------------------- */

static GLenum proxy_of(GLenum target)
{
    switch (target) {
    case GL_TEXTURE_2D: return GL_PROXY_TEXTURE_2D;
    case GL_TEXTURE_3D: return GL_PROXY_TEXTURE_3D;
    case GL_TEXTURE_CUBE_MAP: return GL_PROXY_TEXTURE_CUBE_MAP;
    default: return 0;
    }
}

static GLint max_size_of(GLenum target)
{
    GLint m = 0;
    glGetIntegerv(target == GL_TEXTURE_3D         ? GL_MAX_3D_TEXTURE_SIZE
                  : target == GL_TEXTURE_CUBE_MAP ? GL_MAX_CUBE_MAP_TEXTURE_SIZE
                                                  : GL_MAX_TEXTURE_SIZE,
                  &m);
    return m;
}

/* Specify level `level` of the proxy at w x h x d (NULL image); w = 0 clears it. */
static void specify(GLenum proxy, const adv_tex_format* f, GLint level, GLsizei w, GLsizei h,
                    GLsizei d)
{
    if (proxy == GL_PROXY_TEXTURE_3D)
        glTexImage3D(proxy, level, (GLint)f->internal_format, w, h, d, 0, f->format, f->type, NULL);
    else
        glTexImage2D(proxy, level, (GLint)f->internal_format, w, h, 0, f->format, f->type, NULL);
}

static bool level_fits(GLenum proxy, const adv_tex_format* f, GLint level, GLsizei w, GLsizei h,
                       GLsizei d)
{
    specify(proxy, f, level, w, h, d);
    GLint got = 0;
    glGetTexLevelParameteriv(proxy, level, GL_TEXTURE_WIDTH, &got);
    specify(proxy, f, level, 0, 0, 0); /* leave the proxy level cleared */
    return got != 0;
}

/* The query on checked arguments, with no unpack buffer bound. */
static bool fits_checked(GLenum target, const adv_tex_format* f, int w, int h, int d,
                         bool mipmapped)
{
    GLint max = max_size_of(target);
    if (w > max || h > max || (target == GL_TEXTURE_3D && d > max))
        return false;
    if (target == GL_TEXTURE_3D && f->depth)
        return false;
    GLenum proxy = proxy_of(target);
    if (target != GL_TEXTURE_3D)
        d = 1;
    uint32_t levels = mipmapped ? adv_mip_level_count((uint32_t)w, (uint32_t)h) : 1;
    if (mipmapped && target == GL_TEXTURE_3D)
        levels = adv_mip_level_count((uint32_t)(w > h ? w : h), (uint32_t)d);
    for (uint32_t k = 0; k < levels; k++) {
        GLsizei wk = w >> k ? w >> k : 1, hk = h >> k ? h >> k : 1, dk = d >> k ? d >> k : 1;
        if (!level_fits(proxy, f, (GLint)k, wk, hk, dk))
            return false;
    }
    return true;
}

static adv_result check_target_and_format(GLenum target, GLenum internal_format,
                                          const adv_tex_format** f)
{
    if (!proxy_of(target)) {
        adv_logf(ADV_LOG_ERROR,
                 "texture limits: target 0x%04X is not GL_TEXTURE_2D, "
                 "GL_TEXTURE_3D or GL_TEXTURE_CUBE_MAP",
                 (unsigned)target);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    *f = adv_tex_format_find(internal_format);
    if (!*f) {
        adv_logf(ADV_LOG_ERROR,
                 "texture limits: internal format 0x%04X is not one the "
                 "queries know (see adv_tex_format_find)",
                 (unsigned)internal_format);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return ADV_OK;
}

/* Run fits_checked with GL_PIXEL_UNPACK_BUFFER unbound, restoring it. */
static bool fits_unbound(GLenum target, const adv_tex_format* f, int w, int h, int d,
                         bool mipmapped)
{
    adv__gl_unpack saved;
    adv__gl_unpack_begin(&saved, NULL);
    bool fits = fits_checked(target, f, w, h, d, mipmapped);
    adv__gl_unpack_set(&saved);
    return fits;
}

/* ---- public ------------------------------------------------------------------------------- */

adv_result adv_tex_proxy_fits(const adv_tex_proxy_desc* desc, bool* fits)
{
    ADV_ASSERT(desc && fits);
    *fits = false;
    GLenum target = desc->target ? desc->target : GL_TEXTURE_2D;
    const adv_tex_format* f = NULL;
    adv_result r = check_target_and_format(target, desc->internal_format, &f);
    if (r != ADV_OK)
        return r;
    int w = desc->width, h = desc->height ? desc->height : w, d = desc->depth ? desc->depth : w;
    if (w < 1 || h < 1 || d < 1) {
        adv_logf(ADV_LOG_ERROR, "texture limits: size %d x %d x %d: every edge must be >= 1", w, h,
                 d);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (target == GL_TEXTURE_CUBE_MAP && w != h) {
        adv_logf(ADV_LOG_ERROR, "texture limits: cube map faces must be square, not %d x %d", w, h);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    *fits = fits_unbound(target, f, w, h, d, desc->mipmapped);
    return ADV_OK;
}

static bool fits_square(GLenum target, const adv_tex_format* f, int s, bool mipmapped)
{
    return fits_unbound(target, f, s, s, s, mipmapped);
}

adv_result adv_tex_largest_fit(GLenum target, GLenum internal_format, bool mipmapped, int* size)
{
    ADV_ASSERT(size);
    *size = 0;
    const adv_tex_format* f = NULL;
    adv_result r = check_target_and_format(target, internal_format, &f);
    if (r != ADV_OK)
        return r;
    GLint max = max_size_of(target);
    int p = 1;
    while (p <= max / 2)
        p *= 2;
    while (max >= 1 && p >= 1 && !fits_square(target, f, p, mipmapped))
        p /= 2;
    if (p < 1 || max < 1)
        return ADV_OK;
    /* p fits; the answer lies in [p, min(2p - 1, max)]. */
    int lo = p, hi = p > max - p ? max : 2 * p - 1;
    while (lo < hi) {
        int mid = lo + (hi - lo + 1) / 2;
        if (fits_square(target, f, mid, mipmapped))
            lo = mid;
        else
            hi = mid - 1;
    }
    *size = lo;
    return ADV_OK;
}

void adv_tex_format_limits_query(adv_tex_format_limits* out, const adv_tex_format* f)
{
    ADV_ASSERT(f && out);
    *out = (adv_tex_format_limits){ .format = f };
    GLenum in = f->internal_format;
    /* f is a known format and the targets are valid: these cannot fail. */
    (void)adv_tex_largest_fit(GL_TEXTURE_2D, in, false, &out->size_2d);
    (void)adv_tex_largest_fit(GL_TEXTURE_2D, in, true, &out->size_2d_mipmapped);
    (void)adv_tex_largest_fit(GL_TEXTURE_3D, in, false, &out->size_3d);
    (void)adv_tex_largest_fit(GL_TEXTURE_3D, in, true, &out->size_3d_mipmapped);
    (void)adv_tex_largest_fit(GL_TEXTURE_CUBE_MAP, in, false, &out->size_cube);
    (void)adv_tex_largest_fit(GL_TEXTURE_CUBE_MAP, in, true, &out->size_cube_mipmapped);
}
