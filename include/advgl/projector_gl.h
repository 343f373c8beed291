/*
 * advgl/projector_gl.h -- a slide projector and a spotlight: a texture thrown onto the scene
 * through a projector (course 5.13, "Projective Textures"; 8.1.3's spotlight is the same
 * pass with a spot pattern for its slide).
 *
 * Layer: advgl_gl. Requires a current GL 3.3 core context for every function here. The
 * projector's geometry (its matrix chain, which side a point is on, the cone, the spot
 * pattern) is advgl/projector.h.
 *
 * The technique, as the course explains it, on a scene of advgl/scene_gl.h:
 *   1. The scene is drawn first, by the caller, with its depth (an AMBIENT pass, a lit
 *      picture, or black): what the projector's light is added to.
 *   2. Unless the light may leak, the projector's depth map: the scene's casters drawn from
 *      the projector into a depth texture (adv_shadow_map_render of advgl/shadow_map_gl.h, its
 *      spot camera fitted to the cone around the projector's frustum, adv_projector_cone).
 *   3. The projector's pass, added (glBlendFunc(ONE, ONE), depth LEQUAL, depth writes off),
 *      through the classic pipeline (advgl/classic.h):
 *        - eye-linear texgen on s, t, r and q whose planes are the rows of B P_p V_p set
 *          with the camera's view as the modelview, so GL's plane * V_cam^-1 makes them
 *          T = B P_p V_p V_cam^-1, and the fragment's textureProj divides by q;
 *        - the slide on unit 0 through a sampler of this object's: GL_CLAMP_TO_BORDER with a
 *          black border, linear filters: outside the slide nothing is added;
 *        - no back projection: a user clip plane (the classic pipeline's last one) at the
 *          projector's plane keeps only q > 0 (1e-6 of the near distance in front of it),
 *          so the mirrored image behind the projector is clipped away with the geometry
 *          that would show it;
 *        - no leak through occluders: the classic shadow lookup (adv_shadow_map_lookup) of
 *          step 2's map scales the projector's light by the visibility there.
 *   With lighting LIT the projector is a light at its centre: each surface gets
 *   slide x colour x (its diffuse n.L and specular terms, of its own colour) x GL's distance
 *   attenuation 1 / (kc + kl d + kq d^2), the scene's DIRECT pass of that light modulated by
 *   the slide (an object's own texture is not applied in this pass). With UNLIT it gets the
 *   slide x colour as it is (a projection that neither shades nor takes the surface's
 *   colour: the proof's pass, each pixel the texel that landed there).
 *   A spotlight: LIT, its slide adv_projector_spot_pattern's disc (cone, penumbra and
 *   cos^e falloff), the attenuation its distance falloff. Any picture makes a patterned
 *   spotlight (a gobo).
 *
 * Accuracy (gl.projector): each pixel's projected texel is where the projector's ray through
 * it meets the surface, computed in double by the test, within 0.5 pixel (measured on
 * llvmpipe: 0.0001 px; a projector 1 degree wider is 2.5 px off); nothing behind the
 * projector is lit; points the occluder hides from the projector are black.
 *
 * Limits: the depth map is a shadow map, with its limits (advgl/shadow_map_gl.h: the bias,
 * a texel's resolution at the occluders' edges); a projector whose cone is wider than
 * ADV_SHADOW_MAX_SPOT_CUTOFF gets a cube depth map; the slide is read at level 0 (no
 * mipmaps: a slide projected small aliases).
 *
 * State contract (the form: advgl/gl.h):
 *   adv_projector_gl_init: Changes, and restores: what adv_shadow_map_init changes (texture
 *     and framebuffer bindings, the pixel-unpack state). Leaves: nothing.
 *   adv_projector_gl_draw: Requires: a framebuffer with a depth buffer bound, holding the
 *     scene's depth (step 1), its viewport set. Changes, and restores: everything it sets
 *     (blending, depth function and writes, the colour mask (all on), the stencil test
 *     and logic op off, rasterisation (adv__gl_pass_raster), GL_TEXTURE_CUBE_MAP_SEAMLESS
 *     off, unit 0's sampler, and what adv_shadow_map_render and adv_classic_draw change);
 *     the caller's scissor test applies. Leaves: the projector's light
 *     added to the colour buffer (depth and stencil untouched); with occlusion, the depth
 *     map holds the projector's depths.
 */
#ifndef ADVGL_PROJECTOR_GL_H
#define ADVGL_PROJECTOR_GL_H

#include <advgl/projector.h>
#include <advgl/shadow_map_gl.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum adv_projector_lighting {
    ADV_PROJECTOR_LIT = 0, /* a light at the projector: slide x colour x the surface's diffuse
                              and specular response x attenuation (default) */
    ADV_PROJECTOR_UNLIT    /* the slide x colour as it is, whatever the surface */
} adv_projector_lighting;

typedef struct adv_projector_gl_desc {
    int map_size; /* texels per side of the depth map from the projector; default (0)
                     ADV_SHADOW_MAP_DEFAULT_SIZE */
} adv_projector_gl_desc;

typedef struct adv_projector_gl {
    adv_shadow_map depth; /* the projector's depth map (advgl/shadow_map_gl.h) */
    GLuint sampler;       /* the slide's: GL_CLAMP_TO_BORDER, border 0 0 0 0, GL_LINEAR */
} adv_projector_gl;

typedef struct adv_projector_pass {
    const adv_projector* projector; /* required */
    GLuint slide;                   /* required: a GL_TEXTURE_2D (its level 0 is read,
                                       linearly: the sampler's filters replace its own) */
    adv_projector_lighting lighting;
    float color[3];       /* the light's colour and intensity; default (all 0): 1 1 1 */
    float attenuation[3]; /* LIT: constant, linear, quadratic (GL's kc, kl, kq); default
                             (all 0): 1 0 0, none */
    bool leak;            /* default false: occluders stop the light (the depth map);
                             true: it goes through them, as plain projective texturing does */
    bool back_projection; /* default false: nothing where q <= 0; true: the mirrored slide
                             behind the projector too (to show the artefact) */
    const bool* select;   /* NULL: every object receives the light; else object i when
                             select[i] (every caster still occludes) */
} adv_projector_pass;

/* Make the depth map (adv_shadow_map_init with map_size) and the sampler; desc NULL: the
 * defaults. The errors of adv_shadow_map_init (a size outside its limits); *p zeroed on
 * failure. */
adv_result adv_projector_gl_init(adv_projector_gl* p, const adv_projector_gl_desc* desc);
/* Safe on a zeroed struct and after a failed init; leaves it zeroed. */
void adv_projector_gl_deinit(adv_projector_gl* p);

/* Steps 2 and 3 (top of this header): add the projector's light to the scene seen through
 * view. ADV_ERR_INVALID_ARGUMENT (logged) for a slide that is not a texture name or a
 * non-finite or negative colour or attenuation; what adv_shadow_map_render and
 * adv_classic_draw return otherwise. The contract is at the top of this header. */
adv_result adv_projector_gl_draw(adv_projector_gl* p, adv_classic* classic,
                                 const adv_scene_gl* scene, const adv_scene_view* view,
                                 const adv_projector_pass* pass);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_PROJECTOR_GL_H */
