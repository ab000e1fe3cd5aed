#!/bin/sh
# if_rendered.sh FILE CMD...: runs CMD when FILE exists; exit 77 (skipped) when the render that
# makes FILE was itself skipped (no Xvfb).
[ -f "$1" ] || { echo "$1 was not rendered (window test skipped)"; exit 77; }
shift
exec "$@"
