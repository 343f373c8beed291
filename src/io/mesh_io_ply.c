/* advgl_io: PLY (ASCII, binary little- and big-endian), read and written here. Every count in
 * the header is checked against the bytes after it before anything is allocated. */
#include "io/mesh_format.h"
#include "io/mesh_io_ply.h"

#include <float.h>
#include <math.h>
#include <string.h>

#define MAX_PROPERTIES 1024 /* per element; real files have a dozen */
#define MAX_ELEMENTS   1024

typedef enum ply_kind { PLY_INT, PLY_UINT, PLY_FLOAT } ply_kind;

typedef struct ply_type {
    const char* name;
    const char* alias;
    unsigned size;
    ply_kind kind;
} ply_type;

static const ply_type types[] = {
    { "char", "int8", 1, PLY_INT },       { "uchar", "uint8", 1, PLY_UINT },
    { "short", "int16", 2, PLY_INT },     { "ushort", "uint16", 2, PLY_UINT },
    { "int", "int32", 4, PLY_INT },       { "uint", "uint32", 4, PLY_UINT },
    { "float", "float32", 4, PLY_FLOAT }, { "double", "float64", 8, PLY_FLOAT },
};

/* What a vertex property means to a mesh. */
enum role {
    R_OTHER,
    R_X,
    R_Y,
    R_Z,
    R_NX,
    R_NY,
    R_NZ,
    R_U,
    R_V,
    R_RED,
    R_GREEN,
    R_BLUE,
    R_ALPHA,
    R_INDICES,
    R_COUNT
};

typedef struct ply_property {
    const ply_type* type;       /* the value type (the item type of a list) */
    const ply_type* count_type; /* NULL unless a list */
    enum role role;
} ply_property;

typedef struct ply_element {
    char name[48];
    uint64_t count;
    size_t line;         /* of its header line */
    ply_property* props; /* from the props vec of the header */
    size_t prop_count;
} ply_element;

typedef struct ply_reader {
    const adv__mesh_source* src;
    bool ascii, big_endian;
    const unsigned char *p, *end; /* binary */
    adv__text t;                  /* ascii */
} ply_reader;

typedef struct ply_value {
    double d;
    int64_t i; /* integer types */
} ply_value;

static const ply_type* find_type(const char* tok, size_t len)
{
    for (size_t i = 0; i < sizeof types / sizeof types[0]; i++)
        if ((strlen(types[i].name) == len && memcmp(types[i].name, tok, len) == 0) ||
            (strlen(types[i].alias) == len && memcmp(types[i].alias, tok, len) == 0))
            return &types[i];
    return NULL;
}

static bool token_is(const char* tok, size_t len, const char* word)
{
    return strlen(word) == len && memcmp(tok, word, len) == 0;
}

static enum role vertex_role(const char* tok, size_t len)
{
    static const struct {
        const char* name;
        enum role role;
    } names[] = {
        { "x", R_X },
        { "y", R_Y },
        { "z", R_Z },
        { "nx", R_NX },
        { "ny", R_NY },
        { "nz", R_NZ },
        { "u", R_U },
        { "v", R_V },
        { "s", R_U },
        { "t", R_V },
        { "texture_u", R_U },
        { "texture_v", R_V },
        { "texture_s", R_U },
        { "texture_t", R_V },
        { "red", R_RED },
        { "green", R_GREEN },
        { "blue", R_BLUE },
        { "alpha", R_ALPHA },
        { "diffuse_red", R_RED },
        { "diffuse_green", R_GREEN },
        { "diffuse_blue", R_BLUE },
    };
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (token_is(tok, len, names[i].name))
            return names[i].role;
    return R_OTHER;
}

/* a * b + c, saturating at UINT64_MAX. */
static uint64_t mul_add_sat(uint64_t a, uint64_t b, uint64_t c)
{
    if (b && a > (UINT64_MAX - c) / b)
        return UINT64_MAX;
    return a * b + c;
}

/* ==== the header ============================================================================== */

