#!/usr/bin/env bash
# Set up (packages, configure, build) and run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
ctest --test-dir "${VSGRASP_BUILD_DIR:-build}" --output-on-failure -j"$(nproc)" "$@"
