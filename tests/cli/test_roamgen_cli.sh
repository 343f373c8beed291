#!/bin/sh
# `advgl roamgen`: bad options exit 2 and write nothing; an unwritable path exits 1 naming it;
# a small map is a tiled TIFF whose fields (size, tiles, samples, deflate) are what was asked,
# as tiffinfo and libvips read them, written atomically (no temporary left, an old file
# replaced whole); progress on a log file is two lines with no carriage return.
# Usage: test_roamgen_cli.sh ADVGL OUTDIR
set -u
ADVGL=$1
OUT=$2
rm -rf "$OUT" && mkdir -p "$OUT"
. "$(dirname "$0")/lib.sh"

expect 2 "no -o" -- "$ADVGL" roamgen
has err "needs -o FILE" "missing -o named"
expect 2 "--size too small" -- "$ADVGL" roamgen -o "$OUT/x.tif" --size 100
has err "expected an integer from 256 to 65536" "size range given"
expect 2 "--tile too large" -- "$ADVGL" roamgen -o "$OUT/x.tif" --tile 8192
expect 2 "--tile not a multiple of 16" -- "$ADVGL" roamgen -o "$OUT/x.tif" --tile 24
has err "TIFF tiles are a multiple of 16" "TIFF's rule named"
expect 2 "unknown option" -- "$ADVGL" roamgen -o "$OUT/x.tif" --fast
expect 2 "stray argument" -- "$ADVGL" roamgen -o "$OUT/x.tif" extra
[ -e "$OUT/x.tif" ] && fail "a usage error wrote a file" || echo "ok: usage errors write nothing"
expect 0 "roamgen --help" -- "$ADVGL" roamgen --help
has out "usage: advgl roamgen -o FILE" "usage printed"
expect 0 "listed by advgl --help" -- "$ADVGL" --help
has out "roamgen" "roamgen in the overview"

expect 1 "unwritable directory" -- "$ADVGL" roamgen -o "$OUT/missing/dir/m.tif" --size 256
has err "missing/dir/m.tif" "the path is named"

expect 0 "a 2048 map in tiles of 128" -- "$ADVGL" roamgen -o "$OUT/m.tif" --size 2048 --tile 128
has out "wrote $OUT/m.tif: 2048 x 2048 texels, RGB, tiles of 128, [0-9]* bytes, .* (tiled TIFF)" "summary printed"
has err "^roamgen: 256 tiles$" "progress: a line at the start"
has err "^roamgen: 256/256 tiles in [0-9.]* s$" "progress: a line at the end"
[ "$(grep -c '' "$OUT/last.err")" -eq 2 ] && echo "ok: progress is two lines" || fail "progress: $(cat "$OUT/last.err")"
[ "$(tr -cd '\r' < "$OUT/last.err" | wc -c)" -eq 0 ] && echo "ok: no carriage return in the log" ||
    fail "carriage returns in roamgen's log"
f="$OUT/m.tif"
[ "$(head -c 4 "$f" | od -An -tx1 | tr -d ' ')" = "49492a00" ] && echo "ok: a little-endian classic TIFF" ||
    fail "not a TIFF header"
if command -v tiffinfo >/dev/null 2>&1; then
    tiffinfo "$f" > "$OUT/tiffinfo.txt" 2>&1
    for field in "Image Width: 2048 Image Length: 2048" "Tile Width: 128 Tile Length: 128" \
                 "Samples/Pixel: 3" "Bits/Sample: 8" "Compression Scheme: AdobeDeflate"; do
        grep -q "$field" "$OUT/tiffinfo.txt" && echo "ok: tiffinfo: $field" || fail "tiffinfo lacks '$field'"
    done
else
    fail "tiffinfo (libtiff-tools) is not installed: scripts/deps installs it"
fi
if command -v vipsheader >/dev/null 2>&1; then
    [ "$(vipsheader -f width "$f") $(vipsheader -f height "$f") $(vipsheader -f bands "$f")" = "2048 2048 3" ] &&
        echo "ok: libvips opens the map" || fail "vipsheader: $(vipsheader "$f" 2>&1)"
fi
size=$(wc -c < "$f")
# 256 tiles of flat colour: well under the 12 MiB of texels.
[ "$size" -gt 3112 ] && [ "$size" -lt 1000000 ] && echo "ok: $size bytes" ||
    fail "size $size bytes out of the expected range"
expect 0 "written again over the old file" -- "$ADVGL" roamgen -o "$f" --size 512
tiffinfo "$f" 2>&1 | grep -q "Image Width: 512 Image Length: 512" && echo "ok: replaced" ||
    fail "not replaced: $(tiffinfo "$f" 2>&1 | head -3)"
ls "$OUT" | grep -q tmp && fail "temporary files left in $OUT" || echo "ok: no temporaries"
finish
