"""Demonstrations (docs/learning.md): record a controller's servo frames and commands into one HDF5 file in
robomimic's layout (vsgrasp.record, as `vsgrasp record`), read one back with its checks (load_demos), and
replay a demo through Env's servo action mode (replay_demo), which gives the recorded observations bit for
bit."""

from __future__ import annotations

import json
import os
import pathlib
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Sequence, Union

import numpy as np

from . import _vsgrasp
from .batches import ControllerSpec, _fields, _RUN_KINDS, register
from .env import Env
from .reports import _python

PathLike = Union[str, "os.PathLike[str]"]
FORMAT = "vsgrasp-demos/1"
_INSTALL = "install the Debian package python3-h5py (apt-get install python3-h5py)"


def _h5py() -> Any:
    try:
        import h5py
    except ImportError as e:
        raise RuntimeError(f"reading demonstrations needs h5py: {_INSTALL}") from e
    return h5py


@dataclass(frozen=True)
class Demo:
    """One recorded episode: obs / next_obs (key -> (T, ...) array), actions (T, 5), rewards, dones, attrs
    (episode, episode_seed, outcome, success, replayable, num_samples)."""

    name: str
    obs: Dict[str, np.ndarray] = field(repr=False)
    next_obs: Dict[str, np.ndarray] = field(repr=False)
    actions: np.ndarray = field(repr=False)
    rewards: np.ndarray = field(repr=False)
    dones: np.ndarray = field(repr=False)
    attrs: Dict[str, Any]


@dataclass(frozen=True)
class Demos:
    """A demonstrations file: env_args (how it was recorded: the resolved scenario, its hash, the base seed,
    the controller, the vsgrasp version) and its demos in order."""

    path: pathlib.Path
    env_args: Dict[str, Any]
    demos: List[Demo] = field(repr=False)

    @property
    def samples(self) -> int:
        return sum(len(d.actions) for d in self.demos)


def _fail(path: PathLike, problem: str) -> ValueError:
    return ValueError(f"{os.fspath(path)}: {problem}")


def load_demos(path: PathLike, scenario_hash: Optional[str] = None) -> Demos:
    """Reads a demonstrations file. Raises ValueError naming the file and what is wrong: not an HDF5 file
    (damaged?), not vsgrasp demonstrations, a missing dataset, or (with scenario_hash) demos recorded on
    another scenario."""
    h5py = _h5py()
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        raise _fail(path, f"not a readable HDF5 file (damaged or truncated?): {e}") from None
    with f:
        if "data" not in f or "env_args" not in f["data"].attrs:
            raise _fail(path, "no data group with env_args: not a demonstrations file of vsgrasp record")
        try:
            args = json.loads(f["data"].attrs["env_args"])
        except ValueError as e:
            raise _fail(path, f"data.attrs['env_args'] is not JSON: {e}") from None
        if args.get("type") != FORMAT:
            raise _fail(path, f"env_args type {args.get('type')!r}; this vsgrasp reads {FORMAT!r}")
        recorded = args["env_kwargs"]["scenario_hash"]
        if scenario_hash is not None and recorded != scenario_hash:
            raise _fail(path, f"recorded on scenario hash {recorded} ({args['env_kwargs']['scenario_name']}), "
                              f"not {scenario_hash}: demos of another scenario")
        demos = []
        names = sorted(f["data"].keys(), key=lambda n: int(n.split("_")[-1]) if n.split("_")[-1].isdigit() else -1)
        for name in names:
            g = f["data"][name]
            try:
                demos.append(Demo(name, {k: v[()] for k, v in g["obs"].items()},
                                  {k: v[()] for k, v in g["next_obs"].items()}, g["actions"][()],
                                  g["rewards"][()], g["dones"][()], dict(g.attrs)))
            except (KeyError, OSError) as e:
                raise _fail(path, f"data/{name}: {e} (a dataset is missing or damaged)") from None
    return Demos(pathlib.Path(path), args, demos)


def _same(a: Any, b: Any) -> bool:
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and (np.array_equal(a, b, equal_nan=True) if a.dtype.kind == "f" else
                                   np.array_equal(a, b))


def replay_demo(demos: Demos, demo: Demo) -> Optional[str]:
    """Steps demo's actions through Env(action_mode="servo") from its episode and seed; returns None when
    every observation equals the recorded one bit for bit and the episode ends on the last action with the
    recorded outcome, else what differed first."""
    kwargs = demos.env_args["env_kwargs"]
    with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
        f.write(kwargs["scenario_yaml"])
    try:
        with Env(f.name, action_mode="servo", obs_mode="corners") as env:
            if env.scenario_hash != kwargs["scenario_hash"]:
                return (f"this vsgrasp resolves the recorded scenario to hash {env.scenario_hash}, "
                        f"not {kwargs['scenario_hash']}")
            obs, info = env.reset(seed=int(kwargs["base_seed"]), options={"episode": int(demo.attrs["episode"])})
            for t, action in enumerate(demo.actions):
                for key, value in obs.items():
                    if not _same(value, demo.obs[key][t]):
                        return f"step {t}: obs[{key!r}] differs"
                obs, _, terminated, truncated, info = env.step(action)
                if (terminated or truncated) != bool(demo.dones[t]):
                    return f"step {t}: the episode {'ended' if terminated or truncated else 'went on'}"
            if info.get("outcome") != demo.attrs["outcome"]:
                return f"outcome {info.get('outcome')!r}, recorded {demo.attrs['outcome']!r}"
    finally:
        os.remove(f.name)
    return None


_RECORD_KINDS = {k: _RUN_KINDS[k] for k in ("scenario", "episodes", "seed", "jobs", "sets", "overwrite",
                                            "urdf", "quiet", "predictor", "rule", "weights", "freeze")}


def record(scenario: Optional[PathLike], controller: ControllerSpec = "ibvs", *, out: PathLike,
           episodes: int = 10, seed: int = 1, jobs: int = 1, sets: Sequence[str] = (), overwrite: bool = False,
           urdf: Optional[PathLike] = None, quiet: bool = False, predictor: str = "kalman",
           rule: Optional[str] = None, weights: Optional[PathLike] = None, freeze: bool = False,
           all_episodes: bool = False) -> pathlib.Path:
    """Records demonstrations as `vsgrasp record` does: runs the episodes (out/run, a run folder) with a
    controller that servoes through the grasp stage (ibvs, firl or your ServoLaw) and writes out/demos.hdf5
    (the successful episodes, or every one with all_episodes=True); returns its path. Raises as run()."""
    fields = _fields("record", dict(locals()), _RECORD_KINDS)
    fields["controller"] = register(controller)
    folder = pathlib.Path(out)
    fields.update(out=os.fspath(folder / "run"), record_servo=True)
    _vsgrasp.run_request(fields)
    target = folder / "demos.hdf5"
    argv = [_python(), os.path.join(_vsgrasp.assets_dir(), "record", "write_demos.py"), fields["out"],
            os.fspath(target)] + (["--all"] if all_episodes else [])
    done = subprocess.run(argv, capture_output=True, text=True)
    if done.returncode != 0:
        raise (ValueError if done.returncode == 2 else RuntimeError)(done.stderr.strip())
    if not quiet and done.stderr:
        print(done.stderr.strip(), file=sys.stderr)
    return target
