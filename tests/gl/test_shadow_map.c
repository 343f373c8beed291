/* advgl/shadow_map_gl.h: shadow maps (course 9.4.3) against the exact shadows of
 * tests/common/shadow_analytic.h, on a sphere and a box (resting on it) over a floor, for a
 * directional light (orthographic map), a spotlight (perspective map) and a point light (cube
 * map). Every pixel whose centre sees the floor is classified twice: the technique's
 * visibility (ADV_SHADOW_VISIBILITY output, lit when > 1/2) and the exact test of the floor
 * point against the exact sphere and box.
 * Proofs:
 *  (1) agreement >= 99% at the default size and bias on floor pixels farther than a margin
 *      (0.06, about 1.5 pixels) from the exact shadow edge, for each light;
 *  (2) the misclassified share of all floor pixels (no margin) falls as the map grows
 *      (256 -> 1024) for each light;
 *  (3) acne, the negative control: with no bias at all many exactly lit floor pixels
 *      (> 10%) are shadowed by the floor itself;
 *  (4) peter-panning: with a huge bias the contact shadow by the box's foot detaches
 *      (measured: most of the exactly shadowed band within 0.3 of the foot comes out lit),
 *      while at the default bias it stays;
 *  (5) percentage-closer filtering: a 5 x 5 kernel gives intermediate values (many), only
 *      within the kernel's reach of an exact edge; one nearest tap gives none at all;
 *  (6) composition: the shaded picture is AMBIENT + visibility * DIRECT of advgl/scene_gl.h
 *      within 3/255 (the lookup scales the direct term only), and per-vertex lighting with a
 *      lookup is the Gouraud LIT colour where lit and the AMBIENT colour where shadowed;
 *  (7) bad parameters are refused, naming the field. */
#include "advgl_test.h"
#include "test_canvas.h"
#include "box_model.h"
#include "shadow_analytic.h"

#include <advgl/shadow_map_gl.h>
#include <advgl/solids.h>

#include <cglm/cglm.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

enum { W = 224, H = 192 };

/* The scene: a 6 x 6 floor slab with its top at y = 0, a sphere, a box standing on it. */
static const shadow_sphere sphere = { { -0.8, 1.1, 0.2 }, 0.55 };
static const shadow_box box = { { 0.6, 0.0, -0.9 }, { 1.5, 0.8, 0.1 } };
static const double floor_plane[4] = { 0, 1, 0, 0 };

enum { DIRECTIONAL, SPOT, POINT, LIGHTS };
static const char* const light_names[LIGHTS] = { "directional", "spot", "point" };

static struct fixture {
    adv_classic classic;
    adv_target target;
    adv_mesh cube, ball;
    adv_scene_gl scene;
    adv_scene_view wide, close; /* the whole floor; a close-up of the shadows */
    double wide_eye[3], close_eye[3];
    const adv_scene_view* view; /* the one render and floor_point use */
    const double* eye;
    adv_scene_light lights[LIGHTS];
    adv_shadow_map sm;
} f;

