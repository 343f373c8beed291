/* Texture limits by proxy (course 5.3): the largest sizes are positive, at most the GL
 * maximum, fit while one texel more does not; sizes above the maximum never fit; a mipmap set
 * fits exactly when each of its levels does (asked here level by level, independently of the
 * module); the queries change no GL state and raise no GL error; bad arguments are reported. */
#include "advgl_test.h"

#include <advgl/mipmap.h>
#include <advgl/texture_limits.h>

#include <string.h>

static const GLenum targets[] = { GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP };

static GLint gl_max(GLenum target)
{
    GLint m = 0;
    glGetIntegerv(target == GL_TEXTURE_3D         ? GL_MAX_3D_TEXTURE_SIZE
                  : target == GL_TEXTURE_CUBE_MAP ? GL_MAX_CUBE_MAP_TEXTURE_SIZE
                                                  : GL_MAX_TEXTURE_SIZE,
                  &m);
    return m;
}

static bool fits(GLenum target, GLenum format, int s, bool mipmapped)
{
    bool ok = false;
    assert_int_equal(adv_tex_proxy_fits(&(adv_tex_proxy_desc){ .target = target,
                                                               .internal_format = format,
                                                               .width = s,
                                                               .mipmapped = mipmapped },
                                        &ok),
                     ADV_OK);
    return ok;
}

static void test_largest_sizes(void** state)
{
    (void)state;
    size_t n = 0;
    const adv_tex_format* f = adv_tex_common_formats(&n);
    assert_true(n >= 6);
    for (size_t i = 0; i < n; i++)
        for (size_t t = 0; t < 3; t++)
            for (int mip = 0; mip < 2; mip++) {
                int s = -1;
                assert_int_equal(adv_tex_largest_fit(targets[t], f[i].internal_format, mip, &s),
                                 ADV_OK);
                if (targets[t] == GL_TEXTURE_3D && f[i].depth) {
                    assert_int_equal(s, 0); /* GL has no 3D depth textures */
                    assert_false(fits(targets[t], f[i].internal_format, 1, mip));
                    continue;
                }
                if (s < 1 || s > gl_max(targets[t]))
                    fail_msg("%s target 0x%04X mip %d: largest %d, GL max %d", f[i].name,
                             (unsigned)targets[t], mip, s, (int)gl_max(targets[t]));
                assert_true(fits(targets[t], f[i].internal_format, s, mip));
                if (s < gl_max(targets[t]))
                    assert_false(fits(targets[t], f[i].internal_format, s + 1, mip));
            }
    adv_test_assert_no_gl_errors(adv_test_ctx(), "largest");
}

static void test_above_the_maximum_does_not_fit(void** state)
{
    (void)state;
    for (size_t t = 0; t < 3; t++) {
        GLint m = gl_max(targets[t]);
        assert_true(m >= 1);
        assert_false(fits(targets[t], GL_R8, m + 1, false));
        assert_false(fits(targets[t], GL_R8, m + 1, true));
        if (targets[t] == GL_TEXTURE_2D) {
            bool ok = true;
            assert_int_equal(
                adv_tex_proxy_fits(
                    &(adv_tex_proxy_desc){ .internal_format = GL_R8, .width = 1, .height = m + 1 },
                    &ok),
                ADV_OK);
            assert_false(ok);
        }
    }
    /* Small textures fit everywhere. */
    assert_true(fits(GL_TEXTURE_2D, GL_RGBA8, 64, true));
    assert_true(fits(GL_TEXTURE_3D, GL_RGBA8, 16, true));
    assert_true(fits(GL_TEXTURE_CUBE_MAP, GL_DEPTH24_STENCIL8, 64, true));
    adv_test_assert_no_gl_errors(adv_test_ctx(), "above max");
}

/* One level asked of the proxy directly, as the course describes, independently of the
 * module. */
static bool raw_level_fits(GLenum target, const adv_tex_format* f, int level, int w, int h, int d)
{
    GLenum proxy = target == GL_TEXTURE_3D         ? GL_PROXY_TEXTURE_3D
                   : target == GL_TEXTURE_CUBE_MAP ? GL_PROXY_TEXTURE_CUBE_MAP
                                                   : GL_PROXY_TEXTURE_2D;
    if (w > (gl_max(target) >> level) || h > (gl_max(target) >> level) ||
        (target == GL_TEXTURE_3D && d > (gl_max(target) >> level)))
        return false; /* beyond the level rule: GL may raise an error instead of answering */
    if (proxy == GL_PROXY_TEXTURE_3D)
        glTexImage3D(proxy, level, (GLint)f->internal_format, w, h, d, 0, f->format, f->type, NULL);
    else
        glTexImage2D(proxy, level, (GLint)f->internal_format, w, h, 0, f->format, f->type, NULL);
    GLint got = 0;
    glGetTexLevelParameteriv(proxy, level, GL_TEXTURE_WIDTH, &got);
    return got != 0;
}

static bool raw_mipmap_fits(GLenum target, const adv_tex_format* f, int s)
{
    uint32_t levels = adv_mip_level_count((uint32_t)s, (uint32_t)s);
    for (uint32_t k = 0; k < levels; k++) {
        int sk = s >> k ? s >> k : 1;
        if (!raw_level_fits(target, f, (int)k, sk, sk, sk))
            return false;
    }
    return true;
}

