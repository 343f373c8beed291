/* advgl zprec: window z and depth-buffer resolution at chosen eye distances (course 4.3). */
#include "cli.h"

#include <advgl/depth_precision.h>

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

enum { MAX_DISTANCES = 256, DEFAULT_DISTANCES = 8 };

typedef struct zprec_options {
    double znear, zfar;
    int bits;
    bool has_near, has_far, ortho;
    double at[MAX_DISTANCES];
    int at_count;
} zprec_options;

/* One "--at D"; returns 1 matched, 0 not --at, -1 bad (message printed). */
static int parse_at(int argc, char** argv, int* i, zprec_options* o)
{
    double d;
    int m = cli_opt_double(&cmd_zprec, argc, argv, i, "--at", 0, DBL_MAX, &d);
    if (m != 1)
        return m;
    if (o->at_count == MAX_DISTANCES) {
        cli_usage_error(&cmd_zprec, "--at: at most %d distances", MAX_DISTANCES);
        return -1;
    }
    o->at[o->at_count++] = d;
    return 1;
}

static int parse(int argc, char** argv, zprec_options* o)
{
    for (int i = 1; i < argc; i++) {
        int m, n = 0, f = 0;
        if ((m = n = cli_opt_double(&cmd_zprec, argc, argv, &i, "--near", 0, DBL_MAX, &o->znear)) ||
            (m = f = cli_opt_double(&cmd_zprec, argc, argv, &i, "--far", 0, DBL_MAX, &o->zfar)) ||
            (m = cli_opt_int(&cmd_zprec, argc, argv, &i, "--bits", 1, 32, &o->bits)) ||
            (m = parse_at(argc, argv, &i, o))) {
            if (m < 0)
                return EXIT_USAGE;
            o->has_near |= n == 1;
            o->has_far |= f == 1;
        } else if (strcmp(argv[i], "--ortho") == 0) {
            o->ortho = true;
        } else if (argv[i][0] == '-' && argv[i][1]) {
            return cli_usage_error(&cmd_zprec, "unknown option '%s'", argv[i]);
        } else {
            return cli_usage_error(&cmd_zprec, "unexpected argument '%s'", argv[i]);
        }
    }
    if (!o->has_near || !o->has_far)
        return cli_usage_error(&cmd_zprec, "needs --near N and --far F");
    if (o->znear <= 0)
        return cli_usage_error(&cmd_zprec, "--near %g: must be > 0", o->znear);
    if (o->zfar <= o->znear)
        return cli_usage_error(&cmd_zprec, "--far %g: must be greater than --near %g", o->zfar,
                               o->znear);
    for (int k = 0; k < o->at_count; k++)
        if (o->at[k] < o->znear || o->at[k] > o->zfar)
            return cli_usage_error(&cmd_zprec, "--at %g: must lie from --near %g to --far %g",
                                   o->at[k], o->znear, o->zfar);
    return 0;
}

/* Without --at: near, far and six distances between them in geometric progression. */
static void default_distances(zprec_options* o)
{
    double ratio = o->zfar / o->znear;
    for (int k = 0; k < DEFAULT_DISTANCES - 1; k++)
        o->at[k] = o->znear * pow(ratio, k / (DEFAULT_DISTANCES - 1.0));
    o->at[DEFAULT_DISTANCES - 1] = o->zfar; /* exactly, not through pow */
    o->at_count = DEFAULT_DISTANCES;
}

static int zprec_main(int argc, char** argv)
{
    zprec_options o = { .bits = 24 };
    int code = parse(argc, argv, &o);
    if (code)
        return code;
    if (o.at_count == 0)
        default_distances(&o);
    adv_depth_desc d = { .projection = o.ortho ? ADV_DEPTH_ORTHOGRAPHIC : ADV_DEPTH_PERSPECTIVE,
                         .znear = o.znear,
                         .zfar = o.zfar,
                         .bits = (uint32_t)o.bits };
    for (int k = 0; k < o.at_count; k++) {
        double z, r;
        adv_result res = adv_depth_window_z(&z, o.at[k], &d);
        if (res == ADV_OK)
            res = adv_depth_resolution(&d, o.at[k], &r);
        if (res != ADV_OK) /* parse() checked the inputs; this is a bug if it happens */
            return cli_runtime_error(&cmd_zprec, "distance %g: %s", o.at[k],
                                     adv_result_string(res));
        printf("distance=%.9g window_z=%.9g resolution=%.9g\n", o.at[k], z, r);
    }
    return 0;
}

const cli_command cmd_zprec = {
    .name = "zprec",
    .summary = "window z and depth-buffer resolution at eye distances (course 4.3)",
    .usage =
        "usage: advgl zprec --near N --far F [--bits B] [--at D ...] [--ortho]\n\n"
        "For each eye distance D prints one line\n"
        "  distance=D window_z=Z resolution=R\n"
        "(each number with %.9g: up to nine significant digits). Z is the window z of D for\n"
        "glFrustum / gluPerspective with these near and far planes and glDepthRange(0, 1):\n"
        "Z = F / (F - N) * (1 - N / D). R is the eye-space length of the depth-buffer step\n"
        "that holds D in a B-bit buffer storing round(Z * (2^B - 1)): surfaces farther apart\n"
        "than R always get different depth values. About D^2 (F - N) / (F N (2^B - 1)); the\n"
        "first and last steps (at N and F) are half steps.\n"
        "  --near N, --far F  the clip plane distances, 0 < N < F (required)\n"
        "  --bits B           depth buffer bits, 1 to 32 (default 24)\n"
        "  --at D             a distance from N to F; repeat for several (at most 256).\n"
        "                     Default: 8 distances from N to F in geometric progression\n"
        "  --ortho            glOrtho instead: Z = (D - N) / (F - N), R = (F - N) / (2^B - 1)\n",
    .main = zprec_main,
};
