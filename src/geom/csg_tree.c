/* advgl_geom: CSG trees -- storage, builders, text, point classification and bounds (see
 * advgl/csg.h), and the helpers the other CSG files share (csg_internal.h). Every walk uses
 * an explicit stack: trees may be hundreds of thousands of levels deep. */
#include "csg_internal.h"

#include <stdio.h>
#include <string.h>

/* ---- shared helpers --------------------------------------------------------------------- */

bool adv__csg_reserve(const adv_allocator* a, void** array, size_t* capacity, size_t need,
                      size_t elem, size_t max)
{
    if (need <= *capacity)
        return true;
    if (need > max)
        return false;
    size_t cap = *capacity ? *capacity : 16;
    while (cap < need)
        cap = cap > max / 2 ? max : cap * 2;
    size_t bytes;
    if (!adv_size_mul(&bytes, cap, elem))
        return false;
    void* p = adv_alloc(a, bytes);
    if (!p)
        return false;
    if (*array && *capacity)
        memcpy(p, *array, *capacity * elem);
    adv_free(a, *array);
    *array = p;
    *capacity = cap;
    return true;
}

void adv__csg_stack_init(adv__csg_stack* s, size_t elem, void* storage, size_t storage_count,
                         const adv_allocator* allocator)
{
    *s = (adv__csg_stack){ .data = storage,
                           .capacity = storage_count,
                           .elem = elem,
                           .storage = storage,
                           .allocator = allocator };
}

void adv__csg_stack_free(adv__csg_stack* s)
{
    if (s->data != s->storage)
        adv_free(s->allocator, s->data);
    s->data = s->storage;
    s->count = 0;
}

void* adv__csg_stack_push(adv__csg_stack* s)
{
    if (s->count == s->capacity) {
        size_t cap = s->capacity * 2 + 64, bytes;
        if (!adv_size_mul(&bytes, cap, s->elem))
            return NULL;
        unsigned char* p = adv_alloc(s->allocator, bytes);
        if (!p)
            return NULL;
        if (s->count)
            memcpy(p, s->data, s->count * s->elem);
        if (s->data != s->storage)
            adv_free(s->allocator, s->data);
        s->data = p;
        s->capacity = cap;
    }
    return s->data + s->count++ * s->elem;
}

void* adv__csg_stack_push_or_die(adv__csg_stack* s)
{
    void* p = adv__csg_stack_push(s);
    if (!p)
        adv_logf(ADV_LOG_ERROR, "CSG tree walk: out of memory for a stack of %zu levels",
                 s->count + 1);
    ADV_ASSERT(p != NULL);
    return p;
}

void adv__csg_put(adv__csg_text* w, const char* s)
{
    size_t n = strlen(s);
    if (w->size && w->len < w->size - 1) {
        size_t room = w->size - 1 - w->len;
        memcpy(w->buf + w->len, s, n < room ? n : room);
    }
    w->len += n;
}

void adv__csg_put_name(adv__csg_text* w, const char* const* names, uint32_t primitive)
{
    if (names) {
        adv__csg_put(w, names[primitive]);
        return;
    }
    char tmp[16];
    snprintf(tmp, sizeof tmp, "p%u", (unsigned)primitive);
    adv__csg_put(w, tmp);
}

size_t adv__csg_text_end(adv__csg_text* w)
{
    if (w->size)
        w->buf[w->len < w->size - 1 ? w->len : w->size - 1] = '\0';
    return w->len;
}

/* ---- storage and builders --------------------------------------------------------------- */

void adv_csg_tree_init(adv_csg_tree* t, const adv_allocator* allocator)
{
    ADV_ASSERT(t);
    *t = (adv_csg_tree){ .root = ADV_CSG_NONE, .allocator = allocator };
}

void adv_csg_tree_deinit(adv_csg_tree* t)
{
    if (!t)
        return;
    adv_free(t->allocator, t->nodes);
    adv_csg_tree_init(t, t->allocator);
}

