/* advgl_gl: compositing images with depth through the stencil buffer (course 14.4); see
 * advgl/depth_composite_gl.h. */
#include <advgl/depth_composite_gl.h>
#include <advgl/texture.h>

#include "advgl_gl_shaders.h"
#include "internal.h"

adv_depth_layer_gl adv_depth_layer_of_target(const adv_target* t)
{
    ADV_ASSERT(t);
    return (adv_depth_layer_gl){
        .color_tex = t->color_tex, .depth_tex = t->depth_tex, .width = t->width, .height = t->height
    };
}

/* A copy of img turned bottom row first (GL's order), uploaded as a NEAREST texture. */
static adv_result upload_flipped(GLuint* tex, const adv_image* img, uint32_t channels,
                                 const char* label)
{
    adv_image flipped = { 0 };
    adv_result r = adv_image_convert(&flipped, img, channels, img->type);
    if (r != ADV_OK)
        return r;
    adv_image_flip_rows(&flipped);
    adv_texture t = { 0 };
    r = adv_texture_init(
        &t, &flipped,
        &(adv_texture_desc){ .nearest = true, .wrap = GL_CLAMP_TO_EDGE, .label = label });
    adv_image_deinit(&flipped);
    *tex = t.id;
    return r;
}

adv_result adv_depth_layer_gl_init(adv_depth_layer_gl* l, const adv_depth_image* image)
{
    ADV_ASSERT(l && image);
    *l = (adv_depth_layer_gl){ 0 };
    adv_result r = adv_depth_composite_check(image, 1);
    if (r != ADV_OK)
        return r;
    int max = adv__gl_int(GL_MAX_TEXTURE_SIZE);
    const adv_image* c = image->color;
    if (c->width > (uint32_t)max || c->height > (uint32_t)max) {
        adv_logf(ADV_LOG_ERROR, "%s: %ux%u exceeds GL_MAX_TEXTURE_SIZE %d",
                 image->color_name ? image->color_name : "adv_depth_layer_gl_init", c->width,
                 c->height, max);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    r = upload_flipped(&l->color_tex, c, 4, "depth layer colour");
    if (r == ADV_OK)
        r = upload_flipped(&l->depth_tex, image->depth, 1, "depth layer depth");
    if (r != ADV_OK) {
        adv_depth_layer_gl_deinit(l);
        return r;
    }
    l->width = (int)c->width;
    l->height = (int)c->height;
    return ADV_OK;
}

void adv_depth_layer_gl_deinit(adv_depth_layer_gl* l)
{
    if (!l)
        return;
    if (l->color_tex)
        glDeleteTextures(1, &l->color_tex);
    if (l->depth_tex)
        glDeleteTextures(1, &l->depth_tex);
    *l = (adv_depth_layer_gl){ 0 };
}

/* Level 0 of tex into img (initialised here), top row first: depth as one F32 channel;
 * colour as RGBA, F32 from a floating-point texture (as stored), else U8. */
static adv_result read_texture(adv_image* img, GLuint tex, int w, int h, bool depth)
{
    glBindTexture(GL_TEXTURE_2D, tex);
    GLenum format = GL_RGBA, type = GL_UNSIGNED_BYTE;
    if (depth) {
        GLint depth_type = GL_NONE; /* a depth texture, or a colour one (R32F) holding depth */
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_TYPE, &depth_type);
        format = depth_type != GL_NONE ? GL_DEPTH_COMPONENT : GL_RED;
        type = GL_FLOAT;
    } else {
        GLint red_type = GL_NONE; /* GL_FLOAT for RGBA16F and RGBA32F */
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_TYPE, &red_type);
        type = red_type == GL_FLOAT ? GL_FLOAT : GL_UNSIGNED_BYTE;
    }
    adv_result r = adv_image_init(img, (uint32_t)w, (uint32_t)h, depth ? 1 : 4,
                                  type == GL_FLOAT ? ADV_PIXEL_F32 : ADV_PIXEL_U8, NULL);
    if (r != ADV_OK)
        return r;
    glGetTexImage(GL_TEXTURE_2D, 0, format, type, img->pixels);
    adv_image_flip_rows(img);
    return ADV_OK;
}

adv_result adv_depth_layer_gl_read(const adv_depth_layer_gl* l, adv_image* color, adv_image* depth)
{
    ADV_ASSERT(l && color && l->color_tex && l->depth_tex);
    *color = (adv_image){ 0 };
    if (depth)
        *depth = (adv_image){ 0 };
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_TEXTURES | ADV__GL_UNITS(1));
    adv__gl_pixel_store pack;
    adv__gl_pack_begin(&pack, NULL);
    adv_result r = read_texture(color, l->color_tex, l->width, l->height, false);
    if (r == ADV_OK && depth)
        r = read_texture(depth, l->depth_tex, l->width, l->height, true);
    adv__gl_pack_set(&pack);
    adv__gl_state_restore(&saved);
    if (r != ADV_OK) {
        adv_image_deinit(color);
        if (depth)
            adv_image_deinit(depth);
    }
    return r;
}

