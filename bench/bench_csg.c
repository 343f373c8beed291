/* Stencil CSG (course 3.6): advgl's adv_csg_render against OpenCSG 1.5 (OpenSCAD's preview
 * renderer) with every algorithm and depth-complexity strategy it offers, on the same scenes,
 * camera and size, in one process on the same llvmpipe: advgl in its own 3.3 core context,
 * OpenCSG in a compatibility context (bench/csg_opencsg.h), each made current in turn.
 *
 * For each scene: adv_scene_load; the CSG tree parsed (or the union of all primitives when
 * the scene has none), normalized and pruned with the primitives' bounds, read as a sum of
 * products and built into partial products (convexity: the scene's, else
 * adv_mesh_convexity). A frame is the whole picture: advgl's adv_csg_render + adv_csg_shade
 * into a target; OpenCSG's render + GL_EQUAL shading pass per product (as OpenSCAD draws);
 * both end with glFinish. Time: the median of up to --frames frames after 2 warm-ups (fewer
 * frames, but at least 3, once a renderer has spent --budget seconds), the renderers' frames
 * interleaved round by round so that the shared machine's load drifts hit all alike.
 * Correctness: a first frame's id and depth images against the CPU ray caster of the exact
 * shapes (tests/common/csg_raycast.h: margin 2, depth tolerance 2e-3); a renderer is correct
 * when at least 99.5% of the considered pixels show the right primitive, at the right depth
 * for 99.5% of those. Prints one markdown table row per scene: milliseconds (id match %, and the
 * depth match % when it is short) for advgl and each OpenCSG variant, the fastest
 * correct OpenCSG variant and advgl / that variant (below 1: advgl is faster), then advgl's
 * time for the same primitives without CSG (their union: each drawn once, lit, timed in the
 * same rounds) and the CSG frame's time over it. With
 * --pictures DIR, writes DIR/SCENE.advgl.png and DIR/SCENE.opencsg.png (the fastest correct
 * variant, else Automatic, OpenSCAD's default). Not a test: nothing is asserted about time
 * or correctness; the exit status is 1 only when a scene could not be loaded or a renderer
 * failed with an error (2 for a bad command line).
 *
 * Usage: bench_csg [--size N] [--frames N] [--budget SECONDS] [--pictures DIR] [SCENE.json...]
 * Without scene files: the bench list below, those of them that exist under the source
 * tree's scenes/. LP_NUM_THREADS (llvmpipe's threads) is left as the caller set it. */
#include <advgl/context.h>
#include <advgl/csg.h>
#include <advgl/csg_gl.h>
#include <advgl/png.h>
#include <advgl/scene.h>
#include <advgl/scene_csg.h>

#include "csg_opencsg.h"
#include "csg_raycast.h"

#include <errno.h>
#include <malloc.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#ifndef ADV_BENCH_SCENE_DIR
#define ADV_BENCH_SCENE_DIR "scenes"
#endif

enum {
    WARMUP = 2,
    MIN_FRAMES = 3,
    MAX_FRAMES = 1001,
    MARGIN = 2,
    VARIANTS = OCSG_ALGORITHM_COUNT * OCSG_DEPTH_COMPLEXITY_COUNT
};
#define DEPTH_TOL 2e-3f
#define CORRECT   0.995 /* id match fraction for "correct" */

static const char* const bench_scenes[] = {
    "cube_minus_sphere", "csg_logo", "box_minus_torus", "plate_4x4",    "plate_8x8",
    "plate_16x16",       "sub300",   "touching",        "camera_inside"
};

typedef struct options {
    int size, frames;
    double budget_s;
    const char* pictures;
    char** scenes;
    int scene_count;
} options;

/* A scene ready for both renderers: its CSG pipeline and camera. */
typedef struct csg_case {
    const char* name; /* file stem */
    adv_scene scene;
    adv_scene_csg prepared; /* tree, sum of products, partials, convexity (advgl/scene_csg.h) */
    adv_scene_csg plain;    /* the union of every primitive: the same primitives without CSG */
    float view[16], proj[16];
    bool has_reference;
    adv_image ref_ids, ref_depth;
} csg_case;

