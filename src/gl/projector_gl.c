/* advgl_gl: the slide projector and spotlight (course 5.13, 8.1.3) -- the projector's depth
 * map through shadow_map_gl and its light added through the classic pipeline's eye-linear
 * texgen, a clip plane and the shadow lookup (advgl/projector_gl.h). */
#include "internal.h"

#include <advgl/projector_gl.h>

#include <math.h>
#include <string.h>

enum { CLIP_PLANE = ADV_CLASSIC_MAX_CLIP_PLANES - 1 }; /* the last: the caller's come first */

adv_result adv_projector_gl_init(adv_projector_gl* p, const adv_projector_gl_desc* desc)
{
    ADV_ASSERT(p);
    *p = (adv_projector_gl){ 0 };
    adv_result r = adv_shadow_map_init(&p->depth, &(adv_shadow_map_desc){
                                                      .size = desc ? desc->map_size : 0 });
    if (r != ADV_OK)
        return r;
    glGenSamplers(1, &p->sampler);
    static const float border[4] = { 0, 0, 0, 0 };
    glSamplerParameteri(p->sampler, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glSamplerParameteri(p->sampler, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    glSamplerParameteri(p->sampler, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glSamplerParameteri(p->sampler, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameterfv(p->sampler, GL_TEXTURE_BORDER_COLOR, border);
    adv_gl_label(GL_SAMPLER, p->sampler, "projector slide");
    return ADV_OK;
}

void adv_projector_gl_deinit(adv_projector_gl* p)
{
    if (!p)
        return;
    adv_shadow_map_deinit(&p->depth);
    if (p->sampler)
        glDeleteSamplers(1, &p->sampler);
    *p = (adv_projector_gl){ 0 };
}

static bool nonnegative3(const float v[3])
{
    for (int k = 0; k < 3; k++)
        if (!isfinite(v[k]) || v[k] < 0.0f)
            return false;
    return true;
}

static bool zero3(const float v[3])
{
    return v[0] == 0.0f && v[1] == 0.0f && v[2] == 0.0f;
}

/* Step 2's light for shadow_map_gl: a spot at the centre around the frustum's cone (a point
 * light, a cube map, when the cone is 90 degrees or wider). */
static adv_scene_light occlusion_light(const adv_projector* pr)
{
    adv_scene_light l;
    adv_scene_light_default(&l, (const float[4]){ pr->position[0], pr->position[1],
                                                  pr->position[2], 1.0f });
    float half = adv_projector_cone(pr, l.spot_direction);
    l.spot_cutoff = half < 90.0f ? half : 180.0f;
    return l;
}

/* The base state of step 3: texgen T, the clip plane q > 0, the depth map's lookup. */
static void projector_state(adv_classic_state* st, const adv_projector_gl* p,
                            const adv_scene_view* view, const adv_projector_pass* pass)
{
    adv_classic_state_default(st);
    st->eval = ADV_LIGHTING_PER_FRAGMENT;
    mat4 t, v;
    adv_projector_texture_matrix(t, pass->projector);
    memcpy(v, view->view, sizeof v);
    for (int k = 0; k < 4; k++) { /* row k of B P_p V_p, world space; GL applies V_cam^-1 */
        st->texgen[k] = ADV_TEXGEN_EYE_LINEAR;
        adv_classic_set_eye_plane(st, k, (const float[4]){ t[0][k], t[1][k], t[2][k], t[3][k] },
                                  v);
    }
    if (!pass->back_projection) { /* -z_p >= 1e-6 near: in front of the projector's plane */
        const vec4* pv = pass->projector->camera.view;
        float plane[4] = { -pv[0][2], -pv[1][2], -pv[2][2],
                           -pv[3][2] - 1e-6f * pass->projector->camera.znear };
        adv_classic_set_clip_plane(st, CLIP_PLANE, plane, v);
    }
    if (!pass->leak)
        adv_shadow_map_lookup(st, &p->depth, view, 0);
}

adv_result adv_projector_gl_draw(adv_projector_gl* p, adv_classic* classic,
                                 const adv_scene_gl* scene, const adv_scene_view* view,
                                 const adv_projector_pass* pass)
{
    ADV_ASSERT(p && p->sampler && classic && scene && view && pass && pass->projector);
    if (!pass->slide || !glIsTexture(pass->slide) || !nonnegative3(pass->color) ||
        !nonnegative3(pass->attenuation)) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_projector_pass: slide %u, color (%g, %g, %g), attenuation (%g, %g, %g): "
                 "need a texture and finite, non-negative numbers",
                 pass->slide, (double)pass->color[0], (double)pass->color[1],
                 (double)pass->color[2], (double)pass->attenuation[0],
                 (double)pass->attenuation[1], (double)pass->attenuation[2]);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    const adv_projector* pr = pass->projector;
    adv_result r = ADV_OK;
    if (!pass->leak) { /* step 2 */
        adv_scene_light l = occlusion_light(pr);
        r = adv_shadow_map_render(&p->depth, classic, scene, &l, view);
        if (r != ADV_OK)
            return r;
    }

    /* step 3: the light, added over the scene's depth */
    adv_classic_state base;
    projector_state(&base, p, view, pass);
    adv_scene_light light;
    adv_scene_light_default(&light, (const float[4]){ pr->position[0], pr->position[1],
                                                      pr->position[2], 1.0f });
    if (!zero3(pass->color))
        memcpy(light.color, pass->color, sizeof light.color);
    float white[4] = { light.color[0], light.color[1], light.color[2], 1.0f };
    bool lit = pass->lighting == ADV_PROJECTOR_LIT;
    adv_scene_pass sp = { .view = view,
                          .lights = &light,
                          .light_count = 1,
                          .lighting = lit ? ADV_SCENE_DIRECT : ADV_SCENE_UNLIT,
                          .color = lit ? NULL : white,
                          .base = &base };

    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_ALL | ADV__GL_UNITS(4));
    adv__gl_pass_raster();
    glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS); /* a cube depth map compares per face */
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_COLOR_LOGIC_OP);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE);
    glBindSampler(0, p->sampler); /* unit 0: the slide, clamped to a black border */
    for (size_t i = 0; i < scene->count && r == ADV_OK; i++) {
        if (pass->select && !pass->select[i])
            continue;
        adv_classic_state st;
        adv_scene_gl_object_state(&st, scene, i, &sp);
        st.texture_target = ADV_TEXTURE_2D;
        st.texture = pass->slide;
        st.texture_base = ADV_TEXTURE_BASE_RGBA;
        st.texenv = ADV_TEXENV_MODULATE;
        if (lit && !zero3(pass->attenuation)) {
            st.lights[0].constant_attenuation = pass->attenuation[0];
            st.lights[0].linear_attenuation = pass->attenuation[1];
            st.lights[0].quadratic_attenuation = pass->attenuation[2];
        }
        r = adv_classic_draw(classic, &st, &scene->uploads[scene->upload_of[i]]);
    }
    adv__gl_state_restore(&saved);
    return r;
}