typedef struct ply_header {
    bool ascii, big_endian;
    adv__vec elements; /* ply_element */
    adv__vec props;    /* ply_property, all elements' in order */
    size_t data_offset;
    size_t data_line; /* line of the first data byte (ASCII messages) */
} ply_header;

static adv_result header_error(const adv__mesh_source* src, size_t line, const char* what)
{
    return adv__fail_at(ADV_ERR_FORMAT, src->name, line, "%s", what);
}

static adv_result read_header(const adv__mesh_source* src, ply_header* h)
{
    adv__text t = { .p = src->data, .end = src->data + src->size, .line = 1 };
    const char* tok;
    size_t len = adv__text_token(&t, &tok);
    if (!token_is(tok, len, "ply") || !adv__text_at_eol(&t))
        return header_error(src, 1, "not a PLY file (no 'ply' line)");
    adv__text_next_line(&t);
    bool have_format = false;
    char q[48];
    for (;;) {
        if (t.p == t.end)
            return header_error(src, t.line, "truncated header (no end_header line)");
        len = adv__text_token(&t, &tok);
        if (token_is(tok, len, "end_header")) {
            if (!adv__text_at_eol(&t) || t.p == t.end)
                return header_error(src, t.line,
                                    "truncated header (end_header without a "
                                    "newline)");
            adv__text_next_line(&t);
            break;
        }
        if (len == 0 || token_is(tok, len, "comment") || token_is(tok, len, "obj_info")) {
            adv__text_next_line(&t);
            continue;
        }
        if (token_is(tok, len, "format")) {
            len = adv__text_token(&t, &tok);
            if (token_is(tok, len, "ascii"))
                h->ascii = true;
            else if (token_is(tok, len, "binary_big_endian"))
                h->big_endian = true;
            else if (!token_is(tok, len, "binary_little_endian"))
                return adv__fail_at(ADV_ERR_FORMAT, src->name, t.line, "unknown PLY format '%s'",
                                    adv__quote(tok, len, q));
            len = adv__text_token(&t, &tok);
            if (!token_is(tok, len, "1.0"))
                return adv__fail_at(ADV_ERR_FORMAT, src->name, t.line,
                                    "unknown PLY version '%s' (expected 1.0)",
                                    adv__quote(tok, len, q));
            have_format = true;
        } else if (token_is(tok, len, "element")) {
            if (h->elements.count == MAX_ELEMENTS)
                return adv__fail_at(ADV_ERR_LIMIT, src->name, t.line, "more than %d elements",
                                    MAX_ELEMENTS);
            ply_element* e = adv__vec_push(&h->elements, 1);
            if (!e)
                return adv__fail_at(ADV_ERR_OUT_OF_MEMORY, src->name, t.line, "out of memory");
            memset(e, 0, sizeof *e);
            len = adv__text_token(&t, &tok);
            if (len == 0)
                return header_error(src, t.line, "element without a name");
            adv__quote(tok, len < 31 ? len : 31, e->name);
            e->line = t.line;
            len = adv__text_token(&t, &tok);
            int64_t count;
            adv__num_status s = adv__parse_int(tok, len, &count);
            if (s == ADV__NUM_OUT_OF_RANGE || (s == ADV__NUM_OK && count < 0) ||
                s == ADV__NUM_NOT_A_NUMBER) {
                if (s == ADV__NUM_OUT_OF_RANGE)
                    return adv__fail_at(ADV_ERR_LIMIT, src->name, t.line,
                                        "element %s count '%s' is out of range", e->name,
                                        adv__quote(tok, len, q));
                return adv__fail_at(ADV_ERR_FORMAT, src->name, t.line,
                                    "element %s count '%s' is not a count", e->name,
                                    adv__quote(tok, len, q));
            }
            e->count = (uint64_t)count;
        } else if (token_is(tok, len, "property")) {
            if (h->elements.count == 0)
                return header_error(src, t.line, "property before any element");
            ply_element* e = (ply_element*)h->elements.data + h->elements.count - 1;
            if (e->prop_count == MAX_PROPERTIES)
                return adv__fail_at(ADV_ERR_LIMIT, src->name, t.line,
                                    "element %s has more than %d properties", e->name,
                                    MAX_PROPERTIES);
            ply_property* p = adv__vec_push(&h->props, 1);
            if (!p)
                return adv__fail_at(ADV_ERR_OUT_OF_MEMORY, src->name, t.line, "out of memory");
            *p = (ply_property){ 0 };
            e->prop_count++;
            len = adv__text_token(&t, &tok);
            if (token_is(tok, len, "list")) {
                len = adv__text_token(&t, &tok);
                p->count_type = find_type(tok, len);
                if (!p->count_type || p->count_type->kind == PLY_FLOAT)
                    return adv__fail_at(ADV_ERR_FORMAT, src->name, t.line,
                                        "list count type '%s' is not an integer type",
                                        adv__quote(tok, len, q));
                len = adv__text_token(&t, &tok);
            }
            p->type = find_type(tok, len);
            if (!p->type)
                return adv__fail_at(ADV_ERR_FORMAT, src->name, t.line, "unknown property type '%s'",
                                    adv__quote(tok, len, q));
            len = adv__text_token(&t, &tok);
            if (len == 0)
                return header_error(src, t.line, "property without a name");
            if (strcmp(e->name, "vertex") == 0 && !p->count_type)
                p->role = vertex_role(tok, len);
            if (strcmp(e->name, "face") == 0 && p->count_type &&
                (token_is(tok, len, "vertex_indices") || token_is(tok, len, "vertex_index"))) {
                if (p->type->kind == PLY_FLOAT)
                    return adv__fail_at(ADV_ERR_FORMAT, src->name, t.line,
                                        "vertex index type '%s' is not an integer type",
                                        p->type->name);
                p->role = R_INDICES;
            }
        } else {
            return adv__fail_at(ADV_ERR_FORMAT, src->name, t.line, "unknown header line '%s'",
                                adv__quote(tok, len, q));
        }
        if (!adv__text_at_eol(&t)) {
            len = adv__text_token(&t, &tok);
            return adv__fail_at(ADV_ERR_FORMAT, src->name, t.line,
                                "unexpected '%s' at the end of a header line",
                                adv__quote(tok, len, q));
        }
        adv__text_next_line(&t);
    }
    if (!have_format)
        return header_error(src, t.line - 1, "no format line in the header");
    /* Point every element at its properties (the vec may have moved while growing). */
    ply_element* es = h->elements.data;
    ply_property* ps = h->props.data;
    size_t k = 0;
    for (size_t i = 0; i < h->elements.count; i++) {
        es[i].props = ps ? ps + k : NULL; /* no property at all: no array (NULL + 0 is UB) */
        k += es[i].prop_count;
    }
    h->data_offset = (size_t)(t.p - src->data);
    h->data_line = t.line;
    return ADV_OK;
}

