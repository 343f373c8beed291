/* gl.sphere_map (course 9.3.2): a cube map captured from a point inside a box whose colour
 * is a linear function of position, and the sphere map built from it on the GPU.
 *
 *   1. Every texel of the six captured faces is the box's colour where the ray through the
 *      texel centre leaves the box (within 1/255): GL's face orientations, the face cameras
 *      and the eye position are right.
 *   2. The Proof: for 10^4 eye-space directions R away from the rim, the built sphere map
 *      looked up bilinearly at R's sphere-map coordinates matches a direct bilinear lookup of
 *      the cube map in the world direction of R, within 2/255. Excluded: directions whose
 *      sphere-map coordinates lie at radius > 0.96 of the disc (R within 32.5 degrees of -z;
 *      the errors per band are printed). The reference is computed here in double from the
 *      faces read back: its own face table (read off OpenGL 3.3 table 3.21), its own
 *      sphere-map formula and its own view rotation from angles; none of it is the library's.
 *      Negative control: the map built for a view 5 degrees off fails by far.
 *   3. The CPU builder (adv_sphere_map_from_cube) of the same faces agrees with the GPU's.
 *   4. A sphere drawn with sphere-map texgen and the built map looks like the same sphere
 *      drawn with reflection-map texgen and the cube map (classic pipeline), inside its
 *      silhouette.
 *   5. A mirror ball drawn with a reflection vector per pixel (adv_envmap_gl_draw) from the
 *      cube map and from a sphere map made for the view matches the exact mirror ball; a
 *      sphere map made for another view is far off read in the current eye space, right
 *      through its own view away from its rim, and smeared near it (the view dependence).
 * And the errors: a callback's error stops the capture, bad sizes and textures are refused. */
#include "advgl_test.h"

#include <advgl/classic.h>
#include <advgl/shapes_gl.h>
#include <advgl/sphere_map_gl.h>
#include <advgl/texture.h>

#include "cube_reference.h"

#include <math.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

enum { FACE = 128, MAP = 256, DIRECTIONS = 10000, PICTURE = 160 };

#define HALF  2.0  /* the box spans [-2, 2]^3 */
#define RIM   0.96 /* directions beyond this radius of the disc are not compared */
#define YAW   0.6
#define PITCH (-0.35)
static const float eye[3] = { 0.3f, -0.2f, 0.1f };

/* The box's colour at p: linear in position, 0.1 .. 0.9. */
static void box_color(const double p[3], double c[4])
{
    for (int k = 0; k < 3; k++)
        c[k] = 0.5 + 0.2 * p[k];
    c[3] = 1.0;
}

/* ---- the scene: the box seen from inside, with its colours per vertex ---------------------- */

static const adv_shader_source box_vert = {
    "box.vert", "#version 330 core\n"
                "layout(location = 0) in vec3 position;\n"
                "layout(location = 3) in vec4 color;\n"
                "uniform mat4 u_mvp;\n"
                "out vec4 v_color;\n"
                "void main() { v_color = color; gl_Position = u_mvp * vec4(position, 1.0); }\n"
};
static const adv_shader_source box_frag = { "box.frag", "#version 330 core\n"
                                                        "in vec4 v_color;\n"
                                                        "out vec4 frag;\n"
                                                        "void main() { frag = v_color; }\n" };

static struct fixture {
    adv_program box_program;
    GLint u_mvp;
    adv_gl_mesh box;
    adv_cube_capture cube;
    adv_image faces[6]; /* read back, F32, GL texel order */
    int draws;          /* calls of the capture's callback */
    int fail_at;        /* the callback fails at this call (0: never) */
} fx;

