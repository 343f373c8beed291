/* The GL state snapshot of the state-contract tests (see gl_snapshot.h). Written against the
 * GL 3.3 core specification's state tables (6.x), not against src/gl/gl_state.c. */
#include "advgl_test.h"

#include "gl_snapshot.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static adv_test_gl_value* push(adv_test_gl_snapshot* s, const char* name, char kind, int count)
{
    if (s->count == s->capacity) {
        size_t cap = s->capacity ? 2 * s->capacity : 4096;
        adv_test_gl_value* v = realloc(s->values, cap * sizeof *v);
        if (!v)
            fail_msg("gl snapshot: out of memory");
        s->values = v;
        s->capacity = cap;
    }
    adv_test_gl_value* v = &s->values[s->count++];
    memset(v, 0, sizeof *v);
    snprintf(v->name, sizeof v->name, "%s", name);
    v->kind = kind;
    v->count = count;
    v->parent = -1;
    return v;
}

/* The values pushed since `first` belong to the object bound at value `parent`. */
static void owned_by(adv_test_gl_snapshot* s, size_t first, size_t parent)
{
    for (size_t i = first; i < s->count; i++)
        s->values[i].parent = (int)parent;
}

static void ints(adv_test_gl_snapshot* s, const char* name, GLenum pname, int count, char kind)
{
    GLint64 raw[4] = { 0 }; /* 64-bit: masks such as GL_STENCIL_VALUE_MASK are unsigned */
    glGetInteger64v(pname, raw);
    adv_test_gl_value* v = push(s, name, kind, count);
    for (int i = 0; i < count; i++)
        v->v[i] = (double)raw[i];
}

static void doubles(adv_test_gl_snapshot* s, const char* name, GLenum pname, int count)
{
    GLdouble raw[4] = { 0 };
    glGetDoublev(pname, raw);
    adv_test_gl_value* v = push(s, name, 'f', count);
    for (int i = 0; i < count; i++)
        v->v[i] = raw[i];
}

static void enabled(adv_test_gl_snapshot* s, const char* name, GLenum cap)
{
    push(s, name, 'b', 1)->v[0] = glIsEnabled(cap) ? 1 : 0;
}

#define INT(p)     ints(s, #p, p, 1, 'i')
#define ENUM(p)    ints(s, #p, p, 1, 'e')
#define OP(p)      ints(s, #p, p, 1, 'z') /* an enum whose 0 is GL_ZERO, not GL_NONE */
#define BOOL(p)    ints(s, #p, p, 1, 'b')
#define FLOAT(p)   doubles(s, #p, p, 1)
#define ENABLED(p) enabled(s, #p, p)

static GLint limit(GLenum pname)
{
    GLint v = 0;
    glGetIntegerv(pname, &v);
    return v;
}

static void framebuffers(adv_test_gl_snapshot* s)
{
    size_t draw = s->count;
    INT(GL_DRAW_FRAMEBUFFER_BINDING);
    size_t read = s->count;
    INT(GL_READ_FRAMEBUFFER_BINDING);
    INT(GL_RENDERBUFFER_BINDING);
    char name[64];
    size_t first = s->count;
    for (GLint i = 0; i < limit(GL_MAX_DRAW_BUFFERS); i++) {
        snprintf(name, sizeof name, "GL_DRAW_BUFFER%d", (int)i);
        ints(s, name, (GLenum)(GL_DRAW_BUFFER0 + i), 1, 'e');
    }
    owned_by(s, first, draw);
    first = s->count;
    ENUM(GL_READ_BUFFER);
    owned_by(s, first, read);
    ints(s, "GL_VIEWPORT", GL_VIEWPORT, 4, 'i');
    ints(s, "GL_SCISSOR_BOX", GL_SCISSOR_BOX, 4, 'i');
    ENABLED(GL_SCISSOR_TEST);
    doubles(s, "GL_DEPTH_RANGE", GL_DEPTH_RANGE, 2);
}

