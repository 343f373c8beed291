/* The classic pipeline's per-fragment stages and its machinery: fog (three modes of three
 * coordinates) against its formula, user clip planes, the eight alpha functions, polygon
 * stipple's coverage and bit order, flat shading's provoking vertex, GL's initial state, the
 * variant key and cache (LRU eviction) and the GL state contract of begin and end. */
#include "classic_test.h"

/* ---- fog ---------------------------------------------------------------------------------- */

enum { FOG_SIZE = 64 };

/* A plane tilted away from the viewer under a perspective frustum: eye z from -1.25 at the
 * bottom of the picture to -5 at the top. In eye space: points with z = -2 - y. */
static const double fog_plane[4] = { 0.0, 1.0, 1.0, 2.0 }; /* y + z + 2 = 0 */

static dmat4 fog_projection(void) { return dm_frustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0); }

/* The eye point seen at pixel (i, j)'s centre on the plane. */
static void fog_point(int i, int j, double e[3])
{
    dmat4 inv = dm_inverse(fog_projection());
    double ndc[4] = { (i + 0.5) / (FOG_SIZE / 2.0) - 1.0, (j + 0.5) / (FOG_SIZE / 2.0) - 1.0, -1.0,
                      1.0 };
    double d[4];
    dm_apply(&inv, ndc, d); /* a point on the ray from the eye (origin) */
    double dir[3] = { d[0] / d[3], d[1] / d[3], d[2] / d[3] };
    double t =
        -fog_plane[3] / (fog_plane[0] * dir[0] + fog_plane[1] * dir[1] + fog_plane[2] * dir[2]);
    for (int k = 0; k < 3; k++)
        e[k] = dir[k] * t;
}

static double window_depth(const double e[3])
{
    dmat4 p = fog_projection();
    double h[4] = { e[0], e[1], e[2], 1.0 }, c[4];
    dm_apply(&p, h, c);
    return 0.5 * c[2] / c[3] + 0.5;
}

typedef struct fog_case {
    adv_fog_mode mode;
    adv_fog_coord coord;
    double density, start, end;
} fog_case;

static double ref_fog_factor(const fog_case* fc, const double e[3])
{
    double z = fc->coord == ADV_FOG_COORD_EYE_Z        ? fabs(e[2])
               : fc->coord == ADV_FOG_COORD_EYE_RADIAL ? sqrt(dot3(e, e))
                                                       : window_depth(e);
    double f = fc->mode == ADV_FOG_LINEAR ? (fc->end - z) / (fc->end - fc->start)
               : fc->mode == ADV_FOG_EXP  ? exp(-fc->density * z)
                                          : exp(-(fc->density * z) * (fc->density * z));
    return clampd(f, 0.0, 1.0);
}

static void test_fog_modes_and_coordinates(void** state)
{
    (void)state;
    /* Linear ranges that clamp at both ends of the picture; exp densities that vary. */
    const fog_case cases[] = {
        { ADV_FOG_LINEAR, ADV_FOG_COORD_EYE_Z, 0, 2.0, 4.5 },
        { ADV_FOG_EXP, ADV_FOG_COORD_EYE_Z, 0.3, 0, 0 },
        { ADV_FOG_EXP2, ADV_FOG_COORD_EYE_Z, 0.25, 0, 0 },
        { ADV_FOG_LINEAR, ADV_FOG_COORD_EYE_RADIAL, 0, 2.0, 5.5 },
        { ADV_FOG_EXP, ADV_FOG_COORD_EYE_RADIAL, 0.3, 0, 0 },
        { ADV_FOG_EXP2, ADV_FOG_COORD_EYE_RADIAL, 0.25, 0, 0 },
        { ADV_FOG_LINEAR, ADV_FOG_COORD_WINDOW_Z, 0, 0.3, 0.8 },
        { ADV_FOG_EXP, ADV_FOG_COORD_WINDOW_Z, 2.0, 0, 0 },
        { ADV_FOG_EXP2, ADV_FOG_COORD_WINDOW_Z, 1.5, 0, 0 },
    };
    const double color[4] = { 0.9, 0.2, 0.1, 0.6 }, fog[4] = { 0.1, 0.3, 0.8, 0.0 };
    /* The plane as a quad larger than the view: y from -0.9 to 3.5. */
    const float pos[] = { -4, -0.9f, -1.1f, 4, -0.9f, -1.1f, -4, 3.5f, -5.5f, 4, 3.5f, -5.5f };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        const fog_case* fc = &cases[c];
        adv_classic_state st;
        adv_classic_state_default(&st);
        dmat4 proj = fog_projection();
        dm_to_mat4(&proj, st.projection);
        dm_float4(st.color, color);
        dm_float4(st.fog_color, fog);
        st.fog = fc->mode;
        st.fog_coord = fc->coord;
        st.fog_density = (float)fc->density;
        st.fog_start = (float)fc->start;
        st.fog_end = (float)fc->end;
        adv_image img = { 0 }, expected = { 0 };
        classic_render(&classic, &st,
                       &(adv_gl_mesh_desc){ .positions = pos,
                                            .vertex_count = 4,
                                            .primitive = ADV_PRIM_TRIANGLE_STRIP },
                       FOG_SIZE, FOG_SIZE, ADV_COLOR_RGBA8, &img);
        assert_int_equal(adv_image_init(&expected, FOG_SIZE, FOG_SIZE, 4, ADV_PIXEL_F32, NULL),
                         ADV_OK);
        double f_lo = 1.0, f_hi = 0.0;
        for (int j = 0; j < FOG_SIZE; j++)
            for (int i = 0; i < FOG_SIZE; i++) {
                double e[3];
                fog_point(i, j, e);
                double f = ref_fog_factor(fc, e);
                f_lo = f < f_lo ? f : f_lo;
                f_hi = f > f_hi ? f : f_hi;
                for (int k = 0; k < 3; k++)
                    adv_image_set(&expected, (uint32_t)i, FOG_SIZE - 1u - (uint32_t)j, (uint32_t)k,
                                  (float)(f * color[k] + (1.0 - f) * fog[k]));
                adv_image_set(&expected, (uint32_t)i, FOG_SIZE - 1u - (uint32_t)j, 3,
                              (float)color[3]); /* fog leaves alpha */
            }
        assert_true(f_hi - f_lo > 0.3); /* the fog really varies over the picture */
        char name[64];
        snprintf(name, sizeof name, "classic-fog-%d-%d", (int)fc->mode, (int)fc->coord);
        adv_test_assert_images_close(name, &img, &expected, 2.0 / 255.0);
        adv_image_deinit(&img);
        adv_image_deinit(&expected);
    }
    adv_test_assert_no_gl_errors(adv_test_ctx(), "fog");
}

