"""What the Python servo-law path costs per camera frame: the same episodes run with the shipped ibvs
servo in C++ and with a Python servo law that does nothing of its own (it returns the shipped command it
is given, so both runs take the same trajectory), alternated A B A B in one process. Reports the wall time
per camera frame of each and the Python overhead as a share of the C++ frame, from each run's timing.json.

    PYTHONPATH=build/python python3 python/bench/servo_overhead.py [--rounds 3 --episodes 2 --json F]
"""

import argparse
import json
import os
import tempfile

import vsgrasp


class PassThrough(vsgrasp.ServoLaw):
    """returns the shipped image-Jacobian command: the cost of the Python path alone"""
    name = "py_pass_through"
    version = "1"

    def command(self, servo):
        return servo["ibvs_qdot_radps"]


def frame_times(folder):
    with open(os.path.join(folder, "timing.json")) as f:
        t = json.load(f)["episodes_total"]
    frames = t["camera_frames"]
    return t["wall_s"] / frames, t["control_s"] / frames, frames


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default=os.path.join(os.environ.get("VSGRASP_SOURCE_DIR", "."),
                                                      "assets", "scenarios", "paper.yaml"))
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--episodes", type=int, default=2)
    p.add_argument("--seed", type=int, default=41)
    p.add_argument("--json", help="write the figures here")
    a = p.parse_args()
    rows = {"ibvs (C++)": [], "Python servo law": []}
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(a.rounds):
            for label, controller in (("ibvs (C++)", "ibvs"), ("Python servo law", PassThrough())):
                out = os.path.join(tmp, f"{r}_{len(rows[label])}_{label[:4]}")
                vsgrasp.run(a.scenario, controller=controller, episodes=a.episodes, seed=a.seed, out=out,
                            quiet=True)
                rows[label].append(frame_times(out))
    med = {k: sorted(v)[len(v) // 2] for k, v in rows.items()}
    cpp_wall, cpp_control, frames = med["ibvs (C++)"]
    py_wall, py_control, _ = med["Python servo law"]
    overhead = (py_control - cpp_control) / cpp_wall
    print(f"{'path':<18} {'wall ms/frame':>14} {'control ms/frame':>17}")
    for k, (w, c, _) in med.items():
        print(f"{k:<18} {1e3 * w:>14.3f} {1e3 * c:>17.4f}")
    print(f"Python servo-law overhead: {1e6 * (py_control - cpp_control):.1f} us per frame = "
          f"{100 * overhead:.2f} % of the C++ frame ({frames} frames per run, median of {a.rounds} rounds; "
          f"whole-frame ratio {py_wall / cpp_wall:.3f})")
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"cpp_wall_s_per_frame": cpp_wall, "python_wall_s_per_frame": py_wall,
                       "cpp_control_s_per_frame": cpp_control, "python_control_s_per_frame": py_control,
                       "overhead_fraction": overhead, "frames_per_run": frames, "rounds": a.rounds}, f, indent=2)


if __name__ == "__main__":
    main()
