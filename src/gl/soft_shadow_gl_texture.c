/* advgl_gl: Heckbert-Herf soft-shadow textures (advgl/soft_shadow_gl.h, 9.4.5). */
#include "internal.h"

#include <advgl/soft_shadow_gl.h>

#include <math.h>
#include <string.h>

#define DEFAULT_SIZE 256
#define MAX_SIZE     4096

static adv_result invalid(const char* fn, const char* field, long value, const char* need)
{
    adv_logf(ADV_LOG_ERROR, "%s: desc.%s %ld: %s", fn, field, value, need);
    return ADV_ERR_INVALID_ARGUMENT;
}

adv_result adv_shadow_texture_init(adv_shadow_texture* t, const adv_shadow_texture_desc* desc)
{
    ADV_ASSERT(t && desc);
    memset(t, 0, sizeof *t);
    static const char fn[] = "adv_shadow_texture_init";
    if (desc->size < 0 || desc->size > MAX_SIZE)
        return invalid(fn, "size", desc->size, "need 1 .. 4096 (0: 256)");
    if (desc->light.samples < 0 || desc->light.samples > ADV_AREA_LIGHT_MAX_SAMPLES)
        return invalid(fn, "light.samples", desc->light.samples, "need 0 .. 1024");
    if ((unsigned)desc->light.shape > ADV_AREA_LIGHT_SQUARE)
        return invalid(fn, "light.shape", (long)desc->light.shape, "not a shape");
    if ((unsigned)desc->mode > ADV_SHADOW_TEXTURE_OCCLUSION)
        return invalid(fn, "mode", (long)desc->mode, "not an adv_shadow_texture_mode");
    t->desc = *desc;
    if (t->desc.size == 0)
        t->desc.size = DEFAULT_SIZE;
    int n = t->desc.size;
    adv_result r = adv_target_init(&t->texture, &(adv_target_desc){ .width = n,
                                                                    .height = n,
                                                                    .color = ADV_COLOR_RGBA16F,
                                                                    .depth = ADV_DEPTH_NONE });
    if (r == ADV_OK)
        r = adv_target_init(&t->frame,
                            &(adv_target_desc){ .width = n, .height = n, .depth = ADV_DEPTH_NONE });
    if (r == ADV_OK)
        r = adv_accum_init(&t->accum, &(adv_accum_desc){ .width = n, .height = n });
    if (r != ADV_OK)
        adv_shadow_texture_deinit(t);
    return r;
}

void adv_shadow_texture_deinit(adv_shadow_texture* t)
{
    if (!t)
        return;
    adv_accum_deinit(&t->accum);
    adv_target_deinit(&t->frame);
    adv_target_deinit(&t->texture);
    adv_free(NULL, t->models);
    memset(t, 0, sizeof *t);
}

/* ---- the quad ----------------------------------------------------------------------------- */

/* u x v of the quad, in double: its plane's normal. */
static void quad_normal(const adv_shadow_quad* q, double n[3])
{
    n[0] = (double)q->u[1] * q->v[2] - (double)q->u[2] * q->v[1];
    n[1] = (double)q->u[2] * q->v[0] - (double)q->u[0] * q->v[2];
    n[2] = (double)q->u[0] * q->v[1] - (double)q->u[1] * q->v[0];
}

static bool degenerate(const adv_shadow_quad* q)
{
    double c[3];
    quad_normal(q, c);
    return !(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] > 0.0);
}

