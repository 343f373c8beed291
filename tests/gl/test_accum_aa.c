/* Antialiasing with the accumulation buffer (course section 7.5), through adv_accum_jitter:
 * along a slanted edge, 16 jittered passes give intermediate values that match the pixels'
 * analytic coverage, while one pass gives only 0 or 1. */
#include "advgl_test.h"

#include <advgl/accum.h>

#include <math.h>
#include <stdio.h>

enum { N = 64 };

/* The edge: white below y = SLOPE * x + OFFSET (pixel units, y up), black above. */
#define SLOPE  0.3
#define OFFSET 20.3

static const adv_shader_source edge_vert = {
    "edge.vert", "#version 330 core\n"
                 "layout(location = 0) in vec3 position;\n"
                 "uniform mat4 u_proj;\n"
                 "void main() { gl_Position = u_proj * vec4(position, 1.0); }\n"
};

static const adv_shader_source edge_frag = { "edge.frag", "#version 330 core\n"
                                                          "out vec4 frag;\n"
                                                          "void main() { frag = vec4(1.0); }\n" };

typedef struct scene {
    adv_program program;
    GLint u_proj;
    adv_gl_mesh half_plane;
    int passes_drawn;
} scene;

static double edge_y(double x) { return SLOPE * x + OFFSET; }

static void scene_init(scene* s)
{
    assert_int_equal(
        adv_program_init(&s->program, &(adv_program_desc){ .vs = &edge_vert, .fs = &edge_frag }),
        ADV_OK);
    s->u_proj = adv_program_uniform(&s->program, "u_proj");
    /* One triangle whose top edge is the line and whose other two edges lie far below the
     * window, so inside the window it is exactly the half-plane. */
    const float pos[] = { -64.0f, (float)edge_y(-64), 0.0f, 128.0f, (float)edge_y(128), 0.0f,
                          32.0f,  -1000.0f,           0.0f };
    assert_int_equal(adv_gl_mesh_init(&s->half_plane,
                                      &(adv_gl_mesh_desc){ .positions = pos, .vertex_count = 3 }),
                     ADV_OK);
    s->passes_drawn = 0;
}

static void scene_deinit(scene* s)
{
    adv_gl_mesh_deinit(&s->half_plane);
    adv_program_deinit(&s->program);
}

static void draw(const adv_accum_pass* pass, void* user)
{
    scene* s = user;
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glUseProgram(s->program.id);
    glUniformMatrix4fv(s->u_proj, 1, GL_FALSE, &pass->proj[0][0]);
    adv_gl_mesh_draw(&s->half_plane);
    glUseProgram(0);
    s->passes_drawn++;
}

/* Fraction of pixel [x, x+1] x [y, y+1] below the line: the integral over the pixel's width
 * of the covered height clamped to [0, 1] (midpoint rule; the integrand is piecewise linear,
 * so 4096 steps leave an error far below 1e-4). */
static double coverage(int x, int y)
{
    enum { STEPS = 4096 };
    double sum = 0.0;
    for (int i = 0; i < STEPS; i++) {
        double h = edge_y(x + (i + 0.5) / STEPS) - y;
        sum += h < 0.0 ? 0.0 : h > 1.0 ? 1.0 : h;
    }
    return sum / STEPS;
}

typedef struct edge_stats {
    int edge_pixels;       /* analytic coverage strictly between 0 and 1 */
    int intermediate;      /* of those, values strictly between 0 and 255 */
    int half_covered;      /* edge pixels covered 10 % to 90 % */
    int half_intermediate; /* of those, values strictly between 0 and 255 */
    int binary;            /* pixels anywhere that are exactly 0 or 255 */
    double mean_value, mean_coverage, mean_abs_error;
} edge_stats;