adv_result adv_csg_tree_copy(adv_csg_tree* dst, const adv_csg_tree* src)
{
    ADV_ASSERT(dst && src && dst != src);
    adv_csg_tree_init(dst, src->allocator);
    if (src->count && !adv__csg_reserve(dst->allocator, (void**)&dst->nodes, &dst->capacity,
                                        src->count, sizeof *dst->nodes, ADV_CSG_MAX_NODES)) {
        adv_logf(ADV_LOG_ERROR, "CSG tree: out of memory copying %zu nodes", src->count);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    if (src->count)
        memcpy(dst->nodes, src->nodes, src->count * sizeof *src->nodes);
    dst->count = src->count;
    dst->root = src->root;
    return ADV_OK;
}

static uint32_t add_node(adv_csg_tree* t, adv_csg_node n)
{
    if (!adv__csg_reserve(t->allocator, (void**)&t->nodes, &t->capacity, t->count + 1,
                          sizeof *t->nodes, ADV_CSG_MAX_NODES))
        return ADV_CSG_NONE;
    t->nodes[t->count] = n;
    return (uint32_t)t->count++;
}

uint32_t adv_csg_add_primitive(adv_csg_tree* t, uint32_t primitive)
{
    ADV_ASSERT(t && primitive != ADV_CSG_NONE);
    return add_node(t, (adv_csg_node){ ADV_CSG_PRIMITIVE, primitive, ADV_CSG_NONE, ADV_CSG_NONE });
}

uint32_t adv_csg_add_op(adv_csg_tree* t, adv_csg_op op, uint32_t left, uint32_t right)
{
    ADV_ASSERT(t && op >= ADV_CSG_UNION && op <= ADV_CSG_SUBTRACT);
    ADV_ASSERT(left < t->count && right < t->count);
    return add_node(t, (adv_csg_node){ op, 0, left, right });
}

static const adv_csg_node* node_at(const adv_csg_tree* t, uint32_t n)
{
    ADV_ASSERT(n < t->count);
    return &t->nodes[n];
}

/* ---- text ------------------------------------------------------------------------------- */

typedef struct format_frame {
    uint32_t node;
    uint8_t phase; /* 0: open, 1: between the children, 2: close */
    bool paren;
} format_frame;

static const char* op_text(adv_csg_op op)
{
    return op == ADV_CSG_UNION ? " | " : op == ADV_CSG_INTERSECT ? " & " : " - ";
}

static void push_format(adv__csg_stack* s, uint32_t node, bool paren)
{
    format_frame* f = adv__csg_stack_push_or_die(s);
    *f = (format_frame){ node, 0, paren };
}

size_t adv_csg_tree_format(const adv_csg_tree* t, const char* const* names, char* buf, size_t size)
{
    ADV_ASSERT(t && (buf || size == 0));
    adv__csg_text w = { buf, size, 0 };
    format_frame storage[64];
    adv__csg_stack s;
    adv__csg_stack_init(&s, sizeof(format_frame), storage, 64, t->allocator);
    if (t->root != ADV_CSG_NONE)
        push_format(&s, t->root, false);
    while (s.count) {
        format_frame* f = adv__csg_stack_top(&s);
        const adv_csg_node* n = node_at(t, f->node);
        if (n->op == ADV_CSG_PRIMITIVE) {
            adv__csg_put_name(&w, names, n->primitive);
            adv__csg_stack_pop(&s);
        } else if (f->phase == 0) {
            if (f->paren)
                adv__csg_put(&w, "(");
            f->phase = 1;
            push_format(&s, n->left, true);
        } else if (f->phase == 1) {
            adv__csg_put(&w, op_text(n->op));
            f->phase = 2;
            push_format(&s, n->right, true);
        } else {
            if (f->paren)
                adv__csg_put(&w, ")");
            adv__csg_stack_pop(&s);
        }
    }
    adv__csg_stack_free(&s);
    return adv__csg_text_end(&w);
}

/* ---- classification --------------------------------------------------------------------- */

typedef struct classify_frame {
    uint32_t node;
    bool right_pending; /* the left child is done; its value decided that the right is needed */
} classify_frame;

static void push_classify(adv__csg_stack* s, uint32_t node)
{
    classify_frame* f = adv__csg_stack_push_or_die(s);
    *f = (classify_frame){ node, false };
}

/* Post-order with short circuits: after the left child, a union that is already true, or an
 * intersection or subtraction that is already false, is decided; otherwise the node's value
 * is its right child's (negated for a subtraction). */
bool adv_csg_classify(const adv_csg_tree* t, const bool* inside)
{
    ADV_ASSERT(t && inside);
    if (t->root == ADV_CSG_NONE)
        return false;
    classify_frame storage[64];
    adv__csg_stack s;
    adv__csg_stack_init(&s, sizeof(classify_frame), storage, 64, t->allocator);
    push_classify(&s, t->root);
    bool value = false;
    bool descend = true; /* the top frame has not been started */
    while (s.count) {
        classify_frame* f = adv__csg_stack_top(&s);
        const adv_csg_node* n = node_at(t, f->node);
        if (n->op == ADV_CSG_PRIMITIVE) {
            value = inside[n->primitive];
            adv__csg_stack_pop(&s);
            descend = false;
        } else if (descend) {
            push_classify(&s, n->left);
        } else if (!f->right_pending) {
            bool decided = n->op == ADV_CSG_UNION ? value : !value;
            if (decided) {
                adv__csg_stack_pop(&s); /* value stays: true for a union, false otherwise */
            } else {
                f->right_pending = true;
                push_classify(&s, n->right);
                descend = true;
            }
        } else {
            if (n->op == ADV_CSG_SUBTRACT)
                value = !value;
            adv__csg_stack_pop(&s);
        }
    }
    adv__csg_stack_free(&s);
    return value;
}

/* ---- bounds ----------------------------------------------------------------------------- */

typedef struct bounds_frame {
    uint32_t node;
    uint8_t phase; /* 0: start, 1: left done, 2: right done */
    adv_box3 left;
} bounds_frame;

static void push_bounds(adv__csg_stack* s, uint32_t node)
{
    bounds_frame* f = adv__csg_stack_push_or_die(s);
    f->node = node;
    f->phase = 0;
}

static adv_box3 primitive_box(const adv_box3* primitive_bounds, uint32_t p)
{
    adv_box3 b = primitive_bounds[p];
    return adv_box3_is_empty(&b) ? adv_box3_empty() : b;
}

/* findBounds: union -> union of the children's, intersection -> their intersection,
 * subtraction -> the left child's (the right is not visited). */
adv_box3 adv_csg_node_bounds(const adv_csg_tree* t, uint32_t node, const adv_box3* primitive_bounds)
{
    ADV_ASSERT(t && primitive_bounds);
    if (node == ADV_CSG_NONE)
        return adv_box3_empty();
    bounds_frame storage[32];
    adv__csg_stack s;
    adv__csg_stack_init(&s, sizeof(bounds_frame), storage, 32, t->allocator);
    push_bounds(&s, node);
    adv_box3 value = adv_box3_empty();
    while (s.count) {
        bounds_frame* f = adv__csg_stack_top(&s);
        const adv_csg_node* n = node_at(t, f->node);
        if (n->op == ADV_CSG_PRIMITIVE) {
            value = primitive_box(primitive_bounds, n->primitive);
            adv__csg_stack_pop(&s);
        } else if (f->phase == 0) {
            f->phase = 1;
            push_bounds(&s, n->left);
        } else if (f->phase == 1 && n->op != ADV_CSG_SUBTRACT) {
            f->left = value;
            f->phase = 2;
            push_bounds(&s, n->right);
        } else {
            if (n->op == ADV_CSG_UNION)
                value = adv_box3_union(&f->left, &value);
            else if (n->op == ADV_CSG_INTERSECT)
                value = adv__box3_meet(&f->left, &value);
            adv__csg_stack_pop(&s);
        }
    }
    adv__csg_stack_free(&s);
    return value;
}
