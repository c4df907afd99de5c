"""Batches and trainings from Python: vsgrasp.run and vsgrasp.train take typed keyword arguments, map them
onto the library's RunRequest and TrainRequest (runs/study), and return a typed result. The run folder is
the one `vsgrasp run` / `vsgrasp train` writes for the same request."""

from __future__ import annotations

import functools
import inspect
import json
import os
import pathlib
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, TypeVar, Union

from . import _vsgrasp
from .controllers import Controller, ControllerError, ServoLaw, register

PathLike = Union[str, "os.PathLike[str]"]
ControllerSpec = Union[str, ServoLaw, Controller, type]
_F = TypeVar("_F", bound=Callable[..., Any])
_MAX_SEED = 2**64 - 1


def _keywords_named(function: _F) -> _F:
    """A call with an unknown keyword (or a missing or extra argument) raises TypeError naming it and the
    keywords the function takes."""
    signature = inspect.signature(function)

    @functools.wraps(function)
    def checked(*args: Any, **kwargs: Any) -> Any:
        try:
            signature.bind(*args, **kwargs)
        except TypeError as e:
            valid = ", ".join(signature.parameters)
            raise TypeError(f"{function.__name__}(): {e}; it takes: {valid}") from None
        return function(*args, **kwargs)

    return checked  # type: ignore[return-value]


def _check(function: str, name: str, value: Any, kind: str) -> None:
    """Refuses a value of the wrong type with TypeError naming the argument (bool is no int here)."""
    ok = {
        "int": isinstance(value, int) and not isinstance(value, bool),
        "float": isinstance(value, (int, float)) and not isinstance(value, bool),
        "bool": isinstance(value, bool),
        "str": isinstance(value, str),
        "path": isinstance(value, (str, os.PathLike)),
        "strings": isinstance(value, (list, tuple)) and all(isinstance(v, str) for v in value),
    }[kind]
    if value is not None and not ok:
        wanted = {"path": "a str or os.PathLike", "strings": "a list of str"}.get(kind, kind)
        raise TypeError(f"{function}(): {name} must be {wanted}, not {type(value).__name__} ({value!r})")
    if kind == "int" and name in ("seed", "eval_seed") and not 0 <= value <= _MAX_SEED:
        raise ValueError(f"{function}(): {name} = {value}: a seed is a whole number from 0 to {_MAX_SEED}")


def _fields(function: str, values: Dict[str, Any], kinds: Dict[str, str]) -> Dict[str, Any]:
    out = {}
    for name, kind in kinds.items():
        value = values[name]
        _check(function, name, value, kind)
        if kind == "path" and value is not None:
            value = os.fspath(value)
        elif kind == "strings":
            value = list(value)
        out[name] = value
    return out


@dataclass(frozen=True)
class RunResult:
    """A finished batch: summary is its summary.json, folder the run folder, results its episodes
    (results.jsonl, one dict each, in run order)."""

    summary: Dict[str, Any]
    folder: pathlib.Path
    results: List[Dict[str, Any]] = field(repr=False)

    @property
    def successes(self) -> int:
        return int(self.summary["successes"])

    @property
    def episodes(self) -> int:
        return int(self.summary["episodes"])


@dataclass(frozen=True)
class TrainResult:
    """A finished training: summary is its summary.json, folder the training's folder, weights its
    weights.ckpt (a file `run(..., controller="firl", weights=...)` takes)."""

    summary: Dict[str, Any]
    folder: pathlib.Path

    @property
    def weights(self) -> pathlib.Path:
        return self.folder / "weights.ckpt"


_RUN_KINDS = {  # every field but the controller
    "scenario": "path", "episodes": "int", "seed": "int", "out": "path", "jobs": "int",
    "sets": "strings", "resume": "path", "overwrite": "bool", "first_episode": "int", "urdf": "path",
    "speed_mps": "float", "shard": "str", "quiet": "bool", "predictor": "str", "frames": "int",
    "video": "bool", "log_steps": "bool", "fig7": "bool", "rule": "str", "weights": "path", "freeze": "bool",
}


def _read_results(folder: pathlib.Path) -> List[Dict[str, Any]]:
    with open(folder / "results.jsonl") as f:
        return [json.loads(line) for line in f if line.strip()]


