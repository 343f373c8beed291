/* advgl_gl: the GL 1.x raster position, glDrawPixels and wide-primitive guard bands (course
 * 4.5 and 4.6), see advgl/raster_pos.h. */
#include <advgl/raster_pos.h>

#include <advgl/tiling.h>

#include "advgl_gl_shaders.h"
#include "internal.h"

#include <math.h>

/* ---- the raster position ------------------------------------------------------------- */

static bool inside_clip_volume(const vec4 c)
{
    return c[3] > 0 && fabsf(c[0]) <= c[3] && fabsf(c[1]) <= c[3] && fabsf(c[2]) <= c[3];
}

void adv_raster_pos(adv_raster* r, float x, float y, float z, float w, mat4 modelview,
                    mat4 projection, const int viewport[4])
{
    ADV_ASSERT(r && modelview && projection && viewport);
    vec4 obj = { x, y, z, w }, eye, clip;
    glm_mat4_mulv(modelview, obj, eye);
    glm_mat4_mulv(projection, eye, clip);
    *r = (adv_raster){ 0 };
    if (!inside_clip_volume(clip))
        return; /* culled: GL clears the valid bit, and the next draw does nothing */
    r->valid = true;
    r->x = (float)viewport[0] + (clip[0] / clip[3] + 1.0f) * 0.5f * (float)viewport[2];
    r->y = (float)viewport[1] + (clip[1] / clip[3] + 1.0f) * 0.5f * (float)viewport[3];
    r->z = (clip[2] / clip[3] + 1.0f) * 0.5f;
    r->w = clip[3];
}

void adv_raster_window_pos(adv_raster* r, float x, float y, float z)
{
    ADV_ASSERT(r);
    *r = (adv_raster){ .valid = true, .x = x, .y = y, .z = fminf(fmaxf(z, 0.0f), 1.0f), .w = 1.0f };
}

void adv_raster_move(adv_raster* r, float dx, float dy)
{
    ADV_ASSERT(r);
    if (!r->valid)
        return;
    r->x += dx;
    r->y += dy;
}

/* ---- footprint of a pixel rectangle -------------------------------------------------- */

/* One axis: n texels from window coordinate origin at zoom, clipped to [lo, lo + size). The
 * visible pixels are those whose centre p + 0.5 lies in [min edge, max edge); the texel of
 * pixel p is floor((p + 0.5 - origin) / zoom). False when none is visible. */
static bool footprint_axis(double origin, double zoom, uint32_t n, int lo, int size, int* pixel0,
                           int* pixels, uint32_t* texel0, uint32_t* texels)
{
    double e0 = origin, e1 = origin + zoom * n;
    double a = fmin(e0, e1), b = fmax(e0, e1);
    double first = fmax(ceil(a - 0.5), (double)lo);
    double end = fmin(ceil(b - 0.5), (double)lo + size);
    if (!(first < end))
        return false;
    double t0 = floor((first + 0.5 - origin) / zoom), t1 = floor((end - 0.5 - origin) / zoom);
    double tmin = fmax(fmin(t0, t1), 0.0), tmax = fmin(fmax(t0, t1), (double)n - 1);
    if (tmax < tmin) /* a single pixel at an edge, rounded outside: keep one texel */
        tmin = tmax = fmin(tmin, (double)n - 1);
    *pixel0 = (int)first;
    *pixels = (int)(end - first);
    *texel0 = (uint32_t)tmin;
    *texels = (uint32_t)(tmax - tmin) + 1;
    return true;
}

static float zoom_or_one(float z) { return z == 0.0f ? 1.0f : z; }

bool adv_pixel_footprint_compute(adv_pixel_footprint* f, const adv_raster* r, uint32_t width,
                                 uint32_t height, const adv_draw_pixels_desc* desc,
                                 const int clip[4])
{
    ADV_ASSERT(f && r && clip && width > 0 && height > 0);
    adv_draw_pixels_desc d = desc ? *desc : (adv_draw_pixels_desc){ 0 };
    *f = (adv_pixel_footprint){ 0 };
    adv_pixel_footprint out = { 0 };
    bool visible = r->valid && clip[2] > 0 && clip[3] > 0 &&
                   footprint_axis(r->x, zoom_or_one(d.zoom_x), width, clip[0], clip[2],
                                  &out.window[0], &out.window[2], &out.texels[0], &out.texels[2]) &&
                   footprint_axis(r->y, zoom_or_one(d.zoom_y), height, clip[1], clip[3],
                                  &out.window[1], &out.window[3], &out.texels[1], &out.texels[3]);
    if (visible)
        *f = out;
    return visible;
}

