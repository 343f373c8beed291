/* Projection shadows (course 9.4.1): advgl/projection_shadow_gl.h against the exact shadows of
 * tests/common/shadow_analytic.h (which share no code with the technique).
 * (1) The visibility picture on the receiver equals the exact shadow at every pixel away from
 *     the shadow's and the objects' edges, for a point light (with a box that rises above
 *     the light's level and a sphere sunk into the floor: only what lies between the light
 *     and the plane casts) and a directional light.
 * (2) No pixel is darkened twice: with the course's blended shadow colour, every shadowed
 *     floor pixel -- where one caster's shadow falls and where two overlap -- is the lit
 *     colour times (1 - alpha); the negative control without the stencil flip darkens them
 *     again (a closed caster's front and back faces both land there).
 * (3) The shadow never falls off the receiver: every pixel off the floor is the unshadowed
 *     picture's; the negative control without the receiver mask darkens the background
 *     beyond the floor's edge.
 * (4) Polygon offset: without it the receiver's depth wins at shadow pixels (z-fighting),
 *     with it none is lost. (5) The depth buffer holds the scene's depth afterwards.
 * (6) Receivers by default are the objects on the plane; bad descs and framebuffers without
 *     a stencil buffer are refused. */
#include "advgl_test.h"
#include "test_canvas.h"
#include "shadow_analytic.h"

#include <advgl/projection_shadow_gl.h>
#include <advgl/soft_shadow.h>
#include <advgl/solids.h>

#include <cglm/cglm.h>
#include <math.h>
#include <string.h>

enum { W = 160, H = 160, MAX_OBJECTS = 6 };

static const double floor_plane[4] = { 0, 1, 0, 0 };

static struct fixture {
    adv_classic classic;
    adv_target target;
    adv_mesh cube, sphere, floor, small_floor;
    adv_scene_view view;
    float eye[3];
} f;

/* A scene of boxes and spheres over a floor, with their exact shapes for the reference. */
typedef struct test_scene {
    adv_scene_gl gl;
    shadow_box boxes[4];
    shadow_sphere spheres[4];
    int box_count, sphere_count;
    double floor_half; /* the floor is [-h, h]^2 at y = 0 */
} test_scene;

typedef struct shape {
    bool sphere;
    float center[3], half[3]; /* sphere: half[0] is the radius */
} shape;

static void build_scene(test_scene* s, const shape* shapes, int n, bool small_floor)
{
    memset(s, 0, sizeof *s);
    adv_scene_object obj[MAX_OBJECTS] = { 0 };
    mat4 models[MAX_OBJECTS];
    obj[0] = (adv_scene_object){ .mesh = small_floor ? &f.small_floor : &f.floor,
                                 .color = { 0.7f, 0.7f, 0.7f, 1 } };
    s->floor_half = small_floor ? 1.0 : 2.0;
    for (int i = 0; i < n; i++) {
        const shape* sh = &shapes[i];
        glm_translate_make(models[i], (vec3){ sh->center[0], sh->center[1], sh->center[2] });
        float r = sh->half[0];
        glm_scale(models[i],
                  sh->sphere ? (vec3){ r, r, r } : (vec3){ r, sh->half[1], sh->half[2] });
        obj[i + 1] = (adv_scene_object){ .mesh = sh->sphere ? &f.sphere : &f.cube,
                                         .model = (const float*)models[i],
                                         .color = { 0.8f, 0.3f, 0.2f, 1 } };
        if (sh->sphere) {
            s->spheres[s->sphere_count++] =
                (shadow_sphere){ { sh->center[0], sh->center[1], sh->center[2] }, r };
        } else {
            shadow_box* b = &s->boxes[s->box_count++];
            for (int k = 0; k < 3; k++) {
                double h = k == 0 ? r : sh->half[k];
                b->min[k] = sh->center[k] - h;
                b->max[k] = sh->center[k] + h;
            }
        }
    }
    assert_int_equal(adv_scene_gl_init(&s->gl, obj, (size_t)n + 1), ADV_OK);
}

static bool blocked(const test_scene* s, const double p[3], const double light[4])
{
    for (int i = 0; i < s->box_count; i++)
        if (shadow_blocked_by_box(p, light, &s->boxes[i], 1e-9))
            return true;
    for (int i = 0; i < s->sphere_count; i++)
        if (shadow_blocked_by_sphere(p, light, &s->spheres[i], 1e-9))
            return true;
    return false;
}

