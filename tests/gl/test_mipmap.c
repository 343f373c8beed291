/* Mipmaps made by the GL pipeline (course 5.2): the course's half-size GL_LINEAR draws and
 * glGenerateMipmap match the CPU box filter for power-of-two RGBA8 images; odd sizes give the
 * documented bilinear result; hostile GL state neither leaks in nor is changed; errors are
 * reported. */
#include "advgl_test.h"

#include <advgl/mipmap_gl.h>
#include <advgl/mipmap.h>

#include <math.h>
#include <string.h>

/* ---- helpers --------------------------------------------------------------------------------- */

/* Structured noise: gradients, a thin diagonal line and pseudo-random texels. */
static void make_image(adv_image* img, uint32_t w, uint32_t h, uint32_t channels)
{
    assert_int_equal(adv_image_init(img, w, h, channels, ADV_PIXEL_U8, NULL), ADV_OK);
    uint32_t s = 0x9e3779b9u;
    for (uint32_t y = 0; y < h; y++)
        for (uint32_t x = 0; x < w; x++)
            for (uint32_t c = 0; c < channels; c++) {
                s ^= s << 13, s ^= s >> 17, s ^= s << 5;
                uint32_t v = c == 0 ? x * 255 / w : c == 1 ? y * 255 / h : s & 0xff;
                if ((x + y) % 11 == 0 && c != 3)
                    v = 255 - v;
                adv_image_row_u8(img, y)[x * channels + c] = (uint8_t)v;
            }
}

static adv_texture upload(const adv_image* img)
{
    adv_texture t = { 0 };
    assert_int_equal(adv_texture_init(&t, img, NULL), ADV_OK);
    return t;
}

/* Level `level` of 2D texture `tex` as an image of `channels` channels (RGBA or RED). */
static void read_level(GLuint tex, uint32_t level, uint32_t channels, adv_image* out)
{
    GLint w = 0, h = 0, bound = 0, align = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    glGetIntegerv(GL_PACK_ALIGNMENT, &align);
    glBindTexture(GL_TEXTURE_2D, tex);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, (GLint)level, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, (GLint)level, GL_TEXTURE_HEIGHT, &h);
    assert_true(w > 0 && h > 0);
    assert_int_equal(adv_image_init(out, (uint32_t)w, (uint32_t)h, channels, ADV_PIXEL_U8, NULL),
                     ADV_OK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, (GLint)level, channels == 1 ? GL_RED : GL_RGBA, GL_UNSIGNED_BYTE,
                  out->pixels);
    glPixelStorei(GL_PACK_ALIGNMENT, align);
    glBindTexture(GL_TEXTURE_2D, (GLuint)bound);
}

static double max_diff(const adv_image* a, const adv_image* b)
{
    adv_image_comparison cmp;
    assert_int_equal(adv_image_compare(&cmp, a, b, 0.0), ADV_OK);
    return cmp.max_abs_diff;
}

/* The exact box (in float) of level k - 1 of tex, as the reference for level k. */
static void box_of_previous(GLuint tex, uint32_t k, uint32_t channels, bool srgb, adv_image* out)
{
    adv_image prev = { 0 }, prev_f32 = { 0 };
    read_level(tex, k - 1, channels, &prev);
    assert_int_equal(adv_image_convert(&prev_f32, &prev, channels, ADV_PIXEL_F32), ADV_OK);
    assert_int_equal(adv_mip_level(out, &prev_f32, 1, &(adv_mip_desc){ .srgb = srgb }), ADV_OK);
    adv_image_deinit(&prev_f32);
    adv_image_deinit(&prev);
}

/* tex's levels against the CPU box of img (adv_mip_generate, BOX), "within 1/255 per
 * level": each level is within 1/255 of the exact box of the level the GPU made before it
 * (GL's 8-bit bilinear arithmetic may truncate: llvmpipe's does, by up to one step), so level
 * k is within k/255 of the CPU chain, which carries double from level to level and rounds
 * each level once. */
