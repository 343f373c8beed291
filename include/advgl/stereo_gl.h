/*
 * advgl/stereo_gl.h -- a stereo pair (course 4.1, "Stereo Viewing") shown on an ordinary
 * display: the red/cyan anaglyph, each eye drawn into its own colour channels of one picture.
 * The eyes' matrices are advgl/stereo.h's (the GL-free half of this technique).
 *
 * Layer: advgl_gl. Requires a current GL 3.3 core context.
 *
 * The technique, as the course's era drew it without a stereo visual:
 *   1. Compute both eyes' views of the rig (adv_stereo_eye_compute).
 *   2. Colour writes limited to red (and alpha): draw the scene with the left eye's view.
 *   3. Clear the depth buffer, so the right eye's surfaces are hidden only by its own.
 *   4. Colour writes limited to green and blue (and alpha): draw the scene with the right
 *      eye's view.
 *   5. Colour writes back as they were.
 * Red-left, cyan-right glasses then give each eye its own image. A point at the fusion distance
 * lands on the same pixel in both (no fringe); nearer and farther points are split along x by
 * the parallax advgl/stereo.h derives. The picture's red channel is exactly what the left eye
 * drawn alone would put there, and its green and blue exactly the right eye's (gl.stereo holds
 * it to that), so what a quad-buffered display would show in each eye's buffer is in one image.
 *
 * Where the window system grants a stereo visual, draw each eye whole into GL_BACK_LEFT and
 * GL_BACK_RIGHT instead (advgl/demo.h's driver does that for demos that set adv_demo.stereo);
 * side by side and over/under are two viewports (adv_demo_panel) with one eye each.
 */
#ifndef ADVGL_STEREO_GL_H
#define ADVGL_STEREO_GL_H

#include <advgl/gl.h>
#include <advgl/stereo.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct adv_anaglyph_desc {
    /* required: draw the scene for one eye with view->projection and modelview =
     * view->view * viewing * modeling (advgl/stereo.h, step 5), with the colour mask and depth
     * state it finds (it must not change the colour mask) */
    void (*draw)(void* user, adv_stereo_eye eye, const adv_stereo_view* view);
    void* user; /* passed to draw */
} adv_anaglyph_desc;

/* Draw the red/cyan anaglyph of the scene seen by `rig` into the bound draw framebuffer,
 * within the current viewport: the left eye into red, the right eye into green and blue
 * (steps above). The rig's screen_width / screen_height should be the viewport's aspect ratio.
 * Nothing is cleared but the depth buffer between the eyes (within the scissor box when the
 * scissor test is on): clear colour and depth before, as for one picture.
 * Errors: ADV_ERR_INVALID_ARGUMENT when the rig is invalid (as adv_stereo_eye_compute, logged);
 * nothing is drawn then.
 * Requires: the depth state the scene is drawn with (test, function, writes on).
 * Changes, and restores: the colour write mask (red and alpha for the left eye, green, blue
 *   and alpha for the right), the depth write mask (on for the clear between the eyes, the
 *   caller's for each eye) -- and, since the whole context state is saved around the call,
 *   whatever draw changes (texture unit 0 is active while it runs).
 * Leaves: the colour buffer with both eyes, alpha as the right eye wrote it where it drew;
 *   the depth buffer with the right eye's depth. No other state. */
adv_result adv_stereo_anaglyph_draw(const adv_stereo_desc* rig, const adv_anaglyph_desc* desc);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_STEREO_GL_H */
