/* advgl_gl: soft shadows by accumulating a hard technique over samples of an area light
 * (advgl/soft_shadow_gl.h, 9.4.4; the shadow textures of 9.4.5 are soft_shadow_gl_texture.c). */
#include "internal.h"

#include <advgl/soft_shadow_gl.h>

#include <math.h>
#include <string.h>

#define DEFAULT_SAMPLES 16

size_t adv_soft_shadow_lights(adv_scene_light* dst, size_t capacity, const adv_scene_light* light,
                              const adv_scene_gl* scene, const adv_soft_light_desc* desc)
{
    ADV_ASSERT(light && scene && desc && (dst || capacity == 0));
    ADV_ASSERT(desc->samples >= 0 && desc->samples <= ADV_AREA_LIGHT_MAX_SAMPLES);
    ADV_ASSERT(desc->shape == ADV_AREA_LIGHT_DISC || desc->shape == ADV_AREA_LIGHT_SQUARE);
    bool area = light->position[3] != 0.0f && light->radius > 0.0f;
    size_t n = area ? (size_t)(desc->samples ? desc->samples : DEFAULT_SAMPLES) : 1;
    if (capacity < n)
        return n;
    if (!area) {
        dst[0] = *light;
        return 1;
    }
    adv_area_light al = { .radius = light->radius, .shape = desc->shape };
    for (int k = 0; k < 3; k++) {
        al.center[k] = light->position[k] / light->position[3];
        al.tangent[k] = desc->tangent[k];
        al.normal[k] = desc->normal[k];
    }
    if (al.normal[0] == 0.0f && al.normal[1] == 0.0f && al.normal[2] == 0.0f) {
        const adv_box3* b = &scene->bounds; /* facing the centre of the scene */
        double len2 = 0.0;
        for (int k = 0; k < 3; k++) {
            al.normal[k] = 0.5f * (b->min[k] + b->max[k]) - al.center[k];
            len2 += (double)al.normal[k] * al.normal[k];
        }
        if (!(len2 > 1e-12) || adv_box3_is_empty(b))
            al.normal[0] = 0.0f, al.normal[1] = -1.0f, al.normal[2] = 0.0f;
    }
    adv_light_point points[ADV_AREA_LIGHT_MAX_SAMPLES];
    adv_area_light_points(points, n, &al, n);
    for (size_t i = 0; i < n; i++) {
        dst[i] = *light;
        memcpy(dst[i].position, points[i].position, sizeof dst[i].position);
        dst[i].radius = 0.0f;
    }
    return n;
}

/* ---- 9.4.4 -------------------------------------------------------------------------------- */

adv_result adv_soft_shadow_init(adv_soft_shadow* s, const adv_soft_shadow_desc* desc)
{
    ADV_ASSERT(s && desc);
    memset(s, 0, sizeof *s);
    if (desc->light.samples < 0 || desc->light.samples > ADV_AREA_LIGHT_MAX_SAMPLES) {
        adv_logf(ADV_LOG_ERROR, "adv_soft_shadow_init: desc.light.samples %d is outside 0 .. %d",
                 desc->light.samples, ADV_AREA_LIGHT_MAX_SAMPLES);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if ((unsigned)desc->light.shape > ADV_AREA_LIGHT_SQUARE) {
        adv_logf(ADV_LOG_ERROR, "adv_soft_shadow_init: desc.light.shape %d is not a shape",
                 (int)desc->light.shape);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    s->desc = *desc;
    if (s->desc.light.samples == 0)
        s->desc.light.samples = DEFAULT_SAMPLES;
    if (!desc->hard) {
        adv_result r = adv_projection_shadow_init(&s->projection, &desc->projection);
        if (r != ADV_OK) {
            memset(s, 0, sizeof *s);
            return r;
        }
        s->desc.hard = adv_projection_shadow_draw;
        s->desc.hard_technique = &s->projection;
    }
    return ADV_OK;
}

void adv_soft_shadow_deinit(adv_soft_shadow* s)
{
    if (!s)
        return;
    adv_accum_deinit(&s->accum);
    adv_target_deinit(&s->frame);
    memset(s, 0, sizeof *s);
}

/* The caller's framebuffer: which it is, the viewport, and the box every pass is held to
 * (the viewport within the caller's scissor box when its test is on). */
typedef struct caller_fb {
    GLint fbo, viewport[4], box[4];
    GLint draw_buffer, read_buffer; /* its draw buffer 0; its read buffer, to give back */
} caller_fb;

static bool caller_box(caller_fb* c)
{
    c->fbo = adv__gl_int(GL_DRAW_FRAMEBUFFER_BINDING);
    glGetIntegerv(GL_VIEWPORT, c->viewport);
    adv__gl_clip_box(c->box);
    c->draw_buffer = adv__gl_int(GL_DRAW_BUFFER0);
    return c->box[2] > 0 && c->box[3] > 0;
}

static void hold_to_box(const caller_fb* c)
{
    glEnable(GL_SCISSOR_TEST);
    glScissor(c->box[0], c->box[1], c->box[2], c->box[3]);
}

/* Every light's samples: light k's at all[k * n .. + counts[k]). */
typedef struct light_samples {
    adv_scene_light* all;
    size_t counts[ADV_SCENE_MAX_LIGHTS], n; /* n: the most any light has */
} light_samples;

static adv_result light_samples_init(light_samples* ls, const adv_scene_light* lights,
                                     size_t light_count, const adv_scene_gl* scene,
                                     const adv_soft_light_desc* desc)
{
    memset(ls, 0, sizeof *ls);
    ls->n = 1;
    for (size_t k = 0; k < light_count; k++) {
        ls->counts[k] = adv_soft_shadow_lights(NULL, 0, &lights[k], scene, desc);
        ls->n = ls->counts[k] > ls->n ? ls->counts[k] : ls->n;
    }
    ls->all = adv_calloc(NULL, light_count * ls->n, sizeof *ls->all);
    if (!ls->all)
        return ADV_ERR_OUT_OF_MEMORY;
    for (size_t k = 0; k < light_count; k++)
        adv_soft_shadow_lights(ls->all + k * ls->n, ls->n, &lights[k], scene, desc);
    return ADV_OK;
}

/* Sample i of every light into out (each light's own sample i; a point light is itself). */
static void sample_lights(adv_scene_light* out, const light_samples* ls, size_t light_count,
                          size_t i)
{
    for (size_t k = 0; k < light_count; k++)
        out[k] = ls->all[k * ls->n + i % ls->counts[k]];
}

/* One sample: the caller's picture copied in, depth and stencil cleared, the hard technique
 * drawn, the frame added to the average. */
static adv_result draw_sample(adv_soft_shadow* s, const caller_fb* c, adv_classic* classic,
                              const adv_scene_gl* scene, const adv_scene_view* view,
                              const adv_scene_light* lights, size_t light_count,
                              adv_shadow_output output, size_t i, size_t n)
{
    const GLint* b = c->box;
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s->frame.fbo);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, (GLuint)c->fbo);
    glViewport(c->viewport[0], c->viewport[1], c->viewport[2], c->viewport[3]);
    hold_to_box(c);
    adv__gl_pass_raster();
    glDisable(GL_FRAMEBUFFER_SRGB);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    if (c->draw_buffer != GL_NONE)
        glBlitFramebuffer(b[0], b[1], b[0] + b[2], b[1] + b[3], b[0], b[1], b[0] + b[2],
                          b[1] + b[3], GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glDepthMask(GL_TRUE);
    glStencilMask(0xFFu);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    adv_result r =
        s->desc.hard(s->desc.hard_technique, classic, scene, view, lights, light_count, output);
    if (r == ADV_OK)
        r = adv_accum_add_pass(&s->accum, s->frame.color_tex, (int)i, (int)n);
    return r;
}

/* The scene's depth into the caller's depth buffer, colour untouched. */
static adv_result depth_pass(const caller_fb* c, adv_classic* classic, const adv_scene_gl* scene,
                             const adv_scene_view* view)
{
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, (GLuint)c->fbo);
    glViewport(c->viewport[0], c->viewport[1], c->viewport[2], c->viewport[3]);
    adv__gl_pass_raster();
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    return adv_scene_gl_draw(scene, classic,
                             &(adv_scene_pass){ .view = view, .lighting = ADV_SCENE_UNLIT });
}

