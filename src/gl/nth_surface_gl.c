/* advgl_gl: the n-th surface in depth order by stencil counting; see advgl/nth_surface_gl.h. */
#include <advgl/nth_surface_gl.h>

#include "advgl_gl_shaders.h"
#include "internal.h"

#include <string.h>

static adv_result init_layers(adv_nth_surface* ns)
{
    glGenRenderbuffers(1, &ns->rank_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, ns->rank_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, ns->width, ns->height);
    for (int k = 0; k < ns->layers; k++) {
        ns->color_tex[k] = adv__gl_texture_2d(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, GL_NEAREST,
                                              ns->width, ns->height);
        ns->depth_tex[k] =
            adv__gl_texture_2d(GL_R32F, GL_RED, GL_FLOAT, GL_NEAREST, ns->width, ns->height);
        glGenFramebuffers(1, &ns->fbo[k]);
        glBindFramebuffer(GL_FRAMEBUFFER, ns->fbo[k]);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                               ns->color_tex[k], 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D,
                               ns->depth_tex[k], 0);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                  ns->rank_rb);
        const GLenum buffers[2] = { GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1 };
        glDrawBuffers(2, buffers);
        GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            adv_logf(ADV_LOG_ERROR, "adv_nth_surface_init: layer %d framebuffer %dx%d: %s", k + 1,
                     ns->width, ns->height, adv_gl_enum_name(status));
            return ADV_ERR_GL;
        }
    }
    return ADV_OK;
}

adv_result adv_nth_surface_init(adv_nth_surface* ns, const adv_nth_surface_desc* desc)
{
    ADV_ASSERT(ns && desc);
    memset(ns, 0, sizeof *ns);
    int layers = desc->layers ? desc->layers : 1;
    if (layers < 1 || layers > ADV_NTH_SURFACE_MAX_LAYERS) {
        adv_logf(ADV_LOG_ERROR, "adv_nth_surface_init: layers %d outside 1..%d", desc->layers,
                 ADV_NTH_SURFACE_MAX_LAYERS);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    /* The scratch target checks the size against the GL limits. */
    adv_result r = adv_target_init(
        &ns->scratch, &(adv_target_desc){ .width = desc->width, .height = desc->height });
    if (r != ADV_OK)
        return r;
    ns->width = desc->width, ns->height = desc->height, ns->layers = layers;
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_FRAMEBUFFERS | ADV__GL_TEXTURES | ADV__GL_UNITS(1) |
                                        ADV__GL_PIXEL_STORE);
    r = init_layers(ns);
    adv__gl_state_restore(&saved);
    if (r == ADV_OK)
        r = adv_program_init(&ns->keep, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                             .fs = &adv_glsl_nth_surface_keep_frag,
                                                             .label = "nth surface keep" });
    if (r == ADV_OK)
        r = adv_fullscreen_init(&ns->triangle);
    if (r == ADV_OK)
        glGenQueries(1, &ns->query);
    if (r != ADV_OK)
        adv_nth_surface_deinit(ns);
    return r;
}

void adv_nth_surface_deinit(adv_nth_surface* ns)
{
    if (!ns)
        return;
    adv_target_deinit(&ns->scratch);
    for (int k = 0; k < ADV_NTH_SURFACE_MAX_LAYERS; k++) {
        if (ns->fbo[k])
            glDeleteFramebuffers(1, &ns->fbo[k]);
        if (ns->color_tex[k])
            glDeleteTextures(1, &ns->color_tex[k]);
        if (ns->depth_tex[k])
            glDeleteTextures(1, &ns->depth_tex[k]);
    }
    if (ns->rank_rb)
        glDeleteRenderbuffers(1, &ns->rank_rb);
    if (ns->query)
        glDeleteQueries(1, &ns->query);
    adv_program_deinit(&ns->keep);
    adv_fullscreen_deinit(&ns->triangle);
    memset(ns, 0, sizeof *ns);
}

/* Every layer cleared: the background colour, depth 1 (no surface). */
static void clear_layers(const adv_nth_surface* ns, const float background[4])
{
    static const float far[4] = { 1, 1, 1, 1 };
    for (int k = 0; k < ns->layers; k++) {
        glBindFramebuffer(GL_FRAMEBUFFER, ns->fbo[k]);
        glClearBufferfv(GL_COLOR, 0, background);
        glClearBufferfv(GL_COLOR, 1, far);
    }
}

/* Step 1: the j-th fragment drawn at each pixel (colour and depth) into the scratch target;
 * true when some pixel had one. */
static bool isolate(adv_nth_surface* ns, const adv_nth_surface_peel_desc* d, int j,
                    const float background[4])
{
    adv_target_bind(&ns->scratch);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glStencilMask(0xFF);
    glClearBufferfv(GL_COLOR, 0, background);
    glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, j - 1, 0xFF);
    glStencilOp(GL_INCR, GL_INCR, GL_INCR);
    glBeginQuery(GL_ANY_SAMPLES_PASSED, ns->query);
    d->draw(d->user);
    glEndQuery(GL_ANY_SAMPLES_PASSED);
    GLuint any = 0;
    glGetQueryObjectuiv(ns->query, GL_QUERY_RESULT, &any);
    return any != 0;
}

