/*
 * advgl/tiled_image.h -- an image file read in tiles, never whole: the backing store of texture
 * roaming (course 5.5, advgl/texture_roam_gl.h), where the image is many times larger than
 * any texture and than the memory one would spend on it, and the output of `advgl tile -o
 * OUT.tif` for renders too large for one zlib stream.
 *
 * Layer: advgl_io (core, image; libtiff, libdeflate, zlib, pthreads). No GL.
 *
 * The file is a tiled TIFF (BigTIFF when it could pass 4 GiB), what GDAL, libvips, QGIS and
 * image viewers read; README.md, "Tiled TIFF files", says what is written and what is accepted.
 * The writer: 8-bit grey, grey+alpha, RGB or RGBA, square tiles (256 by default), each tile
 * deflated (libdeflate) on a small pool of threads and stored with TIFFWriteRawTile in order,
 * so the file is the same bytes whatever the number of threads; published atomically
 * (advgl/atomic_file.h). It holds a few rows of tiles at most, never the image. The reader
 * opens the file with libtiff, checks every field of the first image directory and every tile's
 * place in the file before it allocates anything sized by them, and then reads only the
 * tiles a request covers, keeping the last few decoded tiles in a small cache. Deflate tiles
 * (what advgl writes, and GDAL's and libvips' usual choice) are inflated here with zlib, so
 * every stream is checked exactly; the other lossless codecs libtiff has (none, LZW,
 * PackBits, ZSTD, LZMA) are decoded by libtiff.
 *
 * Every malformed input (not a TIFF, truncated, an image directory libtiff refuses, sizes out of
 * range or overflowing, a layout other than 8-bit unsigned interleaved grey/RGB(A) in square
 * tiles, a lossy or unknown compression, tiles missing, overlapping each other, the header or
 * the image directory, running past the end of the file, a deflate stream that is corrupt,
 * short, long or followed by junk) is ADV_ERR_FORMAT or ADV_ERR_LIMIT with one message naming
 * the file and the field. libtiff's own errors and warnings go to the log (adv_logf), never
 * to stderr; nothing aborts.
 */
#ifndef ADVGL_TILED_IMAGE_H
#define ADVGL_TILED_IMAGE_H

