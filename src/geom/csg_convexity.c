/* advgl_geom: the convexity of a closed mesh (course 3.6, Figure 15; see adv_mesh_convexity
 * in advgl/csg.h).
 *
 * 1. Exact test for convex meshes. "Every vertex lies on or behind every face's plane" is
 *    O(n^2) as written; for a closed connected surface it is the same as being convex
 *    locally (Hadamard's theorem): every face planar and convex, every edge's neighbouring
 *    face behind the face's plane, every vertex's angles adding up to at most 2 pi. That is
 *    checked in O(n log n), within 1e-5 of the mesh size, with vertices that share a
 *    position (seams, poles) taken as one. Meshes that are not closed and connected that way
 *    are left to sampling, which gives 1 for a convex one too.
 * 2. Otherwise sampling: for each of 64 directions, a 96 x 96 grid of parallel rays covers
 *    the mesh's projection, and every front-facing triangle (fan-triangulated faces) adds one
 *    to each ray it covers. A ray is a whole line, so covering is a 2D point-in-triangle test
 *    in the plane across the direction, done only for the rays inside the triangle's 2D box.
 *    The test is watertight: each edge's function is evaluated with its end points in one
 *    canonical order (by position), and a ray exactly on an edge belongs to the triangle on a
 *    fixed side of it, so a ray through a shared edge counts once, not twice or never. The
 *    grid is offset by fractions of a cell (0.37, 0.71) so rays rarely meet edges anyway.
 *    The result is the largest count, at least 1.
 */
#include "mesh_internal.h"
#include "vec3_internal.h"

#include <advgl/csg.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define GRID                 96
#define FIBONACCI_DIRECTIONS 38

static double dot_p(const double n[3], const float* p)
{
    return n[0] * p[0] + n[1] * p[1] + n[2] * p[2];
}

static void cross(const double a[3], const double b[3], double r[3])
{
    r[0] = a[1] * b[2] - a[2] * b[1];
    r[1] = a[2] * b[0] - a[0] * b[2];
    r[2] = a[0] * b[1] - a[1] * b[0];
}

/* ---- exact test: local convexity of a closed connected surface ------------------------- */

/* A vertex position's bits, to find the vertices that share it (seams, poles). */
typedef struct position_key {
    uint32_t x, y, z, vertex;
} position_key;

/* An edge of a face corner, between the position classes lo < hi. */
typedef struct edge_key {
    uint64_t key; /* lo << 32 | hi */
    uint32_t corner, face;
} edge_key;

static int compare_positions(const void* pa, const void* pb)
{
    const position_key* a = pa;
    const position_key* b = pb;
    if (a->x != b->x)
        return a->x < b->x ? -1 : 1;
    if (a->y != b->y)
        return a->y < b->y ? -1 : 1;
    if (a->z != b->z)
        return a->z < b->z ? -1 : 1;
    return (a->vertex > b->vertex) - (a->vertex < b->vertex);
}

static int compare_edges(const void* pa, const void* pb)
{
    const edge_key* a = pa;
    const edge_key* b = pb;
    if (a->key != b->key)
        return a->key < b->key ? -1 : 1;
    return (a->corner > b->corner) - (a->corner < b->corner);
}

typedef struct surface {
    const adv_mesh* m;
    double tol;
    uint32_t* cls; /* per vertex: the lowest vertex at the same position */
    uint32_t* corner_face;
    edge_key* edges;     /* one per corner, sorted: twins are neighbours */
    double (*planes)[4]; /* per face: unit normal, offset */
    uint32_t* parent;    /* union-find over faces */
    double* angle;       /* per position class: the sum of its corner angles */
} surface;

static const float* vpos(const adv_mesh* m, uint32_t v) { return m->positions + 3 * (size_t)v; }

static uint32_t next_corner(const adv_mesh* m, uint32_t f, uint32_t c)
{
    return c + 1 < m->face_offsets[f + 1] ? c + 1 : m->face_offsets[f];
}

