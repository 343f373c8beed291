/* Helpers of the classic-pipeline tests (test_classic_*.c): double-precision matrices written
 * here, independently of cglm and of the library; rendering one draw into a target; and the
 * "pixel-grid sphere", a sphere cap tessellated with one vertex at every pixel centre under an
 * orthographic projection, so that every drawn pixel is a vertex and per-vertex (Gouraud)
 * results can be compared exactly there. */
#ifndef CLASSIC_TEST_H
#define CLASSIC_TEST_H

#include "advgl_test.h"

#include <advgl/classic.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

/* ---- double matrices, column-major (m[c * 4 + r]) as GL's ------------------------------- */

typedef struct dmat4 {
    double m[16];
} dmat4;

static inline dmat4 dm_identity(void)
{
    dmat4 a = { { 0 } };
    a.m[0] = a.m[5] = a.m[10] = a.m[15] = 1.0;
    return a;
}

static inline dmat4 dm_mul(dmat4 a, dmat4 b)
{
    dmat4 out;
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) {
            double s = 0.0;
            for (int k = 0; k < 4; k++)
                s += a.m[k * 4 + r] * b.m[c * 4 + k];
            out.m[c * 4 + r] = s;
        }
    return out;
}

static inline void dm_apply(const dmat4* a, const double v[4], double out[4])
{
    double t[4];
    for (int r = 0; r < 4; r++)
        t[r] = a->m[r] * v[0] + a->m[4 + r] * v[1] + a->m[8 + r] * v[2] + a->m[12 + r] * v[3];
    memcpy(out, t, sizeof t);
}

/* Gauss-Jordan with partial pivoting. */
static inline dmat4 dm_inverse(dmat4 a)
{
    double w[4][8];
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) {
            w[r][c] = a.m[c * 4 + r];
            w[r][c + 4] = r == c ? 1.0 : 0.0;
        }
    for (int c = 0; c < 4; c++) {
        int p = c;
        for (int r = c + 1; r < 4; r++)
            if (fabs(w[r][c]) > fabs(w[p][c]))
                p = r;
        for (int k = 0; k < 8; k++) {
            double t = w[c][k];
            w[c][k] = w[p][k];
            w[p][k] = t;
        }
        double d = w[c][c];
        for (int k = 0; k < 8; k++)
            w[c][k] /= d;
        for (int r = 0; r < 4; r++)
            if (r != c) {
                double f = w[r][c];
                for (int k = 0; k < 8; k++)
                    w[r][k] -= f * w[c][k];
            }
    }
    dmat4 out;
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++)
            out.m[c * 4 + r] = w[r][c + 4];
    return out;
}

static inline dmat4 dm_transpose(dmat4 a)
{
    dmat4 out;
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++)
            out.m[c * 4 + r] = a.m[r * 4 + c];
    return out;
}

static inline dmat4 dm_translate(double x, double y, double z)
{
    dmat4 a = dm_identity();
    a.m[12] = x;
    a.m[13] = y;
    a.m[14] = z;
    return a;
}

static inline dmat4 dm_scale(double x, double y, double z)
{
    dmat4 a = dm_identity();
    a.m[0] = x;
    a.m[5] = y;
    a.m[10] = z;
    return a;
}

/* glRotate's matrix: angle in degrees about (x, y, z). */
static inline dmat4 dm_rotate(double degrees, double x, double y, double z)
{
    double len = sqrt(x * x + y * y + z * z);
    x /= len;
    y /= len;
    z /= len;
    double c = cos(degrees * PI / 180.0), s = sin(degrees * PI / 180.0), t = 1.0 - c;
    dmat4 a = dm_identity();
    a.m[0] = x * x * t + c;
    a.m[1] = y * x * t + z * s;
    a.m[2] = x * z * t - y * s;
    a.m[4] = x * y * t - z * s;
    a.m[5] = y * y * t + c;
    a.m[6] = y * z * t + x * s;
    a.m[8] = x * z * t + y * s;
    a.m[9] = y * z * t - x * s;
    a.m[10] = z * z * t + c;
    return a;
}

static inline dmat4 dm_ortho(double l, double r, double b, double t, double n, double f)
{
    dmat4 a = dm_identity();
    a.m[0] = 2.0 / (r - l);
    a.m[5] = 2.0 / (t - b);
    a.m[10] = -2.0 / (f - n);
    a.m[12] = -(r + l) / (r - l);
    a.m[13] = -(t + b) / (t - b);
    a.m[14] = -(f + n) / (f - n);
    return a;
}

