/* advgl_geom: closed unit solids, affine mesh transforms and the closedness test
 * (see advgl/solids.h).
 *
 * Watertightness comes from computing every shared position once: ring positions come from
 * one table of (cos, sin) per slice, indexed modulo slices, so a seam or a side/cap border
 * uses the very same floats on both of its triangles. The sphere and torus are those of
 * advgl/shapes.h (poles and seams already bit-identical there), turned from y-up to z-up by
 * the exact coordinate map (x, y, z) -> (x, -z, y): a proper rotation, so winding is kept,
 * and only a sign changes, so no rounding is added. */
#include <advgl/solids.h>
#include <advgl/shapes.h>

#include "mesh_internal.h"
#include "solids_internal.h"

#include <math.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* The largest tessellation the shapes generators accept. */
#define MAX_SEGMENTS 65535u

static adv_result init_triangles(adv_mesh* out, size_t vertices, size_t triangles,
                                 const adv_allocator* allocator)
{
    adv_result r =
        adv_mesh_init(out, vertices, ADV_MESH_NORMALS, triangles, 3 * triangles, allocator);
    if (r == ADV_OK)
        adv_mesh_set_uniform_faces(out, 3);
    return r;
}

static void set3(float* dst, size_t i, float x, float y, float z)
{
    dst[3 * i + 0] = x;
    dst[3 * i + 1] = y;
    dst[3 * i + 2] = z;
}

static void tri(uint32_t* idx, size_t t, uint32_t a, uint32_t b, uint32_t c)
{
    idx[3 * t + 0] = a;
    idx[3 * t + 1] = b;
    idx[3 * t + 2] = c;
}

/* ---- box -------------------------------------------------------------------------------- */

adv_result adv_solid_box(adv_mesh* out, const adv_allocator* allocator)
{
    ADV_ASSERT(out);
    /* Per face: the outward axis and sign, then two in-plane axes (u, v) with u x v = n, so
     * corners (-,-) (+,-) (+,+) (-,+) in (u, v) run counter-clockwise seen from outside. */
    static const int faces[6][3] = { { 0, 1, 2 }, { 1, 2, 0 }, { 2, 0, 1 } };
    adv_result r = init_triangles(out, 24, 12, allocator);
    if (r != ADV_OK)
        return r;
    static const float cu[4] = { -1, 1, 1, -1 }, cv[4] = { -1, -1, 1, 1 };
    uint32_t v = 0;
    for (int f = 0; f < 6; f++) {
        int axis = faces[f % 3][0];
        float sign = f < 3 ? 1.0f : -1.0f;
        /* Swapping u and v on the negative side keeps u x v pointing outward. */
        int u = sign > 0 ? faces[f % 3][1] : faces[f % 3][2];
        int w = sign > 0 ? faces[f % 3][2] : faces[f % 3][1];
        for (int c = 0; c < 4; c++) {
            float p[3], n[3] = { 0, 0, 0 };
            p[axis] = sign;
            p[u] = cu[c];
            p[w] = cv[c];
            n[axis] = sign;
            set3(out->positions, v + c, p[0], p[1], p[2]);
            set3(out->normals, v + c, n[0], n[1], n[2]);
        }
        tri(out->indices, 2 * f, v, v + 1, v + 2);
        tri(out->indices, 2 * f + 1, v, v + 2, v + 3);
        v += 4;
    }
    return ADV_OK;
}

/* ---- sphere and torus through advgl/shapes.h --------------------------------------------- */

/* (x, y, z) -> (x, -z, y) on positions and normals: y-up to z-up, exactly. */
static void y_up_to_z_up(adv_mesh* m)
{
    float* arrays[2] = { m->positions, m->normals };
    for (int a = 0; a < 2; a++) {
        for (size_t i = 0; i < m->vertex_count; i++) {
            float* p = arrays[a] + 3 * i;
            float y = p[1];
            p[1] = -p[2];
            p[2] = y;
        }
    }
}

