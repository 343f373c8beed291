/* demos/common/props.h -- scene props several demos share: lit spheres and tori placed from a
 * table, and a checkered floor. Part of the demos library only (not installed). */
#ifndef ADVGL_DEMOS_PROPS_H
#define ADVGL_DEMOS_PROPS_H

#include <advgl/classic.h>
#include <advgl/texture.h>

typedef struct demo_prop {
    bool torus;         /* else a sphere */
    float position[3];  /* world units */
    float tilt_degrees; /* turned about x */
    float diffuse[3];
} demo_prop;

typedef struct demo_prop_look {
    float specular; /* grey specular colour */
    float shininess;
} demo_prop_look;

/* The GL objects props are drawn with: the sphere (radius 0.45) and torus (radii 0.38 and
 * 0.14) of demo_draw_props, and demo_draw_floor's square (its texture repeated 4 times) and
 * checker (64 x 64, cells of 8, light and dark grey, mipmapped). */
typedef struct demo_prop_meshes {
    adv_gl_mesh sphere, torus, floor;
    adv_texture checker;
} demo_prop_meshes;

/* Make them; checker_label names the texture for KHR_debug. On failure all are released. */
adv_result demo_prop_meshes_init(demo_prop_meshes* m, const char* checker_label);
/* Safe on a zeroed struct; leaves it zeroed. */
void demo_prop_meshes_deinit(demo_prop_meshes* m);

/* Each prop lit (light 0 as st has it), with its diffuse colour and `look`, through the
 * sphere or torus mesh; st->lighting is left on and texturing off. */
void demo_draw_props(adv_classic* c, adv_classic_state* st, const demo_prop* props, size_t count,
                     const adv_gl_mesh* sphere, const adv_gl_mesh* torus, mat4 view,
                     demo_prop_look look);

/* The unit square `floor` (adv_gl_mesh_init_square) laid in the xz plane, scaled by `scale`
 * and centred at `centre`, unlit and textured by `checker`. */
void demo_draw_floor(adv_classic* c, adv_classic_state* st, const adv_gl_mesh* floor,
                     GLuint checker, mat4 view, const float centre[3], float scale);

/* ---- the mirror demos' environment (sphere_map, envmap) ----------------------------------- */

/* Eight props in a ring of radius about 1.9 around a mirror at (0, 1, 0): spheres and tori,
 * coloured, on and above the floor. */
enum { DEMO_MIRROR_RING = 8 };
extern const demo_prop demo_mirror_ring[DEMO_MIRROR_RING];

/* st at GL's defaults with the mirror scene's two lights on: light 0 white, light 1 a dim
 * fill (diffuse 0.45) from behind, so a mirror sees the far sides too. */
void demo_mirror_state_init(adv_classic_state* st);

/* The props (ring, count of them) lit by the two lights of demo_mirror_state_init (directions
 * fixed in the world) and the checkered floor, seen with view and proj, into the bound
 * framebuffer; depth test on while drawing, off afterwards. Nothing is cleared. */
void demo_draw_mirror_scene(adv_classic* c, adv_classic_state* st, const demo_prop_meshes* m,
                            const demo_prop* ring, size_t count, mat4 view, mat4 proj);

#endif
