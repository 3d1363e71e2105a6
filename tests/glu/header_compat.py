#!/usr/bin/env python3
"""Checks softgl's <GL/glu.h> against a reference <GL/glu.h> (Mesa's).

1. Every GLU_* macro of the reference exists with the same value, and no other.
2. Every function prototype of the reference, redeclared after including our
   header, compiles as C and as C++ (a conflicting declaration is an error).
3. libGLU.so.1 exports only functions the reference declares.

Usage: header_compat.py OUR_INCLUDE_DIR REFERENCE_GLU_H CC CXX LIBGLU
"""
import pathlib
import re
import subprocess
import sys
import tempfile

include_dir, reference, cc, cxx, libglu = sys.argv[1:6]
ours = pathlib.Path(include_dir) / "GL" / "glu.h"
failures = []


def macros(path):
    found = {}
    for line in pathlib.Path(path).read_text().splitlines():
        m = re.match(r"#define\s+(GLU_\w+)\s+(\S+)", line)
        if m:
            found[m.group(1)] = float(m.group(2))
    return found


ref_macros, our_macros = macros(reference), macros(ours)
for name in sorted(set(ref_macros) | set(our_macros)):
    if ref_macros.get(name) != our_macros.get(name):
        failures.append(f"macro {name}: reference {ref_macros.get(name)}, ours {our_macros.get(name)}")

text = re.sub(r"/\*.*?\*/", "", pathlib.Path(reference).read_text(), flags=re.S)
prototypes = [" ".join(p.split()) for p in re.findall(r"^GLAPI\s[^;#]*;", text, re.M)]
names = {re.search(r"(glu\w+)\s*\(", p).group(1) for p in prototypes}
if len(prototypes) < 50:
    failures.append(f"only {len(prototypes)} prototypes found in {reference}")

with tempfile.TemporaryDirectory() as tmp:
    for compiler, suffix in ((cc, "c"), (cxx, "cpp")):
        source = pathlib.Path(tmp) / f"redeclare.{suffix}"
        body = "\n".join(prototypes)
        if suffix == "cpp":
            body = 'extern "C" {\n' + body + "\n}"
        source.write_text(f"#include <GL/glu.h>\n{body}\n")
        run = subprocess.run([compiler, "-fsyntax-only", "-Werror", "-I", include_dir, str(source)],
                             capture_output=True, text=True)
        if run.returncode != 0:
            failures.append(f"{compiler} rejects the reference prototypes:\n{run.stderr}")

nm = subprocess.run(["nm", "-D", "--defined-only", libglu], check=True, capture_output=True,
                    text=True).stdout
exported = {line.split()[-1] for line in nm.splitlines() if len(line.split()) == 3}
for symbol in sorted(exported):
    if symbol not in names:
        failures.append(f"{libglu} exports {symbol}, which GLU 1.3 does not declare")

print(f"{len(ref_macros)} macros, {len(prototypes)} prototypes, {len(exported)} exports checked")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
