#!/usr/bin/env bash
# The speed targets of docs/performance.md, measured and printed as its table.
#   scripts/bench.sh [--compare OLD_BUILD_DIR] [--quick] [--instructions]
# Uses the Release build in build/release (configured by scripts/test.sh or `cmake --preset
# release`; the benchmarks and the command are built here). With --compare, every figure is measured for the old build
# too, the two in alternation (timings on a shared VM drift; alternating keeps the comparison
# fair). --quick takes fewer repetitions. --instructions adds two rows counted by callgrind
# (valgrind), which unlike timings do not move with the machine's load or the code's layout.
#   1. one 200 s Case 4 run, BISMC, metrics only: BM_Case4MetricsOnly, median of repetitions
#   2. `auvsim run data/scenarios/case2.toml --out DIR`, whole process: median of N runs
#   3. `auvsim reproduce --no-plots --no-turn` (24 runs and their files): median of N runs
#   4. 10 000 Case 4 runs on 2 threads: BM_Case4Batch/2 (100 runs per iteration) × 100
#   4b. the same with the plants stepped in lockstep: BM_Case4Lockstep/2 × 100; new build only
#   5. a campaign of 10 000 Case 4 runs (one arm, BISMC, a seed per sample) on 2 threads, store
#      included: `auvsim campaign run` wall time, once (--quick: 1000 runs, × 10), in lockstep
#      blocks and, in the "before" column, --one-at-a-time (each twice, alternating, the better
#      kept), and the ratio of the two; new build only
#   6. the Python bindings against the C++ call (bench/python_bench.py), where built
#   7. a path-following run per tick against the same run on schedule guidance: BM_PathLineRun
set -euo pipefail
cd "$(dirname "$0")/.."
new=build/release
old=""
repetitions=5
process_runs=21
reproduce_runs=5
instructions=0
while [ $# -gt 0 ]; do
  case $1 in
    --compare) old=$2; shift 2 ;;
    --quick) repetitions=3; process_runs=7; reproduce_runs=3; shift ;;
    --instructions) instructions=1; shift ;;
    *) echo "usage: scripts/bench.sh [--compare OLD_BUILD_DIR] [--quick] [--instructions]" >&2; exit 2 ;;
  esac
done
# The benchmarks are not part of the default build (scripts/test.sh does not need them).
cmake --build --preset release --target auvsim_cli auvsim_bench auvsim_convergence >/dev/null
for build in $new $old; do
  for binary in "$build/auvsim" "$build/bench/auvsim_bench"; do
    [ -x "$binary" ] || { echo "bench.sh: $binary is missing (build Release first)" >&2; exit 1; }
  done
done
python=/usr/bin/python3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Median of a Google Benchmark's repetitions [ms], real time.
benchmark_ms() {  # build filter
  "$1/bench/auvsim_bench" --benchmark_filter="$2" --benchmark_repetitions="$repetitions" \
    --benchmark_min_time=0.2 --benchmark_format=json 2>/dev/null |
    $python -c '
import json, statistics, sys
runs = [b for b in json.load(sys.stdin)["benchmarks"] if b.get("run_type") == "iteration"]
scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}
median = statistics.median(b["real_time"] * scale[b["time_unit"]] for b in runs)
print(f"{median:.3f}")'
}

# Median wall time of a whole command [ms] over N runs.
process_ms() {  # N command...
  local n=$1
  shift
  local times=()
  for _ in $(seq "$n"); do
    local start end
    start=$(date +%s%N)
    "$@" >/dev/null 2>&1
    end=$(date +%s%N)
    times+=($(((end - start) / 1000)))
  done
  printf '%s\n' "${times[@]}" | $python -c '
import statistics, sys
print(f"{statistics.median(int(x) for x in sys.stdin) / 1000:.1f}")'
}

measure() {  # build → four figures on one line
  local build=$1
  local t1 t2 t3 t4
  t1=$(benchmark_ms "$build" '^BM_Case4MetricsOnly$')
  t2=$(process_ms "$process_runs" "$build/auvsim" run data/scenarios/case2.toml --out "$work/run")
  t3=$(process_ms "$reproduce_runs" "$build/auvsim" reproduce --out "$work/reproduce" \
    --no-plots --no-turn --report "")
  t4=$(benchmark_ms "$build" '^BM_Case4Batch/2/')
  echo "$t1 $t2 $t3 $(${python} -c "print(f'{$t4 * 100 / 1000:.2f}')")"
}

declare -a now before
if [ -n "$old" ]; then
  read -r -a before <<<"$(measure "$old")"
  read -r -a now <<<"$(measure "$new")"
  read -r -a before2 <<<"$(measure "$old")"
  read -r -a now2 <<<"$(measure "$new")"
  # The better of two alternating rounds of each: the figure least disturbed by the machine.
  for i in 0 1 2 3; do
    before[$i]=$($python -c "print(min(${before[$i]}, ${before2[$i]}))")
    now[$i]=$($python -c "print(min(${now[$i]}, ${now2[$i]}))")
  done
else
  read -r -a now <<<"$(measure "$new")"
fi

