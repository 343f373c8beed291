/* advgl_io: glTF 2.0 and the other formats assimp reads (checked here first, then imported
 * through assimp's C API from the bytes already in memory, and merged into one mesh), and the
 * glTF writer (.gltf with a data: URI buffer, .glb). */
#include "io/mesh_format.h"
#include "io/mesh_io_gltf.h"

#include <assimp/cfileio.h>
#include <assimp/cimport.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <jansson.h>

#include <errno.h>
#include <float.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define MAX_JSON_DEPTH 64
#define MAX_NODE_DEPTH 256
#define GLB_HEADER     12u
#define GLB_CHUNK_JSON 0x4e4f534au
#define GLB_CHUNK_BIN  0x004e4942u

_Static_assert(sizeof(ai_real) == sizeof(float), "assimp built with float ai_real");
_Static_assert(sizeof(struct aiMatrix4x4) == 16 * sizeof(float), "aiMatrix4x4 is 16 floats");

/* assimp's logger and its last error string are process-wide. */
static pthread_mutex_t assimp_lock = PTHREAD_MUTEX_INITIALIZER;

/* ==== checks before assimp ==================================================================== */

typedef struct json_scan {
    const adv__mesh_source* src;
    uint64_t byte_lengths;  /* sum of every "byteLength" */
    uint64_t largest_count; /* the largest "count" */
} json_scan;

/* A data: URI seen one decoded character at a time: is its base64 payload well formed
 * (assimp 5.2 allocates the decoded buffer, then throws on a bad character and leaks it), and
 * is its header short (assimp keeps offsets into it in a char, which wraps past 127 and
 * points before the string)? */
#define MAX_URI_HEADER 100
typedef struct uri_check {
    size_t k;       /* characters so far */
    int state;      /* 0: "data:"?, 1: media type, 2: base64 payload, 3: not of interest */
    char tail[7];   /* the last characters of the media type */
    size_t payload; /* base64 characters */
    size_t pad;     /* '=' among them, which may only end it */
    bool bad;
} uri_check;

static bool is_base64(char c)
{
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' ||
           c == '/';
}

static void uri_feed(uri_check* u, char c)
{
    switch (u->state) {
    case 0:
        if (c != "data:"[u->k])
            u->state = 3;
        else if (u->k == 4)
            u->state = 1;
        break;
    case 1:
        if (u->k >= MAX_URI_HEADER) {
            u->bad = true;
            u->state = 3;
        } else if (c == ',') {
            u->state = memcmp(u->tail, ";base64", 7) == 0 ? 2 : 3;
        } else {
            memmove(u->tail, u->tail + 1, 6);
            u->tail[6] = c;
        }
        break;
    case 2:
        if (c == '=')
            u->pad++;
        else if (u->pad || !is_base64(c))
            u->bad = true;
        u->payload++;
        break;
    default: break;
    }
    u->k++;
}

/* A JSON string starting at p (after the quote): its end (after the closing quote), its first
 * few characters decoded into key (escapes included) for comparison, and whether it is a
 * data: URI with malformed base64. NULL: unclosed or a bad escape. */
static const char* scan_string(const char* p, const char* end, char* key, size_t key_size,
                               bool* bad_base64)
{
    size_t k = 0;
    bool fits = true;
    uri_check u = { 0 };
    while (p < end && *p != '"') {
        char c = *p++;
        if (c == '\\') {
            if (p == end)
                return NULL;
            char e = *p++;
            c = e == 'n'   ? '\n'
                : e == 't' ? '\t'
                : e == 'r' ? '\r'
                : e == 'b' ? '\b'
                : e == 'f' ? '\f'
                           : e;
            if (e == 'u') {
                unsigned v = 0;
                for (int i = 0; i < 4; i++, p++) {
                    if (p == end)
                        return NULL;
                    char h = *p;
                    unsigned d = h >= '0' && h <= '9'   ? (unsigned)(h - '0')
                                 : h >= 'a' && h <= 'f' ? (unsigned)(h - 'a' + 10)
                                 : h >= 'A' && h <= 'F' ? (unsigned)(h - 'A' + 10)
                                                        : 16u;
                    if (d == 16)
                        return NULL;
                    v = v * 16 + d;
                }
                c = v < 0x80 ? (char)v : '?';
            }
        }
        uri_feed(&u, c);
        if (k + 1 < key_size)
            key[k++] = c;
        else
            fits = false;
    }
    key[fits ? k : 0] = 0; /* a long string matches no key */
    *bad_base64 = u.bad || (u.state == 2 && (u.pad > 2 || u.payload % 4 != 0));
    return p < end ? p + 1 : NULL;
}

/* The nesting depth, and the numbers assimp 5.2 allocates or indexes by before it checks
 * them (see advgl/mesh_io.h). */
