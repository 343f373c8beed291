/*
 * advgl/sphere_map.h -- sphere maps and cube maps: the direction <-> texture coordinate
 * mappings of both, a sphere map built from six cube faces and six faces made from a
 * sphere map (course 5.14 and 9.3.2).
 *
 * Layer: advgl_image (core, libm; no GL). The GL half, which renders the faces of a scene
 * and builds the sphere map on the GPU, is advgl/sphere_map_gl.h.
 *
 * A sphere map is the picture of a mirrored ball seen from infinitely far away along -z
 * (eye space), filling the unit disc of texture space. GL_SPHERE_MAP texgen (OpenGL 1.2
 * section 2.10.4) maps the eye-space reflection vector R (unit) to
 *
 *         m = 2 sqrt(Rx^2 + Ry^2 + (Rz + 1)^2),   s = Rx / m + 1/2,   t = Ry / m + 1/2.
 *
 * Inverse: with (x, y) = (2s - 1, 2t - 1) inside the unit disc, the ball's normal there is
 * n = (x, y, sqrt(1 - x^2 - y^2)), and R is the view ray (0, 0, -1) reflected in it:
 * R = (2 nz x, 2 nz y, 2 nz^2 - 1). (Then m = 4 nz and s = x / 2 + 1/2: the two are exact
 * inverses.) The centre of the disc is R = +z (straight back at the viewer); the circle of
 * radius 1/2 around it (|(x, y)| = 1/sqrt 2) is the plane z = 0; the rim is R = -z.
 *
 * The rim. The single direction R = -z maps to the whole rim circle (m = 0 there), and
 * directions near it crowd into a thin ring: a texel at radius 1 - e of the disc covers a
 * solid angle that grows as 1/sqrt(e). This module's treatment, everywhere:
 *   - adv_sphere_map_coord of R = -z (exactly, after normalising) returns false and gives
 *     (s, t) = (1, 1/2), the rim point on +x; every other direction has a unique (s, t)
 *     strictly inside the disc.
 *   - adv_sphere_map_direction outside the disc (x^2 + y^2 > 1) returns false and gives
 *     -z, the limit of R at every rim point, so a texel centred outside the disc holds the
 *     colour of -z and bilinear lookups near the rim blend towards that colour (not towards
 *     black, as a photographed ball's background would).
 *   - Lookups near the rim are as blurred as the texels there are large; tests compare
 *     sphere-map and cube-map lookups only away from it (their bands are stated there).
 *
 * A cube map stores six square faces; GL selects a face and a texel for a direction r by
 * its major axis (the component of largest magnitude, ma), OpenGL 3.3 section 3.8.7,
 * table 3.21:
 *
 *     face   sc    tc    ma        s = (sc / |ma| + 1) / 2,   t = (tc / |ma| + 1) / 2
 *     +x    -rz   -ry    rx
 *     -x    +rz   -ry    rx
 *     +y    +rx   +rz    ry
 *     -y    +rx   -rz    ry
 *     +z    +rx   -ry    rz
 *     -z    -rx   -ry    rz
 *
 * Ties (|rx| = |ry|, say, exactly on a cube edge) go to x before y before z; GL lets an
 * implementation choose, and the faces agree there when they show one continuous scene.
 * Face images (adv_image) are in GL's texel order: row 0 is t = 0, as adv_texture_init
 * uploads a cube face and glGetTexImage returns one; column 0 is s = 0.
 *
 * Rendering face f from a point: a camera there whose right is the face's +sc axis, whose
 * up is its +tc axis, and which looks along its major axis, with a 90 degree square frustum
 * (adv_cube_face_view, adv_cube_face_projection). Window x then grows with s and window y
 * with t, so a framebuffer with the face attached stores exactly GL's texels.
 *
 * Sphere map images (adv_sphere_map_from_cube) are pictures, top row first, as PNG files
 * and advgl/pattern.h's synthetic sphere map: row y holds t = 1 - (y + 1/2) / size, so the
 * image shows the ball upright. Upload one with adv_image_flip_rows first (as GL's t grows
 * upwards from row 0); adv_target_read of the GL half's sphere map gives the same picture.
 *
 * Sources: OpenGL 1.2.1 specification 2.10.4 (sphere map texgen); OpenGL 3.3 core 3.8.7
 * (cube map texture selection); the course, 5.14 "Environment Mapping" and 9.3.2 "Sphere
 * Mapping" (the construction from cube faces); Miller and Hoffman, "Illumination and
 * reflection maps", SIGGRAPH 1984 course notes.
 */
#ifndef ADVGL_SPHERE_MAP_H
#define ADVGL_SPHERE_MAP_H

#include <advgl/image.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- sphere-map coordinates ------------------------------------------------------------ */

/* st = the sphere-map coordinates of direction r (eye space; any finite length > 0: it is
 * normalised first). Returns false, with st = (1, 1/2), for r along -z exactly (the rim);
 * true otherwise, with st strictly inside the disc of radius 1/2 around (1/2, 1/2). */
bool adv_sphere_map_coord(double st[2], const double r[3]);

/* r = the unit direction whose sphere-map coordinates are (s, t). Returns false outside
 * the disc ((2s - 1)^2 + (2t - 1)^2 > 1), with r = (0, 0, -1); the rim itself gives -z
 * too (and true). */
bool adv_sphere_map_direction(double r[3], double s, double t);

