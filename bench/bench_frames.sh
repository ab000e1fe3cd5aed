#!/bin/sh
# bench_frames.sh BUILD_DIR [FRAMES] [SIZE] [ROUNDS]: for every scene of every chapter, the modern
# frame time next to the legacy twin's (Mesa's own fixed-function pipeline on the same
# rasterizer): p50 of FRAMES frames (default 30) at SIZE (default 1280x720), the two measured in
# turn ROUNDS times (default 3), the best p50 of each kept, so that a noisy moment of the machine
# does not land on one side only. Prints a table and a summary: scenes where the modern path is
# slower than the twin, and scenes under 60 fps. Not a test: read the ratios of one run.
set -eu
build="$1"; frames="${2:-30}"; size="${3:-1280x720}"; rounds="${4:-3}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
p50() { sed -n "s/^benchmark \([a-z0-9_]*\): .* p50 \([0-9.]*\) ms.*/\1 \2/p"; }
printf "%-12s %-16s %10s %10s %7s\n" chapter scene "modern ms" "twin ms" ratio
slower=0; slow=0; total=0
for ch in primitives lighting textures transforms viewing blending fog quadrics bezier; do
  [ -x "$build/bin/$ch" ] || continue
  : > "$tmp/m.all"; : > "$tmp/l.all"
  r=0
  while [ $r -lt "$rounds" ]; do
    "$build/bin/$ch" --headless --scene all --size "$size" --frames "$frames" --benchmark 2>/dev/null | p50 >> "$tmp/m.all"
    "$build/bin/$ch" --legacy --scene all --size "$size" --frames "$frames" --benchmark 2>/dev/null | p50 >> "$tmp/l.all"
    r=$((r + 1))
  done
  best() { awk '!($1 in m) || $2 < m[$1] {if (!($1 in m)) o[n++] = $1; m[$1] = $2} END {for (i = 0; i < n; i++) print o[i], m[o[i]]}' "$1"; }
  best "$tmp/m.all" > "$tmp/m"
  best "$tmp/l.all" > "$tmp/l"
  while read -r scene ms; do
    twin=$(awk -v s="$scene" '$1 == s {print $2}' "$tmp/l")
    total=$((total + 1))
    if [ -n "$twin" ]; then
      ratio=$(awk -v a="$ms" -v b="$twin" 'BEGIN {printf "%.2f", a / b}')
      awk -v a="$ms" -v b="$twin" 'BEGIN {exit !(a > b)}' && slower=$((slower + 1))
    else
      twin="-"; ratio="-"
    fi
    awk -v a="$ms" 'BEGIN {exit !(a > 1000 / 60)}' && slow=$((slow + 1))
    printf "%-12s %-16s %10s %10s %7s\n" "$ch" "$scene" "$ms" "$twin" "$ratio"
  done < "$tmp/m"
done
echo "scenes: $total; modern slower than its twin: $slower; under 60 fps (p50 > 16.7 ms): $slow"