/* Every element's count times its smallest encoding against the bytes after the header, so
 * that a count the file cannot hold is refused before it is allocated or looped over. */
static adv_result check_counts(const adv__mesh_source* src, const ply_header* h)
{
    const ply_element* es = h->elements.data;
    uint64_t need = 0, avail = src->size - h->data_offset;
    for (size_t i = 0; i < h->elements.count; i++) {
        const ply_element* e = &es[i];
        bool mesh_element = strcmp(e->name, "vertex") == 0 || strcmp(e->name, "face") == 0;
        if (mesh_element && e->count > ADV__MESH_MAX_COUNT)
            return adv__fail_at(
                ADV_ERR_LIMIT, src->name, e->line, "%llu %s elements exceed the limit of %llu",
                (unsigned long long)e->count, e->name, (unsigned long long)ADV__MESH_MAX_COUNT);
        uint64_t min = 0; /* bytes */
        for (size_t k = 0; k < e->prop_count; k++)
            min += h->ascii ? 2
                            : (e->props[k].count_type ? e->props[k].count_type->size
                                                      : e->props[k].type->size);
        uint64_t bytes = mul_add_sat(e->count, min, 0);
        need = need + bytes < need ? UINT64_MAX : need + bytes;
        /* An ASCII file's last value needs no separator after it. */
        if (need > avail + (h->ascii ? 1 : 0))
            return adv__fail_at(ADV_ERR_FORMAT, src->name, e->line,
                                "the header declares %llu %s elements (at least %llu bytes "
                                "each), more than the %llu bytes after the header can hold "
                                "(truncated file?)",
                                (unsigned long long)e->count, e->name, (unsigned long long)min,
                                (unsigned long long)avail);
    }
    return ADV_OK;
}

