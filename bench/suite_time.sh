#!/usr/bin/env bash
# suite_time.sh [BUILD_DIR] [ctest options]: runs the whole suite as README says (ctest -j2) and
# prints where its time goes: the wall time, the test-seconds by label (a test with two labels
# counts in both), and the slowest tests. Build first; the build is not timed.
#   bench/suite_time.sh build            the default build
#   bench/suite_time.sh build-no-osmesa  the build without OSMesa
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
shift || true
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
cd "$build"
start=$(date +%s.%N)
status=0
busy() { awk '/^cpu /{print ($2 + $3 + $4 + $7 + $8 + $9) / 100, $5 / 100}' /proc/stat; }
cpu0="$(busy)"
ctest -j2 "$@" >"$log" 2>&1 || status=$?
end=$(date +%s.%N)
cpu1="$(busy)"
grep -E "tests passed|tests failed" "$log" || true
awk -v a="$start" -v b="$end" -v n="$(nproc)" 'BEGIN {printf "wall time: %.1f s (ctest -j2 on %s cores)\n", b - a, n}'
# The machine's CPU seconds, busy and idle, over the run (/proc/stat: every process, the
# sandboxed ones too, which a parent's rusage does not count): what the suite costs, and how much
# of the two cores it left unused. This machine's speed varies by up to half from hour to hour
# (a shared host): compare runs made close together.
echo "$cpu0 $cpu1" | awk '{printf "CPU: %.1f s busy, %.1f s idle (of both cores)\n\n", $3 - $1, $4 - $2}'
sed -n '/^Label Time Summary:/,/^$/p' "$log" | sed 's/sec\*proc/test-seconds/'
echo "slowest tests:"
sed -nE 's/.*Test +#[0-9]+: ([^ ]+) \.+ *(\*\*\*)?[A-Za-z ]+ +([0-9.]+) sec$/\3 \1/p' "$log" | sort -rn | head -15 |
  awk '{printf "  %6.2f s  %s\n", $1, $2}'
sed -nE 's/.*Test +#[0-9]+: ([^ ]+) \.+ *(\*\*\*)?[A-Za-z ]+ +([0-9.]+) sec$/\3/p' "$log" |
  awk '{s += $1; n++} END {printf "sum over %d tests: %.1f test-seconds\n", n, s}'
[ $status -eq 0 ] || { echo "some tests failed (ctest exit $status): see $build/Testing/Temporary/LastTest.log"; }
exit $status
