#!/usr/bin/env python3
"""Check that every extension softgl advertises is backed by its commands.

Creates an OSMesa context on LIBDIR/libOSMesa.so.8, reads GL_EXTENSIONS and,
for each name, the commands gl.xml's <extension> element requires for the
"gl" API. Each must be exported by libOSMesa.so.8 and libGL.so.1 and returned
by OSMesaGetProcAddress. An advertised name unknown to gl.xml, or one with a
missing command, fails the check: a program that sees the name will call
those commands.

Usage: check_extensions.py LIBDIR GL_XML
"""
import ctypes
import pathlib
import sys
import xml.etree.ElementTree as ET

from check_gl15_commands import exported, resolver

GL_EXTENSIONS = 0x1F03
OSMESA_RGBA = 0x1908
GL_UNSIGNED_BYTE = 0x1401


def advertised(osmesa):
    lib = ctypes.CDLL(str(osmesa))
    lib.OSMesaCreateContextExt.restype = ctypes.c_void_p
    lib.OSMesaCreateContextExt.argtypes = [ctypes.c_uint, ctypes.c_int, ctypes.c_int,
                                           ctypes.c_int, ctypes.c_void_p]
    lib.OSMesaMakeCurrent.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_uint,
                                      ctypes.c_int, ctypes.c_int]
    lib.OSMesaDestroyContext.argtypes = [ctypes.c_void_p]
    lib.glGetString.restype = ctypes.c_char_p
    lib.glGetString.argtypes = [ctypes.c_uint]
    ctx = lib.OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, None)
    buf = (ctypes.c_ubyte * (4 * 4 * 4))()
    if not ctx or not lib.OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 4, 4):
        raise SystemExit("FAIL: no OSMesa context on " + str(osmesa))
    names = (lib.glGetString(GL_EXTENSIONS) or b"").decode().split()
    lib.OSMesaDestroyContext(ctx)
    return names


def required_commands(root):
    """extension name -> commands it requires for the desktop GL API (root: gl.xml's)."""
    out = {}
    for ext in root.iter("extension"):
        if "gl" not in ext.get("supported", "").split("|"):
            continue
        cmds = []
        for req in ext.iter("require"):
            if req.get("api", "gl") != "gl":
                continue
            cmds += [c.get("name") for c in req.iter("command")]
        out[ext.get("name")] = cmds
    return out


def main():
    libdir, gl_xml = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    osmesa, libgl = libdir / "libOSMesa.so.8", libdir / "libGL.so.1"
    osmesa_syms, gl_syms = exported(osmesa), exported(libgl)
    proc = resolver(osmesa, "OSMesaGetProcAddress")
    known = required_commands(ET.parse(gl_xml).getroot())
    names = advertised(osmesa)
    failures = 0
    for name in names:
        if name not in known:
            print("FAIL %s: not an extension of gl.xml" % name)
            failures += 1
            continue
        absent = [c for c in known[name]
                  if c not in osmesa_syms or c not in gl_syms or not proc(c.encode())]
        if absent:
            print("FAIL %s: missing %s" % (name, ", ".join(absent)))
            failures += 1
        else:
            print("ok %s (%d commands)" % (name, len(known[name])))
    print("%d of %d advertised extensions have every command" % (len(names) - failures, len(names)))
    return 1 if failures or not names else 0


if __name__ == "__main__":
    sys.exit(main())
