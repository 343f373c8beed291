/* Image tiling (course 4.4): a scene file's CSG picture rendered at N x N for N = 5000, 10000
 * and 20000 (--sizes) by adv_tile_render in the default tiles, streamed into a PNG
 * (adv_png_writer, zlib level 6) in a temporary directory, then deleted.
 *
 * Per size, one line: the tile grid; wall time of the whole tiled render with the PNG
 * stream, of the same tiled render with the bands thrown away (render + readback only), and
 * of the same pixels as plain frames: as many frames of the tile size as there are tiles,
 * each the whole view at the tile's size (the scene's own projection, no tile restriction),
 * drawn with adv_csg_draw and read back (adv_gl_read_pixels); overhead = tiled (no PNG) /
 * plain frames; the time per megapixel; and the peak resident memory so far (getrusage
 * ru_maxrss; sizes run in increasing order, so the last line's peak is the largest size's).
 * Not a test: nothing is asserted. Exit 1 when the scene cannot be loaded or a render fails.
 *
 * Usage: bench_tile [--sizes N,N,...] [--tile WxH] [SCENE.json]   (default scenes/csg_logo.json,
 * relative to the current directory: run it from the source tree). LP_NUM_THREADS is left as
 * the caller set it. */
#include <advgl/context.h>
#include <advgl/csg_gl.h>
#include <advgl/png.h>
#include <advgl/scene.h>
#include <advgl/scene_csg.h>
#include <advgl/tiling_gl.h>

#include <malloc.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

typedef struct bench {
    adv_scene scene;
    adv_scene_csg prepared;
    adv_csg_renderer* renderer;
    float view[16], proj[16];
    adv_png_writer* png;
} bench;

static adv_result draw_tile(void* user, const adv_tile_view* v)
{
    bench* b = user;
    adv_csg_view cv = { .width = v->viewport[2], .height = v->viewport[3] };
    memcpy(cv.view, b->view, sizeof cv.view);
    memcpy(cv.proj, v->proj, sizeof cv.proj);
    memcpy(cv.light, b->scene.light, sizeof cv.light);
    return adv_csg_draw(b->renderer, &b->prepared.partials, &cv, NULL);
}

static adv_result to_png(void* user, const adv_image* band)
{
    return adv_png_writer_write_rows(((bench*)user)->png, band);
}

static adv_result discard(void* user, const adv_image* band)
{
    (void)user, (void)band;
    return ADV_OK;
}

static double peak_rss_mb(void)
{
    struct rusage u;
    getrusage(RUSAGE_SELF, &u);
    return (double)u.ru_maxrss / 1024.0; /* kilobytes on Linux */
}

/* The tiled render of n x n; with png, streamed into path. Seconds, or -1 on failure. */
static double tiled(bench* b, uint32_t n, uint32_t tw, uint32_t th, const char* path)
{
    adv_scene_camera_matrices(&b->scene.camera, 1.0f, b->view, b->proj);
    adv_tile_render_desc d = { .width = n,
                               .height = n,
                               .tile_width = tw,
                               .tile_height = th,
                               .projection = b->proj,
                               .draw = draw_tile,
                               .draw_user = b,
                               .band = path ? to_png : discard,
                               .band_user = b };
    memcpy(d.clear_color, b->scene.background, sizeof d.clear_color);
    double t0 = adv_time_seconds();
    if (path && adv_png_writer_open(&b->png, path, n, n, 4, NULL) != ADV_OK)
        return -1;
    adv_result r = adv_tile_render(&d);
    if (path) {
        r = r == ADV_OK ? adv_png_writer_close(b->png) : (adv_png_writer_abort(b->png), r);
        b->png = NULL;
    }
    glFinish();
    return r == ADV_OK ? adv_time_seconds() - t0 : -1;
}

/* count plain frames of tw x th: the whole view, drawn and read back. */
static double plain_frames(bench* b, adv_target* t, uint64_t count)
{
    adv_csg_view cv = { .width = t->width, .height = t->height };
    adv_scene_camera_matrices(&b->scene.camera, (float)t->width / (float)t->height, cv.view,
                              cv.proj);
    memcpy(cv.light, b->scene.light, sizeof cv.light);
    double t0 = adv_time_seconds();
    for (uint64_t i = 0; i < count; i++) {
        adv_target_bind(t);
        const float* c = b->scene.background;
        glClearColor(c[0], c[1], c[2], c[3]);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        adv_image px;
        if (adv_csg_draw(b->renderer, &b->prepared.partials, &cv, NULL) != ADV_OK ||
            adv_gl_read_pixels(&px, t->fbo, 0, 0, t->width, t->height, ADV_PIXEL_U8) != ADV_OK)
            return -1;
        adv_image_deinit(&px);
    }
    glFinish();
    return adv_time_seconds() - t0;
}

