/* advgl_io: PNG files through libspng -- bounded reads with named errors, and one row
 * streaming encoder that the whole-image writer also uses. */
#include <advgl/atomic_file.h>
#include <advgl/png.h>

#include <errno.h>
#include <spng.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DEFAULT_MAX_PIXELS    ((uint64_t)1 << 28)
#define DEFAULT_MAX_DIMENSION ((uint32_t)1 << 20)
#define PNG_MAX_DIMENSION     0x7fffffffu /* 2^31 - 1, the PNG specification's limit */

/* Ancillary chunks (text, ICC profiles, Exif) are kept by libspng; these bounds keep a file
 * of huge or highly compressed ones from costing more than a few tens of megabytes. Larger
 * chunks are skipped by libspng; decompressed data beyond the cache is ADV_ERR_LIMIT. */
#define CHUNK_SIZE_LIMIT  ((size_t)16 << 20)
#define CHUNK_CACHE_LIMIT ((size_t)64 << 20)

static const uint8_t png_signature[8] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n' };

/* ==== reading ============================================================================ */

/* The encoded file, for the checks libspng does not phrase for us: the signature, and the
 * chunk at fault after a truncation or CRC error. Exactly one of data and fp is set. */
typedef struct source {
    const uint8_t* data;
    FILE* fp;
    uint64_t size;
} source;

/* Up to n bytes at offset; returns how many were read. */
static size_t source_read(const source* src, uint64_t offset, void* buf, size_t n)
{
    if (offset >= src->size)
        return 0;
    if (n > src->size - offset)
        n = (size_t)(src->size - offset);
    if (src->data) {
        memcpy(buf, src->data + offset, n);
        return n;
    }
    if (offset > (uint64_t)INT64_MAX || fseeko(src->fp, (off_t)offset, SEEK_SET) != 0)
        return 0;
    return fread(buf, 1, n, src->fp);
}

static uint32_t be32(const uint8_t* p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* CRC-32 of PNG (ISO 3309). The table is built on the caller's stack when needed (the
 * IHDR check, error diagnosis): it is cheap, and a lazily filled static table would be a
 * data race between threads. */
static void crc_table_init(uint32_t table[256])
{
    for (uint32_t i = 0; i < 256; i++) {
        uint32_t c = i;
        for (int k = 0; k < 8; k++)
            c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
        table[i] = c;
    }
}

/* CRC of the type and data of the chunk at offset (length len); false if unreadable. */
static bool chunk_crc_ok(const source* src, const uint32_t table[256], uint64_t offset,
                         uint32_t len)
{
    uint8_t buf[4096];
    uint32_t crc = 0xffffffffu;
    uint64_t pos = offset + 4, end = offset + 8 + (uint64_t)len;
    while (pos < end) {
        size_t want = end - pos < sizeof buf ? (size_t)(end - pos) : sizeof buf;
        if (source_read(src, pos, buf, want) != want)
            return false;
        for (size_t i = 0; i < want; i++)
            crc = table[(crc ^ buf[i]) & 0xff] ^ (crc >> 8);
        pos += want;
    }
    uint8_t stored[4];
    return source_read(src, end, stored, 4) == 4 && (crc ^ 0xffffffffu) == be32(stored);
}

/* A chunk type for messages: its four letters, or hex when they are not letters. */
static void format_type(char out[12], const uint8_t t[4])
{
    bool letters = true;
    for (int i = 0; i < 4; i++)
        letters &= (t[i] >= 'A' && t[i] <= 'Z') || (t[i] >= 'a' && t[i] <= 'z');
    if (letters)
        snprintf(out, 12, "%c%c%c%c", t[0], t[1], t[2], t[3]);
    else
        snprintf(out, 12, "0x%02x%02x%02x%02x", t[0], t[1], t[2], t[3]);
}

/* Walk the chunk list and describe the first structural fault: a chunk cut short, the
 * file ending before IEND, or (when check_crc) a critical chunk whose CRC is wrong.
 * Returns false when the walk finds nothing, leaving the message to libspng's code. */
