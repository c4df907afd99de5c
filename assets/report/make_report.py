"""vsgrasp report DIR: DIR/report.html and DIR/report_files/ from a bench folder (docs/bench.md).

    python3 make_report.py DIR

The page and everything it loads (the figures of the example episodes, Vega from Debian's libjs-vega, the
chart specs, the style sheet) are static files that open from disk: no server and no network. Everything
is written into a temporary folder inside DIR and moved into place at the end, so a failure leaves the
previous report (or none) as it was. Exit status: 0 written, 1 a missing Debian package or an I/O
failure, 2 a bad bench folder (the message names the file and the key)."""

from __future__ import annotations

import json
import os
import shutil
import sys
import tempfile
from typing import Any, Dict, List, NoReturn, Optional, Tuple
from urllib.parse import quote

HERE = os.path.dirname(os.path.abspath(__file__))
PROGRAM = "vsgrasp report"


def _fail(status: int, message: str) -> NoReturn:
    print(f"{PROGRAM}: {message}", file=sys.stderr)
    sys.exit(status)


try:
    import jinja2
except ImportError:
    _fail(1, "the Python module jinja2 is missing: install the Debian package python3-jinja2 "
             "(apt-get install python3-jinja2)")

sys.dont_write_bytecode = True  # no __pycache__ in the assets folder (an installed one may be read-only)
sys.path.insert(0, HERE)
import chart_specs  # noqa: E402
import vega_bundle  # noqa: E402
from bench_folder import BadInput, BenchFolder, Episode, load_bench_folder  # noqa: E402

FILES = "report_files"


def _f3(x: Optional[float]) -> str:
    return "–" if x is None else f"{x:.3f}"


def _signed(x: float) -> str:
    return f"{x:+.3f}"


def _ci(pair: List[float]) -> str:
    return f"[{pair[0]:.3f}, {pair[1]:.3f}]"


def _pvalue(p: float) -> str:
    return f"{p:.3g}" if p >= 0.001 else "< 0.001"


def _seconds(x: Optional[float]) -> str:
    return "none (no grasp)" if x is None else f"{x:.2f} s"


def _pixels(x: Optional[float]) -> str:
    return "none" if x is None else f"{x:.2f} px"


class _Copier:
    """Copies an example episode's files into report_files/episodes/<cell>/<controller>/episode_NNNN/ and
    gives the page's relative URL of each copy."""

    def __init__(self, out: str):
        self.out = out

    def copy(self, source: Optional[str], cell: str, controller: str, episode: Episode) -> Optional[str]:
        if source is None:
            return None
        relative = os.path.join(FILES, "episodes", cell, controller, f"episode_{episode.index:04d}",
                                os.path.basename(source))
        target = os.path.join(self.out, relative)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(source, target)
        return quote(relative.replace(os.sep, "/"))


def _gl_renderers(b: BenchFolder) -> str:
    counts: Dict[str, int] = {}
    for by_cell in b.runs.values():
        for run in by_cell.values():
            counts[run.gl_renderer] = counts.get(run.gl_renderer, 0) + 1
    if len(counts) == 1:
        return next(iter(counts))
    return "; ".join(f"{name} ({n} run folders)" for name, n in counts.items())


def _provenance(b: BenchFolder) -> List[Tuple[str, str]]:
    bench, manifest = b.bench, b.manifest
    suite = bench["suite"]
    cap = bench["max_episodes"]
    rows = [
        ("vsgrasp version", bench["vsgrasp_version"]),
        ("suite", f"{suite['name']} version {suite['version']}"),
        ("suite hash", suite["hash"]),
        ("suite file", str(manifest["suite"].get("file", ""))),
        ("split", bench["split"]),
        ("episodes", f"capped at {cap} per cell: NOT the suite's score" if bench["capped"]
         else "the suite's own (not capped)"),
        ("controllers", ", ".join(b.controllers)),
        ("GL renderer", _gl_renderers(b)),
        ("CPU", manifest["cpu"]),
    ]
    for key, label in (("host", "host"), ("start_time", "started"), ("command_line", "command line"),
                       ("shard", "shard")):
        if manifest.get(key) not in (None, ""):
            rows.append((label, str(manifest[key])))
    resumes = manifest.get("resumes")
    if isinstance(resumes, list) and resumes:
        rows.append(("resumed", f"{len(resumes)} times"))
    rows.append(("statistics", json.dumps(bench["statistics"], separators=(", ", ": "))))
    return rows


