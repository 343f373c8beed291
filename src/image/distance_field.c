/* Exact Euclidean distance transform (Felzenszwalb-Huttenlocher) and Green's signed distance
 * fields (advgl/distance_field.h). */
#include <advgl/distance_field.h>

#include <math.h>
#include <stdint.h>
#include <string.h>

/* Scratch of one 1D pass over n samples. */
typedef struct line_scratch {
    double *f, *d, *z;
    int32_t *v, *arg;
} line_scratch;

/* d[q] = min over p of (q - p)^2 + f[p], arg[q] that p (-1 and INFINITY when every f is
 * infinite): the lower envelope of the parabolas rooted at the finite samples. */
static void distance_1d(line_scratch* s, int n)
{
    int k = -1;
    for (int q = 0; q < n; q++) {
        if (!isfinite(s->f[q]))
            continue;
        double fq = s->f[q] + (double)q * q, x = -INFINITY;
        while (k >= 0) {
            int p = s->v[k];
            /* where the parabola of q overtakes that of p */
            x = (fq - (s->f[p] + (double)p * p)) / (2.0 * (q - p));
            if (x > s->z[k])
                break;
            k--;
        }
        k++;
        s->v[k] = q;
        s->z[k] = k == 0 ? -INFINITY : x;
        s->z[k + 1] = INFINITY;
    }
    if (k < 0) {
        for (int q = 0; q < n; q++)
            s->d[q] = INFINITY, s->arg[q] = -1;
        return;
    }
    int j = 0;
    for (int q = 0; q < n; q++) {
        while (s->z[j + 1] < q)
            j++;
        int p = s->v[j];
        s->d[q] = (double)(q - p) * (q - p) + s->f[p];
        s->arg[q] = p;
    }
}

