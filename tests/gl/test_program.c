/* Programs from embedded GLSL: compile and link errors name the file, line and label;
 * defines keep line numbers. */
#include "advgl_test.h"

#include <advgl/gl.h>

#include "../../src/gl/internal.h" /* adv__glsl_rewrite_log: the NVIDIA format, without NVIDIA */

#include <stdlib.h>
#include <string.h>

static const adv_shader_source color_frag = { "color.frag", "#version 330 core\n"
                                                            "uniform vec4 u_color;\n"
                                                            "out vec4 frag;\n"
                                                            "void main() { frag = u_color; }\n" };

/* Line 5 uses an undeclared name; with COLOR defined by `defines`, line 4 compiles. */
static const adv_shader_source broken_frag = { "broken.frag",
                                               "#version 330 core\n"
                                               "out vec4 frag;\n"
                                               "void main() {\n"
                                               "    vec4 base = COLOR;\n"
                                               "    frag = base * no_such_variable;\n"
                                               "}\n" };

static const adv_shader_source define_frag = { "define.frag", "#version 330 core\n"
                                                              "out vec4 frag;\n"
                                                              "void main() { frag = COLOR; }\n" };

/* Compiles, but shade() is declared and never defined: a link error. */
static const adv_shader_source unlinked_frag = {
    "unlinked.frag", "#version 330 core\n"
                     "out vec4 frag;\n"
                     "vec4 shade(vec2 p);\n"
                     "void main() { frag = shade(gl_FragCoord.xy); }\n"
};

/* Fill an 8x8 RGBA8 target with the program and return the pixel (0,0). */
static void draw_fullscreen(const adv_program* p, uint8_t out[4])
{
    adv_target t = { 0 };
    assert_int_equal(adv_target_init(&t, &(adv_target_desc){ .width = 8, .height = 8 }), ADV_OK);
    adv_fullscreen f = { 0 };
    assert_int_equal(adv_fullscreen_init(&f), ADV_OK);
    adv_target_bind(&t);
    glUseProgram(p->id);
    adv_fullscreen_draw(&f);
    glUseProgram(0);
    adv_image img = { 0 };
    assert_int_equal(adv_target_read(&t, &img, ADV_PIXEL_U8), ADV_OK);
    assert_true(adv_image_is_uniform(&img));
    memcpy(out, adv_image_row_u8(&img, 0), 4);
    adv_image_deinit(&img);
    adv_fullscreen_deinit(&f);
    adv_target_deinit(&t);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

static void test_compile_and_draw(void** state)
{
    (void)state;
    adv_program p = { 0 };
    assert_int_equal(adv_program_init(&p, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                               .fs = &color_frag }),
                     ADV_OK);
    assert_int_not_equal(p.id, 0);
    GLint loc = adv_program_uniform(&p, "u_color");
    assert_true(loc >= 0);
    assert_int_equal(adv_program_uniform(&p, "u_absent"), -1);
    glUseProgram(p.id);
    glUniform4f(loc, 0.2f, 0.4f, 0.6f, 0.8f); /* exactly 51, 102, 153, 204 of 255 */
    uint8_t px[4];
    draw_fullscreen(&p, px);
    assert_int_equal(px[0], 51);
    assert_int_equal(px[1], 102);
    assert_int_equal(px[2], 153);
    assert_int_equal(px[3], 204);

    /* The default label names both files. */
    if (epoxy_has_gl_extension("GL_KHR_debug")) {
        char label[64] = "";
        glGetObjectLabel(GL_PROGRAM, p.id, sizeof label, NULL, label);
        assert_string_equal(label, "fullscreen.vert+color.frag");
    }
    adv_program_deinit(&p);
    assert_int_equal(p.id, 0);
    adv_program_deinit(&p); /* safe twice */
    adv_test_assert_no_gl_errors(adv_test_ctx(), "compile and draw");
}

static void test_compile_error_names_file_and_line(void** state)
{
    (void)state;
    adv_test_log_clear();
    adv_program p = { .id = 1234 };
    adv_result r = adv_program_init(
        &p, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert, .fs = &broken_frag });
    assert_int_equal(r, ADV_ERR_SHADER);
    assert_int_equal(p.id, 0);
    /* COLOR is undefined on line 4 of the file. */
    assert_true(adv_test_log_contains("broken.frag:4:"));
    assert_true(adv_test_log_contains("     4 |     vec4 base = COLOR;"));
    assert_false(adv_test_log_contains("0:4("));
    assert_true(adv_test_log_error_count() >= 1);
    /* A failed compile is ADV_ERR_SHADER, not a GL error. */
    adv_test_assert_no_gl_errors(adv_test_ctx(), "compile error");
}

