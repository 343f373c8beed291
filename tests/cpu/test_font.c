/* Fonts and layout (advgl/font.h, advgl/glyph_atlas.h), against FreeType itself: string widths
 * are FreeType's hinted advances plus FT_Get_Kerning exactly (the test loads the font file on
 * its own FT_Face); the atlas holds FreeType's own glyph bitmaps; UTF-8 decoding follows
 * Unicode's replacement practice and never reads past the end; a missing file, a file that is
 * not a font and bad options fail with ADV_ERR_IO / ADV_ERR_FORMAT / ADV_ERR_INVALID_ARGUMENT. */
#include "advgl_test.h"

#include <advgl/font.h>
#include <advgl/plot.h>

#include <ft2build.h>
#include FT_FREETYPE_H
#include <stdlib.h>
#include <string.h>

/* ---- UTF-8 ------------------------------------------------------------------------------- */

typedef struct utf8_case {
    const char* bytes;
    size_t length;
    uint32_t want[8];
    size_t count;
} utf8_case;

#define U(s, ...)                                                                                  \
    { s, sizeof s - 1, { __VA_ARGS__ }, sizeof((uint32_t[]){ __VA_ARGS__ }) / sizeof(uint32_t) }
enum { R = ADV_UTF8_REPLACEMENT };

/* Each case decoded from an exact-size heap copy (ASan sees any read past the end). The
 * malformed ones are the examples of Unicode 15, section 3.9 ("U+FFFD Substitution of Maximal
 * Subparts"), and the usual overlong, surrogate and out-of-range forms. */
static void test_utf8_decode(void** state)
{
    (void)state;
    static const utf8_case cases[] = {
        U("A", 'A'),
        U("\xc3\xa9", 0xE9),
        U("\xe2\x82\xac", 0x20AC),
        U("\xf0\x9f\x98\x80", 0x1F600),
        U("\xf4\x8f\xbf\xbf", 0x10FFFF),
        U("\xef\xbf\xbd", R),                          /* a real U+FFFD */
        U("\xc0\xaf", R, R),                           /* overlong '/' */
        U("\xe0\x80\xaf", R, R, R),                    /* overlong, 3 bytes */
        U("\xed\xa0\x80", R, R, R),                    /* a surrogate */
        U("\xf4\x90\x80\x80", R, R, R, R),             /* past U+10FFFF */
        U("\xf8\x88\x80\x80\x80", R, R, R, R, R),      /* 5-byte form */
        U("\x80\xbf", R, R),                           /* stray continuations */
        U("\xe1\x80\xe2\xf0\x91\x92\xf1\xbf\x41", R, R, R, R, 'A'), /* Unicode's table 3-11 */
        U("a\xe2\x82", 'a', R),                        /* truncated at the end */
        U("\xf0\x9f\x98", R),                          /* truncated 4-byte */
        U("\xfe\xff", R, R),
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const utf8_case* c = &cases[i];
        char* copy = malloc(c->length);
        assert_non_null(copy);
        memcpy(copy, c->bytes, c->length);
        uint32_t got[16];
        size_t n = 0;
        for (size_t pos = 0; pos < c->length && n < 16;)
            got[n++] = adv_utf8_decode(copy, c->length, &pos);
        if (n != c->count || memcmp(got, c->want, n * sizeof *got) != 0) {
            print_error("case %zu: %zu code points, want %zu (first %04X, want %04X)\n", i, n,
                        c->count, n ? got[0] : 0, c->want[0]);
            fail();
        }
        free(copy);
    }
}

/* ---- FreeType's own numbers --------------------------------------------------------------- */

/* The code points of valid UTF-8 (the test's own decoder: valid input only). */
static size_t codepoints_of(const char* s, uint32_t* out)
{
    size_t n = 0;
    for (const unsigned char* p = (const unsigned char*)s; *p;) {
        uint32_t c = *p;
        int more = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
        c &= more == 3 ? 0x07 : more == 2 ? 0x0F : more == 1 ? 0x1F : 0x7F;
        p++;
        for (int k = 0; k < more; k++)
            c = c << 6 | (*p++ & 0x3Fu);
        out[n++] = c;
    }
    return n;
}