/* The receiver's world bounds as a quad: flat along one axis, the other two its sides. */
static adv_result fit_quad(adv_shadow_quad* q, const adv_scene_gl* scene, size_t i)
{
    const adv_mesh* m = scene->objects[i].mesh;
    const float* model = scene->models[i];
    adv_box3 b = adv_box3_empty();
    for (size_t v = 0; v < m->vertex_count; v++) {
        const float* p = m->positions + 3 * v;
        for (int r = 0; r < 3; r++) {
            float w = model[r] * p[0] + model[4 + r] * p[1] + model[8 + r] * p[2] + model[12 + r];
            b.min[r] = w < b.min[r] ? w : b.min[r];
            b.max[r] = w > b.max[r] ? w : b.max[r];
        }
    }
    double diag = 0.0;
    int flat = -1;
    for (int k = 0; k < 3; k++)
        diag += (double)(b.max[k] - b.min[k]) * (b.max[k] - b.min[k]);
    for (int k = 0; k < 3 && flat < 0; k++)
        if (b.max[k] - b.min[k] <= 1e-5 * sqrt(diag))
            flat = k;
    if (flat < 0 || !(diag > 0.0)) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_shadow_texture_update: receiver %zu is not flat along an "
                 "axis: give desc.quad",
                 i);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    int a = (flat + 1) % 3, c = (flat + 2) % 3; /* u x v along +flat */
    memset(q, 0, sizeof *q);
    for (int k = 0; k < 3; k++)
        q->origin[k] = b.min[k];
    q->origin[flat] = 0.5f * (b.min[flat] + b.max[flat]);
    q->u[a] = b.max[a] - b.min[a];
    q->v[c] = b.max[c] - b.min[c];
    return ADV_OK;
}

/* ---- computing the texture ---------------------------------------------------------------- */

/* The receiver's direct light from one light sample, seen through the quad's projection. */
static adv_result draw_receiver(const adv_shadow_texture* t, adv_classic* classic,
                                const adv_scene_gl* scene, const adv_scene_view* view,
                                const adv_scene_light* sample)
{
    size_t i = t->desc.receiver;
    adv_classic_state st;
    adv_scene_gl_object_state(
        &st, scene, i,
        &(adv_scene_pass){
            .view = view, .lights = sample, .light_count = 1, .lighting = ADV_SCENE_DIRECT });
    memset(st.front.specular, 0, 3 * sizeof(float)); /* diffuse only: view independent */
    memset(st.back.specular, 0, 3 * sizeof(float));
    return adv_classic_draw(classic, &st, &scene->uploads[scene->upload_of[i]]);
}

/* The occluders' height above the quad's plane along a directional light (its extent). */
static float directional_extent(const adv_scene_gl* scene, const float plane[4], const float l[4])
{
    double len = sqrt((double)l[0] * l[0] + (double)l[1] * l[1] + (double)l[2] * l[2]);
    double c = (plane[0] * l[0] + plane[1] * l[1] + plane[2] * l[2]) / len, top = 0.0;
    const adv_box3* b = &scene->bounds;
    for (int corner = 0; corner < 8; corner++) {
        double p[3] = { corner & 1 ? b->max[0] : b->min[0], corner & 2 ? b->max[1] : b->min[1],
                        corner & 4 ? b->max[2] : b->min[2] };
        double h = plane[0] * p[0] + plane[1] * p[1] + plane[2] * p[2] + plane[3];
        top = fmax(top, h / c);
    }
    return (float)fmax(top * 1.01, 1e-3);
}

static adv_result remember(adv_shadow_texture* t, const adv_scene_gl* scene,
                           const adv_scene_light* light)
{
    if (t->model_count != scene->count) {
        adv_free(NULL, t->models);
        t->model_count = 0;
        t->models = adv_calloc(NULL, scene->count, sizeof *t->models);
        if (!t->models)
            return ADV_ERR_OUT_OF_MEMORY;
        t->model_count = scene->count;
    }
    memcpy(t->models, scene->models, scene->count * sizeof *t->models);
    t->scene = scene;
    t->light = *light;
    t->updates++;
    return ADV_OK;
}

