/*
 * advgl/mosaic_gl.h -- drawing from a texture mosaic (course 5.9): the atlas of
 * advgl/mosaic.h uploaded with exactly the levels it keeps apart, and a draw of a mesh
 * through one image's texture matrix.
 *
 * Layer: advgl_gl. Requires a current GL 3.3 context.
 *
 * The texture holds the mosaic's levels 0 .. L - 1 (L = m->chain.level_count) and
 * GL_TEXTURE_MAX_LEVEL = L - 1, so GL samples no level the mosaic did not make with every
 * image framed by its own border (a complete texture: GL needs no level beyond MAX_LEVEL).
 * Filters GL_LINEAR_MIPMAP_LINEAR (GL_LINEAR when L = 1) and GL_LINEAR; wrap
 * GL_CLAMP_TO_EDGE (the borders give each image its own wrap mode). Then an object drawn
 * with texture coordinates in [0, 1] through adv_mosaic_texture_matrix samples, at every
 * level GL chooses, what the image alone samples from its own texture with its wrap mode and
 * levels 0 .. L - 1 (gl.mosaic: within 1/255 on llvmpipe, for every image at levels 0 .. L-1;
 * one level more, filtered from the atlas, bleeds).
 */
#ifndef ADVGL_MOSAIC_GL_H
#define ADVGL_MOSAIC_GL_H

#include <advgl/classic.h>
#include <advgl/mosaic.h>
#include <advgl/texture.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct adv_mosaic_gl_desc {
    const char* label; /* optional KHR_debug label of the texture */
} adv_mosaic_gl_desc;

typedef struct adv_mosaic_gl {
    adv_texture texture; /* GL_TEXTURE_2D, m->width x m->height */
    uint32_t max_level;  /* its GL_TEXTURE_MAX_LEVEL: the mosaic's level_count - 1 */
} adv_mosaic_gl;

/* Upload m's levels into a new texture (above). m->srgb stores the texels as GL_SRGB8 or
 * GL_SRGB8_ALPHA8 (U8 RGB or RGBA mosaics only: ADV_ERR_INVALID_ARGUMENT, logged). desc may
 * be NULL. ADV_ERR_LIMIT (logged) for an atlas over GL_MAX_TEXTURE_SIZE. On failure *g is
 * zeroed.
 * Changes, and restores: unit 0's GL_TEXTURE_2D binding and the active unit, the
 * pixel-unpack state (every GL_UNPACK_* parameter and GL_PIXEL_UNPACK_BUFFER). Leaves:
 * nothing. */
adv_result adv_mosaic_gl_init(adv_mosaic_gl* g, const adv_mosaic* m, const adv_mosaic_gl_desc* desc);
/* Delete the texture; safe on a zeroed struct; leaves it zeroed. */
void adv_mosaic_gl_deinit(adv_mosaic_gl* g);

/* Draw mesh with image index of m (index < m->count: ADV_ASSERT) through adv_classic: state
 * with its texture set to g's atlas and its texture matrix replaced by the image's texture
 * matrix times state->texture_matrix (so a texture transform of the object's own still
 * applies first, within [0, 1]). Requires: what adv_classic_draw requires; the framebuffer,
 * viewport, depth test, blending and culling are the caller's, as with adv_classic_draw.
 * Errors: those of adv_classic_draw. Changes, and restores: what adv_classic_draw changes.
 * Leaves: nothing. */
adv_result adv_mosaic_draw(const adv_mosaic_gl* g, const adv_mosaic* m, size_t index,
                           adv_classic* c, const adv_classic_state* state,
                           const adv_gl_mesh* mesh);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_MOSAIC_GL_H */
