/* The classic pipeline's texturing against GL 1.2: every texture environment for every base
 * format (table 3.22, plus GL_ADD), texgen (object and eye linear, sphere, reflection and
 * normal map) and the texture matrix read back as numbers, the division by q, and the 1D, 3D
 * and cube map targets. References are computed here from the specification's formulas.
 *
 * How generated coordinates are read back: a 1D RGBA32F "ramp" texture, nearest-filtered,
 * whose texel i holds its own centre (i + 0.5) / W, is drawn with GL_REPLACE into an RGBA32F
 * target, so the red channel of a pixel is its s coordinate to within one texel. The texture
 * matrix moves the coordinate under test into s (and scales it into [0, 1]), which tests the
 * texture matrix as well; every drawn pixel is a vertex of the pixel-grid sphere, so values
 * that GL interpolates linearly per vertex (sphere map) are exact there. */
#include "classic_test.h"

static GLuint float_texture(GLenum target, int w, int h, int d, const float* texels)
{
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(target, tex);
    if (target == GL_TEXTURE_1D)
        glTexImage1D(target, 0, GL_RGBA32F, w, 0, GL_RGBA, GL_FLOAT, texels);
    else if (target == GL_TEXTURE_2D)
        glTexImage2D(target, 0, GL_RGBA32F, w, h, 0, GL_RGBA, GL_FLOAT, texels);
    else
        glTexImage3D(target, 0, GL_RGBA32F, w, h, d, 0, GL_RGBA, GL_FLOAT, texels);
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(target, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    glBindTexture(target, 0);
    return tex;
}

/* ---- texture environments -------------------------------------------------------------------- */

typedef enum env_base {
    B_RGBA,
    B_RGB,
    B_ALPHA,
    B_LUMINANCE,
    B_LUMINANCE_ALPHA,
    B_INTENSITY
} env_base;
typedef enum env_mode { M_MODULATE, M_DECAL, M_BLEND, M_REPLACE, M_ADD } env_mode;

/* GL 1.2 table 3.22 (and EXT_texture_env_add for ADD), cell by cell. f: the fragment's
 * colour, t: the texture sample (L and I read from red, A from alpha), c: the environment
 * colour. Returns false for the cells GL leaves undefined. */
static bool ref_texenv(env_base b, env_mode m, const double f[4], const double t[4],
                       const double c[4], double out[4])
{
    const double L = t[0], I = t[0], At = t[3];
    double C[3] = { f[0], f[1], f[2] }, A = f[3];
    switch (b) {
    case B_ALPHA:
        if (m == M_DECAL)
            return false;
        A = m == M_REPLACE ? At : f[3] * At; /* colour is always Cf */
        break;
    case B_LUMINANCE:
        if (m == M_DECAL)
            return false;
        for (int k = 0; k < 3; k++)
            C[k] = m == M_REPLACE    ? L
                   : m == M_MODULATE ? f[k] * L
                   : m == M_BLEND    ? f[k] * (1 - L) + c[k] * L
                                     : f[k] + L;
        break; /* alpha is always Af */
    case B_LUMINANCE_ALPHA:
        if (m == M_DECAL)
            return false;
        for (int k = 0; k < 3; k++)
            C[k] = m == M_REPLACE    ? L
                   : m == M_MODULATE ? f[k] * L
                   : m == M_BLEND    ? f[k] * (1 - L) + c[k] * L
                                     : f[k] + L;
        A = m == M_REPLACE ? At : f[3] * At;
        break;
    case B_INTENSITY:
        if (m == M_DECAL)
            return false;
        for (int k = 0; k < 3; k++)
            C[k] = m == M_REPLACE    ? I
                   : m == M_MODULATE ? f[k] * I
                   : m == M_BLEND    ? f[k] * (1 - I) + c[k] * I
                                     : f[k] + I;
        A = m == M_REPLACE    ? I
            : m == M_MODULATE ? f[3] * I
            : m == M_BLEND    ? f[3] * (1 - I) + c[3] * I
                              : f[3] + I;
        break;
    case B_RGB:
        for (int k = 0; k < 3; k++)
            C[k] = m == M_REPLACE || m == M_DECAL ? t[k]
                   : m == M_MODULATE              ? f[k] * t[k]
                   : m == M_BLEND                 ? f[k] * (1 - t[k]) + c[k] * t[k]
                                                  : f[k] + t[k];
        break; /* alpha is always Af */
    case B_RGBA:
        for (int k = 0; k < 3; k++)
            C[k] = m == M_REPLACE    ? t[k]
                   : m == M_MODULATE ? f[k] * t[k]
                   : m == M_DECAL    ? f[k] * (1 - At) + t[k] * At
                   : m == M_BLEND    ? f[k] * (1 - t[k]) + c[k] * t[k]
                                     : f[k] + t[k];
        A = m == M_REPLACE ? At : m == M_DECAL ? f[3] : f[3] * At;
        break;
    }
    for (int k = 0; k < 3; k++)
        out[k] = clampd(C[k], 0, 1);
    out[3] = clampd(A, 0, 1);
    return true;
}

static void test_texture_environments(void** state)
{
    (void)state;
    /* 2x2 texels, one per quadrant of an 8x8 target; values that differ in every channel. */
    const float texels[16] = { 0.2f, 0.5f, 0.9f, 0.3f, 0.8f, 0.1f,  0.4f,  0.9f,
                               0.6f, 0.7f, 0.0f, 0.0f, 1.0f, 0.35f, 0.55f, 1.0f };
    const double f[4] = { 0.6, 0.3, 0.8, 0.7 }, c[4] = { 0.2, 0.9, 0.4, 0.5 };
    GLuint tex = float_texture(GL_TEXTURE_2D, 2, 2, 1, texels);
    float pos[12], tc[8];
    adv_gl_mesh_desc quad = fullscreen_quad(pos, tc, 0.0f);
    int cells = 0;
    for (int b = B_RGBA; b <= B_INTENSITY; b++)
        for (int m = M_MODULATE; m <= M_ADD; m++) {
            double want[4][4];
            bool defined = true;
            for (int q = 0; q < 4; q++) {
                double t[4] = { texels[4 * q], texels[4 * q + 1], texels[4 * q + 2],
                                texels[4 * q + 3] };
                defined = ref_texenv((env_base)b, (env_mode)m, f, t, c, want[q]);
            }
            if (!defined)
                continue;
            adv_classic_state st;
            adv_classic_state_default(&st);
            dm_float4(st.color, f);
            dm_float4(st.texenv_color, c);
            st.texture_target = ADV_TEXTURE_2D;
            st.texture = tex;
            st.texture_base = (adv_texture_base)b;
            st.texenv = (adv_texenv_mode)m;
            adv_image img = { 0 };
            classic_render(&classic, &st, &quad, 8, 8, ADV_COLOR_RGBA32F, &img);
            for (int y = 0; y < 8; y++)
                for (int x = 0; x < 8; x++) {
                    int q = (y / 4) * 2 + x / 4; /* texel row t = y / 4, column s = x / 4 */
                    for (int k = 0; k < 4; k++)
                        if (fabs(px(&img, x, y, k) - want[q][k]) > 1e-5)
                            fail_msg("base %d mode %d pixel (%d, %d) channel %d: %f, want %f", b, m,
                                     x, y, k, px(&img, x, y, k), want[q][k]);
                }
            adv_image_deinit(&img);
            cells++;
        }
    assert_int_equal(cells, 6 * 5 - 4); /* decal is undefined for four base formats */
    glDeleteTextures(1, &tex);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "texture environments");
}

