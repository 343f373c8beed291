/* Texture LOD control and progressive loading (course 5.2; advgl/texture_lod.h). Every level
 * of a test chain is one solid colour of its own, so the colour drawn names the level sampled.
 * A quad filling a 64 x 64 target with a 256 x 256 texture has LOD 2 (four texels a pixel);
 * min_lod, max_lod, lod_bias, base_level and max_level then pick exactly the level GL's rules
 * say (or the blend of two for a fractional min_lod). The progressive loader, after each step,
 * draws its finest complete level and nothing finer, counts exactly the texels it uploaded,
 * and ends with the texture a direct upload of every level gives, texel for texel and pixel
 * for pixel. Bad parameters and chains are refused with a message, changing nothing. */
#include "advgl_test.h"

#include <advgl/classic.h>
#include <advgl/texture_lod.h>

#include <cglm/cglm.h>
#include <math.h>
#include <string.h>

enum { PX = 64 };

/* Distinct, far apart, none black: a level drawn reads as its index. */
static const uint8_t palette[12][4] = {
    { 230, 25, 25, 255 },  { 25, 200, 40, 255 },   { 30, 60, 230, 255 },   { 240, 220, 20, 255 },
    { 220, 30, 220, 255 }, { 20, 220, 220, 255 },  { 250, 140, 10, 255 },  { 130, 20, 250, 255 },
    { 10, 120, 70, 255 },  { 150, 150, 150, 255 }, { 255, 255, 255, 255 }, { 110, 60, 10, 255 },
};

/* A chain of size x size whose level k is palette[k]. */
static void solid_chain(adv_mip_chain* c, uint32_t size)
{
    *c = (adv_mip_chain){ 0 };
    c->level_count = adv_mip_level_count(size, size);
    for (uint32_t k = 0; k < c->level_count; k++) {
        uint32_t w, h;
        adv_mip_level_size(size, size, k, &w, &h);
        assert_int_equal(adv_image_init(&c->levels[k], w, h, 4, ADV_PIXEL_U8, NULL), ADV_OK);
        for (uint32_t y = 0; y < h; y++)
            for (uint32_t x = 0; x < w; x++)
                memcpy(adv_image_row_u8(&c->levels[k], y) + 4 * x, palette[k], 4);
    }
}

/* A mutable texture with every level of chain uploaded directly (the reference), filters
 * LINEAR_MIPMAP_LINEAR / LINEAR, repeat. */
static GLuint direct_texture(const adv_mip_chain* c)
{
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (uint32_t k = 0; k < c->level_count; k++)
        glTexImage2D(GL_TEXTURE_2D, (GLint)k, GL_RGBA8, (GLsizei)c->levels[k].width,
                     (GLsizei)c->levels[k].height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     c->levels[k].pixels);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, (GLint)c->level_count - 1);
    glBindTexture(GL_TEXTURE_2D, 0);
    return tex;
}

static void set_min_filter(GLuint tex, GLint filter)
{
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glBindTexture(GL_TEXTURE_2D, 0);
}

/* ---- drawing ------------------------------------------------------------------------------- */

typedef struct rig {
    adv_classic classic;
    adv_gl_mesh quad;
    adv_target target;
} rig;

static rig* rig_get(void)
{
    static rig r;
    if (r.quad.vao)
        return &r;
    const float pos[] = { -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0 };
    const float uv[] = { 0, 0, 1, 0, 1, 1, 0, 1 };
    const uint32_t idx[] = { 0, 1, 2, 0, 2, 3 };
    assert_int_equal(adv_classic_init(&r.classic), ADV_OK);
    assert_int_equal(adv_gl_mesh_init(&r.quad, &(adv_gl_mesh_desc){ .positions = pos,
                                                                    .texcoords = uv,
                                                                    .vertex_count = 4,
                                                                    .indices = idx,
                                                                    .index_count = 6 }),
                     ADV_OK);
    assert_int_equal(adv_target_init(&r.target, &(adv_target_desc){ .width = PX, .height = PX }),
                     ADV_OK);
    return &r;
}

static void rig_release(void)
{
    rig* r = rig_get();
    adv_target_deinit(&r->target);
    adv_gl_mesh_deinit(&r->quad);
    adv_classic_deinit(&r->classic);
}

/* Draw tex on the quad into the target, texture coordinates scaled by `repeat` (the LOD grows
 * by log2(repeat)), tilted back in perspective when `tilted`, and read the picture. */
