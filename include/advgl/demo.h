/*
 * advgl/demo.h -- the demo descriptor, the registry, and the driver that runs a demo in a
 * window or headless.
 *
 * Layer: advgl_driver (everything below it).
 *
 * A demo is one file in demos/ defining `const adv_demo adv_demo_<name>` and keeping its
 * state in one `static struct state`. It draws; the technique itself lives in the library.
 * The build generates the registry from the files in demos/, so adding a demo is adding a
 * file.
 *
 * The driver owns the context, an output target (RGBA8 with depth24-stencil8), the orbit
 * camera and the parameter values. Before each frame callback it binds the output target and
 * sets the viewport to the whole of it; a demo that binds other framebuffers rebinds
 * ctx->fbo before it draws its final image. In a window the output is blitted to the screen,
 * so the window and headless renders are the same pixels.
 *
 * Window controls: left drag orbits, right drag or scroll zooms (a demo that takes the
 * pointer, adv_demo.pointer, gets the drags as ADV_EVENT_POINTER events instead), Tab /
 * Shift+Tab selects a parameter (its value shows in the title bar), Up/Down or +/- change it, the keys 1-9 select
 * parameters directly, Space pauses time, R resets camera and parameters, F12 saves a
 * screenshot in the current directory, Esc closes.
 *
 * Time: frame k (0-based) is drawn at time = start_time + k / 60 s in headless runs, at wall
 * clock time in a window (Space pauses it). The last frame is what out_path receives.
 */
#ifndef ADVGL_DEMO_H
#define ADVGL_DEMO_H

#include <advgl/context.h>
#include <advgl/gl.h>
#include <cglm/cglm.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- parameters ------------------------------------------------------------------------- */

typedef enum adv_param_type {
    ADV_PARAM_FLOAT = 0,
    ADV_PARAM_INT,
    ADV_PARAM_BOOL,  /* 0 or 1; "on/off", "true/false", "1/0" on the command line */
    ADV_PARAM_CHOICE /* index into choices; the name on the command line */
} adv_param_type;

typedef struct adv_param {
    const char* key;  /* --param key=value */
    const char* help; /* one line */
    adv_param_type type;
    float def, min, max;        /* default and inclusive range (BOOL and CHOICE: set by the type) */
    float step;                 /* key step in a window; default (max - min) / 20, INT: 1 */
    const char* const* choices; /* CHOICE: NULL-terminated names */
} adv_param;

#define ADV_MAX_PARAMS 32

/* ---- callbacks -------------------------------------------------------------------------- */

typedef struct adv_orbit {
    float yaw, pitch; /* degrees; yaw about +y, pitch up from the xz plane */
    float distance;   /* from the target */
    float target[3];
} adv_orbit;

typedef struct adv_demo adv_demo;

typedef struct adv_demo_ctx {
    int width, height; /* output size in pixels */
    double time;       /* seconds */
    double dt;         /* since the previous frame (1/60 headless) */
    uint64_t frame;    /* 0-based */
    bool windowed;
    const adv_demo* demo; /* the demo being run (the driver sets it); the typed parameter
                             readers below check the declarations against it */
    const float* params;  /* current values, indexed like adv_demo.params; read them with
                             adv_demo_param_float/_int/_bool/_choice */
    GLuint fbo;           /* the output framebuffer, bound with the viewport set */
    GLuint fbo_right;     /* quad-buffered stereo (adv_demo.stereo, in a window whose visual
                             has it): the right eye's output, the same size; the driver shows
                             fbo on GL_BACK_LEFT and this on GL_BACK_RIGHT. 0 otherwise: draw
                             the stereo pair some other way (anaglyph, side by side) */
    adv_orbit orbit;      /* the orbit camera's pose */
    mat4 view;            /* from the orbit: lookAt(target + distance * dir, target, +y) */
    mat4 proj;            /* perspective(fovy, width/height, near, far) of adv_demo.camera */
    adv_context* context;
} adv_demo_ctx;

