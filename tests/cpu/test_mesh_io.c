/* advgl_io mesh files: every file of the malformed corpus tests/data/bad rejected with its
 * code and one message naming it; the valid models of tests/data/mesh loaded as
 * make_models.py built them; round trips through every format; joining; format detection;
 * the size cap; atomic saves that leave nothing behind when they fail. */
#include "advgl_test.h"

#include <advgl/mesh_io.h>

#include <dirent.h>
#include <locale.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

/* ---- helpers ----------------------------------------------------------------------------- */

static void setup_log(void)
{
    adv_test_log_capture();
    adv_test_log_clear();
}

static char* data_path(const char* dir, const char* name)
{
    char rel[256];
    snprintf(rel, sizeof rel, "%s/%s", dir, name);
    return strdup(adv_test_data(rel));
}

static char* join(const char* dir, const char* name)
{
    char* p = malloc(strlen(dir) + strlen(name) + 2);
    assert_non_null(p);
    sprintf(p, "%s/%s", dir, name);
    return p;
}

static uint8_t* load_file(const char* path, size_t* size) { return adv_test_load_file(path, size); }

static void write_file(const char* path, const void* data, size_t size)
{
    FILE* fp = fopen(path, "wb");
    assert_non_null(fp);
    assert_int_equal(fwrite(data, 1, size, fp), size);
    assert_int_equal(fclose(fp), 0);
}

/* A fresh, empty directory under the test output dir; returns its path (malloc'd). */
static char* fresh_dir(const char* name) { return adv_test_fresh_dir("mesh_io", name); }

static int count_entries(const char* dir) { return adv_test_count_entries(dir); }

static bool file_exists(const char* path) { return access(path, F_OK) == 0; }

static bool has_extension(const char* name, const char* const* exts)
{
    const char* dot = strrchr(name, '.');
    for (; dot && *exts; exts++)
        if (strcmp(dot, *exts) == 0)
            return true;
    return false;
}

static const char* const mesh_extensions[] = {
    ".obj", ".ply", ".stl", ".off", ".gltf", ".glb", NULL
};

/* The mesh files of a tests/data directory, sorted; *count set. Free with free_names. */
static char** list_meshes(const char* dir, int* count)
{
    char* path = data_path(dir, ".");
    DIR* d = opendir(path);
    assert_non_null(d);
    char** names = NULL;
    int n = 0;
    struct dirent* e;
    while ((e = readdir(d))) {
        if (!has_extension(e->d_name, mesh_extensions))
            continue;
        names = realloc(names, (size_t)(n + 1) * sizeof *names);
        assert_non_null(names);
        names[n++] = strdup(e->d_name);
    }
    closedir(d);
    free(path);
    for (int i = 0; i < n; i++) /* insertion sort: a stable order for messages */
        for (int j = i; j > 0 && strcmp(names[j - 1], names[j]) > 0; j--) {
            char* t = names[j];
            names[j] = names[j - 1];
            names[j - 1] = t;
        }
    *count = n;
    return names;
}

static void free_names(char** names, int n)
{
    for (int i = 0; i < n; i++)
        free(names[i]);
    free(names);
}

static void assert_floats_close(const float* a, const float* b, size_t n, double tol,
                                const char* what)
{
    if (!a && !b)
        return;
    if (!a || !b)
        fail_msg("%s: present on one side only", what);
    for (size_t i = 0; i < n; i++)
        if (!(fabs((double)a[i] - b[i]) <= tol))
            fail_msg("%s[%zu]: %.9g != %.9g (tolerance %g)", what, i, (double)a[i], (double)b[i],
                     tol);
}

static void assert_same_faces(const adv_mesh* a, const adv_mesh* b)
{
    assert_int_equal(a->face_count, b->face_count);
    assert_memory_equal(a->face_offsets, b->face_offsets, (a->face_count + 1) * sizeof(uint32_t));
    assert_memory_equal(a->indices, b->indices, a->face_offsets[a->face_count] * sizeof(uint32_t));
}

/* A load that must fail: the code, the mesh zeroed, exactly one error naming the input and
 * containing phrase. */
static void expect_failure(adv_result r, const adv_mesh* m, adv_result want, const char* name,
                           const char* phrase)
{
    if (r != want)
        fail_msg("%s: got '%s', expected '%s'", name, adv_result_string(r),
                 adv_result_string(want));
    assert_null(m->positions);
    assert_null(m->indices);
    assert_int_equal(m->vertex_count, 0);
    if (adv_test_log_error_count() != 1)
        fail_msg("%s: %d error messages, expected 1", name, adv_test_log_error_count());
    if (!adv_test_log_contains(name))
        fail_msg("%s: the message does not name the file", name);
    if (phrase && !adv_test_log_contains(phrase))
        fail_msg("%s: the message lacks \"%s\"", name, phrase);
}

/* ---- the malformed corpus ---------------------------------------------------------------- */

typedef struct corpus_entry {
    const char* name;
    adv_result result;
    const char* message; /* the message after "NAME: " or "NAME:LINE: " */
} corpus_entry;

/* Generated by tests/data/bad/make_corpus.py; the messages are advgl's (or assimp's, quoted
 * after "assimp: "). */
