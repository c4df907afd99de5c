"""vsgrasp.VectorEnv: N vsgrasp.Env in worker processes, stepped as one batch, with Gymnasium 1.x's vector
API (num_envs, single_/observation_space, single_/action_space, reset, step, close) and its default
"next-step" autoreset. Observations travel through shared memory, commands and infos over pipes."""

from __future__ import annotations

import mmap
import multiprocessing
import multiprocessing.connection
import os
import signal
import time
import traceback
import weakref
from multiprocessing.shared_memory import SharedMemory
from typing import Any, Callable, Optional, Sequence, Tuple, Union

import numpy as np

from .spaces import Box, Dict

Observation = dict[str, np.ndarray]
Infos = dict[str, Any]
Seed = Union[int, Sequence[Optional[int]], None]

CLOSE_WAIT_S = 5.0  # how long close() waits for a worker to leave before it kills it


def _mapping(block: SharedMemory) -> mmap.mmap:
    """The parent's own mapping of a block, for its numpy arrays. numpy keeps the mmap as the arrays' base but
    no buffer export, so SharedMemory.close() would unmap its mapping under live arrays; this one is
    unmapped only when the last array viewing it is gone (copy=False observations stay readable after
    close()). POSIX shared memory is /dev/shm/<name> on Linux."""
    with open(os.path.join("/dev/shm", block.name), "r+b") as f:
        return mmap.mmap(f.fileno(), block.size)


def _worker(index: int, conn: multiprocessing.connection.Connection, scenario: Any,
            env_kwargs: dict[str, Any], num_envs: int) -> None:
    """One worker: makes the Env, reports its spaces, attaches the observation blocks, then serves
    ("reset", seed, options), ("step", action) and ("close",) until told to close or the parent goes."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle; it closes the workers
    # llvmpipe renders on LP_NUM_THREADS threads (default: one per core): the workers share the cores, as
    # `vsgrasp run --jobs` shares them, unless the caller set it
    os.environ.setdefault("LP_NUM_THREADS", str(max(1, len(os.sched_getaffinity(0)) // num_envs)))
    from .env import Env  # imported here: a spawned worker imports vsgrasp afresh

    try:
        env = Env(scenario, **env_kwargs)
    except Exception as error:  # the Env refused its scenario or overrides: the parent raises it
        _send_error(conn, error)
        return
    try:
        conn.send(("ready", env.observation_space, env.action_space, env.metadata))
        message = conn.recv()
    except (EOFError, OSError):  # the parent is gone
        env.close()
        return
    if message[0] != "attach":  # the parent gave up (another worker's error): leave
        env.close()
        return
    names, num_envs = message[1:]
    # the parent made the blocks; under spawn the worker shares the parent's resource tracker (the spawn
    # hands it its descriptor), so the attach's registration is the parent's one entry (a set), which the
    # parent's unlink removes: no "leaked shared_memory" report, and no second unregister
    blocks = [SharedMemory(name=name) for name in names]
    slots: dict[str, np.ndarray] = {}
    for (key, space), block in zip(env.observation_space.spaces.items(), blocks):
        batch: np.ndarray = np.ndarray((num_envs,) + space.shape, space.dtype, buffer=block.buf)
        slots[key] = batch[index, ...]  # a view of this worker's row, also for a 0-d key
    conn.send(("ok",))

    def write(obs: dict[str, Any]) -> None:
        for key, slot in slots.items():
            value = obs[key]
            if np.shape(value) != slot.shape:
                raise ValueError(f"observation {key!r}: shape {np.shape(value)}, the space says {slot.shape}")
            np.copyto(slot, value, casting="same_kind")

    try:
        _serve(conn, env, write)
    finally:
        slots = {}
        env.close()
        for block in blocks:
            block.close()


def _serve(conn: multiprocessing.connection.Connection, env: Any, write: Callable[[dict[str, Any]], None]) -> None:
    """A worker's commands until "close" or the parent's end: each step or reset writes its observation into
    the worker's rows and answers with the rest (the Env's time in worker_step_s)."""
    while True:
        try:
            message = conn.recv()
        except (EOFError, OSError):  # the parent is gone
            break
        try:
            if message[0] in ("step", "reset"):
                start = time.perf_counter()
                if message[0] == "step":
                    obs, reward, terminated, truncated, info = env.step(message[1])
                else:
                    obs, info = env.reset(seed=message[1], options=message[2])
                    reward, terminated, truncated = 0.0, False, False
                elapsed = time.perf_counter() - start
                write(obs)
                info["worker_step_s"] = elapsed
                conn.send(("ok", float(reward), bool(terminated), bool(truncated), info))
            elif message[0] == "close":
                conn.send(("ok",))
                break
            else:
                raise ValueError(f"VectorEnv worker: unknown command {message[0]!r}")
        except ConnectionError:  # the parent is gone
            break
        except Exception as error:
            _send_error(conn, error)


def _nbytes(space: Box) -> int:
    return int(np.prod(space.shape, dtype=np.int64)) * space.dtype.itemsize


def _send_error(conn: multiprocessing.connection.Connection, error: Exception) -> None:
    text = "".join(traceback.format_exception(error))
    try:
        conn.send(("error", type(error), str(error), text))
    except Exception:  # an exception type that does not pickle
        conn.send(("error", RuntimeError, f"{type(error).__name__}: {error}", text))


class _WorkerTraceback(Exception):
    """The worker's traceback, chained under the exception the parent raises."""

    def __init__(self, text: str) -> None:
        super().__init__(text)

    def __str__(self) -> str:
        return "\n" + str(self.args[0])