static int setup(void** state)
{
    if (adv_test_canvas_setup(state, &f.classic, &f.target, W, H) != 0)
        return -1;
    assert_int_equal(adv_solid_box(&f.cube, NULL), ADV_OK);
    assert_int_equal(adv_solid_sphere(&f.ball, 96, 48, NULL), ADV_OK);
    mat4 floor_m, ball_m, box_m;
    box_model(floor_m, (double[3]){ -3, -0.1, -3 }, (double[3]){ 3, 0, 3 });
    glm_translate_make(ball_m, (vec3){ (float)sphere.center[0], (float)sphere.center[1],
                                       (float)sphere.center[2] });
    glm_scale_uni(ball_m, (float)sphere.radius);
    box_model(box_m, box.min, box.max);
    adv_scene_object objects[] = {
        { .mesh = &f.cube, .model = (const float*)floor_m, .color = { 0.8f, 0.8f, 0.75f, 1 } },
        { .mesh = &f.ball,
          .model = (const float*)ball_m,
          .color = { 0.3f, 0.5f, 0.8f, 1 },
          .specular = { 0.4f, 0.4f, 0.4f },
          .shininess = 30 },
        { .mesh = &f.cube, .model = (const float*)box_m, .color = { 0.8f, 0.4f, 0.2f, 1 } },
    };
    assert_int_equal(adv_scene_gl_init(&f.scene, objects, 3), ADV_OK);
    f.wide_eye[0] = 0.5, f.wide_eye[1] = 6.5, f.wide_eye[2] = 5.5;
    glm_lookat((vec3){ 0.5f, 6.5f, 5.5f }, (vec3){ 0, 0, -0.3f }, (vec3){ 0, 1, 0 }, f.wide.view);
    glm_perspective(glm_rad(42.0f), (float)W / H, 2.0f, 20.0f, f.wide.proj);
    f.close_eye[0] = 0.2, f.close_eye[1] = 3.5, f.close_eye[2] = 3.0;
    glm_lookat((vec3){ 0.2f, 3.5f, 3.0f }, (vec3){ -0.2f, 0, 0.2f }, (vec3){ 0, 1, 0 },
               f.close.view);
    glm_perspective(glm_rad(36.0f), (float)W / H, 1.0f, 20.0f, f.close.proj);
    f.view = &f.wide, f.eye = f.wide_eye;
    adv_scene_light_default(&f.lights[DIRECTIONAL], (const float[4]){ 0.45f, 1.0f, -0.5f, 0 });
    adv_scene_light* spot = &f.lights[SPOT];
    adv_scene_light_default(spot, (const float[4]){ -0.3f, 4.0f, -1.8f, 1 });
    spot->spot_cutoff = 40.0f;
    spot->spot_direction[0] = 0.4f, spot->spot_direction[1] = -4.0f;
    spot->spot_direction[2] = 2.0f;
    adv_scene_light_default(&f.lights[POINT], (const float[4]){ 0.2f, 2.2f, 0.4f, 1 });
    for (int i = 0; i < LIGHTS; i++) {
        f.lights[i].color[0] = f.lights[i].color[1] = f.lights[i].color[2] = 0.7f;
        f.lights[i].ambient[0] = f.lights[i].ambient[1] = f.lights[i].ambient[2] = 0.1f;
    }
    assert_int_equal(adv_shadow_map_init(&f.sm, NULL), ADV_OK);
    return 0;
}

static int teardown(void** state)
{
    adv_shadow_map_deinit(&f.sm);
    adv_scene_gl_deinit(&f.scene);
    adv_mesh_deinit(&f.ball);
    adv_mesh_deinit(&f.cube);
    return adv_test_canvas_teardown(state, &f.classic, &f.target);
}

/* Each test starts with the wide view. */
static int wide_view(void** state)
{
    (void)state;
    f.view = &f.wide, f.eye = f.wide_eye;
    return 0;
}

/* ---- rendering ---------------------------------------------------------------------------- */

static void clear(void) { adv_test_canvas_clear(&f.target, (const float[4]){ 0, 0, 0, 1 }); }

/* The technique's picture (red channel per pixel, top row first) with desc. */
static void render(float* out, int light, const adv_shadow_map_desc* desc, adv_shadow_output o)
{
    assert_int_equal(adv_shadow_map_set_desc(&f.sm, desc), ADV_OK);
    clear();
    assert_int_equal(
        adv_shadow_map_draw(&f.sm, &f.classic, &f.scene, f.view, &f.lights[light], 1, o), ADV_OK);
    adv_image img = { 0 };
    assert_int_equal(adv_target_read(&f.target, &img, ADV_PIXEL_F32), ADV_OK);
    const float* p = (const float*)img.pixels;
    for (size_t i = 0; i < (size_t)W * H; i++)
        out[i] = p[4 * i];
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "shadow_map render");
}

/* ---- the exact reference ------------------------------------------------------------------ */

