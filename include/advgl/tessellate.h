/*
 * advgl/tessellate.h -- decomposition and tessellation, course section 3.2.
 *
 * Layer: advgl_geom (core, libm; no GL). adv_mesh_triangulate, which drives GLU's polygon
 * tessellator, is in advgl_gl: advgl/tessellate_gl.h.
 *
 * The course's argument: an implementation splits quads and polygons into triangles anyway,
 * along diagonals of its own choosing, so two implementations shade and silhouette one model
 * differently. Decomposing once, in the application, is faster and the same everywhere.
 *
 * 1. Quads (Figure 2). At each vertex the cross product of its two edge vectors is the normal
 *    of the triangle that has that vertex as its middle corner: splitting along p0-p2 makes
 *    the triangles (p0 p1 p2) and (p0 p2 p3), whose normals are the vertex normals n1 and n3;
 *    splitting along p1-p3 makes (p1 p2 p3) and (p1 p3 p0), with n2 and n0. The course picks
 *    the diagonal "that creates two triangles with the greatest difference in orientation":
 *    compare the unit vertex normals of opposing vertices by their dot product and take the
 *    pair with the larger angle (smaller dot), i.e. n1.n3 < n0.n2 splits along p0-p2.
 *    The alternative criterion makes the two triangles closest in area. Either way a quad
 *    with a reflex vertex (its vertex normal opposes the quad's Newell normal: a dart) is
 *    split through that vertex, the only split that stays inside it; the angle criterion
 *    alone would pick the other diagonal there, folding one triangle over the other.
 * 2. Polygons of more than four vertices: a strictly convex one (every turn the same way
 *    around its Newell normal, once around, no collinear corner) is a fan from its first
 *    vertex. Concave polygons, polygons with collinear vertices and self-intersecting ones go
 *    to GLU's tessellator (adv_mesh_triangulate, advgl/tessellate_gl.h), which the course recommends.
 * 3. Spheres. A latitude-longitude sphere (what gluSphere draws) has triangles of widely
 *    varying size: tiny at the poles, large at the equator. Subdividing an octahedron or an
 *    icosahedron whose vertices are on the sphere is far more uniform: each edge is split
 *    into n segments (the frequency; n = 2 is the course's halving, and "by thirds, or even
 *    any arbitrary number" works as well), each face into n*n triangles on the resulting
 *    grid, and every new vertex is pushed onto the sphere by normalising it. Rows of the grid
 *    are triangle strips directly (one strip per row of each base face, 2i + 3 indices for
 *    row i, primitive restart between strips). adv_mesh_triangle_area_stats measures the
 *    uniformity: the ratio of the largest triangle area to the smallest.
 *
 * Winding everywhere: counter-clockwise seen from the front (outside for spheres), GL's
 * default front face, as in advgl/mesh.h.
 *
 * Sources: the course notes, section 3.2 and Figure 2-3; GLU 1.3 specification, chapter 5
 * (polygon tessellation).
 */
#ifndef ADVGL_TESSELLATE_H
#define ADVGL_TESSELLATE_H

#include <advgl/core.h>
#include <advgl/mesh.h>
#include <advgl/shapes.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- quads and convex polygons ------------------------------------------------------------ */

typedef enum adv_quad_split {
    ADV_QUAD_SPLIT_DEFAULT = 0, /* ADV_QUAD_SPLIT_ANGLE */
    ADV_QUAD_SPLIT_ANGLE,       /* Figure 2: the triangles differ most in orientation */
    ADV_QUAD_SPLIT_AREA         /* the triangles are closest in area */
} adv_quad_split;

typedef enum adv_quad_diagonal {
    ADV_QUAD_DIAGONAL_02 = 0, /* triangles (0 1 2) and (0 2 3) */
    ADV_QUAD_DIAGONAL_13 = 1  /* triangles (1 2 3) and (1 3 0) */
} adv_quad_diagonal;

/* The diagonal that splits the quad p0 p1 p2 p3 by method (see step 1 above). Ties (a planar
 * convex quad under the angle criterion, equal area differences) give ADV_QUAD_DIAGONAL_02. */
adv_quad_diagonal adv_quad_choose_diagonal(const float p0[3], const float p1[3], const float p2[3],
                                           const float p3[3], adv_quad_split method);

/* True when the polygon indices[0..count) (or positions 0..count-1 when indices is NULL) is
 * strictly convex around its Newell normal: every corner turns the same way by more than a
 * tolerance (collinear corners fail), and the turns add up to one revolution (a pentagram
 * fails). count >= 3. */
bool adv_polygon_is_convex(const float* positions, const uint32_t* indices, size_t count);

/* Options of adv_mesh_split_quads and adv_mesh_triangulate. Zero-initialised = defaults. */
typedef enum adv_winding_rule {
    ADV_WINDING_DEFAULT = 0, /* ADV_WINDING_ODD */
    ADV_WINDING_ODD,         /* GLU's default: inside where the winding number is odd */
    ADV_WINDING_NONZERO      /* inside where it is not zero (fills a pentagram's centre) */
} adv_winding_rule;

