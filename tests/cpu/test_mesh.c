/* advgl_geom mesh: init and its limits, uniform faces, copy, the messages of validate,
 * bounds, size and triangle counts (src/geom/mesh.c). */
#include "advgl_test.h"

#include <advgl/mesh.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void setup_log(void)
{
    adv_test_log_capture();
    adv_test_log_clear();
}

/* The prism of tests/data/mesh: a pentagon at z = 0 and z = 1, 2 pentagons and 5 quads. */
static const float pentagon[5][2] = { { 0, 0 }, { 2, 0 }, { 3, 2 }, { 1, 3 }, { -1, 2 } };

static void make_prism(adv_mesh* m, uint32_t attribs)
{
    assert_int_equal(adv_mesh_init(m, 10, attribs, 7, 2 * 5 + 5 * 4, NULL), ADV_OK);
    for (int v = 0; v < 10; v++) {
        m->positions[3 * v] = pentagon[v % 5][0];
        m->positions[3 * v + 1] = pentagon[v % 5][1];
        m->positions[3 * v + 2] = (float)(v / 5);
    }
    static const uint32_t idx[] = { 4, 3, 2, 1, 0, 5, 6, 7, 8, 9, 0, 1, 6, 5, 1,
                                    2, 7, 6, 2, 3, 8, 7, 3, 4, 9, 8, 4, 0, 5, 9 };
    memcpy(m->indices, idx, sizeof idx);
    static const uint32_t off[] = { 0, 5, 10, 14, 18, 22, 26, 30 };
    memcpy(m->face_offsets, off, sizeof off);
}

static void test_init_zeroes_and_sizes(void** state)
{
    (void)state;
    adv_mesh m;
    assert_int_equal(adv_mesh_init(&m, 4, ADV_MESH_NORMALS | ADV_MESH_COLORS, 2, 6, NULL), ADV_OK);
    assert_int_equal(m.vertex_count, 4);
    assert_int_equal(m.face_count, 2);
    assert_non_null(m.positions);
    assert_non_null(m.normals);
    assert_null(m.texcoords);
    assert_non_null(m.colors);
    assert_int_equal(adv_mesh_attribs_of(&m), ADV_MESH_NORMALS | ADV_MESH_COLORS);
    for (int i = 0; i < 12; i++)
        assert_true(m.positions[i] == 0.0f && m.normals[i] == 0.0f);
    for (int i = 0; i < 16; i++)
        assert_true(m.colors[i] == 0.0f);
    for (int i = 0; i < 3; i++)
        assert_int_equal(m.face_offsets[i], 0);
    adv_mesh_set_uniform_faces(&m, 3);
    assert_int_equal(m.face_offsets[0], 0);
    assert_int_equal(m.face_offsets[1], 3);
    assert_int_equal(m.face_offsets[2], 6);
    assert_int_equal(adv_mesh_face_size(&m, 1), 3);
    assert_ptr_equal(adv_mesh_face(&m, 1), m.indices + 3);
    adv_mesh_deinit(&m);
    assert_null(m.positions);
    assert_int_equal(m.vertex_count, 0);
    adv_mesh_deinit(&m); /* safe twice, and on NULL */
    adv_mesh_deinit(NULL);
}

static void test_init_limits(void** state)
{
    (void)state;
    setup_log();
    adv_mesh m;
    memset(&m, 0xab, sizeof m);
    assert_int_equal(adv_mesh_init(&m, (size_t)UINT32_MAX, 0, 1, 3, NULL), ADV_ERR_LIMIT);
    assert_null(m.positions);
    assert_int_equal(m.vertex_count, 0);
    assert_int_equal(adv_test_log_error_count(), 1);
    assert_true(adv_test_log_contains("exceeds the limit of 4294967294 each"));
    adv_test_log_clear();
    assert_int_equal(adv_mesh_init(&m, 3, 0, (size_t)UINT32_MAX, 3, NULL), ADV_ERR_LIMIT);
    assert_int_equal(adv_mesh_init(&m, 3, 0, 1, (size_t)UINT32_MAX, NULL), ADV_ERR_LIMIT);
    /* The largest allowed count is UINT32_MAX - 1 (an index must fit below the count). */
    assert_int_equal(adv_test_log_error_count(), 2);
}

