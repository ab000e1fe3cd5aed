#!/bin/sh
# The compiler launcher of every build (CMakeLists.txt, LAB_CCACHE): ccache with the checkout as its
# base folder, so that the same source compiled in another clone, or in another build folder of this
# one (build/, build-no-osmesa/), is one cache entry. hash_dir off: RelWithDebInfo's -g would
# otherwise put the build folder into every key (the debug info then names the first clone's
# folder, which no test reads). The cache is ccache's own (~/.cache/ccache, or $CCACHE_DIR).
CCACHE_BASEDIR="$(cd "$(dirname "$0")/.." && pwd)"
CCACHE_NOHASHDIR=1
export CCACHE_BASEDIR CCACHE_NOHASHDIR
exec ccache "$@"
