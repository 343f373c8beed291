/* advgl_gl: the GL passes of stencil CSG (csg_gl.c's steps 1 to 3), one comment each. They
 * set every state they depend on; the caller's state is saved and restored around them by
 * the entry points in csg_gl.c. */
#include "csg_gl_internal.h"
#include <stdlib.h>

/* ---- framebuffers and rectangles ----------------------------------------------------------- */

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

static void scissor(const adv_csg_renderer* r, adv_csg_rect q)
{
    glScissor(r->scissor_x + q.x0, r->scissor_y + q.y0, q.x1 - q.x0, q.y1 - q.y0);
}

/* The bound framebuffer's depth and stencil in the scissor box, by value (glClear would take
 * the caller's glClearDepth and glClearStencil). Requires their write masks all ones. */
static void clear_depth_stencil(void) { glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0); }

/* Clear all of S's depth and stencil, unscissored, when the pixels about to be drawn
 * (`area`) cover at least half of it; false (nothing done) otherwise, for scissored clears.
 * A whole clear is the cheap one where it is not wasted: a tiled rasteriser such as llvmpipe
 * then starts its tiles cleared instead of loading them and draws no clear quad (GPUs have
 * fast whole-surface clears), but it also stores every tile at the end of the scene.
 * Requires the depth and stencil write masks all ones; leaves the scissor test enabled. */
static bool clear_whole(const adv_csg_renderer* r, double area, float depth)
{
    if (2.0 * area < (double)r->width * (double)r->height)
        return false;
    glDisable(GL_SCISSOR_TEST);
    glClearBufferfi(GL_DEPTH_STENCIL, 0, depth, 0);
    glEnable(GL_SCISSOR_TEST);
    return true;
}

static double rect_pixels(adv_csg_rect q) { return (double)(q.x1 - q.x0) * (double)(q.y1 - q.y0); }

static void clear_stencil(void)
{
    const GLint zero = 0;
    glClearBufferiv(GL_STENCIL, 0, &zero);
}

/* ---- clipping and layers ------------------------------------------------------------------- */

/* The clip box of the bound program (csg_trim.vert and csg_target.vert). Mesa's llvmpipe
 * (22.3) clips by the distances a shader writes even when GL_CLIP_DISTANCEi is disabled, so a
 * pass that must not be clipped gets a box that contains everything. */
static void set_clip_box(GLint u_min, GLint u_max, const adv_box3* box)
{
    static const adv_box3 all = { { -1e30f, -1e30f, -1e30f }, { 1e30f, 1e30f, 1e30f } };
    glUniform3fv(u_min, 1, (box ? box : &all)->min);
    glUniform3fv(u_max, 1, (box ? box : &all)->max);
}

/* Target passes are clipped to the item's box (GL_CLIP_DISTANCE0..5), trimming passes not. */
static void set_clip(const adv__csg_clip* c, GLint u_min, GLint u_max)
{
    for (GLenum i = 0; i < 6; i++)
        adv__gl_set_enabled(GL_CLIP_DISTANCE0 + i, c->clip);
    set_clip_box(u_min, u_max, c->clip ? &c->box : NULL);
}

/* GL_CLIP_DISTANCE0 .. n-1 off. */
static void clear_clip(GLenum n)
{
    for (GLenum i = 0; i < n; i++)
        glDisable(GL_CLIP_DISTANCE0 + i);
}

/* What every pass starts from, whatever the caller had: a library pass's rasterisation
 * (adv__gl_pass_raster: filled, no culling, offset, clip distance, discard or coverage),
 * counter-clockwise fronts (the shapes' outward faces), the full depth range, no blending or
 * logic op, every colour channel written. */
