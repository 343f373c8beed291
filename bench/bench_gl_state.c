/* What the GL state contract costs: one adv__gl_state_save + adv__gl_state_restore of
 * everything (every texture unit the context has, 192 on llvmpipe), of everything but only
 * the first two texture units, and of the groups a classic draw saves (program, vertex,
 * attributes, clip distances, units 0 and 1), against the pass such a save usually wraps: one
 * adv_text_draw label (upload, blend, full-screen triangle), followed by glFinish. Medians
 * over ROUNDS rounds of BATCH calls each, after a warm-up, interleaved so drift hits all
 * alike. The peer is the pass itself: a save+restore should cost a small fraction of it. Not
 * a test: nothing is asserted about time. */
#include "internal.h"

#include <advgl/context.h>
#include <advgl/text.h>

#include <stdio.h>
#include <stdlib.h>

enum { ROUNDS = 101, BATCH = 20, WARMUP = 5, CASES = 4 };

static int cmp_double(const void* a, const void* b)
{
    double x = *(const double*)a, y = *(const double*)b;
    return (x > y) - (x < y);
}

static void check(adv_result r, const char* what)
{
    if (r != ADV_OK) {
        fprintf(stderr, "bench_gl_state: %s: %s\n", what, adv_result_string(r));
        exit(1);
    }
}

static const unsigned classic_groups = ADV__GL_PROGRAM | ADV__GL_VERTEX | ADV__GL_ATTRIBS |
                                       ADV__GL_RASTER | ADV__GL_TEXTURES | ADV__GL_UNITS(2);

/* One batch of case c; returns microseconds per call. */
static double run(int c, adv_text* text)
{
    adv__gl_state s;
    double t0 = adv_time_seconds();
    for (int i = 0; i < BATCH; i++) {
        switch (c) {
        case 0: adv__gl_state_save(&s); break;
        case 1: adv__gl_state_save_only(&s, ADV__GL_ALL | ADV__GL_UNITS(2)); break;
        case 2: adv__gl_state_save_only(&s, classic_groups); break;
        default: check(adv_text_draw(text, 2, 2, "label 12", NULL), "adv_text_draw"); break;
        }
        if (c < 3)
            adv__gl_state_restore(&s);
    }
    glFinish();
    return (adv_time_seconds() - t0) * 1e6 / BATCH;
}

int main(void)
{
    adv_context* ctx = NULL;
    check(adv_context_create(&ctx, &(adv_context_desc){ .no_debug = true }), "context");
    adv_target target;
    check(adv_target_init(&target, &(adv_target_desc){ .width = 256, .height = 256 }), "target");
    adv_target_bind(&target);
    adv_text text;
    check(adv_text_init(&text), "adv_text_init");
    static const char* names[CASES] = { "save+restore, everything (all units)",
                                        "save+restore, everything, units 0-1",
                                        "save+restore, a classic draw's groups",
                                        "adv_text_draw (the pass, for scale)" };
    static double us[CASES][ROUNDS];
    for (int r = -WARMUP; r < ROUNDS; r++)
        for (int c = 0; c < CASES; c++) {
            double t = run(c, &text);
            if (r >= 0)
                us[c][r] = t;
        }
    GLint units = 0;
    glGetIntegerv(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, &units);
    printf("bench_gl_state: %s, %d texture units, median of %d x %d calls\n",
           adv_context_gl_string(ctx, 1), (int)units, ROUNDS, BATCH);
    double median[CASES];
    for (int c = 0; c < CASES; c++) {
        qsort(us[c], ROUNDS, sizeof us[c][0], cmp_double);
        median[c] = us[c][ROUNDS / 2];
    }
    for (int c = 0; c < CASES; c++)
        printf("  %-40s %9.2f us   %5.2f x adv_text_draw\n", names[c], median[c],
               median[c] / median[CASES - 1]);
    adv_text_deinit(&text);
    adv_target_deinit(&target);
    adv_context_destroy(ctx);
    return 0;
}
