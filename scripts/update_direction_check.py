#!/usr/bin/env python3
"""Does a learning rule's update point downhill on the closed loop's error? (docs/firl.md "Why the paper
rule fails, measured".)

J(W) = eq. (14) pooled over every servoing frame of a fixed set of episodes, the net W frozen
(`vsgrasp run --controller firl --freeze`). For a base net W:
  1. each rule's update d: one training episode from W (`vsgrasp train --init W --episodes 1`), d = W' - W;
  2. the directional derivative of J along d/|d| and along K random unit directions, by central finite
     differences: g = (J(W + eps u) - J(W - eps u)) / (2 eps);
  3. the cosine of d with -grad J, estimated as -g_d / |grad J|, where |grad J|^2 = n * mean(g_u^2) over the
     random directions (n weights; E[(grad J . u)^2] = |grad J|^2 / n for a random unit u),
  and the change J(W + d) - J(W) the update itself makes.
BASE_WEIGHTS "untrained" is a fresh net as `vsgrasp train` starts one (output rows 0, the others N(0, 0.1^2)),
drawn here from --seed, in the shape of assets/firl/srv.weights.
Usage: update_direction_check.py BASE_WEIGHTS OUT [--episodes 8] [--seed 7100] [--random 12] [--eps 0.05]
"""
import argparse
import json
import math
import os
import random
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(os.environ.get("VSGRASP_BUILD_DIR", os.path.join(ROOT, "build")), "runs", "vsgrasp")
SCENARIO = os.path.join(ROOT, "assets", "scenarios", "paper.yaml")


def read_weights(path):
    """(header lines, matrix rows as lists of floats, trailer lines) of a weights file (format 2)."""
    lines = open(path).read().splitlines()
    start = next(i for i, l in enumerate(lines) if l.startswith("weights "))
    rows, cols = map(int, lines[start].split()[1:])
    w = [[float.fromhex(v) for v in lines[start + 1 + r].split()] for r in range(rows)]
    return lines[: start + 1], w, lines[start + 1 + rows:]


def write_weights(path, header, w, rule):
    header = [("rule " + rule) if l.startswith("rule ") else l for l in header]
    body = [" ".join(float.hex(v) for v in row) for row in w]
    with open(path, "w") as f:
        f.write("\n".join(header + body + ["end"]) + "\n")


def flat(w):
    return [v for row in w for v in row]


def shaped(v, like):
    cols = len(like[0])
    return [v[r * cols:(r + 1) * cols] for r in range(len(like))]


def run(args):
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("failed: " + " ".join(args) + "\n" + r.stderr[-2000:])


def closed_loop_error(weights, out, a):
    """J: eq. (14) pooled over the servoing frames of the frozen net's episodes."""
    run([BIN, "run", "--controller", "firl", "--freeze", "--weights", weights, "--scenario", SCENARIO,
         "--episodes", str(a.episodes), "--seed", str(a.seed), "--jobs", "2", "--out", out, "--overwrite"])
    total, frames = 0.0, 0
    for line in open(os.path.join(out, "results.jsonl")):
        r = json.loads(line)
        if r.get("mean_servo_err_px") is not None and r.get("learning_steps"):
            total += r["mean_servo_err_px"] * r["learning_steps"]
            frames += r["learning_steps"]
    return total / frames if frames else float("nan")


def parse_args():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("base")
    p.add_argument("out")
    p.add_argument("--episodes", type=int, default=8)
    p.add_argument("--seed", type=int, default=7100, help="the episodes of J")
    p.add_argument("--learn-seed", type=int, default=7200, help="the update episode's draw and noise")
    p.add_argument("--random", type=int, default=12)
    p.add_argument("--eps", type=float, default=0.05)
    return p.parse_args()


