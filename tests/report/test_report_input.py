"""`vsgrasp report` and vsgrasp.report on bad bench folders: exit 2 with a message naming the file and the
key, and nothing written (an older report stays as it was); a missing Debian package: exit 1 naming it."""

import json
import os
import shutil
import subprocess
import sys

import pytest

from conftest import CLI, SOURCE

SCRIPT = SOURCE / "assets" / "report" / "make_report.py"


@pytest.fixture
def folder(bench_dir, tmp_path):
    """A copy of the bench folder with its report."""
    copy = tmp_path / "bench"
    shutil.copytree(bench_dir, copy)
    return copy


def report(folder, env=None):
    return subprocess.run([CLI, "report", str(folder)], capture_output=True, text=True,
                          env=dict(os.environ, **(env or {})))


def edit_json(path, change):
    with open(path) as f:
        doc = json.load(f)
    change(doc)
    with open(path, "w") as f:
        json.dump(doc, f)


def assert_refused(folder, done, *words):
    """Exit 2, one message naming each of words, and the report as it was before."""
    assert done.returncode == 2, done.stderr
    for word in words:
        assert word in done.stderr, done.stderr
    assert "nothing written" in done.stderr
    assert not [n for n in os.listdir(folder) if n.startswith(".report-")]


def test_a_missing_bench_json_is_refused_and_nothing_is_written(folder):
    os.remove(folder / "bench.json")
    shutil.rmtree(folder / "report_files")
    os.remove(folder / "report.html")
    done = report(folder)
    assert_refused(folder, done, f"{folder}/bench.json: missing")
    assert not (folder / "report.html").exists() and not (folder / "report_files").exists()


def test_a_corrupt_bench_json_is_refused_and_the_older_report_stays(folder):
    before = (folder / "report.html").read_bytes()
    (folder / "bench.json").write_text('{"format": "vsgrasp-bench/1", "suite": ')
    assert_refused(folder, report(folder), f"{folder}/bench.json: not valid JSON (line 1")
    assert (folder / "report.html").read_bytes() == before


@pytest.mark.parametrize("change, words", [
    (lambda b: b.update(format="vsgrasp-bench/9"), ["bench.json: key format", "vsgrasp-bench/1"]),
    (lambda b: b["controllers"]["ibvs"]["cells"]["base"].update(wilson95=[0.9, 0.1]),
     ["bench.json: key controllers.ibvs.cells.base.wilson95", "low <= high"]),
    (lambda b: b["controllers"]["still"]["cells"]["fast"].pop("outcomes"),
     ["bench.json: key controllers.still.cells.fast.outcomes: missing"]),
    (lambda b: b["controllers"]["ibvs"]["cells"]["base"].update(run_folder="../elsewhere"),
     ["key controllers.ibvs.cells.base.run_folder", "is not a folder inside"]),
    (lambda b: b["controllers"]["ibvs"]["cells"]["fast"]["examples"].update(failure=0),  # fast: 2/2 grasped
     ["key controllers.ibvs.cells.fast.examples.failure: episode 0", "is a success"]),
    (lambda b: b["controllers"]["ibvs"]["cells"]["fast"].update(scenario_hash="0123456789abcdef"),
     ["cells/fast/ibvs/manifest.json: key identity.scenario_hash", "0123456789abcdef"]),
    (lambda b: b["controllers"]["still"]["cells"]["base"].update(seed=12),
     ["cells/base/still/manifest.json: key identity.seed", "other episodes"]),
])
def test_a_bad_bench_json_is_refused_naming_the_key(folder, change, words):
    edit_json(folder / "bench.json", change)
    before = (folder / "report.html").read_bytes()
    assert_refused(folder, report(folder), *words)
    assert (folder / "report.html").read_bytes() == before


def test_a_manifest_of_another_suite_is_refused(folder):
    edit_json(folder / "bench_manifest.json", lambda m: m["suite"].update(hash="ffffffffffffffff"))
    assert_refused(folder, report(folder), "bench_manifest.json: key suite.hash", "ffffffffffffffff",
                   "different benches")


def test_a_run_folder_of_another_suite_is_refused(folder):
    edit_json(folder / "cells" / "base" / "still" / "manifest.json",
              lambda m: m["bench"].update(suite={"name": "other", "version": 1, "hash": "0000000000000000"}))
    assert_refused(folder, report(folder), "cells/base/still/manifest.json: key bench.suite.hash", "another suite")


def test_a_run_folder_without_gl_renderer_is_refused(folder):
    edit_json(folder / "cells" / "fast" / "still" / "manifest.json", lambda m: m["gl"].pop("gl_renderer"))
    assert_refused(folder, report(folder), "cells/fast/still/manifest.json: key gl.gl_renderer: missing")


