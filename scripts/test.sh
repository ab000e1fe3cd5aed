#!/usr/bin/env bash
# One command for a fresh Debian 12 machine: install the dependencies, build, run every test.
#   scripts/test.sh [ctest options, e.g. -L unit]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${LAB_BUILD_DIR:-$root/build}"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
cd "$build"
ctest -j"$(nproc)" --output-on-failure "$@"
