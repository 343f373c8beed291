/* advgl/billboard.h, the course's 5.7 Proof: for 1000 random eyes (views made by a look-at
 * computed here in double) the billboard's normal points at the eye (SPHERICAL) or at the
 * eye's projection onto the perpendicular plane through the centre (CYLINDRICAL) within 1e-5,
 * and it stays upright (CYLINDRICAL's up is the axis; SPHERICAL's right is perpendicular to
 * it and its up has a positive component along it); SCREEN's rotation undoes the view's. The
 * negative controls: the screen-aligned quad does not face the eye, and a spherical one
 * seen from above is not upright. The back-to-front order against a pairwise reference. */
#include "advgl_test.h"

#include <advgl/billboard.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

static uint32_t lcg(uint32_t* s) { return *s = *s * 1664525u + 1013904223u; }
static double rnd(uint32_t* s, double lo, double hi)
{
    return lo + (hi - lo) * (double)(lcg(s) >> 8) / 16777216.0;
}
static double dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void unit(double v[3])
{
    double l = sqrt(dot(v, v));
    v[0] /= l, v[1] /= l, v[2] /= l;
}
static void cross(double o[3], const double a[3], const double b[3])
{
    o[0] = a[1] * b[2] - a[2] * b[1], o[1] = a[2] * b[0] - a[0] * b[2], o[2] = a[0] * b[1] - a[1] * b[0];
}

/* gluLookAt's matrix, column-major. */
static void look_at(float m[16], const double eye[3], const double at[3], const double up[3])
{
    double f[3] = { at[0] - eye[0], at[1] - eye[1], at[2] - eye[2] }, s[3], u[3];
    unit(f);
    cross(s, f, up);
    unit(s);
    cross(u, s, f);
    memset(m, 0, 16 * sizeof *m);
    for (int i = 0; i < 3; i++) {
        m[4 * i] = (float)s[i], m[4 * i + 1] = (float)u[i], m[4 * i + 2] = (float)-f[i];
    }
    m[12] = (float)-dot(s, eye), m[13] = (float)-dot(u, eye), m[14] = (float)dot(f, eye);
    m[15] = 1;
}

