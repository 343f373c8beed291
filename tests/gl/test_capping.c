/* Capping clipped solids (course 3.5, advgl/capping.h): the cap of a sphere cut through its
 * centre covers the disc's projection (pixel centres whose line of sight meets the plane
 * inside the sphere, computed here in double precision) within 1%; a hollow ball gets a
 * ring, a torus cut through its axis two discs; no cap where the plane misses a solid or
 * nearer geometry hides it; overlapping solids and more solids than stencil bits; the GL
 * state contract and errors. Solids are drawn in flat colours (emission-only materials):
 * outside green, inside walls blue, caps red, a hollow ball's cavity yellow, on black. */
#include "classic_test.h"

#include <advgl/capping.h>
#include <advgl/shapes_gl.h>
#include <advgl/solids.h>

#include <stdio.h>

enum { SIZE = 256 };

static adv_capping capping;
static adv_target target;
static adv_gl_mesh sphere, torus;

static const float GREEN[3] = { 0, 1, 0 }, BLUE[3] = { 0, 0, 1 }, RED[3] = { 1, 0, 0 },
                   YELLOW[3] = { 1, 1, 0 };

/* A material that lights to exactly `rgb`: emission only (GL adds nothing else when the
 * ambient, diffuse and specular colours are black). */
static adv_material flat_material(const float rgb[3])
{
    adv_material m = { .diffuse = { 0, 0, 0, 1 },
                       .ambient = { 0, 0, 0, 1 },
                       .specular = { 0, 0, 0, 1 } };
    for (int k = 0; k < 3; k++)
        m.emission[k] = rgb[k];
    m.emission[3] = 1;
    return m;
}

static adv_material outside_mat, inside_mat, cap_mat, cavity_mat;

/* ---- the camera: eye at (0, 0, 4) looking down -z ------------------------------------------ */

static dmat4 view_matrix(void) { return dm_translate(0, 0, -4); }

static dmat4 proj_matrix(void) { return dm_frustum(-0.6, 0.6, -0.6, 0.6, 1.5, 10); }

/* The line of sight through window pixel (i, j)'s centre: its points on the near and far
 * planes. */
static void pixel_ray(int i, int j, double a[3], double b[3])
{
    dmat4 vp = dm_mul(proj_matrix(), view_matrix()), inv = dm_inverse(vp);
    double x = (i + 0.5) / (SIZE / 2.0) - 1.0, y = (j + 0.5) / (SIZE / 2.0) - 1.0;
    double n4[4] = { x, y, -1, 1 }, f4[4] = { x, y, 1, 1 }, ha[4], hb[4];
    dm_apply(&inv, n4, ha);
    dm_apply(&inv, f4, hb);
    for (int k = 0; k < 3; k++)
        a[k] = ha[k] / ha[3], b[k] = hb[k] / hb[3];
}

/* Where the line of sight of pixel (i, j) meets the plane (a, b, c, d) inside the view
 * volume; false when it does not. */
static bool plane_point(int i, int j, const double plane[4], double p[3])
{
    double a[3], b[3];
    pixel_ray(i, j, a, b);
    double fa = dot3(plane, a) + plane[3], fb = dot3(plane, b) + plane[3];
    if ((fa < 0) == (fb < 0))
        return false;
    double t = fa / (fa - fb);
    for (int k = 0; k < 3; k++)
        p[k] = a[k] + t * (b[k] - a[k]);
    return true;
}

/* Where the line of sight of pixel (i, j) first meets the unit sphere; false when it
 * misses it. */
static bool sphere_entry(int i, int j, double p[3])
{
    double a[3], b[3], dir[3];
    pixel_ray(i, j, a, b);
    for (int k = 0; k < 3; k++)
        dir[k] = b[k] - a[k];
    /* |a + t dir|^2 = 1: the smaller root. */
    double qa = dot3(dir, dir), qb = 2 * dot3(a, dir), qc = dot3(a, a) - 1;
    double disc = qb * qb - 4 * qa * qc;
    if (disc <= 0)
        return false;
    double t = (-qb - sqrt(disc)) / (2 * qa);
    for (int k = 0; k < 3; k++)
        p[k] = a[k] + t * dir[k];
    return true;
}

