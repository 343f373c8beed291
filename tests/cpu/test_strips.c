/* Strips and fans (course 3.4.1): a decoder written here turns every stream back into
 * triangles (restart and degenerate-joined strips with alternating winding, restart-separated
 * fans; degenerate triangles skipped) and compares them with the input as multisets of
 * oriented triangles (any rotation, none lost, none added, none flipped), on grids, closed
 * and seamed spheres and tori, boundaries, holes, non-manifold edges, inconsistent windings,
 * degenerate and isolated triangles and random soups, each also shuffled; the stats are
 * checked against the stream; errors, empty input, allocator use and quality bounds. */
#include "advgl_test.h"

#include <advgl/shapes.h>
#include <advgl/strips.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define RESTART ADV_STRIPS_RESTART_INDEX

/* ---- triangle lists ------------------------------------------------------------------ */

typedef struct tri_list {
    uint32_t* idx; /* 3 per triangle */
    size_t tris, cap;
    size_t vertices;
} tri_list;

static void push_tri(tri_list* l, uint32_t a, uint32_t b, uint32_t c)
{
    if (l->tris == l->cap) {
        l->cap = l->cap ? 2 * l->cap : 64;
        l->idx = realloc(l->idx, l->cap * 3 * sizeof *l->idx);
        assert_non_null(l->idx);
    }
    uint32_t* t = l->idx + 3 * l->tris++;
    t[0] = a, t[1] = b, t[2] = c;
    uint32_t m = a > b ? (a > c ? a : c) : (b > c ? b : c);
    if (m + 1 > l->vertices)
        l->vertices = m + 1;
}

static void free_list(tri_list* l)
{
    free(l->idx);
    *l = (tri_list){ 0 };
}

static uint32_t rng(uint32_t* s)
{
    *s ^= *s << 13;
    *s ^= *s >> 17;
    *s ^= *s << 5;
    return *s;
}

/* The same triangles in a random order, each rotated by a random amount (fixed seed). */
static tri_list shuffled(const tri_list* src, uint32_t seed)
{
    tri_list l = { 0 };
    for (size_t i = 0; i < src->tris; i++)
        push_tri(&l, src->idx[3 * i], src->idx[3 * i + 1], src->idx[3 * i + 2]);
    l.vertices = src->vertices;
    for (size_t i = l.tris; i > 1; i--) {
        size_t j = rng(&seed) % i;
        uint32_t t[3];
        memcpy(t, l.idx + 3 * (i - 1), sizeof t);
        memcpy(l.idx + 3 * (i - 1), l.idx + 3 * j, sizeof t);
        memcpy(l.idx + 3 * j, t, sizeof t);
    }
    for (size_t i = 0; i < l.tris; i++) {
        uint32_t *t = l.idx + 3 * i, r = rng(&seed) % 3, a = t[0];
        if (r == 1)
            t[0] = t[1], t[1] = t[2], t[2] = a;
        else if (r == 2)
            t[0] = t[2], t[2] = t[1], t[1] = a;
    }
    return l;
}

/* An adv_mesh holding the list's triangles (positions all zero: only indices matter). */
static void to_mesh(adv_mesh* m, const tri_list* l)
{
    assert_int_equal(adv_mesh_init(m, l->vertices ? l->vertices : 1, 0, l->tris, 3 * l->tris, NULL),
                     ADV_OK);
    if (l->tris) {
        adv_mesh_set_uniform_faces(m, 3);
        memcpy(m->indices, l->idx, 3 * l->tris * sizeof *l->idx);
    }
}

/* ---- decoding and comparing ------------------------------------------------------------ */

typedef struct tri3 {
    uint32_t v[3];
} tri3;

static tri3 canonical(uint32_t a, uint32_t b, uint32_t c)
{
    if (b < a && b < c)
        return (tri3){ { b, c, a } };
    if (c < a && c < b)
        return (tri3){ { c, a, b } };
    return (tri3){ { a, b, c } };
}

static int tri_cmp(const void* pa, const void* pb)
{
    const tri3 *a = pa, *b = pb;
    for (int k = 0; k < 3; k++)
        if (a->v[k] != b->v[k])
            return a->v[k] < b->v[k] ? -1 : 1;
    return 0;
}

static bool is_degenerate(uint32_t a, uint32_t b, uint32_t c) { return a == b || b == c || a == c; }

typedef struct decoded {
    tri3* tris;
    size_t count;      /* triangles drawn */
    size_t degenerate; /* zero-area triangles skipped */
    size_t segments;   /* restart-separated pieces */
    size_t singles;    /* pieces of exactly 3 indices */
    size_t restarts;
} decoded;

/* GL_TRIANGLE_STRIP (fan = false) or GL_TRIANGLE_FAN with primitive restart. */
static decoded decode(const uint32_t* s, size_t n, bool fan, size_t vertex_count)
{
    decoded d = { calloc(n + 1, sizeof(tri3)), 0, 0, 0, 0, 0 };
    assert_non_null(d.tris);
    if (n == 0)
        return d;
    size_t start = 0;
    for (size_t i = 0; i <= n; i++) {
        if (i == n || s[i] == RESTART) {
            assert_true(i > start); /* no empty pieces, no leading or trailing restart */
            d.segments++;
            d.singles += i - start == 3;
            assert_true(i - start >= 3);
            d.restarts += i < n;
            start = i + 1;
            continue;
        }
        assert_true(s[i] < vertex_count);
        size_t k = i - start;
        if (k < 2)
            continue;
        uint32_t a = fan ? s[start] : s[i - 2], b = s[i - 1], c = s[i];
        if (!fan && (k & 1)) {
            uint32_t t = a;
            a = b, b = t;
        }
        if (is_degenerate(a, b, c))
            d.degenerate++;
        else
            d.tris[d.count++] = canonical(a, b, c);
    }
    return d;
}

