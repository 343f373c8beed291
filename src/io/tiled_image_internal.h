/* advgl_io: what the tiled TIFF reader (tiled_image.c) and writer (tiled_image_write.c) share
 * (not installed). */
#ifndef ADVGL_IO_TILED_IMAGE_INTERNAL_H
#define ADVGL_IO_TILED_IMAGE_INTERNAL_H

#include <advgl/tiled_image.h>

#include <stdarg.h>
#include <stddef.h>

static inline uint32_t adv__div_up(uint32_t a, uint32_t b)
{
    return a / b + (a % b != 0);
}

/* The shape checks shared by the writer's desc and the reader's directory: dimensions,
 * channels, tile size (16..4096, a multiple of 16), tile count. Logs one message naming `name`
 * and the field (TIFF's tag name) at `level`; `bad` for a value out of range, ADV_ERR_LIMIT
 * for too many tiles. */
adv_result adv__tiled_check_shape(const char* name, uint32_t width, uint32_t height,
                                  uint32_t channels, uint32_t tile, adv_result bad,
                                  adv_log_level level);

/* libtiff's message (a module and a printf format) as "module: text" in buf, without the
 * file's name (the module when libtiff uses it as one, or "NAME: " inside the text) and
 * without the trailing newline or full stop libtiff's texts sometimes carry. */
void adv__tiff_message(char* buf, size_t size, const char* name, const char* module,
                       const char* fmt, va_list ap);

#endif
