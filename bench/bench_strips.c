/* Triangle strips (course 3.4.1): adv_strips_build against meshoptimizer's meshopt_stripify,
 * alone and after meshopt_optimizeVertexCacheStrip (its best pipeline), all three with the
 * restart index 0xFFFFFFFF, on the same inputs in one run: the Stanford bunny (npm package
 * `bunny`, fetched by bench/fetch_bunny.sh; skipped when absent), a 256 x 256 quad grid split
 * into 131,072 triangles, 64 x 64 and 256 x 256 grids with a lattice of 2 x 2 holes every 32
 * quads split along either diagonal (strips need no parity fix along rows for one, along
 * columns for the other), an icosphere of 81,920 triangles (an icosahedron subdivided 6
 * times), and each of them with its triangles shuffled (fixed seed). Prints indices per
 * triangle, strip counts and the median time of 11 runs for each (the pipelines' runs
 * interleaved, so a busy machine slows all alike), and the ratios advgl / best meshoptimizer
 * pipeline (below 1: advgl is better). Every output is decoded and checked to draw exactly
 * the input triangles. Not a test: nothing is asserted about time.
 *
 * Usage: bench_strips [DATA_DIR]   (default: the build's bench-data directory) */
#include <advgl/strips.h>

#ifndef ADV_BENCH_NO_MESHOPT
#include <meshoptimizer.h>
#endif

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef ADV_BENCH_DATA_DIR
#define ADV_BENCH_DATA_DIR "build/bench-data"
#endif

enum { RUNS = 11, GRID = 256, HOLE = 2, HOLE_PERIOD = 32, ICO_LEVELS = 6 };

typedef struct tri_mesh {
    const char* name;
    size_t vertex_count, triangle_count;
    float* positions;
    uint32_t* indices;
} tri_mesh;

static void* xmalloc(size_t n)
{
    void* p = malloc(n ? n : 1);
    if (!p) {
        fprintf(stderr, "bench_strips: out of memory\n");
        exit(1);
    }
    return p;
}

static void* xrealloc(void* p, size_t n)
{
    p = realloc(p, n);
    if (!p) {
        fprintf(stderr, "bench_strips: out of memory\n");
        exit(1);
    }
    return p;
}

/* ---- inputs -------------------------------------------------------------------------- */

/* The numbers of the JS array literal after `key` up to its matching close bracket. */
static double* parse_js_array(const char* text, const char* key, size_t* count)
{
    const char* p = strstr(text, key);
    *count = 0;
    if (!p || !(p = strchr(p, '[')))
        return NULL;
    size_t cap = 1024;
    double* out = xmalloc(cap * sizeof *out);
    int depth = 0;
    for (; *p; p++) {
        if (*p == '[') {
            depth++;
        } else if (*p == ']') {
            if (--depth == 0)
                break;
        } else if ((*p >= '0' && *p <= '9') || *p == '-' || *p == '.') {
            char* end;
            double x = strtod(p, &end);
            if (*count == cap)
                out = xrealloc(out, (cap *= 2) * sizeof *out);
            out[(*count)++] = x;
            p = end - 1;
        }
    }
    return out;
}

static bool load_bunny(const char* dir, tri_mesh* m)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/bunny/index.js", dir);
    FILE* fp = fopen(path, "rb");
    if (!fp)
        return false;
    fseek(fp, 0, SEEK_END);
    long size = ftell(fp);
    fseek(fp, 0, SEEK_SET);
    char* text = xmalloc((size_t)size + 1);
    size_t got = fread(text, 1, (size_t)size, fp);
    fclose(fp);
    text[got] = 0;
    size_t np, nc;
    double* pos = parse_js_array(text, "positions", &np);
    double* cells = parse_js_array(text, "cells", &nc);
    free(text);
    bool ok = pos && cells && np % 3 == 0 && nc % 3 == 0 && nc > 0;
    if (ok) {
        *m = (tri_mesh){ "bunny", np / 3, nc / 3, xmalloc(np * sizeof(float)),
                         xmalloc(nc * sizeof(uint32_t)) };
        for (size_t i = 0; i < np; i++)
            m->positions[i] = (float)pos[i];
        for (size_t i = 0; i < nc && ok; i++) {
            ok = cells[i] >= 0 && cells[i] < (double)m->vertex_count;
            m->indices[i] = (uint32_t)cells[i];
        }
    }
    free(pos);
    free(cells);
    if (!ok)
        fprintf(stderr, "bench_strips: %s is not the bunny's JS arrays\n", path);
    return ok;
}