/* ---- clip planes --------------------------------------------------------------------------- */

enum { CLIP_SIZE = 64 };

static int count_drawn(const adv_image* img)
{
    int n = 0;
    for (uint32_t y = 0; y < img->height; y++)
        for (uint32_t x = 0; x < img->width; x++)
            n += adv_image_get(img, x, y, 3) > 0.0f;
    return n;
}

/* Draw a full-view quad with the planes; keep(x, y) says which window pixels remain. */
static void check_clip(const adv_classic_state* st, bool (*keep)(int x, int y), const char* what)
{
    float pos[12], tc[8];
    adv_gl_mesh_desc quad = fullscreen_quad(pos, tc, 0.0f);
    adv_image img = { 0 };
    classic_render(&classic, st, &quad, CLIP_SIZE, CLIP_SIZE, ADV_COLOR_RGBA8, &img);
    for (int y = 0; y < CLIP_SIZE; y++)
        for (int x = 0; x < CLIP_SIZE; x++)
            if ((px(&img, x, y, 3) > 0.0) != keep(x, y)) {
                adv_test_save_failure(what, &img, NULL, 0);
                fail_msg("%s: window pixel (%d, %d) is %s", what, x, y,
                         keep(x, y) ? "clipped" : "kept");
            }
    adv_image_deinit(&img);
}

static bool right_half(int x, int y)
{
    (void)y;
    return x >= CLIP_SIZE / 2;
}

static bool upper_half(int x, int y)
{
    (void)x;
    return y >= CLIP_SIZE / 2;
}

static bool upper_right_quarter(int x, int y) { return right_half(x, y) && upper_half(x, y); }

static bool right_of_quarter(int x, int y)
{
    (void)y;
    return x >= CLIP_SIZE * 5 / 8; /* eye x >= 0.25 */
}

static void test_clip_planes(void** state)
{
    (void)state;
    mat4 identity, rot, shift;
    glm_mat4_identity(identity);
    dmat4 r = dm_rotate(90.0, 0, 0, 1), s = dm_translate(0.25, 0, 0);
    dm_to_mat4(&r, rot);
    dm_to_mat4(&s, shift);
    const float x_positive[4] = { 1, 0, 0, 0 };
    adv_classic_state st;

    /* x >= 0 through the middle of the quad: exactly half of its 64 x 64 pixels. */
    adv_classic_state_default(&st);
    adv_classic_set_clip_plane(&st, 0, x_positive, identity);
    check_clip(&st, right_half, "classic-clip-half");

    /* The same plane on plane 5 alone (the variant writes 6 distances). */
    adv_classic_state_default(&st);
    adv_classic_set_clip_plane(&st, 5, x_positive, identity);
    check_clip(&st, right_half, "classic-clip-plane5");

    /* Set under a rotation of 90 degrees about z, which takes x to y: the plane is
     * transformed by the inverse, so the points kept are those whose rotated-back x is >= 0,
     * i.e. eye y >= 0. */
    adv_classic_state_default(&st);
    adv_classic_set_clip_plane(&st, 1, x_positive, rot);
    check_clip(&st, upper_half, "classic-clip-rotated");

    /* Set under a translation by +0.25 in x: kept where eye x - 0.25 >= 0. */
    adv_classic_state_default(&st);
    adv_classic_set_clip_plane(&st, 7, x_positive, shift);
    check_clip(&st, right_of_quarter, "classic-clip-translated");

    /* Two planes together, a disabled one between them ignored. */
    adv_classic_state_default(&st);
    adv_classic_set_clip_plane(&st, 2, x_positive, identity);
    adv_classic_set_clip_plane(&st, 4, (float[4]){ 0, 1, 0, 0 }, identity);
    st.clip_enabled[4] = false;
    adv_classic_set_clip_plane(&st, 6, x_positive, rot);
    check_clip(&st, upper_right_quarter, "classic-clip-two");
    adv_test_assert_no_gl_errors(adv_test_ctx(), "clip planes");
}

