/* advgl_geom: area-light samples, the exact penumbra of a straight edge and the shadow
 * texture projection of Heckbert and Herf (advgl/soft_shadow.h, where they are derived). */
#include <advgl/soft_shadow.h>

#include <advgl/depth_of_field.h>
#include <advgl/projection_shadow.h>

#include <math.h>
#include <string.h>
#include "vec3_internal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- area lights ------------------------------------------------------------------------ */

/* The radical inverse of i in base 2: its bits mirrored about the binary point. */
static double radical_inverse(uint32_t i)
{
    double r = 0.0, f = 0.5;
    for (; i; i >>= 1, f *= 0.5)
        if (i & 1u)
            r += f;
    return r;
}

size_t adv_area_light_pattern(adv_light_sample* dst, size_t capacity, adv_area_light_shape shape,
                              size_t n)
{
    ADV_ASSERT(n >= 1 && n <= ADV_AREA_LIGHT_MAX_SAMPLES && (dst || capacity == 0));
    ADV_ASSERT(shape == ADV_AREA_LIGHT_DISC || shape == ADV_AREA_LIGHT_SQUARE);
    if (capacity < n)
        return n;
    float w = (float)(1.0 / (double)n);
    if (shape == ADV_AREA_LIGHT_DISC) {
        adv_dof_offset lens[ADV_AREA_LIGHT_MAX_SAMPLES]; /* depth of field's lens pattern */
        adv_dof_disc_compute(lens, n, n);
        for (size_t i = 0; i < n; i++)
            dst[i] = (adv_light_sample){ lens[i].x, lens[i].y, w };
        return n;
    }
    for (size_t i = 0; i < n; i++) {
        double x = ((double)i + 0.5) / (double)n;
        double y = radical_inverse((uint32_t)i) + 0.5 / (double)n;
        dst[i] = (adv_light_sample){ (float)(2.0 * x - 1.0), (float)(2.0 * y - 1.0), w };
    }
    return n;
}

/* v minus its component along the unit n. */
static void reject3(double out[3], const double v[3], const double n[3])
{
    double d = adv__dot3(v, n);
    for (int k = 0; k < 3; k++)
        out[k] = v[k] - d * n[k];
}

static void frame(double t[3], double b[3], const adv_area_light* light)
{
    double n[3] = { light->normal[0], light->normal[1], light->normal[2] };
    ADV_ASSERT(adv__normalize3(n)); /* the normal is required */
    double hint[3] = { light->tangent[0], light->tangent[1], light->tangent[2] };
    reject3(t, hint, n);
    if (!adv__normalize3(t)) {
        int axis = 0; /* the world axis least aligned with n: first on ties */
        for (int k = 1; k < 3; k++)
            if (fabs(n[k]) < fabs(n[axis]))
                axis = k;
        double e[3] = { 0, 0, 0 };
        e[axis] = 1.0;
        reject3(t, e, n);
        adv__normalize3(t);
    }
    adv__cross3(b, n, t);
    adv__normalize3(b);
}

void adv_area_light_frame(float tangent[3], float bitangent[3], const adv_area_light* light)
{
    ADV_ASSERT(tangent && bitangent && light);
    double t[3], b[3];
    frame(t, b, light);
    for (int k = 0; k < 3; k++) {
        tangent[k] = (float)t[k];
        bitangent[k] = (float)b[k];
    }
}

size_t adv_area_light_points(adv_light_point* dst, size_t capacity, const adv_area_light* light,
                             size_t n)
{
    ADV_ASSERT(light && n >= 1 && n <= ADV_AREA_LIGHT_MAX_SAMPLES && (dst || capacity == 0));
    ADV_ASSERT(light->radius >= 0.0f);
    if (capacity < n)
        return n;
    double t[3], b[3];
    frame(t, b, light);
    adv_light_sample unit[ADV_AREA_LIGHT_MAX_SAMPLES];
    adv_area_light_pattern(unit, n, light->shape, n);
    for (size_t i = 0; i < n; i++) {
        adv_light_sample s = unit[i];
        adv_light_point* p = &dst[i];
        for (int k = 0; k < 3; k++)
            p->position[k] =
                (float)(light->center[k] + (double)light->radius * (s.x * t[k] + s.y * b[k]));
        p->position[3] = 1.0f;
        p->weight = s.weight;
    }
    return n;
}

/* ---- the exact penumbra ----------------------------------------------------------------- */

