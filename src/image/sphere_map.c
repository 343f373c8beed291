/* advgl_image: sphere-map and cube-map coordinates, a sphere map from six cube faces (see
 * advgl/sphere_map.h). */
#include <advgl/sphere_map.h>

#include <math.h>

/* ---- sphere-map coordinates --------------------------------------------------------------- */

bool adv_sphere_map_coord(double st[2], const double r[3])
{
    ADV_ASSERT(st && r);
    double len = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    ADV_ASSERT(len > 0.0 && isfinite(len));
    double x = r[0] / len, y = r[1] / len, z = r[2] / len;
    double m = 2.0 * sqrt(x * x + y * y + (z + 1.0) * (z + 1.0));
    if (m == 0.0) { /* -z: every point of the rim */
        st[0] = 1.0;
        st[1] = 0.5;
        return false;
    }
    st[0] = x / m + 0.5;
    st[1] = y / m + 0.5;
    return true;
}

/* R for the disc point (x, y) = (2s - 1, 2t - 1): the view ray (0, 0, -1) reflected in the
 * ball's normal (x, y, sqrt(1 - x^2 - y^2)); -z outside the disc. */
static bool disc_direction(double r[3], double x, double y)
{
    double rr = x * x + y * y;
    if (rr > 1.0) {
        r[0] = 0.0, r[1] = 0.0, r[2] = -1.0;
        return false;
    }
    double nz = sqrt(1.0 - rr);
    r[0] = 2.0 * nz * x;
    r[1] = 2.0 * nz * y;
    r[2] = 2.0 * nz * nz - 1.0;
    return true;
}

bool adv_sphere_map_direction(double r[3], double s, double t)
{
    ADV_ASSERT(r);
    return disc_direction(r, 2.0 * s - 1.0, 2.0 * t - 1.0);
}

void adv_sphere_map_eye_to_world(float out[16], const float view[16])
{
    ADV_ASSERT(out && view);
    for (int c = 0; c < 4; c++)
        for (int k = 0; k < 4; k++) /* out[c][k] = view[k][c] in the upper 3x3 */
            out[c * 4 + k] = (c < 3 && k < 3) ? view[k * 4 + c] : (c == k ? 1.0f : 0.0f);
}

/* ---- cube-map faces ------------------------------------------------------------------------ */

/* Table 3.21 as axes: a point of face f is major + sc * S + tc * T (|sc|, |tc| <= 1). */
static const struct face_axes {
    double major[3], s[3], t[3];
} axes[ADV_CUBE_FACE_COUNT] = {
    [ADV_CUBE_POSITIVE_X] = { { 1, 0, 0 }, { 0, 0, -1 }, { 0, -1, 0 } },
    [ADV_CUBE_NEGATIVE_X] = { { -1, 0, 0 }, { 0, 0, 1 }, { 0, -1, 0 } },
    [ADV_CUBE_POSITIVE_Y] = { { 0, 1, 0 }, { 1, 0, 0 }, { 0, 0, 1 } },
    [ADV_CUBE_NEGATIVE_Y] = { { 0, -1, 0 }, { 1, 0, 0 }, { 0, 0, -1 } },
    [ADV_CUBE_POSITIVE_Z] = { { 0, 0, 1 }, { 1, 0, 0 }, { 0, -1, 0 } },
    [ADV_CUBE_NEGATIVE_Z] = { { 0, 0, -1 }, { -1, 0, 0 }, { 0, -1, 0 } },
};

const char* adv_cube_face_name(adv_cube_face face)
{
    static const char* const names[ADV_CUBE_FACE_COUNT] = { "+x", "-x", "+y", "-y", "+z", "-z" };
    ADV_ASSERT((unsigned)face < ADV_CUBE_FACE_COUNT);
    return names[face];
}

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

adv_cube_face adv_cube_face_coord(double st[2], const double r[3])
{
    ADV_ASSERT(st && r);
    double ax = fabs(r[0]), ay = fabs(r[1]), az = fabs(r[2]);
    int axis = (ax >= ay && ax >= az) ? 0 : (ay >= az ? 1 : 2);
    ADV_ASSERT(fabs(r[axis]) > 0.0);
    adv_cube_face f = (adv_cube_face)(2 * axis + (r[axis] < 0.0));
    double ma = fabs(r[axis]);
    st[0] = (dot3(r, axes[f].s) / ma + 1.0) * 0.5;
    st[1] = (dot3(r, axes[f].t) / ma + 1.0) * 0.5;
    return f;
}

