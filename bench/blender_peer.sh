#!/usr/bin/env bash
# MAPSim beside a peer: the city that `mapsim city` writes (a GLB), rendered from the same cameras at the
# same size and thread count by Blender Cycles from Debian (`blender -b`: 1 sample, no bounces, depth and
# object-index passes, written as multilayer EXR) and by `mapsim render` (every modality written), in
# one run; prints both frames/s and their ratio.
#
#   bench/blender_peer.sh [--out DIR] [--frames N] [--size S] [--threads T] [--grid NX,NY,SPACING]
#                         [--mapsim PATH] [--blender PATH]
#
# Defaults: --out blender-peer, 4 frames, 512 x 512, 2 threads, the city of the reference road graph
# (--grid: `mapsim city --grid`'s smaller one instead), build/apps/mapsim/mapsim, blender.
# Blender's frames/s leaves out its glTF import (printed on its own) and its first frame (kernels and the
# BVH, kept for the next frames). MAPSim runs one whole `mapsim render` command a frame (reading the GLB,
# building the BVH, rendering and writing); the ratio with both loaded leaves out its load and BVH
# build as `--stats` prints them, as Blender's does. Needs `apt-get install blender`.
set -euo pipefail

out=blender-peer frames=4 size=512 threads=2 grid=() mapsim=build/apps/mapsim/mapsim blender=blender
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --size) size=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --grid) grid=(--grid "$2"); shift 2 ;;
    --mapsim) mapsim=$2; shift 2 ;;
    --blender) blender=$2; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "blender_peer: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
for v in frames size threads; do
  [[ "${!v}" =~ ^[1-9][0-9]*$ ]] || { echo "blender_peer: --$v ${!v}: expected a positive integer" >&2; exit 2; }
done
[ "$frames" -ge 2 ] || { echo "blender_peer: --frames $frames: expected 2 or more (the first is Blender's warm-up)" >&2; exit 2; }
[ -x "$mapsim" ] || { echo "blender_peer: --mapsim $mapsim: not an executable (build first, see README)" >&2; exit 2; }
command -v "$blender" > /dev/null || { echo "blender_peer: no '$blender' (apt-get install blender)" >&2; exit 2; }
[ ! -e "$out" ] || [ -z "$(ls -A "$out")" ] || { echo "blender_peer: --out $out: not empty" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out/blender" "$out/mapsim"

"$mapsim" city "${grid[@]}" --out "$out/city.glb" --stats

# N cameras on a circle inside the city, 20 m above its highest point, each looking along the circle
# and down to the ground 60 m ahead, from the scene's bounds as `mapsim render --stats` prints them.
bounds=$("$mapsim" render --scene "$out/city.glb" --frame-from 1,-1,1 --width 8 --height 8 --out "$out/bounds" --stats |
         sed -n 's/^bounds: min (\(.*\)), max (\(.*\)) m.*/\1 \2/p' | tr -d ,)
[ -n "$bounds" ] || { echo "blender_peer: no bounds in mapsim render --stats" >&2; exit 1; }
awk -v n="$frames" -v b="$bounds" 'BEGIN {
  split(b, v, " "); cx = (v[1] + v[4]) / 2; cy = (v[2] + v[5]) / 2
  r = 0.35 * ((v[4] - v[1] < v[5] - v[2]) ? v[4] - v[1] : v[5] - v[2]) / 2
  for (k = 0; k < n; k++) {
    t = 2 * 3.14159265358979 * k / n; ex = cx + r * cos(t); ey = cy + r * sin(t)
    printf "%.3f %.3f %.3f %.3f %.3f 0 90\n", ex, ey, v[6] + 20, ex - 60 * sin(t), ey + 60 * cos(t)
  }
}' > "$out/cameras.txt"

# Blender: one process for every frame.
"$blender" -b --factory-startup -noaudio --python-exit-code 1 -P "$here/blender_peer.py" -- \
  "$(realpath "$out/city.glb")" "$(realpath "$out/cameras.txt")" "$(realpath "$out/blender")" "$size" "$threads" \
  > "$out/blender.log" 2>&1 || { tail -20 "$out/blender.log" >&2; echo "blender_peer: blender failed ($out/blender.log)" >&2; exit 1; }
version=$("$blender" --version 2>/dev/null | head -1)

# MAPSim: one whole command a frame.
k=0
: > "$out/mapsim.tsv"
while read -r ex ey ez lx ly lz fov; do
  start=$(date +%s.%N)
  "$mapsim" render --scene "$out/city.glb" --eye "$ex,$ey,$ez" --look-at "$lx,$ly,$lz" --fov "$fov" \
    --width "$size" --height "$size" --threads "$threads" --out "$out/mapsim/frame$k" --stats > "$out/mapsim/frame$k.log"
  end=$(date +%s.%N)
  log=$out/mapsim/frame$k.log
  load=$(sed -n 's/^scene: .* loaded in \([0-9.]*\) s$/\1/p' "$log")
  build=$(sed -n 's/.* built in \([0-9.]*\) s, .*/\1/p' "$log")
  render=$(sed -n 's/.* in \([0-9.]*\) s = .*/\1/p' "$log")
  echo "$k $(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }') $render $load $build" >> "$out/mapsim.tsv"
  k=$((k + 1))
done < "$out/cameras.txt"

awk -v version="$version" -v size="$size" -v threads="$threads" -v n="$frames" '
  FNR == 1 { file++ }
  file == 1 && $1 == "import" { import = $2 }
  file == 1 && $1 == "frame" && $2 > 0 { blender += $3; nb++ }
  file == 1 && $1 == "frame" && $2 == 0 { first = $3 }
  file == 2 { whole += $2; render += $3; loaded += $2 - $4 - $5; load += $4; build += $5; nm++ }
  END {
    printf "peer: %s, Cycles on the CPU, 1 sample, no bounces, depth and object index; %d x %d, %d threads\n", version, size, size, threads
    printf "blender: glTF import %.1f s, first frame %.2f s, then %.3f s a frame = %.4f frames/s (%d frames)\n", import, first, blender / nb, nb / blender, nb
    printf "mapsim:  %.3f s a frame for the whole command = %.2f frames/s: loading the GLB %.3f s, building the BVH %.3f s, then rendering %.4f s, writing and starting %.4f s (%d frames)\n", whole / nm, nm / whole, load / nm, build / nm, render / nm, (loaded - render) / nm, nm
    printf "ratio:   mapsim is %.0fx blender with both loaded (render and write: Blender without its import and first frame, mapsim without its load and BVH build); %.0fx for the whole command; %.0fx rendering alone\n", blender / nb / (loaded / nm), (nm / whole) / (nb / blender), blender / nb / (render / nm)
  }' "$out/blender.log" "$out/mapsim.tsv" | tee "$out/summary.txt"