static void draw(GLuint tex, float repeat, bool tilted, adv_image* out)
{
    rig* r = rig_get();
    adv_classic_state s;
    adv_classic_state_default(&s);
    s.texture_target = ADV_TEXTURE_2D;
    s.texture = tex;
    s.texenv = ADV_TEXENV_REPLACE;
    glm_scale_make(s.texture_matrix, (vec3){ repeat, repeat, 1 });
    if (tilted) {
        glm_perspective(glm_rad(50.0f), 1.0f, 0.1f, 20.0f, s.projection);
        glm_translate_make(s.modelview, (vec3){ 0.0f, -0.3f, -2.2f });
        glm_rotate(s.modelview, glm_rad(-72.0f), (vec3){ 1.0f, 0.0f, 0.0f });
        glm_scale(s.modelview, (vec3){ 1.5f, 4.0f, 1.0f });
    }
    adv_target_bind(&r->target);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    assert_int_equal(adv_classic_draw(&r->classic, &s, &r->quad), ADV_OK);
    assert_int_equal(adv_target_read(&r->target, out, ADV_PIXEL_U8), ADV_OK);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

/* Every pixel within tol (in 8-bit steps) of want. */
static void assert_uniform(const adv_image* img, const double want[3], double tol, const char* what)
{
    for (uint32_t y = 0; y < img->height; y++)
        for (uint32_t x = 0; x < img->width; x++) {
            const uint8_t* p = adv_image_row_u8(img, y) + 4 * x;
            for (int c = 0; c < 3; c++)
                if (fabs(p[c] - want[c]) > tol)
                    fail_msg("%s: pixel (%u, %u) is (%d, %d, %d), expected (%.1f, %.1f, %.1f)",
                             what, (unsigned)x, (unsigned)y, p[0], p[1], p[2], want[0], want[1],
                             want[2]);
        }
}

/* The colour of LOD d: level floor(d) blended towards the next by the fraction. */
static void lod_colour(double d, double out[3])
{
    int k = (int)floor(d);
    double f = d - k;
    for (int c = 0; c < 3; c++)
        out[c] = (1 - f) * palette[k][c] + (f > 0 ? f * palette[k + 1][c] : 0);
}

static void assert_draws_lod(GLuint tex, float repeat, double lod, double tol, const char* what)
{
    adv_image img = { 0 };
    double want[3];
    lod_colour(lod, want);
    draw(tex, repeat, false, &img);
    assert_uniform(&img, want, tol, what);
    adv_image_deinit(&img);
}

static adv_texture_lod lod_with(int base, int max_level, float min_lod, float max_lod, float bias)
{
    return (adv_texture_lod){ base, max_level, min_lod, max_lod, bias };
}

/* ---- LOD control --------------------------------------------------------------------------- */

/* NEAREST_MIPMAP_NEAREST: the level is base + clamp(LOD + bias, min_lod, max_lod), rounded,
 * within base .. max_level. The natural LOD is 2. */
static void test_clamps_pick_the_expected_level(void** state)
{
    (void)state;
    adv_mip_chain chain;
    solid_chain(&chain, 256);
    GLuint tex = direct_texture(&chain);
    set_min_filter(tex, GL_NEAREST_MIPMAP_NEAREST);
    const struct {
        adv_texture_lod lod;
        int level;
        const char* what;
    } cases[] = {
        { lod_with(0, 1000, -1000, 1000, 0), 2, "defaults: the natural LOD" },
        { lod_with(0, 1000, 3, 1000, 0), 3, "min_lod 3" },
        { lod_with(0, 1000, 5, 1000, 0), 5, "min_lod 5" },
        { lod_with(0, 1000, -1000, 1, 0), 1, "max_lod 1" },
        { lod_with(0, 1000, -1000, 0, 0), 0, "max_lod 0" },
        { lod_with(0, 1000, 0, 0.4f, 1), 0, "bias 1 clamped by max_lod 0.4" },
        { lod_with(0, 1000, -1000, 1000, 1), 3, "lod_bias 1" },
        { lod_with(0, 1000, -1000, 1000, -2), 0, "lod_bias -2" },
        { lod_with(1, 1000, -1000, 1000, 0), 2, "base 1: the LOD is measured from the base" },
        { lod_with(4, 1000, -1000, 1000, 0), 4, "base 4: nothing finer than the base" },
        { lod_with(3, 1000, 1, 1000, 0), 4, "base 3, min_lod 1 (relative to the base)" },
        { lod_with(0, 1, -1000, 1000, 0), 1, "max_level 1" },
        { lod_with(0, 0, -1000, 1000, 0), 0, "max_level 0" },
        { lod_with(6, 6, -1000, 1000, 0), 6, "base = max_level = 6" },
        { lod_with(0, 1000, 7, 1000, 0), 7, "min_lod 7" },
        { lod_with(0, 1000, 50, 1000, 0), 8, "min_lod 50 stops at the 1x1 level" },
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        assert_int_equal(adv_texture_lod_set(GL_TEXTURE_2D, tex, &cases[i].lod), ADV_OK);
        assert_draws_lod(tex, 1, cases[i].level, 0.5, cases[i].what);
    }
    glDeleteTextures(1, &tex);
    adv_mip_chain_deinit(&chain);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "clamps");
}

