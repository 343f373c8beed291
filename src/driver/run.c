/* advgl_driver: adv_demo_run, and the headless loop. */
#include "internal.h"

#include <advgl/png.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

enum { MAX_OUTPUT_SIZE = 16384 };

adv_result adv__run_resize(adv__run* run, int w, int h)
{
    adv_target_deinit(&run->target);
    adv_target_deinit(&run->right);
    const adv_target_desc size = { .width = w, .height = h };
    adv_result r = adv_target_init(&run->target, &size);
    bool quad_buffer = run->demo->stereo && adv_context_stereo(run->context);
    if (r == ADV_OK && quad_buffer)
        r = adv_target_init(&run->right, &size);
    run->ctx.width = w;
    run->ctx.height = h;
    run->ctx.fbo = adv_target_draw_fbo(&run->target);
    run->ctx.fbo_right = quad_buffer ? adv_target_draw_fbo(&run->right) : 0;
    return r;
}

bool adv__run_send(adv__run* run, const adv_event* ev)
{
    return run->demo->event ? run->demo->event(&run->ctx, ev) : false;
}

adv_result adv__run_frame(adv__run* run)
{
    while (run->next_event < run->event_count &&
           run->events[run->next_event].frame <= run->frames_drawn)
        adv__run_send(run, &run->events[run->next_event++].event);
    adv__camera_update(&run->ctx, run->demo);
    adv_target_bind(&run->target);
    run->demo->frame(&run->ctx);
    return adv_context_check_errors(run->context, run->demo->name);
}

/* The last frame as an 8-bit picture, opaque: what a demo leaves in the alpha channel
 * (destination alpha used as scratch, a blend chain that subtracted alpha) means nothing to
 * a viewer, and a PNG viewer or browser would show it as holes in the picture. */
static adv_result read_picture(adv__run* run, adv_image* img)
{
    adv_result r = adv_target_read(&run->target, img, ADV_PIXEL_U8);
    if (r != ADV_OK || img->channels != 4)
        return r;
    for (uint32_t y = 0; y < img->height; y++) {
        uint8_t* row = adv_image_row_u8(img, y);
        for (uint32_t x = 0; x < img->width; x++)
            row[4 * x + 3] = 255;
    }
    return ADV_OK;
}

adv_result adv__run_save_png(adv__run* run, const char* path)
{
    adv_image img = { 0 };
    adv_result r = read_picture(run, &img);
    if (r == ADV_OK)
        r = adv_png_write(path, &img, NULL);
    adv_image_deinit(&img);
    return r;
}

/* The last frame, to desc->out_image or desc->out_path when asked. */
static adv_result write_output(adv__run* run, const adv_run_desc* desc)
{
    if (desc->out_image)
        return read_picture(run, desc->out_image);
    if (desc->out_path)
        return adv__run_save_png(run, desc->out_path);
    return ADV_OK;
}

static adv_result run_headless(adv__run* run, const adv_run_desc* desc)
{
    int frames = desc->frames > 0 ? desc->frames : 1;
    run->frame_ms = calloc((size_t)frames, sizeof(double));
    if (!run->frame_ms)
        return ADV_ERR_OUT_OF_MEMORY;
    for (int k = 0; k < frames; k++) {
        run->ctx.frame = (uint64_t)k;
        run->ctx.time = desc->time + k / 60.0;
        double t0 = adv_time_seconds();
        adv__run_frame(run); /* GL errors are counted and reported in stats, not fatal */
        glFinish();
        run->frame_ms[run->frames_timed++] = (adv_time_seconds() - t0) * 1e3;
        run->frames_drawn++;
    }
    return write_output(run, desc);
}

static void fill_stats(adv__run* run, adv_run_stats* stats)
{
    if (!stats)
        return;
    *stats = (adv_run_stats){ .frames = run->frames_drawn };
    if (run->context) {
        stats->gl_errors = adv_context_error_count(run->context);
        stats->platform = adv_context_platform(run->context);
    }
    stats->frame_ms_median = adv_median(run->frame_ms, run->frames_timed);
}

static adv_result check_desc(const adv_run_desc* desc, int* w, int* h)
{
    *w = desc->width ? desc->width : 512;
    *h = desc->height ? desc->height : 512;
    if (*w < 1 || *h < 1 || *w > MAX_OUTPUT_SIZE || *h > MAX_OUTPUT_SIZE) {
        adv_logf(ADV_LOG_ERROR, "%s: output size %dx%d is outside 1x1 to %dx%d", desc->demo->name,
                 *w, *h, MAX_OUTPUT_SIZE, MAX_OUTPUT_SIZE);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    if (desc->frames < 0) {
        adv_logf(ADV_LOG_ERROR, "%s: frame count %d is negative", desc->demo->name, desc->frames);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    return ADV_OK;
}

adv_result adv_demo_run(const adv_run_desc* desc)
{
    ADV_ASSERT(desc && desc->demo && desc->demo->frame);
    ADV_ASSERT(desc->demo->param_count <= ADV_MAX_PARAMS);
    const adv_demo* demo = desc->demo;
    int w, h;
    adv_result r = check_desc(desc, &w, &h);
    if (r != ADV_OK)
        return r;

    ADV_ASSERT(desc->events || desc->event_count == 0);
    adv__run run = { .demo = demo, .events = desc->events, .event_count = desc->event_count };
    if (desc->params)
        memcpy(run.params, desc->params, sizeof(float) * (size_t)demo->param_count);
    else
        adv_demo_params_default(demo, run.params);
    run.ctx = (adv_demo_ctx){ .width = w,
                              .height = h,
                              .time = desc->time,
                              .dt = 1.0 / 60.0,
                              .windowed = desc->window,
                              .demo = demo,
                              .params = run.params,
                              .orbit = adv__orbit_initial(demo) };

    char title[256];
    snprintf(title, sizeof title, "advgl: %s", demo->name);
    /* A window run needs GLFW: trying it alone makes its failure the error the user sees
     * (e.g. "glfwInit: X11: Failed to open display :1"), rather than an EGL context that
     * then has no window. */
    adv_platform platform = desc->platform;
    if (desc->window && platform == ADV_PLATFORM_AUTO)
        platform = ADV_PLATFORM_GLFW;
    r = adv_context_create(&run.context,
                           &(adv_context_desc){ .platform = platform,
                                                .window = desc->window,
                                                .width = w,
                                                .height = h,
                                                .title = title,
                                                .stereo = desc->window && demo->stereo });
    bool initialised = false;
    if (r == ADV_OK) {
        run.ctx.context = run.context;
        r = adv__run_resize(&run, w, h);
    }
    if (r == ADV_OK && demo->init) {
        adv__camera_update(&run.ctx, demo);
        adv_target_bind(&run.target);
        r = demo->init(&run.ctx);
        if (r != ADV_OK)
            adv_logf(ADV_LOG_ERROR, "%s: init failed: %s", demo->name, adv_result_string(r));
    }
    initialised = r == ADV_OK;
    if (initialised && desc->window) {
        run.max_frames = desc->frames > 0 ? (uint32_t)desc->frames : 0;
        r = adv__run_window(&run);
        if (r == ADV_OK)
            r = write_output(&run, desc);
    } else if (initialised) {
        r = run_headless(&run, desc);
    }

    if (initialised && demo->cleanup)
        demo->cleanup(&run.ctx);
    if (run.context)
        adv_context_check_errors(run.context, demo->name);
    fill_stats(&run, desc->stats);
    adv_target_deinit(&run.target);
    adv_target_deinit(&run.right);
    adv_context_destroy(run.context);
    free(run.frame_ms);
    return r;
}
