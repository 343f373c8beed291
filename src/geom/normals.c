/* advgl_geom: facet normals and smooth normals with hard edges (see advgl/normals.h). */
#include <advgl/normals.h>

#include <math.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define NONE         UINT32_MAX
#define NON_MANIFOLD (UINT32_MAX - 1)

/* ---- facet normals ------------------------------------------------------------------------ */

static float store_unit(float dst[3], double x, double y, double z)
{
    double l = sqrt(x * x + y * y + z * z);
    if (!(l > 0.0) || !isfinite(l)) {
        dst[0] = dst[1] = dst[2] = 0.0f;
        return 0.0f;
    }
    dst[0] = (float)(x / l);
    dst[1] = (float)(y / l);
    dst[2] = (float)(z / l);
    return (float)l;
}

float adv_normal_triangle(float dst[3], const float p0[3], const float p1[3], const float p2[3])
{
    ADV_ASSERT(dst && p0 && p1 && p2);
    /* The course's Figure 4 code: edge vectors from v1, V12 x V10. */
    double x10 = (double)p1[0] - p0[0], y10 = (double)p1[1] - p0[1], z10 = (double)p1[2] - p0[2];
    double x12 = (double)p1[0] - p2[0], y12 = (double)p1[1] - p2[1], z12 = (double)p1[2] - p2[2];
    return store_unit(dst, z10 * y12 - y10 * z12, x10 * z12 - z10 * x12, y10 * x12 - x10 * y12);
}

float adv_normal_quad(float dst[3], const float p0[3], const float p1[3], const float p2[3],
                      const float p3[3])
{
    ADV_ASSERT(dst && p0 && p1 && p2 && p3);
    /* Figure 5: the diagonals V20 and V13, V13 x V20. */
    double x20 = (double)p2[0] - p0[0], y20 = (double)p2[1] - p0[1], z20 = (double)p2[2] - p0[2];
    double x13 = (double)p1[0] - p3[0], y13 = (double)p1[1] - p3[1], z13 = (double)p1[2] - p3[2];
    return store_unit(dst, z20 * y13 - y20 * z13, x20 * z13 - z20 * x13, y20 * x13 - x20 * y13);
}

float adv_normal_newell(float dst[3], const float* positions, const uint32_t* indices, size_t count)
{
    ADV_ASSERT(dst && positions && count >= 3);
    double n[3] = { 0, 0, 0 };
    for (size_t i = 0; i < count; i++) {
        size_t j = i + 1 == count ? 0 : i + 1;
        const float* a = positions + 3 * (size_t)(indices ? indices[i] : i);
        const float* b = positions + 3 * (size_t)(indices ? indices[j] : j);
        n[0] += ((double)a[1] - b[1]) * ((double)a[2] + b[2]);
        n[1] += ((double)a[2] - b[2]) * ((double)a[0] + b[0]);
        n[2] += ((double)a[0] - b[0]) * ((double)a[1] + b[1]);
    }
    return store_unit(dst, n[0], n[1], n[2]);
}

float adv_mesh_face_normal(float dst[3], const adv_mesh* m, size_t f)
{
    ADV_ASSERT(m && f < m->face_count);
    const uint32_t* q = adv_mesh_face(m, f);
    uint32_t n = adv_mesh_face_size(m, f);
    const float* p = m->positions;
    if (n == 3)
        return adv_normal_triangle(dst, p + 3 * (size_t)q[0], p + 3 * (size_t)q[1],
                                   p + 3 * (size_t)q[2]);
    if (n == 4)
        return adv_normal_quad(dst, p + 3 * (size_t)q[0], p + 3 * (size_t)q[1],
                               p + 3 * (size_t)q[2], p + 3 * (size_t)q[3]);
    return adv_normal_newell(dst, p, q, n);
}

size_t adv_mesh_facet_normals(float* dst, size_t dst_capacity, const adv_mesh* m)
{
    ADV_ASSERT(dst && m && dst_capacity >= m->face_count);
    for (size_t f = 0; f < m->face_count; f++)
        adv_mesh_face_normal(dst + 3 * f, m, f);
    return m->face_count;
}

