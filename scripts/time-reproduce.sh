#!/usr/bin/env bash
# Whole-process timing of `auvsim reproduce` (12 runs and all their outputs, no figures),
# best of N runs. Usage: scripts/time-reproduce.sh [N]   (after a Release build)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
best=""
for _ in $(seq "$runs"); do
  start=$(date +%s%N)
  ./build/release/auvsim reproduce --profile paper-literal --out "$out" --no-plots --no-turn --report "" >/dev/null
  end=$(date +%s%N)
  t=$(((end - start) / 1000000))
  if [ -z "$best" ] || [ "$t" -lt "$best" ]; then best=$t; fi
done
echo "auvsim reproduce (12 runs + outputs, no turn, no figures): best of $runs = ${best} ms"
