/* Depth of field (course 4.2, 9.2) rendered: a vertical black/white edge (a white half-plane
 * x > edge) at several distances, drawn through 64 lens samples and averaged with adv_accum.
 * Along a row, the edge's 10 %-90 % width is measured by linear interpolation between pixel
 * centres (a perfect step, 0 then 1, measures 0.8 px). At the focal distance it stays a step
 * (<= 1 px). Elsewhere the width is predicted by projecting the edge through the same
 * samples on the CPU and point-sampling each pass at pixel centres as the rasteriser does;
 * the render matches that within 20 %, and the prediction matches the thin-lens blur of
 * advgl/depth_of_field.h (0.687 c for a disc of diameter c) within 20 %. */
#include "advgl_test.h"

#include <advgl/accum.h>
#include <advgl/depth_of_field.h>

#include <math.h>

enum { W = 128, H = 4, SAMPLES = 64 };

#define EDGE_PIXEL 64.3      /* where the pinhole camera sees the edge, pixels from the left */
#define DISC_10_90 0.6870488 /* 10-90 % width of an edge blurred by a unit-diameter disc */

static const adv_shader_source edge_vert = {
    "dof_edge.vert", "#version 330 core\n"
                     "layout(location = 0) in vec3 position;\n"
                     "uniform mat4 u_mvp;\n"
                     "void main() { gl_Position = u_mvp * vec4(position, 1.0); }\n"
};

static const adv_shader_source edge_frag = { "dof_edge.frag",
                                             "#version 330 core\n"
                                             "out vec4 frag;\n"
                                             "void main() { frag = vec4(1.0); }\n" };

/* 40 px per unit at the focal plane: c(d) = 2 A |d - F| / d * 40. */
static adv_dof_desc camera(void)
{
    return (adv_dof_desc){ .projection = ADV_DOF_FRUSTUM,
                           .left = -0.2,
                           .right = 0.2,
                           .bottom = -0.2 * H / W,
                           .top = 0.2 * H / W,
                           .znear = 0.5,
                           .zfar = 100,
                           .focus = 4,
                           .aperture = 0.15,
                           .width = W,
                           .height = H };
}

/* View-space x of the edge at distance d: the pinhole sees it at EDGE_PIXEL. */
static double edge_x(const adv_dof_desc* c, double d)
{
    double ndc = 2.0 * EDGE_PIXEL / W - 1.0;
    return ndc * c->right * d / c->znear;
}

/* Window x of view-space point (x, 0, -d) through one sample. */
static double project_x(const adv_dof_sample* s, double x, double d)
{
    const double p[4] = { x, 0, -d, 1 };
    double e[4] = { 0 }, clip[4] = { 0 };
    for (int r = 0; r < 4; r++)
        for (int k = 0; k < 4; k++)
            e[r] += (double)s->view[k][r] * p[k];
    for (int r = 0; r < 4; r++)
        for (int k = 0; k < 4; k++)
            clip[r] += (double)s->projection[k][r] * e[k];
    return (clip[0] / clip[3] * 0.5 + 0.5) * W;
}

/* 10 %-90 % rise of a profile that goes from 0 (left) to 1 (right); -1 if it does not. */
static double rise_width(const double* v, int n)
{
    double at[2] = { -1, -1 };
    const double levels[2] = { 0.1, 0.9 };
    for (int k = 0; k < 2; k++)
        for (int i = 0; i + 1 < n && at[k] < 0; i++)
            if (v[i] < levels[k] && v[i + 1] >= levels[k])
                at[k] = i + (levels[k] - v[i]) / (v[i + 1] - v[i]);
    return at[0] < 0 || at[1] < 0 ? -1 : at[1] - at[0];
}

typedef struct rig {
    adv_program program;
    GLint u_mvp;
    adv_target frame;
    adv_accum accum;
    adv_dof_offset lens[SAMPLES];
} rig;

static void rig_init(rig* g)
{
    assert_int_equal(
        adv_program_init(&g->program, &(adv_program_desc){ .vs = &edge_vert, .fs = &edge_frag }),
        ADV_OK);
    g->u_mvp = adv_program_uniform(&g->program, "u_mvp");
    assert_int_equal(
        adv_target_init(&g->frame,
                        &(adv_target_desc){ .width = W, .height = H, .depth = ADV_DEPTH_NONE }),
        ADV_OK);
    assert_int_equal(adv_accum_init(&g->accum, &(adv_accum_desc){ .width = W, .height = H }),
                     ADV_OK);
    assert_int_equal(adv_dof_disc_compute(g->lens, SAMPLES, SAMPLES), SAMPLES);
}