/* LINEAR_MIPMAP_LINEAR: a fractional min_lod draws the blend of the two levels around it. */
static void test_fractional_min_lod_blends_two_levels(void** state)
{
    (void)state;
    adv_mip_chain chain;
    solid_chain(&chain, 256);
    GLuint tex = direct_texture(&chain);
    const float lods[] = { 2.5f, 3.25f, 5.75f };
    assert_draws_lod(tex, 1, 2.0, 1.5, "natural LOD 2, trilinear");
    for (size_t i = 0; i < 3; i++) {
        adv_texture_lod lod = lod_with(0, 1000, lods[i], 1000, 0);
        assert_int_equal(adv_texture_lod_set(GL_TEXTURE_2D, tex, &lod), ADV_OK);
        char what[64];
        snprintf(what, sizeof what, "min_lod %.2f", (double)lods[i]);
        assert_draws_lod(tex, 1, lods[i], 2.5, what);
    }
    /* base 1 and min_lod 1.5 reach the same absolute LOD as min_lod 2.5 alone. */
    adv_texture_lod lod = lod_with(1, 1000, 1.5f, 1000, 0);
    assert_int_equal(adv_texture_lod_set(GL_TEXTURE_2D, tex, &lod), ADV_OK);
    assert_draws_lod(tex, 1, 2.5, 2.5, "base 1, min_lod 1.5");
    glDeleteTextures(1, &tex);
    adv_mip_chain_deinit(&chain);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "fractional");
}

static void test_get_reads_back_what_set_wrote(void** state)
{
    (void)state;
    adv_mip_chain chain;
    solid_chain(&chain, 16);
    GLuint tex = direct_texture(&chain);
    adv_texture_lod got;
    assert_int_equal(adv_texture_lod_get(&got, GL_TEXTURE_2D, tex), ADV_OK);
    assert_int_equal(got.base_level, 0);
    assert_int_equal(got.max_level, 4); /* direct_texture's */
    assert_true(got.min_lod == -1000.0f && got.max_lod == 1000.0f && got.lod_bias == 0.0f);
    adv_texture_lod want = lod_with(1, 3, 0.25f, 2.75f, -0.5f);
    assert_int_equal(adv_texture_lod_set(GL_TEXTURE_2D, tex, &want), ADV_OK);
    assert_int_equal(adv_texture_lod_get(&got, GL_TEXTURE_2D, tex), ADV_OK);
    assert_memory_equal(&got, &want, sizeof got);
    glDeleteTextures(1, &tex);
    adv_mip_chain_deinit(&chain);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "get");
}

/* 1D, 3D and cube map textures (a cube's levels are checked on its +x face; a 3D texture's
 * on depth too): set and read back, and an undefined level refused. */
static void test_other_targets(void** state)
{
    (void)state;
    const GLenum targets[3] = { GL_TEXTURE_1D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP };
    for (int i = 0; i < 3; i++) {
        GLuint tex = 0;
        glGenTextures(1, &tex);
        glBindTexture(targets[i], tex);
        for (int k = 0; k < 4; k++) {
            GLsizei n = 8 >> k;
            if (targets[i] == GL_TEXTURE_1D)
                glTexImage1D(GL_TEXTURE_1D, k, GL_RGBA8, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
            else if (targets[i] == GL_TEXTURE_3D)
                glTexImage3D(GL_TEXTURE_3D, k, GL_RGBA8, n, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                             NULL);
            else
                for (GLenum f = 0; f < 6; f++)
                    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, k, GL_RGBA8, n, n, 0, GL_RGBA,
                                 GL_UNSIGNED_BYTE, NULL);
        }
        glBindTexture(targets[i], 0);
        adv_texture_lod want = lod_with(1, 3, 0.5f, 1.5f, 0.25f), got;
        assert_int_equal(adv_texture_lod_set(targets[i], tex, &want), ADV_OK);
        assert_int_equal(adv_texture_lod_get(&got, targets[i], tex), ADV_OK);
        assert_memory_equal(&got, &want, sizeof got);
        adv_test_log_clear();
        want.base_level = 4;
        want.max_level = 4;
        assert_int_equal(adv_texture_lod_set(targets[i], tex, &want), ADV_ERR_INVALID_ARGUMENT);
        assert_true(adv_test_log_contains("base_level 4 is not a level"));
        glDeleteTextures(1, &tex);
    }
    adv_test_assert_no_gl_errors(adv_test_ctx(), "other targets");
}

