/*
 * advgl/texture_tiles.h -- a texture larger than GL allows, as tiles with borders (course 5.1,
 * Figure 24): the GL-free half. The GL half, which uploads and draws, is advgl/texture_tiles_gl.h.
 *
 * Layer: advgl_image (src/image/texture_tiles.c: the grid, the tile images and the texture
 * matrices; src/image/texture_tiles_clip.c: the clipper, on plain arrays). No GL; the header
 * includes only core and image.
 *
 * The technique (course 5.1, "texture border"): an image too large for one texture (or larger
 * than a chosen tile size) is cut into tiles, each loaded as its own texture and used in its
 * own pass.
 *   1. Split. A W x H image is cut into columns x rows tiles of tile_width x tile_height
 *      texels (the interior); the last column and row are narrower or lower when the sizes do
 *      not divide (300 in tiles of 64: 4 x 64 + 44). Tiles are counted in image order: column
 *      0 at the left, row 0 at the image's top row, which advgl/texture.h uploads at t = 0, so
 *      tile (c, r) covers s in [c tw / W, (c + 1) tw / W) and t in [r th / H, (r + 1) th / H).
 *   2. Borders. GL_LINEAR at a tile's edge blends the edge texel with its neighbour, which
 *      lives in the next tile. GL 1.x gave each tile a one-texel border copied from its
 *      neighbours; GL 3.3 core has no texture borders, so each tile IMAGE is made (w + 2) x
 *      (h + 2) with the border stored as ordinary texels around the interior, and the
 *      texture matrix maps the interior onto [1/(w+2), (w+1)/(w+2)]: a sample near the seam
 *      then reads the same two texels as the whole image would (the tile texture clamps to
 *      its edge, which is the border, and the border is never reached past its centre).
 *      At the image's own edges the border is the edge texel repeated (ADV_TILE_EDGE_CLAMP,
 *      what GL_CLAMP_TO_EDGE on the whole image samples) or the texel of the opposite edge
 *      (ADV_TILE_EDGE_REPEAT, what GL_REPEAT samples near s = 0 or 1).
 *   3. Clip. Each triangle is clipped against each tile's region in (s, t) (Sutherland-
 *      Hodgman against the four edges), positions and texture coordinates interpolated
 *      alike, and the convex piece drawn as a fan with that tile bound (Figure 24). The
 *      pieces of one triangle cover it exactly once: neighbouring regions share their edge
 *      (overlapping only there, with zero area), and an intersection point is computed from
 *      its segment's endpoints in one canonical order, so the two sides of a tile edge, or
 *      two triangles sharing an edge, cut the same segment into bit-identical vertices.
 *      The outer edges of the edge tiles reach to infinity, so coordinates outside [0, 1] are
 *      drawn by the edge tiles, clamped (with ADV_TILE_EDGE_REPEAT the tiles do not repeat
 *      beyond [0, 1]: keep coordinates within it).
 *   4. Texture matrix. Per tile: s' = (s W - x0 + b) / (w + 2b), t' likewise, b the border (1,
 *      or 0 for the control without borders): the course's scale and translate on the
 *      texture matrix stack.
 *
 * Sources: the course notes, section 5.1 (texture borders, tiling) and Figure 24; OpenGL 1.2
 * specification 3.8.5 (texture borders, GL_LINEAR sampling).
 */
#ifndef ADVGL_TEXTURE_TILES_H
#define ADVGL_TEXTURE_TILES_H

#include <advgl/core.h>
#include <advgl/image.h>

#include <math.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum adv_tile_edge {
    ADV_TILE_EDGE_CLAMP = 0, /* border at the image edge = the edge texel (default) */
    ADV_TILE_EDGE_REPEAT     /* border at the image edge = the opposite edge's texel */
} adv_tile_edge;

typedef struct adv_texture_tiles_desc {
    uint32_t tile_width;  /* interior texels per tile, required >= 1 */
    uint32_t tile_height; /* default (0): tile_width */
    bool no_border;       /* tiles without borders: the seams show (the control); default off */
    adv_tile_edge edge;   /* what the border holds at the image's edges; default clamp */
} adv_texture_tiles_desc;

/* How an image is cut. */
typedef struct adv_texture_tile_grid {
    uint32_t image_width, image_height;
    uint32_t tile_width, tile_height; /* interior, nominal: edge tiles may be smaller */
    uint32_t columns, rows;           /* ceil(image / tile) */
    uint32_t border;                  /* 1, or 0 with no_border */
    adv_tile_edge edge;
} adv_texture_tile_grid;

/* A tile's interior in texels of the image: columns [x0, x1), rows [y0, y1) (row 0 the top). */
typedef struct adv_texture_tile_span {
    uint32_t x0, y0, x1, y1;
} adv_texture_tile_span;

/* Fill *g. ADV_ERR_INVALID_ARGUMENT (logged) for an empty image, a tile size of 0 or an edge
 * mode out of range; *g is zeroed then. */
adv_result adv_texture_tile_grid_init(adv_texture_tile_grid* g, uint32_t image_width,
                                      uint32_t image_height, const adv_texture_tiles_desc* desc);

/* columns * rows. */
size_t adv_texture_tile_count(const adv_texture_tile_grid* g);

