/* advgl_io: mesh files -- the public entry points (see advgl/mesh_io.h): reading the input
 * under its size cap, picking the format, the C numeric locale, validating and joining the
 * result, and the atomic save. The formats live in mesh_io_<format>.c. */
#include "io/mesh_io_internal.h"

#include <advgl/atomic_file.h>

#include <errno.h>
#include <float.h>
#include <locale.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define DEFAULT_MAX_FILE_SIZE ((uint64_t)1 << 30)

/* ==== messages ================================================================================ */

adv_result adv__mesh_fail(adv_result r, const char* name, size_t line, const char* fmt, ...)
{
    char msg[768];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (line)
        adv_logf(ADV_LOG_ERROR, "%s:%zu: %s", name, line, msg);
    else
        adv_logf(ADV_LOG_ERROR, "%s: %s", name, msg);
    return r;
}

const char* adv__mesh_quote(const char* s, size_t len, char out[48])
{
    size_t n = len > 40 ? 37 : len, k = 0;
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)s[i];
        out[k++] = c >= 0x20 && c < 0x7f && c != '\'' ? (char)c : '?';
    }
    if (n < len)
        for (int i = 0; i < 3; i++)
            out[k++] = '.';
    out[k] = 0;
    return out;
}

adv_result adv__mesh_bad_number(const adv__mesh_source* src, size_t line, adv__num_status s,
                                const char* what, const char* tok, size_t len)
{
    char q[48];
    if (len == 0)
        return adv__mesh_fail(ADV_ERR_FORMAT, src->name, line, "%s is missing", what);
    const char* why = s == ADV__NUM_NOT_FINITE    ? "is not finite"
                      : s == ADV__NUM_OUT_OF_RANGE ? "is out of range"
                                                   : "is not a number";
    return adv__mesh_fail(ADV_ERR_FORMAT, src->name, line, "%s '%s' %s", what,
                          adv__mesh_quote(tok, len, q), why);
}

/* ==== building ================================================================================ */

adv_result adv__mesh_alloc(adv_mesh* m, const char* name, uint64_t vertex_count, uint32_t attribs,
                           uint64_t face_count, uint64_t index_count,
                           const adv_allocator* allocator)
{
    *m = (adv_mesh){ 0 };
    if (vertex_count > ADV__MESH_MAX_COUNT || face_count > ADV__MESH_MAX_COUNT ||
        index_count > ADV__MESH_MAX_COUNT || vertex_count > SIZE_MAX / 16 ||
        index_count > SIZE_MAX / 4)
        return adv__mesh_fail(ADV_ERR_LIMIT, name, 0,
                              "%llu vertices, %llu faces and %llu indices exceed the limit of "
                              "%llu each", (unsigned long long)vertex_count,
                              (unsigned long long)face_count, (unsigned long long)index_count,
                              (unsigned long long)ADV__MESH_MAX_COUNT);
    /* Not adv_mesh_init: its messages do not name the file. The same arrays, zeroed. */
    size_t v = (size_t)vertex_count;
    m->allocator = allocator;
    bool ok = true;
    float** arrays[4] = { &m->positions, &m->normals, &m->texcoords, &m->colors };
    const uint32_t bits[4] = { 0, ADV_MESH_NORMALS, ADV_MESH_TEXCOORDS, ADV_MESH_COLORS };
    const size_t widths[4] = { 3, 3, 2, 4 };
    for (int i = 0; i < 4; i++)
        if (v && (i == 0 || (attribs & bits[i])) && ok)
            ok = (*arrays[i] = adv_calloc(allocator, v, widths[i] * sizeof(float))) != NULL;
    if (ok)
        ok = (m->face_offsets = adv_calloc(allocator, (size_t)face_count + 1,
                                           sizeof(uint32_t))) != NULL;
    if (ok && index_count)
        ok = (m->indices = adv_calloc(allocator, (size_t)index_count, sizeof(uint32_t))) != NULL;
    if (!ok) {
        adv_mesh_deinit(m);
        return adv__mesh_fail(ADV_ERR_OUT_OF_MEMORY, name, 0,
                              "out of memory for %llu vertices and %llu indices",
                              (unsigned long long)vertex_count, (unsigned long long)index_count);
    }
    m->vertex_count = v;
    m->face_count = (size_t)face_count;
    return ADV_OK;
}