/* ---- smooth normals: scratch ------------------------------------------------------------- */

typedef enum edge_kind { EDGE_SOFT = 1, EDGE_HARD, EDGE_CUT } edge_kind;

/* An undirected edge between two positions, by the start corners of its half-edges. */
typedef struct edge {
    uint32_t h1; /* the lowest start corner */
    uint32_t h2; /* the other one, NONE (a border) or NON_MANIFOLD (three or more) */
} edge;

typedef struct scratch {
    const adv_allocator* a;
    uint32_t* pid;        /* per vertex: position id (bit-identical positions share one) */
    uint32_t* pos_vertex; /* per position: its first vertex */
    uint32_t* face_of;    /* per corner */
    uint32_t* cpos;       /* per corner: its position, the next corner's, the previous one's */
    uint32_t* npos;
    uint32_t* ppos;
    uint32_t* pos_first; /* position -> corners (CSR) */
    uint32_t* pos_corners;
    float* fn;   /* per face: unit facet normal */
    float* area; /* per face: area (area weighting only) */
    edge* edges;
    uint8_t* kind; /* edge_kind per edge */
    size_t edge_count;
    uint8_t* hard_count;  /* per position, saturating at 2 */
    uint8_t* open;        /* per position: a border or non-manifold edge touches it */
    uint32_t* hard_other; /* per position: the far end of its (only) hard edge */
    uint32_t* cut_edge;   /* per position: the extra cut of step 4, or NONE */
    float* cut_dot;
    uint32_t* parent;   /* per corner: union-find, then the group id */
    uint32_t* root_gid; /* per corner root: group id */
    float* acc;         /* per group: normal sum */
    uint32_t* v_first;  /* vertex -> corners (CSR) */
    uint32_t* v_corners;
    uint32_t* stamp;  /* per group */
    uint32_t* new_id; /* per group */
} scratch;

#define SCRATCH_FREE(s, field) (adv_free((s)->a, (s)->field), (s)->field = NULL)

static void scratch_free(scratch* s)
{
    SCRATCH_FREE(s, pid), SCRATCH_FREE(s, pos_vertex), SCRATCH_FREE(s, face_of);
    SCRATCH_FREE(s, cpos), SCRATCH_FREE(s, npos), SCRATCH_FREE(s, ppos);
    SCRATCH_FREE(s, pos_first), SCRATCH_FREE(s, pos_corners), SCRATCH_FREE(s, fn);
    SCRATCH_FREE(s, area), SCRATCH_FREE(s, edges), SCRATCH_FREE(s, kind);
    SCRATCH_FREE(s, hard_count), SCRATCH_FREE(s, open), SCRATCH_FREE(s, hard_other);
    SCRATCH_FREE(s, cut_edge), SCRATCH_FREE(s, cut_dot), SCRATCH_FREE(s, parent);
    SCRATCH_FREE(s, root_gid), SCRATCH_FREE(s, acc), SCRATCH_FREE(s, v_first);
    SCRATCH_FREE(s, v_corners), SCRATCH_FREE(s, stamp), SCRATCH_FREE(s, new_id);
}

/* count elements of elem bytes; zeroed only when asked (most arrays are written in full). */
static void* scratch_array(scratch* s, size_t count, size_t elem, bool zero, bool* ok)
{
    if (!*ok)
        return NULL;
    count = count ? count : 1;
    size_t bytes;
    void* p = NULL;
    if (zero)
        p = adv_calloc(s->a, count, elem);
    else if (adv_size_mul(&bytes, count, elem))
        p = adv_alloc(s->a, bytes);
    *ok = p != NULL;
    return p;
}

static uint64_t mix64(uint64_t k)
{
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdull;
    k ^= k >> 33;
    k *= 0xc4ceb9fe1a85ec53ull;
    k ^= k >> 33;
    return k;
}

static uint32_t float_bits(float f)
{
    if (f == 0.0f)
        f = 0.0f; /* -0 and +0 are one position */
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}

