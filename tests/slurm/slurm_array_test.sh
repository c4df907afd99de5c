#!/usr/bin/env bash
# Slurm.ArrayOfShardsMergesToTheUnshardedRun — vsgrasp on a real single-node Slurm (docs/cluster.md).
#
#   bash tests/slurm/slurm_array_test.sh VSGRASP_BIN SOURCE_DIR
#   bash tests/slurm/slurm_array_test.sh --daemons-only        # the Slurm part only: hostname array + dependent job
#
# 1. installs Debian's slurm-wlm and munge when missing (apt-get, as root or through sudo), with a temporary
#    /usr/sbin/policy-rc.d so the packages' own services are not started;
# 2. in a fresh temp dir: a munge key, munged (own socket, pid, log and seed files), a generated slurm.conf
#    for one node "localhost" on 127.0.0.1 (proctrack/linuxproc, task/none, no cgroup, SlurmUser=root,
#    every state/spool/log/pid path in the temp dir, free ports), slurmctld and slurmd in the foreground as
#    children of this script; waits until sinfo says the node is idle;
# 3. submits, with the real scripts/slurm/submit.sh, a 2-task array of a 4-episode ibvs run on paper.yaml
#    (seed 3) and its dependent merge; runs the same run unsharded with the binary directly meanwhile;
#    requeues task 0 (`scontrol requeue`) once it has finished an episode; waits for both jobs (10 min);
# 4. checks task 0 ran twice and kept the episodes it had finished (resumed, not redone), and that
#    merged/summary.json and merged/results.jsonl are byte-identical (cmp) to the unsharded run's;
# 5. always (trap EXIT): cancels the jobs, stops the processes it started by their PIDs, removes the temp dir.
#
# Environment: VSGRASP_SLURM_TEST_CONTROLLER (default ibvs), VSGRASP_SLURM_TEST_EPISODES (default 4),
# VSGRASP_SLURM_TEST_TIMEOUT_S (default 600), VSGRASP_SLURM_TEST_REQUEUE=0 (no requeue step),
# VSGRASP_KEEP_TEST_DIRS=1 keeps the temp dir to look at.
# Exit status: 0 pass, 1 fail, 77 skipped (not root and no password-less sudo: cannot install or run Slurm).
set -euo pipefail

