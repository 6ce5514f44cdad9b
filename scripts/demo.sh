#!/usr/bin/env bash
# MAPSim's main job on the built-in default: installs what is missing, builds, renders the default
# scene with the Embree ray caster and the OSMesa reference, and compares the two.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install_deps.sh
./scripts/build.sh
build_dir=${MAPSIM_BUILD_DIR:-build}
mapsim="$build_dir/apps/mapsim/mapsim"
out=${MAPSIM_DEMO_OUT:-out/demo}
rm -rf "$out"
"$mapsim" render --eye -150,-170,90 --look-at 0,0,0 --width 512 --height 512 --supersampling 2 \
  --out "$out/embree" --stats
"$mapsim" render --backend osmesa --eye -150,-170,90 --look-at 0,0,0 --width 512 --height 512 \
  --out "$out/osmesa" --stats
# The reference RGB is flat (unlit), so only labels and depth are held to tolerances here.
"$mapsim" compare "$out/embree" "$out/osmesa" --min-psnr 0 --min-label-agreement 0.99 --max-depth-error 0.05
echo
echo "demo: images are in $out/embree (ray-cast) and $out/osmesa (rasterized reference):"
echo "      rgb.png, depth.npy, labels.png, labels_color.png, instances.png, camera.json"