typedef enum adv_event_type {
    ADV_EVENT_KEY = 1,       /* key pressed that the driver does not use itself */
    ADV_EVENT_PARAM_CHANGED, /* param holds its index; ctx->params has the new value */
    ADV_EVENT_RESIZE,        /* ctx->width/height have the new size */
    ADV_EVENT_POINTER        /* the mouse moved, or a button went down or up, over the window
                                of a demo that takes the pointer (adv_demo.pointer) */
} adv_event_type;

typedef enum adv_pointer_action {
    ADV_POINTER_MOVE = 0, /* the position changed (buttons held or not) */
    ADV_POINTER_PRESS,    /* `button` went down at the position */
    ADV_POINTER_RELEASE   /* `button` went up at the position */
} adv_pointer_action;

/* Mouse buttons, as bits of adv_event.buttons. */
enum { ADV_BUTTON_LEFT = 1, ADV_BUTTON_RIGHT = 2, ADV_BUTTON_MIDDLE = 4 };

typedef struct adv_event {
    adv_event_type type;
    int key;   /* ADV_EVENT_KEY: a printable ASCII character, lower case */
    int param; /* ADV_EVENT_PARAM_CHANGED: index into adv_demo.params */
    /* ADV_EVENT_POINTER: */
    float x, y; /* the position in output pixels, in GL window coordinates: origin at the
                   output's lower-left corner, y up, pixel (i, j) covering [i, i + 1] x
                   [j, j + 1] -- what glViewport, glScissor and advgl/paint.h count in. Not
                   clamped: a drag may leave the output */
    adv_pointer_action action;
    int button;  /* PRESS and RELEASE: the ADV_BUTTON_* that changed; 0 for MOVE */
    int buttons; /* the ADV_BUTTON_* bits held after the event */
} adv_event;

/* An event handed to the demo before frame `frame` (0-based) is drawn: scripted input
 * (adv_run_desc.events) -- a replayed drag, a test of a demo's pointer handling without a
 * display. */
typedef struct adv_run_event {
    uint32_t frame;
    adv_event event;
} adv_run_event;

typedef struct adv_demo_camera {
    float fovy;                  /* degrees, default 40 */
    float near_plane, far_plane; /* default distance / 20 and distance * 20 */
    adv_orbit orbit;             /* initial pose; distance default 4 */
} adv_demo_camera;

struct adv_demo {
    const char* name;    /* command-line name: lower case, digits, '_' */
    const char* section; /* course section, "3.4.1"; "-" for infrastructure demos */
    const char* title;   /* the course section's title */
    const char* summary; /* one line: what the picture shows */
    const adv_param* params;
    int param_count;
    adv_demo_camera camera;
    bool stereo; /* it can draw quad-buffered stereo: in a window the driver asks for
                             a stereo visual and, when granted, sets ctx->fbo_right */
    /* It takes the mouse: in a window, buttons and motion over it come as ADV_EVENT_POINTER
     * events and do not orbit or zoom the camera (the scroll wheel still zooms). */
    bool pointer;
    /* Create GL objects. Called once with the context current and ctx filled for frame 0. */
    adv_result (*init)(adv_demo_ctx* ctx);
    /* Draw one frame into ctx->fbo. */
    void (*frame)(adv_demo_ctx* ctx);
    /* Optional. Return true when the event was used. */
    bool (*event)(adv_demo_ctx* ctx, const adv_event* ev);
    /* Release GL objects; called after a successful init. */
    void (*cleanup)(adv_demo_ctx* ctx);
};

/* ---- registry --------------------------------------------------------------------------- */

/* All demos, sorted by course section then name. The table lives in the demos library
 * (generated from demos/); link advgl_demos to use these two. */
const adv_demo* const* adv_demos(size_t* count);
const adv_demo* adv_demo_find(const char* name);

/* ---- parameters ------------------------------------------------------------------------- */

/* Fill values[0..param_count) with the defaults. */
void adv_demo_params_default(const adv_demo* demo, float* values);

/* Apply "key=value". ADV_ERR_INVALID_ARGUMENT (logged: unknown key with the list of keys,
 * unparsable value, or out of range with the range) on failure; values untouched then. */
adv_result adv_demo_params_set(const adv_demo* demo, float* values, const char* key_value);

/* Write "key=value" for parameter i into buf (CHOICE as its name, BOOL as on/off). */
void adv_demo_param_format(const adv_demo* demo, int i, float value, char* buf, size_t size);