/* The rotation from eye space back to world space of a view matrix (world to eye, 16
 * floats, column-major: cglm's mat4): the transpose of its upper 3x3, as a 4x4 with no
 * translation. view must be a rotation and a translation (a camera's lookAt); a uniform
 * scale is harmless where only directions matter (the GL build normalises them). It is the
 * texture matrix that turns reflection-map texgen (eye space R) into a cube-map lookup of
 * a world-space cube (advgl/classic.h's texture_matrix), and what the sphere map is built
 * for. */
void adv_sphere_map_eye_to_world(float out[16], const float view[16]);

/* ---- cube-map faces -------------------------------------------------------------------- */

typedef enum adv_cube_face {
    ADV_CUBE_POSITIVE_X = 0, /* GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, in this order */
    ADV_CUBE_NEGATIVE_X,
    ADV_CUBE_POSITIVE_Y,
    ADV_CUBE_NEGATIVE_Y,
    ADV_CUBE_POSITIVE_Z,
    ADV_CUBE_NEGATIVE_Z,
    ADV_CUBE_FACE_COUNT
} adv_cube_face;

/* "+x", "-x", "+y", "-y", "+z", "-z". */
const char* adv_cube_face_name(adv_cube_face face);

/* The face and its st (0..1) that GL samples for direction r (any length > 0; table
 * above). */
adv_cube_face adv_cube_face_coord(double st[2], const double r[3]);

/* r = the point of the unit cube's face `face` at (s, t): its major component is +-1,
 * the others 2s - 1 and 2t - 1 placed as table 3.21 says (not normalised). */
void adv_cube_face_direction(double r[3], adv_cube_face face, double s, double t);

/* The view matrix (16 floats, column-major) of a camera at `eye` rendering face `face`:
 * right = the face's +sc axis, up = its +tc axis, looking along its major axis. */
void adv_cube_face_view(float view[16], adv_cube_face face, const float eye[3]);

/* The projection of every face: a symmetric frustum of 90 degrees both ways (aspect 1),
 * gluPerspective(90, 1, znear, zfar). 0 < znear < zfar (ADV_ASSERT). */
void adv_cube_face_projection(float proj[16], float znear, float zfar);

/* ---- a sphere map from six faces -------------------------------------------------------- */

typedef struct adv_sphere_map_desc {
    uint32_t size;     /* width and height of the sphere map; default 256 */
    const float* view; /* the view matrix (world to eye, 16 floats, column-major) the map is
                          made for: texel (s, t) holds the faces' colour in world direction
                          eye_to_world(view) * R(s, t). Default NULL: eye space is the cube's
                          space (the viewer looks down the cube's -z). */
} adv_sphere_map_desc;

/* *dst (initialised here; deinit it) = the sphere map of the cube map whose faces are
 * faces[0 .. 5] (in adv_cube_face order, GL texel order): per texel of dst, its centre's
 * R (adv_sphere_map_direction; outside the disc, -z), taken to world space, the face and
 * st that GL selects for it (adv_cube_face_coord), and a bilinear sample of that face at st
 * (texel centres at (i + 1/2) / size, clamped to the face's edge texels, as
 * GL_CLAMP_TO_EDGE filters a single face; no blending across faces). dst has the faces'
 * channel count and pixel type; a picture, top row first (header comment).
 * ADV_ERR_INVALID_ARGUMENT (logged, naming the face and both shapes; *dst zeroed) when the
 * faces are not all square, of one size, channel count and pixel type; adv_image_init's
 * errors otherwise. */
adv_result adv_sphere_map_from_cube(adv_image* dst, const adv_image faces[6],
                                    const adv_sphere_map_desc* desc);

/* ---- six faces from a sphere map (the other way round) ------------------------------------ */

typedef struct adv_cube_from_sphere_desc {
    uint32_t size;     /* texels per face edge; default (0): half the sphere map's width (a
                          face then has about the sphere map's texels over the half of the
                          disc it fills) */
    const float* view; /* the view matrix the sphere map was made for (world to eye, 16
                          floats, column-major); default NULL: eye space is the cube's */
} adv_cube_from_sphere_desc;

/* faces[0 .. 5] (initialised here, in adv_cube_face order and GL texel order; deinit them) =
 * the cube map of a sphere-map picture (top row first, the layout adv_sphere_map_from_cube
 * makes): per face texel, its centre's world direction (adv_cube_face_direction), taken to
 * the map's eye space by the view's rotation, its sphere-map coordinates
 * (adv_sphere_map_coord; the direction -z of the map's view is the rim) and a bilinear
 * sample of the picture there, clamped to its edge texels. The faces have the picture's
 * channel count and pixel type.
 * What a sphere map cannot give back: directions near -z of its view are squeezed into the
 * thin ring at the rim (header comment, "The rim"), so the faces are blurred and unreliable
 * around that direction, and exact only where the map's texels are smaller than the faces'
 * (cpu.sphere_map states the round trip's error band by band).
 * ADV_ERR_INVALID_ARGUMENT (logged, naming both sizes; faces zeroed) for a sphere map that
 * is not square; adv_image_init's errors otherwise (faces zeroed). */
adv_result adv_cube_from_sphere_map(adv_image faces[6], const adv_image* sphere,
                                    const adv_cube_from_sphere_desc* desc);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_SPHERE_MAP_H */
