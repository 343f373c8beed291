/* advgl_gl: programs from embedded GLSL, with compile logs that name the file and line. */
#include "internal.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- a growing string -------------------------------------------------------------------- */

typedef struct strbuf {
    char* p;
    size_t len, cap;
    bool failed; /* an allocation failed; p is freed and stays NULL */
} strbuf;

static void sb_append(strbuf* b, const char* s, size_t n)
{
    if (b->failed)
        return;
    if (b->len + n + 1 > b->cap) {
        size_t cap = b->cap ? b->cap : 256;
        while (cap < b->len + n + 1)
            cap *= 2;
        char* p = realloc(b->p, cap);
        if (!p) {
            free(b->p);
            *b = (strbuf){ .failed = true };
            return;
        }
        b->p = p;
        b->cap = cap;
    }
    memcpy(b->p + b->len, s, n);
    b->len += n;
    b->p[b->len] = '\0';
}

static void sb_puts(strbuf* b, const char* s) { sb_append(b, s, strlen(s)); }

static void sb_printf(strbuf* b, const char* fmt, ...) ADV_PRINTF(2, 3);
static void sb_printf(strbuf* b, const char* fmt, ...)
{
    char small[256];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(small, sizeof small, fmt, ap);
    va_end(ap);
    if (n > 0)
        sb_append(b, small, (size_t)n < sizeof small ? (size_t)n : sizeof small - 1);
}

/* ---- info log rewriting ------------------------------------------------------------------ */

static bool parse_number(const char** p, long* out)
{
    const char* s = *p;
    long v = 0;
    if (*s < '0' || *s > '9')
        return false;
    while (*s >= '0' && *s <= '9' && v < 100000000)
        v = v * 10 + (*s++ - '0');
    *p = s;
    *out = v;
    return true;
}

static bool eat(const char** p, char c)
{
    if (**p != c)
        return false;
    (*p)++;
    return true;
}

static void skip_spaces(const char** p)
{
    while (**p == ' ')
        (*p)++;
}

/* A located log line, split into line, column (0: none) and the text after "LOCATION:". */
typedef struct located {
    long string_no; /* GLSL source-string number (set by #line L S) */
    long line, col;
    const char* severity; /* prefix to insert before rest ("error: "), or "" */
    const char* rest;
} located;

/* "0:5(12): error: ..." (Mesa) */
static bool parse_mesa(const char* s, located* out)
{
    if (!parse_number(&s, &out->string_no) || !eat(&s, ':') || !parse_number(&s, &out->line) ||
        !eat(&s, '(') || !parse_number(&s, &out->col) || !eat(&s, ')') || !eat(&s, ':'))
        return false;
    out->severity = "";
    out->rest = s;
    return true;
}

/* "0(5) : error C0000: ..." (NVIDIA) */
static bool parse_nvidia(const char* s, located* out)
{
    if (!parse_number(&s, &out->string_no) || !eat(&s, '(') || !parse_number(&s, &out->line) ||
        !eat(&s, ')'))
        return false;
    skip_spaces(&s);
    if (!eat(&s, ':'))
        return false;
    out->col = 0;
    out->severity = "";
    out->rest = s;
    return true;
}

/* "ERROR: 0:5: ..." (AMD, Intel on Windows, ANGLE) */
static bool parse_prefixed(const char* s, located* out)
{
    static const char* const prefixes[][2] = { { "ERROR: ", " error:" },
                                               { "WARNING: ", " warning:" } };
    for (size_t i = 0; i < sizeof prefixes / sizeof prefixes[0]; i++) {
        size_t n = strlen(prefixes[i][0]);
        const char* q = s + n;
        if (strncmp(s, prefixes[i][0], n) != 0 || !parse_number(&q, &out->string_no) ||
            !eat(&q, ':') || !parse_number(&q, &out->line) || !eat(&q, ':'))
            continue;
        out->col = 0;
        out->severity = prefixes[i][1];
        out->rest = q;
        return true;
    }
    return false;
}

