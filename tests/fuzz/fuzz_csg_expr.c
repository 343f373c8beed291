/* libFuzzer target: CSG expressions (advgl/csg.h) through the whole pipeline. The input is
 * the expression over the primitives a .. h (a NUL ends it early, as it would a C string).
 * When it parses:
 *   - its text parses back to the same text (unless the fully parenthesised text is over a
 *     limit: a long chain nests one level per operator);
 *   - it is normalized without bounds, and with primitive boxes derived from the input bytes;
 *     each result is normal, and it, its sum of products and (with boxes) its plain-target
 *     partial products classify a few memberships exactly as the parsed tree does. With
 *     boxes, memberships respect them: a point outside a primitive's box is outside it;
 *   - the sum of products' text parses to a tree that classifies as the sum does.
 * A normalization may end at ADV_ERR_LIMIT, leaving the tree as it was. Any mismatch traps;
 * so do crashes, leaks, hangs and sanitizer reports. */
#include "fuzz_common.h"
#include <advgl/csg.h>

#include <stdlib.h>
#include <string.h>

#define NAMES       8
#define MEMBERSHIPS 6

static const char* const names[NAMES] = { "a", "b", "c", "d", "e", "f", "g", "h" };

static void check(bool ok)
{
    if (!ok)
        __builtin_trap();
}

