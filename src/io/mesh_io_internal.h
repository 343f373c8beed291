/* advgl_io: what the mesh readers and writers of src/io/mesh_io*.c share (not installed).
 * mesh_io.c holds the public entry points (reading the file, picking the format, the C
 * locale, validation, joining), and each format has its own file. */
#ifndef ADVGL_IO_MESH_IO_INTERNAL_H
#define ADVGL_IO_MESH_IO_INTERNAL_H

#include <advgl/mesh_io.h>

#include <stdio.h>

#define ADV__MESH_MAX_COUNT ((uint64_t)UINT32_MAX - 1) /* adv_mesh's own limit */

/* One input: the whole file (or the caller's buffer), and where it came from. data[size] is
 * readable and 0 when the buffer was read from a file; memory loads are copied so that the
 * same holds for them. */
typedef struct adv__mesh_source {
    const char* data;
    size_t size;
    const char* name;                /* for messages */
    const char* path;                /* the file's path (glTF buffers beside it); NULL: memory */
    uint64_t max_file_size;          /* resolved default */
    const adv_allocator* allocator;  /* the mesh arrays and scratch */
} adv__mesh_source;

/* ---- messages: every failure logs exactly one of these ----------------------------------- */

/* Log "NAME:LINE: message" (or "NAME: message" for line 0) at error level; returns r. */
adv_result adv__mesh_fail(adv_result r, const char* name, size_t line, const char* fmt, ...)
    ADV_PRINTF(4, 5);

/* A token of the input made safe to print: at most 40 characters, non-printable bytes as
 * '?', "..." when cut. out must hold 48 bytes. */
const char* adv__mesh_quote(const char* s, size_t len, char out[48]);

/* The whole file at path into a buffer (through a) with a 0 after it, refusing more than cap
 * bytes (ADV_ERR_LIMIT); failures are logged as "NAME: cannot open: reason" (name: the label
 * for messages, usually path). Also used by the scene loader. */
adv_result adv__read_file(const char* path, const char* name, uint64_t cap,
                          const adv_allocator* a, char** data, size_t* size);

/* ---- the mesh being built ---------------------------------------------------------------- */

/* adv_mesh_init with the limits and the out-of-memory case logged once, naming the file. */
adv_result adv__mesh_alloc(adv_mesh* m, const char* name, uint64_t vertex_count, uint32_t attribs,
                           uint64_t face_count, uint64_t index_count,
                           const adv_allocator* allocator);

/* A growable array through an adv_allocator (which has no realloc). */
typedef struct adv__vec {
    void* data;
    size_t count, capacity, elem_size;
    const adv_allocator* allocator;
} adv__vec;

static inline adv__vec adv__vec_make(size_t elem_size, const adv_allocator* allocator)
{
    return (adv__vec){ .elem_size = elem_size, .allocator = allocator };
}
/* Room for n more elements; returns a pointer to them (count grows by n), NULL when out of
 * memory or the size overflows (v unchanged). */
void* adv__vec_push(adv__vec* v, size_t n);
void adv__vec_free(adv__vec* v);

/* ---- text input -------------------------------------------------------------------------- */

typedef struct adv__text {
    const char* p;
    const char* end;
    size_t line;  /* 1-based line of p */
    char comment; /* a byte that starts a comment up to the end of the line, or 0 */
} adv__text;

static inline bool adv__is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}
/* Skip spaces and tabs (not newlines). */
void adv__text_skip_blanks(adv__text* t);
/* True at the end of the input or of the line (after blanks; a comment counts as the end). */
bool adv__text_at_eol(adv__text* t);
/* Move past the next newline (or to the end). */
void adv__text_next_line(adv__text* t);
/* The next run of bytes on this line up to a blank, a newline or the comment byte; its
 * length (0 at the end of the line). */
size_t adv__text_token(adv__text* t, const char** tok);

typedef enum adv__num_status {
    ADV__NUM_OK = 0,
    ADV__NUM_NOT_A_NUMBER,
    ADV__NUM_NOT_FINITE,   /* nan, inf */
    ADV__NUM_OUT_OF_RANGE, /* finite but beyond float (or the integer type) */
} adv__num_status;

/* A decimal (or hex) floating-point token, as a float. Needs the C locale (see below). */
adv__num_status adv__parse_float(const char* tok, size_t len, float* out);
/* A decimal integer token with an optional sign; OUT_OF_RANGE beyond int64. */
adv__num_status adv__parse_int(const char* tok, size_t len, int64_t* out);

/* Log the standard message for a number token that did not parse ("line 3: 'abc' is not a
 * number"); what names the value ("x coordinate", "vertex count"). Returns ADV_ERR_FORMAT. */
adv_result adv__mesh_bad_number(const adv__mesh_source* src, size_t line, adv__num_status s,
                                const char* what, const char* tok, size_t len);

/* ---- formats ----------------------------------------------------------------------------- */

/* Readers fill *out (zeroed on failure, one message logged). The caller validates. */
/* Stable bottom-up merge sort of the ids[0..n) by less(ctx, a, b); tmp holds n ids. Stable,
 * so equal items keep their order (the first of duplicates stays first). */
typedef bool (*adv__id_less)(const void* ctx, uint32_t a, uint32_t b);
void adv__sort_ids(uint32_t* ids, uint32_t* tmp, size_t n, adv__id_less less, const void* ctx);

adv_result adv__load_obj(const adv__mesh_source* src, adv_mesh* out);
adv_result adv__load_ply(const adv__mesh_source* src, adv_mesh* out);
adv_result adv__load_stl(const adv__mesh_source* src, adv_mesh* out);
adv_result adv__load_off(const adv__mesh_source* src, adv_mesh* out);
/* glTF, GLB and everything else assimp reads (format says which; ASSIMP: by extension). */
adv_result adv__load_assimp(const adv__mesh_source* src, adv_mesh_format format, adv_mesh* out);

/* Is "ext" (with the dot) a format assimp can import? */
bool adv__assimp_knows_extension(const char* ext);

/* Writers: m is valid. They write to fp only (the caller commits or aborts the atomic file,
 * which catches write errors); a failure of their own (a limit, memory) is logged naming
 * path and returned. */
adv_result adv__save_obj(FILE* fp, const adv_mesh* m, const char* path);
adv_result adv__save_ply(FILE* fp, const adv_mesh* m, const char* path, bool ascii);
adv_result adv__save_stl(FILE* fp, const adv_mesh* m, const char* path, bool ascii);
adv_result adv__save_off(FILE* fp, const adv_mesh* m, const char* path);
adv_result adv__save_gltf(FILE* fp, const adv_mesh* m, const char* path, bool binary);

/* The fan triangulation's size checked against the index limit (logged as ADV_ERR_LIMIT). */
adv_result adv__fan_check(const adv_mesh* m, const char* path, size_t* triangles);

/* Byte order helpers for the binary formats. */
static inline uint32_t adv__le32(const unsigned char* p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}
static inline void adv__put_le32(unsigned char* p, uint32_t v)
{
    p[0] = (unsigned char)v;
    p[1] = (unsigned char)(v >> 8);
    p[2] = (unsigned char)(v >> 16);
    p[3] = (unsigned char)(v >> 24);
}

#endif /* ADVGL_IO_MESH_IO_INTERNAL_H */
