/* billboard: billboards (course 5.7, advgl/billboard.h drawn by advgl/alpha_trim_gl.h). A
 * forest of cut-out trees on a grass plane, each a cylindrical billboard turning about +y
 * towards the eye so that it stays upright however the camera pitches, all of one kind drawn
 * in one instanced draw with alpha to coverage into a 4x multisampled target (depth-correct,
 * no sort); above them clouds as spherical billboards facing the eye, blended premultiplied
 * and drawn back to front (adv_billboard_sort); round the inner grove a picket fence (5.6's
 * other classic cut-out, fixed quads by the alpha test). `trees` picks the trees' kind: spherical ones
 * lean back as the camera rises, screen-aligned ones roll with it. */
#include <advgl/alpha_trim.h>
#include <advgl/alpha_trim_gl.h>
#include <advgl/billboard.h>
#include <advgl/demo.h>
#include <advgl/noise.h>
#include <advgl/text.h>
#include <advgl/texture.h>

#include "zoom_panel.h"

#include <cglm/cglm.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { P_TREES, P_COUNT_TREES, P_SEED, P_COUNT };

static const char* const kinds[] = { "cylindrical", "spherical", "screen", NULL };

static const adv_param params[P_COUNT] = {
    [P_TREES] = { "trees", "the trees' billboard kind", ADV_PARAM_CHOICE, 0, 0, 2, 1, kinds },
    [P_COUNT_TREES] = { "count", "trees in the forest", ADV_PARAM_INT, 180, 1, 1000, 20, NULL },
    [P_SEED] = { "seed", "where the trees stand", ADV_PARAM_INT, 1, 0, 1000, 1, NULL },
};

enum { SPECIES = 4, MAX_TREES = 1000, CLOUDS = 12, TREE = 256, FOREST_RADIUS = 15 };
/* a fence round the inner grove: FENCE_PANELS panels of one cut-out image each, on a ring
 * the trees keep clear of */
enum { FENCE_PANELS = 56 };
static const float fence_radius = 9.0f, fence_height = 0.8f;

static const float sky[4] = { 0.58f, 0.75f, 0.93f, 1 };

static struct state {
    adv_alpha_trim trim;
    adv_texture tree[SPECIES], cloud, grass, fence;
    adv_text text;
    adv_target msaa;
    float centers[MAX_TREES][3], sizes[MAX_TREES];
    int count, seed; /* the forest made */
    float* models;   /* scratch for one species' matrices */
    float cloud_centers[CLOUDS][3];
} s;

static uint32_t next(uint32_t* r)
{
    *r = *r * 1664525u + 1013904223u;
    return *r >> 8;
}
static float uniform(uint32_t* r) { return (float)next(r) / 16777216.0f; }

/* Upright on the quad: advgl/texture.h puts the image's top row at t = 0, the quad's bottom. */
static adv_result upload(adv_texture* t, adv_image* img)
{
    adv_image_flip_rows(img);
    return adv_texture_init(t, img, &(adv_texture_desc){ .wrap = GL_CLAMP_TO_EDGE, .mipmaps = true });
}

/* A puff of cloud: fBm thresholded softly inside a flattened disc, lit from above,
 * premultiplied. */
static adv_result make_cloud(adv_image* img)
{
    enum { C = 128 };
    adv_result r = adv_image_init(img, C, C, 4, ADV_PIXEL_U8, NULL);
    for (int y = 0; r == ADV_OK && y < C; y++)
        for (int x = 0; x < C; x++) {
            double u = (x + 0.5) / C * 2 - 1, v = 1 - (y + 0.5) / C * 2;
            double rr = sqrt(u * u + (v * 1.6) * (v * 1.6));
            double n = adv_fbm2(u * 3.0, v * 3.0, &(adv_fbm_desc){ .octaves = 4, .seed = 7 });
            double a = fmin(fmax((0.75 - rr + 0.45 * n) * 4.0, 0.0), 1.0);
            double shade = 0.78 + 0.22 * fmin(fmax(v + 0.5, 0.0), 1.0);
            uint8_t* p = adv_image_row_u8(img, (uint32_t)y) + 4 * x;
            p[0] = p[1] = (uint8_t)lround(255 * shade * a), p[2] = (uint8_t)lround(255 * fmin(shade + 0.04, 1.0) * a);
            p[3] = (uint8_t)lround(255 * a);
        }
    return r;
}

static adv_result make_grass(adv_image* img)
{
    enum { G = 128 };
    adv_result r = adv_image_init(img, G, G, 4, ADV_PIXEL_U8, NULL);
    for (int y = 0; r == ADV_OK && y < G; y++)
        for (int x = 0; x < G; x++) {
            double n = adv_fbm2(x / 12.0, y / 12.0, &(adv_fbm_desc){ .octaves = 4, .seed = 2 });
            double fine = adv_gradient_noise2(x / 1.5, y / 1.5);
            double g = 0.8 + 0.35 * n + 0.1 * fine;
            uint8_t* p = adv_image_row_u8(img, (uint32_t)y) + 4 * x;
            p[0] = (uint8_t)lround(fmin(255 * 0.30 * g, 255)), p[1] = (uint8_t)lround(fmin(255 * 0.50 * g, 255));
            p[2] = (uint8_t)lround(fmin(255 * 0.16 * g, 255)), p[3] = 255;
        }
    return r;
}

