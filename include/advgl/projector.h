/*
 * advgl/projector.h -- a projector: a camera that throws a texture onto the scene instead of
 * taking a picture of it (course 5.13, "Projective Textures"; the spotlight of 8.1.3 is one
 * with a spot pattern for its slide).
 *
 * Layer: advgl_geom (core, cglm, libm; no GL). The GL half, the slide projector drawn through
 * the classic pipeline, is advgl/projector_gl.h.
 *
 * A projector is a pose and a frustum, exactly a camera's: a view matrix V_p (world to the
 * projector's eye space; from a position, a point it looks at and an up vector, or given)
 * and a perspective projection P_p (gluPerspective's fovy and aspect, or glFrustum's off-axis
 * window at the near plane). A world point x lands on the slide at
 *
 *         (s, t, r, q) = B P_p V_p x,        slide point (s / q, t / q),
 *
 * B the scale and bias from clip coordinates [-1, 1] to texture coordinates [0, 1]
 * (adv_shadow_bias_matrix: a shadow map is the same projection of a depth picture). Seen from
 * a camera with view V_cam, the texture coordinates of an eye-space point are
 *
 *         T = B P_p V_p V_cam^-1                     (adv_projector_eye_matrix)
 *
 * which is what the course loads as eye-linear texgen planes (its four rows) with V_cam on
 * the modelview stack: GL multiplies the planes by V_cam^-1 when they are set. The divide by
 * q happens per fragment (textureProj), after interpolation, so the slide is projected in
 * perspective and not merely interpolated across a triangle.
 *
 * Back projection. q = -z of the point in the projector's eye space: q > 0 in front of the
 * projector, q < 0 behind it, where (s / q, t / q) is the slide again, upside down and
 * mirrored: a projection out of the back of the lens that a real projector does not make.
 * adv_projector_in_front says which side a point is on; the GL half clips q <= 0 away.
 *
 * The spotlight. A spotlight (8.1.3) is a projector whose slide is its pattern: a bright
 * disc whose edge falls off smoothly (the cone and its penumbra), its centre to rim falloff
 * cos^e of the angle from the axis as GL_SPOT_EXPONENT has it (adv_projector_spot_pattern).
 * Distance attenuation is a property of the light, not of the slide: the GL half applies
 * GL's 1 / (kc + kl d + kq d^2). So one module serves both, and a spotlight can have any
 * shape (a window's bars, a gobo) for the price of a texture.
 *
 * adv_projector_cone gives a cone around the frustum (the four corner rays inside it), which
 * is what a shadow map's spot camera (advgl/shadow_map.h) is fitted to when the projector's
 * own depth map stops light at occluders.
 *
 * Errors: ADV_ERR_INVALID_ARGUMENT, logged naming the field and its value, for non-finite
 * numbers, a target at the position, an up vector along the view direction, fovy outside
 * (0, 180), aspect <= 0, near <= 0 or far <= near, an empty window. NULL pointers are
 * ADV_ASSERT.
 *
 * Sources: the course notes, 5.13 and 8.1.3; M. Segal, C. Korobkin, R. van Widenfelt,
 * J. Foran, P. Haeberli, "Fast shadows and lighting effects using texture mapping",
 * SIGGRAPH 1992; C. Everitt, "Projective texture mapping", NVIDIA, 2001.
 */
#ifndef ADVGL_PROJECTOR_H
#define ADVGL_PROJECTOR_H

#include <advgl/shadow_map.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct adv_projector_desc {
    /* the pose: position, target and up (gluLookAt), or view */
    float position[3]; /* the centre of projection, world space */
    float target[3];   /* a point on the axis; default (all zero and position not zero):
                          the origin; both zero: position - z */
    float up[3];       /* default 0, 1, 0 (0, 0, -1 when the axis is along y) */
    const float* view; /* optional: world to the projector's eye space (16 floats,
                          column-major; a rotation and a translation); overrides the three
                          above */
    /* the frustum: fovy and aspect, or the window */
    float fovy;        /* vertical field of view, degrees, (0, 180); default 45 */
    float aspect;      /* slide width / height; default 1 */
    float znear, zfar; /* default 0.1 and 100; 0 < znear < zfar */
    bool off_axis;     /* true: the window below instead of fovy and aspect (glFrustum) */
    float window[4];   /* left, right, bottom, top at znear, left < right, bottom < top */
} adv_projector_desc;

