#!/usr/bin/env python3
"""images_match.py [--exact] OURS.png REF.png DIFF.png

Compares a window softgl drew with the same window drawn by Mesa, under the
conformance suite's image rule (tests/conformance/README.md, "Verdicts and the
tolerance model": shares of pixels more than 1, 8 and 32 levels apart), or
with --exact pixel for pixel, and writes the suite's diff heat-map. Exit
status 0 when the rule holds.
"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "conformance"))
from harness import expectations, images  # noqa: E402


def load(path):
    # ImageMagick writes the PNG as an RGBA8 PAM, the harness's format.
    with tempfile.NamedTemporaryFile(suffix=".pam") as pam:
        subprocess.run(["convert", path, "-strip", "-alpha", "opaque", "-depth", "8", "pam:" + pam.name],
                       check=True)
        return images.read_pam(pam.name)


def main():
    args = sys.argv[1:]
    exact = args[:1] == ["--exact"]
    ours_path, ref_path, diff_path = args[1:4] if exact else args[:3]
    ours, ref = load(ours_path), load(ref_path)
    m = images.metrics(ours, ref)
    images.write_png(diff_path, images.heat_map(ours, ref))
    limits = {"max": 0} if exact else expectations.DEFAULT_TOLERANCE
    print(f"{os.path.basename(ours_path)} vs {os.path.basename(ref_path)}: max {m['max']}, "
          f"over1 {m['over1']:.4f}, over8 {m['over8']:.4f}, over32 {m['over32']:.4f} "
          f"(limits {limits}); diff: {diff_path}")
    return 0 if all(m[k] <= v for k, v in limits.items()) and "size_mismatch" not in m else 1


if __name__ == "__main__":
    sys.exit(main())
