#!/usr/bin/env bash
# Start-up of every mapsim command: wall time and peak resident memory of `mapsim CMD --help` (and of
# `mapsim --version`), median of RUNS runs each (default 5), as a Markdown table (README, "Start-up").
# Usage: scripts/startup.sh [MAPSIM [RUNS]]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mapsim=${1:-$root/build/apps/mapsim/mapsim}
runs=${2:-5}

# median of the numbers on stdin
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

measure() {
  local times=() rss=()
  for ((i = 0; i < runs; i++)); do
    local start end
    start=$(date +%s%N)
    /usr/bin/time -f "%M" -o "$rss_file" "$mapsim" "$@" >/dev/null 2>&1 || true  # a failing command still shows its start-up
    end=$(date +%s%N)
    times+=("$(((end - start) / 1000000))") rss+=("$(tail -1 "$rss_file")")
  done
  printf '| `mapsim %s` | %s ms | %s MB |\n' "$*" \
    "$(printf '%s\n' "${times[@]}" | median)" \
    "$(printf '%s\n' "${rss[@]}" | median | awk '{ printf "%.1f", $1 / 1024 }')"
}

rss_file=$(mktemp)
trap 'rm -f "$rss_file"' EXIT
echo "| command | wall (median of $runs) | peak resident |"
echo "|---|---|---|"
measure --version
for command in render compare city shapes generate preview stats report bench; do measure "$command" --help; done
