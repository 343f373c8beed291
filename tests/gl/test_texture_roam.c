/* Texture subloading and roaming (course 5.5; advgl/texture_subload.h,
 * advgl/texture_roam_gl.h). Subloading: a rectangle cut out of a larger image with row
 * length and skips lands exactly there, the rest of the texture untouched, the unpack state
 * restored. Roaming: a 256 x 256 toroidal window over a 2048 x 2048 map file read in tiles;
 * after each move of a sequence (small, diagonal, negative, jumps past the window size, to
 * the image's edges) the view equals the same region drawn directly from the whole image as
 * one texture, and the region read from the file, within 1/255; the texels sent per move
 * equal the exposed area |dx| H + |dy| (W - |dx|) (W H for a jump). A view one texel off
 * fails the same comparison, so it can fail. */
#include "advgl_test.h"

#include <advgl/classic.h>
#include <advgl/roamgen.h>
#include <advgl/texture_roam_gl.h>
#include <advgl/texture_subload.h>
#include <advgl/tiled_image.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { MAP = 2048, WIN = 256 };

static uint8_t pattern(uint32_t x, uint32_t y, uint32_t c)
{
    return (uint8_t)((x * 37 + y * 91 + c * 53) % 251);
}

static void test_subload_cuts_a_rectangle(void** st)
{
    (void)st;
    adv_image big, blank;
    assert_int_equal(adv_image_init(&big, 200, 100, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    for (uint32_t y = 0; y < 100; y++)
        for (uint32_t x = 0; x < 200; x++)
            for (uint32_t c = 0; c < 4; c++)
                adv_image_row_u8(&big, y)[4 * x + c] = pattern(x, y, c);
    assert_int_equal(adv_image_init(&blank, 64, 64, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    adv_texture tex;
    assert_int_equal(adv_texture_init(&tex, &blank, NULL), ADV_OK);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 3); /* the caller's state, to be restored */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    adv_subload_stats stats = { 0 };
    assert_int_equal(adv_texture_subload(&tex, 5, 7, &big, 37, 11, 20, 30, &stats), ADV_OK);
    assert_int_equal(stats.calls, 1);
    assert_int_equal(stats.texels, 600);
    GLint v;
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &v);
    assert_int_equal(v, 3);
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &v);
    assert_int_equal(v, 2);
    glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &v);
    assert_int_equal(v, 0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glBindTexture(GL_TEXTURE_2D, tex.id);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, blank.pixels);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glBindTexture(GL_TEXTURE_2D, 0);
    for (uint32_t y = 0; y < 64; y++)
        for (uint32_t x = 0; x < 64; x++) {
            bool inside = x >= 5 && x < 25 && y >= 7 && y < 37;
            for (uint32_t c = 0; c < 4; c++) {
                uint8_t want = inside ? pattern(x - 5 + 37, y - 7 + 11, c) : 0;
                if (adv_image_row_u8(&blank, y)[4 * x + c] != want)
                    fail_msg("texel (%u, %u) channel %u: %u, expected %u", x, y, c,
                             adv_image_row_u8(&blank, y)[4 * x + c], want);
            }
        }
    /* Bounds: the source and the texture, each named. */
    adv_test_log_clear();
    assert_int_equal(adv_texture_subload(&tex, 0, 0, &big, 190, 0, 20, 1, &stats),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("source rectangle 20 x 1 at (190, 0) leaves the 200 x 100 "
                                      "image"));
    assert_int_equal(adv_texture_subload(&tex, 50, 60, &big, 0, 0, 20, 5, &stats),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("destination rectangle 20 x 5 at (50, 60) leaves level 0 "
                                      "of the texture, 64 x 64"));
    /* A mipmap level is checked against its own size: level 2 of 64 x 64 is 16 x 16. */
    assert_int_equal(adv_texture_subload_level(&tex, 2, 10, 0, &big, 0, 0, 7, 1, &stats),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("destination rectangle 7 x 1 at (10, 0) leaves level 2 of "
                                      "the texture, 16 x 16"));
    assert_int_equal(stats.calls, 1);
    adv_texture_deinit(&tex);
    adv_image_deinit(&blank);
    adv_image_deinit(&big);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "subload");
}

/* ---- roaming ---------------------------------------------------------------------------- */

typedef struct fixture {
    adv_tiled_image* file;
    adv_image whole;       /* the reference image, read once */
    adv_texture whole_tex; /* and as one texture */
    adv_gl_mesh quad;
    adv_target target;
    adv_classic classic;
} fixture;

static void make_quad(adv_gl_mesh* m)
{
    static const float p[] = { -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0 };
    static const float t[] = { 0, 1, 1, 1, 1, 0, 0, 0 };
    static const uint32_t idx[] = { 0, 1, 2, 0, 2, 3 };
    assert_int_equal(adv_gl_mesh_init(m, &(adv_gl_mesh_desc){ .positions = p,
                                                              .texcoords = t,
                                                              .vertex_count = 4,
                                                              .indices = idx,
                                                              .index_count = 6 }),
                     ADV_OK);
}

