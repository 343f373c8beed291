/* decal_offset: coplanar drawing (course 4.3.1). Top row, decaling a yellow star onto a grey
 * tile that a red ball partly hides, by the methods of advgl/decal.h: plainly with GL_LESS
 * (the star z-fights with the tile); by the course's painter's algorithm with depth-mask
 * steps; and with the stencil (course 14.2: where the tile is visible, the star is drawn
 * without the depth test). Bottom row, a torus outlined by its own triangle edges drawn as
 * lines over the filled surface: no offset (lines stipple), a constant offset
 * glPolygonOffset(0, units) on the fill (clean on polygons facing the eye, broken on the steep
 * ones near the silhouette: the depth changes by more than the bias within a pixel), and
 * glPolygonOffset(factor, units), whose slope term grows with the polygon's steepness. */
#include <advgl/classic.h>
#include <advgl/decal.h>
#include <advgl/demo.h>
#include <advgl/shapes_gl.h>

#include <math.h>

enum { P_FACTOR, P_UNITS, P_COUNT };

static const adv_param params[P_COUNT] = {
    [P_FACTOR] = { "factor", "glPolygonOffset slope factor (right panel)", ADV_PARAM_FLOAT, 1.0f, 0,
                   4, 0.25f, NULL },
    [P_UNITS] = { "units", "glPolygonOffset bias in depth steps (middle and right)",
                  ADV_PARAM_FLOAT, 1.0f, 0, 64, 1, NULL },
};

enum { STAR_POINTS = 5 };
static const float background[4] = { 0.86f, 0.88f, 0.9f, 1 };
static const float tile_colour[4] = { 0.45f, 0.47f, 0.5f, 1 };
static const float star_colour[4] = { 0.98f, 0.8f, 0.1f, 1 };
static const float line_colour[4] = { 0.05f, 0.1f, 0.35f, 1 };

/* The top row's panels, left to right. */
static const adv_decal_method decal_methods[3] = { ADV_DECAL_PLAIN, ADV_DECAL_PAINTER,
                                                   ADV_DECAL_STENCIL };
typedef enum offset_method { OFFSET_NONE, OFFSET_UNITS, OFFSET_SLOPE } offset_method;

static struct state {
    adv_classic classic;
    adv_classic_state st;
    adv_gl_mesh tile, star, ball, torus;
} s;

/* A five-pointed star in the z = 0 plane, as a fan around its centre. */
static adv_result init_star(void)
{
    float pos[3 * (2 * STAR_POINTS + 2)] = { 0 };
    for (int i = 0; i <= 2 * STAR_POINTS; i++) {
        float a = glm_rad(90.0f) + (float)i * GLM_PIf / STAR_POINTS;
        float r = i % 2 ? 0.25f : 0.62f;
        pos[3 * (i + 1)] = r * cosf(a);
        pos[3 * (i + 1) + 1] = r * sinf(a);
    }
    return adv_gl_mesh_init(&s.star, &(adv_gl_mesh_desc){ .positions = pos,
                                                          .vertex_count = 2 * STAR_POINTS + 2,
                                                          .primitive = ADV_PRIM_TRIANGLE_FAN,
                                                          .label = "decal star" });
}

static adv_result init(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_classic_init(&s.classic);
    adv_classic_state_default(&s.st);
    s.st.lights[0].enabled = true;
    adv_result r = adv_gl_mesh_init_square(&s.tile, 1);
    if (r == ADV_OK)
        r = init_star();
    if (r == ADV_OK)
        r = adv_gl_mesh_init_sphere(&s.ball, &(adv_sphere_desc){ .radius = 0.17f });
    if (r == ADV_OK)
        r = adv_gl_mesh_init_torus(
            &s.torus, &(adv_torus_desc){
                          .major_radius = 0.9f, .minor_radius = 0.42f, .rings = 18, .sides = 9 });
    return r;
}

static void set_colour(const float c[4])
{
    for (int k = 0; k < 4; k++)
        s.st.color[k] = c[k];
}

static void draw_unlit(const adv_gl_mesh* m, const float colour[4])
{
    s.st.lighting = false;
    set_colour(colour);
    adv_classic_draw(&s.classic, &s.st, m);
}

