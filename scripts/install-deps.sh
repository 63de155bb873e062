#!/usr/bin/env bash
# Installs the Debian 12 packages stenomap needs to build, test and run.
# Silent when everything is already there; otherwise installs only what is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache git pkg-config
  libinsighttoolkit5-dev libeigen3-dev  # libgdcm-tools: GDCM's CMake targets reference its tools
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev
  nlohmann-json3-dev libfmt-dev libyaml-cpp-dev libcli11-dev libtbb-dev catch2
  libegl-dev libopengl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libepoxy-dev
  libglfw3-dev libimgui-dev xvfb  # `stenomap view` (GLFW window, Dear ImGui) and its tests under Xvfb
  zlib1g-dev libgdcm-tools
  libboost-dev  # Boost.Math (Student-t quantiles of the Welch test, methods/texture)
  python3 python3-numpy python3-scipy python3-skimage python3-pandas python3-matplotlib
  pybind11-dev python3-pybind11 python3-dev python3-pytest  # `import stenomap` (python/) and its tests
  slurm-wlm munge
)
# `make fuzz`: clang with libFuzzer (scripts/install-deps.sh fuzz).
if [ "${1:-}" = fuzz ]; then packages+=(clang-14 libclang-rt-14-dev); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -ne 0 ]; then
  echo "stenomap: error: missing packages: ${missing[*]}: run 'make' as root or install them with apt-get" >&2
  exit 1
fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
