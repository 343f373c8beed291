/*
 * advgl/png.h -- PNG files through libspng: whole-image read and write, and a row-streaming
 * writer for images too large to hold in memory (tiled renders write one band of tiles at a
 * time).
 *
 * Layer: advgl_io (image, core; libspng).
 *
 * Safety: every read is bounded (width, height and pixel count limits are checked before any
 * allocation), CRC and zlib errors are reported, and the error message names the file (or the
 * name given for a memory buffer) and what is wrong. Writes go to "<path>.tmp-XXXXXX" in the
 * same directory and are renamed over <path> only when complete, so a failure never leaves
 * half a PNG behind.
 */
#ifndef ADVGL_PNG_H
#define ADVGL_PNG_H

#include <advgl/image.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct adv_png_read_desc {
    uint64_t max_pixels;    /* default 1 << 28 (16384 x 16384); larger files: ADV_ERR_LIMIT */
    uint32_t max_dimension; /* default 1 << 20 per side */
    const adv_allocator* allocator; /* for the image pixels; default malloc */
} adv_png_read_desc;

/* Read a PNG into *img (initialised here). The result keeps the file's channel layout:
 * grey -> 1, grey+alpha -> 2, RGB and palettes without transparency -> 3, otherwise 4.
 * A tRNS chunk counts as alpha: grey with a tRNS key gives 2 channels, RGB or a palette
 * with tRNS gives 4. 8-bit and lower depths give U8 images (1, 2 and 4-bit grey scaled to
 * 0..255); 16-bit files give F32 images (value / 65535). Ancillary chunks (text, ICC, Exif)
 * are not returned; one over 16 MiB is skipped, and more than 64 MiB of them decompressed
 * is ADV_ERR_LIMIT. On failure *img is zeroed.
 * desc may be NULL. Errors: ADV_ERR_IO (cannot open/read), ADV_ERR_FORMAT (not a PNG,
 * truncated, bad CRC, bad zlib data), ADV_ERR_LIMIT (dimensions beyond desc). */
adv_result adv_png_read(adv_image* img, const char* path, const adv_png_read_desc* desc);

/* The same from memory; name is used in messages (for example the original path). */
adv_result adv_png_read_memory(adv_image* img, const void* data, size_t size, const char* name,
                               const adv_png_read_desc* desc);

typedef struct adv_png_write_desc {
    uint32_t bit_depth;    /* 8 (default) or 16. F32 images default to 8 too; values are
                                 clamped to [0,1] and rounded. */
    int compression_level; /* zlib level 0-9; 0 = default (6). Use -1 for level 0 (store). */
} adv_png_write_desc;

/* Write img (any channel count, U8 or F32) to path, atomically. desc may be NULL. */
adv_result adv_png_write(const char* path, const adv_image* img, const adv_png_write_desc* desc);

/* ---- row-streaming writer --------------------------------------------------------------- */

typedef struct adv_png_writer adv_png_writer; /* opaque */

/* Start writing a width x height PNG with the given channel count (1-4) to a temporary file
 * beside path. Nothing is renamed until adv_png_writer_close succeeds. */
adv_result adv_png_writer_open(adv_png_writer** out, const char* path, uint32_t width,
                               uint32_t height, uint32_t channels, const adv_png_write_desc* desc);

/* Append all rows of strip (top row first). strip->width and channels must equal the
 * writer's; the type may be U8 or F32 (converted). Writing more rows than the height is
 * ADV_ERR_INVALID_ARGUMENT (and none of the strip is written), as is a width or channel
 * mismatch. After any error the writer is spoilt: later writes return that error and
 * close fails, removing the temporary. Memory use is independent of the image height. */
adv_result adv_png_writer_write_rows(adv_png_writer* w, const adv_image* strip);

/* Rows written so far. */
uint32_t adv_png_writer_rows_written(const adv_png_writer* w);

/* Finish: when every row was written, flush, close and rename onto the final path. If rows
 * are missing (ADV_ERR_INVALID_ARGUMENT) or any step fails (ADV_ERR_IO), the temporary file
 * is removed and an error returned. The writer is freed in every case. */
adv_result adv_png_writer_close(adv_png_writer* w);

/* Give up: remove the temporary file and free the writer. NULL is allowed. */
void adv_png_writer_abort(adv_png_writer* w);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_PNG_H */
