/* advgl_io: Wavefront OBJ, read and written here (assimp's reader gives every face corner a
 * vertex of its own; see advgl/mesh_io.h for the rules). */
#include "io/mesh_format.h"
#include "io/mesh_io_obj.h"

#include <stdio.h>
#include <string.h>

#define NONE UINT32_MAX

typedef struct corner {
    uint32_t v, t, n; /* 0-based, NONE when absent */
} corner;

typedef struct obj_data {
    adv__vec pos, col, tex, nrm; /* floats: 3, 4, 2, 3 per element */
    adv__vec corners;            /* corner */
    adv__vec face_sizes;         /* uint32_t */
    adv__vec face_lines;         /* size_t, for messages after the whole file is read */
    size_t colored;              /* v lines with a colour */
    size_t skipped;              /* l and p lines */
} obj_data;

static void obj_free(obj_data* o)
{
    adv__vec* all[] = { &o->pos,     &o->col,        &o->tex,       &o->nrm,
                        &o->corners, &o->face_sizes, &o->face_lines };
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        adv__vec_free(all[i]);
}

/* End of the logical line; a backslash before the newline continues it on the next. */
static bool obj_at_eol(adv__text* t)
{
    for (;;) {
        if (adv__text_at_eol(t))
            return true;
        if (*t->p != '\\')
            return false;
        adv__text look = *t;
        look.p++;
        if (!adv__text_at_eol(&look) || look.p == look.end || *look.p != '\n')
            return false;
        *t = look;
        adv__text_next_line(t);
    }
}

static size_t obj_token(adv__text* t, const char** tok)
{
    if (obj_at_eol(t)) {
        *tok = t->p;
        return 0;
    }
    size_t n = adv__text_token(t, tok);
    if (n > 1 && (*tok)[n - 1] == '\\') {
        adv__text look = *t;
        if (adv__text_at_eol(&look) && look.p < look.end && *look.p == '\n') {
            t->p--; /* leave the backslash for obj_at_eol */
            n--;
        }
    }
    return n;
}

static adv_result oom(const adv__mesh_source* src, size_t line)
{
    return adv__fail_at(ADV_ERR_OUT_OF_MEMORY, src->name, line, "out of memory");
}

/* Up to max numbers of the rest of the line into v; their count in *n. */
static adv_result read_numbers(const adv__mesh_source* src, adv__text* t, float* v, int max, int* n,
                               const char* what)
{
    *n = 0;
    for (;;) {
        const char* tok;
        size_t len = obj_token(t, &tok);
        if (len == 0)
            return ADV_OK;
        if (*n == max) {
            char q[48];
            return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line,
                                "%s has more than %d values ('%s')", what, max,
                                adv__quote(tok, len, q));
        }
        adv__num_status s = adv__parse_float(tok, len, &v[*n]);
        if (s != ADV__NUM_OK) {
            char value[48];
            snprintf(value, sizeof value, "%s value", what);
            return adv__bad_number(src->name, t->line, s, value, tok, len);
        }
        (*n)++;
    }
}

/* One index of a face corner: 1-based, or negative relative to the count so far. */
static adv_result resolve_index(const adv__mesh_source* src, size_t line, const char* tok,
                                size_t len, size_t count, const char* what, uint32_t* out)
{
    char q[48];
    int64_t i;
    adv__num_status s = adv__parse_int(tok, len, &i);
    if (s == ADV__NUM_NOT_A_NUMBER)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, line, "%s index '%s' is not an integer",
                            what, adv__quote(tok, len, q));
    if (s == ADV__NUM_OK && i == 0)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, line,
                            "%s index 0 is invalid (OBJ indices start at 1)", what);
    if (s == ADV__NUM_OK && i < 0 && (uint64_t)(-(i + 1)) < count) {
        *out = (uint32_t)(count - (size_t)(-(i + 1)) - 1);
        return ADV_OK;
    }
    if (s == ADV__NUM_OK && i > 0 && (uint64_t)i <= ADV__MESH_MAX_COUNT) {
        *out = (uint32_t)(i - 1); /* may refer forward: checked at the end of the file */
        return ADV_OK;
    }
    return adv__fail_at(ADV_ERR_FORMAT, src->name, line,
                        "%s index '%s' is out of range (%zu so far)", what, adv__quote(tok, len, q),
                        count);
}

