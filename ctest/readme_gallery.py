#!/usr/bin/env python3
"""README's gallery shows every reference image, and nothing that is not one."""
import os
import re
import sys

root = sys.argv[1]
readme = open(os.path.join(root, "README.md")).read()
shown = set(re.findall(r'<img src="(reference_images/[a-z_]+/[a-z0-9_]+\.png)"', readme))
refs = set()
for ch in os.listdir(os.path.join(root, "reference_images")):
    d = os.path.join(root, "reference_images", ch)
    if os.path.isdir(d):
        refs |= {f"reference_images/{ch}/{f}" for f in os.listdir(d) if f.endswith(".png")}
missing, extra = sorted(refs - shown), sorted(shown - refs)
for m in missing:
    print("not in README's gallery:", m)
for e in extra:
    print("README shows a picture that is not a reference:", e)
print(f"{len(shown & refs)} of {len(refs)} reference images in README's gallery")
sys.exit(1 if missing or extra else 0)
