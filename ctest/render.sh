#!/bin/sh
# render.sh OUTDIR EXE ARGS...: renders into a fresh OUTDIR (so no stale PNG can pass a test).
# --window-under-xvfb: run EXE in a real window on a private Xvfb display (skipped, exit 77,
# when xvfb-run is not installed).
out="$1"; shift
exe="$1"; shift
rm -rf "$out" && mkdir -p "$out" || exit 1
if [ "$1" = "--window-under-xvfb" ]; then
  shift
  command -v xvfb-run >/dev/null 2>&1 || { echo "xvfb-run not installed: window test skipped"; exit 77; }
  exec xvfb-run -a -s "-screen 0 1600x1200x24" "$exe" "$@"
fi
exec "$exe" "$@"
