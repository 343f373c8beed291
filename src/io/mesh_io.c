/* advgl_io: mesh files -- the dispatcher behind advgl/mesh_io.h: it reads the input under its
 * size cap, picks the format (the desc's, the extension's, else a probe of the content),
 * calls that format's reader or writer (mesh_io_<format>.c, through mesh_io_<format>.h) in
 * the C numeric locale, validates and joins what was read, and saves atomically. The
 * toolbox the formats share is text_lexer.h and mesh_format.h. */
#include "io/mesh_format.h"
#include "io/mesh_io_gltf.h"
#include "io/mesh_io_obj.h"
#include "io/mesh_io_off.h"
#include "io/mesh_io_ply.h"
#include "io/mesh_io_stl.h"
#include "io/text_lexer.h"

#include <advgl/atomic_file.h>
#include <advgl/mesh_repair.h>

#include <string.h>

#define DEFAULT_MAX_FILE_SIZE ((uint64_t)1 << 30)

/* ==== formats and names ======================================================================= */

static const char* const format_names[ADV_MESH_FORMAT_COUNT] = { "auto", "obj",  "ply", "stl",
                                                                 "off",  "gltf", "glb", "assimp" };

const char* adv_mesh_format_name(adv_mesh_format format)
{
    return (unsigned)format < ADV_MESH_FORMAT_COUNT ? format_names[format] : "unknown";
}

/* The extension of path with its dot ("" when none). */
static const char* extension_of(const char* path)
{
    const char* slash = strrchr(path, '/');
    const char* base = slash ? slash + 1 : path;
    const char* dot = strrchr(base, '.');
    return dot && dot != base ? dot : "";
}

static bool equal_nocase(const char* a, const char* b)
{
    for (; *a && *b; a++, b++) {
        char x = *a >= 'A' && *a <= 'Z' ? (char)(*a + 32) : *a;
        if (x != *b)
            return false;
    }
    return *a == *b;
}

adv_mesh_format adv_mesh_format_from_path(const char* path)
{
    ADV_ASSERT(path);
    const char* ext = extension_of(path);
    for (int f = ADV_MESH_FORMAT_OBJ; f <= ADV_MESH_FORMAT_GLB; f++)
        if (ext[0] && equal_nocase(ext + 1, format_names[f]))
            return (adv_mesh_format)f;
    return ADV_MESH_FORMAT_AUTO;
}

