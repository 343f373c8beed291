/* advgl_geom: welding coincident vertices through a spatial hash, or identical ones through a
 * hash of their bits (ADV_WELD_EXACT); see advgl/mesh_repair.h. */
#include "mesh_internal.h"

#include <math.h>
#include <string.h>

static bool attributes_agree(const adv_mesh* m, size_t a, size_t b, float tol)
{
    const float* arrays[] = { m->normals, m->texcoords, m->colors };
    const size_t widths[] = { 3, 2, 4 };
    for (int k = 0; k < 3; k++) {
        if (!arrays[k])
            continue;
        const float* x = arrays[k] + widths[k] * a;
        const float* y = arrays[k] + widths[k] * b;
        for (size_t i = 0; i < widths[k]; i++)
            if (!(fabsf(x[i] - y[i]) <= tol))
                return false;
    }
    return true;
}

/* Cells are packed 21 bits per axis (coordinates stay below 2^20, see below) + 1; 0: empty. */
static uint64_t cell_key(int64_t x, int64_t y, int64_t z)
{
    return ((uint64_t)x | (uint64_t)y << 21 | (uint64_t)z << 42) + 1u;
}

typedef struct weld_slot_entry {
    uint64_t key;
    uint32_t head; /* the cell's most recent representative; chained through next[] */
} weld_slot_entry;

typedef struct weld_hash {
    size_t mask;
    weld_slot_entry* slot;
} weld_hash;

/* The slot of key: its own or the empty one where it would go. */
static weld_slot_entry* weld_slot(const weld_hash* h, uint64_t key)
{
    uint64_t x = key; /* murmur3's finaliser: every key bit reaches the low bits */
    x = (x ^ (x >> 33)) * 0xFF51AFD7ED558CCDull;
    x = (x ^ (x >> 33)) * 0xC4CEB9FE1A85EC53ull;
    size_t s = (size_t)(x ^ (x >> 33)) & h->mask;
    while (h->slot[s].key != 0 && h->slot[s].key != key)
        s = (s + 1) & h->mask;
    return h->slot + s;
}

adv_result adv__weld_classes(const adv_mesh* m, double eps, bool positions_only, float attr_tol,
                             uint32_t* rep, const adv_allocator* a)
{
    ADV_ASSERT(m && rep);
    size_t n = m->vertex_count;
    if (n == 0)
        return ADV_OK;
    float lo[3], hi[3];
    adv_mesh_bounds(m, lo, hi);
    double diag = adv_mesh_size(m);
    if (!(eps >= 0.0))
        eps = 0.0;
    /* Cells well above eps, so that a vertex is rarely near a face of its cell (1 in 16 per
     * axis), yet small enough that distinct vertices seldom share one; never more than 2^19
     * per axis. */
    double cell = fmax(32.0 * eps, diag * 0x1p-19);
    if (!(cell > 0.0))
        cell = 1.0;
    weld_hash h = { 0 };
    size_t slots = 16;
    while (slots < 2 * n)
        slots *= 2;
    h.mask = slots - 1;
    h.slot = adv_calloc(a, slots, sizeof *h.slot);
    uint32_t* next = adv_alloc(a, n * sizeof *next);
    if (!h.slot || !next) {
        adv_free(a, h.slot);
        adv_free(a, next);
        return ADV_ERR_OUT_OF_MEMORY; /* the caller says what it was doing */
    }
    double eps2 = eps * eps;
    for (size_t v = 0; v < n; v++) {
        const float* p = m->positions + 3 * v;
        int64_t c[3];
        int near[3]; /* -1, 0, +1: the neighbouring cell across the near face, if any */
        for (int k = 0; k < 3; k++) {
            double u = ((double)p[k] - lo[k]) / cell;
            double f = floor(u);
            c[k] = (int64_t)f;
            near[k] = (u - f) * cell <= eps && f > 0.0 ? -1 : (f + 1.0 - u) * cell <= eps ? 1 : 0;
        }
        uint32_t best = ADV__NONE;
        weld_slot_entry* home = NULL;
        for (int dz = 0; dz <= (near[2] != 0); dz++)
            for (int dy = 0; dy <= (near[1] != 0); dy++)
                for (int dx = 0; dx <= (near[0] != 0); dx++) {
                    weld_slot_entry* e =
                        weld_slot(&h, cell_key(c[0] + dx * near[0], c[1] + dy * near[1],
                                               c[2] + dz * near[2]));
                    if (!home)
                        home = e; /* the first probe is v's own cell */
                    if (e->key == 0)
                        continue;
                    for (uint32_t r = e->head; r != ADV__NONE; r = next[r]) {
                        if (r >= best)
                            continue;
                        const float* q = m->positions + 3 * (size_t)r;
                        double d0 = (double)p[0] - q[0], d1 = (double)p[1] - q[1],
                               d2 = (double)p[2] - q[2];
                        if (d0 * d0 + d1 * d1 + d2 * d2 <= eps2 &&
                            (positions_only || attributes_agree(m, v, r, attr_tol)))
                            best = r;
                    }
                }
        if (best != ADV__NONE) {
            rep[v] = best;
            continue;
        }
        rep[v] = (uint32_t)v;
        if (home->key == 0) {
            home->key = cell_key(c[0], c[1], c[2]);
            home->head = ADV__NONE;
        }
        next[v] = home->head;
        home->head = (uint32_t)v;
    }
    adv_free(a, h.slot);
    adv_free(a, next);
    return ADV_OK;
}