typedef struct adv_triangulate_desc {
    adv_quad_split quad_split;      /* default ADV_QUAD_SPLIT_ANGLE */
    adv_winding_rule winding;       /* GLU only; default ADV_WINDING_ODD */
    bool reject_self_intersections; /* GLU only; default false: a polygon that crosses
                                        itself gets new vertices at the crossings, their
                                        attributes interpolated; true: ADV_ERR_FORMAT */
    const adv_allocator* allocator; /* the output mesh and scratch; default malloc */
} adv_triangulate_desc;

/* Triangulate src into dst (initialised here; src untouched): triangles are copied, quads
 * split by desc->quad_split (a dart through its reflex corner; a self-intersecting bow-tie
 * like any quad: adv_mesh_triangulate resolves those), strictly convex larger polygons
 * fanned. Vertices and their attributes are copied unchanged (same indices); face f's
 * triangles come in face order. A face of more than four vertices that is not strictly
 * convex is ADV_ERR_UNSUPPORTED ("face 12 (7 vertices) is not convex: triangulate with
 * adv_mesh_triangulate"), dst zeroed; so is a mesh that fails adv_mesh_validate
 * (ADV_ERR_FORMAT). ADV_ERR_LIMIT, ADV_ERR_OUT_OF_MEMORY. */
adv_result adv_mesh_split_quads(adv_mesh* dst, const adv_mesh* src,
                                const adv_triangulate_desc* desc);

/* ---- triangle sizes ----------------------------------------------------------------------- */

typedef struct adv_area_stats {
    size_t triangles; /* counted (faces of more than three vertices count as their fans) */
    double min, max, mean;
    double ratio; /* max / min; INFINITY when a triangle has zero area, 0 when none */
} adv_area_stats;

/* Areas of the triangles of m (a polygon face contributes its fan from its first vertex). */
adv_area_stats adv_mesh_triangle_area_stats(const adv_mesh* m);

/* ---- spheres ------------------------------------------------------------------------------ */

typedef enum adv_sphere_base {
    ADV_SPHERE_BASE_DEFAULT = 0, /* ADV_SPHERE_ICOSAHEDRON */
    ADV_SPHERE_ICOSAHEDRON,      /* 20 n^2 triangles, 10 n^2 + 2 vertices */
    ADV_SPHERE_OCTAHEDRON,       /* 8 n^2 triangles, 4 n^2 + 2 vertices */
    ADV_SPHERE_LATLONG           /* 4n slices, 2n stacks (at n = 1 the octahedron):
                                    16 n^2 - 8 n triangles, 8 n^2 - 4 n + 2 vertices */
} adv_sphere_base;

/* A sphere centred at the origin. Octahedron and lat-long have their poles on the y axis
 * (lat-long as adv_shape_sphere: longitude counter-clockwise seen from +y from +x); the
 * icosahedron has vertices (0, +-1, +-phi) and its cyclic permutations, normalised. Every
 * vertex is unique (no seams, no texture coordinates); normals are position / radius. */
typedef struct adv_sphere_subdivided_desc {
    adv_sphere_base base;           /* default ADV_SPHERE_ICOSAHEDRON */
    uint32_t frequency;             /* n, segments per base edge; default 4, 1..4096 */
    float radius;                   /* default 1 */
    const adv_allocator* allocator; /* adv_sphere_subdivided_mesh's mesh; default malloc */
} adv_sphere_subdivided_desc;

#define ADV_PRIMITIVE_RESTART 0xFFFFFFFFu

/* Vertices, and strip indices (restart markers included) of adv_sphere_subdivided_strips. */
adv_shape_counts adv_sphere_subdivided_strips_bound(const adv_sphere_subdivided_desc* desc);

/* Fill dst (positions required, normals optional, texcoords ignored) with the vertices and
 * the triangle strips, ADV_PRIMITIVE_RESTART between strips, drawn as GL_TRIANGLE_STRIP with
 * primitive restart index 0xFFFFFFFF; each strip's first triangle is counter-clockwise
 * outside. Icosahedron and octahedron: one strip per grid row of each base face, no
 * degenerate triangles. Lat-long: one strip per stack; the two polar caps (one apex vertex)
 * alternate real triangles with triangles that repeat the pole index, which draw nothing and
 * a decoder should skip. ADV_ASSERTs that dst holds the bound; returns the counts written. */
adv_shape_counts adv_sphere_subdivided_strips_build(const adv_shape_buffers* dst,
                                                    const adv_sphere_subdivided_desc* desc);

/* The same sphere (the same vertices; the triangles the strips decode to, with the same
 * winding, generated independently row by row) as an adv_mesh of triangles with normals, in
 * dst (initialised here). ADV_ERR_LIMIT when it exceeds a mesh's limits,
 * ADV_ERR_OUT_OF_MEMORY. */
adv_result adv_sphere_subdivided_mesh(adv_mesh* dst, const adv_sphere_subdivided_desc* desc);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_TESSELLATE_H */
