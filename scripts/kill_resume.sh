#!/usr/bin/env bash
# SIGKILL at random moments: N times, start a generation, kill -9 it after a random delay, run the same
# command again to completion, and compare the dataset byte for byte with an uninterrupted one.
# Usage: scripts/kill_resume.sh [TRIALS=20] [SEED=1] [MAPSIM=build/apps/mapsim/mapsim] [ARGS...]
# (default ARGS: --preset ci --case mrms). Prints one line per trial and exits non-zero on any mismatch.
set -euo pipefail
trials=${1:-20}
seed=${2:-1}
mapsim=${3:-build/apps/mapsim/mapsim}
shift $(( $# < 3 ? $# : 3 ))
args=("$@")
[ ${#args[@]} -gt 0 ] || args=(--preset ci --case mrms)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
RANDOM=$seed

# Kills land between the end of process start-up (loading the libraries) and the end of the run.
start=$(date +%s.%N)
"$mapsim" --version > /dev/null
startup_s=$(echo "$(date +%s.%N) - $start" | bc)
start=$(date +%s.%N)
"$mapsim" generate "${args[@]}" --quiet --out "$work/whole" > /dev/null
whole_s=$(echo "$(date +%s.%N) - $start" | bc)
echo "kill_resume: start-up ${startup_s} s, uninterrupted run ${whole_s} s; killing at random in between"
failures=0
for ((i = 1; i <= trials; ++i)); do
  out="$work/trial$i"
  delay=$(echo "scale=3; $startup_s + $RANDOM / 32767 * ($whole_s - $startup_s)" | bc)
  "$mapsim" generate "${args[@]}" --quiet --out "$out" > /dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  kill -9 "$pid" 2> /dev/null && state=killed || state="finished first"
  wait "$pid" 2> /dev/null || true
  units=$( (ls "$out/.mapsim/units" 2> /dev/null || true) | wc -l)
  temporaries=$( (find "$out" -name '.*.tmp' 2> /dev/null || true) | wc -l)
  "$mapsim" generate "${args[@]}" --quiet --out "$out" > /dev/null
  if diff -r "$work/whole" "$out" > /dev/null; then verdict=identical; else verdict=DIFFERENT; failures=$((failures + 1)); fi
  echo "trial $i: after ${delay} s ${state} (${units} frames on disk, ${temporaries} temporaries); resumed: ${verdict}"
  rm -rf "$out"
done
echo "kill_resume: $((trials - failures)) of $trials resumed datasets identical"
[ "$failures" -eq 0 ]
