/* Texture mosaics (course 5.9) on GL: every image of a mosaic drawn through the atlas and its
 * texture matrix equals the image drawn alone from a texture of its own (its own mipmap
 * levels, its own wrap mode) within 1/255, at every level the mosaic keeps apart: flat quads
 * minified to each level and in between, and a plane in perspective whose footprint sweeps
 * every level. Negative control: one level more, filtered from the atlas the way
 * glGenerateMipmap would, bleeds the neighbours into the image's edges. Also the texture's
 * levels and GL_TEXTURE_MAX_LEVEL, and an sRGB refusal. */
#include "advgl_test.h"

#include <advgl/mipmap.h>
#include <advgl/mosaic_gl.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { VW = 96, VH = 96, N = 10, LEVELS = 4 };
static const float MAGNIFIED = -100.0f;

static const uint32_t sizes[N][2] = { { 32, 32 }, { 16, 16 }, { 64, 16 }, { 8, 8 },   { 24, 40 },
                                      { 48, 32 }, { 16, 48 }, { 40, 24 }, { 56, 56 }, { 8, 32 } };

static uint32_t lcg(uint32_t* s)
{
    *s = *s * 1664525u + 1013904223u;
    return *s >> 8;
}

/* A distinct base colour per image with noise on it, opaque: a neighbour's texels that
 * leak in are visible. */
static adv_image make_image(int i)
{
    adv_image img;
    assert_int_equal(adv_image_init(&img, sizes[i][0], sizes[i][1], 4, ADV_PIXEL_U8, NULL),
                     ADV_OK);
    uint32_t seed = 77u + (uint32_t)i;
    int base[3] = { (i * 97) % 200 + 28, (i * 57 + 90) % 200 + 28, (i * 151 + 40) % 200 + 28 };
    for (uint32_t y = 0; y < img.height; y++)
        for (uint32_t x = 0; x < img.width; x++) {
            uint8_t* p = adv_image_row_u8(&img, y) + 4 * x;
            for (int c = 0; c < 3; c++)
                p[c] = (uint8_t)(base[c] + (int)(lcg(&seed) % 57) - 28);
            p[3] = 255;
        }
    return img;
}

static adv_mip_wrap wrap_of(int i) { return i % 3 == 1 ? ADV_MIP_WRAP_REPEAT : ADV_MIP_WRAP_CLAMP; }

/* The image alone: its own levels 0 .. levels - 1 (advgl/mipmap.h, its wrap mode), that
 * MAX_LEVEL, that GL wrap mode. */
static GLuint alone_texture(const adv_image* img, adv_mip_wrap wrap, uint32_t levels)
{
    adv_mip_chain chain;
    assert_int_equal(adv_mip_generate(&chain, img, &(adv_mip_desc){ .wrap = wrap }), ADV_OK);
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (uint32_t k = 0; k < levels; k++)
        glTexImage2D(GL_TEXTURE_2D, (GLint)k, GL_RGBA8, (GLsizei)chain.levels[k].width,
                     (GLsizei)chain.levels[k].height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     chain.levels[k].pixels);
    GLint w = wrap == ADV_MIP_WRAP_REPEAT ? GL_REPEAT : GL_CLAMP_TO_EDGE;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, w);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, w);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, (GLint)levels - 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                    levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, 0);
    adv_mip_chain_deinit(&chain);
    return t;
}

typedef struct fixture {
    adv_image imgs[N];
    adv_mosaic_image in[N];
    adv_mosaic m;
    adv_mosaic_gl g;
    adv_classic classic;
    adv_target target;
} fixture;

static void fixture_init(fixture* f)
{
    for (int i = 0; i < N; i++) {
        f->imgs[i] = make_image(i);
        f->in[i] = (adv_mosaic_image){ &f->imgs[i], wrap_of(i) };
    }
    assert_int_equal(adv_mosaic_build(&f->m, f->in, N, &(adv_mosaic_desc){ .levels = LEVELS }),
                     ADV_OK);
    assert_int_equal(f->m.chain.level_count, LEVELS);
    assert_int_equal(adv_mosaic_gl_init(&f->g, &f->m, &(adv_mosaic_gl_desc){ .label = "mosaic" }),
                     ADV_OK);
    adv_classic_init(&f->classic);
    assert_int_equal(adv_target_init(&f->target, &(adv_target_desc){ .width = VW, .height = VH }),
                     ADV_OK);
}

static void fixture_deinit(fixture* f)
{
    adv_target_deinit(&f->target);
    adv_classic_deinit(&f->classic);
    adv_mosaic_gl_deinit(&f->g);
    adv_mosaic_deinit(&f->m);
    for (int i = 0; i < N; i++)
        adv_image_deinit(&f->imgs[i]);
}