/* Window pixel of world point w. */
static void project(const double w[3], int* i, int* j)
{
    dmat4 vp = dm_mul(proj_matrix(), view_matrix());
    double h[4] = { w[0], w[1], w[2], 1 }, c[4];
    dm_apply(&vp, h, c);
    *i = (int)floor((c[0] / c[3] * 0.5 + 0.5) * SIZE);
    *j = (int)floor((c[1] / c[3] * 0.5 + 0.5) * SIZE);
}

static double dist3(const double a[3], const double b[3])
{
    double s = 0;
    for (int k = 0; k < 3; k++)
        s += (a[k] - b[k]) * (a[k] - b[k]);
    return sqrt(s);
}

/* ---- rendering ------------------------------------------------------------------------------- */

static adv_capping_solid solid(const adv_gl_mesh* mesh, dmat4 model, bool joins)
{
    adv_capping_solid s = {
        .mesh = mesh, .material = &outside_mat, .inner = &inside_mat, .joins_previous = joins
    };
    dm_to_mat4(&model, s.model);
    return s;
}

static adv_capping_desc scene(const adv_capping_solid* solids, size_t n, const double plane[4])
{
    adv_capping_desc d = { .solids = solids, .solid_count = n, .cap = &cap_mat };
    dmat4 v = view_matrix(), p = proj_matrix();
    dm_to_mat4(&v, d.view);
    dm_to_mat4(&p, d.proj);
    dm_float4(d.plane, plane);
    return d;
}

