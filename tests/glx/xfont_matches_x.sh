#!/bin/sh
# xfont_matches_x.sh LIBDIR OUTDIR PROGRAM
# Runs xfont_string (text through glXUseXFont) on softgl and the same program
# with -x (the X server drawing the text itself), takes both windows and
# requires them to be equal pixel for pixel.
dir=$(dirname "$0")
libdir=$1 out=$2 program=$3
mkdir -p "$out"
"$dir/legacy_program_runs.sh" "$libdir" xfont "$out/xfont.gl.png" 3 "$program" || exit 1
"$dir/legacy_program_runs.sh" "$libdir" xfont "$out/xfont.x.png" 3 "$program" -x || exit 1
python3 "$dir/images_match.py" --exact "$out/xfont.gl.png" "$out/xfont.x.png" "$out/xfont.diff.png"
