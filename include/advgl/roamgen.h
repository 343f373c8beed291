/*
 * advgl/roamgen.h -- the procedural map that texture roaming (course 5.5) roams over: an
 * image far larger than any texture, generated tile by tile (on all cores) into a tiled TIFF
 * file (advgl/tiled_image.h), so it is never in memory whole.
 *
 * Layer: advgl_io (the picture itself is computed per texel; the writer and the cache are io).
 *
 * The picture (RGB): land and sea in flat colour bands from a smooth value-noise height field
 * (flat regions keep the 32768^2 default small on disk), a thin grid line every 256 texels,
 * a black one every 1024 with the texel coordinates "x,y" printed at each crossing, and a
 * sector name ("C7": column letter, row number) in large type in the middle of every 4096^2
 * sector, so where one is on the map is always readable. Texel (x, y) depends only on x, y
 * and the image size: any tile size gives the same image.
 */
#ifndef ADVGL_ROAMGEN_H
#define ADVGL_ROAMGEN_H

#include <advgl/core.h>
#include <advgl/image.h>

#ifdef __cplusplus
extern "C" {
#endif

/* 65536: 2^32 texels, the most adv_tiled_image_open reads with its default max_pixels. */
#define ADV_ROAMGEN_MAX_SIZE 65536u

typedef struct adv_roamgen_desc {
    uint32_t size;      /* the image is size x size; default 32768; 256..ADV_ROAMGEN_MAX_SIZE */
    uint32_t tile_size; /* tiles of the file; default 256; 16..4096, a multiple of 16 */
    uint32_t threads;   /* threads making and deflating tiles; default (0): one per CPU */
    void (*progress)(void* user, uint64_t done, uint64_t count); /* optional, adv_roamgen_write:
                            after each tile written (calling thread), tiles done of count */
    void* progress_user;
} adv_roamgen_desc;

/* Fill img (an RGB U8 image of any size) with the picture's texels whose top-left is (x, y).
 * Texels beyond the image's size are filled as if it went on. */
void adv_roamgen_fill(adv_image* img, uint32_t x, uint32_t y, const adv_roamgen_desc* desc);

/* Write the whole picture to path as a tiled TIFF (deflate level 1: the flat colours need no
 * more), tile by tile, atomically. Errors of the writer (logged). */
adv_result adv_roamgen_write(const char* path, const adv_roamgen_desc* desc);

/* The picture for desc in the cache directory: $ADVGL_CACHE, else $XDG_CACHE_HOME/advgl, else
 * $HOME/.cache/advgl (created when missing), as roam-v1-SIZE-TILE.tif. An existing file whose
 * header, directory, tile offsets and last tile check out is used as it is; a missing or bad
 * one is (re)generated atomically, so processes racing for it each see a whole file. The path is written to path[0..capacity);
 * *generated (may be NULL) tells whether this call made it. ADV_ERR_IO (logged) when no cache
 * directory can be made, and the writer's errors. */
adv_result adv_roamgen_cached(char* path, size_t capacity, const adv_roamgen_desc* desc,
                              bool* generated);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_ROAMGEN_H */
