/* advgl_core: results, logging, allocation, assertions. */
#include <advgl/core.h>

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

const char* adv_result_string(adv_result r)
{
    switch (r) {
    case ADV_OK: return "ok";
    case ADV_ERR_INVALID_ARGUMENT: return "invalid argument";
    case ADV_ERR_OUT_OF_MEMORY: return "out of memory";
    case ADV_ERR_IO: return "input/output error";
    case ADV_ERR_FORMAT: return "malformed input";
    case ADV_ERR_LIMIT: return "input exceeds a limit";
    case ADV_ERR_UNSUPPORTED: return "unsupported";
    case ADV_ERR_NO_CONTEXT: return "no OpenGL context";
    case ADV_ERR_SHADER: return "shader compile or link failed";
    case ADV_ERR_GL: return "OpenGL error";
    case ADV_RESULT_COUNT: break;
    }
    return "unknown result";
}

/* ---- logging ---------------------------------------------------------------------------- */

static const char* const level_names[] = { "error", "warning", "info", "debug" };

static void default_log(adv_log_level level, const char* msg, void* user)
{
    (void)user;
    fprintf(stderr, "advgl: %s: %s\n", level_names[level], msg);
}

static adv_log_fn log_fn = default_log;
static void* log_user;
static int log_level = -1; /* -1: not yet read from ADVGL_LOG */

void adv_log_set_callback(adv_log_fn fn, void* user)
{
    log_fn = fn ? fn : default_log;
    log_user = fn ? user : NULL;
}

void adv_log_set_level(adv_log_level level)
{
    ADV_ASSERT(level >= ADV_LOG_ERROR && level <= ADV_LOG_DEBUG);
    log_level = (int)level;
}

adv_log_level adv_log_get_level(void)
{
    if (log_level < 0) {
        const char* env = getenv("ADVGL_LOG");
        log_level = ADV_LOG_WARN;
        for (int i = 0; env && i <= ADV_LOG_DEBUG; i++)
            if (strcmp(env, level_names[i]) == 0 || (i == 1 && strcmp(env, "warn") == 0))
                log_level = i;
    }
    return (adv_log_level)log_level;
}

void adv_logf(adv_log_level level, const char* fmt, ...)
{
    if ((int)level > (int)adv_log_get_level())
        return;
    char small[1024];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(small, sizeof small, fmt, ap);
    va_end(ap);
    if (n < 0)
        return;
    if ((size_t)n < sizeof small) {
        log_fn(level, small, log_user);
        return;
    }
    /* Long messages (GLSL info logs) get a heap buffer; fall back to the truncated one. */
    char* big = malloc((size_t)n + 1);
    if (!big) {
        log_fn(level, small, log_user);
        return;
    }
    va_start(ap, fmt);
    vsnprintf(big, (size_t)n + 1, fmt, ap);
    va_end(ap);
    log_fn(level, big, log_user);
    free(big);
}

/* ---- allocation ------------------------------------------------------------------------- */

void* adv_alloc(const adv_allocator* a, size_t size)
{
    if (size == 0)
        return NULL;
    if (a && a->alloc)
        return a->alloc(size, a->user);
    return malloc(size);
}

void* adv_calloc(const adv_allocator* a, size_t count, size_t size)
{
    size_t total;
    if (!adv_size_mul(&total, count, size) || total == 0)
        return NULL;
    if (!a || !a->alloc)
        return calloc(count, size);
    void* p = a->alloc(total, a->user);
    if (p)
        memset(p, 0, total);
    return p;
}

void adv_free(const adv_allocator* a, void* ptr)
{
    if (!ptr)
        return;
    if (a && a->free)
        a->free(ptr, a->user);
    else
        free(ptr);
}

bool adv_size_mul(size_t* out, size_t a, size_t b)
{
    if (a != 0 && b > SIZE_MAX / a)
        return false;
    *out = a * b;
    return true;
}

void adv_assert_fail(const char* expr, const char* file, int line)
{
    fprintf(stderr, "advgl: assertion failed: %s (%s:%d)\n", expr, file, line);
    fflush(stderr);
    abort();
}

/* ---- measuring ------------------------------------------------------------------------- */

double adv_time_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static int cmp_double(const void* a, const void* b)
{
    double x = *(const double*)a, y = *(const double*)b;
    return (x > y) - (x < y);
}

double adv_median(double* values, size_t count)
{
    if (count == 0)
        return 0.0;
    ADV_ASSERT(values);
    qsort(values, count, sizeof *values, cmp_double);
    return count % 2 ? values[count / 2] : 0.5 * (values[count / 2 - 1] + values[count / 2]);
}
