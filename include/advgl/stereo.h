/*
 * advgl/stereo.h -- the two eyes' viewing and projection matrices of a stereo rig measured in
 * physical units (course 4.1, "Stereo Viewing", Figure 16).
 *
 * Layer: advgl_geom (core, cglm, libm; no GL).
 *
 * The technique, as the course explains it:
 *   1. Measure everything in one unit (metres, inches: any): the size of the viewing area on
 *      the screen, the viewer's distance to it, the interocular distance (IOD) and the fusion
 *      distance, where the two lines of sight converge. Objects at the fusion distance appear
 *      on the glass, farther ones behind it, nearer ones in front. Keep this screen set-up
 *      apart from the rest of the program (here: one adv_stereo_desc), so it ports to other
 *      screens.
 *   2. The viewer sits halfway between the eyes, at the origin of viewer space (after the
 *      viewing transform, gluLookAt or the like), looking down -z with +y up. The eyes are at
 *      (-IOD/2, 0, 0) and (+IOD/2, 0, 0).
 *   3. Correct method: translate each eye by its offset along x and give it an off-axis
 *      (asymmetric) glFrustum whose window at the fusion distance is the same rectangle for
 *      both eyes. Points on the fusion plane then land on the same pixel in both images, and
 *      no point has vertical parallax.
 *   4. The course's "less correct" method, toe-in: translate each eye the same way, then rotate
 *      it towards the centreline by atan((IOD/2) / fusion) (the course writes the complement,
 *      arctan(fusion / (IOD/2)), the angle from the baseline), and keep the symmetric
 *      frustum. The two image planes are no longer parallel: only the fusion point on the axis
 *      lands on one pixel, and points off the axes get vertical parallax, worst in the
 *      corners.
 *   5. The matrix order (course 4.1.2): modelview = eye.view * viewing * modeling, that is
 *      the eye transform is applied to the modelview first, then the viewing, then the
 *      modeling transforms; draw, then repeat for the other eye.
 *
 * Frusta. With W x H the viewing area, D the viewer distance, F the fusion distance, n the
 * near plane and x0 = -IOD/2 (left) or +IOD/2 (right) the eye's offset:
 *   - The field of view is the one the physical screen subtends at the viewer: at distance D
 *     the window is W x H, so at the fusion distance it is Wf x Hf = W F / D x H F / D.
 *   - Correct: the eye at x0 sees the fusion window [-Wf/2, Wf/2] x [-Hf/2, Hf/2] at distance
 *     F, which is [-Wf/2 - x0, Wf/2 - x0] relative to it. Scaled by n / F to the near plane:
 *         left   = -W n / (2 D) - x0 n / F      right = W n / (2 D) - x0 n / F
 *         bottom = -H n / (2 D)                 top   = H n / (2 D)
 *   - Toe-in: the symmetric frustum left = -W n / (2 D), right = W n / (2 D), bottom and top
 *     as above, with view = gluLookAt(eye (x0, 0, 0), centre (0, 0, -F), up (0, 1, 0)).
 *
 * Parallax (the correct method). A point at distance d along -z (any x, y) seen from the eye
 * at x0 crosses the fusion plane at x_f = x0 + (x - x0) F / d. The right image's x minus the
 * left image's is then, on the fusion plane,
 *         x_f(+IOD/2) - x_f(-IOD/2) = IOD - IOD F / d = IOD (d - F) / d,
 * and the fusion window (Wf wide) is shown across the screen (W wide), a scale of W / Wf =
 * D / F, so the screen parallax is
 *
 *         p(d) = IOD (d - F) / d * D / F        (in the units of the desc)
 *         p_pixels(d) = p(d) * viewport_width_pixels / W
 *
 * p is 0 at the fusion distance, positive (uncrossed, behind the glass) beyond it, tending to
 * IOD D / F at infinity, and negative (crossed, in front of the glass) nearer than F. With
 * F = D the reproduction is orthostereoscopic: the depth the viewer fuses, D IOD / (IOD - p),
 * is d itself. The vertical parallax is 0.
 *
 * Errors: adv_stereo_eye_compute and adv_stereo_parallax return ADV_ERR_INVALID_ARGUMENT,
 * log one message naming the field and its value, and leave the outputs untouched when a
 * length is not finite or not > 0, znear >= zfar, or the method or eye is out of range;
 * adv_stereo_parallax also when distance is not finite or not > 0. NULL pointers are
 * ADV_ASSERT.
 *
 * Sources: the course notes, 4.1.1 and 4.1.2; Paul Bourke, "Calculating Stereo Pairs" (the
 * off-axis frustum and the toe-in comparison); glFrustum and gluLookAt as in
 * advgl/matrix_stack.h, whose builders compute the matrices.
 */
#ifndef ADVGL_STEREO_H
#define ADVGL_STEREO_H

#include <advgl/core.h>
#include <cglm/cglm.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum adv_stereo_method {
    ADV_STEREO_CORRECT = 0, /* default: eye translation plus off-axis frustum */
    ADV_STEREO_TOE_IN,      /* the course's "less correct" rotation, for comparison */
    ADV_STEREO_METHOD_COUNT
} adv_stereo_method;

typedef enum adv_stereo_eye {
    ADV_STEREO_LEFT = 0,
    ADV_STEREO_RIGHT,
    ADV_STEREO_EYE_COUNT
} adv_stereo_eye;

/* The rig. Every length is in the same unit and required (no defaults): finite and > 0. */
typedef struct adv_stereo_desc {
    double screen_width;      /* width of the viewing area (the viewport) on the screen */
    double screen_height;     /* its height; screen_width / screen_height should be the
                                viewport's aspect ratio, or the image is stretched */
    double viewer_distance;   /* from the viewer (midway between the eyes) to the screen */
    double iod;               /* interocular distance */
    double fusion_distance;   /* scene distance that appears on the screen plane */
    double znear, zfar;       /* clip plane distances, 0 < znear < zfar */
    adv_stereo_method method; /* default ADV_STEREO_CORRECT */
} adv_stereo_desc;

/* One eye's set-up. */
typedef struct adv_stereo_view {
    mat4 view;             /* eye from viewer space: modelview = view * viewing * modeling */
    mat4 projection;       /* glFrustum(left, right, bottom, top, znear, zfar) */
    double eye_x;          /* the eye's offset along the viewer's x: -iod/2 left, +iod/2 right */
    double toe_in_degrees; /* how far the eye turns towards the centreline (the left eye to
                              +x, the right to -x): atan((iod/2) / fusion) for toe-in, 0 for
                              the correct method */
    double left, right, bottom, top; /* the frustum's window at znear */
} adv_stereo_view;

/* *out = the matrices of one eye (formulas above). */
adv_result adv_stereo_eye_compute(adv_stereo_view* out, adv_stereo_eye eye,
                                  const adv_stereo_desc* desc);

/* *parallax = p(distance) = iod (distance - fusion) / distance * viewer_distance / fusion:
 * the screen parallax (right image minus left, along x, in the desc's unit) of a point at
 * that distance from the viewer under the correct method. Multiply by
 * viewport_width_pixels / screen_width for pixels. The method field is not used. */
adv_result adv_stereo_parallax(const adv_stereo_desc* desc, double distance, double* parallax);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_STEREO_H */
