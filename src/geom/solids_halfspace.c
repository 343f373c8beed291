/* advgl_geom: a box cut by a plane, the clip "primitive" that caps CSG results (course 3.5
 * done as one more CSG intersection). */
#include <advgl/solids.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MAX_POLY 12 /* a quad clipped by one plane has at most 5 vertices; a cap at most 6 */

typedef struct polygon {
    float p[MAX_POLY][3];
    int n;
} polygon;

typedef struct cut_box {
    float corner[8][3]; /* bit 0: x max, bit 1: y max, bit 2: z max */
    double side[8];     /* plane value at each corner; >= 0 is kept */
} cut_box;

/* The point where box edge (a, b) meets the plane, always computed from the lower-numbered
 * corner so the faces and the cap that share it get bit-identical positions. */
static void edge_point(const cut_box* c, int a, int b, float out[3])
{
    if (a > b) {
        int t = a;
        a = b;
        b = t;
    }
    double t = c->side[a] / (c->side[a] - c->side[b]);
    for (int i = 0; i < 3; i++)
        out[i] = (float)(c->corner[a][i] + t * (c->corner[b][i] - c->corner[a][i]));
}

static void push(polygon* poly, const float p[3])
{
    for (int i = 0; i < poly->n; i++)
        if (memcmp(poly->p[i], p, sizeof poly->p[i]) == 0)
            return; /* a corner on the plane would come twice */
    memcpy(poly->p[poly->n++], p, sizeof poly->p[0]);
}

