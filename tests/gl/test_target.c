/* Render targets: exact clears in every format, readback row order, MSAA resolve, size
 * validation, binding restoration, limits; sRGB targets encode linear writes by the sRGB
 * formula (computed here in double precision) and copy out as stored. */
#include "advgl_test.h"

#include <advgl/gl.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const adv_shader_source flat_vert = {
    "flat.vert", "#version 330 core\n"
                 "layout(location = 0) in vec3 position;\n"
                 "void main() { gl_Position = vec4(position, 1.0); }\n"
};

static const adv_shader_source flat_frag = { "flat.frag", "#version 330 core\n"
                                                          "out vec4 frag;\n"
                                                          "void main() { frag = vec4(1.0); }\n" };

/* Clear a w x h target of `format` to `color` and read it back as `type`. */
static void clear_and_read(adv_color_format format, int samples, const float color[4],
                           adv_pixel_type type, adv_image* img)
{
    adv_target t = { 0 };
    assert_int_equal(
        adv_target_init(
            &t,
            &(adv_target_desc){ .width = 13, .height = 7, .color = format, .samples = samples }),
        ADV_OK);
    adv_target_bind(&t);
    glClearColor(color[0], color[1], color[2], color[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    assert_int_equal(adv_target_read(&t, img, type), ADV_OK);
    assert_int_equal(img->width, 13);
    assert_int_equal(img->height, 7);
    assert_int_equal(img->channels, 4);
    assert_int_equal(img->type, type);
    adv_target_deinit(&t);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glClearColor(0, 0, 0, 0);
}

static void assert_all_u8(const adv_image* img, const uint8_t want[4])
{
    for (uint32_t y = 0; y < img->height; y++)
        for (uint32_t x = 0; x < img->width; x++)
            assert_memory_equal(adv_image_row_u8(img, y) + 4 * x, want, 4);
}

static void assert_all_f32(const adv_image* img, const float want[4])
{
    for (uint32_t y = 0; y < img->height; y++)
        for (uint32_t x = 0; x < img->width; x++)
            for (int c = 0; c < 4; c++)
                assert_true(adv_image_row_f32(img, y)[4 * x + c] == want[c]);
}

static void test_clear_rgba8_exact(void** state)
{
    (void)state;
    const float color[4] = { 0.2f, 0.4f, 0.6f, 0.8f };
    const uint8_t want[4] = { 51, 102, 153, 204 };
    adv_image img = { 0 };
    clear_and_read(ADV_COLOR_RGBA8, 0, color, ADV_PIXEL_U8, &img);
    assert_all_u8(&img, want);
    adv_image_deinit(&img);
    /* The same target read as floats gives k/255. */
    clear_and_read(ADV_COLOR_RGBA8, 0, color, ADV_PIXEL_F32, &img);
    const float want_f[4] = { 51 / 255.0f, 102 / 255.0f, 153 / 255.0f, 204 / 255.0f };
    for (int c = 0; c < 4; c++)
        assert_float_equal(adv_image_row_f32(&img, 3)[4 * 5 + c], want_f[c], 1e-6);
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "rgba8");
}

static void test_clear_rgba16f_exact(void** state)
{
    (void)state;
    /* Half floats hold these exactly, negative and beyond 1 included. */
    const float color[4] = { 0.5f, -0.25f, 2.0f, 1024.0f };
    adv_image img = { 0 };
    clear_and_read(ADV_COLOR_RGBA16F, 0, color, ADV_PIXEL_F32, &img);
    assert_all_f32(&img, color);
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "rgba16f");
}