/* The current value of parameter i (an index into adv_demo.params: the demo's P_ enum) of
 * the demo ctx->demo, read as the type it is declared with. Each reader checks that i is a
 * parameter of ctx->demo and that its declared type is the reader's; otherwise (a demo
 * reading an INT as a float, a choice as a bool) it reports the demo, the key and both types
 * and aborts, as ADV_ASSERT does, in every build type. INT and CHOICE values are rounded to
 * the nearest integer; BOOL is value > 0.5. */
float adv_demo_param_float(const adv_demo_ctx* ctx, int i); /* ADV_PARAM_FLOAT */
int adv_demo_param_int(const adv_demo_ctx* ctx, int i);     /* ADV_PARAM_INT */
bool adv_demo_param_bool(const adv_demo_ctx* ctx, int i);   /* ADV_PARAM_BOOL */
int adv_demo_param_choice(const adv_demo_ctx* ctx, int i);  /* ADV_PARAM_CHOICE: index into
                                                                 choices */

/* ---- panels: several views side by side in one output ---------------------------------- */

/* A rectangle of the output in GL window coordinates (x, y: its lower-left pixel, y up), as
 * glViewport takes it, and its aspect ratio for a projection. */
typedef struct adv_panel {
    int x, y, width, height;
    float aspect; /* width / height */
} adv_panel;

/* Cell (col, row) of a cols x rows grid over the output, row 0 at the top, with a gap of
 * `gap` pixels between cells: returns the cell and sets the viewport and scissor box to it
 * (scissor test enabled). A demo that draws into part of a cell (an inset, a centred square)
 * derives that rectangle from the returned one and sets it with adv_demo_panel_set; no
 * glGetIntegerv(GL_VIEWPORT) is needed.
 * Requires: nothing. Leaves: the viewport and scissor box on the cell, GL_SCISSOR_TEST
 * enabled (adv_demo_panels_end gives the whole output back). Nothing else. */
adv_panel adv_demo_panel(const adv_demo_ctx* ctx, int col, int row, int cols, int rows, int gap);
/* Set the viewport and scissor box to *p (scissor test enabled); p->aspect is not used.
 * Requires: nothing. Leaves: as adv_demo_panel. */
void adv_demo_panel_set(const adv_panel* p);
/* Viewport and scissor box back to the whole output, scissor test disabled.
 * Requires: nothing. Leaves: the viewport and scissor box on the output, GL_SCISSOR_TEST
 * disabled. Nothing else. */
void adv_demo_panels_end(const adv_demo_ctx* ctx);

/* ---- the driver ------------------------------------------------------------------------- */

typedef struct adv_run_stats {
    double frame_ms_median; /* CPU+GPU time per frame (glFinish), median over frames */
    uint32_t frames;
    uint32_t gl_errors; /* from adv_context_error_count */
    adv_platform platform;
} adv_run_stats;

typedef struct adv_run_desc {
    const adv_demo* demo;  /* required */
    bool window;           /* open a window (needs a display); default headless */
    int width, height;     /* output size, default 512 x 512 */
    int frames;            /* headless: frames to draw, default 1; window: close after
                                  this many frames, default 0 = when the user closes it */
    double time;           /* headless: time of the first frame, default 0 */
    const float* params;   /* param_count values, or NULL for the defaults */
    adv_platform platform; /* default AUTO */
    const char* out_path;  /* write the last frame as PNG (atomically), alpha set to 1 */
    adv_image* out_image;  /* or receive it here, RGBA8, alpha 1 (deinit it) */
    adv_run_stats* stats;  /* optional */
    /* Optional scripted events, sorted by frame, each handed to the demo's event callback
     * before its frame is drawn (headless or in a window, after the window's own events). */
    const adv_run_event* events;
    size_t event_count;
} adv_run_desc;

/* Run the demo to completion: headless for desc->frames frames, or until the window is
 * closed. Errors: ADV_ERR_INVALID_ARGUMENT (size), context, init and PNG errors. A GL error
 * during the run is not fatal but is counted in stats->gl_errors and logged. */
adv_result adv_demo_run(const adv_run_desc* desc);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_DEMO_H */
