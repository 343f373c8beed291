/* advgl_gl: the shadow techniques behind one switch (advgl/shadows_gl.h). */
#include "internal.h"

#include <advgl/projection_shadow_gl.h>
#include <advgl/shadow_map_gl.h>
#include <advgl/shadow_volume_gl.h>
#include <advgl/soft_shadow_gl.h>
#include <advgl/shadows_gl.h>

#include <string.h>

static const char* const method_names[ADV_SHADOWS_METHOD_COUNT] = {
    [ADV_SHADOWS_NONE] = "none",     [ADV_SHADOWS_PROJECTION] = "projection",
    [ADV_SHADOWS_VOLUME] = "volume", [ADV_SHADOWS_VOLUME_ZFAIL] = "volume-zfail",
    [ADV_SHADOWS_MAP] = "map",       [ADV_SHADOWS_SOFT] = "soft",
};

const char* adv_shadow_method_name(adv_shadow_method m)
{
    return (unsigned)m < ADV_SHADOWS_METHOD_COUNT ? method_names[m] : NULL;
}

bool adv_shadow_method_from_name(adv_shadow_method* out, const char* name)
{
    ADV_ASSERT(out && name);
    for (int m = 0; m < ADV_SHADOWS_METHOD_COUNT; m++)
        if (strcmp(name, method_names[m]) == 0) {
            *out = (adv_shadow_method)m;
            return true;
        }
    return false;
}

struct adv_shadows {
    adv_shadows_desc desc;
    adv_shadow_volumes volumes;       /* volume, volume-zfail; soft: the hard shadow per sample */
    adv_projection_shadow projection; /* projection */
    adv_soft_shadow soft;             /* soft */
    adv_shadow_map map;               /* map */
};

/* The desc's own fields: the method, and a receiver for projection. The map size, the light
 * samples and the plane are the techniques' (their inits apply the defaults and the limits,
 * each naming its field). */
static adv_result check_desc(const adv_shadows_desc* d)
{
    if ((unsigned)d->method >= ADV_SHADOWS_METHOD_COUNT) {
        adv_logf(ADV_LOG_ERROR, "adv_shadows_create: method %d is out of range", (int)d->method);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (d->method == ADV_SHADOWS_PROJECTION && !d->has_receiver) {
        adv_logf(ADV_LOG_ERROR, "adv_shadows_create: projection shadows need a receiver plane");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return ADV_OK;
}

static adv_result init_method(adv_shadows* s)
{
    const adv_shadows_desc* d = &s->desc;
    switch (d->method) {
    case ADV_SHADOWS_VOLUME:
    case ADV_SHADOWS_VOLUME_ZFAIL:
        return adv_shadow_volumes_init(
            &s->volumes, &(adv_shadow_volumes_desc){ .method = d->method == ADV_SHADOWS_VOLUME
                                                                   ? ADV_SHADOW_VOLUME_AUTO
                                                                   : ADV_SHADOW_VOLUME_ZFAIL });
    case ADV_SHADOWS_MAP:
        return adv_shadow_map_init(&s->map, &(adv_shadow_map_desc){ .size = d->map_size });
    case ADV_SHADOWS_PROJECTION: {
        adv_projection_shadow_desc pd = { 0 };
        memcpy(pd.plane, d->receiver, sizeof pd.plane);
        return adv_projection_shadow_init(&s->projection, &pd);
    }
    case ADV_SHADOWS_SOFT: {
        adv_result r = adv_shadow_volumes_init(&s->volumes, NULL);
        if (r != ADV_OK)
            return r;
        return adv_soft_shadow_init(
            &s->soft, &(adv_soft_shadow_desc){ .light = { .samples = d->light_samples },
                                               .hard = adv_shadow_volume_draw,
                                               .hard_technique = &s->volumes });
    }
    default: return ADV_OK;
    }
}

adv_result adv_shadows_create(adv_shadows** out, const adv_shadows_desc* desc)
{
    ADV_ASSERT(out && desc);
    *out = NULL;
    adv_shadows_desc d = *desc;
    adv_result r = check_desc(&d);
    if (r != ADV_OK)
        return r;
    adv_shadows* s = adv_calloc(NULL, 1, sizeof *s);
    if (!s)
        return ADV_ERR_OUT_OF_MEMORY;
    s->desc = d;
    r = init_method(s);
    if (r != ADV_OK) {
        adv_shadows_destroy(s);
        return r;
    }
    *out = s;
    return ADV_OK;
}

void adv_shadows_destroy(adv_shadows* s)
{
    if (!s)
        return;
    adv_shadow_map_deinit(&s->map);
    adv_soft_shadow_deinit(&s->soft);
    adv_shadow_volumes_deinit(&s->volumes);
    adv_free(NULL, s);
}

/* No shadows: every light's direct term everywhere it faces. */
static adv_result draw_unshadowed(adv_classic* classic, const adv_scene_gl* scene,
                                  const adv_scene_view* view, const adv_scene_light* lights,
                                  size_t light_count, adv_shadow_output output)
{
    return adv_scene_gl_draw(scene, classic,
                             &(adv_scene_pass){ .view = view,
                                                .lights = lights,
                                                .light_count = light_count,
                                                .lighting = ADV_SCENE_LIT,
                                                .output = output });
}

adv_result adv_shadows_draw(void* technique, adv_classic* classic, const adv_scene_gl* scene,
                            const adv_scene_view* view, const adv_scene_light* lights,
                            size_t light_count, adv_shadow_output output)
{
    adv_shadows* s = technique;
    ADV_ASSERT(s && classic && scene && view && lights && light_count >= 1);
    switch (s->desc.method) {
    case ADV_SHADOWS_NONE:
        return draw_unshadowed(classic, scene, view, lights, light_count, output);
    case ADV_SHADOWS_VOLUME:
    case ADV_SHADOWS_VOLUME_ZFAIL:
        return adv_shadow_volume_draw(&s->volumes, classic, scene, view, lights, light_count,
                                      output);
    case ADV_SHADOWS_PROJECTION:
        return adv_projection_shadow_draw(&s->projection, classic, scene, view, lights, light_count,
                                          output);
    case ADV_SHADOWS_MAP:
        return adv_shadow_map_draw(&s->map, classic, scene, view, lights, light_count, output);
    case ADV_SHADOWS_SOFT:
        return adv_soft_shadow_draw(&s->soft, classic, scene, view, lights, light_count, output);
    default: /* adv_shadows_create refused any other */
        ADV_ASSERT(!"adv_shadows_draw: method out of range");
        return ADV_ERR_INVALID_ARGUMENT;
    }
}
