/* 3D textures (course 5.16), the GL half:
 *   - carving: a cube [-1, 1]^3 drawn with solid wood through the classic pipeline's
 *     object-linear texgen; along its three visible edges, the pixels just either side of the
 *     edge (on two different faces, found by casting each pixel's ray at the analytic cube)
 *     show the same texel wherever the CPU says their 3D points lie in the same texel
 *     (GL_NEAREST, 16^3: exact equality), and every such pixel equals the CPU's trilinear
 *     lookup of the slices at its 3D point (GL_LINEAR, 64^3, within 3/255). Negative control:
 *     the usual 2D mapping (each face its own [0, 1]^2 texture coordinates) breaks at the
 *     edges;
 *   - a function of three variables (a point light's attenuated intensity) as a 17^3 R32F
 *     table, looked up per fragment on an oblique plane through it (so r falls between
 *     slices): within the trilinear interpolation bound of the analytic function (plus the
 *     filter's 8-bit weights), where GL_NEAREST is not;
 *   - the size limit: a 3D texture larger than the driver accepts is refused up front,
 *     naming the largest that fits. */
#include "advgl_test.h"

#include <advgl/classic.h>
#include <advgl/shapes_gl.h>
#include <advgl/solid_texture_gl.h>
#include <advgl/solids.h>
#include <advgl/texture_limits.h>

#include <cglm/cglm.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

enum { SIZE = 160 };

static adv_classic classic;
static adv_target target;
static adv_mesh cube_cpu;
static adv_gl_mesh cube, cube_2d;
static mat4 view, proj;

/* The box with per-face 2D texture coordinates: its own (u, v) axes mapped to [0, 1]. */
static adv_result init_cube_2d(void)
{
    float tc[24 * 2];
    for (size_t v = 0; v < cube_cpu.vertex_count; v++) {
        const float* n = &cube_cpu.normals[3 * v];
        const float* p = &cube_cpu.positions[3 * v];
        int a = fabsf(n[0]) > 0.5f ? 0 : fabsf(n[1]) > 0.5f ? 1 : 2;
        int u = (a + 1) % 3, w = (a + 2) % 3;
        if (n[a] < 0)
            u = (a + 2) % 3, w = (a + 1) % 3;
        tc[2 * v] = 0.5f * p[u] + 0.5f, tc[2 * v + 1] = 0.5f * p[w] + 0.5f;
    }
    return adv_gl_mesh_init(&cube_2d, &(adv_gl_mesh_desc){ .positions = cube_cpu.positions,
                                                           .normals = cube_cpu.normals,
                                                           .texcoords = tc,
                                                           .vertex_count = 24,
                                                           .indices = cube_cpu.indices,
                                                           .index_count = 36 });
}

static int setup(void** state)
{
    if (adv_test_gl_setup(state) != 0)
        return -1;
    adv_result r = adv_classic_init(&classic);
    if (r == ADV_OK)
        r = adv_target_init(&target, &(adv_target_desc){ .width = SIZE, .height = SIZE });
    if (r == ADV_OK)
        r = adv_solid_box(&cube_cpu, NULL);
    if (r == ADV_OK)
        r = adv_gl_mesh_init_from_mesh(&cube, &cube_cpu, NULL);
    if (r == ADV_OK)
        r = init_cube_2d();
    glm_lookat((vec3){ 2.9f, 2.3f, 3.4f }, (vec3){ 0, 0, 0 }, (vec3){ 0, 1, 0 }, view);
    glm_perspective(glm_rad(38.0f), 1.0f, 1.0f, 20.0f, proj);
    return r == ADV_OK ? 0 : -1;
}

static int teardown(void** state)
{
    adv_gl_mesh_deinit(&cube);
    adv_gl_mesh_deinit(&cube_2d);
    adv_mesh_deinit(&cube_cpu);
    adv_target_deinit(&target);
    adv_classic_deinit(&classic);
    return adv_test_gl_teardown(state);
}

/* Draw `mesh` (carved by `tex` when carve, else its own 2D texcoords into slice r = 0) unlit
 * with GL_REPLACE and read the picture (top row first). */
