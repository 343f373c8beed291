/*
 * advgl/anisotropic.h -- anisotropic texture filtering the course's way (section 5.4): a set
 * of images pre-filtered by different amounts along s and t (a "rip-map"), one texture
 * holding them all, and per polygon the image that matches the polygon's projected footprint,
 * selected with the texture matrix.
 *
 * Layer: advgl_image (core, libm; no GL). The GL half is advgl/anisotropic_gl.h.
 *
 * The technique (course notes, section 5.4 "Anisotropic Texture Filtering", Figures 26-28):
 *   1. GL's minification is isotropic: a mipmap level filters s and t alike, by the larger of
 *      the two reductions a pixel needs. A polygon seen at a grazing angle needs much more
 *      filtering along one axis than the other, and mipmapping blurs the other axis.
 *   2. Make the images beforehand: image (i, j) is the texture reduced 2^i times along s and
 *      2^j times along t, each axis with its own 1D filter (adv_ripmap_generate).
 *   3. Pack them into one texture (the layout below), so a draw never changes textures.
 *   4. For each polygon, project it and measure how many texels of image (0, 0) one pixel
 *      covers along s and along t (adv_aniso_polygon_derivatives, adv_aniso_choose); pick the
 *      image whose reductions match, and load the texture matrix that maps the polygon's
 *      texture coordinates into that image's rectangle (adv_ripmap_texture_matrix). The
 *      packed texture is then sampled with GL_LINEAR and no mipmaps.
 * The extension GL_EXT_texture_filter_anisotropic (core in GL 4.6) does this per pixel in
 * the sampler; advgl/anisotropic_gl.h sets it up for comparison.
 * Sources: the course notes (1998), section 5.4; P. Heckbert, "Survey of Texture Mapping",
 * IEEE CG&A 1986 (the rip-map name and layout).
 *
 * Image (i, j). Let w x h be the input's size. On the s axis image i has w_i = max(1,
 * floor(w / 2^i)) texels, for i = 0 .. floor(log2 w) (count_s images); t likewise with h_j,
 * j = 0 .. floor(log2 h) (count_t). Its texels are the separable filter of advgl/mipmap.h
 * applied to each axis on its own: along s, the 1D version of mipmap level i of a w-texel
 * row (the BOX, LINEAR or CUBIC weights, wrap and sRGB handling of that header, with the s
 * axis scale w / w_i); along t, level j of an h-texel column. Image (k, k) has the size of
 * mipmap level k and, for power-of-two sizes, its texels (BOX: the 2^k x 2^k block average).
 * The filtering is done in float from the input, and each stored texel is rounded once, so
 * U8 results are within 1/255 of the exact double-precision filter (sRGB: of its encoding).
 *
 * The packed layout (adv_ripmap_rect): images form a grid, column i holding every image of
 * s-width w_i and row j every image of t-height h_j. Each image is surrounded by a one-texel
 * gutter holding what the wrap mode would sample just outside it (REPEAT: the opposite edge;
 * CLAMP: the edge itself; corners likewise), so that GL_LINEAR filtering right at an image's
 * edge reads what it would read from a separate texture with that wrap mode. Column i starts
 * at x = sum over k < i of (w_k + 2), row j at y = sum over k < j of (h_k + 2); the image's
 * texels begin one texel further in. The atlas is (sum of (w_i + 2)) x (sum of (h_j + 2))
 * texels (256 x 256 gives 529 x 529, 4.3 times the texels of the input; a mipmap chain is
 * 1.33 times). Rows are in adv_image order (row 0 is t = 0 once uploaded with glTexImage).
 * The gutters are the texture mosaic's borders (advgl/mosaic.h, adv_mosaic_fill_border, one
 * texel wide). The layout is not the mosaic's packer: the grid's cells tile the atlas
 * exactly (their areas sum to its area), so no packing is smaller; the packer, given the
 * grid's size, fits them too (cpu.mosaic), but only in a layout that must be stored, where
 * the grid's rectangles are the closed form above.
 *
 * Choosing the image (adv_aniso_choose). With the texture-coordinate derivatives per pixel
 * ds/dx, ds/dy, dt/dx, dt/dy (texture coordinates, 1 = the whole texture), a pixel covers
 *     rho_s = w * max(|ds/dx|, |ds/dy|),   rho_t = h * max(|dt/dx|, |dt/dy|)
 * texels of image (0, 0) along s and t (the footprint's axis-aligned extent: a rip-map can
 * only filter along the texture's axes). Then i = clamp(round(log2(rho_s)), 0, count_s - 1)
 * and j likewise (round(x) = floor(x + 0.5); rho below 1 is magnification: i = 0) -- GL's
 * rule for choosing the nearest mipmap level, applied per axis. desc.max_ratio_log2 limits
 * |i - j| (as the extension's max anisotropy does) by raising the smaller of the two.
 *
 * The footprint of a polygon (adv_aniso_polygon_derivatives). The polygon is planar and its
 * texture coordinates affine over it; s/w, t/w and 1/w are then affine functions of the
 * window position (perspective-correct interpolation). Their gradients come from the
 * vertex triangle (0, k, k + 1) with the largest window area, and the derivatives of
 * s = (s/w) / (1/w) and t are taken at the mean window position of the polygon's vertices.
 * One choice per polygon is only as good as the polygon is short: split long polygons
 * (the runway of the demo is split along its length).
 *
 * Cost: one 1-D mipmap chain (adv_mip_generate on a one-texel-thick image) per row gives every
 * reduction of that row along s; one chain per column of each of those gives every reduction
 * along t: h + about 2 w chains, each building its filter weights again. A one-time
 * precomputation, measured for RGBA8 (one core, -O2): 128^2 7 / 10 / 20 ms (box / linear /
 * cubic), 512^2 87 / 185 / 378 ms, 1024^2 354 / 791 / 1694 ms -- many times a 2-D mipmap
 * chain, since the set holds count_s x count_t images (4 w h texels). Scratch: one float
 * copy of the input and the reductions along s (together about 2 w h floats per channel).
 */
