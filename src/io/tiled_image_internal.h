/* advgl_io: what the tiled TIFF reader (tiled_image.c) and writer (tiled_image_write.c) share
 * (not installed). */
#ifndef ADVGL_IO_TILED_IMAGE_INTERNAL_H
#define ADVGL_IO_TILED_IMAGE_INTERNAL_H

#include <advgl/tiled_image.h>

#include <stddef.h>
#include <tiffio.h>

static inline uint32_t adv__div_up(uint32_t a, uint32_t b) { return a / b + (a % b != 0); }

/* The shape checks shared by the writer's desc and the reader's directory: dimensions,
 * channels, tile size (16..4096, a multiple of 16), tile count. Logs one message naming `name`
 * and the field (TIFF's tag name) at `level`; `bad` for a value out of range, ADV_ERR_LIMIT
 * for too many tiles. */
adv_result adv__tiled_check_shape(const char* name, uint32_t width, uint32_t height,
                                  uint32_t channels, uint32_t tile, adv_result bad,
                                  adv_log_level level);

/* Where libtiff's messages about one file go. */
typedef struct adv__tiff_log {
    const char* name;            /* the file, for messages */
    adv_log_level warning_level; /* of libtiff's warnings: WARN, or DEBUG for a probe */
    char error[320];             /* libtiff's first error since the caller reset it, or "" */
} adv__tiff_log;

/* Open options whose handlers take libtiff's messages about one file: errors kept in
 * log->error (for the one message the caller logs when the call fails) and logged at DEBUG,
 * warnings logged at log->warning_level, both as "NAME: libtiff...: module: text" without the
 * file's name repeated; libtiff's global handlers (stderr) are never reached. max_alloc: the
 * largest single allocation libtiff may make, 0 for its default. NULL when out of memory. */
TIFFOpenOptions* adv__tiff_options(adv__tiff_log* log, tmsize_t max_alloc);

/* Client procedures for a file that is not memory-mapped. */
int adv__tiff_no_map(thandle_t h, void** base, toff_t* size);
void adv__tiff_no_unmap(thandle_t h, void* base, toff_t size);

#endif
