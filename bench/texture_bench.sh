#!/bin/sh
# Issue 4's texturing benchmark: the same binary (bench/textured_quads.c, built against
# Mesa's OSMesa) on Mesa llvmpipe (2 threads), Mesa softpipe and softgl, GL_NICEST and
# GL_FASTEST, trilinear and nearest/repeat, in one run.   bench/texture_bench.sh [build-dir] [frames]
set -e
BUILD=${1:-build}
FRAMES=${2:-5}
SRC=$(dirname "$0")
BIN=$BUILD/bench/textured_quads
mkdir -p "$BUILD/bench"
cc -O2 -o "$BIN" "$SRC/textured_quads.c" -l:libOSMesa.so.8
for filter in trilinear nearest; do
  for hint in nicest fastest; do
    printf 'llvmpipe (2 threads) %-9s %-8s ' "$filter" "$hint"
    GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=2 "$BIN" "$hint" "$FRAMES" "$filter"
    printf 'softpipe             %-9s %-8s ' "$filter" "$hint"
    GALLIUM_DRIVER=softpipe "$BIN" "$hint" "$FRAMES" "$filter"
    printf 'softgl               %-9s %-8s ' "$filter" "$hint"
    LD_LIBRARY_PATH=$BUILD/lib "$BIN" "$hint" "$FRAMES" "$filter"
  done
done
