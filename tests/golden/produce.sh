#!/usr/bin/env bash
# The runs behind the golden files: `auvsim reproduce` under the shipped profiles (with the
# turning test) and under five side-experiment profiles. Usage: produce.sh AUVSIM OUT_DIR
# (from the repository root). Writes OUT_DIR/main and OUT_DIR/exp.
set -euo pipefail
auvsim=$1
out=$2
"$auvsim" reproduce --out "$out/main" --no-plots --report "" >/dev/null
"$auvsim" reproduce --out "$out/exp" --no-plots --no-turn --report "" \
  --profile-dir data/profiles/experiments \
  --profile weak-rudder-0.25,theta-d-rate-zero,theta-d-rate-filtered,bismc-lyapunov,corrected-coefficients \
  >/dev/null
