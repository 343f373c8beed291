/* GL tests of the shadow and scene techniques: the classic pipeline and a target they draw
 * into, made and freed with the headless context, and cleared alike. GL tests only
 * (tests/common/advgl_test_gl.c). */
#ifndef ADVGL_TEST_CANVAS_H
#define ADVGL_TEST_CANVAS_H

#include <advgl/classic.h>
#include <advgl/gl.h>

/* adv_test_gl_setup, then *classic and a width x height RGBA8, depth24-stencil8 *target;
 * cmocka group setup's return value. */
int adv_test_canvas_setup(void** state, adv_classic* classic, adv_target* target, int width,
                          int height);
/* *target and *classic freed, then adv_test_gl_teardown. */
int adv_test_canvas_teardown(void** state, adv_classic* classic, adv_target* target);
/* Bind *target and clear it: colour rgba, depth 1, stencil 0. */
void adv_test_canvas_clear(const adv_target* target, const float rgba[4]);

#endif
