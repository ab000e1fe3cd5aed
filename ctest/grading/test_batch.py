#!/usr/bin/env python3
"""labgrade batch over a generated class: good copies, mistakes, other formats, corrupt and
foreign files. Checks every verdict, the outputs, and that no submission was modified."""
import csv
import hashlib
import json
import os
import shutil
import struct
import subprocess
import sys

from gradecheck import check, failures, finish
import xml.etree.ElementTree as ET
import zlib

labgrade, exe, refs, work = sys.argv[1:5]
oiiotool = shutil.which("oiiotool")
shutil.rmtree(work, ignore_errors=True)
subs = os.path.join(work, "submissions")
out = os.path.join(work, "out")
os.makedirs(subs)


def student(name):
    d = os.path.join(subs, name)
    os.makedirs(d, exist_ok=True)
    return d


def render(path, scene, *sets):
    args = [exe, "--headless", "--scene", scene, "--screenshot", path]
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, check=True, capture_output=True)


def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


expected = {}  # (student, file) -> (verdict, substring of reason or None)

# alice: renders of her own, matched by their metadata (file names are hers).
a = student("alice")
render(os.path.join(a, "my intro.png"), "intro")
render(os.path.join(a, "lines-final.png"), "lines")
expected[("alice", "my intro.png")] = ("pass", None)
expected[("alice", "lines-final.png")] = ("pass", None)

# bob: GL-level mistakes, and a file matched by its path only (metadata stripped by oiiotool).
b = student("bob")
render(os.path.join(b, "faces.png"), "faces", "front_face=GL_CW")
render(os.path.join(b, "shading.png"), "shading", "shade=GL_SMOOTH")
expected[("bob", "faces.png")] = ("fail", None)
expected[("bob", "shading.png")] = ("fail", None)
os.makedirs(os.path.join(b, "primitives"))
shutil.copy(os.path.join(refs, "primitives", "points.png"), os.path.join(b, "primitives", "points.png"))
expected[("bob", "primitives/points.png")] = ("pass", None)

# carol: the same pictures in other forms.
c = student("carol")
os.makedirs(os.path.join(c, "primitives"))
ref_raster = os.path.join(refs, "primitives", "raster.png")
if oiiotool:
    subprocess.run([oiiotool, ref_raster, "-d", "uint16", "-o", os.path.join(c, "primitives", "raster.png")], check=True)
    subprocess.run([oiiotool, os.path.join(refs, "primitives", "polygons.png"), "--ch", "R,G,B", "-o",
                    os.path.join(c, "primitives", "polygons.png")], check=True)
    subprocess.run([oiiotool, os.path.join(refs, "primitives", "intro.png"), "--chsum:weight=.2126,.7152,.0722,0", "-o",
                    os.path.join(c, "primitives", "intro.png")], check=True)
    # A JPEG at full quality without chroma subsampling is close enough; an ordinary JPEG
    # smears the colour edges of a flat-shaded scene and fails, with the reason saying why.
    subprocess.run([oiiotool, os.path.join(refs, "primitives", "shading.png"), "--ch", "R,G,B", "--attrib", "jpeg:subsampling",
                    "4:4:4", "--quality", "100", "-o", os.path.join(c, "primitives", "shading.jpg")], check=True)
    subprocess.run([oiiotool, os.path.join(refs, "primitives", "faces.png"), "--ch", "R,G,B", "--quality", "80", "-o",
                    os.path.join(c, "primitives", "faces.jpg")], check=True)
    expected[("carol", "primitives/raster.png")] = ("pass", "uint16")
    expected[("carol", "primitives/polygons.png")] = ("pass", "no alpha channel")
    expected[("carol", "primitives/intro.png")] = ("fail", "grey image expanded")  # colour lost: a real mistake
    expected[("carol", "primitives/shading.jpg")] = ("pass", "converted from jpeg")
    expected[("carol", "primitives/faces.jpg")] = ("fail", "converted from jpeg")

# dave: broken and foreign files; the batch must go on.
d = student("dave")
with open(ref_raster, "rb") as f:
    data = f.read()
