/* advgl_gl: the course's pipeline noise and GLSL gradient / simplex noise (course 5.20); see
 * advgl/noise_gl.h. */
#include <advgl/noise_gl.h>

#include "advgl_gl_shaders.h"
#include "internal.h"

#include <math.h>
#include <stdlib.h>

enum { MAX_OCTAVES = 16 };

static adv_result make_random(adv_noise_gl* n)
{
    GLint max = adv__gl_int(GL_MAX_TEXTURE_SIZE);
    if ((GLint)n->size > max) {
        adv_logf(ADV_LOG_ERROR, "adv_noise_gl_init: size %u exceeds GL_MAX_TEXTURE_SIZE %d",
                 n->size, (int)max);
        return ADV_ERR_LIMIT;
    }
    size_t count = (size_t)n->size * n->size;
    float* texels = malloc(count * sizeof *texels);
    if (!texels)
        return ADV_ERR_OUT_OF_MEMORY;
    /* texel (i, j) = the lattice value of adv_value_noise2_periodic at (i, j): exactly its
     * value at the lattice point (the hash's top 24 bits / 2^24 is exact in float) */
    for (uint32_t j = 0; j < n->size; j++)
        for (uint32_t i = 0; i < n->size; i++)
            texels[(size_t)j * n->size + i] =
                (float)adv_value_noise2_periodic(i, j, n->size, n->size, n->seed);
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_TEXTURES | ADV__GL_UNITS(1));
    glGenTextures(1, &n->random);
    glBindTexture(GL_TEXTURE_2D, n->random);
    adv__gl_unpack unpack;
    adv__gl_unpack_begin(&unpack, NULL);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, (GLsizei)n->size, (GLsizei)n->size, 0, GL_RED,
                 GL_FLOAT, texels);
    adv__gl_unpack_set(&unpack);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    adv__gl_state_restore(&saved);
    free(texels);
    return ADV_OK;
}

adv_result adv_noise_gl_init(adv_noise_gl* n, const adv_noise_gl_desc* desc)
{
    ADV_ASSERT(n);
    *n = (adv_noise_gl){ 0 };
    n->size = desc && desc->size ? desc->size : 256;
    n->seed = desc ? desc->seed : 0;
    if (n->size < 2 || (n->size & (n->size - 1))) {
        adv_logf(ADV_LOG_ERROR, "adv_noise_gl_init: size %u is not a power of two from 2",
                 n->size);
        *n = (adv_noise_gl){ 0 };
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_result r =
        adv_program_init(&n->eval_program, &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                                .fs = &adv_glsl_noise_eval_frag,
                                                                .label = "adv_noise eval" });
    if (r == ADV_OK)
        r = adv_program_init(&n->lattice_program,
                             &(adv_program_desc){ .vs = &adv_glsl_fullscreen_vert,
                                                  .fs = &adv_glsl_noise_lattice_frag,
                                                  .label = "adv_noise lattice" });
    if (r == ADV_OK)
        r = adv_fullscreen_init(&n->triangle);
    if (r == ADV_OK)
        r = make_random(n);
    if (r != ADV_OK) {
        adv_noise_gl_deinit(n);
        return r;
    }
    const adv_program* e = &n->eval_program;
    n->u_origin = adv_program_uniform(e, "u_origin");
    n->u_viewport = adv_program_uniform(e, "u_viewport");
    n->u_base = adv_program_uniform(e, "u_base");
    n->u_step = adv_program_uniform(e, "u_step");
    n->u_z = adv_program_uniform(e, "u_z");
    n->u_three = adv_program_uniform(e, "u_three");
    n->u_simplex = adv_program_uniform(e, "u_simplex");
    n->u_turbulence = adv_program_uniform(e, "u_turbulence");
    n->u_to_unit = adv_program_uniform(e, "u_to_unit");
    n->u_octaves = adv_program_uniform(e, "u_octaves");
    n->u_amp = adv_program_uniform(e, "u_amp");
    n->u_freq = adv_program_uniform(e, "u_freq");
    n->u_offset = adv_program_uniform(e, "u_offset");
    n->u_whole = adv_program_uniform(e, "u_whole");
    const adv_program* l = &n->lattice_program;
    n->u_l_origin = adv_program_uniform(l, "u_origin");
    n->u_l_viewport = adv_program_uniform(l, "u_viewport");
    n->u_l_cells = adv_program_uniform(l, "u_cells");
    n->u_l_size = adv_program_uniform(l, "u_size");
    n->u_l_shift = adv_program_uniform(l, "u_shift");
    n->u_l_smooth = adv_program_uniform(l, "u_smooth");
    n->u_l_random = adv_program_uniform(l, "u_random");
    return ADV_OK;
}

