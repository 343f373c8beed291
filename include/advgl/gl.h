/*
 * advgl/gl.h -- GL helpers every technique uses: programs from embedded GLSL, render
 * targets, readback, a full-screen triangle, and mesh upload and draw.
 *
 * Layer: advgl_gl (core, geom, image; libepoxy). Requires a current GL 3.3 core context
 * (advgl/context.h) for every function here.
 *
 * GL state contract. Every header of this layer says, for each entry point:
 *   Requires: the GL state that must be set before the call (nothing when it says none);
 *   Changes, and restores: what the call sets while it runs; the caller gets it back;
 *   Leaves: what stays changed afterwards. Everything not listed is as the caller had it:
 *           bindings of every texture unit and sampler, both stencil faces, clip distances,
 *           pixel-store state, and so on (tests/gl/test_state_contract.c checks each entry
 *           point against its header, with every value set away from GL's default first).
 * Here: every function Requires nothing and Leaves nothing, except as its comment says (the
 * target and readback functions leave a framebuffer bound; the draws need a program).
 *
 * Objects are plain structs in caller storage holding readable GL names; _deinit is safe on
 * a zeroed struct and on one whose _init failed, and leaves it zeroed.
 *
 * Fixed attribute locations, used by every advgl shader:
 *   0 position (vec3), 1 normal (vec3), 2 texcoord (vec2), 3 colour (vec4).
 */
#ifndef ADVGL_GL_H
#define ADVGL_GL_H

#include <advgl/core.h>
#include <advgl/image.h>
#include <epoxy/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

enum {
    ADV_ATTRIB_POSITION = 0,
    ADV_ATTRIB_NORMAL = 1,
    ADV_ATTRIB_TEXCOORD = 2,
    ADV_ATTRIB_COLOR = 3
};

/* ---- programs from embedded GLSL -------------------------------------------------------
 *
 * GLSL files (src/gl/shaders/NAME.vert|.frag|.geom, and NAME.glsl for chunks shared by
 * stages; demos/shaders/...) are embedded at build
 * time; each becomes `const adv_shader_source adv_glsl_<stem>_<ext>` declared in a generated
 * header (advgl_gl_shaders.h, demo_shaders.h). Each file begins with "#version 330 core".
 */
typedef struct adv_shader_source {
    const char* name; /* file name, for messages: "lit.frag" */
    const char* text; /* NUL-terminated GLSL */
} adv_shader_source;

typedef struct adv_program_desc {
    const adv_shader_source* vs; /* required */
    const adv_shader_source* fs; /* required */
    const adv_shader_source* gs; /* optional */
    const char* defines;         /* optional text inserted after the #version line
                                     ("#define LIT 1\n"); line numbers in logs still refer to
                                     the file, through #line */
    const char* label;           /* name for logs and KHR_debug; default "vs.name+fs.name" */
    const adv_shader_source* const* chunks; /* optional: GLSL shared between stages (without
                                     #version), inserted into every stage after the defines,
                                     in order; logs name the chunk and its own line numbers */
    size_t chunk_count;                     /* entries of chunks; 0 without */
} adv_program_desc;

typedef struct adv_program {
    GLuint id;
} adv_program;

/* Compile and link. On a compile error: ADV_ERR_SHADER, and the log gets the info log with
 * every "S:LINE(COL)" (Mesa) rewritten as "NAME:LINE:COL" ("S(LINE) :" of NVIDIA as
 * "NAME:LINE:") and the offending source line quoted. NAME is the text the line came from:
 * the stage's file, a chunk, or "(defines)". (Inserted text k, 1-based -- the chunks, then the
 * defines -- is compiled after "#line k*100000+1 k", so that both its source-string number
 * and its line number name it; Mesa reports some errors with string 0.) On a link error:
 * ADV_ERR_SHADER with the link log and the label. The program gets the label through KHR_debug.
 * Leaves: nothing (the program is not made current); p->id is 0 on failure. */
adv_result adv_program_init(adv_program* p, const adv_program_desc* desc);
void adv_program_deinit(adv_program* p);

