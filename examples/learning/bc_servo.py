"""Behaviour cloning of a servo law from ibvs's demonstrations (docs/learning.md): record ibvs on dev seeds,
fit an MLP (PyTorch) from the servo frame (the perception output: image errors, feed-forward velocities,
the image Jacobian) to ibvs's joint speeds, then run it as a vsgrasp.ServoLaw in the grasp stage on
held-out seeds beside ibvs and firl.

    PYTHONPATH=build/python python3 examples/learning/bc_servo.py --out out/bc

writes out/bc/demos/demos.hdf5, out/bc/policy.pt, out/bc/learning_curve.png and out/bc/evaluation.json.
"""

import argparse
import json
import pathlib
import sys
import time

import numpy as np

import vsgrasp

try:
    import torch
except ImportError:
    sys.exit("bc_servo.py: needs PyTorch: install the Debian package python3-torch")


def features(s):
    """The servo frame as the net reads it: the errors (per corner the image error and the feed-forward
    velocity, px and px/s, scaled; zero for unused corners) and the geometry (the image Jacobian of the used
    corners, px/rad, scaled, and which corners are used)."""
    used = np.asarray(s["used"], dtype=np.float64)
    e = (np.asarray(s["features_px"]) - np.asarray(s["reference_px"])) * used[:, None] / 20.0
    v = (np.asarray(s["feature_velocity_pxps"]) - np.asarray(s["reference_velocity_pxps"])) * used[:, None] / 100.0
    jac = np.asarray(s["image_jacobian_px"]).reshape(4, 2, 5) * used[:, None, None] / 500.0
    return np.concatenate([e.ravel(), v.ravel()]), np.concatenate([jac.ravel(), used])


def batch_features(obs):
    """features() of every frame of a demo's obs (dict of (T, ...) arrays): errors (T, 16), geometry (T, 44)."""
    pairs = [features({k: obs[k][t] for k in obs}) for t in range(len(obs["used"]))]
    return np.stack([p[0] for p in pairs]), np.stack([p[1] for p in pairs])


class GainNet(torch.nn.Module):
    """joint speeds = G(geometry) @ errors: an MLP maps the geometry to a 5 x 16 gain, so that no error
    commands no motion (a servo law's fixed point) and the net learns the law's dependence on the pose."""

    def __init__(self, errors=16, geometry=44, width=128):
        super().__init__()
        self.errors = errors
        self.gain = torch.nn.Sequential(torch.nn.Linear(geometry, width), torch.nn.Tanh(),
                                        torch.nn.Linear(width, width), torch.nn.Tanh(),
                                        torch.nn.Linear(width, 5 * errors))

    def forward(self, errors, geometry):
        return (self.gain(geometry).view(-1, 5, self.errors) @ errors.unsqueeze(-1)).squeeze(-1)


