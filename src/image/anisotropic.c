/* advgl_image: the course's anisotropic filtering (5.4) -- the rip-map set packed with
 * gutters, the choice of an image per polygon, and the runway scene. The filters are
 * advgl/mipmap.h's: each axis is filtered as a one-texel-thick image (a row, then a column)
 * whose other axis is a copy, so the set needs nothing from mipmap.c beyond its public API. */
#include <advgl/anisotropic.h>
#include <advgl/mosaic.h>

#include <math.h>
#include <string.h>

/* ---- layout ------------------------------------------------------------------------------ */

static uint32_t axis_size(uint32_t size, uint32_t k)
{
    uint32_t n = k < 32 ? size >> k : 0;
    return n ? n : 1;
}

static uint32_t axis_count(uint32_t size) { return adv_mip_level_count(size, 1); }

/* Where cell k of an axis starts: the sizes before it, each with its two gutter texels. */
static uint32_t axis_start(uint32_t size, uint32_t k)
{
    uint32_t start = 0;
    for (uint32_t q = 0; q < k; q++)
        start += axis_size(size, q) + 2;
    return start;
}

adv_ripmap_rect adv_ripmap_rect_of(uint32_t width, uint32_t height, uint32_t i, uint32_t j)
{
    ADV_ASSERT(width >= 1 && height >= 1);
    ADV_ASSERT(i < axis_count(width) && j < axis_count(height));
    return (adv_ripmap_rect){ .x = axis_start(width, i) + 1,
                              .y = axis_start(height, j) + 1,
                              .width = axis_size(width, i),
                              .height = axis_size(height, j) };
}

void adv_ripmap_atlas_size(uint32_t width, uint32_t height, uint32_t* atlas_width,
                           uint32_t* atlas_height)
{
    ADV_ASSERT(width >= 1 && height >= 1 && atlas_width && atlas_height);
    *atlas_width = axis_start(width, axis_count(width));
    *atlas_height = axis_start(height, axis_count(height));
}

void adv_ripmap_texture_matrix(float m[16], uint32_t width, uint32_t height, uint32_t i, uint32_t j,
                               float s0, float t0)
{
    ADV_ASSERT(m);
    adv_ripmap_rect r = adv_ripmap_rect_of(width, height, i, j);
    uint32_t aw, ah;
    adv_ripmap_atlas_size(width, height, &aw, &ah);
    float sx = (float)r.width / (float)aw, sy = (float)r.height / (float)ah;
    memset(m, 0, 16 * sizeof *m);
    m[0] = sx;
    m[5] = sy;
    m[10] = 1.0f;
    m[15] = 1.0f;
    /* s' = (x + (s - s0) * width) / aw: the translation column. */
    m[12] = (float)r.x / (float)aw - s0 * sx;
    m[13] = (float)r.y / (float)ah - t0 * sy;
}

/* ---- the set ----------------------------------------------------------------------------- */

/* A view of one row or one column of a float image: a 1-texel-thick image sharing its
 * pixels (never deinit'd). */
static adv_image row_view(const adv_image* img, uint32_t y)
{
    adv_image v = *img;
    v.height = 1;
    v.pixels = adv_image_row_u8(img, y);
    v.allocator = NULL;
    return v;
}

static adv_image column_view(const adv_image* img, uint32_t x)
{
    adv_image v = *img;
    v.width = 1;
    v.pixels = (uint8_t*)img->pixels + (size_t)x * img->channels * sizeof(float);
    v.allocator = NULL;
    return v;
}


/* rows[i] (initialised here, F32) for every i < count = src (F32) reduced along s to image
 * i's width: one 1-D mipmap chain per row gives every reduction of that row at once. */
static adv_result reduce_rows(adv_image* rows, uint32_t count, const adv_image* src,
                              const adv_mip_desc* d)
{
    adv_result r = ADV_OK;
    for (uint32_t i = 0; r == ADV_OK && i < count; i++)
        r = adv_image_init(&rows[i], axis_size(src->width, i), src->height, src->channels,
                           ADV_PIXEL_F32, d->allocator);
    for (uint32_t y = 0; r == ADV_OK && y < src->height; y++) {
        adv_image view = row_view(src, y);
        adv_mip_chain chain;
        if ((r = adv_mip_generate(&chain, &view, d)) != ADV_OK)
            break;
        for (uint32_t i = 0; i < count; i++)
            memcpy(adv_image_row_u8(&rows[i], y), chain.levels[i].pixels,
                   (size_t)rows[i].width * rows[i].channels * sizeof(float));
        adv_mip_chain_deinit(&chain);
    }
    return r;
}

