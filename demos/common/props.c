/* Scene props shared by demos (see props.h). */
#include "props.h"

#include <advgl/materials.h>
#include <advgl/pattern.h>
#include <advgl/shapes_gl.h>

void demo_draw_props(adv_classic* c, adv_classic_state* st, const demo_prop* props, size_t count,
                     const adv_gl_mesh* sphere, const adv_gl_mesh* torus, mat4 view,
                     demo_prop_look look)
{
    st->lighting = true;
    st->texture_target = ADV_TEXTURE_NONE;
    for (size_t i = 0; i < count; i++) {
        const demo_prop* p = &props[i];
        mat4 model;
        glm_translate_make(model, (vec3){ p->position[0], p->position[1], p->position[2] });
        glm_rotate_x(model, glm_rad(p->tilt_degrees), model);
        glm_mat4_mul(view, model, st->modelview);
        adv_material m = adv_material_default();
        for (int k = 0; k < 3; k++)
            m.diffuse[k] = p->diffuse[k], m.specular[k] = look.specular;
        m.shininess = look.shininess;
        adv_classic_set_material(st, 2, &m);
        adv_classic_draw(c, st, p->torus ? torus : sphere);
    }
}

void demo_draw_floor(adv_classic* c, adv_classic_state* st, const adv_gl_mesh* floor,
                     GLuint checker, mat4 view, const float centre[3], float scale)
{
    st->lighting = false;
    st->texture_target = ADV_TEXTURE_2D;
    st->texture = checker;
    mat4 model;
    glm_translate_make(model, (vec3){ centre[0], centre[1], centre[2] });
    glm_rotate_x(model, glm_rad(-90.0f), model);
    glm_scale(model, (vec3){ scale, scale, 1 });
    glm_mat4_mul(view, model, st->modelview);
    adv_classic_draw(c, st, floor);
}

adv_result demo_prop_meshes_init(demo_prop_meshes* m, const char* checker_label)
{
    *m = (demo_prop_meshes){ 0 };
    adv_result r = adv_gl_mesh_init_sphere(&m->sphere, &(adv_sphere_desc){ .radius = 0.45f });
    if (r == ADV_OK)
        r = adv_gl_mesh_init_torus(
            &m->torus, &(adv_torus_desc){ .major_radius = 0.38f, .minor_radius = 0.14f });
    if (r == ADV_OK)
        r = adv_gl_mesh_init_square(&m->floor, 4.0f);
    adv_image img = { 0 };
    if (r == ADV_OK)
        r = adv_pattern_checker(&img, 64, 64, 8, (float[4]){ 0.85f, 0.85f, 0.82f, 1 },
                                (float[4]){ 0.25f, 0.25f, 0.28f, 1 });
    if (r == ADV_OK)
        r = adv_texture_init(&m->checker, &img,
                             &(adv_texture_desc){ .mipmaps = true, .label = checker_label });
    adv_image_deinit(&img);
    if (r != ADV_OK)
        demo_prop_meshes_deinit(m);
    return r;
}

void demo_prop_meshes_deinit(demo_prop_meshes* m)
{
    adv_texture_deinit(&m->checker);
    adv_gl_mesh_deinit(&m->floor);
    adv_gl_mesh_deinit(&m->torus);
    adv_gl_mesh_deinit(&m->sphere);
}

/* ---- the mirror demos' environment --------------------------------------------------------- */

const demo_prop demo_mirror_ring[DEMO_MIRROR_RING] = {
    { false, { 1.9f, 0.45f, 0.0f }, 0, { 0.9f, 0.3f, 0.25f } },
    { true, { 1.35f, 0.5f, 1.35f }, 60, { 0.95f, 0.78f, 0.25f } },
    { false, { 0.0f, 0.7f, 1.9f }, 0, { 0.3f, 0.8f, 0.4f } },
    { true, { -1.35f, 0.5f, 1.35f }, 90, { 0.3f, 0.55f, 0.95f } },
    { false, { -1.9f, 0.45f, 0.0f }, 0, { 0.7f, 0.4f, 0.9f } },
    { true, { -1.35f, 0.5f, -1.35f }, 30, { 0.95f, 0.95f, 0.9f } },
    { false, { 0.0f, 1.3f, -2.0f }, 0, { 0.95f, 0.55f, 0.15f } },
    { true, { 1.35f, 0.5f, -1.35f }, 70, { 0.2f, 0.75f, 0.8f } },
};

void demo_mirror_state_init(adv_classic_state* st)
{
    adv_classic_state_default(st);
    st->lights[0].enabled = true;
    st->lights[1].enabled = true;
    for (int k = 0; k < 3; k++)
        st->lights[1].diffuse[k] = 0.45f;
}

void demo_draw_mirror_scene(adv_classic* c, adv_classic_state* st, const demo_prop_meshes* m,
                            const demo_prop* ring, size_t count, mat4 view, mat4 proj)
{
    glEnable(GL_DEPTH_TEST);
    glm_mat4_copy(proj, st->projection);
    glm_mat4_identity(st->texture_matrix);
    adv_classic_set_light_position(st, 0, (float[4]){ 0.5f, 1.0f, 0.6f, 0 }, view);
    adv_classic_set_light_position(st, 1, (float[4]){ -0.4f, 0.5f, -0.8f, 0 }, view);
    demo_draw_props(c, st, ring, count, &m->sphere, &m->torus, view,
                    (demo_prop_look){ .specular = 0.5f, .shininess = 40 });
    demo_draw_floor(c, st, &m->floor, m->checker.id, view, (const float[3]){ 0, 0, 0 }, 8);
    glDisable(GL_DEPTH_TEST);
}
