/* Soft shadows (course 9.4.4, 9.4.5): advgl/soft_shadow_gl.h against the exact penumbra of a
 * straight edge (advgl/soft_shadow.h's formulas, which cpu.soft_shadow holds to a brute-force
 * count of the light's points).
 * Set-up: a flat occluder at height 1 over the floor, covering x < 0 with its straight edge
 * along z; an area light of radius 0.75 at height 3 above the edge, facing down. Seen from
 * below the occluder, every floor pixel's point (x, 0, z) with |z| < 0.8 has the exact
 * visible fraction of the light, across a penumbra 0.75 wide.
 * (1) Accumulated projection shadows, disc and square light: the visibility picture's profile
 *     is within 0.05 of the exact one with 64 samples, and the error falls from 16 to 64 to
 *     256 samples. The depth buffer holds the scene's depth afterwards; drawn into a panel
 *     (viewport and scissor inside a larger target) it is the same picture there and leaves
 *     the rest of the target alone.
 * (2) Heckbert-Herf: the texture's visibility has the same profile (within 0.05 at 64
 *     samples) and its radiance the light's diffuse term where nothing blocks; the receiver
 *     drawn from two eyes shows that profile in both, with the texture computed once and
 *     unchanged; moving the light computes it again.
 * (3) The lit pictures agree: accumulation, the texture's radiance, the texture's visibility
 *     times the floor's direct light (the destination alpha given back). */
#include "advgl_test.h"
#include "test_canvas.h"
#include "shadow_analytic.h"

#include <advgl/soft_shadow_gl.h>

#include <cglm/cglm.h>
#include <math.h>
#include <string.h>

enum { W = 160, H = 120 };

#define LIGHT_H 3.0
#define EDGE_H  1.0
#define RADIUS  0.75
#define STRIP_Z 0.8 /* |z| below this: away from the occluder's other edges */
#define STRIP_X 1.0

static struct fixture {
    adv_classic classic;
    adv_target target;
    adv_mesh floor, occluder;
    adv_scene_gl scene;
    adv_scene_view view, view_b;
} f;

static const double floor_plane[4] = { 0, 1, 0, 0 };

static double exact(double x, adv_area_light_shape shape)
{
    double t = adv_penumbra_offset(x, LIGHT_H, EDGE_H, RADIUS);
    return shape == ADV_AREA_LIGHT_DISC ? adv_penumbra_disc(t) : adv_penumbra_square(t, 0.0);
}

static void look(adv_scene_view* v, const float eye[3])
{
    glm_lookat((float*)eye, (vec3){ 0, 0, 0 }, (vec3){ 0, 1, 0 }, v->view);
    glm_perspective(glm_rad(40.0f), (float)W / H, 0.3f, 20.0f, v->proj);
}

static int setup(void** state)
{
    if (adv_test_canvas_setup(state, &f.classic, &f.target, W, H) != 0)
        return -1;
    adv_shadow_quad floor = { .origin = { -3, 0, 3 }, .u = { 6, 0, 0 }, .v = { 0, 0, -6 } };
    adv_shadow_quad occ = { .origin = { -3, (float)EDGE_H, 1.5f },
                            .u = { 3, 0, 0 },
                            .v = { 0, 0, -3 } };
    assert_int_equal(adv_shadow_quad_mesh(&f.floor, &floor, NULL), ADV_OK);
    assert_int_equal(adv_shadow_quad_mesh(&f.occluder, &occ, NULL), ADV_OK);
    adv_scene_object objects[] = {
        { .mesh = &f.floor, .color = { 0.8f, 0.8f, 0.8f, 1 } },
        { .mesh = &f.occluder, .color = { 0.3f, 0.4f, 0.8f, 1 } },
    };
    assert_int_equal(adv_scene_gl_init(&f.scene, objects, 2), ADV_OK);
    look(&f.view, (const float[3]){ 0.2f, 0.6f, 2.6f });
    look(&f.view_b, (const float[3]){ -0.4f, 0.75f, -2.4f });
    return 0;
}

static int teardown(void** state)
{
    adv_scene_gl_deinit(&f.scene);
    adv_mesh_deinit(&f.occluder);
    adv_mesh_deinit(&f.floor);
    return adv_test_canvas_teardown(state, &f.classic, &f.target);
}

