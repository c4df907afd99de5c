#!/usr/bin/env bash
# Runs one libFuzzer target of tests/fuzz for SECONDS from its seeds and its kept corpus, and prints what it
# did: executions, corpus size and coverage (edges). Exit 0: no finding; otherwise libFuzzer's exit code,
# with the input that failed under BUILD/fuzz/findings/TARGET/ (replay it: BUILD/tests/fuzz/fuzz_TARGET FILE).
#   bash scripts/fuzz.sh TARGET SECONDS [--build DIR] [-- more libFuzzer flags, e.g. -jobs=2]
#   bash scripts/fuzz.sh --list
# The build is scripts/sanitize.sh's (build-sanitize/ unless --build). Contract of every target: an input of
# at most 64 KiB is accepted or refused with the tool's error type within 1 s, with no sanitizer report,
# leak or other exception (docs/testing.md, "Fuzzing"). VSGRASP_FUZZ_TIMEOUT_S changes the 1 s (CI's smoke runs
# allow 3 s: two sanitizer processes share its cores).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
targets=(scenario_yaml set_overrides urdf weights checkpoint critic_fll resume train_state merge)
if [ "${1:-}" = --list ]; then printf '%s\n' "${targets[@]}"; exit 0; fi
[ $# -ge 2 ] || { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
target=$1 seconds=$2
shift 2
build=$root/build-sanitize
if [ "${1:-}" = --build ]; then build=$2; shift 2; fi
[ "${1:-}" = -- ] && shift
[[ " ${targets[*]} " == *" $target "* ]] || { echo "fuzz.sh: unknown target '$target' (targets: ${targets[*]})" >&2; exit 2; }
[[ "$seconds" =~ ^[0-9]+$ ]] || { echo "fuzz.sh: SECONDS must be a whole number, got '$seconds'" >&2; exit 2; }
binary=$build/tests/fuzz/fuzz_$target
[ -x "$binary" ] || { echo "fuzz.sh: $binary not built: run bash scripts/sanitize.sh --build-only" >&2; exit 2; }

corpus=$build/fuzz/corpus/$target
findings=$build/fuzz/findings/$target
generated=$build/fuzz/generated/$target
mkdir -p "$corpus" "$findings" "$generated"
seeds=("$root/tests/fuzz/seeds/$target")
case $target in  # the inputs the project ships are seeds too
  scenario_yaml) seeds+=("$root/assets/scenarios") ;;
  urdf) seeds+=("$root/assets/rvm2") ;;
  weights) seeds+=("$root/assets/firl") ;;
  critic_fll) seeds+=("$root/assets/critic") ;;
  resume | train_state | checkpoint)  # a seed that holds this build's own run identity
    VSGRASP_FUZZ_WRITE_SEED=$generated/seed "$binary" >"$generated/seed.log" 2>&1 ||
      { echo "fuzz.sh: $binary could not write its seed (see $generated/seed.log)" >&2; exit 1; }
    seeds+=("$generated") ;;
esac
existing=()
for d in "${seeds[@]}"; do [ -d "$d" ] && existing+=("$d"); done
case $target in
  resume | train_state | merge) dict=json_run ;;
  checkpoint) dict=weights ;;
  *) dict=$target ;;
esac
dict=(-dict="$root/tests/fuzz/dict/$dict.dict")

log=$build/fuzz/$target.log
# the targets write each input's files under $TMPDIR: a RAM disk where there is one (1.5x the executions)
if [ -z "${TMPDIR:-}" ] && [ -w /dev/shm ]; then export TMPDIR=/dev/shm; fi
export ASAN_OPTIONS=detect_leaks=1
export LSAN_OPTIONS=suppressions=$root/tests/sanitize/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
rc=0
start=$SECONDS
(cd "$build/fuzz" && "$binary" -max_total_time="$seconds" -max_len=65536 -timeout="${VSGRASP_FUZZ_TIMEOUT_S:-1}" -rss_limit_mb=2048 \
   -print_final_stats=1 -artifact_prefix="$findings/" "${dict[@]}" "$@" "$corpus" "${existing[@]}") >"$log" 2>&1 || rc=$?
runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | awk '{s+=$2} END {print s+0}' || true)
last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
edges=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last" || true)
files=$(find "$corpus" -type f | wc -l)
echo "fuzz $target: ${runs} executions in $((SECONDS - start)) s (limit ${seconds} s), corpus ${files} inputs, coverage ${edges:-?} edges (log $log)"
if [ "$rc" -ne 0 ]; then
  echo "fuzz $target: FINDING (exit $rc); the input is in $findings/:" >&2
  grep -E 'ERROR|SUMMARY|escaped|Test unit written|timeout' "$log" | head -20 >&2
fi
exit "$rc"
