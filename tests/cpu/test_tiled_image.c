/* Tiled TIFF files (advgl/tiled_image.h) and the roam map (advgl/roamgen.h): a file written in
 * bands of any height reads back texel for texel in any rectangle; the bytes do not depend on
 * the number of threads, the band heights or rows against a fill; BigTIFF when asked; a read
 * decodes only the tiles it covers and the cache serves repeats; the valid corpus of
 * tests/data/tiled_image (TIFF put together by hand in make_corpus.py, which libvips reads too:
 * other byte order, BigTIFF, predictor, other codecs) reads as its pattern; every malformed
 * file there gives its one error naming the file and the field, and libtiff prints nothing
 * itself; writer misuse publishes nothing; the map is the same whatever the tile size, and its
 * cache is made once, reused, and remade when damaged (with a warning, no error). */
#include "advgl_test.h"

#include <advgl/roamgen.h>
#include <advgl/tiled_image.h>

#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <tiffio.h>
#include <unistd.h>

/* The corpus's texel formula (tests/data/tiled_image/make_corpus.py) -- also used here. */
static uint8_t pattern(uint64_t x, uint64_t y, uint32_t c)
{
    return (uint8_t)((x * 7 + y * 13 + c * 50) % 256);
}

static void fill_pattern(adv_image* img, uint32_t x0, uint32_t y0)
{
    for (uint32_t y = 0; y < img->height; y++)
        for (uint32_t x = 0; x < img->width; x++)
            for (uint32_t c = 0; c < img->channels; c++)
                adv_image_row_u8(img, y)[x * img->channels + c] = pattern(x0 + x, y0 + y, c);
}

/* Fail unless img holds the pattern from (x0, y0). */
static void assert_pattern(const adv_image* img, uint64_t x0, uint64_t y0)
{
    for (uint32_t y = 0; y < img->height; y++)
        for (uint32_t x = 0; x < img->width; x++)
            for (uint32_t c = 0; c < img->channels; c++)
                if (adv_image_row_u8(img, y)[x * img->channels + c] != pattern(x0 + x, y0 + y, c))
                    fail_msg("texel (%llu, %llu) channel %u wrong", (unsigned long long)(x0 + x),
                             (unsigned long long)(y0 + y), c);
}

/* The pattern written in bands of `band` rows (the last one shorter). */
static void write_pattern(const char* path, const adv_tiled_image_write_desc* d, uint32_t band)
{
    adv_tiled_image_writer* wr;
    assert_int_equal(adv_tiled_image_writer_open(&wr, path, d), ADV_OK);
    adv_image rows;
    assert_int_equal(adv_image_init(&rows, d->width, band, d->channels, ADV_PIXEL_U8, NULL),
                     ADV_OK);
    for (uint32_t y = 0; y < d->height; y += band) {
        adv_image part = rows;
        part.height = d->height - y < band ? d->height - y : band;
        fill_pattern(&part, 0, y);
        assert_int_equal(adv_tiled_image_writer_write_rows(wr, &part), ADV_OK);
    }
    adv_image_deinit(&rows);
    assert_int_equal(adv_tiled_image_writer_commit(wr), ADV_OK);
}

static adv_result fill_tile(void* user, adv_image* tile, uint32_t x, uint32_t y)
{
    (void)user;
    fill_pattern(tile, x, y);
    return ADV_OK;
}

static void fill_file(const char* path, const adv_tiled_image_write_desc* d)
{
    adv_tiled_image_writer* wr;
    assert_int_equal(adv_tiled_image_writer_open(&wr, path, d), ADV_OK);
    assert_int_equal(adv_tiled_image_writer_fill(wr, fill_tile, NULL), ADV_OK);
    assert_int_equal(adv_tiled_image_writer_commit(wr), ADV_OK);
}

static void read_and_check(adv_tiled_image* t, uint64_t x, uint64_t y, uint32_t w, uint32_t h)
{
    adv_image img;
    assert_int_equal(
        adv_image_init(&img, w, h, adv_tiled_image_get_info(t)->channels, ADV_PIXEL_U8, NULL),
        ADV_OK);
    assert_int_equal(adv_tiled_image_read_rect(t, &img, x, y), ADV_OK);
    assert_pattern(&img, x, y);
    adv_image_deinit(&img);
}

