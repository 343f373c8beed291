/* advgl_gl: stencil CSG (course 3.6) on GL 3.3 core.
 *
 * Per frame, for every partial product (target surface, trimming terms) and every layer of
 * its target:
 *   1. draw the target layer's depth into the scratch buffer S, scissored to the partial's
 *      projected bounds; layer k of a concave target is the k-th fragment per pixel, selected
 *      with a stencil counter (the course's Scount);
 *   2. classify: draw each trimming primitive with depth test GREATER and stencil INVERT on
 *      its own bit (up to 8 per round, the course's Sp per primitive), then one pass writes
 *      the far depth where the bits say "out" (inside a subtracted primitive, or outside an
 *      intersected one) and clears the bits; with GL 4.3 stencil texturing, a target with at
 *      most 7 trimming terms skips that pass and keeps its bits for step 3;
 *   3. draw the same target layer again into the output (the result buffers of
 *      adv_csg_render, or the caller's framebuffer for adv_csg_draw), lit, depth-tested
 *      against what it holds, keeping only the fragments whose pixel survived in S (read as
 *      S's depth < 1 or from its stencil bits: the course's Sa test after its depth restore;
 *      S is simply a second depth buffer, so nothing is saved or restored). The output's
 *      depth test makes the union of all partial products.
 * Partials whose screen rectangles do not overlap share one round through S (the course's
 * grouping between depth saves and restores, limited to the projected bounds). A partial
 * without trimming primitives (a plain union term) is drawn into the output directly.
 *
 * Three choices make it robust where the course's version is not:
 *   - Parity counts the trimming surfaces BEHIND the target point, with depth clamping on, so
 *     primitives cut by the near plane, primitives behind the far plane and an eye inside a
 *     primitive all count correctly (a ray from the point away from the eye is never clipped).
 *   - The target is drawn with a polygon offset pushing it slightly away from the eye: a point
 *     is classified as if just inside its own solid, so faces shared with or touching a
 *     trimming primitive resolve the way regularized set operations do instead of z-fighting.
 *   - A target whose convexity is not known exactly (not 1 by an exact test) has its
 *     fragments counted per pixel while its last declared layer is selected (the stencil
 *     counter ends at the count); one read of that counter gives how many layers really
 *     exist and where, and the missing ones are drawn in that tight rectangle. An
 *     underestimated convexity costs a small pass instead of a wrong picture.
 */
#include "internal.h"

#include <advgl/csg_gl.h>

#include <cglm/cglm.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "advgl_gl_shaders.h"

/* Push target depths away from the eye by this much (factor, units): see the comment above. */
#define TARGET_OFFSET_FACTOR 0.05f
#define TARGET_OFFSET_UNITS 4.0f
#define STENCIL_BITS 8
#define MAX_LAYERS 255 /* the stencil counter saturates at 255 */
#define MAX_BATCH 64
#define MAX_SHAPES 65534 /* ids are 16-bit, 0 means none */

typedef struct rect {
    int x0, y0, x1, y1; /* pixels, half-open; empty when x0 >= x1 or y0 >= y1 */
} rect;

typedef struct buffer {
    GLuint fbo, depth, color, id; /* color and id: the result only */
} buffer;

typedef struct item {
    const adv_csg_partial* partial;
    uint32_t layer;
    bool counted; /* layer selected by the stencil counter (else: nearest fragment) */
    rect r;
    bool by_stencil; /* survival read from S's stencil bits (no discard pass) */
    bool count_layers; /* the last declared layer of a counted target: read the counter */
    size_t partial_index;
    GLuint plain_mask, comp_mask; /* by_stencil: the round's parity bits */
    bool clip;                    /* target passes clipped to clip_min..clip_max */
    float clip_min[3], clip_max[3];
} item;

/* With stencil texturing, a single-layer target with at most this many trimming terms keeps
 * its classification in the stencil: bit 7 marks the drawn pixels, bits 0..6 the parities. */
#define DRAWN_BIT 0x80u
#define STENCIL_ROUND_BITS 7

/* The output pass's program: survival by depth, or by stencil bits. */
typedef struct target_program {
    adv_program program;
    GLint vp, scratch, check, size, origin, id, flip, color, eye, light, mask, want, clip_min, clip_max;
} target_program;

struct adv_csg_renderer {
    target_program target[2]; /* [by_stencil] */
    bool stencil_texturing;   /* GL 4.3 or ARB_stencil_texturing: target[1] exists */
    adv_program trim, fill, copy;
    GLint trim_vp, trim_clip_min, trim_clip_max, copy_color, copy_depth;
    adv_fullscreen triangle;
    struct extra_layers {
        uint32_t count; /* fragments per pixel at most: the layers that exist */
        rect r;         /* where there are more than the declared layers */
        bool clip;      /* the partial's target passes are clipped to its box: */
        float clip_min[3], clip_max[3];
    } * extra;          /* per partial, for the frame being drawn */
    size_t extra_capacity;
    bool* skip;         /* per trimming term: a plain term containing the partial's clip box */
    size_t skip_capacity;
    uint8_t* counts;    /* stencil read back, width * height */

    adv_gl_mesh* meshes;
    adv_box3* bounds;
    bool* convex; /* exactly convex: one layer, nothing counted */
    float** planes;      /* convex shapes: 4 floats (n, d: n.x <= d inside) per face, else NULL */
    size_t* plane_count;
    float (*colors)[4];
    size_t shape_count;

    int width, height;
    bool ids;
    buffer scratch, result;
    GLuint out_fbo;       /* where targets are drawn lit: result.fbo, or the caller's */
    int out_x, out_y;     /* the output's viewport origin */
    int scissor_x, scissor_y; /* origin of the bound framebuffer's rectangles */
    bool have_result;     /* the last call was a successful adv_csg_render */
    mat4 view_proj;
    float eye[3], light[4], background[4];
    rect* shape_rects;
    item* items;
    size_t item_capacity;
    adv_csg_stats stats;
};

/* ---- rectangles ---------------------------------------------------------------------------- */

static bool rect_empty(rect r) { return r.x0 >= r.x1 || r.y0 >= r.y1; }