static void test_mipmapped_fits_iff_every_level_does(void** state)
{
    (void)state;
    const GLenum formats[] = { GL_RGBA8, GL_RGBA32F, GL_R8 };
    for (size_t i = 0; i < 3; i++) {
        const adv_tex_format* f = adv_tex_format_find(formats[i]);
        assert_non_null(f);
        for (size_t t = 0; t < 3; t++) {
            GLint m = gl_max(targets[t]);
            int largest = 0;
            assert_int_equal(adv_tex_largest_fit(targets[t], formats[i], false, &largest), ADV_OK);
            const int sizes[] = { 1, 7, 64, 1000, largest, largest + 1, m / 2 + 1, m };
            for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
                if (sizes[s] < 1 || sizes[s] > m)
                    continue;
                bool want = raw_mipmap_fits(targets[t], f, sizes[s]);
                if (fits(targets[t], formats[i], sizes[s], true) != want)
                    fail_msg("%s target 0x%04X size %d: mipmapped fit disagrees with its levels "
                             "(levels say %d)",
                             f->name, (unsigned)targets[t], sizes[s], want);
            }
        }
    }
    adv_test_assert_no_gl_errors(adv_test_ctx(), "mipmapped");
}

static void test_no_state_changed(void** state)
{
    (void)state;
    GLuint pbo = 0, tex = 0;
    glGenBuffers(1, &pbo);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, pbo);
    glBufferData(GL_PIXEL_UNPACK_BUFFER, 4, NULL, GL_STREAM_DRAW); /* too small for any level */
    glGenTextures(1, &tex);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, tex);
    GLint before[6], after[6];
    const GLenum q[6] = { GL_PIXEL_UNPACK_BUFFER_BINDING, GL_ACTIVE_TEXTURE,
                          GL_TEXTURE_BINDING_2D,          GL_TEXTURE_BINDING_3D,
                          GL_TEXTURE_BINDING_CUBE_MAP,    GL_UNPACK_ALIGNMENT };
    for (int i = 0; i < 6; i++)
        glGetIntegerv(q[i], &before[i]);
    size_t n = 0;
    const adv_tex_format* f = adv_tex_common_formats(&n);
    adv_tex_format_limits lim;
    adv_tex_format_limits_query(&lim, &f[0]);
    assert_ptr_equal(lim.format, &f[0]);
    assert_true(lim.size_2d >= lim.size_2d_mipmapped && lim.size_2d_mipmapped > 0);
    assert_true(fits(GL_TEXTURE_3D, GL_RGBA16F, 8, true));
    for (int i = 0; i < 6; i++) {
        glGetIntegerv(q[i], &after[i]);
        if (before[i] != after[i])
            fail_msg("%s changed: %d -> %d", adv_gl_enum_name(q[i]), before[i], after[i]);
    }
    /* The proxy levels were cleared again. */
    GLint w = -1;
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    assert_int_equal(w, 0);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 1, GL_TEXTURE_WIDTH, &w);
    assert_int_equal(w, 0);
    /* And nothing was allocated into the bound texture. */
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    assert_int_equal(w, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glDeleteTextures(1, &tex);
    glDeleteBuffers(1, &pbo);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "state");
}

static void test_errors(void** state)
{
    (void)state;
    bool ok = true;
    int s = -1;
    adv_test_log_clear();
    assert_int_equal(adv_tex_proxy_fits(&(adv_tex_proxy_desc){ .target = GL_TEXTURE_1D,
                                                               .internal_format = GL_RGBA8,
                                                               .width = 4 },
                                        &ok),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_false(ok);
    assert_true(adv_test_log_contains("is not GL_TEXTURE_2D"));
    adv_test_log_clear();
    assert_int_equal(adv_tex_largest_fit(GL_TEXTURE_2D, GL_RGBA8UI, false, &s),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_int_equal(s, 0);
    assert_true(adv_test_log_contains("internal format 0x8D7C"));
    adv_test_log_clear();
    assert_int_equal(
        adv_tex_proxy_fits(&(adv_tex_proxy_desc){ .internal_format = GL_RGBA8, .width = 0 }, &ok),
        ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("every edge must be >= 1"));
    adv_test_log_clear();
    assert_int_equal(adv_tex_proxy_fits(&(adv_tex_proxy_desc){ .target = GL_TEXTURE_CUBE_MAP,
                                                               .internal_format = GL_RGBA8,
                                                               .width = 8,
                                                               .height = 4 },
                                        &ok),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("must be square"));
    assert_int_equal(adv_test_log_error_count(), 1);
    assert_null(adv_tex_format_find(GL_RGBA8UI));
    assert_string_equal(adv_tex_format_find(GL_DEPTH24_STENCIL8)->name, "DEPTH24_STENCIL8");
    adv_test_assert_no_gl_errors(adv_test_ctx(), "errors");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_largest_sizes),
        cmocka_unit_test(test_above_the_maximum_does_not_fit),
        cmocka_unit_test(test_mipmapped_fits_iff_every_level_does),
        cmocka_unit_test(test_no_state_changed),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, adv_test_gl_setup, adv_test_gl_teardown);
}
