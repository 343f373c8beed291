/* advgl_geom: finding and stitching T-junctions (see advgl/mesh_repair.h, course 3.1 item 2). */
#include "mesh_internal.h"

#include <math.h>
#include <string.h>

/* ---- finding ---------------------------------------------------------------------------- */

void adv__tjunction_list_free(adv__tjunction_list* l)
{
    if (!l)
        return;
    adv_free(l->allocator, l->items);
    *l = (adv__tjunction_list){ 0 };
}

static bool list_push(adv__tjunction_list* l, adv_mesh_tjunction t)
{
    if (l->count == l->capacity) {
        size_t cap = l->capacity ? 2 * l->capacity : 64;
        adv_mesh_tjunction* p = adv_alloc(l->allocator, cap * sizeof *p);
        if (!p)
            return false;
        if (l->count)
            memcpy(p, l->items, l->count * sizeof *p);
        adv_free(l->allocator, l->items);
        l->items = p;
        l->capacity = cap;
    }
    l->items[l->count++] = t;
    return true;
}

typedef struct find_ctx {
    const adv_mesh* m;
    const uint32_t* verts; /* referenced vertices (grid items) */
    double eps;
    uint32_t* stamp; /* per vertex: edge + 1 when already tested against that edge */
    /* the edge being walked */
    uint32_t edge, v0, v1, face;
    double p0[3], d[3], len2;
    adv__tjunction_list* out;
    bool failed;
} find_ctx;

static void vertex_box(void* user, size_t i, double lo[3], double hi[3])
{
    const find_ctx* x = user;
    const float* p = x->m->positions + 3 * (size_t)x->verts[i];
    for (int k = 0; k < 3; k++) {
        lo[k] = (double)p[k] - x->eps;
        hi[k] = (double)p[k] + x->eps;
    }
}

static bool visit_cell(void* user, const uint32_t* items, size_t count, double t0, double t1)
{
    (void)t0, (void)t1;
    find_ctx* x = user;
    double eps2 = x->eps * x->eps;
    for (size_t i = 0; i < count; i++) {
        uint32_t v = x->verts[items[i]];
        if (v == x->v0 || v == x->v1 || x->stamp[v] == x->edge + 1)
            continue;
        x->stamp[v] = x->edge + 1;
        const float* p = x->m->positions + 3 * (size_t)v;
        double w[3] = { p[0] - x->p0[0], p[1] - x->p0[1], p[2] - x->p0[2] };
        double t = (w[0] * x->d[0] + w[1] * x->d[1] + w[2] * x->d[2]) / x->len2;
        if (!(t > 0.0 && t < 1.0))
            continue;
        double off2 = 0.0, a2 = 0.0, b2 = 0.0;
        for (int k = 0; k < 3; k++) {
            double o = w[k] - t * x->d[k], b = w[k] - x->d[k];
            off2 += o * o;
            a2 += w[k] * w[k];
            b2 += b * b;
        }
        if (off2 > eps2 || a2 <= eps2 || b2 <= eps2)
            continue;
        if (!list_push(x->out, (adv_mesh_tjunction){ v, x->v0, x->v1, x->face, (float)t })) {
            x->failed = true;
            return true;
        }
    }
    return false;
}