/* A quad with corners p[4][3], texture coordinates (0,0) (1,0) (1,1) (0,1). */
static void quad_mesh(adv_gl_mesh* mesh, const float p[12])
{
    static const float st[8] = { 0, 0, 1, 0, 1, 1, 0, 1 };
    static const uint32_t idx[6] = { 0, 1, 2, 0, 2, 3 };
    assert_int_equal(adv_gl_mesh_init(mesh, &(adv_gl_mesh_desc){ .positions = p,
                                                                 .texcoords = st,
                                                                 .vertex_count = 4,
                                                                 .indices = idx,
                                                                 .index_count = 6 }),
                     ADV_OK);
}

/* GL_TEXTURE_MIN_LOD of texture t (-1000 is GL's default). */
static void set_min_lod(GLuint t, float lod)
{
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, lod);
    glBindTexture(GL_TEXTURE_2D, 0);
}

/* Draw mesh with texture `alone` (id != 0) or through the mosaic's image i, with the
 * texture's GL_TEXTURE_MIN_LOD at min_lod (< 0: GL's default); read it back. */
static adv_image draw(fixture* f, const adv_classic_state* base, const adv_gl_mesh* mesh,
                      GLuint alone, const adv_mosaic_gl* g, int i, float min_lod)
{
    GLuint tex = alone ? alone : g->texture.id;
    set_min_lod(tex, min_lod < 0 ? -1000.0f : min_lod);
    adv_target_bind(&f->target);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    adv_classic_state st = *base;
    if (alone) {
        st.texture_target = ADV_TEXTURE_2D;
        st.texture = alone;
        assert_int_equal(adv_classic_draw(&f->classic, &st, mesh), ADV_OK);
    } else {
        assert_int_equal(adv_mosaic_draw(g, &f->m, (size_t)i, &f->classic, &st, mesh), ADV_OK);
    }
    adv_image out;
    assert_int_equal(adv_target_read(&f->target, &out, ADV_PIXEL_U8), ADV_OK);
    set_min_lod(tex, -1000.0f);
    return out;
}

static double max_diff(const adv_image* a, const adv_image* b)
{
    adv_image_comparison c;
    assert_int_equal(adv_image_compare(&c, a, b, 1.0 / 255.0), ADV_OK);
    return c.max_abs_diff;
}

/* The scenes: flat quads in pixels (orthographic) at lambda (the image's size times
 * 2^-lambda), offset by a fraction of a pixel so edge pixels sample across the border; the
 * image magnified to fill most of the viewport (with GL_TEXTURE_MIN_LOD k every pixel reads
 * level k, so the level's edges and what lies beyond them are spread over many pixels); and a
 * plane in perspective. */
static void flat_scene(adv_classic_state* st, float p[12], const adv_image* img, float lambda)
{
    adv_classic_state_default(st);
    st->texenv = ADV_TEXENV_REPLACE;
    glm_ortho(0, VW, 0, VH, -1, 1, st->projection);
    float s = exp2f(-lambda), w = (float)img->width * s, h = (float)img->height * s;
    if (lambda == MAGNIFIED) {
        float big = (float)(img->width > img->height ? img->width : img->height);
        w = 88.0f * (float)img->width / big;
        h = 88.0f * (float)img->height / big;
    }
    float x0 = 3.3f, y0 = 2.7f;
    const float q[12] = { x0, y0, 0, x0 + w, y0, 0, x0 + w, y0 + h, 0, x0, y0 + h, 0 };
    memcpy(p, q, sizeof q);
}

static void perspective_scene(adv_classic_state* st, float p[12])
{
    adv_classic_state_default(st);
    st->texenv = ADV_TEXENV_REPLACE;
    glm_perspective(glm_rad(50.0f), 1.0f, 0.05f, 100.0f, st->projection);
    glm_lookat((vec3){ 0.1f, 0.35f, 0.6f }, (vec3){ 0, 0, -6 }, (vec3){ 0, 1, 0 }, st->modelview);
    const float q[12] = { -0.9f, 0, 0.4f, 0.9f, 0, 0.4f, 0.9f, 0, -14.0f, -0.9f, 0, -14.0f };
    memcpy(p, q, sizeof q);
}

