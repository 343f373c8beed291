/*
 * advgl/texture_lod.h -- texture level-of-detail control (course 5.2, "Texture LOD"; the
 * SGIS_texture_lod extension, core since OpenGL 1.2) and a progressive loader built on it:
 * a large mipmapped texture drawn with its coarse levels while the finer ones still load.
 *
 * Layer: advgl_gl. Requires a current GL 3.3 context.
 *
 * The controls (GL 3.3 section 3.8.11):
 *   - lambda' = log2(rho) + lod_bias, where rho (the texels per pixel) is measured in texels
 *     of the BASE level;
 *   - lambda = clamp(lambda', min_lod, max_lod): a continuous clamp, so min_lod and max_lod
 *     are relative to the base level;
 *   - the level sampled is base_level + lambda (nearest or a blend of the two levels around
 *     it), never below base_level nor above min(max_level, the last level of the chain).
 * So a level of detail d (absolute: level 0 is the largest image) is reached with
 * min_lod = d - base_level. BASE_LEVEL and MAX_LEVEL also decide which levels must exist for
 * the texture to be complete: only levels base..min(max_level, last) are needed.
 *
 * Progressive loading (the course's use of the extension):
 *   1. Define every level of the chain at its size, without data (glTexImage2D with NULL).
 *   2. Upload the coarsest level (1x1) at once, then the others coarsest first, a budget of
 *      texels per step (a frame), in row order; a level may take several steps.
 *   3. After each step set BASE_LEVEL to the finest level loaded completely: sampling then
 *      never reads a level not (fully) loaded, and the texture is always complete, so it is
 *      drawn with the detail that has arrived instead of black.
 *   4. To avoid the "pop" when a finer level arrives, MIN_LOD may hold the previous level
 *      and ease down to the new one by lod_ramp levels per step.
 * Sources: the course notes (section 5.2); SGIS_texture_lod; the OpenGL 3.3 specification.
 *
 * Sampler objects: a sampler bound to the unit overrides the texture's MIN_LOD, MAX_LOD and
 * LOD_BIAS (not BASE_LEVEL and MAX_LEVEL); draw these textures without one.
 */
#ifndef ADVGL_TEXTURE_LOD_H
#define ADVGL_TEXTURE_LOD_H

#include <advgl/gl.h>
#include <advgl/mipmap.h>
#include <advgl/texture.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- LOD parameters of a texture ---------------------------------------------------------- */

typedef struct adv_texture_lod {
    int32_t base_level; /* GL_TEXTURE_BASE_LEVEL, GL default 0 */
    int32_t max_level;  /* GL_TEXTURE_MAX_LEVEL, GL default 1000 (the end of the chain) */
    float min_lod;      /* GL_TEXTURE_MIN_LOD, relative to base_level; GL default -1000 */
    float max_lod;      /* GL_TEXTURE_MAX_LOD, relative to base_level; GL default 1000 */
    float lod_bias;     /* GL_TEXTURE_LOD_BIAS, GL default 0 */
} adv_texture_lod;

/* GL's initial values (0, 1000, -1000, 1000, 0). A zeroed struct is not that: it clamps
 * lambda to exactly 0 (max_lod = 0). */
adv_texture_lod adv_texture_lod_default(void);

/* Set all five on `texture` of `target` (GL_TEXTURE_1D, 2D, 3D or CUBE_MAP).
 * Errors (logged, nothing changed), ADV_ERR_INVALID_ARGUMENT:
 *   - target is not one of those, or texture is not a texture name (a texture of another
 *     target is GL's GL_INVALID_OPERATION on the bind, which GL 3.3 cannot ask about first);
 *   - base_level < 0, or not a level the texture defines (for a cube map: of its +x face);
 *   - max_level < base_level (a max_level beyond the chain is allowed: GL stops at its end);
 *   - min_lod, max_lod or lod_bias not finite, min_lod > max_lod, or |lod_bias| above
 *     GL_MAX_TEXTURE_LOD_BIAS;
 *   - with a mipmap minification filter: a level from base_level to min(max_level, the
 *     chain's end) missing, or of the wrong size or internal format, which would leave the
 *     texture incomplete (sampling it gives black); the message names the level.
 * Changes: the texture's five parameters (object state). Changes, and restores: unit 0's
 * binding of target and the active unit. Leaves: nothing of the context's state. */
