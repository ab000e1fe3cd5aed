#!/bin/sh
# po/extract.sh OUT.pot: extracts every string the suite shows through its catalogue (issue 32)
# from the sources, as xgettext does: tr("..."), plural("{} file", "{} files", n) (an ngettext),
# LAB_TEXT("...") (marked where written, translated
# where shown), LAB_SCENE's description (4th argument), LAB_MAIN's chapter title and the
# questions of LAB_EXERCISE / LAB_EXAMPLE (2nd), and the help of every scene parameter (the last
# argument of ParamList's add, hex, choice, color, vec3 and text), and the comments of the C code
# an export writes (po/code_comments.py); none is a printf format (a
# "%" is only a percent sign: no-c-format). Run it to
# refresh po/gl-course-labs.pot (sh po/extract.sh po/gl-course-labs.pot; then python3
# po/refresh.py, which adds the new messages to po/ro.po, empty); ctest's i18n.pot_current fails when the committed .pot is not what this extracts.
set -eu
out="$1"
here="$(cd "$(dirname "$0")/.." && pwd)"
cd "$here"
files="$(find common labs tools -name '*.cpp' -o -name '*.hpp' | LC_ALL=C sort)"
# shellcheck disable=SC2086
xgettext --language=C++ --from-code=UTF-8 -k --keyword=tr --keyword=plural:1,2 --keyword=LAB_TEXT --keyword=LAB_SCENE:4 \
  --keyword=LAB_MAIN:1 --keyword=LAB_EXERCISE:2 --keyword=LAB_EXAMPLE:2 --keyword=add:3,3t --keyword=add:5,5t --keyword=hex:5,5t --keyword=choice:4,4t --keyword=color:3,3t --keyword=vec3:5,5t --keyword=text:3,3t --flag=tr:1:no-c-format --flag=plural:1:no-c-format --flag=plural:2:no-c-format --flag=LAB_TEXT:1:no-c-format --add-location=file --sort-by-file --package-name=gl-course-labs \
  --msgid-bugs-address=https://github.com/gl-course-labs --omit-header -o "$out.tmp" $files
# The comments of the C code exports write (a procedure's definition, C text in C++ strings).
python3 po/code_comments.py "$out.tmp" $(find common labs -name '*.cpp' -o -name '*.hpp' | LC_ALL=C sort)
mv "$out.tmp" "$out"
