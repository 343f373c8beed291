/* advgl_gl: a scene drawn in passes by the chapter 9 techniques (advgl/scene_gl.h). */
#include "internal.h"

#include <advgl/scene_gl.h>
#include <advgl/shapes_gl.h>

#include <math.h>
#include <string.h>

static const float default_color[4] = { 0.8f, 0.8f, 0.8f, 1.0f };

void adv_scene_light_default(adv_scene_light* out, const float position[4])
{
    ADV_ASSERT(out && position);
    memset(out, 0, sizeof *out);
    memcpy(out->position, position, sizeof out->position);
    out->color[0] = out->color[1] = out->color[2] = 1.0f;
    out->spot_cutoff = 180.0f;
}

/* ---- objects ------------------------------------------------------------------------------ */

static bool finite_nonsingular(const float m[16])
{
    for (int i = 0; i < 16; i++)
        if (!isfinite(m[i]))
            return false;
    mat4 t;
    memcpy(t, m, sizeof t);
    float det = glm_mat4_det(t);
    return isfinite(det) && det != 0.0f;
}

static adv_result check_object(const adv_scene_object* o, size_t i)
{
    char label[64];
    snprintf(label, sizeof label, "adv_scene_gl_init: objects[%zu].mesh", i);
    if (!o->mesh) {
        adv_logf(ADV_LOG_ERROR, "%s is NULL", label);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (adv_mesh_validate(o->mesh, label) != ADV_OK)
        return ADV_ERR_INVALID_ARGUMENT;
    if (o->model && !finite_nonsingular(o->model)) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_scene_gl_init: objects[%zu].model is not finite and invertible", i);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    for (int k = 0; k < 4; k++)
        if (!(o->color[k] >= 0.0f && o->color[k] <= 1.0f)) {
            adv_logf(ADV_LOG_ERROR,
                     "adv_scene_gl_init: objects[%zu].color[%d] = %g is outside [0, 1]", i, k,
                     (double)o->color[k]);
            return ADV_ERR_INVALID_ARGUMENT;
        }
    for (int k = 0; k < 3; k++)
        if (!(o->specular[k] >= 0.0f && isfinite(o->specular[k]))) {
            adv_logf(ADV_LOG_ERROR, "adv_scene_gl_init: objects[%zu].specular[%d] = %g is not >= 0",
                     i, k, (double)o->specular[k]);
            return ADV_ERR_INVALID_ARGUMENT;
        }
    if (!(o->shininess >= 0.0f && o->shininess <= 128.0f)) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_scene_gl_init: objects[%zu].shininess = %g is outside [0, 128]", i,
                 (double)o->shininess);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return ADV_OK;
}

/* World bounds of object i: its object-space box's eight corners through the model. */
adv_box3 adv_scene_gl_object_bounds(const adv_scene_gl* s, size_t i)
{
    ADV_ASSERT(s && i < s->count);
    adv_box3 b = adv_box3_empty();
    const float* lo = s->mesh_bounds[i].min;
    const float* hi = s->mesh_bounds[i].max;
    const float* m = s->models[i];
    for (int c = 0; c < 8; c++) {
        float p[3] = { c & 1 ? hi[0] : lo[0], c & 2 ? hi[1] : lo[1], c & 4 ? hi[2] : lo[2] };
        for (int r = 0; r < 3; r++) {
            float w = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r];
            if (w < b.min[r])
                b.min[r] = w;
            if (w > b.max[r])
                b.max[r] = w;
        }
    }
    return b;
}

static void update_bounds(adv_scene_gl* s)
{
    s->bounds = adv_box3_empty();
    for (size_t i = 0; i < s->count; i++) {
        adv_box3 b = adv_scene_gl_object_bounds(s, i);
        s->bounds = adv_box3_union(&s->bounds, &b);
    }
}

/* Upload each distinct mesh once; upload_of[i] names object i's. */
static adv_result upload_meshes(adv_scene_gl* s)
{
    for (size_t i = 0; i < s->count; i++) {
        size_t j = 0;
        while (j < i && s->objects[j].mesh != s->objects[i].mesh)
            j++;
        if (j < i) {
            s->upload_of[i] = s->upload_of[j];
            continue;
        }
        adv_result r =
            adv_gl_mesh_init_from_mesh(&s->uploads[s->upload_count], s->objects[i].mesh, NULL);
        if (r != ADV_OK)
            return r;
        s->upload_of[i] = s->upload_count++;
    }
    return ADV_OK;
}

