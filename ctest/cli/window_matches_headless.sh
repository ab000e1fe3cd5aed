#!/bin/sh
# window_matches_headless.sh EXE LABGRADE OUT -- ARGS...: the chapter in a real window under
# Xvfb (--backend window ARGS, which end in --frames N) and offscreen (--headless ARGS) must save
# the same pixels. Skips (77) where xvfb-run is missing.
exe="$1"; labgrade="$2"; out="$3"; shift 4
command -v xvfb-run >/dev/null || { echo "xvfb-run is not installed: skipped"; exit 77; }
rm -f "$out-window.png" "$out-headless.png" && mkdir -p "$(dirname "$out")" || exit 1
xvfb-run -a -s '-screen 0 1600x1200x24' "$exe" --backend window "$@" --screenshot "$out-window.png" || exit 1
"$exe" --headless "$@" --screenshot "$out-headless.png" || exit 1
"$labgrade" identical "$out-headless.png" "$out-window.png"
