/* advgl_gl: the passes of image warping and dewarping (course 5.15; see advgl/dewarp_gl.h):
 * the warp grid through distortion_gl's grid pass, and the per-pixel mapping. */
#include "internal.h"

#include <advgl/dewarp_gl.h>

#include "advgl_gl_shaders.h"

adv_result adv_dewarp_gl_init(adv_dewarp_gl* d)
{
    ADV_ASSERT(d);
    *d = (adv_dewarp_gl){ 0 };
    adv_result r = adv_distortion_warp_init(&d->warp);
    static const char* const defines[2] = { "#define PRODUCE 0\n", "#define PRODUCE 1\n" };
    static const char* const labels[2] = { "dewarp per pixel (undo)", "dewarp per pixel (produce)" };
    for (int i = 0; i < 2 && r == ADV_OK; i++)
        r = adv_program_init(&d->pixel[i], &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                                .fs = &adv_glsl_dewarp_pixel_frag,
                                                                .defines = defines[i],
                                                                .label = labels[i] });
    if (r != ADV_OK)
        adv_dewarp_gl_deinit(d);
    return r;
}

void adv_dewarp_gl_deinit(adv_dewarp_gl* d)
{
    ADV_ASSERT(d);
    adv_distortion_warp_deinit(&d->warp);
    adv_program_deinit(&d->pixel[0]);
    adv_program_deinit(&d->pixel[1]);
}

void adv_dewarp_draw_grid(const adv_dewarp_gl* d, GLuint source, const adv_gl_mesh* grid)
{
    ADV_ASSERT(d && grid);
    adv_distortion_warp_draw_grid(&d->warp, source, grid);
}

void adv_dewarp_draw_pixels(const adv_dewarp_gl* d, GLuint source, const adv_dewarp_desc* desc)
{
    ADV_ASSERT(d && desc && adv_dewarp_check(desc, "adv_dewarp_draw_pixels") == ADV_OK);
    const adv_lens* L = &desc->lens;
    const adv_pinhole* v = desc->view.fx != 0 ? &desc->view : &L->k;
    double R[9];
    adv_dewarp_view_rotation(desc, R);
    float rot[9]; /* column-major for GL */
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            rot[3 * j + i] = (float)R[3 * i + j];
    const float sw = (float)(desc->source_width ? desc->source_width : desc->width);
    const float sh = (float)(desc->source_height ? desc->source_height : desc->height);

    const adv_program* p = &d->pixel[desc->direction == ADV_DEWARP_PRODUCE];
    adv__gl_state saved;
    adv__textured_pass_begin(&saved, p, source, (const float[4]){ 0, 0, 0, -1 }, false);
    glUniform1i(adv_program_uniform(p, "model"), (GLint)L->model);
    glUniform4f(adv_program_uniform(p, "lens_k"), (float)L->k.fx, (float)L->k.fy, (float)L->k.cx,
                (float)L->k.cy);
    glUniform3f(adv_program_uniform(p, "radial"), (float)L->k1, (float)L->k2, (float)L->k3);
    glUniform3f(adv_program_uniform(p, "rational"), (float)L->k4, (float)L->k5, (float)L->k6);
    glUniform2f(adv_program_uniform(p, "tangential"), (float)L->p1, (float)L->p2);
    glUniform4f(adv_program_uniform(p, "view_k"), (float)v->fx, (float)v->fy, (float)v->cx,
                (float)v->cy);
    glUniformMatrix3fv(adv_program_uniform(p, "rotation"), 1, GL_FALSE, rot);
    glUniform2f(adv_program_uniform(p, "dst_size"), (float)desc->width, (float)desc->height);
    glUniform2f(adv_program_uniform(p, "src_size"), sw, sh);
    glUniform1i(adv_program_uniform(p, "bottom_up"), desc->source_bottom_up);
    adv_fullscreen_draw(&d->warp.triangle); /* the warp pass's own */
    adv__gl_state_restore(&saved);
}