/* ---- alpha test --------------------------------------------------------------------------- */

static bool ref_compare(adv_compare f, double a, double ref)
{
    switch (f) {
    case ADV_COMPARE_ALWAYS: return true;
    case ADV_COMPARE_NEVER: return false;
    case ADV_COMPARE_LESS: return a < ref;
    case ADV_COMPARE_EQUAL: return a == ref;
    case ADV_COMPARE_LEQUAL: return a <= ref;
    case ADV_COMPARE_GREATER: return a > ref;
    case ADV_COMPARE_NOTEQUAL: return a != ref;
    case ADV_COMPARE_GEQUAL: return a >= ref;
    }
    return false;
}

static void test_alpha_functions(void** state)
{
    (void)state;
    /* Five texels of alpha 0, 1/4, 1/2, 3/4, 1 (exact in float), white, replacing the colour. */
    enum { N = 5 };
    float texels[4 * N];
    for (int i = 0; i < N; i++) {
        texels[4 * i] = texels[4 * i + 1] = texels[4 * i + 2] = 1.0f;
        texels[4 * i + 3] = (float)i / 4.0f;
    }
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, N, 1, 0, GL_RGBA, GL_FLOAT, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    float pos[12], tc[8];
    adv_gl_mesh_desc quad = fullscreen_quad(pos, tc, 0.0f);
    /* References outside [0, 1] are clamped: -0.3 acts as 0 and 1.7 as 1. */
    const float refs[] = { 0.5f, 0.25f, -0.3f, 1.7f };
    const double clamped[] = { 0.5, 0.25, 0.0, 1.0 };
    for (size_t r = 0; r < sizeof refs / sizeof refs[0]; r++)
        for (int f = ADV_COMPARE_ALWAYS; f <= ADV_COMPARE_GEQUAL; f++) {
            adv_classic_state st;
            adv_classic_state_default(&st);
            st.texture_target = ADV_TEXTURE_2D;
            st.texture = tex;
            st.texenv = ADV_TEXENV_REPLACE;
            st.alpha_test = true;
            st.alpha_func = (adv_compare)f;
            st.alpha_ref = refs[r];
            adv_image img = { 0 };
            classic_render(&classic, &st, &quad, 2 * N, 2, ADV_COLOR_RGBA8, &img);
            for (int y = 0; y < 2; y++)
                for (int x = 0; x < 2 * N; x++) {
                    double a = texels[4 * (x / 2) + 3];
                    bool kept = px(&img, x, y, 0) == 1.0; /* red: written; else the clear 0 */
                    if (kept != ref_compare((adv_compare)f, a, clamped[r]))
                        fail_msg("func %d ref %g: alpha %g %s", f, (double)refs[r], a,
                                 kept ? "kept" : "discarded");
                }
            adv_image_deinit(&img);
        }
    glDeleteTextures(1, &tex);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "alpha test");
}

/* ---- polygon stipple ------------------------------------------------------------------------ */

enum { STIPPLE_SIZE = 64 };

/* glPolygonStipple's reading: row y (from the bottom) is bytes 4y..4y+3, and bit 7 of the first
 * byte is the leftmost pixel. */
static bool stipple_bit(const uint8_t pattern[128], int x, int y)
{
    int row = y % 32, col = x % 32;
    return (pattern[4 * row + col / 8] & (0x80 >> (col % 8))) != 0;
}

static void render_stipple(const uint8_t pattern[128], adv_image* img)
{
    adv_classic_state st;
    adv_classic_state_default(&st);
    st.stipple = true;
    memcpy(st.stipple_pattern, pattern, 128);
    float pos[12], tc[8];
    adv_gl_mesh_desc quad = fullscreen_quad(pos, tc, 0.0f);
    classic_render(&classic, &st, &quad, STIPPLE_SIZE, STIPPLE_SIZE, ADV_COLOR_RGBA8, img);
}

