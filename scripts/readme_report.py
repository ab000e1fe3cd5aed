#!/usr/bin/env python3
"""readme_report.py [BUILD_DIR]: makes the README's pictures of a graded class (docs/report.png,
the class's page, and docs/report-student.png, one student's section shown alone) from a class it
makes itself: README's example assignment with a roster of 30 students, 10 of whom go wrong
(a wrong colour in lab1.c, another variant's stipple, nothing handed in, a crash), some folders
named as students name them. Needs the build (BUILD_DIR, default build/) and Debian's chromium.

    scripts/readme_report.py build        # then look at docs/report.png and docs/report-student.png
"""
import os
import shutil
import subprocess
import sys
import tempfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
build = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build"))
bindir = os.path.join(build, "bin")
labgrade = os.path.join(bindir, "labgrade")
env = dict(os.environ, PATH=bindir + os.pathsep + os.environ.get("PATH", ""))
chromium = shutil.which("chromium") or shutil.which("chromium-browser")
if not chromium:
    sys.exit("readme_report: no chromium (apt install chromium) to take the report's picture")
work = tempfile.mkdtemp(prefix="readme-report-")
try:
    asg = os.path.join(work, "lab2.toml")
    open(asg, "w").write('''[assignment]
name = "Lab 2: primitives"
seed = "2026-fall"
roster = "students.csv"

[[task]]
name = "stipple"
points = 3
chapter = "primitives"
scene = "stipple"
vary = { pattern = ["0x0F0F", "0xAAAA", "0x00FF"] }

[[task]]
name = "lab1"
points = 5
chapter = "primitives"
scene = "intro"
source = "lab1.c"
''')
    first = ["Ana", "Ioana", "Mihai", "Radu", "Elena", "Andrei", "Maria", "Ştefan", "Cristina", "Vlad"]
    last = ["Popescu", "Ionescu", "Dumitrescu", "Stan"]
    people = [(f"{first[i % 10]} {last[i // 10 % 4]}") for i in range(30)]
    ids = [p.lower().replace(" ", ".").replace("ş", "s") for p in people]
    open(os.path.join(work, "students.csv"), "w", encoding="utf-8").write(
        "student,name\n" + "".join(f"{i},{p}\n" for i, p in zip(ids, people)))
    course = open(os.path.join(root, "ctest", "run", "course_1_1_fixed.c")).read()
    wrong = course.replace("glColor3f (1.0, 0.0, 0.0);", "glColor3f (1.0, 0.0, 1.0);")
    crash = "int main (void) { return *(volatile int*) 0; }\n"
    klass = os.path.join(work, "class")
    for k, (sid, name) in enumerate(zip(ids, people)):
        if k in (5, 17):
            continue  # nothing handed in
        d = os.path.join(klass, name if k % 7 == 2 else sid)  # some folders named as students write them
        os.makedirs(d)
        sheet = subprocess.run([labgrade, "assignment", asg, "--student", sid], capture_output=True, text=True, env=env, check=True)
        for line in sheet.stdout.splitlines():
            if line and not line.startswith("#"):
                subprocess.run(line, shell=True, cwd=d, env=env, check=True, capture_output=True)
        if k in (3, 11, 20):  # another variant's stipple
            subprocess.run([os.path.join(bindir, "primitives"), "--headless", "--scene", "stipple", "--set", "pattern=0x3333",
                            "--screenshot", os.path.join(d, "stipple.png")], check=True, capture_output=True)
        src = wrong if k in (1, 8, 14, 26) else crash if k == 23 else course
        open(os.path.join(d, "Lab1.c" if k == 9 else "lab1.c"), "w").write(src)
    out = os.path.join(work, "grades")
    p = subprocess.run([labgrade, "batch", "--assignment", asg, "--submissions", klass, "--out", out, "--quiet"],
                       capture_output=True, text=True)
    print(p.stdout.strip())
    docs = os.path.join(root, "docs")
    os.makedirs(docs, exist_ok=True)
    for name, url, size in [("report.png", "", "1280,1500"), ("report-student.png", "#student-" + ids[1], "1280,760")]:
        subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", f"--window-size={size}",
                        f"--screenshot={os.path.join(docs, name)}", "file://" + os.path.join(out, "report.html") + url],
                       check=True, capture_output=True)
        print(f"readme_report: docs/{name}")
finally:
    shutil.rmtree(work, ignore_errors=True)
