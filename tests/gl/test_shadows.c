/* Every shadow method of advgl/shadows_gl.h on the shadow scenes of scenes/, scored against
 * the CPU ray caster of the exact shapes (tests/common/shadow_raycast.h), which shares no code
 * with them. Proofs of issue 13: shadow volumes (auto and z-fail, the eye inside a volume
 * included, two lights) agree on >= 99.9% of the pixels away from silhouettes and shadow
 * edges; projection shadows on all of the ground plane's; shadow maps on >= 99% at the default size and bias, the misclassified share falling
 * as the map grows; soft shadows (the area light sampled) within a mean of 0.03 of the
 * reference's fraction. The negative control: the unshadowed picture ("none") misses a
 * thousand pixels of shadow, so the comparison can fail. */
#include "advgl_test.h"
#include "test_canvas.h"
#include "csg_raycast.h"
#include "shadow_raycast.h"

#include <advgl/scene_objects.h>
#include <advgl/shadows_gl.h>

#include <stdio.h>
#include <stdlib.h>

enum { W = 256, H = 192, SILHOUETTE_MARGIN = 2, EDGE_MARGIN = 2 };

static adv_classic classic;
static adv_target target;

static int setup(void** state) { return adv_test_canvas_setup(state, &classic, &target, W, H); }

static int teardown(void** state) { return adv_test_canvas_teardown(state, &classic, &target); }

typedef struct loaded {
    adv_scene scene;
    adv_scene_gl gl;
    adv_scene_light lights[ADV_SCENE_MAX_LIGHTS];
    size_t light_count;
    adv_scene_view view;
} loaded;

static void load(loaded* l, const char* name)
{
    char path[1024];
    const char* dir = getenv("ADVGL_SCENES");
    assert_non_null(dir);
    snprintf(path, sizeof path, "%s/%s", dir, name);
    assert_int_equal(adv_scene_load(&l->scene, path, NULL), ADV_OK);
    assert_int_equal(adv_scene_gl_init_scene(&l->gl, &l->scene), ADV_OK);
    l->light_count = adv_scene_lights(l->lights, &l->scene);
    adv_scene_camera_matrices(&l->scene.camera, (float)W / H, (float*)l->view.view,
                              (float*)l->view.proj);
}

static void unload(loaded* l)
{
    adv_scene_gl_deinit(&l->gl);
    adv_scene_deinit(&l->scene);
}

/* The method's blocked fraction for light `light`: 1 - its visibility picture, cleared white
 * so the background is 0 as in the reference. */
static void gl_mask(adv_image* mask, loaded* l, size_t light, const adv_shadows_desc* desc)
{
    adv_shadows* sh = NULL;
    assert_int_equal(adv_shadows_create(&sh, desc), ADV_OK);
    adv_test_canvas_clear(&target, (const float[4]){ 1, 1, 1, 1 });
    glEnable(GL_DEPTH_TEST);
    assert_int_equal(adv_shadows_draw(sh, &classic, &l->gl, &l->view, &l->lights[light], 1,
                                      ADV_SHADOW_VISIBILITY),
                     ADV_OK);
    glDisable(GL_DEPTH_TEST);
    adv_shadows_destroy(sh);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "shadows draw");
    adv_image rgba = { 0 };
    assert_int_equal(adv_target_read(&target, &rgba, ADV_PIXEL_F32), ADV_OK);
    assert_int_equal(adv_image_init(mask, W, H, 1, ADV_PIXEL_F32, NULL), ADV_OK);
    for (size_t i = 0; i < (size_t)W * H; i++)
        ((float*)mask->pixels)[i] = 1.0f - ((const float*)rgba.pixels)[i * 4];
    adv_image_deinit(&rgba);
}

/* Score the method on light `light` of the scene: the share of considered pixels that agree
 * (hard) and the mean absolute difference (soft, penumbrae included). */
static shadow_raycast_score score_on(loaded* l, size_t light, const adv_shadows_desc* desc,
                                     const char* label, long only, int edge_margin)
{
    adv_image ref = { 0 }, ids = { 0 }, mask = { 0 };
    shadow_raycast_desc rd = { .width = W,
                               .height = H,
                               .view = (const float*)l->view.view,
                               .proj = (const float*)l->view.proj,
                               .light = &l->scene.lights[light],
                               .light_samples = 256 };
    assert_int_equal(shadow_raycast(&ref, &ids, &l->scene, &rd), ADV_OK);
    gl_mask(&mask, l, light, desc);
    /* only >= 1: the pixels showing that primitive (1-based) alone */
    shadow_raycast_score s;
    shadow_raycast_compare_on(&s, &ref, &ids, &mask, SILHOUETTE_MARGIN,
                              l->lights[light].radius > 0 ? 0 : edge_margin, only >= 1 ? only : -1);
    assert_true(s.agree <= s.considered);
    print_message("%-34s light %zu: %zu of %zu agree (%.4f%%), mean |diff| %.4f\n", label, light,
                  s.agree, s.considered, 100.0 * s.agree_fraction, s.mean_abs_diff);
    if (s.agree_fraction < 0.999) {
        char name[128];
        snprintf(name, sizeof name, "shadows_%s_%zu", label, light);
        adv_test_save_failure(name, &mask, &ref, 0.5);
    }
    adv_image_deinit(&ref), adv_image_deinit(&ids), adv_image_deinit(&mask);
    assert_true(s.considered > (size_t)W * H / 8);
    return s;
}

static shadow_raycast_score score(loaded* l, size_t light, const adv_shadows_desc* desc,
                                  const char* label)
{
    return score_on(l, light, desc, label, 0, EDGE_MARGIN);
}

