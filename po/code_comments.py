#!/usr/bin/env python3
"""po/code_comments.py POT FILE...: the comments of the C code that the suite writes out (issue 32).

An exported program's functions (a procedure's definition: the ground's loop, the checkerboard, the
quadric's cube ...) are C text inside C++ string literals; their comments are shown to students as
they are, so they are messages too. This finds every C comment /* ... */ written whole inside one
C++ string (adjacent literals joined, as the compiler joins them; raw strings R"(...)" too) and
writes it as a message, its text normalized as lab::ff::translateComments reads it at run time:
the lines between /* and */ stripped, a continuation line's leading "*" dropped, joined by single
spaces. po/extract.sh runs it on the .pot xgettext wrote: each comment not already a message there is
appended. A comment with no word of three letters (a formula, "ds/du") is not a message."""
import re
import sys


def literals(src):
    """(line, text) of each run of adjacent C++ string literals, escapes resolved; C++ comments
    and character literals skipped."""
    out, i, n = [], 0, len(src)
    run, run_line, last_end = None, 0, -1
    def flush():
        nonlocal run
        if run is not None:
            out.append((run_line, run))
        run = None
    while i < n:
        c = src[i]
        if src.startswith("//", i):
            i = src.find("\n", i)
            i = n if i < 0 else i
            continue
        if src.startswith("/*", i):
            j = src.find("*/", i + 2)
            i = n if j < 0 else j + 2
            continue
        if c == "'":
            j = i + 1
            while j < n and src[j] != "'":
                j += 2 if src[j] == "\\" else 1
            i = j + 1
            continue
        m = re.match(r'(?:u8|u|U|L)?R"([^(\s]*)\(', src[i:i + 40]) if c in 'uULR' and (i == 0 or not (src[i - 1].isalnum() or src[i - 1] == "_")) else None
        if m:
            end = src.find(")" + m.group(1) + '"', i + m.end())
            text = src[i + m.end():end]
            start, i = i, end + len(m.group(1)) + 2
        elif c == '"':
            j, buf = i + 1, []
            while src[j] != '"':
                if src[j] == "\\":
                    e = src[j + 1]
                    buf.append({"n": "\n", "t": "\t", "\\": "\\", '"': '"', "'": "'", "0": "\0"}.get(e, e))
                    j += 2
                else:
                    buf.append(src[j])
                    j += 1
            text, start, i = "".join(buf), i, j + 1
        else:
            if not c.isspace():
                flush()
            i += 1
            continue
        if run is None:
            run, run_line = text, src.count("\n", 0, start) + 1
        else:
            run += text
    flush()
    return out


def comments(code):
    """The normalized text of each whole C comment in code."""
    for m in re.finditer(r"/\*(.*?)\*/", code, re.S):
        yield normalize(m.group(1))


def normalize(body):
    words = []
    for k, line in enumerate(body.split("\n")):
        line = line.strip()
        if k and line.startswith("*"):
            line = line[1:].strip()
        if line:
            words.append(line)
    return " ".join(words)


def quote(s):
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"').replace("\t", "\\t").replace("\n", "\\n") + '"'


def main():
    pot, files = sys.argv[1], sys.argv[2:]
    have = set()
    text = open(pot, encoding="utf-8").read()
    for m in re.finditer(r'^msgid ((?:"(?:[^"\\]|\\.)*"\s*)+)', text, re.M):
        have.add("".join(re.findall(r'"((?:[^"\\]|\\.)*)"', m.group(1))))
    seen = {}
    for f in files:
        src = open(f, encoding="utf-8").read()
        for line, code in literals(src):
            for c in comments(code):
                if re.search(r"\b[a-z]{3,}\b", c) and quote(c)[1:-1] not in have:
                    seen.setdefault(c, {})[f] = line  # by file, as xgettext --add-location=file
    with open(pot, "a", encoding="utf-8") as o:
        for c, where in seen.items():
            o.write(f"\n#. a comment of the C code an export writes\n#: {' '.join(where)}\n#, no-c-format\nmsgid {quote(c)}\nmsgstr \"\"\n")


main()
