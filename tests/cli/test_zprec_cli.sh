#!/bin/sh
# `advgl zprec` and `advgl zplot` (course 4.3): exact output lines for a known case, the
# default distances, orthographic, bad options exit 2 naming the option, and the plot PNG
# with the asked-for size read from its IHDR. Usage: test_zprec_cli.sh ADVGL OUTDIR
set -u
ADVGL=$1
OUT=$2
rm -rf "$OUT" && mkdir -p "$OUT"
. "$(dirname "$0")/lib.sh"
# same EXPECTED-FILE: stdout equals it exactly.
same() {
    if cmp -s "$1" "$OUT/last.out"; then echo "ok: $2"; else
        fail "$2: output differs:"; diff "$1" "$OUT/last.out" | sed 's/^/  /'; fi
}

# ---- zprec: known values ------------------------------------------------------------------
# near 1, far 100, 24 bits (N = 2^24 - 1). At d = 1 window z is 0 and the step is the half
# step [0, 1/(2N)]: d(1/(2N)) - 1 with d(z) = 100 / (100 - 99 z). At d = 100 window z is 1 and
# the step is [1 - 1/(2N), 1]: 100 - d(1 - 1/(2N)). At d = 50 (stored value 16607748) the step
# [(k - 1/2)/N, (k + 1/2)/N]. Worked out in exact rational arithmetic (Python's fractions).
cat >"$OUT/known.txt" <<'END'
distance=1 window_z=0 resolution=2.95043018e-08
distance=50 window_z=0.98989899 resolution=0.000147521346
distance=100 window_z=1 resolution=0.000295042139
END
expect 0 "known case" -- "$ADVGL" zprec --near 1 --far 100 --bits 24 --at 1 --at 50 --at 100
same "$OUT/known.txt" "near 1 far 100 bits 24 at 1, 50, 100"
expect 0 "--opt=value form" -- "$ADVGL" zprec --near=1 --far=100 --bits=24 --at=1 --at=50 --at=100
same "$OUT/known.txt" "--opt=value gives the same lines"

# Default: 8 distances from near to far, geometric; 24 bits by default.
expect 0 "default distances" -- "$ADVGL" zprec --near 1 --far 100
n=$(grep -c '^distance=[^ ]* window_z=[^ ]* resolution=[^ ]*$' "$OUT/last.out")
[ "$n" -eq 8 ] && echo "ok: 8 lines" || fail "default gave $n lines, expected 8"
head -n 1 "$OUT/last.out" | grep -q '^distance=1 window_z=0 ' && echo "ok: starts at near" ||
    fail "first default line: $(head -n 1 "$OUT/last.out")"
tail -n 1 "$OUT/last.out" | grep -q '^distance=100 window_z=1 ' && echo "ok: ends at far" ||
    fail "last default line: $(tail -n 1 "$OUT/last.out")"

# Orthographic: linear window z, resolution (f - n) / (2^B - 1) = 99 / 65535.
expect 0 "ortho" -- "$ADVGL" zprec --near 1 --far 100 --bits 16 --at 50.5 --ortho
printf 'distance=50.5 window_z=0.5 resolution=0.00151064317\n' >"$OUT/ortho.txt"
same "$OUT/ortho.txt" "orthographic line"

# ---- zprec: bad options exit 2 and name the option ---------------------------------------
expect 2 "no options" -- "$ADVGL" zprec
has err "needs --near N and --far F" "missing planes named"
expect 2 "near 0" -- "$ADVGL" zprec --near 0 --far 10
has err "\-\-near 0: must be > 0" "--near named"
expect 2 "far <= near" -- "$ADVGL" zprec --near 5 --far 5
has err "\-\-far 5: must be greater than --near 5" "--far named"
expect 2 "bits 0" -- "$ADVGL" zprec --near 1 --far 10 --bits 0
has err "\-\-bits '0'" "--bits named"
expect 2 "bits 33" -- "$ADVGL" zprec --near 1 --far 10 --bits 33
has err "\-\-bits '33'" "--bits 33 named"
expect 2 "at outside" -- "$ADVGL" zprec --near 1 --far 10 --at 20
has err "\-\-at 20: must lie from --near 1 to --far 10" "--at named"
expect 2 "at not a number" -- "$ADVGL" zprec --near 1 --far 10 --at ten
has err "\-\-at 'ten'" "--at value named"
expect 2 "near nan" -- "$ADVGL" zprec --near nan --far 10
has err "\-\-near 'nan'" "--near nan named"
expect 2 "missing value" -- "$ADVGL" zprec --near 1 --far
has err "\-\-far needs a value" "missing value named"
expect 2 "unknown option" -- "$ADVGL" zprec --near 1 --far 10 --bogus
has err "unknown option '--bogus'" "unknown option named"
expect 0 "help" -- "$ADVGL" zprec --help
has out "distance=D window_z=Z resolution=R" "help shows the line format"

# ---- zplot -------------------------------------------------------------------------------
expect 0 "zplot default" -- "$ADVGL" zplot -o "$OUT/z.png"
has out "wrote $OUT/z.png: 1280 x 560" "zplot reports the file"
[ "$(png_ihdr "$OUT/z.png")" = "1280 560 8 2" ] && echo "ok: 1280x560 8-bit PNG" ||
    fail "z.png IHDR: $(png_ihdr "$OUT/z.png")"
expect 0 "zplot --size" -- "$ADVGL" zplot -o "$OUT/small.png" --size 600x300
[ "$(png_ihdr "$OUT/small.png")" = "600 300 8 2" ] && echo "ok: 600x300" ||
    fail "small.png IHDR: $(png_ihdr "$OUT/small.png")"
ls "$OUT" | grep -q tmp && fail "temporary files left in $OUT"
expect 2 "zplot no -o" -- "$ADVGL" zplot
has err "needs -o FILE.png" "-o named"
expect 2 "zplot tiny" -- "$ADVGL" zplot -o "$OUT/tiny.png" --size 100x50
has err "\-\-size 100x50: too small" "--size named"
[ -e "$OUT/tiny.png" ] && fail "tiny.png written after a usage error"
expect 2 "zplot bad size" -- "$ADVGL" zplot -o "$OUT/b.png" --size 12
has err "\-\-size '12'" "bad --size named"
expect 1 "zplot unwritable" -- "$ADVGL" zplot -o "$OUT/no/such/dir/z.png"
has err "cannot write $OUT/no/such/dir/z.png" "unwritable path named"

finish
