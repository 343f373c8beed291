/* advgl_io: what every mesh format file (mesh_io_<format>.c) is given and shares (not
 * installed): the input, the limits, building the adv_mesh, byte order. The formats include
 * this (and through it the toolbox, text_lexer.h) and their own entry header
 * mesh_io_<format>.h; only the dispatcher, mesh_io.c, includes those entry headers, so no
 * format sees another. */
#ifndef ADVGL_IO_MESH_FORMAT_H
#define ADVGL_IO_MESH_FORMAT_H

#include "io/text_lexer.h"

#include <advgl/mesh_io.h>

#include <stdio.h>

#define ADV__MESH_MAX_COUNT ((uint64_t)UINT32_MAX - 1) /* adv_mesh's own limit */

/* One input: the whole file (or the caller's buffer), and where it came from. data[size] is
 * readable and 0 when the buffer was read from a file; memory loads are copied so that the
 * same holds for them.
 *
 * A reader, adv__load_<format>(src, out), fills *out (zeroed on failure, one message
 * logged) and leaves validation and joining to the dispatcher. It runs in the C numeric
 * locale. */
typedef struct adv__mesh_source {
    const char* data;
    size_t size;
    const char* name;               /* for messages */
    const char* path;               /* the file's path (glTF buffers beside it); NULL: memory */
    uint64_t max_file_size;         /* resolved default */
    const adv_allocator* allocator; /* the mesh arrays and scratch */
} adv__mesh_source;

/* A writer, adv__save_<format>(fp, m, path, ...), gets a valid m and writes to fp only (the
 * dispatcher commits or aborts the atomic file, which catches write errors); a failure of
 * its own (a limit, memory) is logged naming path and returned. It runs in the C numeric
 * locale. */

/* adv_mesh_init with the limits and the out-of-memory case logged once, naming the file. */
adv_result adv__mesh_alloc(adv_mesh* m, const char* name, uint64_t vertex_count, uint32_t attribs,
                           uint64_t face_count, uint64_t index_count,
                           const adv_allocator* allocator);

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

#endif /* ADVGL_IO_MESH_FORMAT_H */
