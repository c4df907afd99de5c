#!/usr/bin/env bash
# The sanitizer build (docs/testing.md): clang with AddressSanitizer + UndefinedBehaviorSanitizer (the first
# finding aborts the test) and libFuzzer's coverage, into build-sanitize/. Runs the fast tests in it, then
# each fuzz target's smoke run (tests/fuzz, VSGRASP_FUZZ_SMOKE_S seconds each, default 30, five at a time).
# CI runs it.
#   bash scripts/sanitize.sh                 install, build, fast tests, fuzz smoke runs
#   bash scripts/sanitize.sh --build-only    install and build only
#   bash scripts/sanitize.sh --fuzz-only     install, build, the fuzz smoke runs only
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-all}
case $mode in all | --build-only | --fuzz-only) ;; *) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 2 ;; esac
bash scripts/setup.sh --packages-only
bash scripts/install_missing.sh clang llvm libclang-rt-14-dev

build_dir=${VSGRASP_SANITIZE_BUILD_DIR:-build-sanitize}
# -O1 at a fraction of a debug build's test time; reports name functions (VSGRASP_SANITIZE_FLAGS=
# "-O1 -gline-tables-only" adds file:line, a longer build). Left out: the Python module (an instrumented
# extension needs the sanitizer runtime preloaded into the interpreter), the benchmark programs and
# libvsgrasp.so, which only the slow package test uses.
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="${VSGRASP_SANITIZE_FLAGS:--O1}" -DVSGRASP_SANITIZE=address,undefined \
  -DVSGRASP_FUZZ=ON -DVSGRASP_PYTHON=OFF -DVSGRASP_BENCHMARKS=OFF -DVSGRASP_SHARED_LIBRARY=OFF \
  -DVSGRASP_FUZZ_SMOKE_S="${VSGRASP_FUZZ_SMOKE_S:-30}" >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
[ "$mode" = --build-only ] && exit 0

left_out='^(ShadedCornerDetector\.(ShadowOnTheMiddleOfTheTopKeepsTheCorners|RenderedFingersAreRefused|'
left_out+='GreyLevelEdgesBeatBinaryMaskEdges|AccuracyLitNoiseSigma5WithBlur)|ModelCornerDetector\.'
left_out+='(AccuracyLitNoiseSigma5WithBlur|ShadowsOnTheTopKeepTheCorners)|CornerDetector\.AccuracyOverRandomPosesCleanAndNoisy)$'
if [ "$mode" = all ]; then
  # The tests run without leak checking: Mesa's GL driver is unloaded at exit and what it kept shows as
  # leaks of an "<unknown module>" that no suppression can name (the fuzz targets, which render nothing,
  # check leaks). Left out: two detection-count tests whose thresholds were measured with GCC builds (this
  # clang build finds 7 of 8 and 19 of 21: another compiler's arithmetic, no sanitizer report), and the five
  # accuracy tables of the detectors (hundreds of views each, 30-46 s apiece here under the sanitizers; the
  # detectors' other tests run their code on fewer views), to keep CI within its time.
  ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:detect_stack_use_after_return=0" \
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)" -L '^fast$' -E "$left_out"
fi
# five at a time: each target fuzzes 30 s of wall time, CI's wall time is two rounds
ctest --test-dir "$build_dir" --output-on-failure -j5 -L '^fuzz$'
