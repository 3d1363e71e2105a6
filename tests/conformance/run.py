#!/usr/bin/env python3
"""Conformance runner: runs each case on Mesa softpipe, Mesa llvmpipe and softgl, compares
images and logs, judges the result against expectations.txt and writes the report.

  run.py --config build/conformance/config.json                 # whole suite + report
  run.py --config ... --case lighting/diffuse                   # one case (what ctest runs)
  run.py --config ... --report-only                             # report from stored results
  run.py --config ... --filter 'lighting/.*' --jobs 2
  run.py --config ... --promote        # record the cases that now do better than recorded

Exit status: 0 when every case matches its recorded status, 1 otherwise, 77 (skip) when Mesa's
libOSMesa is missing. Standard library only. See README.md for the tolerance model.
"""
import argparse
import concurrent.futures
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from harness import expectations, images, logs, report  # noqa: E402

SKIP = 77
RUN_TIMEOUT_S = 60
# (name, binary kind, environment): the Mesa-built binary on three implementations, and the
# binary built against our headers on ours.
IMPLS = [
    ("softpipe", "mesa_bin", {"GALLIUM_DRIVER": "softpipe"}),
    ("llvmpipe", "mesa_bin", {"GALLIUM_DRIVER": "llvmpipe", "LP_NUM_THREADS": "1"}),
    ("ours", "mesa_bin", {"LD_LIBRARY_PATH": None}),
    ("ours_src", "ours_bin", {"LD_LIBRARY_PATH": None}),
]
MESA_DRIVERS = ("softpipe", "llvmpipe")


def base_env():
    env = dict(os.environ)
    for key in ("LD_LIBRARY_PATH", "LD_PRELOAD", "GALLIUM_DRIVER", "LP_NUM_THREADS",
                "LIBGL_ALWAYS_SOFTWARE", "MESA_DEBUG"):
        env.pop(key, None)
    return env


def reference_key(cfg, binary, extra_env):
    """What a Mesa run's output depends on: the binary, Mesa's library and the driver."""
    h = hashlib.sha256()
    with open(binary, "rb") as f:
        h.update(f.read())
    st = os.stat(os.path.realpath(cfg["mesa_osmesa"]))
    h.update(f"{st.st_size} {st.st_mtime_ns} {sorted(extra_env.items())}".encode())
    return h.hexdigest()


def cached_run(run_dir, key):
    try:
        with open(os.path.join(run_dir, "run.json"), encoding="utf-8") as f:
            stored = json.load(f)
    except (OSError, ValueError):
        return None
    if stored.get("key") != key:
        return None
    return stored


def run_one(cfg, case, impl, kind, extra_env, run_dir):
    """Runs one binary of a case; returns the run's facts (or its failure). Mesa's runs are
    reused from an earlier run with the same binary and library (--no-cache runs them)."""
    out = {"impl": impl}
    binary = case.get(kind) or ""
    if not binary:
        out["error"] = ("not built against our headers (include/GL/osmesa.h or GL/glu.h "
                        "missing)" if kind == "ours_bin" else "Mesa-built binary not configured")
        return out
    if not os.path.exists(binary):
        out["error"] = f"binary missing: {binary} (build target conformance_cases)"
        return out
    key = reference_key(cfg, binary, extra_env) if impl in MESA_DRIVERS else None
    stored = cached_run(run_dir, key) if key and cfg.get("use_cache") else None
    if stored:
        out.update(wall_ms=stored["wall_ms"], cached=True)
        if stored.get("error"):
            out["error"] = stored["error"]
            return out
    else:
        shutil.rmtree(run_dir, ignore_errors=True)
        os.makedirs(run_dir)
        env = base_env()
        for name, value in extra_env.items():
            env[name] = value if value is not None else cfg["ours_lib_dir"]
        start = time.monotonic()
        try:
            proc = subprocess.run([binary, run_dir], env=env, capture_output=True,
                                  timeout=RUN_TIMEOUT_S)
            out["wall_ms"] = (time.monotonic() - start) * 1e3
            if proc.returncode != 0:
                tail = proc.stderr.decode(errors="replace").strip().splitlines()[-3:]
                out["error"] = f"exit status {proc.returncode}: " + " | ".join(tail)
        except subprocess.TimeoutExpired:
            out["error"] = f"timed out after {RUN_TIMEOUT_S} s"
        if key:
            with open(os.path.join(run_dir, "run.json"), "w", encoding="utf-8") as f:
                json.dump({"key": key, "wall_ms": out.get("wall_ms"),
                           "error": out.get("error")}, f)
        if out.get("error"):
            return out
    try:
        meta, lines = logs.read_log(os.path.join(run_dir, "log.txt"))
        out["image"] = images.read_pam(os.path.join(run_dir, "image.pam"))
    except (OSError, ValueError) as e:
        out["error"] = f"no output: {e}"
        return out
    out["log"] = lines
    out["meta"] = meta
    out["draw_ms"] = float(meta.get("draw_ms", "nan"))
    return out