/* One renderer's outcome on one scene. */
typedef struct outcome {
    bool failed; /* tried and got an error (neither: not tried, no OpenCSG peer) */
    bool ran;    /* rendered without error */
    bool scored; /* compared with the reference */
    double ms;   /* median frame time */
    csg_raycast_score score;
} outcome;

typedef adv_result (*frame_fn)(void* user);

static void die(const char* what, adv_result r)
{
    fprintf(stderr, "bench_csg: %s: %s\n", what, adv_result_string(r));
    exit(1);
}

static void* xcalloc(size_t n, size_t size)
{
    void* p = calloc(n ? n : 1, size);
    if (!p) {
        fprintf(stderr, "bench_csg: out of memory\n");
        exit(1);
    }
    return p;
}

/* ---- options ------------------------------------------------------------------------- */

static bool parse_int(const char* s, int lo, int hi, int* out)
{
    char* end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (errno || end == s || *end || v < lo || v > hi)
        return false;
    *out = (int)v;
    return true;
}

static void usage_error(const char* msg, const char* arg)
{
    fprintf(stderr,
            "bench_csg: %s '%s'\nusage: bench_csg [--size N] [--frames N] "
            "[--budget SECONDS] [--pictures DIR] [SCENE.json...]\n",
            msg, arg);
    exit(2);
}

static options parse_options(int argc, char** argv)
{
    options o = { .size = 512, .frames = 11, .budget_s = 5.0, .scenes = argv + argc };
    int i = 1;
    for (; i < argc && strncmp(argv[i], "--", 2) == 0; i += 2) {
        const char* opt = argv[i];
        const char* val = i + 1 < argc ? argv[i + 1] : NULL;
        if (!val)
            usage_error("missing value after", opt);
        char* end;
        if (strcmp(opt, "--size") == 0) {
            if (!parse_int(val, 16, 4096, &o.size))
                usage_error("--size wants 16..4096, not", val);
        } else if (strcmp(opt, "--frames") == 0) {
            if (!parse_int(val, 1, MAX_FRAMES, &o.frames))
                usage_error("--frames wants 1..1001, not", val);
        } else if (strcmp(opt, "--budget") == 0) {
            o.budget_s = strtod(val, &end);
            if (end == val || *end || !(o.budget_s >= 0.0))
                usage_error("--budget wants seconds >= 0, not", val);
        } else if (strcmp(opt, "--pictures") == 0) {
            o.pictures = val;
        } else {
            usage_error("unknown option", opt);
        }
    }
    o.scenes = argv + i;
    o.scene_count = argc - i;
    return o;
}

/* ---- scenes -------------------------------------------------------------------------- */

/* Tree -> normal form (pruned by bounds) -> sum of products -> partial products, as advgl csg
 * does it (a scene without an expression: the union of its primitives). */
static adv_result build_csg(csg_case* c)
{
    adv_result r = adv_scene_csg_build(&c->prepared, &c->scene, NULL, NULL, NULL);
    adv_scene all = c->scene; /* shallow: without its expression, the union of everything */
    all.csg = NULL;
    if (r == ADV_OK)
        r = adv_scene_csg_build(&c->plain, &all, NULL, NULL, NULL);
    return r;
}

static void case_deinit(csg_case* c)
{
    adv_image_deinit(&c->ref_ids);
    adv_image_deinit(&c->ref_depth);
    adv_scene_csg_deinit(&c->prepared);
    adv_scene_csg_deinit(&c->plain);
    adv_scene_deinit(&c->scene);
}

/* The file's stem ("scenes/plate_4x4.json" -> "plate_4x4") into buf. */
static const char* file_stem(const char* path, char* buf, size_t size)
{
    const char* base = strrchr(path, '/');
    base = base ? base + 1 : path;
    snprintf(buf, size, "%s", base);
    char* dot = strrchr(buf, '.');
    if (dot && dot != buf)
        *dot = '\0';
    return buf;
}

/* Load, build and ray-cast one scene; false (with a message) when it cannot be benchmarked.
 * The reference is missing (not an error) for scenes the ray caster does not support. */
