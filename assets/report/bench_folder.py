"""Reading a bench folder (docs/bench.md): bench.json, bench_manifest.json and the cells' run folders, each
key checked before the page uses it. Bad input raises BadInput with one message that names the file, the
key and what is wrong."""

from __future__ import annotations

import json
import math
import os
import re
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional

BENCH_FORMAT = "vsgrasp-bench/1"
MANIFEST_FORMAT = "vsgrasp-bench-manifest/1"
NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.+-]*")  # cell and controller names: folder names


class BadInput(Exception):
    """The bench folder cannot be reported; the message names the file and the key."""


@dataclass
class Episode:
    """One example episode of a cell × controller: its results.jsonl line and its files (None if absent)."""

    index: int
    outcome: str
    reason: str
    folder: str  # absolute path of episode_NNNN
    fig7: Optional[str]
    plot: Optional[str]
    video: Optional[str]


@dataclass
class RunFolder:
    """A cell × controller's run folder: where it is and what the page shows of it."""

    path: str
    gl_renderer: str
    fig7_recorded: bool  # identity.fig7: the run was made with --fig7
    examples: Dict[str, Optional[Episode]] = field(default_factory=dict)  # "success" / "failure"


@dataclass
class BenchFolder:
    folder: str
    bench: Dict[str, Any]
    manifest: Dict[str, Any]
    cells: List[str]
    controllers: List[str]
    runs: Dict[str, Dict[str, RunFolder]]  # controller -> cell -> run folder


def _describe(value: Any) -> str:
    text = json.dumps(value)
    return text if len(text) <= 60 else text[:57] + "..."


class _Doc:
    """Typed look-ups in one JSON document; a wrong or missing key raises BadInput naming file and key."""

    def __init__(self, path: str, doc: Any):
        self.path = path
        self.doc = doc

    def fail(self, key: str, problem: str) -> BadInput:
        return BadInput(f"{self.path}: key {key}: {problem}")

    def get(self, node: Any, key: str, where: str, kind: str) -> Any:
        """node[key], checked to be of `kind`: str, int, number, bool, list, object, number-or-null,
        int-or-null, fraction (a number in [0, 1]) or interval ([low, high] fractions, low <= high)."""
        name = f"{where}.{key}" if where else key
        if not isinstance(node, dict) or key not in node:
            raise self.fail(name, "missing")
        value = node[key]
        is_number = isinstance(value, (int, float)) and not isinstance(value, bool)
        ok = {
            "str": isinstance(value, str) and value != "",
            "int": isinstance(value, int) and not isinstance(value, bool),
            "number": is_number and math.isfinite(value),
            "bool": isinstance(value, bool),
            "list": isinstance(value, list),
            "object": isinstance(value, dict),
            "number-or-null": value is None or (is_number and math.isfinite(value)),
            "int-or-null": value is None or (isinstance(value, int) and not isinstance(value, bool)),
            "fraction": is_number and 0.0 <= value <= 1.0,
        }.get(kind)
        if kind == "interval":
            ok = (isinstance(value, list) and len(value) == 2
                  and all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
                          for v in value) and value[0] <= value[1])
        if not ok:
            wanted = {"str": "a non-empty string", "int": "a whole number", "number": "a finite number",
                      "bool": "true or false", "list": "a list", "object": "an object",
                      "number-or-null": "a number or null", "int-or-null": "a whole number or null",
                      "fraction": "a number from 0 to 1",
                      "interval": "[low, high], two numbers with low <= high"}[kind]
            raise self.fail(name, f"{_describe(value)} is not {wanted}")
        return value


def _read_json(path: str, what: str) -> Any:
    if not os.path.isfile(path):
        raise BadInput(f"{path}: missing ({what})")
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except json.JSONDecodeError as e:
        raise BadInput(f"{path}: not valid JSON (line {e.lineno}, column {e.colno}: {e.msg})") from None
    except (OSError, UnicodeDecodeError) as e:
        raise BadInput(f"{path}: cannot be read ({e})") from None


