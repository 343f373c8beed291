/* advgl_io: fonts through FreeType and fontconfig, and their glyph atlases (advgl/font.h). */
#include <advgl/font.h>
#include <advgl/mosaic.h>

#include <errno.h>
#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_MODULE_H
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct adv_font {
    FT_Library library;
    FT_Face face;
    uint32_t pixel_size;
    char* path;
};

/* FreeType's error messages, by the table-building recipe of its fterrors.h (FT_Error_String
 * is NULL unless FreeType was built with FT_CONFIG_OPTION_ERROR_STRINGS, as Debian's is not). */
#undef FTERRORS_H_
#define FT_ERRORDEF(e, v, s) { e, s },
#define FT_ERROR_START_LIST {
#define FT_ERROR_END_LIST { 0, NULL } };
static const struct {
    int code;
    const char* message;
} ft_errors[] =
#include FT_ERRORS_H

static const char* ft_error_text(FT_Error e)
{
    for (size_t i = 0; ft_errors[i].message; i++)
        if (ft_errors[i].code == e)
            return ft_errors[i].message;
    return "FreeType error";
}

adv_result adv_font_find(char* dst, size_t capacity, const char* pattern)
{
    ADV_ASSERT(dst && capacity > 0);
    if (!pattern)
        pattern = "DejaVu Sans";
    dst[0] = 0;
    adv_result r = ADV_ERR_IO;
    FcConfig* config = FcInitLoadConfigAndFonts();
    FcPattern* pat = config ? FcNameParse((const FcChar8*)pattern) : NULL;
    if (pat) {
        FcConfigSubstitute(config, pat, FcMatchPattern);
        FcDefaultSubstitute(pat);
        FcResult res;
        FcPattern* match = FcFontMatch(config, pat, &res);
        FcChar8* file = NULL;
        if (match && FcPatternGetString(match, FC_FILE, 0, &file) == FcResultMatch) {
            size_t n = strlen((const char*)file);
            if (n < capacity) {
                memcpy(dst, file, n + 1);
                r = ADV_OK;
                adv_logf(ADV_LOG_INFO, "font \"%s\": %s", pattern, dst);
            } else {
                adv_logf(ADV_LOG_ERROR, "font \"%s\": path of %zu bytes does not fit", pattern, n);
                r = ADV_ERR_LIMIT;
            }
        }
        if (match)
            FcPatternDestroy(match);
        FcPatternDestroy(pat);
    }
    if (config)
        FcConfigDestroy(config);
    if (r == ADV_ERR_IO)
        adv_logf(ADV_LOG_ERROR, "font \"%s\": fontconfig finds no font file", pattern);
    return r;
}

