/* gl.projector (course 5.13): the slide projector of advgl/projector_gl.h against rays cast
 * here in double.
 *
 *   1. The Proof: a slide whose texels hold their own (s, t) (a float ramp, with blue 1 as
 *      "on the slide") projected UNLIT onto a floor and a wall, rendered into a float target.
 *      For each pixel, the slide point that landed there (decoded from its colour) is taken
 *      back along the projector's ray through it to the surface the pixel shows, and that
 *      point projected into the camera: it must be the pixel's centre within 0.5 px. The
 *      cameras, rays and planes are a pinhole model written here (a basis from cross
 *      products and tangents of half angles; no matrices, none of the library's code).
 *      Negative control: a projector 1 degree wider than the reference's lands > 0.5 px off.
 *   2. No back projection: a projector looking along the floor; every pixel of the floor
 *      behind its plane is exactly black. Negative control: back_projection on lights the
 *      mirrored slide there.
 *   3. No leak: a box between a projector and the floor; floor points whose ray to the
 *      projector the box blocks (by a margin) are black, those it misses are lit. Negative
 *      control: leak on lights the blocked points too.
 * And the pass's errors, and a spotlight (LIT, attenuated): the lit floor is the spot
 * pattern times n.L times GL's attenuation times the floor's colour. */
#include "advgl_test.h"

#include <advgl/projector_gl.h>
#include <advgl/solids.h>
#include <advgl/texture.h>

#include "box_model.h"
#include "pinhole_ref.h"

#include <math.h>
#include <string.h>

enum { W = 200, H = 150, SW = 64, SH = 48 };

/* ---- the reference: pinholes and planes in double ----------------------------------------- */

/* t of the ray o + t d meeting plane n.x = w (inf when parallel or behind). */
static double ray_plane(const double o[3], const double d[3], const double n[3], double w)
{
    double den = ref_dot(n, d);
    if (fabs(den) < 1e-12)
        return INFINITY;
    double t = (w - ref_dot(n, o)) / den;
    return t > 0.0 ? t : INFINITY;
}

/* The slab test: t where o + t d enters box [lo, hi] (inf when it misses). */
static double ray_box(const double o[3], const double d[3], const double lo[3], const double hi[3])
{
    double t0 = 0.0, t1 = INFINITY;
    for (int k = 0; k < 3; k++) {
        if (fabs(d[k]) < 1e-15) {
            if (o[k] < lo[k] || o[k] > hi[k])
                return INFINITY;
            continue;
        }
        double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
        if (a > b) {
            double s = a;
            a = b, b = s;
        }
        t0 = fmax(t0, a), t1 = fmin(t1, b);
    }
    return t0 <= t1 ? t0 : INFINITY;
}

/* ---- the GL side --------------------------------------------------------------------------- */

static struct fixture {
    adv_classic classic;
    adv_target target;
    adv_mesh cube;
    adv_texture ramp, white;
    adv_projector_gl pg;
} f;

static int setup(void** state)
{
    if (adv_test_gl_setup(state) != 0)
        return -1;
    assert_int_equal(adv_classic_init(&f.classic), ADV_OK);
    assert_int_equal(adv_target_init(&f.target, &(adv_target_desc){ .width = W, .height = H,
                                                                     .color = ADV_COLOR_RGBA32F }),
                     ADV_OK);
    assert_int_equal(adv_solid_box(&f.cube, NULL), ADV_OK);
    adv_image img;
    assert_int_equal(adv_image_init(&img, SW, SH, 4, ADV_PIXEL_F32, NULL), ADV_OK);
    for (uint32_t j = 0; j < SH; j++) /* row j is t = (j + 1/2) / SH (GL's texel order) */
        for (uint32_t i = 0; i < SW; i++) {
            adv_image_set(&img, i, j, 0, (i + 0.5f) / SW);
            adv_image_set(&img, i, j, 1, (j + 0.5f) / SH);
            adv_image_set(&img, i, j, 2, 1.0f);
            adv_image_set(&img, i, j, 3, 1.0f);
        }
    assert_int_equal(adv_texture_init(&f.ramp, &img, NULL), ADV_OK);
    for (uint32_t j = 0; j < SH; j++)
        for (uint32_t i = 0; i < SW; i++)
            for (uint32_t k = 0; k < 4; k++)
                adv_image_set(&img, i, j, k, 1.0f);
    assert_int_equal(adv_texture_init(&f.white, &img, NULL), ADV_OK);
    adv_image_deinit(&img);
    assert_int_equal(adv_projector_gl_init(&f.pg, NULL), ADV_OK);
    return 0;
}

