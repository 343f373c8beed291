/* Stereo viewing (course 4.1): each eye's view and projection, correct (off-axis) and toe-in,
 * and the analytic screen parallax. The formulas are derived in include/advgl/stereo.h. */
#include <advgl/matrix_stack.h>
#include <advgl/stereo.h>

#include <math.h>

static bool positive_length(double v) { return isfinite(v) && v > 0.0; }

/* Every length finite and > 0, znear < zfar, the method in range. One message names the
 * first field that is wrong. */
static adv_result check_desc(const adv_stereo_desc* d, const char* fn)
{
    const struct {
        const char* name;
        double value;
    } lengths[] = {
        { "screen_width", d->screen_width },
        { "screen_height", d->screen_height },
        { "viewer_distance", d->viewer_distance },
        { "iod", d->iod },
        { "fusion_distance", d->fusion_distance },
        { "znear", d->znear },
        { "zfar", d->zfar },
    };
    for (size_t i = 0; i < sizeof lengths / sizeof lengths[0]; i++)
        if (!positive_length(lengths[i].value)) {
            adv_logf(ADV_LOG_ERROR, "%s: %s %g: need a finite length > 0", fn, lengths[i].name,
                     lengths[i].value);
            return ADV_ERR_INVALID_ARGUMENT;
        }
    if (d->zfar <= d->znear) {
        adv_logf(ADV_LOG_ERROR, "%s: znear %g, zfar %g: need znear < zfar", fn, d->znear, d->zfar);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if ((unsigned)d->method >= ADV_STEREO_METHOD_COUNT) {
        adv_logf(ADV_LOG_ERROR, "%s: method %d: need ADV_STEREO_CORRECT or ADV_STEREO_TOE_IN", fn,
                 (int)d->method);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return ADV_OK;
}

/* The symmetric window at znear that the screen subtends at the viewer. */
static void screen_window(const adv_stereo_desc* d, adv_stereo_view* v)
{
    double half_w = d->screen_width * d->znear / (2.0 * d->viewer_distance);
    double half_h = d->screen_height * d->znear / (2.0 * d->viewer_distance);
    v->left = -half_w, v->right = half_w;
    v->bottom = -half_h, v->top = half_h;
}

/* Correct: translate the eye to x0 and shift its window by -x0 at the fusion plane (-x0 n / F
 * at the near plane), so the fusion window is the same rectangle for both eyes. */
static void correct_eye(const adv_stereo_desc* d, adv_stereo_view* v)
{
    double shift = -v->eye_x * d->znear / d->fusion_distance;
    v->left += shift, v->right += shift;
    v->toe_in_degrees = 0.0;
    adv_matrix_translate(v->view, (float)-v->eye_x, 0.0f, 0.0f);
}

/* Toe-in: the same translation, then turn towards the fusion point on the axis; the window
 * stays symmetric. */
static void toe_in_eye(const adv_stereo_desc* d, adv_stereo_view* v)
{
    const double eye[3] = { v->eye_x, 0.0, 0.0 };
    const double centre[3] = { 0.0, 0.0, -d->fusion_distance };
    const double up[3] = { 0.0, 1.0, 0.0 };
    adv_matrix_look_at(v->view, eye, centre, up);
    v->toe_in_degrees = atan(fabs(v->eye_x) / d->fusion_distance) * (180.0 / GLM_PI);
}

adv_result adv_stereo_eye_compute(adv_stereo_view* out, adv_stereo_eye eye,
                                  const adv_stereo_desc* desc)
{
    ADV_ASSERT(desc && out);
    const char* fn = "adv_stereo_eye_compute";
    adv_result r = check_desc(desc, fn);
    if (r != ADV_OK)
        return r;
    if ((unsigned)eye >= ADV_STEREO_EYE_COUNT) {
        adv_logf(ADV_LOG_ERROR, "%s: eye %d: need ADV_STEREO_LEFT or ADV_STEREO_RIGHT", fn,
                 (int)eye);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_stereo_view v;
    v.eye_x = (eye == ADV_STEREO_LEFT ? -0.5 : 0.5) * desc->iod;
    screen_window(desc, &v);
    if (desc->method == ADV_STEREO_TOE_IN)
        toe_in_eye(desc, &v);
    else
        correct_eye(desc, &v);
    adv_matrix_frustum(v.projection, v.left, v.right, v.bottom, v.top, desc->znear, desc->zfar);
    *out = v;
    return ADV_OK;
}

adv_result adv_stereo_parallax(const adv_stereo_desc* desc, double distance, double* parallax)
{
    ADV_ASSERT(desc && parallax);
    const char* fn = "adv_stereo_parallax";
    adv_result r = check_desc(desc, fn);
    if (r != ADV_OK)
        return r;
    if (!positive_length(distance)) {
        adv_logf(ADV_LOG_ERROR, "%s: distance %g: need a finite distance > 0", fn, distance);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    double f = desc->fusion_distance;
    *parallax = desc->iod * (distance - f) / distance * desc->viewer_distance / f;
    return ADV_OK;
}
