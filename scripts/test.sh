#!/usr/bin/env bash
# Set up (packages, configure, build) and run the tests with ctest.
#   bash scripts/test.sh            every test: the labels fast, slow, slurm and bench (what CI runs)
#   bash scripts/test.sh --fast     the fast label only (no batches of episodes, trainings, Slurm or
#                                   benchmarks): the edit–build–test loop
# Other arguments go to ctest (e.g. -R '^Cli', -L slow).
set -euo pipefail
cd "$(dirname "$0")/.."
ctest_args=()
for a in "$@"; do
  if [ "$a" = --fast ]; then ctest_args+=(-L '^fast$'); else ctest_args+=("$a"); fi
done
bash scripts/setup.sh
ctest --test-dir "${VSGRASP_BUILD_DIR:-build}" --output-on-failure -j"$(nproc)" "${ctest_args[@]}"
