/* advgl_image: Porter-Duff compositing, blend equations and transitions on the CPU (see
 * advgl/composite.h). The premultiplied 8-bit operators are the fast path: four channels of a
 * pixel in one 32-bit word, two at a time per multiply (pixman's arithmetic), in loops without
 * branches that the compiler vectorises. */
#include <advgl/composite.h>

#include <math.h>
#include <string.h>

/* ---- names and the factor table ------------------------------------------------------- */

static const char* const op_names[ADV_COMPOSITE_OP_COUNT] = {
    "over", "clear",   "src",  "dst",      "dst-over", "in",  "dst-in",
    "out",  "dst-out", "atop", "dst-atop", "xor",      "plus"
};

static const adv_composite_factor op_table[ADV_COMPOSITE_OP_COUNT][2] = {
    [ADV_COMPOSITE_OVER] = { ADV_FACTOR_ONE, ADV_FACTOR_ONE_MINUS_SRC_ALPHA },
    [ADV_COMPOSITE_CLEAR] = { ADV_FACTOR_ZERO, ADV_FACTOR_ZERO },
    [ADV_COMPOSITE_SRC] = { ADV_FACTOR_ONE, ADV_FACTOR_ZERO },
    [ADV_COMPOSITE_DST] = { ADV_FACTOR_ZERO, ADV_FACTOR_ONE },
    [ADV_COMPOSITE_DST_OVER] = { ADV_FACTOR_ONE_MINUS_DST_ALPHA, ADV_FACTOR_ONE },
    [ADV_COMPOSITE_IN] = { ADV_FACTOR_DST_ALPHA, ADV_FACTOR_ZERO },
    [ADV_COMPOSITE_DST_IN] = { ADV_FACTOR_ZERO, ADV_FACTOR_SRC_ALPHA },
    [ADV_COMPOSITE_OUT] = { ADV_FACTOR_ONE_MINUS_DST_ALPHA, ADV_FACTOR_ZERO },
    [ADV_COMPOSITE_DST_OUT] = { ADV_FACTOR_ZERO, ADV_FACTOR_ONE_MINUS_SRC_ALPHA },
    [ADV_COMPOSITE_ATOP] = { ADV_FACTOR_DST_ALPHA, ADV_FACTOR_ONE_MINUS_SRC_ALPHA },
    [ADV_COMPOSITE_DST_ATOP] = { ADV_FACTOR_ONE_MINUS_DST_ALPHA, ADV_FACTOR_SRC_ALPHA },
    [ADV_COMPOSITE_XOR] = { ADV_FACTOR_ONE_MINUS_DST_ALPHA, ADV_FACTOR_ONE_MINUS_SRC_ALPHA },
    [ADV_COMPOSITE_PLUS] = { ADV_FACTOR_ONE, ADV_FACTOR_ONE },
};

/* Exact match, or with '_' for '-'. */
static bool name_is(const char* name, const char* want)
{
    for (; *name && *want; name++, want++)
        if (*name != *want && !(*name == '_' && *want == '-'))
            return false;
    return *name == *want;
}

/* The index of name in names[0 .. count), or -1. */
static int find_name(const char* const* names, int count, const char* name)
{
    ADV_ASSERT(name);
    for (int i = 0; i < count; i++)
        if (name_is(name, names[i]))
            return i;
    return -1;
}

const char* adv_composite_op_name(adv_composite_op op)
{
    return (unsigned)op < ADV_COMPOSITE_OP_COUNT ? op_names[op] : "?";
}

bool adv_composite_op_parse(adv_composite_op* op, const char* name)
{
    ADV_ASSERT(op);
    int i = find_name(op_names, ADV_COMPOSITE_OP_COUNT, name);
    if (i >= 0)
        *op = (adv_composite_op)i;
    return i >= 0;
}

void adv_composite_op_factors(adv_composite_op op, adv_composite_factor* fa,
                              adv_composite_factor* fb)
{
    ADV_ASSERT((unsigned)op < ADV_COMPOSITE_OP_COUNT && fa && fb);
    *fa = op_table[op][0];
    *fb = op_table[op][1];
}

const char* adv_composite_factor_name(adv_composite_factor f)
{
    static const char* const names[] = { "GL_ZERO",      "GL_ONE",
                                         "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA",
                                         "GL_DST_ALPHA", "GL_ONE_MINUS_DST_ALPHA" };
    return (unsigned)f < sizeof names / sizeof names[0] ? names[f] : "?";
}

/* ---- shapes ----------------------------------------------------------------------------- */