adv_result adv_font_create(adv_font** out, const adv_font_desc* desc)
{
    ADV_ASSERT(out);
    *out = NULL;
    adv_font_desc d = desc ? *desc : (adv_font_desc){ 0 };
    if (d.pixel_size == 0)
        d.pixel_size = 16;
    if (d.pixel_size > 1024) {
        adv_logf(ADV_LOG_ERROR, "font: pixel_size %u is over 1024", d.pixel_size);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    char found[4096];
    const char* path = d.path;
    if (!path) {
        adv_result r = adv_font_find(found, sizeof found, d.family);
        if (r != ADV_OK)
            return r;
        path = found;
    }
    /* A readable file first, so a missing one is ADV_ERR_IO with the system's reason. */
    FILE* f = fopen(path, "rb");
    if (!f) {
        adv_logf(ADV_LOG_ERROR, "%s: cannot open font: %s", path, strerror(errno));
        return ADV_ERR_IO;
    }
    fclose(f);
    adv_font* font = calloc(1, sizeof *font);
    size_t n = strlen(path);
    if (font)
        font->path = malloc(n + 1);
    if (!font || !font->path) {
        free(font);
        adv_logf(ADV_LOG_ERROR, "%s: out of memory", path);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    memcpy(font->path, path, n + 1);
    font->pixel_size = d.pixel_size;
    FT_Error e = FT_Init_FreeType(&font->library);
    if (e) {
        adv_logf(ADV_LOG_ERROR, "%s: FreeType: %s (%d)", path, ft_error_text(e), e);
        adv_font_destroy(font);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    e = FT_New_Face(font->library, path, (FT_Long)d.face_index, &font->face);
    if (e) {
        adv_logf(ADV_LOG_ERROR, "%s: not a font FreeType opens: %s (%d)", path, ft_error_text(e), e);
        adv_font_destroy(font);
        return ADV_ERR_FORMAT;
    }
    if (!FT_IS_SCALABLE(font->face) ||
        (e = FT_Set_Pixel_Sizes(font->face, 0, (FT_UInt)d.pixel_size)) != 0) {
        adv_logf(ADV_LOG_ERROR, "%s: no scalable outlines at %u px", path, d.pixel_size);
        adv_font_destroy(font);
        return ADV_ERR_FORMAT;
    }
    *out = font;
    return ADV_OK;
}

void adv_font_destroy(adv_font* font)
{
    if (!font)
        return;
    if (font->face)
        FT_Done_Face(font->face);
    if (font->library)
        FT_Done_FreeType(font->library);
    free(font->path);
    free(font);
}

const char* adv_font_path(const adv_font* font)
{
    ADV_ASSERT(font);
    return font->path;
}

const char* adv_font_family(const adv_font* font)
{
    ADV_ASSERT(font);
    return font->face->family_name ? font->face->family_name : "";
}

uint32_t adv_font_pixel_size(const adv_font* font)
{
    ADV_ASSERT(font);
    return font->pixel_size;
}

/* ---- the atlas ------------------------------------------------------------------------- */

/* The default set: ASCII, Latin-1, Greek, and symbols demos' labels use. */
static size_t default_codepoints(uint32_t* dst)
{
    size_t n = 0;
    for (uint32_t c = 0x20; c <= 0x7E; c++)
        dst[n++] = c;
    for (uint32_t c = 0xA0; c <= 0xFF; c++)
        dst[n++] = c;
    for (uint32_t c = 0x391; c <= 0x3C9; c++)
        if (c != 0x3A2)
            dst[n++] = c;
    static const uint32_t extra[] = { 0x2013, 0x2014, 0x2018, 0x2019, 0x201C, 0x201D, 0x2022,
                                      0x2026, 0x2190, 0x2191, 0x2192, 0x2193, 0x2212, 0x221A,
                                      0x221E, 0x2248, 0x2260, 0x2264, 0x2265, 0xFFFD };
    for (size_t i = 0; i < sizeof extra / sizeof extra[0]; i++)
        dst[n++] = extra[i];
    return n;
}
enum { DEFAULT_CODEPOINTS_MAX = 95 + 96 + 57 + 20 };

static int cmp_u32(const void* a, const void* b)
{
    uint32_t x = *(const uint32_t*)a, y = *(const uint32_t*)b;
    return (x > y) - (x < y);
}

/* One glyph's rendering, kept until it is placed. */
typedef struct rendered {
    uint32_t codepoint, glyph_index;
    uint32_t w, h;
    int32_t left, top, advance;
    uint8_t* pixels; /* w * h */
    uint32_t x, y;   /* its place in the atlas */
} rendered;

static adv_result render_glyph(rendered* out, adv_font* font, uint32_t codepoint,
                               uint32_t glyph_index, adv_glyph_mode mode)
{
    FT_Face face = font->face;
    /* SDF: FreeType's bitmap-based renderer ("bsdf", FT_RENDER_MODE_SDF on the glyph's own
     * anti-aliased bitmap) rather than its outline renderer ("sdf"): the same distances on
     * DejaVu's stems, and 5x faster (94 glyphs at 24 px: 79 ms against 412 ms). */
    FT_Error e = FT_Load_Glyph(face, glyph_index, FT_LOAD_DEFAULT);
    if (!e)
        e = FT_Render_Glyph(face->glyph, FT_RENDER_MODE_NORMAL);
    if (!e && mode == ADV_GLYPH_SDF && face->glyph->bitmap.width > 0)
        e = FT_Render_Glyph(face->glyph, FT_RENDER_MODE_SDF);
    if (e) {
        adv_logf(ADV_LOG_ERROR, "%s: glyph U+%04X: %s (%d)", font->path, codepoint,
                 ft_error_text(e), e);
        return ADV_ERR_FORMAT;
    }
    const FT_Bitmap* bm = &face->glyph->bitmap;
    *out = (rendered){ .codepoint = codepoint, .glyph_index = glyph_index,
                       .left = face->glyph->bitmap_left, .top = face->glyph->bitmap_top,
                       .advance = (int32_t)face->glyph->advance.x };
    if (bm->width == 0 || bm->rows == 0)
        return ADV_OK;
    if (bm->pixel_mode != FT_PIXEL_MODE_GRAY) {
        adv_logf(ADV_LOG_ERROR, "%s: glyph U+%04X: not an 8-bit grey bitmap", font->path, codepoint);
        return ADV_ERR_FORMAT;
    }
    out->w = bm->width, out->h = bm->rows;
    out->pixels = malloc((size_t)out->w * out->h);
    if (!out->pixels)
        return ADV_ERR_OUT_OF_MEMORY;
    for (uint32_t y = 0; y < out->h; y++)
        memcpy(out->pixels + (size_t)y * out->w, bm->buffer + (ptrdiff_t)y * bm->pitch, out->w);
    return ADV_OK;
}

/* The glyphs' rectangles packed by the mosaic packer (advgl/mosaic.h) into the smallest
 * power-of-two bin, `pad` texels apart. */
static adv_result place_all(rendered* g, size_t count, uint32_t pad, uint32_t* width,
                            uint32_t* height)
{
    adv_pack_rect* rects = calloc(count, sizeof *rects);
    if (!rects)
        return ADV_ERR_OUT_OF_MEMORY;
    for (size_t i = 0; i < count; i++)
        rects[i] = (adv_pack_rect){ .w = g[i].w, .h = g[i].h };
    adv_result r = adv_pack_rects_fit(rects, count, &(adv_pack_desc){ .gutter = pad }, 8192,
                                      8192, width, height);
    for (size_t i = 0; r == ADV_OK && i < count; i++)
        g[i].x = rects[i].x, g[i].y = rects[i].y;
    free(rects);
    return r;
}

static adv_result collect_kerning(adv_glyph_atlas* atlas, FT_Face face, const rendered* g,
                                  size_t count)
{
    if (!FT_HAS_KERNING(face))
        return ADV_OK;
    size_t cap = 0;
    for (size_t i = 0; i < count; i++)
        for (size_t j = 0; j < count; j++) {
            FT_Vector k;
            if (FT_Get_Kerning(face, g[i].glyph_index, g[j].glyph_index, FT_KERNING_DEFAULT, &k) ||
                k.x == 0)
                continue;
            if (atlas->kern_count == cap) {
                cap = cap ? 2 * cap : 256;
                adv_glyph_kern* grown = realloc(atlas->kerns, cap * sizeof *grown);
                if (!grown)
                    return ADV_ERR_OUT_OF_MEMORY;
                atlas->kerns = grown;
            }
            atlas->kerns[atlas->kern_count++] = (adv_glyph_kern){
                .left = g[i].codepoint, .right = g[j].codepoint, .x = (int32_t)k.x };
        }
    return ADV_OK; /* sorted: g is sorted by codepoint, the loops run in (left, right) order */
}

adv_result adv_font_atlas_init(adv_glyph_atlas* atlas, adv_font* font,
                               const adv_font_atlas_desc* desc)
{
    ADV_ASSERT(atlas && font);
    *atlas = (adv_glyph_atlas){ 0 };
    adv_font_atlas_desc d = desc ? *desc : (adv_font_atlas_desc){ 0 };
    if (d.mode != ADV_GLYPH_COVERAGE && d.mode != ADV_GLYPH_SDF) {
        adv_logf(ADV_LOG_ERROR, "%s: atlas mode %d is neither coverage nor SDF", font->path,
                 (int)d.mode);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (d.sdf_spread == 0)
        d.sdf_spread = 8;
    if (d.sdf_spread < 2 || d.sdf_spread > 32) {
        adv_logf(ADV_LOG_ERROR, "%s: sdf_spread %u is outside 2..32", font->path, d.sdf_spread);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (d.padding == 0)
        d.padding = 1;
    if (d.mode == ADV_GLYPH_SDF) {
        FT_Int spread = (FT_Int)d.sdf_spread;
        FT_Property_Set(font->library, "bsdf", "spread", &spread);
    }
    uint32_t defaults[DEFAULT_CODEPOINTS_MAX];
    size_t n = d.codepoints ? d.codepoint_count : default_codepoints(defaults);
    uint32_t* cps = malloc((n ? n : 1) * sizeof *cps);
    rendered* g = calloc(n ? n : 1, sizeof *g);
    adv_result r = cps && g ? ADV_OK : ADV_ERR_OUT_OF_MEMORY;
    size_t count = 0;
    if (r == ADV_OK) {
        memcpy(cps, d.codepoints ? d.codepoints : defaults, n * sizeof *cps);
        qsort(cps, n, sizeof *cps, cmp_u32);
        for (size_t i = 0; i < n && r == ADV_OK; i++) {
            FT_UInt index = FT_Get_Char_Index(font->face, cps[i]);
            if ((i > 0 && cps[i] == cps[i - 1]) || index == 0)
                continue; /* a duplicate, or a codepoint the font lacks */
            r = render_glyph(&g[count], font, cps[i], index, d.mode);
            count += r == ADV_OK;
        }
    }
    if (r == ADV_OK && count == 0) {
        adv_logf(ADV_LOG_ERROR, "%s: the font has none of the %zu codepoints asked for",
                 font->path, n);
        r = ADV_ERR_FORMAT;
    }
    uint32_t width = 0, height = 0;
    if (r == ADV_OK && (r = place_all(g, count, d.padding, &width, &height)) == ADV_ERR_LIMIT)
        adv_logf(ADV_LOG_ERROR, "%s: %zu glyphs at %u px do not fit 8192 x 8192 texels",
                 font->path, count, font->pixel_size);
    if (r == ADV_OK)
        r = adv_image_init(&atlas->image, width, height, 1, ADV_PIXEL_U8, NULL);
    if (r == ADV_OK) {
        atlas->glyphs = calloc(count, sizeof *atlas->glyphs);
        r = atlas->glyphs ? ADV_OK : ADV_ERR_OUT_OF_MEMORY;
    }
    if (r == ADV_OK) {
        atlas->glyph_count = count;
        atlas->fallback = 0;
        for (size_t i = 0; i < count; i++) {
            const rendered* s = &g[i];
            for (uint32_t y = 0; y < s->h; y++)
                memcpy(adv_image_row_u8(&atlas->image, s->y + y) + s->x, s->pixels + (size_t)y * s->w,
                       s->w);
            atlas->glyphs[i] = (adv_glyph){ .codepoint = s->codepoint, .x = s->x, .y = s->y,
                                            .w = s->w, .h = s->h, .left = s->left, .top = s->top,
                                            .advance = s->advance };
            if (s->codepoint == '?' && atlas->glyphs[atlas->fallback].codepoint != ADV_UTF8_REPLACEMENT)
                atlas->fallback = i;
            if (s->codepoint == ADV_UTF8_REPLACEMENT)
                atlas->fallback = i;
        }
        const FT_Size_Metrics* m = &font->face->size->metrics;
        atlas->mode = d.mode;
        atlas->sdf_spread = d.mode == ADV_GLYPH_SDF ? (float)d.sdf_spread : 0.0f;
        atlas->pixel_size = font->pixel_size;
        atlas->ascender = (int32_t)m->ascender;
        atlas->descender = (int32_t)m->descender;
        atlas->line_height = (int32_t)m->height;
        r = collect_kerning(atlas, font->face, g, count);
    }
    for (size_t i = 0; g && i < count; i++)
        free(g[i].pixels);
    free(g);
    free(cps);
    if (r == ADV_ERR_OUT_OF_MEMORY)
        adv_logf(ADV_LOG_ERROR, "%s: out of memory for the glyph atlas", font->path);
    if (r != ADV_OK)
        adv_glyph_atlas_deinit(atlas);
    return r;
}