def _remote_error(index: int, kind: type, message: str, text: str) -> Exception:
    full = f"VectorEnv: worker {index}: {message}"
    try:
        error = kind(full)
        if not isinstance(error, Exception):
            raise TypeError
    except Exception:
        error = RuntimeError(f"VectorEnv: worker {index}: {kind.__name__}: {message}")
    error.__cause__ = _WorkerTraceback(text)
    return error


class _Workers:
    """The processes, pipes and blocks; what close() frees, also from the finalizer (which must not hold
    the VectorEnv)."""

    def __init__(self) -> None:
        self.owner = os.getpid()  # a forked copy of the parent (vsgrasp.run's jobs) leaves the workers alone
        self.processes: list[Any] = []
        self.pipes: list[multiprocessing.connection.Connection] = []
        self.blocks: list[SharedMemory] = []  # the parent's handles, kept to unlink the blocks

    def free(self) -> None:
        if os.getpid() != self.owner:
            return
        for process, pipe in zip(self.processes, self.pipes):
            if process.is_alive():
                try:
                    pipe.send(("close",))
                except (OSError, ValueError):
                    pass
        deadline = time.monotonic() + CLOSE_WAIT_S
        for process in self.processes:
            process.join(max(0.0, deadline - time.monotonic()))
        for process in self.processes:
            if process.is_alive():
                process.kill()
                process.join()
        for pipe in self.pipes:
            pipe.close()
        for process in self.processes:
            process.close()
        for block in self.blocks:
            try:
                block.unlink()
            except FileNotFoundError:
                pass
        self.processes, self.pipes, self.blocks = [], [], []


def _batched(space: Box, n: int) -> Box:
    return Box(np.broadcast_to(space.low, (n,) + space.shape), np.broadcast_to(space.high, (n,) + space.shape),
               (n,) + space.shape, space.dtype)


