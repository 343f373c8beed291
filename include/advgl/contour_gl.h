/*
 * advgl/contour_gl.h -- colour coding, contouring and annotating metrics (course 5.11, 5.12):
 * the GL half. The maps, fields and texture images are advgl/contour.h's.
 *
 * Layer: advgl_gl. Requires a current GL 3.3 core context for every function here.
 *
 * Three ways to draw iso-lines, from the course's to the exact one:
 *   1. The course's: object-linear texgen of the classic pipeline (advgl/classic.h; set up by
 *      adv_contour_classic_setup) into a GL_REPEAT 1D stripe texture of one level
 *      (ADV_CONTOUR_FILTER_LINEAR). Lines lie where they should, but their width is fixed in
 *      s, so in perspective they are thick up close and thin (and aliased: moire) far away;
 *      box-filtered mipmaps (ADV_CONTOUR_FILTER_BOX_MIPMAPS) stop the moire by fading far
 *      lines to grey and widening them.
 *   2. The constant-width chain (ADV_CONTOUR_FILTER_CONSTANT_WIDTH, the default): every mip
 *      level is drawn, not filtered, with a line line_texels wide, so each level's line is
 *      twice as wide in s as the level above. The level GL selects has texels of 1 to 2
 *      pixels, so lines stay dark and between 1x and 2x line_texels pixels wide across the
 *      whole depth range, through the same classic texgen, in any GL 1.x.
 *   3. Derivatives (adv_contour_gl_draw): per fragment, the distance to the nearest integer of
 *      s divided by |grad s| (dFdx, dFdy) is the distance to the iso-line in pixels; a line of
 *      exactly line_width pixels, antialiased, at any depth. It also evaluates the distance
 *      from a point per fragment (texgen is linear; a radial distance is not), and colours
 *      bands through a 1D table in the same pass.
 * Compared (gl.contour, a ground plane in perspective, lines over a 2.7x range of pitch; the
 * width is a line's integrated darkness in pixels): derivatives hold 1.47-1.51 px for 1.5 asked
 * and put line centres within 0.09 px of the iso-values; the chain (2 texels) holds 1.87-2.00
 * px (in theory 2 to 2.12 across an octave of trilinear blending) within 0.10 px, in the fixed
 * pipeline, but only while minified: nearer than level 0's one texel per pixel its lines grow
 * as the course's do, and a 2D grid is filtered isotropically, so at a grazing angle the
 * lines across the compressed direction come out wider (the level is chosen by the larger
 * footprint); the one-level stripe aliases (0 to 1 px, lines missing) and grows up close.
 * Annotating metrics (5.12): a 2D grid texture (dims 2) with object-linear s and t planes from
 * two reference planes, scaled so a unit of s or t is one tick spacing; drawn modulating the
 * lit surface in one classic pass (adv_contour_classic_setup with texenv MODULATE), or over a
 * drawn surface as the course's second pass (adv_contour_ticks_pass). A legend
 * (adv_contour_legend_draw) shows the colour table with its values.
 */
#ifndef ADVGL_CONTOUR_GL_H
#define ADVGL_CONTOUR_GL_H

#include <advgl/classic.h>
#include <advgl/contour.h>
#include <advgl/gl.h>
#include <advgl/text.h>
#include <advgl/texture.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- textures ------------------------------------------------------------------------- */

typedef enum adv_contour_filter {
    ADV_CONTOUR_FILTER_CONSTANT_WIDTH = 0, /* the chain of adv_contour_lines_build levels,
                                              GL_LINEAR_MIPMAP_LINEAR (default) */
    ADV_CONTOUR_FILTER_LINEAR,             /* level 0 alone, GL_LINEAR: the course's stripe */
    ADV_CONTOUR_FILTER_BOX_MIPMAPS         /* level 0 and glGenerateMipmap's box-filtered chain */
} adv_contour_filter;

/* A line texture: GL_TEXTURE_1D (dims 1) or GL_TEXTURE_2D (dims 2), GL_REPEAT, GL_LINEAR
 * magnification, the minification and levels of `filter`. Errors as adv_contour_lines_build
 * and adv_texture_init. On failure *t is zeroed. Changes, and restores: texture unit 0's
 * binding of the target and the active unit, the pixel-unpack state. Leaves: nothing. */
adv_result adv_contour_lines_texture_init(adv_texture* t, const adv_contour_lines_desc* desc,
                                          adv_contour_filter filter);

/* A colour table as a GL_TEXTURE_1D, GL_CLAMP_TO_EDGE: with bands >= 1, GL_NEAREST (exact
 * bands); with bands 0 a continuous ramp of `width` texels (0: 256), GL_LINEAR
 * (adv_contour_colormap_build). Errors as adv_texture_init. Changes, and restores: as above. */
adv_result adv_contour_colormap_texture_init(adv_texture* t, adv_colormap map, uint32_t bands,
                                             uint32_t width);

/* ---- the classic pipeline's texgen (the course's way) ------------------------------------ */

/* Set state for texture `t` (1D: s only; 2D: s and t) with object-linear texgen planes
 * s_plane and t_plane (NULL for 1D; adv_contour_map_plane makes them), texenv MODULATE, so
 * the lit colour of the surface is multiplied by the texture (dark lines, or band colours
 * on a white surface). Only texture_target, texture, texture_base, texenv, texgen[0..1] and
 * the object planes are written. Pure: no GL call. */
void adv_contour_classic_setup(adv_classic_state* state, const adv_texture* t,
                               const float s_plane[4], const float t_plane[4]);