static void test_stipple_bit_order_and_density(void** state)
{
    (void)state;
    /* Bottom row, first byte 0x80 only: the bottom-left pixel of each 32 x 32 tile. Row 1's
     * last byte 0x01: pixel (31, 1). Row 31's second byte 0x60: pixels (9, 31), (10, 31). */
    uint8_t pattern[128] = { 0 };
    pattern[0] = 0x80;
    pattern[4 * 1 + 3] = 0x01;
    pattern[4 * 31 + 1] = 0x60;
    adv_image img = { 0 };
    render_stipple(pattern, &img);
    const int kept[][2] = { { 0, 0 },  { 31, 1 },  { 9, 31 }, { 10, 31 },
                            { 32, 0 }, { 63, 33 }, { 41, 63 } };
    for (size_t i = 0; i < sizeof kept / sizeof kept[0]; i++)
        assert_true(px(&img, kept[i][0], kept[i][1], 3) > 0.0);
    const int dropped[][2] = { { 1, 0 },  { 7, 0 },  { 0, 1 },  { 30, 1 },
                               { 8, 31 }, { 31, 0 }, { 0, 31 }, { 24, 1 } };
    for (size_t i = 0; i < sizeof dropped / sizeof dropped[0]; i++)
        assert_false(px(&img, dropped[i][0], dropped[i][1], 3) > 0.0);
    assert_int_equal(count_drawn(&img), 4 * 4);
    adv_image_deinit(&img);

    /* A pseudo-random pattern: every pixel as glPolygonStipple reads the pattern, and the
     * coverage is exactly its density. Drawn after the first, it also re-uploads. */
    uint32_t seed = 12345u;
    int ones = 0;
    for (int i = 0; i < 128; i++) {
        seed = seed * 1664525u + 1013904223u;
        pattern[i] = (uint8_t)(seed >> 24);
        for (int b = 0; b < 8; b++)
            ones += (pattern[i] >> b) & 1;
    }
    render_stipple(pattern, &img);
    for (int y = 0; y < STIPPLE_SIZE; y++)
        for (int x = 0; x < STIPPLE_SIZE; x++)
            if ((px(&img, x, y, 3) > 0.0) != stipple_bit(pattern, x, y))
                fail_msg("stipple pixel (%d, %d)", x, y);
    assert_int_equal(count_drawn(&img), 4 * ones);
    adv_image_deinit(&img);

    /* The default pattern is all ones: everything drawn. */
    adv_classic_state st;
    adv_classic_state_default(&st);
    memset(pattern, 0xFF, sizeof pattern);
    assert_memory_equal(st.stipple_pattern, pattern, sizeof pattern);
    render_stipple(st.stipple_pattern, &img);
    assert_int_equal(count_drawn(&img), STIPPLE_SIZE * STIPPLE_SIZE);
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "stipple");
}

/* ---- flat shading ---------------------------------------------------------------------------- */

static void test_flat_takes_last_vertex(void** state)
{
    (void)state;
    /* A strip of two triangles, (0 1 2) and (1 2 3) (drawn as 2 1 3): each is filled with the
     * colour of its last vertex, 2 and 3. */
    const float pos[] = { -1, -1, 0, 1, -1, 0, -1, 1, 0, 1, 1, 0 };
    const float col[] = { 1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 0, 1 };
    adv_classic_state st;
    adv_classic_state_default(&st);
    adv_gl_mesh_desc strip = {
        .positions = pos, .colors = col, .vertex_count = 4, .primitive = ADV_PRIM_TRIANGLE_STRIP
    };
    for (int flat = 0; flat < 2; flat++) {
        st.flat = flat;
        adv_image img = { 0 };
        classic_render(&classic, &st, &strip, 16, 16, ADV_COLOR_RGBA8, &img);
        /* Below the diagonal from (-1, 1) to (1, -1): the first triangle. */
        int wrong = 0;
        for (int y = 0; y < 16; y++)
            for (int x = 0; x < 16; x++) {
                if (x + y == 15)
                    continue; /* on the shared edge */
                const float* want = x + y < 15 ? col + 8 : col + 12;
                for (int k = 0; k < 4; k++)
                    wrong += fabs(px(&img, x, y, k) - want[k]) > 0.5 / 255.0;
            }
        if (flat)
            assert_int_equal(wrong, 0);
        else
            assert_true(wrong > 100); /* smooth shading interpolates */
        adv_image_deinit(&img);
    }
    adv_test_assert_no_gl_errors(adv_test_ctx(), "flat");
}

/* ---- without lighting: the vertex colour, or state->color without a colour array ---------- */

