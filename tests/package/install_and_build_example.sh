#!/usr/bin/env bash
# The installed package from a user's side: installs the build into a fresh prefix, configures and builds
# examples/cpp_servo against it with find_package(vsgrasp), runs the example's servo for one episode with
# the installed assets, and checks the run folder names the controller and its version.
#   install_and_build_example.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >"$work/install.log"
test -f "$prefix/lib/cmake/vsgrasp/vsgrasp-config.cmake"
test -f "$prefix/include/vsgrasp/vsgrasp/vsgrasp.h"
cmake -S "$source/examples/cpp_servo" -B "$work/example" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$work/configure.log"
cmake --build "$work/example" -j2 >"$work/build.log"
cd "$work"  # away from the source tree: the installed assets only
version=$("$work/example/p_servo" --version)
echo "$version"
grep -q "^vsgrasp $(sed -n 's/^project(vsgrasp VERSION \([0-9.]*\).*/\1/p' "$source/CMakeLists.txt") " <<<"$version"
# the example's plain proportional law lags a 10 mm/s cube by ≈ 5 px, so at the default 3 px alignment
# threshold it grasps about one episode in six (docs/results.md §10); at 6 px it grasps (20/20 on seed 2026)
"$work/example/p_servo" run --controller p_servo --scenario "$prefix/share/vsgrasp/assets/scenarios/paper.yaml" \
  --episodes 1 --seed 3 --set controller.align_err_px=6 --out "$work/run" --quiet
grep -q '"controller":"p_servo"' <(tr -d ' \n' <"$work/run/manifest.json")
grep -q '"controller_version":"1.0"' <(tr -d ' \n' <"$work/run/manifest.json")
grep -q "$prefix/share/vsgrasp/assets/rvm2/rvm2.urdf" "$work/run/manifest.json"
python3 - "$work/run/results.jsonl" <<'PY'
import json, sys
r = [json.loads(l) for l in open(sys.argv[1])]
assert len(r) == 1 and r[0]["outcome"] == "success", r
print("p_servo episode 0:", r[0]["outcome"], "in", round(r[0]["time_to_grasp_s"], 2), "s")
PY
# the plug-in runs the installed benchmark suite as the shipped controllers do (a capped smoke run)
"$work/example/p_servo" bench "$prefix/share/vsgrasp/assets/suites/v1.yaml" --max-episodes 1 --quiet \
  --controllers "p_servo:controller.align_err_px=6" --out "$work/bench"
python3 - "$work/bench/bench.json" <<'PY'
import json, sys
b = json.load(open(sys.argv[1]))
c = b["controllers"]["p_servo:controller.align_err_px=6"]
assert b["capped"] and b["suite"]["name"] == "vsgrasp-v1" and len(c["cells"]) == len(b["cells"]), b
print("p_servo bench (capped at 1 episode a cell): score", round(c["score"]["mean"], 3))
PY
