#!/bin/sh
# mistake.sh LABGRADE REF OUTDIR EXE SCENE KEY=VALUE...: renders SCENE with a deliberate GL-level
# mistake (a scene parameter) and passes only when the comparator fails it against REF.
grade="$1"; ref="$2"; out="$3"; exe="$4"; scene="$5"; shift 5
mkdir -p "$out" || exit 1
name="$(echo "$scene $*" | tr ' =/' '_-_')"
sets=""
for kv in "$@"; do sets="$sets --set $kv"; done
# shellcheck disable=SC2086
"$exe" --headless --scene "$scene" $sets --screenshot "$out/$name.png" 2>/dev/null || { echo "render failed"; exit 1; }
verdict="$("$grade" compare "$ref" "$out/$name.png" --diff "$out/$name.diff.png")"
rc=$?
echo "$scene with $*: $verdict"
if [ $rc -eq 1 ]; then echo "caught"; exit 0; fi
echo "MISSED: the comparator did not fail this mistake (diff: $out/$name.diff.png)"
exit 1