static adv_result check_pair(const char* who, const adv_image* dst, const char* dst_name,
                             const adv_image* src, const char* src_name, bool rgba)
{
    ADV_ASSERT(dst && src && dst->pixels && src->pixels);
    if ((rgba && (dst->channels != 4 || src->channels != 4)) || dst->channels != src->channels) {
        adv_logf(ADV_LOG_ERROR, "%s: %s has %u channels and %s %u; %s", who, src_name,
                 src->channels, dst_name, dst->channels,
                 rgba ? "both must be RGBA (4)" : "they must be equal");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (dst->type != src->type) {
        adv_logf(ADV_LOG_ERROR, "%s: %s is %s but %s is %s", who, src_name,
                 src->type == ADV_PIXEL_F32 ? "float" : "8-bit", dst_name,
                 dst->type == ADV_PIXEL_F32 ? "float" : "8-bit");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (dst->width != src->width || dst->height != src->height) {
        adv_logf(ADV_LOG_ERROR, "%s: %s is %ux%u but %s is %ux%u", who, src_name, src->width,
                 src->height, dst_name, dst->width, dst->height);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return ADV_OK;
}

/* ---- premultiplied 8-bit: four channels per word ---------------------------------------- */

typedef uint32_t __attribute__((may_alias)) px32;

#define RB 0x00ff00ffu

/* Each byte of x times f / 255 (f 0..255), rounded to nearest: (v * f + 128) * 257 >> 16 on
 * two bytes at a time. */
static inline uint32_t mul8x4(uint32_t x, uint32_t f)
{
    uint32_t lo = (x & RB) * f + 0x00800080u;
    lo = ((lo + ((lo >> 8) & RB)) >> 8) & RB;
    uint32_t hi = ((x >> 8) & RB) * f + 0x00800080u;
    hi = (hi + ((hi >> 8) & RB)) & ~RB;
    return lo | hi;
}

/* Byte-wise x + y, saturated at 255. */
static inline uint32_t add8x4(uint32_t x, uint32_t y)
{
    uint32_t lo = (x & RB) + (y & RB);
    uint32_t hi = ((x >> 8) & RB) + ((y >> 8) & RB);
    lo = (lo | (((lo >> 8) & 0x00010001u) * 0xffu)) & RB;
    hi = (hi | (((hi >> 8) & 0x00010001u) * 0xffu)) & RB;
    return lo | (hi << 8);
}

/* Four pixels at a time with the compilers' vector extensions (SSE2 on x86-64, NEON on ARM, as
 * the target has), in two halves of eight 16-bit lanes (two pixels): a product x f rounds as
 * mul8x4 does ((x f + 128) * 257 >> 16, which equals (t + (t >> 8)) >> 8 for every 16-bit t),
 * a sum saturates at 255. So both paths give the same bytes (and pixman's). The alphas are
 * broadcast within 16-bit lanes (SSE2 has no byte shuffle). On x86-64 the steps that have one
 * SSE2 instruction use it (pmulhuw, pminsw, packuswb). Without __builtin_shufflevector (GCC
 * before 12), or big-endian, the word loop does all. */
#ifndef ADV_COMPOSITE_PORTABLE /* to check the other paths: 1 no SSE2, 2 no vectors either */
#define ADV_COMPOSITE_PORTABLE 0
#endif
#if defined(__has_builtin) && defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
#if __has_builtin(__builtin_shufflevector) && ADV_COMPOSITE_PORTABLE < 2
#define ADV_COMPOSITE_VECTOR 1
#endif
#endif
#if defined(__SSE2__) && ADV_COMPOSITE_PORTABLE == 0
#define ADV_COMPOSITE_SSE2 1
#endif

#ifdef ADV_COMPOSITE_VECTOR
#ifdef ADV_COMPOSITE_SSE2
#include <emmintrin.h>
#endif
typedef uint8_t v16u8 __attribute__((vector_size(16)));
typedef uint16_t v8u16 __attribute__((vector_size(16)));
typedef int16_t v8i16 __attribute__((vector_size(16)));

/* bytes 0-7 / 8-15 widened to 16-bit lanes (interleaved with zeros: punpck[lh]bw) */
static inline v8u16 v_lo(v16u8 x)
{
    return (v8u16)__builtin_shufflevector(x, (v16u8){ 0 }, 0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5,
                                          21, 6, 22, 7, 23);
}
static inline v8u16 v_hi(v16u8 x)
{
    return (v8u16)__builtin_shufflevector(x, (v16u8){ 0 }, 8, 24, 9, 25, 10, 26, 11, 27, 12, 28,
                                          13, 29, 14, 30, 15, 31);
}
/* lanes of 0..255 back to bytes */
static inline v16u8 v_pack(v8u16 lo, v8u16 hi)
{
#ifdef ADV_COMPOSITE_SSE2
    return (v16u8)_mm_packus_epi16((__m128i)lo, (__m128i)hi);
#else
    return __builtin_shufflevector((v16u8)lo, (v16u8)hi, 0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20,
                                   22, 24, 26, 28, 30);
#endif
}
static inline v8u16 v_alpha(v8u16 x) { return __builtin_shufflevector(x, x, 3, 3, 3, 3, 7, 7, 7, 7); }
static inline v8u16 v_inv(v8u16 f) { return (v8u16){ 255, 255, 255, 255, 255, 255, 255, 255 } - f; }
/* x f / 255, rounded */
static inline v8u16 v_mul(v8u16 x, v8u16 f)
{
    v8u16 t = x * f + 128;
#ifdef ADV_COMPOSITE_SSE2
    return (v8u16)_mm_mulhi_epu16((__m128i)t, _mm_set1_epi16(257));
#else
    return (t + (t >> 8)) >> 8;
#endif
}
/* x + y saturated at 255 (the lanes hold at most 510, so a signed minimum will do) */
static inline v8u16 v_add(v8u16 x, v8u16 y)
{
    v8u16 t = x + y;
#ifdef ADV_COMPOSITE_SSE2
    return (v8u16)_mm_min_epi16((__m128i)t, _mm_set1_epi16(255));
#else
    v8u16 over = (v8u16)((v8i16)t > 255);
    return (t & ~over) | (over & 255);
#endif
}
#endif

static inline uint32_t inv8(uint32_t f) { return 255u - f; }

/* The alpha byte of an RGBA pixel read as a word: the last byte in memory. */
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
#define WORD_ALPHA(x) ((x) & 0xffu)
#else
#define WORD_ALPHA(x) ((x) >> 24)
#endif

/* One loop per operator, so each has no branch; a = source, b = destination, sa and da their
 * alphas. EXPR is written once, with MUL, ADD and INV standing for the vector or the word
 * helpers (in the word form, RGBA in memory is A << 24 of a little-endian word). */
#define OP_WORD(EXPR, i)                                                                           \
    do {                                                                                           \
        uint32_t a = s[i], b = d[i], sa = WORD_ALPHA(a), da = WORD_ALPHA(b);                       \
        (void)sa;                                                                                  \
        (void)da;                                                                                  \
        d[i] = EXPR(mul8x4, add8x4, inv8);                                                         \
    } while (0)

#ifdef ADV_COMPOSITE_VECTOR
#define OP_LOOP(NAME, EXPR)                                                                        \
    static void NAME(px32* restrict d, const px32* restrict s, size_t n)                           \
    {                                                                                              \
        size_t i = 0;                                                                              \
        for (; i + 4 <= n; i += 4) {                                                               \
            v16u8 x, y;                                                                            \
            memcpy(&x, (const void*)(s + i), 16);                                                  \
            memcpy(&y, (const void*)(d + i), 16);                                                  \
            v8u16 r[2];                                                                            \
            for (int h = 0; h < 2; h++) {                                                          \
                v8u16 a = h ? v_hi(x) : v_lo(x), b = h ? v_hi(y) : v_lo(y);                        \
                v8u16 sa = v_alpha(a), da = v_alpha(b);                                            \
                (void)sa;                                                                          \
                (void)da;                                                                          \
                r[h] = EXPR(v_mul, v_add, v_inv);                                                  \
            }                                                                                      \
            v16u8 out = v_pack(r[0], r[1]);                                                        \
            memcpy((void*)(d + i), &out, 16);                                                      \
        }                                                                                          \
        for (; i < n; i++)                                                                         \
            OP_WORD(EXPR, i);                                                                      \
    }
#else
#define OP_LOOP(NAME, EXPR)                                                                        \
    static void NAME(px32* restrict d, const px32* restrict s, size_t n)                           \
    {                                                                                              \
        for (size_t i = 0; i < n; i++)                                                             \
            OP_WORD(EXPR, i);                                                                      \
    }
#endif

#define E_OVER(MUL, ADD, INV) ADD(a, MUL(b, INV(sa)))
#define E_DST_OVER(MUL, ADD, INV) ADD(MUL(a, INV(da)), b)
#define E_IN(MUL, ADD, INV) MUL(a, da)
#define E_DST_IN(MUL, ADD, INV) MUL(b, sa)
#define E_OUT(MUL, ADD, INV) MUL(a, INV(da))
#define E_DST_OUT(MUL, ADD, INV) MUL(b, INV(sa))
#define E_ATOP(MUL, ADD, INV) ADD(MUL(a, da), MUL(b, INV(sa)))
#define E_DST_ATOP(MUL, ADD, INV) ADD(MUL(a, INV(da)), MUL(b, sa))
#define E_XOR(MUL, ADD, INV) ADD(MUL(a, INV(da)), MUL(b, INV(sa)))
#define E_PLUS(MUL, ADD, INV) ADD(a, b)
OP_LOOP(u8_over, E_OVER)
OP_LOOP(u8_dst_over, E_DST_OVER)
OP_LOOP(u8_in, E_IN)
OP_LOOP(u8_dst_in, E_DST_IN)
OP_LOOP(u8_out, E_OUT)
OP_LOOP(u8_dst_out, E_DST_OUT)
OP_LOOP(u8_atop, E_ATOP)
OP_LOOP(u8_dst_atop, E_DST_ATOP)
OP_LOOP(u8_xor, E_XOR)

/* plus needs no alphas: sixteen saturated byte additions at a time */
static void u8_plus(px32* restrict d, const px32* restrict s, size_t n)
{
    size_t i = 0;
#ifdef ADV_COMPOSITE_VECTOR
    for (; i + 4 <= n; i += 4) {
        v16u8 x, y;
        memcpy(&x, (const void*)(s + i), 16);
        memcpy(&y, (const void*)(d + i), 16);
#ifdef ADV_COMPOSITE_SSE2
        v16u8 t = (v16u8)_mm_adds_epu8((__m128i)x, (__m128i)y);
#else
        v16u8 t = x + y;
        t |= (v16u8)(t < x); /* wrapped: 0xff */
#endif
        memcpy((void*)(d + i), &t, 16);
    }
#endif
    for (; i < n; i++)
        OP_WORD(E_PLUS, i);
}

static void u8_clear(px32* restrict d, const px32* restrict s, size_t n)
{
    (void)s;
    memset((void*)d, 0, n * 4);
}
static void u8_src(px32* restrict d, const px32* restrict s, size_t n)
{
    memcpy((void*)d, (const void*)s, n * 4);
}
static void u8_dst(px32* restrict d, const px32* restrict s, size_t n)
{
    (void)d, (void)s, (void)n;
}

typedef void (*u8_span_fn)(px32* restrict, const px32* restrict, size_t);
static const u8_span_fn u8_spans[ADV_COMPOSITE_OP_COUNT] = {
    [ADV_COMPOSITE_OVER] = u8_over,         [ADV_COMPOSITE_CLEAR] = u8_clear,
    [ADV_COMPOSITE_SRC] = u8_src,           [ADV_COMPOSITE_DST] = u8_dst,
    [ADV_COMPOSITE_DST_OVER] = u8_dst_over, [ADV_COMPOSITE_IN] = u8_in,
    [ADV_COMPOSITE_DST_IN] = u8_dst_in,     [ADV_COMPOSITE_OUT] = u8_out,
    [ADV_COMPOSITE_DST_OUT] = u8_dst_out,   [ADV_COMPOSITE_ATOP] = u8_atop,
    [ADV_COMPOSITE_DST_ATOP] = u8_dst_atop, [ADV_COMPOSITE_XOR] = u8_xor,
    [ADV_COMPOSITE_PLUS] = u8_plus,
};

/* ---- the formula, per pixel ------------------------------------------------------------ */

void adv_composite_pixel(double out[4], const double a[4], const double b[4], adv_composite_op op,
                         adv_composite_alpha alpha)
{
    ADV_ASSERT((unsigned)op < ADV_COMPOSITE_OP_COUNT);
    double pa[4], pb[4], r[4];
    bool straight = alpha == ADV_COMPOSITE_STRAIGHT;
    for (int c = 0; c < 4; c++) {
        pa[c] = straight && c < 3 ? a[c] * a[3] : a[c];
        pb[c] = straight && c < 3 ? b[c] * b[3] : b[c];
    }
    double sa = pa[3], da = pb[3];
    double f[2];
    for (int k = 0; k < 2; k++) {
        switch (op_table[op][k]) {
        case ADV_FACTOR_ONE: f[k] = 1; break;
        case ADV_FACTOR_SRC_ALPHA: f[k] = sa; break;
        case ADV_FACTOR_ONE_MINUS_SRC_ALPHA: f[k] = 1 - sa; break;
        case ADV_FACTOR_DST_ALPHA: f[k] = da; break;
        case ADV_FACTOR_ONE_MINUS_DST_ALPHA: f[k] = 1 - da; break;
        default: f[k] = 0; break;
        }
    }
    for (int c = 0; c < 4; c++) {
        r[c] = f[0] * pa[c] + f[1] * pb[c];
        if (op == ADV_COMPOSITE_PLUS && r[c] > 1)
            r[c] = 1;
    }
    if (straight) {
        for (int c = 0; c < 3; c++)
            r[c] = r[3] > 0 ? r[c] / r[3] : 0;
        if (r[3] <= 0)
            r[3] = 0;
    }
    memcpy(out, r, sizeof r);
}

static uint8_t to_u8(double v)
{
    return v <= 0 ? 0 : v >= 1 ? 255 : (uint8_t)(v * 255.0 + 0.5);
}

/* Straight 8-bit and every float image: per pixel, in double (float images) or through
 * the formula with one rounding at the end (8-bit). */
static void composite_slow(adv_image* dst, const adv_image* src, adv_composite_op op,
                           adv_composite_alpha alpha)
{
    for (uint32_t y = 0; y < dst->height; y++) {
        if (dst->type == ADV_PIXEL_U8) {
            uint8_t* d = adv_image_row_u8(dst, y);
            const uint8_t* s = adv_image_row_u8(src, y);
            for (uint32_t x = 0; x < dst->width; x++, d += 4, s += 4) {
                double a[4], b[4];
                for (int c = 0; c < 4; c++)
                    a[c] = s[c] / 255.0, b[c] = d[c] / 255.0;
                adv_composite_pixel(a, a, b, op, alpha);
                for (int c = 0; c < 4; c++)
                    d[c] = to_u8(a[c]);
            }
        } else {
            float* d = adv_image_row_f32(dst, y);
            const float* s = adv_image_row_f32(src, y);
            for (uint32_t x = 0; x < dst->width; x++, d += 4, s += 4) {
                double a[4], b[4];
                for (int c = 0; c < 4; c++)
                    a[c] = s[c], b[c] = d[c];
                adv_composite_pixel(a, a, b, op, alpha);
                for (int c = 0; c < 4; c++)
                    d[c] = (float)a[c];
            }
        }
    }
}

adv_result adv_composite_images(adv_image* dst, const adv_image* src,
                                const adv_composite_desc* desc)
{
    adv_composite_desc dd = desc ? *desc : (adv_composite_desc){ 0 };
    const char* sn = dd.src_name ? dd.src_name : "source";
    const char* dn = dd.dst_name ? dd.dst_name : "destination";
    if ((unsigned)dd.op >= ADV_COMPOSITE_OP_COUNT ||
        (unsigned)dd.alpha > ADV_COMPOSITE_STRAIGHT) {
        adv_logf(ADV_LOG_ERROR, "adv_composite_images: desc.%s %d is out of range",
                 (unsigned)dd.op >= ADV_COMPOSITE_OP_COUNT ? "op" : "alpha",
                 (unsigned)dd.op >= ADV_COMPOSITE_OP_COUNT ? (int)dd.op : (int)dd.alpha);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_result r = check_pair("adv_composite_images", dst, dn, src, sn, true);
    if (r != ADV_OK)
        return r;
    if (dst->type != ADV_PIXEL_U8 || dd.alpha == ADV_COMPOSITE_STRAIGHT) {
        composite_slow(dst, src, dd.op, dd.alpha);
        return ADV_OK;
    }
    size_t row = (size_t)dst->width * 4;
    if (dst->stride == row && src->stride == row) {
        u8_spans[dd.op]((px32*)dst->pixels, (const px32*)src->pixels,
                        (size_t)dst->width * dst->height);
        return ADV_OK;
    }
    for (uint32_t y = 0; y < dst->height; y++)
        u8_spans[dd.op]((px32*)(void*)adv_image_row_u8(dst, y),
                        (const px32*)(const void*)adv_image_row_u8(src, y), dst->width);
    return ADV_OK;
}

void adv_image_premultiply(adv_image* img)
{
    ADV_ASSERT(img && (img->channels == 4 || img->channels == 2));
    const uint32_t n = img->channels, a = n - 1; /* alpha last, the colour before it */
    for (uint32_t y = 0; y < img->height; y++) {
        if (img->type == ADV_PIXEL_U8) {
            uint8_t* p = adv_image_row_u8(img, y);
            for (uint32_t x = 0; x < img->width; x++, p += n)
                for (uint32_t c = 0; c < a; c++) {
                    uint32_t t = (uint32_t)p[c] * p[a] + 128u;
                    p[c] = (uint8_t)((t + (t >> 8)) >> 8);
                }
        } else {
            float* p = adv_image_row_f32(img, y);
            for (uint32_t x = 0; x < img->width; x++, p += n)
                for (uint32_t c = 0; c < a; c++)
                    p[c] *= p[a];
        }
    }
}

void adv_image_unpremultiply(adv_image* img)
{
    ADV_ASSERT(img && img->channels == 4);
    for (uint32_t y = 0; y < img->height; y++) {
        if (img->type == ADV_PIXEL_U8) {
            uint8_t* p = adv_image_row_u8(img, y);
            for (uint32_t x = 0; x < img->width; x++, p += 4)
                for (int c = 0; c < 3; c++) {
                    uint32_t v = p[3] ? ((uint32_t)p[c] * 255u + p[3] / 2u) / p[3] : 0;
                    p[c] = (uint8_t)(v > 255 ? 255 : v);
                }
        } else {
            float* p = adv_image_row_f32(img, y);
            for (uint32_t x = 0; x < img->width; x++, p += 4)
                for (int c = 0; c < 3; c++)
                    p[c] = p[3] != 0 ? p[c] / p[3] : 0;
        }
    }
}

/* ---- blend equations ------------------------------------------------------------------- */

static const char* const mode_names[ADV_BLEND_MODE_COUNT] = {
    "alpha",          "add",      "multiply",       "screen",         "min",
    "max",            "subtract", "reverse-subtract", "constant-color", "constant-alpha",
    "xor",            "and",      "or"
};

static const char* const mode_formulas[ADV_BLEND_MODE_COUNT] = {
    "S * aS + D * (1 - aS)",
    "S + D",
    "S * D",
    "S + D - S * D",
    "min(S, D)",
    "max(S, D)",
    "S - D",
    "D - S",
    "S * C + D * (1 - C)",
    "S * aC + D * (1 - aC)",
    "S ^ D (bits)",
    "S & D (bits)",
    "S | D (bits)",
};

const char* adv_blend_mode_name(adv_blend_mode m)
{
    return (unsigned)m < ADV_BLEND_MODE_COUNT ? mode_names[m] : "?";
}

const char* adv_blend_mode_formula(adv_blend_mode m)
{
    return (unsigned)m < ADV_BLEND_MODE_COUNT ? mode_formulas[m] : "?";
}

bool adv_blend_mode_parse(adv_blend_mode* m, const char* name)
{
    ADV_ASSERT(m);
    int i = find_name(mode_names, ADV_BLEND_MODE_COUNT, name);
    if (i >= 0)
        *m = (adv_blend_mode)i;
    return i >= 0;
}

bool adv_blend_mode_is_logic(adv_blend_mode m)
{
    return m == ADV_BLEND_LOGIC_XOR || m == ADV_BLEND_LOGIC_AND || m == ADV_BLEND_LOGIC_OR;
}

static uint32_t bits8(float v)
{
    return v <= 0 ? 0u : v >= 1 ? 255u : (uint32_t)(v * 255.0f + 0.5f);
}

void adv_blend_pixel(float out[4], const float s[4], const float d[4], adv_blend_mode m,
                     const float constant[4])
{
    float r[4];
    for (int c = 0; c < 4; c++) {
        float S = s[c], D = d[c];
        switch (m) {
        case ADV_BLEND_ADD: r[c] = S + D; break;
        case ADV_BLEND_MULTIPLY: r[c] = S * D; break;
        case ADV_BLEND_SCREEN: r[c] = S + D * (1 - S); break;
        case ADV_BLEND_MIN: r[c] = S < D ? S : D; break;
        case ADV_BLEND_MAX: r[c] = S > D ? S : D; break;
        case ADV_BLEND_SUBTRACT: r[c] = S - D; break;
        case ADV_BLEND_REVERSE_SUBTRACT: r[c] = D - S; break;
        case ADV_BLEND_CONSTANT_COLOR: r[c] = S * constant[c] + D * (1 - constant[c]); break;
        case ADV_BLEND_CONSTANT_ALPHA: r[c] = S * constant[3] + D * (1 - constant[3]); break;
        case ADV_BLEND_LOGIC_XOR: r[c] = (float)(bits8(S) ^ bits8(D)) / 255.0f; break;
        case ADV_BLEND_LOGIC_AND: r[c] = (float)(bits8(S) & bits8(D)) / 255.0f; break;
        case ADV_BLEND_LOGIC_OR: r[c] = (float)(bits8(S) | bits8(D)) / 255.0f; break;
        default: r[c] = S * s[3] + D * (1 - s[3]); break;
        }
    }
    memcpy(out, r, sizeof r);
}

adv_result adv_blend_images(adv_image* dst, const adv_image* src, const adv_blend_desc* desc)
{
    adv_blend_desc dd = desc ? *desc : (adv_blend_desc){ 0 };
    if ((unsigned)dd.mode >= ADV_BLEND_MODE_COUNT) {
        adv_logf(ADV_LOG_ERROR, "adv_blend_images: desc.mode %d is out of range", (int)dd.mode);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_result r = check_pair("adv_blend_images", dst, "destination", src, "source", true);
    if (r != ADV_OK)
        return r;
    if (dst->type == ADV_PIXEL_F32 && adv_blend_mode_is_logic(dd.mode)) {
        adv_logf(ADV_LOG_ERROR, "adv_blend_images: the logic mode '%s' needs 8-bit images",
                 adv_blend_mode_name(dd.mode));
        return ADV_ERR_INVALID_ARGUMENT;
    }
    for (uint32_t y = 0; y < dst->height; y++)
        for (uint32_t x = 0; x < dst->width; x++) {
            float s[4], d[4];
            if (dst->type == ADV_PIXEL_F32) {
                float* dp = adv_image_row_f32(dst, y) + 4 * (size_t)x;
                memcpy(s, adv_image_row_f32(src, y) + 4 * (size_t)x, sizeof s);
                memcpy(d, dp, sizeof d);
                adv_blend_pixel(dp, s, d, dd.mode, dd.constant);
            } else {
                uint8_t* dp = adv_image_row_u8(dst, y) + 4 * (size_t)x;
                const uint8_t* sp = adv_image_row_u8(src, y) + 4 * (size_t)x;
                for (int c = 0; c < 4; c++)
                    s[c] = sp[c] / 255.0f, d[c] = dp[c] / 255.0f;
                adv_blend_pixel(d, s, d, dd.mode, dd.constant);
                for (int c = 0; c < 4; c++)
                    dp[c] = (uint8_t)bits8(d[c]);
            }
        }
    return ADV_OK;
}

/* ---- transitions ----------------------------------------------------------------------- */

static const char* const transition_names[ADV_TRANSITION_KIND_COUNT] = { "dissolve", "wipe",
                                                                         "fade", "stencil" };

const char* adv_transition_name(adv_transition_kind k)
{
    return (unsigned)k < ADV_TRANSITION_KIND_COUNT ? transition_names[k] : "?";
}

bool adv_transition_parse(adv_transition_kind* k, const char* name)
{
    ADV_ASSERT(k);
    int i = find_name(transition_names, ADV_TRANSITION_KIND_COUNT, name);
    if (i >= 0)
        *k = (adv_transition_kind)i;
    return i >= 0;
}

void adv_transition_wipe_line(float line[3], float angle, uint32_t width, uint32_t height)
{
    /* between the extreme corners' positions along the direction */
    float a = angle * (3.14159265358979f / 180.0f);
    float cx = cosf(a), cy = sinf(a);
    float lo = fminf(0.0f, cx * (float)width) + fminf(0.0f, cy * (float)height);
    float hi = fmaxf(0.0f, cx * (float)width) + fmaxf(0.0f, cy * (float)height);
    line[0] = cx / (hi - lo);
    line[1] = cy / (hi - lo);
    line[2] = -lo / (hi - lo);
}

static float wipe_weight(const float line[3], float softness, uint32_t x, uint32_t y, float t)
{
    float s = line[0] * ((float)x + 0.5f) + line[1] * ((float)y + 0.5f) + line[2];
    if (softness <= 0)
        return s <= t ? 1.0f : 0.0f;
    float w = (t * (1.0f + softness) - s) / softness;
    return w < 0 ? 0 : w > 1 ? 1 : w;
}

float adv_transition_weight(const adv_transition_desc* desc, uint32_t x, uint32_t y,
                            uint32_t width, uint32_t height, float t)
{
    ADV_ASSERT(desc);
    if (desc->kind != ADV_TRANSITION_WIPE)
        return t;
    float line[3];
    adv_transition_wipe_line(line, desc->angle, width, height);
    return wipe_weight(line, desc->softness, x, y, t);
}

/* (1 - w) a + w b: exactly a at w = 0 and b at w = 1. */
static float mixf(float a, float b, float w) { return (1.0f - w) * a + w * b; }

adv_result adv_transition_check(const char* who, float t, const adv_transition_desc* desc)
{
    adv_transition_desc d = desc ? *desc : (adv_transition_desc){ 0 };
    const char* bad = NULL;
    if ((unsigned)d.kind >= ADV_TRANSITION_KIND_COUNT)
        bad = "kind";
    else if (!isfinite(d.angle))
        bad = "angle";
    else if (!(d.softness >= 0 && d.softness <= 1))
        bad = "softness";
    else
        for (int c = 0; c < 4; c++)
            if (!isfinite(d.color[c]))
                bad = "color";
    if (bad) {
        adv_logf(ADV_LOG_ERROR, "%s: desc.%s is out of range", who, bad);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (!(t >= 0 && t <= 1)) {
        adv_logf(ADV_LOG_ERROR, "%s: t = %g is outside [0, 1]", who, (double)t);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return ADV_OK;
}

static adv_result check_transition(const adv_image* a, const adv_image* b, float t,
                                   const adv_transition_desc* d)
{
    adv_result r = adv_transition_check("adv_transition_images", t, d);
    if (r != ADV_OK)
        return r;
    return check_pair("adv_transition_images", b, d->b_name ? d->b_name : "B", a,
                      d->a_name ? d->a_name : "A", false);
}

adv_result adv_transition_images(adv_image* dst, const adv_image* a, const adv_image* b, float t,
                                 const adv_transition_desc* desc)
{
    ADV_ASSERT(dst);
    *dst = (adv_image){ 0 };
    adv_transition_desc d = desc ? *desc : (adv_transition_desc){ 0 };
    adv_result r = check_transition(a, b, t, &d);
    if (r != ADV_OK)
        return r;
    adv_image mask = { 0 };
    if (d.kind == ADV_TRANSITION_STENCIL) {
        adv_image thresholds = { 0 };
        r = adv_dissolve_thresholds(&thresholds, a->width, a->height, &d.stencil);
        if (r == ADV_OK)
            r = adv_dissolve_mask(&mask, &thresholds, t, NULL);
        adv_image_deinit(&thresholds);
        if (r != ADV_OK)
            return r;
    }
    r = adv_image_init(dst, a->width, a->height, a->channels, a->type, a->allocator);
    if (r != ADV_OK) {
        adv_image_deinit(&mask);
        return r;
    }
    bool u8 = a->type == ADV_PIXEL_U8;
    float scale = u8 ? 255.0f : 1.0f, color[4];
    for (int c = 0; c < 4; c++)
        color[c] = d.color[c] * scale;
    uint32_t n = a->channels;
    float line[3];
    adv_transition_wipe_line(line, d.angle, a->width, a->height);
    for (uint32_t y = 0; y < a->height; y++)
        for (uint32_t x = 0; x < a->width; x++) {
            float w = d.kind == ADV_TRANSITION_STENCIL
                          ? (adv_image_row_u8(&mask, y)[x] ? 1.0f : 0.0f)
                          : d.kind == ADV_TRANSITION_WIPE ? wipe_weight(line, d.softness, x, y, t)
                                                          : t;
            for (uint32_t c = 0; c < n; c++) {
                size_t i = (size_t)x * n + c;
                float va = u8 ? adv_image_row_u8(a, y)[i] : adv_image_row_f32(a, y)[i];
                float vb = u8 ? adv_image_row_u8(b, y)[i] : adv_image_row_f32(b, y)[i];
                float v;
                if (d.kind == ADV_TRANSITION_FADE) {
                    /* the colour's channel c of an n-channel image: grey takes red, and a
                       grey+alpha's second channel is alpha */
                    float k = color[n == 2 && c == 1 ? 3 : c];
                    v = t < 0.5f ? mixf(va, k, 2.0f * t) : mixf(k, vb, 2.0f * t - 1.0f);
                } else {
                    v = mixf(va, vb, w);
                }
                if (u8)
                    adv_image_row_u8(dst, y)[i] =
                        (uint8_t)(v <= 0 ? 0 : v >= 255 ? 255 : (uint32_t)(v + 0.5f));
                else
                    adv_image_row_f32(dst, y)[i] = v;
            }
        }
    adv_image_deinit(&mask);
    return ADV_OK;
}
