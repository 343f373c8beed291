/* Mipmap generation (course 5.2): advgl's CPU filters against stb_image_resize (Debian's
 * libstb-dev, v0.97), on one 4096 x 4096 RGBA image as U8 and as F32, clamp to edge.
 * For each filter the peer is stb's same filter: BOX against STBIR_FILTER_BOX (which equals
 * the box for the integer ratio 2), LINEAR against STBIR_FILTER_TRIANGLE (the tent, the
 * course's 1/8 3/8 3/8 1/8 at ratio 2), CUBIC against STBIR_FILTER_MITCHELL (B = C = 1/3).
 * advgl makes its whole chain with adv_mip_generate; stb resizes level 0 to every level
 * (as the course requires for filters other than the box), and for the box resizes each level
 * from the one before, the cheapest way to the same chain. Each is timed as the median of
 * 5 whole chains (or argv[1]); MB/s is level 0's size over that time. Accuracy is the largest
 * difference from a double-precision reference, computed on a few rows (edges included) of
 * levels 1, 3, 6, 9 and the last.
 * Then the GPU paths on the RGBA8 image, in a headless context (adv_context_create): the
 * course's way (adv_gpu_mipmap_draw: each level drawn at half size from the one before through
 * GL_LINEAR) and glGenerateMipmap (adv_gl_generate_mipmap), level 0 already uploaded, each
 * run ended by glFinish, median of the same number of runs after one warm-up run (which also
 * allocates the levels); their largest difference from advgl's CPU box chain over all
 * texels of all levels. Not a test: nothing is asserted. */
#include <advgl/context.h>
#include <advgl/mipmap_gl.h>
#include <advgl/mipmap.h>

#include <malloc.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef ADV_BENCH_NO_STB
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wshadow"
#endif
#define STB_IMAGE_RESIZE_IMPLEMENTATION
#include <stb/stb_image_resize.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
#else
typedef enum {
    STBIR_FILTER_BOX = 1,
    STBIR_FILTER_TRIANGLE = 2,
    STBIR_FILTER_MITCHELL = 5
} stbir_filter;
#endif

enum { SIZE = 4096, CHANNELS = 4, MAX_RUNS = 15 };

static int runs = 5; /* bench_mipmap [RUNS] */

/* Gradients, soft rings, thin lines (what the box aliases) and +-6 levels of noise. */
static void make_image(adv_image* u8, adv_image* f32)
{
    if (adv_image_init(u8, SIZE, SIZE, CHANNELS, ADV_PIXEL_U8, NULL) != ADV_OK)
        exit(1);
    uint32_t s = 0x12345678u;
    for (uint32_t y = 0; y < SIZE; y++) {
        uint8_t* row = adv_image_row_u8(u8, y);
        for (uint32_t x = 0; x < SIZE; x++) {
            double dx = x - SIZE * 0.4, dy = y - SIZE * 0.6;
            double ring = 0.5 + 0.5 * sin(sqrt(dx * dx + dy * dy) / 40.0);
            double line = (x + 3 * y) % 97 < 2 ? 0.6 : 0.0;
            double base[4] = { x / (double)SIZE, y / (double)SIZE, ring * (1 - line) + line,
                               0.75 + 0.25 * x / (double)SIZE };
            for (int c = 0; c < CHANNELS; c++) {
                s ^= s << 13;
                s ^= s >> 17;
                s ^= s << 5;
                double v = base[c] * 255.0 + (double)(s % 13) - 6.0;
                row[CHANNELS * x + c] = (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : v + 0.5);
            }
        }
    }
    if (adv_image_convert(f32, u8, CHANNELS, ADV_PIXEL_F32) != ADV_OK)
        exit(1);
}

/* ---- the peer ----------------------------------------------------------------------------- */

typedef struct method {
    const char* name;
    adv_mip_filter filter;
    stbir_filter stb;
} method;

