/* Texture-mapped text (advgl/font_gl.h) against FreeType's own rendering: each glyph drawn at
 * 1:1 from the coverage atlas matches FT_Render_Glyph's anti-aliased bitmap of it at that size
 * (rendered here on the test's own FT_Face) with RMS under 0.05; SDF glyphs magnified 16x keep
 * an edge under 1.5 px wide (pixels of its 10%-90% rise) where the coverage atlas's is over 8. Negative controls: a glyph
 * compared with another glyph's bitmap, and with its own shifted by a pixel, fail the bound.
 * A panel label (advgl/text.h) is FreeType's text with its kerning, where the header says. */
#include "advgl_test.h"

#include <advgl/font.h>
#include <advgl/font_gl.h>
#include <advgl/text.h>

#include <ft2build.h>
#include FT_FREETYPE_H
#include <math.h>

enum { CELL = 32, COLS = 12, ROWS = 8, W = CELL * COLS, H = CELL * ROWS, SIZE = 16 };

static void begin(adv_target* rt, int w, int h)
{
    assert_int_equal(
        adv_target_init(rt, &(adv_target_desc){ .width = w, .height = h, .depth = ADV_DEPTH_NONE }),
        ADV_OK);
    adv_target_bind(rt);
    glViewport(0, 0, w, h);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
}

/* Layout pixels to clip space: scale, then the pen at (px, py) pixels of a w x h target (y up). */
static void ortho(float m[16], int w, int h, float px, float py, float scale)
{
    const float t[16] = { 2.0f * scale / (float)w, 0, 0, 0, 0, 2.0f * scale / (float)h, 0, 0,
                          0, 0, 1, 0, 2.0f * px / (float)w - 1.0f, 2.0f * py / (float)h - 1.0f, 0, 1 };
    memcpy(m, t, sizeof t);
}

/* Coverage (red / 255) at pixel (x, y), y up. */
static double at(const adv_image* img, int x, int y)
{
    if (x < 0 || y < 0 || x >= (int)img->width || y >= (int)img->height)
        return 0;
    return adv_image_row_u8(img, img->height - 1 - (uint32_t)y)[4 * x] / 255.0;
}

/* RMS between the picture around pen (px, py) and FreeType's bitmap of glyph placed at the pen
 * shifted by dx: over the bitmap's box plus a pixel all round. */
static double glyph_rms(const adv_image* img, FT_Face face, uint32_t cp, int px, int py, int dx)
{
    assert_int_equal(FT_Load_Char(face, cp, FT_LOAD_RENDER), 0);
    const FT_Bitmap* bm = &face->glyph->bitmap;
    int x0 = px + face->glyph->bitmap_left + dx, top = py + face->glyph->bitmap_top;
    double sum = 0;
    int n = 0;
    for (int r = -1; r <= (int)bm->rows; r++)
        for (int c = -1; c <= (int)bm->width; c++) {
            double want = r >= 0 && c >= 0 && r < (int)bm->rows && c < (int)bm->width
                              ? bm->buffer[(ptrdiff_t)r * bm->pitch + c] / 255.0
                              : 0.0;
            double d = at(img, x0 + c, top - 1 - r) - want;
            sum += d * d;
            n++;
        }
    return sqrt(sum / n);
}

