/* advgl/shadow_volume_gl.h: stenciled shadow volumes over a scene of boxes and spheres above
 * a floor. Reference: each pixel's ray cast against the exact shapes (tests/common/
 * csg_raycast.h's pixel ray), its visible point's shadow by tests/common/shadow_analytic.h,
 * and on a caster the sign of its exact normal towards the light (self-shadowing: a
 * sphere's far side). Pixels within reach of an exact edge are left out: where the visible
 * shape changes within half a pixel, where growing or shrinking the occluders by 0.03 changes
 * the shadow, and on a caster where the light grazes it (|n . l| < 0.15, the facets'
 * terminator). Proofs:
 *   (1) the visibility picture agrees with the reference on >= 99.9% of the other pixels,
 *       on the floor and on the casters, for z-pass, z-fail and the automatic choice, with
 *       the infinite far plane and with depth clamping, from a point and a directional light;
 *   (2) the eye inside a volume: z-fail (and AUTO, which picks it for that object only)
 *       still agrees; z-pass does not (the negative control: most of the picture inverts);
 *       the stencil count painted afterwards is the number of volumes holding each pixel's
 *       point (z-fail), and z-pass's count is negative where the near plane is inside;
 *   (3) several casters and two lights (red and green): each channel is its light's
 *       shadow;
 *   (4) the depth left is what the caller's projection gives (bit for bit against a plain
 *       draw), not the infinite one's, and nothing beyond the caller's far plane shows (it
 *       does with a farther one); the volumes drawn translucent tint every shadowed
 *       floor pixel; caches rebuild only what moved; bad input draws nothing. */
#include "advgl_test.h"
#include "test_canvas.h"

#include <advgl/shadow_volume_gl.h>
#include <advgl/soft_shadow_gl.h>
#include <advgl/solids.h>

#include "csg_raycast.h"
#include "shadow_analytic.h"

#include <cglm/cglm.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { W = 160, H = 120, MAX_SHAPES = 4 };

/* ---- the reference ------------------------------------------------------------------------- */

typedef struct shape {
    bool sphere;
    shadow_box box;
    shadow_sphere ball;
} shape;

typedef struct ref_scene {
    shape casters[MAX_SHAPES];
    int count;
} ref_scene;

#define FLOOR_HALF 8.0

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* The first hit of o + t d, t in (0, 1], on shape s: t and the outward normal. */
static bool hit_shape(const shape* s, const double o[3], const double d[3], double* t, double n[3])
{
    if (s->sphere) {
        double oc[3] = { o[0] - s->ball.center[0], o[1] - s->ball.center[1],
                         o[2] - s->ball.center[2] };
        double a = dot3(d, d), b = dot3(oc, d), c = dot3(oc, oc) - s->ball.radius * s->ball.radius;
        double disc = b * b - a * c;
        if (disc <= 0)
            return false;
        double t0 = (-b - sqrt(disc)) / a;
        if (!(t0 > 0 && t0 <= 1))
            return false;
        *t = t0;
        for (int k = 0; k < 3; k++)
            n[k] = (o[k] + t0 * d[k] - s->ball.center[k]) / s->ball.radius;
        return true;
    }
    double lo = 0, hi = 1;
    int axis = -1;
    double sign = 0;
    for (int k = 0; k < 3; k++) {
        double a = (s->box.min[k] - o[k]) / d[k], b = (s->box.max[k] - o[k]) / d[k];
        double sg = -1;
        if (a > b) {
            double x = a;
            a = b, b = x, sg = 1;
        }
        if (a > lo)
            lo = a, axis = k, sign = sg;
        hi = fmin(hi, b);
    }
    if (!(lo < hi) || axis < 0)
        return false;
    *t = lo;
    n[0] = n[1] = n[2] = 0;
    n[axis] = sign;
    return true;
}

/* The visible surface of pixel (x, y) (fractional: x + 0.5 is the centre): -1 none, 0 the
 * floor, 1 + i caster i. */
static int visible(const ref_scene* rs, const adv_scene_view* v, double x, double y, double p[3],
                   double n[3])
{
    double o[3], d[3];
    csg_raycast_pixel_ray((const float*)v->view, (const float*)v->proj, W, H, x - 0.5, y - 0.5, o,
                          d);
    int id = -1;
    double best = 2;
    if (d[1] < 0) {
        double t = -o[1] / d[1];
        double hx = o[0] + t * d[0], hz = o[2] + t * d[2];
        if (t > 0 && t <= 1 && fabs(hx) <= FLOOR_HALF && fabs(hz) <= FLOOR_HALF) {
            best = t, id = 0;
            n[0] = 0, n[1] = 1, n[2] = 0;
        }
    }
    for (int i = 0; i < rs->count; i++) {
        double t, nn[3];
        if (hit_shape(&rs->casters[i], o, d, &t, nn) && t < best) {
            best = t, id = 1 + i;
            memcpy(n, nn, sizeof nn);
        }
    }
    if (id >= 0)
        for (int k = 0; k < 3; k++)
            p[k] = o[k] + best * d[k];
    return id;
}

