/*
 * advgl/scene_gl.h -- a scene to draw many times: the objects every chapter 9 technique
 * (shadows, reflections, cube captures, motion blur) renders in several passes, uploaded
 * once, with one light model for all of them.
 *
 * Layer: advgl_gl. Requires a current GL 3.3 core context for every function here.
 *
 * A shadow or reflection technique draws "the scene" again and again: from the light into a
 * depth map, with ambient light only, with the direct light only where it is not blocked,
 * flattened onto a plane in a shadow colour, mirrored through a plane. It never knows what
 * the scene is: it asks adv_scene_gl_draw for a pass (a camera, a light, which part of the
 * lighting, which objects) and the scene draws its objects through the classic pipeline
 * (advgl/classic.h) with their own model matrices and materials. So the techniques of
 * chapter 9 share one notion of a scene, a light and a pass, and compose: soft shadows
 * average any hard-shadow technique, reflections mirror a shadowed scene.
 *
 * Lighting. Every technique splits the light of the classic pipeline into what a shadow does
 * not remove and what it does:
 *     lit = ambient + direct
 *     ambient = emission + material ambient * (light model ambient + light ambient)
 *     direct  = attenuation * spot * (diffuse term + specular term)        (classic.h)
 * so a shadowed picture is ambient + visibility * direct, with visibility in [0, 1] the
 * fraction of the light that reaches the surface point (1 lit, 0 in full shadow). Drawing
 * ADV_SCENE_AMBIENT and then ADV_SCENE_DIRECT added (blending ONE, ONE) where the light is
 * not blocked gives exactly ADV_SCENE_LIT where nothing is blocked. Several lights: one
 * AMBIENT pass with all of them, one DIRECT pass per light.
 *
 * Visibility output. A technique asked for ADV_SHADOW_VISIBILITY draws the same passes with
 * AMBIENT as black and DIRECT (and LIT) as white where the surface faces the light (n.L > 0)
 * and lies inside its spotlight cone, black elsewhere: the picture is then the visibility
 * itself (1 - the fraction blocked) on every covered pixel, which `advgl render --mask` and
 * the tests read. A surface turned away from the light counts as blocked, as the ray-cast
 * references count it. adv_scene_gl_draw does that substitution, so a technique writes its
 * passes once.
 *
 * Objects. Each is a mesh in object space (triangles, with normals for lighting), an
 * object-to-world matrix, a colour (ambient and diffuse, as glColorMaterial would), a
 * specular colour and shininess, and an optional 2D texture (modulated; the mesh needs
 * texture coordinates). The CPU meshes stay the caller's and must outlive the scene: shadow
 * volumes find silhouettes on them. Objects that share one adv_mesh pointer share its upload.
 *
 * State contract of adv_scene_gl_draw (the form: advgl/gl.h): it behaves like a sequence of
 * GL draws, the caller's per-fragment state applying:
 *   Requires: a current GL context; the caller's framebuffer, viewport, depth, stencil,
 *             blending, colour mask, culling, front face and polygon offset are used as they
 *             are (a technique sets them around the call); for flat shading, what
 *             adv_classic_begin requires.
 *   Changes, and restores: what adv_classic_draw changes (the program, VAO, unit 0's
 *             bindings, generic attributes 1-3, clip distances).
 *   Leaves: nothing but the pixels drawn.
 */
#ifndef ADVGL_SCENE_GL_H
#define ADVGL_SCENE_GL_H

#include <advgl/classic.h>
#include <advgl/mesh.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- objects and the uploaded scene ---------------------------------------------------- */

typedef struct adv_scene_object {
    const adv_mesh* mesh; /* required: object space, triangles or convex polygons (fanned);
                             normals for lighting (without them every normal is (0, 0, 1));
                             texture coordinates when texture != 0. Must outlive the scene. */
    const float* model;   /* object to world, column-major 4x4; NULL: the identity */
    float color[4];       /* ambient and diffuse colour, RGBA; all zero: 0.8 0.8 0.8 1 */
    float specular[3];    /* specular colour; default 0 (matte) */
    float shininess;      /* 0 .. 128, default 0 */
    GLuint texture;       /* optional GL_TEXTURE_2D modulating the colour; 0: none */
    bool casts_no_shadow; /* true: left out of shadow casting (a floor, a sky); default false */
} adv_scene_object;

