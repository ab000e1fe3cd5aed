#!/usr/bin/env python3
"""po/refresh.py: rewrites po/ro.po in the template's order (po/gl-course-labs.pot), keeping every
translation it has and leaving new messages empty (msgstr ""), which i18n.catalogue then reports
until they are translated. The same as msgmerge --no-fuzzy-matching, without its line wrapping,
so that a diff shows one line per message. A plural message (lab::plural, an ngettext) keeps
msgid_plural and gets Romanian's three forms, msgstr[0] .. msgstr[2] (the header's Plural-Forms)."""
import re
import sys

root = sys.argv[1] if len(sys.argv) > 1 else "."
FORMS = 3  # nplurals in po/ro.po's header
STR = r'((?:"(?:[^"\\]|\\.)*"\s*)+)'


def joined(quoted):
    return "".join(re.findall(r'"((?:[^"\\]|\\.)*)"', quoted))


def entries(text):
    """(comments, msgid, msgid_plural or None, [msgstr forms]) for each block."""
    out = []
    for block in text.strip().split("\n\n"):
        m = re.search(r"^msgid " + STR, block, re.M | re.S)
        if not m:
            continue
        comments = [l for l in block.split("\n") if l.startswith("#")]
        mid = joined(m.group(1))
        p = re.search(r"^msgid_plural " + STR, block, re.M | re.S)
        if p:
            forms = {int(k): joined(v) for k, v in re.findall(r"^msgstr\[(\d+)\] " + STR, block, re.M | re.S)}
            out.append((comments, mid, joined(p.group(1)), [forms.get(k, "") for k in range(FORMS)]))
        else:
            s = re.search(r"^msgstr " + STR, block, re.M | re.S)
            out.append((comments, mid, None, [joined(s.group(1)) if s else ""]))
    return out


po_path, pot_path = f"{root}/po/ro.po", f"{root}/po/gl-course-labs.pot"
po = open(po_path, encoding="utf-8").read()
header = po[: po.index("\n\n", po.index('msgid ""')) + 1]
have = {mid: strs for _, mid, _, strs in entries(po) if mid}
blocks = [header.rstrip("\n")]
for comments, mid, plural, _ in entries(open(pot_path, encoding="utf-8").read()):
    where = "\n".join(c for c in comments if c.startswith("#:"))
    if plural is None:
        blocks.append(f'{where}\nmsgid "{mid}"\nmsgstr "{have.get(mid, [""])[0]}"')
    else:
        forms = have.get(mid, [])
        forms = forms if len(forms) == FORMS else [""] * FORMS
        blocks.append(f'{where}\nmsgid "{mid}"\nmsgid_plural "{plural}"\n'
                      + "\n".join(f'msgstr[{k}] "{forms[k]}"' for k in range(FORMS)))
open(po_path, "w", encoding="utf-8").write("\n\n".join(blocks) + "\n")