/* The non-degenerate triangles of the list, canonical and sorted. */
static tri3* expected_of(const tri_list* l, size_t* count)
{
    tri3* e = calloc(l->tris + 1, sizeof *e);
    assert_non_null(e);
    *count = 0;
    for (size_t i = 0; i < l->tris; i++) {
        const uint32_t* t = l->idx + 3 * i;
        if (!is_degenerate(t[0], t[1], t[2]))
            e[(*count)++] = canonical(t[0], t[1], t[2]);
    }
    qsort(e, *count, sizeof *e, tri_cmp);
    return e;
}

static void assert_same_triangles(const tri_list* l, decoded* d, const char* what)
{
    size_t ne;
    tri3* e = expected_of(l, &ne);
    qsort(d->tris, d->count, sizeof *d->tris, tri_cmp);
    if (ne != d->count || memcmp(e, d->tris, ne * sizeof *e) != 0) {
        size_t i = 0;
        while (i < ne && i < d->count && !tri_cmp(&e[i], &d->tris[i]))
            i++;
        fprintf(stderr, "%s: %zu triangles expected, %zu drawn; first difference at %zu\n", what,
                ne, d->count, i);
        fail();
    }
    free(e);
}

/* ---- strips, every mode ------------------------------------------------------------------- */

static const adv_strips_desc strip_modes[] = {
    { 0 }, /* restart, swaps */
    { .swaps = ADV_STRIPS_SWAPS_NONE },
    { .join = ADV_STRIPS_JOIN_DEGENERATE },
    { .join = ADV_STRIPS_JOIN_DEGENERATE, .swaps = ADV_STRIPS_SWAPS_NONE },
};

/* adv_strips_decode gives the test decoder's triangles, in the same order and winding, with
 * strip numbers that only grow and stay below the number of pieces. */
static void check_library_decode(const uint32_t* stream, size_t n, const decoded* d)
{
    uint32_t* tris = malloc((3 * n + 3) * sizeof *tris);
    uint32_t* ids = malloc((n + 1) * sizeof *ids);
    assert_non_null(tris);
    assert_non_null(ids);
    size_t count = adv_strips_decode(tris, n, stream, n, ids);
    assert_int_equal(count, d->count);
    for (size_t t = 0; t < count; t++) {
        tri3 c = canonical(tris[3 * t], tris[3 * t + 1], tris[3 * t + 2]);
        assert_memory_equal(&c, &d->tris[t], sizeof c);
        assert_true(ids[t] < (d->segments ? d->segments : 1));
        assert_true(t == 0 || ids[t] >= ids[t - 1]);
    }
    free(tris);
    free(ids);
}

/* Strip the list in one mode, decode, compare, check the stats. Returns the stats. */
static adv_strips_stats check_strips_mode(const tri_list* l, const adv_strips_desc* desc,
                                          const char* what)
{
    adv_mesh m;
    to_mesh(&m, l);
    size_t cap = adv_strips_bound(m.face_count, desc), n = 12345;
    uint32_t* dst = malloc((cap + 1) * sizeof *dst);
    assert_non_null(dst);
    adv_strips_stats st;
    assert_int_equal(adv_strips_build(dst, cap, &m, desc, &n, &st), ADV_OK);
    assert_true(n <= cap);
    bool degen = desc->join == ADV_STRIPS_JOIN_DEGENERATE;
    decoded d = decode(dst, n, false, m.vertex_count);
    check_library_decode(dst, n, &d); /* before assert_same_triangles sorts d */
    assert_same_triangles(l, &d, what);
    size_t ne;
    free(expected_of(l, &ne));
    assert_int_equal(st.triangles, ne);
    assert_int_equal(st.dropped, l->tris - ne);
    assert_int_equal(st.indices, n);
    if (ne)
        assert_true(fabs(st.indices_per_triangle - (double)n / (double)ne) < 1e-12);
    else
        assert_true(st.indices_per_triangle == 0.0 && n == 0);
    if (desc->swaps == ADV_STRIPS_SWAPS_NONE) /* at most a parity fix at each start */
        assert_true(st.swaps <= st.strips);
    if (!degen && ne) {
        /* each swap is exactly one zero-area triangle; strips and singles are pieces */
        assert_int_equal(st.strips, d.segments);
        assert_int_equal(st.singletons, d.singles);
        assert_int_equal(st.swaps, d.degenerate);
        assert_int_equal(n, ne + 2 * st.strips + st.swaps + (st.strips - 1));
    } else if (ne) {
        assert_int_equal(d.restarts, 0);
        assert_true(st.strips >= 1 && st.singletons <= st.strips);
        /* a strip costs 2 + its triangles + its swaps; a join 2 or 3 (or 1 at the start) */
        size_t base = ne + 2 * st.strips + st.swaps;
        assert_true(n >= base + 2 * (st.strips - 1));
        assert_true(n <= base + 3 * (st.strips - 1) + 1);
    }
    free(d.tris);
    free(dst);
    adv_mesh_deinit(&m);
    return st;
}