double adv_penumbra_disc(double t)
{
    if (t <= -1.0)
        return 1.0;
    if (t >= 1.0)
        return 0.0;
    return (acos(t) - t * sqrt(1.0 - t * t)) / M_PI;
}

double adv_penumbra_square(double t, double angle)
{
    double c = cos(angle), s = sin(angle);
    static const double square[4][2] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 } };
    double poly[8][2];
    int n = 0;
    /* Sutherland-Hodgman against the half-plane x c + y s > t */
    for (int i = 0; i < 4; i++) {
        const double* a = square[i];
        const double* b = square[(i + 1) % 4];
        double fa = a[0] * c + a[1] * s - t, fb = b[0] * c + b[1] * s - t;
        if (fa > 0.0) {
            poly[n][0] = a[0], poly[n][1] = a[1];
            n++;
        }
        if ((fa > 0.0) != (fb > 0.0)) {
            double u = fa / (fa - fb);
            poly[n][0] = a[0] + u * (b[0] - a[0]);
            poly[n][1] = a[1] + u * (b[1] - a[1]);
            n++;
        }
    }
    double area2 = 0.0; /* the shoelace formula */
    for (int i = 0; i < n; i++) {
        const double* p = poly[i];
        const double* q = poly[(i + 1) % n];
        area2 += p[0] * q[1] - q[0] * p[1];
    }
    return fabs(area2) / 8.0;
}

double adv_penumbra_offset(double x, double light_height, double edge_height, double radius)
{
    ADV_ASSERT(edge_height > 0.0 && light_height > edge_height && radius > 0.0);
    return -x * (light_height - edge_height) / (edge_height * radius);
}

/* ---- Heckbert-Herf ---------------------------------------------------------------------- */

typedef struct quad_frame {
    double o[3], n[3], d; /* origin; the plane n . x + d = 0, |n| = 1 */
    double a[3], b[3];    /* the dual basis in the plane: a . u = 1, a . v = 0, b . u = 0, ... */
} quad_frame;

static bool quad_frame_init(quad_frame* f, const adv_shadow_quad* q)
{
    double u[3], v[3];
    for (int k = 0; k < 3; k++) {
        f->o[k] = q->origin[k];
        u[k] = q->u[k];
        v[k] = q->v[k];
    }
    adv__cross3(f->n, u, v);
    double scale = sqrt(adv__dot3(u, u) * adv__dot3(v, v));
    if (!(sqrt(adv__dot3(f->n, f->n)) > 1e-9 * scale) || !adv__normalize3(f->n))
        return false;
    f->d = -adv__dot3(f->n, f->o);
    /* the inverse of the Gram matrix [[u.u, u.v], [u.v, v.v]] */
    double uu = adv__dot3(u, u), uv = adv__dot3(u, v), vv = adv__dot3(v, v),
           det = uu * vv - uv * uv;
    for (int k = 0; k < 3; k++) {
        f->a[k] = (vv * u[k] - uv * v[k]) / det;
        f->b[k] = (uu * v[k] - uv * u[k]) / det;
    }
    return true;
}

/* Row r of a column-major matrix: coefficients of x, y, z and the constant. */
static void set_row(float m[16], int r, const double c[3], double constant)
{
    for (int k = 0; k < 3; k++)
        m[4 * k + r] = (float)c[k];
    m[12 + r] = (float)constant;
}