static bool case_init(csg_case* c, const char* path, const char* name, int size)
{
    memset(c, 0, sizeof *c);
    c->name = name;
    adv_result r = adv_scene_load(&c->scene, path, NULL);
    if (r == ADV_OK)
        r = build_csg(c);
    if (r != ADV_OK) {
        fprintf(stderr, "bench_csg: %s: %s (skipped)\n", path, adv_result_string(r));
        case_deinit(c);
        return false;
    }
    adv_scene_camera_matrices(&c->scene.camera, 1.0f, c->view, c->proj);
    csg_raycast_desc d = { .width = size, .height = size, .view = c->view, .proj = c->proj };
    r = csg_raycast(&c->scene, NULL, &d, &c->ref_ids, &c->ref_depth);
    c->has_reference = r == ADV_OK;
    if (!c->has_reference)
        fprintf(stderr, "bench_csg: %s: no ray-cast reference (%s): correctness not scored\n", name,
                adv_result_string(r));
    return true;
}

/* ---- measuring ----------------------------------------------------------------------- */

/* A renderer under test: advgl, or OpenCSG with one algorithm and strategy. */
typedef struct slot {
    char label[64];
    frame_fn frame; /* one frame, ending with glFinish */
    void* user;
    void (*make_current)(void* ctx);
    void* ctx;
    outcome out;
    double ms[MAX_FRAMES];
    int n;
    double spent_s;
} slot;

static bool slot_wants_frame(const slot* s, const options* o)
{
    return s->out.ran && s->n < o->frames && (s->n < MIN_FRAMES || s->spent_s < o->budget_s);
}

/* Time every slot whose id frame ran, frames interleaved round by round (each slot's context
 * made current in turn, outside the timed interval) so that the shared machine's load
 * drifts hit all alike: WARMUP rounds, then rounds until each slot has o->frames frames or,
 * with at least MIN_FRAMES, has spent o->budget_s. Each slot's time is its median. */
static void time_slots(slot* slots, int count, const options* o)
{
    for (int round = 0;; round++) {
        bool any = false;
        for (int i = 0; i < count; i++) {
            slot* s = &slots[i];
            if (!slot_wants_frame(s, o))
                continue;
            any = true;
            s->make_current(s->ctx);
            double t0 = adv_time_seconds();
            adv_result r = s->frame(s->user);
            double dt = adv_time_seconds() - t0;
            if (r != ADV_OK) {
                fprintf(stderr, "bench_csg: %s: %s\n", s->label, adv_result_string(r));
                s->out.ran = false;
                s->out.failed = true;
            } else if (round >= WARMUP) {
                s->ms[s->n++] = dt * 1e3;
                s->spent_s += dt;
            }
        }
        if (!any)
            break;
    }
    for (int i = 0; i < count; i++)
        if (slots[i].out.ran)
            slots[i].out.ms = adv_median(slots[i].ms, (size_t)slots[i].n);
}

/* Score ids/depth against the case's reference (when it has one); frees them. */
static void score(const csg_case* c, adv_image* ids, adv_image* depth, outcome* out)
{
    if (c->has_reference) {
        csg_raycast_compare(&c->ref_ids, &c->ref_depth, ids, depth, MARGIN, DEPTH_TOL, &out->score);
        out->scored = true;
    }
    adv_image_deinit(ids);
    adv_image_deinit(depth);
}

/* Right primitive at >= 99.5% of the pixels, and at the right depth at >= 99.5% of those. */
static bool correct(const outcome* o)
{
    return o->ran && o->scored && o->score.id_fraction >= CORRECT &&
           o->score.depth_fraction >= CORRECT;
}

static void write_picture(const options* o, const csg_case* c, const char* who,
                          const adv_image* img)
{
    if (!o->pictures)
        return;
    char path[4096];
    snprintf(path, sizeof path, "%s/%s.%s.png", o->pictures, c->name, who);
    adv_result r = adv_png_write(path, img, NULL);
    if (r != ADV_OK)
        fprintf(stderr, "bench_csg: %s: %s\n", path, adv_result_string(r));
}

/* The id frame's outcome: ran (or failed, with a message) and scored. */
static void first_frame_done(slot* s, const csg_case* c, adv_result r, adv_image* ids,
                             adv_image* depth)
{
    s->out.ran = r == ADV_OK;
    s->out.failed = !s->out.ran;
    if (s->out.failed)
        fprintf(stderr, "bench_csg: %s: %s\n", s->label, adv_result_string(r));
    else
        score(c, ids, depth, &s->out);
    adv_image_deinit(ids);
    adv_image_deinit(depth);
}

