/* advgl_image: mipmap chains (course 5.2). Each level is one separable filter: per axis a
 * weight table (built once per level, edges already folded in), then for every output row a
 * vertical pass that sums whole source rows into one row, and a horizontal pass over that
 * row. The vertical pass carries the bulk of the work as row-long multiply-adds, which is why
 * it comes first: a LINEAR or CUBIC level costs about 2 * radius multiply-adds per level-0
 * sample that way, and the horizontal pass only runs on the level's own rows. BOX streams:
 * every level a row at a time from a ring of its parent's last rows. */
#include <advgl/mipmap.h>

#include <math.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

/* Float terms summed before the partial sum is added in double (see Precision in the
 * header), and the floats of a row the vertical pass keeps in L1 while it visits the rows. */
enum { BLOCK = 32, CHUNK = 2048 };

/* Four floats through the compiler's vector extension (gcc and clang): SSE on x86-64 without
 * -march flags, NEON on arm64. Loads and stores go through memcpy, so nothing needs aligning. */
typedef float v4f __attribute__((vector_size(16)));

static inline v4f load4(const float* p)
{
    v4f v;
    memcpy(&v, p, sizeof v);
    return v;
}

static inline void store4(float* p, v4f v) { memcpy(p, &v, sizeof v); }

/* BOX works in double, two at a time. */
typedef double v2d __attribute__((vector_size(16)));
typedef float v2f __attribute__((vector_size(8)));
typedef uint8_t v2u8 __attribute__((vector_size(2)));

static inline v2d load2d(const double* p)
{
    v2d v;
    memcpy(&v, p, sizeof v);
    return v;
}

static inline void store2d(double* p, v2d v) { memcpy(p, &v, sizeof v); }

/* ---- the kernels ------------------------------------------------------------------------- */

typedef struct kernel {
    adv_mip_filter filter;
    double b, c;   /* CUBIC */
    double radius; /* in level-k texels: 1 (LINEAR) or 2 (CUBIC) */
} kernel;

static double mitchell(double b, double c, double u)
{
    u = fabs(u);
    if (u < 1.0)
        return ((12 - 9 * b - 6 * c) * u * u * u + (-18 + 12 * b + 6 * c) * u * u + (6 - 2 * b)) /
               6.0;
    if (u < 2.0)
        return ((-b - 6 * c) * u * u * u + (6 * b + 30 * c) * u * u + (-12 * b - 48 * c) * u +
                (8 * b + 24 * c)) /
               6.0;
    return 0.0;
}

static double kernel_eval(const kernel* k, double u)
{
    if (k->filter == ADV_MIP_FILTER_LINEAR)
        return fabs(u) < 1.0 ? 1.0 - fabs(u) : 0.0;
    return mitchell(k->b, k->c, u);
}

/* ---- weight tables ----------------------------------------------------------------------- */

/* One axis of one level: output o reads the source texels index[first[o] .. first[o + 1])
 * with those weights, which sum to 1. Indices are inside the source (the wrap mode already
 * applied) and each appears at most once per output. */
typedef struct taps {
    uint32_t* first; /* output count + 1 */
    uint32_t* index;
    float* weight;
    uint32_t max_taps; /* the most any output reads */
} taps;

static void taps_free(taps* t, const adv_allocator* a)
{
    adv_free(a, t->first);
    adv_free(a, t->index);
    adv_free(a, t->weight);
    memset(t, 0, sizeof *t);
}

static adv_result taps_alloc(taps* t, uint32_t outputs, size_t total, const adv_allocator* a)
{
    t->first = adv_calloc(a, (size_t)outputs + 1, sizeof *t->first);
    t->index = adv_calloc(a, total, sizeof *t->index);
    t->weight = adv_calloc(a, total, sizeof *t->weight);
    if (t->first && t->index && t->weight)
        return ADV_OK;
    adv_logf(ADV_LOG_ERROR, "mipmap: out of memory for a weight table of %zu taps", total);
    taps_free(t, a);
    return ADV_ERR_OUT_OF_MEMORY;
}

static void taps_end_output(taps* t, uint32_t o, uint32_t n)
{
    t->first[o + 1] = n;
    if (n - t->first[o] > t->max_taps)
        t->max_taps = n - t->first[o];
}

/* Where index m (any integer) of an axis of `size` texels reads. */
static uint32_t wrap_index(int64_t m, int64_t size, adv_mip_wrap wrap)
{
    if (wrap == ADV_MIP_WRAP_CLAMP)
        return (uint32_t)(m < 0 ? 0 : m >= size ? size - 1 : m);
    int64_t r = m % size;
    return (uint32_t)(r < 0 ? r + size : r);
}

/* The level-0 texels output o's kernel reaches: [*lo, *hi]. */
static void kernel_span(const kernel* k, double scale, uint32_t o, int64_t* lo, int64_t* hi)
{
    double centre = (o + 0.5) * scale, reach = k->radius * scale;
    *lo = (int64_t)floor(centre - reach - 0.5);
    *hi = (int64_t)ceil(centre + reach - 0.5);
}

