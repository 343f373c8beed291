/* The anaglyph of advgl/stereo_gl.h against the two eyes drawn whole, each into its own
 * target with its own view from adv_stereo_eye_compute (what a quad-buffered display shows in
 * GL_BACK_LEFT and GL_BACK_RIGHT). Proof: the anaglyph's red channel equals the left eye's
 * and its green and blue the right eye's, at every pixel, exactly -- and the two eyes differ,
 * so the comparison can fail: with the eyes swapped it does, at thousands of pixels (the
 * negative control). An invalid rig draws nothing, and the caller's masks come back. Last,
 * the stereo demo's quad-buffered layout, which no headless run reaches (no stereo visual),
 * driven by hand: its two outputs relate to its anaglyph the same way. */
#include "advgl_test.h"

#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/shapes_gl.h>
#include <advgl/stereo_gl.h>

#include <cglm/cglm.h>
#include <stdio.h>

enum { W = 160, H = 120 };

/* Spheres in metres from the viewer: nearer than the fusion distance (0.6), on it, behind. */
static const struct ball {
    float x, y, distance, radius, rgb[3];
} balls[] = {
    { -0.04f, -0.03f, 0.38f, 0.03f, { 0.9f, 0.8f, 0.5f } },
    { 0.03f, 0.01f, 0.60f, 0.05f, { 0.6f, 0.7f, 0.9f } },
    { 0.13f, 0.03f, 1.00f, 0.06f, { 0.5f, 0.9f, 0.6f } },
    { -0.20f, 0.09f, 1.70f, 0.10f, { 0.9f, 0.6f, 0.7f } },
};

static struct fixture {
    adv_classic classic;
    adv_classic_state st;
    adv_gl_mesh sphere;
    int draws;
} f;

/* The test's scene for one eye: lit spheres, modelview = eye view * placement. */
static void draw_scene(void* user, adv_stereo_eye eye, const adv_stereo_view* view)
{
    (void)user, (void)eye;
    adv_stereo_view v = *view;
    glm_mat4_copy(v.projection, f.st.projection);
    adv_classic_set_light_position(&f.st, 0, (float[4]){ 0.4f, 1.0f, 0.8f, 0 }, GLM_MAT4_IDENTITY);
    for (size_t i = 0; i < sizeof balls / sizeof balls[0]; i++) {
        const struct ball* b = &balls[i];
        mat4 model;
        glm_translate_make(model, (vec3){ b->x, b->y, -b->distance });
        glm_scale_uni(model, b->radius);
        glm_mat4_mul(v.view, model, f.st.modelview);
        adv_material m = adv_material_default();
        for (int c = 0; c < 3; c++)
            m.diffuse[c] = b->rgb[c], m.specular[c] = 0.4f;
        m.shininess = 30;
        adv_classic_set_material(&f.st, 2, &m);
        assert_int_equal(adv_classic_draw(&f.classic, &f.st, &f.sphere), ADV_OK);
    }
    f.draws++;
}

static adv_stereo_desc rig(void)
{
    return (adv_stereo_desc){ .screen_width = 0.5,
                              .screen_height = 0.5 * H / W,
                              .viewer_distance = 0.6,
                              .iod = 0.065,
                              .fusion_distance = 0.6,
                              .znear = 0.05,
                              .zfar = 10 };
}

