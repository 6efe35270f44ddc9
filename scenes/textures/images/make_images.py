"""Writes the small test images the image_map, bump_map, image_pattern and height_field
scenes read. Run from anywhere: `python make_images.py` (needs Pillow for GIF and JPEG).
PNG files are written by hand so that the gamma chunks (gAMA, sRGB) are exactly known."""

import math
import struct
import zlib
from pathlib import Path

from PIL import Image

HERE = Path(__file__).resolve().parent


def chunk(kind: bytes, data: bytes) -> bytes:
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))


def write_png(name, w, h, colour_type, depth, rows, extra=()):
    """rows: one bytes object per row (already packed); extra: chunks before IDAT."""
    header = struct.pack(">IIBBBBB", w, h, depth, colour_type, 0, 0, 0)
    raw = b"".join(b"\0" + r for r in rows)
    data = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
    for c in extra:
        data += c
    data += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    (HERE / name).write_bytes(data)


def picture(x, y, w, h):
    """A colourful test picture: hue bands left to right, brightness top to bottom, and
    a dark frame, so that orientation and filtering both show."""
    if x == 0 or y == 0 or x == w - 1 or y == h - 1:
        return (20, 20, 30)
    t = x / (w - 1)
    v = 1.0 - 0.7 * y / (h - 1)
    r = 0.5 + 0.5 * math.cos(2 * math.pi * t)
    g = 0.5 + 0.5 * math.cos(2 * math.pi * (t - 1 / 3))
    b = 0.5 + 0.5 * math.cos(2 * math.pi * (t - 2 / 3))
    if (x // 4 + y // 4) % 2 == 0 and y < h // 3:
        r, g, b = 1.0, 1.0, 1.0
    return tuple(int(255 * c * v + 0.5) for c in (r, g, b))


def rgbe(r, g, b):
    """Radiance's shared-exponent encoding of one colour."""
    m = max(r, g, b)
    if m < 1e-32:
        return bytes(4)
    mant, exp = math.frexp(m)
    scale = mant * 256.0 / m
    return bytes([int(r * scale), int(g * scale), int(b * scale), exp + 128])


def write_hdr(name, w, h, f):
    """A flat (not run-length encoded) Radiance HDR file; f gives linear colours."""
    head = f"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y {h} +X {w}\n".encode()
    body = b"".join(rgbe(*f(x, y)) for y in range(h) for x in range(w))
    (HERE / name).write_bytes(head + body)


def write_exr(name, w, h, f):
    """A minimal uncompressed scanline OpenEXR file with float B, G, R channels."""

    def attr(name, kind, value):
        return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(value)) + value

    chlist = b"".join(c + b"\0" + struct.pack("<iB3xii", 2, 0, 1, 1) for c in (b"B", b"G", b"R"))
    box = struct.pack("<iiii", 0, 0, w - 1, h - 1)
    header = b"\x76\x2f\x31\x01" + struct.pack("<I", 2)
    header += attr("channels", "chlist", chlist + b"\0")
    header += attr("compression", "compression", b"\0")
    header += attr("dataWindow", "box2i", box)
    header += attr("displayWindow", "box2i", box)
    header += attr("lineOrder", "lineOrder", b"\0")
    header += attr("pixelAspectRatio", "float", struct.pack("<f", 1.0))
    header += attr("screenWindowCenter", "v2f", struct.pack("<ff", 0.0, 0.0))
    header += attr("screenWindowWidth", "float", struct.pack("<f", 1.0)) + b"\0"
    rows = []
    for y in range(h):
        px = [f(x, y) for x in range(w)]
        data = b"".join(struct.pack("<f", p[c]) for c in (2, 1, 0) for p in px)
        rows.append(struct.pack("<ii", y, len(data)) + data)
    start = len(header) + 8 * h
    offsets, at = [], start
    for r in rows:
        offsets.append(at)
        at += len(r)
    body = b"".join(struct.pack("<Q", o) for o in offsets) + b"".join(rows)
    (HERE / name).write_bytes(header + body)


def rgb_rows(w, h, f):
    return [bytes(c for x in range(w) for c in f(x, y, w, h)) for y in range(h)]


def hills(x, y, w, h):
    """Smooth terrain in [0, 1]: a few bumps and a ridge."""
    u, v = x / (w - 1), y / (h - 1)
    z = 0.35 * math.exp(-((u - 0.3) ** 2 + (v - 0.35) ** 2) / 0.03)
    z += 0.5 * math.exp(-((u - 0.7) ** 2 + (v - 0.6) ** 2) / 0.05)
    z += 0.15 * (1 + math.sin(9 * u + 4 * v)) / 2
    return min(1.0, z)


