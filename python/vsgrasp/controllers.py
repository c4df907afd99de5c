"""Your controller on vsgrasp's arm, camera, perception and judge: the two interfaces and their registration
(vsgrasp.run takes either)."""

from __future__ import annotations

import re
from typing import Any, Dict, Optional, Union

import numpy as np

from . import _vsgrasp


class ServoLaw:
    """Replaces only the image-Jacobian step of the grasp stage (track and visual descent); the stage's
    search, coarse approach, descent, close, lift and hold stay. Override command(); reset() and pause()
    are optional. `name` is the value of --controller, `version` goes into the run's identity."""

    name: Optional[str] = None
    version: str = "0"

    def reset(self, info: Dict[str, Any]) -> None:
        """Start of an episode. info: seed, scenario, intrinsics {fx, fy, cx, cy, width, height},
        frame_period_s, max_speed_radps, joint_lower_rad, joint_upper_rad (numpy arrays of 5)."""

    def command(self, servo: Dict[str, Any]) -> Optional[np.ndarray]:
        """One servoing frame -> 5 joint speeds [rad/s] within max_speed_radps, or None to give the frame
        up (the stage re-approaches). servo: t_s, features_px (4, 2), reference_px (4, 2),
        feature_velocity_pxps, reference_velocity_pxps, used (4,), corner_depth_m (4,), err_px, q_rad (5,),
        camera_jacobian (6, 5), image_jacobian_px (8, 5), ibvs_qdot_radps (5,): the shipped servo's command."""
        raise NotImplementedError

    def pause(self, t_s: float) -> None:
        """A frame on which the stage does not servo (the servo segment ends)."""


class Controller:
    """A full controller: each camera frame's perception output and joint readings in, 5 joint speeds
    and the gripper command out. The phases follow from the gripper (docs/api.md): close at >= 0.5, the
    jaws close for grasp.close_time_s, then lift by grasp.lift_m and hold; the judge decides."""

    name: Optional[str] = None
    version: str = "0"

    def reset(self, info: Dict[str, Any]) -> None:
        """Start of an episode (as ServoLaw.reset)."""

    def update(self, obs: Dict[str, Any]) -> np.ndarray:
        """obs: time_s, corners_px (4, 2; -1 where not found), corners_visible (4,), q_rad (5,),
        qdot_radps (5,) -> an array of 6: five joint speeds [rad/s] and the gripper (0 open, 1 close)."""
        raise NotImplementedError


class ControllerError(RuntimeError):
    """Episodes of a run ended with controller_error (the controller raised, or returned a command of
    the wrong shape, dtype, NaN or beyond Table 1). The run folder is complete and valid: .summary is its
    summary.json, .folder its path, .errors the (episode, reason) pairs."""

    def __init__(self, message: str, summary: Dict[str, Any], folder: str, errors: list) -> None:
        super().__init__(message)
        self.summary, self.folder, self.errors = summary, folder, errors


def _kind_of(controller: Any) -> str:
    cls = controller if isinstance(controller, type) else type(controller)
    if issubclass(cls, ServoLaw) or (not issubclass(cls, Controller) and hasattr(cls, "command")):
        return "servo_law"
    if issubclass(cls, Controller) or hasattr(cls, "update"):
        return "controller"
    raise TypeError(f"controller: {cls.__name__} is neither a vsgrasp.ServoLaw (command(servo)) nor a "
                    "vsgrasp.Controller (update(obs)), nor the name of a shipped controller")


def _name_of(controller: Any) -> str:
    name = getattr(controller, "name", None)
    if not name:
        cls = controller if isinstance(controller, type) else type(controller)
        name = re.sub(r"(?<!^)(?=[A-Z])", "_", cls.__name__).lower()
    return str(name)


def register(controller: Union[str, ServoLaw, Controller, type]) -> str:
    """The --controller name of `controller`: a shipped controller's name as given, or your ServoLaw /
    Controller (instance or class) registered under its `name` (default: the class name in snake_case)."""
    if isinstance(controller, str):
        return controller
    name = _name_of(controller)
    version = str(getattr(controller, "version", "0"))
    doc = (getattr(controller, "__doc__", None) or "").strip().splitlines()
    _vsgrasp.register_controller(name, version, _kind_of(controller), doc[0] if doc else "", controller)
    return name
