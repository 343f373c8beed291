/* advgl_io: reading tiled TIFF files tile by tile (see advgl/tiled_image.h; what is accepted:
 * README.md, "Tiled TIFF files"). libtiff parses the header and the first image directory
 * and decodes the codecs other than deflate; the checks, the deflate tiles and the cache are
 * here. */
#include "tiled_image_internal.h"

#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <tiffio.h>
#include <unistd.h>
#include <zlib.h>

#define DEFAULT_CACHE_TILES 16u
#define DEFAULT_MAX_PIXELS  ((uint64_t)1 << 32)
/* The largest single allocation libtiff may make for one file: the tile offsets of 2^22 tiles
 * as 64-bit values are 32 MiB; a crafted directory asking for more is refused by libtiff. */
#define LIBTIFF_MAX_ALLOC ((tmsize_t)96 << 20)

/* ==== shared with the writer ============================================================= */

adv_result adv__tiled_check_shape(const char* name, uint32_t width, uint32_t height,
                                  uint32_t channels, uint32_t tile, adv_result bad,
                                  adv_log_level level)
{
    const char* field = NULL;
    const char* range = NULL;
    uint32_t value = 0;
    if (width < 1 || width > ADV_TILED_IMAGE_MAX_DIMENSION)
        field = "width (ImageWidth)", value = width, range = "1..1048576";
    else if (height < 1 || height > ADV_TILED_IMAGE_MAX_DIMENSION)
        field = "height (ImageLength)", value = height, range = "1..1048576";
    else if (channels < 1 || channels > 4)
        field = "channels (SamplesPerPixel)", value = channels, range = "1..4";
    else if (tile < ADV_TILED_IMAGE_MIN_TILE || tile > ADV_TILED_IMAGE_MAX_TILE || tile % 16)
        field = "tile size (TileWidth)", value = tile, range = "16..4096, a multiple of 16";
    if (field) {
        adv_logf(level, "%s: %s %u out of range %s", name, field, value, range);
        return bad;
    }
    uint64_t tiles = (uint64_t)adv__div_up(width, tile) * adv__div_up(height, tile);
    if (tiles > ADV_TILED_IMAGE_MAX_TILES) {
        adv_logf(level,
                 "%s: %llu tiles exceed the limit of %u (tile size %u too small for "
                 "%u x %u)",
                 name, (unsigned long long)tiles, ADV_TILED_IMAGE_MAX_TILES, tile, width, height);
        return ADV_ERR_LIMIT;
    }
    return ADV_OK;
}

/* libtiff's message (a module and a printf format) as "module: text" in buf, without the
 * file's name (the module when libtiff uses it as one, or "NAME: " inside the text) and
 * without the trailing newline or full stop libtiff's texts sometimes carry. */
static void tiff_message(char* buf, size_t size, const char* name, const char* module,
                         const char* fmt, va_list ap)
{
    bool own = module && *module && strcmp(module, name) != 0;
    int n = own ? snprintf(buf, size, "%s: ", module) : 0;
    if (n < 0 || (size_t)n >= size)
        n = 0;
    vsnprintf(buf + n, size - (size_t)n, fmt, ap);
    /* libtiff often names the file itself; the caller's message already does. */
    size_t name_len = strlen(name);
    char* at = strstr(buf, name);
    if (name_len && at && at[name_len] == ':' && at[name_len + 1] == ' ')
        memmove(at, at + name_len + 2, strlen(at + name_len + 2) + 1);
    size_t len = strlen(buf);
    while (len > 0 && (buf[len - 1] == '\n' || buf[len - 1] == '.' || buf[len - 1] == ' '))
        buf[--len] = 0;
}

static int on_tiff_error(TIFF* tif, void* user, const char* module, const char* fmt, va_list ap)
{
    (void)tif;
    adv__tiff_log* log = user;
    char msg[sizeof log->error];
    tiff_message(msg, sizeof msg, log->name, module, fmt, ap);
    adv_logf(ADV_LOG_DEBUG, "%s: libtiff: %s", log->name, msg);
    if (!log->error[0])
        memcpy(log->error, msg, sizeof msg);
    return 1; /* handled: libtiff's global handlers (stderr) are not called */
}

static int on_tiff_warning(TIFF* tif, void* user, const char* module, const char* fmt, va_list ap)
{
    (void)tif;
    adv__tiff_log* log = user;
    char msg[sizeof log->error];
    tiff_message(msg, sizeof msg, log->name, module, fmt, ap);
    adv_logf(log->warning_level, "%s: libtiff warning: %s", log->name, msg);
    return 1;
}

