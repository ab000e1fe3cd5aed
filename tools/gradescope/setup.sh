#!/usr/bin/env bash
# Gradescope's setup step for a labgrade assignment (made by `labgrade gradescope-bundle`):
# installs the suite's Debian packages and builds labgrade and the assignment's chapters into
# $AUTOGRADER_ROOT/build. Gradescope runs it once, as root, in /autograder/source.
# LAB_PREBUILT_BIN=DIR uses already built programs instead (the suite's own test of the bundle).
set -euo pipefail
root="${AUTOGRADER_ROOT:-/autograder}"
here="$(cd "$(dirname "$0")" && pwd)"
if [ -n "${LAB_PREBUILT_BIN:-}" ]; then
  mkdir -p "$root/build"
  ln -sfn "$LAB_PREBUILT_BIN" "$root/build/bin"
  echo "setup: using the programs in $LAB_PREBUILT_BIN"
  exit 0
fi
"$here/suite/scripts/install-deps.sh"
cmake -S "$here/suite" -B "$root/build" -DLAB_BUILD_TESTS=OFF -DLAB_BUILD_BENCHMARKS=OFF
cmake --build "$root/build" -j"$(nproc)" --target labgrade $(cat "$here/chapters.txt")
echo "setup: built labgrade and $(tr '\n' ' ' < "$here/chapters.txt")into $root/build/bin"