adv_result adv_texture_lod_set(GLenum target, GLuint texture, const adv_texture_lod* lod);

/* Read the five back into *lod. ADV_ERR_INVALID_ARGUMENT (logged; *lod is the default) for
 * a target or texture name as adv_texture_lod_set refuses. Changes, and restores: unit 0's
 * binding of target and the active unit. Leaves: nothing. */
adv_result adv_texture_lod_get(adv_texture_lod* lod, GLenum target, GLuint texture);

/* ---- progressive loader -------------------------------------------------------------------- */

typedef struct adv_texture_loader_desc {
    size_t texels_per_step; /* upload budget of one step; 0 (default): one whole level */
    float lod_ramp;         /* levels per step by which MIN_LOD eases down to a newly loaded
                               level, in (0, 1]; 0 (default): switch at once */
    bool srgb;              /* U8 RGB / RGBA chains stored as sRGB (GL_SRGB8, GL_SRGB8_ALPHA8);
                               default linear */
    GLenum wrap;            /* GL_TEXTURE_WRAP_S and _T; default GL_REPEAT */
    const char* label;      /* optional KHR_debug label */
} adv_texture_loader_desc;

/* A GL_TEXTURE_2D being filled from an adv_mip_chain. Fields are readable; change them only
 * through the functions. Filters: LINEAR_MIPMAP_LINEAR and LINEAR (the caller may set others
 * on texture.id); advgl/texture.h's swizzle for grey and grey + alpha. */
typedef struct adv_texture_loader {
    adv_texture texture;        /* the texture (width, height: level 0) */
    const adv_mip_chain* chain; /* read by init, step and finish; not owned */
    uint32_t level_count;       /* levels of the chain, down to 1x1 */
    uint32_t levels_loaded;     /* complete levels, counted from the coarsest: the finest
                                   loaded level is level_count - levels_loaded */
    size_t partial_texels;      /* texels of the next level already uploaded (row order) */
    size_t texels_uploaded;     /* every texel uploaded so far, the 1x1 level included */
    size_t texels_total;        /* texels of the whole chain */
    size_t texels_per_step;
    float lod_ramp;
    float shown_level; /* the finest level sampling may use: base + MIN_LOD */
} adv_texture_loader;

/* Define every level of chain's texture without data and upload its coarsest level; BASE_LEVEL
 * is then the last level, MAX_LEVEL the last level, MIN_LOD 0. The chain must hold a full
 * chain as adv_mip_generate makes it (level k of GL's size, every level of level 0's channels
 * and type) and must stay alive and unchanged while levels remain to be loaded.
 * Errors (logged; *l zeroed): ADV_ERR_INVALID_ARGUMENT for a chain that is empty, short,
 * has a level of the wrong size, channels or type, or is larger than GL_MAX_TEXTURE_SIZE; srgb
 * on a chain that is not U8 RGB or RGBA; a lod_ramp outside [0, 1] or not a number.
 * Changes, and restores: unit 0's GL_TEXTURE_2D binding and the active unit, the
 * pixel-unpack state (every GL_UNPACK_* parameter, the unpack buffer). Leaves: nothing. */
adv_result adv_texture_loader_init(adv_texture_loader* l, const adv_mip_chain* chain,
                                   const adv_texture_loader_desc* desc);

/* One step: upload up to texels_per_step texels (a whole level when 0) of the levels not yet
 * loaded, coarsest first, then set BASE_LEVEL to the finest complete level and ease MIN_LOD
 * (lod_ramp) or set it to 0. Returns the texels uploaded by this step (0 once everything is
 * loaded; the ramp still advances). Changes, and restores: as init. Leaves: nothing. */
size_t adv_texture_loader_step(adv_texture_loader* l);

/* Upload everything left and end the ramp: BASE_LEVEL 0, MIN_LOD 0. The chain may be freed
 * afterwards. Changes, and restores: as init. Leaves: nothing. */
void adv_texture_loader_finish(adv_texture_loader* l);

/* The finest level loaded completely (BASE_LEVEL). */
uint32_t adv_texture_loader_finest_level(const adv_texture_loader* l);

/* True once every level is loaded and MIN_LOD has reached level 0. */
bool adv_texture_loader_done(const adv_texture_loader* l);

/* Delete the texture; safe on a zeroed struct; leaves it zeroed. */
void adv_texture_loader_deinit(adv_texture_loader* l);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_TEXTURE_LOD_H */
