"""A small bench folder for the report's tests (docs/bench.md's layout and bench.json schema): the real
`vsgrasp run` for 2 cells × 2 controllers × 2 episodes, and bench.json / bench_manifest.json computed
from those run folders with simple statistics (bench_statistics below). `vsgrasp bench` writes the same
layout; when it exists, make_bench_fixture's body becomes one call of it.

    python3 make_bench_fixture.py OUT [--cli build/runs/vsgrasp] [--source .]
"""

from __future__ import annotations

import argparse
import datetime
import hashlib
import json
import math
import os
import platform
import random
import subprocess
import sys
from typing import Any, Dict, List, Sequence

SUITE = {"name": "report-fixture", "version": 1}
SPLIT = "test"
CONTROLLERS = ["ibvs", "still"]
EPISODES = 2
# name, axis, description, sets; both on paper.yaml with short episodes, so that `still` times out quickly
# and (in base, with seed 1001) one of the two ibvs episodes runs out of time during its hold
CELLS = [
    ("base", "base", "paper.yaml, its own cube speed, 8.5 s episodes", ["episode_timeout_s=8.5"]),
    ("fast", "speed", "paper.yaml at 4 cm/s", ["episode_timeout_s=10", "motion.speed_mps=0.04"]),
]
VIDEO = {("base", "ibvs")}  # the run folders that also get eye.mp4 (--video)
THRESHOLDS = [round(0.1 * i, 10) for i in range(11)]
RESAMPLES, BOOTSTRAP_SEED = 500, 1


def run_cells(out: str, cli: str, source: str) -> None:
    """`vsgrasp run` for every cell × controller into out/cells/<cell>/<controller>/."""
    scenario = os.path.join(source, "assets", "scenarios", "paper.yaml")
    for seed, (cell, _, _, sets) in enumerate(CELLS, 1001):
        for controller in CONTROLLERS:
            argv = [cli, "run", "--controller", controller, "--scenario", scenario, "--episodes", str(EPISODES),
                    "--seed", str(seed), "--fig7", "--quiet", "--out", os.path.join(out, "cells", cell, controller)]
            for s in sets:
                argv += ["--set", s]
            if (cell, controller) in VIDEO:
                argv.append("--video")
            subprocess.run(argv, check=True)


def _wilson(successes: int, n: int, z: float = 1.959963984540054) -> List[float]:
    if n == 0:
        return [0.0, 1.0]
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return [max(0.0, centre - half), min(1.0, centre + half)]


def _iqm(values: Sequence[float]) -> float:
    """Interquartile mean: the mean of the middle half (the whole list when it is shorter than 4)."""
    ordered = sorted(values)
    cut = len(ordered) // 4
    middle = ordered[cut:len(ordered) - cut] or ordered
    return sum(middle) / len(middle)


def _percentiles(samples: List[float]) -> List[float]:
    ordered = sorted(samples)
    return [ordered[int(0.025 * (len(ordered) - 1))], ordered[int(math.ceil(0.975 * (len(ordered) - 1)))]]


def _mcnemar_p(a_only: int, b_only: int) -> float:
    """Exact two-sided McNemar test: the binomial(a_only + b_only, 1/2) tail, doubled."""
    n, k = a_only + b_only, min(a_only, b_only)
    if n == 0:
        return 1.0
    tail = sum(math.comb(n, i) for i in range(k + 1)) / 2**n
    return min(1.0, 2 * tail)


