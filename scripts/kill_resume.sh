#!/usr/bin/env bash
# SIGKILL at random moments: N times, start a run, kill -9 it after a random delay, run the same command
# again to completion, and compare with an uninterrupted run: a generated dataset byte for byte, a
# benchmark run by its metrics (results.json without the timings).
# Usage: scripts/kill_resume.sh [TRIALS=20] [SEED=1] [MAPSIM=build/apps/mapsim/mapsim] [generate|bench ARGS...]
# (default: generate --preset ci --case mrms). bench ARGS need --data, --split, --methods, --preset; the
# rerun adds --resume. Prints one line per trial and exits non-zero on any mismatch.
set -euo pipefail
trials=${1:-20}
seed=${2:-1}
mapsim=${3:-build/apps/mapsim/mapsim}
shift $(( $# < 3 ? $# : 3 ))
command=${1:-generate}
[ $# -eq 0 ] || shift
args=("$@")
[ ${#args[@]} -gt 0 ] || [ "$command" != generate ] || args=(--preset ci --case mrms)
case "$command" in
  generate) again=() ;;
  bench) again=(--resume) ;;
  *) echo "kill_resume: '$command' is not generate or bench" >&2; exit 2 ;;
esac
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
RANDOM=$seed

same() {  # same WHOLE TRIAL
  if [ "$command" = generate ]; then
    diff -r "$1" "$2" > /dev/null
  else
    /usr/bin/python3 - "$1/results.json" "$2/results.json" << 'PY'
import json, sys
def metrics(path):
    methods = json.load(open(path))["methods"]
    for m in methods.values():
        for timing in ("train_images_per_s", "train_seconds"):
            m.pop(timing, None)
    return methods
sys.exit(0 if metrics(sys.argv[1]) == metrics(sys.argv[2]) else 1)
PY
  fi
}

progress() {  # what of TRIAL is on disk: frames, or checkpoints and finished methods
  if [ "$command" = generate ]; then
    echo "$( (ls "$1/.mapsim/units" 2> /dev/null || true) | wc -l) frames"
  else
    echo "$( (ls "$1"/*/last.pt 2> /dev/null || true) | wc -l) checkpoints, $( (ls "$1"/*/result.json 2> /dev/null || true) | wc -l) methods done"
  fi
}

# Kills land between the end of process start-up (loading the libraries) and the end of the run.
start=$(date +%s.%N)
"$mapsim" --version > /dev/null
startup_s=$(echo "$(date +%s.%N) - $start" | bc)
start=$(date +%s.%N)
"$mapsim" "$command" "${args[@]}" --quiet --out "$work/whole" > /dev/null
whole_s=$(echo "$(date +%s.%N) - $start" | bc)
echo "kill_resume: $command, start-up ${startup_s} s, uninterrupted run ${whole_s} s; killing at random in between"
failures=0
for ((i = 1; i <= trials; ++i)); do
  out="$work/trial$i"
  delay=$(echo "scale=3; $startup_s + $RANDOM / 32767 * ($whole_s - $startup_s)" | bc)
  "$mapsim" "$command" "${args[@]}" --quiet --out "$out" > /dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  kill -9 "$pid" 2> /dev/null && state=killed || state="finished first"
  wait "$pid" 2> /dev/null || true
  on_disk=$(progress "$out")
  temporaries=$( (find "$out" -name '*.tmp' 2> /dev/null || true) | wc -l)
  "$mapsim" "$command" "${args[@]}" "${again[@]}" --quiet --out "$out" > /dev/null
  if same "$work/whole" "$out"; then verdict=identical; else verdict=DIFFERENT; failures=$((failures + 1)); fi
  echo "trial $i: after ${delay} s ${state} (${on_disk} on disk, ${temporaries} temporaries); resumed: ${verdict}"
  rm -rf "$out"
done
echo "kill_resume: $((trials - failures)) of $trials resumed runs identical"
[ "$failures" -eq 0 ]
