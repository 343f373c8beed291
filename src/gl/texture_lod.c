/* advgl_gl: texture LOD control and the progressive loader (see advgl/texture_lod.h). */
#include <advgl/texture_lod.h>
#include <advgl/texture_subload.h>

#include "internal.h"

#include <math.h>

/* ---- binding and level queries ------------------------------------------------------------ */

static bool known_target(GLenum target)
{
    return target == GL_TEXTURE_1D || target == GL_TEXTURE_2D || target == GL_TEXTURE_3D ||
           target == GL_TEXTURE_CUBE_MAP;
}

/* Bind texture to target on unit 0, having saved that unit into *saved (restore it). */
static void bind(adv__gl_state* saved, GLenum target, GLuint texture)
{
    adv__gl_state_save_only(saved, ADV__GL_TEXTURES | ADV__GL_UNITS(1));
    glBindTexture(target, texture);
}

typedef struct level_info {
    GLint width, height, depth, format;
} level_info;

/* Size and internal format of a level of the bound texture (a cube map's +x face). */
static level_info level_of(GLenum target, int32_t level)
{
    GLenum t = target == GL_TEXTURE_CUBE_MAP ? GL_TEXTURE_CUBE_MAP_POSITIVE_X : target;
    level_info i = { 0 };
    glGetTexLevelParameteriv(t, level, GL_TEXTURE_WIDTH, &i.width);
    glGetTexLevelParameteriv(t, level, GL_TEXTURE_HEIGHT, &i.height);
    glGetTexLevelParameteriv(t, level, GL_TEXTURE_DEPTH, &i.depth);
    glGetTexLevelParameteriv(t, level, GL_TEXTURE_INTERNAL_FORMAT, &i.format);
    return i;
}

static GLint halve(GLint size, int32_t times)
{
    GLint s = times >= 31 ? 0 : size >> times;
    return s > 0 ? s : 1;
}

/* ---- LOD parameters ----------------------------------------------------------------------- */

adv_texture_lod adv_texture_lod_default(void)
{
    return (adv_texture_lod){ .base_level = 0,
                              .max_level = 1000,
                              .min_lod = -1000.0f,
                              .max_lod = 1000.0f,
                              .lod_bias = 0.0f };
}

static adv_result check_numbers(const adv_texture_lod* lod)
{
    GLfloat max_bias = 0;
    glGetFloatv(GL_MAX_TEXTURE_LOD_BIAS, &max_bias);
    const char* bad = NULL;
    if (lod->base_level < 0)
        bad = "base_level is negative";
    else if (lod->max_level < lod->base_level)
        bad = "max_level is below base_level";
    else if (!isfinite(lod->min_lod) || !isfinite(lod->max_lod) || !isfinite(lod->lod_bias))
        bad = "min_lod, max_lod and lod_bias must be finite numbers";
    else if (lod->min_lod > lod->max_lod)
        bad = "min_lod is above max_lod";
    else if (fabsf(lod->lod_bias) > max_bias)
        bad = "|lod_bias| is above GL_MAX_TEXTURE_LOD_BIAS";
    if (!bad)
        return ADV_OK;
    adv_logf(ADV_LOG_ERROR,
             "adv_texture_lod_set: %s (base_level %d, max_level %d, min_lod %g, "
             "max_lod %g, lod_bias %g; GL_MAX_TEXTURE_LOD_BIAS %g)",
             bad, (int)lod->base_level, (int)lod->max_level, (double)lod->min_lod,
             (double)lod->max_lod, (double)lod->lod_bias, (double)max_bias);
    return ADV_ERR_INVALID_ARGUMENT;
}

static bool is_mipmap_filter(GLint f)
{
    return f == GL_NEAREST_MIPMAP_NEAREST || f == GL_LINEAR_MIPMAP_NEAREST ||
           f == GL_NEAREST_MIPMAP_LINEAR || f == GL_LINEAR_MIPMAP_LINEAR;
}

/* The levels sampling may use (base .. min(max_level, the chain's end)) exist at the sizes
 * GL's completeness rule wants, in the base level's format. Requires the texture bound. */
