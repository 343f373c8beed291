/* Premultiplied alpha, colour dilation and the procedural tree cut-out (advgl/alpha_trim.h). */
#include <advgl/alpha_trim.h>
#include <advgl/composite.h>
#include <advgl/distance_field.h>
#include <advgl/noise.h>

#include <math.h>
#include <stdint.h>

static bool has_alpha(const adv_image* img, const char* fn)
{
    if (img->channels == 2 || img->channels == 4)
        return true;
    adv_logf(ADV_LOG_ERROR, "%s: the image has %u channels; it needs alpha (2 or 4)", fn,
             img->channels);
    return false;
}

adv_result adv_alpha_premultiply(adv_image* img)
{
    ADV_ASSERT(img && img->pixels);
    if (!has_alpha(img, "adv_alpha_premultiply"))
        return ADV_ERR_INVALID_ARGUMENT;
    adv_image_premultiply(img); /* composite.h's, for grey + alpha too */
    return ADV_OK;
}

adv_result adv_alpha_dilate(adv_image* img, const adv_alpha_dilate_desc* desc)
{
    ADV_ASSERT(img && img->pixels);
    if (!has_alpha(img, "adv_alpha_dilate"))
        return ADV_ERR_INVALID_ARGUMENT;
    adv_alpha_dilate_desc d = desc ? *desc : (adv_alpha_dilate_desc){ 0 };
    uint32_t w = img->width, h = img->height, a = img->channels - 1;
    size_t n = (size_t)w * h;
    uint8_t* solid = adv_alloc(d.allocator, n);
    float* dist = adv_calloc(d.allocator, n, sizeof *dist);
    uint32_t* nearest = adv_calloc(d.allocator, n, sizeof *nearest);
    adv_result r = ADV_ERR_OUT_OF_MEMORY;
    if (solid && dist && nearest) {
        for (uint32_t y = 0; y < h; y++)
            for (uint32_t x = 0; x < w; x++)
                solid[(size_t)y * w + x] = adv_image_get(img, x, y, a) > d.threshold;
        r = adv_distance_transform(dist, nearest, solid, w, h, d.allocator);
    } else {
        adv_logf(ADV_LOG_ERROR, "adv_alpha_dilate: out of memory for %ux%u", w, h);
    }
    if (r == ADV_OK)
        for (size_t i = 0; i < n; i++) {
            if (solid[i] || nearest[i] == UINT32_MAX)
                continue;
            uint32_t sx = nearest[i] % w, sy = nearest[i] / w;
            for (uint32_t c = 0; c < a; c++)
                adv_image_set(img, (uint32_t)(i % w), (uint32_t)(i / w), c,
                              adv_image_get(img, sx, sy, c));
        }
    adv_free(d.allocator, solid);
    adv_free(d.allocator, dist);
    adv_free(d.allocator, nearest);
    return r;
}

/* ---- the procedural tree ----------------------------------------------------------------- */

enum { CLUSTERS = 34, BRANCHES = 6 };

typedef struct tree {
    double cx[CLUSTERS], cy[CLUSTERS], cr[CLUSTERS];
    double bx0[BRANCHES], by0[BRANCHES], bx1[BRANCHES], by1[BRANCHES];
    double crown_box[4]; /* u0, v0, u1, v1: what the clusters can reach */
    uint32_t seed;
} tree;

static uint32_t next(uint32_t* s)
{
    *s = *s * 1664525u + 1013904223u;
    return *s >> 8;
}
static double uniform(uint32_t* s) { return (double)next(s) / 16777216.0; }

/* The trunk's centre line and half width at height v (0 at the foot). */
static double trunk_center(double v) { return 0.5 + 0.012 * sin(v * 9.0); }
static double trunk_half_width(double v)
{
    return 0.045 - 0.03 * fmin(v / 0.7, 1.0) + 0.035 * exp(-v * 28.0);
}