TIFFOpenOptions* adv__tiff_options(adv__tiff_log* log, tmsize_t max_alloc)
{
    TIFFOpenOptions* o = TIFFOpenOptionsAlloc();
    if (!o)
        return NULL;
    TIFFOpenOptionsSetErrorHandlerExtR(o, on_tiff_error, log);
    TIFFOpenOptionsSetWarningHandlerExtR(o, on_tiff_warning, log);
    if (max_alloc)
        TIFFOpenOptionsSetMaxSingleMemAlloc(o, max_alloc);
    log->error[0] = 0;
    return o;
}

int adv__tiff_no_map(thandle_t h, void** base, toff_t* size)
{
    (void)h, (void)base, (void)size;
    return 0;
}

void adv__tiff_no_unmap(thandle_t h, void* base, toff_t size) { (void)h, (void)base, (void)size; }

/* ==== the reader ========================================================================= */

typedef struct cache_slot {
    uint32_t tile; /* UINT32_MAX: empty */
    uint64_t last_use;
    uint8_t* texels; /* tile_bytes */
} cache_slot;

struct adv_tiled_image {
    adv_tiled_image_info info;
    char* name;
    int fd; /* -1 for a memory image */
    const uint8_t* data;
    uint64_t size;     /* of the file or buffer */
    uint64_t position; /* libtiff's read position */
    int read_errno;    /* an OS error a read met (then ADV_ERR_IO), or 0 */
    TIFF* tif;
    adv__tiff_log log; /* libtiff's messages; log.error its first error since reset */
    uint16_t compression;
    bool own_inflate; /* deflate: inflated here with zlib, every stream check ours */
    bool predictor;   /* undo horizontal differencing (Predictor 2) after inflating */
    uint32_t tile_count;
    size_t tile_bytes; /* one whole tile (TIFF stores the edge tiles whole too) */
    uint64_t* offsets; /* per tile, from TileOffsets and TileByteCounts */
    uint64_t* sizes;
    uint8_t* compressed; /* scratch for one tile's bytes */
    size_t compressed_capacity;
    cache_slot* cache;
    uint32_t cache_count;
    uint64_t clock;
    adv_tiled_image_stats stats;
    const adv_allocator* allocator;
    adv_log_level failure_level; /* of the reader's failure messages: ERROR, or DEBUG (probe) */
};

/* ---- the source: file or memory, for libtiff and for the tile reads ---------------------- */

/* Up to n bytes at offset into buf: the count read (short at the end), or -1 (read_errno). */
static int64_t source_pread(adv_tiled_image* t, uint64_t offset, void* buf, size_t n)
{
    if (offset >= t->size)
        return 0;
    if (n > t->size - offset)
        n = (size_t)(t->size - offset);
    if (t->data) {
        memcpy(buf, t->data + offset, n);
        t->stats.bytes_read += n;
        return (int64_t)n;
    }
    size_t done = 0;
    while (done < n) {
        ssize_t got = pread(t->fd, (uint8_t*)buf + done, n - done, (off_t)(offset + done));
        if (got < 0 && errno == EINTR)
            continue;
        if (got < 0) {
            t->read_errno = errno;
            return -1;
        }
        if (got == 0)
            break;
        done += (size_t)got;
    }
    t->stats.bytes_read += done;
    return (int64_t)done;
}

/* Exactly n bytes at offset, or the failure logged (truncation or a read error naming what). */
static adv_result source_read(adv_tiled_image* t, uint64_t offset, void* buf, size_t n,
                              const char* what)
{
    int64_t got = source_pread(t, offset, buf, n);
    if (got < 0) {
        adv_logf(t->failure_level, "%s: cannot read %s: %s", t->name, what,
                 strerror(t->read_errno));
        return ADV_ERR_IO;
    }
    if ((size_t)got != n) {
        adv_logf(t->failure_level,
                 "%s: truncated file: %s needs bytes [%llu, %llu), the file has "
                 "%llu",
                 t->name, what, (unsigned long long)offset, (unsigned long long)(offset + n),
                 (unsigned long long)t->size);
        return ADV_ERR_FORMAT;
    }
    return ADV_OK;
}

static tmsize_t tiff_read(thandle_t h, void* buf, tmsize_t n)
{
    adv_tiled_image* t = (adv_tiled_image*)h;
    int64_t got = n > 0 ? source_pread(t, t->position, buf, (size_t)n) : 0;
    if (got > 0)
        t->position += (uint64_t)got;
    return (tmsize_t)got;
}

static tmsize_t tiff_no_write(thandle_t h, void* buf, tmsize_t n)
{
    (void)h, (void)buf, (void)n;
    return -1;
}

