/*
 * advgl/depth_precision.h -- window z against eye distance, and what a fixed-point depth
 * buffer can resolve (course 4.3, "The Z Coordinate and Perspective Projection", Figures 17
 * and 18).
 *
 * Layer: advgl_geom (core, libm; no GL).
 *
 * The technique, as the course explains it:
 *   1. After projection, perspective division and the glDepthRange mapping (here the default
 *      [0, 1]), a fragment's window z is a function of its distance d from the eye plane.
 *   2. Under glOrtho that function is linear. Under glFrustum / gluPerspective it is not: most
 *      of [0, 1] is spent close to the near plane, and the more so the larger far / near is.
 *   3. A B-bit depth buffer stores round(z_w * (2^B - 1)); the eye-space length that one stored
 *      value covers grows with d^2, so precision is fine near the viewer and poor far away.
 *      Moving the near plane out helps much more than pulling the far plane in.
 *
 * Derivation (perspective). With d = -z_e > 0 the distance of an eye-space point (x, y, z_e, 1)
 * from the eye plane, the glFrustum matrix's third and fourth rows (advgl/matrix_stack.h,
 * adv_matrix_frustum; course 20.1.1) give
 *     z_c = -(f + n) / (f - n) * z_e - 2 f n / (f - n)  =  ((f + n) d - 2 f n) / (f - n)
 *     w_c = -z_e = d
 * so z_ndc = z_c / w_c = (f + n) / (f - n) - 2 f n / ((f - n) d), and with depth range [0, 1],
 * z_w = (z_ndc + 1) / 2:
 *
 *     z_w(d) = f / (f - n) * (1 - n / d)            (0 at d = n, 1 at d = f)
 *     d(z_w) = f n / (f - z_w (f - n))              (its inverse)
 *
 * gluPerspective is the symmetric glFrustum with the same third and fourth rows, so it gives
 * the same z_w. Orthographic (glOrtho: z_ndc = (2 d - f - n) / (f - n)):
 *
 *     z_w(d) = (d - n) / (f - n),   d(z_w) = n + z_w (f - n)
 *
 * Resolution. Let N = 2^B - 1. The buffer stores k(d) = floor(z_w(d) N + 1/2), the GL
 * conversion of a [0, 1] float to B-bit fixed point (round to nearest). The distances that
 * store the same k form one step: window z in [(k - 1/2) / N, (k + 1/2) / N], cut to [0, 1]
 * (the frustum), mapped back through d(z_w). The resolution at d is that step's length in eye
 * space:
 *
 *     resolution(d) = d((k + 1/2) / N) - d((k - 1/2) / N),   both ends clamped to [0, 1]
 *
 * Two surfaces farther apart than resolution(d) always store different values; closer ones
 * may not (they z-fight). The first step (k = 0) and the last (k = N) are half steps, since
 * the frustum ends halfway through them, so the resolution at d = n and at d = f is about half
 * the closed form below. The difference of the two d() values is computed as
 * f n (f - n) (z_2 - z_1) / ((f - z_1 (f - n)) (f - z_2 (f - n))), which does not cancel.
 *
 * Closed form: one step is 1 / N in window z, and dz_w/dd = f n / ((f - n) d^2), so
 *
 *     resolution(d) ~ d^2 (f - n) / (f n N)          (perspective)
 *     resolution(d) = (f - n) / N                     (orthographic; exact inside the range)
 *
 * The closed form is the derivative's linearisation; it agrees with the exact step to a
 * relative error of about resolution(d) / d away from the half steps at the ends.
 *
 * Errors: every function validates its inputs and returns ADV_ERR_INVALID_ARGUMENT, logging
 * which value is wrong, for: n or f not finite, n <= 0, f <= n, bits outside 1..32 (for the
 * resolutions), d <= 0 or not finite (window z), z_w outside [0, 1] (the inverse), d outside
 * [n, f] (the resolutions: nothing beyond the clip planes is stored). Outputs are then
 * untouched. NULL pointers are ADV_ASSERT.
 */
#ifndef ADVGL_DEPTH_PRECISION_H
#define ADVGL_DEPTH_PRECISION_H

#include <advgl/core.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum adv_depth_projection {
    ADV_DEPTH_PERSPECTIVE = 0, /* default: glFrustum, gluPerspective */
    ADV_DEPTH_ORTHOGRAPHIC     /* glOrtho */
} adv_depth_projection;

/* A projection's depth mapping and the depth buffer it is stored in. */
typedef struct adv_depth_desc {
    adv_depth_projection projection; /* default perspective */
    double znear, zfar;              /* distances of the clip planes, 0 < znear < zfar */
    uint32_t bits;                   /* depth buffer bits, 1..32; only the resolutions use it */
} adv_depth_desc;

/* *window_z = z_w(distance): unclamped, so below 0 in front of the near plane and above 1
 * behind the far plane. distance > 0. */
adv_result adv_depth_window_z(double* window_z, double distance, const adv_depth_desc* desc);

/* *distance = the eye distance whose window z is window_z, 0 <= window_z <= 1. */
adv_result adv_depth_eye_distance(const adv_depth_desc* desc, double window_z, double* distance);

/* The value a B-bit buffer stores for distance: round(z_w * (2^B - 1)), znear <= d <= zfar. */
adv_result adv_depth_stored_value(const adv_depth_desc* desc, double distance, uint32_t* stored);

/* *resolution = the eye-space length of the quantisation step holding distance (above),
 * znear <= distance <= zfar. */
adv_result adv_depth_resolution(const adv_depth_desc* desc, double distance, double* resolution);

/* *resolution = the closed form d^2 (f - n) / (f n (2^B - 1)), or (f - n) / (2^B - 1) for
 * an orthographic projection, znear <= distance <= zfar. */
adv_result adv_depth_resolution_closed_form(const adv_depth_desc* desc, double distance,
                                            double* resolution);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_DEPTH_PRECISION_H */