static void tree_layout(tree* t, uint32_t seed)
{
    uint32_t s = seed * 2654435761u + 12345u;
    t->seed = seed;
    /* branches from the trunk up and out into the crown */
    for (int i = 0; i < BRANCHES; i++) {
        double side = i % 2 ? 1.0 : -1.0, v0 = 0.36 + 0.06 * i + 0.03 * uniform(&s);
        t->bx0[i] = trunk_center(v0), t->by0[i] = v0;
        t->bx1[i] = 0.5 + side * (0.12 + 0.12 * uniform(&s));
        t->by1[i] = v0 + 0.10 + 0.10 * uniform(&s);
    }
    /* leaf clusters: one on each branch's tip, the rest in an egg-shaped crown (wider below
     * its middle) */
    for (int i = 0; i < CLUSTERS; i++) {
        double ang = uniform(&s) * 6.283185307179586, rad = 0.85 * sqrt(uniform(&s));
        double ry = 0.27, rx = 0.31 - 0.05 * sin(ang);
        t->cx[i] = 0.5 + rx * rad * cos(ang);
        t->cy[i] = 0.66 + ry * rad * sin(ang);
        t->cr[i] = 0.06 + 0.04 * uniform(&s);
        if (i < BRANCHES)
            t->cx[i] = t->bx1[i], t->cy[i] = t->by1[i];
    }
    t->crown_box[0] = t->crown_box[1] = 1.0, t->crown_box[2] = t->crown_box[3] = 0.0;
    for (int i = 0; i < CLUSTERS; i++) {
        double reach = 1.35 * t->cr[i];
        t->crown_box[0] = fmin(t->crown_box[0], t->cx[i] - reach);
        t->crown_box[1] = fmin(t->crown_box[1], t->cy[i] - reach);
        t->crown_box[2] = fmax(t->crown_box[2], t->cx[i] + reach);
        t->crown_box[3] = fmax(t->crown_box[3], t->cy[i] + reach);
    }
}

/* Distance from p to the segment a-b, and where along it (0..1). */
static double segment_distance(double px, double py, double ax, double ay, double bx, double by,
                               double* along)
{
    double dx = bx - ax, dy = by - ay;
    double k = ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy);
    k = fmin(fmax(k, 0.0), 1.0);
    *along = k;
    return hypot(px - ax - k * dx, py - ay - k * dy);
}

/* The tree at (u, v) in [0, 1]^2, v up: alpha 0 or 1 and the colour. */
static bool tree_texel(const tree* t, double u, double v, double rgb[3])
{
    /* crown: the last cluster that holds the point, with a ragged edge (noise in [-1, 1]
     * moves it by up to 0.35 radii, so farther points skip the noise), and leaf-sized holes */
    double ragged = 0.0, leaves = 0.0;
    bool noise = false;
    const double* box = t->crown_box;
    bool in_crown = u >= box[0] && u <= box[2] && v >= box[1] && v <= box[3];
    for (int i = in_crown ? CLUSTERS - 1 : -1; i >= 0; i--) {
        double dx = (u - t->cx[i]) / t->cr[i], dy = (v - t->cy[i]) / t->cr[i];
        if (dx * dx + dy * dy > 1.35 * 1.35)
            continue;
        if (!noise) {
            ragged = adv_gradient_noise2(u * 26.0 + t->seed, v * 26.0);
            leaves = adv_gradient_noise2(u * 44.0, v * 44.0 + 3.7 * t->seed);
            noise = true;
        }
        double d = sqrt(dx * dx + dy * dy);
        if (d > 1.0 + 0.35 * ragged)
            continue;
        if (leaves < -0.3 && d > 0.3)
            break; /* a hole through the foliage: whatever is behind shows */
        /* a ball of leaves lit from the upper left, darker inside the crown */
        double light = fmax(0.0, (-0.6 * dx + 0.8 * dy) / fmax(d, 1e-9)) * fmin(d, 1.0);
        double height = (v - 0.35) / 0.6;
        double shade = 0.45 + 0.4 * light + 0.25 * height + 0.12 * leaves;
        shade = fmin(fmax(shade, 0.2), 1.2);
        rgb[0] = 0.20 * shade, rgb[1] = 0.52 * shade, rgb[2] = 0.13 * shade;
        return true;
    }
    /* branches */
    for (int i = 0; i < BRANCHES; i++) {
        double along;
        double d = segment_distance(u, v, t->bx0[i], t->by0[i], t->bx1[i], t->by1[i], &along);
        if (d < 0.013 * (1.0 - 0.6 * along)) {
            rgb[0] = 0.30, rgb[1] = 0.20, rgb[2] = 0.11;
            return true;
        }
    }
    /* trunk: a cylinder lit from the left, with bark stripes */
    if (v < 0.75) {
        double hw = trunk_half_width(v), x = (u - trunk_center(v)) / hw;
        if (fabs(x) <= 1.0) {
            double bark = adv_gradient_noise2(u * 90.0, v * 12.0 + t->seed);
            double shade = (0.55 + 0.45 * sqrt(fmax(0.0, 1.0 - x * x)) - 0.25 * x) * (0.85 + 0.3 * bark);
            rgb[0] = 0.42 * shade, rgb[1] = 0.28 * shade, rgb[2] = 0.15 * shade;
            return true;
        }
    }
    return false;
}

