#!/usr/bin/env bash
# Submit one sharded vsgrasp run to Slurm: a job array of N shard tasks (run_shards.sbatch) and a merge job
# (merge.sbatch) that starts when every task has exited 0 (--dependency=afterok). docs/cluster.md.
#
#   scripts/slurm/submit.sh --scenario assets/scenarios/paper.yaml --controller ibvs --episodes 1000 \
#                           --seed 1 --shards 10 --out out/big [--jobs 4] [options]
#   scripts/slurm/submit.sh --suite assets/suites/v1.yaml --controllers ibvs,firl --shards 10 \
#                           --out out/bench [--split test] [--jobs 4] [options]     (a bench, docs/bench.md)
#
# Options (each also read from the environment variable in brackets; an option wins):
#   --scenario FILE     scenario YAML                                  [VSGRASP_SCENARIO]  required
#   --controller NAME   ibvs | oracle | firl                           [VSGRASP_CONTROLLER] required
#   --episodes N        episodes of the whole run                      [VSGRASP_EPISODES]  required
#   --seed S            base seed                                      [VSGRASP_SEED]      required
#   --shards K          array tasks 0..K-1, shard i/K each             [VSGRASP_SHARDS]    required
#   --out DIR           run folder on the shared file system: DIR/shard_<i>, DIR/merged, DIR/logs
#                                                                      [VSGRASP_OUT]       required
#   --suite FILE        a bench instead of a run: this suite file      [VSGRASP_SUITE]
#   --controllers LIST  the bench's --controllers                      [VSGRASP_CONTROLLERS] required with --suite
#   --split NAME        the bench's split                              [VSGRASP_SPLIT]     default test
#                       (with --suite, --scenario, --controller, --episodes and --seed are not used)
#   --jobs J            worker processes per task = --cpus-per-task    [VSGRASP_JOBS]      default 1
#   --bin PATH          vsgrasp binary       [VSGRASP_BIN]   default <this checkout>/build/runs/vsgrasp
#   --throttle M        at most M tasks at once (--array=0-<K-1>%M)    [VSGRASP_THROTTLE]  default: no limit
#   --sbatch-args STR   extra sbatch options for both jobs, split on spaces, e.g.
#                       "--partition=compute --time=04:00:00 --account=me"   [VSGRASP_SBATCH_ARGS]
#   --run-args STR      extra `vsgrasp run` arguments, e.g. "--predictor none"  [VSGRASP_RUN_ARGS]
#   -h, --help          this text
#
# Relative paths are made absolute here (the jobs may start in another folder). Writes DIR/submit.env (the
# VSGRASP_* variables of this run, to resubmit a task or the merge by hand). Prints, on stdout:
#   array_job_id=<id>
#   merge_job_id=<id>
# and on stderr how to follow them. Exit status: 0 submitted, 2 bad arguments, else sbatch's failure.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"

usage() { sed -n '2,/^set -euo/{/^set -euo/d;s/^# \{0,1\}//;p}' "${BASH_SOURCE[0]}"; }
die() { echo "submit.sh: $*" >&2; echo "submit.sh: see scripts/slurm/submit.sh --help" >&2; exit 2; }

scenario="${VSGRASP_SCENARIO:-}"
controller="${VSGRASP_CONTROLLER:-}"
episodes="${VSGRASP_EPISODES:-}"
seed="${VSGRASP_SEED:-}"
shards="${VSGRASP_SHARDS:-}"
out="${VSGRASP_OUT:-}"
jobs="${VSGRASP_JOBS:-1}"
bin="${VSGRASP_BIN:-$repo/build/runs/vsgrasp}"
throttle="${VSGRASP_THROTTLE:-}"
sbatch_args="${VSGRASP_SBATCH_ARGS:-}"
run_args="${VSGRASP_RUN_ARGS:-}"
suite="${VSGRASP_SUITE:-}"
controllers="${VSGRASP_CONTROLLERS:-}"
split="${VSGRASP_SPLIT:-test}"

while (($#)); do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --scenario|--controller|--episodes|--seed|--shards|--out|--jobs|--bin|--throttle|--sbatch-args|--run-args|\
    --suite|--controllers|--split)
      (($# >= 2)) || die "$1 needs a value"
      case "$1" in
        --scenario) scenario="$2" ;;   --controller) controller="$2" ;;  --episodes) episodes="$2" ;;
        --seed) seed="$2" ;;           --shards) shards="$2" ;;          --out) out="$2" ;;
        --jobs) jobs="$2" ;;           --bin) bin="$2" ;;                --throttle) throttle="$2" ;;
        --sbatch-args) sbatch_args="$2" ;;                               --run-args) run_args="$2" ;;
        --suite) suite="$2" ;;         --controllers) controllers="$2" ;; --split) split="$2" ;;
      esac
      shift 2 ;;
    --*=*) set -- "${1%%=*}" "${1#*=}" "${@:2}" ;;
    *) die "unknown argument '$1'" ;;
  esac
done

