#!/bin/sh
# demo_matches_offscreen.sh DEMO FRAMES WxH OUTDIR
# Runs a GLFW demo for FRAMES frames in a window, takes the window as the X
# server shows it, renders the same frames off screen through the OSMesa API,
# and requires the two images to be equal pixel for pixel (RGB: the window
# has no alpha) and not blank.
demo=$1 frames=$2 size=$3 out=$4
name=$(basename "$demo")
mkdir -p "$out"
shot="$out/$name-window.png" ref="$out/$name-offscreen.png"
"$demo" --frames "$frames" --size "$size" --screenshot "$shot" --offscreen "$ref" || exit 1
differ=$(compare -metric AE "$shot" "$ref" "$out/$name-diff.png" 2>&1 >/dev/null)
echo "$name: $differ pixels differ between window and offscreen"
[ "$differ" = "0" ] || exit 1
# Not a blank frame: the image has more than one colour.
colours=$(convert "$shot" -format "%k" info:)
echo "$name: $colours colours in the window"
[ "$colours" -gt 1 ] || exit 1
