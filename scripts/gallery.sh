#!/bin/sh
# gallery.sh [BUILD_DIR] [OUT_DIR]: every scene of every chapter rendered headless into one
# self-contained gallery: OUT_DIR/gallery.html with the pictures beside it (default build/ and
# build/gallery). Also `cmake --build build --target gallery`.
set -eu
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
out="${2:-$build/gallery}"
exec python3 "$here/scripts/gallery.py" "$build" "$out"
