/* advgl_gl: stencil CSG (course 3.6) on GL 3.3 core -- the entry points and the frame.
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
 *
 * The passes are in csg_gl_passes.c, the buffers, programs and shapes in csg_gl_resources.c
 * (csg_gl_internal.h lists the parts); the culling geometry is advgl_geom's (advgl/csg.h).
 */
#include "csg_gl_internal.h"

#include <math.h>
#include <string.h>

/* ---- the renderer -------------------------------------------------------------------------- */

adv_result adv_csg_renderer_create(adv_csg_renderer** out, const adv_csg_renderer_desc* desc)
{
    ADV_ASSERT(out);
    *out = NULL;
    const adv_allocator* a = desc ? desc->allocator : NULL;
    adv_csg_renderer* r = adv_calloc(a, 1, sizeof *r);
    if (!r)
        return ADV_ERR_OUT_OF_MEMORY;
    r->allocator = a;
    adv__gl_state saved; /* all of it, but the passes bind textures on units 0 and 1 only */
    adv__gl_state_save_only(&saved, ADV__GL_ALL | ADV__GL_UNITS(2));
    adv_result res = adv__csg_programs_init(r);
    adv__gl_state_restore(&saved);
    if (res != ADV_OK) {
        adv_csg_renderer_destroy(r);
        return res;
    }
    *out = r;
    return ADV_OK;
}

void adv_csg_renderer_destroy(adv_csg_renderer* r)
{
    if (!r)
        return;
    adv__csg_shapes_free(r);
    adv__csg_frame_free(r);
    adv__csg_buffers_deinit(r);
    adv__csg_programs_deinit(r);
    adv_free(r->allocator, r);
}

adv_result adv_csg_renderer_set_shapes(adv_csg_renderer* r, const adv_csg_shape* shapes,
                                       size_t count)
{
    ADV_ASSERT(r && (shapes || count == 0));
    adv__gl_state saved; /* all of it, but the passes bind textures on units 0 and 1 only */
    adv__gl_state_save_only(&saved, ADV__GL_ALL | ADV__GL_UNITS(2));
    adv_result res = adv__csg_shapes_set(r, shapes, count);
    adv__gl_state_restore(&saved);
    return res;
}

adv_result adv_csg_renderer_set_meshes(adv_csg_renderer* r, const adv_mesh* const* meshes,
                                       const float (*colors)[4], size_t count)
{
    ADV_ASSERT(r && ((meshes && colors) || count == 0));
    adv_csg_shape* shapes = adv_calloc(r->allocator, count ? count : 1, sizeof *shapes);
    if (!shapes)
        return ADV_ERR_OUT_OF_MEMORY;
    for (size_t i = 0; i < count; i++) {
        shapes[i].mesh = meshes[i];
        memcpy(shapes[i].color, colors[i], sizeof shapes[i].color);
    }
    adv_result res = adv_csg_renderer_set_shapes(r, shapes, count);
    adv_free(r->allocator, shapes);
    return res;
}

/* ---- the frame ----------------------------------------------------------------------------- */

/* The partial's clip box -- its bounds (the target's box and every plain term's) grown by a
 * hair, so that faces lying on a box face are not cut at random -- and which trimming terms it
 * makes needless: a plain convex term that contains the whole box cannot discard anything
 * the clip leaves. Returns how many trimming terms are left, or -1 when a subtracted convex
 * term contains the whole box (nothing of the partial can survive). */
static long prepare_partial(adv_csg_renderer* r, const adv_csg_partials* ps, size_t i)
{
    const adv_csg_partial* p = &ps->partials[i];
    adv__csg_clip* c = &r->extra[i].clip;
    const adv_box3* b = &p->bounds;
    float size = 0.0f, magnitude = 0.0f;
    for (int k = 0; k < 3; k++) {
        size = fmaxf(size, b->max[k] - b->min[k]);
        magnitude = fmaxf(magnitude, fmaxf(fabsf(b->min[k]), fabsf(b->max[k])));
    }
    c->clip = !adv_box3_is_empty(b) && magnitude < 1e20f; /* not the "no bounds" box */
    float eps = 1e-5f * (size + magnitude);
    for (int k = 0; k < 3; k++) {
        c->box.min[k] = b->min[k] - eps;
        c->box.max[k] = b->max[k] + eps;
    }
    long left = 0;
    for (size_t t = 0; t < p->count; t++) {
        const adv_csg_term* term = &ps->trims[p->first + t];
        const adv_csg_plane* planes = r->planes[term->primitive];
        bool skip = false;
        if (c->clip && planes) {
            size_t n = r->plane_count[term->primitive];
            if (term->complement && adv_csg_box_inside(&c->box, planes, n, -eps))
                return -1;
            skip = !term->complement && adv_csg_box_inside(&c->box, planes, n, 2.0f * eps);
        }
        r->skip[p->first + t] = skip;
        left += !skip;
    }
    return left;
}