/* 1. Position ids: vertices with bit-identical positions share one. Returns the count. */
static uint32_t weld_positions(scratch* s, const adv_mesh* m, bool* ok)
{
    size_t cap = 16;
    while (cap < 2 * m->vertex_count)
        cap <<= 1;
    uint32_t* table = scratch_array(s, cap, sizeof(uint32_t), false, ok);
    s->pid = scratch_array(s, m->vertex_count, sizeof(uint32_t), false, ok);
    s->pos_vertex = scratch_array(s, m->vertex_count, sizeof(uint32_t), false, ok);
    if (!*ok) {
        adv_free(s->a, table);
        return 0;
    }
    memset(table, 0xff, cap * sizeof(uint32_t));
    uint32_t count = 0;
    for (size_t v = 0; v < m->vertex_count; v++) {
        const float* p = m->positions + 3 * v;
        uint32_t x = float_bits(p[0]), y = float_bits(p[1]), z = float_bits(p[2]);
        size_t h = (size_t)mix64(((uint64_t)x << 32 | y) ^ mix64(z)) & (cap - 1);
        for (;; h = (h + 1) & (cap - 1)) {
            uint32_t w = table[h];
            if (w == NONE) {
                table[h] = (uint32_t)v;
                s->pos_vertex[count] = (uint32_t)v;
                s->pid[v] = count++;
                break;
            }
            const float* q = m->positions + 3 * (size_t)w;
            if (float_bits(q[0]) == x && float_bits(q[1]) == y && float_bits(q[2]) == z) {
                s->pid[v] = s->pid[w];
                break;
            }
        }
    }
    adv_free(s->a, table);
    return count;
}

static uint32_t next_corner(const adv_mesh* m, const scratch* s, uint32_t c)
{
    uint32_t f = s->face_of[c];
    return c + 1 < m->face_offsets[f + 1] ? c + 1 : m->face_offsets[f];
}

static uint32_t prev_corner(const adv_mesh* m, const scratch* s, uint32_t c)
{
    uint32_t f = s->face_of[c];
    return c > m->face_offsets[f] ? c - 1 : m->face_offsets[f + 1] - 1;
}

static uint32_t uf_find(uint32_t* p, uint32_t x)
{
    while (p[x] != x) {
        p[x] = p[p[x]];
        x = p[x];
    }
    return x;
}

static void uf_union(uint32_t* p, uint32_t a, uint32_t b)
{
    a = uf_find(p, a);
    b = uf_find(p, b);
    if (a < b)
        p[b] = a;
    else if (b < a)
        p[a] = b;
}

/* Corner tables and the position -> corners lists. */
static void build_corners(scratch* s, const adv_mesh* m, uint32_t positions)
{
    for (size_t f = 0; f < m->face_count; f++) {
        uint32_t begin = m->face_offsets[f], end = m->face_offsets[f + 1];
        for (uint32_t c = begin; c < end; c++) {
            uint32_t next = c + 1 < end ? c + 1 : begin, prev = c > begin ? c - 1 : end - 1;
            s->face_of[c] = (uint32_t)f;
            s->cpos[c] = s->pid[m->indices[c]];
            s->npos[c] = s->pid[m->indices[next]];
            s->ppos[c] = s->pid[m->indices[prev]];
            s->parent[c] = c;
        }
    }
    size_t corners = m->face_offsets[m->face_count];
    for (uint32_t c = 0; c < corners; c++)
        s->pos_first[s->cpos[c] + 1]++;
    for (uint32_t p = 0; p < positions; p++)
        s->pos_first[p + 1] += s->pos_first[p];
    for (uint32_t c = 0; c < corners; c++)
        s->pos_corners[s->pos_first[s->cpos[c]]++] = c;
    for (uint32_t p = positions; p > 0; p--) /* shift back: pos_first[p] = start of p */
        s->pos_first[p] = s->pos_first[p - 1];
    s->pos_first[0] = 0;
}

