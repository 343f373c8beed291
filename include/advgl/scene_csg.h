/*
 * advgl/scene_csg.h -- a scene file's CSG expression made ready to draw: parsed, optionally
 * clipped by a plane (with a cap), normalized and pruned with the primitives' bounds, read as
 * a sum of partial products with each primitive's convexity.
 *
 * Layer: advgl_io (uses scene files and the CSG trees of advgl_geom; no GL). The GL side is
 * advgl/csg_gl.h: hand it meshes[], colors[] and partials.
 */
#ifndef ADVGL_SCENE_CSG_H
#define ADVGL_SCENE_CSG_H

#include <advgl/csg.h>
#include <advgl/scene.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct adv_scene_csg {
    adv_csg_tree tree; /* normalized and pruned */
    adv_csg_sop sop;
    adv_csg_partials partials;
    size_t shape_count;       /* the scene's primitives, plus one with a clip plane */
    const adv_mesh** meshes;  /* per shape; the last is clip_mesh when clipping */
    const float (*colors)[4]; /* per shape; the clip shape has the cap colour */
    uint32_t* convexity;      /* per shape: the file's value, else adv_mesh_convexity */
    adv_box3* bounds;         /* per shape */
    adv_mesh clip_mesh;       /* the half-space (adv_solid_halfspace), empty without a clip */
    float cap_color[4];
} adv_scene_csg;

/*
 * Prepare scene s. expr: the expression to draw (NULL: the scene's "csg"; a scene without one
 * draws the union of all its primitives). clip_plane (NULL: none) keeps a*x+b*y+c*z+d >= 0 and
 * caps the cut in cap_color (NULL: a red 0.8 0.15 0.1); cap pixels carry the id
 * primitive_count + 1. Errors (ADV_ERR_FORMAT, message naming the scene file): a bad
 * expression (the parser's message, labelled "SCENE: csg" or "--csg"), a primitive the
 * expression uses that is not a closed solid. *out is zeroed on failure.
 */
adv_result adv_scene_csg_build(adv_scene_csg* out, const adv_scene* s, const char* expr,
                               const float* clip_plane, const float* cap_color);
void adv_scene_csg_deinit(adv_scene_csg* c);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_SCENE_CSG_H */