/* n x n quads in rows (the natural order), counter-clockwise seen from +z, each split
 * along the same diagonal: from its first corner a = (x, y) to d = (x + 1, y + 1) (slash),
 * or from b = (x + 1, y) to c = (x, y + 1) (backslash). With `hole` > 0, a lattice of
 * square holes: of every period x period block of quads the middle hole x hole are left
 * out. The name is written to name[0 .. 32). */
static tri_mesh make_grid(uint32_t n, bool slash, uint32_t hole, uint32_t period, char* name)
{
    uint32_t w = n + 1, lo = (period - hole) / 2;
    if (hole)
        snprintf(name, 32, "holed %u %s", (unsigned)n, slash ? "/" : "\\");
    else
        snprintf(name, 32, "grid %ux%u", (unsigned)n, (unsigned)n);
    tri_mesh m = { name, (size_t)w * w, 0, xmalloc((size_t)w * w * 3 * sizeof(float)),
                   xmalloc((size_t)n * n * 6 * sizeof(uint32_t)) };
    for (uint32_t y = 0; y < w; y++)
        for (uint32_t x = 0; x < w; x++) {
            float* p = m.positions + 3 * ((size_t)y * w + x);
            p[0] = (float)x, p[1] = (float)y, p[2] = 0.0f;
        }
    uint32_t* o = m.indices;
    for (uint32_t y = 0; y < n; y++)
        for (uint32_t x = 0; x < n; x++) {
            if (hole && x % period - lo < hole && y % period - lo < hole)
                continue; /* unsigned: below lo wraps round */
            uint32_t a = y * w + x, b = a + 1, c = a + w, d = c + 1;
            if (slash)
                *o++ = a, *o++ = b, *o++ = d, *o++ = a, *o++ = d, *o++ = c;
            else
                *o++ = a, *o++ = b, *o++ = c, *o++ = b, *o++ = d, *o++ = c;
        }
    m.triangle_count = (size_t)(o - m.indices) / 3;
    return m;
}

/* Midpoint vertex of edge (a, b), shared through an open-addressing table. */
typedef struct edge_map {
    uint64_t* keys;
    uint32_t* values;
    size_t mask;
} edge_map;

static uint32_t midpoint(edge_map* em, tri_mesh* m, uint32_t a, uint32_t b)
{
    uint64_t key = a < b ? (uint64_t)a << 32 | b : (uint64_t)b << 32 | a;
    size_t slot = (size_t)((key * 0x9E3779B97F4A7C15ull) >> 20) & em->mask;
    while (em->keys[slot] != ~0ull) {
        if (em->keys[slot] == key)
            return em->values[slot];
        slot = (slot + 1) & em->mask;
    }
    uint32_t v = (uint32_t)m->vertex_count++;
    float* p = m->positions + 3 * (size_t)v;
    const float* pa = m->positions + 3 * (size_t)a;
    const float* pb = m->positions + 3 * (size_t)b;
    double s[3] = { pa[0] + pb[0], pa[1] + pb[1], pa[2] + pb[2] };
    double len = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    for (int k = 0; k < 3; k++)
        p[k] = (float)(s[k] / len);
    em->keys[slot] = key;
    em->values[slot] = v;
    return v;
}