/* Every mode, on the list as given and shuffled (twice, different seeds). */
static void check_strips(const tri_list* l, const char* what)
{
    char name[128];
    for (size_t i = 0; i < sizeof strip_modes / sizeof *strip_modes; i++) {
        snprintf(name, sizeof name, "%s, strips mode %zu", what, i);
        check_strips_mode(l, &strip_modes[i], name);
        for (uint32_t seed = 1; seed <= 2; seed++) {
            tri_list s = shuffled(l, 0x9E3779B9u * seed);
            snprintf(name, sizeof name, "%s, shuffled %u, strips mode %zu", what, seed, i);
            check_strips_mode(&s, &strip_modes[i], name);
            free_list(&s);
        }
    }
}

/* Fans of the list's triangles (plus the checks of the stats). */
static adv_fans_stats check_fans_list(const tri_list* l, const char* what)
{
    adv_mesh m;
    to_mesh(&m, l);
    size_t cap = adv_fans_bound(m.face_count, NULL), n = 777;
    uint32_t* dst = malloc((cap + 1) * sizeof *dst);
    assert_non_null(dst);
    adv_fans_stats st;
    assert_int_equal(adv_fans_build(dst, cap, &m, NULL, &n, &st), ADV_OK);
    assert_true(n <= cap);
    decoded d = decode(dst, n, true, m.vertex_count);
    assert_same_triangles(l, &d, what);
    assert_int_equal(d.degenerate, 0);
    assert_int_equal(st.triangles, d.count);
    assert_int_equal(st.dropped, l->tris - d.count);
    assert_int_equal(st.indices, n);
    assert_int_equal(st.fans, n ? d.segments : 0);
    assert_int_equal(st.singletons, n ? d.singles : 0);
    if (d.count)
        assert_int_equal(n, d.count + 2 * st.fans + st.fans - 1);
    free(d.tris);
    free(dst);
    adv_mesh_deinit(&m);
    return st;
}

static void check_fans(const tri_list* l, const char* what)
{
    char name[128];
    check_fans_list(l, what);
    tri_list s = shuffled(l, 12345u);
    snprintf(name, sizeof name, "%s, shuffled, fans", what);
    check_fans_list(&s, name);
    free_list(&s);
}

static void check_all(const tri_list* l, const char* what)
{
    check_strips(l, what);
    check_fans(l, what);
}

/* ---- meshes ----------------------------------------------------------------------------- */

/* nx x ny quads split along one diagonal (or alternating ones), counter-clockwise. */
static tri_list grid(uint32_t nx, uint32_t ny, bool alternate)
{
    tri_list l = { 0 };
    uint32_t w = nx + 1;
    for (uint32_t y = 0; y < ny; y++)
        for (uint32_t x = 0; x < nx; x++) {
            uint32_t a = y * w + x, b = a + 1, c = a + w, d = c + 1;
            if (alternate && (x + y) % 2) {
                push_tri(&l, a, b, c);
                push_tri(&l, b, d, c);
            } else {
                push_tri(&l, a, b, d);
                push_tri(&l, a, d, c);
            }
        }
    l.vertices = (size_t)w * (ny + 1);
    return l;
}

/* A closed torus: an nx x ny grid whose opposite sides share their vertices. */
static tri_list closed_torus(uint32_t nx, uint32_t ny)
{
    tri_list l = { 0 };
    for (uint32_t y = 0; y < ny; y++)
        for (uint32_t x = 0; x < nx; x++) {
            uint32_t x1 = (x + 1) % nx, y1 = (y + 1) % ny;
            uint32_t a = y * nx + x, b = y * nx + x1, c = y1 * nx + x, d = y1 * nx + x1;
            push_tri(&l, a, b, d);
            push_tri(&l, a, d, c);
        }
    return l;
}

static tri_list from_shape(const uint32_t* idx, adv_shape_counts n)
{
    tri_list l = { 0 };
    for (size_t i = 0; i + 2 < n.indices; i += 3)
        push_tri(&l, idx[i], idx[i + 1], idx[i + 2]);
    l.vertices = n.vertices;
    return l;
}

static tri_list shape_sphere(uint32_t slices, uint32_t stacks)
{
    adv_sphere_desc d = { .slices = slices, .stacks = stacks };
    adv_shape_counts b = adv_shape_sphere_bound(&d);
    float* pos = malloc(b.vertices * 12);
    uint32_t* idx = malloc(b.indices * 4);
    assert_non_null(pos);
    assert_non_null(idx);
    adv_shape_counts n = adv_shape_sphere_build(
        &(adv_shape_buffers){ pos, NULL, NULL, b.vertices, idx, b.indices }, &d);
    tri_list l = from_shape(idx, n);
    free(pos);
    free(idx);
    return l;
}

static tri_list shape_torus(uint32_t rings, uint32_t sides)
{
    adv_torus_desc d = { .rings = rings, .sides = sides };
    adv_shape_counts b = adv_shape_torus_bound(&d);
    float* pos = malloc(b.vertices * 12);
    uint32_t* idx = malloc(b.indices * 4);
    assert_non_null(pos);
    assert_non_null(idx);
    adv_shape_counts n = adv_shape_torus_build(
        &(adv_shape_buffers){ pos, NULL, NULL, b.vertices, idx, b.indices }, &d);
    tri_list l = from_shape(idx, n);
    free(pos);
    free(idx);
    return l;
}