static void render_cube(adv_image* out, const adv_texture* tex, const adv_gl_mesh* mesh,
                        bool carve)
{
    adv_classic_state st;
    adv_classic_state_default(&st);
    glm_mat4_copy(view, st.modelview);
    glm_mat4_copy(proj, st.projection);
    st.texenv = ADV_TEXENV_REPLACE;
    if (carve) {
        adv_solid_carve(&st, tex->id, (float[3]){ -1, -1, -1 }, (float[3]){ 1, 1, 1 });
    } else {
        st.texture_target = ADV_TEXTURE_3D, st.texture = tex->id;
        st.texture_base = ADV_TEXTURE_BASE_RGB;
    }
    adv_target_bind(&target);
    glClearColor(0, 0, 1, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    assert_int_equal(adv_classic_draw(&classic, &st, mesh), ADV_OK);
    glDisable(GL_DEPTH_TEST);
    assert_int_equal(adv_target_read(&target, out, ADV_PIXEL_U8), ADV_OK);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "solid texture");
}

/* ---- the analytic cube ---------------------------------------------------------------------- */

static void to_window(const double p[3], double win[2])
{
    mat4 vp;
    glm_mat4_mul(proj, view, vp);
    double c[4];
    for (int r = 0; r < 4; r++)
        c[r] = vp[0][r] * p[0] + vp[1][r] * p[1] + vp[2][r] * p[2] + vp[3][r];
    win[0] = (c[0] / c[3] * 0.5 + 0.5) * SIZE;
    win[1] = (c[1] / c[3] * 0.5 + 0.5) * SIZE;
}

/* The cube's face (0..2: the +x, +y, +z faces; -1: none of them) hit by the ray through the
 * centre of pixel (x, y) (window coordinates, y up), and the point. */
static int cast(int x, int y, double hit[3])
{
    mat4 vp, inv;
    glm_mat4_mul(proj, view, vp);
    glm_mat4_inv(vp, inv);
    double ndc[2] = { (x + 0.5) / SIZE * 2 - 1, (y + 0.5) / SIZE * 2 - 1 }, e[2][3];
    for (int k = 0; k < 2; k++) {
        double c[4];
        const double z = k ? 1 : -1;
        for (int r = 0; r < 4; r++)
            c[r] = inv[0][r] * ndc[0] + inv[1][r] * ndc[1] + inv[2][r] * z + inv[3][r];
        for (int i = 0; i < 3; i++)
            e[k][i] = c[i] / c[3];
    }
    double best = INFINITY;
    int face = -1;
    for (int a = 0; a < 3; a++) {
        const double d = e[1][a] - e[0][a];
        if (fabs(d) < 1e-12)
            continue;
        const double t = (1 - e[0][a]) / d;
        double p[3];
        for (int i = 0; i < 3; i++)
            p[i] = e[0][i] + t * (e[1][i] - e[0][i]);
        bool inside = true;
        for (int i = 0; i < 3; i++)
            inside = inside && (i == a || fabs(p[i]) <= 1);
        if (inside && t > 0 && t < best)
            best = t, face = a, memcpy(hit, p, sizeof p);
    }
    return face;
}

/* The slices' texel holding object point p (n^3 texels over [-1, 1]^3); false within 0.02
 * texel of a texel boundary (where float rounding may pick either). */
static bool texel_of(const double p[3], int n, int idx[3])
{
    for (int a = 0; a < 3; a++) {
        const double s = (0.5 * p[a] + 0.5) * n;
        idx[a] = (int)floor(s);
        if (idx[a] >= n)
            idx[a] = n - 1;
        if (fabs(s - floor(s + 0.5)) < 0.02 && s > 0.02 && s < n - 0.02)
            return false;
    }
    return true;
}