def _check_header(d: _Doc, b: Dict[str, Any]) -> None:
    if d.get(b, "format", "", "str") != BENCH_FORMAT:
        raise d.fail("format", f"{_describe(b['format'])}, expected \"{BENCH_FORMAT}\"")
    suite = d.get(b, "suite", "", "object")
    for key, kind in (("name", "str"), ("version", "int"), ("hash", "str")):
        d.get(suite, key, "suite", kind)
    d.get(b, "split", "", "str")
    capped = d.get(b, "capped", "", "bool")
    cap = d.get(b, "max_episodes", "", "int-or-null")
    if capped != (cap is not None):
        raise d.fail("capped", f"{_describe(capped)} but max_episodes is {_describe(cap)}")
    d.get(b, "vsgrasp_version", "", "str")
    stats = d.get(b, "statistics", "", "object")
    d.get(stats, "confidence", "statistics", "fraction")


def _check_cells(d: _Doc, b: Dict[str, Any]) -> List[str]:
    cells = d.get(b, "cells", "", "list")
    if not cells:
        raise d.fail("cells", "empty: a bench has at least one cell")
    names: List[str] = []
    for i, cell in enumerate(cells):
        where = f"cells[{i}]"
        name = d.get(cell, "name", where, "str")
        if not NAME.fullmatch(name):
            raise d.fail(f"{where}.name", f"\"{name}\" is not a name (letters, digits, _ . + -)")
        if name in names:
            raise d.fail(f"{where}.name", f"\"{name}\" appears twice")
        names.append(name)
        for key in ("axis", "scenario"):
            d.get(cell, key, where, "str")
        d.get(cell, "episodes", where, "int")
        d.get(cell, "scenario_hash", where, "str")
    return names


def _check_controller_cell(d: _Doc, cell: Dict[str, Any], cw: str) -> None:
    episodes = d.get(cell, "episodes", cw, "int")
    successes = d.get(cell, "successes", cw, "int")
    if not 0 <= successes <= episodes:
        raise d.fail(f"{cw}.successes", f"{successes} is not from 0 to episodes ({episodes})")
    rate = d.get(cell, "success_rate", cw, "fraction")
    if episodes and abs(rate - successes / episodes) > 1e-9:
        raise d.fail(f"{cw}.success_rate", f"{rate} is not successes / episodes = {successes}/{episodes}")
    low, high = d.get(cell, "wilson95", cw, "interval")
    if not 0.0 <= low <= rate <= high <= 1.0:
        raise d.fail(f"{cw}.wilson95", f"{_describe([low, high])} does not hold success_rate {rate}")
    outcomes = d.get(cell, "outcomes", cw, "object")
    for outcome in outcomes:
        d.get(outcomes, outcome, f"{cw}.outcomes", "int")
    if sum(outcomes.values()) != episodes:
        raise d.fail(f"{cw}.outcomes", f"the counts add up to {sum(outcomes.values())}, not episodes ({episodes})")
    if outcomes.get("success", 0) != successes:
        raise d.fail(f"{cw}.outcomes.success", f"{outcomes.get('success', 0)} is not successes ({successes})")
    d.get(cell, "median_time_to_grasp_s", cw, "number-or-null")
    d.get(cell, "median_tracking_err_px", cw, "number-or-null")
    d.get(cell, "run_folder", cw, "str")
    d.get(cell, "scenario_hash", cw, "str")
    d.get(cell, "seed", cw, "int")
    examples = d.get(cell, "examples", cw, "object")
    for kind in ("success", "failure"):
        d.get(examples, kind, f"{cw}.examples", "int-or-null")


def _check_controllers(d: _Doc, b: Dict[str, Any], names: List[str]) -> Dict[str, Any]:
    controllers = d.get(b, "controllers", "", "object")
    if not controllers:
        raise d.fail("controllers", "empty: a bench has at least one controller")
    for c, entry in controllers.items():
        where = f"controllers.{c}"
        if not c.strip():  # a label: a name and its options (firl:rule=paper)
            raise d.fail(where, "an empty controller label")
        for key in ("score", "iqm"):
            d.get(d.get(entry, key, where, "object"), "mean", f"{where}.{key}", "number")
            d.get(entry[key], "ci95", f"{where}.{key}", "interval")
        for i, point in enumerate(d.get(entry, "profile", where, "list")):
            d.get(point, "tau", f"{where}.profile[{i}]", "number")
            d.get(point, "fraction", f"{where}.profile[{i}]", "fraction")
        per_cell = d.get(entry, "cells", where, "object")
        for name in names:
            _check_controller_cell(d, d.get(per_cell, name, f"{where}.cells", "object"), f"{where}.cells.{name}")
    return controllers


