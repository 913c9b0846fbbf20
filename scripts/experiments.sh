#!/usr/bin/env bash
# The side experiments docs/reproduction.md cites (after a Release build): weak fins, the
# theta_d rate methods, the Lyapunov form of BISMC, the corrected Table 1, a rate-limited servo. Writes the full
# side-by-side report of every experiment to results/experiments/report.md, and (after
# scripts/reproduce.sh) the anti-windup figure results/figures/anti_windup.png.
set -euo pipefail
cd "$(dirname "$0")/.."
./build/release/auvsim reproduce --out results/experiments --no-plots --no-turn \
  --profile-dir data/profiles/experiments \
  --profile weak-rudder-0.25,weak-rudder-0.1,weak-rudder-0.05,theta-d-rate-zero,theta-d-rate-filtered,bismc-lyapunov,corrected-coefficients,heading-rate-kinematic,bismc-anti-windup,servo-rate-40degps \
  --report results/experiments/report.md "$@" | grep -E "^profile|^Table|IAE"
# The anti-windup figure (docs/controllers.md) needs the paper-literal traces of scripts/reproduce.sh.
if [ -d results/runs ]; then
  /usr/bin/python3 scripts/plot_anti_windup.py results
fi
