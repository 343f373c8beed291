/* advgl_gl: stencil CSG (course 3.6) on GL 3.3 core.
 *
 * Per frame, for every partial product (target surface, trimming terms) and every layer of
 * its target:
 *   1. draw the target layer into the scratch buffer S (depth, id, normal), scissored to the
 *      partial's projected bounds; layer k of a concave target is the k-th fragment per pixel,
 *      selected with a stencil counter (the course's Scount);
 *   2. classify: draw each trimming primitive with depth test GREATER and stencil INVERT on
 *      its own bit (up to 8 per round, the course's Sp per primitive), then one pass writes
 *      the far depth where the bits say "out" (inside a subtracted primitive, or outside an
 *      intersected one) and clears the bits;
 *   3. merge what survives into the result R by depth (the union of all partial products).
 * Partials whose screen rectangles do not overlap share one round through S (the course's
 * grouping between depth saves and restores, limited to the projected bounds).
 *
 * Three choices make it robust where the course's version is not:
 *   - Parity counts the trimming surfaces BEHIND the target point, with depth clamping on, so
 *     primitives cut by the near plane, primitives behind the far plane and an eye inside a
 *     primitive all count correctly (a ray from the point away from the eye is never clipped).
 *   - The target is drawn with a polygon offset pushing it slightly away from the eye: a point
 *     is classified as if just inside its own solid, so faces shared with or touching a
 *     trimming primitive resolve the way regularized set operations do instead of z-fighting.
 *   - A target whose convexity is not known exactly (not 1 by an exact test) gets further
 *     layers while an occlusion query still finds fragments, so an underestimated convexity
 *     costs a pass instead of a wrong picture.
 */
#include "internal.h"

#include <advgl/csg_render.h>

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

typedef struct gbuffer {
    GLuint fbo, depth, id, normal;
} gbuffer;

typedef struct item {
    const adv_csg_partial* partial;
    uint32_t layer;
    bool counted; /* layer selected by the stencil counter (else: nearest fragment) */
    rect r;
} item;

struct adv_csg_renderer {
    adv_program target, trim, fill, merge, shade;
    GLint target_vp, target_id, target_flip, trim_vp;
    GLint merge_depth, merge_id, merge_normal;
    GLint shade_depth, shade_id, shade_normal, shade_colors, shade_inv, shade_origin, shade_size,
        shade_eye, shade_light, shade_background;
    adv_fullscreen triangle;
    GLuint query;

    adv_gl_mesh* meshes;
    adv_box3* bounds;
    bool* convex; /* exactly convex: one layer, no probe */
    size_t shape_count;
    GLuint color_buffer, color_texture;

    int width, height;
    gbuffer scratch, result;
    float view_proj[16], inv_view_proj[16], eye[3], light[4], background[4];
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

static void scissor(rect r) { glScissor(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0); }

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
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)internal, w, h, 0, format, type, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    return t;
}

static void gbuffer_deinit(gbuffer* g)
{
    glDeleteFramebuffers(1, &g->fbo);
    GLuint t[3] = { g->depth, g->id, g->normal };
    glDeleteTextures(3, t);
    *g = (gbuffer){ 0 };
}

/* Depth-stencil, a 16-bit id and a half-float normal: the scratch and the result buffers. */
static adv_result gbuffer_init(gbuffer* g, int w, int h, const char* label)
{
    g->depth = make_texture(GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, w, h);
    g->id = make_texture(GL_R16UI, GL_RED_INTEGER, GL_UNSIGNED_SHORT, w, h);
    g->normal = make_texture(GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT, w, h);
    glGenFramebuffers(1, &g->fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, g->fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D, g->depth, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, g->id, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, g->normal, 0);
    const GLenum bufs[2] = { GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1 };
    glDrawBuffers(2, bufs);
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    adv_gl_label(GL_FRAMEBUFFER, g->fbo, label);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        adv_logf(ADV_LOG_ERROR, "CSG %s buffer %dx%d: %s", label, w, h, adv_gl_enum_name(status));
        gbuffer_deinit(g);
        return ADV_ERR_GL;
    }
    return ADV_OK;
}