/* The atlas texels of images (i, j) for every j: src (image i's rows, F32) reduced along t
 * by one 1-D chain per column, stored in the atlas's type (rounded once for U8), each image
 * framed by its gutter. */
static adv_result store_columns(adv_ripmap* rm, const adv_image* src, uint32_t i,
                                const adv_mip_desc* d)
{
    for (uint32_t x = 0; x < src->width; x++) {
        adv_image view = column_view(src, x);
        adv_mip_chain chain;
        adv_result r = adv_mip_generate(&chain, &view, d);
        if (r != ADV_OK)
            return r;
        for (uint32_t j = 0; j < rm->count_t; j++) {
            adv_ripmap_rect rect = adv_ripmap_rect_of(rm->width, rm->height, i, j);
            const adv_image* out = &chain.levels[j];
            for (uint32_t y = 0; y < rect.height; y++)
                for (uint32_t c = 0; c < rm->atlas.channels; c++)
                    adv_image_set(&rm->atlas, rect.x + x, rect.y + y, c,
                                  adv_image_get(out, 0, y, c));
        }
        adv_mip_chain_deinit(&chain);
    }
    /* the one-texel gutter: what the wrap mode reads there (the mosaic's border) */
    for (uint32_t j = 0; j < rm->count_t; j++) {
        adv_ripmap_rect rc = adv_ripmap_rect_of(rm->width, rm->height, i, j);
        adv_mosaic_fill_border(&rm->atlas, rc.x, rc.y, rc.width, rc.height, 1, d->wrap);
    }
    return ADV_OK;
}

/* src as F32 (values v / 255 for U8), from the desc's allocator. */
static adv_result to_float(adv_image* dst, const adv_image* src, const adv_allocator* a)
{
    adv_result r = adv_image_init(dst, src->width, src->height, src->channels, ADV_PIXEL_F32, a);
    for (uint32_t y = 0; r == ADV_OK && y < src->height; y++) {
        float* out = adv_image_row_f32(dst, y);
        size_t n = (size_t)src->width * src->channels;
        for (size_t k = 0; k < n; k++)
            out[k] = src->type == ADV_PIXEL_U8 ? adv_image_row_u8(src, y)[k] / 255.0f
                                               : adv_image_row_f32(src, y)[k];
    }
    return r;
}

static adv_result fill_atlas(adv_ripmap* rm, const adv_image* level0, const adv_mip_desc* d)
{
    adv_image f = { 0 }, rows[ADV_MIP_MAX_LEVELS] = { { 0 } };
    adv_result r = to_float(&f, level0, d->allocator);
    if (r == ADV_OK)
        r = reduce_rows(rows, rm->count_s, &f, d);
    for (uint32_t i = 0; r == ADV_OK && i < rm->count_s; i++)
        r = store_columns(rm, &rows[i], i, d);
    for (uint32_t i = 0; i < rm->count_s; i++)
        adv_image_deinit(&rows[i]);
    adv_image_deinit(&f);
    return r;
}

