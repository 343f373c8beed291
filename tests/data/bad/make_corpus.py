#!/usr/bin/env python3
"""Write advgl's corpus of malformed mesh files (tests/data/bad/*): each must be rejected
with a clear error, never crash, hang or allocate what its header claims. Every file is under
2 KB. Deterministic; python3 standard library only. The expected result and message of each
are in tests/cpu/test_mesh_io.c; the fuzzer (tests/fuzz/fuzz_mesh.c) starts from them too.
Run from anywhere:
    python3 tests/data/bad/make_corpus.py
"""
import base64
import json
import os
import struct

OUT = os.path.dirname(os.path.abspath(__file__))

TETRA = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TETRA_FACES = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def obj_files(f):
    v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
    f["obj_empty.obj"] = b""
    f["obj_no_faces.obj"] = v
    f["obj_index_out_of_range.obj"] = v + "f 1 2 9\n"
    f["obj_index_zero.obj"] = v + "f 0 1 2\n"
    f["obj_relative_out_of_range.obj"] = v + "f -4 1 2\n"
    f["obj_index_huge.obj"] = v + "f 1 2 99999999999999999999999\n"
    f["obj_texcoord_out_of_range.obj"] = v + "vt 0 0\nf 1/1 2/2 3/1\n"
    f["obj_normal_out_of_range.obj"] = v + "vn 0 0 1\nf 1//1 2//1 3//7\n"
    f["obj_face_two_vertices.obj"] = v + "f 1 2\n"
    f["obj_nan.obj"] = "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"
    f["obj_inf.obj"] = "v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n"
    f["obj_overflow.obj"] = "v 0 0 0\nv 1 0 1e39\nv 0 1 0\nf 1 2 3\n"
    f["obj_bad_number.obj"] = "v 0 0 0\nv 1 abc 0\nv 0 1 0\nf 1 2 3\n"
    f["obj_short_vertex.obj"] = "v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n"
    f["obj_bad_corner.obj"] = v + "f 1/x 2 3\n"
    f["obj_four_part_corner.obj"] = v + "f 1/1/1/1 2 3\n"
    f["obj_binary_garbage.obj"] = bytes((i * 37 + 11) % 256 for i in range(300))
    f["obj_truncated.obj"] = v + "f 1 2"


def ply_header(fmt, vertices, faces, vprops="property float x\nproperty float y\nproperty float z\n",
               flist="property list uchar int vertex_indices\n"):
    return ("ply\nformat %s 1.0\nelement vertex %s\n%selement face %s\n%send_header\n"
            % (fmt, vertices, vprops, faces, flist)).encode()


def tetra_binary(count_fmt="<B", index_fmt="<i"):
    body = b"".join(struct.pack("<3f", *p) for p in TETRA)
    for face in TETRA_FACES:
        body += struct.pack(count_fmt, 3) + b"".join(struct.pack(index_fmt, i) for i in face)
    return body