static void* refuse(size_t size, void* user)
{
    (void)size;
    int* calls = user;
    return ++*calls > 2 ? NULL : malloc(size);
}

static void release(void* p, void* user)
{
    (void)user;
    free(p);
}

static void test_init_out_of_memory_frees_everything(void** state)
{
    (void)state;
    setup_log();
    int calls = 0;
    adv_allocator a = { refuse, release, &calls };
    adv_mesh m;
    assert_int_equal(adv_mesh_init(&m, 10, ADV_MESH_NORMALS | ADV_MESH_TEXCOORDS, 2, 6, &a),
                     ADV_ERR_OUT_OF_MEMORY);
    assert_null(m.positions);
    assert_null(m.normals);
    assert_int_equal(adv_test_log_error_count(), 1);
    assert_true(adv_test_log_contains("out of memory for a mesh of 10 vertices and 6 indices"));
}

static void test_copy_is_deep_and_uses_the_allocator(void** state)
{
    (void)state;
    adv_mesh m, c;
    make_prism(&m, ADV_MESH_NORMALS | ADV_MESH_TEXCOORDS | ADV_MESH_COLORS);
    for (int i = 0; i < 30; i++)
        m.normals[i] = (float)i * 0.5f;
    for (int i = 0; i < 20; i++)
        m.texcoords[i] = (float)i / 7.0f;
    for (int i = 0; i < 40; i++)
        m.colors[i] = (float)i / 40.0f;
    adv_test_counting n = { 0, 0 };
    adv_allocator a = adv_test_counting_allocator(&n);
    assert_int_equal(adv_mesh_copy(&c, &m, &a), ADV_OK);
    assert_int_equal(n.allocs, 6);
    assert_ptr_equal(c.allocator, &a);
    assert_int_equal(c.vertex_count, 10);
    assert_int_equal(c.face_count, 7);
    assert_memory_equal(c.positions, m.positions, 30 * sizeof(float));
    assert_memory_equal(c.normals, m.normals, 30 * sizeof(float));
    assert_memory_equal(c.texcoords, m.texcoords, 20 * sizeof(float));
    assert_memory_equal(c.colors, m.colors, 40 * sizeof(float));
    assert_memory_equal(c.face_offsets, m.face_offsets, 8 * sizeof(uint32_t));
    assert_memory_equal(c.indices, m.indices, 30 * sizeof(uint32_t));
    c.positions[0] = 99.0f; /* independent storage */
    assert_true(m.positions[0] == 0.0f);
    adv_mesh_deinit(&c);
    assert_int_equal(n.frees, 6);
    adv_mesh_deinit(&m);

    /* A mesh without attributes copies to one without them. */
    make_prism(&m, 0);
    assert_int_equal(adv_mesh_copy(&c, &m, NULL), ADV_OK);
    assert_int_equal(adv_mesh_attribs_of(&c), 0);
    assert_int_equal(adv_mesh_validate(&c, "copy"), ADV_OK);
    adv_mesh_deinit(&c);
    adv_mesh_deinit(&m);
}

/* validate on m must fail with exactly one message that contains needle. */
static void expect_invalid(const adv_mesh* m, const char* name, const char* needle)
{
    adv_test_log_clear();
    assert_int_equal(adv_mesh_validate(m, name), ADV_ERR_FORMAT);
    assert_int_equal(adv_test_log_error_count(), 1);
    if (!adv_test_log_contains(needle))
        fail_msg("log lacks \"%s\"", needle);
}

