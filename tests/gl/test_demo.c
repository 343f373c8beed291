/* The demo driver's helpers a demo calls: the typed parameter readers return each declared
 * type's value and refuse (abort, naming the demo, the key and both types) a read as the wrong
 * type or past the last parameter; adv_demo_panel returns exactly the rectangle it sets as the
 * viewport and scissor box, and the cells of a grid tile the output with the gaps between
 * them. */
#include "advgl_test.h"

#include <advgl/demo.h>

#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

enum { P_SPEED, P_COUNT_INT, P_WIRE, P_MODE, P_COUNT };

static const char* const modes[] = { "fill", "line", "point", NULL };

static const adv_param params[P_COUNT] = {
    [P_SPEED] = { "speed", "a float", ADV_PARAM_FLOAT, 1.5f, 0, 10, 0.5f, NULL },
    [P_COUNT_INT] = { "count", "an int", ADV_PARAM_INT, 7, 1, 64, 1, NULL },
    [P_WIRE] = { "wire", "a bool", ADV_PARAM_BOOL, 0, 0, 1, 1, NULL },
    [P_MODE] = { "mode", "a choice", ADV_PARAM_CHOICE, 0, 0, 2, 1, modes },
};

static const adv_demo fake = { .name = "fake",
                               .section = "-",
                               .title = "t",
                               .summary = "s",
                               .params = params,
                               .param_count = P_COUNT };

static void test_readers_return_the_declared_types(void** st)
{
    (void)st;
    float values[P_COUNT];
    adv_demo_params_default(&fake, values);
    adv_demo_ctx ctx = { .demo = &fake, .params = values };
    assert_true(adv_demo_param_float(&ctx, P_SPEED) == 1.5f);
    assert_int_equal(adv_demo_param_int(&ctx, P_COUNT_INT), 7);
    assert_false(adv_demo_param_bool(&ctx, P_WIRE));
    assert_int_equal(adv_demo_param_choice(&ctx, P_MODE), 0);
    assert_int_equal(adv_demo_params_set(&fake, values, "speed=2.25"), ADV_OK);
    assert_int_equal(adv_demo_params_set(&fake, values, "count=33"), ADV_OK);
    assert_int_equal(adv_demo_params_set(&fake, values, "wire=on"), ADV_OK);
    assert_int_equal(adv_demo_params_set(&fake, values, "mode=point"), ADV_OK);
    assert_true(adv_demo_param_float(&ctx, P_SPEED) == 2.25f);
    assert_int_equal(adv_demo_param_int(&ctx, P_COUNT_INT), 33);
    assert_true(adv_demo_param_bool(&ctx, P_WIRE));
    assert_int_equal(adv_demo_param_choice(&ctx, P_MODE), 2);
}

typedef enum reader { READ_FLOAT, READ_INT, READ_BOOL, READ_CHOICE } reader;

/* Run one read in a child process; return its stderr (static) when it died of SIGABRT, NULL
 * when it returned. */
static const char* read_in_child(reader r, int i)
{
    static char out[1024];
    int fds[2];
    assert_int_equal(pipe(fds), 0);
    fflush(NULL);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        dup2(fds[1], 2);
        close(fds[0]);
        float values[P_COUNT];
        adv_demo_params_default(&fake, values);
        adv_demo_ctx ctx = { .demo = &fake, .params = values };
        switch (r) {
        case READ_FLOAT: (void)adv_demo_param_float(&ctx, i); break;
        case READ_INT: (void)adv_demo_param_int(&ctx, i); break;
        case READ_BOOL: (void)adv_demo_param_bool(&ctx, i); break;
        case READ_CHOICE: (void)adv_demo_param_choice(&ctx, i); break;
        }
        _exit(0);
    }
    close(fds[1]);
    size_t n = 0;
    ssize_t got;
    while (n < sizeof out - 1 && (got = read(fds[0], out + n, sizeof out - 1 - n)) > 0)
        n += (size_t)got;
    out[n] = 0;
    close(fds[0]);
    int status = 0;
    assert_int_equal(waitpid(pid, &status, 0), pid);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
        return NULL;
    assert_true(WIFSIGNALED(status));
    assert_int_equal(WTERMSIG(status), SIGABRT);
    return out;
}

static void test_wrong_type_aborts_with_the_key(void** st)
{
    (void)st;
    /* The right reader returns (the control), every other one aborts. */
    const int declared[P_COUNT] = { READ_FLOAT, READ_INT, READ_BOOL, READ_CHOICE };
    for (int i = 0; i < P_COUNT; i++)
        for (int r = READ_FLOAT; r <= READ_CHOICE; r++) {
            const char* msg = read_in_child((reader)r, i);
            if (r == declared[i]) {
                assert_null(msg);
                continue;
            }
            assert_non_null(msg);
            if (!strstr(msg, params[i].key) || !strstr(msg, "fake"))
                fail_msg("param %d read %d: message '%s' names neither key nor demo", i, r, msg);
        }
    /* An int read as a float names both types. */
    const char* msg = read_in_child(READ_FLOAT, P_COUNT_INT);
    assert_non_null(strstr(msg, "ADV_PARAM_INT"));
    assert_non_null(strstr(msg, "ADV_PARAM_FLOAT"));
    /* Past the last parameter. */
    msg = read_in_child(READ_FLOAT, P_COUNT);
    assert_non_null(msg);
    assert_non_null(strstr(msg, "has 4 parameters"));
}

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
            assert_int_equal(covered,
                             (size_t)(W - (cols - 1) * gap) * (size_t)(H - (rows - 1) * gap));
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
        cmocka_unit_test(test_readers_return_the_declared_types),
        cmocka_unit_test(test_wrong_type_aborts_with_the_key),
        cmocka_unit_test(test_panel_returns_its_rectangle),
    };
    return cmocka_run_group_tests(tests, adv_test_gl_setup, adv_test_gl_teardown);
}
