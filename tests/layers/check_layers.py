#!/usr/bin/env python3
"""The layers may only use the layers below them: check it two ways.

1. Direct includes. Every `#include "LAYER/..."` in src/<layer> must name a
   layer that <layer> may use:
       api -> state, platform -> state and raster, state -> pipeline -> raster,
       glu -> the public headers only.
2. The build's include roots. With the include directories a layer's library
   is compiled with (passed by CMake, one --layer NAME=DIR:DIR... each), one
   header of every other layer is compiled alone: a header of a layer below
   must compile, one of a layer above (or beside) must fail with "No such
   file", so that a wrong include cannot build.

usage: check_layers.py --src SRC --cxx COMPILER [--flags "..."] --layer NAME=DIRS ...
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

# Which layers a layer's sources may include directly.
DIRECT = {
    "raster": {"raster"},
    "pipeline": {"pipeline", "raster"},
    "state": {"state", "pipeline", "raster"},
    "api": {"api", "state"},
    "platform": {"platform", "state", "raster"},
    "glu": {"glu"},
}
# Which layers a layer's include root holds (a state header includes
# pipeline and raster headers, so the layers above state see those too).
VISIBLE = {
    "raster": {"raster"},
    "pipeline": {"pipeline", "raster"},
    "state": {"state", "pipeline", "raster"},
    "api": {"api", "state", "pipeline", "raster"},
    "platform": {"platform", "state", "pipeline", "raster"},
    "glu": {"glu"},
}
# One header of each layer for the compile check.
PROBE = {
    "raster": "raster/framebuffer.hpp",
    "pipeline": "pipeline/pipeline.hpp",
    "state": "state/core/context.hpp",
    "api": "api/dispatch.hpp",
    "platform": "platform/osmesa_context.hpp",
    "glu": "glu/matrix.hpp",
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/', re.M)


def direct_include_errors(src):
    errors = []
    for layer, allowed in DIRECT.items():
        for d, _, files in os.walk(os.path.join(src, layer)):
            for f in files:
                if not f.endswith((".cpp", ".hpp")):
                    continue
                path = os.path.join(d, f)
                text = open(path, encoding="utf-8").read()
                for m in INCLUDE.finditer(text):
                    if m.group(1) in DIRECT and m.group(1) not in allowed:
                        line = text.count("\n", 0, m.start()) + 1
                        errors.append(f"{os.path.relpath(path, src)}:{line}: {layer} includes "
                                      f"{m.group(1)}/ (a {layer} file may include "
                                      f"{', '.join(sorted(allowed))})")
    return errors


def compile_probe(cxx, flags, dirs, header):
    with tempfile.NamedTemporaryFile("w", suffix=".cpp", delete=False) as tu:
        tu.write(f'#include "{header}"\n')
    try:
        cmd = [cxx, "-std=c++20", "-E", "-o", os.devnull, *flags, *[f"-I{d}" for d in dirs], tu.name]
        r = subprocess.run(cmd, capture_output=True, text=True)
        return r.returncode, r.stderr
    finally:
        os.unlink(tu.name)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--src", required=True)
    ap.add_argument("--cxx", required=True)
    ap.add_argument("--flags", default="")
    ap.add_argument("--layer", action="append", default=[])
    args = ap.parse_args()

    errors = direct_include_errors(args.src)
    checked = 0
    for spec in args.layer:
        layer, dirs = spec.split("=", 1)
        dirs = [d for d in dirs.split(":") if d]
        for other, header in PROBE.items():
            if other == layer:
                continue
            rc, err = compile_probe(args.cxx, [f for f in args.flags.split() if f != "-I"], dirs, header)
            checked += 1
            if other in VISIBLE[layer]:
                if rc != 0:
                    errors.append(f"{layer}: {header} should compile with the {layer} "
                                  f"include paths, but:\n{err}")
            elif rc == 0:
                errors.append(f"{layer}: {header} compiles with the {layer} include paths "
                              f"(a layer above or beside {layer} is visible)")
            elif "No such file" not in err:
                errors.append(f"{layer}: {header} failed for another reason than a missing "
                              f"file:\n{err}")
    for e in errors:
        print(e)
    if not args.layer:
        errors.append("no --layer given")
    print(f"{checked} include probes, {len(errors)} errors")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
