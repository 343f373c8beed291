/* Image dewarping (course 5.15): advgl's GL warp against OpenCV's cv::undistort (Debian's
 * libopencv-dev 4.6, reached through tests/gl/dewarp_opencv.cpp) on one 1280 x 960 grey image
 * and the lens of gl.dewarp scaled to it (k1 -0.28, k2 0.07, p1 0.001, p2 -0.0015).
 * cv::undistort computes its maps and remaps on every call (OpenCV's threads as it is
 * configured: the shim turns them off, so one core). advgl, headless (llvmpipe), each run
 * ended by glFinish: the grid built on the CPU, uploaded and drawn (what a changing lens
 * costs); the grid already uploaded, drawn only (a fixed lens); the per-pixel path; and the
 * readback of the result, which a pipeline that shows the picture does not need. Median of
 * 9 runs (or argv[1]) after a warm-up. Not a test: nothing is asserted. */
#include "../tests/gl/dewarp_opencv.h"

#include <advgl/context.h>
#include <advgl/dewarp_gl.h>
#include <advgl/texture.h>

#include <malloc.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

enum { W = 1280, H = 960, MAX_RUNS = 31 };

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

static int cmp(const void* a, const void* b)
{
    double x = *(const double*)a, y = *(const double*)b;
    return x < y ? -1 : x > y;
}

typedef void (*job)(void);
static double median_ms(job f, int runs)
{
    double t[MAX_RUNS];
    f(); /* warm-up */
    for (int i = 0; i < runs; i++) {
        double a = now();
        f();
        t[i] = (now() - a) * 1e3;
    }
    qsort(t, (size_t)runs, sizeof t[0], cmp);
    return t[runs / 2];
}

static const adv_lens lens = { .k = { 1040, 1040, 639.5, 479.5 },
                               .k1 = -0.28, .k2 = 0.07, .p1 = 0.001, .p2 = -0.0015 };
static uint8_t *src, *dst;
static adv_dewarp_gl dw;
static adv_texture tex;
static adv_target out;
static adv_gl_mesh grid;
static adv_dewarp_desc desc = { .width = W, .height = H };

static void run_opencv(void)
{
    const double K[4] = { lens.k.fx, lens.k.fy, lens.k.cx, lens.k.cy };
    const double D[8] = { lens.k1, lens.k2, lens.p1, lens.p2, 0, 0, 0, 0 };
    if (cv_undistort(dst, src, W, H, K, D) != 0)
        exit(1);
}

static void build_and_draw(void)
{
    adv_mesh m = { 0 };
    adv_gl_mesh g = { 0 };
    if (adv_dewarp_grid_build(&m, &desc, NULL) != ADV_OK ||
        adv_distortion_grid_upload(&g, &m) != ADV_OK)
        exit(1);
    adv_target_bind(&out);
    adv_dewarp_draw_grid(&dw, tex.id, &g);
    glFinish();
    adv_gl_mesh_deinit(&g);
    adv_mesh_deinit(&m);
}

static void draw_grid(void)
{
    adv_target_bind(&out);
    adv_dewarp_draw_grid(&dw, tex.id, &grid);
    glFinish();
}

static void draw_pixels(void)
{
    adv_target_bind(&out);
    adv_dewarp_draw_pixels(&dw, tex.id, &desc);
    glFinish();
}

static void read_back(void)
{
    adv_image img = { 0 };
    if (adv_target_read(&out, &img, ADV_PIXEL_U8) != ADV_OK)
        exit(1);
    adv_image_deinit(&img);
}

int main(int argc, char** argv)
{
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
    int runs = argc > 1 ? atoi(argv[1]) : 9;
    runs = runs < 1 ? 1 : runs > MAX_RUNS ? MAX_RUNS : runs;
    desc.lens = lens;
    src = malloc(W * H);
    dst = malloc(W * H);
    adv_image img = { 0 };
    if (!src || !dst || adv_image_init(&img, W, H, 1, ADV_PIXEL_U8, NULL) != ADV_OK)
        return 1;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            src[y * W + x] = (uint8_t)(((x / 40 + y / 40) & 1) ? 220 : 30);
    memcpy(img.pixels, src, W * H);
    adv_context* ctx = NULL;
    adv_mesh m = { 0 };
    if (adv_context_create(&ctx, &(adv_context_desc){ .no_debug = true }) != ADV_OK ||
        adv_dewarp_gl_init(&dw) != ADV_OK ||
        adv_texture_init(&tex, &img, &(adv_texture_desc){ .wrap = GL_CLAMP_TO_EDGE }) != ADV_OK ||
        adv_target_init(&out, &(adv_target_desc){ .width = W, .height = H,
                                                  .depth = ADV_DEPTH_NONE }) != ADV_OK ||
        adv_dewarp_grid_build(&m, &desc, NULL) != ADV_OK ||
        adv_distortion_grid_upload(&grid, &m) != ADV_OK)
        return 1;
    adv_mesh_deinit(&m);
    const double cv = median_ms(run_opencv, runs);
    const double rows[4] = { median_ms(build_and_draw, runs), median_ms(draw_grid, runs),
                             median_ms(draw_pixels, runs), median_ms(read_back, runs) };
    static const char* const names[4] = { "grid 32x24: build + upload + draw",
                                          "grid 32x24: draw (uploaded)", "per pixel: draw",
                                          "readback of the result (RGBA8)" };
    printf("dewarp %d x %d, median of %d runs\n\n", W, H, runs);
    printf("| path | ms | ratio advgl / cv::undistort |\n|---|---|---|\n");
    printf("| cv::undistort (maps + remap, 1 thread) | %.2f | 1.00 |\n", cv);
    for (int i = 0; i < 4; i++)
        printf("| %s | %.2f | %.2f |\n", names[i], rows[i], rows[i] / cv);
    adv_gl_mesh_deinit(&grid);
    adv_target_deinit(&out);
    adv_texture_deinit(&tex);
    adv_dewarp_gl_deinit(&dw);
    adv_image_deinit(&img);
    adv_context_destroy(ctx);
    free(src);
    free(dst);
    return 0;
}
