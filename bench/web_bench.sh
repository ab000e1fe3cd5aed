#!/usr/bin/env bash
# The web edition's speed (README, "The web edition"): serves dist/web/ (scripts/package-web.sh)
# from 127.0.0.1 and runs bench/web_bench.js in headless Chromium.
#   bench/web_bench.sh [SITE-DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
site="${1:-$root/dist/web}"
[ -e "$site/index.html" ] || { echo "web_bench: no site at $site: run scripts/package-web.sh" >&2; exit 2; }
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
python3 -m http.server "$port" --bind 127.0.0.1 --directory "$site" >/dev/null 2>&1 &
server=$!
trap 'kill $server' EXIT
sleep 0.5
node --experimental-websocket "$root/bench/web_bench.js" "http://127.0.0.1:$port/"
echo "sizes: $(cd "$site" && for f in *.wasm; do printf '%s %s MB; ' "${f%.wasm}" "$(python3 -c "print(round($(stat -c %s "$f") / 1e6, 1))")"; done)"
