/* advgl_gl: textures from adv_image (see advgl/texture.h). */
#include <advgl/texture.h>

#include "internal.h"

adv__gl_upload_format adv__gl_image_format(const adv_image* img)
{
    bool f = img->type == ADV_PIXEL_F32;
    adv__gl_upload_format u = {
        0, 0, f ? GL_FLOAT : GL_UNSIGNED_BYTE, { GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA }
    };
    switch (img->channels) {
    case 1:
        u.internal = f ? GL_R32F : GL_R8, u.format = GL_RED;
        u.swizzle[1] = u.swizzle[2] = GL_RED, u.swizzle[3] = GL_ONE;
        break;
    case 2:
        u.internal = f ? GL_RG32F : GL_RG8, u.format = GL_RG;
        u.swizzle[1] = u.swizzle[2] = GL_RED, u.swizzle[3] = GL_GREEN;
        break;
    case 3: u.internal = f ? GL_RGB32F : GL_RGB8, u.format = GL_RGB; break;
    default: u.internal = f ? GL_RGBA32F : GL_RGBA8, u.format = GL_RGBA; break;
    }
    return u;
}

static bool same_shape(const adv_image* a, const adv_image* b)
{
    return a->width == b->width && a->height == b->height && a->channels == b->channels &&
           a->type == b->type;
}

static void upload(GLenum target, const adv_image* images, size_t n, const adv__gl_upload_format* u)
{
    const adv_image* im = &images[0];
    GLsizei w = (GLsizei)im->width, h = (GLsizei)im->height;
    switch (target) {
    case GL_TEXTURE_1D:
        glTexImage1D(target, 0, u->internal, w, 0, u->format, u->type, im->pixels);
        break;
    case GL_TEXTURE_3D:
        glTexImage3D(target, 0, u->internal, w, h, (GLsizei)n, 0, u->format, u->type, NULL);
        for (size_t z = 0; z < n; z++)
            glTexSubImage3D(target, 0, 0, 0, (GLint)z, w, h, 1, u->format, u->type,
                            images[z].pixels);
        break;
    case GL_TEXTURE_CUBE_MAP:
        for (size_t face = 0; face < 6; face++)
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)face, 0, u->internal, w, h, 0,
                         u->format, u->type, images[face].pixels);
        break;
    default: glTexImage2D(target, 0, u->internal, w, h, 0, u->format, u->type, im->pixels); break;
    }
}