/* A string's pen advance as FreeType gives it: hinted advances plus grid-fitted kerning. */
static long ft_width(FT_Face face, const char* s, bool kerning)
{
    uint32_t cps[256];
    size_t n = codepoints_of(s, cps);
    long pen = 0;
    FT_UInt prev = 0;
    for (size_t i = 0; i < n; i++) {
        FT_UInt g = FT_Get_Char_Index(face, cps[i]);
        if (kerning && prev && g) {
            FT_Vector k;
            assert_int_equal(FT_Get_Kerning(face, prev, g, FT_KERNING_DEFAULT, &k), 0);
            pen += k.x;
        }
        assert_int_equal(FT_Load_Glyph(face, g, FT_LOAD_DEFAULT), 0);
        pen += face->glyph->advance.x;
        prev = g;
    }
    return pen;
}

static const char* const strings[] = {
    "AVATAR", "To Wa Yo", "Typography: LT Ty P. F.", "Hello, world", "level 3 of 11",
    "\xc3\x86r\xc3\xb8 \xce\xa3\xce\xa9 \xce\xbb = 2.5\xc2\xb5m", "AV", "r.", "quick brown fox",
};

static void test_widths_equal_freetype_advances_plus_kerning(void** state)
{
    (void)state;
    static const uint32_t sizes[] = { 10, 15, 19, 23, 40, 64 };
    FT_Library lib;
    assert_int_equal(FT_Init_FreeType(&lib), 0);
    bool kerned = false;
    for (size_t si = 0; si < sizeof sizes / sizeof sizes[0]; si++) {
        adv_font* font = NULL;
        assert_int_equal(adv_font_create(&font, &(adv_font_desc){ .pixel_size = sizes[si] }), ADV_OK);
        assert_string_equal(adv_font_family(font), "DejaVu Sans");
        adv_glyph_atlas atlas;
        assert_int_equal(adv_font_atlas_init(&atlas, font, NULL), ADV_OK);
        FT_Face face;
        assert_int_equal(FT_New_Face(lib, adv_font_path(font), 0, &face), 0);
        assert_int_equal(FT_Set_Pixel_Sizes(face, 0, sizes[si]), 0);
        assert_true(FT_HAS_KERNING(face)); /* DejaVu 2.37 has a 'kern' table */
        assert_int_equal(atlas.line_height, face->size->metrics.height);
        for (size_t i = 0; i < sizeof strings / sizeof strings[0]; i++) {
            adv_text_extent e;
            adv_glyph_layout_build(NULL, 0, &atlas, strings[i], SIZE_MAX, &e);
            long want = ft_width(face, strings[i], true);
            if (e.width != want)
                fail_msg("%u px \"%s\": width %d/64, FreeType %ld/64", sizes[si], strings[i],
                         e.width, want);
            /* Negative control: without kerning the width differs for the kerned strings. */
            if (want != ft_width(face, strings[i], false))
                kerned = true;
        }
        /* Two lines: the wider one's width, two line heights. */
        adv_text_extent e;
        adv_glyph_layout_build(NULL, 0, &atlas, "AV\nquick brown fox", SIZE_MAX, &e);
        assert_int_equal(e.width, ft_width(face, "quick brown fox", true));
        assert_int_equal(e.lines, 2);
        assert_int_equal(e.height, 2 * face->size->metrics.height);
        FT_Done_Face(face);
        adv_glyph_atlas_deinit(&atlas);
        adv_font_destroy(font);
    }
    assert_true(kerned); /* kerning was exercised, not all zero */
    FT_Done_FreeType(lib);
}