class VectorEnv:
    """N vsgrasp.Env, each in its own worker process, stepped as one batch (Gymnasium 1.x's VectorEnv API).

    VectorEnv(scenario=None, num_envs=N, seed=None, copy=True, **env_kwargs): every worker makes
    vsgrasp.Env(scenario, **env_kwargs) (scenario overrides, render_mode, urdf, any mode keyword); the
    spaces come from the single Env's: observation_space is a spaces.Dict of Box with a leading N dimension,
    action_space a Box (N, 6). The workers are started with multiprocessing's "spawn" method: each is a
    fresh interpreter that makes its own EGL context, where a forked child would inherit a parent's EGL
    state it cannot use, and "forkserver" would leave its server process behind. So a script that makes a
    VectorEnv needs the `if __name__ == "__main__":` guard.

    reset(seed=S): sub-env k is reset with Env.reset(seed=S + k) (Gymnasium's convention; seed=[s0, s1, ...]
    gives each its own); reset() without a seed uses the constructor's seed the first time, then starts
    every sub-env's next episode. step(actions) takes an (N, 6) array and returns (obs, rewards (N,) float64,
    terminations (N,) bool, truncations (N,) bool, infos).

    Autoreset, "next-step" (Gymnasium 1.x's default, metadata["autoreset_mode"] == "NextStep"): when
    sub-env k ends (terminated or truncated) on step t, step t returns its final observation and final info;
    the next step() ignores action k, calls Env.reset() (no seed: the next episode of its base seed) and
    returns k's reset observation, reward 0 and both flags False. Sub-env k's episodes thus depend on its
    seed alone, whatever N.

    Observations: one shared-memory block per key, (N, *shape); each worker writes its row in place. With
    copy=True, reset() and step() return copies; with copy=False they return read-only views of the blocks
    that the next reset() or step() overwrites (copy what you keep; a view kept stays readable after
    close()).

    infos (Gymnasium's vector style): key -> an array of N values (numbers in a numeric array, arrays stacked
    with a leading N, anything else in an object array; nested dicts such as ground_truth and result
    nested the same way) and "_key", a bool mask of the sub-envs that have the key. The keys are the Env's
    (phase, face_status, episode, seed; outcome, reason, result once an episode ended; ground_truth is
    the simulator's truth, for evaluation only) and worker_step_s, the wall time of the worker's Env.step
    (Env.reset on an autoreset step).

    Errors: a wrong action shape raises ValueError; an Env's error in worker k is raised here as the same
    type with "worker k" in its message (the other sub-envs have taken the step); a worker that dies raises
    RuntimeError naming its index, pid and signal, after which only close() works. close() ends the
    workers and unlinks the blocks; it is idempotent and runs also when the VectorEnv is collected and at
    interpreter exit."""

    def __init__(self, scenario: Union[str, "os.PathLike[str]", None] = None, num_envs: int = 1,
                 seed: Seed = None, copy: bool = True, **env_kwargs: Any) -> None:
        if not isinstance(num_envs, int) or isinstance(num_envs, bool) or num_envs < 1:
            raise ValueError(f"VectorEnv: num_envs = {num_envs!r}; expected an integer >= 1")
        self.num_envs = num_envs
        self.copy = copy
        self.render_mode = env_kwargs.get("render_mode")
        self._seed = seed
        self._started = False
        self._autoreset = np.zeros(num_envs, dtype=bool)
        self._broken: Optional[str] = None
        self._workers = _Workers()
        self._closer = weakref.finalize(self, self._workers.free)
        try:
            self._start(scenario, env_kwargs)
        except BaseException:
            self.close()
            raise

    def _start(self, scenario: Any, env_kwargs: dict[str, Any]) -> None:
        # "spawn": each worker is a fresh interpreter that imports vsgrasp and makes its own EGL context. fork
        # would copy a parent that may hold an EGL context (an Env of its own, a renderer's threads) into the
        # child, where it is not usable; "forkserver" would leave its server process running after close()
        context = multiprocessing.get_context("spawn")
        w = self._workers
        for index in range(self.num_envs):
            parent, child = context.Pipe()
            process = context.Process(target=_worker, args=(index, child, scenario, env_kwargs, self.num_envs),
                                      name=f"vsgrasp.VectorEnv worker {index}", daemon=True)
            try:
                process.start()  # pickles the arguments: an unpicklable keyword fails here
            except BaseException:
                parent.close()
                raise
            finally:
                child.close()
            w.processes.append(process)
            w.pipes.append(parent)
        ready = self._exchange(None)
        first_obs, first_action, metadata = ready[0][1:]
        signature = [(k, s.shape, s.dtype) for k, s in first_obs.spaces.items()]
        for index, reply in enumerate(ready):
            other = [(k, s.shape, s.dtype) for k, s in reply[1].spaces.items()]
            if other != signature or reply[2].shape != first_action.shape:
                raise RuntimeError(f"VectorEnv: worker {index}'s spaces differ from worker 0's")
        self.single_observation_space: Dict = first_obs
        self.single_action_space: Box = first_action
        self.observation_space = Dict({k: _batched(s, self.num_envs) for k, s in first_obs.spaces.items()})
        self.action_space = _batched(first_action, self.num_envs)
        self.metadata: dict[str, Any] = {"autoreset_mode": "NextStep", "render_fps": metadata.get("render_fps")}
        self._batch: dict[str, np.ndarray] = {}
        for key, space in first_obs.spaces.items():
            block = SharedMemory(create=True, size=max(1, self.num_envs * _nbytes(space)))
            w.blocks.append(block)
            mapping = _mapping(block)
            block.close()  # its own mapping and descriptor; the name stays until free() unlinks it
            self._batch[key] = np.ndarray((self.num_envs,) + space.shape, space.dtype, buffer=mapping)
        self._views: dict[str, np.ndarray] = {}
        for key, array in self._batch.items():
            view = array.view()
            view.flags.writeable = False
            self._views[key] = view
        names = [block.name for block in w.blocks]
        self._exchange([("attach", names, self.num_envs)] * self.num_envs)

    @property
    def worker_pids(self) -> list[int]:
        """The workers' process ids, in sub-env order (empty after close())."""
        return [p.pid for p in self._workers.processes if p.pid is not None]

    @property
    def closed(self) -> bool:
        return not self._closer.alive

    @property
    def unwrapped(self) -> "VectorEnv":
        return self

    def reset(self, seed: Seed = None, options: Optional[dict[str, Any]] = None) -> Tuple[Observation, Infos]:
        """Resets every sub-env; returns (obs, infos). seed: an int S (sub-env k gets S + k), a list of N
        seeds (None: that sub-env's next episode), or None (the constructor's seed the first time, then
        every sub-env's next episode). options goes to each Env.reset."""
        self._check_usable("reset")
        if seed is None:
            seed, self._seed = self._seed, None
        else:
            self._seed = None
        seeds = self._seeds(seed)
        replies = self._exchange([("reset", s, options) for s in seeds])
        self._started = True
        self._autoreset[:] = False
        return self._observation(), _stack_infos([r[4] for r in replies], self.num_envs)

    def step(self, actions: Any) -> Tuple[Observation, np.ndarray, np.ndarray, np.ndarray, Infos]:
        """One camera frame of every sub-env; returns (obs, rewards, terminations, truncations, infos). A
        sub-env that ended on the previous step ignores its action and returns its reset observation (the
        class docstring: next-step autoreset)."""
        self._check_usable("step")
        if not self._started:
            raise RuntimeError("VectorEnv.step: call reset() first")
        a = np.asarray(actions)
        expected = self.action_space.shape
        if a.shape != expected:
            raise ValueError(f"VectorEnv.step: actions of shape {a.shape}; expected {expected} "
                             f"(num_envs = {self.num_envs} rows of the single action space's "
                             f"{self.single_action_space.shape})")
        replies = self._exchange([("reset", None, None) if self._autoreset[k] else ("step", a[k])
                                  for k in range(self.num_envs)], stepped=True)
        rewards = np.array([r[1] for r in replies], dtype=np.float64)
        terminations = np.array([r[2] for r in replies], dtype=bool)
        truncations = np.array([r[3] for r in replies], dtype=bool)
        return self._observation(), rewards, terminations, truncations, _stack_infos([r[4] for r in replies],
                                                                                       self.num_envs)

    def close(self) -> None:
        """Ends the workers (killing one that does not leave within 5 s) and unlinks the shared memory;
        observations kept from copy=False stay readable. Idempotent."""
        self._batch, self._views = {}, {}
        self._closer()

    def __enter__(self) -> "VectorEnv":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def __del__(self) -> None:
        closer = getattr(self, "_closer", None)
        if closer is not None:
            closer()

    def __repr__(self) -> str:
        return f"VectorEnv(num_envs={self.num_envs}{', closed' if self.closed else ''})"

    # ---- the parent's side of the pipes

    def _check_usable(self, what: str) -> None:
        if self.closed:
            raise RuntimeError(f"VectorEnv.{what}: the environment is closed")
        if self._broken:
            raise RuntimeError(f"VectorEnv.{what}: {self._broken}; only close() works now")

    def _seeds(self, seed: Seed) -> list[Optional[int]]:
        if seed is None:
            return [None] * self.num_envs
        if isinstance(seed, (int, np.integer)) and not isinstance(seed, bool):
            return [int(seed) + k for k in range(self.num_envs)]
        try:
            seeds = list(seed) if not isinstance(seed, (bool, str)) else None
        except TypeError:
            seeds = None
        if seeds is None:
            raise ValueError(f"VectorEnv.reset: seed = {seed!r}; expected an int, {self.num_envs} seeds or None")
        if len(seeds) != self.num_envs:
            raise ValueError(f"VectorEnv.reset: {len(seeds)} seeds for num_envs = {self.num_envs}")
        if not all(s is None or (isinstance(s, (int, np.integer)) and not isinstance(s, bool)) for s in seeds):
            raise ValueError(f"VectorEnv.reset: seeds {seeds!r}: each an int or None")
        return [None if s is None else int(s) for s in seeds]

    def _exchange(self, messages: Optional[list[Any]], stepped: bool = False) -> list[Any]:
        """Sends worker k messages[k] (None: nothing, only the replies) and returns the replies, in worker
        order. A worker's error is raised once all have replied, so the pipes stay in step; anything that
        stops the exchange half-way (a dead worker, Ctrl-C) leaves them out of step: then only close()
        works."""
        try:
            for pipe, message in zip(self._workers.pipes, messages or []):
                try:
                    pipe.send(message)
                except OSError:  # the worker is gone; _collect names it
                    pass
            replies = self._collect()
        except BaseException as error:
            if not self._broken:
                self._broken = f"VectorEnv: {type(error).__name__} while waiting for the workers"
            raise
        if stepped:  # the sub-envs that did step: their next step follows the autoreset rule
            for k, r in enumerate(replies):
                if r[0] == "ok":
                    self._autoreset[k] = r[2] or r[3]
        for k, r in enumerate(replies):
            if r[0] == "error":
                raise _remote_error(k, *r[1:])
        return replies

    def _dead(self, index: int) -> str:
        process = self._workers.processes[index]
        process.join(1.0)
        code = process.exitcode
        if code is None:
            how = "closed its pipe"
        elif code < 0:
            try:
                how = f"died of {signal.Signals(-code).name}"
            except ValueError:
                how = f"died of signal {-code}"
        else:
            how = f"exited with code {code}"
        return f"VectorEnv: worker {index} (pid {process.pid}) {how}"

    def _collect(self) -> list[Any]:
        """Every worker's reply, waiting on the pipes and the process sentinels together so that a dead
        worker raises RuntimeError instead of hanging."""
        w = self._workers
        pending = dict(enumerate(w.pipes))
        replies: dict[int, Any] = {}
        while pending:
            by_pipe = {id(pipe): k for k, pipe in pending.items()}
            by_sentinel = {w.processes[k].sentinel: k for k in pending}
            for item in multiprocessing.connection.wait(list(pending.values()) + list(by_sentinel)):
                k = by_sentinel[item] if isinstance(item, int) else by_pipe[id(item)]
                if k not in pending:  # its pipe and its sentinel were both ready
                    continue
                pipe = pending.pop(k)
                try:
                    if isinstance(item, int) and not pipe.poll():
                        raise EOFError
                    replies[k] = pipe.recv()  # a reply sent before the worker died still counts
                except (EOFError, OSError):
                    self._broken = self._dead(k)
                    raise RuntimeError(self._broken) from None
        return [replies[k] for k in range(len(w.pipes))]

    def _observation(self) -> Observation:
        if self.copy:
            return {key: array.copy() for key, array in self._batch.items()}
        return dict(self._views)