static void test_round_trip_reads_only_covered_tiles(void** st)
{
    (void)st;
    adv_test_log_capture();
    char* dir = adv_test_fresh_dir("tiled_image", "round_trip");
    char path[4096];
    snprintf(path, sizeof path, "%s/p.tif", dir);
    /* 5 x 4 tiles, the last column 44 texels of 64, the last row 8; bands of 37 rows cross
     * the rows of tiles; 3 threads. */
    write_pattern(path,
                  &(adv_tiled_image_write_desc){
                      .width = 300, .height = 200, .channels = 3, .tile_size = 64, .threads = 3 },
                  37);
    assert_int_equal(adv_test_count_entries(dir), 1); /* no temporary left */
    adv_test_counting n = { 0 };
    adv_allocator a = adv_test_counting_allocator(&n);
    adv_tiled_image* t;
    adv_test_log_clear();
    assert_int_equal(
        adv_tiled_image_open(&t, path,
                             &(adv_tiled_image_read_desc){ .cache_tiles = 4, .allocator = &a }),
        ADV_OK);
    assert_false(adv_test_log_contains("libtiff")); /* not even a warning for our own file */
    const adv_tiled_image_info* info = adv_tiled_image_get_info(t);
    assert_true(info->width == 300 && info->height == 200 && info->channels == 3 &&
                info->tile_size == 64 && info->columns == 5 && info->rows == 4 &&
                info->compression == COMPRESSION_ADOBE_DEFLATE && !info->bigtiff);
    assert_int_equal(adv_tiled_image_get_stats(t).tiles_decoded, 0); /* open reads no tile */
    read_and_check(t, 70, 70, 10, 10);                               /* inside tile (1, 1) */
    assert_int_equal(adv_tiled_image_get_stats(t).tiles_decoded, 1);
    read_and_check(t, 60, 60, 10, 10); /* across a corner: 3 new tiles, 1 cached */
    adv_tiled_image_stats s = adv_tiled_image_get_stats(t);
    assert_int_equal(s.tiles_decoded, 4);
    assert_int_equal(s.cache_hits, 1);
    read_and_check(t, 250, 190, 50, 10); /* 4 tiles, with the narrow corner one */
    assert_int_equal(adv_tiled_image_get_stats(t).tiles_decoded, 8);
    read_and_check(t, 0, 0, 300, 200); /* everything, through a 4-tile cache */
    adv_tiled_image_stats all = adv_tiled_image_get_stats(t);
    /* Each of the 20 tiles asked for once; at most 4 of them could still be cached. */
    assert_int_equal(all.tiles_decoded + all.cache_hits - s.cache_hits - 8, 20);
    assert_in_range(all.tiles_decoded - 8, 16, 20);
    adv_image one;
    assert_int_equal(adv_image_init(&one, 2, 1, 3, ADV_PIXEL_U8, NULL), ADV_OK);
    adv_test_log_clear();
    assert_int_equal(adv_tiled_image_read_rect(t, &one, 299, 0), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("rectangle 2 x 1 at (299, 0) leaves the 300 x 200 image"));
    adv_image_deinit(&one);
    adv_tiled_image_close(t);
    assert_true(n.allocs > 0);
    assert_int_equal(n.allocs, n.frees);
    free(dir);
}

