/* The shadow ray caster (see shadow_raycast.h): ground truth for the GL shadow techniques. */
#include "shadow_raycast.h"

#include "csg_raycast.h" /* csg_raycast_id_at */
#include "csg_raycast_shape.h"

#include <advgl/png.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

enum { DEFAULT_SAMPLES = 256 };

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(const double a[3], const double b[3], double out[3])
{
    double r[3] = { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                    a[0] * b[1] - a[1] * b[0] };
    memcpy(out, r, sizeof r);
}

static double normalize3(double v[3])
{
    double len = sqrt(dot3(v, v));
    if (len > 0)
        for (int i = 0; i < 3; i++)
            v[i] /= len;
    return len;
}

/* ---- light samples ------------------------------------------------------------------------ */

void shadow_raycast_disc_pattern(double (*uv)[2], int n)
{
    ADV_ASSERT(uv && n >= 1);
    const double golden = M_PI * (3.0 - sqrt(5.0)); /* 137.508 degrees */
    for (int i = 0; i < n; i++) {
        double r = sqrt((i + 0.5) / n), a = golden * i;
        uv[i][0] = r * cos(a);
        uv[i][1] = r * sin(a);
    }
}

void shadow_raycast_disc_frame(double e1[3], double e2[3], const double c[3], const double p[3])
{
    double w[3] = { p[0] - c[0], p[1] - c[1], p[2] - c[2] };
    if (!(normalize3(w) > 0))
        w[0] = 0, w[1] = 1, w[2] = 0; /* p at the centre: any frame */
    /* e1 across the axis least aligned with w, so the cross product is well conditioned */
    int k = fabs(w[0]) <= fabs(w[1]) && fabs(w[0]) <= fabs(w[2]) ? 0
            : fabs(w[1]) <= fabs(w[2])                           ? 1
                                                                 : 2;
    double a[3] = { 0, 0, 0 };
    a[k] = 1;
    cross3(a, w, e1);
    normalize3(e1);
    cross3(w, e1, e2);
}

/* ---- the caster --------------------------------------------------------------------------- */

typedef struct caster {
    const adv_scene* scene;
    csg_raycast_shape* shapes;
    double (*spheres)[4]; /* bounding sphere of each shape's world box: centre, radius */
    bool* casts;          /* casts shadows */
    size_t count;
    double light[4], radius;
    double spot[3], spot_cos; /* unit spot direction, cos(cutoff); -2 when not a spot */
    int samples;
    double (*uv)[2];
    double offset; /* the shadow ray's start above the surface */
} caster;

static void caster_free(caster* c)
{
    free(c->shapes);
    free(c->spheres);
    free(c->casts);
    free(c->uv);
}

