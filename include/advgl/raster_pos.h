/*
 * advgl/raster_pos.h -- the GL 1.x raster position and glDrawPixels, and wide points and lines
 * that do not pop at the viewport edge.
 *
 * Layer: advgl_gl. Course sections 4.5 "Moving the Current Raster Position" and 4.6
 * "Preventing Clipping of Wide Lines and Points" (SIGGRAPH '98, Programming with OpenGL:
 * Advanced Rendering).
 *
 * GL 3.3 core has no glRasterPos, glWindowPos, glBitmap or glDrawPixels; these are advgl's,
 * with GL 1.x's semantics, so that the course's problem can be shown and its fix applied:
 *   1. adv_raster_pos transforms a point like a vertex; the position is VALID only if the
 *      point lies inside the clip volume. Drawing at an invalid position does nothing: an
 *      image whose lower-left corner leaves the window vanishes whole ("pops"), although
 *      most of it would still be visible.
 *   2. The course's fix: set a valid position inside the window, then move it with
 *      glBitmap(0, 0, 0, 0, dx, dy) (here adv_raster_move), which may take it anywhere,
 *      outside the window too; the image is then drawn clipped, pixel for pixel.
 *      (adv_raster_window_pos, GL 1.4's glWindowPos, sets any position directly.)
 *   3. Wide points are clipped by their centre and wide lines are clipped before they are
 *      widened, so an n-pixel point whose centre leaves the viewport vanishes whole. The fix
 *      (adv_wide_guard_begin): enlarge the viewport by n - 1 pixels on each side, widen the
 *      projection to match (advgl/tiling.h's adv_tile_projection: every point keeps its
 *      pixel), and scissor to the original viewport, so primitives are clipped only where
 *      they can no longer reach a visible pixel.
 *
 * Coordinates: window coordinates are GL's, in pixels from the lower-left corner of the
 * framebuffer, y up; pixel (i, j) covers [i, i + 1) x [j, j + 1). Depth is window depth in
 * 0..1; glDepthRange is taken to be its default (0, 1).
 *
 * Image rows: an adv_image is stored top row first (advgl/image.h). adv_draw_pixels draws it
 * upright: its LAST row (the picture's bottom) is the row at the raster position, its row 0
 * the top row of the drawn rectangle. "GL row" j below counts from the picture's bottom,
 * j = height - 1 - (adv_image row); it is the row glDrawPixels would have read j-th.
 */
#ifndef ADVGL_RASTER_POS_H
#define ADVGL_RASTER_POS_H

#include <advgl/gl.h>
#include <advgl/image.h>
#include <cglm/cglm.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- the raster position (pure: no GL calls) ----------------------------------------- */

/* GL_CURRENT_RASTER_POSITION and GL_CURRENT_RASTER_POSITION_VALID. A zeroed struct is an
 * invalid position. */
typedef struct adv_raster {
    bool valid;
    float x, y; /* window coordinates, pixels */
    float z;    /* window depth, 0..1 */
    float w;    /* clip-space w */
} adv_raster;

/* glRasterPos4f: (x, y, z, w) in object coordinates through modelview and projection to clip
 * space; VALID when -w_c <= x_c, y_c, z_c <= w_c with w_c > 0 (inside the clip volume), and
 * then mapped by viewport (x, y, width, height, as glViewport) to window coordinates. An
 * invalid position keeps no coordinates (zeroed). Changes no GL state. */
void adv_raster_pos(adv_raster* r, float x, float y, float z, float w, mat4 modelview,
                    mat4 projection, const int viewport[4]);

/* glWindowPos3f: window coordinates directly (z clamped to 0..1); always valid, w = 1. */
void adv_raster_window_pos(adv_raster* r, float x, float y, float z);

/* glBitmap(0, 0, 0, 0, dx, dy): move a valid position by (dx, dy) pixels, to anywhere,
 * inside the window or not; an invalid one stays invalid (GL ignores glBitmap then). */
void adv_raster_move(adv_raster* r, float dx, float dy);

/* ---- drawing pixel rectangles -------------------------------------------------------- */

typedef struct adv_draw_pixels_desc {
    /* glPixelZoom. 0 means 1 (the default). GL row j and column i cover the window rectangle
     * between (x + zoom_x * i, y + zoom_y * j) and (x + zoom_x * (i + 1), y + zoom_y * (j + 1)):
     * a negative zoom draws leftwards or downwards from the raster position, mirrored
     * (zoom_y = -1 turns the picture upside down below the position). */
    float zoom_x, zoom_y;
} adv_draw_pixels_desc;

/* What a draw covers: the window pixels whose centre lies in the zoomed image and in the
 * clip rectangle (each axis's interval [min, max) of the image's edges), and the texels that
 * cover them. An empty result (nothing visible) has all sizes 0. */
typedef struct adv_pixel_footprint {
    int window[4];      /* x, y, width, height of the visible window pixels */
    uint32_t texels[4]; /* first column, first GL row, columns, rows of the texels used */
} adv_pixel_footprint;