static adv_result shape_mesh(adv_mesh* out, adv_shape_counts need, const adv_allocator* allocator,
                             adv_shape_buffers* dst)
{
    adv_result r = init_triangles(out, need.vertices, need.indices / 3, allocator);
    if (r != ADV_OK)
        return r;
    *dst = (adv_shape_buffers){ .positions = out->positions,
                                .normals = out->normals,
                                .vertex_capacity = need.vertices,
                                .indices = out->indices,
                                .index_capacity = need.indices };
    return ADV_OK;
}

adv_result adv_solid_sphere(adv_mesh* out, uint32_t slices, uint32_t stacks,
                            const adv_allocator* allocator)
{
    ADV_ASSERT(out && slices >= 3 && stacks >= 2);
    ADV_ASSERT(slices <= MAX_SEGMENTS && stacks <= MAX_SEGMENTS);
    adv_sphere_desc d = { .radius = 1.0f, .slices = slices, .stacks = stacks };
    adv_shape_buffers dst;
    adv_result r = shape_mesh(out, adv_shape_sphere_bound(&d), allocator, &dst);
    if (r != ADV_OK)
        return r;
    adv_shape_sphere_build(&dst, &d);
    y_up_to_z_up(out);
    return ADV_OK;
}

adv_result adv_solid_torus(adv_mesh* out, float major, float minor, uint32_t slices, uint32_t sides,
                           const adv_allocator* allocator)
{
    ADV_ASSERT(out && slices >= 3 && sides >= 3 && slices <= MAX_SEGMENTS && sides <= MAX_SEGMENTS);
    ADV_ASSERT(isfinite(major) && minor > 0.0f && minor < major);
    adv_torus_desc d = {
        .major_radius = major, .minor_radius = minor, .rings = slices, .sides = sides
    };
    adv_shape_buffers dst;
    adv_result r = shape_mesh(out, adv_shape_torus_bound(&d), allocator, &dst);
    if (r != ADV_OK)
        return r;
    adv_shape_torus_build(&dst, &d);
    y_up_to_z_up(out);
    return ADV_OK;
}

/* ---- cylinder and cone ------------------------------------------------------------------ */

/* The unit circle at slice angles, computed once; slice == slices is exactly slice 0. */
typedef struct ring {
    float* c;
    float* s;
    uint32_t n;
} ring;

