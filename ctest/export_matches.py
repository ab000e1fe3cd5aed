#!/usr/bin/env python3
"""Every scene of a chapter that has a legacy twin, exported as a freeglut program (--export-glut),
is graded the way a student's program is: one "student" submits <chapter>/<scene>.c for every
scene, and `labgrade batch` compiles and runs each in the sandbox (labgrade run: freeglut's
header, labglut over EGL, at the scene's size) and grades its picture against the committed
reference_images/<chapter>/<scene>.png, the reference's label boxes left out (a program draws no
labels). Every exported scene must be a row, and every row must pass.

  export_matches.py CHAPTER_EXE LABGRADE REFERENCES WORK_DIR
"""
import csv
import json
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "grading"))
from gradecheck import check, finish  # noqa: E402

exe, labgrade, refs, work = sys.argv[1:5]
if not os.path.exists("/usr/include/GL/freeglut.h"):
    print("freeglut3-dev is not installed")
    sys.exit(77)
chapter = os.path.basename(exe)
shutil.rmtree(work, ignore_errors=True)
folder = os.path.join(work, "class", "exported", chapter)
os.makedirs(folder)
listed = subprocess.run([exe, "--list-scenes", "--legacy"], capture_output=True, text=True, check=True).stdout
scenes = [line.split()[0] for line in listed.splitlines() if line.strip()]
check(len(scenes) > 0, f"{chapter} has scenes with a legacy twin: {scenes}")
p = subprocess.run([exe, "--scene", "all", "--legacy", "--export-glut", folder + "/"], capture_output=True, text=True)
check(p.returncode == 0, f"--export-glut of every twin scene: exit {p.returncode} {p.stderr[-300:]!r}")
exported = sorted(f[:-2] for f in os.listdir(folder) if f.endswith(".c"))
check(exported == sorted(scenes), f"one program per twin scene: {exported}")

# What draws in desen: a glBegin block, a glRect, a GLU quadric, an evaluator mesh, a GLUT shape,
# pixels, or a call of one of the program's own functions (`axes (1.5);`).
DRAWS = re.compile(r"(glBegin|glRect\w*|glu(Sphere|Cylinder|Disk|PartialDisk)|glEvalMesh\w*|glut(Solid|Wire)\w*|glDrawPixels|"
                   r"glBitmap|glCallList|(?!(for|if|while|return|sizeof)\b)(?!gl)[a-z_]\w*) \(")


def uncommented(text):
    """The line numbers of desen's draws that no comment since the previous draw describes, and whether
    one of desen's comments names the scene's section of the course (the header's "5.3: ...").

    A draw goes on the block above it, and needs no comment of its own, when it is the same call (the same
    glBegin mode, the same function) with nothing between the two but colours and placement: the rows of
    a net, one GL_LINE_STRIP each."""
    lines = text.splitlines()
    section = lines[1].split(":")[0].lstrip(" *")
    start = lines.index("void desen (void)") + 2
    missing, described, cites, inside, previous, between = [], False, False, False, None, False
    placing = re.compile(r"(glColor|glPushMatrix|glPopMatrix|glTranslate|glRotate|glScale|glMultMatrix|glLoadIdentity)")
    for i in range(start, len(lines)):
        s = lines[i].strip()
        if lines[i] == "}":
            break
        if s.startswith(("/*", "* ", "*/")):  # a comment, or the next line of one
            described = True
            cites = cites or section in s
        elif inside:
            inside = not s.startswith("glEnd")
        elif DRAWS.match(s):
            call = s.split(",")[0] if s.startswith("glBegin") else s.split(" (")[0]
            if not described and (call != previous or between):
                missing.append(i + 1)
            described, inside, previous, between = False, s.startswith("glBegin"), call, False
        elif s and not placing.match(s) and s not in ("{", "}"):
            between = True
    return missing, cites