/* The footprint of a width x height image drawn at r with the zoom of desc (NULL: 1, 1),
 * clipped to clip (x, y, width, height). False, and *f all zero, when nothing is visible or r
 * is invalid. Pure; any coordinates, however far outside, are safe. */
bool adv_pixel_footprint_compute(adv_pixel_footprint* f, const adv_raster* r, uint32_t width,
                                 uint32_t height, const adv_draw_pixels_desc* desc,
                                 const int clip[4]);

/* The GL objects adv_draw_pixels uses: its program, the full-screen triangle and the texture
 * the visible texels are uploaded to. */
typedef struct adv_pixels {
    adv_program program;
    adv_fullscreen fullscreen;
    GLuint texture;
    GLint u_image, u_origin, u_zoom, u_first, u_depth;
} adv_pixels;

/* Compile the program and create the texture. ADV_ERR_SHADER (a bug in advgl; logged).
 * Changes: nothing bound (the texture binding of the active unit and the VAO are restored). */
adv_result adv_pixels_init(adv_pixels* p);
/* Delete them; safe on a zeroed or failed struct; leaves it zeroed. */
void adv_pixels_deinit(adv_pixels* p);

/* glDrawPixels: draw img (U8 or F32, 1 to 4 channels: grey as luminance, grey + alpha as
 * luminance-alpha, a missing alpha as 1) with its lower-left corner at the raster position,
 * upright (see "Image rows"), at the zoom of desc (NULL: 1, 1). Nothing is drawn, and ADV_OK
 * returned, when r is invalid (the GL 1.x pop) or nothing is visible.
 * Clipping: to the current viewport and, when GL_SCISSOR_TEST is on, the scissor box. (GL 1.x
 * clipped pixel rectangles to the window, not the viewport; a 3.3 context cannot ask the size
 * of its default framebuffer, so set the viewport to the whole window to draw across it.)
 * Only the visible texels are uploaded, cut out of img with GL_UNPACK_ROW_LENGTH,
 * GL_UNPACK_SKIP_PIXELS and GL_UNPACK_SKIP_ROWS; each visible pixel gets the texel whose
 * rectangle holds its centre, unfiltered, at depth r->z (gl_FragDepth): the depth test and
 * depth mask, the stencil test, blending and the colour mask apply as the caller set them,
 * as they did to glDrawPixels' fragments.
 * Errors: ADV_ERR_LIMIT (logged) when the visible texels exceed GL_MAX_TEXTURE_SIZE (a zoom
 * far below 1; nothing drawn).
 * Requires: a framebuffer bound for drawing.
 * Changes, and restores: the viewport, program, VAO, texture unit 0's binding and sampler and
 * the active unit, the rasterisation (polygons filled, no culling; clip planes and rasterizer
 * discard never applied to pixel rectangles, nor polygon offset), the pixel-unpack state
 * (every GL_UNPACK_* parameter, GL_PIXEL_UNPACK_BUFFER).
 * Leaves: the pixels drawn and the contents of p->texture. */
adv_result adv_draw_pixels(adv_pixels* p, const adv_raster* r, const adv_image* img,
                           const adv_draw_pixels_desc* desc);

/* ---- wide points and lines at the viewport edge (course 4.6) -------------------------- */

/* What adv_wide_guard_begin changed, to be put back by adv_wide_guard_end. */
typedef struct adv_wide_guard {
    GLint viewport[4], scissor_box[4];
    GLboolean scissor_test;
    uint32_t margin; /* pixels added on each side: ceil(widest) - 1 */
    GLint window[4]; /* the enlarged viewport set */
} adv_wide_guard;

/* Prepare to draw points and lines up to `widest` pixels wide (point size or line width, >=
 * 1) so that they are clipped only beyond where they could reach a visible pixel: with
 * margin m = ceil(widest) - 1, the viewport V becomes V grown by m on every side, the scissor
 * box the visible region (V, intersected with the scissor box when the scissor test was on)
 * with the test enabled, and *guarded the projection to draw with: `projection` widened so
 * that every point lands on the pixel it had in V (adv_tile_projection of the window
 * (-m, -m, V.w + 2m, V.h + 2m) of a V.w x V.h image).
 * ADV_ERR_LIMIT (logged, nothing changed, *guarded = projection) when the enlarged viewport
 * exceeds GL_MAX_VIEWPORT_DIMS.
 * Requires: the viewport (and scissor) of the visible region set.
 * Leaves: the viewport, scissor box and GL_SCISSOR_TEST so set, until adv_wide_guard_end
 * (on ADV_ERR_LIMIT, nothing). */
adv_result adv_wide_guard_begin(adv_wide_guard* g, float widest, mat4 projection, mat4 guarded);
/* Leaves: the viewport, scissor box and GL_SCISSOR_TEST adv_wide_guard_begin found. */
void adv_wide_guard_end(const adv_wide_guard* g);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_RASTER_POS_H */
