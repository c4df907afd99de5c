#!/usr/bin/env python3
"""Writes the servo frames a recording run saved (`vsgrasp record`, docs/learning.md) as one HDF5 file in
robomimic's layout:

    data                 attrs: total (samples), env_args (JSON: how to make the env that replays them)
    data/demo_K          attrs: num_samples, episode, episode_seed, outcome, success, replayable
    data/demo_K/obs/...  one dataset per servo-frame key, (T, ...), what a ServoLaw's command(s) gets
    data/demo_K/next_obs/...   the next step's observation (the last one repeated at the end)
    data/demo_K/actions  (T, 5) the joint speeds commanded; rewards (T,) 1 on the last step of a success;
                         dones (T,) 1 on the last step
    mask/successful      the names of the successful demos

    write_demos.py RUN_FOLDER OUT.hdf5 [--all]

Exit 2 (nothing written) when the run folder is not a finished recording run; 1 when h5py is missing.
"""

import argparse
import json
import math
import os
import sys

import numpy as np

FORMAT = "vsgrasp-demos/1"
OBS_KEYS = ("t_s", "features_px", "reference_px", "feature_velocity_pxps", "reference_velocity_pxps", "used",
            "corner_depth_m", "err_px", "q_rad", "camera_jacobian", "image_jacobian_px", "ibvs_qdot_radps")


def fail(message, status=2):
    print(f"write_demos.py: {message}", file=sys.stderr)
    sys.exit(status)


def read_json(path, what):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{path}: {e} ({what})")


def read_lines(path, what):
    try:
        with open(path) as f:
            return [json.loads(line) for line in f if line.strip()]
    except (OSError, ValueError) as e:
        fail(f"{path}: {e} ({what})")


def as_array(frames, key):
    """The key over the frames; JSON's null (a NaN written) back to NaN."""
    values = [frame[key] for frame in frames]
    if key == "used":
        return np.asarray(values, dtype=bool)
    nan = lambda v: [nan(x) for x in v] if isinstance(v, list) else (math.nan if v is None else v)  # noqa: E731
    return np.asarray(nan(values), dtype=np.float64)


def env_args(manifest):
    identity = manifest["identity"]
    return {"env_name": "vsgrasp", "type": FORMAT,
            "env_kwargs": {"scenario_yaml": manifest["scenario_yaml"], "scenario_hash": identity["scenario_hash"],
                           "scenario_name": manifest["summary_header"]["scenario"],
                           "scenario_file": manifest["summary_header"].get("scenario_file", ""),
                           "urdf_hash": identity["urdf_hash"], "base_seed": str(identity["seed"]),
                           "action_mode": "servo", "obs_mode": "corners"},
            "controller": identity["controller"], "controller_version": identity["controller_version"],
            "vsgrasp_version": manifest["versions"]["vsgrasp"]}


def write_demo(group, frames, result):
    obs = {key: as_array(frames, key) for key in OBS_KEYS}
    for key, value in obs.items():
        group.create_dataset(f"obs/{key}", data=value)
        group.create_dataset(f"next_obs/{key}", data=np.concatenate([value[1:], value[-1:]]))
    group.create_dataset("actions", data=as_array(frames, "action"))
    rewards, dones = np.zeros(len(frames)), np.zeros(len(frames), dtype=np.int64)
    rewards[-1], dones[-1] = (1.0 if result["success"] else 0.0), 1
    group.create_dataset("rewards", data=rewards)
    group.create_dataset("dones", data=dones)
    group.attrs.update(num_samples=len(frames), episode=result["episode"], episode_seed=str(result["seed"]),
                       outcome=result["outcome"], success=bool(result["success"]),
                       replayable=all(frame["command"] == "command" for frame in frames))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("run", help="the recording's run folder (vsgrasp record --out DIR: DIR/run)")
    p.add_argument("out", help="the HDF5 file to write")
    p.add_argument("--all", action="store_true", help="every episode (default: the successful ones)")
    a = p.parse_args()
    try:
        import h5py
    except ImportError:
        fail("h5py is missing: install the Debian package python3-h5py (apt-get install python3-h5py)", 1)
    manifest = read_json(os.path.join(a.run, "manifest.json"), "a run folder's manifest")
    if not manifest.get("identity", {}).get("record_servo"):
        fail(f"{a.run}: not a recording run (its manifest has no identity.record_servo; use vsgrasp record)")
    results = sorted(read_lines(os.path.join(a.run, "results.jsonl"), "the run's episodes"), key=lambda r: r["episode"])
    kept = [r for r in results if a.all or r["success"]]
    partial = a.out + ".partial"
    skipped = []
    with h5py.File(partial, "w") as f:
        data, successful, total = f.create_group("data"), [], 0
        for result in kept:
            frames = read_lines(os.path.join(a.run, f"episode_{result['episode']:04d}", "servo_frames.jsonl"),
                                "the episode's servo frames")
            if not frames:
                skipped.append(result["episode"])  # it never servoed: nothing to learn from
                continue
            name = f"demo_{len(data)}"
            write_demo(data.create_group(name), frames, result)
            total += len(frames)
            if result["success"]:
                successful.append(name)
        data.attrs["total"] = total
        data.attrs["env_args"] = json.dumps(env_args(manifest))
        f.create_dataset("mask/successful", data=np.array(successful, dtype="S"))
    os.replace(partial, a.out)
    note = f"; {len(skipped)} episodes without a servo frame left out ({skipped})" if skipped else ""
    print(f"vsgrasp: {len(kept) - len(skipped)} demos, {total} samples "
          f"({sum(r['success'] for r in results)}/{len(results)} episodes grasped) -> {a.out}{note}", file=sys.stderr)


if __name__ == "__main__":
    main()
