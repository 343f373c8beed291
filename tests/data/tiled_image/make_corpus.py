#!/usr/bin/env python3
"""Writes the tiled TIFF corpus into this directory: valid files (deflate as advgl writes it,
and the other layouts and codecs the reader accepts) and one malformed file per check of the
reader (include/advgl/tiled_image.h, README.md "Tiled TIFF files"). The TIFF bytes are put
together here by hand (struct and zlib only), independently of libtiff and of advgl's writer.
cpu.tiled_image expects each bad_*.tif file's error; fuzz.tiled_image starts from all of
them. Run it after changing a check."""
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
SHORT, LONG, LONG8 = 3, 4, 16
SIZES = {SHORT: 2, LONG: 4, LONG8: 8}


def texel(x, y, k):
    return ((x * 7) + (y * 13) + k * 50) % 256


def tile_texels(w, h, c, tile, col, row):
    """A whole tile (TIFF stores edge tiles whole), zero beyond the image."""
    out = bytearray(tile * tile * c)
    for y in range(tile):
        for x in range(tile):
            gx, gy = col * tile + x, row * tile + y
            if gx < w and gy < h:
                for k in range(c):
                    out[(y * tile + x) * c + k] = texel(gx, gy, k)
    return bytes(out)


def differenced(raw, tile, c):
    """Predictor 2: each sample minus the same channel's sample to its left, per row."""
    out = bytearray(raw)
    row = tile * c
    for y in range(tile):
        for i in range(row - 1, c - 1, -1):
            out[y * row + i] = (raw[y * row + i] - raw[y * row + i - c]) % 256
    return bytes(out)


def packbits(raw):
    out = bytearray()
    for i in range(0, len(raw), 128):
        chunk = raw[i:i + 128]
        out.append(len(chunk) - 1)
        out += chunk
    return bytes(out)