/* Face `axis`/`hi` of the box clipped to the kept side, its corners in cyclic order. */
static polygon clip_face(const cut_box* c, int axis, int hi)
{
    int u = (axis + 1) % 3, v = (axis + 2) % 3;
    int ring[4];
    const int uv[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    for (int k = 0; k < 4; k++)
        ring[k] = (hi << axis) | (uv[k][0] << u) | (uv[k][1] << v);
    polygon poly = { .n = 0 };
    for (int k = 0; k < 4; k++) {
        int a = ring[k], b = ring[(k + 1) % 4];
        bool in_a = c->side[a] >= 0, in_b = c->side[b] >= 0;
        if (in_a)
            push(&poly, c->corner[a]);
        if (in_a != in_b) {
            float p[3];
            edge_point(c, a, b, p);
            push(&poly, p);
        }
    }
    return poly;
}

/* The cut's outline: every edge point, ordered around their centroid in the plane. */
static polygon cap_polygon(const cut_box* c, const float n[3])
{
    polygon poly = { .n = 0 };
    for (int a = 0; a < 8; a++)
        for (int axis = 0; axis < 3; axis++) {
            int b = a | (1 << axis);
            if (b == a || (c->side[a] >= 0) == (c->side[b] >= 0))
                continue;
            float p[3];
            edge_point(c, a, b, p);
            push(&poly, p);
        }
    double centre[3] = { 0, 0, 0 };
    for (int i = 0; i < poly.n; i++)
        for (int k = 0; k < 3; k++)
            centre[k] += poly.p[i][k] / poly.n;
    /* A basis (e1, e2) of the plane with e1 x e2 = -n: counter-clockwise seen from outside. */
    double e1[3], e2[3],
        ref[3] = { fabs(n[0]) < 0.9 ? 1.0 : 0.0, fabs(n[0]) < 0.9 ? 0.0 : 1.0, 0.0 };
    e1[0] = ref[1] * n[2] - ref[2] * n[1];
    e1[1] = ref[2] * n[0] - ref[0] * n[2];
    e1[2] = ref[0] * n[1] - ref[1] * n[0];
    e2[0] = e1[1] * n[2] - e1[2] * n[1];
    e2[1] = e1[2] * n[0] - e1[0] * n[2];
    e2[2] = e1[0] * n[1] - e1[1] * n[0];
    double angle[MAX_POLY];
    for (int i = 0; i < poly.n; i++) {
        double d[3] = { poly.p[i][0] - centre[0], poly.p[i][1] - centre[1],
                        poly.p[i][2] - centre[2] };
        angle[i] = atan2(d[0] * e2[0] + d[1] * e2[1] + d[2] * e2[2],
                         d[0] * e1[0] + d[1] * e1[1] + d[2] * e1[2]);
    }
    for (int i = 1; i < poly.n; i++) /* insertion sort by angle */
        for (int j = i; j > 0 && angle[j - 1] > angle[j]; j--) {
            double ta = angle[j];
            angle[j] = angle[j - 1];
            angle[j - 1] = ta;
            float tp[3];
            memcpy(tp, poly.p[j], sizeof tp);
            memcpy(poly.p[j], poly.p[j - 1], sizeof tp);
            memcpy(poly.p[j - 1], tp, sizeof tp);
        }
    return poly;
}

/* Newell normal of a polygon (not normalised). */
static void polygon_normal(const polygon* poly, double out[3])
{
    out[0] = out[1] = out[2] = 0;
    for (int i = 0; i < poly->n; i++) {
        const float* a = poly->p[i];
        const float* b = poly->p[(i + 1) % poly->n];
        out[0] += ((double)a[1] - b[1]) * ((double)a[2] + b[2]);
        out[1] += ((double)a[2] - b[2]) * ((double)a[0] + b[0]);
        out[2] += ((double)a[0] - b[0]) * ((double)a[1] + b[1]);
    }
}

/* Append poly as a fan of triangles with its own vertices and its facet normal, reversed
 * when its winding disagrees with `outward`. */
static void emit(adv_mesh* m, size_t* v, size_t* t, const polygon* poly, const double outward[3])
{
    double nn[3];
    polygon_normal(poly, nn);
    bool flip = nn[0] * outward[0] + nn[1] * outward[1] + nn[2] * outward[2] < 0;
    double len = sqrt(outward[0] * outward[0] + outward[1] * outward[1] + outward[2] * outward[2]);
    size_t base = *v;
    for (int i = 0; i < poly->n; i++) {
        memcpy(m->positions + 3 * *v, poly->p[flip ? poly->n - 1 - i : i], 3 * sizeof(float));
        for (int k = 0; k < 3; k++)
            m->normals[3 * *v + k] = (float)(outward[k] / len);
        (*v)++;
    }
    for (int i = 1; i + 1 < poly->n; i++) {
        uint32_t* tri = m->indices + 3 * *t;
        tri[0] = (uint32_t)base;
        tri[1] = (uint32_t)(base + i);
        tri[2] = (uint32_t)(base + i + 1);
        (*t)++;
    }
}

adv_result adv_solid_halfspace(adv_mesh* out, const adv_box3* box, const float plane[4],
                               const adv_allocator* allocator)
{
    ADV_ASSERT(out && box && plane);
    *out = (adv_mesh){ 0 };
    double nlen = sqrt((double)plane[0] * plane[0] + (double)plane[1] * plane[1] +
                       (double)plane[2] * plane[2]);
    if (!(nlen > 0) || !isfinite(nlen) || !isfinite(plane[3])) {
        adv_logf(ADV_LOG_ERROR,
                 "clip plane %g,%g,%g,%g: the normal (a, b, c) must be finite and non-zero",
                 plane[0], plane[1], plane[2], plane[3]);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    float n[3] = { (float)(plane[0] / nlen), (float)(plane[1] / nlen), (float)(plane[2] / nlen) };
    cut_box c;
    int kept = 0;
    for (int i = 0; i < 8; i++) {
        for (int k = 0; k < 3; k++)
            c.corner[i][k] = (i >> k) & 1 ? box->max[k] : box->min[k];
        c.side[i] = (plane[0] * (double)c.corner[i][0] + plane[1] * (double)c.corner[i][1] +
                     plane[2] * (double)c.corner[i][2] + plane[3]) /
                    nlen;
        kept += c.side[i] >= 0;
    }
    if (kept == 0) {
        adv_logf(ADV_LOG_ERROR, "clip plane %g,%g,%g,%g keeps nothing of the scene", plane[0],
                 plane[1], plane[2], plane[3]);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    polygon faces[7];
    double normals[7][3] = { { 0 } };
    int count = 0;
    for (int axis = 0; axis < 3; axis++)
        for (int hi = 0; hi < 2; hi++) {
            polygon f = clip_face(&c, axis, hi);
            if (f.n < 3)
                continue;
            faces[count] = f;
            normals[count][axis] = hi ? 1.0 : -1.0;
            count++;
        }
    polygon cap = cap_polygon(&c, n);
    if (cap.n >= 3) {
        faces[count] = cap;
        for (int k = 0; k < 3; k++)
            normals[count][k] = -n[k];
        count++;
    }
    size_t vertices = 0, triangles = 0;
    for (int i = 0; i < count; i++) {
        vertices += (size_t)faces[i].n;
        triangles += (size_t)faces[i].n - 2;
    }
    adv_result r =
        adv_mesh_init(out, vertices, ADV_MESH_NORMALS, triangles, 3 * triangles, allocator);
    if (r != ADV_OK)
        return r;
    adv_mesh_set_uniform_faces(out, 3);
    size_t v = 0, t = 0;
    for (int i = 0; i < count; i++)
        emit(out, &v, &t, &faces[i], normals[i]);
    return ADV_OK;
}
