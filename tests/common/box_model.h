/*
 * box_model.h -- the model matrix that takes advgl/solids.h's cube, [-1, 1]^3, to the axis-
 * aligned box [lo, hi]: how the GL tests place the boxes their analytic references know as
 * corners. Test-only code.
 */
#ifndef BOX_MODEL_H
#define BOX_MODEL_H

#include <cglm/cglm.h>

static inline void box_model(mat4 m, const double lo[3], const double hi[3])
{
    glm_translate_make(m, (vec3){ (float)(lo[0] + hi[0]) / 2, (float)(lo[1] + hi[1]) / 2,
                                  (float)(lo[2] + hi[2]) / 2 });
    glm_scale(m, (vec3){ (float)(hi[0] - lo[0]) / 2, (float)(hi[1] - lo[1]) / 2,
                         (float)(hi[2] - lo[2]) / 2 });
}

#endif /* BOX_MODEL_H */
