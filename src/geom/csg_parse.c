/* advgl_geom: the CSG expression parser (see adv_csg_parse in advgl/csg.h).
 *
 * Recursive descent over
 *     union        = intersection { "|" intersection }
 *     intersection = difference { "&" difference }
 *     difference   = operand { "-" operand }
 *     operand      = name | "(" union ")"
 * Chains are loops (left-associative), so only parentheses recurse, and their depth is
 * limited: no input can overflow the stack. */
#include "csg_internal.h"

#include <stdio.h>
#include <string.h>

#define MAX_DEPTH  1000
#define MAX_LENGTH ((size_t)1 << 20)
#define SHOWN_NAME 40  /* characters of a long name quoted in a message */
#define SHOWN_LIST 160 /* characters of the primitive list in a message */

typedef struct parser {
    const char* s;
    size_t len, pos;
    const char* const* names;
    size_t name_count;
    const char* label;
    adv_csg_tree* out;
    int depth;
    adv_result error; /* ADV_OK until the first error, which is logged once */
} parser;

static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
static bool is_name_start(char c)
{
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
}
static bool is_name_char(char c) { return is_name_start(c) || (c >= '0' && c <= '9') || c == '.'; }

static void skip_space(parser* p)
{
    while (p->pos < p->len && is_space(p->s[p->pos]))
        p->pos++;
}

static size_t name_length(const parser* p, size_t at)
{
    size_t n = 0;
    while (at + n < p->len && is_name_char(p->s[at + n]))
        n++;
    return n;
}

/* Quote n bytes of a name, shortened with "..." when long. */
static void quote_name(char* dst, size_t size, const char* s, size_t n)
{
    if (n > SHOWN_NAME)
        snprintf(dst, size, "'%.*s...'", SHOWN_NAME, s);
    else
        snprintf(dst, size, "'%.*s'", (int)n, s);
}

/* What is at p->pos, for "found ..." / "unexpected ...": a quoted name or character, a byte
 * value for what is not printable, or "end of expression". */
static void describe_token(const parser* p, char* dst, size_t size)
{
    if (p->pos >= p->len) {
        snprintf(dst, size, "end of expression");
        return;
    }
    unsigned char c = (unsigned char)p->s[p->pos];
    if (is_name_start((char)c))
        quote_name(dst, size, p->s + p->pos, name_length(p, p->pos));
    else if (c > 0x20 && c < 0x7f)
        snprintf(dst, size, "'%c'", c);
    else
        snprintf(dst, size, "byte 0x%02X", c);
}

static void fail(parser* p, adv_result code, size_t column, const char* what)
{
    if (p->error != ADV_OK)
        return;
    p->error = code;
    adv_logf(ADV_LOG_ERROR, "%s: column %zu: %s", p->label, column, what);
}

static void fail_found(parser* p, const char* expected)
{
    char token[64], msg[160];
    describe_token(p, token, sizeof token);
    snprintf(msg, sizeof msg, "%s but found %s", expected, token);
    fail(p, ADV_ERR_FORMAT, p->pos + 1, msg);
}

/* A builder returned ADV_CSG_NONE: the node limit or memory. */
static void fail_node(parser* p)
{
    if (p->out->count >= ADV_CSG_MAX_NODES)
        fail(p, ADV_ERR_LIMIT, p->pos + 1, "the expression exceeds the CSG node limit");
    else
        fail(p, ADV_ERR_OUT_OF_MEMORY, p->pos + 1, "out of memory for the CSG tree");
}

static void list_names(const parser* p, char* dst, size_t size)
{
    adv__csg_text w = { dst, size, 0 };
    if (p->name_count == 0)
        adv__csg_put(&w, "none");
    for (size_t i = 0; i < p->name_count; i++) {
        if (w.len > SHOWN_LIST) {
            char more[48];
            snprintf(more, sizeof more, "... (%zu in all)", p->name_count);
            adv__csg_put(&w, more);
            break;
        }
        adv__csg_put(&w, i ? ", " : "");
        adv__csg_put(&w, p->names[i]);
    }
    adv__csg_text_end(&w);
}

static uint32_t find_name(const parser* p, const char* s, size_t n)
{
    for (size_t i = 0; i < p->name_count; i++) {
        const char* name = p->names[i];
        if (name[0] == s[0] && strncmp(name, s, n) == 0 && name[n] == '\0')
            return (uint32_t)i;
    }
    return ADV_CSG_NONE;
}