static const corpus_entry corpus[] = {
    { "obj_bad_corner.obj", ADV_ERR_FORMAT, "texture coordinate index 'x' is not an integer" },
    { "obj_bad_number.obj", ADV_ERR_FORMAT, "vertex value 'abc' is not a number" },
    { "obj_binary_garbage.obj", ADV_ERR_FORMAT, "no vertices" },
    { "obj_empty.obj", ADV_ERR_FORMAT, "empty file" },
    { "obj_face_two_vertices.obj", ADV_ERR_FORMAT, "face has 2 vertices; a face needs at least 3" },
    { "obj_four_part_corner.obj", ADV_ERR_FORMAT,
      "face corner '1/1/1/1' has more than three parts" },
    { "obj_index_huge.obj", ADV_ERR_FORMAT,
      "vertex index '99999999999999999999999' is out of range (3 so far)" },
    { "obj_index_out_of_range.obj", ADV_ERR_FORMAT,
      "vertex index 9 is out of range (3 in the file)" },
    { "obj_index_zero.obj", ADV_ERR_FORMAT, "vertex index 0 is invalid (OBJ indices start at 1)" },
    { "obj_inf.obj", ADV_ERR_FORMAT, "vertex value 'inf' is not finite" },
    { "obj_nan.obj", ADV_ERR_FORMAT, "vertex value 'nan' is not finite" },
    { "obj_no_faces.obj", ADV_ERR_FORMAT, "no faces" },
    { "obj_normal_out_of_range.obj", ADV_ERR_FORMAT,
      "normal index 7 is out of range (1 in the file)" },
    { "obj_overflow.obj", ADV_ERR_FORMAT, "vertex value '1e39' is out of range" },
    { "obj_relative_out_of_range.obj", ADV_ERR_FORMAT,
      "vertex index '-4' is out of range (3 so far)" },
    { "obj_short_vertex.obj", ADV_ERR_FORMAT,
      "vertex has 2 values; expected x y z [w] or x y z r g b [a]" },
    { "obj_texcoord_out_of_range.obj", ADV_ERR_FORMAT,
      "texture coordinate index 2 is out of range (1 in the file)" },
    { "obj_truncated.obj", ADV_ERR_FORMAT, "face has 2 vertices; a face needs at least 3" },
    { "ply_ascii_bad_value.ply", ADV_ERR_FORMAT, "vertex 1 value 'zz' is not a number" },
    { "ply_ascii_uchar_overflow.ply", ADV_ERR_FORMAT, "face 0 value '300' is out of range" },
    { "ply_bad_format.ply", ADV_ERR_FORMAT, "unknown PLY format 'binary_middle_endian'" },
    { "ply_element_without_properties.ply", ADV_ERR_FORMAT,
      "the vertex element has no x property" },
    { "ply_bad_magic.ply", ADV_ERR_FORMAT, "not a PLY file (no 'ply' line)" },
    { "ply_bad_type.ply", ADV_ERR_FORMAT, "unknown property type 'quad'" },
    { "ply_bad_version.ply", ADV_ERR_FORMAT, "unknown PLY version '2.0' (expected 1.0)" },
    { "ply_count_exceeds_file.ply", ADV_ERR_FORMAT,
      "the header declares 100000 vertex elements (at least 12 bytes each), more than the 100 "
      "bytes after the header can hold (truncated file?)" },
    { "ply_double_overflow.ply", ADV_ERR_FORMAT,
      "vertex 1 has a value (1e+300) out of float range" },
    { "ply_empty.ply", ADV_ERR_FORMAT, "empty file" },
    { "ply_face_count_exceeds_file.ply", ADV_ERR_FORMAT,
      "the header declares 5000 face elements (at least 2 bytes each), more than the 56 bytes "
      "after the header can hold (truncated file?)" },
    { "ply_face_two_vertices.ply", ADV_ERR_FORMAT,
      "face 0 has 2 vertices; a face needs at least 3" },
    { "ply_float_indices.ply", ADV_ERR_FORMAT, "vertex index type 'float' is not an integer type" },
    { "ply_float_list_count.ply", ADV_ERR_FORMAT,
      "list count type 'float' is not an integer type" },
    { "ply_huge_skipped_element.ply", ADV_ERR_FORMAT,
      "the header declares 1000000000 junk elements (at least 8 bytes each), more than the 100 "
      "bytes after the header can hold (truncated file?)" },
    { "ply_huge_vertex_count.ply", ADV_ERR_LIMIT,
      "1099511627776 vertex elements exceed the limit of 4294967294" },
    { "ply_index_out_of_range.ply", ADV_ERR_FORMAT,
      "face 3 index 2 is 7, but there are 4 vertices" },
    { "ply_list_too_long.ply", ADV_ERR_FORMAT,
      "truncated file (face 0 has a list of 4294967295 values, more than the rest of the file "
      "holds)" },
    { "ply_missing_z.ply", ADV_ERR_FORMAT, "the vertex element has no z property" },
    { "ply_nan.ply", ADV_ERR_FORMAT, "vertex 1 has a position that is not finite (nan)" },
    { "ply_negative_count.ply", ADV_ERR_FORMAT, "element vertex count '-4' is not a count" },
    { "ply_negative_index.ply", ADV_ERR_FORMAT, "face 3 has a vertex index of -1" },
    { "ply_no_end_header.ply", ADV_ERR_FORMAT, "truncated header (no end_header line)" },
    { "ply_no_faces.ply", ADV_ERR_FORMAT, "no faces" },
    { "ply_no_vertex_element.ply", ADV_ERR_FORMAT, "no vertex element" },
    { "ply_truncated_ascii.ply", ADV_ERR_FORMAT, "truncated file (face 3 is incomplete)" },
    { "ply_truncated_binary.ply", ADV_ERR_FORMAT,
      "truncated file (face 3 has a list of 3 values, more than the rest of the file holds)" },
    { "stl_ascii_bad_keyword.stl", ADV_ERR_FORMAT, "expected 'loop' after 'outer', found 'lop'" },
    { "stl_ascii_bad_number.stl", ADV_ERR_FORMAT, "vertex coordinate 'x' is not a number" },
    { "stl_ascii_empty_solid.stl", ADV_ERR_FORMAT, "no vertices" },
    { "stl_ascii_four_vertices.stl", ADV_ERR_FORMAT,
      "facet has 4 vertices; STL facets are triangles" },
    { "stl_ascii_garbage.stl", ADV_ERR_FORMAT, "expected 'facet' or 'endsolid', found 'this'" },
    { "stl_ascii_nan.stl", ADV_ERR_FORMAT, "vertex coordinate 'nan' is not finite" },
    { "stl_ascii_no_endsolid.stl", ADV_ERR_FORMAT, "truncated file (no endsolid)" },
    { "stl_ascii_overflow.stl", ADV_ERR_FORMAT, "vertex coordinate '1e999' is out of range" },
    { "stl_ascii_truncated.stl", ADV_ERR_FORMAT, "truncated file (facet without 'endloop')" },
    { "stl_ascii_two_vertices.stl", ADV_ERR_FORMAT,
      "facet has 2 vertices; STL facets are triangles" },
    { "stl_binary_count_huge.stl", ADV_ERR_FORMAT,
      "binary STL header declares 4294967295 triangles (214748364834 bytes), but the file has "
      "134 bytes" },
    { "stl_binary_count_too_large.stl", ADV_ERR_FORMAT,
      "binary STL header declares 5 triangles (334 bytes), but the file has 184 bytes" },
    { "stl_binary_count_too_small.stl", ADV_ERR_FORMAT,
      "binary STL header declares 1 triangles (134 bytes), but the file has 234 bytes" },
    { "stl_binary_inf.stl", ADV_ERR_FORMAT, "vertex 2 has a position that is not finite (inf)" },
    { "stl_binary_nan.stl", ADV_ERR_FORMAT, "vertex 1 has a position that is not finite (nan)" },
    { "stl_binary_short_header.stl", ADV_ERR_FORMAT,
      "truncated binary STL (51 bytes; the header alone is 84)" },
    { "stl_binary_zero_triangles.stl", ADV_ERR_FORMAT, "no vertices" },
    { "stl_empty.stl", ADV_ERR_FORMAT, "empty file" },
    { "off_bad_count.off", ADV_ERR_FORMAT, "vertex count 'four' is not a count" },
    { "off_bad_header.off", ADV_ERR_FORMAT, "not an OFF file (header 'OFX')" },
    { "off_bad_number.off", ADV_ERR_FORMAT, "vertex value '0x' is not a number" },
    { "off_color_count.off", ADV_ERR_FORMAT,
      "vertex 0 has 5 values; expected 3 plus 3 or 4 colour values" },
    { "off_count_exceeds_file.off", ADV_ERR_FORMAT,
      "the header declares 100000 vertices and 4 faces, more than the 57 bytes after it can "
      "hold (truncated file?)" },
    { "off_dimension_4.off", ADV_ERR_UNSUPPORTED, "4-dimensional OFF is not supported (only 3)" },
    { "off_empty.off", ADV_ERR_FORMAT, "empty file" },
    { "off_extra_values.off", ADV_ERR_FORMAT, "vertex 1 has 4 values; expected 3" },
    { "off_face_count_exceeds_file.off", ADV_ERR_FORMAT,
      "the header declares 4 vertices and 100000 faces, more than the 57 bytes after it can "
      "hold (truncated file?)" },
    { "off_face_missing_index.off", ADV_ERR_FORMAT, "truncated file (face 3 declares 4 vertices)" },
    { "off_face_too_small.off", ADV_ERR_FORMAT, "face 3 has 2 vertices; a face needs at least 3" },
    { "off_huge_count.off", ADV_ERR_LIMIT,
      "vertex count 1099511627776 exceeds the limit of 4294967294" },
    { "off_index_out_of_range.off", ADV_ERR_FORMAT, "face 3 index 7 is out of range (4 vertices)" },
    { "off_missing_counts.off", ADV_ERR_FORMAT, "truncated header (no vertex count)" },
    { "off_nan.off", ADV_ERR_FORMAT, "vertex value 'nan' is not finite" },
    { "off_negative_count.off", ADV_ERR_FORMAT, "vertex count '-4' is not a count" },
    { "off_negative_index.off", ADV_ERR_FORMAT, "face 3 index -2 is out of range (4 vertices)" },
    { "off_truncated_faces.off", ADV_ERR_FORMAT,
      "the header declares 4 vertices and 4 faces, more than the 41 bytes after it can hold "
      "(truncated file?)" },
    { "off_truncated_vertices.off", ADV_ERR_FORMAT,
      "the header declares 4 vertices and 1 faces, more than the 19 bytes after it can hold "
      "(truncated file?)" },
    { "off_w_zero.off", ADV_ERR_FORMAT, "vertex 1 is at infinity (w = 0)" },
    { "gltf_bad_base64.gltf", ADV_ERR_FORMAT,
      "malformed data: URI (bad base64, or a header over 100 characters)" },
    { "gltf_bad_base64_length.gltf", ADV_ERR_FORMAT,
      "assimp: GLTF: buffer \"buffers[0]\", expected 47 bytes, but found 64" },
    { "gltf_bad_buffer_view_index.gltf", ADV_ERR_FORMAT,
      "assimp: GLTF: Array index 9 is out of bounds (2) for \"bufferViews\"" },
    { "gltf_count_exceeds_view.gltf", ADV_ERR_FORMAT,
      "assimp: GLTF: Accessor with offset/length (0/160) is out of range." },
    { "gltf_deep_nesting.gltf", ADV_ERR_FORMAT, "JSON nested deeper than 64 levels" },
    { "gltf_duplicate_key.gltf", ADV_ERR_FORMAT, "malformed JSON: duplicate object key near '\"count\"'" },
    { "gltf_empty.gltf", ADV_ERR_FORMAT, "empty file" },
    { "gltf_escaped_key.gltf", ADV_ERR_LIMIT,
      "\"byteLength\" 1099511627776 exceeds the limit of 1073741824 bytes "
      "(adv_mesh_load_desc.max_file_size)" },
    { "gltf_huge_byte_length.gltf", ADV_ERR_LIMIT,
      "\"byteLength\" 1099511627776 exceeds the limit of 1073741824 bytes "
      "(adv_mesh_load_desc.max_file_size)" },
    { "gltf_huge_count.gltf", ADV_ERR_FORMAT,
      "an accessor \"count\" of 2147483648 is more than the 96 bytes of all buffers and views "
      "can hold" },
    { "gltf_huge_stride.gltf", ADV_ERR_FORMAT, "\"byteStride\" 100000 is more than glTF's 252" },
    { "gltf_index_out_of_range.gltf", ADV_ERR_FORMAT, "assimp: Mesh \"meshes[0]\" has no faces" },
    { "gltf_long_uri_header.gltf", ADV_ERR_FORMAT,
      "malformed data: URI (bad base64, or a header over 100 characters)" },
    { "gltf_missing_buffer_file.gltf", ADV_ERR_FORMAT,
      "assimp: GLTF: could not open referenced file \"no_such_file.bin\"" },
    { "gltf_nan.gltf", ADV_ERR_FORMAT, "vertex 1 has a position that is not finite (nan)" },
    { "gltf_negative_byte_offset.gltf", ADV_ERR_FORMAT, "\"byteOffset\" is negative (-1)" },
    { "gltf_no_meshes.gltf", ADV_ERR_FORMAT, "assimp: GLTF: No scene" },
    { "gltf_not_json.gltf", ADV_ERR_FORMAT, "not a glTF file (the content is not a JSON object)" },
    { "gltf_not_json_ply_inside.gltf", ADV_ERR_FORMAT,
      "malformed JSON: string or '}' expected near 'c'" },
    { "gltf_version_1.gltf", ADV_ERR_UNSUPPORTED, "glTF version \"1.0\" is not 2.x" },
    { "gltf_zero_count.gltf", ADV_ERR_FORMAT,
      "accessors[1].count is below 1; glTF requires an integer of at least 1" },
    { "gltf_no_position.gltf", ADV_ERR_FORMAT,
      "meshes[0].primitives[0] has no POSITION attribute" },
    { "gltf_empty_line_strip.gltf", ADV_ERR_FORMAT,
      "accessors[0].count is below 1; glTF requires an integer of at least 1" },
    { "gltf_short_line_strip.gltf", ADV_ERR_FORMAT,
      "meshes[0].primitives[0] has 1 vertices, fewer than its mode needs (2)" },
    { "gltf_no_asset.gltf", ADV_ERR_FORMAT,
      "not a glTF file (no \"asset\" object with a \"version\")" },
    { "gltf_points_only.gltf", ADV_ERR_FORMAT, "no faces" },
    { "gltf_sparse.gltf", ADV_ERR_UNSUPPORTED,
      "sparse accessors are not supported (assimp 5.2 reads them without bounds checks)" },
    { "gltf_truncated.gltf", ADV_ERR_FORMAT, "truncated JSON (an object or array is not closed)" },
    { "gltf_unterminated_string.gltf", ADV_ERR_FORMAT,
      "malformed JSON string (unterminated, or a bad escape)" },
    { "glb_bad_magic.glb", ADV_ERR_FORMAT, "not a GLB file (no glTF magic)" },
    { "glb_bad_version.glb", ADV_ERR_FORMAT, "GLB version 1 is not 2 (glTF 2.0)" },
    { "glb_bin_too_short.glb", ADV_ERR_FORMAT,
      "assimp: GLTF: Buffer view with offset/length (36/12) is out of range." },
    { "glb_chunk_too_long.glb", ADV_ERR_FORMAT,
      "GLB chunk 0 declares 2147483632 bytes, more than the 572 left (truncated file?)" },
    { "glb_first_chunk_not_json.glb", ADV_ERR_FORMAT, "the first GLB chunk is not JSON" },
    { "glb_header_only.glb", ADV_ERR_FORMAT, "GLB file without a JSON chunk" },
    { "glb_length_mismatch.glb", ADV_ERR_FORMAT,
      "GLB header declares 4000 bytes, but the file has 592 (truncated file?)" },
    { "glb_short.glb", ADV_ERR_FORMAT, "not a GLB file (no glTF magic)" },
    { "glb_json_chunk_not_json.glb", ADV_ERR_FORMAT,
      "malformed JSON: string or '}' expected near 'c'" },
    { "glb_truncated.glb", ADV_ERR_FORMAT,
      "GLB header declares 592 bytes, but the file has 582 (truncated file?)" },
};
enum { CORPUS_COUNT = sizeof corpus / sizeof corpus[0] };