/* LINEAR or CUBIC from `src` level-0 texels to `dst`: the header's u_i(m), with texels that
 * the wrap mode maps to the same place merged. fold is src zeroed doubles (left zeroed). */
static adv_result kernel_taps(taps* t, uint32_t src, uint32_t dst, const kernel* k,
                              adv_mip_wrap wrap, double* fold, const adv_allocator* a)
{
    double scale = (double)src / dst;
    size_t total = 0;
    for (uint32_t o = 0; o < dst; o++) {
        int64_t lo, hi;
        kernel_span(k, scale, o, &lo, &hi);
        total += (size_t)(hi - lo + 1 < (int64_t)src ? hi - lo + 1 : (int64_t)src);
    }
    if (total > UINT32_MAX) {
        adv_logf(ADV_LOG_ERROR,
                 "mipmap: the weights from %u to %u texels are %zu taps, over "
                 "the limit of 2^32",
                 src, dst, total);
        return ADV_ERR_LIMIT;
    }
    adv_result r = taps_alloc(t, dst, total, a);
    uint32_t n = 0;
    for (uint32_t o = 0; r == ADV_OK && o < dst; o++) {
        int64_t lo, hi;
        kernel_span(k, scale, o, &lo, &hi);
        double centre = (o + 0.5) * scale, sum = 0.0;
        for (int64_t m = lo; m <= hi; m++)
            sum += kernel_eval(k, (m + 0.5 - centre) / scale);
        for (int64_t m = lo; m <= hi; m++)
            fold[wrap_index(m, src, wrap)] += kernel_eval(k, (m + 0.5 - centre) / scale) / sum;
        /* Emit each source texel once, in the order first reached; a weight of exactly 0
         * contributes nothing and is skipped, which also marks emitted texels. */
        for (int64_t m = lo; m <= hi; m++) {
            uint32_t i = wrap_index(m, src, wrap);
            if (fold[i] != 0.0) {
                t->index[n] = i;
                t->weight[n++] = (float)fold[i];
                fold[i] = 0.0;
            }
        }
        taps_end_output(t, o, n);
    }
    return r;
}

/* ---- sRGB -------------------------------------------------------------------------------- */

static double srgb_decode(double v)
{
    return v <= 0.04045 ? v / 12.92 : pow((v + 0.055) / 1.055, 2.4);
}

static double srgb_encode(double l)
{
    return l <= 0.0031308 ? l * 12.92 : 1.055 * pow(l, 1.0 / 2.4) - 0.055;
}

/* The U8 code nearest to the sRGB encoding of linear l: the number of thresholds
 * threshold[i] = decode((i + 0.5) / 255) at or below l, by an 8-step binary search. */
static uint8_t srgb_encode_u8(float l, const float* threshold)
{
    uint32_t code = 0;
    for (uint32_t step = 128; step; step >>= 1)
        code += l >= threshold[code + step - 1] ? step : 0;
    return (uint8_t)code;
}

/* ---- the two passes ---------------------------------------------------------------------- */

/* Rows of bytes (each meaning value / 255) or of floats; row i is at base + i * stride. */
typedef struct plane {
    const uint8_t* base;
    size_t stride; /* bytes */
    bool u8;
} plane;

static const uint8_t* plane_row(const plane* p, uint32_t i)
{
    return p->base + (size_t)i * p->stride;
}

/* s0..s3 (sixteen floats) += w * the sixteen bytes at p. */
static inline void madd16_u8(v4f* s0, v4f* s1, v4f* s2, v4f* s3, const uint8_t* p, float w)
{
#if defined(__SSE2__)
    __m128i b = _mm_loadu_si128((const __m128i*)(const void*)p), z = _mm_setzero_si128();
    __m128i lo = _mm_unpacklo_epi8(b, z), hi = _mm_unpackhi_epi8(b, z);
    *s0 += w * (v4f)_mm_cvtepi32_ps(_mm_unpacklo_epi16(lo, z));
    *s1 += w * (v4f)_mm_cvtepi32_ps(_mm_unpackhi_epi16(lo, z));
    *s2 += w * (v4f)_mm_cvtepi32_ps(_mm_unpacklo_epi16(hi, z));
    *s3 += w * (v4f)_mm_cvtepi32_ps(_mm_unpackhi_epi16(hi, z));
#else
    v4f* s[4] = { s0, s1, s2, s3 };
    for (int i = 0; i < 16; i++)
        (*s[i / 4])[i % 4] += w * p[i];
#endif
}

/* acc[0, n) += the sum over the `count` (1 to 4) rows of w[r] * rows[r][0, n): up to four
 * rows per pass over acc, so acc is loaded and stored once per four rows. (Missing rows
 * repeat row 0 with weight 0.) */