typedef struct adv_projector {
    adv_shadow_camera camera; /* view V_p, projection P_p, znear and zfar: the projector as a
                                 camera (the depth map from the projector is rendered with
                                 it; adv_shadow_texture_matrix(camera) is B P_p V_p) */
    float position[3];        /* the centre of projection, world space */
    float axis[3];            /* unit: the direction it looks along (-z of its eye space) */
    float window[4];          /* left, right, bottom, top at znear (from fovy and aspect when
                                 not off axis) */
} adv_projector;

/* *p = the projector of desc (the header's errors; *p untouched on failure). */
adv_result adv_projector_init(adv_projector* p, const adv_projector_desc* desc);

/* B P_p V_p: world space to the slide's (s, t, r, q). */
void adv_projector_texture_matrix(mat4 out, const adv_projector* p);

/* T = B P_p V_p V_cam^-1: the eye space of a camera with view matrix camera_view (world to
 * eye; a rotation and a translation) to the slide's (s, t, r, q). */
void adv_projector_eye_matrix(mat4 out, const adv_projector* p, mat4 camera_view);

/* True when world point x is in front of the projector (q > 0). */
bool adv_projector_in_front(const adv_projector* p, const float x[3]);

/* stq = (s / q, t / q, q) of world point x. Returns true when x is in front of the projector
 * and lands on the slide (0 <= s, t <= 1); false otherwise (stq still filled; behind the
 * projector (q <= 0) s and t are those of the back projection, or 0 at q = 0). */
bool adv_projector_project(const adv_projector* p, const float x[3], float stq[3]);

/* dir = the unit world direction of the ray from the centre of projection through slide
 * point (s, t) (0 .. 1 each across the window). */
void adv_projector_ray(const adv_projector* p, float s, float t, float dir[3]);

/* A cone from the centre of projection that holds the frustum: axis (unit, world) the mean
 * of the four corner rays, half angle (degrees, returned) the widest corner from it. For a
 * symmetric frustum it is the narrowest such cone. */
float adv_projector_cone(const adv_projector* p, float axis[3]);

/* ---- the spotlight's slide ------------------------------------------------------------------ */

typedef struct adv_spot_pattern_desc {
    float cutoff;   /* the cone's half angle, degrees: 0 beyond it; default (0): the
                       largest cone around the axis that the window holds (the disc
                       inscribed in the slide) */
    float penumbra; /* degrees inside the cutoff over which the edge falls smoothly
                       (smoothstep) from 1 to 0; default (0): a quarter of the cutoff;
                       negative: a hard edge */
    float exponent; /* the falloff from the centre, cos(angle)^exponent (GL_SPOT_EXPONENT);
                       default 0: flat; 0 .. 128 */
} adv_spot_pattern_desc;

/* dst[size * size] = the spot pattern in p's slide, one intensity 0 .. 1 per texel, row j at
 * t = (j + 1/2) / size and column i at s = (i + 1/2) / size (GL's texel order: upload it as
 * an F32 grey image), each the function of the angle between the texel's ray
 * (adv_projector_ray) and the axis:
 *     cos(angle)^exponent * smoothstep(cutoff, cutoff - penumbra, angle).
 * Returns ADV_ERR_INVALID_ARGUMENT (logged) for a cutoff outside (0, 90), an exponent
 * outside [0, 128] or a size of 0, and then writes nothing. */
adv_result adv_projector_spot_pattern(float* dst, uint32_t size, const adv_projector* p,
                                      const adv_spot_pattern_desc* desc);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_PROJECTOR_H */
