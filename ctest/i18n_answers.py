#!/usr/bin/env python3
"""The answers in the students' language (issue 32): the "Răspuns:" line of --lang ro --exercise all
and --example all names its keys and values in Romanian (common/app/cli.cpp answerWord), while
--json's answers keep the English identities the tests compare (its questions and steps are in the
language of the run). For every chapter, every key and every
string value of the answers (--json) that holds an English word has a Romanian translation in
po/ro.po (so a new key or value written without LAB_TEXT fails here), and no such word is left
as it is in the Romanian answer lines; --json's answers are the same whatever the language.

  i18n_answers.py SOURCE_DIR CHAPTER_EXE...
"""
import json
import os
import re
import subprocess
import sys

src, exes = sys.argv[1], sys.argv[2:]
# Symbols, not words: a variable's or a determinant's name stays as the notes write it.
SYMBOLS = {"alpha", "beta", "delta", "det", "dim", "rgb", "dda", "mend", "uv"}
env = {k: v for k, v in os.environ.items() if k not in ("LANGUAGE", "LC_ALL", "LC_MESSAGES")}
env["LANG"] = "C"


def catalogue():
    text = open(os.path.join(src, "po", "ro.po"), encoding="utf-8").read()
    out = {}
    for block in text.split("\n\n"):
        m = re.search(r'^msgid ((?:"(?:[^"\\]|\\.)*"\s*)+)', block, re.M)
        s = re.search(r'^msgstr(?:\[0\])? ((?:"(?:[^"\\]|\\.)*"\s*)+)', block, re.M)
        if m and s:
            join = lambda q: "".join(re.findall(r'"((?:[^"\\]|\\.)*)"', q)).replace('\\"', '"').replace("\\\\", "\\")
            out[join(m.group(1))] = join(s.group(1))
    return out


def wordy(text):
    """True when text holds an English word: a run of 3+ lower-case letters that is not a symbol."""
    return any(w not in SYMBOLS for w in re.findall(r"(?<![A-Za-z])[a-z]{3,}(?![A-Za-z])", text))


PATTERNS = [("the point ", "the point {}"), ("the line ", "the line {} + s {}"), ("the plane ", "the plane {} + s {} + t {}")]
ro_po = catalogue()
fails, checked = [], 0
for exe in exes:
    ch = os.path.basename(exe)
    for what in ("exercise", "example"):
        run = lambda *a: subprocess.run([exe, *a], capture_output=True, text=True, env=env)
        en, ro_json = run(f"--{what}", "all", "--json"), run("--lang", "ro", f"--{what}", "all", "--json")
        if en.returncode or not en.stdout.strip():
            continue  # a chapter without examples
        def steady(j):  # an answer without its timings (a benchmark's "ms")
            if isinstance(j, dict):
                return {k: steady(v) for k, v in j.items() if k != "ms"}
            return [steady(v) for v in j] if isinstance(j, list) else j
        if [steady(e["answer"]) for e in json.loads(en.stdout)] != [steady(e["answer"]) for e in json.loads(ro_json.stdout)]:
            fails.append(f"{ch} --{what} all --json: the answers differ with --lang ro (the JSON keeps the English identities)")
        ro_lines = [l for l in run("--lang", "ro", f"--{what}", "all").stdout.splitlines() if l.startswith("Răspuns:")]
        answers = [e["answer"] for e in json.loads(en.stdout)]
        if len(ro_lines) != len(answers):
            fails.append(f"{ch} --{what} all: {len(ro_lines)} Romanian answer lines for {len(answers)} answers")
            continue
        for answer, line in zip(answers, ro_lines):
            words = []
            def walk(j):
                if isinstance(j, dict):
                    for k, v in j.items():
                        words.append((k, True))
                        walk(v)
                elif isinstance(j, list):
                    for v in j:
                        walk(v)
                elif isinstance(j, str):
                    words.append((j, False))
            walk(answer)
            if re.search(r"(?<![\w=])(true|false)(?![\w])", line):  # JSON's booleans: da / nu
                fails.append(f"{ch} --{what}: true / false left in English in: {line[:160]}")
            for w, key in words:
                if not wordy(w):
                    continue
                checked += 1
                msgid = next((p for prefix, p in PATTERNS if w.startswith(prefix)), w)
                if not ro_po.get(msgid):
                    fails.append(f"{ch} --{what}: the answer's {'key' if key else 'value'} '{w}' has no Romanian in po/ro.po "
                                 "(mark it LAB_TEXT where the exercise writes it)")
                elif ro_po[msgid] != msgid and re.search(r"(?<![\w])" + re.escape(w + (":" if key else "")), line):
                    fails.append(f"{ch} --{what}: '{w}' left in English in: {line[:160]}")
for f in fails:
    print("FAIL", f)
if not fails:
    print(f"{len(exes)} chapters: {checked} words of the answers in Romanian, --json unchanged")
sys.exit(1 if fails else 0)