static adv_result ensure_buffers(adv_csg_renderer* r, int w, int h)
{
    if (r->width == w && r->height == h && r->scratch.fbo)
        return ADV_OK;
    gbuffer_deinit(&r->scratch);
    gbuffer_deinit(&r->result);
    r->width = r->height = 0;
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (w < 1 || h < 1 || w > max_size || h > max_size) {
        adv_logf(ADV_LOG_ERROR, "CSG: size %dx%d is outside 1..%d", w, h, max_size);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_result res = gbuffer_init(&r->scratch, w, h, "csg scratch");
    if (res == ADV_OK)
        res = gbuffer_init(&r->result, w, h, "csg result");
    if (res != ADV_OK) {
        gbuffer_deinit(&r->scratch);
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

static adv_result init_programs(adv_csg_renderer* r)
{
    adv_result res = make_program(&r->target, &adv_glsl_csg_target_vert, &adv_glsl_csg_target_frag,
                                  "csg target");
    if (res == ADV_OK)
        res = make_program(&r->trim, &adv_glsl_csg_trim_vert, &adv_glsl_csg_trim_frag, "csg trim");
    if (res == ADV_OK)
        res = make_program(&r->fill, &adv_glsl_csg_fill_vert, &adv_glsl_csg_trim_frag, "csg discard");
    if (res == ADV_OK)
        res = make_program(&r->merge, &adv_glsl_fullscreen_vert, &adv_glsl_csg_merge_frag, "csg merge");
    if (res == ADV_OK)
        res = make_program(&r->shade, &adv_glsl_fullscreen_vert, &adv_glsl_csg_shade_frag, "csg shade");
    if (res != ADV_OK)
        return res;
    r->target_vp = adv_program_uniform(&r->target, "u_view_proj");
    r->target_id = adv_program_uniform(&r->target, "u_id");
    r->target_flip = adv_program_uniform(&r->target, "u_flip");
    r->trim_vp = adv_program_uniform(&r->trim, "u_view_proj");
    r->merge_depth = adv_program_uniform(&r->merge, "u_depth");
    r->merge_id = adv_program_uniform(&r->merge, "u_id");
    r->merge_normal = adv_program_uniform(&r->merge, "u_normal");
    r->shade_depth = adv_program_uniform(&r->shade, "u_depth");
    r->shade_id = adv_program_uniform(&r->shade, "u_id");
    r->shade_normal = adv_program_uniform(&r->shade, "u_normal");
    r->shade_colors = adv_program_uniform(&r->shade, "u_colors");
    r->shade_inv = adv_program_uniform(&r->shade, "u_inv_view_proj");
    r->shade_origin = adv_program_uniform(&r->shade, "u_origin");
    r->shade_size = adv_program_uniform(&r->shade, "u_size");
    r->shade_eye = adv_program_uniform(&r->shade, "u_eye");
    r->shade_light = adv_program_uniform(&r->shade, "u_light");
    r->shade_background = adv_program_uniform(&r->shade, "u_background");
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
    if (res == ADV_OK) {
        glGenQueries(1, &r->query);
        glGenBuffers(1, &r->color_buffer);
        glGenTextures(1, &r->color_texture);
    }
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
    for (size_t i = 0; i < r->shape_count; i++)
        adv_gl_mesh_deinit(&r->meshes[i]);
    free(r->meshes);
    free(r->bounds);
    free(r->convex);
    free(r->shape_rects);
    r->meshes = NULL;
    r->bounds = NULL;
    r->convex = NULL;
    r->shape_rects = NULL;
    r->shape_count = 0;
}

void adv_csg_renderer_destroy(adv_csg_renderer* r)
{
    if (!r)
        return;
    free_shapes(r);
    free(r->items);
    gbuffer_deinit(&r->scratch);
    gbuffer_deinit(&r->result);
    adv_program_deinit(&r->target);
    adv_program_deinit(&r->trim);
    adv_program_deinit(&r->fill);
    adv_program_deinit(&r->merge);
    adv_program_deinit(&r->shade);
    adv_fullscreen_deinit(&r->triangle);
    glDeleteQueries(1, &r->query);
    glDeleteBuffers(1, &r->color_buffer);
    glDeleteTextures(1, &r->color_texture);
    free(r);
}

/* ---- shapes -------------------------------------------------------------------------------- */

/* Exactly convex: every vertex on or behind every face's plane (relative tolerance). Meshes
 * too large to test in reasonable time count as not convex: they get the layer probe. */
static bool mesh_is_convex(const adv_mesh* m)
{
    if ((double)m->face_count * (double)m->vertex_count > 4e7)
        return false;
    float tol = 1e-5f * adv_mesh_size(m);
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
            if (glm_vec3_dot(d, n) > tol)
                return false;
        }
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

static adv_result upload_colors(adv_csg_renderer* r, const adv_csg_shape* shapes, size_t count)
{
    float* rgba = malloc(count * 4 * sizeof *rgba);
    if (!rgba)
        return ADV_ERR_OUT_OF_MEMORY;
    for (size_t i = 0; i < count; i++)
        memcpy(rgba + 4 * i, shapes[i].color, 4 * sizeof *rgba);
    glBindBuffer(GL_TEXTURE_BUFFER, r->color_buffer);
    glBufferData(GL_TEXTURE_BUFFER, (GLsizeiptr)(count * 4 * sizeof *rgba), rgba, GL_STATIC_DRAW);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    free(rgba);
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
    r->shape_rects = calloc(count, sizeof *r->shape_rects);
    if (!r->meshes || !r->bounds || !r->convex || !r->shape_rects) {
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
        r->convex[i] = mesh_is_convex(m);
    }
    if (res == ADV_OK)
        res = upload_colors(r, shapes, count);
    if (res != ADV_OK) {
        free_shapes(r);
        return res;
    }
    glBindTexture(GL_TEXTURE_BUFFER, r->color_texture);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, r->color_buffer);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    return ADV_OK;
}

/* ---- the passes ---------------------------------------------------------------------------- */

/* Step 1: the target layer's depth, id and normal, in the item's rectangle of S. */
static void draw_target(adv_csg_renderer* r, const item* it)
{
    const adv_csg_partial* p = it->partial;
    scissor(it->r);
    glDepthMask(GL_TRUE);
    glStencilMask(0xFF);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_DEPTH_CLAMP);
    glEnable(GL_CULL_FACE);
    glCullFace(p->back ? GL_FRONT : GL_BACK);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(TARGET_OFFSET_FACTOR, TARGET_OFFSET_UNITS);
    if (it->counted) {
        /* Fragment i (in drawing order) meets stencil value i; only i == layer passes. */
        glDepthFunc(GL_ALWAYS);
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_EQUAL, (GLint)it->layer, 0xFF);
        glStencilOp(GL_INCR, GL_INCR, GL_INCR);
    } else {
        glDepthFunc(GL_LESS);
        glDisable(GL_STENCIL_TEST);
    }
    glUseProgram(r->target.id);
    glUniform1ui(r->target_id, p->target + 1);
    glUniform1f(r->target_flip, p->back ? -1.0f : 1.0f);
    adv_gl_mesh_draw(&r->meshes[p->target]);
    glDisable(GL_POLYGON_OFFSET_FILL);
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
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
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
    scissor(t->where);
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

/* Step 2: classify the target pixels in it->r against every trimming term. */
static void classify(adv_csg_renderer* r, const adv_csg_partials* ps, const item* it)
{
    const adv_csg_partial* p = it->partial;
    set_trim_state(r);
    trim_round t = { 0 };
    for (size_t i = 0; i < p->count; i++) {
        const adv_csg_term* term = &ps->trims[p->first + i];
        rect where = it->r;
        if (term->complement) {
            /* Outside its projection the parity stays 0: "outside", which keeps the pixel. */
            where = rect_intersect(it->r, r->shape_rects[term->primitive]);
            if (rect_empty(where))
                continue;
        }
        GLuint bit = 1u << t.bits;
        glStencilMask(bit);
        scissor(where);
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
    discard_outside(r, &t);
}

/* Texture units 1..3 back to nothing (unit 0 is the saved state's). */
static void unbind_units(void)
{
    for (GLenum u = GL_TEXTURE1; u <= GL_TEXTURE3; u++) {
        glActiveTexture(u);
        glBindTexture(GL_TEXTURE_2D, 0);
        glBindTexture(GL_TEXTURE_BUFFER, 0);
    }
}

static void bind_gbuffer_textures(const gbuffer* g, GLint u_depth, GLint u_id, GLint u_normal)
{
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, g->depth);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, g->id);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, g->normal);
    glUniform1i(u_depth, 0);
    glUniform1i(u_id, 1);
    glUniform1i(u_normal, 2);
}

