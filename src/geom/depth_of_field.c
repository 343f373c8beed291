/* Depth of field (course 4.2, 9.2): lens samples over a disc, each sample's eye shift and
 * sheared frustum, and the circle of confusion. Derived in include/advgl/depth_of_field.h. */
#include <advgl/depth_of_field.h>

#include <advgl/jitter.h>
#include <advgl/matrix_stack.h>

#include <math.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* The golden angle, pi (3 - sqrt 5): successive points never line up. */
#define GOLDEN_ANGLE (M_PI * (3.0 - 2.2360679774997896964))

/* Point i of Vogel's n-point sunflower, before centring. */
static void vogel_point(size_t i, size_t n, double* x, double* y)
{
    double r = sqrt(((double)i + 0.5) / (double)n), a = (double)i * GOLDEN_ANGLE;
    *x = r * cos(a);
    *y = r * sin(a);
}

size_t adv_dof_disc_compute(adv_dof_offset* dst, size_t capacity, size_t n)
{
    ADV_ASSERT(n >= 1 && (dst || capacity == 0));
    if (capacity < n)
        return n; /* the re-centring needs every point; a partial fill would be biased */
    double mean_x = 0.0, mean_y = 0.0, x, y;
    for (size_t i = 0; i < n; i++) {
        vogel_point(i, n, &x, &y);
        mean_x += x, mean_y += y;
    }
    mean_x /= (double)n, mean_y /= (double)n;
    double max_r = 0.0;
    for (size_t i = 0; i < n; i++) {
        vogel_point(i, n, &x, &y);
        max_r = fmax(max_r, hypot(x - mean_x, y - mean_y));
    }
    /* n = 1 leaves the centre (max_r is 0 up to rounding): nothing to scale. */
    double scale = max_r > 1e-9 ? 1.0 / max_r : 0.0;
    for (size_t i = 0; i < n; i++) {
        vogel_point(i, n, &x, &y);
        dst[i].x = (float)((x - mean_x) * scale);
        dst[i].y = (float)((y - mean_y) * scale);
    }
    return n;
}

/* ---- the camera ------------------------------------------------------------------------ */

static bool finite_positive(double v) { return isfinite(v) && v > 0.0; }

static adv_result invalid(const char* fn, const char* field, double value, const char* need)
{
    adv_logf(ADV_LOG_ERROR, "%s: %s %g: need %s", fn, field, value, need);
    return ADV_ERR_INVALID_ARGUMENT;
}

/* The base window at znear: the frustum's, or gluPerspective's. */
static void base_window(const adv_dof_desc* d, double w[4])
{
    if (d->projection == ADV_DOF_FRUSTUM) {
        w[0] = d->left, w[1] = d->right, w[2] = d->bottom, w[3] = d->top;
        return;
    }
    /* The same bounds as adv_jitter_perspective computes. */
    double top = d->znear * tan(d->fovy_degrees * (M_PI / 360.0));
    double right = top * d->aspect;
    w[0] = -right, w[1] = right, w[2] = -top, w[3] = top;
}

static adv_result check_window(const adv_dof_desc* d, const char* fn)
{
    if (d->projection == ADV_DOF_FRUSTUM) {
        const double v[4] = { d->left, d->right, d->bottom, d->top };
        static const char* const names[4] = { "left", "right", "bottom", "top" };
        for (int i = 0; i < 4; i++)
            if (!isfinite(v[i]))
                return invalid(fn, names[i], v[i], "a finite value");
        if (d->right <= d->left)
            return invalid(fn, "right", d->right, "right > left");
        if (d->top <= d->bottom)
            return invalid(fn, "top", d->top, "top > bottom");
        return ADV_OK;
    }
    if (!(isfinite(d->fovy_degrees) && d->fovy_degrees > 0.0 && d->fovy_degrees < 180.0))
        return invalid(fn, "fovy_degrees", d->fovy_degrees, "0 < fovy_degrees < 180");
    if (!finite_positive(d->aspect))
        return invalid(fn, "aspect", d->aspect, "a finite aspect > 0");
    return ADV_OK;
}

/* Projection in range, window non-empty, 0 < znear < zfar, focus > 0, aperture >= 0. */
static adv_result check_desc(const adv_dof_desc* d, const char* fn)
{
    if ((unsigned)d->projection >= ADV_DOF_PROJECTION_COUNT) {
        adv_logf(ADV_LOG_ERROR,
                 "%s: projection %d: need ADV_DOF_PERSPECTIVE or "
                 "ADV_DOF_FRUSTUM",
                 fn, (int)d->projection);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_result r = check_window(d, fn);
    if (r != ADV_OK)
        return r;
    if (!finite_positive(d->znear))
        return invalid(fn, "znear", d->znear, "a finite znear > 0");
    if (!(isfinite(d->zfar) && d->zfar > d->znear))
        return invalid(fn, "zfar", d->zfar, "a finite zfar > znear");
    if (!finite_positive(d->focus))
        return invalid(fn, "focus", d->focus, "a finite focal distance > 0");
    if (!(isfinite(d->aperture) && d->aperture >= 0.0))
        return invalid(fn, "aperture", d->aperture, "a finite radius >= 0");
    return ADV_OK;
}

adv_result adv_dof_sample_compute(adv_dof_sample* out, mat4 view, adv_dof_offset offset,
                                  const adv_dof_desc* desc)
{
    ADV_ASSERT(desc && view && out);
    const char* fn = "adv_dof_sample_compute";
    adv_result r = check_desc(desc, fn);
    if (r != ADV_OK)
        return r;
    if (!isfinite(offset.x) || !isfinite(offset.y))
        return invalid(fn, "offset", isfinite(offset.x) ? offset.y : offset.x,
                       "a finite lens point");
    double w[4];
    base_window(desc, w);
    adv_dof_sample s;
    s.eye_x = desc->aperture * offset.x;
    s.eye_y = desc->aperture * offset.y;
    /* accFrustum with an eye offset: the eye translation and the shear that keeps the
     * window at distance focus in place. The viewport size only scales pixel jitter (0). */
    mat4 eye_shift;
    adv_jitter_frustum(
        s.projection, eye_shift, w[0], w[1], w[2], w[3], desc->znear, desc->zfar,
        &(adv_jitter_desc){
            .width = 1, .height = 1, .eyedx = s.eye_x, .eyedy = s.eye_y, .focus = desc->focus });
    adv_matrix_mul(s.view, eye_shift, view);
    *out = s;
    return ADV_OK;
}

adv_result adv_dof_coc_pixels(const adv_dof_desc* desc, double distance, double* diameter)
{
    ADV_ASSERT(desc && diameter);
    const char* fn = "adv_dof_coc_pixels";
    adv_result r = check_desc(desc, fn);
    if (r != ADV_OK)
        return r;
    if (desc->width <= 0)
        return invalid(fn, "width", desc->width, "a viewport width > 0 pixels");
    if (desc->height <= 0)
        return invalid(fn, "height", desc->height, "a viewport height > 0 pixels");
    if (!finite_positive(distance))
        return invalid(fn, "distance", distance, "a finite distance > 0");
    double w[4];
    base_window(desc, w);
    double pixels_per_unit_at_focus = desc->width * desc->znear / ((w[1] - w[0]) * desc->focus);
    *diameter =
        2.0 * desc->aperture * fabs(distance - desc->focus) / distance * pixels_per_unit_at_focus;
    return ADV_OK;
}