/* ---- texgen and the texture matrix, read back ------------------------------------------------ */

enum { RAMP = 4096 };

static GLuint ramp_texture(void)
{
    float* texels = calloc(RAMP * 4, sizeof(float));
    assert_non_null(texels);
    for (int i = 0; i < RAMP; i++) {
        texels[4 * i] = (float)((i + 0.5) / RAMP);
        texels[4 * i + 3] = 1.0f;
    }
    GLuint tex = float_texture(GL_TEXTURE_1D, RAMP, 1, 1, texels);
    free(texels);
    return tex;
}

static dmat4 object_view(void)
{
    dmat4 m = dm_mul(dm_translate(0.1, 0.05, -0.3), dm_rotate(-40.0, 0.3, 1, 0.2));
    return dm_mul(m, dm_scale(0.9, 1.2, 1.05));
}

/* The modelview current when the eye planes are set (different from the drawing one). */
static dmat4 plane_view(void)
{
    return dm_mul(dm_rotate(25.0, 0, 0, 1), dm_translate(0.3, -0.2, 1.5));
}

static const double object_planes[4][4] = { { 0.8, -0.3, 0.2, 0.1 },
                                            { 0.1, 0.9, -0.4, -0.2 },
                                            { -0.5, 0.2, 0.7, 0.3 },
                                            { 0.2, 0.3, 0.1, 2.0 } };