static int teardown(void** state)
{
    adv_projector_gl_deinit(&f.pg);
    adv_texture_deinit(&f.ramp);
    adv_texture_deinit(&f.white);
    adv_mesh_deinit(&f.cube);
    adv_target_deinit(&f.target);
    adv_classic_deinit(&f.classic);
    return adv_test_gl_teardown(state);
}

/* A scene of boxes (lo, hi pairs), the first `receivers_only` of them casting no shadow. */
static void make_scene(adv_scene_gl* s, const double (*boxes)[2][3], size_t n, size_t no_cast,
                       mat4* models)
{
    adv_scene_object o[4];
    for (size_t i = 0; i < n; i++) {
        box_model(models[i], boxes[i][0], boxes[i][1]);
        o[i] = (adv_scene_object){ .mesh = &f.cube, .model = (const float*)models[i],
                                   .color = { 1, 1, 1, 1 }, .casts_no_shadow = i < no_cast };
    }
    assert_int_equal(adv_scene_gl_init(s, o, n), ADV_OK);
}

static adv_scene_view make_view(const double eye[3], const double at[3], double fovy)
{
    adv_scene_view v;
    glm_lookat((vec3){ (float)eye[0], (float)eye[1], (float)eye[2] },
               (vec3){ (float)at[0], (float)at[1], (float)at[2] }, (vec3){ 0, 1, 0 }, v.view);
    glm_perspective(glm_rad((float)fovy), (float)W / H, 0.5f, 40.0f, v.proj);
    return v;
}

static adv_projector make_projector(const double pos[3], const double at[3], const double up[3],
                                    double fovy, double aspect)
{
    adv_projector p;
    adv_projector_desc d = { .fovy = (float)fovy, .aspect = (float)aspect, .znear = 0.3f,
                             .zfar = 30.0f };
    for (int k = 0; k < 3; k++)
        d.position[k] = (float)pos[k], d.target[k] = (float)at[k], d.up[k] = (float)up[k];
    assert_int_equal(adv_projector_init(&p, &d), ADV_OK);
    return p;
}

/* The scene black with its depth, the projector's light added; the float picture read back
 * (row 0 on top). */
static void render(adv_image* out, const adv_scene_gl* s, const adv_scene_view* v,
                   const adv_projector_pass* pass)
{
    adv_target_bind(&f.target);
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    static const float black[4] = { 0, 0, 0, 1 };
    assert_int_equal(adv_scene_gl_draw(s, &f.classic, &(adv_scene_pass){
                                                          .view = v,
                                                          .lighting = ADV_SCENE_UNLIT,
                                                          .color = black }),
                     ADV_OK);
    assert_int_equal(adv_projector_gl_draw(&f.pg, &f.classic, s, v, pass), ADV_OK);
    glDisable(GL_DEPTH_TEST);
    assert_int_equal(adv_target_read(&f.target, out, ADV_PIXEL_F32), ADV_OK);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "projector render");
}

static float px(const adv_image* img, int x, int y, int c) /* window y, up */
{
    return adv_image_get(img, (uint32_t)x, (uint32_t)(H - 1 - y), (uint32_t)c);
}

/* The surface a camera ray meets first among axis-aligned box faces: here only the planes
 * named (normal axis, value, and the box's extent on the other two axes). */
typedef struct face {
    int axis;
    double w, lo[3], hi[3];
} face;

