"""A point image-based visual servo in numpy, plugged into vsgrasp's grasp stage as a servo law:

    qdot = -(L cJc)+ (lambda (s - s*) + s_dot_target - s*_dot)

L: the stacked interaction matrices of the used corners in pixels (depth Z_i from the stage), cJc the camera
Jacobian, s_dot_target the Kalman estimate of the corners' own image velocity (feed-forward), the command
saturated as a whole vector at Table 1's speeds.

    PYTHONPATH=build/python python3 examples/python/numpy_ibvs.py --episodes 50 --seed 11
    PYTHONPATH=build/python python3 examples/python/numpy_ibvs.py --bench assets/suites/v1.yaml --jobs 2
"""

import argparse

import numpy as np

import vsgrasp


class NumpyIbvs(vsgrasp.ServoLaw):
    name = "numpy_ibvs"
    version = "1"

    def __init__(self, gain_per_s=5.0):
        self.gain = gain_per_s

    def reset(self, info):
        k = info["intrinsics"]
        self.fx, self.fy, self.cx, self.cy = k["fx"], k["fy"], k["cx"], k["cy"]
        self.max_speed = info["max_speed_radps"]

    def interaction_px(self, u, v, z):
        """The point interaction matrix in pixels: d(u, v)/dt = L [v_c; w_c] (camera frame)."""
        x, y = (u - self.cx) / self.fx, (v - self.cy) / self.fy
        normalised = np.array([[-1 / z, 0, x / z, x * y, -(1 + x * x), y],
                               [0, -1 / z, y / z, 1 + y * y, -x * y, -x]])
        return np.diag([self.fx, self.fy]) @ normalised

    def command(self, s):
        used = np.flatnonzero(s["used"])
        if used.size < 3:
            return None  # too few corners: the stage re-approaches
        rows, rhs = [], []
        for i in used:
            u, v = s["features_px"][i]
            rows.append(self.interaction_px(u, v, s["corner_depth_m"][i]) @ s["camera_jacobian"])
            e = s["features_px"][i] - s["reference_px"][i]
            rhs.append(self.gain * e + s["feature_velocity_pxps"][i] - s["reference_velocity_pxps"][i])
        qdot = -np.linalg.pinv(np.vstack(rows)) @ np.concatenate(rhs)
        over = np.max(np.abs(qdot) / self.max_speed)
        return qdot / over if over > 1 else qdot


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="assets/scenarios/paper.yaml")
    p.add_argument("--episodes", type=int, default=10)
    p.add_argument("--seed", type=int, default=11)
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--out", default="out/numpy_ibvs")
    p.add_argument("--bench", metavar="SUITE", help="run this benchmark suite's test split instead (docs/bench.md)")
    p.add_argument("--max-episodes", type=int, default=0, help="--bench: cap every cell (a smoke run)")
    a = p.parse_args()
    if a.bench:
        bench = vsgrasp.bench(a.bench, [NumpyIbvs()], jobs=a.jobs, out=a.out, max_episodes=a.max_episodes,
                              overwrite=True)
        print(f"numpy_ibvs: score {bench.score('numpy_ibvs'):.3f} -> {bench.folder}/bench.json")
        return
    result = vsgrasp.run(a.scenario, controller=NumpyIbvs(), episodes=a.episodes, seed=a.seed, jobs=a.jobs,
                         out=a.out, overwrite=True, quiet=True)
    print(f"numpy_ibvs: {result.successes}/{result.episodes} grasped -> {result.folder}")


if __name__ == "__main__":
    main()