static adv_result ring_make(ring* r, uint32_t n, const adv_allocator* a)
{
    r->n = n;
    r->c = adv_alloc(a, (size_t)n * 2 * sizeof(float));
    if (!r->c) {
        adv_logf(ADV_LOG_ERROR, "out of memory for a solid of %u slices", (unsigned)n);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    r->s = r->c + n;
    for (uint32_t i = 0; i < n; i++) {
        double t = 2.0 * M_PI * i / n;
        r->c[i] = (float)cos(t);
        r->s[i] = (float)sin(t);
    }
    return ADV_OK;
}

/* A cap at height z: vertex `centre` then n ring vertices, normal (0, 0, nz); triangles
 * fanned from the centre, counter-clockwise seen from the side nz points to. */
static size_t cap(adv_mesh* m, const ring* r, float z, float nz, uint32_t centre, size_t t)
{
    set3(m->positions, centre, 0.0f, 0.0f, z);
    set3(m->normals, centre, 0.0f, 0.0f, nz);
    for (uint32_t i = 0; i < r->n; i++) {
        set3(m->positions, centre + 1 + i, r->c[i], r->s[i], z);
        set3(m->normals, centre + 1 + i, 0.0f, 0.0f, nz);
    }
    for (uint32_t i = 0; i < r->n; i++) {
        uint32_t a = centre + 1 + i, b = centre + 1 + (i + 1) % r->n;
        if (nz > 0)
            tri(m->indices, t++, centre, a, b);
        else
            tri(m->indices, t++, centre, b, a);
    }
    return t;
}

adv_result adv_solid_cylinder(adv_mesh* out, uint32_t slices, const adv_allocator* allocator)
{
    ADV_ASSERT(out && slices >= 3 && slices <= MAX_SEGMENTS);
    ring r;
    adv_result res = ring_make(&r, slices, allocator);
    if (res != ADV_OK)
        return res;
    /* Side: bottom ring [0, n), top ring [n, 2n); then the two caps of n + 1 each. */
    uint32_t n = slices;
    res = init_triangles(out, 4 * (size_t)n + 2, 4 * (size_t)n, allocator);
    if (res == ADV_OK) {
        for (uint32_t i = 0; i < n; i++) {
            set3(out->positions, i, r.c[i], r.s[i], -0.5f);
            set3(out->positions, n + i, r.c[i], r.s[i], 0.5f);
            set3(out->normals, i, r.c[i], r.s[i], 0.0f);
            set3(out->normals, n + i, r.c[i], r.s[i], 0.0f);
        }
        size_t t = 0;
        for (uint32_t i = 0; i < n; i++) {
            uint32_t j = (i + 1) % n;
            tri(out->indices, t++, i, j, n + j);
            tri(out->indices, t++, i, n + j, n + i);
        }
        t = cap(out, &r, -0.5f, -1.0f, 2 * n, t);
        t = cap(out, &r, 0.5f, 1.0f, 3 * n + 1, t);
        ADV_ASSERT(t == out->face_count);
    }
    adv_free(allocator, r.c);
    return res;
}

adv_result adv_solid_cone(adv_mesh* out, uint32_t slices, const adv_allocator* allocator)
{
    ADV_ASSERT(out && slices >= 3 && slices <= MAX_SEGMENTS);
    ring r;
    adv_result res = ring_make(&r, slices, allocator);
    if (res != ADV_OK)
        return res;
    /* Side: base ring [0, n), one apex per slice [n, 2n) with that slice's middle normal;
     * then the base cap (n + 1). Height 1 and radius 1: the side normal is (c, s, 1) / sqrt 2. */
    uint32_t n = slices;
    const float k = (float)(1.0 / sqrt(2.0));
    res = init_triangles(out, 3 * (size_t)n + 1, 2 * (size_t)n, allocator);
    if (res == ADV_OK) {
        for (uint32_t i = 0; i < n; i++) {
            double mid = 2.0 * M_PI * (i + 0.5) / n;
            set3(out->positions, i, r.c[i], r.s[i], -0.5f);
            set3(out->normals, i, r.c[i] * k, r.s[i] * k, k);
            set3(out->positions, n + i, 0.0f, 0.0f, 0.5f);
            set3(out->normals, n + i, (float)cos(mid) * k, (float)sin(mid) * k, k);
        }
        size_t t = 0;
        for (uint32_t i = 0; i < n; i++)
            tri(out->indices, t++, i, (i + 1) % n, n + i);
        t = cap(out, &r, -0.5f, -1.0f, 2 * n, t);
        ADV_ASSERT(t == out->face_count);
    }
    adv_free(allocator, r.c);
    return res;
}

/* ---- transform -------------------------------------------------------------------------- */

static void affine_apply(const double a[12], const float* p, double o[3])
{
    for (int i = 0; i < 3; i++)
        o[i] = a[i] * p[0] + a[3 + i] * p[1] + a[6 + i] * p[2] + a[9 + i];
}

/* Whether every transformed position is a finite float. */
static bool transformed_finite(const adv_mesh* m, const double a[12])
{
    for (size_t v = 0; v < m->vertex_count; v++) {
        double o[3];
        affine_apply(a, m->positions + 3 * v, o);
        for (int i = 0; i < 3; i++)
            if (!isfinite((float)o[i]))
                return false;
    }
    return true;
}

/* The inverse transpose of the 3x3 part up to a positive factor: the cofactor matrix
 * (det * inverse transpose) times the sign of det, column-major like a. */
static void normal_matrix(const double a[12], double det, double n[9])
{
    /* The inverse's rows are a1 x a2, a2 x a0, a0 x a1 over det, so these crosses are the
     * columns of the inverse transpose times det. */
    const double* c0 = a;
    const double* c1 = a + 3;
    const double* c2 = a + 6;
    const double* cols[3][2] = { { c1, c2 }, { c2, c0 }, { c0, c1 } };
    double s = det < 0 ? -1.0 : 1.0;
    for (int j = 0; j < 3; j++) {
        const double* u = cols[j][0];
        const double* w = cols[j][1];
        n[3 * j + 0] = s * (u[1] * w[2] - u[2] * w[1]);
        n[3 * j + 1] = s * (u[2] * w[0] - u[0] * w[2]);
        n[3 * j + 2] = s * (u[0] * w[1] - u[1] * w[0]);
    }
}

static void transform_normals(adv_mesh* m, const double nm[9])
{
    for (size_t v = 0; v < m->vertex_count; v++) {
        float* p = m->normals + 3 * v;
        double o[3], len = 0.0;
        for (int i = 0; i < 3; i++) {
            o[i] = nm[i] * p[0] + nm[3 + i] * p[1] + nm[6 + i] * p[2];
            len += o[i] * o[i];
        }
        len = sqrt(len);
        if (len > 0.0 && isfinite(len))
            for (int i = 0; i < 3; i++)
                p[i] = (float)(o[i] / len);
    }
}

static void reverse_faces(adv_mesh* m)
{
    for (size_t f = 0; f < m->face_count; f++) {
        uint32_t* b = m->indices + m->face_offsets[f];
        uint32_t* e = m->indices + m->face_offsets[f + 1] - 1;
        for (; b < e; b++, e--) {
            uint32_t t = *b;
            *b = *e;
            *e = t;
        }
    }
}

adv_result adv_mesh_transform(adv_mesh* m, const float matrix[16])
{
    ADV_ASSERT(m && matrix);
    double a[12];
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 3; r++)
            a[3 * c + r] = matrix[4 * c + r];
    if (matrix[3] != 0.0f || matrix[7] != 0.0f || matrix[11] != 0.0f || matrix[15] != 1.0f) {
        adv_logf(ADV_LOG_ERROR, "mesh transform: the matrix is not affine (last row %g %g %g %g)",
                 (double)matrix[3], (double)matrix[7], (double)matrix[11], (double)matrix[15]);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    double det = a[0] * (a[4] * a[8] - a[5] * a[7]) - a[3] * (a[1] * a[8] - a[2] * a[7]) +
                 a[6] * (a[1] * a[5] - a[2] * a[4]);
    if (det == 0.0 || !isfinite(det)) {
        adv_logf(ADV_LOG_ERROR, "mesh transform: the matrix is singular (determinant %g)", det);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (!transformed_finite(m, a)) {
        adv_logf(ADV_LOG_ERROR, "mesh transform: a transformed position is not a finite float");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    for (size_t v = 0; v < m->vertex_count; v++) {
        double o[3];
        affine_apply(a, m->positions + 3 * v, o);
        for (int i = 0; i < 3; i++)
            m->positions[3 * v + i] = (float)o[i];
    }
    if (m->normals) {
        double nm[9];
        normal_matrix(a, det, nm);
        transform_normals(m, nm);
    }
    if (det < 0.0)
        reverse_faces(m);
    return ADV_OK;
}

/* ---- closedness ------------------------------------------------------------------------- */

/* The position of v with -0 made +0, as bits: equal values give equal keys. */
static void position_bits(const adv_mesh* m, size_t v, uint32_t bits[3])
{
    for (int i = 0; i < 3; i++) {
        float x = m->positions[3 * v + i] + 0.0f;
        memcpy(&bits[i], &x, sizeof x);
    }
}

static uint64_t hash_bits(const uint32_t b[3])
{
    uint64_t h = 1469598103934665603ull;
    for (int i = 0; i < 3; i++)
        h = (h ^ b[i]) * 1099511628211ull;
    return h ^ (h >> 29);
}

/* ids[v] = the lowest vertex with exactly v's position (open addressing on the bits). */
static bool position_ids(const adv_mesh* m, uint32_t* ids, const adv_allocator* a)
{
    size_t cap = 16;
    while (cap < 2 * m->vertex_count)
        cap *= 2;
    uint32_t* slots = adv_alloc(a, cap * sizeof(uint32_t));
    if (!slots)
        return false;
    memset(slots, 0xff, cap * sizeof(uint32_t));
    for (size_t v = 0; v < m->vertex_count; v++) {
        uint32_t b[3], o[3];
        position_bits(m, v, b);
        size_t s = (size_t)hash_bits(b) & (cap - 1);
        for (;; s = (s + 1) & (cap - 1)) {
            if (slots[s] == ADV__NONE) {
                slots[s] = (uint32_t)v;
                ids[v] = (uint32_t)v;
                break;
            }
            position_bits(m, slots[s], o);
            if (memcmp(b, o, sizeof b) == 0) {
                ids[v] = slots[s];
                break;
            }
        }
    }
    adv_free(a, slots);
    return true;
}

static bool sorted_contains(const uint64_t* v, size_t n, uint64_t key)
{
    size_t lo = 0, hi = n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (v[mid] < key)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo < n && v[lo] == key;
}

/* Directed edges between position ids, sorted; edges whose ends share a position (collapsed)
 * bound nothing and are left out. Returns the count. */
static size_t directed_edges(const adv_mesh* m, const uint32_t* ids, uint64_t* edges)
{
    size_t n = 0;
    for (size_t f = 0; f < m->face_count; f++) {
        uint32_t size = adv_mesh_face_size(m, f);
        const uint32_t* idx = adv_mesh_face(m, f);
        for (uint32_t k = 0; k < size; k++) {
            uint32_t a = ids[idx[k]], b = ids[idx[(k + 1) % size]];
            if (a != b)
                edges[n++] = (uint64_t)a << 32 | b;
        }
    }
    adv__sort_u64(edges, n);
    return n;
}

static bool edges_paired(const uint64_t* e, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        if (i + 1 < n && e[i + 1] == e[i])
            return false; /* a directed edge used twice: not manifold or not oriented */
        uint64_t reverse = e[i] << 32 | e[i] >> 32;
        if (!sorted_contains(e, n, reverse))
            return false;
    }
    return true;
}

adv_result adv__mesh_closed(const adv_mesh* m, bool* closed)
{
    ADV_ASSERT(m && closed);
    *closed = false;
    if (m->face_count == 0 || m->vertex_count == 0)
        return ADV_OK;
    const adv_allocator* a = m->allocator;
    size_t corners = m->face_offsets[m->face_count];
    uint32_t* ids = adv_alloc(a, m->vertex_count * sizeof(uint32_t));
    uint64_t* edges = adv_alloc(a, corners * sizeof(uint64_t));
    adv_result r = ADV_OK;
    if (ids && edges && position_ids(m, ids, a)) {
        size_t n = directed_edges(m, ids, edges);
        *closed = n > 0 && edges_paired(edges, n);
    } else {
        adv_logf(ADV_LOG_ERROR, "out of memory checking whether a mesh of %zu vertices is closed",
                 m->vertex_count);
        r = ADV_ERR_OUT_OF_MEMORY;
    }
    adv_free(a, ids);
    adv_free(a, edges);
    return r;
}

bool adv_mesh_is_closed(const adv_mesh* m)
{
    bool closed;
    adv__mesh_closed(m, &closed);
    return closed;
}
