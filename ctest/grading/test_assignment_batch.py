#!/usr/bin/env python3
"""labgrade batch --assignment over a generated class: each (student, task) gets exactly the
expected verdict, score and flags, and the totals are out of the assignment's points.

tasks: first-program (2 points, primitives intro), stipple (3 points, factor=3 fixed, width
varied over 1..3), points (1 point, point_size varied over 4, 8, 12).
students: honest (everything right: 6/6), lazy (only first-program: 2/6, two "missing"), twice
(stipple submitted twice, once right: counted once with a note), copier (the public
reference_images/primitives/stipple.png for stipple: fail, flagged), other (stipple of another
width: fail "another variant"), forger (another width with lab:parameters edited to its own:
fail, flagged "metadata edited"), extra (an unrelated scene besides: listed in extras.csv),
cheat (honest's stipple, honest having another width: fail, flagged pixel-identical), copier2
(the file of the public references given with --references, which here is not the scene's
default render: fail, flagged as identical to the public reference all the same).
"""
import csv
import json
import os
import shutil
import subprocess
import sys

from gradecheck import check, finish

labgrade, bindir, refs, work = sys.argv[1:5]
bindir = os.path.abspath(bindir)
shutil.rmtree(work, ignore_errors=True)
subs = os.path.join(work, "submissions")
out = os.path.join(work, "out")
os.makedirs(subs)


asg = os.path.join(work, "lab.toml")
open(asg, "w").write('''[assignment]
name = "Lab 2 (test)"
seed = "ctest"

[[task]]
name = "first-program"
points = 2
chapter = "primitives"
scene = "intro"

[[task]]
name = "stipple"
points = 3
chapter = "primitives"
scene = "stipple"
set = { factor = "3" }
vary = { width = ["1", "2", "3"] }

[[task]]
name = "points"
points = 1
chapter = "primitives"
scene = "points"
vary = { point_size = ["4", "8", "12"] }
''')


SHEETS = {}


def sheet(student):
    if student not in SHEETS:
        SHEETS[student] = _sheet(student)
    return SHEETS[student]


def _sheet(student):
    return json.loads(subprocess.run([labgrade, "assignment", asg, "--student", student, "--json"], capture_output=True, text=True, check=True).stdout)


QUEUE = []  # the students' renders: all drawn by one --render-list process (flush)


def render(student, task, path, override=None):
    t = [x for x in sheet(student)["tasks"] if x["name"] == task][0]
    cmd = [os.path.join(bindir, t["command"][0])] + t["command"][1:-1] + [path]
    if override:
        cmd = cmd[:-2] + ["--set", override] + cmd[-2:]
    QUEUE.append(cmd)
    return t


def flush():
    by_program = {}
    for cmd in QUEUE:  # a list line is split at blanks: the screenshot path relative to `work`
        by_program.setdefault(cmd[0], []).append(" ".join(cmd[1:-1] + [os.path.relpath(cmd[-1], work)]))
    for exe, lines in by_program.items():
        listing = os.path.join(work, "renders.list")
        open(listing, "w").write("\n".join(lines) + "\n")
        subprocess.run([exe, "--render-list", listing], check=True, capture_output=True, cwd=work)
    QUEUE.clear()


def folder(name):
    d = os.path.join(subs, name)
    os.makedirs(d, exist_ok=True)
    return d


def other_width(student):
    w = sheet(student)["tasks"][1]["parameters"]["width"]
    return str(1 + int(w) % 3)


for s in ["honest", "lazy", "twice", "copier", "other", "forger", "extra", "cheat", "copier2"]:
    d = folder(s)
    if s != "lazy":
        render(s, "first-program", os.path.join(d, "first-program.png"))
        render(s, "points", os.path.join(d, "points.png"))
    else:
        render(s, "first-program", os.path.join(d, "first-program.png"))
    if s in ("honest", "extra"):
        render(s, "stipple", os.path.join(d, "stipple.png"))
    if s == "twice":
        render(s, "stipple", os.path.join(d, "stipple.png"))
        render(s, "stipple", os.path.join(d, "stipple-old.png"), "width=" + other_width(s))
    if s == "copier":
        shutil.copy(os.path.join(refs, "primitives", "stipple.png"), os.path.join(d, "stipple.png"))
    if s == "other":
        render(s, "stipple", os.path.join(d, "stipple.png"), "width=" + other_width(s))
    if s == "forger":
        t = render(s, "stipple", os.path.join(d, "raw.png"), "width=" + other_width(s))
        flush()
        real = subprocess.run(["oiiotool", "--info", "-v", os.path.join(d, "raw.png")], capture_output=True, text=True).stdout
        params = [l for l in real.splitlines() if "lab:parameters" in l][0].split('"')[1]
        forged = " ".join(("width=" + t["parameters"]["width"]) if kv.startswith("width=") else kv for kv in params.split())
        subprocess.run(["oiiotool", os.path.join(d, "raw.png"), "--attrib", "lab:parameters", forged, "-o", os.path.join(d, "stipple.png")], check=True)
        os.remove(os.path.join(d, "raw.png"))
    if s == "copier2":  # first-program and points right, stipple copied from the public references
        public = os.path.join(work, "public", "primitives")
        os.makedirs(public)
        subprocess.run([os.path.join(bindir, "primitives"), "--headless", "--scene", "stipple", "--set", "factor=5", "--screenshot",
                        os.path.join(public, "stipple.png")], check=True, capture_output=True)
        shutil.copy(os.path.join(public, "stipple.png"), os.path.join(d, "stipple.png"))
    if s == "extra":
        subprocess.run([os.path.join(bindir, "primitives"), "--headless", "--scene", "shading", "--screenshot", os.path.join(d, "shading.png")],
                       check=True, capture_output=True)
