#!/usr/bin/env bash
# MAPSim's main job on the built-in defaults: installs what is missing, builds, renders the default
# city with the Embree ray caster and the OSMesa reference and compares them, then generates a small
# dataset (the ci preset) and writes a contact sheet of its first frame.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install_deps.sh
# Only what the demo runs (mapsim, and mapsim-bench beside it); test.sh builds the tests.
MAPSIM_BUILD_TARGETS=mapsim ./scripts/build.sh
build_dir=${MAPSIM_BUILD_DIR:-build}
mapsim="$build_dir/apps/mapsim/mapsim"
out=${MAPSIM_DEMO_OUT:-out/demo}
rm -rf "$out"
view=(--scene scenes/examples/reference_city.yaml --eye -20,-90,45 --look-at 8,-37,0 --width 512 --height 512)
"$mapsim" render "${view[@]}" --supersampling 2 --out "$out/embree" --stats
"$mapsim" render "${view[@]}" --backend osmesa --out "$out/osmesa" --stats
# compare holds the unlit reference to labels and depth only; depth within 5 cm at 512 x 512.
"$mapsim" compare "$out/embree" "$out/osmesa" --max-depth-error 0.05
"$mapsim" generate --preset ci --out "$out/dataset" --stats
"$mapsim" stats "$out/dataset"
"$mapsim" preview "$out/dataset" --frame 0 --out "$out/dataset_frame0.png"
# A smoke benchmark of every method on that dataset; prints the results table (docs/benchmark.md). The
# ci dataset flies train edges only, so the figures are of the train split (--test-split train).
dataset_case=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["case"])' "$out/dataset/meta.json")
"$mapsim" bench --data "$out/dataset" --split "$dataset_case" --methods all --preset smoke --test-split train --out "$out/bench" --quiet
echo
echo "demo: renders in $out/embree (ray-cast) and $out/osmesa (rasterized reference):"
echo "      rgb.png, depth.npy, labels.png, labels_color.png, instances.png, camera.json"
echo "demo: a small dataset in $out/dataset (AirSim-MAP layout in airsim-*-data/), its first frame"
echo "      in $out/dataset_frame0.png"
echo "demo: a smoke benchmark of every method in $out/bench (results.md, results.json)"
