#!/usr/bin/env python3
"""Markdown tables of `vsgrasp run` folders.

Default: one row per folder: grasped, other outcomes, median time to grasp, median tracking error
(eq. 14), mean eq. (14) over all servoing frames (hand-over transients included), median share of
servoing frames driven by the net, control cost per camera frame (controller incl. the learner),
real-time factor.

--by-scenario: folders named SCENARIO_ROW (as scripts/compare_controllers.sh names them) become one row
per ROW with the grasped count and the median tracking error per SCENARIO, the row labelled by the
run's controller options (from manifest.json). --command CMD adds a line under the table with the
command and the vsgrasp version the runs' manifests record. --splice FILE writes the table into FILE
between the lines `<!-- results table: ... -->` and `<!-- end results table -->` instead of printing it.
"""
import argparse
import json
import os
import shlex
import sys

BEGIN = "<!-- results table:"
END = "<!-- end results table -->"
# options of `vsgrasp run` that say where and how much, not which controller
NOT_A_LABEL = {"--scenario", "--episodes", "--seed", "--out", "--jobs", "--first-episode"}
NOT_A_LABEL_FLAGS = {"--overwrite", "--quiet"}


def fail(message):
    print(f"summarize_runs: {message}", file=sys.stderr)
    sys.exit(2)


def fmt(v, unit=""):
    return "—" if v is None else f"{v:.2f}{unit}"


def per_frame_ms(timing):
    parts = timing.get("episodes_total", {})
    frames = parts.get("camera_frames", 0)
    return f"{1000 * parts.get('control_s', 0) / frames:.3f} ms" if frames else "—"


def load(d, name):
    with open(os.path.join(d, name)) as f:
        return json.load(f)


def per_run_table(dirs):
    lines = ["| run | grasped | other outcomes | median time to grasp | median tracking error | mean e, servo frames | net share | control per frame | RTF |",
             "|---|---|---|---|---|---|---|---|---|"]
    for d in dirs:
        try:
            s = load(d, "summary.json")
            t = load(d, "timing.json")
        except (OSError, ValueError) as e:
            lines.append(f"| {os.path.basename(d)} | (no summary: {e}) | | | | | | | |")
            continue
        other = ", ".join(f"{n} {k}" for k, n in sorted(s["outcomes"].items()) if k != "success") or "—"
        lines.append(f"| {os.path.basename(d)} | {s['successes']}/{s['episodes']} | {other} | "
                     f"{fmt(s.get('median_time_to_grasp_s'), ' s')} | {fmt(s.get('median_tracking_err_px'), ' px')} | "
                     f"{fmt(s.get('mean_servo_err_px'), ' px')} | {fmt(s.get('median_net_share'))} | {per_frame_ms(t)} | {t.get('real_time_factor', 0):.1f} |")
    return lines


def controller_label(manifest):
    """The run's controller options, e.g. `--controller firl --freeze`, and the IBVS law when the
    scenario chose another than the default."""
    words = manifest.get("command_line", [])
    words = shlex.split(words) if isinstance(words, str) else list(words)
    words = words[words.index("run") + 1:] if "run" in words else words[1:]
    args, skip = [], False
    for w in words:
        if skip:
            skip = False
        elif w.split("=")[0] in NOT_A_LABEL:
            skip = "=" not in w
        elif w not in NOT_A_LABEL_FLAGS:
            args.append(w)
    label = f"`{' '.join(args)}`"
    variant = manifest.get("scenario", {}).get("controller", {}).get("variant", "feedforward")
    if manifest.get("identity", {}).get("controller") == "ibvs" and "--predictor" not in args \
            and variant != "feedforward":
        label += f", `controller.variant: {variant}`"
    return label


def by_scenario_table(dirs):
    """Rows: the part of a folder's name after its scenario; columns: the scenarios, in order."""
    scenarios, rows, cells, versions, episodes = [], [], {}, set(), set()
    for d in dirs:
        scenario, _, row = os.path.basename(os.path.normpath(d)).partition("_")
        try:
            s, m = load(d, "summary.json"), load(d, "manifest.json")
        except (OSError, ValueError) as e:
            fail(f"{d}: no summary.json or manifest.json ({e}); run it to the end first")
        if scenario not in scenarios:
            scenarios.append(scenario)
        if row not in [r for r, _ in rows]:
            rows.append((row, controller_label(m)))
        cells[(scenario, row)] = s
        versions.add(m.get("versions", {}).get("vsgrasp", "unknown"))
        episodes.add(s["episodes"])
    head = "| controller | " + " | ".join(f"{sc}.yaml grasped | tracking error" for sc in scenarios) + " |"
    lines = [head, "|---|" + "---|---|" * len(scenarios)]
    for row, label in rows:
        out = []
        for sc in scenarios:
            s = cells.get((sc, row))
            out += ["", ""] if s is None else [f"{s['successes']}/{s['episodes']}",
                                                fmt(s.get("median_tracking_err_px"), " px")]
        lines.append(f"| {label} | " + " | ".join(out) + " |")
    return lines, sorted(versions), sorted(episodes)


def splice(path, block, generator):
    try:
        with open(path) as f:
            text = f.read().split("\n")
    except OSError as e:
        fail(f"{path}: cannot read it ({e.strerror}); name the README to write the table into")
    starts = [i for i, l in enumerate(text) if l.startswith(BEGIN)]
    ends = [i for i, l in enumerate(text) if l.strip() == END]
    if len(starts) != 1 or len(ends) != 1 or ends[0] < starts[0]:
        fail(f"{path}: expected one line starting '{BEGIN}' and, below it, one '{END}' "
             f"(found {len(starts)} and {len(ends)}); add them where the table goes")
    text[starts[0]:ends[0] + 1] = [f"{BEGIN} generated by {generator}; do not edit -->", *block, END]
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(text))
    os.replace(tmp, path)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("dirs", nargs="+", help="run folders (vsgrasp run --out DIR)")
    p.add_argument("--by-scenario", action="store_true", help="one row per controller, columns per scenario")
    p.add_argument("--command", help="the command that made the runs, written under the table with the version")
    p.add_argument("--splice", metavar="FILE", help="write the table into FILE between the results-table markers")
    p.add_argument("--generator", default="scripts/summarize_runs.py", help="named in the splice's first marker")
    a = p.parse_args()
    missing = [d for d in a.dirs if not os.path.isdir(d)]
    if a.by_scenario and missing:
        fail(f"no run folder {', '.join(missing)}; run it first "
             f"(bash scripts/compare_controllers.sh makes every folder the README's table needs)")
    dirs = [d for d in a.dirs if os.path.isdir(d)]
    if not a.by_scenario:
        lines = per_run_table(dirs)
    else:
        lines, versions, episodes = by_scenario_table(dirs)
        if a.command:
            n = "/".join(str(e) for e in episodes)
            lines += ["", f"{n} episodes per cell, the same episodes in every cell of a column: `{a.command}`, "
                          f"vsgrasp {', '.join(versions)}."]
    if a.splice:
        splice(a.splice, lines, a.generator)
    else:
        print("\n".join(lines))


if __name__ == "__main__":
    main()