static void test_clear_rgba32f_exact(void** state)
{
    (void)state;
    const float color[4] = { -3.5f, 0.1f, 1048576.0f, 7.25f };
    adv_image img = { 0 };
    clear_and_read(ADV_COLOR_RGBA32F, 0, color, ADV_PIXEL_F32, &img);
    assert_all_f32(&img, color);
    adv_image_deinit(&img);
    /* Asked for bytes, a float target is clamped to 0..255. */
    clear_and_read(ADV_COLOR_RGBA32F, 0, color, ADV_PIXEL_U8, &img);
    /* 0.1 * 255 = 25.5: either neighbour is a correct rounding. */
    const uint8_t* px = adv_image_row_u8(&img, 6) + 4 * 12;
    assert_int_equal(px[0], 0);
    assert_true(px[1] == 25 || px[1] == 26);
    assert_int_equal(px[2], 255);
    assert_int_equal(px[3], 255);
    assert_true(adv_image_is_uniform(&img));
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "rgba32f");
}

static void test_clear_msaa_resolves_exact(void** state)
{
    (void)state;
    const float color[4] = { -3.5f, 0.1f, 1048576.0f, 7.25f };
    adv_image img = { 0 };
    clear_and_read(ADV_COLOR_RGBA32F, 4, color, ADV_PIXEL_F32, &img);
    assert_all_f32(&img, color);
    adv_image_deinit(&img);
    const float color8[4] = { 0.2f, 0.4f, 0.6f, 0.8f };
    const uint8_t want[4] = { 51, 102, 153, 204 };
    clear_and_read(ADV_COLOR_RGBA8, 4, color8, ADV_PIXEL_U8, &img);
    assert_all_u8(&img, want);
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "msaa clear");
}

static void test_readback_top_row_first(void** state)
{
    (void)state;
    adv_target t = { 0 };
    assert_int_equal(adv_target_init(&t, &(adv_target_desc){ .width = 8, .height = 6 }), ADV_OK);
    adv_target_bind(&t);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    /* GL's y grows upwards: rows 3..5 of the framebuffer are the top half of the picture. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 3, 8, 3);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    adv_image img = { 0 };
    assert_int_equal(adv_target_read(&t, &img, ADV_PIXEL_U8), ADV_OK);
    for (uint32_t y = 0; y < 6; y++)
        for (uint32_t x = 0; x < 8; x++)
            assert_int_equal(adv_image_row_u8(&img, y)[4 * x], y < 3 ? 255 : 0);
    adv_image_deinit(&img);

    /* A sub-rectangle: GL rows 2..3 are image rows 0 (GL row 3, white) and 1 (GL row 2). */
    assert_int_equal(adv_gl_read_pixels(&img, t.fbo, 2, 2, 4, 2, ADV_PIXEL_U8), ADV_OK);
    assert_int_equal(img.width, 4);
    assert_int_equal(adv_image_row_u8(&img, 0)[0], 255);
    assert_int_equal(adv_image_row_u8(&img, 1)[0], 0);
    adv_image_deinit(&img);
    GLint read_fbo = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fbo);
    assert_int_equal(read_fbo, t.fbo);

    /* The default framebuffer of a headless context is incomplete: an error, logged. */
    if (adv_context_window(adv_test_ctx()) == NULL) {
        adv_test_log_clear();
        assert_int_equal(adv_gl_read_pixels(&img, 0, 0, 0, 1, 1, ADV_PIXEL_U8), ADV_ERR_GL);
        assert_true(adv_test_log_contains("GL_FRAMEBUFFER_UNDEFINED"));
        assert_null(img.pixels);
    }
    adv_target_deinit(&t);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "row order");
}

/* A white triangle with two slanted edges on black; returns the number of pixels strictly
 * between 0 and 255 and the covered area in pixels (sum of red / 255). */