static adv_result check_json(json_scan* s, const char* p, const char* end)
{
    const char* name = s->src->name;
    int depth = 0;
    while (p < end) {
        char c = *p++;
        if (c == '{' || c == '[') {
            if (++depth > MAX_JSON_DEPTH)
                return adv__fail_at(ADV_ERR_FORMAT, name, 0, "JSON nested deeper than %d levels",
                                    MAX_JSON_DEPTH);
        } else if (c == '}' || c == ']') {
            if (--depth < 0)
                return adv__fail_at(ADV_ERR_FORMAT, name, 0, "malformed JSON (unbalanced '%c')", c);
        } else if (c == '"') {
            char key[32];
            bool bad_base64;
            p = scan_string(p, end, key, sizeof key, &bad_base64);
            if (!p)
                return adv__fail_at(ADV_ERR_FORMAT, name, 0,
                                    "malformed JSON string (unterminated, or a bad escape)");
            if (bad_base64)
                return adv__fail_at(ADV_ERR_FORMAT, name, 0,
                                    "malformed data: URI (bad base64, or a header over %d "
                                    "characters)",
                                    MAX_URI_HEADER);
            const char* q = p;
            while (q < end && (*q == ' ' || *q == '\t' || *q == '\n' || *q == '\r'))
                q++;
            if (q == end || *q != ':')
                continue;
            q++;
            while (q < end && (*q == ' ' || *q == '\t' || *q == '\n' || *q == '\r'))
                q++;
            if (strcmp(key, "sparse") == 0)
                return adv__fail_at(ADV_ERR_UNSUPPORTED, name, 0,
                                    "sparse accessors are not supported (assimp 5.2 reads "
                                    "them without bounds checks)");
            bool length = strcmp(key, "byteLength") == 0 || strcmp(key, "byteOffset") == 0;
            bool stride = strcmp(key, "byteStride") == 0;
            bool count = strcmp(key, "count") == 0;
            if (!length && !stride && !count)
                continue;
            char num[64];
            size_t n = 0;
            while (q + n < end && n < sizeof num - 1 &&
                   ((q[n] && strchr("+-.eE", q[n])) || (q[n] >= '0' && q[n] <= '9')))
                n++;
            if (n == 0)
                continue; /* not a number: assimp's type checks say so */
            memcpy(num, q, n);
            num[n] = 0;
            double v = strtod(num, NULL);
            if (!(v >= 0.0))
                return adv__fail_at(ADV_ERR_FORMAT, name, 0, "\"%s\" is negative (%s)", key, num);
            if (stride && v > 252.0)
                return adv__fail_at(ADV_ERR_FORMAT, name, 0,
                                    "\"byteStride\" %s is more than glTF's 252", num);
            if (length && v > (double)s->src->max_file_size)
                return adv__fail_at(ADV_ERR_LIMIT, name, 0,
                                    "\"%s\" %s exceeds the limit of %llu bytes "
                                    "(adv_mesh_load_desc.max_file_size)",
                                    key, num, (unsigned long long)s->src->max_file_size);
            uint64_t u = v >= 1.8e19 ? UINT64_MAX : (uint64_t)v;
            if (strcmp(key, "byteLength") == 0)
                s->byte_lengths = s->byte_lengths + u < u ? UINT64_MAX : s->byte_lengths + u;
            if (count && u > s->largest_count)
                s->largest_count = u;
            p = q + n;
        }
    }
    if (depth > 0)
        return adv__fail_at(ADV_ERR_FORMAT, name, 0,
                            "truncated JSON (an object or array is not closed)");
    return ADV_OK;
}

/* The fewest vertices a primitive of glTF mode `mode` needs (POINTS 0 .. TRIANGLE_FAN 6). */
static json_int_t primitive_minimum(json_int_t mode) { return mode == 0 ? 1 : mode <= 3 ? 2 : 3; }

/* The "count" of accessor `index`, or -1 when there is none. */
static json_int_t accessor_count(const json_t* root, const json_t* index)
{
    if (!json_is_integer(index))
        return -1;
    json_t* a =
        json_array_get(json_object_get(root, "accessors"), (size_t)json_integer_value(index));
    json_t* count = json_object_get(a, "count");
    return json_is_integer(count) ? json_integer_value(count) : -1;
}

/* Every primitive has positions and at least the vertices its mode needs: assimp 5.2 sizes
 * a strip, loop or fan by count - 1 or count - 2 before it checks, so a line strip without
 * vertices asks for 2^32 faces (found by fuzz_mesh; 64 GiB, which only an overcommitting
 * system grants). Advgl skips points and lines anyway, but assimp builds them first. */
/* Every accessor's count an integer of at least 1, as glTF 2.0 requires (assimp's importer
 * computes count - 1 elements' offsets unchecked, and a count of 0 wraps). */
static adv_result check_accessors(const adv__mesh_source* src, const json_t* root)
{
    json_t* accessors = json_object_get(root, "accessors");
    for (size_t i = 0; i < json_array_size(accessors); i++) {
        json_t* count = json_object_get(json_array_get(accessors, i), "count");
        if (!json_is_integer(count) || json_integer_value(count) < 1)
            return adv__fail_at(ADV_ERR_FORMAT, src->name, 0,
                                "accessors[%zu].count is %s; glTF requires an integer of at "
                                "least 1",
                                i,
                                !count                   ? "missing"
                                : json_is_integer(count) ? "below 1"
                                                         : "not an integer");
    }
    return ADV_OK;
}