static void assert_matches_box(GLuint tex, const adv_image* img, bool srgb, const char* what)
{
    adv_mip_chain chain = { 0 };
    assert_int_equal(adv_mip_generate(&chain, img, &(adv_mip_desc){ .srgb = srgb }), ADV_OK);
    for (uint32_t k = 0; k < chain.level_count; k++) {
        adv_image got = { 0 }, step = { 0 };
        read_level(tex, k, img->channels, &got);
        assert_int_equal(got.width, chain.levels[k].width);
        assert_int_equal(got.height, chain.levels[k].height);
        double d = max_diff(&got, &chain.levels[k]), e = 0;
        if (k > 0) {
            box_of_previous(tex, k, img->channels, srgb, &step);
            e = max_diff(&got, &step);
            adv_image_deinit(&step);
        }
        if (k == 0 ? d != 0 : d > k / 255.0 + 1e-6 || e > 1.0 / 255 + 1e-6)
            fail_msg("%s: level %u (%ux%u): %.2f/255 from the box of its parent, %.2f/255 "
                     "from the CPU chain",
                     what, (unsigned)k, (unsigned)got.width, (unsigned)got.height, e * 255,
                     d * 255);
        adv_image_deinit(&got);
    }
    adv_mip_chain_deinit(&chain);
}

static void assert_matches_cpu_box(GLuint tex, const adv_image* img, const char* what)
{
    assert_matches_box(tex, img, false, what);
}

static adv_gpu_mipmap make_gpu(void)
{
    adv_gpu_mipmap g = { 0 };
    assert_int_equal(adv_gpu_mipmap_init(&g), ADV_OK);
    return g;
}

/* ---- power-of-two sizes: the box ------------------------------------------------------------- */

static void test_power_of_two_matches_cpu_box(void** state)
{
    (void)state;
    adv_gpu_mipmap g = make_gpu();
    const uint32_t sizes[][2] = { { 64, 64 }, { 256, 32 }, { 8, 128 }, { 1, 16 } };
    for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
        adv_image img = { 0 };
        make_image(&img, sizes[i][0], sizes[i][1], 4);
        adv_texture drawn = upload(&img), generated = upload(&img);
        uint32_t made = 0;
        assert_int_equal(adv_gpu_mipmap_draw_texture(&g, &drawn, &made), ADV_OK);
        assert_int_equal(made, adv_mip_level_count(img.width, img.height));
        assert_matches_cpu_box(drawn.id, &img, "course draw");
        assert_int_equal(adv_gl_generate_mipmap(generated.id), ADV_OK);
        assert_matches_cpu_box(generated.id, &img, "glGenerateMipmap");
        adv_texture_deinit(&drawn);
        adv_texture_deinit(&generated);
        adv_image_deinit(&img);
    }
    adv_gpu_mipmap_deinit(&g);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "power of two");
}

/* The levels already exist and cannot be redefined: they are drawn into as they are. */
static void test_immutable_texture(void** state)
{
    (void)state;
    if (epoxy_gl_version() < 42 && !epoxy_has_gl_extension("GL_ARB_texture_storage"))
        skip();
    adv_image img = { 0 };
    make_image(&img, 32, 32, 4);
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexStorage2D(GL_TEXTURE_2D, 6, GL_RGBA8, 32, 32);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, img.pixels);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glBindTexture(GL_TEXTURE_2D, 0);
    adv_gpu_mipmap g = make_gpu();
    uint32_t made = 0;
    assert_int_equal(adv_gpu_mipmap_draw(&g, tex, &made), ADV_OK);
    assert_int_equal(made, 6);
    assert_matches_cpu_box(tex, &img, "immutable");
    glDeleteTextures(1, &tex);
    adv_gpu_mipmap_deinit(&g);
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "immutable");
}

/* An sRGB texture is filtered in linear light: it matches the CPU box with desc.srgb, and
 * not the box of the encoded values. */
static void test_srgb_filtered_in_linear_light(void** state)
{
    (void)state;
    adv_image img = { 0 };
    make_image(&img, 64, 32, 4);
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 img.pixels);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glBindTexture(GL_TEXTURE_2D, 0);
    adv_gpu_mipmap g = make_gpu();
    assert_int_equal(adv_gpu_mipmap_draw(&g, tex, NULL), ADV_OK);
    assert_false(glIsEnabled(GL_FRAMEBUFFER_SRGB));
    assert_matches_box(tex, &img, true, "sRGB course draw");
    adv_mip_chain plain = { 0 };
    assert_int_equal(adv_mip_generate(&plain, &img, NULL), ADV_OK);
    adv_image got = { 0 };
    read_level(tex, 1, 4, &got);
    assert_true(max_diff(&got, &plain.levels[1]) > 4.0 / 255);
    adv_image_deinit(&got);
    adv_mip_chain_deinit(&plain);
    glDeleteTextures(1, &tex);
    adv_gpu_mipmap_deinit(&g);
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "srgb");
}

/* ---- odd sizes: one bilinear sample at the child's centre ------------------------------------- */

