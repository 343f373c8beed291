/*
 * advgl/contour.h -- colour coding, contouring and annotating metrics (course 5.11, 5.12):
 * the CPU half. What a scalar is, how it becomes a texture coordinate, and the textures it is
 * looked up in; advgl/contour_gl.h draws with them.
 *
 * Layer: advgl_geom (src/geom/contour.c: maps and fields; src/geom/contour_table.c: texel
 * tables, filled into caller buffers). No GL.
 *
 * The technique (course 5.11):
 *   1. A scalar v over the surface: height, the signed distance from a plane, the distance
 *      from a point, a data value given per vertex, or a measured property of the model
 *      (thickness, curvature; the fields below compute them per vertex of an adv_mesh).
 *   2. A map s = v * scale + offset (adv_contour_map). For iso-lines the map puts the iso-value
 *      origin + k * spacing at the integer s = k (adv_contour_map_iso); for colour bands it
 *      puts the value range [lo, hi] onto [0, 1] (adv_contour_map_range).
 *   3. Where v is linear in object coordinates (height, distance from a plane) s is an
 *      object-linear texgen plane (adv_contour_map_plane): GL_OBJECT_LINEAR, as the course
 *      does, and the lines are anchored on the model. Other fields go per vertex into the
 *      texture coordinate s (adv_contour_field_texcoords) and are interpolated.
 *   4. A 1D texture looked up at s: with GL_REPEAT, a stripe one line wide per period gives
 *      evenly spaced iso-lines (adv_contour_lines_build); clamped and sampled GL_NEAREST, a
 *      table of band colours gives exact iso-bands (adv_contour_colormap_build): each pixel
 *      takes the colour of the band its interpolated value lies in, where per-vertex colours
 *      interpolated by Gouraud shading blend colours that belong to no band.
 * Annotating metrics (5.12, after Teschner): a 2D texture of grid lines (dims = 2), GL_REPEAT,
 * object-linear texgen planes through two reference planes (x = 0 and z = 0, say), scaled so
 * that one unit of s or t is one tick spacing in object units: the lines then lie at known
 * distances on the model; drawn modulating the lit surface in one pass, or as a second pass.
 *
 * Lines of constant width in pixels. A stripe of fixed texels is thin far away and thick up
 * close (its width in pixels is its width in s over ds per pixel). Two cures: a mip chain
 * whose every level holds a line of the same number of texels (so a line's width in s doubles
 * per level; GL's level of detail then picks the level whose texels are about a pixel, and the
 * line stays 1 to 2 texels, so 1x to 2x its nominal width across each octave, and never fades
 * to grey as a box-filtered chain does: adv_contour_lines_levels), or screen-space
 * derivatives in a shader (advgl/contour_gl.h), which hold the width exactly.
 *
 * Sources: the course notes, 5.11 and 5.12; M. Teschner, "Texture Mapping: a New Tool for
 * Molecular Graphics" (1994); M. Meyer et al., "Discrete Differential-Geometry Operators"
 * (2003) for curvature on meshes.
 */
#ifndef ADVGL_CONTOUR_H
#define ADVGL_CONTOUR_H

#include <advgl/mesh.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- scalar to texture coordinate ----------------------------------------------------- */

/* s = value * scale + offset. */
typedef struct adv_contour_map {
    float scale, offset;
} adv_contour_map;

/* The map that puts the iso-values origin + k * spacing at s = k (spacing > 0, ADV_ASSERT). */
adv_contour_map adv_contour_map_iso(float origin, float spacing);
/* The map that puts lo at s = 0 and hi at s = 1 (lo != hi, ADV_ASSERT). */
adv_contour_map adv_contour_map_range(float lo, float hi);
/* value * m.scale + m.offset. */
float adv_contour_map_value(adv_contour_map m, float value);
/* The object-linear texgen plane (s = plane . (x, y, z, 1)) for the scalar "signed distance
 * from the plane n . p + d = 0" (n need not be unit length; not zero, ADV_ASSERT) taken
 * through m. Height above y = 0 is n = (0, 1, 0), d = 0. */
void adv_contour_map_plane(float plane[4], adv_contour_map m, const float n[3], float d);

/* The band (0 .. bands - 1) a value falls in when [0, 1) of s is cut into `bands` equal
 * parts: floor(s * bands), clamped to the first and last band (as a clamped GL_NEAREST
 * lookup of a table of `bands` texels does). */
uint32_t adv_contour_band(adv_contour_map m, uint32_t bands, float value);

/* ---- per-vertex scalar fields of an adv_mesh (dst: m->vertex_count floats) ------------ */

/* Signed distance of each vertex from the plane n . p + d = 0 (n normalised here). */
void adv_contour_field_plane(float* dst, const adv_mesh* m, const float n[3], float d);
/* Distance of each vertex from a point. */
void adv_contour_field_point(float* dst, const adv_mesh* m, const float point[3]);

