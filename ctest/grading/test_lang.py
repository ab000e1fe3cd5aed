#!/usr/bin/env python3
"""labgrade in the students' language (issue 32). `labgrade --lang ro assignment` prints the task
sheet in Romanian, and LANG=ro_RO.UTF-8 gives the same without --lang; its command lines are the
English sheet's, each with --lang en (a picture's labels as the references have them, whatever
the student's system language). A class graded on a Romanian machine passes the pictures those
lines make (the grader renders its references with --lang en too); a picture rendered in Romanian
fails where its labels differ, and its reason says why (in Romanian with --lang ro). A --lang
that is neither en nor ro is one line, exit 2.

  test_lang.py LABGRADE BINDIR WORK
"""
import csv
import os
import shlex
import shutil
import subprocess
import sys

from gradecheck import check, finish

labgrade, bindir, work = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
path = os.path.join(work, "lab2.toml")
open(path, "w").write('''[assignment]
name = "Lab 2: primitives"
seed = "2026-fall"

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
set = { factor = "2" }
vary = { width = ["1", "2", "3"] }
''')
base = {k: v for k, v in os.environ.items() if k not in ("LANGUAGE", "LC_ALL", "LC_MESSAGES", "LANG")}
C = dict(base, LANG="C")
RO = dict(base, LANG="ro_RO.UTF-8")
RO["PATH"] = bindir + ":" + RO.get("PATH", "")


def run(args, env, cwd=None):
    return subprocess.run(args, capture_output=True, text=True, env=env, cwd=cwd)


en = run([labgrade, "assignment", path, "--student", "ioana"], C).stdout.splitlines()
ro = run([labgrade, "--lang", "ro", "assignment", path, "--student", "ioana"], C)
roenv = run([labgrade, "assignment", path, "--student", "ioana"], RO).stdout
after = run([labgrade, "assignment", path, "--student", "ioana", "--lang", "ro"], C).stdout
rol = ro.stdout.splitlines()
check(ro.returncode == 0 and rol[:1] == ["# Lab 2: primitives - ioana (2 sarcini, 5 puncte)"], f"the Romanian sheet's title: {rol[:1]}")
check(roenv == ro.stdout, "LANG=ro_RO.UTF-8 gives the sheet --lang ro gives")
check(after == ro.stdout, "--lang after the subcommand is labgrade's too")
check(any("predați first-program.png" in l for l in rol) and any("predați stipple.png" in l for l in rol),
      f"each task's line says what to hand in, in Romanian: {rol[3:]}")
comments_en = [l for l in en if l.startswith("#")]
comments_ro = [l for l in rol if l.startswith("#")]
check(len(comments_en) == len(comments_ro) and all(a != b for a, b in zip(comments_en, comments_ro)),
      "every comment line of the sheet is translated")
commands = [l for l in en if not l.startswith("#")]
check(commands == [l for l in rol if not l.startswith("#")] and len(commands) == 2, "the command lines are the English sheet's")
check(all(" --lang en " in c for c in commands), f"each command pins --lang en: {commands}")
bad = run([labgrade, "--lang", "fr", "assignment", path, "--student", "ioana"], C)
check(bad.returncode == 2 and bad.stdout == "" and bad.stderr.strip() == "labgrade: error: invalid --lang 'fr' (allowed: en, ro)",
      f"--lang fr: exit {bad.returncode}, {bad.stderr.strip()!r}")

# A mistake in the assignment file is told in Romanian with --lang ro, with the same exit status
# and the same line number; English by default.
badfile = os.path.join(work, "bad.toml")
open(badfile, "w").write('[assignment]\nname = "x"\nseed = "s"\n\n[[task]]\nname = "t"\npoints = 1\nchapter = "primitives"\n'
                         'scene = "intro"\ncolour = "red"\n')
ben = run([labgrade, "assignment", badfile, "--student", "ioana"], C)
bro = run([labgrade, "--lang", "ro", "assignment", badfile, "--student", "ioana"], C)
check(ben.returncode != 0 and ben.returncode == bro.returncode, f"a bad assignment file: exit {ben.returncode} and {bro.returncode}")
check("task 't': unknown key 'colour' (line 10) (allowed: name, points" in ben.stderr, f"in English: {ben.stderr.strip()!r}")
check("sarcina 't': cheie necunoscută 'colour' (linia 10) (permise: name, points" in bro.stderr and "eroare" in bro.stderr,
      f"in Romanian: {bro.stderr.strip()!r}")