static void test_unlit_colors(void** state)
{
    (void)state;
    float pos[12], tc[8];
    adv_gl_mesh_desc quad = fullscreen_quad(pos, tc, 0.0f);
    adv_classic_state st;
    adv_classic_state_default(&st);
    const float c[4] = { 0.2f, 0.4f, 0.6f, 0.8f };
    memcpy(st.color, c, sizeof c);
    adv_image img = { 0 };
    classic_render(&classic, &st, &quad, 4, 4, ADV_COLOR_RGBA32F, &img);
    for (int k = 0; k < 4; k++)
        assert_float_equal(px(&img, 1, 1, k), c[k], 1e-6);
    adv_image_deinit(&img);
    /* Colours beyond [0, 1] are clamped, as GL clamps the current colour's use. */
    const float bright[4] = { 1.5f, -0.5f, 0.5f, 2.0f };
    memcpy(st.color, bright, sizeof bright);
    classic_render(&classic, &st, &quad, 4, 4, ADV_COLOR_RGBA32F, &img);
    assert_float_equal(px(&img, 1, 1, 0), 1.0, 1e-6);
    assert_float_equal(px(&img, 1, 1, 1), 0.0, 1e-6);
    assert_float_equal(px(&img, 1, 1, 2), 0.5, 1e-6);
    assert_float_equal(px(&img, 1, 1, 3), 1.0, 1e-6);
    adv_image_deinit(&img);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "unlit");
}

/* ---- GL's initial state ---------------------------------------------------------------------- */

static void test_defaults_are_gl_initial_state(void** state)
{
    (void)state;
    adv_classic_state s;
    memset(&s, 0x5A, sizeof s);
    adv_classic_state_default(&s);
    mat4 id;
    glm_mat4_identity(id);
    assert_memory_equal(s.modelview, id, sizeof id);
    assert_memory_equal(s.projection, id, sizeof id);
    assert_memory_equal(s.texture_matrix, id, sizeof id);
    const float white[4] = { 1, 1, 1, 1 }, black[4] = { 0, 0, 0, 1 }, zero[4] = { 0 };
    assert_memory_equal(s.color, white, sizeof white);
    assert_false(s.flat || s.lighting || s.local_viewer || s.two_side || s.separate_specular);
    assert_int_equal(s.eval, ADV_LIGHTING_PER_VERTEX);
    const float model_ambient[4] = { 0.2f, 0.2f, 0.2f, 1.0f };
    assert_memory_equal(s.light_model_ambient, model_ambient, sizeof model_ambient);
    for (int i = 0; i < ADV_CLASSIC_MAX_LIGHTS; i++) {
        const adv_classic_light* l = &s.lights[i];
        assert_false(l->enabled);
        assert_memory_equal(l->ambient, black, sizeof black);
        assert_memory_equal(l->diffuse, i == 0 ? white : black, sizeof white);
        assert_memory_equal(l->specular, i == 0 ? white : black, sizeof white);
        const float pos[4] = { 0, 0, 1, 0 }, dir[3] = { 0, 0, -1 };
        assert_memory_equal(l->position, pos, sizeof pos);
        assert_memory_equal(l->spot_direction, dir, sizeof dir);
        assert_true(l->spot_exponent == 0.0f && l->spot_cutoff == 180.0f);
        assert_true(l->constant_attenuation == 1.0f && l->linear_attenuation == 0.0f &&
                    l->quadratic_attenuation == 0.0f);
    }
    const float m_amb[4] = { 0.2f, 0.2f, 0.2f, 1 }, m_dif[4] = { 0.8f, 0.8f, 0.8f, 1 };
    for (int f = 0; f < 2; f++) {
        const adv_material* m = f ? &s.back : &s.front;
        assert_memory_equal(m->ambient, m_amb, sizeof m_amb);
        assert_memory_equal(m->diffuse, m_dif, sizeof m_dif);
        assert_memory_equal(m->specular, black, sizeof black);
        assert_memory_equal(m->emission, black, sizeof black);
        assert_true(m->shininess == 0.0f);
    }
    assert_false(s.color_material);
    assert_int_equal(s.color_material_mode, ADV_COLOR_MATERIAL_AMBIENT_AND_DIFFUSE);
    assert_int_equal(s.texture_target, ADV_TEXTURE_NONE);
    assert_int_equal(s.texenv, ADV_TEXENV_MODULATE);
    assert_memory_equal(s.texenv_color, zero, sizeof zero);
    const float planes[4][4] = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0 }, { 0 } };
    for (int c = 0; c < 4; c++) {
        assert_int_equal(s.texgen[c], ADV_TEXGEN_OFF);
        assert_memory_equal(s.texgen_object_plane[c], planes[c], sizeof planes[c]);
        assert_memory_equal(s.texgen_eye_plane[c], planes[c], sizeof planes[c]);
    }
    assert_int_equal(s.fog, ADV_FOG_OFF);
    assert_true(s.fog_density == 1.0f && s.fog_start == 0.0f && s.fog_end == 1.0f);
    assert_memory_equal(s.fog_color, zero, sizeof zero);
    for (int i = 0; i < ADV_CLASSIC_MAX_CLIP_PLANES; i++)
        assert_false(s.clip_enabled[i]);
    assert_false(s.alpha_test || s.stipple);
    assert_int_equal(s.alpha_func, ADV_COMPARE_ALWAYS);
    assert_true(s.alpha_ref == 0.0f);
}