static void make_box(void)
{
    float pos[8 * 3], col[8 * 4];
    for (int i = 0; i < 8; i++) {
        double p[3] = { i & 1 ? HALF : -HALF, i & 2 ? HALF : -HALF, i & 4 ? HALF : -HALF }, c[4];
        box_color(p, c);
        for (int k = 0; k < 3; k++)
            pos[i * 3 + k] = (float)p[k];
        for (int k = 0; k < 4; k++)
            col[i * 4 + k] = (float)c[k];
    }
    static const uint32_t quads[6][4] = { { 0, 2, 6, 4 }, { 1, 3, 7, 5 }, { 0, 1, 5, 4 },
                                          { 2, 3, 7, 6 }, { 0, 1, 3, 2 }, { 4, 5, 7, 6 } };
    uint32_t idx[36];
    for (int q = 0; q < 6; q++) {
        const uint32_t* v = quads[q];
        const uint32_t t[6] = { v[0], v[1], v[2], v[0], v[2], v[3] };
        memcpy(idx + q * 6, t, sizeof t);
    }
    assert_int_equal(adv_gl_mesh_init(&fx.box, &(adv_gl_mesh_desc){ .positions = pos,
                                                                    .colors = col,
                                                                    .vertex_count = 8,
                                                                    .indices = idx,
                                                                    .index_count = 36 }),
                     ADV_OK);
    assert_int_equal(
        adv_program_init(&fx.box_program, &(adv_program_desc){ .vs = &box_vert, .fs = &box_frag }),
        ADV_OK);
    fx.u_mvp = adv_program_uniform(&fx.box_program, "u_mvp");
}

static void mul4(float out[16], const float a[16], const float b[16])
{
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) {
            double s = 0.0;
            for (int k = 0; k < 4; k++)
                s += (double)a[k * 4 + r] * b[c * 4 + k];
            out[c * 4 + r] = (float)s;
        }
}

static adv_result draw_box(void* user, const float view[16], const float proj[16])
{
    (void)user;
    fx.draws++;
    if (fx.fail_at && fx.draws == fx.fail_at)
        return ADV_ERR_GL;
    float mvp[16];
    mul4(mvp, proj, view);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST); /* left on: the capture must give it back */
    glUseProgram(fx.box_program.id);
    glUniformMatrix4fv(fx.u_mvp, 1, GL_FALSE, mvp);
    adv_gl_mesh_draw(&fx.box);
    return ADV_OK;
}

/* ---- the reference: faces, directions, lookups ------------------------------------------- */

/* Face and (s, t) of direction d: the major axis, then sc and tc of table 3.21. */
static int face_of(const double d[3], double* s, double* t)
{
    double ax = fabs(d[0]), ay = fabs(d[1]), az = fabs(d[2]), sc, tc, ma;
    int f;
    if (ax >= ay && ax >= az) {
        ma = ax, f = d[0] > 0 ? 0 : 1;
        sc = d[0] > 0 ? -d[2] : d[2], tc = -d[1];
    } else if (ay >= az) {
        ma = ay, f = d[1] > 0 ? 2 : 3;
        sc = d[0], tc = d[1] > 0 ? d[2] : -d[2];
    } else {
        ma = az, f = d[2] > 0 ? 4 : 5;
        sc = d[2] > 0 ? d[0] : -d[0], tc = -d[1];
    }
    *s = (sc / ma + 1.0) / 2.0;
    *t = (tc / ma + 1.0) / 2.0;
    return f;
}

/* Bilinear lookup of an image at (s, t), rows taken as `row(j)` for t's texel j. */
static void bilinear(const adv_image* img, double s, double t, bool picture, double out[4])
{
    int n = (int)img->width;
    double u = s * n - 0.5, v = t * n - 0.5;
    int i0 = (int)floor(u), j0 = (int)floor(v);
    double a = u - i0, b = v - j0;
    for (int k = 0; k < 4; k++)
        out[k] = 0.0;
    for (int dj = 0; dj < 2; dj++)
        for (int di = 0; di < 2; di++) {
            int i = i0 + di < 0 ? 0 : i0 + di >= n ? n - 1 : i0 + di;
            int j = j0 + dj < 0 ? 0 : j0 + dj >= n ? n - 1 : j0 + dj;
            double w = (di ? a : 1.0 - a) * (dj ? b : 1.0 - b);
            uint32_t row = (uint32_t)(picture ? n - 1 - j : j);
            for (uint32_t k = 0; k < 4; k++)
                out[k] += w * adv_image_get(img, (uint32_t)i, row, k);
        }
}

/* The sphere-map coordinates of unit R, and their radius on the disc. */
static double sphere_coord(const double r[3], double* s, double* t)
{
    double m = 2.0 * sqrt(r[0] * r[0] + r[1] * r[1] + (r[2] + 1.0) * (r[2] + 1.0));
    *s = r[0] / m + 0.5;
    *t = r[1] / m + 0.5;
    return hypot(2.0 * *s - 1.0, 2.0 * *t - 1.0);
}

