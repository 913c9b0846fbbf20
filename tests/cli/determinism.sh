#!/usr/bin/env bash
# The same scenario run twice gives byte-identical trace.csv (Case 4: the random current too).
set -euo pipefail
bin="$1"; src="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
sed -E -e "s#^vehicle *=.*#vehicle = \"$src/data/vehicles/sprite200.toml\"#" \
  -e 's/^duration_s *=.*/duration_s = 20.0/' -e 's/^start_s *=.*/start_s = 2.0/' \
  "$src/data/scenarios/case4.toml" >"$tmp/case4.toml"
"$bin" run "$tmp/case4.toml" --out "$tmp/a" >/dev/null || fail "first run exited $?"
"$bin" run "$tmp/case4.toml" --out "$tmp/b" >/dev/null || fail "second run exited $?"
cmp "$tmp/a/trace.csv" "$tmp/b/trace.csv" || fail "trace.csv differs between two runs"
cmp "$tmp/a/summary.json" "$tmp/b/summary.json" || fail "summary.json differs between two runs"
# The random current really is in the trace (else the check above proves little).
python3 - "$tmp/a/trace.csv" <<'PY' || fail "the current speed does not vary"
import csv, sys
speeds = {row["current_speed_mps"] for row in csv.DictReader(open(sys.argv[1]))}
assert len(speeds) > 100, len(speeds)
PY
# Another seed gives another path.
sed -i -E 's/^seed *=.*/seed = 2/' "$tmp/case4.toml"
"$bin" run "$tmp/case4.toml" --out "$tmp/c" >/dev/null || fail "seed 2 run exited $?"
! cmp -s "$tmp/a/trace.csv" "$tmp/c/trace.csv" || fail "seed 2 gave the same trace as seed 1"
echo "ok"