def ply_files(f):
    ascii_body = b"0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"
    good = ply_header("binary_little_endian", 4, 4) + tetra_binary()
    f["ply_empty.ply"] = b""
    f["ply_bad_magic.ply"] = b"plx\n" + good[4:]
    # Found by fuzz.mesh_run: an element without properties (the property array was NULL).
    f["ply_element_without_properties.ply"] = (b"ply\nformat ascii 1.0\nelement vertex 4\n"
                                               b"end_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n")
    f["ply_no_end_header.ply"] = ply_header("ascii", 4, 4)[:-len(b"end_header\n")]
    f["ply_bad_format.ply"] = ply_header("binary_middle_endian", 4, 4) + tetra_binary()
    f["ply_bad_version.ply"] = ply_header("ascii", 4, 4).replace(b"1.0", b"2.0") + ascii_body
    f["ply_bad_type.ply"] = ply_header("ascii", 4, 4,
                                       vprops="property float x\nproperty quad y\n") + ascii_body
    f["ply_float_list_count.ply"] = ply_header(
        "ascii", 4, 4, flist="property list float int vertex_indices\n") + ascii_body
    f["ply_float_indices.ply"] = ply_header(
        "ascii", 4, 4, flist="property list uchar float vertex_indices\n") + ascii_body
    f["ply_huge_vertex_count.ply"] = ply_header("binary_little_endian", 1 << 40, 4) + tetra_binary()
    f["ply_count_exceeds_file.ply"] = ply_header("binary_little_endian", 100000, 4) + tetra_binary()
    f["ply_face_count_exceeds_file.ply"] = ply_header("ascii", 4, 5000) + ascii_body
    f["ply_negative_count.ply"] = ply_header("ascii", -4, 4) + ascii_body
    f["ply_truncated_binary.ply"] = good[:len(good) - 7]
    f["ply_truncated_ascii.ply"] = ply_header("ascii", 4, 4) + ascii_body[:-8]
    f["ply_index_out_of_range.ply"] = ply_header("ascii", 4, 4) + ascii_body.replace(
        b"3 1 2 3\n", b"3 1 2 7\n")
    f["ply_negative_index.ply"] = ply_header("binary_little_endian", 4, 4) + tetra_binary()[:-4] + \
        struct.pack("<i", -1)
    f["ply_face_two_vertices.ply"] = ply_header("ascii", 4, 1) + b"0 0 0\n1 0 0\n0 1 0\n0 0 1\n2 0 1\n"
    f["ply_list_too_long.ply"] = ply_header("binary_little_endian", 4, 1,
                                            flist="property list uint int vertex_indices\n") + \
        tetra_binary()[:48] + struct.pack("<I", 0xFFFFFFFF) + struct.pack("<3i", 0, 1, 2)
    nan = bytearray(ply_header("binary_little_endian", 4, 4) + tetra_binary())
    nan[len(nan) - len(tetra_binary()) + 16:len(nan) - len(tetra_binary()) + 20] = \
        struct.pack("<f", float("nan"))
    f["ply_nan.ply"] = bytes(nan)
    f["ply_double_overflow.ply"] = ply_header(
        "binary_little_endian", 4, 4,
        vprops="property double x\nproperty double y\nproperty double z\n") + \
        struct.pack("<12d", 0, 0, 0, 1e300, 0, 0, 0, 1, 0, 0, 0, 1) + \
        tetra_binary()[48:]
    f["ply_missing_z.ply"] = ply_header("ascii", 4, 4,
                                        vprops="property float x\nproperty float y\n") + ascii_body
    f["ply_no_vertex_element.ply"] = b"ply\nformat ascii 1.0\nelement face 0\n" \
        b"property list uchar int vertex_indices\nend_header\n"
    f["ply_no_faces.ply"] = b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n" \
        b"property float y\nproperty float z\nend_header\n0 0 0\n"
    f["ply_ascii_bad_value.ply"] = ply_header("ascii", 4, 4) + ascii_body.replace(b"1 0 0", b"1 zz 0")
    f["ply_ascii_uchar_overflow.ply"] = ply_header("ascii", 4, 4) + ascii_body.replace(
        b"3 0 2 1", b"300 0 2 1")
    f["ply_huge_skipped_element.ply"] = (
        b"ply\nformat binary_little_endian 1.0\nelement junk 1000000000\nproperty double a\n"
        + ply_header("binary_little_endian", 4, 4)[len(b"ply\nformat binary_little_endian 1.0\n"):]
        + tetra_binary())


def stl_binary(triangles, declared=None):
    body = b"advgl bad corpus".ljust(80, b" ") + struct.pack(
        "<I", len(triangles) if declared is None else declared)
    for t in triangles:
        body += struct.pack("<12fH", 0, 0, 1, *t, 0)
    return body


def stl_ascii(facets, end="endsolid t\n"):
    out = "solid t\n"
    for vs in facets:
        out += " facet normal 0 0 1\n  outer loop\n"
        out += "".join("   vertex %s %s %s\n" % v for v in vs)
        out += "  endloop\n endfacet\n"
    return out + end


