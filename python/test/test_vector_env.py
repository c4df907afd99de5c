"""vsgrasp.VectorEnv: batched spaces, each sub-env's episodes independent of N, next-step autoreset, a worker
killed, errors, and nothing left behind (processes, /dev/shm segments, resource-tracker warnings)."""

import multiprocessing
import os
import signal
import subprocess
import sys
import time
from multiprocessing import resource_tracker

import numpy as np
import pytest

import vsgrasp

SHORT = {"episode_timeout_s": 1}  # 48 frames an episode: an autoreset within a few dozen steps


def children():
    """This process's child processes (zombies included), from /proc."""
    found = set()
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as f:
                    ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            except (OSError, ValueError, IndexError):
                continue
            if ppid == os.getpid():
                found.add(int(entry))
    return found


def segments():
    return {name for name in os.listdir("/dev/shm") if name.startswith("psm_")}


@pytest.fixture
def leftovers():
    """Checks after the test that no worker process and no shared-memory segment of its own is left."""
    resource_tracker.ensure_running()  # the tracker is a child that outlives every VectorEnv: count it before
    before_children, before_segments = children(), segments()
    yield
    assert multiprocessing.active_children() == []
    assert children() == before_children
    assert segments() <= before_segments


def rollout(envs, seed, steps, action_seeds):
    """The observations of `steps` random-action steps after reset(seed=seed); sub-env k's actions come from
    action_seeds[k] alone."""
    rngs = [np.random.default_rng(s) for s in action_seeds]
    high = envs.single_action_space.high[:5]
    obs, _ = envs.reset(seed=seed)
    frames = [obs]
    for _ in range(steps):
        actions = np.stack([np.append(rng.uniform(-0.5, 0.5, 5) * high, 0.0) for rng in rngs])
        obs, *_ = envs.step(actions)
        frames.append(obs)
    return frames


def test_batched_spaces_shapes_and_seeds(paper, leftovers):
    with vsgrasp.Env(paper, **SHORT) as env:
        single_obs, single_action = env.observation_space, env.action_space
    with vsgrasp.VectorEnv(paper, num_envs=2, seed=7, **SHORT) as envs:
        assert envs.num_envs == 2 and envs.metadata["autoreset_mode"] == "NextStep"
        assert envs.action_space.shape == (2, 6) and envs.single_action_space.shape == (6,)
        assert np.array_equal(envs.action_space.low[1], single_action.low)
        assert envs.observation_space.keys() == single_obs.keys() == envs.single_observation_space.keys()
        for key, space in single_obs.spaces.items():
            batched = envs.observation_space[key]
            assert batched.shape == (2,) + space.shape and batched.dtype == space.dtype, key
            assert np.array_equal(batched.low[1], space.low) and np.array_equal(batched.high[0], space.high)
        obs, infos = envs.reset()  # the constructor's seed: sub-env k gets 7 + k
        assert list(infos["seed"]) == [7, 8] and list(infos["episode"]) == [0, 0]
        assert envs.observation_space.contains(obs)
        _, infos = envs.reset()  # then the next episode of each
        assert list(infos["seed"]) == [7, 8] and list(infos["episode"]) == [1, 1]
        _, infos = envs.reset(seed=[3, 30])
        assert list(infos["seed"]) == [3, 30] and infos["_seed"].all()
        envs.action_space.seed(4)
        ended = 0
        for _ in range(60):  # past the first episode's end (48 frames)
            actions = envs.action_space.sample()
            actions[:, 5] = 0.0
            obs, rewards, terminations, truncations, infos = envs.step(actions)
            assert envs.observation_space.contains(obs)
            assert rewards.shape == (2,) and rewards.dtype == np.float64
            assert terminations.dtype == bool and truncations.dtype == bool and terminations.shape == (2,)
            assert infos["_worker_step_s"].all() and np.all(infos["worker_step_s"] > 0)
            assert infos["phase"].dtype == object and infos["episode"].dtype == np.int64
            assert infos["ground_truth"]["cube_position_m"].shape == (2, 3)
            assert obs["image"].flags.owndata  # copy=True: a copy of the batch
            ended += int(np.sum(terminations | truncations))
        assert ended >= 2


def test_sub_env_k_is_the_same_alone_and_in_a_batch(paper, leftovers):
    # reset(seed=S) gives sub-env k the seed S + k and each autoreset the next episode of it: what sub-env k
    # sees depends on (S, k) and its own actions, not on N
    seed, steps = 11, 55  # past the first autoreset (48 frames)
    with vsgrasp.VectorEnv(paper, num_envs=4, **SHORT) as envs:
        batch = rollout(envs, seed, steps, [100, 101, 102, 103])
    assert any(frame["time_s"][2] == 0.0 for frame in batch[1:])  # an autoreset happened
    for k in (1, 3):
        with vsgrasp.VectorEnv(paper, num_envs=1, **SHORT) as one:
            alone = rollout(one, seed + k, steps, [100 + k])
        for t, (b, a) in enumerate(zip(batch, alone)):
            for key in b:
                assert b[key][k].tobytes() == a[key][0].tobytes(), (k, t, key)


