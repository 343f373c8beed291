/* advgl_image: glyph atlases, UTF-8 decoding and line layout (advgl/glyph_atlas.h). */
#include <advgl/glyph_atlas.h>
#include <advgl/plot.h>

#include <stdlib.h>
#include <string.h>

void adv_glyph_atlas_deinit(adv_glyph_atlas* atlas)
{
    ADV_ASSERT(atlas);
    adv_image_deinit(&atlas->image);
    free(atlas->glyphs);
    free(atlas->kerns);
    *atlas = (adv_glyph_atlas){ 0 };
}

/* plot.h's cells, printable ASCII in one row of the atlas, '?' doubling as the fallback. */
adv_result adv_glyph_atlas_init_bitmap(adv_glyph_atlas* atlas)
{
    ADV_ASSERT(atlas);
    *atlas = (adv_glyph_atlas){ 0 };
    enum { FIRST = 32, COUNT = 95, CW = ADV_PLOT_FONT_ADVANCE, CH = ADV_PLOT_FONT_LINE };
    adv_image cells = { 0 };
    adv_result r = adv_image_init(&cells, COUNT * CW, CH, 4, ADV_PIXEL_U8, NULL);
    if (r == ADV_OK)
        r = adv_image_init(&atlas->image, COUNT * CW, CH, 1, ADV_PIXEL_U8, NULL);
    atlas->glyphs = calloc(COUNT, sizeof *atlas->glyphs);
    if (r != ADV_OK || !atlas->glyphs) {
        adv_image_deinit(&cells);
        adv_glyph_atlas_deinit(atlas);
        return r != ADV_OK ? r : ADV_ERR_OUT_OF_MEMORY;
    }
    for (int i = 0; i < COUNT; i++) {
        char s[2] = { (char)(FIRST + i), 0 };
        adv_plot_text(&cells, i * CW, 0, s, 1, (adv_plot_color){ 255, 255, 255, 255 });
        atlas->glyphs[i] = (adv_glyph){ .codepoint = (uint32_t)(FIRST + i), .x = (uint32_t)(i * CW),
                                        .w = CW, .h = CH, .top = CH, .advance = CW * 64 };
        if (FIRST + i == '?')
            atlas->fallback = (size_t)i;
    }
    for (uint32_t y = 0; y < CH; y++)
        for (uint32_t x = 0; x < COUNT * CW; x++)
            adv_image_row_u8(&atlas->image, y)[x] = adv_image_row_u8(&cells, y)[4 * x + 3];
    adv_image_deinit(&cells);
    atlas->glyph_count = COUNT;
    atlas->mode = ADV_GLYPH_BITMAP;
    atlas->pixel_size = CH;
    atlas->ascender = atlas->line_height = CH * 64;
    return ADV_OK;
}

static const adv_glyph* lookup(const adv_glyph_atlas* atlas, uint32_t codepoint)
{
    size_t lo = 0, hi = atlas->glyph_count;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        uint32_t c = atlas->glyphs[mid].codepoint;
        if (c == codepoint)
            return &atlas->glyphs[mid];
        if (c < codepoint)
            lo = mid + 1;
        else
            hi = mid;
    }
    return NULL;
}

bool adv_glyph_atlas_has(const adv_glyph_atlas* atlas, uint32_t codepoint)
{
    ADV_ASSERT(atlas);
    return lookup(atlas, codepoint) != NULL;
}

const adv_glyph* adv_glyph_atlas_find(const adv_glyph_atlas* atlas, uint32_t codepoint)
{
    ADV_ASSERT(atlas && atlas->glyph_count > 0);
    const adv_glyph* g = lookup(atlas, codepoint);
    if (!g && codepoint != ADV_UTF8_REPLACEMENT)
        g = lookup(atlas, ADV_UTF8_REPLACEMENT);
    return g ? g : &atlas->glyphs[atlas->fallback];
}