adv_result adv__tjunctions_find(adv__tjunction_list* out, const adv_mesh* m, const adv__edges* e,
                                double eps, const adv_allocator* a)
{
    ADV_ASSERT(out && m && e);
    *out = (adv__tjunction_list){ .allocator = a };
    if (e->edge_count == 0)
        return ADV_OK;
    size_t nv = m->vertex_count;
    uint32_t* stamp = adv_calloc(a, nv, sizeof *stamp);
    uint32_t* verts = adv_alloc(a, nv * sizeof *verts);
    adv_result r = ADV_ERR_OUT_OF_MEMORY;
    adv__grid grid = { 0 };
    if (!stamp || !verts)
        goto done;
    /* The referenced vertices, their bounds and the mean edge length (the cell size). */
    for (size_t c = 0; c < e->corner_count; c++)
        stamp[m->indices[c]] = 1;
    size_t n = 0;
    double lo[3] = { INFINITY, INFINITY, INFINITY }, hi[3] = { -INFINITY, -INFINITY, -INFINITY };
    for (size_t v = 0; v < nv; v++) {
        if (!stamp[v])
            continue;
        verts[n++] = (uint32_t)v;
        stamp[v] = 0;
        for (int k = 0; k < 3; k++) {
            lo[k] = fmin(lo[k], m->positions[3 * v + k]);
            hi[k] = fmax(hi[k], m->positions[3 * v + k]);
        }
    }
    double total = 0.0;
    for (size_t i = 0; i < e->edge_count; i++) {
        const float* p = m->positions + 3 * (size_t)e->edge_v[2 * i];
        const float* q = m->positions + 3 * (size_t)e->edge_v[2 * i + 1];
        double d0 = (double)q[0] - p[0], d1 = (double)q[1] - p[1], d2 = (double)q[2] - p[2];
        total += sqrt(d0 * d0 + d1 * d1 + d2 * d2);
    }
    double mean = total / (double)e->edge_count;
    if (!(mean > 0.0)) {
        r = ADV_OK; /* every edge has zero length: nothing can lie inside one */
        goto done;
    }
    find_ctx x = { .m = m, .verts = verts, .eps = eps, .stamp = stamp, .out = out };
    double origin[3], extent[3];
    for (int k = 0; k < 3; k++) {
        origin[k] = lo[k] - eps;
        extent[k] = hi[k] - lo[k] + 2.0 * eps;
    }
    r = adv__grid_build(&grid, n, vertex_box, &x, origin, extent, fmax(mean, 4.0 * eps), a);
    if (r != ADV_OK)
        goto done;
    for (size_t i = 0; i < e->edge_count && !x.failed; i++) {
        x.edge = (uint32_t)i;
        x.v0 = e->edge_v[2 * i];
        x.v1 = e->edge_v[2 * i + 1];
        x.face = e->corner_face[e->use_corners[e->use_offsets[i]]];
        const float* p = m->positions + 3 * (size_t)x.v0;
        const float* q = m->positions + 3 * (size_t)x.v1;
        double p1[3];
        for (int k = 0; k < 3; k++) {
            x.p0[k] = p[k];
            p1[k] = q[k];
            x.d[k] = p1[k] - x.p0[k];
        }
        x.len2 = x.d[0] * x.d[0] + x.d[1] * x.d[1] + x.d[2] * x.d[2];
        if (x.len2 <= 4.0 * eps * eps)
            continue;
        size_t first = out->count;
        adv__grid_segment(&grid, x.p0, p1, visit_cell, &x);
        /* This edge's T-vertices in order along it. */
        for (size_t j = first + 1; j < out->count; j++) {
            adv_mesh_tjunction t = out->items[j];
            size_t k = j;
            for (; k > first && out->items[k - 1].t > t.t; k--)
                out->items[k] = out->items[k - 1];
            out->items[k] = t;
        }
    }
    r = x.failed ? ADV_ERR_OUT_OF_MEMORY : ADV_OK;
done:
    if (r == ADV_ERR_OUT_OF_MEMORY) {
        adv_logf(ADV_LOG_ERROR, "out of memory finding the T-junctions of %zu vertices", nv);
        adv__tjunction_list_free(out);
    }
    adv__grid_free(&grid);
    adv_free(a, stamp);
    adv_free(a, verts);
    return r;
}

/* ---- stitching -------------------------------------------------------------------------- */

/* Normal (3), texture coordinate (2) and colour (4) of a -> b at t, in that order; the
 * normal renormalised. Absent attributes are left out. Returns the float count. */
static int interpolate(const adv_mesh* m, uint32_t a, uint32_t b, double t, float* out)
{
    const float* arrays[] = { m->normals, m->texcoords, m->colors };
    const int widths[] = { 3, 2, 4 };
    int n = 0;
    for (int k = 0; k < 3; k++) {
        if (!arrays[k])
            continue;
        const float* x = arrays[k] + (size_t)widths[k] * a;
        const float* y = arrays[k] + (size_t)widths[k] * b;
        for (int i = 0; i < widths[k]; i++)
            out[n + i] = (float)((1.0 - t) * x[i] + t * y[i]);
        if (k == 0) {
            double l =
                sqrt((double)out[0] * out[0] + (double)out[1] * out[1] + (double)out[2] * out[2]);
            for (int i = 0; l > 0.0 && i < 3; i++)
                out[i] = (float)(out[i] / l);
        }
        n += widths[k];
    }
    return n;
}

