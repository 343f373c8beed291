/* advgl_io: STL (ASCII and binary), read and written here. A binary file's size must match
 * its triangle count exactly; an ASCII file must close its facets and its solid. */
#include "io/mesh_format.h"
#include "io/mesh_io_stl.h"

#include <math.h>
#include <string.h>

#define HEADER_SIZE 84u
#define FACET_SIZE  50u

static bool word_is(const char* tok, size_t len, const char* word)
{
    if (strlen(word) != len)
        return false;
    for (size_t i = 0; i < len; i++) {
        char c = tok[i] >= 'A' && tok[i] <= 'Z' ? (char)(tok[i] + 32) : tok[i];
        if (c != word[i])
            return false;
    }
    return true;
}

/* "solid" at the start (after blanks) and text after it: the ASCII variant. Binary files
 * whose 80-byte header happens to begin with "solid" have control bytes soon after. */
static bool looks_ascii(const char* d, size_t n)
{
    size_t i = 0;
    while (i < n && (adv__is_blank(d[i]) || d[i] == '\n'))
        i++;
    if (n - i < 5 || !word_is(d + i, 5, "solid"))
        return false;
    size_t scan = n < 1024 ? n : 1024;
    for (size_t k = 0; k < scan; k++) {
        unsigned char c = (unsigned char)d[k];
        if (c < 0x20 && !adv__is_blank((char)c) && c != '\n')
            return false;
    }
    return true;
}

static adv_result fill_triangles(const adv__mesh_source* src, const float* xyz, size_t triangles,
                                 adv_mesh* out)
{
    adv_result r = adv__mesh_alloc(out, src->name, 3 * (uint64_t)triangles, 0, triangles,
                                   3 * (uint64_t)triangles, src->allocator);
    if (r != ADV_OK)
        return r;
    if (triangles)
        memcpy(out->positions, xyz, triangles * 9 * sizeof(float));
    for (size_t i = 0; i < 3 * triangles; i++)
        out->indices[i] = (uint32_t)i;
    adv_mesh_set_uniform_faces(out, 3);
    return ADV_OK;
}

static adv_result load_binary(const adv__mesh_source* src, adv_mesh* out)
{
    if (src->size < HEADER_SIZE)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, 0,
                            "truncated binary STL (%zu bytes; the header alone is 84)", src->size);
    const unsigned char* d = (const unsigned char*)src->data;
    uint32_t n = adv__le32(d + 80);
    uint64_t expect = HEADER_SIZE + (uint64_t)FACET_SIZE * n;
    if (expect != src->size)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, 0,
                            "binary STL header declares %lu triangles (%llu bytes), but the "
                            "file has %zu bytes",
                            (unsigned long)n, (unsigned long long)expect, src->size);
    if (3 * (uint64_t)n > ADV__MESH_MAX_COUNT)
        return adv__fail_at(ADV_ERR_LIMIT, src->name, 0, "%lu triangles exceed the limit",
                            (unsigned long)n);
    adv_result r =
        adv__mesh_alloc(out, src->name, 3 * (uint64_t)n, 0, n, 3 * (uint64_t)n, src->allocator);
    if (r != ADV_OK)
        return r;
    for (uint32_t t = 0; t < n; t++) {
        const unsigned char* f = d + HEADER_SIZE + (size_t)t * FACET_SIZE + 12; /* skip normal */
        for (int k = 0; k < 9; k++) {
            uint32_t b = adv__le32(f + 4 * k);
            memcpy(out->positions + 9 * (size_t)t + k, &b, 4);
        }
    }
    for (size_t i = 0; i < 3 * (size_t)n; i++)
        out->indices[i] = (uint32_t)i;
    adv_mesh_set_uniform_faces(out, 3);
    return ADV_OK;
}

/* The next token of an ASCII STL, across lines. */
static size_t next_token(adv__text* t, const char** tok)
{
    for (;;) {
        size_t n = adv__text_token(t, tok);
        if (n || t->p == t->end)
            return n;
        adv__text_next_line(t);
    }
}

