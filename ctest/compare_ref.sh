#!/bin/sh
# compare_ref.sh LABGRADE REFERENCE ACTUAL DIFF: the comparator's verdict, with the paths of
# the actual and diff images on failure, and the command that creates a missing reference.
grade="$1"; ref="$2"; actual="$3"; diff="$4"
if [ ! -f "$ref" ]; then
  echo "no reference image $ref"
  echo "create it on purpose (after checking the scene): cmake --build <build> --target update-references"
  exit 1
fi
[ -d "${diff%/*}" ] || mkdir -p "${diff%/*}"  # no dirname / mkdir processes when it exists (most tests)
"$grade" compare "$ref" "$actual" --diff "$diff"
rc=$?
if [ $rc -ne 0 ]; then
  echo "reference: $ref"
  echo "actual:    $actual"
  [ -f "$diff" ] && echo "diff:      $diff  (reference | actual | difference)"
fi
exit $rc