/* The setters transform as GL: positions by the modelview, directions by its 3x3, planes by
 * its inverse (checked in double here). */
static void test_setters_transform(void** state)
{
    (void)state;
    dmat4 m = dm_mul(dm_translate(1, -2, 3), dm_mul(dm_rotate(30, 1, 2, 3), dm_scale(2, 1, 0.5)));
    mat4 mf;
    dm_to_mat4(&m, mf);
    adv_classic_state s;
    adv_classic_state_default(&s);
    const double p[4] = { 0.5, -1, 2, 1 }, d[4] = { 0, 1, -1, 0 }, pl[4] = { 1, 2, -1, 0.5 };
    float pf[4], df[3] = { 0, 1, -1 }, plf[4];
    dm_float4(pf, p);
    dm_float4(plf, pl);
    adv_classic_set_light_position(&s, 3, pf, mf);
    adv_classic_set_spot_direction(&s, 3, df, mf);
    adv_classic_set_eye_plane(&s, 2, plf, mf);
    adv_classic_set_clip_plane(&s, 6, plf, mf);
    assert_true(s.clip_enabled[6]);
    double ep[4], ed[4];
    dm_apply(&m, p, ep);
    dm_apply(&m, d, ed);
    /* The plane in eye space satisfies plane_eye . (M x) = plane . x for every x. */
    dmat4 inv_t = dm_transpose(dm_inverse(m));
    double eplane[4];
    dm_apply(&inv_t, pl, eplane);
    for (int k = 0; k < 4; k++) {
        assert_float_equal(s.lights[3].position[k], ep[k], 1e-5);
        assert_float_equal(s.texgen_eye_plane[2][k], eplane[k], 1e-5);
        assert_float_equal(s.clip_plane[6][k], eplane[k], 1e-5);
    }
    for (int k = 0; k < 3; k++)
        assert_float_equal(s.lights[3].spot_direction[k], ed[k], 1e-5);
    adv_material mat = adv_material_default();
    mat.shininess = 77;
    adv_classic_set_material(&s, 1, &mat);
    assert_true(s.back.shininess == 77 && s.front.shininess == 0);
    adv_classic_set_material(&s, 2, &mat);
    assert_true(s.front.shininess == 77);
}

/* ---- the variant key and cache --------------------------------------------------------------- */

static void test_key_ignores_what_cannot_matter(void** state)
{
    (void)state;
    adv_classic_state a, b;
    adv_classic_state_default(&a);
    uint64_t base = adv_classic_state_key(&a);
    b = a;
    b.two_side = b.local_viewer = b.separate_specular = b.color_material = true; /* unlit */
    b.texenv = ADV_TEXENV_ADD;                                                   /* no texture */
    b.texgen[0] = ADV_TEXGEN_SPHERE_MAP;
    b.fog_coord = ADV_FOG_COORD_WINDOW_Z; /* no fog */
    b.alpha_func = ADV_COMPARE_LESS;      /* no test */
    b.color[0] = 0.3f;                    /* numbers */
    b.lights[2].enabled = true;
    assert_true(adv_classic_state_key(&b) == base);
    b = a;
    b.lighting = true;
    assert_true(adv_classic_state_key(&b) != base);
    uint64_t lit = adv_classic_state_key(&b);
    b.eval = ADV_LIGHTING_PER_FRAGMENT;
    assert_true(adv_classic_state_key(&b) != lit);
    b = a;
    b.alpha_test = true; /* ALWAYS: no test */
    assert_true(adv_classic_state_key(&b) == base);
    b.alpha_func = ADV_COMPARE_NEVER;
    assert_true(adv_classic_state_key(&b) != base);
    /* The documented fields. */
    b = a;
    b.texture_target = ADV_TEXTURE_3D;
    b.texgen[3] = ADV_TEXGEN_EYE_LINEAR;
    uint64_t k = adv_classic_state_key(&b);
    assert_int_equal((k >> ADV_CLASSIC_KEY_TEXTURE_SHIFT) & 7u, ADV_TEXTURE_3D);
    assert_int_equal((k >> (ADV_CLASSIC_KEY_TEXGEN_SHIFT + 9)) & 7u, ADV_TEXGEN_EYE_LINEAR);
    b = a;
    b.clip_enabled[6] = true;
    assert_int_equal((adv_classic_state_key(&b) >> ADV_CLASSIC_KEY_CLIP_COUNT_SHIFT) & 15u, 7);
}