static adv_result expect_word(const adv__mesh_source* src, adv__text* t, const char* word,
                              const char* context)
{
    const char* tok;
    size_t len = next_token(t, &tok);
    if (word_is(tok, len, word))
        return ADV_OK;
    if (len == 0)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line, "truncated file (expected '%s' %s)",
                            word, context);
    char q[48];
    return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line, "expected '%s' %s, found '%s'", word,
                        context, adv__quote(tok, len, q));
}

static adv_result load_ascii(const adv__mesh_source* src, adv_mesh* out)
{
    adv__text t = { .p = src->data, .end = src->data + src->size, .line = 1 };
    adv__vec xyz = adv__vec_make(9 * sizeof(float), src->allocator);
    adv_result r = ADV_OK;
    const char* tok;
    size_t len;
    char q[48];
    bool in_solid = false;
    while (r == ADV_OK) {
        len = next_token(&t, &tok);
        if (len == 0) {
            if (in_solid)
                r = adv__fail_at(ADV_ERR_FORMAT, src->name, t.line, "truncated file (no endsolid)");
            break;
        }
        if (!in_solid) {
            if (!word_is(tok, len, "solid")) {
                r = adv__fail_at(ADV_ERR_FORMAT, src->name, t.line, "expected 'solid', found '%s'",
                                 adv__quote(tok, len, q));
                break;
            }
            in_solid = true;
            adv__text_next_line(&t); /* the solid's name */
            continue;
        }
        if (word_is(tok, len, "endsolid")) {
            in_solid = false;
            adv__text_next_line(&t);
            continue;
        }
        if (!word_is(tok, len, "facet")) {
            r = adv__fail_at(ADV_ERR_FORMAT, src->name, t.line,
                             "expected 'facet' or 'endsolid', found '%s'", adv__quote(tok, len, q));
            break;
        }
        size_t facet_line = t.line;
        if ((r = expect_word(src, &t, "normal", "after 'facet'")) != ADV_OK)
            break;
        for (int k = 0; k < 3 && r == ADV_OK; k++) { /* read, not kept: see the header */
            float ignored;
            len = next_token(&t, &tok);
            adv__num_status s = adv__parse_float(tok, len, &ignored);
            if (s == ADV__NUM_NOT_A_NUMBER)
                r = adv__bad_number(src->name, t.line, s, "facet normal", tok, len);
        }
        if (r != ADV_OK || (r = expect_word(src, &t, "outer", "after the normal")) != ADV_OK ||
            (r = expect_word(src, &t, "loop", "after 'outer'")) != ADV_OK)
            break;
        float v[12];
        int n = 0;
        for (;;) {
            len = next_token(&t, &tok);
            if (!word_is(tok, len, "vertex"))
                break;
            for (int k = 0; k < 3 && r == ADV_OK; k++) {
                float f = 0.0f;
                len = next_token(&t, &tok);
                adv__num_status s = adv__parse_float(tok, len, &f);
                if (s != ADV__NUM_OK)
                    r = adv__bad_number(src->name, t.line, s, "vertex coordinate", tok, len);
                else if (n < 4)
                    v[3 * n + k] = f;
            }
            if (r != ADV_OK)
                break;
            n++;
        }
        if (r != ADV_OK)
            break;
        if (!word_is(tok, len, "endloop")) {
            r = len ? adv__fail_at(ADV_ERR_FORMAT, src->name, t.line,
                                   "expected 'vertex' or 'endloop', found '%s'",
                                   adv__quote(tok, len, q))
                    : adv__fail_at(ADV_ERR_FORMAT, src->name, t.line,
                                   "truncated file (facet without 'endloop')");
            break;
        }
        if (n != 3) {
            r = adv__fail_at(ADV_ERR_FORMAT, src->name, facet_line,
                             "facet has %d vertices; STL facets are triangles", n);
            break;
        }
        if ((r = expect_word(src, &t, "endfacet", "after 'endloop'")) != ADV_OK)
            break;
        float* dst = adv__vec_push(&xyz, 1);
        if (!dst) {
            r = adv__fail_at(ADV_ERR_OUT_OF_MEMORY, src->name, t.line, "out of memory");
            break;
        }
        memcpy(dst, v, 9 * sizeof(float));
    }
    if (r == ADV_OK && 3 * (uint64_t)xyz.count > ADV__MESH_MAX_COUNT)
        r = adv__fail_at(ADV_ERR_LIMIT, src->name, 0, "%zu triangles exceed the limit", xyz.count);
    if (r == ADV_OK)
        r = fill_triangles(src, xyz.data, xyz.count, out);
    adv__vec_free(&xyz);
    return r;
}

