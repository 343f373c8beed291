/* advgl_gl: tiled rendering into bands of rows (course 4.4), see advgl/tiling_gl.h. */
#include "internal.h"

#include <advgl/tiling_gl.h>

#include <string.h>

#define DEFAULT_MAX_BAND_BYTES ((size_t)64 << 20)
/* A software rasteriser keeps the target in main memory (colour + depth-stencil: 8 bytes a
 * pixel, and adv_csg_draw adds a scratch depth buffer): at most 1 Mpixel, 1024 wide;
 * measured (bench_tile, 20000^2 on llvmpipe) faster and smaller than 2048 x 2048. */
#define DEFAULT_MAX_TILE_SIDE   1024u
#define DEFAULT_MAX_TILE_PIXELS (1u << 20)

/* Everything one render holds. */
typedef struct tile_run {
    const adv_tile_render_desc* desc;
    adv_tile_grid grid;
    adv_target target;
    adv_image band; /* W x tile_height RGBA8; a row of tiles of height h uses its top h rows */
    mat4 full;      /* ADV_TILE_NDC: the full projection */
    uint64_t done;
} tile_run;

static int largest_target(void)
{
    adv_gl_limits l;
    adv_gl_limits_query(&l);
    int m = l.max_renderbuffer_size;
    m = l.max_texture_size < m ? l.max_texture_size : m;
    m = l.max_viewport[0] < m ? l.max_viewport[0] : m;
    return l.max_viewport[1] < m ? l.max_viewport[1] : m;
}

static uint32_t min_u32(uint32_t a, uint32_t b) { return a < b ? a : b; }

adv_result adv_tile_default_size(const adv_tile_render_desc* desc, uint32_t* w, uint32_t* h)
{
    ADV_ASSERT(desc && w && h && desc->width > 0 && desc->height > 0);
    int64_t room = (int64_t)largest_target() - 2 * (int64_t)desc->margin;
    if (room < 1) {
        adv_logf(ADV_LOG_ERROR,
                 "tiles: a margin of %u pixels leaves no room in a %d pixel render target",
                 desc->margin, largest_target());
        return ADV_ERR_INVALID_ARGUMENT;
    }
    size_t budget = desc->max_band_bytes ? desc->max_band_bytes : DEFAULT_MAX_BAND_BYTES;
    uint64_t rows = budget / ((uint64_t)desc->width * 4u);
    uint32_t band_rows = rows < 1 ? 1u : rows > UINT32_MAX ? UINT32_MAX : (uint32_t)rows;
    uint32_t side = min_u32((uint32_t)room, DEFAULT_MAX_TILE_SIDE);
    *w = min_u32(desc->width, side);
    uint32_t by_area = DEFAULT_MAX_TILE_PIXELS / *w;
    *h = min_u32(min_u32(desc->height, (uint32_t)room), min_u32(band_rows, by_area));
    return ADV_OK;
}