/* Step 3: the batch's surviving target pixels into the result, nearest wins. */
static void merge(adv_csg_renderer* r, const item* batch, size_t n)
{
    glBindFramebuffer(GL_FRAMEBUFFER, r->result.fbo);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_CLAMP);
    glDisable(GL_CULL_FACE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glUseProgram(r->merge.id);
    bind_gbuffer_textures(&r->scratch, r->merge_depth, r->merge_id, r->merge_normal);
    for (size_t i = 0; i < n; i++) {
        scissor(batch[i].r);
        adv_fullscreen_draw(&r->triangle);
    }
    r->stats.merges += n;
}

static void run_batch(adv_csg_renderer* r, const adv_csg_partials* ps, const item* batch, size_t n)
{
    glBindFramebuffer(GL_FRAMEBUFFER, r->scratch.fbo);
    for (size_t i = 0; i < n; i++) {
        draw_target(r, &batch[i]);
        classify(r, ps, &batch[i]);
    }
    merge(r, batch, n);
    r->stats.batches++;
}

/* Layers beyond the declared convexity of a target not known to be convex: draw the next
 * layer with an occlusion query and go on while it has fragments. */
static void probe_layers(adv_csg_renderer* r, const adv_csg_partials* ps, const adv_csg_partial* p, rect where)
{
    for (uint32_t k = p->layers; k < MAX_LAYERS; k++) {
        item it = { p, k, true, where };
        glBindFramebuffer(GL_FRAMEBUFFER, r->scratch.fbo);
        glBeginQuery(GL_ANY_SAMPLES_PASSED, r->query);
        draw_target(r, &it);
        glEndQuery(GL_ANY_SAMPLES_PASSED);
        GLuint any = 0;
        glGetQueryObjectuiv(r->query, GL_QUERY_RESULT, &any);
        if (!any)
            return;
        classify(r, ps, &it);
        merge(r, &it, 1);
        r->stats.batches++;
    }
}