typedef struct adv_scene_gl {
    size_t count;              /* objects */
    adv_scene_object* objects; /* copies of the descriptions; objects[i].model points to
                                  models[i] */
    float (*models)[16];       /* per object, column-major (adv_scene_gl_set_model) */
    adv_gl_mesh* uploads;      /* one per distinct adv_mesh */
    size_t* upload_of;         /* per object: its index into uploads */
    adv_box3* mesh_bounds;     /* per object: its mesh's object-space bounds (computed once) */
    bool* casters;             /* per object: !casts_no_shadow, an adv_scene_pass.select for
                                  the shadow techniques' caster passes */
    size_t upload_count;
    adv_box3 bounds;  /* world-space bounds of every object's mesh (the current models) */
    float ambient[4]; /* the scene's light-model ambient (GL_LIGHT_MODEL_AMBIENT), which
                         every lit pass uses; GL's 0.2 0.2 0.2 1 after init
                         (adv_scene_gl_set_ambient) */
} adv_scene_gl;

/*
 * Upload the objects (count >= 1). ADV_ERR_INVALID_ARGUMENT, logged with the object's index,
 * for a NULL or invalid mesh (adv_mesh_validate), a non-finite or singular model matrix, a
 * colour outside [0, 1] or a shininess outside [0, 128]; ADV_ERR_OUT_OF_MEMORY. On failure
 * *s is zeroed and nothing is left allocated.
 * Changes, and restores: what adv_gl_mesh_init changes (the VAO and GL_ARRAY_BUFFER
 * bindings). Leaves: nothing.
 */
adv_result adv_scene_gl_init(adv_scene_gl* s, const adv_scene_object* objects, size_t count);
/* Release the uploads. Safe on a zeroed struct; leaves it zeroed. */
void adv_scene_gl_deinit(adv_scene_gl* s);

/* The scene's light-model ambient (RGBA, each >= 0): the light every surface gets besides its
 * lights' own ambient, kept where shadows fall. A scene whose lights carry all its ambient
 * (scene files: advgl/scene_objects.h) sets 0. No GL. */
void adv_scene_gl_set_ambient(adv_scene_gl* s, const float rgba[4]);

/* Move object i (animation, motion blur): its model matrix and the scene's bounds. No GL. */
void adv_scene_gl_set_model(adv_scene_gl* s, size_t i, const float model[16]);

/* World-space bounds of object i: its mesh's box through its current model (the eight
 * corners; what s->bounds is the union of). No GL. */
adv_box3 adv_scene_gl_object_bounds(const adv_scene_gl* s, size_t i);

/* ---- cameras and lights ---------------------------------------------------------------- */

typedef struct adv_scene_view {
    mat4 view; /* world to eye, column-major */
    mat4 proj; /* eye to clip */
} adv_scene_view;

typedef struct adv_scene_light {
    float position[4];       /* world space, homogeneous as GL_POSITION: w = 0 a direction
                                towards the light, w != 0 a point */
    float color[3];          /* diffuse and specular intensity */
    float ambient[3];        /* the light's ambient intensity (what a shadow leaves) */
    float radius;            /* > 0: a spherical area light of that radius (soft shadows);
                                0: a point. Point lights only. */
    float spot_direction[3]; /* world space, when spot_cutoff < 180 */
    float spot_cutoff;       /* degrees: a spotlight of that half angle (0, 90]; 180: none */
    float spot_exponent;     /* GL_SPOT_EXPONENT, default 0 */
} adv_scene_light;

/* A white light at position: color 1 1 1, ambient 0, radius 0, no spot. */
void adv_scene_light_default(adv_scene_light* out, const float position[4]);

/* ---- passes ---------------------------------------------------------------------------- */