row() {  # name goal unit index
  local b="—"
  [ -n "$old" ] && b="${before[$4]} $3"
  printf '| %s | %s | %s | %s %s |\n' "$1" "$2" "$b" "${now[$4]}" "$3"
}
echo "$(uname -m), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $(nproc) cores"
echo
echo "| target | goal | before | now |"
echo "|---|---|---|---|"
row "one 200 s Case 4 run, BISMC, metrics only (BM_Case4MetricsOnly)" "< 1 ms" ms 0
row "\`auvsim run case2.toml\`, whole process, 20 001-row CSV" "< 20 ms" ms 1
row "\`auvsim reproduce --no-plots --no-turn\`, 24 runs and files" "< 150 ms" ms 2
row "10 000 Case 4 runs on 2 threads (BM_Case4Batch/2 × 100)" "< 5 s" s 3

# The same runs with their plants in lockstep lanes (sim/lockstep.hpp); this build only.
lockstep_ms=$(benchmark_ms "$new" '^BM_Case4Lockstep/2/')
printf '| %s | %s | %s | %s s |\n' "the same in lockstep, 8 plants per block (BM_Case4Lockstep/2 × 100)" "< 5 s" "—" \
  "$($python -c "print(f'{$lockstep_ms * 100 / 1000:.2f}')")"

# Path following (docs/guidance.md): the shipped Sprite 200 line, metrics only, under each path
# law against the same run on schedule guidance; the cost per tick, this build only.
schedule_path_ms=$(benchmark_ms "$new" '^BM_PathLineRun/schedule$')
for law in los ilos alos; do
  law_ms=$(benchmark_ms "$new" "^BM_PathLineRun/$law\$")
  printf '| %s | %s | %s | %s |\n' "a path run per tick, $law, against schedule guidance (BM_PathLineRun)" "≤ +15 %" \
    "$schedule_path_ms ms on schedules" \
    "$law_ms ms, $($python -c "print(f'{($law_ms / $schedule_path_ms - 1) * 100:+.1f} %')")"
done

# The campaign throughput (issue: robustness campaigns), through the command and its store.
campaign_samples=10000
[ "$repetitions" = 3 ] && campaign_samples=1000
sed -e "s/^samples = .*/samples = $campaign_samples/" \
  -e "s|^scenario = .*|scenario = \"$PWD/data/scenarios/case4.toml\"|" \
  -e '/^\[\[arms\]\]/,$d' data/campaigns/case4-seeds.toml > "$work/campaign.toml"
printf '[[arms]]\nname = "bismc"\ncontroller = "bismc"\n[[vary]]\nparameter = "seed"\ndistribution = "sequence"\nstart = 1\n' >> "$work/campaign.toml"
campaign_s() {  # extra flags → seconds for 10 000 runs
  rm -f "$work/campaign.sqlite"*
  local start end
  start=$(date +%s%N)
  "$new/auvsim" campaign run "$work/campaign.toml" --store "$work/campaign.sqlite" --threads 2 \
    --quiet "$@"
  end=$(date +%s%N)
  $python -c "print(f'{($end - $start) / 1e9 * 10000 / $campaign_samples:.1f}')"
}
# Alternating, twice; the better of each (the figure least disturbed by the machine).
lockstep_campaign_s=$(campaign_s)
alone_campaign_s=$(campaign_s --one-at-a-time)
lockstep_campaign_s=$($python -c "print(min($lockstep_campaign_s, $(campaign_s)))")
alone_campaign_s=$($python -c "print(min($alone_campaign_s, $(campaign_s --one-at-a-time)))")
printf '| %s | %s | %s | %s s |\n' "campaign of 10 000 Case 4 runs, 2 threads, store included (measured on $campaign_samples)" "≤ 6 s" "$alone_campaign_s s one at a time" "$lockstep_campaign_s"
printf '| %s | %s | %s | %s |\n' "campaign throughput, lockstep blocks against \`--one-at-a-time\` (the same runs)" "≥ 5×" "1×" \
  "$($python -c "print(f'{$alone_campaign_s / $lockstep_campaign_s:.2f}×')") (lane body: ${AUVSIM_LANE_BODY:-widest})"

# The Python bindings (docs/python.md): the Python call against the C++ call in one process.
if [ -f "$new/python/auvsim/__init__.py" ]; then
  echo
  echo "Python bindings (bench/python_bench.py; goal: within 10 % of the C++ call):"
  echo
  echo "| what | C++ simulate() | from Python | difference |"
  echo "|---|---|---|---|"
  PYTHONPATH="$new/python" $python bench/python_bench.py --markdown \
    --repetitions $((repetitions * 3))
fi

if [ "$instructions" = 1 ]; then
  run_instructions() {  # build → instructions of a whole `auvsim run case2.toml`, millions
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "$1/auvsim" run \
      data/scenarios/case2.toml --out "$work/callgrind" 2>&1 |
      sed -n 's/.*Collected : //p' | $python -c 'import sys; print(f"{int(sys.stdin.read()) / 1e6:.1f}")'
  }
  case4_instructions() {  # build → instructions of one Case 4 run, millions
    scripts/count-instructions.sh "$1/bench/auvsim_bench" '^BM_Case4MetricsOnly$' |
      sed 's/.*: \([0-9]*\) instructions.*/\1/' | $python -c 'import sys; print(f"{int(sys.stdin.read()) / 1e6:.1f}")'
  }
  b1="—"
  b2="—"
  if [ -n "$old" ]; then
    b1="$(case4_instructions "$old") M"
    b2="$(run_instructions "$old") M"
  fi
  printf '| %s | %s | %s | %s |\n' "instructions of one Case 4 run (callgrind)" "—" "$b1" \
    "$(case4_instructions "$new") M"
  printf '| %s | %s | %s | %s |\n' "instructions of a whole \`auvsim run case2.toml\`" "—" "$b2" \
    "$(run_instructions "$new") M"
fi