/* An icosahedron subdivided `levels` times, projected to the unit sphere. */
static tri_mesh make_icosphere(int levels)
{
    size_t tris = 20, verts = 12;
    for (int l = 0; l < levels; l++)
        verts += tris * 3 / 2, tris *= 4;
    tri_mesh m = { "icosphere", 12, 20, xmalloc(verts * 3 * sizeof(float)),
                   xmalloc(tris * 3 * sizeof(uint32_t)) };
    const double t = (1.0 + sqrt(5.0)) / 2.0;
    const double base[12][3] = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 },
                                 { 0, -1, t }, { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t },
                                 { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 }, { -t, 0, 1 } };
    const uint32_t faces[20][3] = { { 0, 11, 5 },  { 0, 5, 1 },  { 0, 1, 7 },  { 0, 7, 10 },
                                    { 0, 10, 11 }, { 1, 5, 9 },  { 5, 11, 4 }, { 11, 10, 2 },
                                    { 10, 7, 6 },  { 7, 1, 8 },  { 3, 9, 4 },  { 3, 4, 2 },
                                    { 3, 2, 6 },   { 3, 6, 8 },  { 3, 8, 9 },  { 4, 9, 5 },
                                    { 2, 4, 11 },  { 6, 2, 10 }, { 8, 6, 7 },  { 9, 8, 1 } };
    for (int i = 0; i < 12; i++) {
        double len =
            sqrt(base[i][0] * base[i][0] + base[i][1] * base[i][1] + base[i][2] * base[i][2]);
        for (int k = 0; k < 3; k++)
            m.positions[3 * i + k] = (float)(base[i][k] / len);
    }
    memcpy(m.indices, faces, sizeof faces);
    uint32_t* next = xmalloc(tris * 3 * sizeof(uint32_t));
    for (int l = 0; l < levels; l++) {
        size_t cap = 1;
        while (cap < m.triangle_count * 4)
            cap <<= 1;
        edge_map em = { xmalloc(cap * sizeof(uint64_t)), xmalloc(cap * sizeof(uint32_t)), cap - 1 };
        memset(em.keys, 0xFF, cap * sizeof(uint64_t));
        uint32_t* o = next;
        for (size_t f = 0; f < m.triangle_count; f++) {
            uint32_t a = m.indices[3 * f], b = m.indices[3 * f + 1], c = m.indices[3 * f + 2];
            uint32_t ab = midpoint(&em, &m, a, b), bc = midpoint(&em, &m, b, c);
            uint32_t ca = midpoint(&em, &m, c, a);
            const uint32_t sub[12] = { a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca };
            memcpy(o, sub, sizeof sub);
            o += 12;
        }
        m.triangle_count *= 4;
        memcpy(m.indices, next, m.triangle_count * 3 * sizeof(uint32_t));
        free(em.keys);
        free(em.values);
    }
    free(next);
    return m;
}

static uint32_t xorshift(uint32_t* s)
{
    *s ^= *s << 13;
    *s ^= *s >> 17;
    *s ^= *s << 5;
    return *s;
}

/* The same triangles in a Fisher-Yates order (fixed seed). */
static tri_mesh shuffled(const tri_mesh* src, char* name, size_t name_size)
{
    snprintf(name, name_size, "%s, shuffled", src->name);
    tri_mesh m = *src;
    m.name = name;
    m.indices = xmalloc(src->triangle_count * 3 * sizeof(uint32_t));
    memcpy(m.indices, src->indices, src->triangle_count * 3 * sizeof(uint32_t));
    uint32_t seed = 0x2545F491u;
    for (size_t i = m.triangle_count; i > 1; i--) {
        size_t j = xorshift(&seed) % i;
        for (int k = 0; k < 3; k++) {
            uint32_t t = m.indices[3 * (i - 1) + k];
            m.indices[3 * (i - 1) + k] = m.indices[3 * j + k];
            m.indices[3 * j + k] = t;
        }
    }
    return m;
}

