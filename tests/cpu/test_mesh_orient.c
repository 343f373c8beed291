/* Winding (course 3.3.1): closed meshes with random faces flipped come back exactly as built;
 * fully inverted ones come back outward, by either method; open ones (a hemisphere) by the
 * ray vote; a flat square is reported ambiguous; a Moebius strip non-orientable; an upturned
 * hat makes the course's farthest-vertex test and the robust one disagree; non-manifold edges
 * separate components. */
#include "advgl_test.h"

#include <advgl/mesh_orient.h>
#include <advgl/mesh_repair.h>
#include <advgl/shapes.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- building meshes -------------------------------------------------------------------- */

typedef struct builder {
    float* pos;
    uint32_t* idx;
    uint32_t* off;
    size_t nv, ni, nf, cap;
} builder;

static void b_init(builder* b, size_t cap)
{
    *b = (builder){ malloc(cap * 12), malloc(cap * 4 * 4), malloc((cap + 1) * 4), 0, 0, 0, cap };
    assert_non_null(b->pos);
    assert_non_null(b->idx);
    assert_non_null(b->off);
    b->off[0] = 0;
}

static uint32_t b_vertex(builder* b, double x, double y, double z)
{
    assert_true(b->nv < b->cap);
    b->pos[3 * b->nv] = (float)x, b->pos[3 * b->nv + 1] = (float)y,
               b->pos[3 * b->nv + 2] = (float)z;
    return (uint32_t)b->nv++;
}

static void b_face(builder* b, uint32_t n, const uint32_t* v)
{
    assert_true(b->nf < b->cap && b->ni + n <= 4 * b->cap);
    memcpy(b->idx + b->ni, v, n * 4);
    b->ni += n;
    b->off[++b->nf] = (uint32_t)b->ni;
}

static adv_mesh b_finish(builder* b)
{
    adv_mesh m;
    assert_int_equal(adv_mesh_init(&m, b->nv, 0, b->nf, b->ni, NULL), ADV_OK);
    memcpy(m.positions, b->pos, b->nv * 12);
    memcpy(m.indices, b->idx, b->ni * 4);
    memcpy(m.face_offsets, b->off, (b->nf + 1) * 4);
    free(b->pos), free(b->idx), free(b->off);
    return m;
}

/* A surface of revolution about y of the profile (r[i], y[i]), `slices` around, sharing its
 * vertices all round (no seam). Points with r = 0 are poles (fans). Faces are wound so that
 * the right of the profile's direction, in the (r, y) plane, is their front. */
static adv_mesh revolve(const double* r, const double* y, uint32_t count, uint32_t slices)
{
    builder b;
    b_init(&b, (size_t)count * slices * 2 + 8);
    uint32_t* first = malloc(count * 4);
    assert_non_null(first);
    for (uint32_t i = 0; i < count; i++) {
        first[i] = (uint32_t)b.nv;
        for (uint32_t j = 0; j < (r[i] == 0.0 ? 1u : slices); j++) {
            double a = 2.0 * M_PI * j / slices;
            b_vertex(&b, r[i] * cos(a), y[i], r[i] * sin(a));
        }
    }
    for (uint32_t i = 0; i + 1 < count; i++)
        for (uint32_t j = 0; j < slices; j++) {
            uint32_t k = (j + 1) % slices;
            uint32_t A = first[i] + (r[i] == 0.0 ? 0 : j), B = first[i] + (r[i] == 0.0 ? 0 : k);
            uint32_t D = first[i + 1] + (r[i + 1] == 0.0 ? 0 : j);
            uint32_t C = first[i + 1] + (r[i + 1] == 0.0 ? 0 : k);
            if (r[i] == 0.0)
                b_face(&b, 3, (uint32_t[]){ A, D, C });
            else if (r[i + 1] == 0.0)
                b_face(&b, 3, (uint32_t[]){ A, D, B });
            else
                b_face(&b, 4, (uint32_t[]){ A, D, C, B });
        }
    free(first);
    return b_finish(&b);
}

