/* 3D textures (course 5.16): solid wood and marble from advgl/noise.h's 3D noise, and
 * functions of three variables sampled into tables. The formulas are in
 * include/advgl/solid_texture.h. */
#include <advgl/noise.h>
#include <advgl/solid_texture.h>

#include <math.h>

#define PI 3.14159265358979323846
enum { MAX_SIZE = 1024, DEFAULT_SIZE = 64, DEFAULT_TABLE = 32 };

static adv_result bad(const char* fn, const char* field, double value, const char* why)
{
    adv_logf(ADV_LOG_ERROR, "%s: %s is %g, %s", fn, field, value, why);
    return ADV_ERR_INVALID_ARGUMENT;
}

adv_result adv_solid_check(const adv_solid_desc* d, const char* fn)
{
    ADV_ASSERT(d && fn);
    if ((unsigned)d->material >= ADV_SOLID_MATERIAL_COUNT)
        return bad(fn, "material", d->material, "not an adv_solid_material");
    if (d->size > MAX_SIZE)
        return bad(fn, "size", d->size, "but it must be 0 (default 64) .. 1024");
    const double v[6] = { d->pith_x, d->pith_y, d->rings, d->wander, d->veins, d->turbulence };
    const char* const names[6] = { "pith_x", "pith_y", "rings", "wander", "veins", "turbulence" };
    for (int i = 0; i < 6; i++)
        if (!isfinite(v[i]) || (i >= 2 && v[i] < 0))
            return bad(fn, names[i], v[i], i >= 2 ? "but it must be finite and >= 0"
                                                  : "but it must be finite");
    for (int i = 0; i < 3; i++)
        if (!(d->light[i] >= 0 && d->light[i] <= 1) || !(d->dark[i] >= 0 && d->dark[i] <= 1))
            return bad(fn, "light/dark", !(d->light[i] >= 0 && d->light[i] <= 1) ? d->light[i]
                                                                                  : d->dark[i],
                       "but colours must be within [0, 1]");
    return ADV_OK;
}

static double smooth(double a, double b, double x)
{
    double t = (x - a) / (b - a);
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    return t * t * (3 - 2 * t);
}

static void mix3(float out[3], const float a[3], const float b[3], double t)
{
    for (int i = 0; i < 3; i++)
        out[i] = (float)(a[i] + (b[i] - a[i]) * t);
}

static const float* colour_or(const float c[3], const float* fallback)
{
    return c[0] == 0 && c[1] == 0 && c[2] == 0 ? fallback : c;
}

static void wood(const adv_solid_desc* d, double x, double y, double z, float rgb[3])
{
    static const float early[3] = { 0.82f, 0.62f, 0.38f }, late[3] = { 0.47f, 0.27f, 0.12f };
    const double rings = d->rings > 0 ? d->rings : 7, wander = d->wander > 0 ? d->wander : 0.6;
    const adv_fbm_desc fbm = { .octaves = 2, .seed = d->seed };
    /* the rings: radius from the pith, moved by slow noise (slower along the grain, z) */
    const double n = adv_fbm3(1.6 * x, 1.6 * y, 0.4 * z, &fbm);
    const double r = hypot(x - d->pith_x, y - d->pith_y) * rings + wander * n;
    const double ring = r - floor(r);
    /* earlywood darkens slowly, then the thin latewood band, ending abruptly */
    const double dark = 0.25 * smooth(0.0, 0.75, ring) + 0.75 * smooth(0.72, 0.94, ring) *
                                                             (1 - smooth(0.96, 1.0, ring));
    mix3(rgb, colour_or(d->light, early), colour_or(d->dark, late), dark);
    /* the grain: fine streaks along z */
    const double g = adv_gradient_noise3(20 * x + 17.0 * d->seed, 20 * y, 2 * z);
    const double shade = 1 - 0.12 * (0.5 + 0.5 * g);
    for (int i = 0; i < 3; i++)
        rgb[i] *= (float)shade;
}