static bool describe_fault(const source* src, bool check_crc, char* msg, size_t msg_size)
{
    uint64_t offset = 8;
    char type[12] = "signature";
    uint32_t table[256];
    if (check_crc)
        crc_table_init(table);
    for (;;) {
        uint8_t header[8];
        if (offset == src->size) {
            snprintf(msg, msg_size, "truncated file (no IEND chunk after %s)", type);
            return true;
        }
        if (source_read(src, offset, header, 8) != 8) {
            snprintf(msg, msg_size, "truncated file (chunk header after %s)", type);
            return true;
        }
        uint32_t len = be32(header);
        format_type(type, header + 4);
        if (len > PNG_MAX_DIMENSION) {
            snprintf(msg, msg_size, "%s chunk length %u exceeds 2^31 - 1", type, len);
            return true;
        }
        if (offset + 12 + len > src->size) {
            snprintf(msg, msg_size, "truncated file (%s chunk)", type);
            return true;
        }
        /* An uppercase first letter marks a critical chunk; libspng discards ancillary
         * chunks with a bad CRC rather than fail, so they are not the fault. */
        bool critical = !(header[4] & 0x20);
        if (check_crc && critical && !chunk_crc_ok(src, table, offset, len)) {
            snprintf(msg, msg_size, "bad CRC in %s chunk", type);
            return true;
        }
        if (memcmp(header + 4, "IEND", 4) == 0)
            return false;
        offset += 12 + (uint64_t)len;
    }
}

/* Width and height from the raw IHDR, for messages about files libspng rejected. */
static bool raw_dimensions(const source* src, uint32_t* w, uint32_t* h)
{
    uint8_t b[24];
    if (source_read(src, 0, b, 24) != 24 || memcmp(b + 12, "IHDR", 4) != 0)
        return false;
    *w = be32(b + 16);
    *h = be32(b + 20);
    return true;
}

typedef struct read_limits {
    uint64_t max_pixels;
    uint32_t max_dimension;
} read_limits;

/* Log a libspng error in words that name the file and the fault; returns the result. */
static adv_result report_spng_error(const char* name, const source* src, int err,
                                    const read_limits* lim)
{
    char msg[160];
    uint32_t w = 0, h = 0;
    adv_result r = ADV_ERR_FORMAT;
    switch (err) {
    case SPNG_IO_ERROR:
        snprintf(msg, sizeof msg, "read error: %s", errno ? strerror(errno) : "unknown");
        r = ADV_ERR_IO;
        break;
    case SPNG_IO_EOF:
    case SPNG_EOF:
        if (!describe_fault(src, false, msg, sizeof msg))
            snprintf(msg, sizeof msg, "truncated file");
        break;
    case SPNG_ECHUNK_CRC:
        if (!describe_fault(src, true, msg, sizeof msg))
            snprintf(msg, sizeof msg, "bad chunk CRC");
        break;
    case SPNG_EUSER_WIDTH:
    case SPNG_EUSER_HEIGHT:
        raw_dimensions(src, &w, &h);
        snprintf(msg, sizeof msg, "dimensions %u x %u exceed the limit of %u pixels per side", w, h,
                 lim->max_dimension);
        r = ADV_ERR_LIMIT;
        break;
    case SPNG_EWIDTH:
    case SPNG_EHEIGHT:
        raw_dimensions(src, &w, &h);
        snprintf(msg, sizeof msg, "invalid dimensions %u x %u", w, h);
        break;
    case SPNG_EBIT_DEPTH:
    case SPNG_ECOLOR_TYPE: {
        uint8_t b[2] = { 0, 0 };
        source_read(src, 24, b, 2);
        snprintf(msg, sizeof msg, "invalid bit depth %u for color type %u", b[0], b[1]);
        break;
    }
    case SPNG_ECHUNK_LIMITS:
        snprintf(msg, sizeof msg,
                 "ancillary chunks exceed the limit of %zu bytes each, %zu bytes in total",
                 CHUNK_SIZE_LIMIT, CHUNK_CACHE_LIMIT);
        r = ADV_ERR_LIMIT;
        break;
    case SPNG_EOVERFLOW:
        snprintf(msg, sizeof msg, "image too large (%s)", spng_strerror(err));
        r = ADV_ERR_LIMIT;
        break;
    case SPNG_EMEM:
        snprintf(msg, sizeof msg, "out of memory while decoding");
        r = ADV_ERR_OUT_OF_MEMORY;
        break;
    case SPNG_EIDAT_TOO_SHORT:
        snprintf(msg, sizeof msg, "truncated image data (IDAT stream too short)");
        break;
    case SPNG_EFILTER: snprintf(msg, sizeof msg, "bad scanline filter type"); break;
    case SPNG_EZLIB:
    case SPNG_EIDAT_STREAM:
        snprintf(msg, sizeof msg, "bad zlib data (%s)", spng_strerror(err));
        break;
    default: snprintf(msg, sizeof msg, "malformed PNG (%s)", spng_strerror(err)); break;
    }
    adv_logf(ADV_LOG_ERROR, "%s: %s", name, msg);
    return r;
}

