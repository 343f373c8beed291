/*
 * advgl/matrix_stack.h -- OpenGL 1.x matrices and matrix stacks, computed on the CPU.
 *
 * Layer: advgl_geom (core, cglm, libm; no GL).
 *
 * OpenGL 3.3 core has no matrix state; the course's techniques are written with it. This
 * module gives it back as plain data:
 *   1. Builders write one matrix into a caller's mat4: the matrices of glTranslate, glRotate,
 *      glScale, glFrustum, glOrtho, gluPerspective and gluLookAt.
 *   2. adv_matrix_stack is one GL matrix stack (modelview, projection and texture are three
 *      instances). Its transform functions multiply the top on the right by the builder's
 *      matrix, top = top * M, exactly as GL does, so the last transform named applies to the
 *      vertex first.
 *   3. A technique copies the tops into adv_classic_state (advgl/classic.h) before drawing.
 *
 * Matrices are cglm's mat4: column-major like GL, m[column][row]. Every builder computes in
 * double and rounds each element once to float. Input matrices are declared mat4, not
 * const mat4, as cglm does: in C before C23 a mat4 does not convert to const mat4 without a
 * -Wpedantic warning. They are only read.
 *
 * Formulas: the course's chapter 20, "Equations" (20.1 Projection Matrices: 20.1.1
 * perspective, 20.1.2 orthographic; 1998 notes, 23.1 in the 1999 notes); the OpenGL 1.2
 * specification, section 2.10.2 (glRotate, glTranslate, glScale, glFrustum, glOrtho); the GLU
 * 1.3 specification, section 4.2 (gluPerspective, gluLookAt).
 *
 * Errors: pushing a full stack or popping its last entry is GL_STACK_OVERFLOW /
 * GL_STACK_UNDERFLOW: the call logs an error, changes nothing and returns false. Arguments
 * GL would reject with GL_INVALID_VALUE (znear <= 0 for a frustum, left == right, ...) are
 * programming errors here and ADV_ASSERT.
 */
#ifndef ADVGL_MATRIX_STACK_H
#define ADVGL_MATRIX_STACK_H

#include <advgl/core.h>
#include <cglm/cglm.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- builders: dst = the matrix GL would multiply by -------------------------------------- */

void adv_matrix_identity(mat4 dst);
/* glTranslatef(x, y, z). */
void adv_matrix_translate(mat4 dst, float x, float y, float z);
/* glRotatef(angle, x, y, z): angle in degrees, counter-clockwise about the axis (x, y, z)
 * looking from its tip towards the origin. The axis is normalised; a zero axis gives the
 * identity. */
void adv_matrix_rotate(mat4 dst, float angle_degrees, float x, float y, float z);
/* glScalef(x, y, z). */
void adv_matrix_scale(mat4 dst, float x, float y, float z);
/* glFrustum: (left, bottom, -znear) and (right, top, -znear) map to the lower left and upper
 * right corners of the viewport. Requires 0 < znear != zfar, zfar > 0, left != right,
 * bottom != top. */
void adv_matrix_frustum(mat4 dst, double left, double right, double bottom, double top,
                        double znear, double zfar);
/* glOrtho: the box [left, right] x [bottom, top] x [-znear, -zfar] maps to the unit cube.
 * Requires left != right, bottom != top, znear != zfar. */
void adv_matrix_ortho(mat4 dst, double left, double right, double bottom, double top, double znear,
                      double zfar);
/* gluPerspective: fovy in degrees (0 < fovy < 180), aspect = width / height (> 0). The same
 * matrix as adv_matrix_frustum with top = znear * tan(fovy / 2), right = top * aspect and
 * left = -right, bottom = -top. Requires 0 < znear != zfar. */
void adv_matrix_perspective(mat4 dst, double fovy_degrees, double aspect, double znear,
                            double zfar);
/* gluLookAt: maps eye to the origin and the direction to center onto -z, with up projected
 * onto +y. Requires eye != center and up not parallel to center - eye. */
void adv_matrix_look_at(mat4 dst, const double eye[3], const double center[3], const double up[3]);
/* dst = a * b, computed in double; dst may alias a or b (which are only read). */
void adv_matrix_mul(mat4 dst, mat4 a, mat4 b);

/* ---- stacks ----------------------------------------------------------------------------- */

/* GL requires 32 modelview entries and 2 projection and texture entries; every advgl stack
 * has 32. */
#define ADV_MATRIX_STACK_DEPTH 32

/* One matrix stack, in caller storage. Call adv_matrix_stack_init before use. */
typedef struct adv_matrix_stack {
    mat4 entries[ADV_MATRIX_STACK_DEPTH];
    int depth; /* entries in use, 1 to ADV_MATRIX_STACK_DEPTH; entries[depth - 1] is the top */
} adv_matrix_stack;

/* One entry, the identity (GL's initial state). */
void adv_matrix_stack_init(adv_matrix_stack* s);

/* glPushMatrix: duplicate the top. False (logged, nothing changed) when the stack is full. */
bool adv_matrix_stack_push(adv_matrix_stack* s);
/* glPopMatrix: discard the top. False (logged, nothing changed) on the last entry. */
bool adv_matrix_stack_pop(adv_matrix_stack* s);

/* The top matrix, writable in place; valid until the next push or pop. */
vec4* adv_matrix_stack_top(adv_matrix_stack* s);
/* Copy the top into dst (glGetFloatv(GL_MODELVIEW_MATRIX, ...)). */
void adv_matrix_stack_get(const adv_matrix_stack* s, mat4 dst);

/* glLoadIdentity, glLoadMatrixf, glMultMatrixf (top = top * m). */
void adv_matrix_stack_load_identity(adv_matrix_stack* s);
void adv_matrix_stack_load(adv_matrix_stack* s, mat4 m);
void adv_matrix_stack_mult(adv_matrix_stack* s, mat4 m);

/* top = top * (the builder's matrix), with the builder's arguments and requirements. */
void adv_matrix_stack_translate(adv_matrix_stack* s, float x, float y, float z);
void adv_matrix_stack_rotate(adv_matrix_stack* s, float angle_degrees, float x, float y, float z);
void adv_matrix_stack_scale(adv_matrix_stack* s, float x, float y, float z);
void adv_matrix_stack_frustum(adv_matrix_stack* s, double left, double right, double bottom,
                              double top, double znear, double zfar);
void adv_matrix_stack_ortho(adv_matrix_stack* s, double left, double right, double bottom,
                            double top, double znear, double zfar);
void adv_matrix_stack_perspective(adv_matrix_stack* s, double fovy_degrees, double aspect,
                                  double znear, double zfar);
void adv_matrix_stack_look_at(adv_matrix_stack* s, const double eye[3], const double center[3],
                              const double up[3]);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_MATRIX_STACK_H */
