/* projtex: projective textures (course 5.13). A room (floor, two walls) with a box, a ball and
 * a torus, and a projector in it (the small dark box), in four panels:
 *   top left      a slide projected onto the room: the objects stop its light (the
 *                 projector's depth map), so they cast its shadow on the wall;
 *   top right     a spotlight: the same projector with a spot pattern for its slide (a disc
 *                 with a soft edge and a cos^e falloff) and distance attenuation (8.1.3);
 *   bottom left   no depth map: the slide leaks through the objects onto the wall behind
 *                 them, where it appears a second time;
 *   bottom right  back projection not suppressed: the slide, mirrored, also lands on the
 *                 floor and wall behind the projector (the top left's clip plane removes it).
 * The technique is advgl/projector_gl.h (geometry: advgl/projector.h); the demo places the
 * room and the projector and draws a slide. */
#include <advgl/demo.h>
#include <advgl/projector_gl.h>
#include <advgl/solids.h>
#include <advgl/text.h>
#include <advgl/texture.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

enum { P_FOVY, P_INTENSITY, P_MAP_SIZE, P_CUTOFF, P_EXPONENT, P_COUNT };

static const adv_param params[P_COUNT] = {
    [P_FOVY] = { "fovy", "the projector's vertical field of view (degrees)", ADV_PARAM_FLOAT,
                 36.0f, 10.0f, 100.0f, 2.0f, NULL },
    [P_INTENSITY] = { "intensity", "the projector's brightness", ADV_PARAM_FLOAT, 1.0f, 0.0f,
                      3.0f, 0.1f, NULL },
    [P_MAP_SIZE] = { "map_size", "texels per side of the projector's depth map", ADV_PARAM_INT,
                     1024, 64, 2048, 64, NULL },
    [P_CUTOFF] = { "cutoff", "the spotlight's cone half angle (degrees)", ADV_PARAM_FLOAT, 18.0f,
                   2.0f, 40.0f, 1.0f, NULL },
    [P_EXPONENT] = { "exponent", "the spotlight's falloff cos^e from its axis", ADV_PARAM_FLOAT,
                     8.0f, 0.0f, 128.0f, 1.0f, NULL },
};

enum { SLIDE_W = 160, SLIDE_H = 120, SPOT = 128 };
enum { FLOOR, BACK_WALL, SIDE_WALL, BOX, BALL, RING, LAMP, OBJECTS };

static const float background[4] = { 0.08f, 0.08f, 0.1f, 1 };
static const float lamp_position[3] = { 1.2f, 0.5f, 0.3f };
static const float lamp_target[3] = { -0.6f, 1.6f, -3.0f };

static struct state {
    adv_classic classic;
    adv_mesh slab, ball, ring;
    adv_scene_gl scene;
    adv_projector_gl pg;
    adv_texture slide, spot;
    float spot_cutoff, spot_exponent, spot_fovy; /* what the spot texture was made for */
    int map_size;
    adv_text text;
    bool receivers[OBJECTS]; /* all but the projector's own box */
} s;

/* The slide, in GL's texel order (row 0 is t = 0, the bottom): colour bars under a white
 * grid, with a big "F" (it shows which way the picture is turned) and a ring. */
