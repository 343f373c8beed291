/* advgl_geom: triangle strips and fans from a mesh (see advgl/strips.h; course 3.4.1). */
#include <advgl/strips.h>

#include "mesh_internal.h"

#include <stdlib.h>
#include <string.h>

#define NONE 0xFFFFFFFFu

/* Packed references. A neighbour is (triangle << 2 | edge), edge k of a triangle running
 * from v[k] to v[k + 1]. A path element is (triangle << 4 | entry << 2 | exit), 3 = none. */
static inline uint32_t nb_tri(uint32_t n) { return n >> 2; }
static inline uint32_t nb_edge(uint32_t n) { return n & 3u; }
static inline uint32_t el_tri(uint32_t e) { return e >> 4; }
static inline uint32_t el_in(uint32_t e) { return (e >> 2) & 3u; }
static inline uint32_t el_out(uint32_t e) { return e & 3u; }
static inline uint32_t el_pack(uint32_t t, uint32_t in, uint32_t out)
{
    return t << 4 | in << 2 | out;
}
static inline uint32_t mod3(uint32_t k) { return k >= 3 ? k - 3 : k; }
static inline bool degenerate(uint32_t a, uint32_t b, uint32_t c)
{
    return a == b || b == c || c == a;
}
static inline uint32_t lowest(const uint32_t* t)
{
    uint32_t lo = t[0] < t[1] ? t[0] : t[1];
    return lo < t[2] ? lo : t[2];
}

/* ---- scratch: one block per call, carved into arrays ---------------------------------- */

typedef struct layout {
    size_t size;
    bool ok;
} layout;

/* Reserve count elements of elem bytes (8-byte aligned); returns their offset. */
static size_t carve(layout* l, size_t count, size_t elem)
{
    size_t off = l->size, bytes;
    if (!l->ok || !adv_size_mul(&bytes, count, elem) || bytes > SIZE_MAX / 2 - off) {
        l->ok = false;
        return 0;
    }
    l->size = off + ((bytes + 7) & ~(size_t)7);
    return off;
}

static void* block_alloc(const adv_allocator* a, const layout* l, const char* what,
                         size_t triangles)
{
    void* p = l->ok ? adv_alloc(a, l->size ? l->size : 1) : NULL;
    if (!p)
        adv_logf(ADV_LOG_ERROR, "%s: out of memory for the scratch of %zu triangles (%zu bytes)",
                 what, triangles, l->size);
    return p;
}

/* ---- step 1: adjacency ----------------------------------------------------------------- */

/* The sort key of half-edge h in its lower vertex's bucket: the other vertex, then the
 * direction (0: from the lower vertex), then h (input order). */
static inline uint64_t half_key(const uint32_t* v, uint32_t h)
{
    uint32_t k = h % 3, a = v[h], b = v[k == 2 ? h - 2 : h + 1];
    return a < b ? (uint64_t)b << 32 | h : (uint64_t)a << 32 | 1u << 31 | h;
}

/* Scratch that build_adjacency needs, in bytes, for `count` triangles (the key buffer for
 * the largest bucket is allocated separately, once its size is known). */
static void adjacency_layout(layout* l, size_t count, size_t vertex_count, size_t* start_off,
                             size_t* ids_off)
{
    *start_off = carve(l, vertex_count + 1, sizeof(uint32_t));
    *ids_off = carve(l, 3 * count, sizeof(uint32_t));
}

/* nbr[3t + k] = the triangle across edge k of t, wound the other way along it (a strip
 * crossing the edge keeps both windings), or NONE. Half-edges are bucketed by their lower
 * vertex with a counting sort (linear, and local in memory for meshes whose indices are);
 * in a bucket the i-th (a, b) in input order pairs with the i-th (b, a), so a non-manifold
 * edge pairs as many as it can and an edge wound the same way twice pairs nothing. */
