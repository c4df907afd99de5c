"""vsgrasp.bench: the bench `vsgrasp bench` writes, with a Python servo law beside a shipped controller."""

import json
import subprocess

import pytest

import vsgrasp
from test_run import CLI, ShippedIbvs


def suite(tmp_path, paper):
    path = tmp_path / "suite.yaml"
    path.write_text(f"name: py-bench\nsplits:\n  test: {{seed: 5, episodes: 2}}\nset: [episode_timeout_s=12]\n"
                    f"cells:\n  - name: base\n    scenario: {paper}\n"
                    f"  - name: quick\n    scenario: {paper}\n    set: [motion.speed_mps=0.03]\n")
    return path


@pytest.mark.slow
def test_a_python_servo_law_runs_the_suite_as_the_program_runs_ibvs(paper, tmp_path):
    """The Python copy of ibvs's law scores what the program's ibvs scores on the same episodes."""
    s = suite(tmp_path, paper)
    result = vsgrasp.bench(s, ["ibvs", ShippedIbvs()], out=tmp_path / "py", quiet=True)
    subprocess.run([CLI, "bench", str(s), "--controllers", "ibvs", "--out", str(tmp_path / "cli"), "--quiet"],
                   check=True, capture_output=True)
    cli = json.loads((tmp_path / "cli" / "bench.json").read_text())
    assert result.bench is not None and result.folder == tmp_path / "py"
    assert result.score("py_shipped_ibvs") == result.score("ibvs") == cli["controllers"]["ibvs"]["score"]["mean"]
    assert result.bench["controllers"]["ibvs"] == cli["controllers"]["ibvs"]
    pair = result.bench["pairs"][0]
    assert (pair["a"], pair["b"]) == ("ibvs", "py_shipped_ibvs")
    assert all(c["a_only"] == c["b_only"] == 0 for c in pair["cells"].values())
    # benched apart, the Python law and the program's ibvs joined by `vsgrasp merge` give the same bench.json
    vsgrasp.bench(s, [ShippedIbvs()], out=tmp_path / "py_only", quiet=True)
    subprocess.run([CLI, "merge", str(tmp_path / "joined"), str(tmp_path / "cli"), str(tmp_path / "py_only")],
                   check=True, capture_output=True)
    assert (tmp_path / "joined" / "bench.json").read_text() == (tmp_path / "py" / "bench.json").read_text()


def test_bench_refuses_what_the_program_refuses(paper, tmp_path):
    s = suite(tmp_path, paper)
    with pytest.raises(ValueError, match="no split 'holdout'"):
        vsgrasp.bench(s, ["ibvs"], split="holdout", out=tmp_path / "x")
    with pytest.raises(ValueError, match="telepathy"):
        vsgrasp.bench(s, ["telepathy"], out=tmp_path / "x")
    with pytest.raises(TypeError, match="controllers must be a list"):
        vsgrasp.bench(s, "ibvs", out=tmp_path / "x")
    with pytest.raises(TypeError, match="it takes"):
        vsgrasp.bench(s, ["ibvs"], episodes=3)
    assert not (tmp_path / "x").exists()
