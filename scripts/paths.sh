#!/usr/bin/env bash
# The shipped path-following scenarios (data/scenarios/paths/) under each guidance law: builds
# (Release), runs `auvsim run FILE --set guidance.law=LAW` for LOS, ILOS and ALOS into
# results/paths/<scenario>-<law>/, and writes the table of their path metrics, with each law's
# predicted steady state beside the straight lines', to docs/guidance-results.md (generated:
# edit this script or scripts/paths_table.py, not that file).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target auvsim_cli
bin=./build/release/auvsim
for file in data/scenarios/paths/*.toml; do
  for law in los ilos alos; do
    "$bin" run "$file" --set "guidance.law=$law" \
      --out "results/paths/$(basename "$file" .toml)-$law" >/dev/null
  done
done
/usr/bin/python3 scripts/paths_table.py results/paths >docs/guidance-results.md
echo "wrote docs/guidance-results.md"