static double light4(int light, int k) { return f.lights[light].position[k]; }

static bool blocked(int light, const double p[3])
{
    const double l[4] = { light4(light, 0), light4(light, 1), light4(light, 2), light4(light, 3) };
    return shadow_blocked_by_sphere(p, l, &sphere, 1e-9) || shadow_blocked_by_box(p, l, &box, 1e-9);
}

/* Inside the spot's cone by at least `margin_deg` (every point for the other lights). */
static bool in_cone(int light, const double p[3], double margin_deg)
{
    const adv_scene_light* l = &f.lights[light];
    if (l->spot_cutoff >= 180.0f)
        return true;
    double d[3], s[3], dl = 0, sl = 0, dot = 0;
    for (int k = 0; k < 3; k++) {
        d[k] = p[k] - l->position[k];
        s[k] = l->spot_direction[k];
        dl += d[k] * d[k], sl += s[k] * s[k], dot += d[k] * s[k];
    }
    return dot / sqrt(dl * sl) > cos((l->spot_cutoff - margin_deg) * GLM_PI / 180);
}

/* Whether every floor point within radius r of p (16 directions, r and r / 2) has p's
 * classification: p is then at least r from the exact shadow edge. */
static bool away_from_edge(int light, const double p[3], double r)
{
    bool b = blocked(light, p);
    for (int ring = 1; ring <= 2; ring++)
        for (int k = 0; k < 16; k++) {
            double a = k * GLM_PI / 8,
                   q[3] = { p[0] + r / ring * cos(a), 0, p[2] + r / ring * sin(a) };
            if (blocked(light, q) != b)
                return false;
        }
    return true;
}

/* The floor point pixel (x, y) sees: false when the pixel misses the floor, or sees (or
 * grazes, within 0.02) the sphere or the box first. */
static bool floor_point(int x, int y, double p[3])
{
    if (!shadow_pixel_on_plane((const float*)f.view->view, (const float*)f.view->proj, W, H, x, y,
                               floor_plane, p))
        return false;
    if (fabs(p[0]) > 2.95 || fabs(p[2]) > 2.95)
        return false;
    const double eye[4] = { f.eye[0], f.eye[1], f.eye[2], 1 };
    shadow_sphere big = sphere;
    big.radius += 0.02;
    shadow_box wide = box;
    for (int k = 0; k < 3; k++)
        wide.min[k] -= 0.02, wide.max[k] += 0.02;
    return !shadow_blocked_by_sphere(p, eye, &big, 1e-9) &&
           !shadow_blocked_by_box(p, eye, &wide, 1e-9);
}

typedef struct tally {
    size_t pixels, wrong, lit, lit_wrong;
} tally;

/* Compare a visibility picture with the exact shadow on floor pixels at least `margin` from
 * an edge (0: all of them) and inside the spot's cone. */
static tally compare(const float* vis, int light, double margin)
{
    tally t = { 0 };
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double p[3];
            if (!floor_point(x, y, p) || !in_cone(light, p, 2.0))
                continue;
            if (margin > 0 && !away_from_edge(light, p, margin))
                continue;
            bool exact_lit = !blocked(light, p);
            bool map_lit = vis[(size_t)y * W + x] > 0.5f;
            t.pixels++;
            t.wrong += exact_lit != map_lit;
            t.lit += exact_lit;
            t.lit_wrong += exact_lit && !map_lit;
        }
    return t;
}

static float pictures[2][W * H];

/* A grey picture of values in [0, 1] under the test output (for a person to look at). */
static void save_picture(const char* name, const float* v)
{
    adv_image img = { 0 };
    assert_int_equal(adv_image_init(&img, W, H, 4, ADV_PIXEL_U8, NULL), ADV_OK);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            uint8_t g = (uint8_t)lrintf(255.0f * fminf(fmaxf(v[(size_t)y * W + x], 0.0f), 1.0f));
            uint8_t* px = adv_image_row_u8(&img, (uint32_t)y) + 4 * x;
            px[0] = px[1] = px[2] = g, px[3] = 255;
        }
    adv_test_save_failure(name, &img, NULL, 0);
    adv_image_deinit(&img);
}

