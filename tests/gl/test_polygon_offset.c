/* Coplanar drawing (course 4.3 and 4.3.1). Polygon offset: a grid of red lines drawn with
 * GL_LESS over the white plane they lie in. On a plane facing the eye a constant bias
 * (glPolygonOffset(0, units)) keeps every line pixel and no offset keeps none; on a plane
 * turned 80 degrees away, whose depth changes by tens of thousands of depth steps per pixel,
 * the constant bias loses as many as no offset, and only the slope factor keeps the lines.
 * Z-fighting: two parallel quads gap g apart at distance d; with a near plane where
 * adv_depth_resolution(d) << g the back quad (drawn first) never shows through the front
 * one, with one where it is >> g much of it does. */
#include "advgl_test.h"

#include <advgl/classic.h>
#include <advgl/depth_precision.h>
#include <advgl/shapes_gl.h>

enum { SIZE = 128, GRID = 9 };

static adv_target target;
static adv_classic classic;
static adv_gl_mesh square, grid;

static const float WHITE[4] = { 1, 1, 1, 1 }, RED[4] = { 1, 0, 0, 1 }, BLUE[4] = { 0, 0, 1, 1 };

/* GRID lines along x and GRID along y inside the unit square of the z = 0 plane, kept off
 * its edges so that every line pixel has the plane behind it. */
static adv_result init_grid(void)
{
    float pos[GRID * 4 * 3];
    for (int i = 0; i < GRID; i++) {
        float t = -0.8f + 1.6f * (float)i / (GRID - 1);
        const float seg[12] = { -0.9f, t, 0, 0.9f, t, 0, t, -0.9f, 0, t, 0.9f, 0 };
        for (int k = 0; k < 12; k++)
            pos[12 * i + k] = seg[k];
    }
    return adv_gl_mesh_init(&grid, &(adv_gl_mesh_desc){ .positions = pos,
                                                        .vertex_count = GRID * 4,
                                                        .primitive = ADV_PRIM_LINES });
}

static int setup(void** st)
{
    if (adv_test_gl_setup(st) != 0)
        return -1;
    if (adv_target_init(&target, &(adv_target_desc){ .width = SIZE, .height = SIZE }) != ADV_OK)
        return -1;
    adv_classic_init(&classic);
    if (adv_gl_mesh_init_square(&square, 1) != ADV_OK || init_grid() != ADV_OK)
        return -1;
    return 0;
}

static int teardown(void** st)
{
    adv_gl_mesh_deinit(&grid);
    adv_gl_mesh_deinit(&square);
    adv_classic_deinit(&classic);
    adv_target_deinit(&target);
    return adv_test_gl_teardown(st);
}

static void draw(adv_classic_state* s, const adv_gl_mesh* m, const float colour[4])
{
    for (int k = 0; k < 4; k++)
        s->color[k] = colour[k];
    assert_int_equal(adv_classic_draw(&classic, s, m), ADV_OK);
}

static void clear(void)
{
    adv_target_bind(&target);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* Pixels whose colour is (close to) rgb. */
static int count_colour(const float rgb[4])
{
    adv_image img = { 0 };
    assert_int_equal(adv_target_read(&target, &img, ADV_PIXEL_U8), ADV_OK);
    int n = 0;
    for (uint32_t y = 0; y < img.height; y++)
        for (uint32_t x = 0; x < img.width; x++) {
            const uint8_t* p = adv_image_row_u8(&img, y) + 4 * x;
            bool same = true;
            for (int k = 0; k < 3; k++)
                same = same && abs((int)p[k] - (int)(rgb[k] * 255)) < 8;
            n += same;
        }
    adv_image_deinit(&img);
    return n;
}

/* ---- polygon offset ----------------------------------------------------------------------- */

typedef enum offset_kind { NO_OFFSET, UNITS_ONLY, FACTOR_AND_UNITS, LINES_ALONE } offset_kind;

/* The plane turned `degrees` about y (its normal that far from the view direction) at eye
 * distance 10 under glOrtho(-1, 1, -1, 1, 0.1, 20), stretched along x so that it still
 * covers much of the view; filled white with the offset, then the grid in red with GL_LESS
 * (LINES_ALONE: the grid over the fill with the depth test off, every line pixel).
 * Returns the red pixels. */
static int visible_line_pixels(float degrees, offset_kind kind)
{
    adv_classic_state s;
    adv_classic_state_default(&s);
    glm_ortho(-1, 1, -1, 1, 0.1f, 20, s.projection);
    glm_translate_make(s.modelview, (vec3){ 0, 0, -10 });
    glm_rotate_y(s.modelview, glm_rad(degrees), s.modelview);
    glm_scale(s.modelview, (vec3){ 0.9f / cosf(glm_rad(degrees)), 0.9f, 1 });
    clear();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    if (kind == UNITS_ONLY || kind == FACTOR_AND_UNITS) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(kind == FACTOR_AND_UNITS ? 1.0f : 0.0f, 1.0f);
    }
    draw(&s, &square, WHITE);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0, 0);
    if (kind == LINES_ALONE)
        glDisable(GL_DEPTH_TEST);
    draw(&s, &grid, RED);
    glDisable(GL_DEPTH_TEST);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "polygon offset");
    return count_colour(RED);
}

