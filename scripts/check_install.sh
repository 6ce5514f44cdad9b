#!/usr/bin/env bash
# What a user of the installed MAPSim gets (README, "Installing"): `cmake --install` into a temporary
# prefix, an outside project (tests/install/) built against find_package(MAPSim) and run, the installed
# mapsim's `generate --preset ci` and `bench --help`, and `cpack -G DEB` with its dependencies listed.
# Usage: scripts/check_install.sh [BUILD_DIR]  (default build; it must be built)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$root/tests/install" -B "$work/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/consumer" >/dev/null
"$work/consumer/consumer" | tee "$work/consumer.txt"
# Both backends see the same class and, to a decimetre, the same depth at the image centre.
[[ $(cut -d: -f2 "$work/consumer.txt" | sort -u | wc -l) -eq 1 ]] || { echo "check_install: backends disagree"; exit 1; }

"$work/prefix/bin/mapsim" --version
"$work/prefix/bin/mapsim" generate --preset ci --case mrms --quiet --out "$work/data" >/dev/null
echo "check_install: installed mapsim generated $(wc -l <"$work/data/frames.jsonl") frames"
if [[ -x "$work/prefix/bin/mapsim-bench" ]]; then
  "$work/prefix/bin/mapsim" bench --help | grep -q "Usage: mapsim bench"
  echo "check_install: installed mapsim bench runs mapsim-bench"
fi

(cd "$work" && cpack --config "$build/CPackConfig.cmake" -G DEB >/dev/null)
deb=$(ls "$work"/*.deb)
echo "check_install: $(basename "$deb"), $(du -h "$deb" | cut -f1), Depends: $(dpkg-deb -f "$deb" Depends)"
dpkg-deb -f "$deb" Depends | grep -q "libembree3" || { echo "check_install: the package names no libembree3"; exit 1; }
