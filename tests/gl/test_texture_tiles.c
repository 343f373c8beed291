/* Tiled textures (course 5.1, Figure 24; advgl/texture_tiles_gl.h): a 300 x 200 image in tiles of
 * 64 x 64 interior texels, drawn on a magnified axis-aligned quad and on a rotated quad in
 * perspective, equals the same image drawn as one texture within 1/255; the control, the same
 * tiles without borders, shows the seams (some pixel off by more than 8/255), so the
 * comparison can fail. Errors: tiles beyond GL_MAX_TEXTURE_SIZE, malformed meshes. */
#include "advgl_test.h"

#include <advgl/classic.h>
#include <advgl/texture_tiles_gl.h>

#include <cglm/cglm.h>
#include <string.h>

enum { W = 300, H = 200, SIZE = 256 };

/* Neighbouring texels differ (by 37 or 91 steps, mod 251), so a seam is visible. */
static void make_image(adv_image* img)
{
    assert_int_equal(adv_image_init(img, W, H, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    for (uint32_t y = 0; y < H; y++)
        for (uint32_t x = 0; x < W; x++) {
            uint8_t* px = adv_image_row_u8(img, y) + 4 * x;
            px[0] = (uint8_t)((x * 37 + y * 91) % 251);
            px[1] = (uint8_t)((x * 5 + y * 3) % 256);
            px[2] = (uint8_t)((x * 91 + y * 37) % 241);
            px[3] = 255;
        }
}

/* A quad (two triangles) with texture coordinates st0..st1 and a transform. */
typedef struct view {
    const char* name;
    float st0[2], st1[2];
    bool warped; /* rotated, in perspective; else an orthographic quad filling the target */
} view;

static void view_state(const view* v, adv_classic_state* s)
{
    adv_classic_state_default(s);
    s->texenv = ADV_TEXENV_REPLACE;
    s->texture_target = ADV_TEXTURE_2D;
    if (!v->warped)
        return;
    /* Tilted back and turned: the near edge is magnified several times, the far one less. */
    glm_perspective(glm_rad(50.0f), 1.0f, 0.1f, 10.0f, s->projection);
    glm_mat4_identity(s->modelview);
    glm_translate(s->modelview, (vec3){ 0.0f, -0.1f, -1.9f });
    glm_rotate(s->modelview, glm_rad(-55.0f), (vec3){ 1.0f, 0.0f, 0.0f });
    glm_rotate(s->modelview, glm_rad(23.0f), (vec3){ 0.0f, 0.0f, 1.0f });
}

static void view_mesh(const view* v, float pos[12], float st[8])
{
    const float corner[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    for (int k = 0; k < 4; k++) {
        pos[3 * k] = (2 * corner[k][0] - 1) * (v->warped ? 1.5f : 1.0f);
        pos[3 * k + 1] = 2 * corner[k][1] - 1;
        pos[3 * k + 2] = 0;
        st[2 * k] = v->st0[0] + corner[k][0] * (v->st1[0] - v->st0[0]);
        st[2 * k + 1] = v->st0[1] + corner[k][1] * (v->st1[1] - v->st0[1]);
    }
}

static const uint32_t QUAD[6] = { 0, 1, 2, 0, 2, 3 };

static void begin_target(adv_target* rt)
{
    assert_int_equal(
        adv_target_init(
            rt, &(adv_target_desc){ .width = SIZE, .height = SIZE, .depth = ADV_DEPTH_NONE }),
        ADV_OK);
    adv_target_bind(rt);
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

/* The reference: the whole image as one texture, LINEAR and CLAMP_TO_EDGE. */
static void render_single(adv_classic* c, const adv_image* img, const view* v, adv_image* out)
{
    adv_texture tex = { 0 };
    assert_int_equal(adv_texture_init(&tex, img, &(adv_texture_desc){ .wrap = GL_CLAMP_TO_EDGE }),
                     ADV_OK);
    float pos[12], st[8];
    view_mesh(v, pos, st);
    adv_gl_mesh mesh = { 0 };
    assert_int_equal(adv_gl_mesh_init(&mesh, &(adv_gl_mesh_desc){ .positions = pos,
                                                                  .texcoords = st,
                                                                  .vertex_count = 4,
                                                                  .indices = QUAD,
                                                                  .index_count = 6 }),
                     ADV_OK);
    adv_classic_state s;
    view_state(v, &s);
    s.texture = tex.id;
    adv_target rt = { 0 };
    begin_target(&rt);
    assert_int_equal(adv_classic_draw(c, &s, &mesh), ADV_OK);
    assert_int_equal(adv_target_read(&rt, out, ADV_PIXEL_U8), ADV_OK);
    adv_target_deinit(&rt);
    adv_gl_mesh_deinit(&mesh);
    adv_texture_deinit(&tex);
}

/* Through tiles of 64 x 64 interior texels, with or without borders. Returns the number of
 * tiles that drew something. */
static size_t render_tiled(adv_classic* c, const adv_image* img, const view* v, bool no_border,
                           adv_image* out)
{
    adv_tiled_texture tt = { 0 };
    assert_int_equal(
        adv_tiled_texture_init(
            &tt, img,
            &(adv_tiled_texture_desc){ .tile_width = 64, .no_border = no_border, .label = "test" }),
        ADV_OK);
    assert_int_equal(tt.tile_count, 20);
    assert_int_equal(tt.tiles[0].width, no_border ? 64 : 66);
    assert_int_equal(tt.tiles[19].width, no_border ? 44 : 46);
    assert_int_equal(tt.tiles[19].height, no_border ? 8 : 10);
    float pos[12], st[8];
    view_mesh(v, pos, st);
    adv_tiled_mesh tm = { 0 };
    assert_int_equal(adv_tiled_mesh_init(&tm, &tt,
                                         &(adv_tiled_mesh_desc){ .positions = pos,
                                                                 .texcoords = st,
                                                                 .vertex_count = 4,
                                                                 .indices = QUAD,
                                                                 .index_count = 6 }),
                     ADV_OK);
    size_t used = 0;
    for (size_t i = 0; i < tm.tile_count; i++)
        used += tm.pieces[i].vao != 0;
    adv_classic_state s;
    view_state(v, &s);
    adv_target rt = { 0 };
    begin_target(&rt);
    assert_int_equal(adv_tiled_texture_draw(&tt, &tm, c, &s), ADV_OK);
    assert_int_equal(adv_target_read(&rt, out, ADV_PIXEL_U8), ADV_OK);
    adv_target_deinit(&rt);
    adv_tiled_mesh_deinit(&tm);
    assert_null(tm.pieces);
    adv_tiled_texture_deinit(&tt);
    assert_null(tt.tiles);
    return used;
}

/* Pixels the quad covers (not the clear colour): the views must show the image. */
static size_t covered(const adv_image* img)
{
    size_t n = 0;
    for (uint32_t y = 0; y < img->height; y++)
        for (uint32_t x = 0; x < img->width; x++) {
            const uint8_t* px = adv_image_row_u8(img, y) + 4 * x;
            n += !(px[0] == 26 && px[1] == 51 && px[2] == 77);
        }
    return n;
}

static void check_view(const view* v, size_t min_tiles)
{
    adv_classic c;
    assert_int_equal(adv_classic_init(&c), ADV_OK);
    adv_image img = { 0 }, single = { 0 }, tiled = { 0 }, seams = { 0 };
    make_image(&img);
    render_single(&c, &img, v, &single);
    assert_true(render_tiled(&c, &img, v, false, &tiled) >= min_tiles);
    assert_true(render_tiled(&c, &img, v, true, &seams) >= min_tiles);
    assert_true(covered(&single) > SIZE * SIZE / 4);
    adv_test_assert_images_close(v->name, &tiled, &single, 1.0 / 255.0);
    adv_image_comparison cmp;
    assert_int_equal(adv_image_compare(&cmp, &tiled, &single, 0.0), ADV_OK);
    print_message("%s: with borders %zu pixels differ at all, worst %.1f/255\n", v->name,
                  cmp.over_tolerance, cmp.max_abs_diff * 255);
    assert_int_equal(adv_image_compare(&cmp, &seams, &single, 8.0 / 255.0), ADV_OK);
    print_message("%s: without borders %zu pixels off by > 8/255, worst %.1f/255 at (%u, %u)\n",
                  v->name, cmp.over_tolerance, cmp.max_abs_diff * 255, cmp.max_x, cmp.max_y);
    assert_true(cmp.over_tolerance > 0);
    adv_image_deinit(&img);
    adv_image_deinit(&single);
    adv_image_deinit(&tiled);
    adv_image_deinit(&seams);
    adv_classic_deinit(&c);
    adv_test_assert_no_gl_errors(adv_test_ctx(), v->name);
}

static void test_magnified_quad_is_seamless(void** st)
{
    (void)st;
    /* 105 x 90 texels across 6 tiles (seams at s = 64/300 and 128/300, t = 64/200 and
     * 128/200), magnified about 2.4 and 2.8 times. */
    check_view(&(view){ "tiled_quad", { 0.15f, 0.25f }, { 0.50f, 0.70f }, false }, 6);
}

static void test_warped_quad_is_seamless(void** st)
{
    (void)st;
    /* The whole image, every tile, image edges included (clamped). */
    check_view(&(view){ "tiled_warped", { 0.0f, 0.0f }, { 1.0f, 1.0f }, true }, 20);
}

static void test_errors(void** st)
{
    (void)st;
    adv_test_log_clear();
    adv_image img = { 0 };
    make_image(&img);
    adv_gl_limits lim;
    adv_gl_limits_query(&lim);
    adv_tiled_texture tt = { 0 };
    assert_int_equal(adv_tiled_texture_init(&tt, &img,
                                            &(adv_tiled_texture_desc){
                                                .tile_width = (uint32_t)lim.max_texture_size - 1 }),
                     ADV_ERR_LIMIT);
    assert_true(adv_test_log_contains("GL_MAX_TEXTURE_SIZE"));
    assert_null(tt.tiles);
    /* The default tile size: the largest texture with its border, so one tile here. */
    assert_int_equal(adv_tiled_texture_init(&tt, &img, &(adv_tiled_texture_desc){ 0 }), ADV_OK);
    assert_int_equal(tt.tile_count, 1);
    assert_int_equal(tt.grid.tile_width, (uint32_t)lim.max_texture_size - 2);
    float pos[9] = { 0 }, stc[6] = { 0 };
    const uint32_t bad[3] = { 0, 1, 3 };
    adv_tiled_mesh tm = { 0 };
    assert_int_equal(adv_tiled_mesh_init(&tm, &tt,
                                         &(adv_tiled_mesh_desc){ .positions = pos,
                                                                 .texcoords = stc,
                                                                 .vertex_count = 3,
                                                                 .indices = bad,
                                                                 .index_count = 3 }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("index 2 is 3"));
    assert_int_equal(
        adv_tiled_mesh_init(
            &tm, &tt,
            &(adv_tiled_mesh_desc){ .positions = pos, .texcoords = stc, .vertex_count = 2 }),
        ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("2 vertices is not a whole number of triangles"));
    assert_null(tm.pieces);
    adv_tiled_mesh_deinit(&tm);
    adv_tiled_texture_deinit(&tt);
    adv_tiled_texture_deinit(&tt);
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "errors");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_magnified_quad_is_seamless),
        cmocka_unit_test(test_warped_quad_is_seamless),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, adv_test_gl_setup, adv_test_gl_teardown);
}