/* glGetUniformLocation, logging once per missing name at ADV_LOG_DEBUG. -1 when absent.
 * A query: changes nothing; p need not be the current program. */
GLint adv_program_uniform(const adv_program* p, const char* name);

/* ---- render targets --------------------------------------------------------------------- */

typedef enum adv_color_format {
    ADV_COLOR_RGBA8 = 0, /* default */
    ADV_COLOR_RGBA16F,
    ADV_COLOR_RGBA32F,
    ADV_COLOR_NONE /* depth-only target */
} adv_color_format;

typedef enum adv_depth_format {
    ADV_DEPTH_24_STENCIL_8 = 0, /* default */
    ADV_DEPTH_NONE
} adv_depth_format;

typedef struct adv_target_desc {
    int width, height;      /* required, 1 .. GL_MAX_RENDERBUFFER_SIZE */
    adv_color_format color; /* default RGBA8 */
    adv_depth_format depth; /* default depth24-stencil8 */
    int samples;            /* 0 or 1: single-sampled; 4: 4x MSAA, drawn into multisampled
                                 renderbuffers and resolved by adv_target_resolve */
    bool srgb;              /* default false. true: the colour buffer is GL_SRGB8_ALPHA8 (colour
                                 must be RGBA8): it stores sRGB-encoded R, G, B (alpha linear).
                                 The encoding happens on writes only while GL_FRAMEBUFFER_SRGB
                                 is enabled, which adv_target_bind does for such a target; blending
                                 then works in linear light. adv_target_read returns the stored,
                                 encoded bytes; sampling color_tex decodes them to linear. */
} adv_target_desc;

typedef struct adv_target {
    int width, height, samples;
    adv_color_format color;
    adv_depth_format depth;
    bool srgb;        /* the colour buffer is GL_SRGB8_ALPHA8 (adv_target_desc.srgb) */
    GLuint fbo;       /* single-sampled: colour and depth textures (sampleable) */
    GLuint color_tex; /* GL_TEXTURE_2D, 0 for ADV_COLOR_NONE */
    GLuint depth_tex; /* GL_TEXTURE_2D DEPTH24_STENCIL8, 0 for ADV_DEPTH_NONE */
    GLuint msaa_fbo;  /* multisampled draw framebuffer, 0 when samples <= 1 */
    GLuint msaa_color_rb, msaa_depth_rb;
} adv_target;

/* Create the target. ADV_ERR_INVALID_ARGUMENT for a size beyond the GL limits (the smaller
 * of GL_MAX_RENDERBUFFER_SIZE and GL_MAX_TEXTURE_SIZE), samples beyond GL_MAX_SAMPLES,
 * neither colour nor depth, or srgb with a colour format other than RGBA8; ADV_ERR_GL
 * (status logged by name) when the framebuffer is incomplete. Textures are LINEAR (depth NEAREST), CLAMP_TO_EDGE, without mipmaps.
 * Changes, and restores: the draw and read framebuffer and the renderbuffer bindings, texture
 * unit 0's GL_TEXTURE_2D binding and the active unit, GL_PIXEL_UNPACK_BUFFER (unbound: the
 * textures are made without data). Leaves: nothing (the previous framebuffer stays bound). */
adv_result adv_target_init(adv_target* t, const adv_target_desc* desc);
void adv_target_deinit(adv_target* t);

/* GL_FRAMEBUFFER the draw calls should go to: msaa_fbo when multisampled, else fbo. */
GLuint adv_target_draw_fbo(const adv_target* t);

/* Bind adv_target_draw_fbo as GL_FRAMEBUFFER (draw and read) and set the viewport to the
 * whole target. Leaves: those bindings and the viewport, so set; GL_FRAMEBUFFER_SRGB enabled
 * for an sRGB target (t->srgb: writes are encoded) and disabled for any other (where it has
 * no effect on the target itself, and cannot leak into a later sRGB-capable buffer). */
void adv_target_bind(const adv_target* t);