/* ---- advgl --------------------------------------------------------------------------- */

typedef struct advgl_run {
    /* 16-byte aligned: adv_csg_render reads the matrices through cglm's aligned mat4 (SSE
     * aligned loads), and crashed when this view sat at an offset of 8. */
    _Alignas(16) adv_csg_view view;
    adv_context* ctx;
    adv_csg_renderer* renderer;
    const adv_csg_partials* partials;
    adv_target target;
} advgl_run;

static void advgl_make_current(void* ctx) { adv_context_make_current(ctx); }

static adv_result advgl_frame(void* user)
{
    advgl_run* a = user;
    adv_result r;
    adv_target_bind(&a->target);
    if (a->view.ids) { /* the scored frame: through the result buffers, for ids and depth */
        r = adv_csg_render(a->renderer, a->partials, &a->view, NULL);
        if (r == ADV_OK)
            adv_csg_shade(a->renderer);
    } else { /* a timed frame: straight into the target, as an application draws */
        const float* bg = a->view.background;
        glClearColor(bg[0], bg[1], bg[2], bg[3]);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        r = adv_csg_draw(a->renderer, a->partials, &a->view, NULL);
    }
    glFinish();
    return r;
}

static adv_result advgl_setup(advgl_run* a, const csg_case* c, int size)
{
    const adv_scene* s = &c->scene;
    a->partials = &c->prepared.partials;
    a->view = (adv_csg_view){ .width = size, .height = size };
    memcpy(a->view.view, c->view, sizeof a->view.view);
    memcpy(a->view.proj, c->proj, sizeof a->view.proj);
    memcpy(a->view.light, s->light, sizeof a->view.light);
    memcpy(a->view.background, s->background, sizeof a->view.background);
    adv_result r = adv_csg_renderer_create(&a->renderer, NULL);
    if (r == ADV_OK)
        r = adv_csg_renderer_set_meshes(a->renderer, c->prepared.meshes, c->prepared.colors,
                                        c->prepared.shape_count);
    if (r == ADV_OK)
        r = adv_target_init(&a->target, &(adv_target_desc){ .width = size, .height = size });
    return r;
}

/* Set up advgl on the case and run its id frame into slot s (picture written). */
static void advgl_begin(advgl_run* a, slot* s, const csg_case* c, const options* o)
{
    *s = (slot){
        .frame = advgl_frame, .user = a, .make_current = advgl_make_current, .ctx = a->ctx
    };
    snprintf(s->label, sizeof s->label, "%s: advgl", c->name);
    adv_context_make_current(a->ctx);
    adv_result r = advgl_setup(a, c, o->size);
    a->view.ids = true; /* the scored frame keeps ids; the timed ones draw the picture only */
    if (r == ADV_OK)
        r = advgl_frame(a);
    adv_image ids = { 0 }, depth = { 0 }, color = { 0 };
    if (r == ADV_OK)
        r = adv_csg_read_ids(a->renderer, &ids);
    if (r == ADV_OK)
        r = adv_csg_read_depth(a->renderer, &depth);
    if (r == ADV_OK)
        r = adv_target_read(&a->target, &color, ADV_PIXEL_U8);
    if (r == ADV_OK)
        write_picture(o, c, "advgl", &color);
    a->view.ids = false;
    adv_image_deinit(&color);
    first_frame_done(s, c, r, &ids, &depth);
}

/* The same primitives drawn by advgl without CSG (their union: each one product of one term,
 * drawn once, lit, into the target) into slot s: the floor a CSG frame is compared with. */
static void plain_begin(advgl_run* a, slot* s, const csg_case* c, const options* o)
{
    *s = (slot){
        .frame = advgl_frame, .user = a, .make_current = advgl_make_current, .ctx = a->ctx
    };
    snprintf(s->label, sizeof s->label, "%s: advgl without CSG", c->name);
    adv_context_make_current(a->ctx);
    adv_result r = advgl_setup(a, c, o->size);
    a->partials = &c->plain.partials;
    if (r == ADV_OK)
        r = advgl_frame(a);
    s->out.ran = r == ADV_OK;
    s->out.failed = !s->out.ran;
    if (s->out.failed)
        fprintf(stderr, "bench_csg: %s: %s\n", s->label, adv_result_string(r));
}

