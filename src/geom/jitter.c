/* advgl_geom: jitter tables and jittered projections (see advgl/jitter.h). */
#include <advgl/jitter.h>

#include <advgl/matrix_stack.h>

#include <math.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* The Red Book's table 10-5 gives sample positions in [0, 1] from the pixel's lower left
 * corner; P() makes them offsets from the centre. The decimals are typed as published. */
#define P(x, y)                                                                                    \
    {                                                                                              \
        (float)((x)-0.5), (float)((y)-0.5)                                                         \
    }

static const adv_jitter j2[] = { P(0.25, 0.75), P(0.75, 0.25) };

/* The published 3-sample positions do not average to the pixel centre: their mean is
 * (0.5033922616, 0.4984633906). Subtracting the mean instead of 0.5 makes the pattern
 * unbiased (mean zero), which is what averaging the passes assumes. Every other table's
 * decimals already average to 0.5 within 1e-9. */
#define J3_MEAN_X ((0.5033922635 + 0.7806016275 + 0.2261828938) / 3.0)
#define J3_MEAN_Y ((0.8317967229 + 0.2504380877 + 0.4131553612) / 3.0)
#define P3(x, y)                                                                                   \
    {                                                                                              \
        (float)((x)-J3_MEAN_X), (float)((y)-J3_MEAN_Y)                                             \
    }
static const adv_jitter j3[] = {
    P3(0.5033922635, 0.8317967229),
    P3(0.7806016275, 0.2504380877),
    P3(0.2261828938, 0.4131553612),
};

static const adv_jitter j4[] = { P(0.375, 0.25), P(0.125, 0.75), P(0.875, 0.25), P(0.625, 0.75) };

static const adv_jitter j5[] = { P(0.5, 0.5), P(0.3, 0.1), P(0.7, 0.9), P(0.9, 0.3), P(0.1, 0.7) };

static const adv_jitter j6[] = {
    P(0.4646464646, 0.4646464646), P(0.1313131313, 0.7979797979), P(0.5353535353, 0.8686868686),
    P(0.8686868686, 0.5353535353), P(0.7979797979, 0.1313131313), P(0.2020202020, 0.2020202020),
};

static const adv_jitter j8[] = {
    P(0.5625, 0.4375), P(0.0625, 0.9375), P(0.3125, 0.6875), P(0.6875, 0.8125),
    P(0.8125, 0.1875), P(0.9375, 0.5625), P(0.4375, 0.0625), P(0.1875, 0.3125),
};

static const adv_jitter j9[] = {
    P(0.5, 0.5),
    P(0.1666666666, 0.9444444444),
    P(0.5, 0.1666666666),
    P(0.5, 0.8333333333),
    P(0.1666666666, 0.2777777777),
    P(0.8333333333, 0.3888888888),
    P(0.1666666666, 0.6111111111),
    P(0.8333333333, 0.7222222222),
    P(0.8333333333, 0.0555555555),
};

/* The last x is printed with one digit fewer in the Red Book; it is kept as printed. */
static const adv_jitter j12[] = {
    P(0.4166666666, 0.625), P(0.9166666666, 0.875), P(0.25, 0.375),         P(0.4166666666, 0.125),
    P(0.75, 0.125),         P(0.0833333333, 0.125), P(0.75, 0.625),         P(0.25, 0.875),
    P(0.5833333333, 0.375), P(0.9166666666, 0.375), P(0.0833333333, 0.625), P(0.583333333, 0.875),
};

static const adv_jitter j16[] = {
    P(0.375, 0.4375), P(0.625, 0.0625), P(0.875, 0.1875), P(0.125, 0.0625),
    P(0.375, 0.6875), P(0.875, 0.4375), P(0.625, 0.5625), P(0.375, 0.9375),
    P(0.625, 0.3125), P(0.125, 0.5625), P(0.125, 0.8125), P(0.375, 0.1875),
    P(0.875, 0.9375), P(0.875, 0.6875), P(0.125, 0.3125), P(0.625, 0.8125),
};

#define TABLE(t)                                                                                   \
    {                                                                                              \
        t, sizeof t / sizeof t[0]                                                                  \
    }
static const struct {
    const adv_jitter* samples;
    size_t count;
} tables[] = {
    TABLE(j2), TABLE(j3), TABLE(j4),  TABLE(j5),  TABLE(j6),
    TABLE(j8), TABLE(j9), TABLE(j12), TABLE(j16),
};

const adv_jitter* adv_jitter_table(int samples, size_t* count)
{
    for (size_t i = 0; i < sizeof tables / sizeof tables[0]; i++) {
        if (samples > 0 && tables[i].count == (size_t)samples) {
            if (count)
                *count = tables[i].count;
            return tables[i].samples;
        }
    }
    if (count)
        *count = 0;
    return NULL;
}

static void check_desc(const adv_jitter_desc* d)
{
    ADV_ASSERT(d);
    ADV_ASSERT(d->width > 0 && d->height > 0);
}

static bool has_eye_offset(const adv_jitter_desc* d) { return d->eyedx != 0.0 || d->eyedy != 0.0; }

void adv_jitter_frustum(mat4 proj, mat4 eye_shift, double left, double right, double bottom,
                        double top, double znear, double zfar, const adv_jitter_desc* desc)
{
    ADV_ASSERT(proj);
    check_desc(desc);
    /* One pixel is (right - left) / width on the near plane; moving the window the other way
     * moves the image by +pixdx pixels. */
    double dx = -(desc->pixdx * (right - left) / desc->width);
    double dy = -(desc->pixdy * (top - bottom) / desc->height);
    if (has_eye_offset(desc)) {
        /* The eye moves by eyedx; shearing the window back by eyedx scaled from the focus
         * plane to the near plane keeps the focus plane where it was. */
        ADV_ASSERT(desc->focus > 0.0);
        dx -= desc->eyedx * znear / desc->focus;
        dy -= desc->eyedy * znear / desc->focus;
    }
    /* With no offset dx is -0.0 and left + dx == left, so the frustum is bit-identical. */
    adv_matrix_frustum(proj, left + dx, right + dx, bottom + dy, top + dy, znear, zfar);
    if (!eye_shift)
        return;
    if (has_eye_offset(desc))
        adv_matrix_translate(eye_shift, (float)-desc->eyedx, (float)-desc->eyedy, 0.0f);
    else
        adv_matrix_identity(eye_shift);
}

void adv_jitter_perspective(mat4 proj, mat4 eye_shift, double fovy_degrees, double aspect,
                            double znear, double zfar, const adv_jitter_desc* desc)
{
    ADV_ASSERT(fovy_degrees > 0.0 && fovy_degrees < 180.0 && aspect > 0.0);
    /* The same bounds as adv_matrix_perspective computes, so no offset gives its matrix. */
    double top = znear * tan(fovy_degrees * (M_PI / 360.0));
    double right = top * aspect;
    adv_jitter_frustum(proj, eye_shift, -right, right, -top, top, znear, zfar, desc);
}

void adv_jitter_ortho(mat4 proj, double left, double right, double bottom, double top, double znear,
                      double zfar, const adv_jitter_desc* desc)
{
    ADV_ASSERT(proj);
    check_desc(desc);
    ADV_ASSERT(!has_eye_offset(desc));
    double dx = -(desc->pixdx * (right - left) / desc->width);
    double dy = -(desc->pixdy * (top - bottom) / desc->height);
    adv_matrix_ortho(proj, left + dx, right + dx, bottom + dy, top + dy, znear, zfar);
}
