/* advgl_geom: the indexed polygon mesh (see advgl/mesh.h). */
#include <advgl/mesh.h>

#include <math.h>
#include <string.h>

#define MAX_COUNT ((size_t)UINT32_MAX - 1)

static void* alloc_array(const adv_allocator* a, size_t count, size_t elem, bool* ok)
{
    if (count == 0 || !*ok)
        return NULL;
    void* p = adv_calloc(a, count, elem);
    *ok = p != NULL;
    return p;
}

adv_result adv_mesh_init(adv_mesh* m, size_t vertex_count, uint32_t attribs, size_t face_count,
                         size_t index_count, const adv_allocator* allocator)
{
    ADV_ASSERT(m);
    *m = (adv_mesh){ .allocator = allocator };
    if (vertex_count > MAX_COUNT || face_count > MAX_COUNT || index_count > MAX_COUNT) {
        adv_logf(ADV_LOG_ERROR,
                 "mesh of %zu vertices, %zu faces and %zu indices exceeds the "
                 "limit of %zu each",
                 vertex_count, face_count, index_count, MAX_COUNT);
        return ADV_ERR_LIMIT;
    }
    bool ok = true;
    m->positions = alloc_array(allocator, vertex_count, 3 * sizeof(float), &ok);
    if (attribs & ADV_MESH_NORMALS)
        m->normals = alloc_array(allocator, vertex_count, 3 * sizeof(float), &ok);
    if (attribs & ADV_MESH_TEXCOORDS)
        m->texcoords = alloc_array(allocator, vertex_count, 2 * sizeof(float), &ok);
    if (attribs & ADV_MESH_COLORS)
        m->colors = alloc_array(allocator, vertex_count, 4 * sizeof(float), &ok);
    m->face_offsets = alloc_array(allocator, face_count + 1, sizeof(uint32_t), &ok);
    m->indices = alloc_array(allocator, index_count, sizeof(uint32_t), &ok);
    if (!ok) {
        adv_logf(ADV_LOG_ERROR, "out of memory for a mesh of %zu vertices and %zu indices",
                 vertex_count, index_count);
        adv_mesh_deinit(m);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    m->vertex_count = vertex_count;
    m->face_count = face_count;
    return ADV_OK;
}

void adv_mesh_deinit(adv_mesh* m)
{
    if (!m)
        return;
    const adv_allocator* a = m->allocator;
    adv_free(a, m->positions);
    adv_free(a, m->normals);
    adv_free(a, m->texcoords);
    adv_free(a, m->colors);
    adv_free(a, m->face_offsets);
    adv_free(a, m->indices);
    *m = (adv_mesh){ 0 };
}

void adv_mesh_set_uniform_faces(adv_mesh* m, uint32_t n)
{
    ADV_ASSERT(m && m->face_offsets && n >= 3);
    for (size_t f = 0; f <= m->face_count; f++)
        m->face_offsets[f] = (uint32_t)(f * n);
}

uint32_t adv_mesh_attribs_of(const adv_mesh* m)
{
    return (m->normals ? ADV_MESH_NORMALS : 0u) | (m->texcoords ? ADV_MESH_TEXCOORDS : 0u) |
           (m->colors ? ADV_MESH_COLORS : 0u);
}

void adv_mesh_copy_vertices(adv_mesh* dst, const adv_mesh* src, size_t count)
{
    ADV_ASSERT(dst && src && count <= dst->vertex_count && count <= src->vertex_count);
    if (count == 0)
        return;
    memcpy(dst->positions, src->positions, count * 3 * sizeof(float));
    if (src->normals && dst->normals)
        memcpy(dst->normals, src->normals, count * 3 * sizeof(float));
    if (src->texcoords && dst->texcoords)
        memcpy(dst->texcoords, src->texcoords, count * 2 * sizeof(float));
    if (src->colors && dst->colors)
        memcpy(dst->colors, src->colors, count * 4 * sizeof(float));
}

adv_result adv_mesh_copy(adv_mesh* dst, const adv_mesh* src, const adv_allocator* allocator)
{
    ADV_ASSERT(dst && src && dst != src);
    size_t n_idx = src->face_offsets ? src->face_offsets[src->face_count] : 0;
    adv_result r = adv_mesh_init(dst, src->vertex_count, adv_mesh_attribs_of(src), src->face_count,
                                 n_idx, allocator);
    if (r != ADV_OK)
        return r;
    adv_mesh_copy_vertices(dst, src, src->vertex_count);
    if (src->face_offsets)
        memcpy(dst->face_offsets, src->face_offsets, (src->face_count + 1) * sizeof(uint32_t));
    if (n_idx)
        memcpy(dst->indices, src->indices, n_idx * sizeof(uint32_t));
    return ADV_OK;
}

/* The first non-finite value among count floats, or -1. */
static long first_non_finite(const float* v, size_t count)
{
    for (size_t i = 0; v && i < count; i++)
        if (!isfinite(v[i]))
            return (long)i;
    return -1;
}

static adv_result check_attributes(const adv_mesh* m, const char* name)
{
    static const char* const what[] = { "position", "normal", "texture coordinate", "colour" };
    const float* arrays[] = { m->positions, m->normals, m->texcoords, m->colors };
    const size_t widths[] = { 3, 3, 2, 4 };
    for (int a = 0; a < 4; a++) {
        long i = first_non_finite(arrays[a], m->vertex_count * widths[a]);
        if (i >= 0) {
            adv_logf(ADV_LOG_ERROR, "%s: vertex %ld has a %s that is not finite (%g)", name,
                     i / (long)widths[a], what[a], (double)arrays[a][i]);
            return ADV_ERR_FORMAT;
        }
    }
    return ADV_OK;
}

adv_result adv_mesh_validate(const adv_mesh* m, const char* name)
{
    ADV_ASSERT(m);
    name = name ? name : "mesh";
    if (m->vertex_count == 0 || !m->positions) {
        adv_logf(ADV_LOG_ERROR, "%s: no vertices", name);
        return ADV_ERR_FORMAT;
    }
    if (m->face_count == 0 || !m->face_offsets || !m->indices) {
        adv_logf(ADV_LOG_ERROR, "%s: no faces", name);
        return ADV_ERR_FORMAT;
    }
    if (m->face_offsets[0] != 0) {
        adv_logf(ADV_LOG_ERROR, "%s: the first face starts at index %u, not 0", name,
                 (unsigned)m->face_offsets[0]);
        return ADV_ERR_FORMAT;
    }
    for (size_t f = 0; f < m->face_count; f++) {
        uint32_t begin = m->face_offsets[f], end = m->face_offsets[f + 1];
        if (end < begin || end - begin < 3) {
            adv_logf(ADV_LOG_ERROR, "%s: face %zu has %ld vertices; a face needs at least 3", name,
                     f, (long)end - (long)begin);
            return ADV_ERR_FORMAT;
        }
        for (uint32_t k = begin; k < end; k++)
            if (m->indices[k] >= m->vertex_count) {
                adv_logf(ADV_LOG_ERROR, "%s: face %zu index %u is %u, but there are %zu vertices",
                         name, f, (unsigned)(k - begin), (unsigned)m->indices[k], m->vertex_count);
                return ADV_ERR_FORMAT;
            }
    }
    return check_attributes(m, name);
}

bool adv_mesh_bounds(const adv_mesh* m, float min[3], float max[3])
{
    ADV_ASSERT(m && min && max);
    if (m->vertex_count == 0)
        return false;
    for (int k = 0; k < 3; k++)
        min[k] = max[k] = m->positions[k];
    for (size_t v = 1; v < m->vertex_count; v++)
        for (int k = 0; k < 3; k++) {
            float p = m->positions[3 * v + k];
            min[k] = p < min[k] ? p : min[k];
            max[k] = p > max[k] ? p : max[k];
        }
    return true;
}

float adv_mesh_size(const adv_mesh* m)
{
    float lo[3], hi[3];
    if (!adv_mesh_bounds(m, lo, hi))
        return 0.0f;
    double d[3] = { (double)hi[0] - lo[0], (double)hi[1] - lo[1], (double)hi[2] - lo[2] };
    return (float)sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

size_t adv_mesh_triangle_count(const adv_mesh* m)
{
    size_t n = 0;
    for (size_t f = 0; f < m->face_count; f++)
        n += adv_mesh_face_size(m, f) - 2;
    return n;
}
