#!/usr/bin/env bash
# Configures and builds the whole suite (tests included) into build/ (or $LAB_BUILD_DIR). Used by test.sh.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${LAB_BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" -j"$(nproc)"
