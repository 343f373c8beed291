/*
 * advgl/mesh_repair.h -- cracks: welding, checking and T-junction repair of an adv_mesh.
 *
 * Layer: advgl_geom (core, libm; no GL).
 *
 * Course 3.1, "Modeling Considerations", items 2 to 4: after transformation, rasterisation
 * is exact only for edges whose endpoints are the same vertices, so (2) a vertex lying on
 * another polygon's edge (a T-intersection, figure 1) opens a crack that flickers as the model
 * moves; shared edges must share vertex positions, "adding edges and creating new triangles
 * to stitch the edges of abutting objects together"; and (4) a surface meant to be closed
 * must use the same vertex where its specification starts and ends (a sphere's longitude 0
 * and 2 pi). This module finds and closes those cracks.
 *
 * Tolerances are fractions of the model's size (adv_mesh_size: its bounding-box diagonal), so
 * a model welds and checks the same in millimetres or in kilometres.
 *
 * adv_mesh_weld -- merge coincident vertices:
 *   1. eps = tolerance * adv_mesh_size(src).
 *   2. Spatial hash: a cell of edge max(32 eps, size / 2^19) per vertex; a vertex near a cell
 *      face (closer than eps) also looks in the neighbouring cell(s) across it, so every
 *      vertex within eps is found. Expected O(n).
 *   3. In source order, each vertex joins the lowest-index earlier representative within eps
 *      (Euclidean) whose normal, texture coordinate and colour agree within
 *      attribute_tolerance (every component); with positions_only, attributes are not compared
 *      and the representative's (the first vertex's) attributes win. Otherwise it becomes a
 *      representative. Output vertices are the representatives in source order, with their own
 *      positions and attributes (nothing is averaged, so shared positions stay bit-identical).
 *      Clusters are formed around their first vertex: merging is not transitive beyond eps.
 *   4. Faces are rewritten through the map. Cyclically repeated indices (a collapsed edge) are
 *      removed; a face left with fewer than 3 vertices is dropped and listed; a polygon that
 *      shrank but kept 3 or more is kept; one that still repeats a vertex (pinched, e.g. a
 *      hexagon folded to a figure 8) is kept and counted, for adv_mesh_check to report.
 *
 * adv_mesh_weld with mode ADV_WELD_EXACT -- join identical vertices, losslessly (what
 * adv_mesh_load_desc.join_identical_vertices does after a load):
 *   1. Two vertices are identical when every component of the position and of every
 *      attribute the mesh has has the same bits, except that -0.0 and +0.0 count as one
 *      value (they compare equal; the first vertex's bits are kept). So a NaN joins a NaN of
 *      the same bits, and for finite numbers identical means equal as floats. No tolerance,
 *      no positions-only.
 *   2. A hash of those bits (-0.0 hashed as +0.0); in source order each vertex joins the
 *      first vertex identical to it. Expected O(n). Output vertices are those first vertices
 *      in source order, as in the tolerance mode.
 *   3. Faces are kept as they are, only renumbered: none is dropped or shrunk (faces_pinched
 *      counts those that now repeat a vertex). Drawing the result gives exactly the corners
 *      of src, so nothing is lost but the sign of a zero.
 *
 * adv_mesh_check -- find what cracks or opens a mesh (nothing is changed). Edges are by vertex
 * index; weld first when duplicates at one position should count as shared.
 *   1. Edge table: every face corner's half-edge (corner -> next corner) is bucketed by its
 *      lower vertex; each bucket is sorted, giving each undirected edge and the corners that
 *      use it. O(n) for bounded valence.
 *   2. Boundary edges: used once. Non-manifold edges: used by more than two faces, or by two
 *      faces in the same direction (misoriented: adjacent windings disagree, figure 6;
 *      adv_mesh_orient fixes those), or twice by one face.
 *   3. Degenerate faces: a repeated vertex index, or zero area: twice the area (Newell's
 *      normal) at most eps times the longest edge, i.e. a height below eps.
 *   4. Components: faces connected through edges used by exactly two faces. A component is
 *      closed when each of its edges is used by exactly two of its faces (misoriented edges
 *      do not open it; a fin on a cube leaves the cube closed and the fin open).
 *   5. T-junctions: the referenced vertices go into a sparse grid (cells about the mean edge
 *      length, each vertex in every cell its eps-box touches); each edge walks its cells (3D
 *      DDA) and reports the vertices strictly inside it: within eps of the segment, farther
 *      than eps from both ends. Expected O(n).
 *   6. Unclosed seams: positions are clustered as by a positions-only weld; a boundary edge
 *      whose two end positions are also the ends of another boundary edge is a seam that
 *      welding would close (course item 4).
 *
 * adv_mesh_fix_tjunctions -- stitch the cracks of step 5:
 *   1. Find the T-junctions; on each edge, sort its T-vertices along it (dropping ones within
 *      eps of the previous, which a weld should have merged).
 *   2. Every face using that edge, on either side and in either direction, gets the vertices
 *      inserted between the edge's ends in its own direction, so both sides keep their winding
 *      and now share the T-vertex's edges: the crack is closed by construction.
 *   3. A triangle with T-vertices on one edge is re-triangulated as a fan from its opposite
 *      corner; one with T-vertices on two or three edges as a fan around a new vertex at its
 *      centroid (attributes averaged). Polygons of four or more vertices keep the inserted
 *      vertices (collinear, so still planar); triangulate afterwards if triangles are needed.
 *   4. The inserted vertex is the T-vertex itself (ADV_TJUNCTION_SHARE, the default: both
 *      sides then share one index and the mesh is closed). With ADV_TJUNCTION_MATCH it is the
 *      T-vertex only where its attributes match the big face's along the edge (interpolated
 *      linearly, within attribute_tolerance); otherwise (a hard edge, a texture seam) it is a
 *      new vertex with the T-vertex's exact position and the interpolated attributes, so the
 *      crack closes on screen (bit-identical positions) and the big face keeps its shading;
 *      a positions-only weld afterwards closes it topologically as well.
 *
 * Sources: the course notes 3.1; meshoptimizer's meshopt_generateVertexRemap (a hashed
 * vertex remap); Amanatides and Woo, "A Fast Voxel Traversal Algorithm" (1987).
 */