/* The format of an input without a telling extension. AUTO when nothing fits. */
static adv_mesh_format sniff(const char* d, size_t n)
{
    if (n >= 4 && memcmp(d, "glTF", 4) == 0)
        return ADV_MESH_FORMAT_GLB;
    if (n >= 84 && 84 + 50 * (uint64_t)adv__le32((const unsigned char*)d + 80) == n)
        return ADV_MESH_FORMAT_STL;
    const char *p = d, *end = d + n;
    if (n >= 3 && (unsigned char)p[0] == 0xef && (unsigned char)p[1] == 0xbb &&
        (unsigned char)p[2] == 0xbf)
        p += 3; /* a UTF-8 byte order mark */
    while (p < end && (adv__is_blank(*p) || *p == '\n'))
        p++;
    size_t left = (size_t)(end - p);
    if (left >= 4 && memcmp(p, "ply", 3) == 0 && (p[3] == '\n' || p[3] == '\r'))
        return ADV_MESH_FORMAT_PLY;
    if (left >= 5 && memcmp(p, "solid", 5) == 0)
        return ADV_MESH_FORMAT_STL;
    if (left >= 1 && *p == '{')
        return ADV_MESH_FORMAT_GLTF;
    if (adv__probe_off(p, end))
        return ADV_MESH_FORMAT_OFF;
    /* Text (no NUL or other control bytes at the start) is taken for OBJ. */
    size_t scan = n < 4096 ? n : 4096;
    for (size_t i = 0; i < scan; i++) {
        unsigned char c = (unsigned char)d[i];
        if (c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v')
            return ADV_MESH_FORMAT_AUTO;
    }
    return ADV_MESH_FORMAT_OBJ;
}

/* ==== loading ================================================================================= */

static adv_mesh_load_desc resolve_load_desc(const adv_mesh_load_desc* desc)
{
    adv_mesh_load_desc d = desc ? *desc : (adv_mesh_load_desc){ 0 };
    if (d.max_file_size == 0)
        d.max_file_size = DEFAULT_MAX_FILE_SIZE;
    return d;
}

static adv_result load_source(const adv__mesh_source* src, adv_mesh_format format,
                              const adv_mesh_load_desc* d, adv_mesh* out)
{
    if (src->size == 0)
        return adv__fail_at(ADV_ERR_FORMAT, src->name, 0, "empty file");
    if (format == ADV_MESH_FORMAT_AUTO) {
        format = sniff(src->data, src->size);
        if (format == ADV_MESH_FORMAT_AUTO)
            return adv__fail_at(ADV_ERR_UNSUPPORTED, src->name, 0,
                                "unknown mesh format (the extension is none of obj, ply, "
                                "stl, off, gltf, glb or assimp's, and the content is no "
                                "format advgl recognises)");
    }
    adv_result r;
    switch (format) {
    case ADV_MESH_FORMAT_OBJ: r = adv__load_obj(src, out); break;
    case ADV_MESH_FORMAT_PLY: r = adv__load_ply(src, out); break;
    case ADV_MESH_FORMAT_STL: r = adv__load_stl(src, out); break;
    case ADV_MESH_FORMAT_OFF: r = adv__load_off(src, out); break;
    case ADV_MESH_FORMAT_GLTF:
    case ADV_MESH_FORMAT_GLB:
    case ADV_MESH_FORMAT_ASSIMP: r = adv__load_assimp(src, format, out); break;
    default:
        ADV_ASSERT(!"adv_mesh_load_desc.format is not an adv_mesh_format");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (r == ADV_OK)
        r = adv_mesh_validate(out, src->name);
    if (r == ADV_OK && d->join_identical_vertices) {
        adv_mesh joined;
        r = adv_mesh_weld(&joined, out,
                          &(adv_mesh_weld_desc){ .mode = ADV_WELD_EXACT,
                                                 .allocator = src->allocator,
                                                 .label = src->name },
                          NULL);
        if (r == ADV_OK) {
            adv_mesh_deinit(out);
            *out = joined;
        }
    }
    if (r != ADV_OK)
        adv_mesh_deinit(out);
    return r;
}

/* The format for a load: the desc's, else the extension's (advgl's own, then assimp's). */
static adv_mesh_format load_format(const adv_mesh_load_desc* d, const char* name)
{
    if (d->format != ADV_MESH_FORMAT_AUTO)
        return d->format;
    adv_mesh_format f = adv_mesh_format_from_path(name);
    if (f == ADV_MESH_FORMAT_AUTO && extension_of(name)[0] &&
        adv__assimp_knows_extension(extension_of(name)))
        f = ADV_MESH_FORMAT_ASSIMP;
    return f;
}

adv_result adv_mesh_load(adv_mesh* out, const char* path, const adv_mesh_load_desc* desc)
{
    ADV_ASSERT(path && out);
    *out = (adv_mesh){ 0 };
    adv_mesh_load_desc d = resolve_load_desc(desc);
    ADV_ASSERT((unsigned)d.format < ADV_MESH_FORMAT_COUNT);
    char* data;
    size_t size;
    adv_result r = adv__read_file(path, path, d.max_file_size, d.allocator, &data, &size);
    if (r != ADV_OK)
        return r;
    adv__mesh_source src = { .data = data,
                             .size = size,
                             .name = path,
                             .path = path,
                             .max_file_size = d.max_file_size,
                             .allocator = d.allocator };
    adv__c_locale loc;
    adv__c_locale_begin(&loc);
    r = load_source(&src, load_format(&d, path), &d, out);
    adv__c_locale_end(&loc);
    adv_free(d.allocator, data);
    return r;
}

adv_result adv_mesh_load_memory(adv_mesh* out, const void* data, size_t size, const char* name,
                                const adv_mesh_load_desc* desc)
{
    ADV_ASSERT((data || size == 0) && out);
    *out = (adv_mesh){ 0 };
    name = name ? name : "memory";
    adv_mesh_load_desc d = resolve_load_desc(desc);
    ADV_ASSERT((unsigned)d.format < ADV_MESH_FORMAT_COUNT);
    if (size > d.max_file_size || size == SIZE_MAX)
        return adv__too_large(name, size, d.max_file_size);
    /* A copy with a 0 after it, the guarantee that the text readers rely on. */
    char* copy = adv_alloc(d.allocator, size + 1);
    if (!copy)
        return adv__fail_at(ADV_ERR_OUT_OF_MEMORY, name, 0, "out of memory for %zu bytes", size);
    if (size)
        memcpy(copy, data, size);
    copy[size] = 0;
    adv__mesh_source src = { .data = copy,
                             .size = size,
                             .name = name,
                             .path = NULL,
                             .max_file_size = d.max_file_size,
                             .allocator = d.allocator };
    adv__c_locale loc;
    adv__c_locale_begin(&loc);
    adv_result r = load_source(&src, load_format(&d, name), &d, out);
    adv__c_locale_end(&loc);
    adv_free(d.allocator, copy);
    return r;
}

/* ==== saving ================================================================================== */

adv_result adv_mesh_save(const char* path, const adv_mesh* m, const adv_mesh_save_desc* desc)
{
    ADV_ASSERT(path && m);
    adv_mesh_save_desc d = desc ? *desc : (adv_mesh_save_desc){ 0 };
    ADV_ASSERT((unsigned)d.format < ADV_MESH_FORMAT_COUNT);
    adv_mesh_format format = d.format ? d.format : adv_mesh_format_from_path(path);
    if (format == ADV_MESH_FORMAT_AUTO)
        return adv__fail_at(ADV_ERR_UNSUPPORTED, path, 0,
                            "cannot tell the mesh format from the extension '%s' (advgl "
                            "writes .obj .ply .stl .off .gltf .glb; or set "
                            "adv_mesh_save_desc.format)",
                            extension_of(path));
    if (format == ADV_MESH_FORMAT_ASSIMP)
        return adv__fail_at(ADV_ERR_UNSUPPORTED, path, 0,
                            "advgl writes obj, ply, stl, off, gltf and glb, not other "
                            "formats of assimp");
    if (adv_mesh_validate(m, path) != ADV_OK)
        return ADV_ERR_INVALID_ARGUMENT;
    size_t triangles;
    if ((format == ADV_MESH_FORMAT_STL || format == ADV_MESH_FORMAT_GLTF ||
         format == ADV_MESH_FORMAT_GLB) &&
        adv__fan_check(m, path, &triangles) != ADV_OK)
        return ADV_ERR_LIMIT;

    adv_atomic_file f;
    adv_result r = adv_atomic_file_open(&f, path);
    if (r != ADV_OK)
        return r;
    adv__c_locale loc;
    adv__c_locale_begin(&loc);
    switch (format) {
    case ADV_MESH_FORMAT_OBJ: r = adv__save_obj(f.fp, m, path); break;
    case ADV_MESH_FORMAT_PLY: r = adv__save_ply(f.fp, m, path, d.ascii); break;
    case ADV_MESH_FORMAT_STL: r = adv__save_stl(f.fp, m, path, d.ascii); break;
    case ADV_MESH_FORMAT_OFF: r = adv__save_off(f.fp, m, path); break;
    case ADV_MESH_FORMAT_GLTF: r = adv__save_gltf(f.fp, m, path, false); break;
    default: r = adv__save_gltf(f.fp, m, path, true); break;
    }
    adv__c_locale_end(&loc);
    if (r != ADV_OK) {
        adv_atomic_file_abort(&f);
        return r;
    }
    return adv_atomic_file_commit(&f);
}