static void marble(const adv_solid_desc* d, double x, double y, double z, float rgb[3])
{
    static const float white[3] = { 0.93f, 0.92f, 0.89f }, vein[3] = { 0.22f, 0.25f, 0.28f };
    const double veins = d->veins > 0 ? d->veins : 2.5;
    const double turb = d->turbulence > 0 ? d->turbulence : 0.9;
    const adv_fbm_desc f = { .octaves = 3, .seed = d->seed };
    const double t = adv_turbulence3(1.7 * x, 1.7 * y, 1.7 * z, &f);
    const double s = sin(PI * (veins * (x + 0.35 * y) + 2 * turb * t));
    /* dark where the sine crosses zero, with a soft halo; the white mottled by fBm */
    const double v = pow(1 - fabs(s), 14) * 0.8 + pow(1 - fabs(s), 4) * 0.25;
    const adv_fbm_desc m = { .octaves = 1, .seed = d->seed + 1 };
    const double mottle = 1 - 0.06 * (0.5 + 0.5 * adv_fbm3(6 * x, 6 * y, 6 * z, &m));
    float base[3];
    const float* w = colour_or(d->light, white);
    for (int i = 0; i < 3; i++)
        base[i] = (float)(w[i] * mottle);
    mix3(rgb, base, colour_or(d->dark, vein), v);
}

void adv_solid_color(const adv_solid_desc* d, double x, double y, double z, float rgb[3])
{
    ADV_ASSERT(d && rgb);
    if (d->material == ADV_SOLID_MARBLE)
        marble(d, x, y, z, rgb);
    else
        wood(d, x, y, z, rgb);
}

void adv_image_slices_deinit(adv_image* images, size_t count)
{
    ADV_ASSERT(images || count == 0);
    for (size_t i = 0; i < count; i++)
        adv_image_deinit(&images[i]);
}

/* Allocate count images of w x h, or none. */
static adv_result slices_init(adv_image* s, size_t count, uint32_t w, uint32_t h, uint32_t ch,
                              adv_pixel_type type)
{
    for (size_t k = 0; k < count; k++) {
        adv_result r = adv_image_init(&s[k], w, h, ch, type, NULL);
        if (r != ADV_OK) {
            adv_image_slices_deinit(s, k);
            return r;
        }
    }
    return ADV_OK;
}

adv_result adv_solid_slices_build(adv_image* slices, const adv_solid_desc* d)
{
    ADV_ASSERT(slices && d);
    adv_result r = adv_solid_check(d, "adv_solid_slices_build");
    if (r != ADV_OK)
        return r;
    const uint32_t n = d->size ? d->size : DEFAULT_SIZE;
    r = slices_init(slices, n, n, n, 3, ADV_PIXEL_U8);
    if (r != ADV_OK)
        return r;
    for (uint32_t k = 0; k < n; k++)
        for (uint32_t j = 0; j < n; j++) {
            uint8_t* row = adv_image_row_u8(&slices[k], j);
            for (uint32_t i = 0; i < n; i++) {
                float c[3];
                adv_solid_color(d, (i + 0.5) / n, (j + 0.5) / n, (k + 0.5) / n, c);
                for (int ch = 0; ch < 3; ch++)
                    row[3 * i + ch] = (uint8_t)lrintf(fminf(fmaxf(c[ch], 0), 1) * 255);
            }
        }
    return ADV_OK;
}

/* ---- tables ---------------------------------------------------------------------------------- */

typedef struct table_shape {
    uint32_t n[3];
    double min[3], max[3];
} table_shape;

static adv_result table_shape_of(const adv_table3_desc* d, const char* fn, table_shape* t)
{
    bool unit = true;
    for (int a = 0; a < 3; a++)
        unit = unit && d->min[a] == 0 && d->max[a] == 0;
    static const char* const names[3] = { "size[0]", "size[1]", "size[2]" };
    for (int a = 0; a < 3; a++) {
        t->n[a] = d->size[a] ? d->size[a] : DEFAULT_TABLE;
        if (t->n[a] < 2 || t->n[a] > MAX_SIZE)
            return bad(fn, names[a], d->size[a], "but it must be 0 (default 32) or 2 .. 1024");
        t->min[a] = unit ? 0 : d->min[a];
        t->max[a] = unit ? 1 : d->max[a];
        if (!isfinite(t->min[a]) || !isfinite(t->max[a]) || !(t->min[a] < t->max[a]))
            return bad(fn, "max", t->max[a], "but the domain needs finite min < max on each axis");
    }
    return ADV_OK;
}