/* ---- drawing pixel rectangles -------------------------------------------------------- */

adv_result adv_pixels_init(adv_pixels* p)
{
    ADV_ASSERT(p);
    *p = (adv_pixels){ 0 };
    adv_result res =
        adv_program_init(&p->program, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                           .fs = &adv_glsl_draw_pixels_frag,
                                                           .label = "adv_draw_pixels" });
    if (res == ADV_OK)
        res = adv_fullscreen_init(&p->fullscreen);
    if (res != ADV_OK) {
        adv_pixels_deinit(p);
        return res;
    }
    p->u_image = adv_program_uniform(&p->program, "u_image");
    p->u_origin = adv_program_uniform(&p->program, "u_origin");
    p->u_zoom = adv_program_uniform(&p->program, "u_zoom");
    p->u_first = adv_program_uniform(&p->program, "u_first");
    p->u_depth = adv_program_uniform(&p->program, "u_depth");
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_TEXTURES | ADV__GL_UNITS(1));
    p->texture = adv__gl_texture_2d(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, GL_NEAREST, 1, 1);
    adv__gl_state_restore(&saved);
    adv_gl_label(GL_TEXTURE, p->texture, "adv_draw_pixels image");
    return ADV_OK;
}

void adv_pixels_deinit(adv_pixels* p)
{
    if (!p)
        return;
    adv_program_deinit(&p->program);
    adv_fullscreen_deinit(&p->fullscreen);
    if (p->texture)
        glDeleteTextures(1, &p->texture);
    *p = (adv_pixels){ 0 };
}

/* Upload the footprint's texels, cut out of img by the unpack state: adv_image rows run top
 * down, so GL rows [j0, j0 + rows) are the image rows from height - j0 - rows on. */
static void upload_texels(const adv_pixels* p, const adv_image* img, const adv_pixel_footprint* f)
{
    adv__gl_upload_format u = adv__gl_image_format(img);
    uint32_t top_row = img->height - f->texels[1] - f->texels[3];
    adv__gl_unpack_set(&(adv__gl_unpack){ .alignment = 1,
                                          .row_length = (GLint)img->width,
                                          .skip_pixels = (GLint)f->texels[0],
                                          .skip_rows = (GLint)top_row });
    glBindTexture(GL_TEXTURE_2D, p->texture);
    glTexImage2D(GL_TEXTURE_2D, 0, u.internal, (GLsizei)f->texels[2], (GLsizei)f->texels[3], 0,
                 u.format, u.type, img->pixels);
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, u.swizzle);
}

static adv_result check_texture_size(const adv_pixel_footprint* f)
{
    GLint max = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
    if (f->texels[2] <= (uint32_t)max && f->texels[3] <= (uint32_t)max)
        return ADV_OK;
    adv_logf(ADV_LOG_ERROR,
             "adv_draw_pixels: %ux%u visible texels exceed GL_MAX_TEXTURE_SIZE "
             "(%d); use a zoom closer to 1",
             f->texels[2], f->texels[3], max);
    return ADV_ERR_LIMIT;
}

/* What a draw changes: viewport, program, VAO, unit 0, rasterisation and the unpack state;
 * the per-fragment state is the caller's. */
#define PIXELS_GROUPS                                                                              \
    (ADV__GL_VIEWPORT | ADV__GL_PROGRAM | ADV__GL_VERTEX | ADV__GL_TEXTURES | ADV__GL_UNITS(1) |   \
     ADV__GL_RASTER | ADV__GL_PIXEL_STORE)

