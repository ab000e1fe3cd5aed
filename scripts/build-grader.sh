#!/usr/bin/env bash
# The instructor's one command on a fresh Debian 12 machine (issue 46): installs what grading needs
# (install-deps.sh --grade: no test tools, no browser) and builds labgrade and the nine chapters,
# nothing else (no tests, no benchmarks), into build/ (or $LAB_BUILD_DIR).
#   scripts/build-grader.sh
# Then build/bin/labgrade is the grader (docs/instructors.md). A build/ already configured (with
# tests, by a contributor) keeps its settings: only these targets are built in it.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${LAB_BUILD_DIR:-$root/build}"
"$root/scripts/install-deps.sh" --grade
t0=$(date +%s)
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLAB_BUILD_TESTS=OFF -DLAB_BUILD_BENCHMARKS=OFF >/dev/null
fi
chapters=$(cd "$root/labs" && for d in */; do [ -f "$d/CMakeLists.txt" ] && printf '%s ' "${d%/}"; done)
# shellcheck disable=SC2086  # the chapters' names are words
cmake --build "$build" -j"$(nproc)" --target labgrade $chapters
echo "build-grader: labgrade and the chapters built in $(( $(date +%s) - t0 )) s: $build/bin/labgrade"
