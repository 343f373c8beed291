/* advgl_driver internals shared by the headless and window loops. */
#ifndef ADVGL_DRIVER_INTERNAL_H
#define ADVGL_DRIVER_INTERNAL_H

#include <advgl/demo.h>

/* One running demo: its context, output target and callback context. */
typedef struct adv__run {
    const adv_demo* demo;
    adv_context* context;
    adv_target target;
    adv_target right; /* the right eye's output: quad-buffered stereo only */
    adv_demo_ctx ctx;
    float params[ADV_MAX_PARAMS];
    double* frame_ms;      /* per-frame timings (headless) */
    uint32_t frames_timed; /* entries in frame_ms */
    uint32_t frames_drawn;
    uint32_t max_frames; /* window: close after this many frames; 0 = when closed */
} adv__run;

/* The demo's initial camera pose with defaults applied. */
adv_orbit adv__orbit_initial(const adv_demo* demo);
/* Fill ctx->view and ctx->proj from ctx->orbit, ctx->width/height and the demo's camera. */
void adv__camera_update(adv_demo_ctx* ctx, const adv_demo* demo);

/* (Re)create the output target (and the right eye's, with a stereo visual) at w x h. */
adv_result adv__run_resize(adv__run* run, int w, int h);
/* Bind the output, draw one frame; ADV_OK or ADV_ERR_GL when GL errors were counted. */
adv_result adv__run_frame(adv__run* run);

/* The window loop: runs until the window closes. */
adv_result adv__run_window(adv__run* run);

/* Write the output target to path as PNG (atomic). */
adv_result adv__run_save_png(adv__run* run, const char* path);

#endif