/* An icosahedron subdivided `levels` times: closed, vertices of valence 5 and 6. */
static tri_list icosphere(int levels)
{
    static const uint32_t faces[20][3] = { { 0, 11, 5 },  { 0, 5, 1 },  { 0, 1, 7 },  { 0, 7, 10 },
                                           { 0, 10, 11 }, { 1, 5, 9 },  { 5, 11, 4 }, { 11, 10, 2 },
                                           { 10, 7, 6 },  { 7, 1, 8 },  { 3, 9, 4 },  { 3, 4, 2 },
                                           { 3, 2, 6 },   { 3, 6, 8 },  { 3, 8, 9 },  { 4, 9, 5 },
                                           { 2, 4, 11 },  { 6, 2, 10 }, { 8, 6, 7 },  { 9, 8, 1 } };
    tri_list l = { 0 };
    for (int f = 0; f < 20; f++)
        push_tri(&l, faces[f][0], faces[f][1], faces[f][2]);
    for (int lv = 0; lv < levels; lv++) {
        /* midpoints by a dense table over vertex pairs (small meshes only) */
        size_t nv = l.vertices;
        uint32_t* mid = malloc(nv * nv * sizeof *mid);
        assert_non_null(mid);
        memset(mid, 0xFF, nv * nv * sizeof *mid);
        tri_list next = { 0 };
        next.vertices = nv;
        uint32_t fresh = (uint32_t)nv;
        for (size_t i = 0; i < l.tris; i++) {
            uint32_t v[3], m[3];
            memcpy(v, l.idx + 3 * i, sizeof v);
            for (int k = 0; k < 3; k++) {
                uint32_t a = v[k], b = v[(k + 1) % 3], lo = a < b ? a : b, hi = a ^ b ^ lo;
                uint32_t* slot = &mid[(size_t)lo * nv + hi];
                if (*slot == 0xFFFFFFFFu)
                    *slot = fresh++;
                m[k] = *slot;
            }
            push_tri(&next, v[0], m[0], m[2]);
            push_tri(&next, m[0], v[1], m[1]);
            push_tri(&next, m[2], m[1], v[2]);
            push_tri(&next, m[0], m[1], m[2]);
        }
        free(mid);
        free_list(&l);
        l = next;
    }
    return l;
}

/* ---- tests --------------------------------------------------------------------------------- */

static void test_grids(void** st)
{
    (void)st;
    tri_list g = grid(7, 5, false);
    check_all(&g, "grid 7x5");
    free_list(&g);
    g = grid(6, 6, true);
    check_all(&g, "grid 6x6 alternating");
    free_list(&g);
    g = grid(1, 1, false);
    check_all(&g, "one quad");
    free_list(&g);
    g = grid(13, 1, false);
    check_all(&g, "grid 13x1");
    free_list(&g);
}

static void test_spheres_and_tori(void** st)
{
    (void)st;
    tri_list l = shape_sphere(16, 8);
    check_all(&l, "lat-long sphere (seamed)");
    free_list(&l);
    l = shape_torus(12, 8);
    check_all(&l, "torus (seamed)");
    free_list(&l);
    l = closed_torus(9, 6);
    check_all(&l, "closed torus 9x6");
    free_list(&l);
    l = closed_torus(3, 3);
    check_all(&l, "closed torus 3x3");
    free_list(&l);
    l = icosphere(2);
    check_all(&l, "icosphere 2");
    free_list(&l);
}

/* A grid with quads cut out: an inner hole, a notch at the boundary, a missing triangle. */
static void test_boundaries_and_holes(void** st)
{
    (void)st;
    tri_list g = grid(10, 8, false), l = { 0 };
    for (size_t i = 0; i < g.tris; i++) {
        size_t quad = i / 2, x = quad % 10, y = quad / 10;
        bool hole = x >= 3 && x <= 5 && y >= 2 && y <= 4;
        bool notch = x == 9 && y >= 3 && y <= 5;
        if (hole || notch || i == 137)
            continue;
        push_tri(&l, g.idx[3 * i], g.idx[3 * i + 1], g.idx[3 * i + 2]);
    }
    l.vertices = g.vertices;
    check_all(&l, "grid with holes");
    free_list(&l);
    free_list(&g);
}

/* Edges shared by three or four triangles (a fin, a book), the same triangle twice, a
 * triangle and its flipped twin (double-sided), two triangles meeting at one vertex, and a
 * grid with some triangles wound the other way. */
static void test_non_manifold_and_inconsistent(void** st)
{
    (void)st;
    tri_list l = { 0 };
    push_tri(&l, 0, 1, 2);
    push_tri(&l, 1, 0, 3);
    push_tri(&l, 1, 0, 4); /* third at edge 0-1 */
    push_tri(&l, 0, 1, 5); /* fourth, wound like the first */
    push_tri(&l, 2, 1, 6);
    push_tri(&l, 7, 8, 9);
    push_tri(&l, 7, 8, 9);    /* duplicate */
    push_tri(&l, 9, 8, 7);    /* flipped twin */
    push_tri(&l, 9, 10, 11);  /* bowtie at vertex 9 */
    push_tri(&l, 12, 13, 14); /* isolated */
    check_all(&l, "non-manifold");
    free_list(&l);

    tri_list g = grid(8, 6, false);
    for (size_t i = 0; i < g.tris; i += 5) { /* flip every fifth triangle */
        uint32_t t = g.idx[3 * i + 1];
        g.idx[3 * i + 1] = g.idx[3 * i + 2];
        g.idx[3 * i + 2] = t;
    }
    check_all(&g, "grid with flipped triangles");
    free_list(&g);

    /* a double-sided sheet: every triangle of a grid also wound the other way */
    g = grid(5, 4, false);
    size_t n = g.tris;
    for (size_t i = 0; i < n; i++)
        push_tri(&g, g.idx[3 * i + 2], g.idx[3 * i + 1], g.idx[3 * i]);
    check_all(&g, "double-sided grid");
    free_list(&g);
}

