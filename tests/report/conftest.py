"""The report tests' shared bench folder: made once per pytest run by make_bench_fixture (the real
`vsgrasp bench`), then reported with the real `vsgrasp report`."""

import os
import pathlib
import subprocess
import sys

import pytest

HERE = pathlib.Path(__file__).resolve().parent
SOURCE = pathlib.Path(os.environ.get("VSGRASP_SOURCE_DIR", HERE.parents[1]))
CLI = os.environ.get("VSGRASP_CLI", str(SOURCE / "build" / "runs" / "vsgrasp"))
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(SOURCE / "assets" / "report"))
sys.dont_write_bytecode = True

import make_bench_fixture  # noqa: E402


def pytest_configure(config):
    config.addinivalue_line("markers", "browser: opens the report in headless Chromium")


@pytest.fixture(scope="session")
def bench_dir(tmp_path_factory):
    """A bench folder (2 cells × 2 controllers × 2 episodes) with its report written by `vsgrasp report`."""
    out = tmp_path_factory.mktemp("report") / "bench"
    make_bench_fixture.make_bench_fixture(str(out), CLI, str(SOURCE))
    done = subprocess.run([CLI, "report", str(out)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == str(out / "report.html")
    return out
