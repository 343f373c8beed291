/* solid_texture: 3D textures (course 5.16, advgl/solid_texture.h and solid_texture_gl.h).
 * Four panels:
 *   - a wooden beam carved from a block of solid wood: rings on its end, long streaks of
 *     grain on its sides, continuous around every edge;
 *   - a marble sphere carved from a block of marble;
 *   - the beam cut in two by a slanted plane and pulled apart: the cut faces show the inside
 *     of the same block, the rings running on from the outside;
 *   - a function of three variables: a point light's intensity 1 / (1 + kq d^2), sampled into
 *     a 17^3 table, looked up per fragment on a floor and a sphere (the light's falloff is a
 *     texture lookup, not a computation).
 * Every texel is chosen by the object's own position (object-linear texgen on s, t and r). */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/shapes_gl.h>
#include <advgl/solid_texture_gl.h>
#include <advgl/solids.h>
#include <advgl/text.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

enum { P_RINGS, P_CUT, P_NEAREST, P_SIZE, P_COUNT };

static const adv_param params[P_COUNT] = {
    [P_RINGS] = { "rings", "growth rings per unit of the block", ADV_PARAM_FLOAT, 11, 2, 30, 1,
                  NULL },
    [P_CUT] = { "cut", "the slant of the cut through the beam, degrees", ADV_PARAM_FLOAT, 35, 0,
                60, 5, NULL },
    [P_NEAREST] = { "nearest", "GL_NEAREST: show the 3D texels", ADV_PARAM_BOOL, 0, 0, 1, 1,
                    NULL },
    [P_SIZE] = { "size", "texels per edge of the wood and marble blocks", ADV_PARAM_INT, 48, 16,
                 56, 8, NULL },
};

/* The beam: 0.7 x 0.5 x 1.8, its grain along z; carved from the block [-1, 1]^3. */
static const adv_box3 beam_box = { { -0.35f, -0.25f, -0.9f }, { 0.35f, 0.25f, 0.9f } };
static const float block_min[3] = { -1, -1, -1 }, block_max[3] = { 1, 1, 1 };

/* The table's light and domain (the floor at y = -0.6 and the sphere above it). */
static adv_point_light lamp = { .position = { 0.3, -0.25, 0.2 }, .constant = 1, .quadratic = 4 };
static const adv_table3_desc table = { .size = { 17, 17, 17 },
                                       .min = { -1.2, -0.7, -1.2 },
                                       .max = { 1.2, 1.0, 1.2 } };

static struct state {
    adv_classic classic;
    adv_classic_state st;
    adv_gl_mesh beam, halves[2], sphere, floor;
    adv_texture wood, marble, light;
    adv_text text;
    float wood_rings; /* what s.wood was made with */
    float cut_built;
    bool have_halves;
} s;

static adv_result upload(adv_gl_mesh* dst, adv_mesh* m)
{
    adv_result r = adv_gl_mesh_init_from_mesh(dst, m, NULL);
    adv_mesh_deinit(m);
    return r;
}

static adv_result init(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_result r = adv_classic_init(&s.classic);
    adv_classic_state_default(&s.st);
    s.st.lights[0].enabled = true;
    adv_mesh m = { 0 };
    if (r == ADV_OK)
        r = adv_solid_halfspace(&m, &beam_box, (float[4]){ 0, 0, 1, 10 }, NULL); /* all of it */
    if (r == ADV_OK)
        r = upload(&s.beam, &m);
    if (r == ADV_OK)
        r = adv_solid_sphere(&m, 64, 32, NULL);
    if (r == ADV_OK)
        r = upload(&s.sphere, &m);
    if (r == ADV_OK)
        r = adv_gl_mesh_init_square(&s.floor, 1);
    if (r == ADV_OK)
        r = adv_table3_texture_init(&s.light, adv_point_light_intensity, &lamp, &table, NULL);
    if (r == ADV_OK)
        r = adv_text_init(&s.text);
    return r;
}

/* The wood and marble blocks, each made again only when a parameter it depends on changed;
 * the filter is switched on the textures as they are. */
