/*
 * Private to advgl_geom: the double-precision 3-vector products (and normalisation) its files share (distortion,
 * lookAt, mesh orientation, shadow volumes, soft shadows, tessellation). Not installed.
 */
#ifndef ADVGL_GEOM_VEC3_INTERNAL_H
#define ADVGL_GEOM_VEC3_INTERNAL_H

#include <math.h>
#include <stdbool.h>

static inline double adv__dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* out = a x b; out may be a or b. */
static inline void adv__cross3(double out[3], const double a[3], const double b[3])
{
    double x = a[1] * b[2] - a[2] * b[1];
    double y = a[2] * b[0] - a[0] * b[2];
    double z = a[0] * b[1] - a[1] * b[0];
    out[0] = x, out[1] = y, out[2] = z;
}

/* v normalised in place; false (v untouched) when it is (nearly) zero or not finite. */
static inline bool adv__normalize3(double v[3])
{
    double len = sqrt(adv__dot3(v, v));
    if (!(len > 1e-12) || !isfinite(len))
        return false;
    for (int k = 0; k < 3; k++)
        v[k] /= len;
    return true;
}

#endif