/* The documented rule on one axis: weights of parent texels a and a + 1 for child i. */
static void odd_weights(uint32_t n, uint32_t i, uint32_t* a, double* f)
{
    uint32_t m = n / 2 ? n / 2 : 1;
    double x = (i + 0.5) * n / m - 0.5;
    *a = (uint32_t)floor(x);
    *f = x - *a;
    if (*a + 1 >= n) /* x = n - 1 exactly (n = 1): the edge texel alone */
        *a = n - 1, *f = 0;
}

/* The child level of `parent` by that rule, in both axes, rounded to 8 bits. */
static void expected_child(const adv_image* parent, adv_image* child)
{
    uint32_t n = parent->width, nh = parent->height, ch = parent->channels;
    uint32_t w = n / 2 ? n / 2 : 1, h = nh / 2 ? nh / 2 : 1;
    assert_int_equal(adv_image_init(child, w, h, ch, ADV_PIXEL_U8, NULL), ADV_OK);
    for (uint32_t j = 0; j < h; j++)
        for (uint32_t i = 0; i < w; i++) {
            uint32_t a, b;
            double fx, fy;
            odd_weights(n, i, &a, &fx);
            odd_weights(nh, j, &b, &fy);
            uint32_t a1 = a + 1 < n ? a + 1 : a, b1 = b + 1 < nh ? b + 1 : b;
            for (uint32_t c = 0; c < ch; c++) {
                double v = (1 - fy) * ((1 - fx) * adv_image_get(parent, a, b, c) +
                                       fx * adv_image_get(parent, a1, b, c)) +
                           fy * ((1 - fx) * adv_image_get(parent, a, b1, c) +
                                 fx * adv_image_get(parent, a1, b1, c));
                adv_image_set(child, i, j, c, (float)v);
            }
        }
}

static void test_odd_sizes_give_the_documented_result(void** state)
{
    (void)state;
    adv_gpu_mipmap g = make_gpu();
    const uint32_t sizes[][2] = { { 7, 5 }, { 5, 5 }, { 13, 8 }, { 3, 9 } };
    for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
        adv_image img = { 0 };
        make_image(&img, sizes[s][0], sizes[s][1], 4);
        adv_texture t = upload(&img);
        uint32_t made = 0;
        assert_int_equal(adv_gpu_mipmap_draw(&g, t.id, &made), ADV_OK);
        assert_int_equal(made, adv_mip_level_count(img.width, img.height));
        adv_image parent = { 0 };
        read_level(t.id, 0, 4, &parent);
        for (uint32_t k = 1; k < made; k++) {
            adv_image got = { 0 }, want = { 0 };
            read_level(t.id, k, 4, &got);
            expected_child(&parent, &want);
            double d = max_diff(&got, &want);
            if (d > 1.0 / 255 + 1e-6)
                fail_msg("%ux%u level %u: %.2f/255 from the documented bilinear rule",
                         (unsigned)img.width, (unsigned)img.height, (unsigned)k, d * 255);
            adv_image_deinit(&want);
            adv_image_deinit(&parent);
            parent = got;
        }
        adv_image_deinit(&parent);
        adv_texture_deinit(&t);
        adv_image_deinit(&img);
    }
    adv_gpu_mipmap_deinit(&g);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "odd sizes");
}