int32_t adv_glyph_atlas_kerning(const adv_glyph_atlas* atlas, uint32_t left, uint32_t right)
{
    ADV_ASSERT(atlas);
    size_t lo = 0, hi = atlas->kern_count;
    uint64_t key = (uint64_t)left << 32 | right;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        const adv_glyph_kern* k = &atlas->kerns[mid];
        uint64_t kk = (uint64_t)k->left << 32 | k->right;
        if (kk == key)
            return k->x;
        if (kk < key)
            lo = mid + 1;
        else
            hi = mid;
    }
    return 0;
}

uint32_t adv_utf8_decode(const char* text, size_t length, size_t* pos)
{
    ADV_ASSERT(text && pos && *pos < length);
    const unsigned char* s = (const unsigned char*)text + *pos;
    size_t left = length - *pos;
    unsigned char b = s[0];
    if (b < 0x80) {
        *pos += 1;
        return b;
    }
    /* The sequence's length and the range its second byte may take (which excludes
     * overlongs, surrogates and values past U+10FFFF: Unicode's table 3-7). */
    size_t n;
    unsigned char lo = 0x80, hi = 0xBF;
    uint32_t cp;
    if (b >= 0xC2 && b <= 0xDF) {
        n = 2, cp = b & 0x1Fu;
    } else if (b >= 0xE0 && b <= 0xEF) {
        n = 3, cp = b & 0x0Fu;
        if (b == 0xE0)
            lo = 0xA0;
        else if (b == 0xED)
            hi = 0x9F;
    } else if (b >= 0xF0 && b <= 0xF4) {
        n = 4, cp = b & 0x07u;
        if (b == 0xF0)
            lo = 0x90;
        else if (b == 0xF4)
            hi = 0x8F;
    } else {
        *pos += 1; /* a continuation byte, C0, C1 or F5..FF */
        return ADV_UTF8_REPLACEMENT;
    }
    for (size_t i = 1; i < n; i++) {
        unsigned char c = i < left ? s[i] : 0;
        bool ok = i < left && (i == 1 ? (c >= lo && c <= hi) : (c >= 0x80 && c <= 0xBF));
        if (!ok) {
            *pos += i; /* the valid prefix, then resume at the offending byte */
            return ADV_UTF8_REPLACEMENT;
        }
        cp = cp << 6 | (c & 0x3Fu);
    }
    *pos += n;
    return cp;
}

size_t adv_glyph_layout_build(adv_glyph_quad* dst, size_t capacity, const adv_glyph_atlas* atlas,
                              const char* text, size_t length, adv_text_extent* extent)
{
    ADV_ASSERT(atlas && text && (dst || capacity == 0));
    if (length == SIZE_MAX)
        length = strlen(text);
    size_t quads = 0, lines = length > 0;
    int64_t pen = 0, widest = 0;
    int64_t baseline = 0;
    uint32_t prev = 0; /* 0: start of a line */
    for (size_t pos = 0; pos < length;) {
        uint32_t cp = adv_utf8_decode(text, length, &pos);
        if (cp == '\r')
            continue;
        if (cp == '\n') {
            lines++;
            pen = 0;
            prev = 0;
            baseline -= atlas->line_height;
            continue;
        }
        if (prev)
            pen += adv_glyph_atlas_kerning(atlas, prev, cp);
        prev = cp;
        const adv_glyph* g = adv_glyph_atlas_find(atlas, cp);
        if (g->w && g->h) {
            if (quads < capacity) {
                float x0 = (float)((double)pen / 64.0) + (float)g->left;
                float y1 = (float)((double)baseline / 64.0) + (float)g->top;
                dst[quads] = (adv_glyph_quad){ .x0 = x0, .x1 = x0 + (float)g->w,
                                               .y1 = y1, .y0 = y1 - (float)g->h,
                                               .u0 = (float)g->x, .u1 = (float)(g->x + g->w),
                                               .v0 = (float)g->y, .v1 = (float)(g->y + g->h) };
            }
            quads++;
        }
        pen += g->advance;
        if (pen > widest)
            widest = pen;
    }
    if (extent)
        *extent = (adv_text_extent){ .width = (int32_t)widest, .lines = lines,
                                     .height = (int32_t)((int64_t)lines * atlas->line_height),
                                     .quads = quads };
    return quads;
}