/* ---- checking ------------------------------------------------------------------------- */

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

/* True when the restart-separated strips draw exactly the mesh's triangles, wound alike. */
static bool same_triangles(const tri_mesh* m, const uint32_t* s, size_t n)
{
    tri3* want = xmalloc(m->triangle_count * sizeof *want);
    tri3* got = xmalloc((n + 1) * sizeof *got);
    for (size_t f = 0; f < m->triangle_count; f++)
        want[f] = canonical(m->indices[3 * f], m->indices[3 * f + 1], m->indices[3 * f + 2]);
    uint32_t* tris = xmalloc((3 * n + 3) * sizeof *tris);
    size_t ng = adv_strips_decode(tris, n, s, n, NULL);
    for (size_t t = 0; t < ng; t++)
        got[t] = canonical(tris[3 * t], tris[3 * t + 1], tris[3 * t + 2]);
    free(tris);
    bool ok = ng == m->triangle_count;
    if (ok) {
        qsort(want, ng, sizeof *want, tri_cmp);
        qsort(got, ng, sizeof *got, tri_cmp);
        ok = memcmp(want, got, ng * sizeof *got) == 0;
    }
    free(want);
    free(got);
    return ok;
}

static size_t count_strips(const uint32_t* s, size_t n)
{
    size_t k = n ? 1 : 0;
    for (size_t i = 0; i < n; i++)
        k += s[i] == ADV_STRIPS_RESTART_INDEX;
    return k;
}

/* ---- the three pipelines -------------------------------------------------------------- */

typedef struct result {
    size_t indices, strips;
    double ms;
    bool ok;
} result;

typedef enum pipeline { ADVGL, MESHOPT, MESHOPT_VCACHE, PIPELINES } pipeline;
static const char* const pipeline_names[PIPELINES] = { "advgl", "meshopt", "meshopt+vcache" };

static size_t run_once(pipeline p, const tri_mesh* m, const adv_mesh* am, uint32_t* dst, size_t cap,
                       uint32_t* tmp)
{
    size_t n = 0;
    (void)tmp;
    switch (p) {
    case ADVGL: {
        if (adv_strips_build(dst, cap, am, NULL, &n, NULL) != ADV_OK)
            exit(1);
        break;
    }
#ifndef ADV_BENCH_NO_MESHOPT
    case MESHOPT:
        n = meshopt_stripify(dst, m->indices, m->triangle_count * 3, m->vertex_count,
                             ADV_STRIPS_RESTART_INDEX);
        break;
    case MESHOPT_VCACHE:
        meshopt_optimizeVertexCacheStrip(tmp, m->indices, m->triangle_count * 3, m->vertex_count);
        n = meshopt_stripify(dst, tmp, m->triangle_count * 3, m->vertex_count,
                             ADV_STRIPS_RESTART_INDEX);
        break;
#endif
    default: (void)m; break;
    }
    return n;
}

/* All pipelines on one input, their runs interleaved (so that a busy machine slows all of
 * them alike); the median time of each, then its output checked. */
static void measure(const tri_mesh* m, const adv_mesh* am, int np, result* r)
{
    size_t cap = adv_strips_bound(m->triangle_count, NULL);
    uint32_t* dst[PIPELINES];
    uint32_t* tmp = xmalloc(m->triangle_count * 3 * sizeof *tmp);
    double times[PIPELINES][RUNS];
    for (int p = 0; p < np; p++)
        dst[p] = xmalloc(cap * sizeof *dst[p]);
    for (int i = 0; i < RUNS; i++)
        for (int p = 0; p < np; p++) {
            double t0 = adv_time_seconds();
            r[p].indices = run_once((pipeline)p, m, am, dst[p], cap, tmp);
            times[p][i] = (adv_time_seconds() - t0) * 1e3;
        }
    for (int p = 0; p < np; p++) {
        r[p].ms = adv_median(times[p], RUNS);
        r[p].strips = count_strips(dst[p], r[p].indices);
        r[p].ok = same_triangles(m, dst[p], r[p].indices);
        free(dst[p]);
    }
    free(tmp);
}

