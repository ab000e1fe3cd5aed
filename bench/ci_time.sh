#!/usr/bin/env bash
# CI's own time (issue 45): runs .ci/run as CI does, in a fresh clone of this checkout's HEAD (CI=true,
# no standard input), and prints the time of each phase (the "ci: PHASE: N s" lines .ci/run prints)
# and the ten slowest tests of each ctest run. The clone is removed afterwards unless --keep.
# The first run on a machine is "cold" (no ccache, no Windows libraries in the cache); run it again
# for "warm". README's table (docs/contributors.md, "CI's time") keeps the last numbers.
#   bench/ci_time.sh [--keep] [--log FILE]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
keep=0 log=""
while [ $# -gt 0 ]; do
  case "$1" in
    --keep) keep=1 ;;
    --log) log="$2"; shift ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "ci_time: unknown option '$1' (allowed: --keep, --log FILE)" >&2; exit 2 ;;
  esac
  shift
done
work="$(mktemp -d /tmp/ci-time.XXXXXX)"
[ $keep = 1 ] || trap 'rm -rf "$work"' EXIT
log="${log:-${TMPDIR:-/tmp}/ci-time-$(date +%Y%m%d-%H%M%S).log}"  # kept
git clone -q "$root" "$work/clone"
echo "ci_time: .ci/run in $work/clone ($(git -C "$root" log -1 --format='%h %s' | cut -c1-70)); log: $log"
start=$(date +%s)
rc=0
(cd "$work/clone" && CI=true bash .ci/run </dev/null) >"$log" 2>&1 || rc=$?
total=$(( $(date +%s) - start ))
echo
echo "| phase | seconds |"
echo "|---|---|"
sed -n 's/^ci: \([^:]*\): \([0-9]*\) s$/| \1 | \2 |/p' "$log"
echo "| (wall, the clone included) | $total |"
for b in build build-no-osmesa build-asan; do
  f="$work/clone/$b/Testing/Temporary/LastTest.log"
  [ -f "$f" ] || continue
  echo
  echo "$b: the ten slowest tests"
  python3 - "$f" <<'PY'
import re, sys
name, times = None, []
for line in open(sys.argv[1], errors="replace"):
    m = re.match(r'\d+/\d+ Testing: (\S+)', line)
    if m: name = m.group(1)
    m2 = re.match(r'Test time = +([\d.]+) sec', line)
    if m2 and name: times.append((float(m2.group(1)), name)); name = None
times.sort(reverse=True)
print(f"  {len(times)} tests, {sum(t for t, _ in times):.0f} test-seconds")
for t, n in times[:10]: print(f"  {t:7.1f} s  {n}")
PY
done
echo
[ $rc = 0 ] && echo "ci_time: .ci/run passed in $total s" || echo "ci_time: .ci/run FAILED (exit $rc) after $total s: see $log"
exit $rc
