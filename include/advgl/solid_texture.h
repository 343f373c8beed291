/*
 * advgl/solid_texture.h -- 3D textures (course 5.16): solid materials (wood, marble) made from
 * advgl/noise.h's 3D noise and stored as a stack of slices, and functions of three variables
 * sampled into a 3D table.
 *
 * Layer: advgl_image (core, libm; no GL). advgl/solid_texture_gl.h uploads the slices as a
 * GL_TEXTURE_3D (checking the size against the driver's proxy, advgl/texture_limits.h) and
 * carves them into objects through the classic pipeline's object-linear texgen.
 *
 * The technique, as the course explains it:
 *   1. A 3D texture is a stack of 2D images (slices) addressed by (s, t, r); r picks the
 *      position between slices, and GL_LINEAR filters trilinearly: between the two nearest
 *      slices as well as within each. Its size is limited by GL_MAX_3D_TEXTURE_SIZE and by
 *      memory (edge^3 texels): ask the proxy.
 *   2. Solid materials: a material defined at every point of space (wood's growth rings,
 *      marble's veins) and stored as a 3D texture. An object is "carved" out of the block by
 *      using its object-space position as the texture coordinate (object-linear texgen on s,
 *      t and r), so a point has the same colour on whichever face it lies: the material is
 *      continuous across edges and cuts, which a 2D texture wrapped over the faces is not.
 *   3. Multidimensional functions: any function of three variables (here a point light's
 *      attenuated intensity at a position) sampled into a 3D table and looked up per
 *      fragment: the filtering hardware interpolates it trilinearly. The table's samples sit
 *      on texel centres and the domain maps onto the centre-to-centre range (the texture
 *      matrix of adv_table3_texcoord), so no lookup inside the domain clamps. The error of
 *      trilinear interpolation is at most h^2 / 8 (|f_xx| + |f_yy| + |f_zz|) with h the
 *      sample spacing per axis (adv_table3_error_bound).
 *
 * Materials live in the unit cube [0, 1]^3 of their own coordinates (and continue outside
 * it). Wood: growth rings are cylinders around the pith, a line parallel to z through
 * (pith_x, pith_y); their radius is disturbed by 3D fBm so rings wander; each ring is light
 * earlywood darkening into a thin dark latewood band; fine streaks of noise stretched along
 * z give the grain. Marble: a sine of x (and a little y) phase-shifted by 3D turbulence
 * (advgl/noise.h's sum of |noise|); where the sine crosses zero a dark vein runs; a faint fBm
 * mottles the white.
 *
 * Sources: the course notes, 5.16; D. Peachey, "Solid texturing of complex surfaces" (1985);
 * K. Perlin, "An image synthesizer" (1985).
 */
#ifndef ADVGL_SOLID_TEXTURE_H
#define ADVGL_SOLID_TEXTURE_H

#include <advgl/core.h>
#include <advgl/image.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum adv_solid_material {
    ADV_SOLID_WOOD = 0, /* default */
    ADV_SOLID_MARBLE,
    ADV_SOLID_MATERIAL_COUNT
} adv_solid_material;

typedef struct adv_solid_desc {
    adv_solid_material material;
    uint32_t size;      /* texels per edge of the cube of slices; default 64; 1 .. 1024 */
    uint32_t seed;      /* another block of the same material; default 0 */
    /* wood */
    double pith_x, pith_y; /* the rings' axis (parallel to z); default (0, 0): an edge of the
                              cube, so its faces show arcs, as a plank cut off-centre does */
    double rings;       /* rings per unit of radius; default 0: 7 */
    double wander;      /* how far noise moves a ring, in ring widths; default 0: 0.6 */
    /* marble */
    double veins;       /* veins across the cube along x; default 0: 2.5 */
    double turbulence;  /* phase shift of the veins by turbulence, in periods; default 0: 0.9 */
    /* colours (linear RGB in [0, 1]); all 0: the material's own */
    float light[3];     /* wood: earlywood; marble: the white */
    float dark[3];      /* wood: latewood; marble: the veins */
} adv_solid_desc;

/* ADV_OK when desc is usable (size 1 .. 1024, a known material, finite parameters, rings and
 * veins >= 0, colours in [0, 1]); else ADV_ERR_INVALID_ARGUMENT with one message naming fn
 * and the field. */
adv_result adv_solid_check(const adv_solid_desc* desc, const char* fn);

/* The material's colour (RGB) at (x, y, z) of its own coordinates. desc must pass
 * adv_solid_check. */
void adv_solid_color(const adv_solid_desc* desc, double x, double y, double z, float rgb[3]);

/* slices[0 .. size) = the material sampled at texel centres: slice k, pixel (i, j) (j the row
 * in adv_image order, which adv_texture_init puts at t = (j + 0.5) / size) is the colour at
 * ((i + 0.5) / size, (j + 0.5) / size, (k + 0.5) / size), RGB U8. The caller passes an array
 * of `size` zeroed images, initialised here (free them with adv_image_slices_deinit); on an
 * error none is left allocated. Errors as adv_solid_check; ADV_ERR_OUT_OF_MEMORY. */
adv_result adv_solid_slices_build(adv_image* slices, const adv_solid_desc* desc);

/* Deinit images[0 .. count). */
void adv_image_slices_deinit(adv_image* images, size_t count);

/* ---- multidimensional functions ------------------------------------------------------------ */

typedef double (*adv_table3_fn)(double x, double y, double z, void* user);

typedef struct adv_table3_desc {
    uint32_t size[3];             /* samples per axis; each default 0: 32; 2 .. 1024 */
    double min[3], max[3];        /* the domain; min < max per axis; all 0: [0, 1]^3 */
} adv_table3_desc;

/* slices[0 .. size[2]) = f sampled on the grid x_i = min + i (max - min) / (size - 1) (both
 * ends included), slice k at z_k, pixel (i, j) at (x_i, y_j); one channel F32. Images
 * initialised here as in adv_solid_slices_build. ADV_ERR_INVALID_ARGUMENT (logged) for a
 * bad size or domain, or a non-finite value of f (naming the sample). */
adv_result adv_table3_build(adv_image* slices, adv_table3_fn f, void* user,
                            const adv_table3_desc* desc);

/* The texture coordinate of domain point p: (0.5 + (size - 1) (p - min) / (max - min)) /
 * size per axis, so the domain's ends fall on the outermost texel centres; as texgen planes:
 * plane[axis] = (a e_axis, b) with coordinate = a p_axis + b. */
void adv_table3_texgen_planes(const adv_table3_desc* desc, float planes[3][4]);

/* An upper bound of trilinear interpolation's error for f on the table: h^2 / 8 times the sum
 * over the axes of the largest |second derivative| along that axis, found by central
 * differences on a grid 4 times as fine as the table's. */
double adv_table3_error_bound(adv_table3_fn f, void* user, const adv_table3_desc* desc);

/* An example function of three variables (course 5.16.3): the intensity a point light
 * deposits at (x, y, z), 1 / (kc + kq d^2) with d the distance to its position (in (0, 1]
 * for kc >= 1); `light` points to an adv_point_light. */
typedef struct adv_point_light {
    double position[3];
    double constant, quadratic; /* kc (> 0) and kq (>= 0) */
} adv_point_light;
double adv_point_light_intensity(double x, double y, double z, void* light);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_SOLID_TEXTURE_H */