def check_library(cfg, run):
    """Each run must really have loaded the implementation it is meant to measure."""
    if "error" in run:
        return
    lib = os.path.realpath(run["meta"].get("library", "?"))
    if run["impl"] in MESA_DRIVERS:
        if lib != os.path.realpath(cfg["mesa_osmesa"]):
            run["error"] = f"expected Mesa's libOSMesa, loaded {lib}"
    elif not lib.startswith(os.path.realpath(cfg["ours_lib_dir"]) + os.sep):
        run["error"] = f"expected softgl from {cfg['ours_lib_dir']}, loaded {lib}"


def image_verdict(m, limits):
    if m["max"] == 0:
        return "exact"
    if "size_mismatch" in m:
        return "mismatch"
    ok = all(m[key] <= limit for key, limit in limits.items())
    return "tolerance" if ok else "mismatch"


def worst(*verdicts):
    return min(verdicts, key=lambda v: expectations.RANK[v])


def compare_pair(a, b, limits):
    m = images.metrics(a["image"], b["image"])
    iv = image_verdict(m, limits)
    lv, ldiff = logs.compare(a["log"], b["log"])
    return {"metrics": m, "image_verdict": iv, "log_verdict": lv, "log_diff": ldiff,
            "verdict": worst(iv, lv)}


def run_case(cfg, case, recorded, tolerances):
    cid = case["id"]
    limits = dict(expectations.DEFAULT_TOLERANCE)
    tol = tolerances.get(cid)
    if tol:
        limits.update(tol[0])
    runs = {}
    for impl, kind, env in IMPLS:
        runs[impl] = run_one(cfg, case, impl, kind, env,
                             os.path.join(cfg["out_dir"], "runs", cid, impl))
        check_library(cfg, runs[impl])
    res = {"id": cid, "category": cid.split("/")[0], "notes": [], "limits": limits,
           "tolerance_reason": tol[1] if tol else "", "runs": {}, "vs": {}}
    for impl, run in runs.items():
        res["runs"][impl] = {k: run.get(k) for k in ("wall_ms", "draw_ms", "error", "cached")}
        if "meta" in run:
            res["runs"][impl]["library"] = run["meta"].get("library")
            res["runs"][impl]["renderer"] = run["meta"].get("GL_RENDERER")
            res["runs"][impl]["version"] = run["meta"].get("GL_VERSION")
        if run.get("error"):
            res["notes"].append(f"{impl}: {run['error']}")

    mesa_ok = [d for d in MESA_DRIVERS if "error" not in runs[d]]
    if len(mesa_ok) == 2:
        res["mesa_pair"] = compare_pair(runs["softpipe"], runs["llvmpipe"], limits)
    ours = runs["ours"]
    verdict = "mismatch"
    if "error" not in ours and mesa_ok:
        for d in mesa_ok:
            res["vs"][d] = compare_pair(ours, runs[d], limits)
        best = max(mesa_ok, key=lambda d: (expectations.RANK[res["vs"][d]["verdict"]],
                                           -res["vs"][d]["metrics"]["over1"],
                                           res["vs"][d]["metrics"]["psnr"]))
        res["closer"] = best
        verdict = res["vs"][best]["verdict"]
        if res["vs"][best]["log_diff"]:
            a, b = res["vs"][best]["log_diff"]
            res["notes"].append(f"log vs {best}: ours '{a}', Mesa '{b}'")
    src = runs["ours_src"]
    if "error" in src or "error" in ours:
        res["source_compat"] = "not compared"
        verdict = "mismatch"
    elif src["image"].data == ours["image"].data and src["log"] == ours["log"]:
        res["source_compat"] = "identical"
    else:
        res["source_compat"] = "differs"
        res["notes"].append("the binary built against our headers gives other bytes than "
                            "the Mesa-built one on ours")
        verdict = "mismatch"
    res["verdict"] = verdict
    status, reason = recorded.get(cid, ("exact", ""))
    res["recorded"], res["recorded_reason"] = status, reason
    res["judgement"] = expectations.judge(status, verdict)
    write_case_files(cfg, res, runs)
    return res


