#!/usr/bin/env python3
"""po/refresh.py: rewrites po/ro.po in the template's order (po/gl-course-labs.pot), keeping every
translation it has and leaving new messages empty (msgstr ""), which i18n.catalogue then reports
until they are translated. The same as msgmerge --no-fuzzy-matching, without its line wrapping,
so that a diff shows one line per message."""
import re
import sys

root = sys.argv[1] if len(sys.argv) > 1 else "."


def entries(text):
    out = []
    for block in text.strip().split("\n\n"):
        m = re.search(r'^msgid ((?:"(?:[^"\\]|\\.)*"\s*)+)msgstr ((?:"(?:[^"\\]|\\.)*"\s*)+)', block, re.M | re.S)
        if not m:
            continue
        comments = [l for l in block.split("\n") if l.startswith("#")]
        mid = "".join(re.findall(r'"((?:[^"\\]|\\.)*)"', m.group(1)))
        mstr = "".join(re.findall(r'"((?:[^"\\]|\\.)*)"', m.group(2)))
        out.append((comments, mid, mstr))
    return out


po_path, pot_path = f"{root}/po/ro.po", f"{root}/po/gl-course-labs.pot"
po = open(po_path, encoding="utf-8").read()
header = po[: po.index("\n\n", po.index('msgid ""')) + 1]
have = {mid: mstr for _, mid, mstr in entries(po) if mid}
blocks = [header.rstrip("\n")]
for comments, mid, _ in entries(open(pot_path, encoding="utf-8").read()):
    blocks.append("\n".join(c for c in comments if c.startswith("#:")) + f'\nmsgid "{mid}"\nmsgstr "{have.get(mid, "")}"')
open(po_path, "w", encoding="utf-8").write("\n\n".join(blocks) + "\n")