static double ray_faces(const double o[3], const double d[3], const face* fs, int n, int* hit,
                        double* second)
{
    double best = INFINITY;
    *second = INFINITY;
    *hit = -1;
    for (int i = 0; i < n; i++) {
        double nrm[3] = { 0, 0, 0 };
        nrm[fs[i].axis] = 1.0;
        double t = ray_plane(o, d, nrm, fs[i].w);
        if (!isfinite(t))
            continue;
        bool inside = true;
        for (int k = 0; k < 3; k++) {
            double x = o[k] + t * d[k];
            if (k != fs[i].axis && (x < fs[i].lo[k] || x > fs[i].hi[k]))
                inside = false;
        }
        if (!inside)
            continue;
        if (t < best) {
            *second = best;
            best = t, *hit = i;
        } else if (t < *second) {
            *second = t;
        }
    }
    return best;
}

/* ---- 1. the Proof ------------------------------------------------------------------------ */

static const double cam_eye[3] = { 0.5, 3.2, 6.0 }, cam_at[3] = { 0, 0.6, -0.5 };
static const double pr_pos[3] = { 2.6, 2.8, 2.4 }, pr_at[3] = { -0.3, 0.4, -1.2 },
                    pr_up[3] = { 0, 1, 0 };
#define CAM_FOVY 50.0
#define PR_FOVY  38.0
#define PR_ASPECT 1.3

/* The worst landing error (pixels) of the picture against the reference projector of fovy,
 * over the pixels fully on the slide; *count of them. */
static double landing_error(const adv_image* img, double ref_fovy, int* count)
{
    const face faces[2] = {
        { 1, 0.0, { -4, 0, -2 }, { 4, 0, 4 } },  /* the floor's top, y = 0 */
        { 2, -2.0, { -4, 0, 0 }, { 4, 4, 0 } }, /* the wall's front, z = -2 */
    };
    pinhole cam = pinhole_make(cam_eye, cam_at, (double[3]){ 0, 1, 0 }, CAM_FOVY, (double)W / H);
    pinhole pr = pinhole_make(pr_pos, pr_at, pr_up, ref_fovy, PR_ASPECT);
    double worst = 0.0;
    *count = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            float b = px(img, x, y, 2);
            if (b < 0.999f)
                continue; /* off the slide, or its edge texels blend with the border */
            double s = px(img, x, y, 0) / b, t = px(img, x, y, 1) / b;
            if (s < 1.0 / SW || s > 1.0 - 1.0 / SW || t < 1.0 / SH || t > 1.0 - 1.0 / SH)
                continue; /* the last half texel is clamped, not a ramp */
            double d[3], second;
            int hit;
            pinhole_ray(&cam, (x + 0.5) / W, (y + 0.5) / H, d);
            double tc = ray_faces(cam.c, d, faces, 2, &hit, &second);
            if (hit < 0 || second < tc * 1.01)
                continue; /* the crease, where depth precision picks either face */
            /* the slide point (s, t) back along the projector's ray to that surface */
            double pd[3], n[3] = { 0, 0, 0 };
            n[faces[hit].axis] = 1.0;
            pinhole_ray(&pr, s, t, pd);
            double tp = ray_plane(pr.c, pd, n, faces[hit].w);
            assert_true(isfinite(tp));
            double xw[3] = { pr.c[0] + tp * pd[0], pr.c[1] + tp * pd[1], pr.c[2] + tp * pd[2] };
            double u, v;
            assert_true(pinhole_project(&cam, xw, &u, &v, NULL));
            double ex = u * W - (x + 0.5), ey = v * H - (y + 0.5);
            worst = fmax(worst, sqrt(ex * ex + ey * ey));
            (*count)++;
        }
    return worst;
}

static void test_texel_lands_on_the_ray(void** st)
{
    (void)st;
    adv_scene_gl s;
    mat4 models[2];
    const double boxes[2][2][3] = { { { -4, -0.2, -2 }, { 4, 0, 4 } },
                                    { { -4, 0, -2.2 }, { 4, 4, -2 } } };
    make_scene(&s, boxes, 2, 2, models);
    adv_scene_view v = make_view(cam_eye, cam_at, CAM_FOVY);
    adv_image img;
    for (int control = 0; control < 2; control++) {
        adv_projector p = make_projector(pr_pos, pr_at, pr_up, PR_FOVY + control, PR_ASPECT);
        render(&img, &s, &v,
               &(adv_projector_pass){ .projector = &p, .slide = f.ramp.id,
                                      .lighting = ADV_PROJECTOR_UNLIT, .leak = true });
        int n;
        double err = landing_error(&img, PR_FOVY, &n);
        print_message("%s: %d pixels on the slide, worst landing error %.4f px\n",
                      control ? "negative control (projector 1 degree wider)" : "projector", n,
                      err);
        assert_true(n > 5000);
        if (control == 0) {
            if (err >= 0.5)
                adv_test_save_failure("projector_landing", &img, NULL, 0);
            assert_true(err < 0.5);
        } else {
            assert_true(err > 0.5);
        }
        adv_image_deinit(&img);
    }
    adv_scene_gl_deinit(&s);
}