void adv_cube_face_direction(double r[3], adv_cube_face face, double s, double t)
{
    ADV_ASSERT(r && (unsigned)face < ADV_CUBE_FACE_COUNT);
    const struct face_axes* a = &axes[face];
    double sc = 2.0 * s - 1.0, tc = 2.0 * t - 1.0;
    for (int k = 0; k < 3; k++)
        r[k] = a->major[k] + sc * a->s[k] + tc * a->t[k];
}

void adv_cube_face_view(float view[16], adv_cube_face face, const float eye[3])
{
    ADV_ASSERT(view && eye && (unsigned)face < ADV_CUBE_FACE_COUNT);
    const struct face_axes* a = &axes[face];
    /* Rows of the rotation: camera x = S, camera y = T, camera z = -major (it looks along
     * -z); then the translation -rotation * eye. */
    const double* rows[3] = { a->s, a->t, a->major };
    const double sign[3] = { 1.0, 1.0, -1.0 };
    for (int k = 0; k < 3; k++) {
        double tr = 0.0;
        for (int c = 0; c < 3; c++) {
            double v = sign[k] * rows[k][c];
            view[c * 4 + k] = (float)v;
            tr -= v * eye[c];
        }
        view[12 + k] = (float)tr;
    }
    view[3] = view[7] = view[11] = 0.0f;
    view[15] = 1.0f;
}

void adv_cube_face_projection(float proj[16], float znear, float zfar)
{
    ADV_ASSERT(proj && znear > 0.0f && zfar > znear);
    for (int i = 0; i < 16; i++)
        proj[i] = 0.0f;
    double n = znear, f = zfar;
    proj[0] = 1.0f; /* cot(45 degrees) */
    proj[5] = 1.0f;
    proj[10] = (float)((f + n) / (n - f));
    proj[11] = -1.0f;
    proj[14] = (float)(2.0 * f * n / (n - f));
}

/* ---- a sphere map from six faces ------------------------------------------------------------ */

/* Bilinear sample of channel c of a square face at (s, t), clamped to its edge texels. */
static double face_sample(const adv_image* face, double s, double t, uint32_t c)
{
    double n = face->width;
    double u = s * n - 0.5, v = t * n - 0.5;
    double fu = floor(u), fv = floor(v);
    double au = u - fu, av = v - fv;
    int max = (int)face->width - 1;
    int u0 = (int)fu, v0 = (int)fv;
    int x0 = u0 < 0 ? 0 : u0 > max ? max : u0;
    int x1 = u0 + 1 < 0 ? 0 : u0 + 1 > max ? max : u0 + 1;
    int y0 = v0 < 0 ? 0 : v0 > max ? max : v0;
    int y1 = v0 + 1 < 0 ? 0 : v0 + 1 > max ? max : v0 + 1;
    double a = adv_image_get(face, (uint32_t)x0, (uint32_t)y0, c);
    double b = adv_image_get(face, (uint32_t)x1, (uint32_t)y0, c);
    double d = adv_image_get(face, (uint32_t)x0, (uint32_t)y1, c);
    double e = adv_image_get(face, (uint32_t)x1, (uint32_t)y1, c);
    return (a * (1.0 - au) + b * au) * (1.0 - av) + (d * (1.0 - au) + e * au) * av;
}

static adv_result check_faces(const adv_image faces[6])
{
    const adv_image* f0 = &faces[0];
    for (int i = 0; i < ADV_CUBE_FACE_COUNT; i++) {
        const adv_image* f = &faces[i];
        if (!f->pixels || f->width != f->height || f->width != f0->width ||
            f->channels != f0->channels || f->type != f0->type) {
            adv_logf(ADV_LOG_ERROR,
                     "adv_sphere_map_from_cube: faces[%d] (%s) is %ux%u, %u channel(s) of %s; "
                     "faces[0] (+x) is %ux%u, %u channel(s) of %s (all six must be square and "
                     "alike)",
                     i, adv_cube_face_name((adv_cube_face)i), f->width, f->height, f->channels,
                     f->type == ADV_PIXEL_F32 ? "f32" : "u8", f0->width, f0->height, f0->channels,
                     f0->type == ADV_PIXEL_F32 ? "f32" : "u8");
            return ADV_ERR_INVALID_ARGUMENT;
        }
    }
    return ADV_OK;
}