/* Direction i of n, spread evenly over the sphere (a Fibonacci lattice). */
static void direction(double r[3], int i, int n)
{
    double z = 1.0 - 2.0 * (i + 0.5) / n, phi = i * 2.39996322972865332, q = sqrt(1.0 - z * z);
    r[0] = q * cos(phi), r[1] = q * sin(phi), r[2] = z;
}

static void read_faces(void)
{
    glBindTexture(GL_TEXTURE_CUBE_MAP, fx.cube.color_tex);
    for (int f = 0; f < 6; f++) {
        assert_int_equal(adv_image_init(&fx.faces[f], FACE, FACE, 4, ADV_PIXEL_F32, NULL), ADV_OK);
        glGetTexImage(GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)f, 0, GL_RGBA, GL_FLOAT,
                      fx.faces[f].pixels);
    }
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
}

static int setup(void** state)
{
    adv_test_gl_setup(state);
    make_box();
    assert_int_equal(adv_cube_capture_init(&fx.cube, &(adv_cube_capture_desc){ .size = FACE }),
                     ADV_OK);
    GLint depth_test_before = 0;
    glGetIntegerv(GL_DEPTH_TEST, &depth_test_before);
    assert_int_equal(adv_cube_capture_render(&fx.cube, eye,
                                             &(adv_cube_render_desc){
                                                 .draw = draw_box, .znear = 0.05f, .zfar = 20.0f }),
                     ADV_OK);
    GLint depth_test_after = 1;
    glGetIntegerv(GL_DEPTH_TEST, &depth_test_after);
    assert_int_equal(fx.draws, 6);
    assert_int_equal(depth_test_after, depth_test_before); /* the callback's state came back */
    read_faces();
    adv_test_assert_no_gl_errors(adv_test_ctx(), "capture");
    return 0;
}

static int teardown(void** state)
{
    for (int f = 0; f < 6; f++)
        adv_image_deinit(&fx.faces[f]);
    adv_cube_capture_deinit(&fx.cube);
    adv_gl_mesh_deinit(&fx.box);
    adv_program_deinit(&fx.box_program);
    return adv_test_gl_teardown(state);
}

/* ---- 1. the faces ------------------------------------------------------------------------- */

static void test_faces_show_the_box(void** st)
{
    (void)st;
    double worst = 0.0;
    for (int f = 0; f < 6; f++)
        for (int j = 0; j < FACE; j++)
            for (int i = 0; i < FACE; i++) {
                double d[3], p[3], c[4], lambda = INFINITY;
                ref_face_point(d, f, 2.0 * (i + 0.5) / FACE - 1.0, 2.0 * (j + 0.5) / FACE - 1.0);
                for (int k = 0; k < 3; k++) /* where the ray from the eye leaves the box */
                    if (d[k] != 0.0)
                        lambda = fmin(lambda, ((d[k] > 0 ? HALF : -HALF) - eye[k]) / d[k]);
                for (int k = 0; k < 3; k++)
                    p[k] = eye[k] + lambda * d[k];
                box_color(p, c);
                for (uint32_t k = 0; k < 4; k++)
                    worst =
                        fmax(worst,
                             fabs(adv_image_get(&fx.faces[f], (uint32_t)i, (uint32_t)j, k) - c[k]));
            }
    print_message("captured faces vs the box: max error %.2f/255\n", worst * 255.0);
    assert_true(worst <= 1.0 / 255.0);
}

/* ---- 2. the sphere map against the cube ----------------------------------------------------- */

static void build_map(adv_image* out, const float view[16])
{
    adv_sphere_map_gl m = { 0 };
    assert_int_equal(adv_sphere_map_gl_init(&m, &(adv_sphere_map_gl_desc){ .size = MAP }), ADV_OK);
    assert_int_equal(adv_sphere_map_gl_build(&m, fx.cube.color_tex, view), ADV_OK);
    assert_int_equal(adv_target_read(&m.target, out, ADV_PIXEL_F32), ADV_OK);
    adv_sphere_map_gl_deinit(&m);
}

/* Largest difference, over the directions inside the band, between the map's lookup and the
 * cube's; per band of the disc's radius into bands[4] (< 0.9, < RIM, < 0.99, <= 1). */
