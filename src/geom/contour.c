/* advgl_geom: scalar maps and per-vertex fields for contouring (course 5.11, 5.12); see
 * advgl/contour.h. The texel tables are src/geom/contour_table.c. */
#include <advgl/contour.h>

#include "vec3_internal.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>

adv_contour_map adv_contour_map_iso(float origin, float spacing)
{
    ADV_ASSERT(spacing > 0.0f);
    return (adv_contour_map){ .scale = 1.0f / spacing, .offset = -origin / spacing };
}

adv_contour_map adv_contour_map_range(float lo, float hi)
{
    ADV_ASSERT(lo != hi);
    return (adv_contour_map){ .scale = 1.0f / (hi - lo), .offset = -lo / (hi - lo) };
}

float adv_contour_map_value(adv_contour_map m, float value) { return value * m.scale + m.offset; }

void adv_contour_map_plane(float plane[4], adv_contour_map m, const float n[3], float d)
{
    ADV_ASSERT(plane && n);
    double len = sqrt((double)n[0] * n[0] + (double)n[1] * n[1] + (double)n[2] * n[2]);
    ADV_ASSERT(len > 0.0);
    for (int k = 0; k < 3; k++)
        plane[k] = (float)(m.scale * (double)n[k] / len);
    plane[3] = (float)(m.scale * (double)d / len + m.offset);
}

uint32_t adv_contour_band(adv_contour_map m, uint32_t bands, float value)
{
    ADV_ASSERT(bands >= 1);
    double s = (double)value * m.scale + m.offset;
    double b = floor(s * bands);
    if (!(b >= 0.0)) /* NaN too */
        return 0;
    return b >= bands - 1.0 ? bands - 1 : (uint32_t)b;
}

void adv_contour_field_plane(float* dst, const adv_mesh* m, const float n[3], float d)
{
    ADV_ASSERT(dst && m && n);
    double len = sqrt((double)n[0] * n[0] + (double)n[1] * n[1] + (double)n[2] * n[2]);
    ADV_ASSERT(len > 0.0);
    for (size_t i = 0; i < m->vertex_count; i++) {
        const float* p = m->positions + 3 * i;
        dst[i] =
            (float)(((double)n[0] * p[0] + (double)n[1] * p[1] + (double)n[2] * p[2] + d) / len);
    }
}

void adv_contour_field_point(float* dst, const adv_mesh* m, const float point[3])
{
    ADV_ASSERT(dst && m && point);
    for (size_t i = 0; i < m->vertex_count; i++) {
        const float* p = m->positions + 3 * i;
        double dx = (double)p[0] - point[0], dy = (double)p[1] - point[1],
               dz = (double)p[2] - point[2];
        dst[i] = (float)sqrt(dx * dx + dy * dy + dz * dz);
    }
}

static void sub3(double out[3], const float* a, const float* b)
{
    for (int k = 0; k < 3; k++)
        out[k] = (double)a[k] - b[k];
}

/* A triangle as Moller-Trumbore reads it: a corner and the two edges from it. */
typedef struct ray_tri {
    double a[3], e1[3], e2[3];
} ray_tri;

/* The ray parameter of the hit of o + t dir with triangle tri, or -1. Edges and corners
 * count, with a little slack: a ray through a shared vertex (an antipode on a sphere) must
 * not slip between the triangles around it by rounding. */
#define TOL 1e-9
static double ray_triangle(const double o[3], const double dir[3], const ray_tri* tri)
{
    double pv[3], tv[3], qv[3];
    adv__cross3(pv, dir, tri->e2);
    double det = adv__dot3(tri->e1, pv);
    if (fabs(det) < 1e-300)
        return -1.0;
    double inv = 1.0 / det;
    for (int k = 0; k < 3; k++)
        tv[k] = o[k] - tri->a[k];
    double u = adv__dot3(tv, pv) * inv;
    if (u < -TOL || u > 1.0 + TOL)
        return -1.0;
    adv__cross3(qv, tv, tri->e1);
    double v = adv__dot3(dir, qv) * inv;
    if (v < -TOL || u + v > 1.0 + TOL)
        return -1.0;
    return adv__dot3(tri->e2, qv) * inv;
}