static adv_result accumulate(adv_shadow_texture* t, adv_classic* classic, const adv_scene_gl* scene,
                             const adv_scene_light* samples, size_t n, const float plane[4],
                             bool* occluders)
{
    adv_classic_state base; /* eye space is world space here: clip to the light's side */
    adv_classic_state_default(&base);
    base.eval = ADV_LIGHTING_PER_FRAGMENT;
    mat4 identity = GLM_MAT4_IDENTITY_INIT;
    adv_classic_set_clip_plane(&base, 0, plane, identity);
    float extent = samples[0].position[3] == 0.0f
                       ? directional_extent(scene, plane, samples[0].position)
                       : 0.0f;
    adv_result r = ADV_OK;
    for (size_t i = 0; i < n && r == ADV_OK; i++) {
        adv_scene_view v;
        glm_mat4_identity(v.view);
        r = adv_shadow_quad_matrix((float*)v.proj, &t->quad, samples[i].position, extent);
        if (r != ADV_OK)
            break;
        adv_target_bind(&t->frame);
        glClearColor(0, 0, 0, 1); /* no receiver there: no radiance, nothing occluded */
        glClear(GL_COLOR_BUFFER_BIT);
        r = draw_receiver(t, classic, scene, &v, &samples[i]);
        static const float occluder[4] = { 0, 0, 0, 0 }; /* black, visibility 0 */
        if (r == ADV_OK)
            r = adv_scene_gl_draw(scene, classic,
                                  &(adv_scene_pass){ .view = &v,
                                                     .lighting = ADV_SCENE_UNLIT,
                                                     .color = occluder,
                                                     .select = occluders,
                                                     .base = &base });
        if (r == ADV_OK)
            r = adv_accum_add_pass(&t->accum, t->frame.color_tex, (int)i, (int)n);
    }
    return r;
}

adv_result adv_shadow_texture_update(adv_shadow_texture* t, adv_classic* classic,
                                     const adv_scene_gl* scene, const adv_scene_light* light)
{
    ADV_ASSERT(t && t->texture.fbo && classic && scene && light);
    static const char fn[] = "adv_shadow_texture_update";
    size_t receiver = t->desc.receiver;
    if (receiver >= scene->count) {
        adv_logf(ADV_LOG_ERROR, "%s: desc.receiver %zu: the scene has %zu objects", fn, receiver,
                 scene->count);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    t->quad = t->desc.quad;
    adv_result r = degenerate(&t->quad) ? fit_quad(&t->quad, scene, receiver) : ADV_OK;
    if (r != ADV_OK)
        return r;
    float plane[4], oriented[4];
    const adv_shadow_quad* q = &t->quad;
    double n[3];
    quad_normal(q, n);
    for (int k = 0; k < 3; k++)
        plane[k] = (float)n[k];
    plane[3] = (float)-(n[0] * q->origin[0] + n[1] * q->origin[1] + n[2] * q->origin[2]);
    if (!adv_projection_shadow_plane(oriented, plane, light->position)) {
        adv_logf(ADV_LOG_ERROR, "%s: the light is on the receiver's plane", fn);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    size_t count = adv_soft_shadow_lights(NULL, 0, light, scene, &t->desc.light);
    adv_scene_light* samples = adv_calloc(NULL, count, sizeof *samples);
    bool* occluders = adv_calloc(NULL, scene->count, sizeof *occluders);
    if (!samples || !occluders) {
        adv_free(NULL, samples);
        adv_free(NULL, occluders);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    adv_soft_shadow_lights(samples, count, light, scene, &t->desc.light);
    for (size_t i = 0; i < scene->count; i++)
        occluders[i] = i != receiver && !scene->objects[i].casts_no_shadow;

    adv__gl_state saved;
    adv__gl_state_save(&saved);
    adv__gl_pass_raster();
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST); /* painter's order: the receiver, then the occluders over it */
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_COLOR_LOGIC_OP);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    r = accumulate(t, classic, scene, samples, count, oriented, occluders);
    if (r == ADV_OK)
        r = adv_accum_return(&t->accum, t->texture.fbo, 1.0f);
    adv__gl_state_restore(&saved);
    adv_free(NULL, occluders);
    adv_free(NULL, samples);
    return r == ADV_OK ? remember(t, scene, light) : r;
}

/* ---- drawing with it ---------------------------------------------------------------------- */

static bool stale(const adv_shadow_texture* t, const adv_scene_gl* scene,
                  const adv_scene_light* light)
{
    return t->updates == 0 || t->scene != scene || t->model_count != scene->count ||
           memcmp(&t->light, light, sizeof *light) != 0 ||
           memcmp(t->models, scene->models, scene->count * sizeof *t->models) != 0;
}

/* The classic state of the receiver textured by the shadow texture: (s, t) by eye-linear
 * texgen from the quad's planes; `base` the texture base it stands for, env the environment. */
static void textured_state(adv_classic_state* st, const adv_shadow_texture* t,
                           const adv_scene_gl* scene, const adv_scene_view* view,
                           adv_texture_base base, adv_texenv_mode env)
{
    adv_scene_gl_object_state(st, scene, t->desc.receiver,
                              &(adv_scene_pass){ .view = view, .lighting = ADV_SCENE_UNLIT });
    st->texture_target = ADV_TEXTURE_2D;
    st->texture = t->texture.color_tex;
    st->texture_base = base;
    st->texenv = env;
    float sp[4], tp[4];
    adv_shadow_quad_planes(sp, tp, &t->quad);
    mat4 v;
    glm_mat4_copy((vec4*)view->view, v);
    st->texgen[0] = st->texgen[1] = ADV_TEXGEN_EYE_LINEAR;
    adv_classic_set_eye_plane(st, 0, sp, v);
    adv_classic_set_eye_plane(st, 1, tp, v);
}

static adv_result draw_receiver_state(const adv_shadow_texture* t, adv_classic* classic,
                                      const adv_scene_gl* scene, const adv_classic_state* st)
{
    return adv_classic_draw(classic, st, &scene->uploads[scene->upload_of[t->desc.receiver]]);
}

/* Bits of alpha in the bound draw framebuffer's draw buffer 0. */
static int destination_alpha_bits(void)
{
    GLint db = adv__gl_int(GL_DRAW_BUFFER0), bits = 0;
    if (db == GL_NONE)
        return 0;
    GLenum attachment = (GLenum)db;
    if (adv__gl_int(GL_DRAW_FRAMEBUFFER_BINDING) == 0 && (db == GL_BACK || db == GL_FRONT))
        attachment = db == GL_BACK ? GL_BACK_LEFT : GL_FRONT_LEFT;
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment,
                                          GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE, &bits);
    return bits;
}

