#!/bin/sh
# test_report_browser.sh REPORT.html OUT.png [EXPECTED]: opens the grading report in headless
# Chromium, saves a screenshot to look at, and fails on any console message or a failed page load;
# with EXPECTED, the page must log exactly that console message (and only it).
report="$1"; shot="$2"; expected="${3:-}"
browser="$(command -v chromium || command -v chromium-browser)"
[ -n "$browser" ] || { echo "chromium not installed: browser test skipped"; exit 77; }
[ -f "$report" ] || { echo "no report at $report"; exit 1; }
profile="$(mktemp -d)"
log="$profile/log.txt"
rm -f "$shot"
timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$profile/profile" --enable-logging=stderr --v=0 --window-size=1280,1800 \
  --screenshot="$shot" "file://$report" 2>"$log"
rc=$?
status=0
[ $rc -eq 0 ] || { echo "chromium exited with $rc"; status=1; }
if [ -n "$expected" ]; then
  grep -F "CONSOLE" "$log" | grep -qF "\"$expected\"" || { echo "the page did not log '$expected'"; status=1; }
fi
if grep -E "CONSOLE|Uncaught|Failed to load resource|net::ERR" "$log" | { [ -n "$expected" ] && grep -vF "\"$expected\"" || cat; } | grep .; then
  echo "console errors (above)"; status=1
fi
size=$(wc -c < "$shot" 2>/dev/null || echo 0)
[ "$size" -gt 20000 ] || { echo "screenshot missing or blank ($size bytes)"; status=1; }
rm -rf "$profile"
[ $status -eq 0 ] && echo "report rendered without console errors; screenshot: $shot"
exit $status