/* 3 x 3: the child is the centre texel alone, where the CPU box averages all nine. */
static void test_three_by_three_keeps_only_the_centre(void** state)
{
    (void)state;
    adv_image img = { 0 };
    assert_int_equal(adv_image_init(&img, 3, 3, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    memset(img.pixels, 0, img.stride * 3);
    for (uint32_t c = 0; c < 4; c++)
        adv_image_row_u8(&img, 1)[4 + c] = (uint8_t)(200 + 10 * c);
    adv_texture t = upload(&img);
    adv_gpu_mipmap g = make_gpu();
    assert_int_equal(adv_gpu_mipmap_draw(&g, t.id, NULL), ADV_OK);
    adv_image got = { 0 };
    read_level(t.id, 1, 4, &got);
    assert_int_equal(got.width, 1);
    assert_memory_equal(got.pixels, adv_image_row_u8(&img, 1) + 4, 4);
    adv_mip_chain cpu = { 0 };
    assert_int_equal(adv_mip_generate(&cpu, &img, NULL), ADV_OK);
    assert_int_equal(adv_image_row_u8(&cpu.levels[1], 0)[0], 22); /* 200 / 9, rounded */
    adv_mip_chain_deinit(&cpu);
    adv_image_deinit(&got);
    adv_gpu_mipmap_deinit(&g);
    adv_texture_deinit(&t);
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "3x3");
}

/* ---- GL state ------------------------------------------------------------------------------ */

static const GLenum int_state[] = {
    GL_DRAW_FRAMEBUFFER_BINDING,
    GL_READ_FRAMEBUFFER_BINDING,
    GL_CURRENT_PROGRAM,
    GL_VERTEX_ARRAY_BINDING,
    GL_ACTIVE_TEXTURE,
    GL_BLEND_SRC_RGB,
    GL_BLEND_DST_RGB,
    GL_STENCIL_FUNC,
    GL_STENCIL_WRITEMASK,
    GL_DEPTH_FUNC,
    GL_PIXEL_UNPACK_BUFFER_BINDING,
    GL_PIXEL_PACK_BUFFER_BINDING,
    GL_UNPACK_ALIGNMENT,
    GL_TEXTURE_BINDING_2D,
};
static const GLenum enable_state[] = {
    GL_BLEND,  GL_DEPTH_TEST,       GL_STENCIL_TEST,   GL_CULL_FACE,          GL_SCISSOR_TEST,
    GL_DITHER, GL_FRAMEBUFFER_SRGB, GL_COLOR_LOGIC_OP, GL_RASTERIZER_DISCARD,
};
enum {
    N_INT = sizeof int_state / sizeof int_state[0],
    N_ENABLE = sizeof enable_state / sizeof enable_state[0]
};

typedef struct snapshot {
    GLint ints[N_INT], viewport[4], scissor[4], unit0_texture, unit0_sampler;
    GLint base_level, max_level, swizzle[4];
    GLboolean enables[N_ENABLE], color_mask[4];
} snapshot;

/* The state, with `tex` the texture whose parameters are checked. Leaves everything as is. */
static void take(snapshot* s, GLuint tex)
{
    memset(s, 0, sizeof *s);
    for (size_t i = 0; i < N_INT; i++)
        glGetIntegerv(int_state[i], &s->ints[i]);
    for (size_t i = 0; i < N_ENABLE; i++)
        s->enables[i] = glIsEnabled(enable_state[i]);
    glGetIntegerv(GL_VIEWPORT, s->viewport);
    glGetIntegerv(GL_SCISSOR_BOX, s->scissor);
    glGetBooleanv(GL_COLOR_WRITEMASK, s->color_mask);
    GLint active = 0, bound = 0;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &s->unit0_texture);
    glGetIntegerv(GL_SAMPLER_BINDING, &s->unit0_sampler);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    glBindTexture(GL_TEXTURE_2D, tex);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, &s->base_level);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, &s->max_level);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, s->swizzle);
    glBindTexture(GL_TEXTURE_2D, (GLuint)bound);
    glActiveTexture((GLenum)active);
}

static void assert_unchanged(const snapshot* before, GLuint tex, const char* what)
{
    snapshot now;
    take(&now, tex);
    for (size_t i = 0; i < N_INT; i++)
        if (now.ints[i] != before->ints[i])
            fail_msg("%s changed %s: %d -> %d", what, adv_gl_enum_name(int_state[i]),
                     before->ints[i], now.ints[i]);
    for (size_t i = 0; i < N_ENABLE; i++)
        if (now.enables[i] != before->enables[i])
            fail_msg("%s changed %s", what, adv_gl_enum_name(enable_state[i]));
    if (memcmp(&now, before, sizeof now) != 0)
        fail_msg("%s changed the viewport, scissor, colour mask, unit 0's bindings or the "
                 "texture's levels or swizzle",
                 what);
}

