/* advgl_io: PLY -- the entry points of mesh_io_ply.c, which the dispatcher mesh_io.c calls; no
 * other format includes this (not installed; the reader and writer contracts are in
 * mesh_format.h). */
#ifndef ADVGL_IO_MESH_IO_PLY_H
#define ADVGL_IO_MESH_IO_PLY_H

#include "io/mesh_format.h"

adv_result adv__load_ply(const adv__mesh_source* src, adv_mesh* out);
/* Binary little-endian, or ASCII. */
adv_result adv__save_ply(FILE* fp, const adv_mesh* m, const char* path, bool ascii);

#endif /* ADVGL_IO_MESH_IO_PLY_H */