static const method methods[] = {
    { "box", ADV_MIP_FILTER_BOX, STBIR_FILTER_BOX },
    { "linear", ADV_MIP_FILTER_LINEAR, STBIR_FILTER_TRIANGLE },
    { "cubic", ADV_MIP_FILTER_CUBIC, STBIR_FILTER_MITCHELL },
};

/* levels[1 ..] (allocated by the caller) from levels[0] = img. */
static void stb_chain(adv_image* levels, uint32_t count, const method* m)
{
#ifdef ADV_BENCH_NO_STB
    (void)levels, (void)count, (void)m;
#else
    for (uint32_t k = 1; k < count; k++) {
        const adv_image* src = m->filter == ADV_MIP_FILTER_BOX ? &levels[k - 1] : &levels[0];
        adv_image* dst = &levels[k];
        int ok;
        if (src->type == ADV_PIXEL_U8)
            ok = stbir_resize_uint8_generic(src->pixels, (int)src->width, (int)src->height,
                                            (int)src->stride, dst->pixels, (int)dst->width,
                                            (int)dst->height, (int)dst->stride, CHANNELS,
                                            STBIR_ALPHA_CHANNEL_NONE, 0, STBIR_EDGE_CLAMP, m->stb,
                                            STBIR_COLORSPACE_LINEAR, NULL);
        else
            ok = stbir_resize_float_generic(src->pixels, (int)src->width, (int)src->height,
                                            (int)src->stride, dst->pixels, (int)dst->width,
                                            (int)dst->height, (int)dst->stride, CHANNELS,
                                            STBIR_ALPHA_CHANNEL_NONE, 0, STBIR_EDGE_CLAMP, m->stb,
                                            STBIR_COLORSPACE_LINEAR, NULL);
        if (!ok) {
            fprintf(stderr, "bench_mipmap: stb_image_resize failed at level %u\n", k);
            exit(1);
        }
    }
#endif
}

/* ---- the reference, in double, on sampled rows ----------------------------------------------- */

static double tent(double u) { return fabs(u) < 1 ? 1 - fabs(u) : 0; }

static double mitchell(double u)
{
    const double b = 1.0 / 3, c = 1.0 / 3;
    u = fabs(u);
    if (u < 1)
        return ((12 - 9 * b - 6 * c) * u * u * u + (-18 + 12 * b + 6 * c) * u * u + 6 - 2 * b) / 6;
    if (u < 2)
        return ((-b - 6 * c) * u * u * u + (6 * b + 30 * c) * u * u + (-12 * b - 48 * c) * u +
                8 * b + 24 * c) /
               6;
    return 0;
}

static double level0_value(const adv_image* img, long x, long y, int c)
{
    x = x < 0 ? 0 : x >= (long)img->width ? (long)img->width - 1 : x;
    y = y < 0 ? 0 : y >= (long)img->height ? (long)img->height - 1 : y;
    size_t i = (size_t)x * CHANNELS + (size_t)c;
    return img->type == ADV_PIXEL_U8 ? adv_image_row_u8(img, (uint32_t)y)[i] / 255.0
                                     : adv_image_row_f32(img, (uint32_t)y)[i];
}

/* One axis' normalised weights for output o at scale s: texels [*lo, *lo + n). */
static size_t axis_weights(adv_mip_filter f, double s, uint32_t o, long* lo, double* w)
{
    double centre = (o + 0.5) * s, reach = (f == ADV_MIP_FILTER_LINEAR ? 1 : 2) * s;
    if (f == ADV_MIP_FILTER_BOX)
        reach = 0.5 * s;
    *lo = (long)floor(centre - reach - 0.5);
    long hi = (long)ceil(centre + reach - 0.5);
    double sum = 0;
    size_t n = 0;
    for (long m = *lo; m <= hi; m++, n++) {
        double u = (m + 0.5 - centre) / s;
        w[n] = f == ADV_MIP_FILTER_BOX      ? (fabs(u) < 0.5 ? 1 : 0)
               : f == ADV_MIP_FILTER_LINEAR ? tent(u)
                                            : mitchell(u);
        sum += w[n];
    }
    for (size_t i = 0; i < n; i++)
        w[i] /= sum;
    return n;
}

