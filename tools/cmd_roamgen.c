/* advgl roamgen: write the procedural map that texture roaming (course 5.5) roams over, as a
 * tiled TIFF generated tile by tile on all cores (advgl/roamgen.h, advgl/tiled_image.h). */
#include "cli.h"

#include <advgl/roamgen.h>

#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

static void progress(void* user, uint64_t done, uint64_t count)
{
    (void)count;
    cli_progress_set(user, done);
}

static int roamgen_main(int argc, char** argv)
{
    const char* out = NULL;
    int size = 32768, tile = 256;
    for (int i = 1; i < argc; i++) {
        int m;
        if ((m = cli_opt_string(&cmd_roamgen, argc, argv, &i, "-o", &out)) ||
            (m = cli_opt_string(&cmd_roamgen, argc, argv, &i, "--out", &out)) ||
            (m = cli_opt_int(&cmd_roamgen, argc, argv, &i, "--size", 256, (int)ADV_ROAMGEN_MAX_SIZE,
                             &size)) ||
            (m = cli_opt_int(&cmd_roamgen, argc, argv, &i, "--tile", 16, 4096, &tile))) {
            if (m < 0)
                return EXIT_USAGE;
        } else if (argv[i][0] == '-' && argv[i][1]) {
            return cli_usage_error(&cmd_roamgen, "unknown option '%s'", argv[i]);
        } else {
            return cli_usage_error(&cmd_roamgen, "unexpected argument '%s'", argv[i]);
        }
    }
    if (!out)
        return cli_usage_error(&cmd_roamgen, "needs -o FILE");
    if (tile % 16)
        return cli_usage_error(&cmd_roamgen, "--tile %d: TIFF tiles are a multiple of 16", tile);
    double t0 = adv_time_seconds();
    uint64_t per_side = ((uint64_t)size + (uint64_t)tile - 1) / (uint64_t)tile;
    cli_progress bar;
    cli_progress_begin(&bar, "roamgen", "tiles", per_side * per_side);
    adv_result r = adv_roamgen_write(out, &(adv_roamgen_desc){ .size = (uint32_t)size,
                                                               .tile_size = (uint32_t)tile,
                                                               .progress = progress,
                                                               .progress_user = &bar });
    cli_progress_end(&bar);
    if (r != ADV_OK)
        return cli_runtime_error(&cmd_roamgen, "cannot write %s: %s (see the message above)", out,
                                 adv_result_string(r));
    struct stat st;
    long long bytes = stat(out, &st) == 0 ? (long long)st.st_size : -1;
    printf("wrote %s: %d x %d texels, RGB, tiles of %d, %lld bytes, %.1f s (tiled TIFF)\n", out,
           size, size, tile, bytes, adv_time_seconds() - t0);
    return 0;
}

const cli_command cmd_roamgen = {
    .name = "roamgen",
    .summary = "write the huge map that texture roaming reads in tiles (course 5.5)",
    .usage =
        "usage: advgl roamgen -o FILE [--size N] [--tile T]\n\n"
        "Writes an N x N RGB map (default 32768) as a tiled TIFF of T x T tiles (default 256,\n"
        "deflate; BigTIFF past 4 GiB), the tiles made and compressed on all cores, a few at a\n"
        "time, so it never is in memory whole; GDAL, libvips and image viewers open it. Prints\n"
        "progress on stderr (a bar on a terminal, else a line at the start and one at the end)\n"
        "and 'wrote FILE: N x N texels, ...' on stdout. The map: land and sea in flat colours,\n"
        "a grid line every 256 texels, a black one every 1024 labelled with its coordinates,\n"
        "and a sector name every 4096. The file is written whole or not at all. The\n"
        "texture_roam demo makes its own copy in the cache.\n"
        "  --size  N from 256 to 65536 (2^32 texels: what a reader opens by default)\n"
        "  --tile  T from 16 to 4096, a multiple of 16 (TIFF's rule)\n",
    .main = roamgen_main,
};
