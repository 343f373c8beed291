/* The accumulation buffer's cost: one adv_accum_accum pass (a NEAREST texture read, a
 * multiply, an additive blend into RGBA32F, plus its state save and restore) against drawing
 * one full-screen textured triangle (bilinear texture(), no blending) into the same RGBA32F
 * target, at 512 x 512 and 1024 x 1024. The same draw through a NEAREST sampler, and the
 * other operations, are listed for reference. Each frame is one operation followed by
 * glFinish; the operations are interleaved frame by frame so drift hits all alike; medians
 * over FRAMES frames after WARMUP. The target: ACCUM / draw <= 1.5. LP_NUM_THREADS
 * (llvmpipe's thread count) is left as the caller set it. Not a test: nothing is asserted
 * about time. */
#include <advgl/accum.h>
#include <advgl/context.h>

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

enum { FRAMES = 201, WARMUP = 10, OPS = 7 };

static const adv_shader_source textured_frag = { "bench_textured.frag",
                                                 "#version 330 core\n"
                                                 "in vec2 uv;\n"
                                                 "uniform sampler2D u_tex;\n"
                                                 "out vec4 frag;\n"
                                                 "void main() { frag = texture(u_tex, uv); }\n" };

typedef struct bench {
    int size;
    adv_accum accum;
    adv_target source, out8;
    adv_program textured;
    adv_fullscreen triangle;
    GLuint nearest; /* sampler object */
} bench;

static double now_ms(void) { return adv_time_seconds() * 1e3; }

static void check(adv_result r, const char* what)
{
    if (r != ADV_OK) {
        fprintf(stderr, "bench_accum: %s: %s\n", what, adv_result_string(r));
        exit(1);
    }
}

/* An RGBA8 source with something in it: a gradient drawn by clearing stripes would do, but a
 * CPU-filled pattern keeps every texel different. */
static void fill_source(const adv_target* t)
{
    size_t n = (size_t)t->width * t->height;
    unsigned char* px = malloc(4 * n);
    if (!px)
        exit(1);
    for (size_t i = 0; i < n; i++) {
        px[4 * i + 0] = (unsigned char)(i * 7);
        px[4 * i + 1] = (unsigned char)(i / t->width);
        px[4 * i + 2] = (unsigned char)(i ^ (i >> 9));
        px[4 * i + 3] = 255;
    }
    glBindTexture(GL_TEXTURE_2D, t->color_tex);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, t->width, t->height, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glBindTexture(GL_TEXTURE_2D, 0);
    free(px);
}

static void bench_init(bench* b, int size)
{
    *b = (bench){ .size = size };
    check(adv_accum_init(&b->accum, &(adv_accum_desc){ .width = size, .height = size }),
          "adv_accum_init");
    check(adv_target_init(&b->source, &(adv_target_desc){ .width = size, .height = size }),
          "source target");
    check(adv_target_init(&b->out8, &(adv_target_desc){ .width = size, .height = size }),
          "output target");
    check(adv_program_init(&b->textured, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                              .fs = &textured_frag }),
          "textured program");
    check(adv_fullscreen_init(&b->triangle), "full-screen triangle");
    glGenSamplers(1, &b->nearest);
    glSamplerParameteri(b->nearest, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glSamplerParameteri(b->nearest, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    fill_source(&b->source);
    adv_accum_clear(&b->accum, (const float[4]){ 0, 0, 0, 0 });
}

static void bench_deinit(bench* b)
{
    glDeleteSamplers(1, &b->nearest);
    adv_fullscreen_deinit(&b->triangle);
    adv_program_deinit(&b->textured);
    adv_target_deinit(&b->out8);
    adv_target_deinit(&b->source);
    adv_accum_deinit(&b->accum);
}

/* The reference: one textured full-screen triangle into the accumulation buffer's target,
 * bilinear (the texture's own LINEAR filter) or through the NEAREST sampler. */
static void draw_textured(bench* b, bool nearest)
{
    adv_target_bind(&b->accum.buffer);
    glUseProgram(b->textured.id);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, b->source.color_tex);
    glBindSampler(0, nearest ? b->nearest : 0);
    adv_fullscreen_draw(&b->triangle);
    glBindSampler(0, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

static const char* const op_names[OPS] = {
    "draw (reference)", "draw, nearest", "ACCUM", "LOAD", "ADD", "MULT", "RETURN to RGBA8"
};

/* Operation k once. Values keep the buffer bounded: ACCUM and ADD alternate in sign. */
static void run_op(bench* b, int k, int frame)
{
    float sign = frame & 1 ? -1.0f : 1.0f;
    adv_result r = ADV_OK;
    switch (k) {
    case 0: draw_textured(b, false); break;
    case 1: draw_textured(b, true); break;
    case 2: r = adv_accum_accum(&b->accum, b->source.color_tex, 0.25f * sign); break;
    case 3: r = adv_accum_load(&b->accum, b->source.color_tex, 0.5f); break;
    case 4: r = adv_accum_add(&b->accum, 0.125f * sign); break;
    case 5: r = adv_accum_mult(&b->accum, frame & 1 ? 2.0f : 0.5f); break;
    default: r = adv_accum_return(&b->accum, b->out8.fbo, 1.0f); break;
    }
    check(r, op_names[k]);
}

/* Median ms of each operation, frames interleaved. */
static void measure(bench* b, double ms[OPS])
{
    static double t[OPS][FRAMES];
    for (int f = -WARMUP; f < FRAMES; f++) {
        for (int k = 0; k < OPS; k++) {
            glFinish();
            double t0 = now_ms();
            run_op(b, k, f);
            glFinish();
            if (f >= 0)
                t[k][f] = now_ms() - t0;
        }
    }
    for (int k = 0; k < OPS; k++)
        ms[k] = adv_median(t[k], FRAMES);
}

int main(void)
{
    adv_context* ctx = NULL;
    check(adv_context_create(&ctx, &(adv_context_desc){ .no_debug = true }), "context");
    const char* threads = getenv("LP_NUM_THREADS");
    printf("adv_accum: median of %d frames (glFinish each), LP_NUM_THREADS=%s\n", FRAMES,
           threads ? threads : "(unset)");
    printf("%-18s %12s %10s %10s %12s %10s %10s\n", "operation", "512: ms", "Mpix/s", "/ draw",
           "1024: ms", "Mpix/s", "/ draw");
    static const int sizes[2] = { 512, 1024 };
    double ms[2][OPS];
    for (int s = 0; s < 2; s++) {
        bench b;
        bench_init(&b, sizes[s]);
        measure(&b, ms[s]);
        bench_deinit(&b);
    }
    for (int k = 0; k < OPS; k++) {
        printf("%-18s", op_names[k]);
        for (int s = 0; s < 2; s++) {
            double mpix = (double)sizes[s] * sizes[s] / (ms[s][k] * 1e3);
            printf(" %12.3f %10.0f %10.2f", ms[s][k], mpix, ms[s][k] / ms[s][0]);
        }
        printf("\n");
    }
    printf("target: ACCUM / draw <= 1.5 -> 512: %.2f, 1024: %.2f (against the nearest draw: "
           "%.2f, %.2f)\n",
           ms[0][2] / ms[0][0], ms[1][2] / ms[1][0], ms[0][2] / ms[0][1], ms[1][2] / ms[1][1]);
    adv_context_check_errors(ctx, "bench_accum");
    uint32_t errors = adv_context_error_count(ctx);
    adv_context_destroy(ctx);
    return errors ? 1 : 0;
}
