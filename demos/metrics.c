/* metrics: annotating metrics (course 5.12). Left: a torus colour-coded by its measured
 * curvature in exact bands (the value per vertex in s, a 1D table), with tick marks every
 * `ticks` units from the reference planes x = 0 and z = 0 multiplied in by the course's
 * second pass. Right: a pear colour-coded by its wall thickness, lines of constant
 * thickness at the band edges by derivatives. Each with its legend. */
#include <advgl/classic.h>
#include <advgl/contour_gl.h>
#include <advgl/demo.h>
#include <advgl/normals.h>
#include <advgl/solids.h>
#include <advgl/text.h>

#include <stdio.h>
#include <stdlib.h>

enum { P_TICKS, P_BANDS, P_COUNT };

static const adv_param params[P_COUNT] = {
    [P_TICKS] = { "ticks", "tick spacing in object units", ADV_PARAM_FLOAT, 0.25f, 0.05f, 1.0f,
                  0.05f, NULL },
    [P_BANDS] = { "bands", "colour bands", ADV_PARAM_INT, 8, 2, 16, 1, NULL },
};

typedef struct model {
    adv_gl_mesh mesh;
    float lo, hi; /* the field's range */
} model;

static struct state {
    adv_classic classic;
    adv_contour_gl contour;
    adv_text text;
    model torus, pear;
    adv_texture ticks, curvature_table, thickness_table;
    int bands;
} s;

typedef adv_result (*field_fn)(float* dst, const adv_mesh* m);
static adv_result curvature(float* dst, const adv_mesh* m)
{
    return adv_contour_field_curvature(dst, m);
}
static adv_result thickness(float* dst, const adv_mesh* m)
{
    return adv_contour_field_thickness(dst, m, NULL);
}

/* m transformed, its field measured per vertex and carried in s (the value itself). */
static adv_result make_model(model* out, adv_mesh* m, const float matrix[16], field_fn field)
{
    adv_result r = adv_mesh_transform(m, matrix);
    float* f = r == ADV_OK ? malloc(m->vertex_count * sizeof *f) : NULL;
    float* tc = f ? malloc(m->vertex_count * 2 * sizeof *tc) : NULL;
    if (r == ADV_OK && !tc)
        r = ADV_ERR_OUT_OF_MEMORY;
    if (r == ADV_OK)
        r = field(f, m);
    if (r == ADV_OK) {
        adv_contour_field_range(f, m->vertex_count, &out->lo, &out->hi);
        if (!(out->hi > out->lo)) /* a constant field still gets a legend */
            out->hi = out->lo + 1.0f;
        adv_contour_field_texcoords(tc, f, m->vertex_count, (adv_contour_map){ 1, 0 });
        r = adv_gl_mesh_init(&out->mesh,
                             &(adv_gl_mesh_desc){ .positions = m->positions,
                                                  .normals = m->normals,
                                                  .texcoords = tc,
                                                  .vertex_count = m->vertex_count,
                                                  .indices = m->indices,
                                                  .index_count = m->face_offsets[m->face_count],
                                                  .label = "metrics model" });
    }
    free(f);
    free(tc);
    adv_mesh_deinit(m);
    return r;
}

/* A pear: the unit sphere (axis z) stretched along its axis, which is turned to x, and narrowed
 * towards one end; smooth normals computed for the new shape. */
static adv_result make_pear(adv_mesh* out)
{
    adv_mesh sphere;
    adv_result r = adv_solid_sphere(&sphere, 48, 24, NULL);
    if (r != ADV_OK)
        return r;
    for (size_t i = 0; i < sphere.vertex_count; i++) {
        float* p = sphere.positions + 3 * i;
        float f = 0.7f + 0.3f * p[2];
        float x = p[0], y = p[1], z = p[2];
        p[0] = 1.4f * z, p[1] = x * f, p[2] = y * f; /* a cyclic turn keeps the faces' winding */
    }
    r = adv_mesh_normals(
        out, &sphere,
        &(adv_normals_desc){ .crease_degrees = 180, .weight = ADV_NORMAL_WEIGHT_ANGLE });
    adv_mesh_deinit(&sphere);
    return r;
}

static adv_result init(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_result r = adv_classic_init(&s.classic);
    if (r == ADV_OK)
        r = adv_contour_gl_init(&s.contour);
    if (r == ADV_OK)
        r = adv_text_init(&s.text);
    adv_mesh m;
    /* the torus lies in the x-z plane (the solid's axis is z) */
    const float flat[16] = { 1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1 };
    if (r == ADV_OK)
        r = adv_solid_torus(&m, 1.0f, 0.45f, 96, 48, NULL);
    if (r == ADV_OK)
        r = make_model(&s.torus, &m, flat, curvature);
    const float shrink[16] = { 0.8f, 0, 0, 0, 0, 0.8f, 0, 0, 0, 0, 0.8f, 0, 0, 0, 0, 1 };
    if (r == ADV_OK)
        r = make_pear(&m);
    if (r == ADV_OK)
        r = make_model(&s.pear, &m, shrink, thickness);
    if (r == ADV_OK)
        r = adv_contour_lines_texture_init(&s.ticks,
                                           &(adv_contour_lines_desc){ .size = 128, .dims = 2 },
                                           ADV_CONTOUR_FILTER_CONSTANT_WIDTH);
    return r;
}

static void make_tables(int bands)
{
    adv_texture_deinit(&s.curvature_table);
    adv_texture_deinit(&s.thickness_table);
    adv_contour_colormap_texture_init(&s.curvature_table, ADV_COLORMAP_COOLWARM, (uint32_t)bands,
                                      0);
    adv_contour_colormap_texture_init(&s.thickness_table, ADV_COLORMAP_VIRIDIS, (uint32_t)bands, 0);
    s.bands = bands;
}