/* ---- 2. no back projection ------------------------------------------------------------------ */

static void test_nothing_behind_the_projector(void** st)
{
    (void)st;
    adv_scene_gl s;
    mat4 models[1];
    const double boxes[1][2][3] = { { { -6, -0.2, -6 }, { 6, 0, 6 } } };
    make_scene(&s, boxes, 1, 1, models);
    const double eye[3] = { 7, 8, 0.5 }, at[3] = { 0, 0, 0 };
    adv_scene_view v = make_view(eye, at, 60.0);
    /* looking along -z, 1 above the floor: the slide lands on the floor at z < 0; the back
     * projection would land on it at z > 0 */
    const double pos[3] = { 0, 1, 0 }, look[3] = { 0, 0.6, -1 };
    adv_projector p = make_projector(pos, look, (double[3]){ 0, 1, 0 }, 70.0, 1.0);
    pinhole cam = pinhole_make(eye, at, (double[3]){ 0, 1, 0 }, 60.0, (double)W / H);
    pinhole pr = pinhole_make(pos, look, (double[3]){ 0, 1, 0 }, 70.0, 1.0);
    adv_image img;
    for (int control = 0; control < 2; control++) {
        render(&img, &s, &v,
               &(adv_projector_pass){ .projector = &p, .slide = f.white.id,
                                      .lighting = ADV_PROJECTOR_UNLIT, .leak = true,
                                      .back_projection = control == 1 });
        int behind = 0, behind_lit = 0, front_lit = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                double d[3];
                pinhole_ray(&cam, (x + 0.5) / W, (y + 0.5) / H, d);
                double t = ray_plane(cam.c, d, (double[3]){ 0, 1, 0 }, 0.0);
                if (!isfinite(t))
                    continue;
                double xw[3] = { cam.c[0] + t * d[0], 0.0, cam.c[2] + t * d[2] };
                if (fabs(xw[0]) > 6 || fabs(xw[2]) > 6)
                    continue;
                double rel[3] = { xw[0] - pr.c[0], xw[1] - pr.c[1], xw[2] - pr.c[2] };
                double q = ref_dot(rel, pr.fwd);
                float c = px(&img, x, y, 0);
                if (q < -0.02) { /* behind the projector's plane, a margin for the pixel */
                    behind++;
                    behind_lit += c > 0.0f;
                } else if (q > 0.02) {
                    front_lit += c > 0.5f;
                }
            }
        print_message("%s: %d floor pixels behind the projector, %d of them lit; %d lit in "
                      "front\n",
                      control ? "back_projection on (control)" : "back projection suppressed",
                      behind, behind_lit, front_lit);
        assert_true(behind > 3000 && front_lit > 1000);
        if (control == 0)
            assert_int_equal(behind_lit, 0);
        else
            assert_true(behind_lit > 1000);
        adv_image_deinit(&img);
    }
    adv_scene_gl_deinit(&s);
}

/* ---- 3. no leak through occluders ----------------------------------------------------------- */

