/*
 * advgl/tessellate_gl.h -- polygons through GLU's tessellator, course section 3.2.
 *
 * Layer: advgl_gl (GLU). Needs no GL context: GLU's tessellator is pure CPU code, but it is
 * GLU, so it lives in the GL layer. The quad splitting, convexity test and options it shares
 * are advgl/tessellate.h's.
 *
 * State contract (the form: advgl/gl.h): no GL call is made, so it Requires, Changes and
 * Leaves nothing of any context's state, and needs none current.
 */
#ifndef ADVGL_TESSELLATE_GL_H
#define ADVGL_TESSELLATE_GL_H

#include <advgl/tessellate.h>

#ifdef __cplusplus
extern "C" {
#endif

/* As adv_mesh_split_quads, but a face of four or more
 * vertices that is not strictly convex (a dart or bow-tie quad, a concave polygon, one with
 * collinear or repeated vertices, one that intersects itself) goes through GLU's
 * tessellator with desc->winding and the face's Newell normal, so every triangle faces the
 * way the polygon does (a self-intersecting polygon: the way its larger-area part does).
 *   - Crossings need new vertices: GLU's combine callback creates them after the source
 *     vertices, position from GLU, normals (renormalised), texture coordinates and colours
 *     interpolated with GLU's weights; each is logged at ADV_LOG_DEBUG. Coincident vertices
 *     are merged onto the existing vertex.
 *   - GLU's sweep can emit a zero-area triangle where a vertex lies on the line between two
 *     others; it is removed by splitting its neighbour at that vertex (same count, no
 *     T-junction), so every triangle has area.
 *   - Errors, dst zeroed: GLU's (ADV_ERR_FORMAT, "face 3 (9 vertices): GLU: ..."), a
 *     crossing with reject_self_intersections (ADV_ERR_FORMAT, "face 3 (9 vertices)
 *     intersects itself"), ADV_ERR_FORMAT for a mesh that fails adv_mesh_validate,
 *     ADV_ERR_OUT_OF_MEMORY.
 * A polygon whose winding rule leaves nothing inside gives no triangles. */
adv_result adv_mesh_triangulate(adv_mesh* dst, const adv_mesh* src,
                                const adv_triangulate_desc* desc);

#ifdef __cplusplus
}
#endif

#endif /* ADVGL_TESSELLATE_GL_H */