/* Per pixel (top row first): 0 floor lit, 1 floor in shadow, 2 not the floor (an object in
 * front of it, or no floor there); and how many shapes block it (for overlaps). */
static void classify(const test_scene* s, const double light[4], uint8_t* cls, uint8_t* blockers)
{
    double eye[4] = { f.eye[0], f.eye[1], f.eye[2], 1 };
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double p[3];
            uint8_t c = 2, nb = 0;
            if (shadow_pixel_on_plane((const float*)f.view.view, (const float*)f.view.proj, W, H, x,
                                      y, floor_plane, p) &&
                fabs(p[0]) < s->floor_half && fabs(p[2]) < s->floor_half && !blocked(s, p, eye)) {
                for (int i = 0; i < s->box_count; i++)
                    nb += shadow_blocked_by_box(p, light, &s->boxes[i], 1e-9);
                for (int i = 0; i < s->sphere_count; i++)
                    nb += shadow_blocked_by_sphere(p, light, &s->spheres[i], 1e-9);
                c = nb > 0;
            }
            cls[y * W + x] = c;
            if (blockers)
                blockers[y * W + x] = nb;
        }
}

/* Away from every edge: the pixel and its 8 neighbours have the same class. */
static bool interior(const uint8_t* cls, int x, int y)
{
    if (x < 1 || y < 1 || x >= W - 1 || y >= H - 1)
        return false;
    for (int dy = -1; dy <= 1; dy++)
        for (int dx = -1; dx <= 1; dx++)
            if (cls[(y + dy) * W + x + dx] != cls[y * W + x])
                return false;
    return true;
}

static int setup(void** state)
{
    if (adv_test_canvas_setup(state, &f.classic, &f.target, W, H) != 0)
        return -1;
    assert_int_equal(adv_solid_box(&f.cube, NULL), ADV_OK);
    assert_int_equal(adv_solid_sphere(&f.sphere, 48, 24, NULL), ADV_OK);
    adv_shadow_quad big = { .origin = { -2, 0, 2 }, .u = { 4, 0, 0 }, .v = { 0, 0, -4 } };
    adv_shadow_quad small = { .origin = { -1, 0, 1 }, .u = { 2, 0, 0 }, .v = { 0, 0, -2 } };
    assert_int_equal(adv_shadow_quad_mesh(&f.floor, &big, NULL), ADV_OK);
    assert_int_equal(adv_shadow_quad_mesh(&f.small_floor, &small, NULL), ADV_OK);
    f.eye[0] = 0.4f, f.eye[1] = 3.6f, f.eye[2] = 3.8f;
    glm_lookat(f.eye, (vec3){ 0, 0, 0 }, (vec3){ 0, 1, 0 }, f.view.view);
    glm_perspective(glm_rad(45.0f), 1.0f, 0.5f, 30.0f, f.view.proj);
    return 0;
}

static int teardown(void** state)
{
    adv_mesh_deinit(&f.small_floor);
    adv_mesh_deinit(&f.floor);
    adv_mesh_deinit(&f.sphere);
    adv_mesh_deinit(&f.cube);
    return adv_test_canvas_teardown(state, &f.classic, &f.target);
}

static const float background[4] = { 0.3f, 0.5f, 0.7f, 1 };

static void clear_target(void) { adv_test_canvas_clear(&f.target, background); }

static void render_shadow(adv_image* out, const test_scene* s, const adv_projection_shadow_desc* d,
                          const adv_scene_light* light, adv_shadow_output output)
{
    adv_projection_shadow ps;
    assert_int_equal(adv_projection_shadow_init(&ps, d), ADV_OK);
    clear_target();
    assert_int_equal(adv_projection_shadow_draw(&ps, &f.classic, &s->gl, &f.view, light, 1, output),
                     ADV_OK);
    assert_int_equal(adv_target_read(&f.target, out, ADV_PIXEL_F32), ADV_OK);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "projection shadow");
}

