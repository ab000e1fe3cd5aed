#!/usr/bin/env python3
"""labgrade gradescope-bundle: the bundle is made from an assignment file, then run as Gradescope
runs it in a fresh folder (AUTOGRADER_ROOT instead of /autograder): setup.sh (with the suite's
programs already built: LAB_PREBUILT_BIN), a student's files in submission/ with Gradescope's
submission_metadata.json naming the student, run_autograder, and results/results.json with one
test per task, scored out of the assignment's points. One task is a program (source = "lab1.c",
the course's 1.1 program corrected): compiled and run in the sandbox inside the autograder. The
submission is not modified."""
import hashlib
import json
import os
import shutil
import subprocess
import sys

from gradecheck import check, finish

labgrade, bindir, work = sys.argv[1:4]
bindir = os.path.abspath(bindir)
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
asg = os.path.join(work, "lab.toml")
open(asg, "w").write('''[assignment]
name = "Lab 2 (gradescope)"
seed = "gs"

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
vary = { width = ["1", "2", "3"] }

[[task]]
name = "lab1"
points = 4
chapter = "primitives"
scene = "intro"
source = "lab1.c"
''')
program = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "run", "course_1_1_fixed.c")
bundle = os.path.join(work, "bundle")
p = subprocess.run([labgrade, "gradescope-bundle", asg, "--out", bundle], capture_output=True, text=True)
check(p.returncode == 0, f"the bundle is made: {p.stdout.strip()[-200:]} {p.stderr.strip()}")
for f in ["setup.sh", "run_autograder", "assignment.toml", "chapters.txt", "suite/CMakeLists.txt", "suite/scripts/install-deps.sh"]:
    check(os.path.exists(os.path.join(bundle, f)), f"bundle/{f}")
check(open(os.path.join(bundle, "chapters.txt")).read() == "primitives\n", "chapters.txt names the assignment's chapters")
check(not os.path.exists(os.path.join(bundle, "suite", "build")), "no build output in the bundle")
p = subprocess.run([labgrade, "gradescope-bundle", asg, "--out", bundle], capture_output=True, text=True)
check(p.returncode == 2 and "is not empty" in p.stderr, "a non-empty --out is refused")


def gradescope(student_email, tasks, bundle=bundle, asg=asg, sheet_for=None):
    """A fresh /autograder: source/ (the bundle), submission/ (the student's files), then setup and run.
    sheet_for: whose task sheet the files are made from (default: the email)."""
    root = os.path.join(work, "ag-" + os.path.basename(bundle) + "-" + student_email.split("@")[0])
    shutil.copytree(bundle, os.path.join(root, "source"))
    sub = os.path.join(root, "submission")
    os.makedirs(sub)
    json.dump({"users": [{"email": student_email, "name": "A Student"}]}, open(os.path.join(root, "submission_metadata.json"), "w"))
    sheet = json.loads(subprocess.run([labgrade, "assignment", asg, "--student", sheet_for or student_email, "--json"],
                                      capture_output=True, text=True, check=True).stdout)
    for t in sheet["tasks"]:
        if t["name"] in tasks and t["name"] == "lab1":
            shutil.copy(program, os.path.join(sub, "lab1.c"))
        elif t["name"] in tasks:
            cmd = [os.path.join(bindir, t["command"][0])] + t["command"][1:-1] + [os.path.join(sub, t["screenshot"])]
            subprocess.run(cmd, check=True, capture_output=True)
    digest = {f: hashlib.sha256(open(os.path.join(sub, f), "rb").read()).hexdigest() for f in os.listdir(sub)}
    env = dict(os.environ, AUTOGRADER_ROOT=root, LAB_PREBUILT_BIN=bindir)
    s = subprocess.run([os.path.join(root, "source", "setup.sh")], env=env, capture_output=True, text=True)
    check(s.returncode == 0, f"setup.sh: {s.stdout.strip()[-200:]} {s.stderr.strip()[-200:]}")
    r = subprocess.run([os.path.join(root, "source", "run_autograder")], env=env, capture_output=True, text=True)
    check(r.returncode == 0, f"run_autograder exits 0: {r.stderr.strip()[-300:]}")
    check({f: hashlib.sha256(open(os.path.join(sub, f), "rb").read()).hexdigest() for f in os.listdir(sub)} == digest, "the submission is untouched")
    return json.load(open(os.path.join(root, "results", "results.json")))


res = gradescope("ana@example.edu", ["first-program", "stipple", "lab1"])
check(res["score"] == 9 and res["max_score"] == 9 and [t["name"] for t in res["tests"]] == ["first-program", "stipple", "lab1"]
      and all(t["score"] == t["max_score"] for t in res["tests"]), f"a complete submission: 9 of 9, one test per task ({res.get('score')})")
check("[the program's picture]" in res["tests"][2].get("output", ""), f"lab1.c was run: {res['tests'][2].get('output')!r}")
res = gradescope("dan@example.edu", ["first-program"])
check(res["score"] == 2 and res["max_score"] == 9 and "missing" in res["tests"][1]["output"]
      and "missing" in res["tests"][2]["output"], f"missing tasks: 2 of 9 ({res.get('score')})")

# Issue 46: with a roster, Gradescope's email and the task sheet's id are one student, one variant.
# Ana's sheet is made for her id; without the roster the email would draw another width.
roster_asg = os.path.join(work, "roster-lab.toml")
open(os.path.join(work, "class.csv"), "w").write("student;name;email\nana.popescu;Ana Popescu;Ana.Popescu@Example.edu\n")
open(roster_asg, "w").write('''[assignment]
name = "Lab 2 (gradescope, roster)"
seed = "gs-roster"
roster = "class.csv"

[[task]]
name = "stipple"
points = 3
chapter = "primitives"
scene = "stipple"
vary = { width = ["1", "2", "3", "4", "5", "6", "7", "8"] }
''')
no_roster = os.path.join(work, "no-roster.toml")
open(no_roster, "w").write(open(roster_asg).read().replace('roster = "class.csv"\n', ""))


def width_for(who, f=roster_asg):
    sheet = json.loads(subprocess.run([labgrade, "assignment", f, "--student", who, "--json"], capture_output=True,
                                      text=True, check=True).stdout)
    return sheet["tasks"][0]["parameters"].get("width")


check(width_for("ana.popescu", no_roster) != width_for("ana@example.edu", no_roster),
      "without a roster the email and the id draw other widths (the case the roster must settle)")
check(width_for("Ana.Popescu@Example.edu") == width_for("ana.popescu") == width_for("Ana Popescu"),
      "with the roster, the sheet for her email or her name is her id's")
rb = os.path.join(work, "roster-bundle")
p = subprocess.run([labgrade, "gradescope-bundle", roster_asg, "--out", rb], capture_output=True, text=True)
check(p.returncode == 0 and os.path.exists(os.path.join(rb, "roster.csv")), f"the roster goes in the bundle: {p.stdout.strip()[-160:]}")
res = gradescope("ana.popescu@example.edu", ["stipple"], bundle=rb, asg=roster_asg, sheet_for="ana.popescu")
check(res.get("score") == 3, f"her id's sheet, graded by Gradescope from her email: 3 of 3 ({res.get('score')}, "
      f"{[t.get('output', '')[:80] for t in res.get('tests', [])]})")
res = gradescope("mallory@example.edu", ["stipple"], bundle=rb, asg=roster_asg, sheet_for="ana.popescu")
check(res.get("score") == 0 and "not on the class's roster" in res.get("output", ""),
      f"an email not on the roster: 0, and the student told ({res.get('output')!r})")
finish()
