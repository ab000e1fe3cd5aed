#!/usr/bin/env python3
"""Every committed reference's labels are readable (issue 31): no two labels' boxes overlap, two on
the same rows are more than a space apart (9 pixels: closer, "REVERSE_SUBTRACT MIN" reads as one
label), and no label's box touches the picture's edge (a label that reaches the edge is cut by
it). The boxes
are the references' own "lab:labels" metadata: the pixels each label changed, as drawLabels
returns them.

  reference_labels.py REFERENCES
"""
import glob
import os
import struct
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gradecheck import check, finish, text_chunks  # noqa: E402

refs = sys.argv[1]
pngs = sorted(glob.glob(os.path.join(refs, "*", "*.png")))
check(len(pngs) >= 60, f"{len(pngs)} references under {refs}")
labelled = 0
for png in pngs:
    name = os.path.relpath(png, refs)
    with open(png, "rb") as f:
        width, height = struct.unpack(">II", f.read(24)[16:24])
    boxes = [tuple(map(int, b.split(","))) for b in text_chunks(png).get("lab:labels", "").split(";") if b]
    labelled += bool(boxes)
    overlaps = [(a, b) for i, a in enumerate(boxes) for b in boxes[i + 1:]
                if a[0] <= b[2] and b[0] <= a[2] and a[1] <= b[3] and b[1] <= a[3]]
    check(not overlaps, f"{name}: labels overlap: {overlaps[:3]}")
    close = [(a, b) for i, a in enumerate(boxes) for b in boxes[i + 1:]
             if a[1] <= b[3] and b[1] <= a[3] and 0 <= max(b[0] - a[2], a[0] - b[2]) - 1 < 9]
    check(not close, f"{name}: labels on one line less than 9 pixels apart: {close[:3]}")
    edge = [a for a in boxes if a[0] <= 0 or a[1] <= 0 or a[2] >= width - 1 or a[3] >= height - 1]
    check(not edge, f"{name}: labels touching the edge of the {width}x{height} picture: {edge[:3]}")
check(labelled >= 50, f"{labelled} references have labels to check")
finish()