/* The unshadowed picture (LIT, depth LESS), and its depth buffer when depth != NULL. */
static void render_lit(adv_image* out, const test_scene* s, const adv_scene_light* light,
                       float* depth)
{
    clear_target();
    glEnable(GL_DEPTH_TEST);
    assert_int_equal(
        adv_scene_gl_draw(&s->gl, &f.classic,
                          &(adv_scene_pass){ .view = &f.view, .lights = light, .light_count = 1 }),
        ADV_OK);
    glDisable(GL_DEPTH_TEST);
    if (depth)
        glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    assert_int_equal(adv_target_read(&f.target, out, ADV_PIXEL_F32), ADV_OK);
}

static const float* px(const adv_image* img, int x, int y)
{
    return (const float*)img->pixels + ((size_t)y * W + x) * 4;
}

/* ---- (1) the exact shadow ----------------------------------------------------------------- */

/* Mismatching interior floor pixels of the visibility picture; counts of interior shadow and
 * lit pixels into *shadowed and *lit. */
static int visibility_mismatches(const test_scene* s, const adv_scene_light* light, unsigned faults,
                                 int* shadowed, int* lit, const char* name)
{
    static uint8_t cls[W * H];
    double l[4] = { light->position[0], light->position[1], light->position[2],
                    light->position[3] };
    classify(s, l, cls, NULL);
    adv_image img = { 0 };
    render_shadow(&img, s,
                  &(adv_projection_shadow_desc){ .plane = { 0, 2, 0, 0 }, .faults = faults }, light,
                  ADV_SHADOW_VISIBILITY);
    int bad = 0;
    *shadowed = *lit = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            uint8_t c = cls[y * W + x];
            if (c == 2 || !interior(cls, x, y))
                continue;
            float want = c == 1 ? 0.0f : 1.0f;
            *shadowed += c == 1;
            *lit += c == 0;
            bad += px(&img, x, y)[0] != want;
        }
    if (bad > 0 && faults == 0)
        adv_test_save_failure(name, &img, NULL, 0);
    adv_image_deinit(&img);
    return bad;
}

static const shape point_scene[] = {
    { false, { -0.6f, 0.6f, 0.2f }, { 0.3f, 0.25f, 0.3f } }, /* a box */
    { true, { 0.6f, 0.9f, -0.3f }, { 0.35f, 0, 0 } },        /* a sphere */
    { false, { 1.4f, 2.2f, 1.2f }, { 0.15f, 0.6f, 0.15f } }, /* rises above the light */
    { true, { -1.0f, -0.15f, -1.0f }, { 0.45f, 0, 0 } },     /* sunk into the floor */
};

static void exact_shadow_point_and_directional(void** state)
{
    (void)state;
    test_scene s;
    build_scene(&s, point_scene, 4, false);
    adv_scene_light light;
    adv_scene_light_default(&light, (const float[4]){ 0.3f, 2.4f, 0.1f, 1 });
    int shadowed, lit;
    int bad = visibility_mismatches(&s, &light, 0, &shadowed, &lit, "projection_point");
    print_message("point light: %d of %d shadow and %d lit interior pixels wrong\n", bad, shadowed,
                  lit);
    assert_int_equal(bad, 0);
    assert_true(shadowed > 1000 && lit > 10000);

    adv_scene_light_default(&light, (const float[4]){ 0.4f, 1.0f, 0.25f, 0 });
    bad = visibility_mismatches(&s, &light, 0, &shadowed, &lit, "projection_directional");
    print_message("directional light: %d of %d shadow and %d lit interior pixels wrong\n", bad,
                  shadowed, lit);
    assert_int_equal(bad, 0);
    assert_true(shadowed > 500 && lit > 10000);

    /* (4) polygon offset: without it the floor's own depth wins at some shadow pixels */
    adv_scene_light_default(&light, (const float[4]){ 0.3f, 2.4f, 0.1f, 1 });
    bad = visibility_mismatches(&s, &light, ADV_PROJECTION_SHADOW_FAULT_NO_OFFSET, &shadowed, &lit,
                                "projection_no_offset");
    print_message("without polygon offset: %d of %d shadow pixels lost\n", bad, shadowed);
    assert_true(bad > 300);
    adv_scene_gl_deinit(&s.gl);
}

/* ---- (2) no pixel darkened twice ------------------------------------------------------------ */

static const shape overlap_scene[] = {
    { false, { -0.3f, 0.5f, 0.0f }, { 0.4f, 0.2f, 0.4f } },
    { false, { 0.2f, 1.2f, 0.3f }, { 0.3f, 0.15f, 0.4f } }, /* its shadow overlaps the first's */
};