static void test_variant_cache_evicts_lru(void** state)
{
    (void)state;
    adv_classic c;
    assert_int_equal(adv_classic_init(&c), ADV_OK);
    float pos[12], tc[8];
    adv_gl_mesh_desc quad = fullscreen_quad(pos, tc, 0.0f);
    adv_classic_state st;
    adv_classic_state_default(&st);
    /* The same state twice: one variant. */
    adv_image img = { 0 };
    classic_render(&c, &st, &quad, 4, 4, ADV_COLOR_RGBA8, &img);
    adv_image_deinit(&img);
    classic_render(&c, &st, &quad, 4, 4, ADV_COLOR_RGBA8, &img);
    adv_image_deinit(&img);
    assert_int_equal(c.variant_count, 1);
    uint64_t first = c.variants[0].key;
    /* 72 distinct keys (fog mode x coordinate x clip count x flat), each drawn and checked. */
    adv_test_log_clear();
    int drawn = 0;
    for (int n = 0; n < 72; n++) {
        adv_classic_state v;
        adv_classic_state_default(&v);
        v.color[0] = 0.5f;
        v.fog = (adv_fog_mode)(1 + n % 3);
        v.fog_coord = (adv_fog_coord)((n / 3) % 3);
        v.fog_density = 0.0f; /* f = 1 for exp and exp2 */
        v.fog_start = 2.0f;   /* linear: (end - z) / (end - start) = (3 - z) = f >= 1 */
        v.fog_end = 3.0f;
        for (int i = 0; i <= (n / 9) % 4; i++) {
            v.clip_enabled[i] = true;
            v.clip_plane[i][3] = 1.0f; /* keeps everything */
        }
        v.flat = n >= 36;
        classic_render(&c, &v, &quad, 4, 4, ADV_COLOR_RGBA8, &img);
        drawn += fabs(px(&img, 1, 1, 0) - 0.5) < 1.0 / 255.0;
        adv_image_deinit(&img);
        if (n == 10) {
            /* Keep the first variant recently used. */
            classic_render(&c, &st, &quad, 4, 4, ADV_COLOR_RGBA8, &img);
            adv_image_deinit(&img);
        }
    }
    assert_int_equal(drawn, 72);
    assert_int_equal(c.variant_count, ADV_CLASSIC_MAX_VARIANTS);
    assert_int_equal(c.evictions, 73 - ADV_CLASSIC_MAX_VARIANTS);
    assert_true(adv_test_log_contains("ADV_CLASSIC_MAX_VARIANTS"));
    /* The least recently used went first: keys 0..8 of the loop, not the re-used one. */
    bool first_kept = false;
    for (int i = 0; i < c.variant_count; i++)
        first_kept |= c.variants[i].key == first;
    assert_true(first_kept);
    adv_classic_deinit(&c);
    assert_int_equal(c.variant_count, 0);
    adv_classic_deinit(&c); /* safe twice */
    adv_test_assert_no_gl_errors(adv_test_ctx(), "variant cache");
}

/* ---- everything at once: the largest variants compile without a warning and draw ---------- */

static void test_everything_at_once(void** state)
{
    (void)state;
    const float faces[6][4] = { { 1, 0, 0, 1 }, { 0, 1, 0, 1 }, { 0, 0, 1, 1 },
                                { 1, 1, 0, 1 }, { 0, 1, 1, 1 }, { 1, 0, 1, 1 } };
    GLuint cube = 0;
    glGenTextures(1, &cube);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube);
    for (int f = 0; f < 6; f++)
        glTexImage2D((GLenum)(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0, GL_RGBA32F, 1, 1, 0, GL_RGBA,
                     GL_FLOAT, faces[f]);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    adv_log_level level = adv_log_get_level();
    adv_log_set_level(ADV_LOG_DEBUG); /* compile logs, warnings included */
    mat4 id;
    glm_mat4_identity(id);
    float pos[12], tc[8];
    adv_gl_mesh_desc quad = fullscreen_quad(pos, tc, -0.5f);
    for (int eval = 0; eval < 2; eval++) {
        adv_classic_state st;
        adv_classic_state_default(&st);
        st.lighting = true;
        st.eval = (adv_lighting_eval)eval;
        st.two_side = st.local_viewer = st.separate_specular = st.color_material = true;
        st.color_material_mode = ADV_COLOR_MATERIAL_SPECULAR;
        for (int i = 0; i < ADV_CLASSIC_MAX_LIGHTS; i++)
            st.lights[i].enabled = true;
        st.lights[3].spot_cutoff = 45.0f;
        adv_classic_set_light_position(&st, 3, (float[4]){ 0, 0, 1, 1 }, id);
        st.flat = eval == 1;
        st.texture_target = ADV_TEXTURE_CUBE;
        st.texture = cube;
        st.texenv = ADV_TEXENV_BLEND;
        st.texture_base = ADV_TEXTURE_BASE_INTENSITY;
        st.texenv_color[3] = 1.0f; /* alpha f (1 - I) + 1 I = 1: every fragment passes */
        st.texgen[0] = st.texgen[1] = st.texgen[2] = ADV_TEXGEN_REFLECTION_MAP;
        st.texgen[3] = ADV_TEXGEN_EYE_LINEAR;
        st.fog = ADV_FOG_EXP2;
        st.fog_coord = ADV_FOG_COORD_EYE_RADIAL;
        st.fog_density = 0.1f;
        for (int i = 0; i < ADV_CLASSIC_MAX_CLIP_PLANES; i++)
            adv_classic_set_clip_plane(&st, i, (float[4]){ 0, 0, 0, 1 }, id);
        st.alpha_test = true;
        st.alpha_func = ADV_COMPARE_GEQUAL;
        st.stipple = true;
        memset(st.stipple_pattern, 0xAA, sizeof st.stipple_pattern); /* every other column */
        adv_test_log_clear();
        adv_image img = { 0 };
        classic_render(&classic, &st, &quad, 16, 16, ADV_COLOR_RGBA8, &img);
        assert_false(adv_test_log_contains("warning"));
        assert_int_equal(count_drawn(&img), 16 * 16 / 2);
        adv_image_deinit(&img);
    }
    adv_log_set_level(level);
    glDeleteTextures(1, &cube);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "everything at once");
}