/* Multisampled targets: blit colour (and depth and stencil when present) into the
 * single-sampled textures. No-op otherwise.
 * Requires: nothing, but per-fragment state (the colour mask, on some drivers) may affect
 * the blit.
 * Changes, and restores: the scissor test, which would clip the blit (off during it).
 * Leaves: t->fbo bound to GL_READ_FRAMEBUFFER and GL_DRAW_FRAMEBUFFER (multisampled only). */
void adv_target_resolve(const adv_target* t);

/* Copy src's colour buffer (resolved first when multisampled) into the colour buffer of
 * framebuffer dst_fbo (its current draw buffer), pixel for pixel from (0, 0), as stored: an
 * sRGB src gives its encoded bytes, not decoded values -- the way to show an sRGB target's
 * picture in an RGBA8 output.
 * Requires: nothing, but as adv_target_resolve, the colour mask may affect it on some drivers.
 * Changes, and restores: the scissor test and GL_FRAMEBUFFER_SRGB, which would clip or
 * convert the copy (off during it).
 * Leaves: dst_fbo bound as GL_FRAMEBUFFER (draw and read). */
void adv_target_blit(GLuint dst_fbo, const adv_target* src);

/* Resolve if needed and read the whole colour buffer into *img (initialised here), an RGBA
 * image of pixel type `type`, top row first: F32 reads GL_FLOAT (float targets exactly, RGBA8
 * as k/255), U8 reads GL_UNSIGNED_BYTE (float targets clamped to 0..1). ADV_ERR_INVALID_ARGUMENT
 * for a target without colour. Changes, and restores: as adv_target_resolve and
 * adv_gl_read_pixels. Leaves: t->fbo bound to GL_READ_FRAMEBUFFER (and, after a resolve,
 * GL_DRAW_FRAMEBUFFER). */
adv_result adv_target_read(const adv_target* t, adv_image* img, adv_pixel_type type);

/* Read a rectangle of the colour buffer of framebuffer fbo (0 = default) into *img
 * (initialised here, RGBA, top row first; zeroed on failure). x, y: its lower-left corner in
 * GL window coordinates (y up). ADV_ERR_GL (status logged)
 * when fbo is incomplete, e.g. the default framebuffer of a headless context.
 * Reads fbo's current read buffer; the caller's GL_CLAMP_READ_COLOR applies to F32 reads.
 * Changes, and restores: the pixel-pack state (every GL_PACK_* parameter and
 * GL_PIXEL_PACK_BUFFER: tight rows into client memory, whatever the caller set).
 * Leaves: fbo bound to GL_READ_FRAMEBUFFER. */
adv_result adv_gl_read_pixels(adv_image* img, GLuint fbo, int x, int y, int width, int height,
                              adv_pixel_type type);

/* ---- full-screen triangle --------------------------------------------------------------
 * One triangle covering the viewport, generated from gl_VertexID (no vertex buffer). Use the
 * vertex shader adv_glsl_fullscreen_vert, which passes `out vec2 uv` (0..1 over the screen).
 */
typedef struct adv_fullscreen {
    GLuint vao;
} adv_fullscreen;

extern const adv_shader_source adv_glsl_fullscreen_vert;

/* Changes, and restores: the VAO binding. */
adv_result adv_fullscreen_init(adv_fullscreen* f);
/* Requires: a program bound. Changes, and restores: the VAO binding. */
void adv_fullscreen_draw(const adv_fullscreen* f);
void adv_fullscreen_deinit(adv_fullscreen* f);

/* ---- meshes ----------------------------------------------------------------------------- */

typedef enum adv_primitive {
    ADV_PRIM_TRIANGLES = 0,
    ADV_PRIM_TRIANGLE_STRIP,
    ADV_PRIM_TRIANGLE_FAN,
    ADV_PRIM_LINES,
    ADV_PRIM_LINE_STRIP,
    ADV_PRIM_LINE_LOOP,
    ADV_PRIM_POINTS
} adv_primitive;

/* Index that ends one strip, fan or loop and starts the next (GL primitive restart). */
#define ADV_PRIMITIVE_RESTART 0xFFFFFFFFu

