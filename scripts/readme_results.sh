#!/usr/bin/env bash
# The README's results table, from the runs of scripts/compare_controllers.sh: one row per controller,
# grasped and median tracking error on paper.yaml and fast.yaml, with the command and the version the
# runs recorded, written between the README's results-table markers (scripts/summarize_runs.py --splice).
#   bash scripts/readme_results.sh [RUN_ROOT]     (default out/compare; runs the comparison first when
#                                                  RUN_ROOT holds no finished comparison)
# The comparison is seed 2026, 50 episodes per run, 16 runs two at a time (≈ 30 min on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
root="${1:-out/compare}"
seed=2026
episodes=50
[ -f "$root/table.md" ] || bash scripts/compare_controllers.sh "$seed" "$episodes" "$root"
# the README shows the rows that say most; the per-run table of every run stays in $root/table.md
rows=(firl_srv_online firl_srv_frozen firl_paper_online ibvs_feedforward ibvs_kalman ibvs_plain
  firl_untrained_frozen)
dirs=()
for s in paper fast; do
  for r in "${rows[@]}"; do dirs+=("$root/${s}_$r"); done
done
python3 scripts/summarize_runs.py --by-scenario --splice README.md \
  --generator "bash scripts/readme_results.sh" \
  --command "bash scripts/compare_controllers.sh $seed $episodes" "${dirs[@]}"
echo "readme_results: README.md's results table now holds $root's runs" >&2
