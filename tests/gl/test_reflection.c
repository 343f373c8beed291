/* Planar reflections with the stencil buffer (course 9.3.1, advgl/reflection_gl.h). Proofs,
 * against renders made here without the module (its matrices computed in double here):
 * (1) one mirror: inside the mirror's visible outline the picture is the scene rendered
 *     directly from the mirrored camera (view * R, glFrontFace flipped, clipped at the
 *     mirror's plane), outside it the scene rendered with no mirror, within 1/255 at every
 *     pixel; an object behind the mirror does not show in it, and does (many pixels, in its
 *     colour) when the clip plane is left out -- the negative control;
 * (2) two facing mirrors: the picture at depth k is, pixel by pixel, the direct render of the
 *     j-times mirrored scene (each mesh transformed by R_a R_b R_a ... on the CPU, faces
 *     rewound, lights moved, clipped at the j-th mirror) wherever the line of sight bounces
 *     j times, for every k from 1 to 5; depth k and k - 1 differ (the level is really there),
 *     and the module visits the one path a, a b, a b a, ... the eye can see;
 * (3) dimming: with reflectance r and tint t each level is r * deeper + (1 - r) * t;
 * (4) errors: too deep for the stencil bits, no stencil buffer, bad mirrors. The caller's
 *     back-face culling is on throughout, so a reflection that did not flip the front face
 *     would show the spheres' insides. Failing cases write their images to test-output. */
#include "classic_test.h"

#include <advgl/reflection_gl.h>
#include <advgl/shapes_gl.h>
#include <advgl/solids.h>

#include <cglm/cglm.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 128, H = 96, MAX_K = 5 };

static const float BG[4] = { 0.1f, 0.12f, 0.2f, 1.0f };

static struct fixture { /* with classic_test.h's `classic` */
    adv_target target;
    adv_mesh box, sphere, quad;
    adv_gl_mesh glass; /* the quad uploaded, for the test's own masks */
} f;

/* The unit quad -1..1 in z = 0, counter-clockwise seen from +z: every mirror's glass. */
static void make_quad(adv_mesh* m)
{
    static const float p[] = { -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0 };
    static const uint32_t idx[] = { 0, 1, 2, 3 };
    assert_int_equal(adv_mesh_init(m, 4, ADV_MESH_NORMALS, 1, 4, NULL), ADV_OK);
    memcpy(m->positions, p, sizeof p);
    for (int v = 0; v < 4; v++)
        m->normals[3 * v + 2] = 1.0f;
    memcpy(m->indices, idx, sizeof idx);
    adv_mesh_set_uniform_faces(m, 4);
}

static int setup(void** state)
{
    if (classic_setup(state) != 0)
        return -1;
    assert_int_equal(
        adv_target_init(&f.target,
                        &(adv_target_desc){ .width = W, .height = H, .color = ADV_COLOR_RGBA32F }),
        ADV_OK);
    assert_int_equal(adv_solid_box(&f.box, NULL), ADV_OK);
    assert_int_equal(adv_solid_sphere(&f.sphere, 24, 12, NULL), ADV_OK);
    make_quad(&f.quad);
    assert_int_equal(adv_gl_mesh_init_from_mesh(&f.glass, &f.quad, NULL), ADV_OK);
    return 0;
}

static int teardown(void** state)
{
    adv_gl_mesh_deinit(&f.glass);
    adv_mesh_deinit(&f.quad);
    adv_mesh_deinit(&f.sphere);
    adv_mesh_deinit(&f.box);
    adv_target_deinit(&f.target);
    return classic_teardown(state);
}

/* ---- double matrices (classic_test.h's, and these) -------------------------------------- */

static dmat4 dm_from(const float* m)
{
    dmat4 a;
    for (int i = 0; i < 16; i++)
        a.m[i] = m[i];
    return a;
}

/* The reflection in the plane n . x + d = 0 (n unit), written out: x - 2 (n . x + d) n. */
static dmat4 dm_reflect(const double p[4])
{
    dmat4 a = dm_identity();
    for (int c = 0; c < 3; c++)
        for (int r = 0; r < 3; r++)
            a.m[c * 4 + r] -= 2.0 * p[r] * p[c];
    for (int r = 0; r < 3; r++)
        a.m[12 + r] = -2.0 * p[3] * p[r];
    return a;
}

/* plane * inv (the plane in the coordinates of m, given inv = m^-1). */
static void dm_plane(const double plane[4], const dmat4* inv, float out[4])
{
    for (int c = 0; c < 4; c++) {
        double s = 0.0;
        for (int r = 0; r < 4; r++)
            s += plane[r] * inv->m[c * 4 + r];
        out[c] = (float)s;
    }
}