def _stack_infos(infos: list[dict[str, Any]], n: int) -> Infos:
    """Gymnasium's vector infos: key -> N values and "_key" -> which sub-envs have it; dicts nest."""
    out: Infos = {}
    keys: list[str] = []
    for info in infos:
        keys += [k for k in info if k not in keys]
    for key in keys:
        mask = np.array([key in info for info in infos], dtype=bool)
        values = [info.get(key) for info in infos]
        present = [v for v, m in zip(values, mask) if m]
        if all(isinstance(v, dict) for v in present):
            out[key] = _stack_infos([v if m and isinstance(v, dict) else {} for v, m in zip(values, mask)], n)
        else:
            out[key] = _batch_values(values, mask, n)
        out["_" + key] = mask
    return out


def _batch_values(values: list[Any], mask: np.ndarray, n: int) -> np.ndarray:
    """One numpy array of N values: bools, integers and reals in a numeric array (0 where absent), arrays of
    one shape stacked, anything else (strings, None, lists) in an object array (None where absent)."""
    present = [v for v, m in zip(values, mask) if m]
    if all(isinstance(v, (bool, np.bool_)) for v in present):
        kind: Any = bool
    elif all(isinstance(v, (int, np.integer)) and not isinstance(v, (bool, np.bool_)) for v in present):
        kind = np.int64 if all(-2**63 <= int(v) < 2**63 for v in present) else (
            np.uint64 if all(0 <= int(v) < 2**64 for v in present) else object)
    elif all(isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, (bool, np.bool_))
             for v in present):
        kind = np.result_type(*[np.asarray(v).dtype for v in present])
    elif (all(isinstance(v, np.ndarray) for v in present)
          and len({(v.shape, v.dtype) for v in present}) == 1):
        array = np.zeros((n,) + present[0].shape, present[0].dtype)
        for k, (v, m) in enumerate(zip(values, mask)):
            if m:
                array[k] = v
        return array
    else:
        kind = object
    array = np.zeros(n, dtype=kind) if kind is not object else np.full(n, None, dtype=object)
    for k, (v, m) in enumerate(zip(values, mask)):
        if m:
            array[k] = v
    return array
