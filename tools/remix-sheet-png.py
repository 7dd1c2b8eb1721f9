#!/usr/bin/python3
"""Tile the thumbnails of a remix folder (DIR/thumbs/*.png, written by `partsynth remix --html`)
into one compressed PNG, for docs/REMIX.md. Standard library only (zlib).

usage: tools/remix-sheet-png.py DIR OUT.png [--columns 6] [--count 12]
"""
import argparse
import os
import struct
import sys
import zlib


def read_png(path):
    """(width, height, rows of RGB bytes) of an 8-bit RGB, filter-0 PNG (what remix writes)."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"{path}: not a PNG")
    at, idat, width, height = 8, b"", 0, 0
    while at < len(data):
        n, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + n]
        if kind == b"IHDR":
            width, height, depth, color = struct.unpack(">IIBB", body[:10])
            if depth != 8 or color != 2:
                sys.exit(f"{path}: expected 8-bit RGB")
        elif kind == b"IDAT":
            idat += body
        at += 12 + n
    raw = zlib.decompress(idat)
    stride = 3 * width + 1
    rows = []
    for y in range(height):
        if raw[y * stride] != 0:
            sys.exit(f"{path}: expected filter 0 rows")
        rows.append(raw[y * stride + 1:(y + 1) * stride])
    return width, height, rows


def write_png(path, width, height, rows):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    raw = b"".join(b"\0" + r for r in rows)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    open(path, "wb").write(png)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("dir")
    p.add_argument("out")
    p.add_argument("--columns", type=int, default=6)
    p.add_argument("--count", type=int, default=12)
    a = p.parse_args()
    thumbs = sorted(f for f in os.listdir(os.path.join(a.dir, "thumbs")) if f.endswith(".png"))[:a.count]
    if not thumbs:
        sys.exit(f"{a.dir}/thumbs: no thumbnails (run remix with --html)")
    images = [read_png(os.path.join(a.dir, "thumbs", f)) for f in thumbs]
    w, h = images[0][0], images[0][1]
    cols = min(a.columns, len(images))
    lines = (len(images) + cols - 1) // cols
    white = b"\xff" * (3 * w)
    rows = []
    for line in range(lines):
        for y in range(h):
            rows.append(b"".join(images[line * cols + c][2][y] if line * cols + c < len(images) else white
                                 for c in range(cols)))
    write_png(a.out, cols * w, lines * h, rows)


if __name__ == "__main__":
    main()
