/* advgl_image: clipping triangles to texture tiles in (s, t) (course 5.1, Figure 24; see
 * advgl/texture_tiles.h). Texture-space geometry on plain arrays: no mesh type needed. */
#include <advgl/texture_tiles.h>

#include <string.h>

#define MAX_FLOATS   16
#define MAX_VERTICES 64

/* One side of the rectangle: keep the vertices whose coordinate `axis` (0 s, 1 t) is
 * >= value (sign +1) or <= value (sign -1). */
typedef struct clip_side {
    size_t axis;
    float value;
    float sign;
} clip_side;

static bool inside(const float* v, size_t st_offset, const clip_side* side)
{
    return side->sign * (v[st_offset + side->axis] - side->value) >= 0.0f;
}

/* True when a comes before b in a fixed order of vertices (their floats compared in turn):
 * the intersection of segment ab is always computed from the earlier endpoint, so the two
 * polygons that share the segment (either side of a tile edge, or two triangles sharing an
 * edge) get the same point bit for bit. */
static bool before(const float* a, const float* b, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (a[i] != b[i])
            return a[i] < b[i];
    return false;
}

/* The point of segment ab on the side's line, every float interpolated; its coordinate on the
 * clipping axis is set to the line's value exactly. */
static void intersect(float* out, const float* a, const float* b, size_t n, size_t st_offset,
                      const clip_side* side)
{
    if (before(b, a, n)) {
        const float* tmp = a;
        a = b;
        b = tmp;
    }
    size_t k = st_offset + side->axis;
    float f = (side->value - a[k]) / (b[k] - a[k]);
    for (size_t i = 0; i < n; i++)
        out[i] = a[i] + f * (b[i] - a[i]);
    out[k] = side->value;
}

/* Sutherland-Hodgman against one side: src[0..count) to dst, returns the new count. */
static size_t clip_against(float* dst, const float* src, size_t count, size_t n, size_t st_offset,
                           const clip_side* side)
{
    size_t out = 0;
    for (size_t i = 0; i < count; i++) {
        const float* cur = src + i * n;
        const float* next = src + ((i + 1) % count) * n;
        bool cur_in = inside(cur, st_offset, side), next_in = inside(next, st_offset, side);
        if (cur_in)
            memcpy(dst + out++ * n, cur, n * sizeof *dst);
        if (cur_in != next_in)
            intersect(dst + out++ * n, cur, next, n, st_offset, side);
    }
    return out;
}

size_t adv_st_clip_polygon(float* dst, size_t dst_capacity, const float* src, size_t src_count,
                           size_t floats_per_vertex, size_t st_offset, const adv_st_rect* rect)
{
    ADV_ASSERT(dst && src && rect);
    ADV_ASSERT(src_count <= MAX_VERTICES && floats_per_vertex <= MAX_FLOATS);
    ADV_ASSERT(st_offset + 2 <= floats_per_vertex);
    ADV_ASSERT(dst_capacity >= ADV_ST_CLIP_BOUND(src_count));
    const clip_side sides[4] = {
        { 0, rect->s0, 1.0f }, { 0, rect->s1, -1.0f }, { 1, rect->t0, 1.0f }, { 1, rect->t1, -1.0f }
    };
    /* Each side adds at most one vertex to a convex polygon. */
    float buf[2][(MAX_VERTICES + 4) * MAX_FLOATS];
    size_t n = floats_per_vertex, count = src_count;
    memcpy(buf[0], src, count * n * sizeof *src);
    int cur = 0;
    for (int k = 0; k < 4 && count > 0; k++) {
        if (isinf(sides[k].value))
            continue; /* an edge tile's outer side: nothing to cut */
        count = clip_against(buf[1 - cur], buf[cur], count, n, st_offset, &sides[k]);
        cur = 1 - cur;
    }
    if (count < 3)
        return 0;
    memcpy(dst, buf[cur], count * n * sizeof *dst);
    return count;
}

/* Vertex v of the source as [x y z s t]. */
static void gather(float* out, const float* positions, const float* texcoords, uint32_t v)
{
    memcpy(out, positions + 3 * (size_t)v, 3 * sizeof *out);
    memcpy(out + 3, texcoords + 2 * (size_t)v, 2 * sizeof *out);
}

/* Append the polygon poly[0..count) as a fan of triangles; returns the new vertex count. */
static size_t emit_fan(float* dst_positions, float* dst_texcoords, size_t at, const float* poly,
                       size_t count)
{
    for (size_t i = 1; i + 1 < count; i++) {
        const size_t corner[3] = { 0, i, i + 1 };
        for (int k = 0; k < 3; k++, at++) {
            memcpy(dst_positions + 3 * at, poly + 5 * corner[k], 3 * sizeof *dst_positions);
            memcpy(dst_texcoords + 2 * at, poly + 5 * corner[k] + 3, 2 * sizeof *dst_texcoords);
        }
    }
    return at;
}

size_t adv_texture_tile_clip_mesh(float* dst_positions, float* dst_texcoords, size_t dst_capacity,
                                  const float* positions, const float* texcoords,
                                  size_t vertex_count, const uint32_t* indices, size_t index_count,
                                  const adv_texture_tile_grid* g, uint32_t column, uint32_t row)
{
    ADV_ASSERT(dst_positions && dst_texcoords && positions && texcoords && g);
    size_t corners = indices ? index_count : vertex_count;
    ADV_ASSERT(corners % 3 == 0);
    ADV_ASSERT(dst_capacity >= ADV_TILE_CLIP_MESH_BOUND(corners / 3));
    adv_st_rect rect = adv_texture_tile_region(g, column, row);
    size_t out = 0;
    for (size_t i = 0; i < corners; i += 3) {
        float tri[3 * 5], poly[ADV_ST_CLIP_BOUND(3) * 5];
        for (size_t k = 0; k < 3; k++) {
            uint32_t v = indices ? indices[i + k] : (uint32_t)(i + k);
            ADV_ASSERT(v < vertex_count);
            gather(tri + 5 * k, positions, texcoords, v);
        }
        size_t count = adv_st_clip_polygon(poly, ADV_ST_CLIP_BOUND(3), tri, 3, 5, 3, &rect);
        out = emit_fan(dst_positions, dst_texcoords, out, poly, count);
    }
    return out;
}