/* Check GL errors after the timed frames and free advgl's objects. */
static void advgl_end(advgl_run* a, slot* s)
{
    adv_context_make_current(a->ctx);
    if (s->out.ran && adv_context_check_errors(a->ctx, s->label) != ADV_OK) {
        s->out.ran = false;
        s->out.failed = true;
    }
    adv_target_deinit(&a->target);
    adv_csg_renderer_destroy(a->renderer);
    a->renderer = NULL;
}

/* ---- OpenCSG ------------------------------------------------------------------------- */

typedef struct ocsg_run {
    ocsg_peer* peer;
    ocsg_frame_desc desc;
} ocsg_run;

static void ocsg_make_current(void* peer) { ocsg_peer_make_current(peer); }

static adv_result ocsg_frame(void* user)
{
    ocsg_run* o = user;
    return ocsg_peer_render(o->peer, &o->desc);
}

static adv_result ocsg_setup(ocsg_peer* peer, const csg_case* c)
{
    const adv_scene* s = &c->scene;
    ocsg_primitive* prims = xcalloc(s->primitive_count, sizeof *prims);
    for (size_t i = 0; i < s->primitive_count; i++) {
        prims[i].mesh = &s->primitives[i].mesh;
        prims[i].convexity = c->prepared.convexity[i];
        memcpy(prims[i].color, s->primitives[i].color, sizeof prims[i].color);
        prims[i].bounds = s->primitives[i].bounds;
    }
    adv_result r = ocsg_peer_set_primitives(peer, prims, s->primitive_count);
    if (r == ADV_OK)
        r = ocsg_peer_set_products(peer, &c->prepared.sop);
    free(prims);
    return r;
}

static void variant_of(int v, ocsg_frame_desc* d)
{
    d->algorithm = (ocsg_algorithm)(v / OCSG_DEPTH_COMPLEXITY_COUNT);
    d->depth_complexity = (ocsg_depth_complexity)(v % OCSG_DEPTH_COMPLEXITY_COUNT);
}

/* Variant v's id frame into slot s; the run is left set for lit (timed) frames. */
static void ocsg_variant_begin(ocsg_run* run, int v, slot* s, const csg_case* c, adv_result setup)
{
    *s = (slot){
        .frame = ocsg_frame, .user = run, .make_current = ocsg_make_current, .ctx = run->peer
    };
    variant_of(v, &run->desc);
    snprintf(s->label, sizeof s->label, "%s: OpenCSG %s/%s", c->name,
             ocsg_algorithm_name(run->desc.algorithm),
             ocsg_depth_complexity_name(run->desc.depth_complexity));
    adv_image ids = { 0 }, depth = { 0 };
    run->desc.shading = OCSG_SHADE_IDS;
    adv_result r = setup;
    if (r == ADV_OK)
        r = ocsg_frame(run);
    if (r == ADV_OK)
        r = ocsg_peer_read_ids(run->peer, &ids);
    if (r == ADV_OK)
        r = ocsg_peer_read_depth(run->peer, &depth);
    run->desc.shading = OCSG_SHADE_LIT;
    first_frame_done(s, c, r, &ids, &depth);
}

/* Set up OpenCSG on the case and run every variant's id frame (runs[v] into slots[v]). */
static void ocsg_begin(ocsg_peer* peer, ocsg_run runs[VARIANTS], slot slots[VARIANTS],
                       const csg_case* c)
{
    ocsg_peer_make_current(peer);
    adv_result setup = ocsg_setup(peer, c);
    for (int v = 0; v < VARIANTS; v++) {
        runs[v] = (ocsg_run){ .peer = peer };
        memcpy(runs[v].desc.view, c->view, sizeof runs[v].desc.view);
        memcpy(runs[v].desc.proj, c->proj, sizeof runs[v].desc.proj);
        memcpy(runs[v].desc.light, c->scene.light, sizeof runs[v].desc.light);
        memcpy(runs[v].desc.background, c->scene.background, sizeof runs[v].desc.background);
        ocsg_variant_begin(&runs[v], v, &slots[v], c, setup);
    }
}