/* Degenerate triangles are dropped (they cover no pixel), counted in stats.dropped. */
static void test_degenerate_triangles(void** st)
{
    (void)st;
    tri_list g = grid(6, 4, false);
    push_tri(&g, 3, 3, 4);
    push_tri(&g, 5, 6, 6);
    push_tri(&g, 8, 9, 8);
    push_tri(&g, 2, 2, 2);
    check_all(&g, "grid and degenerates");
    adv_strips_stats s = check_strips_mode(&g, &strip_modes[0], "degenerates");
    assert_int_equal(s.dropped, 4);
    assert_int_equal(s.triangles, 48);
    free_list(&g);

    tri_list only = { 0 };
    push_tri(&only, 1, 1, 2);
    push_tri(&only, 0, 0, 0);
    s = check_strips_mode(&only, &strip_modes[0], "only degenerates");
    assert_int_equal(s.indices, 0);
    assert_int_equal(s.dropped, 2);
    check_fans(&only, "only degenerates");
    free_list(&only);
}

static void test_isolated_triangles(void** st)
{
    (void)st;
    tri_list l = { 0 };
    for (uint32_t i = 0; i < 9; i++)
        push_tri(&l, 3 * i, 3 * i + 1, 3 * i + 2);
    check_all(&l, "isolated");
    adv_strips_stats s = check_strips_mode(&l, &strip_modes[0], "isolated");
    assert_int_equal(s.strips, 9);
    assert_int_equal(s.singletons, 9);
    assert_int_equal(s.indices, 9 * 3 + 8);
    /* joined by degenerates: each single triangle can start on either parity */
    s = check_strips_mode(&l, &strip_modes[2], "isolated, degenerate joins");
    assert_int_equal(s.indices, 9 * 3 + 8 * 2);
    free_list(&l);

    tri_list one = { 0 };
    push_tri(&one, 0, 1, 2);
    check_all(&one, "one triangle");
    free_list(&one);
}

/* Random soups over few vertices: duplicates, both windings, non-manifold edges, degenerates. */
static void test_random_soups(void** st)
{
    (void)st;
    const struct {
        uint32_t vertices, tris, seed;
    } soups[] = { { 6, 40, 1 }, { 12, 200, 2 }, { 40, 600, 3 }, { 300, 2000, 4 }, { 4, 30, 5 } };
    for (size_t i = 0; i < sizeof soups / sizeof *soups; i++) {
        tri_list l = { 0 };
        uint32_t s = 0x1234567u + soups[i].seed * 7919u;
        for (uint32_t t = 0; t < soups[i].tris; t++) {
            uint32_t a = rng(&s) % soups[i].vertices, b = rng(&s) % soups[i].vertices;
            uint32_t c = rng(&s) % soups[i].vertices;
            push_tri(&l, a, b, c);
        }
        l.vertices = soups[i].vertices;
        char name[64];
        snprintf(name, sizeof name, "soup %zu", i);
        check_all(&l, name);
        free_list(&l);
    }
    /* a soup of nearby triangles: random triangles of a grid's vertices, one per cell area */
    tri_list l = { 0 };
    uint32_t s = 99;
    for (uint32_t t = 0; t < 1500; t++) {
        uint32_t x = rng(&s) % 20, y = rng(&s) % 20, a = y * 21 + x;
        uint32_t r = rng(&s) % 4;
        uint32_t q[4] = { a, a + 1, a + 22, a + 21 };
        push_tri(&l, q[r], q[(r + 1) % 4], q[(r + 2) % 4]);
    }
    check_all(&l, "local soup");
    free_list(&l);
}

/* Quality: the greedy strips are what the course promises on regular meshes. */
static void test_quality(void** st)
{
    (void)st;
    /* a grid: one strip per row (figure 10), so T + 3 * rows - 1 indices with restarts */
    tri_list g = grid(32, 16, false);
    adv_strips_stats s = check_strips_mode(&g, &strip_modes[0], "grid 32x16");
    assert_true(s.indices <= g.tris + 3 * 16 - 1);
    assert_int_equal(s.singletons, 0);
    s = check_strips_mode(&g, &strip_modes[1], "grid 32x16 sequential");
    assert_true(s.indices <= g.tris + 3 * 16 - 1);
    free_list(&g);
    /* shuffled: the same, whatever the order */
    g = grid(32, 16, false);
    tri_list sh = shuffled(&g, 77);
    s = check_strips_mode(&sh, &strip_modes[0], "grid 32x16 shuffled");
    assert_true(s.indices <= g.tris + 3 * 16 - 1);
    free_list(&sh);
    free_list(&g);
    /* a closed icosphere: long strips, well under 1.1 indices per triangle */
    tri_list ico = icosphere(3);
    s = check_strips_mode(&ico, &strip_modes[0], "icosphere 3");
    assert_true(s.indices_per_triangle < 1.1);
    assert_true(s.singletons * 50 < ico.tris);
    sh = shuffled(&ico, 5);
    s = check_strips_mode(&sh, &strip_modes[0], "icosphere 3 shuffled");
    assert_true(s.indices_per_triangle < 1.1);
    free_list(&sh);
    /* sequential strips (no swaps) are longer than a triangle list still */
    s = check_strips_mode(&ico, &strip_modes[1], "icosphere 3 sequential");
    assert_true(s.indices_per_triangle < 1.6);
    free_list(&ico);
}

/* A grid of n x n quads split along one diagonal, a = (x, y) to d = (x + 1, y + 1) (slash,
 * as grid()) or b = (x + 1, y) to c = (x, y + 1), with a lattice of square holes: the middle
 * h x h quads of every p x p block left out. */