/* One pass: the viewport is the visible pixels, covered by the full-screen triangle. */
static void draw_footprint(const adv_pixels* p, const adv_raster* r, const adv_pixel_footprint* f,
                           float zoom_x, float zoom_y)
{
    glViewport(f->window[0], f->window[1], f->window[2], f->window[3]);
    adv__gl_pass_raster(); /* clip planes and culling never applied to pixel rectangles */
    glBindSampler(0, 0);
    glUseProgram(p->program.id);
    glUniform1i(p->u_image, 0);
    glUniform2f(p->u_origin, r->x, r->y);
    glUniform2f(p->u_zoom, zoom_x, zoom_y);
    glUniform2i(p->u_first, (GLint)f->texels[0], (GLint)f->texels[1]);
    glUniform1f(p->u_depth, r->z);
    adv_fullscreen_draw(&p->fullscreen);
}

adv_result adv_draw_pixels(adv_pixels* p, const adv_raster* r, const adv_image* img,
                           const adv_draw_pixels_desc* desc)
{
    ADV_ASSERT(p && p->program.id && r && img && img->pixels);
    ADV_ASSERT(img->channels >= 1 && img->channels <= 4);
    adv_draw_pixels_desc d = desc ? *desc : (adv_draw_pixels_desc){ 0 };
    int clip[4];
    adv__gl_clip_box(clip);
    adv_pixel_footprint f;
    if (!adv_pixel_footprint_compute(&f, r, img->width, img->height, &d, clip))
        return ADV_OK; /* an invalid position, or nothing visible */
    adv_result res = check_texture_size(&f);
    if (res != ADV_OK)
        return res;
    adv__gl_state saved; /* leaves unit 0 active: the texels go there */
    adv__gl_state_save_only(&saved, PIXELS_GROUPS);
    upload_texels(p, img, &f);
    draw_footprint(p, r, &f, zoom_or_one(d.zoom_x), zoom_or_one(d.zoom_y));
    adv__gl_state_restore(&saved);
    return ADV_OK;
}

/* ---- wide points and lines (course 4.6) ---------------------------------------------- */

adv_result adv_wide_guard_begin(adv_wide_guard* g, float widest, mat4 projection, mat4 guarded)
{
    ADV_ASSERT(g && projection && guarded && widest >= 1.0f);
    *g = (adv_wide_guard){ 0 };
    glGetIntegerv(GL_VIEWPORT, g->viewport);
    glGetIntegerv(GL_SCISSOR_BOX, g->scissor_box);
    g->scissor_test = glIsEnabled(GL_SCISSOR_TEST);
    g->margin = (uint32_t)ceilf(widest) - 1;
    adv_tile_rect v = { 0, 0, (uint32_t)g->viewport[2], (uint32_t)g->viewport[3] };
    adv_tile_rect window = adv_tile_expand(v, g->margin);
    GLint max[2];
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max);
    if (window.width > (uint32_t)max[0] || window.height > (uint32_t)max[1]) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_wide_guard_begin: a %gx%g viewport grown by %u pixels for "
                 "%g-pixel primitives exceeds GL_MAX_VIEWPORT_DIMS (%dx%d)",
                 (double)g->viewport[2], (double)g->viewport[3], g->margin, (double)widest, max[0],
                 max[1]);
        glm_mat4_copy(projection, guarded);
        return ADV_ERR_LIMIT;
    }
    int visible[4];
    adv__gl_clip_box(visible);
    adv_tile_projection(guarded, projection, v.width, v.height, window);
    g->window[0] = g->viewport[0] + (GLint)window.x;
    g->window[1] = g->viewport[1] + (GLint)window.y;
    g->window[2] = (GLint)window.width, g->window[3] = (GLint)window.height;
    glViewport(g->window[0], g->window[1], g->window[2], g->window[3]);
    glScissor(visible[0], visible[1], visible[2], visible[3]);
    glEnable(GL_SCISSOR_TEST);
    return ADV_OK;
}

void adv_wide_guard_end(const adv_wide_guard* g)
{
    ADV_ASSERT(g);
    glViewport(g->viewport[0], g->viewport[1], g->viewport[2], g->viewport[3]);
    glScissor(g->scissor_box[0], g->scissor_box[1], g->scissor_box[2], g->scissor_box[3]);
    adv__gl_set_enabled(GL_SCISSOR_TEST, g->scissor_test);
}