static adv_result read_corner(const adv__mesh_source* src, const obj_data* o, size_t line,
                              const char* tok, size_t len, corner* c)
{
    const char* part[3] = { tok, NULL, NULL };
    size_t plen[3] = { len, 0, 0 };
    int parts = 1;
    for (size_t i = 0; i < len; i++) {
        if (tok[i] != '/')
            continue;
        if (parts == 3) {
            char q[48];
            return adv__fail_at(ADV_ERR_FORMAT, src->name, line,
                                "face corner '%s' has more than three parts",
                                adv__quote(tok, len, q));
        }
        plen[parts - 1] = (size_t)(tok + i - part[parts - 1]);
        part[parts] = tok + i + 1;
        plen[parts] = len - i - 1;
        parts++;
    }
    *c = (corner){ NONE, NONE, NONE };
    const adv__vec* counts[3] = { &o->pos, &o->tex, &o->nrm };
    static const char* const what[3] = { "vertex", "texture coordinate", "normal" };
    uint32_t* dst[3] = { &c->v, &c->t, &c->n };
    for (int k = 0; k < parts; k++) {
        if (plen[k] == 0) {
            if (k == 0)
                return adv__fail_at(ADV_ERR_FORMAT, src->name, line,
                                    "face corner without a vertex index");
            continue; /* "1//3": no texture coordinate */
        }
        adv_result r =
            resolve_index(src, line, part[k], plen[k], counts[k]->count, what[k], dst[k]);
        if (r != ADV_OK)
            return r;
    }
    return ADV_OK;
}

static adv_result read_face(const adv__mesh_source* src, adv__text* t, obj_data* o)
{
    size_t line = t->line, n = 0;
    for (;;) {
        const char* tok;
        size_t len = obj_token(t, &tok);
        if (len == 0)
            break;
        corner* c = adv__vec_push(&o->corners, 1);
        if (!c)
            return oom(src, line);
        adv_result r = read_corner(src, o, line, tok, len, c);
        if (r != ADV_OK)
            return r;
        n++;
    }
    if (n < 3)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, line,
                            "face has %zu vertices; a face needs at least 3", n);
    if (n > ADV__MESH_MAX_COUNT)
        return adv__fail_at(ADV_ERR_LIMIT, src->name, line, "face has too many vertices");
    uint32_t* size = adv__vec_push(&o->face_sizes, 1);
    size_t* at = adv__vec_push(&o->face_lines, 1);
    if (!size || !at)
        return oom(src, line);
    *size = (uint32_t)n;
    *at = line;
    return ADV_OK;
}