@_keywords_named
def run(scenario: Optional[PathLike] = None, controller: ControllerSpec = "ibvs", *, episodes: int = 10,
        seed: int = 1, out: Optional[PathLike] = None, jobs: int = 1, sets: Sequence[str] = (),
        resume: Optional[PathLike] = None, overwrite: bool = False, first_episode: int = 0,
        urdf: Optional[PathLike] = None, speed_mps: Optional[float] = None, shard: Optional[str] = None,
        quiet: bool = False, predictor: str = "kalman", frames: int = 0, video: bool = False,
        log_steps: bool = False, fig7: bool = False, rule: Optional[str] = None,
        weights: Optional[PathLike] = None, freeze: bool = False) -> RunResult:
    """Runs a batch as `vsgrasp run` does and writes the same run folder (manifest.json, results.jsonl,
    summary.json, per-episode trajectory.csv and plot.png, ...); returns a RunResult.

    scenario: a scenario YAML (None: the built-in set-up). controller: the name of a shipped controller
    (ibvs, firl, oracle, still) or your ServoLaw / Controller (an instance, reused with reset() per
    episode, or a class, one instance per episode). The keywords are `vsgrasp run`'s flags: sets is a list
    of "KEY=VALUE" scenario overrides (--set), out the output folder (None: out/<scenario name>), resume
    the folder of an interrupted run, jobs the worker processes (0: one per core; each gets its own copy
    of a Python controller), speed_mps the cube speed (None: the scenario's), frames every K-th frame as
    PNG, rule / weights / freeze the firl learner's. Raises TypeError for an unknown keyword or a value of
    the wrong type, ValueError for a value the run refuses (naming it), ControllerError when episodes
    ended with controller_error (the folder is complete), KeyboardInterrupt when interrupted."""
    fields = _fields("run", dict(locals()), _RUN_KINDS)
    fields["controller"] = register(controller)  # a TypeError for what is neither a name nor a controller
    summary, folder = _vsgrasp.run_request(fields)
    result = RunResult(summary, pathlib.Path(folder), _read_results(pathlib.Path(folder)))
    errors = [(r["episode"], r["reason"]) for r in result.results if r["outcome"] == "controller_error"]
    if errors:
        raise ControllerError(f"{len(errors)} of {result.episodes} episodes ended with controller_error; "
                              f"episode {errors[0][0]}: {errors[0][1]} (the run folder {folder} is complete)",
                              summary, folder, errors)
    return result


_TRAIN_KINDS = {
    "scenario": "path", "rule": "str", "episodes": "int", "seed": "int", "out": "path", "init": "path",
    "resume": "bool", "overwrite": "bool", "eval_every": "int", "eval_episodes": "int", "eval_seed": "int",
    "sets": "strings",
}


@_keywords_named
def train(scenario: Optional[PathLike] = None, *, rule: Optional[str] = None, episodes: int = 100,
          seed: int = 1, out: Optional[PathLike] = None, init: Optional[PathLike] = None,
          resume: bool = False, overwrite: bool = False, eval_every: Optional[int] = None,
          eval_episodes: int = 10, eval_seed: int = 9000, sets: Sequence[str] = ()) -> TrainResult:
    """Trains the FIRL-DRNN learner as `vsgrasp train` does (docs/firl.md) and writes the same folder
    (learning_curve.csv, weights.ckpt, fig6.png, held_out.csv, summary.json, ...); returns a TrainResult.

    rule: paper or srv (None: the scenario's controller.firl.rule); init: a weights file to start from;
    eval_every: a held-out evaluation every K episodes (None: a tenth of the episodes, none below 20;
    0: never) on eval_episodes episodes of eval_seed; resume continues OUT.partial. Raises as run()."""
    fields = _fields("train", dict(locals()), _TRAIN_KINDS)
    summary, folder = _vsgrasp.train_request(fields)
    return TrainResult(summary, pathlib.Path(folder))


@dataclass(frozen=True)
class BenchResult:
    """A finished bench: bench is its bench.json (None for one shard of several: `vsgrasp merge` writes
    it), folder the bench folder (docs/bench.md)."""

    bench: Optional[Dict[str, Any]]
    folder: pathlib.Path

    def score(self, controller: str) -> float:
        """The controller's mean success over the cells (its `score.mean`)."""
        if self.bench is None:
            raise ValueError(f"{self.folder} is one shard of a bench: merge the shards for its scores")
        return float(self.bench["controllers"][controller]["score"]["mean"])


_BENCH_KINDS = {
    "suite": "path", "split": "str", "max_episodes": "int", "out": "path", "resume": "path",
    "overwrite": "bool", "shard": "str", "jobs": "int", "video": "bool", "quiet": "bool",
}


@_keywords_named
def bench(suite: PathLike, controllers: Sequence[ControllerSpec], *, split: str = "test",
          max_episodes: int = 0, out: Optional[PathLike] = None, resume: Optional[PathLike] = None,
          overwrite: bool = False, shard: Optional[str] = None, jobs: int = 1, video: bool = False,
          quiet: bool = False) -> BenchResult:
    """Runs a benchmark suite as `vsgrasp bench` does and writes the same bench folder; returns a
    BenchResult.

    suite: a suite file (e.g. assets/suites/v1.yaml). controllers: each the --controllers text of a
    shipped controller ("ibvs", "firl:rule=paper", "ibvs:controller.variant=plain") or your ServoLaw /
    Controller (an instance or a class, named by its `name`). split: dev or test; max_episodes caps every
    cell (a smoke run, labelled capped in bench.json); resume continues an interrupted bench folder; shard
    "i/N" runs every cell's episodes i mod N. Raises as run()."""
    fields = _fields("bench", dict(locals()), _BENCH_KINDS)
    if isinstance(controllers, (str, bytes)) or not isinstance(controllers, Sequence):
        raise TypeError(f"bench(): controllers must be a list of controllers, not {type(controllers).__name__}")
    fields["controllers"] = [register(c) for c in controllers]
    result, folder = _vsgrasp.bench_request(fields)
    return BenchResult(result, pathlib.Path(folder))