def stl_files(f):
    tri = (0, 0, 0, 1, 0, 0, 0, 1, 0)
    f["stl_empty.stl"] = b""
    f["stl_binary_count_too_large.stl"] = stl_binary([tri, tri], declared=5)
    f["stl_binary_count_too_small.stl"] = stl_binary([tri, tri, tri], declared=1)
    f["stl_binary_count_huge.stl"] = stl_binary([tri], declared=0xFFFFFFFF)
    f["stl_binary_short_header.stl"] = b"\x01\x02\x03 not an STL header" + b"\x00" * 30
    f["stl_binary_zero_triangles.stl"] = stl_binary([])
    f["stl_binary_nan.stl"] = stl_binary([(0, 0, 0, 1, float("nan"), 0, 0, 1, 0)])
    f["stl_binary_inf.stl"] = stl_binary([(0, 0, 0, 1, 0, 0, 0, float("inf"), 0)])
    good = [((0, 0, 0), (1, 0, 0), (0, 1, 0))]
    f["stl_ascii_truncated.stl"] = stl_ascii(good)[:60]
    f["stl_ascii_no_endsolid.stl"] = stl_ascii(good, end="")
    f["stl_ascii_bad_keyword.stl"] = stl_ascii(good).replace("outer loop", "outer lop")
    f["stl_ascii_two_vertices.stl"] = stl_ascii([((0, 0, 0), (1, 0, 0))])
    f["stl_ascii_four_vertices.stl"] = stl_ascii([((0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0))])
    f["stl_ascii_bad_number.stl"] = stl_ascii(good).replace("vertex 1 0 0", "vertex 1 0 x")
    f["stl_ascii_overflow.stl"] = stl_ascii(good).replace("vertex 1 0 0", "vertex 1 0 1e999")
    f["stl_ascii_nan.stl"] = stl_ascii(good).replace("vertex 1 0 0", "vertex 1 nan 0")
    f["stl_ascii_empty_solid.stl"] = "solid t\nendsolid t\n"
    f["stl_ascii_garbage.stl"] = "solid t\nthis is not a facet\nendsolid t\n"


def off_files(f):
    tail = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"
    f["off_empty.off"] = b""
    f["off_bad_header.off"] = "OFX\n4 4 6\n" + tail
    f["off_missing_counts.off"] = "OFF\n"
    f["off_negative_count.off"] = "OFF\n-4 4 6\n" + tail
    f["off_bad_count.off"] = "OFF\nfour 4 6\n" + tail
    f["off_huge_count.off"] = "OFF\n1099511627776 4 6\n" + tail
    f["off_count_exceeds_file.off"] = "OFF\n100000 4 6\n" + tail
    f["off_face_count_exceeds_file.off"] = "OFF\n4 100000 6\n" + tail
    f["off_truncated_vertices.off"] = "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n"
    f["off_truncated_faces.off"] = "OFF\n4 4 6\n" + tail[:-16]
    f["off_index_out_of_range.off"] = "OFF\n4 4 6\n" + tail.replace("3 1 2 3", "3 1 2 7")
    f["off_negative_index.off"] = "OFF\n4 4 6\n" + tail.replace("3 1 2 3", "3 1 -2 3")
    f["off_face_too_small.off"] = "OFF\n4 4 6\n" + tail.replace("3 1 2 3", "2 1 2")
    f["off_face_missing_index.off"] = "OFF\n4 4 6\n" + tail.replace("3 1 2 3", "4 1 2 3")
    f["off_nan.off"] = "OFF\n4 4 6\n" + tail.replace("1 0 0", "1 nan 0", 1)
    f["off_bad_number.off"] = "OFF\n4 4 6\n" + tail.replace("1 0 0", "1 0 0x", 1)
    f["off_extra_values.off"] = "OFF\n4 4 6\n" + tail.replace("1 0 0", "1 0 0 7", 1)
    f["off_color_count.off"] = "COFF\n4 4 6\n" + tail.replace("0 0 0\n", "0 0 0 1 2\n", 1)
    f["off_w_zero.off"] = "4OFF\n4 4 6\n0 0 0 1\n1 0 0 0\n0 1 0 1\n0 0 1 1\n" + tail[24:]
    f["off_dimension_4.off"] = "nOFF\n4\n4 4 6\n" + tail


