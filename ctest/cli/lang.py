#!/usr/bin/env python3
"""lang.py CHAPTER_EXE...: the language of --list-scenes, --list-exercises, --list-params and --help
(issue 32). For every chapter: --lang ro translates every scene's description, every question, every
parameter's help and every option's help, and LANG=ro_RO.UTF-8 gives the same text without --lang;
English stays the default (the C locale, where gettext ignores LANGUAGE too), and --lang en wins
over a Romanian locale. Names, sections and the options themselves are the same in both languages.
(It was a shell script that started an awk or sed per line: 22 s, now a few.)"""
import os
import re
import subprocess
import sys

failed = False


def no(what):
    global failed
    print("FAIL " + what)
    failed = True


def run(exe, *args, lang="C", language=None, keep_lc_messages=False):
    """(exit status, stdout, stderr) of exe under LANG=lang, LC_ALL unset, LANGUAGE as given."""
    env = {k: v for k, v in os.environ.items() if k not in ("LANGUAGE", "LC_ALL", "LC_MESSAGES")}
    env["LANG"] = lang
    if language is not None:
        env["LANGUAGE"] = language
    if keep_lc_messages and "LC_MESSAGES" in os.environ:
        env["LC_MESSAGES"] = os.environ["LC_MESSAGES"]
    p = subprocess.run([exe, *args], capture_output=True, env=env)
    return p.returncode, p.stdout.decode("utf-8", "replace").rstrip("\n"), p.stderr.decode("utf-8", "replace").rstrip("\n")


def fields(line, n=2):
    return line.split()[:n]


ENGLISH = re.compile(r"(?<![A-Za-z0-9_])(the|and|is|of|with|to|from|by|at|on|so|which|that|not|gives)(?![A-Za-z0-9_])")
SECTION = re.compile(r"(1\.1|secțiunea [0-9.]+|din [0-9.]+\.)")

