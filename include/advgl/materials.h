/*
 * advgl/materials.h -- OpenGL 1.x material properties, and the course's table of named
 * materials (section 8.6, "Choosing Material Properties": brass, bronze, chrome, ...; 10.8 in
 * the 1999 and 2000 notes).
 *
 * Layer: advgl_geom (pure data; no GL).
 *
 * Values are exactly those of the course's table "Parameters for Common Materials", 19 rows
 * in its order. Its GL_SHININESS column is already GL's specular exponent (0-128: brass
 * 27.8974, chrome 76.8) and is stored as printed. (The same materials circulate as VRML-style
 * tables, from Kilgard's teapots.c, with shininess as a 0-1 fraction: those are these values
 * divided by 128.) The table gives one alpha per material for its ambient, diffuse and
 * specular colours (1 for metals, plastic and rubber; 0.55 to 0.95 for the gems) and no
 * emission, which is left at GL's default.
 */
#ifndef ADVGL_MATERIALS_H
#define ADVGL_MATERIALS_H

#include <advgl/core.h>

#ifdef __cplusplus
extern "C" {
#endif

/* glMaterial state of one face. */
typedef struct adv_material {
    float ambient[4];  /* GL default 0.2, 0.2, 0.2, 1 */
    float diffuse[4];  /* GL default 0.8, 0.8, 0.8, 1 */
    float specular[4]; /* GL default 0, 0, 0, 1 */
    float emission[4]; /* GL default 0, 0, 0, 1 */
    float shininess;   /* GL default 0; 0 to 128 */
} adv_material;

/* GL's initial material (the defaults above). */
adv_material adv_material_default(void);

typedef struct adv_named_material {
    const char* name; /* "brass", "polished_bronze", "black_plastic", ... */
    adv_material material;
} adv_named_material;

/* The course's table, in its order. */
const adv_named_material* adv_materials(size_t* count);
/* By name (as in the table, lower case with '_'); NULL when unknown. */
const adv_material* adv_material_find(const char* name);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_MATERIALS_H */
