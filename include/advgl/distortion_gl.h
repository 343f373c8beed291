/*
 * advgl/distortion_gl.h -- the GL passes of distortion correction (course 4.7): draw the
 * observer's picture, pre-distorted, into a projector's framebuffer; and, to see the result
 * without a projector, draw the screen lit by the projector's image as the observer sees it.
 *
 * Layer: advgl_gl. The geometry (frusta, homography, warp grid) is advgl/distortion.h.
 *
 * Use:
 *   1. Render the observer's view into a texture: an adv_target (advgl/gl.h) bound with
 *      adv_target_bind, drawn with the observer's matrices (adv_distortion_offaxis for a
 *      flat screen, adv_distortion_camera_matrices for a curved one), then
 *      adv_target_resolve. Its color_tex is the picture.
 *   2. Bind the projector's framebuffer and viewport, clear it, then
 *        - a flat screen lit at an angle: adv_distortion_warp_draw_keystone with the
 *          adv_keystone's texture_matrix (one triangle over the image, textureProj);
 *        - a curved screen: adv_distortion_warp_draw_grid with the grid of
 *          adv_warp_grid_build uploaded by adv_distortion_grid_upload.
 *      Projector pixels whose light falls outside the observer's picture are left as
 *      cleared (discarded per fragment).
 *   3. Optionally, adv_distortion_warp_draw_projected: the screen's surface mesh, textured by
 *      the projector's image as a projective texture, from any camera: what the observer
 *      would see on the real screen.
 *
 * State contract of every draw function (the form: advgl/gl.h):
 *   Requires: a framebuffer bound with its viewport set (it draws into the whole viewport),
 *             and the texture given complete (level 0 with a non-mipmap filter or full
 *             mipmaps).
 *   Changes, and restores: the program, texture unit 0's GL_TEXTURE_2D binding and sampler
 *             and the active unit, the VAO, the depth test (off; draw_projected keeps the
 *             caller's), blending, the logic op and the stencil test (off), the colour mask
 *             (all on), the rasterisation (polygons filled, no culling, no clip distance,
 *             rasterizer discard or polygon offset).
 *   Leaves: only the pixels it drew. Depth is neither tested nor written, except by
 *           draw_projected, which tests and writes depth when the bound framebuffer has a
 *           depth buffer and GL_DEPTH_TEST was enabled by the caller.
 */
#ifndef ADVGL_DISTORTION_WARP_H
#define ADVGL_DISTORTION_WARP_H

#include <advgl/distortion.h>
#include <advgl/gl.h>
#include <advgl/mesh.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct adv_distortion_warp {
    adv_program grid;     /* distortion_grid.vert + distortion_warp.frag */
    adv_program keystone; /* distortion_keystone.vert + distortion_warp.frag */
    adv_program surface;  /* distortion_surface.vert + distortion_warp.frag */
    adv_fullscreen triangle;
} adv_distortion_warp;

/* Compile the three programs. ADV_ERR_SHADER (logged) on failure. Changes, and restores: the
 * VAO binding. Leaves: nothing. */
adv_result adv_distortion_warp_init(adv_distortion_warp* w);
void adv_distortion_warp_deinit(adv_distortion_warp* w);

/* Upload a triangle mesh with positions and texcoords (a warp grid, a curved screen mesh)
 * into *dst. ADV_ERR_INVALID_ARGUMENT (logged) when it has no texcoords or fails
 * adv_mesh_validate. Changes, and restores: what adv_gl_mesh_init changes. */
adv_result adv_distortion_grid_upload(adv_gl_mesh* dst, const adv_mesh* grid);

/* The grid warp: each grid vertex at its projector NDC, textured by `observer_texture` at its
 * observer image coordinates. */
void adv_distortion_warp_draw_grid(const adv_distortion_warp* w, GLuint observer_texture,
                                   const adv_gl_mesh* grid);

/* The keystone correction: the whole viewport, texture coordinates texture_matrix * (x, y, 0,
 * 1) of each pixel's NDC, divided per fragment. */
void adv_distortion_warp_draw_keystone(const adv_distortion_warp* w, GLuint observer_texture,
                                       mat4 texture_matrix);

/* The picture unwarped over the whole viewport: what an uncorrected projector shows (the
 * keystone pass with texture coordinates 0.5 NDC + 0.5). */
void adv_distortion_warp_draw_plain(const adv_distortion_warp* w, GLuint texture);

/* The screen as a camera sees it when the projector shows `projector_texture`: `surface`
 * (world positions) drawn with `view_projection`, each point coloured by the projector's image
 * where the projector's `projector_view_projection` puts it, and `unlit` (RGBA) where the
 * projector's light does not reach. The projector is not occlusion-tested (no shadow map):
 * right for the concave screens and flat screens here, where every point the projector's
 * frustum covers is lit. */
void adv_distortion_warp_draw_projected(const adv_distortion_warp* w, GLuint projector_texture,
                                        mat4 projector_view_projection, mat4 view_projection,
                                        const adv_gl_mesh* surface, const float unlit[4]);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_DISTORTION_WARP_H */