#ifndef ADVGL_ANISOTROPIC_H
#define ADVGL_ANISOTROPIC_H

#include <advgl/mipmap.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The whole set, packed. adv_ripmap_deinit frees it (safe on a zeroed struct). */
typedef struct adv_ripmap {
    uint32_t width, height;    /* image (0, 0): the input's size */
    uint32_t count_s, count_t; /* images along each axis: floor(log2 w) + 1, floor(log2 h) + 1 */
    adv_image atlas;           /* every image with its gutter; the input's channels and type */
} adv_ripmap;

/* Where image (i, j)'s texels are in the atlas (gutter excluded). */
typedef struct adv_ripmap_rect {
    uint32_t x, y, width, height;
} adv_ripmap_rect;

/* Make the set of level0 into *rm (initialised here). desc may be NULL (box, repeat, linear
 * values); desc->allocator provides the atlas and scratch. Errors (logged) as
 * adv_mip_generate: ADV_ERR_INVALID_ARGUMENT for a bad filter, wrap or cubic parameter,
 * ADV_ERR_OUT_OF_MEMORY, ADV_ERR_LIMIT when the atlas is too large for adv_image. On failure
 * *rm is zeroed. level0 must be a valid image (ADV_ASSERT). */
adv_result adv_ripmap_generate(adv_ripmap* rm, const adv_image* level0, const adv_mip_desc* desc);
void adv_ripmap_deinit(adv_ripmap* rm);

/* The layout of a width x height input (pure; the same numbers adv_ripmap_generate uses):
 * image (i, j)'s rectangle (i < count_s, j < count_t: ADV_ASSERT), and the atlas size. */
adv_ripmap_rect adv_ripmap_rect_of(uint32_t width, uint32_t height, uint32_t i, uint32_t j);
void adv_ripmap_atlas_size(uint32_t width, uint32_t height, uint32_t* atlas_width,
                           uint32_t* atlas_height);

/* Copy image (i, j) out of the atlas into *dst (initialised here, with malloc). Errors: those
 * of adv_image_init. */
