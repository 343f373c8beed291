/*
 * advgl/strips.h -- triangle strips and fans from a triangle mesh (course section 3.4, 3.4.1).
 *
 * Layer: advgl_geom (core; no GL).
 *
 * A strip sends one new index per triangle instead of three: GL_TRIANGLE_STRIP draws
 * (s[i], s[i+1], s[i+2]) for even i and (s[i+1], s[i], s[i+2]) for odd i, so every triangle
 * keeps the front face of the mesh although the strip alternates. A fan (GL_TRIANGLE_FAN)
 * draws (s[0], s[i+1], s[i+2]): one centre, every triangle wound the same way; it suits convex
 * polygons and cones, strips suit everything else (course 3.4).
 *
 * Strips: the greedy algorithm of course 3.4.1, with the start rule of SGI's tomesh.
 *   1. Drop degenerate triangles (two equal indices: they cover no pixel) and order the rest
 *      by their lowest vertex index (a counting sort: the result hardly depends on the input
 *      order, and the walks stay local in memory). Pair every directed edge (a, b) with an
 *      unpaired (b, a) of another triangle: the two triangles are then neighbours that a
 *      strip may cross with both windings kept. Adjacency is by vertex index, never by
 *      position, so a hard edge or a texture seam whose vertices are split (course 3.3)
 *      stops strips by itself, and an edge whose vertices are shared is crossed. A
 *      non-manifold edge pairs its half-edges two by two in that order; two triangles wound
 *      against each other are not neighbours; boundaries and holes have none.
 *   2. Start at a face with the fewest unused neighbours (tomesh's lowest adjacency), taking
 *      an unused neighbour of either end of the previous strip when it is no worse (the
 *      course's "best polygon for the next strip"); ties go to the face whose neighbour count
 *      dropped last, which keeps new strips beside old ones.
 *   3. Through that face, for each of its three pairs of edges, walk forward and backward as
 *      far as unused faces go (the course's "go both directions as far as possible"). A
 *      sequential strip turns left and right alternately. With swaps (the default) a walk
 *      may turn the same way twice, at the price of one repeated index (one degenerate
 *      triangle: IRIS GL's swaptmesh, which the course says OpenGL can only emulate so): it
 *      does when the alternate turn is blocked, or leads to a face with more free neighbours
 *      than the other (tomesh again: hug the used region, leave no face alone).
 *   4. Keep the walk that saves most indices, and send it from the end that needs fewer: a
 *      strip starts with an even triangle, and a walk whose start has the wrong parity costs
 *      one repeated index. Repeat from 2 until every face is used.
 *   5. Join the strips with the primitive-restart index, or with degenerate triangles (the
 *      last index of one strip and the first of the next repeated, plus one more repeat when
 *      the next strip would start on an odd position and so flip its winding).
 *   2 to 5 run once with swaps (unless NONE), then twice without them, and the shortest
 *   result is kept: on a regular grid the rows side by side of figure 10 beat any swapping
 *   strip. The second sequential run keeps, in 4, a walk that needs no parity fix, then the
 *   one with most sides against used faces or the boundary, then the one that saves most:
 *   a grid has one direction (rows or columns, as its diagonals go) in which strips start
 *   on the right parity, and on a grid with holes that keeps the strips parallel, split
 *   only at the holes, where the longest walks turned from rows to columns and back around
 *   every hole; the first keeps the longest walk, which is better where holes leave only
 *   bars (bars across that direction want strips along them).
 *   Every triangle of the input except the dropped degenerates is drawn exactly once, with
 *   its winding, whatever order the faces come in.
 *
 * Fans:
 *   1. A face of four or more vertices (taken to be convex, as adv_mesh_triangle_count does)
 *      is one fan of its own vertices: exactly its fan triangulation, split where that
 *      triangulation has a degenerate triangle (which is dropped).
 *   2. The triangles are grouped around centres: the vertex with the most unused triangles
 *      first (the tip of a cone, the middle of a fanned polygon); every run of two or more
 *      edge-adjacent triangles around it becomes a fan (a closed ring is one fan that ends on
 *      its first outer vertex); its triangles' vertices lose that many; repeat.
 *   3. What is left is sent as single triangles. Fans are separated by the restart index.
 *
 * Usage:
 *     size_t cap = adv_strips_bound(mesh.face_count, NULL), n;
 *     uint32_t* idx = malloc(cap * sizeof *idx);
 *     if (idx && adv_strips_build(idx, cap, &mesh, NULL, &n, NULL) == ADV_OK)
 *         ... glEnable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
 *             glDrawElements(GL_TRIANGLE_STRIP, (GLsizei)n, GL_UNSIGNED_INT, 0);
 *
 * Sources: the course notes, 3.4 and 3.4.1 (figures 8 to 11); K. Akeley, P. Haeberli and
 * D. Burns, tomesh.c, SGI Developer's Toolbox (1990); F. Evans, S. Skiena and A. Varshney,
 * "Optimizing Triangle Strips for Fast Rendering", IEEE Visualization 1996 (swaps, tomesh's
 * heuristics measured); zeux/meshoptimizer src/stripifier.cpp (the peer in
 * bench/bench_strips.c).
 */
#ifndef ADVGL_STRIPS_H
#define ADVGL_STRIPS_H

#include <advgl/mesh.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The index that separates strips and fans (GL_PRIMITIVE_RESTART_FIXED_INDEX for 32-bit
 * indices, or glPrimitiveRestartIndex(0xFFFFFFFF)). */
#define ADV_STRIPS_RESTART_INDEX 0xFFFFFFFFu

