#!/usr/bin/env bash
# The When2com paper's comparison on MAPSim's data (docs/reproduce.md): generates the four cases, runs
# every method on each, the query-size sweep (Q = 1..128, K = 16) and the key-size sweep on 3D shapes,
# and the H-Com ablation (when2com_no_hcom, in every table), then writes the report. Stop it at any
# time (Ctrl-C, kill) and run the same command again to continue.
#
#   scripts/reproduce.sh [--preset smoke|cpu|paper] [--out DIR] [--seeds K] [--variants paper,reference]
#                        [--cases LIST] [--methods LIST] [--jobs J] [--threads N] [--shard I/K] [--mapsim PATH]
#
# Every run is made for K seeds (default 3 at cpu, 1 at smoke and paper): the preset's own seed, then 1,
# 2, ..., K-1; the report shows each figure as the mean and standard deviation over the seeds. The
# reference variant (the released code's behaviour) is run for the methods where it differs. --cases
# and --methods (comma-separated) cut the grid down, for tests and partial reruns.
# The grid of runs (one per case and method, and the sweep points) is dealt to K shares longest first,
# each run to the share with the least work so far, the same deal in every share (docs/reproduce.md);
# the report makes one table of a case's runs. On its own the script runs
# J shares side by side (default: the cores / N), each training run on N threads (default 1): one
# run per core trains more images per second than one run on every core. Under `mpirun -np K` each
# rank takes its share (OMPI_COMM_WORLD_RANK/SIZE), and `--shard I/K` runs one share (a Slurm array
# task: --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT). Generation is sharded the same way.
# Share 0 waits for the others and writes the report; a final run without --shard does too. Torch's
# sums depend on the thread count, so the same N everywhere is what makes any split give the same figures.
set -euo pipefail

arguments=("$@")
preset=cpu
out=
shard=
jobs=
threads=1
seeds=
variants=paper,reference
only_cases=
only_methods=
mapsim=build/apps/mapsim/mapsim
while [ $# -gt 0 ]; do
  case "$1" in
    --preset) preset=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --shard) shard=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --variants) variants=$2; shift 2 ;;
    --cases) only_cases=$2; shift 2 ;;
    --methods) only_methods=$2; shift 2 ;;
    --mapsim) mapsim=$2; shift 2 ;;
    -h|--help) sed -n '2,23p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "reproduce: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
scored=()  # the flags naming the split that bench scores, where not the test split
case "$preset" in
  smoke) generate_preset=ci default_seeds=1 scored=(--test-split train) ;;  # ci data: train edges only
  cpu) generate_preset=cpu default_seeds=3 ;;
  paper) generate_preset=paper default_seeds=1 ;;
  *) echo "reproduce: --preset $preset: expected smoke, cpu or paper" >&2; exit 2 ;;
esac
seeds=${seeds:-$default_seeds}
[[ "$seeds" =~ ^[1-9][0-9]*$ ]] || { echo "reproduce: --seeds $seeds: expected a positive integer" >&2; exit 2; }
case "$variants" in
  paper|reference|paper,reference|reference,paper) ;;
  *) echo "reproduce: --variants $variants: expected paper, reference or paper,reference" >&2; exit 2 ;;
esac
out=${out:-reproduce-$preset}
[ -x "$mapsim" ] || { echo "reproduce: --mapsim $mapsim: not an executable (build first, see README)" >&2; exit 2; }
mapsim=$(realpath "$mapsim")

# Which share of the grid this process runs.
if [ -n "$shard" ]; then
  [[ "$shard" =~ ^([0-9]+)/([0-9]+)$ ]] && [ "${BASH_REMATCH[1]}" -lt "${BASH_REMATCH[2]}" ] ||
    { echo "reproduce: --shard $shard: expected I/K with 0 <= I < K" >&2; exit 2; }
  index=${BASH_REMATCH[1]} count=${BASH_REMATCH[2]}
elif [ -n "${OMPI_COMM_WORLD_SIZE:-}" ]; then
  index=$OMPI_COMM_WORLD_RANK count=$OMPI_COMM_WORLD_SIZE
  # The mapsim processes below are this rank's own, not members of the MPI job.
  for v in $(compgen -e | grep -E '^(OMPI_|PMIX_|OPAL_)' || true); do unset "$v"; done
else
  index=0 count=1
fi
[[ "$threads" =~ ^[1-9][0-9]*$ ]] || { echo "reproduce: --threads $threads: expected a positive integer" >&2; exit 2; }
cores=$(nproc)
jobs=${jobs:-$((cores / threads > 1 ? cores / threads : 1))}
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "reproduce: --jobs $jobs: expected a positive integer" >&2; exit 2; }

