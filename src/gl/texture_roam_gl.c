/* advgl_gl: the roaming texture -- a toroidal window subloaded as it moves (see
 * advgl/texture_roam_gl.h). */
#include <advgl/texture_roam_gl.h>

static bool window_fits(const adv_roam_source* s, int64_t x, int64_t y, uint32_t w, uint32_t h)
{
    return x >= 0 && y >= 0 && (uint64_t)x + w <= s->width && (uint64_t)y + h <= s->height;
}

static adv_result check_origin(const adv_roaming_texture* rt, int64_t x, int64_t y)
{
    const adv_roam_source* s = &rt->source;
    if (window_fits(s, x, y, rt->window.width, rt->window.height))
        return ADV_OK;
    adv_logf(ADV_LOG_ERROR,
             "roaming texture: a %u x %u window at (%lld, %lld) leaves the "
             "%llu x %llu image",
             rt->window.width, rt->window.height, (long long)x, (long long)y,
             (unsigned long long)s->width, (unsigned long long)s->height);
    return ADV_ERR_INVALID_ARGUMENT;
}

/* Read one exposed strip into the scratch image and subload its pieces. */
static adv_result load_strip(adv_roaming_texture* rt, const adv_roam_strip* strip)
{
    adv_image view = rt->scratch; /* not owning: the strip's shape over the scratch pixels */
    view.width = strip->width;
    view.height = strip->height;
    view.stride = (size_t)strip->width * view.channels;
    adv_result r = rt->source.read(rt->source.user, (uint64_t)strip->x, (uint64_t)strip->y, &view);
    for (uint32_t i = 0; r == ADV_OK && i < strip->piece_count; i++) {
        const adv_roam_piece* p = &strip->pieces[i];
        r = adv_texture_subload(&rt->texture, p->tex_x, p->tex_y, &view, p->strip_x, p->strip_y,
                                p->width, p->height, &rt->stats);
    }
    return r;
}

adv_result adv_roaming_texture_move(adv_roaming_texture* rt, int64_t x, int64_t y)
{
    ADV_ASSERT(rt && rt->texture.id);
    adv_result r = check_origin(rt, x, y);
    if (r != ADV_OK)
        return r;
    adv_roam_update u;
    adv_roam_update_compute(&u, &rt->window, x, y);
    for (uint32_t i = 0; r == ADV_OK && i < u.strip_count; i++)
        r = load_strip(rt, &u.strips[i]);
    if (r != ADV_OK) {
        rt->window.loaded = false; /* some texels may be new: reload all next time */
        return r;
    }
    rt->last = u;
    rt->window.x = x;
    rt->window.y = y;
    rt->window.loaded = true;
    return ADV_OK;
}

static adv_result make_quad(adv_gl_mesh* quad)
{
    /* Counter-clockwise from the bottom left; v = 0 at the top, so row y is drawn on top. */
    static const float positions[] = { -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0 };
    static const float texcoords[] = { 0, 1, 1, 1, 1, 0, 0, 0 };
    static const uint32_t indices[] = { 0, 1, 2, 0, 2, 3 };
    return adv_gl_mesh_init(quad, &(adv_gl_mesh_desc){ .positions = positions,
                                                       .texcoords = texcoords,
                                                       .vertex_count = 4,
                                                       .indices = indices,
                                                       .index_count = 6,
                                                       .label = "roaming texture quad" });
}

static adv_result check_size(uint32_t w, uint32_t h)
{
    GLint max = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
    if (w > (uint32_t)max || h > (uint32_t)max) {
        adv_logf(ADV_LOG_ERROR,
                 "roaming texture: a %u x %u window exceeds GL_MAX_TEXTURE_SIZE "
                 "%d",
                 w, h, max);
        return ADV_ERR_LIMIT;
    }
    return ADV_OK;
}

adv_result adv_roaming_texture_init(adv_roaming_texture* rt, const adv_roam_source* source,
                                    int64_t x, int64_t y, const adv_roaming_texture_desc* desc)
{
    ADV_ASSERT(rt && source && source->read && source->channels >= 1 && source->channels <= 4);
    adv_roaming_texture_desc d = desc ? *desc : (adv_roaming_texture_desc){ 0 };
    uint32_t w = d.width ? d.width : 1024, h = d.height ? d.height : w;
    *rt = (adv_roaming_texture){ .source = *source, .window = { .width = w, .height = h } };
    adv_result r = check_size(w, h);
    if (r == ADV_OK)
        r = check_origin(rt, x, y);
    /* The blank image the texture is made from stays as the scratch for the strips. */
    if (r == ADV_OK)
        r = adv_image_init(&rt->scratch, w, h, source->channels, ADV_PIXEL_U8, NULL);
    if (r == ADV_OK)
        r = adv_texture_init(
            &rt->texture, &rt->scratch,
            &(adv_texture_desc){ .nearest = d.nearest, .wrap = GL_REPEAT, .label = d.label });
    if (r == ADV_OK)
        r = make_quad(&rt->quad);
    if (r == ADV_OK)
        r = adv_roaming_texture_move(rt, x, y);
    if (r != ADV_OK)
        adv_roaming_texture_deinit(rt);
    return r;
}

void adv_roaming_texture_deinit(adv_roaming_texture* rt)
{
    if (!rt)
        return;
    adv_texture_deinit(&rt->texture);
    adv_gl_mesh_deinit(&rt->quad);
    adv_image_deinit(&rt->scratch);
    *rt = (adv_roaming_texture){ 0 };
}

adv_result adv_roaming_texture_draw(const adv_roaming_texture* rt, adv_classic* c, double x,
                                    double y, double w, double h)
{
    ADV_ASSERT(rt && rt->texture.id && c);
    adv_classic_state s;
    adv_classic_state_default(&s);
    s.texture_target = ADV_TEXTURE_2D;
    s.texture = rt->texture.id;
    s.texenv = ADV_TEXENV_REPLACE;
    static const adv_texture_base base[] = { ADV_TEXTURE_BASE_LUMINANCE,
                                             ADV_TEXTURE_BASE_LUMINANCE_ALPHA, ADV_TEXTURE_BASE_RGB,
                                             ADV_TEXTURE_BASE_RGBA };
    s.texture_base = base[rt->source.channels - 1];
    /* The course's texture-matrix translate by origin / size. */
    adv_roam_texture_matrix(&rt->window, x, y, w, h, (float*)s.texture_matrix);
    return adv_classic_draw(c, &s, &rt->quad);
}