static void clear_target(void)
{
    adv_target_bind(&target);
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

static void read_target(adv_image* img)
{
    assert_int_equal(adv_target_read(&target, img, ADV_PIXEL_F32), ADV_OK);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

/* Clear, draw, read back. */
static void render(const adv_capping_desc* d, adv_image* img)
{
    clear_target();
    assert_int_equal(adv_capping_draw(&capping, d), ADV_OK);
    read_target(img);
}

static bool is_color(const adv_image* img, int i, int j, const float rgb[3])
{
    for (int k = 0; k < 3; k++)
        if (fabs(px(img, i, j, k) - rgb[k]) > 0.1)
            return false;
    return true;
}

static int count_color(const adv_image* img, const float rgb[3])
{
    int n = 0;
    for (int j = 0; j < SIZE; j++)
        for (int i = 0; i < SIZE; i++)
            n += is_color(img, i, j, rgb);
    return n;
}

/* Pixels where "is cap" differs from inside(P) for the plane point P of the pixel. */
typedef bool (*inside_fn)(const double p[3]);

typedef struct cap_compare {
    int expected, measured, mismatched;
} cap_compare;

static cap_compare compare_caps(const adv_image* img, const double plane[4], inside_fn inside)
{
    cap_compare c = { 0 };
    for (int j = 0; j < SIZE; j++)
        for (int i = 0; i < SIZE; i++) {
            double p[3];
            bool want = plane_point(i, j, plane, p) && inside(p);
            bool got = is_color(img, i, j, RED);
            c.expected += want;
            c.measured += got;
            c.mismatched += want != got;
        }
    return c;
}

static void assert_caps_match(const char* name, const adv_image* img, const cap_compare* c,
                              double area_tolerance, double mismatch_tolerance)
{
    double rel = fabs((double)c->measured - c->expected) / c->expected;
    printf("%s: cap %d pixels, expected %d (%.3f%%), %d pixels differ\n", name, c->measured,
           c->expected, 100.0 * rel, c->mismatched);
    if (rel > area_tolerance || c->mismatched > mismatch_tolerance * c->expected) {
        adv_test_save_failure(name, img, NULL, 0);
        fail_msg("%s: cap covers %d pixels, the plane section %d (%.2f%%, tolerance %.1f%%); "
                 "%d pixels differ",
                 name, c->measured, c->expected, 100.0 * rel, 100.0 * area_tolerance,
                 c->mismatched);
    }
}

/* ---- fixtures -------------------------------------------------------------------------------- */

static adv_result solid_mesh(adv_gl_mesh* m, adv_result built, adv_mesh* src)
{
    adv_result r = built == ADV_OK ? adv_gl_mesh_init_from_mesh(m, src, NULL) : built;
    adv_mesh_deinit(src);
    return r;
}

static int setup(void** state)
{
    if (classic_setup(state) != 0)
        return -1;
    outside_mat = flat_material(GREEN);
    inside_mat = flat_material(BLUE);
    cap_mat = flat_material(RED);
    cavity_mat = flat_material(YELLOW);
    adv_mesh m = { 0 };
    if (adv_capping_init(&capping) != ADV_OK ||
        adv_target_init(&target, &(adv_target_desc){ .width = SIZE, .height = SIZE }) != ADV_OK ||
        solid_mesh(&sphere, adv_solid_sphere(&m, 128, 64, NULL), &m) != ADV_OK ||
        solid_mesh(&torus, adv_solid_torus(&m, 1.0f, 0.4f, 128, 64, NULL), &m) != ADV_OK)
        return -1;
    return 0;
}

static int teardown(void** state)
{
    adv_gl_mesh_deinit(&sphere);
    adv_gl_mesh_deinit(&torus);
    adv_target_deinit(&target);
    adv_capping_deinit(&capping);
    return classic_teardown(state);
}

/* A plane through the origin with unit normal n (kept: n . x >= 0). */
static void plane_through_origin(double plane[4], double nx, double ny, double nz)
{
    double n[3] = { nx, ny, nz };
    normalize3(n);
    plane[0] = n[0], plane[1] = n[1], plane[2] = n[2], plane[3] = 0.0;
}

/* The eye (0, 0, 4) is on the removed side of this plane: the cut faces the camera at an
 * angle (35 degrees). */
static void tilted_plane(double plane[4])
{
    double a = 35.0 * PI / 180.0;
    plane_through_origin(plane, sin(a) * cos(0.5), sin(a) * sin(0.5), -cos(a));
}

static bool in_unit_disc(const double p[3]) { return sqrt(dot3(p, p)) < 1.0; }

/* ---- tests ----------------------------------------------------------------------------------- */

static void test_sphere_cap_is_the_disc(void** st)
{
    (void)st;
    double plane[4];
    tilted_plane(plane);
    adv_capping_solid s = solid(&sphere, dm_identity(), false);
    adv_capping_desc d = scene(&s, 1, plane);
    adv_image img = { 0 };
    render(&d, &img);
    cap_compare c = compare_caps(&img, plane, in_unit_disc);
    assert_true(c.expected > 10000); /* the disc is large on screen */
    assert_caps_match("capping-sphere", &img, &c, 0.01, 0.02);
    /* The cut is closed: no inside wall shows, and the kept half's outside does. */
    int inside = count_color(&img, BLUE), outside = count_color(&img, GREEN);
    printf("sphere: %d inside-wall pixels, %d outside pixels\n", inside, outside);
    assert_true(inside < c.expected / 200);
    assert_true(outside > 500);
    adv_image_deinit(&img);

    /* Again over the stencil the first draw left (the caller clears colour and depth only):
     * the draw clears its own bits, so the cap is the same. */
    adv_target_bind(&target);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    assert_int_equal(adv_capping_draw(&capping, &d), ADV_OK);
    read_target(&img);
    cap_compare again = compare_caps(&img, plane, in_unit_disc);
    assert_int_equal(again.measured, c.measured);
    adv_image_deinit(&img);

    /* Without caps the same pixels look into the hollow: the inside walls. */
    d.no_caps = true;
    render(&d, &img);
    assert_int_equal(count_color(&img, RED), 0);
    inside = count_color(&img, BLUE);
    assert_true(fabs((double)inside - c.expected) < 0.02 * c.expected);
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "sphere cap");
}

static bool in_ring(const double p[3])
{
    double r = sqrt(dot3(p, p));
    return r > 0.5 && r < 1.0;
}

static void test_shelled_ball_has_a_ring(void** st)
{
    (void)st;
    double plane[4];
    tilted_plane(plane);
    /* The inner shell is the plain sphere: its back faces are the cavity's walls, in their
     * own colour here. */
    adv_capping_solid s[2] = { solid(&sphere, dm_identity(), false),
                               solid(&sphere, dm_scale(0.5, 0.5, 0.5), true) };
    s[1].inner = &cavity_mat;
    adv_capping_desc d = scene(s, 2, plane);
    adv_image img = { 0 };
    render(&d, &img);
    cap_compare c = compare_caps(&img, plane, in_ring);
    assert_caps_match("capping-shell", &img, &c, 0.01, 0.03);
    /* The hole shows the cavity's far wall. */
    int i, j;
    project((double[3]){ 0, 0, 0 }, &i, &j);
    assert_true(is_color(&img, i, j, YELLOW));
    adv_image_deinit(&img);

    /* Each shell on its own bit is two solids: the inner ball gets a cap too, so the ring
     * becomes a full disc. */
    s[1].joins_previous = false;
    render(&d, &img);
    c = compare_caps(&img, plane, in_unit_disc);
    assert_caps_match("capping-shell-separate", &img, &c, 0.01, 0.03);
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "shell");
}