static double compare(const adv_image* map, double bands[4], int* compared)
{
    double worst = 0.0;
    *compared = 0;
    for (int b = 0; b < 4; b++)
        bands[b] = 0.0;
    for (int i = 0; i < DIRECTIONS; i++) {
        double r[3], w[3], s, t, got[4], want[4], fs, ft;
        direction(r, i, DIRECTIONS);
        double radius = sphere_coord(r, &s, &t);
        bilinear(map, s, t, true, got);
        ref_eye_to_world(w, YAW, PITCH, r);
        int f = face_of(w, &fs, &ft);
        bilinear(&fx.faces[f], fs, ft, false, want);
        double e = 0.0;
        for (int k = 0; k < 4; k++)
            e = fmax(e, fabs(got[k] - want[k]));
        int b = radius < 0.9 ? 0 : radius < RIM ? 1 : radius < 0.99 ? 2 : 3;
        bands[b] = fmax(bands[b], e);
        if (radius <= RIM) {
            worst = fmax(worst, e);
            ++*compared;
        }
    }
    return worst;
}

static void test_sphere_map_matches_the_cube(void** st)
{
    (void)st;
    float view[16];
    ref_view(view, YAW, PITCH);
    adv_image map = { 0 };
    build_map(&map, view);
    double bands[4];
    int compared = 0;
    double worst = compare(&map, bands, &compared);
    print_message("sphere map vs cube over %d of %d directions (disc radius <= %.2f): max "
                  "%.2f/255; by radius: < 0.9 %.2f, < %.2f %.2f, < 0.99 %.2f, rim %.2f /255\n",
                  compared, DIRECTIONS, RIM, worst * 255, bands[0] * 255, RIM, bands[1] * 255,
                  bands[2] * 255, bands[3] * 255);
    assert_true(compared > 9000);
    assert_true(worst <= 2.0 / 255.0);
    adv_image_deinit(&map);

    /* Negative control: the map of a view turned 5 degrees further. */
    float off[16];
    ref_view(off, YAW + 5.0 * M_PI / 180.0, PITCH);
    build_map(&map, off);
    double off_worst = compare(&map, bands, &compared);
    print_message("negative control, view 5 degrees off: max %.2f/255\n", off_worst * 255);
    assert_true(off_worst > 5.0 / 255.0);
    adv_image_deinit(&map);
}

/* ---- 3. the CPU builder agrees ------------------------------------------------------------ */

static void test_cpu_builder_agrees(void** st)
{
    (void)st;
    float view[16];
    ref_view(view, YAW, PITCH);
    adv_image gpu = { 0 }, cpu = { 0 };
    build_map(&gpu, view);
    assert_int_equal(adv_sphere_map_from_cube(&cpu, fx.faces,
                                              &(adv_sphere_map_desc){ .size = MAP, .view = view }),
                     ADV_OK);
    adv_image_comparison cmp;
    assert_int_equal(adv_image_compare(&cmp, &gpu, &cpu, 2.0 / 255.0), ADV_OK);
    print_message("GPU vs CPU sphere map: max %.2f/255 at (%u, %u), %zu texel(s) over 2/255\n",
                  cmp.max_abs_diff * 255, cmp.max_x, cmp.max_y, cmp.over_tolerance);
    assert_int_equal(cmp.over_tolerance, 0);
    adv_image_deinit(&gpu);
    adv_image_deinit(&cpu);
}

/* ---- 4. drawn: sphere-map texgen against the cube map ------------------------------------- */

static void draw_ball(adv_classic* classic, adv_classic_state* s, const adv_gl_mesh* ball,
                      adv_target* out)
{
    adv_target_bind(out);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    assert_int_equal(adv_classic_draw(classic, s, ball), ADV_OK);
    glDisable(GL_DEPTH_TEST);
}

