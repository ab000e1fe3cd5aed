#!/usr/bin/env python3
"""The course's terms in po/ro.po (issue 49), from po/terms.tsv: no Romanian message uses a word
the table forbids, and every message whose English holds a term is translated with the notes'
term. First it proves it can fail: a catalogue with one message of each kind of mistake must give
exactly those two findings.

  i18n_terms.py SOURCE_DIR
"""
import os
import re
import sys

root = sys.argv[1]
sys.dont_write_bytecode = True  # nothing written into the source tree
sys.path.insert(0, os.path.join(root, "po"))
import pofile  # noqa: E402  (po/refresh.py reads the catalogue so too)
IDENT = re.compile(r"[\w.]*[._][\w.]*|\bgl\w+|\bglu\w+")  # GL_CLAMP_TO_BORDER, light0.ambient, gluQuadricNormals


def entries(text):
    """(msgid, [msgstr, ...]) of each translated message of a .po text (plural forms: each msgstr[i])."""
    return [(mid, [f for f in forms if f]) for _, mid, _, forms in pofile.entries(text) if mid]


def terms():
    rows = []
    for line in open(os.path.join(root, "po", "terms.tsv"), encoding="utf-8"):
        if line.startswith("#") or not line.strip():
            continue
        cols = line.rstrip("\n").split("\t")
        english, romanian, section = cols[:3]
        forbidden = cols[3] if len(cols) > 3 and cols[3] else None
        rows.append((re.compile(r"\b(%s)\b" % english, re.I), re.compile(romanian, re.I), section,
                     re.compile(forbidden, re.I) if forbidden else None, romanian))
    return rows


def findings(catalogue, table):
    found = []
    for msgid, strs in catalogue:
        english = IDENT.sub(" ", msgid)
        for en, ro, section, forbidden, ro_text in table:
            for s in strs:
                if forbidden and forbidden.search(s):
                    found.append(f"{msgid[:70]!r} -> {s[:70]!r}: '{forbidden.search(s).group(0)}' is not the notes' word "
                                 f"({section}: {ro_text})")
                elif en.search(english) and not ro.search(s):
                    found.append(f"{msgid[:70]!r} -> {s[:70]!r}: '{en.search(english).group(0)}' is '{ro_text}' in the notes "
                                 f"({section})")
    return found


table = terms()
# It can fail: a forbidden word, and a term translated otherwise; and an identifier is not a term.
sample = entries('msgid "its convex hull"\nmsgstr "înfășurătoarea convexă"\n\n'
                 'msgid "the fog factor f"\nmsgstr "f, gradul de ceață"\n\n'
                 'msgid "light0.ambient and GL_CLAMP_TO_BORDER"\nmsgstr "light0.ambient și GL_CLAMP_TO_BORDER"\n')
got = findings(sample, table)
if len(got) != 2 or "înfășurătoarea" not in got[0] or "fog factor" not in got[1]:
    print("i18n_terms.py cannot tell a wrong term from a right one:", got)
    sys.exit(1)
catalogue = entries(open(os.path.join(root, "po", "ro.po"), encoding="utf-8").read())
found = findings(catalogue, table)
for f in found:
    print("ro.po:", f)
print(f"{len(table)} terms of po/terms.tsv over {len(catalogue)} messages: {len(found)} finding(s)")
sys.exit(1 if found else 0)