static void plain_fragments(void)
{
    adv__gl_pass_raster();
    glFrontFace(GL_CCW);
    glDepthRange(0.0, 1.0);
    glDisable(GL_BLEND);
    glDisable(GL_COLOR_LOGIC_OP);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

/* Layer selection: fragment i (in drawing order) meets stencil value i; only i == layer
 * passes the stencil test, and every fragment counts, whatever the depth test says. */
static void select_layer(const adv__csg_item* it)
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
static void count_layers(adv_csg_renderer* r, const adv__csg_item* it)
{
    adv__csg_extra* e = &r->extra[it->partial_index];
    adv_csg_rect q = it->r;
    int w = q.x1 - q.x0, h = q.y1 - q.y0;
    adv__gl_pixel_store pack;
    adv__gl_pack_begin(&pack, NULL);
    glReadPixels(q.x0, q.y0, w, h, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, r->counts);
    adv__gl_pack_set(&pack);
    adv_csg_rect more = { q.x1, q.y1, q.x0, q.y0 };
    uint32_t most = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            uint32_t c = r->counts[(size_t)y * (size_t)w + (size_t)x];
            most = c > most ? c : most;
            if (c > it->partial->layers)
                more = adv_csg_rect_union(
                    more, (adv_csg_rect){ q.x0 + x, q.y0 + y, q.x0 + x + 1, q.y0 + y + 1 });
        }
    e->count = most;
    e->r = more;
}

/* ---- step 1: the target layer's depth ------------------------------------------------------ */

/* The target layer's depth in the item's rectangle of S, pushed slightly away from the eye;
 * a by_stencil item also marks its drawn pixels with ADV__CSG_DRAWN_BIT. */
static void draw_target_depth(adv_csg_renderer* r, const adv__csg_item* it)
{
    const adv_csg_partial* p = it->partial;
    scissor(r, it->r);
    glDepthMask(GL_TRUE);
    glDisable(GL_DEPTH_CLAMP);
    glEnable(GL_CULL_FACE);
    glCullFace(p->back ? GL_FRONT : GL_BACK);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(ADV__CSG_TARGET_OFFSET_FACTOR, ADV__CSG_TARGET_OFFSET_UNITS);
    glDepthFunc(it->counted ? GL_ALWAYS : GL_LESS);
    select_layer(it);
    if (it->by_stencil) {
        glEnable(GL_STENCIL_TEST);
        glStencilMask(ADV__CSG_DRAWN_BIT);
        glStencilFunc(GL_ALWAYS, (GLint)ADV__CSG_DRAWN_BIT, ADV__CSG_DRAWN_BIT);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    }
    glUseProgram(r->trim.id);
    set_clip(&it->clip, r->trim_clip_min, r->trim_clip_max);
    adv_gl_mesh_draw(&r->meshes[p->target]);
    clear_clip(6);
    glDisable(GL_POLYGON_OFFSET_FILL);
    if (it->count_layers)
        count_layers(r, it);
    if (it->counted) {
        glStencilMask(0xFF);
        clear_stencil(); /* the counter's bits become parity bits */
    }
    r->stats.layers++;
}

/* ---- step 2: classification ---------------------------------------------------------------- */

typedef struct trim_round {
    unsigned bits;      /* parity bits in use */
    GLuint plain_mask;  /* bits of intersected primitives: must be 1 (inside) */
    GLuint comp_mask;   /* bits of subtracted primitives: must be 0 (outside) */
    adv_csg_rect where; /* pixels the bits can be set on */
} trim_round;

/* Trimming draws: each flips its own stencil bit for every surface behind the target point,
 * with depth clamping so that surfaces beyond the far plane count too. */
static void set_trim_state(adv_csg_renderer* r)
{
    glUseProgram(r->trim.id);
    set_clip_box(r->trim_clip_min, r->trim_clip_max, NULL);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_GREATER);
    glEnable(GL_DEPTH_CLAMP);
    glDisable(GL_CULL_FACE);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
}

/* Discard pass: far depth where the round's bits say "out", and the bits cleared everywhere. */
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

/* Classify the target pixels in it->r against every trimming term, ADV__CSG_STENCIL_BITS
 * terms per round. A by_stencil item (at most ADV__CSG_STENCIL_ROUND_BITS terms) keeps its
 * one round of bits for the output pass instead of discarding. */