/* ==== values ================================================================================== */

/* The next token of an ASCII body, across lines. */
static size_t ascii_token(ply_reader* rd, const char** tok)
{
    for (;;) {
        size_t n = adv__text_token(&rd->t, tok);
        if (n)
            return n;
        if (rd->t.p == rd->t.end)
            return 0;
        adv__text_next_line(&rd->t);
    }
}

static uint64_t load_uint(const unsigned char* p, unsigned size, bool big_endian)
{
    uint64_t v = 0;
    for (unsigned i = 0; i < size; i++)
        v |= (uint64_t)p[big_endian ? i : size - 1 - i] << (8 * (size - 1 - i));
    return v;
}

/* One scalar of type ty; elem and index name the place in messages. */
static adv_result read_value(ply_reader* rd, const ply_type* ty, ply_value* v, const char* elem,
                             uint64_t index)
{
    const adv__mesh_source* src = rd->src;
    if (rd->ascii) {
        const char* tok;
        size_t len = ascii_token(rd, &tok);
        if (len == 0)
            return adv__fail_at(ADV_ERR_FORMAT, src->name, rd->t.line,
                                "truncated file (%s %llu is incomplete)", elem,
                                (unsigned long long)index);
        char what[64];
        snprintf(what, sizeof what, "%s %llu value", elem, (unsigned long long)index);
        adv__num_status s;
        if (ty->kind == PLY_FLOAT) {
            float f = 0.0f;
            s = adv__parse_float(tok, len, &f);
            v->d = f;
            v->i = 0;
        } else {
            s = adv__parse_int(tok, len, &v->i);
            if (s == ADV__NUM_OK) {
                int64_t lo = ty->kind == PLY_INT ? -((int64_t)1 << (8 * ty->size - 1)) : 0;
                int64_t hi = ty->kind == PLY_INT ? ((int64_t)1 << (8 * ty->size - 1)) - 1
                                                 : (int64_t)(((uint64_t)1 << (8 * ty->size)) - 1);
                if (v->i < lo || v->i > hi)
                    s = ADV__NUM_OUT_OF_RANGE;
            }
            v->d = (double)v->i;
        }
        if (s != ADV__NUM_OK)
            return adv__bad_number(src->name, rd->t.line, s, what, tok, len);
        return ADV_OK;
    }
    if ((size_t)(rd->end - rd->p) < ty->size)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, 0, "truncated file (%s %llu is cut off)",
                            elem, (unsigned long long)index);
    uint64_t bits = load_uint(rd->p, ty->size, rd->big_endian);
    rd->p += ty->size;
    if (ty->kind == PLY_FLOAT) {
        if (ty->size == 4) {
            uint32_t b = (uint32_t)bits;
            float f;
            memcpy(&f, &b, 4);
            v->d = f;
        } else {
            memcpy(&v->d, &bits, 8);
        }
        v->i = 0;
    } else {
        if (ty->kind == PLY_INT && ty->size < 8 && (bits >> (8 * ty->size - 1)) & 1)
            bits |= ~(uint64_t)0 << (8 * ty->size); /* sign-extend */
        v->i = (int64_t)bits; /* sizes <= 4: exact, negative values sign-extended */
        v->d = (double)v->i;
    }
    return ADV_OK;
}

