#!/bin/sh
# The GL-free layers (core, geom, image, io) must not compile a GL, EGL or GLFW include.
# Takes each layer's real compile command from compile_commands.json, checks it compiles its
# own source, then that the same command fails, with "poisoned", on a file including a GL
# header. Then that every advgl include of a GL-free layer's sources and headers names a header
# whose "Layer:" line is a layer it may use (DESIGN.md: core < geom, image < io).
# Usage: check_layers.sh BUILD_DIR SOURCE_DIR
set -u
BUILD=$1
SRC=$2
DB=$BUILD/compile_commands.json
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
failures=0
for layer in core geom image io; do
    cmd=$(grep '"command":' "$DB" | grep -- "-c $SRC/src/$layer/" | head -n 1 |
          sed 's/^ *"command": "//; s/",\{0,1\} *$//; s/\\"/"/g')
    file=$(echo "$cmd" | sed 's/.* -c //')
    if [ -z "$cmd" ]; then
        echo "FAIL: no compile command for src/$layer in $DB"; failures=$((failures + 1)); continue
    fi
    base=$(echo "$cmd" | sed "s| -o [^ ]*| -o $TMP/out.o|; s| -c [^ ]*\$||")
    if ! (cd "$BUILD" && eval "$base -c $file") >"$TMP/log" 2>&1; then
        echo "FAIL: $layer: its own source $file does not compile with its flags"; cat "$TMP/log"
        failures=$((failures + 1)); continue
    fi
    for header in epoxy/gl.h epoxy/egl.h GLFW/glfw3.h GL/gl.h advgl/gl.h; do
        printf '#include <%s>\nint x;\n' "$header" > "$TMP/bad.c"
        if (cd "$BUILD" && eval "$base -Wfatal-errors -c $TMP/bad.c") >"$TMP/log" 2>&1; then
            echo "FAIL: $layer compiles #include <$header>"; failures=$((failures + 1))
        elif ! grep -q poisoned "$TMP/log"; then
            echo "FAIL: $layer rejects <$header> for another reason:"; head -5 "$TMP/log"
            failures=$((failures + 1))
        else
            echo "ok: $layer rejects <$header>"
        fi
    done
done

# The layer of include/advgl/NAME.h, from its "Layer: advgl_X" line ("none" when missing).
header_layer() {
    l=$(grep -m1 -o 'Layer: advgl_[a-z]*' "$SRC/include/advgl/$1" 2>/dev/null | sed 's/Layer: advgl_//')
    echo "${l:-none}"
}
# The layers a GL-free layer may include.
may_use() {
    case $1 in
    core) echo "core" ;;
    geom) echo "core geom" ;;
    image) echo "core image" ;;
    io) echo "core geom image io" ;;
    esac
}
# check_includes LAYER FILE...: each <advgl/X.h> the files include must be of a usable layer.
check_includes() {
    layer=$1; shift
    allowed=$(may_use "$layer")
    checked=0
    for f in "$@"; do
        [ -f "$f" ] || continue
        for h in $(sed -n 's|^[[:space:]]*#[[:space:]]*include[[:space:]]*<advgl/\([a-z0-9_]*\.h\)>.*|\1|p' "$f"); do
            hl=$(header_layer "$h")
            case " $allowed " in
            *" $hl "*) checked=$((checked + 1)) ;;
            *) echo "FAIL: ${f#$SRC/} (layer $layer) includes advgl/$h, whose Layer: line says $hl"
               failures=$((failures + 1)) ;;
            esac
        done
    done
    echo "ok: $layer: $checked advgl includes checked"
}
for layer in core geom image io; do
    headers=""
    for h in "$SRC"/include/advgl/*.h; do
        [ "$(header_layer "$(basename "$h")")" = "$layer" ] && headers="$headers $h"
    done
    # shellcheck disable=SC2086
    check_includes "$layer" "$SRC"/src/"$layer"/*.c "$SRC"/src/"$layer"/*.h $headers
done
# Every header names its layer.
for h in "$SRC"/include/advgl/*.h; do
    if [ "$(header_layer "$(basename "$h")")" = none ]; then
        echo "FAIL: include/advgl/$(basename "$h") has no \"Layer: advgl_...\" line"
        failures=$((failures + 1))
    fi
done
[ "$failures" -eq 0 ]
