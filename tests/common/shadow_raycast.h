/*
 * shadow_raycast.h -- an independent CPU reference for shadows (course 9.4): per pixel, the
 * fraction of a light that is blocked at the visible surface point. The ground truth that
 * the GL shadow techniques (projection, volumes, maps, soft) and `advgl render --mask` are
 * scored against, and the scorer.
 *
 * Like csg_raycast.h (whose exact shapes it shares, csg_raycast_shape.h) it uses neither GL
 * nor the primitives' triangle meshes: rays meet the exact unit shapes (box, sphere,
 * cylinder, cone, torus; "mesh" primitives are refused) placed by their transforms.
 *
 * Method, per pixel centre (x + 0.5, y + 0.5), row 0 the top of the picture:
 *   1. The visible point: the pixel's ray (t = 0 near plane, t = 1 far plane, as csg_raycast)
 *      against every primitive; the nearest start of a piece of solid with 0 < t <= 1. The
 *      surface is the UNION of all primitives: the scene's "csg" expression is ignored (the
 *      renderer draws every solid). The eye is meant to be outside every solid (as in the
 *      scenes); a solid the near plane cuts shows what lies behind it. No point: mask 0,
 *      id 0 (background).
 *   2. Its outward normal n, that of the exact shape (csg_raycast_shape_normal).
 *   3. The light (adv_scene_file_light), world space [x, y, z, w]: w = 0 a directional light
 *      towards (x, y, z); w != 0 a point light at (x, y, z) / w, of radius r >= 0, maybe a
 *      spot. A light sample at s is blocked when n . (s - p) <= 0 (the surface faces away
 *      from it), when p is outside the spot's cone seen from s (the angle between
 *      spot_direction and p - s exceeds spot_cutoff), or when the segment from the shadow
 *      ray's origin to s (for w = 0, the ray towards the light, to infinity) passes through
 *      any primitive that casts shadows. The first two are "the light cannot reach the
 *      point", which is what the GL techniques' visibility of the light means (a sphere's far
 *      side is blocked, by itself; so is the ground outside a spot's cone). The shadow ray
 *      starts at p + e n, e = 1e-6 times the diagonal of scene->bounds, so it leaves the
 *      point's own surface. Colours and attenuation play no part.
 *   4. r = 0: one sample, the light itself; mask 0 or 1. r > 0: the spherical light seen as
 *      a disc of radius r centred on the light and facing the shadow ray's origin, sampled
 *      at `light_samples` points of a Vogel (sunflower) spiral: sample i of n at radius
 *      r sqrt((i + 0.5) / n), angle i * 137.508 degrees (equal-area, deterministic); the
 *      mask is the blocked share of the samples. Pixels whose whole light cone misses every
 *      caster's bounding sphere are not sampled for occlusion (exact, not an estimate).
 * All arithmetic is in double; the images are float.
 */
#ifndef SHADOW_RAYCAST_H
#define SHADOW_RAYCAST_H

#include <advgl/image.h>
#include <advgl/scene.h>

typedef struct shadow_raycast_desc {
    int width, height; /* picture size in pixels, >= 1 */
    const float* view; /* column-major view matrix; NULL (with proj NULL): the scene camera's */
    const float* proj; /* column-major projection; NULL: adv_scene_camera_matrices(&scene->camera,
                          width / height) */
    const adv_scene_file_light* light; /* its position, radius and spot are used; NULL:
                                          &scene->lights[0] (a radius > 0 needs w != 0:
                                          ADV_ERR_INVALID_ARGUMENT) */
    int light_samples;                 /* disc samples when the radius is > 0; 0: 256 */
    const uint32_t* no_shadow;         /* primitives (0-based) that cast no shadow (they are still
                                     seen and receive shadows); may be NULL */
    size_t no_shadow_count;
} shadow_raycast_desc;

/*
 * Ray-cast the shadow mask of the scene's light into
 *   mask: 1-channel F32, the blocked fraction of the light at each pixel's visible point,
 *         0 lit .. 1 fully in shadow, 0 for the background (the format `advgl render --mask`
 *         writes, divided by 255);
 *   ids:  1-channel F32, the 1-based index of the primitive seen divided by 65535, 0 none:
 *         csg_raycast's format (csg_raycast_id_at reads it), for the scorer's silhouettes.
 * Either may be NULL; each given one is initialised here (adv_image_deinit it), zeroed on
 * failure. Errors (one message each): ADV_ERR_UNSUPPORTED for a "mesh" primitive,
 * ADV_ERR_INVALID_ARGUMENT for a singular primitive transform or proj * view, a radius on a
 * directional light, a no_shadow index out of range; ADV_ERR_LIMIT beyond 65535
 * primitives; ADV_ERR_OUT_OF_MEMORY.
 */