/* Step 2: the stencil counts the fragments strictly in front of the candidate. */
static void rank(adv_nth_surface* ns, const adv_nth_surface_peel_desc* d)
{
    adv_target_bind(&ns->scratch);
    glStencilMask(0xFF);
    glClearBufferiv(GL_STENCIL, 0, (const GLint[1]){ 0 });
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_LESS);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    d->draw(d->user);
}

/* Step 3: the candidate's colour and depth into layer k + 1, where `test` (the rank, or none
 * for draw order) says so. */
static void keep(adv_nth_surface* ns, int k, bool test)
{
    glBindFramebuffer(GL_FRAMEBUFFER, ns->fbo[k]);
    glViewport(0, 0, ns->width, ns->height);
    glUseProgram(ns->keep.id);
    glUniform1i(adv_program_uniform(&ns->keep, "u_color"), 0);
    glUniform1i(adv_program_uniform(&ns->keep, "u_depth"), 1);
    adv__gl_bind_texture(1, GL_TEXTURE_2D, ns->scratch.depth_tex, 0);
    adv__gl_bind_texture(0, GL_TEXTURE_2D, ns->scratch.color_tex, 0);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_FALSE);
    glDisable(GL_DEPTH_TEST);
    if (test) {
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_EQUAL, k, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    } else {
        glDisable(GL_STENCIL_TEST);
    }
    adv__gl_pass_raster();
    adv_fullscreen_draw(&ns->triangle);
}

adv_result adv_nth_surface_peel(adv_nth_surface* ns, const adv_nth_surface_peel_desc* desc,
                                adv_nth_surface_stats* stats)
{
    ADV_ASSERT(ns && desc && desc->draw && ns->scratch.fbo);
    if ((unsigned)desc->order >= ADV_NTH_ORDER_COUNT) {
        adv_logf(ADV_LOG_ERROR, "adv_nth_surface_peel: order %d is not an adv_nth_order",
                 (int)desc->order);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    int max = desc->max_candidates ? desc->max_candidates : 254;
    if (max < 1 || max > 254) {
        adv_logf(ADV_LOG_ERROR, "adv_nth_surface_peel: max_candidates %d outside 1..254",
                 desc->max_candidates);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_nth_surface_stats st = { .complete = true };
    adv__gl_state saved;
    adv__gl_state_save(&saved);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_COLOR_LOGIC_OP);
    adv__gl_pass_raster();
    clear_layers(ns, desc->background);
    if (desc->order == ADV_NTH_DRAW_ORDER) {
        /* The course's count: layer k is the k-th fragment drawn. */
        for (int k = 0; k < ns->layers; k++) {
            st.scene_draws++;
            if (!isolate(ns, desc, k + 1, desc->background))
                break;
            st.candidates++;
            keep(ns, k, false);
        }
    } else {
        for (int j = 1;; j++) {
            if (j > max) {
                st.complete = false;
                break;
            }
            st.scene_draws++;
            if (!isolate(ns, desc, j, desc->background))
                break;
            st.candidates++;
            st.scene_draws++;
            rank(ns, desc);
            /* The ranks beside the layers (all fbo[] share rank_rb). */
            glBindFramebuffer(GL_READ_FRAMEBUFFER, ns->scratch.fbo);
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ns->fbo[0]);
            glBlitFramebuffer(0, 0, ns->width, ns->height, 0, 0, ns->width, ns->height,
                              GL_STENCIL_BUFFER_BIT, GL_NEAREST);
            for (int k = 0; k < ns->layers; k++)
                keep(ns, k, true);
        }
    }
    adv__gl_state_restore(&saved);
    if (stats)
        *stats = st;
    return ADV_OK;
}

adv_depth_layer_gl adv_nth_surface_layer(const adv_nth_surface* ns, int n)
{
    ADV_ASSERT(ns && n >= 1 && n <= ns->layers);
    return (adv_depth_layer_gl){ .color_tex = ns->color_tex[n - 1],
                                 .depth_tex = ns->depth_tex[n - 1],
                                 .width = ns->width,
                                 .height = ns->height };
}

adv_result adv_nth_surface_read(const adv_nth_surface* ns, int n, adv_image* color,
                                adv_image* depth)
{
    ADV_ASSERT(ns && color);
    *color = (adv_image){ 0 };
    if (depth)
        *depth = (adv_image){ 0 };
    if (n < 1 || n > ns->layers) {
        adv_logf(ADV_LOG_ERROR, "adv_nth_surface_read: layer %d outside 1..%d", n, ns->layers);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_depth_layer_gl l = adv_nth_surface_layer(ns, n);
    return adv_depth_layer_gl_read(&l, color, depth);
}
