#!/usr/bin/env python3
"""Every scene's labels in Romanian fit (issue 32): each chapter renders all its scenes headless with
--lang ro, and in each picture no label runs past the picture's edge (lab:labels_cut, written by
common/app/text.cpp when a letter falls outside) and no two labels' boxes (lab:labels) overlap. The
pictures record lab:lang = ro. English is checked the same way, so a scene's own layout is not
blamed on the translation.

  i18n_labels.py OUT_DIR CHAPTER_EXE...
"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "grading"))
from gradecheck import check, finish, text_chunks  # noqa: E402

out, exes = sys.argv[1], sys.argv[2:]
shutil.rmtree(out, ignore_errors=True)


def boxes(text):
    return [tuple(int(v) for v in b.split(",")) for b in text.split(";") if b] if text else []


def overlap(a, b):
    return a[0] <= b[2] and b[0] <= a[2] and a[1] <= b[3] and b[1] <= a[3]


for lang in ("en", "ro"):
    seen = 0
    for exe in exes:
        ch = os.path.basename(exe)
        d = os.path.join(out, lang, ch) + "/"
        os.makedirs(d)
        r = subprocess.run([exe, "--headless", "--lang", lang, "--scene", "all", "--screenshot", d], capture_output=True, text=True)
        check(r.returncode == 0, f"{ch} --lang {lang} --scene all: exit {r.returncode} {r.stderr.strip()[-200:]}")
        for f in sorted(os.listdir(d)):
            md = text_chunks(os.path.join(d, f))
            name = f"{lang} {ch}/{f[:-4]}"
            check(md.get("lab:lang") == lang, f"{name}: lab:lang = {md.get('lab:lang')}")
            cut = md.get("lab:labels_cut", "")
            check(not cut, f"{name}: no label runs past the edge" + (f": {cut[:300]}" if cut else ""))
            b = boxes(md.get("lab:labels", ""))
            seen += len(b)
            pairs = [(p, q) for i, p in enumerate(b) for q in b[i + 1:] if overlap(p, q)]
            check(not pairs, f"{name}: {len(b)} labels, none overlapping" + (f": {pairs[:3]}" if pairs else ""))
    check(seen > 500, f"{lang}: {seen} label boxes read from the pictures (the test sees them)")
print("pictures: " + out)
finish()
