/* advgl_gl: shapes built into temporary buffers and uploaded (see advgl/shapes_gl.h). */
#include <advgl/shapes_gl.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef adv_shape_counts (*build_fn)(const adv_shape_buffers* dst, const void* desc);

static adv_shape_counts build_torus(const adv_shape_buffers* dst, const void* desc)
{
    return adv_shape_torus_build(dst, desc);
}

static adv_shape_counts build_sphere(const adv_shape_buffers* dst, const void* desc)
{
    return adv_shape_sphere_build(dst, desc);
}

/* Allocate buffers for `need`, build the shape into them and upload it. */
static adv_result upload(adv_gl_mesh* m, adv_shape_counts need, build_fn build, const void* desc,
                         const char* label)
{
    float* pos = malloc(need.vertices * 3 * sizeof(float));
    float* nrm = malloc(need.vertices * 3 * sizeof(float));
    float* uv = malloc(need.vertices * 2 * sizeof(float));
    uint32_t* idx = malloc(need.indices * sizeof(uint32_t));
    adv_result r = ADV_ERR_OUT_OF_MEMORY;
    if (pos && nrm && uv && idx) {
        adv_shape_counts n =
            build(&(adv_shape_buffers){ pos, nrm, uv, need.vertices, idx, need.indices }, desc);
        r = adv_gl_mesh_init(m, &(adv_gl_mesh_desc){ .positions = pos,
                                                     .normals = nrm,
                                                     .texcoords = uv,
                                                     .vertex_count = n.vertices,
                                                     .indices = idx,
                                                     .index_count = n.indices,
                                                     .label = label });
    } else {
        adv_logf(ADV_LOG_ERROR, "%s: out of memory for %zu vertices", label, need.vertices);
    }
    free(pos), free(nrm), free(uv), free(idx);
    return r;
}

adv_result adv_gl_mesh_init_torus(adv_gl_mesh* m, const adv_torus_desc* desc)
{
    return upload(m, adv_shape_torus_bound(desc), build_torus, desc, "torus");
}

adv_result adv_gl_mesh_init_sphere(adv_gl_mesh* m, const adv_sphere_desc* desc)
{
    return upload(m, adv_shape_sphere_bound(desc), build_sphere, desc, "sphere");
}

adv_result adv_gl_mesh_init_square(adv_gl_mesh* m, float repeat)
{
    const float pos[] = { -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0 };
    const float nrm[] = { 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1 };
    const float uv[] = { 0, 0, repeat, 0, repeat, repeat, 0, repeat };
    const uint32_t idx[] = { 0, 1, 2, 0, 2, 3 };
    return adv_gl_mesh_init(m, &(adv_gl_mesh_desc){ .positions = pos,
                                                    .normals = nrm,
                                                    .texcoords = uv,
                                                    .vertex_count = 4,
                                                    .indices = idx,
                                                    .index_count = 6,
                                                    .label = "square" });
}

/* ---- adv_mesh -> adv_gl_mesh ------------------------------------------------------------ */

static uint32_t* fan_indices(const adv_mesh* src, size_t* count)
{
    *count = 3 * adv_mesh_triangle_count(src);
    uint32_t* idx = malloc(*count * sizeof(uint32_t));
    size_t k = 0;
    for (size_t f = 0; idx && f < src->face_count; f++) {
        const uint32_t* face = adv_mesh_face(src, f);
        for (uint32_t i = 1; i + 1 < adv_mesh_face_size(src, f); i++) {
            idx[k++] = face[0];
            idx[k++] = face[i];
            idx[k++] = face[i + 1];
        }
    }
    return idx;
}