static adv_result init(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_result r = adv_alpha_trim_init(&s.trim);
    for (int i = 0; r == ADV_OK && i < SPECIES; i++) {
        adv_image img;
        r = adv_cutout_tree(&img, TREE, &(adv_cutout_tree_desc){ .seed = (uint32_t)i });
        if (r == ADV_OK)
            r = adv_alpha_dilate(&img, NULL); /* mipmaps average the edge's own colour */
        if (r == ADV_OK)
            r = upload(&s.tree[i], &img);
        adv_image_deinit(&img);
    }
    adv_image img = { 0 };
    if (r == ADV_OK)
        r = make_cloud(&img);
    if (r == ADV_OK)
        r = upload(&s.cloud, &img);
    adv_image_deinit(&img);
    if (r == ADV_OK)
        r = make_grass(&img);
    if (r == ADV_OK)
        r = upload(&s.grass, &img);
    adv_image_deinit(&img);
    if (r == ADV_OK)
        r = adv_cutout_fence(&img, 256, 128, &(adv_cutout_fence_desc){ .pickets = 6 });
    if (r == ADV_OK)
        r = adv_alpha_dilate(&img, NULL);
    if (r == ADV_OK)
        r = upload(&s.fence, &img);
    adv_image_deinit(&img);
    if (r == ADV_OK)
        r = adv_text_init(&s.text);
    s.models = calloc(16 * MAX_TREES, sizeof(float));
    if (r == ADV_OK && !s.models)
        r = ADV_ERR_OUT_OF_MEMORY;
    uint32_t seed = 99;
    for (int i = 0; i < CLOUDS; i++) {
        float a = 6.2831853f * ((float)i + 0.4f * uniform(&seed)) / CLOUDS, d = 8 + 10 * uniform(&seed);
        s.cloud_centers[i][0] = d * cosf(a), s.cloud_centers[i][1] = 6.5f + 2.5f * uniform(&seed);
        s.cloud_centers[i][2] = d * sinf(a);
    }
    s.count = -1;
    return r;
}

/* Trees scattered over the disc, none closer than 0.9 to another, in the middle's clearing or
 * on the fence. */
static void plant(int count, int seed)
{
    uint32_t r = (uint32_t)seed * 2654435761u + 1u;
    int n = 0;
    for (int tries = 0; n < count && tries < 20 * count; tries++) { /* darts; a full disc stops */
        float x = (uniform(&r) * 2 - 1) * FOREST_RADIUS, z = (uniform(&r) * 2 - 1) * FOREST_RADIUS;
        float d = sqrtf(x * x + z * z);
        if (d > FOREST_RADIUS || d < 2.0f || fabsf(d - fence_radius) < 0.6f)
            continue;
        bool free_spot = true;
        for (int j = 0; j < n && free_spot; j++)
            free_spot = (s.centers[j][0] - x) * (s.centers[j][0] - x) +
                            (s.centers[j][2] - z) * (s.centers[j][2] - z) > 0.81f;
        if (!free_spot)
            continue;
        s.centers[n][0] = x, s.centers[n][1] = 0, s.centers[n][2] = z;
        s.sizes[n] = 1.8f + 1.6f * uniform(&r);
        n++;
    }
    s.count = n, s.seed = seed;
}

/* The ground: the unit quad laid on y = 0, 2 (FOREST_RADIUS + 5) across, normal +y. */
static void ground_model(float m[16])
{
    const float r = FOREST_RADIUS + 5;
    const float g[16] = { 2 * r, 0, 0, 0, 0, 0, -2 * r, 0, 0, 1, 0, 0, -r, 0, r, 1 };
    memcpy(m, g, sizeof g);
}

/* Fence panel i: the unit quad stood on the chord from angle i to angle i + 1 of the ring,
 * fence_height tall (a fixed cut-out, not a billboard: it keeps its place and facing). */
static void fence_model(float m[16], int i)
{
    float a0 = 6.2831853f * (float)i / FENCE_PANELS, a1 = 6.2831853f * (float)(i + 1) / FENCE_PANELS;
    float x0 = fence_radius * cosf(a0), z0 = fence_radius * sinf(a0);
    float x1 = fence_radius * cosf(a1), z1 = fence_radius * sinf(a1);
    const float f[16] = { x1 - x0, 0, z1 - z0, 0, 0, fence_height, 0, 0, 0, 0, 1, 0, x0, 0, z0, 1 };
    memcpy(m, f, sizeof f);
}