static int gather(const adv_mesh* m, uint32_t v, float* out)
{
    const float* arrays[] = { m->normals, m->texcoords, m->colors };
    const int widths[] = { 3, 2, 4 };
    int n = 0;
    for (int k = 0; k < 3; k++)
        if (arrays[k]) {
            memcpy(out + n, arrays[k] + (size_t)widths[k] * v, (size_t)widths[k] * sizeof(float));
            n += widths[k];
        }
    return n;
}

static void scatter(adv_mesh* m, uint32_t v, const float* in)
{
    float* arrays[] = { m->normals, m->texcoords, m->colors };
    const int widths[] = { 3, 2, 4 };
    int n = 0;
    for (int k = 0; k < 3; k++)
        if (arrays[k]) {
            memcpy(arrays[k] + (size_t)widths[k] * v, in + n, (size_t)widths[k] * sizeof(float));
            n += widths[k];
        }
}

typedef struct stitch {
    const adv_mesh* src;
    const adv__edges* e;
    const adv__tjunction_list* tj;
    const uint32_t* tj_begin; /* per edge (edge_count + 1): its range in tj->items */
    const uint32_t* insert;   /* per T-junction: the vertex to insert, ADV__NONE: skipped */
    uint32_t* poly;           /* scratch: the face with its inserted vertices */
    uint32_t* from_edge;      /* scratch: per poly entry, 1 when inserted */
} stitch;

/* Build face f with its T-vertices into s->poly; returns its length. *edges_hit: how many of
 * its edges gained a vertex; *opposite: for a triangle with one such edge, the poly position
 * of the corner opposite it. */
static uint32_t build_poly(const stitch* s, size_t f, int* edges_hit, uint32_t* opposite)
{
    const adv_mesh* m = s->src;
    uint32_t b = m->face_offsets[f], end = m->face_offsets[f + 1], n = 0;
    *edges_hit = 0;
    *opposite = 0;
    for (uint32_t c = b; c < end; c++) {
        s->from_edge[n] = 0;
        s->poly[n++] = m->indices[c];
        uint32_t edge = s->e->corner_edge[c];
        if (edge == ADV__NONE || s->tj_begin[edge] == s->tj_begin[edge + 1])
            continue;
        bool forward = m->indices[c] == s->e->edge_v[2 * edge];
        uint32_t lo = s->tj_begin[edge], hi = s->tj_begin[edge + 1], added = 0;
        for (uint32_t i = 0; i < hi - lo; i++) {
            uint32_t j = forward ? lo + i : hi - 1 - i;
            uint32_t v = s->insert[j];
            if (v == ADV__NONE)
                continue;
            bool in_face = false; /* a collinear corner of this face already */
            for (uint32_t k = b; k < end && !in_face; k++)
                in_face = m->indices[k] == s->tj->items[j].vertex || m->indices[k] == v;
            if (in_face)
                continue;
            s->from_edge[n] = 1;
            s->poly[n++] = v;
            added++;
        }
        if (added) {
            ++*edges_hit;
            /* The corner opposite edge (c, c+1) of a triangle is c+2. */
            *opposite = (uint32_t)((c - b + 2) % 3);
        }
    }
    if (end - b == 3 && *edges_hit == 1) { /* the opposite corner's position in poly */
        uint32_t corner = *opposite, seen = 0;
        for (uint32_t i = 0; i < n; i++)
            if (!s->from_edge[i] && seen++ == corner) {
                *opposite = i;
                break;
            }
    }
    return n;
}

