/* Texture roaming, the GL-free half (course 5.5, advgl/texture_roam.h): the texels a move
 * exposes equal |dx| H + |dy| (W - |dx|) (W H for the first load and for jumps); the pieces lie
 * in the texture and in their strip and never overlap; and after any sequence of moves --
 * small, large, negative, past the window size -- a simulated texture that applies only the
 * updates holds, at every texel, the image texel the toroidal mapping says. */
#include "advgl_test.h"

#include <advgl/texture_roam.h>

#include <stdlib.h>
#include <string.h>

/* A texture of image coordinates: what each texel was last loaded with. */
typedef struct sim {
    adv_roam_window w;
    int64_t* ix;
    int64_t* iy;
    uint8_t* written; /* writes of the current update, to catch overlaps */
} sim;

static void sim_init(sim* s, uint32_t w, uint32_t h)
{
    s->w = (adv_roam_window){ .width = w, .height = h };
    s->ix = calloc((size_t)w * h, sizeof *s->ix);
    s->iy = calloc((size_t)w * h, sizeof *s->iy);
    s->written = calloc((size_t)w * h, 1);
    assert_non_null(s->ix);
    assert_non_null(s->iy);
    assert_non_null(s->written);
}

static void sim_deinit(sim* s)
{
    free(s->ix);
    free(s->iy);
    free(s->written);
}

/* Apply one update the way the GL half subloads it: piece texel (i, j) comes from strip
 * texel (strip_x + i, strip_y + j), i.e. image texel (strip.x + strip_x + i, ...). */
static uint64_t sim_apply(sim* s, const adv_roam_update* u)
{
    uint64_t sent = 0;
    memset(s->written, 0, (size_t)s->w.width * s->w.height);
    for (uint32_t k = 0; k < u->strip_count; k++) {
        const adv_roam_strip* st = &u->strips[k];
        assert_in_range(st->piece_count, 1, 4);
        uint64_t strip_area = 0;
        for (uint32_t p = 0; p < st->piece_count; p++) {
            const adv_roam_piece* pc = &st->pieces[p];
            assert_true(pc->width >= 1 && pc->height >= 1);
            assert_true(pc->tex_x + pc->width <= s->w.width);
            assert_true(pc->tex_y + pc->height <= s->w.height);
            assert_true(pc->strip_x + pc->width <= st->width);
            assert_true(pc->strip_y + pc->height <= st->height);
            strip_area += (uint64_t)pc->width * pc->height;
            for (uint32_t j = 0; j < pc->height; j++)
                for (uint32_t i = 0; i < pc->width; i++) {
                    size_t t = (size_t)(pc->tex_y + j) * s->w.width + pc->tex_x + i;
                    assert_int_equal(s->written[t], 0); /* no texel twice in one move */
                    s->written[t] = 1;
                    s->ix[t] = st->x + pc->strip_x + i;
                    s->iy[t] = st->y + pc->strip_y + j;
                    sent++;
                }
        }
        assert_int_equal(strip_area, (uint64_t)st->width * st->height);
    }
    return sent;
}

/* Every texel holds the image texel of the window that maps to it. */
static void sim_check(const sim* s)
{
    for (uint32_t y = 0; y < s->w.height; y++)
        for (uint32_t x = 0; x < s->w.width; x++) {
            int64_t ix = s->w.x + x, iy = s->w.y + y;
            uint32_t tx, ty;
            adv_roam_texel_of(&s->w, ix, iy, &tx, &ty);
            size_t t = (size_t)ty * s->w.width + tx;
            if (s->ix[t] != ix || s->iy[t] != iy)
                fail_msg("window at (%lld, %lld): texel (%u, %u) holds image (%lld, %lld), "
                         "expected (%lld, %lld)",
                         (long long)s->w.x, (long long)s->w.y, tx, ty, (long long)s->ix[t],
                         (long long)s->iy[t], (long long)ix, (long long)iy);
        }
}

static uint64_t area_formula(uint32_t w, uint32_t h, int64_t dx, int64_t dy)
{
    uint64_t adx = (uint64_t)llabs(dx), ady = (uint64_t)llabs(dy);
    if (adx >= w || ady >= h)
        return (uint64_t)w * h;
    return adx * h + ady * (w - adx);
}

/* Move, check the area three ways (formula, function, texels written), then every texel. */
static void sim_move(sim* s, int64_t x, int64_t y)
{
    adv_roam_update u;
    adv_roam_update_compute(&u, &s->w, x, y);
    uint64_t expected = s->w.loaded ? area_formula(s->w.width, s->w.height, x - s->w.x, y - s->w.y)
                                    : (uint64_t)s->w.width * s->w.height;
    assert_int_equal(adv_roam_exposed_area(&s->w, x, y), expected);
    assert_int_equal(u.texels, expected);
    assert_int_equal(sim_apply(s, &u), expected);
    s->w.x = x, s->w.y = y, s->w.loaded = true;
    sim_check(s);
}