static adv_result check_desc(const adv_tile_render_desc* d)
{
    ADV_ASSERT(d && d->width > 0 && d->height > 0 && d->draw && d->band);
    if (d->method == ADV_TILE_FRUSTUM ? !d->frustum : !d->projection) {
        adv_logf(ADV_LOG_ERROR, "adv_tile_render: method %s needs desc->%s",
                 d->method == ADV_TILE_FRUSTUM ? "ADV_TILE_FRUSTUM" : "ADV_TILE_NDC",
                 d->method == ADV_TILE_FRUSTUM ? "frustum" : "projection");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return ADV_OK;
}

/* Grid, target (tile + margins) and band. */
static adv_result run_init(tile_run* run, const adv_tile_render_desc* d)
{
    run->desc = d;
    uint32_t tw = d->tile_width, th = d->tile_height;
    if (!tw || !th) {
        uint32_t dw, dh;
        adv_result r = adv_tile_default_size(d, &dw, &dh);
        if (r != ADV_OK)
            return r;
        tw = tw ? tw : dw;
        th = th ? th : dh;
    }
    adv_tile_grid_init(&run->grid, d->width, d->height, tw, th);
    int64_t tw_m = (int64_t)run->grid.tile_width + 2 * (int64_t)d->margin;
    int64_t th_m = (int64_t)run->grid.tile_height + 2 * (int64_t)d->margin;
    int limit = largest_target();
    if (tw_m > limit || th_m > limit) {
        adv_logf(
            ADV_LOG_ERROR,
            "tiles: %ux%u with a margin of %u need a %lldx%lld render target; the largest is %dx%d",
            run->grid.tile_width, run->grid.tile_height, d->margin, (long long)tw_m,
            (long long)th_m, limit, limit);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (d->projection)
        memcpy(run->full, d->projection, sizeof run->full);
    adv_result r = adv_target_init(&run->target,
                                   &(adv_target_desc){ .width = (int)tw_m, .height = (int)th_m });
    if (r != ADV_OK)
        return r;
    return adv_image_init(&run->band, d->width, run->grid.tile_height, 4, ADV_PIXEL_U8, NULL);
}

static void run_deinit(tile_run* run)
{
    adv_image_deinit(&run->band);
    adv_target_deinit(&run->target);
}

/* The window's projection by the chosen method. */
static void window_projection(tile_run* run, adv_tile_rect window, float out[16])
{
    const adv_tile_render_desc* d = run->desc;
    mat4 m;
    if (d->method == ADV_TILE_FRUSTUM) {
        adv_tile_frustum f;
        adv_tile_frustum_split(&f, d->frustum, d->width, d->height, window);
        adv_tile_frustum_matrix(m, &f);
    } else {
        adv_tile_projection(m, run->full, d->width, d->height, window);
    }
    memcpy(out, m, sizeof m);
}

/* Clear, set the viewport to the window and the scissor to the tile, and draw. */
static adv_result draw_tile(tile_run* run, adv_tile_view* v)
{
    const float* c = run->desc->clear_color;
    uint32_t margin = run->desc->margin;
    adv_target_bind(&run->target);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(c[0], c[1], c[2], c[3]);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glViewport(v->viewport[0], v->viewport[1], v->viewport[2], v->viewport[3]);
    glEnable(GL_SCISSOR_TEST);
    glScissor((GLint)margin, (GLint)margin, (GLsizei)v->tile.width, (GLsizei)v->tile.height);
    adv_result r = run->desc->draw(run->desc->draw_user, v);
    glDisable(GL_SCISSOR_TEST);
    return r;
}

/* Read the tile (inside its margin) and copy it into its columns of the band. */
static adv_result read_tile(tile_run* run, const adv_tile_view* v)
{
    adv_image px;
    int m = (int)run->desc->margin;
    adv_result r = adv_gl_read_pixels(&px, run->target.fbo, m, m, (int)v->tile.width,
                                      (int)v->tile.height, ADV_PIXEL_U8);
    if (r != ADV_OK)
        return r;
    /* Every tile of a row has the row's height, so readback row k is band row k. */
    size_t bytes = (size_t)v->tile.width * 4u;
    uint8_t* dst = (uint8_t*)run->band.pixels + (size_t)v->tile.x * 4u;
    for (uint32_t k = 0; k < v->tile.height; k++)
        memcpy(dst + k * run->band.stride, (const uint8_t*)px.pixels + k * px.stride, bytes);
    adv_image_deinit(&px);
    return ADV_OK;
}

static adv_result render_tile(tile_run* run, uint32_t column, uint32_t row)
{
    adv_tile_view v = { .tile = adv_tile_grid_tile(&run->grid, column, row),
                        .index = run->done,
                        .count = adv_tile_grid_count(&run->grid) };
    v.window = adv_tile_expand(v.tile, run->desc->margin);
    v.viewport[2] = (int)v.window.width;
    v.viewport[3] = (int)v.window.height;
    window_projection(run, v.window, v.proj);
    adv_result r = draw_tile(run, &v);
    if (r == ADV_OK)
        r = read_tile(run, &v);
    run->done++;
    if (r == ADV_OK && run->desc->progress)
        run->desc->progress(run->desc->progress_user, run->done, v.count);
    return r;
}

/* One row of tiles, then its band out. */
static adv_result render_row(tile_run* run, uint32_t row)
{
    for (uint32_t c = 0; c < run->grid.columns; c++) {
        adv_result r = render_tile(run, c, row);
        if (r != ADV_OK)
            return r;
    }
    adv_image band = run->band;
    band.height = adv_tile_grid_tile(&run->grid, 0, row).height;
    return run->desc->band(run->desc->band_user, &band);
}

adv_result adv_tile_render(const adv_tile_render_desc* desc)
{
    adv_result r = check_desc(desc);
    if (r != ADV_OK)
        return r;
    adv__gl_state saved;
    adv__gl_state_save(&saved);
    tile_run run = { 0 };
    r = run_init(&run, desc);
    /* Rows from the top: the band order of an image stored top row first. */
    for (uint32_t row = run.grid.rows; r == ADV_OK && row-- > 0;)
        r = render_row(&run, row);
    run_deinit(&run);
    adv__gl_state_restore(&saved);
    return r;
}
