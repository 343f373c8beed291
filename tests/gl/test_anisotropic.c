/* The course's anisotropic filtering (5.4) on GL: the packed set drawn through the texture
 * matrix reproduces the chosen image texel for texel; and the runway at a grazing angle,
 * drawn without mipmaps, with isotropic trilinear mipmaps, with the course's method and with
 * the anisotropic filtering extension, each compared with a heavily supersampled reference
 * (4 x 4 times the resolution, 16 jittered frames: 256 samples per pixel of the plain
 * bilinear texture, no mipmaps) -- the course's method must be closer than both isotropic
 * mipmapping (which blurs across the runway) and no mipmaps (which alias). */
#include "advgl_test.h"

#include <advgl/anisotropic_gl.h>
#include <advgl/jitter.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

enum {
    W = 256,
    H = 128,
    SUPER = 4,
    JITTERS = 16,
    TEX = 128,
    PER_REPEAT = 4,
    SEGMENTS = 24 * PER_REPEAT
};

static const float FOVY = 40.0f, NEAR_PLANE = 0.1f, FAR_PLANE = 200.0f;

/* ---- the set through the texture matrix --------------------------------------------------- */

/* A quad filling a w x h viewport, texture coordinates 0..1: a 64 x 64 texture drawn at
 * 64 x 16 chooses image (0, 2), and every pixel centre lands on a texel centre of it. */
static void check_drawn_image(adv_classic* c, const adv_aniso_gl* gl, const adv_ripmap* rm, int w,
                              int h, uint32_t want_i, uint32_t want_j)
{
    const float pos[] = { -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0 };
    const float st[] = { 0, 0, 1, 0, 1, 1, 0, 1 };
    adv_aniso_mesh mesh;
    assert_int_equal(adv_aniso_mesh_init(&mesh, pos, st, 1, 4), ADV_OK);
    adv_target t;
    assert_int_equal(adv_target_init(&t, &(adv_target_desc){ .width = w, .height = h }), ADV_OK);
    adv_target_bind(&t);
    adv_classic_state s;
    adv_classic_state_default(&s);
    s.texenv = ADV_TEXENV_REPLACE;
    assert_int_equal(adv_aniso_draw(gl, c, &s, &mesh, NULL), ADV_OK);
    assert_int_equal(mesh.choices[0].i, want_i);
    assert_int_equal(mesh.choices[0].j, want_j);
    adv_image got, want;
    assert_int_equal(adv_target_read(&t, &got, ADV_PIXEL_U8), ADV_OK);
    adv_image_flip_rows(&got); /* row 0 = window bottom = t 0 = the image's row 0 */
    assert_int_equal(adv_ripmap_image(&want, rm, want_i, want_j), ADV_OK);
    adv_test_assert_images_close("aniso_drawn_image", &got, &want, 1.0 / 255.0);
    adv_image_deinit(&got);
    adv_image_deinit(&want);
    adv_target_deinit(&t);
    adv_aniso_mesh_deinit(&mesh);
}

static void test_texture_matrix_selects_the_image(void** state)
{
    (void)state;
    adv_image img;
    assert_int_equal(adv_aniso_runway_texture(&img, 64), ADV_OK);
    adv_ripmap rm;
    assert_int_equal(adv_ripmap_generate(&rm, &img, NULL), ADV_OK);
    adv_aniso_gl gl;
    assert_int_equal(adv_aniso_gl_init(&gl, &rm), ADV_OK);
    adv_classic c;
    adv_classic_init(&c);
    check_drawn_image(&c, &gl, &rm, 64, 16, 0, 2);
    check_drawn_image(&c, &gl, &rm, 8, 32, 3, 1);
    check_drawn_image(&c, &gl, &rm, 64, 64, 0, 0);
    adv_classic_deinit(&c);
    adv_aniso_gl_deinit(&gl);
    adv_ripmap_deinit(&rm);
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "texture matrix");
}

/* ---- the runway ---------------------------------------------------------------------------- */

typedef enum method { NONE, ISOTROPIC, COURSE, EXTENSION, METHOD_COUNT } method;
static const char* const method_names[METHOD_COUNT] = { "no mipmaps", "isotropic trilinear",
                                                        "course (rip-map)", "extension 16x" };
static const char* const method_files[METHOD_COUNT] = { "aniso_none", "aniso_isotropic",
                                                        "aniso_course", "aniso_extension" };

typedef struct scene {
    adv_classic classic;
    adv_aniso_mesh runway;
    adv_texture plain, mipmapped, extension;
    adv_ripmap rm;
    adv_aniso_gl set;
    mat4 view;
} scene;