static void test_first_load_and_null_move(void** st)
{
    (void)st;
    sim s;
    sim_init(&s, 16, 8);
    adv_roam_update u;
    adv_roam_update_compute(&u, &s.w, 37, 5); /* not loaded: the whole window, cut at the wrap */
    assert_int_equal(u.strip_count, 1);
    assert_int_equal(u.strips[0].piece_count, 4); /* 37 mod 16 = 5, 5 mod 8 = 5: both wrap */
    sim_move(&s, 37, 5);
    adv_roam_update_compute(&u, &s.w, 37, 5);
    assert_int_equal(u.strip_count, 0);
    assert_int_equal(u.texels, 0);
    sim_move(&s, 32, 0); /* aligned jump: one piece */
    sim_move(&s, 32, 0);
    sim_deinit(&s);
}

static void test_strips_of_a_diagonal_move(void** st)
{
    (void)st;
    sim s;
    sim_init(&s, 16, 8);
    sim_move(&s, 0, 0);
    adv_roam_update u;
    adv_roam_update_compute(&u, &s.w, 3, 2);
    assert_int_equal(u.strip_count, 2);
    /* The new columns 16..18 over the new rows 2..9, and rows 8..9 over columns 3..15. */
    assert_int_equal(u.strips[0].kind, ADV_ROAM_STRIP_COLUMNS);
    assert_int_equal(u.strips[1].kind, ADV_ROAM_STRIP_ROWS);
    assert_true(u.strips[0].x == 16 && u.strips[0].y == 2 && u.strips[0].width == 3 &&
                u.strips[0].height == 8);
    assert_true(u.strips[1].x == 3 && u.strips[1].y == 8 && u.strips[1].width == 13 &&
                u.strips[1].height == 2);
    assert_int_equal(u.texels, 3 * 8 + 2 * 13);
    sim_move(&s, 3, 2);
    sim_move(&s, -4, -1); /* negative origins work for the logic (floor mod) */
    sim_deinit(&s);
}

static void test_move_sequences_keep_every_texel_right(void** st)
{
    (void)st;
    const uint32_t sizes[][2] = { { 16, 16 }, { 16, 8 }, { 7, 5 }, { 1, 1 }, { 32, 3 } };
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        sim s;
        sim_init(&s, sizes[k][0], sizes[k][1]);
        uint32_t seed = 12345u + (uint32_t)k;
        int64_t x = 100, y = 50;
        sim_move(&s, x, y);
        for (int step = 0; step < 300; step++) {
            seed = seed * 1664525u + 1013904223u;
            /* Mostly small steps, some near the window size, some far jumps; either sign. */
            int32_t range = (seed >> 28) < 10   ? 4
                            : (seed >> 28) < 14 ? (int32_t)s.w.width + 2
                                                : 200;
            int64_t dx = (int64_t)((seed >> 8) % (uint32_t)(2 * range + 1)) - range;
            int64_t dy = (int64_t)((seed >> 16) % (uint32_t)(2 * range + 1)) - range;
            x += dx, y += dy;
            sim_move(&s, x, y);
        }
        sim_deinit(&s);
    }
}

static void test_texture_matrix(void** st)
{
    (void)st;
    adv_roam_window w = { .width = 256, .height = 128, .x = 1000, .y = 300, .loaded = true };
    float m[16];
    adv_roam_texture_matrix(&w, 1000 + 256 * 40, 300, 256, 128, m);
    /* s = (x mod W + u w) / W: 1000 mod 256 = 232. */
    assert_float_equal(m[0], 1.0f, 0);
    assert_float_equal(m[5], 1.0f, 0);
    assert_float_equal(m[12], 232.0f / 256.0f, 0);
    assert_float_equal(m[13], 44.0f / 128.0f, 0);
    adv_roam_texture_matrix(&w, -10, -3, 64, 32, m);
    assert_float_equal(m[0], 0.25f, 0);
    assert_float_equal(m[5], 0.25f, 0);
    assert_float_equal(m[12], 246.0f / 256.0f, 0);
    assert_float_equal(m[13], 125.0f / 128.0f, 0);
    uint32_t tx, ty;
    adv_roam_texel_of(&w, -1, -129, &tx, &ty);
    assert_int_equal(tx, 255);
    assert_int_equal(ty, 127);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_first_load_and_null_move),
        cmocka_unit_test(test_strips_of_a_diagonal_move),
        cmocka_unit_test(test_move_sequences_keep_every_texel_right),
        cmocka_unit_test(test_texture_matrix),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