static toff_t tiff_seek(thandle_t h, toff_t offset, int whence)
{
    adv_tiled_image* t = (adv_tiled_image*)h;
    uint64_t base = whence == SEEK_CUR ? t->position : whence == SEEK_END ? t->size : 0;
    uint64_t to = base + offset; /* relative offsets may be negative (two's complement) */
    bool wrapped = whence != SEEK_SET && ((int64_t)offset < 0 ? to > base : to < base);
    if (wrapped)
        return (toff_t)-1;
    t->position = to; /* past the end is allowed: reads there return nothing */
    return to;
}

static int tiff_close(thandle_t h)
{
    (void)h;
    return 0; /* the descriptor is closed by adv_tiled_image_close */
}

static toff_t tiff_size(thandle_t h) { return ((adv_tiled_image*)h)->size; }

/* ---- the directory ----------------------------------------------------------------------- */

static const char* codec_name(uint16_t c)
{
    const TIFFCodec* codec = TIFFFindCODEC(c);
    return codec ? codec->name : "unknown";
}

/* The lossless codecs read: deflate here, the others by libtiff when it has them. */
static bool codec_accepted(uint16_t c)
{
    switch (c) {
    case COMPRESSION_ADOBE_DEFLATE:
    case COMPRESSION_DEFLATE: return true;
    case COMPRESSION_NONE:
    case COMPRESSION_LZW:
    case COMPRESSION_PACKBITS:
    case COMPRESSION_ZSTD:
    case COMPRESSION_LZMA: return TIFFIsCODECConfigured(c) != 0;
    default: return false;
    }
}

/* How many texel bytes one byte of the codec can make at most: deflate about 1032 (a length
 * 258 match in under 2 bits), LZW about 3641 (a string of up to 4096 bytes per 9-bit code at
 * the least), PackBits 64 (a run of 128 in 2 bytes); 0: no bound known (ZSTD, LZMA). A tile
 * claiming more texels than its bytes could make is refused before its buffer is allocated. */
static uint32_t codec_max_ratio(uint16_t c)
{
    switch (c) {
    case COMPRESSION_ADOBE_DEFLATE:
    case COMPRESSION_DEFLATE: return 1040;
    case COMPRESSION_LZW: return 3700;
    case COMPRESSION_PACKBITS: return 64;
    case COMPRESSION_NONE: return 1;
    default: return 0;
    }
}

static adv_result refuse(adv_tiled_image* t, adv_result r, const char* fmt, ...) ADV_PRINTF(3, 4);
static adv_result refuse(adv_tiled_image* t, adv_result r, const char* fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    adv_logf(t->failure_level, "%s: %s", t->name, msg);
    return r;
}

/* The layout: 8-bit unsigned samples, interleaved, grey or RGB (each with or without alpha),
 * top-left origin, square tiles, a lossless codec. */