/* Interior of tile (column, row); both must be in range (ADV_ASSERT). Inline, like
 * adv_texture_tile_region below, so that the image and geom layers share one definition. */
static inline adv_texture_tile_span adv_texture_tile_span_of(const adv_texture_tile_grid* g,
                                                             uint32_t column, uint32_t row)
{
    ADV_ASSERT(column < g->columns && row < g->rows);
    uint32_t x0 = column * g->tile_width, y0 = row * g->tile_height;
    uint32_t wx = g->image_width - x0, wy = g->image_height - y0;
    adv_texture_tile_span sp = { x0, y0, x0 + (wx < g->tile_width ? wx : g->tile_width),
                                 y0 + (wy < g->tile_height ? wy : g->tile_height) };
    return sp;
}

/* dst = tile (column, row) of src with its border: (w + 2b) x (h + 2b) texels of src's type
 * and channels, the interior at (b, b). src must have the grid's size (ADV_ERR_INVALID_ARGUMENT,
 * logged, otherwise). dst is initialised here (zeroed on failure); allocator may be NULL. */
adv_result adv_texture_tile_extract(adv_image* dst, const adv_image* src,
                                    const adv_texture_tile_grid* g, uint32_t column, uint32_t row,
                                    const adv_allocator* allocator);

/* The texture matrix of tile (column, row): global (s, t, r, q) to the tile texture's, column
 * major (a cglm mat4 / glLoadMatrixf layout): s' = (s W - x0 + b) / (w + 2b) with w the tile's
 * interior width, and t' likewise; r and q pass through. */
void adv_texture_tile_matrix(const adv_texture_tile_grid* g, uint32_t column, uint32_t row,
                             float m[16]);

/* ---- clipping in texture space ------------------------------------------------ */

/* A rectangle in (s, t): s0 <= s <= s1, t0 <= t <= t1. Sides may be infinite. */
typedef struct adv_st_rect {
    float s0, t0, s1, t1;
} adv_st_rect;

/* Tile (column, row)'s region in (s, t): its interior span over the image size, with the
 * outer sides of the edge tiles at -+INFINITY (step 3). Neighbours share their edge values
 * bit for bit (each is one division of an integer texel index). Inline so that both layers
 * use the one definition. */
static inline adv_st_rect adv_texture_tile_region(const adv_texture_tile_grid* g, uint32_t column,
                                                  uint32_t row)
{
    adv_texture_tile_span sp = adv_texture_tile_span_of(g, column, row);
    adv_st_rect r = { (float)sp.x0 / (float)g->image_width, (float)sp.y0 / (float)g->image_height,
                      (float)sp.x1 / (float)g->image_width, (float)sp.y1 / (float)g->image_height };
    if (column == 0)
        r.s0 = -INFINITY;
    if (row == 0)
        r.t0 = -INFINITY;
    if (column + 1 == g->columns)
        r.s1 = INFINITY;
    if (row + 1 == g->rows)
        r.t1 = INFINITY;
    return r;
}

/* Most vertices a convex polygon of n vertices has after clipping to a rectangle. */
#define ADV_ST_CLIP_BOUND(n) ((n) + 4)

/* Clip the convex polygon src[0..src_count) (interleaved vertices of floats_per_vertex floats,
 * (s, t) at floats st_offset and st_offset + 1) to rect (Sutherland-Hodgman, one side after
 * the other). Every float of a vertex is interpolated linearly. Writes at most
 * ADV_ST_CLIP_BOUND(src_count) vertices (dst_capacity must allow that: ADV_ASSERT) and
 * returns their count; 0 when fewer than 3 are left. The rectangle is closed: a polygon that
 * only touches it (at a point, along a side) comes back degenerate, of zero area, which
 * rasterizes nothing (it is not dropped, since a triangle whose texture coordinates are all
 * equal has zero area in (s, t) and still covers pixels). src_count <= 64,
 * floats_per_vertex <= 16. */
size_t adv_st_clip_polygon(float* dst, size_t dst_capacity, const float* src, size_t src_count,
                           size_t floats_per_vertex, size_t st_offset, const adv_st_rect* rect);

/* Most vertices adv_texture_tile_clip_mesh writes for triangle_count triangles: each triangle
 * clipped to one rectangle is at most a heptagon, i.e. 5 triangles. */
#define ADV_TILE_CLIP_MESH_BOUND(triangle_count) ((triangle_count)*15)

/* The pieces of a triangle mesh that tile (column, row) draws, as a triangle list (fans of
 * the clipped polygons): dst_positions gets 3 floats and dst_texcoords 2 per vertex, at most
 * ADV_TILE_CLIP_MESH_BOUND(triangles) vertices (dst_capacity, in vertices, must allow that:
 * ADV_ASSERT). Source: positions (3 floats) and texcoords (2) per vertex, triangles from
 * indices[0..index_count) or, when indices is NULL, vertices 0..vertex_count in threes
 * (counts multiples of 3, indices < vertex_count: ADV_ASSERT). Returns the vertex count. */
size_t adv_texture_tile_clip_mesh(float* dst_positions, float* dst_texcoords, size_t dst_capacity,
                                  const float* positions, const float* texcoords,
                                  size_t vertex_count, const uint32_t* indices, size_t index_count,
                                  const adv_texture_tile_grid* g, uint32_t column, uint32_t row);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_TEXTURE_TILES_H */
