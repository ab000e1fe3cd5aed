#!/usr/bin/env python3
"""labgrade assignment FILE --student ID: the README's example file prints one command line per
task, the variant drawn reproducibly from (seed, student, task); --json says the same; the
printed command renders a screenshot whose metadata has the drawn parameters; and every bad file
is one line naming the task and the problem, exit 2, before anything is printed."""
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


EXAMPLE = '''[assignment]
name = "Lab 2: primitives"
seed = "2026-fall"                  # variants are drawn reproducibly from (seed, student, task)

[[task]]
name = "first-program"              # unique within the file
points = 2
chapter = "primitives"
scene = "intro"

[[task]]
name = "stipple"
points = 3
chapter = "primitives"
scene = "stipple"
size = "800x600"                    # optional: the scene's own size otherwise
set = { factor = "2" }              # fixed parameters, as --set values
vary = { width = ["1", "2", "3"] }  # per-student: one value drawn from each list
'''
path = os.path.join(work, "lab2.toml")
open(path, "w").write(EXAMPLE)


def sheet(student, *extra):
    return subprocess.run([labgrade, "assignment", path, "--student", student, *extra], capture_output=True, text=True)


p = sheet("alice")
lines = p.stdout.splitlines()
check(p.returncode == 0 and lines[0] == "# Lab 2: primitives - alice (2 tasks, 5 points)", f"the sheet's title: {lines[:1]}")
check(lines[1].startswith("# Run each line in an empty folder, with the course's programs on your PATH") and
      "Windows zip" in lines[2], f"where the programs are, for a student: {lines[1:3]}")
check(lines[3:5] == ["# first-program (2 points): submit first-program.png as this line writes it, labels and all (no --no-labels)",
                     "primitives --headless --lang en --scene intro --screenshot first-program.png"], f"task 1: {lines[3:5]}")
stip = [l for l in lines if "--scene stipple" in l]
check(len(stip) == 1 and stip[0].startswith("primitives --headless --lang en --scene stipple --size 800x600 --set factor=2 --set width=")
      and stip[0].endswith(" --screenshot stipple.png"), f"task 2 as the issue writes it: {stip}")
check(sheet("alice").stdout == p.stdout, "the same student gets the same sheet")
drawn = {}
for k in range(9):
    s = f"student{k:02d}"
    w = [l for l in sheet(s).stdout.splitlines() if "width=" in l][0].split("width=")[1].split()[0]
    drawn[s] = w
check(set(drawn.values()) == {"1", "2", "3"}, f"9 students draw every width: {sorted(set(drawn.values()))}")
j = json.loads(sheet("alice", "--json").stdout)
t = j["tasks"][1]
check(j["assignment"] == "Lab 2: primitives" and j["max_score"] == 5 and t["name"] == "stipple" and t["points"] == 3
      and t["parameters"] == {"factor": "2", "width": stip[0].split("width=")[1].split()[0]} and " ".join(t["command"]) == stip[0],
      f"--json says the same: {t}")
# The printed command works as printed, and the screenshot carries the drawn parameters.
run_dir = os.path.join(work, "alice")
os.makedirs(run_dir)
env = dict(os.environ, PATH=bindir + os.pathsep + os.environ["PATH"])
r = subprocess.run(stip[0], shell=True, cwd=run_dir, env=env, capture_output=True, text=True)
check(r.returncode == 0 and os.path.exists(os.path.join(run_dir, "stipple.png")), f"the command renders stipple.png ({r.stderr.strip()[-200:]})")
if shutil.which("oiiotool") and os.path.exists(os.path.join(run_dir, "stipple.png")):
    info = subprocess.run(["oiiotool", "--info", "-v", os.path.join(run_dir, "stipple.png")], capture_output=True, text=True).stdout
    check(f"width={t['parameters']['width']}" in info and "factor=2" in info and "800 x  600" in info.replace("800 x 600", "800 x  600"),
          "its metadata has the drawn width, factor=2 and 800 x 600")

# Bad files: one line, exit 2, naming the task and the problem.
bad = {
    "unknown task key": (EXAMPLE.replace('scene = "intro"', 'scene = "intro"\ncolour = "red"'), "task 'first-program': unknown key 'colour'"),
    "unknown chapter": (EXAMPLE.replace('chapter = "primitives"\nscene = "intro"', 'chapter = "shading"\nscene = "intro"'), "task 'first-program': unknown chapter 'shading'"),
    "unknown scene": (EXAMPLE.replace('scene = "intro"', 'scene = "nosuch"'), "task 'first-program': unknown scene 'nosuch'"),
    "unknown parameter": (EXAMPLE.replace('set = { factor = "2" }', 'set = { colour = "2" }'), "task 'stipple': unknown parameter 'colour'"),
    "refused value": (EXAMPLE.replace('["1", "2", "3"]', '["1", "2", "99"]'), "task 'stipple': invalid value '99' for width"),
    "duplicate task": (EXAMPLE.replace('name = "stipple"', 'name = "first-program"'), "task 'first-program': the name is used twice"),
    "no assignment table": (EXAMPLE.replace("[assignment]", "[lab]"), "unknown key 'lab'"),
    "TOML syntax": (EXAMPLE.replace('points = 3', 'points = = 3'), "line 13"),
    "points zero": (EXAMPLE.replace("points = 3", "points = 0"), "task 'stipple': points must be a number above 0"),
    "set and vary": (EXAMPLE.replace('set = { factor = "2" }', 'set = { width = "2" }'), "task 'stipple': 'width' is both in set and in vary"),
    "no seed": (EXAMPLE.replace('seed = "2026-fall"', ""), "seed must be a string"),
}
for what, (text, want) in bad.items():
    f = os.path.join(work, what.replace(" ", "_") + ".toml")
    open(f, "w").write(text)
    p = subprocess.run([labgrade, "assignment", f, "--student", "alice"], capture_output=True, text=True)
    err = p.stderr.strip().splitlines()
    check(p.returncode == 2 and p.stdout == "" and len(err) == 1 and want in err[0] and f in err[0], f"{what}: {err}")
p = subprocess.run([labgrade, "assignment", os.path.join(work, "missing.toml"), "--student", "a"], capture_output=True, text=True)
check(p.returncode == 2 and "not a readable file" in p.stderr, f"a missing file: {p.stderr.strip()}")
finish()
