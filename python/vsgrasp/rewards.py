"""The dense reward of vsgrasp.Env(reward_mode="dense"): a weighted sum of documented terms, each logged in
info["reward_terms"] (docs/api.md, "Observation and reward modes"). The terms may use the simulator's truth
(hand-to-cube distance, finger forces, cube height), as rewards in simulation do; the observation does not
(except obs_mode="state", which is privileged)."""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any, Dict, Mapping, Optional

import numpy as np

GRIP_FORCE_N = 0.5  # both fingers press the cube harder than this: the grasp term is on
IMAGE_SCALE_PX = 100.0  # the image term is -1 at this mean corner distance from s* and beyond


@dataclass(frozen=True)
class DenseRewardWeights:
    """The weight of each term; a step's reward is the sum of weight x term."""

    image: float = 1.0      # -(mean distance of the seen corners from s*) / IMAGE_SCALE_PX, in [-1, 0]; -1 unseen
    distance: float = 1.0   # -(hand-to-cube distance) / 0.1 m
    grasp: float = 0.5      # +1 while both fingers press the cube (> GRIP_FORCE_N)
    lift: float = 2.0       # +(cube height above its start) / the scenario's lift height, in [0, 1], while gripped
    success: float = 10.0   # +1 on the step whose judge declares success (the sparse reward)

    @classmethod
    def from_mapping(cls, weights: Optional[Mapping[str, float]]) -> "DenseRewardWeights":
        if weights is None:
            return cls()
        names = {f.name for f in fields(cls)}
        unknown = sorted(set(weights) - names)
        if unknown:
            raise ValueError(f"reward_weights: unknown term {unknown[0]!r}; the terms are {sorted(names)}")
        return cls(**{k: float(v) for k, v in weights.items()})


def image_term(corners_px: np.ndarray, visible: np.ndarray, reference_px: np.ndarray) -> float:
    """-(mean distance of each visible corner from the nearest corner of s*, the grasp stage's reference at
    its approach pose) / IMAGE_SCALE_PX, clipped to [-1, 0]; -1 when no corner is visible. Nearest, so that
    it needs no corner order."""
    seen = corners_px[visible.astype(bool)]
    if len(seen) == 0:
        return -1.0
    nearest = np.min(np.linalg.norm(seen[:, None, :] - reference_px[None, :, :], axis=2), axis=1)
    return -float(min(1.0, nearest.mean() / IMAGE_SCALE_PX))


def dense_terms(truth: Mapping[str, Any], corners_px: np.ndarray, visible: np.ndarray, reference_px: np.ndarray,
                start_cube_z_m: float, lift_m: float, success: bool) -> Dict[str, float]:
    """Each term of the dense reward on one step (before weighting)."""
    gripped = bool(np.all(np.asarray(truth["finger_forces_n"]) > GRIP_FORCE_N))
    rise = float(truth["cube_position_m"][2]) - start_cube_z_m
    return {
        "image": image_term(corners_px, visible, reference_px),
        "distance": -float(np.linalg.norm(np.asarray(truth["tcp_position_m"]) - truth["cube_position_m"])) / 0.1,
        "grasp": 1.0 if gripped else 0.0,
        "lift": float(np.clip(rise / lift_m, 0.0, 1.0)) if gripped else 0.0,
        "success": 1.0 if success else 0.0,
    }


def weighted_sum(terms: Mapping[str, float], weights: DenseRewardWeights) -> float:
    return float(sum(getattr(weights, name) * value for name, value in terms.items()))