static void draw_slanted(int samples, int* partial, double* area)
{
    enum { N = 32 };
    adv_target t = { 0 };
    assert_int_equal(
        adv_target_init(&t, &(adv_target_desc){ .width = N, .height = N, .samples = samples }),
        ADV_OK);
    adv_program p = { 0 };
    assert_int_equal(
        adv_program_init(&p, &(adv_program_desc){ .vs = &flat_vert, .fs = &flat_frag }), ADV_OK);
    const float pos[] = { -1.0f, -1.0f, 0.0f, 1.0f, -1.0f, 0.0f, -1.0f, 0.7f, 0.0f };
    adv_gl_mesh m = { 0 };
    assert_int_equal(
        adv_gl_mesh_init(&m, &(adv_gl_mesh_desc){ .positions = pos, .vertex_count = 3 }), ADV_OK);
    adv_target_bind(&t);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glUseProgram(p.id);
    adv_gl_mesh_draw(&m);
    glUseProgram(0);
    adv_image img = { 0 };
    assert_int_equal(adv_target_read(&t, &img, ADV_PIXEL_U8), ADV_OK);
    *partial = 0;
    *area = 0;
    for (uint32_t y = 0; y < N; y++) {
        for (uint32_t x = 0; x < N; x++) {
            uint8_t v = adv_image_row_u8(&img, y)[4 * x];
            *partial += v > 0 && v < 255;
            *area += v / 255.0;
        }
    }
    adv_image_deinit(&img);
    adv_gl_mesh_deinit(&m);
    adv_program_deinit(&p);
    adv_target_deinit(&t);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

static void test_msaa_edges_have_partial_coverage(void** state)
{
    (void)state;
    /* Exact area: half of 32 x (0.85 * 32) pixels. */
    const double exact = 0.5 * 32 * 0.85 * 32;
    int partial = 0;
    double area = 0;
    draw_slanted(0, &partial, &area);
    assert_int_equal(partial, 0);
    assert_true(area > exact - 32 && area < exact + 32);
    draw_slanted(4, &partial, &area);
    print_message("4x MSAA: %d partially covered pixels, area %.2f (exact %.2f)\n", partial, area,
                  exact);
    assert_true(partial >= 20); /* the hypotenuse crosses about 32 pixels */
    assert_true(area > exact - 4 && area < exact + 4);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "msaa edges");
}

static void test_depth_only_and_no_depth(void** state)
{
    (void)state;
    adv_target t = { 0 };
    assert_int_equal(
        adv_target_init(&t,
                        &(adv_target_desc){ .width = 16, .height = 16, .color = ADV_COLOR_NONE }),
        ADV_OK);
    assert_int_equal(t.color_tex, 0);
    assert_int_not_equal(t.depth_tex, 0);
    adv_target_bind(&t);
    glClear(GL_DEPTH_BUFFER_BIT);
    adv_image img = { 0 };
    adv_test_log_clear();
    assert_int_equal(adv_target_read(&t, &img, ADV_PIXEL_U8), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("no colour buffer"));
    adv_target_deinit(&t);

    assert_int_equal(
        adv_target_init(
            &t,
            &(adv_target_desc){ .width = 16, .height = 16, .depth = ADV_DEPTH_NONE, .samples = 4 }),
        ADV_OK);
    assert_int_equal(t.depth_tex, 0);
    assert_int_equal(t.msaa_depth_rb, 0);
    assert_int_not_equal(t.msaa_fbo, 0);
    assert_int_equal(adv_target_draw_fbo(&t), t.msaa_fbo);
    adv_target_deinit(&t);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "depth only");
}