/* Line `line` (1-based) of text: its start and length without the newline. */
static bool find_line(const char* text, long line, const char** start, size_t* len)
{
    const char* p = text;
    for (long i = 1; i < line; i++) {
        p = strchr(p, '\n');
        if (!p)
            return false;
        p++;
    }
    if (*p == '\0')
        return false;
    const char* end = strchr(p, '\n');
    *start = p;
    *len = end ? (size_t)(end - p) : strlen(p);
    return true;
}

/* Inserted text k (1-based: chunks, then the defines) starts with "#line k*LINE_BASE+1 k", so
 * that a location names its text by its line number alone. The source-string number k would
 * be enough, but Mesa (22.3) reports some errors, such as an undeclared identifier, with
 * string 0 and the inserted text's line. */
enum { LINE_BASE = 100000 };

/* Which of sources[0..count) a location is in, with its line made local; false when none. */
static bool locate(located* at, size_t source_count)
{
    long index = at->string_no;
    if (at->line > LINE_BASE) {
        index = at->line / LINE_BASE;
        at->line %= LINE_BASE;
    }
    at->string_no = index;
    return index >= 0 && (size_t)index < source_count;
}

/* sources[S] is source string S of the compiled text; a location outside them is kept as the
 * driver wrote it. */
static void rewrite_line(strbuf* b, const adv_shader_source* sources, size_t source_count,
                         const char* s, size_t n)
{
    /* The parsers stop at the first unexpected character, so they never read past the
     * newline that ends this line. */
    located at;
    if ((!parse_mesa(s, &at) && !parse_nvidia(s, &at) && !parse_prefixed(s, &at)) ||
        !locate(&at, source_count)) {
        sb_append(b, s, n);
        sb_puts(b, "\n");
        return;
    }
    const adv_shader_source* src = &sources[at.string_no];
    sb_puts(b, src->name);
    if (at.col > 0)
        sb_printf(b, ":%ld:%ld:", at.line, at.col);
    else
        sb_printf(b, ":%ld:", at.line);
    sb_puts(b, at.severity);
    sb_append(b, at.rest, (size_t)(s + n - at.rest));
    sb_puts(b, "\n");
    const char* src_line;
    size_t src_len;
    if (src->text && find_line(src->text, at.line, &src_line, &src_len)) {
        sb_printf(b, "%6ld | ", at.line);
        sb_append(b, src_line, src_len);
        sb_puts(b, "\n");
    }
}

static char* rewrite_log(const adv_shader_source* sources, size_t source_count, const char* log)
{
    strbuf b = { 0 };
    sb_puts(&b, "");
    for (const char* s = log; *s;) {
        const char* end = strchr(s, '\n');
        size_t n = end ? (size_t)(end - s) : strlen(s);
        if (n > 0)
            rewrite_line(&b, sources, source_count, s, n);
        s += n + (end ? 1 : 0);
    }
    if (b.len > 0 && b.p[b.len - 1] == '\n')
        b.p[--b.len] = '\0'; /* log messages carry no trailing newline */
    return b.p;
}

char* adv__glsl_rewrite_log(const char* name, const char* source, const char* log)
{
    const adv_shader_source only = { name, source };
    return rewrite_log(&only, 1, log);
}

/* ---- compiling ----------------------------------------------------------------------------- */

/* What a stage's text is assembled from, by source-string number: the file 0, the chunks
 * 1..n, the defines n + 1 (which come first in the text, before the chunks). */
typedef struct assembly {
    const adv_shader_source* file;
    const char* defines; /* NULL or "" for none */
    const adv_shader_source* const* chunks;
    size_t chunk_count;
} assembly;

static bool has_insertions(const assembly* a)
{
    return (a->defines && a->defines[0]) || a->chunk_count > 0;
}

static void sb_put_block(strbuf* b, const char* text)
{
    sb_puts(b, text);
    if (text[0] && text[strlen(text) - 1] != '\n')
        sb_puts(b, "\n");
}

/* The file with the defines and then the chunks inserted after its #version line. Each
 * insertion k starts with "#line k*LINE_BASE+1 k" and the file resumes with "#line N 0", so
 * that logs locate every line in the text it came from. NULL when out of memory. */
