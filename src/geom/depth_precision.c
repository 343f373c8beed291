/* Window z and depth-buffer resolution of perspective and orthographic projections
 * (course 4.3). The formulas are derived in include/advgl/depth_precision.h. */
#include <advgl/depth_precision.h>

#include <math.h>

static bool is_perspective(const adv_depth_desc* d)
{
    return d->projection != ADV_DEPTH_ORTHOGRAPHIC;
}

/* The clip planes: finite, 0 < znear < zfar. */
static adv_result check_planes(const adv_depth_desc* d, const char* fn)
{
    if (!isfinite(d->znear) || !isfinite(d->zfar) || d->znear <= 0.0 || d->zfar <= d->znear) {
        adv_logf(ADV_LOG_ERROR, "%s: znear %g, zfar %g: need finite 0 < znear < zfar", fn, d->znear,
                 d->zfar);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return ADV_OK;
}

/* The planes, the bit count and a distance inside [znear, zfar]. */
static adv_result check_stored(const adv_depth_desc* d, double distance, const char* fn)
{
    adv_result r = check_planes(d, fn);
    if (r != ADV_OK)
        return r;
    if (d->bits < 1 || d->bits > 32) {
        adv_logf(ADV_LOG_ERROR, "%s: bits %u: need 1 to 32", fn, d->bits);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (!(distance >= d->znear && distance <= d->zfar)) {
        adv_logf(ADV_LOG_ERROR, "%s: distance %g is outside [znear %g, zfar %g]", fn, distance,
                 d->znear, d->zfar);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return ADV_OK;
}

/* z_w(d), for checked inputs. */
static double window_z(const adv_depth_desc* d, double distance)
{
    double n = d->znear, f = d->zfar;
    if (is_perspective(d))
        return f / (f - n) * (1.0 - n / distance);
    return (distance - n) / (f - n);
}

/* The denominator of the perspective inverse, f - z (f - n): d(z) = f n / den(z). Written as
 * f (1 - z) + z n, a sum of two terms >= 0, it does not cancel near z = 1 (where it is n). */
static double inverse_den(const adv_depth_desc* d, double z)
{
    return d->zfar * (1.0 - z) + z * d->znear;
}

/* d(z2) - d(z1) for z1 <= z2 in [0, 1], without the cancellation of subtracting them. */
static double eye_length(const adv_depth_desc* d, double z1, double z2)
{
    double n = d->znear, f = d->zfar;
    if (!is_perspective(d))
        return (z2 - z1) * (f - n);
    return f * n * (f - n) * (z2 - z1) / (inverse_den(d, z1) * inverse_den(d, z2));
}

/* 2^bits - 1, exact in a double for bits <= 32. */
static double step_count(const adv_depth_desc* d) { return ldexp(1.0, (int)d->bits) - 1.0; }

adv_result adv_depth_window_z(double* out, double distance, const adv_depth_desc* desc)
{
    ADV_ASSERT(desc && out);
    adv_result r = check_planes(desc, "adv_depth_window_z");
    if (r != ADV_OK)
        return r;
    if (!isfinite(distance) || distance <= 0.0) {
        adv_logf(ADV_LOG_ERROR, "adv_depth_window_z: distance %g: need a finite distance > 0",
                 distance);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    *out = window_z(desc, distance);
    return ADV_OK;
}

adv_result adv_depth_eye_distance(const adv_depth_desc* desc, double z, double* out)
{
    ADV_ASSERT(desc && out);
    adv_result r = check_planes(desc, "adv_depth_eye_distance");
    if (r != ADV_OK)
        return r;
    if (!(z >= 0.0 && z <= 1.0)) {
        adv_logf(ADV_LOG_ERROR, "adv_depth_eye_distance: window z %g is outside [0, 1]", z);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    double n = desc->znear, f = desc->zfar;
    *out = is_perspective(desc) ? f * n / inverse_den(desc, z) : n + z * (f - n);
    return ADV_OK;
}

/* round(z_w N), for checked inputs; z_w is clamped against rounding just outside [0, 1]. */
static double stored_value(const adv_depth_desc* d, double distance)
{
    double z = fmin(fmax(window_z(d, distance), 0.0), 1.0);
    return floor(z * step_count(d) + 0.5);
}

adv_result adv_depth_stored_value(const adv_depth_desc* desc, double distance, uint32_t* out)
{
    ADV_ASSERT(desc && out);
    adv_result r = check_stored(desc, distance, "adv_depth_stored_value");
    if (r != ADV_OK)
        return r;
    *out = (uint32_t)stored_value(desc, distance);
    return ADV_OK;
}

adv_result adv_depth_resolution(const adv_depth_desc* desc, double distance, double* out)
{
    ADV_ASSERT(desc && out);
    adv_result r = check_stored(desc, distance, "adv_depth_resolution");
    if (r != ADV_OK)
        return r;
    /* The step of stored value k is window z [(k - 1/2) / N, (k + 1/2) / N] inside [0, 1]. */
    double n_steps = step_count(desc), k = stored_value(desc, distance);
    double z1 = fmax((k - 0.5) / n_steps, 0.0), z2 = fmin((k + 0.5) / n_steps, 1.0);
    *out = eye_length(desc, z1, z2);
    return ADV_OK;
}

adv_result adv_depth_resolution_closed_form(const adv_depth_desc* desc, double distance,
                                            double* out)
{
    ADV_ASSERT(desc && out);
    adv_result r = check_stored(desc, distance, "adv_depth_resolution_closed_form");
    if (r != ADV_OK)
        return r;
    double n = desc->znear, f = desc->zfar, n_steps = step_count(desc);
    if (is_perspective(desc))
        *out = distance * distance * (f - n) / (f * n * n_steps);
    else
        *out = (f - n) / n_steps;
    return ADV_OK;
}
