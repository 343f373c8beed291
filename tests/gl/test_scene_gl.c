/* advgl/scene_gl.h: the passes every chapter 9 technique draws the scene in.
 * Proofs: (1) AMBIENT plus DIRECT added (ONE, ONE) is LIT, within 2/255 at every pixel, while
 * neither part alone is (the negative control: each differs from LIT by more than 0.1
 * somewhere); (2) AMBIENT on a cube face turned from the light is colour * (model ambient +
 * light ambient), computed here in double; (3) the VISIBILITY output is exactly black for
 * AMBIENT and white for DIRECT on every covered pixel; (4) `select` leaves objects out and
 * the bounds follow adv_scene_gl_set_model; (5) bad objects are refused with their index. */
#include "advgl_test.h"
#include "test_canvas.h"

#include <advgl/scene_gl.h>
#include <advgl/solids.h>

#include <cglm/cglm.h>
#include <math.h>
#include <string.h>

enum { W = 96, H = 72 };

static struct fixture {
    adv_classic classic;
    adv_target target;
    adv_mesh cube, sphere;
    adv_scene_gl scene;
    adv_scene_view view;
    adv_scene_light light;
} f;

static int setup(void** state)
{
    if (adv_test_canvas_setup(state, &f.classic, &f.target, W, H) != 0)
        return -1;
    assert_int_equal(adv_solid_box(&f.cube, NULL), ADV_OK);
    assert_int_equal(adv_solid_sphere(&f.sphere, 32, 16, NULL), ADV_OK);
    mat4 left, right;
    glm_translate_make(left, (vec3){ -1.3f, 0, 0 });
    glm_rotate_y(left, glm_rad(30.0f), left);
    glm_translate_make(right, (vec3){ 1.3f, 0, 0 });
    adv_scene_object objects[] = {
        { .mesh = &f.cube, .model = (const float*)left, .color = { 0.7f, 0.4f, 0.2f, 1 } },
        { .mesh = &f.sphere,
          .model = (const float*)right,
          .color = { 0.3f, 0.5f, 0.8f, 1 },
          .specular = { 0.3f, 0.3f, 0.3f },
          .shininess = 20 },
    };
    assert_int_equal(adv_scene_gl_init(&f.scene, objects, 2), ADV_OK);
    glm_lookat((vec3){ 0, 1.5f, 6 }, (vec3){ 0, 0, 0 }, (vec3){ 0, 1, 0 }, f.view.view);
    glm_perspective(glm_rad(40.0f), (float)W / H, 1.0f, 20.0f, f.view.proj);
    adv_scene_light_default(&f.light, (const float[4]){ 2, 3, 4, 1 });
    f.light.color[0] = f.light.color[1] = f.light.color[2] = 0.6f;
    f.light.ambient[0] = f.light.ambient[1] = f.light.ambient[2] = 0.15f;
    return 0;
}

static int teardown(void** state)
{
    adv_scene_gl_deinit(&f.scene);
    adv_mesh_deinit(&f.sphere);
    adv_mesh_deinit(&f.cube);
    return adv_test_canvas_teardown(state, &f.classic, &f.target);
}

static void clear(void) { adv_test_canvas_clear(&f.target, (const float[4]){ 0, 0, 0, 1 }); }

/* Draw passes into the target (depth LESS, then LEQUAL + additive for the second) and read. */
static void render(adv_image* out, adv_scene_lighting first, int second, adv_shadow_output o)
{
    clear();
    glEnable(GL_DEPTH_TEST);
    adv_scene_pass p = {
        .view = &f.view, .lights = &f.light, .light_count = 1, .lighting = first, .output = o
    };
    assert_int_equal(adv_scene_gl_draw(&f.scene, &f.classic, &p), ADV_OK);
    if (second >= 0) {
        glDepthFunc(GL_LEQUAL);
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE);
        p.lighting = (adv_scene_lighting)second;
        assert_int_equal(adv_scene_gl_draw(&f.scene, &f.classic, &p), ADV_OK);
        glDisable(GL_BLEND);
        glDepthFunc(GL_LESS);
    }
    glDisable(GL_DEPTH_TEST);
    assert_int_equal(adv_target_read(&f.target, out, ADV_PIXEL_F32), ADV_OK);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "scene_gl render");
}

