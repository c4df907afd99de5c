#!/usr/bin/env bash
# vsgrasp on Slurm, step 1 of 2: a job array, one task per shard (docs/cluster.md).
#
# Array task i runs shard i/N of one vsgrasp run (episodes with index ≡ i mod N, round-robin) into
# $VSGRASP_OUT/shard_<i>, always through `vsgrasp run --resume`, so a task that is requeued (node failure,
# `scontrol requeue`, preemption) or resubmitted after a time limit continues where it stopped and redoes
# only its unfinished episodes; a shard that is already complete exits 0 without work.
#
# Usually submitted by scripts/slurm/submit.sh, which also submits the dependent merge job. By hand:
#
#   VSGRASP_BIN=$PWD/build/runs/vsgrasp VSGRASP_SCENARIO=$PWD/assets/scenarios/paper.yaml \
#   VSGRASP_CONTROLLER=ibvs VSGRASP_EPISODES=1000 VSGRASP_SEED=1 VSGRASP_SHARDS=10 VSGRASP_OUT=$PWD/out/big \
#     sbatch --array=0-9 --cpus-per-task=4 --output=out/big/logs/shard_%A_%a.out scripts/slurm/run_shards.sbatch
#
# Redo shard 3 alone (same variables, same VSGRASP_SHARDS): sbatch --array=3 ... scripts/slurm/run_shards.sbatch
#
# Parameters (environment; sbatch passes the submitting shell's environment to the job by default):
#   VSGRASP_BIN         absolute path of the vsgrasp binary on the shared file system (required)
#   VSGRASP_SCENARIO    scenario YAML, absolute path (required)
#   VSGRASP_CONTROLLER  ibvs | oracle | firl (required)
#   VSGRASP_EPISODES    episodes of the whole run, all shards together (required)
#   VSGRASP_SEED        base seed (required)
#   VSGRASP_OUT         folder of the whole run on the shared file system; this task writes OUT/shard_<i> (required)
#   VSGRASP_SHARDS      N, the number of shards = array tasks 0..N-1 (recommended). Unset: vsgrasp takes the
#                       shard from SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT,
#                       which is right only when the whole array 0..N-1 is submitted at once.
#   VSGRASP_JOBS        worker processes inside the task (`vsgrasp run --jobs`); default SLURM_CPUS_PER_TASK,
#                       else 1. Ask for the same number of CPUs: sbatch --cpus-per-task=J.
#   LP_NUM_THREADS      Mesa llvmpipe render threads per worker; default: the task's CPUs / VSGRASP_JOBS
#   VSGRASP_RUN_ARGS    extra `vsgrasp run` arguments, split on spaces (e.g. "--predictor none"); optional
#   VSGRASP_SUITE       a bench instead (docs/bench.md): `vsgrasp bench $VSGRASP_SUITE --controllers
#                       $VSGRASP_CONTROLLERS --split $VSGRASP_SPLIT --resume OUT/shard_<i> --shard i/N`; then
#                       VSGRASP_SCENARIO, _CONTROLLER, _EPISODES and _SEED are not used
#   VSGRASP_REQUEUE_ON_SIGNAL=1   optional: with `sbatch --signal=B:USR1@300` the task requeues itself 5 min
#                       before its time limit, and the requeued task resumes the shard (see docs/cluster.md)
#
# Site options: uncomment (remove one '#') and adapt; arguments to sbatch override these lines.
##SBATCH --partition=compute
##SBATCH --time=04:00:00
##SBATCH --cpus-per-task=1
##SBATCH --mem-per-cpu=2G
##SBATCH --account=myproject
##SBATCH --signal=B:USR1@300
#SBATCH --job-name=vsgrasp-shards
#SBATCH --nodes=1
#SBATCH --ntasks=1
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail

