/*
 * advgl/mesh_io.h -- load and save polygon meshes: OBJ, PLY, STL, OFF, glTF 2.0 (and, for
 * loading, whatever else assimp reads).
 *
 * Layer: advgl_io (geom, core; assimp for glTF and the other formats).
 *
 * The format comes from the file's extension (case-insensitive: .obj .ply .stl .off .gltf
 * .glb) unless the desc names one. A memory load takes it from the desc, else from the
 * extension of `name`, else from the content ("ply", "solid", an OFF keyword, "glTF", "{",
 * a binary STL whose size matches its triangle count; other text is taken for OBJ).
 *
 * What a load gives (see advgl/mesh.h for the mesh itself)
 *   - Faces keep their polygons: a quad stays a quad, a pentagon a pentagon. Nothing is
 *     triangulated on load.
 *   - Vertices are the file's vertices, in the file's order (OBJ, STL and glTF: see below);
 *     nothing is welded (so that `advgl mesh weld` has something to do).
 *     desc.join_identical_vertices merges vertices whose position and every kept attribute
 *     are exactly equal (0.0 == -0.0), keeping the first of each and its place in the order,
 *     and every face as it is: adv_mesh_weld's lossless ADV_WELD_EXACT (advgl/mesh_repair.h).
 *   - An attribute is kept only when the whole file has it (every OBJ face corner, every OBJ
 *     v line for colours, every merged glTF primitive); otherwise it is dropped, with a
 *     warning, rather than padded with made-up values.
 *   - Every result passes adv_mesh_validate: indices in range, faces of 3 or more vertices,
 *     every number finite.
 *
 * Per format (load; save writes the same unless said otherwise)
 *   OBJ   polygons; normals (vn), texture coordinates (vt u v), colours (the common
 *         "v x y z r g b" extension; alpha 1 on load, not written). A vertex is one
 *         distinct v/vt/vn triple the faces use, ordered by v index (then vt, vn); a v line
 *         that no face uses is kept as a vertex too, so a file without vt/vn loads with
 *         exactly its v lines as vertices. Negative (relative) indices are read. Lines (l),
 *         points (p), curves, groups, smoothing groups and materials are ignored. Saved as
 *         "f i/i/i" with one v, vt, vn line per vertex.
 *   PLY   ASCII, binary little- and big-endian; polygons (list property vertex_indices or
 *         vertex_index); normals (nx ny nz), texture coordinates (s t, u v, texture_u
 *         texture_v or texture_s texture_t), colours (red green blue [alpha]; integer types
 *         scaled from their full range to [0, 1], float types as they are). Other elements
 *         and properties are skipped. Saved as binary little-endian (desc.ascii: ASCII) with
 *         float coordinates and uchar RGBA colours (quantised to 1/255).
 *   STL   ASCII and binary; triangles, three vertices per facet as the file has them. Facet
 *         normals are not loaded (they repeat the winding and are often zero or wrong).
 *         Saving triangulates each polygon as a fan (0, i, i + 1) -- STL holds only
 *         triangles -- and computes each facet normal from the winding; binary by default
 *         (desc.ascii: ASCII). A binary file's size must be exactly 84 + 50 x its triangle
 *         count.
 *   OFF   the Geomview keywords [ST][C][N][4][n]OFF (n: dimension 3 only); polygons; normals (N), colours (C: RGBA,
 *         or RGB with alpha 1; values above 1 anywhere in the file mean 0..255 integers),
 *         texture coordinates (ST); 4OFF divides by w. Face colours are ignored. Saved as
 *         plain OFF, or STOFF/COFF/NOFF/STCNOFF... when the mesh has those attributes.
 *   glTF  .gltf (JSON; external or data: buffers) and .glb, read by assimp: POSITION, NORMAL,
 *         TEXCOORD_0 and COLOR_0 of every triangle primitive (points and lines are skipped).
 *         Every mesh instance of the default scene is merged into one adv_mesh with its node's
 *         world transform applied (normals turned by the inverse transpose, their length
 *         kept; a mirroring transform also reverses the winding, so fronts stay
 *         counter-clockwise);
 *         meshes no node instantiates are not loaded. glTF holds triangles only, so saving
 *         fans polygons like STL. .gltf is written as one self-contained file (the buffer as
 *         a base64 data: URI), .glb as one binary file. Texture coordinates are in advgl's
 *         (OpenGL) convention on both sides: v is flipped to glTF's top-left origin on save
 *         and back on load. Before assimp sees it, the JSON (of a .gltf, or a .glb's JSON
 *         chunk) must parse (jansson) and name glTF 2.x in "asset"."version" (otherwise
 *         assimp offers the bytes to its other importers by content), and every primitive
 *         needs a POSITION attribute and the vertices its mode needs (assimp 5.2 sizes an
 *         empty strip as 2^32 faces).
 *   other (load only, ADV_MESH_FORMAT_ASSIMP or an extension assimp knows: .dae .fbx .3ds
 *         .x ...) read by assimp with the same merge rules as glTF. assimp's own parsers
 *         are the only guard there beyond the size cap: treat such files as trusted input.
 *
 * Errors (one message each, naming the file or the name given, and the fault, with the
 * line for text formats: "cube.obj:12: vertex index 9 is out of range (8 in the file)")
 *   ADV_ERR_IO      the file cannot be opened or read (or written, on save)
 *   ADV_ERR_FORMAT  the content is malformed: truncated, a count that the file cannot hold,
 *                   an index out of range, a face of fewer than 3 vertices, a number that is
 *                   not finite or not a number, no vertices or no faces, or whatever assimp
 *                   rejects (its error text is quoted)
 *   ADV_ERR_LIMIT   the file is larger than desc.max_file_size, or declares more than
 *                   UINT32_MAX - 1 vertices, faces or indices; for glTF and assimp's
 *                   formats also: external buffers beyond max_file_size in all, or a merged
 *                   mesh of more than max_file_size / 4 vertices plus indices (instancing can
 *                   make a small file expand without bound)
 *   ADV_ERR_UNSUPPORTED  an extension or content that is no known format, a format that
 *                   cannot be written (ADV_MESH_FORMAT_ASSIMP), a glTF feature assimp 5.2
 *                   cannot read safely (sparse accessors), an OFF of other than 3 dimensions
 * Before a glTF is handed to assimp it is checked here, because assimp 5.2 recurses,
 * allocates or indexes by these before checking them (the fuzzer found the last two): a
 * .glb's header and chunk lengths against the file size; in the JSON the nesting depth (at
 * most 64), every "byteLength" and "byteOffset" (0 to max_file_size), "byteStride" (0 to 252),
 * every "count" (at most the bytes of all declared buffers and views), no "sparse" accessor,
 * and every data: URI (well-formed base64, a header under 100 characters). Buffers in other
 * files are read through advgl (regular files only, within the cap); assimp gets the input
 * from memory and never opens anything itself.
 *
 * Saving
 *   Saves are atomic (adv_atomic_file: a temporary beside the path, renamed when complete):
 *   a failure leaves the old file, or no file, and no temporary. The mesh must pass
 *   adv_mesh_validate (else ADV_ERR_INVALID_ARGUMENT, logged with the path). Numbers are
 *   written with 9 significant digits, so text formats give back the same floats.
 *   Attributes a format cannot hold are dropped silently (STL: all of them).
 *
 * Numbers are read and written in the "C" locale whatever the process locale is. assimp's
 * logger and error string are process-global, so calls into assimp are serialised by a
 * mutex; the other formats load and save in parallel freely.
 */