static void test_every_image_equals_it_drawn_alone(void** state)
{
    (void)state;
    fixture f;
    fixture_init(&f);
    double worst = 0;
    int scenes = 0;
    for (int i = 0; i < N; i++) {
        GLuint alone = alone_texture(&f.imgs[i], wrap_of(i), LEVELS);
        /* magnified at each level; flat at each level, halfway between levels and beyond
         * the last (clamped); in perspective */
        const float lambdas[] = { 0.0f, 0.5f, 1.0f, 1.5f, 2.0f, 2.5f, 3.0f, 3.6f };
        enum { FLAT = sizeof lambdas / sizeof lambdas[0] };
        for (int k = 0; k < LEVELS + FLAT + 1; k++) {
            adv_classic_state st;
            float p[12], lod = -1;
            if (k < LEVELS) {
                flat_scene(&st, p, &f.imgs[i], MAGNIFIED);
                lod = (float)k;
            } else if (k < LEVELS + FLAT) {
                flat_scene(&st, p, &f.imgs[i], lambdas[k - LEVELS]);
            } else {
                perspective_scene(&st, p);
            }
            adv_gl_mesh mesh;
            quad_mesh(&mesh, p);
            adv_image a = draw(&f, &st, &mesh, alone, NULL, i, lod);
            adv_image b = draw(&f, &st, &mesh, 0, &f.g, i, lod);
            double d = max_diff(&a, &b);
            if (d > 1.0 / 255.0 + 1e-6) {
                char name[64];
                snprintf(name, sizeof name, "mosaic_image%d_scene%d", i, k);
                adv_test_save_failure(name, &b, &a, 1.0 / 255.0);
                fail_msg("image %d (%ux%u, %s) scene %d: atlas differs from alone by %.1f/255", i,
                         f.imgs[i].width, f.imgs[i].height,
                         wrap_of(i) == ADV_MIP_WRAP_REPEAT ? "repeat" : "clamp", k, d * 255);
            }
            worst = d > worst ? d : worst;
            scenes++;
            adv_image_deinit(&a);
            adv_image_deinit(&b);
            adv_gl_mesh_deinit(&mesh);
        }
        glDeleteTextures(1, &alone);
    }
    print_message("%d images x scenes: %d draws, largest difference %.1f/255\n", N, scenes,
                  worst * 255);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "mosaic draws");
    fixture_deinit(&f);
}

/* One level more than the border allows: the mosaic's levels plus level LEVELS filtered from
 * atlas level LEVELS - 1 itself (glGenerateMipmap's way, border and neighbours included),
 * against the image alone with LEVELS + 1 levels, both read at level LEVELS (MIN_LOD)
 * magnified. The same draw on the safe textures (MAX_LEVEL LEVELS - 1 clamps it) agrees. */
static void test_one_level_beyond_bleeds(void** state)
{
    (void)state;
    fixture f;
    fixture_init(&f);
    adv_image extra;
    assert_int_equal(adv_mip_level(&extra, &f.m.chain.levels[LEVELS - 1], 1,
                                   &(adv_mip_desc){ .wrap = ADV_MIP_WRAP_CLAMP }),
                     ADV_OK);
    adv_mosaic_gl beyond;
    assert_int_equal(adv_mosaic_gl_init(&beyond, &f.m, NULL), ADV_OK);
    glBindTexture(GL_TEXTURE_2D, beyond.texture.id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, LEVELS, GL_RGBA8, (GLsizei)extra.width, (GLsizei)extra.height, 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, extra.pixels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, LEVELS);
    glBindTexture(GL_TEXTURE_2D, 0);
    int bled = 0;
    double safe_worst = 0, beyond_worst = 0;
    for (int i = 0; i < N; i++) {
        if (sizes[i][0] % (1u << LEVELS) || sizes[i][1] % (1u << LEVELS))
            continue; /* the image alone has no exact level LEVELS to compare with */
        GLuint alone = alone_texture(&f.imgs[i], wrap_of(i), LEVELS + 1);
        GLuint alone_safe = alone_texture(&f.imgs[i], wrap_of(i), LEVELS);
        adv_classic_state st;
        float p[12];
        flat_scene(&st, p, &f.imgs[i], MAGNIFIED);
        adv_gl_mesh mesh;
        quad_mesh(&mesh, p);
        adv_image a = draw(&f, &st, &mesh, alone, NULL, i, LEVELS);
        adv_image b = draw(&f, &st, &mesh, 0, &beyond, i, LEVELS);
        double d = max_diff(&a, &b);
        beyond_worst = d > beyond_worst ? d : beyond_worst;
        bled += d > 3.0 / 255.0;
        /* the same draw clamped to the safe levels agrees */
        adv_image c = draw(&f, &st, &mesh, alone_safe, NULL, i, LEVELS - 1);
        adv_image e = draw(&f, &st, &mesh, 0, &f.g, i, LEVELS - 1);
        double ds = max_diff(&c, &e);
        safe_worst = ds > safe_worst ? ds : safe_worst;
        assert_true(ds <= 1.0 / 255.0 + 1e-6);
        print_message("image %d (%ux%u): level %d differs by %.0f/255 (level %d: "
                      "%.0f/255)\n",
                      i, sizes[i][0], sizes[i][1], LEVELS, d * 255, LEVELS - 1, ds * 255);
        adv_image_deinit(&a);
        adv_image_deinit(&b);
        adv_image_deinit(&c);
        adv_image_deinit(&e);
        adv_gl_mesh_deinit(&mesh);
        glDeleteTextures(1, &alone);
        glDeleteTextures(1, &alone_safe);
    }
    print_message("level %d bleeds in %d images (up to %.0f/255); level %d at most %.1f/255\n",
                  LEVELS, bled, beyond_worst * 255, LEVELS - 1, safe_worst * 255);
    assert_true(bled >= 3);
    adv_mosaic_gl_deinit(&beyond);
    adv_image_deinit(&extra);
    fixture_deinit(&f);
}