static void expect_refused(GLenum target, GLuint tex, adv_texture_lod lod, const char* message)
{
    adv_texture_lod before, after;
    bool named = glIsTexture(tex);
    if (named)
        assert_int_equal(adv_texture_lod_get(&before, GL_TEXTURE_2D, tex), ADV_OK);
    adv_test_log_clear();
    assert_int_equal(adv_texture_lod_set(target, tex, &lod), ADV_ERR_INVALID_ARGUMENT);
    if (!adv_test_log_contains(message))
        fail_msg("no message containing \"%s\"", message);
    assert_int_equal(adv_test_log_error_count(), 1);
    if (named) {
        assert_int_equal(adv_texture_lod_get(&after, GL_TEXTURE_2D, tex), ADV_OK);
        assert_memory_equal(&before, &after, sizeof after);
    }
}

static void test_bad_parameters_refused(void** state)
{
    (void)state;
    adv_mip_chain chain;
    solid_chain(&chain, 64); /* levels 0..6 */
    GLuint tex = direct_texture(&chain);
    expect_refused(GL_TEXTURE_2D, tex, lod_with(-1, 1000, -1000, 1000, 0),
                   "base_level is negative");
    expect_refused(GL_TEXTURE_2D, tex, lod_with(7, 1000, -1000, 1000, 0),
                   "base_level 7 is not a level");
    expect_refused(GL_TEXTURE_2D, tex, lod_with(3, 2, -1000, 1000, 0),
                   "max_level is below base_level");
    expect_refused(GL_TEXTURE_2D, tex, lod_with(0, 1000, 2, 1, 0), "min_lod is above max_lod");
    expect_refused(GL_TEXTURE_2D, tex, lod_with(0, 1000, NAN, 1, 0), "finite");
    expect_refused(GL_TEXTURE_2D, tex, lod_with(0, 1000, 0, INFINITY, 0), "finite");
    expect_refused(GL_TEXTURE_2D, tex, lod_with(0, 1000, 0, 1, 1e6f), "GL_MAX_TEXTURE_LOD_BIAS");
    expect_refused(GL_TEXTURE_RECTANGLE, tex, adv_texture_lod_default(), "is not GL_TEXTURE_1D");
    expect_refused(GL_TEXTURE_2D, 0, adv_texture_lod_default(), "0 is not a texture name");
    expect_refused(GL_TEXTURE_2D, 4242, adv_texture_lod_default(), "4242 is not a texture name");

    /* Levels 4..6 missing: incomplete with a mipmap filter unless max_level stops at 3. */
    GLuint part = 0;
    glGenTextures(1, &part);
    glBindTexture(GL_TEXTURE_2D, part);
    for (uint32_t k = 0; k < 4; k++)
        glTexImage2D(GL_TEXTURE_2D, (GLint)k, GL_RGBA8, 64 >> k, 64 >> k, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, chain.levels[k].pixels);
    glBindTexture(GL_TEXTURE_2D, 0);
    expect_refused(GL_TEXTURE_2D, part, adv_texture_lod_default(),
                   "level 4 (needed for base_level 0 .. 6) is not defined");
    expect_refused(GL_TEXTURE_2D, part, lod_with(2, 5, -1000, 1000, 0), "level 4");
    assert_int_equal(
        adv_texture_lod_set(GL_TEXTURE_2D, part, &(adv_texture_lod){ 0, 3, -1000, 1000, 0 }),
        ADV_OK);
    assert_draws_lod(part, 16, 3, 1.5, "max_level 3 keeps the partial texture complete");
    set_min_filter(part, GL_LINEAR); /* only the base level matters now */
    adv_texture_lod defaults = adv_texture_lod_default();
    assert_int_equal(adv_texture_lod_set(GL_TEXTURE_2D, part, &defaults), ADV_OK);
    glDeleteTextures(1, &part);
    glDeleteTextures(1, &tex);
    adv_mip_chain_deinit(&chain);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "bad parameters");
}

/* ---- the progressive loader ---------------------------------------------------------------- */