static uint32_t find_root(uint32_t* parent, uint32_t f)
{
    while (parent[f] != f)
        f = parent[f] = parent[parent[f]];
    return f;
}

static void classify_positions(surface* s, position_key* keys)
{
    const adv_mesh* m = s->m;
    for (size_t v = 0; v < m->vertex_count; v++) {
        memcpy(&keys[v], vpos(m, (uint32_t)v), 3 * sizeof(float));
        keys[v].vertex = (uint32_t)v;
    }
    qsort(keys, m->vertex_count, sizeof *keys, compare_positions);
    for (size_t i = 0; i < m->vertex_count; i++) {
        bool same = i && memcmp(&keys[i], &keys[i - 1], 3 * sizeof(float)) == 0;
        s->cls[keys[i].vertex] = same ? s->cls[keys[i - 1].vertex] : keys[i].vertex;
    }
}

/* A planar, convex (left-turning) face with a plane; its corner angles added up. */
static bool face_is_convex(surface* s, uint32_t f)
{
    const adv_mesh* m = s->m;
    double* pl = s->planes[f];
    adv__face_normal(m, f, pl);
    double len = sqrt(pl[0] * pl[0] + pl[1] * pl[1] + pl[2] * pl[2]);
    if (!(len > 0.0))
        return false;
    const uint32_t* idx = adv_mesh_face(m, f);
    uint32_t n = adv_mesh_face_size(m, f);
    double centre = 0.0;
    for (int k = 0; k < 3; k++)
        pl[k] /= len;
    for (uint32_t k = 0; k < n; k++)
        centre += dot_p(pl, vpos(m, idx[k]));
    pl[3] = centre / n;
    for (uint32_t k = 0; k < n; k++) {
        const float* a = vpos(m, idx[(k + n - 1) % n]);
        const float* b = vpos(m, idx[k]);
        const float* c = vpos(m, idx[(k + 1) % n]);
        double e1[3], e2[3], x[3];
        for (int i = 0; i < 3; i++) {
            e1[i] = (double)a[i] - b[i];
            e2[i] = (double)c[i] - b[i];
        }
        cross(e2, e1, x); /* along the normal at a left turn */
        double turn = x[0] * pl[0] + x[1] * pl[1] + x[2] * pl[2];
        double dot = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2];
        if (fabs(dot_p(pl, b) - pl[3]) > s->tol || turn < -1e-9 * sqrt(dot * dot + turn * turn))
            return false;
        s->angle[s->cls[idx[k]]] += atan2(fabs(turn), dot);
    }
    return true;
}

/* Twin half-edges: corner c of face f and corner d of face g run along one edge in opposite
 * directions. Convex there when the vertex after the edge in each face is behind the other
 * face's plane. */
static bool edge_is_convex(surface* s, const edge_key* a, const edge_key* b)
{
    const adv_mesh* m = s->m;
    uint32_t ca = a->corner, cb = b->corner;
    uint32_t a_from = s->cls[m->indices[ca]], b_from = s->cls[m->indices[cb]];
    if (a->face == b->face || a_from == b_from)
        return false; /* not a manifold edge used once each way by two faces */
    uint32_t wa = m->indices[next_corner(m, a->face, next_corner(m, a->face, ca))];
    uint32_t wb = m->indices[next_corner(m, b->face, next_corner(m, b->face, cb))];
    const double* pa = s->planes[a->face];
    const double* pb = s->planes[b->face];
    if (dot_p(pb, vpos(m, wa)) > pb[3] + s->tol || dot_p(pa, vpos(m, wb)) > pa[3] + s->tol)
        return false;
    uint32_t ra = find_root(s->parent, a->face), rb = find_root(s->parent, b->face);
    s->parent[ra] = rb;
    return true;
}

