#!/usr/bin/env python3
"""grading.roster (issue 28): a real class as instructors hand it in, graded with a roster.

- an absent student is listed with 0 ("no submission folder"), in grades.csv and totals.csv;
- a folder named as the student writes their name ("Ana Popescu", "IOANA_ŞTEFĂNESCU ") is graded
  as that roster id, with that id's variants, flagged folder-name;
- a Windows-cased file (Lab1.c for lab1.c) is graded, flagged file-name "expected lab1.c; found
  Lab1.c"; a stranger's folder is not graded, listed in extras.csv and on stdout as "not on the
  roster" with the closest roster id; two folders for one student: the exact one graded, the
  other an extra;
- without a roster the summary line says so;
- scene = "all" in a task is refused (one line, exit 2); keys = "<Up>" is the key <up> (the same
  picture as "<up>"), an unknown name refused;
- the task sheet, each uncommented line run in an empty folder, makes exactly the screenshots to
  hand in; a program task's goal is a comment (with --no-labels, into goal-<task>.png);
- report.html has a section per student, the flags in their own table, and the reference, the
  submission and the difference of every failure as pictures that exist.

  test_roster.py LABGRADE BINDIR SOURCE_DIR WORK_DIR
"""
import csv
import json
import os
import shutil
import subprocess
import sys

from gradecheck import check, finish

labgrade, bindir, src, work = sys.argv[1:5]
bindir = os.path.abspath(bindir)
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
program = os.path.join(src, "ctest", "run", "course_1_1_fixed.c")
env = dict(os.environ, PATH=bindir + os.pathsep + os.environ.get("PATH", ""))

asg = os.path.join(work, "lab2.toml")
open(asg, "w").write('''[assignment]
name = "Lab 2 (roster)"
seed = "roster"
roster = "students.csv"

[[task]]
name = "stipple"
points = 3
chapter = "primitives"
scene = "stipple"
vary = { pattern = ["0x0F0F", "0xAAAA", "0x00FF", "0x3333"] }

[[task]]
name = "lab1"
points = 4
chapter = "primitives"
scene = "intro"
source = "lab1.c"
''')
open(os.path.join(work, "students.csv"), "w", encoding="utf-8").write(
    "student,name,email\nana.popescu,Ana Popescu,ana@example.ro\nioana.stefanescu,Ioana Ştefănescu,\n"
    "mihai.ionescu,Mihai Ionescu,\nradu,Radu Vasile,\n")


def sheet(student, *extra):
    return subprocess.run([labgrade, "assignment", asg, "--student", student, *extra], capture_output=True, text=True, env=env)


def hand_in(folder, student, screenshot=True, source=None, name="lab1.c"):
    """The student's folder as they make it: the sheet's lines run there, their program copied."""
    d = os.path.join(work, "class", folder)
    os.makedirs(d, exist_ok=True)
    if screenshot:
        for line in sheet(student).stdout.splitlines():
            if line and not line.startswith("#"):
                subprocess.run(line, shell=True, cwd=d, env=env, check=True, capture_output=True)
    if source:
        shutil.copy(source, os.path.join(d, name))
    return d


# ---- the task sheet ------------------------------------------------------------------------------
s = sheet("ana.popescu")
lines = s.stdout.splitlines()
# where a student finds the programs, never the instructor's build folder (issue 46)
check(s.returncode == 0 and lines[1].startswith("# Run each line") and bindir not in s.stdout,
      f"the sheet says where a student's programs are, not the instructor's {bindir}: {lines[1:3]}")
goal = [l for l in lines if "goal-lab1.png" in l]
check(len(goal) == 1 and goal[0].startswith("# primitives ") and "--no-labels" in goal[0], f"the program task's goal is a comment, without labels: {goal}")
empty = os.path.join(work, "sheet-run")
os.makedirs(empty)
for line in lines:
    if line and not line.startswith("#"):
        subprocess.run(line, shell=True, cwd=empty, env=env, capture_output=True)