def gltf_doc(**changes):
    """A valid one-triangle glTF (data: URI buffer), with changes applied to its parts."""
    data = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<3I", 0, 1, 2)
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5125, "count": 3, "type": "SCALAR"}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                        {"buffer": 0, "byteOffset": 36, "byteLength": 12}],
        "buffers": [{"byteLength": 48, "uri": "data:application/octet-stream;base64," +
                     base64.b64encode(data).decode()}],
    }
    for path, value in changes.items():
        keys = path.split("__")
        node = doc
        for k in keys[:-1]:
            node = node[int(k)] if k.isdigit() else node[k]
        last = keys[-1]
        if value is None:
            del node[int(last) if last.isdigit() else last]
        else:
            node[int(last) if last.isdigit() else last] = value
    return json.dumps(doc, sort_keys=True).encode()


def data_uri(raw):
    return "data:application/octet-stream;base64," + base64.b64encode(raw).decode()


def glb(json_bytes, bin_bytes, length=None):
    json_bytes += b" " * (-len(json_bytes) % 4)
    body = struct.pack("<II", len(json_bytes), 0x4E4F534A) + json_bytes
    if bin_bytes is not None:
        body += struct.pack("<II", len(bin_bytes), 0x004E4942) + bin_bytes
    total = 12 + len(body) if length is None else length
    return struct.pack("<4sII", b"glTF", 2, total) + body