static void column(double o[3], const float m[16], int c)
{
    o[0] = m[4 * c], o[1] = m[4 * c + 1], o[2] = m[4 * c + 2];
}
static double distance(const double a[3], const double b[3])
{
    return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/* One random view and billboard: the eye anywhere in a 40-unit box (often above or below
 * the centre), looking at a random point; the centre at least 1 unit from the eye. */
typedef struct scene {
    double eye[3], center[3], axis[3];
    float view[16], centerf[3];
} scene;

static void random_scene(scene* s, uint32_t* seed)
{
    do {
        for (int i = 0; i < 3; i++) {
            s->eye[i] = rnd(seed, -20, 20);
            s->centerf[i] = (float)rnd(seed, -10, 10);
            s->center[i] = s->centerf[i];
            s->axis[i] = rnd(seed, -1, 1);
        }
    } while (distance(s->eye, s->center) < 1.0 || dot(s->axis, s->axis) < 0.01);
    unit(s->axis);
    double at[3] = { rnd(seed, -5, 5), rnd(seed, -5, 5), rnd(seed, -5, 5) };
    double up[3] = { rnd(seed, -0.3, 0.3), 1, rnd(seed, -0.3, 0.3) }; /* a little roll */
    look_at(s->view, s->eye, at, up);
}

/* The frame is orthonormal and right-handed (right x up = n) within tol. */
static void assert_frame(const float m[16], double w, double h)
{
    double r[3], u[3], n[3], c[3];
    column(r, m, 0), column(u, m, 1), column(n, m, 2);
    for (int i = 0; i < 3; i++)
        r[i] /= w, u[i] /= h;
    assert_true(fabs(dot(r, r) - 1) < 1e-5 && fabs(dot(u, u) - 1) < 1e-5 && fabs(dot(n, n) - 1) < 1e-5);
    assert_true(fabs(dot(r, u)) < 1e-5 && fabs(dot(r, n)) < 1e-5 && fabs(dot(u, n)) < 1e-5);
    cross(c, r, u);
    assert_true(distance(c, n) < 1e-5);
}

static void test_thousand_eyes(void** st)
{
    (void)st;
    uint32_t seed = 5;
    double worst_sph = 0, worst_cyl = 0, worst_cyl_up = 0, worst_sph_right = 0;
    double control_screen = 0, control_upright = 1;
    for (int k = 0; k < 1000; k++) {
        scene s;
        random_scene(&s, &seed);
        adv_billboard_desc desc = { .axis = { (float)s.axis[0], (float)s.axis[1], (float)s.axis[2] },
                                    .width = 2, .height = 3 };
        float m[16];
        double n[3], u[3], r[3], to_eye[3];
        for (int i = 0; i < 3; i++)
            to_eye[i] = s.eye[i] - s.center[i];

        desc.kind = ADV_BILLBOARD_SPHERICAL;
        adv_billboard_matrix(m, s.view, s.centerf, &desc);
        assert_frame(m, 2, 3);
        double ref[3] = { to_eye[0], to_eye[1], to_eye[2] };
        unit(ref);
        column(n, m, 2), column(u, m, 1), column(r, m, 0);
        worst_sph = fmax(worst_sph, distance(n, ref));
        worst_sph_right = fmax(worst_sph_right, fabs(dot(r, s.axis)) / 2);
        assert_true(dot(u, s.axis) > 0); /* upright: the top towards the axis */
        /* the quad's centre is the billboard's centre */
        for (int i = 0; i < 3; i++)
            assert_true(fabs(m[12 + i] + 0.5 * m[i] + 0.5 * m[4 + i] - s.center[i]) < 1e-5);

        desc.kind = ADV_BILLBOARD_CYLINDRICAL;
        adv_billboard_matrix(m, s.view, s.centerf, &desc);
        assert_frame(m, 2, 3);
        double along = dot(to_eye, s.axis);
        double proj[3] = { to_eye[0] - along * s.axis[0], to_eye[1] - along * s.axis[1],
                           to_eye[2] - along * s.axis[2] };
        unit(proj);
        column(n, m, 2), column(u, m, 1);
        for (int i = 0; i < 3; i++)
            u[i] /= 3;
        worst_cyl = fmax(worst_cyl, distance(n, proj));
        worst_cyl_up = fmax(worst_cyl_up, distance(u, s.axis));

        /* negative controls: the screen-aligned quad faces the view direction, not the eye;
         * the spherical one tilts when the eye is well above or below the centre */
        desc.kind = ADV_BILLBOARD_SCREEN;
        adv_billboard_matrix(m, s.view, s.centerf, &desc);
        column(n, m, 2);
        control_screen = fmax(control_screen, distance(n, ref));
        desc.kind = ADV_BILLBOARD_SPHERICAL;
        adv_billboard_matrix(m, s.view, s.centerf, &desc);
        column(u, m, 1);
        control_upright = fmin(control_upright, dot(u, s.axis) / 3);
    }
    print_message("1000 eyes: spherical normal %.2g, right.axis %.2g; cylindrical normal %.2g, "
                  "up %.2g; controls: screen normal %.2f, spherical up.axis down to %.2f\n",
                  worst_sph, worst_sph_right, worst_cyl, worst_cyl_up, control_screen,
                  control_upright);
    assert_true(worst_sph < 1e-5 && worst_sph_right < 1e-5);
    assert_true(worst_cyl < 1e-5 && worst_cyl_up < 1e-6);
    assert_true(control_screen > 0.5);
    assert_true(control_upright < 0.5);
}

/* SCREEN: view * model has the identity rotation (times the size), whatever the roll. */
static void test_screen_aligned(void** st)
{
    (void)st;
    uint32_t seed = 9;
    for (int k = 0; k < 200; k++) {
        scene s;
        random_scene(&s, &seed);
        float m[16];
        adv_billboard_matrix(m, s.view, s.centerf, &(adv_billboard_desc){ .width = 2, .height = 0.5f });
        for (int c = 0; c < 3; c++)
            for (int row = 0; row < 3; row++) {
                double v = 0;
                for (int i = 0; i < 3; i++)
                    v += (double)s.view[4 * i + row] * m[4 * c + i];
                double expect = row != c ? 0 : c == 0 ? 2 : c == 1 ? 0.5 : 1;
                assert_true(fabs(v - expect) < 1e-5);
            }
        float eye[3];
        adv_billboard_eye(eye, s.view);
        for (int i = 0; i < 3; i++)
            assert_true(fabs(eye[i] - s.eye[i]) < 1e-4);
    }
}

/* The pivot, and degenerate eyes still give frames. */
static void test_pivot_and_degenerate(void** st)
{
    (void)st;
    double eye[3] = { 0, 10, 0 }, at[3] = { 0, 0, 0 }, up[3] = { 0, 0, -1 };
    float view[16], m[16], center[3] = { 0, 0, 0 };
    look_at(view, eye, at, up); /* straight down the axis */
    for (int kind = 0; kind < ADV_BILLBOARD_KIND_COUNT; kind++) {
        adv_billboard_desc desc = { .kind = (adv_billboard_kind)kind, .height = 4,
                                    .pivot = ADV_BILLBOARD_PIVOT_BOTTOM };
        adv_billboard_matrix(m, view, center, &desc);
        assert_frame(m, 1, 4);
        for (int i = 0; i < 3; i++) /* the bottom middle (1/2, 0) at the centre */
            assert_true(fabs(m[12 + i] + 0.5 * m[i]) < 1e-6);
        if (kind == ADV_BILLBOARD_CYLINDRICAL)
            assert_true(fabs(m[5] - 4) < 1e-6);
    }
}

static void test_back_to_front(void** st)
{
    (void)st;
    enum { N = 300 };
    uint32_t seed = 3;
    scene s;
    random_scene(&s, &seed);
    float centers[3 * N];
    for (int i = 0; i < 3 * N; i++)
        centers[i] = (float)rnd(&seed, -30, 30);
    memcpy(centers + 30, centers + 27, 3 * sizeof(float)); /* a tie: 9 before 10 */
    uint32_t order[N];
    adv_test_counting counting = { 0 };
    adv_allocator a = adv_test_counting_allocator(&counting);
    assert_int_equal(adv_billboard_sort(order, centers, N, s.view, &a), ADV_OK);
    assert_true(counting.allocs == 1 && counting.frees == 1);
    /* every index once, and each pair: the earlier one at least as far from the eye plane
     * (distance along the view direction, from the look-at's own axes, in double) */
    double f[3] = { -s.view[2], -s.view[6], -s.view[10] };
    bool seen[N] = { false };
    int pos9 = -1, pos10 = -1, inversions_unsorted = 0;
    for (int i = 0; i < N; i++) {
        assert_true(order[i] < N && !seen[order[i]]);
        seen[order[i]] = true;
        pos9 = order[i] == 9 ? i : pos9, pos10 = order[i] == 10 ? i : pos10;
    }
    for (int i = 0; i + 1 < N; i++) {
        double p[3], q[3];
        for (int k = 0; k < 3; k++)
            p[k] = centers[3 * order[i] + k] - s.eye[k], q[k] = centers[3 * order[i + 1] + k] - s.eye[k];
        assert_true(dot(p, f) >= dot(q, f) - 1e-4);
        for (int k = 0; k < 3; k++)
            p[k] = centers[3 * i + k] - s.eye[k], q[k] = centers[3 * (i + 1) + k] - s.eye[k];
        inversions_unsorted += dot(p, f) < dot(q, f) - 1e-4;
    }
    assert_true(pos9 < pos10);
    assert_true(inversions_unsorted > N / 4); /* the identity order would fail the check */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_thousand_eyes),
        cmocka_unit_test(test_screen_aligned),
        cmocka_unit_test(test_pivot_and_degenerate),
        cmocka_unit_test(test_back_to_front),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