static GLint tex_param(GLuint tex, GLenum pname)
{
    GLint v = 0;
    glBindTexture(GL_TEXTURE_2D, tex);
    glGetTexParameteriv(GL_TEXTURE_2D, pname, &v);
    glBindTexture(GL_TEXTURE_2D, 0);
    return v;
}

/* Texels of levels first .. last of a size x size chain. */
static size_t texels_of_levels(uint32_t size, uint32_t first, uint32_t last)
{
    size_t n = 0;
    for (uint32_t k = first; k <= last; k++) {
        uint32_t w, h;
        adv_mip_level_size(size, size, k, &w, &h);
        n += (size_t)w * h;
    }
    return n;
}

/* What the loader must show with finest complete level f: level f where the drawing's own LOD
 * is finer (drawn 1:1), the natural LOD 2 where f is finer (drawn four times repeated). */
static void assert_shows(GLuint tex, uint32_t f, const char* what)
{
    char buf[96];
    snprintf(buf, sizeof buf, "%s, drawn 1:1 (finest loaded %u)", what, (unsigned)f);
    assert_draws_lod(tex, 1, f, 1.5, buf);
    snprintf(buf, sizeof buf, "%s, drawn at LOD 2 (finest loaded %u)", what, (unsigned)f);
    assert_draws_lod(tex, 4, f > 2 ? f : 2, 1.5, buf);
}

/* One level per step: after step k the finest level is 6 - k, BASE_LEVEL says so, the texels
 * counted are those of levels 6 - k .. 6, and the drawing shows that level and no finer one
 * (a level not loaded would draw black or garbage, not a palette colour). */
static void test_loader_level_per_step(void** state)
{
    (void)state;
    adv_mip_chain chain;
    solid_chain(&chain, 64);
    adv_texture_loader l;
    assert_int_equal(adv_texture_loader_init(&l, &chain, NULL), ADV_OK);
    assert_int_equal(l.level_count, 7);
    assert_int_equal(l.texels_total, texels_of_levels(64, 0, 6));
    for (uint32_t k = 0; k < 7; k++) {
        uint32_t f = 6 - k;
        if (k > 0)
            assert_int_equal(adv_texture_loader_step(&l), texels_of_levels(64, f, f));
        assert_int_equal(l.levels_loaded, k + 1);
        assert_int_equal(adv_texture_loader_finest_level(&l), f);
        assert_int_equal(l.texels_uploaded, texels_of_levels(64, f, 6));
        assert_int_equal(tex_param(l.texture.id, GL_TEXTURE_BASE_LEVEL), (GLint)f);
        assert_int_equal(tex_param(l.texture.id, GL_TEXTURE_MAX_LEVEL), 6);
        assert_shows(l.texture.id, f, "level per step");
    }
    assert_true(adv_texture_loader_done(&l));
    assert_int_equal(adv_texture_loader_step(&l), 0);
    assert_int_equal(l.texels_uploaded, l.texels_total);
    adv_texture_loader_deinit(&l);
    assert_int_equal(l.texture.id, 0);
    adv_texture_loader_deinit(&l); /* twice: safe */
    adv_mip_chain_deinit(&chain);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "level per step");
}

/* A budget of 100 texels a step splits levels across steps (partial rows included): the count
 * grows by exactly 100 a step, and a level is drawn only once all its texels are there. */
static void test_loader_budget_splits_levels(void** state)
{
    (void)state;
    adv_mip_chain chain;
    solid_chain(&chain, 64);
    adv_texture_loader l;
    assert_int_equal(
        adv_texture_loader_init(&l, &chain, &(adv_texture_loader_desc){ .texels_per_step = 100 }),
        ADV_OK);
    size_t total = texels_of_levels(64, 0, 6), steps = 0;
    while (l.texels_uploaded < total) {
        size_t before = l.texels_uploaded, want = before + 100 < total ? 100 : total - before;
        assert_int_equal(adv_texture_loader_step(&l), want);
        steps++;
        assert_int_equal(l.texels_uploaded, 1 + steps * 100 < total ? 1 + steps * 100 : total);
        uint32_t f = 6; /* the finest level whose texels, with all coarser ones, are counted */
        while (f > 0 && texels_of_levels(64, f - 1, 6) <= l.texels_uploaded)
            f--;
        assert_int_equal(adv_texture_loader_finest_level(&l), f);
        assert_int_equal(l.partial_texels, l.texels_uploaded - texels_of_levels(64, f, 6));
        if (steps % 5 == 1 || l.partial_texels != 0)
            assert_shows(l.texture.id, f, "budget 100");
    }
    assert_int_equal(steps, (total - 1 + 99) / 100);
    assert_true(adv_texture_loader_done(&l));
    adv_texture_loader_deinit(&l);
    adv_mip_chain_deinit(&chain);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "budget");
}