adv_result adv_contour_field_thickness(float* dst, const adv_mesh* m,
                                       const adv_contour_thickness_desc* desc)
{
    ADV_ASSERT(dst && m);
    if (!m->normals) {
        adv_logf(ADV_LOG_ERROR, "adv_contour_field_thickness: the mesh has no normals");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_contour_thickness_desc d = desc ? *desc : (adv_contour_thickness_desc){ 0 };
    double eps = d.epsilon;
    if (eps <= 0.0) {
        float lo[3], hi[3];
        double diag[3] = { 0, 0, 0 };
        if (adv_mesh_bounds(m, lo, hi))
            sub3(diag, hi, lo);
        eps = 1e-4 * sqrt(adv__dot3(diag, diag));
    }
    /* Every face as a fan of triangles, set up once. */
    size_t tris = 0;
    for (size_t f = 0; f < m->face_count; f++) {
        uint32_t count = m->face_offsets[f + 1] - m->face_offsets[f];
        tris += count >= 3 ? count - 2 : 0;
    }
    ray_tri* tri = malloc((tris ? tris : 1) * sizeof *tri);
    if (!tri)
        return ADV_ERR_OUT_OF_MEMORY;
    size_t t = 0;
    for (size_t f = 0; f < m->face_count; f++) {
        const uint32_t* idx = m->indices + m->face_offsets[f];
        uint32_t count = m->face_offsets[f + 1] - m->face_offsets[f];
        const float* a = m->positions + 3 * idx[0];
        for (uint32_t k = 2; k < count; k++, t++) {
            for (int c = 0; c < 3; c++)
                tri[t].a[c] = a[c];
            sub3(tri[t].e1, m->positions + 3 * idx[k - 1], a);
            sub3(tri[t].e2, m->positions + 3 * idx[k], a);
        }
    }
    for (size_t i = 0; i < m->vertex_count; i++) {
        const float* p = m->positions + 3 * i;
        const float* n = m->normals + 3 * i;
        double o[3] = { p[0], p[1], p[2] };
        double dir[3] = { -(double)n[0], -(double)n[1], -(double)n[2] };
        double len = sqrt(adv__dot3(dir, dir));
        double best = DBL_MAX;
        if (len > 0.0) {
            for (int k = 0; k < 3; k++)
                dir[k] /= len;
            for (size_t k = 0; k < tris; k++) {
                double h = ray_triangle(o, dir, &tri[k]);
                if (h > eps && h < best)
                    best = h;
            }
        }
        dst[i] = best == DBL_MAX ? d.miss : (float)best;
    }
    free(tri);
    return ADV_OK;
}

adv_result adv_contour_field_curvature(float* dst, const adv_mesh* m)
{
    ADV_ASSERT(dst && m);
    if (!m->normals) {
        adv_logf(ADV_LOG_ERROR, "adv_contour_field_curvature: the mesh has no normals");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    uint32_t* edges = calloc(m->vertex_count ? m->vertex_count : 1, sizeof *edges);
    double* sum = calloc(m->vertex_count ? m->vertex_count : 1, sizeof *sum);
    if (!edges || !sum) {
        free(edges);
        free(sum);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    /* Each polygon edge, once per face it bounds, at both of its ends. */
    for (size_t f = 0; f < m->face_count; f++) {
        const uint32_t* idx = m->indices + m->face_offsets[f];
        uint32_t count = m->face_offsets[f + 1] - m->face_offsets[f];
        for (uint32_t k = 0; k < count; k++) {
            uint32_t i = idx[k], j = idx[(k + 1) % count];
            double e[3], dn[3];
            sub3(e, m->positions + 3 * j, m->positions + 3 * i);
            sub3(dn, m->normals + 3 * j, m->normals + 3 * i);
            double e2 = adv__dot3(e, e);
            if (!(e2 > 1e-24)) /* duplicated vertices (seams, poles) make no edge */
                continue;
            double kappa = adv__dot3(dn, e) / e2;
            sum[i] += kappa;
            sum[j] += kappa;
            edges[i]++;
            edges[j]++;
        }
    }
    for (size_t i = 0; i < m->vertex_count; i++)
        dst[i] = edges[i] ? (float)(sum[i] / edges[i]) : 0.0f;
    free(edges);
    free(sum);
    return ADV_OK;
}

void adv_contour_field_range(const float* field, size_t count, float* lo, float* hi)
{
    ADV_ASSERT(field && count >= 1 && lo && hi);
    float a = field[0], b = field[0];
    for (size_t i = 1; i < count; i++) {
        a = field[i] < a ? field[i] : a;
        b = field[i] > b ? field[i] : b;
    }
    *lo = a;
    *hi = b;
}

void adv_contour_field_texcoords(float* dst, const float* field, size_t count, adv_contour_map map)
{
    ADV_ASSERT(dst && field);
    for (size_t i = 0; i < count; i++) {
        dst[2 * i] = adv_contour_map_value(map, field[i]);
        dst[2 * i + 1] = 0.0f;
    }
}