static void classify(adv_csg_renderer* r, const adv_csg_partials* ps, adv__csg_item* it)
{
    const adv_csg_partial* p = it->partial;
    set_trim_state(r);
    trim_round t = { 0 };
    for (size_t i = 0; i < p->count; i++) {
        const adv_csg_term* term = &ps->trims[p->first + i];
        if (r->skip[p->first + i])
            continue;
        adv_csg_rect where = it->r;
        if (term->complement) {
            /* Outside its projection the parity stays 0: "outside", which keeps the pixel. */
            where = adv_csg_rect_intersect(it->r, r->shape_rects[term->primitive]);
            if (adv_csg_rect_is_empty(where))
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
        t.where = adv_csg_rect_union(t.where, where);
        if (++t.bits == ADV__CSG_STENCIL_BITS)
            discard_outside(r, &t);
    }
    if (it->by_stencil) {
        ADV_ASSERT(t.bits <= ADV__CSG_STENCIL_ROUND_BITS);
        it->plain_mask = t.plain_mask;
        it->comp_mask = t.comp_mask;
        return;
    }
    discard_outside(r, &t);
}

/* ---- step 3: the lit output ---------------------------------------------------------------- */

/* Output pass: the target layer lit into the output where it survived in S (check) and is
 * nearest; its depth test unites the partial products. */
void adv__csg_draw_target_color(adv_csg_renderer* r, const adv__csg_item* it, bool check)
{
    const adv_csg_partial* p = it->partial;
    scissor(r, it->r);
    if (it->counted) {
        glStencilMask(0xFF);
        clear_stencil();
    }
    glDisable(GL_DEPTH_CLAMP);
    glEnable(GL_CULL_FACE);
    glCullFace(p->back ? GL_FRONT : GL_BACK);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    select_layer(it);
    const adv__csg_target_program* t =
        &r->target[it->by_stencil ? ADV__CSG_TARGET_STENCIL : ADV__CSG_TARGET_DEPTH];
    glUseProgram(t->program.id);
    glUniform1i(t->check, check);
    glUniform1ui(t->id, p->target + 1);
    glUniform1f(t->flip, p->back ? -1.0f : 1.0f);
    glUniform4fv(t->color, 1, r->colors[p->target]);
    if (it->by_stencil) {
        glUniform1ui(t->mask, ADV__CSG_DRAWN_BIT | it->plain_mask | it->comp_mask);
        glUniform1ui(t->want, ADV__CSG_DRAWN_BIT | it->plain_mask);
    }
    set_clip(&it->clip, t->clip_min, t->clip_max);
    adv_gl_mesh_draw(&r->meshes[p->target]);
    clear_clip(6);
}

/* Which of S's channels the output pass samples (a depth-stencil texture gives one). */
static void sample_scratch(adv_csg_renderer* r, bool stencil)
{
    if (!r->stencil_texturing)
        return;
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, r->scratch.depth);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_STENCIL_TEXTURE_MODE,
                    stencil ? GL_STENCIL_INDEX : GL_DEPTH_COMPONENT);
}

void adv__csg_draw_direct(adv_csg_renderer* r)
{
    for (size_t i = 0; i < r->direct_count; i++)
        adv__csg_draw_target_color(r, &r->direct[i], false);
    r->direct_count = 0;
}

void adv__csg_run_batch(adv_csg_renderer* r, const adv_csg_partials* ps, adv__csg_item* batch,
                        size_t n)
{
    bind_scratch(r);
    glDepthMask(GL_TRUE);
    glStencilMask(0xFF);
    double area = 0.0; /* the items' rectangles are disjoint */
    for (size_t i = 0; i < n; i++)
        area += rect_pixels(batch[i].r);
    if (!clear_whole(r, area, 1.0f))
        for (size_t i = 0; i < n; i++) {
            scissor(r, batch[i].r);
            clear_depth_stencil();
        }
    for (size_t i = 0; i < n; i++) {
        draw_target_depth(r, &batch[i]);
        classify(r, ps, &batch[i]);
    }
    bind_output(r);
    /* The untrimmed targets left for the first round (ADV__CSG_DEFER_DIRECT_MAX): each switch
     * between S and the output ends a scene of a tiled rasteriser such as llvmpipe, whose
     * next scene on the output reloads its tiles. */
    adv__csg_draw_direct(r);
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
                adv__csg_draw_target_color(r, &batch[i], true);
    }
    sample_scratch(r, false);
    r->stats.merges += n;
    r->stats.batches++;
}