static double trilinear(const adv_image* slices, int n, const double p[3], int c)
{
    double f[3];
    int i0[3];
    for (int a = 0; a < 3; a++) {
        double s = (0.5 * p[a] + 0.5) * n - 0.5;
        s = fmin(fmax(s, 0), n - 1);
        i0[a] = (int)floor(s);
        if (i0[a] >= n - 1)
            i0[a] = n - 2;
        f[a] = s - i0[a];
    }
    double v = 0;
    for (int k = 0; k < 8; k++) {
        const int i = i0[0] + (k & 1), j = i0[1] + ((k >> 1) & 1), l = i0[2] + (k >> 2);
        const double w = ((k & 1) ? f[0] : 1 - f[0]) * ((k & 2) ? f[1] : 1 - f[1]) *
                         ((k & 4) ? f[2] : 1 - f[2]);
        v += w * adv_image_get(&slices[l], (uint32_t)i, (uint32_t)j, (uint32_t)c);
    }
    return v;
}

/* One sample pair across an edge: window pixels and the ray-cast points. */
typedef struct pair {
    int px[2][2];
    double p[2][3];
} pair;

/* Pairs of pixels 1.5 px either side of the three edges through the corner (1, 1, 1), each on
 * a different one of the edge's two faces. */
static int edge_pairs(pair* out, int capacity)
{
    static const double ends[3][3] = { { -1, 1, 1 }, { 1, -1, 1 }, { 1, 1, -1 } };
    int n = 0;
    for (int e = 0; e < 3; e++)
        for (int k = 1; k < 100; k++) {
            const double t = 0.1 + 0.8 * k / 100.0;
            double p[3], q[3], a[2], b[2];
            for (int i = 0; i < 3; i++)
                p[i] = ends[e][i] + t * (1 - ends[e][i]), q[i] = 1;
            to_window(p, a);
            to_window(q, b);
            double dx = b[0] - a[0], dy = b[1] - a[1], len = hypot(dx, dy);
            const double nx = -dy / len, ny = dx / len;
            pair pr;
            int faces[2];
            for (int s = 0; s < 2; s++) {
                const double sg = s ? 1.5 : -1.5;
                pr.px[s][0] = (int)floor(a[0] + sg * nx);
                pr.px[s][1] = (int)floor(a[1] + sg * ny);
                faces[s] = cast(pr.px[s][0], pr.px[s][1], pr.p[s]);
            }
            if (faces[0] < 0 || faces[1] < 0 || faces[0] == faces[1] || faces[0] == e ||
                faces[1] == e || n == capacity)
                continue;
            out[n++] = pr;
        }
    return n;
}

/* Pixel (x, y) (window, y up) of a picture read top row first. */
static const uint8_t* pixel(const adv_image* img, int x, int y)
{
    return adv_image_row_u8(img, (uint32_t)(SIZE - 1 - y)) + 4 * x;
}

static void test_carved_cube_is_continuous(void** state)
{
    (void)state;
    enum { N = 16 };
    const adv_solid_desc wood = { .material = ADV_SOLID_WOOD, .size = N, .pith_x = 0.2,
                                  .pith_y = 0.3 };
    adv_texture tex;
    assert_int_equal(adv_solid_texture_init(&tex, &wood, &(adv_solid_texture_desc){
                                                             .nearest = true }),
                     ADV_OK);
    static pair pairs[300];
    const int count = edge_pairs(pairs, 300);
    adv_image carved = { 0 }, wrapped = { 0 };
    render_cube(&carved, &tex, &cube, true);
    render_cube(&wrapped, &tex, &cube_2d, false);
    int same_texel = 0, equal = 0, broken = 0;
    for (int i = 0; i < count; i++) {
        int t0[3], t1[3];
        const uint8_t* a = pixel(&carved, pairs[i].px[0][0], pairs[i].px[0][1]);
        const uint8_t* b = pixel(&carved, pairs[i].px[1][0], pairs[i].px[1][1]);
        if (texel_of(pairs[i].p[0], N, t0) && texel_of(pairs[i].p[1], N, t1) &&
            memcmp(t0, t1, sizeof t0) == 0) {
            same_texel++;
            equal += memcmp(a, b, 3) == 0;
        }
        const uint8_t* c = pixel(&wrapped, pairs[i].px[0][0], pairs[i].px[0][1]);
        const uint8_t* d = pixel(&wrapped, pairs[i].px[1][0], pairs[i].px[1][1]);
        int diff = 0;
        for (int ch = 0; ch < 3; ch++)
            diff = abs(c[ch] - d[ch]) > diff ? abs(c[ch] - d[ch]) : diff;
        broken += diff > 8;
    }
    printf("carved cube: %d pairs across the edges, %d in one texel, %d of them equal; the "
           "2D-wrapped cube differs by > 8/255 at %d pairs\n",
           count, same_texel, equal, broken);
    assert_true(count > 200);
    assert_true(same_texel > count / 3);
    assert_int_equal(equal, same_texel);
    assert_true(broken > count / 2); /* the negative control */
    adv_image_deinit(&carved);
    adv_image_deinit(&wrapped);
    adv_texture_deinit(&tex);
}

