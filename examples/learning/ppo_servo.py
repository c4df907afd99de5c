"""Reinforcement learning of a servo law with PPO through vsgrasp.VectorEnv (docs/learning.md): N
environments in the servo action mode (ibvs's grasp stage runs every phase, the policy gives the joint
speeds on its servo frames), the perception output as observation and the dense reward; the learned mean
then runs as a vsgrasp.ServoLaw through vsgrasp.run on held-out seeds beside ibvs and firl.

    PYTHONPATH=build/python python3 examples/learning/ppo_servo.py --out out/ppo --minutes 30

writes out/ppo/policy.pt (the format bc_servo.py writes), out/ppo/learning_curve.png, out/ppo/curve.json and
out/ppo/evaluation.json. PPO (clipped surrogate, GAE) rather than SAC: on-policy updates from a vectorised
env need no replay buffer and fit the next-step autoreset's masking simply.
"""

import argparse
import collections
import json
import pathlib
import sys
import time

import numpy as np

import vsgrasp

try:
    import torch
except ImportError:
    sys.exit("ppo_servo.py: needs PyTorch: install the Debian package python3-torch")

from servo_net import GainNet, evaluate, features

REWARD_WEIGHTS = {"image": 1.0, "distance": 0.0, "grasp": 0.5, "lift": 2.0, "success": 10.0}


class ActorCritic(torch.nn.Module):
    """The policy's mean is a GainNet (joint speeds / Table 1 = G(geometry) @ errors), its spread one learned
    log std per joint; the value an MLP of both."""

    def __init__(self, log_std=-3.0):
        super().__init__()
        self.mean = GainNet()
        self.log_std = torch.nn.Parameter(torch.full((5,), log_std))
        self.value = torch.nn.Sequential(torch.nn.Linear(60, 128), torch.nn.Tanh(), torch.nn.Linear(128, 128),
                                         torch.nn.Tanh(), torch.nn.Linear(128, 1))

    def dist(self, errors, geometry):
        return torch.distributions.Normal(self.mean(errors, geometry), self.log_std.clamp(-5.0, 0.0).exp())

    def v(self, errors, geometry):
        return self.value(torch.cat([errors, geometry], -1)).squeeze(-1)


def batch(obs, n):
    pairs = [features({k: obs[k][i] for k in obs}) for i in range(n)]
    f32 = lambda a: torch.tensor(np.stack(a), dtype=torch.float32)  # noqa: E731
    return f32([p[0] for p in pairs]), f32([p[1] for p in pairs])


def rollout(envs, net, obs, steps, table1, stats):
    """`steps` steps of every env; returns the transitions and the last observation. A sub-env's step right
    after its episode ended is its autoreset (next-step mode): no action applied, so it is masked out."""
    n = envs.num_envs
    buf = {k: [] for k in ("e", "g", "a", "logp", "v", "r", "done", "valid")}
    for _ in range(steps):
        e, g = batch(obs, n)
        with torch.no_grad():
            d = net.dist(e, g)
            a = d.sample()
            logp, v = d.log_prob(a).sum(-1), net.v(e, g)
        speeds = np.clip(a.numpy(), -1.0, 1.0) * table1
        valid = ~stats["resetting"]
        obs, r, term, trunc, infos = envs.step(speeds)
        done = term | trunc
        for k, x in zip(buf, (e, g, a, logp, v, torch.tensor(r, dtype=torch.float32),
                              torch.tensor(done, dtype=torch.float32), torch.tensor(valid, dtype=torch.float32))):
            buf[k].append(x)
        stats["return"] += r
        for i in np.flatnonzero(done):
            stats["episodes"].append((float(stats["return"][i]), infos["outcome"][i] == "success"))
            stats["outcomes"].append(str(infos["outcome"][i]))
            stats["return"][i] = 0.0
        stats["resetting"] = done
    return {k: torch.stack(x) for k, x in buf.items()}, obs


def advantages(buf, last_v, gamma=0.99, lam=0.95):
    """GAE over each env's steps; an episode's end cuts the bootstrap, an autoreset step has no weight."""
    T = len(buf["r"])
    adv = torch.zeros_like(buf["r"])
    gae = torch.zeros_like(last_v)
    for t in reversed(range(T)):
        next_v = last_v if t == T - 1 else buf["v"][t + 1]
        live = 1.0 - buf["done"][t]
        delta = buf["r"][t] + gamma * next_v * live - buf["v"][t]
        gae = delta + gamma * lam * live * gae  # an autoreset step follows a done: nothing leaks back past it
        adv[t] = gae
    return adv, adv + buf["v"]