static uint32_t combine(parser* p, adv_csg_op op, uint32_t left, uint32_t right)
{
    if (p->error != ADV_OK)
        return ADV_CSG_NONE;
    uint32_t n = adv_csg_add_op(p->out, op, left, right);
    if (n == ADV_CSG_NONE)
        fail_node(p);
    return n;
}

static uint32_t parse_union(parser* p);

static uint32_t parse_name(parser* p)
{
    size_t at = p->pos, n = name_length(p, at);
    uint32_t index = find_name(p, p->s + at, n);
    if (index == ADV_CSG_NONE) {
        char name[64], list[SHOWN_LIST + 64], msg[320];
        quote_name(name, sizeof name, p->s + at, n);
        list_names(p, list, sizeof list);
        snprintf(msg, sizeof msg, "unknown primitive %s (primitives: %s)", name, list);
        fail(p, ADV_ERR_FORMAT, at + 1, msg);
        return ADV_CSG_NONE;
    }
    p->pos += n;
    uint32_t node = adv_csg_add_primitive(p->out, index);
    if (node == ADV_CSG_NONE)
        fail_node(p);
    return node;
}

static uint32_t parse_group(parser* p)
{
    size_t open = p->pos;
    if (++p->depth > MAX_DEPTH) {
        fail(p, ADV_ERR_LIMIT, open + 1, "parentheses nested deeper than 1000");
        return ADV_CSG_NONE;
    }
    p->pos++;
    uint32_t inner = parse_union(p);
    if (p->error != ADV_OK)
        return ADV_CSG_NONE;
    skip_space(p);
    if (p->pos >= p->len || p->s[p->pos] != ')') {
        char expected[64];
        snprintf(expected, sizeof expected, "expected ')' to close the '(' at column %zu",
                 open + 1);
        fail_found(p, expected);
        return ADV_CSG_NONE;
    }
    p->pos++;
    p->depth--;
    return inner;
}

static uint32_t parse_operand(parser* p)
{
    skip_space(p);
    if (p->pos < p->len && p->s[p->pos] == '(')
        return parse_group(p);
    if (p->pos < p->len && is_name_start(p->s[p->pos]))
        return parse_name(p);
    fail_found(p, "expected a primitive name or '('");
    return ADV_CSG_NONE;
}

/* Whether the next token is the operator sym (consumed). */
static bool next_is(parser* p, char sym)
{
    skip_space(p);
    if (p->error == ADV_OK && p->pos < p->len && p->s[p->pos] == sym) {
        p->pos++;
        return true;
    }
    return false;
}

static uint32_t parse_difference(parser* p)
{
    uint32_t left = parse_operand(p);
    while (p->error == ADV_OK && next_is(p, '-'))
        left = combine(p, ADV_CSG_SUBTRACT, left, parse_operand(p));
    return left;
}

static uint32_t parse_intersection(parser* p)
{
    uint32_t left = parse_difference(p);
    while (p->error == ADV_OK && next_is(p, '&'))
        left = combine(p, ADV_CSG_INTERSECT, left, parse_difference(p));
    return left;
}

static uint32_t parse_union(parser* p)
{
    uint32_t left = parse_intersection(p);
    while (p->error == ADV_OK && next_is(p, '|'))
        left = combine(p, ADV_CSG_UNION, left, parse_intersection(p));
    return left;
}

adv_result adv_csg_parse(adv_csg_tree* out, const char* expr, const char* const* names,
                         size_t name_count, const char* label, const adv_allocator* allocator)
{
    ADV_ASSERT(out && expr && (names || name_count == 0));
    adv_csg_tree_init(out, allocator);
    parser p = { .s = expr,
                 .len = strnlen(expr, MAX_LENGTH + 1),
                 .names = names,
                 .name_count = name_count,
                 .label = label ? label : "CSG expression",
                 .out = out };
    if (p.len > MAX_LENGTH) {
        adv_logf(ADV_LOG_ERROR, "%s: the expression is longer than %zu bytes (1 MiB)", p.label,
                 MAX_LENGTH);
        return ADV_ERR_LIMIT;
    }
    uint32_t root = parse_union(&p);
    skip_space(&p);
    if (p.error == ADV_OK && p.pos < p.len) {
        char token[64], msg[128];
        describe_token(&p, token, sizeof token);
        snprintf(msg, sizeof msg, "unexpected %s after a complete expression", token);
        fail(&p, ADV_ERR_FORMAT, p.pos + 1, msg);
    }
    if (p.error != ADV_OK) {
        adv_csg_tree_deinit(out);
        return p.error;
    }
    out->root = root;
    return ADV_OK;
}