static uint64_t next_random(uint64_t* s)
{
    uint64_t z = (*s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

static float random_coordinate(uint64_t* s)
{
    return (float)(next_random(s) % 1000) / 100.0f; /* 0 .. 10 */
}

static char* text_of(const adv_csg_tree* t)
{
    size_t n = adv_csg_tree_format(t, names, NULL, 0);
    char* text = malloc(n + 1);
    check(text != NULL);
    check(adv_csg_tree_format(t, names, text, n + 1) == n && strlen(text) == n);
    return text;
}

/* The text parses back to itself. */
static void check_round_trip(const char* text)
{
    adv_csg_tree t;
    adv_result r = adv_csg_parse(&t, text, names, NAMES, "round trip", NULL);
    check(r == ADV_OK || r == ADV_ERR_LIMIT);
    if (r == ADV_OK) {
        char* again = text_of(&t);
        check(strcmp(again, text) == 0);
        free(again);
    }
    adv_csg_tree_deinit(&t);
}

static bool in_box(const adv_box3* b, const float p[3])
{
    for (int k = 0; k < 3; k++)
        if (p[k] < b->min[k] || p[k] > b->max[k])
            return false;
    return true;
}

/* Whether a plain-target partial holds the point: it is in the target, in the partial's
 * bounds, and every trim holds. Over the points that respect the boxes, that is the sum. */
static bool partials_contain(const adv_csg_partials* p, const bool* in, const float x[3])
{
    for (size_t i = 0; i < p->count; i++) {
        const adv_csg_partial* q = &p->partials[i];
        check(q->layers >= 1 && q->target < NAMES && q->first + q->count <= p->trim_count);
        if (q->back || !in[q->target] || !in_box(&q->bounds, x))
            continue;
        bool all = true;
        for (size_t j = 0; j < q->count && all; j++)
            all = in[p->trims[q->first + j].primitive] != p->trims[q->first + j].complement;
        if (all)
            return true;
    }
    return false;
}

/* The sum's text, parsed, is the same set. */
static void check_sop_text(const adv_csg_sop* s, const bool memberships[][NAMES])
{
    size_t n = adv_csg_sop_format(s, names, NULL, 0);
    char* text = malloc(n + 1);
    check(text != NULL);
    adv_csg_sop_format(s, names, text, n + 1);
    adv_csg_tree t;
    adv_result r = adv_csg_parse(&t, text, names, NAMES, "sum", NULL);
    check(r == ADV_OK || (r == ADV_ERR_FORMAT && n == 0) || r == ADV_ERR_LIMIT);
    for (int k = 0; r == ADV_OK && k < MEMBERSHIPS; k++)
        check(adv_csg_classify(&t, memberships[k]) == adv_csg_sop_classify(s, memberships[k]));
    adv_csg_tree_deinit(&t);
    free(text);
}

/* Normalize a copy (with or without boxes) and compare it, its sum and its partials with
 * the original on the given memberships (points[k]: where membership k was drawn). */
static void check_pipeline(const adv_csg_tree* original, const char* original_text,
                           const adv_box3* boxes, const bool memberships[][NAMES],
                           const float points[][3], const uint32_t* convexity)
{
    adv_csg_tree t;
    check(adv_csg_tree_copy(&t, original) == ADV_OK);
    adv_result r = adv_csg_normalize(&t, boxes);
    if (r != ADV_OK) {
        check(r == ADV_ERR_LIMIT || r == ADV_ERR_OUT_OF_MEMORY);
        char* text = text_of(&t); /* unchanged */
        check(strcmp(text, original_text) == 0);
        free(text);
        adv_csg_tree_deinit(&t);
        return;
    }
    check(adv_csg_is_normal(&t));
    adv_csg_sop s;
    check(adv_csg_sop_from_tree(&s, &t, NULL) == ADV_OK);
    for (size_t p = 0; p < s.product_count; p++)
        check(s.products[p].count > 0 && !s.terms[s.products[p].first].complement);
    adv_csg_partials parts;
    check(adv_csg_partials_build(&parts, &s, convexity, boxes, NULL) == ADV_OK);
    for (int k = 0; k < MEMBERSHIPS; k++) {
        bool want = adv_csg_classify(original, memberships[k]);
        check(adv_csg_classify(&t, memberships[k]) == want);
        check(adv_csg_sop_classify(&s, memberships[k]) == want);
        if (boxes)
            check(partials_contain(&parts, memberships[k], points[k]) == want);
    }
    check_sop_text(&s, memberships);
    adv_csg_partials_deinit(&parts);
    adv_csg_sop_deinit(&s);
    adv_csg_tree_deinit(&t);
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    if (size > (2u << 20))
        return 0;
    char* expr = malloc(size + 1);
    check(expr != NULL);
    if (size)
        memcpy(expr, data, size);
    expr[size] = '\0';
    uint64_t seed = 0xcbf29ce484222325ull;
    for (size_t i = 0; i < size; i++)
        seed = (seed ^ data[i]) * 0x100000001b3ull;

    adv_csg_tree t;
    adv_result r = adv_csg_parse(&t, expr, names, NAMES, "fuzz", NULL);
    free(expr);
    if (r != ADV_OK) {
        check(r == ADV_ERR_FORMAT || r == ADV_ERR_LIMIT);
        check(t.root == ADV_CSG_NONE && t.count == 0 && t.nodes == NULL);
        return 0;
    }
    char* text = text_of(&t);
    check_round_trip(text);

    uint32_t convexity[NAMES];
    adv_box3 boxes[NAMES];
    for (int i = 0; i < NAMES; i++) {
        convexity[i] = (uint32_t)(next_random(&seed) % 4); /* 0 counts as 1 */
        for (int k = 0; k < 3; k++) {
            boxes[i].min[k] = random_coordinate(&seed);
            boxes[i].max[k] = boxes[i].min[k] + random_coordinate(&seed) * 0.6f;
        }
    }
    /* Free memberships, then ones drawn at points that respect the boxes. */
    bool any[MEMBERSHIPS][NAMES], boxed[MEMBERSHIPS][NAMES];
    float points[MEMBERSHIPS][3];
    for (int k = 0; k < MEMBERSHIPS; k++) {
        uint64_t bits = next_random(&seed);
        for (int j = 0; j < 3; j++)
            points[k][j] = random_coordinate(&seed) * 1.2f - 1.0f;
        for (int i = 0; i < NAMES; i++) {
            any[k][i] = k == 0 ? false : k == 1 ? true : (bits >> i) & 1;
            boxed[k][i] = in_box(&boxes[i], points[k]) && ((bits >> (8 + i)) & 1);
        }
    }
    check_pipeline(&t, text, NULL, any, points, convexity);
    check_pipeline(&t, text, boxes, boxed, points, convexity);
    free(text);
    adv_csg_tree_deinit(&t);
    return 0;
}
