/* contour: colour coding and contouring (course 5.11). A terrain in four panels: the course's
 * GL_REPEAT stripe by object-linear texgen (thin and aliased far away, thick up close), the
 * same texgen into the constant-width mip chain, height lines by derivatives over exact
 * colour bands with a legend, and rings of distance from a point (evaluated per fragment). */
#include <advgl/classic.h>
#include <advgl/contour_gl.h>
#include <advgl/demo.h>
#include <advgl/text.h>

#include <math.h>
#include <stdlib.h>

enum { P_SPACING, P_WIDTH, P_BANDS, P_COUNT };

static const adv_param params[P_COUNT] = {
    [P_SPACING] = { "spacing", "height between iso-lines", ADV_PARAM_FLOAT, 0.1f, 0.02f, 0.5f,
                    0.01f, NULL },
    [P_WIDTH] = { "width", "line width in pixels (derivative panels)", ADV_PARAM_FLOAT, 1.5f, 0.5f,
                  6, 0.25f, NULL },
    [P_BANDS] = { "bands", "colour bands", ADV_PARAM_INT, 8, 2, 16, 1, NULL },
};

enum { GRID = 128 };
static const float EXTENT = 4.0f;         /* the terrain spans [-EXTENT, EXTENT] in x and z */
static const float LO = -0.1f, HI = 0.9f; /* its height range, for the bands */

static struct state {
    adv_classic classic;
    adv_contour_gl contour;
    adv_text text;
    adv_gl_mesh terrain;
    adv_texture single, chain, table;
    int table_bands;
} s;

/* Smooth hills: a sum of Gaussians. */
static float height(float x, float z)
{
    static const float hills[][4] = { { -1.2f, -0.8f, 0.75f, 1.1f },
                                      { 1.4f, 0.6f, 0.55f, 0.8f },
                                      { 0.3f, -2.2f, 0.45f, 0.7f },
                                      { -2.0f, 1.8f, 0.35f, 0.9f },
                                      { 2.2f, -2.0f, 0.3f, 0.6f } };
    float h = 0.0f;
    for (size_t i = 0; i < sizeof hills / sizeof hills[0]; i++) {
        float dx = x - hills[i][0], dz = z - hills[i][1], r = hills[i][3];
        h += hills[i][2] * expf(-(dx * dx + dz * dz) / (r * r));
    }
    return h - 0.05f;
}

static adv_result make_terrain(void)
{
    size_t vc = (GRID + 1) * (GRID + 1);
    float* pos = malloc(vc * 3 * sizeof(float));
    float* nor = malloc(vc * 3 * sizeof(float));
    uint32_t* idx = malloc((size_t)GRID * GRID * 6 * sizeof(uint32_t));
    adv_result r = ADV_ERR_OUT_OF_MEMORY;
    if (pos && nor && idx) {
        const float e = 1e-3f;
        for (int j = 0; j <= GRID; j++)
            for (int i = 0; i <= GRID; i++) {
                size_t v = (size_t)j * (GRID + 1) + i;
                float x = -EXTENT + 2 * EXTENT * i / GRID, z = -EXTENT + 2 * EXTENT * j / GRID;
                pos[3 * v] = x, pos[3 * v + 1] = height(x, z), pos[3 * v + 2] = z;
                vec3 n = { -(height(x + e, z) - height(x - e, z)) / (2 * e), 1,
                           -(height(x, z + e) - height(x, z - e)) / (2 * e) };
                glm_vec3_normalize(n);
                nor[3 * v] = n[0], nor[3 * v + 1] = n[1], nor[3 * v + 2] = n[2];
            }
        size_t k = 0;
        for (int j = 0; j < GRID; j++)
            for (int i = 0; i < GRID; i++) {
                uint32_t a = (uint32_t)(j * (GRID + 1) + i), b = a + 1, c = a + GRID + 1, d = c + 1;
                const uint32_t t[6] = { a, c, b, b, c, d };
                for (int q = 0; q < 6; q++)
                    idx[k++] = t[q];
            }
        r = adv_gl_mesh_init(&s.terrain, &(adv_gl_mesh_desc){ .positions = pos,
                                                              .normals = nor,
                                                              .vertex_count = vc,
                                                              .indices = idx,
                                                              .index_count = k,
                                                              .label = "contour terrain" });
    }
    free(pos);
    free(nor);
    free(idx);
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
    if (r == ADV_OK)
        r = make_terrain();
    const adv_contour_lines_desc lines = { .size = 256, .line_texels = 2 };
    if (r == ADV_OK)
        r = adv_contour_lines_texture_init(&s.single, &lines, ADV_CONTOUR_FILTER_LINEAR);
    if (r == ADV_OK)
        r = adv_contour_lines_texture_init(&s.chain, &lines, ADV_CONTOUR_FILTER_CONSTANT_WIDTH);
    return r;
}