static rect rect_intersect(rect a, rect b)
{
    return (rect){ a.x0 > b.x0 ? a.x0 : b.x0, a.y0 > b.y0 ? a.y0 : b.y0,
                   a.x1 < b.x1 ? a.x1 : b.x1, a.y1 < b.y1 ? a.y1 : b.y1 };
}

static rect rect_union(rect a, rect b)
{
    if (rect_empty(a))
        return b;
    if (rect_empty(b))
        return a;
    return (rect){ a.x0 < b.x0 ? a.x0 : b.x0, a.y0 < b.y0 ? a.y0 : b.y0,
                   a.x1 > b.x1 ? a.x1 : b.x1, a.y1 > b.y1 ? a.y1 : b.y1 };
}

static bool rect_overlap(rect a, rect b) { return !rect_empty(rect_intersect(a, b)); }

/* Bind S or the output, with the viewport and the origin rectangles are scissored at. */
static void bind_scratch(adv_csg_renderer* r)
{
    glBindFramebuffer(GL_FRAMEBUFFER, r->scratch.fbo);
    glViewport(0, 0, r->width, r->height);
    r->scissor_x = r->scissor_y = 0;
}

static void bind_output(adv_csg_renderer* r)
{
    glBindFramebuffer(GL_FRAMEBUFFER, r->out_fbo);
    glViewport(r->out_x, r->out_y, r->width, r->height);
    r->scissor_x = r->out_x;
    r->scissor_y = r->out_y;
}

static void scissor(const adv_csg_renderer* r, rect q)
{
    glScissor(r->scissor_x + q.x0, r->scissor_y + q.y0, q.x1 - q.x0, q.y1 - q.y0);
}

/* The pixels a box can cover: its corners projected, padded by a pixel. Conservative: the
 * whole screen when a corner is at or behind the eye plane. `cull_far`: empty when the box
 * lies wholly beyond the far plane (targets; trimming primitives count there too). */
static rect project_box(const adv_csg_renderer* r, const adv_box3* b, bool cull_far)
{
    rect screen = { 0, 0, r->width, r->height };
    if (adv_box3_is_empty(b))
        return (rect){ 0, 0, 0, 0 };
    float lo[2] = { INFINITY, INFINITY }, hi[2] = { -INFINITY, -INFINITY };
    bool all_far = true;
    for (int c = 0; c < 8; c++) {
        vec4 p = { (c & 1) ? b->max[0] : b->min[0], (c & 2) ? b->max[1] : b->min[1],
                   (c & 4) ? b->max[2] : b->min[2], 1.0f };
        vec4 q;
        glm_mat4_mulv((vec4*)r->view_proj, p, q);
        if (q[3] <= 1e-6f)
            return screen;
        all_far = all_far && q[2] > q[3];
        for (int i = 0; i < 2; i++) {
            float ndc = q[i] / q[3];
            lo[i] = fminf(lo[i], ndc);
            hi[i] = fmaxf(hi[i], ndc);
        }
    }
    if (cull_far && all_far)
        return (rect){ 0, 0, 0, 0 };
    float size[2] = { (float)r->width, (float)r->height };
    int v0[2], v1[2];
    for (int i = 0; i < 2; i++) {
        float a = (fmaxf(lo[i], -2.0f) * 0.5f + 0.5f) * size[i];
        float z = (fminf(hi[i], 2.0f) * 0.5f + 0.5f) * size[i];
        v0[i] = (int)floorf(a) - 1;
        v1[i] = (int)ceilf(z) + 1;
    }
    return rect_intersect((rect){ v0[0], v0[1], v1[0], v1[1] }, screen);
}

/* ---- buffers ------------------------------------------------------------------------------- */

static GLuint make_texture(GLenum internal, GLenum format, GLenum type, int w, int h)
{
    GLuint t = adv__gl_texture_2d(internal, format, type, GL_NEAREST, w, h);
    glBindTexture(GL_TEXTURE_2D, 0);
    return t;
}

static void buffer_deinit(buffer* g)
{
    glDeleteFramebuffers(1, &g->fbo);
    GLuint t[3] = { g->depth, g->color, g->id };
    glDeleteTextures(3, t);
    *g = (buffer){ 0 };
}

/* The scratch buffer is depth-stencil only; the result adds the colour and a 16-bit id. */
static adv_result buffer_init(buffer* g, int w, int h, bool result, const char* label)
{
    g->depth = make_texture(GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, w, h);
    glGenFramebuffers(1, &g->fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, g->fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D, g->depth, 0);
    if (result) {
        g->color = make_texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, w, h);
        g->id = make_texture(GL_R16UI, GL_RED_INTEGER, GL_UNSIGNED_SHORT, w, h);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, g->color, 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, g->id, 0);
        const GLenum bufs[2] = { GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1 };
        glDrawBuffers(2, bufs);
    } else {
        glDrawBuffer(GL_NONE);
        glReadBuffer(GL_NONE);
    }
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    adv_gl_label(GL_FRAMEBUFFER, g->fbo, label);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        adv_logf(ADV_LOG_ERROR, "CSG %s buffer %dx%d: %s", label, w, h, adv_gl_enum_name(status));
        buffer_deinit(g);
        return ADV_ERR_GL;
    }
    return ADV_OK;
}

