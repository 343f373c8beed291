/* libFuzzer target: adv_mesh_load_memory on arbitrary bytes, then adv_mesh_validate on what
 * it returns. A first byte below 8 picks the format -- AUTO, OBJ, PLY, STL, OFF, GLTF, GLB,
 * AUTO -- and the rest is the file; any other first byte means the whole input is the file and
 * its content tells the format, so the raw files of the seed corpus (tests/data/bad and
 * tests/data/mesh) are read as what they are. The last byte's low bit asks for
 * join_identical_vertices. The size cap is 1 MiB, so glTF limits (byteLength, merged size)
 * are small too. Any result is fine; a crash, a leak, a sanitizer report, a hang, or a mesh
 * that does not validate is not. assimp's other formats (ADV_MESH_FORMAT_ASSIMP) are not
 * fuzzed here: advgl does not guard them (see advgl/mesh_io.h). */
#include "fuzz_common.h"
#include <advgl/mesh_io.h>

#include <stddef.h>
#include <stdint.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    static const adv_mesh_format formats[8] = {
        ADV_MESH_FORMAT_AUTO, ADV_MESH_FORMAT_OBJ,  ADV_MESH_FORMAT_PLY, ADV_MESH_FORMAT_STL,
        ADV_MESH_FORMAT_OFF,  ADV_MESH_FORMAT_GLTF, ADV_MESH_FORMAT_GLB, ADV_MESH_FORMAT_AUTO,
    };
    adv_mesh_load_desc desc = { .max_file_size = 1u << 20,
                                .join_identical_vertices = size && (data[size - 1] & 1) };
    if (size && data[0] < 8) {
        desc.format = formats[data[0]];
        data++;
        size--;
    }
    adv_mesh m;
    adv_result r = adv_mesh_load_memory(&m, size ? data : (const uint8_t*)"", size, "fuzz", &desc);
    if (r == ADV_OK) {
        if (adv_mesh_validate(&m, "fuzz") != ADV_OK)
            __builtin_trap(); /* a load must return a valid mesh */
        /* Read every value, so a wrong size shows up under ASan. */
        volatile float sum = 0.0f;
        for (size_t i = 0; i < 3 * m.vertex_count; i++)
            sum += m.positions[i] + (m.normals ? m.normals[i] : 0.0f);
        for (size_t i = 0; m.texcoords && i < 2 * m.vertex_count; i++)
            sum += m.texcoords[i];
        for (size_t i = 0; m.colors && i < 4 * m.vertex_count; i++)
            sum += m.colors[i];
        (void)sum;
    } else if (m.positions || m.indices || m.vertex_count) {
        __builtin_trap(); /* a failed load must leave the mesh empty */
    }
    adv_mesh_deinit(&m);
    return 0;
}
