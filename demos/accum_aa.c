/* accum_aa: antialiasing with the accumulation buffer (course section 7.5). A fan of thin
 * bars, a square and a triangle at slight angles, flat-coloured, so every edge is a hard
 * step. Layout "panels": the same view four times, accumulated from 1, 4, 8 and 16 jittered
 * passes (in a row on wide outputs, else 1 and 4 on top, 8 and 16 below) (a row of that many dots marks each panel);
 * "single": one view from `passes` passes. The jittered loop is adv_accum_jitter. */
#include <advgl/accum.h>
#include <advgl/demo.h>

#include "demo_shaders.h"

#include <math.h>
#include <string.h>

enum { P_LAYOUT, P_PASSES, P_COUNT };

enum { LAYOUT_PANELS, LAYOUT_SINGLE };
static const char* const layouts[] = { "panels", "single", NULL };
static const char* const pass_names[] = {
    "1", "2", "3", "4", "5", "6", "8", "9", "12", "16", NULL
};
static const int pass_counts[] = { 1, 2, 3, 4, 5, 6, 8, 9, 12, 16 };
static const int panel_passes[4] = { 1, 4, 8, 16 };

static const adv_param params[P_COUNT] = {
    [P_LAYOUT] = { "layout", "panels: 1, 4, 8, 16 passes left to right; single: one view",
                   ADV_PARAM_CHOICE, 0, 0, 1, 1, layouts },
    [P_PASSES] = { "passes", "jittered passes of the single layout", ADV_PARAM_CHOICE, 9, 0, 9, 1,
                   pass_names },
};

#define FOVY  40.0f
#define ZNEAR 0.5f
#define ZFAR  20.0f

static const float background[4] = { 0.08f, 0.09f, 0.12f, 1.0f };

static struct state {
    adv_program program;
    GLint u_mvp;
    adv_gl_mesh shapes;
    adv_target frame; /* each pass draws here (the output's size) */
    adv_accum accum;
    mat4 view; /* this frame's view, for draw_scene */
} s;

/* ---- the scene: triangles with a colour per vertex ------------------------------------- */

enum { MAX_VERTICES = 96 };

typedef struct builder {
    float pos[MAX_VERTICES * 3];
    float col[MAX_VERTICES * 4];
    size_t n;
} builder;

static void add_triangle(builder* b, const float xy[3][2], float z, const float rgb[3])
{
    for (int i = 0; i < 3 && b->n < MAX_VERTICES; i++, b->n++) {
        float* p = b->pos + 3 * b->n;
        float* c = b->col + 4 * b->n;
        p[0] = xy[i][0], p[1] = xy[i][1], p[2] = z;
        c[0] = rgb[0], c[1] = rgb[1], c[2] = rgb[2], c[3] = 1.0f;
    }
}

/* A rectangle from (x, y) along angle_deg, `length` long and `width` wide. */
static void add_bar(builder* b, float x, float y, float angle_deg, float length, float width,
                    float z, const float rgb[3])
{
    float a = glm_rad(angle_deg);
    float ux = cosf(a), uy = sinf(a), nx = -uy * width * 0.5f, ny = ux * width * 0.5f;
    float ex = x + ux * length, ey = y + uy * length;
    const float c[4][2] = {
        { x - nx, y - ny }, { ex - nx, ey - ny }, { ex + nx, ey + ny }, { x + nx, y + ny }
    };
    add_triangle(
        b, (const float[3][2]){ { c[0][0], c[0][1] }, { c[1][0], c[1][1] }, { c[2][0], c[2][1] } },
        z, rgb);
    add_triangle(
        b, (const float[3][2]){ { c[0][0], c[0][1] }, { c[2][0], c[2][1] }, { c[3][0], c[3][1] } },
        z, rgb);
}

static void build_scene(builder* b)
{
    static const float white[3] = { 0.92f, 0.92f, 0.88f }, orange[3] = { 0.95f, 0.55f, 0.15f };
    static const float blue[3] = { 0.25f, 0.55f, 0.95f }, red[3] = { 0.85f, 0.2f, 0.25f };
    /* A fan of thin bars from the lower left: nearly horizontal to nearly vertical. */
    static const float angles[] = { 2, 6, 12, 24, 45, 68, 84, 88 };
    for (int i = 0; i < 8; i++)
        add_bar(b, -1.2f, -1.0f, angles[i], 1.9f, 0.035f, 0.01f * (float)i, i & 1 ? orange : white);
    /* A square turned by 8 degrees, and a triangle over it. */
    add_bar(b, 0.15f, 0.12f, 8.0f, 0.9f, 0.9f, 0.0f, blue);
    add_triangle(b, (const float[3][2]){ { 0.3f, -0.9f }, { 1.2f, -0.62f }, { 0.68f, 0.45f } },
                 0.05f, red);
}

static adv_result make_scene(void)
{
    builder b = { .n = 0 };
    build_scene(&b);
    return adv_gl_mesh_init(&s.shapes, &(adv_gl_mesh_desc){ .positions = b.pos,
                                                            .colors = b.col,
                                                            .vertex_count = b.n,
                                                            .label = "accum_aa shapes" });
}