static adv_scene_light area_light(void)
{
    adv_scene_light l;
    adv_scene_light_default(&l, (const float[4]){ 0, (float)LIGHT_H, 0, 1 });
    l.radius = (float)RADIUS;
    l.color[0] = l.color[1] = l.color[2] = 0.6f; /* ambient + direct < 1: nothing clamps */
    l.ambient[0] = l.ambient[1] = l.ambient[2] = 0.2f;
    return l;
}

static adv_soft_light_desc light_desc(int samples, adv_area_light_shape shape)
{
    return (adv_soft_light_desc){
        .samples = samples, .shape = shape, .normal = { 0, -1, 0 }, .tangent = { 1, 0, 0 }
    };
}

static void clear(const adv_target* t)
{
    adv_test_canvas_clear(t, (const float[4]){ 0.1f, 0.2f, 0.3f, 1 });
}

/* The worst error of the picture's visibility (red) against the exact profile, over the
 * floor pixels of the strip; *count of them. */
static double profile_error(const adv_image* img, const adv_scene_view* v,
                            adv_area_light_shape shape, int* count)
{
    double worst = 0.0;
    *count = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double p[3];
            if (!shadow_pixel_on_plane((const float*)v->view, (const float*)v->proj, W, H, x, y,
                                       floor_plane, p) ||
                fabs(p[2]) > STRIP_Z || fabs(p[0]) > STRIP_X)
                continue;
            const float* px = (const float*)img->pixels + ((size_t)y * W + x) * 4;
            worst = fmax(worst, fabs(px[0] - exact(p[0], shape)));
            ++*count;
        }
    return worst;
}

/* ---- (1) accumulation ----------------------------------------------------------------------- */

static double accumulated_error(int samples, adv_area_light_shape shape, adv_image* keep)
{
    adv_soft_shadow s;
    assert_int_equal(adv_soft_shadow_init(
                         &s, &(adv_soft_shadow_desc){ .light = light_desc(samples, shape),
                                                      .projection = { .plane = { 0, 1, 0, 0 } } }),
                     ADV_OK);
    adv_scene_light light = area_light();
    clear(&f.target);
    assert_int_equal(
        adv_soft_shadow_draw(&s, &f.classic, &f.scene, &f.view, &light, 1, ADV_SHADOW_VISIBILITY),
        ADV_OK);
    adv_image img = { 0 };
    assert_int_equal(adv_target_read(&f.target, &img, ADV_PIXEL_F32), ADV_OK);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "soft shadow");
    int count;
    double e = profile_error(&img, &f.view, shape, &count);
    print_message("%s light, %3d samples: worst %.4f over %d strip pixels\n",
                  shape == ADV_AREA_LIGHT_DISC ? "disc" : "square", samples, e, count);
    assert_true(count > 2000);
    if (keep)
        *keep = img;
    else
        adv_image_deinit(&img);
    adv_soft_shadow_deinit(&s);
    return e;
}

static void accumulated_profile(void** state)
{
    (void)state;
    const adv_area_light_shape shapes[2] = { ADV_AREA_LIGHT_DISC, ADV_AREA_LIGHT_SQUARE };
    for (int k = 0; k < 2; k++) {
        double e16 = accumulated_error(16, shapes[k], NULL);
        double e64 = accumulated_error(64, shapes[k], NULL);
        double e256 = accumulated_error(256, shapes[k], NULL);
        assert_true(e64 <= 0.05);
        assert_true(e16 > e64 && e64 > e256);
    }
    /* the hard shadow (one sample) is off by about half the light everywhere in the penumbra */
    assert_true(accumulated_error(1, ADV_AREA_LIGHT_DISC, NULL) > 0.45);
}

