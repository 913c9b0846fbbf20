#!/usr/bin/env bash
# The fair comparison (docs/fair-comparison.md, which this script writes whole; never edit it by
# hand): every tuning of data/tuning/ run by `auvsim tune` into results/fair/NAME.sqlite, its
# report and figures in results/fair/NAME/, then per study one campaign of the start and tuned
# gains on the test samples (results/fair/test-STUDY*). Installs what is missing and builds the
# command (Release) first, as scripts/reproduce.sh does. A rerun resumes every store (a finished
# one replays at once); pass --new to start them again. About 9 minutes on a 2-core machine
# (docs/performance.md).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target auvsim_cli >/dev/null  # only the command
auvsim=./build/release/auvsim
new=()
[ "${1:-}" = "--new" ] && new=(--new)
out=results/fair
mkdir -p "$out"
for f in data/tuning/*.toml; do
  name=$(basename "$f" .toml)
  t0=$SECONDS
  "$auvsim" tune "$f" --store "$out/$name.sqlite" "${new[@]}" --quiet >/dev/null
  echo "$name: $((SECONDS - t0)) s"
  "$auvsim" tune report "$out/$name.sqlite" --out "$out/$name" >/dev/null
  /usr/bin/python3 tools/auvsim_tune_plot.py "$out/$name" >/dev/null
done
/usr/bin/python3 scripts/fair_comparison.py campaigns "$out"
for c in "$out"/test-*.toml; do
  study=$(basename "$c" .toml)
  "$auvsim" campaign run "$c" --store "$out/$study.sqlite" --new --quiet
  "$auvsim" campaign report "$out/$study.sqlite" --out "$out/$study" >/dev/null
done
/usr/bin/python3 scripts/fair_comparison.py doc "$out" docs/fair-comparison.md
echo "fair comparison: $SECONDS s"
