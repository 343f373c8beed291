/* Textures from images: 2D, 1D, 3D and cube uploads read back exactly through a sampling
 * pass, whatever unpack state the caller left; grey images act as GL 1.x luminance; shape
 * mismatches are reported; sRGB texels sample to the linear values of the sRGB formula
 * (computed here in double precision); filters are read and set on the texture itself. */
#include "advgl_test.h"

#include <advgl/gl.h>
#include <advgl/texture.h>

#include <math.h>
#include <string.h>

/* Draw the full-screen triangle sampling `sampler` at each pixel's centre (target pixels map
 * 1:1 onto texels), then read the target back. */
static const adv_shader_source sample_frag = {
    "sample.frag",
    "#version 330 core\n"
    "in vec2 uv;\n"
    "out vec4 frag;\n"
    "#if defined(T1D)\n uniform sampler1D tex; vec4 fetch() { return texture(tex, uv.x); }\n"
    "#elif defined(T3D)\n uniform sampler3D tex; uniform float layer;\n"
    " vec4 fetch() { return texture(tex, vec3(uv, layer)); }\n"
    "#elif defined(TCUBE)\n uniform samplerCube tex;\n"
    " vec4 fetch() { return texture(tex, vec3(1.0, -(uv.y * 2.0 - 1.0), -(uv.x * 2.0 - 1.0))); }\n"
    "#else\n uniform sampler2D tex; vec4 fetch() { return texture(tex, uv); }\n#endif\n"
    "void main() { frag = fetch(); }\n"
};

static void render_as(GLenum target, const adv_texture* t, int w, int h, float layer,
                      adv_color_format format, adv_pixel_type type, adv_image* out)
{
    const char* defines = target == GL_TEXTURE_1D         ? "#define T1D\n"
                          : target == GL_TEXTURE_3D       ? "#define T3D\n"
                          : target == GL_TEXTURE_CUBE_MAP ? "#define TCUBE\n"
                                                          : "";
    adv_program p = { 0 };
    assert_int_equal(adv_program_init(&p, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                               .fs = &sample_frag,
                                                               .defines = defines }),
                     ADV_OK);
    adv_target rt = { 0 };
    assert_int_equal(adv_target_init(&rt, &(adv_target_desc){ .width = w,
                                                              .height = h,
                                                              .color = format,
                                                              .depth = ADV_DEPTH_NONE }),
                     ADV_OK);
    adv_fullscreen fs = { 0 };
    assert_int_equal(adv_fullscreen_init(&fs), ADV_OK);
    adv_target_bind(&rt);
    glUseProgram(p.id);
    glUniform1i(adv_program_uniform(&p, "tex"), 0);
    if (target == GL_TEXTURE_3D)
        glUniform1f(adv_program_uniform(&p, "layer"), layer);
    glBindTexture(target, t->id);
    adv_fullscreen_draw(&fs);
    glBindTexture(target, 0);
    glUseProgram(0);
    assert_int_equal(adv_target_read(&rt, out, type), ADV_OK);
    adv_fullscreen_deinit(&fs);
    adv_target_deinit(&rt);
    adv_program_deinit(&p);
}

static void render(GLenum target, const adv_texture* t, int w, int h, float layer, adv_image* out)
{
    render_as(target, t, w, h, layer, ADV_COLOR_RGBA8, ADV_PIXEL_U8, out);
}

/* A w x h RGBA8 image with distinct texels (row-major counter in r, g = row, b = column). */
static void make_image(adv_image* img, uint32_t w, uint32_t h, uint32_t channels, int salt)
{
    assert_int_equal(adv_image_init(img, w, h, channels, ADV_PIXEL_U8, NULL), ADV_OK);
    for (uint32_t y = 0; y < h; y++)
        for (uint32_t x = 0; x < w; x++)
            for (uint32_t c = 0; c < channels; c++)
                adv_image_row_u8(img, y)[x * channels + c] =
                    (uint8_t)(17 * (y * w + x) + 60 * c + 31 * salt + 5);
}