static void fixture_init(fixture* f)
{
    memset(f, 0, sizeof *f);
    const char* path = adv_test_out_path("texture_roam/map2048.tif");
    assert_int_equal(adv_roamgen_write(path, &(adv_roamgen_desc){ .size = MAP, .tile_size = 256 }),
                     ADV_OK);
    assert_int_equal(adv_tiled_image_open(&f->file, path, NULL), ADV_OK);
    assert_int_equal(adv_image_init(&f->whole, MAP, MAP, 3, ADV_PIXEL_U8, NULL), ADV_OK);
    assert_int_equal(adv_tiled_image_read_rect(f->file, &f->whole, 0, 0), ADV_OK);
    assert_false(adv_image_is_uniform(&f->whole));
    assert_int_equal(
        adv_texture_init(&f->whole_tex, &f->whole, &(adv_texture_desc){ .wrap = GL_CLAMP_TO_EDGE }),
        ADV_OK);
    make_quad(&f->quad);
    assert_int_equal(
        adv_target_init(&f->target,
                        &(adv_target_desc){ .width = WIN, .height = WIN, .depth = ADV_DEPTH_NONE }),
        ADV_OK);
    assert_int_equal(adv_classic_init(&f->classic), ADV_OK);
}

static void fixture_deinit(fixture* f)
{
    adv_classic_deinit(&f->classic);
    adv_target_deinit(&f->target);
    adv_gl_mesh_deinit(&f->quad);
    adv_texture_deinit(&f->whole_tex);
    adv_image_deinit(&f->whole);
    adv_tiled_image_close(f->file);
}

/* The region drawn directly: the whole image as one texture, the texture matrix scaling
 * (0..1) onto [x, x + WIN) / MAP. */
static void draw_direct(fixture* f, int64_t x, int64_t y, adv_image* out)
{
    adv_target_bind(&f->target);
    adv_classic_state s;
    adv_classic_state_default(&s);
    s.texture_target = ADV_TEXTURE_2D;
    s.texture = f->whole_tex.id;
    s.texenv = ADV_TEXENV_REPLACE;
    s.texture_base = ADV_TEXTURE_BASE_RGB;
    glm_mat4_identity(s.texture_matrix);
    s.texture_matrix[0][0] = s.texture_matrix[1][1] = (float)WIN / MAP;
    s.texture_matrix[3][0] = (float)x / MAP;
    s.texture_matrix[3][1] = (float)y / MAP;
    assert_int_equal(adv_classic_draw(&f->classic, &s, &f->quad), ADV_OK);
    assert_int_equal(adv_target_read(&f->target, out, ADV_PIXEL_U8), ADV_OK);
}

static void draw_roam(fixture* f, const adv_roaming_texture* rt, double x, double y, adv_image* out)
{
    adv_target_bind(&f->target);
    assert_int_equal(adv_roaming_texture_draw(rt, &f->classic, x, y, WIN, WIN), ADV_OK);
    assert_int_equal(adv_target_read(&f->target, out, ADV_PIXEL_U8), ADV_OK);
}