static adv_result check_primitives(const adv__mesh_source* src, const json_t* root)
{
    json_t* meshes = json_object_get(root, "meshes");
    for (size_t m = 0; m < json_array_size(meshes); m++) {
        json_t* prims = json_object_get(json_array_get(meshes, m), "primitives");
        for (size_t k = 0; k < json_array_size(prims); k++) {
            json_t* prim = json_array_get(prims, k);
            json_t* mode = json_object_get(prim, "mode");
            json_int_t need =
                primitive_minimum(json_is_integer(mode) ? json_integer_value(mode) : 4);
            json_t* indices = json_object_get(prim, "indices");
            json_int_t n = accessor_count(
                root, indices ? indices
                              : json_object_get(json_object_get(prim, "attributes"), "POSITION"));
            if (!json_object_get(json_object_get(prim, "attributes"), "POSITION"))
                return adv__fail_at(ADV_ERR_FORMAT, src->name, 0,
                                    "meshes[%zu].primitives[%zu] has no POSITION attribute", m, k);
            if (n >= 0 && n < need)
                return adv__fail_at(ADV_ERR_FORMAT, src->name, 0,
                                    "meshes[%zu].primitives[%zu] has %lld %s, fewer than its "
                                    "mode needs (%lld)",
                                    m, k, (long long)n, indices ? "indices" : "vertices",
                                    (long long)need);
        }
    }
    return ADV_OK;
}

/* The JSON parses (jansson) and names glTF 2.0 in its asset. Without this, a text assimp's
 * glTF importer refuses is offered to every other importer by content, and its PLY reader
 * crashes on a "ply" token in a broken file (found by fuzz_mesh). flags: jansson's (a GLB's
 * JSON chunk may end in padding: JSON_DISABLE_EOF_CHECK). */
static adv_result check_gltf_asset(const adv__mesh_source* src, const char* p, const char* end,
                                   size_t flags)
{
    json_error_t err;
    /* Duplicate keys refused: jansson keeps the last, assimp's parser the first, so a file
     * could pass these checks with one value and be read with another (fuzz_mesh: a second
     * "count" hid a count of 0, on which assimp asked for 64 GiB). */
    json_t* root = json_loadb(p, (size_t)(end - p), flags | JSON_REJECT_DUPLICATES, &err);
    if (!root)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, (size_t)(err.line > 0 ? err.line : 0),
                            "malformed JSON: %s", err.text);
    json_t* asset = json_is_object(root) ? json_object_get(root, "asset") : NULL;
    const char* version = json_string_value(json_object_get(asset, "version"));
    adv_result r = ADV_OK;
    if (!json_is_object(root) || !json_is_object(asset) || !version)
        r = adv__fail_at(ADV_ERR_FORMAT, src->name, 0,
                         "not a glTF file (no \"asset\" object with a \"version\")");
    else if (version[0] != '2' || version[1] != '.')
        r = adv__fail_at(ADV_ERR_UNSUPPORTED, src->name, 0, "glTF version \"%.16s\" is not 2.x",
                         version);
    else
        r = check_accessors(src, root);
    if (r == ADV_OK)
        r = check_primitives(src, root);
    json_decref(root);
    return r;
}

/* A .gltf: a JSON object (assimp would otherwise only say that no reader fits). */
static adv_result check_gltf(const adv__mesh_source* src, json_scan* s)
{
    const char *p = src->data, *end = src->data + src->size;
    if (end - p >= 3 && memcmp(p, "\xef\xbb\xbf", 3) == 0)
        p += 3;
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r'))
        p++;
    if (p == end || *p != '{')
        return adv__fail_at(ADV_ERR_FORMAT, src->name, 0,
                            "not a glTF file (the content is not a JSON object)");
    adv_result r = check_json(s, p, end);
    return r == ADV_OK ? check_gltf_asset(src, p, end, 0) : r;
}

static adv_result check_counts(const json_scan* s)
{
    if (s->largest_count > s->byte_lengths)
        return adv__fail_at(ADV_ERR_FORMAT, s->src->name, 0,
                            "an accessor \"count\" of %llu is more than the %llu bytes of "
                            "all buffers and views can hold",
                            (unsigned long long)s->largest_count,
                            (unsigned long long)s->byte_lengths);
    return ADV_OK;
}