for exe in sys.argv[1:]:
    ch = os.path.basename(exe)
    rc, en, _ = run(exe, "--list-scenes")
    if rc != 0:
        no(f"{ch}: --list-scenes")
    rc, ro, _ = run(exe, "--lang", "ro", "--list-scenes")
    if rc != 0:
        no(f"{ch}: --lang ro --list-scenes")
    if run(exe, "--list-scenes", lang="ro_RO.UTF-8")[1] != ro:
        no(f"{ch}: LANG=ro_RO.UTF-8 does not give what --lang ro gives")
    if run(exe, "--list-scenes", language="ro")[1] != en:
        no(f"{ch}: LANGUAGE=ro under the C locale is not English (gettext ignores LANGUAGE there)")
    if run(exe, "--lang", "en", "--list-scenes", lang="ro_RO.UTF-8", keep_lc_messages=True)[1] != en:
        no(f"{ch}: --lang en is not English")
    if run(exe, "--list-scenes", lang="ro_RO.UTF-8", language="en")[1] != en:
        no(f"{ch}: LANGUAGE=en is not English")
    if len(en.splitlines()) != len(ro.splitlines()):
        no(f"{ch}: a different number of scenes")
    # Line by line: the same name and section, another description.
    for e, r in zip(en.splitlines(), ro.splitlines()):
        if fields(e) != fields(r):
            no(f"{ch}: '{e}' and '{r}' name different scenes")
        if e == r:
            no(f"{ch}: not translated: {e}")
    # --list-exercises: every question translated, each naming its section.
    een, ero = run(exe, "--list-exercises")[1], run(exe, "--lang", "ro", "--list-exercises")[1]
    if len(een.splitlines()) != len(ero.splitlines()):
        no(f"{ch}: a different number of exercises")
    for line in een.splitlines():
        parts = line.split(None, 2)
        if len(parts) < 2:
            continue
        flag, ident, rest = parts[0], parts[1], parts[2] if len(parts) > 2 else ""
        r = next((x for x in ero.splitlines() if f"{flag} {ident}  " in x), "")
        if not r:
            no(f"{ch}: no Romanian line for {flag} {ident}")
            continue
        if r.strip() == f"{flag} {ident}  {rest}":
            no(f"{ch}: not translated: {flag} {ident}")
        if not SECTION.search(r):
            no(f"{ch}: {flag} {ident} names no section: {r}")
    # --list-params of every scene: each parameter's help translated (its key, default and range not).
    pen = run(exe, "--scene", "all", "--list-params")[1]
    pro = run(exe, "--lang", "ro", "--scene", "all", "--list-params")[1]
    for e, r in zip(pen.splitlines(), pro.splitlines()):
        if e == r:
            no(f"{ch} --list-params: not translated: {e}")
        # A scene's key or drag: translated, the parameter it changes (in parentheses) the same.
        if e.startswith("  key ") or "-drag: " in e:
            if e.rsplit("(", 1)[-1] != r.rsplit("(", 1)[-1]:
                no(f"{ch} --list-params: another parameter: {r}")
            continue
        if e != "  (no parameters)" and e.startswith("  ") and fields(e) != fields(r):
            no(f"{ch} --list-params: another parameter or default: {r}")
    # --exercise all and --example all: the worked steps too: as many lines as in English, and no
    # English word left, the answer's line ("Răspuns:") included (i18n.answers checks its keys and
    # values one by one).
    for what in ("exercise", "example"):
        xen = [l for l in run(exe, f"--{what}", "all")[1].splitlines() if " ms" not in l]
        xro = [l for l in run(exe, "--lang", "ro", f"--{what}", "all")[1].splitlines() if " ms" not in l]
        if len(xen) != len(xro):
            no(f"{ch} --{what} all: another number of lines in Romanian")
        left = [l for l in xro if ENGLISH.search(l)][:3]
        if left:
            no(f"{ch} --lang ro --{what} all: English left: " + "\n".join(left))
    # --help: every option's description translated, the usage line and the key help too.
    henv = run(exe, "--help")[1].splitlines()
    hro = run(exe, "--lang", "ro", "--help")[1].splitlines()
    if not any(l.startswith(f"Utilizare: {ch} [OPȚIUNI]") for l in hro):
        no(f"{ch}: --lang ro --help has no Romanian usage line")
    if not any(l.startswith("Taste în fereastră") for l in hro):
        no(f"{ch}: --lang ro --help has no Romanian key help")
    for i, e in enumerate(henv):
        if not e.startswith("  -"):
            continue
        r = hro[i] if i < len(hro) else ""
        if e == r:
            no(f"{ch} --help: not translated: {e}")
        if fields(e, 1) != fields(r, 1):
            no(f"{ch} --help: another option on line {i + 1}: {r}")
    # A mistake's one line in Romanian, the same exit status; English by default.
    rc, _, err = run(exe, "--lang", "ro", "--scene", "nu_exista")
    if not (rc == 2 and any(l.startswith(f"{ch}: eroare: scenă necunoscută 'nu_exista' (permise: ") for l in err.splitlines())):
        no(f"{ch} --lang ro --scene nu_exista: exit {rc}, {err}")
    rc, _, err = run(exe, "--scene", "nu_exista")
    if not any(l.startswith(f"{ch}: error: unknown scene 'nu_exista' (allowed: ") for l in err.splitlines()):
        no(f"{ch} --scene nu_exista in English: {err}")
    rc, _, err = run(exe, "--frames", "x", lang="ro_RO.UTF-8")
    if not (rc == 2 and err == f"{ch}: eroare: număr de cadre greșit 'x' (permise: numere întregi 1..10000)"):
        no(f"{ch} LANG=ro --frames x: exit {rc}, {err}")

if not failed:
    print("every chapter's --list-scenes, --list-exercises, --list-params and --help in Romanian with --lang ro and LANG=ro_RO.UTF-8")
sys.exit(1 if failed else 0)