static void no_pixel_darkened_twice(void** state)
{
    (void)state;
    test_scene s;
    build_scene(&s, overlap_scene, 2, false);
    adv_scene_light light;
    adv_scene_light_default(&light, (const float[4]){ 0.2f, 1.0f, 0.15f, 0 });
    light.ambient[0] = light.ambient[1] = light.ambient[2] = 0.2f;
    static uint8_t cls[W * H], nb[W * H];
    classify(&s, (const double[4]){ 0.2, 1.0, 0.15, 0 }, cls, nb);
    adv_image lit = { 0 }, once = { 0 }, twice = { 0 };
    render_lit(&lit, &s, &light, NULL);
    adv_projection_shadow_desc d = { .plane = { 0, 1, 0, 0 },
                                     .method = ADV_PROJECTION_SHADOW_DARKEN,
                                     .shadow_color = { 0, 0, 0, 0.5f } };
    render_shadow(&once, &s, &d, &light, ADV_SHADOW_SHADED);
    d.faults = ADV_PROJECTION_SHADOW_FAULT_DOUBLE_BLEND;
    render_shadow(&twice, &s, &d, &light, ADV_SHADOW_SHADED);
    int single = 0, overlap = 0, wrong = 0, darker = 0, lit_wrong = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            if (cls[y * W + x] == 2 || !interior(cls, x, y))
                continue;
            const float *l = px(&lit, x, y), *o = px(&once, x, y), *t = px(&twice, x, y);
            if (cls[y * W + x] == 0) {
                lit_wrong += fabsf(o[0] - l[0]) > 1.0f / 255;
                continue;
            }
            single += nb[y * W + x] == 1;
            overlap += nb[y * W + x] == 2;
            for (int c = 0; c < 3; c++)
                wrong += fabsf(o[c] - 0.5f * l[c]) > 2.0f / 255;
            darker += t[0] < 0.5f * l[0] - 0.05f;
        }
    print_message("%d single and %d overlapping shadow pixels: %d channels off lit/2, %d lit "
                  "pixels changed; without the flip %d darker\n",
                  single, overlap, wrong, lit_wrong, darker);
    assert_true(single > 200 && overlap > 60);
    assert_int_equal(wrong, 0);
    assert_int_equal(lit_wrong, 0);
    assert_true(darker > (single + overlap) * 9 / 10);
    adv_image_deinit(&lit), adv_image_deinit(&once), adv_image_deinit(&twice);
    adv_scene_gl_deinit(&s.gl);
}

/* ---- (3) never off the receiver; (5) the depth left -------------------------------------- */

static const shape edge_scene[] = {
    { false, { 0.6f, 0.9f, 0.3f }, { 0.25f, 0.25f, 0.25f } }, /* its shadow crosses the edge */
};

static void never_off_the_receiver(void** state)
{
    (void)state;
    test_scene s;
    build_scene(&s, edge_scene, 1, true);
    adv_scene_light light;
    adv_scene_light_default(&light, (const float[4]){ -0.6f, 2.5f, -0.4f, 1 });
    static uint8_t cls[W * H];
    static float lit_depth[W * H], depth[W * H];
    classify(&s, (const double[4]){ -0.6, 2.5, -0.4, 1 }, cls, NULL);
    adv_image lit = { 0 }, img = { 0 }, loose = { 0 };
    render_lit(&lit, &s, &light, lit_depth);
    const adv_projection_shadow_method methods[2] = { ADV_PROJECTION_SHADOW_REMOVE_LIGHT,
                                                      ADV_PROJECTION_SHADOW_DARKEN };
    for (int m = 0; m < 2; m++) {
        adv_projection_shadow_desc d = { .plane = { 0, 1, 0, 0 }, .method = methods[m] };
        render_shadow(&img, &s, &d, &light, ADV_SHADOW_SHADED);
        glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
        d.faults = ADV_PROJECTION_SHADOW_FAULT_UNCLIPPED;
        render_shadow(&loose, &s, &d, &light, ADV_SHADOW_SHADED);
        int off = 0, off_loose = 0, floor_shadow = 0, depth_wrong = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                const float *l = px(&lit, x, y), *o = px(&img, x, y), *u = px(&loose, x, y);
                /* GL rows are bottom first, the images top first */
                depth_wrong += depth[(H - 1 - y) * W + x] != lit_depth[(H - 1 - y) * W + x];
                if (cls[y * W + x] != 2) {
                    floor_shadow += cls[y * W + x] == 1 && interior(cls, x, y);
                    continue;
                }
                bool near_floor = !interior(cls, x, y); /* the floor's outline: partial pixels */
                if (near_floor)
                    continue;
                for (int c = 0; c < 3; c++)
                    off += fabsf(o[c] - l[c]) > 2.0f / 255; /* ambient + direct: 2 roundings */
                off_loose += fabsf(u[0] - l[0]) > 0.05f;
            }
        print_message("%s: %d floor shadow pixels; off the floor %d changed (%d without the "
                      "receiver mask); %d depth values differ\n",
                      m == 0 ? "remove light" : "darken", floor_shadow, off, off_loose,
                      depth_wrong);
        assert_true(floor_shadow > 150);
        assert_int_equal(off, 0);
        assert_int_equal(depth_wrong, 0);
        if (m == 1)
            assert_true(off_loose > 500);
        adv_image_deinit(&img), adv_image_deinit(&loose);
    }
    adv_image_deinit(&lit);
    adv_scene_gl_deinit(&s.gl);
}