static shape grown(const shape* s, double by)
{
    shape g = *s;
    if (s->sphere) {
        g.ball.radius += by;
    } else {
        for (int k = 0; k < 3; k++)
            g.box.min[k] -= by, g.box.max[k] += by;
    }
    return g;
}

static bool blocks(const shape* s, const double p[3], const double L[4])
{
    return s->sphere ? shadow_blocked_by_sphere(p, L, &s->ball, 1e-6)
                     : shadow_blocked_by_box(p, L, &s->box, 1e-6);
}

enum { UNSURE = -1 };

/* The number of volumes holding pixel (x, y)'s visible point from light L -- the casters
 * that block it, its own caster counted when the point faces away -- or UNSURE near an
 * edge; *id the visible surface. */
static int ref_count(const ref_scene* rs, const adv_scene_view* v, const float Lf[4], int x, int y,
                     int* id)
{
    double p[3], n[3], q[3], m[3];
    *id = visible(rs, v, x + 0.5, y + 0.5, p, n);
    if (*id < 0)
        return UNSURE;
    static const double off[4][2] = { { 0, 0.5 }, { 1, 0.5 }, { 0.5, 0 }, { 0.5, 1 } };
    for (int k = 0; k < 4; k++)
        if (visible(rs, v, x + off[k][0], y + off[k][1], q, m) != *id)
            return UNSURE;
    double L[4] = { Lf[0], Lf[1], Lf[2], Lf[3] }, l[3];
    double tmax;
    shadow_ray_to_light(p, L, l, &tmax);
    double ll = sqrt(dot3(l, l));
    int count = 0;
    if (*id > 0) {
        double c = dot3(n, l) / ll;
        if (fabs(c) < 0.15)
            return UNSURE;
        count += c < 0;
    }
    for (int i = 0; i < rs->count; i++) {
        if (i + 1 == *id)
            continue;
        shape a = grown(&rs->casters[i], 0.03), b = grown(&rs->casters[i], -0.03);
        bool hit = blocks(&rs->casters[i], p, L);
        if (blocks(&a, p, L) != hit || blocks(&b, p, L) != hit)
            return UNSURE;
        count += hit;
    }
    return count;
}

/* Whether the eye ray of pixel (x, y), up to its visible point, may pass through a shadow
 * volume from light L: a point of it, sampled 256 times, that a caster grown by 0.03 blocks. */
static bool eye_ray_in_volume(const ref_scene* rs, const adv_scene_view* v, const float Lf[4],
                              int x, int y)
{
    double o[3], d[3], p[3], n[3];
    csg_raycast_pixel_ray((const float*)v->view, (const float*)v->proj, W, H, x, y, o, d);
    if (visible(rs, v, x + 0.5, y + 0.5, p, n) < 0)
        return true;
    double L[4] = { Lf[0], Lf[1], Lf[2], Lf[3] };
    for (int k = 1; k < 256; k++) {
        double q[3];
        for (int c = 0; c < 3; c++)
            q[c] = o[c] + (p[c] - o[c]) * k / 256.0;
        for (int i = 0; i < rs->count; i++) {
            shape g = grown(&rs->casters[i], 0.03);
            if (blocks(&g, q, L))
                return true;
        }
    }
    return false;
}

/* ---- the GL scene ---------------------------------------------------------------------------- */

static struct fixture {
    adv_classic classic;
    adv_target target;
    adv_mesh floor, cube, sphere;
    mat4 models[MAX_SHAPES + 1];
    adv_scene_gl scene;
    ref_scene ref;
    adv_scene_view view;
} f;

static void floor_mesh(adv_mesh* m)
{
    assert_int_equal(adv_mesh_init(m, 4, ADV_MESH_NORMALS, 2, 6, NULL), ADV_OK);
    const float h = (float)FLOOR_HALF;
    const float p[12] = { -h, 0, h, h, 0, h, h, 0, -h, -h, 0, -h };
    memcpy(m->positions, p, sizeof p);
    for (int v = 0; v < 4; v++)
        m->normals[3 * v + 1] = 1;
    const uint32_t idx[6] = { 0, 1, 2, 0, 2, 3 };
    memcpy(m->indices, idx, sizeof idx);
    adv_mesh_set_uniform_faces(m, 3);
}

static void add_box(adv_scene_object* o, int i, const double lo[3], const double hi[3])
{
    shape* s = &f.ref.casters[i];
    *s = (shape){ .sphere = false };
    vec3 c, h;
    for (int k = 0; k < 3; k++) {
        s->box.min[k] = lo[k], s->box.max[k] = hi[k];
        c[k] = (float)(0.5 * (lo[k] + hi[k]));
        h[k] = (float)(0.5 * (hi[k] - lo[k]));
    }
    glm_translate_make(f.models[i + 1], c);
    glm_scale(f.models[i + 1], h);
    *o = (adv_scene_object){ .mesh = &f.cube, .model = (const float*)f.models[i + 1] };
}

