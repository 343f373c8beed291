/* advgl_io: what the mesh formats share (see mesh_format.h): the mesh allocation under
 * adv_mesh's limits, and the fan triangulation's size check of the triangle-only writers. */
#include "io/mesh_format.h"

adv_result adv__mesh_alloc(adv_mesh* m, const char* name, uint64_t vertex_count, uint32_t attribs,
                           uint64_t face_count, uint64_t index_count,
                           const adv_allocator* allocator)
{
    *m = (adv_mesh){ 0 };
    if (vertex_count > ADV__MESH_MAX_COUNT || face_count > ADV__MESH_MAX_COUNT ||
        index_count > ADV__MESH_MAX_COUNT || vertex_count > SIZE_MAX / 16 ||
        index_count > SIZE_MAX / 4)
        return adv__fail_at(ADV_ERR_LIMIT, name, 0,
                            "%llu vertices, %llu faces and %llu indices exceed the limit of "
                            "%llu each",
                            (unsigned long long)vertex_count, (unsigned long long)face_count,
                            (unsigned long long)index_count,
                            (unsigned long long)ADV__MESH_MAX_COUNT);
    /* Not adv_mesh_init: its messages do not name the file. The same arrays, zeroed. */
    size_t v = (size_t)vertex_count;
    m->allocator = allocator;
    bool ok = true;
    float** arrays[4] = { &m->positions, &m->normals, &m->texcoords, &m->colors };
    const uint32_t bits[4] = { 0, ADV_MESH_NORMALS, ADV_MESH_TEXCOORDS, ADV_MESH_COLORS };
    const size_t widths[4] = { 3, 3, 2, 4 };
    for (int i = 0; i < 4; i++)
        if (v && (i == 0 || (attribs & bits[i])) && ok)
            ok = (*arrays[i] = adv_calloc(allocator, v, widths[i] * sizeof(float))) != NULL;
    if (ok)
        ok = (m->face_offsets = adv_calloc(allocator, (size_t)face_count + 1, sizeof(uint32_t))) !=
             NULL;
    if (ok && index_count)
        ok = (m->indices = adv_calloc(allocator, (size_t)index_count, sizeof(uint32_t))) != NULL;
    if (!ok) {
        adv_mesh_deinit(m);
        return adv__fail_at(ADV_ERR_OUT_OF_MEMORY, name, 0,
                            "out of memory for %llu vertices and %llu indices",
                            (unsigned long long)vertex_count, (unsigned long long)index_count);
    }
    m->vertex_count = v;
    m->face_count = (size_t)face_count;
    return ADV_OK;
}

adv_result adv__fan_check(const adv_mesh* m, const char* path, size_t* triangles)
{
    size_t t = adv_mesh_triangle_count(m);
    if (t > ADV__MESH_MAX_COUNT / 3)
        return adv__fail_at(ADV_ERR_LIMIT, path, 0,
                            "%zu triangles exceed the limit of %llu for this format", t,
                            (unsigned long long)(ADV__MESH_MAX_COUNT / 3));
    *triangles = t;
    return ADV_OK;
}
