/* libFuzzer target: adv_tiled_image_open_memory on arbitrary bytes -- libtiff parsing them
 * through advgl's in-memory client procedures, advgl's checks -- then reads of the first and
 * last tiles and (for small images) of the whole image, with a small pixel limit and a 2-tile
 * cache so eviction runs too. Any result is fine; a crash, a leak, a sanitizer report, a huge
 * allocation, a hang or libtiff printing to stderr is not. Seed corpus: tests/data/tiled_image
 * (TIFF files, valid and malformed, from make_corpus.py). */
#include "fuzz_common.h"
#include <advgl/tiled_image.h>

#include <stdarg.h>
#include <tiffio.h>

/* libtiff's global handlers print to stderr; advgl's per-file handlers must take every
 * message first, so reaching one of these is a bug. */
static void global_handler(const char* module, const char* fmt, va_list ap)
{
    (void)module, (void)fmt, (void)ap;
    __builtin_trap();
}

static void read_at(adv_tiled_image* t, uint64_t x, uint64_t y, uint32_t w, uint32_t h)
{
    const adv_tiled_image_info* info = adv_tiled_image_get_info(t);
    adv_image img;
    if (adv_image_init(&img, w, h, info->channels, ADV_PIXEL_U8, NULL) != ADV_OK)
        return;
    if (adv_tiled_image_read_rect(t, &img, x, y) == ADV_OK) {
        volatile uint32_t sum = 0; /* touch every texel: a short copy shows up under ASan */
        for (uint32_t j = 0; j < h; j++)
            for (size_t i = 0; i < (size_t)w * info->channels; i++)
                sum += adv_image_row_u8(&img, j)[i];
        (void)sum;
    }
    adv_image_deinit(&img);
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    static bool once;
    if (!once) {
        TIFFSetErrorHandler(global_handler);
        TIFFSetWarningHandler(global_handler);
        once = true;
    }
    adv_tiled_image* t = NULL;
    const adv_tiled_image_read_desc desc = { .cache_tiles = 2, .max_pixels = 1u << 22 };
    if (adv_tiled_image_open_memory(&t, data, size, "fuzz.tif", &desc) != ADV_OK) {
        if (t)
            __builtin_trap(); /* a failed open must leave no reader */
        return 0;
    }
    const adv_tiled_image_info* info = adv_tiled_image_get_info(t);
    uint32_t tw = info->width < info->tile_size ? info->width : info->tile_size;
    uint32_t th = info->height < info->tile_size ? info->height : info->tile_size;
    read_at(t, 0, 0, tw, th);
    read_at(t, info->width - 1, info->height - 1, 1, 1);
    if ((uint64_t)info->width * info->height <= (1u << 16))
        read_at(t, 0, 0, info->width, info->height);
    adv_tiled_image_close(t);
    return 0;
}