static void add_sphere(adv_scene_object* o, int i, const double c[3], double r)
{
    shape* s = &f.ref.casters[i];
    *s = (shape){ .sphere = true, .ball = { { c[0], c[1], c[2] }, r } };
    glm_translate_make(f.models[i + 1], (vec3){ (float)c[0], (float)c[1], (float)c[2] });
    glm_scale_uni(f.models[i + 1], (float)r);
    *o = (adv_scene_object){ .mesh = &f.sphere, .model = (const float*)f.models[i + 1] };
}

/* The floor, a box, a ball and (with roof) a flat box over the eye of the inside view. */
static void make_scene(bool roof)
{
    adv_scene_gl_deinit(&f.scene);
    adv_scene_object o[MAX_SHAPES + 1];
    glm_mat4_identity(f.models[0]);
    o[0] = (adv_scene_object){ .mesh = &f.floor, .casts_no_shadow = true };
    add_box(&o[1], 0, (const double[3]){ -1.8, 0.3, -0.6 }, (const double[3]){ -0.6, 1.5, 0.6 });
    add_sphere(&o[2], 1, (const double[3]){ 1.1, 1.2, 0.4 }, 0.7);
    f.ref.count = 2;
    if (roof) {
        add_box(&o[3], 2, (const double[3]){ -1.5, 2.85, 3.0 },
                (const double[3]){ 1.5, 3.15, 6.0 });
        f.ref.count = 3;
    }
    assert_int_equal(adv_scene_gl_init(&f.scene, o, (size_t)f.ref.count + 1), ADV_OK);
}

static void look(vec3 eye, vec3 at, float fovy, float znear)
{
    glm_lookat(eye, at, (vec3){ 0, 1, 0 }, f.view.view);
    glm_perspective(glm_rad(fovy), (float)W / H, znear, 30.0f, f.view.proj);
}

static void outside_view(void) { look((vec3){ 0.5f, 3.2f, 5.0f }, (vec3){ 0, 0.7f, 0 }, 50, 0.5f); }
static void inside_view(void) { look((vec3){ 0, 1.2f, 5.0f }, (vec3){ 0, 0.5f, 0 }, 60, 0.1f); }

static int setup(void** state)
{
    if (adv_test_canvas_setup(state, &f.classic, &f.target, W, H) != 0)
        return -1;
    floor_mesh(&f.floor);
    assert_int_equal(adv_solid_box(&f.cube, NULL), ADV_OK);
    assert_int_equal(adv_solid_sphere(&f.sphere, 48, 24, NULL), ADV_OK);
    return 0;
}

static int teardown(void** state)
{
    adv_scene_gl_deinit(&f.scene);
    adv_mesh_deinit(&f.sphere);
    adv_mesh_deinit(&f.cube);
    adv_mesh_deinit(&f.floor);
    return adv_test_canvas_teardown(state, &f.classic, &f.target);
}

static void clear_target(void) { adv_test_canvas_clear(&f.target, (const float[4]){ 0, 0, 0, 0 }); }

static void lights_at(adv_scene_light* l, const float (*pos)[4], size_t n)
{
    for (size_t i = 0; i < n; i++)
        adv_scene_light_default(&l[i], pos[i]);
}

/* One draw into the target, read back as floats. */
static adv_result render(adv_image* out, adv_shadow_volumes* sv, const adv_scene_light* lights,
                         size_t n, adv_shadow_output output)
{
    clear_target();
    adv_result r = adv_shadow_volume_draw(sv, &f.classic, &f.scene, &f.view, lights, n, output);
    assert_int_equal(adv_target_read(&f.target, out, ADV_PIXEL_F32), ADV_OK);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "shadow volume draw");
    return r;
}

static const float* pixel(const adv_image* img, int x, int y)
{
    return (const float*)img->pixels + ((size_t)y * W + x) * 4;
}

typedef struct score {
    size_t considered, wrong, shadowed, floor, caster, caster_dark;
} score;

/* Compare channel `channel` of img (> 0.5: lit) with the reference for light L. */
static score compare(const adv_image* img, const float L[4], int channel, const char* name)
{
    score s = { 0 };
    adv_image expected = { 0 };
    assert_int_equal(adv_image_init(&expected, W, H, 4, ADV_PIXEL_F32, NULL), ADV_OK);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int id, c = ref_count(&f.ref, &f.view, L, x, y, &id);
            float* e = (float*)expected.pixels + ((size_t)y * W + x) * 4;
            e[0] = e[1] = e[2] = c == UNSURE ? 0.5f : c == 0 ? 1.0f : 0.0f;
            e[3] = 1;
            if (c == UNSURE)
                continue;
            bool lit = pixel(img, x, y)[channel] > 0.5f;
            s.considered++;
            s.wrong += lit != (c == 0);
            s.shadowed += c != 0;
            s.floor += id == 0;
            s.caster += id > 0;
            s.caster_dark += id > 0 && c != 0;
        }
    print_message("%s: %zu of %zu pixels wrong (%zu in shadow; %zu floor, %zu on casters, %zu of "
                  "them dark)\n",
                  name, s.wrong, s.considered, s.shadowed, s.floor, s.caster, s.caster_dark);
    if (s.wrong * 1000 > s.considered || getenv("SV_SAVE"))
        adv_test_save_failure(name, img, &expected, 0.5);
    adv_image_deinit(&expected);
    return s;
}

