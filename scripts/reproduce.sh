#!/usr/bin/env bash
# The main job: install, build in Release, reproduce the paper end to end (all cases and
# controllers, the turning test, the tables, docs/reproduction.md and the figures).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target auvsim_cli  # only the command: no tests, no benchmarks
./build/release/auvsim reproduce --out results "$@"
