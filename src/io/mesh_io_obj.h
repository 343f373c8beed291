/* advgl_io: Wavefront OBJ -- the entry points of mesh_io_obj.c, which the dispatcher mesh_io.c
 * calls; no other format includes this (not installed; the reader and writer contracts are in
 * mesh_format.h). */
#ifndef ADVGL_IO_MESH_IO_OBJ_H
#define ADVGL_IO_MESH_IO_OBJ_H

#include "io/mesh_format.h"

adv_result adv__load_obj(const adv__mesh_source* src, adv_mesh* out);
adv_result adv__save_obj(FILE* fp, const adv_mesh* m, const char* path);

#endif /* ADVGL_IO_MESH_IO_OBJ_H */
