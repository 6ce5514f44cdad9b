#!/usr/bin/env bash
# Configures and builds MAPSim in Release into ${MAPSIM_BUILD_DIR:-build}. Extra arguments go to cmake;
# MAPSIM_BUILD_TARGETS (default: all) names the targets to build, as demo.sh builds only mapsim.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${MAPSIM_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
read -r -a targets <<<"${MAPSIM_BUILD_TARGETS:-all}"
cmake --build "$build_dir" -j "$(nproc)" --target "${targets[@]}"
