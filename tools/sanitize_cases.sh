#!/bin/sh
# Runs the Mesa-built conformance case binaries on the ASan/UBSan build of softgl.
# usage: tools/sanitize_cases.sh NORMAL_BUILD ASAN_BUILD REGEX
# ASAN_BUILD is configured with -DSOFTGL_SANITIZE=address,undefined and built with the
# OSMesa target; the cases are the Mesa-built binaries of NORMAL_BUILD (the real ABI), run
# with the ASan runtime preloaded so that the instrumented libsoftgl.so.0 can load.
normal=$1; asan=$2; re=$3
rt=$(gcc -print-file-name=libasan.so)
out=$(mktemp -d)
n=0; bad=0
for bin in "$normal"/conformance/bin/mesa/*; do
  name=$(basename "$bin")
  echo "$name" | grep -Eq "$re" || continue
  n=$((n+1))
  mkdir -p "$out/$name"
  if ! UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ASAN_OPTIONS=detect_leaks=1 \
       LD_PRELOAD="$rt" LD_LIBRARY_PATH="$asan/lib" timeout 120 "$bin" "$out/$name" \
       >"$out/$name/stdout" 2>"$out/$name/stderr"; then
    echo "FAIL $name (rc $?)"; head -5 "$out/$name/stderr"; bad=$((bad+1))
  elif grep -q "runtime error\|AddressSanitizer\|LeakSanitizer" "$out/$name/stderr"; then
    echo "FAIL $name (report)"; grep -m3 "runtime error\|Sanitizer" "$out/$name/stderr"; bad=$((bad+1))
  fi
done
echo "$n cases on the sanitizer build, $bad with a failure or report"