adv_result adv_soft_shadow_draw(void* technique, adv_classic* classic, const adv_scene_gl* scene,
                                const adv_scene_view* view, const adv_scene_light* lights,
                                size_t light_count, adv_shadow_output output)
{
    adv_soft_shadow* s = technique;
    ADV_ASSERT(s && s->desc.hard && classic && scene && view && (lights || light_count == 0));
    if (light_count == 0 || light_count > ADV_SCENE_MAX_LIGHTS) {
        adv_logf(ADV_LOG_ERROR, "adv_soft_shadow_draw: %zu lights (1 to %d)", light_count,
                 ADV_SCENE_MAX_LIGHTS);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    light_samples ls;
    adv_result r = light_samples_init(&ls, lights, light_count, scene, &s->desc.light);
    if (r != ADV_OK)
        return r;
    size_t n = ls.n;
    if (n == 1) { /* no area light: the hard shadow itself */
        adv_free(NULL, ls.all);
        return s->desc.hard(s->desc.hard_technique, classic, scene, view, lights, light_count,
                            output);
    }
    caller_fb c;
    if (!caller_box(&c)) {
        adv_free(NULL, ls.all);
        return ADV_OK; /* nothing of the viewport is inside the scissor box */
    }
    /* the buffers reach the viewport's far corner; they only grow, so panels share them */
    int w = c.viewport[0] + c.viewport[2], h = c.viewport[1] + c.viewport[3];
    r = adv_accum_fit(&s->accum, &s->frame, w > s->accum.width ? w : s->accum.width,
                      h > s->accum.height ? h : s->accum.height);
    if (r != ADV_OK) {
        adv_free(NULL, ls.all);
        return r;
    }
    adv__gl_state saved;
    adv__gl_state_save(&saved);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, (GLuint)c.fbo); /* read its draw buffer 0 */
    c.read_buffer = adv__gl_int(GL_READ_BUFFER);
    if (c.draw_buffer != GL_NONE)
        glReadBuffer((GLenum)c.draw_buffer);
    adv_scene_light at[ADV_SCENE_MAX_LIGHTS];
    for (size_t i = 0; i < n && r == ADV_OK; i++) {
        sample_lights(at, &ls, light_count, i);
        r = draw_sample(s, &c, classic, scene, view, at, light_count, output, i, n);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, (GLuint)c.fbo);
    glReadBuffer((GLenum)c.read_buffer);
    adv__gl_state_restore(&saved);
    if (r == ADV_OK) { /* the average, under the caller's colour mask, in the box only */
        hold_to_box(&c);
        r = adv_accum_return(&s->accum, (GLuint)c.fbo, 1.0f);
    }
    if (r == ADV_OK)
        r = depth_pass(&c, classic, scene, view);
    adv__gl_state_restore(&saved);
    adv_free(NULL, ls.all);
    return r;
}
