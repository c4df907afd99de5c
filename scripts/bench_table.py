#!/usr/bin/env python3
"""The score table of a bench folder (docs/bench.md) in Markdown: per controller the score and IQM with
their 95 % intervals and the cells it grasps in at least 90 % of the episodes, then per pair the paired
difference with its interval and the cells where McNemar's p < 0.05; under it the suite (name, version,
hash), the split and the vsgrasp version, read from bench.json. --splice FILE writes the table into FILE
between the lines `<!-- bench table: ... -->` and `<!-- end bench table -->` instead of printing it.
--order A,B,... lists the controllers in that order (the others after them); --pair A B (repeatable) shows
only those pairs (every pair otherwise), in the order given. --cells prints instead the episodes grasped per
cell x controller, with the most frequent failure where there is one.

    python3 scripts/bench_table.py out/bench-v1 [--splice README.md] [--order oracle,ibvs] [--pair ibvs firl]
"""

import argparse
import json
import os
import sys

BEGIN = "<!-- bench table:"
END = "<!-- end bench table -->"


def fail(message):
    print(f"bench_table.py: {message}", file=sys.stderr)
    sys.exit(2)


def load(folder):
    path = os.path.join(folder, "bench.json")
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{path}: {e} (give a bench folder that `vsgrasp bench` finished)")


def interval(estimate, signed=False):
    fmt = "{:+.3f}" if signed else "{:.3f}"
    low, high = estimate["ci95"]
    return f"{fmt.format(estimate['mean'])} [{fmt.format(low)}, {fmt.format(high)}]"


def ordered(bench, order):
    labels = list(bench["controllers"])
    for label in order:
        if label not in labels:
            fail(f"--order: no controller {label!r} in bench.json (it has {', '.join(labels)})")
    return order + [label for label in labels if label not in order]


def chosen_pairs(bench, wanted):
    if not wanted:
        return bench["pairs"]
    by_names = {(p["a"], p["b"]): (p, 1) for p in bench["pairs"]}
    by_names.update({(p["b"], p["a"]): (p, -1) for p in bench["pairs"]})
    out = []
    for a, b in wanted:
        if (a, b) not in by_names:
            fail(f"--pair {a} {b}: no such pair in bench.json (its controllers: {', '.join(bench['controllers'])})")
        pair, sign = by_names[(a, b)]
        out.append(pair if sign > 0 else flipped(pair))
    return out


def flipped(pair):
    """The pair as b - a: differences negated, a's and b's episodes swapped, intervals reversed."""
    neg = lambda e: {"mean": 0.0 - e["mean"], "ci95": [0.0 - e["ci95"][1], 0.0 - e["ci95"][0]]}  # no -0.0
    cells = {n: dict(c, difference=0.0 - c["difference"], a_only=c["b_only"], b_only=c["a_only"])
             for n, c in pair["cells"].items()}
    poi = pair["probability_of_improvement"]
    return dict(pair, a=pair["b"], b=pair["a"], cells=cells, difference=neg(pair["difference"]),
                probability_of_improvement={"mean": 1 - poi["mean"], "ci95": [1 - poi["ci95"][1], 1 - poi["ci95"][0]]})


