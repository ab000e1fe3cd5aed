#!/usr/bin/env python3
"""zipdir.py DIR OUT.zip: every file under DIR into OUT.zip, named from DIR's parent (DIR's own
name is the zip's top folder), with Python's zipfile (no zip package needed): entries sorted, dated
2000-01-01 and mode 644, so the zip adds no date or order of its own. Used by
scripts/package-windows.sh and scripts/package-web.sh."""
import os
import sys
import zipfile


def main():
    if len(sys.argv) != 3:
        print("usage: zipdir.py DIR OUT.zip", file=sys.stderr)
        return 2
    top, target = os.path.abspath(sys.argv[1]), sys.argv[2]
    parent = os.path.dirname(top)
    with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED, compresslevel=9) as z:
        for base, dirs, files in os.walk(top):
            dirs.sort()
            for name in sorted(files):
                path = os.path.join(base, name)
                info = zipfile.ZipInfo(os.path.relpath(path, parent), (2000, 1, 1, 0, 0, 0))
                info.compress_type = zipfile.ZIP_DEFLATED
                info.external_attr = 0o644 << 16
                with open(path, "rb") as f:
                    z.writestr(info, f.read(), compresslevel=9)
    return 0


if __name__ == "__main__":
    sys.exit(main())