static void test_texgen_sphere_map_looks_like_the_cube(void** st)
{
    (void)st;
    /* The camera 4 units from a unit ball at the origin, turned as the view above. */
    float view[16];
    ref_view(view, YAW, PITCH);
    view[12] = 0.0f, view[13] = 0.0f, view[14] = -4.0f;
    adv_sphere_map_gl m = { 0 };
    assert_int_equal(adv_sphere_map_gl_init(&m, &(adv_sphere_map_gl_desc){ .size = MAP }), ADV_OK);
    assert_int_equal(adv_sphere_map_gl_build(&m, fx.cube.color_tex, view), ADV_OK);
    adv_gl_mesh ball = { 0 };
    assert_int_equal(adv_gl_mesh_init_sphere(
                         &ball, &(adv_sphere_desc){ .radius = 1, .slices = 128, .stacks = 64 }),
                     ADV_OK);
    adv_target a = { 0 }, b = { 0 };
    assert_int_equal(adv_target_init(&a, &(adv_target_desc){ .width = PICTURE, .height = PICTURE }),
                     ADV_OK);
    assert_int_equal(adv_target_init(&b, &(adv_target_desc){ .width = PICTURE, .height = PICTURE }),
                     ADV_OK);
    adv_classic classic;
    adv_classic_init(&classic);
    adv_classic_state s;
    adv_classic_state_default(&s);
    memcpy(s.modelview, view, sizeof s.modelview);
    glm_perspective(glm_rad(30.0f), 1.0f, 1.0f, 10.0f, s.projection);
    s.texenv = ADV_TEXENV_REPLACE;
    /* sphere-map texgen and the sphere map */
    s.texture_target = ADV_TEXTURE_2D;
    s.texture = m.target.color_tex;
    s.texgen[0] = s.texgen[1] = ADV_TEXGEN_SPHERE_MAP;
    draw_ball(&classic, &s, &ball, &a);
    /* reflection-map texgen and the cube map, the texture matrix taking R to world space */
    s.texture_target = ADV_TEXTURE_CUBE;
    s.texture = fx.cube.color_tex;
    s.texgen[0] = s.texgen[1] = s.texgen[2] = ADV_TEXGEN_REFLECTION_MAP;
    adv_sphere_map_eye_to_world((float*)s.texture_matrix, view);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    draw_ball(&classic, &s, &ball, &b);
    glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    adv_image ia = { 0 }, ib = { 0 };
    assert_int_equal(adv_target_read(&a, &ia, ADV_PIXEL_F32), ADV_OK);
    assert_int_equal(adv_target_read(&b, &ib, ADV_PIXEL_F32), ADV_OK);
    /* Inside 0.8 of the ball's silhouette (radius on screen: 1 / tan 15 / sqrt(15) of the
     * half picture): the reflection vectors there stay off the sphere map's rim. */
    double radius_px = PICTURE / 2.0 / (tan(15.0 * M_PI / 180.0) * sqrt(15.0));
    double worst = 0.0;
    int pixels = 0;
    for (int y = 0; y < PICTURE; y++)
        for (int x = 0; x < PICTURE; x++) {
            double dx = x + 0.5 - PICTURE / 2.0, dy = y + 0.5 - PICTURE / 2.0;
            if (hypot(dx, dy) > 0.8 * radius_px)
                continue;
            pixels++;
            for (uint32_t k = 0; k < 3; k++)
                worst = fmax(worst, fabs(adv_image_get(&ia, (uint32_t)x, (uint32_t)y, k) -
                                         adv_image_get(&ib, (uint32_t)x, (uint32_t)y, k)));
        }
    print_message("ball, sphere-map texgen vs cube map: max %.2f/255 over %d pixels\n", worst * 255,
                  pixels);
    assert_true(pixels > 1500);
    assert_true(worst <= 3.0 / 255.0);
    /* and picture a against the exact mirror ball, per pixel, sharing no code with the
     * builder or texgen: the eye ray's hit on the ball, R reflected there, taken to world
     * space by the test's own rotation, looked up in the captured faces */
    double sum = 0.0, tan_half = tan(15.0 * M_PI / 180.0);
    int near_ok = 0, checked = 0;
    for (int y = 0; y < PICTURE; y++)
        for (int x = 0; x < PICTURE; x++) {
            double dx = x + 0.5 - PICTURE / 2.0, dy = y + 0.5 - PICTURE / 2.0;
            if (hypot(dx, dy) > 0.8 * radius_px)
                continue;
            double d[3] = { dx / (PICTURE / 2.0) * tan_half, -dy / (PICTURE / 2.0) * tan_half, -1 };
            double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            for (int k = 0; k < 3; k++)
                d[k] /= len;
            double half_b = -4.0 * d[2], c = 16.0 - 1.0; /* |t d - (0, 0, -4)|^2 = 1 */
            double t = half_b - sqrt(half_b * half_b - c);
            double n[3] = { t * d[0], t * d[1], t * d[2] + 4.0 }, r[3], w[3], want[4];
            double fs, ft;
            double dn = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
            for (int k = 0; k < 3; k++)
                r[k] = d[k] - 2.0 * dn * n[k];
            ref_eye_to_world(w, YAW, PITCH, r);
            int face = face_of(w, &fs, &ft);
            bilinear(&fx.faces[face], fs, ft, false, want);
            double e = 0.0;
            for (uint32_t k = 0; k < 3; k++)
                e = fmax(e, fabs(adv_image_get(&ia, (uint32_t)x, (uint32_t)y, k) - want[k]));
            sum += e;
            near_ok += e <= 8.0 / 255.0;
            checked++;
        }
    print_message("ball, sphere-map texgen vs the exact mirror ball: mean %.2f/255, %.1f%% within "
                  "8/255\n",
                  sum / checked * 255, 100.0 * near_ok / checked);
    assert_true(sum / checked <= 2.0 / 255.0);
    assert_true(near_ok >= checked * 99 / 100);
    adv_image_deinit(&ia);
    adv_image_deinit(&ib);
    adv_classic_deinit(&classic);
    adv_target_deinit(&a);
    adv_target_deinit(&b);
    adv_gl_mesh_deinit(&ball);
    adv_sphere_map_gl_deinit(&m);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "texgen");
}

