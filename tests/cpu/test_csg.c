/* advgl_geom CSG trees (course 3.6): the parser (precedence, every error with its column,
 * limits), the nine production rules one by one, normalization, pruning and sums of products
 * checked against the original tree on every membership over thousands of random trees, the
 * course's Figure 13/14 example, redundant terms, partial products with pruning, mesh
 * convexity, and allocation failure at every allocation in turn. */
#include "advgl_test.h"

#include <advgl/csg.h>
#include <advgl/shapes.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- helpers ----------------------------------------------------------------------------- */

static const char* const abc[] = { "a", "b", "c", "d", "e", "f", "g", "h" };
static const char* const course_names[] = { "A", "B", "C", "D", "E", "F", "G", "H" };

static uint64_t rng_state;

static uint32_t rnd(void)
{
    uint64_t z = (rng_state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return (uint32_t)((z ^ (z >> 31)) >> 16);
}

static float rnd_float(float lo, float hi)
{
    return lo + (hi - lo) * (float)(rnd() % 100000) / 100000.0f;
}

static void setup_log(void)
{
    adv_test_log_capture();
    adv_test_log_clear();
}

/* Parse with the names a..h; fails the test on error. */
static void parse_ok(adv_csg_tree* t, const char* expr, const char* const* names)
{
    adv_result r = adv_csg_parse(t, expr, names, 8, "test", NULL);
    if (r != ADV_OK)
        fail_msg("'%s' did not parse: %s", expr, adv_result_string(r));
}

/* The formatted tree (static buffer). */
static const char* tree_text(const adv_csg_tree* t, const char* const* names)
{
    static char buf[4096];
    size_t n = adv_csg_tree_format(t, names, buf, sizeof buf);
    assert_true(n < sizeof buf);
    assert_int_equal(strlen(buf), n);
    return buf;
}

static const char* sop_text(const adv_csg_sop* s, const char* const* names)
{
    static char buf[4096];
    size_t n = adv_csg_sop_format(s, names, buf, sizeof buf);
    assert_true(n < sizeof buf);
    return buf;
}

/* parse -> normalize -> sop, as text. */
static const char* sop_of(const char* expr, const char* const* names)
{
    adv_csg_tree t;
    parse_ok(&t, expr, names);
    assert_int_equal(adv_csg_normalize(&t, NULL), ADV_OK);
    assert_true(adv_csg_is_normal(&t));
    adv_csg_sop s;
    assert_int_equal(adv_csg_sop_from_tree(&s, &t, NULL), ADV_OK);
    const char* text = sop_text(&s, names);
    adv_csg_sop_deinit(&s);
    adv_csg_tree_deinit(&t);
    return text;
}

static void memberships(uint32_t bits, bool* inside, int n)
{
    for (int i = 0; i < n; i++)
        inside[i] = (bits >> i) & 1u;
}

/* A random tree of `leaves` leaves over `prims` primitives, every op equally likely. */
static uint32_t random_tree(adv_csg_tree* t, int leaves, int prims)
{
    if (leaves == 1)
        return adv_csg_add_primitive(t, rnd() % (uint32_t)prims);
    int left = 1 + (int)(rnd() % (uint32_t)(leaves - 1));
    uint32_t l = random_tree(t, left, prims);
    uint32_t r = random_tree(t, leaves - left, prims);
    return adv_csg_add_op(t, (adv_csg_op)(1 + rnd() % 3), l, r);
}

static void make_random_tree(adv_csg_tree* t, int max_leaves, int prims)
{
    adv_csg_tree_init(t, NULL);
    t->root = random_tree(t, 1 + (int)(rnd() % (uint32_t)max_leaves), prims);
    assert_int_not_equal(t->root, ADV_CSG_NONE);
}

/* Every product: first term plain, no primitive twice, no product repeated as a set. */
static void check_sop_shape(const adv_csg_sop* s)
{
    for (size_t p = 0; p < s->product_count; p++) {
        const adv_csg_product* pr = &s->products[p];
        assert_true(pr->count > 0 && pr->first + pr->count <= s->term_count);
        assert_false(s->terms[pr->first].complement);
        for (size_t i = 0; i < pr->count; i++)
            for (size_t j = i + 1; j < pr->count; j++)
                assert_int_not_equal(s->terms[pr->first + i].primitive,
                                     s->terms[pr->first + j].primitive);
        for (size_t q = 0; q < p; q++) {
            const adv_csg_product* o = &s->products[q];
            if (o->count != pr->count)
                continue;
            size_t matched = 0;
            for (size_t i = 0; i < pr->count; i++)
                for (size_t j = 0; j < o->count; j++)
                    matched +=
                        s->terms[pr->first + i].primitive == s->terms[o->first + j].primitive &&
                        s->terms[pr->first + i].complement == s->terms[o->first + j].complement;
            if (matched == pr->count)
                fail_msg("products %zu and %zu of '%s' are the same", q, p, sop_text(s, abc));
        }
    }
}

static bool in_box(const adv_box3* b, const float p[3])
{
    for (int k = 0; k < 3; k++)
        if (p[k] < b->min[k] || p[k] > b->max[k])
            return false;
    return true;
}

static adv_box3 box(float x0, float y0, float z0, float x1, float y1, float z1)
{
    return (adv_box3){ { x0, y0, z0 }, { x1, y1, z1 } };
}

static adv_box3 cube(float lo, float hi) { return box(lo, lo, lo, hi, hi, hi); }

static void assert_box_equal(const adv_box3* a, const adv_box3* b)
{
    for (int k = 0; k < 3; k++) {
        assert_float_equal(a->min[k], b->min[k], 0.0f);
        assert_float_equal(a->max[k], b->max[k], 0.0f);
    }
}

/* ---- parser ------------------------------------------------------------------------------ */

static void test_parse_precedence(void** st)
{
    (void)st;
    static const char* const cases[][2] = {
        { "a | b & c - d - e", "a | (b & ((c - d) - e))" },
        { "a - b - c", "(a - b) - c" },
        { "a & b | c & d", "(a & b) | (c & d)" },
        { "a | b | c", "(a | b) | c" },
        { "a - b & c", "(a - b) & c" },
        { "a & b - c", "a & (b - c)" },
        { "(a | b) & c", "(a | b) & c" },
        { "a-(b-c)", "a - (b - c)" },
        { " \t\na\r\n|\tb ", "a | b" },
        { "((a))", "a" },
        { "h", "h" },
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        adv_csg_tree t;
        parse_ok(&t, cases[i][0], abc);
        assert_string_equal(tree_text(&t, abc), cases[i][1]);
        adv_csg_tree_deinit(&t);
    }

    /* snprintf-like: the whole length, at most size bytes written, always terminated. */
    adv_csg_tree t;
    parse_ok(&t, "a | b & c - d - e", abc);
    char small[6];
    memset(small, 'x', sizeof small);
    assert_int_equal(adv_csg_tree_format(&t, abc, small, sizeof small), 23);
    assert_string_equal(small, "a | (");
    assert_int_equal(adv_csg_tree_format(&t, abc, NULL, 0), 23);
    assert_string_equal(tree_text(&t, NULL), "p0 | (p1 & ((p2 - p3) - p4))");
    /* The nodes: leaves in order, each op after its children. */
    assert_int_equal(t.count, 9);
    assert_int_equal(t.nodes[t.root].op, ADV_CSG_UNION);
    assert_int_equal(t.nodes[t.nodes[t.root].left].primitive, 0);
    adv_csg_tree_deinit(&t);
    assert_null(t.nodes);
    assert_int_equal(t.root, ADV_CSG_NONE);
    assert_string_equal(tree_text(&t, abc), "");
    adv_csg_tree_deinit(&t); /* twice is fine */
}

typedef struct parse_error_case {
    const char* expr;
    adv_result code;
    const char* message; /* after "test: " */
} parse_error_case;

static void check_parse_error(const char* expr, const char* label, adv_result code,
                              const char* message)
{
    adv_test_log_clear();
    adv_csg_tree t;
    adv_result r = adv_csg_parse(&t, expr, abc, 3, label, NULL);
    if (r != code)
        fail_msg("'%s': %s, expected %s", expr, adv_result_string(r), adv_result_string(code));
    if (!adv_test_log_contains(message))
        fail_msg("'%s': no message '%s'", expr, message);
    assert_int_equal(adv_test_log_error_count(), 1);
    assert_int_equal(t.root, ADV_CSG_NONE);
    assert_int_equal(t.count, 0);
    assert_null(t.nodes);
}

static void test_parse_errors(void** st)
{
    (void)st;
    setup_log();
    static const parse_error_case cases[] = {
        { "", ADV_ERR_FORMAT,
          "test: column 1: expected a primitive name or '(' but found end of expression" },
        { "   ", ADV_ERR_FORMAT,
          "test: column 4: expected a primitive name or '(' but found end of expression" },
        { ")", ADV_ERR_FORMAT, "test: column 1: expected a primitive name or '(' but found ')'" },
        { "(())", ADV_ERR_FORMAT,
          "test: column 3: expected a primitive name or '(' but found ')'" },
        { "a--b", ADV_ERR_FORMAT,
          "test: column 3: expected a primitive name or '(' but found '-'" },
        { "a&&b", ADV_ERR_FORMAT,
          "test: column 3: expected a primitive name or '(' but found '&'" },
        { "| a", ADV_ERR_FORMAT, "test: column 1: expected a primitive name or '(' but found '|'" },
        { "a |", ADV_ERR_FORMAT,
          "test: column 4: expected a primitive name or '(' but found end of expression" },
        { "1a", ADV_ERR_FORMAT, "test: column 1: expected a primitive name or '(' but found '1'" },
        { "a - \x01", ADV_ERR_FORMAT,
          "test: column 5: expected a primitive name or '(' but found byte 0x01" },
        { "(a", ADV_ERR_FORMAT,
          "test: column 3: expected ')' to close the '(' at column 1 but found end of expression" },
        { "a | (b & c", ADV_ERR_FORMAT,
          "test: column 11: expected ')' to close the '(' at column 5 but found end of "
          "expression" },
        { "(a b)", ADV_ERR_FORMAT,
          "test: column 4: expected ')' to close the '(' at column 1 but found 'b'" },
        { "a)", ADV_ERR_FORMAT, "test: column 2: unexpected ')' after a complete expression" },
        { "a b", ADV_ERR_FORMAT, "test: column 3: unexpected 'b' after a complete expression" },
        { "a # b", ADV_ERR_FORMAT, "test: column 3: unexpected '#' after a complete expression" },
        { "a \xc3\xa9", ADV_ERR_FORMAT,
          "test: column 3: unexpected byte 0xC3 after a complete expression" },
        { "foo", ADV_ERR_FORMAT, "test: column 1: unknown primitive 'foo' (primitives: a, b, c)" },
        { "a | x1.y", ADV_ERR_FORMAT,
          "test: column 5: unknown primitive 'x1.y' (primitives: a, b, c)" },
        { "a & d", ADV_ERR_FORMAT, "test: column 5: unknown primitive 'd' (primitives: a, b, c)" },
        { "ab", ADV_ERR_FORMAT, "test: column 1: unknown primitive 'ab' (primitives: a, b, c)" },
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        check_parse_error(cases[i].expr, "test", cases[i].code, cases[i].message);

    /* No label: a default one. A long name is quoted shortened. */
    check_parse_error(")", NULL, ADV_ERR_FORMAT, "CSG expression: column 1: expected");
    char long_name[400];
    memset(long_name, 'q', sizeof long_name - 1);
    long_name[sizeof long_name - 1] = '\0';
    check_parse_error(
        long_name, "test", ADV_ERR_FORMAT,
        "test: column 1: unknown primitive 'qqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqqq...'");
    /* No names at all. */
    adv_test_log_clear();
    adv_csg_tree t;
    assert_int_equal(adv_csg_parse(&t, "a", NULL, 0, "none", NULL), ADV_ERR_FORMAT);
    assert_true(adv_test_log_contains("none: column 1: unknown primitive 'a' (primitives: none)"));
    adv_test_log_clear();
}

static char* repeat(const char* head, const char* unit, size_t n, const char* tail)
{
    size_t hl = strlen(head), ul = strlen(unit), tl = strlen(tail);
    char* s = malloc(hl + ul * n + tl + 1);
    assert_non_null(s);
    memcpy(s, head, hl);
    for (size_t i = 0; i < n; i++)
        memcpy(s + hl + i * ul, unit, ul);
    memcpy(s + hl + ul * n, tail, tl + 1);
    return s;
}

static char* nested(size_t depth)
{
    char* open = repeat("", "(", depth, "a");
    char* all = repeat(open, ")", depth, "");
    free(open);
    return all;
}

static void test_parse_limits(void** st)
{
    (void)st;
    setup_log();
    adv_csg_tree t;
    char* s = nested(1000);
    parse_ok(&t, s, abc);
    assert_string_equal(tree_text(&t, abc), "a");
    adv_csg_tree_deinit(&t);
    free(s);

    s = nested(1001);
    check_parse_error(s, "test", ADV_ERR_LIMIT,
                      "test: column 1001: parentheses nested deeper than 1000");
    free(s);
    s = nested(5000);
    check_parse_error(s, "test", ADV_ERR_LIMIT,
                      "test: column 1001: parentheses nested deeper than 1000");
    free(s);

    /* 1 MiB is allowed, one byte more is not. */
    s = repeat("a", " ", (1u << 20) - 1, "");
    parse_ok(&t, s, abc);
    adv_csg_tree_deinit(&t);
    free(s);
    s = repeat("a", " ", 1u << 20, "");
    check_parse_error(s, "test", ADV_ERR_LIMIT,
                      "test: the expression is longer than 1048576 bytes");
    free(s);
    adv_test_log_clear();
}

/* Hundreds of thousands of levels: every walk is iterative. */
static void test_deep_trees(void** st)
{
    (void)st;
    setup_log();
    static const char* const chains[][2] = {
        { "-b", "a - b" }, /* a - b - b - ... : one product, b kept once */
        { "|a", "a" },     /* a | a | ... : duplicates */
        { "&a", "a" },
    };
    for (size_t c = 0; c < 3; c++) {
        size_t n = ((1u << 20) - 1) / 2; /* the whole expression is just under 1 MiB */
        char* s = repeat("a", chains[c][0], n, "");
        adv_csg_tree t;
        parse_ok(&t, s, abc);
        assert_int_equal(t.count, 2 * n + 1);
        bool in[8] = { true, false };
        assert_true(adv_csg_classify(&t, in));
        in[1] = true;
        assert_int_equal(adv_csg_classify(&t, in), c != 0);
        /* "((a - b) - b) ...": n operators of 4 characters, n - 1 pairs of parentheses. */
        assert_int_equal(adv_csg_tree_format(&t, abc, NULL, 0), 6 * n - 1);
        adv_box3 boxes[8];
        for (int i = 0; i < 8; i++)
            boxes[i] = cube((float)i, (float)i + 1.5f);
        adv_box3 b = adv_csg_node_bounds(&t, t.root, boxes);
        adv_box3 a_box = cube(0, 1.5f);
        assert_box_equal(&b, &a_box);
        assert_true(adv_csg_is_normal(&t));
        assert_int_equal(adv_csg_normalize(&t, NULL), ADV_OK);
        assert_true(adv_csg_is_normal(&t));
        adv_csg_sop sop;
        assert_int_equal(adv_csg_sop_from_tree(&sop, &t, NULL), ADV_OK);
        assert_string_equal(sop_text(&sop, abc), chains[c][1]);
        adv_csg_sop_deinit(&sop);
        adv_csg_tree_deinit(&t);
        free(s);
    }

    /* A right-deep chain of 2000 alternating operators, built by hand. */
    adv_csg_tree t;
    adv_csg_tree_init(&t, NULL);
    uint32_t node = adv_csg_add_primitive(&t, 0);
    rng_state = 7;
    for (int i = 0; i < 2000; i++) { /* the normal form grows quadratically */
        uint32_t leaf = adv_csg_add_primitive(&t, rnd() % 6);
        node = adv_csg_add_op(&t, (adv_csg_op)(1 + i % 3), leaf, node);
    }
    t.root = node;
    adv_csg_tree original;
    assert_int_equal(adv_csg_tree_copy(&original, &t), ADV_OK);
    assert_int_equal(adv_csg_normalize(&t, NULL), ADV_OK);
    assert_true(adv_csg_is_normal(&t));
    adv_csg_sop sop;
    assert_int_equal(adv_csg_sop_from_tree(&sop, &t, NULL), ADV_OK);
    for (uint32_t bits = 0; bits < 64; bits++) {
        bool in[6];
        memberships(bits, in, 6);
        assert_int_equal(adv_csg_classify(&t, in), adv_csg_classify(&original, in));
        assert_int_equal(adv_csg_sop_classify(&sop, in), adv_csg_classify(&original, in));
    }
    adv_csg_sop_deinit(&sop);
    adv_csg_tree_deinit(&t);
    adv_csg_tree_deinit(&original);
}

static void test_parse_names(void** st)
{
    (void)st;
    static const char* const names[] = { "obj_1", "obj_1.part2", "_x", "B2.c_3", "a" };
    adv_csg_tree t;
    assert_int_equal(
        adv_csg_parse(&t, "obj_1.part2 & _x | B2.c_3 - obj_1 - a", names, 5, "n", NULL), ADV_OK);
    assert_string_equal(tree_text(&t, names), "(obj_1.part2 & _x) | ((B2.c_3 - obj_1) - a)");
    const adv_csg_node* u = &t.nodes[t.root];
    const adv_csg_node* i = &t.nodes[u->left];
    assert_int_equal(t.nodes[i->left].primitive, 1);
    assert_int_equal(t.nodes[i->right].primitive, 2);
    adv_csg_tree_deinit(&t);
    /* The first of repeated names wins. */
    static const char* const twice[] = { "x", "x" };
    assert_int_equal(adv_csg_parse(&t, "x", twice, 2, "n", NULL), ADV_OK);
    assert_int_equal(t.nodes[t.root].primitive, 0);
    adv_csg_tree_deinit(&t);
}

/* ---- trees ------------------------------------------------------------------------------- */

static void test_builders_and_bounds(void** st)
{
    (void)st;
    adv_test_counting c = { 0 };
    adv_allocator a = adv_test_counting_allocator(&c);
    adv_csg_tree t;
    adv_csg_tree_init(&t, &a);
    assert_int_equal(t.root, ADV_CSG_NONE);
    uint32_t p0 = adv_csg_add_primitive(&t, 0), p1 = adv_csg_add_primitive(&t, 1);
    uint32_t p2 = adv_csg_add_primitive(&t, 2);
    uint32_t u = adv_csg_add_op(&t, ADV_CSG_UNION, p0, p1);
    uint32_t i = adv_csg_add_op(&t, ADV_CSG_INTERSECT, u, p2);
    uint32_t s = adv_csg_add_op(&t, ADV_CSG_SUBTRACT, i, p0);
    assert_int_equal(s, 5);
    assert_int_equal(t.root, ADV_CSG_NONE); /* builders leave the root alone */
    t.root = s;
    assert_string_equal(tree_text(&t, abc), "((a | b) & c) - a");
    adv_csg_tree copy;
    assert_int_equal(adv_csg_tree_copy(&copy, &t), ADV_OK);
    assert_ptr_equal(copy.allocator, &a);
    assert_string_equal(tree_text(&copy, abc), "((a | b) & c) - a");

    /* findBounds. */
    adv_box3 boxes[3] = { cube(0, 1), cube(2, 3), box(0.5f, 0.5f, 0.5f, 2.5f, 2.5f, 2.5f) };
    adv_box3 e = box(0.5f, 0.5f, 0.5f, 2.5f, 2.5f, 2.5f);
    adv_box3 b = adv_csg_node_bounds(&t, u, boxes);
    adv_box3 want = cube(0, 3);
    assert_box_equal(&b, &want);
    b = adv_csg_node_bounds(&t, i, boxes);
    assert_box_equal(&b, &e);
    b = adv_csg_node_bounds(&t, s, boxes); /* a subtraction has its left child's box */
    assert_box_equal(&b, &e);
    b = adv_csg_node_bounds(&t, ADV_CSG_NONE, boxes);
    assert_true(adv_box3_is_empty(&b));
    /* Disjoint: the intersection is empty, and a union with it is its other child's. */
    uint32_t d = adv_csg_add_op(&t, ADV_CSG_INTERSECT, p0, p1);
    uint32_t du = adv_csg_add_op(&t, ADV_CSG_UNION, d, p2);
    b = adv_csg_node_bounds(&t, d, boxes);
    assert_true(adv_box3_is_empty(&b));
    b = adv_csg_node_bounds(&t, du, boxes);
    assert_box_equal(&b, &boxes[2]);

    bool in[3] = { true, false, true };
    assert_false(adv_csg_classify(&t, in)); /* ((a | b) & c) - a with a: out */
    in[0] = false;
    in[1] = true;
    assert_true(adv_csg_classify(&t, in));
    adv_csg_tree empty;
    adv_csg_tree_init(&empty, NULL);
    assert_false(adv_csg_classify(&empty, in));
    assert_true(adv_csg_is_normal(&empty));

    /* A shared node (p0 is used twice, du's children are shared with u's): normalization
     * works on a copy that is a proper tree, so the rewrites of one use leave the other. */
    t.root = adv_csg_add_op(&t, ADV_CSG_INTERSECT, adv_csg_add_op(&t, ADV_CSG_UNION, s, du), u);
    adv_csg_tree dag;
    assert_int_equal(adv_csg_tree_copy(&dag, &t), ADV_OK);
    assert_int_equal(adv_csg_normalize(&dag, NULL), ADV_OK);
    assert_true(adv_csg_is_normal(&dag));
    for (uint32_t bits = 0; bits < 8; bits++) {
        memberships(bits, in, 3);
        assert_int_equal(adv_csg_classify(&dag, in), adv_csg_classify(&t, in));
    }
    adv_csg_tree_deinit(&dag);

    adv_csg_tree_deinit(&t);
    adv_csg_tree_deinit(&copy);
    assert_true(c.allocs > 0);
    assert_int_equal(c.allocs, c.frees);
}

static void test_is_normal(void** st)
{
    (void)st;
    static const struct {
        const char* expr;
        bool normal;
    } cases[] = {
        { "((a & b) - c) | (((d & e) & g) - f) | h", true },
        { "a", true },
        { "a - b - c & d", true },
        { "(a - b) & c", true }, /* rule 7 still applies, but it is normal */
        { "a & (b | c)", false },
        { "(a | b) - c", false },
        { "a - (b - c)", false },
        { "a & (b & c)", false },
        { "(a | b) | (c & (d - e))", false },
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        adv_csg_tree t;
        parse_ok(&t, cases[i].expr, abc);
        if (adv_csg_is_normal(&t) != cases[i].normal)
            fail_msg("'%s' is_normal should be %d", cases[i].expr, cases[i].normal);
        adv_csg_tree_deinit(&t);
    }
}

/* ---- normalization ----------------------------------------------------------------------- */

static void test_rules(void** st)
{
    (void)st;
    static const char* const cases[][2] = {
        { "a - (b | c)", "(a - b) - c" },       /* 1 */
        { "a & (b | c)", "(a & b) | (a & c)" }, /* 2 */
        { "a - (b & c)", "(a - b) | (a - c)" }, /* 3 */
        { "a & (b & c)", "(a & b) & c" },       /* 4 */
        { "a - (b - c)", "(a - b) | (a & c)" }, /* 5 */
        { "a & (b - c)", "(a & b) - c" },       /* 6 */
        { "(a - b) & c", "(a & c) - b" },       /* 7 */
        { "(a | b) - c", "(a - c) | (b - c)" }, /* 8 */
        { "(a | b) & c", "(a & c) | (b & c)" }, /* 9 */
        /* A subtree used twice is copied, and each copy is normalized on its own. */
        { "(a | b) & (c | d)", "((a & c) | (b & c)) | ((a & d) | (b & d))" },
        { "(a & (b | c)) - (d - e)",
          "(((a & b) - d) | ((a & c) - d)) | (((a & b) & e) | ((a & c) & e))" },
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        adv_csg_tree t;
        parse_ok(&t, cases[i][0], abc);
        assert_int_equal(adv_csg_normalize(&t, NULL), ADV_OK);
        if (strcmp(tree_text(&t, abc), cases[i][1]) != 0)
            fail_msg("'%s' normalized to '%s', expected '%s'", cases[i][0], tree_text(&t, abc),
                     cases[i][1]);
        assert_true(adv_csg_is_normal(&t));
        /* Compacted: just the reachable nodes, children first. */
        assert_int_equal(t.root, t.count - 1);
        adv_csg_tree_deinit(&t);
    }
}

static void test_normalize_random(void** st)
{
    (void)st;
    rng_state = 1998;
    int changed = 0;
    size_t most_products = 0;
    for (int n = 0; n < 2000; n++) {
        adv_csg_tree t, norm;
        make_random_tree(&t, 12, 6);
        assert_int_equal(adv_csg_tree_copy(&norm, &t), ADV_OK);
        changed += !adv_csg_is_normal(&t);
        assert_int_equal(adv_csg_normalize(&norm, NULL), ADV_OK);
        assert_true(adv_csg_is_normal(&norm));
        adv_csg_sop sop;
        assert_int_equal(adv_csg_sop_from_tree(&sop, &norm, NULL), ADV_OK);
        check_sop_shape(&sop);
        most_products = sop.product_count > most_products ? sop.product_count : most_products;
        /* All 2^6 memberships, then 64 random ones over 8 (the last two are in nothing). */
        for (uint32_t k = 0; k < 128; k++) {
            bool in[8];
            memberships(k < 64 ? k : rnd() & 0x3f, in, 8);
            bool want = adv_csg_classify(&t, in);
            if (adv_csg_classify(&norm, in) != want || adv_csg_sop_classify(&sop, in) != want) {
                char orig[1024];
                adv_csg_tree_format(&t, abc, orig, sizeof orig);
                fail_msg("tree %d '%s': normal '%s', sop '%s' differ at memberships %02x", n, orig,
                         tree_text(&norm, abc), sop_text(&sop, abc), k);
            }
        }
        /* The text reads back as the same tree. */
        char text[4096];
        adv_csg_tree_format(&norm, abc, text, sizeof text);
        adv_csg_tree again;
        parse_ok(&again, text, abc);
        assert_string_equal(tree_text(&again, abc), text);
        adv_csg_tree_deinit(&again);
        adv_csg_sop_deinit(&sop);
        adv_csg_tree_deinit(&norm);
        adv_csg_tree_deinit(&t);
    }
    print_message("normalization: %d of 2000 trees were not normal; at most %zu products\n",
                  changed, most_products);
    assert_true(changed > 1000);
    assert_true(most_products > 10);
}

/* Random primitive boxes; points whose memberships respect them (outside a box is outside
 * the primitive); the pruned normal form, its sum of products and its plain-target partial
 * products classify every such point as the original does. */
static bool partials_contain(const adv_csg_partials* p, const bool* in, const float x[3])
{
    for (size_t i = 0; i < p->count; i++) {
        const adv_csg_partial* q = &p->partials[i];
        if (q->back || !in[q->target] || !in_box(&q->bounds, x))
            continue;
        bool all = true;
        for (size_t j = 0; j < q->count && all; j++) {
            adv_csg_term t = p->trims[q->first + j];
            all = in[t.primitive] != t.complement;
        }
        if (all)
            return true;
    }
    return false;
}

static void check_partials_shape(const adv_csg_partials* p, const adv_box3* boxes)
{
    for (size_t i = 0; i < p->count; i++) {
        const adv_csg_partial* q = &p->partials[i];
        assert_true(q->layers >= 1);
        assert_true(q->first + q->count <= p->trim_count);
        assert_false(adv_box3_is_empty(&q->bounds));
        adv_box3 inner = adv_box3_intersect(&q->bounds, &boxes[q->target]);
        assert_box_equal(&inner, &q->bounds); /* within the target's box */
        for (size_t j = 0; j < q->count; j++) {
            adv_csg_term t = p->trims[q->first + j];
            assert_int_not_equal(t.primitive, q->target);
            assert_true(adv_box3_overlap(&boxes[t.primitive], &q->bounds));
        }
    }
}

static void test_prune_random(void** st)
{
    (void)st;
    rng_state = 42;
    int smaller = 0, emptied = 0, dropped_trims = 0;
    const uint32_t convexity[6] = { 1, 2, 1, 3, 1, 1 };
    for (int n = 0; n < 2000; n++) {
        adv_box3 boxes[6];
        for (int i = 0; i < 6; i++) {
            for (int k = 0; k < 3; k++) {
                boxes[i].min[k] = rnd_float(0, 8);
                boxes[i].max[k] = boxes[i].min[k] + rnd_float(1, 6);
            }
        }
        adv_csg_tree t, plain, pruned;
        make_random_tree(&t, 12, 6);
        assert_int_equal(adv_csg_tree_copy(&plain, &t), ADV_OK);
        assert_int_equal(adv_csg_tree_copy(&pruned, &t), ADV_OK);
        assert_int_equal(adv_csg_normalize(&plain, NULL), ADV_OK);
        assert_int_equal(adv_csg_normalize(&pruned, boxes), ADV_OK);
        assert_true(adv_csg_is_normal(&pruned));
        adv_csg_sop sp, sq;
        assert_int_equal(adv_csg_sop_from_tree(&sp, &plain, NULL), ADV_OK);
        assert_int_equal(adv_csg_sop_from_tree(&sq, &pruned, NULL), ADV_OK);
        check_sop_shape(&sq);
        smaller += sq.term_count < sp.term_count;
        emptied += pruned.root == ADV_CSG_NONE;
        if (pruned.root == ADV_CSG_NONE)
            assert_int_equal(sq.product_count, 0);
        adv_csg_partials parts, all;
        assert_int_equal(adv_csg_partials_build(&parts, &sq, convexity, boxes, NULL), ADV_OK);
        assert_int_equal(adv_csg_partials_build(&all, &sq, convexity, NULL, NULL), ADV_OK);
        check_partials_shape(&parts, boxes);
        dropped_trims += parts.count < all.count || parts.trim_count < all.trim_count;
        /* Without bounds: one partial per term, trimmed by all the others. */
        assert_int_equal(all.count, sq.term_count);
        size_t trims = 0;
        for (size_t i = 0; i < sq.product_count; i++)
            trims += sq.products[i].count * (sq.products[i].count - 1);
        assert_int_equal(all.trim_count, trims);
        for (int k = 0; k < 64; k++) {
            float x[3] = { rnd_float(-1, 15), rnd_float(-1, 15), rnd_float(-1, 15) };
            bool in[6];
            for (int i = 0; i < 6; i++)
                in[i] = in_box(&boxes[i], x) && (rnd() & 1);
            bool want = adv_csg_classify(&t, in);
            if (adv_csg_classify(&pruned, in) != want || adv_csg_sop_classify(&sq, in) != want ||
                partials_contain(&parts, in, x) != want) {
                char orig[1024];
                adv_csg_tree_format(&t, abc, orig, sizeof orig);
                fail_msg("tree %d '%s': pruned '%s' differs", n, orig, tree_text(&pruned, abc));
            }
        }
        adv_csg_partials_deinit(&parts);
        adv_csg_partials_deinit(&all);
        adv_csg_sop_deinit(&sp);
        adv_csg_sop_deinit(&sq);
        adv_csg_tree_deinit(&t);
        adv_csg_tree_deinit(&plain);
        adv_csg_tree_deinit(&pruned);
    }
    print_message("pruning: %d of 2000 sums smaller, %d empty, %d with partials pruned\n", smaller,
                  emptied, dropped_trims);
    assert_true(smaller > 200);
    assert_true(emptied > 10);
    assert_true(dropped_trims > 5); /* rare: normalization has pruned most already */
}

static void test_prune_examples(void** st)
{
    (void)st;
    /* a and b apart, c overlapping both. */
    adv_box3 boxes[3] = { cube(0, 1), cube(5, 6), box(0.5f, 0.5f, 0.5f, 5.5f, 5.5f, 5.5f) };
    static const char* const cases[][2] = {
        { "a & b", "" },        /* deleted: the empty tree */
        { "a - b", "a" },       /* the left child */
        { "(a & b) | c", "c" }, /* empty | c */
        { "c | (a & b)", "c" },
        { "(a & b) - c", "" },  /* empty - c */
        { "c - (a & b)", "c" }, /* c - empty */
        { "(a & b) & c", "" },
        { "c & (a | b)", "(c & a) | (c & b)" },
        { "(a | c) & b", "c & b" }, /* rule 9, then a & b goes */
        { "(c - a) & b", "c & b" }, /* rule 7, then the subtraction of a goes */
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        adv_csg_tree t;
        parse_ok(&t, cases[i][0], abc);
        assert_int_equal(adv_csg_normalize(&t, boxes), ADV_OK);
        if (strcmp(tree_text(&t, abc), cases[i][1]) != 0)
            fail_msg("'%s' pruned to '%s', expected '%s'", cases[i][0], tree_text(&t, abc),
                     cases[i][1]);
        if (!cases[i][1][0]) {
            assert_int_equal(t.root, ADV_CSG_NONE);
            assert_int_equal(t.count, 0);
        }
        adv_csg_tree_deinit(&t);
    }
}

static void test_course_example(void** st)
{
    (void)st;
    const char* const* N = course_names;
    const char* expr = "((A & B) - C) | (((D & E) & G) - F) | H";
    adv_csg_tree t;
    parse_ok(&t, expr, N);
    assert_string_equal(tree_text(&t, N), "(((A & B) - C) | (((D & E) & G) - F)) | H");
    assert_true(adv_csg_is_normal(&t)); /* Figure 13 */
    adv_csg_sop s;
    assert_int_equal(adv_csg_sop_from_tree(&s, &t, NULL), ADV_OK);
    assert_string_equal(sop_text(&s, N), "A & B - C | D & E & G - F | H"); /* Figure 14 */
    assert_int_equal(s.product_count, 3);
    assert_int_equal(s.products[1].count, 4);
    adv_csg_term third = s.terms[s.products[1].first + 3];
    assert_int_equal(third.primitive, 5); /* -F */
    assert_true(third.complement);
    adv_csg_sop_deinit(&s);
    adv_csg_tree_deinit(&t);

    /* Equivalent trees that are not normal give the same sum. */
    static const char* const same[] = {
        "(A & (B - C)) | (D & ((E & G) - F)) | H",         /* rules 6 and 4 */
        "((A | A) & B - C) | ((D & E) & (G | G) - F) | H", /* rules 9, 2, 8 and duplicates */
        "(A & B - C) | (D & (E & G) - F) | H", "((A - C) & B) | ((D & E) - F) & G | H", /* rule 7 */
    };
    for (size_t i = 0; i < sizeof same / sizeof same[0]; i++)
        assert_string_equal(sop_of(same[i], N), "A & B - C | D & E & G - F | H");
}

static void test_redundancy(void** st)
{
    (void)st;
    static const char* const cases[][2] = {
        { "a - a", "" },
        { "a & a", "a" },
        { "(a & b) - a | c", "c" },
        { "a | a", "a" },
        { "a & b | b & a", "a & b" },
        { "a - b - b", "a - b" },
        { "a & b - c & b", "a & b - c" },
        { "a - b | a - b | c", "a - b | c" },
        { "a & (b - a)", "" },
        { "(a - b) | (b - a)", "a - b | b - a" },
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const char* got = sop_of(cases[i][0], abc);
        if (strcmp(got, cases[i][1]) != 0)
            fail_msg("'%s': sum '%s', expected '%s'", cases[i][0], got, cases[i][1]);
    }
    /* Not normal: refused. */
    setup_log();
    adv_csg_tree t;
    parse_ok(&t, "a & (b | c)", abc);
    adv_csg_sop s;
    assert_int_equal(adv_csg_sop_from_tree(&s, &t, NULL), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("not in normal form"));
    assert_int_equal(s.product_count, 0);
    assert_null(s.terms);
    adv_csg_sop_deinit(&s);
    adv_csg_tree_deinit(&t);
    adv_test_log_clear();
}

/* ---- partial products -------------------------------------------------------------------- */

static void sop_from(adv_csg_sop* s, const char* expr, const char* const* names)
{
    adv_csg_tree t;
    parse_ok(&t, expr, names);
    assert_int_equal(adv_csg_normalize(&t, NULL), ADV_OK);
    assert_int_equal(adv_csg_sop_from_tree(s, &t, NULL), ADV_OK);
    adv_csg_tree_deinit(&t);
}

/* "target:back:layers:trims" for partial i, e.g. "C:1:2:A B -D". */
static const char* partial_text(const adv_csg_partials* p, size_t i, const char* const* names)
{
    static char buf[256];
    const adv_csg_partial* q = &p->partials[i];
    int n = snprintf(buf, sizeof buf, "%s:%d:%u:", names[q->target], q->back, (unsigned)q->layers);
    for (size_t j = 0; j < q->count; j++) {
        adv_csg_term t = p->trims[q->first + j];
        n += snprintf(buf + n, sizeof buf - (size_t)n, "%s%s%s", j ? " " : "",
                      t.complement ? "-" : "", names[t.primitive]);
    }
    return buf;
}

static void test_partials_course(void** st)
{
    (void)st;
    const char* const* N = course_names;
    adv_csg_sop s;
    sop_from(&s, "A & B - C - D", N);
    assert_string_equal(sop_text(&s, N), "A & B - C - D");
    const uint32_t convexity[8] = { 1, 1, 2, 1, 1, 1, 1, 1 };
    adv_csg_partials p;
    assert_int_equal(adv_csg_partials_build(&p, &s, convexity, NULL, NULL), ADV_OK);
    assert_int_equal(p.count, 4);
    assert_string_equal(partial_text(&p, 0, N), "A:0:1:B -C -D");
    assert_string_equal(partial_text(&p, 1, N), "B:0:1:A -C -D");
    assert_string_equal(partial_text(&p, 2, N), "C:1:2:A B -D"); /* back faces, two layers */
    assert_string_equal(partial_text(&p, 3, N), "D:1:1:A B -C");
    assert_int_equal(p.trim_count, 12);
    for (size_t i = 0; i < 4; i++) /* no bounds: everywhere */
        assert_true(p.partials[i].bounds.min[0] <= -1e29f && p.partials[i].bounds.max[2] >= 1e29f);
    adv_csg_partials_deinit(&p);

    /* D far away: dropped from every trimming set, and its own partial (its back faces
     * where A and B are) is nowhere. */
    adv_box3 boxes[8] = { cube(0, 2), cube(1, 3), cube(1.5f, 2.5f), cube(10, 11) };
    assert_int_equal(adv_csg_partials_build(&p, &s, convexity, boxes, NULL), ADV_OK);
    assert_int_equal(p.count, 3);
    assert_string_equal(partial_text(&p, 0, N), "A:0:1:B -C");
    assert_string_equal(partial_text(&p, 1, N), "B:0:1:A -C");
    assert_string_equal(partial_text(&p, 2, N), "C:1:2:A B");
    adv_box3 ab = cube(1, 2), abc_box = cube(1.5f, 2);
    assert_box_equal(&p.partials[0].bounds, &ab);
    assert_box_equal(&p.partials[1].bounds, &ab);
    assert_box_equal(&p.partials[2].bounds, &abc_box);
    adv_csg_partials_deinit(&p);
    adv_csg_sop_deinit(&s);

    /* A plain trim that misses: the partial goes (here every partial of A & B & E). */
    sop_from(&s, "A & B & E | C", N);
    boxes[4] = cube(5, 6);
    boxes[2] = cube(0, 1);
    assert_int_equal(adv_csg_partials_build(&p, &s, convexity, boxes, NULL), ADV_OK);
    assert_int_equal(p.count, 1);
    assert_string_equal(partial_text(&p, 0, N), "C:0:2:");
    adv_csg_partials_deinit(&p);
    adv_csg_sop_deinit(&s);

    /* Identical partials are kept once: with C and D dropped, A's two are both "A". */
    sop_from(&s, "A - C | A - D", N);
    boxes[2] = cube(5, 6);
    assert_int_equal(adv_csg_partials_build(&p, &s, convexity, NULL, NULL), ADV_OK);
    assert_int_equal(p.count, 4);
    adv_csg_partials_deinit(&p);
    assert_int_equal(adv_csg_partials_build(&p, &s, convexity, boxes, NULL), ADV_OK);
    assert_int_equal(p.count, 1);
    assert_string_equal(partial_text(&p, 0, N), "A:0:1:");
    adv_csg_partials_deinit(&p);

    /* A convexity of 0 (an empty mesh) still draws one layer. */
    const uint32_t zero[8] = { 0 };
    assert_int_equal(adv_csg_partials_build(&p, &s, zero, NULL, NULL), ADV_OK);
    assert_int_equal(p.partials[0].layers, 1);
    adv_csg_partials_deinit(&p);
    adv_csg_sop_deinit(&s);

    /* The empty sum: no partials. */
    sop_from(&s, "A - A", N);
    assert_int_equal(adv_csg_partials_build(&p, &s, convexity, boxes, NULL), ADV_OK);
    assert_int_equal(p.count, 0);
    adv_csg_partials_deinit(&p);
    adv_csg_sop_deinit(&s);
}

/* ---- convexity --------------------------------------------------------------------------- */

/* A prism: the polygon outline[0..n) (counter-clockwise in xy) from z = 0 to 1. caps lists
 * convex pieces of the polygon (as indices into outline, counter-clockwise, -1 ends each)
 * that cover it exactly once, so every edge has two faces. */
static void prism(adv_mesh* m, const float (*outline)[2], uint32_t n, const int* caps,
                  size_t cap_len)
{
    size_t cap_faces = 0, cap_indices = 0;
    for (size_t i = 0; i < cap_len; i++) {
        cap_faces += caps[i] < 0;
        cap_indices += caps[i] >= 0;
    }
    assert_int_equal(adv_mesh_init(m, 2 * n, 0, n + 2 * cap_faces, 4 * n + 2 * cap_indices, NULL),
                     ADV_OK);
    for (uint32_t i = 0; i < n; i++) {
        for (int z = 0; z < 2; z++) {
            float* p = m->positions + 3 * (2 * i + (uint32_t)z);
            p[0] = outline[i][0];
            p[1] = outline[i][1];
            p[2] = (float)z;
        }
    }
    size_t f = 0, k = 0;
    m->face_offsets[0] = 0;
    for (uint32_t i = 0; i < n; i++) { /* sides: outward, counter-clockwise */
        uint32_t j = (i + 1) % n;
        uint32_t quad[4] = { 2 * i, 2 * j, 2 * j + 1, 2 * i + 1 };
        for (int c = 0; c < 4; c++)
            m->indices[k++] = quad[c];
        m->face_offsets[++f] = (uint32_t)k;
    }
    for (int top = 0; top < 2; top++) {
        size_t start = 0;
        for (size_t i = 0; i < cap_len; i++) {
            if (caps[i] >= 0)
                continue;
            for (size_t c = 0; c < i - start; c++) {
                /* Top: as given (faces +z); bottom: reversed (faces -z). */
                int v = top ? caps[start + c] : caps[i - 1 - c];
                m->indices[k++] = 2 * (uint32_t)v + (uint32_t)top;
            }
            m->face_offsets[++f] = (uint32_t)k;
            start = i + 1;
        }
    }
    assert_int_equal(f, m->face_count);
}

static void shape_mesh(adv_mesh* m, adv_shape_counts (*bound)(const void*),
                       adv_shape_counts (*build)(const adv_shape_buffers*, const void*),
                       const void* desc)
{
    adv_shape_counts need = bound(desc);
    assert_int_equal(adv_mesh_init(m, need.vertices, 0, need.indices / 3, need.indices, NULL),
                     ADV_OK);
    adv_mesh_set_uniform_faces(m, 3);
    adv_shape_buffers b = { .positions = m->positions,
                            .vertex_capacity = need.vertices,
                            .indices = m->indices,
                            .index_capacity = need.indices };
    adv_shape_counts got = build(&b, desc);
    assert_int_equal(got.vertices, need.vertices);
    assert_int_equal(got.indices, need.indices);
}

static adv_shape_counts torus_bound(const void* d) { return adv_shape_torus_bound(d); }
static adv_shape_counts torus_build(const adv_shape_buffers* b, const void* d)
{
    return adv_shape_torus_build(b, d);
}
static adv_shape_counts sphere_bound(const void* d) { return adv_shape_sphere_bound(d); }
static adv_shape_counts sphere_build(const adv_shape_buffers* b, const void* d)
{
    return adv_shape_sphere_build(b, d);
}

static void test_convexity(void** st)
{
    (void)st;
    adv_mesh m = { 0 };
    assert_int_equal(adv_mesh_convexity(&m), 0); /* empty */

    /* A box of six quads: convex. */
    static const float square[4][2] = { { 0, 0 }, { 2, 0 }, { 2, 1 }, { 0, 1 } };
    static const int square_cap[] = { 0, 1, 2, 3, -1 };
    prism(&m, square, 4, square_cap, 5);
    assert_int_equal(adv_mesh_convexity(&m), 1);
    adv_mesh_deinit(&m);

    /* Two boxes apart: each convex, together 2. */
    static const float two[8][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 },
                                     { 3, 0 }, { 4, 0 }, { 4, 1 }, { 3, 1 } };
    static const int first_cap[] = { 0, 1, 2, 3, -1 };
    adv_mesh a, b;
    prism(&a, two, 4, first_cap, 5);
    prism(&b, two + 4, 4, first_cap, 5);
    assert_int_equal(adv_mesh_init(&m, 16, 0, 12, 48, NULL), ADV_OK);
    memcpy(m.positions, a.positions, 24 * sizeof(float));
    memcpy(m.positions + 24, b.positions, 24 * sizeof(float));
    for (size_t i = 0; i < 24; i++) {
        m.indices[i] = a.indices[i];
        m.indices[24 + i] = b.indices[i] + 8;
    }
    adv_mesh_set_uniform_faces(&m, 4);
    assert_int_equal(adv_mesh_convexity(&m), 2);
    adv_mesh_deinit(&m);
    adv_mesh_deinit(&a);
    adv_mesh_deinit(&b);

    /* U (two teeth) and E (three teeth): 2 and 3. The spine's cap is one convex polygon
     * with the teeth's corners on its edge; each tooth is a quad. */
    static const float u_shape[10][2] = { { 0, 0 }, { 1, 0 }, { 3, 0 }, { 3, 1 }, { 1, 1 },
                                          { 1, 2 }, { 3, 2 }, { 3, 3 }, { 1, 3 }, { 0, 3 } };
    static const int u_caps[] = { 0, 1, 4, 5, 8, 9, -1, 1, 2, 3, 4, -1, 5, 6, 7, 8, -1 };
    prism(&m, u_shape, 10, u_caps, sizeof u_caps / sizeof u_caps[0]);
    assert_int_equal(adv_mesh_convexity(&m), 2);
    adv_mesh_deinit(&m);
    static const float e_shape[14][2] = { { 0, 0 }, { 1, 0 }, { 3, 0 }, { 3, 1 }, { 1, 1 },
                                          { 1, 2 }, { 3, 2 }, { 3, 3 }, { 1, 3 }, { 1, 4 },
                                          { 3, 4 }, { 3, 5 }, { 1, 5 }, { 0, 5 } };
    static const int e_caps[] = { 0, 1,  4, 5, 8, 9, 12, 13, -1, 1,  2,  3,
                                  4, -1, 5, 6, 7, 8, -1, 9,  10, 11, 12, -1 };
    prism(&m, e_shape, 14, e_caps, sizeof e_caps / sizeof e_caps[0]);
    assert_int_equal(adv_mesh_convexity(&m), 3);
    adv_mesh_deinit(&m);

    /* A torus (seams share positions exactly): 2. */
    adv_torus_desc torus = { .major_radius = 1.0f, .minor_radius = 0.4f, .rings = 48, .sides = 24 };
    shape_mesh(&m, torus_bound, torus_build, &torus);
    assert_int_equal(adv_mesh_convexity(&m), 2);
    adv_mesh_deinit(&m);

    /* A lat-long sphere: convex. */
    adv_sphere_desc sphere = { .radius = 1.0f, .slices = 32, .stacks = 16 };
    shape_mesh(&m, sphere_bound, sphere_build, &sphere);
    assert_int_equal(adv_mesh_convexity(&m), 1);
    adv_mesh_deinit(&m);
}

static void test_convexity_timing(void** st)
{
    (void)st;
    adv_mesh m;
    adv_sphere_desc sphere = { .radius = 1.0f, .slices = 320, .stacks = 157 };
    shape_mesh(&m, sphere_bound, sphere_build, &sphere);
    double t0 = adv_time_seconds();
    uint32_t c = adv_mesh_convexity(&m);
    double t1 = adv_time_seconds();
    print_message("convexity of a %zu-triangle sphere: %u in %.3f s (exact test)\n", m.face_count,
                  (unsigned)c, t1 - t0);
    assert_int_equal(c, 1);
    adv_mesh_deinit(&m);

    adv_torus_desc torus = {
        .major_radius = 1.0f, .minor_radius = 0.4f, .rings = 400, .sides = 125
    };
    shape_mesh(&m, torus_bound, torus_build, &torus);
    t0 = adv_time_seconds();
    c = adv_mesh_convexity(&m);
    t1 = adv_time_seconds();
    print_message("convexity of a %zu-triangle torus: %u in %.3f s (sampled)\n", m.face_count,
                  (unsigned)c, t1 - t0);
    assert_int_equal(c, 2);
    adv_mesh_deinit(&m);
}

/* ---- limits and allocation failure ------------------------------------------------------- */

static void test_normalize_limit(void** st)
{
    (void)st;
    setup_log();
    /* (p0 | p1) & (p2 | p3) & ... 18 times: 2^18 products of 18 terms is far over the limit. */
    char names_buf[36][16];
    const char* names[36];
    char expr[1024] = "";
    for (int i = 0; i < 36; i++) {
        snprintf(names_buf[i], sizeof names_buf[i], "p%d", i);
        names[i] = names_buf[i];
    }
    for (int i = 0; i < 18; i++) {
        char part[48];
        snprintf(part, sizeof part, "%s(p%d | p%d)", i ? " & " : "", 2 * i, 2 * i + 1);
        strcat(expr, part);
    }
    adv_csg_tree t;
    assert_int_equal(adv_csg_parse(&t, expr, names, 36, "limit", NULL), ADV_OK);
    char before[1024];
    adv_csg_tree_format(&t, names, before, sizeof before);
    size_t count = t.count;
    adv_test_log_clear();
    assert_int_equal(adv_csg_normalize(&t, NULL), ADV_ERR_LIMIT);
    assert_true(adv_test_log_contains("CSG tree: normal form exceeds 4194304 nodes"));
    assert_int_equal(adv_test_log_error_count(), 1);
    assert_int_equal(t.count, count); /* unchanged */
    assert_string_equal(tree_text(&t, names), before);
    adv_csg_tree_deinit(&t);
    adv_test_log_clear();
}

/* The text of a tree whose allocator fails: the walk's stack (for trees deeper than its
 * initial storage) comes from malloc instead; format has no error result. */
static const char* text_with_malloc(adv_csg_tree* t)
{
    const adv_allocator* a = t->allocator;
    t->allocator = NULL;
    const char* text = tree_text(t, abc);
    t->allocator = a;
    return text;
}

enum { STAGE_PARSE, STAGE_NORMALIZE, STAGE_SOP, STAGE_PARTIALS, STAGE_DONE };

/* The whole pipeline on one allocator; which stage ran out of memory (STAGE_DONE: none). */
static int pipeline(const char* expr, const adv_box3* boxes, const adv_allocator* a)
{
    const uint32_t convexity[8] = { 1, 2, 1, 1, 1, 1, 1, 1 };
    adv_csg_tree t;
    adv_result r = adv_csg_parse(&t, expr, abc, 8, "oom", a);
    if (r != ADV_OK) {
        assert_int_equal(r, ADV_ERR_OUT_OF_MEMORY);
        assert_null(t.nodes);
        return STAGE_PARSE;
    }
    char before[4096];
    snprintf(before, sizeof before, "%s", text_with_malloc(&t));
    r = adv_csg_normalize(&t, boxes);
    if (r != ADV_OK) {
        assert_int_equal(r, ADV_ERR_OUT_OF_MEMORY);
        assert_string_equal(text_with_malloc(&t), before); /* unchanged */
        adv_csg_tree_deinit(&t);
        return STAGE_NORMALIZE;
    }
    adv_csg_sop s;
    r = adv_csg_sop_from_tree(&s, &t, a);
    adv_csg_tree_deinit(&t);
    if (r != ADV_OK) {
        assert_int_equal(r, ADV_ERR_OUT_OF_MEMORY);
        assert_null(s.terms);
        assert_null(s.products);
        return STAGE_SOP;
    }
    adv_csg_partials p;
    r = adv_csg_partials_build(&p, &s, convexity, boxes, a);
    adv_csg_sop_deinit(&s);
    if (r != ADV_OK) {
        assert_int_equal(r, ADV_ERR_OUT_OF_MEMORY);
        assert_null(p.partials);
        assert_null(p.trims);
        return STAGE_PARTIALS;
    }
    assert_true(p.count > 0);
    adv_csg_partials_deinit(&p);
    return STAGE_DONE;
}

static void test_out_of_memory(void** st)
{
    (void)st;
    setup_log();
    adv_box3 boxes[8];
    for (int i = 0; i < 8; i++)
        boxes[i] = cube((float)i * 0.5f, (float)i * 0.5f + 2.0f);
    /* Distribution with copies and many products; a deep chain whose walks outgrow their
     * stacks' initial storage. */
    char* chain = repeat("a", " - b & c", 120, " | d");
    const char* exprs[] = { "((a | b) & (c | d) - (e & f)) | ((a - b) & (c | e)) | (g - (h - a))",
                            chain };
    for (size_t e = 0; e < 2; e++) {
        for (int bounded = 0; bounded < 2; bounded++) {
            int failures[STAGE_DONE] = { 0 };
            int budget = 0;
            for (;; budget++) {
                adv_test_failing f = { .budget = budget };
                adv_allocator a = adv_test_failing_allocator(&f);
                adv_test_log_clear();
                int stage = pipeline(exprs[e], bounded ? boxes : NULL, &a);
                assert_int_equal(f.live, 0);
                if (stage == STAGE_DONE)
                    break;
                assert_true(adv_test_log_contains("out of memory"));
                assert_int_equal(adv_test_log_error_count(), 1);
                failures[stage]++;
                assert_true(budget < 100000);
            }
            print_message("expression %zu%s: %d allocations, failures by stage %d %d %d %d\n", e,
                          bounded ? " (bounded)" : "", budget, failures[0], failures[1],
                          failures[2], failures[3]);
            for (int s = 0; s < STAGE_DONE; s++)
                assert_true(failures[s] > 0);
        }
    }
    free(chain);
    adv_test_log_clear();
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_parse_precedence), cmocka_unit_test(test_parse_errors),
        cmocka_unit_test(test_parse_limits),     cmocka_unit_test(test_parse_names),
        cmocka_unit_test(test_deep_trees),       cmocka_unit_test(test_builders_and_bounds),
        cmocka_unit_test(test_is_normal),        cmocka_unit_test(test_rules),
        cmocka_unit_test(test_normalize_random), cmocka_unit_test(test_prune_random),
        cmocka_unit_test(test_prune_examples),   cmocka_unit_test(test_course_example),
        cmocka_unit_test(test_redundancy),       cmocka_unit_test(test_partials_course),
        cmocka_unit_test(test_convexity),        cmocka_unit_test(test_convexity_timing),
        cmocka_unit_test(test_normalize_limit),  cmocka_unit_test(test_out_of_memory),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