/* ---- sequenced convex subtraction (csg_gl_scs.c's steps) ------------------------------- */

static void draw_shape(adv_csg_renderer* r, uint32_t shape)
{
    adv_gl_mesh_draw(&r->meshes[shape]);
    r->stats.scs_draws++;
}

/* The passes that move the product's depth draw a term's surface with the surface program:
 * the colour and id kept in S for the resolve, or the id alone for the redraw into a
 * multisampled output (the draw buffers say which). */
static void use_depth_only(adv_csg_renderer* r)
{
    glUseProgram(r->trim.id);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
}

static void use_surface(adv_csg_renderer* r, uint32_t shape, bool back)
{
    const adv__csg_target_program* tp = &r->target[ADV__CSG_TARGET_SCS_SURFACE];
    glUseProgram(tp->program.id);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glUniform1ui(tp->id, shape + 1);
    glUniform1f(tp->flip, back ? -1.0f : 1.0f);
    glUniform4fv(tp->color, 1, r->colors[shape]);
}

/* Step 2's sequence for one connected set terms[t .. e): c - 1 repetitions, then the first. */
static void subtract_set(adv_csg_renderer* r, const adv__csg_scs_product* s, size_t t, size_t e)
{
    size_t n = e - t, steps = adv__csg_scs_steps(n);
    adv_csg_rect step_rects[ADV__CSG_SCS_STEP_SETS * (ADV__CSG_SCS_STEP_SETS - 1) + 1];
    if (n <= ADV__CSG_SCS_STEP_SETS)
        adv__csg_scs_step_rects(s->rects + t, n, step_rects);
    for (size_t i = 0; i < steps; i++) {
        size_t u = t + i % n;
        adv_csg_rect q = n <= ADV__CSG_SCS_STEP_SETS ? step_rects[i] : s->rects[u];
        if (adv_csg_rect_is_empty(q))
            continue; /* no pixel needs this repetition */
        uint32_t shape = s->terms[u].primitive;
        scissor(r, q);
        /* mark where z lies behind the term's front face (every covered pixel is written) */
        use_depth_only(r);
        glCullFace(GL_BACK);
        glDepthMask(GL_FALSE);
        glDepthFunc(GL_LESS);
        glStencilFunc(GL_ALWAYS, 1, 0xFF);
        glStencilOp(GL_KEEP, GL_ZERO, GL_REPLACE);
        draw_shape(r, shape);
        /* there, z inside the term moves to its back face; the mark is cleared */
        use_surface(r, shape, true);
        glCullFace(GL_FRONT);
        glDepthMask(GL_TRUE);
        glDepthFunc(GL_GREATER);
        glStencilFunc(GL_EQUAL, 1, 0xFF);
        glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
        draw_shape(r, shape);
    }
}

/* Step 4 by one pass: the surface kept in S, with its depth, into the output in R. */
static void resolve_surface(adv_csg_renderer* r, const adv__csg_scs_product* s)
{
    glDisable(GL_CULL_FACE);
    glUseProgram(r->resolve.id);
    glUniform2f(r->resolve_origin, (float)r->out_x, (float)r->out_y);
    glUniform1i(r->resolve_with_ids, r->ids);
    adv__gl_bind_texture(1, GL_TEXTURE_2D, r->scs_color, 0);
    adv__gl_bind_texture(2, GL_TEXTURE_2D, r->scs_id, 0);
    glActiveTexture(GL_TEXTURE0);
    scissor(r, s->rect);
    adv_fullscreen_draw(&r->triangle);
    r->stats.merges++;
}