static adv_result read_line(const adv__mesh_source* src, adv__text* t, obj_data* o)
{
    const char* tok;
    size_t len = obj_token(t, &tok);
    float v[7];
    int n;
    adv_result r = ADV_OK;
#define IS(word) (len == sizeof(word) - 1 && memcmp(tok, word, len) == 0)
    if (IS("v")) {
        if ((r = read_numbers(src, t, v, 7, &n, "vertex")) != ADV_OK)
            return r;
        if (n != 3 && n != 4 && n != 6 && n != 7)
            return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line,
                                "vertex has %d values; expected x y z [w] or x y z r g b [a]", n);
        float* p = adv__vec_push(&o->pos, 1);
        float* c = adv__vec_push(&o->col, 1);
        if (!p || !c)
            return oom(src, t->line);
        memcpy(p, v, 3 * sizeof(float));
        c[0] = c[1] = c[2] = 0.0f;
        c[3] = 1.0f;
        if (n >= 6) {
            memcpy(c, v + 3, (size_t)(n - 3) * sizeof(float));
            o->colored++;
        }
    } else if (IS("vt")) {
        if ((r = read_numbers(src, t, v, 3, &n, "texture coordinate")) != ADV_OK)
            return r;
        if (n < 1)
            return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line,
                                "texture coordinate has no values");
        float* p = adv__vec_push(&o->tex, 1);
        if (!p)
            return oom(src, t->line);
        p[0] = v[0];
        p[1] = n > 1 ? v[1] : 0.0f;
    } else if (IS("vn")) {
        if ((r = read_numbers(src, t, v, 3, &n, "normal")) != ADV_OK)
            return r;
        if (n != 3)
            return adv__fail_at(ADV_ERR_FORMAT, src->name, t->line,
                                "normal has %d values; expected 3", n);
        float* p = adv__vec_push(&o->nrm, 1);
        if (!p)
            return oom(src, t->line);
        memcpy(p, v, 3 * sizeof(float));
    } else if (IS("f") || IS("fo")) {
        r = read_face(src, t, o);
    } else if (IS("l") || IS("p")) {
        o->skipped++;
    }
    /* Anything else (o, g, s, usemtl, mtllib, vp, curves, surfaces) is not geometry that an
     * adv_mesh holds. */
#undef IS
    return r;
}

/* Corner ids sorted by (v, t, n) with a stable merge sort. */
static bool corner_less(const corner* a, const corner* b)
{
    if (a->v != b->v)
        return a->v < b->v;
    if (a->t != b->t)
        return a->t < b->t;
    return a->n < b->n;
}

/* Sort the corner ids[0..n) by corner_less: a stable bottom-up merge sort (so equal corners
 * keep their order); tmp holds n ids. */
static void sort_corners(uint32_t* ids, uint32_t* tmp, size_t n, const corner* c)
{
    for (size_t width = 1; width < n; width *= 2) {
        for (size_t lo = 0; lo < n; lo += 2 * width) {
            size_t mid = lo + width < n ? lo + width : n;
            size_t hi = lo + 2 * width < n ? lo + 2 * width : n;
            size_t i = lo, j = mid, k = lo;
            while (i < mid && j < hi)
                tmp[k++] = corner_less(&c[ids[j]], &c[ids[i]]) ? ids[j++] : ids[i++];
            while (i < mid)
                tmp[k++] = ids[i++];
            while (j < hi)
                tmp[k++] = ids[j++];
        }
        memcpy(ids, tmp, n * sizeof *ids);
        if (width > SIZE_MAX / 4)
            break;
    }
}

/* Every corner's indices against the final counts (forward references are allowed). */
static adv_result check_corners(const adv__mesh_source* src, const obj_data* o)
{
    const corner* c = o->corners.data;
    const uint32_t* sizes = o->face_sizes.data;
    const size_t* lines = o->face_lines.data;
    size_t k = 0;
    for (size_t f = 0; f < o->face_sizes.count; f++)
        for (uint32_t i = 0; i < sizes[f]; i++, k++) {
            const uint32_t idx[3] = { c[k].v, c[k].t, c[k].n };
            const size_t count[3] = { o->pos.count, o->tex.count, o->nrm.count };
            static const char* const what[3] = { "vertex", "texture coordinate", "normal" };
            for (int a = 0; a < 3; a++)
                if (idx[a] != NONE && idx[a] >= count[a])
                    return adv__fail_at(ADV_ERR_FORMAT, src->name, lines[f],
                                        "%s index %llu is out of range (%zu in the file)", what[a],
                                        (unsigned long long)idx[a] + 1, count[a]);
        }
    return ADV_OK;
}