def test_a_capped_bench_is_labelled_as_not_the_suites_score(folder):
    with open(folder / "report.html") as f:
        assert "NOT the suite's score" not in f.read()
    edit_json(folder / "bench.json", lambda b: b.update(capped=True, max_episodes=2))
    assert report(folder).returncode == 0
    with open(folder / "report.html") as f:
        page = f.read()
    assert "CAPPED RUN: NOT the suite's score." in page  # the banner at the top
    assert page.count("NOT the suite's score") == 3  # banner, title of the scores, provenance
    assert "<title>[CAPPED] " in page and "capped at 2 per cell: NOT the suite&#39;s score" in page


def test_missing_jinja2_names_the_debian_package(folder):
    blocked = ("import runpy, sys; sys.modules['jinja2'] = None; sys.argv = sys.argv[1:]; "
               "runpy.run_path(sys.argv[0], run_name='__main__')")
    done = subprocess.run(["/usr/bin/python3", "-c", blocked, str(SCRIPT), str(folder)], capture_output=True,
                          text=True)
    assert done.returncode == 1
    assert "install the Debian package python3-jinja2" in done.stderr


def test_missing_vega_names_the_debian_package(folder):
    before = (folder / "report.html").read_bytes()
    done = report(folder, {"VSGRASP_VEGA_DIR": str(folder / "no-vega-here")})
    assert done.returncode == 1
    assert "install the Debian package libjs-vega" in done.stderr
    assert (folder / "report.html").read_bytes() == before


def test_a_missing_python_names_the_debian_packages(folder):
    done = report(folder, {"VSGRASP_REPORT_PYTHON": str(folder / "no-python3")})
    assert done.returncode == 1
    assert "install the Debian packages python3 and python3-jinja2" in done.stderr


def test_the_python_package_writes_the_same_page(folder):
    vsgrasp = pytest.importorskip("vsgrasp")
    before = (folder / "report.html").read_bytes()
    os.remove(folder / "report.html")
    assert vsgrasp.report(folder) == (folder / "report.html").resolve()
    assert (folder / "report.html").read_bytes() == before
    os.remove(folder / "bench.json")
    with pytest.raises(ValueError, match="bench.json: missing"):
        vsgrasp.report(folder)


def test_bench_table_is_bench_json_in_markdown(bench_dir, tmp_path):
    """scripts/bench_table.py: one row per controller with bench.json's score, spliced between its markers."""
    script = str(SOURCE / "scripts" / "bench_table.py")
    with open(bench_dir / "bench.json") as f:
        bench = json.load(f)
    target = tmp_path / "page.md"
    target.write_text("before\n<!-- bench table: x -->\nold\n<!-- end bench table -->\nafter\n")
    done = subprocess.run([sys.executable, script, str(bench_dir), "--splice", str(target)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    text = target.read_text()
    assert text.startswith("before\n<!-- bench table: generated by") and text.endswith("<!-- end bench table -->\nafter\n")
    assert "old" not in text
    for label, c in bench["controllers"].items():
        assert f"| {label} | {c['score']['mean']:.3f} [{c['score']['ci95'][0]:.3f}, {c['score']['ci95'][1]:.3f}]" in text
    assert bench["suite"]["hash"] in text
    missing = subprocess.run([sys.executable, script, str(tmp_path)], capture_output=True, text=True)
    assert missing.returncode == 2 and "bench.json" in missing.stderr
    # --order and --pair: the pair shown the other way round is the same comparison negated
    a, b = list(bench["controllers"])[:2]
    pair = bench["pairs"][0]
    assert (pair["a"], pair["b"]) == (a, b)
    shown = subprocess.run([sys.executable, script, str(bench_dir), "--order", b, "--pair", b, a],
                           capture_output=True, text=True)
    assert shown.returncode == 0, shown.stderr
    rows = [line for line in shown.stdout.splitlines() if line.startswith("| ")]
    assert rows[1].startswith(f"| {b} |") and rows[2].startswith(f"| {a} |"), rows
    d = pair["difference"]
    assert f"| {b} − {a} | {-d['mean']:+.3f} [{-d['ci95'][1]:+.3f}, {-d['ci95'][0]:+.3f}]" in shown.stdout
    assert f"| {a} − {b} |" not in shown.stdout
    cells = subprocess.run([sys.executable, script, str(bench_dir), "--cells"], capture_output=True, text=True)
    assert cells.returncode == 0, cells.stderr
    for cell in bench["cells"]:
        row = next(line for line in cells.stdout.splitlines() if line.startswith(f"| {cell['name']} |"))
        for label, c in bench["controllers"].items():
            assert f"{c['cells'][cell['name']]['successes']}/{c['cells'][cell['name']]['episodes']}" in row, row
    wrong = subprocess.run([sys.executable, script, str(bench_dir), "--pair", a, "telepathy"],
                           capture_output=True, text=True)
    assert wrong.returncode == 2 and "no such pair" in wrong.stderr