/* The most triangles one call accepts (ADV_ERR_LIMIT above). */
#define ADV_STRIPS_MAX_TRIANGLES ((size_t)1 << 28)

typedef enum adv_strips_join {
    ADV_STRIPS_JOIN_DEFAULT = 0, /* ADV_STRIPS_JOIN_RESTART */
    ADV_STRIPS_JOIN_RESTART,     /* strips separated by ADV_STRIPS_RESTART_INDEX */
    ADV_STRIPS_JOIN_DEGENERATE   /* one long strip: joins are zero-area triangles (GL 1.x) */
} adv_strips_join;

typedef enum adv_strips_swaps {
    ADV_STRIPS_SWAPS_DEFAULT = 0, /* ADV_STRIPS_SWAPS_ALLOW */
    ADV_STRIPS_SWAPS_ALLOW,       /* strips may turn the same way twice (one repeated index
                                     each); the best of this and NONE's two runs is kept */
    ADV_STRIPS_SWAPS_NONE         /* sequential strips (alternate turns) only; one repeated
                                     index at most, at a start of the wrong parity. Faster
                                     (two runs instead of three) */
} adv_strips_swaps;

typedef struct adv_strips_desc {
    adv_strips_join join;           /* default ADV_STRIPS_JOIN_RESTART */
    adv_strips_swaps swaps;         /* default ADV_STRIPS_SWAPS_ALLOW */
    const adv_allocator* allocator; /* scratch memory, all freed before return; NULL: malloc */
} adv_strips_desc;

typedef struct adv_strips_stats {
    size_t triangles;            /* triangles drawn: the input's, less the dropped ones */
    size_t dropped;              /* degenerate input triangles (two equal indices), not drawn */
    size_t indices;              /* indices written, restarts and joins included */
    size_t strips;               /* strips (restart-separated or degenerate-joined) */
    size_t singletons;           /* strips of one triangle (course 3.4's "orphans") */
    size_t swaps;                /* indices repeated inside strips (swaps and parity fixes), each
                             one degenerate triangle; joins not counted */
    double indices_per_triangle; /* indices / triangles; 0 when nothing is drawn */
} adv_strips_stats;

/* Worst-case index count for a mesh of triangle_count triangles: 4 per triangle with
 * restarts (every triangle a strip), 6 with degenerate joins. */
size_t adv_strips_bound(size_t triangle_count, const adv_strips_desc* desc);

/* Strips of mesh (every face a triangle) into dst[0 .. *index_count), to be drawn as
 * GL_TRIANGLE_STRIP. desc and stats may be NULL. ADV_ASSERTs that dst_capacity is at least
 * adv_strips_bound(mesh->face_count, desc). ADV_ERR_INVALID_ARGUMENT (with a message naming
 * the face) when a face is not a triangle or an index is not below vertex_count;
 * ADV_ERR_LIMIT above ADV_STRIPS_MAX_TRIANGLES; ADV_ERR_OUT_OF_MEMORY. On failure
 * *index_count is 0. A mesh without faces gives 0 indices. */
adv_result adv_strips_build(uint32_t* dst, size_t dst_capacity, const adv_mesh* mesh,
                            const adv_strips_desc* desc, size_t* index_count,
                            adv_strips_stats* stats);

/* Decode a GL_TRIANGLE_STRIP stream (strips separated by ADV_STRIPS_RESTART_INDEX, or joined
 * by degenerate triangles) into the triangles GL draws, 3 indices each, in drawing order and
 * with GL's winding (every second triangle of a strip takes its first two indices swapped).
 * Zero-area triangles (a repeated index) are skipped. strip_ids, when not NULL, receives each
 * triangle's strip number (restart-separated pieces, counted from 0). Returns the number of
 * triangles; dst_triangles must hold at least index_count of them (ADV_ASSERT). */
size_t adv_strips_decode(uint32_t* dst_triangles, size_t dst_capacity, const uint32_t* stream,
                         size_t index_count, uint32_t* strip_ids);

typedef struct adv_fans_desc {
    const adv_allocator* allocator; /* scratch memory, all freed before return; NULL: malloc */
} adv_fans_desc;

typedef struct adv_fans_stats {
    size_t triangles;            /* triangles drawn: the faces' fan triangulations, less dropped */
    size_t dropped;              /* degenerate triangles of those triangulations, not drawn */
    size_t indices;              /* indices written, restarts included */
    size_t fans;                 /* fans, single triangles included */
    size_t singletons;           /* fans of one triangle */
    double indices_per_triangle; /* indices / triangles; 0 when nothing is drawn */
} adv_fans_stats;

/* Worst-case index count for faces whose fan triangulations have triangle_count triangles
 * (adv_mesh_triangle_count): 4 per triangle. */
size_t adv_fans_bound(size_t triangle_count, const adv_fans_desc* desc);

/* Fans of mesh (faces of any size, convex) into dst[0 .. *index_count), separated by
 * ADV_STRIPS_RESTART_INDEX, to be drawn as GL_TRIANGLE_FAN. desc and stats may be NULL.
 * ADV_ASSERTs that dst_capacity is at least adv_fans_bound(adv_mesh_triangle_count(mesh)).
 * ADV_ERR_INVALID_ARGUMENT (with a message) for a face of fewer than 3 vertices or an index
 * not below vertex_count; ADV_ERR_LIMIT; ADV_ERR_OUT_OF_MEMORY. On failure *index_count is 0. */
adv_result adv_fans_build(uint32_t* dst, size_t dst_capacity, const adv_mesh* mesh,
                          const adv_fans_desc* desc, size_t* index_count, adv_fans_stats* stats);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_STRIPS_H */