/* The torus (major 1, minor 0.4) with its axis along world x, cut by a plane through that
 * axis tilted 25 degrees towards the viewer: two discs of radius 0.4 around +-q, q the unit
 * vector of the plane perpendicular to the axis. */
static double torus_q[3];

static bool in_torus_section(const double p[3])
{
    double minus_q[3] = { -torus_q[0], -torus_q[1], -torus_q[2] };
    return dist3(p, torus_q) < 0.4 || dist3(p, minus_q) < 0.4;
}

static void test_torus_has_two_discs(void** st)
{
    (void)st;
    double a = 25.0 * PI / 180.0, plane[4];
    plane_through_origin(plane, 0, sin(a), -cos(a));
    torus_q[0] = 0, torus_q[1] = cos(a), torus_q[2] = sin(a);
    adv_capping_solid s = solid(&torus, dm_rotate(90, 0, 1, 0), false);
    adv_capping_desc d = scene(&s, 1, plane);
    adv_image img = { 0 };
    render(&d, &img);
    cap_compare c = compare_caps(&img, plane, in_torus_section);
    assert_true(c.expected > 3000);
    assert_caps_match("capping-torus", &img, &c, 0.02, 0.04);
    /* Two separate discs: capped at each centre, not between them (the torus's hole). */
    int i, j;
    project(torus_q, &i, &j);
    assert_true(is_color(&img, i, j, RED));
    project((double[3]){ -torus_q[0], -torus_q[1], -torus_q[2] }, &i, &j);
    assert_true(is_color(&img, i, j, RED));
    project((double[3]){ 0, 0, 0 }, &i, &j);
    assert_false(is_color(&img, i, j, RED));
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "torus");
}

/* Pixels whose line of sight enters the unit sphere where the plane keeps it (plane NULL:
 * the whole silhouette). */
static int sphere_pixels_kept(const double* plane)
{
    int n = 0;
    for (int j = 0; j < SIZE; j++)
        for (int i = 0; i < SIZE; i++) {
            double p[3];
            n += sphere_entry(i, j, p) && (!plane || dot3(plane, p) + plane[3] >= 0);
        }
    return n;
}

static void test_no_cap_where_the_plane_misses(void** st)
{
    (void)st;
    adv_capping_solid s = solid(&sphere, dm_identity(), false);
    int silhouette = sphere_pixels_kept(NULL);
    /* Planes in front of the sphere and behind it that keep all of it. */
    const double planes[2][4] = { { 0, 0, -1, 2.2 }, { 0, 0, 1, 2 } };
    for (int k = 0; k < 2; k++) {
        adv_capping_desc d = scene(&s, 1, planes[k]);
        adv_image img = { 0 };
        render(&d, &img);
        int green = count_color(&img, GREEN);
        printf("plane %d: %d cap pixels, %d outside pixels of %d\n", k, count_color(&img, RED),
               green, silhouette);
        assert_int_equal(count_color(&img, RED), 0);
        assert_true(fabs((double)green - silhouette) < 0.01 * silhouette);
        adv_image_deinit(&img);
    }
    /* A plane that removes all of it: nothing at all. */
    adv_capping_desc d = scene(&s, 1, (double[4]){ 0, 0, 1, -2 });
    adv_image img = { 0 };
    render(&d, &img);
    assert_true(adv_image_is_uniform(&img));
    assert_true(is_color(&img, SIZE / 2, SIZE / 2, (float[3]){ 0, 0, 0 }));
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "plane misses");
}

