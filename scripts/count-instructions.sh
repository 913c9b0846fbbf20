#!/usr/bin/env bash
# Instructions per run of a benchmark, counted by callgrind (deterministic, unlike timings on a
# shared VM). Runs the benchmark once and three times and prints the difference / 2, so start-up
# is not counted. Needs valgrind (apt-get install valgrind).
# Usage: scripts/count-instructions.sh BENCH_BINARY FILTER   e.g. ... Case1Run/bismc
set -euo pipefail
bench=$1
filter=$2
count() {
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bench" --benchmark_filter="$filter" \
    --benchmark_min_time=0.01 --benchmark_repetitions="$1" 2>&1 | sed -n 's/.*Collected : //p'
}
one=$(count 1)
three=$(count 3)
echo "$filter: $(((three - one) / 2)) instructions per run ($bench)"
