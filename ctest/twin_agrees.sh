#!/bin/sh
# twin_agrees.sh LABGRADE EXE OUTDIR SCENE KEY=VALUE...: renders SCENE with the parameters both
# modern and legacy, and passes when the comparator accepts the modern render against the twin.
grade="$1"; exe="$2"; out="$3"; scene="$4"; shift 4
mkdir -p "$out" || exit 1
name="$(echo "$scene $*" | tr ' =/,' '_-__')"
sets=""
for kv in "$@"; do sets="$sets --set $kv"; done
# shellcheck disable=SC2086
"$exe" --headless --scene "$scene" $sets --screenshot "$out/$name.png" 2>/dev/null || { echo "modern render failed"; exit 1; }
# shellcheck disable=SC2086
"$exe" --legacy --scene "$scene" $sets --screenshot "$out/$name.legacy.png" 2>/dev/null || { echo "legacy render failed"; exit 1; }
exec "$grade" compare "$out/$name.legacy.png" "$out/$name.png" --diff "$out/$name.diff.png"
