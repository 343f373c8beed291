/* advgl_geom: image tiling (course 4.4), see advgl/tiling.h. */
#include <advgl/tiling.h>

#include <advgl/matrix_stack.h>

static uint32_t min_u32(uint32_t a, uint32_t b) { return a < b ? a : b; }

static uint32_t tiles_across(uint32_t image, uint32_t tile)
{
    return (uint32_t)(((uint64_t)image + tile - 1) / tile);
}

void adv_tile_grid_init(adv_tile_grid* g, uint32_t image_width, uint32_t image_height,
                        uint32_t tile_width, uint32_t tile_height)
{
    ADV_ASSERT(g && image_width > 0 && image_height > 0 && tile_width > 0 && tile_height > 0);
    g->image_width = image_width;
    g->image_height = image_height;
    g->tile_width = min_u32(tile_width, image_width);
    g->tile_height = min_u32(tile_height, image_height);
    g->columns = tiles_across(image_width, g->tile_width);
    g->rows = tiles_across(image_height, g->tile_height);
}

uint64_t adv_tile_grid_count(const adv_tile_grid* g)
{
    ADV_ASSERT(g);
    return (uint64_t)g->columns * g->rows;
}

adv_tile_rect adv_tile_grid_tile(const adv_tile_grid* g, uint32_t column, uint32_t row)
{
    ADV_ASSERT(g && column < g->columns && row < g->rows);
    /* The course's guard: edges are integer multiples, never running sums. */
    uint64_t x = (uint64_t)column * g->tile_width, y = (uint64_t)row * g->tile_height;
    return (adv_tile_rect){ .x = (int64_t)x,
                            .y = (int64_t)y,
                            .width = min_u32(g->tile_width, (uint32_t)(g->image_width - x)),
                            .height = min_u32(g->tile_height, (uint32_t)(g->image_height - y)) };
}

adv_tile_rect adv_tile_expand(adv_tile_rect r, uint32_t margin)
{
    return (adv_tile_rect){ .x = r.x - margin,
                            .y = r.y - margin,
                            .width = r.width + 2 * margin,
                            .height = r.height + 2 * margin };
}

/* The full range [lo, hi] at pixel edge e of n: one expression of the integer e, so tiles
 * that share an edge compute the same bits, and e = n gives hi exactly. */
static double edge(double lo, double hi, int64_t e, uint32_t n)
{
    if (e == 0)
        return lo;
    if (e == (int64_t)n)
        return hi;
    return lo + (hi - lo) * ((double)e / (double)n);
}

void adv_tile_frustum_split(adv_tile_frustum* dst, const adv_tile_frustum* full,
                            uint32_t image_width, uint32_t image_height, adv_tile_rect window)
{
    ADV_ASSERT(dst && full && image_width > 0 && image_height > 0);
    ADV_ASSERT(window.width > 0 && window.height > 0);
    adv_tile_frustum f = *full;
    f.left = edge(full->left, full->right, window.x, image_width);
    f.right = edge(full->left, full->right, window.x + window.width, image_width);
    f.bottom = edge(full->bottom, full->top, window.y, image_height);
    f.top = edge(full->bottom, full->top, window.y + window.height, image_height);
    *dst = f;
}

void adv_tile_frustum_matrix(mat4 dst, const adv_tile_frustum* f)
{
    ADV_ASSERT(dst && f);
    if (f->orthographic)
        adv_matrix_ortho(dst, f->left, f->right, f->bottom, f->top, f->znear, f->zfar);
    else
        adv_matrix_frustum(dst, f->left, f->right, f->bottom, f->top, f->znear, f->zfar);
}

/* x' = s x + t for window's part of [-1, 1] along one axis of n pixels. */
static void ndc_axis(uint32_t n, int64_t x, uint32_t w, double* s, double* t)
{
    *s = (double)n / (double)w;
    *t = ((double)n - 2.0 * (double)x - (double)w) / (double)w;
}

void adv_tile_ndc_matrix(mat4 dst, uint32_t image_width, uint32_t image_height,
                         adv_tile_rect window)
{
    ADV_ASSERT(dst && image_width > 0 && image_height > 0);
    ADV_ASSERT(window.width > 0 && window.height > 0);
    double sx, tx, sy, ty;
    ndc_axis(image_width, window.x, window.width, &sx, &tx);
    ndc_axis(image_height, window.y, window.height, &sy, &ty);
    adv_matrix_identity(dst);
    dst[0][0] = (float)sx;
    dst[1][1] = (float)sy;
    dst[3][0] = (float)tx;
    dst[3][1] = (float)ty;
}

void adv_tile_projection(mat4 dst, mat4 full_projection, uint32_t image_width,
                         uint32_t image_height, adv_tile_rect window)
{
    ADV_ASSERT(dst && full_projection && image_width > 0 && image_height > 0);
    ADV_ASSERT(window.width > 0 && window.height > 0);
    double sx, tx, sy, ty;
    ndc_axis(image_width, window.x, window.width, &sx, &tx);
    ndc_axis(image_height, window.y, window.height, &sy, &ty);
    /* M * P with M = [sx 0 0 tx; 0 sy 0 ty; 0 0 1 0; 0 0 0 1]: rows x and y of P become
     * s * row + t * (row w); rows z and w stay. Column-major: m[column][row]. */
    for (int c = 0; c < 4; c++) {
        double w = full_projection[c][3];
        double x = sx * full_projection[c][0] + tx * w;
        double y = sy * full_projection[c][1] + ty * w;
        dst[c][0] = (float)x;
        dst[c][1] = (float)y;
        dst[c][2] = full_projection[c][2];
        dst[c][3] = full_projection[c][3];
    }
}