#ifndef ADVGL_MESH_REPAIR_H
#define ADVGL_MESH_REPAIR_H

#include <advgl/mesh.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Default tolerance of every function here: 1e-6 of the model's size. */
#define ADV_MESH_DEFAULT_TOLERANCE 1e-6f
/* Default attribute tolerance: per component of normals, texture coordinates, colours. */
#define ADV_MESH_DEFAULT_ATTRIBUTE_TOLERANCE 1e-5f

/* ---- weld ------------------------------------------------------------------------------- */

typedef enum adv_mesh_weld_mode {
    ADV_WELD_TOLERANCE = 0, /* the default: within tolerance, collapsed faces removed */
    ADV_WELD_EXACT,         /* identical vertices only, faces kept: lossless (see above) */
} adv_mesh_weld_mode;

typedef struct adv_mesh_weld_desc {
    adv_mesh_weld_mode mode;        /* default ADV_WELD_TOLERANCE. ADV_WELD_EXACT takes none of
                                  the three fields below (they must stay 0) */
    float tolerance;                /* merge distance as a fraction of adv_mesh_size(src); default
                                  ADV_MESH_DEFAULT_TOLERANCE; negative: bit-equal positions */
    float attribute_tolerance;      /* largest difference of any attribute component, default
                                  ADV_MESH_DEFAULT_ATTRIBUTE_TOLERANCE; negative: exact */
    bool positions_only;            /* merge by position alone; the first vertex's attributes win.
                                  Default false: attributes must agree too */
    const adv_allocator* allocator; /* dst's arrays and scratch; default malloc */
    const char* label;              /* names the mesh in error messages (a file name); default
                                  "adv_mesh_weld" */
} adv_mesh_weld_desc;

typedef struct adv_mesh_weld_report {
    /* Filled by adv_mesh_weld. */
    size_t vertices_merged; /* source vertices folded into an earlier one */
    size_t faces_dropped;   /* faces left with fewer than 3 vertices: not in dst */
    size_t faces_shrunk;    /* faces that lost collapsed edges and kept 3 or more vertices */
    size_t faces_pinched;   /* kept faces that still repeat a vertex */
    /* Optional caller buffers (NULL: not wanted). */
    uint32_t* remap;         /* src->vertex_count entries: the dst vertex of each src vertex */
    uint32_t* dropped_faces; /* source indices of dropped faces, ascending ... */
    size_t dropped_faces_capacity; /* ... at most this many written */
} adv_mesh_weld_report;

/* Weld src's coincident vertices into dst (initialised here; adv_mesh_deinit it). report may
 * be NULL. ADV_ERR_OUT_OF_MEMORY (dst zeroed). ADV_ASSERTs a well-formed src (indices in
 * range, faces of 3 or more). */
adv_result adv_mesh_weld(adv_mesh* dst, const adv_mesh* src, const adv_mesh_weld_desc* desc,
                         adv_mesh_weld_report* report);

/* ---- check ------------------------------------------------------------------------------ */

/* What adv_mesh_check looks for (a mask; 0: everything). */
typedef enum adv_mesh_checks {
    ADV_CHECK_EDGES = 1u << 0,      /* boundary, non-manifold, components, closedness */
    ADV_CHECK_DEGENERATE = 1u << 1, /* degenerate faces */
    ADV_CHECK_TJUNCTIONS = 1u << 2,
    ADV_CHECK_SEAMS = 1u << 3,
    ADV_CHECK_ALL = 0xFu
} adv_mesh_checks;

typedef struct adv_mesh_check_desc {
    uint32_t checks; /* adv_mesh_checks mask, default ADV_CHECK_ALL */
    float tolerance; /* T-junction distance, seam coincidence and degenerate height, as a
                          fraction of adv_mesh_size(m); default ADV_MESH_DEFAULT_TOLERANCE */
    const adv_allocator* allocator; /* scratch; default malloc */
} adv_mesh_check_desc;