/* A .glb: the header, the JSON chunk and the optional BIN chunk, against the file size. */
static adv_result check_glb(const adv__mesh_source* src, json_scan* s)
{
    const unsigned char* d = (const unsigned char*)src->data;
    size_t n = src->size;
    if (n < GLB_HEADER || memcmp(d, "glTF", 4) != 0)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, 0, "not a GLB file (no glTF magic)");
    uint32_t version = adv__le32(d + 4), length = adv__le32(d + 8);
    if (version != 2)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, 0, "GLB version %lu is not 2 (glTF 2.0)",
                            (unsigned long)version);
    if (length != n)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, 0,
                            "GLB header declares %lu bytes, but the file has %zu "
                            "(truncated file?)",
                            (unsigned long)length, n);
    size_t at = GLB_HEADER;
    for (int chunk = 0; at < n; chunk++) {
        if (n - at < 8)
            return adv__fail_at(ADV_ERR_FORMAT, src->name, 0,
                                "truncated GLB chunk header at byte %zu", at);
        uint32_t len = adv__le32(d + at), type = adv__le32(d + at + 4);
        if (len > n - at - 8)
            return adv__fail_at(ADV_ERR_FORMAT, src->name, 0,
                                "GLB chunk %d declares %lu bytes, more than the %zu left "
                                "(truncated file?)",
                                chunk, (unsigned long)len, n - at - 8);
        if (chunk == 0 && type != GLB_CHUNK_JSON)
            return adv__fail_at(ADV_ERR_FORMAT, src->name, 0, "the first GLB chunk is not JSON");
        if (chunk == 0) {
            const char* json = src->data + at + 8;
            adv_result r = check_json(s, json, json + len);
            if (r == ADV_OK)
                r = check_gltf_asset(src, json, json + len, JSON_DISABLE_EOF_CHECK);
            if (r != ADV_OK)
                return r;
        }
        if (chunk == 1 && type == GLB_CHUNK_BIN)
            s->byte_lengths = s->byte_lengths + len; /* the BIN chunk is a buffer too */
        at += 8 + (size_t)len;
    }
    if (at == GLB_HEADER)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, 0, "GLB file without a JSON chunk");
    return ADV_OK;
}

/* ==== assimp's file system: the input from memory, buffers beside it under the cap ============ */

typedef struct io_ctx {
    const adv__mesh_source* src;
    const char* main_path; /* what assimp is asked to import */
    uint64_t budget;       /* external bytes still allowed */
} io_ctx;

typedef struct io_file {
    const char* data;
    size_t size, pos;
    char* owned;
} io_file;

static size_t io_read(struct aiFile* f, char* buf, size_t size, size_t count)
{
    io_file* h = (io_file*)f->UserData;
    if (size == 0 || count == 0 || h->pos >= h->size)
        return 0;
    size_t items = (h->size - h->pos) / size;
    items = items < count ? items : count;
    memcpy(buf, h->data + h->pos, items * size);
    h->pos += items * size;
    return items;
}

static size_t io_write(struct aiFile* f, const char* buf, size_t size, size_t count)
{
    (void)f;
    (void)buf;
    (void)size;
    (void)count;
    return 0;
}

static size_t io_tell(struct aiFile* f) { return ((io_file*)f->UserData)->pos; }

static size_t io_size(struct aiFile* f) { return ((io_file*)f->UserData)->size; }

static enum aiReturn io_seek(struct aiFile* f, size_t offset, enum aiOrigin origin)
{
    io_file* h = (io_file*)f->UserData;
    size_t base = origin == aiOrigin_SET ? 0 : origin == aiOrigin_CUR ? h->pos : h->size;
    if (offset > h->size - base)
        return aiReturn_FAILURE;
    h->pos = base + offset;
    return aiReturn_SUCCESS;
}

static void io_flush(struct aiFile* f) { (void)f; }

/* An external file (a .bin buffer): regular, within the budget, read whole. */
static char* read_external(io_ctx* ctx, const char* path, size_t* size)
{
    FILE* fp = fopen(path, "rb");
    if (!fp)
        return NULL;
    struct stat st;
    char* data = NULL;
    if (fstat(fileno(fp), &st) == 0 && S_ISREG(st.st_mode) && (uint64_t)st.st_size <= ctx->budget) {
        size_t n = (size_t)st.st_size;
        data = malloc(n + 1);
        if (data && fread(data, 1, n, fp) != n) {
            free(data);
            data = NULL;
        }
        if (data) {
            ctx->budget -= n;
            *size = n;
        }
    }
    fclose(fp);
    return data;
}

static struct aiFile* io_open(struct aiFileIO* io, const char* path, const char* mode)
{
    io_ctx* ctx = (io_ctx*)io->UserData;
    if (strchr(mode, 'w') || strchr(mode, 'a') || strchr(mode, '+'))
        return NULL;
    io_file* h = calloc(1, sizeof *h);
    struct aiFile* f = calloc(1, sizeof *f);
    if (!h || !f) {
        free(h);
        free(f);
        return NULL;
    }
    if (strcmp(path, ctx->main_path) == 0) {
        h->data = ctx->src->data;
        h->size = ctx->src->size;
    } else if (ctx->src->path) {
        h->owned = read_external(ctx, path, &h->size);
        h->data = h->owned;
    }
    if (!h->data) { /* memory loads refer to no other file */
        free(h);
        free(f);
        return NULL;
    }
    *f = (struct aiFile){ io_read, io_write, io_tell, io_size, io_seek, io_flush, (char*)h };
    return f;
}

static void io_close(struct aiFileIO* io, struct aiFile* f)
{
    (void)io;
    if (!f)
        return;
    io_file* h = (io_file*)f->UserData;
    free(h->owned);
    free(h);
    free(f);
}

/* ==== assimp's log: the last error, for the message =========================================== */

typedef struct log_sink {
    const char* name;
    char last_error[512];
} log_sink;

