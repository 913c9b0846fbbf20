#!/usr/bin/env bash
# Regenerates the golden metrics the regression test (tests/golden/check.sh) compares against:
# `auvsim reproduce` under the two shipped profiles and the side-experiment profiles, and the
# turning table. Usage: tests/golden/regenerate.sh [path/to/auvsim]  (after a Release build)
# Only rerun it for an intentional change of behaviour, and note it in tests/golden/README.md.
set -euo pipefail
cd "$(dirname "$0")/../.."
auvsim=${1:-build/release/auvsim}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tests/golden/produce.sh "$auvsim" "$work"
cp "$work/main/metrics.json" tests/golden/paper-literal.json
cp "$work/main/profiles/calibrated/metrics.json" tests/golden/calibrated.json
for p in weak-rudder-0.25 theta-d-rate-zero theta-d-rate-filtered bismc-lyapunov corrected-coefficients; do
  src="$work/exp/profiles/$p/metrics.json"
  [ "$p" = weak-rudder-0.25 ] && src="$work/exp/metrics.json"
  cp "$src" "tests/golden/experiment-$p.json"
done
cp "$work/main/turn/turn_summary.json" tests/golden/turn_summary.json
(cd "$work/main" && find runs turn -name '*.csv' | LC_ALL=C sort | xargs sha256sum) > tests/golden/traces.sha256
(cd "$work/manoeuvres" && find . -type f | LC_ALL=C sort | xargs sha256sum) > tests/golden/manoeuvres.sha256
echo "golden files written to tests/golden/"
