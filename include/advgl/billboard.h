/*
 * advgl/billboard.h -- billboards (course section 5.7, "Billboards"): a textured quad turned
 * to face the viewer, so that a flat cut-out (a tree, a cloud, a puff of smoke) stands in for
 * a solid object. The matrices are computed here from the view (the modelview of the world)
 * and the eye position it implies; advgl/alpha_trim_gl.h draws many of them in one instanced
 * draw; blended billboards are drawn back to front in the order adv_billboard_sort gives.
 *
 * Layer: advgl_geom (no GL).
 *
 * Conventions: column-major 4 x 4 matrices; view is world to eye space, rigid (a rotation and
 * a translation, as a look-at makes; the eye looks down its -z); the billboard is the quad
 * [0, 1] x [0, 1] at z = 0 of its object space (texture coordinates = x, y), placed so that
 * the quad point desc.pivot names lands on the centre. Each adv_billboard_matrix is the object to
 * world (model) matrix; its columns are right * width, up * height, the unit normal n (the
 * quad's +z, towards the viewer), and the translation. Kinds:
 *   SCREEN (screen-aligned, 5.7's first kind): right, up and n are the view's own x, y and z
 *     axes in world space (the rows of its rotation), so view * model has an identity
 *     rotation: the quad lies parallel to the screen whatever the eye position, and rotates
 *     with the camera's roll. For particles and labels.
 *   CYLINDRICAL (axis-aligned): up = the unit axis (desc.axis, default world +y); n = the
 *     direction from the centre to the eye with its component along the axis removed,
 *     normalised: the quad turns about the axis only, towards the eye's projection onto the
 *     axis' perpendicular plane through the centre, and stays upright (its up is the axis).
 *     For trees, which must not tilt back when seen from above.
 *   SPHERICAL (world-oriented): n = the unit direction from the centre to the eye; up = the
 *     axis with its component along n removed, normalised (the quad's top points as nearly
 *     along the axis as it can), right = up x n horizontal (perpendicular to the axis). For
 *     clouds and smoke. right x up = n for every kind (a right-handed frame, det > 0).
 * Degenerate views, when the eye is on the axis (CYLINDRICAL) or the direction to it is along
 * the axis (SPHERICAL), take the missing direction from the view's own axes (the screen's up
 * projected onto the perpendicular plane, else its back axis), so the matrix is always a
 * valid frame.
 *
 * Sources: the course, section 5.7; Akenine-Moller, Haines and Hoffman, "Real-Time Rendering",
 * 4th ed., 13.6 ("Billboarding").
 */
#ifndef ADVGL_BILLBOARD_H
#define ADVGL_BILLBOARD_H

#include <advgl/core.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum adv_billboard_kind {
    ADV_BILLBOARD_SCREEN = 0,  /* default: parallel to the screen */
    ADV_BILLBOARD_CYLINDRICAL, /* turns about desc.axis towards the eye (trees) */
    ADV_BILLBOARD_SPHERICAL,   /* faces the eye, top towards desc.axis (clouds) */
    ADV_BILLBOARD_KIND_COUNT
} adv_billboard_kind;

typedef enum adv_billboard_pivot {
    ADV_BILLBOARD_PIVOT_CENTER = 0, /* default: the quad's middle (1/2, 1/2) */
    ADV_BILLBOARD_PIVOT_BOTTOM      /* the middle of its bottom edge (1/2, 0): a tree's foot */
} adv_billboard_pivot;

typedef struct adv_billboard_desc {
    adv_billboard_kind kind; /* default ADV_BILLBOARD_SCREEN */
    float axis[3];           /* the world's up (CYLINDRICAL's axis), any length; default (all
                                zero) +y */
    float width, height;     /* world units; default (0) 1 */
    adv_billboard_pivot pivot; /* the quad point placed at the centre; default its middle */
} adv_billboard_desc;

/* The eye position in world space of the rigid view (the inverse's translation, -R^T t). */
void adv_billboard_eye(float eye[3], const float view[16]);

/* out = the model matrix of a billboard at center (world) for view (see above); desc may be
 * NULL (screen-aligned, unit size, centred). */
void adv_billboard_matrix(float out[16], const float view[16], const float center[3],
                          const adv_billboard_desc* desc);

/* dst[16 i ..] = adv_billboard_matrix for centers[3 i ..], i < count (instanced drawing). */
void adv_billboard_matrices(float* dst, const float* centers, size_t count, const float view[16],
                            const adv_billboard_desc* desc);

/* order[0 .. count) = the indices of centers (3 floats each) back to front for view: by their
 * eye-space depth -z, farthest first; equal depths keep their index order (stable). The
 * order for blended billboards (opaque and alpha-tested ones need none). Scratch through
 * allocator (NULL: malloc), freed before return; ADV_ERR_OUT_OF_MEMORY (logged; order
 * unchanged). */
adv_result adv_billboard_sort(uint32_t* order, const float* centers, size_t count,
                              const float view[16], const adv_allocator* allocator);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_BILLBOARD_H */