static bool surface_is_convex(surface* s)
{
    const adv_mesh* m = s->m;
    size_t corners = m->face_offsets[m->face_count];
    for (uint32_t f = 0; f < m->face_count; f++) {
        s->parent[f] = f;
        for (uint32_t c = m->face_offsets[f]; c < m->face_offsets[f + 1]; c++) {
            uint32_t lo = s->cls[m->indices[c]], hi = s->cls[m->indices[next_corner(m, f, c)]];
            if (lo == hi)
                return false; /* a collapsed edge */
            uint64_t key = lo < hi ? (uint64_t)lo << 32 | hi : (uint64_t)hi << 32 | lo;
            s->edges[c] = (edge_key){ key, c, f };
        }
    }
    for (uint32_t f = 0; f < m->face_count; f++)
        if (!face_is_convex(s, f))
            return false;
    qsort(s->edges, corners, sizeof *s->edges, compare_edges);
    for (size_t i = 0; i < corners; i += 2) {
        bool pair = i + 1 < corners && s->edges[i + 1].key == s->edges[i].key &&
                    (i + 2 >= corners || s->edges[i + 2].key != s->edges[i].key);
        if (!pair || !edge_is_convex(s, &s->edges[i], &s->edges[i + 1]))
            return false;
    }
    uint32_t root = find_root(s->parent, 0);
    for (uint32_t f = 1; f < m->face_count; f++)
        if (find_root(s->parent, f) != root)
            return false; /* several pieces: convex each, but not together */
    /* A locally convex vertex turns at most once around: its angles add up to <= 2 pi. */
    for (size_t v = 0; v < m->vertex_count; v++)
        if (s->angle[v] > 2.0 * M_PI + 1e-6)
            return false;
    return true;
}

/* Convex within tol: the mesh is closed (every edge, by position, used once in each
 * direction), connected, every face is planar and convex, every edge and every vertex is
 * locally convex. A closed connected locally convex surface bounds a convex solid
 * (Hadamard's theorem), so that is the same as every vertex being behind every face's
 * plane, checked in O(n log n) instead of O(n^2). false also when a check cannot be made
 * (open or non-manifold meshes, degenerate faces, no memory): sampling then decides. */
static bool is_convex(const adv_mesh* m, double tol)
{
    const adv_allocator* a = m->allocator;
    size_t corners = m->face_offsets[m->face_count];
    surface s = { .m = m, .tol = tol };
    position_key* keys = adv_calloc(a, m->vertex_count, sizeof *keys);
    s.cls = adv_calloc(a, m->vertex_count, sizeof *s.cls);
    s.edges = adv_calloc(a, corners, sizeof *s.edges);
    s.planes = adv_calloc(a, m->face_count, sizeof *s.planes);
    s.parent = adv_calloc(a, m->face_count, sizeof *s.parent);
    s.angle = adv_calloc(a, m->vertex_count, sizeof *s.angle);
    bool convex = keys && s.cls && s.edges && s.planes && s.parent && s.angle;
    if (convex) {
        classify_positions(&s, keys);
        convex = surface_is_convex(&s);
    }
    adv_free(a, keys);
    adv_free(a, s.cls);
    adv_free(a, s.edges);
    adv_free(a, s.planes);
    adv_free(a, s.parent);
    adv_free(a, s.angle);
    return convex;
}

/* ---- sampling --------------------------------------------------------------------------- */

typedef struct ray_grid {
    double d[3], u[3], v[3]; /* the direction and an orthonormal basis across it */
    double u0, v0, du, dv;   /* ray (i, j) is at u0 + (i + 0.37) du, v0 + (j + 0.71) dv */
    uint32_t count[GRID * GRID];
} ray_grid;

static const double OFFSET_U = 0.37, OFFSET_V = 0.71;

