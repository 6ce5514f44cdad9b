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
# BVH, kept for the next frames). MAPSim renders every camera in one `mapsim render --cameras` command;
# the ratio with both loaded leaves out its load and BVH build as `--stats` prints them, as Blender's
# does. Needs `apt-get install blender`.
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

# MAPSim: one command for every frame (`render --cameras`: one load and BVH build, then a render folder
# per camera), timed whole and by its --stats.
awk '{ print $1, $2, $3, $4, $5, $6 }' "$out/cameras.txt" > "$out/mapsim-cameras.txt"
start=$(date +%s.%N)
"$mapsim" render --scene "$out/city.glb" --cameras "$out/mapsim-cameras.txt" --fov "$(awk 'NR == 1 { print $7 }' "$out/cameras.txt")" \
  --width "$size" --height "$size" --threads "$threads" --out "$out/mapsim" --stats > "$out/mapsim.log"
end=$(date +%s.%N)
load=$(sed -n 's/^scene: .* loaded in \([0-9.]*\) s$/\1/p' "$out/mapsim.log")
build=$(sed -n 's/.* built in \([0-9.]*\) s, .*/\1/p' "$out/mapsim.log")
render=$(sed -n 's/.* in \([0-9.]*\) s = .*/\1/p' "$out/mapsim.log")
write=$(sed -n 's/^written in \([0-9.]*\) s;.*/\1/p' "$out/mapsim.log")
[ -n "$load" ] && [ -n "$build" ] && [ -n "$render" ] && [ -n "$write" ] ||
  { echo "blender_peer: no timings in $out/mapsim.log" >&2; exit 1; }
echo "$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }') $load $build $render $write" > "$out/mapsim.tsv"

awk -v version="$version" -v size="$size" -v threads="$threads" -v n="$frames" '
  FNR == 1 { file++ }
  file == 1 && $1 == "import" { import = $2 }
  file == 1 && $1 == "frame" && $2 > 0 { blender += $3; nb++ }
  file == 1 && $1 == "frame" && $2 == 0 { first = $3 }
  file == 2 { whole = $1; load = $2; build = $3; render = $4; write = $5 }
  END {
    loaded = (render + write) / n
    printf "peer: %s, Cycles on the CPU, 1 sample, no bounces, depth and object index; %d x %d, %d threads\n", version, size, size, threads
    printf "blender: glTF import %.1f s, first frame %.2f s, then %.3f s a frame = %.4f frames/s (%d frames)\n", import, first, blender / nb, nb / blender, nb
    printf "mapsim:  one command of %.3f s for %d frames: loading the GLB %.3f s, building the BVH %.3f s, then %.4f s a frame = %.2f frames/s (rendering %.4f s, writing %.4f s)\n", whole, n, load, build, loaded, 1 / loaded, render / n, write / n
    printf "ratio:   mapsim is %.0fx blender with both loaded (a frame rendered and written: Blender without its import and first frame, mapsim without its load and BVH build); %.0fx rendering alone; whole runs: mapsim %.1f s, blender %.1f s\n", blender / nb / loaded, blender / nb / (render / n), whole, import + first + blender
  }' "$out/blender.log" "$out/mapsim.tsv" | tee "$out/summary.txt"