void* adv__vec_push(adv__vec* v, size_t n)
{
    if (n > SIZE_MAX - v->count)
        return NULL;
    size_t need = v->count + n;
    if (need > v->capacity) {
        size_t cap = v->capacity ? v->capacity : 64;
        while (cap < need)
            cap = cap > SIZE_MAX / 2 ? need : cap * 2;
        size_t bytes;
        if (!adv_size_mul(cap, v->elem_size, &bytes))
            return NULL;
        void* p = adv_alloc(v->allocator, bytes);
        if (!p)
            return NULL;
        if (v->count)
            memcpy(p, v->data, v->count * v->elem_size);
        adv_free(v->allocator, v->data);
        v->data = p;
        v->capacity = cap;
    }
    void* out = (char*)v->data + v->count * v->elem_size;
    v->count = need;
    return out;
}

void adv__vec_free(adv__vec* v)
{
    adv_free(v->allocator, v->data);
    v->data = NULL;
    v->count = v->capacity = 0;
}

/* ==== text ==================================================================================== */

void adv__text_skip_blanks(adv__text* t)
{
    while (t->p < t->end && adv__is_blank(*t->p))
        t->p++;
}

bool adv__text_at_eol(adv__text* t)
{
    adv__text_skip_blanks(t);
    return t->p == t->end || *t->p == '\n' || (t->comment && *t->p == t->comment);
}

void adv__text_next_line(adv__text* t)
{
    const char* nl = t->p < t->end ? memchr(t->p, '\n', (size_t)(t->end - t->p)) : NULL;
    if (nl) {
        t->p = nl + 1;
        t->line++;
    } else {
        t->p = t->end;
    }
}

size_t adv__text_token(adv__text* t, const char** tok)
{
    adv__text_skip_blanks(t);
    const char* s = t->p;
    while (t->p < t->end && !adv__is_blank(*t->p) && *t->p != '\n' &&
           !(t->comment && *t->p == t->comment))
        t->p++;
    *tok = s;
    return (size_t)(t->p - s);
}

adv__num_status adv__parse_float(const char* tok, size_t len, float* out)
{
    char buf[128];
    if (len == 0 || len >= sizeof buf)
        return ADV__NUM_NOT_A_NUMBER;
    memcpy(buf, tok, len);
    buf[len] = 0;
    char* e;
    errno = 0;
    double d = strtod(buf, &e);
    if (e != buf + len)
        return ADV__NUM_NOT_A_NUMBER;
    if (isinf(d) && errno == ERANGE)
        return ADV__NUM_OUT_OF_RANGE;
    if (!isfinite(d))
        return ADV__NUM_NOT_FINITE;
    if (fabs(d) > FLT_MAX)
        return ADV__NUM_OUT_OF_RANGE;
    *out = (float)d;
    return ADV__NUM_OK;
}

adv__num_status adv__parse_int(const char* tok, size_t len, int64_t* out)
{
    size_t i = 0;
    bool neg = false;
    if (len && (tok[0] == '+' || tok[0] == '-')) {
        neg = tok[0] == '-';
        i = 1;
    }
    if (i == len)
        return ADV__NUM_NOT_A_NUMBER;
    uint64_t v = 0;
    bool over = false;
    for (; i < len; i++) {
        if (tok[i] < '0' || tok[i] > '9')
            return ADV__NUM_NOT_A_NUMBER;
        unsigned d = (unsigned)(tok[i] - '0');
        if (v > (UINT64_MAX - d) / 10)
            over = true;
        else
            v = v * 10 + d;
    }
    if (over || v > (uint64_t)INT64_MAX)
        return ADV__NUM_OUT_OF_RANGE;
    *out = neg ? -(int64_t)v : (int64_t)v;
    return ADV__NUM_OK;
}