static int run_size(bench* b, uint32_t n, uint32_t tw, uint32_t th, const char* dir)
{
    adv_tile_render_desc probe = { .width = n, .height = n };
    if (!tw || !th)
        adv_tile_default_size(&probe, &tw, &th);
    adv_tile_grid g;
    adv_tile_grid_init(&g, n, n, tw, th);
    char path[512];
    snprintf(path, sizeof path, "%s/tiled.png", dir);
    double with_png = tiled(b, n, tw, th, path);
    remove(path);
    double no_png = tiled(b, n, tw, th, NULL);
    adv_target t = { 0 };
    if (with_png < 0 || no_png < 0 ||
        adv_target_init(&t, &(adv_target_desc){ .width = (int)g.tile_width,
                                                .height = (int)g.tile_height }) != ADV_OK)
        return 1;
    double plain = plain_frames(b, &t, adv_tile_grid_count(&g));
    adv_target_deinit(&t);
    if (plain < 0)
        return 1;
    double mpix = (double)n * n / 1e6;
    printf("| %u^2 | %llu x %ux%u | %.1f | %.1f | %.1f | %.2f | %.1f | %.0f |\n", n,
           (unsigned long long)adv_tile_grid_count(&g), g.tile_width, g.tile_height, with_png,
           no_png, plain, no_png / plain, 1000.0 * with_png / mpix, peak_rss_mb());
    fflush(stdout);
    return 0;
}

static int setup(bench* b, const char* scene)
{
    if (adv_scene_load(&b->scene, scene, NULL) != ADV_OK ||
        adv_scene_csg_build(&b->prepared, &b->scene, NULL, NULL, NULL) != ADV_OK ||
        adv_csg_renderer_create(&b->renderer, NULL) != ADV_OK)
        return 1;
    size_t n = b->prepared.shape_count;
    adv_csg_shape* shapes = calloc(n, sizeof *shapes);
    if (!shapes)
        return 1;
    for (size_t i = 0; i < n; i++) {
        shapes[i].mesh = b->prepared.meshes[i];
        memcpy(shapes[i].color, b->prepared.colors[i], sizeof shapes[i].color);
    }
    adv_result r = adv_csg_renderer_set_shapes(b->renderer, shapes, n);
    free(shapes);
    return r != ADV_OK;
}

int main(int argc, char** argv)
{
    /* As bench_csg: keep llvmpipe's per-frame blocks instead of faulting them in again. */
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
#ifdef ADV_BENCH_SCENE_DIR
    const char* scene = ADV_BENCH_SCENE_DIR "/csg_logo.json";
#else
    const char* scene = "scenes/csg_logo.json";
#endif
    const char* sizes = "5000,10000,20000";
    unsigned tw = 0, th = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--sizes") == 0 && i + 1 < argc)
            sizes = argv[++i];
        else if (strcmp(argv[i], "--tile") == 0 && i + 1 < argc &&
                 sscanf(argv[i + 1], "%ux%u", &tw, &th) == 2)
            i++;
        else if (argv[i][0] != '-')
            scene = argv[i];
        else {
            fprintf(stderr, "usage: bench_tile [--sizes N,N,...] [--tile WxH] [SCENE.json]\n");
            return 2;
        }
    }
    adv_context* ctx = NULL;
    bench b = { 0 };
    char dir[] = "/tmp/bench_tile-XXXXXX";
    int code = adv_context_create(&ctx, &(adv_context_desc){ 0 }) != ADV_OK || !mkdtemp(dir);
    if (!code)
        code = setup(&b, scene);
    if (!code) {
        printf("%s: peak RSS after setup (context, scene, renderer) %.0f MB\n\n| size | tiles | "
               "tiled + PNG s | tiled s | plain frames s | overhead | ms/Mpixel | peak RSS MB |\n"
               "|---|---|---|---|---|---|---|---|\n",
               scene, peak_rss_mb());
        for (const char* s = sizes; !code && *s;
             s = strchr(s, ',') ? strchr(s, ',') + 1 : s + strlen(s))
            code = run_size(&b, (uint32_t)strtoul(s, NULL, 10), tw, th, dir);
        rmdir(dir);
    }
    if (code)
        fprintf(stderr, "bench_tile: %s failed\n", scene);
    adv_csg_renderer_destroy(b.renderer);
    adv_scene_csg_deinit(&b.prepared);
    adv_scene_deinit(&b.scene);
    adv_context_destroy(ctx);
    return code;
}