adv_result adv_cutout_tree(adv_image* dst, uint32_t size, const adv_cutout_tree_desc* desc)
{
    ADV_ASSERT(dst);
    *dst = (adv_image){ 0 };
    adv_cutout_tree_desc d = desc ? *desc : (adv_cutout_tree_desc){ 0 };
    if (size < 16) {
        adv_logf(ADV_LOG_ERROR, "adv_cutout_tree: size %u (at least 16)", size);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_result r = adv_image_init(dst, size, size, 4, ADV_PIXEL_U8, d.allocator);
    if (r != ADV_OK)
        return r;
    tree t;
    tree_layout(&t, d.seed);
    for (uint32_t y = 0; y < size; y++) {
        uint8_t* row = adv_image_row_u8(dst, y);
        for (uint32_t x = 0; x < size; x++) {
            double rgb[3];
            double u = (x + 0.5) / size, v = 1.0 - (y + 0.5) / size;
            if (!tree_texel(&t, u, v, rgb))
                continue; /* transparent black */
            for (int c = 0; c < 3; c++)
                row[4 * x + c] = (uint8_t)lround(fmin(fmax(rgb[c], 0.0), 1.0) * 255.0);
            row[4 * x + 3] = 255;
        }
    }
    return ADV_OK;
}

/* ---- the picket fence ------------------------------------------------------------------ */

enum { FENCE_BOARD_SHADES = 64 };

/* Wood at (u, v) of the fence, false in a gap; rgb its colour. Board i of n: |u - c_i| <=
 * 0.32 / n under its pointed top; the rails behind. shade[] varies the boards. */
static bool fence_texel(double u, double v, uint32_t n, const double* shade, double rgb[3])
{
    double cell = u * n;
    uint32_t i = (uint32_t)fmin(floor(cell), n - 1.0);
    double off = fabs(cell - (i + 0.5)); /* in cells; the board's half width is 0.32 */
    double top = 0.86 + (0.98 - 0.86) * (1.0 - off / 0.32);
    bool board = off <= 0.32 && v <= top;
    bool rail = (v >= 0.18 && v <= 0.28) || (v >= 0.62 && v <= 0.72);
    if (!board && !rail)
        return false;
    /* weathered white paint, a little grain along the boards; the rails in shadow */
    double k = board ? shade[i % FENCE_BOARD_SHADES] : 0.62;
    double grain = 0.04 * sin(v * 90.0 + 7.0 * sin(cell * 11.0 + i)) * (board ? 1.0 : 0.5);
    double edge = board ? 0.9 + 0.1 * fmin(1.0, (0.32 - off) / 0.08) : 1.0;
    rgb[0] = (0.86 + grain) * k * edge, rgb[1] = (0.84 + grain) * k * edge;
    rgb[2] = (0.78 + grain) * k * edge;
    return true;
}

adv_result adv_cutout_fence(adv_image* dst, uint32_t width, uint32_t height,
                            const adv_cutout_fence_desc* desc)
{
    ADV_ASSERT(dst);
    *dst = (adv_image){ 0 };
    adv_cutout_fence_desc d = desc ? *desc : (adv_cutout_fence_desc){ 0 };
    uint32_t n = d.pickets ? d.pickets : 5;
    if (width < 16 || height < 16 || n > width / 4) {
        adv_logf(ADV_LOG_ERROR, "adv_cutout_fence: %u x %u with %u pickets (16 x 16 or more, at "
                 "most width / 4 pickets)", width, height, n);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_result r = adv_image_init(dst, width, height, 4, ADV_PIXEL_U8, d.allocator);
    if (r != ADV_OK)
        return r;
    double shade[FENCE_BOARD_SHADES];
    uint32_t seed = d.seed * 2654435761u + 7u;
    for (int i = 0; i < FENCE_BOARD_SHADES; i++)
        shade[i] = 0.86 + 0.14 * uniform(&seed);
    for (uint32_t y = 0; y < height; y++) {
        uint8_t* row = adv_image_row_u8(dst, y);
        for (uint32_t x = 0; x < width; x++) {
            double rgb[3];
            if (!fence_texel((x + 0.5) / width, 1.0 - (y + 0.5) / height, n, shade, rgb))
                continue; /* transparent black */
            for (int c = 0; c < 3; c++)
                row[4 * x + c] = (uint8_t)lround(fmin(fmax(rgb[c], 0.0), 1.0) * 255.0);
            row[4 * x + 3] = 255;
        }
    }
    return ADV_OK;
}