static adv_result check_layout(adv_tiled_image* t)
{
    TIFF* tif = t->tif;
    uint16_t spp = 1, bits = 1, format = SAMPLEFORMAT_UINT, planar = PLANARCONFIG_CONTIG;
    uint16_t photometric = 0, compression = COMPRESSION_NONE, predictor = 1, orientation = 1;
    uint32_t tw = 0, th = 0;
    TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLESPERPIXEL, &spp);
    TIFFGetFieldDefaulted(tif, TIFFTAG_BITSPERSAMPLE, &bits);
    TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLEFORMAT, &format);
    TIFFGetFieldDefaulted(tif, TIFFTAG_PLANARCONFIG, &planar);
    TIFFGetFieldDefaulted(tif, TIFFTAG_ORIENTATION, &orientation);
    TIFFGetFieldDefaulted(tif, TIFFTAG_COMPRESSION, &compression);
    TIFFGetField(tif, TIFFTAG_PHOTOMETRIC, &photometric);
    TIFFGetField(tif, TIFFTAG_PREDICTOR, &predictor); /* only codecs with a predictor know it */
    TIFFGetField(tif, TIFFTAG_TILEWIDTH, &tw);
    TIFFGetField(tif, TIFFTAG_TILELENGTH, &th);
    if (!TIFFIsTiled(tif))
        return refuse(t, ADV_ERR_FORMAT,
                      "stored in strips, not tiles: advgl reads tiled TIFF "
                      "(`tiffcp -t -w 256 -l 256 IN OUT` converts one)");
    if (bits != 8)
        return refuse(t, ADV_ERR_FORMAT,
                      "BitsPerSample %u unsupported: advgl reads 8-bit "
                      "samples",
                      bits);
    if (format != SAMPLEFORMAT_UINT)
        return refuse(t, ADV_ERR_FORMAT,
                      "SampleFormat %u unsupported: advgl reads unsigned "
                      "integers (1)",
                      format);
    if (planar != PLANARCONFIG_CONTIG && spp > 1)
        return refuse(t, ADV_ERR_FORMAT,
                      "PlanarConfiguration %u unsupported: advgl reads "
                      "interleaved samples (1)",
                      planar);
    bool grey = spp <= 2 && photometric == PHOTOMETRIC_MINISBLACK;
    bool rgb = (spp == 3 || spp == 4) && photometric == PHOTOMETRIC_RGB;
    if (spp >= 1 && spp <= 4 && !grey && !rgb)
        return refuse(t, ADV_ERR_FORMAT,
                      "PhotometricInterpretation %u with %u samples per "
                      "texel unsupported: advgl reads grey (MinIsBlack, 1 or 2 samples) or RGB "
                      "(3 or 4)",
                      photometric, spp);
    if (orientation != ORIENTATION_TOPLEFT)
        return refuse(t, ADV_ERR_FORMAT,
                      "Orientation %u unsupported: advgl reads top-left "
                      "(1) only",
                      orientation);
    if (!codec_accepted(compression))
        return refuse(t, ADV_ERR_FORMAT,
                      "Compression %u (%s) unsupported: advgl reads "
                      "deflate, none, LZW, PackBits, ZSTD or LZMA tiles",
                      compression, codec_name(compression));
    if (predictor != 1 && predictor != 2)
        return refuse(t, ADV_ERR_FORMAT,
                      "Predictor %u unsupported: advgl reads none (1) or "
                      "horizontal differencing (2)",
                      predictor);
    if (tw != th)
        return refuse(t, ADV_ERR_FORMAT,
                      "tiles of %u x %u (TileWidth x TileLength) are not "
                      "square: advgl reads square tiles",
                      tw, th);
    t->compression = compression;
    t->own_inflate = compression == COMPRESSION_ADOBE_DEFLATE || compression == COMPRESSION_DEFLATE;
    t->predictor = predictor == 2;
    t->info.channels = spp;
    t->info.tile_size = tw;
    return ADV_OK;
}

static adv_result check_directory(adv_tiled_image* t, const adv_tiled_image_read_desc* d)
{
    adv_result r = check_layout(t);
    if (r != ADV_OK)
        return r;
    uint32_t w = 0, h = 0, c = t->info.channels, tile = t->info.tile_size;
    TIFFGetField(t->tif, TIFFTAG_IMAGEWIDTH, &w);
    TIFFGetField(t->tif, TIFFTAG_IMAGELENGTH, &h);
    if ((r = adv__tiled_check_shape(t->name, w, h, c, tile, ADV_ERR_FORMAT, t->failure_level)) !=
        ADV_OK)
        return r;
    uint64_t max_pixels = d->max_pixels ? d->max_pixels : DEFAULT_MAX_PIXELS;
    if ((uint64_t)w * h > max_pixels)
        return refuse(t, ADV_ERR_LIMIT, "%u x %u exceeds the limit of %llu pixels", w, h,
                      (unsigned long long)max_pixels);
    t->info = (adv_tiled_image_info){ .width = w,
                                      .height = h,
                                      .channels = c,
                                      .tile_size = tile,
                                      .columns = adv__div_up(w, tile),
                                      .rows = adv__div_up(h, tile),
                                      .compression = t->compression,
                                      .bigtiff = TIFFIsBigTIFF(t->tif) != 0 };
    t->tile_count = t->info.columns * t->info.rows;
    t->tile_bytes = (size_t)tile * tile * c;
    if (TIFFNumberOfTiles(t->tif) != t->tile_count)
        return refuse(t, ADV_ERR_FORMAT, "libtiff counts %u tiles, the dimensions give %u",
                      TIFFNumberOfTiles(t->tif), t->tile_count);
    return ADV_OK;
}

/* ---- the tile offsets -------------------------------------------------------------------- */

/* Bytes [*start, *end) of the first image directory's entries (count, entries, next offset). */
static adv_result directory_span(adv_tiled_image* t, uint64_t* start, uint64_t* end)
{
    uint8_t b[8];
    bool big = t->info.bigtiff, msb = TIFFIsBigEndian(t->tif) != 0;
    uint64_t at = TIFFCurrentDirOffset(t->tif), count = 0;
    size_t n = big ? 8 : 2;
    adv_result r = source_read(t, at, b, n, "the image directory");
    if (r != ADV_OK)
        return r;
    for (size_t i = 0; i < n; i++)
        count |= (uint64_t)b[msb ? n - 1 - i : i] << (8 * i);
    *start = at;
    *end = at + n + count * (big ? 20u : 12u) + (big ? 8u : 4u); /* count < 2^16 in libtiff */
    return ADV_OK;
}

