#!/usr/bin/env bash
# The Windows release's libraries: scripts/deps.sh windows [PREFIX-DIR] (see there).
exec "$(dirname "$0")/deps.sh" windows "$@"