/* The atlas's texels of each glyph are FreeType's own bitmap of it, at its bitmap_left/top. */
static void test_atlas_holds_freetype_bitmaps(void** state)
{
    (void)state;
    adv_font* font = NULL;
    assert_int_equal(adv_font_create(&font, &(adv_font_desc){ .pixel_size = 15 }), ADV_OK);
    adv_glyph_atlas atlas;
    assert_int_equal(adv_font_atlas_init(&atlas, font, NULL), ADV_OK);
    FT_Library lib;
    FT_Face face;
    assert_int_equal(FT_Init_FreeType(&lib), 0);
    assert_int_equal(FT_New_Face(lib, adv_font_path(font), 0, &face), 0);
    assert_int_equal(FT_Set_Pixel_Sizes(face, 0, 15), 0);
    assert_true(atlas.glyph_count > 250);
    assert_int_equal(atlas.glyphs[atlas.fallback].codepoint, ADV_UTF8_REPLACEMENT);
    for (size_t i = 0; i < atlas.glyph_count; i++) {
        const adv_glyph* g = &atlas.glyphs[i];
        assert_int_equal(FT_Load_Char(face, g->codepoint, FT_LOAD_RENDER), 0);
        const FT_Bitmap* bm = &face->glyph->bitmap;
        assert_int_equal(g->w, bm->width);
        assert_int_equal(g->h, bm->rows);
        assert_int_equal(g->left, face->glyph->bitmap_left);
        assert_int_equal(g->top, face->glyph->bitmap_top);
        assert_int_equal(g->advance, face->glyph->advance.x);
        assert_true(g->x + g->w <= atlas.image.width && g->y + g->h <= atlas.image.height);
        for (uint32_t y = 0; y < g->h; y++)
            assert_memory_equal(adv_image_row_u8(&atlas.image, g->y + y) + g->x,
                                bm->buffer + (ptrdiff_t)y * bm->pitch, g->w);
    }
    /* No two glyphs overlap (with their one-texel padding). */
    for (size_t i = 0; i < atlas.glyph_count; i++)
        for (size_t j = i + 1; j < atlas.glyph_count; j++) {
            const adv_glyph *a = &atlas.glyphs[i], *b = &atlas.glyphs[j];
            if (!a->w || !b->w)
                continue;
            bool apart = a->x + a->w < b->x || b->x + b->w < a->x || a->y + a->h < b->y ||
                         b->y + b->h < a->y;
            assert_true(apart);
        }
    /* A code point the atlas lacks draws U+FFFD's glyph. */
    assert_false(adv_glyph_atlas_has(&atlas, 0x4E00));
    assert_ptr_equal(adv_glyph_atlas_find(&atlas, 0x4E00), &atlas.glyphs[atlas.fallback]);
    FT_Done_Face(face);
    FT_Done_FreeType(lib);
    adv_glyph_atlas_deinit(&atlas);
    adv_font_destroy(font);
}

/* SDF glyphs: FreeType's FT_RENDER_MODE_SDF, 128 on the edge and above it inside. */
static void test_sdf_atlas(void** state)
{
    (void)state;
    adv_font* font = NULL;
    assert_int_equal(adv_font_create(&font, &(adv_font_desc){ .pixel_size = 32 }), ADV_OK);
    adv_glyph_atlas atlas;
    static const uint32_t cps[] = { 'l', 'o', ' ' };
    assert_int_equal(adv_font_atlas_init(&atlas, font,
                                         &(adv_font_atlas_desc){ .mode = ADV_GLYPH_SDF,
                                                                 .codepoints = cps,
                                                                 .codepoint_count = 3 }),
                     ADV_OK);
    assert_int_equal(atlas.mode, ADV_GLYPH_SDF);
    assert_true(atlas.sdf_spread == 8.0f);
    const adv_glyph* o = adv_glyph_atlas_find(&atlas, 'o');
    /* The ring of 'o': its centre (the counter) is outside, its left stroke inside. */
    const uint8_t* mid = adv_image_row_u8(&atlas.image, o->y + o->h / 2) + o->x;
    assert_true(mid[o->w / 2] < 128);
    int inside = 0;
    for (uint32_t x = 0; x < o->w; x++)
        inside += mid[x] > 128;
    assert_true(inside >= 4);
    assert_true(mid[0] < 64); /* the spread's margin around the outline */
    /* What a coverage atlas would not pass: the glyph is the coverage glyph grown by the
     * spread on each side, its outer texel is a full spread away (0), and the values climb to
     * the edge over the spread, about 128 / 8 a texel, not in one or two anti-aliased texels. */
    adv_glyph_atlas cov;
    assert_int_equal(adv_font_atlas_init(&cov, font,
                                         &(adv_font_atlas_desc){ .mode = ADV_GLYPH_COVERAGE,
                                                                 .codepoints = cps,
                                                                 .codepoint_count = 3 }),
                     ADV_OK);
    const adv_glyph* oc = adv_glyph_atlas_find(&cov, 'o');
    print_message("'o' at 32 px: SDF %u x %u, coverage %u x %u\n", o->w, o->h, oc->w, oc->h);
    assert_int_equal(o->w, oc->w + 16);
    assert_int_equal(o->h, oc->h + 16);
    assert_true(mid[0] <= 8);
    int ramp = 0; /* texels strictly between outside and the edge, left of the stroke */
    for (uint32_t x = 0; x < o->w / 2 && mid[x] <= 128; x++)
        ramp += mid[x] > 8 && mid[x] < 128;
    print_message("'o' SDF ramp: %d texels between 8 and 128\n", ramp);
    assert_true(ramp >= 5);
    adv_glyph_atlas_deinit(&cov);
    adv_glyph_atlas_deinit(&atlas);
    adv_font_destroy(font);
}