check(sorted(os.listdir(empty)) == ["stipple.png"], f"the sheet's lines make exactly the screenshots to hand in: {sorted(os.listdir(empty))}")
subprocess.run(goal[0][2:], shell=True, cwd=empty, env=env, capture_output=True)
labels = subprocess.run([sys.executable, "-c", "import sys; d=open(sys.argv[1],'rb').read(); print(b'lab:labels' in d)",
                         os.path.join(empty, "goal-lab1.png")], capture_output=True, text=True).stdout.strip()
check(os.path.exists(os.path.join(empty, "goal-lab1.png")) and labels == "False", "the goal line, uncommented, draws the goal without labels")

# --student with a roster (issue 46): an id on it, or a name that is one student's (resolved to
# the id, said), never any string; a name draws the id's variant. --all-students: every sheet.
by_name = sheet("Popescu Ana")
check(by_name.returncode == 0 and by_name.stdout == s.stdout and "is ana.popescu (Ana Popescu) on the roster" in by_name.stderr,
      f"--student 'Popescu Ana' is ana.popescu's sheet, and says so: {by_name.stderr.strip()!r}")
check(sheet("Ana.Popescu", "--json").returncode == 0 and json.loads(sheet("ana@example.ro", "--json").stdout)["student"] == "ana.popescu",
      "her email gives her id's sheet too")
typo = sheet("ana.popesku")
check(typo.returncode == 2 and typo.stdout == "" and "not on the roster" in typo.stderr and "did you mean ana.popescu" in typo.stderr,
      f"an id not on the roster: one line, exit 2, the closest named: {typo.stderr.strip()!r}")
stranger = sheet("mallory")
check(stranger.returncode == 2 and len(stranger.stderr.strip().splitlines()) == 1, f"a stranger: refused ({stranger.stderr.strip()!r})")
sheets = os.path.join(work, "sheets")
p = p_all = subprocess.run([labgrade, "assignment", asg, "--all-students", sheets], capture_output=True, text=True)
files = sorted(os.listdir(sheets)) if os.path.isdir(sheets) else []
check(p.returncode == 0 and files == ["ana.popescu.txt", "ioana.stefanescu.txt", "mihai.ionescu.txt", "radu.txt"],
      f"--all-students writes every roster student's sheet: {files} {p.stderr.strip()!r}")
check(files and open(os.path.join(sheets, "ana.popescu.txt"), encoding="utf-8").read() == s.stdout, "each the same as --student's")
p = subprocess.run([labgrade, "assignment", asg], capture_output=True, text=True)
check(p.returncode == 2 and "--student" in p.stderr, f"neither --student nor --all-students: one line ({p.stderr.strip()!r})")
# A vary list holding the scene's default (pattern 0x00FF; issue 46): whoever draws it has the public
# reference as their goal, so the instructor is warned when the assignment is read; without the
# default, no warning.
check("warning: task 'stipple': vary pattern holds 0x00FF, the scene's default" in p_all.stderr,
      f"--all-students warns of the default in a vary list: {p_all.stderr.strip()[-200:]!r}")
no_default = os.path.join(work, "no-default.toml")
open(no_default, "w").write(open(asg).read().replace('"0x00FF", ', ""))
p = subprocess.run([labgrade, "assignment", no_default, "--all-students", os.path.join(work, "sheets-nd")], capture_output=True, text=True)
check(p.returncode == 0 and "warning" not in p.stderr, f"without the default, no warning: {p.stderr.strip()!r}")

# ---- a class ---------------------------------------------------------------------------------------
hand_in("Ana Popescu", "ana.popescu", source=program, name="Lab1.c")                 # her name as she writes it, Windows casing
hand_in("IOANA_ŞTEFĂNESCU ", "ioana.stefanescu", source=program)                      # upper case, diacritics, trailing blank
hand_in("radu", "radu", source=program)                                              # the exact id...
hand_in("Radu Vasile", "radu", screenshot=False, source=program)                     # ...and a second folder of his
hand_in("mihai.ionscu2", "mihai.ionescu", source=program)                            # a typo: not on the roster
os.makedirs(os.path.join(work, "class", "a.stranger"))
out = os.path.join(work, "out")
p = subprocess.run([labgrade, "batch", "--assignment", asg, "--submissions", os.path.join(work, "class"), "--out", out,
                    "--cache", os.path.join(work, "cache"), "--quiet"], capture_output=True, text=True)