/* S, and R when `result` (adv_csg_render) -- made at the first call that needs them. */
static adv_result ensure_buffers(adv_csg_renderer* r, int w, int h, bool result)
{
    if (r->width == w && r->height == h && r->scratch.fbo) {
        if (!result || r->result.fbo)
            return ADV_OK;
        return buffer_init(&r->result, w, h, true, "csg result");
    }
    buffer_deinit(&r->scratch);
    buffer_deinit(&r->result);
    r->width = r->height = 0;
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (w < 1 || h < 1 || w > max_size || h > max_size) {
        adv_logf(ADV_LOG_ERROR, "CSG: size %dx%d is outside 1..%d", w, h, max_size);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    free(r->counts);
    r->counts = malloc((size_t)w * (size_t)h);
    if (!r->counts)
        return ADV_ERR_OUT_OF_MEMORY;
    adv_result res = buffer_init(&r->scratch, w, h, false, "csg scratch");
    if (res == ADV_OK && result)
        res = buffer_init(&r->result, w, h, true, "csg result");
    if (res != ADV_OK) {
        buffer_deinit(&r->scratch);
        return res;
    }
    r->width = w;
    r->height = h;
    return ADV_OK;
}

/* ---- programs ------------------------------------------------------------------------------ */

static adv_result make_program(adv_program* p, const adv_shader_source* vs, const adv_shader_source* fs,
                               const char* label)
{
    return adv_program_init(p, &(adv_program_desc){ .vs = vs, .fs = fs, .label = label });
}

static adv_result init_target_program(target_program* t, bool by_stencil)
{
    adv_result res = adv_program_init(&t->program, &(adv_program_desc){
        .vs = &adv_glsl_csg_target_vert, .fs = &adv_glsl_csg_target_frag,
        .defines = by_stencil ? "#define STENCIL_SURVIVAL 1\n" : NULL,
        .label = by_stencil ? "csg target (stencil survival)" : "csg target" });
    if (res != ADV_OK)
        return res;
    const adv_program* p = &t->program;
    t->vp = adv_program_uniform(p, "u_view_proj");
    t->scratch = adv_program_uniform(p, "u_scratch");
    t->check = adv_program_uniform(p, "u_check");
    t->size = adv_program_uniform(p, "u_size");
    t->origin = adv_program_uniform(p, "u_origin");
    t->id = adv_program_uniform(p, "u_id");
    t->flip = adv_program_uniform(p, "u_flip");
    t->color = adv_program_uniform(p, "u_color");
    t->eye = adv_program_uniform(p, "u_eye");
    t->light = adv_program_uniform(p, "u_light");
    t->mask = adv_program_uniform(p, "u_mask");
    t->want = adv_program_uniform(p, "u_want");
    t->clip_min = adv_program_uniform(p, "u_clip_min");
    t->clip_max = adv_program_uniform(p, "u_clip_max");
    return ADV_OK;
}

static adv_result init_programs(adv_csg_renderer* r)
{
    r->stencil_texturing = epoxy_gl_version() >= 43 || epoxy_has_gl_extension("GL_ARB_stencil_texturing");
    adv_result res = init_target_program(&r->target[0], false);
    if (res == ADV_OK && r->stencil_texturing)
        res = init_target_program(&r->target[1], true);
    if (res == ADV_OK)
        res = make_program(&r->trim, &adv_glsl_csg_trim_vert, &adv_glsl_csg_trim_frag, "csg trim");
    if (res == ADV_OK)
        res = make_program(&r->fill, &adv_glsl_csg_fill_vert, &adv_glsl_csg_trim_frag, "csg discard");
    if (res == ADV_OK)
        res = make_program(&r->copy, &adv_glsl_fullscreen_vert, &adv_glsl_csg_copy_frag, "csg copy");
    if (res != ADV_OK)
        return res;
    r->trim_vp = adv_program_uniform(&r->trim, "u_view_proj");
    r->trim_clip_min = adv_program_uniform(&r->trim, "u_clip_min");
    r->trim_clip_max = adv_program_uniform(&r->trim, "u_clip_max");
    r->copy_color = adv_program_uniform(&r->copy, "u_color");
    r->copy_depth = adv_program_uniform(&r->copy, "u_depth");
    return ADV_OK;
}

adv_result adv_csg_renderer_create(adv_csg_renderer** out)
{
    ADV_ASSERT(out);
    *out = NULL;
    adv_csg_renderer* r = calloc(1, sizeof *r);
    if (!r)
        return ADV_ERR_OUT_OF_MEMORY;
    adv__gl_state saved;
    adv__gl_state_save(&saved);
    adv_result res = init_programs(r);
    if (res == ADV_OK)
        res = adv_fullscreen_init(&r->triangle);

    adv__gl_state_restore(&saved);
    if (res != ADV_OK) {
        adv_csg_renderer_destroy(r);
        return res;
    }
    *out = r;
    return ADV_OK;
}

static void free_shapes(adv_csg_renderer* r)
{
    for (size_t i = 0; i < r->shape_count; i++) {
        adv_gl_mesh_deinit(&r->meshes[i]);
        if (r->planes)
            free(r->planes[i]);
    }
    free(r->planes);
    free(r->plane_count);
    r->planes = NULL;
    r->plane_count = NULL;
    free(r->meshes);
    free(r->bounds);
    free(r->convex);
    free(r->colors);
    free(r->shape_rects);
    r->meshes = NULL;
    r->bounds = NULL;
    r->convex = NULL;
    r->colors = NULL;
    r->shape_rects = NULL;
    r->shape_count = 0;
}

void adv_csg_renderer_destroy(adv_csg_renderer* r)
{
    if (!r)
        return;
    free_shapes(r);
    free(r->items);
    buffer_deinit(&r->scratch);
    buffer_deinit(&r->result);
    adv_program_deinit(&r->target[0].program);
    adv_program_deinit(&r->target[1].program);
    adv_program_deinit(&r->trim);
    adv_program_deinit(&r->fill);
    adv_program_deinit(&r->copy);
    adv_fullscreen_deinit(&r->triangle);
    free(r->extra);
    free(r->skip);
    free(r->counts);
    free(r);
}

/* ---- shapes -------------------------------------------------------------------------------- */

/* Exactly convex (every vertex on or behind every face's plane, relative tolerance): the
 * face planes into *planes (malloc'd, 4 floats each: unit n and d, n.x <= d inside), else
 * false. Meshes too large to test in reasonable time count as not convex: their layers are
 * counted. */
static bool convex_planes(const adv_mesh* m, float** planes, size_t* count)
{
    *planes = NULL;
    *count = 0;
    if ((double)m->face_count * (double)m->vertex_count > 4e7)
        return false;
    float* pl = malloc(m->face_count * 4 * sizeof *pl);
    if (!pl)
        return false; /* only an optimisation is lost: the target is treated as concave */
    float tol = 1e-5f * adv_mesh_size(m);
    size_t n_planes = 0;
    for (size_t f = 0; f < m->face_count; f++) {
        const uint32_t* idx = adv_mesh_face(m, f);
        vec3 a, b, c, n;
        glm_vec3_copy(m->positions + 3 * idx[0], a);
        glm_vec3_sub(m->positions + 3 * idx[1], a, b);
        glm_vec3_sub(m->positions + 3 * idx[2], a, c);
        glm_vec3_cross(b, c, n);
        float len = glm_vec3_norm(n);
        if (len == 0.0f)
            continue; /* a degenerate triangle bounds nothing */
        glm_vec3_scale(n, 1.0f / len, n);
        for (size_t v = 0; v < m->vertex_count; v++) {
            vec3 d;
            glm_vec3_sub(m->positions + 3 * v, a, d);
            if (glm_vec3_dot(d, n) > tol) {
                free(pl);
                return false;
            }
        }
        glm_vec3_copy(n, pl + 4 * n_planes);
        pl[4 * n_planes + 3] = glm_vec3_dot(n, a);
        n_planes++;
    }
    *planes = pl;
    *count = n_planes;
    return true;
}

/* Whether every point of box b lies in the convex shape with these planes, allowing tol
 * outside: per plane, the box's farthest corner along n. */
static bool box_inside(const float* planes, size_t count, const float lo[3], const float hi[3], float tol)
{
    for (size_t i = 0; i < count; i++) {
        const float* p = planes + 4 * i;
        float far = 0.0f;
        for (int k = 0; k < 3; k++)
            far += p[k] * (p[k] > 0 ? hi[k] : lo[k]);
        if (far > p[3] + tol)
            return false;
    }
    return true;
}

static adv_result check_shape(const adv_csg_shape* s, size_t i)
{
    if (!s->mesh || s->mesh->vertex_count == 0 || s->mesh->face_count == 0) {
        adv_logf(ADV_LOG_ERROR, "CSG shape %zu: empty mesh", i);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (adv_mesh_validate(s->mesh, "CSG shape") != ADV_OK)
        return ADV_ERR_INVALID_ARGUMENT;
    for (size_t f = 0; f < s->mesh->face_count; f++) {
        if (adv_mesh_face_size(s->mesh, f) != 3) {
            adv_logf(ADV_LOG_ERROR, "CSG shape %zu: face %zu has %u vertices; triangulate first", i, f,
                     adv_mesh_face_size(s->mesh, f));
            return ADV_ERR_INVALID_ARGUMENT;
        }
    }
    return ADV_OK;
}

adv_result adv_csg_renderer_set_shapes(adv_csg_renderer* r, const adv_csg_shape* shapes, size_t count)
{
    ADV_ASSERT(r && (shapes || count == 0));
    free_shapes(r);
    if (count > MAX_SHAPES) {
        adv_logf(ADV_LOG_ERROR, "CSG: %zu primitives, at most %d", count, MAX_SHAPES);
        return ADV_ERR_LIMIT;
    }
    for (size_t i = 0; i < count; i++) {
        adv_result res = check_shape(&shapes[i], i);
        if (res != ADV_OK)
            return res;
    }
    if (count == 0)
        return ADV_OK;
    r->meshes = calloc(count, sizeof *r->meshes);
    r->bounds = calloc(count, sizeof *r->bounds);
    r->convex = calloc(count, sizeof *r->convex);
    r->colors = calloc(count, sizeof *r->colors);
    r->shape_rects = calloc(count, sizeof *r->shape_rects);
    r->planes = calloc(count, sizeof *r->planes);
    r->plane_count = calloc(count, sizeof *r->plane_count);
    if (!r->meshes || !r->bounds || !r->convex || !r->colors || !r->shape_rects || !r->planes ||
        !r->plane_count) {
        free_shapes(r);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    adv_result res = ADV_OK;
    for (size_t i = 0; i < count && res == ADV_OK; i++) {
        const adv_mesh* m = shapes[i].mesh;
        res = adv_gl_mesh_init(&r->meshes[i], &(adv_gl_mesh_desc){
            .positions = m->positions, .normals = m->normals, .vertex_count = m->vertex_count,
            .indices = m->indices, .index_count = m->face_offsets[m->face_count], .label = "csg shape" });
        r->shape_count = i + 1; /* so free_shapes releases what was made */
        adv_mesh_bounds(m, r->bounds[i].min, r->bounds[i].max);
        r->convex[i] = convex_planes(m, &r->planes[i], &r->plane_count[i]);
        memcpy(r->colors[i], shapes[i].color, sizeof r->colors[i]);
    }
    if (res != ADV_OK)
        free_shapes(r);
    return res;
}

adv_result adv_csg_renderer_set_meshes(adv_csg_renderer* r, const adv_mesh* const* meshes,
                                       const float (*colors)[4], size_t count)
{
    ADV_ASSERT(r && ((meshes && colors) || count == 0));
    adv_csg_shape* shapes = calloc(count ? count : 1, sizeof *shapes);
    if (!shapes)
        return ADV_ERR_OUT_OF_MEMORY;
    for (size_t i = 0; i < count; i++) {
        shapes[i].mesh = meshes[i];
        memcpy(shapes[i].color, colors[i], sizeof shapes[i].color);
    }
    adv_result res = adv_csg_renderer_set_shapes(r, shapes, count);
    free(shapes);
    return res;
}

/* ---- the passes ---------------------------------------------------------------------------- */

/* The clip box of the bound program (csg_trim.vert and csg_target.vert). Mesa's llvmpipe
 * (22.3) clips by the distances a shader writes even when GL_CLIP_DISTANCEi is disabled, so a
 * pass that must not be clipped gets a box that contains everything. */
static void set_clip_box(GLint u_min, GLint u_max, const float* lo, const float* hi)
{
    static const float all_lo[3] = { -1e30f, -1e30f, -1e30f }, all_hi[3] = { 1e30f, 1e30f, 1e30f };
    glUniform3fv(u_min, 1, lo ? lo : all_lo);
    glUniform3fv(u_max, 1, hi ? hi : all_hi);
}

/* Target passes are clipped to the item's box (GL_CLIP_DISTANCE0..5), trimming passes not. */
static void set_clip(const item* it, GLint u_min, GLint u_max)
{
    for (GLenum i = 0; i < 6; i++)
        adv__gl_set_enabled(GL_CLIP_DISTANCE0 + i, it->clip);
    set_clip_box(u_min, u_max, it->clip ? it->clip_min : NULL, it->clip ? it->clip_max : NULL);
}

static void clear_clip(void)
{
    for (GLenum i = 0; i < 6; i++)
        glDisable(GL_CLIP_DISTANCE0 + i);
}

/* Layer selection: fragment i (in drawing order) meets stencil value i; only i == layer
 * passes the stencil test, and every fragment counts, whatever the depth test says. */
static void select_layer(const item* it)
{
    if (!it->counted) {
        glDisable(GL_STENCIL_TEST);
        return;
    }
    glEnable(GL_STENCIL_TEST);
    glStencilMask(0xFF);
    glStencilFunc(GL_EQUAL, (GLint)it->layer, 0xFF);
    glStencilOp(GL_INCR, GL_INCR, GL_INCR);
}

/* After the counted draw of a target's last declared layer, S's stencil holds how many of
 * its fragments each pixel got: read it back and note how many layers exist, and where
 * there are more than declared. */
static void count_layers(adv_csg_renderer* r, const item* it)
{
    const adv_csg_partial* p = it->partial;
    struct extra_layers* e = &r->extra[it->partial_index];
    rect q = it->r;
    int w = q.x1 - q.x0, h = q.y1 - q.y0;
    GLint alignment;
    glGetIntegerv(GL_PACK_ALIGNMENT, &alignment);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(q.x0, q.y0, w, h, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, r->counts);
    glPixelStorei(GL_PACK_ALIGNMENT, alignment);
    rect more = { q.x1, q.y1, q.x0, q.y0 };
    uint32_t most = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            uint32_t c = r->counts[(size_t)y * (size_t)w + (size_t)x];
            most = c > most ? c : most;
            if (c > p->layers)
                more = rect_union(more, (rect){ q.x0 + x, q.y0 + y, q.x0 + x + 1, q.y0 + y + 1 });
        }
    e->count = most;
    e->r = more;
}

/* Step 1: the target layer's depth in the item's rectangle of S, pushed slightly away. */
static void draw_target_depth(adv_csg_renderer* r, const item* it)
{
    const adv_csg_partial* p = it->partial;
    scissor(r, it->r);
    glDepthMask(GL_TRUE);
    glStencilMask(0xFF);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glDisable(GL_DEPTH_CLAMP);
    glEnable(GL_CULL_FACE);
    glCullFace(p->back ? GL_FRONT : GL_BACK);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(TARGET_OFFSET_FACTOR, TARGET_OFFSET_UNITS);
    glDepthFunc(it->counted ? GL_ALWAYS : GL_LESS);
    select_layer(it);
    if (it->by_stencil) { /* mark the drawn pixels */
        glEnable(GL_STENCIL_TEST);
        glStencilMask(DRAWN_BIT);
        glStencilFunc(GL_ALWAYS, (GLint)DRAWN_BIT, DRAWN_BIT);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    }
    glUseProgram(r->trim.id);
    set_clip(it, r->trim_clip_min, r->trim_clip_max);
    adv_gl_mesh_draw(&r->meshes[p->target]);
    clear_clip();
    glDisable(GL_POLYGON_OFFSET_FILL);
    if (it->count_layers)
        count_layers(r, it);
    if (it->counted)
        glClear(GL_STENCIL_BUFFER_BIT); /* the counter's bits become parity bits */
    r->stats.layers++;
}

typedef struct trim_round {
    unsigned bits;     /* parity bits in use */
    GLuint plain_mask; /* bits of intersected primitives: must be 1 (inside) */
    GLuint comp_mask;  /* bits of subtracted primitives: must be 0 (outside) */
    rect where;        /* pixels the bits can be set on */
} trim_round;

static void set_trim_state(adv_csg_renderer* r)
{
    glUseProgram(r->trim.id);
    set_clip_box(r->trim_clip_min, r->trim_clip_max, NULL, NULL);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_GREATER); /* count surfaces behind the target point */
    glEnable(GL_DEPTH_CLAMP); /* ...including those beyond the far plane */
    glDisable(GL_CULL_FACE);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
}

/* Step 2b: far depth where the round's bits say "out", and the bits cleared everywhere. */
static void discard_outside(adv_csg_renderer* r, trim_round* t)
{
    if (t->bits == 0)
        return;
    scissor(r, t->where);
    glUseProgram(r->fill.id);
    glDisable(GL_DEPTH_CLAMP);
    glDepthFunc(GL_ALWAYS);
    glDepthMask(GL_TRUE);
    glStencilMask(0xFF);
    glStencilFunc(GL_NOTEQUAL, (GLint)t->plain_mask, t->plain_mask | t->comp_mask);
    glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
    adv_fullscreen_draw(&r->triangle);
    *t = (trim_round){ 0 };
    set_trim_state(r);
}

/* Step 2: classify the target pixels in it->r against every trimming term. A by_stencil
 * item (at most STENCIL_ROUND_BITS terms) keeps its one round of bits for the output pass. */
static void classify(adv_csg_renderer* r, const adv_csg_partials* ps, item* it)
{
    const adv_csg_partial* p = it->partial;
    set_trim_state(r);
    trim_round t = { 0 };
    for (size_t i = 0; i < p->count; i++) {
        const adv_csg_term* term = &ps->trims[p->first + i];
        if (r->skip[p->first + i])
            continue;
        rect where = it->r;
        if (term->complement) {
            /* Outside its projection the parity stays 0: "outside", which keeps the pixel. */
            where = rect_intersect(it->r, r->shape_rects[term->primitive]);
            if (rect_empty(where))
                continue;
        }
        GLuint bit = 1u << t.bits;
        glStencilMask(bit);
        scissor(r, where);
        adv_gl_mesh_draw(&r->meshes[term->primitive]);
        r->stats.trim_draws++;
        if (term->complement)
            t.comp_mask |= bit;
        else
            t.plain_mask |= bit;
        t.where = rect_union(t.where, where);
        if (++t.bits == STENCIL_BITS)
            discard_outside(r, &t);
    }
    if (it->by_stencil) {
        ADV_ASSERT(t.bits <= STENCIL_ROUND_BITS);
        it->plain_mask = t.plain_mask;
        it->comp_mask = t.comp_mask;
        return;
    }
    discard_outside(r, &t);
}

/* Step 3: the target layer lit into R where it survived in S (check) and is nearest. */
static void draw_target_color(adv_csg_renderer* r, const item* it, bool check)
{
    const adv_csg_partial* p = it->partial;
    scissor(r, it->r);
    if (it->counted) {
        glStencilMask(0xFF);
        glClear(GL_STENCIL_BUFFER_BIT);
    }
    glDisable(GL_DEPTH_CLAMP);
    glEnable(GL_CULL_FACE);
    glCullFace(p->back ? GL_FRONT : GL_BACK);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    select_layer(it);
    const target_program* t = &r->target[it->by_stencil];
    glUseProgram(t->program.id);
    glUniform1i(t->check, check);
    glUniform1ui(t->id, p->target + 1);
    glUniform1f(t->flip, p->back ? -1.0f : 1.0f);
    glUniform4fv(t->color, 1, r->colors[p->target]);
    if (it->by_stencil) {
        glUniform1ui(t->mask, DRAWN_BIT | it->plain_mask | it->comp_mask);
        glUniform1ui(t->want, DRAWN_BIT | it->plain_mask);
    }
    set_clip(it, t->clip_min, t->clip_max);
    adv_gl_mesh_draw(&r->meshes[p->target]);
    clear_clip();
}

/* Which of S's channels the output pass samples (a depth-stencil texture gives one). */
static void sample_scratch(adv_csg_renderer* r, bool stencil)
{
    if (!r->stencil_texturing)
        return;
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, r->scratch.depth);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_STENCIL_TEXTURE_MODE, stencil ? GL_STENCIL_INDEX : GL_DEPTH_COMPONENT);
}

