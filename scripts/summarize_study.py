#!/usr/bin/env python3
"""The paper-rule study's table (scripts/paper_rule_study.sh): one row per setting and training seed, then
the mean over the seeds per setting, from each training's summary.json and held_out.csv: grasps in
training, held-out mean e (eq. 14, net frozen) of the initial and the final net, their ratio, and the
held-out grasp rate of the final net."""
import csv
import json
import os
import sys


def rows_of(folder):
    with open(os.path.join(folder, "held_out.csv")) as f:
        return list(csv.DictReader(f))


def main(root):
    table = {}
    for setting in sorted(os.listdir(root)):
        sdir = os.path.join(root, setting)
        if not os.path.isdir(sdir):
            continue
        for run in sorted(os.listdir(sdir)):
            folder = os.path.join(sdir, run)
            if not os.path.exists(os.path.join(folder, "summary.json")):
                continue
            with open(os.path.join(folder, "summary.json")) as f:
                s = json.load(f)
            with open(os.path.join(folder, "results.jsonl")) as f:
                grasped = sum(1 for line in f if json.loads(line).get("success"))
            held = rows_of(folder)
            first, last = held[0], held[-1]
            e0, e1 = float(first["mean_e_px"]), float(last["mean_e_px"])
            table.setdefault(setting, []).append({
                "seed": s["identity"]["seed"], "episodes": s["identity"]["episodes"], "grasped": grasped,
                "e0": e0, "e1": e1, "ratio": e1 / e0 if e0 > 0 else float("nan"),
                "held_grasped": int(last["grasped"]), "held_episodes": int(last["episodes"]),
                "sets": " ".join(s.get("sets", [])) or "(defaults)", "rule": s["identity"]["rule"]})
    print("| setting | rule | overrides | seed | grasped in training | held-out e, initial net | held-out e, final net | final / initial | held-out grasped, final net |")
    print("|---|---|---|---|---|---|---|---|---|")
    for setting, runs in table.items():
        for r in runs:
            print(f"| {setting} | {r['rule']} | `{r['sets']}` | {r['seed']} | {r['grasped']}/{r['episodes']} | "
                  f"{r['e0']:.2f} px | {r['e1']:.2f} px | {r['ratio']:.3f} | {r['held_grasped']}/{r['held_episodes']} |")
    print()
    print("| setting | trainings | grasped in training (all seeds) | held-out e, final net (mean) | final / initial (mean) | held-out grasped, final nets |")
    print("|---|---|---|---|---|---|")
    for setting, runs in table.items():
        n = len(runs)
        print(f"| {setting} | {n} | {sum(r['grasped'] for r in runs)}/{sum(r['episodes'] for r in runs)} | "
              f"{sum(r['e1'] for r in runs) / n:.2f} px | {sum(r['ratio'] for r in runs) / n:.3f} | "
              f"{sum(r['held_grasped'] for r in runs)}/{sum(r['held_episodes'] for r in runs)} |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/paper_rule_study")
