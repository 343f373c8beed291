/* advgl_geom: normal form of a CSG tree with pruning (course 3.6; see adv_csg_normalize in
 * advgl/csg.h).
 *
 * The course's procedure, written with an explicit stack (trees are deeper than any C stack):
 *
 *     normalize(t):
 *         if t is a primitive: return
 *         do {
 *             while (a rule matches t) apply the first matching rule to t
 *             normalize(t->left)
 *         } while (!(t is a union || (t->right is a primitive && t->left is not a union)))
 *         normalize(t->right)
 *
 * with the nine rules (X, Y, Z any subtrees)
 *     1. X - (Y | Z) -> (X - Y) - Z        2. X & (Y | Z) -> (X & Y) | (X & Z)
 *     3. X - (Y & Z) -> (X - Y) | (X - Z)  4. X & (Y & Z) -> (X & Y) & Z
 *     5. X - (Y - Z) -> (X - Y) | (X & Z)  6. X & (Y - Z) -> (X & Y) - Z
 *     7. (X - Y) & Z -> (X & Z) - Y        8. (X | Y) - Z -> (X - Z) | (Y - Z)
 *     9. (X | Y) & Z -> (X & Z) | (Y & Z)
 *
 * The work happens on a private copy that is a proper tree (no shared nodes), so a rule may
 * rewrite a node in place: its right (or left) child node is reused for the new inner node,
 * and a subtree the rule needs twice is copied. With bounds, every node keeps the box
 * findBounds gives it, updated whenever the node changes, and at every step a node is pruned:
 * an intersection of disjoint boxes becomes the empty set (a primitive leaf with index
 * ADV_CSG_NONE, internal only), a subtraction of disjoint boxes becomes its left child, and
 * a union with an empty child becomes its other child. The result is compacted (post-order,
 * children before parents) into t; on failure t is unchanged.
 */
#include "csg_internal.h"

#include <string.h>

#define EMPTY_SET ADV_CSG_NONE /* primitive index of the internal empty-set leaf */

typedef struct work {
    adv_csg_node* nodes;
    size_t count, capacity;
    adv_box3* boxes; /* per node, only when pruning */
    size_t box_capacity;
    const adv_box3* primitive_bounds;
    const adv_allocator* allocator;
    adv_result error;
} work;

static void set_error(work* w, adv_result r)
{
    if (w->error == ADV_OK)
        w->error = r;
}

static bool is_leaf(const work* w, uint32_t n) { return w->nodes[n].op == ADV_CSG_PRIMITIVE; }

static bool is_empty_set(const work* w, uint32_t n)
{
    return is_leaf(w, n) && w->nodes[n].primitive == EMPTY_SET;
}

/* findBounds for one node from its children's (current) boxes. */
static adv_box3 node_box(const work* w, const adv_csg_node* n)
{
    switch (n->op) {
    case ADV_CSG_PRIMITIVE: {
        if (n->primitive == EMPTY_SET)
            return adv_box3_empty();
        adv_box3 b = w->primitive_bounds[n->primitive];
        return adv_box3_is_empty(&b) ? adv_box3_empty() : b;
    }
    case ADV_CSG_UNION: return adv_box3_union(&w->boxes[n->left], &w->boxes[n->right]);
    case ADV_CSG_INTERSECT: return adv__box3_meet(&w->boxes[n->left], &w->boxes[n->right]);
    case ADV_CSG_SUBTRACT: break;
    }
    return w->boxes[n->left];
}

static void set_node(work* w, uint32_t i, adv_csg_op op, uint32_t left, uint32_t right)
{
    w->nodes[i] = (adv_csg_node){ op, 0, left, right };
    if (w->boxes)
        w->boxes[i] = node_box(w, &w->nodes[i]);
}

/* Append a node (and its box) to w: its index, or ADV_CSG_NONE with w->error set. */
static uint32_t append(work* w, adv_csg_node n)
{
    if (w->count >= ADV_CSG_MAX_NODES) {
        set_error(w, ADV_ERR_LIMIT);
        return ADV_CSG_NONE;
    }
    size_t need = w->count + 1;
    if (!adv__csg_reserve(w->allocator, (void**)&w->nodes, &w->capacity, need, sizeof *w->nodes,
                          ADV_CSG_MAX_NODES) ||
        (w->primitive_bounds && !adv__csg_reserve(w->allocator, (void**)&w->boxes, &w->box_capacity,
                                                  need, sizeof *w->boxes, ADV_CSG_MAX_NODES))) {
        set_error(w, ADV_ERR_OUT_OF_MEMORY);
        return ADV_CSG_NONE;
    }
    uint32_t i = (uint32_t)w->count++;
    w->nodes[i] = n;
    if (w->boxes)
        w->boxes[i] = node_box(w, &n);
    return i;
}