/* With the eye on the kept side the cap lies behind the kept half: hidden everywhere; what
 * shows is the kept half's outside. */
static void test_cap_hidden_behind_the_kept_half(void** st)
{
    (void)st;
    double plane[4];
    tilted_plane(plane);
    for (int k = 0; k < 3; k++)
        plane[k] = -plane[k];
    adv_capping_solid s = solid(&sphere, dm_identity(), false);
    adv_capping_desc d = scene(&s, 1, plane);
    adv_image img = { 0 };
    render(&d, &img);
    int green = count_color(&img, GREEN), kept = sphere_pixels_kept(plane);
    printf("kept half: %d outside pixels, expected %d\n", green, kept);
    assert_int_equal(count_color(&img, RED), 0);
    assert_int_equal(count_color(&img, BLUE), 0);
    assert_true(fabs((double)green - kept) < 0.01 * kept);
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "kept half");
}

/* A white square drawn first at z = 2 over the left half of the view hides the cap there;
 * the right half is capped as without it. */
static bool right_of_occluder(const double p[3])
{
    /* The occluder covers eye-ray directions with x < 0. */
    return in_unit_disc(p) && p[0] > 0.0;
}

static void test_cap_hidden_by_nearer_geometry(void** st)
{
    (void)st;
    double plane[4];
    tilted_plane(plane);
    clear_target();
    adv_classic_state cs;
    adv_classic_state_default(&cs);
    dmat4 p = proj_matrix(),
          mv = dm_mul(dm_mul(view_matrix(), dm_translate(-2, 0, 2)), dm_scale(2, 2, 1));
    dm_to_mat4(&p, cs.projection);
    dm_to_mat4(&mv, cs.modelview);
    adv_gl_mesh square = { 0 };
    assert_int_equal(adv_gl_mesh_init_square(&square, 1), ADV_OK);
    glEnable(GL_DEPTH_TEST);
    assert_int_equal(adv_classic_draw(&classic, &cs, &square), ADV_OK);
    glDisable(GL_DEPTH_TEST);
    adv_gl_mesh_deinit(&square);
    adv_capping_solid s = solid(&sphere, dm_identity(), false);
    adv_capping_desc d = scene(&s, 1, plane);
    assert_int_equal(adv_capping_draw(&capping, &d), ADV_OK);
    adv_image img = { 0 };
    read_target(&img);
    cap_compare c = compare_caps(&img, plane, right_of_occluder);
    assert_caps_match("capping-occluded", &img, &c, 0.01, 0.03);
    int i, j;
    project((double[3]){ -0.5, 0, 0 }, &i, &j);
    assert_true(is_color(&img, i, j, (float[3]){ 1, 1, 1 }));
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "occluded");
}

/* Two overlapping balls show the cap of their union (one shared parity bit would cancel in
 * the overlap); ten balls, more than the 8 stencil bits, are all capped. */
static void test_overlapping_and_many_solids(void** st)
{
    (void)st;
    double a = 20.0 * PI / 180.0, plane[4];
    plane_through_origin(plane, 0, -sin(a), -cos(a));
    const double q[3] = { 0, cos(a), -sin(a) }; /* in the plane, perpendicular to x */
    adv_capping_solid two[2] = {
        solid(&sphere, dm_mul(dm_translate(-0.3, 0, 0), dm_scale(0.6, 0.6, 0.6)), false),
        solid(&sphere, dm_mul(dm_translate(0.3, 0, 0), dm_scale(0.6, 0.6, 0.6)), false)
    };
    adv_capping_desc d = scene(two, 2, plane);
    adv_image img = { 0 };
    render(&d, &img);
    int i, j;
    for (int k = -1; k <= 1; k++) {
        project((double[3]){ 0.4 * k, 0, 0 }, &i, &j);
        assert_true(is_color(&img, i, j, RED));
    }
    adv_image_deinit(&img);

    adv_capping_solid ten[10];
    double centres[10][3];
    for (int k = 0; k < 10; k++) {
        double x = -1.2 + 0.6 * (k % 5), y = k < 5 ? -0.5 : 0.5;
        for (int c = 0; c < 3; c++)
            centres[k][c] = (c == 0 ? x : 0.0) + y * q[c];
        ten[k] = solid(&sphere,
                       dm_mul(dm_translate(centres[k][0], centres[k][1], centres[k][2]),
                              dm_scale(0.2, 0.2, 0.2)),
                       false);
    }
    d = scene(ten, 10, plane);
    render(&d, &img);
    for (int k = 0; k < 10; k++) {
        project(centres[k], &i, &j);
        if (!is_color(&img, i, j, RED)) {
            adv_test_save_failure("capping-ten", &img, NULL, 0);
            fail_msg("ball %d of 10 (at pixel %d, %d) has no cap", k, i, j);
        }
    }
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "many solids");
}

