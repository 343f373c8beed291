/* advgl_io: a scene's CSG expression to partial products (advgl/scene_csg.h). */
#include <advgl/scene_csg.h>
#include <advgl/solids.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The union of every primitive, for scenes without an expression. */
static adv_result union_of_all(adv_csg_tree* t, size_t count)
{
    adv_csg_tree_init(t, NULL);
    uint32_t root = ADV_CSG_NONE;
    for (size_t i = 0; i < count; i++) {
        uint32_t leaf = adv_csg_add_primitive(t, (uint32_t)i);
        root = root == ADV_CSG_NONE ? leaf : adv_csg_add_op(t, ADV_CSG_UNION, root, leaf);
        if (leaf == ADV_CSG_NONE || root == ADV_CSG_NONE)
            return ADV_ERR_OUT_OF_MEMORY;
    }
    t->root = root;
    return ADV_OK;
}

static void mark_used(const adv_csg_tree* t, uint32_t node, bool* used)
{
    if (node == ADV_CSG_NONE)
        return;
    const adv_csg_node* n = &t->nodes[node];
    if (n->op == ADV_CSG_PRIMITIVE) {
        used[n->primitive] = true;
        return;
    }
    mark_used(t, n->left, used);
    mark_used(t, n->right, used);
}

/* Every primitive the expression uses must bound a volume. */
static adv_result check_closed(const adv_scene* s, const adv_csg_tree* t)
{
    bool* used = calloc(s->primitive_count ? s->primitive_count : 1, sizeof *used);
    if (!used)
        return ADV_ERR_OUT_OF_MEMORY;
    mark_used(t, t->root, used);
    adv_result r = ADV_OK;
    for (size_t i = 0; i < s->primitive_count && r == ADV_OK; i++) {
        if (used[i] && !s->primitives[i].closed) {
            adv_logf(
                ADV_LOG_ERROR,
                "%s: primitives[%zu] '%s' is not a closed solid (CSG needs closed, consistently "
                "oriented meshes; try advgl mesh repair)",
                s->path, i, s->primitives[i].name);
            r = ADV_ERR_FORMAT;
        }
    }
    free(used);
    return r;
}

static adv_result alloc_shapes(adv_scene_csg* c, size_t n)
{
    c->shape_count = n;
    c->meshes = calloc(n, sizeof *c->meshes);
    c->colors = calloc(n, sizeof *c->colors);
    c->convexity = calloc(n, sizeof *c->convexity);
    c->bounds = calloc(n, sizeof *c->bounds);
    return c->meshes && c->colors && c->convexity && c->bounds ? ADV_OK : ADV_ERR_OUT_OF_MEMORY;
}

/* Shapes: the scene's primitives, then the clip half-space over the scene's bounds (grown a
 * little so its other faces lie outside every primitive). */
static adv_result fill_shapes(adv_scene_csg* c, const adv_scene* s, const float* clip_plane)
{
    size_t n = s->primitive_count + (clip_plane ? 1 : 0);
    adv_result r = alloc_shapes(c, n);
    if (r != ADV_OK)
        return r;
    float(*colors)[4] = (float(*)[4])c->colors;
    for (size_t i = 0; i < s->primitive_count; i++) {
        const adv_scene_primitive* p = &s->primitives[i];
        c->meshes[i] = &p->mesh;
        memcpy(colors[i], p->color, sizeof colors[i]);
        c->convexity[i] = p->convexity ? p->convexity : adv_mesh_convexity(&p->mesh);
        c->bounds[i] = p->bounds;
    }
    if (!clip_plane)
        return ADV_OK;
    adv_box3 box = s->bounds;
    for (int k = 0; k < 3; k++) {
        float pad = 0.05f * (box.max[k] - box.min[k]) + 1e-3f;
        box.min[k] -= pad;
        box.max[k] += pad;
    }
    r = adv_solid_halfspace(&c->clip_mesh, &box, clip_plane, NULL);
    if (r != ADV_OK)
        return r;
    size_t k = s->primitive_count;
    c->meshes[k] = &c->clip_mesh;
    memcpy(colors[k], c->cap_color, sizeof colors[k]);
    c->convexity[k] = 1;
    adv_mesh_bounds(&c->clip_mesh, c->bounds[k].min, c->bounds[k].max);
    return ADV_OK;
}

static adv_result build_tree(adv_scene_csg* c, const adv_scene* s, const char* expr, bool clip)
{
    adv_result r;
    if (expr) {
        char label[512] = "--csg";
        if (expr == s->csg)
            snprintf(label, sizeof label, "%s: csg", s->path);
        r = adv_csg_parse(&c->tree, expr, adv_scene_names(s), s->primitive_count, label, NULL);
    } else {
        r = union_of_all(&c->tree, s->primitive_count);
    }
    if (r == ADV_OK)
        r = check_closed(s, &c->tree);
    if (r == ADV_OK && clip && c->tree.root != ADV_CSG_NONE) {
        uint32_t leaf = adv_csg_add_primitive(&c->tree, (uint32_t)s->primitive_count);
        uint32_t root = adv_csg_add_op(&c->tree, ADV_CSG_INTERSECT, c->tree.root, leaf);
        if (leaf == ADV_CSG_NONE || root == ADV_CSG_NONE)
            return ADV_ERR_OUT_OF_MEMORY;
        c->tree.root = root;
    }
    return r;
}

adv_result adv_scene_csg_build(adv_scene_csg* out, const adv_scene* s, const char* expr,
                               const float* clip_plane, const float* cap_color)
{
    ADV_ASSERT(out && s);
    *out = (adv_scene_csg){ 0 };
    const float default_cap[4] = { 0.8f, 0.15f, 0.1f, 1.0f };
    memcpy(out->cap_color, cap_color ? cap_color : default_cap, sizeof out->cap_color);
    if (!expr)
        expr = s->csg;
    adv_result r = fill_shapes(out, s, clip_plane);
    if (r == ADV_OK)
        r = build_tree(out, s, expr, clip_plane != NULL);
    if (r == ADV_OK)
        r = adv_csg_normalize(&out->tree, out->bounds);
    if (r == ADV_OK)
        r = adv_csg_sop_from_tree(&out->sop, &out->tree, NULL);
    if (r == ADV_OK)
        r = adv_csg_partials_build(&out->partials, &out->sop, out->convexity, out->bounds, NULL);
    if (r != ADV_OK)
        adv_scene_csg_deinit(out);
    return r;
}

void adv_scene_csg_deinit(adv_scene_csg* c)
{
    if (!c)
        return;
    adv_csg_tree_deinit(&c->tree);
    adv_csg_sop_deinit(&c->sop);
    adv_csg_partials_deinit(&c->partials);
    free((void*)c->meshes);
    free((void*)c->colors);
    free(c->convexity);
    free(c->bounds);
    adv_mesh_deinit(&c->clip_mesh);
    *c = (adv_scene_csg){ 0 };
}
