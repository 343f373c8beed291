/*
 * advgl/dewarp_gl.h -- the GL passes of image warping and dewarping (course 5.15): the warp
 * grid of advgl/dewarp.h drawn textured by the source image (the course's way), and, for
 * comparison, a per-pixel path that evaluates the same mapping in a fragment shader.
 *
 * Layer: advgl_gl. The lens models, the inverse mapping and the grid are advgl/dewarp.h; the
 * grid is drawn by advgl/distortion_gl.h's grid pass (4.7's warp grids are the same kind of
 * mesh: positions in the output's NDC, texcoords in the source image).
 *
 * Use:
 *   1. The source image in a 2D texture (adv_texture_init, GL_LINEAR, GL_CLAMP_TO_EDGE for
 *      cv::undistort's result at the border; its first row at t = 0 as adv_texture_init
 *      uploads an adv_image).
 *   2. adv_dewarp_grid_build, then adv_distortion_grid_upload (advgl/distortion_gl.h).
 *   3. Bind the output framebuffer with a viewport of the output's size (desc->width x
 *      height; another size scales the output over it), clear it, and call
 *      adv_dewarp_draw_grid or adv_dewarp_draw_pixels. Output pixels whose source lies
 *      outside the source image (or that have none) keep the clear colour.
 *   adv_target_read then gives the output in adv_image order (its first row at the top).
 *   A source that is itself a render target (a rendered view, another warp's output) has its
 *   rows bottom-up: set desc->source_bottom_up (demos/dewarp.c chains four warps so).
 *
 * Grid against per pixel: the grid interpolates the source position linearly per cell (an
 * error falling as h^2, advgl/dewarp.h), the per-pixel path has only float rounding; both
 * filter the source with its own filters. gl.dewarp (llvmpipe, 320 x 240): the per-pixel
 * path and a 64 x 48 grid are within 2/255 of cv::undistort at every pixel whose source is
 * 2 px inside the source image; the default 32 x 24 grid within 4/255 on its sharp edges.
 *
 * State contract of both draw functions (the form: advgl/gl.h):
 *   Requires: a framebuffer bound with its viewport set, and the source texture complete.
 *   Changes, and restores: the program, texture unit 0's GL_TEXTURE_2D binding and sampler
 *             and the active unit, the VAO, the depth test, blending, the logic op and the
 *             stencil test (off), the colour mask (all on), the rasterisation (polygons
 *             filled, no culling, no clip distance, rasterizer discard or polygon offset).
 *   Leaves: only the pixels it drew; depth is neither tested nor written.
 */
#ifndef ADVGL_DEWARP_GL_H
#define ADVGL_DEWARP_GL_H

#include <advgl/dewarp.h>
#include <advgl/distortion_gl.h>
#include <advgl/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct adv_dewarp_gl {
    adv_distortion_warp warp; /* the grid pass (advgl/distortion_gl.h) */
    adv_program pixel[2];     /* fullscreen.vert + dewarp_pixel.frag, per adv_dewarp_direction,
                                 drawn with warp's full-screen triangle */
} adv_dewarp_gl;

/* Compile the programs. ADV_ERR_SHADER (logged) on failure. Changes, and restores: the VAO
 * binding. Leaves: nothing. */
adv_result adv_dewarp_gl_init(adv_dewarp_gl* d);
void adv_dewarp_gl_deinit(adv_dewarp_gl* d);

/* The grid warp: `grid` (adv_dewarp_grid_build, uploaded by adv_distortion_grid_upload)
 * textured by `source`. */
void adv_dewarp_draw_grid(const adv_dewarp_gl* d, GLuint source, const adv_gl_mesh* grid);

/* The same warp per pixel: every fragment computes adv_dewarp_map of its output pixel
 * (in float; the inverse of the pinhole and fisheye models by up to 20 Newton steps) and
 * fetches `source` there. desc must pass adv_dewarp_check (ADV_ASSERT; its grid size is
 * not used). */
void adv_dewarp_draw_pixels(const adv_dewarp_gl* d, GLuint source, const adv_dewarp_desc* desc);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_DEWARP_GL_H */