/* ---- ADV_WELD_EXACT: identical bits (-0.0 as +0.0), found through a hash ---------------- */

/* The bits of a component as the exact mode compares them. */
static uint32_t exact_bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u == 0x80000000u ? 0u : u;
}

/* The components of vertex v that exact mode compares (position, then each attribute the
 * mesh has); returns how many (at most 12). */
static size_t exact_key(const adv_mesh* m, size_t v, uint32_t key[12])
{
    const float* arrays[] = { m->positions, m->normals, m->texcoords, m->colors };
    const size_t widths[] = { 3, 3, 2, 4 };
    size_t n = 0;
    for (int k = 0; k < 4; k++)
        if (arrays[k])
            for (size_t i = 0; i < widths[k]; i++)
                key[n++] = exact_bits(arrays[k][widths[k] * v + i]);
    return n;
}

/* rep[v] = the first vertex identical to v (v itself when it is the first). */
static adv_result exact_classes(const adv_mesh* m, uint32_t* rep, const adv_allocator* a)
{
    size_t n = m->vertex_count;
    if (n == 0)
        return ADV_OK;
    size_t slots = 16;
    while (slots < 2 * n)
        slots *= 2;
    uint32_t* slot = adv_alloc(a, slots * sizeof *slot); /* a first vertex, or ADV__NONE */
    if (!slot)
        return ADV_ERR_OUT_OF_MEMORY; /* adv_mesh_weld says so */
    memset(slot, 0xFF, slots * sizeof *slot);
    for (size_t v = 0; v < n; v++) {
        uint32_t key[12], other[12];
        size_t len = exact_key(m, v, key);
        uint64_t x = 0x9E3779B97F4A7C15ull; /* each component mixed in by murmur3's finaliser */
        for (size_t i = 0; i < len; i++) {
            x = (x ^ key[i] ^ (x >> 33)) * 0xFF51AFD7ED558CCDull;
            x = (x ^ (x >> 33)) * 0xC4CEB9FE1A85EC53ull;
        }
        size_t s = (size_t)(x ^ (x >> 33)) & (slots - 1);
        for (;; s = (s + 1) & (slots - 1)) {
            uint32_t r = slot[s];
            if (r == ADV__NONE) {
                slot[s] = rep[v] = (uint32_t)v;
                break;
            }
            exact_key(m, r, other);
            if (memcmp(key, other, len * sizeof *key) == 0) {
                rep[v] = r;
                break;
            }
        }
    }
    adv_free(a, slot);
    return ADV_OK;
}

/* ---- the weld --------------------------------------------------------------------------- */

static void copy_vertex(adv_mesh* dst, size_t i, const adv_mesh* src, size_t v)
{
    memcpy(dst->positions + 3 * i, src->positions + 3 * v, 3 * sizeof(float));
    if (src->normals)
        memcpy(dst->normals + 3 * i, src->normals + 3 * v, 3 * sizeof(float));
    if (src->texcoords)
        memcpy(dst->texcoords + 2 * i, src->texcoords + 2 * v, 2 * sizeof(float));
    if (src->colors)
        memcpy(dst->colors + 4 * i, src->colors + 4 * v, 4 * sizeof(float));
}