/* The upper unit hemisphere, open at the equator (a dome), wound outward. */
static adv_mesh hemisphere(void)
{
    double r[9], y[9];
    for (int i = 0; i < 9; i++) {
        double phi = M_PI / 2 * i / 8;
        r[i] = i == 8 ? 0.0 : cos(phi), y[i] = sin(phi);
    }
    return revolve(r, y, 9, 24);
}

/* A hat upside down: a deep cup (radius 1, depth 2, closed at the bottom, open at the top)
 * with a flat brim out to radius 1.6 at its rim. Wound with the cup's outside out, which puts
 * the brim's front underneath. */
static adv_mesh upturned_hat(void)
{
    const double r[] = { 0.0, 0.5, 1.0, 1.0, 1.0, 1.0, 1.0, 1.3, 1.6 };
    const double y[] = { -2.0, -2.0, -2.0, -1.5, -1.0, -0.5, 0.0, 0.0, 0.0 };
    return revolve(r, y, 9, 24);
}

static adv_mesh cube(double dx)
{
    static const uint32_t q[6][4] = { { 0, 4, 6, 2 }, { 1, 3, 7, 5 }, { 0, 1, 5, 4 },
                                      { 2, 6, 7, 3 }, { 0, 2, 3, 1 }, { 4, 5, 7, 6 } };
    builder b;
    b_init(&b, 16);
    for (uint32_t c = 0; c < 8; c++)
        b_vertex(&b, (c & 1) + dx, c >> 1 & 1, c >> 2 & 1);
    for (int f = 0; f < 6; f++)
        b_face(&b, 4, q[f]);
    return b_finish(&b);
}

/* n x n unit quads in the plane z = 0. */
static adv_mesh flat_square(uint32_t n)
{
    builder b;
    b_init(&b, (n + 1) * (n + 1) + n * n);
    for (uint32_t i = 0; i <= n; i++)
        for (uint32_t j = 0; j <= n; j++)
            b_vertex(&b, j, i, 0);
    for (uint32_t i = 0; i < n; i++)
        for (uint32_t j = 0; j < n; j++) {
            uint32_t a = i * (n + 1) + j;
            b_face(&b, 4, (uint32_t[]){ a, a + 1, a + n + 2, a + n + 1 });
        }
    return b_finish(&b);
}

/* A Moebius strip of n quads: the band's edge w = -1 meets w = +1 after one turn. */
static adv_mesh moebius(uint32_t n)
{
    builder b;
    b_init(&b, 3 * n);
    for (uint32_t i = 0; i < n; i++)
        for (int w = -1; w <= 1; w += 2) {
            double u = 2.0 * M_PI * i / n, s = 0.3 * w;
            b_vertex(&b, (1 + s * cos(u / 2)) * cos(u), (1 + s * cos(u / 2)) * sin(u),
                     s * sin(u / 2));
        }
    for (uint32_t i = 0; i < n; i++) {
        uint32_t a = 2 * i, c = 2 * ((i + 1) % n);
        uint32_t lo = i + 1 < n ? c : c + 1, hi = i + 1 < n ? c + 1 : c; /* the half twist */
        b_face(&b, 4, (uint32_t[]){ a, lo, hi, a + 1 });
    }
    return b_finish(&b);
}

/* shapes.h's sphere or torus, welded by position (its seams closed). */
static adv_mesh closed_shape(bool torus)
{
    adv_sphere_desc sd = { .slices = 20, .stacks = 11 };
    adv_torus_desc td = { .rings = 20, .sides = 9 };
    adv_shape_counts c = torus ? adv_shape_torus_bound(&td) : adv_shape_sphere_bound(&sd);
    adv_mesh m, w;
    assert_int_equal(adv_mesh_init(&m, c.vertices, 0, c.indices / 3, c.indices, NULL), ADV_OK);
    adv_shape_buffers buf = { .positions = m.positions,
                              .vertex_capacity = c.vertices,
                              .indices = m.indices,
                              .index_capacity = c.indices };
    if (torus)
        adv_shape_torus_build(&buf, &td);
    else
        adv_shape_sphere_build(&buf, &sd);
    adv_mesh_set_uniform_faces(&m, 3);
    assert_int_equal(adv_mesh_weld(&w, &m, NULL, NULL), ADV_OK);
    adv_mesh_deinit(&m);
    return w;
}

