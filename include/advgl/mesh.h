/*
 * advgl/mesh.h -- the indexed polygon mesh every modelling tool of course chapter 3 works on.
 *
 * Layer: advgl_geom (core, libm; no GL).
 *
 * A mesh is a plain struct in caller storage that owns its arrays (like adv_image):
 * adv_mesh_init allocates them, adv_mesh_deinit frees them and zeroes the struct (safe on a
 * zeroed struct). Faces keep their polygons: face f has the vertex indices
 * indices[face_offsets[f] .. face_offsets[f + 1]), three or more of them, counter-clockwise
 * seen from the front (GL's default front face). Attributes are per vertex and optional
 * (NULL when absent); a vertex is one combination of position and attributes, so a hard edge
 * or a texture seam is two vertices at one position.
 *
 * Algorithms that change the topology (weld, repair, triangulate, split normals) write a new
 * mesh into a caller's adv_mesh (initialised by them) and leave the source untouched.
 */
#ifndef ADVGL_MESH_H
#define ADVGL_MESH_H

#include <advgl/core.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Which optional per-vertex attributes a mesh carries. */
typedef enum adv_mesh_attribs {
    ADV_MESH_NORMALS = 1u << 0,   /* 3 floats per vertex */
    ADV_MESH_TEXCOORDS = 1u << 1, /* 2 floats per vertex */
    ADV_MESH_COLORS = 1u << 2     /* 4 floats per vertex, RGBA */
} adv_mesh_attribs;

typedef struct adv_mesh {
    size_t vertex_count;
    float* positions; /* 3 per vertex, required */
    float* normals;   /* 3 per vertex or NULL */
    float* texcoords; /* 2 per vertex or NULL */
    float* colors;    /* 4 per vertex or NULL */
    size_t face_count;
    uint32_t* face_offsets;         /* face_count + 1 entries, face_offsets[0] = 0, increasing */
    uint32_t* indices;              /* face_offsets[face_count] entries, each < vertex_count */
    const adv_allocator* allocator; /* what the arrays came from; NULL: malloc */
} adv_mesh;

/* Allocate a mesh for vertex_count vertices with the attributes in `attribs` (a mask of
 * adv_mesh_attribs) and face_count faces using index_count indices in all. Arrays are
 * zeroed; face_offsets must then be filled by the caller (adv_mesh_set_uniform_faces does it
 * for all-triangle or all-quad meshes). ADV_ERR_LIMIT when a count exceeds UINT32_MAX - 1 or
 * overflows size_t; ADV_ERR_OUT_OF_MEMORY. On failure *m is zeroed. */
adv_result adv_mesh_init(adv_mesh* m, size_t vertex_count, uint32_t attribs, size_t face_count,
                         size_t index_count, const adv_allocator* allocator);
void adv_mesh_deinit(adv_mesh* m);

/* face_offsets[f] = f * n for every face (index_count must be face_count * n). */
void adv_mesh_set_uniform_faces(adv_mesh* m, uint32_t n);

/* The adv_mesh_attribs mask of m. */
uint32_t adv_mesh_attribs_of(const adv_mesh* m);

/* Copy vertices [0, count) of src (positions and every attribute both meshes have) into
 * dst's first count vertices; both must hold at least count vertices. For algorithms that
 * keep the source's vertices and add or reindex faces. */
void adv_mesh_copy_vertices(adv_mesh* dst, const adv_mesh* src, size_t count);

/* A deep copy into dst (initialised here). */
adv_result adv_mesh_copy(adv_mesh* dst, const adv_mesh* src, const adv_allocator* allocator);

static inline uint32_t adv_mesh_face_size(const adv_mesh* m, size_t f)
{
    return m->face_offsets[f + 1] - m->face_offsets[f];
}
static inline const uint32_t* adv_mesh_face(const adv_mesh* m, size_t f)
{
    return m->indices + m->face_offsets[f];
}

/* Structural check of data from outside (a loader, a user): face offsets increasing from 0
 * with at least 3 indices per face, every index < vertex_count, every position and attribute
 * finite. On the first problem: ADV_ERR_FORMAT and one message "NAME: face 12 index 7 is
 * 4096, but there are 4000 vertices" (name: the file or the caller's label). An empty mesh
 * (no vertices or no faces) is ADV_ERR_FORMAT too ("NAME: no faces"). */
adv_result adv_mesh_validate(const adv_mesh* m, const char* name);

/* Axis-aligned bounds of the positions; false for an empty mesh. */
bool adv_mesh_bounds(const adv_mesh* m, float min[3], float max[3]);

/* An axis-aligned box. Empty when min > max on any axis (adv_box3_empty() gives one that
 * any union fills). Used for bounding volumes (CSG pruning, screen bounds, scenes). */
typedef struct adv_box3 {
    float min[3], max[3];
} adv_box3;

static inline adv_box3 adv_box3_empty(void)
{
    adv_box3 b = { { 1e30f, 1e30f, 1e30f }, { -1e30f, -1e30f, -1e30f } };
    return b;
}
static inline bool adv_box3_is_empty(const adv_box3* b)
{
    return b->min[0] > b->max[0] || b->min[1] > b->max[1] || b->min[2] > b->max[2];
}
/* Closed boxes: touching boxes overlap (touching primitives must not be pruned). */
static inline bool adv_box3_overlap(const adv_box3* a, const adv_box3* b)
{
    for (int i = 0; i < 3; i++)
        if (a->min[i] > b->max[i] || b->min[i] > a->max[i])
            return false;
    return !adv_box3_is_empty(a) && !adv_box3_is_empty(b);
}
static inline adv_box3 adv_box3_union(const adv_box3* a, const adv_box3* b)
{
    adv_box3 r;
    for (int i = 0; i < 3; i++) {
        r.min[i] = a->min[i] < b->min[i] ? a->min[i] : b->min[i];
        r.max[i] = a->max[i] > b->max[i] ? a->max[i] : b->max[i];
    }
    return r;
}
static inline adv_box3 adv_box3_intersect(const adv_box3* a, const adv_box3* b)
{
    adv_box3 r;
    for (int i = 0; i < 3; i++) {
        r.min[i] = a->min[i] > b->min[i] ? a->min[i] : b->min[i];
        r.max[i] = a->max[i] < b->max[i] ? a->max[i] : b->max[i];
    }
    return r;
}

/* Length of the bounding box's diagonal (0 for an empty mesh): the "model size" that relative
 * tolerances are fractions of. */
float adv_mesh_size(const adv_mesh* m);

/* Triangles a fan triangulation of every face would give: the sum of (size - 2). */
size_t adv_mesh_triangle_count(const adv_mesh* m);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_MESH_H */
