#!/usr/bin/env python3
"""po/refresh.py: rewrites po/ro.po in the template's order (po/gl-course-labs.pot), keeping every
translation it has and leaving new messages empty (msgstr ""), which i18n.catalogue then reports
until they are translated. The same as msgmerge --no-fuzzy-matching, without its line wrapping,
so that a diff shows one line per message. A plural message (lab::plural, an ngettext) keeps
msgid_plural and gets Romanian's three forms, msgstr[0] .. msgstr[2] (the header's Plural-Forms)."""
import os
import sys

sys.dont_write_bytecode = True  # nothing written beside the catalogue
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pofile import FORMS, entries  # noqa: E402

root = sys.argv[1] if len(sys.argv) > 1 else "."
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
