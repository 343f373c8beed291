/* advgl_gl: 3D textures (course 5.16; see advgl/solid_texture_gl.h): solid materials and
 * function tables as GL_TEXTURE_3D, checked against the proxy first; carving by texgen. */
#include "internal.h"

#include <advgl/solid_texture_gl.h>
#include <advgl/texture_limits.h>

enum { DEFAULT_SIZE = 64, DEFAULT_TABLE = 32 };

/* ADV_OK when a w x h x d texture of `format` fits, else ADV_ERR_LIMIT naming the largest
 * cube that does. */
static adv_result check_fits(const char* fn, GLenum format, int w, int h, int d, bool mipmaps)
{
    bool fits = false;
    adv_result r = adv_tex_proxy_fits(&(adv_tex_proxy_desc){ .target = GL_TEXTURE_3D,
                                                             .internal_format = format,
                                                             .width = w,
                                                             .height = h,
                                                             .depth = d,
                                                             .mipmapped = mipmaps },
                                      &fits);
    if (r != ADV_OK || fits)
        return r;
    int largest = 0;
    adv_tex_largest_fit(GL_TEXTURE_3D, format, mipmaps, &largest);
    adv_logf(ADV_LOG_ERROR,
             "%s: a %d x %d x %d %s 3D texture does not fit this driver (the proxy says no); "
             "the largest cube that fits is %d^3",
             fn, w, h, d, format == GL_R32F ? "R32F" : "RGB8", largest);
    return ADV_ERR_LIMIT;
}

static adv_result upload(adv_texture* t, const adv_image* slices, size_t count,
                         const adv_solid_texture_desc* desc, const char* label)
{
    const adv_solid_texture_desc none = { 0 };
    const adv_solid_texture_desc* d = desc ? desc : &none;
    return adv_texture_init(t, slices,
                            &(adv_texture_desc){ .target = GL_TEXTURE_3D,
                                                 .layer_count = count,
                                                 .mipmaps = d->mipmaps,
                                                 .nearest = d->nearest,
                                                 .wrap = d->wrap ? d->wrap : GL_CLAMP_TO_EDGE,
                                                 .label = label });
}

adv_result adv_solid_texture_init(adv_texture* t, const adv_solid_desc* material,
                                  const adv_solid_texture_desc* desc)
{
    ADV_ASSERT(t && material);
    *t = (adv_texture){ 0 };
    adv_result r = adv_solid_check(material, "adv_solid_texture_init");
    const int n = material->size ? (int)material->size : DEFAULT_SIZE;
    if (r == ADV_OK)
        r = check_fits("adv_solid_texture_init", GL_RGB8, n, n, n, desc && desc->mipmaps);
    if (r != ADV_OK)
        return r;
    adv_image* slices = adv_calloc(NULL, (size_t)n, sizeof *slices);
    if (!slices)
        return ADV_ERR_OUT_OF_MEMORY;
    r = adv_solid_slices_build(slices, material);
    if (r == ADV_OK) {
        r = upload(t, slices, (size_t)n, desc,
                   material->material == ADV_SOLID_MARBLE ? "solid marble" : "solid wood");
        adv_image_slices_deinit(slices, (size_t)n);
    }
    adv_free(NULL, slices);
    return r;
}

adv_result adv_table3_texture_init(adv_texture* t, adv_table3_fn f, void* user,
                                   const adv_table3_desc* table, const adv_solid_texture_desc* desc)
{
    ADV_ASSERT(t && f && table);
    *t = (adv_texture){ 0 };
    int n[3];
    for (int a = 0; a < 3; a++)
        n[a] = table->size[a] ? (int)table->size[a] : DEFAULT_TABLE;
    adv_result r = ADV_OK;
    if (n[0] >= 2 && n[1] >= 2 && n[2] >= 2) /* bad sizes: adv_table3_build says which */
        r = check_fits("adv_table3_texture_init", GL_R32F, n[0], n[1], n[2],
                       desc && desc->mipmaps);
    if (r != ADV_OK)
        return r;
    adv_image* slices = adv_calloc(NULL, (size_t)n[2], sizeof *slices);
    if (!slices)
        return ADV_ERR_OUT_OF_MEMORY;
    r = adv_table3_build(slices, f, user, table);
    if (r == ADV_OK) {
        r = upload(t, slices, (size_t)n[2], desc, "function table");
        adv_image_slices_deinit(slices, (size_t)n[2]);
    }
    adv_free(NULL, slices);
    return r;
}

static void carve(adv_classic_state* s, GLuint texture, adv_texture_base base,
                  float planes[3][4])
{
    s->texture_target = ADV_TEXTURE_3D;
    s->texture = texture;
    s->texture_base = base;
    for (int a = 0; a < 3; a++) {
        s->texgen[a] = ADV_TEXGEN_OBJECT_LINEAR;
        for (int c = 0; c < 4; c++)
            s->texgen_object_plane[a][c] = planes[a][c];
    }
    s->texgen[3] = ADV_TEXGEN_OFF;
}

void adv_solid_carve(adv_classic_state* s, GLuint texture, const float min[3], const float max[3])
{
    ADV_ASSERT(s && min && max);
    float planes[3][4] = { { 0 } };
    for (int a = 0; a < 3; a++) {
        ADV_ASSERT(max[a] > min[a]);
        planes[a][a] = 1.0f / (max[a] - min[a]);
        planes[a][3] = -min[a] / (max[a] - min[a]);
    }
    carve(s, texture, ADV_TEXTURE_BASE_RGB, planes);
}

void adv_table3_carve(adv_classic_state* s, GLuint texture, const adv_table3_desc* table)
{
    ADV_ASSERT(s && table);
    float planes[3][4];
    adv_table3_texgen_planes(table, planes);
    carve(s, texture, ADV_TEXTURE_BASE_LUMINANCE, planes);
}
