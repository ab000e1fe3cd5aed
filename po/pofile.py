"""A .po or .pot file's entries, read as po/refresh.py and ctest's i18n tests read them: each
block's comments, msgid, msgid_plural (or None) and its msgstr forms, the strings joined but not
unescaped (a \\" stays as written)."""
import re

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
