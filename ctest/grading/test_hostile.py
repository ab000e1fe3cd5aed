#!/usr/bin/env python3
"""labgrade batch against hostile submissions (issue 14, "a grader no submission can break"):
each one is an error or fail row with its reason, the batch goes on and finishes quickly, every
output parses, and no submission is modified.

- a 4 KB TIFF named intro.png declaring 8192 x 4096 pixels of 1024 channels (it made the whole
  batch abort with std::bad_alloc): refused from its header, "a tiff file, not a PNG";
- a valid 8192 x 8192 PNG (about 200 KB) under a 1200 x 700 scene's name: "size mismatch" from the
  headers, no pixels decoded and no diff image;
- a student folder that is a symbolic link to the references: an error row, nothing graded;
- a folder and a FIFO named *.png: error rows, not skipped; an unreadable folder (when the test
  can drop root to check it): an error row, the batch goes on;
- student names "=HYPERLINK(...)" (a spreadsheet formula), "a b" and "a_b" (one safe name), one
  with invalid UTF-8 and one with a control character: grades.csv neutralises the formula,
  gradescope/ gets one file per student, grades.json and results.json are valid JSON,
  junit.xml valid XML;
- labgrade compare REF T.png --diff T.png is refused (exit 2) and T.png is unchanged.
"""
import csv
import hashlib
import json
import os
import shutil
import struct
import subprocess
import sys

from gradecheck import check, finish
import time
import xml.etree.ElementTree as ET
import zlib

labgrade, exe, refs, work = sys.argv[1:5]
shutil.rmtree(work, ignore_errors=True)
subs = os.path.join(work, "submissions")
out = os.path.join(work, "out")
os.makedirs(subs)


def student(name):
    d = os.path.join(os.fsencode(subs), os.fsencode(name) if isinstance(name, str) else name)
    os.makedirs(d, exist_ok=True)
    return d


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


# The TIFF bomb: a little-endian TIFF whose one IFD claims 8192 x 4096 x 1024 channels.
def tiff_bomb():
    entries = [(256, 3, 1, 8192), (257, 3, 1, 4096), (258, 3, 1, 8), (259, 3, 1, 1), (262, 3, 1, 1),
               (273, 4, 1, 4096), (277, 3, 1, 1024), (278, 3, 1, 1), (279, 4, 1, 8192 * 1024)]
    ifd = struct.pack("<H", len(entries))
    for tag, typ, count, value in entries:
        ifd += struct.pack("<HHII", tag, typ, count, value)
    ifd += struct.pack("<I", 0)
    data = b"II*\x00" + struct.pack("<I", 8) + ifd
    return data + b"\0" * (4096 - len(data))


m = student("mallory")
os.makedirs(os.path.join(m, b"primitives"))
with open(os.path.join(m, b"primitives", b"intro.png"), "wb") as f:
    f.write(tiff_bomb())
ihdr = struct.pack(">IIBBBBB", 8192, 8192, 8, 2, 0, 0, 0)
raw = zlib.compress(b"\0" * (8192 * 3 + 1) * 8192, 9)
with open(os.path.join(m, b"primitives", b"lines.png"), "wb") as f:
    f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", raw) + chunk(b"IEND", b""))
os.makedirs(os.path.join(m, b"folder.png"))
os.mkfifo(os.path.join(m, b"pipe.png"))
os.symlink(os.path.join(refs, "primitives"), os.path.join(subs, "linked"))
# Names: a formula, two names that sanitise alike, invalid UTF-8, a control character.
for name in ["=HYPERLINK(\"x\")", "a b", "a_b", b"caf\xe9-latin1", "tab\x01name"]:
    d = student(name)
    shutil.copy(os.path.join(refs, "primitives", "points.png"), os.path.join(d, b"points.png"))
# An unreadable folder: root reads it anyway, so that part runs only where the batch can run as
# an ordinary user (setpriv, as root) or already does.
blocked = os.path.join(m, b"blocked")
os.makedirs(blocked)
shutil.copy(os.path.join(refs, "primitives", "points.png"), os.path.join(blocked, b"points.png"))
os.chmod(blocked, 0)
as_user = []
nobody = ["setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"]
# ... and only where that user can reach the test's folder (a clone in a mode-700 folder: not)
reachable = os.geteuid() == 0 and shutil.which("setpriv") and \
    subprocess.run(nobody + ["/usr/bin/test", "-x", os.path.dirname(os.path.abspath(work))]).returncode == 0
if os.geteuid() == 0 and shutil.which("setpriv") and not reachable:
    print("skip the unreadable folder: user nobody cannot reach " + os.path.dirname(os.path.abspath(work)))
if reachable:
    as_user = nobody
    for root, dirs, files in os.walk(work):
        for x in dirs + files:
            p = os.path.join(root, x)
            if p != os.fsdecode(blocked) and not os.path.islink(p):
                os.chmod(p, 0o777 if os.path.isdir(p) else 0o666)
    os.chmod(work, 0o777)
    os.chmod(subs, 0o777)
check_blocked = bool(as_user) or os.geteuid() != 0


def digest():
    h = {}
    for root, dirs, files in os.walk(os.fsencode(subs)):
        for x in files:
            p = os.path.join(root, x)
            if os.path.isfile(p) and not os.path.islink(p) and os.access(p, os.R_OK):
                h[p] = hashlib.sha256(open(p, "rb").read()).hexdigest()
    return h


before = digest()
t0 = time.time()
proc = subprocess.run(as_user + [labgrade, "batch", "--submissions", subs, "--references", refs, "--out", out, "--quiet"],
                      capture_output=True)
