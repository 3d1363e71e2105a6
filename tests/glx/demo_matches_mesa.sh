#!/bin/sh
# demo_matches_mesa.sh DEMO DEMO_MESA FRAMES WxH OUTDIR
# Runs a GLFW demo on softgl and its twin built against Mesa on Mesa, each for
# FRAMES frames in a window, and requires the two windows to agree under the
# conformance image rule (images_match.py).
demo=$1 twin=$2 frames=$3 size=$4 out=$5
dir=$(dirname "$0")
name=$(basename "$demo")
mkdir -p "$out"
"$demo" --frames "$frames" --size "$size" --screenshot "$out/$name.on-softgl.png" || exit 1
"$twin" --frames "$frames" --size "$size" --screenshot "$out/$name.on-mesa.png" || exit 1
python3 "$dir/images_match.py" "$out/$name.on-softgl.png" "$out/$name.on-mesa.png" "$out/$name.diff.png"
