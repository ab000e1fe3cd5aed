#!/bin/sh
# bench_grade.sh BUILD_DIR [STUDENTS]: per-submission grading time of `labgrade batch` (one
# process, all cores) against one OpenImageIO `idiff` process per pair, on the same images.
# Submissions are the softpipe renders of every scene (close to, but not equal to, the
# references), copied once per student. Prints the README table row.
set -eu
build="$1"; n="${2:-20}"
here="$(cd "$(dirname "$0")/.." && pwd)"
refs="$here/reference_images"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
command -v idiff >/dev/null || { echo "idiff not installed (openimageio-tools)"; exit 1; }
for ch in $(ls "$refs"); do
  GALLIUM_DRIVER=softpipe "$build/bin/$ch" --headless --scene all --screenshot "$tmp/render/$ch/" 2>/dev/null
done
i=0
while [ $i -lt "$n" ]; do
  mkdir -p "$tmp/subs/student$i"
  cp -r "$tmp/render/"* "$tmp/subs/student$i/"
  i=$((i + 1))
done
files=$(find "$tmp/subs" -name '*.png' | wc -l)
t0=$(date +%s.%N)
"$build/bin/labgrade" batch --submissions "$tmp/subs" --references "$refs" --out "$tmp/out" --quiet >/dev/null || true
t1=$(date +%s.%N)
# idiff, one process per pair, with thresholds in the spirit of ours (fail > 3/255 on 0.2%).
for f in $(find "$tmp/subs" -name '*.png'); do
  ch=$(basename "$(dirname "$f")"); s=$(basename "$f")
  idiff -q -fail 0.0118 -failpercent 0.2 "$refs/$ch/$s" "$f" >/dev/null 2>&1 || true
done
t2=$(date +%s.%N)
awk -v n="$files" -v a="$t0" -v b="$t1" -v c="$t2" 'BEGIN {
  lg = (b - a) / n * 1000; id = (c - b) / n * 1000;
  printf "%d submissions: labgrade batch %.1f ms per submission, idiff %.1f ms per submission: %.1fx faster\n", n, lg, id, id / lg }'