static adv_result build_adjacency(const uint32_t* v, size_t count, size_t vertex_count,
                                  uint32_t* nbr, uint32_t* start, uint32_t* ids,
                                  const adv_allocator* alloc, const char* what)
{
    size_t half = 3 * count;
    memset(start, 0, (vertex_count + 1) * sizeof *start);
    for (size_t h = 0; h < half; h += 3)
        for (int k = 0; k < 3; k++) {
            uint32_t a = v[h + k], b = v[h + (k == 2 ? 0 : k + 1)];
            start[(a < b ? a : b) + 1]++;
        }
    uint32_t biggest = 0;
    for (size_t i = 1; i <= vertex_count; i++) {
        biggest = start[i] > biggest ? start[i] : biggest;
        start[i] += start[i - 1];
    }
    for (uint32_t h = 0; h < half; h += 3)
        for (uint32_t k = 0; k < 3; k++) {
            uint32_t a = v[h + k], b = v[h + (k == 2 ? 0 : k + 1)];
            ids[start[a < b ? a : b]++] = h + k;
            nbr[h + k] = NONE;
        }
    uint64_t local[64];
    uint64_t* keys = local;
    if (biggest > 64 && !(keys = adv_alloc(alloc, biggest * sizeof *keys))) {
        adv_logf(ADV_LOG_ERROR, "%s: out of memory for a vertex with %u edges", what,
                 (unsigned)biggest);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    /* bucket w is now ids[start[w - 1] .. start[w]) */
    for (size_t w = 0; w < vertex_count; w++) {
        size_t b0 = w ? start[w - 1] : 0, n = start[w] - b0;
        if (n < 2)
            continue;
        for (size_t i = 0; i < n; i++)
            keys[i] = half_key(v, ids[b0 + i]);
        adv__sort_u64(keys, n);
        for (size_t i = 0, j; i < n; i = j) {
            size_t n0 = 0;
            for (j = i; j < n && keys[j] >> 32 == keys[i] >> 32; j++)
                n0 += !(keys[j] >> 31 & 1u);
            size_t pairs = n0 < j - i - n0 ? n0 : j - i - n0;
            for (size_t m = 0; m < pairs; m++) {
                uint32_t h0 = (uint32_t)(keys[i + m] & 0x7FFFFFFFu);
                uint32_t h1 = (uint32_t)(keys[i + n0 + m] & 0x7FFFFFFFu);
                nbr[h0] = (h1 / 3) << 2 | h1 % 3;
                nbr[h1] = (h0 / 3) << 2 | h0 % 3;
            }
        }
    }
    if (keys != local)
        adv_free(alloc, keys);
    return ADV_OK;
}

/* ---- input ------------------------------------------------------------------------------ */

/* Every face has at least 3 vertices (exactly 3 for strips), every index is in range. */
static adv_result check_faces(const adv_mesh* m, bool triangles_only, const char* what)
{
    if (m->face_count && (!m->face_offsets || !m->indices)) {
        adv_logf(ADV_LOG_ERROR, "%s: the mesh has %zu faces but no face arrays", what,
                 m->face_count);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    for (size_t f = 0; f < m->face_count; f++) {
        uint32_t b = m->face_offsets[f], e = m->face_offsets[f + 1];
        if (e < b || e - b < 3 || (triangles_only && e - b != 3)) {
            adv_logf(ADV_LOG_ERROR, "%s: face %zu has %ld vertices; %s", what, f, (long)e - (long)b,
                     triangles_only ? "strips need a triangle mesh (triangulate it first)"
                                    : "a face needs at least 3");
            return ADV_ERR_INVALID_ARGUMENT;
        }
        for (uint32_t k = b; k < e; k++)
            if (m->indices[k] >= m->vertex_count) {
                adv_logf(ADV_LOG_ERROR, "%s: face %zu index %u is %u, but there are %zu vertices",
                         what, f, (unsigned)(k - b), (unsigned)m->indices[k], m->vertex_count);
                return ADV_ERR_INVALID_ARGUMENT;
            }
    }
    return ADV_OK;
}

static adv_result check_limit(size_t triangles, const char* what)
{
    if (triangles <= ADV_STRIPS_MAX_TRIANGLES)
        return ADV_OK;
    adv_logf(ADV_LOG_ERROR, "%s: %zu triangles exceed the limit of %zu", what, triangles,
             ADV_STRIPS_MAX_TRIANGLES);
    return ADV_ERR_LIMIT;
}

/* ---- steps 2 to 5: strips ---------------------------------------------------------------- */

enum { USED = 1, WALKED = 2 }; /* strip_state.state bits */

/* How a pass walks and which of the walks through a start it keeps (step 3). */
typedef enum walk_rule {
    RULE_SWAPS,   /* swaps allowed; the walk that saves most */
    RULE_LONGEST, /* sequential; the walk that saves most */
    RULE_PARALLEL /* sequential; no parity fix, then beside what is sealed (rank_walk) */
} walk_rule;

typedef struct strip_state {
    const uint32_t* v;
    const uint32_t* nbr;
    uint8_t* deg;    /* unused neighbours of each triangle */
    uint8_t* state;  /* USED, WALKED (in the walk being built) */
    uint32_t* bnext; /* unused triangles in buckets by deg: doubly linked, newest first */
    uint32_t* bprev;
    uint32_t head[4];
    uint32_t* cur;  /* the walk being built, in strip order */
    uint32_t* best; /* the best walk so far for this start */
    size_t count;
    walk_rule rule;
    bool swaps; /* rule == RULE_SWAPS */
    bool degenerate_join;
    uint32_t ends[2]; /* the previous strip's end triangles, or NONE */
} strip_state;

static void bucket_remove(strip_state* s, uint32_t t)
{
    uint32_t n = s->bnext[t], p = s->bprev[t];
    if (p != NONE)
        s->bnext[p] = n;
    else
        s->head[s->deg[t]] = n;
    if (n != NONE)
        s->bprev[n] = p;
}

static void bucket_push(strip_state* s, uint32_t t)
{
    uint32_t h = s->head[s->deg[t]];
    s->bnext[t] = h;
    s->bprev[t] = NONE;
    if (h != NONE)
        s->bprev[h] = t;
    s->head[s->deg[t]] = t;
}

static inline bool available(const strip_state* s, uint32_t n)
{
    return n != NONE && !s->state[nb_tri(n)];
}

/* Free neighbours of the triangle that neighbour reference n names. */
static inline uint32_t free_degree(const strip_state* s, uint32_t n)
{
    const uint32_t* tn = s->nbr + 3 * (size_t)nb_tri(n);
    return (uint32_t)available(s, tn[0]) + available(s, tn[1]) + available(s, tn[2]);
}

/* The edge by which to leave triangle t (or enter it, walking backward) when the strip
 * crosses its edge `edge` after a turn `turn` (1 or 2): a sequential strip turns the other
 * way; with swaps it may turn the same way again (one repeated index), which it does when
 * the other way is blocked, or leads to a triangle with more free neighbours (tomesh: stay
 * close to what is already used, so no triangle is left alone). 3: the walk ends. */
static uint32_t choose(const strip_state* s, uint32_t t, uint32_t edge, uint32_t turn, int sign)
{
    uint32_t alt = sign > 0 ? mod3(edge + 3 - turn) : mod3(edge + turn);
    uint32_t same = sign > 0 ? mod3(edge + turn) : mod3(edge + 3 - turn);
    uint32_t na = s->nbr[3 * t + alt], ns = s->nbr[3 * t + same];
    bool a_ok = available(s, na), s_ok = s->swaps && available(s, ns);
    if (a_ok && s_ok)
        return free_degree(s, ns) < free_degree(s, na) ? same : alt;
    return a_ok ? alt : s_ok ? same : 3;
}

/* Step 3: the walk through t0 entering by edge in0 and leaving by out0, both ways as far as
 * free triangles go, into s->cur in strip order. Returns its length; leaves its triangles
 * marked WALKED. */
static size_t walk(strip_state* s, uint32_t t0, uint32_t in0, uint32_t out0)
{
    uint32_t* cur = s->cur;
    size_t end = s->count, nb = 0; /* the backward half goes to the end of cur, then moves */
    s->state[t0] |= WALKED;
    uint32_t turn0 = mod3(out0 + 3 - in0);
    bool has_in = available(s, s->nbr[3 * t0 + in0]);
    for (uint32_t t = t0, in = in0, turn = turn0; has_in;) {
        uint32_t n = s->nbr[3 * t + in], pt = nb_tri(n), pe = nb_edge(n);
        s->state[pt] |= WALKED;
        uint32_t pin = choose(s, pt, pe, turn, -1);
        cur[end - ++nb] = el_pack(pt, pin, pe);
        if (pin == 3)
            break;
        turn = mod3(pe + 3 - pin);
        t = pt;
        in = pin;
    }
    memmove(cur, cur + end - nb, nb * sizeof *cur);
    size_t len = nb;
    /* after the backward walk: around a ring it may have come back to t0's other side */
    bool has_out = available(s, s->nbr[3 * t0 + out0]);
    cur[len++] = el_pack(t0, has_in ? in0 : 3, has_out ? out0 : 3);
    for (uint32_t t = t0, out = out0, turn = turn0; has_out;) {
        uint32_t n = s->nbr[3 * t + out], nt = nb_tri(n), ne = nb_edge(n);
        s->state[nt] |= WALKED;
        uint32_t nout = choose(s, nt, ne, turn, +1);
        cur[len++] = el_pack(nt, ne, nout);
        if (nout == 3)
            break;
        turn = mod3(nout + 3 - ne);
        t = nt;
        out = nout;
    }
    return len;
}

static void unmark(strip_state* s, const uint32_t* path, size_t len)
{
    for (size_t i = 0; i < len; i++)
        s->state[el_tri(path[i])] &= (uint8_t)~WALKED;
}

/* The sides of a walk that are already sealed: edges of its triangles (strip edges aside)
 * that face a used triangle or the boundary. A walk that runs beside the previous strip
 * seals about one side per two triangles; one that runs away from it, almost none. Call
 * before unmark() (WALKED tells the walk's own triangles apart). */
static size_t sealed_sides(const strip_state* s, const uint32_t* path, size_t len)
{
    size_t sealed = 0;
    for (size_t i = 0; i < len; i++) {
        const uint32_t* tn = s->nbr + 3 * (size_t)el_tri(path[i]);
        for (int k = 0; k < 3; k++)
            sealed += tn[k] == NONE || s->state[nb_tri(tn[k])] == USED;
    }
    return sealed;
}

/* Step 4: the indices of path[0 .. len) read forward or reversed, its first triangle on an
 * even or odd position of the strip, written to dst (or only counted when dst is NULL).
 * The first triangle is ordered so that its last two indices are the edge into the second;
 * after that each triangle adds its third vertex, or, when its way out is not the edge of
 * the last two indices, the second-last index again first (a swap). Adds swaps to *swaps. */
static size_t encode(const strip_state* s, const uint32_t* path, size_t len, bool reversed,
                     bool odd, uint32_t* dst, size_t* swaps)
{
    size_t n = 0;
#define EMIT(x) (dst ? (void)(dst[n++] = (x)) : (void)n++)
    uint32_t e = path[reversed ? len - 1 : 0];
    const uint32_t* tv = s->v + 3 * (size_t)el_tri(e);
    if (len == 1) { /* odd: drawn as (s1, s0, s2) */
        EMIT(tv[odd ? 1 : 0]);
        EMIT(tv[odd ? 0 : 1]);
        EMIT(tv[2]);
        return n;
    }
    uint32_t x = reversed ? el_in(e) : el_out(e);
    uint32_t p = tv[odd ? mod3(x + 1) : x], q = tv[odd ? x : mod3(x + 1)];
    EMIT(tv[mod3(x + 2)]);
    EMIT(p);
    EMIT(q);
    for (size_t i = 1; i < len; i++) {
        e = path[reversed ? len - 1 - i : i];
        tv = s->v + 3 * (size_t)el_tri(e);
        uint32_t en = reversed ? el_out(e) : el_in(e), ex = reversed ? el_in(e) : el_out(e);
        uint32_t nv = tv[mod3(en + 2)];
        if (i + 1 == len || tv[ex] == q || tv[mod3(ex + 1)] == q) {
            EMIT(nv);
            p = q;
        } else { /* leave by (p, nv): repeat p, one degenerate triangle */
            EMIT(p);
            EMIT(nv);
            ++*swaps;
        }
        q = nv;
    }
#undef EMIT
    return n;
}

typedef struct strip_plan {
    size_t cost; /* indices, join included */
    bool reversed, odd;
} strip_plan;

/* Indices a join costs before a strip whose first triangle is on an odd (or even) position,
 * after `written` indices: a restart; or the last index and the strip's first repeated,
 * plus one more repeat if the strip would start on the wrong parity. */
static size_t join_cost(const strip_state* s, size_t written, bool odd)
{
    if (!s->degenerate_join)
        return written ? 1 : 0;
    size_t at = written ? written + 2 : 0;
    return (written ? 2 : 0) + ((at & 1) != (size_t)odd);
}

/* Whether encode() repeats an index at the second triangle of a path sent that way (the
 * parity of its start). */
static bool parity_swap(const strip_state* s, const uint32_t* path, size_t len, bool reversed,
                        bool odd)
{
    if (len < 3)
        return false; /* the last triangle never needs one */
    uint32_t e = path[reversed ? len - 1 : 0];
    const uint32_t* tv = s->v + 3 * (size_t)el_tri(e);
    uint32_t x = reversed ? el_in(e) : el_out(e);
    uint32_t q = tv[odd ? x : mod3(x + 1)];
    e = path[reversed ? len - 2 : 1];
    tv = s->v + 3 * (size_t)el_tri(e);
    uint32_t ex = reversed ? el_in(e) : el_out(e);
    return tv[ex] != q && tv[mod3(ex + 1)] != q;
}

/* The cheapest way to send a path after `written` indices of output. A swap after the
 * second triangle comes where the walk turns the same way twice running, at the same
 * places whichever end it is read from; only the second triangle's (the parity of the
 * start) depends on the end and the position. So a path is counted once, forward (not at
 * all when sequential: no two turns alike), and each way of sending it costs that, its
 * parity and its join (the ADV_ASSERT after the written encode checks the one kept). */
static strip_plan plan_strip(const strip_state* s, const uint32_t* path, size_t len, size_t written)
{
    size_t inner = len + 2; /* the indices without a parity swap */
    if (s->swaps && len > 2) {
        size_t sw = 0;
        inner =
            encode(s, path, len, false, false, NULL, &sw) - parity_swap(s, path, len, false, false);
    }
    strip_plan best = { SIZE_MAX, false, false };
    for (int r = 0; r < (len > 1 ? 2 : 1); r++)
        for (int odd = 0; odd < 2; odd++) {
            if (odd && !s->degenerate_join)
                break; /* with restarts an odd start is a swap at the second triangle */
            size_t c = inner + parity_swap(s, path, len, r, odd) + join_cost(s, written, odd);
            if (c < best.cost)
                best = (strip_plan){ c, r, odd };
        }
    return best;
}

/* Step 3's choice between the walks through a start, compared field by field (larger is
 * better). RULE_SWAPS and RULE_LONGEST keep the walk that saves most indices against
 * sending its triangles alone (4 each).
 *
 * RULE_PARALLEL is for grids with holes: first no parity fix, then the most sealed sides,
 * then the saving. The longest walk is the wrong rule there. A grid has one direction in
 * which strips of whole quads start on the wrong parity (columns when every quad is split
 * from (x, y) to (x + 1, y + 1), rows with the other diagonal): one repeated index per
 * strip, which against a walk a few triangles longer weighs nothing. Holes make the
 * lengths vary, and the strips of RULE_LONGEST turned from the good direction to the other
 * and back around every hole: each strip of the wrong direction paid the parity index, and
 * where directions met the rows (or columns) of the next region were cut into pieces, one
 * restart and two indices each. On bench_strips' 256 x 256 grid with 2 x 2 holes every 32
 * quads that gave 534 strips, 314 rows and 220 columns with 220 parity fixes, 1.0139
 * indices per triangle, where rows side by side split only at the holes need 384 strips
 * and no fix: 1.0088. With the other diagonal (the same, rows and columns exchanged)
 * meshopt_stripify of the natural row order gave 1.012, less than the old 1.0139 (its
 * vertex cache order first: 1.020; on the first diagonal 1.017 and 2.42). Over 64 x 64
 * grids with a lattice of h x h holes
 * every p quads (h 1 to 16, p 4 to 32, both diagonals, natural and shuffled order) the two
 * old passes gave up to 3.1% more than those rows and up to 1.2% more than meshoptimizer;
 * with RULE_PARALLEL the result is never above the rows. Where the holes leave only bars
 * (a window frame), bars across the good direction want strips along them whatever their
 * parity, and RULE_LONGEST does better (by up to 5% there): adv_strips_build keeps both. */
typedef struct walk_rank {
    long first, second, third;
} walk_rank;

static bool rank_better(walk_rank a, walk_rank b)
{
    if (a.first != b.first)
        return a.first > b.first;
    if (a.second != b.second)
        return a.second > b.second;
    return a.third > b.third;
}

/* The rank of a walk, its sealed sides left for the caller to fill in (they need the
 * walk's WALKED marks, and only matter against a walk with the same parity). */
static walk_rank rank_walk(const strip_state* s, size_t len, strip_plan plan, size_t written)
{
    long saving = 4 * (long)len - (long)plan.cost;
    if (s->rule != RULE_PARALLEL)
        return (walk_rank){ saving, 0, 0 };
    /* what the strip costs beyond its triangles, two indices and the join: a parity fix */
    size_t join = written ? (s->degenerate_join ? 2 : 1) : 0;
    long extra = (long)plan.cost - (long)(len + 2 + join);
    return (walk_rank){ -extra, 0, saving };
}

/* Step 2: the next strip's start: an unused triangle with the fewest unused neighbours,
 * preferring a neighbour of either end of the previous strip. */
static uint32_t pick_start(const strip_state* s)
{
    uint32_t best = NONE, bd = 4;
    for (uint32_t d = 0; d < 4 && best == NONE; d++)
        if (s->head[d] != NONE)
            best = s->head[d], bd = d;
    for (int e = 0; e < 2; e++) {
        uint32_t t = s->ends[e];
        for (uint32_t k = 0; t != NONE && k < 3; k++) {
            uint32_t n = s->nbr[3 * t + k];
            if (n != NONE && !s->state[nb_tri(n)] && s->deg[nb_tri(n)] <= bd)
                best = nb_tri(n), bd = s->deg[best];
        }
    }
    return best;
}

static void commit(strip_state* s, const uint32_t* path, size_t len)
{
    for (size_t i = 0; i < len; i++) {
        uint32_t t = el_tri(path[i]);
        bucket_remove(s, t);
        s->state[t] = USED;
    }
    for (size_t i = 0; i < len; i++) {
        const uint32_t* tn = s->nbr + 3 * (size_t)el_tri(path[i]);
        for (uint32_t k = 0; k < 3; k++) {
            if (!available(s, tn[k]))
                continue;
            uint32_t n = nb_tri(tn[k]);
            bucket_remove(s, n);
            s->deg[n]--;
            bucket_push(s, n);
        }
    }
    s->ends[0] = el_tri(path[0]);
    s->ends[1] = el_tri(path[len - 1]);
}

/* The first index encode() writes for a path. */
static uint32_t first_index(const strip_state* s, const uint32_t* path, size_t len, strip_plan plan)
{
    uint32_t e = path[plan.reversed ? len - 1 : 0];
    const uint32_t* tv = s->v + 3 * (size_t)el_tri(e);
    if (len == 1)
        return tv[plan.odd ? 1 : 0];
    return tv[mod3((plan.reversed ? el_in(e) : el_out(e)) + 2)];
}

/* Everything but the adjacency back to the start. */
static void strips_reset(strip_state* s, walk_rule rule)
{
    s->rule = rule;
    s->swaps = rule == RULE_SWAPS;
    s->head[0] = s->head[1] = s->head[2] = s->head[3] = NONE;
    s->ends[0] = s->ends[1] = NONE;
    memset(s->state, 0, s->count);
    for (size_t t = s->count; t-- > 0;) {
        const uint32_t* tn = s->nbr + 3 * t;
        s->deg[t] = (uint8_t)((tn[0] != NONE) + (tn[1] != NONE) + (tn[2] != NONE));
        bucket_push(s, (uint32_t)t);
    }
}

/* Steps 2 to 5 once, over all triangles, into dst[0 .. cap): the index count, or SIZE_MAX
 * as soon as the strips would not fit. Counts strips, singletons and swaps into st. */
static size_t strips_pass(strip_state* s, walk_rule rule, uint32_t* dst, size_t cap,
                          adv_strips_stats* st)
{
    strips_reset(s, rule);
    st->strips = st->singletons = st->swaps = 0;
    size_t written = 0;
    for (size_t left = s->count; left > 0;) {
        /* every triangle left needs an index, and one more strip two more: give up as soon
         * as that cannot fit */
        if (left + 2 + (written ? 1 : 0) > cap - written)
            return SIZE_MAX;
        uint32_t t0 = pick_start(s);
        size_t len = 0;
        strip_plan plan = { 0, false, false };
        walk_rank rank = { 0, 0, 0 };
        /* step 3: the three ways through t0 (edge pairs 0-1, 1-2, 2-0); keep the best */
        for (uint32_t k = 0; k < 3; k++) {
            uint32_t in0 = k, out0 = mod3(k + 1);
            if (len && !available(s, s->nbr[3 * t0 + in0]) && !available(s, s->nbr[3 * t0 + out0]))
                continue;
            size_t n = walk(s, t0, in0, out0);
            strip_plan p = plan_strip(s, s->cur, n, written);
            walk_rank rk = rank_walk(s, n, p, written);
            if (rule == RULE_PARALLEL && (!len || rk.first >= rank.first))
                rk.second = (long)sealed_sides(s, s->cur, n); /* only where it can decide */
            unmark(s, s->cur, n);
            if (!len || rank_better(rk, rank)) {
                uint32_t* tmp = s->best;
                s->best = s->cur;
                s->cur = tmp;
                len = n, plan = p, rank = rk;
            }
        }
        if (plan.cost > cap - written)
            return SIZE_MAX;
        /* step 5: the join, then the strip */
        const uint32_t* path = s->best;
        uint32_t* out = dst + written;
        uint32_t first = first_index(s, path, len, plan);
        size_t n = 0, sw = 0;
        if (!s->degenerate_join) {
            if (written)
                out[n++] = ADV_STRIPS_RESTART_INDEX;
        } else {
            if (written) {
                out[n] = out[-1];
                n++;
                out[n++] = first;
            }
            if (((written + n) & 1) != (size_t)plan.odd)
                out[n++] = first;
        }
        n += encode(s, path, len, plan.reversed, plan.odd, out + n, &sw);
        ADV_ASSERT(n == plan.cost);
        written += n;
        st->strips++;
        st->singletons += len == 1;
        st->swaps += sw;
        commit(s, path, len);
        left -= len;
    }
    return written;
}

size_t adv_strips_bound(size_t triangle_count, const adv_strips_desc* desc)
{
    bool degen = desc && desc->join == ADV_STRIPS_JOIN_DEGENERATE;
    return triangle_count * (degen ? 6 : 4);
}

static void set_ratio(double* ipt, size_t indices, size_t triangles)
{
    *ipt = triangles ? (double)indices / (double)triangles : 0.0;
}

adv_result adv_strips_build(uint32_t* dst, size_t dst_capacity, const adv_mesh* mesh,
                            const adv_strips_desc* desc, size_t* index_count,
                            adv_strips_stats* stats)
{
    static const char what[] = "adv_strips_build";
    ADV_ASSERT(mesh && index_count);
    const adv_strips_desc d = desc ? *desc : (adv_strips_desc){ 0 };
    ADV_ASSERT(d.join >= ADV_STRIPS_JOIN_DEFAULT && d.join <= ADV_STRIPS_JOIN_DEGENERATE);
    ADV_ASSERT(d.swaps >= ADV_STRIPS_SWAPS_DEFAULT && d.swaps <= ADV_STRIPS_SWAPS_NONE);
    ADV_ASSERT(dst || mesh->face_count == 0);
    ADV_ASSERT(dst_capacity >= adv_strips_bound(mesh->face_count, &d));
    adv_strips_stats st = { 0 };
    *index_count = 0;
    if (stats)
        *stats = st;
    adv_result r = check_faces(mesh, true, what);
    if (r == ADV_OK)
        r = check_limit(mesh->face_count, what);
    if (r != ADV_OK)
        return r;
    size_t faces = mesh->face_count, count = 0;
    for (size_t f = 0; f < faces; f++) {
        const uint32_t* fv = adv_mesh_face(mesh, f);
        count += !degenerate(fv[0], fv[1], fv[2]);
    }
    st.dropped = faces - count;
    if (count == 0) {
        if (stats)
            *stats = st;
        return ADV_OK;
    }
    /* Scratch: triangles, neighbours, degrees and states, and one region used first by the
     * adjacency and then by the buckets and walks. */
    size_t vc = mesh->vertex_count;
    layout l = { 0, true };
    size_t o_v = carve(&l, 3 * count, sizeof(uint32_t));
    size_t o_nbr = carve(&l, 3 * count, sizeof(uint32_t));
    size_t o_deg = carve(&l, count, 1), o_state = carve(&l, count, 1);
    layout shared = l, adj = l;
    size_t o_start, o_ids;
    adjacency_layout(&adj, count, vc, &o_start, &o_ids);
    size_t o_bnext = carve(&shared, count, sizeof(uint32_t));
    size_t o_bprev = carve(&shared, count, sizeof(uint32_t));
    size_t o_cur = carve(&shared, count, sizeof(uint32_t));
    size_t o_best = carve(&shared, count, sizeof(uint32_t));
    l.ok = adj.ok && shared.ok;
    l.size = adj.size > shared.size ? adj.size : shared.size;
    unsigned char* block = block_alloc(d.allocator, &l, what, count);
    if (!block)
        return ADV_ERR_OUT_OF_MEMORY;
    uint32_t* v = (uint32_t*)(void*)(block + o_v);
    uint32_t* nbr = (uint32_t*)(void*)(block + o_nbr);
    uint32_t* start = (uint32_t*)(void*)(block + o_start);
    /* step 1: the triangles, in the order of their lowest vertex (a counting sort): the
     * result hardly depends on the input order, and the walks stay local in memory */
    memset(start, 0, (vc + 1) * sizeof *start);
    for (size_t f = 0; f < faces; f++) {
        const uint32_t* fv = adv_mesh_face(mesh, f);
        if (!degenerate(fv[0], fv[1], fv[2]))
            start[lowest(fv) + 1]++;
    }
    for (size_t i = 1; i <= vc; i++)
        start[i] += start[i - 1];
    for (size_t f = 0; f < faces; f++) {
        const uint32_t* fv = adv_mesh_face(mesh, f);
        if (!degenerate(fv[0], fv[1], fv[2]))
            memcpy(v + 3 * (size_t)start[lowest(fv)]++, fv, 3 * sizeof *v);
    }
    r = build_adjacency(v, count, vc, nbr, start, (uint32_t*)(void*)(block + o_ids), d.allocator,
                        what);
    if (r == ADV_OK) {
        strip_state s = {
            .v = v,
            .nbr = nbr,
            .deg = block + o_deg,
            .state = block + o_state,
            .bnext = (uint32_t*)(void*)(block + o_bnext),
            .bprev = (uint32_t*)(void*)(block + o_bprev),
            .head = { NONE, NONE, NONE, NONE },
            .cur = (uint32_t*)(void*)(block + o_cur),
            .best = (uint32_t*)(void*)(block + o_best),
            .count = count,
            .degenerate_join = d.join == ADV_STRIPS_JOIN_DEGENERATE,
            .ends = { NONE, NONE },
        };
        /* steps 2 to 5 once per rule, keeping the shortest result: with swaps for meshes
         * in general, and twice without them, where the mesh is a regular grid, for the
         * rows side by side of figure 10 (RULE_PARALLEL; see rank_walk) and for grids cut
         * into bars (RULE_LONGEST). A later pass gives up as soon as it cannot be shorter. */
        static const walk_rule with_swaps[] = { RULE_SWAPS, RULE_LONGEST, RULE_PARALLEL };
        static const walk_rule sequential[] = { RULE_LONGEST, RULE_PARALLEL };
        bool swaps = d.swaps != ADV_STRIPS_SWAPS_NONE;
        const walk_rule* rules = swaps ? with_swaps : sequential;
        size_t rule_count = swaps ? 3 : 2;
        st.triangles = count;
        st.indices = strips_pass(&s, rules[0], dst, dst_capacity, &st);
        uint32_t* alt = NULL;
        if (st.indices > 1 && !(alt = adv_alloc(d.allocator, (st.indices - 1) * sizeof *alt))) {
            adv_logf(ADV_LOG_ERROR, "%s: out of memory for %zu indices of scratch", what,
                     st.indices - 1);
            r = ADV_ERR_OUT_OF_MEMORY;
        }
        for (size_t i = 1; alt && i < rule_count; i++) {
            adv_strips_stats other = st;
            size_t n = strips_pass(&s, rules[i], alt, st.indices - 1, &other);
            if (n != SIZE_MAX) {
                memcpy(dst, alt, n * sizeof *dst);
                other.indices = n;
                st = other;
            }
        }
        adv_free(d.allocator, alt);
    }
    if (r == ADV_OK) {
        set_ratio(&st.indices_per_triangle, st.indices, st.triangles);
        *index_count = st.indices;
        if (stats)
            *stats = st;
    }
    adv_free(d.allocator, block);
    return r;
}

/* ---- fans --------------------------------------------------------------------------------- */

typedef struct fan_state {
    const uint32_t* v; /* pool triangles */
    const uint32_t* nbr;
    uint8_t* used;             /* per pool triangle */
    const uint32_t* inc_start; /* triangles at vertex w: inc[inc_start[w] .. inc_start[w + 1]) */
    const uint32_t* inc;       /* triangle << 2 | the vertex's corner */
    uint32_t* valence;         /* unused pool triangles at each vertex */
    uint32_t* vnext;           /* vertices in buckets by valence, doubly linked */
    uint32_t* vprev;
    uint32_t* vhead; /* max_valence + 1 */
    uint8_t* done;   /* a vertex already used as a centre */
    uint32_t* dst;
    size_t written;
    adv_fans_stats* st;
} fan_state;

static void vbucket_remove(fan_state* f, uint32_t w)
{
    uint32_t n = f->vnext[w], p = f->vprev[w];
    if (p != NONE)
        f->vnext[p] = n;
    else
        f->vhead[f->valence[w]] = n;
    if (n != NONE)
        f->vprev[n] = p;
}

static void vbucket_push(fan_state* f, uint32_t w)
{
    uint32_t h = f->vhead[f->valence[w]];
    f->vnext[w] = h;
    f->vprev[w] = NONE;
    if (h != NONE)
        f->vprev[h] = w;
    f->vhead[f->valence[w]] = w;
}

static void fan_begin(fan_state* f)
{
    if (f->written)
        f->dst[f->written++] = ADV_STRIPS_RESTART_INDEX;
    f->st->fans++;
}

static void fan_use(fan_state* f, uint32_t t)
{
    f->used[t] = 1;
    for (int k = 0; k < 3; k++) {
        uint32_t w = f->v[3 * t + k];
        if (!f->done[w])
            vbucket_remove(f, w);
        f->valence[w]--;
        if (!f->done[w])
            vbucket_push(f, w);
    }
}

/* The pool triangle after t (corner k at the centre) around the centre, counter-clockwise:
 * the one across t's edge from v[k + 2] to the centre, or NONE when it is used or absent;
 * *corner receives the centre's corner in it. */
static uint32_t fan_next(const fan_state* f, uint32_t t, uint32_t k, uint32_t* corner)
{
    uint32_t n = f->nbr[3 * t + mod3(k + 2)];
    if (n == NONE || f->used[nb_tri(n)])
        return NONE;
    *corner = nb_edge(n); /* that edge runs from the centre in the neighbour */
    return nb_tri(n);
}

/* Send the fan around v[3 * t + k] that starts at t and runs while triangles are free (a
 * ring stops when it comes back to t). */
static void fan_emit(fan_state* f, uint32_t t, uint32_t k)
{
    const uint32_t* tv = f->v + 3 * (size_t)t;
    fan_begin(f);
    f->dst[f->written++] = tv[k];
    f->dst[f->written++] = tv[mod3(k + 1)];
    f->dst[f->written++] = tv[mod3(k + 2)];
    fan_use(f, t);
    uint32_t len = 1, c;
    for (uint32_t n = fan_next(f, t, k, &c); n != NONE; n = fan_next(f, n, c, &c)) {
        f->dst[f->written++] = f->v[3 * n + mod3(c + 2)];
        fan_use(f, n);
        len++;
    }
    f->st->singletons += len == 1;
}

/* Step 2 at centre w: every run of two or more free triangles around it becomes a fan. */
static void fan_centre(fan_state* f, uint32_t w)
{
    for (int pass = 0; pass < 2; pass++)
        for (uint32_t i = f->inc_start[w]; i < f->inc_start[w + 1]; i++) {
            uint32_t t = nb_tri(f->inc[i]), k = nb_edge(f->inc[i]), c;
            if (f->used[t])
                continue;
            uint32_t prev = f->nbr[3 * t + k];
            bool starts = prev == NONE || f->used[nb_tri(prev)];
            if (pass == 0 && starts && fan_next(f, t, k, &c) != NONE)
                fan_emit(f, t, k); /* a run: first pass */
            else if (pass == 1 && !starts)
                fan_emit(f, t, k); /* what is left and has a free predecessor is a ring */
        }
}

size_t adv_fans_bound(size_t triangle_count, const adv_fans_desc* desc)
{
    (void)desc;
    return triangle_count * 4;
}

adv_result adv_fans_build(uint32_t* dst, size_t dst_capacity, const adv_mesh* mesh,
                          const adv_fans_desc* desc, size_t* index_count, adv_fans_stats* stats)
{
    static const char what[] = "adv_fans_build";
    ADV_ASSERT(mesh && index_count);
    const adv_fans_desc d = desc ? *desc : (adv_fans_desc){ 0 };
    adv_fans_stats st = { 0 };
    *index_count = 0;
    if (stats)
        *stats = st;
    adv_result r = check_faces(mesh, false, what);
    if (r != ADV_OK)
        return r;
    size_t total = adv_mesh_triangle_count(mesh), pool = 0, vc = mesh->vertex_count;
    ADV_ASSERT(dst || total == 0);
    ADV_ASSERT(dst_capacity >= adv_fans_bound(total, &d));
    if ((r = check_limit(total, what)) != ADV_OK)
        return r;
    fan_state f = { .dst = dst, .st = &st };
    /* step 1: polygons are fans of their own vertices, split at degenerate triangles */
    for (size_t face = 0; face < mesh->face_count; face++) {
        const uint32_t* fv = adv_mesh_face(mesh, face);
        uint32_t n = adv_mesh_face_size(mesh, face);
        if (n == 3) {
            pool += !degenerate(fv[0], fv[1], fv[2]);
            st.dropped += degenerate(fv[0], fv[1], fv[2]);
            continue;
        }
        for (uint32_t i = 1; i + 1 < n;) {
            if (degenerate(fv[0], fv[i], fv[i + 1])) {
                st.dropped++, i++;
                continue;
            }
            uint32_t j = i + 1; /* the run is (fv[0], fv[i] .. fv[j]) */
            while (j + 1 < n && !degenerate(fv[0], fv[j], fv[j + 1]))
                j++;
            fan_begin(&f);
            dst[f.written++] = fv[0];
            for (uint32_t m = i; m <= j; m++)
                dst[f.written++] = fv[m];
            st.singletons += j == i + 1;
            st.triangles += j - i;
            i = j;
        }
    }
    if (pool) {
        /* step 2: the triangles, around centres of decreasing valence */
        layout l = { 0, true };
        size_t o_v = carve(&l, 3 * pool, sizeof(uint32_t));
        size_t o_nbr = carve(&l, 3 * pool, sizeof(uint32_t));
        size_t o_inc_start = carve(&l, vc + 1, sizeof(uint32_t));
        size_t o_inc = carve(&l, 3 * pool, sizeof(uint32_t));
        size_t o_val = carve(&l, vc, sizeof(uint32_t));
        size_t o_vnext = carve(&l, vc, sizeof(uint32_t));
        size_t o_vprev = carve(&l, vc, sizeof(uint32_t));
        size_t o_vhead = carve(&l, pool + 1, sizeof(uint32_t));
        size_t o_used = carve(&l, pool, 1), o_done = carve(&l, vc, 1);
        size_t o_start, o_ids;
        adjacency_layout(&l, pool, vc, &o_start, &o_ids);
        unsigned char* block = block_alloc(d.allocator, &l, what, pool);
        if (!block)
            return ADV_ERR_OUT_OF_MEMORY;
        uint32_t* v = (uint32_t*)(void*)(block + o_v);
        uint32_t* nbr = (uint32_t*)(void*)(block + o_nbr);
        uint32_t* inc_start = (uint32_t*)(void*)(block + o_inc_start);
        uint32_t* inc = (uint32_t*)(void*)(block + o_inc);
        f.valence = (uint32_t*)(void*)(block + o_val);
        f.vnext = (uint32_t*)(void*)(block + o_vnext);
        f.vprev = (uint32_t*)(void*)(block + o_vprev);
        f.vhead = (uint32_t*)(void*)(block + o_vhead);
        f.used = block + o_used;
        f.done = block + o_done;
        f.v = v, f.nbr = nbr, f.inc_start = inc_start, f.inc = inc;
        size_t t = 0;
        for (size_t face = 0; face < mesh->face_count; face++) {
            const uint32_t* fv = adv_mesh_face(mesh, face);
            if (adv_mesh_face_size(mesh, face) == 3 && !degenerate(fv[0], fv[1], fv[2]))
                memcpy(v + 3 * t++, fv, 3 * sizeof *v);
        }
        r = build_adjacency(v, pool, vc, nbr, (uint32_t*)(void*)(block + o_start),
                            (uint32_t*)(void*)(block + o_ids), d.allocator, what);
        if (r == ADV_OK) {
            memset(f.valence, 0, vc * sizeof *f.valence);
            memset(f.used, 0, pool);
            memset(f.done, 0, vc);
            for (size_t h = 0; h < 3 * pool; h++)
                f.valence[v[h]]++;
            inc_start[0] = 0;
            uint32_t max_val = 0;
            for (size_t w = 0; w < vc; w++) {
                inc_start[w + 1] = inc_start[w] + f.valence[w];
                max_val = f.valence[w] > max_val ? f.valence[w] : max_val;
            }
            for (size_t h = 0; h < 3 * pool; h++) /* fill, then shift back */
                inc[inc_start[v[h]]++] = (uint32_t)(h / 3) << 2 | (uint32_t)(h % 3);
            for (size_t w = vc; w > 0; w--)
                inc_start[w] = inc_start[w - 1];
            inc_start[0] = 0;
            for (size_t i = 0; i <= max_val; i++)
                f.vhead[i] = NONE;
            for (size_t w = vc; w-- > 0;)
                vbucket_push(&f, (uint32_t)w);
            for (uint32_t top = max_val; top >= 2;) {
                uint32_t w = f.vhead[top];
                if (w == NONE) {
                    top--;
                    continue;
                }
                vbucket_remove(&f, w);
                f.done[w] = 1;
                fan_centre(&f, w);
            }
            /* step 3: the rest alone */
            for (uint32_t i = 0; i < pool; i++)
                if (!f.used[i]) {
                    fan_begin(&f);
                    memcpy(dst + f.written, v + 3 * (size_t)i, 3 * sizeof *dst);
                    f.written += 3;
                    f.used[i] = 1;
                    st.singletons++;
                }
            st.triangles += pool;
        }
        adv_free(d.allocator, block);
        if (r != ADV_OK)
            return r;
    }
    st.indices = f.written;
    set_ratio(&st.indices_per_triangle, st.indices, st.triangles);
    *index_count = st.indices;
    if (stats)
        *stats = st;
    return ADV_OK;
}

/* ---- decoding --------------------------------------------------------------------------- */

size_t adv_strips_decode(uint32_t* dst, size_t dst_capacity, const uint32_t* stream,
                         size_t index_count, uint32_t* strip_ids)
{
    ADV_ASSERT((dst && stream) || index_count == 0);
    ADV_ASSERT(dst_capacity >= index_count);
    size_t tris = 0, start = 0;
    uint32_t strip = 0;
    for (size_t i = 0; i < index_count; i++) {
        if (stream[i] == ADV_STRIPS_RESTART_INDEX) {
            start = i + 1;
            strip++;
            continue;
        }
        if (i - start < 2)
            continue;
        uint32_t a = stream[i - 2], b = stream[i - 1], c = stream[i];
        if (a == b || b == c || a == c)
            continue;
        bool odd = (i - start) & 1; /* the strip's (i - start - 2)th triangle is odd */
        dst[3 * tris + 0] = odd ? b : a;
        dst[3 * tris + 1] = odd ? a : b;
        dst[3 * tris + 2] = c;
        if (strip_ids)
            strip_ids[tris] = strip;
        tris++;
    }
    return tris;
}
