/* tessellation: three ways to tessellate a sphere (course 3.2), left to right: latitude-
 * longitude, a subdivided octahedron and a subdivided icosahedron, each edge of the base
 * solid split into `freq` segments and the vertices pushed onto the sphere. Triangles are
 * coloured by area relative to their sphere's mean (white at the mean, bluer when smaller,
 * redder when larger): the lat-long sphere's pole slivers show blue and its equator red,
 * the icosahedron stays nearly white. Run
 * `advgl mesh sphere --base icosa --freq 3 -o s.ply` to see the area ratio in numbers. */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/shapes_gl.h>
#include <advgl/tessellate.h>

#include <math.h>
#include <stdlib.h>

enum { P_FREQ, P_SPEED, P_COUNT };

static const adv_param params[P_COUNT] = {
    [P_FREQ] = { "freq", "segments per edge of the base solid", ADV_PARAM_INT, 3, 1, 12, 1, NULL },
    [P_SPEED] = { "speed", "turns per minute", ADV_PARAM_FLOAT, 3, 0, 30, 1, NULL },
};

static const adv_sphere_base bases[3] = { ADV_SPHERE_LATLONG, ADV_SPHERE_OCTAHEDRON,
                                          ADV_SPHERE_ICOSAHEDRON };

static struct state {
    adv_classic classic;
    adv_classic_state st;
    adv_gl_mesh spheres[3];
    int freq;
} s;

/* Colour for a triangle of `ratio` times its sphere's mean area, on a log scale: white at
 * the mean, blue at a quarter of it or less, red at twice or more. */
static void area_colour(double ratio, float out[4])
{
    double t = log2(ratio > 1e-9 ? ratio : 1e-9);
    t = t < -2 ? -1 : t > 1 ? 1 : t < 0 ? t / 2 : t; /* -1 .. 1 */
    double w = 1.0 - fabs(t);
    out[0] = (float)(t < 0 ? 0.15 + 0.8 * w : 0.95);
    out[1] = (float)(0.2 + 0.75 * w);
    out[2] = (float)(t > 0 ? 0.15 + 0.8 * w : 0.95);
    out[3] = 1.0f;
}

static double triangle_area(const adv_mesh* m, size_t f)
{
    const uint32_t* t = adv_mesh_face(m, f);
    const float *a = m->positions + 3 * t[0], *b = m->positions + 3 * t[1],
                *c = m->positions + 3 * t[2];
    double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] },
           v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2],
           z = u[0] * v[1] - u[1] * v[0];
    return 0.5 * sqrt(x * x + y * y + z * z);
}

static adv_result make_sphere(int i, int freq)
{
    adv_mesh m = { 0 };
    adv_result r = adv_sphere_subdivided_mesh(
        &m, &(adv_sphere_subdivided_desc){ .base = bases[i], .frequency = (uint32_t)freq });
    float* colours = r == ADV_OK ? malloc(m.face_count * 4 * sizeof(float)) : NULL;
    if (r == ADV_OK && !colours)
        r = ADV_ERR_OUT_OF_MEMORY;
    if (r == ADV_OK) {
        adv_area_stats a = adv_mesh_triangle_area_stats(&m);
        for (size_t f = 0; f < m.face_count; f++)
            area_colour(triangle_area(&m, f) / a.mean, colours + 4 * f);
        /* Without vertex normals the upload gives each triangle its facet normal. */
        adv_free(m.allocator, m.normals);
        m.normals = NULL;
        adv_gl_mesh_deinit(&s.spheres[i]);
        r = adv_gl_mesh_init_from_mesh(&s.spheres[i], &m, colours);
    }
    free(colours);
    adv_mesh_deinit(&m);
    return r;
}

static adv_result make_spheres(int freq)
{
    s.freq = freq;
    adv_result r = ADV_OK;
    for (int i = 0; i < 3 && r == ADV_OK; i++)
        r = make_sphere(i, freq);
    return r;
}

static adv_result init(adv_demo_ctx* ctx)
{
    adv_classic_init(&s.classic);
    adv_classic_state_default(&s.st);
    s.st.lighting = true;
    s.st.color_material = true; /* the face colours are the material */
    s.st.lights[0].enabled = true;
    return make_spheres(adv_demo_param_int(ctx, P_FREQ));
}

static void frame(adv_demo_ctx* ctx)
{
    if (adv_demo_param_int(ctx, P_FREQ) != s.freq)
        make_spheres(adv_demo_param_int(ctx, P_FREQ));
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glm_mat4_copy(ctx->proj, s.st.projection);
    adv_classic_set_light_position(&s.st, 0, (float[4]){ 0.4f, 0.7f, 1.0f, 0 }, ctx->view);
    for (int i = 0; i < 3; i++) {
        mat4 model;
        glm_translate_make(model, (vec3){ (float)(i - 1) * 2.3f, 0, 0 });
        double turns = ctx->time * adv_demo_param_float(ctx, P_SPEED) / 60.0;
        glm_rotate_y(model, (float)(turns * 2.0 * GLM_PI), model);
        glm_rotate_x(model, glm_rad(20.0f), model);
        glm_mat4_mul(ctx->view, model, s.st.modelview);
        adv_classic_draw(&s.classic, &s.st, &s.spheres[i]);
    }
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    for (int i = 0; i < 3; i++)
        adv_gl_mesh_deinit(&s.spheres[i]);
    adv_classic_deinit(&s.classic);
}

const adv_demo adv_demo_tessellation = {
    .name = "tessellation",
    .section = "3.2",
    .title = "Decomposition and Tessellation",
    .summary = "Lat-long, octahedral and icosahedral spheres, triangles coloured by area (white "
               "at the mean, blue smaller, red larger): only the icosahedron is even.",
    .params = params,
    .param_count = P_COUNT,
    .camera = { .fovy = 30, .orbit = { .yaw = 0, .pitch = 15, .distance = 13.5f } },
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
