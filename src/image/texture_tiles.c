/* advgl_image: a large image as tiles with one-texel borders, and each tile's texture matrix
 * (course 5.1; see advgl/texture_tiles.h). */
#include <advgl/texture_tiles.h>

#include <string.h>

adv_result adv_texture_tile_grid_init(adv_texture_tile_grid* g, uint32_t image_width,
                                      uint32_t image_height, const adv_texture_tiles_desc* desc)
{
    ADV_ASSERT(g && desc);
    memset(g, 0, sizeof *g);
    uint32_t tw = desc->tile_width, th = desc->tile_height ? desc->tile_height : desc->tile_width;
    if (image_width == 0 || image_height == 0 || tw == 0 || th == 0) {
        adv_logf(ADV_LOG_ERROR, "texture tiles: image %ux%u in tiles of %ux%u: sizes must be >= 1",
                 image_width, image_height, tw, th);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (desc->edge != ADV_TILE_EDGE_CLAMP && desc->edge != ADV_TILE_EDGE_REPEAT) {
        adv_logf(ADV_LOG_ERROR, "texture tiles: edge mode %d is neither clamp nor repeat",
                 (int)desc->edge);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    *g = (adv_texture_tile_grid){
        .image_width = image_width,
        .image_height = image_height,
        .tile_width = tw,
        .tile_height = th,
        .columns = image_width / tw + (image_width % tw != 0),
        .rows = image_height / th + (image_height % th != 0),
        .border = desc->no_border ? 0u : 1u,
        .edge = desc->edge,
    };
    return ADV_OK;
}

size_t adv_texture_tile_count(const adv_texture_tile_grid* g)
{
    ADV_ASSERT(g);
    return (size_t)g->columns * g->rows;
}

/* The image texel that tile position i (0 = the border before `first`) stands for: inside the
 * image, first - border + i; outside it, the edge texel (clamp) or the opposite one (repeat). */
static uint32_t source_index(int64_t i, uint32_t first, uint32_t border, uint32_t size,
                             adv_tile_edge edge)
{
    int64_t x = (int64_t)first - border + i;
    if (x >= 0 && x < size)
        return (uint32_t)x;
    if (edge == ADV_TILE_EDGE_REPEAT)
        return x < 0 ? size - 1 : 0; /* only one texel beyond: one period back or on */
    return x < 0 ? 0 : size - 1;
}

/* One row of the tile: the interior in one copy, the two border texels one by one. */
static void copy_row(uint8_t* dst, const uint8_t* src, const adv_texture_tile_grid* g,
                     const adv_texture_tile_span* sp, size_t texel)
{
    uint32_t w = sp->x1 - sp->x0, b = g->border;
    memcpy(dst + b * texel, src + sp->x0 * texel, w * texel);
    if (b == 0)
        return;
    uint32_t left = source_index(0, sp->x0, b, g->image_width, g->edge);
    uint32_t right = source_index(w + 1, sp->x0, b, g->image_width, g->edge);
    memcpy(dst, src + left * texel, texel);
    memcpy(dst + (w + 1) * texel, src + right * texel, texel);
}

adv_result adv_texture_tile_extract(adv_image* dst, const adv_image* src,
                                    const adv_texture_tile_grid* g, uint32_t column, uint32_t row,
                                    const adv_allocator* allocator)
{
    ADV_ASSERT(dst && src && g && src->pixels);
    memset(dst, 0, sizeof *dst);
    if (src->width != g->image_width || src->height != g->image_height) {
        adv_logf(ADV_LOG_ERROR, "texture tiles: image is %ux%u, the grid was made for %ux%u",
                 src->width, src->height, g->image_width, g->image_height);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_texture_tile_span sp = adv_texture_tile_span_of(g, column, row);
    uint32_t b = g->border, w = sp.x1 - sp.x0, h = sp.y1 - sp.y0;
    adv_result r = adv_image_init(dst, w + 2 * b, h + 2 * b, src->channels, src->type, allocator);
    if (r != ADV_OK)
        return r;
    size_t texel = src->channels * adv_pixel_type_size(src->type);
    for (uint32_t y = 0; y < h + 2 * b; y++) {
        uint32_t sy = source_index(y, sp.y0, b, g->image_height, g->edge);
        copy_row(adv_image_row_u8(dst, y), adv_image_row_u8(src, sy), g, &sp, texel);
    }
    return ADV_OK;
}

void adv_texture_tile_matrix(const adv_texture_tile_grid* g, uint32_t column, uint32_t row,
                             float m[16])
{
    ADV_ASSERT(g && m);
    adv_texture_tile_span sp = adv_texture_tile_span_of(g, column, row);
    double b = g->border;
    double tex_w = (double)(sp.x1 - sp.x0) + 2 * b, tex_h = (double)(sp.y1 - sp.y0) + 2 * b;
    memset(m, 0, 16 * sizeof *m);
    m[0] = (float)(g->image_width / tex_w);
    m[5] = (float)(g->image_height / tex_h);
    m[10] = m[15] = 1.0f;
    m[12] = (float)((b - sp.x0) / tex_w);
    m[13] = (float)((b - sp.y0) / tex_h);
}
