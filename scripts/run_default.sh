#!/usr/bin/env bash
# Set up (packages, configure, build) and run the default job. Extra arguments go to `vsgrasp run`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec "${VSGRASP_BUILD_DIR:-build}/runs/vsgrasp" run --controller firl --scenario assets/scenarios/paper.yaml \
  --episodes 20 --seed 1 --fig7 --jobs 0 --out out/default --overwrite "$@"
