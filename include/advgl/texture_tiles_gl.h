/*
 * advgl/texture_tiles_gl.h -- draw through a texture too large for GL, as tiles with borders
 * (course 5.1, Figure 24): the GL half of advgl/texture_tiles.h.
 *
 * Layer: advgl_gl. Requires a current GL context.
 *
 * 1. adv_tiled_texture_init cuts the image into tiles (advgl/texture_tiles.h, one tile image
 *    at a time, so the whole set is never in memory twice) and uploads each as a GL_LINEAR,
 *    GL_CLAMP_TO_EDGE 2D texture (advgl/texture.h) of (w + 2) x (h + 2) texels: the border
 *    GL 3.3 no longer has, stored as texels.
 * 2. adv_tiled_mesh_init clips a triangle mesh (positions and texture coordinates over the
 *    whole image) against every tile's region in (s, t) once, and uploads each tile's pieces
 *    as one mesh.
 * 3. adv_tiled_texture_draw draws, per tile with pieces, those pieces through the classic
 *    pipeline (advgl/classic.h) with the tile bound and the tile's texture matrix -- the
 *    course's pass per tile with glTexImage2D, glMatrixMode(GL_TEXTURE), glScale and
 *    glTranslate. With borders, GL_LINEAR across the tile edges is the single texture's;
 *    without (the control, `no_border`) each tile clamps at its own edge and the seams show.
 */
#ifndef ADVGL_TILED_TEXTURE_H
#define ADVGL_TILED_TEXTURE_H

#include <advgl/classic.h>
#include <advgl/gl.h>
#include <advgl/texture.h>
#include <advgl/texture_tiles.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct adv_tiled_texture_desc {
    uint32_t tile_width;  /* interior texels; default (0): GL_MAX_TEXTURE_SIZE - 2, so that a
                             tile with its border is the largest texture GL allows */
    uint32_t tile_height; /* default (0): tile_width */
    bool no_border;       /* the control: tiles without borders; default off */
    adv_tile_edge edge;   /* borders at the image's edges; default clamp */
    const adv_allocator* allocator; /* the tile array and scratch images; NULL: malloc */
    const char* label;              /* optional KHR_debug label prefix of the tile textures */
} adv_tiled_texture_desc;

typedef struct adv_tiled_texture {
    adv_texture_tile_grid grid;
    adv_texture* tiles; /* grid.columns * grid.rows, row-major, row 0 at t = 0 */
    size_t tile_count;
    const adv_allocator* allocator;
} adv_tiled_texture;

/* Cut and upload. ADV_ERR_INVALID_ARGUMENT (logged) for a bad tile size or image;
 * ADV_ERR_LIMIT (logged) when a tile with its border exceeds GL_MAX_TEXTURE_SIZE;
 * ADV_ERR_OUT_OF_MEMORY. On failure *t is zeroed and nothing is left allocated.
 * Changes, and restores: what adv_texture_init changes. Leaves: nothing. */
adv_result adv_tiled_texture_init(adv_tiled_texture* t, const adv_image* image,
                                  const adv_tiled_texture_desc* desc);
/* Delete the tiles; safe on a zeroed struct; leaves it zeroed. */
void adv_tiled_texture_deinit(adv_tiled_texture* t);

typedef struct adv_tiled_mesh_desc {
    const float* positions;  /* required: 3 floats per vertex */
    const float* texcoords;  /* required: 2 floats per vertex, (0,0)..(1,1) over the image */
    size_t vertex_count;     /* required, >= 1 */
    const uint32_t* indices; /* optional triangle list; NULL: vertices in threes */
    size_t index_count;      /* a multiple of 3 */
} adv_tiled_mesh_desc;

typedef struct adv_tiled_mesh {
    adv_gl_mesh* pieces; /* one per tile (vao 0 where the tile has no piece) */
    size_t tile_count;
    size_t triangle_count; /* triangles of all pieces together */
    const adv_allocator* allocator;
} adv_tiled_mesh;

/* Clip the mesh against t's tiles and upload the pieces. ADV_ERR_INVALID_ARGUMENT (logged) for
 * a count that is not a multiple of 3 or an index out of range; ADV_ERR_OUT_OF_MEMORY.
 * The mesh belongs to t's grid: draw it only with t. On failure *m is zeroed.
 * Changes, and restores: the VAO and GL_ARRAY_BUFFER bindings. */
adv_result adv_tiled_mesh_init(adv_tiled_mesh* m, const adv_tiled_texture* t,
                               const adv_tiled_mesh_desc* desc);
void adv_tiled_mesh_deinit(adv_tiled_mesh* m);

/* Draw m textured through t with the classic pipeline: state as given, except that the
 * texture fields are the tile's (target 2D, the tile texture, texture_matrix = the tile's
 * matrix; texgen must be off, ADV_ASSERT, since the clipping used the mesh's coordinates).
 * state->texenv and texture_base apply as usual. ADV_ERR_SHADER as adv_classic_begin.
 * Requires what adv_classic_draw requires (depth test, blending: the caller's); changes and
 * restores what it changes; leaves nothing. */
adv_result adv_tiled_texture_draw(const adv_tiled_texture* t, const adv_tiled_mesh* m,
                                  adv_classic* c, const adv_classic_state* state);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_TILED_TEXTURE_H */