static const char* tile_entry_problem(const adv_tiled_image* t, uint64_t off, uint64_t n,
                                      uint64_t dir_start, uint64_t dir_end)
{
    uint64_t header = t->info.bigtiff ? 16 : 8;
    if (n == 0 || off == 0)
        return "is missing (no bytes in the file)";
    if (off < header)
        return "overlaps the TIFF header";
    if (off > t->size || n > t->size - off)
        return "runs past the end of the file (truncated?)";
    if (off < dir_end && dir_start < off + n)
        return "overlaps the image directory";
    uint32_t ratio = codec_max_ratio(t->compression);
    if (t->compression == COMPRESSION_NONE && n < t->tile_bytes)
        return "holds fewer bytes than its texels (uncompressed)";
    if (ratio && (uint64_t)t->tile_bytes > n * ratio)
        return "is too small for its texels (more than its codec can expand)";
    if (t->own_inflate && n > (uint64_t)compressBound((uLong)t->tile_bytes) + 64)
        return "is larger than zlib's bound for its texels";
    return NULL;
}

static adv_result refuse_tile(adv_tiled_image* t, uint32_t i, const char* what)
{
    return refuse(t, ADV_ERR_FORMAT, "tile %u (column %u, row %u): bytes [%llu, +%llu) %s", i,
                  i % t->info.columns, i / t->info.columns, (unsigned long long)t->offsets[i],
                  (unsigned long long)t->sizes[i], what);
}

typedef struct tile_place {
    uint64_t offset;
    uint32_t index;
} tile_place;

static int by_offset(const void* a, const void* b)
{
    const tile_place *p = a, *q = b;
    if (p->offset != q->offset)
        return p->offset < q->offset ? -1 : 1;
    return (p->index > q->index) - (p->index < q->index);
}

/* No two tiles share bytes, unless they are the same bytes (a writer may store one tile for
 * several identical ones). The usual file has its tiles in order: checked without sorting. */
static adv_result check_overlaps(adv_tiled_image* t)
{
    bool ordered = true;
    for (uint32_t i = 1; i < t->tile_count && ordered; i++)
        ordered = t->offsets[i] >= t->offsets[i - 1];
    tile_place* p = NULL;
    if (!ordered) {
        if (!(p = adv_calloc(t->allocator, t->tile_count, sizeof *p)))
            return refuse(t, ADV_ERR_OUT_OF_MEMORY, "out of memory for %u tile offsets",
                          t->tile_count);
        for (uint32_t i = 0; i < t->tile_count; i++)
            p[i] = (tile_place){ t->offsets[i], i };
        qsort(p, t->tile_count, sizeof *p, by_offset);
    }
    adv_result r = ADV_OK;
    for (uint32_t k = 1; k < t->tile_count && r == ADV_OK; k++) {
        uint32_t a = p ? p[k - 1].index : k - 1, b = p ? p[k].index : k;
        bool same = t->offsets[a] == t->offsets[b] && t->sizes[a] == t->sizes[b];
        if (!same && t->offsets[b] < t->offsets[a] + t->sizes[a]) {
            char what[96];
            snprintf(what, sizeof what, "overlaps tile %u (column %u, row %u)", a,
                     a % t->info.columns, a / t->info.columns);
            r = refuse_tile(t, b, what);
        }
    }
    adv_free(t->allocator, p);
    return r;
}

static adv_result read_tile_table(adv_tiled_image* t)
{
    /* The count was checked (at most 2^22): these allocations are bounded. */
    t->offsets = adv_calloc(t->allocator, t->tile_count, sizeof *t->offsets);
    t->sizes = adv_calloc(t->allocator, t->tile_count, sizeof *t->sizes);
    if (!t->offsets || !t->sizes)
        return refuse(t, ADV_ERR_OUT_OF_MEMORY, "out of memory for %u tile offsets", t->tile_count);
    uint64_t dir_start, dir_end;
    adv_result r = directory_span(t, &dir_start, &dir_end);
    for (uint32_t i = 0; r == ADV_OK && i < t->tile_count; i++) {
        int bad_offset = 0, bad_size = 0;
        t->log.error[0] = 0;
        t->offsets[i] = TIFFGetStrileOffsetWithErr(t->tif, i, &bad_offset);
        t->sizes[i] = TIFFGetStrileByteCountWithErr(t->tif, i, &bad_size);
        if (bad_offset || bad_size)
            return refuse(t, t->read_errno ? ADV_ERR_IO : ADV_ERR_FORMAT,
                          "the tile offsets "
                          "(TileOffsets, TileByteCounts) cannot be read: %s",
                          t->read_errno     ? strerror(t->read_errno)
                          : t->log.error[0] ? t->log.error
                                            : "no such entry");
        const char* what = tile_entry_problem(t, t->offsets[i], t->sizes[i], dir_start, dir_end);
        if (what)
            return refuse_tile(t, i, what);
    }
    return r == ADV_OK ? check_overlaps(t) : r;
}