# On its own: J shares of this script side by side. One failing stops the others, which would
# otherwise wait for its runs.
if [ "$count" -eq 1 ] && [ -z "$shard" ] && [ "$jobs" -gt 1 ]; then
  pids=()
  # A share's mapsim would outlive the share: stop both.
  stop() { kill $(pgrep -P "$(IFS=,; echo "${pids[*]}")") "${pids[@]}" 2>/dev/null || true; wait; }
  trap 'stop; exit 130' INT TERM
  for ((i = 0; i < jobs; i++)); do
    "$0" "${arguments[@]}" --shard "$i/$jobs" &
    pids+=($!)
  done
  for ((left = jobs; left > 0; left--)); do
    wait -n || { status=$?; echo "reproduce: a share failed (exit $status); stopping the others" >&2; stop; exit "$status"; }
  done
  exit 0
fi
mkdir -p "$out/data" "$out/runs" "$out/configs"
timings="$out/timings.tsv"
log() { echo "reproduce [$index/$count] $(date +%H:%M:%S) $*"; }
timed() {  # NAME COMMAND...: runs it and appends its wall time to timings.tsv
  local name=$1 start=$SECONDS
  shift
  "$@"
  printf '%s\t%s\t%d\t%s\t%d threads\n' "$name" "$preset" $((SECONDS - start)) "$(hostname)" "$threads" >> "$timings"
}

# Whether LIST (comma-separated, empty = everything) names ITEM.
chosen() { [ -z "$1" ] || [[ ",$1," == *",$2,"* ]]; }

# 1. The four datasets (those of --cases), sharded like the grid; every share then waits until all
# are assembled.
cases=()
for c in srms mrms mrmps shapes; do chosen "$only_cases" "$c" && cases+=("$c"); done
[ "${#cases[@]}" -gt 0 ] || { echo "reproduce: --cases $only_cases: expected some of srms, mrms, mrmps, shapes" >&2; exit 2; }
for c in "${cases[@]}"; do
  if [ ! -f "$out/data/$c/frames.jsonl" ]; then
    log "generate $c"
    args=(generate --preset "$generate_preset" --case "$c" --out "$out/data/$c" --threads "$threads" --quiet)
    [ "$count" -eq 1 ] || args+=(--shard "$index/$count")
    timed "generate $c (share $index/$count)" "$mapsim" "${args[@]}"
  fi
done
for c in "${cases[@]}"; do
  until [ -f "$out/data/$c/frames.jsonl" ]; do log "waiting for the other shares to finish $out/data/$c"; sleep 10; done
done