/* A list's length, checked against what the rest of the file can hold. */
static adv_result read_list_count(ply_reader* rd, const ply_property* p, const char* elem,
                                  uint64_t index, uint64_t* n)
{
    ply_value v;
    adv_result r = read_value(rd, p->count_type, &v, elem, index);
    if (r != ADV_OK)
        return r;
    if (v.i < 0)
        return adv__fail_at(ADV_ERR_FORMAT, rd->src->name, rd->ascii ? rd->t.line : 0,
                            "%s %llu has a list of negative length %lld", elem,
                            (unsigned long long)index, (long long)v.i);
    uint64_t left = rd->ascii ? (uint64_t)(rd->t.end - rd->t.p) + 1 : (uint64_t)(rd->end - rd->p);
    uint64_t each = rd->ascii ? 2 : p->type->size;
    if ((uint64_t)v.i > left / each)
        return adv__fail_at(ADV_ERR_FORMAT, rd->src->name, rd->ascii ? rd->t.line : 0,
                            "truncated file (%s %llu has a list of %lld values, more than "
                            "the rest of the file holds)",
                            elem, (unsigned long long)index, (long long)v.i);
    *n = (uint64_t)v.i;
    return ADV_OK;
}

/* A float for the mesh from a value of a float or integer property (integers as numbers,
 * not scaled: a coordinate stored as int is that many units). */
static adv_result mesh_float(ply_reader* rd, double d, float* out, const char* elem, uint64_t index)
{
    if (fabs(d) > FLT_MAX && isfinite(d))
        return adv__fail_at(ADV_ERR_FORMAT, rd->src->name, rd->ascii ? rd->t.line : 0,
                            "%s %llu has a value (%g) out of float range", elem,
                            (unsigned long long)index, d);
    *out = (float)d; /* NaN and inf stay so: adv_mesh_validate names them */
    return ADV_OK;
}

/* Integer colours are scaled from their type's full range to [0, 1]. */
static double colour_scale(const ply_type* ty)
{
    if (ty->kind == PLY_FLOAT)
        return 1.0;
    unsigned bits = 8 * ty->size - (ty->kind == PLY_INT ? 1 : 0);
    return 1.0 / (double)(((uint64_t)1 << bits) - 1);
}

typedef struct vertex_layout {
    bool normals, texcoords, colors, alpha;
} vertex_layout;

static vertex_layout layout_of(const ply_element* e)
{
    bool seen[R_COUNT] = { false };
    for (size_t k = 0; k < e->prop_count; k++)
        seen[e->props[k].role] = true;
    return (vertex_layout){ .normals = seen[R_NX] && seen[R_NY] && seen[R_NZ],
                            .texcoords = seen[R_U] && seen[R_V],
                            .colors = seen[R_RED] && seen[R_GREEN] && seen[R_BLUE],
                            .alpha = seen[R_ALPHA] };
}

static adv_result skip_list(ply_reader* rd, const ply_property* p, const char* elem, uint64_t index)
{
    uint64_t n;
    adv_result r = read_list_count(rd, p, elem, index, &n);
    ply_value v;
    if (r == ADV_OK && !rd->ascii) {
        rd->p += n * p->type->size; /* read_list_count checked that it is there */
        return ADV_OK;
    }
    for (uint64_t i = 0; r == ADV_OK && i < n; i++)
        r = read_value(rd, p->type, &v, elem, index);
    return r;
}