/* The depth left, and a panel: the same picture inside, nothing changed outside. */
static void depth_and_panel(void** state)
{
    (void)state;
    adv_soft_shadow s;
    assert_int_equal(adv_soft_shadow_init(
                         &s, &(adv_soft_shadow_desc){ .light = light_desc(16, ADV_AREA_LIGHT_DISC),
                                                      .projection = { .plane = { 0, 1, 0, 0 } } }),
                     ADV_OK);
    adv_scene_light light = area_light();
    /* the scene's depth, plainly */
    static float want[W * H], got[W * H];
    clear(&f.target);
    glEnable(GL_DEPTH_TEST);
    assert_int_equal(
        adv_scene_gl_draw(&f.scene, &f.classic,
                          &(adv_scene_pass){ .view = &f.view, .lighting = ADV_SCENE_UNLIT }),
        ADV_OK);
    glDisable(GL_DEPTH_TEST);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, want);
    clear(&f.target);
    assert_int_equal(
        adv_soft_shadow_draw(&s, &f.classic, &f.scene, &f.view, &light, 1, ADV_SHADOW_SHADED),
        ADV_OK);
    adv_image full = { 0 };
    assert_int_equal(adv_target_read(&f.target, &full, ADV_PIXEL_U8), ADV_OK);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, got);
    assert_memory_equal(want, got, sizeof want);

    /* a panel at (30, 20) of a larger target, scissored to it */
    enum { PW = W + 50, PH = H + 40 };
    adv_target big;
    assert_int_equal(adv_target_init(&big, &(adv_target_desc){ .width = PW, .height = PH }),
                     ADV_OK);
    clear(&big);
    glViewport(30, 20, W, H);
    glEnable(GL_SCISSOR_TEST);
    glScissor(30, 20, W, H);
    glClearColor(0.1f, 0.2f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    assert_int_equal(
        adv_soft_shadow_draw(&s, &f.classic, &f.scene, &f.view, &light, 1, ADV_SHADOW_SHADED),
        ADV_OK);
    glDisable(GL_SCISSOR_TEST);
    adv_image panel = { 0 };
    assert_int_equal(adv_target_read(&big, &panel, ADV_PIXEL_U8), ADV_OK);
    int inside_diff = 0, outside_diff = 0;
    const uint8_t background[4] = { 26, 51, 77, 255 }; /* 0.1, 0.2, 0.3 */
    for (int y = 0; y < PH; y++)
        for (int x = 0; x < PW; x++) {
            const uint8_t* p = (const uint8_t*)panel.pixels + ((size_t)y * PW + x) * 4;
            /* image rows top first: the panel's rows are PH - 20 - H .. PH - 20 - 1 */
            int py = y - (PH - 20 - H), pxl = x - 30;
            if (pxl >= 0 && pxl < W && py >= 0 && py < H) {
                const uint8_t* q = (const uint8_t*)full.pixels + ((size_t)py * W + pxl) * 4;
                inside_diff += memcmp(p, q, 4) != 0;
            } else {
                outside_diff += abs(p[0] - background[0]) > 1 || abs(p[1] - background[1]) > 1 ||
                                abs(p[2] - background[2]) > 1;
            }
        }
    print_message("panel: %d pixels differ inside, %d changed outside\n", inside_diff,
                  outside_diff);
    assert_int_equal(inside_diff, 0);
    assert_int_equal(outside_diff, 0);
    adv_image_deinit(&panel);
    adv_image_deinit(&full);
    adv_target_deinit(&big);
    adv_soft_shadow_deinit(&s);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "panel");
}

/* ---- (2) Heckbert-Herf ---------------------------------------------------------------------- */

/* The texture's visibility against the exact profile over the strip's texels; and its
 * radiance against the diffuse term of the light's centre where the whole light is seen. */
static void texture_profile(const adv_shadow_texture* t, double* vis_err, double* rad_err)
{
    adv_image img = { 0 };
    assert_int_equal(adv_target_read(&t->texture, &img, ADV_PIXEL_F32), ADV_OK);
    int n = t->desc.size, count = 0;
    *vis_err = *rad_err = 0.0;
    const adv_shadow_quad* q = &t->quad;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            double s = (i + 0.5) / n, tt = (j + 0.5) / n, p[3];
            for (int k = 0; k < 3; k++)
                p[k] = q->origin[k] + s * q->u[k] + tt * q->v[k];
            if (fabs(p[2]) > STRIP_Z || fabs(p[0]) > STRIP_X)
                continue;
            const float* px = (const float*)img.pixels + ((size_t)(n - 1 - j) * n + i) * 4;
            *vis_err = fmax(*vis_err, fabs(px[3] - exact(p[0], ADV_AREA_LIGHT_DISC)));
            if (exact(p[0], ADV_AREA_LIGHT_DISC) == 1.0) { /* cos to the centre, distance 1 */
                double d[3] = { -p[0], LIGHT_H, -p[2] },
                       len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                *rad_err = fmax(*rad_err, fabs(px[0] - 0.8 * 0.6 * LIGHT_H / len));
            }
            count++;
        }
    assert_true(count > 1000);
    adv_image_deinit(&img);
}