flush()
# cheat submits the stipple of a classmate given another width (honest's or extra's).
cheat_w = sheet("cheat")["tasks"][1]["parameters"]["width"]
source = [s for s in ("honest", "extra") if sheet(s)["tasks"][1]["parameters"]["width"] != cheat_w]
check(bool(source), "a classmate with another width to copy from")
shutil.copy(os.path.join(subs, source[0], "stipple.png"), os.path.join(subs, "cheat", "stipple.png"))

p = subprocess.run([labgrade, "batch", "--assignment", asg, "--submissions", subs, "--out", out, "--cache", os.path.join(work, "cache"), "--quiet",
                    "--references", os.path.join(work, "public")],
                   capture_output=True, text=True)
check(p.returncode == 1, f"exit 1 (not everything passed): {p.returncode} {p.stderr.strip()[-300:]}")
rows = list(csv.DictReader(open(os.path.join(out, "grades.csv"), encoding="utf-8")))
check(len(rows) == 9 * 3, f"one row per (student, task): {len(rows)}")
check(list(rows[0].keys()) == ["student", "name", "email", "task", "chapter", "scene", "file", "verdict", "score", "max_score", "reason", "flags"], "the columns")


def row(s, t):
    return [r for r in rows if r["student"] == s and r["task"] == t][0]


def expect(s, t, verdict, score, reason=None, flag=None):
    r = row(s, t)
    ok = r["verdict"] == verdict and float(r["score"]) == score and (reason is None or reason in r["reason"]) and (flag is None or flag in r["flags"])
    check(ok, f"{s}/{t}: {verdict} {score} ({r['verdict']} {r['score']}: {r['reason'][:90]} | {r['flags'][:90]})")


for t, pts in [("first-program", 2), ("stipple", 3), ("points", 1)]:
    expect("honest", t, "pass", pts)
expect("lazy", "first-program", "pass", 2)
expect("lazy", "stipple", "missing", 0, "missing")
expect("lazy", "points", "missing", 0, "missing")
expect("twice", "stipple", "pass", 3, "submitted 2 times, counted once")
expect("copier", "stipple", "fail", 0, "another variant", "identical to the public reference")
expect("copier2", "stipple", "fail", 0, "another variant", "identical to the public reference")
expect("other", "stipple", "fail", 0, "another variant: rendered with width=")
expect("forger", "stipple", "fail", 0, None, "metadata edited")
expect("extra", "stipple", "pass", 3)
expect("cheat", "stipple", "fail", 0, "another variant", "pixel-identical to the submission of " + source[0])
check("pixel-identical" not in row("honest", "first-program")["flags"], "students of the same variant are not flagged for identical pictures")
check(all(not row(s, "stipple")["flags"] for s in ("honest", "extra", "twice")), "nor is a student whose picture is their own variant's")
totals = {r["student"]: (float(r["score"]), float(r["max_score"])) for r in csv.DictReader(open(os.path.join(out, "totals.csv")))}
check(totals["honest"] == (6, 6) and totals["lazy"] == (2, 6) and totals["copier"] == (3, 6) and totals["twice"] == (6, 6),
      f"totals out of the assignment's points: {totals}")
extras = list(csv.DictReader(open(os.path.join(out, "extras.csv"))))
check(any(e["student"] == "extra" and e["file"] == "shading.png" and "matches no task" in e["reason"] for e in extras), f"extras.csv lists the extra file: {extras}")
res = json.load(open(os.path.join(out, "results.json")))
honest = [s for s in res["students"] if s["student"] == "honest"][0]
check(len(honest["tests"]) == 3 and honest["score"] == 6 and [t["name"] for t in honest["tests"]] == ["first-program", "stipple", "points"],
      "results.json: one test per task")
report = open(os.path.join(out, "report.html"), encoding="utf-8").read()
check("<h2>Tasks</h2>" in report and "<h2>Students</h2>" in report, "the report has per-task and per-student tables")
# The cache: a second run renders nothing new and gives the same grades.
before = sorted(os.listdir(os.path.join(work, "cache")))
subprocess.run([labgrade, "batch", "--assignment", asg, "--submissions", subs, "--out", out + "2", "--cache", os.path.join(work, "cache"), "--quiet",
                "--references", os.path.join(work, "public")], capture_output=True)
check(sorted(os.listdir(os.path.join(work, "cache"))) == before and open(os.path.join(out + "2", "grades.csv")).read() == open(os.path.join(out, "grades.csv")).read(),
      f"cached references reused ({len(before)} renders: one per distinct variant)")
finish()