static void assert_agrees(const score* s)
{
    assert_true(s->considered > W * H / 2);
    assert_true(s->wrong * 1000 <= s->considered); /* >= 99.9% */
    assert_true(s->shadowed > 500 && s->considered - s->shadowed > 500);
    assert_true(s->caster > 1000 && s->caster_dark > 100); /* self-shadowing is tested */
}

/* ---- (1) every method from outside ------------------------------------------------------------ */

static void visibility_from_outside(void** state)
{
    (void)state;
    make_scene(false);
    outside_view();
    const float pos[2][4] = { { 2.0f, 4.5f, 2.0f, 1 }, { -1.0f, 0.9f, -0.45f, 0 } };
    static const struct {
        adv_shadow_volume_method method;
        adv_shadow_volume_far far;
        const char* name;
    } variants[] = {
        { ADV_SHADOW_VOLUME_AUTO, ADV_SHADOW_FAR_INFINITE, "auto" },
        { ADV_SHADOW_VOLUME_ZPASS, ADV_SHADOW_FAR_INFINITE, "zpass" },
        { ADV_SHADOW_VOLUME_ZFAIL, ADV_SHADOW_FAR_INFINITE, "zfail" },
        { ADV_SHADOW_VOLUME_ZPASS, ADV_SHADOW_FAR_DEPTH_CLAMP, "zpass-clamp" },
        { ADV_SHADOW_VOLUME_ZFAIL, ADV_SHADOW_FAR_DEPTH_CLAMP, "zfail-clamp" },
    };
    for (size_t v = 0; v < sizeof variants / sizeof variants[0]; v++) {
        adv_shadow_volumes sv;
        assert_int_equal(
            adv_shadow_volumes_init(&sv, &(adv_shadow_volumes_desc){ .method = variants[v].method,
                                                                     .far = variants[v].far }),
            ADV_OK);
        for (int l = 0; l < 2; l++) {
            adv_scene_light light;
            lights_at(&light, &pos[l], 1);
            adv_image img = { 0 };
            assert_int_equal(render(&img, &sv, &light, 1, ADV_SHADOW_VISIBILITY), ADV_OK);
            char name[64];
            snprintf(name, sizeof name, "shadow_volume-outside-%s-%s", variants[v].name,
                     l ? "directional" : "point");
            score s = compare(&img, pos[l], 0, name);
            assert_agrees(&s);
            if (variants[v].method == ADV_SHADOW_VOLUME_AUTO)
                assert_true(sv.stats.zfail_volumes == 0 && sv.stats.zpass_volumes == 2);
            adv_image_deinit(&img);
        }
        adv_shadow_volumes_deinit(&sv);
    }
}

/* ---- (2) the eye inside a volume --------------------------------------------------------------- */

/* The count painted by adv_shadow_volumes_draw_count: 0 for black or white, k for palette
 * entry k - 1 (8: 8 or more), -1 for the negative colour, -2 for anything else. */
static int decode_count(const float* px)
{
    bool black = px[0] < 0.01f && px[1] < 0.01f && px[2] < 0.01f;
    bool white = px[0] > 0.99f && px[1] > 0.99f && px[2] > 0.99f;
    if (black || white)
        return 0;
    for (int k = 0; k < 9; k++) {
        const float* c = adv_shadow_count_colors[k];
        if (fabsf(px[0] - c[0]) < 0.01f && fabsf(px[1] - c[1]) < 0.01f &&
            fabsf(px[2] - c[2]) < 0.01f)
            return k == 8 ? -1 : k + 1;
    }
    return -2;
}

