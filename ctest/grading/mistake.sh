#!/bin/sh
# mistake.sh LABGRADE REF RENDERED WHAT: RENDERED is a scene drawn with a deliberate GL-level
# mistake (a scene parameter; grading.mistakes_render.<chapter> renders them all); passes only
# when the comparator fails it against REF.
grade="$1"; ref="$2"; png="$3"; what="$4"
[ -f "$png" ] || { echo "$what: not rendered ($png; see grading.mistakes_render)"; exit 1; }
diff="${png%.png}.diff.png"
verdict="$("$grade" compare "$ref" "$png" --diff "$diff")"
rc=$?
echo "$what: $verdict"
if [ $rc -eq 1 ]; then echo "caught"; exit 0; fi
echo "MISSED: the comparator did not fail this mistake (diff: $diff)"
exit 1
