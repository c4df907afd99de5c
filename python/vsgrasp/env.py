"""vsgrasp.Env: one camera frame per step, following Gymnasium's Env API (reset, step, render, close,
observation_space, action_space)."""

from __future__ import annotations

import json
import os
from typing import Any, Optional, Tuple, Union

import numpy as np

from . import _vsgrasp
from .spaces import Box, Dict

JOINTS = ("joint1_waist", "joint2_shoulder", "joint3_elbow", "joint4_wrist_pitch", "joint5_wrist_roll")


Observation = dict[str, Any]
Info = dict[str, Any]


def _override(key: str, value: Any) -> str:
    key = key.replace("__", ".")
    return f"{key}={value if isinstance(value, str) else json.dumps(value)}"


class Env:
    """The arm, camera, perception and judge of a scenario, stepped by the caller.

    Env(scenario=None, seed=None, render_mode=None, urdf=None, **overrides): scenario is a YAML file
    (None: the built-in set-up); overrides are scenario keys, dotted keys through ** or with "__" for the
    dots: Env("paper.yaml", **{"motion.speed_mps": 0.02}) or Env("paper.yaml", motion__speed_mps=0.02).
    reset(seed=S) starts episode 0 of base seed S, each reset() without a seed the next episode: episode k
    is drawn exactly as episode k of `vsgrasp run --seed S`.

    observation (a dict): image (H, W, 3) uint8, a read-only view of the camera buffer that the next step()
    overwrites (copy it to keep it); corners_px (4, 2) float64, the detected top corners (-1 where not
    found); corners_visible (4,) int8; face_found int8 (the detector found the whole face); q_rad,
    qdot_radps (5,) float64, the joint readings; time_s. action: an array of 6, five joint speed targets
    [rad/s] within Table 1 and the gripper (0 open, >= 0.5 closes, for good). reward: 1 on the step whose
    judge declares success, else 0. terminated: the episode ended with an outcome other than timeout;
    truncated: the scenario's episode timeout. info: phase, face_status, episode, seed, and when the episode
    has ended outcome, reason and result (its results.jsonl line); info["ground_truth"] is the simulator's
    truth (cube pose and velocity, TCP, finger forces, true corners), for logging and evaluation only."""

    metadata: dict[str, Any] = {"render_modes": ["rgb_array"]}

    def __init__(self, scenario: Union[str, "os.PathLike[str]", None] = None, seed: Optional[int] = None,
                 render_mode: Optional[str] = None, urdf: Union[str, "os.PathLike[str]", None] = None,
                 **overrides: Any) -> None:
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode {render_mode!r}: one of None, 'rgb_array'")
        sets = [_override(k, v) for k, v in overrides.items()]
        self._core = _vsgrasp.EnvCore("" if scenario is None else os.fspath(scenario), sets,
                                      os.fspath(urdf) if urdf else "")
        self.render_mode = render_mode
        self._seed = seed
        self.metadata = dict(self.metadata, render_fps=round(1.0 / self._core.frame_period_s))
        c = self._core
        w, h = c.width, c.height
        # a joint reading may pass its range by the solver's tolerance; its speed is held by the
        # simulator's speed stops, Table 1 plus the motors' overshoot, to the solver's rounding (a reading
        # was seen one ulp above the stop) (docs/api.md: measured bounds)
        q_margin, speed_bound = np.deg2rad(1.0), c.joint_speed_bound_radps * (1 + 1e-12)
        self.observation_space = Dict({
            "image": Box(0, 255, (h, w, 3), np.uint8),
            "corners_px": Box(-1.0, np.tile([w - 1.0, h - 1.0], (4, 1)), (4, 2), np.float64),
            "corners_visible": Box(0, 1, (4,), np.int8),
            "face_found": Box(0, 1, (), np.int8),
            "q_rad": Box(c.joint_lower_rad - q_margin, c.joint_upper_rad + q_margin, (5,), np.float64),
            "qdot_radps": Box(-speed_bound, speed_bound, (5,), np.float64),
            "time_s": Box(0.0, c.timeout_s + c.frame_period_s, (), np.float64),
        })
        self.action_space = Box(np.append(-c.max_speed_radps, 0.0), np.append(c.max_speed_radps, 1.0), (6,),
                                np.float64)
        self._ended = False
        self._np_random: Optional[np.random.Generator] = None

    @property
    def np_random(self) -> np.random.Generator:
        """A numpy Generator for the caller's own randomness (as Gymnasium's Env.np_random): seeded by
        reset(seed=S), unseeded until then. The episodes' draws do not use it."""
        if self._np_random is None:
            self._np_random = np.random.default_rng()
        return self._np_random

    def reset(self, seed: Optional[int] = None, options: Optional[dict[str, Any]] = None
              ) -> Tuple[Observation, Info]:
        """Starts an episode; returns (observation, info). With seed=S: episode 0 of base seed S (and the
        spaces and np_random seeded with S); without: the next episode of the current base seed. options
        is accepted for Gymnasium's signature and unused."""
        seed = self._seed if seed is None else seed
        self._seed = None  # the constructor's seed applies to the first reset only
        if seed is not None:
            self.action_space.seed(seed)
            self.observation_space.seed(seed)
            self._np_random = np.random.default_rng(seed)
        result = self._core.reset(seed)
        self._ended = result is not None
        return self._observation(), self._info(result)

    def step(self, action: Any) -> Tuple[Observation, float, bool, bool, Info]:
        """Applies the action for one camera frame; returns (observation, reward, terminated, truncated,
        info) as the class docstring describes. Raises ValueError for an action of the wrong shape, type or
        gripper value, RuntimeError after the episode ended (call reset()) or after close()."""
        if self._core.closed:
            raise RuntimeError("Env.step: the environment is closed")
        if self._ended:
            raise RuntimeError("Env.step: the episode has ended; call reset()")
        a = np.asarray(action)
        if a.dtype.kind not in "fiu" or a.shape != (6,):
            raise ValueError(f"action: shape {a.shape} dtype {a.dtype}; expected 6 real numbers (5 joint "
                             "speeds in rad/s, the gripper in [0, 1])")
        a = a.astype(np.float64)
        if not (0.0 <= a[5] <= 1.0):
            raise ValueError(f"action[5] (gripper) = {a[5]}: allowed [0, 1], >= 0.5 closes")
        reward, terminated, truncated, result = self._core.step(a[:5], bool(a[5] >= 0.5))
        self._ended = result is not None
        return self._observation(), reward, terminated, truncated, self._info(result)

    def render(self) -> Optional[np.ndarray]:
        """The current eye-in-hand frame, (H, W, 3) uint8 (render_mode 'rgb_array'); None otherwise."""
        return self._core.image() if self.render_mode == "rgb_array" else None

    def close(self) -> None:
        """Frees the episode and the EGL context (another Env may be made afterwards)."""
        self._core.close()

    @property
    def unwrapped(self) -> "Env":
        """The environment itself (no wrappers), as Gymnasium's Env.unwrapped."""
        return self

    def __enter__(self) -> "Env":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def _observation(self) -> Observation:
        o = self._core.observation()
        visible = o["corners_visible"].astype(np.int8)
        return {
            "image": self._core.image(),
            "corners_px": o["corners_px"],
            "corners_visible": visible,
            "face_found": np.int8(o["face_status"] == "found"),
            "q_rad": o["q_rad"],
            "qdot_radps": o["qdot_radps"],
            "time_s": np.float64(o["time_s"]),
        }

    def _info(self, result: Optional[dict[str, Any]]) -> Info:
        o = self._core.observation()
        info = {"phase": self._core.phase(), "face_status": o["face_status"], "episode": self._core.episode,
                "seed": self._core.base_seed, "ground_truth": self._core.truth()}
        if result is not None:
            info.update(outcome=result["outcome"], reason=result["reason"], result=result)
        return info
