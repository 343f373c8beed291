/* strips: the greedy triangle strips of course 3.4.1, each strip in its own colour, on a
 * subdivided icosphere or a torus. A strip never crosses an edge whose vertices are not
 * shared, so the torus's texture seams (duplicated vertices) end strips there. The mesh
 * tools print the counts: `advgl mesh strip MODEL --stats`. */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/shapes_gl.h>
#include <advgl/shapes.h>
#include <advgl/strips.h>
#include <advgl/tessellate.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { P_MODEL, P_DETAIL, P_SWAPS, P_SPEED, P_COUNT };

static const char* const models[] = { "icosphere", "torus", NULL };

static const adv_param params[P_COUNT] = {
    [P_MODEL] = { "model", "what to strip", ADV_PARAM_CHOICE, 0, 0, 1, 1, models },
    [P_DETAIL] = { "detail", "subdivision (icosphere frequency; torus rings / 4)", ADV_PARAM_INT, 6,
                   1, 24, 1, NULL },
    [P_SWAPS] = { "swaps",
                  "let strips turn the same way twice (a repeated index each): "
                  "far fewer, longer strips",
                  ADV_PARAM_BOOL, 0, 0, 1, 1, NULL },
    [P_SPEED] = { "speed", "turns per minute", ADV_PARAM_FLOAT, 3, 0, 30, 1, NULL },
};

static struct state {
    adv_classic classic;
    adv_classic_state st;
    adv_gl_mesh mesh;
    int model, detail, swaps;
} s;

static adv_result torus_mesh(adv_mesh* m, int detail)
{
    adv_torus_desc d = { .rings = (uint32_t)(4 * detail), .sides = (uint32_t)(2 * detail + 2) };
    adv_shape_counts n = adv_shape_torus_bound(&d);
    adv_result r = adv_mesh_init(m, n.vertices, ADV_MESH_NORMALS, n.indices / 3, n.indices, NULL);
    if (r == ADV_OK) {
        adv_shape_torus_build(&(adv_shape_buffers){ m->positions, m->normals, NULL, n.vertices,
                                                    m->indices, n.indices },
                              &d);
        adv_mesh_set_uniform_faces(m, 3);
    }
    return r;
}

/* A colour per strip: hues spread by the golden ratio so neighbours differ. */
static void strip_colour(size_t k, float out[4])
{
    float h = (float)fmod((double)k * 0.61803398875, 1.0) * 6.0f;
    float x = 1.0f - fabsf(fmodf(h, 2.0f) - 1.0f);
    float rgb[6][3] = {
        { 1, x, 0 }, { x, 1, 0 }, { 0, 1, x }, { 0, x, 1 }, { x, 0, 1 }, { 1, 0, x }
    };
    const float* c = rgb[(int)h % 6];
    for (int i = 0; i < 3; i++)
        out[i] = 0.25f + 0.7f * c[i];
    out[3] = 1.0f;
}

/* The triangles the strip stream draws, in drawing order, as a mesh with a colour per strip. */
static adv_result decode(adv_mesh* out, float** colours, const adv_mesh* src, const uint32_t* idx,
                         size_t n)
{
    adv_result r = adv_mesh_init(out, src->vertex_count, adv_mesh_attribs_of(src), n, 3 * n, NULL);
    uint32_t* strip_of = r == ADV_OK ? malloc((n ? n : 1) * sizeof *strip_of) : NULL;
    *colours = strip_of ? malloc((n ? n : 1) * 4 * sizeof(float)) : NULL;
    if (r == ADV_OK && !*colours)
        r = ADV_ERR_OUT_OF_MEMORY;
    if (r == ADV_OK) {
        adv_mesh_copy_vertices(out, src, src->vertex_count);
        out->face_count = adv_strips_decode(out->indices, n, idx, n, strip_of);
        adv_mesh_set_uniform_faces(out, 3);
        for (size_t t = 0; t < out->face_count; t++)
            strip_colour(strip_of[t], *colours + 4 * t);
    }
    free(strip_of);
    return r;
}

static adv_result make_mesh(int model, int detail, int swaps)
{
    s.model = model, s.detail = detail, s.swaps = swaps;
    adv_strips_desc desc = { .swaps = swaps ? ADV_STRIPS_SWAPS_ALLOW : ADV_STRIPS_SWAPS_NONE };
    adv_mesh src = { 0 }, drawn = { 0 };
    adv_result r = model == 0
                       ? adv_sphere_subdivided_mesh(
                             &src, &(adv_sphere_subdivided_desc){ .frequency = (uint32_t)detail })
                       : torus_mesh(&src, detail);
    size_t cap = r == ADV_OK ? adv_strips_bound(src.face_count, &desc) : 0, n = 0;
    uint32_t* idx = r == ADV_OK ? malloc(cap * sizeof *idx) : NULL;
    float* colours = NULL;
    if (r == ADV_OK)
        r = idx ? adv_strips_build(idx, cap, &src, &desc, &n, NULL) : ADV_ERR_OUT_OF_MEMORY;
    if (r == ADV_OK)
        r = decode(&drawn, &colours, &src, idx, n);
    if (r == ADV_OK) {
        adv_free(drawn.allocator, drawn.normals); /* facet normals show the triangles */
        drawn.normals = NULL;
        adv_gl_mesh_deinit(&s.mesh);
        r = adv_gl_mesh_init_from_mesh(&s.mesh, &drawn, colours);
    }
    free(idx), free(colours);
    adv_mesh_deinit(&src), adv_mesh_deinit(&drawn);
    return r;
}

static adv_result init(adv_demo_ctx* ctx)
{
    adv_classic_init(&s.classic);
    adv_classic_state_default(&s.st);
    s.st.lighting = true;
    s.st.color_material = true;
    s.st.lights[0].enabled = true;
    return make_mesh(adv_demo_param_choice(ctx, P_MODEL), adv_demo_param_int(ctx, P_DETAIL),
                     adv_demo_param_bool(ctx, P_SWAPS));
}

static void frame(adv_demo_ctx* ctx)
{
    int kind = adv_demo_param_choice(ctx, P_MODEL), detail = adv_demo_param_int(ctx, P_DETAIL);
    bool swaps = adv_demo_param_bool(ctx, P_SWAPS);
    if (kind != s.model || detail != s.detail || swaps != s.swaps)
        make_mesh(kind, detail, swaps);
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glm_mat4_copy(ctx->proj, s.st.projection);
    adv_classic_set_light_position(&s.st, 0, (float[4]){ 0.3f, 0.6f, 1.0f, 0 }, ctx->view);
    mat4 model;
    double turns = ctx->time * adv_demo_param_float(ctx, P_SPEED) / 60.0;
    glm_rotate_make(model, (float)(turns * 2.0 * GLM_PI), (vec3){ 0, 1, 0 });
    glm_rotate_x(model, glm_rad(30.0f), model);
    glm_mat4_mul(ctx->view, model, s.st.modelview);
    adv_classic_draw(&s.classic, &s.st, &s.mesh);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_gl_mesh_deinit(&s.mesh);
    adv_classic_deinit(&s.classic);
}

const adv_demo adv_demo_strips = {
    .name = "strips",
    .section = "3.4",
    .title = "Triangle Strips",
    .summary = "Greedy triangle strips (3.4.1) on an icosphere, each strip in its own colour "
               "(swaps=on: strips may turn twice, far fewer of them).",
    .params = params,
    .param_count = P_COUNT,
    .camera = { .fovy = 35, .orbit = { .yaw = 0, .pitch = 10, .distance = 4.6f } },
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
