/* advgl_gl: a large texture as bordered tiles, and meshes drawn through them (course 5.1,
 * Figure 24; see advgl/texture_tiles_gl.h). */
#include <advgl/texture_tiles_gl.h>

#include <stdio.h>
#include <string.h>

static adv_result make_grid(adv_texture_tile_grid* g, const adv_image* image,
                            const adv_tiled_texture_desc* desc)
{
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    uint32_t border = desc->no_border ? 0 : 2;
    uint32_t tw = desc->tile_width ? desc->tile_width : (uint32_t)max_size - border;
    uint32_t th = desc->tile_height ? desc->tile_height : tw;
    if ((uint64_t)tw + border > (uint64_t)max_size || (uint64_t)th + border > (uint64_t)max_size) {
        adv_logf(ADV_LOG_ERROR,
                 "tiled texture: tiles of %ux%u with their border exceed "
                 "GL_MAX_TEXTURE_SIZE %d",
                 tw, th, max_size);
        return ADV_ERR_LIMIT;
    }
    adv_texture_tiles_desc td = {
        .tile_width = tw, .tile_height = th, .no_border = desc->no_border, .edge = desc->edge
    };
    return adv_texture_tile_grid_init(g, image->width, image->height, &td);
}

/* Extract tile i (row-major), upload it, free the tile image. */
static adv_result upload_tile(adv_tiled_texture* t, const adv_image* image, size_t i,
                              const adv_tiled_texture_desc* desc)
{
    uint32_t column = (uint32_t)(i % t->grid.columns), row = (uint32_t)(i / t->grid.columns);
    adv_image tile = { 0 };
    adv_result r = adv_texture_tile_extract(&tile, image, &t->grid, column, row, desc->allocator);
    if (r != ADV_OK)
        return r;
    char label[96];
    snprintf(label, sizeof label, "%s tile %u,%u", desc->label ? desc->label : "tiled texture",
             column, row);
    r = adv_texture_init(&t->tiles[i], &tile,
                         &(adv_texture_desc){ .wrap = GL_CLAMP_TO_EDGE, .label = label });
    adv_image_deinit(&tile);
    return r;
}

