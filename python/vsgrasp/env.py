"""vsgrasp.Env: one camera frame per step, following Gymnasium's Env API (reset, step, render, close,
observation_space, action_space)."""

from __future__ import annotations

import json
import os
from typing import Any, Optional, Tuple, Union

import numpy as np

from . import _vsgrasp
from .rewards import DenseRewardWeights, dense_terms, weighted_sum
from .spaces import Box, Dict

JOINTS = ("joint1_waist", "joint2_shoulder", "joint3_elbow", "joint4_wrist_pitch", "joint5_wrist_roll")
OBS_MODES = ("rgb", "corners", "state")
PRIVILEGED_OBS_MODES = ("state",)  # observations of the simulator's truth: never a perception result
REWARD_MODES = ("sparse", "dense")
ACTION_MODES = ("full", "servo")


Observation = dict[str, Any]
Info = dict[str, Any]


def _override(key: str, value: Any) -> str:
    key = key.replace("__", ".")
    return f"{key}={value if isinstance(value, str) else json.dumps(value)}"


def servo_spaces(core: Any, q_rad: Box) -> dict[str, Box]:
    """The spaces of a servo frame (what a ServoLaw's command(s) gets; docs/api.md lists the keys)."""
    free = lambda *shape: Box(-np.inf, np.inf, shape, np.float64)  # noqa: E731
    return {"t_s": Box(0.0, core.timeout_s + core.frame_period_s, (), np.float64), "features_px": free(4, 2),
            "reference_px": free(4, 2), "feature_velocity_pxps": free(4, 2),
            "reference_velocity_pxps": free(4, 2), "used": Box(False, True, (4,), np.bool_),
            "corner_depth_m": free(4), "err_px": Box(0.0, np.inf, (), np.float64), "q_rad": q_rad,
            "camera_jacobian": free(6, 5), "image_jacobian_px": free(8, 5), "ibvs_qdot_radps": free(5)}


def _spaces(c: Any, obs_mode: str, action_mode: str) -> Tuple[Dict, Box]:
    """The observation and action spaces of a mode (docs/api.md)."""
    w, h = c.width, c.height
    # a joint reading may pass its range by the solver's tolerance; its speed is held by the simulator's
    # speed stops, Table 1 plus the motors' overshoot, to the solver's rounding (a reading was seen one ulp
    # above the stop) (docs/api.md: measured bounds)
    q_margin, speed_bound = np.deg2rad(1.0), c.joint_speed_bound_radps * (1 + 1e-12)
    corners = Box(-1.0, np.tile([w - 1.0, h - 1.0], (4, 1)), (4, 2), np.float64)
    joints = {
        "q_rad": Box(c.joint_lower_rad - q_margin, c.joint_upper_rad + q_margin, (5,), np.float64),
        "qdot_radps": Box(-speed_bound, speed_bound, (5,), np.float64),
        "time_s": Box(0.0, c.timeout_s + c.frame_period_s, (), np.float64),
    }
    camera = {"image": Box(0, 255, (h, w, 3), np.uint8)} if obs_mode == "rgb" else {}
    if action_mode == "servo":
        spaces = dict(camera, **servo_spaces(c, joints["q_rad"]))
        joints = {}
    elif obs_mode == "state":
        spaces = {"cube_position_m": Box(-np.inf, np.inf, (3,), np.float64),
                  "cube_quaternion_wxyz": Box(-1.0, 1.0, (4,), np.float64),
                  "cube_velocity_mps": Box(-np.inf, np.inf, (3,), np.float64),
                  "true_corners_px": corners, "true_corners_visible": Box(0, 1, (4,), np.int8)}
    else:
        spaces = dict(camera, corners_px=corners, corners_visible=Box(0, 1, (4,), np.int8),
                      face_found=Box(0, 1, (), np.int8))
    if action_mode == "servo":
        action = Box(-c.max_speed_radps, c.max_speed_radps, (5,), np.float64)
    else:
        action = Box(np.append(-c.max_speed_radps, 0.0), np.append(c.max_speed_radps, 1.0), (6,), np.float64)
    return Dict(dict(spaces, **joints)), action


