/*
 * advgl/texture.h -- textures from adv_image: 1D, 2D, 3D (a stack of equal images) and cube
 * maps, with optional mipmaps. The course's texture chapters build on these; mipmap filters of
 * their own (section 5.2) arrive with that issue.
 *
 * Layer: advgl_gl. Requires a current GL context.
 */
#ifndef ADVGL_TEXTURE_H
#define ADVGL_TEXTURE_H

#include <advgl/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct adv_texture_desc {
    GLenum target;      /* GL_TEXTURE_2D (default), GL_TEXTURE_1D (images of height 1),
                          GL_TEXTURE_3D (layer_count images = depth slices, first at r = 0),
                          GL_TEXTURE_CUBE_MAP (6 images in the order +x -x +y -y +z -z) */
    size_t layer_count; /* images given (3D: depth; cube: 6); default 1 */
    bool mipmaps;       /* glGenerateMipmap and a trilinear minification filter; default off */
    bool nearest;       /* GL_NEAREST filters; default GL_LINEAR */
    GLenum wrap;        /* all wrap modes; default GL_REPEAT (GL_CLAMP_TO_EDGE for cube maps) */
    const char* label;  /* optional KHR_debug label */
    bool srgb;          /* default false: values are linear. true: the texels are sRGB-encoded
                          colours, stored as GL_SRGB8 (3 channels) or GL_SRGB8_ALPHA8 (4), which
                          sampling decodes to linear light before filtering (alpha stays
                          linear). U8 RGB or RGBA images only (ADV_ERR_INVALID_ARGUMENT,
                          logged, otherwise). */
} adv_texture_desc;

typedef struct adv_texture {
    GLuint id;
    GLenum target;
    uint32_t width, height, depth;
} adv_texture;

/* Upload images[0..layer_count). As glTexImage does, an image's first row (its top, in
 * adv_image order) goes to t = 0: drawn with t increasing upwards, a picture appears upside
 * down unless its texture coordinates (or adv_image_flip_rows) turn it over.
 * Images are U8 or F32, 1-4 channels: grey becomes GL_RED swizzled to
 * luminance (r=g=b), grey+alpha luminance-alpha, as GL 1.x's formats were; U8 gives 8-bit
 * normalised storage, F32 gives 32-bit float). All images must have the same shape
 * (ADV_ERR_INVALID_ARGUMENT otherwise; logged). Changes, and restores: texture unit 0's
 * binding of desc->target and the active unit, the pixel-unpack state (every GL_UNPACK_*
 * parameter and GL_PIXEL_UNPACK_BUFFER: tightly packed rows from client memory for the
 * upload, whatever the caller had). Leaves: nothing. */
adv_result adv_texture_init(adv_texture* t, const adv_image* images, const adv_texture_desc* desc);
/* Delete the texture; safe on a zeroed struct; leaves it zeroed. */
void adv_texture_deinit(adv_texture* t);

/* GL_TEXTURE_MIN_FILTER and GL_TEXTURE_MAG_FILTER of a texture. */
typedef struct adv_texture_filter {
    GLenum min; /* GL_NEAREST, GL_LINEAR or one of the four GL_*_MIPMAP_* filters */
    GLenum mag; /* GL_NEAREST or GL_LINEAR */
} adv_texture_filter;

/* Read t's two filters. Changes nothing (the binding of t->target on the active unit is
 * restored). */
adv_texture_filter adv_texture_filter_get(const adv_texture* t);
/* Set them (a value outside the lists above is ADV_ASSERT), e.g. a mipmapped minification
 * filter once levels 1..N exist, or GL_NEAREST to show texels magnified. Changes: t's two
 * filters; the binding of t->target on the active unit is restored. */
void adv_texture_filter_set(const adv_texture* t, adv_texture_filter f);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_TEXTURE_H */
