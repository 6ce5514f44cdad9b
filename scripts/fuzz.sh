#!/usr/bin/env bash
# Builds the libFuzzer targets in build-fuzz (docs/fuzzing.md) and runs each for SECONDS (default 600),
# one at a time and single-process: all six, or the TARGETs named (config road_graph off image frames labels).
# New inputs go to build-fuzz/fuzz-corpus/<name>, crashing inputs to build-fuzz/fuzz-findings/<name>/.
# Exits non-zero when any target found something.
set -euo pipefail
seconds=${1:-600}
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build-fuzz
targets=(config road_graph off image deflate frames labels)
if [[ $# -gt 1 ]]; then targets=("${@:2}"); fi

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DMAPSIM_FUZZ=ON -DMAPSIM_BUILD_BENCH=OFF -DMAPSIM_WITH_BENCHMARK=OFF >/dev/null
cmake --build "$build" --target "${targets[@]/%/_fuzz}"

failed=0
for name in "${targets[@]}"; do
  work=$build/fuzz-corpus/$name findings=$build/fuzz-findings/$name log=$build/fuzz-$name.log
  mkdir -p "$work" "$findings"
  status=0 started=$SECONDS stamp=$build/fuzz-$name.started
  touch "$stamp"
  "$build/tests/fuzz/${name}_fuzz" -max_total_time="$seconds" -print_final_stats=1 -timeout=60 \
    -rss_limit_mb=4096 -artifact_prefix="$findings/" "$work" "$root/tests/fuzz/corpus/$name" >"$log" 2>&1 || status=$?
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
  # This run's findings (earlier runs' stay for reproducing); slow units are reported, not counted.
  found=$(find "$findings" -type f -newer "$stamp" ! -name "slow-unit-*" | wc -l)
  echo "$name: $((SECONDS - started)) s, $execs executions, $found findings (exit $status; log $log)"
  if [[ $status -ne 0 || $found -ne 0 ]]; then failed=1; fi
done
exit $failed
