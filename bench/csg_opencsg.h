/*
 * bench/csg_opencsg.h -- OpenCSG 1.5 (the library behind OpenSCAD's preview) as bench_csg's
 * peer for advgl's stencil CSG: a C interface over its C++ API (bench/csg_opencsg.cpp).
 *
 * The peer owns its OpenGL context: EGL on Mesa's surfaceless platform, a COMPATIBILITY
 * profile (OpenCSG draws with legacy state: glPushAttrib, texgen, fixed-function transform),
 * with GLEW initialised in it, since OpenCSG calls every extension function through GLEW's
 * pointers. (glewInit's last step, GLX, fails without an X display; by then the GL part,
 * which is all OpenCSG uses, is loaded.) It draws into its own FBO of the size given at
 * create (RGBA8 + DEPTH24_STENCIL8); OpenCSG's scratch buffer is an FBO too
 * (OffscreenSetting FrameBufferObject), so no window or pbuffer is needed.
 *
 * A frame is drawn the way OpenSCAD's OpenCSGRenderer draws its preview: clear; then for each
 * product, OpenCSG::render(its terms) writes the product's nearest depth into the depth
 * buffer (its merge pass tests GL_LESS against what is there, so products union by the depth
 * test), and the product's primitives are drawn again with glDepthFunc(GL_EQUAL) to colour
 * it: intersected terms' front faces, subtracted terms' back faces. Colour is either lit
 * (fixed-function light 0, two-sided, the primitive's colour) or flat, each primitive in a
 * colour encoding its 1-based index, for the id image.
 *
 * The peer's context is made current by create; every other call requires it current
 * (ocsg_peer_make_current after using another context). Only one peer may exist at a time
 * (OpenCSG's resources are process-wide). Destroy the peer before any other EGL context on
 * the same display when the other context initialised that display first (the peer then
 * leaves the display to it); if the peer initialised it, the peer terminates it.
 */
#ifndef ADVGL_BENCH_CSG_OPENCSG_H
#define ADVGL_BENCH_CSG_OPENCSG_H

#include <advgl/core.h>
#include <advgl/csg.h>
#include <advgl/image.h>
#include <advgl/mesh.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ocsg_peer ocsg_peer;

/* OpenCSG::Algorithm, same values. */
typedef enum ocsg_algorithm {
    OCSG_AUTOMATIC = 0, /* Goldfeather when a primitive is concave, else SCS */
    OCSG_GOLDFEATHER,
    OCSG_SCS, /* convex primitives only: wrong for a concave one */
    OCSG_ALGORITHM_COUNT
} ocsg_algorithm;

/* OpenCSG::DepthComplexityAlgorithm, same values. */
typedef enum ocsg_depth_complexity {
    OCSG_NO_DEPTH_COMPLEXITY = 0,
    OCSG_OCCLUSION_QUERY,
    OCSG_DEPTH_COMPLEXITY_SAMPLING,
    OCSG_DEPTH_COMPLEXITY_COUNT
} ocsg_depth_complexity;

/* "Automatic", "Goldfeather", "SCS"; "NoDCS", "OQ", "DCS". */
const char* ocsg_algorithm_name(ocsg_algorithm a);
const char* ocsg_depth_complexity_name(ocsg_depth_complexity d);

typedef enum ocsg_shading {
    OCSG_SHADE_LIT = 0, /* light 0, two-sided, per-primitive colour (the timed frame) */
    OCSG_SHADE_IDS      /* flat colour = 1-based primitive index (24 bits in RGB) */
} ocsg_shading;

/* One primitive: a closed, outward-facing world-space mesh (any polygons: fanned into
 * triangles; normals used when present, for the lit frame). */
typedef struct ocsg_primitive {
    const adv_mesh* mesh;
    uint32_t convexity; /* >= 1: most front faces along a ray (OpenCSG's Goldfeather uses it) */
    float color[4];
    adv_box3 bounds; /* world-space bounds, projected to NDC for OpenCSG each frame */
} ocsg_primitive;

typedef struct ocsg_frame_desc {
    float view[16], proj[16]; /* column-major, loaded as GL_MODELVIEW and GL_PROJECTION */
    float light[4];           /* world-space light position (w = 0: direction) */
    float background[4];
    ocsg_algorithm algorithm;
    ocsg_depth_complexity depth_complexity;
    ocsg_shading shading;
} ocsg_frame_desc;

/* A compatibility context with a width x height FBO, made current. ADV_ERR_NO_CONTEXT (logged
 * with the EGL error) when Mesa's surfaceless EGL or a compatibility context is missing,
 * ADV_ERR_UNSUPPORTED when GLEW or OpenCSG's extensions (FBOs) are, ADV_ERR_GL for an
 * incomplete FBO. */
adv_result ocsg_peer_create(int width, int height, ocsg_peer** out);
void ocsg_peer_destroy(ocsg_peer* p); /* NULL allowed; makes no context current */
void ocsg_peer_make_current(ocsg_peer* p);
/* GL_VERSION and GL_RENDERER of the peer's context, e.g. "4.5 (Compatibility Profile) Mesa". */
const char* ocsg_peer_gl_string(const ocsg_peer* p, int which /* 0 version, 1 renderer */);

/* Upload the primitives to vertex buffers (positions, normals; the meshes may be freed
 * afterwards). ADV_ERR_INVALID_ARGUMENT for a mesh without faces, naming its index; drops the
 * products. */
adv_result ocsg_peer_set_primitives(ocsg_peer* p, const ocsg_primitive* prims, size_t count);

/* The products to draw (terms index the primitives): one OpenCSG::render call each, a plain
 * term as Intersection, a complemented one as Subtraction. ADV_ERR_INVALID_ARGUMENT when a
 * term names a primitive that was not set. */
adv_result ocsg_peer_set_products(ocsg_peer* p, const adv_csg_sop* sop);

/* Draw one frame into the peer's FBO (see the top of this file) and glFinish. ADV_ERR_GL
 * (logged) when GL reported an error. Leaves the peer's FBO bound. */
adv_result ocsg_peer_render(ocsg_peer* p, const ocsg_frame_desc* desc);

/* The last frame read back, top row first, in adv_csg_read_ids / adv_csg_read_depth's
 * formats (advgl/csg_gl.h): ids one-channel F32, 1-based primitive index / 65535 (0:
 * none; meaningful after an OCSG_SHADE_IDS frame); depth one-channel F32 window depth (1:
 * none); colour RGBA8. *out is initialised here. */
adv_result ocsg_peer_read_ids(ocsg_peer* p, adv_image* out);
adv_result ocsg_peer_read_depth(ocsg_peer* p, adv_image* out);
adv_result ocsg_peer_read_color(ocsg_peer* p, adv_image* out);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_BENCH_CSG_OPENCSG_H */
