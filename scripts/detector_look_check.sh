#!/usr/bin/env bash
# Every corner detector with every look it can be given, over the sensor noise and blur a scenario allows:
# closed-loop ibvs runs of paper.yaml's motion (EPISODES episodes of SEED per cell) through `vsgrasp sweep`
# over camera.pixel_noise_std, without and with the longest exposure (camera.exposure_s 0.02 at 50 Hz).
# VSGRASP_CHECK_NOISE (a comma list of two or more) and VSGRASP_CHECK_EXPOSURES (a space list) change the grid.
# Writes OUT/table.csv (look, detector, exposure, noise, grasped, episodes); a second call with the same OUT
# keeps the cells the first one finished (an interrupted check goes on). The scenario warnings
# (runs/scenario/scenario_warnings.cpp) name the cells that fail. docs/perception.md has the last table.
#   bash scripts/detector_look_check.sh [OUT=out/detector_look_check] [EPISODES=10] [SEED=2026] [JOBS=2]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-out/detector_look_check} episodes=${2:-10} seed=${3:-2026} jobs=${4:-2}
cli=${VSGRASP_CLI:-$root/build/runs/vsgrasp}
[ -x "$cli" ] || { echo "detector_look_check: $cli not built (bash scripts/setup.sh)" >&2; exit 2; }
noise=${VSGRASP_CHECK_NOISE:-0,5,10,20,50}
exposures=${VSGRASP_CHECK_EXPOSURES:-0 0.02}
# look: the scene keys (paper.yaml has the green top, scene.cube_top_rgb [0.1, 0.8, 0.2]); the detectors it
# can be given (shading and model need a one-colour cube, top_colour a coloured top: the scenario refuses
# the others)
looks=(
  "flat|scene.lighting=flat|top_colour"
  "flat_one_colour|scene.lighting=flat scene.cube_top_rgb=same|shading model"
  "lit_shadows|scene.lighting=lit scene.shadows=true|top_colour"
  "lit_shadows_one_colour|scene.lighting=lit scene.shadows=true scene.cube_top_rgb=same|shading model"
  "lit_no_shadows|scene.lighting=lit scene.shadows=false|top_colour"
  "lit_no_shadows_one_colour|scene.lighting=lit scene.shadows=false scene.cube_top_rgb=same|shading model"
)
mkdir -p "$out"
echo "look,detector,exposure_s,noise_std,grasped,episodes" >"$out/table.csv.tmp"
for entry in "${looks[@]}"; do
  IFS='|' read -r look keys detectors <<<"$entry"
  for detector in $detectors; do
    for exposure in $exposures; do
      sets=()
      for k in $keys; do sets+=(--set "$k"); done
      cell=$out/$look/$detector/exposure_$exposure
      mkdir -p "$(dirname "$cell")"
      [ -f "$cell/sweep.csv" ] ||  # a finished cell of an earlier call is kept (remove OUT to measure afresh)
      "$cli" sweep --scenario "$root/assets/scenarios/paper.yaml" "${sets[@]}" --set "perception.method=$detector" \
        --set "camera.exposure_s=$exposure" --set "camera.pixel_noise_std=$noise" --controllers ibvs \
        --episodes "$episodes" --seed "$seed" --jobs "$jobs" --quiet --resume --out "$cell" >/dev/null 2>"$cell.log" ||
        { echo "detector_look_check: $look/$detector/exposure $exposure failed (see $cell.log)" >&2; exit 1; }
      tail -n +2 "$cell/sweep.csv" | awk -F, -v l="$look" -v d="$detector" -v e="$exposure" \
        '{print l "," d "," e "," $3 "," $5 "," $4}' >>"$out/table.csv.tmp"
      echo "detector_look_check: $look, $detector, exposure $exposure: $(tail -n +2 "$cell/sweep.csv" | awk -F, '{printf "%s:%s/%s ", $3, $5, $4}')"
    done
  done
done
mv "$out/table.csv.tmp" "$out/table.csv"
echo "detector_look_check: $out/table.csv"
