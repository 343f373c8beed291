/* libFuzzer target: adv_png_read_memory on arbitrary bytes, with small limits so that a
 * header claiming a huge image is refused rather than allocated. Any result is fine; a
 * crash, a leak, a sanitizer report or a hang is not. Seed corpus: tests/data/png. */
#include "fuzz_common.h"
#include <advgl/png.h>

#include <stddef.h>
#include <stdint.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const adv_png_read_desc desc = { .max_pixels = 1u << 18, .max_dimension = 4096 };
    adv_image img;
    adv_result r = adv_png_read_memory(&img, data, size, "fuzz.png", &desc);
    if (r == ADV_OK) {
        /* Read every sample, so a wrong size or layout shows up under ASan. */
        volatile float sum = 0.0f;
        for (uint32_t y = 0; y < img.height; y++)
            for (uint32_t x = 0; x < img.width; x++)
                for (uint32_t c = 0; c < img.channels; c++)
                    sum += adv_image_get(&img, x, y, c);
        (void)sum;
    } else if (img.pixels) {
        __builtin_trap(); /* a failed read must leave the image empty */
    }
    adv_image_deinit(&img);
    return 0;
}