def gltf_files(f):
    f["gltf_empty.gltf"] = b""
    f["gltf_not_json.gltf"] = b"this is not JSON at all\n"
    good = gltf_doc()
    f["gltf_truncated.gltf"] = good[:good.index(b"\"bufferViews\"")]
    f["gltf_deep_nesting.gltf"] = b"{\"asset\":" + b"[" * 1000 + b"]" * 1000 + b"}"
    f["gltf_unterminated_string.gltf"] = b"{\"asset\": {\"version\": \"2.0}}"
    f["gltf_no_meshes.gltf"] = json.dumps({"asset": {"version": "2.0"}}).encode()
    f["gltf_sparse.gltf"] = gltf_doc(accessors__0__sparse={
        "count": 1, "indices": {"bufferView": 1, "componentType": 5125},
        "values": {"bufferView": 0}})
    f["gltf_huge_byte_length.gltf"] = gltf_doc(buffers__0={"byteLength": 1 << 40,
                                                          "uri": "missing.bin"})
    f["gltf_negative_byte_offset.gltf"] = gltf_doc(bufferViews__0__byteOffset=-1)
    f["gltf_escaped_key.gltf"] = gltf_doc(
        buffers__0={"byteLength": 1 << 40, "uri": "missing.bin"}).replace(
        b"\"byteLength\": 1099511627776", b"\"byte\\u004cength\": 1099511627776")
    f["gltf_huge_stride.gltf"] = gltf_doc(bufferViews__0__byteStride=100000)
    f["gltf_huge_count.gltf"] = gltf_doc(accessors__0__count=1 << 31,
                                         accessors__0__bufferView=None)
    f["gltf_count_exceeds_view.gltf"] = gltf_doc(accessors__0__count=40)
    # found by fuzz_mesh: assimp read the first "count" (0) and asked for 64 GiB
    f["gltf_duplicate_key.gltf"] = gltf_doc().replace(
        b"\"componentType\": 5125, \"count\": 3", b"\"componentType\": 5125, \"count\": 0, \"count\": 3")
    f["gltf_zero_count.gltf"] = gltf_doc(accessors__1__count=0)
    f["gltf_index_out_of_range.gltf"] = gltf_doc(buffers__0__uri=data_uri(
        struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<3I", 0, 1, 99)))
    f["gltf_nan.gltf"] = gltf_doc(buffers__0__uri=data_uri(
        struct.pack("<9f", 0, 0, 0, float("nan"), 0, 0, 0, 1, 0) + struct.pack("<3I", 0, 1, 2)))
    f["gltf_bad_base64_length.gltf"] = gltf_doc(buffers__0__byteLength=47)
    f["gltf_missing_buffer_file.gltf"] = gltf_doc(buffers__0__uri="no_such_file.bin")
    f["gltf_bad_buffer_view_index.gltf"] = gltf_doc(accessors__0__bufferView=9)
    # Two inputs the fuzzer found, on which assimp 5.2 itself misbehaves; advgl refuses them
    # before assimp sees them. A bad base64 character: assimp allocates the decoded buffer,
    # throws and leaks it. A data: URI header over 127 characters: assimp keeps offsets into
    # it in a char, which wraps, and decodes from before the string.
    f["gltf_bad_base64.gltf"] = gltf_doc(buffers__0__uri=data_uri(b"\0" * 48)[:-8] + "AA*AAAAA")
    f["gltf_long_uri_header.gltf"] = gltf_doc(buffers__0__uri=data_uri(b"\0" * 48).replace(
        ";base64", "x" * 110 + ";base64"))
    f["gltf_points_only.gltf"] = gltf_doc(meshes__0__primitives__0__mode=0,
                                          meshes__0__primitives__0__indices=None)
    # Found by fuzz_mesh: balanced braces that are not JSON, with a PLY header inside. assimp's
    # glTF importer refuses it, assimp then offers it to its other importers by content, and
    # its PLY reader crashes. advgl parses the JSON first (jansson) and wants glTF 2.0.
    ply_inside = (b"{c\nply\nformat binary_little_endian 1.0\nelement vertex 4\n"
                  b"property uchar red\nproperty list uchar uint vertex_indices\n"
                  b"end_header\n\x00\x01\x02\x03}")
    f["gltf_not_json_ply_inside.gltf"] = ply_inside
    f["gltf_version_1.gltf"] = json.dumps({"asset": {"version": "1.0"}}).encode()
    f["gltf_no_asset.gltf"] = json.dumps({"meshes": []}).encode()
    # Found by fuzz_mesh: assimp 5.2 sizes a line strip by count - 1 before any check, so one
    # without vertices asks for 2^32 faces (64 GiB).
    f["gltf_no_position.gltf"] = gltf_doc(meshes__0__primitives__0__attributes__POSITION=None)
    f["gltf_empty_line_strip.gltf"] = gltf_doc(meshes__0__primitives__0__mode=3,
                                               meshes__0__primitives__0__indices=None,
                                               accessors__0__count=0)
    f["gltf_short_line_strip.gltf"] = gltf_doc(meshes__0__primitives__0__mode=3,
                                               meshes__0__primitives__0__indices=None,
                                               accessors__0__count=1)

    tri = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<3I", 0, 1, 2)
    js = gltf_doc(buffers__0={"byteLength": 48})
    f["glb_bad_magic.glb"] = b"glTX" + glb(js, tri)[4:]
    f["glb_bad_version.glb"] = glb(js, tri)[:4] + struct.pack("<I", 1) + glb(js, tri)[8:]
    f["glb_length_mismatch.glb"] = glb(js, tri, length=4000)
    f["glb_truncated.glb"] = glb(js, tri)[:-10]
    whole = bytearray(glb(js, tri))
    whole[12:16] = struct.pack("<I", 0x7FFFFFF0)  # the JSON chunk claims 2 GiB
    f["glb_chunk_too_long.glb"] = bytes(whole)
    whole = bytearray(glb(js, tri))
    whole[16:20] = struct.pack("<I", 0x004E4942)  # BIN where JSON must come first
    f["glb_first_chunk_not_json.glb"] = bytes(whole)
    f["glb_header_only.glb"] = struct.pack("<4sII", b"glTF", 2, 12)
    f["glb_short.glb"] = b"glTF\x02\x00"
    f["glb_bin_too_short.glb"] = glb(js, tri[:40])
    f["glb_json_chunk_not_json.glb"] = glb(ply_inside, tri)


def main():
    f = {}
    obj_files(f)
    ply_files(f)
    stl_files(f)
    off_files(f)
    gltf_files(f)
    for name in os.listdir(OUT):  # mesh files no longer generated go away
        if name.endswith((".obj", ".ply", ".stl", ".off", ".gltf", ".glb")) and name not in f:
            os.remove(os.path.join(OUT, name))
    for name, data in sorted(f.items()):
        if isinstance(data, str):
            data = data.encode()
        assert len(data) < 2048, name
        with open(os.path.join(OUT, name), "wb") as out:
            out.write(data)


if __name__ == "__main__":
    main()
