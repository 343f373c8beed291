/*
 * advgl/anisotropic_gl.h -- drawing with the course's anisotropic filtering (section 5.4),
 * and the anisotropic filtering extension for comparison.
 *
 * Layer: advgl_gl. Requires a current GL 3.3 context. The images, their layout and the
 * choice of an image per polygon are advgl/anisotropic.h; this header uploads the packed set
 * and draws a mesh polygon by polygon through adv_classic, each with the texture matrix of
 * the image its projected footprint chose (steps 3 and 4 of that header).
 *
 * The extension (GL_EXT_texture_filter_anisotropic, GL_ARB_texture_filter_anisotropic, core
 * in GL 4.6): GL_TEXTURE_MAX_ANISOTROPY on a mipmapped texture lets the sampler take up to
 * that many probes along the footprint's long axis, per pixel, in any direction -- where the
 * course's method chooses once per polygon and only along the texture's axes.
 */
#ifndef ADVGL_ANISOTROPIC_GL_H
#define ADVGL_ANISOTROPIC_GL_H

#include <advgl/anisotropic.h>
#include <advgl/classic.h>
#include <advgl/texture.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The packed set as one texture: GL_LINEAR min and mag filters, no mipmaps, clamp to edge
 * (the gutters provide the wrap mode the set was made with). */
typedef struct adv_aniso_gl {
    adv_texture atlas;
    uint32_t width, height; /* image (0, 0) */
    uint32_t count_s, count_t;
} adv_aniso_gl;

/* Upload rm->atlas. Errors: those of adv_texture_init. On failure *a is zeroed. Changes, and
 * restores: as adv_texture_init. Leaves: nothing. */
adv_result adv_aniso_gl_init(adv_aniso_gl* a, const adv_ripmap* rm);
/* Safe on a zeroed struct; leaves it zeroed. */
void adv_aniso_gl_deinit(adv_aniso_gl* a);

/* A mesh of convex planar polygons of vertices_per_polygon (3..64) vertices each, stored one
 * after another, uploaded as triangle fans, with a CPU copy of the positions and texture
 * coordinates for the choice. choices[p] is polygon p's image at the last adv_aniso_draw. */
typedef struct adv_aniso_mesh {
    adv_gl_mesh gl;
    float* positions; /* 3 per vertex */
    float* texcoords; /* 2 per vertex */
    size_t polygon_count;
    uint32_t vertices_per_polygon;
    adv_aniso_choice* choices; /* polygon_count */
} adv_aniso_mesh;

/* The atlas cannot repeat, so each polygon's texture coordinates must lie within one repeat
 * of the texture, [s0, s0 + 1] x [t0, t0 + 1] with s0 = floor(min s), t0 = floor(min t):
 * ADV_ERR_INVALID_ARGUMENT (logged, naming the polygon and its range) otherwise, or for
 * vertices_per_polygon outside 3..64 or polygon_count 0. ADV_ERR_OUT_OF_MEMORY; the errors of
 * adv_gl_mesh_init. On failure *m is zeroed. Changes, and restores: as adv_gl_mesh_init. */
adv_result adv_aniso_mesh_init(adv_aniso_mesh* m, const float* positions, const float* texcoords,
                               size_t polygon_count, uint32_t vertices_per_polygon);
void adv_aniso_mesh_deinit(adv_aniso_mesh* m);

/* Draw m with the course's method: for each polygon, the image chosen for its footprint
 * under state's projection * modelview and the current viewport (glGetIntegerv), sampled
 * from a's atlas through the texture matrix of adv_ripmap_texture_matrix (which replaces
 * state->texture_matrix) with state's other settings (texture environment, colour, fog...).
 * desc may be NULL. Records the choices in m->choices.
 * Requires: the framebuffer and viewport to draw into bound, and what adv_classic_draw
 * requires; depth test, blending and culling are the caller's, as with adv_classic_draw.
 * Errors: those of adv_classic_begin.
 * Changes, and restores: what adv_classic_draw changes (program, units 0 and 1 and the
 * active unit, current attributes, clip distances, the VAO). Leaves: nothing. */
adv_result adv_aniso_draw(const adv_aniso_gl* a, adv_classic* c, const adv_classic_state* state,
                          adv_aniso_mesh* m, const adv_aniso_desc* desc);

/* The other methods draw m->gl directly: adv_classic_draw(c, state, &m->gl). */

/* ---- the extension --------------------------------------------------------------------- */

/* GL_MAX_TEXTURE_MAX_ANISOTROPY when the extension (EXT or ARB) or GL 4.6 is present, else 0.
 * Changes nothing. */
float adv_aniso_ext_max(void);

/* Set GL_TEXTURE_MAX_ANISOTROPY of the 2D texture t to anisotropy (>= 1; clamped to the
 * implementation's maximum, which is logged at INFO when it clamps). Give t mipmaps
 * (adv_texture_desc.mipmaps) for the extension to have levels to probe. ADV_ERR_UNSUPPORTED
 * (logged, naming the GL version and renderer) when the extension is absent;
 * ADV_ERR_INVALID_ARGUMENT (logged) for anisotropy below 1 or not a number. Changes: t's
 * GL_TEXTURE_MAX_ANISOTROPY (object state). Changes, and restores: unit 0's GL_TEXTURE_2D
 * binding and the active unit. Leaves: nothing of the context's state. */
adv_result adv_aniso_ext_apply(const adv_texture* t, float anisotropy);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_ANISOTROPIC_GL_H */