static void run_batch(adv_csg_renderer* r, const adv_csg_partials* ps, item* batch, size_t n)
{
    bind_scratch(r);
    for (size_t i = 0; i < n; i++) {
        draw_target_depth(r, &batch[i]);
        classify(r, ps, &batch[i]);
    }
    bind_output(r);
    /* by_stencil items first, then the others: one texture-mode switch at most each way */
    for (int pass = 1; pass >= 0; pass--) {
        bool any = false;
        for (size_t i = 0; i < n; i++)
            any = any || batch[i].by_stencil == (pass == 1);
        if (!any)
            continue;
        sample_scratch(r, pass == 1);
        for (size_t i = 0; i < n; i++)
            if (batch[i].by_stencil == (pass == 1))
                draw_target_color(r, &batch[i], true);
    }
    sample_scratch(r, false);
    r->stats.merges += n;
    r->stats.batches++;
}

/* The layers the counter found beyond the declared convexity, each in the tight rectangle
 * where they exist. */
static void draw_extra_layers(adv_csg_renderer* r, const adv_csg_partials* ps)
{
    for (size_t i = 0; i < ps->count; i++) {
        const adv_csg_partial* p = &ps->partials[i];
        const struct extra_layers* e = &r->extra[i];
        uint32_t count = e->count < MAX_LAYERS ? e->count : MAX_LAYERS;
        for (uint32_t k = p->layers; k < count && !rect_empty(e->r); k++) {
            item it = { .partial = p, .partial_index = i, .layer = k, .counted = true, .r = e->r,
                        .clip = e->clip };
            memcpy(it.clip_min, e->clip_min, sizeof it.clip_min);
            memcpy(it.clip_max, e->clip_max, sizeof it.clip_max);
            run_batch(r, ps, &it, 1);
            r->stats.extra_layers++;
        }
    }
}

