/* advgl run NAME: run one demo in a window, or headless into a PNG. */
#include "cli.h"

#include <advgl/context.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct run_options {
    const char* name;
    const char* out;
    const char* platform;
    int width, height, frames;
    double time;
    bool window, headless, stats;
    const char* params[ADV_MAX_PARAMS * 2];
    int param_count;
} run_options;

/* Parse argv into o; returns 0 or an exit code. */
static int parse(int argc, char** argv, run_options* o)
{
    for (int i = 1; i < argc; i++) {
        const char* v = NULL;
        int m;
        if ((m = cli_opt_string(&cmd_run, argc, argv, &i, "--out", &o->out)) ||
            (m = cli_opt_string(&cmd_run, argc, argv, &i, "-o", &o->out)) ||
            (m = cli_opt_size(&cmd_run, argc, argv, &i, "--size", &o->width, &o->height)) ||
            (m = cli_opt_int(&cmd_run, argc, argv, &i, "--frames", 1, 100000, &o->frames)) ||
            (m = cli_opt_double(&cmd_run, argc, argv, &i, "--time", -1e6, 1e6, &o->time)) ||
            (m = cli_opt_string(&cmd_run, argc, argv, &i, "--platform", &o->platform))) {
            if (m < 0)
                return EXIT_USAGE;
        } else if ((m = cli_opt_string(&cmd_run, argc, argv, &i, "--param", &v))) {
            if (m < 0)
                return EXIT_USAGE;
            if (o->param_count == (int)(sizeof o->params / sizeof o->params[0]))
                return cli_usage_error(&cmd_run, "too many --param options");
            o->params[o->param_count++] = v;
        } else if (strcmp(argv[i], "--window") == 0) {
            o->window = true;
        } else if (strcmp(argv[i], "--headless") == 0) {
            o->headless = true;
        } else if (strcmp(argv[i], "--stats") == 0) {
            o->stats = true;
        } else if (argv[i][0] == '-') {
            return cli_usage_error(&cmd_run, "unknown option '%s'", argv[i]);
        } else if (!o->name) {
            o->name = argv[i];
        } else {
            return cli_usage_error(&cmd_run, "unexpected argument '%s'", argv[i]);
        }
    }
    if (!o->name)
        return cli_usage_error(&cmd_run, "which demo? (advgl list shows them)");
    if (o->window && o->headless)
        return cli_usage_error(&cmd_run, "--window and --headless exclude each other");
    return 0;
}

static bool have_display(void)
{
    const char* x = getenv("DISPLAY");
    const char* wl = getenv("WAYLAND_DISPLAY");
    return (x && *x) || (wl && *wl);
}

static int run_main(int argc, char** argv)
{
    run_options o = { 0 };
    int code = parse(argc, argv, &o);
    if (code)
        return code;
    const adv_demo* demo = adv_demo_find(o.name);
    if (!demo)
        return cli_usage_error(&cmd_run, "no demo named '%s' (advgl list shows them)", o.name);
    float values[ADV_MAX_PARAMS];
    adv_demo_params_default(demo, values);
    for (int i = 0; i < o.param_count; i++)
        if (adv_demo_params_set(demo, values, o.params[i]) != ADV_OK)
            return cli_usage_error(&cmd_run, "bad --param '%s'", o.params[i]);
    adv_platform platform = ADV_PLATFORM_AUTO;
    if (o.platform && !adv_platform_parse(&platform, o.platform))
        return cli_usage_error(&cmd_run,
                               "unknown platform '%s' (auto, glfw, egl-surfaceless, "
                               "egl-device, egl-default)",
                               o.platform);

    /* A window when asked, or by default when there is a display and no --out. */
    bool window = o.window || (!o.headless && !o.out && have_display());
    if (window && !have_display())
        return cli_runtime_error(&cmd_run, "--window needs a display (DISPLAY is unset); use "
                                           "--out FILE.png to render headless");
    char default_out[256];
    if (!window && !o.out) {
        snprintf(default_out, sizeof default_out, "%s.png", demo->name);
        o.out = default_out;
    }
    adv_run_stats stats = { 0 };
    adv_result r = adv_demo_run(&(adv_run_desc){ .demo = demo,
                                                 .window = window,
                                                 .width = o.width,
                                                 .height = o.height,
                                                 .frames = o.frames,
                                                 .time = o.time,
                                                 .params = values,
                                                 .platform = platform,
                                                 .out_path = o.out,
                                                 .stats = &stats });
    if (r != ADV_OK)
        return cli_runtime_error(&cmd_run, "%s failed: %s%s%s", demo->name, adv_result_string(r),
                                 o.out ? "; nothing written to " : "", o.out ? o.out : "");
    if (o.stats)
        printf("frame_ms=%.3f frames=%u gl_errors=%u platform=%s\n", stats.frame_ms_median,
               (unsigned)stats.frames, (unsigned)stats.gl_errors,
               adv_platform_name(stats.platform));
    if (o.out)
        fprintf(stderr, "advgl run: wrote %s\n", o.out);
    if (stats.gl_errors)
        return cli_runtime_error(&cmd_run, "%s: %u OpenGL error(s) (see the messages above)",
                                 demo->name, (unsigned)stats.gl_errors);
    return 0;
}

const cli_command cmd_run = {
    .name = "run",
    .summary = "run a demo in a window, or headless into a PNG",
    .usage =
        "usage: advgl run NAME [--window | --headless] [-o|--out FILE.png] [--size WxH]\n"
        "                      [--frames N] [--time T] [--param KEY=VALUE]... [--platform P]\n"
        "                      [--stats]\n\n"
        "Runs demo NAME (see advgl list). With a display and no --out it opens a window:\n"
        "left drag orbits, right drag or wheel zooms, Tab selects a parameter, Up/Down change\n"
        "it, 1-9 pick one, Space pauses, R resets, F12 saves a screenshot, Esc quits.\n"
        "Otherwise it renders headless and writes a PNG (default NAME.png).\n\n"
        "  --window          open a window (needs a display)\n"
        "  --headless        render offscreen even when a display exists\n"
        "  -o, --out FILE    write the last frame here as PNG (written whole or not at all)\n"
        "  --size WxH        output size in pixels, default 512x512 (1 to 16384 each)\n"
        "  --frames N        frames to draw, default 1; in a window: close after N frames\n"
        "  --time T          headless: time of the first frame in seconds, default 0;\n"
        "                    frame k is drawn at T + k/60\n"
        "  --param KEY=VALUE set a demo parameter (repeatable); bad keys or values list the\n"
        "                    valid ones\n"
        "  --platform P      auto, glfw, egl-surfaceless, egl-device or egl-default\n"
        "  --stats           print 'frame_ms=M frames=N gl_errors=E platform=P' on stdout\n\n"
        "Exit status: 0 ok, 1 runtime failure (context, demo, output file), 2 usage error.\n",
    .main = run_main,
};
