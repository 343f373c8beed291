/* Mesh upload and draw (triangles, strips and fans with primitive restart, wide lines,
 * attribute blocks, index validation) and the full-screen triangle's exact coverage. */
#include "advgl_test.h"

#include <advgl/gl.h>

#include <string.h>

enum { N = 16 }; /* target size: pixel centres at NDC (i + 0.5) / 8 - 1 */

static adv_program flat;

static const adv_shader_source flat_vert = {
    "flat.vert", "#version 330 core\n"
                 "layout(location = 0) in vec3 position;\n"
                 "void main() { gl_Position = vec4(position, 1.0); }\n"
};

static const adv_shader_source white_frag = { "white.frag", "#version 330 core\n"
                                                            "out vec4 frag;\n"
                                                            "void main() { frag = vec4(1.0); }\n" };

static int setup(void** state)
{
    if (adv_test_gl_setup(state) != 0)
        return -1;
    return adv_program_init(&flat, &(adv_program_desc){ .vs = &flat_vert, .fs = &white_frag }) ==
                   ADV_OK
               ? 0
               : -1;
}

static int teardown(void** state)
{
    adv_program_deinit(&flat);
    return adv_test_gl_teardown(state);
}

/* Upload desc, draw it with program p into a cleared N x N RGBA8 target, read it back. */
static void draw(const adv_program* p, const adv_gl_mesh_desc* desc, adv_image* img)
{
    adv_target t = { 0 };
    assert_int_equal(adv_target_init(&t, &(adv_target_desc){ .width = N, .height = N }), ADV_OK);
    adv_gl_mesh m = { 0 };
    assert_int_equal(adv_gl_mesh_init(&m, desc), ADV_OK);
    adv_target_bind(&t);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glUseProgram(p->id);
    adv_gl_mesh_draw(&m);
    glUseProgram(0);
    assert_int_equal(adv_target_read(&t, img, ADV_PIXEL_U8), ADV_OK);
    adv_gl_mesh_deinit(&m);
    assert_int_equal(m.vao, 0);
    adv_target_deinit(&t);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

static bool lit(const adv_image* img, uint32_t x, uint32_t y)
{
    return adv_image_row_u8(img, y)[4 * x] == 255;
}

/* Every pixel is lit exactly where want(x, y) says. */
static void assert_coverage(const adv_image* img, bool (*want)(uint32_t x, uint32_t y),
                            const char* what)
{
    for (uint32_t y = 0; y < N; y++)
        for (uint32_t x = 0; x < N; x++)
            if (lit(img, x, y) != want(x, y)) {
                adv_test_save_failure(what, img, NULL, 0);
                fail_msg("%s: pixel (%u, %u) is %s", what, x, y, lit(img, x, y) ? "lit" : "dark");
            }
}

static bool left_half(uint32_t x, uint32_t y)
{
    (void)y;
    return x < N / 2;
}

static void test_triangles(void** state)
{
    (void)state;
    /* The left half, x in [-1, 0]: two triangles sharing a diagonal. */
    const float corners[] = { -1, -1, 0, 0, -1, 0, -1, 1, 0, 0, 1, 0 };
    const uint32_t indices[] = { 0, 1, 2, 2, 1, 3 };
    adv_image img = { 0 };
    draw(&flat,
         &(adv_gl_mesh_desc){ .positions = corners,
                              .vertex_count = 4,
                              .indices = indices,
                              .index_count = 6,
                              .label = "quad" },
         &img);
    assert_coverage(&img, left_half, "mesh-triangles-indexed");
    adv_image_deinit(&img);

    /* The same without indices: six vertices. */
    float soup[18];
    for (int i = 0; i < 6; i++)
        memcpy(soup + 3 * i, corners + 3 * indices[i], 3 * sizeof(float));
    draw(&flat, &(adv_gl_mesh_desc){ .positions = soup, .vertex_count = 6 }, &img);
    assert_coverage(&img, left_half, "mesh-triangles-array");
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "triangles");
}

/* Columns 0..3 and 8..11: x in [-1, -0.5] and [0, 0.5]. */
static bool two_columns(uint32_t x, uint32_t y)
{
    (void)y;
    return x < 4 || (x >= 8 && x < 12);
}

static const float strip_vertices[] = {
    -1.0f, -1, 0, -0.5f, -1, 0, -1.0f, 1, 0, -0.5f, 1, 0, /* strip A */
    0.0f,  -1, 0, 0.5f,  -1, 0, 0.0f,  1, 0, 0.5f,  1, 0, /* strip B */
};

