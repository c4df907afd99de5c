#!/usr/bin/env bash
# Set up (packages, configure, build) and run the default job. Extra arguments go to `vsgrasp run`; an
# option given there replaces the default job's value (e.g. --episodes 5, --seed 7, --out out/mine).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

given() {  # is option $1 among the user's arguments (as "--opt value" or "--opt=value")?
  local opt=$1
  shift
  for a in "$@"; do [[ $a == "$opt" || $a == "$opt="* ]] && return 0; done
  return 1
}
args=()
for pair in "--controller firl" "--scenario assets/scenarios/paper.yaml" "--episodes 20" "--seed 1" \
  "--jobs 0"; do
  read -r opt value <<<"$pair"
  given "$opt" "$@" || args+=("$opt" "$value")
done
given --fig7 "$@" || args+=(--fig7)
# the default folder is replaced; a folder the user names is not (add --overwrite or --resume to it)
given --out "$@" || given --resume "$@" || args+=(--out out/default --overwrite)
exec "${VSGRASP_BUILD_DIR:-build}/runs/vsgrasp" run "${args[@]}" "$@"
