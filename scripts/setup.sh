#!/usr/bin/env bash
# Installs what is missing (Debian packages only) and builds Release.
# Idempotent: a second run installs nothing and rebuilds incrementally.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PPFC_BUILD_DIR:-$root/build}"

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev liburdfdom-dev liburdfdom-headers-dev
  libmujoco-dev libqhull-dev libosmesa6-dev libpng-dev
  libglfw3-dev xvfb
  libyaml-cpp-dev libcli11-dev libnanoflann-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev
  coinor-libipopt-dev libnlopt-cxx-dev
  libpolyclipping-dev  # app/toolpath: polygon offsets and clipping (Clipper)
  python3 python3-matplotlib python3-numpy
  # the Python module (python/, docs/python.md), its tests, examples and notebook
  pybind11-dev python3-dev python3-pytest python3-pandas jupyter-nbconvert python3-ipykernel
  clang libclang-rt-14-dev clang-format
  ffmpeg  # render --video and compare --video: the H.264 encoder (libx264), and ffprobe for the tests
  slurmctld slurmd slurm-client munge
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release ${PPFC_CMAKE_ARGS:-}
cmake --build "$build" -j "$(nproc)"
