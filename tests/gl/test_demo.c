/* The demo driver's helpers a demo calls: adv_demo_panel returns exactly the rectangle it
 * sets as the viewport and scissor box, and the cells of a grid tile the output with the gaps
 * between them. */
#include "advgl_test.h"

#include <advgl/demo.h>

#include <string.h>

static void viewport_and_scissor(GLint vp[4], GLint sc[4])
{
    glGetIntegerv(GL_VIEWPORT, vp);
    glGetIntegerv(GL_SCISSOR_BOX, sc);
}

static void test_panel_returns_its_rectangle(void** st)
{
    (void)st;
    enum { W = 203, H = 117 };
    adv_demo_ctx ctx = { .width = W, .height = H };
    for (int gap = 0; gap <= 7; gap += 7) {
        const int cols = 3, rows = 2;
        static uint8_t owner[H][W];
        memset(owner, 0, sizeof owner);
        for (int row = 0; row < rows; row++)
            for (int col = 0; col < cols; col++) {
                adv_panel p = adv_demo_panel(&ctx, col, row, cols, rows, gap);
                GLint vp[4], sc[4];
                viewport_and_scissor(vp, sc);
                assert_true(glIsEnabled(GL_SCISSOR_TEST));
                const GLint want[4] = { p.x, p.y, p.width, p.height };
                assert_memory_equal(vp, want, sizeof want);
                assert_memory_equal(sc, want, sizeof want);
                assert_true(p.aspect == (float)p.width / (float)p.height);
                for (int y = p.y; y < p.y + p.height; y++)
                    for (int x = p.x; x < p.x + p.width; x++) {
                        assert_int_equal(owner[y][x], 0); /* cells never overlap */
                        owner[y][x] = (uint8_t)(1 + row * cols + col);
                    }
                /* Row 0 is at the top: its cells touch the output's top edge. */
                if (row == 0)
                    assert_int_equal(p.y + p.height, H);
                if (col == 0)
                    assert_int_equal(p.x, 0);
            }
        size_t covered = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                covered += owner[y][x] != 0;
        if (gap == 0)
            assert_int_equal(covered, (size_t)W * H); /* no gap: they tile the output */
        else /* every pixel not covered lies in a gap: (cols-1) columns and (rows-1) rows */
            assert_int_equal(covered, (size_t)(W - (cols - 1) * gap) * (size_t)(H - (rows - 1) * gap));
    }
    adv_panel inset = { 10, 20, 30, 40, 0.0f };
    adv_demo_panel_set(&inset);
    GLint vp[4], sc[4];
    viewport_and_scissor(vp, sc);
    const GLint want[4] = { 10, 20, 30, 40 };
    assert_memory_equal(vp, want, sizeof want);
    assert_memory_equal(sc, want, sizeof want);
    adv_demo_panels_end(&ctx);
    viewport_and_scissor(vp, sc);
    const GLint whole[4] = { 0, 0, W, H };
    assert_memory_equal(vp, whole, sizeof whole);
    assert_false(glIsEnabled(GL_SCISSOR_TEST));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_panel_returns_its_rectangle),
    };
    return cmocka_run_group_tests(tests, adv_test_gl_setup, adv_test_gl_teardown);
}