/* ---- helpers ---------------------------------------------------------------------------- */

static void reverse(adv_mesh* m, size_t f)
{
    uint32_t* v = m->indices + m->face_offsets[f];
    uint32_t n = adv_mesh_face_size(m, f);
    for (uint32_t i = 0, j = n - 1; i < j; i++, j--) {
        uint32_t t = v[i];
        v[i] = v[j], v[j] = t;
    }
}

/* Flip about a third of the faces (fixed seed); returns how many. */
static size_t flip_random(adv_mesh* m, uint32_t seed)
{
    size_t n = 0;
    for (size_t f = 0; f < m->face_count; f++) {
        seed = seed * 1664525u + 1013904223u;
        if ((seed >> 16) % 3 == 0) {
            reverse(m, f);
            n++;
        }
    }
    if (n == 0) /* a small mesh may draw none */
        reverse(m, m->face_count / 2), n = 1;
    return n;
}

static void flip_all(adv_mesh* m)
{
    for (size_t f = 0; f < m->face_count; f++)
        reverse(m, f);
}

/* Face f of a winds as face f of b: the same cycle, up to the starting vertex. */
static bool same_winding(const adv_mesh* a, const adv_mesh* b, size_t f)
{
    uint32_t n = adv_mesh_face_size(a, f);
    const uint32_t* x = adv_mesh_face(a, f);
    const uint32_t* y = adv_mesh_face(b, f);
    for (uint32_t s = 0; s < n; s++) {
        if (y[s] != x[0])
            continue;
        for (uint32_t k = 0; k < n; k++)
            if (y[(s + k) % n] != x[k])
                return false;
        return true;
    }
    return false;
}

static void assert_as_built(const adv_mesh* built, const adv_mesh* m)
{
    for (size_t f = 0; f < m->face_count; f++)
        if (!same_winding(built, m, f))
            fail_msg("face %zu is wound against the original", f);
}

static void face_normal(const adv_mesh* m, size_t f, double n[3], double c[3])
{
    const uint32_t* v = adv_mesh_face(m, f);
    uint32_t k = adv_mesh_face_size(m, f);
    n[0] = n[1] = n[2] = c[0] = c[1] = c[2] = 0.0;
    for (uint32_t i = 0; i < k; i++) {
        const float* p = m->positions + 3 * v[i];
        const float* q = m->positions + 3 * v[(i + 1) % k];
        n[0] += ((double)p[1] - q[1]) * ((double)p[2] + q[2]);
        n[1] += ((double)p[2] - q[2]) * ((double)p[0] + q[0]);
        n[2] += ((double)p[0] - q[0]) * ((double)p[1] + q[1]);
        for (int j = 0; j < 3; j++)
            c[j] += p[j] / k;
    }
}

static adv_mesh copy(const adv_mesh* m)
{
    adv_mesh c;
    assert_int_equal(adv_mesh_copy(&c, m, NULL), ADV_OK);
    return c;
}

static size_t misoriented(const adv_mesh* m)
{
    adv_mesh_check_report r = { 0 };
    assert_int_equal(adv_mesh_check(m, &(adv_mesh_check_desc){ .checks = ADV_CHECK_EDGES }, &r),
                     ADV_OK);
    return r.misoriented_edge_count;
}

/* ---- tests ------------------------------------------------------------------------------ */

static void test_random_flips_closed(void** st)
{
    (void)st;
    for (int shape = 0; shape < 3; shape++) {
        adv_mesh built = shape == 0 ? cube(0.0) : closed_shape(shape == 2);
        for (uint32_t seed = 1; seed <= 3; seed++) {
            adv_mesh m = copy(&built);
            size_t flipped = flip_random(&m, seed * 7919u);
            assert_true(flipped > 0);
            assert_true(misoriented(&m) > 0);
            adv_mesh_orient_component comp;
            adv_mesh_orient_report r = { .components = &comp, .components_capacity = 1 };
            assert_int_equal(adv_mesh_orient(&m, NULL, &r), ADV_OK);
            assert_as_built(&built, &m);
            assert_int_equal(r.faces_flipped, flipped);
            assert_int_equal(r.component_count, 1);
            assert_int_equal(r.nonorientable_components + r.ambiguous_components, 0);
            assert_int_equal(r.disagreements, 0);
            assert_true(comp.closed && comp.orientable);
            assert_int_equal(comp.applied, ADV_ORIENT_APPLIED_VOLUME);
            assert_int_equal(comp.robust, comp.course);
            assert_true(comp.volume > 0.0);
            assert_true(comp.course_cosine > 0.0f);
            assert_int_equal(comp.faces_flipped, flipped);
            adv_mesh_deinit(&m);
        }
        adv_mesh_deinit(&built);
    }
}