typedef struct adv_contour_thickness_desc {
    float miss;    /* value where the inward ray leaves without a hit; default 0 */
    float epsilon; /* hits closer than this are the vertex's own faces; default 0: 1e-4 times
                      the bounding box's diagonal */
} adv_contour_thickness_desc;

/* Thickness: the distance from each vertex along its inward normal (-normal) to the nearest
 * other surface of the mesh (every face, fan-triangulated, is tested: O(vertices x faces),
 * meant for models of some thousands of vertices). A closed model's wall thickness; for a
 * sphere of radius r, 2r; for a torus, twice its tube radius. The mesh needs normals
 * (ADV_ERR_INVALID_ARGUMENT, logged, otherwise); ADV_ERR_OUT_OF_MEMORY for the triangle table.
 * desc may be NULL. */
adv_result adv_contour_field_thickness(float* dst, const adv_mesh* m,
                                       const adv_contour_thickness_desc* desc);

/* Curvature: per vertex, the mean over the vertex's face edges (i, j) -- each edge once per
 * face it bounds, so an edge inside the mesh counts twice and a border edge once, which
 * weighs the directions round a border (or seam) vertex by the faces it has there -- of the
 * normal curvature along the edge, (n_j - n_i) . (p_j - p_i) / |p_j - p_i|^2, from the
 * mesh's vertex normals:
 * an estimate of the mean curvature, positive where the surface bends away from its normals
 * (a sphere of radius r with outward normals: exactly 1 / r at every vertex), 0 on a plane.
 * On a saddle the directions cancel towards 0, as the mean curvature does. A vertex on no
 * edge gets 0. Needs normals (ADV_ERR_INVALID_ARGUMENT, logged); ADV_ERR_OUT_OF_MEMORY. */
adv_result adv_contour_field_curvature(float* dst, const adv_mesh* m);

/* The smallest and largest of field[0 .. count) (count >= 1). */
void adv_contour_field_range(const float* field, size_t count, float* lo, float* hi);

/* Texture coordinates from a field: dst[2i] = map(field[i]) (s), dst[2i + 1] = 0 (t), for
 * count vertices: the texcoords of adv_gl_mesh_desc (or of an adv_mesh), which the classic
 * pipeline (texgen off) or contour_gl's ADV_CONTOUR_VERTEX source reads. */
void adv_contour_field_texcoords(float* dst, const float* field, size_t count, adv_contour_map map);

/* ---- textures ---------------------------------------------------------------------------- */

typedef struct adv_contour_lines_desc {
    uint32_t size;        /* texels per period at level 0, a power of two >= 4; default 256 */
    uint32_t line_texels; /* the line's width in texels at every level, 1 .. size / 2;
                             default 2 */
    uint32_t dims;        /* 1 (default): a stripe in s (iso-lines); 2: lines in s and in t, a
                             grid of tick marks (5.12) */
} adv_contour_lines_desc;

/* How many levels the constant-width chain has: down to the level whose size is
 * 2 * line_texels (the line half the period; beyond it, lines would merge). */
uint32_t adv_contour_lines_levels(const adv_contour_lines_desc* desc);

/* The side of level `level` of the chain: size >> level texels (0 for a bad desc, logged,
 * or a level >= adv_contour_lines_levels). */
uint32_t adv_contour_lines_side(const adv_contour_lines_desc* desc, uint32_t level);

/* Fill level `level` of the chain into dst: n = adv_contour_lines_side texels (dims 1) or
 * n x n rows of n (dims 2, rows in t), grey: background 255, line texels 0, the line centred
 * on s = 0 (texels 0 .. ceil(w/2) - 1 and n - floor(w/2) .. n - 1, w = line_texels), so with
 * GL_REPEAT an iso-line's centre is at integer s (for an odd w, half a texel above it: use an
 * even w). A bad desc or level, or a capacity under the texel count, is
 * ADV_ERR_INVALID_ARGUMENT (logged). desc may be NULL for the defaults. */
adv_result adv_contour_lines_build(uint8_t* dst, size_t capacity,
                                   const adv_contour_lines_desc* desc, uint32_t level);

typedef enum adv_colormap {
    ADV_COLORMAP_VIRIDIS = 0, /* dark blue, teal, green, yellow: perceptually ordered (default) */
    ADV_COLORMAP_TERRAIN,     /* water blue, green, brown, snow white: elevations */
    ADV_COLORMAP_COOLWARM,    /* blue, white, red: signed values around a middle */
    ADV_COLORMAP_COUNT
} adv_colormap;

/* The colour (linear RGB, 0..1) of the map at t (clamped to [0, 1]): piecewise linear
 * through the map's key colours. */
void adv_contour_colormap_eval(float rgb[3], adv_colormap map, float t);

/* A 1D colour table of `texels` RGB triples (3 * texels bytes): texel i is the map's colour
 * at (i + 0.5) / texels, rounded to 8 bits. As many texels as bands, sampled GL_NEAREST and
 * clamped, give exact bands; 256 sampled GL_LINEAR, a continuous ramp. */
void adv_contour_colormap_build(uint8_t* dst, uint32_t texels, adv_colormap map);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_CONTOUR_H */
