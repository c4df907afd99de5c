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

from servo_net import GainNet, batch_features, evaluate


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
    table = evaluate(a.eval, "bc_mlp", out / "policy.pt", a.eval_episodes, a.eval_seed, a.jobs, out) if a.eval else {}
    report = {"demos": len(demos.demos), "samples": demos.samples, "demos_file_bytes": demos_path.stat().st_size,
              "record_s": record_s, "train_s": train_s, "epochs": a.epochs, "final_train_mse": curve[-1][1],
              "final_held_out_mse": curve[-1][2], "demo_seed": a.demo_seed, "eval_seed": a.eval_seed,
              "evaluation": table}
    (out / "evaluation.json").write_text(json.dumps(report, indent=2) + "\n")
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
