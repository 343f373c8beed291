/* advgl_geom: parametric shapes (see advgl/shapes.h). */
#include <advgl/shapes.h>

#include <math.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static adv_torus_desc torus_defaults(const adv_torus_desc* in)
{
    adv_torus_desc d = in ? *in : (adv_torus_desc){ 0 };
    if (d.major_radius <= 0.0f)
        d.major_radius = 1.0f;
    if (d.minor_radius <= 0.0f)
        d.minor_radius = 0.4f;
    if (d.rings == 0)
        d.rings = 48;
    if (d.sides == 0)
        d.sides = 24;
    ADV_ASSERT(d.rings >= 3 && d.sides >= 3);
    ADV_ASSERT(d.rings < 65536 && d.sides < 65536);
    return d;
}

adv_shape_counts adv_shape_torus_bound(const adv_torus_desc* desc)
{
    adv_torus_desc d = torus_defaults(desc);
    /* (rings+1) x (sides+1) grid: the seams repeat a column and a row for texcoords. */
    return (adv_shape_counts){ .vertices = (size_t)(d.rings + 1) * (d.sides + 1),
                               .indices = (size_t)d.rings * d.sides * 6 };
}

/* Vertex at ring angle u (around y) and side angle v (around the tube). */
static void torus_vertex(const adv_shape_buffers* dst, size_t i, const adv_torus_desc* d,
                         uint32_t ring, uint32_t side)
{
    /* Exact 0 and 2*pi at the seams so duplicated positions are bit-identical. */
    double u = ring == d->rings ? 0.0 : 2.0 * M_PI * ring / d->rings;
    double v = side == d->sides ? 0.0 : 2.0 * M_PI * side / d->sides;
    double cu = cos(u), su = sin(u), cv = cos(v), sv = sin(v);
    double r = d->major_radius + d->minor_radius * cv;
    dst->positions[3 * i + 0] = (float)(r * cu);
    dst->positions[3 * i + 1] = (float)(d->minor_radius * sv);
    dst->positions[3 * i + 2] = (float)(-r * su);
    if (dst->normals) {
        dst->normals[3 * i + 0] = (float)(cv * cu);
        dst->normals[3 * i + 1] = (float)sv;
        dst->normals[3 * i + 2] = (float)(-cv * su);
    }
    if (dst->texcoords) {
        dst->texcoords[2 * i + 0] = (float)ring / (float)d->rings;
        dst->texcoords[2 * i + 1] = (float)side / (float)d->sides;
    }
}

adv_shape_counts adv_shape_torus_build(const adv_shape_buffers* dst, const adv_torus_desc* desc)
{
    ADV_ASSERT(dst && dst->positions && dst->indices);
    adv_torus_desc d = torus_defaults(desc);
    adv_shape_counts need = adv_shape_torus_bound(&d);
    ADV_ASSERT(dst->vertex_capacity >= need.vertices && dst->index_capacity >= need.indices);

    uint32_t cols = d.sides + 1;
    for (uint32_t ring = 0; ring <= d.rings; ring++)
        for (uint32_t side = 0; side <= d.sides; side++)
            torus_vertex(dst, (size_t)ring * cols + side, &d, ring, side);

    /* u runs counter-clockwise seen from +y (z = -sin u) and v goes outward then up, so
     * (ring, side) -> (ring+1, side) -> (ring, side+1) winds counter-clockwise outside. */
    size_t k = 0;
    for (uint32_t ring = 0; ring < d.rings; ring++) {
        for (uint32_t side = 0; side < d.sides; side++) {
            uint32_t a = ring * cols + side, b = (ring + 1) * cols + side;
            dst->indices[k++] = a;
            dst->indices[k++] = b;
            dst->indices[k++] = a + 1;
            dst->indices[k++] = a + 1;
            dst->indices[k++] = b;
            dst->indices[k++] = b + 1;
        }
    }
    return need;
}

static adv_sphere_desc sphere_defaults(const adv_sphere_desc* in)
{
    adv_sphere_desc d = in ? *in : (adv_sphere_desc){ 0 };
    if (d.radius <= 0.0f)
        d.radius = 1.0f;
    if (d.slices == 0)
        d.slices = 32;
    if (d.stacks == 0)
        d.stacks = 16;
    ADV_ASSERT(d.slices >= 3 && d.stacks >= 2);
    ADV_ASSERT(d.slices < 65536 && d.stacks < 65536);
    return d;
}