static bool in_hole(uint32_t x, uint32_t y, uint32_t h, uint32_t p)
{
    uint32_t lo = (p - h) / 2;
    return x % p >= lo && x % p < lo + h && y % p >= lo && y % p < lo + h;
}

static tri_list holed_grid(uint32_t n, uint32_t h, uint32_t p, bool slash)
{
    tri_list l = { 0 };
    uint32_t w = n + 1;
    for (uint32_t y = 0; y < n; y++)
        for (uint32_t x = 0; x < n; x++) {
            uint32_t a = y * w + x, b = a + 1, c = a + w, d = c + 1;
            if (in_hole(x, y, h, p))
                continue;
            if (slash) {
                push_tri(&l, a, b, d);
                push_tri(&l, a, d, c);
            } else {
                push_tri(&l, a, b, c);
                push_tri(&l, b, d, c);
            }
        }
    l.vertices = (size_t)w * w;
    return l;
}

/* The strips of figure 10 for that grid, written here: one per run of quads between holes,
 * along the rows for the slash diagonal (c a, then d b for each quad) and along the columns
 * for the other (a b, then c d for each quad), restart-separated. Those are the directions
 * in which a strip of whole quads starts on an even triangle, so each run costs its
 * triangles and two indices, and the stream T + 3 * runs - 1. Returns its length. */
static size_t holed_grid_rows(uint32_t* out, uint32_t n, uint32_t h, uint32_t p, bool slash)
{
    uint32_t w = n + 1;
    size_t k = 0;
    for (uint32_t i = 0; i < n; i++) /* a row (slash) or a column */
        for (uint32_t j = 0; j < n;) {
            uint32_t x = slash ? j : i, y = slash ? i : j;
            if (in_hole(x, y, h, p)) {
                j++;
                continue;
            }
            if (k)
                out[k++] = RESTART;
            uint32_t a = y * w + x;
            out[k++] = slash ? a + w : a; /* c or a */
            out[k++] = slash ? a : a + 1; /* a or b */
            for (; j < n && !in_hole(slash ? j : i, slash ? i : j, h, p); j++) {
                a = slash ? i * w + j : j * w + i;
                out[k++] = slash ? a + w + 1 : a + w; /* d or c */
                out[k++] = slash ? a + 1 : a + w + 1; /* b or d */
            }
        }
    return k;
}

/* Grids with holes, where sequential strips used to turn from rows to columns and back
 * around the holes (each turn a restart, each column a parity fix): every mode draws the
 * grid exactly, and with restarts the stream is never longer than the rows above, which the
 * test's own decoder checks draw the grid exactly too (the 40 x 40 grid is one where swaps
 * beat them by an index). The version before this test sent 8473 indices for the 64 x 64
 * grids, 98 more than the rows' 8375, and 2333 for the 33 x 33 ones, 41 more than 2292. */
static void test_holed_grids(void** st)
{
    (void)st;
    static const uint32_t cases[][3] = { { 64, 2, 32 }, { 40, 3, 10 }, { 33, 1, 8 } };
    char what[96];
    for (size_t c = 0; c < sizeof cases / sizeof *cases; c++)
        for (int slash = 1; slash >= 0; slash--) {
            uint32_t n = cases[c][0], h = cases[c][1], p = cases[c][2];
            snprintf(what, sizeof what, "holed grid %u, %ux%u holes every %u, %s", n, h, h, p,
                     slash ? "slash" : "backslash");
            tri_list g = holed_grid(n, h, p, slash);
            uint32_t* rows = malloc(4 * g.tris * sizeof *rows);
            assert_non_null(rows);
            size_t nr = holed_grid_rows(rows, n, h, p, slash);
            decoded d = decode(rows, nr, false, g.vertices);
            assert_int_equal(d.degenerate, 0);
            assert_same_triangles(&g, &d, "the rows of figure 10");
            assert_int_equal(nr, g.tris + 3 * d.segments - 1);
            free(d.tris);
            check_strips(&g, what);       /* every mode, shuffled too: exactly the grid */
            for (int m = 0; m < 2; m++) { /* restarts, with and without swaps */
                assert_true(strip_modes[m].join != ADV_STRIPS_JOIN_DEGENERATE);
                adv_strips_stats s = check_strips_mode(&g, &strip_modes[m], what);
                if (s.indices > nr)
                    fprintf(stderr, "%s, mode %d: %zu indices, the rows %zu\n", what, m, s.indices,
                            nr);
                assert_true(s.indices <= nr);
                tri_list sh = shuffled(&g, 99);
                s = check_strips_mode(&sh, &strip_modes[m], what);
                assert_true(s.indices <= nr);
                free_list(&sh);
            }
            free(rows);
            free_list(&g);
        }
}

/* ---- fans ------------------------------------------------------------------------------ */

/* A mesh of polygons: faces listed with their sizes. */
static void polygon_mesh(adv_mesh* m, const uint32_t* sizes, size_t faces, const uint32_t* idx,
                         size_t vertices)
{
    size_t n = 0;
    for (size_t f = 0; f < faces; f++)
        n += sizes[f];
    assert_int_equal(adv_mesh_init(m, vertices, 0, faces, n, NULL), ADV_OK);
    memcpy(m->indices, idx, n * sizeof *idx);
    m->face_offsets[0] = 0;
    for (size_t f = 0; f < faces; f++)
        m->face_offsets[f + 1] = m->face_offsets[f] + sizes[f];
}

