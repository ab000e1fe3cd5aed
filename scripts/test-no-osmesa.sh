#!/usr/bin/env bash
# The suite built without OSMesa (CMakePresets.json, preset "no-osmesa": -DLAB_WITH_OSMESA=OFF),
# as on Mesa 25.1 and later: EGL is the headless backend and the legacy twins draw in an EGL
# compatibility context. Builds into build-no-osmesa/ (one file compiled: ccache has the rest from
# build/) and runs there the tests whose outcome depends on the headless backend (the preset's
# labels; docs/contributors.md, "Without OSMesa"). .ci/run runs it.
#   scripts/test-no-osmesa.sh [ctest options]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
cmake --preset no-osmesa >/dev/null
cmake --build --preset no-osmesa -j"$(nproc)"
ctest --preset no-osmesa "$@"
