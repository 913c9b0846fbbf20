#!/usr/bin/env bash
# Fuzzes the vehicle, scenario and profile loaders and `validate`'s kind detection for SECONDS
# (default 60) under ASan + UBSan: builds the harness in the asan preset's tree (Clang, the
# library with libFuzzer's coverage; `cmake --build --preset fuzz` builds the harness alone, and
# an ASan build already made by scripts/test.sh --all is reused), then runs libFuzzer seeded
# from data/ and fuzz/regressions/. Exits non-zero on any finding and leaves the input that
# caused it in build/fuzz/findings/ (rerun it: build/asan/fuzz/auvsim_fuzz_loaders FILE).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -eq 0 ]; then
  echo "usage: scripts/fuzz.sh [SECONDS]  (a whole number > 0; default 60)" >&2
  exit 2
fi
scripts/install-deps.sh
cmake --preset asan >/dev/null
cmake --build --preset fuzz
corpus=build/fuzz/corpus  # what the fuzzer found, kept between runs (the seeds stay read-only)
findings=build/fuzz/findings
mkdir -p "$corpus" "$findings"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
echo "fuzzing the file loaders for $seconds s"
build/asan/fuzz/auvsim_fuzz_loaders -max_total_time="$seconds" -timeout=10 -print_final_stats=1 \
  -artifact_prefix="$findings/" "$corpus" fuzz/regressions data/vehicles data/scenarios \
  data/profiles data/campaigns data/tuning