with open(os.path.join(d, "truncated.png"), "wb") as f:
    f.write(data[: len(data) // 2])
expected[("dave", "truncated.png")] = ("error", "truncated or corrupt")
with open(os.path.join(d, "notes.png"), "w") as f:
    f.write("this is not an image\n")
expected[("dave", "notes.png")] = ("error", "not an image")
# A decompression bomb: a valid PNG header claiming 100000 x 100000 pixels.
ihdr = struct.pack(">IIBBBBB", 100000, 100000, 8, 2, 0, 0, 0)
bomb = b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) + png_chunk(b"IDAT", zlib.compress(b"\0" * 1000)) + png_chunk(b"IEND", b"")
with open(os.path.join(d, "bomb.png"), "wb") as f:
    f.write(bomb)
expected[("dave", "bomb.png")] = ("error", "absurd dimensions")
render(os.path.join(d, "unknown.png"), "intro")  # then claim a scene that has no reference
subprocess.run([oiiotool, os.path.join(d, "unknown.png"), "--attrib", "lab:scene", "nosuch", "-o", os.path.join(d, "unknown.png")], check=True)
expected[("dave", "unknown.png")] = ("error", "no reference matches")
with open(os.path.join(d, "readme.txt"), "w") as f:
    f.write("hello\n")
expected[("dave", "readme.txt")] = ("error", "not an image")

# Fingerprints, to prove that grading modifies nothing.
def fingerprints():
    h = {}
    for root, _, files in os.walk(subs):
        for n in files:
            p = os.path.join(root, n)
            with open(p, "rb") as f:
                h[p] = (hashlib.sha256(f.read()).hexdigest(), os.stat(p).st_mtime_ns)
    return h

before = fingerprints()
res = subprocess.run([labgrade, "batch", "--submissions", subs, "--references", refs, "--out", out],
                     capture_output=True, text=True)
print(res.stdout, res.stderr)
check(res.returncode == 1, f"exit status 1 when something failed (got {res.returncode})")
check(fingerprints() == before, "no submission was modified")
check("files graded" in res.stderr, "a progress line was printed")
check("scores are out of the files submitted" in res.stdout, "the summary says scores are out of the files submitted")

rows = list(csv.DictReader(open(os.path.join(out, "grades.csv"))))
check(set(rows[0].keys()) >= {"student", "chapter", "scene", "file", "verdict", "reason"}, "grades.csv has the required columns")
got = {(r["student"], r["file"]): r for r in rows}
check(len(rows) == len(expected), f"one row per submitted file ({len(rows)} rows, {len(expected)} files)")
for key, (verdict, note) in sorted(expected.items()):
    r = got.get(key)
    if r is None:
        check(False, f"row for {key}")
        continue
    check(r["verdict"] == verdict, f"{key[0]}/{key[1]}: {r['verdict']} (want {verdict}): {r['reason'][:90]}")
    if note:
        check(note in r["reason"], f"{key[0]}/{key[1]}: reason mentions '{note}'")

g = json.load(open(os.path.join(out, "grades.json")))
check(len(g["rows"]) == len(rows) and all("verdict" in r for r in g["rows"]), "grades.json holds every row")
check(any("metrics" in r and "bad_pixels" in r["metrics"] for r in g["rows"]), "grades.json holds the metrics")
junit = ET.parse(os.path.join(out, "junit.xml")).getroot()
check(junit.tag == "testsuites" and int(junit.get("tests")) == len(rows), "junit.xml counts every file")
gs = json.load(open(os.path.join(out, "results.json")))
scores = {s["student"]: (s["score"], s["max_score"]) for s in gs["students"]}
check(scores.get("alice") == (2, 2), f"alice scores 2/2 ({scores.get('alice')})")
check(scores.get("bob") == (1, 3), f"bob scores 1/3 ({scores.get('bob')})")
check(os.path.exists(os.path.join(out, "gradescope", "alice.json")), "a Gradescope results file per student")
html = open(os.path.join(out, "report.html")).read()
check("data:image/png;base64," in html and "http" not in html.replace("http-equiv", ""), "report.html embeds its images, no outside resources")
diffs = [r for r in g["rows"] if r.get("diff")]
check(all(os.path.exists(os.path.join(out, r["diff"])) for r in diffs) and len(diffs) >= 3, "diff images for the failures")

# A batch in which everything passes exits 0.
ok_subs = os.path.join(work, "all-good")
os.makedirs(os.path.join(ok_subs, "erin", "primitives"))
shutil.copy(os.path.join(refs, "primitives", "lines.png"), os.path.join(ok_subs, "erin", "primitives", "lines.png"))
res2 = subprocess.run([labgrade, "batch", "--submissions", ok_subs, "--references", refs, "--out", os.path.join(work, "out2"), "--quiet"],
                      capture_output=True, text=True)
check(res2.returncode == 0, "exit 0 when everything passed")
# --out inside --submissions is refused (exit 2).
res3 = subprocess.run([labgrade, "batch", "--submissions", subs, "--references", refs, "--out", os.path.join(subs, "out")],
                      capture_output=True, text=True)
check(res3.returncode == 2 and res3.stderr.count("\n") == 1, "--out inside --submissions is a usage error")

print(f"{len(failures)} failed" if failures else "all batch checks passed")
finish()