adv_result shadow_raycast(adv_image* mask, adv_image* ids, const adv_scene* scene,
                          const shadow_raycast_desc* d);

/* The blocked fraction at one world point p of a surface with outward unit normal n, exactly
 * as step 3 and 4 compute it for a pixel's point (d's size and camera are not used). For
 * tests that probe a profile along a line. shadow_raycast's errors. */
adv_result shadow_raycast_point(double* blocked, const adv_scene* scene,
                                const shadow_raycast_desc* d, const double p[3], const double n[3]);

/* The light samples, for peers that must sample the same light (bench/bench_shadows_embree):
 * the unit-disc points of the Vogel spiral (uv[i] for i < n), and the frame (e1, e2) of the
 * disc centred on c facing the point p; sample i is c + r (uv[i][0] e1 + uv[i][1] e2). */
void shadow_raycast_disc_pattern(double (*uv)[2], int n);
void shadow_raycast_disc_frame(double e1[3], double e2[3], const double c[3], const double p[3]);

/* ---- scoring a mask against the reference ------------------------------------------------- */

enum { SHADOW_RAYCAST_MISMATCHES = 8 };

typedef struct shadow_raycast_mismatch {
    uint32_t x, y;
    float ref, mask;
} shadow_raycast_mismatch;

typedef struct shadow_raycast_score {
    size_t pixels;         /* width * height */
    size_t away;           /* pixels away from the shapes' silhouettes (penumbrae included) */
    size_t considered;     /* of those, the ones also away from the reference's shadow
                               boundaries: the pixels classified */
    size_t agree;          /* considered pixels whose class (blocked: value > 0.5) is the
                               reference's */
    size_t blocked;        /* considered pixels the reference calls blocked */
    double agree_fraction; /* agree / considered; 0 when nothing was considered */
    double mean_abs_diff;  /* mean |mask - ref| over the `away` pixels (soft masks) */
    double max_abs_diff;   /* largest |mask - ref| over them */
    size_t mismatch_count; /* disagreeing considered pixels recorded below (the first ones in
                               row order) */
    shadow_raycast_mismatch mismatches[SHADOW_RAYCAST_MISMATCHES];
} shadow_raycast_score;

/*
 * Score `mask` against the reference `ref` (shadow_raycast's mask) of the same size; either
 * may be U8 (an `advgl render --mask` PNG read with adv_png_read: value / 255) or F32, one
 * channel, read through adv_image_get. A pixel is "away" when every reference id (ids_ref,
 * shadow_raycast's ids) within Chebyshev distance silhouette_margin of it equals its own
 * (silhouettes and seams, where a mesh and the exact shape legitimately differ, are left
 * out; ids_ref NULL: every pixel is away), and "considered" when besides every reference
 * mask value within boundary_margin is on its side of 0.5 (hard-shadow edges and
 * terminators, where a tessellated caster's shadow legitimately moves, are left out;
 * margin 0: none is). Both margins >= 0.
 */
void shadow_raycast_compare(shadow_raycast_score* out, const adv_image* ref,
                            const adv_image* ids_ref, const adv_image* mask, int silhouette_margin,
                            int boundary_margin);
/* The same over the pixels whose reference id (ids_ref, required) is only_id alone (a
 * receiver's pixels, for a technique that shadows nothing else); only_id < 0: every pixel. */
void shadow_raycast_compare_on(shadow_raycast_score* out, const adv_image* ref,
                               const adv_image* ids_ref, const adv_image* mask,
                               int silhouette_margin, int boundary_margin, long only_id);

/* Write a mask as an 8-bit grey PNG (value * 255 rounded), the format of `advgl render
 * --mask`, for failure pictures. adv_png_write's errors. */
adv_result shadow_raycast_write_mask_png(const char* path, const adv_image* mask);

#endif /* SHADOW_RAYCAST_H */