adv_result adv_ripmap_image(adv_image* dst, const adv_ripmap* rm, uint32_t i, uint32_t j);

/* The texture matrix (column-major, as glLoadMatrixf) that maps texture coordinates
 * (s0 + u, t0 + v), u and v in [0, 1], to image (i, j)'s rectangle of the atlas: s' = (x + u *
 * width) / atlas_width, t' likewise. s0, t0 let a polygon whose coordinates lie in any one
 * repeat of the texture ([s0, s0 + 1] x [t0, t0 + 1], integers) use it: the atlas cannot
 * repeat, so each polygon must lie within one repeat. */
void adv_ripmap_texture_matrix(float m[16], uint32_t width, uint32_t height, uint32_t i, uint32_t j,
                               float s0, float t0);

/* ---- choosing an image ----------------------------------------------------------------- */

typedef struct adv_aniso_choice {
    uint32_t i, j;      /* the image: reduced 2^i along s, 2^j along t */
    float rho_s, rho_t; /* texels of image (0, 0) per pixel along s and t */
} adv_aniso_choice;

typedef struct adv_aniso_desc {
    uint32_t max_ratio_log2; /* the most |i - j| may be; 0 (default): no limit */
} adv_aniso_desc;

/* The image for derivatives d = { ds/dx, ds/dy, dt/dx, dt/dy } (texture coordinates per
 * pixel) of a width x height texture (the rule above). desc may be NULL. Non-finite
 * derivatives choose the most reduced image on that axis. */
adv_aniso_choice adv_aniso_choose(const double d[4], uint32_t width, uint32_t height,
                                  const adv_aniso_desc* desc);

/* d = { ds/dx, ds/dy, dt/dx, dt/dy } of a planar polygon (the rule above): positions 3 floats
 * and texcoords 2 floats per vertex, vertex_count >= 3 (ADV_ASSERT); mvp = projection *
 * modelview, column-major; viewport = { x, y, width, height } in pixels as glViewport.
 * Returns false, with d zeroed, when a vertex is on or behind the eye plane (clip w <= 0) or
 * the polygon projects to zero area: it then has no footprint to measure. */
bool adv_aniso_polygon_derivatives(double d[4], const float* positions, const float* texcoords,
                                   size_t vertex_count, const float mvp[16],
                                   const float viewport[4]);

/* Both steps for polygon_count polygons of vertices_per_polygon vertices each, stored one
 * after another: out[p] is polygon p's choice, or image (0, 0) with rho 0 for a polygon
 * without a footprint. Returns how many polygons had one. */
size_t adv_aniso_choose_polygons(adv_aniso_choice* out, const float* positions,
                                 const float* texcoords, size_t polygon_count,
                                 uint32_t vertices_per_polygon, const float mvp[16],
                                 const float viewport[4], uint32_t width, uint32_t height,
                                 const adv_aniso_desc* desc);

/* ---- the demonstration scene: a runway ------------------------------------------------- */

/* An RGBA8 size x size (>= 16) tile of a runway, s across it and t along it: dark asphalt
 * with fine lengthwise grooves (detail across s, which isotropic filtering blurs at a
 * grazing angle), white edge lines, a centre-line dash and transverse bars (detail along
 * t, which aliases without filtering). Errors: those of adv_image_init. */
adv_result adv_aniso_runway_texture(adv_image* img, uint32_t size);

/* The runway as `segments` quads (4 vertices each, counter-clockwise seen from +y) on the
 * plane y = 0, x in [-half_width, half_width], z from 0 to -segments * segment_length; the
 * texture repeats every per_repeat (>= 1) quads, so quad k has texture coordinates s in
 * [0, 1] across and t in [k / per_repeat, (k + 1) / per_repeat] along, within one repeat.
 * positions holds 12 and texcoords 8 floats per quad. */
void adv_aniso_runway_quads(float* positions, float* texcoords, uint32_t segments, float half_width,
                            float segment_length, uint32_t per_repeat);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_ANISOTROPIC_H */
