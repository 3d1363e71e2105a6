#!/bin/sh
# Runs a command with DISPLAY set to a private Xvfb server (24-bit, MIT-SHM
# and GLX as Debian's Xvfb has them), started on a free display number and
# stopped afterwards. Exit status: the command's.
#   with_xvfb.sh [--size WxH] command [args...]
size=1024x768
if [ "$1" = "--size" ]; then size=$2; shift 2; fi
command -v Xvfb >/dev/null || { echo "with_xvfb.sh: Xvfb not installed (package xvfb)" >&2; exit 1; }
n=$(( ($$ % 400) + 100 ))
tries=0
while [ -e "/tmp/.X$n-lock" ] || [ -e "/tmp/.X11-unix/X$n" ]; do
  n=$((n + 1)); tries=$((tries + 1))
  [ $tries -gt 200 ] && { echo "with_xvfb.sh: no free display" >&2; exit 1; }
done
log=$(mktemp)
Xvfb ":$n" -screen 0 "${size}x24" -nolisten tcp -noreset >"$log" 2>&1 &
xvfb=$!
# Wait until the server answers (at most 10 s).
i=0
until DISPLAY=":$n" xdpyinfo >/dev/null 2>&1; do
  i=$((i + 1))
  if [ $i -gt 100 ] || ! kill -0 $xvfb 2>/dev/null; then
    echo "with_xvfb.sh: Xvfb :$n did not start:" >&2; cat "$log" >&2
    kill $xvfb 2>/dev/null; rm -f "$log"; exit 1
  fi
  sleep 0.1
done
DISPLAY=":$n" "$@"
status=$?
kill $xvfb 2>/dev/null
wait $xvfb 2>/dev/null
rm -f "$log"
exit $status
