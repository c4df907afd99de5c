"""A small bench folder for the report's tests: the real `vsgrasp bench` on tests/report/fixture_suite.yaml
(2 cells × ibvs and still × 2 episodes, with --video), which holds a failed ibvs episode beside a
successful one and cells where no episode succeeds.

    python3 make_bench_fixture.py OUT [--cli build/runs/vsgrasp] [--source .]
"""

from __future__ import annotations

import argparse
import os
import subprocess

CONTROLLERS = ["ibvs", "still"]


def make_bench_fixture(out: str, cli: str, source: str) -> None:
    suite = os.path.join(source, "tests", "report", "fixture_suite.yaml")
    subprocess.run([cli, "bench", suite, "--controllers", ",".join(CONTROLLERS), "--video", "--quiet",
                    "--jobs", "2", "--out", out], check=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out")
    parser.add_argument("--cli", default=os.path.join("build", "runs", "vsgrasp"))
    parser.add_argument("--source", default=".")
    args = parser.parse_args()
    make_bench_fixture(args.out, args.cli, args.source)


if __name__ == "__main__":
    main()
