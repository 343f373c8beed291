/*
 * advgl/texture_roam_gl.h -- roaming over an image many times larger than the largest texture
 * (course 5.5, Figure 29): the GL half of advgl/texture_roam.h.
 *
 * Layer: advgl_gl. Requires a current GL context.
 *
 * 1. adv_roaming_texture_init makes one W x H GL_REPEAT texture (advgl/texture.h) and loads
 *    the window at the starting origin from the source (advgl/tiled_image.h gives one that
 *    reads only the tiles needed from a file).
 * 2. adv_roaming_texture_move computes what the move exposes (adv_roam_update_compute), reads
 *    each exposed strip from the source at once into a scratch image, and subloads its pieces
 *    (advgl/texture_subload.h: row length and skips cut each piece out of the strip). Texels
 *    still in the window are not touched; `last` and `stats` say what was sent.
 * 3. adv_roaming_texture_draw draws a region of the window through the classic pipeline with
 *    the texture matrix of adv_roam_texture_matrix: the course's glMatrixMode(GL_TEXTURE)
 *    glTranslate by origin / size, with GL_REPEAT putting the toroidal pieces together.
 */
#ifndef ADVGL_ROAMING_TEXTURE_H
#define ADVGL_ROAMING_TEXTURE_H

#include <advgl/classic.h>
#include <advgl/gl.h>
#include <advgl/texture.h>
#include <advgl/texture_roam.h>
#include <advgl/texture_subload.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct adv_roaming_texture_desc {
    uint32_t width;    /* window texels; default 1024; at most GL_MAX_TEXTURE_SIZE */
    uint32_t height;   /* default (0): width */
    bool nearest;      /* GL_NEAREST filters; default GL_LINEAR */
    const char* label; /* optional KHR_debug label */
} adv_roaming_texture_desc;

typedef struct adv_roaming_texture {
    adv_texture texture;    /* W x H, GL_REPEAT; image texel (x, y) at (x mod W, y mod H) */
    adv_roam_window window; /* the origin now */
    adv_roam_source source;
    adv_image scratch;       /* W x H: the strips are read here */
    adv_roam_update last;    /* what the last init or move loaded */
    adv_subload_stats stats; /* everything sent since init, the first load included */
    adv_gl_mesh quad;        /* the view quad: (u, v) = (0, 0) at the top left */
} adv_roaming_texture;

/* Create the texture and load the window whose top-left image texel is (x, y). The window
 * must fit in the image: 0 <= x <= image width - W, likewise y (ADV_ERR_INVALID_ARGUMENT,
 * logged); ADV_ERR_LIMIT (logged) beyond GL_MAX_TEXTURE_SIZE; the source's errors. On failure
 * *rt is zeroed. Changes, and restores: what adv_texture_init, adv_gl_mesh_init and
 * adv_texture_subload change. Leaves: nothing. */
adv_result adv_roaming_texture_init(adv_roaming_texture* rt, const adv_roam_source* source,
                                    int64_t x, int64_t y, const adv_roaming_texture_desc* desc);
void adv_roaming_texture_deinit(adv_roaming_texture* rt);

/* Move the window's origin to (x, y) (same bounds as init), loading only what is exposed.
 * On an error the window keeps its old origin, but the texels of a failed strip may be
 * partly replaced: the texture is then reloaded whole on the next move. Changes, and
 * restores: what adv_texture_subload changes. Leaves: nothing. */
adv_result adv_roaming_texture_move(adv_roaming_texture* rt, int64_t x, int64_t y);

/* Draw the image region [x, x + w) x [y, y + h) (inside the window; see
 * adv_roam_texture_matrix) as a quad filling the viewport, its top row at the top, with the
 * texture replacing the colour (texenv REPLACE, base RGB(A)). c is the caller's classic
 * pipeline. Requires what adv_classic_draw requires (depth test and blending are the
 * caller's: disable depth testing to draw over everything); changes and restores what it
 * changes; leaves nothing. ADV_ERR_SHADER as adv_classic_begin. */
adv_result adv_roaming_texture_draw(const adv_roaming_texture* rt, adv_classic* c, double x,
                                    double y, double w, double h);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_ROAMING_TEXTURE_H */