static void test_2d_exact(void** st)
{
    (void)st;
    adv_image img = { 0 }, out = { 0 };
    make_image(&img, 8, 4, 4, 0);
    adv_texture t = { 0 };
    assert_int_equal(adv_texture_init(&t, &img, &(adv_texture_desc){ .nearest = true }), ADV_OK);
    assert_int_equal(t.width, 8);
    render(GL_TEXTURE_2D, &t, 8, 4, 0, &out);
    /* The image's top row is uploaded first, i.e. at t = 0, which the readback (top row
     * first) shows at the bottom: rows come back reversed. */
    for (uint32_t y = 0; y < 4; y++)
        assert_memory_equal(adv_image_row_u8(&out, y), adv_image_row_u8(&img, 3 - y), 8 * 4);
    adv_texture_deinit(&t);
    assert_int_equal(t.id, 0);
    adv_image_deinit(&img);
    adv_image_deinit(&out);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "2d");
}

/* Whatever unpack state the caller left (row length, skips, alignment 8, a bound unpack
 * buffer), the upload reads the image tightly packed from client memory, and the caller gets
 * the state back. */
static void test_upload_ignores_callers_unpack_state(void** st)
{
    (void)st;
    adv_image img = { 0 }, out = { 0 };
    make_image(&img, 5, 3, 3, 1); /* RGB rows of 15 bytes: alignment would matter */
    GLuint pbo = 0;
    glGenBuffers(1, &pbo);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, pbo);
    glBufferData(GL_PIXEL_UNPACK_BUFFER, 4096, NULL, GL_STATIC_DRAW);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 7);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    adv_texture t = { 0 };
    assert_int_equal(adv_texture_init(&t, &img, &(adv_texture_desc){ .nearest = true }), ADV_OK);
    GLint v[5];
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &v[0]);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &v[1]);
    glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &v[2]);
    glGetIntegerv(GL_UNPACK_SKIP_ROWS, &v[3]);
    glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &v[4]);
    assert_int_equal(v[0], 8);
    assert_int_equal(v[1], 7);
    assert_int_equal(v[2], 2);
    assert_int_equal(v[3], 1);
    assert_int_equal(v[4], (GLint)pbo);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glDeleteBuffers(1, &pbo);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    render(GL_TEXTURE_2D, &t, 5, 3, 0, &out);
    for (uint32_t y = 0; y < 3; y++)
        for (uint32_t x = 0; x < 5; x++)
            for (uint32_t c = 0; c < 3; c++)
                assert_int_equal(adv_image_row_u8(&out, y)[4 * x + c],
                                 adv_image_row_u8(&img, 2 - y)[3 * x + c]);
    adv_texture_deinit(&t);
    adv_image_deinit(&img);
    adv_image_deinit(&out);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "unpack state");
}

static void test_grey_is_luminance(void** st)
{
    (void)st;
    adv_image img = { 0 }, out = { 0 };
    make_image(&img, 4, 4, 1, 1);
    adv_texture t = { 0 };
    assert_int_equal(adv_texture_init(&t, &img, &(adv_texture_desc){ .nearest = true }), ADV_OK);
    render(GL_TEXTURE_2D, &t, 4, 4, 0, &out);
    for (uint32_t y = 0; y < 4; y++)
        for (uint32_t x = 0; x < 4; x++) {
            const uint8_t* px = adv_image_row_u8(&out, y) + 4 * x;
            uint8_t v = adv_image_row_u8(&img, 3 - y)[x];
            assert_int_equal(px[0], v);
            assert_int_equal(px[1], v);
            assert_int_equal(px[2], v);
            assert_int_equal(px[3], 255);
        }
    adv_texture_deinit(&t);
    adv_image_deinit(&img);
    adv_image_deinit(&out);
}

static void test_1d_and_3d(void** st)
{
    (void)st;
    adv_image row = { 0 }, out = { 0 }, slices[3] = { { 0 } };
    make_image(&row, 16, 1, 4, 2);
    adv_texture t1 = { 0 }, t3 = { 0 };
    assert_int_equal(
        adv_texture_init(&t1, &row,
                         &(adv_texture_desc){ .target = GL_TEXTURE_1D, .nearest = true }),
        ADV_OK);
    render(GL_TEXTURE_1D, &t1, 16, 1, 0, &out);
    assert_memory_equal(adv_image_row_u8(&out, 0), adv_image_row_u8(&row, 0), 16 * 4);
    adv_image_deinit(&out);
    for (int z = 0; z < 3; z++)
        make_image(&slices[z], 4, 4, 4, 3 + z);
    assert_int_equal(
        adv_texture_init(
            &t3, slices,
            &(adv_texture_desc){ .target = GL_TEXTURE_3D, .layer_count = 3, .nearest = true }),
        ADV_OK);
    assert_int_equal(t3.depth, 3);
    render(GL_TEXTURE_3D, &t3, 4, 4, (1 + 0.5f) / 3, &out); /* centre of slice 1 */
    for (uint32_t y = 0; y < 4; y++)
        assert_memory_equal(adv_image_row_u8(&out, y), adv_image_row_u8(&slices[1], 3 - y), 16);
    adv_image_deinit(&out);
    adv_texture_deinit(&t1);
    adv_texture_deinit(&t3);
    adv_image_deinit(&row);
    for (int z = 0; z < 3; z++)
        adv_image_deinit(&slices[z]);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "1d/3d");
}