/* One jittered pass: the scene with the pass's projection. */
static void draw_scene(const adv_accum_pass* pass, void* user)
{
    (void)user;
    mat4 proj, mvp;
    memcpy(proj, pass->proj, sizeof proj);
    glm_mat4_mul(proj, s.view, mvp);
    glClearColor(background[0], background[1], background[2], background[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glUseProgram(s.program.id);
    glUniformMatrix4fv(s.u_mvp, 1, GL_FALSE, &mvp[0][0]);
    adv_gl_mesh_draw(&s.shapes);
    glUseProgram(0);
    glDisable(GL_DEPTH_TEST);
}

static adv_result init(adv_demo_ctx* ctx)
{
    adv_result r =
        adv_program_init(&s.program, &(adv_program_desc){ .vs = &adv_glsl_accum_aa_vert,
                                                          .fs = &adv_glsl_accum_aa_frag });
    if (r != ADV_OK)
        return r;
    s.u_mvp = adv_program_uniform(&s.program, "u_mvp");
    r = make_scene();
    if (r == ADV_OK)
        r = adv_accum_fit(&s.accum, &s.frame, ctx->width, ctx->height);
    return r;
}

/* ---- labels: n dots per panel, and a line between panels ------------------------------- */

static void fill_rect(int x, int y, int w, int h, const float rgba[4])
{
    glScissor(x, y, w, h);
    glClearBufferfv(GL_COLOR, 0, rgba);
}

/* Panel p of n: four in a row on wide outputs, else a 2 x 2 grid read like text (1 and 4 on
 * top, 8 and 16 below). rect = x, y, width, height in GL window coordinates. */
static void panel_rect(const adv_demo_ctx* ctx, int p, int n, int rect[4])
{
    int cols = n == 4 && ctx->width < 2 * ctx->height ? 2 : n, rows = n / cols;
    int col = p % cols, row = p / cols;
    int x0 = col * ctx->width / cols, x1 = (col + 1) * ctx->width / cols;
    int y1 = ctx->height - row * ctx->height / rows;
    int y0 = ctx->height - (row + 1) * ctx->height / rows;
    rect[0] = x0, rect[1] = y0, rect[2] = x1 - x0, rect[3] = y1 - y0;
}

static void draw_labels(const adv_demo_ctx* ctx, int panels, const int* counts)
{
    static const float dot[4] = { 0.95f, 0.95f, 0.95f, 1.0f }, line[4] = { 0.4f, 0.4f, 0.45f, 1 };
    glEnable(GL_SCISSOR_TEST);
    for (int p = 0; p < panels; p++) {
        int r[4];
        panel_rect(ctx, p, panels, r);
        int size = r[2] >= 128 ? 4 : 2, pitch = 2 * size;
        for (int i = 0; i < counts[p]; i++) /* rows of 8, from the bottom left */
            fill_rect(r[0] + pitch / 2 + (i % 8) * pitch, r[1] + pitch / 2 + (i / 8) * pitch, size,
                      size, dot);
        if (r[0] > 0) /* separators on the left and top edges of inner panels */
            fill_rect(r[0] - 1, r[1], 2, r[3], line);
        if (r[1] + r[3] < ctx->height)
            fill_rect(r[0], r[1] + r[3] - 1, r[2], 2, line);
    }
    glDisable(GL_SCISSOR_TEST);
}

static void frame(adv_demo_ctx* ctx)
{
    adv_result r = adv_accum_fit(&s.accum, &s.frame, ctx->width, ctx->height);
    bool single = adv_demo_param_choice(ctx, P_LAYOUT) == LAYOUT_SINGLE || ctx->width < 4;
    int panels = single ? 1 : 4;
    int counts[4];
    glm_mat4_copy(ctx->view, s.view);
    for (int p = 0; p < panels && r == ADV_OK; p++) {
        int v[4];
        panel_rect(ctx, p, panels, v);
        counts[p] = single ? pass_counts[adv_demo_param_choice(ctx, P_PASSES)] : panel_passes[p];
        r = adv_accum_jitter(&s.accum,
                             &(adv_accum_jitter_desc){ .frame = &s.frame,
                                                       .samples = counts[p],
                                                       .viewport = { v[0], v[1], v[2], v[3] },
                                                       .projection = ADV_ACCUM_PERSPECTIVE,
                                                       .fovy_degrees = FOVY,
                                                       .aspect = (double)v[2] / v[3],
                                                       .znear = ZNEAR,
                                                       .zfar = ZFAR,
                                                       .draw = draw_scene });
    }
    if (r == ADV_OK)
        r = adv_accum_return(&s.accum, ctx->fbo, 1.0f);
    if (r != ADV_OK) {
        adv_logf(ADV_LOG_ERROR, "accum_aa: %s", adv_result_string(r));
        return;
    }
    draw_labels(ctx, panels, counts);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_accum_deinit(&s.accum);
    adv_target_deinit(&s.frame);
    adv_gl_mesh_deinit(&s.shapes);
    adv_program_deinit(&s.program);
}

const adv_demo adv_demo_accum_aa = {
    .name = "accum_aa",
    .section = "7.5",
    .title = "Antialiasing with the accumulation buffer",
    .summary = "Thin bars, a square and a triangle at slight angles from 1, 4, 8 and 16 "
               "jittered passes accumulated (that many dots under each): jaggies, then "
               "smooth edges.",
    .params = params,
    .param_count = P_COUNT,
    .camera = { .fovy = FOVY,
                .near_plane = ZNEAR,
                .far_plane = ZFAR,
                .orbit = { .distance = 3.6f } },
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