/* The course's second pass (5.12): draw mesh once more through classic with `state` (its
 * transforms; lighting, texturing and texgen replaced) textured by the 2D or 1D line texture
 * t through object-linear planes (as adv_contour_classic_setup), multiplied into what is
 * drawn: blending GL_ZERO, GL_SRC_COLOR, the depth test GL_LEQUAL without depth writes, so
 * only the visible surface drawn before at the same depth is annotated. What
 * adv_classic_begin returns.
 * Requires: the surface drawn into the bound framebuffer with its depth, by the same
 *   transforms (positions invariant: draw both through classic).
 * Changes, and restores: what adv_classic_draw changes; blending, its function and
 *   equation; the depth test, function and write mask.
 * Leaves: the annotated colour buffer. */
adv_result adv_contour_ticks_pass(adv_classic* c, const adv_classic_state* state,
                                  const adv_gl_mesh* mesh, const adv_texture* t,
                                  const float s_plane[4], const float t_plane[4]);

/* ---- lines of constant pixel width and bands, by derivatives ------------------------------ */

typedef enum adv_contour_source {
    ADV_CONTOUR_PLANE = 0, /* v = plane . (x, y, z, 1) of the object-space position (default) */
    ADV_CONTOUR_POINT,     /* v = the distance from `point`, per fragment */
    ADV_CONTOUR_VERTEX     /* v = the mesh's texture coordinate s (adv_contour_field_texcoords
                              with the identity map: scale 1, offset 0), interpolated */
} adv_contour_source;

typedef struct adv_contour_gl {
    adv_program program;
    GLint u_modelview, u_projection, u_normal_matrix, u_source, u_plane, u_point, u_lines, u_width,
        u_line_color, u_banded, u_colormap, u_bands, u_color, u_lit, u_light, u_ambient;
} adv_contour_gl;

/* Compile the program. What adv_program_init returns; on failure *c is zeroed. Changes
 * nothing else. */
adv_result adv_contour_gl_init(adv_contour_gl* c);
/* Safe on a zeroed struct; leaves it zeroed. */
void adv_contour_gl_deinit(adv_contour_gl* c);

typedef struct adv_contour_draw_desc {
    const float* modelview;  /* required: 16 floats, column-major */
    const float* projection; /* required */
    adv_contour_source source;
    float plane[4];        /* ADV_CONTOUR_PLANE: v = plane . (x, y, z, 1); default 0,1,0,0
                                (height above y = 0) when all zero */
    float point[3];        /* ADV_CONTOUR_POINT; default the origin */
    adv_contour_map lines; /* iso-lines where lines(v) is an integer; scale 0: none */
    float line_width;      /* pixels; default 0: 1.5 */
    float line_color[4];   /* default (all 0): opaque black */
    GLuint colormap;       /* a GL_TEXTURE_1D colour table; 0 (default): no bands */
    adv_contour_map bands; /* v -> the table's s (adv_contour_map_range) */
    float color[4];        /* surface colour, multiplied by the table's; default (all 0)
                                opaque white */
    bool unlit;            /* default lit: colour * (ambient + (1 - ambient) |n . light|) */
    float light[3];        /* eye-space direction to the light; default (all 0) 0,0,1 */
    float ambient;         /* default 0: 0.3 */
} adv_contour_draw_desc;

/* Draw mesh with bands and lines. Bad values (no matrices, non-finite numbers, a negative line
 * width) are ADV_ERR_INVALID_ARGUMENT, logged, nothing drawn. It behaves like a GL draw: the
 * caller's depth test, blending, culling, scissor and masks apply.
 * Requires: nothing else (a sampler object bound on unit 0 would override the table's
 *   filters, as in GL).
 * Changes, and restores: the program, VAO, texture unit 0's GL_TEXTURE_1D binding and the
 *   active unit, the current vertex attributes 1 and 2.
 * Leaves: the mesh's fragments. */
adv_result adv_contour_gl_draw(adv_contour_gl* c, const adv_gl_mesh* mesh,
                               const adv_contour_draw_desc* desc);

/* ---- the legend --------------------------------------------------------------------------- */

typedef struct adv_contour_legend_desc {
    int x, y;          /* the bar's top-left corner, pixels right of and below the
                             viewport's top-left corner; default 0, 0 */
    int width, height; /* the bar; default 0: 20 x 200 */
    adv_colormap colormap;
    uint32_t bands;     /* 0: a continuous ramp; else that many bands (as the table) */
    float lo, hi;       /* the values at the bottom and the top of the bar */
    uint32_t labels;    /* value labels from lo to hi; default 0: bands + 1 (at the band
                             edges) for up to 63 bands, else (and for a ramp) 5; 1: at lo
                             only */
    const char* format; /* printf format of a label's value; default "%.3g" */
    const char* title;  /* optional, above the bar */
    int text_scale;     /* adv_text_style.scale; default 0: 2 */
} adv_contour_legend_desc;

/* Draw a colour bar (lo at the bottom) with value labels right of it (adv_text_draw) and the
 * title above. The bar is cleared band by band (row by row for a ramp) in the bar's rectangle,
 * cut by the caller's scissor box when the scissor test is on. lo == hi or more than 64
 * labels is ADV_ERR_INVALID_ARGUMENT (logged).
 * Requires: nothing (the colour mask and GL_FRAMEBUFFER_SRGB apply as the caller set them).
 * Changes, and restores: the scissor test and box, the clear colour; what adv_text_draw
 *   changes.
 * Leaves: the legend's pixels. */
adv_result adv_contour_legend_draw(adv_text* text, const adv_contour_legend_desc* desc);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_CONTOUR_GL_H */