static adv_result read_vertices(ply_reader* rd, const ply_element* e, adv_mesh* m,
                                vertex_layout lay)
{
    for (uint64_t i = 0; i < e->count; i++) {
        float* pos = m->positions + 3 * i;
        for (size_t k = 0; k < e->prop_count; k++) {
            const ply_property* p = &e->props[k];
            if (p->count_type) {
                adv_result r = skip_list(rd, p, "vertex", i);
                if (r != ADV_OK)
                    return r;
                continue;
            }
            ply_value v;
            adv_result r = read_value(rd, p->type, &v, "vertex", i);
            if (r != ADV_OK)
                return r;
            float* dst = NULL;
            double scale = 1.0;
            switch (p->role) {
            case R_X:
            case R_Y:
            case R_Z: dst = pos + (p->role - R_X); break;
            case R_NX:
            case R_NY:
            case R_NZ: dst = lay.normals ? m->normals + 3 * i + (p->role - R_NX) : NULL; break;
            case R_U:
            case R_V: dst = lay.texcoords ? m->texcoords + 2 * i + (p->role - R_U) : NULL; break;
            case R_RED:
            case R_GREEN:
            case R_BLUE:
            case R_ALPHA:
                dst = lay.colors ? m->colors + 4 * i + (p->role - R_RED) : NULL;
                scale = colour_scale(p->type);
                break;
            default: break;
            }
            if (dst && (r = mesh_float(rd, v.d * scale, dst, "vertex", i)) != ADV_OK)
                return r;
        }
        if (lay.colors && !lay.alpha)
            m->colors[4 * i + 3] = 1.0f;
    }
    return ADV_OK;
}

static adv_result read_faces(ply_reader* rd, const ply_element* e, adv__vec* indices,
                             uint32_t* offsets)
{
    offsets[0] = 0;
    for (uint64_t i = 0; i < e->count; i++) {
        for (size_t k = 0; k < e->prop_count; k++) {
            const ply_property* p = &e->props[k];
            adv_result r;
            if (p->role != R_INDICES) {
                ply_value v;
                r = p->count_type ? skip_list(rd, p, "face", i)
                                  : read_value(rd, p->type, &v, "face", i);
                if (r != ADV_OK)
                    return r;
                continue;
            }
            uint64_t n;
            if ((r = read_list_count(rd, p, "face", i, &n)) != ADV_OK)
                return r;
            if (n < 3)
                return adv__fail_at(ADV_ERR_FORMAT, rd->src->name, rd->ascii ? rd->t.line : 0,
                                    "face %llu has %llu vertices; a face needs at least 3",
                                    (unsigned long long)i, (unsigned long long)n);
            if (n > ADV__MESH_MAX_COUNT - indices->count)
                return adv__fail_at(ADV_ERR_LIMIT, rd->src->name, 0,
                                    "more than %llu vertex indices in all",
                                    (unsigned long long)ADV__MESH_MAX_COUNT);
            uint32_t* dst = adv__vec_push(indices, (size_t)n);
            if (!dst)
                return adv__fail_at(ADV_ERR_OUT_OF_MEMORY, rd->src->name, 0, "out of memory");
            for (uint64_t j = 0; j < n; j++) {
                ply_value v;
                if ((r = read_value(rd, p->type, &v, "face", i)) != ADV_OK)
                    return r;
                if (v.i < 0 || (uint64_t)v.i > UINT32_MAX)
                    return adv__fail_at(ADV_ERR_FORMAT, rd->src->name, rd->ascii ? rd->t.line : 0,
                                        "face %llu has a vertex index of %lld",
                                        (unsigned long long)i, (long long)v.i);
                dst[j] = (uint32_t)v.i; /* against the vertex count: adv_mesh_validate */
            }
        }
        offsets[i + 1] = (uint32_t)indices->count;
    }
    return ADV_OK;
}

static adv_result skip_element(ply_reader* rd, const ply_element* e)
{
    bool fixed = !rd->ascii;
    uint64_t size = 0;
    for (size_t k = 0; k < e->prop_count; k++) {
        fixed &= !e->props[k].count_type;
        size += e->props[k].type->size;
    }
    if (e->prop_count == 0)
        return ADV_OK;
    if (fixed) {
        if (e->count > (uint64_t)(rd->end - rd->p) / size)
            return adv__fail_at(ADV_ERR_FORMAT, rd->src->name, 0,
                                "truncated file (%llu %s elements of %llu bytes do not fit)",
                                (unsigned long long)e->count, e->name, (unsigned long long)size);
        rd->p += e->count * size;
        return ADV_OK;
    }
    for (uint64_t i = 0; i < e->count; i++)
        for (size_t k = 0; k < e->prop_count; k++) {
            ply_value v;
            adv_result r = e->props[k].count_type
                               ? skip_list(rd, &e->props[k], e->name, i)
                               : read_value(rd, e->props[k].type, &v, e->name, i);
            if (r != ADV_OK)
                return r;
        }
    return ADV_OK;
}