/* lod_ramp 0.25: MIN_LOD holds the previous level and eases a quarter level a step, so the
 * drawing (1:1, LOD below every level) is the blend at the shown level, never a jump. */
static void test_loader_ramp_eases_min_lod(void** state)
{
    (void)state;
    adv_mip_chain chain;
    solid_chain(&chain, 64);
    adv_texture_loader l;
    assert_int_equal(
        adv_texture_loader_init(&l, &chain, &(adv_texture_loader_desc){ .lod_ramp = 0.25f }),
        ADV_OK);
    double shown = 6;
    int steps = 0;
    while (!adv_texture_loader_done(&l)) {
        adv_texture_loader_step(&l);
        steps++;
        uint32_t f = adv_texture_loader_finest_level(&l);
        shown = fmax(shown - 0.25, f);
        assert_float_equal(l.shown_level, shown, 1e-6);
        adv_texture_lod got;
        assert_int_equal(adv_texture_lod_get(&got, GL_TEXTURE_2D, l.texture.id), ADV_OK);
        assert_int_equal(got.base_level, (int32_t)f);
        assert_float_equal(got.min_lod, shown - f, 1e-6);
        char what[64];
        snprintf(what, sizeof what, "ramp step %d (shown level %.2f)", steps, shown);
        assert_draws_lod(l.texture.id, 1, shown, 2.5, what);
        assert_true(steps < 100);
    }
    assert_int_equal(steps, 24); /* 6 levels at a quarter level a step */
    adv_texture_loader_deinit(&l);
    adv_mip_chain_deinit(&chain);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "ramp");
}

/* A detailed, non-square, non-power-of-two chain (filtered by adv_mip_generate), loaded with
 * an odd budget and a ramp: every level read back equals the chain's, and a tilted plane drawn
 * with it equals the one drawn with a direct upload of every level, pixel for pixel. */
