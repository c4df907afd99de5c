"""examples/learning: the behaviour-cloning example runs end to end (a smoke run: few demos, few epochs)."""

import json
import subprocess
import sys

import pytest

pytest.importorskip("torch", reason="install python3-torch (apt-get install python3-torch)")
pytest.importorskip("matplotlib", reason="install python3-matplotlib")
pytest.importorskip("h5py", reason="install python3-h5py")


@pytest.mark.slow
def test_behaviour_cloning_records_trains_and_runs_its_law(source, tmp_path):
    out = tmp_path / "bc"
    done = subprocess.run([sys.executable, str(source / "examples" / "learning" / "bc_servo.py"), "--out", str(out),
                           "--demos", "3", "--epochs", "3", "--eval", str(source / "assets" / "scenarios" / "paper.yaml"),
                           "--eval-episodes", "1", "--eval-seed", "5", "--jobs", "1"],
                          capture_output=True, text=True, cwd=source)
    assert done.returncode == 0, done.stderr
    report = json.loads((out / "evaluation.json").read_text())
    assert report["demos"] == 3 and report["samples"] > 100 and report["epochs"] == 3
    assert report["final_held_out_mse"] > 0
    assert set(report["evaluation"]["paper"]) == {"bc_mlp", "ibvs", "firl"}
    assert (out / "policy.pt").stat().st_size > 0
    assert (out / "learning_curve.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.slow
def test_ppo_trains_through_vectorenv_and_saves_a_servo_law(source, tmp_path):
    out = tmp_path / "ppo"
    done = subprocess.run([sys.executable, str(source / "examples" / "learning" / "ppo_servo.py"), "--out", str(out),
                           "--max-steps", "256", "--horizon", "64", "--envs", "2", "--eval",
                           str(source / "assets" / "scenarios" / "paper.yaml"), "--eval-episodes", "1",
                           "--eval-seed", "5", "--jobs", "1"], capture_output=True, text=True, cwd=source)
    assert done.returncode == 0, done.stderr
    report = json.loads((out / "evaluation.json").read_text())
    assert report["steps"] == 256 and set(report["evaluation"]["paper"]) == {"ppo_mlp", "ibvs", "firl"}
    curve = json.loads((out / "curve.json").read_text())
    assert [c["steps"] for c in curve] == [128, 256]
    assert (out / "learning_curve.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