/* The signature (which libspng reports only as "end of stream" in a short file), and the
 * IHDR CRC. */
static adv_result check_header(const char* name, const source* src)
{
    uint8_t sig[8];
    size_t n = source_read(src, 0, sig, 8);
    if (n != (src->size < 8 ? src->size : 8)) { /* only files fail to read */
        adv_logf(ADV_LOG_ERROR, "%s: cannot read: %s", name, strerror(errno));
        return ADV_ERR_IO;
    }
    if (src->size == 0) {
        adv_logf(ADV_LOG_ERROR, "%s: empty file", name);
        return ADV_ERR_FORMAT;
    }
    if (memcmp(sig, png_signature, n) != 0) {
        adv_logf(ADV_LOG_ERROR, "%s: not a PNG file (bad signature)", name);
        return ADV_ERR_FORMAT;
    }
    if (n < 8) {
        adv_logf(ADV_LOG_ERROR, "%s: truncated file (signature)", name);
        return ADV_ERR_FORMAT;
    }
    /* libspng validates IHDR's fields before its CRC, so a damaged header would read as
     * "dimensions exceed the limit" or "invalid bit depth"; name the real fault first. */
    uint8_t ihdr[25];
    uint32_t table[256];
    if (source_read(src, 8, ihdr, 25) == 25 && be32(ihdr) == 13 &&
        memcmp(ihdr + 4, "IHDR", 4) == 0) {
        crc_table_init(table);
        if (!chunk_crc_ok(src, table, 8, 13)) {
            adv_logf(ADV_LOG_ERROR, "%s: bad CRC in IHDR chunk", name);
            return ADV_ERR_FORMAT;
        }
    }
    return ADV_OK;
}

/* How to decode: the libspng output format for the channel layout of png.h. */
typedef struct decode_plan {
    int fmt;
    int flags;
    uint32_t channels;
    bool wide; /* 16-bit samples, host-endian, to become F32 */
} decode_plan;

static decode_plan plan_decode(const struct spng_ihdr* ihdr, bool has_trns)
{
    bool wide = ihdr->bit_depth == 16;
    int trns = has_trns ? SPNG_DECODE_TRNS : 0;
    switch (ihdr->color_type) {
    case SPNG_COLOR_TYPE_GRAYSCALE:
        if (has_trns) /* a grey key colour becomes an alpha channel */
            return (decode_plan){ wide ? SPNG_FMT_GA16 : SPNG_FMT_GA8, trns, 2, wide };
        return (decode_plan){ wide ? SPNG_FMT_PNG : SPNG_FMT_G8, 0, 1, wide };
    case SPNG_COLOR_TYPE_GRAYSCALE_ALPHA: return (decode_plan){ SPNG_FMT_PNG, 0, 2, wide };
    case SPNG_COLOR_TYPE_TRUECOLOR:
        if (has_trns)
            return (decode_plan){ wide ? SPNG_FMT_RGBA16 : SPNG_FMT_RGBA8, trns, 4, wide };
        return (decode_plan){ wide ? SPNG_FMT_PNG : SPNG_FMT_RGB8, 0, 3, wide };
    case SPNG_COLOR_TYPE_INDEXED:
        if (has_trns)
            return (decode_plan){ SPNG_FMT_RGBA8, trns, 4, false };
        return (decode_plan){ SPNG_FMT_RGB8, 0, 3, false };
    default: /* SPNG_COLOR_TYPE_TRUECOLOR_ALPHA */
        return (decode_plan){ wide ? SPNG_FMT_RGBA16 : SPNG_FMT_RGBA8, 0, 4, wide };
    }
}

