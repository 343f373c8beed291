/* Billboard matrices and the back-to-front sort (advgl/billboard.h). Frames are computed in
 * double so the normal meets the eye to float precision. */
#include <advgl/billboard.h>

#include "vec3_internal.h"

#include <math.h>
#include <stdlib.h>

/* v minus its component along the unit vector u. */
static void reject3(double out[3], const double v[3], const double u[3])
{
    double k = adv__dot3(v, u);
    out[0] = v[0] - k * u[0], out[1] = v[1] - k * u[1], out[2] = v[2] - k * u[2];
}

/* Row i of the view's rotation: the eye's x (0), y (1) or z (2) axis in world space. */
static void view_axis(double out[3], const float view[16], int i)
{
    out[0] = view[i], out[1] = view[4 + i], out[2] = view[8 + i];
}

static void eye_of(double eye[3], const float view[16])
{
    for (int j = 0; j < 3; j++)
        eye[j] = -((double)view[4 * j] * view[12] + (double)view[4 * j + 1] * view[13] +
                   (double)view[4 * j + 2] * view[14]);
}

void adv_billboard_eye(float eye[3], const float view[16])
{
    ADV_ASSERT(eye && view);
    double e[3];
    eye_of(e, view);
    eye[0] = (float)e[0], eye[1] = (float)e[1], eye[2] = (float)e[2];
}

void adv_billboard_matrix(float out[16], const float view[16], const float center[3],
                          const adv_billboard_desc* desc)
{
    ADV_ASSERT(out && view && center);
    adv_billboard_desc d = desc ? *desc : (adv_billboard_desc){ 0 };
    ADV_ASSERT((unsigned)d.kind < ADV_BILLBOARD_KIND_COUNT);
    double right[3], up[3], n[3];
    double axis[3] = { d.axis[0], d.axis[1], d.axis[2] };
    if (!adv__normalize3(axis))
        axis[0] = 0, axis[1] = 1, axis[2] = 0;
    double to_eye[3];
    eye_of(to_eye, view);
    for (int i = 0; i < 3; i++)
        to_eye[i] -= center[i];
    double screen_up[3], screen_back[3];
    view_axis(screen_up, view, 1);
    view_axis(screen_back, view, 2);
    switch (d.kind) {
    case ADV_BILLBOARD_SCREEN:
        view_axis(right, view, 0);
        view_axis(up, view, 1);
        view_axis(n, view, 2);
        break;
    case ADV_BILLBOARD_CYLINDRICAL:
        up[0] = axis[0], up[1] = axis[1], up[2] = axis[2];
        reject3(n, to_eye, up);
        if (!adv__normalize3(n)) { /* the eye on the axis: face the screen's back axis */
            reject3(n, screen_back, up);
            if (!adv__normalize3(n))
                reject3(n, screen_up, up), adv__normalize3(n);
        }
        adv__cross3(right, up, n);
        break;
    default: /* ADV_BILLBOARD_SPHERICAL */
        n[0] = to_eye[0], n[1] = to_eye[1], n[2] = to_eye[2];
        if (!adv__normalize3(n))
            n[0] = screen_back[0], n[1] = screen_back[1], n[2] = screen_back[2];
        reject3(up, axis, n);
        if (!adv__normalize3(up)) { /* looking along the axis: the screen's up instead */
            reject3(up, screen_up, n);
            if (!adv__normalize3(up))
                reject3(up, screen_back, n), adv__normalize3(up);
        }
        adv__cross3(right, up, n);
        break;
    }
    double w = d.width > 0 ? d.width : 1.0, h = d.height > 0 ? d.height : 1.0;
    double px = 0.5, py = d.pivot == ADV_BILLBOARD_PIVOT_BOTTOM ? 0.0 : 0.5;
    for (int i = 0; i < 3; i++) {
        out[i] = (float)(right[i] * w);
        out[4 + i] = (float)(up[i] * h);
        out[8 + i] = (float)n[i];
        out[12 + i] = (float)(center[i] - right[i] * w * px - up[i] * h * py);
    }
    out[3] = out[7] = out[11] = 0.0f;
    out[15] = 1.0f;
}

void adv_billboard_matrices(float* dst, const float* centers, size_t count, const float view[16],
                            const adv_billboard_desc* desc)
{
    ADV_ASSERT(count == 0 || (dst && centers));
    for (size_t i = 0; i < count; i++)
        adv_billboard_matrix(dst + 16 * i, view, centers + 3 * i, desc);
}

typedef struct depth_key {
    double depth; /* -z in eye space: larger is farther */
    uint32_t index;
} depth_key;

static int farthest_first(const void* pa, const void* pb)
{
    const depth_key *a = pa, *b = pb;
    if (a->depth != b->depth)
        return a->depth > b->depth ? -1 : 1;
    return (a->index > b->index) - (a->index < b->index);
}

adv_result adv_billboard_sort(uint32_t* order, const float* centers, size_t count,
                              const float view[16], const adv_allocator* allocator)
{
    ADV_ASSERT(view && (count == 0 || (order && centers)));
    ADV_ASSERT(count <= UINT32_MAX);
    if (count == 0)
        return ADV_OK;
    depth_key* keys = adv_calloc(allocator, count, sizeof *keys);
    if (!keys) {
        adv_logf(ADV_LOG_ERROR, "adv_billboard_sort: out of memory for %zu billboards", count);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    for (size_t i = 0; i < count; i++) {
        const float* c = centers + 3 * i;
        keys[i].depth = -((double)view[2] * c[0] + (double)view[6] * c[1] +
                          (double)view[10] * c[2] + view[14]);
        keys[i].index = (uint32_t)i;
    }
    qsort(keys, count, sizeof *keys, farthest_first);
    for (size_t i = 0; i < count; i++)
        order[i] = keys[i].index;
    adv_free(allocator, keys);
    return ADV_OK;
}