/* The receiver's light 0, under blending ONE, ONE over its ambient: the texture's radiance, or
 * its own direct light times the texture's visibility, or (VISIBILITY output) the visibility.
 * The direct light times the visibility goes through the destination alpha, so the
 * receiver keeps its own texture: alpha = visibility (alpha writes only), the direct pass
 * added as DST_ALPHA, ONE, then the ambient pass's alpha put back. Without destination alpha
 * the visibility modulates the direct light in the texture unit, which the receiver's own
 * texture then cannot use. */
static adv_result draw_textured(const adv_shadow_texture* t, adv_classic* classic,
                                const adv_scene_gl* scene, const adv_scene_view* view,
                                const adv_scene_light* light, adv_shadow_output output)
{
    adv_classic_state st;
    glBindTexture(GL_TEXTURE_2D, t->texture.color_tex); /* unit 0, saved by the caller */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_R, GL_RED);
    if (output == ADV_SHADOW_SHADED && t->desc.mode == ADV_SHADOW_TEXTURE_RADIANCE) {
        textured_state(&st, t, scene, view, ADV_TEXTURE_BASE_RGB, ADV_TEXENV_REPLACE);
        return draw_receiver_state(t, classic, scene, &st);
    }
    adv_scene_pass direct = { .view = view,
                              .lights = light,
                              .light_count = 1,
                              .lighting = ADV_SCENE_DIRECT,
                              .output = output };
    if (output == ADV_SHADOW_SHADED && destination_alpha_bits() >= 8) {
        textured_state(&st, t, scene, view, ADV_TEXTURE_BASE_RGBA, ADV_TEXENV_REPLACE);
        glDisable(GL_BLEND);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
        adv_result r = draw_receiver_state(t, classic, scene, &st); /* alpha = visibility */
        glEnable(GL_BLEND);
        glBlendFunc(GL_DST_ALPHA, GL_ONE);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
        adv_scene_gl_object_state(&st, scene, t->desc.receiver, &direct);
        if (r == ADV_OK)
            r = draw_receiver_state(t, classic, scene, &st); /* + direct * visibility */
        glDisable(GL_BLEND);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
        direct.lighting = ADV_SCENE_AMBIENT;
        adv_scene_gl_object_state(&st, scene, t->desc.receiver, &direct);
        if (r == ADV_OK)
            r = draw_receiver_state(t, classic, scene, &st); /* the ambient pass's alpha */
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE);
        return r;
    }
    /* the visibility (alpha) read as luminance: replacing (VISIBILITY) or modulating the
     * direct light (OCCLUSION without destination alpha) */
    bool shaded = output == ADV_SHADOW_SHADED;
    if (shaded) {
        adv_scene_gl_object_state(&st, scene, t->desc.receiver, &direct);
        adv_classic_state tex;
        textured_state(&tex, t, scene, view, ADV_TEXTURE_BASE_LUMINANCE, ADV_TEXENV_MODULATE);
        st.texture_target = tex.texture_target, st.texture = tex.texture;
        st.texture_base = tex.texture_base, st.texenv = tex.texenv;
        memcpy(st.texgen, tex.texgen, sizeof st.texgen);
        memcpy(st.texgen_eye_plane, tex.texgen_eye_plane, sizeof st.texgen_eye_plane);
    } else {
        textured_state(&st, t, scene, view, ADV_TEXTURE_BASE_LUMINANCE, ADV_TEXENV_REPLACE);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_R, GL_ALPHA);
    adv_result r = draw_receiver_state(t, classic, scene, &st);
    glBindTexture(GL_TEXTURE_2D, t->texture.color_tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_R, GL_RED);
    return r;
}