adv_result adv_ripmap_generate(adv_ripmap* rm, const adv_image* level0, const adv_mip_desc* desc)
{
    ADV_ASSERT(rm && level0 && level0->pixels && level0->width >= 1 && level0->height >= 1);
    memset(rm, 0, sizeof *rm);
    adv_mip_desc d = desc ? *desc : (adv_mip_desc){ 0 };
    if ((unsigned)d.wrap > ADV_MIP_WRAP_CLAMP) {
        adv_logf(ADV_LOG_ERROR, "ripmap: wrap %d is not REPEAT or CLAMP", (int)d.wrap);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    rm->width = level0->width;
    rm->height = level0->height;
    rm->count_s = axis_count(rm->width);
    rm->count_t = axis_count(rm->height);
    uint32_t aw, ah;
    adv_ripmap_atlas_size(rm->width, rm->height, &aw, &ah);
    adv_result r = adv_image_init(&rm->atlas, aw, ah, level0->channels, level0->type, d.allocator);
    if (r == ADV_OK)
        r = fill_atlas(rm, level0, &d);
    if (r != ADV_OK)
        adv_ripmap_deinit(rm);
    return r;
}

void adv_ripmap_deinit(adv_ripmap* rm)
{
    ADV_ASSERT(rm);
    adv_image_deinit(&rm->atlas);
    memset(rm, 0, sizeof *rm);
}

adv_result adv_ripmap_image(adv_image* dst, const adv_ripmap* rm, uint32_t i, uint32_t j)
{
    ADV_ASSERT(dst && rm && rm->atlas.pixels);
    adv_ripmap_rect rect = adv_ripmap_rect_of(rm->width, rm->height, i, j);
    const adv_image* a = &rm->atlas;
    adv_result r = adv_image_init(dst, rect.width, rect.height, a->channels, a->type, NULL);
    size_t px = a->channels * adv_pixel_type_size(a->type);
    for (uint32_t y = 0; r == ADV_OK && y < rect.height; y++)
        memcpy(adv_image_row_u8(dst, y), adv_image_row_u8(a, rect.y + y) + rect.x * px,
               rect.width * px);
    return r;
}

/* ---- choosing an image ------------------------------------------------------------------- */

/* round(log2(rho)) clamped to 0 .. count - 1; non-finite rho: count - 1. */
static uint32_t axis_choice(double rho, uint32_t count)
{
    if (!isfinite(rho))
        return count - 1;
    if (!(rho > 1.0))
        return 0;
    double k = floor(log2(rho) + 0.5);
    return k >= count - 1 ? count - 1 : (uint32_t)k;
}

adv_aniso_choice adv_aniso_choose(const double d[4], uint32_t width, uint32_t height,
                                  const adv_aniso_desc* desc)
{
    ADV_ASSERT(d && width >= 1 && height >= 1);
    double rs = width * fmax(fabs(d[0]), fabs(d[1]));
    double rt = height * fmax(fabs(d[2]), fabs(d[3]));
    /* fmax ignores a NaN: bring it back so the axis counts as unmeasurable. */
    if (isnan(d[0]) || isnan(d[1]))
        rs = NAN;
    if (isnan(d[2]) || isnan(d[3]))
        rt = NAN;
    adv_aniso_choice c = { .i = axis_choice(rs, axis_count(width)),
                           .j = axis_choice(rt, axis_count(height)),
                           .rho_s = (float)rs,
                           .rho_t = (float)rt };
    uint32_t limit = desc ? desc->max_ratio_log2 : 0;
    if (limit && c.i > c.j + limit)
        c.j = c.i - limit;
    if (limit && c.j > c.i + limit)
        c.i = c.j - limit;
    return c;
}

typedef struct window_vertex {
    double x, y; /* window position */
    double f[3]; /* s / w, t / w, 1 / w: affine over the window */
} window_vertex;

static bool project(window_vertex* out, const float* p, const float* st, const float* m,
                    const float* vp)
{
    double c[4];
    for (int r = 0; r < 4; r++)
        c[r] = (double)m[r] * p[0] + (double)m[4 + r] * p[1] + (double)m[8 + r] * p[2] +
               (double)m[12 + r];
    if (!(c[3] > 0.0))
        return false;
    double q = 1.0 / c[3];
    out->x = vp[0] + (c[0] * q + 1.0) * 0.5 * vp[2];
    out->y = vp[1] + (c[1] * q + 1.0) * 0.5 * vp[3];
    out->f[0] = st[0] * q;
    out->f[1] = st[1] * q;
    out->f[2] = q;
    return true;
}

/* Twice the signed window area of triangle (a, b, c). */
static double area2(const window_vertex* a, const window_vertex* b, const window_vertex* c)
{
    return (b->x - a->x) * (c->y - a->y) - (c->x - a->x) * (b->y - a->y);
}

/* Gradients g[k][0..1] = d f_k / dx, dy over triangle (a, b, c), area2 = det != 0. */
static void gradients(double g[3][2], const window_vertex* a, const window_vertex* b,
                      const window_vertex* c, double det)
{
    double e1x = b->x - a->x, e1y = b->y - a->y, e2x = c->x - a->x, e2y = c->y - a->y;
    for (int k = 0; k < 3; k++) {
        double d1 = b->f[k] - a->f[k], d2 = c->f[k] - a->f[k];
        g[k][0] = (d1 * e2y - d2 * e1y) / det;
        g[k][1] = (d2 * e1x - d1 * e2x) / det;
    }
}

enum { MAX_POLYGON_VERTICES = 64 };

bool adv_aniso_polygon_derivatives(double d[4], const float* positions, const float* texcoords,
                                   size_t vertex_count, const float mvp[16],
                                   const float viewport[4])
{
    ADV_ASSERT(d && positions && texcoords && mvp && viewport);
    ADV_ASSERT(vertex_count >= 3 && vertex_count <= MAX_POLYGON_VERTICES);
    memset(d, 0, 4 * sizeof *d);
    window_vertex v[MAX_POLYGON_VERTICES] = { 0 };
    double cx = 0.0, cy = 0.0;
    for (size_t k = 0; k < vertex_count; k++) {
        if (!project(&v[k], positions + 3 * k, texcoords + 2 * k, mvp, viewport))
            return false;
        cx += v[k].x / (double)vertex_count;
        cy += v[k].y / (double)vertex_count;
    }
    size_t best = 1;
    for (size_t k = 2; k + 1 < vertex_count; k++)
        if (fabs(area2(&v[0], &v[k], &v[k + 1])) > fabs(area2(&v[0], &v[best], &v[best + 1])))
            best = k;
    double det = area2(&v[0], &v[best], &v[best + 1]);
    if (!(fabs(det) > 1e-12))
        return false;
    double g[3][2], f[3];
    gradients(g, &v[0], &v[best], &v[best + 1], det);
    for (int k = 0; k < 3; k++)
        f[k] = v[0].f[k] + g[k][0] * (cx - v[0].x) + g[k][1] * (cy - v[0].y);
    /* s = f0 / f2: ds/dx = (f0_x f2 - f0 f2_x) / f2^2, and t likewise. */
    for (int a = 0; a < 2; a++)
        for (int axis = 0; axis < 2; axis++)
            d[2 * a + axis] = (g[a][axis] * f[2] - f[a] * g[2][axis]) / (f[2] * f[2]);
    return true;
}

size_t adv_aniso_choose_polygons(adv_aniso_choice* out, const float* positions,
                                 const float* texcoords, size_t polygon_count,
                                 uint32_t vertices_per_polygon, const float mvp[16],
                                 const float viewport[4], uint32_t width, uint32_t height,
                                 const adv_aniso_desc* desc)
{
    ADV_ASSERT(out || polygon_count == 0);
    size_t measured = 0, n = vertices_per_polygon;
    for (size_t p = 0; p < polygon_count; p++) {
        double d[4];
        if (adv_aniso_polygon_derivatives(d, positions + 3 * n * p, texcoords + 2 * n * p, n, mvp,
                                          viewport)) {
            out[p] = adv_aniso_choose(d, width, height, desc);
            measured++;
        } else {
            out[p] = (adv_aniso_choice){ 0 };
        }
    }
    return measured;
}

/* ---- the runway --------------------------------------------------------------------------- */

static bool in_band(double u, double lo, double hi) { return u >= lo && u < hi; }

/* The runway tile at (u, v) in [0, 1): grey level and whether it is paint. */
static float runway_value(double u, double v, uint32_t size)
{
    double texel = 1.0 / size;
    bool edge = in_band(u, 0.06, 0.10) || in_band(u, 0.90, 0.94);
    bool centre = in_band(u, 0.48, 0.52) && v < 0.5;
    /* Transverse bars (piano keys) over the first part of the tile, between the edges. */
    bool bars = v >= 0.62 && v < 0.94 && u > 0.14 && u < 0.86 && fmod(v * size, 8.0) < 4.0;
    if (edge || centre || bars)
        return 0.92f;
    /* Lengthwise grooves: one texel in four darker, or lighter. */
    uint32_t column = (uint32_t)(u / texel);
    return column % 4 == 0 ? 0.40f : column % 4 == 2 ? 0.12f : 0.22f;
}

adv_result adv_aniso_runway_texture(adv_image* img, uint32_t size)
{
    ADV_ASSERT(img && size >= 16);
    adv_result r = adv_image_init(img, size, size, 4, ADV_PIXEL_U8, NULL);
    for (uint32_t y = 0; r == ADV_OK && y < size; y++)
        for (uint32_t x = 0; x < size; x++) {
            float g = runway_value((x + 0.5) / size, (y + 0.5) / size, size);
            float warm = g > 0.9f ? 0.0f : 0.02f;
            adv_image_set(img, x, y, 0, g + warm);
            adv_image_set(img, x, y, 1, g + warm);
            adv_image_set(img, x, y, 2, g);
            adv_image_set(img, x, y, 3, 1.0f);
        }
    return r;
}

void adv_aniso_runway_quads(float* positions, float* texcoords, uint32_t segments, float half_width,
                            float segment_length, uint32_t per_repeat)
{
    ADV_ASSERT(positions && texcoords && per_repeat >= 1);
    static const float corner_u[4] = { 0, 1, 1, 0 }, corner_v[4] = { 0, 0, 1, 1 };
    for (uint32_t k = 0; k < segments; k++)
        for (int c = 0; c < 4; c++) {
            float* p = positions + 12 * (size_t)k + 3 * c;
            float* t = texcoords + 8 * (size_t)k + 2 * c;
            p[0] = (2.0f * corner_u[c] - 1.0f) * half_width;
            p[1] = 0.0f;
            p[2] = -((float)k + corner_v[c]) * segment_length;
            t[0] = corner_u[c];
            /* Whole repeats first, so that t reaches an integer exactly at a boundary. */
            uint32_t q = k + (uint32_t)corner_v[c];
            t[1] = (float)(q / per_repeat) + (float)(q % per_repeat) / (float)per_repeat;
        }
}