adv_result adv_shadow_quad_matrix(float out[16], const adv_shadow_quad* quad, const float light[4],
                                  float extent)
{
    ADV_ASSERT(out && quad && light);
    quad_frame f;
    if (!quad_frame_init(&f, quad)) {
        adv_logf(ADV_LOG_ERROR, "adv_shadow_quad_matrix: quad.u and quad.v are parallel or zero");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    float plane[4] = { (float)f.n[0], (float)f.n[1], (float)f.n[2], (float)f.d }, oriented[4];
    if (!adv_projection_shadow_plane(oriented, plane, light)) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_shadow_quad_matrix: the light (%g, %g, %g, %g) is on the "
                 "quad's plane",
                 (double)light[0], (double)light[1], (double)light[2], (double)light[3]);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (oriented[0] * plane[0] + oriented[1] * plane[1] + oriented[2] * plane[2] < 0.0f) {
        for (int k = 0; k < 3; k++)
            f.n[k] = -f.n[k];
        f.d = -f.d;
    }
    float m[16] = { 0 };
    if (light[3] != 0.0f) {
        double l[3] = { light[0] / (double)light[3], light[1] / (double)light[3],
                        light[2] / (double)light[3] };
        double dl = adv__dot3(f.n, l) + f.d; /* > 0: the sample's height above the plane */
        /* w = dl - (n . x + d) */
        double wc[3] = { -f.n[0], -f.n[1], -f.n[2] }, w0 = dl - f.d;
        double lo[3] = { l[0] - f.o[0], l[1] - f.o[1], l[2] - f.o[2] };
        const double* dual[2] = { f.a, f.b };
        for (int r = 0; r < 2; r++) {
            /* s w = (a . (l - o)) w + dl a . (x - l); clip = 2 s w - w */
            double al = adv__dot3(dual[r], lo), c[3];
            for (int k = 0; k < 3; k++)
                c[k] = 2.0 * (dl * dual[r][k] + al * wc[k]) - wc[k];
            set_row(m, r, c, 2.0 * (al * w0 - dl * adv__dot3(dual[r], l)) - w0);
        }
        double wn = 1e-3 * dl, wf = 2.0 * dl;
        double A = (wn + wf) / (wf - wn), B = 2.0 * wn * wf / (wn - wf);
        double zc[3] = { A * wc[0], A * wc[1], A * wc[2] };
        set_row(m, 2, zc, A * w0 + B);
        set_row(m, 3, wc, w0);
    } else {
        if (!(extent > 0.0f) || !isfinite(extent)) {
            adv_logf(ADV_LOG_ERROR,
                     "adv_shadow_quad_matrix: extent %g: a directional light "
                     "needs the occluders' height above the plane, > 0",
                     (double)extent);
            return ADV_ERR_INVALID_ARGUMENT;
        }
        double dir[3] = { light[0], light[1], light[2] };
        adv__normalize3(dir);
        double c = adv__dot3(f.n, dir); /* > 0 */
        const double* dual[2] = { f.a, f.b };
        for (int r = 0; r < 2; r++) {
            /* s = a . (x - (h(x) / c) dir - o); clip = 2 s - 1 */
            double ad = adv__dot3(dual[r], dir) / c, co[3];
            for (int k = 0; k < 3; k++)
                co[k] = 2.0 * (dual[r][k] - ad * f.n[k]);
            set_row(m, r, co, 2.0 * (-ad * f.d - adv__dot3(dual[r], f.o)) - 1.0);
        }
        /* height tau = h(x) / c along the unit direction; z = -tau / extent */
        double zc[3];
        for (int k = 0; k < 3; k++)
            zc[k] = -f.n[k] / (c * extent);
        set_row(m, 2, zc, -f.d / (c * extent));
        double zero[3] = { 0, 0, 0 };
        set_row(m, 3, zero, 1.0);
    }
    memcpy(out, m, sizeof m);
    return ADV_OK;
}

void adv_shadow_quad_planes(float s_plane[4], float t_plane[4], const adv_shadow_quad* quad)
{
    ADV_ASSERT(s_plane && t_plane && quad);
    quad_frame f;
    ADV_ASSERT(quad_frame_init(&f, quad));
    for (int k = 0; k < 3; k++) {
        s_plane[k] = (float)f.a[k];
        t_plane[k] = (float)f.b[k];
    }
    s_plane[3] = (float)-adv__dot3(f.a, f.o);
    t_plane[3] = (float)-adv__dot3(f.b, f.o);
}

adv_result adv_shadow_quad_mesh(adv_mesh* out, const adv_shadow_quad* quad,
                                const adv_allocator* allocator)
{
    ADV_ASSERT(out && quad);
    memset(out, 0, sizeof *out);
    quad_frame f;
    if (!quad_frame_init(&f, quad)) {
        adv_logf(ADV_LOG_ERROR, "adv_shadow_quad_mesh: quad.u and quad.v are parallel or zero");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_result r = adv_mesh_init(out, 4, ADV_MESH_NORMALS | ADV_MESH_TEXCOORDS, 1, 4, allocator);
    if (r != ADV_OK)
        return r;
    static const float st[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    for (int i = 0; i < 4; i++) {
        for (int k = 0; k < 3; k++) {
            out->positions[3 * i + k] =
                quad->origin[k] + st[i][0] * quad->u[k] + st[i][1] * quad->v[k];
            out->normals[3 * i + k] = (float)f.n[k];
        }
        out->texcoords[2 * i] = st[i][0];
        out->texcoords[2 * i + 1] = st[i][1];
        out->indices[i] = (uint32_t)i;
    }
    adv_mesh_set_uniform_faces(out, 4);
    return ADV_OK;
}