static double max_diff(const adv_image* a, const adv_image* b)
{
    double m = 0;
    const float* pa = (const float*)a->pixels;
    const float* pb = (const float*)b->pixels;
    for (size_t i = 0; i < (size_t)W * H * 4; i++)
        m = fmax(m, fabs((double)pa[i] - pb[i]));
    return m;
}

static void split_adds_up(void** state)
{
    (void)state;
    adv_image lit = { 0 }, sum = { 0 }, amb = { 0 }, dir = { 0 };
    render(&lit, ADV_SCENE_LIT, -1, ADV_SHADOW_SHADED);
    render(&sum, ADV_SCENE_AMBIENT, ADV_SCENE_DIRECT, ADV_SHADOW_SHADED);
    render(&amb, ADV_SCENE_AMBIENT, -1, ADV_SHADOW_SHADED);
    render(&dir, ADV_SCENE_DIRECT, -1, ADV_SHADOW_SHADED);
    double d_sum = max_diff(&lit, &sum), d_amb = max_diff(&lit, &amb), d_dir = max_diff(&lit, &dir);
    print_message("LIT vs AMBIENT+DIRECT %.4f; vs AMBIENT %.3f; vs DIRECT %.3f\n", d_sum, d_amb,
                  d_dir);
    assert_true(d_sum <= 2.0 / 255);
    assert_true(d_amb > 0.1 && d_dir > 0.1);
    adv_image_deinit(&lit), adv_image_deinit(&sum), adv_image_deinit(&amb), adv_image_deinit(&dir);
}

/* Find a pixel of the cube's face whose normal points away from the light (the cube's -x
 * face after its 30 degree turn is hidden; use the face towards +z rotated: test by colour). */
static void ambient_is_the_formula(void** state)
{
    (void)state;
    adv_image amb = { 0 };
    render(&amb, ADV_SCENE_AMBIENT, -1, ADV_SHADOW_SHADED);
    /* every covered cube pixel is colour * (0.2 + 0.15), whatever its normal */
    const double want[3] = { 0.7 * 0.35, 0.4 * 0.35, 0.2 * 0.35 };
    size_t cube_pixels = 0;
    const float* p = (const float*)amb.pixels;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W / 2 - 4; x++) {
            const float* px = p + ((size_t)y * W + x) * 4;
            if (px[0] == 0 && px[1] == 0 && px[2] == 0)
                continue;
            cube_pixels++;
            for (int c = 0; c < 3; c++)
                assert_true(fabs(px[c] - want[c]) <= 1.0 / 255 + 1e-6);
        }
    assert_true(cube_pixels > 200);
    adv_image_deinit(&amb);
}

/* Which pixels an object covers: an UNLIT white render of every object. */
static void render_cover(adv_image* cover)
{
    clear();
    glEnable(GL_DEPTH_TEST);
    adv_scene_pass p = { .view = &f.view,
                         .lighting = ADV_SCENE_UNLIT,
                         .color = (const float[4]){ 1, 1, 1, 1 } };
    assert_int_equal(adv_scene_gl_draw(&f.scene, &f.classic, &p), ADV_OK);
    glDisable(GL_DEPTH_TEST);
    assert_int_equal(adv_target_read(&f.target, cover, ADV_PIXEL_F32), ADV_OK);
}