class Env:
    """The arm, camera, perception and judge of a scenario, stepped by the caller.

    Env(scenario=None, seed=None, render_mode=None, urdf=None, obs_mode="rgb", reward_mode="sparse",
    reward_weights=None, action_mode="full", **overrides): scenario is a YAML file
    (None: the built-in set-up); overrides are scenario keys, dotted keys through ** or with "__" for the
    dots: Env("paper.yaml", **{"motion.speed_mps": 0.02}) or Env("paper.yaml", motion__speed_mps=0.02).
    reset(seed=S) starts episode 0 of base seed S, each reset() without a seed the next episode: episode k
    is drawn exactly as episode k of `vsgrasp run --seed S`.

    observation (a dict), by obs_mode:
    - "rgb" (the default): image (H, W, 3) uint8, a read-only view of the camera buffer that the next step()
      overwrites (copy it to keep it); corners_px (4, 2) float64, the detected top corners (-1 where not
      found); corners_visible (4,) int8; face_found int8 (the detector found the whole face); q_rad,
      qdot_radps (5,) float64, the joint readings; time_s.
    - "corners": the same render and detector, without the image (the perception output and the joints).
    - "state", PRIVILEGED: the simulator's truth, no render and no perception (the physics-only speed):
      cube_position_m (3,), cube_quaternion_wxyz (4,), cube_velocity_mps (3,), true_corners_px (4, 2) (-1
      where outside the image), true_corners_visible (4,) int8, q_rad, qdot_radps, time_s. A result of a
      policy trained on it is not a perception result; info["privileged"] says so on every step.
    action, by action_mode: "full" (the default) an array of 6, five joint speed targets [rad/s] within
    Table 1 and the gripper (0 open, >= 0.5 closes, for good); "servo": ibvs's grasp stage runs search,
    approach, descent, close and lift, a step is one frame on which it servoes, the action is the servo
    law's five joint speeds and the observation the servo frame a ServoLaw's command(s) gets (with "image"
    under obs_mode "rgb"), so a policy trained so runs unchanged as a ServoLaw in vsgrasp.run. reward, by
    reward_mode: "sparse" (the default) 1 on the step whose judge declares
    success, else 0; "dense" the weighted sum of the terms of vsgrasp.rewards (image error, hand-to-cube
    distance, grasp, lift, success; reward_weights={"lift": 5.0, ...} changes weights), each term in
    info["reward_terms"]. terminated: the episode ended with an outcome other than timeout; truncated: the
    scenario's episode timeout. info: obs_mode, privileged, phase, face_status, episode, seed, and when the
    episode has ended outcome, reason and result (its results.jsonl line); info["ground_truth"] is the
    simulator's truth (cube pose and velocity, TCP, finger forces, true corners), privileged: for logging,
    rewards and evaluation, never for a controller."""

    metadata: dict[str, Any] = {"render_modes": ["rgb_array"]}

    def __init__(self, scenario: Union[str, "os.PathLike[str]", None] = None, seed: Optional[int] = None,
                 render_mode: Optional[str] = None, urdf: Union[str, "os.PathLike[str]", None] = None,
                 obs_mode: str = "rgb", reward_mode: str = "sparse",
                 reward_weights: Optional[dict[str, float]] = None, action_mode: str = "full",
                 **overrides: Any) -> None:
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode {render_mode!r}: one of None, 'rgb_array'")
        if obs_mode not in OBS_MODES:
            raise ValueError(f"obs_mode {obs_mode!r}: one of {', '.join(map(repr, OBS_MODES))}")
        if reward_mode not in REWARD_MODES:
            raise ValueError(f"reward_mode {reward_mode!r}: one of {', '.join(map(repr, REWARD_MODES))}")
        if render_mode == "rgb_array" and obs_mode == "state":
            raise ValueError("render_mode 'rgb_array' needs the camera: obs_mode 'rgb' or 'corners'")
        if reward_weights is not None and reward_mode != "dense":
            raise ValueError("reward_weights: only with reward_mode 'dense'")
        if action_mode not in ACTION_MODES:
            raise ValueError(f"action_mode {action_mode!r}: one of {', '.join(map(repr, ACTION_MODES))}")
        if action_mode == "servo" and obs_mode == "state":
            raise ValueError("action_mode 'servo' servoes on the camera: obs_mode 'rgb' or 'corners'")
        self.obs_mode, self.reward_mode, self.action_mode = obs_mode, reward_mode, action_mode
        self.privileged = obs_mode in PRIVILEGED_OBS_MODES
        self.reward_weights = DenseRewardWeights.from_mapping(reward_weights)
        sets = [_override(k, v) for k, v in overrides.items()]
        self._core = _vsgrasp.EnvCore("" if scenario is None else os.fspath(scenario), sets,
                                      os.fspath(urdf) if urdf else "", obs_mode != "state",
                                      action_mode == "servo")
        self.render_mode = render_mode
        self._seed = seed
        self.metadata = dict(self.metadata, render_fps=round(1.0 / self._core.frame_period_s))
        self.observation_space, self.action_space = _spaces(self._core, obs_mode, action_mode)
        self._ended = False
        self._start_cube_z_m = 0.0
        self._read: dict[str, Any] = {}  # what the core gave at this step (_truth, _camera)
        self._reference_px = self._core.reference_corners_px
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
        spaces and np_random seeded with S), options={"episode": K} episode K of it (a recorded demo's, to
        replay it); without: the next episode of the current base seed."""
        seed = self._seed if seed is None else seed
        self._seed = None  # the constructor's seed applies to the first reset only
        if seed is not None:
            self.action_space.seed(seed)
            self.observation_space.seed(seed)
            self._np_random = np.random.default_rng(seed)
        episode = (options or {}).get("episode", 0)
        if episode and seed is None:
            raise ValueError("reset(options={'episode': K}) needs seed=S: episode K of base seed S")
        if not isinstance(episode, int) or isinstance(episode, bool) or episode < 0:
            raise ValueError(f"reset: options['episode'] = {episode!r}: a whole number >= 0")
        result = self._core.reset(seed, episode)
        self._ended = result is not None
        self._read = {}
        self._start_cube_z_m = float(self._truth()["cube_position_m"][2])
        return self._observation(), self._info(result, None)

    def step(self, action: Any) -> Tuple[Observation, float, bool, bool, Info]:
        """Applies the action for one camera frame; returns (observation, reward, terminated, truncated,
        info) as the class docstring describes. Raises ValueError for an action of the wrong shape, type or
        gripper value, RuntimeError after the episode ended (call reset()) or after close()."""
        if self._core.closed:
            raise RuntimeError("Env.step: the environment is closed")
        if self._ended:
            raise RuntimeError("Env.step: the episode has ended; call reset()")
        a = np.asarray(action)
        if self.action_mode == "servo":
            if a.dtype.kind not in "fiu" or a.shape != (5,):
                raise ValueError(f"action: shape {a.shape} dtype {a.dtype}; expected 5 real numbers (the servo "
                                 "law's joint speeds in rad/s)")
            return self._stepped(*self._core.step_servo(a.astype(np.float64)))
        if a.dtype.kind not in "fiu" or a.shape != (6,):
            raise ValueError(f"action: shape {a.shape} dtype {a.dtype}; expected 6 real numbers (5 joint "
                             "speeds in rad/s, the gripper in [0, 1])")
        a = a.astype(np.float64)
        if not (0.0 <= a[5] <= 1.0):
            raise ValueError(f"action[5] (gripper) = {a[5]}: allowed [0, 1], >= 0.5 closes")
        return self._stepped(*self._core.step(a[:5], bool(a[5] >= 0.5)))

    def _stepped(self, reward: float, terminated: bool, truncated: bool, result: Optional[dict[str, Any]]
                 ) -> Tuple[Observation, float, bool, bool, Info]:
        self._read = {}
        self._ended = result is not None
        observation = self._observation()
        terms = None
        if self.reward_mode == "dense":
            terms = self._dense_terms(observation, reward > 0)
            reward = weighted_sum(terms, self.reward_weights)
        return observation, reward, terminated, truncated, self._info(result, terms)

    def render(self) -> Optional[np.ndarray]:
        """The current eye-in-hand frame, (H, W, 3) uint8 (render_mode 'rgb_array'); None otherwise."""
        return self._core.image() if self.render_mode == "rgb_array" else None

    @property
    def scenario_hash(self) -> str:
        """The resolved scenario's hash (a run folder's identity.scenario_hash for the same scenario)."""
        return self._core.scenario_hash

    @property
    def lift_m(self) -> float:
        """The scenario's lift height (grasp.lift_m) [m]: the dense reward's lift term is 1 there."""
        return self._core.lift_m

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
        if self.action_mode == "servo":
            camera = {"image": self._core.image()} if self.obs_mode == "rgb" else {}
            return dict(camera, **self._core.servo_input())
        o = self._camera()
        joints = {"q_rad": o["q_rad"], "qdot_radps": o["qdot_radps"], "time_s": np.float64(o["time_s"])}
        if self.obs_mode == "state":
            t = self._truth()
            px, visible = self._true_corners(t["true_corners_px"])
            truth = {k: t[k].copy() for k in ("cube_position_m", "cube_quaternion_wxyz", "cube_velocity_mps")}
            return dict(truth, true_corners_px=px, true_corners_visible=visible, **joints)
        camera = {"image": self._core.image()} if self.obs_mode == "rgb" else {}
        return dict(camera, corners_px=o["corners_px"], corners_visible=o["corners_visible"].astype(np.int8),
                    face_found=np.int8(o["face_status"] == "found"), **joints)

    def _truth(self) -> dict[str, Any]:
        """The simulator's truth at this step, read from the core once a step."""
        if "truth" not in self._read:
            self._read["truth"] = self._core.truth()
        return self._read["truth"]

    def _camera(self) -> dict[str, Any]:
        """The camera frame's detection and the joint readings, read from the core once a step."""
        if "camera" not in self._read:
            self._read["camera"] = self._core.observation()
        return self._read["camera"]

    def _true_corners(self, true_px: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        """The true corners inside the image, -1 elsewhere (behind the camera or off the image)."""
        w, h = self._core.width, self._core.height
        with np.errstate(invalid="ignore"):
            inside = np.all(np.isfinite(true_px), axis=1) & np.all((true_px >= 0) & (true_px <= [w - 1, h - 1]),
                                                                   axis=1)
        return np.where(inside[:, None], true_px, -1.0), inside.astype(np.int8)

    def _dense_terms(self, observation: Observation, success: bool) -> dict[str, float]:
        truth = self._truth()
        if self.obs_mode == "state":
            px, visible = observation["true_corners_px"], observation["true_corners_visible"]
        else:  # the camera frame's detected corners (also in the servo mode, whose observation is the servo's)
            o = self._camera()
            px, visible = o["corners_px"], o["corners_visible"]
        return dense_terms(truth, px, visible, self._reference_px, self._start_cube_z_m, self._core.lift_m,
                           success)

    def _info(self, result: Optional[dict[str, Any]], reward_terms: Optional[dict[str, float]]) -> Info:
        o = self._camera()
        info = {"obs_mode": self.obs_mode, "action_mode": self.action_mode, "privileged": self.privileged,
                "phase": self._core.phase(),
                "face_status": o["face_status"], "episode": self._core.episode, "seed": self._core.base_seed,
                "ground_truth": self._truth()}
        if reward_terms is not None:
            info["reward_terms"] = reward_terms
        if result is not None:
            info.update(outcome=result["outcome"], reason=result["reason"], result=result)
        return info