static void vertex(adv_test_gl_snapshot* s)
{
    INT(GL_CURRENT_PROGRAM);
    size_t vao = s->count;
    INT(GL_VERTEX_ARRAY_BINDING);
    INT(GL_ELEMENT_ARRAY_BUFFER_BINDING);
    owned_by(s, vao + 1, vao);
    INT(GL_ARRAY_BUFFER_BINDING);
    INT(GL_UNIFORM_BUFFER_BINDING);
    INT(GL_COPY_READ_BUFFER_BINDING);
    INT(GL_COPY_WRITE_BUFFER_BINDING);
    INT(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING);
    ENABLED(GL_PRIMITIVE_RESTART);
    INT(GL_PRIMITIVE_RESTART_INDEX);
    char name[64];
    for (GLint i = 0; i < limit(GL_MAX_VERTEX_ATTRIBS); i++) {
        GLfloat current[4];
        glGetVertexAttribfv((GLuint)i, GL_CURRENT_VERTEX_ATTRIB, current);
        snprintf(name, sizeof name, "attrib %d GL_CURRENT_VERTEX_ATTRIB", (int)i);
        adv_test_gl_value* v = push(s, name, 'f', 4);
        for (int k = 0; k < 4; k++)
            v->v[k] = current[k];
        /* the bound VAO's arrays: a pass that set them while the caller's VAO was bound */
        GLint on = 0, buffer = 0;
        glGetVertexAttribiv((GLuint)i, GL_VERTEX_ATTRIB_ARRAY_ENABLED, &on);
        glGetVertexAttribiv((GLuint)i, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING, &buffer);
        snprintf(name, sizeof name, "attrib %d GL_VERTEX_ATTRIB_ARRAY_ENABLED", (int)i);
        push(s, name, 'b', 1)->v[0] = on;
        s->values[s->count - 1].parent = (int)vao;
        snprintf(name, sizeof name, "attrib %d GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING", (int)i);
        push(s, name, 'i', 1)->v[0] = buffer;
        s->values[s->count - 1].parent = (int)vao;
    }
}

/* Every target of GL 3.3 (core specification, table 6.13). */
static const struct {
    GLenum binding;
    const char* name;
} texture_bindings[] = {
    { GL_TEXTURE_BINDING_1D, "GL_TEXTURE_BINDING_1D" },
    { GL_TEXTURE_BINDING_2D, "GL_TEXTURE_BINDING_2D" },
    { GL_TEXTURE_BINDING_3D, "GL_TEXTURE_BINDING_3D" },
    { GL_TEXTURE_BINDING_1D_ARRAY, "GL_TEXTURE_BINDING_1D_ARRAY" },
    { GL_TEXTURE_BINDING_2D_ARRAY, "GL_TEXTURE_BINDING_2D_ARRAY" },
    { GL_TEXTURE_BINDING_RECTANGLE, "GL_TEXTURE_BINDING_RECTANGLE" },
    { GL_TEXTURE_BINDING_BUFFER, "GL_TEXTURE_BINDING_BUFFER" },
    { GL_TEXTURE_BINDING_CUBE_MAP, "GL_TEXTURE_BINDING_CUBE_MAP" },
    { GL_TEXTURE_BINDING_2D_MULTISAMPLE, "GL_TEXTURE_BINDING_2D_MULTISAMPLE" },
    { GL_TEXTURE_BINDING_2D_MULTISAMPLE_ARRAY, "GL_TEXTURE_BINDING_2D_MULTISAMPLE_ARRAY" },
};

static void textures(adv_test_gl_snapshot* s)
{
    GLint active = limit(GL_ACTIVE_TEXTURE);
    push(s, "GL_ACTIVE_TEXTURE", 'e', 1)->v[0] = active;
    char name[64];
    for (GLint u = 0; u < limit(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS); u++) {
        glActiveTexture((GLenum)(GL_TEXTURE0 + u));
        for (size_t t = 0; t < sizeof texture_bindings / sizeof texture_bindings[0]; t++) {
            snprintf(name, sizeof name, "unit %d %s", (int)u, texture_bindings[t].name);
            ints(s, name, texture_bindings[t].binding, 1, 'i');
        }
        snprintf(name, sizeof name, "unit %d GL_SAMPLER_BINDING", (int)u);
        ints(s, name, GL_SAMPLER_BINDING, 1, 'i');
    }
    glActiveTexture((GLenum)active);
}

static void stencil_face(adv_test_gl_snapshot* s, bool back)
{
    if (back) {
        ENUM(GL_STENCIL_BACK_FUNC);
        INT(GL_STENCIL_BACK_REF);
        INT(GL_STENCIL_BACK_VALUE_MASK);
        INT(GL_STENCIL_BACK_WRITEMASK);
        OP(GL_STENCIL_BACK_FAIL);
        OP(GL_STENCIL_BACK_PASS_DEPTH_FAIL);
        OP(GL_STENCIL_BACK_PASS_DEPTH_PASS);
    } else {
        ENUM(GL_STENCIL_FUNC);
        INT(GL_STENCIL_REF);
        INT(GL_STENCIL_VALUE_MASK);
        INT(GL_STENCIL_WRITEMASK);
        OP(GL_STENCIL_FAIL);
        OP(GL_STENCIL_PASS_DEPTH_FAIL);
        OP(GL_STENCIL_PASS_DEPTH_PASS);
    }
}