static adv_result make_slide(void)
{
    adv_image img;
    adv_result r = adv_image_init(&img, SLIDE_W, SLIDE_H, 3, ADV_PIXEL_U8, NULL);
    if (r != ADV_OK)
        return r;
    static const float bars[6][3] = { { 0.95f, 0.25f, 0.2f }, { 0.95f, 0.75f, 0.15f },
                                      { 0.3f, 0.85f, 0.3f },  { 0.2f, 0.75f, 0.9f },
                                      { 0.35f, 0.35f, 0.95f }, { 0.85f, 0.35f, 0.85f } };
    for (uint32_t y = 0; y < SLIDE_H; y++) {
        for (uint32_t x = 0; x < SLIDE_W; x++) {
            const float* c = bars[x * 6 / SLIDE_W];
            float v[3] = { c[0], c[1], c[2] };
            bool grid = x % 20 < 2 || y % 20 < 2 || x >= SLIDE_W - 2 || y >= SLIDE_H - 2;
            /* the F: a stem and two bars, its top towards t = 1 */
            bool stem = x >= 30 && x < 44 && y >= 20 && y < 100;
            bool top = x >= 30 && x < 80 && y >= 86 && y < 100;
            bool mid = x >= 30 && x < 68 && y >= 56 && y < 68;
            float dx = (float)x - 115.0f, dy = (float)y - 60.0f, d = sqrtf(dx * dx + dy * dy);
            bool ring = d > 22.0f && d < 32.0f;
            for (int k = 0; k < 3; k++) {
                if (grid || stem || top || mid || ring)
                    v[k] = 1.0f;
                adv_image_set(&img, x, y, (uint32_t)k, v[k]);
            }
        }
    }
    r = adv_texture_init(&s.slide, &img,
                         &(adv_texture_desc){ .wrap = GL_CLAMP_TO_EDGE, .label = "projtex slide" });
    adv_image_deinit(&img);
    return r;
}