/* Row j of level (w, h): out[w * CHANNELS], separably (the same sum as the 2D one). The box
 * at power-of-two sizes is the block average, which is what this gives with reach s / 2. */
static void reference_row(const adv_image* img, adv_mip_filter f, uint32_t w, uint32_t h,
                          uint32_t j, double* out, double* vrow, double* weights)
{
    long lo;
    size_t n = axis_weights(f, (double)SIZE / h, j, &lo, weights);
    memset(vrow, 0, (size_t)SIZE * CHANNELS * sizeof *vrow);
    for (size_t t = 0; t < n; t++)
        for (long x = 0; x < SIZE; x++)
            for (int c = 0; c < CHANNELS; c++)
                vrow[x * CHANNELS + c] += weights[t] * level0_value(img, x, lo + (long)t, c);
    for (uint32_t i = 0; i < w; i++) {
        n = axis_weights(f, (double)SIZE / w, i, &lo, weights);
        for (int c = 0; c < CHANNELS; c++) {
            double v = 0;
            for (size_t t = 0; t < n; t++) {
                long x = lo + (long)t;
                x = x < 0 ? 0 : x >= SIZE ? SIZE - 1 : x;
                v += weights[t] * vrow[x * CHANNELS + c];
            }
            out[i * CHANNELS + c] = v;
        }
    }
}

/* The largest |level - reference| over the sampled rows of the sampled levels. */
static double chain_error(const adv_image* levels, uint32_t count, adv_mip_filter f)
{
    const uint32_t sampled[] = { 1, 3, 6, 9, count - 1 };
    double* vrow = malloc((size_t)SIZE * CHANNELS * sizeof *vrow);
    double* out = malloc((size_t)SIZE * CHANNELS * sizeof *out);
    double* weights = malloc((size_t)(8 * SIZE + 8) * sizeof *weights);
    if (!vrow || !out || !weights)
        exit(1);
    double worst = 0;
    for (size_t s = 0; s < sizeof sampled / sizeof sampled[0]; s++) {
        const adv_image* l = &levels[sampled[s]];
        const uint32_t rows[] = { 0, l->height / 3, 2 * l->height / 3, l->height - 1 };
        for (int r = 0; r < 4; r++) {
            reference_row(&levels[0], f, l->width, l->height, rows[r], out, vrow, weights);
            for (size_t i = 0; i < (size_t)l->width * CHANNELS; i++) {
                double e = out[i], got;
                if (l->type == ADV_PIXEL_U8) {
                    e = e < 0 ? 0 : e > 1 ? 1 : e;
                    got = adv_image_row_u8(l, rows[r])[i] / 255.0;
                } else {
                    got = adv_image_row_f32(l, rows[r])[i];
                }
                worst = fmax(worst, fabs(got - e));
            }
        }
    }
    free(vrow);
    free(out);
    free(weights);
    return worst;
}

/* ---- timing ------------------------------------------------------------------------------ */

typedef struct result {
    double ms, error;
} result;

static result time_advgl(const adv_image* img, const method* m)
{
    double t[MAX_RUNS];
    adv_mip_chain chain = { 0 };
    adv_mip_desc d = { .filter = m->filter, .wrap = ADV_MIP_WRAP_CLAMP };
    for (int r = 0; r < runs; r++) {
        adv_mip_chain_deinit(&chain);
        double t0 = adv_time_seconds();
        if (adv_mip_generate(&chain, img, &d) != ADV_OK)
            exit(1);
        t[r] = (adv_time_seconds() - t0) * 1e3;
    }
    result res = { adv_median(t, (size_t)runs),
                   chain_error(chain.levels, chain.level_count, m->filter) };
    adv_mip_chain_deinit(&chain);
    return res;
}