/* One undirected edge and how it is used. */
typedef struct adv_mesh_edge_info {
    uint32_t v0, v1;        /* vertex indices, v0 < v1 */
    uint32_t face;          /* the lowest face using it */
    uint32_t use_count;     /* face corners using it */
    uint32_t forward_count; /* of those, how many run v0 -> v1 */
} adv_mesh_edge_info;

/* A vertex lying strictly inside an edge it is not an end of. */
typedef struct adv_mesh_tjunction {
    uint32_t vertex; /* the T-vertex */
    uint32_t v0, v1; /* the edge (v0 < v1) */
    uint32_t face;   /* the lowest face using the edge */
    float t;         /* position along v0 -> v1, in (0, 1) */
} adv_mesh_tjunction;

/* A boundary edge whose end positions are also another boundary edge's: an open seam. */
typedef struct adv_mesh_seam {
    uint32_t v0, v1; /* the boundary edge (v0 < v1) */
    uint32_t w0, w1; /* the other edge's vertices, w0 at v0's position, w1 at v1's */
} adv_mesh_seam;

typedef struct adv_mesh_component_info {
    uint32_t first_face; /* its lowest face */
    uint32_t face_count;
    uint32_t boundary_edges;    /* edges used once */
    uint32_t nonmanifold_edges; /* as adv_mesh_check_report.nonmanifold_edge_count */
    uint32_t misoriented_edges; /* of those, used twice in the same direction */
    bool closed;                /* every edge used by exactly two of its faces */
} adv_mesh_component_info;

typedef struct adv_mesh_check_report {
    /* Filled by adv_mesh_check (counts are totals, whatever the buffers' capacities). */
    size_t edge_count;             /* distinct undirected edges */
    size_t boundary_edge_count;    /* used once */
    size_t nonmanifold_edge_count; /* used by more than two faces, twice in one direction,
                                       or twice by one face */
    size_t misoriented_edge_count; /* of those, two faces in the same direction */
    size_t degenerate_face_count;
    size_t tjunction_count; /* (vertex, edge) pairs */
    size_t seam_edge_count; /* boundary edges with a coincident partner */
    size_t component_count;
    size_t closed_component_count;
    /* Optional caller buffers: NULL or capacity 0 means not wanted; lists are in edge (v0,
     * v1), face or component order, at most capacity entries written. */
    adv_mesh_edge_info* boundary_edges;
    size_t boundary_edges_capacity;
    adv_mesh_edge_info* nonmanifold_edges;
    size_t nonmanifold_edges_capacity;
    uint32_t* degenerate_faces;
    size_t degenerate_faces_capacity;
    adv_mesh_tjunction* tjunctions;
    size_t tjunctions_capacity;
    adv_mesh_seam* seams;
    size_t seams_capacity;
    adv_mesh_component_info* components;
    size_t components_capacity;
    uint32_t* face_components; /* m->face_count entries: each face's component */
} adv_mesh_check_report;

/* Check m; report is required (its buffers are optional) and its counts are overwritten.
 * ADV_ERR_OUT_OF_MEMORY. ADV_ASSERTs a well-formed m. */
adv_result adv_mesh_check(const adv_mesh* m, const adv_mesh_check_desc* desc,
                          adv_mesh_check_report* report);

/* ---- T-junction repair ------------------------------------------------------------------ */

typedef enum adv_tjunction_vertex {
    ADV_TJUNCTION_SHARE = 0, /* default: insert the T-vertex itself (one index on both sides:
                                the crack is closed topologically too) */
    ADV_TJUNCTION_MATCH      /* insert the T-vertex where its attributes match the edge's
                                interpolation, else a new vertex at its exact position with
                                the interpolated attributes (keeps hard edges and seams) */
} adv_tjunction_vertex;

typedef struct adv_mesh_tjunction_desc {
    float tolerance;                /* as adv_mesh_check_desc.tolerance; default 1e-6 */
    float attribute_tolerance;      /* for ADV_TJUNCTION_MATCH, default 1e-5 */
    adv_tjunction_vertex vertex;    /* default ADV_TJUNCTION_SHARE */
    const adv_allocator* allocator; /* dst's arrays and scratch; default malloc */
} adv_mesh_tjunction_desc;

typedef struct adv_mesh_tjunction_report {
    size_t tjunctions_fixed; /* (vertex, edge) pairs stitched */
    size_t edges_split;      /* edges that had T-vertices */
    size_t faces_split;      /* triangles re-triangulated */
    size_t faces_extended;   /* polygons of 4+ vertices that gained vertices */
    size_t vertices_added;   /* new vertices: attribute mismatches and centroids */
} adv_mesh_tjunction_report;

/* Stitch src's T-junctions into dst (initialised here; src's vertices come first, unchanged,
 * then the added ones). report may be NULL. ADV_ERR_OUT_OF_MEMORY, ADV_ERR_LIMIT (dst
 * zeroed). */
adv_result adv_mesh_fix_tjunctions(adv_mesh* dst, const adv_mesh* src,
                                   const adv_mesh_tjunction_desc* desc,
                                   adv_mesh_tjunction_report* report);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_MESH_REPAIR_H */
