/* The stereo demo's quad-buffered path (layout auto with a right-eye output), driven by hand
 * since no machine here has a stereo visual: the left output is the left eye and the right
 * output the right eye, each whole. Proof: the anaglyph draws the left eye into red and the
 * right eye into green and blue of one picture, so the left output's red channel and the
 * right output's green and blue must equal the anaglyph's exactly -- and the two eyes differ.
 * (The driver's blits to GL_BACK_LEFT / GL_BACK_RIGHT still need a stereo visual to run.) */
#include "advgl_test.h"

#include <advgl/demo.h>

#include <cglm/cglm.h>

enum { W = 160, H = 120 };

typedef struct outputs {
    adv_target left, right;
} outputs;

/* One frame of the demo with layout = `layout` ("auto" or "anaglyph"), into o->left (and
 * o->right when quad). */
static void run_frame(const adv_demo* d, const char* layout, bool quad, outputs* o)
{
    float params[ADV_MAX_PARAMS];
    adv_demo_params_default(d, params);
    char kv[64];
    snprintf(kv, sizeof kv, "layout=%s", layout);
    assert_int_equal(adv_demo_params_set(d, params, kv), ADV_OK);
    adv_demo_ctx ctx = { .width = W, .height = H, .dt = 1.0 / 60, .demo = d, .params = params,
                         .fbo = o->left.fbo, .fbo_right = quad ? o->right.fbo : 0,
                         .orbit = d->camera.orbit, .context = adv_test_ctx() };
    glm_lookat((vec3){ 0, 0.04f, 0.6f }, (vec3){ 0, 0, 0 }, (vec3){ 0, 1, 0 }, ctx.view);
    glm_perspective(glm_rad(40.0f), (float)W / H, 0.05f, 10.0f, ctx.proj);
    adv_target_bind(&o->left);
    glViewport(0, 0, W, H);
    assert_int_equal(d->init(&ctx), ADV_OK);
    adv_target_bind(&o->left);
    glViewport(0, 0, W, H);
    d->frame(&ctx);
    d->cleanup(&ctx);
    adv_test_assert_no_gl_errors(adv_test_ctx(), layout);
}

static void read(adv_target* t, adv_image* img)
{
    assert_int_equal(adv_target_read(t, img, ADV_PIXEL_U8), ADV_OK);
}

static void test_quad_buffer_outputs_are_the_two_eyes(void** state)
{
    (void)state;
    const adv_demo* d = adv_demo_find("stereo");
    assert_non_null(d);
    assert_true(d->stereo);
    outputs quad = { 0 }, ana = { 0 };
    const adv_target_desc size = { .width = W, .height = H };
    assert_int_equal(adv_target_init(&quad.left, &size), ADV_OK);
    assert_int_equal(adv_target_init(&quad.right, &size), ADV_OK);
    assert_int_equal(adv_target_init(&ana.left, &size), ADV_OK);
    run_frame(d, "auto", true, &quad);
    run_frame(d, "anaglyph", false, &ana);
    adv_image left = { 0 }, right = { 0 }, anaglyph = { 0 };
    read(&quad.left, &left);
    read(&quad.right, &right);
    read(&ana.left, &anaglyph);
    size_t differ = 0;
    for (uint32_t y = 0; y < H; y++)
        for (uint32_t x = 0; x < W; x++) {
            const uint8_t* l = adv_image_row_u8(&left, y) + 4 * x;
            const uint8_t* r = adv_image_row_u8(&right, y) + 4 * x;
            const uint8_t* a = adv_image_row_u8(&anaglyph, y) + 4 * x;
            if (l[0] != a[0] || r[1] != a[1] || r[2] != a[2])
                fail_msg("pixel (%u, %u): left red %u, right green/blue %u/%u; anaglyph %u %u %u",
                         x, y, l[0], r[1], r[2], a[0], a[1], a[2]);
            differ += l[0] != r[0] || l[1] != r[1] || l[2] != r[2];
        }
    print_message("the eyes differ at %zu of %d pixels\n", differ, W * H);
    assert_true(differ > W * H / 50); /* two views, not one drawn twice */
    assert_false(adv_image_is_uniform(&left));
    adv_image_deinit(&left);
    adv_image_deinit(&right);
    adv_image_deinit(&anaglyph);
    adv_target_deinit(&quad.left);
    adv_target_deinit(&quad.right);
    adv_target_deinit(&ana.left);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_quad_buffer_outputs_are_the_two_eyes),
    };
    return cmocka_run_group_tests(tests, adv_test_gl_setup, adv_test_gl_teardown);
}
