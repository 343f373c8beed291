/* advgl_driver: demo parameters: defaults, "key=value" parsing, formatting. */
#include <advgl/demo.h>

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static int choice_count(const adv_param* p)
{
    int n = 0;
    while (p->choices && p->choices[n])
        n++;
    return n;
}

void adv_demo_params_default(const adv_demo* demo, float* values)
{
    ADV_ASSERT(demo && (values || demo->param_count == 0));
    ADV_ASSERT(demo->param_count <= ADV_MAX_PARAMS);
    for (int i = 0; i < demo->param_count; i++)
        values[i] = demo->params[i].def;
}

static void list_keys(const adv_demo* demo, char* buf, size_t size)
{
    size_t used = 0;
    buf[0] = 0;
    for (int i = 0; i < demo->param_count && used < size; i++)
        used +=
            (size_t)snprintf(buf + used, size - used, "%s%s", i ? ", " : "", demo->params[i].key);
}

static bool parse_bool(const char* s, float* out)
{
    static const char* const yes[] = { "on", "true", "yes", "1" };
    static const char* const no[] = { "off", "false", "no", "0" };
    for (int i = 0; i < 4; i++) {
        if (strcasecmp(s, yes[i]) == 0)
            return *out = 1.0f, true;
        if (strcasecmp(s, no[i]) == 0)
            return *out = 0.0f, true;
    }
    return false;
}

/* Parse value for parameter p; on failure log why and return false. */
static bool parse_value(const adv_demo* demo, const adv_param* p, const char* s, float* out)
{
    char* end = NULL;
    errno = 0;
    switch (p->type) {
    case ADV_PARAM_BOOL:
        if (parse_bool(s, out))
            return true;
        adv_logf(ADV_LOG_ERROR, "%s: parameter '%s' is on or off, not '%s'", demo->name, p->key, s);
        return false;
    case ADV_PARAM_CHOICE: {
        int n = choice_count(p);
        for (int i = 0; i < n; i++)
            if (strcmp(s, p->choices[i]) == 0)
                return *out = (float)i, true;
        char names[512] = "";
        for (int i = 0, used = 0; i < n && used < (int)sizeof names; i++)
            used += snprintf(names + used, sizeof names - (size_t)used, "%s%s", i ? ", " : "",
                             p->choices[i]);
        adv_logf(ADV_LOG_ERROR, "%s: parameter '%s' is one of %s, not '%s'", demo->name, p->key,
                 names, s);
        return false;
    }
    case ADV_PARAM_INT: {
        long v = strtol(s, &end, 10);
        if (end == s || *end || errno) {
            adv_logf(ADV_LOG_ERROR, "%s: parameter '%s' needs an integer, not '%s'", demo->name,
                     p->key, s);
            return false;
        }
        *out = (float)v;
        break;
    }
    case ADV_PARAM_FLOAT: {
        float v = strtof(s, &end);
        if (end == s || *end || errno || !isfinite(v)) {
            adv_logf(ADV_LOG_ERROR, "%s: parameter '%s' needs a number, not '%s'", demo->name,
                     p->key, s);
            return false;
        }
        *out = v;
        break;
    }
    }
    if (*out < p->min || *out > p->max) {
        adv_logf(ADV_LOG_ERROR, "%s: parameter '%s' is %g, outside its range %g to %g", demo->name,
                 p->key, (double)*out, (double)p->min, (double)p->max);
        return false;
    }
    return true;
}

adv_result adv_demo_params_set(const adv_demo* demo, float* values, const char* key_value)
{
    ADV_ASSERT(demo && key_value);
    const char* eq = strchr(key_value, '=');
    if (!eq || eq == key_value) {
        adv_logf(ADV_LOG_ERROR, "--param '%s': expected key=value", key_value);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    size_t key_len = (size_t)(eq - key_value);
    for (int i = 0; i < demo->param_count; i++) {
        const adv_param* p = &demo->params[i];
        if (strlen(p->key) != key_len || strncmp(p->key, key_value, key_len) != 0)
            continue;
        float v = 0.0f;
        if (!parse_value(demo, p, eq + 1, &v))
            return ADV_ERR_INVALID_ARGUMENT;
        values[i] = v;
        return ADV_OK;
    }
    char keys[512];
    list_keys(demo, keys, sizeof keys);
    if (demo->param_count == 0)
        adv_logf(ADV_LOG_ERROR, "%s has no parameters (got '%.*s')", demo->name, (int)key_len,
                 key_value);
    else
        adv_logf(ADV_LOG_ERROR, "%s has no parameter '%.*s'; its parameters are: %s", demo->name,
                 (int)key_len, key_value, keys);
    return ADV_ERR_INVALID_ARGUMENT;
}

void adv_demo_param_format(const adv_demo* demo, int i, float value, char* buf, size_t size)
{
    ADV_ASSERT(demo && i >= 0 && i < demo->param_count && buf && size > 0);
    const adv_param* p = &demo->params[i];
    switch (p->type) {
    case ADV_PARAM_BOOL: snprintf(buf, size, "%s=%s", p->key, value > 0.5f ? "on" : "off"); break;
    case ADV_PARAM_CHOICE: {
        int k = (int)lroundf(value);
        snprintf(buf, size, "%s=%s", p->key, k >= 0 && k < choice_count(p) ? p->choices[k] : "?");
        break;
    }
    case ADV_PARAM_INT: snprintf(buf, size, "%s=%ld", p->key, lroundf(value)); break;
    case ADV_PARAM_FLOAT: snprintf(buf, size, "%s=%g", p->key, (double)value); break;
    }
}

static const char* type_name(adv_param_type t)
{
    switch (t) {
    case ADV_PARAM_FLOAT: return "ADV_PARAM_FLOAT";
    case ADV_PARAM_INT: return "ADV_PARAM_INT";
    case ADV_PARAM_BOOL: return "ADV_PARAM_BOOL";
    case ADV_PARAM_CHOICE: return "ADV_PARAM_CHOICE";
    }
    return "an unknown type";
}

/* Parameter i's value, after checking that it exists and is declared as `type`. */
static float checked_value(const adv_demo_ctx* ctx, int i, adv_param_type type, const char* reader)
{
    ADV_ASSERT(ctx && ctx->demo && ctx->params);
    const adv_demo* d = ctx->demo;
    char why[256];
    if (i < 0 || i >= d->param_count) {
        snprintf(why, sizeof why, "%s(ctx, %d): demo '%s' has %d parameters", reader, i, d->name,
                 d->param_count);
        adv_assert_fail(why, __FILE__, __LINE__);
    }
    if (d->params[i].type != type) {
        snprintf(why, sizeof why, "%s(ctx, %d): parameter '%s' of demo '%s' is declared %s, not %s",
                 reader, i, d->params[i].key, d->name, type_name(d->params[i].type),
                 type_name(type));
        adv_assert_fail(why, __FILE__, __LINE__);
    }
    return ctx->params[i];
}

float adv_demo_param_float(const adv_demo_ctx* ctx, int i)
{
    return checked_value(ctx, i, ADV_PARAM_FLOAT, __func__);
}

int adv_demo_param_int(const adv_demo_ctx* ctx, int i)
{
    return (int)lroundf(checked_value(ctx, i, ADV_PARAM_INT, __func__));
}

bool adv_demo_param_bool(const adv_demo_ctx* ctx, int i)
{
    return checked_value(ctx, i, ADV_PARAM_BOOL, __func__) > 0.5f;
}

int adv_demo_param_choice(const adv_demo_ctx* ctx, int i)
{
    return (int)lroundf(checked_value(ctx, i, ADV_PARAM_CHOICE, __func__));
}