/* Vertices from the distinct corners (see the header), then the mesh. */
static adv_result build(const adv__mesh_source* src, obj_data* o, adv_mesh* out)
{
    corner* c = o->corners.data;
    size_t nc = o->corners.count;
    bool any_t = false, all_t = nc > 0, any_n = false, all_n = nc > 0;
    for (size_t k = 0; k < nc; k++) {
        any_t |= c[k].t != NONE;
        all_t &= c[k].t != NONE;
        any_n |= c[k].n != NONE;
        all_n &= c[k].n != NONE;
    }
    if (any_t && !all_t)
        adv_logf(ADV_LOG_WARN,
                 "%s: some face corners have no texture coordinate; texture "
                 "coordinates are not loaded",
                 src->name);
    if (any_n && !all_n)
        adv_logf(ADV_LOG_WARN, "%s: some face corners have no normal; normals are not loaded",
                 src->name);
    bool has_c = o->colored > 0 && o->colored == o->pos.count;
    if (o->colored > 0 && !has_c)
        adv_logf(ADV_LOG_WARN, "%s: %zu of %zu vertices have a colour; colours are not loaded",
                 src->name, o->colored, o->pos.count);
    if (o->skipped)
        adv_logf(ADV_LOG_WARN, "%s: %zu line and point elements skipped (not faces)", src->name,
                 o->skipped);
    for (size_t k = 0; k < nc; k++) {
        if (!all_t)
            c[k].t = NONE;
        if (!all_n)
            c[k].n = NONE;
    }

    adv_result r = ADV_OK;
    uint32_t* ids = adv_calloc(src->allocator, nc ? nc : 1, sizeof *ids);
    uint32_t* tmp = adv_calloc(src->allocator, nc ? nc : 1, sizeof *tmp);
    adv__vec verts = adv__vec_make(sizeof(corner), src->allocator); /* (v, t, n) per vertex */
    if (!ids || !tmp) {
        r = oom(src, 0);
        goto done;
    }
    for (size_t k = 0; k < nc; k++)
        ids[k] = (uint32_t)k;
    sort_corners(ids, tmp, nc, c);
    /* tmp[corner] = its vertex; vertices in order of v, unused v lines included. */
    size_t k = 0;
    for (size_t v = 0; v < o->pos.count; v++) {
        if (k == nc || c[ids[k]].v != v) {
            corner* d = adv__vec_push(&verts, 1);
            if (!d) {
                r = oom(src, 0);
                goto done;
            }
            *d = (corner){ (uint32_t)v, NONE, NONE };
            continue;
        }
        while (k < nc && c[ids[k]].v == v) {
            size_t run = k;
            corner* d = adv__vec_push(&verts, 1);
            if (!d) {
                r = oom(src, 0);
                goto done;
            }
            *d = c[ids[k]];
            while (k < nc && !corner_less(&c[ids[run]], &c[ids[k]]))
                tmp[ids[k++]] = (uint32_t)(verts.count - 1);
        }
    }
    uint32_t attribs = (all_t ? ADV_MESH_TEXCOORDS : 0u) | (all_n ? ADV_MESH_NORMALS : 0u) |
                       (has_c ? ADV_MESH_COLORS : 0u);
    r = adv__mesh_alloc(out, src->name, verts.count, attribs, o->face_sizes.count, nc,
                        src->allocator);
    if (r != ADV_OK)
        goto done;
    const corner* vv = verts.data;
    const float *pos = o->pos.data, *tex = o->tex.data, *nrm = o->nrm.data, *col = o->col.data;
    for (size_t v = 0; v < verts.count; v++) {
        memcpy(out->positions + 3 * v, pos + 3 * (size_t)vv[v].v, 3 * sizeof(float));
        if (all_t && vv[v].t != NONE)
            memcpy(out->texcoords + 2 * v, tex + 2 * (size_t)vv[v].t, 2 * sizeof(float));
        if (all_n && vv[v].n != NONE)
            memcpy(out->normals + 3 * v, nrm + 3 * (size_t)vv[v].n, 3 * sizeof(float));
        if (has_c)
            memcpy(out->colors + 4 * v, col + 4 * (size_t)vv[v].v, 4 * sizeof(float));
    }
    const uint32_t* sizes = o->face_sizes.data;
    out->face_offsets[0] = 0;
    for (size_t f = 0; f < o->face_sizes.count; f++)
        out->face_offsets[f + 1] = out->face_offsets[f] + sizes[f];
    if (nc)
        memcpy(out->indices, tmp, nc * sizeof(uint32_t));
done:
    adv_free(src->allocator, ids);
    adv_free(src->allocator, tmp);
    adv__vec_free(&verts);
    return r;
}

