#!/bin/sh
# render_list.sh EXE WORKDIR: a list with a bad line. The other lines are rendered (and equal
# their own commands' pictures), the bad line says why and which line it was, and the exit
# status is the bad line's.
exe="$1"; dir="$2"
mkdir -p "$dir" && cd "$dir" && rm -rf rl && mkdir rl || exit 1
printf '%s\n' '--scene lines --set width=3 --screenshot rl/a.png' '--scene nosuch --screenshot rl/b.png  # a bad line' '' \
  '--scene points --screenshot rl/c.png' > rl/list
"$exe" --render-list rl/list 2> rl/err
rc=$?
"$exe" --headless --scene lines --set width=3 --screenshot rl/a1.png 2>/dev/null || exit 1
fail() { echo "$1"; cat rl/err; exit 1; }
[ "$rc" -eq 2 ] || fail "exit status $rc, expected 2"
[ ! -e rl/b.png ] || fail "the bad line wrote a picture"
cmp rl/a.png rl/a1.png || fail "line 1's picture differs from its own command's"
[ -s rl/c.png ] || fail "line 4 wrote no picture"
grep -q "unknown scene 'nosuch'" rl/err || fail "no word of the bad scene"
grep -q 'render-list line 2 failed' rl/err || fail "the bad line's number is not said"
grep -q '1 of 3 render-list lines failed' rl/err || fail "no count of failed lines"
echo list-ok