def update(net, optimiser, buf, adv, ret, epochs=4, minibatch=128, clip=0.2):
    flat = {k: v.reshape(-1, *v.shape[2:]) for k, v in buf.items()}
    adv, ret = adv.reshape(-1), ret.reshape(-1)
    keep = flat["valid"] > 0
    idx_all = torch.nonzero(keep).squeeze(-1)
    adv_n = (adv - adv[keep].mean()) / (adv[keep].std() + 1e-8)
    for _ in range(epochs):
        for chunk in idx_all[torch.randperm(len(idx_all))].split(minibatch):
            d = net.dist(flat["e"][chunk], flat["g"][chunk])
            ratio = (d.log_prob(flat["a"][chunk]).sum(-1) - flat["logp"][chunk]).clamp(-20.0, 20.0).exp()
            a = adv_n[chunk]
            policy_loss = -torch.min(ratio * a, ratio.clamp(1 - clip, 1 + clip) * a).mean()
            value_loss = (net.v(flat["e"][chunk], flat["g"][chunk]) - ret[chunk]).pow(2).mean()
            loss = policy_loss + 0.5 * value_loss - 0.001 * d.entropy().sum(-1).mean()
            optimiser.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(net.parameters(), 0.5)
            optimiser.step()


def curve_png(curve, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    steps = [c["steps"] for c in curve]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6, 5), dpi=120, sharex=True)
    top.plot(steps, [c["success_rate"] for c in curve])
    top.set_ylabel("grasped (last 20 episodes)")
    bottom.plot(steps, [c["mean_return"] for c in curve])
    bottom.set_ylabel("return (last 20 episodes)")
    bottom.set_xlabel("environment steps (all envs)")
    top.set_title("PPO of a servo law through VectorEnv")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def train(a, out):
    torch.manual_seed(a.seed)
    torch.set_num_threads(1)
    net = ActorCritic()
    optimiser = torch.optim.Adam(net.parameters(), lr=a.lr)
    curve, steps, start = [], 0, time.time()
    with vsgrasp.VectorEnv(a.scenario, num_envs=a.envs, seed=a.seed, obs_mode="corners", action_mode="servo",
                           reward_mode="dense", reward_weights=REWARD_WEIGHTS) as envs:
        table1 = envs.single_action_space.high
        obs, _ = envs.reset(seed=a.seed)
        stats = {"return": np.zeros(a.envs), "episodes": [], "outcomes": [],
                 "resetting": np.zeros(a.envs, dtype=bool)}
        while time.time() - start < a.minutes * 60 and steps < a.max_steps:
            buf, obs = rollout(envs, net, obs, a.horizon, table1, stats)
            with torch.no_grad():
                last_v = net.v(*batch(obs, a.envs))
            adv, ret = advantages(buf, last_v)
            update(net, optimiser, buf, adv, ret)
            steps += a.horizon * a.envs
            recent = stats["episodes"][-20:]
            curve.append({"steps": steps, "wall_s": time.time() - start, "episodes": len(stats["episodes"]),
                          "success_rate": float(np.mean([s for _, s in recent])) if recent else 0.0,
                          "mean_return": float(np.mean([r for r, _ in recent])) if recent else 0.0})
            print(f"[ppo] {steps} steps, {len(stats['episodes'])} episodes, {curve[-1]['wall_s']:.0f} s: "
                  f"grasped {curve[-1]['success_rate']:.2f}, return {curve[-1]['mean_return']:.1f} "
                  f"{dict(collections.Counter(stats['outcomes'][-20:]))}", file=sys.stderr)
    torch.save({"errors": 16, "geometry": 44, "net": net.mean.state_dict()}, out / "policy.pt")
    return curve


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", default="out/ppo")
    p.add_argument("--scenario", default="assets/scenarios/paper.yaml")
    p.add_argument("--envs", type=int, default=2, help="VectorEnv workers")
    p.add_argument("--seed", type=int, default=500, help="the training's base seed (dev)")
    p.add_argument("--minutes", type=float, default=30.0, help="wall-time budget of the training")
    p.add_argument("--max-steps", type=int, default=10**9)
    p.add_argument("--horizon", type=int, default=256, help="steps per env between updates")
    p.add_argument("--lr", type=float, default=3e-4)
    p.add_argument("--eval", nargs="*", default=["assets/scenarios/paper.yaml"])
    p.add_argument("--eval-episodes", type=int, default=50)
    p.add_argument("--eval-seed", type=int, default=2026, help="held-out base seed")
    p.add_argument("--jobs", type=int, default=2)
    a = p.parse_args()
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    curve = train(a, out)
    (out / "curve.json").write_text(json.dumps(curve, indent=1) + "\n")
    curve_png(curve, out / "learning_curve.png")
    table = evaluate(a.eval, "ppo_mlp", out / "policy.pt", a.eval_episodes, a.eval_seed, a.jobs, out) if a.eval else {}
    report = {"steps": curve[-1]["steps"] if curve else 0, "wall_s": curve[-1]["wall_s"] if curve else 0,
              "episodes": curve[-1]["episodes"] if curve else 0, "envs": a.envs, "seed": a.seed,
              "eval_seed": a.eval_seed, "evaluation": table}
    (out / "evaluation.json").write_text(json.dumps(report, indent=2) + "\n")
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