static void add_rows_f32(float* restrict acc, const float* const* rows, const float* w,
                         uint32_t count, size_t n)
{
    const float* r0 = rows[0];
    const float* r1 = count > 1 ? rows[1] : r0;
    const float* r2 = count > 2 ? rows[2] : r0;
    const float* r3 = count > 3 ? rows[3] : r0;
    float w0 = w[0], w1 = count > 1 ? w[1] : 0, w2 = count > 2 ? w[2] : 0,
          w3 = count > 3 ? w[3] : 0;
    size_t i = 0;
    for (; i + 4 <= n; i += 4)
        store4(acc + i, load4(acc + i) + w0 * load4(r0 + i) + w1 * load4(r1 + i) +
                            w2 * load4(r2 + i) + w3 * load4(r3 + i));
    for (; i < n; i++)
        acc[i] += w0 * r0[i] + w1 * r1[i] + w2 * r2[i] + w3 * r3[i];
}

static void add_rows_u8(float* restrict acc, const uint8_t* const* rows, const float* w,
                        uint32_t count, size_t n)
{
    const uint8_t* r0 = rows[0];
    const uint8_t* r1 = count > 1 ? rows[1] : r0;
    const uint8_t* r2 = count > 2 ? rows[2] : r0;
    const uint8_t* r3 = count > 3 ? rows[3] : r0;
    float w0 = w[0], w1 = count > 1 ? w[1] : 0, w2 = count > 2 ? w[2] : 0,
          w3 = count > 3 ? w[3] : 0;
    size_t i = 0;
    for (; i + 16 <= n; i += 16) {
        v4f s0 = load4(acc + i), s1 = load4(acc + i + 4), s2 = load4(acc + i + 8),
            s3 = load4(acc + i + 12);
        madd16_u8(&s0, &s1, &s2, &s3, r0 + i, w0);
        madd16_u8(&s0, &s1, &s2, &s3, r1 + i, w1);
        madd16_u8(&s0, &s1, &s2, &s3, r2 + i, w2);
        madd16_u8(&s0, &s1, &s2, &s3, r3 + i, w3);
        store4(acc + i, s0);
        store4(acc + i + 4, s1);
        store4(acc + i + 8, s2);
        store4(acc + i + 12, s3);
    }
    for (; i < n; i++)
        acc[i] += w0 * r0[i] + w1 * r1[i] + w2 * r2[i] + w3 * r3[i];
}

/* dst[0, len) = the sum over taps [a, b) of weight * source row index, from sample x0 on,
 * four rows at a time. */
static void sum_rows(float* dst, const plane* src, const taps* t, uint32_t a, uint32_t b, size_t x0,
                     size_t len)
{
    memset(dst, 0, len * sizeof *dst);
    for (uint32_t k = a; k < b; k += 4) {
        uint32_t count = b - k < 4 ? b - k : 4;
        const uint8_t* rows[4];
        float w[4];
        for (uint32_t q = 0; q < count; q++) {
            rows[q] = plane_row(src, t->index[k + q]);
            w[q] = t->weight[k + q];
        }
        if (src->u8) {
            const uint8_t* r8[4];
            for (uint32_t q = 0; q < count; q++) {
                r8[q] = rows[q] + x0;
                w[q] *= 1.0f / 255.0f;
            }
            add_rows_u8(dst, r8, w, count, len);
        } else {
            const float* rf[4];
            for (uint32_t q = 0; q < count; q++)
                rf[q] = (const float*)(const void*)rows[q] + x0;
            add_rows_f32(dst, rf, w, count, len);
        }
    }
}

/* Scratch of the vertical pass for wide kernels. */
typedef struct vscratch {
    float* block;  /* CHUNK */
    double* total; /* CHUNK */
} vscratch;

/* row = output row j of the vertical pass (src->width * channels samples). */
static void vertical(float* row, const plane* src, size_t samples, const taps* t, uint32_t j,
                     const vscratch* s)
{
    uint32_t a = t->first[j], b = t->first[j + 1];
    for (size_t x0 = 0; x0 < samples; x0 += CHUNK) {
        size_t len = samples - x0 < CHUNK ? samples - x0 : CHUNK;
        if (b - a <= BLOCK) {
            sum_rows(row + x0, src, t, a, b, x0, len);
            continue;
        }
        memset(s->total, 0, len * sizeof *s->total);
        for (uint32_t k = a; k < b; k += BLOCK) {
            sum_rows(s->block, src, t, k, b - k < BLOCK ? b : k + BLOCK, x0, len);
            for (size_t i = 0; i < len; i++)
                s->total[i] += s->block[i];
        }
        for (size_t i = 0; i < len; i++)
            row[x0 + i] = (float)s->total[i];
    }
}

