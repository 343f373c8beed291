/* normals: one model three ways (course 3.3): faceted (each face its own normal), smooth
 * (one normal per position, averaged over every face: the caps' edges go muddy), and creased
 * (section 3.3.2: faces meeting at more than `crease` degrees keep separate normals, so the
 * sides are smooth and the rims stay sharp). The model is a low 16-sided cylinder with
 * polygon caps and a bevelled top. */
#include <advgl/classic.h>
#include <advgl/demo.h>
#include <advgl/normals.h>
#include <advgl/shapes_gl.h>

#include <math.h>
#include <stdlib.h>

enum { P_CREASE, P_SIDES, P_SPEED, P_COUNT };

static const adv_param params[P_COUNT] = {
    [P_CREASE] = { "crease", "crease angle of the right-hand model (degrees)", ADV_PARAM_FLOAT, 45,
                   1, 180, 5, NULL },
    [P_SIDES] = { "sides", "sides of the cylinder", ADV_PARAM_INT, 16, 3, 64, 1, NULL },
    [P_SPEED] = { "speed", "turns per minute", ADV_PARAM_FLOAT, 4, 0, 30, 1, NULL },
};

static struct state {
    adv_classic classic;
    adv_classic_state st;
    adv_gl_mesh models[3];
    float crease;
    int sides;
} s;

/* Rings of the profile, bottom to top: radius and height. The bevel ring makes a 45-degree
 * face between the side and the top cap. */
static const float profile[][2] = { { 0.8f, -0.9f }, { 0.8f, 0.55f }, { 0.55f, 0.85f } };
enum { RINGS = 3 };

/* A cylinder of n sides: RINGS rings of n vertices (shared: the normals decide the look),
 * quads between rings, an n-gon cap at each end. */
static adv_result cylinder(adv_mesh* m, int n)
{
    size_t quads = (size_t)(RINGS - 1) * (size_t)n;
    adv_result r =
        adv_mesh_init(m, (size_t)RINGS * (size_t)n, 0, quads + 2, quads * 4 + 2 * (size_t)n, NULL);
    if (r != ADV_OK)
        return r;
    for (int ring = 0; ring < RINGS; ring++)
        for (int i = 0; i < n; i++) {
            float a = 2.0f * (float)GLM_PI * (float)i / (float)n,
                  *p = m->positions + 3 * (ring * n + i);
            p[0] = profile[ring][0] * cosf(a), p[1] = profile[ring][1],
            p[2] = -profile[ring][0] * sinf(a);
        }
    uint32_t* idx = m->indices;
    size_t f = 0, k = 0;
    for (int ring = 0; ring + 1 < RINGS; ring++)
        for (int i = 0; i < n; i++, f++) {
            uint32_t a = (uint32_t)(ring * n + i), b = (uint32_t)(ring * n + (i + 1) % n);
            m->face_offsets[f] = (uint32_t)k;
            idx[k++] = a, idx[k++] = b, idx[k++] = b + (uint32_t)n, idx[k++] = a + (uint32_t)n;
        }
    m->face_offsets[f++] = (uint32_t)k; /* bottom cap, seen from below */
    for (int i = n - 1; i >= 0; i--)
        idx[k++] = (uint32_t)i;
    m->face_offsets[f++] = (uint32_t)k; /* top cap */
    for (int i = 0; i < n; i++)
        idx[k++] = (uint32_t)((RINGS - 1) * n + i);
    m->face_offsets[f] = (uint32_t)k;
    return ADV_OK;
}

static adv_result upload(int slot, const adv_mesh* m, const float* face_colours)
{
    adv_gl_mesh_deinit(&s.models[slot]);
    return adv_gl_mesh_init_from_mesh(&s.models[slot], m, face_colours);
}

static adv_result make_models(int sides, float crease)
{
    s.sides = sides, s.crease = crease;
    adv_mesh base = { 0 }, smooth = { 0 }, creased = { 0 };
    adv_result r = cylinder(&base, sides);
    float* grey = r == ADV_OK ? malloc(base.face_count * 4 * sizeof(float)) : NULL;
    if (r == ADV_OK && !grey)
        r = ADV_ERR_OUT_OF_MEMORY;
    for (size_t f = 0; r == ADV_OK && f < base.face_count; f++)
        grey[4 * f] = grey[4 * f + 1] = grey[4 * f + 2] = 0.8f, grey[4 * f + 3] = 1;
    if (r == ADV_OK)
        r = upload(0, &base, grey); /* unshared vertices: facet normals */
    if (r == ADV_OK)
        r = adv_mesh_normals(&smooth, &base, &(adv_normals_desc){ .crease_degrees = 180 });
    if (r == ADV_OK)
        r = upload(1, &smooth, NULL);
    if (r == ADV_OK)
        r = adv_mesh_normals(&creased, &base, &(adv_normals_desc){ .crease_degrees = crease });
    if (r == ADV_OK)
        r = upload(2, &creased, NULL);
    free(grey);
    adv_mesh_deinit(&base), adv_mesh_deinit(&smooth), adv_mesh_deinit(&creased);
    return r;
}

static adv_result init(adv_demo_ctx* ctx)
{
    adv_classic_init(&s.classic);
    adv_classic_state_default(&s.st);
    s.st.lighting = true;
    s.st.eval = ADV_LIGHTING_PER_FRAGMENT;
    s.st.lights[0].enabled = true;
    adv_material m = *adv_material_find("pewter");
    adv_classic_set_material(&s.st, 2, &m);
    return make_models(adv_demo_param_int(ctx, P_SIDES), adv_demo_param_float(ctx, P_CREASE));
}

static void frame(adv_demo_ctx* ctx)
{
    int sides = adv_demo_param_int(ctx, P_SIDES);
    float crease = adv_demo_param_float(ctx, P_CREASE);
    if (sides != s.sides || crease != s.crease)
        make_models(sides, crease);
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glm_mat4_copy(ctx->proj, s.st.projection);
    adv_classic_set_light_position(&s.st, 0, (float[4]){ -0.5f, 0.8f, 0.7f, 0 }, ctx->view);
    for (int i = 0; i < 3; i++) {
        mat4 model;
        glm_translate_make(model, (vec3){ (float)(i - 1) * 2.1f, 0, 0 });
        double turns = ctx->time * adv_demo_param_float(ctx, P_SPEED) / 60.0;
        glm_rotate_y(model, (float)(turns * 2.0 * GLM_PI), model);
        glm_rotate_x(model, glm_rad(25.0f), model);
        glm_mat4_mul(ctx->view, model, s.st.modelview);
        adv_classic_draw(&s.classic, &s.st, &s.models[i]);
    }
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    for (int i = 0; i < 3; i++)
        adv_gl_mesh_deinit(&s.models[i]);
    adv_classic_deinit(&s.classic);
}

const adv_demo adv_demo_normals = {
    .name = "normals",
    .section = "3.3",
    .title = "Normals",
    .summary = "A bevelled cylinder faceted, smooth (muddy rims) and creased at 45 degrees "
               "(smooth sides, sharp rims), left to right.",
    .params = params,
    .param_count = P_COUNT,
    .camera = { .fovy = 30, .orbit = { .yaw = 0, .pitch = 12, .distance = 12.5f } },
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