check(p.returncode == 1, f"graded (exit 1: not all pass): {p.stderr.strip()[-300:]}")
check("warning: task 'stipple': vary pattern holds 0x00FF" in p.stdout, "the class's summary warns of it too")
rows = list(csv.DictReader(open(os.path.join(out, "grades.csv"), encoding="utf-8")))


def row(student, task):
    r = [x for x in rows if x["student"] == student and x["task"] == task]
    return r[0] if r else None


students = sorted({r["student"] for r in rows})
check(students == ["ana.popescu", "ioana.stefanescu", "mihai.ionescu", "radu"], f"one row per roster student and task: {students}")
m = row("mihai.ionescu", "lab1")
check(m and m["verdict"] == "missing" and m["score"] == "0" and m["reason"] == "no submission folder", f"the absent student: {m}")
totals = {r["student"]: r for r in csv.DictReader(open(os.path.join(out, "totals.csv"), encoding="utf-8"))}
check(totals.get("mihai.ionescu", {}).get("score") == "0" and totals["mihai.ionescu"]["max_score"] == "7", "the absent student is in totals.csv at 0")
for student, folder in [("ana.popescu", "Ana Popescu"), ("ioana.stefanescu", "IOANA_ŞTEFĂNESCU ")]:
    r = row(student, "stipple")
    check(r and r["verdict"] == "pass" and f"folder-name: the folder '{folder}' is graded as {student}" in r["flags"],
          f"{folder!r} is graded as {student}, with {student}'s variant: {r and (r['verdict'], r['reason'][:80], r['flags'])}")
r = row("ana.popescu", "lab1")
check(r and r["verdict"] == "pass" and r["file"] == "Lab1.c" and "file-name: expected lab1.c; found Lab1.c" in r["flags"],
      f"Lab1.c is graded as lab1.c, flagged: {r and (r['verdict'], r['flags'])}")
r = row("radu", "stipple")
check(r and r["verdict"] == "pass" and "folder-name" not in r["flags"], "radu's exact folder is the one graded")
extras = list(csv.DictReader(open(os.path.join(out, "extras.csv"), encoding="utf-8")))
ex = {e["student"]: e["reason"] for e in extras}
check("another folder of radu" in ex.get("Radu Vasile", ""), f"his second folder is an extra: {ex.get('Radu Vasile')!r}")
check("not on the roster" in ex.get("mihai.ionscu2", "") and "closest roster id: mihai.ionescu" in ex["mihai.ionscu2"],
      f"the typo: not on the roster, the closest id named: {ex.get('mihai.ionscu2')!r}")
check("not on the roster" in ex.get("a.stranger", "") and "closest" not in ex["a.stranger"], f"a stranger: {ex.get('a.stranger')!r}")
check("folder 'mihai.ionscu2' not on the roster" in p.stdout and "the closest roster id: mihai.ionescu" in p.stdout,
      "stdout says it too")
check("roster " in p.stdout and "4 students, 3 with a folder" in p.stdout, f"the summary names the roster: {p.stdout.strip()[-160:]!r}")

# The report: a section per student, the flags table, pictures of every failure.
html = open(os.path.join(out, "report.html"), encoding="utf-8").read()
check('id="student-ana.popescu"' in html and 'href="#student-mihai.ionescu"' in html, "a section per student, linked")
check("<h2>Flags</h2>" in html and "file-name: expected lab1.c; found Lab1.c" in html.split("<h2>Flags</h2>")[1].split("</table>")[0],
      "the flags in their own table")

