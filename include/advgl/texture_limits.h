/*
 * advgl/texture_limits.h -- does a texture fit? Proxy-texture queries (course 5.3).
 *
 * Layer: advgl_gl. Requires a current GL context.
 *
 * The technique (course section 5.3, "Texture Map Limits"): GL_MAX_TEXTURE_SIZE is only a
 * conservative bound -- the largest edge the implementation accepts for its largest texel
 * format, saying nothing about a given format, about mipmaps, or about memory. To learn
 * whether one particular texture (target, internal format, size, mipmap set) is supported,
 * specify it on the proxy target (GL_PROXY_TEXTURE_2D, _3D, _CUBE_MAP) with a NULL image and
 * read GL_TEXTURE_WIDTH of that proxy level back: 0 means "not supported", anything else
 * "supported". A mipmap set fits when every one of its levels does (each level is asked on
 * its own, as GL defines proxies per level).
 *
 * What a proxy can promise, and what it cannot:
 *   - It never allocates: nothing is created, no texture memory is used, the answer costs a
 *     few driver calls, and a "no" is free (no GL_OUT_OF_MEMORY to recover from).
 *   - "Yes" means the implementation can represent such a texture, in isolation. It is no
 *     promise that memory is free now: texture memory is finite and shared with every other
 *     texture, buffer and framebuffer, so a real glTexImage of a size the proxy accepted may
 *     still fail with GL_OUT_OF_MEMORY, or make other textures non-resident.
 *   - Many drivers answer from the dimension limits alone (GL_MAX_* and the level rule
 *     w_k <= max >> k); others (Mesa's gallium drivers, llvmpipe included) also check a
 *     per-resource size, so a large RGBA32F 3D texture is refused below GL_MAX_3D_TEXTURE_SIZE.
 *     These functions report what the driver says.
 *   - It says nothing about speed, nor about other targets or formats: ask each one.
 *
 * Guards: sizes above the target's GL maximum (GL_MAX_TEXTURE_SIZE, GL_MAX_3D_TEXTURE_SIZE,
 * GL_MAX_CUBE_MAP_TEXTURE_SIZE) are answered "does not fit" without asking the driver (GL
 * lets an implementation raise GL_INVALID_VALUE for them even on a proxy). Depth and
 * depth-stencil formats have no 3D textures in GL: "does not fit", again without a GL call.
 *
 * State contract of every query here (the form: advgl/gl.h): Requires nothing. Changes, and
 * restores: the pixel-unpack state (GL_PIXEL_UNPACK_BUFFER unbound while they run: a bound
 * one would turn the NULL image into an offset). Leaves: nothing; they bind nothing (proxy
 * targets have no binding), and the proxy levels they specify are cleared afterwards (width
 * 0, as a fresh context has them). No GL error is raised for any valid argument.
 */
#ifndef ADVGL_TEXTURE_LIMITS_H
#define ADVGL_TEXTURE_LIMITS_H

#include <advgl/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

/* An internal format the queries know, with a client format and type that glTexImage accepts
 * for it (only used to specify the proxy; no pixels are passed). */
typedef struct adv_tex_format {
    const char* name;       /* "RGBA8": the GL name without GL_ */
    GLenum internal_format; /* GL_RGBA8 */
    GLenum format, type;    /* GL_RGBA, GL_UNSIGNED_BYTE */
    bool depth;             /* a depth or depth-stencil format (no 3D textures) */
} adv_tex_format;

/* The formats `advgl info` reports, in its order: RGBA8, RGB8, R8, SRGB8_ALPHA8, RGBA16F,
 * RGBA32F, R32F, DEPTH_COMPONENT24, DEPTH24_STENCIL8, DEPTH_COMPONENT32F. *count gets their
 * number. Static storage. */
const adv_tex_format* adv_tex_common_formats(size_t* count);

/* The entry of internal_format among the common formats and a few more (RG8, RGBA16, R16F,
 * RG16F, RGB16F, RG32F, RGB32F, RGB10_A2, SRGB8, DEPTH_COMPONENT16); NULL if unknown. */
const adv_tex_format* adv_tex_format_find(GLenum internal_format);

typedef struct adv_tex_proxy_desc {
    GLenum target;            /* GL_TEXTURE_2D (default), GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP */
    GLenum internal_format;   /* required: one adv_tex_format_find knows */
    int width, height, depth; /* width required (>= 1); height and depth 0 mean width. 2D uses
                                width x height, cube faces must be square, 3D uses all three */
    bool mipmapped;           /* false: level 0 alone; true: every level down to 1x1(x1) */
} adv_tex_proxy_desc;

/* *fits = whether the driver accepts that texture (see above). ADV_ERR_INVALID_ARGUMENT
 * (logged, *fits false) for an unknown target or internal format, a size below 1, or a cube
 * map that is not square. */
adv_result adv_tex_proxy_fits(const adv_tex_proxy_desc* desc, bool* fits);

/* *size = the largest edge s for which a square 2D texture (s x s), a cube map (faces s x s)
 * or a cubic 3D texture (s x s x s) of internal_format fits, with or without its full mipmap
 * set; 0 when none does. Search: powers of two down from the largest one <= the target's GL
 * maximum until one fits, then a binary search between it and the next power of two (or
 * the maximum), which assumes that smaller sizes fit when a larger one does. Errors as
 * adv_tex_proxy_fits (*size 0). */
adv_result adv_tex_largest_fit(GLenum target, GLenum internal_format, bool mipmapped, int* size);

/* The largest sizes of one format, as `advgl info` prints them. */
typedef struct adv_tex_format_limits {
    const adv_tex_format* format;
    int size_2d, size_2d_mipmapped;
    int size_3d, size_3d_mipmapped; /* 0 for depth formats */
    int size_cube, size_cube_mipmapped;
} adv_tex_format_limits;

/* Fill *out for format f (one of adv_tex_common_formats or adv_tex_format_find). */
void adv_tex_format_limits_query(adv_tex_format_limits* out, const adv_tex_format* f);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_TEXTURE_LIMITS_H */
