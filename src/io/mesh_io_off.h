/* advgl_io: Geomview OFF -- the entry points of mesh_io_off.c, which the dispatcher mesh_io.c
 * calls; no other format includes this (not installed; the reader and writer contracts are in
 * mesh_format.h). */
#ifndef ADVGL_IO_MESH_IO_OFF_H
#define ADVGL_IO_MESH_IO_OFF_H

#include "io/mesh_format.h"

/* The probe of a content without a telling extension: an OFF keyword ([ST][C][N][4][n]OFF) at
 * p, followed by a blank, a newline, a comment or the end. */
bool adv__probe_off(const char* p, const char* end);
adv_result adv__load_off(const adv__mesh_source* src, adv_mesh* out);
adv_result adv__save_off(FILE* fp, const adv_mesh* m, const char* path);

#endif /* ADVGL_IO_MESH_IO_OFF_H */