/* Step 4 for a multisampled output: each term's surface drawn lit where it made the product's
 * depth in S, so that its edges keep their coverage. */
static void redraw_terms(adv_csg_renderer* r, const adv__csg_scs_product* s)
{
    glEnable(GL_CULL_FACE);
    adv__gl_bind_texture(2, GL_TEXTURE_2D, r->scs_id, 0);
    glActiveTexture(GL_TEXTURE0);
    const adv__csg_target_program* tp = &r->target[ADV__CSG_TARGET_SCS_REDRAW];
    glUseProgram(tp->program.id);
    glUniform1i(tp->check, 1);
    set_clip_box(tp->clip_min, tp->clip_max, NULL);
    for (size_t t = 0; t < s->count; t++) {
        uint32_t shape = s->terms[t].primitive;
        bool back = s->terms[t].complement;
        scissor(r, s->rects[t]);
        glCullFace(back ? GL_FRONT : GL_BACK);
        glUniform1ui(tp->id, shape + 1);
        glUniform1f(tp->flip, back ? -1.0f : 1.0f);
        glUniform4fv(tp->color, 1, r->colors[shape]);
        adv_gl_mesh_draw(&r->meshes[shape]);
        r->stats.merges++;
    }
}

/* S (with its surface attachments) bound and cleared for the product, and the state its
 * depth passes share; `resolve` says which attachments are written. */
static void scs_begin(adv_csg_renderer* r, const adv__csg_scs_product* s, bool resolve)
{
    glBindFramebuffer(GL_FRAMEBUFFER, r->scs_fbo);
    /* the id attachment costs a write per fragment: only where it is read */
    const GLenum bufs[2] = { resolve ? GL_COLOR_ATTACHMENT0 : GL_NONE,
                             !resolve || r->ids ? GL_COLOR_ATTACHMENT1 : GL_NONE };
    glDrawBuffers(2, bufs);
    glViewport(0, 0, r->width, r->height);
    r->scissor_x = r->scissor_y = 0;
    glDepthMask(GL_TRUE);
    glStencilMask(0xFF);
    scissor(r, s->rect);
    if (!clear_whole(r, rect_pixels(s->rect), 0.0f))
        glClearBufferfi(GL_DEPTH_STENCIL, 0, 0.0f, 0);
    /* the shared clip box of csg_trim.vert and csg_target.vert: everything */
    const adv__csg_target_program* surface = &r->target[ADV__CSG_TARGET_SCS_SURFACE];
    glUseProgram(surface->program.id);
    set_clip_box(surface->clip_min, surface->clip_max, NULL);
    glUseProgram(r->trim.id);
    set_clip_box(r->trim_clip_min, r->trim_clip_max, NULL);
    glDisable(GL_DEPTH_CLAMP);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glEnable(GL_CULL_FACE);
}

/* Step 1: z is the farthest front face of the intersected terms. */
static void scs_front(adv_csg_renderer* r, const adv__csg_scs_product* s)
{
    glDisable(GL_STENCIL_TEST);
    glCullFace(GL_BACK);
    glDepthFunc(GL_GREATER);
    for (size_t t = 0; t < s->plain; t++) {
        use_surface(r, s->terms[t].primitive, false);
        draw_shape(r, s->terms[t].primitive);
    }
    /* Submitted now, a tiled rasteriser (llvmpipe) rasterises the front faces while the
     * sequence is set up and binned: 5% of the CSG logo's frame with one llvmpipe thread. */
    glFlush();
}

/* Step 2: the subtraction sequence, per connected set of the overlap graph. */
static void scs_subtract(adv_csg_renderer* r, const adv__csg_scs_product* s)
{
    glEnable(GL_STENCIL_TEST);
    for (size_t t = s->plain; t < s->count;) {
        size_t e = t;
        while (e < s->count && s->order[e] == s->order[t])
            e++;
        subtract_set(r, s, t, e);
        t = e;
    }
}