/* ---- the state contract --------------------------------------------------------------------- */

typedef struct gl_snapshot {
    GLint ints[20];
    GLboolean bools[16];
} gl_snapshot;

static gl_snapshot snapshot(void)
{
    static const GLenum int_names[] = {
        GL_CURRENT_PROGRAM,
        GL_VERTEX_ARRAY_BINDING,
        GL_ACTIVE_TEXTURE,
        GL_DEPTH_FUNC,
        GL_STENCIL_FUNC,
        GL_STENCIL_REF,
        GL_STENCIL_VALUE_MASK,
        GL_STENCIL_FAIL,
        GL_STENCIL_PASS_DEPTH_FAIL,
        GL_STENCIL_PASS_DEPTH_PASS,
        GL_STENCIL_WRITEMASK,
        GL_STENCIL_BACK_FUNC,
        GL_STENCIL_BACK_REF,
        GL_STENCIL_BACK_VALUE_MASK,
        GL_STENCIL_BACK_FAIL,
        GL_STENCIL_BACK_PASS_DEPTH_FAIL,
        GL_STENCIL_BACK_PASS_DEPTH_PASS,
        GL_STENCIL_BACK_WRITEMASK,
        GL_DRAW_FRAMEBUFFER_BINDING,
        GL_CULL_FACE_MODE,
    };
    gl_snapshot s;
    for (int i = 0; i < 20; i++)
        glGetIntegerv(int_names[i], &s.ints[i]);
    glGetBooleanv(GL_COLOR_WRITEMASK, &s.bools[0]);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &s.bools[4]);
    s.bools[5] = glIsEnabled(GL_DEPTH_TEST);
    s.bools[6] = glIsEnabled(GL_STENCIL_TEST);
    s.bools[7] = glIsEnabled(GL_CULL_FACE);
    for (int i = 0; i < 8; i++)
        s.bools[8 + i] = glIsEnabled((GLenum)(GL_CLIP_DISTANCE0 + i));
    return s;
}