def write_case_files(cfg, res, runs):
    cid = res["id"]
    img_dir = os.path.join(cfg["out_dir"], "report_files", cid)
    os.makedirs(img_dir, exist_ok=True)
    res["images"] = {}
    for impl in ("ours", "softpipe", "llvmpipe"):
        if "image" in runs[impl]:
            images.write_png(os.path.join(img_dir, impl + ".png"), runs[impl]["image"],
                             opaque=True)
            res["images"][impl] = f"report_files/{cid}/{impl}.png"
    ref = res.get("closer")
    if ref and "image" in runs["ours"]:
        images.write_png(os.path.join(img_dir, "diff.png"),
                         images.heat_map(runs["ours"]["image"], runs[ref]["image"]))
        res["images"]["diff"] = f"report_files/{cid}/diff.png"
    path = os.path.join(cfg["out_dir"], "results", cid + ".json")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        json.dump(res, f, indent=1, default=str)


def describe(res):
    line = f"{res['id']}: {res['verdict']}"
    if res.get("closer"):
        m = res["vs"][res["closer"]]["metrics"]
        line += (f" (closer: {res['closer']}, max diff {m['max']}, "
                 f">1: {m['over1']:.2%}, PSNR {m['psnr']:.1f} dB)")
    if res["judgement"] != "ok":
        line += f" -- recorded {res['recorded']}: {res['judgement'].upper()}"
        if res["notes"]:
            line += "\n  " + res["notes"][0]
    return line


def load_results(cfg, ids):
    out = []
    for cid in ids:
        path = os.path.join(cfg["out_dir"], "results", cid + ".json")
        if os.path.exists(path):
            with open(path, encoding="utf-8") as f:
                out.append(json.load(f))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", required=True)
    ap.add_argument("--case")
    ap.add_argument("--filter", help="regular expression on case ids")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--report-only", action="store_true")
    ap.add_argument("--promote", action="store_true",
                    help="record the cases that did better than expectations.txt says")
    ap.add_argument("--no-cache", action="store_true",
                    help="run Mesa again even where its output for this binary is stored")
    args = ap.parse_args()
    with open(args.config, encoding="utf-8") as f:
        cfg = json.load(f)
    cfg["use_cache"] = not args.no_cache
    if not cfg["mesa_osmesa"] or not os.path.exists(cfg["mesa_osmesa"]):
        print("SKIP: Mesa's libOSMesa.so.8 was not found (Debian: libosmesa6-dev); the "
              "conformance cases need it as their reference and did not run.")
        return SKIP
    src = cfg["source_dir"]
    recorded = expectations.read_expectations(os.path.join(src, "expectations.txt"))
    tolerances = expectations.read_tolerances(os.path.join(src, "tolerances.txt"))
    cases = cfg["cases"]
    if args.case:
        cases = [c for c in cases if c["id"] == args.case]
        if not cases:
            print(f"no case {args.case}")
            return 1
    elif args.filter:
        cases = [c for c in cases if re.search(args.filter, c["id"])]
    unknown = sorted(set(recorded) - {c["id"] for c in cfg["cases"]})
    if unknown:
        print("expectations.txt lists cases that do not exist: " + ", ".join(unknown))
        return 1

    if args.case:
        res = run_case(cfg, cases[0], recorded, tolerances)
        print(describe(res))
        for note in res["notes"]:
            print("  " + note)
        if res["recorded_reason"]:
            print(f"  recorded {res['recorded']}: {res['recorded_reason']}")
        return 0 if res["judgement"] == "ok" else 1

    if args.report_only:
        results = load_results(cfg, [c["id"] for c in cases])
    else:
        results = []
        tty = sys.stderr.isatty()
        with concurrent.futures.ThreadPoolExecutor(max(1, args.jobs)) as pool:
            futures = [pool.submit(run_case, cfg, c, recorded, tolerances) for c in cases]
            for done, fut in enumerate(concurrent.futures.as_completed(futures), 1):
                res = fut.result()
                results.append(res)
                msg = f"[{done:3}/{len(cases)}] {res['id']}: {res['verdict']}"
                if tty:
                    sys.stderr.write("\r\033[K" + msg)
                else:
                    sys.stderr.write(msg + "\n")
        if tty:
            sys.stderr.write("\n")
    results.sort(key=lambda r: r["id"])
    if args.promote:
        for cid in expectations.promote(os.path.join(src, "expectations.txt"), results):
            print(f"promoted {cid}")
            next(r for r in results if r["id"] == cid)["judgement"] = "ok"
    summary = report.write(cfg, results, len(cases))
    for res in results:
        if res["judgement"] != "ok":
            print(describe(res))
    print(summary)
    print("report: " + os.path.join(cfg["out_dir"], "report.html"))
    bad = [r for r in results if r["judgement"] != "ok"]
    if args.report_only:
        return 0 if results else 1  # the cases' own tests carry their verdicts
    if len(results) < len(cases):
        print(f"{len(cases) - len(results)} cases have no stored results (not run yet)")
        return 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
