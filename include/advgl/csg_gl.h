/*
 * advgl/csg_gl.h -- stencil CSG on GL 3.3 core (course 3.6, Wiegand/Goldfeather).
 *
 * Layer: advgl_gl.
 *
 * The renderer takes closed meshes (world space) and a list of partial products
 * (advgl/csg.h) and draws the CSG solid into an offscreen result: lit colour, depth and,
 * when asked, the primitive seen at each pixel. Every partial product's target layer is drawn
 * into a scratch depth-stencil buffer and classified against each trimming primitive by
 * stencil parity (counted behind the target, with depth clamping, so a near plane that cuts a
 * primitive or an eye inside one does not flip the parity); where it survives it is drawn
 * again, lit, into the result, whose depth test unites the partial products. adv_csg_shade
 * then copies the picture and its depth into the bound framebuffer, so ordinary geometry can
 * be drawn after it.
 *
 * A clip plane with a cap (course 3.5 for CSG results) is one more CSG term: intersect the
 * expression with adv_solid_halfspace (advgl/solids.h); the cap is that primitive's plane face,
 * trimmed like every other surface, so concave and shelled results get correct caps.
 *
 * Sources: src/gl/csg_gl.c (entry points and the frame), csg_gl_passes.c (the GL passes),
 * csg_gl_resources.c (buffers, programs, shapes); the culling geometry is advgl/csg.h's.
 *
 * State contract of every function here (the creating context current for all of them):
 *   Requires: for adv_csg_draw and adv_csg_shade, the bound framebuffer and viewport
 *             described there; nothing else (each pass sets counter-clockwise fronts, the
 *             full depth range and its own rasterisation).
 *   Changes, for the duration of the call, and restores: the draw and read framebuffer
 *             bindings, the viewport, the scissor test and box, the current program, the
 *             VAO and GL_ARRAY_BUFFER bindings, the active texture unit and the GL_TEXTURE_2D
 *             and sampler bindings of units 0 and 1 (0 to 2 for adv_csg_render and
 *             adv_csg_draw), GL_DEPTH_TEST, the depth function and
 *             write mask, GL_DEPTH_CLAMP, GL_STENCIL_TEST and both faces' stencil functions,
 *             operations and write masks, GL_CULL_FACE and the culled face, the polygon
 *             mode, GL_POLYGON_OFFSET_FILL and its factor and units, GL_BLEND,
 *             GL_COLOR_LOGIC_OP, the colour mask (of every draw buffer), the front face,
 *             the depth range, GL_RASTERIZER_DISCARD and the coverage state,
 *             GL_CLIP_DISTANCE0-7, GL_PRIMITIVE_RESTART and its index, the pixel-pack state
 *             (readbacks: alignment, row length, skips, GL_PIXEL_PACK_BUFFER) and the
 *             pixel-unpack state (making the buffers). The passes set each of these as they
 *             need it, so none of the caller's values leaks into the picture.
 *   Leaves: the contents of the bound framebuffer as each function says (only adv_csg_draw
 *           and adv_csg_shade write into it); everything else as it was, including the clear
 *           colour, depth and stencil values, the blend equations and factors, the texture
 *           units above those and the other texture targets of the units named. GL_FRAMEBUFFER_SRGB and
 *           the multisample coverage state apply, as set, to what adv_csg_draw and
 *           adv_csg_shade write. tests/gl/test_csg.c (test_state_contract) holds every
 *           function to this from a state unlike GL's defaults.
 */
#ifndef ADVGL_CSG_GL_H
#define ADVGL_CSG_GL_H

#include <advgl/csg.h>
#include <advgl/gl.h>
#include <advgl/image.h>
#include <advgl/mesh.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct adv_csg_renderer adv_csg_renderer;

/* One primitive: a closed, outward-facing mesh in world space. */
typedef struct adv_csg_shape {
    const adv_mesh* mesh;
    float color[4];
} adv_csg_shape;

/* How a product is drawn. Goldfeather: each partial's target classified by stencil parity
 * against the other terms (every product; the only way for concave primitives, an eye or
 * near/far plane inside a primitive's box, faces lying on one plane, > 255 terms).
 * SCS, sequenced convex subtraction (Stewart, Leach and John 2002/2003): the product's depth
 * by depth tests alone (farthest front face of the intersected terms, then each subtracted
 * term pushes the depth to its back face in a sequence from their screen overlap graph,
 * clipped by counting the intersected back faces); the passes that move the depth keep the
 * surface's lit colour and id beside it, and one pass writes them into the output (into a
 * multisampled framebuffer, each term is drawn again where it made that depth, which keeps
 * its edges' coverage); only for products whose primitives are all exactly convex. AUTO
 * picks per product by a cost model (docs/csg.md); a forced method applies where it can. */
typedef enum adv_csg_method {
    ADV_CSG_METHOD_AUTO = 0,
    ADV_CSG_METHOD_GOLDFEATHER,
    ADV_CSG_METHOD_SCS
} adv_csg_method;

/* Which method one product took and why (adv_csg_stats.choices). */
typedef struct adv_csg_choice {
    uint32_t product;      /* the 1-based product index of its partials */
    adv_csg_method method; /* GOLDFEATHER or SCS */
    const char* why;       /* a static phrase: "cost", "forced", "concave primitive", ... */
    float cost_goldfeather, cost_scs; /* the model's estimates, in full-screen passes (0:
                                         not estimated) */
} adv_csg_choice;