static char* assemble(const assembly* a)
{
    const char* text = a->file->text;
    const char* p = text;
    while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')
        p++;
    size_t head = 0;
    if (strncmp(p, "#version", 8) == 0) {
        const char* nl = strchr(p, '\n');
        head = nl ? (size_t)(nl + 1 - text) : strlen(text);
    }
    long next_line = 1;
    for (size_t i = 0; i < head; i++)
        next_line += text[i] == '\n';
    strbuf b = { 0 };
    sb_append(&b, text, head);
    if (head > 0 && text[head - 1] != '\n')
        sb_puts(&b, "\n");
    if (a->defines && a->defines[0]) {
        sb_printf(&b, "#line %zu %zu\n", (a->chunk_count + 1) * LINE_BASE + 1, a->chunk_count + 1);
        sb_put_block(&b, a->defines);
    }
    for (size_t i = 0; i < a->chunk_count; i++) {
        sb_printf(&b, "#line %zu %zu\n", (i + 1) * LINE_BASE + 1, i + 1);
        sb_put_block(&b, a->chunks[i]->text);
    }
    sb_printf(&b, "#line %ld 0\n", next_line);
    sb_puts(&b, text + head);
    return b.p;
}

/* The info log of a compile, rewritten against the texts it was assembled from. */
static char* rewrite_compile_log(const assembly* a, const char* log)
{
    enum { MAX_STACK_SOURCES = 16 };
    adv_shader_source stack[MAX_STACK_SOURCES];
    size_t count = a->chunk_count + 2;
    adv_shader_source* sources =
        count <= MAX_STACK_SOURCES ? stack : malloc(count * sizeof *sources);
    if (!sources)
        return NULL;
    sources[0] = *a->file;
    for (size_t i = 0; i < a->chunk_count; i++)
        sources[i + 1] = *a->chunks[i];
    sources[count - 1] = (adv_shader_source){ "(defines)", a->defines };
    char* out = rewrite_log(sources, count, log);
    if (sources != stack)
        free(sources);
    return out;
}

static const char* stage_name(GLenum stage)
{
    switch (stage) {
    case GL_VERTEX_SHADER: return "vertex";
    case GL_GEOMETRY_SHADER: return "geometry";
    default: return "fragment";
    }
}

/* The info log of a shader or program (malloc'd; NULL when empty or out of memory). */
static char* info_log(GLuint object, bool is_program)
{
    GLint len = 0;
    if (is_program)
        glGetProgramiv(object, GL_INFO_LOG_LENGTH, &len);
    else
        glGetShaderiv(object, GL_INFO_LOG_LENGTH, &len);
    if (len <= 1)
        return NULL;
    char* log = malloc((size_t)len);
    if (!log)
        return NULL;
    if (is_program)
        glGetProgramInfoLog(object, len, NULL, log);
    else
        glGetShaderInfoLog(object, len, NULL, log);
    log[len - 1] = '\0';
    /* Log messages carry no trailing newline. */
    for (size_t n = strlen(log); n > 0 && (log[n - 1] == '\n' || log[n - 1] == ' '); n--)
        log[n - 1] = '\0';
    return log;
}

static adv_result compile(GLenum stage, const assembly* a, const char* label, GLuint* out)
{
    *out = 0;
    const adv_shader_source* src = a->file;
    ADV_ASSERT(src->name && src->text);
    char* assembled = has_insertions(a) ? assemble(a) : NULL;
    if (has_insertions(a) && !assembled)
        return ADV_ERR_OUT_OF_MEMORY;
    const GLchar* text = assembled ? assembled : src->text;
    GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 1, &text, NULL);
    glCompileShader(shader);
    free(assembled);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    char* log = info_log(shader, false);
    char* nice = log ? rewrite_compile_log(a, log) : NULL;
    const char* shown = nice ? nice : log ? log : "(empty info log)";
    if (!ok) {
        adv_logf(ADV_LOG_ERROR, "%s: %s shader %s failed to compile:\n%s", label, stage_name(stage),
                 src->name, shown);
        glDeleteShader(shader);
    } else if (log) {
        adv_logf(ADV_LOG_DEBUG, "%s: %s shader %s:\n%s", label, stage_name(stage), src->name,
                 shown);
    }
    free(nice);
    free(log);
    if (!ok)
        return ADV_ERR_SHADER;
    *out = shader;
    return ADV_OK;
}

