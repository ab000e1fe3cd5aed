#!/bin/sh
# expect.sh CODE WORKDIR [MESSAGE] -- CMD...: bad input must give exit status CODE, exactly one
# line on stderr that says "error" ("eroare" in Romanian) (and contains MESSAGE, a fixed string, when given), and leave
# WORKDIR without any new file (no half-written PNG).
code="$1"; dir="$2"; shift 2
want=""
if [ "$1" != "--" ]; then want="$1"; shift; fi
shift
rm -rf "$dir" && mkdir -p "$dir" || exit 1
cd "$dir" || exit 1
"$@" >stdout.txt 2>stderr.txt
rc=$?
fail=0
[ "$rc" -eq "$code" ] || { echo "exit status $rc, expected $code"; fail=1; }
lines=$(wc -l < stderr.txt)
[ "$lines" -eq 1 ] || { echo "stderr has $lines lines, expected 1:"; cat stderr.txt; fail=1; }
grep -qE "error|eroare" stderr.txt || { echo "stderr does not say error (or eroare, under --lang ro):"; cat stderr.txt; fail=1; }
[ -z "$want" ] || grep -qF -- "$want" stderr.txt || { echo "stderr does not say: $want"; cat stderr.txt; fail=1; }
extra=$(find . -type f ! -name stdout.txt ! -name stderr.txt | head -5)
[ -z "$extra" ] || { echo "files left behind: $extra"; fail=1; }
[ $fail -eq 0 ] && printf "ok: exit %s: %s\n" "$rc" "$(cat stderr.txt)"  # printf: dash's echo would expand \n
exit $fail