static bool is_soft(const float* n1, const float* n2, double cos_crease, float crease_degrees)
{
    if (crease_degrees < 0.0f)
        return false;
    bool zero1 = n1[0] == 0.0f && n1[1] == 0.0f && n1[2] == 0.0f;
    bool zero2 = n2[0] == 0.0f && n2[1] == 0.0f && n2[2] == 0.0f;
    if (zero1 || zero2 || crease_degrees >= 180.0f)
        return true;
    double d = (double)n1[0] * n2[0] + (double)n1[1] * n2[1] + (double)n1[2] * n2[2];
    return d > cos_crease;
}

/* Steps 1-2: every edge once (found from its lowest start corner, by scanning the shorter
 * corner list of its two positions), classified, with hard and border counts per position.
 * An edge within one position (a repeated position in a face) joins its two corners. */
static void find_edges(scratch* s, const adv_mesh* m, float crease_degrees)
{
    double cos_crease = cos((double)crease_degrees * M_PI / 180.0);
    size_t corners = m->face_offsets[m->face_count], count = 0;
    for (uint32_t c = 0; c < corners; c++) {
        uint32_t a = s->cpos[c], b = s->npos[c];
        if (a == b) {
            uf_union(s->parent, c, next_corner(m, s, c));
            continue;
        }
        uint32_t la = s->pos_first[a + 1] - s->pos_first[a];
        uint32_t lb = s->pos_first[b + 1] - s->pos_first[b];
        uint32_t from = la <= lb ? a : b, to = la <= lb ? b : a;
        uint32_t halves = 0, other = NONE;
        bool canonical = true;
        for (uint32_t k = s->pos_first[from]; k < s->pos_first[from + 1] && canonical; k++) {
            uint32_t x = s->pos_corners[k], start[2];
            int found = 0;
            if (s->npos[x] == to) /* from -> to, starting at x */
                start[found++] = x;
            if (s->ppos[x] == to) /* to -> from, ending at x */
                start[found++] = prev_corner(m, s, x);
            for (int i = 0; i < found; i++) {
                halves++;
                if (start[i] < c)
                    canonical = false;
                else if (start[i] != c && other == NONE)
                    other = start[i];
            }
        }
        if (!canonical)
            continue;
        edge e = { c, halves == 2 ? other : halves == 1 ? NONE : NON_MANIFOLD };
        s->edges[count] = e;
        if (e.h2 == NONE || e.h2 == NON_MANIFOLD) {
            s->kind[count++] = EDGE_CUT;
            s->open[a] = s->open[b] = 1;
            continue;
        }
        const float* n1 = s->fn + 3 * (size_t)s->face_of[e.h1];
        const float* n2 = s->fn + 3 * (size_t)s->face_of[e.h2];
        if (is_soft(n1, n2, cos_crease, crease_degrees)) {
            s->kind[count++] = EDGE_SOFT;
            continue;
        }
        s->kind[count++] = EDGE_HARD;
        uint32_t ends[2] = { a, b };
        for (int i = 0; i < 2; i++) {
            uint32_t p = ends[i];
            if (s->hard_count[p] < 2)
                s->hard_count[p]++;
            s->hard_other[p] = ends[1 - i];
        }
    }
    s->edge_count = count;
}

static void unit_dir(double out[3], const float* from, const float* to)
{
    double d[3] = { (double)to[0] - from[0], (double)to[1] - from[1], (double)to[2] - from[2] };
    double l = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int k = 0; k < 3; k++)
        out[k] = l > 0.0 ? d[k] / l : 0.0;
}

static const float* pos_of(const adv_mesh* m, const scratch* s, uint32_t p)
{
    return m->positions + 3 * (size_t)s->pos_vertex[p];
}