static inline dmat4 dm_frustum(double l, double r, double b, double t, double n, double f)
{
    dmat4 a = { { 0 } };
    a.m[0] = 2.0 * n / (r - l);
    a.m[5] = 2.0 * n / (t - b);
    a.m[8] = (r + l) / (r - l);
    a.m[9] = (t + b) / (t - b);
    a.m[10] = -(f + n) / (f - n);
    a.m[11] = -1.0;
    a.m[14] = -2.0 * f * n / (f - n);
    return a;
}

static inline void dm_to_mat4(const dmat4* a, mat4 out)
{
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++)
            out[c][r] = (float)a->m[c * 4 + r];
}

static inline void dm_float4(float out[4], const double in[4])
{
    for (int i = 0; i < 4; i++)
        out[i] = (float)in[i];
}

/* ---- small vectors ------------------------------------------------------------------------ */

static inline double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline void normalize3(double v[3])
{
    double len = sqrt(dot3(v, v));
    for (int i = 0; i < 3; i++)
        v[i] /= len;
}

static inline double clampd(double x, double lo, double hi)
{
    return x < lo ? lo : x > hi ? hi : x;
}

/* ---- rendering ------------------------------------------------------------------------------- */

/* Draw desc's mesh once with state into a cleared w x h target of the given colour format and
 * read it back as F32 (top row first). The clear colour is (0, 0, 0, 0). */
