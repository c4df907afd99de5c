#!/usr/bin/env python3
"""Checks that vsgrasp.Env keeps every observation inside its declared space: random actions
(action_space.sample(), the gripper left open in the full action mode) for --steps steps on each seed, in each
observation / action mode, episodes restarting as they end. Prints one line per mode and seed: steps,
episodes, observations outside their space (with the first key that left it) and the largest joint speed
reading as a multiple of Table 1. Exit 1 if any observation left its space.

    PYTHONPATH=build/python python3 scripts/check_spaces.py --steps 10000 --seeds 3,4,9
"""
import argparse
import sys
import time

import numpy as np

import vsgrasp

MODES = {"rgb": {}, "corners": {"obs_mode": "corners"}, "state": {"obs_mode": "state"},
         "servo": {"obs_mode": "corners", "action_mode": "servo"}}


def check(scenario, mode, seed, steps):
    outside, first, episodes, worst = 0, "", 1, 0.0
    with vsgrasp.Env(scenario, **MODES[mode]) as env:
        table1 = env._core.max_speed_radps
        env.action_space.seed(seed)
        obs, _ = env.reset(seed=seed)
        for _ in range(steps):
            bad = [k for k, v in obs.items() if not env.observation_space[k].contains(v)]
            if bad:
                outside += 1
                first = first or bad[0]
            if "qdot_radps" in obs:
                worst = max(worst, float(np.max(np.abs(obs["qdot_radps"]) / table1)))
            action = env.action_space.sample()
            if env.action_mode == "full":
                action[5] = 0.0
            obs, _, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                obs, _ = env.reset()
                episodes += 1
    return outside, first, episodes, worst


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--scenario", default="assets/scenarios/paper.yaml")
    p.add_argument("--steps", type=int, default=10000)
    p.add_argument("--seeds", default="3,4,9")
    p.add_argument("--modes", default=",".join(MODES))
    a = p.parse_args()
    failed = False
    for mode in a.modes.split(","):
        for seed in map(int, a.seeds.split(",")):
            t0 = time.time()
            outside, first, episodes, worst = check(a.scenario, mode, seed, a.steps)
            failed |= outside > 0
            speed = f", max |qdot| {worst:.4f} x Table 1" if worst else ""
            print(f"{mode:8s} seed {seed}: {a.steps} steps, {episodes} episodes, {outside} outside their space"
                  f"{' (first: ' + first + ')' if first else ''}{speed} ({time.time() - t0:.0f} s)")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