/* libtiff reads the file back independently of advgl's reader: tiled, deflate, the fields. */
static void test_libtiff_reads_the_file(void** st)
{
    (void)st;
    char* dir = adv_test_fresh_dir("tiled_image", "libtiff");
    char path[4096];
    snprintf(path, sizeof path, "%s/ga.tif", dir);
    write_pattern(path,
                  &(adv_tiled_image_write_desc){
                      .width = 50, .height = 20, .channels = 2, .tile_size = 16, .threads = 2 },
                  7);
    TIFF* tif = TIFFOpen(path, "r");
    assert_non_null(tif);
    uint32_t w = 0, h = 0, tw = 0, th = 0;
    uint16_t spp = 0, bits = 0, comp = 0, photo = 9, extra_count = 0, *extra = NULL;
    TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &w);
    TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &h);
    TIFFGetField(tif, TIFFTAG_TILEWIDTH, &tw);
    TIFFGetField(tif, TIFFTAG_TILELENGTH, &th);
    TIFFGetField(tif, TIFFTAG_SAMPLESPERPIXEL, &spp);
    TIFFGetField(tif, TIFFTAG_BITSPERSAMPLE, &bits);
    TIFFGetField(tif, TIFFTAG_COMPRESSION, &comp);
    TIFFGetField(tif, TIFFTAG_PHOTOMETRIC, &photo);
    TIFFGetField(tif, TIFFTAG_EXTRASAMPLES, &extra_count, &extra);
    assert_true(TIFFIsTiled(tif) && w == 50 && h == 20 && tw == 16 && th == 16 && spp == 2 &&
                bits == 8 && comp == COMPRESSION_ADOBE_DEFLATE && photo == PHOTOMETRIC_MINISBLACK &&
                extra_count == 1 && extra[0] == EXTRASAMPLE_UNASSALPHA);
    assert_int_equal(TIFFNumberOfTiles(tif), 4 * 2);
    uint8_t buf[16 * 16 * 2];
    /* Tile (3, 1): texels (48..49, 16..19), the rest of it zero. */
    assert_int_equal(TIFFReadEncodedTile(tif, TIFFComputeTile(tif, 48, 16, 0, 0), buf, sizeof buf),
                     sizeof buf);
    for (uint32_t y = 0; y < 16; y++)
        for (uint32_t x = 0; x < 16; x++)
            for (uint32_t c = 0; c < 2; c++) {
                bool inside = x < 2 && y < 4;
                assert_int_equal(buf[(y * 16 + x) * 2 + c],
                                 inside ? pattern(48 + x, 16 + y, c) : 0);
            }
    TIFFClose(tif);
    free(dir);
}

static uint8_t* file_bytes(const char* path, size_t* size)
{
    uint8_t* b = adv_test_load_file(path, size);
    assert_non_null(b);
    return b;
}

static void test_same_bytes_whatever_the_threads(void** st)
{
    (void)st;
    char* dir = adv_test_fresh_dir("tiled_image", "threads");
    const adv_tiled_image_write_desc base = {
        .width = 333, .height = 170, .channels = 4, .tile_size = 32
    };
    char path[4096];
    snprintf(path, sizeof path, "%s/ref.tif", dir);
    adv_tiled_image_write_desc d = base;
    d.threads = 1;
    write_pattern(path, &d, 170);
    size_t ref_size;
    uint8_t* ref = file_bytes(path, &ref_size);
    struct {
        uint32_t threads, band;
        size_t buffer;
        bool fill;
    } runs[] = {
        { 2, 1, 0, false },   { 4, 31, 0, false }, { 7, 64, 40000, false }, /* one strip */
        { 3, 170, 0, false }, { 1, 0, 0, true },   { 5, 0, 0, true },
    };
    for (size_t i = 0; i < sizeof runs / sizeof runs[0]; i++) {
        d = base;
        d.threads = runs[i].threads;
        d.max_buffer_bytes = runs[i].buffer;
        snprintf(path, sizeof path, "%s/run%zu.tif", dir, i);
        if (runs[i].fill)
            fill_file(path, &d);
        else
            write_pattern(path, &d, runs[i].band);
        size_t size;
        uint8_t* got = file_bytes(path, &size);
        if (size != ref_size || memcmp(got, ref, size) != 0)
            fail_msg("run %zu (%u threads, bands of %u%s) differs from one thread", i,
                     runs[i].threads, runs[i].band, runs[i].fill ? ", fill" : "");
        free(got);
    }
    free(ref);
    free(dir);
}

static void test_bigtiff(void** st)
{
    (void)st;
    char* dir = adv_test_fresh_dir("tiled_image", "bigtiff");
    char path[4096], classic[4096];
    snprintf(path, sizeof path, "%s/big.tif", dir);
    snprintf(classic, sizeof classic, "%s/classic.tif", dir);
    fill_file(path,
              &(adv_tiled_image_write_desc){
                  .width = 70, .height = 33, .channels = 1, .tile_size = 16, .bigtiff = true });
    fill_file(classic, &(adv_tiled_image_write_desc){
                           .width = 70, .height = 33, .channels = 1, .tile_size = 16 });
    size_t n, m;
    uint8_t* b = file_bytes(path, &n);
    uint8_t* c = file_bytes(classic, &m);
    assert_true(b[2] == 43 && c[2] == 42); /* little-endian BigTIFF; classic TIFF */
    free(b);
    free(c);
    adv_tiled_image* t;
    assert_int_equal(adv_tiled_image_open(&t, path, NULL), ADV_OK);
    assert_true(adv_tiled_image_get_info(t)->bigtiff);
    read_and_check(t, 0, 0, 70, 33);
    adv_tiled_image_close(t);
    free(dir);
}