static void draw_lit(const adv_gl_mesh* m, const float diffuse[3])
{
    adv_material mat = adv_material_default();
    for (int k = 0; k < 3; k++)
        mat.diffuse[k] = diffuse[k], mat.specular[k] = 0.4f;
    mat.shininess = 30;
    adv_classic_set_material(&s.st, 2, &mat);
    s.st.lighting = true;
    adv_classic_draw(&s.classic, &s.st, m);
    s.st.lighting = false;
}

/* ---- top row: decals ----------------------------------------------------------------------
 * The tile and the star share the tile's modelview; the ball is in front of the star's
 * lower part. */

static void tile_modelview(adv_demo_ctx* ctx)
{
    mat4 model;
    glm_rotate_make(model, glm_rad(-55.0f), (vec3){ 1, 0, 0 });
    glm_scale_uni(model, 0.7f);
    glm_mat4_mul(ctx->view, model, s.st.modelview);
}

static void draw_ball(adv_demo_ctx* ctx)
{
    mat4 model;
    glm_translate_make(model, (vec3){ 0.2f, -0.12f, 0.4f });
    glm_mat4_mul(ctx->view, model, s.st.modelview);
    draw_lit(&s.ball, (float[3]){ 0.85f, 0.15f, 0.1f });
    tile_modelview(ctx);
}

static void draw_tile(void* user)
{
    (void)user;
    draw_unlit(&s.tile, tile_colour);
}

static void draw_star(void* user)
{
    (void)user;
    draw_unlit(&s.star, star_colour);
}

/* The star on the tile by one of advgl/decal.h's methods (plain: the z-fighting one). */
static void draw_decal_panel(adv_demo_ctx* ctx, adv_decal_method method)
{
    draw_ball(ctx);
    adv_decal_draw(
        &(adv_decal_desc){ .draw_base = draw_tile, .draw_decals = draw_star, .method = method });
}

/* ---- bottom row: outlines ----------------------------------------------------------------- */

static void draw_outline_panel(adv_demo_ctx* ctx, offset_method method)
{
    mat4 model;
    glm_rotate_make(model, glm_rad(62.0f), (vec3){ 1, 0, 0 });
    glm_rotate_y(model, glm_rad(20.0f), model);
    glm_scale_uni(model, 0.62f);
    glm_mat4_mul(ctx->view, model, s.st.modelview);
    if (method != OFFSET_NONE) {
        float factor = method == OFFSET_SLOPE ? adv_demo_param_float(ctx, P_FACTOR) : 0.0f;
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(factor, adv_demo_param_float(ctx, P_UNITS));
    }
    draw_lit(&s.torus, (float[3]){ 0.9f, 0.88f, 0.8f });
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    draw_unlit(&s.torus, line_colour);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

static void frame(adv_demo_ctx* ctx)
{
    glClearColor(background[0], background[1], background[2], background[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    for (int row = 0; row < 2; row++)
        for (int col = 0; col < 3; col++) {
            float aspect = adv_demo_panel(ctx, col, row, 3, 2, 4).aspect;
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
            glm_perspective(glm_rad(34.0f), aspect, 0.5f, 20.0f, s.st.projection);
            adv_classic_set_light_position(&s.st, 0, (float[4]){ 0.4f, 0.8f, 1.0f, 0 }, ctx->view);
            if (row == 0)
                draw_decal_panel(ctx, decal_methods[col]);
            else
                draw_outline_panel(ctx, (offset_method)col);
        }
    adv_demo_panels_end(ctx);
    glDisable(GL_DEPTH_TEST);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_gl_mesh_deinit(&s.tile);
    adv_gl_mesh_deinit(&s.star);
    adv_gl_mesh_deinit(&s.ball);
    adv_gl_mesh_deinit(&s.torus);
    adv_classic_deinit(&s.classic);
}

const adv_demo adv_demo_decal_offset = {
    .name = "decal_offset",
    .section = "4.3.1",
    .title = "Depth Buffering: coplanar drawing (decals, outlines, polygon offset)",
    .summary = "Top: a decal plain, by painter's masks, by stencil. Bottom: outlines with no "
               "offset, a constant offset, slope factor + bias.",
    .params = params,
    .param_count = P_COUNT,
    .camera = { .orbit = { .yaw = 0, .pitch = 10, .distance = 4.2f } },
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
