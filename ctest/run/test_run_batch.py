#!/usr/bin/env python3
"""labgrade batch over a class of program submissions (issue 17): each student's
primitives/intro.c is compiled and run in the sandbox at the scene's size (labgrade run) and its
picture graded against reference_images/primitives/intro.png, beside screenshots as before.

The class, generated from the scene's own exported program: right, wrong colour (the line strip
blue), wrong primitive (GL_LINE_LOOP for the strip), not compiling, crashing, looping; one
student submits a screenshot instead, one a program that is no scene. Every verdict and reason
is checked, the report shows each program's message and the diffs, and no submission changes.
Then the same programs as an assignment's program task (source = "lab1.c"): scores, the
student who submitted nothing, the one who sent the scene's screenshot instead (it answers no
program task), and the task sheet saying what to submit.

  test_run_batch.py LABGRADE PRIMITIVES REFERENCES WORK_DIR
"""
import csv
import hashlib
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "grading"))
from gradecheck import check, finish  # noqa: E402

labgrade, primitives, refs, work = sys.argv[1:5]
shutil.rmtree(work, ignore_errors=True)
subs = os.path.join(work, "class")
out = os.path.join(work, "out")
os.makedirs(subs)
exported = os.path.join(work, "intro.c")
subprocess.run([primitives, "--scene", "intro", "--export-glut", exported], check=True, capture_output=True)
right = open(exported).read()
assert "glColor3f (1.0, 0.0, 0.0);\n    glBegin (GL_LINE_STRIP);" in right, right
# dana drops gluOrtho2D's ';': GCC names that line (found in the export: its header may grow).
ortho = next(i for i, l in enumerate(right.splitlines(), 1) if "gluOrtho2D (0.0, 1200.0, 0.0, 700.0);" in l)
semicolon_line = ortho