adv_result adv_mesh_fix_tjunctions(adv_mesh* dst, const adv_mesh* src,
                                   const adv_mesh_tjunction_desc* desc,
                                   adv_mesh_tjunction_report* report)
{
    ADV_ASSERT(dst && src && dst != src);
    ADV_ASSERT(src->vertex_count == 0 || src->positions);
    adv_mesh_tjunction_desc d = desc ? *desc : (adv_mesh_tjunction_desc){ 0 };
    if (d.tolerance == 0.0f)
        d.tolerance = ADV_MESH_DEFAULT_TOLERANCE;
    if (d.attribute_tolerance == 0.0f)
        d.attribute_tolerance = ADV_MESH_DEFAULT_ATTRIBUTE_TOLERANCE;
    const adv_allocator* a = d.allocator;
    *dst = (adv_mesh){ .allocator = a };
    double eps = d.tolerance < 0.0f ? 0.0 : (double)d.tolerance * adv_mesh_size(src);

    adv__edges e = { 0 };
    adv__tjunction_list tj = { 0 };
    uint32_t *tj_begin = NULL, *insert = NULL, *poly = NULL, *from_edge = NULL;
    adv_result r = adv__edges_build(&e, src, a);
    if (r == ADV_OK)
        r = adv__tjunctions_find(&tj, src, &e, eps, a);
    if (r != ADV_OK)
        goto done;
    r = ADV_ERR_OUT_OF_MEMORY;
    size_t max_face = 3;
    for (size_t f = 0; f < src->face_count; f++)
        max_face = adv_mesh_face_size(src, f) > max_face ? adv_mesh_face_size(src, f) : max_face;
    tj_begin = adv_calloc(a, e.edge_count + 1, sizeof *tj_begin);
    insert = adv_alloc(a, (tj.count ? tj.count : 1) * sizeof *insert);
    poly = adv_alloc(a, (max_face + tj.count) * sizeof *poly);
    from_edge = adv_alloc(a, (max_face + tj.count) * sizeof *from_edge);
    if (!tj_begin || !insert || !poly || !from_edge) {
        adv_logf(ADV_LOG_ERROR, "out of memory stitching %zu T-junctions", tj.count);
        goto done;
    }
    /* Per edge ranges: both lists are sorted by (v0, v1). */
    for (size_t i = 0, j = 0; i < e.edge_count; i++) {
        tj_begin[i] = (uint32_t)j;
        while (j < tj.count && tj.items[j].v0 == e.edge_v[2 * i] &&
               tj.items[j].v1 == e.edge_v[2 * i + 1])
            j++;
        tj_begin[i + 1] = (uint32_t)j;
    }
    /* The vertex each T-junction inserts: itself, or a new one with the edge's attributes. */
    adv_mesh_tjunction_report rp = { 0 };
    size_t nv = src->vertex_count, added = 0;
    for (size_t i = 0; i < e.edge_count; i++) {
        uint32_t prev = ADV__NONE;
        for (uint32_t j = tj_begin[i]; j < tj_begin[i + 1]; j++) {
            const adv_mesh_tjunction* t = tj.items + j;
            insert[j] = ADV__NONE;
            if (prev != ADV__NONE) { /* within eps of the previous: an unwelded duplicate */
                const float* p = src->positions + 3 * (size_t)t->vertex;
                const float* q = src->positions + 3 * (size_t)prev;
                double d0 = (double)p[0] - q[0], d1 = (double)p[1] - q[1], d2 = (double)p[2] - q[2];
                if (d0 * d0 + d1 * d1 + d2 * d2 <= eps * eps)
                    continue;
            }
            prev = t->vertex;
            insert[j] = t->vertex;
            if (d.vertex == ADV_TJUNCTION_MATCH) {
                float want[9], have[9];
                int n = interpolate(src, t->v0, t->v1, t->t, want);
                gather(src, t->vertex, have);
                for (int k = 0; k < n; k++)
                    if (!(fabsf(want[k] - have[k]) <= d.attribute_tolerance)) {
                        insert[j] = (uint32_t)(nv + added++);
                        break;
                    }
            }
            rp.tjunctions_fixed++;
        }
        rp.edges_split += tj_begin[i] != tj_begin[i + 1];
    }
    stitch s = { src, &e, &tj, tj_begin, insert, poly, from_edge };

    /* Pass 1: sizes. */
    size_t out_f = 0, out_i = 0, centroids = 0;
    for (size_t f = 0; f < src->face_count; f++) {
        int hit;
        uint32_t opposite;
        uint32_t n = build_poly(&s, f, &hit, &opposite);
        if (hit == 0 || adv_mesh_face_size(src, f) > 3) {
            out_f++, out_i += n;
        } else if (hit == 1) {
            out_f += n - 2, out_i += 3 * (size_t)(n - 2);
        } else {
            out_f += n, out_i += 3 * (size_t)n, centroids++;
        }
    }
    r = adv_mesh_init(dst, nv + added + centroids, adv_mesh_attribs_of(src), out_f, out_i, a);
    if (r != ADV_OK)
        goto done;
    /* Vertices: the source's, then the attribute-matched copies, then centroids. */
    size_t av = (size_t)(adv_mesh_attribs_of(src) != 0);
    adv_mesh_copy_vertices(dst, src, nv);
    for (size_t j = 0; j < tj.count; j++) {
        uint32_t v = insert[j];
        if (v == ADV__NONE || v < nv)
            continue;
        const adv_mesh_tjunction* t = tj.items + j;
        memcpy(dst->positions + 3 * (size_t)v, src->positions + 3 * (size_t)t->vertex,
               3 * sizeof(float));
        float attr[9];
        interpolate(src, t->v0, t->v1, t->t, attr);
        if (av)
            scatter(dst, v, attr);
    }
    /* Pass 2: faces. */
    size_t fi = 0, ii = 0, next_centroid = nv + added;
    dst->face_offsets[0] = 0;
    for (size_t f = 0; f < src->face_count; f++) {
        int hit;
        uint32_t opposite;
        uint32_t n = build_poly(&s, f, &hit, &opposite);
        if (hit == 0 || adv_mesh_face_size(src, f) > 3) {
            memcpy(dst->indices + ii, poly, n * sizeof *poly); /* n >= 3 */
            ii += n;
            dst->face_offsets[++fi] = (uint32_t)ii;
            rp.faces_extended += hit > 0;
        } else if (hit == 1) { /* fan from the opposite corner: (o, P[i], P[i+1]) */
            for (uint32_t i = 1; i + 1 < n; i++) {
                dst->indices[ii++] = poly[opposite];
                dst->indices[ii++] = poly[(opposite + i) % n];
                dst->indices[ii++] = poly[(opposite + i + 1) % n];
                dst->face_offsets[++fi] = (uint32_t)ii;
            }
            rp.faces_split++;
        } else { /* fan around a new centroid vertex */
            uint32_t cv = (uint32_t)next_centroid++;
            const uint32_t* tri = adv_mesh_face(src, f);
            float attr[9] = { 0 };
            for (int k = 0; k < 3; k++) {
                dst->positions[3 * (size_t)cv + (size_t)k] =
                    (float)(((double)src->positions[3 * (size_t)tri[0] + (size_t)k] +
                             src->positions[3 * (size_t)tri[1] + (size_t)k] +
                             src->positions[3 * (size_t)tri[2] + (size_t)k]) /
                            3.0);
            }
            if (av) {
                float a0[9], a1[9], a2[9];
                int na = gather(src, tri[0], a0);
                gather(src, tri[1], a1);
                gather(src, tri[2], a2);
                for (int k = 0; k < na; k++)
                    attr[k] = (a0[k] + a1[k] + a2[k]) / 3.0f;
                if (src->normals) {
                    float l = sqrtf(attr[0] * attr[0] + attr[1] * attr[1] + attr[2] * attr[2]);
                    for (int k = 0; l > 0.0f && k < 3; k++)
                        attr[k] /= l;
                }
                scatter(dst, cv, attr);
            }
            for (uint32_t i = 0; i < n; i++) {
                dst->indices[ii++] = cv;
                dst->indices[ii++] = poly[i];
                dst->indices[ii++] = poly[(i + 1) % n];
                dst->face_offsets[++fi] = (uint32_t)ii;
            }
            rp.faces_split++;
        }
    }
    ADV_ASSERT(fi == out_f && ii == out_i);
    rp.vertices_added = added + centroids;
    if (report)
        *report = rp;
done:
    if (r != ADV_OK)
        adv_mesh_deinit(dst);
    adv__edges_free(&e);
    adv__tjunction_list_free(&tj);
    adv_free(a, tj_begin);
    adv_free(a, insert);
    adv_free(a, poly);
    adv_free(a, from_edge);
    return r;
}
