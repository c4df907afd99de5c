#!/usr/bin/env bash
# Installs the Debian 12 packages vsgrasp needs (only those missing), configures and builds into build/.
# Used by the README's two commands; safe to run again (it only rebuilds what changed).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libbullet-dev liburdfdom-dev liburdfdom-tools
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-calib3d-dev
  libegl-dev libgl-dev libopengl-dev libegl-mesa0 libgl1-mesa-dri libglx-mesa0
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfuzzylite-dev libtinyxml-dev
  libgtest-dev
  python3 python3-dev pybind11-dev python3-numpy python3-pytest  # the Python module and its tests
  ffmpeg  # `vsgrasp run --video` (libx264) and ffprobe for its tests
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

build_dir=${VSGRASP_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
