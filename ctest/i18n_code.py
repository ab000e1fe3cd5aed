#!/usr/bin/env python3
"""The printed code in the students' language (issue 32): for every chapter, --print-gl (what the
window's code view shows) and --export-glut (the freeglut programs) with --lang ro have Romanian
comments and the same C code as in English, statement for statement: the two texts, comments
removed, are identical, so a Romanian export draws what the English one draws. No English word is
left in a Romanian comment (a short list of words no Romanian sentence has), every line of an
export fits in 120 columns (characters, not bytes), and gcc reads every Romanian export
(-fsyntax-only: the diacritics stay inside comments).

  i18n_code.py WORK_DIR CHAPTER_EXE...
"""
import os
import re
import shutil
import subprocess
import sys

work, exes = sys.argv[1], sys.argv[2:]
ENGLISH = re.compile(r"\b(the|and|of|with|from|each|every|its|is|by|then|where|drawn|once|which|that|to|on|at|"
                     r"rows|bottom|more|vertex|vertices|squares|first|after|before|seen)\b")
COMMENT = re.compile(r"/\*.*?\*/", re.S)
env = {k: v for k, v in os.environ.items() if k not in ("LANGUAGE", "LC_ALL", "LC_MESSAGES")}
env["LANG"] = "C"
fails = []


def code(text):
    """The C text without its comments, blank lines and trailing spaces: what the compiler reads."""
    lines = [l.rstrip() for l in COMMENT.sub("", text).split("\n")]
    return [l for l in lines if l.strip()]


def english_left(text, where):
    for c in COMMENT.findall(text):
        # The export's header names the command line and how to build: no sentence there.
        words = re.sub(r"`[^`]*`|--\S+|\S+\.(c|exe|dll|zip|h)\b|GL_\w+|gl\w+|glu\w+", " ", c)
        m = ENGLISH.search(words)
        if m:
            fails.append(f"{where}: English '{m.group(0)}' left in: {c[:160]}")
            return


shutil.rmtree(work, ignore_errors=True)
compiled = 0
have_cc = shutil.which("cc") and os.path.exists("/usr/include/GL/freeglut.h")
for exe in exes:
    ch = os.path.basename(exe)
    run = lambda *a: subprocess.run([exe, *a], capture_output=True, text=True, env=env)
    en, ro = run("--scene", "all", "--print-gl"), run("--lang", "ro", "--scene", "all", "--print-gl")
    if en.returncode or ro.returncode:
        fails.append(f"{ch} --print-gl: exit {en.returncode} / {ro.returncode}: {ro.stderr.strip()}")
        continue
    if code(en.stdout) != code(ro.stdout):
        a, b = code(en.stdout), code(ro.stdout)
        at = next((i for i, (x, y) in enumerate(zip(a, b)) if x != y), min(len(a), len(b)))
        fails.append(f"{ch} --print-gl: the code differs in Romanian at statement {at}: "
                     f"{a[at] if at < len(a) else '(end)'!r} / {b[at] if at < len(b) else '(end)'!r}")
    if en.stdout == ro.stdout:
        fails.append(f"{ch} --print-gl: nothing translated")
    english_left(ro.stdout, f"{ch} --lang ro --print-gl")
    folders = {}
    for lang in ("en", "ro"):
        d = os.path.join(work, ch, lang) + "/"
        os.makedirs(d)
        r = run("--lang", lang, "--scene", "all", "--export-glut", d)
        if r.returncode:
            fails.append(f"{ch} --lang {lang} --export-glut: exit {r.returncode}: {r.stderr.strip()}")
        folders[lang] = d
    for name in sorted(os.listdir(folders["en"])):
        e = open(folders["en"] + name, encoding="utf-8").read()
        try:
            r = open(folders["ro"] + name, encoding="utf-8").read()
        except OSError:
            fails.append(f"{ch}: no Romanian {name}")
            continue
        if code(e) != code(r):
            a, b = code(e), code(r)
            at = next((i for i, (x, y) in enumerate(zip(a, b)) if x != y), min(len(a), len(b)))
            fails.append(f"{ch} {name}: the code differs in Romanian at line {at}: "
                         f"{a[at] if at < len(a) else '(end)'!r} / {b[at] if at < len(b) else '(end)'!r}")
        english_left(r, f"{ch} --lang ro {name}")
        for k, line in enumerate(r.split("\n"), 1):
            if len(line) > 120 and not line.lstrip().startswith(("{", "static const GLubyte")) and "," not in line[-2:]:
                fails.append(f"{ch} --lang ro {name}:{k}: {len(line)} columns: {line[:80]}...")
                break
        if have_cc:
            c = subprocess.run(["cc", "-fsyntax-only", "-x", "c", folders["ro"] + name], capture_output=True, text=True)
            compiled += 1
            if c.returncode:
                fails.append(f"{ch} --lang ro {name}: gcc: {c.stderr.strip()[:300]}")
for f in fails:
    print("FAIL", f)
if not fails:
    print(f"{len(exes)} chapters: --print-gl and --export-glut in Romanian, the same code as in English, "
          f"{compiled} Romanian exports read by gcc")
sys.exit(1 if fails else 0)