#ifndef ADVGL_MESH_IO_H
#define ADVGL_MESH_IO_H

#include <advgl/mesh.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum adv_mesh_format {
    ADV_MESH_FORMAT_AUTO = 0, /* from the extension (or, for memory, the content) */
    ADV_MESH_FORMAT_OBJ,
    ADV_MESH_FORMAT_PLY, /* ASCII or binary on load; desc.ascii picks on save */
    ADV_MESH_FORMAT_STL, /* ASCII or binary on load; desc.ascii picks on save */
    ADV_MESH_FORMAT_OFF,
    ADV_MESH_FORMAT_GLTF,   /* .gltf: JSON */
    ADV_MESH_FORMAT_GLB,    /* .glb: binary glTF */
    ADV_MESH_FORMAT_ASSIMP, /* load only: any other format assimp reads */
    ADV_MESH_FORMAT_COUNT
} adv_mesh_format;

/* "obj", "ply", "stl", "off", "gltf", "glb", "assimp" ("auto" for AUTO); never NULL. */
const char* adv_mesh_format_name(adv_mesh_format format);

/* The format of a path's extension (case-insensitive); AUTO when it is none of advgl's own
 * (assimp's extensions are not looked up here). */
adv_mesh_format adv_mesh_format_from_path(const char* path);

typedef struct adv_mesh_load_desc {
    adv_mesh_format format;         /* default AUTO: from the extension (see above) */
    uint64_t max_file_size;         /* default 1 GiB; a larger input is ADV_ERR_LIMIT, before
                                      anything is read or allocated */
    bool join_identical_vertices;   /* default false: the file's vertices as they are */
    const adv_allocator* allocator; /* the mesh arrays and scratch; default malloc */
} adv_mesh_load_desc;

/* Load a mesh file into *out (initialised here; zeroed on failure). desc may be NULL. */
adv_result adv_mesh_load(adv_mesh* out, const char* path, const adv_mesh_load_desc* desc);

/* The same from memory. name is used in messages and, when desc->format is AUTO, for its
 * extension. A glTF read from memory cannot refer to other files: its buffers must be
 * data: URIs (or the GLB's own BIN chunk). */
adv_result adv_mesh_load_memory(adv_mesh* out, const void* data, size_t size, const char* name,
                                const adv_mesh_load_desc* desc);

typedef struct adv_mesh_save_desc {
    adv_mesh_format format; /* default AUTO: from the extension of path */
    bool ascii;             /* PLY and STL: write the text variant; default binary */
} adv_mesh_save_desc;

/* Write m to path atomically, in the format of desc->format or of path's extension.
 * desc may be NULL. Errors: ADV_ERR_INVALID_ARGUMENT (m fails adv_mesh_validate),
 * ADV_ERR_UNSUPPORTED (no writable format), ADV_ERR_LIMIT (a fan triangulation with more
 * than UINT32_MAX - 1 indices), ADV_ERR_IO. */
adv_result adv_mesh_save(const char* path, const adv_mesh* m, const adv_mesh_save_desc* desc);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_MESH_IO_H */
