#!/usr/bin/env bash
# One command for a fresh Debian 12 machine: install the dependencies, build, and show a chapter.
#   scripts/demo.sh [CHAPTER] [extra options for the chapter]
# With a display: a window (Left/Right walk through the scenes, Tab the panel, F12 a screenshot).
# Without one: every scene is rendered headless, and the PNGs' folder is printed.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${LAB_BUILD_DIR:-$root/build}"
chapter="${1:-primitives}"
shift || true
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
exe="$build/bin/$chapter"
[ -x "$exe" ] || { echo "demo: no chapter '$chapter' (built: $(ls "$build/bin" | tr '\n' ' '))" >&2; exit 2; }
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec "$exe" "$@"
fi
out="$root/screenshots/$chapter"
"$exe" --headless --scene all --screenshot "$out/" "$@"
echo "demo: no display, so every scene of '$chapter' was rendered headless into $out/"