/* The partial's clip box -- its bounds (the target's box and every plain term's) grown by a
 * hair, so that faces lying on a box face are not cut at random -- and which trimming terms it
 * makes needless: a plain convex term that contains the whole box cannot discard anything
 * the clip leaves. Returns how many trimming terms are left, or -1 when a subtracted convex
 * term contains the whole box (nothing of the partial can survive). */
static long prepare_partial(adv_csg_renderer* r, const adv_csg_partials* ps, size_t i)
{
    const adv_csg_partial* p = &ps->partials[i];
    struct extra_layers* e = &r->extra[i];
    const adv_box3* b = &p->bounds;
    float size = 0.0f, magnitude = 0.0f;
    for (int k = 0; k < 3; k++) {
        size = fmaxf(size, b->max[k] - b->min[k]);
        magnitude = fmaxf(magnitude, fmaxf(fabsf(b->min[k]), fabsf(b->max[k])));
    }
    e->clip = !adv_box3_is_empty(b) && magnitude < 1e20f; /* not the "no bounds" box */
    float eps = 1e-5f * (size + magnitude);
    for (int k = 0; k < 3; k++) {
        e->clip_min[k] = b->min[k] - eps;
        e->clip_max[k] = b->max[k] + eps;
    }
    long left = 0;
    for (size_t t = 0; t < p->count; t++) {
        const adv_csg_term* term = &ps->trims[p->first + t];
        const float* planes = r->planes[term->primitive];
        bool skip = false;
        if (e->clip && planes) {
            size_t n = r->plane_count[term->primitive];
            if (term->complement && box_inside(planes, n, e->clip_min, e->clip_max, -eps))
                return -1;
            skip = !term->complement && box_inside(planes, n, e->clip_min, e->clip_max, 2.0f * eps);
        }
        r->skip[p->first + t] = skip;
        left += !skip;
    }
    return left;
}

