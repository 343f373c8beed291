/*
 * advgl/mipmap_gl.h -- mipmap levels made by the GL pipeline (course 5.2): the course's
 * way, drawing each level from the one before at half size through GL_LINEAR, and
 * glGenerateMipmap, for comparison with the CPU filters of advgl/mipmap.h.
 *
 * Layer: advgl_gl. Requires a current GL 3.3 context.
 *
 * The technique (course notes, page 42): GL_LINEAR minification of a texture drawn at
 * exactly half its width and height filters it with a 2x2 box. Copy the drawing into the
 * next level (glCopyTexImage in the course; here the level is the colour attachment of a
 * framebuffer, which saves the copy), then draw the next level from it, down to 1x1. Drawing
 * from level k - 1 into level k of the same texture is made legal by restricting sampling to
 * level k - 1 with GL_TEXTURE_BASE_LEVEL = GL_TEXTURE_MAX_LEVEL = k - 1 (the course's
 * "texture LOD" extension, core since GL 1.2): the attached level is then outside the
 * sampled range, so there is no feedback loop.
 *
 * What level k's texel is. Level sizes follow GL's rule (advgl/mipmap.h): w_k = max(1,
 * floor(w_{k-1} / 2)). Pixel i of level k (on one axis) samples level k - 1 bilinearly at its
 * centre, the parent texel coordinate x = (i + 0.5) * n / m - 0.5 for a parent of n texels
 * and a child of m; with a = floor(x), f = x - a:
 *       child i = (1 - f) * parent a + f * parent a+1     (both axes: the product weights)
 *   n even (n = 2m):   x = 2i + 0.5, f = 1/2: child i = (parent 2i + parent 2i+1) / 2,
 *                      the box, exactly as adv_mip_generate's BOX;
 *   n = 1:             x = 0: a copy;
 *   n = 2m + 1 odd:    x = (2i + 1) * (2m + 1) / (2m) - 1/2: at most two of the three
 *                      parent texels the area average would need, e.g.
 *                      n = 3: child 0 = parent 1 alone (x = 1, f = 0);
 *                      n = 5: child 0 = 1/4 p0 + 3/4 p1, child 1 = 3/4 p3 + 1/4 p4;
 *                      n = 7: child 0 = 1/3 p0 + 2/3 p1 (x = 2/3), child 1 = p3 (x = 3),
 *                             child 2 = 2/3 p5 + 1/3 p6 (x = 16/3).
 *                      Parts of the parent get no weight, so odd sizes alias where the CPU
 *                      box (3 taps, the exact area average) does not.
 * The GPU's bilinear weights have limited precision (commonly 8 fractional bits), so f = 1/3
 * is 85/256 or so; the halves and quarters above are exact. Each level is stored in the
 * texture's own format (8 bits for RGBA8) and the next is made from that stored level, and
 * 8-bit filtering arithmetic may truncate rather than round (llvmpipe's does). So each 8-bit
 * level is within 1/255 of the exact box of the stored level before it, and level k within
 * k/255 of adv_mip_generate's BOX level k, which carries double from level to level and
 * rounds each level once (llvmpipe, 4096x4096 RGBA8: at most 6/255 over all 13 levels).
 *
 * glGenerateMipmap (adv_gl_generate_mipmap): GL leaves the filter to the implementation;
 * Mesa and most hardware drivers use the same bilinear half-size draw or blit for even sizes
 * (a box), and differ for odd sizes.
 *
 * sRGB textures: GL_FRAMEBUFFER_SRGB is enabled during the draws, so sRGB levels are
 * filtered in linear light (decoded by the sampler, encoded on the write).
 *
 * Requirements on the texture: a GL_TEXTURE_2D with level 0 defined in a colour-renderable,
 * non-integer, uncompressed format (R8, RG8, RGBA8, SRGB8_ALPHA8, RGBA16F, RGBA32F, ...).
 * Levels 1..N are defined with glTexImage2D in level 0's internal format where they are not
 * already of that size and format (a second build draws over the first); for an immutable
 * texture (glTexStorage) the levels it has are drawn into.
 *
 * State contract of adv_gpu_mipmap_draw (the form: advgl/gl.h):
 *   Requires: nothing.
 *   Changes, and restores: the framebuffer bindings, viewport, program, VAO, unit 0's 2D
 *             texture and sampler and the active unit, the per-fragment tests, masks and
 *             blending, GL_DITHER, GL_FRAMEBUFFER_SRGB, the rasterisation (polygons filled, no
 *             culling, clip distance, rasterizer discard or polygon offset), the unpack buffer
 *             binding (the whole state advgl's mechanism saves), and the texture's
 *             GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL and swizzle.
 *   Leaves: levels 1..N of the texture. Its filters and wrap modes are not touched (set a
 *           mipmap minification filter to use the levels).
 */
#ifndef ADVGL_GPU_MIPMAP_H
#define ADVGL_GPU_MIPMAP_H

#include <advgl/gl.h>
#include <advgl/texture.h>

#ifdef __cplusplus
extern "C" {
#endif

/* What the course's way needs, made once: the program, the full-screen triangle, a LINEAR
 * clamp-to-edge sampler and the framebuffer each level is attached to in turn. */
typedef struct adv_gpu_mipmap {
    adv_program program;
    adv_fullscreen triangle;
    GLuint sampler;
    GLuint fbo;
} adv_gpu_mipmap;

/* Errors: ADV_ERR_SHADER (logged). On failure *g is zeroed. Changes, and restores: the VAO
 * binding and the current program. Leaves: nothing. */
adv_result adv_gpu_mipmap_init(adv_gpu_mipmap* g);
/* Safe on a zeroed struct; leaves it zeroed. */
void adv_gpu_mipmap_deinit(adv_gpu_mipmap* g);

/* Draw levels 1..N of 2D texture `texture` from level 0, each from the one before, the
 * course's way (above). *levels_made (may be NULL) gets the number of levels now defined,
 * level 0 included. Errors (logged, state restored): ADV_ERR_INVALID_ARGUMENT when `texture`
 * is not a texture name or has no level 0, or its format is integer, depth, or compressed;
 * ADV_ERR_GL when a level cannot be a colour attachment (status named). */
adv_result adv_gpu_mipmap_draw(adv_gpu_mipmap* g, GLuint texture, uint32_t* levels_made);

/* The same for an adv_texture; ADV_ERR_INVALID_ARGUMENT unless t->target is GL_TEXTURE_2D. */
adv_result adv_gpu_mipmap_draw_texture(adv_gpu_mipmap* g, const adv_texture* t,
                                       uint32_t* levels_made);

/* glGenerateMipmap on 2D texture `texture` (the driver's filter). Errors as
 * adv_gpu_mipmap_draw for a missing texture or level 0. Changes, and restores: unit 0's 2D
 * binding and the active unit. Leaves: the texture's levels. */
adv_result adv_gl_generate_mipmap(GLuint texture);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_GPU_MIPMAP_H */