def _context(b: BenchFolder, copier: _Copier) -> Dict[str, Any]:
    bench = b.bench
    stats = bench["statistics"]
    scores = [{"controller": c, "score": bench["controllers"][c]["score"]["mean"],
               "score_ci": bench["controllers"][c]["score"]["ci95"],
               "iqm": bench["controllers"][c]["iqm"]["mean"], "iqm_ci": bench["controllers"][c]["iqm"]["ci95"]}
              for c in b.controllers]
    pairs = [{"a": p["a"], "b": p["b"], "difference": p["difference"]["mean"], "ci": p["difference"]["ci95"],
              "poi": p["probability_of_improvement"]["mean"], "poi_ci": p["probability_of_improvement"]["ci95"],
              "cells": [{"name": n, "difference": p["cells"][n]["difference"], "a_only": p["cells"][n]["a_only"],
                         "b_only": p["cells"][n]["b_only"], "p": p["cells"][n]["mcnemar_p"]} for n in b.cells]}
             for p in bench["pairs"]]
    examples = []
    for cell in bench["cells"]:
        name = cell["name"]
        rows = []
        for c in b.controllers:
            entry = bench["controllers"][c]["cells"][name]
            shown = []
            folder = os.path.basename(b.runs[c][name].path)  # the label as a folder name (firl_rule-paper)
            for kind in ("success", "failure"):
                e = b.runs[c][name].examples[kind]
                shown.append((kind, None if e is None else {
                    "index": e.index, "outcome": e.outcome, "reason": e.reason,
                    "fig7": copier.copy(e.fig7, name, folder, e), "plot": copier.copy(e.plot, name, folder, e),
                    "video": copier.copy(e.video, name, folder, e),
                    "no_fig7": "no servoing frame in this episode" if b.runs[c][name].fig7_recorded
                    else "the run was made without --fig7"}))
            rows.append({"controller": c, "successes": entry["successes"], "episodes": entry["episodes"],
                         "time_to_grasp": entry["median_time_to_grasp_s"],
                         "tracking_err": entry["median_tracking_err_px"], "examples": shown})
        examples.append({"name": name, "axis": cell["axis"], "controllers": rows})
    return {
        "suite": bench["suite"], "split": bench["split"], "capped": bench["capped"],
        "max_episodes": bench["max_episodes"], "controllers": b.controllers,
        "cells": [dict(c, sets=c.get("sets") or [], description=c.get("description", ""),
                       seed=c.get("seed", "")) for c in bench["cells"]],
        "confidence_pct": f"{100 * stats['confidence']:g}",
        "bootstrap_resamples": stats.get("bootstrap_resamples", "?"),
        "bootstrap_seed": stats.get("bootstrap_seed", "?"),
        "scores": scores, "pairs": pairs, "examples": examples, "provenance": _provenance(b),
        "vega_version": vega_bundle.vega_version() or "5",
    }


def write_report(out: str, b: BenchFolder) -> None:
    """report.html and report_files/ into the folder `out`."""
    files = os.path.join(out, FILES)
    os.makedirs(files)
    with open(os.path.join(files, "vega.js"), "w", encoding="utf-8") as f:
        f.write(vega_bundle.vega_script())
    with open(os.path.join(files, "charts.js"), "w", encoding="utf-8") as f:
        f.write("// the report's Vega specs (assets/report/chart_specs.py), one per <div data-chart>\n")
        f.write("window.VSGRASP_CHARTS = ")
        json.dump(chart_specs.all_specs(b), f, indent=1, ensure_ascii=False)
        f.write(";\n")
    for name in ("render.js", "report.css"):
        shutil.copyfile(os.path.join(HERE, name), os.path.join(files, name))
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(HERE), autoescape=True,
                             undefined=jinja2.StrictUndefined, trim_blocks=True, lstrip_blocks=True)
    env.filters.update(f3=_f3, signed=_signed, ci=_ci, pvalue=_pvalue, seconds=_seconds, pixels=_pixels)
    page = env.get_template("report.html.j2").render(**_context(b, _Copier(out)))
    with open(os.path.join(out, "report.html"), "w", encoding="utf-8") as f:
        f.write(page)


def publish(staging: str, folder: str) -> None:
    """Moves staging's report.html and report_files/ into folder, replacing an older report."""
    old = os.path.join(staging, "previous")
    os.makedirs(old)
    target = os.path.join(folder, FILES)
    if os.path.exists(target):
        os.rename(target, os.path.join(old, FILES))
    os.rename(os.path.join(staging, FILES), target)
    os.replace(os.path.join(staging, "report.html"), os.path.join(folder, "report.html"))


def main(argv: List[str]) -> int:
    if len(argv) != 2 or argv[1].startswith("-"):
        print(f"usage: {PROGRAM} DIR   (DIR: a folder vsgrasp bench wrote)", file=sys.stderr)
        return 2
    try:
        bench = load_bench_folder(argv[1])
    except BadInput as e:
        _fail(2, f"{e}; nothing written")
    try:
        vega_bundle.vega_script()
    except vega_bundle.MissingVega as e:
        _fail(1, f"{e}: install the Debian package libjs-vega (apt-get install libjs-vega)")
    staging = None
    try:
        staging = tempfile.mkdtemp(prefix=".report-", dir=bench.folder)
        write_report(staging, bench)
        publish(staging, bench.folder)
    except OSError as e:
        _fail(1, f"cannot write the report into {bench.folder}: {e}")
    finally:
        if staging:
            shutil.rmtree(staging, ignore_errors=True)
    print(os.path.join(bench.folder, "report.html"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
