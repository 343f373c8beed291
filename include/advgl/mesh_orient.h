/*
 * advgl/mesh_orient.h -- consistent winding, then outward: course 3.3.1.
 *
 * Layer: advgl_geom (core, libm; no GL).
 *
 * Course 3.1 item 6 asks that "all polygons on a surface are oriented in the same direction
 * ... when viewed from the outside", so that face culling and front/back techniques work.
 * Section 3.3.1 gives the method, which adv_mesh_orient follows and then hardens:
 *
 *   1. Edges. Every face corner's half-edge (corner -> next corner) names an undirected edge
 *      (shared with adv_mesh_check). An edge used by exactly two faces "connects" them; one
 *      used by more is non-manifold and connects nothing; one used once is boundary.
 *   2. Consistency (the course: "one polygon must be chosen as correct"). Breadth first from
 *      each component's lowest face, whose source winding is kept: a neighbour across a
 *      connecting edge must run the edge in the opposite direction (figure 6); if it runs it
 *      the same way, it is flipped. Components are what this walk reaches, so a non-manifold
 *      edge separates them (two cubes sharing an edge are two components). When the walk
 *      comes back round to a face and disagrees with it, the component is non-orientable
 *      (a Moebius strip); its faces keep the walk's choice and the edges left wound the same
 *      way on both sides are counted. Faces on non-manifold edges are counted too: their
 *      winding follows their connecting edges only.
 *   3. Outward, per orientable component, two ways:
 *      (a) the course's: the vertex farthest from the centre of the component's bounding box;
 *          the (area-weighted) sum of the normals of the component's faces at that vertex
 *          must point away from the centre (the course takes one face; the sum is steadier).
 *          Undecided when the cosine is within 1e-3 of zero (a flat square: the normal lies
 *          across the direction).
 *      (b) a robust one: for a closed component, the sign of the signed volume (the sum over
 *          fan triangles of det(p0 - c, p1 - c, p2 - c) / 6; positive: outward); for an open
 *          one, or a closed one of no volume, a ray vote: ray_pairs targets picked on the
 *          surface by area, each shot at from a random direction d and from -d (from outside
 *          the bounding sphere); the first face each ray hits votes "front seen" or "back
 *          seen". Outward wound surfaces show their fronts to the outside, so more fronts
 *          means the winding is outward. Rays walk a sparse grid of the component's faces.
 *          Undecided when |fronts - backs| <= vote_margin * (fronts + backs): antithetic pairs
 *          make a flat square an exact tie (it has no inside), while a hemisphere's inside
 *          is seen only through its opening and loses.
 *      desc.method picks which verdict is applied (the other is the fallback when the first
 *      is undecided); the report says both, whether they disagree and which was applied.
 *      Neither deciding leaves the walk's winding and counts the component ambiguous.
 *   4. Faces whose final winding differs from the source are reversed in place: (v0, v1, ...,
 *      vn-1) becomes (v0, vn-1, ..., v1), so the first vertex (GL's provoking vertex) stays.
 *
 * Vertex normals and other attributes are not touched: recompute normals afterwards where
 * they came from the winding. The course's remaining "pathological cases" stay: a room meant
 * to be seen from inside comes out facing outward, by either method.
 *
 * Sources: the course notes 3.3.1 and 3.1; signed volume via the divergence theorem (Zhang and
 * Chen, "Efficient feature extraction for 2D/3D objects in mesh representation", 2001);
 * Takayama et al., "A Simple Method for Correcting Facet Orientations in Polygon Meshes Based
 * on Ray Casting" (2014) for the visibility vote.
 */
#ifndef ADVGL_MESH_ORIENT_H
#define ADVGL_MESH_ORIENT_H

#include <advgl/mesh.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum adv_orient_method {
    ADV_ORIENT_ROBUST = 0,     /* default: signed volume or ray vote; the course's when those
                                   cannot tell */
    ADV_ORIENT_COURSE,         /* the farthest vertex; the robust one when it cannot tell */
    ADV_ORIENT_CONSISTENT_ONLY /* steps 1, 2 and 4 only: each component keeps its lowest
                                   face's winding; no verdicts computed */
} adv_orient_method;

/* A method's verdict about the winding reached by the walk of step 2. */
typedef enum adv_orient_verdict {
    ADV_ORIENT_UNDECIDED = 0, /* cannot tell (or not evaluated) */
    ADV_ORIENT_SEED_OUTWARD,  /* the lowest face's source winding already faces outward */
    ADV_ORIENT_SEED_INWARD    /* it faces inward: the whole component is reversed */
} adv_orient_verdict;

/* Which test decided a component. */
typedef enum adv_orient_applied {
    ADV_ORIENT_APPLIED_NONE = 0, /* nothing decided (ambiguous, non-orientable, consistent
                                    only): the walk's winding is kept */
    ADV_ORIENT_APPLIED_COURSE,   /* the farthest vertex */
    ADV_ORIENT_APPLIED_VOLUME,   /* the signed volume */
    ADV_ORIENT_APPLIED_RAYS      /* the ray vote */
} adv_orient_applied;

typedef struct adv_mesh_orient_desc {
    adv_orient_method method;       /* default ADV_ORIENT_ROBUST */
    uint32_t ray_pairs;             /* ray pairs per ray vote, default 64 */
    float vote_margin;              /* a vote decides when |fronts - backs| > margin * (fronts +
                                  backs); default 0.1 */
    uint64_t seed;                  /* for the ray directions and targets; default a fixed value,
                                  so results are reproducible */
    const adv_allocator* allocator; /* scratch; default malloc */
} adv_mesh_orient_desc;

typedef struct adv_mesh_orient_component {
    uint32_t first_face; /* its lowest face: its source winding seeds the walk */
    uint32_t face_count;
    uint32_t faces_flipped;      /* its faces reversed by this call */
    uint32_t inconsistent_edges; /* connecting edges still run the same way on both sides */
    uint32_t nonmanifold_faces;  /* its faces with an edge used by more than two faces */
    bool closed;                 /* every edge used by exactly two of its faces */
    bool orientable;             /* no inconsistent edge */
    bool ambiguous;              /* orientable, but neither method could tell */
    bool disagree;               /* both methods decided, differently */
    adv_orient_verdict course;   /* (a) */
    adv_orient_verdict robust;   /* (b) */
    adv_orient_applied applied;
    /* The evidence, measured on the final winding (so positive / more fronts = outward): */
    float course_cosine;            /* the farthest vertex's normal . its direction */
    double volume;                  /* signed volume; 0 unless closed */
    uint32_t rays_front, rays_back; /* ray votes; 0 when no vote was cast */
} adv_mesh_orient_component;

typedef struct adv_mesh_orient_report {
    /* Filled by adv_mesh_orient. */
    size_t component_count;
    size_t faces_flipped;
    size_t nonorientable_components;
    size_t inconsistent_edges;
    size_t nonmanifold_faces;
    size_t ambiguous_components;
    size_t disagreements; /* components where course and robust disagree */
    /* Optional caller buffer: the first components_capacity components, by lowest face. */
    adv_mesh_orient_component* components;
    size_t components_capacity;
} adv_mesh_orient_report;

/* Make m's winding consistent and outward, in place (only the order of indices within faces
 * changes). report may be NULL. ADV_ERR_OUT_OF_MEMORY (m unchanged). ADV_ASSERTs a
 * well-formed m. */
adv_result adv_mesh_orient(adv_mesh* m, const adv_mesh_orient_desc* desc,
                           adv_mesh_orient_report* report);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_MESH_ORIENT_H */
