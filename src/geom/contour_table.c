/* advgl_geom: the texel tables of contouring (course 5.11, 5.12): constant-width line chains
 * and colour tables, into caller buffers; see advgl/contour.h. */
#include <advgl/contour.h>

#include <math.h>

static adv_contour_lines_desc lines_defaults(const adv_contour_lines_desc* desc)
{
    adv_contour_lines_desc d = desc ? *desc : (adv_contour_lines_desc){ 0 };
    if (!d.size)
        d.size = 256;
    if (!d.line_texels)
        d.line_texels = 2;
    if (!d.dims)
        d.dims = 1;
    return d;
}

static bool lines_valid(const adv_contour_lines_desc* d)
{
    bool pow2 = d->size >= 4 && (d->size & (d->size - 1)) == 0 && d->size <= 65536;
    if (!pow2) {
        adv_logf(ADV_LOG_ERROR, "adv_contour_lines: size %u is not a power of two in 4 .. 65536",
                 d->size);
        return false;
    }
    if (d->line_texels > d->size / 2) {
        adv_logf(ADV_LOG_ERROR, "adv_contour_lines: line_texels %u exceeds size / 2 = %u",
                 d->line_texels, d->size / 2);
        return false;
    }
    if (d->dims > 2) {
        adv_logf(ADV_LOG_ERROR, "adv_contour_lines: dims %u is not 1 or 2", d->dims);
        return false;
    }
    return true;
}

uint32_t adv_contour_lines_levels(const adv_contour_lines_desc* desc)
{
    adv_contour_lines_desc d = lines_defaults(desc);
    if (!lines_valid(&d))
        return 0;
    uint32_t levels = 1;
    while ((d.size >> levels) >= 2 * d.line_texels)
        levels++;
    return levels;
}

/* Whether texel i of a period of n texels belongs to the line centred on s = 0. */
static bool on_line(uint32_t i, uint32_t n, uint32_t w)
{
    uint32_t before = w / 2, after = w - before; /* after: texels 0 .. after - 1 */
    return i < after || i >= n - before;
}

uint32_t adv_contour_lines_side(const adv_contour_lines_desc* desc, uint32_t level)
{
    adv_contour_lines_desc d = lines_defaults(desc);
    uint32_t levels = adv_contour_lines_levels(&d);
    if (levels && level >= levels)
        adv_logf(ADV_LOG_ERROR, "adv_contour_lines: level %u of a chain of %u levels", level,
                 levels);
    return levels && level < levels ? d.size >> level : 0;
}

adv_result adv_contour_lines_build(uint8_t* dst, size_t capacity,
                                   const adv_contour_lines_desc* desc, uint32_t level)
{
    ADV_ASSERT(dst);
    adv_contour_lines_desc d = lines_defaults(desc);
    uint32_t n = adv_contour_lines_side(&d, level);
    if (!n)
        return ADV_ERR_INVALID_ARGUMENT;
    uint32_t rows = d.dims == 2 ? n : 1;
    if (capacity < (size_t)n * rows) {
        adv_logf(ADV_LOG_ERROR, "adv_contour_lines_build: capacity %zu under %zu texels", capacity,
                 (size_t)n * rows);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    for (uint32_t y = 0; y < rows; y++) {
        uint8_t* row = dst + (size_t)y * n;
        bool row_line = d.dims == 2 && on_line(y, n, d.line_texels);
        for (uint32_t x = 0; x < n; x++)
            row[x] = (row_line || on_line(x, n, d.line_texels)) ? 0 : 255;
    }
    return ADV_OK;
}

/* Key colours, evenly spaced in t. */
typedef struct colormap_keys {
    int count;
    float rgb[9][3];
} colormap_keys;

static const colormap_keys maps[ADV_COLORMAP_COUNT] = {
    [ADV_COLORMAP_VIRIDIS] = { 9,
                               { { 0.267f, 0.005f, 0.329f },
                                 { 0.279f, 0.175f, 0.483f },
                                 { 0.230f, 0.322f, 0.546f },
                                 { 0.173f, 0.449f, 0.558f },
                                 { 0.128f, 0.567f, 0.551f },
                                 { 0.153f, 0.683f, 0.498f },
                                 { 0.361f, 0.786f, 0.388f },
                                 { 0.667f, 0.862f, 0.196f },
                                 { 0.993f, 0.906f, 0.144f } } },
    [ADV_COLORMAP_TERRAIN] = { 6,
                               { { 0.15f, 0.30f, 0.65f },
                                 { 0.20f, 0.60f, 0.85f },
                                 { 0.25f, 0.65f, 0.30f },
                                 { 0.80f, 0.75f, 0.45f },
                                 { 0.55f, 0.38f, 0.25f },
                                 { 0.97f, 0.97f, 0.97f } } },
    [ADV_COLORMAP_COOLWARM] = { 5,
                                { { 0.23f, 0.30f, 0.75f },
                                  { 0.55f, 0.69f, 0.99f },
                                  { 0.87f, 0.87f, 0.87f },
                                  { 0.96f, 0.60f, 0.48f },
                                  { 0.71f, 0.02f, 0.15f } } },
};

void adv_contour_colormap_eval(float rgb[3], adv_colormap map, float t)
{
    ADV_ASSERT(rgb && (int)map >= 0 && map < ADV_COLORMAP_COUNT);
    const colormap_keys* k = &maps[map];
    float x = (t > 0.0f ? (t < 1.0f ? t : 1.0f) : 0.0f) * (float)(k->count - 1);
    int i = (int)x;
    if (i >= k->count - 1)
        i = k->count - 2;
    float f = x - (float)i;
    for (int c = 0; c < 3; c++)
        rgb[c] = k->rgb[i][c] + f * (k->rgb[i + 1][c] - k->rgb[i][c]);
}

void adv_contour_colormap_build(uint8_t* dst, uint32_t texels, adv_colormap map)
{
    ADV_ASSERT(dst && texels >= 1 && (int)map >= 0 && map < ADV_COLORMAP_COUNT);
    for (uint32_t i = 0; i < texels; i++) {
        float rgb[3];
        adv_contour_colormap_eval(rgb, map, ((float)i + 0.5f) / (float)texels);
        for (int c = 0; c < 3; c++)
            dst[3 * i + c] = (uint8_t)lrintf(rgb[c] * 255.0f);
    }
}