static adv_result check_images(GLenum target, const adv_image* images, size_t n,
                               const adv_texture_desc* d)
{
    const char* label = d->label;
    const char* name = label ? label : "texture";
    size_t need = target == GL_TEXTURE_CUBE_MAP ? 6 : target == GL_TEXTURE_3D ? n : 1;
    if (n < need || n == 0 || (target == GL_TEXTURE_CUBE_MAP && n != 6)) {
        adv_logf(ADV_LOG_ERROR, "%s: %zu images given, %zu needed", name, n, need ? need : 1);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    for (size_t i = 1; i < n; i++)
        if (!same_shape(&images[0], &images[i])) {
            adv_logf(ADV_LOG_ERROR, "%s: image %zu differs in size, channels or type from image 0",
                     name, i);
            return ADV_ERR_INVALID_ARGUMENT;
        }
    if (target == GL_TEXTURE_1D && images[0].height != 1) {
        adv_logf(ADV_LOG_ERROR, "%s: a 1D texture needs an image of height 1, not %u", name,
                 (unsigned)images[0].height);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (target == GL_TEXTURE_CUBE_MAP && images[0].width != images[0].height) {
        adv_logf(ADV_LOG_ERROR, "%s: cube faces must be square", name);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (d->srgb && (images[0].type != ADV_PIXEL_U8 || images[0].channels < 3)) {
        adv_logf(ADV_LOG_ERROR, "%s: srgb needs a U8 RGB or RGBA image, not %s with %u channels",
                 name, images[0].type == ADV_PIXEL_U8 ? "U8" : "F32", (unsigned)images[0].channels);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return ADV_OK;
}

adv_result adv_texture_init(adv_texture* t, const adv_image* images, const adv_texture_desc* desc)
{
    ADV_ASSERT(t && images);
    adv_texture_desc d = desc ? *desc : (adv_texture_desc){ 0 };
    GLenum target = d.target ? d.target : GL_TEXTURE_2D;
    size_t n = d.layer_count ? d.layer_count : 1;
    *t = (adv_texture){ 0 };
    adv_result r = check_images(target, images, n, &d);
    if (r != ADV_OK)
        return r;

    adv__gl_state saved; /* leaves unit 0 active */
    adv__gl_state_save_only(&saved, ADV__GL_TEXTURES | ADV__GL_UNITS(1) | ADV__GL_PIXEL_STORE);
    adv__gl_unpack_set(NULL);
    glGenTextures(1, &t->id);
    glBindTexture(target, t->id);
    adv__gl_upload_format u = adv__gl_image_format(&images[0]);
    if (d.srgb)
        u.internal = images[0].channels == 3 ? GL_SRGB8 : GL_SRGB8_ALPHA8;
    upload(target, images, n, &u);
    glTexParameteriv(target, GL_TEXTURE_SWIZZLE_RGBA, u.swizzle);
    GLenum wrap = d.wrap ? d.wrap : target == GL_TEXTURE_CUBE_MAP ? GL_CLAMP_TO_EDGE : GL_REPEAT;
    glTexParameteri(target, GL_TEXTURE_WRAP_S, (GLint)wrap);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, (GLint)wrap);
    glTexParameteri(target, GL_TEXTURE_WRAP_R, (GLint)wrap);
    GLint mag = d.nearest ? GL_NEAREST : GL_LINEAR;
    GLint min = d.mipmaps ? (d.nearest ? GL_NEAREST_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_LINEAR) : mag;
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, mag);
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, min);
    if (d.mipmaps)
        glGenerateMipmap(target);
    if (d.label)
        adv_gl_label(GL_TEXTURE, t->id, d.label);
    adv__gl_state_restore(&saved);
    t->target = target;
    t->width = images[0].width;
    t->height = images[0].height;
    t->depth = target == GL_TEXTURE_3D ? (uint32_t)n : 1;
    return ADV_OK;
}

void adv_texture_deinit(adv_texture* t)
{
    if (t && t->id)
        glDeleteTextures(1, &t->id);
    if (t)
        *t = (adv_texture){ 0 };
}

static bool valid_min_filter(GLenum f)
{
    return f == GL_NEAREST || f == GL_LINEAR || f == GL_NEAREST_MIPMAP_NEAREST ||
           f == GL_LINEAR_MIPMAP_NEAREST || f == GL_NEAREST_MIPMAP_LINEAR ||
           f == GL_LINEAR_MIPMAP_LINEAR;
}

adv_texture_filter adv_texture_filter_get(const adv_texture* t)
{
    ADV_ASSERT(t && t->id);
    GLint min = 0, mag = 0;
    adv__gl_state saved; /* leaves unit 0 active */
    adv__gl_state_save_only(&saved, ADV__GL_TEXTURES | ADV__GL_UNITS(1));
    glBindTexture(t->target, t->id);
    glGetTexParameteriv(t->target, GL_TEXTURE_MIN_FILTER, &min);
    glGetTexParameteriv(t->target, GL_TEXTURE_MAG_FILTER, &mag);
    adv__gl_state_restore(&saved);
    return (adv_texture_filter){ (GLenum)min, (GLenum)mag };
}

void adv_texture_filter_set(const adv_texture* t, adv_texture_filter f)
{
    ADV_ASSERT(t && t->id && valid_min_filter(f.min) &&
               (f.mag == GL_NEAREST || f.mag == GL_LINEAR));
    adv__gl_state saved; /* leaves unit 0 active */
    adv__gl_state_save_only(&saved, ADV__GL_TEXTURES | ADV__GL_UNITS(1));
    glBindTexture(t->target, t->id);
    glTexParameteri(t->target, GL_TEXTURE_MIN_FILTER, (GLint)f.min);
    glTexParameteri(t->target, GL_TEXTURE_MAG_FILTER, (GLint)f.mag);
    adv__gl_state_restore(&saved);
}