/* ---- opening ----------------------------------------------------------------------------- */

static adv_result open_tiff(adv_tiled_image* t)
{
    TIFFOpenOptions* o = adv__tiff_options(&t->log, LIBTIFF_MAX_ALLOC);
    if (!o)
        return ADV_ERR_OUT_OF_MEMORY;
    /* r: read; m: no memory mapping; D: the tile offsets are loaded when first asked for, so
     * the directory's sizes are checked before an array sized by them is allocated. */
    t->tif = TIFFClientOpenExt(t->name, "rmD", (thandle_t)t, tiff_read, tiff_no_write, tiff_seek,
                               tiff_close, tiff_size, adv__tiff_no_map, adv__tiff_no_unmap, o);
    TIFFOpenOptionsFree(o);
    if (t->tif)
        return ADV_OK;
    if (t->read_errno)
        return refuse(t, ADV_ERR_IO, "cannot read: %s", strerror(t->read_errno));
    return refuse(t, ADV_ERR_FORMAT, "libtiff cannot read it: %s",
                  t->log.error[0] ? t->log.error : "no reason given");
}

static adv_result open_common(adv_tiled_image* t, const adv_tiled_image_read_desc* d)
{
    adv_result r = open_tiff(t);
    if (r == ADV_OK)
        r = check_directory(t, d);
    if (r == ADV_OK)
        r = read_tile_table(t);
    if (r != ADV_OK)
        return r;
    t->cache_count = d->cache_tiles ? d->cache_tiles : DEFAULT_CACHE_TILES;
    t->cache = adv_calloc(t->allocator, t->cache_count, sizeof *t->cache);
    if (!t->cache)
        return ADV_ERR_OUT_OF_MEMORY;
    for (uint32_t i = 0; i < t->cache_count; i++)
        t->cache[i].tile = UINT32_MAX;
    return ADV_OK;
}

static adv_tiled_image* reader_new(const char* name, const adv_tiled_image_read_desc* d)
{
    adv_tiled_image* t = adv_calloc(d->allocator, 1, sizeof *t);
    if (!t)
        return NULL;
    t->allocator = d->allocator;
    t->failure_level = d->probe ? ADV_LOG_DEBUG : ADV_LOG_ERROR;
    t->log.warning_level = d->probe ? ADV_LOG_DEBUG : ADV_LOG_WARN;
    t->fd = -1;
    size_t n = strlen(name) + 1;
    if (!(t->name = adv_alloc(d->allocator, n))) {
        adv_free(d->allocator, t);
        return NULL;
    }
    memcpy(t->name, name, n);
    t->log.name = t->name;
    return t;
}

adv_result adv_tiled_image_open(adv_tiled_image** out, const char* path,
                                const adv_tiled_image_read_desc* desc)
{
    ADV_ASSERT(out && path);
    *out = NULL;
    adv_tiled_image_read_desc d = desc ? *desc : (adv_tiled_image_read_desc){ 0 };
    adv_tiled_image* t = reader_new(path, &d);
    if (!t)
        return ADV_ERR_OUT_OF_MEMORY;
    struct stat st;
    t->fd = open(path, O_RDONLY | O_CLOEXEC);
    const char* why = t->fd < 0 || fstat(t->fd, &st) != 0 ? strerror(errno)
                      : !S_ISREG(st.st_mode)              ? "not a regular file"
                                                          : NULL;
    if (why) {
        adv_logf(t->failure_level, "%s: cannot open: %s", path, why);
        adv_tiled_image_close(t);
        return ADV_ERR_IO;
    }
    t->size = (uint64_t)st.st_size;
    adv_result r = open_common(t, &d);
    if (r != ADV_OK) {
        adv_tiled_image_close(t);
        return r;
    }
    *out = t;
    return ADV_OK;
}