static void frame(adv_demo_ctx* ctx)
{
    int count = adv_demo_param_int(ctx, P_COUNT_TREES), seed = adv_demo_param_int(ctx, P_SEED);
    if (count != s.count || seed != s.seed)
        plant(count, seed);
    adv_panel whole = { 0, 0, ctx->width, ctx->height, (float)ctx->width / (float)ctx->height };
    adv_result r = zoom_panel_fit(&s.msaa, &whole, 4);
    if (r != ADV_OK) {
        adv_logf(ADV_LOG_ERROR, "billboard: %s", adv_result_string(r));
        return;
    }
    zoom_panel_clear(&s.msaa, sky);
    mat4 proj, view_proj;
    glm_perspective(glm_rad(ctx->demo->camera.fovy), whole.aspect, 0.3f, 80.0f, proj);
    glm_mat4_mul(proj, ctx->view, view_proj);
    const float* view = (const float*)ctx->view;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    /* the ground, opaque */
    float ground[16];
    ground_model(ground);
    adv_alpha_trim_draw(&s.trim, &(adv_alpha_trim_desc){ .view_proj = &view_proj[0][0],
                                                         .models = ground, .count = 1,
                                                         .texture = s.grass.id });
    /* the fence: cut out by the alpha test, depth-correct like the trees */
    for (int i = 0; i < FENCE_PANELS; i++)
        fence_model(s.models + 16 * i, i);
    adv_alpha_trim_draw(&s.trim, &(adv_alpha_trim_desc){ .view_proj = &view_proj[0][0],
                                                         .models = s.models,
                                                         .count = FENCE_PANELS,
                                                         .texture = s.fence.id,
                                                         .mode = ADV_TRIM_ALPHA_TEST });
    /* the trees: one instanced draw per species, alpha to coverage, in any order */
    static const adv_billboard_kind tree_kinds[3] = { ADV_BILLBOARD_CYLINDRICAL,
                                                      ADV_BILLBOARD_SPHERICAL,
                                                      ADV_BILLBOARD_SCREEN };
    adv_billboard_kind kind = tree_kinds[adv_demo_param_choice(ctx, P_TREES)];
    for (int k = 0; k < SPECIES; k++) {
        size_t n = 0;
        for (int i = k; i < s.count; i += SPECIES, n++)
            adv_billboard_matrix(s.models + 16 * n, view, s.centers[i],
                                 &(adv_billboard_desc){ .kind = kind, .width = 0.9f * s.sizes[i],
                                                        .height = s.sizes[i],
                                                        .pivot = ADV_BILLBOARD_PIVOT_BOTTOM });
        if (n)
            adv_alpha_trim_draw(&s.trim, &(adv_alpha_trim_desc){ .view_proj = &view_proj[0][0],
                                                                 .models = s.models, .count = n,
                                                                 .texture = s.tree[k].id,
                                                                 .mode = ADV_TRIM_ALPHA_TO_COVERAGE });
    }
    /* the clouds: spherical, translucent, back to front, without depth writes */
    uint32_t order[CLOUDS];
    if (adv_billboard_sort(order, &s.cloud_centers[0][0], CLOUDS, view, NULL) == ADV_OK) {
        for (int i = 0; i < CLOUDS; i++)
            adv_billboard_matrix(s.models + 16 * i, view, s.cloud_centers[order[i]],
                                 &(adv_billboard_desc){ .kind = ADV_BILLBOARD_SPHERICAL,
                                                        .width = 6, .height = 3.5f });
        glDepthMask(GL_FALSE);
        adv_alpha_trim_draw(&s.trim, &(adv_alpha_trim_desc){ .view_proj = &view_proj[0][0],
                                                             .models = s.models, .count = CLOUDS,
                                                             .texture = s.cloud.id,
                                                             .mode = ADV_TRIM_PREMULTIPLIED });
        glDepthMask(GL_TRUE);
    }
    glDisable(GL_DEPTH_TEST);
    adv_target_blit(ctx->fbo, &s.msaa);
    glViewport(0, 0, ctx->width, ctx->height);
    char label[96];
    snprintf(label, sizeof label, "%d %s trees, sorted clouds,\nalpha-tested fence", s.count,
             kinds[adv_demo_param_choice(ctx, P_TREES)]);
    adv_text_draw(&s.text, 6, 6, label, NULL);
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_target_deinit(&s.msaa);
    adv_text_deinit(&s.text);
    for (int i = 0; i < SPECIES; i++)
        adv_texture_deinit(&s.tree[i]);
    adv_texture_deinit(&s.cloud);
    adv_texture_deinit(&s.grass);
    adv_texture_deinit(&s.fence);
    adv_alpha_trim_deinit(&s.trim);
    free(s.models);
    memset(&s, 0, sizeof s);
}

const adv_demo adv_demo_billboard = {
    .name = "billboard",
    .section = "5.7",
    .title = "Billboards",
    .summary = "A forest of cut-out trees as cylindrical billboards (one instanced draw per "
               "species, alpha to coverage) and spherical cloud billboards sorted back to front.",
    .params = params,
    .param_count = P_COUNT,
    .camera = { .fovy = 45, .orbit = { .yaw = 20, .pitch = 14, .distance = 19.0f,
                                       .target = { 0, 1.5f, 0 } } },
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