static void test_state_restored(void** st)
{
    (void)st;
    clear_target();
    glClearStencil(0xF0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glClearStencil(0);
    /* Unusual values everywhere the contract says "restores". */
    GLuint vao = 0;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glActiveTexture(GL_TEXTURE3);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_TRUE);
    glEnable(GL_STENCIL_TEST);
    glStencilFuncSeparate(GL_FRONT, GL_GEQUAL, 3, 0x3Fu);
    glStencilFuncSeparate(GL_BACK, GL_LESS, 5, 0x1Fu);
    glStencilOpSeparate(GL_FRONT, GL_INCR, GL_DECR, GL_REPLACE);
    glStencilOpSeparate(GL_BACK, GL_ZERO, GL_INVERT, GL_INCR_WRAP);
    glStencilMaskSeparate(GL_FRONT, 0x0Fu);
    glStencilMaskSeparate(GL_BACK, 0x07u);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    glEnable(GL_CLIP_DISTANCE5);
    gl_snapshot before = snapshot();

    /* The stencil state above must not leak into the passes: the cap is still right. */
    double plane[4];
    tilted_plane(plane);
    adv_capping_solid s = solid(&sphere, dm_identity(), false);
    adv_capping_desc d = scene(&s, 1, plane);
    assert_int_equal(adv_capping_draw(&capping, &d), ADV_OK);
    gl_snapshot after = snapshot();
    for (int i = 0; i < 20; i++)
        if (before.ints[i] != after.ints[i])
            fail_msg("integer state %d: 0x%x before, 0x%x after", i, (unsigned)before.ints[i],
                     (unsigned)after.ints[i]);
    for (int i = 0; i < 16; i++)
        if (before.bools[i] != after.bools[i])
            fail_msg("boolean state %d: %d before, %d after", i, before.bools[i], after.bools[i]);
    assert_int_equal(glGetError(), GL_NO_ERROR);

    /* One solid uses stencil bit 0 only: the caller's other bits survive. */
    uint8_t* stencil = malloc(SIZE * SIZE);
    assert_non_null(stencil);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, SIZE, SIZE, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    int changed = 0, odd = 0;
    for (int k = 0; k < SIZE * SIZE; k++)
        changed += (stencil[k] & 0xFE) != 0xF0, odd += stencil[k] & 1;
    free(stencil);
    assert_int_equal(changed, 0);
    assert_true(odd > 10000); /* and bit 0 holds the disc's parity */

    glDisable(GL_CLIP_DISTANCE5);
    glCullFace(GL_BACK);
    glDisable(GL_CULL_FACE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilMask(0xFFu);
    glStencilFunc(GL_ALWAYS, 0, 0xFFu);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glDisable(GL_STENCIL_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
    glActiveTexture(GL_TEXTURE0);
    glBindVertexArray(0);
    glDeleteVertexArrays(1, &vao);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "state");
}

/* ---- errors ---------------------------------------------------------------------------------- */

static void expect_error(const adv_capping_desc* d, adv_result want, const char* message)
{
    adv_test_log_clear();
    assert_int_equal(adv_capping_draw(&capping, d), want);
    if (!adv_test_log_contains(message))
        fail_msg("expected a log message containing \"%s\"", message);
}

static void test_errors(void** st)
{
    (void)st;
    adv_capping_solid s = solid(&sphere, dm_identity(), false);
    clear_target();
    adv_capping_desc d = scene(&s, 1, (double[4]){ 0, 0, 0, 1 });
    expect_error(&d, ADV_ERR_INVALID_ARGUMENT, "zero or non-finite normal");
    d.plane[0] = NAN;
    expect_error(&d, ADV_ERR_INVALID_ARGUMENT, "zero or non-finite normal");
    adv_image img = { 0 };
    read_target(&img);
    assert_true(adv_image_is_uniform(&img)); /* nothing was drawn */
    adv_image_deinit(&img);

    /* A framebuffer with depth but no stencil: no caps possible; no_caps still draws. */
    GLuint fbo = 0, rb[2] = { 0 };
    glGenFramebuffers(1, &fbo);
    glGenRenderbuffers(2, rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 32, 32);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, 32, 32);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
    glViewport(0, 0, 32, 32);
    d = scene(&s, 1, (double[4]){ 0, 0, -1, 0 });
    expect_error(&d, ADV_ERR_INVALID_ARGUMENT, "has no stencil buffer");
    d.no_caps = true;
    assert_int_equal(adv_capping_draw(&capping, &d), ADV_OK);
    d.no_caps = false;

    /* No depth buffer at all. */
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, 0);
    expect_error(&d, ADV_ERR_INVALID_ARGUMENT, "has no depth buffer");
    /* Incomplete: no attachment at all. */
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, 0);
    expect_error(&d, ADV_ERR_GL, "GL_FRAMEBUFFER_INCOMPLETE");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
    glDeleteRenderbuffers(2, rb);
    adv_test_log_clear();
    adv_test_assert_no_gl_errors(adv_test_ctx(), "errors");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sphere_cap_is_the_disc),
        cmocka_unit_test(test_shelled_ball_has_a_ring),
        cmocka_unit_test(test_torus_has_two_discs),
        cmocka_unit_test(test_no_cap_where_the_plane_misses),
        cmocka_unit_test(test_cap_hidden_behind_the_kept_half),
        cmocka_unit_test(test_cap_hidden_by_nearer_geometry),
        cmocka_unit_test(test_overlapping_and_many_solids),
        cmocka_unit_test(test_state_restored),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests_name("capping", tests, setup, teardown);
}
