/* PNG encode and decode: advgl (libspng, through adv_png_write / adv_png_read) against libpng
 * used directly, on the same 2048 x 2048 RGBA8 image (smooth gradients plus noise, so the
 * filters and zlib both have work), zlib level 6, adaptive filtering in both, to files in
 * $TMPDIR (default /tmp). Prints the median of 7 runs of each and the ratio advgl / libpng
 * (below 1: advgl is faster). Not a test: nothing is asserted about time. */
#include <advgl/png.h>

#include <math.h>
#include <png.h>
#include <spng.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

enum { SIZE = 2048, RUNS = 7, LEVEL = 6 };

static double now_ms(void) { return adv_time_seconds() * 1e3; }

/* Gradients, a few soft rings and +-6 levels of xorshift noise; alpha a gentle ramp. */
static void make_image(adv_image* img)
{
    if (adv_image_init(img, SIZE, SIZE, 4, ADV_PIXEL_U8, NULL) != ADV_OK)
        exit(1);
    uint32_t s = 0x12345678u;
    for (uint32_t y = 0; y < SIZE; y++) {
        uint8_t* row = adv_image_row_u8(img, y);
        for (uint32_t x = 0; x < SIZE; x++) {
            double dx = x - SIZE * 0.4, dy = y - SIZE * 0.6;
            double ring = 0.5 + 0.5 * sin(sqrt(dx * dx + dy * dy) / 40.0);
            double base[4] = { x / (double)SIZE, y / (double)SIZE, ring,
                               0.75 + 0.25 * x / (double)SIZE };
            for (int c = 0; c < 4; c++) {
                s ^= s << 13;
                s ^= s >> 17;
                s ^= s << 5;
                double noise = c == 3 ? 0.0 : (double)(s % 13) - 6.0;
                double v = base[c] * 255.0 + noise;
                row[4 * x + c] = (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : v + 0.5);
            }
        }
    }
}

/* ---- libpng, the peer ---------------------------------------------------------------- */

static int libpng_write(const char* path, const adv_image* img)
{
    FILE* fp = fopen(path, "wb");
    if (!fp)
        return -1;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        fclose(fp);
        return -1;
    }
    png_init_io(png, fp);
    png_set_compression_level(png, LEVEL);
    png_set_filter(png, 0, PNG_ALL_FILTERS); /* what libspng does by default */
    png_set_IHDR(png, info, img->width, img->height, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (uint32_t y = 0; y < img->height; y++)
        png_write_row(png, adv_image_row_u8(img, y));
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return fclose(fp) == 0 ? 0 : -1;
}

/* Decode to RGBA8 into a new image, allocated here as adv_png_read allocates its own. */
static int libpng_read(const char* path, adv_image* img)
{
    if (adv_image_init(img, SIZE, SIZE, 4, ADV_PIXEL_U8, NULL) != ADV_OK)
        return -1;
    FILE* fp = fopen(path, "rb");
    if (!fp)
        return -1;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, NULL);
        fclose(fp);
        return -1;
    }
    png_init_io(png, fp);
    png_read_info(png, info);
    if (png_get_image_width(png, info) != img->width ||
        png_get_image_height(png, info) != img->height)
        longjmp(png_jmpbuf(png), 1);
    for (uint32_t y = 0; y < img->height; y++)
        png_read_row(png, adv_image_row_u8(img, y), NULL);
    png_read_end(png, NULL);
    png_destroy_read_struct(&png, &info, NULL);
    fclose(fp);
    return 0;
}

static long file_size(const char* path)
{
    struct stat st;
    return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

static bool same_pixels(const adv_image* a, const adv_image* b)
{
    return a->width == b->width && a->height == b->height && a->channels == b->channels &&
           memcmp(a->pixels, b->pixels, a->stride * a->height) == 0;
}

int main(void)
{
    const char* tmp = getenv("TMPDIR");
    char ours[4096], theirs[4096];
    snprintf(ours, sizeof ours, "%s/bench_png_advgl.png", tmp && *tmp ? tmp : "/tmp");
    snprintf(theirs, sizeof theirs, "%s/bench_png_libpng.png", tmp && *tmp ? tmp : "/tmp");

    adv_image img, back;
    make_image(&img);
    double enc_a[RUNS], enc_b[RUNS], dec_a[RUNS], dec_b[RUNS];
    const adv_png_write_desc desc = { .compression_level = LEVEL };
    for (int i = 0; i < RUNS; i++) {
        double t0 = now_ms();
        if (adv_png_write(ours, &img, &desc) != ADV_OK)
            return 1;
        double t1 = now_ms();
        if (libpng_write(theirs, &img) != 0)
            return 1;
        double t2 = now_ms();
        adv_image decoded;
        if (adv_png_read(&decoded, ours, NULL) != ADV_OK)
            return 1;
        double t3 = now_ms();
        if (libpng_read(theirs, &back) != 0)
            return 1;
        double t4 = now_ms();
        /* Each decoder read the other's file correctly too? Check once, outside the timing. */
        if (i == 0 && (!same_pixels(&decoded, &img) || !same_pixels(&back, &img))) {
            fprintf(stderr, "bench_png: decoded pixels differ from the source\n");
            return 1;
        }
        adv_image_deinit(&decoded);
        adv_image_deinit(&back);
        enc_a[i] = t1 - t0;
        enc_b[i] = t2 - t1;
        dec_a[i] = t3 - t2;
        dec_b[i] = t4 - t3;
    }
    long size_a = file_size(ours), size_b = file_size(theirs);
    double ea = adv_median(enc_a, RUNS), eb = adv_median(enc_b, RUNS);
    double da = adv_median(dec_a, RUNS), db = adv_median(dec_b, RUNS);
    printf("PNG %dx%d RGBA8, zlib level %d, adaptive filters, median of %d runs\n", SIZE, SIZE,
           LEVEL, RUNS);
    printf("%-8s %14s %14s %16s\n", "", "advgl/libspng", "libpng", "ratio advgl/peer");
    printf("%-8s %11.1f ms %11.1f ms %16.2f\n", "encode", ea, eb, ea / eb);
    printf("%-8s %11.1f ms %11.1f ms %16.2f\n", "decode", da, db, da / db);
    printf("%-8s %11.2f MB %11.2f MB %16.3f\n", "size", size_a / 1e6, size_b / 1e6,
           (double)size_a / (double)size_b);
    printf("(libspng %s, libpng %s)\n", spng_version_string(), png_get_libpng_ver(NULL));
    remove(ours);
    remove(theirs);
    adv_image_deinit(&img);
    return 0;
}
