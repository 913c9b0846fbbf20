#!/usr/bin/env bash
# Regression test: `auvsim reproduce` (both shipped profiles and the side experiments) and the
# turning table must give the golden numbers bit for bit, the reproduction's trace CSVs the
# golden checksums, and the REMUS-100 manoeuvres (their tables, JSON and traces) theirs.
# Usage: tests/golden/check.sh AUVSIM SOURCE_DIR
set -euo pipefail
auvsim=$1
cd "$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tests/golden/produce.sh "$auvsim" "$work"
compare() { /usr/bin/python3 tests/golden/compare.py "tests/golden/$1" "$2"; }
status=0
compare paper-literal.json "$work/main/metrics.json" || status=1
compare calibrated.json "$work/main/profiles/calibrated/metrics.json" || status=1
compare experiment-weak-rudder-0.25.json "$work/exp/metrics.json" || status=1
for p in theta-d-rate-zero theta-d-rate-filtered bismc-lyapunov corrected-coefficients; do
  compare "experiment-$p.json" "$work/exp/profiles/$p/metrics.json" || status=1
done
compare turn_summary.json "$work/main/turn/turn_summary.json" || status=1
(cd "$work/main" && find runs turn -name '*.csv' | LC_ALL=C sort | xargs sha256sum) > "$work/csv.sha256"
if ! diff -u tests/golden/traces.sha256 "$work/csv.sha256"; then
  echo "trace CSVs differ from tests/golden/traces.sha256"
  status=1
fi
(cd "$work/manoeuvres" && find . -type f | LC_ALL=C sort | xargs sha256sum) > "$work/manoeuvres.sha256"
if ! diff -u tests/golden/manoeuvres.sha256 "$work/manoeuvres.sha256"; then
  echo "manoeuvre outputs differ from tests/golden/manoeuvres.sha256"
  status=1
fi
exit $status
