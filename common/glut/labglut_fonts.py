#!/usr/bin/env python3
"""Writes labglut's bitmap fonts (labglut_fonts.h) from the X11 fonts GLUT's own were made from.

Usage: labglut_fonts.py OUT.h NAME=PCF[,PCF_UNICODE] ...   (run by the build: common/CMakeLists.txt)

GLUT's seven bitmap fonts (GLUT_BITMAP_8_BY_13 ... GLUT_BITMAP_TIMES_ROMAN_24) are X11 fonts turned
into glBitmap images: the misc-fixed 8x13 and 9x15 faces (Debian's xfonts-base) and Adobe's
Helvetica 10, 12, 18 and Times 10, 24 at 75 dpi (xfonts-75dpi). This script reads those fonts in
X's own PCF format and lays every glyph out as GLUT does, so that a student's glutBitmapString
draws under `labgrade run` the pixels it draws in a freeglut window:

  - each code 0..255 is one image of the font's full height, `max ascent + max descent + 1` rows
    over all the font's glyphs, bottom row first (glBitmap's order), one bit a pixel, most
    significant bit leftmost, rows padded to whole bytes; its width is the glyph's advance;
  - the baseline is `max descent + 1` rows above the image's bottom (glBitmap's yorig), the pen at
    its left edge (xorig 0): the ink sits where X draws it relative to the pen, and what lies
    outside the advance box is cut, as in GLUT;
  - a code the font has no glyph for is blank, as wide as the space (so is code 0, which no GLUT
    call draws);
  - the Adobe faces draw ' ` and - as X fonts of GLUT's time did, as the quotes and the minus
    (U+2019, U+2018, U+2212, read from the font's ISO 10646 edition).

ctest/run/freeglut_fonts.c holds the result against freeglut's own tables, glyph by glyph, and
ctest/run/freeglut_shapes.sh against a freeglut window's pixels.
"""
import gzip
import os
import struct
import sys

# PCF table types (X.Org's pcf.h).
PCF_ACCELERATORS, PCF_METRICS, PCF_BITMAPS, PCF_BDF_ENCODINGS, PCF_BDF_ACCELERATORS = 1 << 1, 1 << 2, 1 << 3, 1 << 5, 1 << 8