static void test_fully_inverted(void** st)
{
    (void)st;
    for (int method = ADV_ORIENT_ROBUST; method <= ADV_ORIENT_COURSE; method++)
        for (int shape = 0; shape < 3; shape++) {
            adv_mesh built = shape == 0 ? cube(0.0) : closed_shape(shape == 2);
            adv_mesh m = copy(&built);
            flip_all(&m);
            adv_mesh_orient_component comp;
            adv_mesh_orient_report r = { .components = &comp, .components_capacity = 1 };
            assert_int_equal(adv_mesh_orient(&m, &(adv_mesh_orient_desc){ .method = method }, &r),
                             ADV_OK);
            assert_as_built(&built, &m);
            assert_int_equal(r.faces_flipped, m.face_count);
            assert_int_equal(comp.course, ADV_ORIENT_SEED_INWARD);
            assert_int_equal(comp.robust, ADV_ORIENT_SEED_INWARD);
            assert_int_equal(comp.applied, method == ADV_ORIENT_COURSE ? ADV_ORIENT_APPLIED_COURSE
                                                                       : ADV_ORIENT_APPLIED_VOLUME);
            adv_mesh_deinit(&m);
            adv_mesh_deinit(&built);
        }
}

/* Only consistency: each component keeps its lowest face's winding, inverted or not. */
static void test_consistent_only(void** st)
{
    (void)st;
    adv_mesh built = closed_shape(false);
    adv_mesh m = copy(&built);
    flip_random(&m, 99u);
    if (same_winding(&built, &m, 0))
        reverse(&m, 0); /* make the seed face inverted */
    adv_mesh_orient_component comp;
    adv_mesh_orient_report r = { .components = &comp, .components_capacity = 1 };
    assert_int_equal(
        adv_mesh_orient(&m, &(adv_mesh_orient_desc){ .method = ADV_ORIENT_CONSISTENT_ONLY }, &r),
        ADV_OK);
    assert_int_equal(misoriented(&m), 0);
    for (size_t f = 0; f < m.face_count; f++)
        assert_false(same_winding(&built, &m, f)); /* all inward, like face 0 */
    assert_int_equal(comp.applied, ADV_ORIENT_APPLIED_NONE);
    assert_int_equal(comp.course, ADV_ORIENT_UNDECIDED);
    assert_false(comp.ambiguous);
    adv_mesh_deinit(&m);
    adv_mesh_deinit(&built);
}

/* An open dome: no volume, so the ray vote decides; it comes back outward. */
static void test_hemisphere_open(void** st)
{
    (void)st;
    adv_mesh built = hemisphere();
    for (int inverted = 0; inverted < 2; inverted++) {
        adv_mesh m = copy(&built);
        flip_random(&m, 4242u);
        if (inverted)
            flip_all(&m);
        adv_mesh_orient_component comp;
        adv_mesh_orient_report r = { .components = &comp, .components_capacity = 1 };
        assert_int_equal(adv_mesh_orient(&m, NULL, &r), ADV_OK);
        assert_as_built(&built, &m);
        for (size_t f = 0; f < m.face_count; f++) {
            double n[3], c[3];
            face_normal(&m, f, n, c);
            assert_true(n[0] * c[0] + n[1] * c[1] + n[2] * c[2] > 0.0);
        }
        assert_false(comp.closed);
        assert_int_equal(comp.applied, ADV_ORIENT_APPLIED_RAYS);
        assert_int_equal(comp.robust, comp.course);
        assert_true(comp.rays_front > comp.rays_back);
        assert_true(comp.rays_front + comp.rays_back > 64); /* most of 128 rays hit */
        assert_int_equal(r.ambiguous_components + r.disagreements, 0);
        adv_mesh_deinit(&m);
    }
    adv_mesh_deinit(&built);
}

