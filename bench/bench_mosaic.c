/* bench_mosaic: the mosaic's rectangle packer (advgl/mosaic.h, MaxRects tried with 5 orders x
 * 4 rules) against stb_rect_pack (a skyline packer, bottom-left, sorted by height), on the
 * same random sets, with the gutter emulated for stb the packer's way (rect and bin grown).
 *   overfull: more rects than a 512 x 512 bin holds: the packed area over the bin's area.
 *   strip:    every rect into a bin 512 wide: the least height found to hold them all
 *             (bisection over the height), and the area over width x that height.
 *   time:     one pack of the strip set into the bin of that height (median of 9 runs).
 * Each row averages 5 seeds. Usage: bench_mosaic [seeds]. */
#include <advgl/mosaic.h>

#include <stdio.h>
#include <stdlib.h>

#define STB_RECT_PACK_IMPLEMENTATION
#include <stb/stb_rect_pack.h>

enum { BIN = 512, RUNS = 9 };

typedef struct set {
    const char* name;
    uint32_t lo, hi, gutter;
    size_t overfull, strip; /* rect counts of the two tests */
} set;

static uint32_t lcg(uint32_t* s)
{
    *s = *s * 1664525u + 1013904223u;
    return *s >> 8;
}

static void make(adv_pack_rect* r, size_t n, const set* st, uint32_t seed)
{
    for (size_t i = 0; i < n; i++) {
        r[i] = (adv_pack_rect){ 0 };
        r[i].w = st->lo + lcg(&seed) % (st->hi - st->lo + 1);
        r[i].h = st->lo + lcg(&seed) % (st->hi - st->lo + 1);
    }
}

static double area_of(const adv_pack_rect* r, size_t n, bool packed_only)
{
    double a = 0;
    for (size_t i = 0; i < n; i++)
        if (!packed_only || r[i].packed)
            a += (double)r[i].w * r[i].h;
    return a;
}

/* ---- the two packers behind one call: all packed? ---------------------------------------- */

static bool pack_ours(adv_pack_rect* r, size_t n, uint32_t w, uint32_t h, uint32_t g)
{
    return adv_pack_rects(r, n, &(adv_pack_desc){ .width = w, .height = h, .gutter = g }) ==
           ADV_OK;
}

static bool pack_stb(adv_pack_rect* r, size_t n, uint32_t w, uint32_t h, uint32_t g)
{
    stbrp_rect* s = calloc(n, sizeof *s);
    stbrp_node* nodes = calloc(w + g, sizeof *nodes);
    if (!s || !nodes) {
        fprintf(stderr, "bench_mosaic: out of memory\n");
        exit(1);
    }
    for (size_t i = 0; i < n; i++) {
        s[i].id = (int)i;
        s[i].w = (int)(r[i].w + g);
        s[i].h = (int)(r[i].h + g);
    }
    stbrp_context c;
    stbrp_init_target(&c, (int)(w + g), (int)(h + g), nodes, (int)(w + g));
    bool all = stbrp_pack_rects(&c, s, (int)n) == 1;
    for (size_t i = 0; i < n; i++) {
        r[i].packed = s[i].was_packed != 0;
        r[i].x = r[i].packed ? (uint32_t)s[i].x : 0;
        r[i].y = r[i].packed ? (uint32_t)s[i].y : 0;
    }
    free(s);
    free(nodes);
    return all;
}

typedef bool (*packer)(adv_pack_rect*, size_t, uint32_t, uint32_t, uint32_t);

/* The least height (bisection) at which p packs every rect into a BIN-wide bin. */
static uint32_t strip_height(packer p, adv_pack_rect* r, size_t n, uint32_t g)
{
    uint32_t lo = (uint32_t)(area_of(r, n, false) / BIN), hi = lo + 1;
    while (!p(r, n, BIN, hi, g))
        hi *= 2;
    while (lo < hi) {
        uint32_t mid = lo + (hi - lo) / 2;
        if (mid && p(r, n, BIN, mid, g))
            hi = mid;
        else
            lo = mid + 1;
    }
    return hi;
}

static double time_pack(packer p, adv_pack_rect* r, size_t n, uint32_t h, uint32_t g)
{
    double t[RUNS];
    for (int k = 0; k < RUNS; k++) {
        double t0 = adv_time_seconds();
        p(r, n, BIN, h, g);
        t[k] = adv_time_seconds() - t0;
    }
    return adv_median(t, RUNS);
}

int main(int argc, char** argv)
{
    int seeds = argc > 1 ? atoi(argv[1]) : 5;
    if (seeds < 1)
        seeds = 1;
    static const set sets[] = {
        { "glyphs 4..32", 4, 32, 1, 1000, 500 },
        { "mixed 4..64", 4, 64, 0, 400, 300 },
        { "wide 1..128", 1, 128, 1, 200, 120 },
        { "tiles 16..17 g2", 16, 17, 2, 900, 600 },
    };
    printf("bench_mosaic: advgl adv_pack_rects (MaxRects, 20 passes) vs stb_rect_pack (skyline "
           "BL), %d seeds, bin %d wide\n",
           seeds, BIN);
    printf("%-16s | %-26s | %-33s | %s\n", "set", "overfull 512x512: area", "strip: least height (area)",
           "pack time ms (ratio)");
    for (size_t k = 0; k < sizeof sets / sizeof sets[0]; k++) {
        const set* st = &sets[k];
        size_t nmax = st->overfull > st->strip ? st->overfull : st->strip;
        adv_pack_rect* r = calloc(nmax, sizeof *r);
        double occ[2] = { 0 }, hgt[2] = { 0 }, strip_occ[2] = { 0 }, ms[2] = { 0 };
        packer ps[2] = { pack_ours, pack_stb };
        for (int seed = 1; seed <= seeds; seed++)
            for (int q = 0; q < 2; q++) {
                uint32_t sd = (uint32_t)seed * 7919u + (uint32_t)k;
                make(r, st->overfull, st, sd);
                ps[q](r, st->overfull, BIN, BIN, st->gutter);
                occ[q] += area_of(r, st->overfull, true) / ((double)BIN * BIN) / seeds;
                make(r, st->strip, st, sd + 1);
                uint32_t h = strip_height(ps[q], r, st->strip, st->gutter);
                hgt[q] += (double)h / seeds;
                strip_occ[q] += area_of(r, st->strip, false) / ((double)BIN * h) / seeds;
                ms[q] += 1e3 * time_pack(ps[q], r, st->strip, h, st->gutter) / seeds;
            }
        printf("%-16s | %.4f vs %.4f (x%.3f) | %6.1f vs %6.1f (%.3f vs %.3f) | %.3f vs %.3f "
               "(x%.0f)\n",
               st->name, occ[0], occ[1], occ[0] / occ[1], hgt[0], hgt[1], strip_occ[0],
               strip_occ[1], ms[0], ms[1], ms[0] / ms[1]);
        free(r);
    }
    return 0;
}