adv_result adv_sphere_map_from_cube(adv_image* dst, const adv_image faces[6],
                                    const adv_sphere_map_desc* desc)
{
    ADV_ASSERT(dst && faces);
    *dst = (adv_image){ 0 };
    adv_result r = check_faces(faces);
    if (r != ADV_OK)
        return r;
    uint32_t size = desc && desc->size ? desc->size : 256;
    float to_world[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    if (desc && desc->view)
        adv_sphere_map_eye_to_world(to_world, desc->view);
    r = adv_image_init(dst, size, size, faces[0].channels, faces[0].type, NULL);
    for (uint32_t y = 0; r == ADV_OK && y < size; y++) {
        for (uint32_t x = 0; x < size; x++) {
            /* The texel centre's R (a picture: t grows upwards, row 0 on top), in world
             * space, then GL's face and texel for it. */
            double eye[3], world[3], st[2];
            disc_direction(eye, 2.0 * (x + 0.5) / size - 1.0, 1.0 - 2.0 * (y + 0.5) / size);
            for (int k = 0; k < 3; k++)
                world[k] =
                    to_world[k] * eye[0] + to_world[4 + k] * eye[1] + to_world[8 + k] * eye[2];
            adv_cube_face f = adv_cube_face_coord(st, world);
            for (uint32_t c = 0; c < dst->channels; c++)
                adv_image_set(dst, x, y, c, (float)face_sample(&faces[f], st[0], st[1], c));
        }
    }
    return r;
}

/* ---- six faces from a sphere map ------------------------------------------------------------ */

/* Bilinear sample of channel c of a sphere-map picture (row 0 on top) at (s, t), clamped to
 * its edge texels. */
static double picture_sample(const adv_image* img, double s, double t, uint32_t c)
{
    double u = s * img->width - 0.5, v = (1.0 - t) * img->height - 0.5;
    double fu = floor(u), fv = floor(v);
    double au = u - fu, av = v - fv;
    int mx = (int)img->width - 1, my = (int)img->height - 1;
    int x0 = (int)fu, y0 = (int)fv;
    int xa = x0 < 0 ? 0 : x0 > mx ? mx : x0, xb = x0 + 1 < 0 ? 0 : x0 + 1 > mx ? mx : x0 + 1;
    int ya = y0 < 0 ? 0 : y0 > my ? my : y0, yb = y0 + 1 < 0 ? 0 : y0 + 1 > my ? my : y0 + 1;
    double a = adv_image_get(img, (uint32_t)xa, (uint32_t)ya, c);
    double b = adv_image_get(img, (uint32_t)xb, (uint32_t)ya, c);
    double d = adv_image_get(img, (uint32_t)xa, (uint32_t)yb, c);
    double e = adv_image_get(img, (uint32_t)xb, (uint32_t)yb, c);
    return (a * (1.0 - au) + b * au) * (1.0 - av) + (d * (1.0 - au) + e * au) * av;
}

adv_result adv_cube_from_sphere_map(adv_image faces[6], const adv_image* sphere,
                                    const adv_cube_from_sphere_desc* desc)
{
    ADV_ASSERT(faces && sphere);
    for (int f = 0; f < ADV_CUBE_FACE_COUNT; f++)
        faces[f] = (adv_image){ 0 };
    if (!sphere->pixels || sphere->width != sphere->height || sphere->width == 0) {
        adv_logf(ADV_LOG_ERROR, "adv_cube_from_sphere_map: the sphere map is %ux%u: need a "
                 "square image", sphere->width, sphere->height);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    uint32_t size = desc && desc->size ? desc->size : (sphere->width + 1) / 2;
    float to_world[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    if (desc && desc->view)
        adv_sphere_map_eye_to_world(to_world, desc->view);
    adv_result r = ADV_OK;
    for (int f = 0; r == ADV_OK && f < ADV_CUBE_FACE_COUNT; f++) {
        adv_image* face = &faces[f];
        r = adv_image_init(face, size, size, sphere->channels, sphere->type, NULL);
        for (uint32_t y = 0; r == ADV_OK && y < size; y++) {
            for (uint32_t x = 0; x < size; x++) {
                /* the texel centre's world direction, into the map's eye space (the
                 * transpose of eye_to_world), and the sphere map there */
                double world[3], eye[3], st[2];
                adv_cube_face_direction(world, (adv_cube_face)f, (x + 0.5) / size,
                                        (y + 0.5) / size);
                for (int k = 0; k < 3; k++)
                    eye[k] = to_world[4 * k] * world[0] + to_world[4 * k + 1] * world[1] +
                             to_world[4 * k + 2] * world[2];
                adv_sphere_map_coord(st, eye);
                for (uint32_t c = 0; c < face->channels; c++)
                    adv_image_set(face, x, y, c, (float)picture_sample(sphere, st[0], st[1], c));
            }
        }
    }
    if (r != ADV_OK)
        for (int f = 0; f < ADV_CUBE_FACE_COUNT; f++)
            adv_image_deinit(&faces[f]);
    return r;
}
