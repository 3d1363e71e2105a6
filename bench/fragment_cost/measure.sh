#!/bin/sh
# Callgrind instructions per pixel of the fragment stages (see fragment_cost.c).
#   bench/fragment_cost/measure.sh BUILD_DIR
# Builds fragment_cost against BUILD_DIR/lib's libOSMesa.so.8 and prints, per mode,
# (Ir(4 layers) - Ir(0 layers)) / (4 * 256 * 256).
set -eu
build=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
out=$(mktemp -d)
cc -O2 -I"$src/include" -o "$out/fragment_cost" "$here/fragment_cost.c" -L"$build/lib" -l:libOSMesa.so.8
ir() {
  LD_LIBRARY_PATH="$build/lib" valgrind --tool=callgrind --callgrind-out-file="$out/cg.$1.$2" \
    "$out/fragment_cost" "$1" "$2" >/dev/null 2>"$out/log.$1.$2"
  sed -n 's/^summary: //p' "$out/cg.$1.$2"
}
for mode in plain disabled blendfog fognicest fogfastest smoothnicest smoothfastest; do
  base=$(ir "$mode" 0)
  full=$(ir "$mode" 4)
  awk -v m="$mode" -v b="$base" -v f="$full" \
    'BEGIN { printf "%s: %.1f instructions/pixel (%d at 0 layers, %d at 4)\n", m, (f - b) / (4 * 256 * 256), b, f }'
done
rm -rf "$out"