static item make_item(const adv_csg_partial* p, size_t i, const struct extra_layers* e, rect where)
{
    item it = { .partial = p, .partial_index = i, .r = where, .clip = e->clip };
    memcpy(it.clip_min, e->clip_min, sizeof it.clip_min);
    memcpy(it.clip_max, e->clip_max, sizeof it.clip_max);
    return it;
}

static adv_result grow_frame_arrays(adv_csg_renderer* r, const adv_csg_partials* ps, size_t n)
{
    if (n > r->item_capacity) {
        item* grown = realloc(r->items, n * sizeof *grown);
        if (!grown)
            return ADV_ERR_OUT_OF_MEMORY;
        r->items = grown;
        r->item_capacity = n;
    }
    if (ps->count > r->extra_capacity) {
        struct extra_layers* grown = realloc(r->extra, ps->count * sizeof *grown);
        if (!grown)
            return ADV_ERR_OUT_OF_MEMORY;
        r->extra = grown;
        r->extra_capacity = ps->count;
    }
    if (ps->trim_count > r->skip_capacity) {
        bool* grown = realloc(r->skip, ps->trim_count * sizeof *grown);
        if (!grown)
            return ADV_ERR_OUT_OF_MEMORY;
        r->skip = grown;
        r->skip_capacity = ps->trim_count;
    }
    memset(r->extra, 0, ps->count * sizeof *r->extra);
    return ADV_OK;
}

