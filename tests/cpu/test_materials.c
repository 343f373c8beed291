/* Materials: the course's table (row count and order, values typed from it, ranges), lookup by
 * name, and GL's initial material. */
#include "advgl_test.h"

#include <advgl/materials.h>

#include <string.h>

static void assert_rgba(const float* v, float r, float g, float b, float a)
{
    assert_float_equal(v[0], r, 1e-7);
    assert_float_equal(v[1], g, 1e-7);
    assert_float_equal(v[2], b, 1e-7);
    assert_float_equal(v[3], a, 1e-7);
}

static void test_table_rows_in_course_order(void** st)
{
    (void)st;
    static const char* const names[] = {
        "brass",        "bronze",          "polished_bronze",
        "chrome",       "copper",          "polished_copper",
        "gold",         "polished_gold",   "pewter",
        "silver",       "polished_silver", "emerald",
        "jade",         "obsidian",        "pearl",
        "ruby",         "turquoise",       "black_plastic",
        "black_rubber",
    };
    size_t n = 0;
    const adv_named_material* t = adv_materials(&n);
    assert_non_null(t);
    assert_int_equal(n, sizeof names / sizeof names[0]);
    for (size_t i = 0; i < n; i++)
        assert_string_equal(t[i].name, names[i]);
}

static void test_spot_values_from_the_table(void** st)
{
    (void)st;
    const adv_material* m = adv_material_find("brass");
    assert_non_null(m);
    assert_rgba(m->ambient, 0.329412f, 0.223529f, 0.027451f, 1.0f);
    assert_rgba(m->diffuse, 0.780392f, 0.568627f, 0.113725f, 1.0f);
    assert_rgba(m->specular, 0.992157f, 0.941176f, 0.807843f, 1.0f);
    assert_float_equal(m->shininess, 27.8974f, 1e-5);

    m = adv_material_find("polished_gold");
    assert_non_null(m);
    assert_rgba(m->diffuse, 0.34615f, 0.3143f, 0.0903f, 1.0f);
    assert_float_equal(m->shininess, 83.2f, 1e-5);

    /* The gems carry the table's alpha in all three colours. */
    m = adv_material_find("emerald");
    assert_non_null(m);
    assert_rgba(m->ambient, 0.0215f, 0.1745f, 0.0215f, 0.55f);
    assert_rgba(m->specular, 0.633f, 0.727811f, 0.633f, 0.55f);
    assert_float_equal(m->shininess, 76.8f, 1e-5);

    m = adv_material_find("pearl");
    assert_non_null(m);
    assert_rgba(m->diffuse, 1.0f, 0.829f, 0.829f, 0.922f);
    assert_float_equal(m->shininess, 11.264f, 1e-5);

    m = adv_material_find("black_rubber");
    assert_non_null(m);
    assert_rgba(m->ambient, 0.02f, 0.02f, 0.02f, 1.0f);
    assert_rgba(m->specular, 0.4f, 0.4f, 0.4f, 1.0f);
    assert_float_equal(m->shininess, 10.0f, 1e-5);
}

static void test_ranges(void** st)
{
    (void)st;
    size_t n;
    const adv_named_material* t = adv_materials(&n);
    for (size_t i = 0; i < n; i++) {
        const adv_material* m = &t[i].material;
        const float* colours[] = { m->ambient, m->diffuse, m->specular, m->emission };
        for (int c = 0; c < 4; c++)
            for (int k = 0; k < 4; k++)
                assert_true(colours[c][k] >= 0.0f && colours[c][k] <= 1.0f);
        /* GL's range, and not a 0-1 fraction left unscaled: every row is above 1. */
        assert_true(m->shininess > 1.0f && m->shininess <= 128.0f);
        /* No emission column in the table: GL's default. */
        assert_rgba(m->emission, 0, 0, 0, 1);
        /* The names are lower case with '_'. */
        for (const char* p = t[i].name; *p; p++)
            assert_true((*p >= 'a' && *p <= 'z') || *p == '_');
    }
}

static void test_find(void** st)
{
    (void)st;
    size_t n;
    const adv_named_material* t = adv_materials(&n);
    for (size_t i = 0; i < n; i++)
        assert_ptr_equal(adv_material_find(t[i].name), &t[i].material);
    assert_null(adv_material_find("unobtainium"));
    assert_null(adv_material_find(""));
    assert_null(adv_material_find("Brass"));
    assert_null(adv_material_find("polished bronze"));
}

static void test_default_is_gl_initial_material(void** st)
{
    (void)st;
    adv_material m = adv_material_default();
    assert_rgba(m.ambient, 0.2f, 0.2f, 0.2f, 1.0f);
    assert_rgba(m.diffuse, 0.8f, 0.8f, 0.8f, 1.0f);
    assert_rgba(m.specular, 0.0f, 0.0f, 0.0f, 1.0f);
    assert_rgba(m.emission, 0.0f, 0.0f, 0.0f, 1.0f);
    assert_true(m.shininess == 0.0f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_rows_in_course_order),
        cmocka_unit_test(test_spot_values_from_the_table),
        cmocka_unit_test(test_ranges),
        cmocka_unit_test(test_find),
        cmocka_unit_test(test_default_is_gl_initial_material),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