/* ==== formats and names ======================================================================= */

static const char* const format_names[ADV_MESH_FORMAT_COUNT] = {
    "auto", "obj", "ply", "stl", "off", "gltf", "glb", "assimp"
};

const char* adv_mesh_format_name(adv_mesh_format format)
{
    return (unsigned)format < ADV_MESH_FORMAT_COUNT ? format_names[format] : "unknown";
}

/* The extension of path with its dot ("" when none). */
static const char* extension_of(const char* path)
{
    const char* slash = strrchr(path, '/');
    const char* base = slash ? slash + 1 : path;
    const char* dot = strrchr(base, '.');
    return dot && dot != base ? dot : "";
}

static bool equal_nocase(const char* a, const char* b)
{
    for (; *a && *b; a++, b++) {
        char x = *a >= 'A' && *a <= 'Z' ? (char)(*a + 32) : *a;
        if (x != *b)
            return false;
    }
    return *a == *b;
}

adv_mesh_format adv_mesh_format_from_path(const char* path)
{
    ADV_ASSERT(path);
    const char* ext = extension_of(path);
    for (int f = ADV_MESH_FORMAT_OBJ; f <= ADV_MESH_FORMAT_GLB; f++)
        if (ext[0] && equal_nocase(ext + 1, format_names[f]))
            return (adv_mesh_format)f;
    return ADV_MESH_FORMAT_AUTO;
}

/* An OFF keyword ([ST][C][N][4][n]OFF) at p, followed by a blank, newline or the end. */
static bool off_keyword(const char* p, const char* end)
{
    static const char* const prefixes[] = { "ST", "C", "N", "4", "n" };
    for (int i = 0; i < 5; i++) {
        size_t n = strlen(prefixes[i]);
        if ((size_t)(end - p) >= n && memcmp(p, prefixes[i], n) == 0)
            p += n;
    }
    if (end - p < 3 || memcmp(p, "OFF", 3) != 0)
        return false;
    p += 3;
    return p == end || adv__is_blank(*p) || *p == '\n' || *p == '#';
}