die() { echo "run_shards.sbatch: $*" >&2; exit 2; }
required=(VSGRASP_BIN VSGRASP_SCENARIO VSGRASP_CONTROLLER VSGRASP_EPISODES VSGRASP_SEED VSGRASP_OUT)
[[ -n "${VSGRASP_SUITE:-}" ]] && required=(VSGRASP_BIN VSGRASP_SUITE VSGRASP_CONTROLLERS VSGRASP_OUT)
for v in "${required[@]}"; do
  [[ -n "${!v:-}" ]] || die "$v is not set (see the top of this file)"
done
[[ -n "${SLURM_ARRAY_TASK_ID:-}" ]] || die "not an array task: submit with sbatch --array=0-<N-1>"
[[ -x "$VSGRASP_BIN" ]] || die "VSGRASP_BIN=$VSGRASP_BIN is not an executable on $(hostname)"

task="$SLURM_ARRAY_TASK_ID"
shard_dir="$VSGRASP_OUT/shard_$task"
jobs="${VSGRASP_JOBS:-${SLURM_CPUS_PER_TASK:-1}}"

if [[ -n "${VSGRASP_SUITE:-}" ]]; then
  args=(bench "$VSGRASP_SUITE" --controllers "$VSGRASP_CONTROLLERS" --split "${VSGRASP_SPLIT:-test}"
        --jobs "$jobs" --resume "$shard_dir")
else
  args=(run --scenario "$VSGRASP_SCENARIO" --controller "$VSGRASP_CONTROLLER"
        --episodes "$VSGRASP_EPISODES" --seed "$VSGRASP_SEED" --jobs "$jobs" --resume "$shard_dir")
fi
if [[ -n "${VSGRASP_SHARDS:-}" ]]; then
  (( task >= 0 && task < VSGRASP_SHARDS )) || die "array task $task is outside 0..$((VSGRASP_SHARDS - 1))"
  args+=(--shard "$task/$VSGRASP_SHARDS")
fi
# shellcheck disable=SC2206  # word splitting of the extra arguments is intended
[[ -n "${VSGRASP_RUN_ARGS:-}" ]] && args+=($VSGRASP_RUN_ARGS)

# Mesa llvmpipe's render threads per worker: the task's CPUs shared between its workers. Without this a
# 1-job task renders with one thread per CPU of the whole node (Mesa's default) where the site does not
# bind tasks to their CPUs (no task/affinity or task/cgroup). Rendered pixels do not depend on it.
if [[ -z "${LP_NUM_THREADS:-}" ]]; then
  cpus="${SLURM_CPUS_PER_TASK:-$jobs}"
  export LP_NUM_THREADS=$(( cpus / jobs > 0 ? cpus / jobs : 1 ))
fi

mkdir -p "$VSGRASP_OUT"
echo "run_shards.sbatch: job ${SLURM_ARRAY_JOB_ID:-?}_$task (restart ${SLURM_RESTART_COUNT:-0}) on $(hostname)" \
     "at $(date -u +%FT%TZ), LP_NUM_THREADS=$LP_NUM_THREADS: $VSGRASP_BIN ${args[*]}"

if [[ "${VSGRASP_REQUEUE_ON_SIGNAL:-0}" == 1 ]]; then
  # `--signal=B:USR1@S` signals this batch shell S seconds before the time limit; requeueing makes Slurm
  # stop the task and start it again later, where --resume continues the shard.
  "$VSGRASP_BIN" "${args[@]}" &
  child=$!
  trap 'echo "run_shards.sbatch: time limit near, requeueing ${SLURM_ARRAY_JOB_ID}_$task" >&2
        scontrol requeue "${SLURM_ARRAY_JOB_ID}_$task"' USR1
  rc=0
  while :; do
    wait "$child" && rc=0 || rc=$?
    kill -0 "$child" 2>/dev/null || break   # wait returned because of the signal, not the child: wait again
  done
  exit "$rc"
fi
exec "$VSGRASP_BIN" "${args[@]}"
