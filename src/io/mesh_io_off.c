/* advgl_io: Geomview OFF, read and written here (assimp has no OFF writer, and its reader
 * caps faces at 9 vertices and clamps bad indices instead of reporting them). */
#include "io/mesh_format.h"
#include "io/mesh_io_off.h"

#include <string.h>

#define MAX_VALUES 16 /* x y z w nx ny nz r g b a s t: 13 at most */

typedef struct off_flags {
    bool st, c, n, four, ndim;
} off_flags;

/* [ST][C][N][4][n]OFF, exactly the token. */
static bool parse_keyword(const char* tok, size_t len, off_flags* f, size_t* keyword_len)
{
    *f = (off_flags){ 0 };
    size_t i = 0;
    if (len - i >= 2 && memcmp(tok + i, "ST", 2) == 0) {
        f->st = true;
        i += 2;
    }
    if (i < len && tok[i] == 'C') {
        f->c = true;
        i++;
    }
    if (i < len && tok[i] == 'N') {
        f->n = true;
        i++;
    }
    if (i < len && tok[i] == '4') {
        f->four = true;
        i++;
    }
    if (i < len && tok[i] == 'n') {
        f->ndim = true;
        i++;
    }
    if (len - i < 3 || memcmp(tok + i, "OFF", 3) != 0)
        return false;
    *keyword_len = i + 3;
    return true;
}

bool adv__probe_off(const char* p, const char* end)
{
    adv__text t = { .p = p, .end = end, .line = 1, .comment = '#' };
    const char* tok;
    size_t len = adv__text_token(&t, &tok), klen = 0;
    off_flags f;
    return tok == p && parse_keyword(tok, len, &f, &klen) && klen == len;
}

/* The next token, skipping blank and comment lines. */
static size_t next_token(adv__text* t, const char** tok)
{
    for (;;) {
        size_t n = adv__text_token(t, tok);
        if (n || t->p == t->end)
            return n;
        adv__text_next_line(t);
    }
}

static adv_result read_count(const adv__mesh_source* src, adv__text* t, const char* tok, size_t len,
                             const char* what, uint64_t* out)
{
    int64_t v;
    adv__num_status s = adv__parse_int(tok, len, &v);
    if (len == 0)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line, "truncated header (no %s)", what);
    if (s == ADV__NUM_OUT_OF_RANGE || (s == ADV__NUM_OK && v > (int64_t)ADV__MESH_MAX_COUNT)) {
        char q[48];
        return adv__fail_at(ADV_ERR_LIMIT, src->name, t->line, "%s %s exceeds the limit of %llu",
                            what, adv__quote(tok, len, q), (unsigned long long)ADV__MESH_MAX_COUNT);
    }
    if (s != ADV__NUM_OK || v < 0) {
        char q[48];
        return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line, "%s '%s' is not a count", what,
                            adv__quote(tok, len, q));
    }
    *out = (uint64_t)v;
    return ADV_OK;
}

typedef struct off_header {
    off_flags flags;
    uint64_t vertices, faces;
} off_header;

static adv_result read_header(const adv__mesh_source* src, adv__text* t, off_header* h)
{
    const char* tok;
    size_t len = next_token(t, &tok);
    size_t klen = 0;
    char q[48];
    if (len == 0)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line, "no OFF header");
    if (parse_keyword(tok, len, &h->flags, &klen)) {
        if (klen < len) { /* "OFF8 6 0": a known glitch of some writers */
            tok += klen;
            len -= klen;
        } else {
            len = next_token(t, &tok);
        }
    } else if (tok[0] < '0' || tok[0] > '9') {
        return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line, "not an OFF file (header '%s')",
                            adv__quote(tok, len, q));
    }
    if (h->flags.ndim) {
        uint64_t dim;
        adv_result r = read_count(src, t, tok, len, "dimension", &dim);
        if (r != ADV_OK)
            return r;
        if (dim != 3)
            return adv__fail_at(ADV_ERR_UNSUPPORTED, src->name, t->line,
                                "%llu-dimensional OFF is not supported (only 3)",
                                (unsigned long long)dim);
        len = next_token(t, &tok);
    }
    uint64_t edges;
    adv_result r = read_count(src, t, tok, len, "vertex count", &h->vertices);
    if (r == ADV_OK) {
        len = next_token(t, &tok);
        r = read_count(src, t, tok, len, "face count", &h->faces);
    }
    if (r == ADV_OK) {
        len = next_token(t, &tok);
        r = read_count(src, t, tok, len, "edge count", &edges); /* not used */
    }
    if (r != ADV_OK)
        return r;
    /* Each vertex takes at least "0 0 0\n" and each face "3 0 1 2\n". */
    uint64_t avail = (uint64_t)(t->end - t->p) + 1;
    if (h->vertices > avail / 6 || h->faces > avail / 8 || h->vertices * 6 + h->faces * 8 > avail)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line,
                            "the header declares %llu vertices and %llu faces, more than the "
                            "%llu bytes after it can hold (truncated file?)",
                            (unsigned long long)h->vertices, (unsigned long long)h->faces,
                            (unsigned long long)avail - 1);
    adv__text_next_line(t);
    return ADV_OK;
}