adv_result adv_mesh_weld(adv_mesh* dst, const adv_mesh* src, const adv_mesh_weld_desc* desc,
                         adv_mesh_weld_report* report)
{
    ADV_ASSERT(dst && src && dst != src);
    ADV_ASSERT(src->vertex_count == 0 || src->positions);
    ADV_ASSERT(src->face_count == 0 || (src->face_offsets && src->indices));
    adv_mesh_weld_desc d = desc ? *desc : (adv_mesh_weld_desc){ 0 };
    ADV_ASSERT(d.mode == ADV_WELD_TOLERANCE || d.mode == ADV_WELD_EXACT);
    ADV_ASSERT(d.mode != ADV_WELD_EXACT ||
               (d.tolerance == 0.0f && d.attribute_tolerance == 0.0f && !d.positions_only));
    bool exact = d.mode == ADV_WELD_EXACT;
    if (d.tolerance == 0.0f)
        d.tolerance = ADV_MESH_DEFAULT_TOLERANCE;
    if (d.attribute_tolerance == 0.0f)
        d.attribute_tolerance = ADV_MESH_DEFAULT_ATTRIBUTE_TOLERANCE;
    if (d.attribute_tolerance < 0.0f)
        d.attribute_tolerance = 0.0f;
    const adv_allocator* a = d.allocator;
    *dst = (adv_mesh){ .allocator = a };

    size_t nv = src->vertex_count, nf = src->face_count;
    size_t ni = nf ? src->face_offsets[nf] : 0;
    double eps = d.tolerance < 0.0f ? 0.0 : (double)d.tolerance * adv_mesh_size(src);
    uint32_t* rep = adv_alloc(a, (nv ? nv : 1) * sizeof *rep);
    uint32_t* stamp = adv_calloc(a, nv ? nv : 1, sizeof *stamp);
    uint32_t* offsets = adv_alloc(a, (nf + 1) * sizeof *offsets);
    uint32_t* indices = adv_alloc(a, (ni ? ni : 1) * sizeof *indices);
    adv_result r = ADV_ERR_OUT_OF_MEMORY;
    if (rep && stamp && offsets && indices)
        r = exact ? exact_classes(src, rep, a)
                  : adv__weld_classes(src, eps, d.positions_only, d.attribute_tolerance, rep, a);
    if (r != ADV_OK) {
        adv_logf(ADV_LOG_ERROR, "%s: out of memory welding %zu vertices",
                 d.label ? d.label : "adv_mesh_weld", nv);
        goto done;
    }
    /* Representatives keep source order; rep[v] becomes v's output index. */
    size_t out_v = 0;
    for (size_t v = 0; v < nv; v++)
        rep[v] = rep[v] == v ? (uint32_t)out_v++ : rep[rep[v]];

    adv_mesh_weld_report rp = { 0 };
    size_t out_f = 0, out_i = 0;
    offsets[0] = 0;
    for (size_t f = 0; f < nf; f++) {
        uint32_t b = src->face_offsets[f], e = src->face_offsets[f + 1];
        ADV_ASSERT(e >= b + 3 && e <= ni);
        size_t start = out_i;
        for (uint32_t k = b; k < e; k++) {
            ADV_ASSERT(src->indices[k] < nv);
            uint32_t w = rep[src->indices[k]];
            if (exact || out_i == start || indices[out_i - 1] != w)
                indices[out_i++] = w;
        }
        while (!exact && out_i - start > 1 && indices[out_i - 1] == indices[start])
            out_i--;
        size_t kept = out_i - start;
        if (kept < 3) {
            out_i = start;
            if (report && report->dropped_faces &&
                rp.faces_dropped < report->dropped_faces_capacity)
                report->dropped_faces[rp.faces_dropped] = (uint32_t)f;
            rp.faces_dropped++;
            continue;
        }
        rp.faces_shrunk += kept < e - b;
        bool pinched = false;
        for (size_t k = start; k < out_i; k++) {
            pinched |= stamp[indices[k]] == f + 1;
            stamp[indices[k]] = (uint32_t)f + 1;
        }
        rp.faces_pinched += pinched;
        offsets[++out_f] = (uint32_t)out_i;
    }
    r = adv_mesh_init(dst, out_v, adv_mesh_attribs_of(src), out_f, out_i, a);
    if (r != ADV_OK)
        goto done;
    for (size_t v = 0, i = 0; v < nv; v++)
        if (rep[v] == i)
            copy_vertex(dst, i++, src, v);
    memcpy(dst->face_offsets, offsets, (out_f + 1) * sizeof *offsets);
    if (out_i)
        memcpy(dst->indices, indices, out_i * sizeof *indices);
    if (report) {
        report->vertices_merged = nv - out_v;
        report->faces_dropped = rp.faces_dropped;
        report->faces_shrunk = rp.faces_shrunk;
        report->faces_pinched = rp.faces_pinched;
        if (report->remap && nv)
            memcpy(report->remap, rep, nv * sizeof *rep);
    }
done:
    adv_free(a, rep);
    adv_free(a, stamp);
    adv_free(a, offsets);
    adv_free(a, indices);
    return r;
}
