#!/usr/bin/env bash
# The shipped path-following scenarios (data/scenarios/paths/) under each guidance law: builds
# (Release), runs `auvsim run FILE --set guidance.law=LAW` for LOS, ILOS and ALOS into
# results/paths/<scenario>-<law>/, and writes the table of their path metrics, with each law's
# predicted steady state beside the straight lines', to docs/guidance-results.md (generated:
# edit this script or scripts/paths_table.py, not that file), and the figures of each scenario
# under the three laws to results/paths/figures/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target auvsim_cli
bin=./build/release/auvsim
for file in data/scenarios/paths/*.toml; do
  for law in los ilos alos alos3d; do
    "$bin" run "$file" --set "guidance.law=$law" \
      --out "results/paths/$(basename "$file" .toml)-$law" >/dev/null
  done
done
/usr/bin/python3 scripts/paths_table.py results/paths >docs/guidance-results.md
echo "wrote docs/guidance-results.md"
# The four laws overlaid per scenario (tools/auvsim_run_plot.py through `auvsim plot`), with
# the plan view animated: results/paths/figures/<scenario>/plan.gif.
for file in data/scenarios/paths/*.toml; do
  name=$(basename "$file" .toml)
  "$bin" plot "results/paths/$name-los" "results/paths/$name-ilos" "results/paths/$name-alos" \
    "results/paths/$name-alos3d" \
    --out "results/paths/figures/$name" --animate >/dev/null
done
echo "wrote results/paths/figures/<scenario>/ (plan, cross_track, crab, heading_depth, mission; plan.gif)"