def read_pcf(path):
    """The glyphs of a PCF font: ({code: (left bearing, ascent, advance, rows of 0/1)}, name)."""
    data = gzip.open(path).read() if path.endswith(".gz") else open(path, "rb").read()
    if data[:4] != b"\x01fcp":
        sys.exit(f"labglut_fonts.py: {path} is not a PCF font")
    (count,) = struct.unpack_from("<i", data, 4)
    tables = {}
    for i in range(count):
        kind, _fmt, _size, offset = struct.unpack_from("<iiii", data, 8 + 16 * i)
        tables[kind] = offset

    def table(kind):  # where a table's data starts, its format word and its byte order
        (fmt,) = struct.unpack_from("<i", data, tables[kind])
        return tables[kind] + 4, fmt, (">" if fmt & 4 else "<")

    off, fmt, e = table(PCF_METRICS)
    metrics = []
    if fmt & 0x100:  # compressed: five bytes a glyph, each biased by 0x80
        (n,) = struct.unpack_from(e + "h", data, off)
        metrics = [[b - 0x80 for b in data[off + 2 + 5 * i: off + 7 + 5 * i]] for i in range(n)]
    else:
        (n,) = struct.unpack_from(e + "i", data, off)
        metrics = [list(struct.unpack_from(e + "5h", data, off + 4 + 12 * i)) for i in range(n)]

    off, fmt, e = table(PCF_BITMAPS)
    (n,) = struct.unpack_from(e + "i", data, off)
    starts = struct.unpack_from(e + "%di" % n, data, off + 4)
    sizes = struct.unpack_from(e + "4i", data, off + 4 + 4 * n)
    bits = data[off + 20 + 4 * n: off + 20 + 4 * n + sizes[fmt & 3]]
    pad, unit = 1 << (fmt & 3), 1 << ((fmt >> 4) & 3)
    msb_bit, msb_byte = bool(fmt & 8), bool(fmt & 4)
    glyphs = []
    for i, (lsb, rsb, advance, ascent, descent) in enumerate(metrics):
        w = rsb - lsb
        stride = ((w + 7) // 8 + pad - 1) // pad * pad
        rows = []
        for r in range(ascent + descent):
            row = bits[starts[i] + r * stride: starts[i] + (r + 1) * stride]
            if not msb_byte and unit > 1:  # bytes within a scan unit are stored least significant first
                row = b"".join(row[k:k + unit][::-1] for k in range(0, len(row), unit))
            rows.append([(row[x // 8] >> (7 - x % 8 if msb_bit else x % 8)) & 1 for x in range(w)])
        glyphs.append((lsb, ascent, descent, advance, rows))

    off, fmt, e = table(PCF_BDF_ENCODINGS)
    min2, max2, min1, max1, _default = struct.unpack_from(e + "5h", data, off)
    per_row = max2 - min2 + 1
    index = struct.unpack_from(e + "%dH" % (per_row * (max1 - min1 + 1)), data, off + 10)
    codes = {}
    for j, g in enumerate(index):
        if g != 0xFFFF:
            codes[((min1 + j // per_row) << 8) | (min2 + j % per_row)] = g
    return glyphs, codes


def layout(latin1, unicode_edition):
    """GLUT's layout of one font: (height, yorig, [(advance, bytes)] for codes 0..255)."""
    glyphs, codes = read_pcf(latin1)
    height = max(g[1] for g in glyphs) + max(g[2] for g in glyphs) + 1
    yorig = max(g[2] for g in glyphs) + 1
    chosen = {c: glyphs[codes[c]] for c in range(1, 256) if c in codes}
    if unicode_edition:
        u_glyphs, u_codes = read_pcf(unicode_edition)
        for c, u in ((ord("'"), 0x2019), (ord("`"), 0x2018), (ord("-"), 0x2212)):
            if u in u_codes:
                chosen[c] = u_glyphs[u_codes[u]]
    space = chosen[32][3]
    images = []
    for c in range(256):
        if c not in chosen:
            images.append((space, bytes(height * ((space + 7) // 8))))
            continue
        lsb, ascent, _descent, advance, rows = chosen[c]
        per_row = (advance + 7) // 8
        image = [[0] * (8 * per_row) for _ in range(height)]
        for r, row in enumerate(rows):
            y = yorig + ascent - 1 - r  # the image's row, counted from its bottom
            for col, on in enumerate(row):
                x = lsb + col
                if on and 0 <= y < height and 0 <= x < 8 * per_row:
                    image[y][x] = 1
        images.append((advance, bytes(sum(bit << (7 - k) for k, bit in enumerate(row[8 * b: 8 * b + 8]))
                                      for row in image for b in range(per_row))))
    return height, yorig, images


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__.split("\n\n")[1])
    out = ["/* labglut's bitmap fonts, written by common/glut/labglut_fonts.py from the X11 fonts named below",
           " * at build time: do not edit. Each code's image: its advance width, then its rows bottom first. */",
           "struct labglut_bitmap_font { const char* name; int height; float yorig; const unsigned char* widths;",
           "                             const unsigned int* starts; const unsigned char* bits; };"]
    for arg in argv[2:]:
        name, files = arg.split("=", 1)
        paths = files.split(",")
        height, yorig, images = layout(paths[0], paths[1] if len(paths) > 1 else None)
        starts, bits = [], bytearray()
        for advance, image in images:
            starts.append(len(bits))
            bits += image
        out.append(f"/* {name}: {paths[0]} */")
        out.append(f"static const unsigned char {name}_widths[256] = {{")
        out += ["  " + ",".join(str(a) for a, _ in images[i:i + 32]) + "," for i in range(0, 256, 32)]
        out.append("};")
        out.append(f"static const unsigned int {name}_starts[256] = {{")
        out += ["  " + ",".join(str(s) for s in starts[i:i + 16]) + "," for i in range(0, 256, 16)]
        out.append("};")
        out.append(f"static const unsigned char {name}_bits[{len(bits)}] = {{")
        out += ["  " + ",".join(str(b) for b in bits[i:i + 32]) + "," for i in range(0, len(bits), 32)]
        out.append("};")
        out.append(f"static const struct labglut_bitmap_font {name} = "
                   f"{{\"{name}\", {height}, {yorig}.0f, {name}_widths, {name}_starts, {name}_bits}};")
    tmp = argv[1] + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(out) + "\n")
    os.replace(tmp, argv[1])  # never a half-written header for the compiler


if __name__ == "__main__":
    main(sys.argv)