static void begin(adv_target* t)
{
    adv_target_bind(t);
    glClearColor(0.5f, 0.5f, 0.5f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
}

static void read(adv_target* t, adv_image* img)
{
    glDisable(GL_DEPTH_TEST);
    assert_int_equal(adv_target_read(t, img, ADV_PIXEL_U8), ADV_OK);
}

/* Pixels where the anaglyph's red is not `red`'s or its green and blue not `cyan`'s. */
static size_t mismatches(const adv_image* anaglyph, const adv_image* red, const adv_image* cyan)
{
    size_t n = 0;
    for (uint32_t y = 0; y < H; y++)
        for (uint32_t x = 0; x < W; x++) {
            const uint8_t* a = adv_image_row_u8(anaglyph, y) + 4 * x;
            const uint8_t* r = adv_image_row_u8(red, y) + 4 * x;
            const uint8_t* c = adv_image_row_u8(cyan, y) + 4 * x;
            n += a[0] != r[0] || a[1] != c[1] || a[2] != c[2];
        }
    return n;
}

static void test_anaglyph_channels_are_the_two_eyes(void** st)
{
    (void)st;
    adv_target ana = { 0 }, eyes[2] = { { 0 } };
    const adv_target_desc size = { .width = W, .height = H };
    assert_int_equal(adv_target_init(&ana, &size), ADV_OK);
    assert_int_equal(adv_target_init(&eyes[0], &size), ADV_OK);
    assert_int_equal(adv_target_init(&eyes[1], &size), ADV_OK);
    adv_stereo_desc r = rig();

    begin(&ana);
    f.draws = 0;
    assert_int_equal(adv_stereo_anaglyph_draw(&r, &(adv_anaglyph_desc){ .draw = draw_scene }),
                     ADV_OK);
    assert_int_equal(f.draws, 2);
    GLboolean mask[4] = { 0 }, depth_mask = GL_FALSE;
    glGetBooleanv(GL_COLOR_WRITEMASK, mask);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask);
    assert_true(mask[0] && mask[1] && mask[2] && mask[3] && depth_mask);
    adv_image anaglyph = { 0 }, left = { 0 }, right = { 0 };
    read(&ana, &anaglyph);
    for (int eye = 0; eye < 2; eye++) {
        adv_stereo_view v;
        assert_int_equal(adv_stereo_eye_compute(&v, (adv_stereo_eye)eye, &r), ADV_OK);
        begin(&eyes[eye]);
        draw_scene(NULL, (adv_stereo_eye)eye, &v);
    }
    read(&eyes[0], &left);
    read(&eyes[1], &right);

    size_t differ = 0;
    for (uint32_t y = 0; y < H; y++)
        for (uint32_t x = 0; x < W; x++) {
            const uint8_t* l = adv_image_row_u8(&left, y) + 4 * x;
            const uint8_t* rr = adv_image_row_u8(&right, y) + 4 * x;
            differ += l[0] != rr[0] || l[1] != rr[1] || l[2] != rr[2];
        }
    size_t wrong = mismatches(&anaglyph, &left, &right);
    size_t swapped = mismatches(&anaglyph, &right, &left);
    print_message("the eyes differ at %zu of %d pixels; anaglyph vs eyes: %zu mismatches, "
                  "vs the eyes swapped: %zu\n",
                  differ, W * H, wrong, swapped);
    if (wrong)
        adv_test_save_failure("stereo-anaglyph", &anaglyph, NULL, 0);
    assert_int_equal(wrong, 0);
    assert_true(differ > W * H / 50); /* two views, not one drawn twice */
    assert_true(swapped > W * H / 50);
    assert_false(adv_image_is_uniform(&left));
    adv_image_deinit(&anaglyph);
    adv_image_deinit(&left);
    adv_image_deinit(&right);
    adv_target_deinit(&ana);
    adv_target_deinit(&eyes[0]);
    adv_target_deinit(&eyes[1]);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "anaglyph");
}