typedef struct valid_case {
    const char* file;
    uint32_t w, h, c, compression;
    bool bigtiff;
} valid_case;

static void test_corpus_valid_files(void** st)
{
    (void)st;
    const valid_case files[] = {
        { "valid_rgb_40x24_t16", 40, 24, 3, COMPRESSION_ADOBE_DEFLATE, false },
        { "valid_grey_9x9_t16", 9, 9, 1, COMPRESSION_ADOBE_DEFLATE, false },
        /* big-endian BigTIFF, RGBA, horizontal differencing, the tiles stored in reverse */
        { "valid_rgba_40x24_t16_bigtiff_msb_predictor", 40, 24, 4, COMPRESSION_ADOBE_DEFLATE,
          true },
        { "valid_grey_alpha_40x24_t16_none", 40, 24, 2, COMPRESSION_NONE, false },
        { "valid_rgb_40x24_t16_packbits", 40, 24, 3, COMPRESSION_PACKBITS, false },
    };
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        char name[256];
        snprintf(name, sizeof name, "tiled_image/%s.tif", files[i].file);
        adv_tiled_image* t;
        assert_int_equal(adv_tiled_image_open(&t, adv_test_data(name), NULL), ADV_OK);
        const adv_tiled_image_info* info = adv_tiled_image_get_info(t);
        if (!(info->width == files[i].w && info->height == files[i].h &&
              info->channels == files[i].c && info->compression == files[i].compression &&
              info->bigtiff == files[i].bigtiff && info->tile_size == 16))
            fail_msg("%s: info %u x %u x %u, compression %u", files[i].file, info->width,
                     info->height, info->channels, info->compression);
        read_and_check(t, 0, 0, files[i].w, files[i].h);
        adv_tiled_image_close(t);
    }
}

typedef struct bad_case {
    const char* file;
    adv_result result;
    const char* message; /* in the one message, which begins "<path>: " */
} bad_case;

static const bad_case bad_cases[] = {
    { "bad_empty", ADV_ERR_FORMAT, "libtiff cannot read it: Cannot read TIFF header" },
    { "bad_truncated_header", ADV_ERR_FORMAT, "Cannot read TIFF header" },
    { "bad_magic", ADV_ERR_FORMAT, "bad magic number 22601" },
    { "bad_version", ADV_ERR_FORMAT, "bad version number 44" },
    { "bad_compression_jpeg", ADV_ERR_FORMAT, "Compression 7 (JPEG) unsupported" },
    { "bad_compression_unknown", ADV_ERR_FORMAT, "Compression 12345 (unknown) unsupported" },
    { "bad_zero_width", ADV_ERR_FORMAT, "Cannot handle zero number of tiles" },
    { "bad_huge_height", ADV_ERR_FORMAT, "height (ImageLength) 2097152 out of range" },
    { "bad_channels", ADV_ERR_FORMAT, "channels (SamplesPerPixel) 5 out of range 1..4" },
    { "bad_tile_size", ADV_ERR_FORMAT, "tile size (TileWidth) 8 out of range 16..4096" },
    { "bad_tile_not_square", ADV_ERR_FORMAT, "tiles of 32 x 16 (TileWidth x TileLength)" },
    { "bad_bits_per_sample", ADV_ERR_FORMAT, "BitsPerSample 16 unsupported" },
    { "bad_sample_format", ADV_ERR_FORMAT, "SampleFormat 2 unsupported" },
    { "bad_planar", ADV_ERR_FORMAT, "PlanarConfiguration 2 unsupported" },
    { "bad_photometric", ADV_ERR_FORMAT, "PhotometricInterpretation 0 with 1 samples" },
    { "bad_orientation", ADV_ERR_FORMAT, "Orientation 3 unsupported" },
    { "bad_predictor", ADV_ERR_FORMAT, "Predictor 3 unsupported" },
    { "bad_strips", ADV_ERR_FORMAT, "stored in strips, not tiles" },
    { "bad_too_many_tiles", ADV_ERR_LIMIT, "1073741824 tiles exceed the limit of 4194304" },
    { "bad_huge_image", ADV_ERR_LIMIT, "1048576 x 1048576 exceeds the limit of 4294967296 pixels" },
    { "bad_truncated_directory", ADV_ERR_FORMAT, "Can not read TIFF directory" },
    { "bad_truncated_file", ADV_ERR_FORMAT, "Can not read TIFF directory count" },
    { "bad_directory_past_end", ADV_ERR_FORMAT, "Can not read TIFF directory count" },
    { "bad_directory_offset_overflow", ADV_ERR_FORMAT, "Seek error accessing TIFF directory" },
    { "bad_tile_offsets_past_end", ADV_ERR_FORMAT,
      "the tile offsets (TileOffsets, TileByteCounts) cannot be read" },
    { "bad_tile_overlap", ADV_ERR_FORMAT,
      "tile 2 (column 2, row 0): bytes [756, +449) overlaps tile 1 (column 1, row 0)" },
    { "bad_tile_missing", ADV_ERR_FORMAT, "tile 3 (column 0, row 1): bytes [1951, +0) is missing" },
    { "bad_tile_into_directory", ADV_ERR_FORMAT,
      "tile 5 (column 2, row 1): bytes [2773, +328) overlaps the image directory" },
    { "bad_tile_past_end", ADV_ERR_FORMAT, "runs past the end of the file (truncated?)" },
    { "bad_tile_offset_overflow", ADV_ERR_FORMAT,
      "bytes [18446744073709551612, +418) runs past the end" },
    { "bad_tile_over_header", ADV_ERR_FORMAT, "bytes [4, +747) overlaps the TIFF header" },
    { "bad_tile_ratio", ADV_ERR_FORMAT, "is too small for its texels" },
    { "bad_tile_bound", ADV_ERR_FORMAT, "is larger than zlib's bound for its texels" },
    { "bad_tile_uncompressed_short", ADV_ERR_FORMAT, "holds fewer bytes than its texels" },
};

