#!/bin/sh
# The advgl tool's contracts: exit codes (0 ok, 1 runtime, 2 usage), messages that name the
# file or option, atomic output, list/info/gallery output. Usage: test_cli.sh ADVGL OUTDIR
set -u
ADVGL=$1
OUT=$2
rm -rf "$OUT" && mkdir -p "$OUT"
unset DISPLAY WAYLAND_DISPLAY
failures=0

# expect CODE DESCRIPTION -- COMMAND...: run, keep stdout/stderr in $OUT/last.{out,err}
expect() {
    code=$1; what=$2; shift 3
    "$@" >"$OUT/last.out" 2>"$OUT/last.err"
    got=$?
    if [ "$got" -ne "$code" ]; then
        echo "FAIL: $what: exit $got, expected $code: $*"; sed 's/^/  stderr: /' "$OUT/last.err"
        failures=$((failures + 1))
    else
        echo "ok: $what"
    fi
}
# has FILE TEXT DESCRIPTION
has() {
    if grep -q -- "$2" "$OUT/last.$1"; then echo "ok: $3"; else
        echo "FAIL: $3: '$2' not in std$1:"; sed 's/^/  /' "$OUT/last.$1"; failures=$((failures + 1)); fi
}

expect 0 "version" -- "$ADVGL" --version
has out "^advgl [0-9]" "version line"
expect 2 "no command" -- "$ADVGL"
expect 2 "unknown command" -- "$ADVGL" frobnicate
has err "unknown command 'frobnicate'" "unknown command named"
for c in list run gallery info; do
    expect 0 "$c --help" -- "$ADVGL" $c --help
    has out "usage: advgl $c" "$c usage text"
done

expect 0 "list" -- "$ADVGL" list
has out "^hello  *-  *A lit, rotating torus" "list shows hello with its section and summary"

expect 2 "run unknown demo" -- "$ADVGL" run nosuch
has err "no demo named 'nosuch'" "unknown demo named"
has err "usage: advgl run" "usage follows the reason"
expect 2 "run --size 0x0" -- "$ADVGL" run hello --size 0x0
has err "\-\-size '0x0'" "bad size named"
expect 2 "run --size junk" -- "$ADVGL" run hello --size 64
expect 2 "run --frames 0" -- "$ADVGL" run hello --frames 0
expect 2 "run unknown option" -- "$ADVGL" run hello --bogus
expect 2 "run unknown param" -- "$ADVGL" run hello --param nosuch=1
has err "speed, shininess, wireframe" "unknown param lists the valid keys"
expect 2 "run param out of range" -- "$ADVGL" run hello --param speed=1000
has err "outside its range 0 to 60" "range given"
expect 2 "run bad bool" -- "$ADVGL" run hello --param wireframe=maybe
expect 2 "run unknown platform" -- "$ADVGL" run hello --platform vulkan

expect 1 "run into a missing directory" -- "$ADVGL" run hello --out /nonexistent/x.png --size 32x32
has err "/nonexistent/x.png" "the output path is named"
[ ! -e /nonexistent/x.png ] || { echo "FAIL: /nonexistent/x.png exists"; failures=$((failures + 1)); }

expect 1 "window without a display" -- "$ADVGL" run hello --window
has err "display" "missing display explained"

expect 0 "run headless" -- "$ADVGL" run hello --out "$OUT/hello.png" --size 96x64 --frames 3 \
    --time 1.5 --param wireframe=on --param shininess=8 --stats
has out "frame_ms=[0-9.]* frames=3 gl_errors=0 platform=egl-" "stats line"
if [ "$(head -c 8 "$OUT/hello.png" | od -An -c | tr -d ' \n')" != "211PNG\r\n032\n" ]; then
    echo "FAIL: $OUT/hello.png is not a PNG"; failures=$((failures + 1))
else
    echo "ok: PNG written"
fi
ls "$OUT" | grep -q tmp && { echo "FAIL: temporary files left in $OUT"; failures=$((failures + 1)); }