typedef struct adv_csg_view {
    float view[16], proj[16]; /* column-major */
    int width, height;        /* result size in pixels */
    float light[4];           /* world-space light position (w = 0: direction) */
    float background[4];
    bool ids; /* also keep per-pixel primitive ids for adv_csg_read_ids */
    adv_csg_method method; /* per product; default AUTO */
    /* Per product (0-based: a partial's product - 1), a method that overrides `method` where
     * it is not AUTO; NULL (default): none. For pictures drawn in parts (tiles), whose AUTO
     * choices would differ part by part: take each product's method from one adv_csg_stats
     * of the whole view. */
    const adv_csg_method* product_methods;
    size_t product_method_count;
} adv_csg_view;

/* What one adv_csg_render did (for --timing and the benchmark's notes). */
typedef struct adv_csg_stats {
    size_t partials;     /* partial products drawn (after screen-bounds culling) */
    size_t layers;       /* target layers classified */
    size_t trim_draws;   /* trimming primitive draws */
    size_t merges;       /* merge passes into the result */
    size_t batches;      /* scratch-buffer rounds */
    size_t extra_layers; /* layers found beyond the declared convexity */
    size_t scs_products; /* products drawn by sequenced convex subtraction */
    size_t scs_draws;    /* their depth draws (front, subtraction sequence, back count) */
    const adv_csg_choice* choices; /* per product with partials, in product order; owned by
                                      the renderer, valid until its next call */
    size_t choice_count;
} adv_csg_stats;

typedef struct adv_csg_renderer_desc {
    const adv_allocator* allocator; /* every host allocation of the renderer: the object, its
                                       shape tables and convex planes, the per-frame arrays,
                                       the readback scratch and the images adv_csg_read_ids
                                       and adv_csg_read_depth make (adv_image_deinit frees
                                       them through it). Must outlive them. NULL: malloc */
} adv_csg_renderer_desc;

/* A renderer without shapes into *out (NULL on failure). desc may be NULL (defaults).
 * ADV_ERR_OUT_OF_MEMORY, or adv_program_init's error (ADV_ERR_SHADER, logged). */
adv_result adv_csg_renderer_create(adv_csg_renderer** out, const adv_csg_renderer_desc* desc);
/* Frees everything, GL objects included; r may be NULL. */
void adv_csg_renderer_destroy(adv_csg_renderer* r);

/* Upload the primitives (copied to GL buffers; the meshes may be freed afterwards).
 * ADV_ERR_INVALID_ARGUMENT for an empty or non-triangle mesh, naming its index. */
adv_result adv_csg_renderer_set_shapes(adv_csg_renderer* r, const adv_csg_shape* shapes,
                                       size_t count);
/* The same from parallel arrays, as advgl/scene_csg.h's adv_scene_csg holds them. */
adv_result adv_csg_renderer_set_meshes(adv_csg_renderer* r, const adv_mesh* const* meshes,
                                       const float (*colors)[4], size_t count);

/* Compute the CSG solid of `partials` (indices into the shapes) for the view into the
 * renderer's result buffers (made, or remade at another size, here); the bound framebuffer
 * is not touched. */
adv_result adv_csg_render(adv_csg_renderer* r, const adv_csg_partials* partials,
                          const adv_csg_view* v, adv_csg_stats* stats);

/* Draw the CSG solid of `partials` straight into the bound framebuffer at its viewport (whose
 * size must be v->width x v->height): lit colour and depth, depth-tested against what the
 * framebuffer already holds (so it composes with other geometry; clear it first for a
 * picture of the solid alone). It needs a depth buffer and an 8-bit stencil buffer, whose
 * contents are lost in the solid's screen area; ADV_ERR_INVALID_ARGUMENT without. The
 * fastest way to a picture: no result buffer, no copy. v->ids and v->background are not
 * used; adv_csg_shade and the readbacks then have nothing to give. The depth of a product
 * drawn by SCS's one output pass is the renderer's 24-bit scratch depth, whatever the
 * framebuffer's depth format. */
adv_result adv_csg_draw(adv_csg_renderer* r, const adv_csg_partials* partials,
                        const adv_csg_view* v, adv_csg_stats* stats);

/* Copy the result (lit with per-primitive colours and the view's light; the view's
 * background where nothing is, depth 1 there) with its depth into the bound framebuffer at
 * its viewport's origin; the viewport must be v->width x v->height. A blit when the
 * framebuffer has a depth24-stencil8 single-sampled attachment, else a full-screen pass
 * (reading R on texture units 0 and 1, whose bindings are restored). The framebuffer's
 * stencil is untouched. */
void adv_csg_shade(adv_csg_renderer* r);

/* The result as one-channel F32 images, top row first. ids (only after a render with
 * view.ids, else ADV_ERR_INVALID_ARGUMENT): the 1-based primitive index
 * seen at each pixel divided by 65535 (0: none), so adv_png_write with bit_depth 16 stores
 * the index exactly; read it back with lroundf(v * 65535). depth: window depth (1: none). */
adv_result adv_csg_read_ids(adv_csg_renderer* r, adv_image* out);
adv_result adv_csg_read_depth(adv_csg_renderer* r, adv_image* out);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_CSG_GL_H */