/* ---- (6) receivers and refusals ------------------------------------------------------------- */

static void receivers_and_refusals(void** state)
{
    (void)state;
    test_scene s;
    build_scene(&s, point_scene, 4, false);
    adv_projection_shadow ps;
    assert_int_equal(
        adv_projection_shadow_init(&ps, &(adv_projection_shadow_desc){ .plane = { 0, -3, 0, 0 } }),
        ADV_OK);
    bool flags[5];
    assert_int_equal(adv_projection_shadow_receivers(flags, &ps, &s.gl), 1);
    assert_true(flags[0] && !flags[1] && !flags[2] && !flags[3] && !flags[4]);
    /* given flags win */
    const bool given[5] = { false, true, false, false, false };
    assert_int_equal(
        adv_projection_shadow_init(&ps, &(adv_projection_shadow_desc){ .plane = { 0, 1, 0, 0 },
                                                                       .receivers = given,
                                                                       .receiver_count = 5 }),
        ADV_OK);
    assert_int_equal(adv_projection_shadow_receivers(flags, &ps, &s.gl), 1);
    assert_true(!flags[0] && flags[1]);

    adv_test_log_clear();
    assert_int_equal(adv_projection_shadow_init(&ps, &(adv_projection_shadow_desc){ 0 }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("desc.plane has a zero normal"));
    assert_int_equal(adv_projection_shadow_init(
                         &ps, &(adv_projection_shadow_desc){ .plane = { 0, 1, 0, 0 },
                                                             .shadow_color = { 0, 0, 0, 2 } }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("desc.shadow_color"));

    /* a framebuffer without stencil */
    adv_target plain;
    assert_int_equal(
        adv_target_init(&plain,
                        &(adv_target_desc){ .width = 8, .height = 8, .depth = ADV_DEPTH_NONE }),
        ADV_OK);
    assert_int_equal(
        adv_projection_shadow_init(&ps, &(adv_projection_shadow_desc){ .plane = { 0, 1, 0, 0 } }),
        ADV_OK);
    adv_target_bind(&plain);
    adv_scene_light light;
    adv_scene_light_default(&light, (const float[4]){ 0, 3, 0, 1 });
    adv_test_log_clear();
    assert_int_equal(
        adv_projection_shadow_draw(&ps, &f.classic, &s.gl, &f.view, &light, 1, ADV_SHADOW_SHADED),
        ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("has no depth buffer (required by projection shadows)"));
    adv_test_log_clear();
    assert_int_equal(
        adv_projection_shadow_draw(&ps, &f.classic, &s.gl, &f.view, &light, 0, ADV_SHADOW_SHADED),
        ADV_ERR_INVALID_ARGUMENT);
    adv_target_deinit(&plain);
    adv_test_log_clear();
    adv_test_assert_no_gl_errors(adv_test_ctx(), "refusals");
    adv_scene_gl_deinit(&s.gl);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(exact_shadow_point_and_directional),
        cmocka_unit_test(no_pixel_darkened_twice),
        cmocka_unit_test(never_off_the_receiver),
        cmocka_unit_test(receivers_and_refusals),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
