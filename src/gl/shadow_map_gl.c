/* advgl_gl: shadow maps (course 9.4.3) -- the light pass into a 2D or cube depth texture and
 * the eye passes through the classic pipeline's shadow lookup (advgl/shadow_map_gl.h). */
#include "internal.h"

#include <advgl/shadow_map_gl.h>

#include <math.h>
#include <string.h>

enum { MIN_SIZE = 16 };

/* ---- parameters --------------------------------------------------------------------------- */

static adv_result resolve_desc(adv_shadow_map_desc* out, const adv_shadow_map_desc* in)
{
    const char* fn = "adv_shadow_map_desc";
    adv_shadow_map_desc d = in ? *in : (adv_shadow_map_desc){ 0 };
    if (d.size == 0)
        d.size = ADV_SHADOW_MAP_DEFAULT_SIZE;
    if (d.kernel == 0)
        d.kernel = 1;
    if (!d.custom_bias) {
        /* the slope term covers the kernel's reach: (N + 1) / 2 texels each way */
        d.bias_factor = ADV_SHADOW_MAP_BIAS_FACTOR * (float)(d.kernel + 1) / 2.0f;
        d.bias_units = ADV_SHADOW_MAP_BIAS_UNITS;
    }
    GLint max_size = adv__gl_int(GL_MAX_CUBE_MAP_TEXTURE_SIZE);
    if (d.size < MIN_SIZE || d.size > max_size) {
        adv_logf(ADV_LOG_ERROR, "%s: size %d: need %d .. %d (GL_MAX_CUBE_MAP_TEXTURE_SIZE)", fn,
                 d.size, MIN_SIZE, max_size);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (d.kernel < 1 || d.kernel > ADV_CLASSIC_SHADOW_MAX_KERNEL) {
        adv_logf(ADV_LOG_ERROR, "%s: kernel %d: need 0 .. %d taps per side", fn, d.kernel,
                 ADV_CLASSIC_SHADOW_MAX_KERNEL);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (!isfinite(d.bias_factor) || !isfinite(d.bias_units)) {
        adv_logf(ADV_LOG_ERROR, "%s: bias_factor %g, bias_units %g: need finite values", fn,
                 (double)d.bias_factor, (double)d.bias_units);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if ((unsigned)d.filter > ADV_SHADOW_FILTER_NEAREST ||
        (unsigned)d.format > ADV_SHADOW_DEPTH32F) {
        adv_logf(ADV_LOG_ERROR, "%s: filter %d, format %d: out of range", fn, (int)d.filter,
                 (int)d.format);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    *out = d;
    return ADV_OK;
}

/* ---- textures ----------------------------------------------------------------------------- */

static void depth_format(adv_shadow_depth_format f, GLenum* internal, GLenum* type)
{
    *internal = f == ADV_SHADOW_DEPTH32F ? GL_DEPTH_COMPONENT32F : GL_DEPTH_COMPONENT24;
    *type = f == ADV_SHADOW_DEPTH32F ? GL_FLOAT : GL_UNSIGNED_INT;
}

/* The comparison a sampler2DShadow / samplerCubeShadow reads (classic binds a sampler of
 * its own too; these make the texture right on its own), one level, linear. */
static void depth_parameters(GLenum target)
{
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(target, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, 0);
    glTexParameteri(target, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(target, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
}

static GLuint make_map(const adv_shadow_map_desc* d)
{
    GLenum internal, type;
    depth_format(d->format, &internal, &type);
    GLuint t = adv__gl_texture_2d(internal, GL_DEPTH_COMPONENT, type, GL_LINEAR, d->size, d->size);
    depth_parameters(GL_TEXTURE_2D);
    adv_gl_label(GL_TEXTURE, t, "shadow map");
    return t;
}

static GLuint make_cube(const adv_shadow_map_desc* d)
{
    GLenum internal, type;
    depth_format(d->format, &internal, &type);
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_CUBE_MAP, t);
    adv__gl_unpack saved; /* NULL is an offset into a bound unpack buffer: none while we make it */
    adv__gl_unpack_begin(&saved, NULL);
    for (int f = 0; f < 6; f++)
        glTexImage2D((GLenum)(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0, (GLint)internal, d->size,
                     d->size, 0, GL_DEPTH_COMPONENT, type, NULL);
    adv__gl_unpack_set(&saved);
    depth_parameters(GL_TEXTURE_CUBE_MAP);
    adv_gl_label(GL_TEXTURE, t, "shadow cube map");
    return t;
}

/* Attach level 0 of target (a 2D texture or a cube face) as the framebuffer's depth, with
 * no colour buffer; bound to GL_FRAMEBUFFER. */
static void attach(GLuint fbo, GLenum target, GLuint texture)
{
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, target, texture, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
}

static adv_result check_complete(const char* what)
{
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        adv_logf(ADV_LOG_ERROR, "shadow map: the %s framebuffer is incomplete (%s)", what,
                 adv_gl_enum_name(status));
        return ADV_ERR_GL;
    }
    return ADV_OK;
}

/* The framebuffer and the 2D map for desc into *sm (zeroed first); on failure nothing is
 * left. */
static adv_result make_objects(adv_shadow_map* sm, const adv_shadow_map_desc* d)
{
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_FRAMEBUFFERS | ADV__GL_TEXTURES | ADV__GL_UNITS(1));
    *sm = (adv_shadow_map){ .desc = *d };
    glGenFramebuffers(1, &sm->fbo);
    adv_gl_label(GL_FRAMEBUFFER, sm->fbo, "shadow map");
    sm->map = make_map(d);
    attach(sm->fbo, GL_TEXTURE_2D, sm->map);
    adv_result r = check_complete("2D");
    adv__gl_state_restore(&saved);
    if (r != ADV_OK)
        adv_shadow_map_deinit(sm);
    return r;
}

/* ---- init -------------------------------------------------------------------------------- */

adv_result adv_shadow_map_init(adv_shadow_map* sm, const adv_shadow_map_desc* desc)
{
    ADV_ASSERT(sm);
    *sm = (adv_shadow_map){ 0 };
    adv_shadow_map_desc d;
    adv_result r = resolve_desc(&d, desc);
    if (r != ADV_OK)
        return r;
    return make_objects(sm, &d);
}

adv_result adv_shadow_map_set_desc(adv_shadow_map* sm, const adv_shadow_map_desc* desc)
{
    ADV_ASSERT(sm && sm->fbo);
    adv_shadow_map_desc d;
    adv_result r = resolve_desc(&d, desc);
    if (r != ADV_OK)
        return r;
    if (d.size == sm->desc.size && d.format == sm->desc.format) {
        sm->desc = d; /* same textures: the bias and the kernel apply from the next draw */
        return ADV_OK;
    }
    adv_shadow_map fresh;
    r = make_objects(&fresh, &d);
    if (r != ADV_OK)
        return r;
    adv_shadow_map_deinit(sm);
    *sm = fresh;
    return ADV_OK;
}

void adv_shadow_map_deinit(adv_shadow_map* sm)
{
    if (!sm)
        return;
    if (sm->fbo)
        glDeleteFramebuffers(1, &sm->fbo);
    GLuint t[2] = { sm->map, sm->cube };
    for (int i = 0; i < 2; i++)
        if (t[i])
            glDeleteTextures(1, &t[i]);
    *sm = (adv_shadow_map){ 0 };
}

/* ---- the light pass ----------------------------------------------------------------------- */

/* Directional, a narrow enough spot (2D), or a point light (cube). */
static bool uses_cube(const adv_scene_light* l)
{
    if (l->position[3] == 0.0f)
        return false;
    return !(l->spot_cutoff > 0.0f && l->spot_cutoff <= ADV_SHADOW_MAX_SPOT_CUTOFF);
}

static adv_result fit_cameras(adv_shadow_map* sm, const adv_scene_light* l, const adv_box3* b)
{
    const float* p = l->position;
    if (p[3] == 0.0f)
        return adv_shadow_camera_directional(&sm->cameras[0], p, b);
    float pos[3] = { p[0] / p[3], p[1] / p[3], p[2] / p[3] };
    if (!uses_cube(l))
        return adv_shadow_camera_spot(&sm->cameras[0], pos, l->spot_direction, l->spot_cutoff, b);
    memcpy(sm->light_position, pos, sizeof pos);
    return adv_shadow_camera_cube(sm->cameras, pos, b);
}

/* The default bias's precision term, in units of the depth buffer's resolution (2^-24):
 * the eye pass rebuilds each point's position in the light's space from its eye-space
 * position, which carries the rounding of coordinates as large as the eye's distance D
 * (about D 2^-22 after a few operations), and the window depth moves by that times its
 * derivative along the light's view axis, at most f / ((f - n) n) in a perspective map
 * (at the near plane) and 1 / (f - n) in an orthographic one. */
static float precision_units(const adv_shadow_map* sm, const adv_scene_view* view,
                             const adv_box3* b)
{
    mat4 v, inv;
    memcpy(v, view->view, sizeof v);
    glm_mat4_inv(v, inv);
    float dmax = 0.0f;
    for (int i = 0; i < 8; i++) {
        float c[3] = { i & 1 ? b->max[0] : b->min[0], i & 2 ? b->max[1] : b->min[1],
                       i & 4 ? b->max[2] : b->min[2] };
        float d2 = 0.0f;
        for (int k = 0; k < 3; k++)
            d2 += (c[k] - inv[3][k]) * (c[k] - inv[3][k]);
        dmax = fmaxf(dmax, sqrtf(d2));
    }
    const adv_shadow_camera* cam = &sm->cameras[0];
    bool ortho = cam->proj[3][3] == 1.0f;
    float range = cam->zfar - cam->znear;
    float slope = ortho ? 1.0f / range : cam->zfar / (range * cam->znear);
    return 4.0f * dmax * slope;
}

/* Depth-only drawing with the light pass's offset into the bound framebuffer. */
static void light_pass_state(const adv_shadow_map* sm, float units)
{
    glViewport(0, 0, sm->desc.size, sm->desc.size);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_COLOR_LOGIC_OP);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_DEPTH_CLAMP);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDepthRange(0.0, 1.0);
    glClearDepth(1.0);
    adv__gl_pass_raster();
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(sm->desc.bias_factor, units);
}

static adv_result draw_depth(const adv_scene_gl* s, adv_classic* classic, const bool* select,
                             const adv_shadow_camera* cam)
{
    glClear(GL_DEPTH_BUFFER_BIT);
    adv_scene_view v;
    memcpy(v.view, cam->view, sizeof v.view);
    memcpy(v.proj, cam->proj, sizeof v.proj);
    static const float white[4] = { 1, 1, 1, 1 };
    adv_scene_pass pass = {
        .view = &v, .lighting = ADV_SCENE_UNLIT, .color = white, .select = select
    };
    return adv_scene_gl_draw(s, classic, &pass);
}

adv_result adv_shadow_map_render(adv_shadow_map* sm, adv_classic* classic,
                                 const adv_scene_gl* scene, const adv_scene_light* light,
                                 const adv_scene_view* view)
{
    ADV_ASSERT(sm && sm->fbo && classic && scene && light);
    adv_result r = fit_cameras(sm, light, &scene->bounds);
    if (r != ADV_OK)
        return r;
    sm->units = sm->desc.bias_units;
    if (!sm->desc.custom_bias && view)
        sm->units += precision_units(sm, view, &scene->bounds);
    bool cube = uses_cube(light);
    adv__gl_state saved; /* per light: not the 192 texture units, only what the passes use */
    adv__gl_state_save_only(&saved, ADV__GL_ALL | ADV__GL_UNITS(3));
    if (cube && !sm->cube) {
        glActiveTexture(GL_TEXTURE0); /* the cube is made on a unit that is restored */
        sm->cube = make_cube(&sm->desc);
    }
    light_pass_state(sm, sm->units);
    for (int f = 0; f < (cube ? 6 : 1) && r == ADV_OK; f++) {
        if (cube)
            attach(sm->fbo, (GLenum)(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), sm->cube);
        else
            attach(sm->fbo, GL_TEXTURE_2D, sm->map);
        r = check_complete(cube ? "cube face" : "2D");
        if (r == ADV_OK)
            r = draw_depth(scene, classic, scene->casters, &sm->cameras[f]);
    }
    adv__gl_state_restore(&saved);
    sm->target = r == ADV_OK ? (cube ? ADV_SHADOW_LOOKUP_CUBE : ADV_SHADOW_LOOKUP_2D)
                             : ADV_SHADOW_LOOKUP_NONE;
    return r;
}

/* ---- the eye passes ----------------------------------------------------------------------- */

void adv_shadow_map_lookup(adv_classic_state* st, const adv_shadow_map* sm,
                           const adv_scene_view* view, int light)
{
    ADV_ASSERT(st && sm && view && sm->target != ADV_SHADOW_LOOKUP_NONE);
    ADV_ASSERT(light >= 0 && light < ADV_CLASSIC_MAX_LIGHTS);
    adv_classic_shadow* sh = &st->shadow;
    mat4 to_map, eye;
    bool cube = sm->target == ADV_SHADOW_LOOKUP_CUBE;
    if (cube) {
        const float* p = sm->light_position;
        glm_translate_make(to_map, (vec3){ -p[0], -p[1], -p[2] });
    } else {
        adv_shadow_texture_matrix(to_map, &sm->cameras[0]);
    }
    memcpy(eye, view->view, sizeof eye);
    adv_classic_set_shadow_matrix(st, to_map, eye);
    sh->target = sm->target;
    sh->light = light;
    sh->texture = cube ? sm->cube : sm->map;
    sh->linear = sm->desc.filter == ADV_SHADOW_FILTER_LINEAR;
    sh->kernel = sm->desc.kernel;
    sh->texel = (cube ? 2.0f : 1.0f) / (float)sm->desc.size;
    sh->cube_near = cube ? sm->cameras[0].znear : 0.0f;
    sh->cube_far = cube ? sm->cameras[0].zfar : 0.0f;
}

/* Pass 1: what no shadow removes, depth written. */
static adv_result ambient_pass(const adv_scene_gl* s, adv_classic* c, const adv_scene_view* v,
                               const adv_scene_light* lights, size_t n, adv_shadow_output out)
{
    glDisable(GL_BLEND);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    adv_scene_pass pass = {
        .view = v, .lights = lights, .light_count = n, .lighting = ADV_SCENE_AMBIENT, .output = out
    };
    return adv_scene_gl_draw(s, c, &pass);
}

/* Pass 3: one light's direct term where its map says it arrives, added. */
static adv_result direct_pass(const adv_scene_gl* s, adv_classic* c, const adv_scene_view* v,
                              const adv_shadow_map* sm, const adv_scene_light* light,
                              adv_shadow_output out)
{
    adv_classic_state base;
    adv_classic_state_default(&base);
    base.eval = ADV_LIGHTING_PER_FRAGMENT; /* what a pass without base gets */
    adv_shadow_map_lookup(&base, sm, v, 0);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    /* Seamless filtering off: a 2x2 footprint straddling two faces would compare one
     * reference against depths of two different projections (acne along the seams); clamped
     * to its face, each tap compares in one projection, at most half a texel off. */
    glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    adv_scene_pass pass = { .view = v,
                            .lights = light,
                            .light_count = 1,
                            .lighting = ADV_SCENE_DIRECT,
                            .output = out,
                            .base = &base };
    return adv_scene_gl_draw(s, c, &pass);
}

adv_result adv_shadow_map_draw(void* technique, adv_classic* classic, const adv_scene_gl* scene,
                               const adv_scene_view* view, const adv_scene_light* lights,
                               size_t light_count, adv_shadow_output output)
{
    adv_shadow_map* sm = technique;
    ADV_ASSERT(sm && sm->fbo && classic && scene && view && (lights || light_count == 0));
    if (light_count == 0 || light_count > ADV_SCENE_MAX_LIGHTS) {
        adv_logf(ADV_LOG_ERROR, "adv_shadow_map_draw: %zu lights (need 1 to %d)", light_count,
                 ADV_SCENE_MAX_LIGHTS);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv__gl_state saved;
    adv__gl_state_save(&saved);
    /* the eye passes' own per-fragment state; the framebuffer and viewport are the caller's */
    adv__gl_pass_raster();
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_COLOR_LOGIC_OP);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    adv_result r = ambient_pass(scene, classic, view, lights, light_count, output);
    for (size_t i = 0; i < light_count && r == ADV_OK; i++) {
        r = adv_shadow_map_render(sm, classic, scene, &lights[i], view);
        if (r == ADV_OK)
            r = direct_pass(scene, classic, view, sm, &lights[i], output);
    }
    adv__gl_state_restore(&saved);
    return r;
}
