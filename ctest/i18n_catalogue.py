#!/usr/bin/env python3
"""The catalogue is complete and current (issue 32): po/gl-course-labs.pot is exactly what
po/extract.sh extracts from the sources now (a string added through tr(), LAB_TEXT or LAB_SCENE
without refreshing it fails here), po/ro.po translates every one of its messages and no other
(msgfmt --check --statistics: no untranslated or fuzzy entry; msgcmp both ways), and every
Romanian text uses the comma-below letters (U+0219, U+021B), never the cedilla forms."""
import os
import re
import subprocess
import sys
import tempfile

root = sys.argv[1]
fails = []


def msgids(path):
    text = open(path, encoding="utf-8").read()
    out = {}
    for block in text.split("\n\n"):
        m = re.search(r'^msgid ((?:"(?:[^"\\]|\\.)*"\s*)+)(?:msgid_plural (?:"(?:[^"\\]|\\.)*"\s*)+)?msgstr', block, re.M | re.S)
        if not m:
            continue
        if re.search(r"^#, .*fuzzy", block, re.M):
            fails.append(f"{os.path.basename(path)}: a fuzzy entry: {block[:80]!r}")
        mid = "".join(re.findall(r'"((?:[^"\\]|\\.)*)"', m.group(1)))
        # msgstr, or a plural message's msgstr[0] .. msgstr[n]: each form must be there (an empty
        # form is an untranslated message)
        forms = re.findall(r'^msgstr(?:\[\d+\])? ((?:"(?:[^"\\]|\\.)*"\s*)+)', block, re.M | re.S)
        texts = ["".join(re.findall(r'"((?:[^"\\]|\\.)*)"', f)) for f in forms]
        out[mid] = "\n".join(texts) if all(texts) else ""
    return out


pot = os.path.join(root, "po", "gl-course-labs.pot")
po = os.path.join(root, "po", "ro.po")
with tempfile.TemporaryDirectory() as tmp:
    fresh = os.path.join(tmp, "fresh.pot")
    subprocess.run(["sh", os.path.join(root, "po", "extract.sh"), fresh], check=True)
    if open(fresh, encoding="utf-8").read() != open(pot, encoding="utf-8").read():
        a, b = set(msgids(fresh)), set(msgids(pot))
        fails.append("po/gl-course-labs.pot is not what the sources give: run sh po/extract.sh po/gl-course-labs.pot "
                     "and translate the new entries in po/ro.po; new: %s; gone: %s" % (sorted(a - b)[:5], sorted(b - a)[:5]))
stats = subprocess.run(["msgfmt", "--check", "--statistics", "-o", os.devnull, po], capture_output=True, text=True)
if stats.returncode != 0 or re.search(r"untranslated|fuzzy", stats.stderr) or "translated message" not in stats.stderr:
    fails.append("msgfmt --check --statistics po/ro.po: " + stats.stderr.strip().replace("\n", " | "))
template, romanian = msgids(pot), msgids(po)
romanian.pop("", None)
template.pop("", None)
missing = sorted(set(template) - set(romanian))
extra = sorted(set(romanian) - set(template))
if missing:
    fails.append(f"po/ro.po lacks {len(missing)} messages of the template, e.g. {missing[:3]}")
if extra:
    fails.append(f"po/ro.po has {len(extra)} messages no source uses, e.g. {extra[:3]} (msgmerge drops them)")
empty = [k for k, v in romanian.items() if not v]
if empty:
    fails.append(f"po/ro.po leaves {len(empty)} messages untranslated, e.g. {empty[:3]}")
cedilla = [v for v in romanian.values() if re.search("[\u015e\u015f\u0162\u0163]", v)]
if cedilla:
    fails.append(f"cedilla s / t (U+015E/F, U+0162/3) instead of comma below (U+0218/9, U+021A/B): {cedilla[:2]}")
# "{de}" (Romanian's "de" after 20 and more, lab::fill) stands right after a number's hole, "{} {de}pixeli",
# and only in a translation.
de = [v for v in romanian.values() if re.search(r"(?<!\{\} )\{de\}", v)] + [k for k in template if "{de}" in k]
if de:
    fails.append(f"{{de}} that does not follow a '{{}} ' in a translation, or in a msgid: {de[:2]}")
# lab::plural picks Romanian's forms by the formula written in common/i18n/i18n.cpp: it must be
# the header's Plural-Forms (msgfmt uses the header's; the program uses its own).
header_rule = re.search(r"Plural-Forms: nplurals=3; plural=(.*?);\\n", open(po, encoding="utf-8").read())
code = open(os.path.join(root, "common", "i18n", "i18n.cpp"), encoding="utf-8").read()
if not header_rule or f"plural={header_rule.group(1)}, the header of po/ro.po" not in code:
    fails.append("po/ro.po's Plural-Forms is not the rule common/i18n/i18n.cpp's romanianPluralForm states")
# A translation that is another message's (issue 49: separate_specular's angle read "(x, y, z) al
# sursei punctuale", shadows' light "sfera rotită ... (grade)"): the marks a msgid carries into its
# Romanian unchanged must be there, and no mark the msgid lacks.
marks = {"(x, y, z)": "(x, y, z)", "(degrees)": "(grade)"}
swapped = [k for k, v in romanian.items() for en, ro in marks.items() if (en in k) != (ro in v) and v]
if swapped:
    fails.append(f"a translation that does not match its msgid's (x, y, z) / (degrees): {swapped[:3]}")
for f in fails:
    print("FAIL", f)
if not fails:
    print(f"po/ro.po translates all {len(template)} messages of po/gl-course-labs.pot, which is current; "
          + stats.stderr.strip())
sys.exit(1 if fails else 0)
