#!/usr/bin/env bash
# The paper rule (eq. 13) studied over the settings the reconstruction chose (docs/firl.md "The paper rule,
# studied"): every setting trained from a fresh net on paper.yaml with each training seed, the net evaluated
# frozen on the same held-out episodes (train's --eval-seed, default 9000) before, during and after the
# training; then one markdown table (scripts/summarize_study.py). Finished trainings are kept: a second call
# with the same OUT continues.
#   bash scripts/paper_rule_study.sh [EPISODES] [SEEDS] [OUT] [JOBS]
#     (defaults: 60 "11 12 13" out/paper_rule_study 2)
#   VSGRASP_STUDY_SETTINGS="base eta_3e-4" restricts it to those settings.
# Needs a built tree (bash scripts/test.sh or scripts/setup.sh) and python3.
set -euo pipefail
cd "$(dirname "$0")/.."
episodes="${1:-60}"
seeds="${2:-11 12 13}"
root="${3:-out/paper_rule_study}"
jobs="${4:-2}"
bin="${VSGRASP_BUILD_DIR:-build}/runs/vsgrasp"
eval_every=$(( episodes / 2 > 0 ? episodes / 2 : 1 ))
eval_episodes=8
mkdir -p "$root"

# name|rule|--set overrides (space separated KEY=VALUE). The first round credits the previous frame's action
# (credit_delay_steps 1, the paper rule's default before this study; its default is now 5)
d1="controller.firl.credit_delay_steps=1"
settings=(
  "base|paper|$d1"
  "eta_3e-4|paper|controller.firl.learning_rate=3e-4 $d1"
  "eta_3e-3|paper|controller.firl.learning_rate=3e-3 $d1"
  "clip_0.01|paper|controller.firl.max_update_norm=0.01 $d1"
  "sigma_max_0.3|paper|controller.firl.sigma_max=0.3 $d1"
  "sigma_const_0.05|paper|controller.firl.sigma_schedule=constant controller.firl.sigma=0.05 $d1"
  "input_scale_10|paper|controller.firl.input_scale_px=10 $d1"
  "output_0.1|paper|controller.firl.output_speed_fraction=0.1 $d1"
  "r_scale_0.3|paper|controller.firl.reinforcement_scale=0.3 $d1"
  "delay_3|paper|controller.firl.credit_delay_steps=3"
  "srv_reference|srv|"
  # second round, around the first round's best (delay_3)
  "delay_2|paper|controller.firl.credit_delay_steps=2"
  "delay_5|paper|controller.firl.credit_delay_steps=5"
  "delay_3_sigma_max_0.3|paper|controller.firl.credit_delay_steps=3 controller.firl.sigma_max=0.3"
  "delay_3_eta_3e-3|paper|controller.firl.credit_delay_steps=3 controller.firl.learning_rate=3e-3"
)

commands="$root/commands.txt"
: > "$commands"
for entry in "${settings[@]}"; do
  IFS='|' read -r name rule sets <<< "$entry"
  if [[ -n "${VSGRASP_STUDY_SETTINGS:-}" && " $VSGRASP_STUDY_SETTINGS " != *" $name "* ]]; then continue; fi
  for seed in $seeds; do
    cmd="$bin train --scenario assets/scenarios/paper.yaml --rule $rule --episodes $episodes --seed $seed"
    cmd+=" --eval-every $eval_every --eval-episodes $eval_episodes --out $root/$name/seed_$seed --resume"
    for s in $sets; do cmd+=" --set $s"; done
    echo "$cmd" >> "$commands"
  done
done
echo "paper_rule_study: $(wc -l < "$commands") trainings, $jobs at a time; commands in $commands" >&2
# each training runs from its own small script, its progress in a log beside its folder
scripts_list="$root/trainings.list"
: > "$scripts_list"
while read -r cmd; do
  out=$(sed -n 's/.* --out \([^ ]*\) .*/\1/p' <<< "$cmd")
  mkdir -p "$(dirname "$out")"
  printf '#!/usr/bin/env bash\n%s > "%s.log" 2>&1 || { echo "FAILED: %s (see %s.log)" >&2; exit 1; }\necho "done %s" >&2\n' \
    "$cmd" "$out" "$out" "$out" "$out" > "$out.sh"
  echo "$out.sh" >> "$scripts_list"
done < "$commands"
xargs -P "$jobs" -n 1 bash < "$scripts_list"
python3 scripts/summarize_study.py "$root" | tee "$root/table.md"