static void scene_init(scene* sc)
{
    adv_image img;
    assert_int_equal(adv_aniso_runway_texture(&img, TEX), ADV_OK);
    assert_int_equal(adv_texture_init(&sc->plain, &img, &(adv_texture_desc){ .label = "plain" }),
                     ADV_OK);
    assert_int_equal(adv_texture_init(&sc->mipmapped, &img, &(adv_texture_desc){ .mipmaps = true }),
                     ADV_OK);
    assert_int_equal(adv_texture_init(&sc->extension, &img, &(adv_texture_desc){ .mipmaps = true }),
                     ADV_OK);
    assert_int_equal(adv_ripmap_generate(&sc->rm, &img, NULL), ADV_OK);
    assert_int_equal(adv_aniso_gl_init(&sc->set, &sc->rm), ADV_OK);
    adv_image_deinit(&img);
    float pos[SEGMENTS * 12], st[SEGMENTS * 8];
    adv_aniso_runway_quads(pos, st, SEGMENTS, 1.0f, 2.0f / PER_REPEAT, PER_REPEAT);
    assert_int_equal(adv_aniso_mesh_init(&sc->runway, pos, st, SEGMENTS, 4), ADV_OK);
    adv_classic_init(&sc->classic);
    /* Eye 0.4 above the near end, looking along the runway just below the horizon. */
    glm_lookat((vec3){ 0, 0.4f, 1.0f }, (vec3){ 0, 0, -12.0f }, (vec3){ 0, 1, 0 }, sc->view);
}

static void scene_deinit(scene* sc)
{
    adv_classic_deinit(&sc->classic);
    adv_aniso_mesh_deinit(&sc->runway);
    adv_texture_deinit(&sc->plain);
    adv_texture_deinit(&sc->mipmapped);
    adv_texture_deinit(&sc->extension);
    adv_aniso_gl_deinit(&sc->set);
    adv_ripmap_deinit(&sc->rm);
}

/* Draw the runway with method m (or the plain texture for the reference) into a target of
 * size w x h whose projection is proj. */
static void draw_runway(scene* sc, method m, const adv_target* t, mat4 proj)
{
    adv_target_bind(t);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    adv_classic_state s;
    adv_classic_state_default(&s);
    s.texenv = ADV_TEXENV_REPLACE;
    s.texture_target = ADV_TEXTURE_2D;
    glm_mat4_copy(sc->view, s.modelview);
    glm_mat4_copy(proj, s.projection);
    s.texture = m == ISOTROPIC   ? sc->mipmapped.id
                : m == EXTENSION ? sc->extension.id
                                 : sc->plain.id;
    if (m == COURSE)
        assert_int_equal(adv_aniso_draw(&sc->set, &sc->classic, &s, &sc->runway, NULL), ADV_OK);
    else
        assert_int_equal(adv_classic_draw(&sc->classic, &s, &sc->runway.gl), ADV_OK);
}

static adv_image render(scene* sc, method m)
{
    adv_target t;
    assert_int_equal(adv_target_init(&t, &(adv_target_desc){ .width = W, .height = H }), ADV_OK);
    mat4 proj;
    glm_perspective(glm_rad(FOVY), (float)W / H, NEAR_PLANE, FAR_PLANE, proj);
    draw_runway(sc, m, &t, proj);
    adv_image img;
    assert_int_equal(adv_target_read(&t, &img, ADV_PIXEL_F32), ADV_OK);
    adv_target_deinit(&t);
    return img;
}

/* The reference: SUPER x SUPER pixels per output pixel, each the average of JITTERS frames
 * shifted by the Red Book's 16 jitter offsets (of a supersampled pixel), all box-averaged. */
static adv_image render_reference(scene* sc)
{
    adv_target t;
    assert_int_equal(
        adv_target_init(&t, &(adv_target_desc){ .width = W * SUPER, .height = H * SUPER }), ADV_OK);
    size_t count = 0;
    const adv_jitter* jit = adv_jitter_table(JITTERS, &count);
    assert_int_equal(count, JITTERS);
    double* sum = calloc((size_t)W * H * 4, sizeof *sum);
    assert_non_null(sum);
    for (size_t k = 0; k < count; k++) {
        mat4 proj;
        adv_jitter_perspective(
            proj, NULL, FOVY, (double)W / H, NEAR_PLANE, FAR_PLANE,
            &(adv_jitter_desc){
                .width = W * SUPER, .height = H * SUPER, .pixdx = jit[k].x, .pixdy = jit[k].y });
        draw_runway(sc, NONE, &t, proj);
        adv_image big;
        assert_int_equal(adv_target_read(&t, &big, ADV_PIXEL_F32), ADV_OK);
        for (uint32_t y = 0; y < big.height; y++) {
            const float* row = adv_image_row_f32(&big, y);
            for (uint32_t x = 0; x < big.width; x++)
                for (int c = 0; c < 4; c++)
                    sum[((size_t)(y / SUPER) * W + x / SUPER) * 4 + c] += row[4 * x + c];
        }
        adv_image_deinit(&big);
    }
    adv_image ref;
    assert_int_equal(adv_image_init(&ref, W, H, 4, ADV_PIXEL_F32, NULL), ADV_OK);
    double n = (double)count * SUPER * SUPER;
    for (uint32_t y = 0; y < H; y++)
        for (uint32_t x = 0; x < W * 4; x++)
            adv_image_row_f32(&ref, y)[x] = (float)(sum[(size_t)y * W * 4 + x] / n);
    free(sum);
    adv_target_deinit(&t);
    return ref;
}

