#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_tracker_image: small PGM and PNG scenes (a bright grain
and the dark tweezers entering from the left, as the tracker expects) in the encodings
process_encoded must handle or refuse: 8-bit gray, 16-bit gray, RGB, RGBA, gray+alpha,
plain-text PGM, a 1x1 image, a truncated file. Independent of OpenCV (zlib + struct)."""
import os
import struct
import zlib

W, H = 96, 64
here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")


def scene(w=W, h=H):
    rows = []
    for y in range(h):
        row = []
        for x in range(w):
            v = 100
            if (x - 64) ** 2 + (y - 30) ** 2 <= 8 ** 2:
                v = 210
            elif x < 40 and abs(y - 34) <= 3:
                v = 35
            row.append(v)
        rows.append(row)
    return rows


def png(rows, color_type, bit_depth=8):
    h, w = len(rows), len(rows[0])
    raw = bytearray()
    for row in rows:
        raw.append(0)
        for v in row:
            if color_type == 0 and bit_depth == 16:
                raw += struct.pack(">H", v * 257)
            elif color_type == 0:
                raw.append(v)
            elif color_type == 2:
                raw += bytes((v, v, v))
            elif color_type == 4:
                raw += bytes((v, 255))
            elif color_type == 6:
                raw += bytes((v, v, v, 255))

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    ihdr = struct.pack(">IIBBBBB", w, h, bit_depth, color_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(bytes(raw)))
            + chunk(b"IEND", b""))


def pgm(rows):
    h, w = len(rows), len(rows[0])
    return b"P5\n%d %d\n255\n" % (w, h) + bytes(v for row in rows for v in row)


def pgm_plain(rows):
    h, w = len(rows), len(rows[0])
    return b"P2\n%d %d\n255\n" % (w, h) + b"\n".join(
        b" ".join(b"%d" % v for v in row) for row in rows) + b"\n"


def main():
    os.makedirs(here, exist_ok=True)
    s = scene()
    seeds = {
        "gray8.png": png(s, 0),
        "gray16.png": png(s, 0, 16),
        "rgb.png": png(s, 2),
        "rgba.png": png(s, 6),
        "gray_alpha.png": png(s, 4),
        "gray8.pgm": pgm(s),
        "plain.pgm": pgm_plain(scene(24, 16)),
        "one_pixel.png": png([[128]], 0),
        "truncated.png": png(s, 0)[:60],
        "truncated.pgm": pgm(s)[:500],
    }
    for name, data in seeds.items():
        with open(os.path.join(here, name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