static void on_assimp_log(const char* message, char* user)
{
    log_sink* s = (log_sink*)user;
    size_t n = strlen(message);
    while (n && (message[n - 1] == '\n' || message[n - 1] == '\r'))
        n--;
    if (strncmp(message, "Error", 5) == 0) {
        snprintf(s->last_error, sizeof s->last_error, "%.*s", (int)n, message);
    } else if (strncmp(message, "Warn", 4) == 0) {
        adv_logf(ADV_LOG_DEBUG, "%s: assimp: %.*s", s->name, (int)n, message);
    }
}

/* ==== the scene into one mesh ================================================================= */

typedef struct merge {
    const adv__mesh_source* src;
    const struct aiScene* scene;
    uint64_t vertices, faces, indices, skipped_faces;
    bool normals, texcoords, colors; /* every instance has them */
    bool any_normals, any_texcoords, any_colors;
    adv_mesh* out;
    size_t v_at, f_at, i_at; /* fill cursors */
} merge;

/* out = a * b for assimp's row-major 4x4 (column vectors). */
static void mat_mul(const struct aiMatrix4x4* a, const struct aiMatrix4x4* b,
                    struct aiMatrix4x4* out)
{
    float x[16], y[16], r[16];
    memcpy(x, a, sizeof x);
    memcpy(y, b, sizeof y);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double s = 0.0;
            for (int k = 0; k < 4; k++)
                s += (double)x[4 * i + k] * y[4 * k + j];
            r[4 * i + j] = fabs(s) > FLT_MAX ? (s > 0 ? INFINITY : -INFINITY) : (float)s;
        }
    memcpy(out, r, sizeof r);
}

static float to_float(double v)
{
    if (isnan(v))
        return NAN;
    return fabs(v) > FLT_MAX ? (v > 0 ? INFINITY : -INFINITY) : (float)v;
}

/* Visit every mesh instance: count (fill false) or copy (fill true). */
static adv_result visit(merge* g, const struct aiNode* node, const struct aiMatrix4x4* parent,
                        int depth, bool fill)
{
    if (depth > MAX_NODE_DEPTH)
        return adv__fail_at(ADV_ERR_FORMAT, g->src->name, 0, "node hierarchy deeper than %d levels",
                            MAX_NODE_DEPTH);
    struct aiMatrix4x4 world;
    mat_mul(parent, &node->mTransformation, &world);
    float w[16];
    memcpy(w, &world, sizeof w);
    for (unsigned i = 0; i < node->mNumMeshes; i++) {
        if (node->mMeshes[i] >= g->scene->mNumMeshes)
            return adv__fail_at(ADV_ERR_FORMAT, g->src->name, 0, "a node refers to mesh %u of %u",
                                node->mMeshes[i], g->scene->mNumMeshes);
        const struct aiMesh* m = g->scene->mMeshes[node->mMeshes[i]];
        if (!fill) {
            g->vertices += m->mNumVertices;
            g->normals &= m->mNormals != NULL;
            g->texcoords &= m->mTextureCoords[0] != NULL;
            g->colors &= m->mColors[0] != NULL;
            g->any_normals |= m->mNormals != NULL;
            g->any_texcoords |= m->mTextureCoords[0] != NULL;
            g->any_colors |= m->mColors[0] != NULL;
            for (unsigned f = 0; f < m->mNumFaces; f++) {
                if (m->mFaces[f].mNumIndices < 3) {
                    g->skipped_faces++;
                    continue;
                }
                g->faces++;
                g->indices += m->mFaces[f].mNumIndices;
            }
            if (g->vertices > ADV__MESH_MAX_COUNT || g->indices > ADV__MESH_MAX_COUNT ||
                g->vertices + g->indices > g->src->max_file_size / 4)
                return adv__fail_at(ADV_ERR_LIMIT, g->src->name, 0,
                                    "the merged mesh would exceed %llu vertices and indices "
                                    "(max_file_size / 4)",
                                    (unsigned long long)(g->src->max_file_size / 4));
            continue;
        }
        adv_mesh* out = g->out;
        size_t base = g->v_at;
        /* Normals by the cofactor matrix (the inverse transpose up to scale), renormalised. */
        double a[3][3], cof[3][3];
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++)
                a[r][c] = w[4 * r + c];
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++)
                cof[r][c] = a[(r + 1) % 3][(c + 1) % 3] * a[(r + 2) % 3][(c + 2) % 3] -
                            a[(r + 1) % 3][(c + 2) % 3] * a[(r + 2) % 3][(c + 1) % 3];
        double det = a[0][0] * cof[0][0] + a[0][1] * cof[0][1] + a[0][2] * cof[0][2];
        for (unsigned v = 0; v < m->mNumVertices; v++, g->v_at++) {
            const struct aiVector3D* p = &m->mVertices[v];
            for (int r = 0; r < 3; r++)
                out->positions[3 * g->v_at + r] =
                    to_float(w[4 * r] * (double)p->x + w[4 * r + 1] * (double)p->y +
                             w[4 * r + 2] * (double)p->z + w[4 * r + 3]);
            if (out->normals) {
                const struct aiVector3D* n = &m->mNormals[v];
                double t[3], len = 0.0;
                for (int r = 0; r < 3; r++) {
                    t[r] = cof[r][0] * n->x + cof[r][1] * n->y + cof[r][2] * n->z;
                    len += t[r] * t[r];
                }
                /* cof = det x inverse^T: the direction, with the sign of det; the length of
                 * the file's normal is kept (1 for a valid glTF). */
                double keep = sqrt((double)n->x * n->x + (double)n->y * n->y + (double)n->z * n->z);
                double scale = len > 0.0 ? keep / sqrt(len) * (det < 0.0 ? -1.0 : 1.0) : 0.0;
                for (int r = 0; r < 3; r++) /* + 0.0: no -0 */
                    out->normals[3 * g->v_at + r] = to_float(t[r] * scale + 0.0);
            }
            if (out->texcoords) {
                out->texcoords[2 * g->v_at] = m->mTextureCoords[0][v].x;
                out->texcoords[2 * g->v_at + 1] = m->mTextureCoords[0][v].y;
            }
            if (out->colors) {
                const struct aiColor4D* c = &m->mColors[0][v];
                float* d = out->colors + 4 * g->v_at;
                d[0] = c->r;
                d[1] = c->g;
                d[2] = c->b;
                d[3] = c->a;
            }
        }
        for (unsigned f = 0; f < m->mNumFaces; f++) {
            const struct aiFace* face = &m->mFaces[f];
            unsigned n = face->mNumIndices;
            if (n < 3)
                continue;
            for (unsigned k = 0; k < n; k++) {
                /* A mirroring transform reverses the winding (first index kept first). */
                unsigned src_k = det < 0.0 ? (n - k) % n : k;
                unsigned idx = face->mIndices[src_k];
                if (idx >= m->mNumVertices)
                    return adv__fail_at(ADV_ERR_FORMAT, g->src->name, 0,
                                        "face %u of a mesh refers to vertex %u of %u", f, idx,
                                        m->mNumVertices);
                out->indices[g->i_at++] = (uint32_t)(base + idx);
            }
            out->face_offsets[++g->f_at] = (uint32_t)g->i_at;
        }
    }
    for (unsigned c = 0; c < node->mNumChildren; c++) {
        adv_result r = visit(g, node->mChildren[c], &world, depth + 1, fill);
        if (r != ADV_OK)
            return r;
    }
    return ADV_OK;
}