static adv_result check_levels(GLenum target, GLuint texture, const adv_texture_lod* lod)
{
    level_info base = level_of(target, lod->base_level);
    if (base.width < 1) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_texture_lod_set: base_level %d is not a level texture %u "
                 "defines",
                 (int)lod->base_level, (unsigned)texture);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    GLint min_filter = 0;
    glGetTexParameteriv(target, GL_TEXTURE_MIN_FILTER, &min_filter);
    if (!is_mipmap_filter(min_filter))
        return ADV_OK; /* only the base level is sampled */
    GLint largest = base.width > base.height ? base.width : base.height;
    if (target == GL_TEXTURE_3D && base.depth > largest)
        largest = base.depth;
    int32_t last = lod->base_level;
    while (halve(largest, last - lod->base_level) > 1 && last < lod->max_level)
        last++;
    for (int32_t k = lod->base_level + 1; k <= last; k++) {
        level_info have = level_of(target, k);
        int32_t d = k - lod->base_level;
        bool depth_ok = target != GL_TEXTURE_3D || have.depth == halve(base.depth, d);
        if (have.width != halve(base.width, d) || have.height != halve(base.height, d) ||
            !depth_ok || have.format != base.format) {
            adv_logf(ADV_LOG_ERROR,
                     "adv_texture_lod_set: texture %u would be incomplete: level "
                     "%d (needed for base_level %d .. %d) is %s",
                     (unsigned)texture, (int)k, (int)lod->base_level, (int)last,
                     have.width < 1 ? "not defined" : "of the wrong size or format");
            return ADV_ERR_INVALID_ARGUMENT;
        }
    }
    return ADV_OK;
}