static const double eye_planes[4][4] = { { 0.3, 0.6, -0.2, 0.4 },
                                         { -0.7, 0.2, 0.5, 0.1 },
                                         { 0.2, -0.4, 0.9, -0.6 },
                                         { 0.1, 0.1, 0.3, 2.5 } };

/* Texture coordinate k (0..3) that `mode` generates at pixel (i, j)'s vertex. */
static double ref_texgen(const grid_sphere* g, int i, int j, adv_texgen_mode mode, int k)
{
    const double* e3 = g->eye[i][j];
    const double* n = g->normal[i][j];
    double e[4] = { e3[0], e3[1], e3[2], 1.0 };
    if (mode == ADV_TEXGEN_OBJECT_LINEAR) {
        const double* o = g->object[i][j];
        return object_planes[k][0] * o[0] + object_planes[k][1] * o[1] +
               object_planes[k][2] * o[2] + object_planes[k][3] * o[3];
    }
    if (mode == ADV_TEXGEN_EYE_LINEAR) {
        /* The plane applies to the point in the coordinates of the plane-setting modelview. */
        dmat4 inv = dm_inverse(plane_view());
        double x[4];
        dm_apply(&inv, e, x);
        return eye_planes[k][0] * x[0] + eye_planes[k][1] * x[1] + eye_planes[k][2] * x[2] +
               eye_planes[k][3] * x[3];
    }
    if (mode == ADV_TEXGEN_NORMAL_MAP)
        return n[k];
    /* Sphere and reflection map: the eye-to-vertex direction reflected about the normal. */
    double u[3] = { e[0], e[1], e[2] };
    normalize3(u);
    double nu = dot3(n, u), r[3];
    for (int a = 0; a < 3; a++)
        r[a] = u[a] - 2.0 * n[a] * nu;
    if (mode == ADV_TEXGEN_REFLECTION_MAP)
        return r[k];
    double m = 2.0 * sqrt(r[0] * r[0] + r[1] * r[1] + (r[2] + 1.0) * (r[2] + 1.0));
    return r[k] / m + 0.5;
}

/* The state: texgen `mode` on coordinate k; r = 1 from object-linear texgen (or q = 1 when r is
 * tested) for the texture matrix to add the offset b from; s' = a c_k + b, q' = 1. */
static void texgen_state(adv_classic_state* st, GLuint ramp, adv_texgen_mode mode, int k, double a,
                         double b)
{
    adv_classic_state_default(st);
    dmat4 proj = grid_projection(), obj = object_view(), pv = plane_view();
    dm_to_mat4(&proj, st->projection);
    dm_to_mat4(&obj, st->modelview);
    mat4 pv_f;
    dm_to_mat4(&pv, pv_f);
    st->texture_target = ADV_TEXTURE_1D;
    st->texture = ramp;
    st->texenv = ADV_TEXENV_REPLACE;
    for (int c = 0; c < 4; c++) {
        dm_float4(st->texgen_object_plane[c], object_planes[c]);
        float plane[4];
        dm_float4(plane, eye_planes[c]);
        adv_classic_set_eye_plane(st, c, plane, pv_f);
    }
    int one = k == 2 ? 3 : 2; /* the coordinate that is 1 */
    if (one == 2) {
        st->texgen[2] = ADV_TEXGEN_OBJECT_LINEAR;
        const float w[4] = { 0, 0, 0, 1 };
        memcpy(st->texgen_object_plane[2], w, sizeof w);
    }
    st->texgen[k] = mode;
    /* Row 0: a e_k + b e_one; row 3: e_one. Column-major: m[column][row]. */
    memset(st->texture_matrix, 0, sizeof st->texture_matrix);
    st->texture_matrix[k][0] = (float)a;
    st->texture_matrix[one][0] += (float)b;
    st->texture_matrix[one][3] = 1.0f;
}

