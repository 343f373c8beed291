/* Projectors (course 5.13): the pose and frustum of a projector, its matrix chain
 * B P_p V_p V_cam^-1, which side of it a point is on, the cone around its frustum and the
 * spotlight's pattern (8.1.3). The formulas are in include/advgl/projector.h. */
#include <advgl/projector.h>

#include <math.h>
#include <string.h>

static const char* const fn = "adv_projector_desc";

static bool finite_n(const float* v, int n)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return false;
    return true;
}

static bool is_zero3(const float v[3])
{
    return v[0] == 0.0f && v[1] == 0.0f && v[2] == 0.0f;
}

/* The view matrix from position, target and up (gluLookAt), checked. */
static adv_result look_at(mat4 view, const adv_projector_desc* d)
{
    if (!finite_n(d->position, 3) || !finite_n(d->target, 3) || !finite_n(d->up, 3)) {
        adv_logf(ADV_LOG_ERROR, "%s: position, target and up must be finite", fn);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    vec3 eye, target, up, axis;
    glm_vec3_copy((float*)d->position, eye);
    glm_vec3_copy((float*)d->target, target);
    if (is_zero3(d->target))
        glm_vec3_add(eye, (vec3){ 0, 0, -1 }, target); /* default: along -z (or the origin) */
    if (is_zero3(d->target) && !is_zero3(d->position))
        glm_vec3_zero(target);
    glm_vec3_sub(target, eye, axis);
    float len = glm_vec3_norm(axis);
    if (!(len > 0.0f)) {
        adv_logf(ADV_LOG_ERROR, "%s: target (%g, %g, %g) is the position", fn, (double)target[0],
                 (double)target[1], (double)target[2]);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    glm_vec3_scale(axis, 1.0f / len, axis);
    if (is_zero3(d->up)) {
        bool along_y = fabsf(axis[1]) > 0.999f;
        glm_vec3_copy(along_y ? (vec3){ 0, 0, -1 } : (vec3){ 0, 1, 0 }, up);
    } else {
        glm_vec3_copy((float*)d->up, up);
    }
    vec3 side;
    glm_vec3_cross(axis, up, side);
    if (!(glm_vec3_norm(side) > 1e-6f * glm_vec3_norm(up))) {
        adv_logf(ADV_LOG_ERROR, "%s: up (%g, %g, %g) is along the view direction", fn,
                 (double)up[0], (double)up[1], (double)up[2]);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    glm_lookat(eye, target, up, view);
    return ADV_OK;
}

static adv_result frustum(float window[4], float* znear, float* zfar, const adv_projector_desc* d)
{
    float n = d->znear == 0.0f ? 0.1f : d->znear, f = d->zfar == 0.0f ? 100.0f : d->zfar;
    if (!(n > 0.0f) || !(f > n) || !isfinite(f)) {
        adv_logf(ADV_LOG_ERROR, "%s: znear %g, zfar %g: need 0 < znear < zfar", fn, (double)n,
                 (double)f);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (d->off_axis) {
        const float* w = d->window;
        if (!finite_n(w, 4) || !(w[0] < w[1]) || !(w[2] < w[3])) {
            adv_logf(ADV_LOG_ERROR,
                     "%s: window (%g, %g, %g, %g): need left < right and bottom < top", fn,
                     (double)w[0], (double)w[1], (double)w[2], (double)w[3]);
            return ADV_ERR_INVALID_ARGUMENT;
        }
        memcpy(window, w, 4 * sizeof(float));
    } else {
        float fovy = d->fovy == 0.0f ? 45.0f : d->fovy, aspect = d->aspect == 0.0f ? 1.0f : d->aspect;
        if (!(fovy > 0.0f && fovy < 180.0f) || !(aspect > 0.0f) || !isfinite(aspect)) {
            adv_logf(ADV_LOG_ERROR, "%s: fovy %g, aspect %g: need 0 < fovy < 180 and aspect > 0",
                     fn, (double)fovy, (double)aspect);
            return ADV_ERR_INVALID_ARGUMENT;
        }
        float top = n * tanf(glm_rad(fovy) * 0.5f), right = top * aspect;
        window[0] = -right, window[1] = right, window[2] = -top, window[3] = top;
    }
    *znear = n, *zfar = f;
    return ADV_OK;
}

adv_result adv_projector_init(adv_projector* p, const adv_projector_desc* desc)
{
    ADV_ASSERT(p && desc);
    adv_projector out = { 0 };
    adv_result r;
    if (desc->view) {
        if (!finite_n(desc->view, 16)) {
            adv_logf(ADV_LOG_ERROR, "%s: view is not finite", fn);
            return ADV_ERR_INVALID_ARGUMENT;
        }
        memcpy(out.camera.view, desc->view, sizeof out.camera.view);
    } else if ((r = look_at(out.camera.view, desc)) != ADV_OK) {
        return r;
    }
    if ((r = frustum(out.window, &out.camera.znear, &out.camera.zfar, desc)) != ADV_OK)
        return r;
    const float* w = out.window;
    glm_frustum(w[0], w[1], w[2], w[3], out.camera.znear, out.camera.zfar, out.camera.proj);
    /* the centre and the axis from the view: x = -R^T t, axis = -(third row of R) */
    mat4 inv;
    glm_mat4_inv(out.camera.view, inv);
    for (int k = 0; k < 3; k++) {
        out.position[k] = inv[3][k];
        out.axis[k] = -out.camera.view[k][2];
    }
    glm_vec3_normalize(out.axis);
    *p = out;
    return ADV_OK;
}

void adv_projector_texture_matrix(mat4 out, const adv_projector* p)
{
    ADV_ASSERT(out && p);
    adv_shadow_texture_matrix(out, &p->camera);
}

void adv_projector_eye_matrix(mat4 out, const adv_projector* p, mat4 camera_view)
{
    ADV_ASSERT(out && p && camera_view);
    mat4 t, inv;
    adv_projector_texture_matrix(t, p);
    glm_mat4_inv(camera_view, inv);
    glm_mat4_mul(t, inv, out);
}

bool adv_projector_in_front(const adv_projector* p, const float x[3])
{
    ADV_ASSERT(p && x);
    const vec4* v = p->camera.view;
    float z = v[0][2] * x[0] + v[1][2] * x[1] + v[2][2] * x[2] + v[3][2];
    return -z > 0.0f;
}

bool adv_projector_project(const adv_projector* p, const float x[3], float stq[3])
{
    ADV_ASSERT(p && x && stq);
    mat4 t;
    adv_projector_texture_matrix(t, p);
    vec4 c;
    glm_mat4_mulv(t, (vec4){ x[0], x[1], x[2], 1.0f }, c);
    float q = c[3];
    stq[0] = q != 0.0f ? c[0] / q : 0.0f;
    stq[1] = q != 0.0f ? c[1] / q : 0.0f;
    stq[2] = q;
    return q > 0.0f && stq[0] >= 0.0f && stq[0] <= 1.0f && stq[1] >= 0.0f && stq[1] <= 1.0f;
}

void adv_projector_ray(const adv_projector* p, float s, float t, float dir[3])
{
    ADV_ASSERT(p && dir);
    const float* w = p->window;
    vec4 e = { w[0] + s * (w[1] - w[0]), w[2] + t * (w[3] - w[2]), -p->camera.znear, 0.0f };
    mat4 inv;
    vec4 d;
    glm_mat4_inv((vec4*)p->camera.view, inv);
    glm_mat4_mulv(inv, e, d);
    glm_vec3_normalize(d);
    memcpy(dir, d, 3 * sizeof(float));
}

float adv_projector_cone(const adv_projector* p, float axis[3])
{
    ADV_ASSERT(p && axis);
    vec3 c[4], sum = { 0, 0, 0 };
    for (int i = 0; i < 4; i++) {
        adv_projector_ray(p, (float)(i & 1), (float)(i >> 1), c[i]);
        glm_vec3_add(sum, c[i], sum);
    }
    glm_vec3_normalize(sum);
    float cos_min = 1.0f;
    for (int i = 0; i < 4; i++)
        cos_min = fminf(cos_min, glm_vec3_dot(sum, c[i]));
    memcpy(axis, sum, 3 * sizeof(float));
    return glm_deg(acosf(fmaxf(-1.0f, fminf(1.0f, cos_min))));
}

/* The default cutoff: the disc of the window around its axis point (0, 0). */
static float inscribed_cutoff(const adv_projector* p)
{
    const float* w = p->window;
    float m = fminf(fminf(-w[0], w[1]), fminf(-w[2], w[3]));
    return m > 0.0f ? glm_deg(atanf(m / p->camera.znear)) : 0.0f;
}

static double smoothstep(double e0, double e1, double x)
{
    double u = (x - e0) / (e1 - e0);
    u = u < 0.0 ? 0.0 : u > 1.0 ? 1.0 : u;
    return u * u * (3.0 - 2.0 * u);
}

adv_result adv_projector_spot_pattern(float* dst, uint32_t size, const adv_projector* p,
                                      const adv_spot_pattern_desc* desc)
{
    ADV_ASSERT(dst && p);
    adv_spot_pattern_desc d = desc ? *desc : (adv_spot_pattern_desc){ 0 };
    if (d.cutoff == 0.0f)
        d.cutoff = inscribed_cutoff(p);
    if (d.penumbra == 0.0f)
        d.penumbra = 0.25f * d.cutoff;
    if (!(d.cutoff > 0.0f && d.cutoff < 90.0f) || !(d.exponent >= 0.0f && d.exponent <= 128.0f) ||
        !isfinite(d.penumbra) || size == 0) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_spot_pattern_desc: cutoff %g, exponent %g, size %u: need a cutoff in "
                 "(0, 90) degrees (the default needs the axis inside the window), an exponent "
                 "in [0, 128] and a size > 0",
                 (double)d.cutoff, (double)d.exponent, size);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    double cut = glm_rad(d.cutoff), inner = d.penumbra < 0.0f ? cut : glm_rad(d.cutoff - d.penumbra);
    for (uint32_t j = 0; j < size; j++) {
        for (uint32_t i = 0; i < size; i++) {
            float dir[3];
            adv_projector_ray(p, ((float)i + 0.5f) / (float)size, ((float)j + 0.5f) / (float)size,
                              dir);
            double c = (double)dir[0] * p->axis[0] + (double)dir[1] * p->axis[1] +
                       (double)dir[2] * p->axis[2];
            double angle = acos(c > 1.0 ? 1.0 : c);
            double edge = d.penumbra < 0.0f ? (angle <= cut ? 1.0 : 0.0)
                                            : smoothstep(cut, inner > 0.0 ? inner : 0.0, angle);
            double v = (d.exponent > 0.0f ? pow(c, d.exponent) : 1.0) * edge;
            dst[(size_t)j * size + i] = (float)v;
        }
    }
    return ADV_OK;
}
