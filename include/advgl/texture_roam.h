/*
 * advgl/texture_roam.h -- roaming over an image many times larger than the largest texture
 * (course 5.5, "Paging Textures", Figure 29): the GL-free half. The GL half, which owns the
 * texture, subloads and draws, is advgl/texture_roam_gl.h.
 *
 * Layer: advgl_image (src/image/texture_roam.c). No GL.
 *
 * The technique:
 *   1. A W x H texture is a window onto the image. Image texel (ix, iy) lives at texel
 *      (ix mod W, iy mod H): the window is used toroidally, so when it moves, the texels it
 *      still shows stay where they are and only the newly exposed ones are loaded.
 *   2. A move of the window's origin from (x, y) to (x + dx, y + dy), |dx| < W and |dy| < H,
 *      exposes a column strip |dx| x H (the new columns, the whole new height) and a row
 *      strip (W - |dx|) x |dy| (the new rows, over the columns both windows share): exactly
 *      |dx| H + |dy| (W - |dx|) texels. A larger jump exposes the whole window, W H texels.
 *   3. Each strip is one rectangle of the image, read at once; in the texture it may cross the
 *      wrap at s = 1 and at t = 1, so it is subloaded as up to 4 pieces, each a sub-rectangle
 *      of the strip (glTexSubImage2D with GL_UNPACK_ROW_LENGTH and SKIP_PIXELS / SKIP_ROWS).
 *   4. Drawing: the texture is GL_REPEAT, and the texture matrix translates by origin / size;
 *      the wrap puts every texel back in its place.
 * Rows follow adv_image: y counts down from the image's top row, and texture row ty holds
 * image rows iy with iy mod H = ty (what glTexSubImage2D of top-first rows gives).
 *
 * Sources: the course notes, section 5.5 (texture paging, subloading, Figure 29); OpenGL 1.2
 * specification 3.8.2 (TexSubImage2D, pixel storage modes).
 */
#ifndef ADVGL_TEXTURE_ROAM_H
#define ADVGL_TEXTURE_ROAM_H

#include <advgl/core.h>
#include <advgl/image.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Where an image rectangle comes from: read dst->width x dst->height texels whose top-left
 * texel is (x, y) into dst (a U8 image with `channels` channels, allocated by the caller).
 * Errors are the source's (logged by it). */
typedef struct adv_roam_source {
    adv_result (*read)(void* user, uint64_t x, uint64_t y, adv_image* dst);
    void* user;
    uint64_t width, height; /* the image's size */
    uint32_t channels;
} adv_roam_source;

/* The window: its texture size and the image texel at its top-left corner. */
typedef struct adv_roam_window {
    uint32_t width, height; /* W x H texels, >= 1 */
    int64_t x, y;           /* origin; may be any integer for the logic here */
    bool loaded;            /* false: nothing in the texture yet (the first move loads all) */
} adv_roam_window;

/* A sub-rectangle of a strip and where it goes in the texture. */
typedef struct adv_roam_piece {
    uint32_t strip_x, strip_y; /* its first texel inside the strip */
    uint32_t tex_x, tex_y;     /* where that texel goes in the texture */
    uint32_t width, height;
} adv_roam_piece;

typedef enum adv_roam_strip_kind {
    ADV_ROAM_STRIP_WINDOW = 0, /* the whole window: a first load or a jump */
    ADV_ROAM_STRIP_COLUMNS,    /* the new columns, the window's whole height */
    ADV_ROAM_STRIP_ROWS        /* the new rows, over the columns both windows share */
} adv_roam_strip_kind;

/* A rectangle of the image exposed by a move, cut at the texture's wrap. */
typedef struct adv_roam_strip {
    adv_roam_strip_kind kind;
    int64_t x, y; /* its top-left texel in the image */
    uint32_t width, height;
    adv_roam_piece pieces[4];
    uint32_t piece_count;
} adv_roam_strip;

/* At most 2 strips of at most 4 pieces each. */
#define ADV_ROAM_MAX_PIECES_PER_UPDATE 8

/* Everything one move exposes: no strip for a null move; one strip (the whole window) for
 * the first load and for jumps of W or more columns or H or more rows; otherwise the column
 * strip and/or the row strip. */
typedef struct adv_roam_update {
    adv_roam_strip strips[2];
    uint32_t strip_count;
    uint64_t texels; /* sum of the strips' areas */
} adv_roam_update;

/* The update that moves w's origin to (x, y). Pure; w is not changed. */
void adv_roam_update_compute(adv_roam_update* u, const adv_roam_window* w, int64_t x, int64_t y);

/* The number of texels that move exposes, by the formula of step 2 (W H when !w->loaded or
 * a jump; 0 for no move). The update's texels equal it; the tests check both. */
uint64_t adv_roam_exposed_area(const adv_roam_window* w, int64_t x, int64_t y);

/* The texture texel that holds image texel (ix, iy): (ix mod W, iy mod H), mod rounding down. */
void adv_roam_texel_of(const adv_roam_window* w, int64_t ix, int64_t iy, uint32_t* tx,
                       uint32_t* ty);

/* The texture matrix (column-major 4 x 4) that maps (u, v) in [0, 1]^2 -- u to the right, v
 * down from the top -- onto the image region [x, x + w) x [y, y + h) as w's texture stores
 * it: s = ((x mod W) + u w) / W, t = ((y mod H) + v h) / H; GL_REPEAT does the rest. The
 * origin is reduced mod the size first, so the matrix stays exact however far the window
 * roams. The region must lie inside the window (with GL_LINEAR, half a texel inside its
 * edges: beyond them the wrap reaches texels of the opposite edge). */
void adv_roam_texture_matrix(const adv_roam_window* w, double x, double y, double width,
                             double height, float m[16]);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_TEXTURE_ROAM_H */
