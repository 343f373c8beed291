/* A snapshot of a GL context's state for the tests of the GL state contract: every value
 * advgl's state mechanism (src/gl/gl_state.c) restores and some it does not, each under its
 * own name ("GL_STENCIL_BACK_FAIL", "unit 3 GL_TEXTURE_BINDING_2D", "GL_CLIP_DISTANCE2",
 * "attrib 1 GL_CURRENT_VERTEX_ATTRIB"), read with queries of its own: it shares no code with
 * what it checks. Include after advgl_test.h. */
#ifndef ADVGL_GL_SNAPSHOT_H
#define ADVGL_GL_SNAPSHOT_H

#include <advgl/gl.h>

#include <stddef.h>

typedef struct adv_test_gl_value {
    char name[64];
    char kind; /* 'e' an enum (printed by name), 'z' one whose 0 is GL_ZERO (stencil
                      operations, blend factors), 'i' an integer, 'b' a boolean, 'f' a float */
    int count; /* values in v */
    double v[4];
    int parent; /* the index of the binding whose object holds this value (the draw
                      buffers of the bound draw framebuffer, the arrays of the bound VAO), or
                      -1: compared only where that binding is unchanged */
} adv_test_gl_value;

typedef struct adv_test_gl_snapshot {
    adv_test_gl_value* values;
    size_t count, capacity;
} adv_test_gl_snapshot;

/* Read every tracked value of the current context (a zeroed *s, or one taken before: it is
 * refilled). Changes no state: the active texture unit is put back. */
void adv_test_gl_snapshot_take(adv_test_gl_snapshot* s);
void adv_test_gl_snapshot_free(adv_test_gl_snapshot* s);

/* The value called name, or NULL. */
const adv_test_gl_value* adv_test_gl_snapshot_find(const adv_test_gl_snapshot* s, const char* name);

/* True when name is allowed by one of the patterns (NULL-terminated; may be NULL): equal to
 * it, or, for a pattern ending in '*', beginning with what comes before the '*'. */
bool adv_test_gl_name_allowed(const char* name, const char* const* patterns);

/* Compare before with after (taken from the same context, so with the same entries). Every
 * value that differs and is not allowed is appended to report (when not NULL) as one line
 * "  NAME: before B, after A\n", as far as report_size allows. Returns their number. A value
 * of an object (parent >= 0) is not compared when the binding of its object changed: the
 * binding itself is reported, or allowed. */
size_t adv_test_gl_snapshot_diff(const adv_test_gl_snapshot* before,
                                 const adv_test_gl_snapshot* after, const char* const* allowed,
                                 char* report, size_t report_size);

/* "GL_KEEP", "GL_COLOR_ATTACHMENT1", ... for the enums the snapshot holds; NULL if unknown. */
const char* adv_test_gl_enum(GLenum e);

#endif