static adv_result read_vertex(const adv__mesh_source* src, adv__text* t, const off_flags* f,
                              size_t v, adv_mesh* m, bool* big_colours)
{
    const char* tok;
    size_t len;
    /* Skip blank and comment lines before the vertex. */
    while (adv__text_at_eol(t) && t->p < t->end)
        adv__text_next_line(t);
    if (t->p == t->end)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line,
                            "truncated file (vertex %zu of %zu is missing)", v, m->vertex_count);
    float x[MAX_VALUES];
    int n = 0;
    while ((len = adv__text_token(t, &tok)) > 0) {
        if (n == MAX_VALUES)
            return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line,
                                "vertex %zu has more than %d values", v, MAX_VALUES);
        adv__num_status s = adv__parse_float(tok, len, &x[n]);
        if (s != ADV__NUM_OK)
            return adv__bad_number(src->name, t->line, s, "vertex value", tok, len);
        n++;
    }
    int need = 3 + (f->four ? 1 : 0) + (f->n ? 3 : 0) + (f->st ? 2 : 0);
    int colours = n - need;
    if (f->c ? (colours != 3 && colours != 4) : colours != 0)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line,
                            "vertex %zu has %d values; expected %d%s", v, n, need,
                            f->c ? " plus 3 or 4 colour values" : "");
    int k = 0;
    float w = 1.0f;
    if (f->four) {
        w = x[3];
        if (w == 0.0f)
            return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line,
                                "vertex %zu is at infinity (w = 0)", v);
    }
    for (int i = 0; i < 3; i++)
        m->positions[3 * v + i] = x[i] / w;
    k = f->four ? 4 : 3;
    if (f->n) {
        memcpy(m->normals + 3 * v, x + k, 3 * sizeof(float));
        k += 3;
    }
    if (f->c) {
        float* c = m->colors + 4 * v;
        c[3] = -1.0f; /* no alpha given: 1 once the scale of the file is known */
        for (int i = 0; i < colours; i++) {
            c[i] = x[k + i];
            *big_colours |= c[i] > 1.0f;
        }
        k += colours;
    }
    if (f->st)
        memcpy(m->texcoords + 2 * v, x + k, 2 * sizeof(float));
    adv__text_next_line(t);
    return ADV_OK;
}

static adv_result read_face(const adv__mesh_source* src, adv__text* t, size_t f, uint64_t vertices,
                            adv__vec* indices, uint32_t* offsets)
{
    const char* tok;
    size_t len = next_token(t, &tok);
    if (len == 0)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line,
                            "truncated file (face %zu is missing)", f);
    int64_t n;
    char q[48];
    adv__num_status s = adv__parse_int(tok, len, &n);
    if (s != ADV__NUM_OK)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line, "face %zu size '%s' is not a count",
                            f, adv__quote(tok, len, q));
    if (n < 3)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line,
                            "face %zu has %lld vertices; a face needs at least 3", f, (long long)n);
    if ((uint64_t)n > (uint64_t)(t->end - t->p) / 2)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line,
                            "truncated file (face %zu declares %lld vertices)", f, (long long)n);
    if ((uint64_t)n > ADV__MESH_MAX_COUNT - indices->count)
        return adv__fail_at(ADV_ERR_LIMIT, src->name, t->line, "too many vertex indices");
    uint32_t* dst = adv__vec_push(indices, (size_t)n);
    if (!dst)
        return adv__fail_at(ADV_ERR_OUT_OF_MEMORY, src->name, t->line, "out of memory");
    for (int64_t i = 0; i < n; i++) {
        int64_t idx;
        len = adv__text_token(t, &tok);
        if (len == 0)
            return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line,
                                "face %zu has %lld of its %lld vertex indices", f, (long long)i,
                                (long long)n);
        s = adv__parse_int(tok, len, &idx);
        if (s == ADV__NUM_NOT_A_NUMBER)
            return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line,
                                "face %zu index '%s' is not an integer", f,
                                adv__quote(tok, len, q));
        if (s != ADV__NUM_OK || idx < 0 || (uint64_t)idx >= vertices)
            return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line,
                                "face %zu index %s is out of range (%llu vertices)", f,
                                adv__quote(tok, len, q), (unsigned long long)vertices);
        dst[i] = (uint32_t)idx;
    }
    offsets[f + 1] = (uint32_t)indices->count;
    adv__text_next_line(t); /* a face colour, if any, is not kept */
    return ADV_OK;
}