/* Step 4: at a closed fan with one hard edge, the soft edge most opposite to it is cut too. */
static void find_crease_end_cuts(scratch* s, const adv_mesh* m, uint32_t positions)
{
    for (uint32_t p = 0; p < positions; p++) {
        s->cut_edge[p] = NONE;
        s->cut_dot[p] = 2.0f;
    }
    for (size_t i = 0; i < s->edge_count; i++) {
        if (s->kind[i] != EDGE_SOFT)
            continue;
        uint32_t h = s->edges[i].h1, ends[2] = { s->cpos[h], s->npos[h] };
        for (int e = 0; e < 2; e++) {
            uint32_t p = ends[e], q = ends[1 - e];
            if (s->hard_count[p] != 1 || s->open[p])
                continue;
            double to_q[3], to_hard[3];
            unit_dir(to_q, pos_of(m, s, p), pos_of(m, s, q));
            unit_dir(to_hard, pos_of(m, s, p), pos_of(m, s, s->hard_other[p]));
            float d = (float)(to_q[0] * to_hard[0] + to_q[1] * to_hard[1] + to_q[2] * to_hard[2]);
            if (d < s->cut_dot[p]) {
                s->cut_dot[p] = d;
                s->cut_edge[p] = (uint32_t)i;
            }
        }
    }
}

/* Step 3: corners across a soft edge join, at each end where the edge is not cut. */
static void join_soft_edges(scratch* s, const adv_mesh* m, bool crease_end_cuts)
{
    for (size_t i = 0; i < s->edge_count; i++) {
        if (s->kind[i] != EDGE_SOFT)
            continue;
        uint32_t c1 = s->edges[i].h1, c2 = s->edges[i].h2;
        uint32_t n1 = next_corner(m, s, c1), n2 = next_corner(m, s, c2);
        /* Opposite half-edges (consistent winding) pair start with end; a face wound the
         * other way runs the same direction. */
        bool same = s->cpos[c1] == s->cpos[c2];
        uint32_t pair[2][2] = { { c1, same ? c2 : n2 }, { n1, same ? n2 : c2 } };
        for (int e = 0; e < 2; e++) {
            uint32_t p = s->cpos[pair[e][0]];
            if (crease_end_cuts && s->cut_edge[p] == (uint32_t)i)
                continue;
            uf_union(s->parent, pair[e][0], pair[e][1]);
        }
    }
}

static float corner_angle(const adv_mesh* m, const scratch* s, uint32_t c)
{
    const float* p = m->positions + 3 * (size_t)m->indices[c];
    const float* a = m->positions + 3 * (size_t)m->indices[prev_corner(m, s, c)];
    const float* b = m->positions + 3 * (size_t)m->indices[next_corner(m, s, c)];
    double u[3], v[3];
    unit_dir(u, p, a);
    unit_dir(v, p, b);
    double d = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    d = d < -1.0 ? -1.0 : d > 1.0 ? 1.0 : d;
    return (float)acos(d);
}

/* Output vertices: per source vertex, one per distinct group among its corners. With dst
 * NULL only counts; otherwise also writes dst (indices and attributes). */
static size_t emit_vertices(scratch* s, const adv_mesh* m, adv_mesh* dst, uint32_t groups)
{
    memset(s->stamp, 0, (size_t)groups * sizeof(uint32_t));
    size_t count = 0;
    for (size_t v = 0; v < m->vertex_count; v++) {
        for (uint32_t k = s->v_first[v]; k < s->v_first[v + 1]; k++) {
            uint32_t c = s->v_corners[k], g = s->parent[c];
            if (s->stamp[g] != (uint32_t)v + 1) {
                s->stamp[g] = (uint32_t)v + 1;
                s->new_id[g] = (uint32_t)count;
                if (dst) {
                    memcpy(dst->positions + 3 * count, m->positions + 3 * v, 3 * sizeof(float));
                    memcpy(dst->normals + 3 * count, s->acc + 3 * (size_t)g, 3 * sizeof(float));
                    if (m->texcoords)
                        memcpy(dst->texcoords + 2 * count, m->texcoords + 2 * v, 2 * sizeof(float));
                    if (m->colors)
                        memcpy(dst->colors + 4 * count, m->colors + 4 * v, 4 * sizeof(float));
                }
                count++;
            }
            if (dst)
                dst->indices[c] = s->new_id[g];
        }
    }
    return count;
}

