#!/bin/sh
# `advgl mesh`: each verb on real files, its output lines, exit codes (0, 1 runtime with the
# file named, 2 usage) and whole-or-nothing outputs. Usage: test_mesh_cli.sh ADVGL DATA OUTDIR
set -u
ADVGL=$1
DATA=$2
OUT=$3
rm -rf "$OUT" && mkdir -p "$OUT"
. "$(dirname "$0")/lib.sh"

expect 2 "no verb" -- "$ADVGL" mesh
expect 2 "unknown verb" -- "$ADVGL" mesh frob
has err "unknown verb 'frob'" "verb named"
expect 2 "weld without -o" -- "$ADVGL" mesh weld "$DATA/mesh/cube.obj"
expect 2 "bad --weight" -- "$ADVGL" mesh normals "$DATA/mesh/cube.obj" -o "$OUT/n.obj" --weight heavy
expect 2 "bad --base" -- "$ADVGL" mesh sphere --base cube --freq 2 -o "$OUT/s.ply"
expect 0 "mesh --help" -- "$ADVGL" mesh --help
has out "advgl mesh strip FILE" "usage lists strip"

expect 0 "info on a cube" -- "$ADVGL" mesh info "$DATA/mesh/cube.obj"
has out "^vertices: 8$" "8 vertices"
has out "^faces: 6 (0 triangles, 6 quads" "6 quads kept as quads"
has out "^closed: yes$" "closed"
has out "^t-junctions: 0$" "no t-junctions"
expect 1 "info on a missing file" -- "$ADVGL" mesh info "$OUT/nosuch.obj"
has err "nosuch.obj" "missing file named"
for bad in "$DATA"/bad/*.*; do
    case "$bad" in *.py) continue ;; esac
    "$ADVGL" mesh info "$bad" >"$OUT/last.out" 2>"$OUT/last.err"
    rc=$?
    name=$(basename "$bad")
    if [ "$rc" -ne 1 ]; then fail "bad file $name: exit $rc, expected 1"
    elif ! grep -q "$name" "$OUT/last.err"; then fail "bad file $name: message does not name it"
    fi
done
echo "ok: every file in tests/data/bad rejected with exit 1 and its name"

expect 0 "weld positions-only" -- "$ADVGL" mesh weld "$DATA/mesh/cube_attribs.obj" -o "$OUT/w.ply" --positions-only
has out "^merged 16 vertices" "24 corners weld to 8"
expect 0 "info on the welded cube" -- "$ADVGL" mesh info "$OUT/w.ply"
has out "^vertices: 8$" "welded cube has 8 vertices"

expect 0 "icosphere" -- "$ADVGL" mesh sphere --base icosa --freq 2 -o "$OUT/ico.off"
has out "^triangles=80 .*area_ratio=" "80 triangles and the area ratio"
expect 0 "latlong sphere" -- "$ADVGL" mesh sphere --base latlong --freq 3 -o "$OUT/ll.obj"
expect 0 "strip with stats" -- "$ADVGL" mesh strip "$OUT/ico.off" --stats --indices "$OUT/ico.u32" -o "$OUT/ico_strip.ply"
has out "^triangles=80 indices=[0-9]* strips=[0-9]* singletons=[0-9]* indices_per_triangle=[0-9.]*$" "stats line"
n=$(sed -n 's/.* indices=\([0-9]*\) .*/\1/p' "$OUT/last.out")
size=$(wc -c < "$OUT/ico.u32")
[ "$size" -eq $((4 * n)) ] && echo "ok: --indices holds $n uint32" || fail "ico.u32 is $size bytes, expected $((4 * n))"
expect 0 "strip degenerate" -- "$ADVGL" mesh strip "$OUT/ico.off" --degenerate --stats
expect 2 "strip restart and degenerate" -- "$ADVGL" mesh strip "$OUT/ico.off" --restart --degenerate

expect 0 "normals" -- "$ADVGL" mesh normals "$DATA/mesh/cube.obj" -o "$OUT/cube_n.obj" --crease 30 --weight angle
expect 0 "info on the creased cube" -- "$ADVGL" mesh info "$OUT/cube_n.obj"
has out "^vertices: 24$" "3 normals per cube corner"
expect 0 "triangulate" -- "$ADVGL" mesh triangulate "$DATA/mesh/prism.off" -o "$OUT/prism.stl" --split area
expect 0 "orient" -- "$ADVGL" mesh orient "$OUT/ico.off" -o "$OUT/ico_o.glb"
has out "faces flipped: 0" "an outward sphere needs no flips"
expect 0 "fix-tjunctions" -- "$ADVGL" mesh fix-tjunctions "$DATA/mesh/cube.obj" -o "$OUT/cube_t.gltf"

expect 1 "write into a missing directory" -- "$ADVGL" mesh weld "$DATA/mesh/cube.obj" -o /nonexistent/w.obj
has err "/nonexistent/w.obj" "output path named"
ls "$OUT" | grep -q tmp && fail "temporary files left in $OUT"

finish
