"""vsgrasp: visual servoing and grasping of a moving cube with a simulated Mitsubishi RV-M2 (Bullet, EGL,
OpenCV), from Python. See docs/api.md.

    vsgrasp.Env(scenario, seed=..., obs_mode=..., reward_mode=..., **overrides)
                                                   Gymnasium-style stepping: camera image, corners, joints
                                                   (or the privileged state), sparse or dense reward
    vsgrasp.VectorEnv(scenario, num_envs=N, ...)   N Envs in worker processes, stepped as one batch
    vsgrasp.run(scenario, controller=..., ...)     a batch with your servo law or controller, the same run
                                                   folder as `vsgrasp run`; a RunResult
    vsgrasp.train(scenario, rule=..., ...)         a FIRL training, as `vsgrasp train`; a TrainResult
    vsgrasp.bench(suite, controllers, ...)         a benchmark suite, as `vsgrasp bench`; a BenchResult
    vsgrasp.record(scenario, controller, out=...)  demonstrations into out/demos.hdf5 (robomimic's layout);
                                                   vsgrasp.load_demos, vsgrasp.replay_demo read and replay them
    vsgrasp.load_results(folder)                   a run folder's episodes
    vsgrasp.report(folder)                         a bench folder's report.html, as `vsgrasp report`
    vsgrasp.ServoLaw, vsgrasp.Controller           the two controller interfaces
"""

from . import _vsgrasp
from .batches import BenchResult, RunResult, TrainResult, bench, run, train
from .controllers import Controller, ControllerError, ServoLaw
from .demos import Demo, Demos, load_demos, record, replay_demo
from .env import Env
from .rewards import DenseRewardWeights
from .reports import report
from .results import load_results, load_summary, load_trajectory
from .vector_env import VectorEnv
from . import spaces

__version__ = _vsgrasp.__version__
build_commit = _vsgrasp.build_commit


def version() -> str:
    """'vsgrasp X.Y.Z (commit ...)', as `vsgrasp --version` prints it."""
    return _vsgrasp.version_line()


__all__ = ["Env", "VectorEnv", "DenseRewardWeights", "record", "load_demos", "replay_demo", "Demo", "Demos",
           "run", "train", "bench", "report", "RunResult", "TrainResult", "BenchResult", "load_results",
           "load_summary", "load_trajectory", "ServoLaw", "Controller", "ControllerError", "spaces", "version",
           "__version__"]
