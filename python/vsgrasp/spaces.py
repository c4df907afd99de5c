"""Observation and action spaces with Gymnasium's attribute names (shape, dtype, low, high, contains,
sample, seed), so that code written for gymnasium.spaces.Box / Dict reads them; no Gymnasium needed."""

from __future__ import annotations

from typing import Any, Dict as _Mapping, Iterable, Optional

import numpy as np


class Box:
    """Values of one shape and dtype with element-wise bounds low <= x <= high."""

    def __init__(self, low: Any, high: Any, shape: Iterable[int], dtype: Any) -> None:
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        self._rng = np.random.default_rng()

    def seed(self, seed: Optional[int] = None) -> None:
        self._rng = np.random.default_rng(seed)

    def contains(self, x: Any) -> bool:
        x = np.asarray(x)
        return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype, casting="same_kind")
                and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

    def sample(self) -> np.ndarray:
        if self.dtype.kind in "iub":
            return self._rng.integers(self.low, self.high, endpoint=True, size=self.shape).astype(self.dtype)
        low = np.where(np.isfinite(self.low), self.low, -1e3)
        high = np.where(np.isfinite(self.high), self.high, 1e3)
        return self._rng.uniform(low, high, size=self.shape).astype(self.dtype)

    def __repr__(self) -> str:
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class Dict:
    """A dict of named spaces."""

    def __init__(self, spaces: _Mapping[str, Box]) -> None:
        self.spaces = dict(spaces)

    def __getitem__(self, key: str) -> Box:
        return self.spaces[key]

    def keys(self) -> Iterable[str]:
        return self.spaces.keys()

    def seed(self, seed: Optional[int] = None) -> None:
        for i, space in enumerate(self.spaces.values()):
            space.seed(None if seed is None else seed + i)

    def contains(self, x: Any) -> bool:
        return (isinstance(x, dict) and x.keys() == self.spaces.keys()
                and all(space.contains(x[k]) for k, space in self.spaces.items()))

    def sample(self) -> _Mapping[str, np.ndarray]:
        return {k: space.sample() for k, space in self.spaces.items()}

    def __repr__(self) -> str:
        return "Dict(" + ", ".join(f"{k}: {v}" for k, v in self.spaces.items()) + ")"