static void eye_inside(void** state)
{
    (void)state;
    make_scene(true);
    inside_view();
    const float pos[4] = { 0.3f, 9, 4.8f, 1 };
    adv_scene_light light;
    lights_at(&light, &pos, 1);
    const adv_shadow_volume_method methods[3] = { ADV_SHADOW_VOLUME_ZFAIL, ADV_SHADOW_VOLUME_AUTO,
                                                  ADV_SHADOW_VOLUME_ZPASS };
    const char* names[3] = { "shadow_volume-inside-zfail", "shadow_volume-inside-auto",
                             "shadow_volume-inside-zpass" };
    for (int m = 0; m < 3; m++) {
        adv_shadow_volumes sv;
        assert_int_equal(
            adv_shadow_volumes_init(&sv, &(adv_shadow_volumes_desc){ .method = methods[m] }),
            ADV_OK);
        adv_image img = { 0 };
        assert_int_equal(render(&img, &sv, &light, 1, ADV_SHADOW_VISIBILITY), ADV_OK);
        score s = compare(&img, pos, 0, names[m]);
        adv_image_deinit(&img);
        if (methods[m] == ADV_SHADOW_VOLUME_ZPASS) { /* the negative control */
            assert_true(s.wrong * 5 > s.considered);
        } else {
            assert_true(s.considered > W * H / 2);
            assert_true(s.wrong * 1000 <= s.considered);
            assert_true(s.shadowed > 500 && s.considered - s.shadowed > 500);
        }
        if (methods[m] == ADV_SHADOW_VOLUME_AUTO) /* the roof only */
            assert_true(sv.stats.zfail_volumes == 1 && sv.stats.zpass_volumes == 2);

        /* the count, painted over the visibility picture the draw left */
        adv_shadow_volumes_draw_count(&sv, 1.0f);
        assert_int_equal(adv_target_read(&f.target, &img, ADV_PIXEL_F32), ADV_OK);
        size_t agree = 0, considered = 0, negative = 0, unknown = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                int id, c = ref_count(&f.ref, &f.view, pos, x, y, &id);
                int got = decode_count(pixel(&img, x, y));
                negative += got == -1;
                unknown += got == -2;
                if (c == UNSURE)
                    continue;
                considered++;
                agree += got == c;
            }
        print_message("%s count: %zu of %zu pixels agree, %zu negative\n", names[m], agree,
                      considered, negative);
        assert_int_equal(unknown, 0);
        if (methods[m] == ADV_SHADOW_VOLUME_ZPASS) {
            assert_true(negative > considered / 5);
        } else {
            assert_int_equal(negative, 0);
            assert_true((considered - agree) * 1000 <= considered);
        }
        adv_test_assert_no_gl_errors(adv_test_ctx(), "draw_count");
        adv_image_deinit(&img);
        adv_shadow_volumes_deinit(&sv);
    }
}

/* ---- (3) two lights ---------------------------------------------------------------------------- */

static void two_lights(void** state)
{
    (void)state;
    make_scene(false);
    outside_view();
    const float pos[2][4] = { { 2.0f, 4.5f, 2.0f, 1 }, { -3.5f, 5, 1.5f, 1 } };
    adv_scene_light lights[2];
    lights_at(lights, pos, 2);
    lights[0].color[1] = lights[0].color[2] = 0; /* red */
    lights[1].color[0] = lights[1].color[2] = 0; /* green */
    adv_shadow_volumes sv;
    assert_int_equal(adv_shadow_volumes_init(&sv, NULL), ADV_OK);
    adv_image img = { 0 };
    assert_int_equal(render(&img, &sv, lights, 2, ADV_SHADOW_SHADED), ADV_OK);
    /* The shaded channel is ambient (0.2 * 0.8) plus 0.8 n.l where lit: lit is more than half
     * that direct term above the ambient. */
    for (int l = 0; l < 2; l++) {
        adv_image lit = { 0 };
        assert_int_equal(adv_image_init(&lit, W, H, 4, ADV_PIXEL_F32, NULL), ADV_OK);
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                double p[3], n[3], d[3], tmax;
                float* o = (float*)lit.pixels + ((size_t)y * W + x) * 4;
                o[l] = 1; /* "lit" unless the light's direct term is missing */
                if (visible(&f.ref, &f.view, x + 0.5, y + 0.5, p, n) < 0)
                    continue;
                double L[4] = { pos[l][0], pos[l][1], pos[l][2], pos[l][3] };
                shadow_ray_to_light(p, L, d, &tmax);
                double nl = dot3(n, d) / sqrt(dot3(d, d));
                float direct = pixel(&img, x, y)[l] - 0.16f;
                o[l] = nl > 0 && direct > 0.4 * nl ? 1.0f : 0.0f;
            }
        score s = compare(&lit, pos[l], l,
                          l ? "shadow_volume-two-lights-green" : "shadow_volume-two-lights-red");
        assert_true(s.wrong * 1000 <= s.considered);
        assert_true(s.shadowed > 500 && s.considered > W * H / 2);
        adv_image_deinit(&lit);
    }
    assert_true(sv.stats.zpass_volumes == 4 && sv.stats.rebuilds == 4);
    adv_image_deinit(&img);
    adv_shadow_volumes_deinit(&sv);
}

/* ---- (4) depth, translucent volumes, caches, errors ---------------------------------------------- */

static void read_depth(float* out)
{
    glBindFramebuffer(GL_READ_FRAMEBUFFER, f.target.fbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, out);
}

static size_t depth_differences(const float* a, const float* b, double tol)
{
    size_t n = 0;
    for (size_t i = 0; i < (size_t)W * H; i++)
        n += fabs((double)a[i] - b[i]) > tol;
    return n;
}

