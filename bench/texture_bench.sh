#!/bin/sh
# Issue 4's texturing benchmark: the same binary (bench/textured_quads.c, built against
# Mesa's OSMesa) on Mesa llvmpipe (2 threads), Mesa softpipe and softgl, GL_NICEST and
# GL_FASTEST, in one run.   bench/texture_bench.sh [build-dir] [frames]
set -e
BUILD=${1:-build}
FRAMES=${2:-5}
SRC=$(dirname "$0")
BIN=$BUILD/bench/textured_quads
mkdir -p "$BUILD/bench"
cc -O2 -o "$BIN" "$SRC/textured_quads.c" -l:libOSMesa.so.8
for hint in nicest fastest; do
  printf 'llvmpipe (2 threads) %-8s ' "$hint"
  GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=2 "$BIN" "$hint" "$FRAMES"
  printf 'softpipe             %-8s ' "$hint"
  GALLIUM_DRIVER=softpipe "$BIN" "$hint" "$FRAMES"
  printf 'softgl               %-8s ' "$hint"
  LD_LIBRARY_PATH=$BUILD/lib "$BIN" "$hint" "$FRAMES"
done
