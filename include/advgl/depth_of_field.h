/*
 * advgl/depth_of_field.h -- depth of field by jittering the eye over a lens aperture and
 * accumulating the images (course 4.2 "Depth of Field" and 9.2, Figure 44).
 *
 * Layer: advgl_geom (core, cglm, libm; no GL). The passes are drawn and averaged with
 * adv_accum (advgl/accum.h); this module computes what each pass draws with.
 *
 * The technique, as the course explains it:
 *   1. A pinhole camera has everything in focus. A lens of finite aperture sees the scene
 *      from every point of the aperture; only the plane at the focal distance F projects to
 *      the same image from all of them.
 *   2. Choose n points (dx, dy) on the lens: a disc of radius 1 (adv_dof_disc_compute) scaled
 *      by the aperture radius A, so the eye of sample i is at (A dx, A dy, 0) in view space.
 *   3. For each, move the eye there (modelview = translate(-A dx, -A dy, 0) * view) and shear
 *      the frustum back by -(A dx, A dy) * near / F (accFrustum's eye jitter,
 *      adv_jitter_frustum): the window at distance F is then the same rectangle for every
 *      sample, so the focal plane maps to the same pixels. Shear, not rotation: the image
 *      planes stay parallel (stereo's correct method, advgl/stereo.h, with many eyes).
 *   4. Draw each sample and accumulate it with weight 1/n (adv_accum_load, adv_accum_accum),
 *      then return the average. Points off the focal plane move from sample to sample and
 *      blur; the farther from F, the more.
 *
 * Blur: the circle of confusion. With the base window [l, r] x [b, t] at the near plane n,
 * the window at distance F is (r - l) F / n wide and spans the viewport's width_px pixels.
 * A point at distance d seen from the eye at offset e crosses the focal plane at
 * x_F = e + (x - e) F / d, so relative to the pinhole (e = 0) it moves by e (1 - F / d) =
 * e (d - F) / d. Over the aperture, e spans the diameter 2 A, so the image of the point is a
 * disc (a copy of the lens pattern) of diameter, in pixels,
 *
 *         c(d) = 2 A |d - F| / d * width_px n / ((r - l) F)
 *
 * This is stereo's parallax, IOD (d - F) / d * D / F * vpw / W, with IOD = 2 A and the
 * screen's W / D = (r - l) / n: two eyes at the rim of the aperture see a point that far
 * apart. c is 0 at F, grows without bound towards the eye and tends to 2 A width_px n /
 * ((r - l) F) at infinity; the sign of the shift (d - F) is opposite in front of and behind
 * the focal plane. Pixels are taken to be square ((r - l) / width_px = (t - b) / height_px).
 *
 * An edge blurred by a uniform disc of diameter c rises from 10 % to 90 % over 0.687 c (the
 * fraction of a unit disc left of x = t is 1/2 + (t sqrt(1 - t^2) + asin t) / pi, which is
 * 0.9 at t = 0.6870).
 *
 * Errors: the functions returning adv_result log one message naming the field and its value
 * and leave their outputs untouched when a length is not finite, znear, zfar, focus or a
 * distance is not > 0, znear >= zfar, the window is empty (r <= l or t <= b), fovy is not in
 * (0, 180), aspect or the viewport size is not > 0, the aperture is < 0, or the projection is
 * out of range. NULL pointers are ADV_ASSERT.
 *
 * Sources: the course notes, 4.2 and 9.2 (Figure 44); the Red Book, chapter 10, "Depth of
 * Field" (accFrustum with eye jitter, dof.c); H. Vogel, "A better way to construct the
 * sunflower head", Mathematical Biosciences 44, 1979 (the disc pattern).
 */
#ifndef ADVGL_DEPTH_OF_FIELD_H
#define ADVGL_DEPTH_OF_FIELD_H

#include <advgl/core.h>
#include <cglm/cglm.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum adv_dof_projection {
    ADV_DOF_PERSPECTIVE = 0, /* gluPerspective(fovy_degrees, aspect, znear, zfar), default */
    ADV_DOF_FRUSTUM,         /* glFrustum(left, right, bottom, top, znear, zfar) */
    ADV_DOF_PROJECTION_COUNT
} adv_dof_projection;

/* The camera and its lens. Lengths in the units of view space. */
typedef struct adv_dof_desc {
    adv_dof_projection projection;   /* default perspective */
    double fovy_degrees, aspect;     /* perspective: required, 0 < fovy < 180, aspect > 0 */
    double left, right, bottom, top; /* frustum: required, the window at znear */
    double znear, zfar;              /* required, 0 < znear < zfar */
    double focus;                    /* distance from the eye to the sharp plane; required */
    double aperture;                 /* lens radius; default 0 (a pinhole: no blur) */
    int width, height;               /* viewport in pixels, for adv_dof_coc_pixels; required
                                        there, unused by adv_dof_sample_compute */
} adv_dof_desc;

/* A point of the lens, in units of the aperture radius: |(x, y)| <= 1. */
typedef struct adv_dof_offset {
    float x, y;
} adv_dof_offset;

/* What one pass draws with. */
typedef struct adv_dof_sample {
    mat4 view;           /* translate(-eye_x, -eye_y, 0) * the base view */
    mat4 projection;     /* the base frustum sheared by -(eye_x, eye_y) * znear / focus */
    double eye_x, eye_y; /* the eye's offset in view space: aperture * (offset.x, offset.y) */
} adv_dof_sample;

/* n points over the unit disc, deterministic: Vogel's sunflower (point i at radius
 * sqrt((i + 0.5) / n), angle i * 137.5 degrees), translated so their mean is exactly (0, 0)
 * (a biased pattern would move the blurred image) and scaled so the farthest is at radius 1.
 * One sample is the centre (a pinhole). Fills dst[0 .. min(n, capacity)) and returns n;
 * call with capacity 0 for the count. n >= 1. */
size_t adv_dof_disc_compute(adv_dof_offset* dst, size_t capacity, size_t n);

/* *out = the view and projection of the sample at lens point offset (formulas above), for the
 * base view `view` (world to view space, column-major). */
adv_result adv_dof_sample_compute(adv_dof_sample* out, mat4 view, adv_dof_offset offset,
                                  const adv_dof_desc* desc);

/* *diameter = c(distance) in pixels of the viewport (desc->width wide): the diameter of the
 * disc a point at that distance (along the view direction) spreads over when the lens points
 * fill the disc of radius desc->aperture. Lens point o moves the point's image by
 * sign(distance - focus) * c / 2 * o from where the pinhole sees it, so the spread of a
 * pattern is c times its own diameter over 2 (adv_dof_disc_compute's: just under 2). */
adv_result adv_dof_coc_pixels(const adv_dof_desc* desc, double distance, double* diameter);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_DEPTH_OF_FIELD_H */
