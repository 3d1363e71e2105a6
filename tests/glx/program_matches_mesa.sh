#!/bin/sh
# program_matches_mesa.sh LIBDIR WINDOW_NAME OUTDIR MIN_COLOURS OURS MESA [args...]
# Runs the GLX program OURS on softgl (LD_LIBRARY_PATH=LIBDIR) and the program
# MESA on the system's Mesa, each with args, takes the window each time
# (legacy_program_runs.sh), and requires the two images to agree under the
# conformance image rule (images_match.py). OURS and MESA are the same
# binary (built against Mesa) to test an unmodified program, or its twin
# built against softgl's headers and libraries.
dir=$(dirname "$0")
libdir=$1 title=$2 out=$3 mincolours=$4 ours=$5 mesa=$6
shift 6
mkdir -p "$out"
name=$(basename "$ours")
"$dir/legacy_program_runs.sh" "$libdir" "$title" "$out/$name.on-softgl.png" "$mincolours" "$ours" "$@" ||
  exit 1
"$dir/legacy_program_runs.sh" mesa "$title" "$out/$name.on-mesa.png" "$mincolours" "$mesa" "$@" || exit 1
python3 "$dir/images_match.py" "$out/$name.on-softgl.png" "$out/$name.on-mesa.png" "$out/$name.diff.png"