static void test_carved_cube_matches_the_solid(void** state)
{
    (void)state;
    enum { N = 64 };
    const adv_solid_desc wood = { .material = ADV_SOLID_WOOD, .size = N, .pith_x = 0.2,
                                  .pith_y = 0.3 };
    adv_image slices[N];
    memset(slices, 0, sizeof slices);
    assert_int_equal(adv_solid_slices_build(slices, &wood), ADV_OK);
    adv_texture tex;
    assert_int_equal(adv_solid_texture_init(&tex, &wood, NULL), ADV_OK);
    static pair pairs[300];
    const int count = edge_pairs(pairs, 300);
    adv_image img = { 0 };
    render_cube(&img, &tex, &cube, true);
    double worst = 0, across = 0;
    for (int i = 0; i < count; i++) {
        for (int s = 0; s < 2; s++) {
            const uint8_t* px = pixel(&img, pairs[i].px[s][0], pairs[i].px[s][1]);
            for (int c = 0; c < 3; c++)
                worst = fmax(worst, fabs(px[c] / 255.0 - trilinear(slices, N, pairs[i].p[s], c)));
        }
        const uint8_t* a = pixel(&img, pairs[i].px[0][0], pairs[i].px[0][1]);
        const uint8_t* b = pixel(&img, pairs[i].px[1][0], pairs[i].px[1][1]);
        for (int c = 0; c < 3; c++)
            across = fmax(across, abs(a[c] - b[c]) / 255.0);
    }
    printf("carved cube (linear, 64^3): %d pairs; against the CPU lookup at the ray-cast "
           "point %.1f/255; largest step across an edge %.1f/255\n",
           count, worst * 255, across * 255);
    assert_true(worst <= 3 / 255.0);
    adv_image_slices_deinit(slices, N);
    adv_image_deinit(&img);
    adv_texture_deinit(&tex);
}

/* ---- a function of three variables --------------------------------------------------------- */

static double plane_z(double x, double y) { return 0.4 * x - 0.3 * y + 0.1; }

static void render_table(adv_image* out, const adv_texture* tex, const adv_table3_desc* table,
                         adv_target* t)
{
    const float pos[4][3] = { { -1, -1, (float)plane_z(-1, -1) },
                              { 1, -1, (float)plane_z(1, -1) },
                              { 1, 1, (float)plane_z(1, 1) },
                              { -1, 1, (float)plane_z(-1, 1) } };
    const uint32_t idx[6] = { 0, 1, 2, 0, 2, 3 };
    adv_gl_mesh quad;
    assert_int_equal(adv_gl_mesh_init(&quad, &(adv_gl_mesh_desc){ .positions = &pos[0][0],
                                                                  .vertex_count = 4,
                                                                  .indices = idx,
                                                                  .index_count = 6 }),
                     ADV_OK);
    adv_classic_state st;
    adv_classic_state_default(&st); /* identity matrices: NDC = object coordinates */
    st.texenv = ADV_TEXENV_REPLACE;
    adv_table3_carve(&st, tex->id, table);
    adv_target_bind(t);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    assert_int_equal(adv_classic_draw(&classic, &st, &quad), ADV_OK);
    assert_int_equal(adv_target_read(t, out, ADV_PIXEL_F32), ADV_OK);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    adv_gl_mesh_deinit(&quad);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "table");
}