static const corpus_entry* find_entry(const char* name)
{
    for (int i = 0; i < CORPUS_COUNT; i++)
        if (strcmp(corpus[i].name, name) == 0)
            return &corpus[i];
    return NULL;
}

static void test_corpus_every_file_rejected(void** state)
{
    (void)state;
    setup_log();
    int n;
    char** names = list_meshes("bad", &n);
    assert_int_equal(n, CORPUS_COUNT); /* every expectation has its file */
    for (int i = 0; i < n; i++) {
        const corpus_entry* e = find_entry(names[i]);
        if (!e)
            fail_msg("%s: in tests/data/bad but not in the expectations of test_mesh_io.c",
                     names[i]);
        char* path = data_path("bad", names[i]);
        adv_mesh m;
        adv_test_log_clear();
        expect_failure(adv_mesh_load(&m, path, NULL), &m, e->result, path, e->message);
        /* From memory, named by its file name: the same result and message. */
        size_t size = 0;
        uint8_t* bytes = load_file(path, &size);
        assert_true(bytes || size == 0);
        adv_test_log_clear();
        expect_failure(adv_mesh_load_memory(&m, bytes, size, names[i], NULL), &m, e->result,
                       names[i], e->message);
        free(bytes);
        free(path);
    }
    free_names(names, n);
}

/* ---- the valid models -------------------------------------------------------------------- */