/* The items (partial, layer) to classify, in partial order; a partial left without trimming
 * terms is drawn into the output at once instead (every layer: its depth test keeps the
 * nearest). */
static adv_result build_items(adv_csg_renderer* r, const adv_csg_partials* ps, size_t* count)
{
    size_t n = 0;
    for (size_t i = 0; i < ps->count; i++)
        n += ps->partials[i].layers < MAX_LAYERS ? ps->partials[i].layers : MAX_LAYERS;
    adv_result res = grow_frame_arrays(r, ps, n);
    if (res != ADV_OK)
        return res;
    n = 0;
    for (size_t i = 0; i < ps->count; i++) {
        const adv_csg_partial* p = &ps->partials[i];
        ADV_ASSERT(p->target < r->shape_count);
        rect where = project_box(r, &p->bounds, true);
        long left = rect_empty(where) ? -1 : prepare_partial(r, ps, i);
        if (left < 0)
            continue;
        r->stats.partials++;
        item it = make_item(p, i, &r->extra[i], where);
        if (left == 0) {
            draw_target_color(r, &it, false);
            continue;
        }
        /* Not a known-convex target: every layer by the counter, so layers partition. */
        uint32_t layers = p->layers < MAX_LAYERS ? p->layers : MAX_LAYERS;
        it.counted = !(p->layers == 1 && r->convex[p->target]);
        it.by_stencil = r->stencil_texturing && !it.counted && left <= STENCIL_ROUND_BITS;
        for (uint32_t k = 0; k < layers; k++) {
            r->items[n] = it;
            r->items[n].layer = k;
            r->items[n].count_layers = it.counted && k + 1 == layers;
            n++;
        }
    }
    *count = n;
    return ADV_OK;
}

static void set_view(adv_csg_renderer* r, const adv_csg_view* v)
{
    mat4 view, proj, inv_view; /* the caller's arrays need not be aligned for cglm */
    glm_mat4_ucopy((vec4*)v->view, view);
    glm_mat4_ucopy((vec4*)v->proj, proj);
    glm_mat4_mul(proj, view, r->view_proj);
    glm_mat4_inv(view, inv_view);
    glm_vec3_copy(inv_view[3], r->eye);
    memcpy(r->light, v->light, sizeof r->light);
    if (r->light[3] == 0.0f) /* a direction: the shader takes it normalised */
        glm_vec3_normalize(r->light);
    memcpy(r->background, v->background, sizeof r->background);
    for (size_t i = 0; i < r->shape_count; i++)
        r->shape_rects[i] = project_box(r, &r->bounds[i], false);
}

/* R: the background colour, no id, depth 1; draw buffers for the ids only when asked. */
static void clear_result(adv_csg_renderer* r)
{
    glBindFramebuffer(GL_FRAMEBUFFER, r->result.fbo);
    const GLenum bufs[2] = { GL_COLOR_ATTACHMENT0, r->ids ? GL_COLOR_ATTACHMENT1 : GL_NONE };
    glDrawBuffers(2, bufs);
    glDisable(GL_SCISSOR_TEST);
    glDepthMask(GL_TRUE);
    glStencilMask(0xFF);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    const GLuint zero_id[4] = { 0 };
    glClearBufferfv(GL_COLOR, 0, r->background);
    if (r->ids)
        glClearBufferuiv(GL_COLOR, 1, zero_id);
    glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0);
}

static void set_uniforms(adv_csg_renderer* r)
{
    for (int i = 0; i < 1 + r->stencil_texturing; i++) {
        const target_program* t = &r->target[i];
        glUseProgram(t->program.id);
        glUniformMatrix4fv(t->vp, 1, GL_FALSE, r->view_proj[0]);
        glUniform1i(t->scratch, 0);
        glUniform2f(t->size, (float)r->width, (float)r->height);
        glUniform2f(t->origin, (float)r->out_x, (float)r->out_y);
        glUniform3fv(t->eye, 1, r->eye);
        glUniform4fv(t->light, 1, r->light);
    }
    glUseProgram(r->trim.id);
    glUniformMatrix4fv(r->trim_vp, 1, GL_FALSE, r->view_proj[0]);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, r->scratch.depth); /* never sampled while S is drawn into */
    glBindSampler(0, 0);
}

/* Everything after the buffers: classify and draw every partial into the output. */
static adv_result draw_partials(adv_csg_renderer* r, const adv_csg_partials* ps, const adv_csg_view* v)
{
    set_view(r, v);
    set_uniforms(r);
    bind_output(r);
    glEnable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    size_t n = 0;
    adv_result res = build_items(r, ps, &n); /* draws the untrimmed partials into the output */
    /* Batches of items with pairwise disjoint rectangles share one round through S. */
    size_t start = 0;
    while (res == ADV_OK && start < n) {
        size_t end = start + 1;
        while (end < n && end - start < MAX_BATCH) {
            bool disjoint = true;
            for (size_t j = start; j < end && disjoint; j++)
                disjoint = !rect_overlap(r->items[j].r, r->items[end].r);
            if (!disjoint)
                break;
            end++;
        }
        run_batch(r, ps, r->items + start, end - start);
        start = end;
    }
    if (res == ADV_OK)
        draw_extra_layers(r, ps);
    return res;
}

adv_result adv_csg_render(adv_csg_renderer* r, const adv_csg_partials* ps, const adv_csg_view* v,
                          adv_csg_stats* stats)
{
    ADV_ASSERT(r && ps && v);
    r->stats = (adv_csg_stats){ 0 };
    adv__gl_state saved;
    adv__gl_state_save(&saved);
    adv_result res = ensure_buffers(r, v->width, v->height, true);
    if (res == ADV_OK) {
        r->out_fbo = r->result.fbo;
        r->out_x = r->out_y = 0;
        r->ids = v->ids;
        memcpy(r->background, v->background, sizeof r->background);
        clear_result(r);
        res = draw_partials(r, ps, v);
    }
    r->have_result = res == ADV_OK;
    adv__gl_state_restore(&saved);
    if (stats)
        *stats = r->stats;
    return res;
}