static void test_invalid_sizes_and_samples(void** state)
{
    (void)state;
    adv_gl_limits lim;
    adv_gl_limits_query(&lim);
    adv_target t = { 0 };
    adv_test_log_clear();
    assert_int_equal(adv_target_init(&t, &(adv_target_desc){ .width = 0, .height = 4 }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_int_equal(
        adv_target_init(&t,
                        &(adv_target_desc){ .width = 4, .height = lim.max_renderbuffer_size + 1 }),
        ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("GL_MAX_RENDERBUFFER_SIZE"));
    assert_int_equal(
        adv_target_init(
            &t, &(adv_target_desc){ .width = 4, .height = 4, .samples = lim.max_samples + 1 }),
        ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("GL_MAX_SAMPLES"));
    assert_int_equal(adv_target_init(&t, &(adv_target_desc){ .width = 4,
                                                             .height = 4,
                                                             .color = ADV_COLOR_NONE,
                                                             .depth = ADV_DEPTH_NONE }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_int_equal(t.fbo, 0);
    adv_target_deinit(&t); /* safe on a failed init */
    adv_test_assert_no_gl_errors(adv_test_ctx(), "invalid sizes");
}

static void test_init_restores_bindings(void** state)
{
    (void)state;
    adv_target outer = { 0 };
    assert_int_equal(adv_target_init(&outer, &(adv_target_desc){ .width = 4, .height = 4 }),
                     ADV_OK);
    GLuint tex = 0, rb = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glBindFramebuffer(GL_FRAMEBUFFER, outer.fbo);

    adv_target t = { 0 };
    assert_int_equal(adv_target_init(&t, &(adv_target_desc){ .width = 8,
                                                             .height = 8,
                                                             .color = ADV_COLOR_RGBA16F,
                                                             .samples = 4 }),
                     ADV_OK);
    GLint b = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &b);
    assert_int_equal(b, tex);
    glGetIntegerv(GL_RENDERBUFFER_BINDING, &b);
    assert_int_equal(b, rb);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &b);
    assert_int_equal(b, outer.fbo);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &b);
    assert_int_equal(b, outer.fbo);

    /* bind sets the viewport; resolve leaves t.fbo bound. */
    adv_target_bind(&t);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    assert_int_equal(vp[2], 8);
    assert_int_equal(vp[3], 8);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &b);
    assert_int_equal(b, t.msaa_fbo);
    glEnable(GL_SCISSOR_TEST);
    adv_target_resolve(&t);
    assert_true(glIsEnabled(GL_SCISSOR_TEST)); /* restored */
    glDisable(GL_SCISSOR_TEST);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &b);
    assert_int_equal(b, t.fbo);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &b);
    assert_int_equal(b, t.fbo);

    adv_target_deinit(&t);
    adv_target_deinit(&outer);
    glDeleteTextures(1, &tex);
    glDeleteRenderbuffers(1, &rb);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    adv_target zero = { 0 };
    adv_target_deinit(&zero);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "bindings");
}

static void test_read_restores_pack_state(void** state)
{
    (void)state;
    adv_target t = { 0 };
    assert_int_equal(adv_target_init(&t, &(adv_target_desc){ .width = 3, .height = 3 }), ADV_OK);
    GLuint pbo = 0;
    glGenBuffers(1, &pbo);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, pbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glPixelStorei(GL_PACK_ROW_LENGTH, 17);
    adv_target_bind(&t);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    adv_image img = { 0 };
    assert_int_equal(adv_target_read(&t, &img, ADV_PIXEL_U8), ADV_OK);
    assert_int_equal(adv_image_row_u8(&img, 2)[4 * 2 + 1], 255);
    adv_image_deinit(&img);
    GLint v = 0;
    glGetIntegerv(GL_PACK_ALIGNMENT, &v);
    assert_int_equal(v, 8);
    glGetIntegerv(GL_PACK_ROW_LENGTH, &v);
    assert_int_equal(v, 17);
    glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &v);
    assert_int_equal(v, pbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    glDeleteBuffers(1, &pbo);
    adv_target_deinit(&t);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glClearColor(0, 0, 0, 0);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "pack state");
}

static void test_limits(void** state)
{
    (void)state;
    GLint fbo_before = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo_before);
    adv_gl_limits lim;
    adv_gl_limits_query(&lim);
    GLint fbo_after = -1;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo_after);
    assert_int_equal(fbo_before, fbo_after);
    assert_int_equal(lim.depth_bits, 24);
    assert_int_equal(lim.stencil_bits, 8);
    assert_true(lim.max_texture_size >= 1024); /* GL 3.3 minimum */
    assert_true(lim.max_renderbuffer_size >= 1024);
    assert_true(lim.max_3d_texture_size >= 256);
    assert_true(lim.max_cube_map_size >= 1024);
    assert_true(lim.max_samples >= 4);
    assert_true(lim.max_clip_distances >= 8);
    assert_true(lim.max_color_attachments >= 8);
    assert_true(lim.max_texture_units >= 48);
    assert_true(lim.max_viewport[0] >= lim.max_renderbuffer_size);
    assert_true(lim.line_width[0] <= 1.0f && lim.line_width[1] >= 1.0f);
    assert_true(lim.point_size[1] >= 1.0f);
    assert_true(lim.max_anisotropy >= 1.0f);
    if (epoxy_has_gl_extension("GL_EXT_texture_filter_anisotropic"))
        assert_true(lim.max_anisotropy >= 2.0f);
    print_message("max texture %d, samples %d, anisotropy %g, lines %g..%g\n", lim.max_texture_size,
                  lim.max_samples, (double)lim.max_anisotropy, (double)lim.line_width[0],
                  (double)lim.line_width[1]);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "limits");
}