static void test_cube_face(void** st)
{
    (void)st;
    adv_image faces[6] = { { 0 } }, out = { 0 };
    for (int f = 0; f < 6; f++)
        make_image(&faces[f], 4, 4, 4, 10 * f);
    adv_texture t = { 0 };
    assert_int_equal(adv_texture_init(&t, faces,
                                      &(adv_texture_desc){ .target = GL_TEXTURE_CUBE_MAP,
                                                           .layer_count = 6,
                                                           .nearest = true }),
                     ADV_OK);
    /* The shader looks along +x, so every pixel comes from face 0 (+x) and none from the
     * others: each output texel is one of face 0's texels. */
    render(GL_TEXTURE_CUBE_MAP, &t, 4, 4, 0, &out);
    for (uint32_t y = 0; y < 4; y++)
        for (uint32_t x = 0; x < 4; x++) {
            const uint8_t* px = adv_image_row_u8(&out, y) + 4 * x;
            bool found = false;
            for (uint32_t v = 0; v < 4 && !found; v++)
                for (uint32_t u = 0; u < 4 && !found; u++)
                    found = memcmp(px, adv_image_row_u8(&faces[0], v) + 4 * u, 4) == 0;
            assert_true(found);
        }
    adv_texture_deinit(&t);
    for (int f = 0; f < 6; f++)
        adv_image_deinit(&faces[f]);
    adv_image_deinit(&out);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "cube");
}

static void test_mismatch_reported(void** st)
{
    (void)st;
    adv_image a[2] = { { 0 } };
    make_image(&a[0], 4, 4, 4, 0);
    make_image(&a[1], 4, 2, 4, 0);
    adv_texture t = { 0 };
    adv_test_log_clear();
    assert_int_equal(
        adv_texture_init(
            &t, a,
            &(adv_texture_desc){ .target = GL_TEXTURE_3D, .layer_count = 2, .label = "slices" }),
        ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("slices: image 1 differs"));
    assert_int_equal(t.id, 0);
    assert_int_equal(adv_texture_init(&t, a, &(adv_texture_desc){ .target = GL_TEXTURE_1D }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("height 1"));
    adv_image_deinit(&a[0]);
    adv_image_deinit(&a[1]);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "mismatch");
}

/* ---- sRGB ---------------------------------------------------------------------------------- */

