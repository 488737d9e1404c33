#!/usr/bin/env python3
"""Writes the small height-field images of the conformance suite (tests/conformance/data/).

Run from anywhere: python3 tools/make-height-images.py. The images are committed; rerunning
gives the same bytes. PNGs are written by hand (zlib + struct) so no imaging library is needed,
with no gAMA or sRGB chunk (the heights are the stored values).
"""
import math
import os
import struct
import zlib

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'tests', 'conformance', 'data')


def chunk(kind, body):
    return struct.pack('>I', len(body)) + kind + body + struct.pack('>I', zlib.crc32(kind + body) & 0xffffffff)


def write_png(name, width, height, depth, ctype, rows, palette=None):
    raw = b''.join(b'\x00' + row for row in rows)
    data = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', width, height, depth, ctype, 0, 0, 0))
    if palette:
        data += chunk(b'PLTE', b''.join(bytes(c) for c in palette))
    data += chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b'')
    with open(os.path.join(OUT, name), 'wb') as f:
        f.write(data)


def hills(x, z, w, h):
    """Rolling hills, a crater and a sharp ridge, 0..1."""
    u, v = x / (w - 1), z / (h - 1)
    base = 0.45 + 0.2 * math.sin(6.0 * u) * math.cos(5.0 * v)
    r = math.hypot(u - 0.65, v - 0.4)
    crater = 0.35 * math.exp(-((r - 0.18) / 0.06) ** 2) - 0.25 * math.exp(-(r / 0.12) ** 2)
    ridge = 0.3 * max(0.0, 1.0 - abs(u - 0.25) * 12.0) * (1.0 - v)
    return min(1.0, max(0.0, base + crater + ridge))


def main():
    os.makedirs(OUT, exist_ok=True)
    w, h = 33, 25  # 8-bit grey
    write_png('hf_gray8.png', w, h, 8, 0,
              [bytes(int(round(255 * hills(x, z, w, h))) for x in range(w)) for z in range(h)])
    w, h = 48, 40  # 16-bit grey: a dome with ripples finer than 8 bits hold
    rows = []
    for z in range(h):
        row = b''
        for x in range(w):
            u, v = x / (w - 1) - 0.5, z / (h - 1) - 0.5
            d = 0.6 - 1.2 * (u * u + v * v) + 0.002 * math.sin(40 * u) * math.sin(33 * v)
            row += struct.pack('>H', int(round(65535 * min(1.0, max(0.0, d)))))
        rows.append(row)
    write_png('hf_gray16.png', w, h, 16, 0, rows)
    w, h = 20, 16  # palette: heights are the indices times 256, whatever the colours
    palette = [(255 - i, i, (i * 7) % 256) for i in range(256)]
    write_png('hf_palette.png', w, h, 8, 3,
              [bytes(int(200 * hills(x, z, w, h)) for x in range(w)) for z in range(h)], palette)


main()