/* RMS of the colour difference over the pixels the runway covers fully in both. */
static double runway_rms(const adv_image* img, const adv_image* ref, size_t* pixels)
{
    double sq = 0;
    size_t n = 0;
    for (uint32_t y = 0; y < H; y++) {
        const float* a = adv_image_row_f32(img, y);
        const float* b = adv_image_row_f32(ref, y);
        for (uint32_t x = 0; x < W; x++) {
            if (a[4 * x + 3] < 0.999f || b[4 * x + 3] < 0.999f)
                continue;
            for (int c = 0; c < 3; c++)
                sq += (a[4 * x + c] - b[4 * x + c]) * (double)(a[4 * x + c] - b[4 * x + c]);
            n++;
        }
    }
    *pixels = n;
    return n ? sqrt(sq / (3.0 * n)) : INFINITY;
}

static void save_png(const char* name, const adv_image* img)
{
    adv_image u8;
    if (adv_image_convert(&u8, img, 4, ADV_PIXEL_U8) != ADV_OK)
        return;
    adv_test_save_failure(name, &u8, NULL, 0);
    adv_image_deinit(&u8);
}

static void test_runway_against_supersampled_reference(void** state)
{
    (void)state;
    scene sc = { 0 };
    scene_init(&sc);
    float max = adv_aniso_ext_max();
    bool have_ext = max > 0;
    if (have_ext)
        assert_int_equal(adv_aniso_ext_apply(&sc.extension, 16.0f), ADV_OK);
    else
        print_message("GL_EXT_texture_filter_anisotropic is absent: the extension's row is the "
                      "isotropic texture\n");
    adv_image ref = render_reference(&sc), img[METHOD_COUNT];
    double rms[METHOD_COUNT];
    size_t pixels = 0;
    for (int m = 0; m < METHOD_COUNT; m++) {
        img[m] = render(&sc, (method)m);
        rms[m] = runway_rms(&img[m], &ref, &pixels);
        print_message("%-20s RMS %.4f (%.2f/255) over %zu runway pixels\n", method_names[m], rms[m],
                      rms[m] * 255, pixels);
    }
    assert_true(pixels > (size_t)W * H / 8);
    /* The course's choices: sharper across than along, more so further away. */
    uint32_t max_gap = 0;
    for (size_t p = 0; p < SEGMENTS; p++) {
        adv_aniso_choice ch = sc.runway.choices[p];
        assert_true(ch.j >= ch.i);
        max_gap = ch.j - ch.i > max_gap ? ch.j - ch.i : max_gap;
    }
    print_message("max anisotropy available %g; largest chosen ratio 2^%u\n", (double)max, max_gap);
    assert_true(max_gap >= 3);
    bool better = rms[COURSE] < rms[ISOTROPIC] && rms[COURSE] < rms[NONE];
    if (!better || getenv("ADVGL_ANISO_SAVE")) {
        save_png("aniso_reference", &ref);
        for (int m = 0; m < METHOD_COUNT; m++)
            save_png(method_files[m], &img[m]);
    }
    for (int m = 0; m < METHOD_COUNT; m++)
        adv_image_deinit(&img[m]);
    if (!better)
        fail_msg("course %.4f is not below isotropic %.4f and no-mipmap %.4f", rms[COURSE],
                 rms[ISOTROPIC], rms[NONE]);
    adv_image_deinit(&ref);
    scene_deinit(&sc);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "runway");
}

/* ---- errors ------------------------------------------------------------------------------ */

static void test_errors(void** state)
{
    (void)state;
    adv_test_log_clear();
    /* A quad spanning two repeats of t cannot be drawn from the packed set. */
    const float pos[] = { -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0 };
    const float st[] = { 0, 0, 1, 0, 1, 2, 0, 2 };
    adv_aniso_mesh m;
    assert_int_equal(adv_aniso_mesh_init(&m, pos, st, 1, 4), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("polygon 0"));
    assert_null(m.positions);
    assert_int_equal(adv_aniso_mesh_init(&m, pos, st, 1, 2), ADV_ERR_INVALID_ARGUMENT);
    adv_aniso_mesh_deinit(&m);
    adv_image img;
    assert_int_equal(adv_aniso_runway_texture(&img, 16), ADV_OK);
    adv_texture t;
    assert_int_equal(adv_texture_init(&t, &img, &(adv_texture_desc){ .mipmaps = true }), ADV_OK);
    adv_test_log_clear();
    assert_int_equal(adv_aniso_ext_apply(&t, 0.5f), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("0.5"));
    if (adv_aniso_ext_max() > 0) {
        assert_int_equal(adv_aniso_ext_apply(&t, 1000.0f), ADV_OK);
        glBindTexture(GL_TEXTURE_2D, t.id);
        float got = 0;
        glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, &got);
        glBindTexture(GL_TEXTURE_2D, 0);
        assert_float_equal(got, adv_aniso_ext_max(), 0);
    }
    adv_texture_deinit(&t);
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "errors");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_texture_matrix_selects_the_image),
        cmocka_unit_test(test_runway_against_supersampled_reference),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, adv_test_gl_setup, adv_test_gl_teardown);
}
