/*
 * csg_raycast.h -- an independent CPU ray caster over analytic CSG: the ground truth that the
 * stencil CSG tests (course 3.6) and the benchmark compare adv_csg_render against.
 *
 * It uses neither GL nor the primitives' triangle meshes: every pixel's ray is intersected
 * with the exact unit shapes of advgl/solids.h (object space)
 *     box       [-1, 1]^3
 *     sphere    radius 1 at the origin
 *     cylinder  radius 1 around z, z in [-0.5, 0.5], capped
 *     cone      base radius 1 at z = -0.5 (capped), apex (0, 0, 0.5)
 *     torus     around z in the plane z = 0, tube centre at `major` from the axis, radius `minor`
 * placed by each primitive's object-to-world transform. Shape "mesh" is not supported.
 *
 * Method, per pixel centre (x + 0.5, y + 0.5) (row 0 is the top of the picture):
 *   1. Unproject the NDC points z = -1 and z = +1 through inverse(proj * view): the ray
 *      o + t d, t = 0 on the near plane and t = 1 on the far plane (perspective and ortho).
 *   2. For each primitive whose screen rectangle and world box the ray meets, transform the
 *      ray into object space (inverse transform) and compute the sorted, disjoint intervals
 *      [t0, t1] where the whole line is inside the shape (box: slabs; sphere: quadratic;
 *      cylinder and cone: quadratic side intersected with the cap slab; torus: the quartic's
 *      sign changes, isolated between the roots of its derivatives and refined by Newton's
 *      method kept inside each bracket, so rays through the hole get both intervals).
 *   3. Combine the intervals by the CSG tree (union, intersection, difference of interval
 *      lists, zero-length pieces dropped), every endpoint remembering the primitive whose
 *      surface produced it (a subtracted primitive's surface is that primitive's).
 *   4. The visible surface is the first interval start with t > 0 (strictly beyond the near
 *      plane). A piece of the solid that the near plane cuts (t0 <= 0 < t1) shows nothing,
 *      its exit being no entry: the pixel shows what lies behind it, as stencil CSG with
 *      clipping and no caps does. Starts beyond the far plane (t > 1) are "none".
 * All arithmetic is in double; images are stored as float.
 */
#ifndef CSG_RAYCAST_H
#define CSG_RAYCAST_H

#include <advgl/image.h>
#include <advgl/scene.h>

typedef struct csg_raycast_desc {
    int width, height; /* picture size in pixels, >= 1 */
    const float* view; /* column-major view matrix; NULL (with proj NULL): the scene camera's */
    const float* proj; /* column-major projection; NULL: adv_scene_camera_matrices(&scene->camera,
                           width / height) */
} csg_raycast_desc;

/*
 * Ray-cast the solid `expr` (over the scene's primitive names; NULL: scene->csg, and when the
 * scene has none either, the union of all primitives) into
 *   ids:   1-channel F32, the 1-based index of the primitive seen divided by 65535, 0 none --
 *          exactly the format of adv_csg_read_ids (advgl/csg_gl.h);
 *   depth: 1-channel F32 window depth (ndc_z + 1) / 2 of the visible point, 1 where none.
 * Either output may be NULL; each given one is initialised here (adv_image_deinit it), and
 * zeroed on failure. Errors (one message each): ADV_ERR_FORMAT for an expression that does
 * not parse (the parser's message), ADV_ERR_UNSUPPORTED when the solid uses a "mesh"
 * primitive (naming it), ADV_ERR_INVALID_ARGUMENT for a singular primitive transform or a
 * singular proj * view, ADV_ERR_LIMIT for a scene of more than 65535 primitives (ids could not
 * hold them), ADV_ERR_OUT_OF_MEMORY. Cost: only primitives whose screen rectangle holds the
 * pixel and whose world box the ray meets are intersected, and subtrees whose rectangle
 * misses the pixel are skipped (256 x 256 over 300 scattered primitives: under 0.1 s).
 */
adv_result csg_raycast(const adv_scene* scene, const char* expr, const csg_raycast_desc* d,
                       adv_image* ids, adv_image* depth);

/* The ray of pixel (x, y) as csg_raycast shoots it (world space; t = 0 near, t = 1 far), for
 * tests that need to know exactly where a pixel looks. False when proj * view is singular. */
bool csg_raycast_pixel_ray(const float view[16], const float proj[16], int width, int height,
                           double x, double y, double origin[3], double dir[3]);

/* ---- comparing a rendering against the reference ------------------------------------------ */

enum { CSG_RAYCAST_MISMATCHES = 8 };

typedef struct csg_raycast_mismatch {
    uint32_t x, y;
    long ref_id, id;        /* 1-based primitive indices, 0 none */
    float ref_depth, depth; /* 1 when no depth image was given */
} csg_raycast_mismatch;

typedef struct csg_raycast_score {
    size_t considered;     /* pixels away from silhouettes (see csg_raycast_compare) */
    size_t id_match;       /* of those, the ones whose id equals the reference's */
    size_t depth_match;    /* of the id matches, those with |depth - ref| <= depth_tol */
    double id_fraction;    /* id_match / considered; 0 when nothing was considered */
    double depth_fraction; /* depth_match / id_match; 0 when no id matched */
    size_t mismatch_count; /* mismatches recorded in `mismatches` (id or depth; the first ones
                              in row order) */
    csg_raycast_mismatch mismatches[CSG_RAYCAST_MISMATCHES];
} csg_raycast_score;

/*
 * Score `ids` / `depth` against the reference `ids_ref` / `depth_ref` (all the same size, in
 * csg_raycast's formats). A pixel is considered when every reference pixel within Chebyshev
 * distance `margin` of it (inside the image) has the same id as it: silhouettes and the
 * seams between primitives, where a mesh and the exact shape legitimately differ, are left
 * out. Depth images may both be NULL (then every id match is a depth match).
 */
void csg_raycast_compare(const adv_image* ids_ref, const adv_image* depth_ref, const adv_image* ids,
                         const adv_image* depth, int margin, float depth_tol,
                         csg_raycast_score* out);

/* The primitive index stored in an id image's pixel (lroundf(v * 65535)): 1-based, 0 none. */
long csg_raycast_id_at(const adv_image* ids, uint32_t x, uint32_t y);

/* Write an id image as an RGB PNG for failure pictures: each id a distinct hashed colour,
 * 0 black. adv_png_write's errors. */
adv_result csg_raycast_write_ids_png(const char* path, const adv_image* ids);

#endif /* CSG_RAYCAST_H */