def table(bench, order=(), pairs=()):
    cells = [c["name"] for c in bench["cells"]]
    lines = ["| controller | score (95 % CI) | IQM (95 % CI) | cells ≥ 90 % |", "|---|---|---|---|"]
    for label in ordered(bench, list(order)):
        c = bench["controllers"][label]
        good = sum(c["cells"][n]["success_rate"] >= 0.9 for n in cells)
        lines.append(f"| {label} | {interval(c['score'])} | {interval(c['iqm'])} | {good} / {len(cells)} |")
    lines += ["", "| a − b | difference (95 % CI) | cells a better, p < 0.05 | cells b better, p < 0.05 | "
              "lowest McNemar p |", "|---|---|---|---|---|"]
    for p in chosen_pairs(bench, pairs):
        better_a = [n for n in cells if p["cells"][n]["mcnemar_p"] < 0.05 and p["cells"][n]["difference"] > 0]
        better_b = [n for n in cells if p["cells"][n]["mcnemar_p"] < 0.05 and p["cells"][n]["difference"] < 0]
        split = [n for n in cells if p["cells"][n]["a_only"] + p["cells"][n]["b_only"] > 0]
        discordant = sum(p["cells"][n]["a_only"] + p["cells"][n]["b_only"] for n in cells)
        if split:
            lowest = min(split, key=lambda n: p["cells"][n]["mcnemar_p"])
            lowest_text = (f"{p['cells'][lowest]['mcnemar_p']:.3g} ({lowest}; {discordant} discordant episodes "
                           f"in {len(split)} cells)")
        else:
            lowest_text = "– (no discordant episode)"
        lines.append(f"| {p['a']} − {p['b']} | {interval(p['difference'], True)} | "
                     f"{', '.join(better_a) or '–'} | {', '.join(better_b) or '–'} | {lowest_text} |")
    episodes = sorted({c["episodes"] for c in bench["cells"]})
    suite = bench["suite"]
    lines += ["", f"{suite['name']} version {suite['version']} (suite hash {suite['hash']}), {bench['split']} split, "
              f"{'/'.join(map(str, episodes))} episodes a cell, {len(cells)} cells"
              f"{' — CAPPED, not the suite score' if bench['capped'] else ''}; vsgrasp {bench['vsgrasp_version']}."]
    return lines


def cells_table(bench, order=()):
    labels = ordered(bench, list(order))
    lines = ["| cell | " + " | ".join(labels) + " |", "|---" * (len(labels) + 1) + "|"]
    for cell in bench["cells"]:
        row = []
        for label in labels:
            c = bench["controllers"][label]["cells"][cell["name"]]
            failures = {k: v for k, v in c["outcomes"].items() if k != "success"}
            worst = max(failures, key=failures.get) if failures else ""
            row.append(f"{c['successes']}/{c['episodes']}" + (f" ({failures[worst]} {worst})" if worst else ""))
        lines.append(f"| {cell['name']} | " + " | ".join(row) + " |")
    return lines


def splice(path, block, generator):
    with open(path) as f:
        text = f.read().split("\n")
    starts = [i for i, line in enumerate(text) if line.startswith(BEGIN)]
    ends = [i for i, line in enumerate(text) if line.strip() == END]
    if len(starts) != 1 or len(ends) != 1 or ends[0] < starts[0]:
        fail(f"{path}: expected one line starting '{BEGIN}' and, below it, one '{END}'")
    text[starts[0]:ends[0] + 1] = [f"{BEGIN} generated by {generator}; do not edit -->", *block, END]
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(text))
    os.replace(path + ".tmp", path)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("folder", help="a bench folder (holds bench.json)")
    p.add_argument("--splice", metavar="FILE", help="write the table into FILE between the bench-table markers")
    p.add_argument("--generator", default="python3 scripts/bench_table.py", help="named in the first marker")
    p.add_argument("--order", default="", help="controllers to list first, comma-separated")
    p.add_argument("--pair", nargs=2, action="append", default=[], metavar=("A", "B"),
                   help="show the pair A - B (repeatable; default: every pair)")
    p.add_argument("--cells", action="store_true", help="the episodes grasped per cell x controller instead")
    a = p.parse_args()
    order = [x for x in a.order.split(",") if x]
    lines = cells_table(load(a.folder), order) if a.cells else table(load(a.folder), order, a.pair)
    if a.splice:
        options = (f" --order {a.order}" if order else "") + "".join(f" --pair {x} {y}" for x, y in a.pair)
        splice(a.splice, lines, f"{a.generator} {a.folder}{options}")
    else:
        print("\n".join(lines))


if __name__ == "__main__":
    main()
