#!/usr/bin/env python3
"""Runs the benchmark scenes (bench/scenes.cpp) on softgl and on Mesa llvmpipe with 2 threads
and with 1 thread, in one run, alternating the renderers, and prints per scene the medians and
the ratios softgl/llvmpipe in frames per second (>1: softgl is faster).

  bench/run_scenes.py BUILD [--bench BIN] [--runs N] [--scenes a,b] [--sizes 640x480,...]
                      [--min-time S] [--frames N]

BUILD is the softgl build whose lib/ is put on LD_LIBRARY_PATH; SOFTGL_THREADS (and any other
SOFTGL_* variable) is passed through to softgl. BIN is the Mesa-linked scenes program
(default BUILD/bin/softgl-bench-scenes). Each run of a scene starts one process per renderer;
the renderers take turns in a rotating order so that a change in the machine's load spreads
over all three. A process reports the median time per frame over its frames; the figure shown
is the median over the runs. Wall time is what a user waits; CPU time is the process's CPU time
over all its threads (so on a loaded machine wall time punishes threads that wait for a core,
and CPU time punishes the work that threads add).
"""
import argparse
import os
import re
import statistics
import subprocess
import sys

DEFAULT_SCENES = ["gears_lists", "gears_immediate", "tris100k", "fill100", "trilinear", "tris1m"]
RENDERERS = ["softgl", "llvmpipe-2t", "llvmpipe-1t"]
LINE = re.compile(r"(\w+)=(\"[^\"]*\"|\S+)")


def environment(renderer, build):
    env = dict(os.environ)
    for name in ("GALLIUM_DRIVER", "LP_NUM_THREADS", "LD_LIBRARY_PATH"):
        env.pop(name, None)
    if renderer == "softgl":
        env["LD_LIBRARY_PATH"] = os.path.join(build, "lib")
    else:
        env["GALLIUM_DRIVER"] = "llvmpipe"
        env["LP_NUM_THREADS"] = "2" if renderer == "llvmpipe-2t" else "1"
    return env


def run_once(args, renderer, scene, size):
    cmd = [args.bench, "--size", size, "--min-time", str(args.min_time),
           "--frames", str(args.frames), scene]
    out = subprocess.run(cmd, env=environment(renderer, args.build), capture_output=True,
                         text=True, check=False)
    if out.returncode != 0:
        sys.exit(f"{renderer} {scene} {size}: exit {out.returncode}\n{out.stdout}{out.stderr}")
    fields = dict(LINE.findall(out.stdout.strip().splitlines()[-1]))
    want = "softgl" if renderer == "softgl" else "llvmpipe"
    if want not in fields.get("renderer", "").lower():
        sys.exit(f"{renderer}: the program ran on {fields.get('renderer')}")
    return float(fields["wall_ms"]), float(fields["cpu_ms"]), fields["checksum"], int(fields["frames"])


def loadavg():
    with open("/proc/loadavg", encoding="ascii") as f:
        return " ".join(f.read().split()[:3])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("build", help="softgl build directory (its lib/ goes on LD_LIBRARY_PATH)")
    parser.add_argument("--bench", help="the scenes program (default BUILD/bin/softgl-bench-scenes)")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--scenes", default=",".join(DEFAULT_SCENES))
    parser.add_argument("--sizes", default="640x480,1920x1080")
    parser.add_argument("--min-time", type=float, default=1.0,
                        help="seconds of frames per process (at least --frames frames)")
    parser.add_argument("--frames", type=int, default=3)
    args = parser.parse_args()
    args.build = os.path.abspath(args.build)
    if not args.bench:
        args.bench = os.path.join(args.build, "bin", "softgl-bench-scenes")
    if not os.access(args.bench, os.X_OK):
        sys.exit(f"{args.bench}: not built (cmake --build BUILD --target softgl-bench-scenes)")

    threads = os.environ.get("SOFTGL_THREADS", "(unset)")
    print(f"softgl: {args.build} (SOFTGL_THREADS={threads}); program: {args.bench}")
    print(f"runs: {args.runs}, at least {args.frames} frames and {args.min_time} s per process")
    print(f"load average at start: {loadavg()} ({os.cpu_count()} cores)")
    header = (f"{'scene':<16} {'size':>9} | {'softgl ms':>20} | {'llvmpipe-2t ms':>20} | "
              f"{'llvmpipe-1t ms':>20} | {'sg/lp2t':>13} | {'sg/lp1t':>13}")
    print(header)
    print(f"{'':<16} {'':>9} | {'wall':>9} {'cpu':>10} | {'wall':>9} {'cpu':>10} | "
          f"{'wall':>9} {'cpu':>10} | {'wall':>6} {'cpu':>6} | {'wall':>6} {'cpu':>6}")
    print("-" * len(header))
    rotation = 0
    for size in args.sizes.split(","):
        for scene in args.scenes.split(","):
            results = {r: [] for r in RENDERERS}
            sums = set()
            for _ in range(args.runs):
                order = RENDERERS[rotation % 3:] + RENDERERS[:rotation % 3]
                rotation += 1
                for renderer in order:
                    wall, cpu, checksum, _frames = run_once(args, renderer, scene, size)
                    results[renderer].append((wall, cpu))
                    if renderer == "softgl":
                        sums.add(checksum)
            med = {r: (statistics.median(w for w, _ in v), statistics.median(c for _, c in v))
                   for r, v in results.items()}
            sg = med["softgl"]
            cells = " | ".join(f"{w:9.3f} {c:10.3f}" for w, c in (med[r] for r in RENDERERS))
            ratios = " | ".join(f"{med[r][0] / sg[0]:6.2f} {med[r][1] / sg[1]:6.2f}"
                                for r in RENDERERS[1:])
            note = "" if len(sums) == 1 else f"  softgl checksums differ between runs: {sorted(sums)}"
            print(f"{scene:<16} {size:>9} | {cells} | {ratios}   softgl {sums.pop()}{note}",
                  flush=True)
    print(f"load average at end: {loadavg()}")


if __name__ == "__main__":
    main()
