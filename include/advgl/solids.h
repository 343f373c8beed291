/*
 * advgl/solids.h -- closed unit solids as adv_mesh, for CSG, capping and scene files.
 *
 * Layer: advgl_geom (core, libm; no GL).
 *
 * Every solid is watertight in the sense stencil CSG needs: closed, consistently oriented
 * (counter-clockwise seen from outside), triangles only, and every edge's two triangles use
 * bit-identical positions (seam and pole vertices are computed once and shared, so a ray
 * through a pixel crosses the surface an exact number of times). Vertices carry normals
 * (flat for box faces and caps, smooth elsewhere); vertices are split where normals differ.
 * Out meshes are initialised here (from `allocator`, NULL: malloc).
 */
#ifndef ADVGL_SOLIDS_H
#define ADVGL_SOLIDS_H

#include <advgl/core.h>
#include <advgl/mesh.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The cube [-1, 1]^3: 12 triangles, 24 vertices. */
adv_result adv_solid_box(adv_mesh* out, const adv_allocator* allocator);
/* Radius 1 at the origin, poles on z; slices >= 3 around z, stacks >= 2 pole to pole. */
adv_result adv_solid_sphere(adv_mesh* out, uint32_t slices, uint32_t stacks,
                            const adv_allocator* allocator);
/* Radius 1 around z, from z = -0.5 to 0.5, with both caps; slices >= 3. */
adv_result adv_solid_cylinder(adv_mesh* out, uint32_t slices, const adv_allocator* allocator);
/* Base of radius 1 at z = -0.5 (capped), apex at z = 0.5 on the axis; slices >= 3. */
adv_result adv_solid_cone(adv_mesh* out, uint32_t slices, const adv_allocator* allocator);
/* A torus around z in the plane z = 0: tube centre at distance major from the axis, tube
 * radius minor (0 < minor < major); slices >= 3 around z, sides >= 3 around the tube. */
adv_result adv_solid_torus(adv_mesh* out, float major, float minor, uint32_t slices, uint32_t sides,
                           const adv_allocator* allocator);

/* The part of `box` where a*x + b*y + c*z + d >= 0 for plane = (a, b, c, d): a closed convex
 * polyhedron whose cap face lies in the plane (outward normal -(a, b, c)). Intersecting a CSG
 * expression with it clips the solid and caps the cut. ADV_ERR_INVALID_ARGUMENT when the plane
 * has a zero normal or leaves nothing of the box (the message says which). */
adv_result adv_solid_halfspace(adv_mesh* out, const adv_box3* box, const float plane[4],
                               const adv_allocator* allocator);

/* Apply the column-major 4x4 affine matrix to m in place: positions by the matrix, normals by
 * its inverse transpose (renormalised); a matrix with a negative determinant (a mirror) also
 * reverses every face so the outside stays counter-clockwise. ADV_ERR_INVALID_ARGUMENT for a singular
 * matrix or a non-finite result. */
adv_result adv_mesh_transform(adv_mesh* m, const float matrix[16]);

/* Whether m is closed and consistently oriented: every edge (by vertex position, exactly) is
 * used by exactly two faces, once in each direction. */
bool adv_mesh_is_closed(const adv_mesh* m);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_SOLIDS_H */
