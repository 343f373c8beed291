/* advgl_image: the rectangle packer of the mosaic, MaxRects best-short-side-fit (see
 * advgl/mosaic.h). */
#include <advgl/mosaic.h>

#include <stdlib.h>
#include <string.h>

typedef struct box {
    uint32_t x, y, w, h;
} box;

/* A growable array of boxes through the desc's allocator. */
typedef struct box_list {
    box* v;
    size_t n, cap;
    const adv_allocator* a;
} box_list;

static bool list_push(box_list* l, box b)
{
    if (l->n == l->cap) {
        size_t cap = l->cap ? l->cap * 2 : 64;
        box* v = adv_calloc(l->a, cap, sizeof *v);
        if (!v)
            return false;
        if (l->n)
            memcpy(v, l->v, l->n * sizeof *v);
        adv_free(l->a, l->v);
        l->v = v;
        l->cap = cap;
    }
    l->v[l->n++] = b;
    return true;
}

static bool contains(box a, box b) /* a contains b */
{
    return b.x >= a.x && b.y >= a.y && (uint64_t)b.x + b.w <= (uint64_t)a.x + a.w &&
           (uint64_t)b.y + b.h <= (uint64_t)a.y + a.h;
}

static bool overlaps(box a, box b)
{
    return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

static uint32_t align_up(uint32_t v, uint32_t align)
{
    return (v + align - 1) & ~(align - 1);
}

/* The orders of step 2 (sort keys, largest first, then the index). */
typedef enum pack_order { ORDER_LONG_SIDE, ORDER_AREA, ORDER_HEIGHT, ORDER_WIDTH,
                          ORDER_PERIMETER, ORDER_COUNT } pack_order;
/* The rules of step 3. */
typedef enum pack_rule { RULE_SHORT_SIDE, RULE_LONG_SIDE, RULE_AREA, RULE_BOTTOM_LEFT,
                         RULE_COUNT } pack_rule;

typedef struct order {
    uint64_t k1, k2;
    size_t index;
} order;

static int order_cmp(const void* pa, const void* pb)
{
    const order *a = pa, *b = pb;
    if (a->k1 != b->k1)
        return a->k1 > b->k1 ? -1 : 1;
    if (a->k2 != b->k2)
        return a->k2 > b->k2 ? -1 : 1;
    return a->index < b->index ? -1 : a->index > b->index ? 1 : 0;
}

static void sort_order(order* ord, const adv_pack_rect* rects, size_t count, pack_order o)
{
    for (size_t i = 0; i < count; i++) {
        uint64_t w = rects[i].w, h = rects[i].h, big = w > h ? w : h, small = w > h ? h : w;
        uint64_t k1 = big, k2 = small;
        switch (o) {
        case ORDER_AREA: k1 = w * h; k2 = big; break;
        case ORDER_HEIGHT: k1 = h; k2 = w; break;
        case ORDER_WIDTH: k1 = w; k2 = h; break;
        case ORDER_PERIMETER: k1 = w + h; k2 = big; break;
        default: break;
        }
        ord[i] = (order){ k1, k2, i };
    }
    qsort(ord, count, sizeof *ord, order_cmp);
}

/* Step 3: the best free box for a pw x ph grown rectangle by rule; false when none fits.
 * Scores are compared as (primary, secondary), then the lower y, then the lower x. */
static bool find_position(const box_list* free_list, uint32_t pw, uint32_t ph, uint32_t align,
                          pack_rule rule, box* out)
{
    bool found = false;
    uint64_t best1 = UINT64_MAX, best2 = UINT64_MAX;
    for (size_t i = 0; i < free_list->n; i++) {
        box f = free_list->v[i];
        uint64_t x = align_up(f.x, align), y = align_up(f.y, align);
        uint64_t right = (uint64_t)f.x + f.w, top = (uint64_t)f.y + f.h;
        if (x + pw > right || y + ph > top)
            continue;
        uint64_t lw = right - (x + pw), lh = top - (y + ph);
        uint64_t s = lw < lh ? lw : lh, l = lw < lh ? lh : lw, s1, s2;
        switch (rule) {
        case RULE_LONG_SIDE: s1 = l; s2 = s; break;
        case RULE_AREA: s1 = (uint64_t)f.w * f.h - (uint64_t)pw * ph; s2 = s; break;
        case RULE_BOTTOM_LEFT: s1 = y + ph; s2 = x; break;
        default: s1 = s; s2 = l; break;
        }
        bool better = !found || s1 < best1 || (s1 == best1 && s2 < best2) ||
                      (s1 == best1 && s2 == best2 && (y < out->y || (y == out->y && x < out->x)));
        if (better) {
            found = true;
            best1 = s1;
            best2 = s2;
            *out = (box){ (uint32_t)x, (uint32_t)y, pw, ph };
        }
    }
    return found;
}

/* Step 4: cut n out of every free box, keeping the maximal parts; false when out of memory. */
static bool place(box_list* free_list, box_list* fresh, box n)
{
    fresh->n = 0;
    size_t kept = 0;
    for (size_t i = 0; i < free_list->n; i++) {
        box f = free_list->v[i];
        if (!overlaps(f, n)) {
            free_list->v[kept++] = f;
            continue;
        }
        uint32_t fr = f.x + f.w, ft = f.y + f.h, nr = n.x + n.w, nt = n.y + n.h;
        if ((n.x > f.x && !list_push(fresh, (box){ f.x, f.y, n.x - f.x, f.h })) ||
            (nr < fr && !list_push(fresh, (box){ nr, f.y, fr - nr, f.h })) ||
            (n.y > f.y && !list_push(fresh, (box){ f.x, f.y, f.w, n.y - f.y })) ||
            (nt < ft && !list_push(fresh, (box){ f.x, nt, f.w, ft - nt })))
            return false;
    }
    free_list->n = kept;
    /* The untouched boxes were maximal and cannot lie inside a part of a cut box (it lies
     * inside the cut box); a part may lie inside an untouched box or another part. */
    for (size_t i = 0; i < fresh->n; i++) {
        box b = fresh->v[i];
        bool inside = false;
        for (size_t j = 0; j < kept && !inside; j++)
            inside = contains(free_list->v[j], b);
        for (size_t j = 0; j < fresh->n && !inside; j++)
            if (j != i && contains(fresh->v[j], b))
                /* of two equal parts keep the first */
                inside = !contains(b, fresh->v[j]) || j < i;
        if (!inside && !list_push(free_list, b))
            return false;
    }
    return true;
}

static adv_result check_desc(const char* fn, const adv_pack_desc* d)
{
    const char* bad = NULL;
    if (d->width < 1 || d->width > ADV_PACK_MAX_SIZE)
        bad = "width";
    else if (d->height < 1 || d->height > ADV_PACK_MAX_SIZE)
        bad = "height";
    else if (d->gutter > ADV_PACK_MAX_SIZE)
        bad = "gutter";
    else if (d->align > ADV_PACK_MAX_SIZE || (d->align & (d->align - 1)) != 0)
        bad = "align";
    if (bad) {
        adv_logf(ADV_LOG_ERROR, "%s: desc.%s is out of range (width %u, height %u, gutter %u, "
                 "align %u)", fn, bad, d->width, d->height, d->gutter, d->align);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return ADV_OK;
}

static adv_result check_rects(const char* fn, const adv_pack_rect* rects, size_t count)
{
    for (size_t i = 0; i < count; i++)
        if (rects[i].w > ADV_PACK_MAX_SIZE || rects[i].h > ADV_PACK_MAX_SIZE) {
            adv_logf(ADV_LOG_ERROR, "%s: rects[%zu] is %u x %u, over ADV_PACK_MAX_SIZE (%u)", fn,
                     i, rects[i].w, rects[i].h, ADV_PACK_MAX_SIZE);
            return ADV_ERR_INVALID_ARGUMENT;
        }
    return ADV_OK;
}

/* One pass: the rects in order ord by rule into out (a copy of the input sizes); returns
 * false when out of memory. *missed counts the unpacked, *area sums the packed. */
static bool attempt(adv_pack_rect* out, const order* ord, size_t count, const adv_pack_desc* d,
                    pack_rule rule, box_list* free_list, box_list* fresh, size_t* missed,
                    uint64_t* area)
{
    uint32_t align = d->align ? d->align : 1, g = d->gutter;
    free_list->n = 0;
    if (!list_push(free_list, (box){ 0, 0, d->width + g, d->height + g }))
        return false;
    *missed = 0;
    *area = 0;
    for (size_t k = 0; k < count; k++) {
        adv_pack_rect* rc = &out[ord[k].index];
        rc->x = rc->y = 0;
        rc->packed = rc->w == 0 || rc->h == 0;
        box at = { 0, 0, 0, 0 };
        if (rc->packed)
            continue;
        if (!find_position(free_list, rc->w + g, rc->h + g, align, rule, &at)) {
            (*missed)++;
            continue;
        }
        if (!place(free_list, fresh, at))
            return false;
        rc->x = at.x;
        rc->y = at.y;
        rc->packed = true;
        *area += (uint64_t)rc->w * rc->h;
    }
    return true;
}

/* The packing itself, desc and rects already checked: every order with every rule, the
 * first that packs all or else the one that packs the most area (step 2's "fixed order" is
 * this fixed list of passes). *unpacked counts the misses of the result. */
static adv_result pack(adv_pack_rect* rects, size_t count, const adv_pack_desc* desc,
                       size_t* unpacked)
{
    const adv_allocator* a = desc->allocator;
    for (size_t i = 0; i < count; i++) {
        rects[i].x = rects[i].y = 0;
        rects[i].packed = false;
    }
    *unpacked = 0;
    if (count == 0)
        return ADV_OK;
    order* ord = adv_calloc(a, count, sizeof *ord);
    adv_pack_rect* cur = adv_calloc(a, count, sizeof *cur);
    adv_pack_rect* best = adv_calloc(a, count, sizeof *best);
    box_list free_list = { .a = a }, fresh = { .a = a };
    adv_result r = ADV_ERR_OUT_OF_MEMORY;
    if (!ord || !cur || !best)
        goto done;
    memcpy(cur, rects, count * sizeof *cur);
    memcpy(best, rects, count * sizeof *best);
    size_t best_missed = SIZE_MAX;
    uint64_t best_area = 0;
    for (int o = 0; o < ORDER_COUNT && best_missed; o++) {
        sort_order(ord, rects, count, (pack_order)o);
        for (int u = 0; u < RULE_COUNT && best_missed; u++) {
            size_t missed;
            uint64_t area;
            if (!attempt(cur, ord, count, desc, (pack_rule)u, &free_list, &fresh, &missed,
                         &area))
                goto done;
            if (best_missed == SIZE_MAX || area > best_area || missed == 0) {
                adv_pack_rect* t = best;
                best = cur;
                cur = t;
                best_missed = missed;
                best_area = area;
            }
        }
    }
    memcpy(rects, best, count * sizeof *rects);
    *unpacked = best_missed;
    r = ADV_OK;
done:
    if (r == ADV_ERR_OUT_OF_MEMORY)
        adv_logf(ADV_LOG_ERROR, "adv_pack_rects: out of memory packing %zu rects", count);
    adv_free(a, ord);
    adv_free(a, cur);
    adv_free(a, best);
    adv_free(a, free_list.v);
    adv_free(a, fresh.v);
    return r;
}

adv_result adv_pack_rects(adv_pack_rect* rects, size_t count, const adv_pack_desc* desc)
{
    ADV_ASSERT(desc && (rects || count == 0));
    adv_result r = check_desc("adv_pack_rects", desc);
    if (r == ADV_OK)
        r = check_rects("adv_pack_rects", rects, count);
    if (r != ADV_OK)
        return r;
    size_t missed;
    r = pack(rects, count, desc, &missed);
    if (r == ADV_OK && missed) {
        adv_logf(ADV_LOG_INFO, "adv_pack_rects: %zu of %zu rects did not fit a %u x %u bin",
                 missed, count, desc->width, desc->height);
        r = ADV_ERR_LIMIT;
    }
    return r;
}

adv_result adv_pack_rects_fit(adv_pack_rect* rects, size_t count, const adv_pack_desc* desc,
                              uint32_t max_width, uint32_t max_height, uint32_t* width,
                              uint32_t* height)
{
    ADV_ASSERT(desc && (rects || count == 0) && width && height);
    if (!max_width)
        max_width = ADV_PACK_MAX_SIZE;
    if (!max_height)
        max_height = ADV_PACK_MAX_SIZE;
    adv_pack_desc d = *desc;
    d.width = max_width;
    d.height = max_height;
    adv_result r = check_desc("adv_pack_rects_fit", &d);
    if (r == ADV_OK)
        r = check_rects("adv_pack_rects_fit", rects, count);
    if (r != ADV_OK)
        return r;
    /* The least area that could hold them (each with its gutter, bar the bin's edge). */
    double need = 0;
    uint32_t wide = 1, tall = 1;
    for (size_t i = 0; i < count; i++) {
        if (!rects[i].w || !rects[i].h)
            continue;
        need += (double)rects[i].w * rects[i].h;
        wide = rects[i].w > wide ? rects[i].w : wide;
        tall = rects[i].h > tall ? rects[i].h : tall;
    }
    uint32_t w = 1, h = 1;
    size_t missed = 0;
    bool tried = false;
    for (;;) {
        /* Skip the bins that cannot hold the area or the widest and tallest rectangle. */
        tried = (double)w * h >= need && w >= wide && h >= tall;
        if (tried) {
            d.width = w;
            d.height = h;
            r = pack(rects, count, &d, &missed);
            if (r != ADV_OK)
                return r;
            if (!missed) {
                *width = w;
                *height = h;
                return ADV_OK;
            }
        }
        /* Next: w = h -> (2w, h), w = 2h -> (w, 2h); a side at its maximum stops growing. */
        bool grow_w = (w <= h || h >= max_height) && w < max_width;
        bool grow_h = !grow_w && h < max_height;
        if (grow_w)
            w = w * 2 > max_width ? max_width : w * 2;
        else if (grow_h)
            h = h * 2 > max_height ? max_height : h * 2;
        else
            break;
    }
    if (!tried) {
        /* The largest bin was skipped: leave its packing in rects. */
        d.width = w;
        d.height = h;
        r = pack(rects, count, &d, &missed);
        if (r != ADV_OK)
            return r;
    }
    adv_logf(ADV_LOG_INFO, "adv_pack_rects_fit: %zu of %zu rects did not fit a %u x %u bin",
             missed, count, w, h);
    *width = w;
    *height = h;
    return missed ? ADV_ERR_LIMIT : ADV_OK;
}

double adv_pack_occupancy(const adv_pack_rect* rects, size_t count, uint32_t bin_width,
                          uint32_t bin_height)
{
    ADV_ASSERT(rects || count == 0);
    if (!bin_width || !bin_height)
        return 0;
    double area = 0;
    for (size_t i = 0; i < count; i++)
        if (rects[i].packed)
            area += (double)rects[i].w * rects[i].h;
    return area / ((double)bin_width * bin_height);
}
