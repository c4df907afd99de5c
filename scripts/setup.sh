#!/usr/bin/env bash
# Installs the Debian 12 packages vsgrasp needs (only those missing), configures and builds into build/.
# Used by the README's two commands; safe to run again (it only rebuilds what changed).
#   bash scripts/setup.sh [--packages-only]   (--packages-only: install, configure nothing)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libbullet-dev liburdfdom-dev liburdfdom-tools
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-calib3d-dev
  libegl-dev libgl-dev libopengl-dev libegl-mesa0 libgl1-mesa-dri libglx-mesa0
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfuzzylite-dev libtinyxml-dev
  libgtest-dev
  python3 python3-dev pybind11-dev python3-numpy python3-pytest mypy  # the Python module, its tests and type check
  ffmpeg  # `vsgrasp run --video` (libx264) and ffprobe for its tests
  python3-jinja2 libjs-vega  # `vsgrasp report` (the page and its charts)
  python3-h5py  # `vsgrasp record` (demonstrations in HDF5)
  python3-torch python3-matplotlib  # examples/learning (behaviour cloning) and its test
  chromium chromium-driver python3-selenium  # the report's test in a headless browser
)
bash scripts/install_missing.sh "${packages[@]}"
[ "${1:-}" = --packages-only ] && exit 0

build_dir=${VSGRASP_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