/* ---- 5. the per-pixel mirror (adv_envmap_gl_draw) and the view dependence --------------- */

/* The exact mirror ball of radius 1 at the origin seen from 4 units along the view's +z:
 * pixel (x, y) (picture rows, top first) -> its world reflection vector w (false off the
 * ball's inner 0.9 of its silhouette). */
static bool mirror_ray(int x, int y, double w[3], double yaw, double pitch)
{
    double tan_half = tan(15.0 * M_PI / 180.0);
    double radius_px = PICTURE / 2.0 / (tan_half * sqrt(15.0));
    double dx = x + 0.5 - PICTURE / 2.0, dy = y + 0.5 - PICTURE / 2.0;
    if (hypot(dx, dy) > 0.9 * radius_px)
        return false;
    double d[3] = { dx / (PICTURE / 2.0) * tan_half, -dy / (PICTURE / 2.0) * tan_half, -1 };
    double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int k = 0; k < 3; k++)
        d[k] /= len;
    double half_b = -4.0 * d[2], c = 16.0 - 1.0;
    double t = half_b - sqrt(half_b * half_b - c);
    double n[3] = { t * d[0], t * d[1], t * d[2] + 4.0 }, r[3];
    double dn = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
    for (int k = 0; k < 3; k++)
        r[k] = d[k] - 2.0 * dn * n[k];
    ref_eye_to_world(w, yaw, pitch, r);
    return true;
}

/* e = world w in the eye space of ref_view(yaw, pitch): Rx(pitch) Ry(yaw) w. */
static void world_to_eye(double e[3], double yaw, double pitch, const double w[3])
{
    double cp = cos(pitch), sp = sin(pitch), cy = cos(yaw), sy = sin(yaw);
    double a[3] = { cy * w[0] + sy * w[2], w[1], -sy * w[0] + cy * w[2] };
    e[0] = a[0], e[1] = cp * a[1] - sp * a[2], e[2] = sp * a[1] + cp * a[2];
}

/* Errors of picture img against the exact mirror: the mean, the share within 8/255, over the
 * pixels whose reflection vector lies at sphere-map disc radius <= rim in the eye space of
 * ref_view(map_yaw) (rim > 1: every pixel). */
static void mirror_errors(const adv_image* img, const adv_image* faces, double map_yaw,
                          double rim_lo, double rim, double* mean, double* within, int* count)
{
    double sum = 0.0;
    int ok = 0, n = 0;
    for (int y = 0; y < PICTURE; y++)
        for (int x = 0; x < PICTURE; x++) {
            double w[3], e[3], want[4], fs, ft;
            if (!mirror_ray(x, y, w, YAW, PITCH))
                continue;
            world_to_eye(e, map_yaw, PITCH, w);
            double h = sqrt(e[0] * e[0] + e[1] * e[1] + (e[2] + 1) * (e[2] + 1));
            double radius = h < 1e-9 ? 1.0 : hypot(e[0], e[1]) / h;
            if (radius < rim_lo || radius > rim)
                continue;
            int face = face_of(w, &fs, &ft);
            bilinear(&faces[face], fs, ft, false, want);
            double err = 0.0;
            for (uint32_t k = 0; k < 3; k++)
                err = fmax(err, fabs(adv_image_get(img, (uint32_t)x, (uint32_t)y, k) - want[k]));
            sum += err;
            ok += err <= 8.0 / 255.0;
            n++;
        }
    *mean = n ? sum / n : 0.0;
    *within = n ? (double)ok / n : 0.0;
    *count = n;
}