# A student reads them: no line wider than 120 columns (issue 30); the longest programs are named.
sizes = []
for name in exported:
    lines = open(os.path.join(folder, name + ".c"), encoding="utf-8").read().splitlines()
    wide = [i + 1 for i, l in enumerate(lines) if len(l) > 120]
    check(not wide, f"{name}.c: lines wider than 120 columns: {wide[:5]}")
    # ... and at most 1,000 lines: computed geometry is the loop that computes it, not its vertices.
    check(len(lines) <= 1000, f"{name}.c: {len(lines)} lines (at most 1,000)")
    sizes.append((len(lines), name))
    # ... and commented as the notes comment: every draw says what it draws, and the course's section is named.
    missing, cites = uncommented("\n".join(lines))
    check(not missing, f"{name}.c: draws with no comment saying what they draw, at lines {missing[:8]}")
    check(cites, f"{name}.c: no comment in desen names the course's section")
print("longest: " + ", ".join(f"{n}.c {c} lines" for c, n in sorted(sizes, reverse=True)[:3]))

out = os.path.join(work, "graded")
p = subprocess.run([labgrade, "batch", "--submissions", os.path.join(work, "class"), "--references", refs,
                    "--out", out, "--quiet", "--pictures"], capture_output=True, text=True)
print(p.stderr.strip().splitlines()[-1] if p.stderr.strip() else "(labgrade printed nothing)")
check(p.returncode == 0, f"labgrade batch: exit {p.returncode} (0: every program passed)")
rows = list(csv.DictReader(open(os.path.join(out, "grades.csv"), encoding="utf-8")))
check(sorted(r["scene"] for r in rows) == sorted(scenes), "one row per exported program")
for r in rows:
    ok = r["verdict"] == "pass" and r["reason"].endswith("[the program's picture]")
    check(ok, f"{r['file']}: {r['verdict']}: {r['reason']}")
    # A reference with labels: its boxes were left out, and said so.
    if ok and "lab:labels" in open(os.path.join(refs, chapter, r["scene"] + ".png"), "rb").read().decode("latin-1"):
        check("not compared" in r["reason"], f"{r['file']}: the reference's label boxes were left out")
# A window is redrawn (uncovered, resized): every program draws the same picture the second and the
# third time, from the state its display function leaves (issue 30: no glPushAttrib; the display
# function ends by putting back what its first calls assume). Each program with an idle callback
# that asks for a redraw, three redraws later, against its first picture: the one batch drew and
# kept (--pictures, named in grades.json; the idle callback changes nothing before the first display).
first = {os.path.basename(r["file"])[:-2]: os.path.join(out, r["picture"])
         for r in json.load(open(os.path.join(out, "grades.json"), encoding="utf-8"))["rows"] if r.get("picture")}
check(sorted(first) == exported, f"batch --pictures kept each program's picture: {sorted(first)}")
redraw = os.path.join(work, "redraw")
os.makedirs(redraw)
for name in exported:
    src = open(os.path.join(folder, name + ".c"), encoding="utf-8").read()
    hook = "    glutDisplayFunc (desen);\n"
    check(hook in src, f"{name}.c: main registers desen")
    prog = os.path.join(redraw, name + ".c")
    open(prog, "w", encoding="utf-8").write(src.replace(hook, hook + "    glutIdleFunc (glutPostRedisplay);\n"))
    fourth = os.path.join(redraw, f"{name}-3.png")
    r = subprocess.run([labgrade, "run", prog, "--frames", "3", "--screenshot", fourth, "--quiet"], capture_output=True,
                       text=True)
    check(r.returncode == 0, f"{name}.c redrawn, --frames 3: exit {r.returncode} {r.stderr[-200:]!r}")
    if name in first and r.returncode == 0:
        r = subprocess.run([labgrade, "compare", first[name], fourth], capture_output=True, text=True)
        check("max diff 0/0/0" in r.stdout, f"{name}.c: the fourth picture is the first: {r.stdout.strip()[:120]}")
finish()