def submit(student, text, name="primitives/intro.c"):
    path = os.path.join(subs, student, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


submit("ana", right)
submit("bogdan", right.replace("glColor3f (1.0, 0.0, 0.0);\n    glBegin (GL_LINE_STRIP);",
                               "glColor3f (0.0, 0.0, 1.0);\n    glBegin (GL_LINE_STRIP);"))
submit("cristi", right.replace("glBegin (GL_LINE_STRIP);", "glBegin (GL_LINE_LOOP);"))
submit("dana", right.replace("gluOrtho2D (0.0, 1200.0, 0.0, 700.0);", "gluOrtho2D (0.0, 1200.0, 0.0, 700.0)"))
submit("emil", right.replace("    glFlush ( );\n}", "    *(volatile int*)0 = 1;\n    glFlush ( );\n}"))
submit("flavia", right.replace("    glFlush ( );\n}", "    for (;;) { }\n    glFlush ( );\n}"))
os.makedirs(os.path.join(subs, "gelu", "primitives"))
shutil.copy(os.path.join(refs, "primitives", "intro.png"), os.path.join(subs, "gelu", "primitives", "intro.png"))
submit("horia", right, "primitives/nosuch.c")
expected = {
    ("ana", "primitives/intro.c"): ("pass", "[the program's picture]"),
    ("bogdan", "primitives/intro.c"): ("fail", "bad pixels"),
    ("cristi", "primitives/intro.c"): ("fail", "bad pixels"),
    ("dana", "primitives/intro.c"): ("error", f"does not compile: intro.c:{semicolon_line}: error: expected ';' before 'glMatrixMode'"),
    ("emil", "primitives/intro.c"): ("error", "no picture: intro.c: crashed: SIGSEGV"),
    ("flavia", "primitives/intro.c"): ("error", "no picture: intro.c: no picture after 2 s"),
    ("gelu", "primitives/intro.png"): ("pass", None),
    ("horia", "primitives/nosuch.c"): ("error", "no reference matches"),
}


def digest():
    h = {}
    for r, _, files in os.walk(subs):
        for f in files:
            p = os.path.join(r, f)
            h[p] = hashlib.sha256(open(p, "rb").read()).hexdigest()
    return h


before = digest()
p = subprocess.run([labgrade, "batch", "--submissions", subs, "--references", refs, "--out", out, "--time-limit", "2", "--quiet"],
                   capture_output=True, text=True)
check(p.returncode == 1, f"the batch finishes, exit 1 (failures present): {p.returncode} {p.stderr[-300:]!r}")
rows = {(r["student"], r["file"]): r for r in csv.DictReader(open(os.path.join(out, "grades.csv"), encoding="utf-8"))}
check(set(rows) == set(expected), f"one row per submitted file: {sorted(rows)}")
for key, (verdict, reason) in expected.items():
    r = rows.get(key)
    check(r is not None and r["verdict"] == verdict and (reason is None or reason in r["reason"]),
          f"{key[0]}/{key[1]}: {verdict}{', ' + repr(reason) if reason else ''} ({r['verdict'] + ': ' + r['reason'] if r else 'no row'})")
check(digest() == before, "no submission modified")
report = open(os.path.join(out, "report.html"), encoding="utf-8").read()
check(f"does not compile: intro.c:{semicolon_line}: error: expected" in report and "crashed: SIGSEGV" in report,
      "the report shows the compile and run messages")
diffs = sorted(os.listdir(os.path.join(out, "diffs"))) if os.path.isdir(os.path.join(out, "diffs")) else []
check("bogdan" in diffs and "cristi" in diffs and report.count("data:image/png;base64") >= 2,
      f"a diff (reference | the program's picture | difference) for each failing program: {diffs}")

# ---- the same programs as an assignment's program task (source = "lab1.c") -------------------------
toml = os.path.join(work, "lab1.toml")
with open(toml, "w") as f:
    f.write('[assignment]\nname = "lab 1"\nseed = "test"\n\n'
            '[[task]]\nname = "first-program"\npoints = 2\nchapter = "primitives"\nscene = "intro"\nsource = "lab1.c"\n')
asub = os.path.join(work, "assignment-class")
for student, program in [("ana", "primitives/intro.c"), ("bogdan", "primitives/intro.c"), ("dana", "primitives/intro.c")]:
    os.makedirs(os.path.join(asub, student))
    shutil.copy(os.path.join(subs, student, program), os.path.join(asub, student, "lab1.c"))
os.makedirs(os.path.join(asub, "ion"))  # submitted nothing
# gelu sends the scene's screenshot where the task asks for the program: it answers nothing.
os.makedirs(os.path.join(asub, "gelu"))
shutil.copy(os.path.join(refs, "primitives", "intro.png"), os.path.join(asub, "gelu", "intro.png"))
aout = os.path.join(work, "assignment-out")
p = subprocess.run([labgrade, "batch", "--submissions", asub, "--assignment", toml, "--cache", os.path.join(work, "cache"),
                    "--out", aout, "--time-limit", "2", "--quiet"], capture_output=True, text=True)
check(p.returncode == 1, f"the assignment batch finishes, exit 1: {p.returncode} {p.stderr[-300:]!r}")
arows = {r["student"]: r for r in csv.DictReader(open(os.path.join(aout, "grades.csv"), encoding="utf-8"))}
for student, verdict, score, reason in [("ana", "pass", 2, "[the program's picture]"), ("bogdan", "fail", 0, "bad pixels"),
                                        ("dana", "error", 0, f"does not compile: lab1.c:{semicolon_line}: error: expected ';'"),
                                        ("ion", "missing", 0, "missing"), ("gelu", "missing", 0, "missing")]:
    r = arows.get(student)
    check(r is not None and r["verdict"] == verdict and float(r["score"]) == score and reason in r["reason"],
          f"assignment, {student}: {verdict} {score} ({r['verdict'] + ' ' + r['score'] + ': ' + r['reason'] if r else 'no row'})")
extras = open(os.path.join(aout, "extras.csv"), encoding="utf-8").read()
check("gelu,intro.png,matches no task (primitives/intro is asked as a program: submit lab1.c)" in extras,
      f"a screenshot for a program task is an extra that says what to submit: {extras!r}")
sheet = subprocess.run([labgrade, "assignment", toml, "--student", "ana"], capture_output=True, text=True)
check(sheet.returncode == 0 and "submit lab1.c, a freeglut program" in sheet.stdout, f"the task sheet says what to submit: {sheet.stdout!r}")
finish()
