#!/bin/sh
# Runs the Mesa-built conformance case binaries of BUILD on the softgl libraries
# in LIBDIR and keeps each case's image and log in OUT/<case>/, so that two
# trees (or two thread counts) can be compared byte for byte with `diff -r`.
# usage: tools/run_cases.sh BUILD LIBDIR OUT [REGEX]
#   e.g. tools/run_cases.sh build build/lib /tmp/after && diff -r /tmp/before /tmp/after
# The log's library path, draw time and peak memory are dropped. Environment variables (SOFTGL_THREADS, ...) pass through to the cases.
set -u
build=$1; lib=$2; out=$3; re=${4:-.}
mkdir -p "$out"
lib=$(cd "$lib" && pwd)
ls "$build"/conformance/bin/mesa/ | grep -E "$re" | \
  xargs -P 2 -I{} sh -c '
    mkdir -p "$2/$1"
    LD_LIBRARY_PATH="$3" timeout 300 "$0/conformance/bin/mesa/$1" "$2/$1" \
      >"$2/$1/stdout" 2>"$2/$1/stderr" || echo "FAIL $1 (rc $?)"
    rm -f "$2/$1/stdout"
    # the library path, the timing and the peak memory differ from run to run
    [ -f "$2/$1/log.txt" ] && sed -i "/^# library: /d; /^# draw_ms: /d; /^# maxrss_kb: /d" "$2/$1/log.txt"
    true' "$build" {} "$out" "$lib"
echo "$(ls "$out" | wc -l) cases run into $out"
