/* A pinhole camera or projector in double for tests (the reference of cpu.projector and
 * gl.projector): an orthonormal basis from the pose by cross products and the tangents of
 * the half angles -- no matrices, none of the library's code. Header-only, as
 * cube_reference.h. */
#ifndef ADVGL_TEST_PINHOLE_REF_H
#define ADVGL_TEST_PINHOLE_REF_H

#include <math.h>
#include <stdbool.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

typedef struct pinhole {
    double c[3], right[3], up[3], fwd[3]; /* centre, unit basis */
    double tx, ty;                         /* tangents of the half angles */
} pinhole;

static inline double ref_dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline void ref_cross(const double a[3], const double b[3], double o[3])
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

static inline void ref_unit(double v[3])
{
    double l = sqrt(ref_dot(v, v));
    for (int k = 0; k < 3; k++)
        v[k] /= l;
}

/* At eye, looking at `at`, up towards `up`, fovy degrees high, aspect wide. */
static inline pinhole pinhole_make(const double eye[3], const double at[3], const double up[3],
                                   double fovy, double aspect)
{
    pinhole h;
    for (int k = 0; k < 3; k++)
        h.c[k] = eye[k], h.fwd[k] = at[k] - eye[k];
    ref_unit(h.fwd);
    ref_cross(h.fwd, up, h.right);
    ref_unit(h.right);
    ref_cross(h.right, h.fwd, h.up);
    h.ty = tan(fovy * M_PI / 360.0);
    h.tx = h.ty * aspect;
    return h;
}

/* d = the (unnormalised) ray through (u, v) of the window, each 0 .. 1 across it. */
static inline void pinhole_ray(const pinhole* h, double u, double v, double d[3])
{
    for (int k = 0; k < 3; k++)
        d[k] = h->fwd[k] + (2 * u - 1) * h->tx * h->right[k] + (2 * v - 1) * h->ty * h->up[k];
}

/* (u, v) of point x in the window and its depth along the axis (*depth may be NULL);
 * false behind the pinhole. */
static inline bool pinhole_project(const pinhole* h, const double x[3], double* u, double* v,
                                   double* depth)
{
    double d[3] = { x[0] - h->c[0], x[1] - h->c[1], x[2] - h->c[2] };
    double z = ref_dot(d, h->fwd);
    *u = 0.5 + 0.5 * ref_dot(d, h->right) / (z * h->tx);
    *v = 0.5 + 0.5 * ref_dot(d, h->up) / (z * h->ty);
    if (depth)
        *depth = z;
    return z > 0.0;
}

#endif
