#!/bin/sh
# render_reversed.sh OUTDIR EXE ARGS...: renders every scene into a fresh OUTDIR in one process,
# as `--scene all` does but in the reverse order (a --render-list). Each picture must be
# byte-identical to the forward render's: a scene's picture depends on nothing but the scene (no
# GL state left behind by the scene before it, no uninitialised memory, no timing).
out="$1"; shift
exe="$1"; shift
rm -rf "$out" && mkdir -p "$out" || exit 1
"$exe" --list-scenes > "$out/scenes.txt" || exit 1
cut -d' ' -f1 "$out/scenes.txt" | tac | while read -r s; do
  echo "$* --scene $s --screenshot $out/$s.png"
done > "$out/reversed.list"
exec "$exe" --render-list "$out/reversed.list"