static void test_validate_messages(void** state)
{
    (void)state;
    setup_log();
    adv_mesh m;
    make_prism(&m, ADV_MESH_NORMALS | ADV_MESH_TEXCOORDS | ADV_MESH_COLORS);
    adv_test_log_clear();
    assert_int_equal(adv_mesh_validate(&m, "prism"), ADV_OK);
    assert_int_equal(adv_test_log_error_count(), 0);

    m.indices[7] = 10;
    expect_invalid(&m, "prism.off", "prism.off: face 1 index 2 is 10, but there are 10 vertices");
    m.indices[7] = 7;
    m.face_offsets[0] = 1;
    expect_invalid(&m, "prism", "prism: the first face starts at index 1, not 0");
    m.face_offsets[0] = 0;
    m.face_offsets[2] = 7; /* face 1 has 2 indices */
    expect_invalid(&m, "prism", "prism: face 1 has 2 vertices; a face needs at least 3");
    m.face_offsets[2] = 4; /* decreasing */
    expect_invalid(&m, "prism", "prism: face 1 has -1 vertices; a face needs at least 3");
    m.face_offsets[2] = 10;
    m.positions[3 * 2 + 1] = NAN;
    expect_invalid(&m, NULL, "mesh: vertex 2 has a position that is not finite (nan)");
    m.positions[3 * 2 + 1] = 2.0f;
    m.normals[3 * 4] = INFINITY;
    expect_invalid(&m, "n", "n: vertex 4 has a normal that is not finite (inf)");
    m.normals[3 * 4] = 0.0f;
    m.texcoords[2 * 9 + 1] = -INFINITY;
    expect_invalid(&m, "t", "t: vertex 9 has a texture coordinate that is not finite (-inf)");
    m.texcoords[2 * 9 + 1] = 0.0f;
    m.colors[4 * 3 + 3] = NAN;
    expect_invalid(&m, "c", "c: vertex 3 has a colour that is not finite (nan)");
    m.colors[4 * 3 + 3] = 1.0f;
    adv_test_log_clear();
    assert_int_equal(adv_mesh_validate(&m, "prism"), ADV_OK);
    adv_mesh_deinit(&m);

    adv_mesh empty = { 0 };
    expect_invalid(&empty, "e", "e: no vertices");
    assert_int_equal(adv_mesh_init(&m, 3, 0, 0, 0, NULL), ADV_OK);
    expect_invalid(&m, "e", "e: no faces");
    adv_mesh_deinit(&m);
}

static void test_bounds_size_and_triangles(void** state)
{
    (void)state;
    adv_mesh m;
    make_prism(&m, 0);
    float lo[3], hi[3];
    assert_true(adv_mesh_bounds(&m, lo, hi));
    assert_true(lo[0] == -1.0f && lo[1] == 0.0f && lo[2] == 0.0f);
    assert_true(hi[0] == 3.0f && hi[1] == 3.0f && hi[2] == 1.0f);
    assert_float_equal(adv_mesh_size(&m), sqrt(16.0 + 9.0 + 1.0), 1e-6);
    /* Two pentagons (3 triangles each) and five quads (2 each). */
    assert_int_equal(adv_mesh_triangle_count(&m), 2 * 3 + 5 * 2);
    adv_mesh_deinit(&m);

    adv_mesh empty = { 0 };
    assert_false(adv_mesh_bounds(&empty, lo, hi));
    assert_float_equal(adv_mesh_size(&empty), 0.0, 0.0);
    assert_int_equal(adv_mesh_triangle_count(&empty), 0);

    /* One point: zero size, its own bounds. */
    assert_int_equal(adv_mesh_init(&m, 1, 0, 0, 0, NULL), ADV_OK);
    m.positions[0] = 1.5f;
    m.positions[1] = -2.0f;
    m.positions[2] = 7.0f;
    assert_true(adv_mesh_bounds(&m, lo, hi));
    assert_true(lo[0] == 1.5f && hi[0] == 1.5f && lo[2] == 7.0f && hi[2] == 7.0f);
    assert_float_equal(adv_mesh_size(&m), 0.0, 0.0);
    adv_mesh_deinit(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_init_zeroes_and_sizes),
        cmocka_unit_test(test_init_limits),
        cmocka_unit_test(test_init_out_of_memory_frees_everything),
        cmocka_unit_test(test_copy_is_deep_and_uses_the_allocator),
        cmocka_unit_test(test_validate_messages),
        cmocka_unit_test(test_bounds_size_and_triangles),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
