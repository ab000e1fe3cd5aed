#!/usr/bin/env bash
# The sanitizer run (CMakePresets.json, preset "asan"): builds the suite with AddressSanitizer +
# UndefinedBehaviorSanitizer in build-asan/ and runs the unit, cli, grading, exercises and fuzz
# (corpus replay) labels under it. Any report fails its test. .ci/run runs it after the suite.
#   scripts/sanitize.sh [ctest options]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
cmake --preset asan >/dev/null
cmake --build --preset asan -j"$(nproc)"
ctest --preset asan --output-on-failure "$@"
