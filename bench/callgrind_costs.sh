#!/bin/sh
# Deterministic costs of a softgl build, in instructions (callgrind, one thread):
#   bench/callgrind_costs.sh BUILD [SCENES_PROGRAM]
# The scenes program (bench/scenes.cpp, default BUILD/bin/softgl-bench-scenes) counts only
# its timed frames (callgrind --instr-atstart=no; set-up and the warm-up frame are left out),
# and each figure is the difference of two runs divided by what differs between them, so that
# the clear, glFinish and other costs per frame cancel:
#   fill:   Ir(fill100 with 6 layers) - Ir(2 layers), per pixel per layer (640x480)
#   gears:  Ir(gears_lists, 5 frames) - Ir(1 frame), per frame (640x480); the same in
#           immediate mode
#   tri:    Ir(tris100k with 20,000 triangles) - Ir(10,000), per small lit triangle (about 9
#           pixels; its three vertices included); the same for tris1m's (about 1 pixel)
#   vertex: the same triangles all culled (GL_FRONT_AND_BACK), per vertex: transform, lighting,
#           assembly and culling, no rasterization
#   trilinear: Ir(trilinear with 3 quads) - Ir(1 quad), per fragment (each quad covers the
#           same pixels: the program's covered= count)
set -eu
build=$(cd "$1" && pwd)
bin=${2:-$build/bin/softgl-bench-scenes}
[ -x "$bin" ] || { echo "$bin: not built (cmake --build BUILD --target softgl-bench-scenes)" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# ir NAME ARGS...: instructions counted in the scenes program's timed frames.
ir() {
  name=$1
  shift
  SOFTGL_THREADS=1 LD_LIBRARY_PATH="$build/lib" valgrind --tool=callgrind --instr-atstart=no \
    --callgrind-out-file="$out/$name.cg" "$bin" --min-time 0 --warmup 1 "$@" \
    >"$out/$name.out" 2>"$out/$name.log" || { cat "$out/$name.log" >&2; exit 1; }
  grep -q 'renderer="softgl' "$out/$name.out" || { cat "$out/$name.out" >&2; exit 1; }
  sed -n 's/^totals: //p' "$out/$name.cg"
}
per() {  # per LABEL A B DIVISOR UNIT
  awk -v l="$1" -v a="$2" -v b="$3" -v d="$4" -v u="$5" \
    'BEGIN { printf "%-24s %10.1f instructions %s  (%d - %d over %d)\n", l, (a - b) / d, u, a, b, d }'
}

px=$((640 * 480))
a=$(ir fill6 --frames 1 --count 6 fill100)
b=$(ir fill2 --frames 1 --count 2 fill100)
per "fill100 (bilinear blend)" "$a" "$b" $((4 * px)) "per pixel per layer"

a=$(ir tri3 --frames 1 --count 3 trilinear)
b=$(ir tri1 --frames 1 --count 1 trilinear)
frags=$(sed -n 's/.* covered=\([0-9]*\) .*/\1/p' "$out/tri1.out")
per "trilinear" "$a" "$b" $((2 * frags)) "per fragment"

a=$(ir gl5 --frames 5 gears_lists)
b=$(ir gl1 --frames 1 gears_lists)
per "gears_lists" "$a" "$b" 4 "per frame"

a=$(ir gi5 --frames 5 gears_immediate)
b=$(ir gi1 --frames 1 gears_immediate)
per "gears_immediate" "$a" "$b" 4 "per frame"

a=$(ir t20 --frames 1 --count 20000 tris100k)
b=$(ir t10 --frames 1 --count 10000 tris100k)
per "tris100k" "$a" "$b" 10000 "per triangle"

a=$(ir s20 --frames 1 --count 20000 tris1m)
b=$(ir s10 --frames 1 --count 10000 tris1m)
per "tris1m (about 1 pixel)" "$a" "$b" 10000 "per triangle"

a=$(ir c20 --frames 1 --count 20000 --cull tris100k)
b=$(ir c10 --frames 1 --count 10000 --cull tris100k)
per "tris100k culled" "$a" "$b" 30000 "per vertex"
