#!/usr/bin/env bash
# Installs MAPSim's build and test dependencies from Debian 12 packages (only what is missing).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git file
  libembree-dev libassimp-dev assimp-testmodels libopencv-dev libstb-dev libspng-dev libdeflate-dev libturbojpeg0-dev libeigen3-dev libosmesa6-dev
  libtorch-dev libtbb-dev libcli11-dev nlohmann-json3-dev libyaml-cpp-dev libfmt-dev libspdlog-dev
  libgtest-dev libgmock-dev libbenchmark-dev libopenmpi-dev openmpi-bin libopenblas0-openmp
  python3-numpy python3-torch python3-dev pybind11-dev python3-pil python3-pytest python3-pip python3-venv
  python3-setuptools clang-format
  chromium
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
