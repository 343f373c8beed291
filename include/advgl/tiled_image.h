/*
 * advgl/tiled_image.h -- an image file read in tiles, never whole: the backing store of texture
 * roaming (course 5.5, advgl/texture_roam_gl.h), where the image is many times larger than
 * any texture and than the memory one would spend on it.
 *
 * Layer: advgl_io (core, image; zlib). No GL.
 *
 * The format is docs/tiled-image-format.md: a 32-byte header (magic "ADVTILE\0", version 1,
 * width, height, channels, tile size, compression), the tiles one after another, each a zlib
 * stream of its U8 texels (rows top first, channels interleaved), the tile table (offset and
 * size of every tile, row-major) and an 8-byte footer holding the table's offset. The writer
 * streams: it never holds more than one tile, writes the table last, and publishes the file
 * atomically (advgl/atomic_file.h). The reader reads the header and the table, checks every
 * field of them before it allocates anything sized by them, and then reads only the tiles a
 * request covers (pread), keeping the last few decompressed tiles in a small cache.
 *
 * Every malformed input (truncated, wrong magic or version, sizes out of range or
 * overflowing, tiles overlapping, out of order, past the table or empty, a zlib stream that
 * is corrupt, short or too long) is ADV_ERR_FORMAT or ADV_ERR_LIMIT with one message naming
 * the file and the field; nothing is allocated beyond what the file's own size justifies.
 */
#ifndef ADVGL_TILED_IMAGE_H
#define ADVGL_TILED_IMAGE_H

#include <advgl/core.h>
#include <advgl/image.h>
#include <advgl/texture_roam.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Format limits (also the reader's): each dimension 1..2^20, tile size 8..4096, channels 1..4,
 * at most 2^22 tiles. */
#define ADV_TILED_IMAGE_MAX_DIMENSION ((uint32_t)1 << 20)
#define ADV_TILED_IMAGE_MIN_TILE 8u
#define ADV_TILED_IMAGE_MAX_TILE 4096u
#define ADV_TILED_IMAGE_MAX_TILES ((uint32_t)1 << 22)

typedef struct adv_tiled_image_info {
    uint32_t width, height;   /* texels */
    uint32_t channels;        /* 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA; U8 */
    uint32_t tile_size;       /* square tiles; the last column and row may be narrower */
    uint32_t columns, rows;   /* ceil(width / tile_size), ceil(height / tile_size) */
} adv_tiled_image_info;

/* ---- writing ---------------------------------------------------------------------------- */

typedef struct adv_tiled_image_write_desc {
    uint32_t width, height;   /* required, 1..ADV_TILED_IMAGE_MAX_DIMENSION */
    uint32_t channels;        /* required, 1..4 */
    uint32_t tile_size;       /* default 256; 8..4096 */
    int level;                /* zlib level 1..9; default (0): 1, the fastest, which is
                                 plenty for flat regions */
} adv_tiled_image_write_desc;

typedef struct adv_tiled_image_writer adv_tiled_image_writer;

/* Start writing path (a temporary next to it until the commit). ADV_ERR_INVALID_ARGUMENT or
 * ADV_ERR_LIMIT (logged, naming the field) for a bad desc; ADV_ERR_IO (logged). */
adv_result adv_tiled_image_writer_open(adv_tiled_image_writer** out, const char* path,
                                       const adv_tiled_image_write_desc* desc);
/* The shape of tile (column, row): its first texel and size. */
void adv_tiled_image_writer_tile_span(const adv_tiled_image_writer* w, uint32_t column,
                                      uint32_t row, uint32_t* x, uint32_t* y, uint32_t* width,
                                      uint32_t* height);
/* Append the next tile in row-major order (column 0 .. columns-1 of row 0, then row 1 ...):
 * a U8 image of exactly that tile's size and the file's channels (ADV_ERR_INVALID_ARGUMENT,
 * logged, otherwise). ADV_ERR_IO (logged) when writing fails. */
adv_result adv_tiled_image_writer_put(adv_tiled_image_writer* w, const adv_image* tile);
/* After the last tile: write the table and publish the file. ADV_ERR_INVALID_ARGUMENT (logged)
 * when tiles are missing; ADV_ERR_IO. Frees w in every case. */
adv_result adv_tiled_image_writer_commit(adv_tiled_image_writer* w);
/* Discard the temporary and free w; safe on NULL. */
void adv_tiled_image_writer_abort(adv_tiled_image_writer* w);

/* ---- reading ---------------------------------------------------------------------------- */

typedef struct adv_tiled_image_read_desc {
    uint32_t cache_tiles;     /* decompressed tiles kept; default 16 */
    uint64_t max_pixels;      /* refuse larger images (ADV_ERR_LIMIT); default 2^32 */
    const adv_allocator* allocator; /* NULL: malloc */
    bool probe;               /* log the reader's failures at DEBUG instead of ERROR: for a
                                 check whose failure the caller handles itself (a cache that
                                 is made again when damaged); default off */
} adv_tiled_image_read_desc;

typedef struct adv_tiled_image_stats {
    uint64_t tiles_decoded;   /* tiles read from the file and decompressed */
    uint64_t cache_hits;      /* tile requests served from the cache */
    uint64_t bytes_read;      /* compressed bytes read (header and table included) */
} adv_tiled_image_stats;

typedef struct adv_tiled_image adv_tiled_image;

/* Open path and check its header and table (only those are read here). ADV_ERR_IO when it
 * cannot be opened or read; ADV_ERR_FORMAT / ADV_ERR_LIMIT (logged: the file and the field);
 * ADV_ERR_OUT_OF_MEMORY. *out is NULL on failure. */
adv_result adv_tiled_image_open(adv_tiled_image** out, const char* path,
                                const adv_tiled_image_read_desc* desc);
/* The same over bytes in memory (kept by reference until the close); name is for messages. */
adv_result adv_tiled_image_open_memory(adv_tiled_image** out, const void* data, size_t size,
                                       const char* name, const adv_tiled_image_read_desc* desc);
/* Close the file and free everything; safe on NULL. */
void adv_tiled_image_close(adv_tiled_image* t);

const adv_tiled_image_info* adv_tiled_image_get_info(const adv_tiled_image* t);
adv_tiled_image_stats adv_tiled_image_get_stats(const adv_tiled_image* t);

/* Texels [x, x + dst->width) x [y, y + dst->height) of the image into dst, which the caller
 * initialised as a U8 image with the file's channels (ADV_ASSERT otherwise). Reads and
 * decompresses only the tiles the rectangle covers (or finds them in the cache).
 * ADV_ERR_INVALID_ARGUMENT (logged) when the rectangle leaves the image; ADV_ERR_FORMAT
 * (logged: the file, the tile and what is wrong) for a damaged tile; ADV_ERR_IO. */
adv_result adv_tiled_image_read_rect(adv_tiled_image* t, uint64_t x, uint64_t y, adv_image* dst);

/* A source for advgl/texture_roam_gl.h reading from t (which must outlive its use). */
adv_roam_source adv_tiled_image_roam_source(adv_tiled_image* t);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_TILED_IMAGE_H */
