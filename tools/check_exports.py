#!/usr/bin/env python3
"""Check the ABI surface of softgl's libraries in a lib directory.

- libsoftgl.so.0 and libOSMesa.so.8 define only gl*, glu*, glX* and
  OSMesa* symbols, libGL.so.1 no OSMesa*, and libGLU.so.1, if present, only
  glu*: everything else stays hidden.
- Each library has its soname; libOSMesa.so.8 and libGL.so.1 are ELF filters
  naming libsoftgl.so.0, with the same function set as libsoftgl.so.0 for
  their prefixes (a name missing from a filter cannot be linked against).
- Every function declared in <GL/osmesa.h> is exported by libOSMesa.so.8.

Usage: check_exports.py LIBDIR OSMESA_H
Prints one line per check; exits 1 if any fails.
"""
import pathlib
import re
import subprocess
import sys

failures = 0


def check(ok, what):
    global failures
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures += 1


def defined_symbols(lib):
    """Names of the dynamic symbols `lib` defines, with their nm types."""
    out = subprocess.run(["nm", "-D", "--defined-only", str(lib)], check=True,
                         capture_output=True, text=True).stdout
    syms = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 3:
            syms[parts[2].split("@")[0]] = parts[1]
    return syms


def dynamic_entries(lib):
    """(tag, value) pairs of the dynamic section, e.g. ("SONAME", "libGL.so.1")."""
    out = subprocess.run(["readelf", "-d", str(lib)], check=True,
                         capture_output=True, text=True).stdout
    entries = []
    for m in re.finditer(r"\((\w+)\)\s+\S.*?\[(.*?)\]", out):
        entries.append((m.group(1), m.group(2)))
    return entries


def has_prefix(name, prefixes):
    """A prefix counts only before a capital: glClear, not glob or global_x."""
    return re.match(r"^(%s)[A-Z]\w*$" % "|".join(prefixes), name) is not None


def check_only(lib, syms, prefixes):
    stray = sorted(n for n in syms if not has_prefix(n, prefixes))
    check(not stray, f"{lib.name} exports only {'/'.join(p + '*' for p in prefixes)}"
          + (f": also {', '.join(stray[:10])}{' ...' if len(stray) > 10 else ''}" if stray else ""))


def check_soname(lib, entries, soname):
    found = [v for t, v in entries if t == "SONAME"]
    check(found == [soname], f"{lib.name} has soname {soname} (found {found})")


def osmesa_functions(header):
    text = pathlib.Path(header).read_text()
    return sorted(set(re.findall(r"GLAPI\s+[^;]*?GLAPIENTRY\s+(OSMesa\w+)\s*\(", text)))


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    libdir, header = pathlib.Path(sys.argv[1]), sys.argv[2]
    impl = libdir / "libsoftgl.so.0"
    if not impl.exists():
        check(False, f"{impl} exists")
        return 1
    impl_syms = defined_symbols(impl)
    check_only(impl, impl_syms, ("gl", "glu", "glX", "OSMesa"))
    check_soname(impl, dynamic_entries(impl), "libsoftgl.so.0")
    impl_funcs = {n for n, t in impl_syms.items() if t == "T"}
    check(all(t == "T" for t in impl_syms.values()),
          "libsoftgl.so.0 exports functions only, no data")

    for name, prefixes in (("libOSMesa.so.8", ("gl", "glu", "OSMesa")), ("libGL.so.1", ("gl", "glu", "glX"))):
        lib = libdir / name
        if not lib.exists():
            check(False, f"{lib} exists")
            continue
        syms = defined_symbols(lib)
        entries = dynamic_entries(lib)
        check_only(lib, syms, prefixes)
        check_soname(lib, entries, name)
        filters = [v for t, v in entries if t == "FILTER"]
        check(filters == ["libsoftgl.so.0"], f"{name} is a filter on libsoftgl.so.0 ({filters})")
        wanted = {n for n in impl_funcs if has_prefix(n, prefixes)}
        missing = sorted(wanted - set(syms))
        check(not missing, f"{name} defines all {len(wanted)} of libsoftgl's "
              f"{'/'.join(prefixes)} functions" + (f": missing {missing[:10]}" if missing else ""))
        if name == "libOSMesa.so.8":
            api = osmesa_functions(header)
            absent = [f for f in api if f not in syms]
            check(api and not absent, f"libOSMesa.so.8 exports the {len(api)} functions of "
                  f"osmesa.h" + (f": missing {absent}" if absent else ""))

    glu = libdir / "libGLU.so.1"
    if glu.exists():
        check_only(glu, defined_symbols(glu), ("glu",))
        check_soname(glu, dynamic_entries(glu), "libGLU.so.1")
    print("check_exports: " + ("FAILED" if failures else "passed"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