# A failing class: wrong colour in lab1.c, another variant's stipple; the report shows pictures.
wrong = os.path.join(work, "wrong.c")
open(wrong, "w").write(open(program).read().replace("glColor3f (1.0, 0.0, 0.0);", "glColor3f (1.0, 0.0, 1.0);"))
d = hand_in("radu", "radu", screenshot=False, source=wrong)
# The course's program without its red line strip (issue 46: "white where the reference is red:
# greener and bluer"): the words say the red drawing is missing.
text = open(program).read()
strip = text.index("glBegin (GL_LINE_STRIP);")
no_strip = os.path.join(work, "no_strip.c")
open(no_strip, "w").write(text[:strip] + text[text.index("glEnd ( );", strip) + len("glEnd ( );"):])
hand_in("ioana.stefanescu", "ioana.stefanescu", screenshot=False, source=no_strip)
subprocess.run([os.path.join(bindir, "primitives"), "--headless", "--scene", "stipple", "--set", "pattern=0x5555",
                "--screenshot", os.path.join(d, "stipple.png")], check=True, capture_output=True)
out2 = os.path.join(work, "out2")
subprocess.run([labgrade, "batch", "--assignment", asg, "--submissions", os.path.join(work, "class"), "--out", out2,
                "--cache", os.path.join(work, "cache"), "--quiet"], capture_output=True, text=True)
rows = list(csv.DictReader(open(os.path.join(out2, "grades.csv"), encoding="utf-8")))
r = row("radu", "lab1")
check(r and r["verdict"] == "fail" and r["reason"].startswith("the submission is magenta where the reference is red ("),
      f"the reason in words, first: {r and r['reason'][:160]!r}")
r = row("ioana.stefanescu", "lab1")
check(r and r["verdict"] == "fail" and r["reason"].startswith("the red drawing of the reference is missing ("),
      f"a missing line strip, in words first: {r and r['reason'][:160]!r}")
html = open(os.path.join(out2, "report.html"), encoding="utf-8").read()
section = html.split('id="student-radu"')[1].split("</section>")[0]
imgs = [x.split('"')[0] for x in section.split('<img class="')[1:]]
srcs = [x.split('src="')[1].split('"')[0] for x in section.split("<img ")[1:]]
check(len(srcs) == 6 and all(os.path.isfile(os.path.join(out2, s)) for s in srcs),
      f"radu's two failures: reference, submission and difference each, files that exist: {srcs}")

# Per-student feedback (issue 46): feedback/<id>.html for every roster student, their rows only,
# pictures embedded (one file to hand out), no flags, no other student's id, name or folder.
fb = os.path.join(out2, "feedback")
files = sorted(os.listdir(fb)) if os.path.isdir(fb) else []
check(files == ["ana.popescu.html", "ioana.stefanescu.html", "mihai.ionescu.html", "radu.html"], f"one feedback page each: {files}")
others = {"ana.popescu": "Ana Popescu", "ioana.stefanescu": "Ioana Ştefănescu", "mihai.ionescu": "Mihai Ionescu", "radu": "Radu Vasile",
          "Ana Popescu ": "", "IOANA_ŞTEFĂNESCU": "", "mihai.ionscu2": "", "a.stranger": ""}
for f in files:
    me = f[:-5]
    page = open(os.path.join(fb, f), encoding="utf-8").read()
    leaked = [k for k, v in others.items() if k != me and v != others.get(me) and (k in page or (v and v in page))]
    check(not leaked, f"{f}: no other student's id, name or folder ({leaked})")
    check("<h2>Flags</h2>" not in page and "folder-name" not in page, f"{f}: no flags (the instructor's evidence)")
srcs = [x.split('src="')[1].split('"')[0] for x in open(os.path.join(fb, "radu.html"), encoding="utf-8").read().split("<img ")[1:]]
check(len(srcs) == 6 and all(x.startswith("data:image/png;base64,") for x in srcs),
      f"radu's page: his two failures' six pictures, embedded ({[x[:30] for x in srcs]})")