static void test_enum_names(void** state)
{
    (void)state;
    assert_string_equal(adv_gl_enum_name(GL_INVALID_ENUM), "GL_INVALID_ENUM");
    assert_string_equal(adv_gl_enum_name(GL_OUT_OF_MEMORY), "GL_OUT_OF_MEMORY");
    assert_string_equal(adv_gl_enum_name(GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT),
                        "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT");
    assert_string_equal(adv_gl_enum_name(GL_FRAMEBUFFER_UNSUPPORTED), "GL_FRAMEBUFFER_UNSUPPORTED");
    assert_string_equal(adv_gl_enum_name(0x1234), "GL enum 0x1234");
}

/* ---- sRGB ---------------------------------------------------------------------------------- */

/* Column x of a 256-wide target gets the linear value x / 255 in R, G, B and A. */
static const adv_shader_source ramp_frag = {
    "ramp.frag", "#version 330 core\n"
                 "out vec4 frag;\n"
                 "void main() { frag = vec4(floor(gl_FragCoord.x) / 255.0); }\n"
};

/* The sRGB encoding of a linear value (IEC 61966-2-1), in double precision. */
static double srgb_encode(double v)
{
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

/* Draw the ramp into a 256 x 2 target (srgb or not) through adv_target_bind; read it. */
static void draw_ramp(bool srgb, adv_image* img)
{
    adv_target t = { 0 };
    assert_int_equal(
        adv_target_init(&t, &(adv_target_desc){ .width = 256, .height = 2, .srgb = srgb }), ADV_OK);
    assert_true(t.srgb == srgb);
    adv_program p = { 0 };
    assert_int_equal(adv_program_init(&p, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                               .fs = &ramp_frag }),
                     ADV_OK);
    adv_fullscreen fs = { 0 };
    assert_int_equal(adv_fullscreen_init(&fs), ADV_OK);
    adv_target_bind(&t);
    assert_true(glIsEnabled(GL_FRAMEBUFFER_SRGB) == srgb); /* bind switches the encoding */
    glUseProgram(p.id);
    adv_fullscreen_draw(&fs);
    glUseProgram(0);
    assert_int_equal(adv_target_read(&t, img, ADV_PIXEL_U8), ADV_OK);
    adv_fullscreen_deinit(&fs);
    adv_program_deinit(&p);
    adv_target_deinit(&t);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDisable(GL_FRAMEBUFFER_SRGB);
}

/* Values of the ramp whose stored R, G and B are within 1 of round(255 * encode(x / 255)),
 * and whose alpha is x itself (alpha is never encoded). */
static int count_encoded(const adv_image* img)
{
    int good = 0;
    for (uint32_t x = 0; x < 256; x++) {
        const uint8_t* px = adv_image_row_u8(img, 1) + 4 * x;
        double want = 255.0 * srgb_encode(x / 255.0);
        bool ok = px[3] == x;
        for (int c = 0; c < 3; c++)
            ok = ok && fabs(px[c] - want) <= 1.0;
        good += ok;
    }
    return good;
}