/* The 26 axis, edge and corner directions, then 38 from a Fibonacci sphere. */
static void direction(int i, double d[3])
{
    if (i < 26) {
        int c = i < 13 ? i : i + 1; /* skip (0, 0, 0), the 14th of the 3x3x3 cube */
        d[0] = c % 3 - 1;
        d[1] = c / 3 % 3 - 1;
        d[2] = c / 9 - 1;
    } else {
        int k = i - 26;
        double z = 1.0 - (2.0 * k + 1.0) / FIBONACCI_DIRECTIONS;
        double r = sqrt(1.0 - z * z), phi = k * 2.399963229728653; /* the golden angle */
        d[0] = r * cos(phi);
        d[1] = r * sin(phi);
        d[2] = z;
    }
    adv__normalize3(d);
}

static void set_direction(ray_grid* g, int i)
{
    direction(i, g->d);
    /* The axis least along d makes a well-conditioned basis. */
    double a[3] = { 0, 0, 0 };
    int k = fabs(g->d[0]) < fabs(g->d[1]) ? 0 : 1;
    k = fabs(g->d[2]) < fabs(g->d[k]) ? 2 : k;
    a[k] = 1.0;
    cross(a, g->d, g->u);
    adv__normalize3(g->u);
    cross(g->d, g->u, g->v);
}

/* The grid over the projection of the vertices; false when it has no area. */
static bool fit_grid(ray_grid* g, const adv_mesh* m)
{
    double lo[2] = { INFINITY, INFINITY }, hi[2] = { -INFINITY, -INFINITY };
    for (size_t i = 0; i < m->vertex_count; i++) {
        const float* p = m->positions + 3 * i;
        double c[2] = { dot_p(g->u, p), dot_p(g->v, p) };
        for (int k = 0; k < 2; k++) {
            lo[k] = c[k] < lo[k] ? c[k] : lo[k];
            hi[k] = c[k] > hi[k] ? c[k] : hi[k];
        }
    }
    g->u0 = lo[0];
    g->v0 = lo[1];
    g->du = (hi[0] - lo[0]) / GRID;
    g->dv = (hi[1] - lo[1]) / GRID;
    memset(g->count, 0, sizeof g->count);
    return isfinite(g->du) && isfinite(g->dv) && g->du > 0 && g->dv > 0;
}

typedef struct point2 {
    double x, y;
    const float* p; /* the 3D position, for the canonical order of edge ends */
} point2;

static bool position_less(const float* a, const float* b)
{
    for (int k = 0; k < 3; k++)
        if (a[k] != b[k])
            return a[k] < b[k];
    return false;
}

/* Which side of edge a -> b q is on (> 0: left), computed the same way for b -> a up to the
 * sign; 0 (exactly on the edge) counts as inside for one direction of the edge only. */
static bool inside_edge(const point2* a, const point2* b, double qx, double qy)
{
    bool forward = position_less(a->p, b->p);
    const point2* s = forward ? a : b;
    const point2* e = forward ? b : a;
    double f = (e->x - s->x) * (qy - s->y) - (e->y - s->y) * (qx - s->x);
    if (!forward)
        f = -f;
    return f > 0 || (f == 0 && forward);
}

/* Index range of the rays whose coordinate, lo + (i + offset) step, is within [a, b]. */
static bool ray_range(double a, double b, double lo, double step, double offset, int* i0, int* i1)
{
    double first = ceil((a - lo) / step - offset), last = floor((b - lo) / step - offset);
    if (!(first <= last) || last < 0 || first > GRID - 1)
        return false;
    *i0 = first < 0 ? 0 : (int)first;
    *i1 = last > GRID - 1 ? GRID - 1 : (int)last;
    return true;
}

