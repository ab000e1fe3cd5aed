#!/usr/bin/env python3
"""A reference that cannot be rendered is an error row naming the program's own message, for the
right variants only. labgrade renders each chapter's variants with one --render-list process
(per worker: --jobs 1 here, so one list holds them all) and maps each failing line back to its variant: here a stand-in chapter program (a wrapper
around the real one) spoils every line of the scene `points` with `--size 0x0`, so every
`points` row is an error quoting "invalid size '0x0'", while `intro`, rendered in the same
lists, passes.

Without an assignment, references are read from --references: their headers at the start, their
pixels when a row first needs them. A reference whose header reads but whose pixels are cut off is
an error row for the rows that need it, naming it; a submission of another scene still passes.
A reference whose label boxes (lab:labels) cannot be read makes a program's row an error naming
the reference, not the student's fail."""
import csv
import os
import struct
import zlib
import shutil
import subprocess
import sys

from gradecheck import check, finish

labgrade, bindir, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
fake = os.path.join(work, "bin")
os.makedirs(fake)
# labgrade finds the chapter programs beside itself.
shutil.copy(labgrade, os.path.join(fake, "labgrade"))
real = os.path.join(os.path.abspath(bindir), "primitives")
wrapper = os.path.join(fake, "primitives")
with open(wrapper, "w") as f:
    f.write(f"""#!/bin/sh
if [ "$1" = "--render-list" ]; then
  sed -i 's/--scene points /--scene points --size 0x0 /' "$2"
fi
exec '{real}' "$@"
""")
os.chmod(wrapper, 0o755)

asg = os.path.join(work, "lab.toml")
open(asg, "w").write('''[assignment]
name = "reference failure (test)"
seed = "ctest"

[[task]]
name = "first"
points = 1
chapter = "primitives"
scene = "intro"

[[task]]
name = "points"
points = 1
chapter = "primitives"
scene = "points"
vary = { point_size = ["4", "8", "12"] }
''')
subs = os.path.join(work, "submissions")
for s in ["ana", "bogdan", "carmen", "dan", "elena", "florin"]:
    d = os.path.join(subs, s)
    os.makedirs(d)
    subprocess.run([real, "--headless", "--scene", "intro", "--screenshot", os.path.join(d, "intro.png")], check=True, capture_output=True)
    subprocess.run([real, "--headless", "--scene", "points", "--screenshot", os.path.join(d, "points.png")], check=True, capture_output=True)
out = os.path.join(work, "out")
p = subprocess.run([os.path.join(fake, "labgrade"), "batch", "--assignment", asg, "--submissions", subs, "--out", out,
                    "--cache", os.path.join(work, "cache"), "--quiet", "--jobs", "1"], capture_output=True, text=True)
check(p.returncode == 1, f"the batch ends with exit 1 (errors present), not a crash: {p.returncode} {p.stderr[-300:]!r}")
rows = list(csv.DictReader(open(os.path.join(out, "grades.csv"), encoding="utf-8")))
first = [r for r in rows if r["task"] == "first"]
pts = [r for r in rows if r["task"] == "points"]
check(len(first) == 6 and all(r["verdict"] == "pass" for r in first), f"intro, rendered in the same lists, passes: {[r['verdict'] for r in first]}")
check(len(pts) == 6 and all(r["verdict"] == "error" for r in pts), f"every points row is an error: {[r['verdict'] for r in pts]}")
want = "the reference could not be rendered (primitives --scene points failed: invalid size '0x0'"
check(all(want in r["reason"] for r in pts), f"each names the line's own message: {pts[0]['reason'] if pts else None!r}")
left = [f for f in os.listdir(os.path.join(work, "cache")) if f.startswith(".")]
check(not left, f"no list or temporary picture left in the cache: {left}")

committed = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "reference_images", "primitives")
refs = os.path.join(work, "refs")
os.makedirs(os.path.join(refs, "primitives"))
for scene in ("points", "lines"):
    shutil.copy(os.path.join(committed, scene + ".png"), os.path.join(refs, "primitives", scene + ".png"))
cut = os.path.join(refs, "primitives", "lines.png")
data = open(cut, "rb").read()
open(cut, "wb").write(data[: len(data) // 2])
subs2 = os.path.join(work, "class2", "ana", "primitives")
os.makedirs(subs2)
for scene in ("points", "lines"):
    shutil.copy(os.path.join(committed, scene + ".png"), os.path.join(subs2, scene + ".png"))
out2 = os.path.join(work, "out2")
p = subprocess.run([labgrade, "batch", "--submissions", os.path.join(work, "class2"), "--references", refs, "--out", out2,
                    "--quiet"], capture_output=True, text=True)
check(p.returncode == 1, f"a cut-off reference: exit 1, not a crash: {p.returncode} {p.stderr[-300:]!r}")
rows = {r["scene"]: r for r in csv.DictReader(open(os.path.join(out2, "grades.csv"), encoding="utf-8"))}
check(rows.get("points", {}).get("verdict") == "pass", f"points, whose reference is whole, passes: {rows.get('points')}")
lines = rows.get("lines", {})
check(lines.get("verdict") == "error" and "the reference '" in lines.get("reason", "") and "lines.png' is unreadable"
      in lines.get("reason", ""), f"lines is an error naming its reference: {lines.get('reason')!r}")


# A reference whose lab:labels cannot be read, against a program: an error row, the reference named.
def with_labels(src, dst, text):
    d = open(src, "rb").read()
    i, out = 8, d[:8]
    while i < len(d):
        n = struct.unpack(">I", d[i:i + 4])[0]
        kind, body = d[i + 4:i + 8], d[i + 8:i + 8 + n]
        if kind == b"tEXt" and body.startswith(b"lab:labels\0"):
            body = b"lab:labels\0" + text
        out += struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
        i += 12 + n
    open(dst, "wb").write(out)


refs3 = os.path.join(work, "refs3", "primitives")
os.makedirs(refs3)
with_labels(os.path.join(committed, "lines.png"), os.path.join(refs3, "lines.png"), b"not,a,box")
prog = os.path.join(work, "class3", "ana", "primitives")
os.makedirs(prog)
subprocess.run([real, "--scene", "lines", "--export-glut", os.path.join(prog, "lines.c")], check=True, capture_output=True)
out3 = os.path.join(work, "out3")
p = subprocess.run([labgrade, "batch", "--submissions", os.path.join(work, "class3"), "--references", os.path.dirname(refs3),
                    "--out", out3, "--quiet"], capture_output=True, text=True)
rows = {r["scene"]: r for r in csv.DictReader(open(os.path.join(out3, "grades.csv"), encoding="utf-8"))}
r = rows.get("lines", {})
check(p.returncode == 1 and r.get("verdict") == "error" and "lines.png' cannot be used: the reference's lab:labels cannot be read"
      in r.get("reason", ""), f"unreadable label boxes: an error row naming the reference: {r.get('verdict')} {r.get('reason')!r}")
finish()