def main():
    w, h = 24, 16
    rows = rgb_rows(w, h, picture)
    write_png("picture.png", w, h, 2, 8, rows)
    write_png("picture_gama.png", w, h, 2, 8, rows, [chunk(b"gAMA", struct.pack(">I", 45455))])
    write_png("picture_srgb.png", w, h, 2, 8, rows, [chunk(b"sRGB", b"\0")])
    img = Image.new("RGB", (w, h))
    img.putdata([picture(x, y, w, h) for y in range(h) for x in range(w)])
    img.save(HERE / "picture.tga")
    img.save(HERE / "picture.ppm")
    img.convert("L").save(HERE / "picture.pgm")
    img.save(HERE / "picture.jpg", quality=95, subsampling=0)

    # HDR: the picture in linear light, with a band brighter than white.
    def bright(x, y):
        r, g, b = (((c / 255) ** 2.2) for c in picture(x, y, w, h))
        k = 3.0 if 6 <= y < 9 else 1.0
        return r * k, g * k, b * k

    write_hdr("picture.hdr", w, h, bright)
    write_exr("picture.exr", w, h, bright)

    # RGBA: alpha falls from opaque at the left to clear at the right.
    rgba = [
        bytes(c for x in range(w) for c in (*picture(x, y, w, h), 255 - x * 255 // (w - 1)))
        for y in range(h)
    ]
    write_png("alpha.png", w, h, 6, 8, rgba)

    # Palette image: eight colours in stripes and squares; index 3 is clear in tRNS.
    palette = [(230, 40, 40), (40, 200, 60), (40, 70, 230), (250, 220, 30),
               (240, 240, 240), (30, 30, 30), (200, 60, 220), (40, 210, 220)]
    index = [[(x // 3 + 2 * (y // 4)) % 8 for x in range(w)] for y in range(h)]
    plte = chunk(b"PLTE", bytes(c for p in palette for c in p))
    trns = chunk(b"tRNS", bytes([255, 255, 255, 0]))
    write_png("palette.png", w, h, 3, 8, [bytes(r) for r in index], [plte, trns])
    gif = Image.new("P", (w, h))
    gif.putpalette([c for p in palette for c in p])
    gif.putdata([i for r in index for i in r])
    gif.save(HERE / "palette.gif", transparency=5, interlace=False)
    gif.save(HERE / "palette.tga", compression="tga_rle")
    # POV-Ray 3.7 reads interlaced GIFs without deinterlacing them; keep one to show it.
    gif.save(HERE / "palette_interlaced.gif", transparency=5)

    # Heights: 16-bit grey hills, 8-bit grey bumps, and an 8-bit RGB file whose red and
    # green are the high and low byte (POV-Ray's convention for 8-bit colour files).
    hw, hh = 48, 40
    grey16 = [
        b"".join(struct.pack(">H", int(65535 * hills(x, y, hw, hh))) for x in range(hw))
        for y in range(hh)
    ]
    write_png("hills16.png", hw, hh, 0, 16, grey16)
    grey8 = [bytes(int(255 * hills(x, y, hw, hh)) for x in range(hw)) for y in range(hh)]
    write_png("hills8.png", hw, hh, 0, 8, grey8)
    rg = []
    for y in range(hh):
        row = []
        for x in range(hw):
            v = int(65535 * hills(x, y, hw, hh))
            row += [v >> 8, v & 255, 0]
        rg.append(bytes(row))
    write_png("hills_rg.png", hw, hh, 2, 8, rg)

    # Material numbers without a palette: material_map reads red × 255, so the cells' red
    # values are the numbers 0..11 while green and blue vary (their grey is not the number).
    mw, mh = 12, 8
    numbers = [
        bytes(c for x in range(mw) for c in ((x // 2 + 6 * (y // 4)) % 12, 40 * (x % 5), 200 - 20 * y))
        for y in range(mh)
    ]
    write_png("materials.png", mw, mh, 2, 8, numbers)

    # Bumps: rings for bump_map.
    bw = 32
    rings = [
        bytes(int(127.5 + 127.5 * math.cos(math.hypot(x - 15.5, y - 15.5) * 0.9)) for x in range(bw))
        for y in range(bw)
    ]
    write_png("rings.png", bw, bw, 0, 8, rings)


if __name__ == "__main__":
    main()