static void test_table_lookup_matches_the_function(void** state)
{
    (void)state;
    adv_point_light light = { .position = { 0.3, 0.5, -0.2 }, .constant = 1, .quadratic = 2 };
    const adv_table3_desc table = { .size = { 17, 17, 17 }, .min = { -1, -1, -1 },
                                    .max = { 1, 1, 1 } };
    const double bound = adv_table3_error_bound(adv_point_light_intensity, &light, &table);
    /* the filter's 8-bit weights move the lookup by up to 1/512 texel per axis */
    double grad = 0;
    const double h = 2.0 / 16;
    for (int i = 0; i <= 40; i++)
        for (int j = 0; j <= 40; j++)
            for (int k = 0; k <= 40; k++) {
                double p[3] = { -1 + i / 20.0, -1 + j / 20.0, -1 + k / 20.0 }, g2 = 0;
                for (int a = 0; a < 3; a++) {
                    double q[3] = { p[0], p[1], p[2] };
                    q[a] += 1e-5;
                    double d = (adv_point_light_intensity(q[0], q[1], q[2], &light) -
                                adv_point_light_intensity(p[0], p[1], p[2], &light)) / 1e-5;
                    g2 += d * d;
                }
                grad = fmax(grad, sqrt(g2));
            }
    const double allowed = bound + grad * sqrt(3.0) * h / 512 + 1e-6;
    adv_target t;
    assert_int_equal(adv_target_init(&t, &(adv_target_desc){ .width = 128, .height = 128,
                                                             .color = ADV_COLOR_RGBA32F }),
                     ADV_OK);
    double err[2] = { 0, 0 };
    for (int f = 0; f < 2; f++) {
        adv_texture tex;
        assert_int_equal(adv_table3_texture_init(&tex, adv_point_light_intensity, &light, &table,
                                                 &(adv_solid_texture_desc){ .nearest = f == 1 }),
                         ADV_OK);
        adv_image img = { 0 };
        render_table(&img, &tex, &table, &t);
        for (int y = 0; y < 128; y++)
            for (int x = 0; x < 128; x++) {
                const double px = (x + 0.5) / 64 - 1, py = 1 - (y + 0.5) / 64; /* row 0: top */
                const double want = adv_point_light_intensity(px, py, plane_z(px, py), &light);
                err[f] = fmax(err[f], fabs(adv_image_get(&img, (uint32_t)x, (uint32_t)y, 0) - want));
            }
        adv_image_deinit(&img);
        adv_texture_deinit(&tex);
    }
    printf("17^3 table of a point light: trilinear error %.5f (bound %.5f + weights %.5f), "
           "nearest %.4f\n",
           err[0], bound, allowed - bound, err[1]);
    assert_true(err[0] <= allowed);
    assert_true(err[0] > 0.1 * bound); /* a real interpolation, not a lucky function */
    assert_true(err[1] > allowed);     /* the negative control */
    adv_target_deinit(&t);
}

/* ---- the size limit -------------------------------------------------------------------------- */

static void test_size_limit(void** state)
{
    (void)state;
    int largest = 0;
    assert_int_equal(adv_tex_largest_fit(GL_TEXTURE_3D, GL_RGB8, false, &largest), ADV_OK);
    printf("largest RGB8 3D texture: %d^3\n", largest);
    assert_true(largest >= 64);
    if (largest >= 1024)
        skip(); /* nothing the material's own limit (1024) allows is refused here */
    adv_test_log_capture();
    adv_texture tex;
    assert_int_equal(adv_solid_texture_init(&tex, &(adv_solid_desc){ .size = 1024 }, NULL),
                     ADV_ERR_LIMIT);
    assert_true(adv_test_log_contains("does not fit"));
    assert_int_equal(tex.id, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_carved_cube_is_continuous),
        cmocka_unit_test(test_carved_cube_matches_the_solid),
        cmocka_unit_test(test_table_lookup_matches_the_function),
        cmocka_unit_test(test_size_limit),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