adv_result adv_tiled_image_open_memory(adv_tiled_image** out, const void* data, size_t size,
                                       const char* name, const adv_tiled_image_read_desc* desc)
{
    ADV_ASSERT(out && (data || size == 0) && name);
    *out = NULL;
    adv_tiled_image_read_desc d = desc ? *desc : (adv_tiled_image_read_desc){ 0 };
    adv_tiled_image* t = reader_new(name, &d);
    if (!t)
        return ADV_ERR_OUT_OF_MEMORY;
    static const uint8_t empty[1];
    t->data = data ? data : empty;
    t->size = size;
    adv_result r = open_common(t, &d);
    if (r != ADV_OK) {
        adv_tiled_image_close(t);
        return r;
    }
    *out = t;
    return ADV_OK;
}

void adv_tiled_image_close(adv_tiled_image* t)
{
    if (!t)
        return;
    const adv_allocator* a = t->allocator;
    if (t->tif)
        TIFFClose(t->tif);
    if (t->fd >= 0)
        close(t->fd);
    for (uint32_t i = 0; t->cache && i < t->cache_count; i++)
        adv_free(a, t->cache[i].texels);
    adv_free(a, t->cache);
    adv_free(a, t->offsets);
    adv_free(a, t->sizes);
    adv_free(a, t->compressed);
    adv_free(a, t->name);
    adv_free(a, t);
}

const adv_tiled_image_info* adv_tiled_image_get_info(const adv_tiled_image* t)
{
    ADV_ASSERT(t);
    return &t->info;
}

adv_tiled_image_stats adv_tiled_image_get_stats(const adv_tiled_image* t)
{
    ADV_ASSERT(t);
    return t->stats;
}

/* ---- tiles ------------------------------------------------------------------------------- */

/* Inflate tile i's bytes (in t->compressed) into exactly t->tile_bytes at dst. */
static adv_result inflate_tile(adv_tiled_image* t, uint32_t i, uint8_t* dst)
{
    z_stream z = { 0 };
    if (inflateInit(&z) != Z_OK)
        return ADV_ERR_OUT_OF_MEMORY;
    size_t raw = t->tile_bytes;
    z.next_in = t->compressed;
    z.avail_in = (uInt)t->sizes[i];
    z.next_out = dst;
    z.avail_out = (uInt)raw;
    int ret = inflate(&z, Z_FINISH);
    const char* what = NULL;
    if (ret == Z_DATA_ERROR || ret == Z_NEED_DICT)
        what = z.msg ? z.msg : "corrupt data";
    else if (ret == Z_STREAM_END && z.avail_out)
        what = "short: the stream ends before the tile's last texel";
    else if (ret == Z_STREAM_END && z.avail_in)
        what = "bytes left after the end of the zlib stream";
    else if (ret != Z_STREAM_END && z.avail_out == 0)
        what = "the stream does not end after the tile's texels";
    else if (ret != Z_STREAM_END)
        what = "truncated zlib stream";
    size_t produced = raw - z.avail_out;
    inflateEnd(&z);
    if (what)
        return refuse(t, ADV_ERR_FORMAT,
                      "tile %u (column %u, row %u): bad deflate data: %s (%zu "
                      "of %zu bytes)",
                      i, i % t->info.columns, i / t->info.columns, what, produced, raw);
    return ADV_OK;
}

/* Predictor 2: each sample was stored as the difference from the same channel's sample to
 * its left, row by row of the tile. */
static void undo_differencing(uint8_t* texels, uint32_t tile, uint32_t channels)
{
    size_t row = (size_t)tile * channels;
    for (uint32_t y = 0; y < tile; y++) {
        uint8_t* p = texels + y * row;
        for (size_t k = channels; k < row; k++)
            p[k] = (uint8_t)(p[k] + p[k - channels]);
    }
}

static adv_result decode_tile(adv_tiled_image* t, uint32_t i, uint8_t* dst)
{
    if (t->own_inflate) {
        size_t n = (size_t)t->sizes[i];
        if (t->compressed_capacity < n) {
            adv_free(t->allocator, t->compressed);
            t->compressed_capacity = 0;
            if (!(t->compressed = adv_alloc(t->allocator, n)))
                return refuse(t, ADV_ERR_OUT_OF_MEMORY, "out of memory for tile %u", i);
            t->compressed_capacity = n;
        }
        adv_result r = source_read(t, t->offsets[i], t->compressed, n, "a tile");
        if (r == ADV_OK)
            r = inflate_tile(t, i, dst);
        if (r == ADV_OK && t->predictor)
            undo_differencing(dst, t->info.tile_size, t->info.channels);
        return r;
    }
    t->log.error[0] = 0;
    tmsize_t got = TIFFReadEncodedTile(t->tif, i, dst, (tmsize_t)t->tile_bytes);
    if (got == (tmsize_t)t->tile_bytes)
        return ADV_OK;
    if (t->read_errno)
        return refuse(t, ADV_ERR_IO, "cannot read tile %u: %s", i, strerror(t->read_errno));
    return refuse(t, ADV_ERR_FORMAT, "tile %u (column %u, row %u): bad %s data: %s", i,
                  i % t->info.columns, i / t->info.columns, codec_name(t->compression),
                  got < 0 && t->log.error[0] ? t->log.error : "short tile");
}

