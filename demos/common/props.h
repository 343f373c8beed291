/* demos/common/props.h -- scene props several demos share: lit spheres and tori placed from a
 * table, and a checkered floor. Part of the demos library only (not installed). */
#ifndef ADVGL_DEMOS_PROPS_H
#define ADVGL_DEMOS_PROPS_H

#include <advgl/classic.h>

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

/* Each prop lit (light 0 as st has it), with its diffuse colour and `look`, through the
 * sphere or torus mesh; st->lighting is left on and texturing off. */
void demo_draw_props(adv_classic* c, adv_classic_state* st, const demo_prop* props, size_t count,
                     const adv_gl_mesh* sphere, const adv_gl_mesh* torus, mat4 view,
                     demo_prop_look look);

/* The unit square `floor` (adv_gl_mesh_init_square) laid in the xz plane, scaled by `scale`
 * and centred at `centre`, unlit and textured by `checker`. */
void demo_draw_floor(adv_classic* c, adv_classic_state* st, const adv_gl_mesh* floor,
                     GLuint checker, mat4 view, const float centre[3], float scale);

#endif