static void test_defines_keep_line_numbers(void** state)
{
    (void)state;
    const char* defines = "#define COLOR vec4(0.0, 1.0, 0.0, 1.0)\n#define UNUSED 1\n";
    adv_test_log_clear();
    adv_program p = { 0 };
    adv_result r = adv_program_init(&p, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                             .fs = &broken_frag,
                                                             .defines = defines,
                                                             .label = "broken-with-defines" });
    assert_int_equal(r, ADV_ERR_SHADER);
    /* Line 4 now compiles; the error is line 5 of the file, not 5 + the two define lines. */
    assert_false(adv_test_log_contains("broken.frag:4:"));
    assert_true(adv_test_log_contains("broken.frag:5:"));
    assert_true(adv_test_log_contains("no_such_variable"));
    assert_true(adv_test_log_contains("     5 |     frag = base * no_such_variable;"));
    assert_true(adv_test_log_contains("broken-with-defines"));

    /* And the defines really reach the shader (without a trailing newline too). */
    assert_int_equal(
        adv_program_init(
            &p, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                     .fs = &define_frag,
                                     .defines = "#define COLOR vec4(0.0, 1.0, 0.0, 1.0)" }),
        ADV_OK);
    uint8_t px[4];
    draw_fullscreen(&p, px);
    assert_int_equal(px[0], 0);
    assert_int_equal(px[1], 255);
    assert_int_equal(px[2], 0);
    adv_program_deinit(&p);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "defines");
}

static void test_link_error_is_reported(void** state)
{
    (void)state;
    adv_test_log_clear();
    adv_program p = { 0 };
    adv_result r = adv_program_init(&p, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                             .fs = &unlinked_frag,
                                                             .label = "link-test" });
    assert_int_equal(r, ADV_ERR_SHADER);
    assert_int_equal(p.id, 0);
    assert_true(adv_test_log_contains("link-test: link failed"));
    assert_true(adv_test_log_contains("shade"));
    adv_test_assert_no_gl_errors(adv_test_ctx(), "link error");
}

static void test_rewrite_log_formats(void** state)
{
    (void)state;
    const char* src = "#version 330 core\nout vec4 c;\nvoid main() { c = x; }\n";
    char* mesa = adv__glsl_rewrite_log("a.frag", src,
                                       "0:3(19): error: `x' undeclared\n"
                                       "0:3(15): error: type mismatch\n");
    assert_non_null(mesa);
    assert_string_equal(mesa, "a.frag:3:19: error: `x' undeclared\n"
                              "     3 | void main() { c = x; }\n"
                              "a.frag:3:15: error: type mismatch\n"
                              "     3 | void main() { c = x; }");
    free(mesa);

    char* nvidia =
        adv__glsl_rewrite_log("a.frag", src, "0(3) : error C1008: undefined variable \"x\"\n");
    assert_non_null(nvidia);
    assert_string_equal(nvidia, "a.frag:3: error C1008: undefined variable \"x\"\n"
                                "     3 | void main() { c = x; }");
    free(nvidia);

    char* other = adv__glsl_rewrite_log("a.frag", src,
                                        "ERROR: 0:2: 'c' : syntax error\n"
                                        "ERROR: 1 compilation errors.  No code generated.\n"
                                        "0:99(1): error: beyond the file\n");
    assert_non_null(other);
    assert_string_equal(other, "a.frag:2: error: 'c' : syntax error\n"
                               "     2 | out vec4 c;\n"
                               "ERROR: 1 compilation errors.  No code generated.\n"
                               "a.frag:99:1: error: beyond the file");
    free(other);

    char* empty = adv__glsl_rewrite_log("a.frag", src, "");
    assert_non_null(empty);
    assert_string_equal(empty, "");
    free(empty);
}

/* A chunk shared by stages: chunk_color() from a define. */
static const adv_shader_source color_chunk = { "color_chunk.glsl",
                                               "/* a chunk: no #version */\n"
                                               "vec4 chunk_color() { return CHUNK_COLOR; }\n" };

/* Line 3 of the chunk uses an undeclared name. */
static const adv_shader_source broken_chunk = {
    "broken_chunk.glsl", "/* a chunk */\n"
                         "float chunk_half() { return 0.5; }\n"
                         "float chunk_broken() { return chunk_missing_name; }\n"
};

/* Uses both chunks' functions; line 4 is an error of its own. */
static const adv_shader_source chunk_user_frag = { "chunk_user.frag",
                                                   "#version 330 core\n"
                                                   "out vec4 frag;\n"
                                                   "void main() {\n"
                                                   "    frag = chunk_color() * user_missing_name;\n"
                                                   "}\n" };

static const adv_shader_source chunk_ok_frag = { "chunk_ok.frag",
                                                 "#version 330 core\n"
                                                 "out vec4 frag;\n"
                                                 "void main() { frag = chunk_color(); }\n" };

