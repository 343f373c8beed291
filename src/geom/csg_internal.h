/*
 * Private to advgl_geom's CSG files (csg_tree.c, csg_parse.c, csg_normalize.c, csg_sop.c;
 * implemented in csg_tree.c). Not installed.
 *
 *   adv__csg_reserve  grow an owned array by doubling, up to a cap.
 *   adv__csg_stack    the explicit stack every tree walk uses instead of recursion: trees are
 *                     as deep as they are long ("a - a - a ..." of 1 MiB is 500k levels), so
 *                     no walk may recurse. It starts in caller storage, so the walks of
 *                     ordinary trees allocate nothing, and moves to the heap when it outgrows it.
 */
#ifndef ADVGL_GEOM_CSG_INTERNAL_H
#define ADVGL_GEOM_CSG_INTERNAL_H

#include <advgl/csg.h>

/* Make *array (of *capacity elements of elem bytes) hold at least need elements: the capacity
 * doubles (from 16), never beyond max. false, with *array untouched, when need > max or out
 * of memory. */
bool adv__csg_reserve(const adv_allocator* a, void** array, size_t* capacity, size_t need,
                      size_t elem, size_t max);

typedef struct adv__csg_stack {
    unsigned char* data;
    size_t count, capacity, elem;
    void* storage; /* the caller's initial storage (not freed) */
    const adv_allocator* allocator;
} adv__csg_stack;

void adv__csg_stack_init(adv__csg_stack* s, size_t elem, void* storage, size_t storage_count,
                         const adv_allocator* allocator);
void adv__csg_stack_free(adv__csg_stack* s);
/* The new (uninitialised) top element; NULL when out of memory. Pointers to elements are
 * invalid after a push. */
void* adv__csg_stack_push(adv__csg_stack* s);
/* For the walks that have no error result (classify, bounds, format, is_normal): a push
 * that cannot fail, aborting with a message when out of memory (the stack is a few bytes
 * per level of a tree that itself takes far more). */
void* adv__csg_stack_push_or_die(adv__csg_stack* s);

static inline void* adv__csg_stack_top(const adv__csg_stack* s)
{
    return s->data + (s->count - 1) * s->elem;
}
static inline void adv__csg_stack_pop(adv__csg_stack* s) { s->count--; }

/* snprintf-style text output: len counts everything written, buf receives what fits. */
typedef struct adv__csg_text {
    char* buf;
    size_t size, len;
} adv__csg_text;

void adv__csg_put(adv__csg_text* w, const char* s);
/* names[p], or "p<index>" when names is NULL. */
void adv__csg_put_name(adv__csg_text* w, const char* const* names, uint32_t primitive);
/* NUL-terminate (when size > 0) and return the whole length. */
size_t adv__csg_text_end(adv__csg_text* w);

/* The box of an intersection, canonically empty (adv_box3_empty) when the boxes miss, so
 * that a later union is not widened by the inverted extents. */
static inline adv_box3 adv__box3_meet(const adv_box3* a, const adv_box3* b)
{
    adv_box3 r = adv_box3_intersect(a, b);
    return adv_box3_is_empty(&r) ? adv_box3_empty() : r;
}

#endif /* ADVGL_GEOM_CSG_INTERNAL_H */
