#!/usr/bin/env bash
# The web edition, from a fresh clone (issue 48): the dependencies (scripts/deps.sh web), the
# WebAssembly build (cmake --preset web: Debian's Emscripten), and the site
#   dist/web/index.html          the chapters, their scenes with their pictures, each a link
#   dist/web/<chapter>.html      one page per chapter (common/web/chapter.html): the query is the
#                                command line (?scene=spot&set=cutoff=20&lang=ro)
#   dist/web/<chapter>.{js,wasm} the chapter's program
#   dist/web/pictures/<chapter>/<scene>.png   the reference images (the index's pictures)
# and dist/gl-course-labs-web.zip of it. Any static web server serves it
# (python3 -m http.server -d dist/web); a page opened from file:// cannot fetch its .wasm.
# The site and the zip are written whole or not at all (a temporary folder renamed over it).
#   scripts/package-web.sh [OUT-DIR]     (default dist/)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
dist="${1:-$root/dist}"
cd "$root"
start=$(date +%s)
say() { echo "package-web: $*"; }
export NODE_PATH=/usr/share/nodejs  # Debian's acorn for emcc's JS optimizer (NOTES: the web)

scripts/deps.sh web
say "building the nine chapters as WebAssembly (build-web/)"
cmake --preset web >/dev/null
cmake --build --preset web -j"$(nproc)"

CHAPTERS=(primitives transforms viewing lighting blending fog textures quadrics bezier)
mkdir -p "$dist"
stage="$(mktemp -d "$dist/.web.XXXXXX")"
trap 'rm -rf "$stage"' EXIT
site="$stage/gl-course-labs-web"  # the zip's top folder; dist/web/ once done
mkdir -p "$site/pictures"
for ch in "${CHAPTERS[@]}"; do
  cp "build-web/bin/$ch.js" "build-web/bin/$ch.wasm" "$site/"
  cp common/web/chapter.html "$site/$ch.html"
  cp -r "reference_images/$ch" "$site/pictures/$ch"
done
# The index: each chapter's scenes as its program lists them (run under Node, where the page's
# program runs too), in English and Romanian.
python3 common/web/index.py "$site" "${CHAPTERS[@]}"
cp /usr/share/doc/fonts-dejavu-core/copyright "$site/DejaVu-font-licence.txt"

python3 scripts/zipdir.py "$site" "$stage/web.zip"
rm -rf "$dist/web.old"
if [ -e "$dist/web" ]; then mv "$dist/web" "$dist/web.old"; fi
mv "$site" "$dist/web"
mv "$stage/web.zip" "$dist/gl-course-labs-web.zip"
rm -rf "$dist/web.old"
say "wrote $dist/web/ and $dist/gl-course-labs-web.zip ($(du -h "$dist/gl-course-labs-web.zip" | cut -f1), $(( $(date +%s) - start )) s)"
