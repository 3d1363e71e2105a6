#!/bin/sh
# Runs the unit tests and the Mesa-built conformance case binaries on a sanitizer build of
# softgl: ASan/UBSan (leaks included) or ThreadSanitizer, which the build's SOFTGL_SANITIZE says.
# usage: tools/sanitize_cases.sh NORMAL_BUILD SANITIZER_BUILD REGEX [THREADS]
#   SANITIZER_BUILD is configured with -DSOFTGL_SANITIZE=address,undefined (or =thread) and
#   built with the OSMesa and softgl_unit_tests targets; the cases are the Mesa-built binaries
#   of NORMAL_BUILD (the real ABI), run with the sanitizer runtime preloaded so that the
#   instrumented libsoftgl.so.0 can load. THREADS sets SOFTGL_THREADS (default 4 under TSan,
#   so that the tile workers run; unset otherwise). REGEX '-' skips the cases.
normal=$1; san=$2; re=$3
kind=$(sed -n 's/^SOFTGL_SANITIZE:STRING=//p' "$san/CMakeCache.txt")
case "$kind" in
  *thread*) rt=$(gcc -print-file-name=libtsan.so); threads=${4:-4}
            report="ThreadSanitizer"
            export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" ;;
  *address*) rt=$(gcc -print-file-name=libasan.so); threads=${4:-}
             report="runtime error\|AddressSanitizer\|LeakSanitizer"
             export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ASAN_OPTIONS=detect_leaks=1 ;;
  *) echo "$san is not a sanitizer build (SOFTGL_SANITIZE='$kind')"; exit 2 ;;
esac
[ -n "$threads" ] && export SOFTGL_THREADS="$threads"
out=$(mktemp -d)
bad=0
if [ -x "$san/bin/softgl_unit_tests" ]; then
  if "$san/bin/softgl_unit_tests" >"$out/unit.log" 2>&1 && ! grep -q "$report" "$out/unit.log"; then
    echo "unit tests on the $kind build: $(grep -o '[0-9]* tests* ran' "$out/unit.log" | head -1), clean"
  else
    echo "FAIL unit tests on the $kind build:"; grep -m5 "$report\|FAILED" "$out/unit.log"
    bad=$((bad+1))
  fi
fi
n=0
[ "$re" = "-" ] && { echo "cases skipped"; exit $((bad > 0)); }
for bin in "$normal"/conformance/bin/mesa/*; do
  name=$(basename "$bin")
  echo "$name" | grep -Eq "$re" || continue
  n=$((n+1))
  mkdir -p "$out/$name"
  if ! LD_PRELOAD="$rt" LD_LIBRARY_PATH="$san/lib" timeout 300 "$bin" "$out/$name" \
       >"$out/$name/stdout" 2>"$out/$name/stderr"; then
    echo "FAIL $name (rc $?)"; head -5 "$out/$name/stderr"; bad=$((bad+1))
  elif grep -q "$report" "$out/$name/stderr"; then
    echo "FAIL $name (report)"; grep -m3 "$report" "$out/$name/stderr"; bad=$((bad+1))
  fi
done
echo "$n cases on the $kind build (SOFTGL_THREADS=${SOFTGL_THREADS:-default}), $bad failures or reports; logs in $out"
[ "$bad" -eq 0 ]