static void depth_left(void** state)
{
    (void)state;
    make_scene(false);
    outside_view();
    static float plain[W * H], infinite[W * H], got[W * H];
    adv_scene_light light;
    lights_at(&light, &(const float[4]){ 2.0f, 4.5f, 2.0f, 1 }, 1);
    /* the reference: a plain draw with the caller's projection, and with the infinite one */
    adv_scene_view inf = f.view;
    assert_int_equal(adv_shadow_infinite_projection((float*)inf.proj, (const float*)f.view.proj),
                     ADV_OK);
    for (int k = 0; k < 2; k++) {
        clear_target();
        glEnable(GL_DEPTH_TEST);
        adv_scene_pass p = { .view = k ? &inf : &f.view, .lights = &light, .light_count = 1 };
        assert_int_equal(adv_scene_gl_draw(&f.scene, &f.classic, &p), ADV_OK);
        glDisable(GL_DEPTH_TEST);
        read_depth(k ? infinite : plain);
    }
    assert_true(depth_differences(plain, infinite, 1e-3) > 1000); /* the two differ */
    for (int far = 0; far < 2; far++) {
        adv_shadow_volumes sv;
        assert_int_equal(adv_shadow_volumes_init(
                             &sv, &(adv_shadow_volumes_desc){ .far = (adv_shadow_volume_far)far }),
                         ADV_OK);
        adv_image img = { 0 };
        assert_int_equal(render(&img, &sv, &light, 1, ADV_SHADOW_SHADED), ADV_OK);
        read_depth(got);
        assert_int_equal(depth_differences(plain, got, 0.0), 0);
        adv_image_deinit(&img);
        adv_shadow_volumes_deinit(&sv);
    }
    adv_test_assert_no_gl_errors(adv_test_ctx(), "depth");
}

/* The infinite far plane keeps what the caller's frustum keeps: a box beyond its far plane
 * stays out of the picture (a clip plane there), and shows with a farther far plane. */
static void far_plane_kept(void** state)
{
    (void)state;
    adv_scene_gl_deinit(&f.scene);
    outside_view();
    vec3 eye = { 0.5f, 3.2f, 5.0f }, dir, at;
    glm_vec3_sub((vec3){ 0, 0.7f, 0 }, eye, dir);
    glm_vec3_normalize(dir);
    glm_vec3_scale(dir, 34.0f, at);
    glm_vec3_add(eye, at, at);
    glm_translate_make(f.models[1], at);
    adv_scene_object o = { .mesh = &f.cube, .model = (const float*)f.models[1] };
    assert_int_equal(adv_scene_gl_init(&f.scene, &o, 1), ADV_OK);
    adv_scene_light light;
    lights_at(&light, &(const float[4]){ 0, 1, 0, 0 }, 1);
    adv_shadow_volumes sv;
    assert_int_equal(adv_shadow_volumes_init(&sv, NULL), ADV_OK);
    size_t covered[2] = { 0, 0 };
    for (int k = 0; k < 2; k++) {
        glm_perspective(glm_rad(50), (float)W / H, 0.5f, k ? 50.0f : 30.0f, f.view.proj);
        adv_image img = { 0 };
        assert_int_equal(render(&img, &sv, &light, 1, ADV_SHADOW_VISIBILITY), ADV_OK);
        for (size_t i = 0; i < (size_t)W * H; i++)
            covered[k] += ((const float*)img.pixels)[4 * i + 3] > 0;
        adv_image_deinit(&img);
    }
    print_message("beyond the far plane: %zu pixels; with far 50: %zu\n", covered[0], covered[1]);
    assert_int_equal(covered[0], 0);
    assert_true(covered[1] > 20);
    adv_shadow_volumes_deinit(&sv);
    adv_scene_gl_deinit(&f.scene);
}

static void translucent_volumes(void** state)
{
    (void)state;
    make_scene(false);
    outside_view();
    const float pos[4] = { 2.0f, 4.5f, 2.0f, 1 };
    adv_scene_light light;
    lights_at(&light, &pos, 1);
    adv_shadow_volumes sv;
    assert_int_equal(adv_shadow_volumes_init(&sv, NULL), ADV_OK);
    adv_image plain = { 0 }, tinted = { 0 };
    assert_int_equal(render(&plain, &sv, &light, 1, ADV_SHADOW_VISIBILITY), ADV_OK);
    size_t rebuilds = sv.stats.rebuilds;
    assert_int_equal(adv_shadow_volumes_draw_volumes(&sv, &f.scene, &f.view, &light, 1,
                                                     (const float[4]){ 1, 0.5f, 0, 0.4f }),
                     ADV_OK);
    assert_int_equal(adv_target_read(&f.target, &tinted, ADV_PIXEL_F32), ADV_OK);
    size_t shadowed_floor = 0, untinted = 0, clear_lit = 0, tinted_lit = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int id, c = ref_count(&f.ref, &f.view, pos, x, y, &id);
            if (c == UNSURE || id != 0)
                continue;
            /* green: the tint's red is 1, so a lit (white) pixel's red could not change */
            bool changed = fabsf(pixel(&plain, x, y)[1] - pixel(&tinted, x, y)[1]) > 0.05f;
            if (c > 0) { /* the eye ray crosses a wall of the volume before the floor */
                shadowed_floor++;
                untinted += !changed;
            } else if (!eye_ray_in_volume(&f.ref, &f.view, pos, x, y)) {
                clear_lit++;
                tinted_lit += changed;
            }
        }
    print_message("translucent volumes: %zu of %zu shadowed floor pixels untinted, %zu of %zu "
                  "lit ones seen through no volume tinted\n",
                  untinted, shadowed_floor, tinted_lit, clear_lit);
    assert_true(shadowed_floor > 500);
    assert_true(clear_lit > 5000);
    assert_int_equal(untinted, 0);
    assert_int_equal(tinted_lit, 0);               /* a tint over everything would fail here */
    assert_int_equal(sv.stats.rebuilds, rebuilds); /* draw_volumes reused the draw's volumes */
    adv_test_assert_no_gl_errors(adv_test_ctx(), "draw_volumes");
    adv_image_deinit(&plain), adv_image_deinit(&tinted);
    adv_shadow_volumes_deinit(&sv);
}

