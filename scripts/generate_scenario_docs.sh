#!/usr/bin/env bash
# Rewrites the generated key reference of docs/scenarios.md (the blocks between its "generated from
# runs/scenario/scenario_keys.cpp" marker lines) from the scenario key table, through the built program:
#   scripts/generate_scenario_docs.sh [path/to/vsgrasp]   (default: build/runs/vsgrasp)
# The text outside the blocks is kept as it is. ctest's Docs.ScenarioKeyReferenceIsTheTables checks it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
vsgrasp=${1:-$root/build/runs/vsgrasp}
doc=$root/docs/scenarios.md
if [[ ! -x $vsgrasp ]]; then
  echo "generate_scenario_docs.sh: $vsgrasp is not a program: build first (cmake --build build) or give its path" >&2
  exit 2
fi
generated=$(mktemp)
trap 'rm -f "$generated"' EXIT
VSGRASP_ASSETS=$root/assets "$vsgrasp" config --keys-markdown --doc "$doc" >"$generated"
if cmp -s "$generated" "$doc"; then
  echo "docs/scenarios.md: up to date"
else
  cat "$generated" >"$doc"
  echo "docs/scenarios.md: key reference rewritten from runs/scenario/scenario_keys.cpp"
fi
