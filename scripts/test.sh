#!/usr/bin/env bash
# Every test: install, build Release and the ASan+UBSan preset, run CTest on both, then fuzz the
# file loaders for 60 s (scripts/fuzz.sh). Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
ctest --preset release
cmake --preset asan >/dev/null
cmake --build --preset asan
ctest --preset asan
scripts/fuzz.sh 60