static void test_offset_face_on(void** st)
{
    (void)st;
    int all = visible_line_pixels(0, LINES_ALONE);
    int none = visible_line_pixels(0, NO_OFFSET);
    int units = visible_line_pixels(0, UNITS_ONLY);
    int both = visible_line_pixels(0, FACTOR_AND_UNITS);
    print_message("face on: %d line pixels; no offset %d, units only %d, factor+units %d\n", all,
                  none, units, both);
    assert_true(all > 2 * GRID * SIZE / 2);
    assert_true(none <= all / 20); /* equal depths fail GL_LESS */
    assert_true(units >= all * 97 / 100);
    assert_true(both >= all * 97 / 100);
}

static void test_offset_steep(void** st)
{
    (void)st;
    int all = visible_line_pixels(80, LINES_ALONE);
    int none = visible_line_pixels(80, NO_OFFSET);
    int units = visible_line_pixels(80, UNITS_ONLY);
    int both = visible_line_pixels(80, FACTOR_AND_UNITS);
    print_message("80 degrees: %d line pixels; no offset %d, units only %d, factor+units %d\n", all,
                  none, units, both);
    assert_true(all > 2 * GRID * SIZE / 2);
    assert_true(none <= all * 80 / 100);
    assert_true(units <= all * 80 / 100); /* a constant bias is lost in the slope */
    assert_true(both >= all * 97 / 100);
    assert_true(both - units >= all / 5);
}

/* ---- z-fighting --------------------------------------------------------------------------- */

enum { DEPTH_BITS = 24 };
static const double DISTANCE = 10, GAP = 0.01, FAR = 100;

/* Two parallel quads tilted 30 degrees about x, the front one (red) at eye distance
 * DISTANCE at the centre and the back one (blue) GAP behind it along their normal; the back
 * one drawn first, both with GL_LESS. Returns the fraction of covered pixels that are blue. */
static double back_fraction(double znear)
{
    adv_classic_state s;
    adv_classic_state_default(&s);
    glm_perspective(glm_rad(40.0f), 1.0f, (float)znear, (float)FAR, s.projection);
    clear();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    const float offsets[2] = { -(float)GAP, 0 };
    const float* colours[2] = { BLUE, RED };
    for (int i = 0; i < 2; i++) {
        glm_translate_make(s.modelview, (vec3){ 0, 0, -(float)DISTANCE });
        glm_rotate_x(s.modelview, glm_rad(-30.0f), s.modelview);
        glm_translate(s.modelview, (vec3){ 0, 0, offsets[i] });
        glm_scale_uni(s.modelview, 8);
        draw(&s, &square, colours[i]);
    }
    glDisable(GL_DEPTH_TEST);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "zfight");
    int blue = count_colour(BLUE), red = count_colour(RED);
    assert_true(blue + red >= SIZE * SIZE * 9 / 10);
    return (double)blue / (blue + red);
}

static double resolution(double znear)
{
    double r = 0;
    adv_depth_desc d = { .znear = znear, .zfar = FAR, .bits = DEPTH_BITS };
    assert_int_equal(adv_depth_resolution(&d, DISTANCE, &r), ADV_OK);
    return r;
}

static void test_zfight_near_plane(void** st)
{
    (void)st;
    const double good_near = 1, bad_near = 1e-5;
    assert_true(resolution(good_near) < GAP / 100);
    assert_true(resolution(bad_near) > GAP * 10);
    double clean = back_fraction(good_near), fighting = back_fraction(bad_near);
    print_message("resolution at %g: near %g -> %g, near %g -> %g; back quad shows %.4f, %.4f\n",
                  DISTANCE, good_near, resolution(good_near), bad_near, resolution(bad_near), clean,
                  fighting);
    assert_true(clean == 0.0);
    assert_true(fighting > 0.3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_offset_face_on),
        cmocka_unit_test(test_offset_steep),
        cmocka_unit_test(test_zfight_near_plane),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
