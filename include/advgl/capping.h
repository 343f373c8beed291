/*
 * advgl/capping.h -- capping clipped solids with the stencil buffer (course section 3.5).
 *
 * Layer: advgl_gl. Requires a current GL 3.3 core context for every function here.
 *
 * A user clip plane cuts a solid open: without help the viewer looks through the cut into
 * the hollow inside of the surface. Capping closes the cut with a polygon lying in the plane,
 * trimmed by the stencil buffer to exactly where the plane is inside the solid. adv_capping
 * draws a set of closed solids cut by one plane (keeping a x + b y + c z + d >= 0, in world
 * space) with their caps, into the bound framebuffer:
 *   1. The solids, clipped (gl_ClipDistance[0]) and lit by the classic pipeline, both faces:
 *      the outside with the solid's material, back faces -- the inner walls seen through
 *      the cut where no cap covers them -- with its inner material (two-sided lighting).
 *      Depth test and depth writes on.
 *   2. For each solid, one stencil bit: colour and depth writes off, depth test off, the
 *      clipped solid drawn with both faces and glStencilOp(KEEP, KEEP, INVERT) on that bit.
 *      The bit is then the parity of the clipped surfaces along each pixel's line of sight,
 *      which is 1 exactly where the plane point seen at the pixel lies inside the solid.
 *   3. The cap polygon (the plane inside the view volume) drawn with the cap material,
 *      depth test and writes on, where any solid's bit is set (glStencilFunc(NOTEQUAL, 0,
 *      bits)): it shows wherever no nearer geometry -- a part of a solid on the near side of
 *      the plane, or anything the caller drew before -- hides it.
 *
 * Why the parity in 2 is the course's count: the course draws the capping polygon into a
 * cleared depth buffer and then, with the unclipped model, increments the stencil on front
 * faces and decrements it on back faces that are in front of the polygon: the count is the
 * number of solids enclosing the plane point P, walking from the eye to P. Here the clipped
 * surfaces are those on the kept side of the plane, and the kept part of the line of sight is
 * a ray from P to the outside (towards the eye when the eye is on the kept side, away from it
 * otherwise): every surface it crosses enters or leaves the solid, so the number of crossings
 * is odd exactly when P is inside. Counting +1 and -1 or toggling one bit agree modulo 2,
 * because +1 = -1 (mod 2); INVERT needs no depth buffer contents (the caller's depth survives,
 * and the cap is depth tested against it), works with the eye on either side of the plane,
 * never saturates (a concave or shelled solid of any depth complexity works, where the
 * count is limited by the stencil's maximum), and leaves the other seven bits to other solids.
 *
 * Solids must be closed and watertight (advgl/solids.h makes such meshes; an open seam
 * would leave a line of wrong parity), with their vertices counter-clockwise seen from
 * outside. A shelled solid (a hollow ball: an outer and an inner sphere) is several entries
 * of which the later ones set joins_previous, so that all its surfaces toggle one bit.
 * Parity needs no orientation, so an inner shell may be the ordinary outward mesh: the
 * cavity's walls are then its back faces, so give that entry inner = the outside material
 * (two-sided lighting turns their normals towards the cavity). (A point reflection,
 * scale(-r), does not turn a sphere inside out for lighting: it reverses the winding but maps
 * each outward normal to the outward normal at the antipode.) Separate solids get
 * separate bits, so overlapping solids show the cap of their union. With more solids than
 * stencil bits, steps 2 and 3 repeat for each batch of as many solids as there are bits.
 *
 * Limits (the course's too): the eye must be outside every solid, and no solid may cross
 * the near or far plane, or the parity is wrong at those pixels.
 *
 * Sources: the course, section 3.5 ("Capping Clipped Solids with the Stencil Buffer") and
 * section 14 (stencil techniques); Rossignac, Megahed and Schneider, "Interactive inspection
 * of solids: cross-sections and interferences", SIGGRAPH 1992.
 */
