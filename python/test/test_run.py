"""vsgrasp.run and vsgrasp.train: typed keywords, the same run folder as the program, Python controllers,\nerrors as outcomes, jobs."""

import filecmp
import json
import os
import subprocess
import sys

import numpy as np
import pytest

import vsgrasp

CLI = os.environ.get("VSGRASP_CLI", "build/runs/vsgrasp")


class ShippedIbvs(vsgrasp.ServoLaw):
    """the shipped image-Jacobian command, passed through the Python servo-law path"""
    name = "py_shipped_ibvs"
    version = "1"

    def command(self, servo):
        return servo["ibvs_qdot_radps"]


class Still(vsgrasp.Controller):
    name = "py_still"

    def update(self, obs):
        return np.zeros(6)


def test_version_matches_the_program():
    out = subprocess.run([CLI, "--version"], capture_output=True, text=True, check=True).stdout.strip()
    assert out == vsgrasp.version() and vsgrasp.__version__ in out


def test_python_servo_law_path_is_byte_identical_to_ibvs(paper, tmp_path):
    seed = "23"
    subprocess.run([CLI, "run", "--controller", "ibvs", "--scenario", paper, "--episodes", "1", "--seed", seed,
                    "--out", str(tmp_path / "cli"), "--quiet"], check=True, capture_output=True)
    vsgrasp.run(paper, controller=ShippedIbvs(), episodes=1, seed=int(seed), out=tmp_path / "py", quiet=True)
    a, b = tmp_path / "cli" / "episode_0000", tmp_path / "py" / "episode_0000"
    assert filecmp.cmp(a / "trajectory.csv", b / "trajectory.csv", shallow=False)
    ra, rb = vsgrasp.load_results(tmp_path / "cli")[0], vsgrasp.load_results(tmp_path / "py")[0]
    assert ra["outcome"] == rb["outcome"] == "success"
    manifest = json.loads((tmp_path / "py" / "manifest.json").read_text())
    assert manifest["identity"]["controller"] == "py_shipped_ibvs"
    assert manifest["identity"]["controller_version"] == "1"


def bad_law(ret=None, exc=None):
    class Bad(vsgrasp.ServoLaw):
        name = "py_bad"

        def command(self, servo):
            if exc:
                raise exc
            return ret
    return Bad()


@pytest.mark.parametrize("law, message", [
    (bad_law(exc=ZeroDivisionError("oops")), r"py_bad.command\(\) raised ZeroDivisionError: oops \(.*test_run.py"),
    (bad_law(ret=np.zeros(4)), r"returned shape \(4,\); expected \(5,\)"),
    (bad_law(ret=np.array(["x"] * 5)), r"returned dtype <U1"),
    (bad_law(ret="fast"), r"returned dtype <U4 \(shape \(\)\)"),
    (bad_law(ret=object()), r"returned dtype object"),
    (bad_law(ret=np.array([0, np.nan, 0, 0, 0])), r"joint speed target 2 \(joint2_shoulder\) = nan.*not finite"),
    (bad_law(ret=np.array([0, 0, 0, 0, 50.0])), r"joint speed target 5 \(joint5_wrist_roll\) = 50 rad/s is outside"),
])
def test_a_failing_servo_law_ends_the_episode_with_a_named_outcome(paper, tmp_path, law, message):
    with pytest.raises(vsgrasp.ControllerError, match=message) as e:
        vsgrasp.run(paper, controller=law, episodes=1, seed=2, out=tmp_path / "o", quiet=True)
    r = vsgrasp.load_results(tmp_path / "o")[0]
    assert r["outcome"] == "controller_error"
    assert e.value.summary["outcomes"] == {"controller_error": 1}
    assert (tmp_path / "o" / "summary.json").exists() and (tmp_path / "o" / "manifest.json").exists()


def test_a_full_python_controller_runs_to_the_judge(paper, tmp_path):
    result = vsgrasp.run(paper, controller=Still, episodes=1, seed=2, out=tmp_path / "o", quiet=True,
                         sets=["episode_timeout_s=2"])
    assert result.summary["outcomes"] == {"timeout": 1}


def test_bad_flags_and_names_are_value_errors(paper, tmp_path):
    with pytest.raises(ValueError, match="episodes = 0: must be from 1 to 100000"):
        vsgrasp.run(paper, controller="ibvs", episodes=0, out=tmp_path / "o")
    with pytest.raises(ValueError, match="shipped controller"):
        class Clash(vsgrasp.ServoLaw):
            name = "ibvs"

            def command(self, s):
                return None
        vsgrasp.run(paper, controller=Clash(), episodes=1, out=tmp_path / "o")
    with pytest.raises(TypeError, match="neither"):
        vsgrasp.run(paper, controller=object(), episodes=1, out=tmp_path / "o")