def fit(errors, geometry, y, epochs, seed, log):
    """MSE regression of y (joint speeds / Table 1); 10 % of the frames held out for the learning curve."""
    torch.manual_seed(seed)
    order = np.random.default_rng(seed).permutation(len(y))
    held, train = order[: len(y) // 10], order[len(y) // 10:]
    f32 = lambda a: torch.tensor(a, dtype=torch.float32)  # noqa: E731
    te, tg, ty = f32(errors[train]), f32(geometry[train]), f32(y[train])
    he, hg, hy = f32(errors[held]), f32(geometry[held]), f32(y[held])
    net = GainNet(errors.shape[1], geometry.shape[1])
    optimiser = torch.optim.Adam(net.parameters(), lr=1e-3)
    schedule = torch.optim.lr_scheduler.CosineAnnealingLR(optimiser, max(1, epochs), eta_min=1e-5)
    curve = []
    for epoch in range(epochs):
        perm = torch.randperm(len(ty))
        for i in range(0, len(ty), 256):
            idx = perm[i:i + 256]
            optimiser.zero_grad()
            loss = torch.nn.functional.mse_loss(net(te[idx], tg[idx]), ty[idx])
            loss.backward()
            optimiser.step()
        schedule.step()
        with torch.no_grad():
            curve.append((epoch + 1, float(torch.nn.functional.mse_loss(net(te, tg), ty)),
                          float(torch.nn.functional.mse_loss(net(he, hg), hy))))
        if log and (epoch + 1) % max(1, epochs // 10) == 0:
            print(f"[bc] epoch {epoch + 1}/{epochs}: train {curve[-1][1]:.6f}, held out {curve[-1][2]:.6f}",
                  file=sys.stderr)
    return net, curve


class BcServo(vsgrasp.ServoLaw):
    """The cloned law as a servo law: the net's joint speeds, saturated as a whole at Table 1."""
    name = "bc_mlp"
    version = "1"

    def __init__(self, policy_path):
        state = torch.load(policy_path)
        self.net = GainNet(state["errors"], state["geometry"])
        self.net.load_state_dict(state["net"])
        self.net.eval()
        self.policy_path = str(policy_path)

    def reset(self, info):
        self.max_speed = np.asarray(info["max_speed_radps"])
        torch.set_num_threads(1)

    def command(self, s):
        errors, geometry = features(s)
        with torch.no_grad():
            out = self.net(torch.tensor(errors, dtype=torch.float32)[None],
                           torch.tensor(geometry, dtype=torch.float32)[None])[0].numpy().astype(np.float64)
        qdot = out * self.max_speed
        over = np.max(np.abs(qdot) / self.max_speed)
        return qdot / over if over > 1 else qdot


def learning_curve_png(curve, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    epochs, train, held = zip(*curve)
    fig, ax = plt.subplots(figsize=(6, 3.5), dpi=120)
    ax.semilogy(epochs, train, label="training frames")
    ax.semilogy(epochs, held, label="held-out frames (10 %)")
    ax.set_xlabel("epoch")
    ax.set_ylabel("MSE of joint speed / Table 1")
    ax.set_title("behaviour cloning of ibvs's servo law")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def evaluate(scenarios, policy, episodes, seed, jobs, out):
    """Each scenario: grasps and median tracking error of bc_mlp, ibvs and firl on the same held-out seeds."""
    table = {}
    for scenario in scenarios:
        name = pathlib.Path(scenario).stem
        for label, controller in (("bc_mlp", BcServo(policy)), ("ibvs", "ibvs"), ("firl", "firl")):
            r = vsgrasp.run(scenario, controller, episodes=episodes, seed=seed, jobs=jobs, quiet=True,
                            out=out / "eval" / f"{name}_{label}", overwrite=True)
            tracking = [e["median_tracking_err_px"] for e in r.results if e.get("median_tracking_err_px") is not None]
            table.setdefault(name, {})[label] = {
                "successes": r.successes, "episodes": r.episodes,
                "median_tracking_err_px": float(np.median(tracking)) if tracking else None}
            print(f"[bc] {name} {label}: {r.successes}/{r.episodes}", file=sys.stderr)
    return table


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", default="out/bc")
    p.add_argument("--scenario", default="assets/scenarios/paper.yaml", help="where the demos are recorded")
    p.add_argument("--demos", type=int, default=50, help="ibvs episodes to record")
    p.add_argument("--demo-seed", type=int, default=101, help="the recording's base seed (dev)")
    p.add_argument("--epochs", type=int, default=150)
    p.add_argument("--eval", nargs="*", default=["assets/scenarios/paper.yaml", "assets/scenarios/fast.yaml"],
                   help="scenarios to evaluate on (none: skip the evaluation)")
    p.add_argument("--eval-episodes", type=int, default=50)
    p.add_argument("--eval-seed", type=int, default=2026, help="held-out base seed")
    p.add_argument("--jobs", type=int, default=2)
    a = p.parse_args()
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.time()
    demos_path = vsgrasp.record(a.scenario, "ibvs", out=out / "demos", episodes=a.demos, seed=a.demo_seed,
                                jobs=a.jobs, overwrite=True, quiet=True)
    record_s = time.time() - t0
    demos = vsgrasp.load_demos(demos_path)
    parts = [batch_features(d.obs) for d in demos.demos]
    errors, geometry = np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])
    y = np.concatenate([d.actions for d in demos.demos])
    with vsgrasp.Env(a.scenario) as env:
        table1 = env._core.max_speed_radps
    t1 = time.time()
    net, curve = fit(errors, geometry, y / table1, a.epochs, a.demo_seed, log=True)
    train_s = time.time() - t1
    torch.save({"errors": errors.shape[1], "geometry": geometry.shape[1], "net": net.state_dict()},
               out / "policy.pt")
    learning_curve_png(curve, out / "learning_curve.png")
    table = evaluate(a.eval, out / "policy.pt", a.eval_episodes, a.eval_seed, a.jobs, out) if a.eval else {}
    report = {"demos": len(demos.demos), "samples": demos.samples, "demos_file_bytes": demos_path.stat().st_size,
              "record_s": record_s, "train_s": train_s, "epochs": a.epochs, "final_train_mse": curve[-1][1],
              "final_held_out_mse": curve[-1][2], "demo_seed": a.demo_seed, "eval_seed": a.eval_seed,
              "evaluation": table}
    (out / "evaluation.json").write_text(json.dumps(report, indent=2) + "\n")
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
