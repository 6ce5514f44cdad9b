#!/usr/bin/env bash
# The Python package as the README installs it: into a fresh venv (BUILD/python-venv) that sees Debian's
# numpy, Pillow, torch and pytest, offline, with the native part from BUILD; then its pytest suite.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=$(realpath "${1:-build}")
venv="$build_dir/python-venv"
rm -rf "$venv"
/usr/bin/python3 -m venv --system-site-packages "$venv"
MAPSIM_BUILD_DIR="$build_dir" "$venv/bin/pip" install --quiet --no-build-isolation --root-user-action=ignore ./python
# Run from the build folder, so that the installed package is the one imported, not python/mapsim.
tests=$PWD/python/tests
cd "$build_dir"
MAPSIM_BINARY="$build_dir/apps/mapsim/mapsim" "$venv/bin/python" -m pytest -q -p no:cacheprovider "$tests"