adv_result adv__load_off(const adv__mesh_source* src, adv_mesh* out)
{
    adv__text t = { .p = src->data, .end = src->data + src->size, .line = 1, .comment = '#' };
    off_header h;
    adv_result r = read_header(src, &t, &h);
    if (r != ADV_OK)
        return r;
    uint32_t attribs = (h.flags.n ? ADV_MESH_NORMALS : 0u) | (h.flags.c ? ADV_MESH_COLORS : 0u) |
                       (h.flags.st ? ADV_MESH_TEXCOORDS : 0u);
    adv_mesh m;
    if ((r = adv__mesh_alloc(&m, src->name, h.vertices, attribs, h.faces, 0, src->allocator)) !=
        ADV_OK)
        return r;
    bool big_colours = false;
    for (size_t v = 0; r == ADV_OK && v < m.vertex_count; v++)
        r = read_vertex(src, &t, &h.flags, v, &m, &big_colours);
    for (size_t i = 0; r == ADV_OK && m.colors && i < 4 * m.vertex_count; i++) {
        if (i % 4 == 3 && m.colors[i] == -1.0f)
            m.colors[i] = 1.0f;
        else if (big_colours) /* 0..255 integers, as many writers use */
            m.colors[i] /= 255.0f;
    }
    adv__vec indices = adv__vec_make(sizeof(uint32_t), src->allocator);
    m.face_offsets[0] = 0;
    for (size_t f = 0; r == ADV_OK && f < m.face_count; f++)
        r = read_face(src, &t, f, h.vertices, &indices, m.face_offsets);
    if (r == ADV_OK && indices.count) {
        m.indices = adv_alloc(src->allocator, indices.count * sizeof(uint32_t));
        if (!m.indices)
            r = adv__fail_at(ADV_ERR_OUT_OF_MEMORY, src->name, 0, "out of memory");
        else
            memcpy(m.indices, indices.data, indices.count * sizeof(uint32_t));
    }
    adv__vec_free(&indices);
    if (r != ADV_OK) {
        adv_mesh_deinit(&m);
        return r;
    }
    *out = m;
    return ADV_OK;
}

/* ==== writing ================================================================================= */

adv_result adv__save_off(FILE* fp, const adv_mesh* m, const char* path)
{
    (void)path;
    fprintf(fp, "%s%s%sOFF\n%zu %zu 0\n", m->texcoords ? "ST" : "", m->colors ? "C" : "",
            m->normals ? "N" : "", m->vertex_count, m->face_count);
    for (size_t v = 0; v < m->vertex_count; v++) {
        const float* p = m->positions + 3 * v;
        fprintf(fp, "%.9g %.9g %.9g", (double)p[0], (double)p[1], (double)p[2]);
        for (int k = 0; m->normals && k < 3; k++)
            fprintf(fp, " %.9g", (double)m->normals[3 * v + k]);
        for (int k = 0; m->colors && k < 4; k++)
            fprintf(fp, " %.9g", (double)m->colors[4 * v + k]);
        for (int k = 0; m->texcoords && k < 2; k++)
            fprintf(fp, " %.9g", (double)m->texcoords[2 * v + k]);
        fputc('\n', fp);
    }
    for (size_t f = 0; f < m->face_count; f++) {
        uint32_t n = adv_mesh_face_size(m, f);
        const uint32_t* idx = adv_mesh_face(m, f);
        fprintf(fp, "%u", (unsigned)n);
        for (uint32_t i = 0; i < n; i++)
            fprintf(fp, " %u", (unsigned)idx[i]);
        fputc('\n', fp);
    }
    return ADV_OK;
}
