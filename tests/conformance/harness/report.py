"""report.html (every case side by side, filterable) and summary.md."""
import html
import math
import os
import subprocess
import time

VERDICTS = ("exact", "tolerance", "mismatch")


def summary_line(results, total):
    n = {v: sum(1 for r in results if r["verdict"] == v) for v in VERDICTS}
    return (f"{n['exact']} exact, {n['tolerance']} within tolerance, "
            f"{n['mismatch']} mismatch of {total}")


def mesa_version(results):
    for r in results:
        v = r["runs"].get("softpipe", {}).get("version")
        if v:
            break
    else:
        v = "unknown"
    try:
        pkg = subprocess.run(["dpkg-query", "-W", "-f", "${Package} ${Version}",
                              "libosmesa6"], capture_output=True, text=True, timeout=10).stdout
    except (OSError, subprocess.SubprocessError):
        pkg = ""
    return f"GL_VERSION '{v}'" + (f", package {pkg}" if pkg else "")


def _fmt_ms(v):
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.0f}"


def _metrics_cell(cmp):
    if not cmp:
        return "-"
    m = cmp["metrics"]
    psnr = "inf" if m["psnr"] == math.inf else f"{m['psnr']:.1f}"
    return (f"max {m['max']}<br>&gt;1: {m['over1']:.2%}<br>&gt;8: {m['over8']:.2%}<br>"
            f"&gt;32: {m['over32']:.2%}<br>PSNR {psnr}<br>image {cmp['image_verdict']}, "
            f"log {cmp['log_verdict']}")


def _img(res, key, title):
    src = res.get("images", {}).get(key)
    if not src:
        return f"<td class=img>no {title}</td>"
    return f"<td class=img><img src='{src}' title='{title}'><br>{title}</td>"


def _row(res):
    e = html.escape
    vs = res.get("vs", {})
    runs = res["runs"]
    timing = "<br>".join(
        f"{impl}: {_fmt_ms(runs.get(impl, {}).get('wall_ms'))} ms "
        f"(draw {_fmt_ms(runs.get(impl, {}).get('draw_ms'))})"
        + (" stored" if runs.get(impl, {}).get("cached") else "")
        for impl in ("softpipe", "llvmpipe", "ours"))
    notes = "".join(f"<li>{e(n)}</li>" for n in res["notes"])
    if res.get("recorded_reason"):
        notes += f"<li>recorded {e(res['recorded'])}: {e(res['recorded_reason'])}</li>"
    if res.get("tolerance_reason"):
        notes += f"<li>tolerance exception: {e(res['tolerance_reason'])}</li>"
    judge = "" if res["judgement"] == "ok" else f"<br><b>{e(res['judgement'])}</b>"
    return (f"<tr data-cat='{e(res['category'])}' data-verdict='{res['verdict']}'>"
            f"<td><b>{e(res['id'])}</b><br><span class='v {res['verdict']}'>{res['verdict']}"
            f"</span>{judge}<br>closer: {e(res.get('closer', '-'))}<br>source build: "
            f"{e(res.get('source_compat', '-'))}<ul>{notes}</ul></td>"
            + _img(res, "ours", "ours") + _img(res, "softpipe", "softpipe")
            + _img(res, "llvmpipe", "llvmpipe") + _img(res, "diff", "diff vs closer")
            + f"<td>{_metrics_cell(vs.get('softpipe'))}</td>"
            f"<td>{_metrics_cell(vs.get('llvmpipe'))}</td>"
            f"<td>{_metrics_cell(res.get('mesa_pair'))}</td><td>{timing}</td></tr>")


_STYLE = """body{font-family:sans-serif;font-size:13px}table{border-collapse:collapse}
td,th{border:1px solid #ccc;padding:4px;vertical-align:top}
td.img{text-align:center}td.img img{width:192px;image-rendering:pixelated;background:#888}
.v{padding:1px 4px;border-radius:3px}.exact{background:#9e9}.tolerance{background:#ee9}
.mismatch{background:#e99}ul{margin:2px;padding-left:14px;max-width:320px}"""

_SCRIPT = """function f(){var c=document.getElementById('cat').value,
v=document.getElementById('verdict').value;
document.querySelectorAll('tbody tr').forEach(function(r){
r.style.display=((!c||r.dataset.cat==c)&&(!v||r.dataset.verdict==v))?'':'none';});}"""


def write(cfg, results, total):
    line = summary_line(results, total)
    version = mesa_version(results)
    cats = sorted({r["category"] for r in results})
    opts = "".join(f"<option>{html.escape(c)}</option>" for c in cats)
    vopts = "".join(f"<option>{v}</option>" for v in VERDICTS)
    rows = "\n".join(_row(r) for r in results)
    stamp = time.strftime("%Y-%m-%d %H:%M:%S")
    page = f"""<!doctype html><html><head><meta charset=utf-8>
<title>softgl conformance</title><style>{_STYLE}</style><script>{_SCRIPT}</script></head><body>
<h1>softgl conformance</h1><p><b>{html.escape(line)}</b></p>
<p>Reference: Mesa {html.escape(version)}; softpipe and llvmpipe (LP_NUM_THREADS=1). Written
{stamp}. Tolerance model: tests/conformance/README.md.</p>
<p>Category <select id=cat onchange=f()><option value=''>all</option>{opts}</select>
Verdict <select id=verdict onchange=f()><option value=''>all</option>{vopts}</select></p>
<table><thead><tr><th>case</th><th>ours</th><th>softpipe</th><th>llvmpipe</th><th>diff</th>
<th>ours vs softpipe</th><th>ours vs llvmpipe</th><th>softpipe vs llvmpipe</th>
<th>wall time (ms)</th></tr></thead><tbody>
{rows}
</tbody></table></body></html>
"""
    os.makedirs(cfg["out_dir"], exist_ok=True)
    with open(os.path.join(cfg["out_dir"], "report.html"), "w", encoding="utf-8") as f:
        f.write(page)
    write_markdown(cfg, results, line, version)
    return line


def write_markdown(cfg, results, line, version):
    def total(impl):
        return sum(r["runs"].get(impl, {}).get("wall_ms") or 0.0 for r in results)

    out = [f"# softgl conformance\n\n**{line}**\n", f"Reference: Mesa {version}.\n",
           "| total wall time | softpipe | llvmpipe | ours |", "| --- | --- | --- | --- |",
           f"| ms | {total('softpipe'):.0f} | {total('llvmpipe'):.0f} | {total('ours'):.0f} |\n",
           "| case | verdict | recorded | closer | max diff | >1 | PSNR | notes |",
           "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in results:
        if r["verdict"] == "exact" and r["judgement"] == "ok":
            continue
        m = r["vs"].get(r.get("closer"), {}).get("metrics")
        cells = ("-", "-", "-") if not m else (
            str(m["max"]), f"{m['over1']:.2%}",
            "inf" if m["psnr"] == math.inf else f"{m['psnr']:.1f}")
        notes = "; ".join(r["notes"] + ([r["recorded_reason"]] if r["recorded_reason"] else []))
        rec = r["recorded"] + ("" if r["judgement"] == "ok" else f" ({r['judgement']})")
        out.append(f"| {r['id']} | {r['verdict']} | {rec} | {r.get('closer', '-')} | "
                   f"{cells[0]} | {cells[1]} | {cells[2]} | {notes.replace('|', '/')} |")
    with open(os.path.join(cfg["out_dir"], "summary.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")