static void heckbert_herf(void** state)
{
    (void)state;
    adv_shadow_texture t;
    assert_int_equal(
        adv_shadow_texture_init(
            &t, &(adv_shadow_texture_desc){ .receiver = 0,
                                            .size = 256,
                                            .light = light_desc(64, ADV_AREA_LIGHT_DISC) }),
        ADV_OK);
    adv_scene_light light = area_light();
    assert_int_equal(t.updates, 0);
    /* drawn from the first eye: computed once */
    clear(&f.target);
    assert_int_equal(adv_shadow_texture_draw(&t, &f.classic, &f.scene, &f.view, &light, 1,
                                             ADV_SHADOW_VISIBILITY),
                     ADV_OK);
    assert_int_equal(t.updates, 1);
    /* the fitted quad is the floor */
    assert_true(t.quad.origin[0] == -3 && t.quad.origin[2] == -3);
    double vis_err, rad_err;
    texture_profile(&t, &vis_err, &rad_err);
    print_message("texture: visibility within %.4f of the exact profile, radiance within "
                  "%.4f of the centre's diffuse term\n",
                  vis_err, rad_err);
    assert_true(vis_err <= 0.05);
    assert_true(rad_err <= 0.02);
    adv_image tex_before = { 0 }, tex_after = { 0 }, a = { 0 }, b = { 0 };
    assert_int_equal(adv_target_read(&t.texture, &tex_before, ADV_PIXEL_F32), ADV_OK);
    assert_int_equal(adv_target_read(&f.target, &a, ADV_PIXEL_F32), ADV_OK);
    /* the second eye: no computation, the same texture, the same profile on the floor */
    clear(&f.target);
    assert_int_equal(adv_shadow_texture_draw(&t, &f.classic, &f.scene, &f.view_b, &light, 1,
                                             ADV_SHADOW_VISIBILITY),
                     ADV_OK);
    assert_int_equal(t.updates, 1);
    assert_int_equal(adv_target_read(&f.target, &b, ADV_PIXEL_F32), ADV_OK);
    assert_int_equal(adv_target_read(&t.texture, &tex_after, ADV_PIXEL_F32), ADV_OK);
    assert_memory_equal(tex_before.pixels, tex_after.pixels,
                        (size_t)t.desc.size * t.desc.size * 4 * sizeof(float));
    int ca, cb;
    double ea = profile_error(&a, &f.view, ADV_AREA_LIGHT_DISC, &ca);
    double eb = profile_error(&b, &f.view_b, ADV_AREA_LIGHT_DISC, &cb);
    print_message("receiver drawn from two eyes: within %.4f (%d pixels) and %.4f (%d pixels)\n",
                  ea, ca, eb, cb);
    assert_true(ca > 2000 && cb > 2000);
    assert_true(ea <= 0.06 && eb <= 0.06);
    /* moving the light computes it again, and the shadow moves */
    light.position[0] = 0.5f;
    clear(&f.target);
    assert_int_equal(
        adv_shadow_texture_draw(&t, &f.classic, &f.scene, &f.view, &light, 1, ADV_SHADOW_SHADED),
        ADV_OK);
    assert_int_equal(t.updates, 2);
    adv_image moved = { 0 };
    assert_int_equal(adv_target_read(&t.texture, &moved, ADV_PIXEL_F32), ADV_OK);
    assert_memory_not_equal(tex_before.pixels, moved.pixels,
                            (size_t)t.desc.size * t.desc.size * 4 * sizeof(float));
    adv_image_deinit(&moved);
    adv_image_deinit(&tex_before), adv_image_deinit(&tex_after);
    adv_image_deinit(&a), adv_image_deinit(&b);
    adv_shadow_texture_deinit(&t);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "heckbert-herf");
}

/* The three soft pictures agree on the floor: accumulated projection shadows, the texture
 * as radiance and the texture as visibility x the floor's own direct light (through the
 * destination alpha, which is given back: 1 on the floor afterwards). */