static inline void classic_render(adv_classic* c, const adv_classic_state* state,
                                  const adv_gl_mesh_desc* desc, int w, int h,
                                  adv_color_format format, adv_image* out)
{
    adv_target t = { 0 };
    assert_int_equal(adv_target_init(&t, &(adv_target_desc){ .width = w,
                                                             .height = h,
                                                             .color = format,
                                                             .depth = ADV_DEPTH_NONE }),
                     ADV_OK);
    adv_gl_mesh m = { 0 };
    assert_int_equal(adv_gl_mesh_init(&m, desc), ADV_OK);
    adv_target_bind(&t);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    assert_int_equal(adv_classic_draw(c, state, &m), ADV_OK);
    assert_int_equal(adv_target_read(&t, out, ADV_PIXEL_F32), ADV_OK);
    adv_gl_mesh_deinit(&m);
    adv_target_deinit(&t);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

/* Channel ch of window pixel (x, y), y up (GL's window coordinates). */
static inline double px(const adv_image* img, int x, int y, int ch)
{
    return adv_image_get(img, (uint32_t)x, img->height - 1u - (uint32_t)y, (uint32_t)ch);
}

/* A quad over the whole viewport at eye/object depth z (NDC with identity matrices), two
 * counter-clockwise triangles with texture coordinates 0..1. */
static inline adv_gl_mesh_desc fullscreen_quad(float positions[12], float texcoords[8], float z)
{
    const float p[12] = { -1, -1, z, 1, -1, z, -1, 1, z, 1, 1, z };
    const float t[8] = { 0, 0, 1, 0, 0, 1, 1, 1 };
    memcpy(positions, p, sizeof p);
    memcpy(texcoords, t, sizeof t);
    return (adv_gl_mesh_desc){ .positions = positions,
                               .texcoords = texcoords,
                               .vertex_count = 4,
                               .primitive = ADV_PRIM_TRIANGLE_STRIP };
}

/* ---- the pixel-grid sphere -------------------------------------------------------------------
 * Target GRID x GRID, orthographic projection (-1..1 in x and y, near 1, far 10), so pixel
 * (i, j)'s centre is eye (x, y) = ((i + 0.5) / (GRID / 2) - 1, likewise). The sphere has eye
 * centre (0, 0, -4) and radius 0.9; its vertex (i, j) is the front surface point above pixel
 * (i, j). Positions and normals are stored in OBJECT coordinates for the modelview `mv`
 * (positions inverse(mv) p, normals mv^T n), so that the shader's transforms are exercised. */
enum { GRID = 64 };
#define SPHERE_Z (-4.0)
#define SPHERE_R 0.9

typedef struct grid_sphere {
    int index[GRID][GRID];     /* vertex of pixel (i, j), -1 where none */
    double eye[GRID][GRID][3]; /* exact eye-space point and unit normal */
    double normal[GRID][GRID][3];
    double object[GRID][GRID][4]; /* exact object-space point */
    float* positions;
    float* normals;
    float* colors;
    float* texcoords;
    uint32_t* indices;
    size_t vertex_count, index_count;
} grid_sphere;

static inline double grid_coord(int i) { return (i + 0.5) / (GRID / 2.0) - 1.0; }

static inline dmat4 grid_projection(void) { return dm_ortho(-1, 1, -1, 1, 1, 10); }

/* A colour that varies over the sphere, for colour material (its eye point's function). */
static inline void grid_color(const double e[3], double out[4])
{
    out[0] = 0.5 + 0.45 * e[0];
    out[1] = 0.5 + 0.45 * e[1];
    out[2] = 0.3 + 0.6 * (e[2] - SPHERE_Z);
    out[3] = 1.0;
}

/* flip: reverse the winding (back faces towards the viewer) and negate the normals. */
static inline void grid_sphere_build(grid_sphere* g, const dmat4* mv, bool flip)
{
    size_t cap = (size_t)GRID * GRID;
    g->positions = calloc(cap * 3, sizeof(float));
    g->normals = calloc(cap * 3, sizeof(float));
    g->colors = calloc(cap * 4, sizeof(float));
    g->texcoords = calloc(cap * 2, sizeof(float));
    g->indices = calloc(cap * 6, sizeof(uint32_t));
    assert_non_null(g->positions);
    assert_non_null(g->normals);
    assert_non_null(g->colors);
    assert_non_null(g->texcoords);
    assert_non_null(g->indices);
    dmat4 inv = dm_inverse(*mv), mv_t = dm_transpose(*mv);
    g->vertex_count = g->index_count = 0;
    for (int j = 0; j < GRID; j++)
        for (int i = 0; i < GRID; i++) {
            double x = grid_coord(i), y = grid_coord(j), rr = x * x + y * y;
            g->index[i][j] = -1;
            if (rr > (SPHERE_R - 0.02) * (SPHERE_R - 0.02))
                continue;
            double dz = sqrt(SPHERE_R * SPHERE_R - rr);
            double e[4] = { x, y, SPHERE_Z + dz, 1.0 };
            double n[4] = { x / SPHERE_R, y / SPHERE_R, dz / SPHERE_R, 0.0 };
            if (flip)
                for (int k = 0; k < 3; k++)
                    n[k] = -n[k];
            double o[4], on[4], col[4];
            dm_apply(&inv, e, o);
            dm_apply(&mv_t, n, on);
            grid_color(e, col);
            size_t v = g->vertex_count++;
            g->index[i][j] = (int)v;
            memcpy(g->eye[i][j], e, 3 * sizeof(double));
            memcpy(g->normal[i][j], n, 3 * sizeof(double));
            memcpy(g->object[i][j], o, 4 * sizeof(double));
            for (int k = 0; k < 3; k++) {
                g->positions[3 * v + k] = (float)(o[k] / o[3]);
                g->normals[3 * v + k] = (float)on[k];
            }
            for (int k = 0; k < 4; k++)
                g->colors[4 * v + k] = (float)col[k];
            g->texcoords[2 * v] = (float)((i + 0.5) / GRID);
            g->texcoords[2 * v + 1] = (float)((j + 0.5) / GRID);
        }
    for (int j = 0; j + 1 < GRID; j++)
        for (int i = 0; i + 1 < GRID; i++) {
            int a = g->index[i][j], b = g->index[i + 1][j];
            int c = g->index[i][j + 1], d = g->index[i + 1][j + 1];
            if (a < 0 || b < 0 || c < 0 || d < 0)
                continue;
            const int ccw[6] = { a, b, d, a, d, c };
            const int cw[6] = { a, d, b, a, c, d };
            for (int k = 0; k < 6; k++)
                g->indices[g->index_count++] = (uint32_t)(flip ? cw[k] : ccw[k]);
        }
}

static inline void grid_sphere_free(grid_sphere* g)
{
    free(g->positions);
    free(g->normals);
    free(g->colors);
    free(g->texcoords);
    free(g->indices);
}

static inline adv_gl_mesh_desc grid_sphere_mesh(const grid_sphere* g, bool with_colors)
{
    return (adv_gl_mesh_desc){ .positions = g->positions,
                               .normals = g->normals,
                               .colors = with_colors ? g->colors : NULL,
                               .texcoords = g->texcoords,
                               .vertex_count = g->vertex_count,
                               .indices = g->indices,
                               .index_count = g->index_count,
                               .label = "grid sphere" };
}

/* The group fixture every classic test uses: a headless context and one adv_classic. */
static adv_classic classic;

static int classic_setup(void** state)
{
    if (adv_test_gl_setup(state) != 0)
        return -1;
    return adv_classic_init(&classic) == ADV_OK ? 0 : -1;
}

static int classic_teardown(void** state)
{
    adv_classic_deinit(&classic);
    return adv_test_gl_teardown(state);
}

#endif