static void cover_triangle(ray_grid* g, const float* p0, const float* p1, const float* p2)
{
    double e1[3] = { (double)p1[0] - p0[0], (double)p1[1] - p0[1], (double)p1[2] - p0[2] };
    double e2[3] = { (double)p2[0] - p0[0], (double)p2[1] - p0[1], (double)p2[2] - p0[2] };
    double n[3];
    cross(e1, e2, n);
    if (!(n[0] * g->d[0] + n[1] * g->d[1] + n[2] * g->d[2] < 0))
        return; /* back-facing, edge-on or degenerate */
    point2 t[3] = { { dot_p(g->u, p0), dot_p(g->v, p0), p0 },
                    { dot_p(g->u, p1), dot_p(g->v, p1), p1 },
                    { dot_p(g->u, p2), dot_p(g->v, p2), p2 } };
    double area = (t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[1].y - t[0].y) * (t[2].x - t[0].x);
    if (!(area != 0))
        return;
    if (area < 0) { /* counter-clockwise in the grid's plane */
        point2 s = t[1];
        t[1] = t[2];
        t[2] = s;
    }
    double xlo = fmin(t[0].x, fmin(t[1].x, t[2].x)), xhi = fmax(t[0].x, fmax(t[1].x, t[2].x));
    double ylo = fmin(t[0].y, fmin(t[1].y, t[2].y)), yhi = fmax(t[0].y, fmax(t[1].y, t[2].y));
    int i0, i1, j0, j1;
    if (!ray_range(xlo, xhi, g->u0, g->du, OFFSET_U, &i0, &i1) ||
        !ray_range(ylo, yhi, g->v0, g->dv, OFFSET_V, &j0, &j1))
        return;
    for (int j = j0; j <= j1; j++) {
        double qy = g->v0 + (j + OFFSET_V) * g->dv;
        for (int i = i0; i <= i1; i++) {
            double qx = g->u0 + (i + OFFSET_U) * g->du;
            if (inside_edge(&t[0], &t[1], qx, qy) && inside_edge(&t[1], &t[2], qx, qy) &&
                inside_edge(&t[2], &t[0], qx, qy))
                g->count[j * GRID + i]++;
        }
    }
}

static uint32_t min4(uint32_t a, uint32_t b, uint32_t c, uint32_t d)
{
    uint32_t ab = a < b ? a : b, cd = c < d ? c : d;
    return ab < cd ? ab : cd;
}

/* The largest count that a 2 x 2 block of neighbouring rays all reach. A ray that grazes a
 * faceted saddle (the inside of a torus) can cross its facets a few extra times, but only
 * in slivers far thinner than a grid cell; real layers cover whole cells. */
static uint32_t block_maximum(const uint32_t* count)
{
    uint32_t most = 0;
    for (int j = 0; j + 1 < GRID; j++) {
        for (int i = 0; i + 1 < GRID; i++) {
            const uint32_t* c = count + j * GRID + i;
            uint32_t m = min4(c[0], c[1], c[GRID], c[GRID + 1]);
            most = m > most ? m : most;
        }
    }
    return most;
}

static uint32_t sample_direction(ray_grid* g, const adv_mesh* m)
{
    if (!fit_grid(g, m))
        return 0;
    for (size_t f = 0; f < m->face_count; f++) {
        const uint32_t* idx = adv_mesh_face(m, f);
        uint32_t size = adv_mesh_face_size(m, f);
        const float* p0 = m->positions + 3 * (size_t)idx[0];
        for (uint32_t k = 1; k + 1 < size; k++)
            cover_triangle(g, p0, m->positions + 3 * (size_t)idx[k],
                           m->positions + 3 * (size_t)idx[k + 1]);
    }
    return block_maximum(g->count);
}

uint32_t adv_mesh_convexity(const adv_mesh* m)
{
    ADV_ASSERT(m);
    if (m->vertex_count == 0 || m->face_count == 0)
        return 0;
    if (is_convex(m, 1e-5 * adv_mesh_size(m)))
        return 1;
    ray_grid* g = adv_alloc(m->allocator, sizeof *g);
    if (!g) {
        adv_logf(ADV_LOG_ERROR, "mesh convexity: out of memory for the ray grid");
        return 0;
    }
    uint32_t most = 1;
    for (int i = 0; i < 26 + FIBONACCI_DIRECTIONS; i++) {
        set_direction(g, i);
        uint32_t c = sample_direction(g, m);
        most = c > most ? c : most;
    }
    adv_free(m->allocator, g);
    return most;
}