static const float tetra[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
static const uint32_t tetra_faces[12] = { 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3 };
static const uint32_t cube_faces[24] = { 0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4,
                                         2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5 };
static const float pentagon[5][2] = { { 0, 0 }, { 2, 0 }, { 3, 2 }, { 1, 3 }, { -1, 2 } };
static const uint32_t prism_faces[30] = { 4, 3, 2, 1, 0, 5, 6, 7, 8, 9, 0, 1, 6, 5, 1,
                                          2, 7, 6, 2, 3, 8, 7, 3, 4, 9, 8, 4, 0, 5, 9 };
static const uint32_t prism_offsets[8] = { 0, 5, 10, 14, 18, 22, 26, 30 };

static void load_model(const char* name, adv_mesh* m, size_t vertices, size_t faces,
                       uint32_t attribs)
{
    char* path = data_path("mesh", name);
    adv_test_log_clear();
    adv_result r = adv_mesh_load(m, path, NULL);
    if (r != ADV_OK)
        fail_msg("%s: %s", name, adv_result_string(r));
    assert_int_equal(adv_test_log_error_count(), 0);
    free(path);
    assert_int_equal(m->vertex_count, vertices);
    assert_int_equal(m->face_count, faces);
    assert_int_equal(adv_mesh_attribs_of(m), attribs);
}

static void assert_tetra(const adv_mesh* m)
{
    assert_floats_close(m->positions, &tetra[0][0], 12, 0.0, "position");
    for (size_t f = 0; f <= 4; f++)
        assert_int_equal(m->face_offsets[f], 3 * f);
    assert_memory_equal(m->indices, tetra_faces, sizeof tetra_faces);
}

/* The STL tetrahedron: three vertices per facet, in facet order. */
static void assert_stl_tetra(const adv_mesh* m)
{
    for (int c = 0; c < 12; c++)
        assert_floats_close(m->positions + 3 * c, tetra[tetra_faces[c]], 3, 0.0, "position");
    for (uint32_t i = 0; i < 12; i++)
        assert_int_equal(m->indices[i], i);
}

static void assert_prism(const adv_mesh* m)
{
    for (int v = 0; v < 10; v++) {
        const float p[3] = { pentagon[v % 5][0], pentagon[v % 5][1], (float)(v / 5) };
        assert_floats_close(m->positions + 3 * v, p, 3, 0.0, "position");
    }
    assert_memory_equal(m->face_offsets, prism_offsets, sizeof prism_offsets);
    assert_memory_equal(m->indices, prism_faces, sizeof prism_faces);
}

static void test_models(void** state)
{
    (void)state;
    setup_log();
    adv_mesh m;

    /* The cube: exactly its 8 v lines (nothing de-indexed), quads kept. */
    load_model("cube.obj", &m, 8, 6, 0);
    for (int v = 0; v < 8; v++) {
        const float p[3] = { (float)(v & 1), (float)(v >> 1 & 1), (float)(v >> 2 & 1) };
        assert_floats_close(m.positions + 3 * v, p, 3, 0.0, "position");
    }
    assert_memory_equal(m.indices, cube_faces, sizeof cube_faces);
    for (size_t f = 0; f < 6; f++)
        assert_int_equal(adv_mesh_face_size(&m, f), 4);
    adv_mesh_deinit(&m);

    /* With vt and vn: one vertex per distinct v/vt/vn triple (24), ordered by v. */
    load_model("cube_attribs.obj", &m, 24, 6, ADV_MESH_NORMALS | ADV_MESH_TEXCOORDS);
    static const float square[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    static const float normals[6][3] = { { 0, 0, -1 }, { 0, 0, 1 },  { 0, -1, 0 },
                                         { 0, 1, 0 },  { -1, 0, 0 }, { 1, 0, 0 } };
    for (size_t f = 0; f < 6; f++)
        for (uint32_t k = 0; k < 4; k++) {
            uint32_t v = adv_mesh_face(&m, f)[k];
            uint32_t p = cube_faces[4 * f + k];
            const float want[3] = { (float)(p & 1), (float)(p >> 1 & 1), (float)(p >> 2 & 1) };
            assert_floats_close(m.positions + 3 * v, want, 3, 0.0, "position");
            assert_floats_close(m.texcoords + 2 * v, square[k], 2, 0.0, "texcoord");
            assert_floats_close(m.normals + 3 * v, normals[f], 3, 0.0, "normal");
        }
    for (size_t v = 1; v < 24; v++) /* sorted by position index */
        assert_true(m.positions[3 * v - 3] + 2 * m.positions[3 * v - 2] +
                        4 * m.positions[3 * v - 1] <=
                    m.positions[3 * v] + 2 * m.positions[3 * v + 1] + 4 * m.positions[3 * v + 2]);
    adv_mesh_deinit(&m);

    load_model("tetra_ascii.ply", &m, 4, 4, 0);
    assert_tetra(&m);
    adv_mesh_deinit(&m);
    load_model("tetra_be.ply", &m, 4, 4, 0);
    assert_tetra(&m);
    adv_mesh_deinit(&m);

    /* Binary PLY: normals, uchar colours scaled to [0, 1]; extra properties and an extra
     * element skipped. */
    load_model("tetra_binary.ply", &m, 4, 4, ADV_MESH_NORMALS | ADV_MESH_COLORS);
    assert_tetra(&m);
    static const float colors[4][4] = {
        { 255, 0, 0, 255 }, { 0, 255, 0, 128 }, { 0, 0, 255, 0 }, { 255, 255, 255, 255 }
    };
    for (int v = 0; v < 4; v++) {
        float c[4], n[3], len = 0;
        for (int k = 0; k < 4; k++)
            c[k] = colors[v][k] / 255.0f;
        assert_floats_close(m.colors + 4 * v, c, 4, 1e-7, "colour");
        for (int k = 0; k < 3; k++) {
            n[k] = tetra[v][k] - 0.25f;
            len += n[k] * n[k];
        }
        for (int k = 0; k < 3; k++)
            n[k] /= sqrtf(len);
        assert_floats_close(m.normals + 3 * v, n, 3, 1e-6, "normal");
    }
    adv_mesh_deinit(&m);

    load_model("tetra_ascii.stl", &m, 12, 4, 0);
    assert_stl_tetra(&m);
    adv_mesh_deinit(&m);
    load_model("tetra_binary.stl", &m, 12, 4, 0); /* its header says "solid" */
    assert_stl_tetra(&m);
    adv_mesh_deinit(&m);

    load_model("prism.off", &m, 10, 7, 0);
    assert_prism(&m);
    adv_mesh_deinit(&m);
    /* COFF with 0..255 integers: scaled, alpha 1; face colours ignored. */
    load_model("prism_colors.off", &m, 10, 7, ADV_MESH_COLORS);
    assert_prism(&m);
    for (int k = 0; k < 10; k++) {
        const float c[4] = { 25.0f * k / 255.0f, (255.0f - 25.0f * k) / 255.0f, 100.0f / 255.0f,
                             1.0f };
        assert_floats_close(m.colors + 4 * k, c, 4, 1e-6, "colour");
    }
    adv_mesh_deinit(&m);

    /* Two instances of one square: T(2,0,0), and its child T(0,0,5) S(-1,1,1), a mirror
     * whose winding is reversed (and whose normal stays +z). */
    load_model("squares.gltf", &m, 8, 4, ADV_MESH_NORMALS | ADV_MESH_TEXCOORDS | ADV_MESH_COLORS);
    static const float sq[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    for (int v = 0; v < 8; v++) {
        const float* s = sq[v % 4];
        const float p[3] = { v < 4 ? 2 + s[0] : 2 - s[0], s[1], v < 4 ? 0.0f : 5.0f };
        const float n[3] = { 0, 0, 1 }, c[4] = { s[0], s[1], 0.5f, 1.0f };
        assert_floats_close(m.positions + 3 * v, p, 3, 0.0, "position");
        assert_floats_close(m.normals + 3 * v, n, 3, 0.0, "normal");
        assert_floats_close(m.texcoords + 2 * v, s, 2, 0.0, "texcoord"); /* OpenGL's v */
        assert_floats_close(m.colors + 4 * v, c, 4, 0.0, "colour");
    }
    static const uint32_t squares_faces[12] = { 0, 1, 2, 0, 2, 3, 4, 6, 5, 4, 7, 6 };
    assert_memory_equal(m.indices, squares_faces, sizeof squares_faces);
    for (size_t f = 0; f < 4; f++) { /* every face counter-clockwise seen from +z */
        const uint32_t* i = adv_mesh_face(&m, f);
        const float *a = m.positions + 3 * i[0], *b = m.positions + 3 * i[1],
                    *c = m.positions + 3 * i[2];
        float z = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        assert_true(z > 0.0f);
    }
    adv_mesh_deinit(&m);

    load_model("tetra.glb", &m, 4, 4, 0);
    assert_tetra(&m);
    adv_mesh_deinit(&m);
}

/* Every model loads the same from memory: by its name's extension, and by content alone. */
static void test_models_from_memory_and_by_content(void** state)
{
    (void)state;
    setup_log();
    int n;
    char** names = list_meshes("mesh", &n);
    assert_int_equal(n, 12); /* bracket.off is advgl lines' model */
    for (int i = 0; i < n; i++) {
        char* path = data_path("mesh", names[i]);
        adv_mesh a, b, c;
        assert_int_equal(adv_mesh_load(&a, path, NULL), ADV_OK);
        size_t size;
        uint8_t* bytes = load_file(path, &size);
        assert_non_null(bytes);
        assert_int_equal(adv_mesh_load_memory(&b, bytes, size, names[i], NULL), ADV_OK);
        adv_result r = adv_mesh_load_memory(&c, bytes, size, "no extension", NULL);
        if (r != ADV_OK)
            fail_msg("%s by content: %s", names[i], adv_result_string(r));
        const adv_mesh* ms[2] = { &b, &c };
        for (int k = 0; k < 2; k++) {
            assert_int_equal(ms[k]->vertex_count, a.vertex_count);
            assert_int_equal(adv_mesh_attribs_of(ms[k]), adv_mesh_attribs_of(&a));
            assert_floats_close(ms[k]->positions, a.positions, 3 * a.vertex_count, 0.0, "pos");
            assert_same_faces(ms[k], &a);
        }
        adv_mesh_deinit(&a);
        adv_mesh_deinit(&b);
        adv_mesh_deinit(&c);
        free(bytes);
        free(path);
    }
    free_names(names, n);
}

/* Every prefix of every model, and a bit flip at every byte of the binary ones: a mesh
 * that validates, or one error naming the input. */
static void test_truncations_and_bit_flips(void** state)
{
    (void)state;
    setup_log();
    int n;
    char** names = list_meshes("mesh", &n);
    static const char* const binary[] = { ".glb", NULL };
    for (int i = 0; i < n; i++) {
        char* path = data_path("mesh", names[i]);
        size_t size;
        uint8_t* bytes = load_file(path, &size);
        assert_non_null(bytes);
        bool is_binary = has_extension(names[i], binary) || strstr(names[i], "binary") ||
                         strstr(names[i], "_be");
        for (size_t len = 0; len <= size + (is_binary ? size : 0); len++) {
            uint8_t* copy = malloc(size + 1);
            assert_non_null(copy);
            memcpy(copy, bytes, size);
            size_t use = len <= size ? len : size;
            if (len > size) /* the bit flips */
                copy[len - size - 1] ^= (uint8_t)(1u << ((len - size) % 8));
            adv_mesh m;
            adv_test_log_clear();
            adv_result r = adv_mesh_load_memory(&m, copy, use, names[i], NULL);
            if (r == ADV_OK) {
                assert_int_equal(adv_test_log_error_count(), 0);
                assert_int_equal(adv_mesh_validate(&m, names[i]), ADV_OK);
            } else {
                if (adv_test_log_error_count() != 1 || !adv_test_log_contains(names[i]))
                    fail_msg("%s, %zu bytes%s: %d errors", names[i], use,
                             len > size ? " (a bit flipped)" : "", adv_test_log_error_count());
                assert_null(m.positions);
            }
            adv_mesh_deinit(&m);
            free(copy);
        }
        free(bytes);
        free(path);
    }
    free_names(names, n);
}

/* ---- round trips ------------------------------------------------------------------------- */

/* The prism with every attribute, values that are not short decimals. */
static void make_prism(adv_mesh* m)
{
    assert_int_equal(
        adv_mesh_init(m, 10, ADV_MESH_NORMALS | ADV_MESH_TEXCOORDS | ADV_MESH_COLORS, 7, 30, NULL),
        ADV_OK);
    for (int v = 0; v < 10; v++) {
        float* p = m->positions + 3 * v;
        p[0] = pentagon[v % 5][0] / 3.0f;
        p[1] = pentagon[v % 5][1] * 0.1f + 1e-7f;
        p[2] = (float)(v / 5) * 1.7f - 1234.5678f;
        m->normals[3 * v] = sinf((float)v);
        m->normals[3 * v + 1] = cosf((float)v) * 0.5f;
        m->normals[3 * v + 2] = 0.1f * (float)v;
        m->texcoords[2 * v] = (float)v / 9.0f;
        m->texcoords[2 * v + 1] = 0.3f + 0.07f * (float)v;
        m->colors[4 * v] = (float)v / 9.0f;
        m->colors[4 * v + 1] = 1.0f - (float)v / 9.0f;
        m->colors[4 * v + 2] = 0.25f;
        m->colors[4 * v + 3] = 1.0f;
    }
    memcpy(m->face_offsets, prism_offsets, sizeof prism_offsets);
    memcpy(m->indices, prism_faces, sizeof prism_faces);
}

typedef struct format_case {
    const char* file;
    bool ascii;
    bool polygons;    /* else fan-triangulated */
    bool shared;      /* vertices kept (else three per triangle: STL) */
    uint32_t attribs; /* what comes back */
    double color_tol, texcoord_tol;
} format_case;

#define ALL (ADV_MESH_NORMALS | ADV_MESH_TEXCOORDS | ADV_MESH_COLORS)
static const format_case formats[] = {
    { "rt.obj", false, true, true, ALL, 0.0, 0.0 },
    { "rt.ply", false, true, true, ALL, 0.5 / 255 + 1e-7, 0.0 },
    { "rt_ascii.ply", true, true, true, ALL, 0.5 / 255 + 1e-7, 0.0 },
    { "rt.stl", false, false, false, 0, 0.0, 0.0 },
    { "rt_ascii.stl", true, false, false, 0, 0.0, 0.0 },
    { "rt.off", false, true, true, ALL, 0.0, 0.0 },
    { "rt.gltf", false, false, true, ALL, 0.0, 1e-7 }, /* v is flipped twice */
    { "RT.GLB", false, false, true, ALL, 0.0, 1e-7 },
};

/* The fan triangulation (0, i, i + 1) of every face. */
static void fan(const adv_mesh* m, uint32_t* out)
{
    size_t k = 0;
    for (size_t f = 0; f < m->face_count; f++)
        for (uint32_t i = 1; i + 1 < adv_mesh_face_size(m, f); i++) {
            out[k++] = adv_mesh_face(m, f)[0];
            out[k++] = adv_mesh_face(m, f)[i];
            out[k++] = adv_mesh_face(m, f)[i + 1];
        }
}

static void check_round_trip(const format_case* fc, const adv_mesh* m, const adv_mesh* b)
{
    size_t tris = adv_mesh_triangle_count(m);
    assert_int_equal(adv_mesh_attribs_of(b), fc->attribs);
    if (fc->polygons) {
        assert_int_equal(b->vertex_count, m->vertex_count);
        assert_same_faces(b, m);
    } else {
        uint32_t* want = malloc(3 * tris * sizeof *want);
        assert_non_null(want);
        fan(m, want);
        assert_int_equal(b->face_count, tris);
        for (size_t f = 0; f < tris; f++)
            assert_int_equal(adv_mesh_face_size(b, f), 3);
        if (fc->shared) {
            assert_int_equal(b->vertex_count, m->vertex_count);
            assert_memory_equal(b->indices, want, 3 * tris * sizeof *want);
        } else { /* STL: corner c of the file is vertex c, at the fan corner's position */
            assert_int_equal(b->vertex_count, 3 * tris);
            for (size_t c = 0; c < 3 * tris; c++) {
                assert_int_equal(b->indices[c], c);
                assert_floats_close(b->positions + 3 * c, m->positions + 3 * (size_t)want[c], 3,
                                    0.0, "STL position");
            }
        }
        free(want);
        if (!fc->shared)
            return;
    }
    size_t v = m->vertex_count;
    char what[64];
    snprintf(what, sizeof what, "%s position", fc->file);
    assert_floats_close(b->positions, m->positions, 3 * v, 0.0, what);
    snprintf(what, sizeof what, "%s normal", fc->file);
    if (fc->attribs & ADV_MESH_NORMALS)
        assert_floats_close(b->normals, m->normals, 3 * v, 0.0, what);
    snprintf(what, sizeof what, "%s texcoord", fc->file);
    if (fc->attribs & ADV_MESH_TEXCOORDS)
        assert_floats_close(b->texcoords, m->texcoords, 2 * v, fc->texcoord_tol, what);
    snprintf(what, sizeof what, "%s colour", fc->file);
    if (fc->attribs & ADV_MESH_COLORS)
        assert_floats_close(b->colors, m->colors, 4 * v, fc->color_tol, what);
}

static void test_round_trip_every_format(void** state)
{
    (void)state;
    setup_log();
    char* dir = fresh_dir("round_trip");
    adv_mesh m;
    make_prism(&m);
    for (size_t i = 0; i < sizeof formats / sizeof formats[0]; i++) {
        const format_case* fc = &formats[i];
        char* path = join(dir, fc->file);
        adv_test_log_clear();
        assert_int_equal(adv_mesh_save(path, &m, &(adv_mesh_save_desc){ .ascii = fc->ascii }),
                         ADV_OK);
        adv_mesh b, c;
        adv_result r = adv_mesh_load(&b, path, NULL);
        if (r != ADV_OK)
            fail_msg("%s: %s", fc->file, adv_result_string(r));
        assert_int_equal(adv_test_log_error_count(), 0);
        check_round_trip(fc, &m, &b);
        /* load -> save -> load: the second file loads as the first did. */
        char* again = join(dir, fc->file);
        again[strlen(again) - strlen(strrchr(fc->file, '.'))] = 0;
        char* path2 = malloc(strlen(again) + 16);
        sprintf(path2, "%s.2%s", again, strrchr(fc->file, '.'));
        assert_int_equal(adv_mesh_save(path2, &b, &(adv_mesh_save_desc){ .ascii = fc->ascii }),
                         ADV_OK);
        assert_int_equal(adv_mesh_load(&c, path2, NULL), ADV_OK);
        assert_int_equal(c.vertex_count, b.vertex_count);
        assert_same_faces(&c, &b);
        assert_floats_close(c.positions, b.positions, 3 * b.vertex_count, 0.0, "position");
        assert_floats_close(c.normals, b.normals, 3 * b.vertex_count, 0.0, "normal");
        assert_floats_close(c.texcoords, b.texcoords, 2 * b.vertex_count, fc->texcoord_tol,
                            "texcoord");
        assert_floats_close(c.colors, b.colors, 4 * b.vertex_count, 0.0, "colour");
        adv_mesh_deinit(&b);
        adv_mesh_deinit(&c);
        free(again);
        free(path2);
        free(path);
    }
    /* The formats that can hold only some attributes drop the rest. */
    assert_int_equal(count_entries(dir), 2 * (int)(sizeof formats / sizeof formats[0]));
    adv_mesh_deinit(&m);
    free(dir);
}

/* Each model through its own format again gives the same mesh. */
static void test_round_trip_models(void** state)
{
    (void)state;
    setup_log();
    char* dir = fresh_dir("models");
    int n;
    char** names = list_meshes("mesh", &n);
    for (int i = 0; i < n; i++) {
        char* path = data_path("mesh", names[i]);
        char* out = join(dir, names[i]);
        adv_mesh a, b;
        assert_int_equal(adv_mesh_load(&a, path, NULL), ADV_OK);
        bool ascii = strstr(names[i], "ascii") != NULL;
        assert_int_equal(adv_mesh_save(out, &a, &(adv_mesh_save_desc){ .ascii = ascii }), ADV_OK);
        assert_int_equal(adv_mesh_load(&b, out, NULL), ADV_OK);
        assert_int_equal(b.vertex_count, a.vertex_count);
        assert_int_equal(adv_mesh_attribs_of(&b), adv_mesh_attribs_of(&a));
        assert_same_faces(&b, &a);
        size_t v = a.vertex_count;
        assert_floats_close(b.positions, a.positions, 3 * v, 0.0, names[i]);
        assert_floats_close(b.normals, a.normals, 3 * v, 0.0, names[i]);
        assert_floats_close(b.texcoords, a.texcoords, 2 * v, 1e-7, names[i]);
        assert_floats_close(b.colors, a.colors, 4 * v, 0.0, names[i]);
        adv_mesh_deinit(&a);
        adv_mesh_deinit(&b);
        free(out);
        free(path);
    }
    free_names(names, n);
    free(dir);
}

/* ---- load options and format details ----------------------------------------------------- */

static adv_result load_text(const char* text, const char* name, adv_mesh* m,
                            const adv_mesh_load_desc* desc)
{
    adv_test_log_clear();
    return adv_mesh_load_memory(m, text, strlen(text), name, desc);
}

static void test_join_identical_vertices(void** state)
{
    (void)state;
    setup_log();
    adv_mesh m;
    char* path = data_path("mesh", "tetra_binary.stl");
    const adv_mesh_load_desc join = { .join_identical_vertices = true };
    assert_int_equal(adv_mesh_load(&m, path, &join), ADV_OK);
    /* 12 corners, 4 positions, first occurrences in order: 0, 2, 1, 3 of the tetrahedron. */
    assert_int_equal(m.vertex_count, 4);
    static const int order[4] = { 0, 2, 1, 3 };
    for (int v = 0; v < 4; v++)
        assert_floats_close(m.positions + 3 * v, tetra[order[v]], 3, 0.0, "joined position");
    for (int c = 0; c < 12; c++)
        assert_floats_close(m.positions + 3 * m.indices[c], tetra[tetra_faces[c]], 3, 0.0,
                            "corner");
    adv_mesh_deinit(&m);
    free(path);

    /* Attributes count: the 24 corners of cube_attribs differ in normal or texcoord. */
    path = data_path("mesh", "cube_attribs.obj");
    assert_int_equal(adv_mesh_load(&m, path, &join), ADV_OK);
    assert_int_equal(m.vertex_count, 24);
    adv_mesh_deinit(&m);
    free(path);

    /* -0 and 0 are one value; an unused duplicate goes too. */
    assert_int_equal(
        load_text("v 0 0 0\nv -0 0 0\nv 1 0 0\nv 0 1 0\nv 1 0 0\nf 2 3 4\n", "zero.obj", &m, &join),
        ADV_OK);
    assert_int_equal(m.vertex_count, 3);
    static const uint32_t want[3] = { 0, 1, 2 };
    assert_memory_equal(m.indices, want, sizeof want);
    adv_mesh_deinit(&m);
}

/* Vertex a of m and vertex b equal in every kept component, as floats (so 0 == -0). */
static bool equal_vertices(const adv_mesh* m, size_t a, size_t b)
{
    const float* arrays[] = { m->positions, m->normals, m->texcoords, m->colors };
    const size_t widths[] = { 3, 3, 2, 4 };
    for (int k = 0; k < 4; k++)
        for (size_t i = 0; arrays[k] && i < widths[k]; i++)
            if (arrays[k][widths[k] * a + i] != arrays[k][widths[k] * b + i])
                return false;
    return true;
}

/* Every data mesh loaded joined equals the plain load joined by brute force (each vertex into
 * the first one equal to it, the kept vertices in order, faces as they were, renumbered). */
static void test_join_matches_brute_force(void** state)
{
    (void)state;
    setup_log();
    int n;
    char** names = list_meshes("mesh", &n);
    assert_true(n >= 10);
    size_t merged = 0;
    for (int i = 0; i < n; i++) {
        char* path = data_path("mesh", names[i]);
        adv_mesh plain, joined;
        assert_int_equal(adv_mesh_load(&plain, path, NULL), ADV_OK);
        assert_int_equal(
            adv_mesh_load(&joined, path, &(adv_mesh_load_desc){ .join_identical_vertices = true }),
            ADV_OK);
        size_t nv = plain.vertex_count, kept = 0;
        uint32_t* to = malloc(nv * sizeof *to);
        assert_non_null(to);
        for (size_t v = 0; v < nv; v++) {
            size_t u = 0;
            while (!equal_vertices(&plain, u, v))
                u++;
            to[v] = u == v ? (uint32_t)kept++ : to[u];
            if (u == v) {
                assert_true(to[v] < joined.vertex_count);
                assert_memory_equal(joined.positions + 3 * to[v], plain.positions + 3 * v, 12);
            }
        }
        assert_int_equal(joined.vertex_count, kept);
        assert_int_equal(adv_mesh_attribs_of(&joined), adv_mesh_attribs_of(&plain));
        for (size_t v = 0; v < nv; v++) {
            if (plain.normals)
                assert_memory_equal(joined.normals + 3 * to[v], plain.normals + 3 * v, 12);
            if (plain.texcoords)
                assert_memory_equal(joined.texcoords + 2 * to[v], plain.texcoords + 2 * v, 8);
            if (plain.colors)
                assert_memory_equal(joined.colors + 4 * to[v], plain.colors + 4 * v, 16);
        }
        for (size_t c = 0; c < plain.face_offsets[plain.face_count]; c++)
            plain.indices[c] = to[plain.indices[c]];
        assert_same_faces(&joined, &plain);
        merged += nv - kept;
        free(to);
        adv_mesh_deinit(&plain);
        adv_mesh_deinit(&joined);
        free(path);
    }
    assert_true(merged > 0);
    free_names(names, n);
}

static void test_obj_details(void** state)
{
    (void)state;
    setup_log();
    adv_mesh m;
    /* An unused v line is a vertex; relative indices; a continued line; w ignored. */
    assert_int_equal(
        load_text("v 0 0 0\nv 1 0 0 0.5\nv 0 1 0\nv 5 5 5\nf -4 -3 \\\n -2\n", "a.obj", &m, NULL),
        ADV_OK);
    assert_int_equal(m.vertex_count, 4);
    assert_int_equal(m.face_count, 1);
    static const uint32_t tri[3] = { 0, 1, 2 };
    assert_memory_equal(m.indices, tri, sizeof tri);
    assert_true(m.positions[3] == 1.0f && m.positions[9] == 5.0f);
    adv_mesh_deinit(&m);

    /* Forward references, comments, CRLF, colours; lines and points are skipped (warning). */
    assert_int_equal(load_text("# c\r\nf 1 2 3 # face\r\nl 1 2\r\nv 0 0 0 1 0 0\r\n"
                               "v 1 0 0 0 1 0\r\nv 0 1 0 0 0 1\r\n",
                               "b.obj", &m, NULL),
                     ADV_OK);
    assert_int_equal(m.vertex_count, 3);
    assert_non_null(m.colors);
    const float c1[4] = { 0, 1, 0, 1 };
    assert_floats_close(m.colors + 4, c1, 4, 0.0, "colour");
    assert_true(adv_test_log_contains("b.obj: 1 line and point elements skipped"));
    adv_mesh_deinit(&m);

    /* Texture coordinates on some corners only: dropped, with a warning; no error. */
    assert_int_equal(
        load_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3\n", "c.obj", &m, NULL), ADV_OK);
    assert_null(m.texcoords);
    assert_int_equal(m.vertex_count, 3);
    assert_int_equal(adv_test_log_error_count(), 0);
    assert_true(adv_test_log_contains("c.obj: some face corners have no texture coordinate"));
    adv_mesh_deinit(&m);
}

static void test_off_ply_stl_details(void** state)
{
    (void)state;
    setup_log();
    adv_mesh m;
    /* Counts glued to the keyword (a known writer bug), 4OFF, normals and texcoords. */
    assert_int_equal(load_text("OFF3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "a.off", &m, NULL),
                     ADV_OK);
    assert_int_equal(m.vertex_count, 3);
    adv_mesh_deinit(&m);
    assert_int_equal(load_text("STN4OFF 3 1 0\n# w = 2\n2 0 0 2 0 0 1 0.5 0.25\n"
                               "4 0 0 2 0 0 1 1 0\n0 2 0 2 0 0 1 0 1\n3 0 1 2 1 0 0\n",
                               "b.off", &m, NULL),
                     ADV_OK);
    const float p1[3] = { 2, 0, 0 }, t0[2] = { 0.5f, 0.25f }, n0[3] = { 0, 0, 1 };
    assert_floats_close(m.positions + 3, p1, 3, 0.0, "position");
    assert_floats_close(m.texcoords, t0, 2, 0.0, "texcoord");
    assert_floats_close(m.normals, n0, 3, 0.0, "normal");
    adv_mesh_deinit(&m);

    /* PLY with CRLF lines, comments, obj_info, an int coordinate and vertex_index. */
    assert_int_equal(load_text("ply\r\nformat ascii 1.0\r\ncomment hi\r\nobj_info x\r\n"
                               "element vertex 3\r\nproperty int x\r\nproperty float y\r\n"
                               "property float z\r\nelement face 1\r\n"
                               "property list uchar uint vertex_index\r\nend_header\r\n"
                               "0 0 0\r\n7 0 0\r\n0 1 0\r\n3 0 1 2\r\n",
                               "a.ply", &m, NULL),
                     ADV_OK);
    assert_true(m.positions[3] == 7.0f);
    adv_mesh_deinit(&m);

    /* Two solids in one ASCII STL, keywords in capitals. */
    assert_int_equal(load_text("SOLID a\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 0\n"
                               "VERTEX 1 0 0\nVERTEX 0 1 0\nENDLOOP\nENDFACET\nENDSOLID a\n"
                               "solid b\nfacet normal 0 0 0\nouter loop\nvertex 0 0 1\n"
                               "vertex 1 0 1\nvertex 0 1 1\nendloop\nendfacet\nendsolid b\n",
                               "a.stl", &m, NULL),
                     ADV_OK);
    assert_int_equal(m.face_count, 2);
    assert_true(m.positions[3 * 5 + 2] == 1.0f);
    adv_mesh_deinit(&m);
}

static void test_format_names_and_detection(void** state)
{
    (void)state;
    setup_log();
    assert_int_equal(adv_mesh_format_from_path("a/b.OBJ"), ADV_MESH_FORMAT_OBJ);
    assert_int_equal(adv_mesh_format_from_path("x.Ply"), ADV_MESH_FORMAT_PLY);
    assert_int_equal(adv_mesh_format_from_path("x.stl"), ADV_MESH_FORMAT_STL);
    assert_int_equal(adv_mesh_format_from_path("x.off"), ADV_MESH_FORMAT_OFF);
    assert_int_equal(adv_mesh_format_from_path("x.gltf"), ADV_MESH_FORMAT_GLTF);
    assert_int_equal(adv_mesh_format_from_path("x.glb"), ADV_MESH_FORMAT_GLB);
    assert_int_equal(adv_mesh_format_from_path("x.dae"), ADV_MESH_FORMAT_AUTO);
    assert_int_equal(adv_mesh_format_from_path("dir.obj/x"), ADV_MESH_FORMAT_AUTO);
    assert_int_equal(adv_mesh_format_from_path(".obj"), ADV_MESH_FORMAT_AUTO);
    assert_string_equal(adv_mesh_format_name(ADV_MESH_FORMAT_GLB), "glb");
    assert_string_equal(adv_mesh_format_name(ADV_MESH_FORMAT_AUTO), "auto");
    assert_string_equal(adv_mesh_format_name(ADV_MESH_FORMAT_ASSIMP), "assimp");
    assert_string_equal(adv_mesh_format_name((adv_mesh_format)99), "unknown");

    /* The desc's format wins over the extension. */
    adv_mesh m;
    const char* off = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    assert_int_equal(
        load_text(off, "looks.obj", &m, &(adv_mesh_load_desc){ .format = ADV_MESH_FORMAT_OFF }),
        ADV_OK);
    assert_int_equal(m.face_count, 1);
    adv_mesh_deinit(&m);
    /* Binary content with no telling name is no format. */
    static const char junk[8] = { 1, 2, 3, 0, 5, 6, 7, 8 };
    adv_test_log_clear();
    expect_failure(adv_mesh_load_memory(&m, junk, sizeof junk, "junk", NULL), &m,
                   ADV_ERR_UNSUPPORTED, "junk", "unknown mesh format");

    /* Other formats of assimp, by extension: a Collada triangle. */
    const char* dae =
        "<?xml version=\"1.0\"?><COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" "
        "version=\"1.4.1\"><library_geometries><geometry id=\"g\"><mesh><source id=\"p\">"
        "<float_array id=\"pa\" count=\"9\">0 0 0 1 0 0 0 1 0</float_array><technique_common>"
        "<accessor source=\"#pa\" count=\"3\" stride=\"3\"><param name=\"X\" type=\"float\"/>"
        "<param name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/></accessor>"
        "</technique_common></source><vertices id=\"v\"><input semantic=\"POSITION\" "
        "source=\"#p\"/></vertices><polylist count=\"1\"><input semantic=\"VERTEX\" "
        "source=\"#v\" offset=\"0\"/><vcount>3</vcount><p>0 1 2</p></polylist></mesh>"
        "</geometry></library_geometries><library_visual_scenes><visual_scene id=\"s\"><node>"
        "<instance_geometry url=\"#g\"/></node></visual_scene></library_visual_scenes><scene>"
        "<instance_visual_scene url=\"#s\"/></scene></COLLADA>";
    adv_result r = load_text(dae, "tri.dae", &m, NULL);
    if (r != ADV_OK)
        fail_msg("tri.dae: %s", adv_result_string(r));
    assert_int_equal(m.face_count, 1);
    assert_int_equal(m.vertex_count, 3);
    adv_mesh_deinit(&m);
}

static void test_size_cap(void** state)
{
    (void)state;
    setup_log();
    char* path = data_path("mesh", "prism.off");
    adv_mesh m;
    const adv_mesh_load_desc small = { .max_file_size = 100 };
    adv_test_log_clear();
    expect_failure(adv_mesh_load(&m, path, &small), &m, ADV_ERR_LIMIT, path,
                   "exceeds the limit of 100 bytes (adv_mesh_load_desc.max_file_size)");
    size_t size;
    uint8_t* bytes = load_file(path, &size);
    adv_test_log_clear();
    expect_failure(adv_mesh_load_memory(&m, bytes, size, "prism", &small), &m, ADV_ERR_LIMIT,
                   "prism", "file of 178 bytes exceeds the limit of 100 bytes");
    assert_int_equal(adv_mesh_load(&m, path, &(adv_mesh_load_desc){ .max_file_size = 178 }),
                     ADV_OK);
    adv_mesh_deinit(&m);
    free(bytes);
    free(path);

    adv_test_log_clear();
    expect_failure(adv_mesh_load(&m, "/no/such/file.obj", NULL), &m, ADV_ERR_IO,
                   "/no/such/file.obj", "cannot open: No such file or directory");
    char* dir = data_path("mesh", ".");
    adv_test_log_clear();
    expect_failure(adv_mesh_load(&m, dir, NULL), &m, ADV_ERR_IO, dir, "is a directory");
    free(dir);
}

/* glTF buffers beside a file are read; from memory no other file is. */
static void test_gltf_external_buffer(void** state)
{
    (void)state;
    setup_log();
    char* dir = fresh_dir("external");
    float xyz[9] = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
    uint32_t idx[3] = { 0, 1, 2 };
    uint8_t bin[48];
    memcpy(bin, xyz, 36); /* little-endian hosts only, like the rest of this test data */
    memcpy(bin + 36, idx, 12);
    char* bin_path = join(dir, "tri.bin");
    write_file(bin_path, bin, sizeof bin);
    const char* json =
        "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
        "\"nodes\":[{\"mesh\":0}],\"meshes\":[{\"primitives\":[{\"attributes\":"
        "{\"POSITION\":0},\"indices\":1}]}],\"accessors\":[{\"bufferView\":0,"
        "\"componentType\":5126,\"count\":3,\"type\":\"VEC3\",\"min\":[0,0,0],\"max\":[1,1,0]},"
        "{\"bufferView\":1,\"componentType\":5125,\"count\":3,\"type\":\"SCALAR\"}],"
        "\"bufferViews\":[{\"buffer\":0,\"byteLength\":36},{\"buffer\":0,\"byteOffset\":36,"
        "\"byteLength\":12}],\"buffers\":[{\"byteLength\":48,\"uri\":\"tri.bin\"}]}";
    char* path = join(dir, "tri.gltf");
    write_file(path, json, strlen(json));
    adv_mesh m;
    adv_test_log_clear();
    assert_int_equal(adv_mesh_load(&m, path, NULL), ADV_OK);
    assert_int_equal(m.vertex_count, 3);
    assert_floats_close(m.positions, xyz, 9, 0.0, "position");
    adv_mesh_deinit(&m);
    /* The buffer counts against the cap. */
    adv_test_log_clear();
    expect_failure(adv_mesh_load(&m, path, &(adv_mesh_load_desc){ .max_file_size = 480 }), &m,
                   ADV_ERR_FORMAT, path, "could not open referenced file \"tri.bin\"");
    adv_test_log_clear();
    expect_failure(load_text(json, "tri.gltf", &m, NULL), &m, ADV_ERR_FORMAT, "tri.gltf",
                   "assimp: GLTF: could not open referenced file \"tri.bin\"");
    free(path);
    free(bin_path);
    free(dir);
}

static void test_allocator_gets_everything_back(void** state)
{
    (void)state;
    setup_log();
    int n;
    char** names = list_meshes("mesh", &n);
    for (int i = 0; i < n; i++) {
        adv_test_counting c = { 0, 0 };
        adv_allocator a = adv_test_counting_allocator(&c);
        char* path = data_path("mesh", names[i]);
        adv_mesh m;
        assert_int_equal(adv_mesh_load(&m, path,
                                       &(adv_mesh_load_desc){ .allocator = &a,
                                                              .join_identical_vertices = true }),
                         ADV_OK);
        assert_ptr_equal(m.allocator, &a);
        assert_true(c.allocs > 0);
        adv_mesh_deinit(&m);
        if (c.allocs != c.frees)
            fail_msg("%s: %d allocations, %d frees", names[i], c.allocs, c.frees);
        free(path);
    }
    free_names(names, n);
}

/* Every allocation of a joined load failing in turn, for every data mesh: out of memory,
 * one message, the mesh zeroed, nothing leaked; then it loads. */
static void test_out_of_memory_every_allocation(void** state)
{
    (void)state;
    setup_log();
    int n;
    char** names = list_meshes("mesh", &n);
    for (int i = 0; i < n; i++) {
        char* path = data_path("mesh", names[i]);
        adv_result r = ADV_ERR_OUT_OF_MEMORY;
        int budget = 0;
        for (; r != ADV_OK && budget < 200; budget++) {
            adv_test_failing f = { .budget = budget };
            adv_allocator a = adv_test_failing_allocator(&f);
            adv_mesh m;
            adv_test_log_clear();
            r = adv_mesh_load(
                &m, path,
                &(adv_mesh_load_desc){ .allocator = &a, .join_identical_vertices = true });
            if (r != ADV_OK) {
                if (r != ADV_ERR_OUT_OF_MEMORY)
                    fail_msg("%s, budget %d: %s", names[i], budget, adv_result_string(r));
                assert_null(m.positions);
                if (adv_test_log_error_count() != 1 || !adv_test_log_contains("out of memory"))
                    fail_msg("%s, budget %d: %d error messages", names[i], budget,
                             adv_test_log_error_count());
            }
            adv_mesh_deinit(&m);
            if (f.live != 0)
                fail_msg("%s, budget %d: %d blocks leaked", names[i], budget, f.live);
        }
        if (r != ADV_OK)
            fail_msg("%s: no load within 200 allocations", names[i]);
        assert_true(budget > 3);
        free(path);
    }
    free_names(names, n);
    adv_test_log_clear();
}

static void test_numbers_ignore_the_locale(void** state)
{
    (void)state;
    setup_log();
    static const char* const comma_locales[] = { "de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8",
                                                 "de_DE", NULL };
    const char* got = NULL;
    for (int i = 0; comma_locales[i] && !got; i++)
        got = setlocale(LC_NUMERIC, comma_locales[i]);
    if (!got) {
        setlocale(LC_NUMERIC, "C");
        /* CTest builds de_DE.UTF-8 into the build tree (LOCPATH): never silently skipped. */
        fail_msg("no locale with a decimal comma (set LOCPATH to a localedef'd de_DE.UTF-8)");
    }
    adv_mesh m;
    adv_result r = load_text("v 0.5 0 0\nv 1 0 0\nv 0 1.25 0\nf 1 2 3\n", "l.obj", &m, NULL);
    char* dir = fresh_dir("locale");
    char* path = join(dir, "l.obj");
    adv_result w = r == ADV_OK ? adv_mesh_save(path, &m, NULL) : r;
    size_t size = 0;
    uint8_t* text = w == ADV_OK ? load_file(path, &size) : NULL;
    setlocale(LC_NUMERIC, "C");
    assert_int_equal(r, ADV_OK);
    assert_true(m.positions[0] == 0.5f && m.positions[7] == 1.25f);
    assert_int_equal(w, ADV_OK);
    assert_non_null(text);
    assert_non_null(strstr((char*)text, "v 0.5 0 0\n"));
    free(text);
    adv_mesh_deinit(&m);
    free(path);
    free(dir);
}

/* ---- saving ------------------------------------------------------------------------------ */

static void test_save_errors_leave_nothing(void** state)
{
    (void)state;
    setup_log();
    char* dir = fresh_dir("save_errors");
    adv_mesh m;
    make_prism(&m);

    adv_test_log_clear();
    assert_int_equal(adv_mesh_save("/no/dir/x.obj", &m, NULL), ADV_ERR_IO);
    assert_true(adv_test_log_contains("/no/dir/x.obj: cannot create temporary file"));

    char* path = join(dir, "x.dae");
    adv_test_log_clear();
    assert_int_equal(adv_mesh_save(path, &m, NULL), ADV_ERR_UNSUPPORTED);
    assert_true(adv_test_log_contains("cannot tell the mesh format from the extension '.dae'"));
    adv_test_log_clear();
    assert_int_equal(
        adv_mesh_save(path, &m, &(adv_mesh_save_desc){ .format = ADV_MESH_FORMAT_ASSIMP }),
        ADV_ERR_UNSUPPORTED);
    assert_int_equal(adv_test_log_error_count(), 1);
    free(path);

    /* An invalid mesh is refused before anything is created. */
    path = join(dir, "bad.ply");
    m.positions[4] = NAN;
    adv_test_log_clear();
    assert_int_equal(adv_mesh_save(path, &m, NULL), ADV_ERR_INVALID_ARGUMENT);
    assert_int_equal(adv_test_log_error_count(), 1);
    assert_true(adv_test_log_contains("bad.ply: vertex 1 has a position that is not finite"));
    m.positions[4] = 0.0f;
    m.indices[3] = 10;
    adv_test_log_clear();
    assert_int_equal(adv_mesh_save(path, &m, NULL), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("bad.ply: face 0 index 3 is 10, but there are 10 vertices"));
    m.indices[3] = 1;
    assert_false(file_exists(path));
    assert_int_equal(count_entries(dir), 0);
    free(path);

    /* The format can come from the desc whatever the name. */
    path = join(dir, "mesh.txt");
    const adv_mesh_save_desc as_off = { .format = ADV_MESH_FORMAT_OFF };
    assert_int_equal(adv_mesh_save(path, &m, &as_off), ADV_OK);
    adv_mesh b;
    const adv_mesh_load_desc from_off = { .format = ADV_MESH_FORMAT_OFF };
    assert_int_equal(adv_mesh_load(&b, path, &from_off), ADV_OK);
    assert_same_faces(&b, &m);
    adv_mesh_deinit(&b);
    /* And from the content when the name tells nothing. */
    assert_int_equal(adv_mesh_load(&b, path, NULL), ADV_OK);
    assert_same_faces(&b, &m);
    adv_mesh_deinit(&b);
    free(path);
    adv_mesh_deinit(&m);
    free(dir);
}

/* A save that fails half way (the file size limit, like a full disk) returns ADV_ERR_IO,
 * keeps the old file and leaves no temporary, in every format. */
static void test_failed_save_keeps_old_file(void** state)
{
    (void)state;
    setup_log();
    char* dir = fresh_dir("fsize");
    /* A mesh large enough to pass any buffering: 40000 triangles. */
    adv_mesh big;
    assert_int_equal(adv_mesh_init(&big, 3 * 40000, ADV_MESH_NORMALS, 40000, 3 * 40000, NULL),
                     ADV_OK);
    for (size_t i = 0; i < 9 * 40000; i++)
        big.positions[i] = (float)i * 0.001f;
    for (size_t i = 0; i < 3 * 40000; i++)
        big.indices[i] = (uint32_t)i;
    adv_mesh_set_uniform_faces(&big, 3);
    adv_mesh small;
    make_prism(&small);
    static const char* const files[] = { "f.obj", "f.ply", "f.stl", "f.off", "f.gltf", "f.glb" };
    struct rlimit old;
    assert_int_equal(getrlimit(RLIMIT_FSIZE, &old), 0);
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        char* path = join(dir, files[i]);
        assert_int_equal(adv_mesh_save(path, &small, NULL), ADV_OK);
        size_t n0, n1;
        uint8_t* before = load_file(path, &n0);
        void (*old_handler)(int) = signal(SIGXFSZ, SIG_IGN);
        struct rlimit lim = { 64 * 1024, old.rlim_max };
        assert_int_equal(setrlimit(RLIMIT_FSIZE, &lim), 0);
        adv_test_log_clear();
        adv_result r = adv_mesh_save(path, &big, NULL);
        setrlimit(RLIMIT_FSIZE, &old);
        signal(SIGXFSZ, old_handler);
        assert_int_equal(r, ADV_ERR_IO);
        assert_int_equal(adv_test_log_error_count(), 1);
        assert_true(adv_test_log_contains(files[i]));
        uint8_t* after = load_file(path, &n1);
        assert_int_equal(n0, n1);
        assert_memory_equal(before, after, n0);
        assert_int_equal(count_entries(dir), (int)i + 1); /* no temporary */
        free(before);
        free(after);
        free(path);
    }
    adv_mesh_deinit(&big);
    adv_mesh_deinit(&small);
    free(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_corpus_every_file_rejected),
        cmocka_unit_test(test_models),
        cmocka_unit_test(test_models_from_memory_and_by_content),
        cmocka_unit_test(test_truncations_and_bit_flips),
        cmocka_unit_test(test_round_trip_every_format),
        cmocka_unit_test(test_round_trip_models),
        cmocka_unit_test(test_join_identical_vertices),
        cmocka_unit_test(test_join_matches_brute_force),
        cmocka_unit_test(test_obj_details),
        cmocka_unit_test(test_off_ply_stl_details),
        cmocka_unit_test(test_format_names_and_detection),
        cmocka_unit_test(test_size_cap),
        cmocka_unit_test(test_gltf_external_buffer),
        cmocka_unit_test(test_allocator_gets_everything_back),
        cmocka_unit_test(test_out_of_memory_every_allocation),
        cmocka_unit_test(test_numbers_ignore_the_locale),
        cmocka_unit_test(test_save_errors_leave_nothing),
        cmocka_unit_test(test_failed_save_keeps_old_file),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