/* Render with `samples` jittered passes and compare with the analytic coverage. */
static edge_stats render(int samples)
{
    scene s;
    scene_init(&s);
    adv_target frame = { 0 }, out = { 0 };
    assert_int_equal(
        adv_target_init(&frame,
                        &(adv_target_desc){ .width = N, .height = N, .depth = ADV_DEPTH_NONE }),
        ADV_OK);
    assert_int_equal(adv_target_init(&out, &(adv_target_desc){ .width = N, .height = N }), ADV_OK);
    adv_accum a = { 0 };
    assert_int_equal(adv_accum_init(&a, &(adv_accum_desc){ .width = N, .height = N }), ADV_OK);
    assert_int_equal(adv_accum_jitter(&a, &(adv_accum_jitter_desc){ .frame = &frame,
                                                                    .samples = samples,
                                                                    .projection = ADV_ACCUM_ORTHO,
                                                                    .left = 0,
                                                                    .right = N,
                                                                    .bottom = 0,
                                                                    .top = N,
                                                                    .znear = -1,
                                                                    .zfar = 1,
                                                                    .draw = draw,
                                                                    .user = &s }),
                     ADV_OK);
    assert_int_equal(s.passes_drawn, samples);
    assert_int_equal(adv_accum_return(&a, out.fbo, 1.0f), ADV_OK);
    adv_image img = { 0 };
    assert_int_equal(adv_target_read(&out, &img, ADV_PIXEL_U8), ADV_OK);

    edge_stats st = { 0 };
    for (int y = 0; y < N; y++) {
        const uint8_t* row = adv_image_row_u8(&img, (uint32_t)(N - 1 - y)); /* GL row y */
        for (int x = 0; x < N; x++) {
            uint8_t v = row[4 * x];
            st.binary += v == 0 || v == 255;
            double c = coverage(x, y);
            if (c <= 0.0 || c >= 1.0)
                continue;
            st.edge_pixels++;
            st.intermediate += v > 0 && v < 255;
            if (c >= 0.1 && c <= 0.9) {
                st.half_covered++;
                st.half_intermediate += v > 0 && v < 255;
            }
            st.mean_value += v / 255.0;
            st.mean_coverage += c;
            st.mean_abs_error += fabs(v / 255.0 - c);
        }
    }
    st.mean_value /= st.edge_pixels;
    st.mean_coverage /= st.edge_pixels;
    st.mean_abs_error /= st.edge_pixels;
    if (samples == 16 && st.mean_abs_error > 0.05)
        adv_test_save_failure("accum_aa-16", &img, NULL, 0);
    adv_image_deinit(&img);
    adv_accum_deinit(&a);
    adv_target_deinit(&frame);
    adv_target_deinit(&out);
    scene_deinit(&s);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glClearColor(0, 0, 0, 0);
    return st;
}

static void test_sixteen_passes_match_coverage(void** state)
{
    (void)state;
    static const int counts[] = { 1, 4, 8, 16 };
    edge_stats st[4];
    for (int i = 0; i < 4; i++) {
        st[i] = render(counts[i]);
        print_message("%2d passes: %d edge pixels (%d covered 10-90 %%), %d (%d) in between, "
                      "mean value %.4f vs coverage %.4f, mean |error| %.4f\n",
                      counts[i], st[i].edge_pixels, st[i].half_covered, st[i].intermediate,
                      st[i].half_intermediate, st[i].mean_value, st[i].mean_coverage,
                      st[i].mean_abs_error);
    }
    /* The line crosses all 64 columns, rising 0.3 per column: 64 + 19 edge pixels or so. */
    assert_true(st[0].edge_pixels >= 64);
    /* One pass: every pixel is 0 or 1 (point sampling at the centre). */
    assert_int_equal(st[0].binary, N * N);
    assert_int_equal(st[0].intermediate, 0);
    /* Sixteen: every pixel covered 10 % to 90 % is in between (one barely touched may miss
     * all 16 samples), and the values follow the coverage. */
    assert_true(st[3].half_covered >= 40);
    assert_int_equal(st[3].half_intermediate, st[3].half_covered);
    assert_true(fabs(st[3].mean_value - st[3].mean_coverage) <= 0.05);
    assert_true(st[3].mean_abs_error <= 0.05);
    /* More passes, closer to the coverage. */
    assert_true(st[3].mean_abs_error < st[1].mean_abs_error);
    assert_true(st[1].mean_abs_error < st[0].mean_abs_error);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "accum aa");
}