static void visibility_is_black_and_white(void** state)
{
    (void)state;
    adv_image amb = { 0 }, dir = { 0 }, shaded = { 0 }, cover = { 0 };
    render_cover(&cover);
    render(&amb, ADV_SCENE_AMBIENT, -1, ADV_SHADOW_VISIBILITY);
    render(&dir, ADV_SCENE_DIRECT, -1, ADV_SHADOW_VISIBILITY);
    render(&shaded, ADV_SCENE_DIRECT, -1, ADV_SHADOW_SHADED);
    size_t lit = 0, turned_away = 0;
    const float* a = (const float*)amb.pixels;
    const float* d = (const float*)dir.pixels;
    const float* s = (const float*)shaded.pixels;
    for (size_t i = 0; i < (size_t)W * H; i++) {
        assert_true(a[i * 4] == 0 && a[i * 4 + 1] == 0 && a[i * 4 + 2] == 0);
        bool white = d[i * 4] == 1 && d[i * 4 + 1] == 1 && d[i * 4 + 2] == 1;
        bool black = d[i * 4] == 0 && d[i * 4 + 1] == 0 && d[i * 4 + 2] == 0;
        assert_true(white || black);
        /* where the shaded direct light is clearly there the point is visible; where it is
         * zero on a covered pixel (turned away from the light) it is not */
        double direct = fmax(s[i * 4], fmax(s[i * 4 + 1], s[i * 4 + 2]));
        if (direct > 2.0 / 255)
            assert_true(white);
        lit += white;
        turned_away += black && direct == 0.0 && ((const float*)cover.pixels)[i * 4] == 1.0f;
    }
    print_message("visibility: %zu lit, %zu covered but turned away\n", lit, turned_away);
    assert_true(lit > 500 && turned_away > 100);
    adv_image_deinit(&amb), adv_image_deinit(&dir), adv_image_deinit(&shaded);
    adv_image_deinit(&cover);
}

static void select_and_bounds(void** state)
{
    (void)state;
    clear();
    glEnable(GL_DEPTH_TEST);
    const bool only_sphere[2] = { false, true };
    adv_scene_pass p = { .view = &f.view,
                         .lighting = ADV_SCENE_UNLIT,
                         .color = (const float[4]){ 1, 1, 1, 1 },
                         .select = only_sphere };
    assert_int_equal(adv_scene_gl_draw(&f.scene, &f.classic, &p), ADV_OK);
    glDisable(GL_DEPTH_TEST);
    adv_image img = { 0 };
    assert_int_equal(adv_target_read(&f.target, &img, ADV_PIXEL_F32), ADV_OK);
    const float* px = (const float*)img.pixels;
    size_t left = 0, right = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            if (px[((size_t)y * W + x) * 4] == 1.0f) {
                if (x < W / 2)
                    left++;
                else
                    right++;
            }
    assert_int_equal(left, 0);
    assert_true(right > 300);
    adv_image_deinit(&img);

    /* the rotated cube reaches 1.3 + sqrt(2) cos(15 deg) ... by hand: corners of [-1,1]^3
     * turned 30 degrees about y reach |x| <= cos 30 + sin 30 = 1.366 */
    assert_true(fabs(f.scene.bounds.min[0] - (-1.3 - 1.3660254)) < 1e-4);
    assert_true(fabs(f.scene.bounds.max[0] - 2.3) < 1e-4);
    mat4 up;
    glm_translate_make(up, (vec3){ 1.3f, 5, 0 });
    adv_scene_gl_set_model(&f.scene, 1, (const float*)up);
    assert_true(fabs(f.scene.bounds.max[1] - 6.0) < 1e-4);
    glm_translate_make(up, (vec3){ 1.3f, 0, 0 });
    adv_scene_gl_set_model(&f.scene, 1, (const float*)up);
    assert_true(fabs(f.scene.bounds.max[1] - 1.0) < 1e-4);
}

static void bad_objects_are_refused(void** state)
{
    (void)state;
    adv_test_log_capture();
    adv_scene_gl s;
    float singular[16] = { 0 };
    adv_scene_object bad[] = { { .mesh = &f.cube }, { .mesh = &f.cube, .model = singular } };
    assert_int_equal(adv_scene_gl_init(&s, bad, 2), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("objects[1].model"));
    adv_scene_object dim = { .mesh = &f.cube, .color = { 2, 0, 0, 1 } };
    assert_int_equal(adv_scene_gl_init(&s, &dim, 1), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("objects[0].color[0]"));
    adv_scene_object none = { 0 };
    assert_int_equal(adv_scene_gl_init(&s, &none, 1), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("objects[0].mesh is NULL"));
    assert_int_equal(s.count, 0);
    adv_scene_view v = f.view;
    assert_int_equal(adv_scene_gl_draw(&f.scene, &f.classic, &(adv_scene_pass){ .view = &v }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("0 lights"));
    adv_test_log_clear();
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(split_adds_up),
        cmocka_unit_test(ambient_is_the_formula),
        cmocka_unit_test(visibility_is_black_and_white),
        cmocka_unit_test(select_and_bounds),
        cmocka_unit_test(bad_objects_are_refused),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