static adv_result read_body(const adv__mesh_source* src, const ply_header* h, adv_mesh* out)
{
    const ply_element* es = h->elements.data;
    const ply_element *ve = NULL, *fe = NULL;
    for (size_t i = 0; i < h->elements.count; i++) {
        const ply_element** slot = strcmp(es[i].name, "vertex") == 0 ? &ve
                                   : strcmp(es[i].name, "face") == 0 ? &fe
                                                                     : NULL;
        if (!slot)
            continue;
        if (*slot)
            return adv__fail_at(ADV_ERR_FORMAT, src->name, es[i].line, "a second %s element",
                                es[i].name);
        *slot = &es[i];
    }
    if (!ve)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, 0, "no vertex element");
    bool xyz[3] = { false, false, false };
    for (size_t k = 0; k < ve->prop_count; k++)
        if (ve->props[k].role >= R_X && ve->props[k].role <= R_Z)
            xyz[ve->props[k].role - R_X] = true;
    for (int c = 0; c < 3; c++)
        if (!xyz[c])
            return adv__fail_at(ADV_ERR_FORMAT, src->name, ve->line,
                                "the vertex element has no %c property", "xyz"[c]);
    bool has_indices = false;
    for (size_t k = 0; fe && k < fe->prop_count; k++)
        has_indices |= fe->props[k].role == R_INDICES;
    if (fe && !has_indices)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, fe->line,
                            "the face element has no vertex_indices list");

    vertex_layout lay = layout_of(ve);
    uint32_t attribs = (lay.normals ? ADV_MESH_NORMALS : 0u) |
                       (lay.texcoords ? ADV_MESH_TEXCOORDS : 0u) |
                       (lay.colors ? ADV_MESH_COLORS : 0u);
    uint64_t faces = fe ? fe->count : 0;
    /* The vertex arrays now, at their final size; the indices once they are counted. */
    adv_mesh verts;
    adv_result r = adv__mesh_alloc(&verts, src->name, ve->count, attribs, faces, 0, src->allocator);
    if (r != ADV_OK)
        return r;
    adv__vec indices = adv__vec_make(sizeof(uint32_t), src->allocator);
    ply_reader rd = {
        .src = src,
        .ascii = h->ascii,
        .big_endian = h->big_endian,
        .p = (const unsigned char*)src->data + h->data_offset,
        .end = (const unsigned char*)src->data + src->size,
        .t = { .p = src->data + h->data_offset, .end = src->data + src->size, .line = h->data_line }
    };
    for (size_t i = 0; r == ADV_OK && i < h->elements.count; i++) {
        if (&es[i] == ve)
            r = read_vertices(&rd, ve, &verts, lay);
        else if (&es[i] == fe)
            r = read_faces(&rd, fe, &indices, verts.face_offsets);
        else
            r = skip_element(&rd, &es[i]);
    }
    if (r == ADV_OK) {
        *out = verts;
        out->indices = NULL;
        if (indices.count) {
            out->indices = adv_alloc(src->allocator, indices.count * sizeof(uint32_t));
            if (!out->indices)
                r = adv__fail_at(ADV_ERR_OUT_OF_MEMORY, src->name, 0, "out of memory");
            else
                memcpy(out->indices, indices.data, indices.count * sizeof(uint32_t));
        }
        if (r != ADV_OK)
            adv_mesh_deinit(out);
    } else {
        adv_mesh_deinit(&verts);
    }
    adv__vec_free(&indices);
    return r;
}