/* ---- (1) agreement at the defaults, (2) falling with the size ------------------------------ */

static void agrees_at_the_defaults(void** state)
{
    (void)state;
    for (int l = 0; l < LIGHTS; l++) {
        render(pictures[0], l, NULL, ADV_SHADOW_VISIBILITY);
        tally t = compare(pictures[0], l, 0.06);
        double share = 1.0 - (double)t.wrong / (double)t.pixels;
        if (share < 0.99)
            save_picture("shadow_map-agreement", pictures[0]);
        print_message("%s: agreement %.4f on %zu floor pixels (%zu lit)\n", light_names[l], share,
                      t.pixels, t.lit);
        assert_true(t.pixels > 8000 && t.lit > 2000 && t.pixels - t.lit > 1000);
        assert_true(share >= 0.99);
    }
}

static void errors_fall_as_the_map_grows(void** state)
{
    (void)state;
    const int sizes[] = { 128, 256, 512, 1024 };
    f.view = &f.close, f.eye = f.close_eye; /* pixels smaller than the map's texels */
    for (int l = 0; l < LIGHTS; l++) {
        double share[4];
        for (int s = 0; s < 4; s++) {
            render(pictures[0], l, &(adv_shadow_map_desc){ .size = sizes[s] },
                   ADV_SHADOW_VISIBILITY);
            tally t = compare(pictures[0], l, 0.0);
            share[s] = (double)t.wrong / (double)t.pixels;
        }
        print_message("%s: misclassified %.4f (128) %.4f (256) %.4f (512) %.4f (1024)\n",
                      light_names[l], share[0], share[1], share[2], share[3]);
        if (!(share[3] < 0.5 * share[1]))
            save_picture("shadow_map-close-1024", pictures[0]);
        assert_true(share[1] < share[0] && share[2] < share[1] && share[3] < share[2]);
        assert_true(share[3] < 0.5 * share[1]); /* 1024 against 256 */
    }
}

/* The box's top (facing a point light square on: no depth slope in the -y face) stays lit:
 * the share of its visible pixels the map calls lit, with the given units of bias. */
static double box_top_lit(int light, const adv_shadow_map_desc* desc)
{
    render(pictures[0], light, desc, ADV_SHADOW_VISIBILITY);
    const double top[4] = { 0, 1, 0, -box.max[1] };
    size_t n = 0, lit = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double p[3];
            if (!shadow_pixel_on_plane((const float*)f.view->view, (const float*)f.view->proj, W, H,
                                       x, y, top, p))
                continue;
            if (p[0] < box.min[0] + 0.03 || p[0] > box.max[0] - 0.03 || p[2] < box.min[2] + 0.03 ||
                p[2] > box.max[2] - 0.03 || blocked(light, p))
                continue;
            n++;
            lit += pictures[0][(size_t)y * W + x] > 0.5f;
        }
    assert_true(n > 300);
    return (double)lit / (double)n;
}

/* Seen from 20 units away (a narrow field of view): the eye-space positions carry rounding
 * that the default bias's precision term must cover. */
static void square_on_surfaces_stay_lit(void** state)
{
    (void)state;
    adv_scene_view far_view;
    glm_lookat((vec3){ 7, 12, 14 }, (vec3){ 1.05f, 0.8f, -0.4f }, (vec3){ 0, 1, 0 }, far_view.view);
    glm_perspective(glm_rad(7.0f), (float)W / H, 5.0f, 40.0f, far_view.proj);
    double far_eye[3] = { 7, 12, 14 };
    f.view = &far_view, f.eye = far_eye;
    for (int l = 0; l < LIGHTS; l++) {
        double with_default = box_top_lit(l, NULL);
        float units = f.sm.units;
        double with_4 = box_top_lit(
            l, &(adv_shadow_map_desc){ .custom_bias = true, .bias_factor = 2, .bias_units = 4 });
        print_message("%s, seen from afar: box top lit %.4f (default bias: units %.1f), %.4f "
                      "(units 4)\n",
                      light_names[l], with_default, (double)units, with_4);
        assert_true(with_default >= 0.999);
        if (l == POINT) /* the negative control: without the precision term, acne */
            assert_true(with_4 < 0.995);
    }
}

