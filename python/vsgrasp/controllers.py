"""Your controller on vsgrasp's arm, camera, perception and judge: the two interfaces and vsgrasp.run."""

import json
import os
import re

from . import _vsgrasp


class ServoLaw:
    """Replaces only the image-Jacobian step of the grasp stage (track and visual descent); the stage's
    search, coarse approach, descent, close, lift and hold stay. Override command(); reset() and pause()
    are optional. `name` is the value of --controller, `version` goes into the run's identity."""

    name = None
    version = "0"

    def reset(self, info):
        """Start of an episode. info: seed, scenario, intrinsics {fx, fy, cx, cy, width, height},
        frame_period_s, max_speed_radps, joint_lower_rad, joint_upper_rad (numpy arrays of 5)."""

    def command(self, servo):
        """One servoing frame -> 5 joint speeds [rad/s] within max_speed_radps, or None to give the frame
        up (the stage re-approaches). servo: t_s, features_px (4, 2), reference_px (4, 2),
        feature_velocity_pxps, reference_velocity_pxps, used (4,), corner_depth_m (4,), err_px, q_rad (5,),
        camera_jacobian (6, 5), image_jacobian_px (8, 5), ibvs_qdot_radps (5,): the shipped servo's command."""
        raise NotImplementedError

    def pause(self, t_s):
        """A frame on which the stage does not servo (the servo segment ends)."""


class Controller:
    """A full controller: each camera frame's perception output and joint readings in, 5 joint speeds
    and the gripper command out. The phases follow from the gripper (docs/api.md): close at >= 0.5, the
    jaws close for grasp.close_time_s, then lift by grasp.lift_m and hold; the judge decides."""

    name = None
    version = "0"

    def reset(self, info):
        """Start of an episode (as ServoLaw.reset)."""

    def update(self, obs):
        """obs: time_s, corners_px (4, 2; -1 where not found), corners_visible (4,), q_rad (5,),
        qdot_radps (5,) -> an array of 6: five joint speeds [rad/s] and the gripper (0 open, 1 close)."""
        raise NotImplementedError


class ControllerError(RuntimeError):
    """Episodes of a run ended with controller_error (the controller raised, or returned a command of
    the wrong shape, dtype, NaN or beyond Table 1). The run folder is complete and valid: .summary is its
    summary.json, .folder its path, .errors the (episode, reason) pairs."""

    def __init__(self, message, summary, folder, errors):
        super().__init__(message)
        self.summary, self.folder, self.errors = summary, folder, errors


def _kind_of(controller):
    cls = controller if isinstance(controller, type) else type(controller)
    if issubclass(cls, ServoLaw) or (not issubclass(cls, Controller) and hasattr(cls, "command")):
        return "servo_law"
    if issubclass(cls, Controller) or hasattr(cls, "update"):
        return "controller"
    raise TypeError(f"controller: {cls.__name__} is neither a vsgrasp.ServoLaw (command(servo)) nor a "
                    "vsgrasp.Controller (update(obs)), nor the name of a shipped controller")


def _name_of(controller):
    name = getattr(controller, "name", None)
    if not name:
        cls = controller if isinstance(controller, type) else type(controller)
        name = re.sub(r"(?<!^)(?=[A-Z])", "_", cls.__name__).lower()
    return str(name)


def _flag_list(flags):
    out = []
    for key, value in flags.items():
        flag = "--" + key.replace("_", "-")
        if key in ("set", "sets"):
            flag = "--set"
        if value is None or value is False:
            continue
        if value is True:
            out.append(flag)
        elif isinstance(value, (list, tuple)):
            for v in value:
                out += [flag, str(v)]
        else:
            out += [flag, str(value)]
    return out


def run(scenario=None, controller="ibvs", episodes=10, seed=1, out=None, jobs=1, **flags):
    """Runs a batch as `vsgrasp run` does and writes the same run folder (manifest.json, results.jsonl,
    summary.json, per-episode trajectory.csv and plot.png, ...); returns summary.json as a dict.

    controller: the name of a shipped controller (ibvs, firl, oracle, still) or your ServoLaw / Controller
    (an instance, reused with reset() per episode, or a class, one instance per episode). Other keyword
    arguments are run's flags: set=["motion.speed_mps=0.02"], overwrite=True, resume="folder",
    frames=10, video=True, fig7=True, predictor="none", quiet=True, ... With jobs > 1 the episodes run in
    forked worker processes, each with its own copy of the controller."""
    if isinstance(controller, str):
        name = controller
    else:
        name = _name_of(controller)
        version = str(getattr(controller, "version", "0"))
        doc = (getattr(controller, "__doc__", None) or "").strip().splitlines()
        _vsgrasp.register_controller(name, version, _kind_of(controller), doc[0] if doc else "", controller)
    args = ["--controller", name, "--episodes", str(episodes), "--seed", str(seed), "--jobs", str(jobs)]
    if scenario is not None:
        args += ["--scenario", os.fspath(scenario)]
    if out is not None:
        args += ["--out", os.fspath(out)]
    args += _flag_list(flags)
    summary = _vsgrasp.run_flags(args)
    if summary.get("outcomes", {}).get("controller_error", 0):
        folder = os.fspath(out or flags.get("resume") or os.path.join("out", summary["scenario"]))
        errors = []
        with open(os.path.join(folder, "results.jsonl")) as f:
            for line in f:
                r = json.loads(line)
                if r["outcome"] == "controller_error":
                    errors.append((r["episode"], r["reason"]))
        raise ControllerError(f"{len(errors)} of {summary['episodes']} episodes ended with controller_error; "
                              f"episode {errors[0][0]}: {errors[0][1]} (the run folder {folder} is complete)",
                              summary, folder, errors)
    return summary