/* Decode 16-bit samples straight into the F32 image's own memory, then widen in place:
 * the n uint16 go into the upper half of the 4n-byte buffer (byte 2n on), and float i
 * (bytes 4i..4i+3) only overwrites uint16 samples 2i-n and 2i-n+1, which for i < n are
 * samples already widened. No second image-sized buffer is needed. */
static int decode_wide(spng_ctx* ctx, adv_image* img, const decode_plan* plan, size_t n)
{
    uint8_t* base = img->pixels;
    int err = spng_decode_image(ctx, base + 2 * n, 2 * n, plan->fmt, plan->flags);
    if (err)
        return err;
    for (size_t i = 0; i < n; i++) {
        uint16_t v;
        memcpy(&v, base + 2 * n + 2 * i, 2);
        float f = v / 65535.0f;
        memcpy(base + 4 * i, &f, 4);
    }
    return 0;
}

/* After the header: limits, allocation, the image data, then the chunks up to IEND (which
 * is where libspng checks the last IDAT's CRC and notices a missing IEND). */
static adv_result decode_body(spng_ctx* ctx, const char* name, const source* src, adv_image* img,
                              const read_limits* lim, const adv_allocator* allocator)
{
    struct spng_ihdr ihdr;
    int err = spng_get_ihdr(ctx, &ihdr);
    if (!err)
        err = spng_decode_chunks(ctx); /* everything before IDAT: PLTE, tRNS, CRCs */
    if (err)
        return report_spng_error(name, src, err, lim);
    uint64_t pixels = (uint64_t)ihdr.width * ihdr.height;
    uint64_t max_pixels =
        lim->max_pixels < ADV_IMAGE_MAX_PIXELS ? lim->max_pixels : ADV_IMAGE_MAX_PIXELS;
    if (pixels > max_pixels) {
        adv_logf(ADV_LOG_ERROR, "%s: dimensions %u x %u exceed the limit of %llu pixels", name,
                 ihdr.width, ihdr.height, (unsigned long long)max_pixels);
        return ADV_ERR_LIMIT;
    }
    struct spng_trns trns;
    decode_plan plan = plan_decode(&ihdr, spng_get_trns(ctx, &trns) == 0);
    size_t decoded_size;
    err = spng_decoded_image_size(ctx, plan.fmt, &decoded_size);
    if (err)
        return report_spng_error(name, src, err, lim);
    adv_result r = adv_image_init(img, ihdr.width, ihdr.height, plan.channels,
                                  plan.wide ? ADV_PIXEL_F32 : ADV_PIXEL_U8, allocator);
    if (r != ADV_OK) {
        adv_logf(ADV_LOG_ERROR, "%s: cannot allocate a %u x %u image: %s", name, ihdr.width,
                 ihdr.height, adv_result_string(r));
        return r;
    }
    size_t samples = (size_t)img->width * img->height * img->channels; /* fits: allocated */
    size_t expected = plan.wide ? samples * 2 : samples;
    if (decoded_size != expected) {
        /* Would mean a layout assumption above is wrong; never write past the image. */
        adv_logf(ADV_LOG_ERROR, "%s: decoder wants %zu bytes for a %zu-byte image", name,
                 decoded_size, expected);
        adv_image_deinit(img);
        return ADV_ERR_FORMAT;
    }
    err = plan.wide ? decode_wide(ctx, img, &plan, samples)
                    : spng_decode_image(ctx, img->pixels, expected, plan.fmt, plan.flags);
    if (!err)
        err = spng_decode_chunks(ctx);
    if (err) {
        adv_image_deinit(img);
        return report_spng_error(name, src, err, lim);
    }
    /* libspng accepts a file that ends inside the IEND chunk; a cut file is not a PNG. */
    char msg[160];
    if (describe_fault(src, false, msg, sizeof msg)) {
        adv_logf(ADV_LOG_ERROR, "%s: %s", name, msg);
        adv_image_deinit(img);
        return ADV_ERR_FORMAT;
    }
    return ADV_OK;
}