#ifndef ADVGL_CAPPING_H
#define ADVGL_CAPPING_H

#include <advgl/classic.h>
#include <advgl/gl.h>
#include <advgl/materials.h>
#include <cglm/cglm.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct adv_capping_solid {
    const adv_gl_mesh* mesh;      /* required: a closed triangle mesh with normals */
    mat4 model;                   /* object to world; a zeroed matrix is not the identity:
                                     set it (GLM_MAT4_IDENTITY_INIT) */
    const adv_material* material; /* the outside; NULL: adv_material_default() */
    const adv_material* inner;    /* back faces (inside walls seen through the cut where no
                                     cap covers them); NULL: material */
    bool joins_previous;          /* a further shell of the previous entry's solid: toggles
                                     its stencil bit (false for the first entry) */
} adv_capping_solid;

typedef struct adv_capping_desc {
    const adv_capping_solid* solids;   /* required */
    size_t solid_count;                /* required, >= 1 */
    mat4 view, proj;                   /* required: world to eye, eye to clip */
    float plane[4];                    /* required: world plane (a, b, c, d), keeping
                                     a x + b y + c z + d >= 0; (a, b, c) need not be unit
                                     length but must not be zero */
    const adv_material* cap;           /* the caps; NULL: adv_material_default() */
    const adv_classic_state* lighting; /* optional: its lights (eye space, as
                                     adv_classic_set_light_position stores them), light-model
                                     ambient, local viewer and per-vertex/per-fragment
                                     evaluation are used, the rest ignored; NULL: GL's
                                     defaults with light 0 on (white, from the eye's +z) */
    bool no_caps;                      /* draw only step 1: the cut without capping */
} adv_capping_desc;

typedef struct adv_capping {
    adv_classic classic; /* draws every pass */
    adv_gl_mesh square;  /* the cap polygon: the unit square, placed on the plane */
} adv_capping;

/* Create the cap polygon's mesh. The classic shaders compile on first draw.
 * Changes, and restores: what adv_gl_mesh_init changes. Leaves: nothing. *c is zeroed on
 * failure. */
adv_result adv_capping_init(adv_capping* c);
/* Safe on a zeroed struct and after a failed init; leaves *c zeroed. */
void adv_capping_deinit(adv_capping* c);

/* Draw the clipped solids and their caps into the bound draw framebuffer, within the
 * current viewport (and scissor box, when the scissor test is on). Nothing is cleared but
 * the stencil bits used.
 * Errors (logged, nothing drawn): ADV_ERR_INVALID_ARGUMENT for a plane with a zero or
 * non-finite normal, or a draw framebuffer without a depth buffer or (unless no_caps)
 * without stencil bits; ADV_ERR_GL for an incomplete draw framebuffer. ADV_ERR_SHADER when a
 * classic variant fails to compile (a bug in advgl; what was drawn before it stays).
 * Requires: glFrontFace(GL_CCW), glPolygonMode GL_FILL, GL_RASTERIZER_DISCARD off, and the
 *   caller's blend state, polygon offset and depth range as they should apply (they apply to
 *   steps 1 and 3, as to any draw).
 * Changes, and restores (the whole state advgl's mechanism saves, src/gl/internal.h): the
 *   current program, VAO binding, texture units 0 and 1 and the active unit, the current
 *   generic attributes (adv_classic_draw); GL_DEPTH_TEST, the depth function and write mask;
 *   GL_STENCIL_TEST, the stencil functions, operations and write masks of both faces; the
 *   colour write masks; GL_CULL_FACE; GL_CLIP_DISTANCE0-7.
 * Leaves: the depth buffer with the visible solids and caps; the lowest k bits of the
 *   stencil buffer undefined, k = min(number of solids, stencil bits) where entries joined
 *   by joins_previous count as one solid (the other bits keep their values); the GL state
 *   as it was. */
adv_result adv_capping_draw(adv_capping* c, const adv_capping_desc* desc);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_CAPPING_H */