static adv_result merge_scene(const adv__mesh_source* src, const struct aiScene* scene,
                              adv_mesh* out)
{
    if (!scene->mRootNode)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, 0, "the scene has no nodes");
    merge g = { .src = src, .scene = scene, .normals = true, .texcoords = true, .colors = true };
    struct aiMatrix4x4 identity = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    adv_result r = visit(&g, scene->mRootNode, &identity, 0, false);
    if (r != ADV_OK)
        return r;
    if (g.skipped_faces)
        adv_logf(ADV_LOG_WARN, "%s: %llu point and line primitives skipped (not faces)", src->name,
                 (unsigned long long)g.skipped_faces);
    const bool some[3] = { g.any_normals && !g.normals, g.any_texcoords && !g.texcoords,
                           g.any_colors && !g.colors };
    static const char* const what[3] = { "normals", "texture coordinates", "colours" };
    for (int a = 0; a < 3; a++)
        if (some[a])
            adv_logf(ADV_LOG_WARN, "%s: some meshes have no %s; %s are not loaded", src->name,
                     what[a], what[a]);
    if (g.vertices == 0)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, 0, "no vertices (no mesh instances)");
    uint32_t attribs = (g.normals ? ADV_MESH_NORMALS : 0u) |
                       (g.texcoords ? ADV_MESH_TEXCOORDS : 0u) | (g.colors ? ADV_MESH_COLORS : 0u);
    r = adv__mesh_alloc(out, src->name, g.vertices, attribs, g.faces, g.indices, src->allocator);
    if (r != ADV_OK)
        return r;
    g.out = out;
    r = visit(&g, scene->mRootNode, &identity, 0, true);
    if (r != ADV_OK)
        adv_mesh_deinit(out);
    return r;
}

bool adv__assimp_knows_extension(const char* ext)
{
    pthread_mutex_lock(&assimp_lock);
    bool known = aiIsExtensionSupported(ext) == AI_TRUE;
    pthread_mutex_unlock(&assimp_lock);
    return known;
}