static double sample_at(const table_shape* t, int axis, double i)
{
    return t->min[axis] + i * (t->max[axis] - t->min[axis]) / (t->n[axis] - 1);
}

adv_result adv_table3_build(adv_image* slices, adv_table3_fn f, void* user,
                            const adv_table3_desc* d)
{
    ADV_ASSERT(slices && f && d);
    table_shape t;
    adv_result r = table_shape_of(d, "adv_table3_build", &t);
    if (r != ADV_OK)
        return r;
    r = slices_init(slices, t.n[2], t.n[0], t.n[1], 1, ADV_PIXEL_F32);
    if (r != ADV_OK)
        return r;
    for (uint32_t k = 0; k < t.n[2]; k++)
        for (uint32_t j = 0; j < t.n[1]; j++) {
            float* row = adv_image_row_f32(&slices[k], j);
            for (uint32_t i = 0; i < t.n[0]; i++) {
                const double v = f(sample_at(&t, 0, i), sample_at(&t, 1, j), sample_at(&t, 2, k),
                                   user);
                if (!isfinite(v)) {
                    adv_image_slices_deinit(slices, t.n[2]);
                    adv_logf(ADV_LOG_ERROR,
                             "adv_table3_build: f is %g at sample (%u, %u, %u), not finite", v, i,
                             j, k);
                    return ADV_ERR_INVALID_ARGUMENT;
                }
                row[i] = (float)v;
            }
        }
    return ADV_OK;
}

void adv_table3_texgen_planes(const adv_table3_desc* d, float planes[3][4])
{
    ADV_ASSERT(d && planes);
    table_shape t;
    adv_result r = table_shape_of(d, "adv_table3_texgen_planes", &t);
    ADV_ASSERT(r == ADV_OK);
    (void)r;
    for (int a = 0; a < 3; a++) {
        const double scale = (t.n[a] - 1) / ((t.max[a] - t.min[a]) * t.n[a]);
        for (int c = 0; c < 4; c++)
            planes[a][c] = 0;
        planes[a][a] = (float)scale;
        planes[a][3] = (float)(0.5 / t.n[a] - t.min[a] * scale);
    }
}

double adv_table3_error_bound(adv_table3_fn f, void* user, const adv_table3_desc* d)
{
    ADV_ASSERT(f && d);
    table_shape t;
    adv_result r = table_shape_of(d, "adv_table3_error_bound", &t);
    ADV_ASSERT(r == ADV_OK);
    (void)r;
    double h[3], worst[3] = { 0, 0, 0 };
    uint32_t m[3];
    for (int a = 0; a < 3; a++) {
        h[a] = (t.max[a] - t.min[a]) / (t.n[a] - 1);
        m[a] = 4 * (t.n[a] - 1);
    }
    for (uint32_t k = 0; k <= m[2]; k++)
        for (uint32_t j = 0; j <= m[1]; j++)
            for (uint32_t i = 0; i <= m[0]; i++) {
                double p[3] = { t.min[0] + i * h[0] / 4, t.min[1] + j * h[1] / 4,
                                t.min[2] + k * h[2] / 4 };
                const double c = f(p[0], p[1], p[2], user);
                for (int a = 0; a < 3; a++) {
                    const double e = h[a] / 8; /* the difference step */
                    double lo[3] = { p[0], p[1], p[2] }, hi[3] = { p[0], p[1], p[2] };
                    lo[a] -= e, hi[a] += e;
                    const double second =
                        (f(lo[0], lo[1], lo[2], user) - 2 * c + f(hi[0], hi[1], hi[2], user)) /
                        (e * e);
                    worst[a] = fmax(worst[a], fabs(second));
                }
            }
    return (h[0] * h[0] * worst[0] + h[1] * h[1] * worst[1] + h[2] * h[2] * worst[2]) / 8;
}

double adv_point_light_intensity(double x, double y, double z, void* light)
{
    ADV_ASSERT(light);
    const adv_point_light* L = light;
    const double dx = x - L->position[0], dy = y - L->position[1], dz = z - L->position[2];
    return 1 / (L->constant + L->quadratic * (dx * dx + dy * dy + dz * dz));
}