page = open(os.path.join(fb, "radu.html"), encoding="utf-8").read()
check("the submission is magenta where the reference is red" in page and "ana.popescu" not in page, "his reasons, in words")
# Whole words: a classmate whose id is the start of another's ("ana" beside "ana.popescu") is
# replaced where it is a word of its own, and never inside the page's own student's id.
short = os.path.join(work, "short-ids.csv")
open(short, "w", encoding="utf-8").write("student,name\nana.popescu,Ana Popescu\nana,Ana Ionescu\nradu,Radu Vasile\n")
o = os.path.join(work, "out-short")
subprocess.run([labgrade, "batch", "--assignment", asg, "--roster", short, "--submissions", os.path.join(work, "class"),
                "--out", o, "--cache", os.path.join(work, "cache"), "--quiet"], capture_output=True)
mine = open(os.path.join(o, "feedback", "ana.popescu.html"), encoding="utf-8").read() if os.path.exists(os.path.join(o, "feedback", "ana.popescu.html")) else ""
check("ana.popescu: " in mine and "another student.popescu" not in mine, "her own id stays whole on her page")
theirs = open(os.path.join(o, "feedback", "ana.html"), encoding="utf-8").read() if os.path.exists(os.path.join(o, "feedback", "ana.html")) else ""
check(theirs and "ana.popescu" not in theirs and "Ana Popescu" not in theirs, "and a classmate's page names neither her id nor her name")

# ---- no roster: the summary says so --------------------------------------------------------------
plain = os.path.join(work, "plain.toml")
open(plain, "w").write(open(asg).read().replace('roster = "students.csv"\n', ""))
# --all-students without a roster: one line (not the default's warning first), exit 2, no folder.
p = subprocess.run([labgrade, "assignment", plain, "--all-students", os.path.join(work, "no-roster-sheets")],
                   capture_output=True, text=True)
check(p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1 and "needs a roster" in p.stderr
      and not os.path.exists(os.path.join(work, "no-roster-sheets")), f"--all-students without a roster: one line ({p.stderr.strip()!r})")
p = subprocess.run([labgrade, "batch", "--assignment", plain, "--submissions", os.path.join(work, "class"), "--out",
                    os.path.join(work, "out3"), "--cache", os.path.join(work, "cache"), "--quiet"], capture_output=True, text=True)
check("no roster: the students are the folders" in p.stdout, f"without a roster, the summary says so: {p.stdout.strip()[-200:]!r}")
p = subprocess.run([labgrade, "batch", "--assignment", plain, "--roster", os.path.join(work, "students.csv"), "--submissions",
                    os.path.join(work, "class"), "--out", os.path.join(work, "out4"), "--cache", os.path.join(work, "cache"), "--quiet"],
                   capture_output=True, text=True)
check("4 students, 3 with a folder" in p.stdout, "--roster gives the same roster")
ids = os.path.join(work, "ids.txt")
open(ids, "w").write("# one id per line\nana.popescu\nradu\n\n")
p = subprocess.run([labgrade, "batch", "--assignment", plain, "--roster", ids, "--submissions", os.path.join(work, "class"), "--out",
                    os.path.join(work, "out5"), "--cache", os.path.join(work, "cache"), "--quiet"], capture_output=True, text=True)
check("2 students, 2 with a folder" in p.stdout, f"a plain list of ids is a roster too: {p.stdout.strip()[-120:]!r}")

# ---- the same roster as Excel saves it in a Romanian locale (issue 46) ----------------------------
# ';' between columns, UTF-8 with a BOM, CRLF; then Windows-1250 with no BOM: the same 4 students
# (the old reader took the header for a student and every folder for a stranger: all 0, no word).
excel = os.path.join(work, "excel.csv")
rows_text = open(os.path.join(work, "students.csv"), encoding="utf-8").read().replace(",", ";").replace("\n", "\r\n")
open(excel, "wb").write(b"\xef\xbb\xbf" + rows_text.encode("utf-8"))
cp1250 = os.path.join(work, "excel-1250.csv")
open(cp1250, "wb").write(rows_text.replace("Ş", "\u015e").encode("cp1250"))
for name, path, note in [("';', BOM", excel, "separated by ';'"), ("Windows-1250", cp1250, "Windows-1250")]:
    p = subprocess.run([labgrade, "batch", "--assignment", plain, "--roster", path, "--submissions", os.path.join(work, "class"),
                        "--out", os.path.join(work, "out-" + os.path.basename(path)), "--cache", os.path.join(work, "cache"),
                        "--quiet"], capture_output=True, text=True)
    check("4 students, 3 with a folder" in p.stdout and note in p.stdout,
          f"an Excel roster ({name}) is the same roster, and the summary says how it was read: {p.stdout.strip()[-300:]!r}")
