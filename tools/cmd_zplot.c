/* advgl zplot: the course's Figures 17 and 18 (section 4.3) as one labelled PNG: window z
 * against eye z, and against the distance from the near plane, for several far / near ratios. */
#include "cli.h"

#include <advgl/depth_precision.h>
#include <advgl/plot.h>
#include <advgl/png.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

enum { SAMPLES = 1001, MAX_CURVES = 5, MIN_WIDTH = 240, MIN_HEIGHT = 90 };

static const adv_plot_color palette[MAX_CURVES] = {
    { 120, 120, 120, 255 }, { 31, 119, 180, 255 }, { 255, 127, 14, 255 },
    { 44, 160, 44, 255 },   { 214, 39, 40, 255 },
};

/* The points of one curve and its legend text. */
typedef struct curve {
    double x[SAMPLES], y[SAMPLES];
    char label[48];
} curve;

/* Figure 17: window z against eye z normalised to (d - n) / (f - n), near 1, far = ratio.
 * Ratio 1 stands for the limit far -> near, where the mapping becomes linear (as glOrtho's
 * always is). x = u^4 puts samples where the large ratios rise steeply, next to the near
 * plane. */
static void figure17_curve(curve* c, double ratio)
{
    adv_depth_desc d = { .znear = 1.0, .zfar = ratio };
    for (int i = 0; i < SAMPLES; i++) {
        double u = (double)i / (SAMPLES - 1), x = u * u * u * u;
        c->x[i] = x;
        c->y[i] = x;
        if (ratio > 1.0 && adv_depth_window_z(&c->y[i], 1.0 + x * (ratio - 1.0), &d) != ADV_OK)
            c->y[i] = NAN;
    }
    if (ratio > 1.0)
        snprintf(c->label, sizeof c->label, "%g:1", ratio);
    else
        snprintf(c->label, sizeof c->label, "1:1 (linear)");
}

/* Figure 18: window z over the first unit of distance beyond the near plane (near 1). */
static void figure18_curve(curve* c, double ratio)
{
    adv_depth_desc d = { .znear = 1.0, .zfar = ratio };
    for (int i = 0; i < SAMPLES; i++) {
        c->x[i] = (double)i / (SAMPLES - 1);
        if (adv_depth_window_z(&c->y[i], 1.0 + c->x[i], &d) != ADV_OK)
            c->y[i] = NAN;
    }
    snprintf(c->label, sizeof c->label, "%.0f:1", ratio); /* 1000000:1, as the course */
}

/* Draw one figure into area: curves for ratios[0..count), made by make. */
static adv_result draw_figure(adv_image* img, adv_plot_rect area, const char* title,
                              const char* xlabel, const double* ratios, int count,
                              void (*make)(curve*, double), int text_scale)
{
    static curve curves[MAX_CURVES];
    adv_plot_series series[MAX_CURVES];
    for (int k = 0; k < count; k++) {
        make(&curves[k], ratios[k]);
        series[k] = (adv_plot_series){ .x = curves[k].x,
                                       .y = curves[k].y,
                                       .count = SAMPLES,
                                       .color = palette[k],
                                       .width = 1.25 + 0.5 * text_scale,
                                       .label = curves[k].label };
    }
    adv_plot_desc desc = {
        .title = title,
        .x = { .min = 0, .max = 1, .tick_step = 0.1, .label = xlabel },
        .y = { .min = 0, .max = 1, .tick_step = 0.1, .label = "window z" },
        .series = series,
        .series_count = (size_t)count,
        .legend = ADV_PLOT_LEGEND_BOTTOM_RIGHT,
        .text_scale = text_scale,
    };
    return adv_plot_draw(img, area, &desc);
}

static adv_result draw_figures(adv_image* img)
{
    static const double ratios17[] = { 1, 10, 100, 1000, 10000 };
    static const double ratios18[] = { 2, 10, 100, 1e6 };
    int half = (int)img->width / 2, h = (int)img->height;
    int scale = half >= 480 && h >= 360 ? 2 : 1;
    adv_result r =
        draw_figure(img, (adv_plot_rect){ 0, 0, half, h }, "Figure 17: window z against eye z",
                    "eye z: (d - near) / (far - near)", ratios17, 5, figure17_curve, scale);
    if (r == ADV_OK)
        r = draw_figure(img, (adv_plot_rect){ half, 0, (int)img->width - half, h },
                        "Figure 18: window z near the near plane",
                        "distance from the near plane (near = 1)", ratios18, 4, figure18_curve,
                        scale);
    return r;
}

static int zplot_main(int argc, char** argv)
{
    const char* out = NULL;
    int w = 1280, h = 560;
    for (int i = 1; i < argc; i++) {
        int m;
        if ((m = cli_opt_string(&cmd_zplot, argc, argv, &i, "-o", &out)) ||
            (m = cli_opt_string(&cmd_zplot, argc, argv, &i, "--out", &out)) ||
            (m = cli_opt_size(&cmd_zplot, argc, argv, &i, "--size", &w, &h))) {
            if (m < 0)
                return EXIT_USAGE;
        } else if (argv[i][0] == '-' && argv[i][1]) {
            return cli_usage_error(&cmd_zplot, "unknown option '%s'", argv[i]);
        } else {
            return cli_usage_error(&cmd_zplot, "unexpected argument '%s'", argv[i]);
        }
    }
    if (!out)
        return cli_usage_error(&cmd_zplot, "needs -o FILE.png");
    if (w < MIN_WIDTH || h < MIN_HEIGHT)
        return cli_usage_error(&cmd_zplot,
                               "--size %dx%d: too small for two plots (at least "
                               "%dx%d)",
                               w, h, MIN_WIDTH, MIN_HEIGHT);
    adv_image img = { 0 };
    adv_result r = adv_image_init(&img, (uint32_t)w, (uint32_t)h, 3, ADV_PIXEL_U8, NULL);
    if (r == ADV_OK && (r = draw_figures(&img)) == ADV_OK)
        r = adv_png_write(out, &img, NULL);
    adv_image_deinit(&img);
    if (r != ADV_OK)
        return cli_runtime_error(&cmd_zplot,
                                 "cannot write %s: %s (see the message above); "
                                 "nothing written",
                                 out, adv_result_string(r));
    printf("wrote %s: %d x %d\n", out, w, h);
    return 0;
}

const cli_command cmd_zplot = {
    .name = "zplot",
    .summary = "the course's depth-precision Figures 17 and 18 as a PNG (course 4.3)",
    .usage = "usage: advgl zplot -o FILE.png [--size WxH]\n\n"
             "Draws two labelled plots side by side into one RGB PNG (default 1280x560, at least\n"
             "240x90), written atomically, and prints 'wrote FILE.png: W x H':\n"
             "  Figure 17: window z against eye z, the eye distance d normalised to\n"
             "    (d - near) / (far - near), for far:near = 10, 100, 1000 and 10000 (and 1:1, the\n"
             "    linear limit, which glOrtho always gives);\n"
             "  Figure 18: window z against the distance from the near plane over its first unit\n"
             "    (near = 1), for far:near = 2, 10, 100 and 10^6: however far the far plane, at\n"
             "    least half the depth range lies within one unit of the near plane.\n",
    .main = zplot_main,
};