def build(w, h, c, tile, compression=8, big=False, msb=False, photometric=None, bits=8,
          fmt=None, planar=None, orientation=None, predictor=None, tile_length=None,
          dims=None, streams=None, table_edit=None, reverse=False, strips=False,
          version=None, magic=None, ifd_at=None, arrays_past_end=False, cut_ifd=None):
    cols, rows = -(-w // tile), -(-(h) // (tile_length or tile))
    tiles = []
    for r in range(rows):
        for q in range(cols):
            raw = tile_texels(w, h, c, tile, q, r)
            if predictor == 2:
                raw = differenced(raw, tile, c)
            tiles.append(zlib.compress(raw, 6) if compression in (8, 32946) else
                         packbits(raw) if compression == 32773 else raw)
    for i, s in (streams or {}).items():
        tiles[i] = s
    end = ">" if msb else "<"
    header = 16 if big else 8
    out = bytearray(header)
    table = [None] * len(tiles)
    order = range(len(tiles) - 1, -1, -1) if reverse else range(len(tiles))
    for i in order:
        table[i] = [len(out), len(tiles[i])]
        out += tiles[i]
    if table_edit:
        table_edit(table)
    # The image directory right after the tiles, its out-of-line values after it.
    otype = LONG8 if big else LONG
    hw, hh = dims or (w, h)
    entries = [(256, LONG, [hw]), (257, LONG, [hh]), (258, SHORT, [bits] * c),
               (259, SHORT, [compression]),
               (262, SHORT, [photometric if photometric is not None else (1 if c <= 2 else 2)]),
               (277, SHORT, [c])]
    if orientation is not None:
        entries.append((274, SHORT, [orientation]))
    if planar is not None:
        entries.append((284, SHORT, [planar]))
    if predictor is not None:
        entries.append((317, SHORT, [predictor]))
    offsets, counts = [t[0] for t in table], [t[1] for t in table]
    if strips:
        entries += [(273, otype, offsets), (278, LONG, [tile]), (279, otype, counts)]
    else:
        entries += [(322, LONG, [tile]), (323, LONG, [tile_length or tile]),
                    (324, otype, offsets), (325, otype, counts)]
    if c in (2, 4):
        entries.append((338, SHORT, [2]))
    if fmt is not None:
        entries.append((339, SHORT, [fmt] * c))
    entries.sort()
    inline = 8 if big else 4
    ifd = len(out)
    ifd_size = (8 + 20 * len(entries) + 8) if big else (2 + 12 * len(entries) + 4)
    extra = bytearray()
    body = bytearray(struct.pack(end + ("Q" if big else "H"), len(entries)))
    for tag, typ, values in entries:
        data = b"".join(struct.pack(end + {SHORT: "H", LONG: "I", LONG8: "Q"}[typ], v & ((1 << (8 * SIZES[typ])) - 1))
                        for v in values)
        body += struct.pack(end + ("HHQ" if big else "HHI"), tag, typ, len(values))
        if len(data) <= inline:
            body += data.ljust(inline, b"\0")
        else:
            at = ifd + ifd_size + len(extra)
            if arrays_past_end and tag in (324, 325):
                at = 1 << 30
            body += struct.pack(end + ("Q" if big else "I"), at)
            extra += data
    body += struct.pack(end + ("Q" if big else "I"), 0)
    out += body + extra
    if big:
        struct.pack_into(end + "2sHHHQ", out, 0, magic or (b"MM" if msb else b"II"),
                         version or 43, 8, 0, ifd if ifd_at is None else ifd_at)
    else:
        struct.pack_into(end + "2sHI", out, 0, magic or (b"MM" if msb else b"II"),
                         version or 42, ifd if ifd_at is None else ifd_at)
    if cut_ifd is not None:
        out = out[:ifd + cut_ifd]
    return bytes(out)


def write(name, data):
    with open(os.path.join(HERE, name + ".tif"), "wb") as f:
        f.write(data)


def edit(**kw):
    def apply(t):
        for key, (i, field, value) in kw.items():
            t[i][field] = value(t) if callable(value) else value
    return apply


def main():
    good = build(40, 24, 3, 16)  # 3 x 2 tiles, the last column 8 wide, the last row 8 high
    write("valid_rgb_40x24_t16", good)
    write("valid_grey_9x9_t16", build(9, 9, 1, 16))
    write("valid_rgba_40x24_t16_bigtiff_msb_predictor", build(40, 24, 4, 16, big=True, msb=True,
                                                             predictor=2, reverse=True))
    write("valid_grey_alpha_40x24_t16_none", build(40, 24, 2, 16, compression=1))
    write("valid_rgb_40x24_t16_packbits", build(40, 24, 3, 16, compression=32773))

    write("bad_empty", b"")
    write("bad_truncated_header", good[:5])
    write("bad_magic", build(40, 24, 3, 16, magic=b"IX"))
    write("bad_version", build(40, 24, 3, 16, version=44))
    write("bad_compression_jpeg", build(40, 24, 3, 16, compression=7))
    write("bad_compression_unknown", build(40, 24, 3, 16, compression=12345))
    write("bad_zero_width", build(40, 24, 3, 16, dims=(0, 24)))
    write("bad_huge_height", build(40, 24, 3, 16, dims=(40, 1 << 21)))
    write("bad_channels", build(16, 16, 5, 16))
    write("bad_tile_size", build(40, 24, 3, 8))
    write("bad_tile_not_square", build(40, 24, 3, 32, tile_length=16))
    write("bad_bits_per_sample", build(40, 24, 3, 16, bits=16))
    write("bad_sample_format", build(40, 24, 3, 16, fmt=2))
    write("bad_planar", build(40, 24, 3, 16, planar=2))
    write("bad_photometric", build(40, 24, 1, 16, photometric=0))
    write("bad_orientation", build(40, 24, 3, 16, orientation=3))
    write("bad_predictor", build(40, 24, 3, 16, predictor=3))
    write("bad_strips", build(40, 24, 3, 16, strips=True))
    # 2^20 x 2^20 in tiles of 32: 2^30 tiles; in tiles of 4096: 2^40 pixels. Neither file
    # holds the tile offsets it claims: the limits come first.
    write("bad_too_many_tiles", build(32, 32, 1, 32, dims=(1 << 20, 1 << 20)))
    write("bad_huge_image", build(32, 32, 1, 4096, dims=(1 << 20, 1 << 20)))
    write("bad_truncated_directory", build(40, 24, 3, 16, cut_ifd=30))
    write("bad_truncated_file", good[:len(good) // 2])
    write("bad_directory_past_end", build(40, 24, 3, 16, ifd_at=1 << 31))
    write("bad_directory_offset_overflow", build(40, 24, 3, 16, big=True, ifd_at=(1 << 64) - 1))
    write("bad_tile_offsets_past_end", build(40, 24, 3, 16, arrays_past_end=True))
    write("bad_tile_overlap", build(40, 24, 3, 16, table_edit=edit(a=(2, 0, lambda t: t[1][0] + 1))))
    write("bad_tile_missing", build(40, 24, 3, 16, table_edit=edit(a=(3, 1, 0))))
    write("bad_tile_into_directory", build(40, 24, 3, 16,
                                           table_edit=edit(a=(5, 1, lambda t: t[5][1] + 100))))
    write("bad_tile_past_end", build(40, 24, 3, 16, table_edit=edit(a=(4, 1, 1 << 20))))
    write("bad_tile_offset_overflow", build(40, 24, 3, 16, big=True,
                                            table_edit=edit(a=(4, 0, (1 << 64) - 4))))
    write("bad_tile_over_header", build(40, 24, 3, 16, table_edit=edit(a=(0, 0, 4))))
    # A 4096^2 RGBA tile claimed by 10 bytes: refused before its 64 MiB are allocated.
    write("bad_tile_ratio", build(16, 16, 4, 4096, streams={0: b"x" * 10}))
    write("bad_tile_bound", build(40, 24, 3, 16, streams={0: b"\x78\x9c" + b"\0" * 2000}))
    write("bad_tile_uncompressed_short", build(40, 24, 3, 16, compression=1,
                                               streams={2: b"\0" * 100}))
    # Malformed tiles that pass the open's checks fail when read; tile 5 stays good.
    write("bad_tile_zlib", build(40, 24, 3, 16, streams={1: b"\x78\x9c" + b"\xff" * 30}))
    whole = tile_texels(40, 24, 3, 16, 0, 0)
    write("bad_tile_short", build(40, 24, 3, 16, streams={0: zlib.compress(whole[:-48])}))
    write("bad_tile_long", build(40, 24, 3, 16, streams={0: zlib.compress(whole + b"\0" * 48)}))
    write("bad_tile_trailing", build(40, 24, 3, 16, streams={0: zlib.compress(whole) + b"tail"}))
    write("bad_tile_truncated_stream", build(40, 24, 3, 16,
                                             streams={0: zlib.compress(whole)[:-9]}))
    write("bad_tile_packbits", build(40, 24, 3, 16, compression=32773,
                                     streams={0: packbits(whole)[:300]}))


if __name__ == "__main__":
    main()