/* Step 3: the intersected back faces behind z counted; where fewer than all are, z is
 * outside the intersection: far depth. */
static void scs_clip(adv_csg_renderer* r, const adv__csg_scs_product* s)
{
    use_depth_only(r);
    scissor(r, s->rect);
    clear_stencil();
    glCullFace(GL_FRONT);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_GREATER);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    for (size_t t = 0; t < s->plain; t++)
        draw_shape(r, s->terms[t].primitive);
    glUseProgram(r->fill.id);
    glDisable(GL_CULL_FACE);
    glDepthFunc(GL_ALWAYS);
    glDepthMask(GL_TRUE);
    glStencilFunc(GL_NOTEQUAL, (GLint)s->plain, 0xFF);
    glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
    adv_fullscreen_draw(&r->triangle);
}

void adv__csg_scs_draw(adv_csg_renderer* r, const adv__csg_scs_product* s)
{
    bool resolve = !r->out_multisampled; /* else each term redrawn where it won */
    scs_begin(r, s, resolve);
    scs_front(r, s);
    scs_subtract(r, s);
    scs_clip(r, s);
    /* step 4: the product's surface into the output where it is nearer */
    bind_output(r);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_STENCIL_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    if (resolve)
        resolve_surface(r, s);
    else
        redraw_terms(r, s);
}

/* ---- the frame around the rounds ----------------------------------------------------------- */

/* Clear pass: R to the background colour, no id, depth 1 (by value, not the clear state). */
void adv__csg_clear_result(adv_csg_renderer* r)
{
    glBindFramebuffer(GL_FRAMEBUFFER, r->result.fbo);
    const GLenum bufs[2] = { GL_COLOR_ATTACHMENT0, r->ids ? GL_COLOR_ATTACHMENT1 : GL_NONE };
    glDrawBuffers(2, bufs);
    plain_fragments(); /* also GL_RASTERIZER_DISCARD off, under which clears are dropped */
    glDisable(GL_SCISSOR_TEST);
    glDepthMask(GL_TRUE);
    glStencilMask(0xFF);
    const GLuint zero_id[4] = { 0 };
    glClearBufferfv(GL_COLOR, 0, r->background);
    if (r->ids)
        glClearBufferuiv(GL_COLOR, 1, zero_id);
    clear_depth_stencil();
}

static void set_uniforms(adv_csg_renderer* r)
{
    for (int i = 0; i < ADV__CSG_TARGET_COUNT; i++) {
        if (i == ADV__CSG_TARGET_STENCIL && !r->stencil_texturing)
            continue;
        const adv__csg_target_program* t = &r->target[i];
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

void adv__csg_begin_frame(adv_csg_renderer* r)
{
    set_uniforms(r);
    bind_output(r);
    plain_fragments();
    glEnable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
}

/* Copy pass: R's colour and depth into the bound framebuffer at vp's origin, by a blit or by
 * a full-screen triangle that fetches them texel for pixel on units 0 and 1 and writes the
 * depth (color_depth_copy.frag, the shader of compositing with depth). */
void adv__csg_copy_result(adv_csg_renderer* r, const GLint vp[4], bool blit)
{
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    if (blit) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, r->result.fbo);
        glReadBuffer(GL_COLOR_ATTACHMENT0);
        glBlitFramebuffer(0, 0, r->width, r->height, vp[0], vp[1], vp[0] + r->width,
                          vp[1] + r->height, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
        return;
    }
    plain_fragments();
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glUseProgram(r->copy.id);
    adv__gl_bind_texture(1, GL_TEXTURE_2D, r->result.depth, 0);
    adv__gl_bind_texture(0, GL_TEXTURE_2D, r->result.color, 0);
    glUniform1i(r->copy_color, 0);
    glUniform1i(r->copy_depth, 1);
    glUniform4i(r->copy_size, vp[0], vp[1], r->width, r->height);
    adv_fullscreen_draw(&r->triangle);
}
