#!/usr/bin/env bash
# Installs what is missing, builds MAPSim and runs every test with ctest, then the fast part sanitized.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install_deps.sh
# The C++ sources in .clang-format's style, checked first so that a difference fails in seconds.
git ls-files -z '*.cpp' '*.hpp' | xargs -0 clang-format --dry-run -Werror
./scripts/build.sh
build_dir=${MAPSIM_BUILD_DIR:-build}
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" --timeout 900
# Installed as a user installs it: an outside project against find_package(MAPSim), and the .deb.
./scripts/check_install.sh "$build_dir"
# `import mapsim`: the Python package installed as the README says, and its pytest suite.
./scripts/check_python.sh "$build_dir"

# The fast part again under AddressSanitizer and UndefinedBehaviorSanitizer (findings are fatal): the
# library suites that do not run the mapsim binary, at -O1 (ASan's advice; half the compile time of -O3),
# and one smoke generation by the Torch-free mapsim. The whole suite sanitized: docs/reliability.md.
sanitized_dir=${MAPSIM_SANITIZED_BUILD_DIR:-build-sanitized}
cmake -S . -B "$sanitized_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
  -DMAPSIM_SANITIZE=address,undefined -DMAPSIM_WITH_BENCHMARK=OFF -DMAPSIM_BUILD_BENCH=OFF
cmake --build "$sanitized_dir" -j "$(nproc)" --target mapsim_common_tests mapsim_renderer_tests mapsim_scenes_tests mapsim
ctest --test-dir "$sanitized_dir" -L '^(common|renderer|scenes)$' --output-on-failure -j "$(nproc)" --timeout 900
rm -rf "$sanitized_dir/smoke-generate"
"$sanitized_dir/apps/mapsim/mapsim" generate --preset ci --case mrms --quiet --out "$sanitized_dir/smoke-generate"