/* Fans of a polygon mesh against its faces' fan triangulations. */
static adv_fans_stats check_fans_mesh(const adv_mesh* m, const char* what)
{
    tri_list want = { 0 };
    for (size_t f = 0; f < m->face_count; f++) {
        const uint32_t* fv = adv_mesh_face(m, f);
        for (uint32_t i = 1; i + 1 < adv_mesh_face_size(m, f); i++)
            push_tri(&want, fv[0], fv[i], fv[i + 1]);
    }
    size_t cap = adv_fans_bound(adv_mesh_triangle_count(m), NULL), n;
    uint32_t* dst = malloc((cap + 1) * sizeof *dst);
    assert_non_null(dst);
    adv_fans_stats st;
    assert_int_equal(adv_fans_build(dst, cap, m, NULL, &n, &st), ADV_OK);
    decoded d = decode(dst, n, true, m->vertex_count);
    assert_same_triangles(&want, &d, what);
    assert_int_equal(d.degenerate, 0);
    assert_int_equal(st.triangles, d.count);
    assert_int_equal(st.dropped, want.tris - d.count);
    assert_int_equal(st.indices, n);
    assert_int_equal(st.fans, d.segments);
    assert_int_equal(st.singletons, d.singles);
    free(d.tris);
    free(dst);
    free_list(&want);
    return st;
}

/* A cone: n triangles around the apex, closed, and its base as one convex polygon. */
static void test_fans_cone_and_polygon(void** st)
{
    (void)st;
    enum { N = 12 };
    uint32_t idx[3 * N + N], sizes[N + 1];
    for (uint32_t i = 0; i < N; i++) {
        idx[3 * i] = N, idx[3 * i + 1] = i, idx[3 * i + 2] = (i + 1) % N; /* apex is N */
        sizes[i] = 3;
        idx[3 * N + i] = N - 1 - i; /* the base, seen from below */
    }
    sizes[N] = N;
    adv_mesh m;
    polygon_mesh(&m, sizes, N + 1, idx, N + 1);
    adv_fans_stats s = check_fans_mesh(&m, "cone");
    assert_int_equal(s.fans, 2); /* the ring around the apex and the base */
    assert_int_equal(s.indices, (N + 2) + 1 + N);
    assert_int_equal(s.triangles, N + N - 2);
    assert_int_equal(s.singletons, 0);
    adv_mesh_deinit(&m);

    /* an open cone (a fanned convex polygon as triangles, given shuffled): one fan */
    tri_list l = { 0 };
    for (uint32_t i = 1; i + 1 < N; i++)
        push_tri(&l, 0, i, i + 1);
    tri_list sh = shuffled(&l, 3);
    s = check_fans_list(&sh, "fanned polygon");
    assert_int_equal(s.fans, 1);
    assert_int_equal(s.indices, N);
    free_list(&sh);
    free_list(&l);
}

static void test_fans_polygons(void** st)
{
    (void)st;
    /* quads of a grid, a pentagon with a repeated vertex (two degenerate fan triangles
     * dropped, the fan split), a triangle */
    uint32_t idx[] = { 0, 1, 5,  4,  1,  2,  6,  5,  2,  3,  7,  6,  4, 5,
                       9, 8, 10, 11, 11, 12, 13, 10, 12, 14, 20, 21, 22 };
    uint32_t sizes[] = { 4, 4, 4, 4, 5, 3, 3 };
    adv_mesh m;
    polygon_mesh(&m, sizes, 7, idx, 23);
    /* pentagon (10, 11, 11, 12, 13): triangles (10,11,11) degenerate, (10,11,12), (10,12,13) */
    adv_fans_stats s = check_fans_mesh(&m, "polygons");
    assert_int_equal(s.dropped, 1);
    assert_int_equal(s.triangles, 4 * 2 + 2 + 2);
    adv_mesh_deinit(&m);
}

static void test_fans_meshes(void** st)
{
    (void)st;
    tri_list l = icosphere(2);
    adv_fans_stats s = check_fans_list(&l, "icosphere fans");
    assert_true(s.indices_per_triangle < 2.5);
    free_list(&l);
    l = shape_sphere(24, 12); /* poles are cones */
    s = check_fans_list(&l, "sphere fans");
    free_list(&l);
}

/* ---- errors, empty input, memory ------------------------------------------------------------- */

static void test_errors(void** st)
{
    (void)st;
    adv_test_log_capture();
    uint32_t idx[] = { 0, 1, 2, 0, 2, 3, 4 };
    uint32_t sizes[] = { 3, 4 };
    adv_mesh m;
    polygon_mesh(&m, sizes, 2, idx, 5);
    uint32_t dst[64];
    size_t n = 99;
    adv_strips_stats s;
    adv_test_log_clear();
    assert_int_equal(adv_strips_build(dst, 64, &m, NULL, &n, &s), ADV_ERR_INVALID_ARGUMENT);
    assert_int_equal(n, 0);
    assert_true(adv_test_log_contains("face 1 has 4 vertices"));
    /* fans take the quad; an index out of range is refused by both */
    adv_fans_stats fs;
    assert_int_equal(adv_fans_build(dst, 64, &m, NULL, &n, &fs), ADV_OK);
    assert_int_equal(fs.triangles, 3);
    m.indices[4] = 9;
    adv_test_log_clear();
    assert_int_equal(adv_fans_build(dst, 64, &m, NULL, &n, &fs), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("face 1 index 1 is 9, but there are 5 vertices"));
    adv_mesh_deinit(&m);

    tri_list l = { 0 };
    push_tri(&l, 0, 1, 7);
    to_mesh(&m, &l);
    m.vertex_count = 5;
    adv_test_log_clear();
    assert_int_equal(adv_strips_build(dst, 64, &m, NULL, &n, NULL), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("face 0 index 2 is 7"));
    m.vertex_count = 8;
    adv_mesh_deinit(&m);
    free_list(&l);
    adv_test_log_clear();
}