/* Malformed tiles that pass the open's checks fail when read. */
static const bad_case bad_tiles[] = {
    { "bad_tile_zlib", ADV_ERR_FORMAT, "tile 1 (column 1, row 0): bad deflate data:" },
    { "bad_tile_short", ADV_ERR_FORMAT, "short: the stream ends before the tile's last texel" },
    { "bad_tile_long", ADV_ERR_FORMAT, "the stream does not end after the tile's texels" },
    { "bad_tile_trailing", ADV_ERR_FORMAT, "bytes left after the end of the zlib stream" },
    { "bad_tile_truncated_stream", ADV_ERR_FORMAT, "truncated zlib stream" },
    { "bad_tile_packbits", ADV_ERR_FORMAT,
      "tile 0 (column 0, row 0): bad PackBits data: "
      "PackBitsDecode: Not enough data" },
};

static const char* corpus_path(const char* file)
{
    static char name[256];
    snprintf(name, sizeof name, "tiled_image/%s.tif", file);
    return adv_test_data(name);
}

static void expect_one_error(const char* path, const bad_case* b)
{
    char named[4096];
    snprintf(named, sizeof named, "%s: ", path);
    if (!adv_test_log_contains(named) || !adv_test_log_contains(b->message))
        fail_msg("%s: no message naming the file with '%s'", b->file, b->message);
    assert_int_equal(adv_test_log_error_count(), 1);
}

/* stderr into a file while the corpus is read: everything there must have come through the
 * log (the test's log callback prints "advgl[LEVEL]: ..."), nothing from libtiff itself. */
typedef struct stderr_capture {
    int saved;
    char path[4096];
} stderr_capture;

