/*
 * advgl/texture_subload.h -- texture subloading (course 5.5): replace a rectangle of an
 * existing texture with a rectangle cut out of a larger image in memory, without copying it
 * out first.
 *
 * Layer: advgl_gl. Requires a current GL context.
 *
 * glTexSubImage2D reads `width` x `height` pixels from client memory; the unpack state says
 * where they are: GL_UNPACK_ROW_LENGTH is the width of the whole image in memory (so each
 * row starts one image row after the last), GL_UNPACK_SKIP_PIXELS and GL_UNPACK_SKIP_ROWS
 * the corner of the rectangle inside it. The texture keeps its storage and every texel
 * outside the rectangle: the cost is the texels sent, which the stats count. It is how the
 * texmovie demo plays frames laid out in one image through one texture, and how a roaming
 * window (advgl/texture_roam_gl.h) loads only what a move exposes.
 *
 * Rows follow advgl/texture.h: an adv_image's row src_y goes to texture row dst_y (t grows
 * with the image's row index).
 */
#ifndef ADVGL_TEXTURE_SUBLOAD_H
#define ADVGL_TEXTURE_SUBLOAD_H

#include <advgl/gl.h>
#include <advgl/texture.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Texels sent so far; adv_texture_subload adds to it. Zero it to start counting. */
typedef struct adv_subload_stats {
    uint64_t calls;  /* glTexSubImage2D calls made */
    uint64_t texels; /* texels sent by them */
} adv_subload_stats;

/* The rectangle src_x, src_y, width x height of src goes to texels [dst_x, dst_x + width) x
 * [dst_y, dst_y + height) of level 0 of t (a GL_TEXTURE_2D made by adv_texture_init; ADV_ASSERT
 * otherwise). src is U8 or F32 with 1 to 4 channels (GL converts to the texture's format).
 * width or height 0 sends nothing and succeeds. ADV_ERR_INVALID_ARGUMENT (logged: which
 * rectangle, its bounds and the image's or texture's size) when the rectangle leaves src or
 * the texture, or src's stride is not a whole number of pixels. stats may be NULL.
 * Changes, and restores: unit 0's GL_TEXTURE_2D binding and the active unit, the pixel-unpack
 * state (every GL_UNPACK_* parameter; GL_PIXEL_UNPACK_BUFFER 0 during the call).
 * Leaves: nothing. */
adv_result adv_texture_subload(const adv_texture* t, uint32_t dst_x, uint32_t dst_y,
                               const adv_image* src, uint32_t src_x, uint32_t src_y, uint32_t width,
                               uint32_t height, adv_subload_stats* stats);

/* The same into mipmap level `level` of t (whose storage that level must have), the
 * destination checked against that level's size (GL's: each side halved, at least 1).
 * adv_texture_subload is level 0. */
adv_result adv_texture_subload_level(const adv_texture* t, uint32_t level, uint32_t dst_x,
                                     uint32_t dst_y, const adv_image* src, uint32_t src_x,
                                     uint32_t src_y, uint32_t width, uint32_t height,
                                     adv_subload_stats* stats);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_TEXTURE_SUBLOAD_H */