/* The object's own texture matrix applies first: flipped and shifted coordinates within
 * [0, 1] draw through the atlas as they draw alone. */
static void test_own_texture_matrix_applies_first(void** state)
{
    (void)state;
    fixture f;
    fixture_init(&f);
    for (int i = 0; i < 3; i++) {
        GLuint alone = alone_texture(&f.imgs[i], wrap_of(i), LEVELS);
        adv_classic_state st;
        float p[12];
        flat_scene(&st, p, &f.imgs[i], MAGNIFIED);
        /* u' = 1 - u, v' = 0.25 + v / 2 */
        glm_mat4_identity(st.texture_matrix);
        st.texture_matrix[0][0] = -1.0f;
        st.texture_matrix[3][0] = 1.0f;
        st.texture_matrix[1][1] = 0.5f;
        st.texture_matrix[3][1] = 0.25f;
        adv_gl_mesh mesh;
        quad_mesh(&mesh, p);
        adv_image a = draw(&f, &st, &mesh, alone, NULL, i, 1.0f);
        adv_image b = draw(&f, &st, &mesh, 0, &f.g, i, 1.0f);
        adv_test_assert_images_close("mosaic_own_matrix", &b, &a, 1.0 / 255.0);
        adv_image_deinit(&a);
        adv_image_deinit(&b);
        adv_gl_mesh_deinit(&mesh);
        glDeleteTextures(1, &alone);
    }
    fixture_deinit(&f);
}

static void test_texture_levels(void** state)
{
    (void)state;
    fixture f;
    fixture_init(&f);
    glBindTexture(GL_TEXTURE_2D, f.g.texture.id);
    GLint max = -1, base = -1, min = 0, w0 = 0, w3 = 0;
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, &max);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, &base);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &min);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w0);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, LEVELS - 1, GL_TEXTURE_WIDTH, &w3);
    glBindTexture(GL_TEXTURE_2D, 0);
    assert_int_equal(max, LEVELS - 1);
    assert_int_equal(f.g.max_level, LEVELS - 1);
    assert_int_equal(base, 0);
    assert_int_equal(min, GL_LINEAR_MIPMAP_LINEAR);
    assert_int_equal(w0, (GLint)f.m.width);
    assert_int_equal(w3, (GLint)(f.m.width >> (LEVELS - 1)));
    /* an sRGB mosaic of grey images is refused */
    adv_test_log_clear();
    adv_image grey;
    assert_int_equal(adv_image_init(&grey, 8, 8, 1, ADV_PIXEL_U8, NULL), ADV_OK);
    adv_mosaic gm;
    assert_int_equal(adv_mosaic_build(&gm, &(adv_mosaic_image){ &grey, 0 }, 1,
                                      &(adv_mosaic_desc){ .srgb = true }),
                     ADV_OK);
    adv_mosaic_gl gg;
    adv_test_expect_invalid(adv_mosaic_gl_init(&gg, &gm, NULL), "sRGB");
    assert_int_equal(gg.texture.id, 0);
    adv_mosaic_gl_deinit(&gg);
    adv_mosaic_deinit(&gm);
    adv_image_deinit(&grey);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "mosaic texture");
    fixture_deinit(&f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_image_equals_it_drawn_alone),
        cmocka_unit_test(test_one_level_beyond_bleeds),
        cmocka_unit_test(test_own_texture_matrix_applies_first),
        cmocka_unit_test(test_texture_levels),
    };
    return cmocka_run_group_tests(tests, adv_test_gl_setup, adv_test_gl_teardown);
}
