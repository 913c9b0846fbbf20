#!/usr/bin/env bash
# The runs behind the golden files: `auvsim reproduce` under the shipped profiles (with the
# turning test) and under five side-experiment profiles, and the REMUS-100 manoeuvres. Usage:
# produce.sh AUVSIM OUT_DIR (from the repository root). Writes OUT_DIR/main, OUT_DIR/exp and
# OUT_DIR/manoeuvres.
set -euo pipefail
auvsim=$1
out=$2
"$auvsim" reproduce --out "$out/main" --no-plots --report "" >/dev/null
"$auvsim" reproduce --out "$out/exp" --no-plots --no-turn --report "" \
  --profile-dir data/profiles/experiments \
  --profile weak-rudder-0.25,theta-d-rate-zero,theta-d-rate-filtered,bismc-lyapunov,corrected-coefficients \
  >/dev/null
"$auvsim" manoeuvre data/vehicles/remus100.toml --out "$out/manoeuvres" >/dev/null
