#!/usr/bin/env bash
# Regenerates the golden smoke renders in tests/golden/ after an intended change of the images.
# Review the new images before committing them.
set -euo pipefail
cd "$(dirname "$0")/.."
mapsim=${MAPSIM_BUILD_DIR:-build}/apps/mapsim/mapsim
for backend in embree osmesa; do
  out=tests/golden/${backend}_city_96x72
  rm -rf "$out"
  "$mapsim" render --backend "$backend" --width 96 --height 72 --eye -150,-170,90 --look-at 0,0,0 \
    --supersampling 2 --out "$out"
done