static void test_strips_with_restart(void** state)
{
    (void)state;
    const uint32_t restart[] = { 0, 1, 2, 3, ADV_PRIMITIVE_RESTART, 4, 5, 6, 7 };
    adv_image img = { 0 };
    draw(&flat,
         &(adv_gl_mesh_desc){ .positions = strip_vertices,
                              .vertex_count = 8,
                              .indices = restart,
                              .index_count = 9,
                              .primitive = ADV_PRIM_TRIANGLE_STRIP },
         &img);
    /* Both strips drawn, and the gap between them empty. */
    assert_coverage(&img, two_columns, "mesh-strips-restart");
    adv_image_deinit(&img);

    /* Control: without the restart index the strip bridges the gap. */
    const uint32_t joined[] = { 0, 1, 2, 3, 4, 5, 6, 7 };
    draw(&flat,
         &(adv_gl_mesh_desc){ .positions = strip_vertices,
                              .vertex_count = 8,
                              .indices = joined,
                              .index_count = 8,
                              .primitive = ADV_PRIM_TRIANGLE_STRIP },
         &img);
    int gap_lit = 0;
    for (uint32_t y = 0; y < N; y++)
        for (uint32_t x = 4; x < 8; x++)
            gap_lit += lit(&img, x, y);
    assert_true(gap_lit > 0);
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "strips");
}

/* Rows 0..3 and 8..11 of the image: y in [0.5, 1] and [-0.5, 0]. */
static bool two_rows(uint32_t x, uint32_t y)
{
    (void)x;
    return y < 4 || (y >= 8 && y < 12);
}

static void test_fans_with_restart(void** state)
{
    (void)state;
    const float v[] = {
        -1, 0.5f,  0, 1, 0.5f,  0, 1, 1, 0, -1, 1, 0, /* fan A, the top band */
        -1, -0.5f, 0, 1, -0.5f, 0, 1, 0, 0, -1, 0, 0, /* fan B */
    };
    const uint32_t restart[] = { 0, 1, 2, 3, ADV_PRIMITIVE_RESTART, 4, 5, 6, 7 };
    adv_image img = { 0 };
    draw(&flat,
         &(adv_gl_mesh_desc){ .positions = v,
                              .vertex_count = 8,
                              .indices = restart,
                              .index_count = 9,
                              .primitive = ADV_PRIM_TRIANGLE_FAN },
         &img);
    assert_coverage(&img, two_rows, "mesh-fans-restart");
    adv_image_deinit(&img);

    const uint32_t joined[] = { 0, 1, 2, 3, 4, 5, 6, 7 };
    draw(&flat,
         &(adv_gl_mesh_desc){ .positions = v,
                              .vertex_count = 8,
                              .indices = joined,
                              .index_count = 8,
                              .primitive = ADV_PRIM_TRIANGLE_FAN },
         &img);
    int gap_lit = 0;
    for (uint32_t y = 4; y < 8; y++)
        for (uint32_t x = 0; x < N; x++)
            gap_lit += lit(&img, x, y);
    assert_true(gap_lit > 0);
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "fans");
}

static void test_wide_lines_and_loops(void** state)
{
    (void)state;
    /* A horizontal line through the centres of window row 8 (y = 8.5 of 16), 3 pixels wide:
     * it covers window rows 7, 8, 9, i.e. image rows 8, 7, 6. */
    const float line[] = { -1, 0.0625f, 0, 1, 0.0625f, 0 };
    glLineWidth(3.0f);
    adv_image img = { 0 };
    draw(&flat,
         &(adv_gl_mesh_desc){ .positions = line, .vertex_count = 2, .primitive = ADV_PRIM_LINES },
         &img);
    glLineWidth(1.0f);
    for (uint32_t y = 0; y < N; y++)
        assert_int_equal(lit(&img, 8, y), y >= 6 && y <= 8);
    adv_image_deinit(&img);

    /* Two line loops separated by a restart, their sides through pixel centres (window x
     * and y 1.5 and 6.5 for the first, 9.5 and 14.5 for the second). Each closes on itself,
     * and nothing joins the first to the second. */
    const float a = -0.8125f, b = -0.1875f, c = 0.1875f, d = 0.8125f;
    const float squares[] = {
        a, a, 0, b, a, 0, b, b, 0, a, b, 0, c, c, 0, d, c, 0, d, d, 0, c, d, 0
    };
    const uint32_t loops[] = { 0, 1, 2, 3, ADV_PRIMITIVE_RESTART, 4, 5, 6, 7 };
    draw(&flat,
         &(adv_gl_mesh_desc){ .positions = squares,
                              .vertex_count = 8,
                              .indices = loops,
                              .index_count = 9,
                              .primitive = ADV_PRIM_LINE_LOOP },
         &img);
    /* The closing edges (3 -> 0, 7 -> 4) are the left sides: columns 1 and 9, at window rows
     * 4 and 12, image rows 11 and 3. */
    assert_true(lit(&img, 1, 11));
    assert_true(lit(&img, 9, 3));
    /* A bridge from vertex 3 (1.5, 6.5) to vertex 4 (9.5, 9.5) would light these. */
    assert_false(lit(&img, 3, 8));
    assert_false(lit(&img, 7, 7));
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "lines");
}

