#!/usr/bin/env python3
"""Write the generated scene files of scenes/ (see docs/scene-format.md): the drilled plates
plate_4x4.json, plate_8x8.json, plate_16x16.json and sub300.json, a slab with 300 spherical
dents. Deterministic: running it again gives the same bytes.

Usage: scripts/make_scenes.py [OUTPUT_DIR]   (default: scenes/ beside this script's parent)
"""
import colorsys
import json
import os
import sys


def num(x):
    """A short exact-enough decimal: 6 significant digits, no trailing zeros."""
    s = "%.6g" % x
    return float(s) if "." in s or "e" in s else int(s)


def hue(i, n, s=0.6, v=0.85):
    r, g, b = colorsys.hsv_to_rgb((i / n) % 1.0, s, v)
    return [num(r), num(g), num(b)]


def write(path, camera, primitives, csg):
    """One primitive per line, so that diffs and eyes can follow the files."""
    lines = ['{', '  "camera": %s,' % json.dumps(camera), '  "primitives": [']
    body = [json.dumps(p) for p in primitives]
    lines += ["    " + b + ("," if i + 1 < len(body) else "") for i, b in enumerate(body)]
    lines += ["  ],", '  "csg": %s' % json.dumps(csg), "}"]
    with open(path, "w", encoding="ascii", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


def plate(n):
    """A 4 x 4 x 0.2 plate (z up) minus an n x n grid of cylinders passing through it."""
    size, pitch = 4.0, 4.0 / n
    radius = 0.3 * pitch
    slices = 32 if n <= 8 else 24
    prims = [{"name": "plate", "shape": "box", "color": [0.78, 0.78, 0.74],
              "transform": [{"scale": [size / 2, size / 2, 0.1]}]}]
    for j in range(n):
        for i in range(n):
            x = -size / 2 + pitch * (i + 0.5)
            y = -size / 2 + pitch * (j + 0.5)
            prims.append({"name": "h_%d_%d" % (j, i), "shape": "cylinder", "slices": slices,
                          "color": hue(j * n + i, n * n),
                          "transform": [{"translate": [num(x), num(y), 0]},
                                        {"scale": [num(radius), num(radius), 1]}]})
    camera = {"eye": [0, -5.5, 5.5], "center": [0, 0, -0.3], "up": [0, 0, 1], "fovy": 42}
    csg = "plate - " + " - ".join(p["name"] for p in prims[1:])
    return camera, prims, csg


def sub300():
    """A 6 x 4 x 0.8 slab (z up) minus 300 spheres centred on its top face (20 x 15): a
    hemispherical dent each, sized alternately so neighbours differ."""
    cols, rows = 20, 15
    prims = [{"name": "slab", "shape": "box", "color": [0.72, 0.74, 0.78],
              "transform": [{"scale": [3, 2, 0.4]}]}]
    px, py = 6.0 / cols, 4.0 / rows
    for j in range(rows):
        for i in range(cols):
            k = j * cols + i
            r = 0.11 if (i + j) % 2 == 0 else 0.085
            prims.append({"name": "s%d" % k, "shape": "sphere", "slices": 16, "stacks": 8,
                          "color": hue(k, cols * rows, 0.7, 0.9),
                          "transform": [{"translate": [num(-3 + px * (i + 0.5)),
                                                       num(-2 + py * (j + 0.5)), 0.4]},
                                        {"scale": [r, r, r]}]})
    camera = {"eye": [0, -8.8, 7.6], "center": [0, -0.3, 0], "up": [0, 0, 1], "fovy": 40}
    csg = "slab - " + " - ".join(p["name"] for p in prims[1:])
    return camera, prims, csg


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "scenes")
    os.makedirs(out, exist_ok=True)
    for n in (4, 8, 16):
        write(os.path.join(out, "plate_%dx%d.json" % (n, n)), *plate(n))
    write(os.path.join(out, "sub300.json"), *sub300())


if __name__ == "__main__":
    main()