/* A single-layer target trimmed by subtracted terms only survives wherever none of them
 * projects (their parity stays 0 there): the target is drawn directly, unclassified, in its
 * rectangle less the union of theirs (up to four bands), and the rectangle left to classify
 * is returned (the item's own when some trimming term is intersected). */
static adv_csg_rect classify_only_where_trimmed(adv_csg_renderer* r, const adv_csg_partials* ps,
                                               const adv__csg_item* it)
{
    const adv_csg_partial* p = it->partial;
    adv_csg_rect u = { 0, 0, 0, 0 };
    for (size_t t = 0; t < p->count; t++) {
        const adv_csg_term* term = &ps->trims[p->first + t];
        if (r->skip[p->first + t])
            continue;
        if (!term->complement)
            return it->r;
        u = adv_csg_rect_union(u, adv_csg_rect_intersect(it->r, r->shape_rects[term->primitive]));
    }
    adv_csg_rect q = it->r;
    if (adv_csg_rect_is_empty(u))
        u = (adv_csg_rect){ q.x0, q.y0, q.x0, q.y0 };
    const adv_csg_rect bands[4] = {
        { q.x0, q.y0, q.x1, u.y0 }, /* below */
        { q.x0, u.y1, q.x1, q.y1 }, /* above */
        { q.x0, u.y0, u.x0, u.y1 }, /* left */
        { u.x1, u.y0, q.x1, u.y1 }, /* right */
    };
    for (int b = 0; b < 4; b++) {
        if (adv_csg_rect_is_empty(bands[b]))
            continue;
        adv__csg_item* direct = &r->direct[r->direct_count++];
        *direct = *it;
        direct->r = bands[b];
    }
    return u;
}

/* The items (partial, layer) to classify, in partial order; a partial left without trimming
 * terms (every layer: the output's depth test keeps the nearest), and the bands of a target
 * drawn unclassified, go to r->direct instead, drawn into the output with the first batch's
 * output passes (draw_partials). */
