#!/usr/bin/env python3
"""Writes the small images of the conformance suite (tests/conformance/data/): the height-field
images, and those of image_map, image_pattern and bump_map (img_*).

Run from anywhere: python3 tools/make-height-images.py. The images are committed; rerunning
gives the same bytes. PNGs are written by hand (zlib + struct) so no imaging library is needed,
with no gAMA or sRGB chunk unless one is asked for. The JPEG is made from the PPM of the same
pixels by libjpeg's cjpeg (Debian's libjpeg-turbo-progs), if it is installed.
"""
import math
import os
import shutil
import struct
import subprocess
import zlib

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'tests', 'conformance', 'data')


def chunk(kind, body):
    return struct.pack('>I', len(body)) + kind + body + struct.pack('>I', zlib.crc32(kind + body) & 0xffffffff)


def write_png(name, width, height, depth, ctype, rows, palette=None, trns=None, gama=None):
    raw = b''.join(b'\x00' + row for row in rows)
    data = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', width, height, depth, ctype, 0, 0, 0))
    if gama:
        data += chunk(b'gAMA', struct.pack('>I', int(round(gama * 100000))))
    if palette:
        data += chunk(b'PLTE', b''.join(bytes(c) for c in palette))
    if trns:
        data += chunk(b'tRNS', bytes(trns))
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

    write_mapped_images()


def write_gif(name, width, height, palette, indices, transparent=None, interlaced=False):
    """A GIF89a of 8-bit LZW codes without compression: a clear code every 250 codes keeps
    the codes 9 bits wide."""
    bits = max(1, (len(palette) - 1).bit_length())
    table = b''.join(bytes(c) for c in palette) + bytes(3 * ((1 << bits) - len(palette)))
    data = b'GIF89a' + struct.pack('<HHBBB', width, height, 0x80 | (bits - 1), 0, 0) + table
    if transparent is not None:
        data += b'\x21\xf9\x04\x01\x00\x00' + bytes([transparent]) + b'\x00'
    rows = list(range(height))
    if interlaced:
        rows = list(range(0, height, 8)) + list(range(4, height, 8)) + list(range(2, height, 4)) + list(range(1, height, 2))
    pixels = [indices[y][x] for y in rows for x in range(width)]
    codes = []
    for k in range(0, len(pixels), 250):
        codes += [256] + pixels[k:k + 250]
    codes.append(257)
    acc, nbits, out = 0, 0, bytearray()
    for c in codes:
        acc |= c << nbits
        nbits += 9
        while nbits >= 8:
            out.append(acc & 255)
            acc >>= 8
            nbits -= 8
    if nbits:
        out.append(acc & 255)
    blocks = b''.join(bytes([len(out[k:k + 255])]) + bytes(out[k:k + 255]) for k in range(0, len(out), 255))
    data += b'\x2c' + struct.pack('<HHHHB', 0, 0, width, height, 0x40 if interlaced else 0)
    data += b'\x08' + blocks + b'\x00\x3b'
    with open(os.path.join(OUT, name), 'wb') as f:
        f.write(data)


def colours(x, y, w, h):
    """A picture whose every pixel differs: red across, green down, blue in a checker."""
    return (int(255 * x / (w - 1)), int(255 * y / (h - 1)), 230 if (x + y) % 2 else 40)


def write_mapped_images():
    w, h = 8, 6  # RGB without gamma chunks (sRGB to POV-Ray 3.7), its PPM, and a JPEG of it
    pixels = [[colours(x, y, w, h) for x in range(w)] for y in range(h)]
    write_png('img_rgb.png', w, h, 8, 2, [bytes(c for p in row for c in p) for row in pixels])
    with open(os.path.join(OUT, 'img_rgb.ppm'), 'wb') as f:
        f.write(b'P6\n%d %d\n255\n' % (w, h) + b''.join(bytes(c for p in row for c in p) for row in pixels))
    with open(os.path.join(OUT, 'img_rgb.tga'), 'wb') as f:  # uncompressed, rows bottom up, BGR
        f.write(bytes([0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, w, 0, h, 0, 24, 0]) +
                b''.join(bytes((p[2], p[1], p[0])) for row in reversed(pixels) for p in row))
    w, h = 16, 12
    smooth = [[(int(255 * x / (w - 1)), int(255 * (1 - y / (h - 1))), int(127 + 120 * math.sin(x + y)))
               for x in range(w)] for y in range(h)]
    with open(os.path.join(OUT, 'img_smooth.ppm'), 'wb') as f:
        f.write(b'P6\n%d %d\n255\n' % (w, h) + b''.join(bytes(c for p in row for c in p) for row in smooth))
    if shutil.which('cjpeg'):
        with open(os.path.join(OUT, 'img_smooth.jpg'), 'wb') as f:
            subprocess.run(['cjpeg', '-quality', '95', os.path.join(OUT, 'img_smooth.ppm')], stdout=f, check=True)
    write_png('img_gamma.png', w, h, 8, 2, [bytes(c for p in row for c in p) for row in smooth], gama=1 / 2.2)
    w, h = 6, 4  # RGBA: alpha from opaque (left) to clear (right)
    write_png('img_rgba.png', w, h, 8, 6,
              [bytes(c for x in range(w) for c in (200, 40 * y, 255 - 40 * x, 255 - 51 * x)) for y in range(h)])
    w, h = 4, 4  # a palette of four, the last entry half transparent
    palette = [(255, 0, 0), (0, 160, 0), (20, 40, 255), (250, 250, 250)]
    write_png('img_palette.png', w, h, 8, 3, [bytes((x + 2 * y) % 4 for x in range(w)) for y in range(h)],
              palette, trns=[255, 255, 255, 128])
    w, h = 12, 10  # GIF: four colours, one transparent; and interlaced
    gif_palette = [(255, 0, 0), (0, 160, 0), (20, 40, 255), (250, 250, 250)]
    gif_indices = [[(x // 3 + y // 2) % 4 for x in range(w)] for y in range(h)]
    write_gif('img_palette.gif', w, h, gif_palette, gif_indices, transparent=3)
    write_gif('img_interlaced.gif', w, h, gif_palette, gif_indices, interlaced=True)
    w, h = 24, 16  # grey: a ramp across with a bump, for image_pattern and bump_map
    write_png('img_grey.png', w, h, 8, 0,
              [bytes(min(255, int(200 * x / (w - 1) + 55 * math.exp(-((x - 12) ** 2 + (y - 8) ** 2) / 10)))
                     for x in range(w)) for y in range(h)])


main()