seconds = time.time() - t0
check(proc.returncode == 1, f"the batch finishes with exit 1 (failures present), not a crash: {proc.returncode} {proc.stderr[-300:]!r}")
check(seconds < 30, f"in {seconds:.1f} s")
check(digest() == before, "no submission modified")

rows = list(csv.DictReader(open(os.path.join(out, "grades.csv"), encoding="utf-8", errors="strict")))


def row(student, file):
    for r in rows:
        if r["student"].lstrip("'") == student and r["file"] == file:
            return r
    return None


def expect(student, file, verdict, reason):
    r = row(student, file)
    check(r is not None and r["verdict"] == verdict and reason in r["reason"],
          f"{student}/{file}: {verdict}, '{reason}' ({r['verdict'] + ': ' + r['reason'] if r else 'no row'})")


expect("mallory", "primitives/intro.png", "error", "a tiff file, not a PNG")
expect("mallory", "primitives/lines.png", "fail", "size mismatch")
check(not os.path.exists(os.path.join(out, "diffs", "mallory")) or not any("lines" in f for f in os.listdir(os.path.join(out, "diffs", "mallory"))),
      "no diff image for the size mismatch")
expect("mallory", "folder.png", "error", "a folder named like an image")
expect("mallory", "pipe.png", "error", "not a regular file")
expect("linked", "", "error", "symbolic link")
if check_blocked:
    expect("mallory", "blocked", "error", "ermission denied")
else:
    print("skip the unreadable folder: running as root without setpriv, or nobody cannot reach the folder")
formula = [r for r in rows if "HYPERLINK" in r["student"]]
check(len(formula) == 1 and formula[0]["student"].startswith("'="), f"the formula is neutralised: {formula[0]['student'] if formula else None!r}")
check(row("a b", "points.png")["verdict"] == "pass" and row("a_b", "points.png")["verdict"] == "pass", "a b and a_b both graded")
gs = os.listdir(os.path.join(out, "gradescope"))
names = set()
for f in gs:
    names.add(json.load(open(os.path.join(out, "gradescope", f), encoding="utf-8")).get("student", f))
check(len(gs) == len({r["student"] for r in rows if r["student"]}), f"one gradescope file per student ({len(gs)}: {sorted(gs)})")
for f in ["grades.json", "results.json"]:
    try:
        json.loads(open(os.path.join(out, f), "rb").read().decode("utf-8", errors="strict"))
        check(True, f + " is valid UTF-8 JSON")
    except (ValueError, UnicodeDecodeError) as e:
        check(False, f"{f} is valid UTF-8 JSON: {e}")
try:
    ET.parse(os.path.join(out, "junit.xml"))
    check(True, "junit.xml parses")
except ET.ParseError as e:
    check(False, f"junit.xml parses: {e}")

# compare must not overwrite what it compares.
t = os.path.join(work, "t.png")
shutil.copy(os.path.join(refs, "primitives", "lines.png"), t)
h = hashlib.sha256(open(t, "rb").read()).hexdigest()
p = subprocess.run([labgrade, "compare", os.path.join(refs, "primitives", "points.png"), t, "--diff", t], capture_output=True, text=True)
check(p.returncode == 2 and "being compared" in p.stderr and len(p.stderr.strip().splitlines()) == 1, f"--diff onto the test image refused: {p.returncode} {p.stderr!r}")
check(hashlib.sha256(open(t, "rb").read()).hexdigest() == h, "the test image is unchanged")
os.chmod(blocked, 0o755)

# Many failures: SIGINT stops a batch of 300 cleanly (exit 130, no temporary file left), and a
# full run's report links the diff images beyond the first 60 instead of embedding them all.
many = os.path.join(work, "many")
one = os.path.join(work, "wrong-faces.png")
subprocess.run([exe, "--headless", "--scene", "faces", "--set", "front_face=GL_CW", "--screenshot", one], check=True, capture_output=True)
for k in range(300):
    d = os.path.join(many, f"s{k:03d}")
    os.makedirs(d)
    shutil.copy(one, os.path.join(d, "faces.png"))
stop_out = os.path.join(work, "stopped")
p = subprocess.Popen([labgrade, "batch", "--submissions", many, "--references", refs, "--out", stop_out],
                     stderr=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
first = p.stderr.readline()  # "labgrade: N/300 files graded": the workers are busy
p.send_signal(2)
_, err = p.communicate(timeout=60)
err = first + err
left = [os.path.join(r, f) for r, _, fs in os.walk(stop_out) for f in fs if f.startswith(".") or f.endswith(".tmp")]
check(p.returncode == 130 and "interrupted (SIGINT)" in err and "files graded" in first, f"SIGINT stops the batch: exit {p.returncode}, {err.strip().splitlines()[-1:]}")
check(not left, f"no temporary files left behind ({left[:3]})")
check(not os.path.exists(os.path.join(stop_out, "grades.csv")), "no grades written by an interrupted batch")
# The full run needs more failures than the report embeds (60), not 300: the first 64 students.
some = os.path.join(work, "some")
for k in range(64):
    shutil.copytree(os.path.join(many, f"s{k:03d}"), os.path.join(some, f"s{k:03d}"))
full_out = os.path.join(work, "full")
p = subprocess.run([labgrade, "batch", "--submissions", some, "--references", refs, "--out", full_out, "--quiet"], capture_output=True, text=True)
report = open(os.path.join(full_out, "report.html"), encoding="utf-8").read()
check(p.returncode == 1 and report.count("data:image/png;base64") == 60 and report.count('<li><a href="diffs/') == 4,
      f"64 failures: 60 diff images embedded, 4 linked ({report.count('data:image/png;base64')}, {report.count('<li><a href=')})")
check(len(report) < 8_000_000, f"the report stays small: {len(report) // 1000} KB")
finish()
