/* advgl_geom: what cracks or opens a mesh -- boundary, non-manifold and misoriented edges,
 * degenerate faces, T-junctions, open seams, components (see advgl/mesh_repair.h). */
#include "mesh_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static adv_mesh_edge_info edge_info(const adv_mesh* m, const adv__edges* e, size_t edge)
{
    const uint32_t* use = e->use_corners + e->use_offsets[edge];
    uint32_t n = adv__edge_uses(e, edge), fwd = 0;
    for (uint32_t i = 0; i < n; i++)
        fwd += m->indices[use[i]] == e->edge_v[2 * edge];
    return (adv_mesh_edge_info){ e->edge_v[2 * edge], e->edge_v[2 * edge + 1],
                                 e->corner_face[use[0]], n, fwd };
}

static void check_edges(const adv_mesh* m, const adv__edges* e, const adv__components* cc,
                        adv_mesh_check_report* r, adv_mesh_component_info* comp)
{
    r->edge_count = e->edge_count;
    for (size_t edge = 0; edge < e->edge_count; edge++) {
        adv_mesh_edge_info info = edge_info(m, e, edge);
        const uint32_t* use = e->use_corners + e->use_offsets[edge];
        if (info.use_count == 1) {
            if (r->boundary_edges && r->boundary_edge_count < r->boundary_edges_capacity)
                r->boundary_edges[r->boundary_edge_count] = info;
            r->boundary_edge_count++;
            comp[cc->face_component[info.face]].boundary_edges++;
            continue;
        }
        bool connects = adv__edge_connects(e, edge);
        bool misoriented = connects && info.forward_count != 1;
        if (connects && !misoriented)
            continue;
        if (r->nonmanifold_edges && r->nonmanifold_edge_count < r->nonmanifold_edges_capacity)
            r->nonmanifold_edges[r->nonmanifold_edge_count] = info;
        r->nonmanifold_edge_count++;
        r->misoriented_edge_count += misoriented;
        /* Once per component touching the edge. */
        for (uint32_t i = 0; i < info.use_count; i++) {
            uint32_t id = cc->face_component[e->corner_face[use[i]]];
            bool first = true;
            for (uint32_t j = 0; j < i && first; j++)
                first = cc->face_component[e->corner_face[use[j]]] != id;
            if (!first)
                continue;
            comp[id].nonmanifold_edges++;
            comp[id].misoriented_edges += misoriented;
        }
    }
}

static void check_degenerate(const adv_mesh* m, double eps, adv_mesh_check_report* r,
                             uint32_t* stamp)
{
    for (size_t f = 0; f < m->face_count; f++) {
        const uint32_t* idx = adv_mesh_face(m, f);
        uint32_t n = adv_mesh_face_size(m, f);
        bool bad = false;
        double longest2 = 0.0;
        for (uint32_t k = 0; k < n; k++) {
            bad |= stamp[idx[k]] == f + 1;
            stamp[idx[k]] = (uint32_t)f + 1;
            const float* p = m->positions + 3 * (size_t)idx[k];
            const float* q = m->positions + 3 * (size_t)idx[(k + 1) % n];
            double d0 = (double)q[0] - p[0], d1 = (double)q[1] - p[1], d2 = (double)q[2] - p[2];
            longest2 = fmax(longest2, d0 * d0 + d1 * d1 + d2 * d2);
        }
        if (!bad) { /* twice the area <= eps * longest edge: a height below eps */
            double nrm[3];
            adv__face_normal(m, f, nrm);
            double area2 = sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
            bad = area2 <= eps * sqrt(longest2);
        }
        if (!bad)
            continue;
        if (r->degenerate_faces && r->degenerate_face_count < r->degenerate_faces_capacity)
            r->degenerate_faces[r->degenerate_face_count] = (uint32_t)f;
        r->degenerate_face_count++;
    }
}

typedef struct seam_key {
    uint64_t key; /* (lower class, higher class) of the end positions */
    uint32_t edge;
} seam_key;

static int cmp_seam(const void* a, const void* b)
{
    const seam_key* x = a;
    const seam_key* y = b;
    if (x->key != y->key)
        return (x->key > y->key) - (x->key < y->key);
    return (x->edge > y->edge) - (x->edge < y->edge);
}