/* A mirror ball drawn with per-pixel reflection vectors against the exact mirror ball, in an
 * environment with detail: the cube map, and a sphere map made for the view, within 2/255 on
 * average and 99% of pixels within 8/255 (inner 0.9 of the silhouette; measured 1.5/255 and
 * 100%). A sphere map made for a view 115 degrees round (YAW + 2 rad): read in the current
 * eye space (texgen's way) it is far off (negative control, about 148/255); read through its
 * own view it is as right as the fresh map wherever the reflection vectors stay at disc
 * radius <= 0.9 of that map, and blurred where they reach its rim (> 0.97: mean > 4/255,
 * fewer than 95% within 8/255; measured 5.4/255 and 82%): the view dependence. */
static void test_mirror_per_pixel(void** st)
{
    (void)st;
    /* An environment with detail (the box's linear colours survive any resampling): waves
     * of a few cycles per face, made on the CPU as six F32 faces and uploaded as a cube. */
    enum { N = 128 };
    adv_image waves[6];
    for (int f = 0; f < 6; f++) {
        assert_int_equal(adv_image_init(&waves[f], N, N, 4, ADV_PIXEL_F32, NULL), ADV_OK);
        for (uint32_t y = 0; y < N; y++)
            for (uint32_t x = 0; x < N; x++) {
                double p[3];
                ref_face_point(p, f, 2.0 * (x + 0.5) / N - 1.0, 2.0 * (y + 0.5) / N - 1.0);
                double l = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
                for (uint32_t k = 0; k < 3; k++)
                    adv_image_set(&waves[f], x, y, k,
                                  (float)(0.5 + 0.45 * sin(9.0 * p[k] / l + 2.0 * p[(k + 1) % 3] / l)));
                adv_image_set(&waves[f], x, y, 3, 1.0f);
            }
    }
    adv_texture cube = { 0 };
    assert_int_equal(adv_texture_init(&cube, waves, &(adv_texture_desc){
                                                         .target = GL_TEXTURE_CUBE_MAP,
                                                         .layer_count = 6 }),
                     ADV_OK);
    float view[16], old_view[16], proj[16];
    ref_view(view, YAW, PITCH);
    ref_view(old_view, YAW + 2.0, PITCH);
    view[12] = view[13] = 0.0f, view[14] = -4.0f;
    old_view[12] = old_view[13] = 0.0f, old_view[14] = -4.0f;
    glm_perspective(glm_rad(30.0f), 1.0f, 1.0f, 10.0f, (vec4*)proj);
    adv_sphere_map_gl now = { 0 }, old = { 0 };
    assert_int_equal(adv_sphere_map_gl_init(&now, &(adv_sphere_map_gl_desc){ .size = MAP }),
                     ADV_OK);
    assert_int_equal(adv_sphere_map_gl_init(&old, &(adv_sphere_map_gl_desc){ .size = MAP }),
                     ADV_OK);
    assert_int_equal(adv_sphere_map_gl_build(&now, cube.id, view), ADV_OK);
    assert_int_equal(adv_sphere_map_gl_build(&old, cube.id, old_view), ADV_OK);
    adv_gl_mesh ball = { 0 };
    assert_int_equal(adv_gl_mesh_init_sphere(
                         &ball, &(adv_sphere_desc){ .radius = 1, .slices = 64, .stacks = 32 }),
                     ADV_OK);
    adv_target t = { 0 };
    assert_int_equal(adv_target_init(&t, &(adv_target_desc){ .width = PICTURE, .height = PICTURE,
                                                             .color = ADV_COLOR_RGBA32F }),
                     ADV_OK);
    adv_envmap_gl mirror;
    assert_int_equal(adv_envmap_gl_init(&mirror), ADV_OK);
    const struct {
        const char* name;
        adv_envmap_draw_desc d;
        double map_yaw, rim_lo, rim;
    } cases[] = {
        { "cube map", { .kind = ADV_ENVMAP_CUBE, .texture = cube.id }, YAW, 0.0, 2.0 },
        { "sphere map for this view", { .kind = ADV_ENVMAP_SPHERE, .texture = now.target.color_tex },
          YAW, 0.0, 2.0 },
        { "stale sphere map, eye space (control)",
          { .kind = ADV_ENVMAP_SPHERE, .texture = old.target.color_tex }, YAW, 0.0, 2.0 },
        { "stale sphere map, its own view, radius <= 0.9",
          { .kind = ADV_ENVMAP_SPHERE, .texture = old.target.color_tex, .map_view = old_view },
          YAW + 2.0, 0.0, 0.9 },
        { "stale sphere map, its own view, radius > 0.97 (its rim)",
          { .kind = ADV_ENVMAP_SPHERE, .texture = old.target.color_tex, .map_view = old_view },
          YAW + 2.0, 0.97, 2.0 },
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        adv_target_bind(&t);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        assert_int_equal(adv_envmap_gl_draw(&mirror, &ball, NULL, view, proj, &cases[i].d), ADV_OK);
        glDisable(GL_DEPTH_TEST);
        adv_image img = { 0 };
        assert_int_equal(adv_target_read(&t, &img, ADV_PIXEL_F32), ADV_OK);
        double mean, within;
        int n;
        mirror_errors(&img, waves, cases[i].map_yaw, cases[i].rim_lo, cases[i].rim, &mean, &within, &n);
        print_message("%s: %d pixels, mean %.2f/255, %.1f%% within 8/255\n", cases[i].name, n,
                      mean * 255, within * 100);
        assert_true(n > 1000);
        if (i == 2) {
            assert_true(mean > 20.0 / 255.0);
        } else if (i == 4) { /* the rim's smear is on the mirror */
            assert_true(mean > 4.0 / 255.0);
            assert_true(within < 0.95);
        } else {
            assert_true(mean <= 2.0 / 255.0);
            assert_true(within >= 0.99);
        }
        adv_image_deinit(&img);
    }
    adv_test_log_clear();
    assert_int_equal(adv_envmap_gl_draw(&mirror, &ball, NULL, view, proj,
                                        &(adv_envmap_draw_desc){ .texture = 987655 }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("987655"));
    adv_envmap_gl_deinit(&mirror);
    adv_envmap_gl_deinit(&mirror);
    adv_target_deinit(&t);
    adv_gl_mesh_deinit(&ball);
    adv_sphere_map_gl_deinit(&now);
    adv_sphere_map_gl_deinit(&old);
    adv_texture_deinit(&cube);
    for (int f = 0; f < 6; f++)
        adv_image_deinit(&waves[f]);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "mirror");
}

