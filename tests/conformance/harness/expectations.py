"""expectations.txt (recorded status of each case) and tolerances.txt (per-case exceptions
to the default image tolerance). Both: one case a line, '#' comments, reason at the end."""

RANK = {"mismatch": 0, "tolerance": 1, "exact": 2}

# The default image tolerance (README.md, "Images"): shares of pixels whose largest channel
# difference exceeds 1, 8 and 32 levels.
DEFAULT_TOLERANCE = {"over1": 0.02, "over8": 0.01, "over32": 0.005}


def _entries(path):
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except FileNotFoundError:
        return
    for number, line in enumerate(text.splitlines(), 1):
        line = line.strip()
        if line and not line.startswith("#"):
            yield number, line.split(None, 2)


def read_expectations(path):
    """{case: (status, reason)}; an unlisted case is expected to be exact."""
    out = {}
    for number, parts in _entries(path):
        if len(parts) < 2 or parts[1] not in RANK:
            raise ValueError(f"{path}:{number}: expected '<case> exact|tolerance|mismatch reason'")
        if parts[1] != "exact" and len(parts) < 3:
            raise ValueError(f"{path}:{number}: a {parts[1]} entry needs a reason")
        out[parts[0]] = (parts[1], parts[2] if len(parts) > 2 else "")
    return out


def read_tolerances(path):
    """{case: ({metric: limit}, reason)} overriding DEFAULT_TOLERANCE metric by metric."""
    out = {}
    for number, parts in _entries(path):
        limits, reason = {}, []
        for token in " ".join(parts[1:]).split():
            key, eq, value = token.partition("=")
            if eq and key in DEFAULT_TOLERANCE and not reason:
                limits[key] = float(value)
            else:
                reason.append(token)
        if not limits or not reason:
            raise ValueError(f"{path}:{number}: expected '<case> over1=.. [over8=..] reason'")
        out[parts[0]] = (limits, " ".join(reason))
    return out


def judge(recorded, got):
    """'ok', 'regressed' or 'promote me' for a case recorded as `recorded` that gave `got`."""
    if RANK[got] < RANK[recorded]:
        return "regressed"
    if RANK[got] > RANK[recorded]:
        return "promote me"
    return "ok"


def promote(path, results):
    """Rewrites `path` so that every case that did better than recorded is recorded at its new
    status (an exact case's line goes away). Never lowers a status: regressions need a person
    and a reason. Returns the promoted case ids."""
    better = {r["id"]: r["verdict"] for r in results if r["judgement"] == "promote me"}
    if not better:
        return []
    out = []
    with open(path, encoding="utf-8") as f:
        for line in f.read().splitlines():
            parts = line.split(None, 2)
            if parts and not line.lstrip().startswith("#") and parts[0] in better:
                status = better[parts[0]]
                if status == "exact":
                    continue
                reason = parts[2] if len(parts) > 2 else ""
                line = f"{parts[0]:<40} {status:<10} {reason}"
            out.append(line)
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")
    return sorted(better)