adv_result adv_tiled_texture_init(adv_tiled_texture* t, const adv_image* image,
                                  const adv_tiled_texture_desc* desc)
{
    ADV_ASSERT(t && image && desc);
    memset(t, 0, sizeof *t);
    adv_result r = make_grid(&t->grid, image, desc);
    if (r != ADV_OK) {
        memset(t, 0, sizeof *t);
        return r;
    }
    t->allocator = desc->allocator;
    t->tile_count = adv_texture_tile_count(&t->grid);
    t->tiles = adv_calloc(desc->allocator, t->tile_count, sizeof *t->tiles);
    if (!t->tiles) {
        adv_logf(ADV_LOG_ERROR, "tiled texture: out of memory for %zu tiles", t->tile_count);
        memset(t, 0, sizeof *t);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    for (size_t i = 0; i < t->tile_count && r == ADV_OK; i++)
        r = upload_tile(t, image, i, desc);
    if (r != ADV_OK)
        adv_tiled_texture_deinit(t);
    return r;
}

void adv_tiled_texture_deinit(adv_tiled_texture* t)
{
    if (!t)
        return;
    for (size_t i = 0; t->tiles && i < t->tile_count; i++)
        adv_texture_deinit(&t->tiles[i]);
    adv_free(t->allocator, t->tiles);
    memset(t, 0, sizeof *t);
}

static adv_result check_mesh(const adv_tiled_mesh_desc* d)
{
    size_t corners = d->indices ? d->index_count : d->vertex_count;
    if (d->vertex_count == 0 || corners % 3 != 0) {
        adv_logf(ADV_LOG_ERROR, "tiled mesh: %zu %s is not a whole number of triangles", corners,
                 d->indices ? "indices" : "vertices");
        return ADV_ERR_INVALID_ARGUMENT;
    }
    for (size_t i = 0; d->indices && i < d->index_count; i++)
        if (d->indices[i] >= d->vertex_count) {
            adv_logf(ADV_LOG_ERROR, "tiled mesh: index %zu is %u, beyond %zu vertices", i,
                     d->indices[i], d->vertex_count);
            return ADV_ERR_INVALID_ARGUMENT;
        }
    return ADV_OK;
}

/* Clip for tile i into the scratch arrays and upload what is left. */
static adv_result upload_pieces(adv_tiled_mesh* m, const adv_tiled_texture* t, size_t i,
                                const adv_tiled_mesh_desc* d, float* pos, float* st,
                                size_t capacity)
{
    uint32_t column = (uint32_t)(i % t->grid.columns), row = (uint32_t)(i / t->grid.columns);
    size_t n =
        adv_texture_tile_clip_mesh(pos, st, capacity, d->positions, d->texcoords, d->vertex_count,
                                   d->indices, d->index_count, &t->grid, column, row);
    if (n == 0)
        return ADV_OK;
    m->triangle_count += n / 3;
    return adv_gl_mesh_init(&m->pieces[i], &(adv_gl_mesh_desc){ .positions = pos,
                                                                .texcoords = st,
                                                                .vertex_count = n,
                                                                .label = "tiled mesh piece" });
}

adv_result adv_tiled_mesh_init(adv_tiled_mesh* m, const adv_tiled_texture* t,
                               const adv_tiled_mesh_desc* desc)
{
    ADV_ASSERT(m && t && desc && desc->positions && desc->texcoords);
    memset(m, 0, sizeof *m);
    adv_result r = check_mesh(desc);
    if (r != ADV_OK)
        return r;
    size_t corners = desc->indices ? desc->index_count : desc->vertex_count;
    size_t capacity = ADV_TILE_CLIP_MESH_BOUND(corners / 3);
    m->allocator = t->allocator;
    m->tile_count = t->tile_count;
    m->pieces = adv_calloc(t->allocator, t->tile_count, sizeof *m->pieces);
    float* pos = adv_calloc(t->allocator, capacity, 5 * sizeof(float));
    if (!m->pieces || !pos) {
        adv_logf(ADV_LOG_ERROR, "tiled mesh: out of memory clipping %zu triangles", corners / 3);
        adv_free(t->allocator, pos);
        adv_tiled_mesh_deinit(m);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    for (size_t i = 0; i < t->tile_count && r == ADV_OK; i++)
        r = upload_pieces(m, t, i, desc, pos, pos + 3 * capacity, capacity);
    adv_free(t->allocator, pos);
    if (r != ADV_OK)
        adv_tiled_mesh_deinit(m);
    return r;
}

void adv_tiled_mesh_deinit(adv_tiled_mesh* m)
{
    if (!m)
        return;
    for (size_t i = 0; m->pieces && i < m->tile_count; i++)
        adv_gl_mesh_deinit(&m->pieces[i]);
    adv_free(m->allocator, m->pieces);
    memset(m, 0, sizeof *m);
}

adv_result adv_tiled_texture_draw(const adv_tiled_texture* t, const adv_tiled_mesh* m,
                                  adv_classic* c, const adv_classic_state* state)
{
    ADV_ASSERT(t && m && c && state && m->tile_count == t->tile_count);
    for (int k = 0; k < 4; k++)
        ADV_ASSERT(state->texgen[k] == ADV_TEXGEN_OFF);
    adv_classic_state s = *state;
    s.texture_target = ADV_TEXTURE_2D;
    for (size_t i = 0; i < t->tile_count; i++) {
        if (m->pieces[i].vao == 0)
            continue;
        /* One pass per tile: its texture, and its scale and translate on the texture matrix. */
        s.texture = t->tiles[i].id;
        adv_texture_tile_matrix(&t->grid, (uint32_t)(i % t->grid.columns),
                                (uint32_t)(i / t->grid.columns), (float*)s.texture_matrix);
        adv_result r = adv_classic_draw(c, &s, &m->pieces[i]);
        if (r != ADV_OK)
            return r;
    }
    return ADV_OK;
}