expect 0 "info" -- "$ADVGL" info
for field in "platform:" "renderer:" "version:" "max texture size:" "max renderbuffer size:" \
             "max samples:" "stencil bits: *8" "max clip distances:" "max anisotropy:" \
             "max 3d texture size:"; do
    has out "$field" "info prints $field"
done
# Texture limits by proxy, one stable line per format, appended after the limits.
for fmt in RGBA8 RGB8 R8 SRGB8_ALPHA8 RGBA16F RGBA32F R32F DEPTH_COMPONENT24 DEPTH24_STENCIL8 \
           DEPTH_COMPONENT32F; do
    has out "^texture $fmt: 2d=[1-9][0-9]* 2d_mipmapped=[1-9][0-9]* 3d=[0-9]* 3d_mipmapped=[0-9]* cube=[1-9][0-9]* cube_mipmapped=[1-9][0-9]*\$" \
        "info prints the texture limits of $fmt"
done
has out "^texture DEPTH24_STENCIL8: .* 3d=0 3d_mipmapped=0 " "no 3D depth textures"

expect 0 "gallery" -- "$ADVGL" gallery --out "$OUT/gallery" --size 64x64 --frames 1
has out "ok *hello" "gallery reports hello"
# stderr is a file: the progress is one line at the start and one at the end, no \r.
has err "^gallery: [0-9]* demos$" "gallery progress: a line at the start"
has err "^gallery: \([0-9]*\)/\1 demos in [0-9.]* s$" "gallery progress: a line at the end"
[ "$(grep -c '' "$OUT/last.err")" -eq 2 ] && echo "ok: gallery progress is two lines" ||
    { echo "FAIL: gallery stderr: $(cat "$OUT/last.err")"; failures=$((failures + 1)); }
[ "$(tr -cd '\r' < "$OUT/last.err" | wc -c)" -eq 0 ] && echo "ok: advgl gallery 2>log leaves no carriage return" ||
    { echo "FAIL: carriage returns in the gallery's log"; failures=$((failures + 1)); }
for f in index.html hello.png; do
    [ -s "$OUT/gallery/$f" ] && echo "ok: gallery/$f" || { echo "FAIL: gallery/$f missing"; failures=$((failures + 1)); }
done
grep -q 'src="hello.png"' "$OUT/gallery/index.html" || { echo "FAIL: index.html lacks hello.png"; failures=$((failures + 1)); }
# A demo that fails (its PNG path is a directory) is reported; the page is still written.
mkdir -p "$OUT/gfail/hello.png"
# Only two demos (--demos): the full gallery above already rendered every one.
expect 1 "gallery with a failing demo" -- "$ADVGL" gallery --out "$OUT/gfail" --size 32x32 --frames 1 \
    --demos hello,fog
has out "FAIL  hello" "the failure is reported per demo"
has out "ok *fog" "the other demo still renders"
[ "$(grep -c '^ok\|^FAIL' "$OUT/last.out")" -eq 2 ] && echo "ok: --demos renders only the demos named" ||
    { echo "FAIL: --demos rendered: $(cat "$OUT/last.out")"; failures=$((failures + 1)); }
has err "failed: hello" "the failed demos are named"
grep -q 'class="failed"' "$OUT/gfail/index.html" && echo "ok: index.html shows the failure" ||
    { echo "FAIL: index.html lacks the failed card"; failures=$((failures + 1)); }
[ -s "$OUT/gfail/logs/hello.log" ] && echo "ok: failure log kept" || { echo "FAIL: no log"; failures=$((failures + 1)); }
expect 2 "gallery --demos with an unknown name" -- "$ADVGL" gallery --out "$OUT/gbad" --demos hello,nosuch
has err "'nosuch' is not a demo" "the unknown name is named"
[ ! -e "$OUT/gbad" ] && echo "ok: nothing written for a bad --demos" ||
    { echo "FAIL: $OUT/gbad was created"; failures=$((failures + 1)); }
expect 2 "gallery --demos with a trailing comma" -- "$ADVGL" gallery --out "$OUT/gbad" --demos hello,
expect 1 "gallery into an unwritable place" -- "$ADVGL" gallery --out /proc/advgl-gallery

echo "$failures failure(s)"
[ "$failures" -eq 0 ]