static adv_result check_seams(const adv_mesh* m, const adv__edges* e, double eps,
                              adv_mesh_check_report* r, const adv_allocator* a)
{
    size_t nb = 0;
    for (size_t edge = 0; edge < e->edge_count; edge++)
        nb += adv__edge_uses(e, edge) == 1;
    if (nb < 2)
        return ADV_OK;
    uint32_t* cls = adv_alloc(a, m->vertex_count * sizeof *cls);
    seam_key* keys = adv_alloc(a, nb * sizeof *keys);
    adv_result res = ADV_ERR_OUT_OF_MEMORY;
    if (!cls || !keys) {
        adv_logf(ADV_LOG_ERROR, "out of memory checking the seams of %zu boundary edges", nb);
        goto done;
    }
    res = adv__weld_classes(m, eps, true, 0.0f, cls, a);
    if (res != ADV_OK) {
        adv_logf(ADV_LOG_ERROR, "out of memory checking the seams of %zu boundary edges", nb);
        goto done;
    }
    size_t n = 0;
    for (size_t edge = 0; edge < e->edge_count; edge++) {
        if (adv__edge_uses(e, edge) != 1)
            continue;
        uint32_t c0 = cls[e->edge_v[2 * edge]], c1 = cls[e->edge_v[2 * edge + 1]];
        if (c0 == c1)
            continue; /* collapses when welded: not a seam */
        uint32_t lo = c0 < c1 ? c0 : c1, hi = c0 < c1 ? c1 : c0;
        keys[n++] = (seam_key){ (uint64_t)lo << 32 | hi, (uint32_t)edge };
    }
    qsort(keys, n, sizeof *keys, cmp_seam); /* boundary edges only: usually few */
    for (size_t i = 0; i < n;) {
        size_t j = i + 1;
        while (j < n && keys[j].key == keys[i].key)
            j++;
        for (size_t k = i; j - i > 1 && k < j; k++) {
            size_t partner = keys[k == i ? i + 1 : i].edge, edge = keys[k].edge;
            if (r->seams && r->seam_edge_count < r->seams_capacity) {
                adv_mesh_seam s = { e->edge_v[2 * edge], e->edge_v[2 * edge + 1],
                                    e->edge_v[2 * partner], e->edge_v[2 * partner + 1] };
                if (cls[s.w0] != cls[s.v0]) {
                    uint32_t t = s.w0;
                    s.w0 = s.w1, s.w1 = t;
                }
                r->seams[r->seam_edge_count] = s;
            }
            r->seam_edge_count++;
        }
        i = j;
    }
    res = ADV_OK;
done:
    adv_free(a, cls);
    adv_free(a, keys);
    return res;
}

adv_result adv_mesh_check(const adv_mesh* m, const adv_mesh_check_desc* desc,
                          adv_mesh_check_report* report)
{
    ADV_ASSERT(m && report);
    ADV_ASSERT(m->vertex_count == 0 || m->positions);
    adv_mesh_check_desc d = desc ? *desc : (adv_mesh_check_desc){ 0 };
    if (d.checks == 0)
        d.checks = ADV_CHECK_ALL;
    if (d.tolerance == 0.0f)
        d.tolerance = ADV_MESH_DEFAULT_TOLERANCE;
    const adv_allocator* a = d.allocator;
    double eps = d.tolerance < 0.0f ? 0.0 : (double)d.tolerance * adv_mesh_size(m);
    adv_mesh_check_report* r = report;
    r->edge_count = r->boundary_edge_count = r->nonmanifold_edge_count = 0;
    r->misoriented_edge_count = r->degenerate_face_count = r->tjunction_count = 0;
    r->seam_edge_count = r->component_count = r->closed_component_count = 0;

    adv__edges e = { 0 };
    adv__components cc = { 0 };
    adv__tjunction_list tj = { 0 };
    adv_mesh_component_info* comp = NULL;
    uint32_t* stamp = NULL;
    adv_result res = adv__edges_build(&e, m, a);
    if (res != ADV_OK)
        goto done;
    if (d.checks & ADV_CHECK_EDGES) {
        res = adv__components_build(&cc, m, &e, NULL, a);
        if (res != ADV_OK)
            goto done;
        comp = adv_calloc(a, cc.count ? cc.count : 1, sizeof *comp);
        if (!comp) {
            res = ADV_ERR_OUT_OF_MEMORY;
            adv_logf(ADV_LOG_ERROR, "out of memory for %zu components", cc.count);
            goto done;
        }
        uint8_t* closed = adv_alloc(a, cc.count ? cc.count : 1);
        if (!closed) {
            res = ADV_ERR_OUT_OF_MEMORY;
            adv_logf(ADV_LOG_ERROR, "out of memory for %zu components", cc.count);
            goto done;
        }
        adv__components_closed(&e, &cc, closed);
        for (size_t i = 0; i < cc.count; i++)
            comp[i] = (adv_mesh_component_info){ .first_face = cc.faces[cc.offsets[i]],
                                                 .face_count = cc.offsets[i + 1] - cc.offsets[i],
                                                 .closed = closed[i] != 0 };
        adv_free(a, closed);
        check_edges(m, &e, &cc, r, comp);
        r->component_count = cc.count;
        for (size_t i = 0; i < cc.count; i++) {
            r->closed_component_count += comp[i].closed;
            if (r->components && i < r->components_capacity)
                r->components[i] = comp[i];
        }
        if (r->face_components && m->face_count)
            memcpy(r->face_components, cc.face_component, m->face_count * sizeof(uint32_t));
    }
    if (d.checks & ADV_CHECK_DEGENERATE) {
        stamp = adv_calloc(a, m->vertex_count ? m->vertex_count : 1, sizeof *stamp);
        if (!stamp) {
            res = ADV_ERR_OUT_OF_MEMORY;
            adv_logf(ADV_LOG_ERROR, "out of memory checking %zu faces", m->face_count);
            goto done;
        }
        check_degenerate(m, eps, r, stamp);
    }
    if (d.checks & ADV_CHECK_TJUNCTIONS) {
        res = adv__tjunctions_find(&tj, m, &e, eps, a);
        if (res != ADV_OK)
            goto done;
        r->tjunction_count = tj.count;
        if (r->tjunctions) {
            size_t n = tj.count < r->tjunctions_capacity ? tj.count : r->tjunctions_capacity;
            if (n)
                memcpy(r->tjunctions, tj.items, n * sizeof *tj.items);
        }
    }
    if (d.checks & ADV_CHECK_SEAMS)
        res = check_seams(m, &e, eps, r, a);
done:
    adv__edges_free(&e);
    adv__components_free(&cc);
    adv__tjunction_list_free(&tj);
    adv_free(a, comp);
    adv_free(a, stamp);
    return res;
}