static void pictures_agree(void** state)
{
    (void)state;
    adv_scene_light light = area_light();
    adv_soft_light_desc ld = light_desc(64, ADV_AREA_LIGHT_DISC);
    adv_soft_shadow soft;
    adv_shadow_texture tex;
    assert_int_equal(
        adv_soft_shadow_init(
            &soft,
            &(adv_soft_shadow_desc){ .light = ld, .projection = { .plane = { 0, 1, 0, 0 } } }),
        ADV_OK);
    assert_int_equal(
        adv_shadow_texture_init(
            &tex, &(adv_shadow_texture_desc){ .receiver = 0, .size = 256, .light = ld }),
        ADV_OK);
    adv_image img[3] = { { 0 } };
    for (int k = 0; k < 3; k++) {
        clear(&f.target);
        tex.desc.mode = k == 2 ? ADV_SHADOW_TEXTURE_OCCLUSION : ADV_SHADOW_TEXTURE_RADIANCE;
        adv_result r = k == 0 ? adv_soft_shadow_draw(&soft, &f.classic, &f.scene, &f.view, &light,
                                                     1, ADV_SHADOW_SHADED)
                              : adv_shadow_texture_draw(&tex, &f.classic, &f.scene, &f.view, &light,
                                                        1, ADV_SHADOW_SHADED);
        assert_int_equal(r, ADV_OK);
        assert_int_equal(adv_target_read(&f.target, &img[k], ADV_PIXEL_F32), ADV_OK);
    }
    assert_int_equal(tex.updates, 1);
    double d_rad = 0, d_occ = 0, worst_alpha = 0;
    int count = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double p[3];
            if (!shadow_pixel_on_plane((const float*)f.view.view, (const float*)f.view.proj, W, H,
                                       x, y, floor_plane, p) ||
                fabs(p[2]) > STRIP_Z || fabs(p[0]) > STRIP_X)
                continue;
            size_t i = ((size_t)y * W + x) * 4;
            const float *a = (const float*)img[0].pixels + i, *b = (const float*)img[1].pixels + i,
                        *c = (const float*)img[2].pixels + i;
            for (int ch = 0; ch < 3; ch++) {
                d_rad = fmax(d_rad, fabs(a[ch] - b[ch]));
                d_occ = fmax(d_occ, fabs(a[ch] - c[ch]));
            }
            worst_alpha = fmax(worst_alpha, fabs(c[3] - 1.0));
            count++;
        }
    print_message("floor, %d pixels: radiance texture within %.4f of the accumulation, "
                  "visibility x light within %.4f; alpha off 1 by %.4f\n",
                  count, d_rad, d_occ, worst_alpha);
    assert_true(count > 2000);
    assert_true(d_rad < 0.03 && d_occ < 0.03);
    assert_true(worst_alpha == 0.0);
    for (int k = 0; k < 3; k++)
        adv_image_deinit(&img[k]);
    adv_shadow_texture_deinit(&tex);
    adv_soft_shadow_deinit(&soft);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "pictures agree");
}

static void refusals(void** state)
{
    (void)state;
    adv_soft_shadow s;
    adv_test_log_clear();
    assert_int_equal(adv_soft_shadow_init(&s, &(adv_soft_shadow_desc){ .light.samples = 5000 }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("desc.light.samples 5000"));
    /* the default hard technique needs its plane */
    assert_int_equal(adv_soft_shadow_init(&s, &(adv_soft_shadow_desc){ 0 }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("desc.plane has a zero normal"));
    adv_soft_shadow_deinit(&s);
    adv_shadow_texture t;
    assert_int_equal(adv_shadow_texture_init(&t, &(adv_shadow_texture_desc){ .size = -1 }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("desc.size -1"));
    adv_shadow_texture_deinit(&t);
    /* a receiver that is not flat cannot be fitted */
    assert_int_equal(adv_shadow_texture_init(&t, &(adv_shadow_texture_desc){ .receiver = 5 }),
                     ADV_OK);
    adv_scene_light light = area_light();
    assert_int_equal(adv_shadow_texture_update(&t, &f.classic, &f.scene, &light),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("desc.receiver 5"));
    adv_shadow_texture_deinit(&t);
    adv_test_log_clear();
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(accumulated_profile),
        cmocka_unit_test(depth_and_panel),
        cmocka_unit_test(heckbert_herf),
        cmocka_unit_test(pictures_agree),
        cmocka_unit_test(refusals),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
