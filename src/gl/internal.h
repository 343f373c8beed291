/* advgl_gl internals shared by the files of src/gl. Never installed. */
#ifndef ADVGL_GL_INTERNAL_H
#define ADVGL_GL_INTERNAL_H

#include <advgl/gl.h>

/* Rewrite a GLSL info log for a file: Mesa's "0:LINE(COL): error: ..." becomes
 * "NAME:LINE:COL: error: ...", NVIDIA's "0(LINE) : error ..." becomes "NAME:LINE: error ...",
 * and "ERROR: 0:LINE: ..." becomes "NAME:LINE: error: ...", each followed by the quoted
 * source line LINE of source (when it exists). Other lines are kept. Returns a malloc'd
 * string, NULL when out of memory. */
char* adv__glsl_rewrite_log(const char* name, const char* source, const char* log);

/* True when the current context has KHR_debug (GL 4.3 or the extension). */
bool adv__gl_has_khr_debug(void);

/* The GL state library passes change (bindings, viewport, scissor, per-fragment tests and
 * masks, blending, culling, polygon offset, depth clamp), saved before a pass and restored
 * after it. Saving leaves texture unit 0 active until the restore. */
typedef struct adv__gl_state {
    GLint draw_fbo, read_fbo, viewport[4], scissor_box[4], program, vao, active_texture, texture, sampler;
    GLint blend_src_rgb, blend_dst_rgb, blend_src_alpha, blend_dst_alpha;
    GLint blend_eq_rgb, blend_eq_alpha, polygon_mode[2], depth_func, cull_face_mode;
    GLint stencil_writemask, stencil_func, stencil_ref, stencil_value_mask;
    GLint stencil_fail, stencil_zfail, stencil_zpass;
    GLfloat offset_factor, offset_units;
    GLboolean color_mask[4], depth_mask;
    GLboolean blend, depth_test, stencil_test, cull_face, logic_op, scissor_test, depth_clamp,
        polygon_offset_fill;
} adv__gl_state;

/* A w x h GL_TEXTURE_2D level 0 without data, CLAMP_TO_EDGE, with `filter` for min and mag.
 * Leaves it bound to GL_TEXTURE_2D of the active unit. */
GLuint adv__gl_texture_2d(GLenum internal, GLenum format, GLenum type, GLint filter, int w, int h);

/* Internal format, upload format and type of an adv_image's pixels, and the swizzle that
 * reads grey as GL 1.x luminance (r = g = b; grey + alpha: a = the second channel). */
typedef struct adv__gl_upload_format {
    GLint internal;
    GLenum format, type;
    GLint swizzle[4];
} adv__gl_upload_format;
adv__gl_upload_format adv__gl_image_format(const adv_image* img);

/* The pixel-unpack state an upload reads: GL_UNPACK_* and the unpack buffer binding. */
typedef struct adv__gl_unpack {
    GLint alignment, row_length, skip_pixels, skip_rows, buffer;
    GLboolean swap_bytes;
} adv__gl_unpack;
/* Save the current unpack state into *saved, then set `with`; NULL sets tightly packed rows
 * from client memory (alignment 1, no row length, skips or swapping, no unpack buffer). Undo
 * with adv__gl_unpack_set(saved). */
void adv__gl_unpack_begin(adv__gl_unpack* saved, const adv__gl_unpack* with);
void adv__gl_unpack_set(const adv__gl_unpack* u);

/* GL_TEXTURE_BINDING_* of a texture target (1D, 2D, 3D, cube map; anything else: 2D's). */
GLenum adv__gl_texture_binding(GLenum target);

/* Bits of the bound draw framebuffer's depth (stencil false) or stencil attachment; 0 when
 * it has none. Works for framebuffer objects and the default framebuffer. */
int adv__gl_draw_attachment_bits(bool stencil);

void adv__gl_state_save(adv__gl_state* s);
void adv__gl_state_restore(const adv__gl_state* s);
void adv__gl_set_enabled(GLenum cap, GLboolean on);

#endif /* ADVGL_GL_INTERNAL_H */