adv_result adv__load_stl(const adv__mesh_source* src, adv_mesh* out)
{
    bool binary_size =
        src->size >= HEADER_SIZE &&
        HEADER_SIZE + (uint64_t)FACET_SIZE * adv__le32((const unsigned char*)src->data + 80) ==
            src->size;
    if (!binary_size && looks_ascii(src->data, src->size))
        return load_ascii(src, out);
    return load_binary(src, out);
}

/* ==== writing ================================================================================= */

static void facet_normal(const float* a, const float* b, const float* c, float n[3])
{
    double u[3], v[3];
    for (int k = 0; k < 3; k++) {
        u[k] = (double)b[k] - a[k];
        v[k] = (double)c[k] - a[k];
    }
    double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2],
           z = u[0] * v[1] - u[1] * v[0];
    double len = sqrt(x * x + y * y + z * z);
    if (!(len > 0.0) || !isfinite(len)) {
        n[0] = n[1] = n[2] = 0.0f;
        return;
    }
    n[0] = (float)(x / len);
    n[1] = (float)(y / len);
    n[2] = (float)(z / len);
}

adv_result adv__save_stl(FILE* fp, const adv_mesh* m, const char* path, bool ascii)
{
    size_t triangles;
    adv_result r = adv__fan_check(m, path, &triangles);
    if (r != ADV_OK)
        return r;
    if (ascii) {
        fputs("solid advgl\n", fp);
    } else {
        unsigned char header[HEADER_SIZE];
        memset(header, ' ', 80);
        memcpy(header, "binary STL written by advgl", 27); /* never "solid..." */
        adv__put_le32(header + 80, (uint32_t)triangles);
        fwrite(header, 1, sizeof header, fp);
    }
    for (size_t f = 0; f < m->face_count; f++) {
        const uint32_t* idx = adv_mesh_face(m, f);
        for (uint32_t i = 1; i + 1 < adv_mesh_face_size(m, f); i++) {
            const float* p[3] = { m->positions + 3 * (size_t)idx[0],
                                  m->positions + 3 * (size_t)idx[i],
                                  m->positions + 3 * (size_t)idx[i + 1] };
            float n[3];
            facet_normal(p[0], p[1], p[2], n);
            if (ascii) {
                fprintf(fp, "  facet normal %.9g %.9g %.9g\n    outer loop\n", (double)n[0],
                        (double)n[1], (double)n[2]);
                for (int k = 0; k < 3; k++)
                    fprintf(fp, "      vertex %.9g %.9g %.9g\n", (double)p[k][0], (double)p[k][1],
                            (double)p[k][2]);
                fputs("    endloop\n  endfacet\n", fp);
                continue;
            }
            unsigned char rec[FACET_SIZE];
            const float* vals[4] = { n, p[0], p[1], p[2] };
            for (int k = 0; k < 12; k++) {
                uint32_t b;
                memcpy(&b, vals[k / 3] + k % 3, 4);
                adv__put_le32(rec + 4 * k, b);
            }
            rec[48] = rec[49] = 0; /* attribute byte count */
            fwrite(rec, 1, sizeof rec, fp);
        }
    }
    if (ascii)
        fputs("endsolid advgl\n", fp);
    return ADV_OK;
}