static void work_free(work* w)
{
    adv_free(w->allocator, w->nodes);
    adv_free(w->allocator, w->boxes);
    w->nodes = NULL;
    w->boxes = NULL;
    w->count = w->capacity = w->box_capacity = 0;
}

/* ---- copying ---------------------------------------------------------------------------- */

typedef struct copy_frame {
    uint32_t src, new_left;
    uint8_t phase; /* 0: start, 1: left copied, 2: right copied */
} copy_frame;

/* Copy the subtree at root of the nodes *src (re-read after every append, as src may be
 * dst's own array) to the end of dst in post-order, expanding shared nodes. The new index,
 * or ADV_CSG_NONE with dst->error set. */
static uint32_t copy_subtree(work* dst, adv_csg_node* const* src, uint32_t root)
{
    copy_frame storage[64];
    adv__csg_stack s;
    adv__csg_stack_init(&s, sizeof(copy_frame), storage, 64, dst->allocator);
    uint32_t last = ADV_CSG_NONE;
    copy_frame* top = adv__csg_stack_push(&s);
    *top = (copy_frame){ root, 0, 0 };
    while (s.count && dst->error == ADV_OK) {
        copy_frame* f = adv__csg_stack_top(&s);
        adv_csg_node n = (*src)[f->src];
        uint32_t child = ADV_CSG_NONE;
        if (n.op == ADV_CSG_PRIMITIVE) {
            last = append(dst, n);
            adv__csg_stack_pop(&s);
        } else if (f->phase == 0) {
            f->phase = 1;
            child = n.left;
        } else if (f->phase == 1) {
            f->new_left = last;
            f->phase = 2;
            child = n.right;
        } else {
            last = append(dst, (adv_csg_node){ n.op, 0, f->new_left, last });
            adv__csg_stack_pop(&s);
        }
        if (child != ADV_CSG_NONE) {
            copy_frame* c = adv__csg_stack_push(&s);
            if (!c)
                set_error(dst, ADV_ERR_OUT_OF_MEMORY);
            else
                *c = (copy_frame){ child, 0, 0 };
        }
    }
    adv__csg_stack_free(&s);
    return dst->error == ADV_OK ? last : ADV_CSG_NONE;
}

/* ---- rules ------------------------------------------------------------------------------ */

/* The number of the first rule that matches node n, 0 when none does. */
static int match_rule(const work* w, uint32_t n)
{
    const adv_csg_node* t = &w->nodes[n];
    if (t->op != ADV_CSG_SUBTRACT && t->op != ADV_CSG_INTERSECT)
        return 0;
    adv_csg_op l = w->nodes[t->left].op, r = w->nodes[t->right].op;
    static const int subtract_rules[4] = { 0, 1, 3, 5 }; /* by the right child's op */
    static const int intersect_rules[4] = { 0, 2, 4, 6 };
    if (t->op == ADV_CSG_SUBTRACT)
        return r != ADV_CSG_PRIMITIVE ? subtract_rules[r] : l == ADV_CSG_UNION ? 8 : 0;
    if (r != ADV_CSG_PRIMITIVE)
        return intersect_rules[r];
    return l == ADV_CSG_SUBTRACT ? 7 : l == ADV_CSG_UNION ? 9 : 0;
}

/* A new node's content until the rule sets it. */
static const adv_csg_node placeholder = { ADV_CSG_PRIMITIVE, EMPTY_SET, ADV_CSG_NONE,
                                          ADV_CSG_NONE };

/* Rewrite node n by rule k. The child the rule takes apart (x op (y op z) or (x op y) op z)
 * is reused for the new inner node; rules 2, 3, 5, 8 and 9 use X or Z twice and copy it. */