#include <advgl/core.h>
#include <advgl/image.h>
#include <advgl/texture_roam.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Limits (the writer's and the reader's): each dimension 1..2^20, tile size 16..4096 and a
 * multiple of 16 (TIFF's rule for tiles), channels 1..4, at most 2^22 tiles. */
#define ADV_TILED_IMAGE_MAX_DIMENSION ((uint32_t)1 << 20)
#define ADV_TILED_IMAGE_MIN_TILE      16u
#define ADV_TILED_IMAGE_MAX_TILE      4096u
#define ADV_TILED_IMAGE_MAX_TILES     ((uint32_t)1 << 22)

typedef struct adv_tiled_image_info {
    uint32_t width, height; /* texels */
    uint32_t channels;      /* 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA; U8 */
    uint32_t tile_size;     /* square tiles; the last column and row hang over the edge */
    uint32_t columns, rows; /* ceil(width / tile_size), ceil(height / tile_size) */
    uint32_t compression;   /* the TIFF Compression value (8: deflate, as advgl writes) */
    bool bigtiff;           /* BigTIFF (64-bit offsets) rather than classic TIFF */
} adv_tiled_image_info;

/* ---- writing ---------------------------------------------------------------------------- */

typedef struct adv_tiled_image_write_desc {
    uint32_t width, height;  /* required, 1..ADV_TILED_IMAGE_MAX_DIMENSION */
    uint32_t channels;       /* required, 1..4: grey, grey+alpha, RGB, RGBA (alpha
                                 unassociated, as in PNG) */
    uint32_t tile_size;      /* default 256; 16..4096, a multiple of 16 */
    int level;               /* deflate level 1..12 (libdeflate); default (0): 6 */
    uint32_t threads;        /* threads deflating tiles; default (0): one per online CPU (at
                                 most 64); 1: all in the calling thread, none started */
    bool bigtiff;            /* BigTIFF even when classic TIFF would do; default off:
                                 BigTIFF exactly when the file could pass 4 GiB */
    size_t max_buffer_bytes; /* rows of tiles held for the threads in write_rows (at least
                                 one row of tiles, at most 4); default 48 MiB */
    void (*progress)(void* user, uint64_t done, uint64_t count); /* optional: after each tile
                                 is written, in the calling thread: tiles written, of count */
    void* progress_user;
} adv_tiled_image_write_desc;

typedef struct adv_tiled_image_writer adv_tiled_image_writer;

/* Start writing path (a temporary next to it until the commit). ADV_ERR_INVALID_ARGUMENT or
 * ADV_ERR_LIMIT (logged, naming the field) for a bad desc; ADV_ERR_IO (logged). */
adv_result adv_tiled_image_writer_open(adv_tiled_image_writer** out, const char* path,
                                       const adv_tiled_image_write_desc* desc);

/* The next rows of the image, top first: a U8 image of the file's width and channels (any
 * stride, any number of rows; ADV_ERR_INVALID_ARGUMENT, logged, otherwise or past the last
 * row). Each completed row of tiles goes to the threads; the call returns once the rows are
 * copied, waiting only while every row-of-tiles buffer is still being compressed. ADV_ERR_IO
 * (logged) when writing fails. */
adv_result adv_tiled_image_writer_write_rows(adv_tiled_image_writer* w, const adv_image* rows);

/* Makes one tile's texels: tile is a U8 image of the file's channels sized to the tile's part
 * of the image (the last column and row are narrower), its top-left texel (x, y). Called
 * from the writer's threads at once for different tiles: it must be safe to call
 * concurrently. A result other than ADV_OK stops the writer and is returned by
 * adv_tiled_image_writer_fill. */
typedef adv_result (*adv_tiled_image_fill_fn)(void* user, adv_image* tile, uint32_t x, uint32_t y);

/* Every tile of the image from fill (so making the texels, not only deflating them, runs on
 * all the threads), written in order; returns when the last is written. Only on a writer
 * that was given no rows (ADV_ERR_INVALID_ARGUMENT, logged). fill's error (logged, naming the
 * tile) or ADV_ERR_IO. */
adv_result adv_tiled_image_writer_fill(adv_tiled_image_writer* w, adv_tiled_image_fill_fn fill,
                                       void* user);

/* After the last row or the fill: write the image directory and publish the file.
 * ADV_ERR_INVALID_ARGUMENT (logged) when rows are missing; ADV_ERR_IO. Frees w in every case. */
adv_result adv_tiled_image_writer_commit(adv_tiled_image_writer* w);
/* Stop the threads, discard the temporary and free w; safe on NULL. */
void adv_tiled_image_writer_abort(adv_tiled_image_writer* w);

/* ---- reading ---------------------------------------------------------------------------- */

typedef struct adv_tiled_image_read_desc {
    uint32_t cache_tiles;           /* decoded tiles kept; default 16 */
    uint64_t max_pixels;            /* refuse larger images (ADV_ERR_LIMIT); default 2^32 */
    const adv_allocator* allocator; /* NULL: malloc (libtiff allocates its own) */
    bool probe;                     /* log the reader's failures (and libtiff's warnings) at DEBUG
                                 instead of ERROR (WARN): for a check whose failure the
                                 caller handles itself (a cache that is made again when
                                 damaged); default off */
} adv_tiled_image_read_desc;

typedef struct adv_tiled_image_stats {
    uint64_t tiles_decoded; /* tiles read from the file and decompressed */
    uint64_t cache_hits;    /* tile requests served from the cache */
    uint64_t bytes_read;    /* bytes read from the file (header and directory included) */
} adv_tiled_image_stats;

typedef struct adv_tiled_image adv_tiled_image;

/* Open path and check its header, first image directory and tile offsets (no tile is read
 * here). ADV_ERR_IO when it cannot be opened or read; ADV_ERR_FORMAT / ADV_ERR_LIMIT
 * (logged: the file and the field); ADV_ERR_OUT_OF_MEMORY. *out is NULL on failure. */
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
 * decodes only the tiles the rectangle covers (or finds them in the cache).
 * ADV_ERR_INVALID_ARGUMENT (logged) when the rectangle leaves the image; ADV_ERR_FORMAT
 * (logged: the file, the tile and what is wrong) for a damaged tile; ADV_ERR_IO. */
adv_result adv_tiled_image_read_rect(adv_tiled_image* t, adv_image* dst, uint64_t x, uint64_t y);

/* A source for advgl/texture_roam_gl.h reading from t (which must outlive its use). */
adv_roam_source adv_tiled_image_roam_source(adv_tiled_image* t);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_TILED_IMAGE_H */