/* The format of an input without a telling extension. AUTO when nothing fits. */
static adv_mesh_format sniff(const char* d, size_t n)
{
    if (n >= 4 && memcmp(d, "glTF", 4) == 0)
        return ADV_MESH_FORMAT_GLB;
    if (n >= 84 && 84 + 50 * (uint64_t)adv__le32((const unsigned char*)d + 80) == n)
        return ADV_MESH_FORMAT_STL;
    const char *p = d, *end = d + n;
    if (n >= 3 && (unsigned char)p[0] == 0xef && (unsigned char)p[1] == 0xbb &&
        (unsigned char)p[2] == 0xbf)
        p += 3; /* a UTF-8 byte order mark */
    while (p < end && (adv__is_blank(*p) || *p == '\n'))
        p++;
    size_t left = (size_t)(end - p);
    if (left >= 4 && memcmp(p, "ply", 3) == 0 && (p[3] == '\n' || p[3] == '\r'))
        return ADV_MESH_FORMAT_PLY;
    if (left >= 5 && memcmp(p, "solid", 5) == 0)
        return ADV_MESH_FORMAT_STL;
    if (left >= 1 && *p == '{')
        return ADV_MESH_FORMAT_GLTF;
    if (off_keyword(p, end))
        return ADV_MESH_FORMAT_OFF;
    /* Text (no NUL or other control bytes at the start) is taken for OBJ. */
    size_t scan = n < 4096 ? n : 4096;
    for (size_t i = 0; i < scan; i++) {
        unsigned char c = (unsigned char)d[i];
        if (c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v')
            return ADV_MESH_FORMAT_AUTO;
    }
    return ADV_MESH_FORMAT_OBJ;
}

/* ==== the C numeric locale ==================================================================== */

typedef struct c_locale {
    locale_t c, old;
} c_locale;

static void c_locale_begin(c_locale* s)
{
    s->c = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
    s->old = s->c ? uselocale(s->c) : (locale_t)0;
}

static void c_locale_end(c_locale* s)
{
    if (s->c) {
        uselocale(s->old);
        freelocale(s->c);
    }
}

/* ==== loading ================================================================================= */

static adv_mesh_load_desc resolve_load_desc(const adv_mesh_load_desc* desc)
{
    adv_mesh_load_desc d = desc ? *desc : (adv_mesh_load_desc){ 0 };
    if (d.max_file_size == 0)
        d.max_file_size = DEFAULT_MAX_FILE_SIZE;
    return d;
}

static adv_result too_large(const char* name, uint64_t size, uint64_t cap)
{
    return adv__mesh_fail(ADV_ERR_LIMIT, name, 0,
                          "file of %llu bytes exceeds the limit of %llu bytes "
                          "(adv_mesh_load_desc.max_file_size)",
                          (unsigned long long)size, (unsigned long long)cap);
}

adv_result adv__read_file(const char* path, const char* name, uint64_t cap,
                          const adv_allocator* a, char** data, size_t* size)
{
    *data = NULL;
    *size = 0;
    FILE* fp = fopen(path, "rb");
    if (!fp)
        return adv__mesh_fail(ADV_ERR_IO, name, 0, "cannot open: %s", strerror(errno));
    struct stat st;
    if (fstat(fileno(fp), &st) != 0) {
        int e = errno;
        fclose(fp);
        return adv__mesh_fail(ADV_ERR_IO, name, 0, "cannot stat: %s", strerror(e));
    }
    if (S_ISDIR(st.st_mode)) {
        fclose(fp);
        return adv__mesh_fail(ADV_ERR_IO, name, 0, "is a directory");
    }
    adv__vec buf = adv__vec_make(1, a);
    adv_result r = ADV_OK;
    if (S_ISREG(st.st_mode)) {
        uint64_t n = (uint64_t)st.st_size;
        if (n > cap || n >= SIZE_MAX) {
            fclose(fp);
            return too_large(name, n, cap);
        }
        char* p = adv__vec_push(&buf, (size_t)n + 1);
        if (!p) {
            r = adv__mesh_fail(ADV_ERR_OUT_OF_MEMORY, name, 0, "out of memory for %llu bytes",
                               (unsigned long long)n);
        } else if (fread(p, 1, (size_t)n, fp) != (size_t)n) {
            r = adv__mesh_fail(ADV_ERR_IO, name, 0, "read failed: %s",
                               ferror(fp) ? strerror(errno) : "the file got shorter");
        } else {
            p[n] = 0;
            buf.count = (size_t)n;
        }
    } else { /* a pipe or a device: read what comes, up to the cap */
        for (;;) {
            char* p = adv__vec_push(&buf, 65536);
            if (!p) {
                r = adv__mesh_fail(ADV_ERR_OUT_OF_MEMORY, name, 0, "out of memory");
                break;
            }
            size_t got = fread(p, 1, 65536, fp);
            buf.count -= 65536 - got;
            if (buf.count > cap) {
                r = too_large(name, buf.count, cap);
                break;
            }
            if (got < 65536) {
                if (ferror(fp))
                    r = adv__mesh_fail(ADV_ERR_IO, name, 0, "read failed: %s",
                                       strerror(errno));
                else if (!adv__vec_push(&buf, 1))
                    r = adv__mesh_fail(ADV_ERR_OUT_OF_MEMORY, name, 0, "out of memory");
                else
                    ((char*)buf.data)[--buf.count] = 0;
                break;
            }
        }
    }
    fclose(fp);
    if (r != ADV_OK) {
        adv__vec_free(&buf);
        return r;
    }
    *data = buf.data;
    *size = buf.count;
    return ADV_OK;
}

/* Sort vertex ids by their values (a stable merge sort: a comparator with context). */
typedef struct join_ctx {
    const adv_mesh* m;
} join_ctx;

static int compare_floats(const float* a, const float* b, int n)
{
    for (int i = 0; i < n; i++) {
        if (a[i] < b[i])
            return -1;
        if (a[i] > b[i])
            return 1;
    }
    return 0;
}

static int compare_vertices(const adv_mesh* m, uint32_t a, uint32_t b)
{
    int c = compare_floats(m->positions + 3 * (size_t)a, m->positions + 3 * (size_t)b, 3);
    if (!c && m->normals)
        c = compare_floats(m->normals + 3 * (size_t)a, m->normals + 3 * (size_t)b, 3);
    if (!c && m->texcoords)
        c = compare_floats(m->texcoords + 2 * (size_t)a, m->texcoords + 2 * (size_t)b, 2);
    if (!c && m->colors)
        c = compare_floats(m->colors + 4 * (size_t)a, m->colors + 4 * (size_t)b, 4);
    return c;
}

void adv__sort_ids(uint32_t* ids, uint32_t* tmp, size_t n, adv__id_less less, const void* ctx)
{
    for (size_t width = 1; width < n; width *= 2) {
        for (size_t lo = 0; lo < n; lo += 2 * width) {
            size_t mid = lo + width < n ? lo + width : n;
            size_t hi = lo + 2 * width < n ? lo + 2 * width : n;
            size_t i = lo, j = mid, k = lo;
            while (i < mid && j < hi)
                tmp[k++] = less(ctx, ids[j], ids[i]) ? ids[j++] : ids[i++];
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

static bool vertex_less(const void* m, uint32_t a, uint32_t b)
{
    return compare_vertices(m, a, b) < 0;
}

/* Merge exactly equal vertices, keeping the first of each in its order. */
static adv_result join_identical(adv_mesh* m, const char* name, const adv_allocator* a)
{
    size_t n = m->vertex_count;
    uint32_t* ids = adv_calloc(a, n, sizeof *ids);
    uint32_t* tmp = adv_calloc(a, n, sizeof *tmp);
    if (!ids || !tmp) {
        adv_free(a, ids);
        adv_free(a, tmp);
        return adv__mesh_fail(ADV_ERR_OUT_OF_MEMORY, name, 0,
                              "out of memory joining %zu vertices", n);
    }
    for (size_t i = 0; i < n; i++)
        ids[i] = (uint32_t)i;
    adv__sort_ids(ids, tmp, n, vertex_less, m);
    /* tmp[v] = the first vertex equal to v (stable sort: the lowest id leads its run). */
    for (size_t i = 0; i < n;) {
        size_t j = i + 1;
        while (j < n && compare_vertices(m, ids[i], ids[j]) == 0)
            j++;
        for (size_t k = i; k < j; k++)
            tmp[ids[k]] = ids[i];
        i = j;
    }
    /* ids[v] = the new index of v, when v is kept. */
    size_t kept = 0;
    for (size_t v = 0; v < n; v++)
        if (tmp[v] == v)
            ids[v] = (uint32_t)kept++;
    if (kept == n) {
        adv_free(a, ids);
        adv_free(a, tmp);
        return ADV_OK;
    }
    adv_mesh j;
    size_t n_idx = m->face_offsets[m->face_count];
    adv_result r = adv__mesh_alloc(&j, name, kept, adv_mesh_attribs_of(m), m->face_count, n_idx, a);
    if (r == ADV_OK) {
        for (size_t v = 0; v < n; v++) {
            if (tmp[v] != v)
                continue;
            size_t d = ids[v];
            memcpy(j.positions + 3 * d, m->positions + 3 * v, 3 * sizeof(float));
            if (m->normals)
                memcpy(j.normals + 3 * d, m->normals + 3 * v, 3 * sizeof(float));
            if (m->texcoords)
                memcpy(j.texcoords + 2 * d, m->texcoords + 2 * v, 2 * sizeof(float));
            if (m->colors)
                memcpy(j.colors + 4 * d, m->colors + 4 * v, 4 * sizeof(float));
        }
        memcpy(j.face_offsets, m->face_offsets, (m->face_count + 1) * sizeof(uint32_t));
        for (size_t k = 0; k < n_idx; k++)
            j.indices[k] = ids[tmp[m->indices[k]]];
        adv_mesh_deinit(m);
        *m = j;
    }
    adv_free(a, ids);
    adv_free(a, tmp);
    return r;
}

static adv_result load_source(const adv__mesh_source* src, adv_mesh_format format,
                              const adv_mesh_load_desc* d, adv_mesh* out)
{
    if (src->size == 0)
        return adv__mesh_fail(ADV_ERR_FORMAT, src->name, 0, "empty file");
    if (format == ADV_MESH_FORMAT_AUTO) {
        format = sniff(src->data, src->size);
        if (format == ADV_MESH_FORMAT_AUTO)
            return adv__mesh_fail(ADV_ERR_UNSUPPORTED, src->name, 0,
                                  "unknown mesh format (the extension is none of obj, ply, "
                                  "stl, off, gltf, glb or assimp's, and the content is no "
                                  "format advgl recognises)");
    }
    adv_result r;
    switch (format) {
    case ADV_MESH_FORMAT_OBJ: r = adv__load_obj(src, out); break;
    case ADV_MESH_FORMAT_PLY: r = adv__load_ply(src, out); break;
    case ADV_MESH_FORMAT_STL: r = adv__load_stl(src, out); break;
    case ADV_MESH_FORMAT_OFF: r = adv__load_off(src, out); break;
    case ADV_MESH_FORMAT_GLTF:
    case ADV_MESH_FORMAT_GLB:
    case ADV_MESH_FORMAT_ASSIMP: r = adv__load_assimp(src, format, out); break;
    default:
        ADV_ASSERT(!"adv_mesh_load_desc.format is not an adv_mesh_format");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (r == ADV_OK)
        r = adv_mesh_validate(out, src->name);
    if (r == ADV_OK && d->join_identical_vertices)
        r = join_identical(out, src->name, src->allocator);
    if (r != ADV_OK)
        adv_mesh_deinit(out);
    return r;
}

/* The format for a load: the desc's, else the extension's (advgl's own, then assimp's). */
static adv_mesh_format load_format(const adv_mesh_load_desc* d, const char* name)
{
    if (d->format != ADV_MESH_FORMAT_AUTO)
        return d->format;
    adv_mesh_format f = adv_mesh_format_from_path(name);
    if (f == ADV_MESH_FORMAT_AUTO && extension_of(name)[0] &&
        adv__assimp_knows_extension(extension_of(name)))
        f = ADV_MESH_FORMAT_ASSIMP;
    return f;
}

adv_result adv_mesh_load(const char* path, adv_mesh* out, const adv_mesh_load_desc* desc)
{
    ADV_ASSERT(path && out);
    *out = (adv_mesh){ 0 };
    adv_mesh_load_desc d = resolve_load_desc(desc);
    ADV_ASSERT((unsigned)d.format < ADV_MESH_FORMAT_COUNT);
    char* data;
    size_t size;
    adv_result r = adv__read_file(path, path, d.max_file_size, d.allocator, &data, &size);
    if (r != ADV_OK)
        return r;
    adv__mesh_source src = { .data = data, .size = size, .name = path, .path = path,
                             .max_file_size = d.max_file_size, .allocator = d.allocator };
    c_locale loc;
    c_locale_begin(&loc);
    r = load_source(&src, load_format(&d, path), &d, out);
    c_locale_end(&loc);
    adv_free(d.allocator, data);
    return r;
}

adv_result adv_mesh_load_memory(const void* data, size_t size, const char* name, adv_mesh* out,
                                const adv_mesh_load_desc* desc)
{
    ADV_ASSERT((data || size == 0) && out);
    *out = (adv_mesh){ 0 };
    name = name ? name : "memory";
    adv_mesh_load_desc d = resolve_load_desc(desc);
    ADV_ASSERT((unsigned)d.format < ADV_MESH_FORMAT_COUNT);
    if (size > d.max_file_size || size == SIZE_MAX)
        return too_large(name, size, d.max_file_size);
    /* A copy with a 0 after it, the guarantee that the text readers rely on. */
    char* copy = adv_alloc(d.allocator, size + 1);
    if (!copy)
        return adv__mesh_fail(ADV_ERR_OUT_OF_MEMORY, name, 0, "out of memory for %zu bytes",
                              size);
    if (size)
        memcpy(copy, data, size);
    copy[size] = 0;
    adv__mesh_source src = { .data = copy, .size = size, .name = name, .path = NULL,
                             .max_file_size = d.max_file_size, .allocator = d.allocator };
    c_locale loc;
    c_locale_begin(&loc);
    adv_result r = load_source(&src, load_format(&d, name), &d, out);
    c_locale_end(&loc);
    adv_free(d.allocator, copy);
    return r;
}

/* ==== saving ================================================================================== */

adv_result adv__fan_check(const adv_mesh* m, const char* path, size_t* triangles)
{
    size_t t = adv_mesh_triangle_count(m);
    if (t > ADV__MESH_MAX_COUNT / 3)
        return adv__mesh_fail(ADV_ERR_LIMIT, path, 0,
                              "%zu triangles exceed the limit of %llu for this format", t,
                              (unsigned long long)(ADV__MESH_MAX_COUNT / 3));
    *triangles = t;
    return ADV_OK;
}

adv_result adv_mesh_save(const char* path, const adv_mesh* m, const adv_mesh_save_desc* desc)
{
    ADV_ASSERT(path && m);
    adv_mesh_save_desc d = desc ? *desc : (adv_mesh_save_desc){ 0 };
    ADV_ASSERT((unsigned)d.format < ADV_MESH_FORMAT_COUNT);
    adv_mesh_format format = d.format ? d.format : adv_mesh_format_from_path(path);
    if (format == ADV_MESH_FORMAT_AUTO)
        return adv__mesh_fail(ADV_ERR_UNSUPPORTED, path, 0,
                              "cannot tell the mesh format from the extension '%s' (advgl "
                              "writes .obj .ply .stl .off .gltf .glb; or set "
                              "adv_mesh_save_desc.format)", extension_of(path));
    if (format == ADV_MESH_FORMAT_ASSIMP)
        return adv__mesh_fail(ADV_ERR_UNSUPPORTED, path, 0,
                              "advgl writes obj, ply, stl, off, gltf and glb, not other "
                              "formats of assimp");
    if (adv_mesh_validate(m, path) != ADV_OK)
        return ADV_ERR_INVALID_ARGUMENT;
    size_t triangles;
    if ((format == ADV_MESH_FORMAT_STL || format == ADV_MESH_FORMAT_GLTF ||
         format == ADV_MESH_FORMAT_GLB) &&
        adv__fan_check(m, path, &triangles) != ADV_OK)
        return ADV_ERR_LIMIT;

    adv_atomic_file f;
    adv_result r = adv_atomic_file_open(&f, path);
    if (r != ADV_OK)
        return r;
    c_locale loc;
    c_locale_begin(&loc);
    switch (format) {
    case ADV_MESH_FORMAT_OBJ: r = adv__save_obj(f.fp, m, path); break;
    case ADV_MESH_FORMAT_PLY: r = adv__save_ply(f.fp, m, path, d.ascii); break;
    case ADV_MESH_FORMAT_STL: r = adv__save_stl(f.fp, m, path, d.ascii); break;
    case ADV_MESH_FORMAT_OFF: r = adv__save_off(f.fp, m, path); break;
    case ADV_MESH_FORMAT_GLTF: r = adv__save_gltf(f.fp, m, path, false); break;
    default: r = adv__save_gltf(f.fp, m, path, true); break;
    }
    c_locale_end(&loc);
    if (r != ADV_OK) {
        adv_atomic_file_abort(&f);
        return r;
    }
    return adv_atomic_file_commit(&f);
}