static result time_stb(const adv_image* img, const method* m)
{
#ifdef ADV_BENCH_NO_STB
    (void)img, (void)m;
    return (result){ NAN, NAN };
#endif
    adv_image levels[ADV_MIP_MAX_LEVELS];
    uint32_t count = adv_mip_level_count(img->width, img->height);
    levels[0] = *img;
    for (uint32_t k = 1; k < count; k++) {
        uint32_t w, h;
        adv_mip_level_size(img->width, img->height, k, &w, &h);
        if (adv_image_init(&levels[k], w, h, CHANNELS, img->type, NULL) != ADV_OK)
            exit(1);
    }
    double t[MAX_RUNS];
    for (int r = 0; r < runs; r++) {
        double t0 = adv_time_seconds();
        stb_chain(levels, count, m);
        t[r] = (adv_time_seconds() - t0) * 1e3;
    }
    result res = { adv_median(t, (size_t)runs), chain_error(levels, count, m->filter) };
    for (uint32_t k = 1; k < count; k++)
        adv_image_deinit(&levels[k]);
    return res;
}

/* ---- the GPU paths ------------------------------------------------------------------------- */

/* Largest difference of texture tex's levels from the CPU chain, over every texel. */
static double gpu_chain_diff(GLuint tex, const adv_mip_chain* cpu)
{
    double worst = 0;
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (uint32_t k = 0; k < cpu->level_count; k++) {
        const adv_image* want = &cpu->levels[k];
        adv_image got;
        adv_image_comparison cmp;
        if (adv_image_init(&got, want->width, want->height, CHANNELS, ADV_PIXEL_U8, NULL) != ADV_OK)
            exit(1);
        glGetTexImage(GL_TEXTURE_2D, (GLint)k, GL_RGBA, GL_UNSIGNED_BYTE, got.pixels);
        if (adv_image_compare(&cmp, &got, want, 0.0) != ADV_OK)
            exit(1);
        worst = fmax(worst, cmp.max_abs_diff);
        adv_image_deinit(&got);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    return worst;
}

typedef enum gpu_path { GPU_COURSE_DRAW, GPU_GENERATE_MIPMAP } gpu_path;

static void gpu_run(adv_gpu_mipmap* g, GLuint tex, gpu_path path)
{
    adv_result r =
        path == GPU_COURSE_DRAW ? adv_gpu_mipmap_draw(g, tex, NULL) : adv_gl_generate_mipmap(tex);
    if (r != ADV_OK)
        exit(1);
}

/* Median time of `runs` builds of tex's levels (after one warm-up) and their error. */
static result time_gpu(adv_gpu_mipmap* g, GLuint tex, gpu_path path, const adv_mip_chain* cpu)
{
    double t[MAX_RUNS];
    gpu_run(g, tex, path);
    glFinish();
    for (int r = 0; r < runs; r++) {
        double t0 = adv_time_seconds();
        gpu_run(g, tex, path);
        glFinish();
        t[r] = (adv_time_seconds() - t0) * 1e3;
    }
    return (result){ adv_median(t, (size_t)runs), gpu_chain_diff(tex, cpu) };
}

static void print_gpu_row(const char* name, const adv_image* img, result r)
{
    double mb = (double)img->stride * img->height / 1e6;
    printf("| %s | %.1f | %.0f | %.2g (%.0f/255) |\n", name, r.ms, mb / (r.ms / 1e3), r.error,
           r.error * 255);
}

static void bench_gpu(const adv_image* u8, double cpu_box_ms)
{
    adv_context* ctx = NULL;
    if (adv_context_create(&ctx, &(adv_context_desc){ .no_debug = true }) != ADV_OK) {
        printf("\nGPU paths: no GL context, skipped\n");
        return;
    }
    adv_mip_chain cpu = { 0 };
    adv_mip_desc box = { .filter = ADV_MIP_FILTER_BOX, .wrap = ADV_MIP_WRAP_CLAMP };
    adv_texture drawn = { 0 }, generated = { 0 };
    adv_gpu_mipmap g = { 0 };
    if (adv_mip_generate(&cpu, u8, &box) != ADV_OK ||
        adv_texture_init(&drawn, u8, NULL) != ADV_OK ||
        adv_texture_init(&generated, u8, NULL) != ADV_OK || adv_gpu_mipmap_init(&g) != ADV_OK)
        exit(1);
    printf("\nGPU paths, %dx%d RGBA8, on %s (%s); glFinish, median of %d runs\n\n", SIZE, SIZE,
           adv_context_gl_string(ctx, 1), adv_context_gl_string(ctx, 2), runs);
    printf("| path | ms | MB/s | max diff from the CPU box |\n|---|---|---|---|\n");
    printf("| CPU box (adv_mip_generate) | %.1f | %.0f | 0 |\n", cpu_box_ms,
           (double)u8->stride * u8->height / 1e6 / (cpu_box_ms / 1e3));
    fflush(stdout);
    print_gpu_row("course: draw each level (adv_gpu_mipmap_draw)", u8,
                  time_gpu(&g, drawn.id, GPU_COURSE_DRAW, &cpu));
    print_gpu_row("glGenerateMipmap", u8, time_gpu(&g, generated.id, GPU_GENERATE_MIPMAP, &cpu));
    adv_result e = adv_context_check_errors(ctx, "bench_mipmap");
    if (e != ADV_OK)
        printf("(GL errors: %u)\n", (unsigned)adv_context_error_count(ctx));
    adv_gpu_mipmap_deinit(&g);
    adv_texture_deinit(&drawn);
    adv_texture_deinit(&generated);
    adv_mip_chain_deinit(&cpu);
    adv_context_destroy(ctx);
}

int main(int argc, char** argv)
{
    if (argc > 1)
        runs = atoi(argv[1]) < 1 ? 1 : atoi(argv[1]) > MAX_RUNS ? MAX_RUNS : atoi(argv[1]);
    /* Keep freed memory in the process, as bench_mesh_ops does: otherwise glibc hands every
     * chain back to the kernel and each run pays first-touch page faults, which on this
     * project's virtual machines cost more than the filtering (stb writes into buffers
     * allocated once). */
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    adv_image u8, f32;
    make_image(&u8, &f32);
    const adv_image* imgs[] = { &u8, &f32 };
    printf("mipmap chains of %dx%d RGBA, clamp to edge, median of %d runs\n\n", SIZE, SIZE, runs);
    printf("| filter | type | advgl ms | advgl MB/s | stb ms | stb MB/s | speed advgl/stb | "
           "advgl max err | stb max err |\n|---|---|---|---|---|---|---|---|---|\n");
    double cpu_box_ms = NAN;
    for (size_t m = 0; m < sizeof methods / sizeof methods[0]; m++)
        for (int i = 0; i < 2; i++) {
            const adv_image* img = imgs[i];
            double mb = (double)img->stride * img->height / 1e6;
            result a = time_advgl(img, &methods[m]);
            if (methods[m].filter == ADV_MIP_FILTER_BOX && img->type == ADV_PIXEL_U8)
                cpu_box_ms = a.ms;
            result s = time_stb(img, &methods[m]);
            printf("| %s | %s | %.0f | %.0f | %.0f | %.0f | %.2f | %.2g | %.2g |\n",
                   methods[m].name, img->type == ADV_PIXEL_U8 ? "RGBA8" : "RGBA F32", a.ms,
                   mb / (a.ms / 1e3), s.ms, mb / (s.ms / 1e3), s.ms / a.ms, a.error, s.error);
            fflush(stdout);
        }
    printf("\n(errors on the 0..1 scale; 1/255 = %.2g)\n", 1.0 / 255);
    bench_gpu(&u8, cpu_box_ms);
    adv_image_deinit(&u8);
    adv_image_deinit(&f32);
    return 0;
}