/* The region of the whole image as RGBA (what the readback holds). */
static void region_rgba(const fixture* f, int64_t x, int64_t y, adv_image* out)
{
    assert_int_equal(adv_image_init(out, WIN, WIN, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    for (uint32_t j = 0; j < WIN; j++)
        for (uint32_t i = 0; i < WIN; i++) {
            const uint8_t* s = adv_image_row_u8(&f->whole, (uint32_t)y + j) + 3 * ((size_t)x + i);
            uint8_t* d = adv_image_row_u8(out, j) + 4 * i;
            d[0] = s[0], d[1] = s[1], d[2] = s[2], d[3] = 255;
        }
}

static uint64_t exposed(int64_t dx, int64_t dy)
{
    uint64_t ax = (uint64_t)llabs(dx), ay = (uint64_t)llabs(dy);
    return ax >= WIN || ay >= WIN ? (uint64_t)WIN * WIN : ax * WIN + ay * (WIN - ax);
}

static void check_view(fixture* f, const adv_roaming_texture* rt, const char* name)
{
    adv_image view, direct, cpu;
    draw_roam(f, rt, (double)rt->window.x, (double)rt->window.y, &view);
    draw_direct(f, rt->window.x, rt->window.y, &direct);
    region_rgba(f, rt->window.x, rt->window.y, &cpu);
    adv_test_assert_images_close(name, &view, &direct, 1.0 / 255.0);
    adv_test_assert_images_close(name, &view, &cpu, 1.0 / 255.0);
    adv_image_deinit(&view);
    adv_image_deinit(&direct);
    adv_image_deinit(&cpu);
}

static void test_roaming_view_equals_direct_draw(void** st)
{
    (void)st;
    fixture f;
    fixture_init(&f);
    adv_roam_source src = adv_tiled_image_roam_source(f.file);
    adv_roaming_texture rt;
    assert_int_equal(
        adv_roaming_texture_init(&rt, &src, 100, 60, &(adv_roaming_texture_desc){ .width = WIN }),
        ADV_OK);
    assert_int_equal(rt.stats.texels, (uint64_t)WIN * WIN); /* the first load: everything */
    check_view(&f, &rt, "roam_initial");
    /* Small, diagonal, negative, wrapping, a jump past the window, the far corner, back. */
    const int64_t moves[][2] = { { 8, 0 },
                                 { 0, 5 },
                                 { 13, -7 },
                                 { -40, -30 },
                                 { 200, 3 },
                                 { -255, 255 },
                                 { 256, 0 },
                                 { 700, 900 },
                                 { 1, 1 },
                                 { -2, 0 },
                                 { 1792 - 981, 1792 - 1187 }, /* to (1792, 1792), the far corner */
                                 { -1000, -1500 },
                                 { 0, 0 } };
    int64_t x = 100, y = 60;
    for (size_t i = 0; i < sizeof moves / sizeof moves[0]; i++) {
        int64_t nx = x + moves[i][0], ny = y + moves[i][1];
        uint64_t before = rt.stats.texels,
                 decoded = adv_tiled_image_get_stats(f.file).tiles_decoded;
        assert_int_equal(adv_roaming_texture_move(&rt, nx, ny), ADV_OK);
        uint64_t sent = rt.stats.texels - before;
        if (sent != exposed(nx - x, ny - y))
            fail_msg("move %zu by (%lld, %lld): %llu texels sent, the exposed area is %llu", i,
                     (long long)(nx - x), (long long)(ny - y), (unsigned long long)sent,
                     (unsigned long long)exposed(nx - x, ny - y));
        assert_int_equal(rt.last.texels, sent);
        if (sent == 0)
            assert_int_equal(adv_tiled_image_get_stats(f.file).tiles_decoded, decoded);
        x = nx, y = ny;
        char name[64];
        snprintf(name, sizeof name, "roam_move_%zu", i);
        check_view(&f, &rt, name);
    }
    assert_true(x == 792 && y == 292);
    /* The control: a view one texel off differs, so the comparison above can fail. */
    adv_image off, direct;
    draw_roam(&f, &rt, (double)x + 1, (double)y, &off);
    draw_direct(&f, x, y, &direct);
    adv_image_comparison cmp;
    assert_int_equal(adv_image_compare(&cmp, &off, &direct, 1.0 / 255.0), ADV_OK);
    assert_true(cmp.over_tolerance > 1000);
    adv_image_deinit(&off);
    adv_image_deinit(&direct);
    adv_roaming_texture_deinit(&rt);
    fixture_deinit(&f);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "roaming");
}

static void test_roaming_errors(void** st)
{
    (void)st;
    fixture f;
    fixture_init(&f);
    adv_roam_source src = adv_tiled_image_roam_source(f.file);
    adv_roaming_texture rt;
    adv_test_log_clear();
    assert_int_equal(adv_roaming_texture_init(&rt, &src, MAP - 100, 0,
                                              &(adv_roaming_texture_desc){ .width = WIN }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("a 256 x 256 window at (1948, 0) leaves the 2048 x 2048 "
                                      "image"));
    assert_int_equal(rt.texture.id, 0);
    GLint max = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
    adv_test_log_clear();
    assert_int_equal(adv_roaming_texture_init(
                         &rt, &src, 0, 0,
                         &(adv_roaming_texture_desc){ .width = (uint32_t)max + 1, .height = 16 }),
                     ADV_ERR_LIMIT);
    assert_true(adv_test_log_contains("exceeds GL_MAX_TEXTURE_SIZE"));
    assert_int_equal(
        adv_roaming_texture_init(&rt, &src, 0, 0, &(adv_roaming_texture_desc){ .width = WIN }),
        ADV_OK);
    uint64_t sent = rt.stats.texels;
    adv_test_log_clear();
    assert_int_equal(adv_roaming_texture_move(&rt, -1, 0), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("window at (-1, 0) leaves"));
    assert_true(rt.window.x == 0 && rt.window.y == 0 && rt.stats.texels == sent);
    check_view(&f, &rt, "roam_after_error");
    adv_roaming_texture_deinit(&rt);
    adv_roaming_texture_deinit(&rt);
    fixture_deinit(&f);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "roaming errors");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_subload_cuts_a_rectangle),
        cmocka_unit_test(test_roaming_view_equals_direct_draw),
        cmocka_unit_test(test_roaming_errors),
    };
    return cmocka_run_group_tests(tests, adv_test_gl_setup, adv_test_gl_teardown);
}