/* A flat square has no inside: consistent, but no method can say which side is out. */
static void test_flat_square_ambiguous(void** st)
{
    (void)st;
    adv_mesh built = flat_square(4);
    adv_mesh m = copy(&built);
    flip_random(&m, 5u);
    bool seed_up = same_winding(&built, &m, 0);
    adv_mesh_orient_component comp;
    adv_mesh_orient_report r = { .components = &comp, .components_capacity = 1 };
    assert_int_equal(adv_mesh_orient(&m, NULL, &r), ADV_OK);
    assert_int_equal(misoriented(&m), 0);
    for (size_t f = 0; f < m.face_count; f++) /* left as the seed face was */
        assert_true(same_winding(&built, &m, f) == seed_up);
    assert_int_equal(r.ambiguous_components, 1);
    assert_true(comp.ambiguous && comp.orientable && !comp.closed);
    assert_int_equal(comp.course, ADV_ORIENT_UNDECIDED);
    assert_int_equal(comp.robust, ADV_ORIENT_UNDECIDED);
    assert_int_equal(comp.applied, ADV_ORIENT_APPLIED_NONE);
    assert_int_equal(comp.rays_front, comp.rays_back); /* antithetic rays: an exact tie */
    assert_true(comp.rays_front > 0);
    adv_mesh_deinit(&m);
    adv_mesh_deinit(&built);
}

static void test_moebius_nonorientable(void** st)
{
    (void)st;
    adv_mesh m = moebius(24);
    flip_random(&m, 77u);
    adv_mesh_orient_component comp;
    adv_mesh_orient_report r = { .components = &comp, .components_capacity = 1 };
    assert_int_equal(adv_mesh_orient(&m, NULL, &r), ADV_OK);
    assert_int_equal(r.component_count, 1);
    assert_int_equal(r.nonorientable_components, 1);
    assert_false(comp.orientable);
    assert_int_equal(comp.inconsistent_edges, 1); /* the walks meet once, across the twist */
    assert_int_equal(r.inconsistent_edges, 1);
    assert_int_equal(misoriented(&m), 1);
    assert_int_equal(comp.applied, ADV_ORIENT_APPLIED_NONE);
    assert_false(comp.ambiguous);
    adv_mesh_deinit(&m);
}

/* The course's test looks only at the farthest vertex: the brim's rim, whose front faces down,
 * back towards the box centre, so it calls the hat inside out. Seen from outside, the cup
 * shows its outside: the ray vote keeps it (about 3 fronts to 1). The report says they
 * disagree; desc.method picks. */
static void test_hat_disagreement(void** st)
{
    (void)st;
    adv_mesh built = upturned_hat();
    for (int method = ADV_ORIENT_ROBUST; method <= ADV_ORIENT_COURSE; method++) {
        adv_mesh m = copy(&built);
        flip_random(&m, 31u);
        adv_mesh_orient_component comp;
        adv_mesh_orient_report r = { .components = &comp, .components_capacity = 1 };
        assert_int_equal(adv_mesh_orient(&m, &(adv_mesh_orient_desc){ .method = method }, &r),
                         ADV_OK);
        assert_int_equal(r.disagreements, 1);
        assert_true(comp.disagree);
        assert_int_equal(misoriented(&m), 0);
        if (method == ADV_ORIENT_ROBUST) {
            assert_as_built(&built, &m);
            assert_int_equal(comp.applied, ADV_ORIENT_APPLIED_RAYS);
            assert_true(comp.rays_front > comp.rays_back);
            assert_true(comp.course_cosine < 0.0f);
        } else {
            for (size_t f = 0; f < m.face_count; f++)
                assert_false(same_winding(&built, &m, f));
            assert_int_equal(comp.applied, ADV_ORIENT_APPLIED_COURSE);
            assert_true(comp.course_cosine > 0.0f);
            assert_true(comp.rays_front < comp.rays_back);
        }
        adv_mesh_deinit(&m);
    }
    adv_mesh_deinit(&built);
}