typedef struct adv_gl_mesh_desc {
    const float* positions;  /* required: 3 floats per vertex */
    const float* normals;    /* optional: 3 per vertex */
    const float* texcoords;  /* optional: 2 per vertex */
    const float* colors;     /* optional: 4 per vertex */
    size_t vertex_count;     /* required, >= 1 */
    const uint32_t* indices; /* optional; may contain ADV_PRIMITIVE_RESTART */
    size_t index_count;
    adv_primitive primitive; /* default triangles */
    const char* label;       /* optional KHR_debug label */
} adv_gl_mesh_desc;

typedef struct adv_gl_mesh {
    GLuint vao, vbo, ibo;
    GLenum mode;
    GLsizei count;       /* indices when ibo != 0, else vertices */
    uint32_t attributes; /* bit i set when attribute location i is present */
} adv_gl_mesh;

/* Upload into one vertex buffer (attributes stored one after another) and, when indices are
 * given, an index buffer. An index >= vertex_count (other than the restart index) is
 * ADV_ERR_INVALID_ARGUMENT, logged with its position. Absent attributes read the GL default
 * (normal 0,0,0; colour 0,0,0,1) -- set them with glVertexAttrib*f if a shader needs them.
 * Changes, and restores: the VAO and GL_ARRAY_BUFFER bindings. */
adv_result adv_gl_mesh_init(adv_gl_mesh* m, const adv_gl_mesh_desc* desc);

/* Draw it. Requires: a program bound. Changes, and restores: the VAO binding and, for an
 * indexed mesh, GL_PRIMITIVE_RESTART and its index (on, ADV_PRIMITIVE_RESTART, for the
 * draw). */
void adv_gl_mesh_draw(const adv_gl_mesh* m);
void adv_gl_mesh_deinit(adv_gl_mesh* m);

/* ---- limits --------------------------------------------------------------------------- */

typedef struct adv_gl_limits {
    int max_texture_size;      /* GL_MAX_TEXTURE_SIZE */
    int max_3d_texture_size;   /* GL_MAX_3D_TEXTURE_SIZE */
    int max_cube_map_size;     /* GL_MAX_CUBE_MAP_TEXTURE_SIZE */
    int max_renderbuffer_size; /* GL_MAX_RENDERBUFFER_SIZE */
    int max_samples;           /* GL_MAX_SAMPLES */
    int stencil_bits;          /* of a depth24-stencil8 framebuffer attachment */
    int depth_bits;            /* likewise */
    int max_clip_distances;    /* GL_MAX_CLIP_DISTANCES */
    float max_anisotropy;      /* GL_MAX_TEXTURE_MAX_ANISOTROPY, 1 without the extension */
    int max_color_attachments; /* GL_MAX_COLOR_ATTACHMENTS */
    int max_texture_units;     /* GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS */
    int max_viewport[2];       /* GL_MAX_VIEWPORT_DIMS */
    float line_width[2];       /* GL_ALIASED_LINE_WIDTH_RANGE */
    float point_size[2];       /* GL_POINT_SIZE_RANGE */
} adv_gl_limits;

/* Query the current context. Changes, and restores: the framebuffer and renderbuffer
 * bindings (a scratch framebuffer and renderbuffer, deleted afterwards, measure the stencil
 * and depth bits). */
void adv_gl_limits_query(adv_gl_limits* out);

/* ---- small utilities -------------------------------------------------------------------- */

/* "GL_INVALID_ENUM" etc. for glGetError codes; "GL_FRAMEBUFFER_INCOMPLETE_..." for
 * glCheckFramebufferStatus values. Never NULL. */
const char* adv_gl_enum_name(GLenum e);

/* Attach a KHR_debug label to a GL object when the extension is present (no-op otherwise,
 * or for a NULL label or name 0). Labels beyond GL_MAX_LABEL_LENGTH are truncated. The object
 * must exist (been bound once). Changes the object's label only. */
void adv_gl_label(GLenum identifier, GLuint name, const char* label);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_GL_H */