def test_an_unknown_keyword_or_a_wrong_type_is_a_type_error_naming_it(paper, tmp_path):
    with pytest.raises(TypeError, match=r"run\(\): got an unexpected keyword argument 'bogus'; it takes: "
                                        r"scenario, controller, episodes, seed, out, jobs, sets, .*freeze"):
        vsgrasp.run(paper, controller="ibvs", episodes=2, seed=3, jobs=2, bogus=1)
    with pytest.raises(TypeError, match=r"run\(\): episodes must be int, not str \('2'\)"):
        vsgrasp.run(paper, episodes="2", out=tmp_path / "o")
    with pytest.raises(TypeError, match=r"run\(\): quiet must be bool, not int"):
        vsgrasp.run(paper, quiet=1, out=tmp_path / "o")
    with pytest.raises(TypeError, match=r"run\(\): sets must be a list of str"):
        vsgrasp.run(paper, sets="motion.speed_mps=0.02", out=tmp_path / "o")
    with pytest.raises(ValueError, match=r"seed = -1: a seed is a whole number"):
        vsgrasp.run(paper, seed=-1, out=tmp_path / "o")
    with pytest.raises(TypeError, match=r"train\(\): got an unexpected keyword argument 'epochs'; it takes: "):
        vsgrasp.train(paper, epochs=3)
    assert not (tmp_path / "o").exists()


def test_a_typed_run_writes_what_the_program_writes(paper, tmp_path):
    subprocess.run([CLI, "run", "--controller", "ibvs", "--scenario", paper, "--episodes", "2", "--seed", "3",
                    "--jobs", "2", "--out", str(tmp_path / "cli"), "--quiet"], check=True, capture_output=True)
    result = vsgrasp.run(paper, controller="ibvs", episodes=2, seed=3, jobs=2, out=tmp_path / "py", quiet=True)
    assert (tmp_path / "cli" / "results.jsonl").read_bytes() == (tmp_path / "py" / "results.jsonl").read_bytes()
    assert result.folder == tmp_path / "py" and isinstance(result, vsgrasp.RunResult)
    assert result.results == vsgrasp.load_results(tmp_path / "py")
    assert result.summary == vsgrasp.load_summary(tmp_path / "py") and result.episodes == 2


def test_load_results_as_array(paper, tmp_path):
    vsgrasp.run(paper, controller="still", episodes=2, seed=1, out=tmp_path / "o", quiet=True,
                sets=["episode_timeout_s=1"])
    rows = vsgrasp.load_results(tmp_path / "o", as_array=True)
    assert rows.shape == (2,) and list(rows["episode"]) == [0, 1]
    assert rows["outcome"].dtype.kind == "U" and not rows["success"].any()
    traj = vsgrasp.load_trajectory(tmp_path / "o", 1)
    assert traj.dtype.names[:2] == ("time_s", "phase") and len(traj) > 10


@pytest.mark.slow
def test_python_servo_law_under_jobs_gives_the_same_results(paper, tmp_path):
    one = vsgrasp.run(paper, controller=ShippedIbvs, episodes=3, seed=5, out=tmp_path / "j1", quiet=True)
    two = vsgrasp.run(paper, controller=ShippedIbvs, episodes=3, seed=5, out=tmp_path / "j2", jobs=2, quiet=True)
    assert one.successes == two.successes == 3
    assert (tmp_path / "j1" / "results.jsonl").read_bytes() == (tmp_path / "j2" / "results.jsonl").read_bytes()


@pytest.mark.slow
def test_a_typed_training_writes_its_weights(paper, tmp_path):
    result = vsgrasp.train(paper, rule="srv", episodes=1, seed=4, out=tmp_path / "t")
    assert isinstance(result, vsgrasp.TrainResult) and result.folder == tmp_path / "t"
    assert result.weights.is_file() and result.summary["identity"]["episodes"] == 1
    again = vsgrasp.train(paper, rule="srv", episodes=1, seed=4, out=tmp_path / "t", resume=True)  # complete
    assert again.summary == result.summary


@pytest.mark.slow
def test_numpy_ibvs_example_grasps(source, tmp_path):
    out = subprocess.run([sys.executable, str(source / "examples" / "python" / "numpy_ibvs.py"), "--episodes", "3",
                          "--seed", "31", "--scenario", str(source / "assets" / "scenarios" / "paper.yaml"),
                          "--out", str(tmp_path / "o")], capture_output=True, text=True, check=True,
                         env=dict(os.environ))
    assert "3/3 grasped" in out.stdout


@pytest.mark.slow
def test_random_action_example_runs(source):
    out = subprocess.run([sys.executable, str(source / "examples" / "python" / "random_actions.py"), "--steps", "50",
                          "--scenario", str(source / "assets" / "scenarios" / "paper.yaml")],
                         capture_output=True, text=True, check=True)
    assert "50 steps" in out.stdout