adv_result adv__load_assimp(const adv__mesh_source* src, adv_mesh_format format, adv_mesh* out)
{
    json_scan scan = { .src = src };
    adv_result r = ADV_OK;
    if (format == ADV_MESH_FORMAT_GLB)
        r = check_glb(src, &scan);
    else if (format == ADV_MESH_FORMAT_GLTF)
        r = check_gltf(src, &scan);
    if (r == ADV_OK && format != ADV_MESH_FORMAT_ASSIMP)
        r = check_counts(&scan);
    if (r != ADV_OK)
        return r;

    /* The name assimp sees: the real path (so that buffers beside it resolve), with the
     * extension of the format when the desc forced one. */
    const char* ext = format == ADV_MESH_FORMAT_GLB ? ".glb" : ".gltf";
    const char* base = src->path ? src->path : src->name;
    size_t n = strlen(base);
    bool add_ext = format != ADV_MESH_FORMAT_ASSIMP && adv_mesh_format_from_path(base) != format;
    char* main_path = malloc(n + 6);
    if (!main_path)
        return adv__fail_at(ADV_ERR_OUT_OF_MEMORY, src->name, 0, "out of memory");
    memcpy(main_path, base, n + 1);
    if (add_ext)
        memcpy(main_path + n, ext, strlen(ext) + 1);

    io_ctx ctx = { .src = src,
                   .main_path = main_path,
                   .budget = src->max_file_size > src->size ? src->max_file_size - src->size : 0 };
    struct aiFileIO io = { io_open, io_close, (char*)&ctx };
    log_sink sink = { .name = src->name };
    struct aiLogStream stream = { on_assimp_log, (char*)&sink };

    pthread_mutex_lock(&assimp_lock);
    aiAttachLogStream(&stream);
    struct aiPropertyStore* props = aiCreatePropertyStore();
    aiSetImportPropertyInteger(props, AI_CONFIG_IMPORT_NO_SKELETON_MESHES, 1);
    const struct aiScene* scene =
        aiImportFileExWithProperties(main_path, aiProcess_ValidateDataStructure, &io, props);
    if (!scene) {
        const char* why = aiGetErrorString();
        r = adv__fail_at(ADV_ERR_FORMAT, src->name, 0, "assimp: %s",
                         why && *why          ? why
                         : sink.last_error[0] ? sink.last_error
                                              : "import failed");
    } else {
        r = merge_scene(src, scene, out);
        aiReleaseImport(scene);
    }
    aiReleasePropertyStore(props);
    aiDetachLogStream(&stream);
    pthread_mutex_unlock(&assimp_lock);
    free(main_path);
    return r;
}

/* ==== writing glTF ============================================================================ */

/* Text built in memory (the JSON), through the allocator-free adv__vec. */
static bool json_printf(adv__vec* s, const char* fmt, ...) ADV_PRINTF(2, 3);
static bool json_printf(adv__vec* s, const char* fmt, ...)
{
    char buf[512];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (n < 0 || (size_t)n >= sizeof buf)
        return false;
    char* d = adv__vec_push(s, (size_t)n);
    if (!d)
        return false;
    memcpy(d, buf, (size_t)n);
    return true;
}

/* Bytes to the file, raw (GLB) or base64 (a data: URI), through a buffer of 3 KiB. */
typedef struct sink {
    FILE* fp;
    bool base64;
    unsigned char buf[3072];
    size_t used;
} sink;

static void sink_flush(sink* s)
{
    if (!s->base64) {
        fwrite(s->buf, 1, s->used, s->fp);
        s->used = 0;
        return;
    }
    static const char b64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    char out[4096];
    size_t k = 0;
    for (size_t i = 0; i < s->used; i += 3) {
        size_t left = s->used - i;
        uint32_t v = (uint32_t)s->buf[i] << 16 | (left > 1 ? (uint32_t)s->buf[i + 1] << 8 : 0) |
                     (left > 2 ? s->buf[i + 2] : 0);
        out[k++] = b64[v >> 18 & 63];
        out[k++] = b64[v >> 12 & 63];
        out[k++] = left > 1 ? b64[v >> 6 & 63] : '=';
        out[k++] = left > 2 ? b64[v & 63] : '=';
    }
    fwrite(out, 1, k, s->fp);
    s->used = 0;
}

static void sink_f32(sink* s, float f)
{
    if (s->used + 4 > sizeof s->buf)
        sink_flush(s);
    uint32_t b;
    memcpy(&b, &f, 4);
    adv__put_le32(s->buf + s->used, b);
    s->used += 4;
}

static void sink_u32(sink* s, uint32_t v)
{
    if (s->used + 4 > sizeof s->buf)
        sink_flush(s);
    adv__put_le32(s->buf + s->used, v);
    s->used += 4;
}

typedef struct view {
    size_t offset, length;
} view;