static adv_result make_textures(const adv_demo_ctx* ctx)
{
    const float rings = adv_demo_param_float(ctx, P_RINGS);
    const uint32_t size = (uint32_t)adv_demo_param_int(ctx, P_SIZE);
    adv_result r = ADV_OK;
    if (!s.wood.id || rings != s.wood_rings || size != s.wood.width) {
        adv_texture_deinit(&s.wood);
        r = adv_solid_texture_init(&s.wood,
                                   &(adv_solid_desc){ .material = ADV_SOLID_WOOD,
                                                      .size = size,
                                                      .rings = rings,
                                                      .pith_x = 0.38,
                                                      .pith_y = 0.2 },
                                   NULL);
        s.wood_rings = rings;
    }
    if (r == ADV_OK && (!s.marble.id || size != s.marble.width)) {
        adv_texture_deinit(&s.marble);
        r = adv_solid_texture_init(
            &s.marble, &(adv_solid_desc){ .material = ADV_SOLID_MARBLE, .size = size }, NULL);
    }
    if (r != ADV_OK)
        return r;
    const GLenum f = adv_demo_param_bool(ctx, P_NEAREST) ? GL_NEAREST : GL_LINEAR;
    adv_texture_filter_set(&s.wood, (adv_texture_filter){ f, f });
    adv_texture_filter_set(&s.marble, (adv_texture_filter){ f, f });
    return ADV_OK;
}

/* The beam's two halves either side of a plane through its centre, slanted by `cut` from
 * the beam's cross-section. */
static adv_result make_halves(const adv_demo_ctx* ctx)
{
    const float cut = adv_demo_param_float(ctx, P_CUT);
    if (s.have_halves && cut == s.cut_built)
        return ADV_OK;
    adv_gl_mesh_deinit(&s.halves[0]);
    adv_gl_mesh_deinit(&s.halves[1]);
    s.have_halves = false;
    const float a = glm_rad(cut);
    adv_result r = ADV_OK;
    for (int i = 0; i < 2 && r == ADV_OK; i++) {
        const float sg = i ? -1.0f : 1.0f;
        adv_mesh m = { 0 };
        r = adv_solid_halfspace(&m, &beam_box,
                                (float[4]){ sg * sinf(a), 0, sg * cosf(a), 0 }, NULL);
        if (r == ADV_OK)
            r = upload(&s.halves[i], &m);
    }
    if (r == ADV_OK) {
        s.cut_built = cut;
        s.have_halves = true;
    }
    return r;
}

/* ---- drawing ------------------------------------------------------------------------------- */

