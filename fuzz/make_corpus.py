#!/usr/bin/env python3
"""make_corpus.py BIN_DIR OUT_DIR: the fuzz targets' seed corpus, OUT_DIR/<target>/.

The hand-written seeds (fuzz/corpus/<target>/: assignment files, --set values, metadata) are
copied; the image seeds are made here, so that no generated file is committed: real screenshots
of a few scenes at small sizes (rendered by the chapter programs in BIN_DIR), every PNG form
(grey, grey+alpha, palette with tRNS, 16-bit, interlaced, text chunks before and after the
pixels), a JPEG, and the grading tests' hostile files (a TIFF bomb named .png, a PNG whose header
claims 100000 x 100000, a truncated PNG, a PNG with a bad CRC, an empty file).
"""
import os
import shutil
import struct
import subprocess
import sys
import zlib

bindir, out = sys.argv[1], sys.argv[2]
here = os.path.dirname(os.path.abspath(__file__))
shutil.rmtree(out, ignore_errors=True)
for t in ("fuzz_image", "fuzz_compare", "fuzz_assignment", "fuzz_set", "fuzz_metadata"):
    os.makedirs(os.path.join(out, t), exist_ok=True)
    src = os.path.join(here, "corpus", t)
    for f in os.listdir(src) if os.path.isdir(src) else []:
        shutil.copy(os.path.join(src, f), os.path.join(out, t, f))
img = os.path.join(out, "fuzz_image")


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def png(w, h, colour, depth, rows, extra_before=b"", extra_after=b"", interlace=0):
    ihdr = struct.pack(">IIBBBBB", w, h, depth, colour, 0, 0, interlace)
    raw = b"".join(b"\0" + r for r in rows)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + extra_before + chunk(b"IDAT", zlib.compress(raw)) + extra_after + chunk(b"IEND", b"")


def write(name, data):
    with open(os.path.join(img, name), "wb") as f:
        f.write(data)


text = chunk(b"tEXt", b"lab:scene\0intro") + chunk(b"zTXt", b"lab:parameters\0\0" + zlib.compress(b"width=2 factor=3"))
write("rgb8-text.png", png(4, 2, 2, 8, [bytes(range(12)), bytes(range(12, 24))], text, chunk(b"tEXt", b"after\0the pixels")))
write("grey1.png", png(8, 2, 0, 1, [b"\xa5", b"\x5a"]))
write("grey-alpha.png", png(2, 2, 4, 8, [b"\x10\x20\x30\x40", b"\x50\x60\x70\x80"]))
write("palette-trns.png", png(4, 1, 3, 8, [b"\0\1\2\1"], chunk(b"PLTE", b"\xff\0\0\0\xff\0\0\0\xff") + chunk(b"tRNS", b"\x80")))
write("rgba16.png", png(2, 1, 6, 16, [bytes(range(16))]))
write("interlaced.png", png(3, 3, 2, 8, [bytes(range(9)) * 1, bytes(range(9, 18)), bytes(range(18, 27))], interlace=1))
write("claims-100000.png", b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 100000, 100000, 8, 2, 0, 0, 0)) + chunk(b"IEND", b""))
good = png(16, 16, 2, 8, [bytes((x * 7 + y * 13) % 256 for x in range(48)) for y in range(16)])
write("truncated.png", good[: len(good) // 2])
bad = bytearray(good)
bad[-20] ^= 0xFF
write("bad-crc.png", bytes(bad))
write("empty.png", b"")
entries = [(256, 3, 1, 8192), (257, 3, 1, 4096), (258, 3, 1, 8), (259, 3, 1, 1), (262, 3, 1, 1),
           (273, 4, 1, 4096), (277, 3, 1, 1024), (278, 3, 1, 1), (279, 4, 1, 8192 * 1024)]
ifd = struct.pack("<H", len(entries)) + b"".join(struct.pack("<HHII", *e) for e in entries) + struct.pack("<I", 0)
write("tiff-bomb.png", b"II*\x00" + struct.pack("<I", 8) + ifd)
# Real screenshots, small, with their metadata; and one as a JPEG.
for ch, scene, size in (("primitives", "intro", "64x40"), ("lighting", "spot", "48x32"), ("textures", "texture2d", "40x30")):
    path = os.path.join(img, f"{ch}-{scene}.png")
    subprocess.run([os.path.join(bindir, ch), "--headless", "--scene", scene, "--size", size, "--screenshot", path],
                   check=True, capture_output=True)
oiiotool = shutil.which("oiiotool")
if oiiotool:
    subprocess.run([oiiotool, os.path.join(img, "primitives-intro.png"), "--ch", "R,G,B", "-o", os.path.join(img, "intro.jpg")],
                   check=True, capture_output=True)
# The comparator: a few byte strings (sizes from the first four bytes).
for i, seed in enumerate([b"\x10\x10\x00\x00" + bytes(range(256)), b"\x05\x07\xff\x03" + b"\0\xff" * 64, b"\x27\x27\x00\x00" + b"\x80" * 300]):
    with open(os.path.join(out, "fuzz_compare", f"seed{i}"), "wb") as f:
        f.write(seed)
print(f"make_corpus: {sum(len(os.listdir(os.path.join(out, t))) for t in os.listdir(out))} seeds in {out}")
