/*
 * advgl/decal.h -- decals: drawing polygons that lie on another polygon (a stripe on a road, a
 * label on a box) without z-fighting, by the course's two methods: the painter's algorithm with
 * depth and colour write masks (section 4.3.1, "Depth Buffering") and the stencil decal
 * (section 14.2, "Decaling with Stencil").
 *
 * Layer: advgl_gl. Requires a current GL 3.3 core context.
 *
 * The problem. A decal and the base polygon under it share a plane, but not their vertices:
 * rasterisation interpolates each one's depth from its own vertices with inexact arithmetic,
 * so at a given pixel the two depths differ by rounding, either way. Drawn plainly with
 * GL_LESS, the decal wins at some pixels and loses at others -- the base shows through it in a
 * speckled pattern (z-fighting) that moves with the view. No depth function fixes that; the
 * two methods below take the depth test out of the contest between base and decal while
 * keeping it against the rest of the scene.
 *
 * The caller supplies two callbacks: draw_base draws the base polygon (or any surface the
 * decals lie on), draw_decals draws every decal on it. Each callback is called with the state
 * a step below sets and must draw with it: it binds its own program, VAO and textures, and
 * leaves the depth, stencil and colour-mask state alone. The base is drawn two or three times,
 * so its drawing must be repeatable (the same fragments each time).
 *
 * ADV_DECAL_STENCIL (course 14.2), using one stencil bit (desc->stencil_bit):
 *   1. The base with the depth test on (the caller's depth function) and depth writes on; the
 *      stencil test passes always and replaces the bit with 1 where the base's fragment passes
 *      the depth test: the bit marks the pixels where the base is visible.
 *   2. The decals with the depth test off (so nothing is written to depth), where the bit is 1:
 *      exactly on the visible base, whatever their own depth, so nothing in front of the base
 *      is overdrawn and nothing of the base shows through.
 *   3. The base once more with colour and depth writes off and the depth test off, writing 0
 *      into the bit: the bit is clear again wherever it was set (the course clears the stencil
 *      buffer; this clears only the bit, only there).
 * A decal reaching past the base is clipped to it.
 *
 * ADV_DECAL_PAINTER (course 4.3.1), no stencil; the decals must lie within the base:
 *   1. The base with the depth test on and depth writes off: it is depth tested against the
 *      scene but leaves no depth of its own.
 *   2. The decals the same way: depth tested against the scene only, so they cover the base
 *      (drawn after it: the painter's algorithm) and stay hidden behind nearer geometry.
 *   3. The base again with depth writes on and colour writes off: its depth goes into the
 *      depth buffer, as if it had been drawn normally.
 *   4. Colour writes back on.
 * A decal reaching past the base is drawn there too, over whatever lies behind (the method's
 * limit: nothing marks where the base is).
 *
 * ADV_DECAL_PLAIN: no technique, the comparison: the base, then the decals, with the depth
 * state as the caller left it (with GL_LESS the decals z-fight with the base).
 *
 * After either method the depth buffer holds the base's depth (not the decals'), so what is
 * drawn later is depth tested against the base, as if the decals were painted on it.
 *
 * Sources: the course notes, sections 4.3.1 and 14.2; the OpenGL Programming Guide (2nd ed.),
 * chapter 10, "Stencil Test" (decaling).
 */
#ifndef ADVGL_DECAL_H
#define ADVGL_DECAL_H

#include <advgl/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum adv_decal_method {
    ADV_DECAL_STENCIL = 0, /* default: course 14.2 */
    ADV_DECAL_PAINTER,     /* course 4.3.1: depth and colour masks, no stencil */
    ADV_DECAL_PLAIN,       /* no technique (the z-fighting comparison) */
    ADV_DECAL_METHOD_COUNT
} adv_decal_method;

typedef struct adv_decal_desc {
    void (*draw_base)(void* user);   /* required: draw the base polygon(s) */
    void (*draw_decals)(void* user); /* required: draw the decals lying on the base */
    void* user;                      /* passed to both */
    adv_decal_method method;         /* default ADV_DECAL_STENCIL */
    unsigned stencil_bit;            /* ADV_DECAL_STENCIL: the one bit it uses, a power of two
                                        below 256 (ADV_ASSERT); default 0x80 */
} adv_decal_desc;

/* Draw the base and its decals into the bound draw framebuffer, within the current viewport
 * (and scissor box, when the scissor test is on), by desc->method (above).
 * Errors (logged, nothing drawn): ADV_ERR_INVALID_ARGUMENT for a method out of range, or, for
 * ADV_DECAL_STENCIL and ADV_DECAL_PAINTER, a draw framebuffer without a depth buffer, or, for
 * ADV_DECAL_STENCIL, without a stencil buffer; ADV_ERR_GL for an incomplete draw framebuffer.
 * Requires: the depth function the scene uses (GL_LESS or GL_LEQUAL, as the caller set it);
 *   for ADV_DECAL_STENCIL, the stencil bit clear (0) over the base's pixels.
 * Changes, and restores: GL_DEPTH_TEST (on during the steps that say so), the depth write
 *   mask, the colour write mask, GL_STENCIL_TEST and the stencil function, operations and
 *   write mask -- and, since the whole context state is saved around the call, whatever the
 *   callbacks change (texture unit 0 is active while they run).
 * Leaves: the colour buffer with the base and the decals; the depth buffer with the base's
 *   depth where it is visible (ADV_DECAL_PLAIN: whatever the caller's depth state wrote); the
 *   stencil buffer as it was (ADV_DECAL_STENCIL clears its bit again). No other state. */
adv_result adv_decal_draw(const adv_decal_desc* desc);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_DECAL_H */