static adv_result build_items(adv_csg_renderer* r, const adv_csg_partials* ps, size_t* count)
{
    size_t n = 0;
    for (size_t i = 0; i < ps->count; i++)
        n += ps->partials[i].layers < ADV__CSG_MAX_LAYERS ? ps->partials[i].layers
                                                          : ADV__CSG_MAX_LAYERS;
    /* after the classified items, room for the direct ones: a partial or four bands each */
    adv_result res = adv__csg_frame_reserve(r, ps, n + 4 * ps->count);
    if (res != ADV_OK)
        return res;
    r->direct = r->items + n;
    r->direct_count = 0;
    n = 0;
    for (size_t i = 0; i < ps->count; i++) {
        const adv_csg_partial* p = &ps->partials[i];
        ADV_ASSERT(p->target < r->shape_count);
        if (adv__csg_scs_drawn(r, p))
            continue; /* its product is drawn (csg_gl_scs.c) */
        adv_csg_rect where =
            adv_csg_box_rect(&p->bounds, (const float*)r->view_proj, r->width, r->height, true);
        long left = adv_csg_rect_is_empty(where) ? -1 : prepare_partial(r, ps, i);
        if (left < 0)
            continue;
        r->stats.partials++;
        adv__csg_item it = {
            .partial = p, .partial_index = i, .r = where, .clip = r->extra[i].clip
        };
        if (left == 0) {
            r->direct[r->direct_count++] = it;
            continue;
        }
        /* Not a known-convex target: every layer by the counter, so layers partition. */
        uint32_t layers = p->layers < ADV__CSG_MAX_LAYERS ? p->layers : ADV__CSG_MAX_LAYERS;
        it.counted = !(p->layers == 1 && r->planes[p->target] != NULL);
        if (!it.counted)
            it.r = classify_only_where_trimmed(r, ps, &it);
        if (adv_csg_rect_is_empty(it.r))
            continue; /* drawn whole, directly */
        it.by_stencil = r->stencil_texturing && !it.counted && left <= ADV__CSG_STENCIL_ROUND_BITS;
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
    /* The caller's arrays need not be aligned for cglm: memcpy, since a cast to vec4* tells
     * the compiler they are (it loaded them with movaps, which faults on 8-byte alignment). */
    mat4 view, proj, inv_view;
    memcpy(view, v->view, sizeof view);
    memcpy(proj, v->proj, sizeof proj);
    glm_mat4_mul(proj, view, r->view_proj);
    glm_mat4_inv(view, inv_view);
    glm_vec3_copy(inv_view[3], r->eye);
    memcpy(r->light, v->light, sizeof r->light);
    if (r->light[3] == 0.0f) /* a direction: the shader takes it normalised */
        glm_vec3_normalize(r->light);
    memcpy(r->background, v->background, sizeof r->background);
    for (size_t i = 0; i < r->shape_count; i++)
        r->shape_rects[i] =
            adv_csg_box_rect(&r->bounds[i], (const float*)r->view_proj, r->width, r->height, false);
}

/* The layers the counter found beyond the declared convexity, each in the tight rectangle
 * where they exist. */
static void draw_extra_layers(adv_csg_renderer* r, const adv_csg_partials* ps)
{
    for (size_t i = 0; i < ps->count; i++) {
        const adv_csg_partial* p = &ps->partials[i];
        const adv__csg_extra* e = &r->extra[i];
        uint32_t count = e->count < ADV__CSG_MAX_LAYERS ? e->count : ADV__CSG_MAX_LAYERS;
        for (uint32_t k = p->layers; k < count && !adv_csg_rect_is_empty(e->r); k++) {
            adv__csg_item it = { .partial = p,
                                 .partial_index = i,
                                 .layer = k,
                                 .counted = true,
                                 .r = e->r,
                                 .clip = e->clip };
            adv__csg_run_batch(r, ps, &it, 1);
            r->stats.extra_layers++;
        }
    }
}

/* Everything after the buffers: classify and draw every partial into the output. Items with
 * pairwise disjoint rectangles share one round through S. A few direct draws go with the
 * first round's output passes (adv__csg_run_batch), saving a scene; many go first. */
static adv_result draw_partials(adv_csg_renderer* r, const adv_csg_partials* ps,
                                const adv_csg_view* v)
{
    set_view(r, v);
    adv__csg_begin_frame(r);
    size_t n = 0;
    r->direct_count = 0;
    adv_result res = adv__csg_scs_frame(r, ps, v); /* the products SCS draws */
    if (res == ADV_OK)
        res = build_items(r, ps, &n); /* and the untrimmed partials, to draw directly */
    if (res == ADV_OK && r->direct_count > ADV__CSG_DEFER_DIRECT_MAX)
        adv__csg_draw_direct(r); /* many: set up while the rasteriser has them to work on */
    size_t start = 0;
    while (res == ADV_OK && start < n) {
        size_t end = start + 1;
        while (end < n && end - start < ADV__CSG_MAX_BATCH) {
            bool disjoint = true;
            for (size_t j = start; j < end && disjoint; j++)
                disjoint = !adv_csg_rect_overlap(r->items[j].r, r->items[end].r);
            if (!disjoint)
                break;
            end++;
        }
        adv__csg_run_batch(r, ps, r->items + start, end - start);
        start = end;
    }
    if (res == ADV_OK)
        adv__csg_draw_direct(r); /* without a round: the output is still bound */
    if (res == ADV_OK)
        draw_extra_layers(r, ps);
    return res;
}

/* The bound draw framebuffer has a depth and a stencil buffer (what adv_csg_draw needs). */
static bool has_depth_stencil(void)
{
    return adv__gl_draw_attachment_bits(false) > 0 && adv__gl_draw_attachment_bits(true) >= 8;
}

/* adv_csg_draw's checks of the bound framebuffer and viewport, logged. */
static adv_result check_draw_target(const adv__gl_state* s, const adv_csg_view* v)
{
    if (!has_depth_stencil()) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_csg_draw: the bound framebuffer needs a depth and an 8-bit stencil buffer");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (s->viewport[2] != v->width || s->viewport[3] != v->height) {
        adv_logf(ADV_LOG_ERROR, "adv_csg_draw: the viewport is %dx%d but the view %dx%d",
                 s->viewport[2], s->viewport[3], v->width, v->height);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return ADV_OK;
}

/* One frame around draw_partials, with the caller's state saved and restored: into the
 * result buffers (adv_csg_render), or into the bound framebuffer (adv_csg_draw, `bound`). */
static adv_result run_frame(adv_csg_renderer* r, const adv_csg_partials* ps, const adv_csg_view* v,
                            bool bound, adv_csg_stats* stats)
{
    ADV_ASSERT(r && ps && v);
    r->stats = (adv_csg_stats){ 0 };
    adv__gl_state saved; /* all of it, but the passes bind textures on units 0 to 2 only */
    adv__gl_state_save_only(&saved, ADV__GL_ALL | ADV__GL_UNITS(3));
    adv_result res = bound ? check_draw_target(&saved, v) : ADV_OK;
    if (res == ADV_OK) {
        r->have_result = false; /* until this frame's result exists */
        res = adv__csg_buffers_ensure(r, v->width, v->height, !bound);
    }
    if (res == ADV_OK) {
        r->out_fbo = bound ? (GLuint)saved.draw_fbo : r->result.fbo;
        r->out_x = bound ? saved.viewport[0] : 0;
        r->out_y = bound ? saved.viewport[1] : 0;
        r->ids = !bound && v->ids;
        GLint samples = 0;
        if (bound)
            glGetIntegerv(GL_SAMPLE_BUFFERS, &samples);
        r->out_multisampled = samples > 0;
        if (!bound) {
            memcpy(r->background, v->background, sizeof r->background);
            adv__csg_clear_result(r);
        }
        res = draw_partials(r, ps, v);
        r->have_result = !bound && res == ADV_OK;
        r->out_fbo = 0;
    }
    adv__gl_state_restore(&saved);
    if (stats)
        *stats = r->stats;
    return res;
}

adv_result adv_csg_render(adv_csg_renderer* r, const adv_csg_partials* ps, const adv_csg_view* v,
                          adv_csg_stats* stats)
{
    return run_frame(r, ps, v, false, stats);
}

adv_result adv_csg_draw(adv_csg_renderer* r, const adv_csg_partials* ps, const adv_csg_view* v,
                        adv_csg_stats* stats)
{
    return run_frame(r, ps, v, true, stats);
}

/* A blit copies depth only between identical depth formats, and never into a multisampled
 * or the default framebuffer: check the bound draw framebuffer. */
static bool can_blit_into(GLint fbo)
{
    if (fbo == 0)
        return false;
    GLint samples = 0;
    glGetIntegerv(GL_SAMPLE_BUFFERS, &samples);
    return samples == 0 && adv__gl_draw_attachment_bits(false) == 24 &&
           adv__gl_draw_attachment_bits(true) == 8;
}

void adv_csg_shade(adv_csg_renderer* r)
{
    ADV_ASSERT(r && r->have_result);
    adv__gl_state saved; /* all of it, but the passes bind textures on units 0 and 1 only */
    adv__gl_state_save_only(&saved, ADV__GL_ALL | ADV__GL_UNITS(2));
    adv__csg_copy_result(r, saved.viewport, can_blit_into(saved.draw_fbo));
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
    unsigned char* raw = adv_alloc(r->allocator, w * h * texel);
    if (!raw)
        return ADV_ERR_OUT_OF_MEMORY;
    adv_result res = adv_image_init(out, (uint32_t)w, (uint32_t)h, 1, ADV_PIXEL_F32, r->allocator);
    if (res != ADV_OK) {
        adv_free(r->allocator, raw);
        return res;
    }
    GLint read_fbo, read_buffer;
    adv__gl_pixel_store pack;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fbo);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, r->result.fbo);
    glGetIntegerv(GL_READ_BUFFER, &read_buffer);
    if (attachment != GL_NONE)
        glReadBuffer(attachment);
    adv__gl_pack_begin(&pack, NULL);
    glReadPixels(0, 0, r->width, r->height, format, type, raw);
    adv__gl_pack_set(&pack);
    glReadBuffer((GLenum)read_buffer);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, (GLuint)read_fbo);
    for (size_t y = 0; y < h; y++) {
        float* row = (float*)((unsigned char*)out->pixels + (h - 1 - y) * out->stride);
        for (size_t x = 0; x < w; x++)
            row[x] = convert(raw + (y * w + x) * texel);
    }
    adv_free(r->allocator, raw);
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
    ADV_ASSERT(r && out);
    if (!r->ids) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_csg_read_ids: the last adv_csg_render did not keep ids (view.ids)");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return read_result(r, out, GL_COLOR_ATTACHMENT1, GL_RED_INTEGER, GL_UNSIGNED_SHORT, 2,
                       id_to_float);
}

adv_result adv_csg_read_depth(adv_csg_renderer* r, adv_image* out)
{
    return read_result(r, out, GL_NONE, GL_DEPTH_COMPONENT, GL_FLOAT, 4, depth_to_float);
}