adv_result adv_shadow_texture_draw(void* technique, adv_classic* classic, const adv_scene_gl* scene,
                                   const adv_scene_view* view, const adv_scene_light* lights,
                                   size_t light_count, adv_shadow_output output)
{
    adv_shadow_texture* t = technique;
    ADV_ASSERT(t && classic && scene && view && (lights || light_count == 0));
    if (light_count == 0 || light_count > ADV_SCENE_MAX_LIGHTS) {
        adv_logf(ADV_LOG_ERROR, "adv_shadow_texture_draw: %zu lights (1 to %d)", light_count,
                 ADV_SCENE_MAX_LIGHTS);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_result r = ADV_OK;
    if (stale(t, scene, &lights[0]))
        r = adv_shadow_texture_update(t, classic, scene, &lights[0]);
    if (r != ADV_OK)
        return r;
    bool* others = adv_calloc(NULL, scene->count, sizeof *others);
    if (!others)
        return ADV_ERR_OUT_OF_MEMORY;
    for (size_t i = 0; i < scene->count; i++)
        others[i] = i != t->desc.receiver;
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_DEPTH | ADV__GL_STENCIL | ADV__GL_BLEND |
                                        ADV__GL_RASTER | ADV__GL_TEXTURES | ADV__GL_UNITS(1));
    adv__gl_pass_raster();
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_COLOR_LOGIC_OP);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    adv_scene_pass p = { .view = view,
                         .lights = lights,
                         .light_count = light_count,
                         .lighting = ADV_SCENE_AMBIENT,
                         .output = output };
    r = adv_scene_gl_draw(scene, classic, &p); /* everything's ambient, and the depth */
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE);
    for (size_t k = 0; k < light_count && r == ADV_OK; k++) {
        p.lighting = ADV_SCENE_DIRECT;
        p.lights = &lights[k];
        p.light_count = 1;
        p.select = k == 0 ? others : NULL; /* the receiver's light 0 is the texture */
        r = adv_scene_gl_draw(scene, classic, &p);
    }
    if (r == ADV_OK)
        r = draw_textured(t, classic, scene, view, &lights[0], output);
    adv__gl_state_restore(&saved);
    adv_free(NULL, others);
    return r;
}