adv_result adv_distance_transform(float* dst, uint32_t* nearest, const uint8_t* mask,
                                  uint32_t width, uint32_t height,
                                  const adv_allocator* allocator)
{
    ADV_ASSERT(dst && mask);
    /* the product under 2^31, so each side fits the int of the 1D passes */
    if (width == 0 || height == 0 || (uint64_t)width * height >= ((uint64_t)1 << 31)) {
        adv_logf(ADV_LOG_ERROR, "adv_distance_transform: size %ux%u (width and height must be "
                                "at least 1, their product below 2^31)",
                 width, height);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    size_t n = width > height ? width : height, pixels = (size_t)width * height;
    /* one line's f, d, z (n + 1) doubles and v, arg ints, the column pass's squared
     * distances (doubles) and, for nearest, its rows */
    size_t line_bytes = (3 * n + 1) * sizeof(double) + 2 * n * sizeof(int32_t);
    size_t total = line_bytes + pixels * sizeof(double) + (nearest ? pixels * sizeof(int32_t) : 0);
    uint8_t* block = adv_alloc(allocator, total);
    if (!block) {
        adv_logf(ADV_LOG_ERROR, "adv_distance_transform: out of memory for %ux%u", width, height);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    double* g = (double*)(void*)block;
    line_scratch s;
    s.f = g + pixels;
    s.d = s.f + n;
    s.z = s.d + n;
    s.v = (int32_t*)(void*)(s.z + n + 1);
    s.arg = s.v + n;
    int32_t* row_of = nearest ? s.arg + n : NULL;

    /* columns: the distance to the nearest set pixel of the same column */
    for (uint32_t x = 0; x < width; x++) {
        for (uint32_t y = 0; y < height; y++)
            s.f[y] = mask[(size_t)y * width + x] ? 0.0 : INFINITY;
        distance_1d(&s, (int)height);
        for (uint32_t y = 0; y < height; y++) {
            g[(size_t)y * width + x] = s.d[y];
            if (row_of)
                row_of[(size_t)y * width + x] = s.arg[y];
        }
    }
    /* rows: the envelope of the columns' results */
    for (uint32_t y = 0; y < height; y++) {
        memcpy(s.f, g + (size_t)y * width, width * sizeof(double));
        distance_1d(&s, (int)width);
        for (uint32_t x = 0; x < width; x++) {
            size_t i = (size_t)y * width + x;
            dst[i] = (float)s.d[x];
            if (nearest) {
                int32_t cx = s.arg[x];
                nearest[i] = cx < 0 ? UINT32_MAX
                                    : (uint32_t)row_of[(size_t)y * width + (uint32_t)cx] * width +
                                          (uint32_t)cx;
            }
        }
    }
    adv_free(allocator, block);
    return ADV_OK;
}

adv_result adv_distance_field_build(adv_image* dst, const adv_image* src,
                                    const adv_distance_field_desc* desc)
{
    ADV_ASSERT(dst && src && src->pixels);
    *dst = (adv_image){ 0 };
    adv_distance_field_desc d = desc ? *desc : (adv_distance_field_desc){ 0 };
    if (d.channel > src->channels) {
        adv_logf(ADV_LOG_ERROR, "adv_distance_field_build: desc.channel %u beyond the image's %u "
                                "channels",
                 d.channel, src->channels);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (!(d.threshold >= 0.0f && d.threshold <= 1.0f) || !(d.spread >= 0.0f)) {
        adv_logf(ADV_LOG_ERROR, "adv_distance_field_build: desc.%s %g out of range",
                 !(d.spread >= 0.0f) ? "spread" : "threshold",
                 (double)(!(d.spread >= 0.0f) ? d.spread : d.threshold));
        return ADV_ERR_INVALID_ARGUMENT;
    }
    uint32_t channel = d.channel ? d.channel - 1 : src->channels - 1;
    float threshold = d.threshold > 0.0f ? d.threshold : 0.5f;
    uint32_t f = d.downsample ? d.downsample : 1;
    double spread = d.spread > 0.0f ? d.spread : 4.0;
    uint32_t w = src->width, h = src->height;
    size_t pixels = (size_t)w * h;

    uint8_t* inside = adv_alloc(d.allocator, pixels * 2);
    float* to_in = adv_calloc(d.allocator, pixels * 2, sizeof(float));
    if (!inside || !to_in) {
        adv_free(d.allocator, inside);
        adv_free(d.allocator, to_in);
        adv_logf(ADV_LOG_ERROR, "adv_distance_field_build: out of memory for %ux%u", w, h);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    uint8_t* outside = inside + pixels;
    float* to_out = to_in + pixels;
    for (uint32_t y = 0; y < h; y++)
        for (uint32_t x = 0; x < w; x++) {
            size_t i = (size_t)y * w + x;
            inside[i] = adv_image_get(src, x, y, channel) >= threshold;
            outside[i] = !inside[i];
        }
    adv_result r = adv_distance_transform(to_in, NULL, inside, w, h, d.allocator);
    if (r == ADV_OK)
        r = adv_distance_transform(to_out, NULL, outside, w, h, d.allocator);
    uint32_t ow = (w + f - 1) / f, oh = (h + f - 1) / f;
    if (r == ADV_OK)
        r = adv_image_init(dst, ow, oh, 1, d.type, d.allocator);
    if (r == ADV_OK) {
        for (uint32_t oy = 0; oy < oh; oy++)
            for (uint32_t ox = 0; ox < ow; ox++) {
                double sum = 0.0;
                int count = 0;
                for (uint32_t y = oy * f; y < oy * f + f && y < h; y++)
                    for (uint32_t x = ox * f; x < ox * f + f && x < w; x++) {
                        size_t i = (size_t)y * w + x;
                        /* a full or empty shape has no edge: far inside or outside */
                        double sd = inside[i] ? -(sqrt(fmin(to_out[i], 1e30)) - 0.5)
                                              : sqrt(fmin(to_in[i], 1e30)) - 0.5;
                        sum += sd;
                        count++;
                    }
                double a = 0.5 - sum / count / f / (2.0 * spread);
                if (d.type == ADV_PIXEL_U8)
                    a = fmin(fmax(a, 0.0), 1.0);
                adv_image_set(dst, ox, oy, 0, (float)a);
            }
    }
    adv_free(d.allocator, inside);
    adv_free(d.allocator, to_in);
    if (r != ADV_OK)
        adv_image_deinit(dst);
    return r;
}