/* ---- rendering ---------------------------------------------------------------------------- */

typedef struct world {
    adv_scene_object objects[9];
    mat4 models[9];
    size_t count;
    adv_scene_light light;
    adv_scene_view view;
} world;

/* The caller's state for every render: back faces culled, counter-clockwise fronts. */
static void begin(void)
{
    adv_target_bind(&f.target);
    glClearColor(BG[0], BG[1], BG[2], BG[3]);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
}

static void end(adv_image* out)
{
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    glFrontFace(GL_CCW);
    adv_image_deinit(out);
    assert_int_equal(adv_target_read(&f.target, out, ADV_PIXEL_F32), ADV_OK);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "reflection render");
}

static adv_scene_pass lit_pass(const adv_scene_view* view, const adv_scene_light* light,
                               const adv_classic_state* base)
{
    return (adv_scene_pass){
        .view = view, .lights = light, .light_count = 1, .lighting = ADV_SCENE_LIT, .base = base
    };
}

/* The classic state of a pass with up to two clip planes (NULL: none) given in the
 * coordinates view maps to the eye (set through view). */
static void clipped_base(adv_classic_state* base, const adv_scene_view* view, const float* clip,
                         const float* cut)
{
    adv_classic_state_default(base);
    base->eval = ADV_LIGHTING_PER_FRAGMENT;
    mat4 v;
    memcpy(v, view->view, sizeof v);
    if (clip)
        adv_classic_set_clip_plane(base, 0, clip, v);
    if (cut)
        adv_classic_set_clip_plane(base, 1, cut, v);
}

/* A scene pass drawn directly: view, light, clip planes as clipped_base, front face. */
static void draw_direct(const adv_scene_gl* s, const adv_scene_view* view,
                        const adv_scene_light* light, const float* clip, const float* cut,
                        GLenum front)
{
    adv_classic_state base;
    clipped_base(&base, view, clip, cut);
    glFrontFace(front);
    adv_scene_pass p = lit_pass(view, light, &base);
    assert_int_equal(adv_scene_gl_draw(s, &classic, &p), ADV_OK);
}

/* The visible part of a glass: the scene in black (depth), then the glass placed by
 * `model` (world) in white where it is nearer, back faces culled. Clip as draw_direct. */
static void draw_mask(const adv_scene_gl* s, const adv_scene_view* view, const float* clip,
                      const float* cut, mat4 glass_model)
{
    adv_classic_state base;
    clipped_base(&base, view, clip, cut);
    mat4 v;
    memcpy(v, view->view, sizeof v);
    glFrontFace(GL_CCW);
    adv_scene_pass p = { .view = view,
                         .lighting = ADV_SCENE_UNLIT,
                         .color = (const float[4]){ 0, 0, 0, 1 },
                         .base = &base };
    assert_int_equal(adv_scene_gl_draw(s, &classic, &p), ADV_OK);
    adv_classic_state st = base;
    glm_mat4_mul(v, glass_model, st.modelview);
    memcpy(st.projection, view->proj, sizeof st.projection);
    st.lighting = false;
    st.color[0] = st.color[1] = st.color[2] = st.color[3] = 1.0f;
    assert_int_equal(adv_classic_draw(&classic, &st, &f.glass), ADV_OK);
}

static float* pixel(const adv_image* img, int x, int y)
{
    return adv_image_row_f32(img, (uint32_t)y) + (size_t)x * 4;
}

static void copy_image(adv_image* dst, const adv_image* src)
{
    assert_int_equal(adv_image_init(dst, W, H, 4, ADV_PIXEL_F32, NULL), ADV_OK);
    for (int y = 0; y < H; y++)
        memcpy(pixel(dst, 0, y), pixel(src, 0, y), (size_t)W * 4 * sizeof(float));
}

static bool white(const adv_image* mask, int x, int y) { return pixel(mask, x, y)[0] > 0.5f; }

static double pixel_diff(const float* a, const float* b)
{
    double m = 0;
    for (int c = 0; c < 3; c++)
        m = fmax(m, fabs((double)a[c] - b[c]));
    return m;
}