static void fragment(adv_test_gl_snapshot* s)
{
    ENABLED(GL_DEPTH_TEST);
    ENUM(GL_DEPTH_FUNC);
    BOOL(GL_DEPTH_WRITEMASK);
    ENABLED(GL_DEPTH_CLAMP);
    ENABLED(GL_STENCIL_TEST);
    stencil_face(s, false);
    stencil_face(s, true);
    char name[64];
    for (GLint i = 0; i < limit(GL_MAX_DRAW_BUFFERS); i++) {
        snprintf(name, sizeof name, "GL_BLEND[%d]", (int)i);
        push(s, name, 'b', 1)->v[0] = glIsEnabledi(GL_BLEND, (GLuint)i) ? 1 : 0;
        GLboolean m[4];
        glGetBooleani_v(GL_COLOR_WRITEMASK, (GLuint)i, m);
        snprintf(name, sizeof name, "GL_COLOR_WRITEMASK[%d]", (int)i);
        adv_test_gl_value* v = push(s, name, 'b', 4);
        for (int k = 0; k < 4; k++)
            v->v[k] = m[k];
    }
    OP(GL_BLEND_SRC_RGB);
    OP(GL_BLEND_DST_RGB);
    OP(GL_BLEND_SRC_ALPHA);
    OP(GL_BLEND_DST_ALPHA);
    ENUM(GL_BLEND_EQUATION_RGB);
    ENUM(GL_BLEND_EQUATION_ALPHA);
    doubles(s, "GL_BLEND_COLOR", GL_BLEND_COLOR, 4);
    ENABLED(GL_COLOR_LOGIC_OP);
    ENUM(GL_LOGIC_OP_MODE);
    ENABLED(GL_FRAMEBUFFER_SRGB);
    ENABLED(GL_DITHER);
}