is_uint() { [[ "$1" =~ ^[0-9]+$ ]]; }
if [[ -n "$suite" ]]; then  # a bench: the suite gives the scenarios, seeds and episodes
  for v in controllers shards out; do [[ -n "${!v}" ]] || die "--$v is required"; done
  [[ -f "$suite" ]] || die "suite '$suite' is not a file"
  is_uint "$shards" && ((shards >= 1)) || die "--shards must be a positive integer, not '$shards'"
else
  for v in scenario controller episodes seed shards out; do
    [[ -n "${!v}" ]] || die "--$v is required"
  done
  case "$controller" in ibvs|oracle|firl) ;; *) die "--controller must be ibvs, oracle or firl, not '$controller'" ;; esac
  is_uint "$episodes" && ((episodes >= 1)) || die "--episodes must be a positive integer, not '$episodes'"
  is_uint "$seed" || die "--seed must be a non-negative integer, not '$seed'"
  is_uint "$shards" && ((shards >= 1)) || die "--shards must be a positive integer, not '$shards'"
  ((shards <= episodes)) || die "--shards $shards is more than --episodes $episodes: some shards would be empty"
  [[ -f "$scenario" ]] || die "scenario '$scenario' is not a file"
fi
is_uint "$jobs" && ((jobs >= 1)) || die "--jobs must be a positive integer (the CPUs each task asks for), not '$jobs'"
[[ -z "$throttle" ]] || { is_uint "$throttle" && ((throttle >= 1)); } || die "--throttle must be a positive integer"
[[ -x "$bin" ]] || die "vsgrasp binary '$bin' is not executable (build it first, or pass --bin)"
command -v sbatch >/dev/null || die "sbatch is not on PATH: run this on a Slurm login node"

abspath() { local d; d="$(cd "$(dirname "$1")" && pwd)"; echo "$d/$(basename "$1")"; }
[[ -z "$scenario" ]] || scenario="$(abspath "$scenario")"
[[ -z "$suite" ]] || suite="$(abspath "$suite")"
bin="$(abspath "$bin")"
mkdir -p "$out/logs"
out="$(cd "$out" && pwd)"

export VSGRASP_BIN="$bin" VSGRASP_SCENARIO="$scenario" VSGRASP_CONTROLLER="$controller" \
       VSGRASP_EPISODES="$episodes" VSGRASP_SEED="$seed" VSGRASP_SHARDS="$shards" VSGRASP_OUT="$out" \
       VSGRASP_JOBS="$jobs" VSGRASP_RUN_ARGS="$run_args" VSGRASP_SUITE="$suite" \
       VSGRASP_CONTROLLERS="$controllers" VSGRASP_SPLIT="$split"

# The run's parameters, for resubmitting one task or the merge by hand later (docs/cluster.md):
#   (. DIR/submit.env && sbatch --array=3 --cpus-per-task="$VSGRASP_JOBS" ... scripts/slurm/run_shards.sbatch)
{
  echo "# written by scripts/slurm/submit.sh at $(date -u +%FT%TZ)"
  for v in VSGRASP_BIN VSGRASP_SCENARIO VSGRASP_CONTROLLER VSGRASP_EPISODES VSGRASP_SEED VSGRASP_SHARDS \
           VSGRASP_OUT VSGRASP_JOBS VSGRASP_RUN_ARGS VSGRASP_SUITE VSGRASP_CONTROLLERS VSGRASP_SPLIT; do
    printf 'export %s=%q\n' "$v" "${!v}"
  done
} >"$out/submit.env"

# shellcheck disable=SC2206  # word splitting of the extra sbatch options is intended
extra=($sbatch_args)
array="0-$((shards - 1))${throttle:+%$throttle}"

# --parsable prints "<id>" or "<id>;<cluster>"
array_id="$(sbatch --parsable --export=ALL --array="$array" --cpus-per-task="$jobs" \
              --output="$out/logs/shard_%A_%a.out" "${extra[@]}" "$here/run_shards.sbatch")"
array_id="${array_id%%;*}"
merge_id="$(sbatch --parsable --export=ALL --dependency="afterok:$array_id" --kill-on-invalid-dep=yes \
              --output="$out/logs/merge_%j.out" "${extra[@]}" "$here/merge.sbatch")"
merge_id="${merge_id%%;*}"

echo "array_job_id=$array_id"
echo "merge_job_id=$merge_id"
cat >&2 <<EOF
submit.sh: $shards shard tasks of ${suite:+the bench $(basename "$suite") ($split) of }'${suite:+$controllers}${suite:-$controller}'${suite:- on $(basename "$scenario"), $episodes episodes, seed $seed}
submit.sh:   array job $array_id -> $out/shard_<i>   (logs: $out/logs/shard_${array_id}_<i>.out)
submit.sh:   merge job $merge_id -> $out/merged      (after every task exits 0)
submit.sh: follow: squeue -j $array_id,$merge_id   ·   after: sacct -j $array_id,$merge_id
EOF