static bool apply_rule(work* w, uint32_t n, int k)
{
    const adv_csg_node t = w->nodes[n];
    const uint32_t L = t.left, R = t.right;
    const adv_csg_node l = w->nodes[L], r = w->nodes[R];
    switch (k) {
    case 1: /* X - (Y | Z) -> (X - Y) - Z */
        set_node(w, R, ADV_CSG_SUBTRACT, L, r.left);
        set_node(w, n, ADV_CSG_SUBTRACT, R, r.right);
        return true;
    case 4: /* X & (Y & Z) -> (X & Y) & Z */
        set_node(w, R, ADV_CSG_INTERSECT, L, r.left);
        set_node(w, n, ADV_CSG_INTERSECT, R, r.right);
        return true;
    case 6: /* X & (Y - Z) -> (X & Y) - Z */
        set_node(w, R, ADV_CSG_INTERSECT, L, r.left);
        set_node(w, n, ADV_CSG_SUBTRACT, R, r.right);
        return true;
    case 7: /* (X - Y) & Z -> (X & Z) - Y */
        set_node(w, L, ADV_CSG_INTERSECT, l.left, R);
        set_node(w, n, ADV_CSG_SUBTRACT, L, l.right);
        return true;
    case 2: /* X & (Y | Z) -> (X & Y) | (X & Z) */
    case 3: /* X - (Y & Z) -> (X - Y) | (X - Z) */
    case 5: /* X - (Y - Z) -> (X - Y) | (X & Z) */
    {
        uint32_t x2 = copy_subtree(w, &w->nodes, L);
        uint32_t m = x2 == ADV_CSG_NONE ? x2 : append(w, placeholder);
        if (m == ADV_CSG_NONE)
            return false;
        adv_csg_op first = k == 2 ? ADV_CSG_INTERSECT : ADV_CSG_SUBTRACT;
        set_node(w, R, first, L, r.left);
        set_node(w, m, k == 3 ? ADV_CSG_SUBTRACT : ADV_CSG_INTERSECT, x2, r.right);
        set_node(w, n, ADV_CSG_UNION, R, m);
        return true;
    }
    case 8: /* (X | Y) - Z -> (X - Z) | (Y - Z) */
    case 9: /* (X | Y) & Z -> (X & Z) | (Y & Z) */
    {
        uint32_t z2 = copy_subtree(w, &w->nodes, R);
        uint32_t m = z2 == ADV_CSG_NONE ? z2 : append(w, placeholder);
        if (m == ADV_CSG_NONE)
            return false;
        adv_csg_op op = k == 8 ? ADV_CSG_SUBTRACT : ADV_CSG_INTERSECT;
        set_node(w, L, op, l.left, R);
        set_node(w, m, op, l.right, z2);
        set_node(w, n, ADV_CSG_UNION, L, m);
        return true;
    }
    default: ADV_ASSERT(!"no such rule"); return false;
    }
}

/* ---- pruning ---------------------------------------------------------------------------- */

typedef enum settled {
    SETTLED_SAME, /* n is an operator with both children kept; its box is current */
    SETTLED_LEAF, /* n is (now) a primitive or the empty set */
    SETTLED_LEFT, /* n now holds what its left child held */
    SETTLED_RIGHT /* n now holds what its right child held */
} settled;

static settled take_child(work* w, uint32_t n, uint32_t child, settled which)
{
    w->nodes[n] = w->nodes[child];
    w->boxes[n] = w->boxes[child];
    return is_leaf(w, n) ? SETTLED_LEAF : which;
}

/* Prune node n by its children's boxes (no-op without bounds), and fold the empty set in. */
static settled settle(work* w, uint32_t n)
{
    if (is_leaf(w, n))
        return SETTLED_LEAF;
    if (!w->boxes)
        return SETTLED_SAME;
    const adv_csg_node t = w->nodes[n];
    const adv_box3* bl = &w->boxes[t.left];
    const adv_box3* br = &w->boxes[t.right];
    switch (t.op) {
    case ADV_CSG_UNION:
        if (is_empty_set(w, t.left))
            return take_child(w, n, t.right, SETTLED_RIGHT);
        if (is_empty_set(w, t.right))
            return take_child(w, n, t.left, SETTLED_LEFT);
        break;
    case ADV_CSG_INTERSECT:
        if (!adv_box3_overlap(bl, br)) { /* rule 1: delete the intersection */
            w->nodes[n] =
                (adv_csg_node){ ADV_CSG_PRIMITIVE, EMPTY_SET, ADV_CSG_NONE, ADV_CSG_NONE };
            w->boxes[n] = adv_box3_empty();
            return SETTLED_LEAF;
        }
        break;
    case ADV_CSG_SUBTRACT:
        if (!adv_box3_overlap(bl, br)) /* rule 2: replace the subtraction by its left child */
            return take_child(w, n, t.left, SETTLED_LEFT);
        break;
    case ADV_CSG_PRIMITIVE: break;
    }
    w->boxes[n] = node_box(w, &t);
    return SETTLED_SAME;
}

/* ---- the procedure ---------------------------------------------------------------------- */

enum { ENTER, AFTER_LEFT, AFTER_RIGHT };

typedef struct frame {
    uint32_t node;
    uint8_t state;
} frame;

/* Prune and apply rules at n until none matches. false: n is done (a leaf now) or an error. */
static bool rewrite(work* w, uint32_t n)
{
    for (;;) {
        settled s = settle(w, n);
        if (s == SETTLED_LEAF)
            return false;
        if (s != SETTLED_SAME)
            continue; /* n holds a child's subtree now: start over on it */
        int k = match_rule(w, n);
        if (k == 0)
            return true;
        if (!apply_rule(w, n, k))
            return false;
    }
}

/* After normalize(t->left): whether the do-while loop ends. */
static bool loop_done(const work* w, uint32_t n)
{
    const adv_csg_node* t = &w->nodes[n];
    return t->op == ADV_CSG_UNION ||
           (is_leaf(w, t->right) && w->nodes[t->left].op != ADV_CSG_UNION);
}