void adv_noise_gl_deinit(adv_noise_gl* n)
{
    if (!n)
        return;
    if (n->random)
        glDeleteTextures(1, &n->random);
    adv_fullscreen_deinit(&n->triangle);
    adv_program_deinit(&n->lattice_program);
    adv_program_deinit(&n->eval_program);
    *n = (adv_noise_gl){ 0 };
}

/* A pass of its own: no depth, stencil, blending; all colour channels written. */
static void pass_state(void)
{
    adv__gl_pass_raster();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

adv_result adv_noise_gl_lattice(const adv_noise_gl* n, const adv_noise_lattice_desc* desc)
{
    ADV_ASSERT(n && n->lattice_program.id);
    adv_noise_lattice_desc d = desc ? *desc : (adv_noise_lattice_desc){ 0 };
    if (d.cells == 0)
        d.cells = 8;
    if (d.octaves == 0)
        d.octaves = 1;
    if (d.persistence == 0)
        d.persistence = 0.5;
    if (d.octaves < 1 || d.octaves > MAX_OCTAVES || !(d.persistence > 0 && d.persistence <= 4) ||
        !(d.cells > 0)) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_noise_gl_lattice: octaves %d (1..16), persistence %g ((0, 4]) or cells %g "
                 "(> 0) out of range",
                 d.octaves, d.persistence, d.cells);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_result r = adv__gl_check_draw_framebuffer("adv_noise_gl_lattice", false, 0, NULL, NULL);
    if (r != ADV_OK)
        return r;
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_PROGRAM | ADV__GL_VERTEX | ADV__GL_TEXTURES |
                                        ADV__GL_UNITS(1) | ADV__GL_DEPTH | ADV__GL_STENCIL |
                                        ADV__GL_BLEND | ADV__GL_RASTER | ADV__GL_CLEAR);
    pass_state();
    glClearColor(0, 0, 0, 1);
    adv__gl_clear_clip_box(GL_COLOR_BUFFER_BIT);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    glUseProgram(n->lattice_program.id);
    glUniform2i(n->u_l_origin, vp[0], vp[1]);
    glUniform2i(n->u_l_viewport, vp[2], vp[3]);
    glUniform1i(n->u_l_size, (GLint)n->size);
    glUniform1i(n->u_l_smooth, d.smooth);
    glUniform1i(n->u_l_random, 0);
    adv__gl_bind_texture(0, GL_TEXTURE_2D, n->random, 0);
    double norm = 0, amp = 1;
    for (int o = 0; o < d.octaves; o++, amp *= d.persistence)
        norm += amp;
    /* the octaves summed by blending: dst += w_o * src, colour only (alpha stays 1) */
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_CONSTANT_COLOR, GL_ONE, GL_ZERO, GL_ONE);
    amp = 1;
    for (int o = 0; o < d.octaves; o++, amp *= d.persistence) {
        float w = (float)(amp / norm);
        glBlendColor(w, w, w, w);
        glUniform1f(n->u_l_cells, (float)(d.cells * (double)(1u << o)));
        glUniform2f(n->u_l_shift, (float)(17 * o), (float)(29 * o));
        adv_fullscreen_draw(&n->triangle);
    }
    adv__gl_state_restore(&saved);
    return ADV_OK;
}