static void caches(void** state)
{
    (void)state;
    make_scene(false);
    outside_view();
    adv_scene_light lights[2];
    lights_at(lights, (const float[2][4]){ { 2.0f, 4.5f, 2.0f, 1 }, { -1.0f, 0.9f, -0.45f, 0 } },
              2);
    adv_shadow_volumes sv;
    assert_int_equal(adv_shadow_volumes_init(&sv, NULL), ADV_OK);
    adv_image img = { 0 };
    assert_int_equal(render(&img, &sv, lights, 2, ADV_SHADOW_SHADED), ADV_OK);
    assert_int_equal(sv.stats.rebuilds, 4);
    adv_image_deinit(&img);
    assert_int_equal(render(&img, &sv, lights, 2, ADV_SHADOW_SHADED), ADV_OK);
    assert_int_equal(sv.stats.rebuilds, 0);
    adv_image_deinit(&img);
    mat4 moved;
    glm_translate_make(moved, (vec3){ 1.2f, 1.3f, 0.4f });
    glm_scale_uni(moved, 0.7f);
    adv_scene_gl_set_model(&f.scene, 2, (const float*)moved);
    assert_int_equal(render(&img, &sv, lights, 2, ADV_SHADOW_SHADED), ADV_OK);
    assert_int_equal(sv.stats.rebuilds, 2); /* the ball, for both lights */
    adv_image_deinit(&img);
    lights[1].position[0] = -0.5f;
    assert_int_equal(render(&img, &sv, lights, 2, ADV_SHADOW_SHADED), ADV_OK);
    assert_int_equal(sv.stats.rebuilds, 2); /* both casters, for the light that moved */
    adv_image_deinit(&img);
    adv_shadow_volumes_deinit(&sv);
}

/* The hard technique of soft_samples_cached: the volumes' draw, its rebuilds summed. */
static size_t sample_rebuilds;
static adv_result counting_volume_draw(void* technique, adv_classic* classic,
                                       const adv_scene_gl* scene, const adv_scene_view* view,
                                       const adv_scene_light* lights, size_t light_count,
                                       adv_shadow_output output)
{
    adv_result r =
        adv_shadow_volume_draw(technique, classic, scene, view, lights, light_count, output);
    sample_rebuilds += ((adv_shadow_volumes*)technique)->stats.rebuilds;
    return r;
}

/* A soft shadow draws each of its 16 sample lights as a hard one, every frame: in a still
 * scene the volumes of every sample stay cached (they were once looked up by the light's index
 * in the draw, so each sample evicted the one before and all were rebuilt every frame). */
static void soft_samples_cached(void** state)
{
    (void)state;
    make_scene(false);
    outside_view();
    adv_scene_light light;
    lights_at(&light, (const float[1][4]){ { 2.0f, 4.5f, 2.0f, 1 } }, 1);
    light.radius = 0.3f;
    adv_shadow_volumes sv;
    assert_int_equal(adv_shadow_volumes_init(&sv, NULL), ADV_OK);
    adv_soft_shadow soft;
    assert_int_equal(
        adv_soft_shadow_init(
            &soft, &(adv_soft_shadow_desc){ .hard = counting_volume_draw, .hard_technique = &sv }),
        ADV_OK);
    size_t frames[2];
    for (int frame = 0; frame < 2; frame++) {
        sample_rebuilds = 0;
        clear_target();
        assert_int_equal(adv_soft_shadow_draw(&soft, &f.classic, &f.scene, &f.view, &light, 1,
                                              ADV_SHADOW_SHADED),
                         ADV_OK);
        frames[frame] = sample_rebuilds;
    }
    print_message("soft over volumes: %zu rebuilds in the first frame, %zu in the second\n",
                  frames[0], frames[1]);
    assert_int_equal(frames[0], 16 * 2); /* 16 samples x 2 casters */
    assert_int_equal(frames[1], 0);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "soft over volumes");
    adv_soft_shadow_deinit(&soft);
    adv_shadow_volumes_deinit(&sv);
}