/* The largest difference and the number of pixels over 1/255; on failure the images. */
static void expect_equal(const char* name, const adv_image* got, const adv_image* want)
{
    adv_image_comparison c;
    assert_int_equal(adv_image_compare(&c, got, want, 1.0 / 255.0), ADV_OK);
    print_message("%s: max difference %.5f, %zu pixels over 1/255\n", name, c.max_abs_diff,
                  c.over_tolerance);
    if (c.over_tolerance > 0) {
        adv_test_save_failure(name, got, want, 1.0 / 255.0);
        fail_msg("%s: %zu pixels differ by more than 1/255 (max %g at %u,%u)", name,
                 c.over_tolerance, c.max_abs_diff, c.max_x, c.max_y);
    }
}

static void add_object(world* w, const adv_mesh* mesh, mat4 model, const float color[4],
                       float shininess)
{
    size_t i = w->count++;
    glm_mat4_copy(model, w->models[i]);
    w->objects[i] = (adv_scene_object){ .mesh = mesh,
                                        .model = &w->models[i][0][0],
                                        .color = { color[0], color[1], color[2], color[3] },
                                        .specular = { 0.3f, 0.3f, 0.3f },
                                        .shininess = shininess };
}

/* ---- (1) one mirror ------------------------------------------------------------------------ */

static const float GREEN[4] = { 0.1f, 0.9f, 0.1f, 1 };

/* A floor that runs under the mirror and on behind it, a box and a sphere in front, a green
 * sphere hidden behind the mirror; the mirror at z = -2 facing +z. */
static void one_mirror_world(world* w, mat4 mirror_model)
{
    *w = (world){ 0 };
    mat4 m;
    glm_translate_make(m, (vec3){ 0, -0.65f, -1 });
    glm_scale(m, (vec3){ 3, 0.05f, 3 });
    add_object(w, &f.box, m, (const float[4]){ 0.6f, 0.6f, 0.55f, 1 }, 0);
    glm_translate_make(m, (vec3){ -0.9f, 0.35f, -0.6f });
    glm_rotate_y(m, glm_rad(25.0f), m);
    glm_scale_uni(m, 0.35f);
    add_object(w, &f.box, m, (const float[4]){ 0.9f, 0.5f, 0.15f, 1 }, 0);
    glm_translate_make(m, (vec3){ 0.9f, 0.5f, 0.2f });
    glm_scale_uni(m, 0.45f);
    add_object(w, &f.sphere, m, (const float[4]){ 0.2f, 0.4f, 0.9f, 1 }, 30);
    glm_translate_make(m, (vec3){ 0.2f, 0.6f, -3.3f });
    glm_scale_uni(m, 0.5f);
    add_object(w, &f.sphere, m, GREEN, 0);
    adv_scene_light_default(&w->light, (const float[4]){ 2, 3, 3, 1 });
    w->light.ambient[0] = w->light.ambient[1] = w->light.ambient[2] = 0.1f;
    glm_lookat((vec3){ 0.6f, 0.9f, 2.2f }, (vec3){ 0, 0.5f, -2 }, (vec3){ 0, 1, 0 }, w->view.view);
    glm_perspective(glm_rad(50.0f), (float)W / H, 0.5f, 30.0f, w->view.proj);
    glm_translate_make(mirror_model, (vec3){ 0, 0.65f, -2 });
    glm_scale(mirror_model, (vec3){ 1.8f, 1.2f, 1 });
}

static void render_mirrors(adv_image* out, const adv_reflection_gl* r, const adv_scene_gl* s,
                           const world* w, int depth, bool no_clip, const float* cut,
                           adv_reflection_stats* st)
{
    adv_classic_state base;
    clipped_base(&base, &w->view, NULL, cut);
    begin();
    adv_reflection_desc d = { .pass = lit_pass(&w->view, &w->light, cut ? &base : NULL),
                              .depth = depth,
                              .no_clip_plane = no_clip };
    assert_int_equal(adv_reflection_gl_draw(r, &classic, s, &d, st), ADV_OK);
    end(out);
}

static bool green(const float* p) { return p[1] > 0.1f && p[1] > 2 * p[0] && p[1] > 2 * p[2]; }

/* One mirror, the scene optionally cut by a world plane of the caller's (pass.base), which
 * must cut the reflection as it cuts the scene. */