static adv_result check_texture(const char* fn, GLenum target, GLuint texture)
{
    if (!known_target(target)) {
        adv_logf(ADV_LOG_ERROR, "%s: target 0x%04X is not GL_TEXTURE_1D, 2D, 3D or CUBE_MAP", fn,
                 (unsigned)target);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (!glIsTexture(texture)) {
        adv_logf(ADV_LOG_ERROR, "%s: %u is not a texture name", fn, (unsigned)texture);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return ADV_OK;
}

/* Requires the texture bound to target. */
static void apply(GLenum target, const adv_texture_lod* lod)
{
    glTexParameteri(target, GL_TEXTURE_BASE_LEVEL, lod->base_level);
    glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, lod->max_level);
    glTexParameterf(target, GL_TEXTURE_MIN_LOD, lod->min_lod);
    glTexParameterf(target, GL_TEXTURE_MAX_LOD, lod->max_lod);
    glTexParameterf(target, GL_TEXTURE_LOD_BIAS, lod->lod_bias);
}

adv_result adv_texture_lod_set(GLenum target, GLuint texture, const adv_texture_lod* lod)
{
    ADV_ASSERT(lod);
    adv_result r = check_texture("adv_texture_lod_set", target, texture);
    if (r == ADV_OK)
        r = check_numbers(lod);
    if (r != ADV_OK)
        return r;
    adv__gl_state saved;
    bind(&saved, target, texture);
    r = check_levels(target, texture, lod);
    if (r == ADV_OK)
        apply(target, lod);
    adv__gl_state_restore(&saved);
    return r;
}

adv_result adv_texture_lod_get(adv_texture_lod* lod, GLenum target, GLuint texture)
{
    ADV_ASSERT(lod);
    *lod = adv_texture_lod_default();
    adv_result r = check_texture("adv_texture_lod_get", target, texture);
    if (r != ADV_OK)
        return r;
    adv__gl_state saved;
    bind(&saved, target, texture);
    GLint base = 0, max = 0;
    glGetTexParameteriv(target, GL_TEXTURE_BASE_LEVEL, &base);
    glGetTexParameteriv(target, GL_TEXTURE_MAX_LEVEL, &max);
    lod->base_level = base;
    lod->max_level = max;
    glGetTexParameterfv(target, GL_TEXTURE_MIN_LOD, &lod->min_lod);
    glGetTexParameterfv(target, GL_TEXTURE_MAX_LOD, &lod->max_lod);
    glGetTexParameterfv(target, GL_TEXTURE_LOD_BIAS, &lod->lod_bias);
    adv__gl_state_restore(&saved);
    return ADV_OK;
}

/* ---- the loader: unpack state ------------------------------------------------------------- */

/* Unit 0's GL_TEXTURE_2D binding and the unpack state the uploads set, saved into *saved
 * (restore it); the texture bound, rows tightly packed. */
static void upload_begin(adv__gl_state* saved, GLuint texture)
{
    adv__gl_state_save_only(saved, ADV__GL_TEXTURES | ADV__GL_UNITS(1) | ADV__GL_PIXEL_STORE);
    adv__gl_unpack_set(NULL);
    glBindTexture(GL_TEXTURE_2D, texture);
}

/* ---- the loader: chain checks ------------------------------------------------------------- */

static adv_result chain_error(const char* what, uint32_t level)
{
    adv_logf(ADV_LOG_ERROR, "adv_texture_loader_init: chain level %u %s", (unsigned)level, what);
    return ADV_ERR_INVALID_ARGUMENT;
}

static adv_result check_chain(const adv_mip_chain* c)
{
    if (c->level_count < 1 || c->levels[0].width < 1 || c->levels[0].height < 1 ||
        !c->levels[0].pixels) {
        adv_logf(ADV_LOG_ERROR, "adv_texture_loader_init: the chain is empty");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    const adv_image* l0 = &c->levels[0];
    uint32_t want = adv_mip_level_count(l0->width, l0->height);
    if (c->level_count != want) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_texture_loader_init: the chain has %u levels; a %ux%u "
                 "level 0 needs %u",
                 (unsigned)c->level_count, (unsigned)l0->width, (unsigned)l0->height,
                 (unsigned)want);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    if (l0->width > (uint32_t)max_size || l0->height > (uint32_t)max_size)
        return chain_error("is larger than GL_MAX_TEXTURE_SIZE", 0);
    for (uint32_t k = 0; k < c->level_count; k++) {
        const adv_image* im = &c->levels[k];
        uint32_t w, h;
        adv_mip_level_size(l0->width, l0->height, k, &w, &h);
        if (im->width != w || im->height != h)
            return chain_error("is not of GL's size for its level", k);
        if (im->channels != l0->channels || im->type != l0->type || !im->pixels ||
            im->channels < 1 || im->channels > 4)
            return chain_error("differs from level 0 in channels or pixel type, or is empty", k);
        if (im->stride % (im->channels * adv_pixel_type_size(im->type)) != 0)
            return chain_error("has a row stride that is not a whole number of pixels", k);
    }
    return ADV_OK;
}

static adv_result check_desc(const adv_texture_loader_desc* d, const adv_image* l0)
{
    if (!(d->lod_ramp >= 0.0f && d->lod_ramp <= 1.0f)) {
        adv_logf(ADV_LOG_ERROR, "adv_texture_loader_init: lod_ramp %g is not in [0, 1]",
                 (double)d->lod_ramp);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (d->srgb && (l0->type != ADV_PIXEL_U8 || l0->channels < 3)) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_texture_loader_init: srgb needs a U8 RGB or RGBA chain, "
                 "not %u channels of %s",
                 (unsigned)l0->channels, l0->type == ADV_PIXEL_U8 ? "U8" : "F32");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return ADV_OK;
}

/* ---- the loader: uploads ------------------------------------------------------------------ */

static size_t level_texels(const adv_texture_loader* l, uint32_t level)
{
    const adv_image* im = &l->chain->levels[level];
    return (size_t)im->width * im->height;
}

/* The level the next texels go to. */
static uint32_t next_level(const adv_texture_loader* l)
{
    return l->level_count - 1 - l->levels_loaded;
}

/* Texels [first, first + count) of `level` in row order: a partial row, whole rows, a partial
 * row, each a rectangle subloaded out of the chain's level image. */
static void upload_span(const adv_texture_loader* l, uint32_t level, size_t first, size_t count)
{
    const adv_image* im = &l->chain->levels[level];
    size_t w = im->width;
    while (count > 0) {
        size_t y = first / w, x = first % w;
        size_t cols = x == 0 && count >= w ? w : (count < w - x ? count : w - x);
        size_t rows = x == 0 && count >= w ? count / w : 1;
        adv_result r =
            adv_texture_subload_level(&l->texture, level, (uint32_t)x, (uint32_t)y, im, (uint32_t)x,
                                      (uint32_t)y, (uint32_t)cols, (uint32_t)rows, NULL);
        ADV_ASSERT(r == ADV_OK); /* the chain was checked against the texture at init */
        (void)r;
        first += cols * rows;
        count -= cols * rows;
    }
}

/* Upload up to budget texels, coarsest level first. Returns the texels uploaded. Requires
 * the upload state begun. */
static size_t upload_budget(adv_texture_loader* l, size_t budget)
{
    size_t done = 0;
    while (budget > 0 && l->levels_loaded < l->level_count) {
        uint32_t level = next_level(l);
        size_t left = level_texels(l, level) - l->partial_texels;
        size_t n = left < budget ? left : budget;
        upload_span(l, level, l->partial_texels, n);
        l->partial_texels += n;
        budget -= n;
        done += n;
        if (l->partial_texels == level_texels(l, level)) {
            l->levels_loaded++;
            l->partial_texels = 0;
        }
    }
    l->texels_uploaded += done;
    return done;
}

/* BASE_LEVEL at the finest complete level; MIN_LOD holds shown_level (eased by lod_ramp),
 * which is never finer than BASE_LEVEL. Requires the texture bound. */
static void update_lod(adv_texture_loader* l, bool jump)
{
    float finest = (float)adv_texture_loader_finest_level(l);
    float eased = l->shown_level - l->lod_ramp;
    l->shown_level = jump || l->lod_ramp == 0.0f || eased < finest ? finest : eased;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, (GLint)finest);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, l->shown_level - finest);
}