static void test_loader_result_equals_full_upload(void** state)
{
    (void)state;
    adv_image img = { 0 };
    assert_int_equal(adv_image_init(&img, 100, 60, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    for (uint32_t y = 0; y < 60; y++)
        for (uint32_t x = 0; x < 100; x++) {
            uint8_t* p = adv_image_row_u8(&img, y) + 4 * x;
            p[0] = (uint8_t)((x * 37 + y * 91) % 251), p[1] = (uint8_t)((x * y) % 256);
            p[2] = (uint8_t)(x % 7 == 0 || y % 5 == 0 ? 255 : 40), p[3] = 255;
        }
    adv_mip_chain chain;
    assert_int_equal(adv_mip_generate(&chain, &img, NULL), ADV_OK);
    adv_texture_loader l;
    assert_int_equal(adv_texture_loader_init(&l, &chain,
                                             &(adv_texture_loader_desc){ .texels_per_step = 777,
                                                                         .lod_ramp = 0.5f,
                                                                         .label = "lod test" }),
                     ADV_OK);
    int steps = 0;
    while (!adv_texture_loader_done(&l) && steps < 100) {
        adv_texture_loader_step(&l);
        steps++;
    }
    /* 7981 texels in 7 levels: 1 at init, 11 steps of 777 (the last shorter); the ramp from
     * level 6 at half a level a step then needs one step more. */
    assert_int_equal(steps, 12);
    GLuint ref = direct_texture(&chain);
    glBindTexture(GL_TEXTURE_2D, l.texture.id);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (uint32_t k = 0; k < chain.level_count; k++) {
        adv_image got = { 0 };
        assert_int_equal(adv_image_init(&got, chain.levels[k].width, chain.levels[k].height, 4,
                                        ADV_PIXEL_U8, NULL),
                         ADV_OK);
        glGetTexImage(GL_TEXTURE_2D, (GLint)k, GL_RGBA, GL_UNSIGNED_BYTE, got.pixels);
        adv_test_assert_images_close("texture_lod-level", &got, &chain.levels[k], 0);
        adv_image_deinit(&got);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glBindTexture(GL_TEXTURE_2D, 0);
    adv_image a = { 0 }, b = { 0 };
    draw(l.texture.id, 3, true, &a);
    draw(ref, 3, true, &b);
    assert_false(adv_image_is_uniform(&a));
    adv_test_assert_images_close("texture_lod-loaded-vs-direct", &a, &b, 0);
    adv_image_deinit(&a);
    adv_image_deinit(&b);
    glDeleteTextures(1, &ref);
    adv_texture_loader_deinit(&l);
    adv_mip_chain_deinit(&chain);
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "equals full upload");
}

/* Level k of tex read as `channels` channels of the chain's pixel type. */
static void assert_levels_equal(GLuint tex, const adv_mip_chain* c, const char* what)
{
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (uint32_t k = 0; k < c->level_count; k++) {
        const adv_image* want = &c->levels[k];
        adv_image got = { 0 };
        assert_int_equal(
            adv_image_init(&got, want->width, want->height, want->channels, want->type, NULL),
            ADV_OK);
        GLenum format = want->channels == 1 ? GL_RED : want->channels == 3 ? GL_RGB : GL_RGBA;
        glGetTexImage(GL_TEXTURE_2D, (GLint)k, format,
                      want->type == ADV_PIXEL_F32 ? GL_FLOAT : GL_UNSIGNED_BYTE, got.pixels);
        char name[64];
        snprintf(name, sizeof name, "texture_lod-%s-level%u", what, (unsigned)k);
        adv_test_assert_images_close(name, &got, want, 0);
        adv_image_deinit(&got);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glBindTexture(GL_TEXTURE_2D, 0);
}

/* A grey float chain of odd widths (spans that start and end inside rows) and an sRGB RGB
 * chain arrive exactly, in the formats advgl/texture.h uses (and GL_SRGB8). */
static void test_loader_formats(void** state)
{
    (void)state;
    adv_image grey = { 0 }, rgb = { 0 };
    assert_int_equal(adv_image_init(&grey, 37, 5, 1, ADV_PIXEL_F32, NULL), ADV_OK);
    assert_int_equal(adv_image_init(&rgb, 20, 33, 3, ADV_PIXEL_U8, NULL), ADV_OK);
    for (uint32_t y = 0; y < 5; y++)
        for (uint32_t x = 0; x < 37; x++)
            adv_image_row_f32(&grey, y)[x] = (float)((x * 7 + y * 13) % 17) / 16.0f - 0.25f;
    for (uint32_t y = 0; y < 33; y++)
        for (uint32_t x = 0; x < 60; x++)
            adv_image_row_u8(&rgb, y)[x] = (uint8_t)(x * 41 + y * 7);
    adv_mip_chain gc, rc;
    assert_int_equal(
        adv_mip_generate(&gc, &grey, &(adv_mip_desc){ .filter = ADV_MIP_FILTER_CUBIC }), ADV_OK);
    assert_int_equal(adv_mip_generate(&rc, &rgb, &(adv_mip_desc){ .srgb = true }), ADV_OK);
    adv_texture_loader lg, lr;
    assert_int_equal(
        adv_texture_loader_init(&lg, &gc, &(adv_texture_loader_desc){ .texels_per_step = 7 }),
        ADV_OK);
    assert_int_equal(
        adv_texture_loader_init(&lr, &rc,
                                &(adv_texture_loader_desc){ .texels_per_step = 50, .srgb = true }),
        ADV_OK);
    while (!adv_texture_loader_done(&lg))
        assert_true(adv_texture_loader_step(&lg) <= 7);
    while (!adv_texture_loader_done(&lr))
        adv_texture_loader_step(&lr);
    assert_int_equal(lg.texels_uploaded, lg.texels_total);
    assert_levels_equal(lg.texture.id, &gc, "grey-f32");
    assert_levels_equal(lr.texture.id, &rc, "srgb-rgb");
    GLint internal = 0;
    glBindTexture(GL_TEXTURE_2D, lr.texture.id);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &internal);
    assert_int_equal(internal, GL_SRGB8);
    glBindTexture(GL_TEXTURE_2D, lg.texture.id);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &internal);
    assert_int_equal(internal, GL_R32F);
    glBindTexture(GL_TEXTURE_2D, 0);
    adv_texture_loader_deinit(&lg);
    adv_texture_loader_deinit(&lr);
    adv_mip_chain_deinit(&gc);
    adv_mip_chain_deinit(&rc);
    adv_image_deinit(&grey);
    adv_image_deinit(&rgb);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "formats");
}