static void one_mirror(const float* cut)
{
    world w;
    mat4 mirror_model;
    one_mirror_world(&w, mirror_model);
    adv_scene_gl scene;
    assert_int_equal(adv_scene_gl_init(&scene, w.objects, w.count), ADV_OK);
    adv_reflection_gl r;
    adv_mirror mirror = { .mesh = &f.quad, .model = &mirror_model[0][0] };
    assert_int_equal(adv_reflection_gl_init(&r, &mirror, 1), ADV_OK);

    /* the references: no mirror; the mirrored camera; the mirror's visible outline */
    const double plane[4] = { 0, 0, 1, 2 }; /* z = -2, keeping z > -2 */
    dmat4 vr = dm_mul(dm_from(&w.view.view[0][0]), dm_reflect(plane));
    adv_scene_view mirrored = w.view;
    dm_to_mat4(&vr, mirrored.view);
    const float clip[4] = { 0, 0, 1, 2 };
    adv_image plain = { 0 }, reflected = { 0 }, mask = { 0 }, got = { 0 }, leak = { 0 };
    begin();
    draw_direct(&scene, &w.view, &w.light, NULL, cut, GL_CCW);
    end(&plain);
    begin();
    draw_direct(&scene, &mirrored, &w.light, clip, cut, GL_CW);
    end(&reflected);
    begin();
    draw_mask(&scene, &w.view, NULL, cut, mirror_model);
    end(&mask);

    adv_reflection_stats st;
    render_mirrors(&got, &r, &scene, &w, 1, false, cut, &st);
    assert_int_equal(st.images, 1);
    assert_int_equal(st.deepest, 1);

    /* expected: the mirrored camera inside the outline, the plain scene outside */
    adv_image want = { 0 };
    copy_image(&want, &plain);
    size_t inside = 0, reflected_objects = 0, outside = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            if (!white(&mask, x, y)) {
                outside++;
                continue;
            }
            inside++;
            memcpy(pixel(&want, x, y), pixel(&reflected, x, y), 4 * sizeof(float));
            reflected_objects += pixel_diff(pixel(&reflected, x, y), BG) > 0.02;
        }
    print_message("inside the mirror %zu pixels (%zu show reflected objects), outside %zu\n",
                  inside, reflected_objects, outside);
    assert_true(inside > 1000 && outside > 2000 && reflected_objects > 500);
    expect_equal(cut ? "reflection-one-mirror-cut" : "reflection-one-mirror", &got, &want);

    /* the green sphere behind the mirror: absent from it, and present without the clip */
    size_t greens = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            greens += white(&mask, x, y) && green(pixel(&got, x, y));
    assert_int_equal(greens, 0);
    if (!cut) {
        render_mirrors(&leak, &r, &scene, &w, 1, true, NULL, NULL);
        size_t leaked = 0, leaked_green = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                const float* p = pixel(&leak, x, y);
                if (pixel_diff(p, pixel(&want, x, y)) <= 1.0 / 255)
                    continue;
                leaked++;
                leaked_green += green(p);
                assert_true(white(&mask, x, y)); /* only ever inside the mirror */
            }
        print_message("without the clip plane: %zu pixels differ, %zu of them green\n", leaked,
                      leaked_green);
        assert_true(leaked_green > 200);
    }
    adv_image_deinit(&want), adv_image_deinit(&leak), adv_image_deinit(&got);
    adv_image_deinit(&mask), adv_image_deinit(&reflected), adv_image_deinit(&plain);
    adv_reflection_gl_deinit(&r);
    adv_scene_gl_deinit(&scene);
}

static void test_one_mirror(void** state)
{
    (void)state;
    one_mirror(NULL);
}

/* The caller's clip plane x + z / 2 <= 0.9 cuts the sphere and the floor (and not in the
 * same way as its mirror image: a plane the reflection maps to itself would not tell). */
static void test_one_mirror_cut(void** state)
{
    (void)state;
    one_mirror((const float[4]){ -1, 0, -0.5f, 0.9f });
}

/* ---- (2) two facing mirrors ---------------------------------------------------------------- */

/* Mirror a at z = -2 facing +z, b at z = +2 facing -z, both x -0.8 .. 0.8, y 0.3 .. 1.7,
 * on the end walls of a corridor (floor, ceiling, side walls) that runs out behind both (what the clip plane of every
 * level must cut); a red sphere behind the eye, a yellow box in front of it, the eye looking
 * at a. */
