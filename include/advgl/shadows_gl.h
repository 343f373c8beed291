/*
 * advgl/shadows_gl.h -- every shadow technique of course 9.4 behind one switch: what
 * `advgl render --shadows`, the `shadows` demo and the benchmark use to draw a scene with the
 * method a user picks.
 *
 * Layer: advgl_gl.
 *
 *   none          the scene lit, no shadows
 *   projection    9.4.1 planar projection shadows on one receiver plane (advgl/projection_shadow_gl.h)
 *   volume        9.4.2 stencil shadow volumes, depth-pass (z-pass)   (advgl/shadow_volume_gl.h)
 *   volume-zfail  9.4.2 stencil shadow volumes, depth-fail (Carmack's reverse), capped
 *   map           9.4.3 shadow maps with percentage-closer filtering  (advgl/shadow_map_gl.h)
 *   soft          9.4.4 an area light sampled and accumulated          (advgl/soft_shadow_gl.h)
 *
 * adv_shadows_draw has the form adv_shadow_draw_fn (advgl/scene_gl.h) and its contract.
 */
#ifndef ADVGL_SHADOWS_GL_H
#define ADVGL_SHADOWS_GL_H

#include <advgl/scene_gl.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum adv_shadow_method {
    ADV_SHADOWS_NONE = 0,
    ADV_SHADOWS_PROJECTION,
    ADV_SHADOWS_VOLUME,
    ADV_SHADOWS_VOLUME_ZFAIL,
    ADV_SHADOWS_MAP,
    ADV_SHADOWS_SOFT,
    ADV_SHADOWS_METHOD_COUNT
} adv_shadow_method;

/* "none", "projection", "volume", "volume-zfail", "map", "soft" (NULL out of range). */
const char* adv_shadow_method_name(adv_shadow_method m);
/* The method called name; false when there is none. */
bool adv_shadow_method_from_name(adv_shadow_method* out, const char* name);

typedef struct adv_shadows_desc {
    adv_shadow_method method;
    int map_size;      /* map: the depth map's width and height; default (0)
                          ADV_SHADOW_MAP_DEFAULT_SIZE */
    int light_samples; /* soft: samples of the area light; default (0) 16 */
    bool has_receiver; /* projection: required */
    float receiver[4]; /* projection: the plane a x + b y + c z + d = 0 shadows fall on */
} adv_shadows_desc;

typedef struct adv_shadows adv_shadows;

/*
 * Make the technique of desc->method. ADV_ERR_INVALID_ARGUMENT (logged, naming the field)
 * for a method out of range or projection without a receiver; the technique's own errors
 * (adv_shadow_map_init: a map size outside 16 .. GL_MAX_CUBE_MAP_TEXTURE_SIZE;
 * adv_soft_shadow_init: light samples outside 0 .. ADV_AREA_LIGHT_MAX_SAMPLES;
 * adv_projection_shadow_init: a zero plane normal). On failure *out is NULL.
 * Changes, and restores: what the techniques' inits change. Leaves: nothing.
 */
adv_result adv_shadows_create(adv_shadows** out, const adv_shadows_desc* desc);
void adv_shadows_destroy(adv_shadows* s);

/* Draw with the method chosen: the form and contract of adv_shadow_draw_fn; technique is an
 * adv_shadows. */
adv_result adv_shadows_draw(void* technique, adv_classic* classic, const adv_scene_gl* scene,
                            const adv_scene_view* view, const adv_scene_light* lights,
                            size_t light_count, adv_shadow_output output);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_SHADOWS_GL_H */