static void test_invalid_rig_draws_nothing(void** st)
{
    (void)st;
    adv_target t = { 0 };
    assert_int_equal(adv_target_init(&t, &(adv_target_desc){ .width = 8, .height = 8 }), ADV_OK);
    begin(&t);
    adv_stereo_desc r = rig();
    r.fusion_distance = 0;
    f.draws = 0;
    adv_test_log_clear();
    assert_int_equal(adv_stereo_anaglyph_draw(&r, &(adv_anaglyph_desc){ .draw = draw_scene }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("fusion_distance"));
    assert_int_equal(f.draws, 0);
    adv_test_log_clear();
    glDisable(GL_DEPTH_TEST);
    adv_target_deinit(&t);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

/* One frame of the stereo demo with layout `layout`, into left (and right when quad). */
static void run_demo_frame(const adv_demo* d, const char* layout, adv_target* left,
                           adv_target* right)
{
    float params[ADV_MAX_PARAMS];
    adv_demo_params_default(d, params);
    char kv[64];
    snprintf(kv, sizeof kv, "layout=%s", layout);
    assert_int_equal(adv_demo_params_set(d, params, kv), ADV_OK);
    adv_demo_ctx ctx = { .width = W,
                         .height = H,
                         .dt = 1.0 / 60,
                         .demo = d,
                         .params = params,
                         .fbo = left->fbo,
                         .fbo_right = right ? right->fbo : 0,
                         .orbit = d->camera.orbit,
                         .context = adv_test_ctx() };
    glm_lookat((vec3){ 0, 0.04f, 0.6f }, (vec3){ 0, 0, 0 }, (vec3){ 0, 1, 0 }, ctx.view);
    glm_perspective(glm_rad(40.0f), (float)W / H, 0.05f, 10.0f, ctx.proj);
    adv_target_bind(left);
    assert_int_equal(d->init(&ctx), ADV_OK);
    adv_target_bind(left);
    d->frame(&ctx);
    d->cleanup(&ctx);
    adv_test_assert_no_gl_errors(adv_test_ctx(), layout);
}

static void test_demo_quad_buffer_matches_its_anaglyph(void** st)
{
    (void)st;
    const adv_demo* d = adv_demo_find("stereo");
    assert_non_null(d);
    assert_true(d->stereo);
    adv_target quad[2] = { { 0 } }, ana = { 0 };
    const adv_target_desc size = { .width = W, .height = H };
    assert_int_equal(adv_target_init(&quad[0], &size), ADV_OK);
    assert_int_equal(adv_target_init(&quad[1], &size), ADV_OK);
    assert_int_equal(adv_target_init(&ana, &size), ADV_OK);
    run_demo_frame(d, "auto", &quad[0], &quad[1]);
    run_demo_frame(d, "anaglyph", &ana, NULL);
    adv_image left = { 0 }, right = { 0 }, anaglyph = { 0 };
    read(&quad[0], &left);
    read(&quad[1], &right);
    read(&ana, &anaglyph);
    size_t wrong = mismatches(&anaglyph, &left, &right);
    size_t swapped = mismatches(&anaglyph, &right, &left);
    print_message("stereo demo: quad outputs vs its anaglyph %zu mismatches, swapped %zu\n", wrong,
                  swapped);
    assert_int_equal(wrong, 0);
    assert_true(swapped > W * H / 50);
    adv_image_deinit(&left);
    adv_image_deinit(&right);
    adv_image_deinit(&anaglyph);
    adv_target_deinit(&quad[0]);
    adv_target_deinit(&quad[1]);
    adv_target_deinit(&ana);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

static int setup(void** state)
{
    int r = adv_test_gl_setup(state);
    if (r != 0)
        return r;
    adv_classic_init(&f.classic);
    adv_classic_state_default(&f.st);
    f.st.lights[0].enabled = true;
    f.st.lighting = true;
    return adv_gl_mesh_init_sphere(&f.sphere, NULL) == ADV_OK ? 0 : -1;
}

static int teardown(void** state)
{
    adv_gl_mesh_deinit(&f.sphere);
    adv_classic_deinit(&f.classic);
    return adv_test_gl_teardown(state);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_anaglyph_channels_are_the_two_eyes),
        cmocka_unit_test(test_invalid_rig_draws_nothing),
        cmocka_unit_test(test_demo_quad_buffer_matches_its_anaglyph),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