static void facing_world(world* w, mat4 models[2], double planes[2][4])
{
    *w = (world){ 0 };
    mat4 m;
    glm_translate_make(m, (vec3){ 0, -0.05f, 0 });
    glm_scale(m, (vec3){ 1.6f, 0.05f, 2.6f });
    add_object(w, &f.box, m, (const float[4]){ 0.55f, 0.55f, 0.5f, 1 }, 0);
    glm_translate_make(m, (vec3){ 0.5f, 0.6f, 1.6f });
    glm_scale_uni(m, 0.3f);
    add_object(w, &f.sphere, m, (const float[4]){ 0.9f, 0.2f, 0.15f, 1 }, 30);
    glm_translate_make(m, (vec3){ -0.7f, 0.3f, -0.8f });
    glm_rotate_y(m, glm_rad(30.0f), m);
    glm_scale_uni(m, 0.3f);
    add_object(w, &f.box, m, (const float[4]){ 0.9f, 0.8f, 0.2f, 1 }, 0);
    glm_translate_make(m, (vec3){ 0, 2.05f, 0 }); /* a ceiling: the corridor is a tube */
    glm_scale(m, (vec3){ 1.25f, 0.05f, 2.3f });
    add_object(w, &f.box, m, (const float[4]){ 0.75f, 0.75f, 0.8f, 1 }, 0);
    for (int end = -1; end <= 1; end += 2) { /* the end walls the mirrors hang on */
        glm_translate_make(m, (vec3){ 0, 1, 2.25f * (float)end });
        glm_scale(m, (vec3){ 1.2f, 1.0f, 0.05f });
        add_object(w, &f.box, m, (const float[4]){ 0.45f, 0.45f, 0.6f, 1 }, 0);
    }
    for (int side = -1; side <= 1; side += 2) { /* the corridor's walls, out past the mirrors */
        glm_translate_make(m, (vec3){ 1.2f * (float)side, 1, 0 });
        glm_scale(m, (vec3){ 0.05f, 1, 2.3f });
        add_object(w, &f.box, m,
                   side < 0 ? (const float[4]){ 0.3f, 0.6f, 0.6f, 1 }
                            : (const float[4]){ 0.7f, 0.4f, 0.5f, 1 },
                   0);
    }
    adv_scene_light_default(&w->light, (const float[4]){ 0.5f, 1.8f, 0.2f, 1 });
    w->light.ambient[0] = w->light.ambient[1] = w->light.ambient[2] = 0.15f;
    glm_lookat((vec3){ 0.25f, 1.1f, 1.2f }, (vec3){ -0.1f, 0.95f, -2 }, (vec3){ 0, 1, 0 },
               w->view.view);
    glm_perspective(glm_rad(45.0f), (float)W / H, 0.1f, 80.0f, w->view.proj);
    glm_translate_make(models[0], (vec3){ 0, 1, -2 });
    glm_scale(models[0], (vec3){ 0.8f, 0.7f, 1 });
    glm_translate_make(models[1], (vec3){ 0, 1, 2 });
    glm_rotate_y(models[1], glm_rad(180.0f), models[1]);
    glm_scale(models[1], (vec3){ 0.8f, 0.7f, 1 });
    const double a[4] = { 0, 0, 1, 2 }, b[4] = { 0, 0, -1, 2 };
    memcpy(planes[0], a, sizeof a);
    memcpy(planes[1], b, sizeof b);
}

/* The scene with every mesh moved by chain (double) on the CPU: a mirrored world drawn as an
 * ordinary one. The meshes are kept in meshes[]. */
static void mirrored_scene(adv_scene_gl* out, adv_mesh* meshes, const world* w, dmat4 chain)
{
    adv_scene_object objects[9];
    for (size_t i = 0; i < w->count; i++) {
        dmat4 m = dm_mul(chain, dm_from(w->objects[i].model));
        mat4 mf;
        dm_to_mat4(&m, mf);
        assert_int_equal(adv_mesh_copy(&meshes[i], w->objects[i].mesh, NULL), ADV_OK);
        assert_int_equal(adv_mesh_transform(&meshes[i], (const float*)mf), ADV_OK);
        objects[i] = w->objects[i];
        objects[i].mesh = &meshes[i];
        objects[i].model = NULL;
    }
    assert_int_equal(adv_scene_gl_init(out, objects, w->count), ADV_OK);
}

typedef struct levels {
    adv_image scene[MAX_K + 1]; /* level j: the j-times mirrored scene, clipped */
    adv_image mask[MAX_K + 1];  /* level j: where the next mirror shows at level j */
} levels;