/* The fastest correct variant, -1 when none is. */
static int best_variant(const outcome out[VARIANTS])
{
    int best = -1;
    for (int v = 0; v < VARIANTS; v++)
        if (correct(&out[v]) && (best < 0 || out[v].ms < out[best].ms))
            best = v;
    return best;
}

/* The lit picture of run (one more frame) for the docs. */
static void ocsg_picture(ocsg_run* run, const csg_case* c, const options* o)
{
    if (!o->pictures)
        return;
    ocsg_peer_make_current(run->peer);
    adv_image color = { 0 };
    if (ocsg_frame(run) == ADV_OK && ocsg_peer_read_color(run->peer, &color) == ADV_OK)
        write_picture(o, c, "opencsg", &color);
    adv_image_deinit(&color);
}

/* ---- report -------------------------------------------------------------------------- */

static void print_header(void)
{
    printf("| scene | prims | products | advgl ms (id %%)");
    for (int v = 0; v < VARIANTS; v++) {
        ocsg_frame_desc d;
        variant_of(v, &d);
        printf(" | %s/%s", ocsg_algorithm_name(d.algorithm),
               ocsg_depth_complexity_name(d.depth_complexity));
    }
    printf(" | best correct OpenCSG | advgl / best | no CSG ms | advgl / no CSG |\n|---|---|---|---");
    for (int v = 0; v < VARIANTS + 4; v++)
        printf("|---");
    printf("|\n");
}

static void print_cell(const outcome* o)
{
    if (o->failed)
        printf(" | error");
    else if (!o->ran)
        printf(" | -");
    else if (o->scored && o->score.depth_fraction < CORRECT)
        printf(" | %.2f (%.1f, depth %.1f)", o->ms, 100.0 * o->score.id_fraction,
               100.0 * o->score.depth_fraction);
    else if (o->scored)
        printf(" | %.2f (%.1f)", o->ms, 100.0 * o->score.id_fraction);
    else
        printf(" | %.2f (-)", o->ms);
}

static void print_plain(const outcome* adv, const outcome* plain)
{
    if (adv->ran && plain->ran)
        printf(" %.2f | %.2f |\n", plain->ms, adv->ms / plain->ms);
    else
        printf(" - | - |\n");
}

static void print_row(const csg_case* c, const outcome* adv, const outcome ocsg[VARIANTS],
                      const outcome* plain)
{
    printf("| %s | %zu | %zu", c->name, c->scene.primitive_count, c->prepared.sop.product_count);
    print_cell(adv);
    for (int v = 0; v < VARIANTS; v++)
        print_cell(&ocsg[v]);
    int best = best_variant(ocsg);
    if (best < 0) {
        printf(" | none | - |");
    } else {
        ocsg_frame_desc d;
        variant_of(best, &d);
        printf(" | %s/%s | ", ocsg_algorithm_name(d.algorithm),
               ocsg_depth_complexity_name(d.depth_complexity));
        if (adv->ran)
            printf("%.2f |", adv->ms / ocsg[best].ms);
        else
            printf("- |");
    }
    print_plain(adv, plain);
    fflush(stdout);
}

/* Where advgl is wrong, the first mismatching pixels, for whoever fixes it. */
static void print_advgl_mismatches(const csg_case* c, const outcome* adv)
{
    if (!adv->ran || !adv->scored || correct(adv))
        return;
    fprintf(stderr,
            "bench_csg: %s: advgl ids match %.2f%% of %zu pixels, depths %.2f%% of those; "
            "first mismatches:",
            c->name, 100.0 * adv->score.id_fraction, adv->score.considered,
            100.0 * adv->score.depth_fraction);
    for (size_t i = 0; i < adv->score.mismatch_count; i++) {
        const csg_raycast_mismatch* m = &adv->score.mismatches[i];
        fprintf(stderr, " (%u,%u) id %ld want %ld depth %.5f want %.5f", (unsigned)m->x,
                (unsigned)m->y, m->id, m->ref_id, m->depth, m->ref_depth);
    }
    fprintf(stderr, "\n");
}