/* ---- errors ------------------------------------------------------------------------------- */

static void test_errors(void** st)
{
    (void)st;
    /* A callback's error stops the capture at that face. */
    fx.draws = 0;
    fx.fail_at = 3;
    assert_int_equal(
        adv_cube_capture_render(&fx.cube, eye, &(adv_cube_render_desc){ .draw = draw_box }),
        ADV_ERR_GL);
    assert_int_equal(fx.draws, 3);
    fx.fail_at = 0;
    adv_test_log_clear();
    assert_int_equal(adv_cube_capture_render(
                         &fx.cube, eye,
                         &(adv_cube_render_desc){ .draw = draw_box, .znear = 2.0f, .zfar = 1.0f }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("zfar 1: need > znear 2"));
    adv_cube_capture c = { 0 };
    assert_int_equal(adv_cube_capture_init(&c, &(adv_cube_capture_desc){ .size = -4 }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("size -4"));
    assert_int_equal(c.fbo, 0);
    adv_cube_capture_deinit(&c);
    adv_sphere_map_gl m = { 0 };
    assert_int_equal(adv_sphere_map_gl_init(&m, &(adv_sphere_map_gl_desc){ .size = 8 }), ADV_OK);
    assert_int_equal(adv_sphere_map_gl_build(&m, 987654, NULL), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("987654 is not a texture name"));
    adv_sphere_map_gl_deinit(&m);
    adv_sphere_map_gl_deinit(&m); /* twice: safe */
    adv_test_assert_no_gl_errors(adv_test_ctx(), "errors");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_faces_show_the_box),
        cmocka_unit_test(test_sphere_map_matches_the_cube),
        cmocka_unit_test(test_cpu_builder_agrees),
        cmocka_unit_test(test_texgen_sphere_map_looks_like_the_cube),
        cmocka_unit_test(test_mirror_per_pixel),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
