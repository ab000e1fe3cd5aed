#!/bin/sh
# screenshot_metadata.sh EXE OUT.png ARGS...: renders ARGS headless into OUT.png and prints the
# picture's metadata (oiiotool), for a test to match.
exe="$1"; out="$2"; shift 2
rm -f "$out" && mkdir -p "$(dirname "$out")" || exit 1
"$exe" --headless "$@" --screenshot "$out" 2>/dev/null || exit 1
oiiotool --info -v "$out"