static adv_result caster_init(caster* c, const adv_scene* scene, const shadow_raycast_desc* d)
{
    *c = (caster){ .scene = scene, .count = scene->primitive_count };
    const adv_scene_file_light* l = d->light ? d->light : &scene->lights[0];
    for (int i = 0; i < 4; i++)
        c->light[i] = l->position[i];
    c->radius = l->radius;
    for (int i = 0; i < 3; i++)
        c->spot[i] = l->spot_direction[i];
    bool spot = l->spot_cutoff < 180 && c->light[3] != 0 && normalize3(c->spot) > 0;
    c->spot_cos = spot ? cos(l->spot_cutoff * M_PI / 180) : -2;
    c->samples = c->radius > 0 ? (d->light_samples > 0 ? d->light_samples : DEFAULT_SAMPLES) : 1;
    if (!(c->radius >= 0) || (c->radius > 0 && c->light[3] == 0)) {
        adv_logf(ADV_LOG_ERROR,
                 "shadow_raycast: a light radius (%g) needs a point light (w != 0, w is %g)",
                 c->radius, c->light[3]);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (c->light[3] == 0 && dot3(c->light, c->light) == 0) {
        adv_logf(ADV_LOG_ERROR, "shadow_raycast: the light's direction is zero");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    c->shapes = calloc(c->count + 1, sizeof *c->shapes);
    c->spheres = calloc(c->count + 1, sizeof *c->spheres);
    c->casts = calloc(c->count + 1, sizeof *c->casts);
    c->uv = calloc((size_t)c->samples, sizeof *c->uv);
    if (!c->shapes || !c->spheres || !c->casts || !c->uv)
        return ADV_ERR_OUT_OF_MEMORY;
    for (size_t i = 0; i < c->count; i++) {
        adv_result r = csg_raycast_shape_init(&c->shapes[i], scene, i, "shadow_raycast");
        if (r != ADV_OK)
            return r;
        double h2 = 0;
        for (int k = 0; k < 3; k++) {
            double h = 0.5 * (c->shapes[i].hi[k] - c->shapes[i].lo[k]);
            c->spheres[i][k] = 0.5 * (c->shapes[i].hi[k] + c->shapes[i].lo[k]);
            h2 += h * h;
        }
        c->spheres[i][3] = sqrt(h2) * (1 + 1e-9);
        c->casts[i] = true;
    }
    for (size_t k = 0; k < d->no_shadow_count; k++) {
        if (d->no_shadow[k] >= c->count) {
            adv_logf(ADV_LOG_ERROR, "shadow_raycast: no_shadow[%zu] = %u is not a primitive (%zu)",
                     k, (unsigned)d->no_shadow[k], c->count);
            return ADV_ERR_INVALID_ARGUMENT;
        }
        c->casts[d->no_shadow[k]] = false;
    }
    if (c->radius > 0)
        shadow_raycast_disc_pattern(c->uv, c->samples);
    else
        c->uv[0][0] = c->uv[0][1] = 0;
    double diag = 0;
    for (int k = 0; k < 3; k++) {
        double e = (double)scene->bounds.max[k] - scene->bounds.min[k];
        diag += isfinite(e) && e > 0 ? e * e : 0;
    }
    c->offset = 1e-6 * (diag > 0 ? sqrt(diag) : 1);
    return ADV_OK;
}

static void inverse(const double d[3], double inv[3])
{
    for (int k = 0; k < 3; k++)
        inv[k] = 1.0 / d[k];
}

/* Whether shape i blocks the segment o + t d, 0 < t < t_max (t_max infinite: the ray). */
static bool blocks(const caster* c, size_t i, const double o[3], const double d[3],
                   const double inv_d[3], double t_max)
{
    double t[2 * CSG_RAYCAST_MAX_SPANS];
    int n = csg_raycast_shape_spans(&c->shapes[i], o, d, inv_d, t);
    for (int k = 0; k < n; k++)
        if (t[2 * k + 1] > 0 && t[2 * k] < t_max)
            return true;
    return false;
}

/* Whether caster i's bounding sphere meets the cone from o around the unit axis with half
 * angle `half` (radians), within distance `reach` of o. */
static bool meets_cone(const caster* c, size_t i, const double o[3], const double axis[3],
                       double half, double reach)
{
    const double* s = c->spheres[i];
    double v[3] = { s[0] - o[0], s[1] - o[1], s[2] - o[2] };
    double dist = sqrt(dot3(v, v));
    if (dist <= s[3])
        return true;
    if (dist - s[3] > reach)
        return false;
    double cos_angle = dot3(v, axis) / dist;
    double angle = acos(fmax(-1.0, fmin(1.0, cos_angle)));
    return angle <= half + asin(s[3] / dist);
}

/* Whether the point at q - p from the light sample q is inside the spot's cone (the angle
 * between the spot direction and p - q at most the cutoff). */
static bool in_spot(const caster* c, const double q_minus_p[3])
{
    if (c->spot_cos < -1)
        return true;
    double len = sqrt(dot3(q_minus_p, q_minus_p));
    return len > 0 && -dot3(c->spot, q_minus_p) / len >= c->spot_cos;
}

/* Steps 3 and 4 of the header at p with unit normal n; cand is scratch for count indices. */
static double blocked_at(const caster* c, const double p[3], const double n[3], uint32_t* cand)
{
    double o[3];
    for (int k = 0; k < 3; k++)
        o[k] = p[k] + c->offset * n[k];
    if (c->light[3] == 0) { /* directional: the ray towards the light */
        double d[3] = { c->light[0], c->light[1], c->light[2] }, inv_d[3];
        if (dot3(n, d) <= 0)
            return 1;
        inverse(d, inv_d);
        for (size_t i = 0; i < c->count; i++)
            if (c->casts[i] && blocks(c, i, o, d, inv_d, INFINITY))
                return 1;
        return 0;
    }
    double centre[3] = { c->light[0] / c->light[3], c->light[1] / c->light[3],
                         c->light[2] / c->light[3] };
    double axis[3] = { centre[0] - o[0], centre[1] - o[1], centre[2] - o[2] };
    double dist = normalize3(axis);
    /* the casters whose bounding sphere the light's cone from o can meet */
    double half = c->radius > 0 ? atan2(c->radius, dist) : 0;
    double reach = sqrt(dist * dist + c->radius * c->radius);
    size_t nc = 0;
    for (size_t i = 0; i < c->count; i++)
        if (c->casts[i] && meets_cone(c, i, o, axis, half, reach))
            cand[nc++] = (uint32_t)i;
    double e1[3] = { 0, 0, 0 }, e2[3] = { 0, 0, 0 };
    if (c->radius > 0)
        shadow_raycast_disc_frame(e1, e2, centre, o);
    int blocked = 0;
    for (int s = 0; s < c->samples; s++) {
        double d[3], inv_d[3];
        for (int k = 0; k < 3; k++)
            d[k] = centre[k] + c->radius * (c->uv[s][0] * e1[k] + c->uv[s][1] * e2[k]) - o[k];
        double q_minus_p[3] = { d[0] + o[0] - p[0], d[1] + o[1] - p[1], d[2] + o[2] - p[2] };
        if (dot3(n, q_minus_p) <= 0 || !in_spot(c, q_minus_p)) {
            blocked++;
            continue;
        }
        inverse(d, inv_d);
        for (size_t j = 0; j < nc; j++)
            if (blocks(c, cand[j], o, d, inv_d, 1.0)) {
                blocked++;
                break;
            }
    }
    return (double)blocked / c->samples;
}

/* Step 1: the nearest solid entry along o + t d with 0 < t <= 1; false when none. */
static bool visible(const caster* c, const double o[3], const double d[3], double* t_hit,
                    size_t* prim)
{
    double inv_d[3], best = INFINITY;
    inverse(d, inv_d);
    for (size_t i = 0; i < c->count; i++) {
        double t[2 * CSG_RAYCAST_MAX_SPANS];
        int n = csg_raycast_shape_spans(&c->shapes[i], o, d, inv_d, t);
        for (int k = 0; k < n; k++)
            if (t[2 * k] > 0) {
                if (t[2 * k] <= 1 && t[2 * k] < best)
                    best = t[2 * k], *prim = i;
                break;
            }
    }
    *t_hit = best;
    return best <= 1;
}

static adv_result begin(caster* c, uint32_t** cand, const adv_scene* scene,
                        const shadow_raycast_desc* d)
{
    ADV_ASSERT(scene && d);
    *cand = NULL;
    if (scene->primitive_count > 65535) {
        adv_logf(ADV_LOG_ERROR, "shadow_raycast: %zu primitives; ids hold at most 65535",
                 scene->primitive_count);
        *c = (caster){ 0 };
        return ADV_ERR_LIMIT;
    }
    adv_result r = caster_init(c, scene, d);
    if (r == ADV_OK) {
        *cand = calloc(scene->primitive_count + 1, sizeof **cand);
        r = *cand ? ADV_OK : ADV_ERR_OUT_OF_MEMORY;
    }
    if (r == ADV_OK)
        return ADV_OK;
    caster_free(c);
    *c = (caster){ 0 };
    free(*cand);
    *cand = NULL;
    if (r == ADV_ERR_OUT_OF_MEMORY)
        adv_logf(ADV_LOG_ERROR, "shadow_raycast: out of memory");
    return r;
}

adv_result shadow_raycast_point(double* blocked, const adv_scene* scene,
                                const shadow_raycast_desc* d, const double p[3], const double n[3])
{
    ADV_ASSERT(blocked && p && n);
    *blocked = 0;
    caster c;
    uint32_t* cand;
    adv_result r = begin(&c, &cand, scene, d);
    if (r != ADV_OK)
        return r;
    *blocked = blocked_at(&c, p, n, cand);
    caster_free(&c);
    free(cand);
    return ADV_OK;
}

adv_result shadow_raycast(adv_image* mask, adv_image* ids, const adv_scene* scene,
                          const shadow_raycast_desc* d)
{
    ADV_ASSERT(d && d->width >= 1 && d->height >= 1);
    ADV_ASSERT((d->view == NULL) == (d->proj == NULL));
    if (mask)
        memset(mask, 0, sizeof *mask);
    if (ids)
        memset(ids, 0, sizeof *ids);
    float view[16], proj[16];
    if (!d->view)
        adv_scene_camera_matrices(&scene->camera, (float)d->width / (float)d->height, view, proj);
    double pv[16], inv_pv[16];
    if (!csg_raycast_inverse_pv(d->view ? d->view : view, d->proj ? d->proj : proj, pv, inv_pv)) {
        adv_logf(ADV_LOG_ERROR, "shadow_raycast: proj * view is singular");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    caster c;
    uint32_t* cand;
    adv_result r = begin(&c, &cand, scene, d);
    uint32_t w = (uint32_t)d->width, h = (uint32_t)d->height;
    if (r == ADV_OK && mask)
        r = adv_image_init(mask, w, h, 1, ADV_PIXEL_F32, NULL);
    if (r == ADV_OK && ids)
        r = adv_image_init(ids, w, h, 1, ADV_PIXEL_F32, NULL);
    for (uint32_t y = 0; r == ADV_OK && y < h; y++)
        for (uint32_t x = 0; x < w; x++) {
            double o[3], dir[3], t, p[3], n[3];
            size_t prim = 0;
            csg_raycast_ray(inv_pv, d->width, d->height, x, y, o, dir);
            if (!visible(&c, o, dir, &t, &prim))
                continue; /* background: mask 0, id 0 */
            for (int k = 0; k < 3; k++)
                p[k] = o[k] + t * dir[k];
            csg_raycast_shape_normal(&c.shapes[prim], p, n);
            if (mask)
                adv_image_row_f32(mask, y)[x] = (float)blocked_at(&c, p, n, cand);
            if (ids)
                adv_image_row_f32(ids, y)[x] = (float)(prim + 1) / 65535.0f;
        }
    caster_free(&c); /* zeroed when begin failed */
    free(cand);
    if (r != ADV_OK) {
        if (mask)
            adv_image_deinit(mask);
        if (ids)
            adv_image_deinit(ids);
    }
    return r;
}

/* ---- scoring ------------------------------------------------------------------------------- */

/* Whether every pixel of img within Chebyshev distance m of (x, y) is in the class of
 * (x, y): the same id (ids) or the same side of 0.5 (a mask). */
static bool uniform_around(const adv_image* img, bool is_ids, uint32_t x, uint32_t y, int m)
{
    float v0 = adv_image_get(img, x, y, 0);
    long id0 = is_ids ? csg_raycast_id_at(img, x, y) : 0;
    long x0 = (long)x - m, x1 = (long)x + m, y0 = (long)y - m, y1 = (long)y + m;
    for (long v = y0 < 0 ? 0 : y0; v <= y1 && v < (long)img->height; v++)
        for (long u = x0 < 0 ? 0 : x0; u <= x1 && u < (long)img->width; u++) {
            bool same =
                is_ids ? csg_raycast_id_at(img, (uint32_t)u, (uint32_t)v) == id0
                       : (adv_image_get(img, (uint32_t)u, (uint32_t)v, 0) > 0.5f) == (v0 > 0.5f);
            if (!same)
                return false;
        }
    return true;
}

void shadow_raycast_compare(shadow_raycast_score* out, const adv_image* ref,
                            const adv_image* ids_ref, const adv_image* mask, int silhouette_margin,
                            int boundary_margin)
{
    shadow_raycast_compare_on(out, ref, ids_ref, mask, silhouette_margin, boundary_margin, -1);
}

void shadow_raycast_compare_on(shadow_raycast_score* out, const adv_image* ref,
                               const adv_image* ids_ref, const adv_image* mask,
                               int silhouette_margin, int boundary_margin, long only_id)
{
    ADV_ASSERT(out && ref && mask && silhouette_margin >= 0 && boundary_margin >= 0);
    ADV_ASSERT(only_id < 0 || ids_ref);
    ADV_ASSERT(ref->width == mask->width && ref->height == mask->height);
    ADV_ASSERT(!ids_ref || (ids_ref->width == ref->width && ids_ref->height == ref->height));
    memset(out, 0, sizeof *out);
    out->pixels = (size_t)ref->width * ref->height;
    double sum = 0;
    for (uint32_t y = 0; y < ref->height; y++)
        for (uint32_t x = 0; x < ref->width; x++) {
            if (only_id >= 0 && csg_raycast_id_at(ids_ref, x, y) != only_id)
                continue;
            if (ids_ref && !uniform_around(ids_ref, true, x, y, silhouette_margin))
                continue;
            float r = adv_image_get(ref, x, y, 0), m = adv_image_get(mask, x, y, 0);
            double diff = fabs((double)m - r);
            out->away++;
            sum += diff;
            out->max_abs_diff = fmax(out->max_abs_diff, diff);
            if (!uniform_around(ref, false, x, y, boundary_margin))
                continue;
            out->considered++;
            out->blocked += r > 0.5f;
            if ((m > 0.5f) == (r > 0.5f))
                out->agree++;
            else if (out->mismatch_count < SHADOW_RAYCAST_MISMATCHES)
                out->mismatches[out->mismatch_count++] = (shadow_raycast_mismatch){ x, y, r, m };
        }
    out->agree_fraction = out->considered ? (double)out->agree / (double)out->considered : 0;
    out->mean_abs_diff = out->away ? sum / (double)out->away : 0;
}

adv_result shadow_raycast_write_mask_png(const char* path, const adv_image* mask)
{
    ADV_ASSERT(path && mask);
    adv_image grey;
    adv_result r = adv_image_init(&grey, mask->width, mask->height, 1, ADV_PIXEL_U8, NULL);
    if (r != ADV_OK)
        return r;
    for (uint32_t y = 0; y < mask->height; y++)
        for (uint32_t x = 0; x < mask->width; x++)
            adv_image_set(&grey, x, y, 0, adv_image_get(mask, x, y, 0));
    r = adv_png_write(path, &grey, NULL);
    adv_image_deinit(&grey);
    return r;
}
