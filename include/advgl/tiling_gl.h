/*
 * advgl/tiling_gl.h -- render an image of any size tile by tile (course 4.4) and hand it
 * out as bands of finished rows, top first, so the whole image is never in memory.
 *
 * Layer: advgl_gl. The tile projections are advgl/tiling.h's; the PNG streaming writer that
 * usually takes the bands is advgl/png.h's (adv_png_writer_write_rows), joined by the caller
 * (`advgl tile`, tools/cmd_tile.c), since advgl_gl does not use advgl_io.
 *
 * Steps:
 *   1. Cut the W x H image into tiles (adv_tile_grid); make one render target of the tile
 *      size plus the margin on each side, and one band buffer of W x tile_height RGBA8.
 *   2. For each row of tiles from the top, for each tile from the left: bind the target,
 *      clear it, set the viewport to the tile's window (the tile grown by `margin`, course
 *      4.6) at the target's origin, scissor to the tile inside it, and call draw() with the
 *      window's projection: the full projection restricted by the NDC matrix (method
 *      ADV_TILE_NDC, any projection) or the split frustum (ADV_TILE_FRUSTUM).
 *   3. Read the tile back (adv_gl_read_pixels) into its place in the band.
 *   4. When the row of tiles is complete, give the band (W x band height, top row first) to
 *      band(); then the next row overwrites it.
 * Memory: one band (W x tile_height x 4 bytes) and one tile readback; GL holds one target.
 *
 * Margins: a point of size n or a line of width n whose centre lies outside the tile still
 * covers pixels inside it, but GL clips points by their centre and lines before widening.
 * With margin >= n - 1 (the course's rule) the primitive is clipped only outside the window,
 * beyond where it can reach the tile, and the scissor keeps the tile's pixels only; the
 * window's projection maps every point to the same pixel as the full image's viewport would.
 */
#ifndef ADVGL_TILE_RENDER_H
#define ADVGL_TILE_RENDER_H

#include <advgl/gl.h>
#include <advgl/image.h>
#include <advgl/tiling.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum adv_tile_method {
    ADV_TILE_NDC = 0, /* default: scale and translate NDC in front of desc->projection */
    ADV_TILE_FRUSTUM  /* split desc->frustum at the tile's edges */
} adv_tile_method;

/* What draw() is told about the tile it draws. */
typedef struct adv_tile_view {
    adv_tile_rect tile;    /* the tile's pixels in the full image (GL coordinates, y up) */
    adv_tile_rect window;  /* the tile grown by the margin: what the viewport shows */
    float proj[16];        /* column-major projection for the window */
    int viewport[4];       /* the viewport set: 0, 0, window.width, window.height */
    uint64_t index, count; /* this tile's number (from 0, in drawing order) and the total */
} adv_tile_view;

/* Draw the scene for one tile. Called with the target bound, cleared (colour to
 * desc->clear_color, depth 1, stencil 0), the viewport at v->viewport and the scissor test
 * enabled at the tile (a callback may change the scissor, e.g. adv_csg_draw does: only the
 * tile's pixels are read back whatever it draws around them). Returns ADV_OK to go on; any
 * error stops the render and is returned by adv_tile_render. */
typedef adv_result (*adv_tile_draw_fn)(void* user, const adv_tile_view* v);

/* Take finished rows: band is W x (rows) RGBA U8, top row first; rows above it came in
 * earlier calls. The pixels are valid during the call only. */
typedef adv_result (*adv_tile_band_fn)(void* user, const adv_image* band);

/* Called after each tile with the tiles done so far (1..count). */
typedef void (*adv_tile_progress_fn)(void* user, uint64_t done, uint64_t count);

typedef struct adv_tile_render_desc {
    uint32_t width, height;           /* required: the full image, >= 1 each */
    uint32_t tile_width, tile_height; /* default: adv_tile_default_size */
    uint32_t margin;                  /* pixels drawn around each tile; default 0. Use n - 1
                                         for n-pixel points and lines. */
    adv_tile_method method;           /* default ADV_TILE_NDC */
    const float* projection;          /* ADV_TILE_NDC: the full image's projection (16 floats,
                                         column-major), required */
    const adv_tile_frustum* frustum;  /* ADV_TILE_FRUSTUM: the full image's frustum, required */
    float clear_color[4];             /* default 0, 0, 0, 0 */
    size_t max_band_bytes;            /* for the default tile height; default 64 MiB */
    adv_tile_draw_fn draw;            /* required */
    void* draw_user;
    adv_tile_band_fn band; /* required */
    void* band_user;
    adv_tile_progress_fn progress; /* optional */
    void* progress_user;
} adv_tile_render_desc;

/* The default tile size for desc: the largest render target (the smallest of
 * GL_MAX_RENDERBUFFER_SIZE, GL_MAX_TEXTURE_SIZE and GL_MAX_VIEWPORT_DIMS, less twice the
 * margin), but at most 1024 wide and 1 Mpixel in all (a software rasteriser such as
 * llvmpipe holds the target in main memory: a 16384^2 target would be 2 GiB), no larger than
 * the image, and no taller than keeps one band within desc->max_band_bytes (at least one
 * row). Writes *w, *h. ADV_ERR_INVALID_ARGUMENT (logged) when the margin leaves no room.
 * Requires a current context; changes nothing. */
adv_result adv_tile_default_size(const adv_tile_render_desc* desc, uint32_t* w, uint32_t* h);

/* Render the whole image (steps above). Errors: ADV_ERR_INVALID_ARGUMENT (logged) for a tile
 * plus margins beyond the largest render target, or a missing projection/frustum;
 * ADV_ERR_OUT_OF_MEMORY for the band; a target or readback failure; or the first error draw()
 * or band() returned. Tiles are drawn one after another: the band calls come in order,
 * and after an error no more calls are made.
 * Requires: a current GL 3.3 core context; GL_RASTERIZER_DISCARD off (which would drop the
 * clears and draws).
 * Changes, and restores: the whole state advgl's mechanism saves (src/gl/internal.h), which
 * includes the framebuffer bindings, viewport, scissor test and box, the clear colour, depth
 * and stencil values, the pixel-pack state of the readbacks, and whatever draw() changes.
 * Leaves: nothing (its target is created and deleted). */
adv_result adv_tile_render(const adv_tile_render_desc* desc);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_TILE_RENDER_H */