adv_result adv_scene_gl_init(adv_scene_gl* s, const adv_scene_object* objects, size_t count)
{
    ADV_ASSERT(s && (objects || count == 0));
    memset(s, 0, sizeof *s);
    if (count == 0) {
        adv_logf(ADV_LOG_ERROR, "adv_scene_gl_init: no objects");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    for (size_t i = 0; i < count; i++) {
        adv_result r = check_object(&objects[i], i);
        if (r != ADV_OK)
            return r;
    }
    s->objects = adv_calloc(NULL, count, sizeof *s->objects);
    s->models = adv_calloc(NULL, count, sizeof *s->models);
    s->uploads = adv_calloc(NULL, count, sizeof *s->uploads);
    s->upload_of = adv_calloc(NULL, count, sizeof *s->upload_of);
    s->mesh_bounds = adv_calloc(NULL, count, sizeof *s->mesh_bounds);
    s->casters = adv_calloc(NULL, count, sizeof *s->casters);
    if (!s->objects || !s->models || !s->uploads || !s->upload_of || !s->mesh_bounds ||
        !s->casters) {
        adv_scene_gl_deinit(s);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    s->count = count;
    for (size_t i = 0; i < count; i++) {
        s->objects[i] = objects[i];
        if (objects[i].model)
            memcpy(s->models[i], objects[i].model, sizeof s->models[i]);
        else
            glm_mat4_identity((vec4*)s->models[i]);
        s->objects[i].model = s->models[i];
        /* validated above: a mesh with faces, so its bounds exist */
        adv_mesh_bounds(objects[i].mesh, s->mesh_bounds[i].min, s->mesh_bounds[i].max);
        s->casters[i] = !objects[i].casts_no_shadow;
        bool zero = true;
        for (int k = 0; k < 4; k++)
            zero = zero && objects[i].color[k] == 0.0f;
        if (zero)
            memcpy(s->objects[i].color, default_color, sizeof default_color);
    }
    adv_result r = upload_meshes(s);
    if (r != ADV_OK) {
        adv_scene_gl_deinit(s);
        return r;
    }
    update_bounds(s);
    static const float gl_ambient[4] = { 0.2f, 0.2f, 0.2f, 1.0f };
    memcpy(s->ambient, gl_ambient, sizeof s->ambient);
    return ADV_OK;
}

void adv_scene_gl_set_ambient(adv_scene_gl* s, const float rgba[4])
{
    ADV_ASSERT(s && rgba);
    for (int k = 0; k < 4; k++)
        ADV_ASSERT(rgba[k] >= 0.0f && isfinite(rgba[k]));
    memcpy(s->ambient, rgba, sizeof s->ambient);
}

void adv_scene_gl_deinit(adv_scene_gl* s)
{
    if (!s)
        return;
    for (size_t i = 0; s->uploads && i < s->upload_count; i++)
        adv_gl_mesh_deinit(&s->uploads[i]);
    adv_free(NULL, s->uploads);
    adv_free(NULL, s->upload_of);
    adv_free(NULL, s->mesh_bounds);
    adv_free(NULL, s->casters);
    adv_free(NULL, s->models);
    adv_free(NULL, s->objects);
    memset(s, 0, sizeof *s);
}

void adv_scene_gl_set_model(adv_scene_gl* s, size_t i, const float model[16])
{
    ADV_ASSERT(s && i < s->count && model);
    memcpy(s->models[i], model, sizeof s->models[i]);
    update_bounds(s);
}

/* ---- passes ------------------------------------------------------------------------------- */

static void set_unlit(adv_classic_state* st, const float color[4])
{
    st->lighting = false;
    st->texture_target = ADV_TEXTURE_NONE;
    st->texture = 0;
    memcpy(st->color, color, 4 * sizeof(float));
}

/* Light i of the state from a scene light: its position and spot in eye space of view; the
 * ambient and direct parts as the pass wants them. */
static void set_light(adv_classic_state* st, int i, const adv_scene_light* l, mat4 view,
                      bool ambient, bool direct)
{
    adv_classic_light* cl = &st->lights[i];
    cl->enabled = true;
    for (int k = 0; k < 3; k++) {
        cl->ambient[k] = ambient ? l->ambient[k] : 0.0f;
        cl->diffuse[k] = direct ? l->color[k] : 0.0f;
        cl->specular[k] = direct ? l->color[k] : 0.0f;
    }
    cl->ambient[3] = cl->diffuse[3] = cl->specular[3] = 1.0f;
    adv_classic_set_light_position(st, i, l->position, view);
    cl->spot_cutoff = 180.0f;
    if (l->spot_cutoff > 0.0f && l->spot_cutoff < 180.0f) {
        adv_classic_set_spot_direction(st, i, l->spot_direction, view);
        cl->spot_cutoff = l->spot_cutoff;
        cl->spot_exponent = l->spot_exponent;
    }
}

static void set_material(adv_classic_state* st, const adv_scene_object* o, bool emission)
{
    adv_material m = adv_material_default();
    memcpy(m.ambient, o->color, sizeof m.ambient);
    memcpy(m.diffuse, o->color, sizeof m.diffuse);
    for (int k = 0; k < 3; k++)
        m.specular[k] = o->specular[k];
    m.shininess = o->shininess;
    if (!emission)
        memset(m.emission, 0, 3 * sizeof(float));
    adv_classic_set_material(st, 2, &m);
    memcpy(st->color, o->color, sizeof st->color);
    st->texture_target = o->texture ? ADV_TEXTURE_2D : ADV_TEXTURE_NONE;
    st->texture = o->texture;
    st->texenv = ADV_TEXENV_MODULATE;
}

/* VISIBILITY: AMBIENT black; DIRECT and LIT white where the light reaches the surface and
 * the surface faces it, black where it faces away or lies outside a spotlight's cone. The
 * step is the classic pipeline's own diffuse term with a light so bright that any n.L > 0
 * (about 1e-6 and more) clamps to 1: the same test of facing and of the cone as the shaded
 * picture, with no second copy of it. */
static void set_visibility(adv_classic_state* st, adv_scene_lighting lighting,
                           const adv_scene_pass* pass, mat4 view)
{
    static const float black[4] = { 0, 0, 0, 1 };
    if (lighting == ADV_SCENE_AMBIENT || pass->light_count == 0) {
        set_unlit(st, black);
        return;
    }
    st->lighting = true;
    st->texture_target = ADV_TEXTURE_NONE;
    st->texture = 0;
    adv_material m = adv_material_default();
    for (int k = 0; k < 3; k++)
        m.ambient[k] = 0, m.diffuse[k] = 1, m.specular[k] = 0, m.emission[k] = 0;
    adv_classic_set_material(st, 2, &m);
    memset(st->light_model_ambient, 0, 3 * sizeof(float));
    size_t n = lighting == ADV_SCENE_DIRECT ? 1 : pass->light_count;
    for (size_t k = 0; k < n; k++) {
        adv_scene_light l = pass->lights[k];
        l.color[0] = l.color[1] = l.color[2] = 1e6f;
        set_light(st, (int)k, &l, view, false, true);
    }
}

void adv_scene_gl_object_state(adv_classic_state* st, const adv_scene_gl* s, size_t i,
                               const adv_scene_pass* pass)
{
    ADV_ASSERT(st && s && i < s->count && pass && pass->view);
    if (pass->base) {
        *st = *pass->base;
    } else {
        adv_classic_state_default(st);
        st->eval = ADV_LIGHTING_PER_FRAGMENT;
    }
    mat4 view, model;
    memcpy(view, pass->view->view, sizeof view);
    memcpy(model, s->models[i], sizeof model);
    glm_mat4_mul(view, model, st->modelview);
    memcpy(st->projection, pass->view->proj, sizeof st->projection);
    for (int k = 0; k < ADV_CLASSIC_MAX_LIGHTS; k++)
        st->lights[k].enabled = false;

    const adv_scene_object* o = &s->objects[i];
    adv_scene_lighting lighting = pass->lighting;
    if (pass->output == ADV_SHADOW_VISIBILITY && lighting != ADV_SCENE_UNLIT) {
        set_visibility(st, lighting, pass, view);
        return;
    }
    if (lighting == ADV_SCENE_UNLIT) {
        if (pass->color) {
            set_unlit(st, pass->color);
        } else {
            set_material(st, o, true);
            st->lighting = false;
        }
        return;
    }
    bool ambient = lighting != ADV_SCENE_DIRECT, direct = lighting != ADV_SCENE_AMBIENT;
    st->lighting = true;
    set_material(st, o, ambient);
    const float* lma = pass->light_model_ambient ? pass->light_model_ambient : s->ambient;
    memcpy(st->light_model_ambient, lma, 4 * sizeof(float));
    if (!ambient)
        memset(st->light_model_ambient, 0, 3 * sizeof(float));
    size_t n = lighting == ADV_SCENE_DIRECT ? 1 : pass->light_count;
    for (size_t k = 0; k < n; k++)
        set_light(st, (int)k, &pass->lights[k], view, ambient, direct);
}

adv_result adv_scene_gl_draw(const adv_scene_gl* s, adv_classic* classic,
                             const adv_scene_pass* pass)
{
    ADV_ASSERT(s && classic && pass && pass->view);
    bool lit = pass->lighting != ADV_SCENE_UNLIT && pass->output != ADV_SHADOW_VISIBILITY;
    if (pass->light_count > ADV_SCENE_MAX_LIGHTS || (lit && pass->light_count == 0) ||
        (pass->light_count > 0 && !pass->lights)) {
        adv_logf(ADV_LOG_ERROR, "adv_scene_gl_draw: %zu lights (a lit pass needs 1 to %d)",
                 pass->light_count, ADV_SCENE_MAX_LIGHTS);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_classic_state st;
    for (size_t i = 0; i < s->count; i++) {
        if (pass->select && !pass->select[i])
            continue;
        adv_scene_gl_object_state(&st, s, i, pass);
        adv_result r = adv_classic_draw(classic, &st, &s->uploads[s->upload_of[i]]);
        if (r != ADV_OK)
            return r;
    }
    return ADV_OK;
}