static void test_occluder_blocks_the_light(void** st)
{
    (void)st;
    adv_scene_gl s;
    mat4 models[2];
    const double occ_lo[3] = { -0.5, 1.5, -0.6 }, occ_hi[3] = { 0.6, 1.8, 0.4 };
    const double boxes[2][2][3] = { { { -5, -0.2, -5 }, { 5, 0, 5 } },
                                    { { occ_lo[0], occ_lo[1], occ_lo[2] },
                                      { occ_hi[0], occ_hi[1], occ_hi[2] } } };
    make_scene(&s, boxes, 2, 1, models);
    const double eye[3] = { 1.0, 7.5, 4.5 }, at[3] = { 0, 0, 0 };
    adv_scene_view v = make_view(eye, at, 50.0);
    const double pos[3] = { 0.3, 4.0, 0.2 }, look[3] = { 0, 0, 0 };
    adv_projector p = make_projector(pos, look, (double[3]){ 0, 0, -1 }, 60.0, 1.0);
    pinhole cam = pinhole_make(eye, at, (double[3]){ 0, 1, 0 }, 50.0, (double)W / H);
    const double m = 0.05; /* the margin, world units at the occluder (a texel is 0.004) */
    const double grown_lo[3] = { occ_lo[0] - m, occ_lo[1] - m, occ_lo[2] - m },
                 grown_hi[3] = { occ_hi[0] + m, occ_hi[1] + m, occ_hi[2] + m },
                 shrunk_lo[3] = { occ_lo[0] + m, occ_lo[1] + m, occ_lo[2] + m },
                 shrunk_hi[3] = { occ_hi[0] - m, occ_hi[1] - m, occ_hi[2] - m };
    adv_image img;
    for (int control = 0; control < 2; control++) {
        render(&img, &s, &v,
               &(adv_projector_pass){ .projector = &p, .slide = f.white.id,
                                      .lighting = ADV_PROJECTOR_UNLIT, .leak = control == 1 });
        int blocked = 0, blocked_dark = 0, open = 0, open_lit = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                double d[3];
                pinhole_ray(&cam, (x + 0.5) / W, (y + 0.5) / H, d);
                double t = ray_plane(cam.c, d, (double[3]){ 0, 1, 0 }, 0.0);
                if (!isfinite(t) || ray_box(cam.c, d, grown_lo, grown_hi) < t)
                    continue; /* the camera sees the box (or its edge) here, not the floor */
                double xw[3] = { cam.c[0] + t * d[0], 0.0, cam.c[2] + t * d[2] };
                double to[3] = { pos[0] - xw[0], pos[1] - xw[1], pos[2] - xw[2] };
                float stq[3];
                if (!adv_projector_project(&p, (const float[3]){ (float)xw[0], 0.0f,
                                                                 (float)xw[2] },
                                           stq) ||
                    stq[0] < 0.02f || stq[0] > 0.98f || stq[1] < 0.02f || stq[1] > 0.98f)
                    continue; /* off the slide (or at its clamped edge) */
                float c = px(&img, x, y, 0);
                if (ray_box(xw, to, shrunk_lo, shrunk_hi) < 1.0) {
                    blocked++;
                    blocked_dark += c < 0.02f;
                } else if (!(ray_box(xw, to, grown_lo, grown_hi) < 1.0)) {
                    open++;
                    open_lit += c > 0.98f;
                }
            }
        print_message("%s: %d blocked floor pixels, %d dark; %d open, %d lit\n",
                      control ? "leak on (control)" : "occlusion", blocked, blocked_dark, open,
                      open_lit);
        assert_true(blocked > 500 && open > 3000);
        assert_int_equal(open_lit, open);
        if (control == 0)
            assert_int_equal(blocked_dark, blocked);
        else
            assert_int_equal(blocked_dark, 0);
        adv_image_deinit(&img);
    }
    adv_scene_gl_deinit(&s);
}

/* ---- a spotlight: LIT, its pattern, n.L and attenuation ------------------------------------ */