static adv_result link(GLuint program, const char* label)
{
    glLinkProgram(program);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    char* log = info_log(program, true);
    if (!ok)
        adv_logf(ADV_LOG_ERROR, "%s: link failed:\n%s", label, log ? log : "(empty info log)");
    else if (log)
        adv_logf(ADV_LOG_DEBUG, "%s: link log:\n%s", label, log);
    free(log);
    return ok ? ADV_OK : ADV_ERR_SHADER;
}

adv_result adv_program_init(adv_program* p, const adv_program_desc* desc)
{
    ADV_ASSERT(p && desc && desc->vs && desc->fs);
    ADV_ASSERT(desc->chunk_count == 0 || desc->chunks);
    for (size_t i = 0; i < desc->chunk_count; i++)
        ADV_ASSERT(desc->chunks[i] && desc->chunks[i]->name && desc->chunks[i]->text);
    *p = (adv_program){ 0 };
    char label[256];
    if (desc->label)
        snprintf(label, sizeof label, "%s", desc->label);
    else
        snprintf(label, sizeof label, "%s+%s%s%s", desc->vs->name, desc->fs->name,
                 desc->gs ? "+" : "", desc->gs ? desc->gs->name : "");

    const struct {
        GLenum stage;
        const adv_shader_source* src;
    } stages[] = { { GL_VERTEX_SHADER, desc->vs },
                   { GL_GEOMETRY_SHADER, desc->gs },
                   { GL_FRAGMENT_SHADER, desc->fs } };
    GLuint shaders[3] = { 0 };
    adv_result r = ADV_OK;
    for (int i = 0; i < 3 && r == ADV_OK; i++)
        if (stages[i].src) {
            const assembly a = { stages[i].src, desc->defines, desc->chunks, desc->chunk_count };
            r = compile(stages[i].stage, &a, label, &shaders[i]);
        }
    GLuint program = 0;
    if (r == ADV_OK) {
        program = glCreateProgram();
        for (int i = 0; i < 3; i++)
            if (shaders[i])
                glAttachShader(program, shaders[i]);
        r = link(program, label);
        for (int i = 0; i < 3; i++)
            if (shaders[i])
                glDetachShader(program, shaders[i]);
    }
    for (int i = 0; i < 3; i++)
        if (shaders[i])
            glDeleteShader(shaders[i]);
    if (r != ADV_OK) {
        if (program)
            glDeleteProgram(program);
        return r;
    }
    adv_gl_label(GL_PROGRAM, program, label);
    p->id = program;
    return ADV_OK;
}

void adv_program_deinit(adv_program* p)
{
    ADV_ASSERT(p);
    if (p->id)
        glDeleteProgram(p->id);
    p->id = 0;
}

/* Names already reported missing, so a per-frame lookup logs once. Per thread, because
 * contexts are per thread; a reused program name may miss a message, which is harmless. */
enum { MISSING_SLOTS = 64 };
static _Thread_local struct {
    GLuint program;
    uint32_t hash;
} missing[MISSING_SLOTS];
static _Thread_local unsigned missing_next;

static uint32_t fnv1a(const char* s)
{
    uint32_t h = 2166136261u;
    while (*s)
        h = (h ^ (uint8_t)*s++) * 16777619u;
    return h;
}

static bool first_miss(GLuint program, const char* name)
{
    uint32_t h = fnv1a(name);
    for (unsigned i = 0; i < MISSING_SLOTS; i++)
        if (missing[i].program == program && missing[i].hash == h)
            return false;
    missing[missing_next % MISSING_SLOTS].program = program;
    missing[missing_next % MISSING_SLOTS].hash = h;
    missing_next++;
    return true;
}

GLint adv_program_uniform(const adv_program* p, const char* name)
{
    ADV_ASSERT(p && name);
    GLint loc = glGetUniformLocation(p->id, name);
    if (loc < 0 && adv_log_get_level() >= ADV_LOG_DEBUG && first_miss(p->id, name))
        adv_logf(ADV_LOG_DEBUG, "program %u: no active uniform \"%s\"", (unsigned)p->id, name);
    return loc;
}
