/* advgl_geom: OpenGL 1.x matrices and matrix stacks (see advgl/matrix_stack.h). */
#include <advgl/matrix_stack.h>

#include <math.h>
#include <string.h>
#include "vec3_internal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Column-major like mat4: m[column][row]. Builders fill one of these, then round once. */
typedef double dmat4[4][4];

static void dmat_identity(dmat4 m)
{
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++)
            m[c][r] = c == r ? 1.0 : 0.0;
}

static void store(mat4 dst, dmat4 m)
{
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++)
            dst[c][r] = (float)m[c][r];
}

void adv_matrix_identity(mat4 dst)
{
    ADV_ASSERT(dst);
    dmat4 m;
    dmat_identity(m);
    store(dst, m);
}

void adv_matrix_translate(mat4 dst, float x, float y, float z)
{
    ADV_ASSERT(dst);
    dmat4 m;
    dmat_identity(m);
    m[3][0] = x;
    m[3][1] = y;
    m[3][2] = z;
    store(dst, m);
}

void adv_matrix_scale(mat4 dst, float x, float y, float z)
{
    ADV_ASSERT(dst);
    dmat4 m;
    dmat_identity(m);
    m[0][0] = x;
    m[1][1] = y;
    m[2][2] = z;
    store(dst, m);
}

void adv_matrix_rotate(mat4 dst, float angle_degrees, float x, float y, float z)
{
    ADV_ASSERT(dst);
    dmat4 m;
    dmat_identity(m);
    double len = sqrt((double)x * x + (double)y * y + (double)z * z);
    if (len > 0.0) {
        /* GL 1.2 section 2.10.2: R = u u^T + cos(a) (I - u u^T) + sin(a) S, with S the
         * cross-product matrix of the unit axis u. */
        double u[3] = { x / len, y / len, z / len };
        double a = angle_degrees * (M_PI / 180.0), c = cos(a), s = sin(a);
        double cross[3][3] = { { 0, u[2], -u[1] }, { -u[2], 0, u[0] }, { u[1], -u[0], 0 } };
        for (int col = 0; col < 3; col++)
            for (int row = 0; row < 3; row++)
                m[col][row] =
                    u[row] * u[col] * (1.0 - c) + (row == col ? c : 0.0) + s * cross[col][row];
    }
    store(dst, m);
}

void adv_matrix_frustum(mat4 dst, double left, double right, double bottom, double top,
                        double znear, double zfar)
{
    ADV_ASSERT(dst);
    ADV_ASSERT(znear > 0.0 && zfar > 0.0 && znear != zfar);
    ADV_ASSERT(left != right && bottom != top);
    dmat4 m = { { 0 } };
    m[0][0] = 2.0 * znear / (right - left);
    m[1][1] = 2.0 * znear / (top - bottom);
    m[2][0] = (right + left) / (right - left);
    m[2][1] = (top + bottom) / (top - bottom);
    m[2][2] = -(zfar + znear) / (zfar - znear);
    m[2][3] = -1.0;
    m[3][2] = -2.0 * zfar * znear / (zfar - znear);
    store(dst, m);
}

void adv_matrix_ortho(mat4 dst, double left, double right, double bottom, double top, double znear,
                      double zfar)
{
    ADV_ASSERT(dst);
    ADV_ASSERT(left != right && bottom != top && znear != zfar);
    dmat4 m;
    dmat_identity(m);
    m[0][0] = 2.0 / (right - left);
    m[1][1] = 2.0 / (top - bottom);
    m[2][2] = -2.0 / (zfar - znear);
    m[3][0] = -(right + left) / (right - left);
    m[3][1] = -(top + bottom) / (top - bottom);
    m[3][2] = -(zfar + znear) / (zfar - znear);
    store(dst, m);
}

void adv_matrix_perspective(mat4 dst, double fovy_degrees, double aspect, double znear, double zfar)
{
    ADV_ASSERT(fovy_degrees > 0.0 && fovy_degrees < 180.0 && aspect > 0.0);
    /* GLU writes f = cot(fovy / 2) into the diagonal; as a frustum that is the symmetric
     * one through top = znear * tan(fovy / 2), which has the same elements. */
    double top = znear * tan(fovy_degrees * (M_PI / 360.0));
    double right = top * aspect;
    adv_matrix_frustum(dst, -right, right, -top, top, znear, zfar);
}

void adv_matrix_look_at(mat4 dst, const double eye[3], const double center[3], const double up[3])
{
    ADV_ASSERT(dst && eye && center && up);
    double f[3] = { center[0] - eye[0], center[1] - eye[1], center[2] - eye[2] };
    double u[3] = { up[0], up[1], up[2] }, s[3];
    ADV_ASSERT(adv__normalize3(f));
    ADV_ASSERT(adv__normalize3(u));
    adv__cross3(s, f, u);
    /* The GLU 1.3 text leaves s = f x up' unnormalised (not unit length unless up is
     * perpendicular to f); SGI's and Mesa's GLU normalise it, so the rotation is orthonormal. */
    ADV_ASSERT(adv__normalize3(s));
    adv__cross3(u, s, f);
    /* Rows s, u, -f, then the translation by -eye folded in. */
    dmat4 m;
    dmat_identity(m);
    for (int c = 0; c < 3; c++) {
        m[c][0] = s[c];
        m[c][1] = u[c];
        m[c][2] = -f[c];
    }
    for (int r = 0; r < 3; r++)
        m[3][r] = -(m[0][r] * eye[0] + m[1][r] * eye[1] + m[2][r] * eye[2]);
    store(dst, m);
}