static bool needs_probe(const adv_csg_renderer* r, const adv_csg_partial* p)
{
    return !(p->layers == 1 && r->convex[p->target]);
}

static adv_result build_items(adv_csg_renderer* r, const adv_csg_partials* ps, size_t* count)
{
    size_t n = 0;
    for (size_t i = 0; i < ps->count; i++)
        n += ps->partials[i].layers < MAX_LAYERS ? ps->partials[i].layers : MAX_LAYERS;
    if (n > r->item_capacity) {
        item* grown = realloc(r->items, n * sizeof *grown);
        if (!grown)
            return ADV_ERR_OUT_OF_MEMORY;
        r->items = grown;
        r->item_capacity = n;
    }
    n = 0;
    for (size_t i = 0; i < ps->count; i++) {
        const adv_csg_partial* p = &ps->partials[i];
        ADV_ASSERT(p->target < r->shape_count);
        rect where = project_box(r, &p->bounds, true);
        if (rect_empty(where))
            continue;
        /* Not a known-convex target: every layer by the counter, so layers partition. */
        bool counted = needs_probe(r, p);
        uint32_t layers = p->layers < MAX_LAYERS ? p->layers : MAX_LAYERS;
        for (uint32_t k = 0; k < layers; k++)
            r->items[n++] = (item){ p, k, counted, where };
        r->stats.partials++;
    }
    *count = n;
    return ADV_OK;
}

static void set_view(adv_csg_renderer* r, const adv_csg_view* v)
{
    glm_mat4_mul((vec4*)v->proj, (vec4*)v->view, (vec4*)r->view_proj);
    glm_mat4_inv((vec4*)r->view_proj, (vec4*)r->inv_view_proj);
    mat4 inv_view;
    glm_mat4_inv((vec4*)v->view, inv_view);
    glm_vec3_copy(inv_view[3], r->eye);
    memcpy(r->light, v->light, sizeof r->light);
    memcpy(r->background, v->background, sizeof r->background);
    for (size_t i = 0; i < r->shape_count; i++)
        r->shape_rects[i] = project_box(r, &r->bounds[i], false);
}

