#!/usr/bin/env python3
"""Check that every GL 1.0-1.5 command is exported and reachable.

For each name in the command list (src/api/gl15_commands.txt, generated from
the registry's gl.xml by tools/gen_gl_headers.py) check that
- libOSMesa.so.8 and libGL.so.1 in LIBDIR export it,
- OSMesaGetProcAddress (of LIBDIR/libOSMesa.so.8) returns it,
- glXGetProcAddress (of LIBDIR/libGL.so.1) returns it; while libGL.so.1 has
  no glXGetProcAddress, the name "glXGetProcAddress" itself counts as missing.

Every missing command is listed. The known gaps are in EXPECTED (one name a
line, then the area that owns it); the check fails when a command is missing
that is not listed there. A listed command that has arrived is reported
("remove from the list") without failing, so that the area landing it is not
blocked by this list; its line should go with that landing.

Usage: check_gl15_commands.py LIBDIR COMMANDS EXPECTED
"""
import ctypes
import pathlib
import subprocess
import sys


def exported(lib):
    out = subprocess.run(["nm", "-D", "--defined-only", str(lib)], check=True,
                         capture_output=True, text=True).stdout
    return {line.split()[2].split("@")[0] for line in out.splitlines() if len(line.split()) == 3}


def resolver(lib, name):
    """lib's proc-address function as a ctypes callable, or None."""
    try:
        fn = getattr(ctypes.CDLL(str(lib)), name)
    except (OSError, AttributeError):
        return None
    fn.restype = ctypes.c_void_p
    fn.argtypes = [ctypes.c_char_p]
    return fn


def main():
    libdir, commands_file, expected_file = map(pathlib.Path, sys.argv[1:4])
    commands = [c.strip() for c in commands_file.read_text().split() if c.strip()]
    expected = {}
    for line in expected_file.read_text().splitlines():
        line = line.strip()
        if line and not line.startswith("#"):
            name, _, owner = line.partition(" ")
            expected[name] = owner.strip()

    osmesa, libgl = libdir / "libOSMesa.so.8", libdir / "libGL.so.1"
    osmesa_syms, gl_syms = exported(osmesa), exported(libgl)
    osmesa_proc = resolver(osmesa, "OSMesaGetProcAddress")
    glx_proc = resolver(libgl, "glXGetProcAddress") if "glXGetProcAddress" in gl_syms else None

    missing = {}  # name -> where
    for c in commands:
        where = []
        if c not in osmesa_syms:
            where.append("libOSMesa.so.8")
        if c not in gl_syms:
            where.append("libGL.so.1")
        if not osmesa_proc or not osmesa_proc(c.encode()):
            where.append("OSMesaGetProcAddress")
        if glx_proc and not glx_proc(c.encode()):
            where.append("glXGetProcAddress")
        if where:
            missing[c] = where
    if not glx_proc:
        missing["glXGetProcAddress"] = ["libGL.so.1"]

    failures = 0
    for name in sorted(missing):
        known = name in expected
        print(("missing (known: %s) " % expected[name] if known else "FAIL missing ")
              + name + ": not in " + ", ".join(missing[name]))
        failures += not known
    for name in sorted(set(expected) - set(missing)):
        print("present now, remove from the list: " + name)
    reachable = len(commands) - len([c for c in commands if c in missing])
    print("%d of %d GL 1.0-1.5 commands exported by both libraries and reachable" %
          (reachable, len(commands)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
