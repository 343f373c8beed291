/*
 * advgl/tiling.h -- image tiling (course 4.4): the projection of one tile of an image too
 * large for the framebuffer, by both of the course's methods.
 *
 * Layer: advgl_geom (core, cglm, libm; no GL). The GL side, which renders the tiles and
 * streams them out, is advgl/tiling_gl.h.
 *
 * A W x H image is cut into columns x rows tiles of tile_width x tile_height pixels, from the
 * lower left corner as GL counts pixels (x right, y up). The last column and the top row are
 * narrower or lower when the sizes do not divide: 301 pixels in tiles of 64 are 4 x 64 + 45.
 * Each tile is then rendered with a projection that maps its part of the full view onto the
 * whole viewport:
 *   1. Splitting the frustum (course 4.4, first method): glFrustum's (or glOrtho's) left,
 *      right, bottom and top are cut at the tile's edges; znear and zfar stay. Works for a
 *      projection given by its frustum (adv_tile_frustum_split).
 *   2. Scaling and translating NDC (course 4.4, "a better approach"): in front of ANY
 *      projection P, M = S * T with T moving the tile's centre to the NDC origin and S
 *      scaling its extent, xScale = W / w, up to 2 x 2 NDC units (adv_tile_ndc_matrix). The
 *      course's glScalef; glTranslatef; setProjection() order: P_tile = M * P.
 * Both give the same matrix for a glFrustum or glOrtho projection (tests/cpu/test_tiling.c).
 * Depth is untouched: z and w of clip space are those of P, so a tile's depth buffer holds
 * the values the full image's would.
 *
 * Round-off (the course's guard). The course computes `left = i * tileWidth; right = (i + 1)
 * * tileWidth` as integers even when tileWidth has a fraction, so that one tile's right edge
 * IS the next tile's left edge, and warns that the frustum bounds need the same care. Here
 * every edge is an integer pixel index (x0 = column * tile_width, never a running sum), and
 * every bound derived from it is computed by one function of that integer alone:
 *     edge(x) = left + (right - left) * x / W      (in double)
 * so two tiles that share pixel edge x compute bit-identical bounds from it, and the last
 * edge (x = W) gives exactly `right`. Nothing is accumulated across tiles.
 *
 * Margins (course 4.6, for wide lines and points): a tile is rendered through a larger
 * window (adv_tile_expand: n - 1 pixels on each side for n-pixel primitives) and scissored
 * to the tile; windows may reach outside the image, and every function here takes such a
 * window as well as a tile.
 */
#ifndef ADVGL_TILING_H
#define ADVGL_TILING_H

#include <advgl/core.h>
#include <cglm/cglm.h>

#ifdef __cplusplus
extern "C" {
#endif

/* A pixel rectangle of the full image: lower left corner (x, y), GL window coordinates of
 * the full image (y up), and its size. A window expanded by a margin may start below 0. */
typedef struct adv_tile_rect {
    int64_t x, y;
    uint32_t width, height;
} adv_tile_rect;

/* How a W x H image is cut. */
typedef struct adv_tile_grid {
    uint32_t image_width, image_height;
    uint32_t tile_width, tile_height; /* nominal; edge tiles may be smaller */
    uint32_t columns, rows;           /* ceil(image / tile) */
} adv_tile_grid;

/* A frustum as glFrustum (perspective) or glOrtho takes it. */
typedef struct adv_tile_frustum {
    bool orthographic;
    double left, right, bottom, top, znear, zfar;
} adv_tile_frustum;

/* Fill g. Requires every size >= 1; tiles larger than the image are clamped to it. */
void adv_tile_grid_init(adv_tile_grid* g, uint32_t image_width, uint32_t image_height,
                        uint32_t tile_width, uint32_t tile_height);

/* Number of tiles (columns * rows). */
uint64_t adv_tile_grid_count(const adv_tile_grid* g);

/* Tile (column, row), row 0 at the bottom (GL's order): x = column * tile_width and width
 * min(tile_width, W - x), likewise in y. Requires column < columns, row < rows. */
adv_tile_rect adv_tile_grid_tile(const adv_tile_grid* g, uint32_t column, uint32_t row);

/* r grown by margin pixels on every side. */
adv_tile_rect adv_tile_expand(adv_tile_rect r, uint32_t margin);

/* Method 1: the bounds of the full frustum cut at window's edges (see "Round-off" above):
 * dst->left = edge(window.x), dst->right = edge(window.x + width), same in y; the projection
 * type, znear and zfar are copied. window may be any rectangle (with a margin, partly
 * outside the image). */
void adv_tile_frustum_split(adv_tile_frustum* dst, const adv_tile_frustum* full,
                            uint32_t image_width, uint32_t image_height, adv_tile_rect window);

/* glFrustum's or glOrtho's matrix of f (advgl/matrix_stack.h). */
void adv_tile_frustum_matrix(mat4 dst, const adv_tile_frustum* f);

/* Method 2: the matrix that maps window's part of NDC ([2x/W - 1, 2(x+w)/W - 1] in x, the
 * same in y) onto [-1, 1]^2, z and w unchanged: x' = sx * x + tx with sx = W / w and
 * tx = (W - 2x - w) / w (the course's xScale and xScale * xOffset). */
void adv_tile_ndc_matrix(mat4 dst, uint32_t image_width, uint32_t image_height,
                         adv_tile_rect window);

/* dst = adv_tile_ndc_matrix(window) * full_projection, in double (dst may alias it). */
void adv_tile_projection(mat4 dst, mat4 full_projection, uint32_t image_width,
                         uint32_t image_height, adv_tile_rect window);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_TILING_H */
