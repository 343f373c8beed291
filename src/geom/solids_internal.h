/* advgl_geom: the closedness test with its allocation failure told apart (solids.c; not
 * installed). adv_mesh_is_closed answers false when its scratch cannot be allocated; the
 * scene loader, which must fail cleanly instead, uses this. */
#ifndef ADVGL_GEOM_SOLIDS_INTERNAL_H
#define ADVGL_GEOM_SOLIDS_INTERNAL_H

#include <advgl/solids.h>

/* *closed = adv_mesh_is_closed(m); ADV_ERR_OUT_OF_MEMORY (logged) when the scratch (from
 * m->allocator) cannot be had, *closed false then. */
adv_result adv__mesh_closed(const adv_mesh* m, bool* closed);

#endif /* ADVGL_GEOM_SOLIDS_INTERNAL_H */
