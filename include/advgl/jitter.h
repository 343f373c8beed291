/*
 * advgl/jitter.h -- subpixel jitter tables and jittered projections, for accumulation
 * antialiasing and depth of field.
 *
 * Layer: advgl_geom (core, cglm, libm; no GL).
 *
 * Technique (the course's section 7.5, "Antialiasing with Accumulation Buffer"; 9.5 in the
 * 1999 and 2000 notes): render the scene n times, each time shifted by a different subpixel
 * offset, and average the images in the accumulation buffer.
 *   1. adv_jitter_table(n) gives the n offsets.
 *   2. For each offset, adv_jitter_frustum (or _perspective, _ortho) builds the projection
 *      shifted so that the image moves by exactly (pixdx, pixdy) pixels: it moves the
 *      window's left, right, bottom and top edges, as the course's accFrustum does.
 *   3. Draw, accumulate with weight 1/n, return.
 * Depth of field (a later module) uses the same functions with an eye offset: the eye moves
 * by (eyedx, eyedy) and the frustum is sheared so the plane at distance focus stays fixed.
 *
 * The tables are those of the OpenGL Programming Guide (the Red Book), chapter 10, table
 * 10-5 "Sample Jittering Values", for 2, 3, 4, 5, 6, 8, 9, 12 and 16 samples. The Red Book
 * gives them as positions in [0, 1] from the pixel's lower left corner; here they are offsets
 * from the pixel centre (the published value minus 0.5), re-centred where the published
 * decimals have a mean that is not zero (see jitter.c). accFrustum and accPerspective are in
 * the Red Book's accpersp.c and in the course.
 */
#ifndef ADVGL_JITTER_H
#define ADVGL_JITTER_H

#include <advgl/core.h>
#include <cglm/cglm.h>

#ifdef __cplusplus
extern "C" {
#endif

/* One sample: offset from the pixel centre, in pixels; |x|, |y| <= 0.5. */
typedef struct adv_jitter {
    float x, y;
} adv_jitter;

/* The table for samples = 2, 3, 4, 5, 6, 8, 9, 12 or 16; *count = samples. NULL (and
 * *count = 0) for any other count. count may be NULL. The table is static; do not free. */
const adv_jitter* adv_jitter_table(int samples, size_t* count);

/* How one pass is shifted. */
typedef struct adv_jitter_desc {
    int width, height;   /* viewport in pixels; required, > 0 */
    double pixdx, pixdy; /* image shift in pixels (an adv_jitter); default 0 */
    double eyedx, eyedy; /* eye shift in eye coordinates, for depth of field; default 0 */
    double focus;        /* distance from the eye to the plane that stays sharp; required
                              (> 0) when eyedx or eyedy is not 0, unused otherwise */
} adv_jitter_desc;

/* accFrustum: proj = glFrustum(left + dx, right + dx, bottom + dy, top + dy, znear, zfar) with
 *   dx = -(pixdx * (right - left) / width  + eyedx * znear / focus)
 *   dy = -(pixdy * (top - bottom) / height + eyedy * znear / focus).
 * eye_shift (may be NULL) receives the translation by (-eyedx, -eyedy, 0) that accFrustum
 * multiplies onto the modelview; apply it as modelview = eye_shift * view. With no eye
 * offset it is the identity. With all offsets 0, proj is exactly adv_matrix_frustum's. */
void adv_jitter_frustum(mat4 proj, mat4 eye_shift, double left, double right, double bottom,
                        double top, double znear, double zfar, const adv_jitter_desc* desc);

/* accPerspective: the frustum of gluPerspective (top = znear * tan(fovy / 2),
 * right = top * aspect), through adv_jitter_frustum. */
void adv_jitter_perspective(mat4 proj, mat4 eye_shift, double fovy_degrees, double aspect,
                            double znear, double zfar, const adv_jitter_desc* desc);

/* glOrtho shifted by (pixdx, pixdy) pixels the same way (the course's ortho_jitter, as a
 * shift of the box instead of a modelview translation). An orthographic view has no depth
 * of field: the eye offsets must be 0. */
void adv_jitter_ortho(mat4 proj, double left, double right, double bottom, double top, double znear,
                      double zfar, const adv_jitter_desc* desc);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_JITTER_H */
