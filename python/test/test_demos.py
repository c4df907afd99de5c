"""Demonstrations: vsgrasp.record / `vsgrasp record` write robomimic's layout, a demo replays bit for bit
through Env's servo action mode, and bad files are refused naming the file and the problem."""

import os
import subprocess

import numpy as np
import pytest

import vsgrasp
from test_run import CLI

h5py = pytest.importorskip("h5py", reason="install python3-h5py (apt-get install python3-h5py)")


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    out = tmp_path_factory.mktemp("demos") / "ibvs"
    paper = os.path.join(os.environ.get("VSGRASP_SOURCE_DIR", "."), "assets", "scenarios", "paper.yaml")
    path = vsgrasp.record(paper, "ibvs", out=out, episodes=3, seed=5, quiet=True)
    return paper, path


def test_the_file_has_robomimics_layout(recorded):
    _, path = recorded
    with h5py.File(path, "r") as f:
        demo = f["data/demo_0"]
        assert {"obs", "next_obs", "actions", "rewards", "dones"} <= set(demo)
        n = demo.attrs["num_samples"]
        assert demo["actions"].shape == (n, 5) and demo["obs/features_px"].shape == (n, 4, 2)
        assert demo["dones"][-1] == 1 and demo["rewards"][-1] == 1.0 and demo["rewards"][:-1].sum() == 0
        assert f["data"].attrs["total"] == sum(f["data"][k].attrs["num_samples"] for k in f["data"])
        assert [m.decode() for m in f["mask/successful"][()]] == sorted(f["data"], key=lambda k: int(k[5:]))


def test_ibvs_demos_are_its_own_commands_and_replay_bit_for_bit(recorded):
    _, path = recorded
    demos = vsgrasp.load_demos(path)
    assert len(demos.demos) == 3 and demos.env_args["controller"] == "ibvs"
    for demo in demos.demos:
        assert np.array_equal(demo.actions, demo.obs["ibvs_qdot_radps"]), "ibvs commands its own step"
        assert vsgrasp.replay_demo(demos, demo) is None, demo.name
    # a changed action changes what follows: the replay check can fail
    demo = demos.demos[0]
    altered = vsgrasp.Demo(demo.name, demo.obs, demo.next_obs, demo.actions * 0.5, demo.rewards, demo.dones,
                           demo.attrs)
    assert "differs" in vsgrasp.replay_demo(demos, altered)


def test_the_program_records_the_same_demos(recorded, tmp_path):
    paper, path = recorded
    done = subprocess.run([CLI, "record", "--scenario", paper, "--controller", "ibvs", "--episodes", "3", "--seed",
                           "5", "--out", str(tmp_path / "cli"), "--quiet"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    a, b = vsgrasp.load_demos(path), vsgrasp.load_demos(tmp_path / "cli" / "demos.hdf5")
    assert a.env_args == b.env_args
    for x, y in zip(a.demos, b.demos):
        assert np.array_equal(x.actions, y.actions) and x.attrs == y.attrs
        assert all(np.array_equal(x.obs[k], y.obs[k], equal_nan=True) for k in x.obs)


def test_bad_files_and_controllers_are_refused(recorded, tmp_path):
    paper, path = recorded
    damaged = tmp_path / "damaged.hdf5"
    damaged.write_bytes(path.read_bytes()[:4000])
    with pytest.raises(ValueError, match="damaged.hdf5: not a readable HDF5 file"):
        vsgrasp.load_demos(damaged)
    with pytest.raises(ValueError, match="recorded on scenario hash .* not 0000000000000000"):
        vsgrasp.load_demos(path, scenario_hash="0000000000000000")
    with vsgrasp.Env(paper) as env:
        assert vsgrasp.load_demos(path, scenario_hash=env.scenario_hash).samples > 0
    with pytest.raises(ValueError, match="oracle.*records no servo frames"):
        vsgrasp.record(paper, "oracle", out=tmp_path / "oracle", episodes=1)
    assert not (tmp_path / "oracle").exists()


def test_all_keeps_failed_episodes_with_their_outcomes(tmp_path, paper):
    path = vsgrasp.record(paper, "ibvs", out=tmp_path / "short", episodes=2, seed=5, all_episodes=True,
                          sets=["episode_timeout_s=3"], quiet=True)
    demos = vsgrasp.load_demos(path)
    assert [d.attrs["outcome"] for d in demos.demos] == ["timeout", "timeout"]
    assert all(d.rewards.sum() == 0 and d.dones[-1] == 1 for d in demos.demos)
    with h5py.File(path, "r") as f:
        assert len(f["mask/successful"][()]) == 0
    none = vsgrasp.record(paper, "ibvs", out=tmp_path / "none", episodes=2, seed=5, sets=["episode_timeout_s=3"],
                          quiet=True)
    assert vsgrasp.load_demos(none).demos == []


def test_the_program_refuses_a_controller_without_servo_frames(paper, tmp_path):
    done = subprocess.run([CLI, "record", "--scenario", paper, "--controller", "still", "--episodes", "1",
                           "--out", str(tmp_path / "still")], capture_output=True, text=True)
    assert done.returncode == 2 and "records no servo frames" in done.stderr, done.stderr
    assert not (tmp_path / "still").exists()
    done = subprocess.run([CLI, "record", "--scenario", paper, "--episodes", "1"], capture_output=True, text=True)
    assert done.returncode == 2 and "--out DIR" in done.stderr, done.stderr
