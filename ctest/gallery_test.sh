#!/bin/sh
# gallery_test.sh SOURCE_DIR BUILD_DIR OUT_DIR [PICTURES]: builds the gallery as a student would
# (scripts/gallery.sh; with PICTURES, 'DIR/{chapter}', from the chapters' renders that the suite
# made already, instead of rendering every scene a second time), checks that every scene has its
# picture, then opens the page in headless
# Chromium: no console error (the page logs any image that fails to load), every image loaded
# (the page logs how many), and a screenshot kept to look at.
src="$1"; build="$2"; out="$3"; pictures="${4:-}"
rm -rf "$out"
if [ -n "$pictures" ]; then
  python3 "$src/scripts/gallery.py" "$build" "$out" --pictures "$pictures" || { echo "gallery.py failed"; exit 1; }
else
  "$src/scripts/gallery.sh" "$build" "$out" || { echo "gallery.sh failed"; exit 1; }
fi
page="$out/gallery.html"
[ -f "$page" ] || { echo "no $page"; exit 1; }
scenes=0
for exe in primitives transforms viewing lighting blending fog textures quadrics bezier; do
  [ -x "$build/bin/$exe" ] || continue
  n=$("$build/bin/$exe" --list-scenes | wc -l)
  scenes=$((scenes + n))
done
pngs=$(find "$out" -name '*.png' | wc -l)
cards=$(grep -o 'class="card"' "$page" | wc -l)
[ "$pngs" -eq "$scenes" ] && [ "$cards" -eq "$scenes" ] || { echo "scenes $scenes, pictures $pngs, cards $cards"; exit 1; }
echo "gallery: $scenes scenes, $pngs pictures, $cards cards"
browser="$(command -v chromium || command -v chromium-browser)"
[ -n "$browser" ] || { echo "chromium not installed: browser part skipped"; exit 77; }
# One Chromium run: the screenshot, no console error, and the page's own count of loaded images
# (its load handler logs "gallery: N images loaded" only when every image decoded).
"$src/ctest/grading/test_report_browser.sh" "$page" "$out/gallery-page.png" "gallery: $scenes images loaded" || exit 1
echo "every image loaded; screenshot: $out/gallery-page.png"
