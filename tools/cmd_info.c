/* advgl info: the context advgl gets here and the limits the techniques depend on. */
#include "cli.h"

#include <advgl/context.h>
#include <advgl/gl.h>
#include <advgl/texture_limits.h>

#include <stdio.h>
#include <string.h>

/* One line per common format: the largest square 2D, cubic 3D and cube-map edge that the
 * driver's proxy textures accept, with and without a full mipmap set (0: none, as for 3D depth
 * textures, which GL does not have). Appended after the limits; the format is stable. */
static void print_texture_limits(void)
{
    size_t n = 0;
    const adv_tex_format* f = adv_tex_common_formats(&n);
    for (size_t i = 0; i < n; i++) {
        adv_tex_format_limits l;
        adv_tex_format_limits_query(&l, &f[i]);
        printf("texture %s: 2d=%d 2d_mipmapped=%d 3d=%d 3d_mipmapped=%d cube=%d "
               "cube_mipmapped=%d\n",
               f[i].name, l.size_2d, l.size_2d_mipmapped, l.size_3d, l.size_3d_mipmapped,
               l.size_cube, l.size_cube_mipmapped);
    }
}

static int info_main(int argc, char** argv)
{
    const char* platform_name = NULL;
    bool window = false;
    for (int i = 1; i < argc; i++) {
        int m = cli_opt_string(&cmd_info, argc, argv, &i, "--platform", &platform_name);
        if (m < 0)
            return EXIT_USAGE;
        if (m == 0 && strcmp(argv[i], "--window") == 0)
            window = true;
        else if (m == 0)
            return cli_usage_error(&cmd_info, "unknown argument '%s'", argv[i]);
    }
    adv_platform platform = ADV_PLATFORM_AUTO;
    if (platform_name && !adv_platform_parse(&platform, platform_name))
        return cli_usage_error(&cmd_info, "unknown platform '%s'", platform_name);

    adv_context* ctx = NULL;
    adv_result r = adv_context_create(
        &ctx,
        &(adv_context_desc){ .platform = platform, .window = window, .width = 64, .height = 64 });
    if (r != ADV_OK)
        return cli_runtime_error(&cmd_info,
                                 "no OpenGL 3.3 core context: %s (the messages above "
                                 "say what each platform answered)",
                                 adv_result_string(r));
    adv_gl_limits l;
    adv_gl_limits_query(&l);
    printf("advgl %s\n", ADVGL_VERSION_STRING);
    printf("%-24s %s\n", "platform:", adv_platform_name(adv_context_platform(ctx)));
    printf("%-24s %s\n", "vendor:", adv_context_gl_string(ctx, 0));
    printf("%-24s %s\n", "renderer:", adv_context_gl_string(ctx, 1));
    printf("%-24s %s\n", "version:", adv_context_gl_string(ctx, 2));
    printf("%-24s %s\n", "glsl:", adv_context_gl_string(ctx, 3));
    printf("%-24s %d\n", "max texture size:", l.max_texture_size);
    printf("%-24s %d\n", "max 3d texture size:", l.max_3d_texture_size);
    printf("%-24s %d\n", "max cube map size:", l.max_cube_map_size);
    printf("%-24s %d\n", "max renderbuffer size:", l.max_renderbuffer_size);
    printf("%-24s %d\n", "max samples:", l.max_samples);
    printf("%-24s %d\n", "stencil bits:", l.stencil_bits);
    printf("%-24s %d\n", "depth bits:", l.depth_bits);
    printf("%-24s %d\n", "max clip distances:", l.max_clip_distances);
    printf("%-24s %g\n", "max anisotropy:", (double)l.max_anisotropy);
    printf("%-24s %d\n", "max color attachments:", l.max_color_attachments);
    printf("%-24s %d\n", "max texture units:", l.max_texture_units);
    printf("%-24s %dx%d\n", "max viewport:", l.max_viewport[0], l.max_viewport[1]);
    printf("%-24s %g to %g\n", "line width range:", (double)l.line_width[0],
           (double)l.line_width[1]);
    printf("%-24s %g to %g\n", "point size range:", (double)l.point_size[0],
           (double)l.point_size[1]);
    print_texture_limits();
    adv_result e = adv_context_check_errors(ctx, "advgl info");
    adv_context_destroy(ctx);
    return e == ADV_OK ? 0 : EXIT_RUNTIME;
}

const cli_command cmd_info = {
    .name = "info",
    .summary = "print the OpenGL context and the limits the techniques depend on",
    .usage = "usage: advgl info [--platform P] [--window]\n\n"
             "Creates a context the way the demos do (headless unless --window) and prints the\n"
             "platform taken, GL vendor, renderer, version, and the limits: texture, 3D texture,\n"
             "cube map and renderbuffer sizes, samples, stencil and depth bits, clip distances,\n"
             "anisotropy, colour attachments, texture units, viewport, line and point sizes.\n"
             "Then one line per common format with the largest square texture the driver's\n"
             "proxy textures accept (0: none), with and without mipmaps:\n"
             "  texture RGBA8: 2d=N 2d_mipmapped=N 3d=N 3d_mipmapped=N cube=N cube_mipmapped=N\n"
             "  --platform P   auto, glfw, egl-surfaceless, egl-device or egl-default\n",
    .main = info_main,
};