static void test_chunks_name_their_own_lines(void** state)
{
    (void)state;
    const adv_shader_source* const chunks[] = { &color_chunk, &broken_chunk };
    adv_test_log_clear();
    adv_program p = { 0 };
    adv_result r =
        adv_program_init(&p, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                  .fs = &chunk_user_frag,
                                                  .defines = "#define CHUNK_COLOR vec4(1.0)\n",
                                                  .chunks = chunks,
                                                  .chunk_count = 2 });
    assert_int_equal(r, ADV_ERR_SHADER);
    /* The error inside the second chunk is its line 3, quoted from the chunk. */
    assert_true(adv_test_log_contains("broken_chunk.glsl:3:"));
    assert_true(
        adv_test_log_contains("     3 | float chunk_broken() { return chunk_missing_name; }"));
    /* Nothing is blamed on the file, whatever source-string number the driver reports. */
    assert_false(adv_test_log_contains("fullscreen.vert:3:"));
    assert_false(adv_test_log_contains("chunk_user.frag:3:"));
    assert_false(adv_test_log_contains(":200003"));

    /* Without the broken chunk the file's own error is its line 4, chunks notwithstanding. */
    adv_test_log_clear();
    r = adv_program_init(&p, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                  .fs = &chunk_user_frag,
                                                  .defines = "#define CHUNK_COLOR vec4(1.0)",
                                                  .chunks = chunks,
                                                  .chunk_count = 1 });
    assert_int_equal(r, ADV_ERR_SHADER);
    assert_true(adv_test_log_contains("chunk_user.frag:4:"));
    assert_true(adv_test_log_contains("     4 |     frag = chunk_color() * user_missing_name;"));

    /* A bad macro is reported where the chunk expands it; a bad directive in the defines is
     * located in them. */
    adv_test_log_clear();
    r = adv_program_init(&p, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                  .fs = &chunk_ok_frag,
                                                  .defines = "#define CHUNK_COLOR vec4(1.0) +\n",
                                                  .chunks = chunks,
                                                  .chunk_count = 1 });
    assert_int_equal(r, ADV_ERR_SHADER);
    assert_true(adv_test_log_contains("color_chunk.glsl:2:"));
    assert_true(adv_test_log_contains("     2 | vec4 chunk_color() { return CHUNK_COLOR; }"));
    adv_test_log_clear();
    r = adv_program_init(&p, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                  .fs = &chunk_ok_frag,
                                                  .defines = "#define CHUNK_COLOR vec4(1.0)\n"
                                                             "#bogus_directive\n",
                                                  .chunks = chunks,
                                                  .chunk_count = 1 });
    assert_int_equal(r, ADV_ERR_SHADER);
    assert_true(adv_test_log_contains("(defines):2:"));
    assert_true(adv_test_log_contains("     2 | #bogus_directive"));

    /* And a good program with a chunk in both stages draws the chunk's colour. */
    assert_int_equal(
        adv_program_init(
            &p, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                     .fs = &chunk_ok_frag,
                                     .defines = "#define CHUNK_COLOR vec4(0.0, 0.0, 1.0, 1.0)",
                                     .chunks = chunks,
                                     .chunk_count = 1 }),
        ADV_OK);
    uint8_t px[4];
    draw_fullscreen(&p, px);
    assert_int_equal(px[0], 0);
    assert_int_equal(px[1], 0);
    assert_int_equal(px[2], 255);
    adv_program_deinit(&p);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "chunks");
}

static const adv_shader_source passthrough_geom = {
    "pass.geom",
    "#version 330 core\n"
    "layout(triangles) in;\n"
    "layout(triangle_strip, max_vertices = 3) out;\n"
    "void main() {\n"
    "    for (int i = 0; i < 3; i++) { gl_Position = gl_in[i].gl_Position; EmitVertex(); }\n"
    "    EndPrimitive();\n"
    "}\n"
};

static void test_geometry_shader(void** state)
{
    (void)state;
    adv_program p = { 0 };
    assert_int_equal(adv_program_init(&p, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                               .gs = &passthrough_geom,
                                                               .fs = &color_frag }),
                     ADV_OK);
    glUseProgram(p.id);
    glUniform4f(adv_program_uniform(&p, "u_color"), 1.0f, 0.0f, 1.0f, 1.0f);
    uint8_t px[4];
    draw_fullscreen(&p, px);
    assert_int_equal(px[0], 255);
    assert_int_equal(px[1], 0);
    assert_int_equal(px[2], 255);
    adv_program_deinit(&p);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "geometry shader");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_compile_and_draw),
        cmocka_unit_test(test_compile_error_names_file_and_line),
        cmocka_unit_test(test_defines_keep_line_numbers),
        cmocka_unit_test(test_link_error_is_reported),
        cmocka_unit_test(test_rewrite_log_formats),
        cmocka_unit_test(test_chunks_name_their_own_lines),
        cmocka_unit_test(test_geometry_shader),
    };
    return cmocka_run_group_tests(tests, adv_test_gl_setup, adv_test_gl_teardown);
}
