#!/usr/bin/env python3
"""Steps per second of vsgrasp.Env and vsgrasp.VectorEnv (N workers), summed over all environments.

For each observation mode (--modes, default rgb; a mode other than rgb is passed as obs_mode=M), one Env and
one VectorEnv per N in --workers step --steps times with random actions (action_space.sample(), seeded by
--seed), episodes restarting as they end (Env: reset(); VectorEnv: its autoreset). Prints one markdown table,
the 1 -> 2 worker scaling and the parent's per-step overhead: the parent's step() wall time minus the mean
of the workers' worker_step_s (their Env.step). --memory-steps K then steps the largest VectorEnv K times
and reports the resident memory of the parent and its workers (VmRSS) before and after. --json OUT writes
every figure.

Usage: PYTHONPATH=build/python python3 scripts/env_throughput.py [--steps 1000] [--modes rgb,...]
       [--workers 1,2,4] [--scenario assets/scenarios/paper.yaml] [--seed 1] [--view] [--memory-steps K]
       [--json OUT]
"""
import argparse
import json
import os
import platform
import sys
import time

import numpy as np

import vsgrasp

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WARMUP_STEPS = 10  # untimed: the first frames pay for the renderer's and the allocator's set-up


def mode_kwargs(mode):
    return {} if mode == "rgb" else {"obs_mode": mode}


def bench_env(scenario, mode, steps, seed):
    with vsgrasp.Env(scenario, **mode_kwargs(mode)) as env:
        env.action_space.seed(seed)
        env.reset(seed=seed)
        walls = []
        for i in range(WARMUP_STEPS + steps):
            start = time.perf_counter()
            _, _, terminated, truncated, _ = env.step(env.action_space.sample())
            if terminated or truncated:
                env.reset()
            if i >= WARMUP_STEPS:
                walls.append(time.perf_counter() - start)
    total = sum(walls)
    return {"mode": mode, "env": "Env", "num_envs": 1, "steps": steps, "wall_s": total,
            "steps_per_s": steps / total, "step_ms": 1e3 * total / steps, "worker_step_ms": None,
            "overhead_ms": None}


def bench_vector(scenario, mode, n, steps, seed, copy):
    with vsgrasp.VectorEnv(scenario, num_envs=n, copy=copy, **mode_kwargs(mode)) as envs:
        envs.action_space.seed(seed)
        envs.reset(seed=seed)
        walls, workers = [], []
        for i in range(WARMUP_STEPS + steps):
            actions = envs.action_space.sample()
            start = time.perf_counter()
            *_, infos = envs.step(actions)
            wall = time.perf_counter() - start
            if i >= WARMUP_STEPS:
                walls.append(wall)
                workers.append(float(np.mean(infos["worker_step_s"])))
    total = sum(walls)
    overhead = np.array(walls) - np.array(workers)
    return {"mode": mode, "env": "VectorEnv", "num_envs": n, "steps": steps, "wall_s": total,
            "steps_per_s": n * steps / total, "step_ms": 1e3 * total / steps,
            "worker_step_ms": 1e3 * float(np.mean(workers)), "overhead_ms": 1e3 * float(np.mean(overhead)),
            "overhead_p95_ms": 1e3 * float(np.percentile(overhead, 95))}