t_start="$(date +%s.%N)"
say() { echo "[slurm-test] $*"; }
elapsed() { awk -v a="$t_start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }

daemons_only=0
if [[ "${1:-}" == --daemons-only ]]; then
  daemons_only=1
else
  (($# == 2)) || { echo "usage: $0 VSGRASP_BIN SOURCE_DIR | $0 --daemons-only" >&2; exit 2; }
  BIN="$(realpath "$1")"
  SRC="$(realpath "$2")"
  [[ -x "$BIN" ]] || { echo "[slurm-test] FAIL: vsgrasp binary '$1' is not executable" >&2; exit 1; }
  [[ -f "$SRC/scripts/slurm/submit.sh" ]] || { echo "[slurm-test] FAIL: '$2' has no scripts/slurm/submit.sh" >&2; exit 1; }
fi
controller="${VSGRASP_SLURM_TEST_CONTROLLER:-ibvs}"
episodes="${VSGRASP_SLURM_TEST_EPISODES:-4}"
seed=3
timeout_s="${VSGRASP_SLURM_TEST_TIMEOUT_S:-600}"
requeue="${VSGRASP_SLURM_TEST_REQUEUE:-1}"

# Nothing of a surrounding Slurm job (or a site's slurm.conf) may leak into this cluster or into the
# unsharded reference run (vsgrasp run reads SLURM_ARRAY_TASK_ID / _COUNT).
for v in "${!SLURM_@}"; do unset "$v"; done

# ---- root ------------------------------------------------------------------------------------------------
# slurmd launches jobs as root here (SlurmUser=root) and apt-get needs root: without it, start again
# through password-less sudo, else skip.
if ((EUID != 0)); then
  if command -v sudo >/dev/null && sudo -n true 2>/dev/null; then
    echo "[slurm-test] not root: running again through sudo"
    exec sudo -n -E bash "$(realpath "$0")" "$@"
  fi
  echo "[slurm-test] SKIP: needs root or password-less sudo (to install slurm-wlm/munge and run slurmd as root)"
  exit 77
fi

# ---- state for the cleanup ---------------------------------------------------------------------------------
TMP=""
declare -A PIDS=()      # name -> pid of each process this script started
created_policy_rc=0
status="FAIL"

tail_logs() {
  [[ -n "$TMP" && -d "$TMP" ]] || return 0
  local f
  for f in "$TMP"/munge/munged.stderr "$TMP"/slurm/log/slurmctld.log "$TMP"/slurm/log/slurmd.log \
           "$TMP"/work/sharded/logs/*.out "$TMP"/work/unsharded.log "$TMP"/work/scontrol.err; do
    [[ -f "$f" ]] || continue
    echo "----- last 40 lines of $f"
    tail -n 40 "$f" || true
  done
}

stop_pid() { # name pid: SIGTERM, 15 s grace, then SIGKILL; reap it (it is our child)
  local name="$1" pid="$2" i
  kill -0 "$pid" 2>/dev/null || { wait "$pid" 2>/dev/null || true; return 0; }
  kill -TERM "$pid" 2>/dev/null || true
  for ((i = 0; i < 75; i++)); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
  if kill -0 "$pid" 2>/dev/null; then
    say "cleanup: $name (pid $pid) ignored SIGTERM for 15 s; SIGKILL"
    kill -KILL "$pid" 2>/dev/null || true
  fi
  wait "$pid" 2>/dev/null || true
}

job_processes() { # pids of processes of this test's cluster: slurmstepd and job scripts carry our SLURM_CONF
  [[ -n "$TMP" ]] || return 0
  local e pid
  for e in /proc/[0-9]*/environ; do
    pid="${e#/proc/}"; pid="${pid%/environ}"
    [[ "$pid" == "$$" || "$pid" == "$BASHPID" ]] && continue
    grep -qzx "SLURM_CONF=$TMP/slurm/slurm.conf" "$e" 2>/dev/null && echo "$pid"
  done
  return 0
}

cleanup() {
  local rc=$? i pids
  trap - EXIT INT TERM HUP
  set +e
  if [[ "$status" != PASS ]]; then
    echo "[slurm-test] FAILED (exit $rc) after $(elapsed) s; daemon and job logs:" >&2
    tail_logs >&2
  fi
  if [[ -n "${PIDS[slurmctld]:-}" ]] && kill -0 "${PIDS[slurmctld]}" 2>/dev/null; then
    # cancel whatever is left, give slurmd a moment to end its job steps
    # shellcheck disable=SC2046  # one argument per job id
    scancel --quiet $(squeue -h -o %i 2>/dev/null) 2>/dev/null
    for ((i = 0; i < 50; i++)); do [[ -z "$(squeue -h -o %i 2>/dev/null)" ]] && break; sleep 0.2; done
  fi
  [[ -n "${PIDS[reference]:-}" ]] && stop_pid "unsharded vsgrasp run" "${PIDS[reference]}"
  for name in slurmd slurmctld munged; do
    [[ -n "${PIDS[$name]:-}" ]] && stop_pid "$name" "${PIDS[$name]}"
  done
  # slurmstepd and job processes outlive slurmd by design: end those of this cluster (by PID, found by the
  # SLURM_CONF path of this test's temp dir in their environment), if any are left.
  pids="$(job_processes)"
  if [[ -n "$pids" ]]; then
    say "cleanup: ending leftover job processes of this cluster: ${pids//$'\n'/ }"
    for p in $pids; do kill -TERM "$p" 2>/dev/null; done
    sleep 1
    for p in $(job_processes); do kill -KILL "$p" 2>/dev/null; done
  fi
  if ((created_policy_rc)); then rm -f /usr/sbin/policy-rc.d; fi
  if [[ -n "$TMP" && -d "$TMP" ]]; then
    if [[ "${VSGRASP_KEEP_TEST_DIRS:-0}" == 1 ]]; then
      say "kept $TMP (VSGRASP_KEEP_TEST_DIRS=1)"
    else
      rm -rf -- "$TMP"
    fi
  fi
  say "wall time of the test: $(elapsed) s ($status)"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
trap 'exit 129' HUP

fail() { echo "[slurm-test] FAIL: $*" >&2; exit 1; }

# ---- temp dir -----------------------------------------------------------------------------------------------
# munged refuses a socket whose directory (and every parent) is not searchable by all: "Socket is
# inaccessible: execute permissions for all required on ...". mktemp -d makes 0700, hence 0711.
TMP="$(mktemp -d "${TMPDIR:-/tmp}/vsgrasp-slurm.XXXXXX")"
chmod 711 "$TMP"
mkdir -p "$TMP"/munge "$TMP"/munge-run "$TMP"/slurm/{state,spool,log,run} "$TMP"/work
chmod 700 "$TMP"/munge          # key, seed and log: private
chmod 755 "$TMP"/munge-run      # the socket: reachable by every user (job steps, clients)
say "temp dir $TMP"

# ---- 1. packages ------------------------------------------------------------------------------------------
missing=()
for c in munged slurmctld slurmd sbatch squeue sinfo scontrol scancel; do command -v "$c" >/dev/null || missing+=("$c"); done
if ((${#missing[@]})); then
  say "installing slurm-wlm and munge (missing: ${missing[*]})"
  command -v apt-get >/dev/null || fail "${missing[*]} missing and no apt-get to install slurm-wlm and munge"
  # The packages' postinst start munge, slurmctld and slurmd through invoke-rc.d wherever it can (systemd,
  # or sysvinit with a known runlevel) and would leave a system munged running; a policy-rc.d that says
  # 101 ("action forbidden") stops that. Ours only lives for the install (Docker-style images ship one).
  if [[ ! -e /usr/sbin/policy-rc.d ]]; then
    printf '#!/bin/sh\nexit 101\n' | tee /usr/sbin/policy-rc.d >/dev/null
    chmod 755 /usr/sbin/policy-rc.d
    created_policy_rc=1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >"$TMP/apt.log" 2>&1 \
    || say "apt-get update failed; trying the install with the package lists there are"
  apt-get install -y -q --no-install-recommends slurm-wlm munge >>"$TMP/apt.log" 2>&1 \
    || fail "apt-get install slurm-wlm munge failed: $(tail -n 20 "$TMP/apt.log")"
  if ((created_policy_rc)); then rm -f /usr/sbin/policy-rc.d; created_policy_rc=0; fi
  for c in "${missing[@]}"; do command -v "$c" >/dev/null || fail "$c still missing after installing slurm-wlm and munge"; done
fi
say "$(slurmctld -V) · $(munged -V 2>&1 | sed -n 1p)"

# ---- 2. munged, slurmctld, slurmd ---------------------------------------------------------------------------
# munged --foreground logs to its stderr only (not to --log-file).

if command -v mungekey >/dev/null; then
  mungekey --create --keyfile="$TMP/munge/munge.key"
else
  dd if=/dev/urandom of="$TMP/munge/munge.key" bs=1024 count=1 status=none
fi
chmod 600 "$TMP/munge/munge.key"
MUNGE_SOCKET="$TMP/munge-run/munge.socket"
munged --foreground --key-file="$TMP/munge/munge.key" --socket="$MUNGE_SOCKET" \
  --pid-file="$TMP/munge-run/munged.pid" \
  --seed-file="$TMP/munge/munged.seed" >>"$TMP/munge/munged.stderr" 2>&1 &
PIDS[munged]=$!
for ((i = 0; i < 50; i++)); do
  [[ -S "$MUNGE_SOCKET" ]] && break
  kill -0 "${PIDS[munged]}" 2>/dev/null || fail "munged exited at once: $(cat "$TMP/munge/munged.stderr")"
  sleep 0.2
done
munge -n --socket="$MUNGE_SOCKET" | unmunge --socket="$MUNGE_SOCKET" >/dev/null \
  || fail "munge/unmunge round trip through $MUNGE_SOCKET failed"
say "munged up (pid ${PIDS[munged]})"

port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
free_port() { local p="$1"; while ! port_free "$p"; do p=$((p + 1)); done; echo "$p"; }
ctld_port="$(free_port 6817)"
slurmd_port="$(free_port $((ctld_port + 1)))"

# The node's real layout (slurmd -C: "NodeName=vm CPUs=2 Boards=1 SocketsPerBoard=1 CoresPerSocket=2
# ThreadsPerCore=1 RealMemory=24105"); a node that claims more than it has is drained as "invalid".
hw="$(slurmd -C | sed -n 1p)"
field() { sed -n "s/.*\b$1=\([0-9]*\).*/\1/p" <<<"$hw"; }
cpus="$(field CPUs)"; sockets="$(field SocketsPerBoard)"; cores="$(field CoresPerSocket)"
threads="$(field ThreadsPerCore)"; mem="$(field RealMemory)"
[[ -n "$cpus" && -n "$sockets" && -n "$cores" && -n "$threads" && -n "$mem" ]] \
  || fail "could not read the node layout from 'slurmd -C': $hw"

export SLURM_CONF="$TMP/slurm/slurm.conf"
cat >"$SLURM_CONF" <<EOF
# generated by tests/slurm/slurm_array_test.sh: one node on loopback, everything under $TMP
ClusterName=vsgrasp-ci
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$MUNGE_SOCKET,cred_expire=10
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$TMP/slurm/state
SlurmdSpoolDir=$TMP/slurm/spool
SlurmctldPidFile=$TMP/slurm/run/slurmctld.pid
SlurmdPidFile=$TMP/slurm/run/slurmd.pid
SlurmctldLogFile=$TMP/slurm/log/slurmctld.log
SlurmdLogFile=$TMP/slurm/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SchedulerParameters=bf_interval=1,sched_interval=2
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
MinJobAge=3600
MailProg=/bin/true
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus Sockets=$sockets CoresPerSocket=$cores ThreadsPerCore=$threads RealMemory=$mem State=UNKNOWN
PartitionName=ci Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF

# -D: stay in the foreground, as children of this script (exact PIDs, no pid-file race; a ctest timeout that
# kills this process group ends them too). slurmd -N localhost: the node's name is not this host's name.
slurmctld -D -f "$SLURM_CONF" >>"$TMP/slurm/log/slurmctld.stderr" 2>&1 &
PIDS[slurmctld]=$!
slurmd -D -f "$SLURM_CONF" -N localhost >>"$TMP/slurm/log/slurmd.stderr" 2>&1 &
PIDS[slurmd]=$!
say "slurmctld (pid ${PIDS[slurmctld]}, port $ctld_port) and slurmd (pid ${PIDS[slurmd]}, port $slurmd_port) started"

state=""
for ((i = 0; i < 120; i++)); do
  for name in slurmctld slurmd; do
    kill -0 "${PIDS[$name]}" 2>/dev/null \
      || fail "$name exited: $(tail -n 5 "$TMP/slurm/log/$name.stderr" "$TMP/slurm/log/$name.log" 2>/dev/null)"
  done
  state="$(sinfo -h -n localhost -o %T 2>/dev/null || true)"
  [[ "$state" == idle ]] && break
  sleep 0.5
done
[[ "$state" == idle ]] || fail "node localhost not idle after 60 s (sinfo says '${state:-nothing}'); scontrol: $(scontrol show node localhost 2>&1 | tr -s ' \n' ' ')"
say "node idle after $(elapsed) s: $(sinfo -h -o '%P %a %D %T %N %c CPUs')"

# ---- waiting for jobs -------------------------------------------------------------------------------------
# No slurmdbd here, so no sacct ("Slurm accounting storage is disabled"): scontrol keeps finished jobs for
# MinJobAge (set to 1 h above). One line per array task.
job_lines() { # scontrol show job -o ID, retried: a busy slurmctld can time out ("Socket timed out on
  # send/recv operation") on a loaded machine; an empty answer must not read as "no such job"
  local out try
  for ((try = 0; try < 10; try++)); do
    out="$(scontrol show job -o "$1" 2>>"$TMP/work/scontrol.err")" && [[ -n "$out" ]] && { echo "$out"; return 0; }
    sleep 1
  done
  echo "[slurm-test] scontrol show job -o $1 gave nothing 10 times: $(tail -n 2 "$TMP/work/scontrol.err")" >&2
  return 0
}
job_states() { job_lines "$1" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | sort | uniq -c | tr -s ' \n' ' '; }
is_final() { # all tasks of job $1 in a final state?
  local s
  s="$(job_lines "$1" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')"
  [[ -n "$s" ]] || return 1
  ! grep -qvE '^(COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE|PREEMPTED)$' <<<"$s"
}
all_completed() { # every task of job $1 COMPLETED with exit code 0:0
  local lines
  lines="$(job_lines "$1")"
  [[ -n "$lines" ]] && ! grep -v 'JobState=COMPLETED .*ExitCode=0:0 ' <<<"$lines" | grep -q .
}
wait_jobs() { # ids...: until every one is final, or the test's deadline
  local id all
  while :; do
    all=1
    for id in "$@"; do is_final "$id" || all=0; done
    ((all)) && return 0
    (($(date +%s) < deadline)) || return 1
    sleep 2
  done
}
show_jobs() { local id; for id in "$@"; do job_lines "$id" | sed 's/^/    /'; done; }
deadline=$(( $(date +%s) + timeout_s ))

if ((daemons_only)); then
  mkdir -p "$TMP/work/smoke"
  cd "$TMP/work/smoke"
  a="$(sbatch --parsable --array=0-1 -o 'array_%A_%a.out' \
        --wrap 'echo "task $SLURM_ARRAY_TASK_ID of $SLURM_ARRAY_TASK_COUNT on $(hostname)"; sleep 2')"
  b="$(sbatch --parsable --dependency="afterok:${a%%;*}" --kill-on-invalid-dep=yes -o 'after_%j.out' \
        --wrap 'echo "after the array: $(cat array_*.out | wc -l) lines"')"
  a="${a%%;*}"; b="${b%%;*}"
  say "submitted array $a and dependent job $b"
  wait_jobs "$a" "$b" || { show_jobs "$a" "$b"; fail "jobs $a/$b not finished within $timeout_s s"; }
  all_completed "$a" && all_completed "$b" || { show_jobs "$a" "$b"; fail "a job did not complete with exit 0"; }
  cat array_*.out after_*.out | sed 's/^/    /'
  grep -q 'after the array: 2 lines' after_*.out || fail "the dependent job ran before both array tasks had written"
  status=PASS
  say "PASS: daemons up, 2-task array and its afterok job completed"
  exit 0
fi

# ---- 3. the sharded run through scripts/slurm, the unsharded one directly -----------------------------------
scenario="$SRC/assets/scenarios/paper.yaml"
sharded="$TMP/work/sharded"
unsharded="$TMP/work/unsharded"
say "submitting 2 shards + merge: $controller, $(basename "$scenario"), $episodes episodes, seed $seed"
ids="$(cd "$TMP/work" && bash "$SRC/scripts/slurm/submit.sh" --bin "$BIN" --scenario "$scenario" \
         --controller "$controller" --episodes "$episodes" --seed "$seed" --shards 2 --jobs 1 --out "$sharded")" \
  || fail "scripts/slurm/submit.sh failed (exit $?)"
array_id="$(sed -n 's/^array_job_id=//p' <<<"$ids")"
merge_id="$(sed -n 's/^merge_job_id=//p' <<<"$ids")"
[[ -n "$array_id" && -n "$merge_id" ]] || fail "submit.sh printed no job ids: $ids"
say "array job $array_id, merge job $merge_id"

# The reference meanwhile (a third process on the cores; it is as deterministic as the shards).
"$BIN" run --scenario "$scenario" --controller "$controller" --episodes "$episodes" --seed "$seed" \
  --out "$unsharded" --quiet >"$TMP/work/unsharded.log" 2>&1 &
PIDS[reference]=$!

# Requeue shard 0 once it has finished an episode (mid-run, as a node failure or `scontrol requeue` would):
# the restarted task must resume its folder, and the merge must still equal the unsharded run.
requeued=""
n_before=0
if ((requeue)); then
  while :; do
    if is_final "${array_id}_0"; then requeued="after it had ended"; break; fi
    # a running shard writes DIR.partial/ (renamed to DIR/ at its end); look at both
    for r in "$sharded/shard_0.partial/results.jsonl" "$sharded/shard_0/results.jsonl"; do
      [[ -s "$r" ]] && { n_before="$(wc -l <"$r")"; requeued="during the run, after $n_before episode(s)"; break 2; }
    done
    (($(date +%s) < deadline)) || { show_jobs "$array_id"; fail "shard 0 neither finished an episode nor ended within $timeout_s s"; }
    sleep 0.2
  done
  scontrol requeue "${array_id}_0" || fail "scontrol requeue ${array_id}_0 failed"
  say "$(elapsed) s  requeued task ${array_id}_0 $requeued"
fi

last=""
while :; do
  final=0
  is_final "$array_id" && is_final "$merge_id" && final=1
  now="array: $(job_states "$array_id")· merge: $(job_states "$merge_id")"
  [[ "$now" != "$last" ]] && say "$(elapsed) s  $now"
  last="$now"
  ((final)) && break
  (($(date +%s) < deadline)) || { show_jobs "$array_id" "$merge_id"; fail "jobs not finished within $timeout_s s"; }
  sleep 2
done
all_completed "$array_id" || { show_jobs "$array_id"; fail "a shard task of array job $array_id did not complete with exit 0"; }
all_completed "$merge_id" || { show_jobs "$merge_id"; fail "merge job $merge_id did not complete with exit 0"; }
if ((requeue)); then
  restarts="$(job_lines "${array_id}_0" | sed -n 's/.*Restarts=\([0-9]*\).*/\1/p')"
  [[ "$restarts" == 1 ]] || { show_jobs "$array_id"; fail "task ${array_id}_0 shows Restarts=${restarts:-?}, not 1"; }
  log0="$sharded/logs/shard_${array_id}_0.out"
  restart_at="$(sed -n 's/.*(restart 1) on [^ ]* at \([0-9T:-]*Z\)[,:].*/\1/p' "$log0")"
  [[ -n "$restart_at" ]] || fail "the log of task ${array_id}_0 shows no second start: $(cat "$log0")"
  # Resumed, not redone: the episodes finished before the requeue keep their files from the first start
  # (the requeued task waits cred_expire = 10 s before it may start again, so the times are apart).
  kept=0
  for t in "$sharded"/shard_0/episode_*/trajectory.csv; do
    (($(stat -c %Y "$t") < $(date -d "$restart_at" +%s))) && kept=$((kept + 1))
  done
  ((kept >= n_before)) || fail "shard 0 redid finished episodes after the requeue: $kept of its episodes predate the restart at $restart_at, $n_before had finished"
  say "task ${array_id}_0 ran twice (Restarts=1); the restart at $restart_at kept $kept finished episode(s) and ran the rest"
fi

ref_rc=0
wait "${PIDS[reference]}" || ref_rc=$?
unset 'PIDS[reference]'
((ref_rc == 0)) || fail "the unsharded run exited $ref_rc: $(tail -n 20 "$TMP/work/unsharded.log")"

# ---- 4. compare ------------------------------------------------------------------------------------------
for d in "$sharded/shard_0" "$sharded/shard_1" "$sharded/merged" "$unsharded"; do
  [[ -f "$d/summary.json" ]] || fail "$d/summary.json missing (folder holds: $(ls "$d" 2>&1 | tr '\n' ' '))"
  [[ -f "$d/results.jsonl" ]] || fail "$d/results.jsonl missing"
done
n0="$(wc -l <"$sharded/shard_0/results.jsonl")"; n1="$(wc -l <"$sharded/shard_1/results.jsonl")"
say "shard_0: $n0 episodes, shard_1: $n1 episodes, merged: $(wc -l <"$sharded/merged/results.jsonl"), unsharded: $(wc -l <"$unsharded/results.jsonl")"
((n0 + n1 == episodes)) || fail "the shards hold $n0 + $n1 episodes, not $episodes"
ok=1
for f in summary.json results.jsonl; do
  if cmp "$sharded/merged/$f" "$unsharded/$f"; then
    say "merged/$f is byte-identical to the unsharded run's"
  else
    echo "[slurm-test] FAIL: merged/$f differs from the unsharded run's:" >&2
    diff "$sharded/merged/$f" "$unsharded/$f" | head -n 20 >&2 || true
    ok=0
  fi
done
((ok)) || exit 1
say "2 Slurm shards + merge == the unsharded run ($controller, $episodes episodes, seed $seed)"

# ---- 5. a bench through scripts/slurm: 2 shard tasks of the report's two-cell suite, merged --------------
suite="$SRC/tests/report/fixture_suite.yaml"
ids="$(cd "$TMP/work" && bash "$SRC/scripts/slurm/submit.sh" --bin "$BIN" --suite "$suite" --controllers oracle \
         --shards 2 --jobs 1 --out "$TMP/work/bench")" || fail "scripts/slurm/submit.sh --suite failed (exit $?)"
array_id="$(sed -n 's/^array_job_id=//p' <<<"$ids")"
merge_id="$(sed -n 's/^merge_job_id=//p' <<<"$ids")"
say "bench: array job $array_id, merge job $merge_id"
"$BIN" bench "$suite" --controllers oracle --out "$TMP/work/bench_unsharded" --quiet >"$TMP/work/bench.log" 2>&1 \
  || fail "the unsharded bench failed: $(tail -n 20 "$TMP/work/bench.log")"
wait_jobs "$array_id" "$merge_id" || { show_jobs "$array_id" "$merge_id"; fail "bench jobs not finished within $timeout_s s"; }
all_completed "$array_id" && all_completed "$merge_id" || { show_jobs "$array_id" "$merge_id"; fail "a bench job did not complete with exit 0"; }
cmp "$TMP/work/bench/merged/bench.json" "$TMP/work/bench_unsharded/bench.json" \
  || fail "the merged bench's bench.json differs from the unsharded bench's"
say "the bench's 2 Slurm shards + merge give the unsharded bench's bench.json, byte for byte"
status=PASS
say "PASS: 2 Slurm shards + merge == the unsharded run ($controller, $episodes episodes, seed $seed), and the same for a bench"