def _check_pairs(d: _Doc, b: Dict[str, Any], names: List[str], controllers: Dict[str, Any]) -> None:
    for i, pair in enumerate(d.get(b, "pairs", "", "list")):
        where = f"pairs[{i}]"
        for key in ("a", "b"):
            if d.get(pair, key, where, "str") not in controllers:
                raise d.fail(f"{where}.{key}", f"\"{pair[key]}\" is not one of controllers")
        d.get(d.get(pair, "difference", where, "object"), "mean", f"{where}.difference", "number")
        d.get(pair["difference"], "ci95", f"{where}.difference", "interval")
        poi = d.get(pair, "probability_of_improvement", where, "object")
        d.get(poi, "mean", f"{where}.probability_of_improvement", "fraction")
        d.get(poi, "ci95", f"{where}.probability_of_improvement", "interval")
        per_cell = d.get(pair, "cells", where, "object")
        for name in names:
            cw = f"{where}.cells.{name}"
            cell = d.get(per_cell, name, f"{where}.cells", "object")
            d.get(cell, "difference", cw, "number")
            d.get(cell, "a_only", cw, "int")
            d.get(cell, "b_only", cw, "int")
            d.get(cell, "mcnemar_p", cw, "fraction")


def _check_bench(d: _Doc) -> tuple:
    b = d.doc
    if not isinstance(b, dict):
        raise BadInput(f"{d.path}: not a JSON object")
    _check_header(d, b)
    names = _check_cells(d, b)
    controllers = _check_controllers(d, b, names)
    _check_pairs(d, b, names, controllers)
    return names, list(controllers)


def _check_manifest(d: _Doc, bench: Dict[str, Any], bench_path: str, controllers: List[str]) -> List[str]:
    m = d.doc
    if not isinstance(m, dict):
        raise BadInput(f"{d.path}: not a JSON object")
    if d.get(m, "format", "", "str") != MANIFEST_FORMAT:
        raise d.fail("format", f"{_describe(m['format'])}, expected \"{MANIFEST_FORMAT}\"")
    suite = d.get(m, "suite", "", "object")
    for key in ("name", "version", "hash"):
        d.get(suite, key, "suite", "int" if key == "version" else "str")
        if suite[key] != bench["suite"][key]:
            raise d.fail(f"suite.{key}", f"{_describe(suite[key])}, but {bench_path} has "
                         f"{_describe(bench['suite'][key])}: the two files are of different benches")
    if d.get(m, "split", "", "str") != bench["split"]:
        raise d.fail("split", f"{_describe(m['split'])}, but {bench_path} has {_describe(bench['split'])}")
    order = d.get(m, "controllers", "", "list")
    if sorted(map(str, order)) != sorted(controllers) or len(set(order)) != len(order):
        raise d.fail("controllers", f"{_describe(order)} are not the controllers of {bench_path} "
                     f"({_describe(controllers)})")
    d.get(m, "vsgrasp_version", "", "str")
    d.get(m, "cpu", "", "str")
    return [str(c) for c in order]


def _episode(run_path: str, results: Dict[int, Dict[str, Any]], index: Optional[int], kind: str,
             bench_path: str, key: str) -> Optional[Episode]:
    if index is None:
        return None
    results_path = os.path.join(run_path, "results.jsonl")
    if index not in results:
        raise BadInput(f"{bench_path}: key {key}: episode {index} is not in {results_path}")
    line = results[index]
    if bool(line.get("success")) != (kind == "success"):
        raise BadInput(f"{bench_path}: key {key}: episode {index} of {results_path} is "
                       f"{'a success' if line.get('success') else 'not a success'}")
    folder = os.path.join(run_path, f"episode_{index:04d}")

    def present(name: str) -> Optional[str]:
        path = os.path.join(folder, name)
        return path if os.path.isfile(path) and os.path.getsize(path) > 0 else None

    return Episode(index, str(line.get("outcome", "")), str(line.get("reason", "")), folder,
                   present("fig7.png"), present("plot.png"), present("eye.mp4"))