static void raster(adv_test_gl_snapshot* s)
{
    ints(s, "GL_POLYGON_MODE", GL_POLYGON_MODE, 2, 'e');
    ENABLED(GL_CULL_FACE);
    ENUM(GL_CULL_FACE_MODE);
    ENUM(GL_FRONT_FACE);
    FLOAT(GL_POLYGON_OFFSET_FACTOR);
    FLOAT(GL_POLYGON_OFFSET_UNITS);
    ENABLED(GL_POLYGON_OFFSET_FILL);
    ENABLED(GL_POLYGON_OFFSET_LINE);
    ENABLED(GL_POLYGON_OFFSET_POINT);
    FLOAT(GL_LINE_WIDTH);
    ENABLED(GL_LINE_SMOOTH);
    ENABLED(GL_POLYGON_SMOOTH);
    FLOAT(GL_POINT_SIZE);
    FLOAT(GL_POINT_FADE_THRESHOLD_SIZE);
    ENUM(GL_POINT_SPRITE_COORD_ORIGIN);
    ENABLED(GL_PROGRAM_POINT_SIZE);
    char name[64];
    for (GLint i = 0; i < limit(GL_MAX_CLIP_DISTANCES); i++) {
        snprintf(name, sizeof name, "GL_CLIP_DISTANCE%d", (int)i);
        enabled(s, name, (GLenum)(GL_CLIP_DISTANCE0 + i));
    }
    ENABLED(GL_RASTERIZER_DISCARD);
    ENABLED(GL_MULTISAMPLE);
    ENABLED(GL_SAMPLE_ALPHA_TO_COVERAGE);
    ENABLED(GL_SAMPLE_ALPHA_TO_ONE);
    ENABLED(GL_SAMPLE_COVERAGE);
    FLOAT(GL_SAMPLE_COVERAGE_VALUE);
    BOOL(GL_SAMPLE_COVERAGE_INVERT);
    ENABLED(GL_SAMPLE_MASK);
    GLint mask = 0;
    glGetIntegeri_v(GL_SAMPLE_MASK_VALUE, 0, &mask);
    push(s, "GL_SAMPLE_MASK_VALUE[0]", 'i', 1)->v[0] = (double)(GLuint)mask;
    ENUM(GL_PROVOKING_VERTEX);
    ENABLED(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    ENUM(GL_LINE_SMOOTH_HINT);
    ENUM(GL_POLYGON_SMOOTH_HINT);
    ENUM(GL_TEXTURE_COMPRESSION_HINT);
    ENUM(GL_FRAGMENT_SHADER_DERIVATIVE_HINT);
}

static void pixels(adv_test_gl_snapshot* s)
{
    BOOL(GL_PACK_SWAP_BYTES);
    BOOL(GL_PACK_LSB_FIRST);
    INT(GL_PACK_ROW_LENGTH);
    INT(GL_PACK_IMAGE_HEIGHT);
    INT(GL_PACK_SKIP_ROWS);
    INT(GL_PACK_SKIP_PIXELS);
    INT(GL_PACK_SKIP_IMAGES);
    INT(GL_PACK_ALIGNMENT);
    INT(GL_PIXEL_PACK_BUFFER_BINDING);
    BOOL(GL_UNPACK_SWAP_BYTES);
    BOOL(GL_UNPACK_LSB_FIRST);
    INT(GL_UNPACK_ROW_LENGTH);
    INT(GL_UNPACK_IMAGE_HEIGHT);
    INT(GL_UNPACK_SKIP_ROWS);
    INT(GL_UNPACK_SKIP_PIXELS);
    INT(GL_UNPACK_SKIP_IMAGES);
    INT(GL_UNPACK_ALIGNMENT);
    INT(GL_PIXEL_UNPACK_BUFFER_BINDING);
    ENUM(GL_CLAMP_READ_COLOR);
    doubles(s, "GL_COLOR_CLEAR_VALUE", GL_COLOR_CLEAR_VALUE, 4);
    FLOAT(GL_DEPTH_CLEAR_VALUE);
    INT(GL_STENCIL_CLEAR_VALUE);
}

void adv_test_gl_snapshot_take(adv_test_gl_snapshot* s)
{
    s->count = 0;
    framebuffers(s);
    vertex(s);
    textures(s);
    fragment(s);
    raster(s);
    pixels(s);
}

void adv_test_gl_snapshot_free(adv_test_gl_snapshot* s)
{
    free(s->values);
    *s = (adv_test_gl_snapshot){ 0 };
}

const adv_test_gl_value* adv_test_gl_snapshot_find(const adv_test_gl_snapshot* s, const char* name)
{
    for (size_t i = 0; i < s->count; i++)
        if (strcmp(s->values[i].name, name) == 0)
            return &s->values[i];
    return NULL;
}

bool adv_test_gl_name_allowed(const char* name, const char* const* patterns)
{
    for (size_t i = 0; patterns && patterns[i]; i++) {
        const char* p = patterns[i];
        size_t n = strlen(p);
        if (n > 0 && p[n - 1] == '*' ? strncmp(name, p, n - 1) == 0 : strcmp(name, p) == 0)
            return true;
    }
    return false;
}

/* ---- messages ------------------------------------------------------------------------------ */

#define E(x)                                                                                       \
    {                                                                                              \
        x, #x                                                                                      \
    }
static const struct {
    GLenum e;
    const char* name;
} enums[] = {
    E(GL_NONE),
    E(GL_KEEP),
    E(GL_REPLACE),
    E(GL_INCR),
    E(GL_DECR),
    E(GL_INVERT),
    E(GL_INCR_WRAP),
    E(GL_DECR_WRAP),
    E(GL_NEVER),
    E(GL_LESS),
    E(GL_EQUAL),
    E(GL_LEQUAL),
    E(GL_GREATER),
    E(GL_NOTEQUAL),
    E(GL_GEQUAL),
    E(GL_ALWAYS),
    E(GL_POINT),
    E(GL_LINE),
    E(GL_FILL),
    E(GL_FRONT),
    E(GL_BACK),
    E(GL_FRONT_AND_BACK),
    E(GL_FRONT_LEFT),
    E(GL_BACK_LEFT),
    E(GL_CW),
    E(GL_CCW),
    E(GL_ONE),
    E(GL_SRC_COLOR),
    E(GL_ONE_MINUS_SRC_COLOR),
    E(GL_SRC_ALPHA),
    E(GL_ONE_MINUS_SRC_ALPHA),
    E(GL_DST_ALPHA),
    E(GL_ONE_MINUS_DST_ALPHA),
    E(GL_DST_COLOR),
    E(GL_ONE_MINUS_DST_COLOR),
    E(GL_SRC_ALPHA_SATURATE),
    E(GL_CONSTANT_COLOR),
    E(GL_ONE_MINUS_CONSTANT_COLOR),
    E(GL_CONSTANT_ALPHA),
    E(GL_ONE_MINUS_CONSTANT_ALPHA),
    E(GL_FUNC_ADD),
    E(GL_FUNC_SUBTRACT),
    E(GL_FUNC_REVERSE_SUBTRACT),
    E(GL_MIN),
    E(GL_MAX),
    E(GL_CLEAR),
    E(GL_AND),
    E(GL_COPY),
    E(GL_XOR),
    E(GL_OR),
    E(GL_NOOP),
    E(GL_SET),
    E(GL_COPY_INVERTED),
    E(GL_FIRST_VERTEX_CONVENTION),
    E(GL_LAST_VERTEX_CONVENTION),
    E(GL_LOWER_LEFT),
    E(GL_UPPER_LEFT),
    E(GL_DONT_CARE),
    E(GL_FASTEST),
    E(GL_NICEST),
    E(GL_FIXED_ONLY),
    E(GL_TRUE),
    E(GL_COLOR_ATTACHMENT0),
    E(GL_COLOR_ATTACHMENT1),
    E(GL_COLOR_ATTACHMENT2),
    E(GL_COLOR_ATTACHMENT3),
    E(GL_COLOR_ATTACHMENT4),
    E(GL_COLOR_ATTACHMENT5),
    E(GL_COLOR_ATTACHMENT6),
    E(GL_COLOR_ATTACHMENT7),
};
#undef E

const char* adv_test_gl_enum(GLenum e)
{
    for (size_t i = 0; i < sizeof enums / sizeof enums[0]; i++)
        if (enums[i].e == e)
            return enums[i].name;
    if (e >= GL_TEXTURE0 && e < GL_TEXTURE0 + 192) {
        static char unit[32];
        snprintf(unit, sizeof unit, "GL_TEXTURE%u", (unsigned)(e - GL_TEXTURE0));
        return unit;
    }
    return NULL;
}

/* "v" or "(v0, v1, ...)"; enums as "GL_KEEP" or 0x1234. */
static void format_value(char* out, size_t size, const adv_test_gl_value* v)
{
    size_t n = 0;
    out[0] = '\0';
    for (int i = 0; i < v->count && n < size; i++) {
        const char* sep = i == 0 ? (v->count > 1 ? "(" : "") : ", ";
        const char* name = v->kind == 'z' && v->v[i] == 0     ? "GL_ZERO"
                           : v->kind == 'e' || v->kind == 'z' ? adv_test_gl_enum((GLenum)v->v[i])
                                                              : NULL;
        int k;
        if (name)
            k = snprintf(out + n, size - n, "%s%s", sep, name);
        else if (v->kind == 'e' || v->kind == 'z')
            k = snprintf(out + n, size - n, "%s0x%04X", sep, (unsigned)v->v[i]);
        else if (v->kind == 'b')
            k = snprintf(out + n, size - n, "%s%s", sep, v->v[i] != 0 ? "true" : "false");
        else
            k = snprintf(out + n, size - n, "%s%.9g", sep, v->v[i]);
        n += k > 0 ? (size_t)k : 0;
    }
    if (v->count > 1 && n < size)
        snprintf(out + n, size - n, ")");
}

size_t adv_test_gl_snapshot_diff(const adv_test_gl_snapshot* before,
                                 const adv_test_gl_snapshot* after, const char* const* allowed,
                                 char* report, size_t report_size)
{
    if (before->count != after->count)
        fail_msg("gl snapshot: %zu values before, %zu after", before->count, after->count);
    size_t leaks = 0, used = report && report_size ? strlen(report) : 0;
    for (size_t i = 0; i < before->count; i++) {
        const adv_test_gl_value *a = &before->values[i], *b = &after->values[i];
        if (strcmp(a->name, b->name) != 0)
            fail_msg("gl snapshot: value %zu is %s before, %s after", i, a->name, b->name);
        if (memcmp(a->v, b->v, sizeof a->v) == 0 || adv_test_gl_name_allowed(a->name, allowed))
            continue;
        if (a->parent >= 0 &&
            memcmp(before->values[a->parent].v, after->values[a->parent].v, sizeof a->v) != 0)
            continue; /* another object's value: its binding is what changed */
        leaks++;
        if (!report || used >= report_size)
            continue;
        char va[96], vb[96];
        format_value(va, sizeof va, a);
        format_value(vb, sizeof vb, b);
        int k = snprintf(report + used, report_size - used, "  %s: before %s, after %s\n", a->name,
                         va, vb);
        used += k > 0 ? (size_t)k : 0;
    }
    return leaks;
}