/* The cache slot holding tile i, decoding it into the least recently used slot if needed. */
static adv_result fetch_tile(adv_tiled_image* t, uint32_t i, const uint8_t** texels)
{
    cache_slot* victim = &t->cache[0];
    for (uint32_t k = 0; k < t->cache_count; k++) {
        cache_slot* s = &t->cache[k];
        if (s->tile == i) {
            s->last_use = ++t->clock;
            t->stats.cache_hits++;
            *texels = s->texels;
            return ADV_OK;
        }
        if (s->last_use < victim->last_use)
            victim = s;
    }
    victim->tile = UINT32_MAX;
    if (!victim->texels && !(victim->texels = adv_alloc(t->allocator, t->tile_bytes)))
        return refuse(t, ADV_ERR_OUT_OF_MEMORY, "out of memory for tile %u", i);
    adv_result r = decode_tile(t, i, victim->texels);
    if (r != ADV_OK)
        return r;
    t->stats.tiles_decoded++;
    victim->tile = i;
    victim->last_use = ++t->clock;
    *texels = victim->texels;
    return ADV_OK;
}

/* Copy the part of tile (column, row) inside the rectangle [x0, x1) x [y0, y1) into dst,
 * whose texel (0, 0) is image texel (x0, y0). */
static adv_result copy_tile(adv_tiled_image* t, uint32_t column, uint32_t row, uint64_t x0,
                            uint64_t y0, uint64_t x1, uint64_t y1, adv_image* dst)
{
    uint64_t ts = t->info.tile_size, tx = column * ts, ty = row * ts;
    const uint8_t* texels = NULL;
    adv_result r = fetch_tile(t, row * t->info.columns + column, &texels);
    if (r != ADV_OK)
        return r;
    uint64_t cx0 = x0 > tx ? x0 : tx, cx1 = x1 < tx + ts ? x1 : tx + ts;
    uint64_t cy0 = y0 > ty ? y0 : ty, cy1 = y1 < ty + ts ? y1 : ty + ts;
    size_t c = t->info.channels, n = (size_t)(cx1 - cx0) * c;
    for (uint64_t y = cy0; y < cy1; y++) {
        const uint8_t* from = texels + ((size_t)(y - ty) * ts + (size_t)(cx0 - tx)) * c;
        memcpy(adv_image_row_u8(dst, (uint32_t)(y - y0)) + (size_t)(cx0 - x0) * c, from, n);
    }
    return ADV_OK;
}

adv_result adv_tiled_image_read_rect(adv_tiled_image* t, adv_image* dst, uint64_t x, uint64_t y)
{
    ADV_ASSERT(t && dst && dst->pixels && dst->type == ADV_PIXEL_U8 &&
               dst->channels == t->info.channels);
    if (x > t->info.width || dst->width > t->info.width - x || y > t->info.height ||
        dst->height > t->info.height - y) {
        adv_logf(t->failure_level, "%s: rectangle %u x %u at (%llu, %llu) leaves the %u x %u image",
                 t->name, dst->width, dst->height, (unsigned long long)x, (unsigned long long)y,
                 t->info.width, t->info.height);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    uint64_t x1 = x + dst->width, y1 = y + dst->height;
    uint32_t ts = t->info.tile_size;
    for (uint32_t row = (uint32_t)(y / ts); (uint64_t)row * ts < y1; row++)
        for (uint32_t col = (uint32_t)(x / ts); (uint64_t)col * ts < x1; col++) {
            adv_result r = copy_tile(t, col, row, x, y, x1, y1, dst);
            if (r != ADV_OK)
                return r;
        }
    return ADV_OK;
}

static adv_result roam_read(void* user, uint64_t x, uint64_t y, adv_image* dst)
{
    return adv_tiled_image_read_rect(user, dst, x, y);
}

adv_roam_source adv_tiled_image_roam_source(adv_tiled_image* t)
{
    ADV_ASSERT(t);
    return (adv_roam_source){ .read = roam_read,
                              .user = t,
                              .width = t->info.width,
                              .height = t->info.height,
                              .channels = t->info.channels };
}
