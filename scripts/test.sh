#!/usr/bin/env bash
# The tests, in two forms (docs/testing.md has their measured times):
#   scripts/test.sh         install what is missing, build in Release what the tests need (not
#                           the benchmarks), run every test: the developer's loop
#   scripts/test.sh --all   the same, then the benchmarks' build, the ASan + UBSan build and
#                           its tests, then 60 s of fuzzing the file loaders (scripts/fuzz.sh):
#                           what .ci/run runs
# Exits non-zero on the first failure. Each phase prints how long it took.
set -euo pipefail
cd "$(dirname "$0")/.."
all=0
case "${1:-}" in
  "") ;;
  --all) all=1 ;;
  -h | --help)
    sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'
    exit 0
    ;;
  *)
    echo "usage: scripts/test.sh [--all]  (see scripts/test.sh --help)" >&2
    exit 2
    ;;
esac
started=$SECONDS
phase_started=$SECONDS
phase() {  # prints the time of the phase that just ended and names the next
  [ -n "${phase_name:-}" ] && echo "test.sh: $phase_name took $((SECONDS - phase_started)) s"
  phase_name=$1
  phase_started=$SECONDS
  [ -n "$phase_name" ] && echo "test.sh: $phase_name"
  return 0
}

phase "install"
scripts/install-deps.sh
phase "Release build"
cmake --preset release >/dev/null
cmake --build --preset release
phase "Release tests"
ctest --preset release
if [ "$all" -eq 1 ]; then
  phase "benchmarks build (compiled, not run)"
  cmake --build --preset release --target auvsim_bench auvsim_convergence
  phase "ASan + UBSan build"
  cmake --preset asan >/dev/null
  cmake --build --preset asan
  phase "ASan + UBSan tests"
  ctest --preset asan
  phase "fuzzing (build and 60 s)"
  scripts/fuzz.sh 60
fi
phase ""
echo "test.sh: all passed in $((SECONDS - started)) s"