static inline v4f dot_taps(const float* row, const taps* t, uint32_t a, uint32_t b,
                           uint32_t channels)
{
    v4f acc = { 0, 0, 0, 0 };
    for (uint32_t k = a; k < b; k++)
        acc += t->weight[k] * load4(row + (size_t)t->index[k] * channels);
    return acc;
}

/* out = the horizontal pass over row. All four lanes of a pixel are summed and stored, so
 * row and out have 3 floats of slack past their last pixel (for fewer than 4 channels the
 * extra lanes are overwritten by the next pixel or land in the slack). */
static void horizontal(float* out, const float* row, const taps* t, uint32_t outputs,
                       uint32_t channels)
{
    if (t->max_taps <= BLOCK) {
        for (uint32_t o = 0; o < outputs; o++)
            store4(out + (size_t)o * channels,
                   dot_taps(row, t, t->first[o], t->first[o + 1], channels));
        return;
    }
    for (uint32_t o = 0; o < outputs; o++) {
        double total[4] = { 0, 0, 0, 0 };
        uint32_t a = t->first[o], b = t->first[o + 1];
        for (uint32_t k = a; k < b; k += BLOCK) {
            v4f part = dot_taps(row, t, k, b - k < BLOCK ? b : k + BLOCK, channels);
            for (int c = 0; c < 4; c++)
                total[c] += part[c];
        }
        v4f v = { (float)total[0], (float)total[1], (float)total[2], (float)total[3] };
        store4(out + (size_t)o * channels, v);
    }
}

/* ---- storing a level -------------------------------------------------------------------- */

static uint8_t to_u8(float v)
{
    /* fmaxf first: a NaN becomes 0. */
    return (uint8_t)(fminf(fmaxf(v, 0.0f), 1.0f) * 255.0f + 0.5f);
}

/* out[0, n) = to_u8(v[0, n)), sixteen at a time where SSE2 is there: the conversion to int
 * truncates and the two packs saturate to 0..255 (NaN and -inf become INT_MIN, so 0), the
 * min first keeps huge values from overflowing the int. */
static void to_u8_row(uint8_t* out, const float* v, size_t n)
{
    size_t i = 0;
#if defined(__SSE2__)
    const __m128 scale = _mm_set1_ps(255.0f), half = _mm_set1_ps(0.5f), limit = _mm_set1_ps(256.0f);
    for (; i + 16 <= n; i += 16) {
        __m128i q[4];
        for (int k = 0; k < 4; k++) {
            __m128 x = _mm_loadu_ps(v + i + 4 * k);
            /* min(limit, x) returns x when x is NaN (MINPS gives its second operand). */
            q[k] = _mm_cvttps_epi32(_mm_min_ps(limit, _mm_add_ps(_mm_mul_ps(x, scale), half)));
        }
        __m128i lo = _mm_packs_epi32(q[0], q[1]), hi = _mm_packs_epi32(q[2], q[3]);
        _mm_storeu_si128((__m128i*)(void*)(out + i), _mm_packus_epi16(lo, hi));
    }
#endif
    for (; i < n; i++)
        out[i] = to_u8(v[i]);
}

/* The alpha channel of a layout, or channels when there is none. */
static uint32_t alpha_channel(uint32_t channels)
{
    return channels == 2 ? 1 : channels == 4 ? 3 : channels;
}

/* Write one float row (linear values) into row y of dst, encoding to sRGB when asked. */
static void store_row(adv_image* dst, uint32_t y, const float* v, bool srgb, const float* threshold)
{
    uint32_t ch = dst->channels, alpha = srgb ? alpha_channel(ch) : 0;
    size_t n = (size_t)dst->width * ch;
    if (!srgb) {
        if (dst->type == ADV_PIXEL_F32)
            memcpy(adv_image_row_f32(dst, y), v, n * sizeof *v);
        else
            to_u8_row(adv_image_row_u8(dst, y), v, n);
        return;
    }
    for (uint32_t c = 0; c < ch; c++) {
        bool encode = srgb && c != alpha;
        if (dst->type == ADV_PIXEL_F32) {
            float* out = adv_image_row_f32(dst, y);
            for (size_t i = c; i < n; i += ch)
                out[i] = encode ? (float)srgb_encode(v[i]) : v[i];
        } else if (encode) {
            uint8_t* out = adv_image_row_u8(dst, y);
            for (size_t i = c; i < n; i += ch)
                out[i] = srgb_encode_u8(v[i], threshold);
        } else {
            uint8_t* out = adv_image_row_u8(dst, y);
            for (size_t i = c; i < n; i += ch)
                out[i] = to_u8(v[i]);
        }
    }
}

/* ---- one generation run ----------------------------------------------------------------- */

/* ---- BOX, level after level ------------------------------------------------------------ */

/* One axis of one BOX step: child o reads parent texels 2o .. 2o + per - 1 with these weights
 * (the header's 1-, 2- and 3-tap rules). Double, like the rows: a stored level is then the
 * exact box of its exact parent, rounded once. */
