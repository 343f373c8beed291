/* csg: constructive solid geometry with the stencil buffer (course 3.6). The "CSG logo" --
 * a cube intersected with a sphere, minus three axis cylinders -- and other expressions over
 * the same four primitives (parameter `expr`), drawn by advgl's stencil CSG renderer, with the
 * primitives optionally shown as wireframes over it (parameter `wire`). */
#include <advgl/classic.h>
#include <advgl/csg_gl.h>
#include <advgl/demo.h>
#include <advgl/scene.h>
#include <advgl/scene_csg.h>
#include <advgl/shapes_gl.h>

#include <stdlib.h>
#include <string.h>

/* The scene, as a scene file would give it (docs/scene-format.md). */
static const char scene_json[] =
    "{ \"primitives\": ["
    "  {\"name\": \"cube\", \"shape\": \"box\", \"color\": [0.85, 0.65, 0.2]},"
    "  {\"name\": \"ball\", \"shape\": \"sphere\", \"slices\": 64, \"stacks\": 32,"
    "   \"color\": [0.25, 0.45, 0.85], \"transform\": [{\"scale\": [1.35, 1.35, 1.35]}]},"
    "  {\"name\": \"cx\", \"shape\": \"cylinder\", \"slices\": 48, \"color\": [0.8, 0.25, 0.25],"
    "   \"transform\": [{\"rotate\": [90, 0, 1, 0]}, {\"scale\": [0.55, 0.55, 3]}]},"
    "  {\"name\": \"cy\", \"shape\": \"cylinder\", \"slices\": 48, \"color\": [0.25, 0.7, 0.3],"
    "   \"transform\": [{\"rotate\": [90, 1, 0, 0]}, {\"scale\": [0.55, 0.55, 3]}]},"
    "  {\"name\": \"cz\", \"shape\": \"cylinder\", \"slices\": 48, \"color\": [0.6, 0.3, 0.75],"
    "   \"transform\": [{\"scale\": [0.55, 0.55, 3]}]} ] }";

static const char* const expressions[] = {
    "(cube & ball) - (cx | cy | cz)",
    "cube & ball",
    "cube - ball",
    "ball - cube",
    "cube | ball",
    "(cube | ball) - (cx | cy | cz)",
    "(cx | cy | cz) & ball",
    NULL,
};
static const char* const expression_names[] = {
    "logo",         "cube_and_ball",    "cube_minus_ball", "ball_minus_cube",
    "cube_or_ball", "union_minus_axes", "axes_in_ball",    NULL,
};

enum { P_EXPR, P_WIRE, P_COUNT };

static const adv_param params[P_COUNT] = {
    [P_EXPR] = { "expr", "the CSG expression over cube, ball, cx, cy, cz", ADV_PARAM_CHOICE, 0, 0,
                 0, 0, expression_names },
    [P_WIRE] = { "wire", "show the primitives as wireframes", ADV_PARAM_BOOL, 0, 0, 1, 1, NULL },
};

static struct state {
    adv_scene scene;
    adv_scene_csg prepared;
    adv_csg_renderer* renderer;
    adv_gl_mesh* wires;
    adv_classic classic;
    int expr;
} s;

static adv_result prepare(int expr)
{
    adv_scene_csg_deinit(&s.prepared);
    s.expr = expr;
    return adv_scene_csg_build(&s.prepared, &s.scene, expressions[expr], NULL, NULL);
}

static void cleanup(adv_demo_ctx* ctx);

static adv_result upload(void)
{
    size_t n = s.scene.primitive_count;
    s.wires = calloc(n, sizeof *s.wires);
    if (!s.wires)
        return ADV_ERR_OUT_OF_MEMORY;
    for (size_t i = 0; i < n; i++) {
        adv_result r = adv_gl_mesh_init_from_mesh(&s.wires[i], &s.scene.primitives[i].mesh, NULL);
        if (r != ADV_OK)
            return r;
    }
    return adv_csg_renderer_set_meshes(s.renderer, s.prepared.meshes, s.prepared.colors,
                                       s.prepared.shape_count);
}

static adv_result init(adv_demo_ctx* ctx)
{
    adv_result r =
        adv_scene_parse(&s.scene, scene_json, sizeof scene_json - 1, "csg demo", NULL, NULL);
    if (r == ADV_OK)
        r = prepare(adv_demo_param_choice(ctx, P_EXPR));
    if (r == ADV_OK)
        r = adv_csg_renderer_create(&s.renderer, NULL);
    if (r == ADV_OK)
        r = upload();
    if (r == ADV_OK)
        r = adv_classic_init(&s.classic);
    if (r != ADV_OK)
        cleanup(ctx);
    return r;
}

/* The primitives' edges, faint and not depth-tested: a ghost of what the expression cuts. */
static void draw_wires(adv_demo_ctx* ctx)
{
    adv_classic_state st;
    adv_classic_state_default(&st);
    glm_mat4_copy(ctx->view, st.modelview);
    glm_mat4_copy(ctx->proj, st.projection);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    for (size_t i = 0; i < s.scene.primitive_count; i++) {
        const float* c = s.scene.primitives[i].color;
        memcpy(st.color, (float[4]){ c[0], c[1], c[2], 0.14f }, sizeof st.color);
        adv_classic_draw(&s.classic, &st, &s.wires[i]);
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
}

static void frame(adv_demo_ctx* ctx)
{
    int expr = adv_demo_param_choice(ctx, P_EXPR);
    if (expr != s.expr && prepare(expr) != ADV_OK)
        return; /* logged; the previous picture stays */
    adv_csg_view v = { .width = ctx->width, .height = ctx->height };
    memcpy(v.view, ctx->view, sizeof v.view);
    memcpy(v.proj, ctx->proj, sizeof v.proj);
    memcpy(v.light, (float[4]){ -0.4f, 0.8f, 0.6f, 0.0f }, sizeof v.light);
    glClearColor(0.12f, 0.12f, 0.14f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    if (adv_csg_draw(s.renderer, &s.prepared.partials, &v, NULL) != ADV_OK)
        return;
    if (adv_demo_param_bool(ctx, P_WIRE))
        draw_wires(ctx);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    for (size_t i = 0; s.wires && i < s.scene.primitive_count; i++)
        adv_gl_mesh_deinit(&s.wires[i]);
    free(s.wires);
    adv_classic_deinit(&s.classic);
    adv_csg_renderer_destroy(s.renderer);
    adv_scene_csg_deinit(&s.prepared);
    adv_scene_deinit(&s.scene);
    s = (struct state){ 0 };
}

const adv_demo adv_demo_csg = {
    .name = "csg",
    .section = "3.6",
    .title = "Constructive Solid Geometry with the Stencil Buffer",
    .summary = "The CSG logo, (cube & ball) - (cx | cy | cz), by stencil parity; other "
               "expressions and wireframes of the primitives as parameters.",
    .params = params,
    .param_count = P_COUNT,
    .camera = { .orbit = { .yaw = 35, .pitch = 28, .distance = 6.5f } },
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