void adv_matrix_mul(mat4 dst, mat4 a, mat4 b)
{
    ADV_ASSERT(dst && a && b);
    dmat4 m;
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) {
            double sum = 0.0;
            for (int k = 0; k < 4; k++)
                sum += (double)a[k][r] * b[c][k];
            m[c][r] = sum;
        }
    store(dst, m); /* written last, so dst may alias a or b */
}

/* ---- stacks ----------------------------------------------------------------------------- */

static void check(const adv_matrix_stack* s)
{
    ADV_ASSERT(s);
    ADV_ASSERT(s->depth >= 1 && s->depth <= ADV_MATRIX_STACK_DEPTH); /* initialised? */
}

void adv_matrix_stack_init(adv_matrix_stack* s)
{
    ADV_ASSERT(s);
    memset(s, 0, sizeof *s);
    s->depth = 1;
    adv_matrix_identity(s->entries[0]);
}

bool adv_matrix_stack_push(adv_matrix_stack* s)
{
    check(s);
    if (s->depth == ADV_MATRIX_STACK_DEPTH) {
        adv_logf(ADV_LOG_ERROR, "matrix stack overflow: push on a full stack of %d",
                 ADV_MATRIX_STACK_DEPTH);
        return false;
    }
    memcpy(s->entries[s->depth], s->entries[s->depth - 1], sizeof(mat4));
    s->depth++;
    return true;
}

bool adv_matrix_stack_pop(adv_matrix_stack* s)
{
    check(s);
    if (s->depth == 1) {
        adv_logf(ADV_LOG_ERROR, "matrix stack underflow: pop of the last entry");
        return false;
    }
    s->depth--;
    return true;
}

vec4* adv_matrix_stack_top(adv_matrix_stack* s)
{
    check(s);
    return s->entries[s->depth - 1];
}

void adv_matrix_stack_get(const adv_matrix_stack* s, mat4 dst)
{
    check(s);
    ADV_ASSERT(dst);
    memcpy(dst, s->entries[s->depth - 1], sizeof(mat4));
}

void adv_matrix_stack_load_identity(adv_matrix_stack* s)
{
    adv_matrix_identity(adv_matrix_stack_top(s));
}

void adv_matrix_stack_load(adv_matrix_stack* s, mat4 m)
{
    ADV_ASSERT(m);
    memcpy(adv_matrix_stack_top(s), m, sizeof(mat4));
}

void adv_matrix_stack_mult(adv_matrix_stack* s, mat4 m)
{
    vec4* top = adv_matrix_stack_top(s);
    adv_matrix_mul(top, top, m);
}

void adv_matrix_stack_translate(adv_matrix_stack* s, float x, float y, float z)
{
    mat4 m;
    adv_matrix_translate(m, x, y, z);
    adv_matrix_stack_mult(s, m);
}

void adv_matrix_stack_rotate(adv_matrix_stack* s, float angle_degrees, float x, float y, float z)
{
    mat4 m;
    adv_matrix_rotate(m, angle_degrees, x, y, z);
    adv_matrix_stack_mult(s, m);
}

void adv_matrix_stack_scale(adv_matrix_stack* s, float x, float y, float z)
{
    mat4 m;
    adv_matrix_scale(m, x, y, z);
    adv_matrix_stack_mult(s, m);
}

void adv_matrix_stack_frustum(adv_matrix_stack* s, double left, double right, double bottom,
                              double top, double znear, double zfar)
{
    mat4 m;
    adv_matrix_frustum(m, left, right, bottom, top, znear, zfar);
    adv_matrix_stack_mult(s, m);
}

void adv_matrix_stack_ortho(adv_matrix_stack* s, double left, double right, double bottom,
                            double top, double znear, double zfar)
{
    mat4 m;
    adv_matrix_ortho(m, left, right, bottom, top, znear, zfar);
    adv_matrix_stack_mult(s, m);
}

void adv_matrix_stack_perspective(adv_matrix_stack* s, double fovy_degrees, double aspect,
                                  double znear, double zfar)
{
    mat4 m;
    adv_matrix_perspective(m, fovy_degrees, aspect, znear, zfar);
    adv_matrix_stack_mult(s, m);
}

void adv_matrix_stack_look_at(adv_matrix_stack* s, const double eye[3], const double center[3],
                              const double up[3])
{
    mat4 m;
    adv_matrix_look_at(m, eye, center, up);
    adv_matrix_stack_mult(s, m);
}
