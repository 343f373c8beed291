/*
 * advgl/solid_texture_gl.h -- the GL half of 3D textures (course 5.16): solid materials and
 * function tables uploaded as GL_TEXTURE_3D after asking the driver's proxy whether they fit,
 * and "carving": the classic pipeline's object-linear texgen on s, t and r, so that an
 * object's own position picks its texel and the material runs continuously across its faces
 * and through any cut.
 *
 * Layer: advgl_gl. The materials and tables are advgl/solid_texture.h (CPU); the lookups are
 * drawn by advgl/classic.h (texture_target ADV_TEXTURE_3D, texgen OBJECT_LINEAR): a carved
 * object is an ordinary classic draw, lit or not, with any texture environment.
 *
 * Use:
 *   adv_texture wood;
 *   adv_solid_texture_init(&wood, &(adv_solid_desc){ .material = ADV_SOLID_WOOD }, NULL);
 *   adv_classic_state st;  adv_classic_state_default(&st);  ... lighting, modelview ...
 *   adv_solid_carve(&st, wood.id, box_min, box_max);  // the object's bounds in object space
 *   adv_classic_draw(&classic, &st, &mesh);
 * A cut piece of the object drawn with the same bounds (a half moved away by its modelview,
 * not by its positions) shows on its cut face the inside of the same block.
 */
#ifndef ADVGL_SOLID_TEXTURE_GL_H
#define ADVGL_SOLID_TEXTURE_GL_H

#include <advgl/classic.h>
#include <advgl/solid_texture.h>
#include <advgl/texture.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct adv_solid_texture_desc {
    bool nearest;      /* GL_NEAREST (texels shown as blocks); default GL_LINEAR: trilinear
                          between slices as within them */
    bool mipmaps;      /* glGenerateMipmap and a trilinear-mipmapped minification; default off */
    GLenum wrap;       /* default GL_CLAMP_TO_EDGE (a block of material, not a repeating one) */
} adv_solid_texture_desc;

/* Build the material's slices (adv_solid_slices_build) and upload them as an RGB8 3D texture
 * (t initialised here; adv_texture_deinit it). Before building, the proxy is asked whether a
 * size^3 RGB8 texture (with mipmaps when asked) fits (advgl/texture_limits.h): if not,
 * ADV_ERR_LIMIT and a message naming the largest size that does, and nothing is built.
 * Errors of adv_solid_check; ADV_ERR_OUT_OF_MEMORY. desc may be NULL (the defaults).
 * Changes, and restores: what adv_texture_init and the proxy query change. Leaves: nothing. */
adv_result adv_solid_texture_init(adv_texture* t, const adv_solid_desc* material,
                                  const adv_solid_texture_desc* desc);

/* Sample f into a table (adv_table3_build) and upload it as an R32F 3D texture, read as
 * luminance (r = g = b = the value). Size check, errors, state as adv_solid_texture_init. */
adv_result adv_table3_texture_init(adv_texture* t, adv_table3_fn f, void* user,
                                   const adv_table3_desc* table, const adv_solid_texture_desc* desc);

/* Set a classic state to carve `texture` (a 3D texture) into objects whose object-space
 * bounds are min .. max: texture_target 3D, texture_base RGB, texgen s, t, r OBJECT_LINEAR
 * with planes mapping min .. max onto [0, 1]^3 (q off). The texture environment, lighting and
 * colour stay the caller's. No GL call. */
void adv_solid_carve(adv_classic_state* s, GLuint texture, const float min[3], const float max[3]);

/* The same for a table: planes from adv_table3_texgen_planes (the domain onto the texel
 * centres), texture_base LUMINANCE. No GL call. */
void adv_table3_carve(adv_classic_state* s, GLuint texture, const adv_table3_desc* table);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_SOLID_TEXTURE_GL_H */