# 2. The grid: name|weight|case|methods|config keys, one run per case and method, then the sweep points.
# A weight is the method's wall seconds in one seed of the cpu grid on one core (timings.tsv of
# docs/results/notes/2026-12-21-grid-48.md; the 3D shapes' at 4,500 steps, so their ratios to the
# others' are high): only their ratios matter, for the deal. A method without one (a new one) weighs its case's most.
declare -A seconds=(
  [srms]="allnorm=121 auxattend=135 catall=145 commnet=153 nocom=113 randcom=123 tarmac=142 vain=127 when2com=180 when2com_no_hcom=178 who2com=166"
  [mrms]="allnorm=154 auxattend=137 catall=171 commnet=165 nocom=101 randcom=115 tarmac=140 vain=162 when2com=218 when2com_no_hcom=210 who2com=190"
  [mrmps]="allnorm=126 auxattend=155 catall=157 commnet=126 nocom=131 randcom=131 tarmac=139 vain=144 when2com=172 when2com_no_hcom=159 who2com=186"
  [shapes]="allnorm=156 auxattend=184 catall=128 commnet=146 mvcnn=149 nocom=121 randcom=148 tarmac=130 vain=157 when2com=288 when2com_no_hcom=312 who2com=308"
)
resolved=$("$mapsim" bench --preset "$preset" --print-config)
# The preset's own seed first, so that --seeds 1 is the grid of one seed as before.
seed_list=("$(sed -n 's/^seed: //p' <<< "$resolved")")
for ((s = 1; s < seeds; s++)); do seed_list+=("$s"); done
# The methods whose reference variant differs from the paper's; a binary without --variant has none.
reference_methods() {  # CASE
  chosen "$variants" reference || return 0
  "$mapsim" bench --split "$1" --print-methods --variant reference 2>/dev/null ||
    log "$1: this mapsim has no bench --variant; no reference-variant runs" >&2
}
# add_runs CASE SEED LINES SUFFIX KEYS: a run per line of --print-methods, which is a method and then
# those that test its checkpoint (the released code's AuxAttend is its Who2com tested with soft
# attention: "who2com,auxattend"). Named after its first chosen method; without its trainer a method
# trains itself.
add_runs() {
  local line m methods
  for line in $3; do
    methods=
    for m in ${line//,/ }; do chosen "$only_methods" "$m" && methods+=${methods:+,}$m; done
    [ -n "$methods" ] || continue
    m=${methods%%,*}
    grid+=("$1-$m$4-s$2|${weight[$m]:-$most}|$1|$methods|seed: $2\n$5")
  done
}
grid=()
for c in "${cases[@]}"; do
  declare -A weight=()
  most=1
  for pair in ${seconds[$c]}; do
    weight[${pair%=*}]=${pair#*=}
    [ "${pair#*=}" -le "$most" ] || most=${pair#*=}
  done
  paper_methods=
  chosen "$variants" paper && paper_methods=$("$mapsim" bench --split "$c" --print-methods)
  reference=$(reference_methods "$c")
  for seed in "${seed_list[@]}"; do
    add_runs "$c" "$seed" "$paper_methods" "" ""
    add_runs "$c" "$seed" "$reference" -ref "variant: reference\n"
  done
  unset weight
done
# The sweeps on the 3D-shape case, as the paper's ("Query and key size"), coarse points first, so
# that a grid stopped part-way already has both ends of each curve. The query-size sweep at K = 16;
# the key-size sweep at Q = 32 (its K = 16 point is the other's). The point of the preset's own Q and
# K is the shapes table's When2com run (shapes-when2com-s<seed>), so it is not trained again (the
# report takes it from there). Paper variant only, When2com only.
# At the cpu preset the sweep points train a third of the table's steps at its batch (the table's 3D
# shapes train 3,000 steps of 8 frames, a sweep point 1,000), so that a seed of the whole grid stays
# near an hour on 2 cores (docs/results/notes/2026-12-21-hour-levers.md); the preset's point is then a
# sweep run of its own.
preset_point=q$(sed -n 's/^query_size: //p' <<< "$resolved")-k$(sed -n 's/^key_size: //p' <<< "$resolved")
sweep_keys=
sweep_weight=288  # the shapes table's When2com's: the same steps
if [ "$preset" = cpu ]; then
  sweep_weight=96  # a third of the table's steps
  shapes_steps=$(awk '/^  shapes:/ { in_shapes = 1; next } /^  [a-z]/ { in_shapes = 0 }
    in_shapes && $1 == "iterations:" { print $2 }' <<< "$resolved")
  sweep_keys="cases:\n  shapes:\n    iterations: $((shapes_steps / 3))\n"
  preset_point=
fi
sweep=(q1-k16 q128-k16 q32-k16 q32-k1024 q8-k16 q32-k64 q2-k16 q32-k256 q64-k16 q4-k16 q16-k16)
if chosen "$only_cases" shapes && chosen "$only_methods" when2com && chosen "$variants" paper; then
  for seed in "${seed_list[@]}"; do
    for point in "${sweep[@]}"; do
      [ "$point" != "$preset_point" ] || continue
      [[ "$point" =~ ^q([0-9]+)-k([0-9]+)$ ]]
      grid+=("shapes-$point-s$seed|$sweep_weight|shapes|when2com|seed: $seed\nquery_size: ${BASH_REMATCH[1]}\nkey_size: ${BASH_REMATCH[2]}\n$sweep_keys")
    done
  done
fi

# Longest first, each to the least loaded share (the lowest index on a tie); equal weights keep the
# grid's order. Runs already done are dealt too, so a rerun with the same K deals the same way.
load=()
for ((s = 0; s < count; s++)); do load[s]=0; done
mine=()
while read -r weight i; do
  least=0
  for ((s = 1; s < count; s++)); do [ "${load[s]}" -lt "${load[least]}" ] && least=$s; done
  load[least]=$((load[least] + weight))
  [ "$least" -ne "$index" ] || mine+=("$i")
done < <(for i in "${!grid[@]}"; do IFS='|' read -r _ weight _ <<< "${grid[$i]}"; echo "$weight $i"; done |
         sort -s -k1,1nr)

for i in "${mine[@]}"; do
  IFS='|' read -r name _ case methods keys <<< "${grid[$i]}"
  [ -f "$out/runs/$name/results.json" ] && continue
  args=(bench --data "$out/data/$case" --split "$case" --methods "$methods" --preset "$preset" --out "$out/runs/$name"
        --threads "$threads" --resume --quiet "${scored[@]}")
  printf "$keys" > "$out/configs/$name.yaml"
  args+=(--config "$out/configs/$name.yaml")
  log "bench $name ($methods)"
  timed "bench $name" "$mapsim" "${args[@]}"
done

# 3. The report, once every run of the grid has its results.
[ "$index" -eq 0 ] || { log "share done"; exit 0; }
runs=()
for entry in "${grid[@]}"; do
  name=${entry%%|*}
  until [ -f "$out/runs/$name/results.json" ]; do log "waiting for the other shares: $name"; sleep 30; done
  runs+=("$out/runs/$name")
done
log "report"
timed "report" "$mapsim" report "${runs[@]}" --out "$out/report"
log "done: $out/report/index.html"