/* The bound draw framebuffer has a depth and a stencil buffer (what adv_csg_draw needs). */
static bool has_depth_stencil(GLint fbo)
{
    GLenum depth = fbo ? GL_DEPTH_ATTACHMENT : GL_DEPTH, stencil = fbo ? GL_STENCIL_ATTACHMENT : GL_STENCIL;
    GLint depth_bits = 0, stencil_bits = 0;
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, depth, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE,
                                          &depth_bits);
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, stencil,
                                          GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencil_bits);
    return depth_bits > 0 && stencil_bits >= 8;
}

adv_result adv_csg_draw(adv_csg_renderer* r, const adv_csg_partials* ps, const adv_csg_view* v,
                        adv_csg_stats* stats)
{
    ADV_ASSERT(r && ps && v);
    r->stats = (adv_csg_stats){ 0 };
    adv__gl_state saved;
    adv__gl_state_save(&saved);
    if (!has_depth_stencil(saved.draw_fbo)) {
        adv_logf(ADV_LOG_ERROR, "adv_csg_draw: the bound framebuffer needs a depth and an 8-bit stencil buffer");
        adv__gl_state_restore(&saved);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (saved.viewport[2] != v->width || saved.viewport[3] != v->height) {
        adv_logf(ADV_LOG_ERROR, "adv_csg_draw: the viewport is %dx%d but the view %dx%d", saved.viewport[2],
                 saved.viewport[3], v->width, v->height);
        adv__gl_state_restore(&saved);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_result res = ensure_buffers(r, v->width, v->height, false);
    if (res == ADV_OK) {
        r->out_fbo = (GLuint)saved.draw_fbo;
        r->out_x = saved.viewport[0];
        r->out_y = saved.viewport[1];
        r->ids = false;
        r->have_result = false; /* the result buffers are not drawn: nothing to read back */
        res = draw_partials(r, ps, v);
        r->out_fbo = 0;
    }
    adv__gl_state_restore(&saved);
    if (stats)
        *stats = r->stats;
    return res;
}

/* A blit copies depth only between identical depth formats, and never into a multisampled
 * or the default framebuffer: check the bound draw framebuffer. */
static bool can_blit_into(GLint fbo)
{
    if (fbo == 0)
        return false;
    GLint samples = 0, type = GL_NONE, depth = 0, stencil = 0;
    glGetIntegerv(GL_SAMPLE_BUFFERS, &samples);
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (samples != 0 || type == GL_NONE)
        return false;
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                          GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depth);
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_STENCIL_ATTACHMENT,
                                          GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencil);
    return depth == 24 && stencil == 8;
}

void adv_csg_shade(adv_csg_renderer* r)
{
    ADV_ASSERT(r && r->have_result);
    adv__gl_state saved;
    adv__gl_state_save(&saved);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    const GLint* vp = saved.viewport;
    if (can_blit_into(saved.draw_fbo)) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, r->result.fbo);
        glReadBuffer(GL_COLOR_ATTACHMENT0);
        glBlitFramebuffer(0, 0, r->width, r->height, vp[0], vp[1], vp[0] + r->width, vp[1] + r->height,
                          GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    } else {
        glDisable(GL_STENCIL_TEST);
        glDisable(GL_BLEND);
        glDisable(GL_CULL_FACE);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
        glUseProgram(r->copy.id);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, r->result.depth);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, r->result.color);
        glBindSampler(0, 0);
        glBindSampler(1, 0);
        glUniform1i(r->copy_color, 0);
        glUniform1i(r->copy_depth, 1);
        adv_fullscreen_draw(&r->triangle);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, 0);
    }
    adv__gl_state_restore(&saved);
}

/* ---- readback ------------------------------------------------------------------------------ */

/* Read one buffer of the result, bottom row first as GL gives it, into a top-row-first F32
 * image through `convert`. */
static adv_result read_result(adv_csg_renderer* r, adv_image* out, GLenum attachment, GLenum format,
                              GLenum type, size_t texel, float (*convert)(const void* texel))
{
    ADV_ASSERT(r && out);
    if (!r->have_result) {
        adv_logf(ADV_LOG_ERROR, "CSG readback: no adv_csg_render result (adv_csg_draw keeps none)");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    size_t w = (size_t)r->width, h = (size_t)r->height;
    unsigned char* raw = malloc(w * h * texel);
    if (!raw)
        return ADV_ERR_OUT_OF_MEMORY;
    adv_result res = adv_image_init(out, (uint32_t)w, (uint32_t)h, 1, ADV_PIXEL_F32, NULL);
    if (res != ADV_OK) {
        free(raw);
        return res;
    }
    GLint read_fbo, pack_alignment, read_buffer;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fbo);
    glGetIntegerv(GL_PACK_ALIGNMENT, &pack_alignment);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, r->result.fbo);
    glGetIntegerv(GL_READ_BUFFER, &read_buffer);
    if (attachment != GL_NONE)
        glReadBuffer(attachment);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, r->width, r->height, format, type, raw);
    glPixelStorei(GL_PACK_ALIGNMENT, pack_alignment);
    glReadBuffer((GLenum)read_buffer);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, (GLuint)read_fbo);
    for (size_t y = 0; y < h; y++) {
        float* row = (float*)((unsigned char*)out->pixels + (h - 1 - y) * out->stride);
        for (size_t x = 0; x < w; x++)
            row[x] = convert(raw + (y * w + x) * texel);
    }
    free(raw);
    return ADV_OK;
}

static float id_to_float(const void* texel)
{
    uint16_t id;
    memcpy(&id, texel, sizeof id);
    return (float)id / 65535.0f;
}

static float depth_to_float(const void* texel)
{
    float d;
    memcpy(&d, texel, sizeof d);
    return d;
}

adv_result adv_csg_read_ids(adv_csg_renderer* r, adv_image* out)
{
    if (!r->ids) {
        adv_logf(ADV_LOG_ERROR, "adv_csg_read_ids: the last adv_csg_render did not keep ids (view.ids)");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return read_result(r, out, GL_COLOR_ATTACHMENT1, GL_RED_INTEGER, GL_UNSIGNED_SHORT, 2, id_to_float);
}

adv_result adv_csg_read_depth(adv_csg_renderer* r, adv_image* out)
{
    return read_result(r, out, GL_NONE, GL_DEPTH_COMPONENT, GL_FLOAT, 4, depth_to_float);
}