/* ---- bad input -------------------------------------------------------------------------- */

/* r is want and an error naming needle was logged; the log cleared. */
static void expect_error(adv_result r, adv_result want, const char* needle)
{
    assert_int_equal(r, want);
    if (!adv_test_log_contains(needle))
        fail_msg("no logged message names \"%s\"", needle);
    adv_test_log_clear();
}

static void test_missing_and_bad_font_files(void** state)
{
    (void)state;
    adv_test_log_capture();
    adv_test_log_clear();
    adv_font* font = (adv_font*)1;
    expect_error(adv_font_create(&font, &(adv_font_desc){ .path = "/nonexistent/no-such-font.ttf" }),
                 ADV_ERR_IO, "/nonexistent/no-such-font.ttf: cannot open font");
    assert_null(font);
    const char* path = adv_test_data("utf8/ascii.txt");
    expect_error(adv_font_create(&font, &(adv_font_desc){ .path = path }), ADV_ERR_FORMAT,
                 "ascii.txt: not a font");
    assert_null(font);
    expect_error(adv_font_create(&font, &(adv_font_desc){ .pixel_size = 5000 }),
                 ADV_ERR_INVALID_ARGUMENT, "pixel_size 5000");
    assert_int_equal(adv_font_create(&font, NULL), ADV_OK);
    adv_glyph_atlas atlas;
    expect_error(adv_font_atlas_init(&atlas, font,
                                     &(adv_font_atlas_desc){ .mode = ADV_GLYPH_SDF,
                                                             .sdf_spread = 99 }),
                 ADV_ERR_INVALID_ARGUMENT, "sdf_spread 99");
    assert_null(atlas.glyphs);
    static const uint32_t none[] = { 0x4E00 }; /* DejaVu Sans has no CJK */
    expect_error(adv_font_atlas_init(&atlas, font,
                                     &(adv_font_atlas_desc){ .codepoints = none,
                                                             .codepoint_count = 1 }),
                 ADV_ERR_FORMAT, "none of the 1 codepoints");
    adv_font_destroy(font);
    adv_font_destroy(NULL);
}

/* The bitmap atlas lays out like plot.h: 6 px a character, 9 px a line. */
static void test_bitmap_atlas_layout(void** state)
{
    (void)state;
    adv_glyph_atlas atlas;
    assert_int_equal(adv_glyph_atlas_init_bitmap(&atlas), ADV_OK);
    adv_text_extent e;
    size_t n = adv_glyph_layout_build(NULL, 0, &atlas, "Ag 1.5\nlevel 3", SIZE_MAX, &e);
    assert_int_equal(n, 13); /* spaces are cells too */
    assert_int_equal(e.width, 7 * 6 * 64);
    assert_int_equal(e.lines, 2);
    adv_glyph_quad q[13];
    assert_int_equal(adv_glyph_layout_build(q, 13, &atlas, "Ag 1.5\nlevel 3", SIZE_MAX, NULL), 13);
    assert_true(q[1].x0 == 6.0f && q[1].y1 == 9.0f && q[6].x0 == 0.0f && q[6].y1 == 0.0f);
    /* '\xff' is not in the atlas: drawn as '?' */
    assert_ptr_equal(adv_glyph_atlas_find(&atlas, 0xFF), adv_glyph_atlas_find(&atlas, '?'));
    adv_glyph_atlas_deinit(&atlas);
    adv_glyph_atlas_deinit(&atlas);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_utf8_decode),
        cmocka_unit_test(test_widths_equal_freetype_advances_plus_kerning),
        cmocka_unit_test(test_atlas_holds_freetype_bitmaps),
        cmocka_unit_test(test_sdf_atlas),
        cmocka_unit_test(test_missing_and_bad_font_files),
        cmocka_unit_test(test_bitmap_atlas_layout),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
