/*
 * advgl/alpha_trim_gl.h -- drawing cut-outs (course section 5.6, "Transparency Mapping and
 * Trimming with Alpha"), one quad or many (billboards, 5.7, advgl/billboard.h) in one
 * instanced draw. The textures come from advgl/alpha_trim.h (the fringe fixes, the tree) and
 * advgl/distance_field.h.
 *
 * Layer: advgl_gl. Requires a current GL 3.3 core context for every function here.
 *
 * Each quad is [0, 1] x [0, 1] at z = 0 of its object space (texture coordinates = x, y),
 * placed by its model matrix (16 floats, column-major; an adv_billboard_matrix). t = 0 is the
 * quad's bottom, and advgl/texture.h puts an image's top row there: flip a picture
 * (adv_image_flip_rows) before uploading it to see it upright. Modes:
 *   ALPHA_TEST (the course's way): fragments whose alpha is below desc.threshold are
 *     discarded, the rest drawn opaque (alpha 1) with depth writes as usual: correct in any
 *     order with the depth test, no sorting, but hard, aliased edges, and blocky ones where
 *     the texture is magnified (its texels show through the bilinear alpha).
 *   BLEND: straight alpha, SRC_ALPHA and ONE_MINUS_SRC_ALPHA (colour; alpha ONE,
 *     ONE_MINUS_SRC_ALPHA): smooth edges, but order-dependent -- draw back to front after the
 *     opaque scene (adv_billboard_sort) -- and, with a texture whose transparent texels are
 *     black, dark fringes: filtering mixes their colour in (advgl/alpha_trim.h).
 *   PREMULTIPLIED: the texture holds colour times alpha (adv_alpha_premultiply); ONE and
 *     ONE_MINUS_SRC_ALPHA: the fringe-free blend.
 *   ALPHA_TO_COVERAGE: GL_SAMPLE_ALPHA_TO_COVERAGE, the multisampling feature of course
 *     section 7.3 that advgl/antialias_gl.h's adv_aa_cutout_draw applies to one quad (gl.
 *     alpha_trim holds the two to the same pixels): into a multisampled target (adv_target
 *     with samples = 4) the alpha becomes that share of the pixel's samples, so edges are
 *     antialiased with the depth test intact and no sort; single-sampled it is a threshold.
 * desc.distance_field: the texture's alpha is a signed distance field (advgl/distance_field.h,
 * 1/2 on the edge); it is remapped to a = clamp((a - 1/2) / fwidth(a) + 1/2, 0, 1), a ramp
 * about one screen pixel wide centred on the field's 1/2 crossing: magnified many times the
 * edge stays where the shape's edge is, sharp (alpha test) or one pixel soft (blending,
 * coverage). Its colour is used straight (dilate it, adv_alpha_dilate); PREMULTIPLIED then
 * multiplies colour by the remapped alpha in the shader.
 *
 * Sources: the course, sections 5.6 and 5.7; C. Green, "Improved Alpha-Tested Magnification for
 * Vector Textures and Special Effects", SIGGRAPH 2007; OpenGL 3.3 specification 4.1.3.
 */
#ifndef ADVGL_ALPHA_TRIM_GL_H
#define ADVGL_ALPHA_TRIM_GL_H

#include <advgl/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum adv_trim_mode {
    ADV_TRIM_ALPHA_TEST = 0, /* default: discard alpha < threshold */
    ADV_TRIM_BLEND,          /* straight alpha: SRC_ALPHA, ONE_MINUS_SRC_ALPHA */
    ADV_TRIM_PREMULTIPLIED,  /* premultiplied: ONE, ONE_MINUS_SRC_ALPHA */
    ADV_TRIM_ALPHA_TO_COVERAGE,
    ADV_TRIM_MODE_COUNT
} adv_trim_mode;

/* Readable, not to be written: */
typedef struct adv_alpha_trim {
    adv_program program; /* alpha_trim.vert + alpha_trim.frag */
    GLint uniforms[5];
    GLuint vao, instances; /* the instances' model matrices (4 vec4 attributes, divisor 1) */
    size_t capacity;       /* matrices the buffer holds */
} adv_alpha_trim;

/* ADV_ERR_SHADER. *t zeroed on failure. Changes, and restores: the VAO and GL_ARRAY_BUFFER
 * bindings. Leaves: nothing. */
adv_result adv_alpha_trim_init(adv_alpha_trim* t);
/* Safe on a zeroed struct and after a failed init; leaves *t zeroed. */
void adv_alpha_trim_deinit(adv_alpha_trim* t);

typedef struct adv_alpha_trim_desc {
    const float* view_proj; /* required: world to clip space, column-major 4 x 4 */
    const float* models;    /* count model matrices, 16 floats each; NULL: one quad, identity */
    size_t count;           /* quads, with models; default (0) 1 */
    GLuint texture;         /* required: a GL_TEXTURE_2D, the cut-out in its alpha; its own
                               filters and wrap modes apply */
    adv_trim_mode mode;     /* default ADV_TRIM_ALPHA_TEST */
    float threshold;        /* ALPHA_TEST: alpha kept at or above it; default (0) 1/2 */
    bool distance_field;    /* the alpha is a distance field (see above) */
} adv_alpha_trim_desc;

/* Draw the quads, in the order given, into the bound draw framebuffer within the current
 * viewport, with the caller's depth test, function and write mask (translucent BLEND and
 * PREMULTIPLIED fragments write depth too: draw them last, back to front).
 * ADV_ERR_INVALID_ARGUMENT (logged) for a mode out of range or a negative threshold;
 * ADV_ERR_OUT_OF_MEMORY (the instance buffer could not grow).
 * Requires: the depth state the caller wants. The colour mask and scissor test apply.
 * Changes, and restores: the program, the VAO and GL_ARRAY_BUFFER bindings, texture unit 0's
 *   GL_TEXTURE_2D binding and sampler (none) and the active unit, blending (BLEND and
 *   PREMULTIPLIED: on, GL_FUNC_ADD, the factors above; otherwise off), the logic op (off),
 *   GL_SAMPLE_ALPHA_TO_COVERAGE (on for ALPHA_TO_COVERAGE, else off), GL_MULTISAMPLE (on),
 *   the rasterisation (filled, no culling, no clip distance, discard or polygon offset).
 * Leaves: the quads in the colour (and depth) buffer; the instance buffer's contents. */
adv_result adv_alpha_trim_draw(adv_alpha_trim* t, const adv_alpha_trim_desc* desc);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_ALPHA_TRIM_GL_H */