/* Level j's references: path a b a b ..., chain C_j = R_a R_b ... (j factors). */
static void make_levels(levels* lv, const world* w, mat4 models[2], double planes[2][4])
{
    dmat4 chain = dm_identity(), inverse = dm_identity(); /* C_j and C_j^-1 = R_pj .. R_p1 */
    for (int j = 0; j <= MAX_K; j++) {
        adv_mesh meshes[9] = { 0 };
        adv_scene_gl s;
        mirrored_scene(&s, meshes, w, chain);
        adv_scene_light light = w->light;
        double lp[4] = { light.position[0], light.position[1], light.position[2], 1 }, lq[4];
        dm_apply(&chain, lp, lq);
        for (int k = 0; k < 4; k++)
            light.position[k] = (float)lq[k];
        /* the clip plane of the level's last mirror, in the mirrored world: plane * C^-1 */
        float clip[4] = { 0, 0, 0, 0 };
        if (j > 0)
            dm_plane(planes[(j - 1) % 2], &inverse, clip);
        begin();
        draw_direct(&s, &w->view, &light, j > 0 ? clip : NULL, NULL, GL_CCW);
        end(&lv->scene[j]);
        /* the next mirror's glass moved by the chain: its image, facing the viewer */
        dmat4 gm = dm_mul(chain, dm_from(&models[j % 2][0][0]));
        adv_mesh glass;
        mat4 gf;
        dm_to_mat4(&gm, gf);
        assert_int_equal(adv_mesh_copy(&glass, &f.quad, NULL), ADV_OK);
        assert_int_equal(adv_mesh_transform(&glass, (const float*)gf), ADV_OK);
        adv_gl_mesh saved = f.glass;
        assert_int_equal(adv_gl_mesh_init_from_mesh(&f.glass, &glass, NULL), ADV_OK);
        mat4 identity = GLM_MAT4_IDENTITY_INIT;
        begin();
        draw_mask(&s, &w->view, j > 0 ? clip : NULL, NULL, identity);
        end(&lv->mask[j]);
        adv_gl_mesh_deinit(&f.glass);
        f.glass = saved;
        adv_mesh_deinit(&glass);
        adv_scene_gl_deinit(&s);
        for (size_t i = 0; i < w->count; i++)
            adv_mesh_deinit(&meshes[i]);
        chain = dm_mul(chain, dm_reflect(planes[j % 2]));
        inverse = dm_mul(dm_reflect(planes[j % 2]), inverse);
    }
}

/* The picture at depth k, composed pixel by pixel: follow the line of sight through the
 * levels while the next mirror shows, blending the glass (r, tint) on the way back. */
static void compose(adv_image* out, const levels* lv, int k, float r, const float tint[3])
{
    adv_image_deinit(out);
    copy_image(out, &lv->scene[0]);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int j = 0;
            while (j < k && white(&lv->mask[j], x, y))
                j++;
            double c[3];
            bool limit = j == k && white(&lv->mask[k], x, y);
            for (int i = 0; i < 3; i++) {
                c[i] = limit ? r * BG[i] + (1 - r) * tint[i] : pixel(&lv->scene[j], x, y)[i];
                for (int up = j - 1; up >= 0; up--)
                    c[i] = r * c[i] + (1 - r) * tint[i];
            }
            float* o = pixel(out, x, y);
            for (int i = 0; i < 3; i++)
                o[i] = (float)c[i];
        }
}

/* The facing mirrors' world, its scene and the two mirrors, ready to draw. */
typedef struct facing {
    world w;
    mat4 models[2];
    double planes[2][4];
    adv_mirror mirrors[2];
    adv_scene_gl scene;
    adv_reflection_gl r;
} facing;

static void facing_init(facing* fc)
{
    facing_world(&fc->w, fc->models, fc->planes);
    assert_int_equal(adv_scene_gl_init(&fc->scene, fc->w.objects, fc->w.count), ADV_OK);
    for (int i = 0; i < 2; i++)
        fc->mirrors[i] = (adv_mirror){ .mesh = &f.quad, .model = &fc->models[i][0][0] };
    assert_int_equal(adv_reflection_gl_init(&fc->r, fc->mirrors, 2), ADV_OK);
}

static void facing_deinit(facing* fc)
{
    adv_reflection_gl_deinit(&fc->r);
    adv_scene_gl_deinit(&fc->scene);
}