def rss_mb(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return 0.0


def resident(envs):
    workers = [rss_mb(pid) for pid in envs.worker_pids]
    return {"parent_mb": rss_mb(os.getpid()), "workers_mb": workers,
            "total_mb": rss_mb(os.getpid()) + sum(workers)}


def bench_memory(scenario, mode, n, steps, seed):
    with vsgrasp.VectorEnv(scenario, num_envs=n, **mode_kwargs(mode)) as envs:
        envs.action_space.seed(seed)
        envs.reset(seed=seed)
        for _ in range(WARMUP_STEPS):
            envs.step(envs.action_space.sample())
        start = resident(envs)
        for _ in range(steps):
            envs.step(envs.action_space.sample())
        end = resident(envs)
    return {"mode": mode, "num_envs": n, "steps": steps, "start": start, "end": end,
            "growth_mb": end["total_mb"] - start["total_mb"]}


def fmt(value, digits=2):
    return "-" if value is None else f"{value:.{digits}f}"


def table(rows):
    lines = ["| mode | environment | N | steps/s (all envs) | step ms | worker Env.step ms | parent overhead ms |",
             "|---|---|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['mode']} | {r['env']} | {r['num_envs']} | {r['steps_per_s']:.1f} | {fmt(r['step_ms'])} "
                     f"| {fmt(r['worker_step_ms'])} | {fmt(r['overhead_ms'])} |")
    return "\n".join(lines)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--scenario", default=os.path.join(ROOT, "assets", "scenarios", "paper.yaml"))
    parser.add_argument("--modes", default="rgb", help="comma-separated observation modes (default rgb)")
    parser.add_argument("--workers", default="1,2,4", help="the VectorEnv sizes N (default 1,2,4)")
    parser.add_argument("--steps", type=int, default=1000, help="timed steps per configuration (default 1000)")
    parser.add_argument("--seed", type=int, default=1, help="the episodes' and the actions' seed (default 1)")
    parser.add_argument("--view", action="store_true", help="VectorEnv(copy=False): views, no batch copy")
    parser.add_argument("--memory-steps", type=int, default=0, metavar="K",
                        help="then step the largest VectorEnv K times and report its resident memory")
    parser.add_argument("--json", metavar="OUT", help="write the figures as JSON to OUT")
    args = parser.parse_args(argv)
    modes = [m.strip() for m in args.modes.split(",") if m.strip()]
    try:
        sizes = sorted({int(n) for n in args.workers.split(",")})
    except ValueError:
        parser.error(f"--workers {args.workers!r}: comma-separated integers >= 1, e.g. 1,2,4")
    if not modes or min(sizes) < 1 or args.steps < 1 or args.memory_steps < 0:
        parser.error("--modes needs a mode, --workers sizes >= 1, --steps >= 1, --memory-steps >= 0")
    if not os.path.isfile(args.scenario):
        parser.error(f"--scenario {args.scenario}: no such file")

    rows = []
    for mode in modes:
        rows.append(bench_env(args.scenario, mode, args.steps, args.seed))
        for n in sizes:
            rows.append(bench_vector(args.scenario, mode, n, args.steps, args.seed, not args.view))
    print(f"vsgrasp {vsgrasp.__version__}, {args.scenario}, {args.steps} timed steps per configuration, "
          f"{os.cpu_count()} CPUs, copy={not args.view}\n")
    print(table(rows))
    scaling = {}
    for mode in modes:
        by_n = {r["num_envs"]: r["steps_per_s"] for r in rows if r["mode"] == mode and r["env"] == "VectorEnv"}
        if 1 in by_n and 2 in by_n:
            scaling[mode] = by_n[2] / by_n[1]
            print(f"\n{mode}: 1 -> 2 workers: x{scaling[mode]:.2f} steps/s")
    for r in rows:
        if r["overhead_ms"] is not None:
            print(f"{r['mode']} N={r['num_envs']}: the parent's overhead per step {r['overhead_ms']:.2f} ms "
                  f"(p95 {r['overhead_p95_ms']:.2f} ms) beside {r['worker_step_ms']:.2f} ms in Env.step")
    memory = []
    if args.memory_steps:
        for mode in modes:
            m = bench_memory(args.scenario, mode, max(sizes), args.memory_steps, args.seed)
            memory.append(m)
            print(f"\n{mode} N={m['num_envs']}: resident memory (parent + workers) {m['start']['total_mb']:.1f} MB "
                  f"-> {m['end']['total_mb']:.1f} MB after {m['steps']} steps ({m['growth_mb']:+.1f} MB)")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"vsgrasp": vsgrasp.__version__, "scenario": args.scenario, "steps": args.steps,
                       "seed": args.seed, "copy": not args.view, "cpus": os.cpu_count(),
                       "python": platform.python_version(), "rows": rows, "scaling_1_to_2": scaling,
                       "memory": memory}, f, indent=2)
            f.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