typedef struct box_axis {
    uint32_t per;
    double* weight; /* per for each child */
} box_axis;

/* BOX works level after level, a row at a time: each level keeps its last three rows (all a
 * child row reads) and makes the next level's rows as soon as their parent rows exist, so no
 * level is held in full. */
typedef struct box_level {
    box_axis x, y;  /* from the level above */
    double* ring;   /* the last 3 rows */
    uint32_t next;  /* rows made so far */
    adv_image* dst; /* where the rows are stored, or NULL */
} box_level;

typedef struct job {
    adv_mip_desc desc; /* defaults applied */
    kernel kernel;
    const adv_allocator* alloc;
    uint32_t width, height, channels;
    plane level0;         /* linear values: the input itself, or linear_copy */
    float* linear_copy;   /* srgb: level 0 decoded */
    float threshold[255]; /* srgb U8 encoding */
    float* row;           /* the vertical pass's output: width * channels + 4 */
    float* out;           /* a float row to store: level-1 width * channels + 4 */
    vscratch vs;
    double* fold;                      /* max(width, height), zeroed */
    double* box_row;                   /* BOX's vertical pass: width * channels */
    box_level box[ADV_MIP_MAX_LEVELS]; /* BOX: [k] for level k */
} job;

static adv_result resolve_desc(adv_mip_desc* d, const adv_mip_desc* in)
{
    *d = in ? *in : (adv_mip_desc){ 0 };
    if ((unsigned)d->filter > ADV_MIP_FILTER_CUBIC) {
        adv_logf(ADV_LOG_ERROR, "mipmap: filter %d is not BOX, LINEAR or CUBIC", (int)d->filter);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if ((unsigned)d->wrap > ADV_MIP_WRAP_CLAMP) {
        adv_logf(ADV_LOG_ERROR, "mipmap: wrap %d is not REPEAT or CLAMP", (int)d->wrap);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (d->filter != ADV_MIP_FILTER_CUBIC)
        return ADV_OK;
    if (!(d->cubic_b >= 0.0f && d->cubic_b <= 1.0f) ||
        !(d->cubic_c >= 0.0f && d->cubic_c <= 1.0f)) {
        adv_logf(ADV_LOG_ERROR, "mipmap: cubic_b %g and cubic_c %g must be numbers in [0, 1]",
                 (double)d->cubic_b, (double)d->cubic_c);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (d->cubic_b == 0.0f && d->cubic_c == 0.0f)
        d->cubic_b = d->cubic_c = 1.0f / 3.0f;
    return ADV_OK;
}

static void assert_valid_image(const adv_image* img)
{
    ADV_ASSERT(img && img->pixels && img->width >= 1 && img->height >= 1);
    ADV_ASSERT(img->channels >= 1 && img->channels <= 4);
    ADV_ASSERT(img->type == ADV_PIXEL_U8 || img->type == ADV_PIXEL_F32);
    ADV_ASSERT(img->stride >= (size_t)img->width * img->channels * adv_pixel_type_size(img->type));
}

static void job_deinit(job* j)
{
    for (uint32_t k = 0; k < ADV_MIP_MAX_LEVELS; k++) {
        adv_free(j->alloc, j->box[k].x.weight);
        adv_free(j->alloc, j->box[k].y.weight);
        adv_free(j->alloc, j->box[k].ring);
    }
    adv_free(j->alloc, j->box_row);
    adv_free(j->alloc, j->linear_copy);
    adv_free(j->alloc, j->row);
    adv_free(j->alloc, j->out);
    adv_free(j->alloc, j->vs.block);
    adv_free(j->alloc, j->vs.total);
    adv_free(j->alloc, j->fold);
    memset(j, 0, sizeof *j);
}

/* Samples of one row of level k, + 4 of slack for the horizontal pass's whole-pixel stores. */
static size_t row_samples(const job* j, uint32_t level)
{
    uint32_t w, h;
    adv_mip_level_size(j->width, j->height, level, &w, &h);
    return (size_t)w * j->channels + 4;
}

/* Decode level 0 into linear floats (colour through the sRGB curve, alpha as is). */
static void decode_level0(job* j, const adv_image* src)
{
    float table[256];
    for (int i = 0; i < 256; i++)
        table[i] = (float)srgb_decode(i / 255.0);
    uint32_t alpha = alpha_channel(j->channels);
    size_t n = (size_t)j->width * j->channels;
    for (uint32_t y = 0; y < j->height; y++) {
        float* out = j->linear_copy + y * n;
        for (size_t i = 0; i < n; i++) {
            bool linear = i % j->channels == alpha;
            if (src->type == ADV_PIXEL_U8) {
                uint8_t v = adv_image_row_u8(src, y)[i];
                out[i] = linear ? v / 255.0f : table[v];
            } else {
                float v = adv_image_row_f32(src, y)[i];
                out[i] = linear ? v : (float)srgb_decode(v);
            }
        }
    }
    j->level0 = (plane){ .base = (const uint8_t*)j->linear_copy, .stride = n * sizeof(float) };
    for (int i = 0; i < 255; i++)
        j->threshold[i] = (float)srgb_decode((i + 0.5) / 255.0);
}

static bool box_axis_init(box_axis* a, uint32_t parent, const adv_allocator* alloc)
{
    uint32_t children = parent > 1 ? parent / 2 : 1;
    a->per = parent == 1 ? 1 : parent % 2 == 0 ? 2 : 3;
    if (!(a->weight = adv_alloc(alloc, (size_t)children * a->per * sizeof(double))))
        return false;
    for (uint32_t o = 0; o < children; o++) {
        double* w = a->weight + (size_t)o * a->per;
        if (a->per == 1) {
            w[0] = 1.0;
        } else if (a->per == 2) {
            w[0] = w[1] = 0.5;
        } else {
            w[0] = (double)(children - o) / parent;
            w[1] = (double)children / parent;
            w[2] = (double)(o + 1) / parent;
        }
    }
    return true;
}

/* BOX: the weights and row rings of levels 1 .. last. */
static adv_result box_init(job* j, uint32_t last)
{
    bool ok = (j->box_row = adv_alloc(j->alloc, row_samples(j, 0) * sizeof(double))) != NULL;
    for (uint32_t k = 1; ok && k <= last; k++) {
        uint32_t w, h;
        adv_mip_level_size(j->width, j->height, k - 1, &w, &h);
        box_level* b = &j->box[k];
        ok = box_axis_init(&b->x, w, j->alloc) && box_axis_init(&b->y, h, j->alloc) &&
             (b->ring = adv_alloc(j->alloc, 3 * row_samples(j, k) * sizeof(double))) != NULL;
    }
    if (ok)
        return ADV_OK;
    adv_logf(ADV_LOG_ERROR,
             "mipmap: out of memory for the box filter's rows of a %u x %u "
             "image",
             j->width, j->height);
    return ADV_ERR_OUT_OF_MEMORY;
}

/* Scratch for levels 1 .. last of level0. */
static adv_result job_init(job* j, const adv_image* level0, const adv_mip_desc* d, uint32_t last)
{
    *j = (job){ .desc = *d,
                .alloc = d->allocator,
                .width = level0->width,
                .height = level0->height,
                .channels = level0->channels };
    j->kernel = (kernel){ .filter = d->filter,
                          .b = d->cubic_b,
                          .c = d->cubic_c,
                          .radius = d->filter == ADV_MIP_FILTER_LINEAR ? 1.0 : 2.0 };
    j->level0 = (plane){ .base = level0->pixels,
                         .stride = level0->stride,
                         .u8 = level0->type == ADV_PIXEL_U8 };
    const adv_allocator* a = j->alloc;
    size_t samples = (size_t)j->width * j->height * j->channels; /* fits: adv_image checked */
    bool ok = true;
    if (d->srgb && (ok = (j->linear_copy = adv_alloc(a, samples * sizeof(float))) != NULL))
        decode_level0(j, level0);
    j->row = adv_calloc(a, row_samples(j, 0), sizeof(float));
    j->out = adv_calloc(a, row_samples(j, 1), sizeof(float));
    j->vs.block = adv_calloc(a, CHUNK, sizeof(float));
    j->vs.total = adv_calloc(a, CHUNK, sizeof(double));
    j->fold = adv_calloc(a, j->width > j->height ? j->width : j->height, sizeof(double));
    ok = ok && j->row && j->out && j->vs.block && j->vs.total && j->fold;
    if (!ok)
        adv_logf(ADV_LOG_ERROR, "mipmap: out of memory for the scratch of a %u x %u x %u image",
                 j->width, j->height, j->channels);
    adv_result r = ok ? ADV_OK : ADV_ERR_OUT_OF_MEMORY;
    if (r == ADV_OK && d->filter == ADV_MIP_FILTER_BOX)
        r = box_init(j, last);
    if (r != ADV_OK)
        job_deinit(j);
    return r;
}

/* LINEAR or CUBIC: the level of dst's size, from level 0. */
static adv_result filter_level(job* j, adv_image* dst)
{
    uint32_t w = dst->width, h = dst->height;
    taps vt = { 0 }, ht = { 0 };
    adv_result r = kernel_taps(&vt, j->height, h, &j->kernel, j->desc.wrap, j->fold, j->alloc);
    if (r == ADV_OK)
        r = kernel_taps(&ht, j->width, w, &j->kernel, j->desc.wrap, j->fold, j->alloc);
    size_t samples = (size_t)j->width * j->channels;
    for (uint32_t y = 0; r == ADV_OK && y < h; y++) {
        vertical(j->row, &j->level0, samples, &vt, y, &j->vs);
        horizontal(j->out, j->row, &ht, w, j->channels);
        store_row(dst, y, j->out, j->desc.srgb, j->threshold);
    }
    taps_free(&vt, j->alloc);
    taps_free(&ht, j->alloc);
    return r;
}

static void box_row(job* j, uint32_t k, uint32_t last);

/* BOX: make every row of level k + 1 whose parent rows (in level k) now exist. */
static void box_feed(job* j, uint32_t k, uint32_t last)
{
    if (k + 1 > last)
        return;
    box_level* child = &j->box[k + 1];
    uint32_t w, h;
    adv_mip_level_size(j->width, j->height, k + 1, &w, &h);
    while (child->next < h && 2 * child->next + child->y.per <= j->box[k].next)
        box_row(j, k + 1, last);
}

/* acc[0, n) += w * row r of level k - 1 (level 0 itself for k = 1, else its ring), two
 * doubles at a time. */
static void box_add_row(double* restrict acc, const job* j, uint32_t k, uint32_t r, double w,
                        size_t n)
{
    size_t i = 0;
    if (k > 1) {
        const double* src = j->box[k - 1].ring + (size_t)(r % 3) * row_samples(j, k - 1);
        for (; i + 2 <= n; i += 2)
            store2d(acc + i, load2d(acc + i) + w * load2d(src + i));
        for (; i < n; i++)
            acc[i] += w * src[i];
    } else if (j->level0.u8) {
        const uint8_t* src = plane_row(&j->level0, r);
        w /= 255.0;
        for (; i + 2 <= n; i += 2) {
            v2u8 b;
            memcpy(&b, src + i, sizeof b);
            store2d(acc + i, load2d(acc + i) + w * __builtin_convertvector(b, v2d));
        }
        for (; i < n; i++)
            acc[i] += w * src[i];
    } else {
        const float* src = (const float*)(const void*)plane_row(&j->level0, r);
        for (; i + 2 <= n; i += 2) {
            v2f f;
            memcpy(&f, src + i, sizeof f);
            store2d(acc + i, load2d(acc + i) + w * __builtin_convertvector(f, v2d));
        }
        for (; i < n; i++)
            acc[i] += w * src[i];
    }
}

/* out = the horizontal BOX step over row, for `children` pixels: child o mixes the `per`
 * parent pixels from 2o on, channel by channel; the usual 2 taps of 4 channels in vectors. */
static void box_horizontal(double* out, const double* row, const box_axis* a, uint32_t children,
                           uint32_t channels)
{
    size_t C = channels;
    if (a->per == 2 && C == 4) {
        for (uint32_t o = 0; o < children; o++) {
            const double* p = row + 8 * (size_t)o;
            double w0 = a->weight[2 * (size_t)o], w1 = a->weight[2 * (size_t)o + 1];
            store2d(out + 4 * (size_t)o, w0 * load2d(p) + w1 * load2d(p + 4));
            store2d(out + 4 * (size_t)o + 2, w0 * load2d(p + 2) + w1 * load2d(p + 6));
        }
        return;
    }
    for (uint32_t o = 0; o < children; o++) {
        const double* w = a->weight + (size_t)o * a->per;
        const double* p = row + 2 * o * C;
        for (size_t c = 0; c < C; c++) {
            double sum = 0.0;
            for (uint32_t q = 0; q < a->per; q++)
                sum += w[q] * p[q * C + c];
            out[o * C + c] = sum;
        }
    }
}

/* BOX: the next row of level k, then whatever it lets the levels below make. */
static void box_row(job* j, uint32_t k, uint32_t last)
{
    box_level* b = &j->box[k];
    uint32_t w, h, pw, ph, y = b->next;
    adv_mip_level_size(j->width, j->height, k, &w, &h);
    adv_mip_level_size(j->width, j->height, k - 1, &pw, &ph);
    size_t parent_samples = (size_t)pw * j->channels, samples = (size_t)w * j->channels;
    memset(j->box_row, 0, parent_samples * sizeof *j->box_row);
    for (uint32_t q = 0; q < b->y.per; q++)
        box_add_row(j->box_row, j, k, 2 * y + q, b->y.weight[(size_t)y * b->y.per + q],
                    parent_samples);
    double* out = b->ring + (size_t)(y % 3) * row_samples(j, k);
    box_horizontal(out, j->box_row, &b->x, w, j->channels);
    if (b->dst) {
        size_t i = 0;
        for (; i + 2 <= samples; i += 2) {
            v2f f = __builtin_convertvector(load2d(out + i), v2f);
            memcpy(j->out + i, &f, sizeof f);
        }
        for (; i < samples; i++)
            j->out[i] = (float)out[i];
        store_row(b->dst, y, j->out, j->desc.srgb, j->threshold);
    }
    b->next++;
    box_feed(j, k, last);
}

/* BOX: levels 1 .. last, storing level k into dsts[k] where that is not NULL. */
static void box_run(job* j, uint32_t last, adv_image* const* dsts)
{
    for (uint32_t k = 1; k <= last; k++)
        j->box[k].dst = dsts[k];
    uint32_t w, h;
    adv_mip_level_size(j->width, j->height, 1, &w, &h);
    while (last >= 1 && j->box[1].next < h)
        box_row(j, 1, last);
}

/* ---- public ----------------------------------------------------------------------------- */

uint32_t adv_mip_level_count(uint32_t width, uint32_t height)
{
    ADV_ASSERT(width >= 1 && height >= 1);
    uint32_t m = width > height ? width : height, n = 1;
    while (m >>= 1)
        n++;
    return n;
}

void adv_mip_level_size(uint32_t width, uint32_t height, uint32_t level, uint32_t* level_width,
                        uint32_t* level_height)
{
    ADV_ASSERT(level_width && level_height);
    uint32_t w = level < 32 ? width >> level : 0, h = level < 32 ? height >> level : 0;
    *level_width = w ? w : 1;
    *level_height = h ? h : 1;
}

static adv_result copy_image(adv_image* dst, const adv_image* src, const adv_allocator* a)
{
    adv_result r = adv_image_init(dst, src->width, src->height, src->channels, src->type, a);
    for (uint32_t y = 0; r == ADV_OK && y < src->height; y++)
        memcpy(adv_image_row_u8(dst, y), adv_image_row_u8(src, y), dst->stride);
    return r;
}

static adv_result init_level(adv_image* dst, const job* j, uint32_t k, adv_pixel_type type)
{
    uint32_t w, h;
    adv_mip_level_size(j->width, j->height, k, &w, &h);
    return adv_image_init(dst, w, h, j->channels, type, j->alloc);
}

adv_result adv_mip_generate(adv_mip_chain* chain, const adv_image* level0, const adv_mip_desc* desc)
{
    ADV_ASSERT(chain);
    assert_valid_image(level0);
    memset(chain, 0, sizeof *chain);
    adv_mip_desc d;
    adv_result r = resolve_desc(&d, desc);
    if (r != ADV_OK)
        return r;
    uint32_t count = adv_mip_level_count(level0->width, level0->height);
    job j;
    if ((r = job_init(&j, level0, &d, count - 1)) != ADV_OK)
        return r;
    chain->level_count = count;
    r = copy_image(&chain->levels[0], level0, d.allocator);
    for (uint32_t k = 1; r == ADV_OK && k < count; k++)
        r = init_level(&chain->levels[k], &j, k, level0->type);
    adv_image* dsts[ADV_MIP_MAX_LEVELS];
    for (uint32_t k = 0; k < count; k++)
        dsts[k] = &chain->levels[k];
    if (r == ADV_OK && d.filter == ADV_MIP_FILTER_BOX)
        box_run(&j, count - 1, dsts);
    for (uint32_t k = 1; r == ADV_OK && d.filter != ADV_MIP_FILTER_BOX && k < count; k++)
        r = filter_level(&j, &chain->levels[k]);
    job_deinit(&j);
    if (r != ADV_OK)
        adv_mip_chain_deinit(chain);
    return r;
}

adv_result adv_mip_level(adv_image* dst, const adv_image* level0, uint32_t level,
                         const adv_mip_desc* desc)
{
    ADV_ASSERT(dst);
    assert_valid_image(level0);
    memset(dst, 0, sizeof *dst);
    adv_mip_desc d;
    adv_result r = resolve_desc(&d, desc);
    if (r != ADV_OK)
        return r;
    uint32_t count = adv_mip_level_count(level0->width, level0->height);
    if (level >= count) {
        adv_logf(ADV_LOG_ERROR, "mipmap: level %u of a %u x %u image: it has levels 0 to %u", level,
                 level0->width, level0->height, count - 1);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (level == 0)
        return copy_image(dst, level0, d.allocator);
    job j;
    if ((r = job_init(&j, level0, &d, level)) != ADV_OK)
        return r;
    r = init_level(dst, &j, level, level0->type);
    adv_image* dsts[ADV_MIP_MAX_LEVELS] = { 0 };
    dsts[level] = dst;
    if (r == ADV_OK && d.filter == ADV_MIP_FILTER_BOX)
        box_run(&j, level, dsts);
    else if (r == ADV_OK)
        r = filter_level(&j, dst);
    job_deinit(&j);
    if (r != ADV_OK)
        adv_image_deinit(dst);
    return r;
}

void adv_mip_chain_deinit(adv_mip_chain* chain)
{
    ADV_ASSERT(chain);
    for (uint32_t k = 0; k < ADV_MIP_MAX_LEVELS; k++)
        adv_image_deinit(&chain->levels[k]);
    memset(chain, 0, sizeof *chain);
}
