#!/usr/bin/env python3
"""Draws fmu-template/model.png, the icon of every railfmu FMU.

A wheelset seen from the front (two coned wheels on an axle, standing on two
rails) above the sine of a hunting motion. Plain Python (zlib and struct
only), so the icon can be redrawn anywhere:

    python3 fmu-template/make_icon.py fmu-template/model.png
"""

import math
import struct
import sys
import zlib

SIZE = 128
BACKGROUND = (255, 255, 255, 0)
STEEL = (70, 80, 95, 255)
WHEEL = (40, 90, 160, 255)
RAIL = (120, 120, 120, 255)
MOTION = (200, 60, 40, 255)


def blank():
    return [[BACKGROUND for _ in range(SIZE)] for _ in range(SIZE)]


def fill(img, x0, y0, x1, y1, colour):
    for y in range(max(0, int(y0)), min(SIZE, int(y1))):
        for x in range(max(0, int(x0)), min(SIZE, int(x1))):
            img[y][x] = colour


def polygon(img, points, colour):
    """Fills a convex or concave polygon by the even-odd rule at pixel centres."""
    n = len(points)
    for y in range(SIZE):
        yc = y + 0.5
        xs = []
        for i in range(n):
            (xa, ya), (xb, yb) = points[i], points[(i + 1) % n]
            if (ya <= yc < yb) or (yb <= yc < ya):
                xs.append(xa + (yc - ya) * (xb - xa) / (yb - ya))
        xs.sort()
        for a, b in zip(xs[0::2], xs[1::2]):
            for x in range(max(0, math.ceil(a - 0.5)), min(SIZE, math.floor(b - 0.5) + 1)):
                img[y][x] = colour


def disc(img, cx, cy, r, colour):
    for y in range(SIZE):
        for x in range(SIZE):
            if (x + 0.5 - cx) ** 2 + (y + 0.5 - cy) ** 2 <= r * r:
                img[y][x] = colour


def draw():
    img = blank()
    # Rails: heads and webs.
    for cx in (30, 98):
        fill(img, cx - 8, 74, cx + 8, 80, RAIL)
        fill(img, cx - 2, 80, cx + 2, 90, RAIL)
        fill(img, cx - 9, 90, cx + 9, 93, RAIL)
    # Axle.
    fill(img, 24, 44, 104, 50, STEEL)
    # Coned wheels: larger radius towards the flange (inner) side.
    for cx, inner in ((30, 1), (98, -1)):
        flange = cx + inner * 9
        outer = cx - inner * 9
        polygon(img, [(outer, 30), (flange, 24), (flange, 74), (outer, 70), (outer, 30)], WHEEL)
        fill(img, min(flange, flange + inner * 3), 20, max(flange, flange + inner * 3), 78, WHEEL)
        disc(img, cx, 47, 4, STEEL)
    # Hunting: the lateral displacement of the wheelset along the track.
    for i in range(400):
        t = i / 399
        x = 8 + 112 * t
        y = 110 + 9 * math.sin(2 * math.pi * 2 * t)
        disc(img, x, y, 2.2, MOTION)
    return img


def png(img):
    raw = b"".join(b"\x00" + bytes(c for px in row for c in px) for row in img)

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", SIZE, SIZE, 8, 6, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


if __name__ == "__main__":
    out = sys.argv[1] if len(sys.argv) > 1 else "model.png"
    with open(out, "wb") as f:
        f.write(png(draw()))