static bool bench(const tri_mesh* m)
{
    uint32_t* offsets = xmalloc((m->triangle_count + 1) * sizeof *offsets);
    for (size_t f = 0; f <= m->triangle_count; f++)
        offsets[f] = (uint32_t)(3 * f);
    const adv_mesh am = { .vertex_count = m->vertex_count,
                          .positions = m->positions,
                          .face_count = m->triangle_count,
                          .face_offsets = offsets,
                          .indices = m->indices };
    result r[PIPELINES];
    int np = 1;
#ifndef ADV_BENCH_NO_MESHOPT
    np = PIPELINES;
#endif
    bool ok = true;
    measure(m, &am, np, r);
    printf("%-22s %7zu |", m->name, m->triangle_count);
    for (int p = 0; p < np; p++) {
        printf(" %6.3f %6zu %7.2f |", (double)r[p].indices / (double)m->triangle_count, r[p].strips,
               r[p].ms);
        if (!r[p].ok) {
            fprintf(stderr, "bench_strips: %s on %s does not draw the input triangles\n",
                    pipeline_names[p], m->name);
            ok = false;
        }
    }
    if (np == PIPELINES) {
        const result* best =
            r[MESHOPT_VCACHE].indices <= r[MESHOPT].indices ? &r[MESHOPT_VCACHE] : &r[MESHOPT];
        printf(" %6.3f %6.2f", (double)r[ADVGL].indices / (double)best->indices,
               r[ADVGL].ms / r[MESHOPT_VCACHE].ms);
    }
    printf("\n");
    fflush(stdout);
    free(offsets);
    return ok;
}

int main(int argc, char** argv)
{
    const char* dir = argc > 1 ? argv[1] : ADV_BENCH_DATA_DIR;
    printf("Triangle strips with restart index, median of %d runs; ipt = indices per triangle\n",
           RUNS);
    printf("%-22s %7s |", "input", "tris");
    for (int p = 0; p < PIPELINES; p++)
        printf(" %-22s |", pipeline_names[p]);
    printf(" ratio advgl / best meshopt\n");
    printf("%-22s %7s |", "", "");
    for (int p = 0; p < PIPELINES; p++)
        printf(" %6s %6s %7s |", "ipt", "strips", "ms");
    printf(" %6s %6s\n", "ipt", "ms");
#ifdef ADV_BENCH_NO_MESHOPT
    printf("(meshoptimizer was not found at configure time: advgl alone)\n");
#endif
    tri_mesh inputs[7];
    char names[7][32];
    int n = 0;
    if (load_bunny(dir, &inputs[n]))
        n++;
    else
        printf("(no bunny in %s/bunny: npm or the network was unavailable; skipped)\n", dir);
    inputs[n] = make_grid(GRID, true, 0, 0, names[n]);
    n++;
    for (int i = 0; i < 4; i++, n++) /* 64 and 256, each diagonal */
        inputs[n] = make_grid(i < 2 ? 64 : 256, i % 2 == 0, HOLE, HOLE_PERIOD, names[n]);
    inputs[n] = make_icosphere(ICO_LEVELS);
    inputs[n++].name = "icosphere 6";
    bool ok = true;
    for (int i = 0; i < n; i++) {
        char name[64];
        tri_mesh s = shuffled(&inputs[i], name, sizeof name);
        ok &= bench(&inputs[i]);
        ok &= bench(&s);
        free(s.indices);
    }
    printf("(ms ratio: advgl / meshopt+vcache, meshoptimizer's best pipeline)\n");
    for (int i = 0; i < n; i++) {
        free(inputs[i].positions);
        free(inputs[i].indices);
    }
    return ok ? 0 : 1;
}