adv_result adv_depth_composite_init(adv_depth_composite* dc)
{
    ADV_ASSERT(dc);
    *dc = (adv_depth_composite){ 0 };
    adv_result r =
        adv_program_init(&dc->program, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                            .fs = &adv_glsl_color_depth_copy_frag,
                                                            .label = "depth composite" });
    if (r == ADV_OK)
        r = adv_fullscreen_init(&dc->triangle);
    if (r != ADV_OK) {
        adv_depth_composite_deinit(dc);
        return r;
    }
    dc->u_color = adv_program_uniform(&dc->program, "u_color");
    dc->u_depth = adv_program_uniform(&dc->program, "u_depth");
    dc->u_size = adv_program_uniform(&dc->program, "u_size");
    dc->u_background = adv_program_uniform(&dc->program, "u_background");
    return ADV_OK;
}

void adv_depth_composite_deinit(adv_depth_composite* dc)
{
    if (!dc)
        return;
    adv_program_deinit(&dc->program);
    adv_fullscreen_deinit(&dc->triangle);
    *dc = (adv_depth_composite){ 0 };
}

static adv_result check(const adv_depth_composite_desc* desc, unsigned* bit)
{
    adv_depth_composite_mode mode = desc ? desc->mode : ADV_DEPTH_COMPOSITE_LESS;
    *bit = desc && desc->stencil_bit ? desc->stencil_bit : 0x80u;
    ADV_ASSERT(*bit < 256 && (*bit & (*bit - 1)) == 0);
    if ((unsigned)mode >= ADV_DEPTH_COMPOSITE_MODE_COUNT) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_depth_composite_draw: mode %d is not an adv_depth_composite_mode", (int)mode);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    int need = 0; /* stencil bits the bit needs: 0x1 one, 0x80 eight */
    if (mode == ADV_DEPTH_COMPOSITE_LESS || mode == ADV_DEPTH_COMPOSITE_LEQUAL)
        while (need < 31 && (*bit >> need) != 0)
            need++;
    return adv__gl_check_draw_framebuffer("adv_depth_composite_draw", true, need,
                                          "compositing with depth", NULL);
}

/* One image, with the state saved by the caller: the program, the textures and the pass's
 * raster state are set here. */
static void composite(const adv_depth_composite* dc, const adv_depth_layer_gl* img,
                      adv_depth_composite_mode mode, unsigned bit)
{
    ADV_ASSERT(img->color_tex && img->depth_tex && img->width > 0 && img->height > 0);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    glUseProgram(dc->program.id);
    glUniform1i(dc->u_color, 0);
    glUniform1i(dc->u_depth, 1);
    glUniform4i(dc->u_size, vp[0], vp[1], img->width, img->height);
    glUniform1i(dc->u_background, mode == ADV_DEPTH_COMPOSITE_REPLACE);
    adv__gl_bind_texture(1, GL_TEXTURE_2D, img->depth_tex, 0);
    adv__gl_bind_texture(0, GL_TEXTURE_2D, img->color_tex, 0);
    adv__gl_pass_raster();
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    if (mode == ADV_DEPTH_COMPOSITE_REPLACE || mode == ADV_DEPTH_COMPOSITE_PASTE) {
        /* The base (all of it), or a 2D paste (its drawn pixels): colour and depth, no test. */
        glDisable(GL_STENCIL_TEST);
        glDepthFunc(GL_ALWAYS);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        adv_fullscreen_draw(&dc->triangle);
        return;
    }
    /* 1. The image's depth, colour masked, depth tested; the bit set where it passes. */
    glEnable(GL_STENCIL_TEST);
    glStencilMask(bit);
    glStencilFunc(GL_ALWAYS, (GLint)bit, bit);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glDepthFunc(mode == ADV_DEPTH_COMPOSITE_LEQUAL ? GL_LEQUAL : GL_LESS);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    adv_fullscreen_draw(&dc->triangle);
    /* 2. The image's colour where the bit is set, without the depth test; the bit cleared. */
    glDisable(GL_DEPTH_TEST);
    glStencilFunc(GL_EQUAL, (GLint)bit, bit);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    adv_fullscreen_draw(&dc->triangle);
}

enum {
    GROUPS = ADV__GL_PROGRAM | ADV__GL_VERTEX | ADV__GL_TEXTURES | ADV__GL_UNITS(2) |
             ADV__GL_DEPTH | ADV__GL_STENCIL | ADV__GL_BLEND | ADV__GL_RASTER
};

/* images[0 .. count) by desc's mode, the first one copied instead when `base` is set. */
static adv_result composite_all(const adv_depth_composite* dc, const adv_depth_layer_gl* images,
                                size_t count, bool base, const adv_depth_composite_desc* desc)
{
    unsigned bit;
    adv_result r = check(desc, &bit);
    if (r != ADV_OK)
        return r;
    adv_depth_composite_mode mode = desc ? desc->mode : ADV_DEPTH_COMPOSITE_LESS;
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, GROUPS);
    for (size_t i = 0; i < count; i++)
        composite(dc, &images[i], i == 0 && base ? ADV_DEPTH_COMPOSITE_REPLACE : mode, bit);
    adv__gl_state_restore(&saved);
    return ADV_OK;
}

adv_result adv_depth_composite_draw(const adv_depth_composite* dc, const adv_depth_layer_gl* image,
                                    const adv_depth_composite_desc* desc)
{
    ADV_ASSERT(dc && image);
    return composite_all(dc, image, 1, false, desc);
}

adv_result adv_depth_composite_layers(const adv_depth_composite* dc,
                                      const adv_depth_layer_gl* images, size_t count,
                                      const adv_depth_composite_desc* desc)
{
    ADV_ASSERT(dc && images && count >= 1);
    return composite_all(dc, images, count, true, desc);
}