static void rig_deinit(rig* g)
{
    adv_accum_deinit(&g->accum);
    adv_target_deinit(&g->frame);
    adv_program_deinit(&g->program);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glClearColor(0, 0, 0, 0);
}

/* The half-plane x > edge_x(d) at z = -d, far wider and taller than the view. */
static void half_plane(const adv_dof_desc* c, double d, adv_gl_mesh* m)
{
    float x0 = (float)edge_x(c, d), x1 = (float)(x0 + 10 * d), y = (float)(10 * d), z = (float)-d;
    const float pos[] = { x0, -y, z, x1, -y, z, x1, y, z, x0, -y, z, x1, y, z, x0, y, z };
    assert_int_equal(
        adv_gl_mesh_init(m, &(adv_gl_mesh_desc){ .positions = pos, .vertex_count = 6 }), ADV_OK);
}

/* Render the edge at distance d through every lens sample; row H / 2 of the average into
 * gl[W], and the CPU prediction into cpu[W]. */
static void render_edge(rig* g, const adv_dof_desc* c, double d, double* gl, double* cpu)
{
    adv_gl_mesh quad = { 0 };
    half_plane(c, d, &quad);
    mat4 view = GLM_MAT4_IDENTITY_INIT;
    for (int x = 0; x < W; x++)
        cpu[x] = 0;
    for (int i = 0; i < SAMPLES; i++) {
        adv_dof_sample s;
        assert_int_equal(adv_dof_sample_compute(&s, view, g->lens[i], c), ADV_OK);
        mat4 mvp;
        glm_mat4_mul(s.projection, s.view, mvp);
        glBindFramebuffer(GL_FRAMEBUFFER, g->frame.fbo);
        glViewport(0, 0, W, H);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glUseProgram(g->program.id);
        glUniformMatrix4fv(g->u_mvp, 1, GL_FALSE, &mvp[0][0]);
        adv_gl_mesh_draw(&quad);
        glUseProgram(0);
        assert_int_equal(adv_accum_add_pass(&g->accum, g->frame.color_tex, i, SAMPLES), ADV_OK);
        /* The pass covers the pixel centres right of the projected edge. */
        double e = project_x(&s, edge_x(c, d), d);
        for (int x = 0; x < W; x++)
            cpu[x] += (x + 0.5 > e) ? 1.0 / SAMPLES : 0.0;
    }
    adv_gl_mesh_deinit(&quad);
    adv_image img = { 0 };
    assert_int_equal(adv_target_read(&g->accum.buffer, &img, ADV_PIXEL_F32), ADV_OK);
    const float* row = adv_image_row_f32(&img, H / 2);
    for (int x = 0; x < W; x++)
        gl[x] = row[4 * x];
    adv_image_deinit(&img);
}

static void test_focal_plane_sharp_blur_grows(void** state)
{
    (void)state;
    rig g;
    rig_init(&g);
    adv_dof_desc c = camera();
    static const double distances[] = { 4, 2, 2.5, 8, 16 };
    double widths[5];
    for (int k = 0; k < 5; k++) {
        double d = distances[k], gl[W], cpu[W], coc;
        render_edge(&g, &c, d, gl, cpu);
        assert_int_equal(adv_dof_coc_pixels(&c, d, &coc), ADV_OK);
        double measured = rise_width(gl, W), predicted = rise_width(cpu, W);
        double max_diff = 0;
        for (int x = 0; x < W; x++)
            max_diff = fmax(max_diff, fabs(gl[x] - cpu[x]));
        print_message("d %5.2f: coc %.3f px, 10-90 width rendered %.3f, predicted %.3f "
                      "(disc %.3f), max |gl - cpu| %.4f\n",
                      d, coc, measured, predicted, DISC_10_90 * coc, max_diff);
        assert_true(measured > 0 && predicted > 0);
        widths[k] = measured;
        if (d == c.focus) {
            assert_true(coc == 0.0);
            assert_true(measured <= 1.0); /* a step: 0.8 px */
            continue;
        }
        assert_true(fabs(measured / predicted - 1) <= 0.2);
        assert_true(fabs(predicted / (DISC_10_90 * coc) - 1) <= 0.2);
        assert_true(max_diff <= 2.5 / SAMPLES); /* a sample or two on a pixel centre */
    }
    /* 2 blurs more than 2.5 (c = 12 and 7.2 px), 16 more than 8 (9 and 6 px). */
    assert_true(widths[1] > widths[2] && widths[4] > widths[3]);
    assert_true(widths[2] > 2 * widths[0]);
    rig_deinit(&g);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "depth of field");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_focal_plane_sharp_blur_grows),
    };
    return cmocka_run_group_tests(tests, adv_test_gl_setup, adv_test_gl_teardown);
}