def _read_results(path: str) -> Dict[int, Dict[str, Any]]:
    if not os.path.isfile(path):
        raise BadInput(f"{path}: missing (a run folder's episodes)")
    results: Dict[int, Dict[str, Any]] = {}
    with open(path, encoding="utf-8") as f:
        for number, text in enumerate(f, 1):
            if not text.strip():
                continue
            try:
                line = json.loads(text)
            except json.JSONDecodeError as e:
                raise BadInput(f"{path}: line {number} is not valid JSON ({e.msg})") from None
            if not isinstance(line, dict) or not isinstance(line.get("episode"), int):
                raise BadInput(f"{path}: line {number}: key episode: missing or not a whole number")
            results[line["episode"]] = line
    return results


def _run_folder(folder: str, bench_path: str, controller: str, cell: Dict[str, Any],
                entry: Dict[str, Any], suite_hash: str) -> RunFolder:
    key = f"controllers.{controller}.cells.{cell['name']}"
    relative = entry["run_folder"]
    path = os.path.normpath(os.path.join(folder, relative))
    if os.path.isabs(relative) or not path.startswith(os.path.normpath(folder) + os.sep):
        raise BadInput(f"{bench_path}: key {key}.run_folder: \"{relative}\" is not a folder inside {folder}")
    if not os.path.isdir(path):
        raise BadInput(f"{bench_path}: key {key}.run_folder: {path} does not exist")
    manifest_path = os.path.join(path, "manifest.json")
    d = _Doc(manifest_path, _read_json(manifest_path, "a run folder's manifest"))
    identity = d.get(d.doc, "identity", "", "object")
    # a bench's run folder names its suite, cell and controller; its identity, the scenario and seed it ran
    named = d.get(d.doc, "bench", "", "object")
    hash_found = d.get(d.get(named, "suite", "bench", "object"), "hash", "bench.suite", "str")
    if hash_found != suite_hash:
        raise d.fail("bench.suite.hash", f"\"{hash_found}\", but {bench_path} has \"{suite_hash}\": "
                     "the run is of another suite")
    for name, wanted in (("cell", cell["name"]), ("controller", controller)):
        if d.get(named, name, "bench", "str") != wanted:
            raise d.fail(f"bench.{name}", f"\"{named[name]}\", but the folder is {bench_path}'s run of "
                         f"{cell['name']} x {controller}")
    if d.get(identity, "scenario_hash", "identity", "str") != entry["scenario_hash"]:
        raise d.fail("identity.scenario_hash", f"\"{identity['scenario_hash']}\", but {bench_path} has "
                     f"\"{entry['scenario_hash']}\" for {key}: the run is of another scenario")
    if identity.get("seed") != entry["seed"]:
        raise d.fail("identity.seed", f"{_describe(identity.get('seed'))}, but {bench_path} has {entry['seed']} "
                     f"for {key}: the run is of other episodes")
    renderer = d.get(d.get(d.doc, "gl", "", "object"), "gl_renderer", "gl", "str")
    results = _read_results(os.path.join(path, "results.jsonl"))
    run = RunFolder(path, renderer, identity.get("fig7") is True)
    for kind in ("success", "failure"):
        run.examples[kind] = _episode(path, results, entry["examples"][kind], kind, bench_path,
                                      f"{key}.examples.{kind}")
    return run


def load_bench_folder(folder: str) -> BenchFolder:
    """The bench folder's contents, every key the report uses checked; raises BadInput."""
    folder = os.path.abspath(folder)
    if not os.path.isdir(folder):
        raise BadInput(f"{folder}: not a folder (give the --out folder of vsgrasp bench)")
    bench_path = os.path.join(folder, "bench.json")
    bench_doc = _Doc(bench_path, _read_json(bench_path, "vsgrasp bench writes it at the end; is the bench finished?"))
    cells, controllers = _check_bench(bench_doc)
    bench = bench_doc.doc
    manifest_path = os.path.join(folder, "bench_manifest.json")
    manifest_doc = _Doc(manifest_path, _read_json(manifest_path, "vsgrasp bench writes it first"))
    order = _check_manifest(manifest_doc, bench, bench_path, controllers)
    runs: Dict[str, Dict[str, RunFolder]] = {}
    for controller in order:
        runs[controller] = {}
        for cell in bench["cells"]:
            entry = bench["controllers"][controller]["cells"][cell["name"]]
            runs[controller][cell["name"]] = _run_folder(folder, bench_path, controller, cell, entry,
                                                         bench["suite"]["hash"])
    return BenchFolder(folder, bench, manifest_doc.doc, cells, order, runs)