def test_next_step_autoreset(paper, leftovers):
    with vsgrasp.VectorEnv(paper, num_envs=2, copy=False, **SHORT) as envs:
        obs, infos = envs.reset(seed=5)
        episodes = infos["episode"].copy()
        zeros = np.zeros((2, 6))
        for _ in range(100):
            obs, rewards, terminations, truncations, infos = envs.step(zeros)
            if np.any(terminations | truncations):
                break
        ended = terminations | truncations
        assert ended.any() and infos["_outcome"][ended].all() and infos["_result"][ended].all()
        assert np.all(obs["time_s"][ended] > 0.9)  # the final observation comes with the last step
        k = int(np.flatnonzero(ended)[0])
        bad = zeros.copy()
        bad[ended, 5] = 2.0  # a gripper value Env.step refuses: ignored on the autoreset step
        obs, rewards, terminations, truncations, infos = envs.step(bad)
        assert np.all(obs["time_s"][ended] == 0.0) and np.all(rewards[ended] == 0.0)
        assert not terminations[ended].any() and not truncations[ended].any()
        assert np.array_equal(infos["episode"][ended], episodes[ended] + 1)
        assert "outcome" not in infos or not infos["_outcome"][ended].any()
        reset_obs = {key: value[k].copy() for key, value in obs.items()}
        # copy=False: read-only views of the shared batch, overwritten by the next step
        assert not obs["image"].flags.writeable
        kept_time = obs["time_s"]
        later, *_ = envs.step(zeros)
        assert np.shares_memory(later["image"], obs["image"]) and kept_time[k] > 0.0
    assert int(obs["image"].sum()) > 0 and kept_time[k] > 0.0  # a view kept stays readable after close()
    with vsgrasp.Env(paper, **SHORT) as env:  # the reset observation is Env's next episode
        env.reset(seed=5 + k)
        expected, info = env.reset()
        assert info["episode"] == 1
        for key in expected:
            assert np.array_equal(expected[key], reset_obs[key]), key


def wait_until_dead(pid):
    for _ in range(500):
        with open(f"/proc/{pid}/stat") as f:
            if f.read().rsplit(")", 1)[1].split()[0] == "Z":
                return
        time.sleep(0.01)
    raise AssertionError(f"pid {pid} still runs")


def test_a_killed_worker_raises_and_close_frees_everything(paper, leftovers):
    envs = vsgrasp.VectorEnv(paper, num_envs=3)
    envs.reset(seed=1)
    pids = envs.worker_pids
    names = [block.name for block in envs._workers.blocks]
    assert len(names) == len(envs.single_observation_space.keys())
    assert all(os.path.exists("/dev/shm/" + name) for name in names)
    os.kill(pids[2], signal.SIGKILL)
    wait_until_dead(pids[2])
    with pytest.raises(RuntimeError, match=rf"VectorEnv: worker 2 \(pid {pids[2]}\) died of SIGKILL"):
        envs.step(np.zeros((3, 6)))
    with pytest.raises(RuntimeError, match="worker 2 .* died of SIGKILL; only close"):
        envs.reset()
    envs.close()
    envs.close()  # idempotent
    assert envs.closed and envs.worker_pids == []
    assert not any(os.path.exists("/dev/shm/" + name) for name in names)
    assert not any(os.path.exists(f"/proc/{pid}") for pid in pids)


EXIT_SCRIPT = """
import os, signal, sys, time
import numpy as np, vsgrasp
paper = sys.argv[1]
a = vsgrasp.VectorEnv(paper, num_envs=2)
a.reset(seed=1)
os.kill(a.worker_pids[1], signal.SIGKILL)
time.sleep(0.5)
try:
    a.step(np.zeros((2, 6)))
except RuntimeError as e:
    print(e)
a.close()
b = vsgrasp.VectorEnv(paper, num_envs=2)
b.reset(seed=2)
b.step(np.zeros((2, 6)))
print("left open")  # closed by the interpreter's exit
"""


def test_no_resource_tracker_warnings_and_nothing_left_at_exit(paper):
    before = segments()
    done = subprocess.run([sys.executable, "-c", EXIT_SCRIPT, paper], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "worker 1" in done.stdout and "died of SIGKILL" in done.stdout and "left open" in done.stdout
    for noise in ("leaked", "resource_tracker", "Exception ignored", "Traceback"):
        assert noise not in done.stderr, done.stderr
    assert segments() <= before


def test_errors_name_the_shape_and_the_worker(paper, leftovers):
    with pytest.raises(ValueError, match=r"VectorEnv: worker 0: .*no_such"):
        vsgrasp.VectorEnv(paper, num_envs=2, **{"no_such.key": 1})
    assert multiprocessing.active_children() == []
    with vsgrasp.VectorEnv(paper, num_envs=2) as envs:
        with pytest.raises(RuntimeError, match="reset"):
            envs.step(np.zeros((2, 6)))
        envs.reset(seed=1)
        with pytest.raises(ValueError, match=r"shape \(6,\); expected \(2, 6\)"):
            envs.step(np.zeros(6))
        bad = np.zeros((2, 6))
        bad[1, 5] = 2.0
        with pytest.raises(ValueError, match=r"VectorEnv: worker 1: .*gripper"):
            envs.step(bad)
        envs.step(np.zeros((2, 6)))  # the batch goes on