static void test_out_of_range_index(void** state)
{
    (void)state;
    const float tri[] = { -1, -1, 0, 1, -1, 0, -1, 1, 0 };
    const uint32_t bad[] = { 0, 1, 5 };
    adv_gl_mesh m = { .vao = 77 };
    adv_test_log_clear();
    assert_int_equal(adv_gl_mesh_init(&m, &(adv_gl_mesh_desc){ .positions = tri,
                                                               .vertex_count = 3,
                                                               .indices = bad,
                                                               .index_count = 3,
                                                               .label = "bad-mesh" }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("index 5 at position 2"));
    assert_true(adv_test_log_contains("bad-mesh"));
    assert_int_equal(m.vao, 0);
    assert_int_equal(m.vbo, 0);
    adv_gl_mesh_deinit(&m); /* safe on a failed init */

    /* The restart index itself is not out of range. */
    const uint32_t ok[] = { 0, 1, 2, ADV_PRIMITIVE_RESTART };
    assert_int_equal(adv_gl_mesh_init(&m, &(adv_gl_mesh_desc){ .positions = tri,
                                                               .vertex_count = 3,
                                                               .indices = ok,
                                                               .index_count = 4 }),
                     ADV_OK);
    assert_int_equal(m.count, 4);
    assert_int_not_equal(m.ibo, 0);
    adv_gl_mesh_deinit(&m);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "out of range");
}

static const adv_shader_source attribs_vert = {
    "attribs.vert", "#version 330 core\n"
                    "layout(location = 0) in vec3 position;\n"
                    "layout(location = 1) in vec3 normal;\n"
                    "layout(location = 2) in vec2 texcoord;\n"
                    "layout(location = 3) in vec4 color;\n"
                    "out vec4 v;\n"
                    "void main() {\n"
                    "    v = vec4(texcoord, normal.z, color.b * color.a);\n"
                    "    gl_Position = vec4(position, 1.0);\n"
                    "}\n"
};

static const adv_shader_source attribs_frag = { "attribs.frag", "#version 330 core\n"
                                                                "in vec4 v;\n"
                                                                "out vec4 frag;\n"
                                                                "void main() { frag = v; }\n" };

/* Each attribute comes from its own block of the buffer, at its fixed location. */
static void test_attribute_blocks(void** state)
{
    (void)state;
    const float pos[] = { -1, -1, 0, 1, -1, 0, -1, 1, 0, 1, 1, 0 };
    const float nrm[] = { 0, 0, 0.6f, 0, 0, 0.6f, 0, 0, 0.6f, 0, 0, 0.6f };
    const float uv[] = { 0, 0, 1, 0, 0, 1, 1, 1 };
    const float col[] = { 0, 0, 0.2f, 1, 0, 0, 0.2f, 1, 0, 0, 0.2f, 1, 0, 0, 0.2f, 1 };
    const uint32_t idx[] = { 0, 1, 2, 3 };
    adv_program p = { 0 };
    assert_int_equal(
        adv_program_init(&p, &(adv_program_desc){ .vs = &attribs_vert, .fs = &attribs_frag }),
        ADV_OK);
    adv_image img = { 0 };
    draw(&p,
         &(adv_gl_mesh_desc){ .positions = pos,
                              .normals = nrm,
                              .texcoords = uv,
                              .colors = col,
                              .vertex_count = 4,
                              .indices = idx,
                              .index_count = 4,
                              .primitive = ADV_PRIM_TRIANGLE_STRIP },
         &img);
    for (uint32_t y = 0; y < N; y++) {
        for (uint32_t x = 0; x < N; x++) {
            const uint8_t* px = adv_image_row_u8(&img, y) + 4 * x;
            double s = (x + 0.5) / N, t = 1.0 - (y + 0.5) / N; /* image row 0 is the top */
            assert_true(px[0] >= (int)(s * 255) - 1 && px[0] <= (int)(s * 255) + 1);
            assert_true(px[1] >= (int)(t * 255) - 1 && px[1] <= (int)(t * 255) + 1);
            assert_int_equal(px[2], 153);
            assert_int_equal(px[3], 51);
        }
    }
    adv_image_deinit(&img);

    /* Absent attributes read GL's defaults: normal (0,0,0), colour (0,0,0,1). */
    adv_gl_mesh m = { 0 };
    assert_int_equal(
        adv_gl_mesh_init(
            &m, &(adv_gl_mesh_desc){ .positions = pos, .texcoords = uv, .vertex_count = 4 }),
        ADV_OK);
    assert_int_equal(m.attributes, (1u << ADV_ATTRIB_POSITION) | (1u << ADV_ATTRIB_TEXCOORD));
    assert_int_equal(m.mode, GL_TRIANGLES);
    assert_int_equal(m.count, 4);
    assert_int_equal(m.ibo, 0);
    adv_gl_mesh_deinit(&m);
    draw(&p,
         &(adv_gl_mesh_desc){ .positions = pos,
                              .texcoords = uv,
                              .vertex_count = 4,
                              .primitive = ADV_PRIM_TRIANGLE_STRIP },
         &img);
    assert_int_equal(adv_image_row_u8(&img, 5)[4 * 5 + 2], 0);
    assert_int_equal(adv_image_row_u8(&img, 5)[4 * 5 + 3], 0);
    adv_image_deinit(&img);
    adv_program_deinit(&p);

    /* Bindings are left at 0. */
    GLint b = -1;
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &b);
    assert_int_equal(b, 0);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &b);
    assert_int_equal(b, 0);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "attributes");
}

