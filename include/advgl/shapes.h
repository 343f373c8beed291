/*
 * advgl/shapes.h -- parametric solids as indexed triangle lists, into caller buffers.
 *
 * Layer: advgl_geom (core, libm; no GL).
 *
 * Shapes follow sokol_shape's pattern: ask adv_shape_<name>_bound for the worst-case vertex
 * and index counts, provide buffers at least that large, then _build fills them and returns
 * the counts written. Output is structure-of-arrays to match adv_gl_mesh_desc: 3 floats of
 * position and normal and 2 of texture coordinate per vertex; triangles wind counter-
 * clockwise seen from outside, so the default GL front face is the outside. Seams (where
 * texture coordinates wrap) duplicate vertices; positions there are bit-identical.
 *
 * The course's own tessellations (spheres by subdivision, strips, quads split by angle) are
 * in advgl/tessellate.h and advgl/strips.h; these shapes exist for demos and scenes.
 */
#ifndef ADVGL_SHAPES_H
#define ADVGL_SHAPES_H

#include <advgl/core.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct adv_shape_buffers {
    float* positions;       /* 3 per vertex, required */
    float* normals;         /* 3 per vertex, optional */
    float* texcoords;       /* 2 per vertex, optional */
    size_t vertex_capacity; /* in vertices */
    uint32_t* indices;      /* 3 per triangle, required */
    size_t index_capacity;  /* in indices */
} adv_shape_buffers;

typedef struct adv_shape_counts {
    size_t vertices, indices;
} adv_shape_counts;

/* A torus around the y axis, centred at the origin. */
typedef struct adv_torus_desc {
    float major_radius; /* centre of the tube to the axis, default 1 */
    float minor_radius; /* tube radius, default 0.4 */
    uint32_t rings;     /* segments around the axis, default 48, min 3 */
    uint32_t sides;     /* segments around the tube, default 24, min 3 */
} adv_torus_desc;

adv_shape_counts adv_shape_torus_bound(const adv_torus_desc* desc);
/* ADV_ASSERTs that the buffers hold adv_shape_torus_bound(desc). */
adv_shape_counts adv_shape_torus_build(const adv_shape_buffers* dst, const adv_torus_desc* desc);

/* A latitude-longitude sphere centred at the origin, poles on the y axis. s runs around the
 * axis (0 to 1, counter-clockwise seen from +y, starting at +x) and t from the south pole
 * (0) to the north pole (1); normals are radial. Each pole is one triangle per slice, with
 * its own pole vertex at the slice's middle s, so no triangle is degenerate. */
typedef struct adv_sphere_desc {
    float radius;    /* default 1 */
    uint32_t slices; /* segments around the axis, default 32, min 3 */
    uint32_t stacks; /* segments from pole to pole, default 16, min 2 */
} adv_sphere_desc;

adv_shape_counts adv_shape_sphere_bound(const adv_sphere_desc* desc);
/* ADV_ASSERTs that the buffers hold adv_shape_sphere_bound(desc). */
adv_shape_counts adv_shape_sphere_build(const adv_shape_buffers* dst, const adv_sphere_desc* desc);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_SHAPES_H */
