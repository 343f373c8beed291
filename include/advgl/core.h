/*
 * advgl/core.h -- results, logging, allocation and assertions shared by every layer.
 *
 * Layer: advgl_core (libc only). Every other advgl header includes this one.
 *
 * Conventions used throughout advgl:
 *   - Misuse by the programmer (NULL where an object is required, a count that cannot be
 *     right) is ADV_ASSERT: it prints file:line and aborts, in every build type.
 *   - Runtime failure (bad input file, no GL context, shader error) returns an adv_result.
 *     The details (the file and line, the GLSL log, the EGL error) go to the log callback.
 *     There is no global "last error".
 *   - Functions that allocate on behalf of a caller accept an optional adv_allocator;
 *     NULL means malloc/free.
 */
#ifndef ADVGL_CORE_H
#define ADVGL_CORE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define ADVGL_VERSION_MAJOR  0
#define ADVGL_VERSION_MINOR  1
#define ADVGL_VERSION_PATCH  0
#define ADVGL_VERSION_STRING "0.1.0"

/* ---- results ---------------------------------------------------------------------------- */

typedef enum adv_result {
    ADV_OK = 0,
    ADV_ERR_INVALID_ARGUMENT, /* a runtime value (size, option, image shape) is unusable */
    ADV_ERR_OUT_OF_MEMORY,
    ADV_ERR_IO,          /* a file could not be opened, read, written or renamed */
    ADV_ERR_FORMAT,      /* an input file is malformed */
    ADV_ERR_LIMIT,       /* an input exceeds a limit (dimensions, pixel count) */
    ADV_ERR_UNSUPPORTED, /* the platform or driver lacks a needed feature */
    ADV_ERR_NO_CONTEXT,  /* no OpenGL context could be created */
    ADV_ERR_SHADER,      /* a GLSL compile or link failed */
    ADV_ERR_GL,          /* GL reported an error or an incomplete framebuffer */
    ADV_RESULT_COUNT
} adv_result;

/* A short constant English name for r ("file is malformed"); never NULL. */
const char* adv_result_string(adv_result r);

/* ---- logging ---------------------------------------------------------------------------- */

typedef enum adv_log_level {
    ADV_LOG_ERROR = 0,
    ADV_LOG_WARN,
    ADV_LOG_INFO,
    ADV_LOG_DEBUG
} adv_log_level;

/* msg is one message without a trailing newline; it may span lines (a GLSL log). */
typedef void (*adv_log_fn)(adv_log_level level, const char* msg, void* user);

/* Install a log callback (NULL restores the default, which prints "advgl: error: ..."
 * to stderr for messages at or above the threshold). Process-wide; set it before
 * creating contexts on other threads. */
void adv_log_set_callback(adv_log_fn fn, void* user);

/* Messages less severe than level are dropped before formatting. Default ADV_LOG_WARN,
 * or the value of the environment variable ADVGL_LOG (error, warn, info, debug). */
void adv_log_set_level(adv_log_level level);
adv_log_level adv_log_get_level(void);

#if defined(__GNUC__)
#define ADV_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define ADV_PRINTF(a, b)
#endif

void adv_logf(adv_log_level level, const char* fmt, ...) ADV_PRINTF(2, 3);

/* ---- allocation ------------------------------------------------------------------------- */

/* Allocator hooks. Any field may be NULL, meaning malloc/free. */
typedef struct adv_allocator {
    void* (*alloc)(size_t size, void* user);
    void (*free)(void* ptr, void* user);
    void* user;
} adv_allocator;

void* adv_alloc(const adv_allocator* a, size_t size);                /* NULL on failure or size 0 */
void* adv_calloc(const adv_allocator* a, size_t count, size_t size); /* zeroed; overflow-checked */
void adv_free(const adv_allocator* a, void* ptr);

/* out = a * b; false (and out untouched) when it overflows size_t. */
bool adv_size_mul(size_t* out, size_t a, size_t b);

/* ---- measuring ------------------------------------------------------------------------- */

/* Seconds on a monotonic clock (CLOCK_MONOTONIC), for timing intervals. */
double adv_time_seconds(void);

/* The median of values[0..count) (mean of the middle two for even counts); sorts values in
 * place. 0 for count 0. */
double adv_median(double* values, size_t count);

/* ---- assertions ------------------------------------------------------------------------- */

void adv_assert_fail(const char* expr, const char* file, int line);

/* Always on: a programming error is caught in release builds too. */
#define ADV_ASSERT(cond) ((cond) ? (void)0 : adv_assert_fail(#cond, __FILE__, __LINE__))

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_CORE_H */