static void torus_panel(adv_demo_ctx* ctx, float aspect)
{
    adv_classic_state st;
    adv_classic_state_default(&st);
    st.lighting = true;
    st.lights[0].enabled = true;
    adv_classic_set_light_position(&st, 0, (float[4]){ 0.3f, 1.0f, 0.6f, 0 }, ctx->view);
    glm_mat4_copy(ctx->view, st.modelview);
    glm_perspective(glm_rad(35.0f), aspect, 0.1f, 50.0f, st.projection);
    glm_scale(st.projection, (vec3){ 1.1f, 1.1f, 1 });
    /* Pass 1: the lit surface times the band colour of its value (s from the texcoords). */
    st.texture_target = ADV_TEXTURE_1D;
    st.texture = s.curvature_table.id;
    st.texenv = ADV_TEXENV_MODULATE;
    adv_contour_map map = adv_contour_map_range(s.torus.lo, s.torus.hi);
    glm_scale_make(st.texture_matrix, (vec3){ map.scale, 1, 1 });
    st.texture_matrix[3][0] = map.offset;
    adv_classic_draw(&s.classic, &st, &s.torus.mesh);
    /* Pass 2: tick marks from the reference planes x = 0 and z = 0, one unit = one spacing. */
    glm_mat4_identity(st.texture_matrix);
    adv_contour_map ticks = adv_contour_map_iso(0.0f, adv_demo_param_float(ctx, P_TICKS));
    float sp[4], tp[4];
    adv_contour_map_plane(sp, ticks, (float[3]){ 1, 0, 0 }, 0);
    adv_contour_map_plane(tp, ticks, (float[3]){ 0, 0, 1 }, 0);
    adv_contour_ticks_pass(&s.classic, &st, &s.torus.mesh, &s.ticks, sp, tp);
}

static void pear_panel(adv_demo_ctx* ctx, float aspect)
{
    mat4 proj;
    glm_perspective(glm_rad(35.0f), aspect, 0.1f, 50.0f, proj);
    glm_scale(proj, (vec3){ 1.1f, 1.1f, 1 });
    vec4 light = { 0.3f, 1.0f, 0.6f, 0 };
    glm_mat4_mulv(ctx->view, light, light);
    adv_contour_map bands = adv_contour_map_range(s.pear.lo, s.pear.hi);
    /* lines at the band edges: iso-values lo + k (hi - lo) / bands */
    adv_contour_map lines =
        adv_contour_map_iso(s.pear.lo, (s.pear.hi - s.pear.lo) / (float)s.bands);
    adv_contour_gl_draw(&s.contour, &s.pear.mesh,
                        &(adv_contour_draw_desc){ .modelview = &ctx->view[0][0],
                                                  .projection = &proj[0][0],
                                                  .source = ADV_CONTOUR_VERTEX,
                                                  .lines = lines,
                                                  .line_width = 1.25f,
                                                  .line_color = { 0.1f, 0.1f, 0.1f, 0.8f },
                                                  .colormap = s.thickness_table.id,
                                                  .bands = bands,
                                                  .light = { light[0], light[1], light[2] } });
}

static void frame(adv_demo_ctx* ctx)
{
    int bands = adv_demo_param_int(ctx, P_BANDS);
    if (bands != s.bands)
        make_tables(bands);
    glClearColor(0.16f, 0.17f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    for (int p = 0; p < 2; p++) {
        adv_panel panel = adv_demo_panel(ctx, p, 0, 2, 1, 4);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        const model* m = p == 0 ? &s.torus : &s.pear;
        if (p == 0)
            torus_panel(ctx, panel.aspect);
        else
            pear_panel(ctx, panel.aspect);
        char ticks[32];
        snprintf(ticks, sizeof ticks, "ticks %.2f u", (double)adv_demo_param_float(ctx, P_TICKS));
        adv_text_draw(&s.text, 8, 8, p == 0 ? "curvature" : "wall thickness", NULL);
        if (p == 0)
            adv_text_draw(&s.text, 8, 30, ticks, NULL);
        adv_contour_legend_draw(
            &s.text, &(adv_contour_legend_desc){
                         .x = 14,
                         .y = panel.height - panel.height / 4 - 20,
                         .width = 16,
                         .height = panel.height / 4,
                         .colormap = p == 0 ? ADV_COLORMAP_COOLWARM : ADV_COLORMAP_VIRIDIS,
                         .bands = (uint32_t)bands,
                         .lo = m->lo,
                         .hi = m->hi,
                         .labels = 3,
                         .format = "%.2f",
                     });
    }
    adv_demo_panels_end(ctx);
    glDisable(GL_DEPTH_TEST);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_texture_deinit(&s.ticks);
    adv_texture_deinit(&s.curvature_table);
    adv_texture_deinit(&s.thickness_table);
    s.bands = 0;
    adv_gl_mesh_deinit(&s.torus.mesh);
    adv_gl_mesh_deinit(&s.pear.mesh);
    adv_text_deinit(&s.text);
    adv_contour_gl_deinit(&s.contour);
    adv_classic_deinit(&s.classic);
}

const adv_demo adv_demo_metrics = {
    .name = "metrics",
    .section = "5.12",
    .title = "Annotating Metrics",
    .summary = "A torus in bands of measured curvature with tick marks at a known spacing "
               "(second pass); a pear coloured by wall thickness; legends.",
    .params = params,
    .param_count = P_COUNT,
    .camera = { .fovy = 35,
                .orbit = { .yaw = 15, .pitch = 38, .distance = 10.5f, .target = { 0, -0.8f, 0 } } },
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