static void test_empty(void** st)
{
    (void)st;
    adv_mesh m = { 0 };
    size_t n = 5;
    adv_strips_stats s;
    assert_int_equal(adv_strips_bound(0, NULL), 0);
    assert_int_equal(adv_strips_build(NULL, 0, &m, NULL, &n, &s), ADV_OK);
    assert_int_equal(n, 0);
    assert_int_equal(s.triangles, 0);
    assert_true(s.indices_per_triangle == 0.0);
    adv_fans_stats fs;
    n = 5;
    assert_int_equal(adv_fans_build(NULL, 0, &m, NULL, &n, &fs), ADV_OK);
    assert_int_equal(n, 0);
    assert_int_equal(fs.fans, 0);
}

static void test_bounds(void** st)
{
    (void)st;
    assert_int_equal(adv_strips_bound(10, NULL), 40);
    assert_int_equal(adv_strips_bound(10, &(adv_strips_desc){ .join = ADV_STRIPS_JOIN_RESTART }),
                     40);
    assert_int_equal(adv_strips_bound(10, &(adv_strips_desc){ .join = ADV_STRIPS_JOIN_DEGENERATE }),
                     60);
    assert_int_equal(adv_fans_bound(10, NULL), 40);
}

static void test_allocator(void** st)
{
    (void)st;
    tri_list g = grid(9, 9, false);
    adv_mesh m;
    to_mesh(&m, &g);
    size_t cap = adv_strips_bound(m.face_count, NULL), n;
    uint32_t* dst = malloc(cap * sizeof *dst);
    assert_non_null(dst);
    adv_test_counting c = { 0 };
    adv_allocator a = adv_test_counting_allocator(&c);
    assert_int_equal(
        adv_strips_build(dst, cap, &m, &(adv_strips_desc){ .allocator = &a }, &n, NULL), ADV_OK);
    assert_true(c.allocs > 0);
    assert_int_equal(c.allocs, c.frees);
    c = (adv_test_counting){ 0 };
    assert_int_equal(adv_fans_build(dst, cap, &m, &(adv_fans_desc){ .allocator = &a }, &n, NULL),
                     ADV_OK);
    assert_true(c.allocs > 0);
    assert_int_equal(c.allocs, c.frees);
    free(dst);
    adv_mesh_deinit(&m);
    free_list(&g);
}

static void test_out_of_memory(void** st)
{
    (void)st;
    adv_test_log_capture();
    tri_list g = grid(40, 40, false);
    push_tri(&g, 0, 1, 1);            /* a degenerate: the triangles are copied */
    for (uint32_t i = 0; i < 80; i++) /* a vertex with 160 half-edges: keys on the heap */
        push_tri(&g, 2000, 2001 + i, 2002 + i);
    adv_mesh m;
    to_mesh(&m, &g);
    size_t cap = adv_strips_bound(m.face_count, NULL), n;
    uint32_t* dst = malloc(cap * sizeof *dst);
    assert_non_null(dst);
    int ok_at = -1;
    for (int budget = 0; budget < 10 && ok_at < 0; budget++) {
        adv_test_failing f = { .budget = budget };
        adv_allocator a = adv_test_failing_allocator(&f);
        adv_test_log_clear();
        n = 1;
        adv_result r =
            adv_strips_build(dst, cap, &m, &(adv_strips_desc){ .allocator = &a }, &n, NULL);
        assert_int_equal(f.live, 0);
        if (r == ADV_OK) {
            ok_at = budget;
        } else {
            assert_int_equal(r, ADV_ERR_OUT_OF_MEMORY);
            assert_int_equal(n, 0);
            assert_true(adv_test_log_contains("out of memory"));
        }
    }
    assert_true(ok_at >= 2); /* the block, the key buffer, the sequential pass's output */
    for (int budget = 0; budget < 10; budget++) {
        adv_test_failing f = { .budget = budget };
        adv_allocator a = adv_test_failing_allocator(&f);
        adv_result r = adv_fans_build(dst, cap, &m, &(adv_fans_desc){ .allocator = &a }, &n, NULL);
        assert_int_equal(f.live, 0);
        assert_true(r == ADV_OK || r == ADV_ERR_OUT_OF_MEMORY);
        if (r == ADV_OK)
            break;
    }
    free(dst);
    adv_mesh_deinit(&m);
    free_list(&g);
    adv_test_log_clear();
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_grids),
        cmocka_unit_test(test_spheres_and_tori),
        cmocka_unit_test(test_boundaries_and_holes),
        cmocka_unit_test(test_non_manifold_and_inconsistent),
        cmocka_unit_test(test_degenerate_triangles),
        cmocka_unit_test(test_isolated_triangles),
        cmocka_unit_test(test_random_soups),
        cmocka_unit_test(test_quality),
        cmocka_unit_test(test_holed_grids),
        cmocka_unit_test(test_fans_cone_and_polygon),
        cmocka_unit_test(test_fans_polygons),
        cmocka_unit_test(test_fans_meshes),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_empty),
        cmocka_unit_test(test_bounds),
        cmocka_unit_test(test_allocator),
        cmocka_unit_test(test_out_of_memory),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
