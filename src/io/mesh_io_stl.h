/* advgl_io: STL -- the entry points of mesh_io_stl.c, which the dispatcher mesh_io.c calls; no
 * other format includes this (not installed; the reader and writer contracts are in
 * mesh_format.h). */
#ifndef ADVGL_IO_MESH_IO_STL_H
#define ADVGL_IO_MESH_IO_STL_H

#include "io/mesh_format.h"

adv_result adv__load_stl(const adv__mesh_source* src, adv_mesh* out);
/* Binary, or ASCII; polygons as fans. */
adv_result adv__save_stl(FILE* fp, const adv_mesh* m, const char* path, bool ascii);

#endif /* ADVGL_IO_MESH_IO_STL_H */