# The CSVs for the catalogue (issue 46): the roster's name and email beside each id, the roster's
# order (here not the ids' order), and with --csv-excel ';', a BOM and decimal commas.
catalogue = os.path.join(work, "catalogue.csv")
open(catalogue, "w", encoding="utf-8").write("student,name,email\nradu,Radu Vasile,radu@example.ro\n"
                                            "ioana.stefanescu,Ioana Ştefănescu,\nana.popescu,Ana Popescu,ana@example.ro\n")
for flag, sep, bom in [([], ",", b""), (["--csv-excel"], ";", b"\xef\xbb\xbf")]:
    o = os.path.join(work, "out-catalogue" + "".join(flag))
    subprocess.run([labgrade, "batch", "--assignment", plain, "--roster", catalogue, "--submissions", os.path.join(work, "class"),
                    "--out", o, "--cache", os.path.join(work, "cache"), "--quiet", *flag], capture_output=True)
    raw = open(os.path.join(o, "totals.csv"), "rb").read()
    head = bom + f"student{sep}name{sep}email{sep}score{sep}max_score\r\n".encode()
    check(raw.startswith(head) or raw.startswith(head.replace(b"\r\n", b"\n")), f"totals.csv{' '.join(flag)}: its bytes start {raw[:60]!r}")
    t = list(csv.DictReader(raw.decode("utf-8-sig").splitlines(), delimiter=sep))
    check([r["student"] for r in t] == ["radu", "ioana.stefanescu", "ana.popescu"] and t[1]["name"] == "Ioana Ştefănescu"
          and t[2]["email"] == "ana@example.ro", f"totals.csv{' '.join(flag)}: roster order, names (ş right) and emails: {t}")
    g = list(csv.DictReader(open(os.path.join(o, "grades.csv"), "rb").read().decode("utf-8-sig").splitlines(), delimiter=sep))
    check(g and g[0]["student"] == "radu" and g[0]["name"] == "Radu Vasile" and "email" in g[0],
          f"grades.csv{' '.join(flag)}: the same columns and order")
# Surname first, as the catalogue lists names: "Popescu Ana" is ana.popescu's folder.
surname = os.path.join(work, "class-surname")
shutil.copytree(os.path.join(work, "class", "Ana Popescu"), os.path.join(surname, "Popescu Ana"))
p = subprocess.run([labgrade, "batch", "--assignment", plain, "--roster", os.path.join(work, "students.csv"), "--submissions",
                    surname, "--out", os.path.join(work, "out-surname"), "--cache", os.path.join(work, "cache"), "--quiet"],
                   capture_output=True, text=True)
check("4 students, 1 with a folder" in p.stdout, f"a surname-first folder is its student's: {p.stdout.strip()[-200:]!r}")
# A roster whose header has no 'student' column: one line, exit 2 (it read as one id per line).
noid = os.path.join(work, "noid.csv")
open(noid, "w").write("id;name\nana.popescu;Ana Popescu\n")
p = subprocess.run([labgrade, "batch", "--assignment", plain, "--roster", noid, "--submissions", os.path.join(work, "class"),
                    "--out", os.path.join(work, "out-noid"), "--quiet"], capture_output=True, text=True)
check(p.returncode == 2 and "no 'student' column" in p.stderr and len(p.stderr.strip().splitlines()) == 1,
      f"a header without 'student': one line, exit 2: {p.stderr.strip()!r}")