/* ---- (3) acne, (4) peter-panning ----------------------------------------------------------- */

static void no_bias_gives_acne(void** state)
{
    (void)state;
    for (int l = 0; l < LIGHTS; l++) {
        render(pictures[0], l, &(adv_shadow_map_desc){ .custom_bias = true },
               ADV_SHADOW_VISIBILITY);
        tally t = compare(pictures[0], l, 0.06);
        double acne = (double)t.lit_wrong / (double)t.lit;
        print_message("%s, no bias: %.3f of the lit floor is shadowed (acne)\n", light_names[l],
                      acne);
        assert_true(acne > 0.10);
    }
}

/* Of the exactly shadowed floor within `band` of the box's foot (outside it), the share the
 * map calls lit: the contact shadow that detached. */
static double detached(const float* vis, int light, double band)
{
    size_t n = 0, lit = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double p[3];
            if (!floor_point(x, y, p) || !blocked(light, p))
                continue;
            double dx = fmax(fmax(box.min[0] - p[0], p[0] - box.max[0]), 0.0);
            double dz = fmax(fmax(box.min[2] - p[2], p[2] - box.max[2]), 0.0);
            double d = sqrt(dx * dx + dz * dz);
            if (d < 0.05 || d > band)
                continue;
            n++;
            lit += vis[(size_t)y * W + x] > 0.5f;
        }
    assert_true(n > 100);
    return (double)lit / (double)n;
}

static void huge_bias_detaches_the_contact_shadow(void** state)
{
    (void)state;
    for (int l = 0; l < LIGHTS; l += 2) { /* directional and point */
        render(pictures[0], l, NULL, ADV_SHADOW_VISIBILITY);
        double at_default = detached(pictures[0], l, 0.3);
        render(pictures[1], l,
               &(adv_shadow_map_desc){ .custom_bias = true, .bias_factor = 8, .bias_units = 2e6f },
               ADV_SHADOW_VISIBILITY);
        double at_huge = detached(pictures[1], l, 0.3);
        print_message("%s: contact shadow lit %.3f (default bias), %.3f (huge bias)\n",
                      light_names[l], at_default, at_huge);
        assert_true(at_default < 0.02);
        assert_true(at_huge > 0.5);
    }
}

/* ---- (5) percentage-closer filtering -------------------------------------------------------- */

static void pcf_is_soft_only_near_edges(void** state)
{
    (void)state;
    for (int l = 0; l < LIGHTS; l++) {
        render(pictures[0], l, &(adv_shadow_map_desc){ .size = 512, .kernel = 5 },
               ADV_SHADOW_VISIBILITY);
        render(pictures[1], l,
               &(adv_shadow_map_desc){ .size = 512, .filter = ADV_SHADOW_FILTER_NEAREST },
               ADV_SHADOW_VISIBILITY);
        size_t soft = 0, far_soft = 0, hard_soft = 0, floor = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                double p[3];
                if (!floor_point(x, y, p) || !in_cone(l, p, 2.0))
                    continue;
                floor++;
                float v = pictures[0][(size_t)y * W + x], h = pictures[1][(size_t)y * W + x];
                hard_soft += h != 0.0f && h != 1.0f;
                if (v > 0.02f && v < 0.98f) {
                    soft++;
                    far_soft += away_from_edge(l, p, 0.15);
                }
            }
        print_message("%s: 5x5 PCF %zu intermediate pixels of %zu, %zu far from an edge; one "
                      "nearest tap %zu\n",
                      light_names[l], soft, floor, far_soft, hard_soft);
        if (far_soft != 0 || hard_soft != 0) {
            save_picture("shadow_map-pcf5", pictures[0]);
            save_picture("shadow_map-nearest", pictures[1]);
        }
        assert_true(soft > 150);
        assert_int_equal(far_soft, 0);
        assert_int_equal(hard_soft, 0);
    }
}