static void test_glyphs_match_freetype_at_one_to_one(void** state)
{
    (void)state;
    adv_font* font = NULL;
    assert_int_equal(adv_font_create(&font, &(adv_font_desc){ .pixel_size = SIZE }), ADV_OK);
    adv_glyph_atlas atlas;
    assert_int_equal(adv_font_atlas_init(&atlas, font, NULL), ADV_OK);
    adv_font_gl f;
    assert_int_equal(adv_font_gl_init(&f, &atlas), ADV_OK);
    FT_Library lib;
    FT_Face face;
    assert_int_equal(FT_Init_FreeType(&lib), 0);
    assert_int_equal(FT_New_Face(lib, adv_font_path(font), 0, &face), 0);
    assert_int_equal(FT_Set_Pixel_Sizes(face, 0, SIZE), 0);

    adv_target rt = { 0 };
    begin(&rt, W, H);
    /* Printable ASCII, one glyph per cell, pen 8 px in and 10 px up from the cell's corner. */
    for (uint32_t c = 33; c < 127; c++) {
        int i = (int)(c - 33);
        char s[2] = { (char)c, 0 };
        float m[16];
        ortho(m, W, H, (float)(i % COLS * CELL + 8), (float)(i / COLS * CELL + 10), 1);
        assert_int_equal(adv_font_gl_draw(&f, m, s, NULL), ADV_OK);
    }
    adv_image got = { 0 };
    assert_int_equal(adv_target_read(&rt, &got, ADV_PIXEL_U8), ADV_OK);
    double worst = 0;
    for (uint32_t c = 33; c < 127; c++) {
        int i = (int)(c - 33), px = i % COLS * CELL + 8, py = i / COLS * CELL + 10;
        double rms = glyph_rms(&got, face, c, px, py, 0);
        if (rms > worst)
            worst = rms;
        if (rms >= 0.05)
            fail_msg("'%c': RMS %.4f against FreeType's bitmap", (char)c, rms);
    }
    print_message("worst glyph RMS against FreeType: %.5f\n", worst);
    /* Negative controls: 'A' against 'B', and 'H' one pixel off. */
    assert_true(glyph_rms(&got, face, 'B', ('A' - 33) % COLS * CELL + 8, ('A' - 33) / COLS * CELL + 10, 0) > 0.05);
    assert_true(glyph_rms(&got, face, 'H', ('H' - 33) % COLS * CELL + 8, ('H' - 33) / COLS * CELL + 10, 1) > 0.05);
    adv_image_deinit(&got);
    adv_target_deinit(&rt);
    FT_Done_Face(face);
    FT_Done_FreeType(lib);
    adv_font_gl_deinit(&f);
    adv_glyph_atlas_deinit(&atlas);
    adv_font_destroy(font);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "font_1to1");
}

/* The width of the left edge of a vertical stem along row y: how many pixels from the first
 * at or over 10% coverage lie below 90% (the pixels of its 10%-90% rise). */
static double edge_width(const adv_image* img, int y)
{
    int x = 0;
    while (x < (int)img->width && at(img, x, y) < 0.1)
        x++;
    assert_true(x < (int)img->width);
    int n = 0;
    for (; x < (int)img->width && at(img, x, y) < 0.9; x++)
        n++;
    assert_true(x < (int)img->width); /* it does reach 90% */
    return n;
}

static double magnified_edge(adv_font* font, adv_glyph_mode mode)
{
    enum { MW = 160, MH = 300, MAG = 16 };
    static const uint32_t cps[] = { 'l' };
    adv_glyph_atlas atlas;
    assert_int_equal(adv_font_atlas_init(&atlas, font,
                                         &(adv_font_atlas_desc){ .mode = mode, .codepoints = cps,
                                                                 .codepoint_count = 1 }),
                     ADV_OK);
    adv_font_gl f;
    assert_int_equal(adv_font_gl_init(&f, &atlas), ADV_OK);
    adv_target rt = { 0 };
    begin(&rt, MW, MH);
    float m[16];
    ortho(m, MW, MH, 20, 40, MAG);
    assert_int_equal(adv_font_gl_draw(&f, m, "l", NULL), ADV_OK);
    adv_image got = { 0 };
    assert_int_equal(adv_target_read(&rt, &got, ADV_PIXEL_U8), ADV_OK);
    /* The widest of 9 rows across the middle of the stem ('l' is SIZE * 0.76 px tall above the
     * baseline at y = 40). */
    double w = 0;
    for (int k = -4; k <= 4; k++) {
        double e = edge_width(&got, 40 + MAG * SIZE * 3 / 8 + 7 * k);
        w = e > w ? e : w;
    }
    adv_image_deinit(&got);
    adv_target_deinit(&rt);
    adv_font_gl_deinit(&f);
    adv_glyph_atlas_deinit(&atlas);
    return w;
}

static void test_sdf_edges_stay_sharp_at_16x(void** state)
{
    (void)state;
    adv_font* font = NULL;
    assert_int_equal(adv_font_create(&font, &(adv_font_desc){ .pixel_size = SIZE }), ADV_OK);
    double sdf = magnified_edge(font, ADV_GLYPH_SDF);
    double coverage = magnified_edge(font, ADV_GLYPH_COVERAGE);
    print_message("edge width at 16x: SDF %.0f px, coverage %.0f px\n", sdf, coverage);
    assert_true(sdf < 1.5);
    assert_true(coverage > 8.0);
    adv_font_destroy(font);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "font_sdf");
}

