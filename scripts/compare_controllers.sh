#!/usr/bin/env bash
# The controller comparison of docs/firl.md: every row on the same seed and episodes, on paper.yaml and
# fast.yaml, two runs at a time, then one markdown table (scripts/summarize_runs.py).
#   bash scripts/compare_controllers.sh [SEED] [EPISODES] [OUT_ROOT]     (defaults: 2026 50 out/compare)
# Needs a built tree (bash scripts/test.sh or scripts/setup.sh) and python3.
set -euo pipefail
cd "$(dirname "$0")/.."
seed="${1:-2026}"
episodes="${2:-50}"
root="${3:-out/compare}"
bin="${VSGRASP_BUILD_DIR:-build}/runs/vsgrasp"
mkdir -p "$root"

# the Kalman-prediction IBVS variant is a scenario key: derived scenario files beside the runs
for s in paper fast; do
  { cat "assets/scenarios/$s.yaml"; printf 'controller:\n  variant: kalman\n'; } > "$root/${s}_ibvs_kalman.yaml"
done

rows=(
  "ibvs_plain|--controller ibvs --predictor none"
  "ibvs_kalman|--controller ibvs|kalman"
  "ibvs_feedforward|--controller ibvs"
  "firl_srv_online|--controller firl --rule srv"
  "firl_srv_frozen|--controller firl --rule srv --freeze"
  "firl_paper_online|--controller firl --rule paper"
  "firl_paper_frozen|--controller firl --rule paper --freeze"
  "firl_untrained_frozen|--controller firl --weights untrained --freeze"
)
jobs=()
for s in paper fast; do
  for row in "${rows[@]}"; do
    IFS='|' read -r name args variant <<<"$row"
    scenario="assets/scenarios/$s.yaml"
    [ "${variant:-}" = kalman ] && scenario="$root/${s}_ibvs_kalman.yaml"
    jobs+=("$bin run $args --scenario $scenario --episodes $episodes --seed $seed --out $root/${s}_$name --overwrite")
  done
done
printf '%s\n' "${jobs[@]}" > "$root/commands.txt"
# two at a time (one per core), each job's stderr in its own log
i=0
for cmd in "${jobs[@]}"; do
  log="$root/log_$i.txt"
  echo "[$((i + 1))/${#jobs[@]}] $cmd" >&2
  bash -c "$cmd" 2>"$log" &
  i=$((i + 1))
  if (( i % 2 == 0 )); then wait; fi
done
wait
python3 scripts/summarize_runs.py "$root"/paper_* "$root"/fast_* | tee "$root/table.md"