static void test_facing_mirrors(void** state)
{
    (void)state;
    facing* fc = calloc(1, sizeof *fc);
    levels* lv = calloc(1, sizeof *lv);
    assert_non_null(fc);
    assert_non_null(lv);
    facing_init(fc);
    const world* w = &fc->w;
    make_levels(lv, w, fc->models, fc->planes);
    adv_image got = { 0 }, want = { 0 }, shallower = { 0 };
    const float no_tint[3] = { 0, 0, 0 };
    for (int k = 1; k <= MAX_K; k++) {
        size_t at_level = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                int j = 0;
                while (j < k && white(&lv->mask[j], x, y))
                    j++;
                at_level += j == k;
            }
        adv_reflection_stats st;
        render_mirrors(&got, &fc->r, &fc->scene, w, k, false, NULL, &st);
        compose(&want, lv, k, 1.0f, no_tint);
        char name[64];
        snprintf(name, sizeof name, "reflection-facing-k%d", k);
        print_message("depth %d: %zu pixels %d reflections deep; ", k, at_level, k);
        expect_equal(name, &got, &want);
        assert_true(at_level > 40);             /* the level is on the screen */
        assert_int_equal(st.images, (size_t)k); /* a, a b, a b a, ...: one path per level */
        assert_int_equal(st.deepest, k);
        /* the negative control: one level fewer is a different picture */
        compose(&shallower, lv, k - 1, 1.0f, no_tint);
        adv_image_comparison c;
        assert_int_equal(adv_image_compare(&c, &got, &shallower, 1.0 / 255), ADV_OK);
        print_message("depth %d vs %d: %zu pixels differ\n", k, k - 1, c.over_tolerance);
        assert_true(c.over_tolerance >= at_level / 4 && c.over_tolerance >= 10);
    }

    /* dimming: every level once more through the glass, r * deeper + (1 - r) * tint */
    adv_reflection_gl dim;
    const float tint[3] = { 0.25f, 0.35f, 0.3f };
    for (int i = 0; i < 2; i++) {
        memcpy(fc->mirrors[i].tint, tint, sizeof tint);
        fc->mirrors[i].reflectance = 0.7f;
    }
    assert_int_equal(adv_reflection_gl_init(&dim, fc->mirrors, 2), ADV_OK);
    render_mirrors(&got, &dim, &fc->scene, w, MAX_K, false, NULL, NULL);
    compose(&want, lv, MAX_K, 0.7f, tint);
    expect_equal("reflection-facing-dimmed", &got, &want);
    adv_reflection_gl_deinit(&dim);

    /* the stencil is 0 again everywhere */
    render_mirrors(&got, &fc->r, &fc->scene, w, MAX_K, false, NULL, NULL);
    uint8_t* stencil = calloc((size_t)W * H, 1);
    assert_non_null(stencil);
    adv_target_bind(&f.target);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    size_t nonzero = 0;
    for (size_t i = 0; i < (size_t)W * H; i++)
        nonzero += stencil[i] != 0;
    assert_int_equal(nonzero, 0);
    free(stencil);

    adv_image_deinit(&shallower), adv_image_deinit(&want), adv_image_deinit(&got);
    for (int j = 0; j <= MAX_K; j++)
        adv_image_deinit(&lv->scene[j]), adv_image_deinit(&lv->mask[j]);
    free(lv);
    facing_deinit(fc);
    free(fc);
}

/* ---- (3) the scene passes through a callback ---------------------------------------------- */

typedef struct counting {
    int calls;
    int frontface_cw; /* passes drawn with glFrontFace(GL_CW): the odd levels */
} counting;

static adv_result counting_draw(void* user, const adv_scene_gl* scene, adv_classic* cl,
                                const adv_scene_pass* pass)
{
    counting* c = user;
    c->calls++;
    GLint face = 0;
    glGetIntegerv(GL_FRONT_FACE, &face);
    c->frontface_cw += face == GL_CW;
    return adv_scene_gl_draw(scene, cl, pass);
}

static void test_draw_callback(void** state)
{
    (void)state;
    facing fc;
    facing_init(&fc);
    adv_image plain = { 0 }, got = { 0 };
    render_mirrors(&plain, &fc.r, &fc.scene, &fc.w, 4, false, NULL, NULL);
    counting c = { 0 };
    adv_reflection_stats st;
    begin();
    adv_reflection_desc d = { .pass = lit_pass(&fc.w.view, &fc.w.light, NULL),
                              .depth = 4,
                              .draw = counting_draw,
                              .draw_user = &c };
    assert_int_equal(adv_reflection_gl_draw(&fc.r, &classic, &fc.scene, &d, &st), ADV_OK);
    end(&got);
    /* the scene once per level (0 .. 4), the odd ones with the front face flipped */
    assert_int_equal(c.calls, 5);
    assert_int_equal(c.frontface_cw, 2);
    assert_int_equal(st.images, 4);
    expect_equal("reflection-callback", &got, &plain);
    adv_image_deinit(&got), adv_image_deinit(&plain);
    facing_deinit(&fc);
}

/* ---- (4) errors ------------------------------------------------------------------------------ */

