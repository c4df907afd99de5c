#!/usr/bin/env bash
# vsgrasp on Slurm, step 2 of 2: merge the shards of run_shards.sbatch into one run folder (docs/cluster.md).
#
# Runs `vsgrasp merge $VSGRASP_OUT/merged $VSGRASP_OUT/shard_0 ... $VSGRASP_OUT/shard_<N-1>`. vsgrasp merge
# refuses shards of another configuration (scenario hash, controller, seed, build) and a missing or
# duplicated episode, naming it; the merged summary.json is byte-identical to the one of the same run done
# unsharded. Usually submitted by scripts/slurm/submit.sh with --dependency=afterok:<array job id>, so it
# starts only once every shard task has exited 0. By hand:
#
#   VSGRASP_BIN=$PWD/build/runs/vsgrasp VSGRASP_OUT=$PWD/out/big VSGRASP_SHARDS=10 \
#     sbatch --dependency=afterok:<array job id> --kill-on-invalid-dep=yes \
#            --output=out/big/logs/merge_%j.out scripts/slurm/merge.sbatch
#
# Parameters (environment):
#   VSGRASP_BIN     absolute path of the vsgrasp binary on the shared file system (required)
#   VSGRASP_OUT     folder of the whole run, holding shard_0 .. shard_<N-1> (required)
#   VSGRASP_SHARDS  N (required): every one of the N shard folders is passed, so a missing one is reported
#   VSGRASP_MERGED  output folder (default $VSGRASP_OUT/merged). If it already holds a merge (the job was
#                   requeued or submitted again), it is replaced: it is rebuilt from the shards only
#                   (a folder there that is not a vsgrasp run folder is an error, never removed).
#
# Site options: uncomment (remove one '#') and adapt; arguments to sbatch override these lines.
##SBATCH --partition=compute
##SBATCH --time=00:30:00
##SBATCH --mem=4G
##SBATCH --account=myproject
#SBATCH --job-name=vsgrasp-merge
#SBATCH --nodes=1
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail

die() { echo "merge.sbatch: $*" >&2; exit 2; }
for v in VSGRASP_BIN VSGRASP_OUT VSGRASP_SHARDS; do
  [[ -n "${!v:-}" ]] || die "$v is not set (see the top of this file)"
done
[[ -x "$VSGRASP_BIN" ]] || die "VSGRASP_BIN=$VSGRASP_BIN is not an executable on $(hostname)"
(( VSGRASP_SHARDS >= 1 )) || die "VSGRASP_SHARDS=$VSGRASP_SHARDS must be at least 1"

merged="${VSGRASP_MERGED:-$VSGRASP_OUT/merged}"
shards=()
for ((i = 0; i < VSGRASP_SHARDS; i++)); do shards+=("$VSGRASP_OUT/shard_$i"); done

# A merge folder left by an earlier attempt of this job is derived data: merge again over it (--overwrite).
# Only a folder that looks like a vsgrasp run folder is replaced; anything else there is an error.
args=(merge)
if [[ -e "$merged" ]]; then
  [[ -f "$merged/manifest.json" || -f "$merged/summary.json" || -f "$merged/bench_manifest.json" ]] \
    || die "$merged exists and is not a vsgrasp run folder; move it away or set VSGRASP_MERGED"
  echo "merge.sbatch: replacing the earlier merge in $merged"
  args+=(--overwrite)
fi
args+=("$merged" "${shards[@]}")
echo "merge.sbatch: job ${SLURM_JOB_ID:-?} on $(hostname) at $(date -u +%FT%TZ): $VSGRASP_BIN ${args[*]}"
exec "$VSGRASP_BIN" "${args[@]}"