static void check_texgen(GLuint ramp, const grid_sphere* g, adv_texgen_mode mode, int k)
{
    /* Scale the coordinate's range over the sphere into [0.05, 0.95]. */
    double lo = INFINITY, hi = -INFINITY;
    for (int j = 0; j < GRID; j++)
        for (int i = 0; i < GRID; i++)
            if (g->index[i][j] >= 0) {
                double v = ref_texgen(g, i, j, mode, k);
                lo = v < lo ? v : lo;
                hi = v > hi ? v : hi;
            }
    assert_true(hi - lo > 0.1); /* the coordinate varies */
    double a = 0.9 / (hi - lo), b = 0.05 - a * lo;
    adv_classic_state st;
    texgen_state(&st, ramp, mode, k, a, b);
    adv_gl_mesh_desc mesh = grid_sphere_mesh(g, false);
    adv_image img = { 0 };
    classic_render(&classic, &st, &mesh, GRID, GRID, ADV_COLOR_RGBA32F, &img);
    int compared = 0;
    double worst = 0.0;
    for (int j = 0; j < GRID; j++)
        for (int i = 0; i < GRID; i++) {
            if (px(&img, i, j, 3) == 0.0)
                continue;
            assert_true(g->index[i][j] >= 0);
            double want = a * ref_texgen(g, i, j, mode, k) + b;
            double d = fabs(px(&img, i, j, 0) - want);
            worst = d > worst ? d : worst;
            compared++;
        }
    if (worst > 1.5 / RAMP)
        fail_msg("texgen mode %d coordinate %d: off by %g (%g of the coordinate's range)",
                 (int)mode, k, worst, worst / 0.9);
    assert_true(compared > 2000);
    adv_image_deinit(&img);
}

static void test_texgen_read_back(void** state)
{
    (void)state;
    GLuint ramp = ramp_texture();
    dmat4 obj = object_view();
    grid_sphere* g = calloc(1, sizeof *g);
    assert_non_null(g);
    grid_sphere_build(g, &obj, false);
    for (int k = 0; k < 4; k++) {
        check_texgen(ramp, g, ADV_TEXGEN_OBJECT_LINEAR, k);
        check_texgen(ramp, g, ADV_TEXGEN_EYE_LINEAR, k);
    }
    for (int k = 0; k < 2; k++)
        check_texgen(ramp, g, ADV_TEXGEN_SPHERE_MAP, k);
    for (int k = 0; k < 3; k++) {
        check_texgen(ramp, g, ADV_TEXGEN_REFLECTION_MAP, k);
        check_texgen(ramp, g, ADV_TEXGEN_NORMAL_MAP, k);
    }
    grid_sphere_free(g);
    free(g);
    glDeleteTextures(1, &ramp);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "texgen");
}

/* Without texgen, s and t are the mesh's, r = 0 and q = 1; with a q from texgen the fragment
 * divides s by it (per fragment, so compared at the vertices). */
static void test_texcoords_and_division_by_q(void** state)
{
    (void)state;
    GLuint ramp = ramp_texture();
    dmat4 obj = object_view();
    grid_sphere* g = calloc(1, sizeof *g);
    assert_non_null(g);
    grid_sphere_build(g, &obj, false);
    for (int pass = 0; pass < 3; pass++) {
        adv_classic_state st;
        texgen_state(&st, ramp, ADV_TEXGEN_OFF, 0, 1.0, 0.0);
        memset(st.texgen, 0, sizeof st.texgen);
        glm_mat4_identity(st.texture_matrix);
        if (pass == 1) {
            /* s' = t: the mesh's t, through the texture matrix. */
            memset(st.texture_matrix, 0, sizeof st.texture_matrix);
            st.texture_matrix[1][0] = 1.0f;
            st.texture_matrix[3][3] = 1.0f;
        } else if (pass == 2) {
            /* q from object-linear texgen: 1.5 + 0.1 * (object x), s from the mesh. */
            st.texgen[3] = ADV_TEXGEN_OBJECT_LINEAR;
            const float plane[4] = { 0.1f, 0, 0, 1.5f };
            memcpy(st.texgen_object_plane[3], plane, sizeof plane);
        }
        adv_gl_mesh_desc mesh = grid_sphere_mesh(g, false);
        adv_image img = { 0 };
        classic_render(&classic, &st, &mesh, GRID, GRID, ADV_COLOR_RGBA32F, &img);
        int compared = 0;
        for (int j = 0; j < GRID; j++)
            for (int i = 0; i < GRID; i++) {
                if (px(&img, i, j, 3) == 0.0)
                    continue;
                double s = (i + 0.5) / GRID, t = (j + 0.5) / GRID;
                double want = pass == 0 ? s : pass == 1 ? t : s / (1.5 + 0.1 * g->object[i][j][0]);
                assert_true(want > 0.0 && want < 1.0);
                if (fabs(px(&img, i, j, 0) - want) > 1.5 / RAMP)
                    fail_msg("pass %d pixel (%d, %d): s = %f, want %f", pass, i, j,
                             px(&img, i, j, 0), want);
                compared++;
            }
        assert_true(compared > 2000);
        adv_image_deinit(&img);
    }
    grid_sphere_free(g);
    free(g);
    glDeleteTextures(1, &ramp);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "division by q");
}