static void test_srgb_target_encodes_writes(void** state)
{
    (void)state;
    adv_image enc = { 0 }, lin = { 0 };
    draw_ramp(true, &enc);
    draw_ramp(false, &lin);
    int max_error = 0;
    for (uint32_t x = 0; x < 256; x++) {
        int want = (int)lround(255.0 * srgb_encode(x / 255.0));
        int err = abs(adv_image_row_u8(&enc, 0)[4 * x] - want);
        max_error = err > max_error ? err : max_error;
    }
    print_message("sRGB target: stored bytes within %d of the double-precision encoding\n",
                  max_error);
    assert_int_equal(count_encoded(&enc), 256);
    /* The control: a linear target stores x itself, far from the encoding for most x. */
    int linear_match = count_encoded(&lin);
    print_message("linear target: %d of 256 values pass as encoded\n", linear_match);
    assert_true(linear_match < 32);
    for (uint32_t x = 0; x < 256; x++)
        assert_int_equal(adv_image_row_u8(&lin, 0)[4 * x], x);
    adv_image_deinit(&enc);
    adv_image_deinit(&lin);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "srgb ramp");
}

static void test_srgb_blit_copies_stored_bytes(void** state)
{
    (void)state;
    adv_target src = { 0 }, dst = { 0 };
    assert_int_equal(
        adv_target_init(&src, &(adv_target_desc){ .width = 9, .height = 5, .srgb = true }), ADV_OK);
    assert_int_equal(adv_target_init(&dst, &(adv_target_desc){ .width = 9, .height = 5 }), ADV_OK);
    adv_target_bind(&src); /* encodes: the clear colour 0.2 is stored as encode(0.2) */
    glClearColor(0.2f, 0.5f, 0.8f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 1, 1);
    adv_target_blit(dst.fbo, &src);
    /* The copy ran unscissored and unconverted; both switches are back on, dst is bound. */
    assert_true(glIsEnabled(GL_SCISSOR_TEST));
    assert_true(glIsEnabled(GL_FRAMEBUFFER_SRGB));
    GLint draw = 0, read = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
    assert_int_equal(draw, dst.fbo);
    assert_int_equal(read, dst.fbo);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_FRAMEBUFFER_SRGB);
    adv_image a = { 0 }, b = { 0 };
    assert_int_equal(adv_target_read(&src, &a, ADV_PIXEL_U8), ADV_OK);
    assert_int_equal(adv_target_read(&dst, &b, ADV_PIXEL_U8), ADV_OK);
    assert_memory_equal(a.pixels, b.pixels, 9 * 5 * 4);
    const uint8_t* px = adv_image_row_u8(&b, 0);
    assert_true(fabs(px[0] - 255.0 * srgb_encode(0.2)) <= 1.0); /* 124, not 51 */
    adv_image_deinit(&a);
    adv_image_deinit(&b);
    adv_target_deinit(&src);
    adv_target_deinit(&dst);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "srgb blit");
}

static void test_srgb_needs_rgba8(void** state)
{
    (void)state;
    adv_target t = { 0 };
    adv_test_log_clear();
    assert_int_equal(adv_target_init(&t, &(adv_target_desc){ .width = 4,
                                                             .height = 4,
                                                             .color = ADV_COLOR_RGBA16F,
                                                             .srgb = true }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("srgb needs colour RGBA8, not RGBA16F"));
    assert_int_equal(t.fbo, 0);
    adv_test_log_clear();
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_clear_rgba8_exact),
        cmocka_unit_test(test_clear_rgba16f_exact),
        cmocka_unit_test(test_clear_rgba32f_exact),
        cmocka_unit_test(test_clear_msaa_resolves_exact),
        cmocka_unit_test(test_readback_top_row_first),
        cmocka_unit_test(test_msaa_edges_have_partial_coverage),
        cmocka_unit_test(test_depth_only_and_no_depth),
        cmocka_unit_test(test_invalid_sizes_and_samples),
        cmocka_unit_test(test_init_restores_bindings),
        cmocka_unit_test(test_read_restores_pack_state),
        cmocka_unit_test(test_limits),
        cmocka_unit_test(test_enum_names),
        cmocka_unit_test(test_srgb_target_encodes_writes),
        cmocka_unit_test(test_srgb_blit_copies_stored_bytes),
        cmocka_unit_test(test_srgb_needs_rgba8),
    };
    return cmocka_run_group_tests(tests, adv_test_gl_setup, adv_test_gl_teardown);
}