static adv_normals_desc normals_defaults(const adv_normals_desc* in)
{
    adv_normals_desc d = in ? *in : (adv_normals_desc){ 0 };
    if (d.crease_degrees == 0.0f)
        d.crease_degrees = 45.0f;
    if (d.weight == ADV_NORMAL_WEIGHT_DEFAULT)
        d.weight = ADV_NORMAL_WEIGHT_NONE;
    ADV_ASSERT(!isnan(d.crease_degrees));
    ADV_ASSERT(d.weight >= ADV_NORMAL_WEIGHT_NONE && d.weight <= ADV_NORMAL_WEIGHT_AREA);
    return d;
}

/* Groups: dense ids in corner order, then written over parent. A component's root is its
 * lowest corner (uf_union keeps the lower), so it is numbered before the rest. */
static uint32_t number_groups(scratch* s, size_t corners)
{
    uint32_t groups = 0;
    for (uint32_t c = 0; c < corners; c++) {
        uint32_t root = uf_find(s->parent, c);
        s->root_gid[c] = root == c ? groups++ : s->root_gid[root];
    }
    memcpy(s->parent, s->root_gid, corners * sizeof(uint32_t));
    return groups;
}

/* Group normals: the weighted sum of facet normals, normalised. */
static void sum_normals(scratch* s, const adv_mesh* m, adv_normal_weight weight, uint32_t groups)
{
    for (size_t f = 0; f < m->face_count; f++) {
        const float* n = s->fn + 3 * f;
        for (uint32_t c = m->face_offsets[f]; c < m->face_offsets[f + 1]; c++) {
            float w = weight == ADV_NORMAL_WEIGHT_AREA    ? s->area[f]
                      : weight == ADV_NORMAL_WEIGHT_ANGLE ? corner_angle(m, s, c)
                                                          : 1.0f;
            float* a = s->acc + 3 * (size_t)s->parent[c];
            a[0] += w * n[0];
            a[1] += w * n[1];
            a[2] += w * n[2];
        }
    }
    for (uint32_t g = 0; g < groups; g++) {
        float* a = s->acc + 3 * (size_t)g;
        store_unit(a, a[0], a[1], a[2]);
    }
}

/* Vertex -> corners lists. */
static void build_vertex_lists(scratch* s, const adv_mesh* m, size_t corners)
{
    for (uint32_t c = 0; c < corners; c++)
        s->v_first[m->indices[c] + 1]++;
    for (size_t v = 0; v < m->vertex_count; v++)
        s->v_first[v + 1] += s->v_first[v];
    for (uint32_t c = 0; c < corners; c++)
        s->v_corners[s->v_first[m->indices[c]]++] = c;
    for (size_t v = m->vertex_count; v > 0; v--)
        s->v_first[v] = s->v_first[v - 1];
    s->v_first[0] = 0;
}