/* ---- 3D and cube map targets ----------------------------------------------------------------- */

static void test_3d_texture(void** state)
{
    (void)state;
    float texels[2 * 2 * 2 * 4];
    for (int i = 0; i < 8; i++) {
        texels[4 * i] = (float)(i & 1);
        texels[4 * i + 1] = (float)((i >> 1) & 1);
        texels[4 * i + 2] = (float)((i >> 2) & 1);
        texels[4 * i + 3] = 1.0f;
    }
    GLuint tex = float_texture(GL_TEXTURE_3D, 2, 2, 2, texels);
    float pos[12], tc[8];
    adv_gl_mesh_desc quad = fullscreen_quad(pos, tc, 0.0f);
    for (int slice = 0; slice < 2; slice++) {
        adv_classic_state st;
        adv_classic_state_default(&st);
        st.texture_target = ADV_TEXTURE_3D;
        st.texture = tex;
        st.texenv = ADV_TEXENV_REPLACE;
        st.texgen[2] = ADV_TEXGEN_OBJECT_LINEAR; /* r = 0.25 or 0.75 everywhere */
        st.texgen_object_plane[2][3] = slice ? 0.75f : 0.25f;
        adv_image img = { 0 };
        classic_render(&classic, &st, &quad, 8, 8, ADV_COLOR_RGBA32F, &img);
        for (int y = 0; y < 8; y++)
            for (int x = 0; x < 8; x++) {
                int texel = slice * 4 + (y / 4) * 2 + x / 4;
                for (int k = 0; k < 3; k++)
                    assert_true(px(&img, x, y, k) == texels[4 * texel + k]);
            }
        adv_image_deinit(&img);
    }
    glDeleteTextures(1, &tex);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "3D texture");
}

static void test_cube_map_by_normal_map(void** state)
{
    (void)state;
    /* Face i (+x -x +y -y +z -z) is one colour; a quad whose normal is that axis shows it. */
    static const float colors[6][4] = { { 1, 0, 0, 1 }, { 0, 1, 0, 1 }, { 0, 0, 1, 1 },
                                        { 1, 1, 0, 1 }, { 0, 1, 1, 1 }, { 1, 0, 1, 1 } };
    static const float axes[6][3] = { { 1, 0, 0 },  { -1, 0, 0 }, { 0, 1, 0 },
                                      { 0, -1, 0 }, { 0, 0, 1 },  { 0, 0, -1 } };
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex);
    for (int f = 0; f < 6; f++)
        glTexImage2D((GLenum)(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0, GL_RGBA32F, 1, 1, 0, GL_RGBA,
                     GL_FLOAT, colors[f]);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    float pos[12], tc[8], nrm[12];
    adv_gl_mesh_desc quad = fullscreen_quad(pos, tc, 0.0f);
    for (int f = 0; f < 6; f++) {
        for (int v = 0; v < 4; v++)
            memcpy(nrm + 3 * v, axes[f], sizeof axes[f]);
        quad.normals = nrm;
        adv_classic_state st;
        adv_classic_state_default(&st);
        st.texture_target = ADV_TEXTURE_CUBE;
        st.texture = tex;
        st.texenv = ADV_TEXENV_REPLACE;
        st.texgen[0] = st.texgen[1] = st.texgen[2] = ADV_TEXGEN_NORMAL_MAP;
        adv_image img = { 0 };
        classic_render(&classic, &st, &quad, 4, 4, ADV_COLOR_RGBA32F, &img);
        for (int k = 0; k < 4; k++)
            assert_true(px(&img, 1, 2, k) == colors[f][k]);
        assert_true(adv_image_is_uniform(&img));
        adv_image_deinit(&img);
    }
    glDeleteTextures(1, &tex);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "cube map");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_texture_environments),        cmocka_unit_test(test_texgen_read_back),
        cmocka_unit_test(test_texcoords_and_division_by_q), cmocka_unit_test(test_3d_texture),
        cmocka_unit_test(test_cube_map_by_normal_map),
    };
    return cmocka_run_group_tests(tests, classic_setup, classic_teardown);
}