/* The facet normal of face f by Newell's method (unit, or 0 for a degenerate face). */
static void newell(const adv_mesh* m, size_t f, float out[3])
{
    const uint32_t* face = adv_mesh_face(m, f);
    uint32_t n = adv_mesh_face_size(m, f);
    double s[3] = { 0, 0, 0 };
    for (uint32_t i = 0; i < n; i++) {
        const float* a = m->positions + 3 * face[i];
        const float* b = m->positions + 3 * face[(i + 1) % n];
        s[0] += ((double)a[1] - b[1]) * ((double)a[2] + b[2]);
        s[1] += ((double)a[2] - b[2]) * ((double)a[0] + b[0]);
        s[2] += ((double)a[0] - b[0]) * ((double)a[1] + b[1]);
    }
    double len = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    for (int k = 0; k < 3; k++)
        out[k] = len > 0 ? (float)(s[k] / len) : 0.0f;
}

/* Copy vertex v of src into slot k of the expanded arrays. */
static void copy_vertex(const adv_mesh* src, uint32_t v, size_t k, float* pos, float* nrm,
                        float* uv)
{
    memcpy(pos + 3 * k, src->positions + 3 * v, 3 * sizeof(float));
    if (src->normals)
        memcpy(nrm + 3 * k, src->normals + 3 * v, 3 * sizeof(float));
    if (src->texcoords)
        memcpy(uv + 2 * k, src->texcoords + 2 * v, 2 * sizeof(float));
}

/* Every triangle its own three vertices, coloured by its face. */
static adv_result upload_coloured(adv_gl_mesh* m, const adv_mesh* src, const float* face_colors)
{
    size_t n = 3 * adv_mesh_triangle_count(src);
    float* pos = malloc(n * 3 * sizeof(float));
    float* nrm = malloc(n * 3 * sizeof(float));
    float* uv = src->texcoords ? malloc(n * 2 * sizeof(float)) : NULL;
    float* col = malloc(n * 4 * sizeof(float));
    adv_result r = ADV_ERR_OUT_OF_MEMORY;
    if (pos && nrm && col && (uv || !src->texcoords)) {
        size_t k = 0;
        for (size_t f = 0; f < src->face_count; f++) {
            const uint32_t* face = adv_mesh_face(src, f);
            float facet[3];
            newell(src, f, facet);
            for (uint32_t i = 1; i + 1 < adv_mesh_face_size(src, f); i++) {
                const uint32_t tri[3] = { face[0], face[i], face[i + 1] };
                for (int c = 0; c < 3; c++, k++) {
                    copy_vertex(src, tri[c], k, pos, nrm, uv);
                    if (!src->normals)
                        memcpy(nrm + 3 * k, facet, sizeof facet);
                    memcpy(col + 4 * k, face_colors + 4 * f, 4 * sizeof(float));
                }
            }
        }
        r = adv_gl_mesh_init(m, &(adv_gl_mesh_desc){ .positions = pos,
                                                     .normals = nrm,
                                                     .texcoords = uv,
                                                     .colors = col,
                                                     .vertex_count = n,
                                                     .label = "mesh" });
    }
    free(pos), free(nrm), free(uv), free(col);
    return r;
}

adv_result adv_gl_mesh_init_from_mesh(adv_gl_mesh* m, const adv_mesh* src, const float* face_colors)
{
    ADV_ASSERT(m && src);
    if (adv_mesh_validate(src, "mesh to draw") != ADV_OK)
        return ADV_ERR_INVALID_ARGUMENT;
    if (face_colors)
        return upload_coloured(m, src, face_colors);
    size_t count;
    uint32_t* idx = fan_indices(src, &count);
    if (!idx)
        return ADV_ERR_OUT_OF_MEMORY;
    adv_result r = adv_gl_mesh_init(m, &(adv_gl_mesh_desc){ .positions = src->positions,
                                                            .normals = src->normals,
                                                            .texcoords = src->texcoords,
                                                            .colors = src->colors,
                                                            .vertex_count = src->vertex_count,
                                                            .indices = idx,
                                                            .index_count = count,
                                                            .label = "mesh" });
    free(idx);
    return r;
}
