#!/usr/bin/env python3
"""The glossary (issue 32): every chapter's --glossary prints the same table; docs/glosar.md is
exactly its Romanian output (regenerate: build/bin/primitives --lang ro --glossary > docs/glosar.md);
each row names a scene that exists in the chapter it names; the notes' terms the issue lists are
there with their English; --lang en prints the English headings and meanings, the Romanian terms
kept (the glossary pairs both).

  i18n_glossary.py SOURCE_DIR CHAPTER_EXE...
"""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "grading"))
from gradecheck import check, finish  # noqa: E402

src, exes = sys.argv[1], sys.argv[2:]


def run(exe, *args):
    return subprocess.run([exe, *args], capture_output=True, text=True)


ro = run(exes[0], "--lang", "ro", "--glossary")
check(ro.returncode == 0 and ro.stdout.startswith("# Glosar\n"), f"--lang ro --glossary: exit {ro.returncode}, {ro.stdout[:20]!r}")
for exe in exes[1:]:
    check(run(exe, "--lang", "ro", "--glossary").stdout == ro.stdout, f"{os.path.basename(exe)} prints the same glossary")
doc = open(os.path.join(src, "docs", "glosar.md"), encoding="utf-8").read()
check(doc == ro.stdout, "docs/glosar.md is the program's output (build/bin/primitives --lang ro --glossary > docs/glosar.md)")
rows = [l.split(" | ") for l in ro.stdout.splitlines() if l.startswith("| **")]
check(len(rows) >= 40, f"{len(rows)} terms")
terms = {r[0][4:-2]: r[1] for r in rows}
for t, en in [("șablon de desenare", "stipple"), ("evantai", "fan"), ("față / spate", "front / back face"),
              ("sens trigonometric", "counter-clockwise"), ("elipsă vidă", "imaginary ellipse"), ("amestecare", "blending"),
              ("ceață", "fog"), ("rețea Bézier (poliedru de control)", "control net"), ("mod de trasare", "shading model"),
              ("versor", "unit vector")]:
    check(terms.get(t) == en, f"{t} -> {en}: {terms.get(t)}")
scenes = {}
for exe in exes:
    scenes[os.path.basename(exe)] = {l.split()[0] for l in run(exe, "--list-scenes").stdout.splitlines() if l.strip()}
for r in rows:
    where = r[4].rstrip(" |")
    for part in where.split("; "):
        m = re.fullmatch(r"(\w+) ([\w, ]+) \(([\d., ]+)\)", part)
        if not check(m is not None, f"{r[0]}: '{part}' reads as 'chapter scene, scene (section)'"):
            continue
        ch, names = m.group(1), [n.strip() for n in m.group(2).split(",")]
        missing = [n for n in names if n not in scenes.get(ch, set())]
        check(ch in scenes and not missing, f"{r[0]}: {ch} has {names}" + (f" (no {missing})" if missing else ""))
en = run(exes[0], "--lang", "en", "--glossary").stdout
check(en.startswith("# Glossary\n") and "| term (the notes) | English | what it means | GL | where |" in en
      and "| **șablon de desenare** | stipple | the bit pattern a line or a polygon is drawn with |" in en,
      "--lang en: English headings and meanings, the Romanian terms kept")
bad = run(exes[0], "--glossary", "--scene", "intro")
check(bad.returncode == 2 and "--glossary" in bad.stderr and bad.stdout == "", f"--glossary --scene intro: exit {bad.returncode} {bad.stderr.strip()}")
finish()