/* ---- main ---------------------------------------------------------------------------- */

/* False when the scene could not be loaded or a renderer failed on it. */
static bool run_scene(adv_context* ctx, ocsg_peer* peer, const char* path, const options* o)
{
    char name[256];
    csg_case c;
    if (!case_init(&c, path, file_stem(path, name, sizeof name), o->size))
        return false;
    slot slots[2 + VARIANTS]; /* advgl, advgl without CSG, then the OpenCSG variants */
    advgl_run adv = { .ctx = ctx }, plain = { .ctx = ctx };
    ocsg_run runs[VARIANTS];
    advgl_begin(&adv, &slots[0], &c, o);
    plain_begin(&plain, &slots[1], &c, o);
    int count = 2;
    if (peer) {
        ocsg_begin(peer, runs, slots + 2, &c);
        count += VARIANTS;
    }
    time_slots(slots, count, o);
    advgl_end(&adv, &slots[0]);
    advgl_end(&plain, &slots[1]);
    outcome ocsg[VARIANTS] = { { 0 } };
    for (int v = 0; v + 2 < count; v++)
        ocsg[v] = slots[2 + v].out;
    if (peer) {
        int best = best_variant(ocsg);
        ocsg_picture(&runs[best >= 0 ? best : 0], &c, o);
    }
    print_row(&c, &slots[0].out, ocsg, &slots[1].out);
    print_advgl_mismatches(&c, &slots[0].out);
    case_deinit(&c);
    bool ok = true;
    for (int i = 0; i < count; i++)
        ok = ok && !slots[i].out.failed;
    return ok;
}

static bool file_exists(const char* path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

int main(int argc, char** argv)
{
    /* Both renderers share this process: llvmpipe's per-frame allocations come from the heap
     * instead of fresh mappings, whose first-touch page faults dominate on virtual machines. */
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    options o = parse_options(argc, argv);
    if (o.pictures && mkdir(o.pictures, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "bench_csg: cannot create %s: %s\n", o.pictures, strerror(errno));
        return 1;
    }
    adv_context* ctx = NULL;
    adv_result r = adv_context_create(&ctx, &(adv_context_desc){ .no_debug = true });
    if (r != ADV_OK)
        die("advgl context", r);
    ocsg_peer* peer = NULL; /* after advgl's context: advgl owns the EGL display */
    r = ocsg_peer_create(o.size, o.size, &peer);
    if (r != ADV_OK)
        fprintf(stderr, "bench_csg: no OpenCSG peer (%s): advgl alone\n", adv_result_string(r));
    const char* threads = getenv("LP_NUM_THREADS");
    printf("bench_csg: %dx%d, median of up to %d frames (glFinish each) after %d warm-ups, "
           "budget %.1f s; LP_NUM_THREADS=%s\nadvgl: %s; OpenCSG 1.5: %s, %s\n"
           "cells: ms per frame (ids matching the ray caster, %% of pixels off silhouettes); "
           "correct: >= %.1f%% of ids, and of depths (tolerance %g) where the id matches\n\n",
           o.size, o.size, o.frames, WARMUP, o.budget_s, threads ? threads : "(unset)",
           adv_context_gl_string(ctx, 2), peer ? ocsg_peer_gl_string(peer, 0) : "none",
           peer ? ocsg_peer_gl_string(peer, 1) : "-", 100.0 * CORRECT, (double)DEPTH_TOL);
    print_header();
    bool ok = true;
    if (o.scene_count > 0) {
        for (int i = 0; i < o.scene_count; i++)
            ok = run_scene(ctx, peer, o.scenes[i], &o) && ok;
    } else {
        for (size_t i = 0; i < sizeof bench_scenes / sizeof bench_scenes[0]; i++) {
            char path[4096];
            snprintf(path, sizeof path, "%s/%s.json", ADV_BENCH_SCENE_DIR, bench_scenes[i]);
            if (file_exists(path))
                ok = run_scene(ctx, peer, path, &o) && ok;
            else
                fprintf(stderr, "bench_csg: %s not found (skipped)\n", path);
        }
    }
    ocsg_peer_destroy(peer); /* before advgl's context, which terminates the display */
    adv_context_destroy(ctx);
    return ok ? 0 : 1;
}