adv_shape_counts adv_shape_sphere_bound(const adv_sphere_desc* desc)
{
    adv_sphere_desc d = sphere_defaults(desc);
    /* One vertex per slice at each pole, and stacks - 1 rings of slices + 1 (the seam
     * repeats the first column for texcoords). */
    size_t vertices = 2 * (size_t)d.slices + (size_t)(d.stacks - 1) * (d.slices + 1);
    ADV_ASSERT(vertices <= UINT32_MAX);
    return (adv_shape_counts){ .vertices = vertices,
                               .indices = (size_t)d.slices * (d.stacks - 1) * 6 };
}

/* Vertex i on the unit sphere at y = -cos(phi), ring radius sin(phi), angle u around y. */
static void sphere_vertex(const adv_shape_buffers* dst, size_t i, float radius, double cos_phi,
                          double sin_phi, double u, float s, float t)
{
    double n[3] = { sin_phi * cos(u), -cos_phi, -sin_phi * sin(u) };
    for (int k = 0; k < 3; k++) {
        dst->positions[3 * i + k] = (float)(radius * n[k]);
        if (dst->normals)
            dst->normals[3 * i + k] = (float)n[k];
    }
    if (dst->texcoords) {
        dst->texcoords[2 * i + 0] = s;
        dst->texcoords[2 * i + 1] = t;
    }
}

static void sphere_vertices(const adv_shape_buffers* dst, const adv_sphere_desc* d)
{
    uint32_t cols = d->slices + 1;
    size_t north = d->slices + (size_t)(d->stacks - 1) * cols;
    for (uint32_t i = 0; i < d->slices; i++) {
        /* u = 0 at the poles: sin(phi) = 0 there, so every pole copy is bit-identical. */
        float s = ((float)i + 0.5f) / (float)d->slices;
        sphere_vertex(dst, i, d->radius, 1.0, 0.0, 0.0, s, 0.0f);
        sphere_vertex(dst, north + i, d->radius, -1.0, 0.0, 0.0, s, 1.0f);
    }
    for (uint32_t j = 1; j < d->stacks; j++) {
        double phi = M_PI * j / d->stacks;
        for (uint32_t i = 0; i <= d->slices; i++) {
            /* Exact 0 at both ends of the ring so the seam copies are bit-identical. */
            double u = i == d->slices ? 0.0 : 2.0 * M_PI * i / d->slices;
            sphere_vertex(dst, d->slices + (size_t)(j - 1) * cols + i, d->radius, cos(phi),
                          sin(phi), u, (float)i / (float)d->slices, (float)j / (float)d->stacks);
        }
    }
}

adv_shape_counts adv_shape_sphere_build(const adv_shape_buffers* dst, const adv_sphere_desc* desc)
{
    ADV_ASSERT(dst && dst->positions && dst->indices);
    adv_sphere_desc d = sphere_defaults(desc);
    adv_shape_counts need = adv_shape_sphere_bound(&d);
    ADV_ASSERT(dst->vertex_capacity >= need.vertices && dst->index_capacity >= need.indices);
    sphere_vertices(dst, &d);

    /* u runs counter-clockwise seen from +y and rings go south to north, so around-then-up,
     * (j, i) -> (j, i+1) -> (j+1, i), winds counter-clockwise outside. The caps keep the one
     * non-degenerate triangle of that quad. */
    uint32_t n = d.slices, cols = n + 1;
    uint32_t ring1 = n, last = n + (d.stacks - 2) * cols, north = n + (d.stacks - 1) * cols;
    size_t k = 0;
    for (uint32_t i = 0; i < n; i++) {
        dst->indices[k++] = i;
        dst->indices[k++] = ring1 + i + 1;
        dst->indices[k++] = ring1 + i;
    }
    for (uint32_t j = 0; j + 2 < d.stacks; j++) {
        for (uint32_t i = 0; i < n; i++) {
            uint32_t a = ring1 + j * cols + i, c = a + cols;
            dst->indices[k++] = a;
            dst->indices[k++] = a + 1;
            dst->indices[k++] = c;
            dst->indices[k++] = a + 1;
            dst->indices[k++] = c + 1;
            dst->indices[k++] = c;
        }
    }
    for (uint32_t i = 0; i < n; i++) {
        dst->indices[k++] = last + i;
        dst->indices[k++] = last + i + 1;
        dst->indices[k++] = north + i;
    }
    ADV_ASSERT(k == need.indices);
    return need;
}