/* ---- (6) composition --------------------------------------------------------------------- */

/* A scene_gl pass alone (no shadow) into the target; RGB floats. */
static void scene_pass(float* rgb, const adv_scene_pass* pass)
{
    clear();
    glEnable(GL_DEPTH_TEST);
    assert_int_equal(adv_scene_gl_draw(&f.scene, &f.classic, pass), ADV_OK);
    glDisable(GL_DEPTH_TEST);
    adv_image img = { 0 };
    assert_int_equal(adv_target_read(&f.target, &img, ADV_PIXEL_F32), ADV_OK);
    const float* p = (const float*)img.pixels;
    for (size_t i = 0; i < (size_t)W * H; i++)
        for (int c = 0; c < 3; c++)
            rgb[3 * i + c] = p[4 * i + c];
    adv_image_deinit(&img);
}

static float rgb[4][W * H * 3];

static void shaded_is_ambient_plus_visible_direct(void** state)
{
    (void)state;
    for (int l = 0; l < LIGHTS; l++) {
        adv_scene_pass pass = {
            .view = f.view, .lights = &f.lights[l], .light_count = 1, .lighting = ADV_SCENE_AMBIENT
        };
        scene_pass(rgb[0], &pass);
        pass.lighting = ADV_SCENE_DIRECT;
        scene_pass(rgb[1], &pass);
        render(pictures[0], l, NULL, ADV_SHADOW_VISIBILITY);
        assert_int_equal(adv_shadow_map_set_desc(&f.sm, NULL), ADV_OK);
        clear();
        assert_int_equal(adv_shadow_map_draw(&f.sm, &f.classic, &f.scene, f.view, &f.lights[l], 1,
                                             ADV_SHADOW_SHADED),
                         ADV_OK);
        adv_image img = { 0 };
        assert_int_equal(adv_target_read(&f.target, &img, ADV_PIXEL_F32), ADV_OK);
        const float* shaded = (const float*)img.pixels;
        double worst = 0, direct_max = 0;
        size_t shadowed = 0;
        for (size_t i = 0; i < (size_t)W * H; i++) {
            float v = pictures[0][i];
            shadowed += v < 0.5f && rgb[1][3 * i] > 0.1f;
            for (int c = 0; c < 3; c++) {
                double want = rgb[0][3 * i + c] + v * rgb[1][3 * i + c];
                worst = fmax(worst, fabs(shaded[4 * i + c] - fmin(want, 1.0)));
                direct_max = fmax(direct_max, rgb[1][3 * i + c]);
            }
        }
        adv_image_deinit(&img);
        print_message("%s: shaded vs ambient + visibility * direct %.4f (%zu shadowed pixels)\n",
                      light_names[l], worst, shadowed);
        assert_true(worst <= 3.0 / 255);
        assert_true(shadowed > 1000 && direct_max > 0.3);
    }
}

