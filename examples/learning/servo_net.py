"""What the learning examples share: the servo frame as a net reads it, and the gain net (docs/learning.md,
"Behaviour cloning")."""

import pathlib
import sys

import numpy as np
import torch

import vsgrasp


def features(s):
    """The servo frame as the net reads it: the errors (per corner the image error and the feed-forward
    velocity, px and px/s, scaled; zero for unused corners) and the geometry (the image Jacobian of the used
    corners, px/rad, scaled, and which corners are used)."""
    used = np.asarray(s["used"], dtype=bool)
    keep = lambda x, mask: np.where(mask, np.nan_to_num(x), 0.0)  # noqa: E731  (an unused corner may be NaN)
    e = keep(np.asarray(s["features_px"]) - np.asarray(s["reference_px"]), used[:, None]) / 20.0
    v = keep(np.asarray(s["feature_velocity_pxps"]) - np.asarray(s["reference_velocity_pxps"]), used[:, None]) / 100.0
    jac = keep(np.asarray(s["image_jacobian_px"]).reshape(4, 2, 5), used[:, None, None]) / 500.0
    return np.concatenate([e.ravel(), v.ravel()]), np.concatenate([jac.ravel(), used.astype(np.float64)])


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


class GainServo(vsgrasp.ServoLaw):
    """A saved GainNet (policy.pt) as a servo law: its joint speeds, saturated as a whole at Table 1."""
    version = "1"

    def __init__(self, policy_path, name):
        self.name = name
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


def evaluate(scenarios, label, policy, episodes, seed, jobs, out):
    """Each scenario: grasps and median tracking error of the policy (as `label`), ibvs and firl on the same
    held-out seeds."""
    table = {}
    for scenario in scenarios:
        name = pathlib.Path(scenario).stem
        for who, controller in ((label, GainServo(policy, label)), ("ibvs", "ibvs"), ("firl", "firl")):
            r = vsgrasp.run(scenario, controller, episodes=episodes, seed=seed, jobs=jobs, quiet=True,
                            out=out / "eval" / f"{name}_{who}", overwrite=True)
            tracking = [e["median_tracking_err_px"] for e in r.results if e.get("median_tracking_err_px") is not None]
            table.setdefault(name, {})[who] = {
                "successes": r.successes, "episodes": r.episodes,
                "median_tracking_err_px": float(np.median(tracking)) if tracking else None}
            print(f"[eval] {name} {who}: {r.successes}/{r.episodes}", file=sys.stderr)
    return table