# Most folders of nobody on the roster: the summary warns.
strangers = os.path.join(work, "strangers.csv")
open(strangers, "w").write("student,name\nx1,X One\nx2,X Two\n")
p = subprocess.run([labgrade, "batch", "--assignment", plain, "--roster", strangers, "--submissions", os.path.join(work, "class"),
                    "--out", os.path.join(work, "out-strangers"), "--cache", os.path.join(work, "cache"), "--quiet"],
                   capture_output=True, text=True)
check("folders are of nobody on the roster" in p.stdout, f"most folders strangers: a warning: {p.stdout.strip()[-200:]!r}")

# ---- a Gradescope bundle grades one student: its copy of the assignment has no roster -----------
bundle = os.path.join(work, "bundle")
p = subprocess.run([labgrade, "gradescope-bundle", asg, "--out", bundle], capture_output=True, text=True)
text = open(os.path.join(bundle, "assignment.toml")).read() if p.returncode == 0 else ""
check("\n# roster = " in text and "\nroster" not in text, f"the bundle's assignment has its roster commented out: {p.stderr.strip()!r}")

# ---- a bad roster: one line, exit 2, no --out folder made ----------------------------------------
dup = os.path.join(work, "dup.txt")
open(dup, "w").write("ana\nana\n")
bad_out = os.path.join(work, "out-bad")
p = subprocess.run([labgrade, "batch", "--assignment", plain, "--roster", dup, "--submissions", os.path.join(work, "class"),
                    "--out", bad_out, "--cache", os.path.join(work, "cache"), "--quiet"], capture_output=True, text=True)
check(p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1 and "listed twice" in p.stderr and not os.path.exists(bad_out),
      f"a roster listing a student twice: one line, exit 2, nothing written: {p.stderr.strip()!r}")

# ---- checks before anything is printed ---------------------------------------------------------
for name, body, needle in [
        ("all", 'name = "t"\npoints = 1\nchapter = "primitives"\nscene = "all"', "must name one scene"),
        ("list", 'name = "t"\npoints = 1\nchapter = "primitives"\nscene = "intro,lines"', "must name one scene"),
        ("upp", 'name = "t"\npoints = 1\nchapter = "primitives"\nscene = "intro"\nsource = "lab1.c"\nkeys = "<Upp>"', "unknown key name '<Upp>'")]:
    f = os.path.join(work, name + ".toml")
    open(f, "w").write('[assignment]\nname = "x"\nseed = "s"\n\n[[task]]\n' + body + "\n")
    p = subprocess.run([labgrade, "assignment", f, "--student", "ana"], capture_output=True, text=True)
    check(p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1 and needle in p.stderr and p.stdout == "",
          f"{name}: one line, exit 2: {p.stderr.strip()!r}")
f = os.path.join(work, "up.toml")
open(f, "w").write('[assignment]\nname = "x"\nseed = "s"\n\n[[task]]\nname = "t"\npoints = 1\nchapter = "primitives"\n'
                   'scene = "intro"\nsource = "lab1.c"\nkeys = "<Up>"\n')
p = subprocess.run([labgrade, "assignment", f, "--student", "ana", "--json"], capture_output=True, text=True)
check(p.returncode == 0 and json.loads(p.stdout)["tasks"][0]["keys"] == "<Up>", "keys = \"<Up>\" is accepted")
animated = os.path.join(src, "ctest", "run", "programs", "animated.c")
shots = []
for keys in ["b<up>", "b<UP>", "b<Up>"]:
    o = os.path.join(work, f"keys-{len(shots)}.png")
    p = subprocess.run([labgrade, "run", animated, "--keys", keys, "--screenshot", o], capture_output=True, text=True)
    shots.append(o if p.returncode == 0 else None)
same = all(shots) and all(subprocess.run([labgrade, "identical", shots[0], x], capture_output=True).returncode == 0 for x in shots[1:])
check(same, "<up>, <UP> and <Up> press the same key: identical pictures")
p = subprocess.run([labgrade, "run", "--help"], capture_output=True, text=True)
check(all(k in p.stdout for k in ["<up>", "<pgup>", "<f12>", "<esc>", "<space>", "<enter>", "<tab>", "<lt>", "any case"]),
      "labgrade run --help lists every key name")
finish()
