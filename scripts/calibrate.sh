#!/usr/bin/env bash
# The calibration search behind data/profiles/calibrated.toml (after a Release build).
# Scores each grid point by the RMS of log(ours/paper) over IAE and ITAE of all 12 runs.
set -euo pipefail
cd "$(dirname "$0")/.."
./build/release/auvsim calibrate --out results/calibration \
  --prefilter 0,1,2,2.5,3,3.5,4,5 \
  --rudder-scale 1,0.5,0.25 \
  --elevator-scale 1,0.8,0.6 \
  --theta-limit 25,30,35,40,45 "$@"
