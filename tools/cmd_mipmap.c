/* advgl mipmap: a PNG's mipmap chain (course 5.2) with the box, linear or cubic filter,
 * written as PREFIX-0.png (a copy of the input), PREFIX-1.png, ... down to 1x1. */
#include "cli.h"

#include <advgl/mipmap.h>
#include <advgl/png.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The largest input: 2^26 pixels (8192 x 8192). Its chain as RGBA F32 (a 16-bit file) holds
 * about 1.4 GiB, and an sRGB run decodes level 0 into another 1 GiB. */
#define MAX_PIXELS ((uint64_t)1 << 26)

typedef struct mipmap_options {
    const char* input;
    const char* prefix;
    const char* filter;
    const char* wrap;
    double cubic_b, cubic_c;
    bool has_b, has_c, srgb;
} mipmap_options;

/* Parse argv[1..] into o; returns 0 or EXIT_USAGE. */
static int parse(int argc, char** argv, mipmap_options* o)
{
    for (int i = 1; i < argc; i++) {
        int m, b = 0, c = 0;
        if ((m = cli_opt_string(&cmd_mipmap, argc, argv, &i, "-o", &o->prefix)) ||
            (m = cli_opt_string(&cmd_mipmap, argc, argv, &i, "--out", &o->prefix)) ||
            (m = cli_opt_string(&cmd_mipmap, argc, argv, &i, "--filter", &o->filter)) ||
            (m = cli_opt_string(&cmd_mipmap, argc, argv, &i, "--wrap", &o->wrap)) ||
            (m = b = cli_opt_double(&cmd_mipmap, argc, argv, &i, "--cubic-b", 0, 1, &o->cubic_b)) ||
            (m = c = cli_opt_double(&cmd_mipmap, argc, argv, &i, "--cubic-c", 0, 1, &o->cubic_c))) {
            if (m < 0)
                return EXIT_USAGE;
            o->has_b |= b == 1;
            o->has_c |= c == 1;
        } else if (strcmp(argv[i], "--srgb") == 0) {
            o->srgb = true;
        } else if (argv[i][0] == '-' && argv[i][1]) {
            return cli_usage_error(&cmd_mipmap, "unknown option '%s'", argv[i]);
        } else if (!o->input) {
            o->input = argv[i];
        } else {
            return cli_usage_error(&cmd_mipmap, "unexpected argument '%s'", argv[i]);
        }
    }
    if (!o->input)
        return cli_usage_error(&cmd_mipmap, "needs an input PNG");
    if (!o->prefix)
        return cli_usage_error(&cmd_mipmap, "needs -o PREFIX");
    return 0;
}

/* The library's desc from the options; returns 0 or EXIT_USAGE. */
static int make_desc(const mipmap_options* o, adv_mip_desc* d)
{
    *d = (adv_mip_desc){ .srgb = o->srgb };
    if (!o->filter || strcmp(o->filter, "box") == 0)
        d->filter = ADV_MIP_FILTER_BOX;
    else if (strcmp(o->filter, "linear") == 0)
        d->filter = ADV_MIP_FILTER_LINEAR;
    else if (strcmp(o->filter, "cubic") == 0)
        d->filter = ADV_MIP_FILTER_CUBIC;
    else
        return cli_usage_error(&cmd_mipmap, "--filter '%s': expected box, linear or cubic",
                               o->filter);
    if (!o->wrap || strcmp(o->wrap, "repeat") == 0)
        d->wrap = ADV_MIP_WRAP_REPEAT;
    else if (strcmp(o->wrap, "clamp") == 0)
        d->wrap = ADV_MIP_WRAP_CLAMP;
    else
        return cli_usage_error(&cmd_mipmap, "--wrap '%s': expected repeat or clamp", o->wrap);
    if ((o->has_b || o->has_c) && d->filter != ADV_MIP_FILTER_CUBIC)
        return cli_usage_error(&cmd_mipmap, "--cubic-b and --cubic-c need --filter cubic");
    /* One given alone keeps the other at its default 1/3. */
    d->cubic_b = (float)(o->has_b ? o->cubic_b : 1.0 / 3.0);
    d->cubic_c = (float)(o->has_c ? o->cubic_c : 1.0 / 3.0);
    if (d->filter == ADV_MIP_FILTER_CUBIC && d->cubic_b == 0 && d->cubic_c == 0)
        return cli_usage_error(&cmd_mipmap, "B = C = 0 is not available (the library reads "
                                            "it as the default 1/3, 1/3)");
    return 0;
}