static bool write_json(adv__vec* j, const adv_mesh* m, size_t triangles, const view* views,
                       size_t buffer_size, bool binary)
{
    float lo[3], hi[3];
    adv_mesh_bounds(m, lo, hi);
    bool ok = json_printf(j, "{\"asset\":{\"version\":\"2.0\",\"generator\":\"advgl\"},"
                             "\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0}],"
                             "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0");
    /* Accessors and views: 0 positions, then normals, texcoords, colours, indices. */
    static const char* const semantic[] = { "NORMAL", "TEXCOORD_0", "COLOR_0" };
    static const char* const type[] = { "VEC3", "VEC2", "VEC4" };
    const bool present[] = { m->normals != NULL, m->texcoords != NULL, m->colors != NULL };
    int accessor = 1;
    for (int a = 0; a < 3; a++)
        if (present[a])
            ok = ok && json_printf(j, ",\"%s\":%d", semantic[a], accessor++);
    ok = ok && json_printf(j, "},\"indices\":%d,\"mode\":4}]}],\"accessors\":[", accessor);
    ok = ok && json_printf(j,
                           "{\"bufferView\":0,\"componentType\":5126,\"count\":%zu,"
                           "\"type\":\"VEC3\",\"min\":[%.9g,%.9g,%.9g],"
                           "\"max\":[%.9g,%.9g,%.9g]}",
                           m->vertex_count, (double)lo[0], (double)lo[1], (double)lo[2],
                           (double)hi[0], (double)hi[1], (double)hi[2]);
    int view_at = 1;
    for (int a = 0; a < 3; a++)
        if (present[a])
            ok = ok && json_printf(j,
                                   ",{\"bufferView\":%d,\"componentType\":5126,"
                                   "\"count\":%zu,\"type\":\"%s\"}",
                                   view_at++, m->vertex_count, type[a]);
    ok = ok && json_printf(j,
                           ",{\"bufferView\":%d,\"componentType\":5125,\"count\":%zu,"
                           "\"type\":\"SCALAR\"}],\"bufferViews\":[",
                           view_at, 3 * triangles);
    for (int v = 0; v <= view_at; v++)
        ok = ok && json_printf(j,
                               "%s{\"buffer\":0,\"byteOffset\":%zu,\"byteLength\":%zu,"
                               "\"target\":%d}",
                               v ? "," : "", views[v].offset, views[v].length,
                               v == view_at ? 34963 : 34962);
    ok = ok && json_printf(j, "],\"buffers\":[{\"byteLength\":%zu%s", buffer_size,
                           binary ? "}]}" : ",\"uri\":\"data:application/octet-stream;base64,");
    return ok;
}

adv_result adv__save_gltf(FILE* fp, const adv_mesh* m, const char* path, bool binary)
{
    size_t triangles;
    adv_result r = adv__fan_check(m, path, &triangles);
    if (r != ADV_OK)
        return r;
    /* The buffer: positions, normals, texcoords, colours, indices (all 4-byte aligned). */
    view views[5];
    size_t at = 0, nv = 0, vc = m->vertex_count;
    const size_t widths[4] = { 3, m->normals ? 3u : 0u, m->texcoords ? 2u : 0u,
                               m->colors ? 4u : 0u };
    for (int a = 0; a < 4; a++)
        if (widths[a]) {
            views[nv++] = (view){ at, vc * widths[a] * 4 };
            at += vc * widths[a] * 4;
        }
    views[nv++] = (view){ at, triangles * 12 };
    at += triangles * 12;
    if (binary && at > UINT32_MAX - 4096)
        return adv__fail_at(ADV_ERR_LIMIT, path, 0,
                            "%zu bytes of mesh data do not fit a GLB (4 GiB)", at);

    adv__vec json = adv__vec_make(1, NULL);
    if (!write_json(&json, m, triangles, views, at, binary)) {
        adv__vec_free(&json);
        return adv__fail_at(ADV_ERR_OUT_OF_MEMORY, path, 0, "out of memory");
    }
    sink s = { .fp = fp, .base64 = !binary };
    if (binary) {
        size_t json_len = (json.count + 3) & ~(size_t)3, bin_len = at;
        unsigned char h[20];
        memcpy(h, "glTF", 4);
        adv__put_le32(h + 4, 2);
        adv__put_le32(h + 8, (uint32_t)(GLB_HEADER + 8 + json_len + 8 + bin_len));
        adv__put_le32(h + 12, (uint32_t)json_len);
        adv__put_le32(h + 16, GLB_CHUNK_JSON);
        fwrite(h, 1, sizeof h, fp);
        fwrite(json.data, 1, json.count, fp);
        for (size_t i = json.count; i < json_len; i++)
            fputc(' ', fp);
        adv__put_le32(h, (uint32_t)bin_len);
        adv__put_le32(h + 4, GLB_CHUNK_BIN);
        fwrite(h, 1, 8, fp);
    } else {
        fwrite(json.data, 1, json.count, fp);
    }
    adv__vec_free(&json);

    for (size_t i = 0; i < 3 * vc; i++)
        sink_f32(&s, m->positions[i]);
    for (size_t i = 0; m->normals && i < 3 * vc; i++)
        sink_f32(&s, m->normals[i]);
    for (size_t i = 0; m->texcoords && i < 2 * vc; i++) /* glTF's v runs down the image */
        sink_f32(&s, i % 2 ? 1.0f - m->texcoords[i] : m->texcoords[i]);
    for (size_t i = 0; m->colors && i < 4 * vc; i++)
        sink_f32(&s, m->colors[i]);
    for (size_t f = 0; f < m->face_count; f++) {
        const uint32_t* idx = adv_mesh_face(m, f);
        for (uint32_t i = 1; i + 1 < adv_mesh_face_size(m, f); i++) {
            sink_u32(&s, idx[0]);
            sink_u32(&s, idx[i]);
            sink_u32(&s, idx[i + 1]);
        }
    }
    sink_flush(&s);
    if (!binary)
        fputs("\"}]}\n", fp);
    return ADV_OK;
}