typedef enum adv_scene_lighting {
    ADV_SCENE_LIT = 0, /* ambient + direct of every light: the unshadowed picture */
    ADV_SCENE_AMBIENT, /* what a shadow leaves: emission + ambient (light model and lights) */
    ADV_SCENE_DIRECT,  /* the direct light of pass.lights[0] only (add it where lit) */
    ADV_SCENE_UNLIT    /* no lighting: pass.color (or each object's colour) as it is; for
                          depth maps, stencil volumes, shadow colours */
} adv_scene_lighting;

typedef enum adv_shadow_output {
    ADV_SHADOW_SHADED = 0, /* the lit picture */
    ADV_SHADOW_VISIBILITY  /* AMBIENT black; DIRECT and LIT white where the surface faces
                              the light, inside its cone: the visibility of the light (see
                              the top of this header) */
} adv_shadow_output;

#define ADV_SCENE_MAX_LIGHTS 8

typedef struct adv_scene_pass {
    const adv_scene_view* view;    /* required: the camera of this pass */
    const adv_scene_light* lights; /* light_count lights (not needed for UNLIT) */
    size_t light_count;            /* 0 .. ADV_SCENE_MAX_LIGHTS */
    adv_scene_lighting lighting;
    adv_shadow_output output;
    const float* color;               /* UNLIT: RGBA for every object; NULL: each object's
                                       colour (textured when it has a texture) */
    const bool* select;               /* NULL: every object; else object i is drawn when
                                       select[i] */
    const adv_classic_state* base;    /* optional: the state to start from (clip planes, fog,
                                       texture matrix, the eval mode, shadow lookups of a
                                       technique); NULL: adv_classic_state_default with
                                       per-fragment lighting. The pass sets modelview,
                                       projection, lighting, the lights, material, colour and
                                       the texture over it. Clip and eye planes in base are in
                                       eye space of view (set them with view as modelview). */
    const float* light_model_ambient; /* RGBA for this pass; NULL: the scene's (ambient) */
} adv_scene_pass;

/*
 * Draw the selected objects for one pass into the bound framebuffer (the contract at the
 * top). ADV_ERR_INVALID_ARGUMENT (logged) for more than ADV_SCENE_MAX_LIGHTS lights or none
 * for a lit pass; what adv_classic_draw returns otherwise.
 */
adv_result adv_scene_gl_draw(const adv_scene_gl* s, adv_classic* classic,
                             const adv_scene_pass* pass);

/*
 * The classic state a pass draws object i with (what adv_scene_gl_draw uses), for a technique
 * whose own shader or lookup needs it: modelview = view * model, projection, lighting and
 * lights per pass.lighting and pass.output, material from the object. No GL.
 */
void adv_scene_gl_object_state(adv_classic_state* st, const adv_scene_gl* s, size_t i,
                               const adv_scene_pass* pass);

/* ---- the form of a shadow technique ---------------------------------------------------- */

/*
 * Every hard-shadow technique of chapter 9 (projection shadows, shadow volumes, shadow maps)
 * has a draw function of this form, so that soft shadows (a hard technique averaged over
 * samples of an area light), `advgl render` and the benchmark use them alike:
 *   draw the selected scene seen through view, lit by the lights and shadowed by them, into
 *   the bound framebuffer, which the caller has cleared (colour, depth 1, stencil 0) and
 *   whose viewport is set; output ADV_SHADOW_VISIBILITY gives the visibility picture.
 *   Requires: the framebuffer has a depth buffer (and a stencil buffer where the technique
 *   says so). Changes, and restores: everything it sets. Leaves: the shadowed picture in
 *   colour, the scene's depth in the depth buffer, and the stencil buffer's contents changed
 *   (undefined).
 * technique is the technique's own object (its depth map, its buffers); light_count >= 1.
 */
typedef adv_result (*adv_shadow_draw_fn)(void* technique, adv_classic* classic,
                                         const adv_scene_gl* scene, const adv_scene_view* view,
                                         const adv_scene_light* lights, size_t light_count,
                                         adv_shadow_output output);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_SCENE_GL_H */