/* finish loads the rest at once; the caller's binding and unpack state survive every call. */
static void test_loader_finish_and_state(void** state)
{
    (void)state;
    adv_mip_chain chain;
    solid_chain(&chain, 32);
    GLuint other = 0;
    glGenTextures(1, &other);
    glBindTexture(GL_TEXTURE_2D, other);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 3);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    adv_texture_loader l;
    assert_int_equal(
        adv_texture_loader_init(
            &l, &chain, &(adv_texture_loader_desc){ .texels_per_step = 5, .lod_ramp = 1.0f }),
        ADV_OK);
    assert_int_equal(adv_texture_loader_step(&l), 5);
    adv_texture_loader_finish(&l);
    assert_true(adv_texture_loader_done(&l));
    assert_int_equal(l.texels_uploaded, texels_of_levels(32, 0, 5));
    GLint v = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    assert_int_equal(v, (GLint)other);
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &v);
    assert_int_equal(v, 8);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &v);
    assert_int_equal(v, 3);
    glGetIntegerv(GL_UNPACK_SKIP_ROWS, &v);
    assert_int_equal(v, 2);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    assert_draws_lod(l.texture.id, 4, 1, 1.5, "finished: level 1 at LOD 1"); /* 32 x 4 / 64 px */
    glDeleteTextures(1, &other);
    adv_texture_loader_deinit(&l);
    adv_mip_chain_deinit(&chain);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "finish");
}

static void expect_loader_refused(const adv_mip_chain* c, const adv_texture_loader_desc* d,
                                  const char* message)
{
    adv_texture_loader l;
    memset(&l, 0xab, sizeof l);
    adv_test_log_clear();
    assert_int_equal(adv_texture_loader_init(&l, c, d), ADV_ERR_INVALID_ARGUMENT);
    if (!adv_test_log_contains(message))
        fail_msg("no message containing \"%s\"", message);
    assert_int_equal(adv_test_log_error_count(), 1);
    assert_int_equal(l.texture.id, 0);
    assert_null(l.chain);
}

static void test_loader_bad_input_refused(void** state)
{
    (void)state;
    adv_mip_chain chain;
    solid_chain(&chain, 16); /* 5 levels */
    adv_mip_chain empty = { 0 };
    expect_loader_refused(&empty, NULL, "the chain is empty");
    chain.level_count = 3;
    expect_loader_refused(&chain, NULL, "the chain has 3 levels; a 16x16 level 0 needs 5");
    chain.level_count = 5;
    adv_image keep = chain.levels[2];
    assert_int_equal(adv_image_init(&chain.levels[2], 4, 3, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    expect_loader_refused(&chain, NULL, "chain level 2 is not of GL's size");
    adv_image_deinit(&chain.levels[2]);
    assert_int_equal(adv_image_init(&chain.levels[2], 4, 4, 3, ADV_PIXEL_U8, NULL), ADV_OK);
    expect_loader_refused(&chain, NULL, "chain level 2 differs from level 0");
    adv_image_deinit(&chain.levels[2]);
    chain.levels[2] = keep;
    expect_loader_refused(&chain, &(adv_texture_loader_desc){ .lod_ramp = 2 },
                          "lod_ramp 2 is not in [0, 1]");
    expect_loader_refused(&chain, &(adv_texture_loader_desc){ .lod_ramp = NAN },
                          "is not in [0, 1]");
    adv_image grey = { 0 };
    assert_int_equal(adv_image_init(&grey, 8, 8, 1, ADV_PIXEL_U8, NULL), ADV_OK);
    adv_mip_chain grey_chain;
    assert_int_equal(adv_mip_generate(&grey_chain, &grey, NULL), ADV_OK);
    expect_loader_refused(&grey_chain, &(adv_texture_loader_desc){ .srgb = true },
                          "srgb needs a U8 RGB or RGBA chain");
    adv_mip_chain_deinit(&grey_chain);
    adv_image_deinit(&grey);
    adv_mip_chain_deinit(&chain);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "loader errors");
}

static void test_release(void** state)
{
    (void)state;
    rig_release();
    adv_test_assert_no_gl_errors(adv_test_ctx(), "release");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_clamps_pick_the_expected_level),
        cmocka_unit_test(test_fractional_min_lod_blends_two_levels),
        cmocka_unit_test(test_get_reads_back_what_set_wrote),
        cmocka_unit_test(test_bad_parameters_refused),
        cmocka_unit_test(test_other_targets),
        cmocka_unit_test(test_loader_level_per_step),
        cmocka_unit_test(test_loader_budget_splits_levels),
        cmocka_unit_test(test_loader_ramp_eases_min_lod),
        cmocka_unit_test(test_loader_result_equals_full_upload),
        cmocka_unit_test(test_loader_formats),
        cmocka_unit_test(test_loader_finish_and_state),
        cmocka_unit_test(test_loader_bad_input_refused),
        cmocka_unit_test(test_release),
    };
    return cmocka_run_group_tests(tests, adv_test_gl_setup, adv_test_gl_teardown);
}