static void test_state_restored_and_overridden(void** state)
{
    (void)state;
    adv_image grey = { 0 };
    make_image(&grey, 32, 16, 1); /* GL_R8, swizzled to luminance by adv_texture */
    adv_texture t = upload(&grey);
    adv_texture other = upload(&grey);
    adv_gpu_mipmap g = make_gpu();
    adv_target fb = { 0 };
    assert_int_equal(adv_target_init(&fb, &(adv_target_desc){ .width = 8, .height = 8 }), ADV_OK);
    GLuint vao = 0, sampler = 0, pbo = 0;
    glGenVertexArrays(1, &vao);
    glGenSamplers(1, &sampler);
    glSamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glGenBuffers(1, &pbo);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, pbo);
    glBufferData(GL_PIXEL_UNPACK_BUFFER, 16, NULL, GL_STREAM_DRAW); /* far too small */
    /* Hostile state. */
    glBindFramebuffer(GL_FRAMEBUFFER, fb.fbo);
    glViewport(1, 2, 3, 4);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 1, 1);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ZERO, GL_ONE);
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
    glDisable(GL_DITHER);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_NEVER);
    glBindVertexArray(vao);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, other.id);
    glBindSampler(0, sampler);
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_2D, t.id);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 77);

    snapshot before;
    take(&before, t.id);
    assert_int_equal(adv_gpu_mipmap_draw_texture(&g, &t, NULL), ADV_OK);
    assert_unchanged(&before, t.id, "adv_gpu_mipmap_draw");
    take(&before, other.id);
    assert_int_equal(adv_gl_generate_mipmap(other.id), ADV_OK);
    assert_unchanged(&before, other.id, "adv_gl_generate_mipmap");

    /* Back to defaults, then check that the hostile state did not reach the levels. */
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_DITHER);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindSampler(0, 0);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    assert_matches_cpu_box(t.id, &grey, "course draw under hostile state");
    assert_matches_cpu_box(other.id, &grey, "glGenerateMipmap under hostile state");

    glDeleteBuffers(1, &pbo);
    glDeleteSamplers(1, &sampler);
    glDeleteVertexArrays(1, &vao);
    adv_target_deinit(&fb);
    adv_gpu_mipmap_deinit(&g);
    adv_texture_deinit(&other);
    adv_texture_deinit(&t);
    adv_image_deinit(&grey);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "state");
}

/* ---- errors -------------------------------------------------------------------------------- */

static GLuint texture_of_format(GLenum internal, GLenum format, GLenum type)
{
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    if (internal)
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)internal, 4, 4, 0, format, type, NULL);
    glBindTexture(GL_TEXTURE_2D, 0);
    return tex;
}

static void test_errors(void** state)
{
    (void)state;
    adv_gpu_mipmap zero = { 0 };
    adv_gpu_mipmap_deinit(&zero);
    adv_gpu_mipmap g = make_gpu();
    uint32_t made = 99;
    adv_test_log_clear();
    assert_int_equal(adv_gpu_mipmap_draw(&g, 424242, &made), ADV_ERR_INVALID_ARGUMENT);
    assert_int_equal(made, 0);
    assert_true(adv_test_log_contains("not a texture name"));
    assert_int_equal(adv_gl_generate_mipmap(424242), ADV_ERR_INVALID_ARGUMENT);

    GLuint empty = texture_of_format(0, 0, 0);
    adv_test_log_clear();
    assert_int_equal(adv_gpu_mipmap_draw(&g, empty, NULL), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("has no level 0"));
    adv_test_log_clear();
    assert_int_equal(adv_gl_generate_mipmap(empty), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("has no level 0"));

    GLuint integer = texture_of_format(GL_RGBA8UI, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE);
    adv_test_log_clear();
    assert_int_equal(adv_gpu_mipmap_draw(&g, integer, NULL), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("an integer format"));
    GLuint depth = texture_of_format(GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT);
    adv_test_log_clear();
    assert_int_equal(adv_gpu_mipmap_draw(&g, depth, NULL), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("a depth format"));
    assert_int_equal(adv_test_log_error_count(), 1);

    adv_image layers[2] = { { 0 }, { 0 } };
    make_image(&layers[0], 4, 4, 4);
    make_image(&layers[1], 4, 4, 4);
    adv_texture volume = { 0 };
    assert_int_equal(
        adv_texture_init(&volume, layers,
                         &(adv_texture_desc){ .target = GL_TEXTURE_3D, .layer_count = 2 }),
        ADV_OK);
    adv_test_log_clear();
    assert_int_equal(adv_gpu_mipmap_draw_texture(&g, &volume, &made), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("not GL_TEXTURE_2D"));

    adv_texture_deinit(&volume);
    adv_image_deinit(&layers[0]);
    adv_image_deinit(&layers[1]);
    GLuint names[] = { empty, integer, depth };
    glDeleteTextures(3, names);
    adv_gpu_mipmap_deinit(&g);
    assert_int_equal(g.fbo, 0);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "errors");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_power_of_two_matches_cpu_box),
        cmocka_unit_test(test_immutable_texture),
        cmocka_unit_test(test_srgb_filtered_in_linear_light),
        cmocka_unit_test(test_odd_sizes_give_the_documented_result),
        cmocka_unit_test(test_three_by_three_keeps_only_the_centre),
        cmocka_unit_test(test_state_restored_and_overridden),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, adv_test_gl_setup, adv_test_gl_teardown);
}
