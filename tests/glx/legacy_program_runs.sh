#!/bin/sh
# legacy_program_runs.sh LIBDIR WINDOW_NAME OUT.png MIN_COLOURS program [args...]
# Runs an unmodified GLX program (glxgears, a freeglut program) with
# LD_LIBRARY_PATH=LIBDIR, checks that the process mapped softgl's library
# (not Mesa's), waits for its window, takes it with xwd, and requires at
# least MIN_COLOURS colours in it (a drawn scene, not an empty window).
# LIBDIR "mesa": the system's libGL instead (the reference run); then the
# process must not have mapped softgl.
libdir=$1 title=$2 out=$3 mincolours=$4
shift 4
log=$(mktemp)
if [ "$libdir" = mesa ]; then
  "$@" >"$log" 2>&1 &
else
  LD_LIBRARY_PATH="$libdir" "$@" >"$log" 2>&1 &
fi
pid=$!
fail() { echo "$*" >&2; cat "$log" >&2; kill $pid 2>/dev/null; rm -f "$log"; exit 1; }
i=0
until xwininfo -name "$title" >/dev/null 2>&1; do
  i=$((i + 1))
  [ $i -gt 100 ] && fail "no window named '$title' after 10 s"
  kill -0 $pid 2>/dev/null || fail "the program exited"
  sleep 0.1
done
# Programs with -frames print "ready" once the frame is final; others run on.
i=0
while ! grep -q '^ready' "$log" && [ $i -lt 30 ]; do i=$((i + 1)); sleep 0.1; done
if [ "$libdir" = mesa ]; then
  grep -q "libsoftgl.so.0" /proc/$pid/maps && fail "$1 loaded libsoftgl.so.0 on the Mesa run"
else
  grep -q "libsoftgl.so.0" /proc/$pid/maps || fail "$1 did not load libsoftgl.so.0"
  grep -q "/usr/lib/.*libGLX_mesa\|/usr/lib/.*dri/" /proc/$pid/maps && fail "Mesa's GL was loaded too"
fi
xwd -name "$title" -silent | convert xwd:- "$out" || fail "xwd of '$title' failed"
kill $pid 2>/dev/null
wait $pid 2>/dev/null
colours=$(convert "$out" -format "%k" info:)
echo "$title: $colours colours in the window ($out)"
sed -n '1,5p' "$log"
rm -f "$log"
[ "$colours" -ge "$mincolours" ] || { echo "too few colours" >&2; exit 1; }