/* The sRGB decoding of an encoded value (IEC 61966-2-1), in double precision. */
static double srgb_decode(double c)
{
    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

/* Every byte value k in every colour channel (channel c of texel x is (x + 85 c) mod 256) and
 * in alpha (k = x), sampled 1:1 into an RGBA32F target; the largest error against the
 * double-precision decoding (alpha: against k / 255), and how many colour samples miss it by
 * more than `tolerance`. */
static void sample_ramp(uint32_t channels, bool srgb, double tolerance, double* max_error,
                        int* misses)
{
    adv_image img = { 0 }, out = { 0 };
    assert_int_equal(adv_image_init(&img, 256, 1, channels, ADV_PIXEL_U8, NULL), ADV_OK);
    for (uint32_t x = 0; x < 256; x++)
        for (uint32_t c = 0; c < channels; c++)
            adv_image_row_u8(&img, 0)[channels * x + c] =
                (uint8_t)(c == 3 ? x : (x + 85 * c) % 256);
    adv_texture t = { 0 };
    assert_int_equal(
        adv_texture_init(&t, &img, &(adv_texture_desc){ .nearest = true, .srgb = srgb }), ADV_OK);
    render_as(GL_TEXTURE_2D, &t, 256, 1, 0, ADV_COLOR_RGBA32F, ADV_PIXEL_F32, &out);
    *max_error = 0;
    *misses = 0;
    for (uint32_t x = 0; x < 256; x++) {
        const float* px = adv_image_row_f32(&out, 0) + 4 * x;
        for (uint32_t c = 0; c < 3; c++) {
            double e = fabs(px[c] - srgb_decode(((x + 85 * c) % 256) / 255.0));
            *max_error = e > *max_error ? e : *max_error;
            *misses += e > tolerance;
        }
        if (channels == 4) /* alpha is linear either way */
            assert_true(fabs(px[3] - x / 255.0) < 1e-6);
    }
    adv_texture_deinit(&t);
    adv_image_deinit(&img);
    adv_image_deinit(&out);
}

static void test_srgb_samples_decoded(void** st)
{
    (void)st;
    const double tolerance = 0.5 / 255; /* half a step of an 8-bit linear value */
    for (uint32_t channels = 3; channels <= 4; channels++) {
        double err = 0;
        int misses = 0;
        sample_ramp(channels, true, tolerance, &err, &misses);
        print_message("%u channels, srgb: max error %.3g (%.4f steps of 1/255)\n", channels, err,
                      err * 255);
        assert_int_equal(misses, 0);
        /* The control: linear texels sample to k / 255, far from the decoding for most k. */
        sample_ramp(channels, false, tolerance, &err, &misses);
        print_message("%u channels, linear: %d of 768 samples miss the decoding\n", channels,
                      misses);
        assert_true(misses > 700);
    }
    adv_test_assert_no_gl_errors(adv_test_ctx(), "srgb");
}

static void test_srgb_refused_for_other_images(void** st)
{
    (void)st;
    adv_image grey = { 0 }, f32 = { 0 };
    assert_int_equal(adv_image_init(&grey, 4, 4, 1, ADV_PIXEL_U8, NULL), ADV_OK);
    assert_int_equal(adv_image_init(&f32, 4, 4, 4, ADV_PIXEL_F32, NULL), ADV_OK);
    adv_texture t = { 0 };
    adv_test_log_clear();
    assert_int_equal(
        adv_texture_init(&t, &grey, &(adv_texture_desc){ .srgb = true, .label = "grey" }),
        ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("grey: srgb needs a U8 RGB or RGBA image, not U8 with 1"));
    assert_int_equal(adv_texture_init(&t, &f32, &(adv_texture_desc){ .srgb = true }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("not F32 with 4 channels"));
    assert_int_equal(t.id, 0);
    adv_test_log_clear();
    adv_image_deinit(&grey);
    adv_image_deinit(&f32);
}

/* The filters are set on the texture itself, whichever unit is active and whatever is bound
 * there, and the binding is given back. */
static void test_filter_set_and_get(void** st)
{
    (void)st;
    adv_image img = { 0 };
    make_image(&img, 4, 4, 4, 0);
    adv_texture t = { 0 }, other = { 0 };
    assert_int_equal(adv_texture_init(&t, &img, &(adv_texture_desc){ .mipmaps = true }), ADV_OK);
    assert_int_equal(adv_texture_init(&other, &img, NULL), ADV_OK);
    adv_texture_filter f = adv_texture_filter_get(&t);
    assert_int_equal(f.min, GL_LINEAR_MIPMAP_LINEAR);
    assert_int_equal(f.mag, GL_LINEAR);
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_2D, other.id);
    adv_texture_filter_set(&t, (adv_texture_filter){ GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST });
    GLint bound = 0, active = 0, min = 0, mag = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    assert_int_equal(bound, (GLint)other.id);
    assert_int_equal(active, GL_TEXTURE3);
    f = adv_texture_filter_get(&t);
    assert_int_equal(f.min, GL_NEAREST_MIPMAP_LINEAR);
    assert_int_equal(f.mag, GL_NEAREST);
    /* The texture that was bound is untouched. */
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &min);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &mag);
    assert_int_equal(min, GL_LINEAR);
    assert_int_equal(mag, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0);
    adv_texture_deinit(&t);
    adv_texture_deinit(&other);
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "filters");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_2d_exact),
        cmocka_unit_test(test_upload_ignores_callers_unpack_state),
        cmocka_unit_test(test_grey_is_luminance),
        cmocka_unit_test(test_1d_and_3d),
        cmocka_unit_test(test_cube_face),
        cmocka_unit_test(test_mismatch_reported),
        cmocka_unit_test(test_srgb_samples_decoded),
        cmocka_unit_test(test_srgb_refused_for_other_images),
        cmocka_unit_test(test_filter_set_and_get),
    };
    return cmocka_run_group_tests(tests, adv_test_gl_setup, adv_test_gl_teardown);
}