static void setup_view(const adv_panel* p, float yaw, float pitch, float distance, mat4 view)
{
    glm_perspective(glm_rad(32.0f), p->aspect, 0.1f, 20.0f, s.st.projection);
    glm_translate_make(view, (vec3){ 0, 0, -distance });
    glm_rotate_x(view, glm_rad(pitch), view);
    glm_rotate_y(view, glm_rad(yaw), view);
    adv_classic_set_light_position(&s.st, 0, (float[4]){ 0.4f, 0.9f, 0.7f, 0 }, view);
    glClearColor(0.18f, 0.19f, 0.22f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
}

/* `mesh` carved from `tex` (object coordinates in the block [-1, 1]^3), lit, placed by
 * `model` (which moves the piece, not the material). */
static void draw_carved(const adv_gl_mesh* mesh, const adv_texture* tex, mat4 view, mat4 model,
                        float shininess)
{
    adv_classic_state st = s.st;
    st.lighting = true;
    st.front = adv_material_default();
    for (int i = 0; i < 3; i++)
        st.front.diffuse[i] = 1.0f, st.front.ambient[i] = 0.35f, st.front.specular[i] = 0.25f;
    st.front.shininess = shininess;
    st.texenv = ADV_TEXENV_MODULATE;
    adv_solid_carve(&st, tex->id, block_min, block_max);
    glm_mat4_mul(view, model, st.modelview);
    adv_classic_draw(&s.classic, &st, mesh);
}

static void panel_wood(const adv_panel* p)
{
    mat4 view, model = GLM_MAT4_IDENTITY_INIT;
    setup_view(p, -35, 28, 3.6f, view);
    draw_carved(&s.beam, &s.wood, view, model, 20);
}

static void panel_marble(const adv_panel* p)
{
    mat4 view, model;
    setup_view(p, 20, 20, 3.4f, view);
    glm_scale_make(model, (vec3){ 0.72f, 0.72f, 0.72f });
    draw_carved(&s.sphere, &s.marble, view, model, 60);
}

static void panel_cut(const adv_demo_ctx* ctx, const adv_panel* p)
{
    mat4 view;
    setup_view(p, -22, 24, 4.6f, view);
    /* the front half (+z) slides forward and to the right, out of the way of the back
     * half's cut face */
    static const float offset[2][3] = { { 0.7f, -0.02f, 0.55f }, { -0.35f, 0.2f, -0.35f } };
    (void)ctx;
    for (int i = 0; i < 2; i++) {
        mat4 model;
        glm_translate_make(model, (vec3){ offset[i][0], offset[i][1], offset[i][2] });
        draw_carved(&s.halves[i], &s.wood, view, model, 20);
    }
}

/* Texgen reads object coordinates; the table lives in world coordinates. An object placed
 * by `model` gets the planes P * model, so its fragments look up their world position. */
static void table_planes_for(adv_classic_state* st, mat4 model)
{
    float planes[3][4];
    adv_table3_texgen_planes(&table, planes);
    for (int a = 0; a < 3; a++)
        for (int c = 0; c < 4; c++) {
            float v = 0;
            for (int k = 0; k < 4; k++)
                v += planes[a][k] * model[c][k];
            st->texgen_object_plane[a][c] = v;
        }
}

/* The floor and a sphere coloured by the table: colour = the table's value at the fragment's
 * position, times a base colour (MODULATE with lighting off). */
static void panel_table(const adv_panel* p)
{
    mat4 view, model;
    setup_view(p, 15, 30, 3.9f, view);
    adv_classic_state st = s.st;
    st.lighting = false;
    st.color[0] = 1.0f, st.color[1] = 0.85f, st.color[2] = 0.6f;
    st.texenv = ADV_TEXENV_MODULATE;
    adv_table3_carve(&st, s.light.id, &table);
    glm_translate_make(model, (vec3){ 0, -0.6f, 0 }); /* the floor, 2.4 wide */
    glm_rotate_x(model, glm_rad(-90.0f), model);
    glm_scale(model, (vec3){ 1.2f, 1.2f, 1 });
    table_planes_for(&st, model);
    glm_mat4_mul(view, model, st.modelview);
    adv_classic_draw(&s.classic, &st, &s.floor);
    glm_translate_make(model, (vec3){ (float)lamp.position[0] - 0.55f, -0.3f,
                                      (float)lamp.position[2] - 0.35f }); /* radius 0.3 */
    glm_scale_uni(model, 0.3f);
    table_planes_for(&st, model);
    glm_mat4_mul(view, model, st.modelview);
    adv_classic_draw(&s.classic, &st, &s.sphere);
    /* the lamp itself: a small white ball */
    adv_classic_state bulb = s.st;
    bulb.lighting = false;
    bulb.texture_target = ADV_TEXTURE_NONE;
    glm_translate_make(model, (vec3){ (float)lamp.position[0], (float)lamp.position[1],
                                      (float)lamp.position[2] });
    glm_scale_uni(model, 0.05f);
    glm_mat4_mul(view, model, bulb.modelview);
    adv_classic_draw(&s.classic, &bulb, &s.sphere);
}

static void frame(adv_demo_ctx* ctx)
{
    glBindFramebuffer(GL_FRAMEBUFFER, ctx->fbo);
    glViewport(0, 0, ctx->width, ctx->height);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (make_textures(ctx) != ADV_OK || make_halves(ctx) != ADV_OK)
        return; /* logged */
    adv_panel p = adv_demo_panel(ctx, 0, 0, 2, 2, 4);
    panel_wood(&p);
    adv_text_draw(&s.text, 6, 4, "wood, carved", NULL);
    p = adv_demo_panel(ctx, 1, 0, 2, 2, 4);
    panel_marble(&p);
    adv_text_draw(&s.text, 6, 4, "marble, carved", NULL);
    p = adv_demo_panel(ctx, 0, 1, 2, 2, 4);
    panel_cut(ctx, &p);
    adv_text_draw(&s.text, 6, 4, "cut: rings run on\nthrough the cut", NULL);
    p = adv_demo_panel(ctx, 1, 1, 2, 2, 4);
    panel_table(&p);
    adv_text_draw(&s.text, 6, 4, "light from a\n17^3 table", NULL);
    glDisable(GL_DEPTH_TEST);
    adv_demo_panels_end(ctx);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_text_deinit(&s.text);
    adv_texture_deinit(&s.light);
    adv_texture_deinit(&s.marble);
    adv_texture_deinit(&s.wood);
    adv_gl_mesh_deinit(&s.floor);
    adv_gl_mesh_deinit(&s.sphere);
    adv_gl_mesh_deinit(&s.halves[1]);
    adv_gl_mesh_deinit(&s.halves[0]);
    adv_gl_mesh_deinit(&s.beam);
    adv_classic_deinit(&s.classic);
    s = (struct state){ 0 };
}

const adv_demo adv_demo_solid_texture = {
    .name = "solid_texture",
    .section = "5.16",
    .title = "3D Textures",
    .summary = "wood and marble carved from 3D textures, a cut showing the inside; a light "
               "from a 3D table",
    .params = params,
    .param_count = P_COUNT,
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
