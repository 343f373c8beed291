/* advgl_image: the toroidal window of texture roaming (see advgl/texture_roam.h). */
#include <advgl/texture_roam.h>

#include <math.h>
#include <string.h>

/* a mod m rounding down (m >= 1), for negative a too. */
static uint32_t floor_mod(int64_t a, uint32_t m)
{
    int64_t r = a % (int64_t)m;
    return (uint32_t)(r < 0 ? r + (int64_t)m : r);
}

static uint64_t abs64(int64_t v) { return v < 0 ? (uint64_t)0 - (uint64_t)v : (uint64_t)v; }

static bool is_jump(const adv_roam_window* w, int64_t x, int64_t y)
{
    return !w->loaded || abs64(x - w->x) >= w->width || abs64(y - w->y) >= w->height;
}

/* Cut a strip at the wrap: up to two spans in x times up to two in y. */
static void cut_strip(adv_roam_strip* s, const adv_roam_window* w)
{
    uint32_t tx = floor_mod(s->x, w->width), ty = floor_mod(s->y, w->height);
    uint32_t xs[2][3], ys[2][3]; /* per span: strip offset, texture offset, length */
    uint32_t nx = 0, ny = 0;
    uint32_t first_w = s->width < w->width - tx ? s->width : w->width - tx;
    uint32_t first_h = s->height < w->height - ty ? s->height : w->height - ty;
    xs[nx][0] = 0, xs[nx][1] = tx, xs[nx][2] = first_w, nx++;
    if (first_w < s->width)
        xs[nx][0] = first_w, xs[nx][1] = 0, xs[nx][2] = s->width - first_w, nx++;
    ys[ny][0] = 0, ys[ny][1] = ty, ys[ny][2] = first_h, ny++;
    if (first_h < s->height)
        ys[ny][0] = first_h, ys[ny][1] = 0, ys[ny][2] = s->height - first_h, ny++;
    s->piece_count = 0;
    for (uint32_t j = 0; j < ny; j++)
        for (uint32_t i = 0; i < nx; i++)
            s->pieces[s->piece_count++] = (adv_roam_piece){ .strip_x = xs[i][0],
                                                            .strip_y = ys[j][0],
                                                            .tex_x = xs[i][1],
                                                            .tex_y = ys[j][1],
                                                            .width = xs[i][2],
                                                            .height = ys[j][2] };
}

static void add_strip(adv_roam_update* u, const adv_roam_window* w, adv_roam_strip_kind kind,
                      int64_t x, int64_t y, uint64_t width, uint64_t height)
{
    adv_roam_strip* s = &u->strips[u->strip_count++];
    *s = (adv_roam_strip){
        .kind = kind, .x = x, .y = y, .width = (uint32_t)width, .height = (uint32_t)height
    };
    cut_strip(s, w);
    u->texels += width * height;
}

void adv_roam_update_compute(adv_roam_update* u, const adv_roam_window* w, int64_t x, int64_t y)
{
    ADV_ASSERT(u && w && w->width >= 1 && w->height >= 1);
    *u = (adv_roam_update){ 0 };
    if (is_jump(w, x, y)) {
        add_strip(u, w, ADV_ROAM_STRIP_WINDOW, x, y, w->width, w->height);
        return;
    }
    int64_t dx = x - w->x, dy = y - w->y;
    uint64_t adx = abs64(dx), ady = abs64(dy);
    /* The new columns over the whole new height. */
    if (dx != 0)
        add_strip(u, w, ADV_ROAM_STRIP_COLUMNS, dx > 0 ? w->x + w->width : x, y, adx, w->height);
    /* The new rows over the columns both windows share (the column strip has the rest). */
    if (dy != 0)
        add_strip(u, w, ADV_ROAM_STRIP_ROWS, dx > 0 ? x : w->x, dy > 0 ? w->y + w->height : y,
                  w->width - adx, ady);
}

uint64_t adv_roam_exposed_area(const adv_roam_window* w, int64_t x, int64_t y)
{
    ADV_ASSERT(w && w->width >= 1 && w->height >= 1);
    if (is_jump(w, x, y))
        return (uint64_t)w->width * w->height;
    uint64_t adx = abs64(x - w->x), ady = abs64(y - w->y);
    return adx * w->height + ady * (w->width - adx);
}

void adv_roam_texel_of(const adv_roam_window* w, int64_t ix, int64_t iy, uint32_t* tx, uint32_t* ty)
{
    ADV_ASSERT(w && tx && ty && w->width >= 1 && w->height >= 1);
    *tx = floor_mod(ix, w->width);
    *ty = floor_mod(iy, w->height);
}

void adv_roam_texture_matrix(const adv_roam_window* w, double x, double y, double width,
                             double height, float m[16])
{
    ADV_ASSERT(w && m && w->width >= 1 && w->height >= 1);
    double sx = fmod(x, w->width), sy = fmod(y, w->height);
    memset(m, 0, 16 * sizeof *m);
    m[0] = (float)(width / w->width);
    m[5] = (float)(height / w->height);
    m[10] = m[15] = 1;
    m[12] = (float)((sx < 0 ? sx + w->width : sx) / w->width);
    m[13] = (float)((sy < 0 ? sy + w->height : sy) / w->height);
}