# A student on a Romanian machine runs the sheet's lines: the pictures pass, graded on a Romanian
# machine too (a fresh cache: the references are rendered here, with --lang en).
ioana = os.path.join(work, "class", "ioana")
os.makedirs(ioana)
for c in commands:
    r = run(shlex.split(c), RO, cwd=ioana)
    check(r.returncode == 0, f"{c}: exit {r.returncode} {r.stderr.strip()[-200:]}")


def grade(out, *extra):
    r = run([labgrade, *extra, "batch", "--assignment", path, "--submissions", os.path.join(work, "class"), "--out",
             os.path.join(work, out), "--cache", os.path.join(work, "cache-" + out), "--quiet"], RO)
    rows = list(csv.DictReader(open(os.path.join(work, out, "grades.csv"), encoding="utf-8"))) if r.returncode in (0, 1) else []
    return r, {x["task"]: x for x in rows}


r, rows = grade("ro-machine", "--lang", "en")
check(r.returncode == 0 and [rows.get(t, {}).get("verdict") for t in ("first-program", "stipple")] == ["pass", "pass"],
      f"graded on a Romanian machine, the sheet's pictures pass: exit {r.returncode}, {[(t, x['verdict'], x['reason'][:80]) for t, x in rows.items()]}")

# The same task rendered in Romanian (issue 46): its labels are another font and other words, and
# the picture is right: it is graded against the reference in Romanian, and passes.
stip = [c for c in commands if "--scene stipple" in c][0]
r = run(shlex.split(stip.replace("--lang en", "--lang ro")), RO, cwd=ioana)
r, rows = grade("in-romanian", "--lang", "en")
reason = rows.get("stipple", {}).get("reason", "")
check(rows.get("stipple", {}).get("verdict") == "pass" and "another language" not in reason,
      f"a right picture in Romanian passes (its reference is rendered in Romanian): {rows.get('stipple', {}).get('verdict')} {reason[-220:]}")
# A wrong picture in Romanian: its own screenshot with a black bar painted over the patterns (the
# metadata kept): a fail on its pixels, its reason in Romanian, no note about the language.
def paint_bar(png):
    import struct
    import zlib
    from gradecheck import rows as png_rows
    w, h, ch, lines = png_rows(png)
    for y in range(h // 3, h // 3 + 40):
        lines[y][:w * ch] = bytes([0, 0, 0, 255][:ch]) * w
    d = open(png, "rb").read()
    i, keep = 8, b""
    while i < len(d):
        n = struct.unpack(">I", d[i:i + 4])[0]
        if d[i + 4:i + 8] not in (b"IDAT", b"IEND"):
            keep += d[i:i + 12 + n]
        i += 12 + n
    idat = zlib.compress(b"".join(b"\0" + bytes(line) for line in lines))
    chunk = struct.pack(">I", len(idat)) + b"IDAT" + idat + struct.pack(">I", zlib.crc32(b"IDAT" + idat))
    open(png, "wb").write(d[:8] + keep + chunk + struct.pack(">I", 0) + b"IEND" + struct.pack(">I", zlib.crc32(b"IEND")))


paint_bar(os.path.join(ioana, "stipple.png"))
r, rows = grade("in-romanian-ro", "--lang", "ro")
reason = rows.get("stipple", {}).get("reason", "")
check(rows.get("stipple", {}).get("verdict") == "fail" and "altă limbă" not in reason,
      f"a wrong picture in Romanian fails on its pixels, not its language: {reason[-160:]}")
check("pixeli greșiți" in reason and reason.startswith(("lucrarea predată", "desenul")),
      f"with --lang ro, the comparator's figures and the words are Romanian: {reason[:120]}")
check(rows.get("stipple", {}).get("verdict") == "fail", "grades.csv keeps the English verdict (tools read it)")
html = open(os.path.join(work, "in-romanian-ro", "report.html"), encoding="utf-8").read()
for want in ('<html lang="ro">', "<h2>Studenți</h2>", "<h2>Sarcini</h2>", "<h2>Semnalări</h2>", "Fiecare student",
             "<th>punctaj</th>", ">picat</td>", "1 picat</span>", "referința (ținta sarcinii)"):
    check(want in html, f"the Romanian report has {want}")
english = open(os.path.join(work, "in-romanian", "report.html"), encoding="utf-8").read()
check('<html lang="en">' in english and "<h2>Students</h2>" in english and ">pass</td>" in english, "--lang en: the report is English")
finish()