adv_result adv_mesh_normals(adv_mesh* dst, const adv_mesh* src, const adv_normals_desc* desc)
{
    ADV_ASSERT(dst && src && dst != src);
    adv_normals_desc d = normals_defaults(desc);
    *dst = (adv_mesh){ .allocator = d.allocator };
    adv_result r = adv_mesh_validate(src, "adv_mesh_normals");
    if (r != ADV_OK)
        return r;

    const adv_mesh* m = src;
    size_t corners = m->face_offsets[m->face_count];
    scratch s = { .a = d.allocator };
    bool ok = true;

    /* 1. Topology by position: ids, corner tables, facet normals. */
    uint32_t positions = weld_positions(&s, m, &ok);
    s.face_of = scratch_array(&s, corners, sizeof(uint32_t), false, &ok);
    s.cpos = scratch_array(&s, corners, sizeof(uint32_t), false, &ok);
    s.npos = scratch_array(&s, corners, sizeof(uint32_t), false, &ok);
    s.ppos = scratch_array(&s, corners, sizeof(uint32_t), false, &ok);
    s.parent = scratch_array(&s, corners, sizeof(uint32_t), false, &ok);
    s.pos_first = scratch_array(&s, (size_t)positions + 1, sizeof(uint32_t), true, &ok);
    s.pos_corners = scratch_array(&s, corners, sizeof(uint32_t), false, &ok);
    s.fn = scratch_array(&s, m->face_count, 3 * sizeof(float), false, &ok);
    if (d.weight == ADV_NORMAL_WEIGHT_AREA)
        s.area = scratch_array(&s, m->face_count, sizeof(float), false, &ok);
    s.edges = scratch_array(&s, corners, sizeof(edge), false, &ok);
    s.kind = scratch_array(&s, corners, 1, false, &ok);
    s.hard_count = scratch_array(&s, positions, 1, true, &ok);
    s.open = scratch_array(&s, positions, 1, true, &ok);
    s.hard_other = scratch_array(&s, positions, sizeof(uint32_t), false, &ok);
    if (!d.crease_ends_smooth) {
        s.cut_edge = scratch_array(&s, positions, sizeof(uint32_t), false, &ok);
        s.cut_dot = scratch_array(&s, positions, sizeof(float), false, &ok);
    }
    if (!ok)
        goto out_of_memory;
    for (size_t f = 0; f < m->face_count; f++) {
        float len = adv_mesh_face_normal(s.fn + 3 * f, m, f);
        if (s.area)
            s.area[f] = 0.5f * len;
    }
    build_corners(&s, m, positions);

    /* 2-4. Hard edges, the course's crease-end cuts, smooth fans. */
    find_edges(&s, m, d.crease_degrees);
    if (!d.crease_ends_smooth)
        find_crease_end_cuts(&s, m, positions);
    join_soft_edges(&s, m, !d.crease_ends_smooth);
    SCRATCH_FREE(&s, edges), SCRATCH_FREE(&s, kind), SCRATCH_FREE(&s, pos_corners);
    SCRATCH_FREE(&s, pos_first), SCRATCH_FREE(&s, cpos), SCRATCH_FREE(&s, npos);
    SCRATCH_FREE(&s, ppos), SCRATCH_FREE(&s, hard_count), SCRATCH_FREE(&s, open);
    SCRATCH_FREE(&s, hard_other), SCRATCH_FREE(&s, cut_edge), SCRATCH_FREE(&s, cut_dot);

    /* Groups and their normals. */
    s.root_gid = scratch_array(&s, corners, sizeof(uint32_t), false, &ok);
    if (!ok)
        goto out_of_memory;
    uint32_t groups = number_groups(&s, corners);
    SCRATCH_FREE(&s, root_gid);
    s.acc = scratch_array(&s, groups, 3 * sizeof(float), true, &ok);
    if (!ok)
        goto out_of_memory;
    sum_normals(&s, m, d.weight, groups);

    /* Output: one vertex per (source vertex, group). */
    s.v_first = scratch_array(&s, m->vertex_count + 1, sizeof(uint32_t), true, &ok);
    s.v_corners = scratch_array(&s, corners, sizeof(uint32_t), false, &ok);
    s.stamp = scratch_array(&s, groups, sizeof(uint32_t), false, &ok);
    s.new_id = scratch_array(&s, groups, sizeof(uint32_t), false, &ok);
    if (!ok)
        goto out_of_memory;
    build_vertex_lists(&s, m, corners);
    size_t out_count = emit_vertices(&s, m, NULL, groups);
    r = adv_mesh_init(dst, out_count, adv_mesh_attribs_of(m) | ADV_MESH_NORMALS, m->face_count,
                      corners, d.allocator);
    if (r != ADV_OK) {
        scratch_free(&s);
        return r;
    }
    memcpy(dst->face_offsets, m->face_offsets, (m->face_count + 1) * sizeof(uint32_t));
    emit_vertices(&s, m, dst, groups);
    scratch_free(&s);
    return ADV_OK;

out_of_memory:
    adv_logf(ADV_LOG_ERROR,
             "adv_mesh_normals: out of memory for a mesh of %zu vertices and "
             "%zu corners",
             m->vertex_count, corners);
    scratch_free(&s);
    *dst = (adv_mesh){ 0 };
    return ADV_ERR_OUT_OF_MEMORY;
}
