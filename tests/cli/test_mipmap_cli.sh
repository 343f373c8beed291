#!/bin/sh
# `advgl mipmap`: real PNGs give PREFIX-0.png .. PREFIX-N.png of the right sizes (read from
# each file's IHDR), bad options exit 2, malformed or huge PNGs exit 1 with the file named,
# and a failure leaves no PREFIX-* file behind. Usage: test_mipmap_cli.sh ADVGL DATA OUTDIR
set -u
ADVGL=$1
DATA=$2
OUT=$3
rm -rf "$OUT" && mkdir -p "$OUT"
. "$(dirname "$0")/lib.sh"
# No file of the prefix may exist (after a failure).
none() {
    n=$(ls "$OUT" | grep -c "^$1-") || true
    [ "$n" -eq 0 ] && echo "ok: no $1-* files after $2" || fail "$2 left $n $1-* files"
}
# levels PREFIX "W H" "W H" ...: exactly these files, with these sizes, in order.
levels() {
    prefix=$1; shift
    k=0
    for size in "$@"; do
        f="$OUT/$prefix-$k.png"
        if [ ! -f "$f" ]; then fail "$prefix-$k.png missing"
        else
            got=$(png_ihdr "$f" | cut -d' ' -f1,2)
            [ "$got" = "$size" ] || fail "$prefix-$k.png is $got, expected $size"
        fi
        k=$((k + 1))
    done
    n=$(ls "$OUT" | grep -c "^$prefix-") || true
    [ "$n" -eq "$k" ] && echo "ok: $prefix: $k levels of the right sizes" ||
        fail "$prefix: $n files, expected $k"
    ls "$OUT" | grep -q "tmp" && fail "temporary files left in $OUT"
}

# ---- usage ------------------------------------------------------------------------------
expect 2 "no arguments" -- "$ADVGL" mipmap
expect 2 "no -o" -- "$ADVGL" mipmap "$DATA/png/valid_rgb8.png"
has err "needs -o PREFIX" "missing -o named"
expect 2 "bad --filter" -- "$ADVGL" mipmap "$DATA/png/valid_rgb8.png" -o "$OUT/u" --filter sinc
has err "expected box, linear or cubic" "filters listed"
expect 2 "bad --wrap" -- "$ADVGL" mipmap "$DATA/png/valid_rgb8.png" -o "$OUT/u" --wrap mirror
expect 2 "--cubic-b without cubic" -- "$ADVGL" mipmap "$DATA/png/valid_rgb8.png" -o "$OUT/u" --cubic-b 0.5
expect 2 "--cubic-c out of range" -- "$ADVGL" mipmap "$DATA/png/valid_rgb8.png" -o "$OUT/u" --filter cubic --cubic-c 2
expect 2 "B = C = 0" -- "$ADVGL" mipmap "$DATA/png/valid_rgb8.png" -o "$OUT/u" --filter cubic --cubic-b 0 --cubic-c 0
expect 2 "unknown option" -- "$ADVGL" mipmap "$DATA/png/valid_rgb8.png" -o "$OUT/u" --sharp
expect 2 "two inputs" -- "$ADVGL" mipmap "$DATA/png/valid_rgb8.png" "$DATA/png/valid_rgb8.png" -o "$OUT/u"
none u "usage errors"
expect 0 "mipmap --help" -- "$ADVGL" mipmap --help
has out "PREFIX-0.png" "usage names the outputs"
expect 0 "listed by advgl --help" -- "$ADVGL" --help
has out "mipmap" "mipmap in the command list"

# ---- real files -------------------------------------------------------------------------
expect 0 "box, RGB 4x3" -- "$ADVGL" mipmap "$DATA/png/valid_rgb8.png" -o "$OUT/rgb"
has out "^wrote $OUT/rgb-0.png: 4 x 3$" "level 0 reported"
has out "^wrote $OUT/rgb-2.png: 1 x 1$" "last level reported"
levels rgb "4 3" "2 1" "1 1"
expect 0 "cubic clamp, 9x9 interlaced" -- "$ADVGL" mipmap "$DATA/png/valid_interlaced_rgb8.png" -o "$OUT/cubic" --filter cubic --wrap clamp --cubic-b 0 --cubic-c 0.5
levels cubic "9 9" "4 4" "2 2" "1 1"
expect 0 "linear repeat, 1-bit grey 10x3" -- "$ADVGL" mipmap "$DATA/png/valid_grey1.png" -o "$OUT/grey" --filter=linear --wrap=repeat
levels grey "10 3" "5 1" "2 1" "1 1"
expect 0 "srgb, RGB with tRNS" -- "$ADVGL" mipmap "$DATA/png/valid_rgb8_trns.png" -o "$OUT/srgb" --srgb --filter linear
levels srgb "4 3" "2 1" "1 1"
expect 0 "16-bit RGBA" -- "$ADVGL" mipmap "$DATA/png/valid_rgba16.png" -o "$OUT/deep" --filter cubic
levels deep "3 2" "1 1"
depth=$(png_ihdr "$OUT/deep-1.png" | cut -d' ' -f3)
[ "$depth" = 16 ] && echo "ok: 16-bit input gives 16-bit levels" || fail "deep-1.png has depth $depth"
depth=$(png_ihdr "$OUT/rgb-1.png" | cut -d' ' -f3)
[ "$depth" = 8 ] && echo "ok: 8-bit input gives 8-bit levels" || fail "rgb-1.png has depth $depth"
# A level is an ordinary PNG again: it makes its own chain.
expect 0 "a level as input" -- "$ADVGL" mipmap "$OUT/cubic-1.png" -o "$OUT/again"
levels again "4 4" "2 2" "1 1"

# ---- failures ---------------------------------------------------------------------------
for bad in "$DATA"/png/*.png; do
    name=$(basename "$bad")
    case "$name" in valid_*) continue ;; esac
    "$ADVGL" mipmap "$bad" -o "$OUT/bad" >"$OUT/last.out" 2>"$OUT/last.err"
    rc=$?
    if [ "$rc" -ne 1 ]; then fail "$name: exit $rc, expected 1"
    elif ! grep -q "$name" "$OUT/last.err"; then fail "$name: message does not name it"
    fi
done
echo "ok: every malformed PNG rejected with exit 1 and its name"
none bad "malformed inputs"
# 32768 x 32768: over the tool's limit of 2^26 pixels, refused before decoding.
expect 1 "huge input" -- "$ADVGL" mipmap "$DATA/png/too_many_pixels.png" -o "$OUT/huge"
has err "67108864" "the tool's pixel limit named"
expect 1 "missing input" -- "$ADVGL" mipmap "$OUT/nosuch.png" -o "$OUT/missing"
has err "nosuch.png" "missing file named"
expect 1 "into a missing directory" -- "$ADVGL" mipmap "$DATA/png/valid_rgb8.png" -o /nonexistent/m
has err "/nonexistent/m-0.png" "output path named"
# Level 1 cannot be written (a directory has its name): level 0, written first, is removed.
mkdir "$OUT/half-1.png"
expect 1 "a level that cannot be written" -- "$ADVGL" mipmap "$DATA/png/valid_interlaced_rgb8.png" -o "$OUT/half"
has err "half-1.png" "the failing level named"
[ -e "$OUT/half-0.png" ] && fail "half-0.png left behind" || echo "ok: nothing half-written"
ls "$OUT" | grep -q "tmp" && fail "temporary files left in $OUT"

finish