static const adv_shader_source quarter_frag = { "quarter.frag",
                                                "#version 330 core\n"
                                                "out vec4 frag;\n"
                                                "void main() { frag = vec4(0.25); }\n" };

static const adv_shader_source uv_frag = { "uv.frag",
                                           "#version 330 core\n"
                                           "in vec2 uv;\n"
                                           "out vec4 frag;\n"
                                           "void main() { frag = vec4(uv, 0.0, 1.0); }\n" };

static void test_fullscreen_covers_each_pixel_once(void** state)
{
    (void)state;
    enum { W = 17, H = 13 }; /* odd sizes: no pixel centre on the viewport's diagonal */
    adv_target t = { 0 };
    assert_int_equal(
        adv_target_init(&t,
                        &(adv_target_desc){ .width = W, .height = H, .color = ADV_COLOR_RGBA32F }),
        ADV_OK);
    adv_fullscreen f = { 0 };
    assert_int_equal(adv_fullscreen_init(&f), ADV_OK);
    adv_program quarter = { 0 }, uv = { 0 };
    assert_int_equal(
        adv_program_init(
            &quarter, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert, .fs = &quarter_frag }),
        ADV_OK);
    assert_int_equal(adv_program_init(&uv, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                                .fs = &uv_frag }),
                     ADV_OK);

    /* Additive blending: a pixel drawn twice would read 0.5, one missed 0. */
    adv_target_bind(&t);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glUseProgram(quarter.id);
    adv_fullscreen_draw(&f);
    glDisable(GL_BLEND);
    adv_image img = { 0 };
    assert_int_equal(adv_target_read(&t, &img, ADV_PIXEL_F32), ADV_OK);
    for (uint32_t y = 0; y < H; y++)
        for (uint32_t x = 0; x < W; x++)
            for (int c = 0; c < 4; c++)
                assert_true(adv_image_row_f32(&img, y)[4 * x + c] == 0.25f);
    adv_image_deinit(&img);

    /* uv runs 0..1 over the viewport, sampled at pixel centres; image row 0 is uv.y near 1. */
    adv_target_bind(&t);
    glUseProgram(uv.id);
    adv_fullscreen_draw(&f);
    glUseProgram(0);
    assert_int_equal(adv_target_read(&t, &img, ADV_PIXEL_F32), ADV_OK);
    for (uint32_t y = 0; y < H; y++) {
        for (uint32_t x = 0; x < W; x++) {
            const float* px = adv_image_row_f32(&img, y) + 4 * x;
            assert_float_equal(px[0], (x + 0.5) / W, 1e-5);
            assert_float_equal(px[1], 1.0 - (y + 0.5) / H, 1e-5);
        }
    }
    adv_image_deinit(&img);
    GLint vao = -1;
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
    assert_int_equal(vao, 0);

    adv_program_deinit(&uv);
    adv_program_deinit(&quarter);
    adv_fullscreen_deinit(&f);
    assert_int_equal(f.vao, 0);
    adv_fullscreen_deinit(&f);
    adv_target_deinit(&t);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "fullscreen");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_triangles),
        cmocka_unit_test(test_strips_with_restart),
        cmocka_unit_test(test_fans_with_restart),
        cmocka_unit_test(test_wide_lines_and_loops),
        cmocka_unit_test(test_out_of_range_index),
        cmocka_unit_test(test_attribute_blocks),
        cmocka_unit_test(test_fullscreen_covers_each_pixel_once),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