enum { LW = 200, LH = 64 };

/* RMS between img (LW x LH) and text composed from FreeType's bitmaps, white "over" black, pen
 * starting at pen (26.6) on baseline (pixels from the top), with or without kerning. */
static double label_rms(const adv_image* img, FT_Face face, const char* text, long pen,
                        long baseline, bool kerning)
{
    static double want[LH][LW]; /* rows from the top */
    memset(want, 0, sizeof want);
    FT_UInt prev = 0;
    for (const char* c = text; *c; c++) {
        FT_UInt g = FT_Get_Char_Index(face, (FT_ULong)*c);
        FT_Vector k = { 0, 0 };
        if (prev && kerning)
            FT_Get_Kerning(face, prev, g, FT_KERNING_DEFAULT, &k);
        pen += k.x;
        assert_int_equal(FT_Load_Glyph(face, g, FT_LOAD_RENDER), 0);
        const FT_Bitmap* bm = &face->glyph->bitmap;
        for (int r = 0; r < (int)bm->rows; r++)
            for (int col = 0; col < (int)bm->width; col++) {
                int x = (int)(pen / 64) + face->glyph->bitmap_left + col;
                int y = (int)baseline - face->glyph->bitmap_top + r;
                double a = bm->buffer[(ptrdiff_t)r * bm->pitch + col] / 255.0;
                if (x >= 0 && x < LW && y >= 0 && y < LH)
                    want[y][x] = a + (1 - a) * want[y][x];
            }
        pen += face->glyph->advance.x;
        prev = g;
    }
    double sum = 0;
    for (int y = 0; y < LH; y++)
        for (int x = 0; x < LW; x++) {
            double d = adv_image_row_u8(img, (uint32_t)y)[4 * x] / 255.0 - want[y][x];
            sum += d * d;
        }
    return sqrt(sum / (LW * LH));
}

/* A label (advgl/text.h, default font, scale 2: DejaVu Sans at 19 px) is FreeType's glyphs at
 * the pen positions of its advances and kerning, the first baseline `scale` + ascender pixels
 * below the box's top: composed here from FT_Render_Glyph bitmaps, white "over" black. */
static void test_label_is_freetype_text(void** state)
{
    (void)state;
    enum { X = 5, Y = 7, S = 2, PX = 9 * S + 1 };
    static const char text[] = "AVATAR To";
    adv_text t;
    assert_int_equal(adv_text_init(&t), ADV_OK);
    adv_target rt = { 0 };
    begin(&rt, LW, LH);
    assert_int_equal(adv_text_draw(&t, X, Y, text,
                                   &(adv_text_style){ .scale = S, .background_none = true }),
                     ADV_OK);
    adv_image got = { 0 };
    assert_int_equal(adv_target_read(&rt, &got, ADV_PIXEL_U8), ADV_OK);
    adv_text_deinit(&t);

    FT_Library lib;
    FT_Face face;
    char path[4096];
    assert_int_equal(adv_font_find(path, sizeof path, NULL), ADV_OK);
    assert_int_equal(FT_Init_FreeType(&lib), 0);
    assert_int_equal(FT_New_Face(lib, path, 0, &face), 0);
    assert_int_equal(FT_Set_Pixel_Sizes(face, 0, PX), 0);
    double rms = label_rms(&got, face, text, (X + S) * 64,
                           Y + S + face->size->metrics.ascender / 64, true);
    print_message("label against FreeType: RMS %.5f over %d x %d\n", rms, LW, LH);
    assert_true(rms < 0.01);
    /* Negative control: the same text composed without its kerning. */
    double unkerned = label_rms(&got, face, text, (X + S) * 64,
                                Y + S + face->size->metrics.ascender / 64, false);
    print_message("without kerning: RMS %.5f\n", unkerned);
    assert_true(unkerned > 0.02);
    FT_Done_Face(face);
    FT_Done_FreeType(lib);
    adv_image_deinit(&got);
    adv_target_deinit(&rt);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "font_label");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_glyphs_match_freetype_at_one_to_one),
        cmocka_unit_test(test_sdf_edges_stay_sharp_at_16x),
        cmocka_unit_test(test_label_is_freetype_text),
    };
    return cmocka_run_group_tests(tests, adv_test_gl_setup, adv_test_gl_teardown);
}