static void per_vertex_lookup_mixes_gouraud_colours(void** state)
{
    (void)state;
    const int l = DIRECTIONAL;
    adv_classic_state gouraud;
    adv_classic_state_default(&gouraud); /* eval: per vertex */
    adv_scene_pass pass = { .view = f.view,
                            .lights = &f.lights[l],
                            .light_count = 1,
                            .lighting = ADV_SCENE_LIT,
                            .base = &gouraud };
    scene_pass(rgb[0], &pass); /* unshadowed Gouraud */
    pass.lighting = ADV_SCENE_AMBIENT;
    scene_pass(rgb[1], &pass); /* what a shadow leaves, Gouraud */
    render(pictures[0], l, &(adv_shadow_map_desc){ .filter = ADV_SHADOW_FILTER_NEAREST },
           ADV_SHADOW_VISIBILITY); /* (for its map) */
    adv_classic_state with = gouraud;
    adv_shadow_map_lookup(&with, &f.sm, f.view, 0);
    pass.lighting = ADV_SCENE_LIT;
    pass.base = &with;
    scene_pass(rgb[2], &pass);
    /* the lookup alone: unlit white times its visibility (the map's verdict, whichever way
     * the surface faces) */
    static const float white[4] = { 1, 1, 1, 1 };
    pass.lighting = ADV_SCENE_UNLIT;
    pass.color = white;
    scene_pass(rgb[3], &pass);
    double worst_lit = 0, worst_dark = 0;
    size_t lit = 0, dark = 0;
    for (size_t i = 0; i < (size_t)W * H; i++) {
        bool v = rgb[3][3 * i] > 0.5f;
        for (int c = 0; c < 3; c++) {
            double d = fabs(rgb[2][3 * i + c] - rgb[v ? 0 : 1][3 * i + c]);
            if (v)
                worst_lit = fmax(worst_lit, d);
            else
                worst_dark = fmax(worst_dark, d);
        }
        lit += v && rgb[0][3 * i] > 0.05f;
        dark += !v && rgb[0][3 * i] - rgb[1][3 * i] > 0.1f;
    }
    print_message("per vertex: lit pixels %zu within %.4f of LIT, shadowed %zu within %.4f of "
                  "AMBIENT\n",
                  lit, worst_lit, dark, worst_dark);
    assert_true(lit > 5000 && dark > 1000);
    assert_true(worst_lit <= 1.0 / 255 && worst_dark <= 1.0 / 255);
}

/* ---- (7) bad parameters ------------------------------------------------------------------- */

static void bad_parameters_are_refused(void** state)
{
    (void)state;
    adv_test_log_capture();
    adv_shadow_map sm;
    assert_int_equal(adv_shadow_map_init(&sm, &(adv_shadow_map_desc){ .size = 8 }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("size 8"));
    assert_true(sm.fbo == 0 && sm.map == 0);
    assert_int_equal(adv_shadow_map_init(&sm, &(adv_shadow_map_desc){ .kernel = 9 }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("kernel 9"));
    assert_int_equal(adv_shadow_map_set_desc(
                         &f.sm, &(adv_shadow_map_desc){ .custom_bias = true, .bias_units = NAN }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("bias_units nan"));
    assert_int_equal(f.sm.desc.size, ADV_SHADOW_MAP_DEFAULT_SIZE); /* unchanged */
    clear();
    assert_int_equal(
        adv_shadow_map_draw(&f.sm, &f.classic, &f.scene, f.view, f.lights, 0, ADV_SHADOW_SHADED),
        ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("0 lights"));
    adv_scene_light zero;
    adv_scene_light_default(&zero, (const float[4]){ 0, 0, 0, 0 });
    assert_int_equal(adv_shadow_map_render(&f.sm, &f.classic, &f.scene, &zero, f.view),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("direction (0, 0, 0)"));
    adv_test_log_clear();
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup(agrees_at_the_defaults, wide_view),
        cmocka_unit_test_setup(errors_fall_as_the_map_grows, wide_view),
        cmocka_unit_test_setup(square_on_surfaces_stay_lit, wide_view),
        cmocka_unit_test_setup(no_bias_gives_acne, wide_view),
        cmocka_unit_test_setup(huge_bias_detaches_the_contact_shadow, wide_view),
        cmocka_unit_test_setup(pcf_is_soft_only_near_edges, wide_view),
        cmocka_unit_test_setup(shaded_is_ambient_plus_visible_direct, wide_view),
        cmocka_unit_test_setup(per_vertex_lookup_mixes_gouraud_colours, wide_view),
        cmocka_unit_test_setup(bad_parameters_are_refused, wide_view),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