static void test_spotlight(void** st)
{
    (void)st;
    adv_scene_gl s;
    mat4 models[1];
    const double boxes[1][2][3] = { { { -5, -0.2, -5 }, { 5, 0, 5 } } };
    make_scene(&s, boxes, 1, 1, models);
    const double eye[3] = { 0.0, 6.0, 5.0 }, at[3] = { 0, 0, 0 };
    adv_scene_view v = make_view(eye, at, 50.0);
    const double pos[3] = { 0.5, 3.0, 0.0 }, look[3] = { -0.5, 0, -0.5 };
    adv_projector p = make_projector(pos, look, (double[3]){ 0, 1, 0 }, 70.0, 1.0);
    enum { N = 128 };
    static float pattern[N * N];
    adv_spot_pattern_desc sd = { .cutoff = 30.0f, .penumbra = 8.0f, .exponent = 4.0f };
    assert_int_equal(adv_projector_spot_pattern(pattern, N, &p, &sd), ADV_OK);
    adv_image pi = { .width = N, .height = N, .channels = 1, .type = ADV_PIXEL_F32,
                     .stride = N * sizeof(float), .pixels = pattern };
    adv_texture spot;
    assert_int_equal(adv_texture_init(&spot, &pi, NULL), ADV_OK);
    const float kc = 0.5f, kl = 0.1f, kq = 0.05f;
    adv_image img;
    render(&img, &s, &v,
           &(adv_projector_pass){ .projector = &p, .slide = spot.id,
                                  .color = { 0.9f, 0.9f, 0.9f }, .attenuation = { kc, kl, kq } });
    pinhole cam = pinhole_make(eye, at, (double[3]){ 0, 1, 0 }, 50.0, (double)W / H);
    double worst = 0.0;
    int n = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double d[3];
            pinhole_ray(&cam, (x + 0.5) / W, (y + 0.5) / H, d);
            double t = ray_plane(cam.c, d, (double[3]){ 0, 1, 0 }, 0.0);
            double xw[3] = { cam.c[0] + t * d[0], 0.0, cam.c[2] + t * d[2] };
            double l[3] = { pos[0] - xw[0], pos[1] - xw[1], pos[2] - xw[2] };
            double dist = sqrt(ref_dot(l, l));
            pinhole pr = pinhole_make(pos, look, (double[3]){ 0, 1, 0 }, 70.0, 1.0);
            double rel[3] = { -l[0] / dist, -l[1] / dist, -l[2] / dist };
            double angle = acos(ref_dot(rel, pr.fwd)) * 180.0 / M_PI;
            double u = fmin(1.0, fmax(0.0, (angle - 30.0) / (22.0 - 30.0)));
            double spot_v = pow(ref_dot(rel, pr.fwd), 4.0) * u * u * (3 - 2 * u);
            double want = 0.9 * spot_v * (l[1] / dist) / (kc + kl * dist + kq * dist * dist);
            want = fmin(want, 1.0);
            worst = fmax(worst, fabs(px(&img, x, y, 0) - want));
            n += spot_v > 0.5;
        }
    print_message("spotlight: %d pixels in the bright disc, worst error %.4f\n", n, worst);
    assert_true(n > 1000);
    assert_true(worst < 0.02); /* the pattern's 128 texels bilinearly, float lighting */
    adv_image_deinit(&img);
    adv_texture_deinit(&spot);
    adv_scene_gl_deinit(&s);
}

static void test_errors(void** st)
{
    (void)st;
    adv_scene_gl s;
    mat4 models[1];
    const double boxes[1][2][3] = { { { -1, -1, -1 }, { 1, 0, 1 } } };
    make_scene(&s, boxes, 1, 1, models);
    adv_scene_view v = make_view((double[3]){ 0, 3, 3 }, (double[3]){ 0, 0, 0 }, 50.0);
    adv_projector p = make_projector((double[3]){ 0, 3, 0 }, (double[3]){ 0, 0, 0 },
                                     (double[3]){ 0, 0, -1 }, 40, 1);
    adv_test_log_clear();
    adv_test_expect_invalid(adv_projector_gl_draw(&f.pg, &f.classic, &s, &v,
                                                  &(adv_projector_pass){ .projector = &p }),
                            "slide 0");
    adv_test_expect_invalid(
        adv_projector_gl_draw(&f.pg, &f.classic, &s, &v,
                              &(adv_projector_pass){ .projector = &p, .slide = f.white.id,
                                                     .color = { -1, 0, 0 } }),
        "non-negative");
    adv_projector_gl bad;
    assert_int_equal(adv_projector_gl_init(&bad, &(adv_projector_gl_desc){ .map_size = 3 }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_int_equal(bad.sampler, 0u);
    adv_projector_gl_deinit(&bad);
    adv_test_log_clear();
    adv_scene_gl_deinit(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_texel_lands_on_the_ray),
        cmocka_unit_test(test_nothing_behind_the_projector),
        cmocka_unit_test(test_occluder_blocks_the_light),
        cmocka_unit_test(test_spotlight),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