def base_weights(a):
    """The base net W: a weights file, or 'untrained' (srv.weights' shape, small random hidden rows)."""
    if a.base != "untrained":
        header, w, _ = read_weights(a.base)
        return header, w
    header, w, _ = read_weights(os.path.join(ROOT, "assets", "firl", "srv.weights"))
    draw = random.Random(a.seed + 1)
    outputs = int(next(l for l in header if l.startswith("n_outputs ")).split()[1])
    w = [[0.0 if r < outputs else draw.gauss(0, 0.1) for _ in row] for r, row in enumerate(w)]
    header = [("step_count 0" if l.startswith("step_count ") else
               "baseline 0x0.0p+0" if l.startswith("baseline ") else l) for l in header]
    return header, w


def update_directions(a, header, w, base):
    """Each rule's one-episode update d = W1 - W, and a.random random directions."""
    directions = {}
    for rule in ("srv", "paper"):
        init = os.path.join(a.out, f"base_{rule}.weights")
        write_weights(init, header, w, rule)
        run([BIN, "train", "--scenario", SCENARIO, "--rule", rule, "--init", init, "--episodes", "1", "--seed",
             str(a.learn_seed), "--eval-every", "0", "--out", os.path.join(a.out, f"update_{rule}"),
             "--overwrite"])
        _, w1, _ = read_weights(os.path.join(a.out, f"update_{rule}", "weights.ckpt"))
        directions[rule] = [x - y for x, y in zip(flat(w1), base)]
    rng = random.Random(a.seed)
    for k in range(a.random):
        directions[f"random_{k}"] = [rng.gauss(0, 1) for _ in range(len(base))]
    return directions


def print_table(j0, grad_norm, g_random, rows):
    print(f"J(W) = {j0:.3f} px over the frozen net's servoing frames; |grad J| ~ {grad_norm:.3g} px per unit "
          f"weight norm (from {len(g_random)} random directions, |g| median "
          f"{sorted(abs(g) for g in g_random)[len(g_random) // 2]:.3g})")
    print("| update | norm of d | dJ/d(step along d), px per unit | cosine with -grad J | J after the update |")
    print("|---|---|---|---|---|")
    for rule in ("srv", "paper"):
        r = rows[rule]
        print(f"| {rule} | {r['norm']:.3g} | {r['g']:.3g} | {r['cos_with_minus_grad']:.3f} | "
              f"{r['j_after_update']:.3f} px |")


def main():
    a = parse_args()
    os.makedirs(a.out, exist_ok=True)
    header, w = base_weights(a)
    base = flat(w)
    n = len(base)
    directions = update_directions(a, header, w, base)

    def j_at(v, name):
        path = os.path.join(a.out, name + ".weights")
        write_weights(path, header, shaped(v, w), "srv")
        return closed_loop_error(path, os.path.join(a.out, "run_" + name), a)

    j0 = j_at(base, "base")
    rows = {}
    for name, d in directions.items():
        norm = math.sqrt(sum(x * x for x in d))
        u = [x / norm for x in d]
        jp = j_at([b + a.eps * x for b, x in zip(base, u)], name + "_plus")
        jm = j_at([b - a.eps * x for b, x in zip(base, u)], name + "_minus")
        rows[name] = {"norm": norm, "g": (jp - jm) / (2 * a.eps), "j_plus": jp, "j_minus": jm}
        if not name.startswith("random"):
            rows[name]["j_after_update"] = j_at([b + x for b, x in zip(base, d)], name + "_step")
        print(name, rows[name], file=sys.stderr)
    g_random = [r["g"] for k, r in rows.items() if k.startswith("random")]
    grad_norm = math.sqrt(n * sum(g * g for g in g_random) / len(g_random))
    result = {"base": a.base, "J_base_px": j0, "n_weights": n, "eps": a.eps, "episodes": a.episodes,
              "seed": a.seed, "grad_norm_estimate": grad_norm, "directions": rows}
    for rule in ("srv", "paper"):
        rows[rule]["cos_with_minus_grad"] = -rows[rule]["g"] / grad_norm if grad_norm > 0 else float("nan")
    with open(os.path.join(a.out, "update_direction.json"), "w") as f:
        json.dump(result, f, indent=2)
    print_table(j0, grad_norm, g_random, rows)

if __name__ == "__main__":
    main()