static void clear_result(adv_csg_renderer* r)
{
    glBindFramebuffer(GL_FRAMEBUFFER, r->result.fbo);
    glDisable(GL_SCISSOR_TEST);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    const GLuint zero_id[4] = { 0 };
    const GLfloat zero_normal[4] = { 0 };
    glClearBufferuiv(GL_COLOR, 0, zero_id);
    glClearBufferfv(GL_COLOR, 1, zero_normal);
    glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0);
}

adv_result adv_csg_render(adv_csg_renderer* r, const adv_csg_partials* ps, const adv_csg_view* v,
                          adv_csg_stats* stats)
{
    ADV_ASSERT(r && ps && v);
    r->stats = (adv_csg_stats){ 0 };
    adv__gl_state saved;
    adv__gl_state_save(&saved);
    adv_result res = ensure_buffers(r, v->width, v->height);
    size_t n = 0;
    if (res == ADV_OK) {
        set_view(r, v);
        res = build_items(r, ps, &n);
    }
    if (res != ADV_OK) {
        adv__gl_state_restore(&saved);
        return res;
    }
    clear_result(r);
    glViewport(0, 0, r->width, r->height);
    glEnable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glUseProgram(r->target.id);
    glUniformMatrix4fv(r->target_vp, 1, GL_FALSE, r->view_proj);
    glUseProgram(r->trim.id);
    glUniformMatrix4fv(r->trim_vp, 1, GL_FALSE, r->view_proj);

    /* Batches of items with pairwise disjoint rectangles share one round through S. */
    size_t start = 0;
    while (start < n) {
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
    for (size_t i = 0; i < ps->count; i++) {
        const adv_csg_partial* p = &ps->partials[i];
        rect where = project_box(r, &p->bounds, true);
        if (!rect_empty(where) && needs_probe(r, p))
            probe_layers(r, ps, p, where);
    }
    unbind_units();
    adv__gl_state_restore(&saved);
    if (stats)
        *stats = r->stats;
    return ADV_OK;
}

void adv_csg_shade(adv_csg_renderer* r)
{
    ADV_ASSERT(r && r->width > 0);
    adv__gl_state saved;
    adv__gl_state_save(&saved);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glUseProgram(r->shade.id);
    bind_gbuffer_textures(&r->result, r->shade_depth, r->shade_id, r->shade_normal);
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_BUFFER, r->color_texture);
    glUniform1i(r->shade_colors, 3);
    glUniformMatrix4fv(r->shade_inv, 1, GL_FALSE, r->inv_view_proj);
    glUniform2f(r->shade_origin, (float)saved.viewport[0], (float)saved.viewport[1]);
    glUniform2f(r->shade_size, (float)r->width, (float)r->height);
    glUniform3fv(r->shade_eye, 1, r->eye);
    glUniform4fv(r->shade_light, 1, r->light);
    glUniform4fv(r->shade_background, 1, r->background);
    adv_fullscreen_draw(&r->triangle);
    unbind_units();
    adv__gl_state_restore(&saved);
}

/* ---- readback ------------------------------------------------------------------------------ */

/* Read one buffer of the result, bottom row first as GL gives it, into a top-row-first F32
 * image through `convert`. */
static adv_result read_result(adv_csg_renderer* r, adv_image* out, GLenum attachment, GLenum format,
                              GLenum type, size_t texel, float (*convert)(const void* texel))
{
    ADV_ASSERT(r && out);
    if (r->width == 0)
        return ADV_ERR_INVALID_ARGUMENT;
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
    return read_result(r, out, GL_COLOR_ATTACHMENT0, GL_RED_INTEGER, GL_UNSIGNED_SHORT, 2, id_to_float);
}

adv_result adv_csg_read_depth(adv_csg_renderer* r, adv_image* out)
{
    return read_result(r, out, GL_NONE, GL_DEPTH_COMPONENT, GL_FLOAT, 4, depth_to_float);
}
