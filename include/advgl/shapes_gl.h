/*
 * advgl/shapes_gl.h -- the shapes of advgl/shapes.h built and uploaded as adv_gl_mesh in one
 * call, with positions, normals and texture coordinates.
 *
 * Layer: advgl_gl. Requires a current GL context. State contract (the form: advgl/gl.h) of
 * every function here: Requires nothing; Changes, and restores, what adv_gl_mesh_init changes
 * (the VAO and GL_ARRAY_BUFFER bindings); Leaves nothing.
 */
#ifndef ADVGL_SHAPE_MESH_H
#define ADVGL_SHAPE_MESH_H

#include <advgl/gl.h>
#include <advgl/mesh.h>
#include <advgl/shapes.h>

#ifdef __cplusplus
extern "C" {
#endif

adv_result adv_gl_mesh_init_torus(adv_gl_mesh* m, const adv_torus_desc* desc);
adv_result adv_gl_mesh_init_sphere(adv_gl_mesh* m, const adv_sphere_desc* desc);

/* Upload an adv_mesh for drawing: each polygon as a fan of triangles (the mesh is expected to
 * be convex-faced, or triangulated first). face_colors (4 floats per face, optional) colours
 * whole faces: vertices are then not shared, so each face keeps its own colour (and, when the
 * mesh has no normals, its facet normal, so lighting shows the facets). Without face_colors
 * the mesh's vertices are shared as they are. ADV_ERR_INVALID_ARGUMENT for a mesh that fails
 * adv_mesh_validate. */
adv_result adv_gl_mesh_init_from_mesh(adv_gl_mesh* m, const adv_mesh* src,
                                      const float* face_colors);

/* A unit square in the z = 0 plane from (-1,-1) to (1,1), normal +z, texture coordinates
 * 0..repeat in s and t, counter-clockwise from +z. */
adv_result adv_gl_mesh_init_square(adv_gl_mesh* m, float repeat);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_SHAPE_MESH_H */
