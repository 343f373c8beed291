/* advgl_gl: the red/cyan anaglyph of a stereo rig (course 4.1); see advgl/stereo_gl.h. */
#include <advgl/stereo_gl.h>

#include "internal.h"

adv_result adv_stereo_anaglyph_draw(const adv_stereo_desc* rig, const adv_anaglyph_desc* desc)
{
    ADV_ASSERT(rig && desc && desc->draw);
    /* 1. Both views first: an invalid rig draws nothing. */
    adv_stereo_view views[ADV_STEREO_EYE_COUNT];
    for (int eye = 0; eye < ADV_STEREO_EYE_COUNT; eye++) {
        adv_result r = adv_stereo_eye_compute(&views[eye], (adv_stereo_eye)eye, rig);
        if (r != ADV_OK)
            return r;
    }
    adv__gl_state saved;
    adv__gl_state_save(&saved);
    /* 2. The left eye into red. */
    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
    desc->draw(desc->user, ADV_STEREO_LEFT, &views[ADV_STEREO_LEFT]);
    /* 3. Its depth cleared (the clear obeys the depth write mask). */
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDepthMask(saved.depth_mask);
    /* 4. The right eye into green and blue. */
    glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
    desc->draw(desc->user, ADV_STEREO_RIGHT, &views[ADV_STEREO_RIGHT]);
    /* 5. The caller's masks and the rest. */
    adv__gl_state_restore(&saved);
    return ADV_OK;
}