/* Several components are oriented independently; two cubes sharing an edge are two
 * components (a non-manifold edge connects nothing), each closed and outward. */
static void test_components_and_nonmanifold(void** st)
{
    (void)st;
    adv_mesh a = cube(0.0), b = cube(1.0);
    /* b = a moved by (1, 1, 0): they touch along the edge x = y = 1 only. */
    for (size_t v = 0; v < b.vertex_count; v++)
        b.positions[3 * v + 1] += 1.0f;
    builder j;
    b_init(&j, 32);
    for (size_t v = 0; v < 8; v++)
        b_vertex(&j, a.positions[3 * v], a.positions[3 * v + 1], a.positions[3 * v + 2]);
    for (size_t v = 0; v < 8; v++)
        b_vertex(&j, b.positions[3 * v], b.positions[3 * v + 1], b.positions[3 * v + 2]);
    for (size_t f = 0; f < 6; f++)
        b_face(&j, 4, adv_mesh_face(&a, f));
    for (size_t f = 0; f < 6; f++) {
        uint32_t q[4];
        for (int k = 0; k < 4; k++)
            q[k] = adv_mesh_face(&b, f)[k] + 8;
        b_face(&j, 4, q);
    }
    adv_mesh joined = b_finish(&j), built;
    assert_int_equal(adv_mesh_weld(&built, &joined, NULL, NULL), ADV_OK);
    assert_int_equal(built.vertex_count, 14); /* the shared edge's two vertices merge */
    adv_mesh m = copy(&built);
    flip_random(&m, 3u);
    reverse(&m, 6); /* make sure the second cube's seed face is inverted */
    adv_mesh_orient_component comp[2];
    adv_mesh_orient_report r = { .components = comp, .components_capacity = 2 };
    assert_int_equal(adv_mesh_orient(&m, NULL, &r), ADV_OK);
    assert_as_built(&built, &m);
    assert_int_equal(r.component_count, 2);
    assert_int_equal(r.nonmanifold_faces, 4);
    assert_int_equal(comp[0].nonmanifold_faces, 2);
    assert_true(comp[0].closed && comp[1].closed);
    assert_int_equal(comp[0].face_count, 6);
    assert_int_equal(comp[1].first_face, 6);
    assert_int_equal(comp[1].applied, ADV_ORIENT_APPLIED_VOLUME);
    adv_mesh_deinit(&m);
    adv_mesh_deinit(&built);
    adv_mesh_deinit(&joined);
    adv_mesh_deinit(&a);
    adv_mesh_deinit(&b);
}

static void test_allocator_and_report_optional(void** st)
{
    (void)st;
    adv_test_counting n = { 0 };
    adv_allocator a = adv_test_counting_allocator(&n);
    adv_mesh m = hemisphere();
    flip_all(&m);
    assert_int_equal(adv_mesh_orient(&m, &(adv_mesh_orient_desc){ .allocator = &a }, NULL), ADV_OK);
    assert_true(n.allocs > 5);
    assert_int_equal(n.allocs, n.frees);
    adv_mesh built = hemisphere();
    assert_as_built(&built, &m);
    adv_mesh_deinit(&built);
    adv_mesh_deinit(&m);
    /* An empty mesh has no components. */
    adv_mesh_orient_report r = { 0 };
    assert_int_equal(adv_mesh_init(&m, 0, 0, 0, 0, NULL), ADV_OK);
    assert_int_equal(adv_mesh_orient(&m, NULL, &r), ADV_OK);
    assert_int_equal(r.component_count + r.faces_flipped, 0);
    adv_mesh_deinit(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_random_flips_closed),
        cmocka_unit_test(test_fully_inverted),
        cmocka_unit_test(test_consistent_only),
        cmocka_unit_test(test_hemisphere_open),
        cmocka_unit_test(test_flat_square_ambiguous),
        cmocka_unit_test(test_moebius_nonorientable),
        cmocka_unit_test(test_hat_disagreement),
        cmocka_unit_test(test_components_and_nonmanifold),
        cmocka_unit_test(test_allocator_and_report_optional),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
