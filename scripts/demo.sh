#!/usr/bin/env bash
# One command for a fresh Debian 12 machine: install the dependencies, build, and show a chapter.
#   scripts/demo.sh [CHAPTER] [extra options for the chapter]
# With a display: a window (Left/Right walk through the scenes, Tab the panel, F12 a screenshot).
# Without one: every scene is rendered headless, and the PNGs' folder is printed.
set -euo pipefail
# It builds the one chapter asked for (no tests, no benchmarks) in build-demo/: a few minutes the
# first time, seconds after that (README, "Quick start").
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${LAB_DEMO_BUILD_DIR:-$root/build-demo}"
chapter="${1:-primitives}"
shift || true
if [ ! -f "$root/labs/$chapter/CMakeLists.txt" ]; then
  echo "demo: no chapter '$chapter' (allowed: $(cd "$root/labs" && ls -d */ | tr -d / | tr '\n' ' '))" >&2
  exit 2
fi
"$root/scripts/install-deps.sh" --run   # what a chapter needs: no test tools (install-deps.sh)
t0=$(date +%s)
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLAB_BUILD_TESTS=OFF -DLAB_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target "$chapter"
echo "demo: $chapter built in $(( $(date +%s) - t0 )) s ($build/bin/$chapter)"
exe="$build/bin/$chapter"
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec "$exe" "$@"
fi
out="$root/screenshots/$chapter"
"$exe" --headless --scene all --screenshot "$out/" "$@"
echo "demo: no display, so every scene of '$chapter' was rendered headless into $out/"
