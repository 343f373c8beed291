/* libFuzzer target: UTF-8 text through adv_utf8_decode and adv_glyph_layout_build (advgl/
 * glyph_atlas.h), on the exact-length input (no NUL: a read past its end is a sanitizer
 * report). Checks:
 *   - every decode makes progress and returns a scalar value (not a surrogate, at most
 *     U+10FFFF); a decoded value other than U+FFFD re-encodes to exactly the bytes consumed
 *     (so no overlong form is accepted), and U+FFFD from an invalid sequence consumed 1 to 3;
 *   - the layout's quad count is the same measured (NULL) and filled, a short buffer gets
 *     exactly its capacity and nothing past it, and every quad's texels lie inside the atlas;
 *   - the extent's lines are the '\n' count + 1 (0 for empty input).
 * Any mismatch traps; so do crashes, leaks and sanitizer reports. */
#include "fuzz_common.h"
#include <advgl/glyph_atlas.h>

#include <stdlib.h>

static void check(bool ok)
{
    if (!ok)
        __builtin_trap();
}

static size_t encode(uint32_t c, uint8_t* out)
{
    if (c < 0x80)
        return out[0] = (uint8_t)c, 1;
    if (c < 0x800)
        return out[0] = (uint8_t)(0xC0 | c >> 6), out[1] = (uint8_t)(0x80 | (c & 63)), 2;
    if (c < 0x10000)
        return out[0] = (uint8_t)(0xE0 | c >> 12), out[1] = (uint8_t)(0x80 | (c >> 6 & 63)),
               out[2] = (uint8_t)(0x80 | (c & 63)), 3;
    out[0] = (uint8_t)(0xF0 | c >> 18), out[1] = (uint8_t)(0x80 | (c >> 12 & 63));
    out[2] = (uint8_t)(0x80 | (c >> 6 & 63)), out[3] = (uint8_t)(0x80 | (c & 63));
    return 4;
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    static adv_glyph_atlas atlas;
    if (!atlas.glyphs)
        check(adv_glyph_atlas_init_bitmap(&atlas) == ADV_OK); /* kept for the process */
    char* text = malloc(size ? size : 1);
    check(text != NULL);
    memcpy(text, data, size);
    size_t newlines = 0;
    for (size_t pos = 0; pos < size;) {
        size_t before = pos;
        uint32_t c = adv_utf8_decode(text, size, &pos);
        size_t used = pos - before;
        check(used >= 1 && used <= 4 && pos <= size);
        check(c <= 0x10FFFF && !(c >= 0xD800 && c <= 0xDFFF));
        uint8_t enc[4];
        size_t n = encode(c, enc);
        bool same = n == used && memcmp(enc, data + before, n) == 0;
        check(c == ADV_UTF8_REPLACEMENT ? (same || used <= 3) : same);
        newlines += c == '\n';
    }
    adv_text_extent e;
    size_t need = adv_glyph_layout_build(NULL, 0, &atlas, text, size, &e);
    check(e.quads == need && e.lines == (size ? newlines + 1 : 0));
    adv_glyph_quad* q = malloc((need + 1) * sizeof *q);
    check(q != NULL);
    size_t cap = need ? need - 1 : 0;
    q[cap].x0 = -12345.0f; /* a sentinel past a short capacity */
    check(adv_glyph_layout_build(q, cap, &atlas, text, size, NULL) == need);
    check(need == 0 || q[cap].x0 == -12345.0f);
    check(adv_glyph_layout_build(q, need, &atlas, text, size, NULL) == need);
    for (size_t i = 0; i < need; i++)
        check(q[i].u0 >= 0 && q[i].u1 <= (float)atlas.image.width && q[i].v0 >= 0 &&
              q[i].v1 <= (float)atlas.image.height && q[i].x0 < q[i].x1 && q[i].y0 < q[i].y1);
    free(q);
    free(text);
    return 0;
}
