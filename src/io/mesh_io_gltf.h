/* advgl_io: glTF 2.0 and the other formats assimp reads -- the entry points of mesh_io_gltf.c,
 * which the dispatcher mesh_io.c calls; no other format includes this (not installed; the
 * reader and writer contracts are in mesh_format.h). */
#ifndef ADVGL_IO_MESH_IO_GLTF_H
#define ADVGL_IO_MESH_IO_GLTF_H

#include "io/mesh_format.h"

/* glTF, GLB and everything else assimp reads (format says which; ASSIMP: by extension). */
adv_result adv__load_assimp(const adv__mesh_source* src, adv_mesh_format format, adv_mesh* out);
/* Is "ext" (with the dot) a format assimp can import? */
bool adv__assimp_knows_extension(const char* ext);

/* .gltf (a data: URI buffer) or .glb (binary); polygons as fans. */
adv_result adv__save_gltf(FILE* fp, const adv_mesh* m, const char* path, bool binary);

#endif /* ADVGL_IO_MESH_IO_GLTF_H */