static void box_model(mat4 m, const float lo[3], const float hi[3])
{
    glm_translate_make(m, (vec3){ (lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2 });
    glm_scale(m, (vec3){ (hi[0] - lo[0]) / 2, (hi[1] - lo[1]) / 2, (hi[2] - lo[2]) / 2 });
}

static adv_result make_scene(void)
{
    mat4 m[OBJECTS];
    box_model(m[FLOOR], (const float[3]){ -3, -0.1f, -3 }, (const float[3]){ 3, 0, 3 });
    box_model(m[BACK_WALL], (const float[3]){ -3, 0, -3.1f }, (const float[3]){ 3, 3.0f, -3 });
    box_model(m[SIDE_WALL], (const float[3]){ -3.1f, 0, -3 }, (const float[3]){ -3, 3.0f, 3 });
    glm_translate_make(m[BOX], (vec3){ 0.75f, 0.3f, -1.5f });
    glm_rotate_y(m[BOX], glm_rad(30.0f), m[BOX]);
    glm_scale_uni(m[BOX], 0.3f);
    glm_translate_make(m[BALL], (vec3){ -0.35f, 0.36f, -1.3f });
    glm_scale_uni(m[BALL], 0.36f);
    glm_translate_make(m[RING], (vec3){ -1.2f, 0.47f, -2.3f });
    glm_rotate_y(m[RING], glm_rad(-20.0f), m[RING]);
    box_model(m[LAMP], (const float[3]){ lamp_position[0] - 0.12f, lamp_position[1] - 0.09f,
                                         lamp_position[2] - 0.05f },
              (const float[3]){ lamp_position[0] + 0.12f, lamp_position[1] + 0.09f,
                                lamp_position[2] + 0.25f });
    adv_scene_object o[OBJECTS] = {
        [FLOOR] = { .mesh = &s.slab, .color = { 0.8f, 0.78f, 0.72f, 1 }, .casts_no_shadow = true },
        [BACK_WALL] = { .mesh = &s.slab, .color = { 0.9f, 0.9f, 0.88f, 1 },
                        .casts_no_shadow = true },
        [SIDE_WALL] = { .mesh = &s.slab, .color = { 0.85f, 0.86f, 0.9f, 1 },
                        .casts_no_shadow = true },
        [BOX] = { .mesh = &s.slab, .color = { 0.85f, 0.55f, 0.35f, 1 } },
        [BALL] = { .mesh = &s.ball, .color = { 0.6f, 0.75f, 0.9f, 1 }, .specular = { 0.4f, 0.4f, 0.4f },
                   .shininess = 40 },
        [RING] = { .mesh = &s.ring, .color = { 0.55f, 0.85f, 0.55f, 1 } },
        [LAMP] = { .mesh = &s.slab, .color = { 0.15f, 0.15f, 0.17f, 1 }, .casts_no_shadow = true },
    };
    for (int i = 0; i < OBJECTS; i++) {
        o[i].model = (const float*)m[i];
        s.receivers[i] = i != LAMP;
    }
    return adv_scene_gl_init(&s.scene, o, OBJECTS);
}

static adv_result init(adv_demo_ctx* ctx)
{
    adv_result r = adv_classic_init(&s.classic);
    if (r == ADV_OK)
        r = adv_solid_box(&s.slab, NULL);
    if (r == ADV_OK)
        r = adv_solid_sphere(&s.ball, 64, 32, NULL);
    if (r == ADV_OK)
        r = adv_solid_torus(&s.ring, 0.35f, 0.12f, 64, 24, NULL);
    if (r == ADV_OK)
        r = make_scene();
    s.map_size = adv_demo_param_int(ctx, P_MAP_SIZE);
    if (r == ADV_OK)
        r = adv_projector_gl_init(&s.pg, &(adv_projector_gl_desc){ .map_size = s.map_size });
    if (r == ADV_OK)
        r = make_slide();
    if (r == ADV_OK)
        r = adv_text_init(&s.text);
    return r;
}

static adv_result make_projector(adv_projector* p, float fovy, float aspect)
{
    adv_projector_desc d = { .position = { lamp_position[0], lamp_position[1], lamp_position[2] },
                             .target = { lamp_target[0], lamp_target[1], lamp_target[2] },
                             .fovy = fovy,
                             .aspect = aspect,
                             .znear = 0.1f,
                             .zfar = 20.0f };
    return adv_projector_init(p, &d);
}

/* The spot pattern texture for the cutoff and exponent (made again when they change). */
static adv_result fit_spot(const adv_demo_ctx* ctx, const adv_projector* p, float fovy)
{
    float cutoff = adv_demo_param_float(ctx, P_CUTOFF), e = adv_demo_param_float(ctx, P_EXPONENT);
    if (s.spot.id && cutoff == s.spot_cutoff && e == s.spot_exponent && fovy == s.spot_fovy)
        return ADV_OK;
    float* texels = malloc(sizeof(float) * SPOT * SPOT);
    if (!texels)
        return ADV_ERR_OUT_OF_MEMORY;
    adv_result r = adv_projector_spot_pattern(
        texels, SPOT, p, &(adv_spot_pattern_desc){ .cutoff = cutoff, .exponent = e });
    if (r == ADV_OK) {
        adv_image img = { .width = SPOT, .height = SPOT, .channels = 1, .type = ADV_PIXEL_F32,
                          .stride = SPOT * sizeof(float), .pixels = texels };
        adv_texture_deinit(&s.spot);
        r = adv_texture_init(&s.spot, &img, &(adv_texture_desc){ .label = "projtex spot" });
    }
    free(texels);
    s.spot_cutoff = cutoff, s.spot_exponent = e, s.spot_fovy = fovy;
    return r;
}

typedef enum panel_kind { SLIDE, SPOTLIGHT, LEAK, BACK } panel_kind;

static const char* const labels[] = {
    [SLIDE] = "slide projector\nobjects block it",
    [SPOTLIGHT] = "spotlight:\na disc for a slide",
    [LEAK] = "no depth map:\nlight leaks through",
    [BACK] = "back projection\nnot suppressed",
};

static adv_result draw_panel(adv_demo_ctx* ctx, panel_kind kind)
{
    adv_panel panel = adv_demo_panel(ctx, kind % 2, kind / 2, 2, 2, 4);
    glClearColor(background[0], background[1], background[2], background[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    adv_scene_view view;
    glm_mat4_copy(ctx->view, view.view);
    glm_perspective(glm_rad(ctx->demo->camera.fovy), panel.aspect, 0.2f, 40.0f, view.proj);
    float fovy = adv_demo_param_float(ctx, P_FOVY);
    adv_projector p;
    bool spot = kind == SPOTLIGHT;
    adv_result r = make_projector(&p, spot ? 70.0f : fovy,
                                  spot ? 1.0f : (float)SLIDE_W / (float)SLIDE_H);
    if (r == ADV_OK && spot)
        r = fit_spot(ctx, &p, 70.0f);
    /* the room in a dim fill light, with its depth */
    adv_scene_light fill;
    adv_scene_light_default(&fill, (const float[4]){ 0.4f, 1.0f, 0.7f, 0 });
    for (int k = 0; k < 3; k++)
        fill.color[k] = 0.25f, fill.ambient[k] = 0.12f;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    if (r == ADV_OK)
        r = adv_scene_gl_draw(&s.scene, &s.classic, &(adv_scene_pass){ .view = &view,
                                                                       .lights = &fill,
                                                                       .light_count = 1 });
    glDisable(GL_DEPTH_TEST);
    /* the projector's light, added */
    float k = adv_demo_param_float(ctx, P_INTENSITY);
    adv_projector_pass pass = { .projector = &p,
                                .slide = spot ? s.spot.id : s.slide.id,
                                .color = { k, k, k },
                                .leak = kind == LEAK,
                                .back_projection = kind == BACK,
                                .select = s.receivers };
    if (spot) {
        pass.color[0] = 1.6f * k, pass.color[1] = 1.35f * k, pass.color[2] = 0.9f * k;
        pass.attenuation[0] = 0.4f, pass.attenuation[1] = 0.1f, pass.attenuation[2] = 0.06f;
    }
    if (r == ADV_OK)
        r = adv_projector_gl_draw(&s.pg, &s.classic, &s.scene, &view, &pass);
    if (r == ADV_OK)
        r = adv_text_draw(&s.text, 4, 4, labels[kind], NULL);
    return r;
}

static void frame(adv_demo_ctx* ctx)
{
    adv_result r = ADV_OK;
    int size = adv_demo_param_int(ctx, P_MAP_SIZE);
    if (size != s.map_size) {
        r = adv_shadow_map_set_desc(&s.pg.depth, &(adv_shadow_map_desc){ .size = size });
        s.map_size = size;
    }
    for (int k = 0; k < 4 && r == ADV_OK; k++)
        r = draw_panel(ctx, (panel_kind)k);
    adv_demo_panels_end(ctx);
    if (r != ADV_OK)
        adv_logf(ADV_LOG_ERROR, "projtex: %s", adv_result_string(r));
}

static void cleanup(adv_demo_ctx* ctx)
{
    (void)ctx;
    adv_text_deinit(&s.text);
    adv_texture_deinit(&s.spot);
    adv_texture_deinit(&s.slide);
    adv_projector_gl_deinit(&s.pg);
    adv_scene_gl_deinit(&s.scene);
    adv_mesh_deinit(&s.ring);
    adv_mesh_deinit(&s.ball);
    adv_mesh_deinit(&s.slab);
    adv_classic_deinit(&s.classic);
    s = (struct state){ 0 };
}

const adv_demo adv_demo_projtex = {
    .name = "projtex",
    .section = "5.13",
    .title = "Projective Textures",
    .summary = "A slide projected into a room through a projector's matrix chain: objects "
               "block it (its depth map), a spotlight is the same projector with a disc for "
               "its slide; without the depth map the light leaks through, without the clip "
               "plane it projects backwards too.",
    .params = params,
    .param_count = P_COUNT,
    .camera = { .fovy = 50.0f,
                .near_plane = 0.2f,
                .far_plane = 40.0f,
                .orbit = { .yaw = 32.0f,
                           .pitch = 26.0f,
                           .distance = 7.0f,
                           .target = { -0.3f, 0.9f, -0.2f } } },
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
};
