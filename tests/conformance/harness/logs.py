"""Case logs: '#' lines are metadata (renderer, library, timing), the rest is compared."""
import re

# Numbers in logs are printed with %.6g; two values agree when they differ by no more than the
# rounding of that format plus single-precision noise (README.md, "Logs").
REL_TOL = 1e-5
ABS_TOL = 1e-6
_NUMBER = re.compile(r"^[-+]?(\d+\.?\d*([eE][-+]?\d+)?|inf|nan)$", re.IGNORECASE)


def read_log(path):
    meta, lines = {}, []
    with open(path, encoding="utf-8", errors="replace") as f:
        for line in f.read().splitlines():
            if line.startswith("# "):
                key, _, value = line[2:].partition(": ")
                meta[key] = value
            else:
                lines.append(line)
    return meta, lines


def _numbers_close(a, b):
    fa, fb = float(a), float(b)
    if fa != fa or fb != fb:
        return fa != fa and fb != fb
    if fa == fb:
        return True
    return abs(fa - fb) <= ABS_TOL + REL_TOL * max(abs(fa), abs(fb))


def _line_close(a, b):
    ta, tb = a.split(" "), b.split(" ")
    if len(ta) != len(tb):
        return False
    for x, y in zip(ta, tb):
        if x == y:
            continue
        if not (_NUMBER.match(x) and _NUMBER.match(y) and _numbers_close(x, y)):
            return False
    return True


def compare(ours, ref):
    """('exact' | 'tolerance' | 'mismatch', first differing line pair or None)."""
    if ours == ref:
        return "exact", None
    if len(ours) != len(ref):
        for i in range(max(len(ours), len(ref))):
            a = ours[i] if i < len(ours) else "(missing)"
            b = ref[i] if i < len(ref) else "(missing)"
            if a != b:
                return "mismatch", (a, b)
    verdict, first = "tolerance", None
    for a, b in zip(ours, ref):
        if a != b:
            if first is None:
                first = (a, b)
            if not _line_close(a, b):
                return "mismatch", (a, b)
    return verdict, first