/* Every level at its size, without data, and the sampling parameters. Requires the texture
 * bound. */
static void define_texture(adv_texture_loader* l, const adv__gl_upload_format* u,
                           const adv_texture_loader_desc* d)
{
    for (uint32_t k = 0; k < l->level_count; k++) {
        const adv_image* im = &l->chain->levels[k];
        glTexImage2D(GL_TEXTURE_2D, (GLint)k, u->internal, (GLsizei)im->width, (GLsizei)im->height,
                     0, u->format, u->type, NULL);
    }
    GLint wrap = d->wrap ? (GLint)d->wrap : GL_REPEAT;
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, u->swizzle);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, (GLint)l->level_count - 1);
    if (d->label)
        adv_gl_label(GL_TEXTURE, l->texture.id, d->label);
}

adv_result adv_texture_loader_init(adv_texture_loader* l, const adv_mip_chain* chain,
                                   const adv_texture_loader_desc* desc)
{
    ADV_ASSERT(l && chain);
    adv_texture_loader_desc d = desc ? *desc : (adv_texture_loader_desc){ 0 };
    *l = (adv_texture_loader){ 0 };
    adv_result r = check_chain(chain);
    if (r == ADV_OK)
        r = check_desc(&d, &chain->levels[0]);
    if (r != ADV_OK)
        return r;
    const adv_image* l0 = &chain->levels[0];
    adv__gl_upload_format u = adv__gl_image_format(l0);
    if (d.srgb)
        u.internal = l0->channels == 4 ? GL_SRGB8_ALPHA8 : GL_SRGB8;
    l->chain = chain;
    l->level_count = chain->level_count;
    l->texels_per_step = d.texels_per_step;
    l->lod_ramp = d.lod_ramp;
    for (uint32_t k = 0; k < l->level_count; k++)
        l->texels_total += level_texels(l, k);
    l->texture = (adv_texture){
        .target = GL_TEXTURE_2D, .width = l0->width, .height = l0->height, .depth = 1
    };
    glGenTextures(1, &l->texture.id);
    adv__gl_state s;
    upload_begin(&s, l->texture.id);
    define_texture(l, &u, &d);
    upload_budget(l, 1); /* the 1x1 level: complete from the start */
    l->shown_level = (float)(l->level_count - 1);
    update_lod(l, true);
    adv__gl_state_restore(&s);
    return ADV_OK;
}

size_t adv_texture_loader_step(adv_texture_loader* l)
{
    ADV_ASSERT(l && l->texture.id);
    size_t budget = l->texels_per_step;
    if (budget == 0 && l->levels_loaded < l->level_count)
        budget = level_texels(l, next_level(l)) - l->partial_texels;
    adv__gl_state s;
    upload_begin(&s, l->texture.id);
    size_t done = upload_budget(l, budget);
    update_lod(l, false);
    adv__gl_state_restore(&s);
    return done;
}

void adv_texture_loader_finish(adv_texture_loader* l)
{
    ADV_ASSERT(l && l->texture.id);
    adv__gl_state s;
    upload_begin(&s, l->texture.id);
    upload_budget(l, l->texels_total - l->texels_uploaded);
    update_lod(l, true);
    adv__gl_state_restore(&s);
}

uint32_t adv_texture_loader_finest_level(const adv_texture_loader* l)
{
    ADV_ASSERT(l && l->levels_loaded >= 1);
    return l->level_count - l->levels_loaded;
}

bool adv_texture_loader_done(const adv_texture_loader* l)
{
    return l->levels_loaded == l->level_count && l->shown_level == 0.0f;
}

void adv_texture_loader_deinit(adv_texture_loader* l)
{
    if (!l)
        return;
    adv_texture_deinit(&l->texture);
    *l = (adv_texture_loader){ 0 };
}