static void test_errors(void** state)
{
    (void)state;
    adv_test_log_clear();
    adv_reflection_gl r;
    adv_mirror m = { .mesh = &f.quad };
    /* bad mirrors */
    adv_test_expect_invalid(adv_reflection_gl_init(&r, &m, 0), "no mirrors");
    m.reflectance = 1.5f;
    adv_test_expect_invalid(adv_reflection_gl_init(&r, &m, 1), "mirrors[0].reflectance = 1.5");
    m.reflectance = 0, m.tint[2] = -0.5f;
    adv_test_expect_invalid(adv_reflection_gl_init(&r, &m, 1), "mirrors[0].tint[2]");
    m.tint[2] = 0;
    adv_mesh bent;
    assert_int_equal(adv_mesh_copy(&bent, &f.quad, NULL), ADV_OK);
    bent.positions[2] = 0.3f;
    adv_mirror two[2] = { { .mesh = &f.quad }, { .mesh = &bent } };
    adv_test_expect_invalid(adv_reflection_gl_init(&r, two, 2), "mirrors[1].mesh is not flat");
    assert_null(r.mirrors); /* zeroed */
    adv_mesh_deinit(&bent);

    /* bad draws: nothing drawn */
    world w;
    mat4 mirror_model;
    one_mirror_world(&w, mirror_model);
    adv_scene_gl scene;
    assert_int_equal(adv_scene_gl_init(&scene, w.objects, w.count), ADV_OK);
    m.model = &mirror_model[0][0];
    assert_int_equal(adv_reflection_gl_init(&r, &m, 1), ADV_OK);
    adv_reflection_desc d = { .pass = lit_pass(&w.view, &w.light, NULL), .depth = 256 };
    begin();
    adv_test_expect_invalid(adv_reflection_gl_draw(&r, &classic, &scene, &d, NULL),
                            "8 stencil bits allow depth 255 at most");
    d.depth = -1;
    adv_test_expect_invalid(adv_reflection_gl_draw(&r, &classic, &scene, &d, NULL), "depth -1");
    d.depth = 2;
    d.pass.light_count = 0;
    adv_test_expect_invalid(adv_reflection_gl_draw(&r, &classic, &scene, &d, NULL),
                            "light_count 0");
    d.pass.light_count = 1;
    adv_classic_state full;
    adv_classic_state_default(&full);
    for (int i = 0; i < ADV_CLASSIC_MAX_CLIP_PLANES; i++)
        full.clip_enabled[i] = true;
    d.pass.base = &full;
    adv_test_expect_invalid(adv_reflection_gl_draw(&r, &classic, &scene, &d, NULL),
                            "all 8 clip planes");
    d.pass.base = NULL;
    r.mirrors[0].reflectance = 0; /* changed after init: checked by the draw */
    adv_test_expect_invalid(adv_reflection_gl_draw(&r, &classic, &scene, &d, NULL),
                            "mirrors[0].reflectance = 0 is outside (0, 1]");
    r.mirrors[0].reflectance = 1;
    adv_image untouched = { 0 };
    end(&untouched);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            assert_true(pixel_diff(pixel(&untouched, x, y), BG) == 0);
    adv_image_deinit(&untouched);
    /* a framebuffer without depth and stencil */
    adv_target bare;
    assert_int_equal(
        adv_target_init(&bare,
                        &(adv_target_desc){ .width = 8, .height = 8, .depth = ADV_DEPTH_NONE }),
        ADV_OK);
    adv_target_bind(&bare);
    adv_test_expect_invalid(adv_reflection_gl_draw(&r, &classic, &scene, &d, NULL),
                            "no depth buffer");
    adv_target_deinit(&bare);
    /* moving a mirror: the new plane; a singular model refused, the old one kept */
    mat4 moved;
    glm_translate_make(moved, (vec3){ 0, 0, 1 });
    glm_rotate_y(moved, glm_rad(90.0f), moved);
    assert_int_equal(adv_reflection_gl_set_model(&r, 0, (const float*)moved), ADV_OK);
    assert_true(fabsf(r.planes[0][0] - 1) < 1e-6f && fabsf(r.planes[0][3]) < 1e-6f);
    mat4 flat = GLM_MAT4_IDENTITY_INIT;
    flat[0][0] = 0;
    adv_test_expect_invalid(adv_reflection_gl_set_model(&r, 0, (const float*)flat), "invertible");
    assert_true(fabsf(r.planes[0][0] - 1) < 1e-6f);
    adv_reflection_gl_deinit(&r);
    adv_reflection_gl_deinit(&r); /* twice: safe */
    adv_scene_gl_deinit(&scene);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "reflection errors");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_one_mirror),     cmocka_unit_test(test_one_mirror_cut),
        cmocka_unit_test(test_facing_mirrors), cmocka_unit_test(test_draw_callback),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
