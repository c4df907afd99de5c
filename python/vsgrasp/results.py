"""Reading a run folder: its episodes (results.jsonl), its summary and an episode's trajectory."""

from __future__ import annotations

import json
import os
from typing import Any, Dict, List, Tuple, Union

import numpy as np

PathLike = Union[str, "os.PathLike[str]"]


def load_results(folder: PathLike, as_array: bool = False) -> Union[List[Dict[str, Any]], np.ndarray]:
    """The episodes of a run folder, in run order: a list of dicts (one results.jsonl line each), or with
    as_array=True a numpy structured array of the fields every episode has that are numbers, booleans or
    strings (lists and nested objects left out). Raises FileNotFoundError when the folder has no
    results.jsonl."""
    path = os.path.join(os.fspath(folder), "results.jsonl")
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: no results.jsonl; is {folder} a vsgrasp run folder?")
    with open(path) as f:
        episodes = [json.loads(line) for line in f if line.strip()]
    if not as_array:
        return episodes
    if not episodes:
        return np.zeros(0)
    fields: List[Tuple[str, Any]] = []
    for key, value in episodes[0].items():
        if not all(key in e for e in episodes):
            continue
        if isinstance(value, bool):
            fields.append((key, np.bool_))
        elif isinstance(value, int) and key != "seed":
            fields.append((key, np.int64))
        elif key == "seed":
            fields.append((key, np.uint64))
        elif isinstance(value, float) or value is None:
            fields.append((key, np.float64))
        elif isinstance(value, str):
            fields.append((key, f"U{max(len(e[key]) for e in episodes) or 1}"))
    out = np.zeros(len(episodes), dtype=fields)
    for i, e in enumerate(episodes):
        for key, _ in fields:
            out[i][key] = np.nan if e[key] is None else e[key]
    return out


def load_summary(folder: PathLike) -> Dict[str, Any]:
    """summary.json of a run folder as a dict."""
    with open(os.path.join(os.fspath(folder), "summary.json")) as f:
        return json.load(f)


def load_trajectory(folder: PathLike, episode: int = 0) -> np.ndarray:
    """episode_NNNN/trajectory.csv as a numpy structured array (one field per column)."""
    path = os.path.join(os.fspath(folder), f"episode_{episode:04d}", "trajectory.csv")
    return np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8")