static void test_viewport_limits_the_passes(void** state)
{
    (void)state;
    scene s;
    scene_init(&s);
    adv_target frame = { 0 };
    assert_int_equal(adv_target_init(&frame, &(adv_target_desc){ .width = N, .height = N }),
                     ADV_OK);
    adv_accum a = { 0 };
    assert_int_equal(adv_accum_init(&a, &(adv_accum_desc){ .width = N, .height = N }), ADV_OK);
    adv_accum_clear(&a, (const float[4]){ 0.5f, 0.5f, 0.5f, 0.5f });
    GLint vp_before[4] = { 3, 4, 5, 6 };
    glViewport(3, 4, 5, 6);
    adv_test_log_clear();
    adv_accum_jitter_desc desc = { .frame = &frame,
                                   .samples = 7,
                                   .projection = ADV_ACCUM_ORTHO,
                                   .left = 0,
                                   .right = N,
                                   .bottom = 0,
                                   .top = N,
                                   .znear = -1,
                                   .zfar = 1,
                                   .draw = draw,
                                   .user = &s };
    assert_int_equal(adv_accum_jitter(&a, &desc), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("no jitter table for 7"));
    desc.samples = 4;
    desc.viewport[0] = 40, desc.viewport[2] = 30, desc.viewport[3] = 10;
    assert_int_equal(adv_accum_jitter(&a, &desc), ADV_ERR_INVALID_ARGUMENT);
    assert_int_equal(s.passes_drawn, 0);
    /* The right half only: the left half keeps the clear value. */
    desc.viewport[0] = 32, desc.viewport[1] = 0, desc.viewport[2] = 32, desc.viewport[3] = 64;
    assert_int_equal(adv_accum_jitter(&a, &desc), ADV_OK);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    assert_memory_equal(vp, vp_before, sizeof vp);
    assert_false(glIsEnabled(GL_SCISSOR_TEST));
    adv_image img = { 0 };
    assert_int_equal(adv_target_read(&a.buffer, &img, ADV_PIXEL_F32), ADV_OK);
    const float* bottom_row = adv_image_row_f32(&img, N - 1);
    assert_true(bottom_row[4 * 31] == 0.5f);
    assert_true(bottom_row[4 * 32] == 1.0f);                 /* deep inside the white half-plane */
    assert_true(adv_image_row_f32(&img, 0)[4 * 63] == 0.0f); /* top right: black */
    adv_image_deinit(&img);
    adv_accum_deinit(&a);
    adv_target_deinit(&frame);
    scene_deinit(&s);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glClearColor(0, 0, 0, 0);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "viewport");
}

/* A multisampled frame is resolved before each pass is accumulated: one pass of 4x MSAA
 * already leaves partial coverage along the edge. */
static void test_multisampled_frame_is_resolved(void** state)
{
    (void)state;
    scene s;
    scene_init(&s);
    adv_target frame = { 0 };
    assert_int_equal(
        adv_target_init(&frame, &(adv_target_desc){ .width = N, .height = N, .samples = 4 }),
        ADV_OK);
    adv_accum a = { 0 };
    assert_int_equal(adv_accum_init(&a, &(adv_accum_desc){ .width = N, .height = N }), ADV_OK);
    assert_int_equal(adv_accum_jitter(&a, &(adv_accum_jitter_desc){ .frame = &frame,
                                                                    .projection = ADV_ACCUM_ORTHO,
                                                                    .left = 0,
                                                                    .right = N,
                                                                    .bottom = 0,
                                                                    .top = N,
                                                                    .znear = -1,
                                                                    .zfar = 1,
                                                                    .draw = draw,
                                                                    .user = &s }),
                     ADV_OK);
    adv_image img = { 0 };
    assert_int_equal(adv_target_read(&a.buffer, &img, ADV_PIXEL_F32), ADV_OK);
    int partial = 0;
    for (uint32_t y = 0; y < N; y++)
        for (uint32_t x = 0; x < N; x++) {
            float v = adv_image_row_f32(&img, y)[4 * x];
            partial += v > 0.0f && v < 1.0f;
        }
    assert_true(partial >= 20); /* of the 77 pixels the edge crosses (39 on llvmpipe) */
    adv_image_deinit(&img);
    adv_accum_deinit(&a);
    adv_target_deinit(&frame);
    scene_deinit(&s);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glClearColor(0, 0, 0, 0);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "msaa frame");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sixteen_passes_match_coverage),
        cmocka_unit_test(test_viewport_limits_the_passes),
        cmocka_unit_test(test_multisampled_frame_is_resolved),
    };
    return cmocka_run_group_tests(tests, adv_test_gl_setup, adv_test_gl_teardown);
}
