#!/bin/sh
# update-references.sh BUILD_DIR CHAPTER...: regenerates reference_images/<chapter>/<scene>.png.
#
# Run only on purpose, after looking at the scene (README: "Updating references"). A reference is
# written only when the scene's legacy twin — the fixed-function pipeline — agrees with the
# modern render under the project's comparator; scenes without a twin are written and listed so
# that their CPU probes (the unit tests) and a person's look can prove them. Never run by ctest.
set -u
build="$1"; shift
here="$(cd "$(dirname "$0")/.." && pwd)"
refs="$here/reference_images"
grade="$build/bin/labgrade"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
unset GALLIUM_DRIVER  # references are llvmpipe renders
status=0
for ch in "$@"; do
  exe="$build/bin/$ch"
  mkdir -p "$tmp/$ch/modern" "$tmp/$ch/legacy" "$refs/$ch"
  "$exe" --headless --scene all --screenshot "$tmp/$ch/modern/" 2>/dev/null || { echo "$ch: render failed"; status=1; continue; }
  legacy="$("$exe" --list-scenes --legacy | awk '{print $1}')"
  [ -n "$legacy" ] && "$exe" --legacy --scene all --screenshot "$tmp/$ch/legacy/" 2>/dev/null
  for png in "$tmp/$ch/modern/"*.png; do
    s="$(basename "$png" .png)"
    if echo "$legacy" | grep -qx "$s"; then
      if ! verdict="$("$grade" compare "$tmp/$ch/legacy/$s.png" "$png")"; then
        echo "$ch/$s: NOT updated: the legacy twin disagrees: $verdict"
        status=1
        continue
      fi
      echo "$ch/$s: updated (legacy twin agrees: $verdict)"
    else
      echo "$ch/$s: updated (no legacy twin: prove it by its CPU probes and by looking at it)"
    fi
    cp "$png" "$refs/$ch/$s.png"
  done
done
echo "Look at every changed image before committing it: git status $refs"
exit $status
