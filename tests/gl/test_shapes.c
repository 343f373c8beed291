/* Meshes uploaded for drawing: an adv_mesh of two quads, drawn unlit through the classic
 * pipeline with per-face colours, covers exactly its halves of the target in those colours;
 * shared-vertex uploads index the mesh's own vertices. */
#include "advgl_test.h"

#include <advgl/classic.h>
#include <advgl/shapes_gl.h>

/* Two unit quads side by side covering x in [-1, 1], y in [-1, 1]. */
static void two_quads(adv_mesh* m)
{
    assert_int_equal(adv_mesh_init(m, 6, 0, 2, 8, NULL), ADV_OK);
    const float pos[18] = { -1, -1, 0, 0, -1, 0, 1, -1, 0, 1, 1, 0, 0, 1, 0, -1, 1, 0 };
    const uint32_t idx[8] = { 0, 1, 4, 5, 1, 2, 3, 4 };
    for (int i = 0; i < 18; i++)
        m->positions[i] = pos[i];
    for (int i = 0; i < 8; i++)
        m->indices[i] = idx[i];
    adv_mesh_set_uniform_faces(m, 4);
}

static void test_face_colours(void** st)
{
    (void)st;
    adv_mesh mesh = { 0 };
    two_quads(&mesh);
    const float colours[8] = { 1, 0, 0, 1, 0, 0, 1, 1 };
    adv_gl_mesh gm = { 0 };
    assert_int_equal(adv_gl_mesh_init_from_mesh(&gm, &mesh, colours), ADV_OK);
    assert_int_equal(gm.count, 12); /* 4 triangles, unshared vertices */

    adv_target t = { 0 };
    assert_int_equal(adv_target_init(&t, &(adv_target_desc){ .width = 32, .height = 16 }), ADV_OK);
    adv_target_bind(&t);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    adv_classic classic = { 0 };
    adv_classic_init(&classic);
    adv_classic_state s;
    adv_classic_state_default(&s);
    assert_int_equal(adv_classic_draw(&classic, &s, &gm), ADV_OK);
    adv_image img = { 0 };
    assert_int_equal(adv_target_read(&t, &img, ADV_PIXEL_U8), ADV_OK);
    for (uint32_t y = 0; y < 16; y++)
        for (uint32_t x = 0; x < 32; x++) {
            const uint8_t* p = adv_image_row_u8(&img, y) + 4 * x;
            assert_int_equal(p[0], x < 16 ? 255 : 0);
            assert_int_equal(p[2], x < 16 ? 0 : 255);
        }
    adv_image_deinit(&img);
    adv_classic_deinit(&classic);
    adv_target_deinit(&t);
    adv_gl_mesh_deinit(&gm);

    assert_int_equal(adv_gl_mesh_init_from_mesh(&gm, &mesh, NULL), ADV_OK);
    assert_int_equal(gm.count, 12); /* indexed, 6 shared vertices */
    assert_int_not_equal(gm.ibo, 0);
    adv_gl_mesh_deinit(&gm);
    adv_mesh_deinit(&mesh);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "from mesh");
}

static void test_invalid_mesh_rejected(void** st)
{
    (void)st;
    adv_mesh mesh = { 0 };
    two_quads(&mesh);
    mesh.indices[3] = 99;
    adv_gl_mesh gm = { 0 };
    adv_test_log_clear();
    assert_int_equal(adv_gl_mesh_init_from_mesh(&gm, &mesh, NULL), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("face 0 index 3 is 99"));
    assert_int_equal(gm.vao, 0);
    adv_mesh_deinit(&mesh);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_face_colours),
        cmocka_unit_test(test_invalid_mesh_rejected),
    };
    return cmocka_run_group_tests(tests, adv_test_gl_setup, adv_test_gl_teardown);
}