static void classic_panel(adv_demo_ctx* ctx, const adv_texture* t, float aspect)
{
    adv_classic_state st;
    adv_classic_state_default(&st);
    st.lighting = true;
    st.lights[0].enabled = true;
    adv_classic_set_light_position(&st, 0, (float[4]){ 0.4f, 1.0f, 0.5f, 0 }, ctx->view);
    adv_material m = adv_material_default();
    m.diffuse[0] = 0.85f, m.diffuse[1] = 0.8f, m.diffuse[2] = 0.65f;
    adv_classic_set_material(&st, 2, &m);
    glm_mat4_copy(ctx->view, st.modelview);
    glm_perspective(glm_rad(40.0f), aspect, 0.1f, 100.0f, st.projection);
    float plane[4];
    adv_contour_map_plane(plane, adv_contour_map_iso(0.0f, adv_demo_param_float(ctx, P_SPACING)),
                          (float[3]){ 0, 1, 0 }, 0.0f);
    adv_contour_classic_setup(&st, t, plane, NULL);
    adv_classic_draw(&s.classic, &st, &s.terrain);
}

static void derivative_panel(adv_demo_ctx* ctx, float aspect, bool rings)
{
    mat4 proj;
    glm_perspective(glm_rad(40.0f), aspect, 0.1f, 100.0f, proj);
    vec4 light = { 0.4f, 1.0f, 0.5f, 0 };
    glm_mat4_mulv(ctx->view, light, light);
    float spacing = adv_demo_param_float(ctx, P_SPACING);
    adv_contour_draw_desc d = {
        .modelview = &ctx->view[0][0],
        .projection = &proj[0][0],
        .line_width = adv_demo_param_float(ctx, P_WIDTH),
        .light = { light[0], light[1], light[2] },
    };
    if (rings) {
        d.source = ADV_CONTOUR_POINT;
        d.point[0] = -1.2f, d.point[1] = height(-1.2f, -0.8f), d.point[2] = -0.8f;
        d.lines = adv_contour_map_iso(0.0f, 4 * spacing);
        d.color[0] = 0.85f, d.color[1] = 0.8f, d.color[2] = 0.65f, d.color[3] = 1;
        d.line_color[0] = 0.7f, d.line_color[1] = 0.1f, d.line_color[2] = 0.05f;
        d.line_color[3] = 1;
    } else {
        d.plane[1] = 1.0f; /* height */
        d.lines = adv_contour_map_iso(0.0f, spacing);
        d.colormap = s.table.id;
        d.bands = adv_contour_map_range(LO, HI);
    }
    adv_contour_gl_draw(&s.contour, &s.terrain, &d);
}

static void frame(adv_demo_ctx* ctx)
{
    int bands = adv_demo_param_int(ctx, P_BANDS);
    if (bands != s.table_bands) {
        adv_texture_deinit(&s.table);
        adv_contour_colormap_texture_init(&s.table, ADV_COLORMAP_TERRAIN, (uint32_t)bands, 0);
        s.table_bands = bands;
    }
    glClearColor(0.55f, 0.65f, 0.8f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    static const char* labels[4] = { "texgen, 1 level", "texgen, mip chain", "derivatives+bands",
                                     "distance rings" };
    for (int p = 0; p < 4; p++) {
        adv_panel panel = adv_demo_panel(ctx, p % 2, p / 2, 2, 2, 4);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        if (p < 2)
            classic_panel(ctx, p == 0 ? &s.single : &s.chain, panel.aspect);
        else
            derivative_panel(ctx, panel.aspect, p == 3);
        adv_text_draw(&s.text, 8, 8, labels[p], NULL);
        if (p == 2)
            adv_contour_legend_draw(&s.text, &(adv_contour_legend_desc){
                                                 .x = 12,
                                                 .y = 64,
                                                 .width = 16,
                                                 .height = panel.height / 2,
                                                 .colormap = ADV_COLORMAP_TERRAIN,
                                                 .bands = (uint32_t)bands,
                                                 .lo = LO,
                                                 .hi = HI,
                                                 .labels = 3,
                                                 .format = "%.2f",
                                                 .title = "height",
                                             });
    }
    adv_demo_panels_end(ctx);
    glDisable(GL_DEPTH_TEST);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_texture_deinit(&s.single);
    adv_texture_deinit(&s.chain);
    adv_texture_deinit(&s.table);
    s.table_bands = 0;
    adv_gl_mesh_deinit(&s.terrain);
    adv_text_deinit(&s.text);
    adv_contour_gl_deinit(&s.contour);
    adv_classic_deinit(&s.classic);
}

const adv_demo adv_demo_contour = {
    .name = "contour",
    .section = "5.11",
    .title = "Color Coding and Contouring",
    .summary = "Height lines on a terrain: the course's texgen stripe (thin far, thick near), "
               "texgen into a constant-width mip chain, derivative lines over exact bands, "
               "rings of distance from a point.",
    .params = params,
    .param_count = P_COUNT,
    .camera = { .fovy = 40,
                .orbit = { .yaw = 20, .pitch = 28, .distance = 7.5f, .target = { 0, 0, -0.5f } } },
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