static read_limits limits_of(const adv_png_read_desc* desc)
{
    read_limits lim = { DEFAULT_MAX_PIXELS, DEFAULT_MAX_DIMENSION };
    if (desc && desc->max_pixels)
        lim.max_pixels = desc->max_pixels;
    if (desc && desc->max_dimension)
        lim.max_dimension = desc->max_dimension;
    if (lim.max_dimension > PNG_MAX_DIMENSION)
        lim.max_dimension = PNG_MAX_DIMENSION;
    return lim;
}

/* The shared reader: src is positioned at the start (memory or an open file). */
static adv_result read_source(const source* src, const char* name, adv_image* img,
                              const adv_png_read_desc* desc)
{
    adv_result r = check_header(name, src);
    if (r != ADV_OK)
        return r;
    read_limits lim = limits_of(desc);
    spng_ctx* ctx = spng_ctx_new(0);
    if (!ctx) {
        adv_logf(ADV_LOG_ERROR, "%s: out of memory creating the PNG decoder", name);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    int err = spng_set_image_limits(ctx, lim.max_dimension, lim.max_dimension);
    if (!err)
        err = spng_set_chunk_limits(ctx, CHUNK_SIZE_LIMIT, CHUNK_CACHE_LIMIT);
    if (!err && src->fp) {
        rewind(src->fp); /* check_header moved it */
        err = spng_set_png_file(ctx, src->fp);
    } else if (!err) {
        err = spng_set_png_buffer(ctx, src->data, (size_t)src->size);
    }
    r = err ? report_spng_error(name, src, err, &lim)
            : decode_body(ctx, name, src, img, &lim, desc ? desc->allocator : NULL);
    spng_ctx_free(ctx);
    return r;
}

adv_result adv_png_read_memory(adv_image* img, const void* data, size_t size, const char* name,
                               const adv_png_read_desc* desc)
{
    ADV_ASSERT(img && (data || size == 0));
    memset(img, 0, sizeof *img);
    source src = { .data = data ? data : (const uint8_t*)"", .size = size };
    return read_source(&src, name ? name : "<memory>", img, desc);
}

adv_result adv_png_read(adv_image* img, const char* path, const adv_png_read_desc* desc)
{
    ADV_ASSERT(path && img);
    memset(img, 0, sizeof *img);
    FILE* fp = fopen(path, "rb");
    if (!fp) {
        adv_logf(ADV_LOG_ERROR, "%s: cannot open: %s", path, strerror(errno));
        return ADV_ERR_IO;
    }
    source src = { .fp = fp };
    off_t end;
    if (fseeko(fp, 0, SEEK_END) != 0 || (end = ftello(fp)) < 0) {
        adv_logf(ADV_LOG_ERROR, "%s: cannot read: %s", path, strerror(errno));
        fclose(fp);
        return ADV_ERR_IO;
    }
    src.size = (uint64_t)end;
    adv_result r = read_source(&src, path, img, desc);
    fclose(fp);
    return r;
}

/* ==== writing ============================================================================ */

struct adv_png_writer {
    adv_atomic_file file;
    spng_ctx* ctx;
    uint32_t width, height, channels, bit_depth;
    uint32_t rows;
    adv_result error; /* first failure; once set, the writer only cleans up */
    size_t row_bytes;
    uint8_t* row; /* one encoded row: the only buffer that grows with the image */
};

static adv_result encoder_error(adv_png_writer* w, int err, const char* stage)
{
    adv_logf(ADV_LOG_ERROR, "%s: PNG encoder failed %s: %s", w->file.path, stage,
             err == SPNG_IO_ERROR && errno ? strerror(errno) : spng_strerror(err));
    return err == SPNG_EMEM ? ADV_ERR_OUT_OF_MEMORY : ADV_ERR_IO;
}

static uint8_t f32_to_u8(float v)
{
    if (!(v > 0.0f)) /* NaN too */
        return 0;
    return v < 1.0f ? (uint8_t)(v * 255.0f + 0.5f) : 255;
}

static uint16_t f32_to_u16(float v)
{
    if (!(v > 0.0f))
        return 0;
    return v < 1.0f ? (uint16_t)(v * 65535.0f + 0.5f) : 65535;
}

/* Row y of src into w->row in the file's sample format (16-bit host-endian, which is what
 * libspng's SPNG_FMT_PNG expects; it writes big-endian). */
static void encode_row_samples(adv_png_writer* w, const adv_image* src, uint32_t y)
{
    size_t n = (size_t)w->width * w->channels;
    if (w->bit_depth == 8) {
        if (src->type == ADV_PIXEL_U8) {
            memcpy(w->row, adv_image_row_u8(src, y), n);
            return;
        }
        const float* in = adv_image_row_f32(src, y);
        for (size_t i = 0; i < n; i++)
            w->row[i] = f32_to_u8(in[i]);
        return;
    }
    for (size_t i = 0; i < n; i++) {
        uint16_t v = src->type == ADV_PIXEL_U8
                         ? (uint16_t)(adv_image_row_u8(src, y)[i] * 257u) /* v/255 exactly */
                         : f32_to_u16(adv_image_row_f32(src, y)[i]);
        memcpy(w->row + 2 * i, &v, 2);
    }
}

static const uint8_t color_types[5] = { 0, SPNG_COLOR_TYPE_GRAYSCALE,
                                        SPNG_COLOR_TYPE_GRAYSCALE_ALPHA, SPNG_COLOR_TYPE_TRUECOLOR,
                                        SPNG_COLOR_TYPE_TRUECOLOR_ALPHA };

static adv_result validate_write(const char* path, uint32_t width, uint32_t height,
                                 uint32_t channels, const adv_png_write_desc* desc)
{
    uint32_t depth = desc && desc->bit_depth ? desc->bit_depth : 8;
    int level = desc ? desc->compression_level : 0;
    const char* what = NULL;
    if (width == 0 || height == 0 || width > PNG_MAX_DIMENSION || height > PNG_MAX_DIMENSION)
        what = "dimensions must be 1 to 2^31 - 1";
    else if (channels < 1 || channels > 4)
        what = "channel count must be 1 to 4";
    else if (depth != 8 && depth != 16)
        what = "bit depth must be 8 or 16";
    else if (level < -1 || level > 9)
        what = "compression level must be -1 to 9";
    if (!what)
        return ADV_OK;
    adv_logf(ADV_LOG_ERROR, "%s: cannot write %u x %u x %u, bit depth %u, level %d: %s", path,
             width, height, channels, depth, level, what);
    return ADV_ERR_INVALID_ARGUMENT;
}

/* Set up the encoder on the open temporary file; libspng writes the signature and header
 * chunks here and then takes rows. */
static adv_result start_encoder(adv_png_writer* w, int level)
{
    w->ctx = spng_ctx_new(SPNG_CTX_ENCODER);
    if (!w->ctx) {
        adv_logf(ADV_LOG_ERROR, "%s: out of memory creating the PNG encoder", w->file.path);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    struct spng_ihdr ihdr = { .width = w->width,
                              .height = w->height,
                              .bit_depth = (uint8_t)w->bit_depth,
                              .color_type = color_types[w->channels] };
    int err = spng_set_png_file(w->ctx, w->file.fp);
    if (!err)
        err = spng_set_ihdr(w->ctx, &ihdr);
    if (!err)
        err = spng_set_option(w->ctx, SPNG_IMG_COMPRESSION_LEVEL,
                              level == 0  ? 6
                              : level < 0 ? 0
                                          : level);
    if (!err)
        err = spng_encode_image(w->ctx, NULL, 0, SPNG_FMT_PNG,
                                SPNG_ENCODE_PROGRESSIVE | SPNG_ENCODE_FINALIZE);
    return err ? encoder_error(w, err, "to start") : ADV_OK;
}

static void free_writer(adv_png_writer* w)
{
    spng_ctx_free(w->ctx);
    free(w->row);
    free(w);
}

adv_result adv_png_writer_open(adv_png_writer** out, const char* path, uint32_t width,
                               uint32_t height, uint32_t channels, const adv_png_write_desc* desc)
{
    ADV_ASSERT(out && path);
    *out = NULL;
    adv_result r = validate_write(path, width, height, channels, desc);
    if (r != ADV_OK)
        return r;
    adv_png_writer* w = calloc(1, sizeof *w);
    if (!w) {
        adv_logf(ADV_LOG_ERROR, "%s: out of memory", path);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    w->width = width;
    w->height = height;
    w->channels = channels;
    w->bit_depth = desc && desc->bit_depth ? desc->bit_depth : 8;
    size_t samples;
    if (!adv_size_mul(&samples, width, channels) ||
        !adv_size_mul(&w->row_bytes, samples, w->bit_depth / 8) ||
        !(w->row = malloc(w->row_bytes))) {
        adv_logf(ADV_LOG_ERROR, "%s: out of memory for a %u-pixel row", path, width);
        free_writer(w);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    r = adv_atomic_file_open(&w->file, path);
    if (r == ADV_OK) {
        r = start_encoder(w, desc ? desc->compression_level : 0);
        if (r != ADV_OK)
            adv_atomic_file_abort(&w->file);
    }
    if (r != ADV_OK) {
        free_writer(w);
        return r;
    }
    *out = w;
    return ADV_OK;
}

adv_result adv_png_writer_write_rows(adv_png_writer* w, const adv_image* strip)
{
    ADV_ASSERT(w && strip && strip->pixels);
    if (w->error != ADV_OK)
        return w->error;
    if (strip->width != w->width || strip->channels != w->channels) {
        adv_logf(ADV_LOG_ERROR,
                 "%s: strip of %u x %u x %u does not match the %u-wide, "
                 "%u-channel image",
                 w->file.path, strip->width, strip->height, strip->channels, w->width, w->channels);
        return w->error = ADV_ERR_INVALID_ARGUMENT;
    }
    if (strip->height > w->height - w->rows) {
        adv_logf(ADV_LOG_ERROR, "%s: %u more rows would exceed the height %u (%u written)",
                 w->file.path, strip->height, w->height, w->rows);
        return w->error = ADV_ERR_INVALID_ARGUMENT;
    }
    for (uint32_t y = 0; y < strip->height; y++) {
        encode_row_samples(w, strip, y);
        int err = spng_encode_row(w->ctx, w->row, w->row_bytes);
        /* SPNG_EOI: that was the last row, and the file is finalised (IEND written). */
        bool last = w->rows + 1 == w->height;
        if (err && !(last && err == SPNG_EOI))
            return w->error = encoder_error(w, err, "on a row");
        w->rows++;
    }
    return ADV_OK;
}

uint32_t adv_png_writer_rows_written(const adv_png_writer* w)
{
    ADV_ASSERT(w);
    return w->rows;
}

adv_result adv_png_writer_close(adv_png_writer* w)
{
    ADV_ASSERT(w);
    adv_result r = w->error;
    if (r == ADV_OK && w->rows != w->height) {
        adv_logf(ADV_LOG_ERROR, "%s: only %u of %u rows written; nothing saved", w->file.path,
                 w->rows, w->height);
        r = ADV_ERR_INVALID_ARGUMENT;
    }
    /* The encoder goes first: it must not touch the FILE after the commit closes it. */
    spng_ctx_free(w->ctx);
    w->ctx = NULL;
    if (r == ADV_OK)
        r = adv_atomic_file_commit(&w->file);
    else
        adv_atomic_file_abort(&w->file);
    free_writer(w);
    return r;
}

void adv_png_writer_abort(adv_png_writer* w)
{
    if (!w)
        return;
    spng_ctx_free(w->ctx);
    w->ctx = NULL;
    adv_atomic_file_abort(&w->file);
    free_writer(w);
}

adv_result adv_png_write(const char* path, const adv_image* img, const adv_png_write_desc* desc)
{
    ADV_ASSERT(path && img && img->pixels);
    adv_png_writer* w;
    adv_result r = adv_png_writer_open(&w, path, img->width, img->height, img->channels, desc);
    if (r != ADV_OK)
        return r;
    adv_png_writer_write_rows(w, img); /* a failure is kept in w and returned by close */
    return adv_png_writer_close(w);
}
