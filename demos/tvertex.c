/* tvertex: cracks from T-junctions (course 3.1). A surface of coarse and fine bands of quads:
 * where a fine band meets a coarse one, the fine vertices lie in the middle of the coarse
 * quads' edges (T-junctions). While the surface ripples, each vertex moves on its own, the
 * T-vertex leaves the coarse edge, and the red background shows through the cracks (top).
 * After adv_mesh_fix_tjunctions the coarse faces share the T-vertices (bottom): no cracks. */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/mesh_repair.h>
#include <advgl/shapes_gl.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { P_AMPLITUDE, P_SPEED, P_COUNT };

static const adv_param params[P_COUNT] = {
    [P_AMPLITUDE] = { "amplitude", "height of the ripple", ADV_PARAM_FLOAT, 0.5f, 0, 1, 0.05f,
                      NULL },
    [P_SPEED] = { "speed", "ripple speed", ADV_PARAM_FLOAT, 1, 0, 5, 0.25f, NULL },
};

/* Grid on half units: x in [-4, 4], y in [-2, 2]. Bands of 2 units alternate coarse (1-unit
 * quads) and fine (half-unit quads). */
enum { GX = 17, GY = 9, BANDS = 4 };

static struct state {
    adv_classic classic;
    adv_classic_state st;
    adv_mesh base[2]; /* 0: with T-junctions, 1: repaired */
    adv_mesh moved;   /* scratch: base[i] rippled */
    float* colours[2];
    adv_gl_mesh gl[2];
} s;

/* The vertex at half-unit grid point (i, j), created on first use. */
static uint32_t vertex_at(adv_mesh* m, int32_t* table, int i, int j)
{
    int32_t* slot = &table[j * GX + i];
    if (*slot < 0) {
        *slot = (int32_t)m->vertex_count;
        float* p = m->positions + 3 * m->vertex_count++;
        p[0] = (float)i * 0.5f - 4.0f, p[1] = (float)j * 0.5f - 2.0f, p[2] = 0.0f;
    }
    return (uint32_t)*slot;
}

static void add_quad(adv_mesh* m, int32_t* table, int i, int j, int step, size_t* k)
{
    const int corners[4][2] = {
        { i, j }, { i + step, j }, { i + step, j + step }, { i, j + step }
    };
    m->face_offsets[m->face_count++] = (uint32_t)*k;
    for (int c = 0; c < 4; c++)
        m->indices[(*k)++] = vertex_at(m, table, corners[c][0], corners[c][1]);
    m->face_offsets[m->face_count] = (uint32_t)*k;
}

static adv_result build_surface(adv_mesh* m)
{
    adv_result r = adv_mesh_init(m, GX * GY, 0, 256, 1024, NULL);
    if (r != ADV_OK)
        return r;
    int32_t table[GX * GY];
    memset(table, 0xff, sizeof table);
    m->vertex_count = 0, m->face_count = 0;
    size_t k = 0;
    for (int band = 0; band < BANDS; band++) {
        int step = band % 2 ? 1 : 2, x0 = band * 4;
        for (int j = 0; j + step <= GY - 1; j += step)
            for (int i = x0; i + step <= x0 + 4; i += step)
                add_quad(m, table, i, j, step, &k);
    }
    return ADV_OK;
}

static float* grey_faces(size_t n)
{
    float* c = malloc((n ? n : 1) * 4 * sizeof(float));
    for (size_t f = 0; c && f < n; f++)
        c[4 * f] = 0.75f, c[4 * f + 1] = 0.75f, c[4 * f + 2] = 0.7f, c[4 * f + 3] = 1.0f;
    return c;
}

static adv_result init(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_classic_init(&s.classic);
    adv_classic_state_default(&s.st);
    s.st.lighting = true;
    s.st.color_material = true;
    s.st.two_side = true;
    s.st.lights[0].enabled = true;
    adv_result r = build_surface(&s.base[0]);
    if (r == ADV_OK)
        r = adv_mesh_fix_tjunctions(&s.base[1], &s.base[0], NULL, NULL);
    for (int i = 0; i < 2 && r == ADV_OK; i++)
        if (!(s.colours[i] = grey_faces(s.base[i].face_count)))
            r = ADV_ERR_OUT_OF_MEMORY;
    return r;
}

/* Move every vertex of src by the ripple into s.moved and upload it as gl[i]. */
static void ripple(int i, double t, float amplitude)
{
    adv_mesh_deinit(&s.moved);
    if (adv_mesh_copy(&s.moved, &s.base[i], NULL) != ADV_OK)
        return;
    for (size_t v = 0; v < s.moved.vertex_count; v++) {
        float* p = s.moved.positions + 3 * v;
        p[2] = amplitude * (float)(sin(2.1 * p[0] + 1.7 * t + 0.8) * cos(1.6 * p[1] - 1.1 * t));
    }
    adv_gl_mesh_deinit(&s.gl[i]);
    adv_gl_mesh_init_from_mesh(&s.gl[i], &s.moved, s.colours[i]);
}

static void frame(adv_demo_ctx* ctx)
{
    glClearColor(0.85f, 0.1f, 0.08f, 1.0f); /* red: what shows through a crack */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    for (int i = 0; i < 2; i++) {
        ripple(i, ctx->time * adv_demo_param_float(ctx, P_SPEED),
               adv_demo_param_float(ctx, P_AMPLITUDE));
        float aspect = adv_demo_panel(ctx, 0, i, 1, 2, 4).aspect;
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glm_perspective(glm_rad(35.0f), aspect, 0.5f, 50.0f, s.st.projection);
        adv_classic_set_light_position(&s.st, 0, (float[4]){ 0.2f, 0.5f, 1.0f, 0 }, ctx->view);
        mat4 model;
        glm_rotate_make(model, glm_rad(-38.0f), (vec3){ 1, 0, 0 });
        glm_mat4_mul(ctx->view, model, s.st.modelview);
        adv_classic_draw(&s.classic, &s.st, &s.gl[i]);
    }
    adv_demo_panels_end(ctx);
    glDisable(GL_DEPTH_TEST);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    for (int i = 0; i < 2; i++) {
        adv_gl_mesh_deinit(&s.gl[i]);
        adv_mesh_deinit(&s.base[i]);
        free(s.colours[i]);
        s.colours[i] = NULL;
    }
    adv_mesh_deinit(&s.moved);
    adv_classic_deinit(&s.classic);
}

const adv_demo adv_demo_tvertex = {
    .name = "tvertex",
    .section = "3.1",
    .title = "Avoiding Cracks: T-junctions",
    .summary = "A rippling surface of coarse and fine quads: red cracks open at its "
               "T-junctions (top) and are gone after the repair (bottom).",
    .params = params,
    .param_count = P_COUNT,
    .camera = { .fovy = 35, .orbit = { .yaw = 0, .pitch = 0, .distance = 8.0f } },
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