/* ---- the GL state contract of begin and end -------------------------------------------------- */

static GLint get_int(GLenum e)
{
    GLint v = -1;
    glGetIntegerv(e, &v);
    return v;
}

static void test_begin_end_state_contract(void** state)
{
    (void)state;
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_3D, tex);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glBindTexture(GL_TEXTURE_3D, 0);
    adv_classic_state st;
    adv_classic_state_default(&st);
    st.texture_target = ADV_TEXTURE_3D;
    st.texture = tex;
    st.stipple = true;
    st.color[1] = 0.25f;
    mat4 id;
    glm_mat4_identity(id);
    adv_classic_set_clip_plane(&st, 3, (float[4]){ 1, 0, 0, 0 }, id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    assert_int_equal(adv_classic_begin(&classic, &st), ADV_OK);
    /* Changes, as documented, left for the draws. */
    assert_int_not_equal(get_int(GL_CURRENT_PROGRAM), 0);
    assert_int_equal(get_int(GL_ACTIVE_TEXTURE), GL_TEXTURE0);
    assert_int_equal(get_int(GL_TEXTURE_BINDING_3D), (GLint)tex);
    assert_int_equal(get_int(GL_UNPACK_ALIGNMENT), 8); /* restored after the upload */
    glActiveTexture(GL_TEXTURE1);
    assert_int_equal(get_int(GL_TEXTURE_BINDING_2D), (GLint)classic.stipple_texture);
    glActiveTexture(GL_TEXTURE0);
    for (int i = 0; i < ADV_CLASSIC_MAX_CLIP_PLANES; i++)
        assert_int_equal(glIsEnabled((GLenum)(GL_CLIP_DISTANCE0 + i)), i == 3);
    GLfloat current[4];
    glGetVertexAttribfv(ADV_ATTRIB_COLOR, GL_CURRENT_VERTEX_ATTRIB, current);
    assert_true(current[1] == 0.25f);
    glGetVertexAttribfv(ADV_ATTRIB_NORMAL, GL_CURRENT_VERTEX_ATTRIB, current);
    assert_true(current[2] == 1.0f);
    adv_classic_end(&classic);
    /* And end restores GL's defaults. */
    assert_int_equal(get_int(GL_CURRENT_PROGRAM), 0);
    assert_int_equal(get_int(GL_ACTIVE_TEXTURE), GL_TEXTURE0);
    assert_int_equal(get_int(GL_TEXTURE_BINDING_3D), 0);
    glActiveTexture(GL_TEXTURE1);
    assert_int_equal(get_int(GL_TEXTURE_BINDING_2D), 0);
    glActiveTexture(GL_TEXTURE0);
    for (int i = 0; i < ADV_CLASSIC_MAX_CLIP_PLANES; i++)
        assert_false(glIsEnabled((GLenum)(GL_CLIP_DISTANCE0 + i)));
    glGetVertexAttribfv(ADV_ATTRIB_COLOR, GL_CURRENT_VERTEX_ATTRIB, current);
    assert_true(current[0] == 0.0f && current[1] == 0.0f && current[3] == 1.0f);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glDeleteTextures(1, &tex);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "state contract");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fog_modes_and_coordinates),
        cmocka_unit_test(test_clip_planes),
        cmocka_unit_test(test_alpha_functions),
        cmocka_unit_test(test_stipple_bit_order_and_density),
        cmocka_unit_test(test_flat_takes_last_vertex),
        cmocka_unit_test(test_unlit_colors),
        cmocka_unit_test(test_defaults_are_gl_initial_state),
        cmocka_unit_test(test_setters_transform),
        cmocka_unit_test(test_key_ignores_what_cannot_matter),
        cmocka_unit_test(test_variant_cache_evicts_lru),
        cmocka_unit_test(test_everything_at_once),
        cmocka_unit_test(test_begin_end_state_contract),
    };
    return cmocka_run_group_tests(tests, classic_setup, classic_teardown);
}