adv_result adv__load_ply(const adv__mesh_source* src, adv_mesh* out)
{
    ply_header h = { .elements = adv__vec_make(sizeof(ply_element), src->allocator),
                     .props = adv__vec_make(sizeof(ply_property), src->allocator) };
    adv_result r = read_header(src, &h);
    if (r == ADV_OK)
        r = check_counts(src, &h);
    if (r == ADV_OK)
        r = read_body(src, &h, out);
    adv__vec_free(&h.elements);
    adv__vec_free(&h.props);
    return r;
}

/* ==== writing ================================================================================= */

static void put_f32(FILE* fp, float f)
{
    uint32_t b;
    memcpy(&b, &f, 4);
    unsigned char le[4];
    adv__put_le32(le, b);
    fwrite(le, 1, 4, fp);
}

static unsigned char colour_byte(float c)
{
    c = c < 0.0f ? 0.0f : c > 1.0f ? 1.0f : c;
    return (unsigned char)lrintf(c * 255.0f);
}

adv_result adv__save_ply(FILE* fp, const adv_mesh* m, const char* path, bool ascii)
{
    (void)path;
    uint32_t largest = 0;
    for (size_t f = 0; f < m->face_count; f++)
        largest = adv_mesh_face_size(m, f) > largest ? adv_mesh_face_size(m, f) : largest;
    bool wide = largest > 255; /* a uchar count holds up to 255 vertices */
    fprintf(fp, "ply\nformat %s 1.0\ncomment written by advgl\n",
            ascii ? "ascii" : "binary_little_endian");
    fprintf(fp, "element vertex %zu\nproperty float x\nproperty float y\nproperty float z\n",
            m->vertex_count);
    if (m->normals)
        fputs("property float nx\nproperty float ny\nproperty float nz\n", fp);
    if (m->texcoords)
        fputs("property float s\nproperty float t\n", fp);
    if (m->colors)
        fputs("property uchar red\nproperty uchar green\nproperty uchar blue\n"
              "property uchar alpha\n",
              fp);
    fprintf(fp, "element face %zu\nproperty list %s uint vertex_indices\nend_header\n",
            m->face_count, wide ? "uint" : "uchar");
    for (size_t v = 0; v < m->vertex_count; v++) {
        float vals[8];
        int n = 0;
        for (int k = 0; k < 3; k++)
            vals[n++] = m->positions[3 * v + k];
        for (int k = 0; m->normals && k < 3; k++)
            vals[n++] = m->normals[3 * v + k];
        for (int k = 0; m->texcoords && k < 2; k++)
            vals[n++] = m->texcoords[2 * v + k];
        for (int k = 0; k < n; k++) {
            if (ascii)
                fprintf(fp, k ? " %.9g" : "%.9g", (double)vals[k]);
            else
                put_f32(fp, vals[k]);
        }
        for (int k = 0; m->colors && k < 4; k++) {
            unsigned char c = colour_byte(m->colors[4 * v + k]);
            if (ascii)
                fprintf(fp, " %u", (unsigned)c);
            else
                fputc(c, fp);
        }
        if (ascii)
            fputc('\n', fp);
    }
    for (size_t f = 0; f < m->face_count; f++) {
        uint32_t n = adv_mesh_face_size(m, f);
        const uint32_t* idx = adv_mesh_face(m, f);
        if (ascii) {
            fprintf(fp, "%u", (unsigned)n);
            for (uint32_t i = 0; i < n; i++)
                fprintf(fp, " %u", (unsigned)idx[i]);
            fputc('\n', fp);
            continue;
        }
        unsigned char le[4];
        if (wide) {
            adv__put_le32(le, n);
            fwrite(le, 1, 4, fp);
        } else {
            fputc((int)n, fp);
        }
        for (uint32_t i = 0; i < n; i++) {
            adv__put_le32(le, idx[i]);
            fwrite(le, 1, 4, fp);
        }
    }
    return ADV_OK;
}