static char* level_path(const char* prefix, uint32_t level)
{
    size_t n = strlen(prefix) + 16;
    char* p = malloc(n);
    if (p)
        snprintf(p, n, "%s-%u.png", prefix, level);
    return p;
}

/* Remove levels [0, count) written by this run. */
static void remove_levels(const char* prefix, uint32_t count)
{
    for (uint32_t k = 0; k < count; k++) {
        char* p = level_path(prefix, k);
        if (p)
            remove(p);
        free(p);
    }
}

/* Write every level (16-bit files for F32 levels, which come from 16-bit inputs), each
 * atomically; on a failure remove the ones already written, so the set is whole or absent. */
static int write_levels(const mipmap_options* o, const adv_mip_chain* chain)
{
    for (uint32_t k = 0; k < chain->level_count; k++) {
        const adv_image* l = &chain->levels[k];
        char* path = level_path(o->prefix, k);
        adv_result r = path ? adv_png_write(path, l,
                                            &(adv_png_write_desc){
                                                .bit_depth = l->type == ADV_PIXEL_F32 ? 16 : 8 })
                            : ADV_ERR_OUT_OF_MEMORY;
        if (r != ADV_OK) {
            remove_levels(o->prefix, k);
            int code = cli_runtime_error(&cmd_mipmap,
                                         "cannot write %s-%u.png: %s; nothing "
                                         "written",
                                         o->prefix, k, adv_result_string(r));
            free(path);
            return code;
        }
        free(path);
    }
    for (uint32_t k = 0; k < chain->level_count; k++)
        printf("wrote %s-%u.png: %u x %u\n", o->prefix, k, chain->levels[k].width,
               chain->levels[k].height);
    return 0;
}

static int mipmap_main(int argc, char** argv)
{
    mipmap_options o = { 0 };
    adv_mip_desc d;
    int code = parse(argc, argv, &o);
    if (code || (code = make_desc(&o, &d)))
        return code;
    adv_image img = { 0 };
    adv_result r = adv_png_read(&img, o.input, &(adv_png_read_desc){ .max_pixels = MAX_PIXELS });
    if (r != ADV_OK)
        return cli_runtime_error(&cmd_mipmap, "cannot read %s: %s (see the message above)", o.input,
                                 adv_result_string(r));
    adv_mip_chain chain;
    r = adv_mip_generate(&chain, &img, &d);
    adv_image_deinit(&img);
    if (r != ADV_OK)
        return cli_runtime_error(&cmd_mipmap, "cannot make the mipmaps of %s: %s", o.input,
                                 adv_result_string(r));
    code = write_levels(&o, &chain);
    adv_mip_chain_deinit(&chain);
    return code;
}

const cli_command cmd_mipmap = {
    .name = "mipmap",
    .summary = "a PNG's mipmap levels with a box, linear or cubic filter (course 5.2)",
    .usage = "usage: advgl mipmap IN.png -o PREFIX [--filter box|linear|cubic]\n"
             "                    [--wrap repeat|clamp] [--srgb] [--cubic-b B] [--cubic-c C]\n\n"
             "Writes PREFIX-0.png (the input's pixels), PREFIX-1.png, ... down to 1x1, level k\n"
             "being max(1, W/2^k) x max(1, H/2^k), and prints 'wrote PREFIX-K.png: W x H' for\n"
             "each. Any size, grey, grey+alpha, RGB or RGBA; 16-bit files give 16-bit levels.\n"
             "  --filter  box (default): the 2x2 average, level after level (3 taps across odd\n"
             "            sizes); linear: weights 1/8 3/8 3/8 1/8; cubic: Mitchell-Netravali,\n"
             "            eight weights -- both from level 0, widened two-fold per level\n"
             "  --wrap    what the filter finds past an edge: repeat (default) the other edge,\n"
             "            clamp the edge texel; use the wrap mode the texture will be drawn with\n"
             "  --srgb    the colour channels are sRGB: filter in linear light (alpha as is)\n"
             "  --cubic-b, --cubic-c  the cubic's B and C in [0, 1] (default 1/3 each)\n"
             "Inputs over 2^26 pixels (8192 x 8192) are refused. The levels are written whole\n"
             "or not at all: if one cannot be written, those before it are removed.\n",
    .main = mipmap_main,
};