static void stderr_begin(stderr_capture* c, const char* name)
{
    snprintf(c->path, sizeof c->path, "%s", adv_test_out_path(name));
    fflush(stderr);
    c->saved = dup(2);
    int fd = open(c->path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    assert_true(c->saved >= 0 && fd >= 0);
    dup2(fd, 2);
    close(fd);
}

/* The lines printed to stderr outside the log since stderr_begin. */
static int stderr_end(stderr_capture* c)
{
    fflush(stderr);
    dup2(c->saved, 2);
    close(c->saved);
    FILE* f = fopen(c->path, "r");
    assert_non_null(f);
    char line[1024];
    int lines = 0, foreign = 0;
    while (fgets(line, sizeof line, f)) {
        lines++;
        if (strncmp(line, "advgl[", 6) != 0 && ++foreign == 1)
            fprintf(stderr, "printed to stderr outside the log: %s", line);
    }
    fclose(f);
    assert_true(lines > 0); /* the log's own lines did arrive */
    return foreign;
}

/* The negative control: libtiff opened without advgl's handlers prints its error itself. */
static void test_plain_libtiff_would_print(void** st)
{
    (void)st;
    stderr_capture cap;
    stderr_begin(&cap, "tiled_image/stderr_plain.txt");
    fprintf(stderr, "advgl[9]: a line of the log\n");
    TIFF* tif = TIFFOpen(corpus_path("bad_magic"), "r");
    assert_null(tif);
    assert_int_equal(stderr_end(&cap), 1);
}

static void test_corpus_malformed_headers_and_directories(void** st)
{
    (void)st;
    adv_test_log_capture();
    stderr_capture cap;
    stderr_begin(&cap, "tiled_image/stderr_open.txt");
    for (size_t i = 0; i < sizeof bad_cases / sizeof bad_cases[0]; i++) {
        const bad_case* b = &bad_cases[i];
        char path[4096];
        snprintf(path, sizeof path, "%s", corpus_path(b->file));
        adv_test_log_clear();
        adv_tiled_image* t = (adv_tiled_image*)&path; /* must be reset to NULL */
        adv_result r = adv_tiled_image_open(&t, path, NULL);
        if (r != b->result)
            fail_msg("%s: %s, expected %s", b->file, adv_result_string(r),
                     adv_result_string(b->result));
        assert_null(t);
        expect_one_error(path, b);
        /* The same bytes from memory give the same verdict. */
        size_t size;
        uint8_t* data = adv_test_load_file(path, &size);
        assert_non_null(data);
        adv_test_log_clear();
        assert_int_equal(adv_tiled_image_open_memory(&t, data, size, path, NULL), b->result);
        expect_one_error(path, b);
        free(data);
    }
    assert_int_equal(stderr_end(&cap), 0);
}

static void test_corpus_malformed_tiles(void** st)
{
    (void)st;
    adv_test_log_capture();
    stderr_capture cap;
    stderr_begin(&cap, "tiled_image/stderr_tiles.txt");
    for (size_t i = 0; i < sizeof bad_tiles / sizeof bad_tiles[0]; i++) {
        const bad_case* b = &bad_tiles[i];
        char path[4096];
        snprintf(path, sizeof path, "%s", corpus_path(b->file));
        adv_tiled_image* t;
        assert_int_equal(adv_tiled_image_open(&t, path, NULL), ADV_OK);
        adv_image img;
        assert_int_equal(adv_image_init(&img, 40, 24, 3, ADV_PIXEL_U8, NULL), ADV_OK);
        adv_test_log_clear();
        adv_result r = adv_tiled_image_read_rect(t, &img, 0, 0);
        if (r != b->result)
            fail_msg("%s: %s", b->file, adv_result_string(r));
        expect_one_error(path, b);
        /* Another tile of the same file still reads. */
        adv_image last;
        assert_int_equal(adv_image_init(&last, 8, 8, 3, ADV_PIXEL_U8, NULL), ADV_OK);
        assert_int_equal(adv_tiled_image_read_rect(t, &last, 32, 16), ADV_OK);
        assert_pattern(&last, 32, 16);
        adv_image_deinit(&last);
        adv_image_deinit(&img);
        adv_tiled_image_close(t);
    }
    assert_int_equal(stderr_end(&cap), 0);
}

/* libtiff's warnings reach the log as warnings; a probe turns them and the failure to DEBUG. */
static void test_libtiff_warnings_are_logged(void** st)
{
    (void)st;
    adv_test_log_capture();
    adv_log_level level = adv_log_get_level();
    adv_log_set_level(ADV_LOG_WARN);
    const char* path = corpus_path("bad_tile_size");
    adv_tiled_image* t;
    adv_test_log_clear();
    assert_int_equal(adv_tiled_image_open(&t, path, NULL), ADV_ERR_FORMAT);
    assert_true(
        adv_test_log_contains("bad_tile_size.tif: libtiff warning: Nonstandard tile width 8"));
    adv_test_log_clear();
    assert_int_equal(adv_tiled_image_open(&t, path, &(adv_tiled_image_read_desc){ .probe = true }),
                     ADV_ERR_FORMAT);
    assert_false(adv_test_log_contains("bad_tile_size.tif")); /* all at DEBUG, below WARN */
    adv_log_set_level(level);
}

static adv_result fail_at_tile_3(void* user, adv_image* tile, uint32_t x, uint32_t y)
{
    (void)user;
    fill_pattern(tile, x, y);
    return x == 48 && y == 0 ? ADV_ERR_IO : ADV_OK;
}

static void test_writer_misuse_publishes_nothing(void** st)
{
    (void)st;
    adv_test_log_capture();
    char* dir = adv_test_fresh_dir("tiled_image", "writer");
    char path[4096];
    snprintf(path, sizeof path, "%s/w.tif", dir);
    adv_tiled_image_writer* w = NULL;
    adv_test_log_clear();
    assert_int_equal(
        adv_tiled_image_writer_open(
            &w, path, &(adv_tiled_image_write_desc){ .width = 10, .height = 10, .channels = 0 }),
        ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("w.tif: channels (SamplesPerPixel) 0 out of range"));
    assert_null(w);
    assert_int_equal(adv_tiled_image_writer_open(
                         &w, path,
                         &(adv_tiled_image_write_desc){
                             .width = 10, .height = 10, .channels = 1, .tile_size = 24 }),
                     ADV_ERR_INVALID_ARGUMENT);
    assert_true(
        adv_test_log_contains("tile size (TileWidth) 24 out of range 16..4096, a multiple of 16"));
    assert_int_equal(adv_tiled_image_writer_open(
                         &w, path,
                         &(adv_tiled_image_write_desc){
                             .width = 20, .height = 10, .channels = 1, .tile_size = 16 }),
                     ADV_OK);
    adv_image wrong;
    assert_int_equal(adv_image_init(&wrong, 19, 10, 1, ADV_PIXEL_U8, NULL), ADV_OK);
    adv_test_log_clear();
    assert_int_equal(adv_tiled_image_writer_write_rows(w, &wrong), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("rows must be U8 20 wide with 1 channels, at most 10 of "
                                      "them left, not 19 x 10 with 1"));
    adv_test_log_clear();
    assert_int_equal(adv_tiled_image_writer_commit(w), ADV_ERR_INVALID_ARGUMENT);
    assert_true(adv_test_log_contains("0 of 10 rows written; nothing published"));
    assert_int_equal(adv_test_count_entries(dir), 0);
    adv_image_deinit(&wrong);
    /* A fill that fails at one tile stops the writer; its abort leaves nothing. */
    for (uint32_t threads = 1; threads <= 3; threads += 2) {
        assert_int_equal(
            adv_tiled_image_writer_open(&w, path,
                                        &(adv_tiled_image_write_desc){ .width = 100,
                                                                       .height = 40,
                                                                       .channels = 3,
                                                                       .tile_size = 16,
                                                                       .threads = threads }),
            ADV_OK);
        adv_test_log_clear();
        assert_int_equal(adv_tiled_image_writer_fill(w, fail_at_tile_3, NULL), ADV_ERR_IO);
        assert_true(
            adv_test_log_contains("w.tif: tile 3 (column 3, row 0) making its texels failed"));
        assert_int_equal(adv_test_log_error_count(), 1);
        adv_image rows;
        assert_int_equal(adv_image_init(&rows, 100, 1, 3, ADV_PIXEL_U8, NULL), ADV_OK);
        assert_int_equal(adv_tiled_image_writer_write_rows(w, &rows), ADV_ERR_INVALID_ARGUMENT);
        assert_true(adv_test_log_contains("rows after the fill"));
        adv_image_deinit(&rows);
        adv_tiled_image_writer_abort(w);
        assert_int_equal(adv_test_count_entries(dir), 0);
    }
    free(dir);
}

static void test_roam_map_is_independent_of_tiling(void** st)
{
    (void)st;
    const adv_roamgen_desc d = { .size = 4096 };
    adv_image whole, part;
    assert_int_equal(adv_image_init(&whole, 600, 300, 3, ADV_PIXEL_U8, NULL), ADV_OK);
    adv_roamgen_fill(&whole, 1900, 1000, &d); /* covers a labelled crossing: (2048, 1024) */
    assert_false(adv_image_is_uniform(&whole));
    assert_int_equal(adv_image_init(&part, 100, 77, 3, ADV_PIXEL_U8, NULL), ADV_OK);
    for (uint32_t y = 0; y + 77 <= 300; y += 77)
        for (uint32_t x = 0; x + 100 <= 600; x += 100) {
            adv_roamgen_fill(&part, 1900 + x, 1000 + y, &d);
            for (uint32_t j = 0; j < 77; j++)
                assert_memory_equal(adv_image_row_u8(&part, j),
                                    adv_image_row_u8(&whole, y + j) + 3 * x, 300);
        }
    /* The grid line at x = 2048 is black, the label's ink is there. */
    const uint8_t* line = adv_image_row_u8(&whole, 200) + 3 * (2048 - 1900);
    assert_true(line[0] == 16 && line[1] == 16 && line[2] == 16);
    adv_image_deinit(&part);
    adv_image_deinit(&whole);
}

/* Overwrite the bytes of the file's last tile with zeros (found with libtiff itself). */
static void damage_last_tile(const char* path)
{
    TIFF* tif = TIFFOpen(path, "r");
    assert_non_null(tif);
    uint32_t last = TIFFNumberOfTiles(tif) - 1;
    uint64_t at = TIFFGetStrileOffset(tif, last), n = TIFFGetStrileByteCount(tif, last);
    TIFFClose(tif);
    FILE* f = fopen(path, "r+b");
    assert_non_null(f);
    assert_int_equal(fseek(f, (long)at, SEEK_SET), 0);
    for (uint64_t i = 0; i < n; i++)
        fputc(0, f);
    fclose(f);
}

static void test_roam_map_file_and_cache(void** st)
{
    (void)st;
    adv_test_log_capture();
    char* dir = adv_test_fresh_dir("tiled_image", "cache");
    setenv("ADVGL_CACHE", dir, 1);
    const adv_roamgen_desc d = { .size = 512, .tile_size = 128 };
    char path[4096];
    bool made = false;
    assert_int_equal(adv_roamgen_cached(path, sizeof path, &d, &made), ADV_OK);
    assert_true(made);
    assert_non_null(strstr(path, dir));
    assert_non_null(strstr(path, "/roam-v1-512-128.tif"));
    assert_int_equal(adv_roamgen_cached(path, sizeof path, &d, &made), ADV_OK);
    assert_false(made); /* reused */
    /* The file holds the picture. */
    adv_tiled_image* t;
    assert_int_equal(adv_tiled_image_open(&t, path, NULL), ADV_OK);
    adv_image got, want;
    assert_int_equal(adv_image_init(&got, 512, 512, 3, ADV_PIXEL_U8, NULL), ADV_OK);
    assert_int_equal(adv_image_init(&want, 512, 512, 3, ADV_PIXEL_U8, NULL), ADV_OK);
    assert_int_equal(adv_tiled_image_read_rect(t, &got, 0, 0), ADV_OK);
    adv_roamgen_fill(&want, 0, 0, &d);
    assert_memory_equal(got.pixels, want.pixels, 512 * 512 * 3);
    adv_tiled_image_close(t);
    /* A damaged file (its last tile zeroed) is made again. */
    damage_last_tile(path);
    adv_test_log_clear();
    assert_int_equal(adv_roamgen_cached(path, sizeof path, &d, &made), ADV_OK);
    assert_true(made);
    /* The damage is a warning, not an error: the cache handles it (the reader probes). */
    assert_int_equal(adv_test_log_error_count(), 0);
    assert_true(adv_test_log_contains("damaged or not the expected map"));
    assert_int_equal(adv_roamgen_cached(path, sizeof path, &d, &made), ADV_OK);
    assert_false(made);
    assert_int_equal(adv_test_count_entries(dir), 1);
    unsetenv("ADVGL_CACHE");
    adv_image_deinit(&got);
    adv_image_deinit(&want);
    free(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_round_trip_reads_only_covered_tiles),
        cmocka_unit_test(test_libtiff_reads_the_file),
        cmocka_unit_test(test_same_bytes_whatever_the_threads),
        cmocka_unit_test(test_bigtiff),
        cmocka_unit_test(test_corpus_valid_files),
        cmocka_unit_test(test_corpus_malformed_headers_and_directories),
        cmocka_unit_test(test_corpus_malformed_tiles),
        cmocka_unit_test(test_plain_libtiff_would_print),
        cmocka_unit_test(test_libtiff_warnings_are_logged),
        cmocka_unit_test(test_writer_misuse_publishes_nothing),
        cmocka_unit_test(test_roam_map_is_independent_of_tiling),
        cmocka_unit_test(test_roam_map_file_and_cache),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