/* The same with the pixels by shadow edges counted too (where a map's resolution shows). */
static shadow_raycast_score score_with_edges(loaded* l, size_t light, const adv_shadows_desc* desc,
                                             const char* label)
{
    return score_on(l, light, desc, label, 0, 0);
}

static const char* const hard_scenes[] = { "shadow_spheres.json", "shadow_inside.json",
                                           "shadow_two_lights.json" };

static void volumes_agree(void** state)
{
    (void)state;
    const adv_shadow_method methods[] = { ADV_SHADOWS_VOLUME, ADV_SHADOWS_VOLUME_ZFAIL };
    for (size_t sc = 0; sc < sizeof hard_scenes / sizeof hard_scenes[0]; sc++) {
        loaded l = { 0 };
        load(&l, hard_scenes[sc]);
        for (size_t m = 0; m < 2; m++)
            for (size_t li = 0; li < l.light_count; li++) {
                char label[96];
                snprintf(label, sizeof label, "%s %s", hard_scenes[sc],
                         adv_shadow_method_name(methods[m]));
                shadow_raycast_score s =
                    score(&l, li, &(adv_shadows_desc){ .method = methods[m] }, label);
                assert_true(s.agree_fraction >= 0.999);
            }
        unload(&l);
    }
}

/* Shadow maps: >= 99% at the default size (1024) and bias, with the misclassified share,
 * edges included, falling as the map grows. */
static void maps_agree(void** state)
{
    (void)state;
    for (size_t sc = 0; sc < sizeof hard_scenes / sizeof hard_scenes[0]; sc++) {
        loaded l = { 0 };
        load(&l, hard_scenes[sc]);
        for (size_t li = 0; li < l.light_count; li++) {
            char label[96];
            snprintf(label, sizeof label, "%s map", hard_scenes[sc]);
            shadow_raycast_score s =
                score(&l, li, &(adv_shadows_desc){ .method = ADV_SHADOWS_MAP }, label);
            assert_true(s.agree_fraction >= 0.99);
        }
        unload(&l);
    }
    loaded l = { 0 };
    load(&l, "shadow_spheres.json");
    const int sizes[3] = { 128, 512, 2048 };
    double wrong[3];
    for (int i = 0; i < 3; i++) {
        char label[64];
        snprintf(label, sizeof label, "shadow_spheres.json map %d", sizes[i]);
        shadow_raycast_score s = score_with_edges(
            &l, 0, &(adv_shadows_desc){ .method = ADV_SHADOWS_MAP, .map_size = sizes[i] }, label);
        wrong[i] = 1.0 - s.agree_fraction;
    }
    assert_true(wrong[1] < wrong[0] && wrong[2] < wrong[1]);
    unload(&l);
}

/* Projection shadows fall on the receiver plane only: on the ground's pixels (its top face
 * is y = 0) they are the exact shadows of every caster. */
static void projection_on_the_receiver(void** state)
{
    (void)state;
    loaded l = { 0 };
    load(&l, "shadow_spheres.json");
    shadow_raycast_score s = score_on(&l, 0,
                                      &(adv_shadows_desc){ .method = ADV_SHADOWS_PROJECTION,
                                                           .has_receiver = true,
                                                           .receiver = { 0, 1, 0, 0 } },
                                      "shadow_spheres.json projection", 1, EDGE_MARGIN);
    assert_true(s.agree_fraction >= 0.999);
    /* the negative control: no shadows at all must fail on the same pixels */
    shadow_raycast_score none = score_on(&l, 0, &(adv_shadows_desc){ .method = ADV_SHADOWS_NONE },
                                         "shadow_spheres.json none (control)", 1, EDGE_MARGIN);
    assert_true(none.considered == s.considered && none.agree_fraction < 0.99);
    unload(&l);
}

/* Soft shadows: the area light (radius 0.5) sampled 64 times and accumulated over shadow
 * volumes, against the reference's 256-sample fraction, penumbrae included. */
static void soft_matches_the_area_light(void** state)
{
    (void)state;
    loaded l = { 0 };
    load(&l, "shadow_soft.json");
    double mean[2];
    const int samples[2] = { 16, 64 };
    for (int i = 0; i < 2; i++) {
        char label[64];
        snprintf(label, sizeof label, "shadow_soft.json soft %d", samples[i]);
        shadow_raycast_score s = score(
            &l, 0, &(adv_shadows_desc){ .method = ADV_SHADOWS_SOFT, .light_samples = samples[i] },
            label);
        mean[i] = s.mean_abs_diff;
    }
    assert_true(mean[1] <= 0.03);
    assert_true(mean[1] < mean[0]); /* more samples, closer */
    /* the hard shadow of the light's centre is the negative control */
    shadow_raycast_score hard =
        score(&l, 0, &(adv_shadows_desc){ .method = ADV_SHADOWS_VOLUME }, "shadow_soft.json hard");
    assert_true(hard.mean_abs_diff > 2 * mean[1]);
    unload(&l);
}

static void unshadowed_disagrees(void** state)
{
    (void)state;
    loaded l = { 0 };
    load(&l, "shadow_spheres.json");
    shadow_raycast_score s =
        score(&l, 0, &(adv_shadows_desc){ .method = ADV_SHADOWS_NONE }, "negative control none");
    /* below the threshold the methods must reach, by a thousand pixels */
    assert_true(s.agree_fraction < 0.999 && s.considered - s.agree > 1000);
    unload(&l);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(volumes_agree),
        cmocka_unit_test(maps_agree),
        cmocka_unit_test(projection_on_the_receiver),
        cmocka_unit_test(soft_matches_the_area_light),
        cmocka_unit_test(unshadowed_disagrees),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