def bench_statistics(out: str, cell_meta: List[Dict[str, Any]], controllers: List[str]) -> Dict[str, Any]:
    """bench.json's controllers and pairs from the run folders' results.jsonl: success per episode, the
    score as the mean success rate over cells with a percentile bootstrap over episodes within cells."""
    success: Dict[str, Dict[str, List[bool]]] = {}
    entries: Dict[str, Any] = {}
    rng = random.Random(BOOTSTRAP_SEED)
    draws = [{c["name"]: [rng.randrange(c["episodes"]) for _ in range(c["episodes"])] for c in cell_meta}
             for _ in range(RESAMPLES)]
    for controller in controllers:
        success[controller] = {}
        cells: Dict[str, Any] = {}
        for meta in cell_meta:
            folder = os.path.join("cells", meta["name"], controller)
            with open(os.path.join(out, folder, "results.jsonl")) as f:
                lines = [json.loads(line) for line in f if line.strip()]
            with open(os.path.join(out, folder, "summary.json")) as f:
                summary = json.load(f)
            ok = [bool(line["success"]) for line in lines]
            success[controller][meta["name"]] = ok
            outcomes: Dict[str, int] = {}
            for line in lines:
                outcomes[line["outcome"]] = outcomes.get(line["outcome"], 0) + 1
            first = {kind: next((line["episode"] for line in lines if line["success"] == (kind == "success")), None)
                     for kind in ("success", "failure")}
            cells[meta["name"]] = {
                "episodes": len(ok), "successes": sum(ok), "success_rate": sum(ok) / len(ok),
                "wilson95": _wilson(sum(ok), len(ok)), "outcomes": outcomes,
                "median_time_to_grasp_s": summary.get("median_time_to_grasp_s"),
                "median_tracking_err_px": summary.get("median_tracking_err_px"),
                "run_folder": folder, "examples": first}
        rates = [cells[m["name"]]["success_rate"] for m in cell_meta]
        boot_mean, boot_iqm = [], []
        for draw in draws:
            resampled = [sum(success[controller][name][i] for i in idx) / len(idx) for name, idx in draw.items()]
            boot_mean.append(sum(resampled) / len(resampled))
            boot_iqm.append(_iqm(resampled))
        entries[controller] = {
            "score": {"mean": sum(rates) / len(rates), "ci95": _percentiles(boot_mean)},
            "iqm": {"mean": _iqm(rates), "ci95": _percentiles(boot_iqm)},
            "profile": [{"tau": t, "fraction": sum(r >= t for r in rates) / len(rates)} for t in THRESHOLDS],
            "cells": cells}
    pairs = []
    for i, a in enumerate(controllers):
        for b in controllers[i + 1:]:
            per_cell, diffs = {}, []
            for meta in cell_meta:
                sa, sb = success[a][meta["name"]], success[b][meta["name"]]
                a_only = sum(x and not y for x, y in zip(sa, sb))
                b_only = sum(y and not x for x, y in zip(sa, sb))
                diff = (sum(sa) - sum(sb)) / len(sa)
                diffs.append(diff)
                per_cell[meta["name"]] = {"difference": diff, "a_only": a_only, "b_only": b_only,
                                          "mcnemar_p": _mcnemar_p(a_only, b_only)}
            boot = []
            for draw in draws:
                d = [sum(success[a][n][k] - success[b][n][k] for k in idx) / len(idx) for n, idx in draw.items()]
                boot.append(sum(d) / len(d))
            improvement = [1.0 if x > y else 0.5 if x == y else 0.0
                           for m in cell_meta for x, y in zip(success[a][m["name"]], success[b][m["name"]])]
            pairs.append({"a": a, "b": b, "cells": per_cell,
                          "difference": {"mean": sum(diffs) / len(diffs), "ci95": _percentiles(boot)},
                          "probability_of_improvement": sum(improvement) / len(improvement)})
    return {"controllers": entries, "pairs": pairs}


def write_bench_files(out: str, source: str, cli: str) -> None:
    """bench_manifest.json and bench.json for the run folders under out/cells."""
    cell_meta = []
    for seed, (name, axis, description, sets) in enumerate(CELLS, 1001):
        with open(os.path.join(out, "cells", name, CONTROLLERS[0], "manifest.json")) as f:
            identity = json.load(f)["identity"]
        cell_meta.append({"name": name, "axis": axis, "description": description,
                          "scenario": "assets/scenarios/paper.yaml", "sets": sets, "episodes": EPISODES,
                          "seed": seed, "scenario_hash": identity["scenario_hash"]})
    suite_hash = hashlib.sha256(json.dumps(cell_meta, sort_keys=True).encode()).hexdigest()[:16]
    suite = dict(SUITE, hash=suite_hash)
    version = subprocess.run([cli, "--version"], capture_output=True, text=True, check=True).stdout.split()[1]
    cpu = platform.processor() or platform.machine()
    if os.path.exists("/proc/cpuinfo"):
        with open("/proc/cpuinfo") as f:
            cpu = next((line.split(":", 1)[1].strip() for line in f if line.startswith("model name")), cpu)
    manifest = {"format": "vsgrasp-bench-manifest/1", "suite": dict(suite, file="(report test fixture)"),
                "split": SPLIT, "controllers": CONTROLLERS, "max_episodes": None, "shard": None,
                "vsgrasp_version": version, "command_line": " ".join(sys.argv),
                "start_time": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
                "host": platform.node(), "cpu": cpu, "resumes": []}
    bench = {"format": "vsgrasp-bench/1", "suite": suite, "split": SPLIT, "capped": False, "max_episodes": None,
             "vsgrasp_version": version,
             "statistics": {"confidence": 0.95, "bootstrap_resamples": RESAMPLES, "bootstrap_seed": BOOTSTRAP_SEED,
                            "profile_thresholds": THRESHOLDS},
             "cells": cell_meta}
    bench.update(bench_statistics(out, cell_meta, CONTROLLERS))
    for name, doc in (("bench_manifest.json", manifest), ("bench.json", bench)):
        with open(os.path.join(out, name), "w") as f:
            json.dump(doc, f, indent=1)
            f.write("\n")


def make_bench_fixture(out: str, cli: str, source: str) -> None:
    """The whole fixture folder: run folders, then the two bench files."""
    os.makedirs(out, exist_ok=True)
    run_cells(out, cli, source)
    write_bench_files(out, source, cli)


def main() -> None:
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out")
    parser.add_argument("--cli", default=os.environ.get("VSGRASP_CLI", "build/runs/vsgrasp"))
    parser.add_argument("--source",
                        default=os.environ.get("VSGRASP_SOURCE_DIR", os.path.dirname(os.path.dirname(here))))
    args = parser.parse_args()
    make_bench_fixture(args.out, args.cli, args.source)


if __name__ == "__main__":
    main()