/* Nothing drawn: the cleared colour stays. */
static void assert_untouched(const adv_image* img)
{
    for (size_t i = 0; i < (size_t)W * H * 4; i++)
        assert_true(((const float*)img->pixels)[i] == 0.0f);
}

static void bad_input(void** state)
{
    (void)state;
    make_scene(false);
    outside_view();
    adv_scene_light light;
    lights_at(&light, &(const float[4]){ 2.0f, 4.5f, 2.0f, 1 }, 1);
    adv_shadow_volumes sv;
    assert_int_equal(adv_shadow_volumes_init(&sv, NULL), ADV_OK);
    adv_image img = { 0 };

    /* an open caster: the floor quad without casts_no_shadow */
    adv_scene_gl open = { 0 };
    adv_scene_object o[2] = { { .mesh = &f.cube }, { .mesh = &f.floor } };
    assert_int_equal(adv_scene_gl_init(&open, o, 2), ADV_OK);
    adv_test_log_clear();
    clear_target();
    assert_int_equal(
        adv_shadow_volume_draw(&sv, &f.classic, &open, &f.view, &light, 1, ADV_SHADOW_SHADED),
        ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("scene object 1's mesh is not closed"));
    assert_int_equal(adv_target_read(&f.target, &img, ADV_PIXEL_F32), ADV_OK);
    assert_untouched(&img);
    adv_image_deinit(&img);
    /* accepted as two-sided it casts */
    adv_shadow_volumes two;
    assert_int_equal(adv_shadow_volumes_init(
                         &two, &(adv_shadow_volumes_desc){ .open = ADV_SHADOW_OPEN_TWO_SIDED }),
                     ADV_OK);
    clear_target();
    assert_int_equal(
        adv_shadow_volume_draw(&two, &f.classic, &open, &f.view, &light, 1, ADV_SHADOW_SHADED),
        ADV_OK);
    assert_int_equal(two.stats.zpass_volumes + two.stats.zfail_volumes, 2);
    adv_shadow_volumes_deinit(&two);
    adv_scene_gl_deinit(&open);

    /* a light on a vertex of a caster; no lights; a bad light */
    adv_scene_gl unit = { 0 };
    assert_int_equal(adv_scene_gl_init(&unit, &(adv_scene_object){ .mesh = &f.cube }, 1), ADV_OK);
    adv_scene_light on_vertex;
    lights_at(&on_vertex, &(const float[4]){ 1, 1, -1, 1 }, 1);
    adv_test_log_clear();
    clear_target();
    assert_int_equal(
        adv_shadow_volume_draw(&sv, &f.classic, &unit, &f.view, &on_vertex, 1, ADV_SHADOW_SHADED),
        ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("is on vertex"));
    assert_int_equal(adv_target_read(&f.target, &img, ADV_PIXEL_F32), ADV_OK);
    assert_untouched(&img);
    adv_image_deinit(&img);
    adv_scene_gl_deinit(&unit);
    assert_int_equal(render(&img, &sv, &light, 0, ADV_SHADOW_SHADED), ADV_ERR_INVALID_ARGUMENT);
    adv_image_deinit(&img);
    adv_scene_light zero;
    lights_at(&zero, &(const float[4]){ 0, 0, 0, 0 }, 1);
    assert_int_equal(render(&img, &sv, &zero, 1, ADV_SHADOW_SHADED), ADV_ERR_INVALID_ARGUMENT);
    assert_untouched(&img);
    adv_image_deinit(&img);

    /* a target without depth and stencil */
    adv_target bare;
    assert_int_equal(
        adv_target_init(&bare,
                        &(adv_target_desc){ .width = 8, .height = 8, .depth = ADV_DEPTH_NONE }),
        ADV_OK);
    adv_target_bind(&bare);
    adv_test_log_clear();
    assert_int_equal(
        adv_shadow_volume_draw(&sv, &f.classic, &f.scene, &f.view, &light, 1, ADV_SHADOW_SHADED),
        ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("has no depth buffer (required by shadow volumes)"));
    adv_target_deinit(&bare);
    assert_int_equal(adv_shadow_volumes_init(&two, &(adv_shadow_volumes_desc){ .method = 7 }),
                     ADV_ERR_INVALID_ARGUMENT);
    adv_shadow_volumes_deinit(&two);
    adv_shadow_volumes_deinit(&sv);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "bad input");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(visibility_from_outside),
        cmocka_unit_test(eye_inside),
        cmocka_unit_test(two_lights),
        cmocka_unit_test(depth_left),
        cmocka_unit_test(far_plane_kept),
        cmocka_unit_test(translucent_volumes),
        cmocka_unit_test(caches),
        cmocka_unit_test(soft_samples_cached),
        cmocka_unit_test(bad_input),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