static bool push_frame(adv__csg_stack* s, work* w, uint32_t node)
{
    frame* f = adv__csg_stack_push(s);
    if (!f) {
        set_error(w, ADV_ERR_OUT_OF_MEMORY);
        return false;
    }
    *f = (frame){ node, ENTER };
    return true;
}

static void normalize_at(work* w, uint32_t root)
{
    frame storage[64];
    adv__csg_stack s;
    adv__csg_stack_init(&s, sizeof(frame), storage, 64, w->allocator);
    push_frame(&s, w, root);
    while (s.count && w->error == ADV_OK) {
        frame* f = adv__csg_stack_top(&s);
        uint32_t n = f->node;
        if (f->state == ENTER) {
            if (!rewrite(w, n)) {
                adv__csg_stack_pop(&s);
                continue;
            }
            f->state = AFTER_LEFT;
            push_frame(&s, w, w->nodes[n].left);
        } else if (f->state == AFTER_LEFT) {
            settled st = settle(w, n);
            if (st == SETTLED_RIGHT) {
                f->state = ENTER; /* a union whose left child vanished: its right is new work */
            } else if (st != SETTLED_SAME) {
                adv__csg_stack_pop(&s); /* a leaf, or the normalized left child */
            } else if (loop_done(w, n)) {
                f->state = AFTER_RIGHT;
                push_frame(&s, w, w->nodes[n].right);
            } else {
                f->state = ENTER;
            }
        } else {
            settle(w, n); /* both children are normal: whatever n becomes is too */
            adv__csg_stack_pop(&s);
        }
    }
    adv__csg_stack_free(&s);
}

adv_result adv_csg_normalize(adv_csg_tree* t, const adv_box3* primitive_bounds)
{
    ADV_ASSERT(t);
    if (t->root == ADV_CSG_NONE)
        return ADV_OK;
    ADV_ASSERT(t->root < t->count);
    work w = { .primitive_bounds = primitive_bounds, .allocator = t->allocator };
    uint32_t root = copy_subtree(&w, &t->nodes, t->root);
    if (root != ADV_CSG_NONE)
        normalize_at(&w, root);
    /* Compact what is reachable into the result: children before parents. */
    work out = { .allocator = t->allocator };
    uint32_t out_root = ADV_CSG_NONE;
    if (w.error == ADV_OK && !is_empty_set(&w, root)) {
        out_root = copy_subtree(&out, &w.nodes, root);
        w.error = out.error;
    }
    size_t work_count = w.count;
    adv_result r = w.error;
    work_free(&w);
    if (r != ADV_OK) {
        work_free(&out);
        if (r == ADV_ERR_LIMIT)
            adv_logf(ADV_LOG_ERROR, "CSG tree: normal form exceeds %u nodes",
                     (unsigned)ADV_CSG_MAX_NODES);
        else
            adv_logf(ADV_LOG_ERROR, "CSG tree: out of memory normalizing (%zu nodes so far)",
                     work_count);
        return r;
    }
    adv_free(t->allocator, t->nodes);
    t->nodes = out.nodes;
    t->count = out.count;
    t->capacity = out.capacity;
    t->root = out_root;
    return ADV_OK;
}

/* ---- normal form ------------------------------------------------------------------------ */

/* Locally: every reachable intersection and subtraction has a primitive on the right and no
 * union on the left; by induction down the left chains, that is the normal form. */
bool adv_csg_is_normal(const adv_csg_tree* t)
{
    ADV_ASSERT(t);
    if (t->root == ADV_CSG_NONE)
        return true;
    uint32_t storage[64];
    adv__csg_stack s;
    adv__csg_stack_init(&s, sizeof(uint32_t), storage, 64, t->allocator);
    *(uint32_t*)adv__csg_stack_push_or_die(&s) = t->root;
    bool normal = true;
    while (s.count && normal) {
        uint32_t i = *(uint32_t*)adv__csg_stack_top(&s);
        adv__csg_stack_pop(&s);
        ADV_ASSERT(i < t->count);
        const adv_csg_node* n = &t->nodes[i];
        if (n->op == ADV_CSG_PRIMITIVE) {
            normal = n->primitive != ADV_CSG_NONE;
            continue;
        }
        ADV_ASSERT(n->left < t->count && n->right < t->count);
        if (n->op != ADV_CSG_UNION)
            normal =
                t->nodes[n->right].op == ADV_CSG_PRIMITIVE && t->nodes[n->left].op != ADV_CSG_UNION;
        *(uint32_t*)adv__csg_stack_push_or_die(&s) = n->left;
        *(uint32_t*)adv__csg_stack_push_or_die(&s) = n->right;
    }
    adv__csg_stack_free(&s);
    return normal;
}
