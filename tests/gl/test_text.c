/* Labels (advgl/text.h): the GL text equals plot.h's CPU text pixel for pixel at the position
 * asked for (top-left of the viewport, y down), inside a panel's viewport and clipped by its
 * scissor; background box; the caller's state is left as it was. */
#include "advgl_test.h"

#include <advgl/plot.h>
#include <advgl/text.h>

enum { W = 160, H = 96 };

static const float backdrop[4] = { 0.2f, 0.4f, 0.6f, 1.0f };

static void begin(adv_target* rt)
{
    assert_int_equal(
        adv_target_init(rt, &(adv_target_desc){ .width = W, .height = H, .depth = ADV_DEPTH_NONE }),
        ADV_OK);
    adv_target_bind(rt);
    glViewport(0, 0, W, H);
    glClearColor(backdrop[0], backdrop[1], backdrop[2], backdrop[3]);
    glClear(GL_COLOR_BUFFER_BIT);
}

static void expected_backdrop(adv_image* img)
{
    assert_int_equal(adv_image_init(img, W, H, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    adv_plot_fill_rect(img, (adv_plot_rect){ 0, 0, W, H }, (adv_plot_color){ 51, 102, 153, 255 });
}

static void read_and_compare(adv_target* rt, const adv_image* expected, const char* name)
{
    adv_image got = { 0 };
    assert_int_equal(adv_target_read(rt, &got, ADV_PIXEL_U8), ADV_OK);
    adv_test_assert_images_close(name, &got, expected, 0.0);
    adv_image_deinit(&got);
}

static void test_text_matches_cpu_font(void** state)
{
    (void)state;
    adv_text t;
    assert_int_equal(adv_text_init(&t), ADV_OK);
    adv_target rt = { 0 };
    begin(&rt);
    const adv_text_style st = { .scale = 2, .color = { 1, 1, 0, 1 }, .background_none = true,
                                .bitmap = true };
    assert_int_equal(adv_text_draw(&t, 7, 5, "Ag 1.5\nlevel 3", &st), ADV_OK);
    adv_image want = { 0 };
    expected_backdrop(&want);
    /* The box starts at (7, 5); the glyphs are padded by `scale` inside it. */
    adv_plot_text(&want, 9, 7, "Ag 1.5\nlevel 3", 2, (adv_plot_color){ 255, 255, 0, 255 });
    read_and_compare(&rt, &want, "text_plain");
    adv_image_deinit(&want);
    adv_target_deinit(&rt);
    adv_text_deinit(&t);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "text_plain");
}

/* In a panel (viewport and scissor on the right half), a label placed partly past the panel's
 * right edge is cut there; its background box is blended over the backdrop. */
static void test_text_in_panel_with_box(void** state)
{
    (void)state;
    adv_text t;
    assert_int_equal(adv_text_init(&t), ADV_OK);
    adv_target rt = { 0 };
    begin(&rt);
    glViewport(W / 2, 0, W / 2, H);
    glScissor(W / 2, 0, W / 2, H);
    glEnable(GL_SCISSOR_TEST);
    const adv_text_style st = { .scale = 1, .color = { 1, 1, 1, 1 }, .background = { 0, 0, 0, 1 },
                                .bitmap = true };
    assert_int_equal(adv_text_draw(&t, 50, 20, "clipped label", &st), ADV_OK);
    /* The caller's state: viewport, scissor, blending and program as before. */
    GLint vp[4], program;
    glGetIntegerv(GL_VIEWPORT, vp);
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    assert_int_equal(vp[0], W / 2);
    assert_int_equal(vp[2], W / 2);
    assert_false(glIsEnabled(GL_BLEND));
    assert_true(glIsEnabled(GL_SCISSOR_TEST));
    assert_int_equal(program, 0);
    glDisable(GL_SCISSOR_TEST);

    adv_image want = { 0 }, label = { 0 };
    expected_backdrop(&want);
    int lw = adv_plot_text_width("clipped label", 1) + 2, lh = ADV_PLOT_FONT_LINE + 1;
    adv_plot_rect box = { W / 2 + 50, 20, lw, lh };
    if (box.x + box.w > W)
        box.w = W - box.x;
    assert_true(box.w < lw); /* the label does run past the panel */
    adv_plot_fill_rect(&want, box, (adv_plot_color){ 0, 0, 0, 255 });
    assert_int_equal(adv_image_init(&label, W, H, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    adv_plot_text(&label, W / 2 + 51, 21, "clipped label", 1,
                  (adv_plot_color){ 255, 255, 255, 255 });
    for (uint32_t y = 0; y < H; y++)
        for (uint32_t x = 0; x < W; x++)
            if (adv_image_row_u8(&label, y)[4 * x + 3])
                for (int c = 0; c < 3; c++)
                    adv_image_row_u8(&want, y)[4 * x + (uint32_t)c] = 255;
    read_and_compare(&rt, &want, "text_panel");
    adv_image_deinit(&label);
    adv_image_deinit(&want);
    adv_target_deinit(&rt);
    adv_text_deinit(&t);
    adv_text_deinit(&t);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "text_panel");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_text_matches_cpu_font),
        cmocka_unit_test(test_text_in_panel_with_box),
    };
    return cmocka_run_group_tests(tests, adv_test_gl_setup, adv_test_gl_teardown);
}