adv_result adv__load_obj(const adv__mesh_source* src, adv_mesh* out)
{
    const adv_allocator* a = src->allocator;
    obj_data o = { .pos = adv__vec_make(3 * sizeof(float), a),
                   .col = adv__vec_make(4 * sizeof(float), a),
                   .tex = adv__vec_make(2 * sizeof(float), a),
                   .nrm = adv__vec_make(3 * sizeof(float), a),
                   .corners = adv__vec_make(sizeof(corner), a),
                   .face_sizes = adv__vec_make(sizeof(uint32_t), a),
                   .face_lines = adv__vec_make(sizeof(size_t), a) };
    adv__text t = { .p = src->data, .end = src->data + src->size, .line = 1, .comment = '#' };
    adv_result r = ADV_OK;
    while (r == ADV_OK && t.p < t.end) {
        r = read_line(src, &t, &o);
        if (r == ADV_OK)
            adv__text_next_line(&t);
    }
    if (r == ADV_OK && (o.pos.count > ADV__MESH_MAX_COUNT || o.corners.count > ADV__MESH_MAX_COUNT))
        r = adv__fail_at(ADV_ERR_LIMIT, src->name, 0, "more than %llu vertices or face corners",
                         (unsigned long long)ADV__MESH_MAX_COUNT);
    if (r == ADV_OK)
        r = check_corners(src, &o);
    if (r == ADV_OK)
        r = build(src, &o, out);
    obj_free(&o);
    return r;
}

/* ==== writing ================================================================================= */

adv_result adv__save_obj(FILE* fp, const adv_mesh* m, const char* path)
{
    (void)path;
    fprintf(fp, "# advgl: %zu vertices, %zu faces\n", m->vertex_count, m->face_count);
    for (size_t v = 0; v < m->vertex_count; v++) {
        const float* p = m->positions + 3 * v;
        if (m->colors) {
            const float* c = m->colors + 4 * v;
            fprintf(fp, "v %.9g %.9g %.9g %.9g %.9g %.9g\n", (double)p[0], (double)p[1],
                    (double)p[2], (double)c[0], (double)c[1], (double)c[2]);
        } else {
            fprintf(fp, "v %.9g %.9g %.9g\n", (double)p[0], (double)p[1], (double)p[2]);
        }
    }
    for (size_t v = 0; m->texcoords && v < m->vertex_count; v++)
        fprintf(fp, "vt %.9g %.9g\n", (double)m->texcoords[2 * v], (double)m->texcoords[2 * v + 1]);
    for (size_t v = 0; m->normals && v < m->vertex_count; v++) {
        const float* n = m->normals + 3 * v;
        fprintf(fp, "vn %.9g %.9g %.9g\n", (double)n[0], (double)n[1], (double)n[2]);
    }
    for (size_t f = 0; f < m->face_count; f++) {
        fputc('f', fp);
        const uint32_t* idx = adv_mesh_face(m, f);
        for (uint32_t i = 0; i < adv_mesh_face_size(m, f); i++) {
            unsigned long k = (unsigned long)idx[i] + 1;
            if (m->texcoords && m->normals)
                fprintf(fp, " %lu/%lu/%lu", k, k, k);
            else if (m->texcoords)
                fprintf(fp, " %lu/%lu", k, k);
            else if (m->normals)
                fprintf(fp, " %lu//%lu", k, k);
            else
                fprintf(fp, " %lu", k);
        }
        fputc('\n', fp);
    }
    return ADV_OK;
}