adv_result adv_noise_gl_eval(const adv_noise_gl* n, const adv_noise_eval_desc* desc)
{
    ADV_ASSERT(n && n->eval_program.id);
    adv_noise_eval_desc d = desc ? *desc : (adv_noise_eval_desc){ 0 };
    if (d.octaves == 0)
        d.octaves = 1;
    if (d.lacunarity == 0)
        d.lacunarity = 2;
    if (d.gain == 0)
        d.gain = 0.5;
    if ((d.type != ADV_NOISE_GRADIENT && d.type != ADV_NOISE_SIMPLEX) || d.octaves < 1 ||
        d.octaves > MAX_OCTAVES || !(d.gain > 0 && d.gain <= 1) || !(d.lacunarity > 0)) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_noise_gl_eval: type %d (gradient or simplex), octaves %d (1..16), gain %g "
                 "((0, 1]) or lacunarity %g (> 0) out of range",
                 (int)d.type, d.octaves, d.gain, d.lacunarity);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    adv_result r = adv__gl_check_draw_framebuffer("adv_noise_gl_eval", false, 0, NULL, NULL);
    if (r != ADV_OK)
        return r;
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    if (d.scale[0] == 0 && d.scale[1] == 0)
        d.scale[0] = d.scale[1] = vp[2] > 0 ? 8.0 / vp[2] : 1;
    float amp[MAX_OCTAVES], freq[MAX_OCTAVES], frac[MAX_OCTAVES][3] = { { 0 } };
    GLint whole[MAX_OCTAVES][3] = { { 0 } };
    bool plain = d.octaves == 1 && !d.turbulence; /* the noise itself, no octave offset */
    double norm = 0, a = 1, f = 1;
    for (int o = 0; o < d.octaves; o++, a *= d.gain, f *= d.lacunarity) {
        amp[o] = (float)a;
        norm += a;
        freq[o] = (float)f;
        for (uint32_t axis = 1; axis <= 3 && !plain; axis++) {
            /* adv_fbm2's octave offset, split into whole and fractional parts (both exact) */
            uint32_t h = adv_noise_hash2(d.seed, (uint32_t)o, axis) >> 8;
            whole[o][axis - 1] = (GLint)(h >> 16);
            frac[o][axis - 1] = (float)(h & 0xffffu) / 65536.0f;
        }
    }
    for (int o = 0; o < d.octaves; o++)
        amp[o] = (float)(amp[o] / norm);
    adv__gl_state saved;
    adv__gl_state_save_only(&saved, ADV__GL_PROGRAM | ADV__GL_VERTEX | ADV__GL_DEPTH |
                                        ADV__GL_STENCIL | ADV__GL_BLEND | ADV__GL_RASTER);
    pass_state();
    glUseProgram(n->eval_program.id);
    glUniform2i(n->u_origin, vp[0], vp[1]);
    glUniform2i(n->u_viewport, vp[2], vp[3]);
    glUniform2f(n->u_base, (float)d.origin[0], (float)d.origin[1]);
    glUniform2f(n->u_step, (float)d.scale[0], (float)d.scale[1]);
    glUniform1f(n->u_z, (float)d.z);
    glUniform1i(n->u_three, d.three);
    glUniform1i(n->u_simplex, d.type == ADV_NOISE_SIMPLEX);
    glUniform1i(n->u_turbulence, d.turbulence);
    glUniform1i(n->u_to_unit, d.to_unit);
    glUniform1i(n->u_octaves, d.octaves);
    glUniform1fv(n->u_amp, d.octaves, amp);
    glUniform1fv(n->u_freq, d.octaves, freq);
    glUniform3fv(n->u_offset, d.octaves, &frac[0][0]);
    glUniform3iv(n->u_whole, d.octaves, &whole[0][0]);
    adv_fullscreen_draw(&n->triangle);
    adv__gl_state_restore(&saved);
    return ADV_OK;
}
